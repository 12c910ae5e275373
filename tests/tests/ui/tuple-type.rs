use lighting_core::light_model;

#[light_model]
mod m {
    pub fn split(x: f32) -> (f32, f32) {
        (x.floor(), x.fract())
    }
}

fn main() {}
