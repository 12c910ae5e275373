use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    #[derive(Clone, Copy, Debug)]
    pub struct Light {
        pub colour: &'static Vec3,
        pub intensity: f32,
    }
}

fn main() {}
