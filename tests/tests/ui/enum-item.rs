use lighting_core::light_model;

#[light_model]
mod m {
    pub enum Kind {
        Point,
        Spot,
    }

    pub fn one() -> f32 {
        1.0
    }
}

fn main() {}
