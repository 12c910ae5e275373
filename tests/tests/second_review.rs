//! Regression tests of the second adversarial review: layouts on every path
//! out of the library, compose's bindings, lost devices, sizes, names and
//! public fields. Each case failed (or could fail silently) before its fix.

use lighting_core::buffers::{self, ArrayError, BindingKind};
use lighting_core::glam::Vec3;
use lighting_core::gpu::{test_context, GpuContext, GpuError};
use lighting_core::scene::{self, presets, GBuffer, RenderError, Shading};
use lighting_core::{compose, compose_with_names, layouts, light, light_model, ComposeError};

fn gpu() -> Option<GpuContext> {
    test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

#[light_model]
mod m1 {
    pub fn shade(weights: &[f32], x: f32) -> f32 {
        let mut s = 0.0;
        for &w in weights {
            s += w * x;
        }
        s
    }
}

#[light_model]
mod m2 {
    pub fn other(weights: &[f32], x: f32) -> f32 {
        let mut s = 0.0;
        for &w in weights {
            s += w + x;
        }
        s
    }
}

/// The WGSL text of function `name` in `wgsl` (to its closing brace).
fn fn_text<'a>(wgsl: &'a str, name: &str) -> &'a str {
    let at = wgsl
        .find(&format!("fn {name}("))
        .unwrap_or_else(|| panic!("no fn {name} in {wgsl}"));
    let end = wgsl[at..].find("\n}").map_or(wgsl.len(), |e| at + e);
    &wgsl[at..end]
}

#[test]
fn two_models_slices_of_one_name_and_number_stay_two_buffers() {
    assert_eq!(
        (m1::shade(&[1.0, 2.0], 2.0), m2::other(&[1.0], 2.0)),
        (6.0, 3.0)
    );
    let (wgsl, names) =
        compose_with_names(&[(m1::ITEMS, &["shade"][..]), (m2::ITEMS, &["other"][..])]).unwrap();
    let slices: Vec<_> = names.iter().filter(|n| n.binding.is_some()).collect();
    assert_eq!(slices.len(), 2, "{names:?}");
    let (a, b) = (slices[0], slices[1]);
    assert_ne!(a.module, b.module);
    assert_ne!(a.binding, b.binding, "{wgsl}");
    assert_ne!(a.composed, b.composed, "{wgsl}");
    // Each function reads its own model's buffer and not the other's.
    let by = |m: &str| {
        slices
            .iter()
            .find(|n| n.module == m)
            .unwrap()
            .composed
            .clone()
    };
    let (w1, w2) = (by("m1"), by("m2"));
    let (shade, other) = (fn_text(&wgsl, "shade"), fn_text(&wgsl, "other"));
    assert!(shade.contains(&w1) && !shade.contains(&w2), "{wgsl}");
    assert!(other.contains(&w2) && !other.contains(&w1), "{wgsl}");
    let module = naga::front::wgsl::parse_str(&wgsl).unwrap();
    let bound: Vec<_> = module
        .global_variables
        .iter()
        .filter_map(|(_, g)| g.binding)
        .collect();
    assert_eq!(bound.len(), 2, "{wgsl}");
    // A model selected twice still has one buffer.
    let (wgsl, _) =
        compose_with_names(&[(m1::ITEMS, &["shade"][..]), (m1::ITEMS, &["shade"][..])]).unwrap();
    assert_eq!(wgsl.matches("var<storage").count(), 1, "{wgsl}");
}

#[light_model]
mod __m {
    pub fn helper(x: f32) -> f32 {
        x * 2.0
    }
}

mod one {
    #[lighting_core::light_model]
    pub mod shading {
        pub fn helper(x: f32) -> f32 {
            x + 1.0
        }
    }
}

mod two {
    #[lighting_core::light_model]
    pub mod shading {
        pub fn helper(x: f32) -> f32 {
            x - 1.0
        }
    }
}

#[light_model]
mod helper_user {
    pub fn helper(x: f32) -> f32 {
        x * 3.0
    }
}

