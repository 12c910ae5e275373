use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct Weights {
        pub w: [f32; 4],
    }
}

fn main() {}
