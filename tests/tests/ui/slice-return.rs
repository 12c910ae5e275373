use lighting_core::light_model;

#[light_model]
mod m {
    pub fn same(weights: &[f32]) -> &[f32] {
        weights
    }
}

fn main() {}
