use lighting_core::light_model;

#[light_model]
mod m {
    pub fn first_over(limit: u32) -> u32 {
        let mut i = 0;
        loop {
            if i * i > limit {
                break i;
            }
            i += 1;
        }
    }
}

fn main() {}
