use lighting_core::light_model;

#[light_model]
mod m {
    pub fn f(a: i32, b: u32) -> i32 {
        a + b as i32 + (b as i32)
    }
    pub fn g(a: i32) -> u32 {
        a
    }
}

fn main() {}
