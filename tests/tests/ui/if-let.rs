use lighting_core::light_model;

#[light_model]
mod m {
    pub fn weight(kind: u32) -> f32 {
        if let 0 = kind {
            1.0
        } else {
            0.5
        }
    }
}

fn main() {}
