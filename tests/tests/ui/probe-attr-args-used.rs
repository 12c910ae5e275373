use lighting_core::light_model;

#[light_model(foo)]
mod m {
    pub fn one() -> f32 {
        1.0
    }
}

fn main() {
    let _ = m::one();
}
