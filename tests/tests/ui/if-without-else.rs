use lighting_core::light_model;

#[light_model]
mod m {
    pub fn positive(x: f32) -> f32 {
        let mut y = x;
        if x < 0.0 {
            y = 0.0;
            y
        }
        y
    }
}

fn main() {}
