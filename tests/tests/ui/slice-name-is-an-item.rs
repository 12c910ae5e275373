use lighting_core::light_model;

#[light_model]
mod m {
    pub fn gain() -> f32 {
        2.0
    }
    pub fn first(gain: &[f32]) -> f32 {
        gain[0]
    }
}

fn main() {}
