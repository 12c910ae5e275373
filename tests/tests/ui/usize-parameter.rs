use lighting_core::light_model;

#[light_model]
mod m {
    pub fn pick(a: [f32; 4], i: usize) -> f32 {
        a[i]
    }
}

fn main() {}
