use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::{Mat3, Vec3};

    pub const BASIS: Mat3 = Mat3::IDENTITY;

    pub fn apply(v: Vec3) -> Vec3 {
        v
    }
}

fn main() {}
