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
    let module = naga::front::wgsl::parse_str(&wgsl).unwrap();
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .unwrap();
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
