//! The error-bound twin's GPU bounds against the acceptance intervals of the
//! WebGPU conformance suite's reading of WGSL's accuracy rules
//! (`lighting_tests::acceptance`): every f32 a conforming GPU may return
//! lies within the bound, and where a conforming GPU may return anything,
//! the bound makes no promise (the lane is flagged).
//!
//! Two parts: a table of cases with the interval each expects (the
//! reference reproduces them exactly), and a sampled run of ~160,000 lanes
//! over every builtin and operator the subset maps to and the light model's
//! compound expressions.

use lighting_core::bound::{self, BVec3, B};
use lighting_tests::acceptance::{self as acc, op, Interval, MAX, MIN_NORMAL, PI_F32};

type V = op::V;

fn iv(x: f32) -> Interval {
    Interval::point(x as f64)
}

fn v3(a: &[f32]) -> V {
    a.iter().map(|&x| iv(x)).collect()
}

fn b3(a: &[f32]) -> BVec3 {
    BVec3::new(B::input(a[0]), B::input(a[1]), B::input(a[2]))
}

/// One builtin, operator or compound: its bound twin and its reference,
/// per output lane.
struct Case {
    name: &'static str,
    arity: usize,
    /// Any-order sums (dot and what inherits it: wider by design) and the
    /// model's compound expressions (a symmetric bound around the exact
    /// value, where the suite's interval of a chain is lopsided): measured,
    /// not held to the tightness limit.
    any_order: bool,
    inputs: fn(&mut Rng) -> Vec<f32>,
    bound: fn(&[f32]) -> Vec<B>,
    reference: fn(&[f32]) -> Vec<Interval>,
}

/// xorshift64*: deterministic inputs.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    /// Any finite f32, subnormals and zeros included.
    fn bits(&mut self) -> f32 {
        loop {
            let x = f32::from_bits(self.next() as u32);
            if x.is_finite() {
                return x;
            }
        }
    }
    /// A value near one of the places where the rules change.
    fn special(&mut self) -> f32 {
        const S: [f32; 14] = [
            0.0,
            1.0,
            -1.0,
            0.5,
            2.0,
            std::f32::consts::PI,
            -std::f32::consts::PI,
            std::f32::consts::FRAC_PI_2,
            f32::MIN_POSITIVE,
            f32::MAX,
            1.0e-40,
            8.5e37,
            88.0,
            -103.0,
        ];
        let s = S[(self.next() % S.len() as u64) as usize];
        let steps = (self.next() % 5) as i32 - 2;
        let mut x = s;
        for _ in 0..steps.abs() {
            x = if steps > 0 {
                x.next_up()
            } else {
                x.next_down()
            };
        }
        if x.is_finite() {
            x
        } else {
            s
        }
    }
    /// A mixture: typical values in [-r, r], any f32, values near the
    /// rules' edges.
    fn mixed(&mut self, r: f32) -> f32 {
        match self.next() % 10 {
            0..=4 => self.range(-r, r),
            5 | 6 => self.bits(),
            _ => self.special(),
        }
    }
}

macro_rules! unary_case {
    ($name:expr, $r:expr, $b:expr, $ref:expr) => {
        Case {
            name: $name,
            arity: 1,
            any_order: false,
            inputs: |g| vec![g.mixed($r)],
            bound: |a| vec![$b(B::input(a[0]))],
            reference: |a| vec![$ref(iv(a[0]))],
        }
    };
}

macro_rules! binary_case {
    ($name:expr, $r:expr, $b:expr, $ref:expr) => {
        Case {
            name: $name,
            arity: 2,
            any_order: false,
            inputs: |g| {
                let x = g.mixed($r);
                // One in four pairs close together (cancellation, ratios
                // near 1).
                let y = if g.next() % 4 == 0 {
                    let mut y = x;
                    for _ in 0..(g.next() % 4) {
                        y = y.next_up();
                    }
                    if y.is_finite() {
                        y
                    } else {
                        x
                    }
                } else {
                    g.mixed($r)
                };
                vec![x, y]
            },
            bound: |a| vec![$b(B::input(a[0]), B::input(a[1]))],
            reference: |a| vec![$ref(iv(a[0]), iv(a[1]))],
        }
    };
}

