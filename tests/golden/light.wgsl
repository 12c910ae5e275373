// WGSL of light model `light`, generated from its Rust source by #[light_model].

// Rust `f32::powi`: the square-and-multiply loop of compiler-rt's __powisf2.
fn rs_powi(x: f32, n: i32) -> f32 {
    var a = x;
    var b = n;
    var r = 1.0f;
    loop {
        if (b & 1) != 0 {
            r = r * a;
        }
        b = b / 2;
        if b == 0 {
            break;
        }
        a = a * a;
    }
    return select(r, 1.0f / r, n < 0);
}

// Rust `f32::powf` (IEEE pow): zeros, infinities, 1, NaN and negative bases decided on the bits;
// WGSL's pow (exp2(y * log2(x))) only for |x|^y with finite x != 0 and finite y.
fn rs_powf(x: f32, y: f32) -> f32 {
    let bx = bitcast<u32>(x);
    let by = bitcast<u32>(y);
    let ax = bx & 0x7fffffffu;
    let ay = by & 0x7fffffffu;
    let inf = bitcast<f32>(0x7f800000u | (bx & 0u));
    let nan = bitcast<f32>(0x7fc00000u | (bx & 0u));
    // |y| >= 2^24 is an even integer; below, trunc and i32 are exact.
    let big = ay >= 0x4b800000u;
    let yint = big || trunc(y) == y;
    let odd = !big && yint && (i32(y) & 1) != 0;
    var m = pow(bitcast<f32>(ax), y);
    if ax == 0u || ax == 0x7f800000u {
        m = select(inf, 0.0f, (ax == 0u) == ((by >> 31u) == 0u));
    }
    if ay == 0x7f800000u {
        m = select(select(0.0f, inf, (ax < 0x3f800000u) == ((by >> 31u) != 0u)), 1.0f, ax == 0x3f800000u);
    }
    var r = select(m, -m, odd && (bx >> 31u) != 0u);
    if (bx >> 31u) != 0u && ax != 0u && ax < 0x7f800000u && !yint {
        r = nan;
    }
    if ax > 0x7f800000u || ay > 0x7f800000u {
        r = nan;
    }
    if ay == 0u || bx == 0x3f800000u {
        r = 1.0f;
    }
    return r;
}

// glam `normalize_or_zero`: v * (1 / |v|) when that reciprocal is finite and positive, else zero.
// Decided on dot(v, v) in [2^-126, f32::MAX] (finite: below the bits of infinity), never on
// sqrt(0) or 1 / 0: WGSL leaves sqrt undefined at 0 and below 2^-126, so a vector shorter
// than 2^-63 gives zero.
fn rs_normalize_or_zero_vec3(v: vec3<f32>) -> vec3<f32> {
    let d = dot(v, v);
    return select(vec3<f32>(0.0f), v * (1.0f / sqrt(d)), d >= 1.1754944e-38f && bitcast<u32>(d) < 0x7f800000u);
}

// glam `distance_squared`: |a - b|^2.
fn rs_distance_squared_vec3(a: vec3<f32>, b: vec3<f32>) -> f32 {
    let d = a - b;
    return dot(d, d);
}

// glam `max_element`: `if a > b { a } else { b }`, folded from the last lane.
fn rs_max_element_vec3(v: vec3<f32>) -> f32 {
    var m = v.z;
    m = select(m, v.y, v.y > m);
    m = select(m, v.x, v.x > m);
    return m;
}

// A directional light: colour, ambient and diffuse intensity, direction
// (the way the light travels).
struct DirectionalLight {
    colour: vec3<f32>,
    ambient_intensity: f32,
    direction: vec3<f32>,
    diffuse_intensity: f32,
}

