use lighting_core::light_model;

#[light_model]
mod m {
    pub mod inner {
        pub fn one() -> f32 {
            1.0
        }
    }
}

fn main() {}
