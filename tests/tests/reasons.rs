//! A flag names the user's expression: the line and column of the
//! comparison, division or cast in the model's source, whatever the
//! operands are (a literal, a constant of `f32`, a cast), never the
//! `#[light_model]` attribute.

use lighting_core::bound::{self, BVec3, B};
use lighting_core::light_model;

#[light_model(twins)]
pub mod m {
    use lighting_core::glam::Vec3;

    pub fn literal(a: Vec3, b: Vec3) -> f32 {
        // here: literal (the next line)
        if a.dot(b) <= 0.0 {
            1.0
        } else {
            2.0
        }
    }

    pub fn constant(x: f32) -> f32 {
        // here: constant (the next line)
        if x < f32::MIN_POSITIVE {
            1.0
        } else {
            2.0
        }
    }

    pub fn cast(x: f32, n: i32) -> f32 {
        // here: cast (the next line)
        if x < n as f32 {
            1.0
        } else {
            2.0
        }
    }

    pub fn cancel(x: f32) -> f32 {
        // here: cancel (the next line)
        let big = x + 1.0;
        big - 1.0
    }

    pub fn scaled(x: f32) -> f32 {
        x * 1.0e-30
    }

    pub fn quotient(x: f32, y: f32) -> f32 {
        // here: quotient (the next line)
        1.0 / (x - y)
    }
}

/// The 1-based line after the marker `// here: NAME` in this file.
fn line_of(name: &str) -> u32 {
    let marker = format!("// here: {name} (the next line)");
    include_str!("reasons.rs")
        .lines()
        .position(|l| l.trim() == marker)
        .map(|i| i as u32 + 2)
        .expect("a marker")
}

fn reasons_of(f: impl FnOnce()) -> Vec<bound::Reason> {
    bound::reset_flags();
    f();
    bound::reasons()
}

#[test]
fn flags_name_the_expression_in_the_models_source() {
    // 0.1 + 0.2 - 0.3: a value within its own rounding error of 0.
    let near_zero = (B::input(0.1) + B::input(0.2)) - B::input(0.3);
    let n = BVec3::new(B::input(0.0), B::input(1.0), B::input(0.0));
    let l = BVec3::new(B::input(0.3), near_zero, B::input(0.2));
    let tiny = near_zero * B::exact(1.0e-30);
    let cases: [(&str, Vec<bound::Reason>); 4] = [
        (
            "literal",
            reasons_of(|| {
                let _ = m::__bound::literal(n, l);
            }),
        ),
        (
            "constant",
            reasons_of(|| {
                let _ = m::__bound::constant(tiny);
            }),
        ),
        (
            "cast",
            reasons_of(|| {
                let _ = m::__bound::cast(near_zero, 0);
            }),
        ),
        (
            "quotient",
            reasons_of(|| {
                let _ = m::__bound::quotient(B::input(1.0), B::input(1.0));
            }),
        ),
    ];
    for (name, reasons) in cases {
        assert!(!reasons.is_empty(), "{name}: no flag raised");
        let r = &reasons[0];
        assert!(r.file.ends_with("reasons.rs"), "{name}: {r}");
        assert_eq!(r.line, line_of(name), "{name}: {r}");
        assert!(r.column > 1, "{name}: {r}");
    }
}

/// An input's first flag is its cause, and the flags that follow from it
/// are counted under it, not listed as causes of their own.
#[test]
fn a_division_by_zero_is_one_cause_with_its_consequences_under_it() {
    let args = [(1.0f32, 1.0f32), (2.0, 1.0)];
    let outs: Vec<f32> = args.iter().map(|&(x, y)| m::quotient(x, y)).collect();
    let r = lighting_core::parity::check_outputs("the CPU", m::kernels::quotient, &args, &outs)
        .expect("the twins");
    assert_eq!(r.bounded, 1, "{r}");
    assert_eq!(r.unbounded.len(), 1, "{r}");
    let u = &r.unbounded[0];
    assert_eq!((u.inputs, u.first_index), (1, 0), "{r}");
    assert_eq!(u.reason.line, line_of("quotient"), "{r}");
    assert!(u.reason.why.contains("division"), "{r}");
    assert!(u.consequences >= 1, "{r}");
    assert!(r.to_string().contains("follow from it"), "{r}");
}

/// A value the GPU flushed to 0 (WGSL allows it) is millions of ULP from
/// the CPU's subnormal: left out of the ULP headline, counted, and still
/// held to its bound.
#[test]
fn flushed_values_are_counted_apart_from_the_ulp_figures() {
    let args = [(1.0e-9f32,), (2.0,)];
    let cpu: Vec<f32> = args.iter().map(|&(x,)| m::scaled(x)).collect();
    assert!(cpu[0] != 0.0 && cpu[0].abs() < f32::MIN_POSITIVE);
    // A GPU that flushes the subnormal product, and rounds the other alike.
    let gpu = [0.0f32, cpu[1]];
    let r = lighting_core::parity::check_outputs("a flushing GPU", m::kernels::scaled, &args, &gpu)
        .expect("the twins");
    assert!(r.violations.is_empty(), "{r}");
    assert_eq!(r.cpu_vs_gpu.flushable, 1, "{r}");
    assert_eq!(r.cpu_vs_gpu.max_ulp, 0.0, "{r}");
    assert!(r.cpu_vs_gpu.max_abs > 0.0, "{r}");
    assert!(r.to_string().contains("below 2^-126"), "{r}");
}

/// Attribution names the operation that loses the bits: in `(x + 1) - 1`
/// for small x, the rounding of `x + 1`; the subtraction is exact.
#[test]
fn attribution_ranks_the_rounding_that_loses_the_bits_first() {
    let args: Vec<(f32,)> = (1..200).map(|i| (i as f32 * 1.0e-6,)).collect();
    let a = lighting_core::attribution::attribute(m::kernels::cancel, &args).expect("twins");
    assert_eq!(a.left_out, 0, "{a}");
    assert!(a.total_mean_bits > 2.0, "{a}");
    let top = &a.sites[0];
    assert_eq!(top.site.line, line_of("cancel"), "{a}");
    assert!(top.share > 0.99, "{a}");
    // The exact subtraction changes nothing: it is not listed.
    assert_eq!(a.sites.len(), 1, "{a}");
    assert!(a.to_string().contains("x + 1.0"), "{a}");
}
