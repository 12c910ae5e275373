//! Batches larger than one dispatch are split to fit the device limits, and
//! give exactly what one dispatch gives; an argument tuple wider than a
//! storage binding is a typed error, not a panic or a wgpu validation abort.

use lighting_core::glam::Vec3;
use lighting_core::gpu::{test_context, test_context_with, GpuError, GpuOptions};
use lighting_core::light::{self, Material, PointLight, SpotLight};
use lighting_core::{ogre, parity};

fn args(n: usize) -> Vec<(f32, f32, f32, f32)> {
    (0..n)
        .map(|i| (i as f32 * 0.37, 1.0, 0.09 + i as f32 * 1e-4, 0.032))
        .collect()
}

#[test]
fn a_batch_split_over_many_dispatches_equals_one_dispatch() {
    let Some(wide) = test_context().expect("GPU required") else {
        return;
    };
    // 256-byte bindings hold 64 words: 16 tuples of 4 words per dispatch.
    let Some(narrow) = test_context_with(GpuOptions {
        max_storage_binding_bytes: Some(256),
        ..GpuOptions::default()
    })
    .expect("GPU required") else {
        return;
    };
    assert_eq!(narrow.max_storage_binding_bytes(), 256);
    let k = light::kernels::attenuation;
    assert_eq!(narrow.max_items_per_dispatch(k), 16);
    let a = args(1000); // 63 dispatches on `narrow`, the last one partial
    let one = wide.eval(k, &a).expect("one dispatch");
    let many = narrow.eval(k, &a).expect("many dispatches");
    assert_eq!(one.len(), a.len());
    let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&one), bits(&many));
    // Each result belongs to its own input (no chunk shifted or repeated):
    // within the derived bounds of the CPU value, item by item.
    parity::check(&narrow, k, &a)
        .expect("parity")
        .assert_within_bounds();
}

#[test]
fn the_workgroup_limit_splits_batches_too() {
    let Some(ctx) = test_context_with(GpuOptions {
        max_workgroups_per_dimension: Some(2),
        ..GpuOptions::default()
    })
    .expect("GPU required") else {
        return;
    };
    let k = light::kernels::attenuation;
    // Two workgroups of 64 invocations per dispatch.
    assert_eq!(ctx.max_items_per_dispatch(k), 128);
    let a = args(300);
    let got = ctx.eval(k, &a).expect("eval");
    assert_eq!(got.len(), a.len());
    parity::check(&ctx, k, &a)
        .expect("parity")
        .assert_within_bounds();
}

#[test]
fn an_argument_tuple_wider_than_a_binding_is_a_typed_error() {
    let Some(ctx) = test_context_with(GpuOptions {
        max_storage_binding_bytes: Some(64), // 16 words
        ..GpuOptions::default()
    })
    .expect("GPU required") else {
        return;
    };
    let k = light::kernels::spot_light; // a SpotLight alone is wider than 16 words
    assert!(k.words_in > 16, "{} words", k.words_in);
    assert_eq!(ctx.max_items_per_dispatch(k), 0);
    let p =
        PointLight::new(Vec3::ONE, 0.1, Vec3::Y, 1.0, ogre::RANGE_50.attenuation).expect("point");
    let s = SpotLight::new(p, Vec3::NEG_Y, 30.0).expect("spot");
    let m = Material::new(1.0, 32.0).expect("material");
    let v = Vec3::ZERO;
    match ctx.eval(k, &[(s, m, v, Vec3::Y, v)]) {
        Err(e @ GpuError::BatchTooLarge { .. }) => {
            let msg = e.to_string();
            assert!(msg.contains("spot_light"), "{msg}");
            assert!(msg.contains("16 words"), "{msg}");
        }
        other => panic!("expected BatchTooLarge, got {other:?}"),
    }
}

#[test]
fn input_words_that_do_not_match_the_items_are_a_typed_error() {
    let Some(ctx) = test_context().expect("GPU required") else {
        return;
    };
    let k = &light::kernels::attenuation;
    match ctx.run_words(
        "attenuation",
        // `run_words` takes a shader of its own (a static text).
        Box::leak(k.shader().into_boxed_str()),
        k.entry,
        &[0; 7],
        2,
        k.words_in,
        k.words_out,
    ) {
        Err(GpuError::InputMismatch { expected, got, .. }) => {
            assert_eq!((expected, got), (8, 7));
        }
        other => panic!("expected InputMismatch, got {other:?}"),
    }
}

#[test]
fn a_lost_device_is_a_typed_error_on_every_later_call() {
    let Some(ctx) = test_context().expect("GPU required") else {
        return;
    };
    let k = light::kernels::attenuation;
    assert!(ctx.eval(k, &args(4)).is_ok());
    ctx.destroy();
    for _ in 0..2 {
        match ctx.eval(k, &args(4)) {
            Err(GpuError::DeviceLost(m)) => assert!(!m.is_empty()),
            other => panic!("expected DeviceLost, got {other:?}"),
        }
    }
    let p =
        PointLight::new(Vec3::ONE, 0.1, Vec3::Y, 1.0, ogre::RANGE_50.attenuation).expect("point");
    assert!(matches!(
        ctx.round_trip(&[p; 4]),
        Err(GpuError::DeviceLost(_))
    ));
}
