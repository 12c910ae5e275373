use lighting_core::light_model;

#[light_model]
mod m {
    pub fn h(a: u32) -> u32 {
        let n = a as usize * 1000000;
        (n / 1000) as u32
    }

    pub fn g(a: u32) -> u32 {
        let k: usize = a as usize;
        let mut m = k + 1;
        m *= 3;
        m as u32
    }

    /// A loop variable over a slice's indices is a `usize`: its product
    /// wraps on the GPU from the third light on.
    pub fn pick(lights: &[f32]) -> f32 {
        let mut s = 0.0;
        for i in 0..lights.len() {
            s += lights[(i * 2654435761) % lights.len()];
        }
        s
    }

    /// `k` is a `usize` by a later use (`m` indexes, and `m` is `k`'s
    /// product): the product wraps on the GPU only.
    pub fn later(v: [f32; 4]) -> f32 {
        let k = 5;
        let m = k * 1000000000;
        v[m % 4]
    }

    /// A product that is itself an index, or a term of one: past 2^32 the
    /// CPU's index is out of bounds and panics, so nothing differs
    /// silently: accepted.
    pub fn stride(v: [f32; 8], lights: &[f32]) -> f32 {
        let mut s = 0.0;
        for i in 0..4 {
            s += v[i * 2 + 1];
        }
        for j in 0..lights.len() / 2 {
            s += lights[2 * j];
        }
        s
    }

    const N: usize = 1000000000;
    const L: usize = 4;

    /// A product with a `usize` module constant is a `usize` product, here
    /// and through a local initialised from one.
    pub fn by_const(v: [f32; 4], a: u32) -> f32 {
        let mut s = 0.0;
        for i in 0..4 {
            s += v[(i * N) % 4];
        }
        let k = self::N;
        let m = k * 3;
        s + v[(a as usize + m) % 4]
    }

    /// Constants alone are a WGSL constant expression, which naga checks:
    /// accepted.
    pub fn by_consts(v: [f32; 8]) -> f32 {
        v[L * 2 - 1] + v[(L * 2) % 8]
    }

    /// Sums, differences, remainders and comparisons of indices agree: accepted.
    pub fn ok(v: [f32; 4], a: u32) -> f32 {
        let i = a as usize % 4;
        v[3 - i]
    }
}

fn main() {}