// A point light with the lecture's attenuation coefficients.
// `clamp_to_one` != 0 clamps the attenuation to at most 1 (see
// [`crate::Attenuation::amplification`]).
struct PointLight {
    colour: vec3<f32>,
    ambient_intensity: f32,
    position: vec3<f32>,
    diffuse_intensity: f32,
    constant: f32,
    linear: f32,
    quadratic: f32,
    clamp_to_one: u32,
}

// A spot light: a point light with a direction and a cut-off angle.
// `cos_cutoff` and `one_minus_cos_cutoff` are computed on the CPU in f64
// ([`crate::SpotCone`]); the shader never evaluates `cos` of the angle.
struct SpotLight {
    point: PointLight,
    direction: vec3<f32>,
    cos_cutoff: f32,
    one_minus_cos_cutoff: f32,
    fade_scale: f32,
    _pad_a: u32,
    _pad_b: u32,
}

// Specular intensity and shininess of a surface.
struct Material {
    specular_intensity: f32,
    shininess: f32,
    _pad_a: u32,
    _pad_b: u32,
}

// Smallest squared distance the physically based falloffs divide by
// (Frostbite 2014, Filament, Bevy: a light is at least 1 cm away).
const MIN_DISTANCE_SQUARED: f32 = 0.0001f;

// The largest finite f32.
const F32_MAX: f32 = 0x1.fffffep127f;

// Capacity of the light arrays in one shading call.
const MAX_DIRECTIONAL_LIGHTS: u32 = 4u;

const MAX_POINT_LIGHTS: u32 = 4u;

const MAX_SPOT_LIGHTS: u32 = 4u;

// Ambient term: `colour * ambient_intensity`.
fn ambient(colour: vec3<f32>, ambient_intensity: f32) -> vec3<f32> {
    return colour * ambient_intensity;
}

// Diffuse factor (Lambert): `max(dot(normal, to_light), 0)`.
fn diffuse_factor(normal: vec3<f32>, to_light: vec3<f32>) -> f32 {
    return max(dot(normal, to_light), 0.0f);
}

// Phong specular factor: the light reflected about the normal,
// `r = reflect(-to_light, normal)`, then `max(dot(r, to_eye), 0)^shininess`;
// zero where the surface faces away from the light.
fn specular_factor(normal: vec3<f32>, to_light: vec3<f32>, to_eye: vec3<f32>, shininess: f32) -> f32 {
    if dot(normal, to_light) <= 0.0f {
        return 0.0f;
    }
    let reflected: vec3<f32> = reflect(-to_light, normal);
    let s: f32 = max(dot(reflected, to_eye), 0.0f);
    if s <= 0.0f {
        return 0.0f;
    } else {
        return rs_powf(s, shininess);
    }
}

// The directional-light maths for a light arriving along `to_light`:
// `ambient + colour * diffuse_intensity * diffuse + colour * specular_intensity * specular`.
fn phong(colour: vec3<f32>, ambient_intensity: f32, diffuse_intensity: f32, to_light: vec3<f32>, material: Material, normal: vec3<f32>, to_eye: vec3<f32>) -> vec3<f32> {
    let a: vec3<f32> = ambient(colour, ambient_intensity);
    let d: vec3<f32> = colour * (diffuse_intensity * diffuse_factor(normal, to_light));
    let s: vec3<f32> = colour * (material.specular_intensity * specular_factor(normal, to_light, to_eye, material.shininess));
    return a + d + s;
}

// A directional light: the Phong terms for the light's direction.
fn directional_light(light: DirectionalLight, material: Material, normal: vec3<f32>, to_eye: vec3<f32>) -> vec3<f32> {
    return phong(light.colour, light.ambient_intensity, light.diffuse_intensity, -light.direction, material, normal, to_eye);
}

// The lecture's linear drop-off: power falls in direct proportion to the
// distance, `max(1 - distance / range, 0)`.
fn linear_falloff(distance_: f32, range: f32) -> f32 {
    return max(1.0f - (distance_ / range), 0.0f);
}

