use lighting_core::light_model;

#[light_model]
mod m {
    use std::cmp::Ordering;

    pub fn one() -> f32 {
        1.0
    }
}

fn main() {}
