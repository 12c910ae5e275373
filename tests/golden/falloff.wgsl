// WGSL of light model `falloff`, generated from its Rust source by #[light_model].

const EPS: f32 = 0.0001f;

fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 {
    return 1.0f / ((((q * d) * d) + (l * d)) + c);
}

// A user's own smooth falloff between two radii.
fn smooth_falloff(p: vec3<f32>, centre: vec3<f32>, inner: f32, outer: f32) -> f32 {
    let d: f32 = distance(p, centre);
    let t: f32 = clamp((outer - d) / max(outer - inner, EPS), 0.0f, 1.0f);
    return (t * t) * (3.0f - (2.0f * t));
}
