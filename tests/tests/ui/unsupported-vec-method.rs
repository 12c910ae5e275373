use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    pub fn angle(a: Vec3, b: Vec3) -> f32 {
        a.angle_between(b)
    }
}

fn main() {}
