use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::{Quat, Vec3};

    pub fn len(v: Vec3) -> f32 {
        v.length()
    }
}

fn main() {}
