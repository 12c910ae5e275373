//! The light model against values worked out by hand from the lecture's
//! formulas, and its properties (proptest).

use lighting_core::glam::Vec3;
use lighting_core::light::{self, DirectionalLight, Material, PointLight, SpotLight};
use lighting_core::{
    ogre, ogre_preset_for_range, Attenuation, LightError, SmoothCone, SpotCone, OGRE_PRESETS,
};
use proptest::prelude::*;

/// `a` (the f32 model) within `rel` of the exact value `b` worked out by
/// hand. Each f32 operation and each f32 input (a coefficient like 0.032
/// f32 does not hold) adds at most 2^-24 = 6e-8 of relative error to first
/// order, so a formula of `k` of them is within `k * 6e-8`: `1e-6` is
/// sixteen, more than any formula checked with it has (at most ten: three
/// inputs, five operations and the division). `1e-5` where the exact
/// value is not at hand to more digits: the lecture's five-digit 0.98481
/// for cos 10 deg (2.3e-6 from it), the evaluation at a solved cull radius
/// (the solve's error is carried into the falloff, times its slope), a
/// sum of seven lights' terms.
fn close(a: f32, b: f64, rel: f64) -> bool {
    ((a as f64) - b).abs() <= rel * b.abs().max(1e-30)
}

#[test]
fn attenuation_by_hand() {
    // 1 / (0.032 * 4 + 0.09 * 2 + 1) = 1 / 1.308
    assert!(close(
        light::attenuation(2.0, 1.0, 0.09, 0.032),
        1.0 / 1.308,
        1e-6
    ));
    // d = 0: 1 / constant
    assert_eq!(light::attenuation(0.0, 1.0, 0.09, 0.032), 1.0);
    assert_eq!(light::attenuation(0.0, 0.5, 0.0, 1.0), 2.0); // the lecture's warning: doubles
    assert_eq!(light::attenuation_clamped(0.0, 0.5, 0.0, 1.0), 1.0);
    // linear drop-off: half way to the range, half the power
    assert_eq!(light::linear_falloff(5.0, 10.0), 0.5);
    assert_eq!(light::linear_falloff(20.0, 10.0), 0.0);
}

#[test]
fn ogre_rows_by_hand() {
    assert_eq!(OGRE_PRESETS.len(), 12);
    let p = ogre::RANGE_7.attenuation;
    // at d = 7: 1 / (1.8 * 49 + 0.7 * 7 + 1) = 1 / 94.1
    assert!(close(p.at(7.0), 1.0 / 94.1, 1e-6));
    let p = ogre::RANGE_3250.attenuation;
    // 1 / (0.000007 * 3250^2 + 0.0014 * 3250 + 1) = 1 / (73.9375 + 4.55 + 1) = 1 / 79.4875
    assert!(close(p.at(3250.0), 1.0 / 79.4875, 1e-6));
    // Every row: at its range the light is still about 1.1-1.3 % (a visible step).
    for row in OGRE_PRESETS {
        let a = row.attenuation.at(row.range);
        assert!((0.010..0.014).contains(&a), "range {}: {a}", row.range);
    }
    assert_eq!(ogre_preset_for_range(50.0).unwrap().range, 50.0);
    assert_eq!(ogre_preset_for_range(51.0).unwrap().range, 65.0);
    assert_eq!(ogre_preset_for_range(1.0).unwrap().range, 7.0);
    assert!(matches!(
        ogre_preset_for_range(4000.0),
        Err(LightError::RangeBeyondPresets { .. })
    ));
    assert!(matches!(
        ogre_preset_for_range(-1.0),
        Err(LightError::RangeNotPositive { .. })
    ));
    let fit = Attenuation::ogre_fit(100.0).unwrap();
    assert!(close(fit.linear, 0.045, 1e-6) && close(fit.quadratic, 0.0075, 1e-6));
}

