//! Several light models in one shader: shared names resolve predictably,
//! identical helpers are emitted once, and a real conflict is a typed error.

use lighting_core::{compose, compose_with_names, light, ComposeError};
use lighting_tests::{conflict_a, conflict_b, semantics, user_lights};

#[test]
fn lighting_cores_model_and_a_user_model_with_a_colliding_struct_compose_and_validate() {
    let (wgsl, names) = compose_with_names(&[
        (light::ITEMS, &["spot_light_stable", "attenuation"][..]),
        (user_lights::ITEMS, &["intensity_at", "round_power"][..]),
    ])
    .unwrap();
    // Both PointLights, renamed by module; each function uses its own.
    assert!(wgsl.contains("struct light_PointLight {"), "{wgsl}");
    assert!(wgsl.contains("struct user_lights_PointLight {"), "{wgsl}");
    assert!(
        wgsl.contains("fn intensity_at(l: user_lights_PointLight"),
        "{wgsl}"
    );
    assert!(wgsl.contains("point: light_PointLight"), "{wgsl}");
    // Names nobody else uses keep their names.
    assert!(wgsl.contains("fn spot_light_stable("), "{wgsl}");
    assert!(wgsl.contains("fn attenuation("), "{wgsl}");
    let mapped = names
        .iter()
        .find(|n| n.module == "user_lights" && n.name == "PointLight")
        .unwrap();
    assert_eq!(mapped.composed, "user_lights_PointLight");
    // The result is one valid module.
    lighting_core::scene::validate_wgsl(&wgsl).unwrap();
}

#[test]
fn an_identical_helper_of_two_models_is_emitted_once() {
    let wgsl = compose(&[
        (user_lights::ITEMS, &["round_power"][..]),
        (semantics::ITEMS, &["round"][..]),
    ])
    .unwrap();
    assert_eq!(wgsl.matches("fn rs_round(").count(), 1, "{wgsl}");
}

#[test]
fn a_renamed_item_never_takes_the_name_of_a_parameter() {
    use lighting_tests::capture::{ca, cb};
    let (wgsl, names) =
        compose_with_names(&[(ca::ITEMS, &["f"][..]), (cb::ITEMS, &["g"][..])]).unwrap();
    let k = |m: &str| {
        names
            .iter()
            .find(|n| n.module == m && n.name == "K")
            .map(|n| n.composed.clone())
            .unwrap()
    };
    assert_eq!(k("ca"), "ca_K");
    // `cb_K` is `g`'s parameter: the constant takes the next free name.
    assert_eq!(k("cb"), "cb_K_1");
    assert!(wgsl.contains("cb_K * cb_K_1"), "{wgsl}");
    // The parameter times the constant, as in the model, and valid.
    lighting_core::scene::validate_wgsl(&wgsl).unwrap();
    assert_eq!(cb::g(3.0), 6.0);
}

#[test]
fn two_different_items_that_would_share_a_name_are_a_typed_error() {
    match compose(&[
        (conflict_a::m::ITEMS, &["k"][..]),
        (conflict_b::m::ITEMS, &["k"][..]),
    ]) {
        Err(ComposeError::Conflict {
            name,
            first,
            second,
        }) => {
            assert_eq!(name, "m_k");
            assert_eq!((first.as_str(), second.as_str()), ("m::k", "m::k"));
        }
        other => panic!("expected a conflict, got {other:?}"),
    }
    // Storage bindings of two models of one module name are two buffers:
    // each model's `w` gets a name and a number of its own (never one
    // binding, which would let `g` read `f`'s buffer).
    use lighting_tests::{binding_conflict_a as ba, binding_conflict_b as bb};
    let (wgsl, names) =
        compose_with_names(&[(ba::m::ITEMS, &["f"][..]), (bb::m::ITEMS, &["g"][..])]).unwrap();
    let w: Vec<_> = names.iter().filter(|n| n.name == "w").collect();
    assert_eq!(w.len(), 2, "{names:?}");
    assert_ne!(w[0].composed, w[1].composed, "{wgsl}");
    assert_ne!(w[0].binding, w[1].binding, "{wgsl}");
    assert!(
        wgsl.contains(&format!("return {}[0u] * x;", w[0].composed)),
        "{wgsl}"
    );
    assert!(
        wgsl.contains(&format!("({}[0u] * x)", w[1].composed)),
        "{wgsl}"
    );
    // A model selected twice still keeps one binding per slice.
    let (wgsl, names) =
        compose_with_names(&[(bb::m::ITEMS, &["g"][..]), (bb::m::ITEMS, &["g"][..])]).unwrap();
    assert_eq!(wgsl.matches("var<storage").count(), 2, "{wgsl}");
    assert!(names
        .iter()
        .all(|n| n.binding.is_none() || n.binding <= Some(1)));
    assert!(matches!(
        compose(&[(light::ITEMS, &["nope"][..])]),
        Err(ComposeError::NotFound { .. })
    ));
}

#[test]
fn identical_text_over_differently_renamed_types_is_kept_twice() {
    use lighting_tests::user_lights_b;
    let (wgsl, names) = compose_with_names(&[
        (user_lights::ITEMS, &["round_power"][..]),
        (user_lights_b::ITEMS, &["round_power"][..]),
    ])
    .unwrap();
    assert!(
        wgsl.contains("fn user_lights_round_power(l: user_lights_PointLight)"),
        "{wgsl}"
    );
    assert!(
        wgsl.contains("fn user_lights_b_round_power(l: user_lights_b_PointLight)"),
        "{wgsl}"
    );
    assert_eq!(names.iter().filter(|n| n.name == "round_power").count(), 2);
}

