use lighting_core::light_model;

#[light_model]
mod m {
    pub fn order(mut x: f32) -> f32 {
        let y = x + if { x = 5.0; x > 1.0 } { 1.0 } else { 2.0 };
        y
    }
}

fn main() {}
