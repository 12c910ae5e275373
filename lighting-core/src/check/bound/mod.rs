//! Running error bounds: the acceptance interval of every result, per input.
//!
//! `#[light_model]` emits a third twin of each function (beside the f32 code
//! and the f64 twin) in which `f32` becomes [`B`] and `VecN` becomes
//! [`BVec2`]/[`BVec3`]/[`BVec4`]. A [`B`] carries the value (in f64) and three
//! first-order error bounds, propagated operation by operation (Wilkinson's
//! running error analysis):
//!
//! - `ec`: how far the CPU's f32 evaluation may be from the exact result
//!   (IEEE 754: `+ - * / sqrt` correctly rounded, 0.5 ULP; libm's
//!   transcendental functions 1 ULP, the inverse trigonometric ones and
//!   `tan` 2, the hyperbolic ones 3, from glibc's measured errors);
//! - `eg`: how far a GPU's f32 evaluation may be, by the WGSL accuracy rules
//!   (WGSL §15.7.2) as the WebGPU conformance suite (CTS) reads them, so
//!   that a GPU that passes the CTS never leaves the bound: every operation's
//!   exact result, over the values its operands may hold on the GPU, is taken
//!   as each of its f32 neighbours, and 0 where one is subnormal; the rule
//!   applies around each ("correctly rounded": the neighbour itself; "k
//!   ULP": k ULP at that neighbour, 2^-126 at or below 2^-126; "absolute
//!   error": around each), and the ends are rounded outward to f32, as the
//!   next operation reads them (`accepted`, mirroring the CTS's
//!   `correctlyRoundedInterval`, `ulpInterval`, `absoluteErrorInterval` and
//!   `roundAndFlushScalarToInterval`). `+ - *` correctly rounded; division
//!   2.5 ULP for |y| in [2^-126, 2^126]; `sqrt` inherited from
//!   `1/inverseSqrt` (2 ULP, x > 0: undefined at 0 and subnormals); `exp`
//!   3+2|x| ULP; `log` 2^-21 absolute on [0.5, 2] else 3 ULP (x > 0);
//!   `sin`/`cos` 2^-11 absolute on [-π, π] (the f32 π, above π); `atan`/
//!   `atan2` 4096 ULP (atan2: y normal and non-zero, |x| in [2^-126,
//!   2^126]); `pow` inherited from `exp2(y * log2(x))`; `asin`/`acos` the
//!   span of an absolute error and their inherited `atan2` formula; `tanh`
//!   inherited from `sinh / cosh`; `min`/`max` of two subnormals (0
//!   included) either operand; everything else inherited from its formula;
//!   fusing into fma is never less accurate, so it stays inside the bound;
//!   `dot` (and `length`, `distance`, `normalize`, `reflect`) gets a bound
//!   that holds for any order of its sum; chains of scalar operators are
//!   taken in source order, as naga emits them without reassociation flags.
//!   Where the CTS accepts any value (outside a domain, or past f32's range),
//!   the lane is flagged, not bounded, unless the WGSL helper the macro
//!   writes decides the case on the bits (`rs_powf`, `rs_atan2`,
//!   `rs_normalize_or_zero`);
//! - `ef`: how far the f64 twin may be (0.5 ULP of f64 per operation).
//!
//! The parity harness accepts a CPU-vs-GPU difference up to `ec + eg`, a
//! GPU-vs-f64 one up to `eg + ef`, and so on: bounds derived from the rules,
//! not tuned epsilons. Where an input sits so close to a branch or a
//! discontinuity (`if a < b`, `floor`, `as i32`) that the errors could send an
//! evaluation the other way, or outside an operation's WGSL domain, the lane
//! is flagged and reported instead of asserted.

mod mat;
mod swizzles;

pub use mat::{BMat2, BMat3, BMat4};

use std::cell::Cell;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

/// A place in the model's source: where an operation is called.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Site {
    pub file: &'static str,
    pub line: u32,
    pub column: u32,
}

thread_local! {
    /// Attribution: round only the result of the operation at this site to
    /// f32 (every other operation keeps its f64 value).
    static ROUND_AT: Cell<Option<Site>> = const { Cell::new(None) };
    /// Attribution: the sites of the rounding operations evaluated, once
    /// each, in order of first use.
    static SITES: std::cell::RefCell<Option<Vec<Site>>> = const { std::cell::RefCell::new(None) };
}

/// Runs `f` with the twin's values exact (f64) except the results of the
/// operations at `site`, rounded to f32 (`None`: none rounded), and returns
/// its result with the sites of every rounding operation it evaluated
/// (error attribution: what rounding at one place does to the output).
pub fn with_rounding_at<T>(site: Option<Site>, f: impl FnOnce() -> T) -> (T, Vec<Site>) {
    let before = ROUND_AT.with(|c| c.replace(site));
    let sites_before = SITES.with(|s| s.replace(Some(Vec::new())));
    let out = f();
    ROUND_AT.with(|c| c.set(before));
    let sites = SITES.with(|s| s.replace(sites_before)).unwrap_or_default();
    (out, sites)
}

/// The attribution hook of every rounding operation (`rounded`).
#[track_caller]
fn attribution_hook(r: f64) -> f64 {
    let at = std::panic::Location::caller();
    let site = Site {
        file: at.file(),
        line: at.line(),
        column: at.column(),
    };
    SITES.with(|s| {
        if let Some(v) = s.borrow_mut().as_mut() {
            if !v.contains(&site) {
                v.push(site);
            }
        }
    });
    if ROUND_AT.with(|c| c.get()) == Some(site) {
        (r as f32) as f64
    } else {
        r
    }
}

thread_local! {
    static AMBIGUOUS: Cell<u32> = const { Cell::new(0) };
    static OUT_OF_DOMAIN: Cell<u32> = const { Cell::new(0) };
    static GPU_ONLY: Cell<u32> = const { Cell::new(0) };
}

/// What the running analysis noticed during one evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Flags {
    /// Comparisons or discontinuities the error bounds straddle.
    pub ambiguous: u32,
    /// Operations outside their WGSL accuracy domain (f32 overflow,
    /// `sin` beyond [-π, π], `pow` of a non-positive base, ...).
    pub out_of_domain: u32,
    /// Of `out_of_domain`, those outside WGSL's accuracy domain alone
    /// (`sin` beyond [-π, π], division by a subnormal, a subnormal the GPU
    /// may flush): the CPU's and the f64 twin's results are still bounded,
    /// and the CPU checks hold them to it.
    pub gpu_only: u32,
}

impl Flags {
    /// No flag touches the CPU and f64 results: held to their bounds.
    pub fn cpu_bounded(&self) -> bool {
        self.ambiguous == 0 && self.out_of_domain == self.gpu_only
    }

    /// No flag at all: every side held to its bound.
    pub fn bounded(&self) -> bool {
        self.ambiguous == 0 && self.out_of_domain == 0
    }
}

/// Clears the flags (call before evaluating one input).
pub fn reset_flags() {
    AMBIGUOUS.with(|c| c.set(0));
    OUT_OF_DOMAIN.with(|c| c.set(0));
    GPU_ONLY.with(|c| c.set(0));
    REASONS.with(|r| r.borrow_mut().clear());
}

/// The flags raised since the last [`reset_flags`].
pub fn flags() -> Flags {
    Flags {
        ambiguous: AMBIGUOUS.with(|c| c.get()),
        out_of_domain: OUT_OF_DOMAIN.with(|c| c.get()),
        gpu_only: GPU_ONLY.with(|c| c.get()),
    }
}

/// Why an input was not held to a bound: the operation, where the model
/// calls it (the bound twin carries the model's spans, so this is the
/// user's source line), and the offending operand.
#[derive(Clone, Debug, PartialEq)]
pub struct Reason {
    /// `true`: ambiguous (a branch or discontinuity too close to call);
    /// `false`: outside an operation's WGSL accuracy domain.
    pub ambiguous: bool,
    pub why: &'static str,
    pub file: &'static str,
    pub line: u32,
    pub column: u32,
    /// The operand that decided it (as the f64 analysis sees it).
    pub operand: f64,
}

impl std::fmt::Display for Reason {
    #[track_caller]
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: {} at {}:{}:{} (operand {:e})",
            if self.ambiguous {
                "ambiguous"
            } else {
                "out of domain"
            },
            self.why,
            self.file,
            self.line,
            self.column,
            self.operand
        )
    }
}

/// Reasons kept per evaluation (the counts are exact beyond it).
const MAX_REASONS: usize = 8;