#[test]
fn storage_bindings_of_two_models_are_renumbered_not_doubled() {
    use lighting_tests::{many_lights, more_lights};
    let (wgsl, names) = compose_with_names(&[
        (many_lights::ITEMS, &["shade", "nearest"][..]),
        (more_lights::ITEMS, &["glow"][..]),
        // The same model again: its bindings are the same items, once.
        (many_lights::ITEMS, &["shade_mean"][..]),
    ])
    .unwrap();
    assert!(
        wgsl.contains("@group(1) @binding(0) var<storage, read> lights: array<Light>;"),
        "{wgsl}"
    );
    assert!(
        wgsl.contains("@group(1) @binding(2) var<storage, read> points: array<vec3<f32>>;"),
        "{wgsl}"
    );
    // `gains` is binding 0 of its own model; here 0 and 2 are taken.
    assert!(
        wgsl.contains("@group(1) @binding(1) var<storage, read> gains: array<f32>;"),
        "{wgsl}"
    );
    assert_eq!(
        wgsl.matches("var<storage, read> lights").count(),
        1,
        "{wgsl}"
    );
    let binding = |n: &str| names.iter().find(|c| c.name == n).and_then(|c| c.binding);
    assert_eq!(binding("lights"), Some(0));
    assert_eq!(binding("points"), Some(2));
    assert_eq!(binding("gains"), Some(1));
    assert_eq!(binding("shade"), None);
}

/// Items named `f` and `size` in two models: renamed where they are names,
/// never inside a number (`2.0f`, `1e-5f`) or an attribute (`@size`).
#[test]
fn short_names_are_renamed_but_not_inside_numbers_or_attributes() {
    use lighting_tests::{short_names_a as a, short_names_b as b};
    let (wgsl, names) = compose_with_names(&[(a::ITEMS, &["size"][..]), (b::ITEMS, &["size"][..])])
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        wgsl.contains("fn short_names_a_f(") && wgsl.contains("fn short_names_b_f("),
        "{wgsl}"
    );
    // No renamed name follows a digit: numbers' suffixes are untouched.
    assert!(
        !wgsl
            .match_indices("short_names_")
            .any(|(i, _)| wgsl[..i].ends_with(|c: char| c.is_ascii_digit() || c == '.')),
        "{wgsl}"
    );
    assert!(
        !wgsl.contains("short_names_a_size(16)") && !wgsl.contains("@short"),
        "{wgsl}"
    );
    let composed = |m: &str, n: &str| {
        names
            .iter()
            .find(|c| c.module == m && c.name == n)
            .map(|c| c.composed.clone())
    };
    assert_eq!(
        composed("short_names_b", "size").as_deref(),
        Some("short_names_b_size")
    );
}

/// A model selected twice, after its binding was renumbered, keeps the
/// number its first selection got.
#[test]
fn a_model_selected_twice_keeps_its_renumbered_binding() {
    use lighting_tests::{many_lights, more_lights};
    let (wgsl, names) = compose_with_names(&[
        (many_lights::ITEMS, &["shade"][..]),
        (more_lights::ITEMS, &["glow"][..]),
        (more_lights::ITEMS, &["glow"][..]),
    ])
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        wgsl.matches("var<storage, read> gains").count(),
        1,
        "{wgsl}"
    );
    let gains: Vec<Option<u32>> = names
        .iter()
        .filter(|c| c.name == "gains")
        .map(|c| c.binding)
        .collect();
    assert!(
        gains.len() == 2 && gains[0] == gains[1] && gains[0] == Some(1),
        "{gains:?}"
    );
}

/// A buffer of the user's struct, declared under the name compose gave it
/// where two models' structs collide: the composed shader validates.
#[test]
fn a_buffer_declares_the_composed_name_of_its_struct() {
    use lighting_core::buffers::{Binding, BindingKind};
    use lighting_core::glam::Vec3;
    let (wgsl, names) = compose_with_names(&[
        (light::ITEMS, &["spot_light_stable"][..]),
        (user_lights::ITEMS, &["intensity_at"][..]),
    ])
    .unwrap();
    let composed = &names
        .iter()
        .find(|n| n.module == "user_lights" && n.name == "PointLight")
        .unwrap()
        .composed;
    let l = user_lights::PointLight {
        position: Vec3::ONE,
        power: 2.0,
    };
    let b = Binding::of_array(
        &[l, l],
        "lamps",
        1,
        0,
        BindingKind::Storage,
        lighting_core::wgpu::ShaderStages::FRAGMENT,
    )
    .unwrap()
    .with_type_name::<user_lights::PointLight>(composed)
    .unwrap();
    assert!(
        b.wgsl.ends_with("array<user_lights_PointLight>;"),
        "{}",
        b.wgsl
    );
    let full = format!(
        "{wgsl}\n{}\nfn total() -> f32 {{ return lamps[0].power; }}\n",
        b.wgsl
    );
    lighting_core::scene::validate_wgsl(&full).unwrap_or_else(|e| panic!("{e}"));
}
