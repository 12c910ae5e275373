use lighting_core::light_model;

#[light_model]
mod m {
    pub fn is_even(n: u32) -> bool {
        if n == 0 {
            true
        } else {
            is_odd(n - 1)
        }
    }

    pub fn is_odd(n: u32) -> bool {
        if n == 0 {
            false
        } else {
            is_even(n - 1)
        }
    }
}

fn main() {}
