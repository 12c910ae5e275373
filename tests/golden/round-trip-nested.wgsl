// WGSL of light model `round trip of Nested`, generated from its Rust source by #[light_model].

struct Inner {
    v: vec3<f32>,
    _pad_a: u32,
}

struct Nested {
    head: f32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
    inner: Inner,
    tail: f32,
    _pad_d: u32,
    _pad_e: u32,
    _pad_f: u32,
}

@group(0) @binding(0) var<uniform> round_trip_uniform: array<Nested, 4>;
         @group(0) @binding(1) var<storage, read> round_trip_storage: array<Nested>;
         @group(0) @binding(2) var<storage, read_write> round_trip_out: array<u32>;

         @compute @workgroup_size(1)
fn round_trip_main() {
    for (var i: u32 = 0u; i < 4u; i = i + 1u) {
        let base = (i + 0u) * 12u;
        round_trip_out[base + 0u] = bitcast<u32>(round_trip_uniform[i].head);
        round_trip_out[base + 4u] = bitcast<u32>(round_trip_uniform[i].inner.v.x);
        round_trip_out[base + 5u] = bitcast<u32>(round_trip_uniform[i].inner.v.y);
        round_trip_out[base + 6u] = bitcast<u32>(round_trip_uniform[i].inner.v.z);
        round_trip_out[base + 8u] = bitcast<u32>(round_trip_uniform[i].tail);
    }
    for (var i: u32 = 0u; i < 4u; i = i + 1u) {
        let base = (i + 4u) * 12u;
        round_trip_out[base + 0u] = bitcast<u32>(round_trip_storage[i].head);
        round_trip_out[base + 4u] = bitcast<u32>(round_trip_storage[i].inner.v.x);
        round_trip_out[base + 5u] = bitcast<u32>(round_trip_storage[i].inner.v.y);
        round_trip_out[base + 6u] = bitcast<u32>(round_trip_storage[i].inner.v.z);
        round_trip_out[base + 8u] = bitcast<u32>(round_trip_storage[i].tail);
    }
}
