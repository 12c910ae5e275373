//! Where Rust and WGSL disagree, the translation keeps Rust's meaning: the CPU
//! function is the reference. Each choice is checked on the CPU (the Rust
//! meaning itself) and on the GPU (bit for bit where WGSL allows it).

use lighting_core::glam::Vec3;
use lighting_core::gpu::{test_context, GpuContext};
use lighting_core::parity;
use lighting_tests::{semantics as s, subset};

fn gpu() -> Option<GpuContext> {
    test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn round_is_half_away_from_zero() {
    let x = [0.5f32, 1.5, 2.5, -0.5, -2.5, 0.49999997, 1e8, -3.7];
    let cpu: Vec<f32> = x.iter().map(|&v| s::round(v)).collect();
    assert_eq!(cpu, vec![1.0, 2.0, 3.0, -1.0, -3.0, 0.0, 1e8, -4.0]);
    if let Some(ctx) = gpu() {
        let args: Vec<(f32,)> = x.iter().map(|&v| (v,)).collect();
        let g = ctx.eval(s::kernels::round, &args).unwrap();
        assert_eq!(bits(&g), bits(&cpu), "round on {}", ctx.adapter_name());
    }
}

#[test]
fn fract_is_x_minus_trunc() {
    let x = [1.25f32, -1.25, 0.0, -0.75, 3.0];
    let cpu: Vec<f32> = x.iter().map(|&v| s::fract(v)).collect();
    assert_eq!(cpu, vec![0.25, -0.25, 0.0, -0.75, 0.0]);
    if let Some(ctx) = gpu() {
        let args: Vec<(f32,)> = x.iter().map(|&v| (v,)).collect();
        assert_eq!(
            bits(&ctx.eval(s::kernels::fract, &args).unwrap()),
            bits(&cpu)
        );
    }
}

#[test]
fn signum_follows_the_sign_bit() {
    let x = [0.0f32, -0.0, 2.0, -3.0, f32::MIN_POSITIVE];
    let cpu: Vec<f32> = x.iter().map(|&v| s::signum(v)).collect();
    assert_eq!(cpu, vec![1.0, -1.0, 1.0, -1.0, 1.0]);
    if let Some(ctx) = gpu() {
        let args: Vec<(f32,)> = x.iter().map(|&v| (v,)).collect();
        assert_eq!(
            bits(&ctx.eval(s::kernels::signum, &args).unwrap()),
            bits(&cpu)
        );
    }
}

#[test]
fn float_remainder_takes_the_sign_of_the_dividend() {
    let cases = [
        (7.5f32, 2.0f32),
        (-7.5, 2.0),
        (7.5, -2.0),
        (1.0, 3.0),
        (-0.25, 1.0),
    ];
    let cpu: Vec<f32> = cases.iter().map(|&(a, b)| s::rem(a, b)).collect();
    assert_eq!(cpu, vec![1.5, -1.5, 1.5, 1.0, -0.25]);
    if let Some(ctx) = gpu() {
        // WGSL's % is x - y * trunc(x / y): within the derived bound of that formula.
        let r = parity::check(&ctx, s::kernels::rem, &cases).unwrap();
        r.assert_within_bounds();
    }
}

#[test]
fn float_to_int_saturates() {
    let x = [
        3.9f32,
        -3.9,
        3e9,
        -3e9,
        2147483520.0,
        2147483648.0,
        -2147483648.0,
    ];
    let cpu_i: Vec<i32> = x.iter().map(|&v| s::to_i32(v)).collect();
    assert_eq!(
        cpu_i,
        vec![3, -3, i32::MAX, i32::MIN, 2147483520, i32::MAX, i32::MIN]
    );
    let y = [3.9f32, -1.5, 5e9, 4294967040.0, 4294967296.0];
    let cpu_u: Vec<u32> = y.iter().map(|&v| s::to_u32(v)).collect();
    assert_eq!(cpu_u, vec![3, 0, u32::MAX, 4294967040, u32::MAX]);
    if let Some(ctx) = gpu() {
        let a: Vec<(f32,)> = x.iter().map(|&v| (v,)).collect();
        assert_eq!(ctx.eval(s::kernels::to_i32, &a).unwrap(), cpu_i);
        let b: Vec<(f32,)> = y.iter().map(|&v| (v,)).collect();
        assert_eq!(ctx.eval(s::kernels::to_u32, &b).unwrap(), cpu_u);
    }
}

#[test]
fn powi_is_square_and_multiply() {
    let cases = [
        (2.0f32, 10),
        (2.0, -3),
        (-1.5, 3),
        (1.1, 7),
        (0.9, -5),
        (3.0, 0),
    ];
    let cpu: Vec<f32> = cases.iter().map(|&(x, n)| s::powi(x, n)).collect();
    assert_eq!(cpu[0], 1024.0);
    assert_eq!(cpu[1], 0.125);
    assert_eq!(cpu[2], -3.375);
    assert_eq!(cpu[5], 1.0);
    if let Some(ctx) = gpu() {
        // The WGSL helper repeats compiler-rt's loop, multiplication by
        // multiplication (each correctly rounded): for n >= 0 the results
        // agree exactly.
        let pos: Vec<(f32, i32)> = cases.iter().copied().filter(|&(_, n)| n >= 0).collect();
        let neg: Vec<(f32, i32)> = cases.iter().copied().filter(|&(_, n)| n < 0).collect();
        let cpu_pos: Vec<f32> = pos.iter().map(|&(x, n)| s::powi(x, n)).collect();
        assert_eq!(
            bits(&ctx.eval(s::kernels::powi, &pos).unwrap()),
            bits(&cpu_pos)
        );
        // For n < 0 the last step is WGSL's division: within its 2.5 ULP.
        parity::check(&ctx, s::kernels::powi, &neg)
            .unwrap()
            .assert_within_bounds();
    }
}

#[test]
fn integer_division_and_remainder_truncate() {
    let cases = [(7, 2), (-7, 2), (7, -2), (-7, -2)];
    let rem: Vec<i32> = cases.iter().map(|&(a, b)| s::int_rem(a, b)).collect();
    let div: Vec<i32> = cases.iter().map(|&(a, b)| s::int_div(a, b)).collect();
    assert_eq!(rem, vec![1, -1, 1, -1]);
    assert_eq!(div, vec![3, -3, -3, 3]);
    if let Some(ctx) = gpu() {
        assert_eq!(ctx.eval(s::kernels::int_rem, &cases).unwrap(), rem);
        assert_eq!(ctx.eval(s::kernels::int_div, &cases).unwrap(), div);
        // Division by zero panics in Rust; WGSL defines it (e1 / 0 = e1, e1 % 0 = 0).
        let by_zero = ctx.eval(s::kernels::int_div, &[(5, 0)]).unwrap();
        assert_eq!(by_zero, vec![5], "WGSL: e1 / 0 is e1");
        let rem_zero = ctx.eval(s::kernels::int_rem, &[(5, 0)]).unwrap();
        assert_eq!(rem_zero, vec![0], "WGSL: e1 % 0 is 0");
    }
}

#[test]
fn integer_overflow_wraps_on_the_gpu() {
    // Rust panics here in debug builds and wraps in release builds; WGSL
    // always wraps. The GPU result is Rust's `wrapping_add`.
    if let Some(ctx) = gpu() {
        let g = ctx
            .eval(s::kernels::wrapping_add, &[(i32::MAX, 1), (i32::MIN, -1)])
            .unwrap();
        assert_eq!(g, vec![i32::MAX.wrapping_add(1), i32::MIN.wrapping_add(-1)]);
    }
    assert_eq!(s::wrapping_add(2, 3), 5);
}

#[test]
fn int_to_uint_keeps_the_bits() {
    assert_eq!(s::bits_to_u32(-1), u32::MAX);
    if let Some(ctx) = gpu() {
        assert_eq!(
            ctx.eval(s::kernels::bits_to_u32, &[(-1,), (5,)]).unwrap(),
            vec![u32::MAX, 5]
        );
    }
}

#[test]
fn min_and_clamp_agree_for_ordered_inputs() {
    let mins = [(1.0f32, 2.0f32), (-0.5, -0.25), (3.0, 3.0)];
    let clamps = [(5.0f32, 0.0f32, 1.0f32), (-5.0, 0.0, 1.0), (0.5, 0.0, 1.0)];
    assert_eq!(s::clamp(5.0, 0.0, 1.0), 1.0);
    assert_eq!(s::min_element(Vec3::new(3.0, -1.0, 2.0)), -1.0);
    if let Some(ctx) = gpu() {
        let m: Vec<f32> = mins.iter().map(|&(a, b)| s::min(a, b)).collect();
        assert_eq!(ctx.eval(s::kernels::min, &mins).unwrap(), m);
        let c: Vec<f32> = clamps.iter().map(|&(a, b, c)| s::clamp(a, b, c)).collect();
        assert_eq!(ctx.eval(s::kernels::clamp, &clamps).unwrap(), c);
    }
}

#[test]
fn a_loop_index_cast_before_it_indexes_is_a_usize() {
    let a = [1.0f32, 2.0, 3.0, 4.0];
    // (0 + 1) * 1 + (1 + 1) * 2 + (2 + 1) * 3 + (3 + 1) * 4
    assert_eq!(subset::weighted_sum(a), 30.0);
    if let Some(ctx) = gpu() {
        assert_eq!(
            ctx.eval(subset::kernels::weighted_sum, &[(a,)]).unwrap(),
            vec![30.0]
        );
    }
}

#[test]
fn kernels_follow_the_visibility_of_their_functions() {
    assert_eq!(lighting_tests::outer::kernel_words(), 3);
    assert_eq!(lighting_tests::outer::inner::public(1.0), 4.0);
}

#[test]
fn nan_in_min_max_clamp_follows_rust_on_the_cpu() {
    // Rust: min/max return the other operand; clamp of NaN is NaN. WGSL leaves
    // all of these indeterminate (finite math), so only the CPU is asserted.
    assert_eq!(s::min(f32::NAN, 1.0), 1.0);
    assert_eq!(s::min(1.0, f32::NAN), 1.0);
    assert!(s::clamp(f32::NAN, 0.0, 1.0).is_nan());
    assert!(s::signum(f32::NAN).is_nan());
    assert_eq!(s::to_i32(f32::NAN), 0);
    assert_eq!(s::to_u32(f32::NAN), 0);
}

#[test]
#[should_panic(expected = "min > max")]
fn clamp_with_min_above_max_panics_on_the_cpu_as_in_rust() {
    // Rust has no value here (SEMANTICS.md: impossible to agree).
    let _ = s::clamp(0.5, 1.0, 0.0);
}

#[test]
fn float_remainder_with_a_huge_quotient_is_reported_not_bounded() {
    let cases = [(1.0e10f32, 3.0f32), (7.5, 2.0)];
    // Rust's % is exact: 1e10 = 3 * 3333333333 + 1.
    assert_eq!(s::rem(1.0e10, 3.0), 1.0);
    assert_eq!(s::rem(7.5, 2.0), 1.5);
    if let Some(ctx) = gpu() {
        let r = parity::check(&ctx, s::kernels::rem, &cases).unwrap();
        println!("{r}");
        // a / b = 3.3e9 carries 2.5 ULP (about 640): trunc(a / b) is not
        // determined, so that input is ambiguous; the other is bounded.
        assert_eq!(r.ambiguous, 1, "{r}");
        assert_eq!(r.bounded, 1, "{r}");
        r.assert_within_bounds();
    }
}

#[test]
fn f64_twins_compute_the_same_algorithm_in_f64() {
    assert_eq!(s::f64::round(2.5), 3.0);
    assert_eq!(subset::f64::later(1.0), 1.5);
    // Inputs f32 does not hold: the twin is the same steps in f64, to the
    // bit, and not the f32 function's result widened.
    let (a, b) = (0.1f64, 5.3f64);
    let v = subset::f64::lets_and_assignments(a, b);
    let c = a * 2.0;
    let mut d = c;
    let e = d + 1.0;
    d += e;
    d -= 0.25;
    d *= 2.0;
    d /= 4.0;
    let b = b % 3.0;
    let mut want = lighting_core::glam::DVec3::new(a, b, c);
    want += lighting_core::glam::DVec3::ONE;
    want *= 2.0;
    want -= lighting_core::glam::DVec3::splat(0.5);
    want /= lighting_core::glam::DVec3::new(1.0, 2.0, 4.0);
    want.x = d;
    want.y += e;
    want.z *= -1.0;
    assert_eq!(v, want);
    let w = subset::lets_and_assignments(0.1, 5.3).as_dvec3();
    assert_ne!(v, w, "the f32 function's result, widened, is another");
    assert_eq!(lighting_tests::falloff::f64::EPS, 1.0e-4);
}

/// A deterministic spread of inputs for the subset's functions.
fn spread(n: usize, seed: u32) -> Vec<f32> {
    let mut x = seed.wrapping_mul(2654435761).max(1);
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            (x as f32 / u32::MAX as f32) * 8.0 - 4.0
        })
        .collect()
}

