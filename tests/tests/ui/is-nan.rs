use lighting_core::light_model;

#[light_model]
mod m {
    pub fn sanitize(x: f32) -> f32 {
        if x.is_nan() {
            0.0
        } else {
            x
        }
    }
}

fn main() {}
