use lighting_core::light_model;

#[light_model]
mod m {
    pub struct Samples {
        pub values: Vec<f32>,
    }
}

fn main() {}
