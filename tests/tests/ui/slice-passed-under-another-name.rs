use lighting_core::light_model;

#[light_model]
mod m {
    pub fn total(weights: &[f32]) -> f32 {
        let mut s = 0.0;
        for i in 0..weights.len() {
            s += weights[i];
        }
        s
    }
    pub fn other(gains: &[f32]) -> f32 {
        total(gains)
    }
}

fn main() {}
