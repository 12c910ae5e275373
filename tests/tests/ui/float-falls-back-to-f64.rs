use lighting_core::light_model;

#[light_model]
mod m {
    /// `t` is `f64` in Rust (nothing gives it a type): eleven steps on the
    /// CPU, ten in the WGSL's `f32`.
    pub fn steps() -> u32 {
        let mut t = 0.0;
        let mut n = 0;
        while t < 1.0 {
            t += 0.1;
            n += 1;
        }
        n
    }

    /// 2^24 + 1 is exact in `f64`, not in `f32`.
    pub fn gap() -> f32 {
        let big = 16777216.0;
        ((big + 1.0) - big) as f32
    }

    /// `0.1 + 0.2 == 0.3` is false in `f64`, true in `f32`.
    pub fn sum_equals() -> f32 {
        let a = 0.1;
        let b = 0.2;
        if a + b == 0.3 {
            1.0
        } else {
            0.0
        }
    }

    /// An array of such literals, read by a cast.
    pub fn table(i: u32) -> u32 {
        let t = [0.5, 1.5, 2.5];
        (t[i as usize] * 3.0) as u32
    }

    /// In a constant: the sum is `f64`, read by the cast.
    pub const STEPS: u32 = ((0.1 + 0.2) * 10.0) as u32;

    /// A literal `f32` rounds (2^24 + 1), cast: 16777217 on the CPU,
    /// 16777216 on the GPU.
    pub fn rounded() -> i32 {
        16777217.0 as i32
    }

    /// Accepted: values `f32` holds exactly, moved and compared but not
    /// computed with, are the same in both types.
    pub fn exact(i: u32) -> i32 {
        let t = [0.5, 2.5];
        let v = t[i as usize];
        if v == 0.5 {
            1
        } else {
            2.5 as i32
        }
    }

    /// A sum cast to `f32` is computed in `f64` first.
    pub fn cast_sum(x: f32) -> bool {
        (0.1 + 0.2) as f32 == x
    }

    /// Accepted: a slice's elements are `f32`, and so is a literal cast
    /// straight to `f32`.
    pub fn over_slices(weights: &[f32], xs: &[f32], x: f32) -> u32 {
        let mut n = 0;
        for &w in weights {
            if w > 0.1 {
                n += 1;
            }
        }
        let mut s = 0.0;
        for &w in weights {
            s += w;
        }
        let k = -0.3 as f32;
        let big = xs[0] * 2.0 > 1.0;
        n + s as u32 + (x * (0.1 as f32) + k) as u32 + big as u32
    }

    /// Rounded twice: to the `f64` 1 + 3 * 2^-24, then to even, 1 + 2^-22;
    /// the `f32` literal is 1 + 2^-23.
    pub fn rounded_twice() -> f32 {
        let a = 1.00000017881393432617187499;
        a as f32
    }

    /// Accepted: moved, not computed with, and cast alike from either type
    /// (`0.1`'s `f64` rounds to the `f32` literal; 0.7 truncates to 0).
    pub fn cast_alike() -> f32 {
        let a = 0.1;
        let b = 0.7;
        a as f32 + (b as i32) as f32
    }

    /// Accepted: a constant's value is its declared type.
    pub const HALF: f32 = 0.25 + 0.25;

    /// Accepted: each literal is `f32` by a use (a parameter, a typed
    /// `let`, a suffix, a call, the return value, an element returned).
    pub fn typed(x: f32, i: u32) -> f32 {
        let mut t = 0.0;
        while t < x {
            t += 0.1;
        }
        let u: f32 = 0.5;
        let k = 0.25_f32;
        let m = 2.0;
        let w = [0.5, 1.5];
        let picked = w[i as usize];
        let unused = 3.0 + 4.0;
        let _ = unused;
        (u as u32) as f32 + k + t + f32::max(m, 1.0) * 0.0 + picked
    }
}

fn main() {}
