use lighting_core::light_model;

#[light_model]
mod m {
    pub static SCALE: f32 = 2.0;

    pub fn scale(x: f32) -> f32 {
        x * 2.0
    }
}

fn main() {}
