//! CPU-vs-GPU parity of every lighting-core function on all three input
//! domains, on the adapter present, against bounds derived from the WGSL
//! accuracy rules (see `lighting_core::bound`). Prints the table of measured
//! errors; docs/benchmarks.md shows it (the README a summary).

use lighting_core::domains::{self, Domain};
use lighting_core::gpu::test_context;
use lighting_core::light::kernels as k;
use lighting_core::parity::{self, format_ulps as ulps, ParityReport};

const N: usize = 400;

fn row(domain: Domain, r: &ParityReport) -> String {
    format!(
        "| `{}` | {} | {} | {} | {} | {} | {} | {:.3} | {} | {} | {} |",
        r.kernel.trim_start_matches("light::"),
        domain.name(),
        r.lanes,
        ulps(r.cpu_vs_gpu.max_ulp),
        ulps(r.cpu_vs_gpu.p99_ulp),
        ulps(r.gpu_vs_f64.max_ulp),
        ulps(r.cpu_vs_f64.max_ulp),
        r.cpu_vs_gpu
            .worst_bound_ratio
            .max(r.gpu_vs_f64.worst_bound_ratio)
            .max(r.cpu_vs_f64.worst_bound_ratio),
        r.bounded,
        r.ambiguous,
        r.out_of_domain,
    )
}

macro_rules! suite {
    ($ctx:expr, $reports:expr, $( $kernel:ident => $gen:path ),* $(,)?) => {
        $(
            for d in Domain::ALL {
                let args = $gen(d, N);
                let r = parity::check(&$ctx, k::$kernel, &args).expect(stringify!($kernel));
                $reports.push((d, r));
            }
        )*
    };
}

macro_rules! suite_cpu {
    ($reports:expr, $( $kernel:ident => $gen:path ),* $(,)?) => {
        $(
            for d in Domain::ALL {
                let args = $gen(d, N);
                $reports.push((stringify!($kernel), d, parity::check_cpu(&k::$kernel, &args).unwrap()));
            }
        )*
    };
}