// The lecture's attenuation factor:
// `1 / (quadratic * distance^2 + linear * distance + constant)`.
fn attenuation(distance_: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
    return 1.0f / ((quadratic * distance_ * distance_) + (linear * distance_) + constant);
}

// The attenuation clamped to at most 1, so a denominator below 1 near the
// light cannot make the light brighter than its colour.
fn attenuation_clamped(distance_: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
    return min(attenuation(distance_, constant, linear, quadratic), 1.0f);
}

// A point light (lecture): the direction from the difference between the
// light's and the fragment's positions, the directional maths applied to
// it, and the attenuation applied to ambient, diffuse and specular.
fn point_light(light: PointLight, material: Material, frag_pos: vec3<f32>, normal: vec3<f32>, eye_pos: vec3<f32>) -> vec3<f32> {
    let to_light_v: vec3<f32> = light.position - frag_pos;
    let distance_: f32 = length(to_light_v);
    let to_light: vec3<f32> = normalize(to_light_v);
    let to_eye: vec3<f32> = normalize(eye_pos - frag_pos);
    let colour: vec3<f32> = phong(light.colour, light.ambient_intensity, light.diffuse_intensity, to_light, material, normal, to_eye);
    var a: f32 = attenuation(distance_, light.constant, light.linear, light.quadratic);
    if light.clamp_to_one != 0u {
        a = min(a, 1.0f);
    }
    return colour * a;
}

// `angleToFragment = lightVector . lightDirection` (lecture): the cosine
// of the angle between the spot's axis and the way to the fragment.
fn angle_to_fragment(light_to_fragment: vec3<f32>, spot_direction: vec3<f32>) -> f32 {
    return dot(light_to_fragment, spot_direction);
}

// The hard cut-off (lecture): 1 inside the spot (`angleToFragment >
// cos(cutOff)`), 0 outside.
fn hard_cutoff(angle_to_fragment_1: f32, cos_cutoff: f32) -> f32 {
    if angle_to_fragment_1 > cos_cutoff {
        return 1.0f;
    } else {
        return 0.0f;
    }
}

// The soft edge (lecture):
// `spotLightFade = 1 - (1 - angleToFragment) / (1 - cos(cutOff))`.
fn spot_fade(angle_to_fragment_1: f32, cos_cutoff: f32) -> f32 {
    return 1.0f - ((1.0f - angle_to_fragment_1) / (1.0f - cos_cutoff));
}

// A spot light (lecture): the point-light colour inside the cut-off,
// times the soft-edge fade; black outside.
fn spot_light(light: SpotLight, material: Material, frag_pos: vec3<f32>, normal: vec3<f32>, eye_pos: vec3<f32>) -> vec3<f32> {
    let ray: vec3<f32> = normalize(frag_pos - light.point.position);
    let a: f32 = angle_to_fragment(ray, light.direction);
    if a > light.cos_cutoff {
        let colour: vec3<f32> = point_light(light.point, material, frag_pos, normal, eye_pos);
        return colour * spot_fade(a, light.cos_cutoff);
    } else {
        return vec3<f32>(0.0f, 0.0f, 0.0f);
    }
}

// Several directional, point and spot lights summed in one call (the
// course's light arrays; the first `directional_count` / `point_count` /
// `spot_count` entries are used).
fn shade(directionals: array<DirectionalLight, 4>, directional_count: u32, points: array<PointLight, 4>, point_count: u32, spots: array<SpotLight, 4>, spot_count: u32, material: Material, frag_pos: vec3<f32>, normal: vec3<f32>, eye_pos: vec3<f32>) -> vec3<f32> {
    let to_eye: vec3<f32> = normalize(eye_pos - frag_pos);
    var total: vec3<f32> = vec3<f32>(0.0f, 0.0f, 0.0f);
    {
        let i_end: u32 = (MAX_DIRECTIONAL_LIGHTS);
        for (var i: u32 = 0u; i < i_end; i = i + 1u) {
            if (i) < directional_count {
                total += directional_light(directionals[i], material, normal, to_eye);
            }
        }
    }
    {
        let i_1_end: u32 = (MAX_POINT_LIGHTS);
        for (var i_1: u32 = 0u; i_1 < i_1_end; i_1 = i_1 + 1u) {
            if (i_1) < point_count {
                total += point_light(points[i_1], material, frag_pos, normal, eye_pos);
            }
        }
    }
    {
        let i_2_end: u32 = (MAX_SPOT_LIGHTS);
        for (var i_2: u32 = 0u; i_2 < i_2_end; i_2 = i_2 + 1u) {
            if (i_2) < spot_count {
                total += spot_light(spots[i_2], material, frag_pos, normal, eye_pos);
            }
        }
    }
    return total;
}

