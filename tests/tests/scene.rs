//! Scenes rendered on the GPU (a real render pipeline on the adapter
//! present) and on the CPU, against the f64 twin: every preset, the bounds,
//! the stable presets' freedom from lost light, a user's own model, and a
//! typed error for every kind of bad scene.

use lighting_core::glam::Vec3;
use lighting_core::gpu::{test_context, GpuContext, GpuOptions};
use lighting_core::scene::{
    self, presets, Edge, Falloff, GBuffer, Geometry, Light, LightKind, RenderError, Scene,
    SceneError, Shading, Terms,
};
use lighting_core::{Attenuation, LightError, SpotCone};

fn gpu() -> Option<GpuContext> {
    test_context().expect("LIGHTING_REQUIRE_GPU=1 but no GPU adapter")
}

const W: u32 = 64;
const H: u32 = 48;

fn render(ctx: &GpuContext, s: &Scene) -> scene::Comparison {
    let g = GBuffer::of(s, W, H).expect("a G-buffer of this size");
    let shading = Shading::of_scene(s).unwrap();
    scene::validate_wgsl(&shading.wgsl).unwrap();
    let gpu = scene::render_gpu(ctx, &shading, &g).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    scene::compare(&g, &gpu, &cpu)
}

#[test]
fn every_preset_renders_and_every_bounded_pixel_is_within_its_bound() {
    let Some(ctx) = gpu() else { return };
    for name in presets::NAMES {
        let s = presets::by_name(name, W, H).unwrap_or_else(|| panic!("preset {name}"));
        let c = render(&ctx, &s);
        assert_eq!(
            c.pixels,
            (W * H) as usize,
            "{name}: the floor fills the view"
        );
        assert_eq!(c.outside_bound, 0, "{name}: {c:?}");
        assert_eq!(c.missing, 0, "{name}");
        assert_eq!(
            (c.cpu_f64_outside, c.gpu_f64_outside),
            (0, 0),
            "{name}: {c:?}"
        );
        if name == "default" {
            assert!(
                c.bounded_pixels * 10 >= c.pixels * 9,
                "default: only {} of {} pixels bounded: {:?}",
                c.bounded_pixels,
                c.pixels,
                c.unbounded
            );
        }
        if name.ends_with("-stable") {
            assert_eq!(c.non_finite, [0, 0, 0], "{name}");
            assert_eq!(c.black_but_lit, 0, "{name}: light lost where f64 is lit");
        }
    }
}

#[test]
fn the_lecture_spot_at_a_twentieth_of_a_degree_is_ill_conditioned_and_the_stable_one_is_not() {
    let Some(ctx) = gpu() else { return };
    let lecture = render(
        &ctx,
        &presets::by_name("spot-0.05deg-lecture", W, H).unwrap(),
    );
    let stable = render(
        &ctx,
        &presets::by_name("spot-0.05deg-stable", W, H).unwrap(),
    );
    // The stable edge holds every pixel to its bound; the lecture's leaves
    // the pixels of the spot to chance (reported, not bounded).
    assert_eq!(stable.bounded_pixels, stable.pixels, "{stable:?}");
    assert!(lecture.bounded_pixels < lecture.pixels, "{lecture:?}");
    assert!(
        lecture.cpu_f64.max() > 1000.0 * stable.cpu_f64.max().max(1.0),
        "{lecture:?} {stable:?}"
    );
}