#[test]
fn composed_names_are_valid_wgsl_and_a_shared_module_name_is_explained() {
    assert_eq!(
        (
            __m::helper(1.0),
            helper_user::helper(1.0),
            one::shading::helper(1.0),
            two::shading::helper(1.0)
        ),
        (2.0, 3.0, 2.0, 0.0)
    );
    // `__m_helper` would start with WGSL's reserved `__`.
    let (wgsl, names) = compose_with_names(&[
        (__m::ITEMS, &["helper"][..]),
        (helper_user::ITEMS, &["helper"][..]),
    ])
    .unwrap_or_else(|e| panic!("{e}"));
    let renamed = names.iter().find(|n| n.module == "__m").unwrap();
    assert!(!renamed.composed.starts_with("__"), "{wgsl}");
    assert!(
        wgsl.contains(&format!("fn {}(", renamed.composed)),
        "{wgsl}"
    );
    // Two models both named `shading`: the error says so and how to fix it.
    let e = compose(&[
        (one::shading::ITEMS, &["helper"][..]),
        (two::shading::ITEMS, &["helper"][..]),
    ])
    .unwrap_err();
    assert!(matches!(e, ComposeError::Conflict { .. }), "{e:?}");
    let text = e.to_string();
    assert!(
        text.contains("both named `shading`") && text.contains("another name"),
        "{text}"
    );
}

#[test]
fn compose_and_bindings_keep_the_twins_layouts() {
    // Every struct of the model, composed beside another model's, is laid
    // out as the model declares it, and an array of each has its twin's
    // stride.
    let structs = ["PointLight", "SpotLight", "DirectionalLight", "Material"];
    let wgsl = compose(&[(light::ITEMS, &structs[..]), (m1::ITEMS, &["shade"][..])]).unwrap();
    let arrays: String = structs
        .iter()
        .enumerate()
        .map(|(k, s)| format!("@group(0) @binding({k}) var<storage, read> a{k}: array<{s}>;\n"))
        .collect();
    let module = naga::front::wgsl::parse_str(&format!("{wgsl}\n{arrays}")).unwrap();
    layouts::check_items(&module, light::ITEMS).unwrap();
    // The declaration a `Binding` writes reads the twins' bytes at their
    // stride.
    let m = light::Material {
        specular_intensity: 0.5,
        shininess: 32.0,
    };
    let b = buffers::Binding::of_array(
        &[m; 3],
        "materials",
        0,
        0,
        BindingKind::Storage,
        lighting_core::wgpu::ShaderStages::FRAGMENT,
    )
    .unwrap();
    let text = format!(
        "{}\n{}",
        lighting_core::select(light::ITEMS, &["Material"]).unwrap(),
        b.wgsl
    );
    let module = naga::front::wgsl::parse_str(&text).unwrap();
    layouts::check_items(&module, light::ITEMS).unwrap();
    assert_eq!(
        std::mem::size_of::<<light::Material as lighting_core::GpuStruct>::Gpu>(),
        16
    );
    // A struct of the same name laid out otherwise is found.
    let moved = text.replace("    shininess: f32,", "    @align(8) shininess: f32,");
    let module = naga::front::wgsl::parse_str(&moved).unwrap();
    let e = layouts::check_items(&module, light::ITEMS).unwrap_err();
    assert!(
        e.place.contains("Material") && e.place.contains("shininess"),
        "{e}"
    );
}

#[test]
fn predeclared_type_and_function_names_are_refused_as_binding_and_type_names() {
    let m = light::Material {
        specular_intensity: 0.5,
        shininess: 32.0,
    };
    let of = |name: &str| {
        buffers::Binding::of_array(
            &[m; 2],
            name,
            0,
            0,
            BindingKind::Storage,
            lighting_core::wgpu::ShaderStages::FRAGMENT,
        )
    };
    for bad in ["f32", "vec4f", "u32", "sin", "array", "mat3x3f", "bool"] {
        assert!(
            matches!(of(bad), Err(ArrayError::InvalidName { .. })),
            "binding named {bad}"
        );
        let b = of("materials").unwrap();
        assert!(
            matches!(
                b.with_type_name::<light::Material>(bad),
                Err(ArrayError::InvalidName { .. })
            ),
            "type named {bad}"
        );
    }
    // Names nothing predeclares stay accepted.
    for good in ["materials", "f32s", "my_vec4f", "sine"] {
        of(good).unwrap_or_else(|e| panic!("{good}: {e}"));
    }
}

