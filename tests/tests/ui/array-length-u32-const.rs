use lighting_core::light_model;

#[light_model]
mod m {
    pub const N: u32 = 4;

    pub fn first(a: [f32; N]) -> f32 {
        a[0]
    }
}

fn main() {}
