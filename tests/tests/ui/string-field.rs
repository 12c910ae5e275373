use lighting_core::light_model;

#[light_model]
mod m {
    pub struct Light {
        pub name: String,
        pub intensity: f32,
    }
}

fn main() {}