fn cases() -> Vec<Case> {
    vec![
        binary_case!("x + y", 4.0, |x, y| x + y, op::add),
        binary_case!("x - y", 4.0, |x, y| x - y, op::sub),
        binary_case!("x * y", 4.0, |x, y| x * y, op::mul),
        binary_case!("x / y", 4.0, |x, y| x / y, op::div),
        binary_case!("min", 4.0, B::min, op::min),
        binary_case!("max", 4.0, B::max, op::max),
        unary_case!("-x", 4.0, |x: B| -x, op::neg),
        unary_case!("abs", 4.0, B::abs, op::abs),
        unary_case!("sqrt", 4.0, B::sqrt, op::sqrt),
        unary_case!("recip", 4.0, B::recip, |x| op::div(Interval::point(1.0), x)),
        unary_case!("exp", 20.0, B::exp, op::exp),
        unary_case!("exp2", 20.0, B::exp2, op::exp2),
        unary_case!("ln", 4.0, B::ln, op::ln),
        unary_case!("log2", 4.0, B::log2, op::log2),
        Case {
            name: "powf (the WGSL helper)",
            arity: 2,
            any_order: false,
            inputs: |g| vec![g.mixed(4.0), g.mixed(8.0)],
            bound: |a| vec![B::input(a[0]).powf(B::input(a[1]))],
            reference: |a| vec![op::rs_powf(a[0], a[1])],
        },
        unary_case!("sin", 3.2, B::sin, op::sin),
        unary_case!("cos", 3.2, B::cos, op::cos),
        unary_case!("tan", 3.2, B::tan, op::tan),
        unary_case!("asin", 1.0, B::asin, op::asin),
        unary_case!("acos", 1.0, B::acos, op::acos),
        unary_case!("atan", 4.0, B::atan, op::atan),
        Case {
            name: "atan2 (the WGSL helper)",
            arity: 2,
            any_order: false,
            inputs: |g| vec![g.mixed(4.0), g.mixed(4.0)],
            bound: |a| vec![B::input(a[0]).atan2(B::input(a[1]))],
            reference: |a| vec![op::rs_atan2(a[0], a[1])],
        },
        unary_case!("sinh", 4.0, B::sinh, op::sinh),
        unary_case!("cosh", 4.0, B::cosh, op::cosh),
        unary_case!("tanh", 4.0, B::tanh, op::tanh),
        unary_case!("floor", 4.0, B::floor, op::floor),
        unary_case!("ceil", 4.0, B::ceil, op::ceil),
        unary_case!("trunc", 4.0, B::trunc, op::trunc),
        Case {
            name: "clamp",
            arity: 3,
            any_order: false,
            inputs: |g| {
                let (a, b) = (g.mixed(2.0), g.mixed(2.0));
                vec![g.mixed(2.0), a.min(b), a.max(b)]
            },
            bound: |a| vec![B::input(a[0]).clamp(B::input(a[1]), B::input(a[2]))],
            reference: |a| vec![op::clamp(iv(a[0]), iv(a[1]), iv(a[2]))],
        },
        Case {
            name: "mul_add",
            arity: 3,
            any_order: false,
            inputs: |g| vec![g.mixed(4.0), g.mixed(4.0), g.mixed(4.0)],
            bound: |a| vec![B::input(a[0]).mul_add(B::input(a[1]), B::input(a[2]))],
            reference: |a| vec![op::fma(iv(a[0]), iv(a[1]), iv(a[2]))],
        },
        Case {
            name: "dot",
            arity: 6,
            any_order: true,
            inputs: |g| (0..6).map(|_| g.mixed(4.0)).collect(),
            bound: |a| vec![b3(&a[..3]).dot(b3(&a[3..]))],
            reference: |a| vec![op::dot(&v3(&a[..3]), &v3(&a[3..]))],
        },
        Case {
            name: "length",
            arity: 3,
            any_order: true,
            inputs: |g| (0..3).map(|_| g.mixed(4.0)).collect(),
            bound: |a| vec![b3(a).length()],
            reference: |a| vec![op::length(&v3(a))],
        },
        Case {
            name: "distance",
            arity: 6,
            any_order: true,
            inputs: |g| (0..6).map(|_| g.mixed(4.0)).collect(),
            bound: |a| vec![b3(&a[..3]).distance(b3(&a[3..]))],
            reference: |a| vec![op::distance(&v3(&a[..3]), &v3(&a[3..]))],
        },
        Case {
            name: "normalize",
            arity: 3,
            any_order: true,
            inputs: |g| (0..3).map(|_| g.mixed(4.0)).collect(),
            bound: |a| {
                let n = b3(a).normalize();
                vec![n.x, n.y, n.z]
            },
            reference: |a| op::normalize(&v3(a)),
        },
        // The light model's compound expressions, as the WGSL evaluates
        // them (source order).
        Case {
            name: "spot edge 1 - (1 - a) / (1 - c)",
            arity: 2,
            any_order: true,
            inputs: |g| {
                let c = g.range(0.5, 1.0);
                let a = if g.next() % 2 == 0 {
                    let mut a = c;
                    for _ in 0..(g.next() % 8) {
                        a = a.next_up();
                    }
                    a
                } else {
                    g.range(c, 1.0)
                };
                vec![a, c]
            },
            bound: |x| {
                let one = B::exact(1.0);
                vec![one - (one - B::input(x[0])) / (one - B::input(x[1]))]
            },
            reference: |x| {
                let one = Interval::point(1.0);
                vec![op::sub(
                    one,
                    op::div(op::sub(one, iv(x[0])), op::sub(one, iv(x[1]))),
                )]
            },
        },
        Case {
            name: "smoothstep t * t * (3 - 2 t), t = clamp((x - e0) / (e1 - e0), 0, 1)",
            arity: 3,
            any_order: true,
            inputs: |g| {
                let e0 = g.range(0.5, 0.99);
                let e1 = g.range(e0, 1.0);
                vec![g.range(0.4, 1.0), e0, e1]
            },
            bound: |x| {
                let (v, e0, e1) = (B::input(x[0]), B::input(x[1]), B::input(x[2]));
                let t = ((v - e0) / (e1 - e0)).clamp(B::exact(0.0), B::exact(1.0));
                vec![t * t * (B::exact(3.0) - B::exact(2.0) * t)]
            },
            reference: |x| {
                let (v, e0, e1) = (iv(x[0]), iv(x[1]), iv(x[2]));
                let t = op::clamp(
                    op::div(op::sub(v, e0), op::sub(e1, e0)),
                    Interval::point(0.0),
                    Interval::point(1.0),
                );
                let p = Interval::point;
                vec![op::mul(op::mul(t, t), op::sub(p(3.0), op::mul(p(2.0), t)))]
            },
        },
        Case {
            name: "attenuation 1 / (q d d + l d + c)",
            arity: 4,
            any_order: true,
            inputs: |g| {
                vec![
                    g.range(0.0, 100.0),
                    g.range(0.0, 2.0),
                    g.range(0.0, 1.0),
                    g.range(1.0e-3, 1.0),
                ]
            },
            bound: |x| {
                let (d, q, l, c) = (
                    B::input(x[0]),
                    B::input(x[1]),
                    B::input(x[2]),
                    B::input(x[3]),
                );
                vec![B::exact(1.0) / (q * d * d + l * d + c)]
            },
            reference: |x| {
                let (d, q, l, c) = (iv(x[0]), iv(x[1]), iv(x[2]), iv(x[3]));
                let den = op::add(op::add(op::mul(op::mul(q, d), d), op::mul(l, d)), c);
                vec![op::div(Interval::point(1.0), den)]
            },
        },
        Case {
            name: "normalize(l - p)",
            arity: 6,
            any_order: true,
            inputs: |g| (0..6).map(|_| g.range(-10.0, 10.0)).collect(),
            bound: |x| {
                let n = (b3(&x[..3]) - b3(&x[3..])).normalize();
                vec![n.x, n.y, n.z]
            },
            reference: |x| op::normalize(&op::vsub(&v3(&x[..3]), &v3(&x[3..]))),
        },
        Case {
            name: "powf(x, shininess)",
            arity: 2,
            any_order: true,
            inputs: |g| vec![g.range(0.0, 1.0), g.range(1.0, 1000.0)],
            bound: |x| vec![B::input(x[0]).powf(B::input(x[1]))],
            reference: |x| vec![op::rs_powf(x[0], x[1])],
        },
        Case {
            name: "smooth cone clamp(c s + o, 0, 1)^2",
            arity: 3,
            any_order: true,
            inputs: |g| vec![g.range(0.5, 1.0), g.range(1.0, 1.0e4), g.range(-1.0e4, 0.0)],
            bound: |x| {
                let t = (B::input(x[0]) * B::input(x[1]) + B::input(x[2]))
                    .clamp(B::exact(0.0), B::exact(1.0));
                vec![t * t]
            },
            reference: |x| {
                let t = op::clamp(
                    op::add(op::mul(iv(x[0]), iv(x[1])), iv(x[2])),
                    Interval::point(0.0),
                    Interval::point(1.0),
                );
                vec![op::mul(t, t)]
            },
        },
    ]
}

