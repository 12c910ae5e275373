use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec2;

    pub fn sum(v: Vec2) -> f32 {
        let (a, b) = (v.x, v.y);
        a + b
    }
}

fn main() {}
