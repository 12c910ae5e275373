use lighting_core::light_model;

#[light_model]
mod m {
    pub fn total(weights: &[f32]) -> f32 {
        let mut s = 0.0;
        for w in weights {
            s += w;
        }
        s
    }
}

fn main() {}