// The attenuation denominator in Horner form, `1 / ((q d + l) d + c)`:
// one multiplication fewer, same value for d >= 0.
fn attenuation_horner(distance_: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
    return 1.0f / ((((quadratic * distance_) + linear) * distance_) + constant);
}

// Horner form with fused multiply-adds: two roundings in the denominator.
fn attenuation_fma(distance_: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
    return 1.0f / fma(fma(quadratic, distance_, linear), distance_, constant);
}

// `|v|` without overflow or underflow for huge or tiny components: scale
// by the largest component first (`m * |v / m|`).
fn stable_length(v: vec3<f32>) -> f32 {
    let m: f32 = rs_max_element_vec3(abs(v));
    if m > 0.0f {
        return m * length(v / m);
    } else {
        return 0.0f;
    }
}

// A direction that is safe for the light exactly at the fragment: zero
// instead of NaN when the vector has no length.
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let m: f32 = rs_max_element_vec3(abs(v));
    if m > 0.0f {
        return rs_normalize_or_zero_vec3(v / m);
    } else {
        return vec3<f32>(0.0f, 0.0f, 0.0f);
    }
}

// `1 - dot(a, b)` for unit vectors, as `0.5 * |a - b|^2`: no cancellation
// for nearly parallel vectors (2 % error at 0.02 deg for the naive form,
// about 1e-7 for this one).
fn one_minus_dot(a: vec3<f32>, b: vec3<f32>) -> f32 {
    return 0.5f * rs_distance_squared_vec3(a, b);
}

// The lecture's soft edge without cancellation: the distance from the
// axis as `0.5 |l - d|^2` and the cone's `1 / (1 - cos)` precomputed in
// f64 on the CPU: `1 - one_minus_dot * fade_scale`, clamped to [0, 1].
fn spot_fade_stable(light_to_fragment: vec3<f32>, spot_direction: vec3<f32>, fade_scale: f32) -> f32 {
    return clamp(1.0f - (one_minus_dot(light_to_fragment, spot_direction) * fade_scale), 0.0f, 1.0f);
}

// The hard cut-off without cancellation: inside when
// `1 - dot < 1 - cos(cutoff)`, both sides computed without subtracting
// nearly equal numbers.
fn hard_cutoff_stable(light_to_fragment: vec3<f32>, spot_direction: vec3<f32>, one_minus_cos_cutoff: f32) -> f32 {
    if one_minus_dot(light_to_fragment, spot_direction) < one_minus_cos_cutoff {
        return 1.0f;
    } else {
        return 0.0f;
    }
}

// Half the difference `(a - b) / 2`, as `a / 2 - b / 2`: never overflows,
// even for coordinates of opposite sign near `f32::MAX`, and exact
// halving keeps the direction of `a - b` (only subnormal halves round).
fn half_difference(a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    return (a * 0.5f) - (b * 0.5f);
}

