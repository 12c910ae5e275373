use lighting_core::light_model;

#[light_model]
mod m {
    pub fn abs(x: f32) -> f32 {
        x.abs()
    }

    pub fn abs_(x: f32) -> f32 {
        -x.abs()
    }
}

fn main() {}
