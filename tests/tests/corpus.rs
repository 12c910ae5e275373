//! The WGSL corpus beyond what the other tests send to the GPU: every
//! sample model's whole WGSL, every function's selection, every struct's
//! round-trip shader, and every preset's three scene shaders. Each is
//! validated by naga here, and written to the corpus folder when
//! `LIGHTING_WGSL_CORPUS` names one (`.ci/run` does, then checks the whole
//! folder with Tint: `tools/webgpu/check.mjs`).

use lighting_core::scene::{presets, validate_wgsl, Shading};
use lighting_core::{corpus, light, select, GpuStruct, Item, ItemKind};
use lighting_tests as t;

/// Every sample model's item table.
fn tables() -> Vec<(&'static str, &'static [Item])> {
    vec![
        ("light", light::ITEMS),
        ("shapes", t::shapes::ITEMS),
        ("subset", t::subset::ITEMS),
        ("semantics", t::semantics::ITEMS),
        ("falloff", t::falloff::ITEMS),
        ("hardening", t::hardening::ITEMS),
        ("own_vec3", t::own_vec3::ITEMS),
        ("long_sum", t::long_sum::ITEMS),
        ("long_arrays", t::long_arrays::ITEMS),
        ("deep_blocks", t::deep_blocks::ITEMS),
        ("user_shading", t::user_shading::ITEMS),
        ("user_lights", t::user_lights::ITEMS),
        ("user_falloffs", t::user_falloffs::ITEMS),
        ("vector_methods", t::vector_methods::ITEMS),
        ("matrices", t::matrices::ITEMS),
        ("many_lights", t::many_lights::ITEMS),
        ("more_lights", t::more_lights::ITEMS),
        ("wide_slices", t::wide_slices::ITEMS),
        ("review_cases", t::review_cases::ITEMS),
        ("bound_review", t::bound_review::ITEMS),
        ("composite_consts", t::composite_consts::ITEMS),
    ]
}

fn naga_valid(what: &str, wgsl: &str) {
    validate_wgsl(wgsl).unwrap_or_else(|e| panic!("{what}: {e}"));
    corpus::record("corpus", wgsl);
}

#[test]
fn every_model_selection_round_trip_and_scene_shader_is_valid_wgsl() {
    let mut texts = 0;
    for (name, items) in tables() {
        let all: Vec<&str> = items
            .iter()
            .filter(|i| i.kind != ItemKind::Helper)
            .map(|i| i.name)
            .collect();
        naga_valid(name, &select(items, &all).unwrap());
        texts += 1;
        for f in items.iter().filter(|i| i.kind == ItemKind::Function) {
            let text = select(items, &[f.name]).unwrap();
            naga_valid(&format!("{name}::{}", f.name), &text);
            texts += 1;
        }
    }
    for (name, shader) in [
        (
            "PointLight",
            <light::PointLight as GpuStruct>::ROUND_TRIP_SHADER,
        ),
        (
            "SpotLight",
            <light::SpotLight as GpuStruct>::ROUND_TRIP_SHADER,
        ),
        (
            "DirectionalLight",
            <light::DirectionalLight as GpuStruct>::ROUND_TRIP_SHADER,
        ),
        (
            "Material",
            <light::Material as GpuStruct>::ROUND_TRIP_SHADER,
        ),
        (
            "Nested",
            <t::shapes::Nested as GpuStruct>::ROUND_TRIP_SHADER,
        ),
        ("Mixed", <t::shapes::Mixed as GpuStruct>::ROUND_TRIP_SHADER),
    ] {
        naga_valid(name, shader);
        texts += 1;
    }
    for preset in presets::NAMES {
        let scene = presets::by_name(preset, 64, 48).unwrap();
        for (kind, shading) in [
            ("specialised", Shading::of_scene(&scene)),
            ("unrolled", Shading::of_scene_unrolled(&scene)),
            ("general", Shading::general(&scene)),
        ] {
            let shading = shading.unwrap_or_else(|e| panic!("{preset} {kind}: {e}"));
            naga_valid(&format!("{preset} {kind}"), &shading.wgsl);
            texts += 1;
        }
    }
    // Every model's whole text, and per function, at least.
    assert!(texts > 3 * presets::NAMES.len() + tables().len(), "{texts}");
}
