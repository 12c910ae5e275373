use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct Grid {
        pub cells: [[f32; 2]; 2],
    }
}

fn main() {}
