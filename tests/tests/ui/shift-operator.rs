use lighting_core::light_model;

#[light_model]
mod m {
    pub fn times_eight(x: u32) -> u32 {
        x << 3
    }
}

fn main() {}
