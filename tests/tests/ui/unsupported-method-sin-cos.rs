use lighting_core::light_model;

#[light_model]
mod m {
    pub fn sine(a: f32) -> f32 {
        a.sin_cos().0
    }
}

fn main() {}
