//! WGSL's f32 accuracy rules as acceptance intervals, read the way the WebGPU
//! conformance test suite reads them (its `floating_point.ts`: the intervals
//! that decide whether an implementation's result conforms). An independent
//! implementation, used to hold `lighting_core::bound`'s GPU bounds against
//! what a conforming GPU may return.
//!
//! The reading, in four rules (every function below applies them):
//!
//! - an input is each of its f32 neighbours (itself if it is an f32), plus 0
//!   where one of them is subnormal (a GPU may flush it);
//! - an operation is evaluated at each such candidate of each endpoint of its
//!   input intervals, and the result is the span; any candidate outside the
//!   operation's domain makes it [`Interval::ANY`], and so does a span that is
//!   not finite in f32;
//! - "correctly rounded" is either f32 neighbour of the exact result; "k ULP"
//!   is k ULP around each neighbour, in the ULP at that neighbour (2^-126 at
//!   or below 2^-126, where flushing is allowed); "absolute error e" is e
//!   around each neighbour;
//! - an inherited rule is the composition of the intervals of its formula.
//!
//! Values are f64 holding f32 values, as the suite's own arithmetic does.

/// The smallest normal f32, 2^-126.
pub const MIN_NORMAL: f64 = f32::MIN_POSITIVE as f64;
/// The largest finite f32.
pub const MAX: f64 = f32::MAX as f64;
/// The f32 nearest π (above π): the end of `sin` and `cos`'s domain.
pub const PI_F32: f64 = std::f32::consts::PI as f64;

