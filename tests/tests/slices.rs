//! Slice parameters: lights whose count is known only at run time. On the
//! CPU the functions are as written; on the GPU each slice is the storage
//! binding of its name, which a `SliceKernel` binds for a batch, and the
//! parity check holds the derived bounds over every light.

use lighting_core::glam::Vec3;
use lighting_core::gpu::{test_context, GpuContext, GpuError};
use lighting_core::{parity, select, ItemKind, KernelRef};
use lighting_tests::many_lights as m;

fn gpu() -> Option<GpuContext> {
    test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

/// `n` lights around the origin, with intensities and radii over several
/// orders of magnitude, one of them at a sample point.
fn lights(n: usize) -> Vec<m::Light> {
    (0..n)
        .map(|i| {
            let t = i as f32 * 0.618;
            m::Light {
                position: if i == 2 {
                    Vec3::new(0.5, 0.0, 0.25)
                } else {
                    Vec3::new(3.0 * t.cos(), 1.0 + (i % 5) as f32, 3.0 * t.sin())
                },
                intensity: [0.5, 4.0, 60.0, 1.0e3][i % 4],
                color: Vec3::new(1.0, 0.5 + 0.1 * (i % 5) as f32, 0.25),
                radius: [0.05, 0.2, 1.0][i % 3],
            }
        })
        .collect()
}

/// Fragment positions and normals on a small grid (one of them where
/// light 2 sits).
fn fragments() -> Vec<(Vec3, Vec3)> {
    let mut v = Vec::new();
    for i in 0..8 {
        for j in 0..8 {
            let p = Vec3::new(i as f32 * 0.5 - 1.5, 0.0, j as f32 * 0.25 - 0.75);
            let n = Vec3::new(0.1 * (i as f32 - 4.0), 1.0, 0.05 * j as f32).normalize();
            v.push((p, n));
        }
    }
    v.push((Vec3::new(0.5, 0.0, 0.25), Vec3::Y));
    v
}

#[test]
fn the_cpu_functions_are_the_loops_as_written() {
    let ls = lights(7);
    let (p, n) = (Vec3::new(0.3, 0.0, -0.2), Vec3::Y);
    let mut sum = Vec3::ZERO;
    for l in &ls {
        sum += m::one(*l, p, n);
    }
    assert_eq!(m::shade(&ls, p, n), sum);
    assert_eq!(m::shade_mean(&ls, p, n), sum / 7.0);
    assert_eq!(m::shade(&[], p, n), Vec3::ZERO);
    let w = [1.0, 0.5];
    assert_eq!(
        m::weighted(&w, &ls, p, n),
        m::one(ls[0], p, n) + m::one(ls[1], p, n) * 0.5
    );
    let pts = [Vec3::X, Vec3::new(0.0, 2.0, 0.0)];
    assert_eq!(m::nearest(&pts, Vec3::ZERO), 1.0);
}

#[test]
fn each_slice_is_a_binding_item_that_only_its_users_select() {
    let b: Vec<_> = m::ITEMS
        .iter()
        .filter(|i| i.kind == ItemKind::Binding)
        .map(|i| (i.name, i.wgsl))
        .collect();
    assert_eq!(b.len(), 3, "{b:?}");
    assert!(b[0]
        .1
        .contains("@group(1) @binding(0) var<storage, read> lights: array<Light>;"));
    assert!(b[1]
        .1
        .contains("@group(1) @binding(1) var<storage, read> weights: array<f32>;"));
    assert!(b[2]
        .1
        .contains("@binding(2) var<storage, read> points: array<vec3<f32>>;"));
    let shade = select(m::ITEMS, &["shade_mean"]).unwrap();
    assert!(shade.contains("var<storage, read> lights") && shade.contains("fn shade("));
    assert!(shade.contains("arrayLength(&lights)"));
    assert!(!shade.contains("weights") && !shade.contains("points"));
    // The slice is not a WGSL parameter: the callee reads the binding.
    assert!(shade.contains("fn shade(p: vec3<f32>, n: vec3<f32>)"));
    assert!(shade.contains("shade(p, n)"));
    // A selection with its bindings validates alone.
    let module = naga::front::wgsl::parse_str(&shade).unwrap();
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap();
    assert_eq!(m::kernels::weighted.bindings, &[1, 0]);
}

#[test]
fn slice_kernels_hold_their_bounds_on_the_gpu() {
    let Some(ctx) = gpu() else { return };
    let frags = fragments();
    for count in [1, 3, 17, 300] {
        let k = m::kernels::shade.with((lights(count),));
        let g = ctx.eval(&k, &frags).unwrap();
        assert_eq!(g.len(), frags.len());
        let r = parity::check(&ctx, &k, &frags).unwrap();
        r.assert_within_bounds();
        assert!(r.bounded > 0, "{r}");
        assert_eq!(r.lanes, 3 * frags.len());
        if count == 300 {
            println!("{r}");
        }
        let r = parity::check(&ctx, m::kernels::shade_mean.with((lights(count),)), &frags).unwrap();
        r.assert_within_bounds();
    }
    // Two slices, bound in the signature's order, of different lengths.
    let w: Vec<f32> = (0..9).map(|i| 0.25 * i as f32).collect();
    let k = m::kernels::weighted.with((w, lights(12)));
    let r = parity::check(&ctx, &k, &frags).unwrap();
    r.assert_within_bounds();
    assert!(r.bounded > 0, "{r}");
    // Vec3 elements: 16 bytes apart in the buffer.
    let pts: Vec<Vec3> = (0..33)
        .map(|i| Vec3::new(i as f32 * 0.3 - 5.0, (i % 4) as f32, 1.0))
        .collect();
    let ps: Vec<(Vec3,)> = frags.iter().map(|f| (f.0,)).collect();
    let k = m::kernels::nearest.with((pts.clone(),));
    // `min` and `length` on the same values: each within its derived bound.
    parity::check(&ctx, &k, &ps).unwrap().assert_within_bounds();
}

#[test]
fn an_empty_slice_is_a_typed_error() {
    let Some(ctx) = gpu() else { return };
    let k = m::kernels::shade.with((Vec::new(),));
    let e = ctx.eval(&k, &fragments()).unwrap_err();
    assert!(matches!(e, GpuError::EmptySlice { binding: 0, .. }), "{e}");
    assert!(e.to_string().contains("empty slice"), "{e}");
    // Nothing was uploaded, so nothing is kept.
    assert!(!k.storage_cache().unwrap().is_kept());
}

#[test]
fn slices_are_uploaded_once_per_context_and_shared_by_clones() {
    let Some(ctx) = gpu() else { return };
    let frags = fragments();
    let ls = lights(17);
    let k = m::kernels::shade.with((ls.clone(),));
    assert_eq!(k.slices().0, ls);
    assert!(!k.storage_cache().unwrap().is_kept());
    let first = ctx.eval(&k, &frags).unwrap();
    let cache = k.storage_cache().unwrap();
    assert!(cache.is_kept());
    assert_eq!(cache.uploads(), 1);
    // The kept buffers give the same results, through the kernel and a
    // clone of it, and to a batch of another size.
    let twin = k.clone();
    assert!(twin.storage_cache().unwrap().is_kept());
    assert_eq!(ctx.eval(&twin, &frags).unwrap(), first);
    assert_eq!(ctx.eval(&k, &frags[..5]).unwrap(), first[..5].to_vec());
    // Other slices are another `WithSlices`, with buffers of their own.
    let other = m::kernels::shade.with((lights(3),));
    let r = parity::check(&ctx, &other, &frags).unwrap();
    r.assert_within_bounds();
    assert_eq!(r.bounded, frags.len(), "{r}");
    assert_eq!(ctx.eval(&k, &frags).unwrap(), first);
    // Four evaluations on this context (one through the clone), and a
    // benchmark of the kernel: one upload.
    ctx.time_kernel(&k, &frags, 1, true, 1).unwrap();
    assert_eq!(cache.uploads(), 1);
    assert_eq!(other.storage_cache().unwrap().uploads(), 1);
    // Another context uploads its own copy and evaluates the same; one
    // context is kept at a time, so going back uploads again.
    let ctx2 = gpu().expect("the first context had an adapter");
    assert_eq!(ctx2.eval(&k, &frags).unwrap(), first);
    assert_eq!(cache.uploads(), 2);
    assert_eq!(ctx2.eval(&k, &frags).unwrap(), first);
    assert_eq!(cache.uploads(), 2);
    assert_eq!(ctx.eval(&k, &frags).unwrap(), first);
    assert_eq!(cache.uploads(), 3);
}

#[test]
fn a_render_shades_every_light_of_a_runtime_sized_buffer() {
    use lighting_core::scene::{self, presets, GBuffer, Shading};
    let s = presets::default_scene();
    let (w, h) = (48, 36);
    let g = GBuffer::of(&s, w, h).expect("a G-buffer of this size");
    let ls: Vec<m::Light> = lights(40)
        .into_iter()
        .map(|l| m::Light {
            intensity: l.intensity.min(60.0),
            ..l
        })
        .collect();
    let shading =
        Shading::of_model_slices(m::kernels::surface, (ls.clone(),), s.camera.eye).unwrap();
    // Only what `surface` needs: its binding, not the other slices'.
    assert!(shading
        .wgsl
        .contains("var<storage, read> lights: array<Light>"));
    assert!(!shading.wgsl.contains("weights") && !shading.wgsl.contains("points"));
    scene::validate_wgsl(&shading.wgsl).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    let centre = (h / 2 * w + w / 2) as usize;
    let t = g.texels[centre].unwrap();
    assert_eq!(
        cpu.cpu[centre],
        m::surface(&ls, t.position, t.normal, t.albedo, s.camera.eye)
    );
    let Some(ctx) = gpu() else { return };
    let image = scene::render_gpu(&ctx, &shading, &g).unwrap();
    let c = scene::compare(&g, &image, &cpu);
    assert!(c.complete(), "{c:?}");
    assert!(c.bounded_pixels > c.pixels / 2, "{c:?}");
    println!(
        "40 lights: {} pixels, {} bounded, gpu-cpu max {:.2} ULP",
        c.pixels,
        c.bounded_pixels,
        c.gpu_cpu.max()
    );
    assert!(
        image.linear.iter().any(|p| p.max_element() > 0.05),
        "the image is lit"
    );
    // The same shader with fewer lights: another buffer, another image.
    let fewer =
        Shading::of_model_slices(m::kernels::surface, (ls[..3].to_vec(),), s.camera.eye).unwrap();
    assert_eq!(fewer.wgsl, shading.wgsl);
    let image3 = scene::render_gpu(&ctx, &fewer, &g).unwrap();
    assert_ne!(image3.linear, image.linear);
    let c = scene::compare(&g, &image3, &scene::render_cpu(&fewer, &g, &|_| {}));
    assert!(c.complete(), "{c:?}");
    // No lights: a typed error, before any GPU work.
    let e = Shading::of_model_slices(m::kernels::surface, (Vec::new(),), s.camera.eye).err();
    assert!(e.is_some_and(|e| e.to_string().contains("empty slice")));
}

/// Four slices beside the kernel's two buffers: six storage buffers in the
/// compute stage, which the device offers (the adapter's limits, not
/// WebGPU's downlevel four).
#[test]
fn four_slices_evaluate_beside_the_kernels_own_buffers() {
    use lighting_tests::wide_slices as w;
    let Some(ctx) = gpu() else { return };
    let slice = |n: usize, k: f32| (0..n).map(|i| k + 0.125 * i as f32).collect::<Vec<f32>>();
    let (a, b, c, d) = (slice(3, 1.0), slice(5, -2.0), slice(1, 0.5), slice(9, 4.0));
    let k = w::kernels::four.with((a.clone(), b.clone(), c.clone(), d.clone()));
    let xs: Vec<(f32,)> = (0..40).map(|i| (i as f32 * 0.25 - 3.0,)).collect();
    let g = ctx.eval(&k, &xs).expect("four slices fit the device");
    assert_eq!(g.len(), xs.len());
    assert_eq!(g[12], w::four(&a, &b, &c, &d, xs[12].0));
    let r = parity::check(&ctx, &k, &xs).unwrap();
    r.assert_within_bounds();
    assert!(r.bounded > 0, "{r}");
}

/// A render whose shading reads two slices: five storage buffers in the
/// fragment stage (G-buffer, lights, codes, and the two).
#[test]
fn a_render_reads_two_slices() {
    use lighting_core::scene::{self, presets, GBuffer, Shading};
    use lighting_tests::wide_slices as w;
    let s = presets::default_scene();
    let g = GBuffer::of(&s, 40, 30).expect("a G-buffer of this size");
    let gains = vec![3.0, 1.5, 6.0];
    let points = vec![
        Vec3::new(0.0, 3.0, 0.0),
        Vec3::new(2.0, 1.0, 1.0),
        Vec3::new(-2.0, 2.0, -1.0),
    ];
    let shading =
        Shading::of_model_slices(w::kernels::surface, (gains, points), s.camera.eye).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    let Some(ctx) = gpu() else { return };
    let image = scene::render_gpu(&ctx, &shading, &g).expect("two slices fit the device");
    let c = scene::compare(&g, &image, &cpu);
    assert!(c.complete(), "{c:?}");
    assert!(c.bounded_pixels > c.pixels / 2, "{c:?}");
    assert!(image.linear.iter().any(|p| p.max_element() > 0.05));
}