#[test]
fn phong_terms_by_hand() {
    assert_eq!(
        light::ambient(Vec3::new(1.0, 0.5, 0.0), 0.2),
        Vec3::new(0.2, 0.1, 0.0)
    );
    // light straight above a floor: full diffuse
    assert_eq!(light::diffuse_factor(Vec3::Y, Vec3::Y), 1.0);
    // 60 deg: cos = 0.5
    let l = Vec3::new(60f32.to_radians().sin(), 60f32.to_radians().cos(), 0.0);
    assert!(close(light::diffuse_factor(Vec3::Y, l), 0.5, 1e-6));
    // behind the surface: nothing
    assert_eq!(light::diffuse_factor(Vec3::Y, Vec3::NEG_Y), 0.0);
    // mirror direction: specular 1 for any shininess
    let to_light = Vec3::new(1.0, 1.0, 0.0).normalize();
    let to_eye = Vec3::new(-1.0, 1.0, 0.0).normalize();
    // The reflected ray is a few ULPs from unit length; raised to the 32nd
    // power that is up to 32 times as many ULPs.
    assert!(close(
        light::specular_factor(Vec3::Y, to_light, to_eye, 32.0),
        1.0,
        64.0 * f32::EPSILON as f64
    ));
    // eye at 90 deg from the reflection: cos = 0
    assert_eq!(
        light::specular_factor(Vec3::Y, to_light, to_light, 32.0),
        0.0
    );
    let d = DirectionalLight::new(Vec3::ONE, 0.1, Vec3::NEG_Y, 0.5).unwrap();
    let m = Material::new(0.0, 1.0).unwrap();
    let c = light::directional_light(d, m, Vec3::Y, Vec3::Y);
    assert!(close(c.x, 0.6, 1e-6)); // ambient 0.1 + diffuse 0.5
}

#[test]
fn point_light_by_hand() {
    // light 2 above the fragment, constant 1, quadratic 0.25: attenuation 1 / (0.25 * 4 + 1) = 0.5
    let p = PointLight::new(
        Vec3::ONE,
        0.0,
        Vec3::new(0.0, 2.0, 0.0),
        1.0,
        Attenuation::new(1.0, 0.0, 0.25).unwrap(),
    )
    .unwrap();
    let m = Material::new(0.0, 1.0).unwrap();
    let c = light::point_light(p, m, Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 5.0, 0.0));
    assert!(close(c.x, 0.5, 1e-6), "{c}");
    let stable = light::point_light_stable(p, m, Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 5.0, 0.0));
    assert!(close(stable.x, 0.5, 1e-6), "{stable}");
    // the light exactly at the fragment: the lecture's form divides 0 by 0, the stable one stays finite
    let at = light::point_light(p, m, p.position, Vec3::Y, Vec3::new(0.0, 5.0, 0.0));
    // normalize(0) is NaN, and Rust's `f32::max(NaN, 0.0)` is 0: on the CPU
    // the diffuse and specular terms vanish (ambient is 0 here). WGSL leaves
    // `max(NaN, 0)` indeterminate, so the parity suite counts this input as
    // out of domain for the lecture's form.
    assert_eq!(at, Vec3::ZERO);
    assert!(light::safe_normalize(Vec3::ZERO) == Vec3::ZERO);
    let safe = light::point_light_stable(p, m, p.position, Vec3::Y, Vec3::new(0.0, 5.0, 0.0));
    assert!(safe.is_finite(), "{safe}");
}

