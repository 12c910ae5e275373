//! Error against cost for a user's own family: every figure is reported,
//! the JSON has every field, the Pareto front is right on a constructed
//! case. Timings are measured, never asserted.

use lighting_core::gpu::{test_context, GpuTiming};
use lighting_core::report::{self, pareto, Family};
use lighting_tests::user_falloffs as u;

#[test]
fn the_pareto_front_leaves_out_what_is_both_slower_and_less_accurate() {
    // (cost, error): b is slower and less accurate than a; c is slower but
    // more accurate; d is dominated by c; e ties a on cost and is worse.
    let pts = [(1.0, 2.0), (2.0, 3.0), (3.0, 1.0), (4.0, 1.5), (1.0, 2.5)];
    assert_eq!(pareto(&pts), vec![true, false, true, false, false]);
    // NaN costs (a failed measurement) are never on the front.
    assert_eq!(pareto(&[(f64::NAN, 0.0), (1.0, 1.0)]), vec![false, true]);
}

#[test]
fn a_baseline_past_the_last_variant_keeps_the_first() {
    let f = Family::new("f", vec![u::kernels::naive, u::kernels::horner]).baseline(7);
    assert_eq!(f.baseline, 0);
    assert_eq!(
        Family::new("f", vec![u::kernels::naive, u::kernels::horner])
            .baseline(1)
            .baseline,
        1
    );
}

#[test]
fn a_user_family_runs_through_the_report_and_its_json_has_every_field() {
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    let inputs: Vec<(f32, f32)> = (1..=128).map(|i| (i as f32 * 0.37, 0.032)).collect();
    let far: Vec<(f32, f32)> = (1..=128).map(|i| (1.0e3 * i as f32, 1.0e-3)).collect();
    let family = Family::new(
        "user falloff",
        vec![u::kernels::naive, u::kernels::horner, u::kernels::via_powi],
    )
    .domain("near", inputs)
    .domain("far", far)
    .baseline(1);
    let steps = std::cell::Cell::new(0);
    let r = report::run(&ctx, &[&family], &|_| steps.set(steps.get() + 1)).unwrap();
    assert_eq!(
        steps.get(),
        6 + 1,
        "one step per variant and domain, and the calibration"
    );
    assert_eq!(r.rows.len(), 6);
    for row in &r.rows {
        assert_eq!(row.inputs, 128);
        assert_eq!(row.baseline, row.variant == "horner");
        assert!(row.cpu_ns.is_finite() && row.gpu_ns.is_finite(), "{row:?}");
        // Each input is bounded, or ambiguous, or out of domain, or both of
        // the last two: never bounded and either.
        assert!(
            row.bounded + row.ambiguous.max(row.out_of_domain) <= row.inputs,
            "{row:?}"
        );
        assert!(
            row.bounded + row.ambiguous + row.out_of_domain >= row.inputs,
            "{row:?}"
        );
        assert!(
            row.cpu.ulp_p50 <= row.cpu.ulp_p99 && row.cpu.ulp_p99 <= row.cpu.ulp_max,
            "{row:?}"
        );
        assert!(
            (row.cpu.bits_max - (1.0 + row.cpu.ulp_max).log2()).abs() < 1e-9,
            "{row:?}"
        );
        if row.baseline {
            assert_eq!((row.cpu_ratio, row.gpu_ratio), (1.0, 1.0));
        }
    }
    // Each domain has a non-empty front on each side wherever the timer
    // resolved a cost there (what it resolves on a loaded machine is not
    // the test's to assert), and a cost it did not resolve is on no front.
    for d in ["near", "far"] {
        let here = || r.rows.iter().filter(|x| x.domain == d);
        if here().any(|x| x.cpu_ns > 0.0 && x.cpu.bits_mean.is_finite()) {
            assert!(here().any(|x| x.pareto_cpu), "{d}: {:?}", r.rows);
        }
        if here().any(|x| x.gpu_ns > 0.0 && x.gpu.bits_mean.is_finite()) {
            assert!(here().any(|x| x.pareto_gpu), "{d}: {:?}", r.rows);
        }
        assert!(
            here().all(|x| x.cpu_ns > 0.0 || !x.pareto_cpu),
            "{:?}",
            r.rows
        );
        assert!(
            here().all(|x| x.gpu_ns > 0.0 || !x.pareto_gpu),
            "{:?}",
            r.rows
        );
    }
    // An unresolved ratio is `-` in the table, never `NaNx`.
    assert!(!r.to_markdown().contains("NaN"), "{}", r.to_markdown());
    let json = r.to_json();
    for key in [
        "\"adapter\"",
        "\"gpu_method\"",
        "\"cpu_method\"",
        "\"commit\"",
        "\"calibration\"",
        "\"cpu_ratio\"",
        "\"gpu_ratio\"",
        "\"ok\"",
        "\"rows\"",
        "\"family\"",
        "\"variant\"",
        "\"baseline\"",
        "\"domain\"",
        "\"inputs\"",
        "\"cpu_ns\"",
        "\"gpu_ns\"",
        "\"ulp_p50\"",
        "\"ulp_p99\"",
        "\"ulp_max\"",
        "\"bits_mean\"",
        "\"bits_max\"",
        "\"non_finite\"",
        "\"bounded\"",
        "\"ambiguous\"",
        "\"out_of_domain\"",
        "\"pareto_cpu\"",
        "\"pareto_gpu\"",
        "\"errors_at\"",
    ] {
        assert!(json.contains(key), "{key} missing from {json}");
    }
    let md = r.to_markdown();
    assert!(
        md.contains("Calibration") && md.contains("`via_powi`"),
        "{md}"
    );
    // Where each variant's error comes from: the user's own source (the
    // family's model is in tests/src/lib.rs).
    for row in &r.rows {
        assert!(row.errors_at.len() <= 3, "{row:?}");
        if row.cpu.bits_mean > 0.0 {
            let top = row.errors_at.first().unwrap_or_else(|| panic!("{row:?}"));
            assert!(
                top.site.file.ends_with("tests/src/lib.rs") && top.share > 0.0,
                "{row:?}"
            );
        }
    }
    assert!(
        md.contains("CPU error mostly at") && md.contains("lib.rs:"),
        "{md}"
    );
    // The method is stated (the device's timing included), and so is a
    // failed calibration.
    assert!(md.contains("differential timing"));
    assert!(md.contains(ctx.timing().describe()), "{md}");
    assert!(r.gpu_method.contains(ctx.timing().describe()));
    if !r.calibration.ok {
        assert!(md.contains("THE COST METHOD FAILED"));
    }
}

