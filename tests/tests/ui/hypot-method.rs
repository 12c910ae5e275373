use lighting_core::light_model;

#[light_model]
mod m {
    pub fn hypotenuse(a: f32, b: f32) -> f32 {
        a.hypot(b)
    }
}

fn main() {}
