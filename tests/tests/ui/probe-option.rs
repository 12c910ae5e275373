use lighting_core::light_model;

#[light_model]
mod m {
    pub fn maybe(x: f32) -> Option<f32> {
        None
    }
}

fn main() {}
