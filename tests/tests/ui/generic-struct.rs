use lighting_core::light_model;

#[light_model]
mod m {
    #[derive(Clone, Copy, Debug)]
    pub struct Pair<T> {
        pub a: T,
        pub b: T,
    }
}

fn main() {}
