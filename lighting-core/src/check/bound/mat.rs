//! Matrices with error bounds: `BMat2`, `BMat3`, `BMat4`, the bound twins of
//! glam's `Mat2`, `Mat3` and `Mat4` (columns `x_axis` ... `w_axis`).
//!
//! - Products by a vector are, lane by lane, the `dot` of a row with the
//!   vector: glam sums the columns left to right (its SIMD `Mat2` and `Mat4`
//!   in the same order, without fusing), WGSL in any order, and `dot`'s bound
//!   already holds for any order. Products of matrices are products by their
//!   columns, as glam and WGSL write them.
//! - `determinant` holds for any evaluation as a signed sum of products of
//!   entries (cofactor expansion along any row or column, glam's products of
//!   2x2 minors, the Leibniz sum of all `n!` products, fused or not): a
//!   term passes through at most `n - 1` roundings in its product and
//!   `n! - 1` in the sum (2, 7 and 26 for n = 2, 3, 4; a cofactor expansion
//!   takes fewer, Sarrus's rule for a 3x3 all 7), so the
//!   rounding error is at most that many units of the permanent of `|M|`;
//!   an entry's own error moves the result by at most the permanent of the
//!   absolute minor times that error. glam's scalar and SIMD `Mat4`
//!   determinants differ in their order, and both are covered.
//! - `transpose`, columns, negation: exact.

// Entries are indexed by column and row, as the formulas write them.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use super::{flag_domain, flag_domain_gpu, BVec2, BVec3, BVec4, B, F32_MIN_NORMAL};

const F32_HALF_ULP: f64 = 1.0 / 16_777_216.0; // 2^-24: correctly rounded
const F32_ULP: f64 = 1.0 / 8_388_608.0; // 2^-23: WGSL's either neighbour
const F64_HALF_ULP: f64 = 1.0 / 9_007_199_254_740_992.0; // 2^-53

/// Roundings a term of an `n x n` determinant passes through.
const fn roundings(n: usize) -> f64 {
    let mut terms = 1;
    let mut k = 2;
    while k <= n {
        terms *= k;
        k += 1;
    }
    ((n - 1) + (terms - 1)) as f64
}

/// The permanent of `a` restricted to rows `rows` and columns `cols` (the
/// sum of the absolute products over every permutation), and the product
/// of the entries below 1 and above 1 of the term furthest from 1.
fn permanent(a: &[[f64; 4]; 4], rows: &[usize], cols: &[usize]) -> (f64, f64, f64) {
    if rows.is_empty() {
        return (1.0, 1.0, 1.0);
    }
    let (r, rest) = (rows[0], &rows[1..]);
    let (mut sum, mut small, mut big) = (0.0, 1.0f64, 1.0f64);
    for (k, &c) in cols.iter().enumerate() {
        let x = a[c][r].abs();
        if x == 0.0 {
            continue;
        }
        let others: Vec<usize> = cols
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != k)
            .map(|(_, &c)| c)
            .collect();
        let (p, s, b) = permanent(a, rest, &others);
        if p == 0.0 {
            continue;
        }
        sum += x * p;
        small = small.min(s * x.min(1.0));
        big = big.max(b * x.max(1.0));
    }
    (sum, small, big)
}

