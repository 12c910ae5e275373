use lighting_core::light_model;

#[light_model]
mod m {
    pub fn widen(x: i32) -> f32 {
        (x as usize) as f32
    }

    pub fn from_float(x: f32) -> u32 {
        (x as usize) as u32
    }

    /// `d` is an `i32` by Rust's default, known only when the function is
    /// finished: -2 as usize is 2^64 - 2 on the CPU, 2^32 - 2 on the GPU.
    pub fn defaulted() -> f32 {
        let d = 1 - 3;
        (d as usize) as f32
    }

    /// In a constant too.
    const C: usize = (1 - 3) as usize;

    /// A value known to be at least zero casts alike on both sides, whatever
    /// its integer type: accepted (a loop from 0, a difference that stays at
    /// or above zero, an `i32` loop variable).
    pub fn counted(v: [f32; 4]) -> f32 {
        let mut s = 0.0;
        for i in 0..4 {
            s += v[i as usize];
        }
        for i in 1..4 {
            s += v[(i - 1) as usize];
            for j in i - 1..4 {
                s += v[j as usize];
            }
        }
        for i in 0..4 {
            let t: i32 = i;
            s += v[i as usize] + t as f32;
        }
        for i in 0..4i32 {
            s += v[i as usize];
        }
        s
    }
}

fn main() {}
