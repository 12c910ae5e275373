use lighting_core::light_model;

#[light_model]
mod m {
    pub fn first(n: u32) -> u32 {
        let mut found = 0;
        'outer: for i in 0..n {
            if i * i > n {
                found = i;
                break;
            }
        }
        found
    }
}

fn main() {}
