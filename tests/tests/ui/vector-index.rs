use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    pub fn first(v: Vec3) -> f32 {
        v[0]
    }
}

fn main() {}
