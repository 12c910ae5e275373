//! The shipped functions against the engines' and tutorials' own formulas,
//! transcribed operation for operation from their shader sources into f32
//! Rust: Bevy 0.20 (`bevy_pbr` `getDistanceAttenuation`, the spot cone),
//! Filament (`D_GGX`, `V_SmithGGXCorrelated`, `F_Schlick`, `Fd_Burley`), the
//! glTF Sample Viewer (`getRangeAttenuation`, `getSpotAttenuation`,
//! `D_GGX`) and learn-wgpu's Blinn-Phong. Where the operations are the
//! same, the results are the same bits; where they are not (the Sample
//! Viewer's `pow(d / r, 4)`), the two are the same function in f64.

use lighting_core::domains::{self, Domain};
use lighting_core::glam::Vec3;
use lighting_core::light;

const PI: f32 = std::f32::consts::PI;

fn saturate(x: f32) -> f32 {
    x.clamp(0.0, 1.0)
}

/// Bevy: `getDistanceAttenuation(distanceSquare, inverseRangeSquared)`.
fn bevy_distance_attenuation(distance_square: f32, inverse_range_squared: f32) -> f32 {
    let factor = distance_square * inverse_range_squared;
    let smooth_factor = saturate(1.0 - factor * factor);
    let attenuation = smooth_factor * smooth_factor;
    attenuation * 1.0 / distance_square.max(0.0001)
}

/// Bevy: the spot cone, `saturate(cd * spot_scale + spot_offset)^2`.
fn bevy_spot(cd: f32, spot_scale: f32, spot_offset: f32) -> f32 {
    let a = saturate(cd * spot_scale + spot_offset);
    a * a
}

/// glTF Sample Viewer: `smoothstep(outerConeCos, innerConeCos, actualCos)`
/// (GLSL's smoothstep: `t = clamp((x - e0) / (e1 - e0), 0, 1); t t (3 - 2 t)`).
fn viewer_spot(actual_cos: f32, outer_cone_cos: f32, inner_cone_cos: f32) -> f32 {
    let t = saturate((actual_cos - outer_cone_cos) / (inner_cone_cos - outer_cone_cos));
    t * t * (3.0 - 2.0 * t)
}

/// glTF Sample Viewer: `getRangeAttenuation(range, distance)`, in f64.
fn viewer_range(range: f64, distance: f64) -> f64 {
    if range <= 0.0 {
        return 1.0 / distance.powf(2.0);
    }
    // GLSL: max(min(1 - pow(d / r, 4), 1), 0) / pow(d, 2).
    (1.0 - (distance / range).powf(4.0)).clamp(0.0, 1.0) / distance.powf(2.0)
}

/// glTF Sample Viewer: `D_GGX(NdotH, alphaRoughness)`.
fn viewer_d_ggx(n_dot_h: f32, alpha_roughness: f32) -> f32 {
    let alpha_roughness_sq = alpha_roughness * alpha_roughness;
    let f = (n_dot_h * n_dot_h) * (alpha_roughness_sq - 1.0) + 1.0;
    alpha_roughness_sq / (PI * f * f)
}

/// Filament: `D_GGX(roughness, NoH, n, h)`.
fn filament_d_ggx(roughness: f32, n_dot_h: f32, n: Vec3, h: Vec3) -> f32 {
    let nxh = n.cross(h);
    let a = n_dot_h * roughness;
    let k = roughness / (nxh.dot(nxh) + a * a);
    k * k * (1.0 / PI)
}

/// Filament and Bevy: `V_SmithGGXCorrelated(roughness, NoV, NoL)`.
fn filament_v_smith(roughness: f32, n_dot_v: f32, n_dot_l: f32) -> f32 {
    let a2 = roughness * roughness;
    let lambda_v = n_dot_l * ((n_dot_v - a2 * n_dot_v) * n_dot_v + a2).sqrt();
    let lambda_l = n_dot_v * ((n_dot_l - a2 * n_dot_l) * n_dot_l + a2).sqrt();
    0.5 / (lambda_v + lambda_l)
}

fn pow5(x: f32) -> f32 {
    let x2 = x * x;
    x2 * x2 * x
}

/// Filament: `F_Schlick(f0, f90, VoH)`.
fn filament_f_schlick(f0: Vec3, f90: f32, v_dot_h: f32) -> Vec3 {
    f0 + (Vec3::splat(f90) - f0) * pow5(1.0 - v_dot_h)
}

/// Filament: `Fd_Burley(roughness, NoV, NoL, LoH)`.
fn filament_fd_burley(roughness: f32, n_dot_v: f32, n_dot_l: f32, l_dot_h: f32) -> f32 {
    let f_schlick = |f0: f32, f90: f32, x: f32| f0 + (f90 - f0) * pow5(1.0 - x);
    let f90 = 0.5 + 2.0 * roughness * l_dot_h * l_dot_h;
    let light_scatter = f_schlick(1.0, f90, n_dot_l);
    let view_scatter = f_schlick(1.0, f90, n_dot_v);
    light_scatter * view_scatter * (1.0 / PI)
}

/// learn-wgpu: `pow(max(dot(normal, normalize(view_dir + light_dir)), 0), s)`.
fn learn_wgpu_blinn(normal: Vec3, light_dir: Vec3, view_dir: Vec3, shininess: f32) -> f32 {
    let half_dir = (view_dir + light_dir).normalize();
    normal.dot(half_dir).max(0.0).powf(shininess)
}

fn same_bits(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a == 0.0 && b == 0.0)
}

