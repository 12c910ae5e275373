// WGSL of light model `shapes`, generated from its Rust source by #[light_model].

// An array element of a struct field, padded to the 16-byte stride uniform buffers need
// (with members, not attributes, so every consumer keeps the stride).
struct rs_pad_f32 {
    v: f32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
}

// An array element of a struct field, padded to the 16-byte stride uniform buffers need
// (with members, not attributes, so every consumer keeps the stride).
struct rs_pad_i32 {
    v: i32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
}

// An array element of a struct field, padded to the 16-byte stride uniform buffers need
// (with members, not attributes, so every consumer keeps the stride).
struct rs_pad_u32 {
    v: u32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
}

// An array element of a struct field, padded to the 16-byte stride uniform buffers need
// (with members, not attributes, so every consumer keeps the stride).
struct rs_pad_vec2 {
    v: vec2<f32>,
    _pad_a: u32,
    _pad_b: u32,
}

// A padded struct field read whole: `array<f32, 3>`.
fn rs_unpad_f32_x3(a: array<rs_pad_f32, 3>) -> array<f32, 3> {
    var r: array<f32, 3>;
    for (var i = 0u; i < 3u; i = i + 1u) {
        r[i] = a[i].v;
    }
    return r;
}

// A padded struct field read whole: `array<u32, 2>`.
fn rs_unpad_u32_x2(a: array<rs_pad_u32, 2>) -> array<u32, 2> {
    var r: array<u32, 2>;
    for (var i = 0u; i < 2u; i = i + 1u) {
        r[i] = a[i].v;
    }
    return r;
}

// An `array<u32, 2>` stored whole into a padded struct field.
fn rs_repad_u32_x2(a: array<u32, 2>) -> array<rs_pad_u32, 2> {
    var r: array<rs_pad_u32, 2>;
    for (var i = 0u; i < 2u; i = i + 1u) {
        r[i].v = a[i];
    }
    return r;
}

struct Vec3ThenF32 {
    v: vec3<f32>,
    s: f32,
}

struct F32ThenVec3 {
    s: f32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
    v: vec3<f32>,
    _pad_d: u32,
}

struct Vec2ThenVec3 {
    a: vec2<f32>,
    _pad_a: u32,
    _pad_b: u32,
    b: vec3<f32>,
    _pad_c: u32,
}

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

struct ArrayOfVec3 {
    points: array<vec3<f32>, 3>,
    count: u32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
}

struct Mixed {
    a: u32,
    b: f32,
    c: i32,
    _pad_a: u32,
    d: vec4<f32>,
    e: u32,
    _pad_b: u32,
    f: vec2<f32>,
}

// Arrays of scalars and Vec2 in a struct: padded to 16 bytes per
// element in WGSL, plain arrays in Rust.
struct ScalarArrays {
    weights: array<rs_pad_f32, 3>,
    uv: array<rs_pad_vec2, 2>,
    ids: array<rs_pad_u32, 2>,
    offsets: array<rs_pad_i32, 2>,
    tail: f32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
}

// Padded arrays one and two levels down: in a nested struct and in an
// array of structs.
struct Holder {
    head: f32,
    _pad_a: u32,
    _pad_b: u32,
    _pad_c: u32,
    arrays: ScalarArrays,
    many: array<ScalarArrays, 2>,
    last: array<rs_pad_f32, 3>,
}

// An array length given by a module `const`.
const POINTS: u32 = 3u;

const DEFAULT_ARRAYS: ScalarArrays = ScalarArrays(array<rs_pad_f32, 3>(rs_pad_f32(0.25f, 0u, 0u, 0u), rs_pad_f32(0.5f, 0u, 0u, 0u), rs_pad_f32(0.25f, 0u, 0u, 0u)), array<rs_pad_vec2, 2>(rs_pad_vec2(vec2<f32>(0.0f, 0.0f), 0u, 0u), rs_pad_vec2(vec2<f32>(1.0f, 1.0f), 0u, 0u)), array<rs_pad_u32, 2>(rs_pad_u32(1u, 0u, 0u, 0u), rs_pad_u32(2u, 0u, 0u, 0u)), array<rs_pad_i32, 2>(rs_pad_i32((-1i), 0u, 0u, 0u), rs_pad_i32(1i, 0u, 0u, 0u)), 1.0f, 0u, 0u, 0u);

// Functions take and return structs, read fields, index arrays and build values.
fn shift(n: Nested, by: f32) -> Nested {
    let inner: Inner = Inner(n.inner.v + vec3<f32>(by), 0u);
    return Nested(n.head + by, 0u, 0u, 0u, inner, n.tail, 0u, 0u, 0u);
}

fn rotate(h: Holder) -> Holder {
    var out: Holder = h;
    out.arrays.weights[0u].v = h.many[1u].weights[2u].v + h.last[1u].v;
    out.many[0u].uv[1u].v = h.arrays.uv[0u].v;
    out.many[1u] = h.arrays;
    out.last = h.many[0u].weights;
    out.head = f32(h.arrays.ids[1u].v);
    return out;
}

// Reads elements, reads and writes whole arrays, writes elements, and
// builds the struct from a literal and from variables.
fn blend(a: ScalarArrays, t: f32) -> ScalarArrays {
    var w: array<f32, 3> = rs_unpad_f32_x3(a.weights);
    var out: ScalarArrays = a;
    out.weights[1u].v = (w[0u] * t) + a.weights[2u].v;
    out.uv[0u].v += a.uv[1u].v * t;
    out.uv[1u].v.x = a.weights[0u].v;
    out.ids[0u].v += a.ids[1u].v;
    out.offsets = array<rs_pad_i32, 2>(rs_pad_i32(a.offsets[1u].v, 0u, 0u, 0u), rs_pad_i32(a.offsets[0u].v, 0u, 0u, 0u));
    var ids: array<u32, 2> = rs_unpad_u32_x2(out.ids);
    let made: ScalarArrays = ScalarArrays(array<rs_pad_f32, 3>(rs_pad_f32(t, 0u, 0u, 0u), rs_pad_f32(w[1u], 0u, 0u, 0u), rs_pad_f32(w[2u] + DEFAULT_ARRAYS.weights[0u].v, 0u, 0u, 0u)), out.uv, rs_repad_u32_x2(ids), out.offsets, a.tail + f32(a.ids[0u].v), 0u, 0u, 0u);
    var sum: f32 = 0.0f;
    {
        let i_end: u32 = 3u;
        for (var i: u32 = 0u; i < i_end; i = i + 1u) {
            sum += made.weights[i].v;
        }
    }
    var result: ScalarArrays = made;
    result.tail = sum;
    return result;
}

fn pick(a: ArrayOfVec3, i: u32) -> vec3<f32> {
    var sum: vec3<f32> = a.points[0u];
    {
        let k_end: u32 = POINTS;
        for (var k: u32 = 1u; k < k_end; k = k + 1u) {
            if (k) <= i {
                sum += a.points[k];
            }
        }
    }
    return sum;
}