#[test]
fn every_gpu_entry_point_reports_a_destroyed_device() {
    let Some(ctx) = gpu() else { return };
    let s = presets::default_scene();
    let shading = Shading::of_scene(&s).unwrap();
    let g = GBuffer::of(&s, 8, 6).unwrap();
    scene::render_gpu(&ctx, &shading, &g).unwrap();
    let frame = scene::GpuFrame::new(&ctx, &shading, &g).unwrap();
    ctx.destroy();
    let lost = |r: Result<(), RenderError>| {
        assert!(
            matches!(r, Err(RenderError::Gpu(GpuError::DeviceLost(_)))),
            "{r:?}"
        )
    };
    lost(scene::render_gpu(&ctx, &shading, &g).map(|_| ()));
    lost(scene::GpuFrame::new(&ctx, &shading, &g).map(|_| ()));
    lost(frame.draw().map(|_| ()));
    lost(frame.read().map(|_| ()));
    assert!(matches!(
        ctx.eval(light::kernels::attenuation, &[(1.0, 1.0, 0.0, 0.0)]),
        Err(GpuError::DeviceLost(_))
    ));
}

#[test]
fn an_app_that_destroys_its_own_device_gets_device_lost() {
    let Some(probe) = gpu() else { return };
    drop(probe);
    use lighting_core::wgpu;
    let instance = wgpu::Instance::default();
    let adapter =
        lighting_core::gpu::block_on(instance.request_adapter(&Default::default())).unwrap();
    let (device, queue) =
        lighting_core::gpu::block_on(adapter.request_device(&Default::default())).unwrap();
    let ctx = GpuContext::from_wgpu(&adapter, device.clone(), queue).unwrap();
    assert_eq!(
        ctx.eval(light::kernels::attenuation, &[(0.0, 1.0, 0.0, 0.0)])
            .unwrap(),
        vec![1.0]
    );
    device.destroy();
    let r = ctx.eval(light::kernels::attenuation, &[(0.0, 1.0, 0.0, 0.0)]);
    assert!(matches!(r, Err(GpuError::DeviceLost(_))), "{r:?}");
    let s = presets::default_scene();
    let shading = Shading::of_scene(&s).unwrap();
    let g = GBuffer::of(&s, 8, 6).unwrap();
    let r = scene::render_gpu(&ctx, &shading, &g);
    assert!(
        matches!(r, Err(RenderError::Gpu(GpuError::DeviceLost(_)))),
        "{r:?}"
    );
}

#[test]
fn frames_the_device_cannot_hold_are_errors_before_anything_is_allocated() {
    let s = presets::default_scene();
    let Some(ctx) = gpu() else { return };
    // The documented maximum: refused from the device's limits, where
    // casting it would take 10.7 GB.
    let max = GBuffer::max_pixels_on(&ctx);
    if max < 16384 * 16384 {
        let e = GBuffer::for_device(&ctx, &s, 16384, 16384).unwrap_err();
        assert!(e.to_string().contains(&max.to_string()), "{e}");
    }
    // A frame within every side but over the pixels: the error says
    // pixels, not sides; a long thin frame within both renders.
    let side = ctx.device().limits().max_texture_dimension_2d;
    let shading = Shading::of_scene(&s).unwrap();
    let wide = (max / 100).min(u64::from(side)) as u32;
    if u64::from(wide) * 100 <= max {
        let g = GBuffer::for_device(&ctx, &s, wide.min(3000), 100).unwrap();
        let image = scene::render_gpu(&ctx, &shading, &g).unwrap();
        assert_eq!(image.width, wide.min(3000));
    }
    let over = (max as f64).sqrt() as u32 + 2;
    if over <= side {
        let g_err = GBuffer::for_device(&ctx, &s, over, over).unwrap_err();
        assert!(g_err.to_string().contains("pixels"), "{g_err}");
        // Built without the device check, the render says pixels too.
        let g = GBuffer::of(&s, over, over).unwrap();
        match scene::render_gpu(&ctx, &shading, &g) {
            Err(RenderError::Pixels { max_pixels, .. }) => assert_eq!(max_pixels, max),
            other => panic!("{:?}", other.map(|i| i.width)),
        }
    }
}

#[light_model]
mod lamps {
    use lighting_core::glam::Vec3;
    pub fn shade(lights: &[Vec3], position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) -> Vec3 {
        let mut c = Vec3::ZERO;
        for &l in lights {
            c += albedo * normal.dot((l - position).normalize()).max(0.0);
        }
        c + (eye - position) * 0.0
    }
}

