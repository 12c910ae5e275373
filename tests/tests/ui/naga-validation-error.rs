use lighting_core::light_model;

#[light_model]
mod m {
    pub fn too_big() -> f32 {
        f32::MAX * 2.0
    }
}

fn main() {}
