use lighting_core::light_model;

#[light_model]
mod m {
    pub fn wide(x: i64) -> i32 {
        x as i32
    }
}

fn main() {}
