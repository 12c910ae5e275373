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

    const N: usize = 2000000000;
    const L: usize = 4;
    const H: usize = 2147483648;
    const K: u32 = 3;

    /// A product with a `usize` module constant is a `usize` product, here
    /// and through a local initialised from one, whose largest value
    /// (3 * 2e9, 2e9 * 3) passes 2^32.
    pub fn by_const(v: [f32; 4], a: u32) -> f32 {
        let mut s = 0.0;
        for i in 0..4 {
            s += v[(i * N) % 4];
        }
        let k = self::N;
        let m = k * 3;
        s + v[(a as usize + m) % 4]
    }

    /// A loop variable over `0..L` is a `usize`; its product passes 2^32
    /// from `i = 2` on (2^32 % 7 is 4 on the CPU, 0 on the GPU).
    pub fn by_loop(x: f32) -> f32 {
        let mut s = 0.0;
        for i in 0..L {
            if (i * 2147483648) % 7 == 4 {
                s += x;
            }
        }
        s
    }

    /// Constants alone too: naga evaluates `u32` constants wrapping.
    pub fn by_consts_wrapping(v: [f32; 3]) -> f32 {
        v[(H * 2) % 3] + v[(H * 3usize) % 3]
    }

    /// An `i32` value may be negative, and `as u32 as usize` makes it large:
    /// no bound comes through the cast (`1 - 3`, a range from -3).
    pub fn negative(v: [f32; 3]) -> f32 {
        let d = 1 - 3;
        let k = d as u32 as usize * 2;
        let mut s = v[k % 3];
        for j in -3..2 {
            s += v[(j as u32 as usize * 2) % 3];
        }
        s
    }

    /// An `i32` sum past `i32::MAX` wraps (in a release build) to a
    /// negative value: no bound through it, nor through its remainder.
    pub fn wrapping(v: [f32; 3]) -> f32 {
        let mut s = 0.0;
        for a in 1..2 {
            let b = a + 2147483647;
            s += v[((b % 3) as u32 as usize * 2) % 3];
        }
        s
    }

    /// `as u32` keeps the low 32 bits of a constant: 6e9 becomes
    /// 1705032704, so `F` is 2, not 0, and the product passes 2^32.
    const B: u32 = (3_000_000_000usize + 3_000_000_000) as u32;
    const F: u32 = 4_000_000_000 / B;
    pub fn truncated(v: [f32; 3]) -> f32 {
        v[(F as usize * 4_000_000_000) % 3]
    }

    /// An `i32` constant expression that wraps (in a release build) is no
    /// bound either; nor is a `usize` difference, which may go below zero.
    #[allow(arithmetic_overflow)]
    pub fn wrapping_constants(lights: &[f32]) -> f32 {
        let n = lights.len();
        (((2_000_000_000 + 2_000_000_000 - 0) % 7) as u32 as usize * 2) as f32
            + (((n - 5) % 7) * 3) as f32
    }

    /// A `usize` difference below zero in a local is no bound either.
    pub fn wrapping_local(lights: &[f32]) -> f32 {
        let d = lights.len() - 5;
        ((d % 7) * 3) as f32
    }

    /// A `usize` constant past 2^32 - 1, in the end or on the way, is
    /// another value on the GPU (naga folds it wrapping); so is a `u32`
    /// constant with such a `usize` step. Reported once, where it starts
    /// (not again for `QUARTER`, which only divides `HALF`).
    const BIG: usize = 3_000_000_000 + 3_000_000_000;
    const HALF: usize = (3_000_000_000 + 3_000_000_000) / 2;
    const QUARTER: usize = HALF / 2;
    const A3: u32 = 3_000_000_000;
    const MEAN: u32 = ((A3 as usize + A3 as usize) / 2) as u32;
    /// `u32::MAX`, bit operations and a division by a wrapped zero are
    /// computed too.
    const PAST_MAX: usize = u32::MAX as usize + 1;
    const OR_SUM: usize = (3_000_000_000 | 0) + 3_000_000_000;
    const BY_ZERO: usize = 10 / (65536 * 65536);

    /// Products whose largest value is known and below 2^32 agree:
    /// accepted (constants, a loop variable over `0..L`, a cast constant,
    /// a local of them).
    pub fn bounded(v: [f32; 8]) -> f32 {
        let mut s = v[L * 2 - 1] + v[(L * 2) % 8] + v[(L * (K as usize)) % 8];
        for i in 0..L {
            let j = i * 1000;
            s += (i * 3) as f32 + v[(j * 1000) % 8];
        }
        s
    }

    const W: usize = 8;
    const PIXELS: usize = W * W;
    const WORDS: usize = PIXELS * 4;
    #[allow(unused_parens)]
    const P: usize = (64);

    /// Constants computed from constants have known values too, and so do
    /// remainders and quotients of unsigned values, a loop from an
    /// unsigned start, and a constant minus a loop variable below it:
    /// accepted.
    pub fn computed(v: [f32; 8], a: u32, n: u32) -> f32 {
        let mut s = v[WORDS % 8] + v[(P * 2) % 8];
        for i in 0..PIXELS {
            s += (i * 3) as f32 + ((PIXELS - 1 - i) * 3) as f32;
        }
        for j in (a % 4) as usize..L {
            s += (j * 3) as f32;
        }
        s + ((a as usize % 4) * 3) as f32 + ((100 / (n as usize + 1)) * 3) as f32
    }

    /// Sums, differences, remainders and comparisons of indices agree: accepted.
    pub fn ok(v: [f32; 4], a: u32) -> f32 {
        let i = a as usize % 4;
        v[3 - i]
    }
}

fn main() {}
