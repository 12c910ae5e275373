use lighting_core::light_model;

#[light_model]
mod falloff {
    pub fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 {
        1.0 / (q * d * d + l * d + c)
    }
}

#[test]
fn attenuation_runs_on_the_gpu() {
    let Some(ctx) = lighting_core::gpu::test_context().expect("GPU required") else {
        return;
    };
    eprintln!("adapter: {}", ctx.describe());
    let args: Vec<(f32, f32, f32, f32)> = (0..1000)
        .map(|i| (i as f32 * 0.1, 1.0, 0.09, 0.032))
        .collect();
    let gpu = ctx
        .eval(falloff::kernels::attenuation, &args)
        .expect("eval");
    assert_eq!(gpu.len(), args.len());
    for (a, g) in args.iter().zip(&gpu) {
        let c = falloff::attenuation(a.0, a.1, a.2, a.3);
        assert!(
            (c - g).abs() <= 4.0 * f32::EPSILON * c.abs(),
            "{a:?}: cpu {c} gpu {g}"
        );
    }
}

#[test]
fn attenuation_parity_report() {
    let Some(ctx) = lighting_core::gpu::test_context().expect("GPU required") else {
        return;
    };
    let args: Vec<(f32, f32, f32, f32)> = (0..1000)
        .map(|i| (i as f32 * 0.1, 1.0, 0.09, 0.032))
        .collect();
    let report =
        lighting_core::parity::check(&ctx, falloff::kernels::attenuation, &args).expect("parity");
    println!("{report}");
    report.assert_within_bounds();
}
