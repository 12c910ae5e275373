use lighting_core::light_model;

#[light_model]
mod m {
    pub fn total(weights: &[f32]) -> f32 {
        weights.iter().sum()
    }
}

fn main() {}
