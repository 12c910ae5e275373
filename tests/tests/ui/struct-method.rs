use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    #[derive(Clone, Copy, Debug)]
    pub struct Light {
        pub position: Vec3,
        pub range: f32,
    }

    pub fn reach(light: Light) -> f32 {
        light.range_squared()
    }
}

fn main() {}
