use lighting_core::light_model;

#[light_model]
mod m {
    pub fn scale(x: u32) -> u32 {
        x * const { 2 + 2 }
    }
}

fn main() {}
