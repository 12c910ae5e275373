use lighting_core::light_model;

#[light_model]
mod m {
    pub fn first(pairs: &[[f32; 2]]) -> f32 {
        pairs[0][0]
    }
}

fn main() {}
