// The lecture's attenuation factor:
// `1 / (quadratic * distance^2 + linear * distance + constant)`.
fn attenuation(distance_: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
    return 1.0f / ((quadratic * distance_ * distance_) + (linear * distance_) + constant);
}


// Kernel bindings: arguments and results as 32-bit words.
@group(0) @binding(0) var<storage, read> kernel_in: array<u32>;
@group(0) @binding(1) var<storage, read_write> kernel_out: array<u32>;
@group(0) @binding(2) var<uniform> kernel_count: vec4<u32>;

// Reads one argument tuple of `attenuation` (4 word(s) from `base_in`) and calls it.
fn kernel_call_attenuation(base_in: u32) -> f32 {
    let arg_distance_: f32 = bitcast<f32>(kernel_in[base_in + 0u]);
    let arg_constant: f32 = bitcast<f32>(kernel_in[base_in + 1u]);
    let arg_linear: f32 = bitcast<f32>(kernel_in[base_in + 2u]);
    let arg_quadratic: f32 = bitcast<f32>(kernel_in[base_in + 3u]);
    return attenuation(arg_distance_, arg_constant, arg_linear, arg_quadratic);
}

// Reads one argument tuple of `attenuation` as `kernel_call_attenuation` does, and folds its words.
fn kernel_fold_attenuation(base_in: u32) -> u32 {
    var acc: u32 = 0u;
    let arg_distance_: f32 = bitcast<f32>(kernel_in[base_in + 0u]);
    let arg_constant: f32 = bitcast<f32>(kernel_in[base_in + 1u]);
    let arg_linear: f32 = bitcast<f32>(kernel_in[base_in + 2u]);
    let arg_quadratic: f32 = bitcast<f32>(kernel_in[base_in + 3u]);
    acc = acc ^ bitcast<u32>(arg_distance_);
    acc = acc ^ bitcast<u32>(arg_constant);
    acc = acc ^ bitcast<u32>(arg_linear);
    acc = acc ^ bitcast<u32>(arg_quadratic);
    return acc;
}

// Evaluates `attenuation` once per invocation: 4 argument word(s) in, 1 result word(s) out.
@compute @workgroup_size(64)
fn kernel_attenuation(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    let result: f32 = kernel_call_attenuation(i * 4u);
    let base_out = i * 1u;
    kernel_out[base_out + 0u] = bitcast<u32>(result);
}

// Benchmark entry of `attenuation`: repeated evaluations, folded (see lighting_core::report).
@compute @workgroup_size(64)
fn kernel_bench_attenuation(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    var acc: u32 = 0u;
    for (var r: u32 = 0u; r < kernel_count.y; r = r + 1u) {
    let j = (i + r * 7919u) % kernel_count.x;
    let base_in = j * 4u;
    let result: f32 = kernel_call_attenuation(base_in);
    acc = acc ^ bitcast<u32>(result);
    }
    kernel_out[i * 1u] = acc;
}

// Benchmark entry of `attenuation`, without the call: repeated evaluations, folded (see lighting_core::report).
@compute @workgroup_size(64)
fn kernel_bench_empty_attenuation(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    var acc: u32 = 0u;
    for (var r: u32 = 0u; r < kernel_count.y; r = r + 1u) {
    let j = (i + r * 7919u) % kernel_count.x;
    let base_in = j * 4u;
    acc = acc ^ kernel_fold_attenuation(base_in);
    }
    kernel_out[i * 1u] = acc;
}
