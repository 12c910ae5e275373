use lighting_core::light_model;

#[light_model]
mod m {
    pub async fn later(x: f32) -> f32 {
        x
    }
}

fn main() {}
