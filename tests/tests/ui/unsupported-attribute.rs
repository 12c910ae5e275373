use lighting_core::light_model;

#[light_model]
mod m {
    #[cold]
    pub fn rarely(x: f32) -> f32 {
        x
    }
}

fn main() {}
