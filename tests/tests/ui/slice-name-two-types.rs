use lighting_core::light_model;

#[light_model]
mod m {
    pub fn a(lights: &[f32]) -> f32 {
        lights[0]
    }
    pub fn b(lights: &[u32]) -> u32 {
        lights[0]
    }
}

fn main() {}