#[test]
fn a_shading_changed_after_it_was_made_is_refused_and_wgsl_of_another_model_too() {
    let s = presets::default_scene();
    let g = GBuffer::of(&s, W, H).expect("a G-buffer of this size");
    // Another model's WGSL for a kernel of the same signature: refused
    // before anything is drawn.
    use lighting_tests::{panicking_shading as p, user_shading as u};
    match Shading::of_model(u::WGSL, p::kernels::shade, s.camera.eye) {
        Err(RenderError::Shader(m)) => assert!(m.contains("panicking_shading::shade"), "{m}"),
        Err(e) => panic!("expected a shader error, got {e}"),
        Ok(_) => panic!("expected a shader error, got a shading"),
    }
    let Some(ctx) = gpu() else { return };
    let mut shading = Shading::of_scene(&s).unwrap();
    assert!(scene::render_gpu(&ctx, &shading, &g).is_ok());
    shading.eye += Vec3::X;
    assert_eq!(
        scene::render_gpu(&ctx, &shading, &g).err(),
        Some(RenderError::Changed { field: "eye" })
    );
    shading.eye -= Vec3::X;
    shading.lights[0][0] += 1.0;
    assert_eq!(
        scene::render_gpu(&ctx, &shading, &g).err(),
        Some(RenderError::Changed { field: "lights" })
    );
    // The general shader, as made, draws; with another light's codes or
    // another shader it would shade what the CPU does not.
    let mut general = Shading::general(&s).unwrap();
    assert!(scene::render_gpu(&ctx, &general, &g).is_ok());
    general.codes[0][0] ^= 1;
    assert_eq!(
        scene::render_gpu(&ctx, &general, &g).err(),
        Some(RenderError::Changed { field: "codes" })
    );
    general.codes[0][0] ^= 1;
    general.wgsl.push_str("\n// edited\n");
    assert_eq!(
        scene::render_gpu(&ctx, &general, &g).err(),
        Some(RenderError::Changed { field: "wgsl" })
    );
    // A NaN is the same NaN: not a change.
    use lighting_tests::user_shading as us;
    let nan = Shading::of_model(us::WGSL, us::kernels::shade, Vec3::NAN).unwrap();
    scene::render_gpu(&ctx, &nan, &g).expect("drawn: a NaN eye is not a change");
}

#[test]
fn a_user_model_that_panics_on_a_pixel_is_reported_not_raised() {
    use lighting_tests::panicking_shading as p;
    let s = presets::default_scene();
    let g = GBuffer::of(&s, W, H).expect("a G-buffer of this size");
    let shading = Shading::of_model(p::WGSL, p::kernels::shade, s.camera.eye).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    let first = cpu
        .panicked
        .clone()
        .expect("the table is indexed past its end somewhere");
    assert_eq!(first.pass, "f32");
    assert!(first.message.contains("index out of bounds"), "{first}");
    // The pixel named is one where the function really panics.
    let t = g.texels[(first.y * W + first.x) as usize].expect("a surface pixel");
    assert!((t.position.x.abs() * 2.0) as u32 >= 4, "{t:?}");
    let call = std::panic::catch_unwind(|| p::shade(t.position, t.normal, t.albedo, s.camera.eye));
    assert!(call.is_err());
    assert!(first
        .to_string()
        .contains(&format!("pixel ({}, {})", first.x, first.y)));
    // The images keep their size; nothing is compared.
    assert_eq!(cpu.cpu.len(), g.texels.len());
    assert_eq!(cpu.reference.len(), g.texels.len());
    let Some(ctx) = gpu() else { return };
    let image = scene::render_gpu(&ctx, &shading, &g).unwrap();
    let c = scene::compare(&g, &image, &cpu);
    assert_eq!(c.cpu_panicked, Some(first.to_string()));
    assert!(!c.complete());
    assert_eq!(c.bounded_pixels, 0);
}

#[test]
fn a_user_model_renders_through_the_same_pipeline() {
    use lighting_tests::user_shading as u;
    let s = presets::default_scene();
    let g = GBuffer::of(&s, W, H).expect("a G-buffer of this size");
    let shading = Shading::of_model(u::WGSL, u::kernels::shade, s.camera.eye).unwrap();
    scene::validate_wgsl(&shading.wgsl).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    let centre = (H / 2 * W + W / 2) as usize;
    let t = g.texels[centre].unwrap();
    assert_eq!(
        cpu.cpu[centre],
        u::shade(t.position, t.normal, t.albedo, s.camera.eye)
    );
    let Some(ctx) = gpu() else { return };
    let gpu = scene::render_gpu(&ctx, &shading, &g).unwrap();
    let c = scene::compare(&g, &gpu, &cpu);
    assert!(c.complete(), "{c:?}");
    assert!(c.bounded_pixels > 0, "{c:?}");
    assert!(
        gpu.linear.iter().any(|p| p.max_element() > 0.01),
        "the image is lit"
    );
}

