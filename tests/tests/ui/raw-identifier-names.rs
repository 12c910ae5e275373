use lighting_core::light_model;

// Raw identifiers name the same items: `r#WGSL` is the generated `WGSL`,
// and `r#scale` is `scale`.
#[light_model]
mod m {
    pub const r#WGSL: f32 = 1.0;

    pub fn scale(x: f32) -> f32 {
        x * 2.0
    }

    pub fn r#scale(x: f32) -> f32 {
        x * 3.0
    }
}

fn main() {}
