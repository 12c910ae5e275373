use lighting_core::light_model;

#[light_model]
mod m {
    pub fn weight(kind: u32) -> f32 {
        match kind {
            0 => 1.0,
            1 => 0.5,
            _ => 0.0,
        }
    }
}

fn main() {}