/// Every construct of the subset runs on the GPU and agrees with the CPU
/// within the bounds derived for it.
#[test]
#[allow(clippy::vec_init_then_push)]
fn the_whole_subset_agrees_on_the_gpu() {
    let Some(ctx) = gpu() else { return };
    let a = spread(256, 1);
    let b = spread(256, 2);
    let c = spread(256, 3);
    let n = 256;
    let v = |k: usize, o: &[f32]| Vec3::new(o[k], o[(k + 1) % n], o[(k + 2) % n]);
    let mut reports = Vec::new();
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::calls_later,
            &a.iter().map(|&x| (x,)).collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::lets_and_assignments,
            &(0..n).map(|k| (a[k], b[k].abs() + 0.5)).collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::control_flow,
            &(0..n).map(|k| (a[k], (k % 9) as i32)).collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::operators,
            &(0..n)
                .map(|k| (a[k], b[k] + 4.5, k as i32 - 100, k as u32, k % 2 == 0))
                .collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::casts,
            &(0..n)
                .map(|k| (a[k] * 100.0, k as i32 - 50, k as u32, k % 3 == 0))
                .collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::small_and_wide_vectors,
            &(0..n)
                .map(|k| {
                    (
                        lighting_core::glam::Vec2::new(a[k], b[k]),
                        lighting_core::glam::Vec4::new(b[k], c[k], a[k], 1.0),
                        c[k],
                    )
                })
                .collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::constructors,
            &a.iter().map(|&x| (x,)).collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::float_methods,
            &(0..n).map(|k| (a[k] * 0.7, b[k])).collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::int_methods,
            &(0..n)
                .map(|k| (k as i32 - 128, 64 - k as i32, k as u32))
                .collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    reports.push(
        parity::check(
            &ctx,
            subset::kernels::vector_methods,
            &(0..n)
                .map(|k| (v(k, &a), v(k, &b) + Vec3::splat(5.0), c[k] * 0.25))
                .collect::<Vec<_>>(),
        )
        .unwrap(),
    );
    for r in &reports {
        println!("{r}");
    }
    for r in &reports {
        r.assert_within_bounds();
        assert!(r.lanes > 0);
    }
}

