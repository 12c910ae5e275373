use lighting_core::light_model;

#[light_model]
mod m {
    pub fn byte(x: u32) -> u32 {
        (x as u8) as u32
    }
}

fn main() {}