#[test]
fn bevy_distance_attenuation_and_spot_cone_are_the_same_bits() {
    for d in Domain::ALL {
        for (ds, irs) in domains::squares_and_inverse_range(d, 400) {
            let (ours, bevy) = (
                light::inverse_square_windowed_from_squares(ds, irs),
                bevy_distance_attenuation(ds, irs),
            );
            assert!(
                same_bits(ours, bevy),
                "{ds} {irs}: {ours} against Bevy's {bevy}"
            );
        }
        for (cd, scale, offset) in domains::smooth_cone(d, 400) {
            let (ours, bevy) = (
                light::smooth_cone(cd, scale, offset),
                bevy_spot(cd, scale, offset),
            );
            assert!(same_bits(ours, bevy), "{cd}: {ours} against Bevy's {bevy}");
        }
    }
}

#[test]
fn gltf_viewer_edge_range_and_distribution() {
    let mut largest_gap = 0.0f32;
    for d in Domain::ALL {
        for (c, outer, inner) in domains::cone_cosines(d, 400) {
            let ours = light::gltf_viewer_spot_edge(c, outer, inner);
            if inner > outer {
                let viewer = viewer_spot(c, outer, inner);
                assert!(
                    same_bits(ours, viewer),
                    "{c} {outer} {inner}: {ours} against {viewer}"
                );
                // KHR's squared linear ramp is the other "glTF" curve.
                let scale = 1.0 / (inner - outer);
                let khr = light::smooth_cone(c, scale, -outer * scale);
                largest_gap = largest_gap.max((ours - khr).abs());
            } else {
                // A hard cone: GLSL's smoothstep is undefined; ours steps.
                assert_eq!(ours, if c >= outer { 1.0 } else { 0.0 });
            }
        }
        for (dist, range) in domains::gltf_distance_and_range(d, 400) {
            let ours = light::gltf_range_attenuation(dist, range) as f64;
            // The same function in f64 where the 1 cm guard is not in play.
            let (x, r) = (dist as f64, range as f64);
            if x * x >= 1.0e-4 && x.is_finite() && (r.is_infinite() || (x / r).is_finite()) {
                let viewer = viewer_range(if r.is_infinite() { 0.0 } else { r }, x);
                let ours64 = {
                    let w = if r > 0.0 {
                        let q = (x / r).min(1.0);
                        (1.0 - q * q * q * q).clamp(0.0, 1.0)
                    } else {
                        1.0
                    };
                    w / (x * x).max(1.0e-4)
                };
                assert!(
                    (ours64 - viewer).abs() <= 1.0e-12 * viewer.abs() + 1e-300,
                    "{dist} {range}: {ours64} against the viewer's {viewer}"
                );
                assert!(ours.is_finite());
            }
        }
        for (nh, a) in domains::dot_and_roughness(d, 400) {
            let (ours, viewer) = (light::ggx_distribution(nh, a), viewer_d_ggx(nh, a));
            assert!(same_bits(ours, viewer), "{nh} {a}: {ours} against {viewer}");
        }
    }
    // The two glTF cone curves: up to 8/27 apart (at t = 2/3).
    assert!(
        largest_gap > 0.29 && largest_gap <= 8.0 / 27.0 + 1.0e-6,
        "{largest_gap}"
    );
}

#[test]
fn filament_and_bevy_microfacet_terms_are_the_same_bits() {
    for d in Domain::ALL {
        for (n, h, a) in domains::normal_half_roughness(d, 400) {
            let (ours, filament) = (
                light::ggx_distribution_stable(n, h, a),
                filament_d_ggx(a, n.dot(h), n, h),
            );
            assert!(
                same_bits(ours, filament),
                "{n} {h} {a}: {ours} against {filament}"
            );
        }
        for (nv, nl, a) in domains::dots_and_roughness(d, 400) {
            let (ours, filament) = (
                light::smith_ggx_correlated(nv, nl, a),
                filament_v_smith(a, nv, nl),
            );
            assert!(
                same_bits(ours, filament),
                "{nv} {nl} {a}: {ours} against {filament}"
            );
        }
        for (vh, f0, f90) in domains::fresnel(d, 400) {
            let (ours, filament) = (
                light::fresnel_schlick(vh, f0, f90),
                filament_f_schlick(f0, f90, vh),
            );
            for k in 0..3 {
                assert!(
                    same_bits(ours[k], filament[k]),
                    "{vh} {f0}: {ours} against {filament}"
                );
            }
        }
        for (nv, nl, lh, a) in domains::burley(d, 400) {
            let (ours, filament) = (
                light::burley_diffuse(nv, nl, lh, a),
                filament_fd_burley(a, nv, nl, lh),
            );
            assert!(
                same_bits(ours, filament),
                "{nv} {nl} {lh} {a}: {ours} against {filament}"
            );
        }
    }
    assert_eq!(light::lambert_diffuse(), 1.0 / PI);
}

#[test]
fn learn_wgpu_blinn_phong_is_the_same_bits_where_the_light_is_in_front() {
    for d in Domain::ALL {
        for (n, l, e, s) in domains::specular_factor(d, 400) {
            let ours = light::blinn_phong_specular(n, l, e, s);
            if n.dot(l) > 0.0 && (l + e).length_squared() > 0.0 {
                let tutorial = learn_wgpu_blinn(n, l, e, s);
                assert!(
                    same_bits(ours, tutorial),
                    "{n} {l} {e} {s}: {ours} against {tutorial}"
                );
            } else {
                // The tutorial lights the back of a surface through its
                // highlight; the shipped factor is 0 there, as Phong's is.
                assert_eq!(ours, 0.0);
            }
        }
    }
}
