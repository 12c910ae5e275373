use lighting_core::light_model;

#[light_model]
mod m {
    pub fn far() -> f32 {
        f32::INFINITY
    }
}

fn main() {}