#[test]
fn spot_light_by_hand() {
    // cut-off 60 deg: cos = 0.5. A fragment at 0 deg: fade 1; at 60 deg: fade 0.
    assert_eq!(light::spot_fade(1.0, 0.5), 1.0);
    assert_eq!(light::spot_fade(0.5, 0.5), 0.0);
    assert_eq!(light::spot_fade(0.75, 0.5), 0.5); // 1 - 0.25 / 0.5
    assert_eq!(light::hard_cutoff(0.9, 0.5), 1.0);
    assert_eq!(light::hard_cutoff(0.4, 0.5), 0.0);
    assert_eq!(light::hard_cutoff(0.5, 0.5), 0.0); // "larger than" is strict
                                                   // The lecture's example: a 10 deg cut-off leaves dot products in 0.98..1.00.
    assert!(close(10f32.to_radians().cos(), 0.98481, 1e-5));
    let p = PointLight::new(
        Vec3::ONE,
        0.0,
        Vec3::new(0.0, 4.0, 0.0),
        1.0,
        Attenuation::new(1.0, 0.0, 0.0).unwrap(),
    )
    .unwrap();
    let s = SpotLight::new(p, Vec3::NEG_Y, 30.0).unwrap();
    let m = Material::new(0.0, 1.0).unwrap();
    let below = light::spot_light(s, m, Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 5.0, 0.0));
    assert!(close(below.x, 1.0, 1e-6), "{below}");
    let outside = light::spot_light(
        s,
        m,
        Vec3::new(10.0, 0.0, 0.0),
        Vec3::Y,
        Vec3::new(0.0, 5.0, 0.0),
    );
    assert_eq!(outside, Vec3::ZERO);
    assert!(close(
        light::spot_light_stable(s, m, Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 5.0, 0.0)).x,
        1.0,
        1e-6
    ));
}

#[test]
fn the_stable_fade_survives_a_tiny_cutoff() {
    // 0.01 deg: f32 cos rounds to 1, the lecture's fade divides by zero.
    let cone = SpotCone::from_degrees(0.01).unwrap();
    assert_eq!(cone.cos_cutoff, 1.0);
    let half = 0.005f64.to_radians();
    let ray = Vec3::new(half.sin() as f32, -(half.cos() as f32), 0.0);
    assert!(
        !light::spot_fade(light::angle_to_fragment(ray, Vec3::NEG_Y), cone.cos_cutoff).is_finite()
    );
    let stable = light::spot_fade_stable(ray, Vec3::NEG_Y, cone.scale);
    // exact: 1 - (1 - cos 0.005)/(1 - cos 0.01) = 1 - sin^2(0.0025)/sin^2(0.005) ~ 0.75
    let exact = 1.0 - (0.0025f64.to_radians().sin() / 0.005f64.to_radians().sin()).powi(2);
    // The f32 ray carries half an ULP per component, `0.5 |l - d|^2` a few
    // roundings and the f64-computed scale one: about 6 ULPs of 0.25 in the
    // product, half an ULP of 0.75 in `1 - x`: under 8 EPS absolute.
    assert!(
        (stable as f64 - exact).abs() <= 8.0 * f32::EPSILON as f64,
        "{stable} vs {exact}"
    );
}

#[test]
fn smooth_cone_by_hand() {
    let c = SmoothCone::from_degrees(10.0, 20.0).unwrap();
    let (ci, co) = (10f64.to_radians().cos(), 20f64.to_radians().cos());
    assert!(close(c.scale, 1.0 / (ci - co), 1e-6));
    assert_eq!(light::smooth_cone(1.0, c.scale, c.offset), 1.0);
    assert_eq!(light::smooth_cone(0.5, c.scale, c.offset), 0.0);
    assert!(matches!(
        SmoothCone::from_degrees(30.0, 20.0),
        Err(LightError::InnerWiderThanOuter { .. })
    ));
}

