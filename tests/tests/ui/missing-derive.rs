use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    #[derive(Clone, Copy)]
    pub struct Light {
        pub position: Vec3,
        pub intensity: f32,
    }
}

fn main() {}
