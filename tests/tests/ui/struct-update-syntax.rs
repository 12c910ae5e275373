use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    #[derive(Clone, Copy, Debug)]
    pub struct Light {
        pub position: Vec3,
        pub intensity: f32,
    }

    pub fn brighter(l: Light) -> Light {
        Light { intensity: l.intensity * 2.0, ..l }
    }
}

fn main() {}
