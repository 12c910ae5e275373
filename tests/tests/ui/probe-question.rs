use lighting_core::light_model;

#[light_model]
mod m {
    pub fn lit() -> f32 {
        let x: f32 = 1.5;
        x.powi(2u8 as i32) + 1e39
    }
}

fn main() {}
