//! The light model: every formula of the point-and-spot-light lecture, written
//! once, and beside it the stable and physically based variants engines use.
//!
//! Everything in [`light`] is translated by `#[light_model]`: each function is
//! an ordinary CPU function on glam, its WGSL is in [`light::WGSL`] (validated
//! by naga at compile time), its f64 twin is in `light::f64`, and
//! `light::kernels` runs it on a GPU. Take part of it with
//! [`crate::select`]`(light::ITEMS, &["spot_light"])`: you get that function
//! and exactly what it depends on.
//!
//! Conventions: directions are unit vectors; `to_light` points from the
//! fragment to the light; `light_to_fragment` points from the light to the
//! fragment; colours are linear RGB.

use crate::light_model;

/// The shipped light model: the point-and-spot-light lecture's formulas
/// exactly as written (`ambient`, `phong`, `attenuation`, `point_light`,
/// `hard_cutoff`, `spot_fade`, `spot_light`, `shade`), the stable variants
/// (`attenuation_horner`, `attenuation_fma`, `safe_normalize`,
/// `one_minus_dot`, `spot_fade_stable`, `point_light_stable`,
/// `spot_light_stable`, `cull_radius`) and the physically based falloffs
/// (`inverse_square_windowed`, `gltf_range_attenuation`,
/// `unreal_inverse_square`, `smooth_cone`), the engines' own forms
/// (`inverse_square_windowed_from_squares`: Bevy's; `gltf_viewer_spot_edge`:
/// the glTF Sample Viewer's), the shading models engines and tutorials use
/// (`blinn_phong_specular`, `blinn_phong_normalized`, `ggx_distribution`,
/// `ggx_distribution_stable`, `smith_ggx_correlated`, `fresnel_schlick`,
/// `lambert_diffuse`, `burley_diffuse`, `microfacet_specular`), with the
/// light structs (`PointLight`, `SpotLight`, `DirectionalLight`,
/// `Material`).
///
/// Each function is an ordinary CPU function; the module's WGSL is [`WGSL`](light::WGSL),
/// its f64 twins are in `light::f64`, and `light::kernels::NAME` runs one on
/// a GPU. Build lights through the validated constructors
/// (`PointLight::new`, [`crate::SpotCone`]), which compute cone parameters
/// in f64.
///
/// ```
/// use lighting_core::{glam::Vec3, light};
/// let a = light::attenuation(2.0, 1.0, 0.09, 0.032);
/// assert!((a - 1.0 / (0.032 * 4.0 + 0.09 * 2.0 + 1.0)).abs() < 1e-6);
/// assert!(light::WGSL.contains("fn attenuation("));
/// let wgsl = lighting_core::select(light::ITEMS, &["spot_light_stable"]).unwrap();
/// assert!(wgsl.contains("fn spot_light_stable(") && !wgsl.contains("fn shade("));
/// # let _ = Vec3::ZERO;
/// ```
#[light_model(twins)]
pub mod light {
    // Light models index fixed arrays in loops: WGSL has no iterators.
    #![allow(clippy::needless_range_loop, clippy::too_many_arguments)]
    use lighting_core::glam::Vec3;

    /// Smallest squared distance the physically based falloffs divide by
    /// (Frostbite 2014, Filament, Bevy: a light is at least 1 cm away).
    pub const MIN_DISTANCE_SQUARED: f32 = 1.0e-4;

    /// The largest finite f32.
    pub const F32_MAX: f32 = 3.402_823_5e38;

    /// Capacity of the light arrays in one shading call.
    pub const MAX_DIRECTIONAL_LIGHTS: u32 = 4;
    pub const MAX_POINT_LIGHTS: u32 = 4;
    pub const MAX_SPOT_LIGHTS: u32 = 4;

