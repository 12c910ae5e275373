use lighting_core::light_model;

#[light_model]
mod m {
    pub fn outer(x: f32) -> f32 {
        fn inner(y: f32) -> f32 {
            y * 2.0
        }
        inner(x)
    }
}

fn main() {}