#[test]
fn a_slice_over_the_binding_size_is_the_size_error_before_wgpu() {
    let Some(ctx) = gpu() else { return };
    let s = presets::default_scene();
    let max = ctx.device().limits().max_storage_buffer_binding_size as usize;
    // One Vec3 (16 bytes in storage) more than the binding holds.
    let n = max / 16 + 1;
    let lights = vec![Vec3::new(0.0, 4.0, 0.0); n];
    let shading = Shading::of_model_slices(lamps::kernels::shade, (lights,), s.camera.eye).unwrap();
    let g = GBuffer::of(&s, 4, 4).unwrap();
    match scene::render_gpu(&ctx, &shading, &g) {
        Err(RenderError::Gpu(GpuError::SliceTooLarge {
            bytes, max_bytes, ..
        })) => {
            assert!(bytes > max_bytes);
            assert_eq!(max_bytes, max as u64);
        }
        other => panic!("{:?}", other.map(|i| i.width)),
    }
}

#[test]
fn scenes_changed_field_by_field_are_checked_where_they_are_shaded() {
    let mut s = presets::default_scene();
    if let Some(l) = s.lights.iter_mut().find_map(|l| match &mut l.kind {
        scene::LightKind::Point { position, .. } | scene::LightKind::Spot { position, .. } => {
            Some(position)
        }
        _ => None,
    }) {
        *l = Vec3::NAN;
    }
    assert!(Shading::of_scene(&s).is_err());
    assert!(Shading::of_scene_unrolled(&s).is_err());
    assert!(Shading::general(&s).is_err());
    let mut s = presets::default_scene();
    s.material.shininess = f32::NAN;
    let e = Shading::of_scene(&s).err().unwrap();
    assert!(e.to_string().contains("shininess"), "{e}");
    assert!(GBuffer::of(&s, 4, 4).is_err());
}

#[test]
fn a_comparison_without_one_finite_pixel_is_not_complete() {
    let s = presets::default_scene();
    let g = GBuffer::of(&s, 8, 6).unwrap();
    let shading = Shading::of_scene(&s).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    let mut gpu = scene::Image {
        width: g.width,
        height: g.height,
        linear: vec![Vec3::NAN; (g.width * g.height) as usize],
        srgb: vec![[0; 4]; (g.width * g.height) as usize],
        frame_ms: 0.0,
    };
    let c = scene::compare(&g, &gpu, &cpu);
    assert!(c.pixels > 0);
    assert!(!c.complete(), "{c:?}");
    // The CPU's own image against itself is complete.
    gpu.linear = cpu.cpu.clone();
    assert!(scene::compare(&g, &gpu, &cpu).non_finite[0] == 0);
}

mod first {
    #[lighting_core::light_model]
    pub mod m {
        pub fn f(xs: &[f32], x: f32) -> f32 {
            let mut s = 0.0;
            for &v in xs {
                s += v * x;
            }
            s
        }
    }
}

mod second {
    #[lighting_core::light_model]
    pub mod m {
        pub fn g(xs: &[f32], x: f32) -> f32 {
            let mut s = 0.0;
            for &v in xs {
                s += v + x;
            }
            s
        }
    }
}

#[test]
fn two_models_of_one_module_name_keep_their_slices_apart() {
    assert_eq!(
        (first::m::f(&[1.0], 2.0), second::m::g(&[1.0], 2.0)),
        (2.0, 3.0)
    );
    let (wgsl, names) = compose_with_names(&[
        (first::m::ITEMS, &["f"][..]),
        (second::m::ITEMS, &["g"][..]),
    ])
    .unwrap_or_else(|e| panic!("{e}"));
    let slices: Vec<_> = names.iter().filter(|n| n.binding.is_some()).collect();
    assert_eq!(slices.len(), 2, "{names:?}");
    assert_ne!(slices[0].binding, slices[1].binding, "{wgsl}");
    assert_ne!(slices[0].composed, slices[1].composed, "{wgsl}");
    assert_eq!(wgsl.matches("var<storage").count(), 2, "{wgsl}");
    // Each function measures its own buffer (whole names: one is a prefix
    // of the other).
    let (f, g) = (fn_text(&wgsl, "f"), fn_text(&wgsl, "g"));
    let of = |n: &str| format!("arrayLength(&{n})");
    assert!(
        f.contains(&of(&slices[0].composed)) && !f.contains(&of(&slices[1].composed)),
        "{wgsl}"
    );
    assert!(
        g.contains(&of(&slices[1].composed)) && !g.contains(&of(&slices[0].composed)),
        "{wgsl}"
    );
}
