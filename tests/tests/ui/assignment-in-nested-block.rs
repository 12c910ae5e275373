use lighting_core::light_model;

#[light_model]
mod m {
    pub fn bump(x: f32) -> f32 {
        let mut count = 0.0;
        let y = x + {
            count += 1.0;
            count
        };
        y
    }
}

fn main() {}
