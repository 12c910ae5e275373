use lighting_core::light_model;

#[light_model]
mod m {
    pub fn fast(x: f32) -> f32 {
        unsafe { x * 2.0 }
    }
}

fn main() {}
