use lighting_core::light_model;

#[light_model]
mod m {
    pub fn twice(x: f32) -> f32 {
        let double = |v: f32| v * 2.0;
        double(x)
    }
}

fn main() {}
