use lighting_core::light_model;

#[light_model]
mod m {
    pub fn half(x: f32) -> f32 {
        x / 2
    }
}

fn main() {}
