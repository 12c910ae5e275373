use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::{Mat4, Vec4};

    pub fn column(m: Mat4, i: u32) -> Vec4 {
        m.col(i as usize)
    }
}

fn main() {}