thread_local! {
    static REASONS: std::cell::RefCell<Vec<Reason>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// The reasons recorded since the last [`reset_flags`] (at most 8, first first).
pub fn reasons() -> Vec<Reason> {
    REASONS.with(|r| r.borrow().clone())
}

#[track_caller]
fn record(ambiguous: bool, why: &'static str, operand: f64) {
    let at = std::panic::Location::caller();
    REASONS.with(|r| {
        let mut r = r.borrow_mut();
        if r.len() < MAX_REASONS {
            r.push(Reason {
                ambiguous,
                why,
                file: at.file(),
                line: at.line(),
                column: at.column(),
                operand,
            });
        }
    });
}

#[track_caller]
fn flag_ambiguous(why: &'static str, operand: f64) {
    AMBIGUOUS.with(|c| c.set(c.get() + 1));
    record(true, why, operand);
}

#[track_caller]
fn flag_domain(why: &'static str, operand: f64) {
    OUT_OF_DOMAIN.with(|c| c.set(c.get() + 1));
    record(false, why, operand);
}

/// `f()` with the ambiguity flags it raises taken back (its domain flags
/// stay).
fn without_ambiguity<T>(f: impl FnOnce() -> T) -> T {
    let before = AMBIGUOUS.with(|c| c.get());
    let kept = REASONS.with(|r| r.borrow().len());
    let out = f();
    AMBIGUOUS.with(|c| c.set(before));
    REASONS.with(|r| {
        let mut r = r.borrow_mut();
        let mut k = 0;
        r.retain(|x| {
            k += 1;
            k <= kept || !x.ambiguous
        });
    });
    out
}

/// [`flag_domain`] for a domain that only WGSL's accuracy rules limit.
#[track_caller]
fn flag_domain_gpu(why: &'static str, operand: f64) {
    GPU_ONLY.with(|c| c.set(c.get() + 1));
    flag_domain(why, operand);
}

const F32_MIN_NORMAL: f64 = 1.175_494_350_822_287_5e-38;
/// One ULP of a normal f32 is at most this fraction of its magnitude.
const F32_REL_ULP: f64 = 1.0 / 8_388_608.0; // 2^-23
/// The f32 nearest π, which lies above π: the end of WGSL's accuracy
/// domain of `sin` and `cos` (the CTS's `negPiToPiInterval`).
const F32_PI: f64 = std::f32::consts::PI as f64;

/// 2^e, exactly, for every e from -1074 to 1023 (`powi` multiplies, and in
/// an unoptimised build its result below 2^-1022 underflows to 0).
///
/// ```
/// use lighting_core::bound::pow2;
/// assert_eq!(pow2(-1074), f64::from_bits(1));
/// assert_eq!(pow2(10), 1024.0);
/// ```
pub const fn pow2(e: i32) -> f64 {
    if e < -1074 {
        0.0
    } else if e < -1022 {
        f64::from_bits(1u64 << (e + 1074))
    } else if e > 1023 {
        f64::INFINITY
    } else {
        f64::from_bits(((e + 1023) as u64) << 52)
    }
}

/// The binary exponent of a finite, non-zero `a`: `a` in [2^e, 2^(e+1)).
fn exponent(a: f64) -> i32 {
    let e = a.log2().floor() as i32;
    // log2 may round up at exact powers of two from below.
    if pow2(e) > a {
        e - 1
    } else {
        e
    }
}

/// The spacing of f32 values at `r` (the ULP at `r`).
pub fn ulp32(r: f64) -> f64 {
    let a = r.abs();
    if !a.is_finite() {
        return f64::INFINITY;
    }
    if a < F32_MIN_NORMAL {
        return pow2(-149);
    }
    pow2(exponent(a) - 23)
}

/// The ULP the WebGPU conformance suite measures a GPU's result in
/// (`oneULPF32` in the CTS's `math.ts`, in its flush mode): 2^-126 for a
/// value below 2^-126, since a GPU may flush it to zero (WGSL §15.7.2
/// "Floating Point Accuracy"); otherwise the smaller of the gaps to an
/// f32's neighbours (at a power of two, the gap below).
///
/// ```
/// use lighting_core::bound::ulp32_flush;
/// assert_eq!(ulp32_flush(1.0e-40), f32::MIN_POSITIVE as f64);
/// assert_eq!(ulp32_flush(1.0), (f32::EPSILON / 2.0) as f64);
/// assert_eq!(ulp32_flush(1.5), f32::EPSILON as f64);
/// ```
pub fn ulp32_flush(r: f64) -> f64 {
    let a = r.abs();
    if a < F32_MIN_NORMAL {
        return F32_MIN_NORMAL;
    }
    if a >= f32::MAX as f64 {
        return pow2(104);
    }
    let f = f32_down(a);
    let below = f - (f as f32).next_down() as f64;
    let above = (f as f32).next_up() as f64 - f;
    if f == a {
        below.min(above)
    } else {
        above
    }
}

/// The largest f32 at or below `x` (-inf below -f32::MAX).
fn f32_down(x: f64) -> f64 {
    if x.is_nan() {
        return x;
    }
    let f = x as f32;
    if f as f64 > x {
        f.next_down() as f64
    } else {
        f as f64
    }
}

/// The smallest f32 at or above `x` (inf above f32::MAX).
fn f32_up(x: f64) -> f64 {
    -f32_down(-x)
}

/// A GPU operation's accuracy in WGSL §15.7.2 terms.
#[derive(Clone, Copy, Debug)]
enum Rule {
    /// Correctly rounded: either f32 neighbour (`correctlyRoundedInterval`).
    Rounded,
    /// k ULP (`ulpInterval`).
    Ulps(f64),
    /// An absolute error (`absoluteErrorInterval`).
    Absolute(f64),
}

/// What a conforming GPU may return for an operation whose exact result,
/// over the values its operands may hold on the GPU, lies in [lo, hi]: the
/// CTS's reading of the rule. Each end is taken as each of its f32
/// neighbours, and 0 where one is subnormal (flushing); the rule applies
/// around each (k ULP in the ULP at that neighbour, [`ulp32_flush`]); and
/// the ends of the result are rounded outward to f32, as the next
/// operation reads them (`roundAndFlushScalarToInterval`).
fn accepted(lo: f64, hi: f64, rule: Rule) -> (f64, f64) {
    let (mut a, mut b) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in [lo, hi] {
        let (d, u) = (f32_down(x), f32_up(x));
        let flushable = d.abs() < F32_MIN_NORMAL || u.abs() < F32_MIN_NORMAL;
        for c in [d, u, if flushable { 0.0 } else { d }] {
            let (l, h) = match rule {
                Rule::Rounded => (c, c),
                Rule::Ulps(k) => {
                    let e = k * ulp32_flush(c);
                    (c - e, c + e)
                }
                Rule::Absolute(e) => (c - e, c + e),
            };
            a = a.min(l);
            b = b.max(h);
        }
    }
    let (mut a, mut b) = (f32_down(a), f32_up(b));
    if a.abs() < F32_MIN_NORMAL {
        a = a.min(0.0);
    }
    if b.abs() < F32_MIN_NORMAL {
        b = b.max(0.0);
    }
    (a, b)
}

/// The GPU bound of an operation with exact result `r`, whose exact value
/// over the GPU's operands may lie `p` away, under `rule`.
fn gpu_bound(r: f64, p: f64, rule: Rule) -> f64 {
    let (a, b) = accepted(r - p, r + p, rule);
    (r - a).max(b - r)
}

/// The spacing of f64 values at `r`.
pub fn ulp64(r: f64) -> f64 {
    let a = r.abs();
    if !a.is_finite() {
        return f64::INFINITY;
    }
    if a < f64::MIN_POSITIVE {
        return pow2(-1074);
    }
    pow2(exponent(a) - 52)
}

/// A value with first-order error bounds for the CPU, the GPU and the f64 twin.
#[derive(Clone, Copy, Debug, Default)]
pub struct B {
    /// The value, evaluated in f64.
    pub v: f64,
    /// Bound on |CPU f32 result - exact|.
    pub ec: f64,
    /// Bound on |GPU f32 result - exact| under the WGSL accuracy rules.
    pub eg: f64,
    /// Bound on |f64 twin - exact|.
    pub ef: f64,
}

/// The CPU's libm accuracy in ULPs (of f32 for the function, of f64 for
/// the twin): 1 for `exp`, `ln`, `powf`, `sin`, `cos` (glibc's tables);
/// more for these, measured against f64 results on glibc 2.36 (200,000
/// inputs each): `atan2f` 1.41 ULP (`atan2f(1.5833367, 6.2591214)`;
/// `tanf`, `asinf`, `acosf`, `atanf` below 0.92), so 2 for the inverse
/// trigonometric functions and `tan`; `tanhf` 2.10
/// (`tanhf(0.23472679)`), `sinhf` 1.62, `coshf` 1.003, so 3 for the
/// hyperbolic ones, with room for other platforms' libms.
const LIBM_ULPS: f64 = 1.0;
const LIBM_INV_TRIG_ULPS: f64 = 2.0;
const LIBM_HYPERBOLIC_ULPS: f64 = 3.0;

/// Rounding added by one operation with result `r`: CPU `cpu_ulps` of f32,
/// f64 `f64_ulps` of f64, and on the GPU the WGSL rule `gpu_ulps`: 0 for
/// none (an exact result, or a bound the caller derives), 1 for correctly
/// rounded (either f32 neighbour, the CTS's `correctlyRoundedInterval`),
/// more for k ULP (`ulpInterval`), as [`accepted`] reads them.
#[track_caller]
fn rounded(r: f64, prop: [f64; 3], cpu_ulps: f64, gpu_ulps: f64, f64_ulps: f64) -> B {
    let r = attribution_hook(r);
    if r.is_nan() {
        flag_domain(
            "the result is NaN (0 / 0, inf - inf, 0 * inf, or a NaN operand)",
            r,
        );
    } else if r.is_infinite() || r.abs() > f32::MAX as f64 {
        flag_domain("the result overflows f32", r);
    }
    // An error bound that is no longer finite (or NaN, from 0 * inf) means the
    // first-order analysis no longer holds: the input is outside the domain
    // where a bound can be given.
    let prop = prop.map(|p| if p.is_finite() { p } else { f64::INFINITY });
    if prop[0].is_infinite() || prop[2].is_infinite() {
        flag_domain("the first-order error bound is not finite", r);
    } else if prop[1].is_infinite() {
        flag_domain_gpu("the first-order WGSL error bound is not finite", r);
    }
    // Each side rounds the value it holds, which may be up to its bound
    // away from `r` (and in a larger binade): its unit is taken there.
    let u = ulp32(r);
    let unit = |side: usize| ulp32(r.abs() + prop[side]).max(u);
    let eg = if gpu_ulps == 0.0 {
        // No rounding of its own: a subnormal result may still be flushed.
        // An exact GPU result is `r` itself: flushing loses at most |r|
        // (nothing for an exact zero); otherwise the GPU's value may be any
        // subnormal, or the flushed value of a normal one it may hold.
        let mut eg = prop[1];
        if r.abs() < F32_MIN_NORMAL {
            eg += if prop[1] == 0.0 {
                r.abs()
            } else {
                r.abs().max(F32_MIN_NORMAL)
            };
        } else if r.abs() - eg < F32_MIN_NORMAL {
            eg += F32_MIN_NORMAL;
        }
        eg
    } else if prop[1].is_finite() {
        let rule = if gpu_ulps == 1.0 {
            Rule::Rounded
        } else {
            Rule::Ulps(gpu_ulps)
        };
        gpu_bound(r, prop[1], rule)
    } else {
        f64::INFINITY
    };
    let ec = prop[0] + cpu_ulps * unit(0);
    // A finite result whose value on some side may lie beyond f32's range
    // may be infinite there (the CTS: any interval that is not finite in
    // f32 accepts any value). Rounding to nearest of a value within the
    // range stays within it; only a libm's ULPs beyond that may leave it.
    if r.abs() <= f32::MAX as f64 {
        let max = f32::MAX as f64;
        let cpu_over = r.abs() + prop[0] + (cpu_ulps - 0.5).max(0.0) * unit(0) > max;
        if cpu_over {
            flag_domain("the result may overflow f32 within its error bound", r);
        } else if r.abs() + eg > max {
            flag_domain_gpu("the result may overflow f32 within its WGSL error bound", r);
        }
    }
    B {
        v: r,
        ec,
        eg,
        ef: prop[2] + f64_ulps * ulp64(r),
    }
}

impl B {
    /// An exact input (a kernel argument). A subnormal input may be flushed on the GPU.
    #[track_caller]
    pub fn input(x: f32) -> B {
        let v = x as f64;
        let eg = if v != 0.0 && v.abs() < F32_MIN_NORMAL {
            v.abs()
        } else {
            0.0
        };
        B {
            v,
            ec: 0.0,
            eg,
            ef: 0.0,
        }
    }

    /// A literal: `exact` as the f64 twin reads it, `rounded` as f32 code reads it.
    pub const fn lit(exact: f64, rounded: f32) -> B {
        let d = exact - rounded as f64;
        let d = if d < 0.0 { -d } else { d };
        // A subnormal constant may be flushed to zero on the GPU.
        let r = rounded as f64;
        let r = if r < 0.0 { -r } else { r };
        let flush = if r != 0.0 && r < F32_MIN_NORMAL {
            r
        } else {
            0.0
        };
        B {
            v: exact,
            ec: d,
            eg: d + flush,
            ef: 0.0,
        }
    }

    /// A constant of the model: its f32 value and its f64 twin's value.
    pub const fn from_pair(f32_value: f32, f64_value: f64) -> B {
        B::lit(f64_value, f32_value)
    }

    /// An exactly known value.
    pub const fn exact(v: f64) -> B {
        B {
            v,
            ec: 0.0,
            eg: 0.0,
            ef: 0.0,
        }
    }

    pub const MAX: B = B::exact(f32::MAX as f64);
    pub const MIN: B = B::exact(f32::MIN as f64);
    pub const EPSILON: B = B::exact(f32::EPSILON as f64);
    pub const MIN_POSITIVE: B = B::exact(f32::MIN_POSITIVE as f64);

    #[track_caller]
    fn map(self, f: impl Fn(f64) -> f64) -> [f64; 3] {
        [f(self.ec), f(self.eg), f(self.ef)]
    }

    /// The largest of the three bounds.
    #[track_caller]
    pub fn worst(self) -> f64 {
        self.ec.max(self.eg).max(self.ef)
    }

    #[track_caller]
    fn discontinuity(self, f: impl Fn(f64) -> f64) {
        let e = self.worst();
        if e > 0.0 && f(self.v - e) != f(self.v + e) {
            flag_ambiguous(
                "a discontinuity (floor, trunc, round, fract, signum, %) within the error bound",
                self.v,
            );
        }
    }

    #[track_caller]
    fn piecewise(self, f: impl Fn(f64) -> f64) -> B {
        self.discontinuity(&f);
        B {
            v: f(self.v),
            ec: 0.0,
            eg: 0.0,
            ef: 0.0,
        }
    }

    #[track_caller]
    pub fn abs(self) -> B {
        B {
            v: self.v.abs(),
            ..self
        }
    }
    #[track_caller]
    pub fn sqrt(self) -> B {
        if self.v < 0.0 {
            flag_domain("sqrt of a negative value", self.v);
        } else if self.v - self.worst() < 0.0 {
            // An evaluation may be negative: NaN there.
            flag_ambiguous("sqrt of a value whose bound reaches below 0", self.v);
        }
        self.sqrt_of_nonnegative()
    }
    /// `sqrt` of a value that is never negative on any side (a sum of
    /// squares: `length`, `distance`), so no flag for a bound that reaches
    /// below zero.
    #[track_caller]
    fn sqrt_of_nonnegative(self) -> B {
        // WGSL §15.7.2: sqrt is inherited from `1 / inverseSqrt(x)`, and
        // inverseSqrt is bounded only for x > 0 (the CTS's
        // `greaterThanZeroInterval`); a subnormal argument may be flushed to
        // 0 first (`addFlushedIfNeeded`). So sqrt of 0, of a subnormal, or
        // of a value whose GPU bound reaches below 2^-126 may be anything
        // on a conforming GPU (`sqrtInterval` is unbounded there).
        if self.v - self.eg < F32_MIN_NORMAL {
            flag_domain_gpu(
                "sqrt (or length) of 0 or of a subnormal value: WGSL's 1 / inverseSqrt(x) is undefined there",
                self.v,
            );
        }
        // An exact zero: the square root is that zero on the CPU and in f64
        // (the GPU's side is flagged above, and carries no bound).
        if self.v == 0.0 && self.worst() == 0.0 {
            return B::exact(self.v);
        }
        let r = self.v.max(0.0).sqrt();
        let mut prop = self.map(|e| {
            if self.v > e {
                e / ((self.v - e).sqrt() + r)
            } else {
                (self.v.max(0.0) + e).sqrt()
            }
        });
        // WGSL: sqrt is inherited from 1 / inverseSqrt(x): 2 ULP
        // (`inverseSqrtInterval`), then 2.5 ULP of the division's result
        // (`divisionInterval`), each as the CTS reads a rule ([`accepted`]),
        // over the values x may hold on the GPU.
        prop[1] = 0.0;
        let mut out = rounded(r, prop, 0.5, 0.0, 0.5);
        let (lo, hi) = ((self.v - self.eg).max(f64::MIN_POSITIVE), self.v + self.eg);
        let (g_lo, g_hi) = accepted(1.0 / hi.sqrt(), 1.0 / lo.sqrt(), Rule::Ulps(2.0));
        if g_lo > 0.0 {
            let (a, b) = accepted(1.0 / g_hi, 1.0 / g_lo, Rule::Ulps(2.5));
            out.eg = (r - a).max(b - r);
        } else {
            out.eg = f64::INFINITY;
        }
        out
    }
    #[track_caller]
    pub fn recip(self) -> B {
        B::exact(1.0) / self
    }
    #[track_caller]
    fn exp_with(self, base_ln: f64, f: impl Fn(f64) -> f64) -> B {
        let r = f(self.v);
        let prop = self.map(|e| r * ((base_ln * e).exp() - 1.0));
        // WGSL §15.7.2: 3 + 2|x| ULP (`expInterval`, `exp2Interval`), with
        // |x| at the GPU's argument, which may be its bound away.
        let k = 3.0 + 2.0 * (self.v.abs() + self.eg);
        if k > f32::MAX as f64 {
            // The CTS accepts any value where the ULP count itself is past
            // f32's range (`expInterval` of -3e38).
            flag_domain_gpu(
                "exp/exp2 of an argument whose WGSL error of 3 + 2|x| ULP is past f32's range",
                self.v,
            );
        }
        rounded(r, prop, LIBM_ULPS, k, LIBM_ULPS)
    }
    #[track_caller]
    pub fn exp(self) -> B {
        self.exp_with(1.0, f64::exp)
    }
    #[track_caller]
    pub fn exp2(self) -> B {
        self.exp_with(std::f64::consts::LN_2, f64::exp2)
    }
    #[track_caller]
    fn log_with(self, scale: f64, f: impl Fn(f64) -> f64) -> B {
        if self.v <= 0.0 {
            flag_domain("ln/log2 of a value <= 0", self.v);
            return B {
                v: f(self.v),
                ec: f64::INFINITY,
                eg: f64::INFINITY,
                ef: f64::INFINITY,
            };
        }
        let r = f(self.v);
        let prop = self.map(|e| {
            if self.v > e {
                scale * (self.v / (self.v - e)).ln()
            } else {
                f64::INFINITY
            }
        });
        let mut out = rounded(r, prop, LIBM_ULPS, 0.0, LIBM_ULPS);
        // WGSL §15.7.2 (`logInterval`, `log2Interval`): defined for x > 0;
        // a subnormal argument may be flushed to 0 first.
        let (lo, hi) = (self.v - self.eg, self.v + self.eg);
        if lo < F32_MIN_NORMAL {
            flag_domain_gpu(
                "ln/log2 of a value the GPU may hold as 0 or a subnormal (undefined in WGSL)",
                self.v,
            );
        }
        // 2^-21 absolute inside [0.5, 2], 3 ULP outside; where the GPU's
        // argument (within its bound) may lie on either side, the larger of
        // the two. The ULPs are the result's, at its GPU value.
        let inside = lo >= 0.5 && hi <= 2.0;
        let outside = hi < 0.5 || lo > 2.0;
        let absolute = gpu_bound(r, out.eg, Rule::Absolute(2f64.powi(-21)));
        let ulps = gpu_bound(r, out.eg, Rule::Ulps(3.0));
        out.eg = if inside {
            absolute
        } else if outside {
            ulps
        } else {
            absolute.max(ulps)
        };
        out
    }
    #[track_caller]
    pub fn ln(self) -> B {
        self.log_with(1.0, f64::ln)
    }
    #[track_caller]
    pub fn log2(self) -> B {
        self.log_with(std::f64::consts::LOG2_E, f64::log2)
    }
    #[track_caller]
    pub fn powf(self, y: B) -> B {
        let (x, yv) = (self.v, y.v);
        // The WGSL helper gives IEEE pow's values where WGSL's pow is
        // undefined; they are exact wherever the operands are.
        if !x.is_finite() || !yv.is_finite() {
            flag_domain("powf with an infinite or NaN operand", x);
            return B::exact(x.powf(yv));
        }
        if yv == 0.0 && y.worst() == 0.0 || x == 1.0 && self.worst() == 0.0 {
            return B::exact(1.0);
        }
        let yint = yv.fract() == 0.0;
        if y.worst() > 0.0 && (x < 0.0 || x - self.worst() < 0.0) {
            // A negative base with an exponent that may or may not be an
            // integer: NaN on one side of the bound, a value on the other.
            flag_ambiguous(
                "powf of a base that may be negative, with an inexact exponent",
                x,
            );
        }
        if x == 0.0 {
            // The WGSL helper decides a zero base on its bits; a base the
            // GPU may hold as a small non-zero value goes to WGSL's pow,
            // which inherits log2's domain (x > 0, not subnormal).
            if self.eg > 0.0 {
                flag_domain_gpu(
                    "powf of a base the GPU may hold as a subnormal (log2 is undefined there in WGSL)",
                    x,
                );
            }
            if yv < 0.0 {
                flag_domain("powf(0, y) with y < 0 (infinite)", yv);
                return B::exact(f64::INFINITY);
            }
            // A base within e of zero: the result is at most e^y.
            let e = self.map(|e| if e > 0.0 { e.powf(yv) } else { 0.0 });
            return B {
                v: 0.0,
                ec: e[0],
                eg: e[1],
                ef: e[2],
            };
        }
        if x < 0.0 {
            if !yint {
                flag_domain(
                    "powf of a negative base with a non-integer exponent (NaN)",
                    x,
                );
                return B::exact(f64::NAN);
            }
            // An integer exponent: |x|^y, negative for odd y. The WGSL
            // helper decides only +1 by its bits: for -1 it computes
            // pow(1, y) as exp2(y * log2(1)), whose log2 may be off by
            // 2^-21, so that |1|^y is not exact on the GPU.
            let mut m = (-self).powf(y);
            if x == -1.0 {
                m.eg = m.eg.max((y * B::exact(1.0).log2_inexact()).exp2().eg);
            }
            let odd = (yv.abs() < 2f64.powi(24)) && (yv as i64) % 2 != 0;
            return if odd { -m } else { m };
        }
        if x - self.worst() <= 0.0 {
            // A base that may be zero: continuous there for y > 0.
            if yv <= 0.0 {
                flag_ambiguous("powf of a base that may be zero, with y <= 0", x);
            }
        }
        let r = x.powf(yv);
        // The interval's image, not the slope alone: a base off by `e`
        // moves x^y by up to r ((x + e) / x)^|y| - r (or from below), which
        // grows faster than the first-order y r e / x for large |y| (as for
        // `log` and `sqrt`); the exponent's error through x^y ln x.
        let base = |e: f64| {
            if e == 0.0 {
                0.0
            } else if x > e {
                let up = (((x + e) / x).powf(yv) - 1.0).abs();
                let down = (((x - e) / x).powf(yv) - 1.0).abs();
                r * up.max(down).max((yv * e / x).abs())
            } else if yv > 0.0 {
                // The base may be zero: the result lies in [0, (x + e)^y].
                r.max((x + e).powf(yv) - r)
            } else {
                f64::INFINITY
            }
        };
        let dy = (r * x.ln()).abs();
        let prop = [base(self.ec) + dy * y.ec, 0.0, base(self.ef) + dy * y.ef];
        let mut out = rounded(r, prop, LIBM_ULPS, 0.0, LIBM_ULPS);
        // GPU: inherited from exp2(y * log2(x)).
        out.eg = (y * self.log2()).exp2().eg;
        out
    }
    /// `log2` of this value as the GPU's `log2` gives it, without the
    /// shortcut of an exact 1 (`log2(1)` may be off by 2^-21 in WGSL).
    #[track_caller]
    fn log2_inexact(self) -> B {
        let mut out = self.log2();
        out.eg = out.eg.max(2f64.powi(-21));
        out
    }
    #[track_caller]
    pub fn powi(self, n: i32) -> B {
        // compiler-rt's __powisf2, which the WGSL helper repeats.
        let mut a = self;
        let mut b = n;
        let mut r = B::exact(1.0);
        loop {
            if b & 1 != 0 {
                r *= a;
            }
            b /= 2;
            if b == 0 {
                break;
            }
            a *= a;
        }
        if n < 0 {
            B::exact(1.0) / r
        } else {
            r
        }
    }
    #[track_caller]
    fn trig(self, f: impl Fn(f64) -> f64, lipschitz: f64) -> B {
        let r = f(self.v);
        let prop = self.map(|e| (lipschitz * e).min(2.0));
        let mut out = rounded(r, prop, LIBM_ULPS, 0.0, LIBM_ULPS);
        // WGSL §15.7.2: 2^-11 absolute inside [-π, π] (`sinInterval`,
        // `cosInterval`: the domain ends at the f32 nearest π, which lies
        // above π). The GPU's argument is within its bound of the value:
        // all of that interval must be inside.
        if self.v.abs() + self.eg <= F32_PI {
            out.eg = gpu_bound(r, out.eg, Rule::Absolute(2f64.powi(-11)));
        } else {
            flag_domain_gpu(
                "sin/cos/tan beyond [-pi, pi], outside WGSL's accuracy domain",
                self.v,
            );
            out.eg = f64::INFINITY;
        }
        out
    }
    #[track_caller]
    pub fn sin(self) -> B {
        self.trig(f64::sin, 1.0)
    }
    #[track_caller]
    pub fn cos(self) -> B {
        self.trig(f64::cos, 1.0)
    }
    #[track_caller]
    pub fn tan(self) -> B {
        let r = self.v.tan();
        let d = 1.0 + r * r;
        let mut out = rounded(
            r,
            self.map(|e| d * e),
            LIBM_INV_TRIG_ULPS,
            0.0,
            LIBM_INV_TRIG_ULPS,
        );
        out.eg = (self.sin() / self.cos()).eg;
        out
    }
    #[track_caller]
    fn atan_like(r: f64, prop: [f64; 3]) -> B {
        // WGSL §15.7.2: 4096 ULP (`atanInterval`, `atan2Interval`).
        rounded(r, prop, LIBM_INV_TRIG_ULPS, 4096.0, LIBM_INV_TRIG_ULPS)
    }
    #[track_caller]
    pub fn atan(self) -> B {
        let d = 1.0 / (1.0 + self.v * self.v);
        B::atan_like(self.v.atan(), self.map(|e| d * e))
    }
    #[track_caller]
    pub fn atan2(self, x: B) -> B {
        self.atan2_wgsl(x, true)
    }
    /// `atan2` as the WGSL helper computes it (`helper`: zeros and
    /// infinities decided on the bits, as Rust does), or as WGSL's own
    /// `atan2` inside an inherited formula (`asin`, `acos`), where a zero
    /// `y` is outside its domain.
    #[track_caller]
    fn atan2_wgsl(self, x: B, helper: bool) -> B {
        let (yv, xv) = (self.v, x.v);
        // The WGSL helper decides zeros and infinities on the bits, as Rust
        // does; WGSL's atan2 is accurate only for normal, finite operands.
        if !xv.is_finite() || !yv.is_finite() {
            flag_domain("atan2 with an infinite or NaN operand", xv);
            return B::exact(yv.atan2(xv));
        }
        // WGSL §15.7.2 (`atan2Interval`): y normal and non-zero, |x| in
        // [2^-126, 2^126], on the values the GPU may hold (its bound away);
        // a subnormal may be flushed to 0 first. The helper decides an
        // exact zero on its bits.
        let decided = |b: B| helper && b.v == 0.0 && b.eg == 0.0;
        let y_out = self.v.abs() - self.eg < F32_MIN_NORMAL && !decided(self);
        let (xlo, xhi) = (xv.abs() - x.eg, xv.abs() + x.eg);
        let x_out = (xlo < F32_MIN_NORMAL || xhi > 2f64.powi(126)) && !decided(x);
        if y_out || x_out {
            flag_domain_gpu(
                "atan2 of a y that may be 0 or subnormal, or an x that may be 0, subnormal or beyond 2^126 (outside WGSL's domain)",
                if y_out { yv } else { xv },
            );
        }
        if yv == 0.0 && xv <= 0.0 {
            // ±π or ±0 by the sign of a zero, which WGSL may not keep.
            flag_ambiguous(
                "atan2 of a zero y with x <= 0 (decided by the sign of a zero)",
                xv,
            );
        }
        if self.worst() >= yv.abs() && xv - x.worst() < 0.0 {
            // y may have either sign and x may be negative (on some side):
            // the result jumps between -π and π.
            flag_ambiguous(
                "atan2 with y of either sign within its bound and x < 0 (+-pi)",
                yv,
            );
        }
        let n = xv * xv + yv * yv;
        if n == 0.0 {
            return B::exact(yv.atan2(xv));
        }
        let prop = [
            (xv.abs() * self.ec + yv.abs() * x.ec) / n,
            (xv.abs() * self.eg + yv.abs() * x.eg) / n,
            (xv.abs() * self.ef + yv.abs() * x.ef) / n,
        ];
        B::atan_like(yv.atan2(xv), prop)
    }
    #[track_caller]
    fn inv_trig(self, f: impl Fn(f64) -> f64, floor: f64, gpu: impl Fn(B) -> B) -> B {
        if self.v.abs() > 1.0 {
            flag_domain("asin/acos beyond [-1, 1]", self.v);
        } else if self.v.abs() + self.worst() > 1.0 {
            // An evaluation may land beyond 1 (NaN) or on it.
            flag_ambiguous("asin/acos of a value whose bound reaches past +-1", self.v);
        }
        let r = f(self.v);
        // The interval's image (asin and acos change by as much): exact
        // near +-1, where the slope has no bound.
        let a = |x: f64| x.clamp(-1.0, 1.0).asin();
        let v = self.v;
        let prop = self.map(|e| (a(v + e) - a(v)).max(a(v) - a(v - e)));
        let mut out = rounded(r, prop, LIBM_INV_TRIG_ULPS, 0.0, LIBM_INV_TRIG_ULPS);
        // The inherited formula gives the GPU's accuracy; its helper's
        // decisions on the sign of a zero (`atan2(0, -1)` for `acos(-1)`)
        // are not WGSL's `asin`/`acos`, which decide nothing: no ambiguity
        // from them.
        // WGSL: the worse of an absolute error (`floor`, at the GPU's
        // argument, which is its bound away) and the inherited formula.
        // The CTS (`asinInterval`, `acosInterval`) spans both, so the
        // inherited formula's domain (atan2's y not 0, sqrt's argument
        // normal) is the builtin's.
        out.eg =
            without_ambiguity(|| gpu(self))
                .eg
                .max(gpu_bound(r, prop[1], Rule::Absolute(floor)));
        out
    }
    #[track_caller]
    pub fn asin(self) -> B {
        // WGSL: the worse of 6.81e-5 absolute and the inherited
        // atan2(x, sqrt(1 - x * x)).
        self.inv_trig(f64::asin, 6.81e-5, |x| {
            x.atan2_wgsl((B::exact(1.0) - x * x).sqrt(), false)
        })
    }
    #[track_caller]
    pub fn acos(self) -> B {
        // WGSL: the worse of 6.77e-5 absolute and the inherited
        // atan2(sqrt(1 - x * x), x).
        self.inv_trig(f64::acos, 6.77e-5, |x| {
            (B::exact(1.0) - x * x).sqrt().atan2_wgsl(x, false)
        })
    }
    #[track_caller]
    fn hyperbolic(self, f: impl Fn(f64) -> f64, d: f64, gpu: B) -> B {
        let r = f(self.v);
        let prop = self.map(|e| d * e * (1.0 + e));
        let mut out = rounded(r, prop, LIBM_HYPERBOLIC_ULPS, 0.0, LIBM_HYPERBOLIC_ULPS);
        // WGSL §15.7.2: inherited from the exp formula (`sinhInterval`,
        // `coshInterval`; tanh from sinh / cosh, `tanhInterval`).
        out.eg = gpu.eg;
        out
    }
    #[track_caller]
    pub fn sinh(self) -> B {
        let g = (self.exp() - (-self).exp()) * B::exact(0.5);
        self.hyperbolic(f64::sinh, self.v.cosh(), g)
    }
    #[track_caller]
    pub fn cosh(self) -> B {
        let g = (self.exp() + (-self).exp()) * B::exact(0.5);
        self.hyperbolic(f64::cosh, self.v.sinh().abs().max(self.v.cosh()), g)
    }
    #[track_caller]
    pub fn tanh(self) -> B {
        let g = self.sinh() / self.cosh();
        let t = self.v.tanh();
        self.hyperbolic(f64::tanh, 1.0 - t * t, g)
    }
    #[track_caller]
    pub fn floor(self) -> B {
        self.piecewise(f64::floor)
    }
    #[track_caller]
    pub fn ceil(self) -> B {
        self.piecewise(f64::ceil)
    }
    #[track_caller]
    pub fn trunc(self) -> B {
        self.piecewise(f64::trunc)
    }
    #[track_caller]
    pub fn round(self) -> B {
        self.piecewise(f64::round)
    }
    /// glam's SIMD `Vec4::round` (SSE2, NEON, wasm): halfway cases to even,
    /// as WGSL's `round`. glam's scalar build (`scalar-math`, or a target
    /// without SIMD) rounds them away from zero, as `f32::round`: an exact
    /// halfway input is ambiguous.
    #[track_caller]
    pub fn round_simd(self) -> B {
        if (self.v - self.v.trunc()).abs() == 0.5 {
            flag_ambiguous(
                "Vec4::round of a halfway value (to even in glam's SIMD builds, away from zero in its scalar build)",
                self.v,
            );
        }
        self.piecewise(f64::round_ties_even)
    }
    #[track_caller]
    pub fn signum(self) -> B {
        if self.v == 0.0 {
            // ±1 by the sign of a zero: WGSL may ignore the sign of a zero
            // that an operation produced (lavapipe: `x * -0.0` is +0).
            flag_ambiguous(
                "signum of a zero (decided by its sign, which WGSL may ignore)",
                self.v,
            );
        }
        self.piecewise(f64::signum)
    }
    #[track_caller]
    pub fn fract(self) -> B {
        self.discontinuity(f64::trunc);
        B {
            v: self.v - self.v.trunc(),
            ..self
        }
    }
    /// `min`/`max` are continuous: no flag. Where one operand wins by more
    /// than both bounds, the result carries only the winner's bound.
    #[track_caller]
    fn pick(self, o: B, take_self: bool) -> B {
        let v = if take_self { self.v } else { o.v };
        let d = (self.v - o.v).abs();
        let ch = |a: f64, b: f64| {
            if d > a + b {
                if take_self {
                    a
                } else {
                    b
                }
            } else {
                a.max(b)
            }
        };
        let mut eg = ch(self.eg, o.eg);
        // WGSL §15.7.2 (the CTS's `minInterval`, `maxInterval`): where both
        // operands may be subnormal (0 included), a GPU may return either.
        let tiny = |b: B| b.v.abs() - b.eg < F32_MIN_NORMAL;
        if tiny(self) && tiny(o) {
            eg = eg.max(d + self.eg.max(o.eg));
        }
        B {
            v,
            ec: ch(self.ec, o.ec),
            eg,
            ef: ch(self.ef, o.ef),
        }
    }
    #[track_caller]
    pub fn min(self, o: B) -> B {
        self.pick(o, self.v < o.v)
    }
    #[track_caller]
    pub fn max(self, o: B) -> B {
        self.pick(o, self.v > o.v)
    }
    #[track_caller]
    pub fn clamp(self, lo: B, hi: B) -> B {
        self.max(lo).min(hi)
    }
    #[track_caller]
    pub fn mul_add(self, a: B, b: B) -> B {
        // CPU and f64: one rounding (fused). GPU: inherited from x * a + b.
        let r = self.v * a.v + b.v;
        let p = |ex: f64, ea: f64, eb: f64| self.v.abs() * ea + a.v.abs() * ex + ex * ea + eb;
        let prop = [p(self.ec, a.ec, b.ec), 0.0, p(self.ef, a.ef, b.ef)];
        let mut out = rounded(r, prop, 0.5, 0.0, 0.5);
        // WGSL §15.7.2: `fma` is inherited from x * a + b (the CTS's
        // `fmaInterval`): the product's accepted interval, then the sum's,
        // each end read as the suite reads it.
        let m = self.v * a.v;
        let pm = self.v.abs() * a.eg + a.v.abs() * self.eg + self.eg * a.eg;
        let (m_lo, m_hi) = accepted(m - pm, m + pm, Rule::Rounded);
        let (lo, hi) = accepted(m_lo + b.v - b.eg, m_hi + b.v + b.eg, Rule::Rounded);
        out.eg = (r - lo).max(hi - r);
        // Flags (overflow of the product or the sum) as the two operations raise them.
        let _ = self * a + b;
        out
    }
    #[track_caller]
    pub fn to_radians(self) -> B {
        self * B::lit(std::f64::consts::PI / 180.0, std::f32::consts::PI / 180.0)
    }
    #[track_caller]
    pub fn to_degrees(self) -> B {
        self * B::lit(180.0 / std::f64::consts::PI, 57.295_78)
    }

    #[track_caller]
    fn compare(self, o: B) -> std::cmp::Ordering {
        let e = (self.ec + o.ec).max(self.eg + o.eg).max(self.ef + o.ef);
        if e > 0.0 && (self.v - o.v).abs() <= e {
            flag_ambiguous(
                "a comparison whose operands are within their error bounds",
                self.v - o.v,
            );
        }
        self.v
            .partial_cmp(&o.v)
            .unwrap_or(std::cmp::Ordering::Equal)
    }
}

impl PartialEq for B {
    #[track_caller]
    fn eq(&self, o: &B) -> bool {
        self.compare(*o);
        self.v == o.v
    }
}

impl PartialOrd for B {
    #[track_caller]
    fn partial_cmp(&self, o: &B) -> Option<std::cmp::Ordering> {
        if self.v.is_nan() || o.v.is_nan() {
            return None;
        }
        Some(self.compare(*o))
    }
    // Each operator names the comparison's own line (the defaults would
    // report a line of `core::cmp`).
    #[track_caller]
    fn lt(&self, o: &B) -> bool {
        self.compare(*o);
        self.v < o.v
    }
    #[track_caller]
    fn le(&self, o: &B) -> bool {
        self.compare(*o);
        self.v <= o.v
    }
    #[track_caller]
    fn gt(&self, o: &B) -> bool {
        self.compare(*o);
        self.v > o.v
    }
    #[track_caller]
    fn ge(&self, o: &B) -> bool {
        self.compare(*o);
        self.v >= o.v
    }
}

/// Rounding of a correctly rounded operation (half an ULP), or none where it
/// provably has none: each side whose operands carry no error computes the
/// same exact result `r`, and when `r` (exact in f64: `exact_f64`) is an f32
/// value, rounding it to f32 (or f64) changes nothing.
/// (The GPU side is WGSL §15.7.2's "correctly rounded", which allows either
/// neighbouring f32: the CTS's `additionInterval`, `subtractionInterval`
/// and `multiplicationInterval`, through `correctlyRoundedInterval`.)
#[track_caller]
fn half_ulps(a: B, b: B, r: f64, exact_f64: bool) -> [f64; 3] {
    let fits_f32 = exact_f64 && (r as f32) as f64 == r;
    let side = |ea: f64, eb: f64, fits: bool, ulps: f64| {
        if ea == 0.0 && eb == 0.0 && fits {
            0.0
        } else {
            ulps
        }
    };
    [
        side(a.ec, b.ec, fits_f32, 0.5),
        side(a.eg, b.eg, fits_f32, 1.0),
        side(a.ef, b.ef, exact_f64, 0.5),
    ]
}

/// What flushing may lose in the partial sums of a dot product taken in any
/// order (WGSL leaves the order open): for each size from 2 to n - 1, the
/// most that a subset of that many products may hold below 2^-126 on the
/// GPU (its exact sum within its bound), summed over the sizes.
fn flushable_partial_sums(p: &[B]) -> f64 {
    let n = p.len();
    let mut worst = [0.0f64; 4];
    for mask in 1u32..(1 << n) {
        let k = mask.count_ones() as usize;
        if k < 2 || k >= n {
            continue;
        }
        let (mut v, mut e) = (0.0, 0.0);
        for (i, q) in p.iter().enumerate() {
            if mask & (1 << i) != 0 {
                v += q.v;
                e += q.eg;
            }
        }
        // The smallest magnitude the subset's sum may take; below 2^-126
        // it may be flushed, losing up to the smaller of 2^-126 and the
        // largest magnitude it may take there.
        let near = (v.abs() - e).max(0.0);
        if near < F32_MIN_NORMAL {
            worst[k] = worst[k].max((v.abs() + e).min(F32_MIN_NORMAL));
        }
    }
    worst.iter().sum()
}

/// Whether `x + y` is exact in f64 (Knuth's two-sum error is zero).
#[track_caller]
fn sum_is_exact(x: f64, y: f64, r: f64) -> bool {
    let bb = r - x;
    (x - (r - bb)) + (y - bb) == 0.0
}

impl Add for B {
    type Output = B;
    #[track_caller]
    fn add(self, o: B) -> B {
        let r = self.v + o.v;
        let [c, g, f] = half_ulps(self, o, r, sum_is_exact(self.v, o.v, r));
        rounded(r, [self.ec + o.ec, self.eg + o.eg, self.ef + o.ef], c, g, f)
    }
}

impl Sub for B {
    type Output = B;
    #[track_caller]
    fn sub(self, o: B) -> B {
        let r = self.v - o.v;
        let [c, g, f] = half_ulps(self, o, r, sum_is_exact(self.v, -o.v, r));
        rounded(r, [self.ec + o.ec, self.eg + o.eg, self.ef + o.ef], c, g, f)
    }
}

#[allow(clippy::suspicious_arithmetic_impl)]
impl Mul for B {
    type Output = B;
    #[track_caller]
    fn mul(self, o: B) -> B {
        let r = self.v * o.v;
        let p = |a: f64, b: f64| self.v.abs() * b + o.v.abs() * a + a * b;
        // The product of two f32 values is exact in f64 (48 significant bits).
        let f32_operands = (self.v as f32) as f64 == self.v && (o.v as f32) as f64 == o.v;
        let [c, g, f] = half_ulps(self, o, r, f32_operands);
        rounded(
            r,
            [p(self.ec, o.ec), p(self.eg, o.eg), p(self.ef, o.ef)],
            c,
            g,
            f,
        )
    }
}

#[allow(clippy::suspicious_arithmetic_impl)]
impl Div for B {
    type Output = B;
    #[track_caller]
    fn div(self, o: B) -> B {
        let r = self.v / o.v;
        let b = o.v.abs();
        let p = |ea: f64, eb: f64| {
            if b > eb {
                (self.v.abs() * eb + b * ea) / (b * (b - eb))
            } else {
                f64::INFINITY
            }
        };
        // WGSL §15.7.2 (`divisionInterval`): 2.5 ULP for |y| in
        // [2^-126, 2^126], unbounded outside; the
        // GPU's divisor is within its bound of the value, so all of that
        // interval must be in range.
        let range = F32_MIN_NORMAL..=2f64.powi(126);
        let in_range = range.contains(&(b - o.eg)) && range.contains(&(b + o.eg));
        if !in_range {
            // A zero divisor's CPU bound is infinite and flags itself.
            flag_domain_gpu("division by a zero, subnormal or huge divisor", o.v);
        }
        let mut out = rounded(
            r,
            [p(self.ec, o.ec), p(self.eg, o.eg), p(self.ef, o.ef)],
            0.5,
            2.5,
            0.5,
        );
        if !in_range {
            out.eg = f64::INFINITY;
        }
        out
    }
}

#[allow(clippy::suspicious_arithmetic_impl)]
impl Rem for B {
    type Output = B;
    #[track_caller]
    fn rem(self, o: B) -> B {
        // A finite x % an infinite y is x, on both sides (the helper).
        if o.v.is_infinite() && self.v.is_finite() {
            return self;
        }
        // Rust's % is exact (fmod); WGSL's is x - y * trunc(x / y).
        let q = self / o;
        q.discontinuity(f64::trunc);
        let t = q.v.trunc();
        let r = self.v % o.v;
        let prop = [self.ec + t.abs() * o.ec, 0.0, self.ef + t.abs() * o.ef];
        let mut out = rounded(r, prop, 0.0, 0.0, 0.0);
        out.eg = (self - o * B::exact(t)).eg + t.abs() * o.eg;
        out
    }
}

impl Neg for B {
    type Output = B;
    #[track_caller]
    fn neg(self) -> B {
        B { v: -self.v, ..self }
    }
}

macro_rules! assign_ops {
    ($t:ty, $rhs:ty: $($tr:ident $f:ident $op:tt),*) => {
        $(impl $tr<$rhs> for $t {
            fn $f(&mut self, o: $rhs) {
                *self = *self $op o;
            }
        })*
    };
}

assign_ops!(B, B: AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /, RemAssign rem_assign %);

/// `std::f32::consts` as bounded values (f32-rounded on the f32 side).
pub mod consts {
    use super::B;
    macro_rules! c {
        ($($n:ident),*) => {
            $(pub const $n: B = B::lit(std::f64::consts::$n, std::f32::consts::$n);)*
        };
    }
    c!(
        PI,
        TAU,
        E,
        FRAC_PI_2,
        FRAC_PI_3,
        FRAC_PI_4,
        FRAC_PI_6,
        FRAC_PI_8,
        FRAC_1_PI,
        FRAC_2_PI,
        FRAC_2_SQRT_PI,
        SQRT_2,
        FRAC_1_SQRT_2,
        LN_2,
        LN_10,
        LOG2_E,
        LOG10_E,
        LOG2_10,
        LOG10_2
    );
}

/// `as` casts in the bound twin.
///
/// No supertrait: in `Cast::to_b(j)` with `j` an integer of a type not yet
/// inferred (`for j in 0..3`), rustc tries the obligation again at every
/// step of type checking, and a `Copy` supertrait made each try search every
/// `Copy` implementation in scope (three times the type-checking cost of the
/// function, for every such cast).
pub trait Cast {
    #[track_caller]
    fn to_b(self) -> B;
    #[track_caller]
    fn to_i32(self) -> i32;
    #[track_caller]
    fn to_u32(self) -> u32;
    #[track_caller]
    fn to_usize(self) -> usize;
}

impl Cast for B {
    #[track_caller]
    fn to_b(self) -> B {
        self
    }
    #[track_caller]
    fn to_i32(self) -> i32 {
        self.discontinuity(f64::trunc);
        self.v as i32
    }
    #[track_caller]
    fn to_u32(self) -> u32 {
        self.discontinuity(f64::trunc);
        self.v as u32
    }
    #[track_caller]
    fn to_usize(self) -> usize {
        self.to_u32() as usize
    }
}

macro_rules! int_cast {
    ($($t:ty),*) => {$(
        impl Cast for $t {
            #[track_caller]
            fn to_b(self) -> B {
                let v = self as f64;
                let r = (self as f32) as f64;
                let d = (v - r).abs();
                // The GPU's conversion may round either way: up to 1 ULP.
                let eg = if d == 0.0 { 0.0 } else { ulp32(r) };
                B { v, ec: d, eg, ef: 0.0 }
            }
            #[track_caller]
            fn to_i32(self) -> i32 { self as i32 }
            #[track_caller]
            fn to_u32(self) -> u32 { self as u32 }
            #[track_caller]
            fn to_usize(self) -> usize { self as usize }
        }
    )*};
}

int_cast!(i32, u32, usize);

impl Cast for bool {
    #[track_caller]
    fn to_b(self) -> B {
        B::exact(if self { 1.0 } else { 0.0 })
    }
    #[track_caller]
    fn to_i32(self) -> i32 {
        self as i32
    }
    #[track_caller]
    fn to_u32(self) -> u32 {
        self as u32
    }
    #[track_caller]
    fn to_usize(self) -> usize {
        self as usize
    }
}

macro_rules! bvec {
    ($name:ident, $ctor:ident, $n:expr, [$($c:ident),*], $dvec:ty, $vec:ty, $round:path) => {
        /// A glam vector with error bounds on every lane.
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $name { $(pub $c: B),* }

        /// The free constructor (`vec3(...)`).
        pub const fn $ctor($($c: B),*) -> $name { $name { $($c),* } }

        impl $name {
            pub const fn new($($c: B),*) -> $name { $name { $($c),* } }
            pub const fn splat(s: B) -> $name { $name { $($c: s),* } }
            const fn lanes(a: [f64; $n]) -> $name {
                let [$($c),*] = a;
                $name { $($c: B::exact($c)),* }
            }
            pub const ZERO: $name = $name::lanes([0.0; $n]);
            pub const ONE: $name = $name::lanes([1.0; $n]);
            pub const NEG_ONE: $name = $name::lanes([-1.0; $n]);
            pub const MAX: $name = $name::lanes([f32::MAX as f64; $n]);
            pub const MIN: $name = $name::lanes([f32::MIN as f64; $n]);
            /// A constant of the model: its f32 value and its f64 twin's value.
            #[allow(unused_assignments)]
            pub const fn from_pair(a: $vec, b: $dvec) -> $name {
                // Lanes through arrays: SIMD glam types have no fields in const code.
                let (a, b) = (a.to_array(), b.to_array());
                let mut k = 0usize;
                $name { $($c: { let l = B::from_pair(a[k], b[k]); k += 1; l }),* }
            }
            #[track_caller]
            pub fn input(v: $vec) -> $name { $name { $($c: B::input(v.$c)),* } }
            #[track_caller]
            fn zip(self, o: $name, f: impl Fn(B, B) -> B) -> $name { $name { $($c: f(self.$c, o.$c)),* } }
            #[track_caller]
            fn each(self, f: impl Fn(B) -> B) -> $name { $name { $($c: f(self.$c)),* } }
            #[track_caller]
            pub fn dot(self, o: $name) -> B {
                // f64: the left-to-right sum. GPU: WGSL leaves the order of
                // the sum open (the CTS's `dotInterval` spans every
                // permutation of a left-to-right sum), so its bound holds for
                // any order: the
                // products' own errors, plus one rounding of at most 2^-23 of
                // the sum of |products| per addition. CPU: Vec2 and Vec3 are
                // scalar in glam (left to right, as the f64 twin); Vec4 is a
                // SIMD type where the target has SSE2, NEON or wasm SIMD and
                // sums pairwise, so its CPU bound is the any-order one too,
                // which holds whichever glam the build links.
                let mut acc: Option<B> = None;
                let (mut abs_g, mut abs_c) = (0.0f64, 0.0f64);
                let (mut eg, mut ec) = (0.0f64, 0.0f64);
                let mut n = 0u32;
                let mut products: [B; 4] = [B::default(); 4];
                $(
                    let p = self.$c * o.$c;
                    products[n as usize] = p;
                    abs_g += p.v.abs() + p.eg;
                    abs_c += p.v.abs() + p.ec;
                    eg += p.eg;
                    ec += p.ec;
                    n += 1;
                    acc = Some(match acc { None => p, Some(a) => a + p });
                )*
                let mut out = acc.unwrap_or_default();
                let gpu = eg + (n - 1) as f64 * abs_g * F32_REL_ULP;
                out.eg = out.eg.max(gpu);
                if n == 4 {
                    let cpu = ec + (n - 1) as f64 * abs_c * F32_REL_ULP;
                    out.ec = out.ec.max(cpu);
                }
                if out.v.abs() < F32_MIN_NORMAL && out.eg > 0.0 {
                    out.eg = out.eg.max(F32_MIN_NORMAL);
                }
                // In an order other than the source's, a partial sum (of 2
                // to n - 1 products) may be subnormal and flushed where the
                // final one is normal: it loses what that partial sum may
                // hold below 2^-126. Each size's worst subset, summed.
                out.eg += flushable_partial_sums(&products[..n as usize]);
                out
            }
            #[track_caller]
            pub fn length_squared(self) -> B { self.dot(self) }
            #[track_caller]
            pub fn length(self) -> B { self.dot(self).sqrt_of_nonnegative() }
            #[track_caller]
            pub fn distance(self, o: $name) -> B { (self - o).length() }
            #[track_caller]
            pub fn distance_squared(self, o: $name) -> B { (self - o).length_squared() }
            #[track_caller]
            pub fn normalize(self) -> $name {
                let len = self.length();
                // glam: self * (1 / |v|); WGSL: inherited from v / length(v).
                let cpu = self * len.recip();
                let gpu = self / len;
                cpu.zip(gpu, |c, g| B { eg: g.eg, ..c })
            }
            #[track_caller]
            pub fn normalize_or_zero(self) -> $name {
                // The WGSL helper decides on dot(v, v) in [2^-126, f32::MAX]
                // (sqrt is undefined below 2^-126 in WGSL); glam on whether
                // 1 / |v| is finite and positive. They agree where the GPU's
                // dot is certainly inside, and on an exact zero vector.
                let d = self.dot(self);
                if d.v == 0.0 && d.worst() == 0.0 {
                    return $name::ZERO;
                }
                let max = f32::MAX as f64;
                if d.v - d.eg < F32_MIN_NORMAL || d.v + d.eg > max {
                    flag_domain_gpu(
                        "normalize_or_zero of a vector whose squared length the GPU may hold below 2^-126 or beyond f32::MAX (zero there, where glam may normalize)",
                        d.v,
                    );
                }
                if d.v - d.ec <= 0.0 || d.v + d.ec > max {
                    flag_ambiguous(
                        "normalize_or_zero of a vector whose squared length may round to 0 or overflow on the CPU",
                        d.v,
                    );
                }
                if d.v > 0.0 && d.v <= max {
                    self * d.sqrt_of_nonnegative().recip()
                } else {
                    $name::ZERO
                }
            }
            #[track_caller]
            pub fn lerp(self, o: $name, s: B) -> $name { self * (B::exact(1.0) - s) + o * s }
            #[track_caller]
            pub fn reflect(self, n: $name) -> $name { self - B::exact(2.0) * self.dot(n) * n }
            #[track_caller]
            pub fn abs(self) -> $name { self.each(B::abs) }
            #[track_caller]
            pub fn min(self, o: $name) -> $name { self.zip(o, B::min) }
            #[track_caller]
            pub fn max(self, o: $name) -> $name { self.zip(o, B::max) }
            #[track_caller]
            pub fn clamp(self, lo: $name, hi: $name) -> $name { self.max(lo).min(hi) }
            // glam's component-wise methods: the f32 method in every lane.
            #[track_caller]
            pub fn floor(self) -> $name { self.each(B::floor) }
            #[track_caller]
            pub fn ceil(self) -> $name { self.each(B::ceil) }
            #[track_caller]
            pub fn trunc(self) -> $name { self.each(B::trunc) }
            #[track_caller]
            pub fn round(self) -> $name { self.each($round) }
            #[track_caller]
            pub fn fract(self) -> $name { self.each(B::fract) }
            /// `self - self.floor()`: WGSL's `fract`.
            #[track_caller]
            pub fn fract_gl(self) -> $name { self - self.floor() }
            #[track_caller]
            pub fn signum(self) -> $name { self.each(B::signum) }
            #[track_caller]
            pub fn recip(self) -> $name { self.each(B::recip) }
            #[track_caller]
            pub fn exp(self) -> $name { self.each(B::exp) }
            #[track_caller]
            pub fn exp2(self) -> $name { self.each(B::exp2) }
            #[track_caller]
            pub fn ln(self) -> $name { self.each(B::ln) }
            #[track_caller]
            pub fn log2(self) -> $name { self.each(B::log2) }
            #[track_caller]
            pub fn powf(self, n: B) -> $name { self.each(|a| a.powf(n)) }
            #[track_caller]
            pub fn min_element(self) -> B {
                let l = [$(self.$c),*];
                let mut m = l[$n - 1];
                // As `min`: continuous, so a tie within the bounds takes the
                // larger bound instead of a flag (`x < m` on B would flag it).
                for x in l[..$n - 1].iter().rev() { m = x.pick(m, x.v < m.v); }
                m
            }
            #[track_caller]
            pub fn max_element(self) -> B {
                let l = [$(self.$c),*];
                let mut m = l[$n - 1];
                for x in l[..$n - 1].iter().rev() { m = x.pick(m, x.v > m.v); }
                m
            }
        }
        impl Add for $name { type Output = $name; #[track_caller] fn add(self, o: $name) -> $name { $name { $($c: self.$c + o.$c),* } } }
        impl Sub for $name { type Output = $name; #[track_caller] fn sub(self, o: $name) -> $name { $name { $($c: self.$c - o.$c),* } } }
        impl Mul for $name { type Output = $name; #[track_caller] fn mul(self, o: $name) -> $name { $name { $($c: self.$c * o.$c),* } } }
        impl Div for $name { type Output = $name; #[track_caller] fn div(self, o: $name) -> $name { $name { $($c: self.$c / o.$c),* } } }
        // WGSL's vector `%` (no helper): a lane divided by infinity is NaN
        // there, the dividend in Rust.
        impl Rem for $name { type Output = $name; #[track_caller] fn rem(self, o: $name) -> $name { $(if o.$c.v.is_infinite() { flag_domain_gpu("vector % by an infinite lane (NaN in WGSL)", o.$c.v); })* $name { $($c: self.$c % o.$c),* } } }
        impl Add<B> for $name { type Output = $name; #[track_caller] fn add(self, s: B) -> $name { $name { $($c: self.$c + s),* } } }
        impl Sub<B> for $name { type Output = $name; #[track_caller] fn sub(self, s: B) -> $name { $name { $($c: self.$c - s),* } } }
        impl Mul<B> for $name { type Output = $name; #[track_caller] fn mul(self, s: B) -> $name { $name { $($c: self.$c * s),* } } }
        impl Div<B> for $name { type Output = $name; #[track_caller] fn div(self, s: B) -> $name { $name { $($c: self.$c / s),* } } }
        impl Rem<B> for $name { type Output = $name; #[track_caller] fn rem(self, s: B) -> $name { if s.v.is_infinite() { flag_domain_gpu("vector % by an infinite lane (NaN in WGSL)", s.v); } $name { $($c: self.$c % s),* } } }
        impl Add<$name> for B { type Output = $name; #[track_caller] fn add(self, v: $name) -> $name { $name { $($c: self + v.$c),* } } }
        impl Sub<$name> for B { type Output = $name; #[track_caller] fn sub(self, v: $name) -> $name { $name { $($c: self - v.$c),* } } }
        impl Mul<$name> for B { type Output = $name; #[track_caller] fn mul(self, v: $name) -> $name { $name { $($c: self * v.$c),* } } }
        impl Div<$name> for B { type Output = $name; #[track_caller] fn div(self, v: $name) -> $name { $name { $($c: self / v.$c),* } } }
        impl Rem<$name> for B { type Output = $name; #[track_caller] fn rem(self, v: $name) -> $name { $name { $($c: self % v.$c),* } } }
        impl Neg for $name { type Output = $name; fn neg(self) -> $name { self.each(|a| -a) } }
        assign_ops!($name, $name: AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /, RemAssign rem_assign %);
        assign_ops!($name, B: AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /, RemAssign rem_assign %);
    };
}

bvec!(BVec2, bvec2, 2, [x, y], glam::DVec2, glam::Vec2, B::round);
bvec!(
    BVec3,
    bvec3,
    3,
    [x, y, z],
    glam::DVec3,
    glam::Vec3,
    B::round
);
// SIMD glam's Vec4 rounds halfway cases to even.
bvec!(
    BVec4,
    bvec4,
    4,
    [x, y, z, w],
    glam::DVec4,
    glam::Vec4,
    B::round_simd
);

impl BVec2 {
    pub const X: BVec2 = BVec2::lanes([1.0, 0.0]);
    pub const Y: BVec2 = BVec2::lanes([0.0, 1.0]);
    pub const NEG_X: BVec2 = BVec2::lanes([-1.0, 0.0]);
    pub const NEG_Y: BVec2 = BVec2::lanes([0.0, -1.0]);
    #[track_caller]
    pub fn extend(self, z: B) -> BVec3 {
        BVec3::new(self.x, self.y, z)
    }
}

impl BVec3 {
    pub const X: BVec3 = BVec3::lanes([1.0, 0.0, 0.0]);
    pub const Y: BVec3 = BVec3::lanes([0.0, 1.0, 0.0]);
    pub const Z: BVec3 = BVec3::lanes([0.0, 0.0, 1.0]);
    pub const NEG_X: BVec3 = BVec3::lanes([-1.0, 0.0, 0.0]);
    pub const NEG_Y: BVec3 = BVec3::lanes([0.0, -1.0, 0.0]);
    pub const NEG_Z: BVec3 = BVec3::lanes([0.0, 0.0, -1.0]);
    #[track_caller]
    pub fn cross(self, o: BVec3) -> BVec3 {
        BVec3::new(
            self.y * o.z - o.y * self.z,
            self.z * o.x - o.z * self.x,
            self.x * o.y - o.x * self.y,
        )
    }
    #[track_caller]
    pub fn extend(self, w: B) -> BVec4 {
        BVec4::new(self.x, self.y, self.z, w)
    }
    #[track_caller]
    pub fn truncate(self) -> BVec2 {
        BVec2::new(self.x, self.y)
    }
}

impl BVec4 {
    pub const X: BVec4 = BVec4::lanes([1.0, 0.0, 0.0, 0.0]);
    pub const Y: BVec4 = BVec4::lanes([0.0, 1.0, 0.0, 0.0]);
    pub const Z: BVec4 = BVec4::lanes([0.0, 0.0, 1.0, 0.0]);
    pub const W: BVec4 = BVec4::lanes([0.0, 0.0, 0.0, 1.0]);
    pub const NEG_X: BVec4 = BVec4::lanes([-1.0, 0.0, 0.0, 0.0]);
    pub const NEG_Y: BVec4 = BVec4::lanes([0.0, -1.0, 0.0, 0.0]);
    pub const NEG_Z: BVec4 = BVec4::lanes([0.0, 0.0, -1.0, 0.0]);
    pub const NEG_W: BVec4 = BVec4::lanes([0.0, 0.0, 0.0, -1.0]);
    #[track_caller]
    pub fn truncate(self) -> BVec3 {
        BVec3::new(self.x, self.y, self.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_operations_add_no_rounding() {
        let a = B::input(3.0e38);
        let half = B::lit(0.5, 0.5);
        let h = a * half;
        assert_eq!((h.ec, h.eg, h.ef), (0.0, 0.0, 0.0));
        let z = h - h;
        assert_eq!((z.v, z.ec, z.eg, z.ef), (0.0, 0.0, 0.0, 0.0));
        // 0.1 * 0.3 is not an f32 value: half an ULP on every side.
        let p = B::input(0.1) * B::input(0.3);
        assert!(p.ec > 0.0 && p.eg > 0.0);
        assert_eq!(p.ef, 0.0); // exact in f64
                               // 1 + 2^-60 is not exact in f64 either.
        let s = B::input(1.0) + B::input(2f32.powi(-60));
        assert!(s.ec > 0.0 && s.ef > 0.0);
        // An operand that already carries error keeps the rounding term.
        let q = p * half;
        assert!(q.ec >= p.ec * 0.5 && q.ec > 0.0);
    }

    #[test]
    fn dot_bounds_any_order_of_its_sum() {
        // Left to right, (2^30 - 2^30) + 1 = 1 exactly; a GPU adding
        // 2^30 + (-2^30 + 1) gets 0. The GPU bound must cover that.
        let a = BVec3::new(
            B::input(2f32.powi(30)),
            B::input(-(2f32.powi(30))),
            B::input(1.0),
        );
        let d = a.dot(BVec3::splat(B::input(1.0)));
        assert_eq!(d.v, 1.0);
        assert_eq!(d.ec, 0.0); // glam's order is exact
        assert!(d.eg >= 1.0, "{d:?}");
        // Vec4 (SIMD in glam on this target: pairwise) gets the any-order
        // bound on the CPU as well.
        let a4 = BVec4::new(
            B::input(2f32.powi(30)),
            B::input(-(2f32.powi(30))),
            B::input(1.0),
            B::input(0.0),
        );
        let d4 = a4.dot(BVec4::splat(B::input(1.0)));
        assert!(d4.ec >= 1.0 && d4.eg >= 1.0, "{d4:?}");
        // An exact zero vector stays exact.
        let z = BVec3::splat(B::input(0.0)).dot(BVec3::splat(B::input(3.0)));
        assert_eq!((z.ec, z.eg, z.ef), (0.0, 0.0, 0.0));
    }

    #[test]
    fn gpu_rounding_may_go_either_way_and_subnormals_flush() {
        // 1 + 2^-24 is halfway: the CPU rounds to even (0.5 ULP), a GPU may
        // return either neighbour, each 2^-24 away; just above halfway, the
        // far neighbour is further than the CPU's.
        let s = B::input(1.0) + B::input(2f32.powi(-24));
        assert_eq!(s.ec, 0.5 * f32::EPSILON as f64);
        assert_eq!(s.eg, 0.5 * f32::EPSILON as f64);
        let s = B::input(1.0) + B::input(2f32.powi(-24) + 2f32.powi(-30));
        assert_eq!(s.eg, 0.5 * f32::EPSILON as f64 + 2f64.powi(-30));
        assert!(s.ec <= s.eg);
        // A subnormal constant may be flushed on the GPU.
        let tiny = B::lit(1.0e-40, 1.0e-40);
        assert!(tiny.eg >= 1.0e-40 * 0.99);
        // An integer the GPU converts inexactly: up to 1 ULP.
        let big = Cast::to_b(16_777_217i32);
        assert_eq!(big.ec, 1.0);
        assert_eq!(big.eg, 2.0);
    }

    #[test]
    fn ulp_of_one_is_epsilon() {
        assert_eq!(ulp32(1.0), f32::EPSILON as f64);
        assert_eq!(ulp32(1.5), f32::EPSILON as f64);
        assert_eq!(ulp32(2.0), 2.0 * f32::EPSILON as f64);
        assert_eq!(ulp64(1.0), f64::EPSILON);
    }

    #[test]
    fn division_gets_the_wgsl_budget_on_the_gpu_and_half_an_ulp_on_the_cpu() {
        let q = B::input(1.0) / B::input(3.0);
        let u = ulp32(1.0 / 3.0);
        assert_eq!(q.ec, 0.5 * u);
        // The CTS's reading of 2.5 ULP: around either neighbour, rounded
        // outward by the next operation.
        // (1/3 lies between two f32s 2^-25 apart: 2.5 of them around
        // each, then the far end rounded outward.)
        assert!(q.eg >= 3.5 * u && q.eg <= 4.5 * u, "{q:?}");
    }

    #[test]
    fn cancellation_grows_the_bound() {
        // 1 - cos(x) for tiny x: the bound is far larger than the result.
        reset_flags();
        let x = B::input(1.0e-3);
        let r = B::exact(1.0) - x.cos();
        assert!(r.eg > r.v.abs(), "{r:?}");
        // 2 sin^2(x/2): relative bound stays small on the CPU.
        let h = x * B::exact(0.5);
        let s = h.sin();
        let r2 = B::exact(2.0) * s * s;
        assert!(r2.ec < 1e-6 * r2.v, "{r2:?}");
    }

    #[test]
    fn a_nan_is_named_as_nan_and_an_overflow_as_an_overflow() {
        reset_flags();
        let _ = B::input(0.0) / B::input(0.0);
        let r = reasons();
        assert!(r.iter().any(|r| r.why.contains("NaN")), "{r:?}");
        assert!(!r.iter().any(|r| r.why.contains("overflows")), "{r:?}");
        reset_flags();
        let _ = B::input(f32::MAX) * B::input(2.0);
        assert!(reasons().iter().any(|r| r.why.contains("overflows f32")));
    }

    #[test]
    fn comparisons_inside_the_bound_are_flagged() {
        reset_flags();
        let a = B::input(1.0) / B::input(3.0);
        let _ = a < B::exact(1.0 / 3.0);
        assert_eq!(flags().ambiguous, 1);
        reset_flags();
        let _ = a < B::exact(0.5);
        assert_eq!(flags().ambiguous, 0);
    }

    #[test]
    fn the_gpu_bounds_follow_every_wgsl_rule_the_review_found_missing() {
        // asin, acos: the worse of an absolute error and the inherited
        // formula (6.81e-5, 6.77e-5); tanh: inherited from sinh / cosh
        // alone (the CTS's `tanhInterval`), well below 1e-5 at 0.1.
        assert!(B::input(1e-3).asin().eg >= 6.81e-5);
        assert!(B::input(0.99999).acos().eg >= 6.77e-5);
        let t = B::input(0.1).tanh().eg;
        assert!(t > 0.0 && t < 1.0e-5, "{t}");
        // pow(-1, odd) computes pow(1, y) = exp2(y * log2(1)) on the GPU,
        // whose log2 may be off by 2^-21: not exact.
        let p = B::input(-1.0).powf(B::input(1001.0));
        assert_eq!(p.v, -1.0);
        assert!(p.eg >= 1001.0 * 2f64.powi(-21) * 0.5, "{p:?}");
        // ln of a product just past 2 that the GPU may round to 2.0,
        // inside [0.5, 2], where ln may be off by 2^-21.
        let x = B::input(1.1) * B::input(1.818_181_9);
        assert!(x.v > 2.0 && x.v - x.eg <= 2.0, "{x:?}");
        assert!(x.ln().eg >= 2f64.powi(-21), "{:?}", x.ln());
        // sqrt just below 4: the division's 2.5 ULP taken in the binade
        // of 2, where 1 / inverseSqrt may land: 1.07e-6 is permitted.
        assert!(B::input(3.999_999_8).sqrt().eg >= 1.07e-6);
        // atan2 with y of either sign and an x that may be negative on one
        // side: the ±π jump is within reach, ambiguous.
        reset_flags();
        let e = B {
            v: 1e-7,
            ec: 2e-7,
            eg: 2e-7,
            ef: 2e-7,
        };
        let _ = e.atan2(e);
        assert!(flags().ambiguous > 0);
        // sin of a value just below pi whose GPU bound reaches past it:
        // outside WGSL's accuracy domain on the GPU.
        reset_flags();
        let near_pi = B {
            v: std::f64::consts::PI - 1e-8,
            ec: 0.0,
            eg: 1e-7,
            ef: 0.0,
        };
        assert!(near_pi.sin().eg.is_infinite());
        assert!(flags().out_of_domain > 0);
        // A divisor just above 2^-126 whose GPU bound reaches below it.
        reset_flags();
        let small = B {
            v: 1.2e-38,
            ec: 0.0,
            eg: 1e-39,
            ef: 0.0,
        };
        assert!((B::exact(1.0) / small).eg.is_infinite());
    }
}
