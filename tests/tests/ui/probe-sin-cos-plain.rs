use lighting_core::light_model;

#[light_model]
mod m {
    pub fn sum(a: f32) -> f32 {
        let sc = a.sin_cos();
        sc.0 + sc.1
    }
}

fn main() {}
