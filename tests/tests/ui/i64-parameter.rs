use lighting_core::light_model;

#[light_model]
mod m {
    pub fn double(x: i64) -> i64 {
        x * 2
    }
}

fn main() {}
