use lighting_core::light_model;

#[light_model]
mod m {
    pub fn pick(weights: [f32; 4], i: u32) -> f32 {
        weights[i]
    }
}

fn main() {}
