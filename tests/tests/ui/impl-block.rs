use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct Light {
        pub intensity: f32,
    }

    impl Light {
        pub fn doubled(self) -> f32 {
            self.intensity * 2.0
        }
    }
}

fn main() {}