#[test]
fn while_conditions_are_evaluated_before_every_iteration() {
    let n = [0u32, 1, 2, 4, 10, 11];
    let cpu: Vec<u32> = n.iter().map(|&v| s::while_condition(v)).collect();
    assert_eq!(cpu, vec![0, 0, 1, 3, 9, 9]);
    if let Some(ctx) = gpu() {
        let args: Vec<(u32,)> = n.iter().map(|&v| (v,)).collect();
        assert_eq!(ctx.eval(s::kernels::while_condition, &args).unwrap(), cpu);
    }
}

#[test]
fn else_if_conditions_run_only_after_the_earlier_ones_fail() {
    let x = [-1.0f32, 3.0, 8.0, 11.0, 13.0];
    let cpu: Vec<f32> = x.iter().map(|&v| s::else_if_condition(v)).collect();
    assert_eq!(cpu, vec![-1.0, 0.0, 1.0, 0.0, 1.0]);
    if let Some(ctx) = gpu() {
        let args: Vec<(f32,)> = x.iter().map(|&v| (v,)).collect();
        let g = ctx.eval(s::kernels::else_if_condition, &args).unwrap();
        assert_eq!(bits(&g), bits(&cpu));
    }
}

#[test]
fn and_and_or_evaluate_their_right_side_only_when_needed() {
    let cases = [
        (0u32, 5.0f32),
        (1, 5.0),
        (1, 0.5),
        (1, -1.0),
        (0, 0.5),
        (0, -1.0),
    ];
    let and: Vec<f32> = cases
        .iter()
        .map(|&(a, x)| s::and_short_circuit(a, x))
        .collect();
    let or: Vec<f32> = cases
        .iter()
        .map(|&(a, x)| s::or_short_circuit(a, x))
        .collect();
    // The early `return 2.0` on the right happens only where Rust reaches it.
    assert_eq!(and, vec![0.0, 2.0, 1.0, 0.0, 0.0, 0.0]);
    assert_eq!(or, vec![2.0, 1.0, 1.0, 1.0, 1.0, 0.0]);
    if let Some(ctx) = gpu() {
        let g = ctx.eval(s::kernels::and_short_circuit, &cases).unwrap();
        assert_eq!(bits(&g), bits(&and), "&& on {}", ctx.adapter_name());
        let g = ctx.eval(s::kernels::or_short_circuit, &cases).unwrap();
        assert_eq!(bits(&g), bits(&or), "|| on {}", ctx.adapter_name());
    }
}

