use lighting_core::light_model;

#[light_model]
mod m {
    pub fn half(x: f32) -> f32 {
        x * const { 1.0 / 2.0 }
    }
}

fn main() {}
