use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::*;

    pub fn one() -> f32 {
        1.0
    }
}

fn main() {}
