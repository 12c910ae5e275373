use lighting_core::light_model;

#[light_model]
mod m {
    pub const BIG: i32 = 2147483647 + 1;

    pub fn f(x: i32) -> i32 {
        x + BIG
    }
}

fn main() {}
