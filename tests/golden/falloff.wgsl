// WGSL of light model `falloff`, generated from its Rust source by #[light_model].

// A private struct with private fields, used by a private function:
// the generated twins and kernels must not trip over either.
struct Window {
    @align(16) range: f32,
    sharpness: f32,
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
    return max(1.0f - pow(x, w.sharpness), 0.0f);
}

fn window_falloff(d: f32, range: f32) -> f32 {
    return windowed(d, Window(range, 4.0f));
}
