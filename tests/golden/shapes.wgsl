// WGSL of light model `shapes`, generated from its Rust source by #[light_model].

struct Vec3ThenF32 {
    @align(16) v: vec3<f32>,
    s: f32,
}

struct F32ThenVec3 {
    @align(16) s: f32,
    v: vec3<f32>,
}

struct Vec2ThenVec3 {
    @align(16) a: vec2<f32>,
    b: vec3<f32>,
}

struct Inner {
    @align(16) v: vec3<f32>,
}

struct Nested {
    @align(16) head: f32,
    @align(16) @size(16) inner: Inner,
    tail: f32,
}

struct ArrayOfVec3 {
    @align(16) points: array<vec3<f32>, 3>,
    count: u32,
}

struct Mixed {
    @align(16) a: u32,
    b: f32,
    c: i32,
    d: vec4<f32>,
    e: u32,
    f: vec2<f32>,
}

// Functions take and return structs, read fields, index arrays and build values.
fn shift(n: Nested, by: f32) -> Nested {
    let inner: Inner = Inner(n.inner.v + vec3<f32>(by));
    return Nested(n.head + by, inner, n.tail);
}

fn pick(a: ArrayOfVec3, i: u32) -> vec3<f32> {
    var sum: vec3<f32> = a.points[0i];
    {
        let k_end: u32 = 3u;
        for (var k: u32 = 1u; k < k_end; k = k + 1u) {
            if (k) <= i {
                sum += a.points[k];
            }
        }
    }
    return sum;
}
