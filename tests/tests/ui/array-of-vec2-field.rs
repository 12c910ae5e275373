use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec2;

    #[derive(Clone, Copy, Debug)]
    pub struct Polygon {
        pub points: [Vec2; 3],
    }
}

fn main() {}
