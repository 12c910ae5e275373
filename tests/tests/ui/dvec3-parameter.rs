use lighting_core::light_model;

#[light_model]
mod m {
    pub fn len(v: lighting_core::glam::DVec3) -> f64 {
        v.length()
    }
}

fn main() {}
