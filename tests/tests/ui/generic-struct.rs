use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy)]
    pub struct Pair<T> {
        pub a: T,
        pub b: T,
    }
}

fn main() {}
