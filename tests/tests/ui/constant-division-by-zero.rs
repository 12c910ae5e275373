use lighting_core::light_model;

#[light_model]
mod m {
    pub fn ratio() -> i32 {
        let z = 0i32;
        7i32 / z
    }
}

fn main() {}
