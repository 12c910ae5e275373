use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::{Vec2, Vec2Swizzles};

    pub fn lanes(v: Vec2) -> Vec2 {
        v.xz()
    }
}

fn main() {}
