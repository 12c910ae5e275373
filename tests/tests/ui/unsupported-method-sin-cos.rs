use lighting_core::light_model;

#[light_model]
mod m {
    pub fn sum(a: f32) -> f32 {
        let (s, c) = a.sin_cos();
        s + c
    }
}

fn main() {}
