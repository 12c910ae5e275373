use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::{Mat3, Vec3};

    pub fn to_light_space(model: Mat3, n: Vec3) -> Vec3 {
        model.inverse().transpose() * n
    }
}

fn main() {}
