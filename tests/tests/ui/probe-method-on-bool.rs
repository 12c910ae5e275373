use lighting_core::light_model;

#[light_model]
mod m {
    pub fn f(b: bool) -> u32 {
        b.then_some(1).unwrap_or(0)
    }
}

fn main() {}
