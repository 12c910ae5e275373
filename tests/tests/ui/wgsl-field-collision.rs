use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct S {
        pub r#loop: f32,
        pub loop_: f32,
    }

    pub fn total(s: S) -> f32 {
        s.r#loop + s.loop_
    }
}

fn main() {}
