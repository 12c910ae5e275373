use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct PointLight {
        pub power: f32,
    }

    pub fn total(lights: [PointLight; 4]) -> f32 {
        let mut sum = 0.0;
        for i in 0..4u32 {
            sum += lights[i].power;
        }
        sum
    }
}

fn main() {}
