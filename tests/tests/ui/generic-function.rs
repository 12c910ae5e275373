use lighting_core::light_model;

#[light_model]
mod m {
    pub fn identity<T: Copy>(x: T) -> T {
        x
    }
}

fn main() {}