/// The bound of a determinant whose value (evaluated in f64, glam's order)
/// is `v`, of the entries `e[column][row]` (the first `n` of each).
#[track_caller]
fn determinant(e: [[B; 4]; 4], n: usize, v: f64) -> B {
    let mut a = [[0.0f64; 4]; 4];
    for c in 0..n {
        for r in 0..n {
            a[c][r] = e[c][r].v;
        }
    }
    let all: Vec<usize> = (0..n).collect();
    let (per, small, big) = permanent(&a, &all, &all);
    // A partial product that may be subnormal (and flushed on the GPU) or
    // overflow takes the input outside the domain of the analysis.
    if per > 0.0 && small < F32_MIN_NORMAL {
        // Flushed on the GPU; the CPU keeps subnormals.
        flag_domain_gpu("a product of determinant entries may be subnormal", small);
    }
    if big > f32::MAX as f64 || per > f32::MAX as f64 {
        flag_domain("a product of determinant entries may overflow f32", big);
    }
    let k = roundings(n);
    let (mut ec, mut eg, mut ef) = (
        k * F32_HALF_ULP * per,
        k * F32_ULP * per,
        k * F64_HALF_ULP * per,
    );
    for c in 0..n {
        for r in 0..n {
            let rows: Vec<usize> = (0..n).filter(|&x| x != r).collect();
            let cols: Vec<usize> = (0..n).filter(|&x| x != c).collect();
            let (minor, _, _) = permanent(&a, &rows, &cols);
            ec += minor * e[c][r].ec;
            eg += minor * e[c][r].eg;
            ef += minor * e[c][r].ef;
        }
    }
    // The last roundings may land below the normal range: subnormal results
    // lose their relative precision, and the GPU may flush them.
    if v.abs() < F32_MIN_NORMAL * (1u64 << 24) as f64 {
        ec += F32_MIN_NORMAL;
        eg += F32_MIN_NORMAL;
    }
    // A partial sum of the terms may be subnormal and flushed even where
    // the terms and the result are normal: only where a term is below
    // 2^-102 (a difference of two f32 values of larger magnitude is a
    // multiple of their unit, 2^-125 or more). Every one of the `k`
    // roundings may then lose up to the smallest normal.
    if per > 0.0 && small < 2f64.powi(-102) {
        eg += k * F32_MIN_NORMAL;
    }
    B { v, ec, eg, ef }
}