/// The f32 values a GPU may return inside `i`: its innermost f32s.
fn f32_hull(i: Interval) -> (f64, f64) {
    let up = |x: f64| {
        let f = x as f32;
        if (f as f64) < x {
            f.next_up() as f64
        } else {
            f as f64
        }
    };
    let down = |x: f64| {
        let f = x as f32;
        if (f as f64) > x {
            f.next_down() as f64
        } else {
            f as f64
        }
    };
    (up(i.lo), down(i.hi))
}

#[derive(Default)]
struct Tally {
    lanes: usize,
    unbounded: usize,
    any_but_bounded: usize,
    outside: usize,
    loose: usize,
    worst_ratio: f64,
    widest: f64,
    examples: Vec<String>,
}

/// Lanes per case: ~160,000 over the 40 cases.
const LANES: usize = 4_000;

/// How far outside the bound an accepted f32 may lie: 1 % of the bound
/// (the bound is first order; the suite's intervals are exact), and
/// nothing where the bound is 0.
const SLACK: f64 = 0.01;

/// How much wider than the suite's half-width a bound may be in the normal
/// range (the target; any-order sums excepted).
const TIGHT: f64 = 2.0;

fn run(case: &Case, lanes: usize, seed: u64) -> Tally {
    let mut g = Rng(seed);
    // `CTS_BOUNDS_DUMP=file`: every lane's reference interval, for holding
    // the reference against another implementation of the rules.
    let mut dump = std::env::var_os("CTS_BOUNDS_DUMP").map(|p| {
        std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(p)
            .expect("CTS_BOUNDS_DUMP is writable")
    });
    let mut t = Tally::default();
    for _ in 0..lanes {
        let x = (case.inputs)(&mut g);
        assert_eq!(x.len(), case.arity, "{}", case.name);
        bound::reset_flags();
        let b = (case.bound)(&x);
        let flags = bound::flags();
        let r = (case.reference)(&x);
        if let Some(d) = dump.as_mut() {
            use std::io::Write;
            let args: Vec<String> = x.iter().map(|&v| format!("{:e}", v as f64)).collect();
            for r in &r {
                let _ = writeln!(
                    d,
                    "{}\t{}\t{:e}\t{:e}",
                    case.name,
                    args.join(","),
                    r.lo,
                    r.hi
                );
            }
        }
        for (b, r) in b.iter().zip(&r) {
            t.lanes += 1;
            if !flags.bounded() {
                t.unbounded += 1;
                continue;
            }
            if r.is_any() {
                t.any_but_bounded += 1;
                if t.examples.len() < 6 {
                    t.examples.push(format!(
                        "{:?}: any value accepted, bound {:e} +- {:e}",
                        x, b.v, b.eg
                    ));
                }
                continue;
            }
            let (lo, hi) = f32_hull(*r);
            let excess = (b.v - b.eg - lo).max(hi - (b.v + b.eg));
            let ratio = (b.v - lo).abs().max((hi - b.v).abs()) / b.eg;
            if ratio.is_finite() {
                t.worst_ratio = t.worst_ratio.max(ratio);
            }
            if excess > SLACK * b.eg {
                t.outside += 1;
                if t.examples.len() < 6 {
                    t.examples.push(format!(
                        "{:?}: accepted [{:e}, {:e}], bound {:e} +- {:e} ({ratio:.3}x)",
                        x, lo, hi, b.v, b.eg
                    ));
                }
            }
            let half = (r.hi - r.lo) / 2.0;
            // The normal range: normal (or zero) operands, a result well
            // inside f32's normal range (where flushing, and the ULP of
            // 2^-126 below it, make the suite's intervals lopsided around
            // the exact value).
            let normal_inputs = x.iter().all(|&v| v == 0.0 || v.abs() >= f32::MIN_POSITIVE);
            if half > 0.0
                && normal_inputs
                && r.lo.abs().min(r.hi.abs()) >= MIN_NORMAL * 2f64.powi(24)
                && r.hi.abs() < MAX / 2.0
            {
                let w = b.eg / half;
                if w > t.widest && std::env::var_os("CTS_BOUNDS_DEBUG").is_some() {
                    eprintln!(
                        "{}: widest {w:.3} at {:?}: accepted [{:e}, {:e}], bound {:e} +- {:e}",
                        case.name, x, r.lo, r.hi, b.v, b.eg
                    );
                }
                t.widest = t.widest.max(w);
                // (A bound of exactly 2x, the far neighbour of a result
                // between two f32s, computes as 2 within f64's rounding.)
                if !case.any_order && w > TIGHT * (1.0 + 2f64.powi(-40)) {
                    t.loose += 1;
                }
            }
        }
    }
    t
}

