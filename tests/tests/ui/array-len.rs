use lighting_core::light_model;

#[light_model]
mod m {
    pub fn sum(values: [f32; 4]) -> f32 {
        let mut total = 0.0;
        for i in 0..values.len() {
            total += values[i];
        }
        total
    }
}

fn main() {}
