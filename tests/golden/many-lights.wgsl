// WGSL of light model `many_lights`, generated from its Rust source by #[light_model].

struct Light {
    position: vec3<f32>,
    intensity: f32,
    color: vec3<f32>,
    radius: f32,
}

// The slice parameter `lights`: a runtime-sized array in a storage buffer.
@group(1) @binding(0) var<storage, read> lights: array<Light>;

// The slice parameter `weights`: a runtime-sized array in a storage buffer.
@group(1) @binding(1) var<storage, read> weights: array<f32>;

// The slice parameter `points`: a runtime-sized array in a storage buffer.
@group(1) @binding(2) var<storage, read> points: array<vec3<f32>>;

// One light's Lambert term with inverse-square falloff, softened by
// the light's radius (finite with the light at the fragment).
fn one(l: Light, p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    let d: vec3<f32> = l.position - p;
    let d2: f32 = dot(d, d) + (l.radius * l.radius);
    let ndl: f32 = max(dot(n, d), 0.0f) / sqrt(d2);
    return l.color * (l.intensity * ndl / d2);
}

// Every light of the slice.
fn shade(p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    var sum: vec3<f32> = vec3<f32>(0.0f, 0.0f, 0.0f);
    {
        let i_end: u32 = arrayLength(&lights);
        for (var i: u32 = 0u; i < i_end; i = i + 1u) {
            let l: Light = lights[i];
            sum += one(l, p, n);
        }
    }
    return sum;
}

// The slice passed on to a callee, and its length as a number.
fn shade_mean(p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    return shade(p, n) / f32(arrayLength(&lights));
}

// Two slices of different element types, a `while` over one of them.
fn weighted(p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    var sum: vec3<f32> = vec3<f32>(0.0f, 0.0f, 0.0f);
    var i: u32 = 0u;
    while (i < arrayLength(&lights)) && (i < arrayLength(&weights)) {
        sum += one(lights[i], p, n) * weights[i];
        i += 1u;
    }
    return sum;
}

// A surface lit by every light of the slice: the signature a render
// takes (`Shading::of_model_slices`).
fn surface(position: vec3<f32>, normal: vec3<f32>, albedo: vec3<f32>, eye: vec3<f32>) -> vec3<f32> {
    let ambient: f32 = 0.02f * min(length(eye - position), 1.0f);
    return albedo * (shade(position, normal) + vec3<f32>(ambient));
}

// A slice of vectors (16-byte stride in the storage buffer).
fn nearest(p: vec3<f32>) -> f32 {
    var best: f32 = 0x1.fffffep127f;
    {
        let i_end: u32 = arrayLength(&points);
        for (var i: u32 = 0u; i < i_end; i = i + 1u) {
            let q: vec3<f32> = points[i];
            best = min(best, length(q - p));
        }
    }
    return best;
}
