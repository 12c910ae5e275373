use lighting_core::light_model;

#[light_model]
mod m {
    pub fn gain(x: f32) -> f32 {
        let k = 1.0;
        #[cfg(debug_assertions)]
        let k = 4.0;
        x * k
    }

    pub fn pick(#[cfg(any())] a: f32, b: f32) -> f32 {
        b
    }

    #[derive(Clone, Copy, Debug)]
    pub struct P {
        pub a: f32,
    }

    pub fn make(x: f32) -> P {
        P {
            #[cfg(all())]
            a: x,
        }
    }
}

fn main() {}
