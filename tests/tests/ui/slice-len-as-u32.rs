use lighting_core::light_model;

#[light_model]
mod m {
    pub fn count(weights: &[f32]) -> u32 {
        let n: u32 = weights.len();
        n
    }
}

fn main() {}
