//! Regression tests of the adversarial review: each case failed before its
//! fix (a wrong reference, a panic in the macro, a kernel that could not
//! run, a doc comment that changed the WGSL).

use lighting_core::gpu::{test_context, GpuContext, GpuError, GpuOptions};
use lighting_core::{parity, GpuStruct, GpuValue};
use lighting_tests::{hardening as h, own_vec3};

fn gpu() -> Option<GpuContext> {
    test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

fn gpu_with(options: GpuOptions) -> Option<GpuContext> {
    lighting_core::gpu::test_context_with(options)
        .expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn f32_constants_keep_their_f32_value_in_the_f64_twin() {
    // 1e-8 is below f32::EPSILON: 0 on the CPU, so in the twin too.
    assert_eq!(h::guarded_recip(1e-8), 0.0);
    assert_eq!(h::f64::guarded_recip(1e-8), 0.0);
    assert_eq!(h::f64::guarded_recip(2.0), 0.5);
    assert_eq!(h::f64::limits(1e300), f32::MAX as f64);
    assert_eq!(h::f64::limits(-1e300), f32::MIN as f64);
    if let Some(ctx) = gpu() {
        let args: Vec<(f32,)> = [1e-8f32, -1e-8, 0.0, 2.0, 1e-3]
            .iter()
            .map(|&x| (x,))
            .collect();
        let r = parity::check(&ctx, h::kernels::guarded_recip, &args).unwrap();
        assert!(r.violations.is_empty(), "{r}");
        // One correctly rounded division: at most half an ULP from the reference.
        assert!(r.cpu_vs_f64.max_ulp <= 0.5, "{r}");
    }
}

#[test]
fn locals_named_like_types_and_a_user_struct_named_vec3_compile_in_every_twin() {
    for x in [0.0f32, 1.5, -3.0] {
        assert_eq!(h::f64::shadowing(x as f64), h::shadowing(x) as f64);
    }
    let v = own_vec3::Vec3 { x: 1.0, y: 2.5 };
    assert_eq!(own_vec3::sum(v), 3.5);
    assert_eq!(
        own_vec3::f64::sum(own_vec3::f64::Vec3 { x: 1.0, y: 2.5 }),
        3.5
    );
    if let Some(ctx) = gpu() {
        let g = ctx.eval(h::kernels::shadowing, &[(1.5,), (-3.0,)]).unwrap();
        assert_eq!(bits(&g), bits(&[h::shadowing(1.5), h::shadowing(-3.0)]));
        assert_eq!(
            ctx.eval(own_vec3::kernels::sum, &[(v,)]).unwrap(),
            vec![3.5]
        );
    }
}

#[test]
fn raw_identifiers_work_for_functions_parameters_locals_structs_and_fields() {
    assert_eq!(h::r#loop(1.0), 4.0);
    let s = h::r#Struct {
        r#type: 1.0,
        r#fn: lighting_core::glam::Vec3::X,
    };
    assert_eq!(h::r#match(s).r#type, 5.0);
    assert!(h::WGSL.contains("fn loop_(in: f32)"), "{}", h::WGSL);
    if let Some(ctx) = gpu() {
        assert_eq!(ctx.eval(h::kernels::r#loop, &[(1.0,)]).unwrap(), vec![4.0]);
        assert_eq!(
            ctx.eval(h::kernels::r#match, &[(s,)]).unwrap(),
            vec![h::r#match(s)]
        );
        let (u, st) = ctx.round_trip(&[s; 4]).unwrap();
        // Each copy is the words the CPU wrote, not merely equal to the other.
        let mut expected = Vec::new();
        for _ in 0..4 {
            s.write_words(&mut expected);
        }
        assert_eq!((&u, &st), (&expected, &expected));
        assert_eq!(bytemuck::bytes_of(&s.to_gpu()).len(), 32);
    }
}

#[test]
fn a_function_without_parameters_runs_as_a_kernel() {
    assert_eq!(h::constant_seven(), 7.0);
    if let Some(ctx) = gpu() {
        assert_eq!(
            ctx.eval(h::kernels::constant_seven, &[(), ()]).unwrap(),
            vec![7.0, 7.0]
        );
    }
}

#[test]
fn doc_comments_stay_comments_whatever_line_breaks_they_hold() {
    let module = naga::front::wgsl::parse_str(h::WGSL).expect("the module parses");
    let names: Vec<_> = module
        .functions
        .iter()
        .filter_map(|(_, f)| f.name.clone())
        .filter(|n| n == "documented")
        .collect();
    assert_eq!(names, vec!["documented".to_string()]);
    for line in h::WGSL.lines() {
        if line.contains("return 3.0") || line.contains("@compute fn helper") {
            assert!(
                line.trim_start().starts_with("//"),
                "outside a comment: {line:?}"
            );
        }
    }
    for c in [
        '\u{000B}', '\u{000C}', '\r', '\u{0085}', '\u{2028}', '\u{2029}',
    ] {
        assert!(!h::WGSL.contains(c), "{c:?} reached the WGSL");
    }
    assert_eq!(h::kernels::documented.entry, "kernel_documented");
    if let Some(ctx) = gpu() {
        assert_eq!(
            ctx.eval(h::kernels::documented, &[(1.0,)]).unwrap(),
            vec![2.0]
        );
    }
}

#[test]
fn the_smallest_i32_literal_and_casts_in_constants_translate() {
    assert_eq!(h::TRUNCATED, 2);
    assert_eq!(h::min_i32(i32::MIN), i32::MIN);
    if let Some(ctx) = gpu() {
        let g = ctx
            .eval(h::kernels::min_i32, &[(i32::MIN,), (-5,), (7,)])
            .unwrap();
        assert_eq!(g, vec![i32::MIN, -5, 7]);
        assert_eq!(ctx.eval(h::kernels::truncated, &[(1,)]).unwrap(), vec![3]);
    }
}

#[test]
fn user_names_never_clash_with_helpers_or_reserved_prefixes() {
    assert_eq!(h::rs_round(1.5), 2.5);
    assert!(h::WGSL.contains("fn rs_round_("), "{}", h::WGSL);
    assert!(h::WGSL.contains("let u__tmp"), "{}", h::WGSL);
    let only = lighting_core::select(h::ITEMS, &["rs_round"]).unwrap();
    assert!(
        only.contains("fn rs_round_(") && only.contains("fn rs_round("),
        "{only}"
    );
    if let Some(ctx) = gpu() {
        assert_eq!(
            ctx.eval(h::kernels::rs_round, &[(1.5,), (-2.5,)]).unwrap(),
            vec![2.5, -2.5]
        );
        assert_eq!(ctx.eval(h::kernels::dunder, &[(2.0,)]).unwrap(), vec![7.0]);
    }
}

#[test]
fn float_to_int_casts_keep_rust_meaning_for_nan_infinity_and_range() {
    let x = [
        f32::NAN,
        -f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
        3e9,
        -3e9,
        2147483520.0,
        -2147483648.0,
        2147483648.0,
        4294967040.0,
        4294967296.0,
        -0.0,
        -0.75,
        2.75,
        -2.75,
    ];
    let args: Vec<(f32,)> = x.iter().map(|&v| (v,)).collect();
    let cpu_i: Vec<i32> = x.iter().map(|&v| h::to_int(v)).collect();
    let cpu_u: Vec<u32> = x.iter().map(|&v| h::to_uint(v)).collect();
    assert_eq!(cpu_i[0], 0);
    assert_eq!(cpu_u[0], 0);
    if let Some(ctx) = gpu() {
        assert_eq!(ctx.eval(h::kernels::to_int, &args).unwrap(), cpu_i);
        assert_eq!(ctx.eval(h::kernels::to_uint, &args).unwrap(), cpu_u);
    }
}

/// Integer overflow panics in a debug build only: the test exists there.
#[cfg(debug_assertions)]
#[test]
fn a_panicking_cpu_function_is_a_typed_error_of_the_parity_check() {
    if let Some(ctx) = gpu() {
        match parity::check(&ctx, h::kernels::doubled, &[(1,), (i32::MAX,)]) {
            Err(GpuError::CpuPanicked { kernel, input, .. }) => {
                assert_eq!(kernel, "hardening::doubled");
                assert!(input.contains("2147483647"), "{input}");
            }
            other => panic!("expected CpuPanicked, got {other:?}"),
        }
    }
}

#[test]
fn options_no_kernel_could_run_under_are_a_typed_error() {
    let r = GpuContext::with_options(GpuOptions {
        max_workgroups_per_dimension: Some(0),
        ..GpuOptions::default()
    });
    match r {
        Err(GpuError::InvalidOptions(m)) => {
            assert!(m.contains("max_workgroups_per_dimension"), "{m}")
        }
        other => panic!("expected InvalidOptions, got {other:?}"),
    }
}

#[test]
fn a_hand_built_kernel_that_lies_about_its_words_is_a_typed_error() {
    if let Some(ctx) = gpu() {
        let mut k = h::kernels::documented;
        k.words_out = 4;
        match ctx.eval(k, &[(1.0,)]) {
            Err(GpuError::ShapeMismatch { .. }) => {}
            other => panic!("expected ShapeMismatch, got {other:?}"),
        }
    }
}

#[test]
fn the_pipeline_cache_keeps_one_pipeline_per_shader_and_entry() {
    if let Some(ctx) = gpu() {
        // Two kernels, evaluated three times each: two pipelines, reused.
        let args: Vec<(f32,)> = vec![(1.0,)];
        for _ in 0..3 {
            ctx.eval(h::kernels::documented, &args).unwrap();
            ctx.eval(h::kernels::shadowing, &args).unwrap();
        }
        assert_eq!(ctx.cached_pipelines(), 2);
        assert!(ctx.cached_pipelines() <= lighting_core::gpu::PIPELINE_CACHE_CAPACITY);
    }
}

#[test]
fn kernels_of_the_same_name_and_signature_in_two_models_run_their_own_functions() {
    use lighting_tests::{conflict_a, conflict_b};
    // Both models are `m`, both functions `k(f32) -> f32`: their kernels'
    // own texts are equal, their shaders are not (`x * 2` against `x * 3`).
    assert_eq!(
        conflict_a::m::kernels::k.kernel_wgsl,
        conflict_b::m::kernels::k.kernel_wgsl
    );
    if let Some(ctx) = gpu() {
        let x = [(5.0f32,)];
        for _ in 0..2 {
            assert_eq!(ctx.eval(conflict_a::m::kernels::k, &x).unwrap(), vec![10.0]);
            assert_eq!(ctx.eval(conflict_b::m::kernels::k, &x).unwrap(), vec![15.0]);
        }
        assert_eq!(ctx.cached_pipelines(), 2);
        // The benchmark entries too: each model's own call, timed.
        for k in [conflict_a::m::kernels::k, conflict_b::m::kernels::k] {
            assert!(ctx.time_kernel(k, &x, 4, true, 1).unwrap() >= 0.0);
        }
        assert_eq!(ctx.cached_pipelines(), 4);
    }
}

#[test]
fn a_sum_of_260_terms_translates_and_runs() {
    use lighting_tests::long_sum;
    let cpu = long_sum::sum(1.0, 2.0, 3.0, 4.0);
    assert_eq!(cpu, 650.0);
    if let Some(ctx) = gpu() {
        assert_eq!(
            ctx.eval(long_sum::kernels::sum, &[(1.0, 2.0, 3.0, 4.0)])
                .unwrap(),
            vec![cpu]
        );
    }
}

#[test]
fn arrays_at_the_cap_work_as_parameters_results_and_fields() {
    use lighting_core::glam::Vec4;
    use lighting_tests::long_arrays as la;
    let a: [f32; 1024] = std::array::from_fn(|i| i as f32);
    assert_eq!(la::total(a), 523776.0);
    let w = la::Weights {
        w: std::array::from_fn(|i| i as f32 * 0.5),
        tail: 9,
    };
    // The kernels read and write long arrays whole or in loops, so their
    // size does not grow with the length; lavapipe still compiles a dynamically
    // indexed 1024-element array slowly (about 2 minutes for `total` with a
    // cold shader cache: `examples/array_pipelines.rs` reports the times).
    if let Some(ctx) = gpu() {
        let t = std::time::Instant::now();
        assert_eq!(
            ctx.eval(la::kernels::total, &[(a,)]).unwrap(),
            vec![523776.0]
        );
        // `reversed` at 1024 validates and runs on the CPU; on lavapipe its
        // pipeline build (an array result of 1024 elements, copied by value
        // through the function) takes about 12 minutes without Mesa's shader
        // cache, so the GPU check of an array result uses 16 elements.
        assert_eq!(la::reversed(a)[0], 1023.0);
        // Several tuples: each result goes to its own element of the
        // kernel's typed view of the results.
        let batch: Vec<([f32; 16],)> = (0..3)
            .map(|k| (std::array::from_fn(|i| (i + 100 * k) as f32),))
            .collect();
        let r = ctx.eval(la::kernels::reversed_16, &batch).unwrap();
        assert_eq!(r.len(), 3);
        for ((s,), got) in batch.iter().zip(&r) {
            assert_eq!(*got, la::reversed_16(*s));
        }
        let v: [Vec4; 1024] = std::array::from_fn(|i| Vec4::splat(i as f32));
        assert_eq!(
            ctx.eval(la::kernels::last_lane, &[(v,)]).unwrap(),
            vec![1023.0]
        );
        assert_eq!(
            ctx.eval(la::kernels::weigh, &[(w,)]).unwrap(),
            vec![la::weigh(w)]
        );
        let (u, s) = ctx.round_trip(&[w; 4]).unwrap();
        let mut expected = Vec::new();
        for _ in 0..4 {
            w.write_words(&mut expected);
        }
        assert_eq!((&u, &s), (&expected, &expected));
        eprintln!(
            "long-array kernels: {:.2} s including pipeline builds",
            t.elapsed().as_secs_f64()
        );
    }
}

#[test]
fn blocks_nested_to_wgsls_limit_translate_and_run() {
    use lighting_tests::deep_blocks;
    assert_eq!(deep_blocks::deep(2.0), 2.0);
    if let Some(ctx) = gpu() {
        assert_eq!(
            ctx.eval(deep_blocks::kernels::deep, &[(2.0,)]).unwrap(),
            vec![2.0]
        );
    }
}

fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

#[test]
fn powf_and_atan2_give_rusts_values_where_wgsl_leaves_them_open() {
    let inf = f32::INFINITY;
    let vals = [
        0.0f32,
        -0.0,
        1.0,
        -1.0,
        2.0,
        -2.0,
        0.5,
        -0.5,
        3.0,
        -3.0,
        inf,
        -inf,
        f32::NAN,
        1e-3,
        7.5,
    ];
    let mut pairs = Vec::new();
    for &a in &vals {
        for &b in &vals {
            pairs.push((a, b));
        }
    }
    // The cases of the review, on the CPU.
    assert_eq!(h::pow(0.0, 0.0), 1.0);
    assert_eq!(h::pow(-2.0, 3.0), -8.0);
    assert_eq!(h::pow(1.0, f32::NAN), 1.0);
    assert_eq!(h::angle(0.0, -0.0), std::f32::consts::PI);
    assert_eq!(h::angle(0.0, 0.0), 0.0);
    if let Some(ctx) = gpu() {
        let gp = ctx.eval(h::kernels::pow, &pairs).unwrap();
        let ga = ctx.eval(h::kernels::angle, &pairs).unwrap();
        for (k, &(a, b)) in pairs.iter().enumerate() {
            let (cp, ca) = (h::pow(a, b), h::angle(a, b));
            // Exact cases must agree bit for bit; the rest are held by parity below.
            let exact_pow = a == 0.0
                || b == 0.0
                || a == 1.0
                || a.is_infinite()
                || b.is_infinite()
                || a.is_nan()
                || b.is_nan()
                || (a < 0.0 && b.fract() != 0.0);
            if exact_pow {
                assert!(same(gp[k], cp), "powf({a}, {b}): GPU {} CPU {cp}", gp[k]);
            }
            let exact_atan = a == 0.0
                || b == 0.0
                || a.is_infinite()
                || b.is_infinite()
                || a.is_nan()
                || b.is_nan();
            if exact_atan {
                assert!(same(ga[k], ca), "atan2({a}, {b}): GPU {} CPU {ca}", ga[k]);
            }
        }
        let finite: Vec<(f32, f32)> = pairs
            .iter()
            .copied()
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .collect();
        for r in [
            parity::check(&ctx, h::kernels::pow, &finite).unwrap(),
            parity::check(&ctx, h::kernels::angle, &finite).unwrap(),
        ] {
            assert!(r.violations.is_empty(), "{r}");
        }
    }
}

#[test]
fn a_result_that_depends_on_the_sign_of_a_computed_zero_is_flagged() {
    // CPU: -0.0 * 2 = -0, signum -1. WGSL may ignore the zero's sign.
    assert_eq!(h::sign_of_product(2.0), -1.0);
    if let Some(ctx) = gpu() {
        let r = parity::check(&ctx, h::kernels::sign_of_product, &[(2.0,), (-3.0,)]).unwrap();
        assert_eq!(r.ambiguous, 2, "{r}");
        assert!(r.violations.is_empty(), "{r}");
    }
}

#[test]
fn the_strict_tier_sees_a_wrong_translation_the_spec_bound_allows() {
    let args: Vec<(f32,)> = (0..64).map(|i| (0.01 + 0.04 * i as f32 / 63.0,)).collect();
    if let Some(ctx) = gpu() {
        // sin(x) on the CPU, x on the GPU: within WGSL's absolute 2^-11.
        let wrong = lighting_core::Kernel {
            name: h::kernels::ident.name,
            kernel_wgsl: h::kernels::ident.kernel_wgsl,
            kernel_names: h::kernels::ident.kernel_names,
            entry: h::kernels::ident.entry,
            ..h::kernels::sine
        };
        let bad = parity::check(&ctx, wrong, &args).unwrap();
        assert!(
            bad.violations.is_empty(),
            "the spec's bound accepts it: {bad}"
        );
        assert_eq!(bad.strict_outside, args.len(), "{bad}");
        let good = parity::check(&ctx, h::kernels::sine, &args).unwrap();
        assert!(good.violations.is_empty(), "{good}");
        assert!(good.strict_outside < bad.strict_outside, "{good}");
        assert!(format!("{bad}").contains("strict tier"), "{bad}");
    }
}

#[test]
fn unbounded_inputs_are_explained_by_operation_source_line_and_operand() {
    let args = [(-2.0f32, 0.5f32), (-3.0, 1.5), (2.0, 0.5), (0.0, -1.0)];
    if let Some(ctx) = gpu() {
        let r = parity::check(&ctx, h::kernels::pow, &args).unwrap();
        let text = format!("{r}");
        let neg = r
            .unbounded
            .iter()
            .find(|u| u.reason.why.contains("negative base"))
            .unwrap_or_else(|| panic!("no reason for the negative bases: {text}"));
        assert_eq!(neg.inputs, 2, "{text}");
        assert_eq!(neg.first_index, 0);
        assert_eq!(neg.reason.operand, -2.0);
        assert!(neg.reason.file.ends_with("src/lib.rs"), "{:?}", neg.reason);
        // The line of `x.powf(y)` in the sample model.
        let src = include_str!("../src/lib.rs");
        let line = src.lines().nth(neg.reason.line as usize - 1).unwrap_or("");
        assert!(line.contains("powf"), "line {}: {line}", neg.reason.line);
        assert!(
            r.unbounded.iter().any(|u| u.reason.why.contains("y < 0")),
            "{text}"
        );
        assert!(text.contains("not bounded, 2 input(s)"), "{text}");
    }
}

#[test]
fn a_finite_float_remainder_by_infinity_is_the_dividend_on_the_gpu_too() {
    let cases = [
        (3.0f32, f32::INFINITY),
        (-2.5, f32::NEG_INFINITY),
        (7.5, 2.0),
        (-7.5, 2.0),
        (0.25, 1.0e-3),
    ];
    assert_eq!(h::remainder(3.0, f32::INFINITY), 3.0);
    if let Some(ctx) = gpu() {
        let g = ctx.eval(h::kernels::remainder, &cases).unwrap();
        for (k, &(x, y)) in cases.iter().take(4).enumerate() {
            assert_eq!(g[k].to_bits(), h::remainder(x, y).to_bits(), "{x} % {y}");
        }
        let r = parity::check(&ctx, h::kernels::remainder, &cases).unwrap();
        assert!(r.violations.is_empty(), "{r}");
        assert_eq!(r.out_of_domain, 0, "{r}");
    }
}

#[test]
fn checks_of_a_kernel_without_twins_are_typed_errors() {
    use lighting_core::scene::{presets, Shading};
    // What a model compiled without lighting-core's `twins` feature holds.
    let k = lighting_core::Kernel {
        reference: None,
        bound: None,
        ..h::kernels::ident
    };
    let args = [(0.5f32,)];
    let no_twins =
        |e: &GpuError| matches!(e, GpuError::NoTwins { kernel } if kernel.ends_with("::ident"));
    let e = parity::check_cpu(&k, &args).unwrap_err();
    assert!(no_twins(&e), "{e}");
    assert!(e.to_string().contains("`twins` feature"), "{e}");
    let u = lighting_tests::user_shading::kernels::shade;
    let eye = presets::default_scene().camera.eye;
    let shade = lighting_core::Kernel { bound: None, ..u };
    match Shading::of_model(lighting_tests::user_shading::WGSL, shade, eye) {
        Err(lighting_core::scene::RenderError::Gpu(GpuError::NoTwins { .. })) => {}
        Err(e) => panic!("expected NoTwins, got {e}"),
        Ok(_) => panic!("expected NoTwins, got a shading"),
    }
    if let Some(ctx) = gpu() {
        // The kernel itself runs: evaluation needs no twins.
        assert_eq!(ctx.eval(k, &args).unwrap(), vec![h::ident(0.5)]);
        let e = parity::check(&ctx, k, &args).unwrap_err();
        assert!(no_twins(&e), "{e}");
        let family =
            lighting_core::report::Family::new("no twins", vec![k]).domain("d", args.to_vec());
        let e = lighting_core::report::run(&ctx, &[&family], &|_| {}).unwrap_err();
        assert!(
            e.to_string().contains("no f64 and error-bound twins"),
            "{e}"
        );
    }
}

/// A tuple of scalars and arrays of scalars is read as a struct, whole
/// (no copy in function memory indexed at run time); one with vectors (whose
/// WGSL alignment would pad the struct) word by word in a loop.
#[test]
fn array_arguments_are_read_whole_where_the_layout_is_the_words() {
    use lighting_tests::long_arrays as la;
    let total = la::kernels::total.kernel_text();
    assert!(total.contains("a: array<f32, 1024>,"), "{total}");
    assert!(total.contains("kernel_in_total[tuple].a"), "{total}");
    assert!(!total.contains("rs_load_"), "{total}");
    let lanes = la::kernels::last_lane.kernel_text();
    assert!(
        lanes.contains("rs_load_") && !lanes.contains("struct kernel_args"),
        "{lanes}"
    );
    // Sixteen elements are past the four read unrolled: a struct too.
    let short = lighting_tests::long_arrays::kernels::reversed_16.kernel_text();
    assert!(short.contains("struct kernel_args"), "{short}");
    // Its result is written whole to a typed view, not word by word.
    assert!(
        short.contains("kernel_out_reversed_16: array<array<f32, 16>>;")
            && short.contains("kernel_out_reversed_16[i] = result;"),
        "{short}"
    );
}

#[test]
fn a_wait_limit_ends_a_call_whose_work_the_gpu_does_not_finish_in_time() {
    let Some(mut ctx) = gpu() else { return };
    assert_eq!(ctx.wait_timeout(), None);
    // The pipeline is built first, without a limit: this test is of the
    // wait for the dispatch (the next one is of the build's).
    // (Within the bound the twin derives for its 1000 square roots.)
    parity::check(&ctx, h::kernels::spin, &[(1,)])
        .unwrap()
        .assert_within_bounds();
    // 16384 invocations of 2e7 dependent square roots (20000 rounds of
    // 1000; lavapipe stops each after about 65535 iterations in all, see
    // below): a large fraction of a second on lavapipe and on a GPU, far
    // more than the limit of one microsecond.
    ctx.set_wait_timeout(Some(std::time::Duration::from_micros(1)));
    let kept = ctx.kept_buffers();
    let r = ctx.eval(h::kernels::spin, &vec![(20_000,); 16384]);
    assert_eq!(
        r,
        Err(GpuError::Timeout {
            waited: std::time::Duration::from_micros(1)
        })
    );
    assert!(r.unwrap_err().to_string().contains("set_wait_timeout"));
    // The unfinished call's buffers are not kept: the GPU may still use them.
    assert_eq!(ctx.kept_buffers(), kept);
    // Without the limit the context goes on: the next call waits behind
    // the unfinished one and gives the CPU's results.
    ctx.set_wait_timeout(None);
    let args = [(10u32,), (1000,)];
    let cpu: Vec<u32> = args.iter().map(|&(n,)| h::count(n)).collect();
    assert_eq!(ctx.eval(h::kernels::count, &args).unwrap(), cpu);
}

#[test]
fn loops_run_to_the_end_except_on_lavapipe_which_ends_them_after_65535_iterations() {
    let Some(ctx) = gpu() else { return };
    let ns = [1u32, 65534, 65535, 65536, 100_000, 1_000_000];
    let args: Vec<(u32,)> = ns.iter().map(|&n| (n,)).collect();
    let gpu = ctx.eval(h::kernels::count, &args).unwrap();
    let rounds = ctx
        .eval(h::kernels::count_rounds, &[(10,), (100,)])
        .unwrap();
    // Mesa's llvmpipe ends an invocation's loops after 65535 iterations in
    // all (its guard against shaders that never end): longer loops, or
    // nested loops that iterate more in total, end early there, silently.
    // Everywhere else the GPU runs them to their end.
    let name = &ctx.adapter_info().name;
    if name.contains("llvmpipe") {
        let capped: Vec<u32> = ns.iter().map(|&n| h::count(n.min(65535))).collect();
        assert_eq!(gpu, capped, "{name}");
        assert_eq!(rounds[0], 10_000, "{name}");
        assert!(rounds[1] < 66_000, "{name}: {rounds:?}");
    } else {
        let cpu: Vec<u32> = ns.iter().map(|&n| h::count(n)).collect();
        assert_eq!(gpu, cpu, "{name}");
        assert_eq!(rounds, [10_000, 100_000], "{name}");
    }
}

#[test]
fn kept_buffers_are_reused_and_carry_nothing_from_one_call_into_the_next() {
    let Some(ctx) = gpu() else { return };
    let cpu = |args: &[(u32,)]| -> Vec<u32> { args.iter().map(|&(n,)| h::count(n)).collect() };
    let a: Vec<(u32,)> = (0..100).map(|n| (n,)).collect();
    let b: Vec<(u32,)> = (0..100).map(|n| (200 - n,)).collect();
    assert_eq!(ctx.kept_buffers(), (0, 0));
    assert_eq!(ctx.eval(h::kernels::count, &a).unwrap(), cpu(&a));
    let (sets, bytes) = ctx.kept_buffers();
    assert_eq!(sets, 1);
    // 100 words in and 100 out, rounded up to 512 bytes each, the
    // read-back copy of the results and the 16-byte count.
    assert_eq!(bytes, 512 * 3 + 16);
    // The same set serves the next call, which sees only its own values.
    assert_eq!(ctx.eval(h::kernels::count, &b).unwrap(), cpu(&b));
    assert_eq!(ctx.kept_buffers(), (1, bytes));
    // A smaller call fits the set: its results end where its items do.
    assert_eq!(ctx.eval(h::kernels::count, &b[..3]).unwrap(), cpu(&b[..3]));
    assert_eq!(ctx.kept_buffers(), (1, bytes));
    // A larger one makes a set of its own; the small calls still take the
    // smallest that fits.
    let big: Vec<(u32,)> = (0..5000).map(|n| (n % 7,)).collect();
    assert_eq!(ctx.eval(h::kernels::count, &big).unwrap(), cpu(&big));
    assert_eq!(ctx.kept_buffers().0, 2);
    assert_eq!(ctx.eval(h::kernels::count, &a).unwrap(), cpu(&a));
    assert_eq!(ctx.kept_buffers().0, 2);
    ctx.release_buffers();
    assert_eq!(ctx.kept_buffers(), (0, 0));
    assert_eq!(ctx.eval(h::kernels::count, &b).unwrap(), cpu(&b));
}

#[test]
fn batches_split_over_several_dispatches_keep_two_chunks_in_flight_on_two_sets_of_buffers() {
    // Storage bindings of 4 KiB: 3000 one-word items take three dispatches.
    let Some(ctx) = gpu_with(GpuOptions {
        max_storage_binding_bytes: Some(4096),
        ..GpuOptions::default()
    }) else {
        return;
    };
    let args: Vec<(u32,)> = (0..3000).map(|n| (n % 50,)).collect();
    let cpu: Vec<u32> = args.iter().map(|&(n,)| h::count(n)).collect();
    assert_eq!(ctx.eval(h::kernels::count, &args).unwrap(), cpu);
    // Chunk k + 1 is submitted before chunk k is read: two sets of the
    // binding limit's size, used in turn, served the three chunks.
    assert_eq!(ctx.kept_buffers(), (2, 2 * (4096 * 3 + 16)));
    // The results of every chunk are in order, whatever the chunk count.
    let odd: Vec<(u32,)> = (0..2049).map(|n| (n % 13,)).collect();
    let cpu: Vec<u32> = odd.iter().map(|&(n,)| h::count(n)).collect();
    assert_eq!(ctx.eval(h::kernels::count, &odd).unwrap(), cpu);
    assert_eq!(ctx.kept_buffers().0, 2);
}

#[test]
fn a_wait_limit_covers_building_a_pipeline_which_goes_on_and_caches_it() {
    let Some(mut ctx) = gpu() else { return };
    let limit = std::time::Duration::from_micros(1);
    ctx.set_wait_timeout(Some(limit));
    // No pipeline is built yet, and each build on a thread of its own
    // first waits a second: far longer than the limit, so the call returns
    // while its build is under way, however loaded the machine.
    assert_eq!(ctx.cached_pipelines(), 0);
    ctx.__delay_builds(std::time::Duration::from_secs(1));
    let r = ctx.eval(h::kernels::count, &[(3,)]);
    assert_eq!(r, Err(GpuError::Timeout { waited: limit }));
    // The call returned while the build was still under way (a build on
    // the calling thread would have cached its pipeline before the
    // dispatch that timed out).
    assert_eq!(ctx.cached_pipelines(), 0);
    // (Calls retried meanwhile wait for that build and start none:
    // `gpu::build`'s tests.)
    // The build goes on on its own thread and caches its pipeline.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    while ctx.cached_pipelines() == 0 && std::time::Instant::now() < deadline {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    assert_eq!(ctx.cached_pipelines(), 1, "the build ended without caching");
    ctx.set_wait_timeout(Some(std::time::Duration::from_secs(300)));
    assert_eq!(ctx.eval(h::kernels::count, &[(3,)]).unwrap(), [h::count(3)]);
    assert_eq!(ctx.cached_pipelines(), 1);
    // A shader error under a limit still comes back typed, from the build's
    // thread, and is not cached.
    let r = ctx.run_words(
        "broken",
        "@compute @workgroup_size(64) fn entry() { let x: u32 = 1.5; }",
        "entry",
        &[0],
        1,
        1,
        1,
    );
    match r {
        Err(GpuError::Shader { kernel, message }) => {
            assert_eq!(kernel, "broken");
            assert!(!message.is_empty());
        }
        other => panic!("expected a shader error, got {other:?}"),
    }
    assert_eq!(ctx.cached_pipelines(), 1);
}

#[test]
fn eval_splits_a_batch_into_dispatches_of_at_most_eval_chunk_bytes() {
    let Some(ctx) = gpu() else { return };
    use lighting_core::gpu::EVAL_CHUNK_BYTES;
    let k = lighting_core::light::kernels::attenuation;
    // Four words in and one out per item: a chunk holds EVAL_CHUNK_BYTES /
    // 16 items, within lavapipe's and any GPU's limits for one dispatch.
    let per = (EVAL_CHUNK_BYTES / 16) as usize;
    assert!(ctx.max_items_per_dispatch(k) > per);
    let args: Vec<(f32, f32, f32, f32)> = (0..per + per / 2)
        .map(|n| ((n % 1000) as f32 * 0.1, 1.0, 0.09, 0.032))
        .collect();
    let whole = ctx.eval(k, &args).unwrap();
    // Two dispatches, each with a set of its own (the second submitted
    // before the first was read): the first of EVAL_CHUNK_BYTES of
    // arguments, a quarter of that of results and of their read-back copy,
    // and the count; the second of half as many items.
    let set = |bytes: u64| bytes + 2 * (bytes / 4) + 16;
    assert_eq!(
        ctx.kept_buffers(),
        (2, set(EVAL_CHUNK_BYTES) + set(EVAL_CHUNK_BYTES / 2))
    );
    // The same results, in order, as the two halves evaluated apart.
    let mut parts = ctx.eval(k, &args[..per]).unwrap();
    parts.extend(ctx.eval(k, &args[per..]).unwrap());
    assert!(whole.len() == args.len() && whole == parts);
}

#[test]
fn a_kept_output_buffer_reads_as_zero_where_a_shader_writes_nothing() {
    let Some(ctx) = gpu() else { return };
    // One shader, two entries: one writes every result word, the other only
    // the even ones.
    let shader = "@group(0) @binding(0) var<storage, read> kin: array<u32>;\n\
        @group(0) @binding(1) var<storage, read_write> kout: array<u32>;\n\
        @group(0) @binding(2) var<uniform> kcount: vec4<u32>;\n\
        @compute @workgroup_size(64) fn every(@builtin(global_invocation_id) id: vec3<u32>) {\n\
            if id.x < kcount.x { kout[id.x] = 7u; }\n}\n\
        @compute @workgroup_size(64) fn even(@builtin(global_invocation_id) id: vec3<u32>) {\n\
            if id.x < kcount.x && id.x % 2u == 0u { kout[id.x] = 1u + kin[id.x]; }\n}\n";
    let input = vec![0u32; 100];
    let all = ctx
        .run_words("every", shader, "every", &input, 100, 1, 1)
        .unwrap();
    assert_eq!(all, vec![7; 100]);
    let even = ctx
        .run_words("even", shader, "even", &input, 100, 1, 1)
        .unwrap();
    // The second call took the first's buffers, and its unwritten words are
    // zero, as in a new buffer, not the first call's sevens.
    assert_eq!(ctx.kept_buffers().0, 1);
    let want: Vec<u32> = (0..100).map(|i| if i % 2 == 0 { 1 } else { 0 }).collect();
    assert_eq!(even, want);
}

#[test]
fn a_kept_input_buffer_holds_zeros_past_a_calls_words() {
    let Some(ctx) = gpu() else { return };
    // One invocation sums every word of the input binding, however long
    // `arrayLength` says it is: what a reused buffer holds past this
    // call's words shows in the sum.
    let shader = "@group(0) @binding(0) var<storage, read> kin: array<u32>;\n\
        @group(0) @binding(1) var<storage, read_write> kout: array<u32>;\n\
        @group(0) @binding(2) var<uniform> kcount: vec4<u32>;\n\
        @compute @workgroup_size(64) fn sum_all(@builtin(global_invocation_id) id: vec3<u32>) {\n\
            if id.x == 0u { var s = 0u; for (var i = 0u; i < arrayLength(&kin); i++) { s += kin[i]; } kout[0] = s; }\n}\n";
    let first = ctx
        .run_words("sum_all", shader, "sum_all", &[1; 60], 1, 60, 1)
        .unwrap();
    assert_eq!(first, [60]);
    let second = ctx
        .run_words("sum_all", shader, "sum_all", &[1; 10], 1, 10, 1)
        .unwrap();
    assert_eq!(ctx.kept_buffers().0, 1, "the second call reused the set");
    assert_eq!(second, [10], "the first call's words are gone");
}

#[test]
fn run_words_checks_its_batch_before_its_input() {
    let Some(ctx) = gpu() else { return };
    let k = &lighting_core::light::kernels::attenuation;
    let shader: &'static str = Box::leak(k.shader().into_boxed_str());
    // An empty batch is no work, whatever its input.
    assert_eq!(
        ctx.run_words("a", shader, k.entry, &[1, 2], 0, 4, 1),
        Ok(vec![])
    );
    // A batch whose size overflows is a typed error, not a panic.
    match ctx.run_words("a", shader, k.entry, &[], usize::MAX, 4, 1) {
        Err(GpuError::TooManyItems { items, .. }) => assert_eq!(items, usize::MAX),
        other => panic!("expected TooManyItems, got {other:?}"),
    }
    match ctx.run_words("a", shader, k.entry, &[], 2, usize::MAX / 2, 1) {
        Err(GpuError::BatchTooLarge { .. }) => {}
        other => panic!("expected BatchTooLarge, got {other:?}"),
    }
}

#[test]
fn constants_of_structs_and_arrays_with_operators_have_their_twins() {
    use lighting_tests::composite_consts as cc;
    assert_eq!(cc::f64::D.k, -1.0);
    assert_eq!(cc::f64::W, [-0.5, 1.0]);
    // The f64 twin's constant is computed in f64: 0.1 + 0.2 there.
    assert_eq!(cc::f64::NESTED[1].k, 0.1f64 + 0.2);
    let x = 2.0f32;
    assert_eq!(cc::mix(x), -x - 0.5 + 1.0 + 3.0 + (0.1f32 + 0.2));
    let Some(ctx) = gpu() else { return };
    let args: Vec<(f32,)> = [0.0f32, 1.0, 2.5, -3.0].iter().map(|&x| (x,)).collect();
    let r = parity::check(&ctx, cc::kernels::mix, &args).unwrap();
    assert!(r.violations.is_empty(), "{r}");
    assert_eq!(r.bounded, args.len(), "{r}");
    assert_eq!(lighting_tests::HALF_OF_THREE, 1.5);
    assert_eq!(cc::f64::half(3.0), 1.5);
    let r = parity::check(&ctx, cc::kernels::half, &args).unwrap();
    assert!(r.violations.is_empty(), "{r}");
    // The older paths of `f32`'s constants keep f32's values in the f64
    // twin, as `f32::EPSILON` does.
    assert_eq!(
        cc::f64::old_paths(0.0),
        f32::EPSILON as f64 + f32::MIN_POSITIVE as f64
    );
    assert_eq!(cc::f64::capped(9.0), 4.0);
    assert_eq!(cc::big_cast(1), 4_000_000_001);
    assert_eq!(
        ctx.eval(cc::kernels::big_cast, &[(1,), (7,)]).unwrap(),
        [4_000_000_001, 4_000_000_007]
    );
    let r = parity::check(&ctx, cc::kernels::capped, &args).unwrap();
    assert!(r.violations.is_empty(), "{r}");
    let r = parity::check(&ctx, cc::kernels::old_paths, &args).unwrap();
    assert!(r.violations.is_empty(), "{r}");
}

/// A `GpuStruct` written by hand, whose WGSL name is text that would end
/// the declaration and add an item of its own.
struct Forged;

#[derive(Clone, Copy, lighting_core::bytemuck::Pod, lighting_core::bytemuck::Zeroable)]
#[repr(C)]
struct ForgedGpu {
    x: f32,
}

impl GpuStruct for Forged {
    type Gpu = ForgedGpu;
    const WGSL_NAME: &'static str = "f32, 1>; fn injected() {} alias T = array<f32";
    const ROUND_TRIP_SHADER: &'static str = "";
    fn to_gpu(&self) -> ForgedGpu {
        ForgedGpu { x: 1.0 }
    }
}

#[test]
fn a_struct_name_that_is_not_an_identifier_never_reaches_a_declaration() {
    use lighting_core::buffers::{self, ArrayError, Binding, BindingKind};
    let stage = lighting_core::wgpu::ShaderStages::COMPUTE;
    let invalid = |r: Result<String, ArrayError>| matches!(r, Err(ArrayError::InvalidName { ref name }) if name == Forged::WGSL_NAME);
    assert!(invalid(buffers::uniform_array_wgsl::<Forged>(0, 0, "a", 2)));
    assert!(invalid(buffers::storage_array_wgsl::<Forged>(0, 0, "a")));
    assert!(invalid(
        Binding::of_struct(&Forged, "a", 0, 0, BindingKind::Uniform, stage).map(|b| b.wgsl)
    ));
    for kind in [BindingKind::Uniform, BindingKind::Storage] {
        assert!(invalid(
            Binding::of_array(&[Forged, Forged], "a", 0, 0, kind, stage).map(|b| b.wgsl)
        ));
    }
}

/// A hand-written `GpuStruct` whose name is the start of WGSL's `array`.
struct Arr;

impl GpuStruct for Arr {
    type Gpu = ForgedGpu;
    const WGSL_NAME: &'static str = "arr";
    const ROUND_TRIP_SHADER: &'static str = "";
    fn to_gpu(&self) -> ForgedGpu {
        ForgedGpu { x: 2.0 }
    }
}

#[test]
fn renaming_a_bindings_struct_renames_that_whole_name_and_nothing_else() {
    use lighting_core::buffers::{ArrayError, Binding, BindingKind};
    let stage = lighting_core::wgpu::ShaderStages::FRAGMENT;
    // `arr` is the start of `array`, which is not its name.
    for (kind, expected) in [
        (
            BindingKind::Storage,
            "@group(0) @binding(1) var<storage, read> xs: array<m_arr>;",
        ),
        (
            BindingKind::Uniform,
            "@group(0) @binding(1) var<uniform> xs: array<m_arr, 2>;",
        ),
    ] {
        let b = Binding::of_array(&[Arr, Arr], "xs", 0, 1, kind, stage)
            .unwrap()
            .with_type_name::<Arr>("m_arr")
            .unwrap();
        assert_eq!(b.wgsl, expected);
    }
    let one = Binding::of_struct(&Arr, "x", 0, 0, BindingKind::Uniform, stage).unwrap();
    assert_eq!(
        one.clone().with_type_name::<Arr>("m_arr").unwrap().wgsl,
        "@group(0) @binding(0) var<uniform> x: m_arr;"
    );
    // A struct the binding does not hold is an error, not a silent no-op,
    // and a name that only starts like the binding's type is another type.
    let lights = lighting_core::light::PointLight::new(
        lighting_core::glam::Vec3::ONE,
        0.1,
        lighting_core::glam::Vec3::ZERO,
        1.0,
        lighting_core::ogre::RANGE_20.attenuation,
    )
    .unwrap();
    let b = Binding::of_array(&[lights], "ls", 0, 2, BindingKind::Storage, stage).unwrap();
    assert!(matches!(
        b.with_type_name::<Arr>("m_arr"),
        Err(ArrayError::OtherType { ref wanted, .. }) if wanted == "arr"
    ));
    assert!(matches!(
        one.with_type_name::<Forged>("m_f"),
        Err(ArrayError::InvalidName { .. }) | Err(ArrayError::OtherType { .. })
    ));
}