#[test]
fn the_specialised_shader_holds_only_what_the_scene_uses_and_is_the_same_twice() {
    let s = presets::by_name("far-light-stable", W, H).unwrap();
    let a = Shading::of_scene(&s).unwrap().wgsl;
    let b = Shading::of_scene(&s).unwrap().wgsl;
    assert_eq!(a, b);
    let module = scene::validate_wgsl(&a).unwrap();
    let fns: Vec<String> = module
        .functions
        .iter()
        .filter_map(|(_, f)| f.name.clone())
        .collect();
    for absent in [
        "spot_light",
        "smooth_cone",
        "stable_spot_edge",
        "attenuation",
        "point_light",
    ] {
        assert!(!fns.iter().any(|f| f == absent), "{absent} in {fns:?}");
    }
    for present in [
        "attenuation_horner",
        "stable_distance",
        "scene_light",
        "scene_directional",
    ] {
        assert!(
            fns.iter().any(|f| f == present),
            "{present} missing from {fns:?}"
        );
    }
}

fn base() -> Scene {
    presets::default_scene()
}

fn point(position: Vec3, falloff: Falloff) -> Light {
    Light {
        kind: LightKind::Point { position, falloff },
        colour: Vec3::ONE,
        ambient_intensity: 0.1,
        diffuse_intensity: 1.0,
        terms: Terms::ALL,
        geometry: Geometry::Stable,
    }
}

fn build(lights: Vec<Light>) -> Result<Scene, SceneError> {
    let b = base();
    Scene::new("bad", lights, b.material, b.camera, b.objects)
}

#[test]
fn a_specialised_shader_too_large_to_write_is_refused_before_it_is_written() {
    // Neighbours alternate their choices: every light its own group.
    let n = scene::MAX_SHADER_BLOCKS + 1;
    let lights: Vec<Light> = (0..n)
        .map(|i| {
            let mut l = point(
                Vec3::new(i as f32 * 1e-3, 2.0, 0.0),
                Falloff::Linear { range: 5.0 },
            );
            l.terms.specular = i % 2 == 0;
            l
        })
        .collect();
    let s = build(lights).unwrap();
    match Shading::of_scene(&s) {
        Err(RenderError::Scene(SceneError::Other {
            field: "lights",
            problem,
            ..
        })) => {
            assert!(problem.contains(&n.to_string()), "{problem}")
        }
        Err(e) => panic!("expected a scene error, got {e}"),
        Ok(_) => panic!("expected a scene error, got a shading"),
    }
    // The same lights sorted by their choices: two loops.
    let mut sorted = s.clone();
    sorted.lights.sort_by_key(|l| l.terms.specular);
    assert!(Shading::of_scene(&sorted).is_ok());
    // And the general shader holds any number.
    assert!(Shading::general(&s).is_ok());
}

