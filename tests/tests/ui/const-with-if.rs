use lighting_core::light_model;

#[light_model]
mod m {
    pub const FLAG: bool = true;
    pub const K: f32 = if FLAG { 1.0 } else { 2.0 };
    pub const L: f32 = {
        let t = 2.0;
        t
    };

    pub fn k(x: f32) -> f32 {
        x * K * L
    }
}

fn main() {}
