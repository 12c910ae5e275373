use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec3;

    pub fn first(positions: [Vec3; 100000]) -> Vec3 {
        positions[0]
    }
}

fn main() {}
