use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::DVec3;

    pub fn len(v: DVec3) -> f32 {
        v.length() as f32
    }
}

fn main() {}
