use lighting_core::light_model;

#[light_model]
mod m {
    pub const WGSL: f32 = 1.0;
}

fn main() {}
