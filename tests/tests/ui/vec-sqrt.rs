use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    pub fn root(v: Vec3) -> Vec3 {
        v.sqrt()
    }
}

fn main() {}
