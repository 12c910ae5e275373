use lighting_core::light_model;

#[light_model]
mod m {
    pub fn to_unsigned(a: i32) -> u32 {
        a
    }
}

fn main() {}
