use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct Light {
        pub intensity: f32,
        pub enabled: bool,
    }
}

fn main() {}
