use lighting_core::glam::Vec4;
use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec4;

    pub fn wrap(v: Vec4) -> Vec4 {
        v % 1.0
    }

    pub fn wrap_in_place(mut v: Vec4, m: Vec4) -> Vec4 {
        v %= m;
        v
    }
}

fn main() {
    let _ = Vec4::ONE;
}
