use lighting_core::light_model;

#[light_model]
mod m {
    pub fn label(x: f32) -> f32 {
        let _name = "intensity";
        x
    }
}

fn main() {}