/// A closed interval of accepted results; [`Interval::ANY`] accepts any value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    /// Any value (NaN and infinities included) is accepted.
    pub const ANY: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// The interval holding `x` alone.
    pub const fn point(x: f64) -> Interval {
        Interval { lo: x, hi: x }
    }

    /// Whether any value is accepted.
    pub fn is_any(self) -> bool {
        self.lo == f64::NEG_INFINITY && self.hi == f64::INFINITY
    }

    /// Both ends within f32's finite range.
    pub fn is_finite(self) -> bool {
        self.lo >= -MAX && self.hi <= MAX
    }

    /// The smallest interval holding both.
    pub fn span(self, o: Interval) -> Interval {
        Interval {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// Whether `x` lies inside.
    pub fn contains(self, x: f64) -> bool {
        self.is_any() || (self.lo <= x && x <= self.hi)
    }

    fn endpoints(self) -> Vec<f64> {
        if self.lo == self.hi {
            vec![self.lo]
        } else {
            vec![self.lo, self.hi]
        }
    }

    fn or_any(self) -> Interval {
        if self.is_finite() {
            self
        } else {
            Interval::ANY
        }
    }
}

fn span_all(items: impl IntoIterator<Item = Interval>) -> Interval {
    let mut out: Option<Interval> = None;
    for i in items {
        if i.is_any() {
            return Interval::ANY;
        }
        out = Some(match out {
            None => i,
            Some(o) => o.span(i),
        });
    }
    out.unwrap_or(Interval::ANY)
}

/// Whether `x` is an f32 value.
pub fn is_f32(x: f64) -> bool {
    (x as f32) as f64 == x
}

/// Below 2^-126 in magnitude, 0 included: a value a GPU may flush.
pub fn is_subnormal(x: f64) -> bool {
    x > -MIN_NORMAL && x < MIN_NORMAL
}

fn flush(x: f64) -> f64 {
    if is_subnormal(x) {
        0.0
    } else {
        x
    }
}

fn next_up(x: f32) -> f32 {
    x.next_up()
}

fn next_down(x: f32) -> f32 {
    x.next_down()
}

/// The f32 values nearest `x`: itself if it is one, else the neighbours
/// below and above (subnormals kept; above f32::MAX, MAX and infinity).
pub fn neighbours(x: f64) -> Vec<f64> {
    if x.is_nan() {
        return vec![f64::NAN];
    }
    if is_f32(x) {
        return vec![x];
    }
    let limit = 2f64.powi(128);
    if x > MAX {
        return if x < limit {
            vec![MAX, f64::INFINITY]
        } else {
            vec![f64::INFINITY]
        };
    }
    if x < -MAX {
        return if x > -limit {
            vec![f64::NEG_INFINITY, -MAX]
        } else {
            vec![f64::NEG_INFINITY]
        };
    }
    let f = x as f32;
    if (f as f64) < x {
        vec![f as f64, next_up(f) as f64]
    } else {
        vec![next_down(f) as f64, f as f64]
    }
}

/// Each neighbour of `x`, and 0 where one is subnormal.
pub fn candidates(x: f64) -> Vec<f64> {
    let mut c = neighbours(x);
    if c.iter().any(|&v| is_subnormal(v)) && !c.contains(&0.0) {
        c.push(0.0);
    }
    c
}

/// The ULP of an f32 value `c` as the suite measures it: the smaller gap to
/// its neighbours, 2^-126 for a subnormal or zero (flushing allowed), 2^104
/// at or beyond f32::MAX.
pub fn one_ulp(c: f64) -> f64 {
    if is_subnormal(c) {
        return MIN_NORMAL;
    }
    if c.abs() >= MAX {
        return 2f64.powi(104);
    }
    let f = c as f32;
    let below = c - next_down(f) as f64;
    let above = next_up(f) as f64 - c;
    below.min(above)
}

/// Correctly rounded: either f32 neighbour of the exact `x` (and 0 where one
/// is subnormal).
pub fn correctly_rounded(x: f64) -> Interval {
    span_all(candidates(x).into_iter().map(Interval::point)).or_any()
}

/// `k` ULP around each neighbour of the exact `x` (any value where `k`
/// itself is beyond f32's range, as for `exp` of -3e38).
pub fn ulp_interval(x: f64, k: f64) -> Interval {
    if k > MAX {
        return Interval::ANY;
    }
    span_all(candidates(x).into_iter().map(|c| {
        let u = k * one_ulp(c);
        let (b, e) = (c - u, c + u);
        Interval {
            lo: b.min(flush(b)),
            hi: e.max(flush(e)),
        }
    }))
    .or_any()
}

/// Absolute error `e` around each neighbour of the exact `x`.
pub fn absolute_interval(x: f64, e: f64) -> Interval {
    span_all(candidates(x).into_iter().map(|c| {
        if c.abs() > MAX || c.is_nan() {
            Interval::ANY
        } else {
            Interval {
                lo: c - e,
                hi: c + e,
            }
        }
    }))
    .or_any()
}

type Domain = fn(f64) -> bool;

/// An operation of one argument over an interval: at each candidate of each
/// endpoint, inside `domain`.
pub fn unary(x: Interval, domain: Option<Domain>, f: impl Fn(f64) -> Interval) -> Interval {
    if !x.is_finite() {
        return Interval::ANY;
    }
    let mut parts = Vec::new();
    for e in x.endpoints() {
        for c in candidates(e) {
            if domain.is_some_and(|d| !d(c)) {
                return Interval::ANY;
            }
            parts.push(f(c));
        }
    }
    span_all(parts).or_any()
}

/// An operation of two arguments over intervals: at each pair of
/// candidates of their endpoints, inside the domains.
pub fn binary(
    x: Interval,
    y: Interval,
    domains: (Option<Domain>, Option<Domain>),
    f: impl Fn(f64, f64) -> Interval,
) -> Interval {
    if !x.is_finite() || !y.is_finite() {
        return Interval::ANY;
    }
    let mut parts = Vec::new();
    for a in x.endpoints() {
        for ca in candidates(a) {
            if domains.0.is_some_and(|d| !d(ca)) {
                return Interval::ANY;
            }
            for b in y.endpoints() {
                for cb in candidates(b) {
                    if domains.1.is_some_and(|d| !d(cb)) {
                        return Interval::ANY;
                    }
                    parts.push(f(ca, cb));
                }
            }
        }
    }
    span_all(parts).or_any()
}

/// The suite's `greaterThanZeroInterval`, [2^-149, f32::MAX]: a subnormal
/// leaves it through the 0 among its candidates.
fn positive(c: f64) -> bool {
    (f64::from(f32::from_bits(1))..=MAX).contains(&c)
}

fn divisor(c: f64) -> bool {
    (MIN_NORMAL..=2f64.powi(126)).contains(&c.abs())
}

fn finite(c: f64) -> bool {
    c.abs() <= MAX
}

/// The builtins and operators, on intervals.
pub mod op {
    use super::*;

    pub fn add(x: Interval, y: Interval) -> Interval {
        binary(x, y, (None, None), |a, b| correctly_rounded(a + b))
    }
    pub fn sub(x: Interval, y: Interval) -> Interval {
        binary(x, y, (None, None), |a, b| correctly_rounded(a - b))
    }
    pub fn mul(x: Interval, y: Interval) -> Interval {
        binary(x, y, (None, None), |a, b| correctly_rounded(a * b))
    }
    /// 2.5 ULP for |y| in [2^-126, 2^126].
    pub fn div(x: Interval, y: Interval) -> Interval {
        if y.lo <= 0.0 && y.hi >= 0.0 {
            return Interval::ANY;
        }
        binary(x, y, (Some(finite), Some(divisor)), |a, b| {
            ulp_interval(a / b, 2.5)
        })
    }
    pub fn neg(x: Interval) -> Interval {
        unary(x, None, |a| correctly_rounded(-a))
    }
    pub fn abs(x: Interval) -> Interval {
        unary(x, None, |a| correctly_rounded(a.abs()))
    }
    fn pick(x: Interval, y: Interval, f: fn(f64, f64) -> f64) -> Interval {
        binary(x, y, (None, None), |a, b| {
            if is_subnormal(a) && is_subnormal(b) {
                correctly_rounded(a.min(b)).span(correctly_rounded(a.max(b)))
            } else {
                correctly_rounded(f(a, b))
            }
        })
    }
    pub fn min(x: Interval, y: Interval) -> Interval {
        pick(x, y, f64::min)
    }
    pub fn max(x: Interval, y: Interval) -> Interval {
        pick(x, y, f64::max)
    }
    /// `min(max(x, lo), hi)`.
    pub fn clamp(x: Interval, lo: Interval, hi: Interval) -> Interval {
        min(max(x, lo), hi)
    }
    /// 2 ULP, for x > 0.
    pub fn inverse_sqrt(x: Interval) -> Interval {
        unary(x, Some(positive), |a| ulp_interval(1.0 / a.sqrt(), 2.0))
    }
    /// Inherited from `1 / inverseSqrt(x)`.
    pub fn sqrt(x: Interval) -> Interval {
        div(Interval::point(1.0), inverse_sqrt(x))
    }
    /// 3 + 2|x| ULP.
    pub fn exp(x: Interval) -> Interval {
        unary(x, None, |a| ulp_interval(a.exp(), 3.0 + 2.0 * a.abs()))
    }
    /// 3 + 2|x| ULP.
    pub fn exp2(x: Interval) -> Interval {
        unary(x, None, |a| ulp_interval(a.exp2(), 3.0 + 2.0 * a.abs()))
    }
    fn log_with(x: Interval, f: fn(f64) -> f64) -> Interval {
        unary(x, Some(positive), |a| {
            if (0.5..=2.0).contains(&a) {
                absolute_interval(f(a), 2f64.powi(-21))
            } else {
                ulp_interval(f(a), 3.0)
            }
        })
    }
    /// 2^-21 absolute on [0.5, 2], 3 ULP outside, for x > 0.
    pub fn ln(x: Interval) -> Interval {
        log_with(x, f64::ln)
    }
    /// As `ln`.
    pub fn log2(x: Interval) -> Interval {
        log_with(x, f64::log2)
    }
    /// Inherited from `exp2(y * log2(x))`.
    pub fn pow(x: Interval, y: Interval) -> Interval {
        exp2(mul(y, log2(x)))
    }
    /// The WGSL helper for Rust's `f32::powf`, at exact operands: zeros,
    /// infinities, 1 and negative bases decided on the bits (exact), WGSL's
    /// `pow` for |x|^y (negated for a negative base and an odd exponent).
    pub fn rs_powf(x: f32, y: f32) -> Interval {
        let (xv, yv) = (x as f64, y as f64);
        if y == 0.0 || x == 1.0 {
            return Interval::point(1.0);
        }
        if x == 0.0 {
            return if y > 0.0 {
                Interval::point(0.0)
            } else {
                Interval::ANY
            };
        }
        if x < 0.0 {
            if yv.fract() != 0.0 {
                return Interval::ANY;
            }
            let m = pow(Interval::point(-xv), Interval::point(yv));
            let odd = yv.abs() < 2f64.powi(24) && (yv as i64) % 2 != 0;
            return if odd { neg(m) } else { m };
        }
        pow(Interval::point(xv), Interval::point(yv))
    }
    /// The WGSL helper for Rust's `f32::atan2`, at exact operands: a zero
    /// y or x decided on the bits (the f32 literals it returns), WGSL's
    /// `atan2` for the rest.
    pub fn rs_atan2(y: f32, x: f32) -> Interval {
        let sign = if y.is_sign_negative() { -1.0 } else { 1.0 };
        if x == 0.0 {
            return Interval::point(sign * std::f32::consts::FRAC_PI_2 as f64);
        }
        if y == 0.0 {
            let r = if x.is_sign_negative() { PI_F32 } else { 0.0 };
            return Interval::point(sign * r);
        }
        atan2(Interval::point(y as f64), Interval::point(x as f64))
    }
    fn trig(x: Interval, f: fn(f64) -> f64) -> Interval {
        unary(x, Some(|a| a.abs() <= PI_F32), |a| {
            absolute_interval(f(a), 2f64.powi(-11))
        })
    }
    /// 2^-11 absolute on [-π, π] (the f32 π).
    pub fn sin(x: Interval) -> Interval {
        trig(x, f64::sin)
    }
    /// 2^-11 absolute on [-π, π] (the f32 π).
    pub fn cos(x: Interval) -> Interval {
        trig(x, f64::cos)
    }
    /// Inherited from `sin(x) / cos(x)`.
    pub fn tan(x: Interval) -> Interval {
        div(sin(x), cos(x))
    }
    /// 4096 ULP.
    pub fn atan(x: Interval) -> Interval {
        unary(x, None, |a| ulp_interval(a.atan(), 4096.0))
    }
    /// 4096 ULP, for a normal non-zero y and |x| in [2^-126, 2^126].
    pub fn atan2(y: Interval, x: Interval) -> Interval {
        if y.lo <= 0.0 && y.hi >= 0.0 {
            return Interval::ANY;
        }
        let normal = |c: f64| (MIN_NORMAL..=MAX).contains(&c.abs());
        binary(y, x, (Some(normal), Some(divisor)), |b, a| {
            let mut r = (b / a).atan();
            if a < 0.0 && b > 0.0 {
                r += std::f64::consts::PI;
            } else if a < 0.0 {
                r -= std::f64::consts::PI;
            }
            ulp_interval(r, 4096.0)
        })
    }
    fn inv_trig(
        x: Interval,
        f: fn(f64) -> f64,
        e: f64,
        inherited: fn(f64) -> Interval,
    ) -> Interval {
        unary(x, Some(|a| a.abs() <= 1.0), |a| {
            inherited(a).span(absolute_interval(f(a), e))
        })
    }
    /// The worse of 6.81e-5 absolute and `atan2(x, sqrt(1 - x x))`.
    pub fn asin(x: Interval) -> Interval {
        inv_trig(x, f64::asin, 6.81e-5, |a| {
            let p = Interval::point(a);
            let s = sqrt(sub(Interval::point(1.0), mul(p, p)));
            atan2(p, s)
        })
    }
    /// The worse of 6.77e-5 absolute and `atan2(sqrt(1 - x x), x)`.
    pub fn acos(x: Interval) -> Interval {
        inv_trig(x, f64::acos, 6.77e-5, |a| {
            let p = Interval::point(a);
            let s = sqrt(sub(Interval::point(1.0), mul(p, p)));
            atan2(s, p)
        })
    }
    /// Inherited from `(exp(x) - exp(-x)) * 0.5`.
    pub fn sinh(x: Interval) -> Interval {
        mul(sub(exp(x), exp(neg(x))), Interval::point(0.5))
    }
    /// Inherited from `(exp(x) + exp(-x)) * 0.5`.
    pub fn cosh(x: Interval) -> Interval {
        mul(add(exp(x), exp(neg(x))), Interval::point(0.5))
    }
    /// Inherited from `sinh(x) / cosh(x)`.
    pub fn tanh(x: Interval) -> Interval {
        div(sinh(x), cosh(x))
    }
    pub fn floor(x: Interval) -> Interval {
        unary(x, None, |a| correctly_rounded(a.floor()))
    }
    pub fn ceil(x: Interval) -> Interval {
        unary(x, None, |a| correctly_rounded(a.ceil()))
    }
    pub fn trunc(x: Interval) -> Interval {
        unary(x, None, |a| correctly_rounded(a.trunc()))
    }
    /// Halfway cases to even.
    pub fn round(x: Interval) -> Interval {
        unary(x, None, |a| correctly_rounded(a.round_ties_even()))
    }
    /// Inherited from `x * y + z` (two roundings).
    pub fn fma(x: Interval, y: Interval, z: Interval) -> Interval {
        add(mul(x, y), z)
    }

    /// A vector: one interval per component.
    pub type V = Vec<Interval>;

    /// Component-wise.
    pub fn vsub(a: &V, b: &V) -> V {
        a.iter().zip(b).map(|(x, y)| sub(*x, *y)).collect()
    }

    /// The products summed in every order (each a left-to-right sum of
    /// correctly rounded additions), spanned.
    pub fn dot(a: &V, b: &V) -> Interval {
        let p: V = a.iter().zip(b).map(|(x, y)| mul(*x, *y)).collect();
        let mut orders = vec![vec![]];
        for i in 0..p.len() {
            let mut next = Vec::new();
            for o in &orders {
                for k in 0..=o.len() {
                    let mut n: Vec<usize> = o.clone();
                    n.insert(k, i);
                    next.push(n);
                }
            }
            orders = next;
        }
        span_all(orders.into_iter().map(|o| {
            let mut acc = p[o[0]];
            for &i in &o[1..] {
                acc = add(acc, p[i]);
            }
            acc
        }))
    }
    /// Inherited from `sqrt(dot(v, v))`.
    pub fn length(a: &V) -> Interval {
        sqrt(dot(a, a))
    }
    /// Inherited from `length(a - b)`.
    pub fn distance(a: &V, b: &V) -> Interval {
        length(&vsub(a, b))
    }
    /// Inherited from `v / length(v)`; a component that accepts any value
    /// makes every component accept any value.
    pub fn normalize(a: &V) -> V {
        let l = length(a);
        let out: V = a.iter().map(|x| div(*x, l)).collect();
        if out.iter().any(|i| i.is_any()) {
            vec![Interval::ANY; a.len()]
        } else {
            out
        }
    }
}