/// Hard and very narrow cones keep what their f64 parameters say: the ramp
/// of `smooth_cone` over the angle, measured in f32 as the shader evaluates
/// it, is as wide as the cone asks, down to the few ULPs of f32's cosine
/// (Bevy's constant floor of 1e-4 made a 1-degree hard cone ramp over 0.42
/// degrees).
#[test]
fn narrow_and_hard_cones_ramp_where_the_f64_cone_does() {
    // The last angle (degrees) where smooth_cone is 1 and the first where
    // it is 0, scanning up in steps of `step`.
    let ramp = |c: SmoothCone, from: f64, to: f64, step: f64| {
        let (mut last_one, mut first_zero) = (f64::NAN, f64::NAN);
        let mut a = from;
        while a <= to {
            let v = light::smooth_cone((a.to_radians().cos()) as f32, c.scale, c.offset);
            assert!((0.0..=1.0).contains(&v), "{v} at {a} deg");
            if v == 1.0 {
                last_one = a;
            }
            if v == 0.0 && first_zero.is_nan() {
                first_zero = a;
            }
            a += step;
        }
        (last_one, first_zero)
    };
    for (inner, outer) in [(1.0, 1.0), (0.05, 0.05), (0.5, 1.0), (0.04, 0.05)] {
        let c = SmoothCone::from_degrees(inner, outer).unwrap();
        assert!(
            c.scale.is_finite() && c.offset.is_finite(),
            "{inner} {outer}"
        );
        // The ramp's width against the f64 cone's: f32's cosine resolves
        // about 2^-23 / sin(outer) radians there.
        let resolution = (2f64.powi(-23) / outer.to_radians().sin()).to_degrees();
        // Well inside the inner cone: 1; outside the outer: 0.
        let at = |deg: f64| light::smooth_cone((deg.to_radians().cos()) as f32, c.scale, c.offset);
        let beyond = outer + 8.0 * resolution;
        assert_eq!(at(inner * 0.5), 1.0, "{inner} {outer}");
        assert_eq!(at(beyond), 0.0, "{inner} {outer}");
        let (lo, hi) = ramp(c, inner * 0.5, beyond + resolution, resolution / 8.0);
        assert!(!lo.is_nan(), "{inner} {outer}: no ramp");
        let width = hi - lo;
        assert!(
            width <= (outer - inner) + 8.0 * resolution,
            "{inner}..{outer} deg: ramps over {width} deg (f32 resolves {resolution} deg)"
        );
    }
}

#[test]
fn bad_lights_are_typed_errors() {
    assert!(matches!(
        Attenuation::new(0.0, 1.0, 1.0),
        Err(LightError::ConstantNotPositive { .. })
    ));
    assert!(matches!(
        Attenuation::new(1.0, -1.0, 1.0),
        Err(LightError::Negative {
            parameter: "linear",
            ..
        })
    ));
    assert!(matches!(
        Attenuation::new(1.0, 0.0, f32::NAN),
        Err(LightError::NonFinite {
            parameter: "quadratic",
            ..
        })
    ));
    assert!(matches!(
        SpotCone::from_degrees(0.0),
        Err(LightError::CutoffOutOfRange { .. })
    ));
    assert!(matches!(
        SpotCone::from_degrees(90.5),
        Err(LightError::CutoffOutOfRange { .. })
    ));
    assert!(SpotCone::from_degrees(90.0).is_ok());
    // Narrower than MIN_DEGREES, 1 - cos(cutoff) is subnormal in f32 and
    // the fade's scale overflows: an error, not a cone of infinities.
    for deg in [1e-18, 5e-30, f64::MIN_POSITIVE] {
        assert!(
            matches!(
                SpotCone::from_degrees(deg),
                Err(LightError::CutoffTooNarrow { .. })
            ),
            "{deg}"
        );
        let p = PointLight::new(
            Vec3::ONE,
            0.0,
            Vec3::Y,
            1.0,
            Attenuation::new(1.0, 0.0, 0.0).unwrap(),
        )
        .unwrap();
        assert!(
            matches!(
                SpotLight::new(p, Vec3::NEG_Y, deg),
                Err(LightError::CutoffTooNarrow { .. })
            ),
            "{deg}"
        );
    }
    let narrowest = SpotCone::from_degrees(SpotCone::MIN_DEGREES).unwrap();
    assert!(narrowest.one_minus_cos.is_normal() && narrowest.scale.is_finite());
    assert!(narrowest.offset.is_finite());
    assert!(matches!(
        DirectionalLight::new(Vec3::ONE, 0.0, Vec3::ZERO, 1.0),
        Err(LightError::ZeroDirection { .. })
    ));
    assert!(matches!(
        PointLight::new(
            Vec3::new(f32::INFINITY, 0.0, 0.0),
            0.0,
            Vec3::ZERO,
            1.0,
            ogre::RANGE_7.attenuation
        ),
        Err(LightError::NonFinite {
            parameter: "colour",
            ..
        })
    ));
    let msg = Attenuation::new(0.0, 1.0, 1.0).unwrap_err().to_string();
    assert!(msg.contains("constant"), "{msg}");
    assert_eq!(
        Attenuation::new(0.25, 0.0, 0.0).unwrap().amplification(),
        Some(4.0)
    );
    // The lecture's amplification, refused at construction when asked.
    let err = Attenuation::non_amplifying(0.25, 0.0, 0.0).unwrap_err();
    assert_eq!(
        err,
        LightError::Amplifies {
            constant: 0.25,
            gain: 4.0
        }
    );
    assert!(err.to_string().contains("4 times brighter"), "{err}");
    assert!(Attenuation::non_amplifying(1.0, 0.0, 0.0).is_ok());
    // Every Ogre row has constant 1: none amplifies.
    for row in lighting_core::OGRE_PRESETS {
        let a = row.attenuation;
        assert!(Attenuation::non_amplifying(a.constant, a.linear, a.quadratic).is_ok());
    }
}

