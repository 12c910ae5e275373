use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::{Mat4, Vec4};

    pub fn row_vector(v: Vec4, m: Mat4) -> Vec4 {
        v * m
    }
}

fn main() {}
