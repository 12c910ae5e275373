use lighting_core::light_model;

#[light_model]
mod m {
    pub fn checked(x: f32) -> f32 {
        assert!(x >= 0.0);
        x.sqrt()
    }
}

fn main() {}