    /// A directional light: colour, ambient and diffuse intensity, direction
    /// (the way the light travels).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct DirectionalLight {
        pub colour: Vec3,
        pub ambient_intensity: f32,
        pub direction: Vec3,
        pub diffuse_intensity: f32,
    }

    /// A point light with the lecture's attenuation coefficients.
    /// `clamp_to_one` != 0 clamps the attenuation to at most 1 (see
    /// [`crate::Attenuation::amplification`]).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct PointLight {
        pub colour: Vec3,
        pub ambient_intensity: f32,
        pub position: Vec3,
        pub diffuse_intensity: f32,
        pub constant: f32,
        pub linear: f32,
        pub quadratic: f32,
        pub clamp_to_one: u32,
    }

    /// A spot light: a point light with a direction and a cut-off angle.
    /// `cos_cutoff` and `one_minus_cos_cutoff` are computed on the CPU in f64
    /// ([`crate::SpotCone`]); the shader never evaluates `cos` of the angle.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct SpotLight {
        pub point: PointLight,
        pub direction: Vec3,
        pub cos_cutoff: f32,
        /// `1 - cos(cutoff)`, as `2 sin^2(cutoff / 2)`.
        pub one_minus_cos_cutoff: f32,
        /// `1 / (1 - cos(cutoff))`.
        pub fade_scale: f32,
    }

    /// Specular intensity and shininess of a surface.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Material {
        pub specular_intensity: f32,
        pub shininess: f32,
    }

    // ---- The lecture, exactly ----

    /// Ambient term: `colour * ambient_intensity`.
    pub fn ambient(colour: Vec3, ambient_intensity: f32) -> Vec3 {
        colour * ambient_intensity
    }

    /// Diffuse factor (Lambert): `max(dot(normal, to_light), 0)`.
    pub fn diffuse_factor(normal: Vec3, to_light: Vec3) -> f32 {
        normal.dot(to_light).max(0.0)
    }

    /// Phong specular factor: the light reflected about the normal,
    /// `r = reflect(-to_light, normal)`, then `max(dot(r, to_eye), 0)^shininess`;
    /// zero where the surface faces away from the light.
    pub fn specular_factor(normal: Vec3, to_light: Vec3, to_eye: Vec3, shininess: f32) -> f32 {
        if normal.dot(to_light) <= 0.0 {
            return 0.0;
        }
        let reflected = (-to_light).reflect(normal);
        let s = reflected.dot(to_eye).max(0.0);
        if s <= 0.0 {
            0.0
        } else {
            s.powf(shininess)
        }
    }

    /// The directional-light maths for a light arriving along `to_light`:
    /// `ambient + colour * diffuse_intensity * diffuse + colour * specular_intensity * specular`.
    pub fn phong(
        colour: Vec3,
        ambient_intensity: f32,
        diffuse_intensity: f32,
        to_light: Vec3,
        material: Material,
        normal: Vec3,
        to_eye: Vec3,
    ) -> Vec3 {
        let a = ambient(colour, ambient_intensity);
        let d = colour * (diffuse_intensity * diffuse_factor(normal, to_light));
        let s = colour
            * (material.specular_intensity
                * specular_factor(normal, to_light, to_eye, material.shininess));
        a + d + s
    }

    /// A directional light: the Phong terms for the light's direction.
    pub fn directional_light(
        light: DirectionalLight,
        material: Material,
        normal: Vec3,
        to_eye: Vec3,
    ) -> Vec3 {
        phong(
            light.colour,
            light.ambient_intensity,
            light.diffuse_intensity,
            -light.direction,
            material,
            normal,
            to_eye,
        )
    }

    /// The lecture's linear drop-off: power falls in direct proportion to the
    /// distance, `max(1 - distance / range, 0)`.
    pub fn linear_falloff(distance: f32, range: f32) -> f32 {
        (1.0 - distance / range).max(0.0)
    }

    /// The lecture's attenuation factor:
    /// `1 / (quadratic * distance^2 + linear * distance + constant)`.
    pub fn attenuation(distance: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
        1.0 / (quadratic * distance * distance + linear * distance + constant)
    }

    /// The attenuation clamped to at most 1, so a denominator below 1 near the
    /// light cannot make the light brighter than its colour.
    pub fn attenuation_clamped(distance: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
        attenuation(distance, constant, linear, quadratic).min(1.0)
    }

    /// A point light (lecture): the direction from the difference between the
    /// light's and the fragment's positions, the directional maths applied to
    /// it, and the attenuation applied to ambient, diffuse and specular.
    pub fn point_light(
        light: PointLight,
        material: Material,
        frag_pos: Vec3,
        normal: Vec3,
        eye_pos: Vec3,
    ) -> Vec3 {
        let to_light_v = light.position - frag_pos;
        let distance = to_light_v.length();
        let to_light = to_light_v.normalize();
        let to_eye = (eye_pos - frag_pos).normalize();
        let colour = phong(
            light.colour,
            light.ambient_intensity,
            light.diffuse_intensity,
            to_light,
            material,
            normal,
            to_eye,
        );
        let mut a = attenuation(distance, light.constant, light.linear, light.quadratic);
        if light.clamp_to_one != 0 {
            a = a.min(1.0);
        }
        colour * a
    }

    /// `angleToFragment = lightVector . lightDirection` (lecture): the cosine
    /// of the angle between the spot's axis and the way to the fragment.
    pub fn angle_to_fragment(light_to_fragment: Vec3, spot_direction: Vec3) -> f32 {
        light_to_fragment.dot(spot_direction)
    }

    /// The hard cut-off (lecture): 1 inside the spot (`angleToFragment >
    /// cos(cutOff)`), 0 outside.
    pub fn hard_cutoff(angle_to_fragment: f32, cos_cutoff: f32) -> f32 {
        if angle_to_fragment > cos_cutoff {
            1.0
        } else {
            0.0
        }
    }

    /// The soft edge (lecture):
    /// `spotLightFade = 1 - (1 - angleToFragment) / (1 - cos(cutOff))`.
    pub fn spot_fade(angle_to_fragment: f32, cos_cutoff: f32) -> f32 {
        1.0 - (1.0 - angle_to_fragment) / (1.0 - cos_cutoff)
    }

    /// A spot light (lecture): the point-light colour inside the cut-off,
    /// times the soft-edge fade; black outside.
    pub fn spot_light(
        light: SpotLight,
        material: Material,
        frag_pos: Vec3,
        normal: Vec3,
        eye_pos: Vec3,
    ) -> Vec3 {
        let ray = (frag_pos - light.point.position).normalize();
        let a = angle_to_fragment(ray, light.direction);
        if a > light.cos_cutoff {
            let colour = point_light(light.point, material, frag_pos, normal, eye_pos);
            colour * spot_fade(a, light.cos_cutoff)
        } else {
            Vec3::ZERO
        }
    }

    /// Several directional, point and spot lights summed in one call (the
    /// course's light arrays; the first `directional_count` / `point_count` /
    /// `spot_count` entries are used).
    pub fn shade(
        directionals: [DirectionalLight; 4],
        directional_count: u32,
        points: [PointLight; 4],
        point_count: u32,
        spots: [SpotLight; 4],
        spot_count: u32,
        material: Material,
        frag_pos: Vec3,
        normal: Vec3,
        eye_pos: Vec3,
    ) -> Vec3 {
        let to_eye = (eye_pos - frag_pos).normalize();
        let mut total = Vec3::ZERO;
        for i in 0..MAX_DIRECTIONAL_LIGHTS as usize {
            if (i as u32) < directional_count {
                total += directional_light(directionals[i], material, normal, to_eye);
            }
        }
        for i in 0..MAX_POINT_LIGHTS as usize {
            if (i as u32) < point_count {
                total += point_light(points[i], material, frag_pos, normal, eye_pos);
            }
        }
        for i in 0..MAX_SPOT_LIGHTS as usize {
            if (i as u32) < spot_count {
                total += spot_light(spots[i], material, frag_pos, normal, eye_pos);
            }
        }
        total
    }

    // ---- Numerically stable variants ----

    /// The attenuation denominator in Horner form, `1 / ((q d + l) d + c)`:
    /// one multiplication fewer, same value for d >= 0.
    pub fn attenuation_horner(distance: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
        1.0 / ((quadratic * distance + linear) * distance + constant)
    }

    /// Horner form with fused multiply-adds: two roundings in the denominator.
    pub fn attenuation_fma(distance: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
        1.0 / quadratic
            .mul_add(distance, linear)
            .mul_add(distance, constant)
    }

    /// `|v|` without overflow or underflow for huge or tiny components: scale
    /// by the largest component first (`m * |v / m|`).
    pub fn stable_length(v: Vec3) -> f32 {
        let m = v.abs().max_element();
        if m > 0.0 {
            m * (v / m).length()
        } else {
            0.0
        }
    }

    /// A direction that is safe for the light exactly at the fragment: zero
    /// instead of NaN when the vector has no length.
    pub fn safe_normalize(v: Vec3) -> Vec3 {
        let m = v.abs().max_element();
        if m > 0.0 {
            (v / m).normalize_or_zero()
        } else {
            Vec3::ZERO
        }
    }

    /// `1 - dot(a, b)` for unit vectors, as `0.5 * |a - b|^2`: no cancellation
    /// for nearly parallel vectors (2 % error at 0.02 deg for the naive form,
    /// about 1e-7 for this one).
    pub fn one_minus_dot(a: Vec3, b: Vec3) -> f32 {
        0.5 * a.distance_squared(b)
    }

    /// The lecture's soft edge without cancellation: the distance from the
    /// axis as `0.5 |l - d|^2` and the cone's `1 / (1 - cos)` precomputed in
    /// f64 on the CPU: `1 - one_minus_dot * fade_scale`, clamped to [0, 1].
    pub fn spot_fade_stable(light_to_fragment: Vec3, spot_direction: Vec3, fade_scale: f32) -> f32 {
        (1.0 - one_minus_dot(light_to_fragment, spot_direction) * fade_scale).clamp(0.0, 1.0)
    }

    /// The hard cut-off without cancellation: inside when
    /// `1 - dot < 1 - cos(cutoff)`, both sides computed without subtracting
    /// nearly equal numbers.
    pub fn hard_cutoff_stable(
        light_to_fragment: Vec3,
        spot_direction: Vec3,
        one_minus_cos_cutoff: f32,
    ) -> f32 {
        if one_minus_dot(light_to_fragment, spot_direction) < one_minus_cos_cutoff {
            1.0
        } else {
            0.0
        }
    }

    /// Half the difference `(a - b) / 2`, as `a / 2 - b / 2`: never overflows,
    /// even for coordinates of opposite sign near `f32::MAX`, and exact
    /// halving keeps the direction of `a - b` (only subnormal halves round).
    pub fn half_difference(a: Vec3, b: Vec3) -> Vec3 {
        a * 0.5 - b * 0.5
    }

    /// A point light that is finite for every finite position, fragment and
    /// eye (colours and intensities whose products overflow f32 aside): safe
    /// direction, a distance that cannot overflow (from the half difference,
    /// saturated at `f32::MAX`), Horner denominator, optional clamp.
    pub fn point_light_stable(
        light: PointLight,
        material: Material,
        frag_pos: Vec3,
        normal: Vec3,
        eye_pos: Vec3,
    ) -> Vec3 {
        let half = half_difference(light.position, frag_pos);
        let distance = (2.0 * stable_length(half)).min(F32_MAX);
        let to_light = safe_normalize(half);
        let to_eye = safe_normalize(half_difference(eye_pos, frag_pos));
        let colour = phong(
            light.colour,
            light.ambient_intensity,
            light.diffuse_intensity,
            to_light,
            material,
            normal,
            to_eye,
        );
        let mut a = attenuation_horner(distance, light.constant, light.linear, light.quadratic);
        if light.clamp_to_one != 0 {
            a = a.min(1.0);
        }
        colour * a
    }

    /// A spot light with the stable cone test and fade.
    pub fn spot_light_stable(
        light: SpotLight,
        material: Material,
        frag_pos: Vec3,
        normal: Vec3,
        eye_pos: Vec3,
    ) -> Vec3 {
        let ray = safe_normalize(half_difference(frag_pos, light.point.position));
        let inside = hard_cutoff_stable(ray, light.direction, light.one_minus_cos_cutoff);
        if inside > 0.0 {
            let colour = point_light_stable(light.point, material, frag_pos, normal, eye_pos);
            colour * spot_fade_stable(ray, light.direction, light.fade_scale)
        } else {
            Vec3::ZERO
        }
    }

    /// The distance at which the lecture's attenuation falls to `threshold`:
    /// the positive root of `q d^2 + l d + (c - 1/threshold) = 0`, written
    /// `2 k / (l + sqrt(l^2 + 4 q k))` so that the quadratic formula's
    /// `-l + sqrt(...)` never cancels and `q = 0` needs no special case, with
    /// `k = (1 - c t) / t` from one fused multiply-add, exact where `c t` is
    /// close to 1 (on the CPU always; WGSL allows an unfused `fma`, which the
    /// bound analysis accounts for). Zero when the light never reaches
    /// `threshold` (`1/c <= threshold`).
    pub fn cull_radius(constant: f32, linear: f32, quadratic: f32, threshold: f32) -> f32 {
        let k = (-constant).mul_add(threshold, 1.0) / threshold;
        if k <= 0.0 {
            return 0.0;
        }
        2.0 * k / (linear + (linear * linear + 4.0 * quadratic * k).sqrt())
    }

    // ---- Physically based variants ----

    /// Frostbite/Filament/Bevy: inverse square times a smooth window,
    /// `saturate(1 - (d^2/r^2)^2)^2 / max(d^2, 1e-4)`. The ratio is clamped
    /// to 1 before it is squared, so huge distances cannot overflow.
    pub fn inverse_square_windowed(distance: f32, range: f32) -> f32 {
        let x = (distance / range).min(1.0);
        let x2 = x * x;
        let w = (1.0 - x2 * x2).clamp(0.0, 1.0);
        if x >= 1.0 {
            0.0
        } else {
            w * w / (distance * distance).max(MIN_DISTANCE_SQUARED)
        }
    }

    /// glTF KHR_lights_punctual: `clamp(1 - (d/r)^4, 0, 1) / d^2`, with the
    /// same 1 cm guard as the engines (the extension itself leaves d = 0
    /// open). A light without a range (`range` 0, as the glTF Sample Viewer
    /// passes it, or infinity) has no limit: `1 / max(d^2, 1e-4)`. The
    /// distance comes first, then the range (the Sample Viewer's
    /// `getRangeAttenuation(range, distance)` has them the other way round);
    /// [`crate::GltfRange`] names them.
    pub fn gltf_range_attenuation(distance: f32, range: f32) -> f32 {
        let window = if range > 0.0 {
            let x = (distance / range).min(1.0);
            let x2 = x * x;
            (1.0 - x2 * x2).clamp(0.0, 1.0)
        } else {
            1.0
        };
        window / (distance * distance).max(MIN_DISTANCE_SQUARED)
    }

    /// Unreal's inverse square with a 1 unit (cm) offset: `1 / (d^2 + 1)`.
    pub fn unreal_inverse_square(distance_cm: f32) -> f32 {
        1.0 / (distance_cm * distance_cm + 1.0)
    }

    /// glTF/Filament/Bevy inner-outer cone falloff:
    /// `saturate(cos_angle * scale + offset)^2`, with `scale` and `offset`
    /// precomputed on the CPU ([`crate::SmoothCone`]).
    pub fn smooth_cone(cos_angle: f32, scale: f32, offset: f32) -> f32 {
        let t = (cos_angle * scale + offset).clamp(0.0, 1.0);
        t * t
    }

    /// Bevy's `getDistanceAttenuation(distanceSquare, inverseRangeSquared)`
    /// (`bevy_pbr::lighting`), the windowed inverse square in the squared
    /// form engines pass it: `saturate(1 - (d^2 / r^2)^2)^2 / max(d^2,
    /// 1e-4)`, with no square root. An override of Bevy's function is one
    /// call of this with its own arguments.
    pub fn inverse_square_windowed_from_squares(
        distance_squared: f32,
        inverse_range_squared: f32,
    ) -> f32 {
        let factor = distance_squared * inverse_range_squared;
        let smooth = (1.0 - factor * factor).clamp(0.0, 1.0);
        smooth * smooth / distance_squared.max(MIN_DISTANCE_SQUARED)
    }

    /// The glTF Sample Viewer's spot edge (`punctual.glsl`):
    /// `smoothstep(cos_outer, cos_inner, cos_angle)`, a cubic ramp. The
    /// KHR_lights_punctual sample code (and Filament, Bevy) use a squared
    /// linear ramp instead, [`smooth_cone`]: the two differ by up to 0.296
    /// inside every cone. A cone with `cos_inner <= cos_outer` is a hard
    /// edge at `cos_outer` (GLSL's smoothstep is undefined there).
    pub fn gltf_viewer_spot_edge(cos_angle: f32, cos_outer: f32, cos_inner: f32) -> f32 {
        let width = cos_inner - cos_outer;
        if width > 0.0 {
            let t = ((cos_angle - cos_outer) / width).clamp(0.0, 1.0);
            t * t * (3.0 - 2.0 * t)
        } else if cos_angle >= cos_outer {
            1.0
        } else {
            0.0
        }
    }

    // ---- Shading models engines and tutorials use ----

    /// Blinn-Phong specular factor as LearnOpenGL and learn-wgpu write it:
    /// `max(dot(normal, h), 0)^shininess` with the half vector
    /// `h = normalize(to_light + to_eye)`; zero where the surface faces
    /// away from the light. `to_light` and `to_eye` are unit vectors; where
    /// they are opposite the half vector has no direction and the factor
    /// is 0.
    pub fn blinn_phong_specular(normal: Vec3, to_light: Vec3, to_eye: Vec3, shininess: f32) -> f32 {
        if normal.dot(to_light) <= 0.0 {
            return 0.0;
        }
        let h = (to_light + to_eye).normalize_or_zero();
        normal.dot(h).max(0.0).powf(shininess)
    }

    /// Energy-normalised Blinn-Phong: `(shininess + 8) / (8 pi)` times
    /// [`blinn_phong_specular`], so that the highlight's total reflected
    /// energy stays about constant as it narrows.
    pub fn blinn_phong_normalized(
        normal: Vec3,
        to_light: Vec3,
        to_eye: Vec3,
        shininess: f32,
    ) -> f32 {
        (shininess + 8.0) / (8.0 * std::f32::consts::PI)
            * blinn_phong_specular(normal, to_light, to_eye, shininess)
    }

    /// The GGX (Trowbridge-Reitz) normal distribution as the glTF Sample
    /// Viewer evaluates it (`D_GGX`, operation for operation): `a^2 / (pi
    /// ((n.h)^2 (a^2 - 1) + 1)^2)`, with `a = roughness` (the perceptual
    /// roughness squared). For `a` near 0
    /// and `n.h` near 1 the denominator cancels; [`ggx_distribution_stable`]
    /// does not.
    pub fn ggx_distribution(n_dot_h: f32, roughness: f32) -> f32 {
        let a2 = roughness * roughness;
        let f = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
        a2 / (std::f32::consts::PI * f * f)
    }

    /// Filament's stable GGX distribution (`D_GGX` in its shaders): `1 -
    /// (n.h)^2` as `|n x h|^2`, computed without cancellation, so a smooth
    /// surface's highlight keeps its peak in f32.
    pub fn ggx_distribution_stable(normal: Vec3, h: Vec3, roughness: f32) -> f32 {
        let c = normal.cross(h);
        let one_minus_n_dot_h_squared = c.dot(c);
        let a = normal.dot(h) * roughness;
        let k = roughness / (one_minus_n_dot_h_squared + a * a);
        k * k * (1.0 / std::f32::consts::PI)
    }

    /// The height-correlated Smith visibility term for GGX (Heitz 2014) as
    /// Filament and Bevy write it (`V_SmithGGXCorrelated`, operation for
    /// operation): `0.5 / (n.l sqrt((n.v - a^2 n.v) n.v + a^2) + n.v
    /// sqrt((n.l - a^2 n.l) n.l + a^2))`. Both dot products must be
    /// positive; engines clamp `n.v` to at least 1e-4, as
    /// [`microfacet_specular`] does.
    pub fn smith_ggx_correlated(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> f32 {
        let a2 = roughness * roughness;
        let lambda_v = n_dot_l * ((n_dot_v - a2 * n_dot_v) * n_dot_v + a2).sqrt();
        let lambda_l = n_dot_v * ((n_dot_l - a2 * n_dot_l) * n_dot_l + a2).sqrt();
        0.5 / (lambda_v + lambda_l)
    }

    /// Schlick's Fresnel approximation: `f0 + (f90 - f0) (1 - v.h)^5`.
    pub fn fresnel_schlick(v_dot_h: f32, f0: Vec3, f90: f32) -> Vec3 {
        let m = (1.0 - v_dot_h).clamp(0.0, 1.0);
        let m2 = m * m;
        f0 + (Vec3::splat(f90) - f0) * (m2 * m2 * m)
    }

    /// Lambert's diffuse BRDF, `1 / pi`.
    pub fn lambert_diffuse() -> f32 {
        1.0 / std::f32::consts::PI
    }

    /// Burley's (Disney) diffuse BRDF as Filament writes it (`Fd_Burley`):
    /// `F(n.l, 1, f90) F(n.v, 1, f90) / pi` with `f90 = 0.5 + 2 a (l.h)^2`.
    pub fn burley_diffuse(n_dot_v: f32, n_dot_l: f32, l_dot_h: f32, roughness: f32) -> f32 {
        let f90 = 0.5 + 2.0 * roughness * l_dot_h * l_dot_h;
        let fl = 1.0 + (f90 - 1.0) * (1.0 - n_dot_l).powi(5);
        let fv = 1.0 + (f90 - 1.0) * (1.0 - n_dot_v).powi(5);
        fl * fv * (1.0 / std::f32::consts::PI)
    }

    /// The microfacet specular BRDF as Filament and Bevy evaluate a light:
    /// `D(h) V(v, l) F(v, h)` with the stable GGX distribution,
    /// height-correlated Smith visibility and Schlick's Fresnel (`f90` 1),
    /// `n.v` clamped to 1e-4 as the engines do; zero where the light is
    /// behind the surface. Multiply by `n.l` and the light's radiance for
    /// the reflected light.
    pub fn microfacet_specular(
        normal: Vec3,
        to_light: Vec3,
        to_eye: Vec3,
        roughness: f32,
        f0: Vec3,
    ) -> Vec3 {
        let n_dot_l = normal.dot(to_light);
        if n_dot_l <= 0.0 {
            return Vec3::ZERO;
        }
        let h = (to_light + to_eye).normalize_or_zero();
        let n_dot_v = normal.dot(to_eye).max(1.0e-4);
        let d = ggx_distribution_stable(normal, h, roughness);
        let v = smith_ggx_correlated(n_dot_v, n_dot_l.min(1.0), roughness);
        let f = fresnel_schlick(to_eye.dot(h).max(0.0), f0, 1.0);
        f * (d * v)
    }

    // ---- Scene building blocks ----
    //
    // A scene's shader (and its CPU path) is a sequence of calls of these,
    // one group per light: direction and distance, a falloff, an edge, and
    // the Phong terms scaled by both. Every formula stays in this module.

    /// The lecture's distance between two points: `|a - b|`.
    pub fn lecture_distance(a: Vec3, b: Vec3) -> f32 {
        (a - b).length()
    }

    /// The lecture's unit direction from `b` to `a`: `normalize(a - b)` (NaN
    /// when the points coincide).
    pub fn lecture_direction(a: Vec3, b: Vec3) -> Vec3 {
        (a - b).normalize()
    }

    /// The distance between two points without overflow:
    /// `2 |a/2 - b/2|`, scaled by the largest component, saturated at f32::MAX.
    pub fn stable_distance(a: Vec3, b: Vec3) -> f32 {
        (2.0 * stable_length(half_difference(a, b))).min(F32_MAX)
    }

    /// The unit direction from `b` to `a` without overflow, zero when the
    /// points coincide.
    pub fn stable_direction(a: Vec3, b: Vec3) -> Vec3 {
        safe_normalize(half_difference(a, b))
    }

    /// The lecture's soft edge as a factor: `spot_fade` inside the cut-off
    /// (`angleToFragment > cos(cutOff)`), 0 outside.
    pub fn lecture_spot_edge(angle_to_fragment: f32, cos_cutoff: f32) -> f32 {
        if angle_to_fragment > cos_cutoff {
            spot_fade(angle_to_fragment, cos_cutoff)
        } else {
            0.0
        }
    }

    /// The stable soft edge as a factor: the stable cone test, then the
    /// stable fade.
    pub fn stable_spot_edge(
        light_to_fragment: Vec3,
        spot_direction: Vec3,
        one_minus_cos_cutoff: f32,
        fade_scale: f32,
    ) -> f32 {
        if hard_cutoff_stable(light_to_fragment, spot_direction, one_minus_cos_cutoff) > 0.0 {
            spot_fade_stable(light_to_fragment, spot_direction, fade_scale)
        } else {
            0.0
        }
    }

    /// One light's contribution to a scene: the Phong terms for a light
    /// arriving along `to_light`, scaled by its falloff and its edge.
    /// A term a scene switches off arrives here as a zero intensity.
    pub fn scene_light(
        colour: Vec3,
        ambient_intensity: f32,
        diffuse_intensity: f32,
        to_light: Vec3,
        material: Material,
        normal: Vec3,
        to_eye: Vec3,
        falloff: f32,
        edge: f32,
    ) -> Vec3 {
        phong(
            colour,
            ambient_intensity,
            diffuse_intensity,
            to_light,
            material,
            normal,
            to_eye,
        ) * (falloff * edge)
    }

    /// A directional light in a scene: the Phong terms for the light
    /// arriving against its direction of travel.
    pub fn scene_directional(
        colour: Vec3,
        ambient_intensity: f32,
        diffuse_intensity: f32,
        direction: Vec3,
        material: Material,
        normal: Vec3,
        to_eye: Vec3,
    ) -> Vec3 {
        phong(
            colour,
            ambient_intensity,
            diffuse_intensity,
            -direction,
            material,
            normal,
            to_eye,
        )
    }

    /// A surface's colour under the summed light: `albedo * light`.
    pub fn surface_colour(albedo: Vec3, light: Vec3) -> Vec3 {
        albedo * light
    }
}