/// What a review of the translator found: f32's vector extremes in the f64
/// twin, raw identifiers in paths, bool `^`, literals under `as u32`, `%`
/// in a constant, glam's `f32::` path, a hand-written `_pad0` field. The
/// GPU, the CPU and the f64 twin agree.
#[test]
fn review_cases_mean_what_rust_means() {
    use lighting_tests::review_cases as r;
    // The f64 twin keeps f32's extremes: the same as the CPU, not 1.8e308.
    assert_eq!(r::far(1.0), f32::MAX.min(1.0e38) - 1.0);
    // (The twin takes the literal 1e38 in f64, the CPU rounds it to f32.)
    let (cpu, twin) = (r::far(4.0) as f64, r::f64::far(4.0));
    assert_eq!(cpu, f32::MAX as f64 - 4.0);
    assert_eq!(
        twin,
        f32::MAX as f64 - 4.0,
        "the f64 twin's Vec3::MAX is f32::MAX"
    );
    assert_eq!(r::raw(1.0, 2.0), 2.0 + std::f32::consts::PI);
    assert_eq!(
        [
            r::differ(1.0, -1.0),
            r::differ(1.0, 1.0),
            r::differ(-1.0, 1.0)
        ],
        [0, 0, 1]
    );
    assert_eq!(r::big(1), 2_000_000_001);
    assert_eq!(r::REM, 1.5);
    let p = r::Padded {
        color: Vec3::new(1.0, 2.0, 3.0),
        _pad0: 0.5,
        intensity: 4.0,
    };
    assert_eq!(r::padded(p), 5.5);
    // One call in the WGSL of `repeated`, whatever the length.
    let body = r::WGSL.split("fn repeated(").nth(1).unwrap();
    let body = &body[..body.find("\n}").unwrap()];
    assert_eq!(body.matches("twice(").count(), 1, "{body}");
    assert_eq!(r::repeated(1.5), [3.0; 3]);
    let Some(ctx) = gpu() else { return };
    assert_eq!(
        ctx.eval(r::kernels::repeated, &[(1.5f32,)]).unwrap(),
        [[3.0; 3]]
    );
    let xs = [(1.0f32,), (3.0e38,), (-2.0,)];
    let g = ctx.eval(r::kernels::far, &xs).unwrap();
    let c: Vec<f32> = xs.iter().map(|x| r::far(x.0)).collect();
    assert_eq!(bits(&g), bits(&c));
    parity::check(&ctx, r::kernels::far, &xs)
        .unwrap()
        .assert_within_bounds();
    let ab = [(1.0f32, 2.0f32), (-3.0, 0.5)];
    parity::check(&ctx, r::kernels::raw, &ab)
        .unwrap()
        .assert_within_bounds();
    let d = [(1.0f32, -1.0f32), (1.0, 1.0), (-1.0, 1.0), (0.5, 0.25)];
    let want: Vec<u32> = d.iter().map(|(a, b)| r::differ(*a, *b)).collect();
    assert_eq!(ctx.eval(r::kernels::differ, &d).unwrap(), want);
    assert_eq!(
        ctx.eval(r::kernels::big, &[(1u32,)]).unwrap(),
        [2_000_000_001]
    );
    assert_eq!(ctx.eval(r::kernels::with_rem, &[(1.0f32,)]).unwrap(), [2.5]);
    let v = [(Vec3::new(1.0, 2.0, 3.0), Vec3::new(-0.5, 0.25, 4.0))];
    assert_eq!(
        ctx.eval(r::kernels::via_f32_module, &v).unwrap(),
        [r::via_f32_module(v[0].0, v[0].1)]
    );
    assert_eq!(ctx.eval(r::kernels::padded, &[(p,)]).unwrap(), [5.5]);
}
