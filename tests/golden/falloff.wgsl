// WGSL of light model `falloff`, generated from its Rust source by #[light_model].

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

// A private struct with private fields, used by a private function:
// the generated twins and kernels must not trip over either.
struct Window {
    range: f32,
    sharpness: f32,
    _pad_a: u32,
    _pad_b: u32,
}

const EPS: f32 = 0.0001f;

fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 {
    return 1.0f / ((q * d * d) + (l * d) + c);
}

// A user's own smooth falloff between two radii.
fn smooth_falloff(p: vec3<f32>, centre: vec3<f32>, inner: f32, outer: f32) -> f32 {
    let d: f32 = distance(p, centre);
    let t: f32 = clamp((outer - d) / max(outer - inner, EPS), 0.0f, 1.0f);
    return t * t * (3.0f - (2.0f * t));
}

fn windowed(d: f32, w: Window) -> f32 {
    let x: f32 = min(d / w.range, 1.0f);
    return max(1.0f - rs_powf(x, w.sharpness), 0.0f);
}

fn window_falloff(d: f32, range: f32) -> f32 {
    return windowed(d, Window(range, 4.0f, 0u, 0u));
}
