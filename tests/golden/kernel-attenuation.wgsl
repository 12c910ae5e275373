// WGSL of light model `kernel attenuation`, generated from its Rust source by #[light_model].

// The lecture's attenuation factor:
// `1 / (quadratic * distance^2 + linear * distance + constant)`.
fn attenuation(distance_: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
    return 1.0f / ((quadratic * distance_ * distance_) + (linear * distance_) + constant);
}

// Evaluates `attenuation` once per invocation: 4 argument word(s) in, 1 result word(s) out.
@group(0) @binding(0) var<storage, read> kernel_in: array<u32>;
@group(0) @binding(1) var<storage, read_write> kernel_out: array<u32>;
@group(0) @binding(2) var<uniform> kernel_count: vec4<u32>;

@compute @workgroup_size(64)
fn kernel_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if i >= kernel_count.x {
        return;
    }
    let base_in = i * 4u;
    let arg_distance_: f32 = bitcast<f32>(kernel_in[base_in + 0u]);
    let arg_constant: f32 = bitcast<f32>(kernel_in[base_in + 1u]);
    let arg_linear: f32 = bitcast<f32>(kernel_in[base_in + 2u]);
    let arg_quadratic: f32 = bitcast<f32>(kernel_in[base_in + 3u]);
    let result: f32 = attenuation(arg_distance_, arg_constant, arg_linear, arg_quadratic);
    let base_out = i * 1u;
    kernel_out[base_out + 0u] = bitcast<u32>(result);
}
