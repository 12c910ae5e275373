use lighting_core::light_model;

#[light_model]
mod m {
    use lighting_core::glam::Vec4;

    pub const N: usize = 4;

    pub fn first(a: [Vec4; N]) -> Vec4 {
        a[0]
    }
}

fn main() {}
