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

// One light's Lambert term with inverse-square falloff, softened by
// the light's radius (finite with the light at the fragment).
fn one(l: Light, p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    let d: vec3<f32> = l.position - p;
    let d2: f32 = dot(d, d) + (l.radius * l.radius);
    let ndl: f32 = max(dot(n, d), 0.0f) / sqrt(d2);
    return l.color * (l.intensity * ndl / d2);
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


// Kernel bindings: arguments and results as 32-bit words.
@group(0) @binding(0) var<storage, read> kernel_in: array<u32>;
@group(0) @binding(1) var<storage, read_write> kernel_out: array<u32>;
@group(0) @binding(2) var<uniform> kernel_count: vec4<u32>;

// Reads one argument tuple of `weighted` (6 word(s) from `base_in`) and calls it.
fn kernel_call_weighted(base_in: u32) -> vec3<f32> {
    let arg_p: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 0u]), bitcast<f32>(kernel_in[base_in + 1u]), bitcast<f32>(kernel_in[base_in + 2u]));
    let arg_n: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 3u]), bitcast<f32>(kernel_in[base_in + 4u]), bitcast<f32>(kernel_in[base_in + 5u]));
    return weighted(arg_p, arg_n);
}

// Reads one argument tuple of `weighted` as `kernel_call_weighted` does, and folds its words.
fn kernel_fold_weighted(base_in: u32) -> u32 {
    var acc: u32 = 0u;
    let arg_p: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 0u]), bitcast<f32>(kernel_in[base_in + 1u]), bitcast<f32>(kernel_in[base_in + 2u]));
    let arg_n: vec3<f32> = vec3<f32>(bitcast<f32>(kernel_in[base_in + 3u]), bitcast<f32>(kernel_in[base_in + 4u]), bitcast<f32>(kernel_in[base_in + 5u]));
    acc = acc ^ bitcast<u32>(arg_p.x);
    acc = acc ^ bitcast<u32>(arg_p.y);
    acc = acc ^ bitcast<u32>(arg_p.z);
    acc = acc ^ bitcast<u32>(arg_n.x);
    acc = acc ^ bitcast<u32>(arg_n.y);
    acc = acc ^ bitcast<u32>(arg_n.z);
    return acc;
}

// Evaluates `weighted` once per invocation: 6 argument word(s) in, 3 result word(s) out.
@compute @workgroup_size(64)
fn kernel_weighted(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    let result: vec3<f32> = kernel_call_weighted(i * 6u);
    let base_out = i * 3u;
    kernel_out[base_out + 0u] = bitcast<u32>(result.x);
    kernel_out[base_out + 1u] = bitcast<u32>(result.y);
    kernel_out[base_out + 2u] = bitcast<u32>(result.z);
}

// Benchmark entry of `weighted`: repeated evaluations, folded (see lighting_core::report).
@compute @workgroup_size(64)
fn kernel_bench_weighted(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    var acc: u32 = 0u;
    for (var r: u32 = 0u; r < kernel_count.y; r = r + 1u) {
    let j = (i + r * 7919u) % kernel_count.x;
    let base_in = j * 6u;
    let result: vec3<f32> = kernel_call_weighted(base_in);
    acc = acc ^ bitcast<u32>(result.x);
    acc = acc ^ bitcast<u32>(result.y);
    acc = acc ^ bitcast<u32>(result.z);
    }
    kernel_out[i * 3u] = acc;
}

// Benchmark entry of `weighted`, without the call: repeated evaluations, folded (see lighting_core::report).
@compute @workgroup_size(64)
fn kernel_bench_empty_weighted(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    var acc: u32 = 0u;
    for (var r: u32 = 0u; r < kernel_count.y; r = r + 1u) {
    let j = (i + r * 7919u) % kernel_count.x;
    let base_in = j * 6u;
    acc = acc ^ kernel_fold_weighted(base_in);
    }
    kernel_out[i * 3u] = acc;
}