/// The same bounds, CPU f32 against the f64 twin, with no GPU at all: runs
/// on every machine.
#[test]
fn every_light_model_function_is_within_its_cpu_bound_on_every_domain() {
    let mut reports: Vec<(&str, Domain, parity::PairStats)> = Vec::new();
    lighting_core::with_light_kernels!(suite_cpu!(reports,));
    assert_eq!(reports.len(), lighting_core::domains::LIGHT_KERNELS * 3);
    let failures: Vec<String> = reports
        .iter()
        .filter(|(_, _, s)| s.outside_bound != 0)
        .map(|(name, d, s)| {
            format!(
                "{name} on {}: {} lane(s) outside the CPU bound (worst err/bound {:.3}, worst input {})",
                d.name(),
                s.outside_bound,
                s.worst_bound_ratio,
                s.worst_input
            )
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn every_light_model_function_agrees_with_the_cpu_on_every_domain() {
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    let mut reports: Vec<(Domain, ParityReport)> = Vec::new();
    lighting_core::with_light_kernels!(suite!(ctx, reports,));
    let mut table = format!(
        "Adapter: {}\n\n| function | domain | lanes | cpu-gpu max ULP | cpu-gpu p99 | gpu-f64 max ULP | cpu-f64 max ULP | worst err/bound | bounded inputs | ambiguous | out of domain |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        ctx.describe()
    );
    for (d, r) in &reports {
        table.push_str(&row(*d, r));
        table.push('\n');
    }
    println!("{table}");
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/parity");
    if std::fs::create_dir_all(&dir).is_ok() {
        let _ = std::fs::write(dir.join("table.md"), &table);
    }
    let failures: Vec<String> = reports
        .iter()
        .filter(|(_, r)| !r.within_bounds())
        .map(|(d, r)| format!("[{}] {}", d.name(), r.failure_message()))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    for (d, r) in &reports {
        assert_eq!(r.inputs, N, "{} on {}", r.kernel, d.name());
        assert!(
            r.lanes >= N,
            "{} on {} compared no lanes",
            r.kernel,
            d.name()
        );
    }
    // The stable rewrites exist for the stiff and extreme inputs: on every
    // domain they can be held to their bounds on at least as many inputs as
    // the lecture's forms, and leave the WGSL accuracy domain no more often.
    let find = |name: &str, d: Domain| {
        reports
            .iter()
            .find(|(dd, r)| *dd == d && r.kernel.ends_with(&format!("::{name}")))
            .map(|(_, r)| r)
    };
    for (lecture, stable) in [
        ("point_light", "point_light_stable"),
        ("spot_light", "spot_light_stable"),
        ("attenuation", "attenuation_horner"),
    ] {
        for d in Domain::ALL {
            let (Some(a), Some(b)) = (find(lecture, d), find(stable, d)) else {
                panic!("no report for {lecture} / {stable} on {}", d.name());
            };
            assert!(
                b.bounded >= a.bounded && b.out_of_domain <= a.out_of_domain,
                "{stable} on {}: {} bounded, {} out of domain; {lecture}: {}, {}",
                d.name(),
                b.bounded,
                b.out_of_domain,
                a.bounded,
                a.out_of_domain
            );
        }
    }
    // The typical domain is what scenes use: nothing there may be out of
    // domain or non-finite.
    for (d, r) in reports.iter().filter(|(d, _)| *d == Domain::Typical) {
        assert_eq!(
            r.out_of_domain,
            0,
            "{} on {}: out of domain",
            r.kernel,
            d.name()
        );
        assert_eq!(
            r.non_finite,
            0,
            "{} on {}: non-finite results",
            r.kernel,
            d.name()
        );
        // And most of it is held to a bound: a twin that flagged every
        // input ambiguous would pass the checks above vacuously.
        assert!(
            r.bounded * 10 >= r.inputs * 9,
            "{} on {}: only {} of {} inputs bounded",
            r.kernel,
            d.name(),
            r.bounded,
            r.inputs
        );
    }
}

/// A user module defined outside lighting-core goes through the same harness.
#[test]
fn a_user_module_outside_lighting_core_is_checked_the_same_way() {
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    use lighting_core::glam::Vec3;
    use lighting_tests::falloff;
    let args: Vec<(Vec3, Vec3, f32, f32)> = (0..500)
        .map(|i| {
            let t = i as f32 * 0.05;
            (Vec3::new(t.sin() * t, 1.0, t.cos()), Vec3::ZERO, 2.0, 10.0)
        })
        .collect();
    let r = parity::check(&ctx, falloff::kernels::smooth_falloff, &args).expect("parity");
    println!("{r}");
    r.assert_within_bounds();
    let r2 = parity::check(
        &ctx,
        &falloff::kernels::attenuation,
        &domains::attenuation(Domain::Stiff, 300),
    )
    .expect("parity");
    println!("{r2}");
    r2.assert_within_bounds();
    // A public function built on a private struct and a private function.
    let d: Vec<(f32, f32)> = (0..300).map(|i| (i as f32 * 0.1, 20.0)).collect();
    let r3 = parity::check(&ctx, falloff::kernels::window_falloff, &d).expect("parity");
    println!("{r3}");
    r3.assert_within_bounds();
    assert_eq!(falloff::window_falloff(0.0, 20.0), 1.0);
    assert_eq!(falloff::window_falloff(25.0, 20.0), 0.0);
}

/// What a review of the error bounds found: the CPU bound of libm
/// functions glibc gets wrong by more than 1 ULP holds; a square root or
/// an inverse cosine whose operand's bound crosses the domain's edge is
/// ambiguous, not a violation; a twin that panics where the f32 function
/// does not leaves that input without a reference, not the batch; vector
/// `%` by infinity (NaN in WGSL) is out of domain.
#[test]
fn review_cases_of_the_bounds_hold_or_are_flagged() {
    use lighting_core::glam::Vec3;
    use lighting_tests::bound_review as r;
    let held = |s: parity::PairStats| assert_eq!(s.outside_bound, 0, "{s:?}");
    // Measured on glibc 2.36: 2.10, 1.62 and 1.41 ULP from the exact value
    // (more than the 1 ULP the bound assumed for every libm function). That
    // these inputs are hard is glibc's (another libm may round them better,
    // which the bound allows as well): checked on glibc only; held to the
    // bound everywhere.
    let glibc = cfg!(all(target_os = "linux", target_env = "gnu"));
    for (k, x, more_than) in [
        (r::kernels::tanh, 0.234_726_79f32, 2.0),
        (r::kernels::sinh, 0.750_071_6, 1.5),
    ] {
        let s = parity::check_cpu(&k, &[(x,)]).unwrap();
        assert!(!glibc || s.max_ulp > more_than, "{s:?}");
        held(s);
    }
    let s = parity::check_cpu(&r::kernels::atan2, &[(1.583_336_7, 6.259_121_4)]).unwrap();
    assert!(!glibc || s.max_ulp > 1.3, "{s:?}");
    held(s);
    held(parity::check_cpu(&r::kernels::pow_big, &[(0.800_184_7, 1.249_128_8)]).unwrap());
    // Beyond [-pi, pi] only WGSL's accuracy rule ends: the CPU is still held
    // to its bound (each lane measured against it), the GPU is not.
    let far: Vec<(f32,)> = [5.0f32, 7.5, -9.0, 100.0].iter().map(|&x| (x,)).collect();
    let s = parity::check_cpu(&r::kernels::sine, &far).unwrap();
    assert!(
        s.worst_bound_ratio > 0.0,
        "the CPU lanes are bounded: {s:?}"
    );
    held(s);
    let a = Vec3::new(-0.7349066, -0.651_709_44, -0.187_582_18);
    assert!(r::lift(a).is_nan(), "f32's dot rounds past 1 here");
    held(parity::check_cpu(&r::kernels::lift, &[(a,)]).unwrap());
    held(parity::check_cpu(&r::kernels::acos_of_product, &[(0.808_397_3, 1.237_015_5)]).unwrap());
    let p = (1.361_856_8f32, 1.799_788_5f32, 0.407_987_7f32);
    assert_eq!(r::pick(p.0, p.1, p.2), 4.0, "index 3 in f32");
    let quiet = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let twin = std::panic::catch_unwind(|| r::f64::pick(p.0 as f64, p.1 as f64, p.2 as f64));
    let cpu_only = parity::check_cpu(&r::kernels::pick, &[p, (0.5, 0.5, 0.5)]);
    std::panic::set_hook(quiet);
    assert!(twin.is_err(), "the f64 twin's index is 4");
    let cpu_only = cpu_only.expect("a twin's panic is not the CPU's");
    assert!(cpu_only.outside_bound == 0, "{cpu_only:?}");
    // A finite result whose GPU allowance reaches past f32::MAX (exp's
    // 3 + 2|x| ULP at x = 88.72283: 180 ULP, the result 123 below MAX) may
    // be infinite on the GPU: out of domain, not bounded.
    use lighting_core::bound;
    bound::reset_flags();
    let e = bound::B::input(88.722_83).exp();
    assert!(
        e.v < f32::MAX as f64 && bound::flags().out_of_domain > 0,
        "{e:?}"
    );
    // Products near 1e-38 whose partial sum in another order is subnormal
    // (1.0e-39, flushed on a GPU) where the source order's is not: the
    // GPU bound covers the flush.
    let (a3, b3) = (
        Vec3::new(1.14e-19, 1e-18, 1.095e-19),
        Vec3::new(1.14e-19, 1e-19, -1.095e-19),
    );
    let d = bound::BVec3::input(a3).dot(bound::BVec3::input(b3));
    assert!(d.eg >= 1.0e-39, "{d:?}");
    bound::reset_flags();
    let _ = bound::B::input(10.0).exp();
    assert_eq!(bound::flags(), bound::Flags::default());
    // The light at the fragment: a zero vector's dot product is exactly 0,
    // so `normalize_or_zero` decides without a flag.
    bound::reset_flags();
    let z = bound::BVec3::input(Vec3::ZERO).normalize_or_zero();
    assert_eq!(bound::flags(), bound::Flags::default(), "{z:?}");
    assert_eq!((z.x.v, z.x.eg), (0.0, 0.0));
    // `acos(-1)` is pi on the CPU and in f64 with no sign of a zero to
    // decide; on the GPU it inherits `atan2(sqrt(1 - x x), x)`, whose
    // `sqrt(0)` a conforming GPU may return anything for (the CTS's
    // `acosInterval` is unbounded at -1): flagged, for the GPU alone.
    bound::reset_flags();
    let pi = bound::B::input(-1.0).acos();
    let f = bound::flags();
    assert!(f.cpu_bounded() && !f.bounded(), "{f:?} {pi:?}");
    assert_eq!(pi.v, std::f64::consts::PI);
    let Some(ctx) = test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter") else {
        return;
    };
    let quiet = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let rep = parity::check(&ctx, r::kernels::pick, &[p, (0.5, 0.5, 0.5)]);
    std::panic::set_hook(quiet);
    let rep = rep.unwrap();
    assert_eq!((rep.ambiguous, rep.bounded), (1, 1), "{rep}");
    assert!(
        rep.unbounded
            .iter()
            .any(|u| u.reason.why.contains("twin panicked")),
        "{rep}"
    );
    rep.assert_within_bounds();
    let rep = parity::check(
        &ctx,
        r::kernels::lift,
        &[(a,), (Vec3::new(0.5, 0.25, 0.125),)],
    )
    .unwrap();
    assert!(rep.ambiguous >= 1, "{rep}");
    rep.assert_within_bounds();
    let rep = parity::check(
        &ctx,
        r::kernels::wrap,
        &[(Vec3::new(3.0, 1.0, 1.0), Vec3::new(f32::INFINITY, 1.0, 1.0))],
    )
    .unwrap();
    assert_eq!(rep.out_of_domain, 1, "{rep}");
    rep.assert_within_bounds();
}