// A point light that is finite for every finite position, fragment and
// eye (colours and intensities whose products overflow f32 aside): safe
// direction, a distance that cannot overflow (from the half difference,
// saturated at `f32::MAX`), Horner denominator, optional clamp.
fn point_light_stable(light: PointLight, material: Material, frag_pos: vec3<f32>, normal: vec3<f32>, eye_pos: vec3<f32>) -> vec3<f32> {
    let half: vec3<f32> = half_difference(light.position, frag_pos);
    let distance_: f32 = min(2.0f * stable_length(half), F32_MAX);
    let to_light: vec3<f32> = safe_normalize(half);
    let to_eye: vec3<f32> = safe_normalize(half_difference(eye_pos, frag_pos));
    let colour: vec3<f32> = phong(light.colour, light.ambient_intensity, light.diffuse_intensity, to_light, material, normal, to_eye);
    var a: f32 = attenuation_horner(distance_, light.constant, light.linear, light.quadratic);
    if light.clamp_to_one != 0u {
        a = min(a, 1.0f);
    }
    return colour * a;
}

// A spot light with the stable cone test and fade.
fn spot_light_stable(light: SpotLight, material: Material, frag_pos: vec3<f32>, normal: vec3<f32>, eye_pos: vec3<f32>) -> vec3<f32> {
    let ray: vec3<f32> = safe_normalize(half_difference(frag_pos, light.point.position));
    let inside: f32 = hard_cutoff_stable(ray, light.direction, light.one_minus_cos_cutoff);
    if inside > 0.0f {
        let colour: vec3<f32> = point_light_stable(light.point, material, frag_pos, normal, eye_pos);
        return colour * spot_fade_stable(ray, light.direction, light.fade_scale);
    } else {
        return vec3<f32>(0.0f, 0.0f, 0.0f);
    }
}

// The distance at which the lecture's attenuation falls to `threshold`:
// the positive root of `q d^2 + l d + (c - 1/threshold) = 0`, written
// `2 k / (l + sqrt(l^2 + 4 q k))` so that the quadratic formula's
// `-l + sqrt(...)` never cancels and `q = 0` needs no special case, with
// `k = (1 - c t) / t` from one fused multiply-add, exact where `c t` is
// close to 1 (on the CPU always; WGSL allows an unfused `fma`, which the
// bound analysis accounts for). Zero when the light never reaches
// `threshold` (`1/c <= threshold`).
fn cull_radius(constant: f32, linear: f32, quadratic: f32, threshold: f32) -> f32 {
    let k: f32 = fma(-constant, threshold, 1.0f) / threshold;
    if k <= 0.0f {
        return 0.0f;
    }
    return 2.0f * k / (linear + sqrt((linear * linear) + (4.0f * quadratic * k)));
}

// Frostbite/Filament/Bevy: inverse square times a smooth window,
// `saturate(1 - (d^2/r^2)^2)^2 / max(d^2, 1e-4)`. The ratio is clamped
// to 1 before it is squared, so huge distances cannot overflow.
fn inverse_square_windowed(distance_: f32, range: f32) -> f32 {
    let x: f32 = min(distance_ / range, 1.0f);
    let x2: f32 = x * x;
    let w: f32 = clamp(1.0f - (x2 * x2), 0.0f, 1.0f);
    if x >= 1.0f {
        return 0.0f;
    } else {
        return w * w / max(distance_ * distance_, MIN_DISTANCE_SQUARED);
    }
}

// glTF KHR_lights_punctual: `clamp(1 - (d/r)^4, 0, 1) / d^2`, with the
// same 1 cm guard as the engines (the extension itself leaves d = 0
// open). A light without a range (`range` 0, as the glTF Sample Viewer
// passes it, or infinity) has no limit: `1 / max(d^2, 1e-4)`. The
// distance comes first, then the range (the Sample Viewer's
// `getRangeAttenuation(range, distance)` has them the other way round);
// [`crate::GltfRange`] names them.
fn gltf_range_attenuation(distance_: f32, range: f32) -> f32 {
    var window: f32;
    if range > 0.0f {
        let x: f32 = min(distance_ / range, 1.0f);
        let x2: f32 = x * x;
        window = clamp(1.0f - (x2 * x2), 0.0f, 1.0f);
    } else {
        window = 1.0f;
    }
    return window / max(distance_ * distance_, MIN_DISTANCE_SQUARED);
}

