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
    // What the GPU returns is the attenuation: positive, at most 1 / c = 1,
    // falling with distance (steps of 0.1 change it by far more than the
    // WGSL error of a few ULPs). The accuracy itself is `parity`'s job, below.
    for (i, g) in gpu.iter().enumerate() {
        assert!(*g > 0.0 && *g <= 1.0 + 2.5 * f32::EPSILON, "#{i}: {g}");
        if i > 0 {
            assert!(*g < gpu[i - 1], "#{i}: {g} after {}", gpu[i - 1]);
        }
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

/// A scene renders, or, on a device without `Rgba32Float` render targets
/// (wgpu's GL back end on llvmpipe), says so before building anything:
/// never a pipeline error, never a rounded stand-in.
#[test]
fn a_scene_draws_or_the_device_says_what_it_lacks() {
    use lighting_core::gpu::GpuError;
    use lighting_core::scene::{self, presets, GBuffer, RenderError, Shading};
    let Some(ctx) = lighting_core::gpu::test_context().expect("GPU required") else {
        return;
    };
    let s = presets::default_scene();
    let g = GBuffer::of(&s, 16, 12).unwrap();
    let shading = Shading::of_scene(&s).unwrap();
    match scene::render_gpu(&ctx, &shading, &g) {
        Ok(image) => {
            let cpu = scene::render_cpu(&shading, &g, &|_| {});
            let c = scene::compare(&g, &image, &cpu);
            assert!(c.complete(), "{c}");
        }
        Err(RenderError::Gpu(GpuError::Unsuitable { limit, .. })) => {
            assert_eq!(ctx.adapter_info().backend, lighting_core::wgpu::Backend::Gl);
            assert!(limit.contains("Rgba32Float"), "{limit}");
        }
        Err(e) => panic!("{e}"),
    }
}
