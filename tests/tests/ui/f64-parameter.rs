use lighting_core::light_model;

#[light_model]
mod m {
    pub fn scale(x: f64) -> f32 {
        x as f32 * 2.0
    }
}

fn main() {}
