use lighting_core::light_model;

#[light_model]
mod m {
    pub fn first(_x: f64) -> f32 {
        1.0
    }

    pub fn second(x: f32) -> f32 {
        match x > 0.0 {
            true => x,
            false => -x,
        }
    }
}

fn main() {}
