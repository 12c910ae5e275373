use lighting_core::light_model;

#[light_model]
mod m {
    pub fn sum(n: u32) -> u32 {
        let mut total = 0;
        for i in 0..=n {
            total += i;
        }
        total
    }
}

fn main() {}