// Unreal's inverse square with a 1 unit (cm) offset: `1 / (d^2 + 1)`.
fn unreal_inverse_square(distance_cm: f32) -> f32 {
    return 1.0f / ((distance_cm * distance_cm) + 1.0f);
}

// glTF/Filament/Bevy inner-outer cone falloff:
// `saturate(cos_angle * scale + offset)^2`, with `scale` and `offset`
// precomputed on the CPU ([`crate::SmoothCone`]).
fn smooth_cone(cos_angle: f32, scale: f32, offset: f32) -> f32 {
    let t: f32 = clamp((cos_angle * scale) + offset, 0.0f, 1.0f);
    return t * t;
}

// Bevy's `getDistanceAttenuation(distanceSquare, inverseRangeSquared)`
// (`bevy_pbr::lighting`), the windowed inverse square in the squared
// form engines pass it: `saturate(1 - (d^2 / r^2)^2)^2 / max(d^2,
// 1e-4)`, with no square root. An override of Bevy's function is one
// call of this with its own arguments.
fn inverse_square_windowed_from_squares(distance_squared: f32, inverse_range_squared: f32) -> f32 {
    let factor: f32 = distance_squared * inverse_range_squared;
    let smooth_: f32 = clamp(1.0f - (factor * factor), 0.0f, 1.0f);
    return smooth_ * smooth_ / max(distance_squared, MIN_DISTANCE_SQUARED);
}

// The glTF Sample Viewer's spot edge (`punctual.glsl`):
// `smoothstep(cos_outer, cos_inner, cos_angle)`, a cubic ramp. The
// KHR_lights_punctual sample code (and Filament, Bevy) use a squared
// linear ramp instead, [`smooth_cone`]: the two differ by up to 0.296
// inside every cone. A cone with `cos_inner <= cos_outer` is a hard
// edge at `cos_outer` (GLSL's smoothstep is undefined there).
fn gltf_viewer_spot_edge(cos_angle: f32, cos_outer: f32, cos_inner: f32) -> f32 {
    let width: f32 = cos_inner - cos_outer;
    if width > 0.0f {
        let t: f32 = clamp((cos_angle - cos_outer) / width, 0.0f, 1.0f);
        return t * t * (3.0f - (2.0f * t));
    } else if cos_angle >= cos_outer {
        return 1.0f;
    } else {
        return 0.0f;
    }
}

// Blinn-Phong specular factor as LearnOpenGL and learn-wgpu write it:
// `max(dot(normal, h), 0)^shininess` with the half vector
// `h = normalize(to_light + to_eye)`; zero where the surface faces
// away from the light. `to_light` and `to_eye` are unit vectors; where
// they are opposite the half vector has no direction and the factor
// is 0.
fn blinn_phong_specular(normal: vec3<f32>, to_light: vec3<f32>, to_eye: vec3<f32>, shininess: f32) -> f32 {
    if dot(normal, to_light) <= 0.0f {
        return 0.0f;
    }
    let h: vec3<f32> = rs_normalize_or_zero_vec3(to_light + to_eye);
    return rs_powf(max(dot(normal, h), 0.0f), shininess);
}

// Energy-normalised Blinn-Phong: `(shininess + 8) / (8 pi)` times
// [`blinn_phong_specular`], so that the highlight's total reflected
// energy stays about constant as it narrows.
fn blinn_phong_normalized(normal: vec3<f32>, to_light: vec3<f32>, to_eye: vec3<f32>, shininess: f32) -> f32 {
    return (shininess + 8.0f) / (8.0f * 3.1415927f) * blinn_phong_specular(normal, to_light, to_eye, shininess);
}