#[test]
fn cull_radius_by_hand() {
    // q = 0: (1/t - c) / l. 1/0.01 - 1 = 99, / 0.5 = 198
    assert!(close(light::cull_radius(1.0, 0.5, 0.0, 0.01), 198.0, 1e-6));
    // never reaches the threshold
    assert_eq!(light::cull_radius(1.0, 0.5, 0.5, 2.0), 0.0);
    let r = ogre::RANGE_50.attenuation.cull_radius(1.0 / 255.0).unwrap();
    assert!(close(ogre::RANGE_50.attenuation.at(r), 1.0 / 255.0, 1e-5));
    // Threshold next to 1/c: `1/t - c` would cancel; the fused form does not.
    // c = 1, t = 1 - 2^-20: k = 2^-20 / t exactly, so with l = 1, q = 0 the
    // radius is k itself, to the rounding of the last division.
    let t = 1.0 - 2f32.powi(-20);
    let exact = (2f64.powi(-20)) / t as f64;
    let r = light::cull_radius(1.0, 1.0, 0.0, t);
    assert!(
        ((r as f64 - exact) / exact).abs() <= 4.0 * f32::EPSILON as f64,
        "{r} vs {exact}"
    );
    let a = Attenuation::new(1.0, 1.0, 0.0).unwrap();
    assert_eq!(a.cull_radius(t).unwrap(), exact as f32);
    for bad in [0.0, -1.0] {
        assert_eq!(
            a.cull_radius(bad),
            Err(LightError::ThresholdNotPositive { value: bad })
        );
    }
    assert!(matches!(
        a.cull_radius(f32::NAN),
        Err(LightError::NonFinite {
            parameter: "threshold",
            ..
        })
    ));
}

#[test]
fn shading_sums_the_light_arrays() {
    use lighting_core::{shade, Fragment, Lights};
    let d = DirectionalLight::new(Vec3::ONE, 0.1, Vec3::NEG_Y, 0.0).unwrap();
    let p = PointLight::new(
        Vec3::X,
        0.0,
        Vec3::new(0.0, 1.0, 0.0),
        1.0,
        Attenuation::new(1.0, 0.0, 0.0).unwrap(),
    )
    .unwrap();
    let m = Material::new(0.0, 1.0).unwrap();
    let f = Fragment {
        position: Vec3::ZERO,
        normal: Vec3::Y,
        eye: Vec3::new(0.0, 3.0, 0.0),
        material: m,
    };
    let one = shade(
        &Lights {
            directionals: vec![d],
            points: vec![p],
            spots: vec![],
        },
        &f,
    );
    let six = shade(
        &Lights {
            directionals: vec![d],
            points: vec![p; 6],
            spots: vec![],
        },
        &f,
    );
    assert!(close(one.x, 1.1, 1e-6), "{one}");
    assert!(close(six.x, 6.1, 1e-5), "{six}");
    assert!(close(six.y, 0.1, 1e-6), "{six}");
    // Several directional lights: five (two calls of the model's `shade`)
    // give five times the ambient term.
    let five = shade(
        &Lights {
            directionals: vec![d; 5],
            points: vec![p],
            spots: vec![],
        },
        &f,
    );
    assert!(close(five.x, 1.5, 1e-6), "{five}");
    assert!(close(five.y, 0.5, 1e-6), "{five}");
    assert_eq!(shade(&Lights::default(), &f), Vec3::ZERO);
}

