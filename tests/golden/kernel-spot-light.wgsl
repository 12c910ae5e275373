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

// The lecture's attenuation factor:
// `1 / (quadratic * distance^2 + linear * distance + constant)`.
fn attenuation(distance_: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
    return 1.0f / ((quadratic * distance_ * distance_) + (linear * distance_) + constant);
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


// Kernel bindings: arguments and results as 32-bit words.
@group(0) @binding(0) var<storage, read> kernel_in: array<u32>;
@group(0) @binding(1) var<storage, read_write> kernel_out: array<u32>;
@group(0) @binding(2) var<uniform> kernel_count: vec4<u32>;

// Reads one argument tuple of `spot_light` (33 word(s) from `base_in`) and calls it.
fn kernel_call_spot_light(base_in: u32) -> vec3<f32> {
    let arg_light: SpotLight = SpotLight(PointLight(vec3<f32>(bitcast<f32>(kernel_in[base_in + 0u]), bitcast<f32>(kernel_in[base_in + 1u]), bitcast<f32>(kernel_in[base_in + 2u])), bitcast<f32>(kernel_in[base_in + 3u]), vec3<f32>(bitcast<f32>(kernel_in[base_in + 4u]), bitcast<f32>(kernel_in[base_in + 5u]), bitcast<f32>(kernel_in[base_in + 6u])), bitcast<f32>(kernel_in[base_in + 7u]), bitcast<f32>(kernel_in[base_in + 8u]), bitcast<f32>(kernel_in[base_in + 9u]), bitcast<f32>(kernel_in[base_in + 10u]), kernel_in[base_in + 11u]), vec3<f32>(bitcast<f32>(kernel_in[base_in + 12u]), bitcast<f32>(kernel_in[base_in + 13u]), bitcast<f32>(kernel_in[base_in + 14u])), bitcast<f32>(kernel_in[base_in + 15u]), bitcast<f32>(kernel_in[base_in + 16u]), bitcast<f32>(kernel_in[base_in + 17u]), 0u, 0u);
    let arg_material: Material = Material(bitcast<f32>(kernel_in[base_in + 20u]), bitcast<f32>(kernel_in[base_in + 21u]), 0u, 0u);
    let arg_frag_pos: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 24u]), bitcast<f32>(kernel_in[base_in + 25u]), bitcast<f32>(kernel_in[base_in + 26u]));
    let arg_normal: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 27u]), bitcast<f32>(kernel_in[base_in + 28u]), bitcast<f32>(kernel_in[base_in + 29u]));
    let arg_eye_pos: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 30u]), bitcast<f32>(kernel_in[base_in + 31u]), bitcast<f32>(kernel_in[base_in + 32u]));
    return spot_light(arg_light, arg_material, arg_frag_pos, arg_normal, arg_eye_pos);
}