#[test]
fn the_context_times_with_timestamps_exactly_where_the_device_has_them() {
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    let has = ctx
        .device()
        .features()
        .contains(lighting_core::wgpu::Features::TIMESTAMP_QUERY);
    match ctx.timing() {
        GpuTiming::Timestamps { period_ns } => {
            assert!(has);
            assert!(period_ns > 0.0 && period_ns.is_finite());
        }
        GpuTiming::WallClock => assert!(!has),
    }
    // Either way both measure a positive, finite time; how they compare
    // (4x the work against 1x, the loop with and without the call) is
    // printed, not asserted: a test asserts no speed.
    let inputs: Vec<(f32,)> = (0..4096).map(|i| (i as f32 / 4096.0,)).collect();
    let k = lighting_tests::user_falloffs::kernels::via_powi;
    let pairs: Vec<(f32, f32)> = inputs.iter().map(|&(x,)| (x + 1.0, 0.032)).collect();
    let t = |reps, call| ctx.time_kernel(k, &pairs, reps, call, 3).unwrap();
    let (small, big) = (t(64, true), t(1024, true));
    assert!(small > 0.0 && big.is_finite(), "{small} {big}");
    println!(
        "{}: 64 reps {small:.3} ms, 1024 reps {big:.3} ms, empty 1024 reps {:.3} ms",
        ctx.timing().describe(),
        t(1024, false)
    );
}

/// A variant whose f32 result overflows to infinity on every lane, where
/// the f64 twin is finite, is reported as about 30 bits wrong, never as
/// exact; the table shows its non-finite lanes.
#[test]
fn a_variant_that_overflows_is_reported_wrong_not_exact() {
    use lighting_tests::overflow_family as o;
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    let inputs: Vec<(f32,)> = (0..64).map(|i| (1.0 + 0.125 * i as f32,)).collect();
    let family = Family::new("overflow", vec![o::kernels::plain, o::kernels::overflowing])
        .domain("ones", inputs);
    let r = report::run(&ctx, &[&family], &|_| {}).unwrap();
    let row = |v: &str| r.rows.iter().find(|x| x.variant == v).unwrap();
    let (plain, over) = (row("plain"), row("overflowing"));
    for side in [over.cpu, over.gpu] {
        assert_eq!(side.non_finite, 64, "{over:?}");
        // inf against f32 values in [1, 9]: 2^30 ULPs apart from 1 in
        // f32's ordering (0x7f800000 - 0x3f800000), a little less from 9.
        assert_eq!(side.ulp_max, 2f64.powi(30), "{side:?}");
        assert!(side.bits_mean > 29.9, "{side:?}");
    }
    assert!(over.cpu.bits_mean > plain.cpu.bits_mean + 28.0);
    assert_eq!(plain.cpu.non_finite, 0);
    assert!(
        r.to_markdown().contains("| 64 / 64 |"),
        "{}",
        r.to_markdown()
    );
}

#[test]
fn an_empty_domain_is_a_typed_error_naming_it() {
    use lighting_core::gpu::GpuError;
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    let family = Family::new("f", vec![u::kernels::naive]).domain("nothing", Vec::new());
    let e = report::run(&ctx, &[&family], &|_| {}).unwrap_err();
    assert!(matches!(e, GpuError::NoItems { .. }), "{e:?}");
    assert!(e.to_string().contains("domain `nothing`"), "{e}");
}

#[test]
fn a_model_that_panics_is_a_typed_error_and_a_twin_that_panics_leaves_its_input_out() {
    use lighting_core::gpu::GpuError;
    use lighting_tests::bound_review as r;
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    // Index 3 in f32, 4 (one past the end) in the f64 twin.
    let twin_only = (1.361_856_8f32, 1.799_788_5f32, 0.407_987_7f32);
    let quiet = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let ok = report::run(
        &ctx,
        &[&Family::new("pick", vec![r::kernels::pick])
            .domain("edge", vec![twin_only, (0.5, 0.5, 0.5)])],
        &|_| {},
    );
    // Index 8 in f32 as well: the model's CPU function panics.
    let failed = report::run(
        &ctx,
        &[&Family::new("pick", vec![r::kernels::pick]).domain("past", vec![(2.0, 1.0, 1.0)])],
        &|_| {},
    );
    std::panic::set_hook(quiet);
    let ok = ok.expect("a twin's panic is not the CPU's");
    assert_eq!(ok.rows.len(), 1);
    assert_eq!(
        (ok.rows[0].bounded, ok.rows[0].ambiguous),
        (1, 1),
        "{:?}",
        ok.rows[0]
    );
    match failed {
        Err(GpuError::CpuPanicked { input, message, .. }) => {
            assert!(input.contains("2.0"), "{input}");
            assert!(message.contains("index out of bounds"), "{message}");
        }
        other => panic!("expected CpuPanicked, got {other:?}"),
    }
}