fn coeffs() -> impl Strategy<Value = (f32, f32, f32)> {
    (1.0e-3f32..1.0e3, 0.0f32..1.0e2, 0.0f32..1.0e2)
}

proptest! {
    #[test]
    fn fade_stays_in_unit_interval(a in -1.0f32..=1.0, deg in 0.01f64..=90.0) {
        let cone = SpotCone::from_degrees(deg).unwrap();
        let d = Vec3::NEG_Y;
        let angle = (a as f64).acos();
        let ray = Vec3::new(angle.sin() as f32, -(angle.cos() as f32), 0.0);
        let f = light::spot_fade_stable(ray, d, cone.scale);
        prop_assert!((0.0..=1.0).contains(&f));
        let s = light::smooth_cone(a, cone.scale, cone.offset);
        prop_assert!((0.0..=1.0).contains(&s));
        // The lecture's fade is in [0, 1] inside the cone.
        if a > cone.cos_cutoff && cone.cos_cutoff < 1.0 {
            let lf = light::spot_fade(a, cone.cos_cutoff);
            prop_assert!((0.0..=1.0).contains(&lf), "{lf}");
        }
    }

    #[test]
    fn attenuation_is_positive_bounded_and_non_increasing((c, l, q) in coeffs(), d in 0.0f32..1.0e4, step in 0.0f32..1.0e3) {
        let a = light::attenuation(d, c, l, q);
        prop_assert!(a > 0.0);
        prop_assert!(a <= 1.0 / c * (1.0 + 4.0 * f32::EPSILON));
        let b = light::attenuation(d + step, c, l, q);
        prop_assert!(b <= a * (1.0 + 4.0 * f32::EPSILON), "{a} then {b}");
        prop_assert!(light::attenuation_clamped(d, c, l, q) <= 1.0);
    }

    #[test]
    fn stable_variants_are_finite_for_finite_input(
        // Light, fragment and eye anywhere in f32, independently: differences
        // of opposite-sign coordinates near f32::MAX overflow the naive forms.
        p in prop::array::uniform3(-f32::MAX..f32::MAX),
        f in prop::array::uniform3(-f32::MAX..f32::MAX),
        e in prop::array::uniform3(-f32::MAX..f32::MAX),
        (c, l, q) in coeffs(), d in 0.0f32..f32::MAX, t in 1.0e-4f32..0.5,
        deg in 0.01f64..=90.0,
    ) {
        let (p, f, e) = (Vec3::from(p), Vec3::from(f), Vec3::from(e));
        // Finite wherever |v| is (|p / 2| <= sqrt(3) / 2 * f32::MAX).
        prop_assert!(light::stable_length(p * 0.5).is_finite());
        prop_assert!(light::safe_normalize(p).is_finite());
        prop_assert!(light::safe_normalize(Vec3::ZERO) == Vec3::ZERO);
        prop_assert!(light::half_difference(p, f).is_finite());
        prop_assert!(light::attenuation_horner(d, c, l, q).is_finite());
        prop_assert!(light::attenuation_fma(d, c, l, q).is_finite());
        prop_assert!(light::cull_radius(c, l, q, t).is_finite());
        prop_assert!(light::inverse_square_windowed(d, 1.0e3).is_finite());
        prop_assert!(light::gltf_range_attenuation(d, 1.0e3).is_finite());
        let point = PointLight { colour: Vec3::ONE, ambient_intensity: 0.1, position: p, diffuse_intensity: 1.0, constant: c, linear: l, quadratic: q, clamp_to_one: 0 };
        let m = Material { specular_intensity: 0.5, shininess: 16.0 };
        prop_assert!(light::point_light_stable(point, m, f, Vec3::Y, e).is_finite());
        prop_assert!(light::point_light_stable(point, m, p, Vec3::Y, e).is_finite());
        prop_assert!(light::point_light_stable(point, m, f, Vec3::Y, f).is_finite());
        let spot = SpotLight::new(point, light::safe_normalize(e) + Vec3::X, deg);
        prop_assume!(spot.is_ok()); // a zero direction is a typed error, tested elsewhere
        let spot = spot.unwrap();
        let ray = light::safe_normalize(light::half_difference(f, p));
        prop_assert!(light::spot_fade_stable(ray, spot.direction, spot.fade_scale).is_finite());
        prop_assert!(light::hard_cutoff_stable(ray, spot.direction, spot.one_minus_cos_cutoff).is_finite());
        prop_assert!(light::spot_light_stable(spot, m, f, Vec3::Y, e).is_finite());
        prop_assert!(light::spot_light_stable(spot, m, p, Vec3::Y, e).is_finite());
    }

    #[test]
    fn cull_radius_round_trips((c, l, q) in coeffs(), t in 1.0e-4f32..0.5) {
        prop_assume!(l > 1.0e-3 || q > 1.0e-3);
        let r = light::cull_radius(c, l, q, t);
        let (c64, l64, q64, t64) = (c as f64, l as f64, q as f64, t as f64);
        if 1.0 / t64 <= c64 {
            prop_assert_eq!(r, 0.0);
        } else {
            // In f64 the radius gives back the threshold: about 10 roundings
            // in `cull_radius` and 6 in `attenuation`, each 2^-53 relative,
            // the attenuation's sensitivity to the radius at most 2:
            // (2 * 10 + 6) * 2^-53 = 13 EPS < 16 EPS.
            let r64 = light::f64::cull_radius(c64, l64, q64, t64);
            let back = light::f64::attenuation(r64, c64, l64, q64);
            prop_assert!(((back - t64) / t64).abs() <= 16.0 * f64::EPSILON, "{back} vs {t64}");
            // The f32 radius is within its derived bound of the f64 one.
            let s = lighting_core::parity::check_cpu(&light::kernels::cull_radius, &[(c, l, q, t)]).unwrap();
            prop_assert_eq!(s.outside_bound, 0, "radius {} vs {}: {:?}", r, r64, s);
        }
    }
}

