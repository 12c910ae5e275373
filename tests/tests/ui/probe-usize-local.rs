use lighting_core::light_model;

#[light_model]
mod m {
    pub fn pick(a: [f32; 4]) -> f32 {
        let i: usize = 2;
        a[i]
    }
}

fn main() {}
