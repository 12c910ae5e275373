use lighting_core::light_model;

#[light_model]
mod m {
    pub trait Falloff {
        fn falloff(&self, d: f32) -> f32;
    }
}

fn main() {}