#[test]
fn f64_twins_give_the_lecture_values_in_f64() {
    use lighting_core::glam::DVec3;
    // The same operations in the same order as the Rust source, in f64.
    assert_eq!(
        light::f64::attenuation(2.0, 1.0, 0.09, 0.032),
        1.0 / (0.032 * 2.0 * 2.0 + 0.09 * 2.0 + 1.0)
    );
    let cos = 20f64.to_radians().cos();
    assert_eq!(
        light::f64::spot_fade(0.99, cos),
        1.0 - (1.0 - 0.99) / (1.0 - cos)
    );
    assert_eq!(light::f64::hard_cutoff(cos + 1e-12, cos), 1.0);
    assert_eq!(light::f64::hard_cutoff(cos, cos), 0.0); // strictly greater, as the lecture
                                                        // The f64 twin resolves what f32 cannot: 1 - cos(0.01 deg) = 1.52e-8.
    let tiny = 0.01f64.to_radians();
    let one_minus =
        light::f64::one_minus_dot(DVec3::new(tiny.sin(), -tiny.cos(), 0.0), DVec3::NEG_Y);
    // Reference 2 sin^2(t / 2), free of cancellation; a handful of f64
    // roundings on either side: 16 EPS relative.
    let exact = 2.0 * (tiny / 2.0).sin().powi(2);
    assert!(
        ((one_minus - exact) / exact).abs() <= 16.0 * f64::EPSILON,
        "{one_minus} vs {exact}"
    );
    // The twins of the stable and lecture forms agree in f64.
    for d in [0.0, 0.5, 3.0, 40.0] {
        let a = light::f64::attenuation(d, 1.0, 0.7, 1.8);
        let h = light::f64::attenuation_horner(d, 1.0, 0.7, 1.8);
        assert!(((a - h) / a).abs() <= 4.0 * f64::EPSILON, "{a} vs {h}");
    }
}
