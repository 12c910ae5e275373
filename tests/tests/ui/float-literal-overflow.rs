use lighting_core::light_model;

#[light_model]
mod m {
    pub fn huge(x: f32) -> f32 {
        x * 1e39
    }
}

fn main() {}