// Reads one argument tuple of `spot_light` as `kernel_call_spot_light` does, and folds its words.
fn kernel_fold_spot_light(base_in: u32) -> u32 {
    var acc: u32 = 0u;
    let arg_light: SpotLight = SpotLight(PointLight(vec3<f32>(bitcast<f32>(kernel_in[base_in + 0u]), bitcast<f32>(kernel_in[base_in + 1u]), bitcast<f32>(kernel_in[base_in + 2u])), bitcast<f32>(kernel_in[base_in + 3u]), vec3<f32>(bitcast<f32>(kernel_in[base_in + 4u]), bitcast<f32>(kernel_in[base_in + 5u]), bitcast<f32>(kernel_in[base_in + 6u])), bitcast<f32>(kernel_in[base_in + 7u]), bitcast<f32>(kernel_in[base_in + 8u]), bitcast<f32>(kernel_in[base_in + 9u]), bitcast<f32>(kernel_in[base_in + 10u]), kernel_in[base_in + 11u]), vec3<f32>(bitcast<f32>(kernel_in[base_in + 12u]), bitcast<f32>(kernel_in[base_in + 13u]), bitcast<f32>(kernel_in[base_in + 14u])), bitcast<f32>(kernel_in[base_in + 15u]), bitcast<f32>(kernel_in[base_in + 16u]), bitcast<f32>(kernel_in[base_in + 17u]), 0u, 0u);
    let arg_material: Material = Material(bitcast<f32>(kernel_in[base_in + 20u]), bitcast<f32>(kernel_in[base_in + 21u]), 0u, 0u);
    let arg_frag_pos: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 24u]), bitcast<f32>(kernel_in[base_in + 25u]), bitcast<f32>(kernel_in[base_in + 26u]));
    let arg_normal: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 27u]), bitcast<f32>(kernel_in[base_in + 28u]), bitcast<f32>(kernel_in[base_in + 29u]));
    let arg_eye_pos: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 30u]), bitcast<f32>(kernel_in[base_in + 31u]), bitcast<f32>(kernel_in[base_in + 32u]));
    acc = acc ^ bitcast<u32>(arg_light.point.colour.x);
    acc = acc ^ bitcast<u32>(arg_light.point.colour.y);
    acc = acc ^ bitcast<u32>(arg_light.point.colour.z);
    acc = acc ^ bitcast<u32>(arg_light.point.ambient_intensity);
    acc = acc ^ bitcast<u32>(arg_light.point.position.x);
    acc = acc ^ bitcast<u32>(arg_light.point.position.y);
    acc = acc ^ bitcast<u32>(arg_light.point.position.z);
    acc = acc ^ bitcast<u32>(arg_light.point.diffuse_intensity);
    acc = acc ^ bitcast<u32>(arg_light.point.constant);
    acc = acc ^ bitcast<u32>(arg_light.point.linear);
    acc = acc ^ bitcast<u32>(arg_light.point.quadratic);
    acc = acc ^ arg_light.point.clamp_to_one;
    acc = acc ^ bitcast<u32>(arg_light.direction.x);
    acc = acc ^ bitcast<u32>(arg_light.direction.y);
    acc = acc ^ bitcast<u32>(arg_light.direction.z);
    acc = acc ^ bitcast<u32>(arg_light.cos_cutoff);
    acc = acc ^ bitcast<u32>(arg_light.one_minus_cos_cutoff);
    acc = acc ^ bitcast<u32>(arg_light.fade_scale);
    acc = acc ^ bitcast<u32>(arg_material.specular_intensity);
    acc = acc ^ bitcast<u32>(arg_material.shininess);
    acc = acc ^ bitcast<u32>(arg_frag_pos.x);
    acc = acc ^ bitcast<u32>(arg_frag_pos.y);
    acc = acc ^ bitcast<u32>(arg_frag_pos.z);
    acc = acc ^ bitcast<u32>(arg_normal.x);
    acc = acc ^ bitcast<u32>(arg_normal.y);
    acc = acc ^ bitcast<u32>(arg_normal.z);
    acc = acc ^ bitcast<u32>(arg_eye_pos.x);
    acc = acc ^ bitcast<u32>(arg_eye_pos.y);
    acc = acc ^ bitcast<u32>(arg_eye_pos.z);
    return acc;
}

// Evaluates `spot_light` once per invocation: 33 argument word(s) in, 3 result word(s) out.
@compute @workgroup_size(64)
fn kernel_spot_light(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    let result: vec3<f32> = kernel_call_spot_light(i * 33u);
    let base_out = i * 3u;
    kernel_out[base_out + 0u] = bitcast<u32>(result.x);
    kernel_out[base_out + 1u] = bitcast<u32>(result.y);
    kernel_out[base_out + 2u] = bitcast<u32>(result.z);
}

// Benchmark entry of `spot_light`: repeated evaluations, folded (see lighting_core::report).
@compute @workgroup_size(64)
fn kernel_bench_spot_light(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    var acc: u32 = 0u;
    for (var r: u32 = 0u; r < kernel_count.y; r = r + 1u) {
    let j = (i + r * 7919u) % kernel_count.x;
    let base_in = j * 33u;
    let result: vec3<f32> = kernel_call_spot_light(base_in);
    acc = acc ^ bitcast<u32>(result.x);
    acc = acc ^ bitcast<u32>(result.y);
    acc = acc ^ bitcast<u32>(result.z);
    }
    kernel_out[i * 3u] = acc;
}

// Benchmark entry of `spot_light`, without the call: repeated evaluations, folded (see lighting_core::report).
@compute @workgroup_size(64)
fn kernel_bench_empty_spot_light(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    var acc: u32 = 0u;
    for (var r: u32 = 0u; r < kernel_count.y; r = r + 1u) {
    let j = (i + r * 7919u) % kernel_count.x;
    let base_in = j * 33u;
    acc = acc ^ kernel_fold_spot_light(base_in);
    }
    kernel_out[i * 3u] = acc;
}
