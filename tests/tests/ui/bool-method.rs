use lighting_core::light_model;

#[light_model]
mod m {
    pub fn lit(n_dot_l: f32) -> f32 {
        let facing = n_dot_l > 0.0;
        facing.then_some(n_dot_l).unwrap_or(0.0)
    }
}

fn main() {}
