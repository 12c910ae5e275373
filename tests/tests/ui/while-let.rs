use lighting_core::light_model;

#[light_model]
mod m {
    pub fn count(mut n: u32) -> u32 {
        while let 1.. = n {
            n -= 1;
        }
        n
    }
}

fn main() {}