#[test]
fn every_f32_a_conforming_gpu_may_return_lies_within_the_bound() {
    let cases = cases();
    let mut failures = Vec::new();
    let (mut lanes, mut unbounded) = (0, 0);
    eprintln!("| case | lanes | flagged | any but bounded | outside | worst accepted/bound | widest bound/half-width | looser than {TIGHT}x |");
    eprintln!("|---|---:|---:|---:|---:|---:|---:|---:|");
    for (i, case) in cases.iter().enumerate() {
        let t = run(case, LANES, 0x9e37_79b9_7f4a_7c15 ^ (i as u64 + 1));
        eprintln!(
            "| {} | {} | {} | {} | {} | {:.3} | {:.2} | {} |",
            case.name,
            t.lanes,
            t.unbounded,
            t.any_but_bounded,
            t.outside,
            t.worst_ratio,
            t.widest,
            t.loose
        );
        lanes += t.lanes;
        unbounded += t.unbounded;
        if t.any_but_bounded + t.outside + t.loose > 0 {
            failures.push(format!("{}: {}", case.name, t.examples.join("; ")));
        }
        // Each case must reach lanes the bound holds to something.
        assert!(
            t.lanes - t.unbounded > t.lanes / 10,
            "{}: only {} of {} lanes bounded",
            case.name,
            t.lanes - t.unbounded,
            t.lanes
        );
    }
    eprintln!("{lanes} lanes, {unbounded} flagged");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Cases with the interval the suite's reading gives each (computed from
/// the rules by hand, and by the reference).
#[test]
fn the_reference_reproduces_the_rules_on_the_table() {
    let p = Interval::point;
    let ulp1 = 2f64.powi(-23);
    let table: Vec<(&str, Interval, Interval)> = vec![
        // Correctly rounded: either neighbour; an exact result itself.
        (
            "1 + 2^-24",
            op::add(p(1.0), p(2f64.powi(-24))),
            Interval {
                lo: 1.0,
                hi: 1.0 + ulp1,
            },
        ),
        ("1 + 1", op::add(p(1.0), p(1.0)), p(2.0)),
        // A subnormal result may be flushed: 0 joins its neighbours.
        (
            "2^-63 * 2^-64",
            op::mul(p(2f64.powi(-63)), p(2f64.powi(-64))),
            Interval {
                lo: 0.0,
                hi: 2f64.powi(-127),
            },
        ),
        // k ULP around each neighbour, each in its own ULP.
        (
            "1 / 4",
            op::div(p(1.0), p(4.0)),
            Interval {
                lo: 0.25 - 2.5 * 2f64.powi(-26),
                hi: 0.25 + 2.5 * 2f64.powi(-26),
            },
        ),
        // An exact 0 quotient: the ULP of 0 is 2^-126.
        (
            "0 / 1",
            op::div(p(0.0), p(1.0)),
            Interval {
                lo: -2.5 * MIN_NORMAL,
                hi: 2.5 * MIN_NORMAL,
            },
        ),
        ("1 / 0", op::div(p(1.0), p(0.0)), Interval::ANY),
        ("1 / 1e-40", op::div(p(1.0), iv(1.0e-40)), Interval::ANY),
        (
            "1 / 2^127",
            op::div(p(1.0), p(2f64.powi(127))),
            Interval::ANY,
        ),
        // sqrt inherits 1 / inverseSqrt: undefined at 0 and subnormals.
        ("sqrt 0", op::sqrt(p(0.0)), Interval::ANY),
        ("sqrt 1e-40", op::sqrt(iv(1.0e-40)), Interval::ANY),
        ("sqrt -1", op::sqrt(p(-1.0)), Interval::ANY),
        (
            "inverseSqrt 4",
            op::inverse_sqrt(p(4.0)),
            Interval {
                lo: 0.5 - 2.0 * 2f64.powi(-25),
                hi: 0.5 + 2.0 * 2f64.powi(-25),
            },
        ),
        ("log 0", op::ln(p(0.0)), Interval::ANY),
        (
            "log 1",
            op::ln(p(1.0)),
            Interval {
                lo: -(2f64.powi(-21)),
                hi: 2f64.powi(-21),
            },
        ),
        (
            "exp 0",
            op::exp(p(0.0)),
            Interval {
                lo: 1.0 - 3.0 * 2f64.powi(-24),
                hi: 1.0 + 3.0 * 2f64.powi(-24),
            },
        ),
        ("exp 89", op::exp(p(89.0)), Interval::ANY),
        // sin and cos: [-pi, pi] with the f32 pi (above pi).
        ("sin pi_f32", op::sin(p(PI_F32)), {
            let s = PI_F32.sin();
            let n = acc::neighbours(s);
            Interval {
                lo: n[0] - 2f64.powi(-11),
                hi: n[n.len() - 1] + 2f64.powi(-11),
            }
        }),
        ("sin 3.15", op::sin(iv(3.15)), Interval::ANY),
        ("atan2 0 1", op::atan2(p(0.0), p(1.0)), Interval::ANY),
        (
            "atan 0",
            op::atan(p(0.0)),
            Interval {
                lo: -4096.0 * MIN_NORMAL,
                hi: 4096.0 * MIN_NORMAL,
            },
        ),
        ("asin 0", op::asin(p(0.0)), Interval::ANY),
        ("asin 1", op::asin(p(1.0)), Interval::ANY),
        ("acos 0", op::acos(p(0.0)), Interval::ANY),
        ("pow 0 1", op::pow(p(0.0), p(1.0)), Interval::ANY),
        ("pow -2 2", op::pow(p(-2.0), p(2.0)), Interval::ANY),
        // Two subnormal operands (0 counts as one): either may be returned.
        (
            "max 0 -1e-40",
            op::max(p(0.0), iv(-1.0e-40)),
            Interval {
                lo: -1.0e-40f32 as f64,
                hi: 0.0,
            },
        ),
        ("min 1 2", op::min(p(1.0), p(2.0)), p(1.0)),
        ("length 0", op::length(&vec![p(0.0); 3]), Interval::ANY),
        (
            "normalize 0",
            op::normalize(&vec![p(0.0); 3])[0],
            Interval::ANY,
        ),
        // 3 + 2|x| ULP near zero: the ULP is 2^-126.
        ("exp -104", op::exp(p(-104.0)), {
            let c = acc::neighbours((-104f64).exp());
            let k = 3.0 + 2.0 * 104.0;
            Interval {
                lo: (c[0] - k * MIN_NORMAL).min(0.0),
                hi: c[c.len() - 1] + k * MIN_NORMAL,
            }
        }),
    ];
    for (name, got, want) in table {
        assert_eq!(got, want, "{name}");
    }
}

/// More builtins and operators, each with the interval the WebGPU CTS's
/// own `FP.f32` interval functions give it (gpuweb/cts
/// `src/webgpu/util/floating_point.ts`, run under node), which the
/// reference reproduces to the bit.
#[test]
fn the_reference_gives_the_suites_intervals_bit_for_bit() {
    let p = Interval::point;
    #[rustfmt::skip]
    let table: Vec<(&str, Interval, Interval)> = vec![
        ("tan(1)", op::tan(p(1.0)), Interval { lo: 1.5550981163978577, hi: 1.5597215294837952 }),
        ("sinh(0)", op::sinh(p(0.0)), Interval { lo: -2.086162567138672e-07, hi: 2.086162567138672e-07 }),
        ("cosh(0)", op::cosh(p(0.0)), Interval { lo: 0.9999998211860657, hi: 1.000000238418579 }),
        ("tanh(0.5)", op::tanh(p(0.5)), Interval { lo: 0.4621165245771408, hi: 0.46211783587932587 }),
        ("floor(1.5)", op::floor(p(1.5)), Interval { lo: 1.0, hi: 1.0 }),
        ("ceil(-1.5)", op::ceil(p(-1.5)), Interval { lo: -1.0, hi: -1.0 }),
        ("trunc(-2.75)", op::trunc(p(-2.75)), Interval { lo: -2.0, hi: -2.0 }),
        ("round(2.5)", op::round(p(2.5)), Interval { lo: 2.0, hi: 2.0 }),
        ("pow(2,3)", op::pow(p(2.0), p(3.0)), Interval { lo: 7.999987602235251, hi: 8.000017166140424 }),
        ("exp2(3)", op::exp2(p(3.0)), Interval { lo: 7.999995708465576, hi: 8.000004291534424 }),
        ("log2(8)", op::log2(p(8.0)), Interval { lo: 2.9999992847442627, hi: 3.0000007152557373 }),
        ("log(10)", op::ln(p(10.0)), Interval { lo: 2.302584171295166, hi: 2.3025858402252197 }),
        ("atan(1)", op::atan(p(1.0)), Interval { lo: 0.7851539850234985, hi: 0.7856423258781433 }),
        ("atan2(1,1)", op::atan2(p(1.0), p(1.0)), Interval { lo: 0.7851539850234985, hi: 0.7856423258781433 }),
        ("atan2(1,-1)", op::atan2(p(1.0), p(-1.0)), Interval { lo: 2.355217695236206, hi: 2.357171058654785 }),
        ("asin(0.5)", op::asin(p(0.5)), Interval { lo: 0.5233544111251831, hi: 0.5238431692123413 }),
        ("acos(0.5)", op::acos(p(0.5)), Interval { lo: 1.0467089414596558, hi: 1.0476861000061035 }),
        ("fma(2,3,4)", op::fma(p(2.0), p(3.0), p(4.0)), Interval { lo: 10.0, hi: 10.0 }),
        ("sqrt(4)", op::sqrt(p(4.0)), Interval { lo: 1.999999463558197, hi: 2.000001072883606 }),
        ("sqrt(2)", op::sqrt(p(2.0)), Interval { lo: 1.4142128825187683, hi: 1.4142141938209534 }),
        ("div(1,3)", op::div(p(1.0), p(3.0)), Interval { lo: 0.33333323895931244, hi: 0.33333341777324677 }),
        ("sub(1,0.1)", op::sub(p(1.0), iv(0.1)), Interval { lo: 0.8999999761581421, hi: 0.9000000357627869 }),
        ("mul(0.1,0.1)", op::mul(iv(0.1), iv(0.1)), Interval { lo: 0.009999999776482582, hi: 0.010000000707805157 }),
        ("cos(0)", op::cos(p(0.0)), Interval { lo: 0.99951171875, hi: 1.00048828125 }),
        ("sin(1)", op::sin(p(1.0)), Interval { lo: 0.8409826755523682, hi: 0.8419592976570129 }),
        ("dot", op::dot(&vec![p(1.0), p(2.0), p(3.0)], &vec![iv(0.1), iv(0.2), iv(0.3)]), Interval { lo: 1.3999998569488525, hi: 1.4000002145767212 }),
        ("length(3,4,0)", op::length(&vec![p(3.0), p(4.0), p(0.0)]), Interval { lo: 4.999997854232788, hi: 5.00000262260437 }),
        ("distance", op::distance(&vec![p(1.0), p(2.0), p(3.0)], &vec![p(4.0), p(6.0), p(3.0)]), Interval { lo: 4.999997854232788, hi: 5.00000262260437 }),
        ("exp(1)", op::exp(p(1.0)), Interval { lo: 2.718280553817749, hi: 2.718283176422119 }),
        ("min(1e-40,-1e-40)", op::min(iv(1.0e-40), iv(-1.0e-40)), Interval { lo: -9.99994610111476e-41, hi: 9.99994610111476e-41 }),
        ("neg(1e-40)", op::neg(iv(1.0e-40)), Interval { lo: -9.99994610111476e-41, hi: 0.0 }),
        ("abs(-2)", op::abs(p(-2.0)), Interval { lo: 2.0, hi: 2.0 }),
    ];
    for (name, got, want) in table {
        assert_eq!(
            (got.lo.to_bits(), got.hi.to_bits()),
            (want.lo.to_bits(), want.hi.to_bits()),
            "{name}: {got:?} against {want:?}"
        );
    }
}

/// The bound agrees with the table where a conforming GPU may return
/// anything: flagged, not bounded.
#[test]
fn where_any_value_conforms_the_bound_promises_nothing() {
    let flagged = |f: &dyn Fn() -> B| {
        bound::reset_flags();
        let _ = f();
        !bound::flags().bounded()
    };
    let zero = B::input(0.0);
    assert!(flagged(&|| zero.sqrt()));
    assert!(flagged(&|| B::input(1.0e-40).sqrt()));
    assert!(flagged(&|| B::input(1.0e-40).ln()));
    assert!(flagged(&|| B::input(1.0e-40).powf(B::input(2.0))));
    assert!(flagged(&|| B::input(0.0).asin()));
    assert!(flagged(&|| B::input(1.0).asin()));
    assert!(flagged(&|| B::input(0.0).acos()));
    assert!(flagged(&|| B::input(3.15).sin()));
    assert!(flagged(&|| BVec3::ZERO.length()));
    assert!(flagged(&|| BVec3::ZERO.normalize().x));
    // And where the suite bounds them, so does the twin.
    assert!(!flagged(&|| B::input(std::f32::consts::PI).sin()));
    assert!(!flagged(&|| B::input(-std::f32::consts::PI).cos()));
    // The WGSL helpers decide these on the bits: exact on every side.
    assert!(!flagged(&|| B::input(0.0).atan2(B::input(1.0))));
    assert!(!flagged(&|| BVec3::ZERO.normalize_or_zero().x));
    assert!(!flagged(&|| B::input(0.0).powf(B::input(2.0))));
}

#[test]
fn ulps_are_exact_in_every_build() {
    // 2^-1074 is the smallest f64; `powi` underflows to 0 in a dev build.
    assert_eq!(bound::ulp64(0.0), f64::from_bits(1));
    assert_eq!(bound::ulp64(1.0), f64::EPSILON);
    assert_eq!(bound::ulp32(0.0), f32::from_bits(1) as f64);
    assert_eq!(bound::ulp32_flush(1.0e-40), MIN_NORMAL);
    assert_eq!(bound::pow2(-1074), f64::from_bits(1));
    assert_eq!(bound::pow2(-1022), f64::MIN_POSITIVE);
}
