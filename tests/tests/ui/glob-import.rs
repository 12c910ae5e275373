use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::*;

    pub fn len(v: Vec3) -> f32 {
        v.length()
    }
}

fn main() {}