#[test]
fn a_nan_position_names_the_light_and_the_field() {
    let ok = point(Vec3::ONE, Falloff::Linear { range: 5.0 });
    let bad = point(
        Vec3::new(0.0, f32::NAN, 0.0),
        Falloff::Linear { range: 5.0 },
    );
    match build(vec![ok, bad]) {
        Err(SceneError::Light {
            light: 1,
            field: "position",
            error: LightError::NonFinite { .. },
        }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_infinite_colour_is_a_typed_error() {
    let mut l = point(Vec3::ONE, Falloff::Linear { range: 5.0 });
    l.colour = Vec3::new(1.0, f32::INFINITY, 0.0);
    assert!(matches!(
        build(vec![l]),
        Err(SceneError::Light {
            light: 0,
            field: "colour",
            ..
        })
    ));
}

#[test]
fn a_zero_length_direction_is_a_typed_error() {
    let l = Light {
        kind: LightKind::Directional {
            direction: Vec3::ZERO,
        },
        ..point(Vec3::ONE, Falloff::Linear { range: 1.0 })
    };
    match build(vec![l]) {
        Err(SceneError::Light {
            light: 0,
            field: "direction",
            error: LightError::ZeroDirection { .. },
        }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_cutoff_outside_zero_to_ninety_degrees_is_a_typed_error() {
    assert!(matches!(
        SpotCone::from_degrees(0.0),
        Err(LightError::CutoffOutOfRange { .. })
    ));
    assert!(matches!(
        SpotCone::from_degrees(90.5),
        Err(LightError::CutoffOutOfRange { .. })
    ));
    // A cone built by hand with no opening is refused by the scene too.
    let closed = SpotCone {
        cos_cutoff: 1.0,
        one_minus_cos: 0.0,
        scale: f32::INFINITY,
        offset: 0.0,
    };
    let l = Light {
        kind: LightKind::Spot {
            position: Vec3::Y,
            direction: Vec3::NEG_Y,
            falloff: Falloff::Linear { range: 5.0 },
            edge: Edge::StableSoft(closed),
        },
        ..point(Vec3::ONE, Falloff::Linear { range: 1.0 })
    };
    match build(vec![l]) {
        Err(SceneError::Light {
            light: 0,
            field: "edge",
            error: LightError::CutoffOutOfRange { .. },
        }) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_amplifying_attenuation_is_refused_unless_asked_for() {
    let a = Attenuation::new(0.25, 0.1, 0.1).unwrap();
    let l = point(Vec3::ONE, Falloff::Lecture(a));
    match build(vec![l]) {
        Err(SceneError::Amplifying { light: 0, gain }) => assert_eq!(gain, 4.0),
        other => panic!("{other:?}"),
    }
    let b = base();
    assert!(
        Scene::allow_amplifying("ok", vec![l], b.material, b.camera, b.objects.clone()).is_ok()
    );
    // Clamped, it cannot amplify.
    assert!(build(vec![point(Vec3::ONE, Falloff::Clamped(a))]).is_ok());
}

#[test]
fn more_lights_than_the_device_binds_is_a_typed_error_before_any_dispatch() {
    if gpu().is_none() {
        return;
    }
    // 1 KiB storage bindings hold 12 lights of 80 bytes.
    let ctx = GpuContext::with_options(GpuOptions {
        max_storage_binding_bytes: Some(1024),
        ..GpuOptions::default()
    })
    .unwrap();
    let lights: Vec<Light> = (0..13)
        .map(|i| {
            point(
                Vec3::new(i as f32, 2.0, 0.0),
                Falloff::Linear { range: 4.0 },
            )
        })
        .collect();
    let s = build(lights).unwrap();
    let g = GBuffer::of(&s, 8, 8).expect("a G-buffer of this size");
    let shading = Shading::of_scene(&s).unwrap();
    match scene::render_gpu(&ctx, &shading, &g) {
        Err(RenderError::Scene(SceneError::TooManyLights {
            lights: 13,
            max: 12,
        })) => {}
        other => panic!("{other:?}"),
    }
}

#[test]
fn specialised_and_general_shaders_validate_and_render_the_same_images() {
    let Some(ctx) = gpu() else { return };
    for name in presets::NAMES {
        let s = presets::by_name(name, W, H).unwrap();
        let g = GBuffer::of(&s, W, H).expect("a G-buffer of this size");
        let spec = Shading::of_scene(&s).unwrap();
        let general = Shading::general(&s).unwrap();
        scene::validate_wgsl(&spec.wgsl).unwrap();
        scene::validate_wgsl(&general.wgsl).unwrap();
        assert!(general.wgsl.len() > spec.wgsl.len(), "{name}");
        let a = scene::render_gpu(&ctx, &spec, &g).unwrap();
        let b = scene::render_gpu(&ctx, &general, &g).unwrap();
        let unrolled = Shading::of_scene_unrolled(&s).unwrap();
        scene::validate_wgsl(&unrolled.wgsl).unwrap();
        let c = scene::render_gpu(&ctx, &unrolled, &g).unwrap();
        // The same calls in the same order: bit for bit on lavapipe. A GPU
        // driver may contract or reorder each shader differently, so
        // elsewhere each is held to its derived bound of the CPU.
        if ctx.adapter_info().name.contains("llvmpipe") {
            assert_eq!(scene::image_ulps(&a, &b), (0, 0), "{name}");
            assert_eq!(scene::image_ulps(&a, &c), (0, 0), "{name}: unrolled");
        } else {
            let cpu = scene::render_cpu(&spec, &g, &|_| {});
            for img in [&a, &b, &c] {
                let cmp = scene::compare(&g, img, &cpu);
                assert!(cmp.complete(), "{name}: {cmp:?}");
            }
        }
    }
}

#[test]
fn a_point_only_scene_has_no_spot_directional_or_cone_item_and_pipelines_are_cached() {
    let lights = vec![
        point(Vec3::new(1.0, 2.0, 1.0), Falloff::Linear { range: 6.0 }),
        point(Vec3::new(-1.0, 2.0, 0.0), Falloff::Linear { range: 6.0 }),
    ];
    let s = build(lights).unwrap();
    // Written out, both lights are there (a loop covers both otherwise).
    let unrolled = Shading::of_scene_unrolled(&s).unwrap().wgsl;
    assert!(
        unrolled.contains("// light 0:") && unrolled.contains("// light 1:"),
        "{unrolled}"
    );
    let spec = Shading::of_scene(&s).unwrap();
    let general = Shading::general(&s).unwrap();
    assert!(
        spec.wgsl.len() * 2 <= general.wgsl.len(),
        "{} vs {}",
        spec.wgsl.len(),
        general.wgsl.len()
    );
    let module = scene::validate_wgsl(&spec.wgsl).unwrap();
    let fns: Vec<String> = module
        .functions
        .iter()
        .filter_map(|(_, f)| f.name.clone())
        .collect();
    for absent in [
        "scene_directional",
        "hard_cutoff",
        "lecture_spot_edge",
        "stable_spot_edge",
        "smooth_cone",
        "angle_to_fragment",
        "spot_fade",
        "attenuation",
        "attenuation_horner",
        "inverse_square_windowed",
        "gltf_range_attenuation",
        "lecture_distance",
    ] {
        assert!(!fns.iter().any(|f| f == absent), "{absent} in {fns:?}");
        // Through the item table too: the shader holds exactly the selection.
        let item = lighting_core::light::ITEMS
            .iter()
            .find(|i| i.name == absent)
            .unwrap();
        assert!(
            !spec.wgsl.contains(item.wgsl),
            "{absent}'s declaration is in the shader"
        );
    }
    assert!(fns.iter().any(|f| f == "linear_falloff"), "{fns:?}");
    // No branch on a light kind or formula at run time, no light codes read.
    assert!(!spec
        .wgsl
        .lines()
        .any(|l| l.trim_start().starts_with("switch ")));
    assert!(!spec.wgsl.contains("entry_codes"));
    let Some(ctx) = gpu() else { return };
    let g = GBuffer::of(&s, 16, 12).expect("a G-buffer of this size");
    let first = scene::GpuFrame::new(&ctx, &spec, &g).unwrap();
    let again = scene::GpuFrame::new(&ctx, &Shading::of_scene(&s).unwrap(), &g).unwrap();
    // A new context builds it; the same text again reuses it.
    assert!(!first.cached_pipeline);
    assert!(again.cached_pipeline, "the same text reuses its pipeline");
    // The frame keeps its timestamp queries from one draw to the next
    // (where the device has them): each draw maps, reads and unmaps the
    // same read-back buffer.
    let timed = matches!(
        ctx.timing(),
        lighting_core::gpu::GpuTiming::Timestamps { .. }
    );
    assert_eq!(again.__keeps_timestamps(), timed);
    for _ in 0..3 {
        let ms = again.draw().unwrap();
        assert!(ms.is_finite() && ms >= 0.0, "{ms}");
        assert_eq!(again.__keeps_timestamps(), timed);
    }
}

#[test]
fn user_text_and_degenerate_scenes_neither_change_the_shader_nor_panic() {
    // A scene name with WGSL line breaks stays inside its comment.
    let b = base();
    let s = Scene::new(
        "evil\u{2028}fn injected() {}\nalso\u{85}",
        b.lights.clone(),
        b.material,
        b.camera,
        b.objects.clone(),
    )
    .unwrap();
    let wgsl = Shading::of_scene(&s).unwrap().wgsl;
    let module = scene::validate_wgsl(&wgsl).unwrap();
    assert!(!module
        .functions
        .iter()
        .any(|(_, f)| f.name.as_deref() == Some("injected")));
    // A direction whose length overflows f32 cannot be normalised: refused.
    let huge = Light {
        kind: LightKind::Directional {
            direction: Vec3::new(1e20, 1e20, 0.0),
        },
        ..point(Vec3::ONE, Falloff::Linear { range: 1.0 })
    };
    assert!(matches!(
        build(vec![huge]),
        Err(SceneError::Light {
            field: "direction",
            ..
        })
    ));
    // A smooth cone with a NaN scale is refused.
    let nan_cone = Light {
        kind: LightKind::Spot {
            position: Vec3::Y,
            direction: Vec3::NEG_Y,
            falloff: Falloff::Linear { range: 5.0 },
            edge: Edge::SmoothCone(lighting_core::SmoothCone {
                scale: f32::NAN,
                offset: 0.0,
            }),
        },
        ..point(Vec3::ONE, Falloff::Linear { range: 1.0 })
    };
    assert!(matches!(
        build(vec![nan_cone]),
        Err(SceneError::Light { field: "edge", .. })
    ));
    // No lights, no pixels: no panic, and a dark image.
    let dark = build(vec![]).unwrap();
    let shading = Shading::of_scene(&dark).unwrap();
    let empty = GBuffer::of(&dark, 0, 4).expect("a G-buffer of this size");
    assert!(scene::render_cpu(&shading, &empty, &|_| {}).cpu.is_empty());
    let Some(ctx) = gpu() else { return };
    let g = GBuffer::of(&dark, 8, 6).expect("a G-buffer of this size");
    let image = scene::render_gpu(&ctx, &shading, &g).unwrap();
    assert!(image.linear.iter().all(|p| *p == Vec3::ZERO));
}

/// Frames wider than WebGPU's downlevel 2048 texels render where the
/// adapter offers them (the context asks for the adapter's limits), and a
/// frame past any texture is a typed error before anything is cast.
#[test]
fn a_frame_wider_than_the_downlevel_limit_renders() {
    let s = presets::default_scene();
    let g = GBuffer::of(&s, 2100, 3).expect("a G-buffer of this size");
    let shading = Shading::of_scene(&s).unwrap();
    let Some(ctx) = gpu() else { return };
    let max = ctx.device().limits().max_texture_dimension_2d;
    let image = scene::render_gpu(&ctx, &shading, &g);
    if max >= 2100 {
        let image = image.expect("the adapter's texture limit holds 2100 texels");
        let cpu = scene::render_cpu(&shading, &g, &|_| {});
        assert!(scene::compare(&g, &image, &cpu).complete());
    } else {
        assert!(matches!(image, Err(RenderError::Size { .. })));
    }
    let e = GBuffer::of(&s, 70_000, 70_000).unwrap_err();
    assert!(e.to_string().contains("70000 × 70000"), "{e}");
}

/// A user's shading function may be named like a local of the fragment
/// entry (`eye`): the entry's own locals are prefixed. A model that takes
/// a name the scene shader keeps is a typed error naming it.
#[test]
fn a_models_names_never_meet_the_scene_shaders_own() {
    use lighting_tests::{named_like_entries as e, named_like_locals as l};
    let s = presets::default_scene();
    let shading = Shading::of_model(l::WGSL, l::kernels::eye, s.camera.eye).unwrap();
    scene::validate_wgsl(&shading.wgsl).unwrap();
    let g = GBuffer::of(&s, 24, 18).expect("a G-buffer of this size");
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    if let Some(ctx) = gpu() {
        let image = scene::render_gpu(&ctx, &shading, &g).unwrap();
        assert!(scene::compare(&g, &image, &cpu).complete());
    }
    let err = Shading::of_model(e::WGSL, e::kernels::entry_fs, s.camera.eye).err();
    let err = err.expect("a reserved name is an error").to_string();
    assert!(
        err.contains("`entry_fs`") && err.contains("entry_"),
        "{err}"
    );
}

#[test]
fn a_wait_limit_covers_building_a_scene_render_pipeline() {
    let Some(mut ctx) = gpu() else { return };
    let s = presets::by_name(presets::NAMES[0], W, H).unwrap();
    let g = GBuffer::of(&s, W, H).expect("a G-buffer of this size");
    let shading = Shading::of_scene(&s).unwrap();
    // The render pipeline is not built yet: a microsecond is far less than
    // its build (a shader module parsed and validated, a pipeline created).
    let limit = std::time::Duration::from_micros(1);
    ctx.set_wait_timeout(Some(limit));
    // Each build on a thread of its own first waits a second, so the call
    // returns while its build is under way, however loaded the machine.
    ctx.__delay_builds(std::time::Duration::from_secs(1));
    match scene::render_gpu(&ctx, &shading, &g) {
        Err(RenderError::Gpu(lighting_core::gpu::GpuError::Timeout { waited })) => {
            assert_eq!(waited, limit)
        }
        other => panic!("expected a timeout, got {other:?}"),
    }
    // The call returned while the build was still under way; the build
    // goes on and caches its pipeline.
    assert_eq!(ctx.cached_render_pipelines(), 0);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(300);
    while ctx.cached_render_pipelines() == 0 && std::time::Instant::now() < deadline {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    assert_eq!(ctx.cached_render_pipelines(), 1);
    // Without the limit the frame renders as it does on any context.
    ctx.set_wait_timeout(None);
    let gpu = scene::render_gpu(&ctx, &shading, &g).unwrap();
    let fresh = gpu_ctx_render(&shading, &g);
    assert_eq!(gpu.linear, fresh.linear);
}

/// `shading` rendered on a context of its own, without a limit.
fn gpu_ctx_render(shading: &Shading<'_>, g: &GBuffer) -> scene::Image {
    let ctx = gpu().expect("a GPU: the caller had one");
    scene::render_gpu(&ctx, shading, g).unwrap()
}

/// Four point lights with the same choices, then two spot lights with the
/// same choices, then one point light: the specialised shader loops over
/// each run of equal choices.
fn runs_scene() -> Scene {
    let spot = |x: f32| Light {
        kind: LightKind::Spot {
            position: Vec3::new(x, 4.0, 0.5),
            direction: Vec3::new(-0.2 * x, -1.0, -0.1).normalize(),
            falloff: Falloff::Linear { range: 9.0 },
            edge: Edge::StableSoft(SpotCone::from_degrees(25.0).unwrap()),
        },
        colour: Vec3::new(1.0, 0.8, 0.6),
        ambient_intensity: 0.05,
        diffuse_intensity: 1.0,
        terms: Terms::ALL,
        geometry: Geometry::Stable,
    };
    let mut lights: Vec<Light> = (0..4)
        .map(|i| {
            point(
                Vec3::new(-3.0 + 2.0 * i as f32, 2.0, 1.0),
                Falloff::Linear { range: 6.0 },
            )
        })
        .collect();
    lights.push(spot(-1.5));
    lights.push(spot(1.5));
    lights.push(point(
        Vec3::new(0.0, 3.0, -2.0),
        Falloff::Linear { range: 8.0 },
    ));
    build(lights).unwrap()
}

#[test]
fn runs_of_lights_with_equal_choices_render_in_loops_as_the_general_shader_does() {
    let s = runs_scene();
    let spec = Shading::of_scene(&s).unwrap();
    let unrolled = Shading::of_scene_unrolled(&s).unwrap();
    // The specialised shader has loops (over the four points and the two
    // spots) where the unrolled one writes each light out.
    let loops = spec.wgsl.matches("for (").count();
    assert!(loops >= 2, "{}", spec.wgsl);
    assert!(unrolled.wgsl.contains("// light 6:"), "{}", unrolled.wgsl);
    let Some(ctx) = gpu() else { return };
    let g = GBuffer::of(&s, W, H).expect("a G-buffer of this size");
    let general = Shading::general(&s).unwrap();
    let a = scene::render_gpu(&ctx, &spec, &g).unwrap();
    let b = scene::render_gpu(&ctx, &general, &g).unwrap();
    let c = scene::render_gpu(&ctx, &unrolled, &g).unwrap();
    // Each within its derived bound of the CPU, which renders every light
    // through the same functions, and every pixel compared.
    let cpu = scene::render_cpu(&spec, &g, &|_| {});
    for (what, img) in [("loops", &a), ("general", &b), ("unrolled", &c)] {
        let cmp = scene::compare(&g, img, &cpu);
        assert!(cmp.complete(), "{what}: {cmp:?}");
        assert!(cmp.bounded_pixels * 2 >= cmp.pixels, "{what}: {cmp:?}");
        assert!(cmp.bounded_pixels > 0, "{what}");
    }
    // The same calls in the same order: on lavapipe bit for bit (a GPU
    // driver may contract or reorder each shader differently; the bounds
    // above hold everywhere).
    if ctx.adapter_info().name.contains("llvmpipe") {
        assert_eq!(scene::image_ulps(&a, &b), (0, 0));
        assert_eq!(scene::image_ulps(&a, &c), (0, 0));
    }
    // A light left out of a loop would darken the image: the loops' image
    // is brighter than the scene without its spots.
    let fewer = build(s.lights[..4].to_vec()).unwrap();
    let d = scene::render_gpu(&ctx, &Shading::of_scene(&fewer).unwrap(), &g).unwrap();
    let sum = |i: &scene::Image| i.linear.iter().map(|v| v.x + v.y + v.z).sum::<f32>();
    assert!(sum(&a) > sum(&d));
}

#[test]
fn a_comparison_counts_the_pixels_an_image_lacks_and_image_ulps_the_extra_ones() {
    let Some(ctx) = gpu() else { return };
    let s = presets::default_scene();
    let g = GBuffer::of(&s, 16, 12).expect("a G-buffer of this size");
    let shading = Shading::of_scene(&s).unwrap();
    let full = scene::render_gpu(&ctx, &shading, &g).unwrap();
    let cpu = scene::render_cpu(&shading, &g, &|_| {});
    assert!(scene::compare(&g, &full, &cpu).complete());
    let mut short = full.clone();
    short.linear.truncate(100);
    short.srgb.truncate(100);
    let c = scene::compare(&g, &short, &cpu);
    let surface_beyond = g.texels[100..].iter().filter(|t| t.is_some()).count();
    assert!(surface_beyond > 0);
    assert_eq!(c.missing, surface_beyond);
    assert!(!c.complete());
    assert_eq!(scene::image_ulps(&full, &short), (0, 16 * 12 - 100));
}

#[test]
fn cameras_without_a_basis_in_f32_are_refused_by_the_scene_and_the_g_buffer() {
    let b = base();
    let mut tiny_up = b.camera;
    tiny_up.eye = Vec3::ZERO;
    tiny_up.target = Vec3::new(0.0, 0.0, -1e6);
    tiny_up.up = Vec3::new(1e-24, 0.0, 0.0);
    let mut huge = b.camera;
    huge.eye = Vec3::new(-2e38, 0.0, 0.0);
    huge.target = Vec3::new(2e38, 0.0, 0.0);
    huge.up = Vec3::Y;
    for cam in [tiny_up, huge] {
        match Scene::new("cam", b.lights.clone(), b.material, cam, b.objects.clone()) {
            Err(SceneError::Other { part, field, .. }) => {
                assert_eq!((part.as_str(), field), ("camera", "up"))
            }
            other => panic!("{cam:?}: {other:?}"),
        }
        // Built field by field, the G-buffer refuses it too.
        let mut s = b.clone();
        s.camera = cam;
        assert!(GBuffer::of(&s, 4, 4).is_err(), "{cam:?}");
    }
    assert!(GBuffer::of(&b, lighting_core::scene::MAX_SIDE + 1, 1).is_err());
}