// The GGX (Trowbridge-Reitz) normal distribution as the glTF Sample
// Viewer evaluates it (`D_GGX`, operation for operation): `a^2 / (pi
// ((n.h)^2 (a^2 - 1) + 1)^2)`, with `a = roughness` (the perceptual
// roughness squared). For `a` near 0
// and `n.h` near 1 the denominator cancels; [`ggx_distribution_stable`]
// does not.
fn ggx_distribution(n_dot_h: f32, roughness: f32) -> f32 {
    let a2: f32 = roughness * roughness;
    let f: f32 = (n_dot_h * n_dot_h * (a2 - 1.0f)) + 1.0f;
    return a2 / (3.1415927f * f * f);
}

// Filament's stable GGX distribution (`D_GGX` in its shaders): `1 -
// (n.h)^2` as `|n x h|^2`, computed without cancellation, so a smooth
// surface's highlight keeps its peak in f32.
fn ggx_distribution_stable(normal: vec3<f32>, h: vec3<f32>, roughness: f32) -> f32 {
    let c: vec3<f32> = cross(normal, h);
    let one_minus_n_dot_h_squared: f32 = dot(c, c);
    let a: f32 = dot(normal, h) * roughness;
    let k: f32 = roughness / (one_minus_n_dot_h_squared + (a * a));
    return k * k * (1.0f / 3.1415927f);
}

