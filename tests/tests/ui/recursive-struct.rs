use lighting_core::light_model;

#[light_model]
mod m {
    pub struct Node {
        pub value: f32,
        pub next: [Node; 1],
    }
}

fn main() {}
