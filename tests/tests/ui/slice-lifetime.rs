use lighting_core::light_model;

#[light_model]
mod m {
    pub fn total(weights: &'static [f32], k: f32) -> f32 {
        weights[0] * k
    }
}

fn main() {}
