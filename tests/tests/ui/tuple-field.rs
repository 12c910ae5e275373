use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct Range {
        pub bounds: (f32, f32),
    }
}

fn main() {}
