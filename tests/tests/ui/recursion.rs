use lighting_core::light_model;

#[light_model]
mod m {
    pub fn factorial(n: u32) -> u32 {
        if n == 0 {
            1
        } else {
            n * factorial(n - 1)
        }
    }
}

fn main() {}
