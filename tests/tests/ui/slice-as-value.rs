use lighting_core::light_model;

#[light_model]
mod m {
    pub fn first(weights: &[f32]) -> f32 {
        let w = weights;
        w[0]
    }
}

fn main() {}