macro_rules! bmat {
    ($name:ident, $col:ident, $n:expr, $mat:ty, $dmat:ty, [$($c:ident = $axis:ident),*]) => {
        /// A glam matrix with error bounds on every entry.
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $name { $(pub $c: $col),* }

        impl $name {
            pub const ZERO: $name = $name { $($c: $col::ZERO),* };
            pub const IDENTITY: $name = $name { $($c: $col::$axis),* };

            pub const fn from_cols($($c: $col),*) -> $name { $name { $($c),* } }

            /// An exact input (a kernel argument).
            #[track_caller]
            pub fn input(m: $mat) -> $name { $name { $($c: $col::input(m.$c)),* } }

            fn columns(self) -> [$col; $n] { [$(self.$c),*] }

            fn entries(self) -> [[B; 4]; 4] {
                let mut e = [[B::exact(0.0); 4]; 4];
                for (k, c) in [$(self.$c),*].into_iter().enumerate() {
                    e[k] = c.to_lanes();
                }
                e
            }

            fn from_entries(e: [[B; 4]; 4]) -> $name {
                let mut k = 0;
                $name { $($c: { let c = $col::from_lanes(e[k]); k += 1; let _ = k; c }),* }
            }

            /// The f64 values, as the f64 twin holds them.
            fn values(self) -> $dmat {
                let e = self.entries();
                let mut flat = [0.0f64; 16];
                for c in 0..$n {
                    for r in 0..$n {
                        flat[c * $n + r] = e[c][r].v;
                    }
                }
                <$dmat>::from_cols_slice(&flat[..$n * $n])
            }

            pub fn from_diagonal(d: $col) -> $name {
                let l = d.to_lanes();
                let mut e = [[B::exact(0.0); 4]; 4];
                for k in 0..$n {
                    e[k][k] = l[k];
                }
                $name::from_entries(e)
            }

            pub fn transpose(self) -> $name {
                let e = self.entries();
                let mut t = [[B::exact(0.0); 4]; 4];
                for c in 0..$n {
                    for r in 0..$n {
                        t[r][c] = e[c][r];
                    }
                }
                $name::from_entries(t)
            }

            #[track_caller]
            pub fn determinant(self) -> B {
                determinant(self.entries(), $n, self.values().determinant())
            }

            #[track_caller]
            pub fn col(self, index: usize) -> $col {
                match self.columns().get(index) {
                    Some(c) => *c,
                    None => panic!("index out of bounds: Mat{} has {} columns", $n, $n),
                }
            }

            /// Row `r`, as a vector.
            fn row(self, r: usize) -> $col {
                let e = self.entries();
                let mut row = [B::exact(0.0); 4];
                for c in 0..$n {
                    row[c] = e[c][r];
                }
                $col::from_lanes(row)
            }

            #[track_caller]
            pub fn mul_vec(self, v: $col) -> $col {
                let mut out = [B::exact(0.0); 4];
                for (r, o) in out.iter_mut().enumerate().take($n) {
                    *o = self.row(r).dot(v);
                }
                $col::from_lanes(out)
            }

            #[track_caller]
            pub fn mul_mat(self, o: $name) -> $name { $name { $($c: self.mul_vec(o.$c)),* } }

            #[track_caller]
            pub fn mul_scalar(self, s: B) -> $name { $name { $($c: self.$c * s),* } }
        }

        impl Mul<$col> for $name { type Output = $col; #[track_caller] fn mul(self, v: $col) -> $col { self.mul_vec(v) } }
        impl Mul for $name { type Output = $name; #[track_caller] fn mul(self, o: $name) -> $name { self.mul_mat(o) } }
        impl Mul<B> for $name { type Output = $name; #[track_caller] fn mul(self, s: B) -> $name { self.mul_scalar(s) } }
        impl Mul<$name> for B { type Output = $name; #[track_caller] fn mul(self, m: $name) -> $name { m.mul_scalar(self) } }
        impl Add for $name { type Output = $name; #[track_caller] fn add(self, o: $name) -> $name { $name { $($c: self.$c + o.$c),* } } }
        impl Sub for $name { type Output = $name; #[track_caller] fn sub(self, o: $name) -> $name { $name { $($c: self.$c - o.$c),* } } }
        impl Neg for $name { type Output = $name; fn neg(self) -> $name { $name { $($c: -self.$c),* } } }
        impl MulAssign for $name { #[track_caller] fn mul_assign(&mut self, o: $name) { *self = *self * o; } }
        impl MulAssign<B> for $name { #[track_caller] fn mul_assign(&mut self, s: B) { *self = *self * s; } }
        impl AddAssign for $name { #[track_caller] fn add_assign(&mut self, o: $name) { *self = *self + o; } }
        impl SubAssign for $name { #[track_caller] fn sub_assign(&mut self, o: $name) { *self = *self - o; } }
    };
}

/// A column of a bound matrix, as four lanes (the unused ones zero).
trait Column: Copy {
    fn to_lanes(self) -> [B; 4];
    fn from_lanes(l: [B; 4]) -> Self;
}
impl Column for BVec2 {
    fn to_lanes(self) -> [B; 4] {
        [self.x, self.y, B::exact(0.0), B::exact(0.0)]
    }
    fn from_lanes(l: [B; 4]) -> Self {
        BVec2::new(l[0], l[1])
    }
}
impl Column for BVec3 {
    fn to_lanes(self) -> [B; 4] {
        [self.x, self.y, self.z, B::exact(0.0)]
    }
    fn from_lanes(l: [B; 4]) -> Self {
        BVec3::new(l[0], l[1], l[2])
    }
}
impl Column for BVec4 {
    fn to_lanes(self) -> [B; 4] {
        [self.x, self.y, self.z, self.w]
    }
    fn from_lanes(l: [B; 4]) -> Self {
        BVec4::new(l[0], l[1], l[2], l[3])
    }
}

bmat!(
    BMat2,
    BVec2,
    2,
    glam::Mat2,
    glam::DMat2,
    [x_axis = X, y_axis = Y]
);
bmat!(
    BMat3,
    BVec3,
    3,
    glam::Mat3,
    glam::DMat3,
    [x_axis = X, y_axis = Y, z_axis = Z]
);
bmat!(
    BMat4,
    BVec4,
    4,
    glam::Mat4,
    glam::DMat4,
    [x_axis = X, y_axis = Y, z_axis = Z, w_axis = W]
);

impl BMat2 {
    #[track_caller]
    pub fn mul_vec2(self, v: BVec2) -> BVec2 {
        self.mul_vec(v)
    }
}
impl BMat3 {
    #[track_caller]
    pub fn mul_vec3(self, v: BVec3) -> BVec3 {
        self.mul_vec(v)
    }
}
impl BMat4 {
    #[track_caller]
    pub fn mul_vec4(self, v: BVec4) -> BVec4 {
        self.mul_vec(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m3(a: [f32; 9]) -> BMat3 {
        BMat3::input(glam::Mat3::from_cols_array(&a))
    }

    #[test]
    fn the_determinant_bound_holds_the_f32_evaluations_of_glam_and_of_other_orders() {
        let a = [1.0e3, 2.5, -3.25, 0.1, 7.0, 1.0e-2, 4.0, -6.0, 9.5];
        let m = glam::Mat3::from_cols_array(&a);
        let b = m3(a).determinant();
        let exact = glam::DMat3::from_cols_array(&a.map(|x| x as f64)).determinant();
        assert_eq!(b.v, exact);
        // glam's order, and the cofactor expansion along the first row (another order).
        let glam_f32 = m.determinant() as f64;
        let [c0, c1, c2] = [m.x_axis, m.y_axis, m.z_axis];
        let row = c0.x * (c1.y * c2.z - c2.y * c1.z) - c1.x * (c0.y * c2.z - c2.y * c0.z)
            + c2.x * (c0.y * c1.z - c1.y * c0.z);
        for got in [glam_f32, row as f64] {
            assert!((got - exact).abs() <= b.eg, "{got} vs {exact}: {b:?}");
        }
        assert!((glam_f32 - exact).abs() <= b.ec);
        // An entry's own error moves the determinant by at most its minor's permanent.
        let mut with_error = m3(a);
        with_error.x_axis.x.eg = 1.0;
        let moved = with_error.determinant().eg - b.eg;
        assert!(
            (moved - (7.0f64 * 9.5 + 6.0 * 1.0e-2)).abs() < 1e-6,
            "{moved}"
        );
    }

    #[test]
    fn products_are_the_rows_dot_the_vector_and_transpose_is_exact() {
        let m = m3([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        let v = BVec3::input(glam::Vec3::new(1.0, -1.0, 0.5));
        let r = m * v;
        // Column-major: row 0 is (1, 4, 7).
        assert_eq!(
            (r.x.v, r.y.v, r.z.v),
            (1.0 - 4.0 + 3.5, 2.0 - 5.0 + 4.0, 3.0 - 6.0 + 4.5)
        );
        let t = m.transpose();
        assert_eq!((t.x_axis.y.v, t.y_axis.x.v, t.z_axis.x.v), (4.0, 2.0, 3.0));
        assert_eq!(t.transpose(), m);
        let i = BMat3::IDENTITY * v;
        assert_eq!((i.x.v, i.y.v, i.z.v), (1.0, -1.0, 0.5));
        let d = BMat3::from_diagonal(BVec3::input(glam::Vec3::new(2.0, 3.0, 4.0)));
        assert_eq!(
            (d.x_axis.x.v, d.y_axis.y.v, d.z_axis.z.v, d.x_axis.y.v),
            (2.0, 3.0, 4.0, 0.0)
        );
        assert_eq!(d.determinant().v, 24.0);
    }

    #[test]
    fn subnormal_partial_products_are_outside_the_domain() {
        super::super::reset_flags();
        m3([1.0e-20, 0.0, 0.0, 0.0, 1.0e-20, 0.0, 0.0, 0.0, 1.0]).determinant();
        assert_eq!(super::super::flags().out_of_domain, 1);
        super::super::reset_flags();
        m3([2.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0]).determinant();
        assert_eq!(super::super::flags().out_of_domain, 0);
    }
}
