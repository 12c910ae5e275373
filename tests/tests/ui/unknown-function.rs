use lighting_core::light_model;

#[light_model]
mod m {
    pub fn smooth(x: f32) -> f32 {
        smoothstep(0.0, 1.0, x)
    }
}

fn main() {}
