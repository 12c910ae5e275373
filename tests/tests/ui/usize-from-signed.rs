use lighting_core::light_model;

#[light_model]
mod m {
    pub fn widen(x: i32) -> f32 {
        (x as usize) as f32
    }

    pub fn from_float(x: f32) -> u32 {
        (x as usize) as u32
    }
}

fn main() {}