// The height-correlated Smith visibility term for GGX (Heitz 2014) as
// Filament and Bevy write it (`V_SmithGGXCorrelated`, operation for
// operation): `0.5 / (n.l sqrt((n.v - a^2 n.v) n.v + a^2) + n.v
// sqrt((n.l - a^2 n.l) n.l + a^2))`. Both dot products must be
// positive; engines clamp `n.v` to at least 1e-4, as
// [`microfacet_specular`] does.
fn smith_ggx_correlated(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> f32 {
    let a2: f32 = roughness * roughness;
    let lambda_v: f32 = n_dot_l * sqrt(((n_dot_v - (a2 * n_dot_v)) * n_dot_v) + a2);
    let lambda_l: f32 = n_dot_v * sqrt(((n_dot_l - (a2 * n_dot_l)) * n_dot_l) + a2);
    return 0.5f / (lambda_v + lambda_l);
}

// Schlick's Fresnel approximation: `f0 + (f90 - f0) (1 - v.h)^5`.
fn fresnel_schlick(v_dot_h: f32, f0: vec3<f32>, f90: f32) -> vec3<f32> {
    let m: f32 = clamp(1.0f - v_dot_h, 0.0f, 1.0f);
    let m2: f32 = m * m;
    return f0 + ((vec3<f32>(f90) - f0) * (m2 * m2 * m));
}

// Lambert's diffuse BRDF, `1 / pi`.
fn lambert_diffuse() -> f32 {
    return 1.0f / 3.1415927f;
}

// Burley's (Disney) diffuse BRDF as Filament writes it (`Fd_Burley`):
// `F(n.l, 1, f90) F(n.v, 1, f90) / pi` with `f90 = 0.5 + 2 a (l.h)^2`.
fn burley_diffuse(n_dot_v: f32, n_dot_l: f32, l_dot_h: f32, roughness: f32) -> f32 {
    let f90: f32 = 0.5f + (2.0f * roughness * l_dot_h * l_dot_h);
    let fl: f32 = 1.0f + ((f90 - 1.0f) * rs_powi(1.0f - n_dot_l, 5i));
    let fv: f32 = 1.0f + ((f90 - 1.0f) * rs_powi(1.0f - n_dot_v, 5i));
    return fl * fv * (1.0f / 3.1415927f);
}

// The microfacet specular BRDF as Filament and Bevy evaluate a light:
// `D(h) V(v, l) F(v, h)` with the stable GGX distribution,
// height-correlated Smith visibility and Schlick's Fresnel (`f90` 1),
// `n.v` clamped to 1e-4 as the engines do; zero where the light is
// behind the surface. Multiply by `n.l` and the light's radiance for
// the reflected light.
fn microfacet_specular(normal: vec3<f32>, to_light: vec3<f32>, to_eye: vec3<f32>, roughness: f32, f0: vec3<f32>) -> vec3<f32> {
    let n_dot_l: f32 = dot(normal, to_light);
    if n_dot_l <= 0.0f {
        return vec3<f32>(0.0f, 0.0f, 0.0f);
    }
    let h: vec3<f32> = rs_normalize_or_zero_vec3(to_light + to_eye);
    let n_dot_v: f32 = max(dot(normal, to_eye), 0.0001f);
    let d: f32 = ggx_distribution_stable(normal, h, roughness);
    let v: f32 = smith_ggx_correlated(n_dot_v, min(n_dot_l, 1.0f), roughness);
    let f: vec3<f32> = fresnel_schlick(max(dot(to_eye, h), 0.0f), f0, 1.0f);
    return f * (d * v);
}

// The lecture's distance between two points: `|a - b|`.
fn lecture_distance(a: vec3<f32>, b: vec3<f32>) -> f32 {
    return length(a - b);
}

// The lecture's unit direction from `b` to `a`: `normalize(a - b)` (NaN
// when the points coincide).
fn lecture_direction(a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    return normalize(a - b);
}

// The distance between two points without overflow:
// `2 |a/2 - b/2|`, scaled by the largest component, saturated at f32::MAX.
fn stable_distance(a: vec3<f32>, b: vec3<f32>) -> f32 {
    return min(2.0f * stable_length(half_difference(a, b)), F32_MAX);
}

// The unit direction from `b` to `a` without overflow, zero when the
// points coincide.
fn stable_direction(a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    return safe_normalize(half_difference(a, b));
}

// The lecture's soft edge as a factor: `spot_fade` inside the cut-off
// (`angleToFragment > cos(cutOff)`), 0 outside.
fn lecture_spot_edge(angle_to_fragment_1: f32, cos_cutoff: f32) -> f32 {
    if angle_to_fragment_1 > cos_cutoff {
        return spot_fade(angle_to_fragment_1, cos_cutoff);
    } else {
        return 0.0f;
    }
}

// The stable soft edge as a factor: the stable cone test, then the
// stable fade.
fn stable_spot_edge(light_to_fragment: vec3<f32>, spot_direction: vec3<f32>, one_minus_cos_cutoff: f32, fade_scale: f32) -> f32 {
    if hard_cutoff_stable(light_to_fragment, spot_direction, one_minus_cos_cutoff) > 0.0f {
        return spot_fade_stable(light_to_fragment, spot_direction, fade_scale);
    } else {
        return 0.0f;
    }
}

// One light's contribution to a scene: the Phong terms for a light
// arriving along `to_light`, scaled by its falloff and its edge.
// A term a scene switches off arrives here as a zero intensity.
fn scene_light(colour: vec3<f32>, ambient_intensity: f32, diffuse_intensity: f32, to_light: vec3<f32>, material: Material, normal: vec3<f32>, to_eye: vec3<f32>, falloff: f32, edge: f32) -> vec3<f32> {
    return phong(colour, ambient_intensity, diffuse_intensity, to_light, material, normal, to_eye) * (falloff * edge);
}

// A directional light in a scene: the Phong terms for the light
// arriving against its direction of travel.
fn scene_directional(colour: vec3<f32>, ambient_intensity: f32, diffuse_intensity: f32, direction: vec3<f32>, material: Material, normal: vec3<f32>, to_eye: vec3<f32>) -> vec3<f32> {
    return phong(colour, ambient_intensity, diffuse_intensity, -direction, material, normal, to_eye);
}

// A surface's colour under the summed light: `albedo * light`.
fn surface_colour(albedo: vec3<f32>, light: vec3<f32>) -> vec3<f32> {
    return albedo * light;
}
