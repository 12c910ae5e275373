// WGSL of light model `subset`, generated from its Rust source by #[light_model].

// Rust `f32::round`: halfway cases away from zero.
fn rs_round(x: f32) -> f32 {
    let t = trunc(x);
    return select(t, t + sign(x), abs(x - t) >= 0.5f);
}

// Rust `f32::fract`: x - trunc(x).
fn rs_fract(x: f32) -> f32 {
    return x - trunc(x);
}

// Rust `f32::signum`: the sign bit decides, so +0 gives 1 and -0 gives -1.
fn rs_signum(x: f32) -> f32 {
    return select(1.0f, -1.0f, (bitcast<u32>(x) & 0x80000000u) != 0u);
}

// Rust `f32::powi`: the square-and-multiply loop of compiler-rt's __powisf2.
fn rs_powi(x: f32, n: i32) -> f32 {
    var a = x;
    var b = n;
    var r = 1.0f;
    loop {
        if (b & 1) != 0 {
            r = r * a;
        }
        b = b / 2;
        if b == 0 {
            break;
        }
        a = a * a;
    }
    return select(r, 1.0f / r, n < 0);
}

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

// Rust `f32::atan2` (IEEE atan2): zeros and infinities decided on the bits, the sign
// always y's; WGSL's atan2 (accurate for normal, finite operands) for the rest.
fn rs_atan2(y: f32, x: f32) -> f32 {
    let by = bitcast<u32>(y);
    let bx = bitcast<u32>(x);
    let ay = by & 0x7fffffffu;
    let ax = bx & 0x7fffffffu;
    let xneg = (bx >> 31u) != 0u;
    var r = abs(atan2(y, x));
    if ax == 0u {
        r = 1.57079637f;
    }
    if ay == 0u {
        r = select(0.0f, 3.14159274f, xneg);
    }
    if ax == 0x7f800000u {
        r = select(select(0.0f, 3.14159274f, xneg), select(0.785398185f, 2.35619450f, xneg), ay == 0x7f800000u);
    } else if ay == 0x7f800000u {
        r = 1.57079637f;
    }
    r = bitcast<f32>(bitcast<u32>(r) | (by & 0x80000000u));
    return select(r, y + x, ax > 0x7f800000u || ay > 0x7f800000u);
}

// Rust `f32 % f32` (fmod): a finite x % an infinite y is x; WGSL's x - y * trunc(x / y) otherwise.
fn rs_rem(x: f32, y: f32) -> f32 {
    let inf_y = (bitcast<u32>(y) & 0x7fffffffu) == 0x7f800000u;
    let finite_x = (bitcast<u32>(x) & 0x7fffffffu) < 0x7f800000u;
    return select(x % y, x, inf_y && finite_x);
}

// Rust `f32 as i32`: NaN gives 0, out of range saturates (2^31 is 0x4f000000).
fn rs_f32_to_i32(x: f32) -> i32 {
    let b = bitcast<u32>(x);
    let m = b & 0x7fffffffu;
    let sat = select(2147483647i, -2147483647i - 1i, (b >> 31u) != 0u);
    return select(select(i32(x), sat, m >= 0x4f000000u), 0i, m > 0x7f800000u);
}

// Rust `f32 as u32`: NaN and negatives give 0, out of range saturates (2^32 is 0x4f800000).
fn rs_f32_to_u32(x: f32) -> u32 {
    let b = bitcast<u32>(x);
    let m = b & 0x7fffffffu;
    let v = select(select(u32(x), 4294967295u, m >= 0x4f800000u), 0u, (b >> 31u) != 0u);
    return select(v, 0u, m > 0x7f800000u);
}

// glam `normalize_or_zero`: v * (1 / |v|) when that reciprocal is finite and positive, else zero.
// Decided on dot(v, v) in [2^-126, f32::MAX] (finite: below the bits of infinity), never on
// sqrt(0) or 1 / 0: WGSL leaves sqrt undefined at 0 and below 2^-126, so a vector shorter
// than 2^-63 gives zero.
fn rs_normalize_or_zero_vec2(v: vec2<f32>) -> vec2<f32> {
    let d = dot(v, v);
    return select(vec2<f32>(0.0f), v * (1.0f / sqrt(d)), d >= 1.1754944e-38f && bitcast<u32>(d) < 0x7f800000u);
}

// glam `normalize_or_zero`: v * (1 / |v|) when that reciprocal is finite and positive, else zero.
// Decided on dot(v, v) in [2^-126, f32::MAX] (finite: below the bits of infinity), never on
// sqrt(0) or 1 / 0: WGSL leaves sqrt undefined at 0 and below 2^-126, so a vector shorter
// than 2^-63 gives zero.
fn rs_normalize_or_zero_vec3(v: vec3<f32>) -> vec3<f32> {
    let d = dot(v, v);
    return select(vec3<f32>(0.0f), v * (1.0f / sqrt(d)), d >= 1.1754944e-38f && bitcast<u32>(d) < 0x7f800000u);
}

// glam `normalize_or_zero`: v * (1 / |v|) when that reciprocal is finite and positive, else zero.
// Decided on dot(v, v) in [2^-126, f32::MAX] (finite: below the bits of infinity), never on
// sqrt(0) or 1 / 0: WGSL leaves sqrt undefined at 0 and below 2^-126, so a vector shorter
// than 2^-63 gives zero.
fn rs_normalize_or_zero_vec4(v: vec4<f32>) -> vec4<f32> {
    let d = dot(v, v);
    return select(vec4<f32>(0.0f), v * (1.0f / sqrt(d)), d >= 1.1754944e-38f && bitcast<u32>(d) < 0x7f800000u);
}

// glam `length_squared`: dot(v, v).
fn rs_length_squared_vec2(v: vec2<f32>) -> f32 {
    return dot(v, v);
}

// glam `length_squared`: dot(v, v).
fn rs_length_squared_vec3(v: vec3<f32>) -> f32 {
    return dot(v, v);
}

// glam `distance_squared`: |a - b|^2.
fn rs_distance_squared_vec2(a: vec2<f32>, b: vec2<f32>) -> f32 {
    let d = a - b;
    return dot(d, d);
}

// glam `distance_squared`: |a - b|^2.
fn rs_distance_squared_vec3(a: vec3<f32>, b: vec3<f32>) -> f32 {
    let d = a - b;
    return dot(d, d);
}

// glam `lerp`: a * (1 - s) + b * s.
fn rs_lerp_vec2(a: vec2<f32>, b: vec2<f32>, s: f32) -> vec2<f32> {
    return a * (1.0f - s) + b * s;
}

// glam `lerp`: a * (1 - s) + b * s.
fn rs_lerp_vec3(a: vec3<f32>, b: vec3<f32>, s: f32) -> vec3<f32> {
    return a * (1.0f - s) + b * s;
}

// glam `lerp`: a * (1 - s) + b * s.
fn rs_lerp_vec4(a: vec4<f32>, b: vec4<f32>, s: f32) -> vec4<f32> {
    return a * (1.0f - s) + b * s;
}

// glam `min_element`: `if a < b { a } else { b }`, folded from the last lane.
fn rs_min_element_vec2(v: vec2<f32>) -> f32 {
    var m = v.y;
    m = select(m, v.x, v.x < m);
    return m;
}

// glam `min_element`: `if a < b { a } else { b }`, folded from the last lane.
fn rs_min_element_vec3(v: vec3<f32>) -> f32 {
    var m = v.z;
    m = select(m, v.y, v.y < m);
    m = select(m, v.x, v.x < m);
    return m;
}

// glam `min_element`: `if a < b { a } else { b }`, folded from the last lane.
fn rs_min_element_vec4(v: vec4<f32>) -> f32 {
    var m = v.w;
    m = select(m, v.z, v.z < m);
    m = select(m, v.y, v.y < m);
    m = select(m, v.x, v.x < m);
    return m;
}

// glam `max_element`: `if a > b { a } else { b }`, folded from the last lane.
fn rs_max_element_vec2(v: vec2<f32>) -> f32 {
    var m = v.y;
    m = select(m, v.x, v.x > m);
    return m;
}

// glam `max_element`: `if a > b { a } else { b }`, folded from the last lane.
fn rs_max_element_vec3(v: vec3<f32>) -> f32 {
    var m = v.z;
    m = select(m, v.y, v.y > m);
    m = select(m, v.x, v.x > m);
    return m;
}

// glam `max_element`: `if a > b { a } else { b }`, folded from the last lane.
fn rs_max_element_vec4(v: vec4<f32>) -> f32 {
    var m = v.w;
    m = select(m, v.z, v.z > m);
    m = select(m, v.y, v.y > m);
    m = select(m, v.x, v.x > m);
    return m;
}

const HALF: f32 = 0.5f;

const UP: vec3<f32> = vec3<f32>(0.0f, 1.0f, 0.0f);

const COUNT: u32 = 3u;

const NEG: i32 = (-7i);

const CAST_ONE: f32 = f32(1i);

// Calls a function defined further down.
fn calls_later(x: f32) -> f32 {
    return later(x) * 2.0f;
}

fn later(x: f32) -> f32 {
    return x + HALF;
}

fn full_path_types(v: vec3<f32>, w: vec2<f32>) -> vec4<f32> {
    return vec4<f32>(v, w.x + w.y);
}

fn lets_and_assignments(a: f32, b: f32) -> vec3<f32> {
    var b_1: f32 = b;
    let c: f32 = a * 2.0f;
    var d: f32 = c;
    var e: f32;
    e = d + 1.0f;
    d += e;
    d -= 0.25f;
    d *= 2.0f;
    d /= 4.0f;
    b_1 = rs_rem(b_1, 3.0f);
    var v: vec3<f32> = vec3<f32>(a, b_1, c);
    v += vec3<f32>(1.0f, 1.0f, 1.0f);
    v *= 2.0f;
    v -= vec3<f32>(0.5f);
    v /= vec3<f32>(1.0f, 2.0f, 4.0f);
    v.x = d;
    v.y += e;
    v.z *= -1.0f;
    return v;
}

fn control_flow(x: f32, n: i32) -> f32 {
    if x < 0.0f {
        return -x;
    }
    var acc: f32 = 0.0f;
    {
        let i_end: i32 = n;
        for (var i: i32 = 0i; i < i_end; i = i + 1i) {
            if i == 2i {
                continue;
            }
            if i > 5i {
                break;
            }
            acc += f32(i);
        }
    }
    var k: i32 = 0i;
    while k < 3i {
        k += 1i;
    }
    var j: u32 = 10u;
    loop {
        j -= 1u;
        if j < 7u {
            break;
        }
    }
    var y: f32;
    if acc > 3.0f {
        y = acc;
    } else if acc > 1.0f {
        y = acc * 2.0f;
    } else {
        y = 0.0f;
    }
    {
        let inner: f32 = y + f32(k) + f32(j);
        acc = inner;
    }
    var tmp: f32;
    if x > 1.0f {
        tmp = 1.0f;
    } else {
        tmp = 2.0f;
    }
    return acc + tmp;
}

fn operators(a: f32, b: f32, i: i32, u: u32, p: bool) -> f32 {
    let v: vec3<f32> = vec3<f32>(a, b, 1.0f);
    let w: vec3<f32> = vec3<f32>(b, a, 2.0f);
    let s: f32 = (v + w).x + (v - w).y + (v * w).z + (v / w).x + (v % w).y;
    let t: f32 = (v * 2.0f).x + (2.0f * v).y + (v / 2.0f).z + (2.0f / v).x + (-v).y;
    let q: f32 = rs_rem(a, b) + f32(i % 3i) + f32(u % 4u) + f32(i / 2i) + f32(u / 2u);
    let logic: bool = ((a < b) && p) || (!(a >= b)) || (a == b) || ((a != b) && (a <= b)) || (a > b);
    let bits: u32 = (u & 3u) | (u ^ 1u);
    let vector_eq: bool = all(v == w) || any(v != w);
    let r: f32 = s + t + q + f32(bits) + f32(-i) + f32(~u) + f32(select(0i, 1i, logic));
    if vector_eq {
        return r;
    } else {
        return -r;
    }
}

fn casts(x: f32, i: i32, u: u32, p: bool) -> f32 {
    return f32(rs_f32_to_i32(x)) + f32(rs_f32_to_u32(x)) + f32(i) + f32(u) + f32(bitcast<u32>(i)) + f32(bitcast<i32>(u)) + f32(select(0u, 1u, p)) + f32(3i) + f32(2u) + 1.5f + 2.5f;
}

fn constructors(a: f32) -> vec3<f32> {
    return vec3<f32>(0.0f, 0.0f, 0.0f) + vec3<f32>(1.0f, 1.0f, 1.0f) + vec3<f32>(1.0f, 0.0f, 0.0f) + vec3<f32>(0.0f, 1.0f, 0.0f) + vec3<f32>(0.0f, 0.0f, 1.0f) + vec3<f32>((-1.0f), 0.0f, 0.0f) + vec3<f32>(0.0f, (-1.0f), 0.0f) + vec3<f32>(0.0f, 0.0f, (-1.0f)) + vec3<f32>(a) + vec3<f32>(a, a, a) + UP;
}

fn float_methods(x: f32, y: f32) -> f32 {
    let a: f32 = abs(x) + sqrt(abs(x)) + (1.0f / (x + 2.0f)) + rs_powf(abs(x), 1.5f) + rs_powi(x, 3i) + exp(x * 0.1f) + exp2(x * 0.1f);
    let b: f32 = log(abs(x) + 1.0f) + log2(abs(x) + 1.0f) + sin(x) + cos(x) + tan(x * 0.1f) + asin(x * 0.1f) + acos(x * 0.1f) + atan(x) + rs_atan2(x, y);
    let c: f32 = sinh(x * 0.1f) + cosh(x * 0.1f) + tanh(x) + floor(x) + ceil(x) + rs_round(x) + trunc(x) + rs_fract(x) + rs_signum(x);
    let d: f32 = min(x, y) + max(x, y) + clamp(x, -1.0f, 1.0f) + fma(x, y, 1.0f) + (x * 0.017453292f) + (x * 57.29578f);
    let e: f32 = abs(x) + sqrt(abs(x)) + max(x, y) + fma(x, 2.0f, y) + 3.1415927f + 6.2831855f + 1.1920929e-7f;
    return a + b + c + d + e;
}

fn int_methods(a: i32, b: i32, u: u32) -> i32 {
    return min(a, b) + max(a, b) + clamp(a, (-5i), 5i) + abs(a) + max(a, 0i) + bitcast<i32>(min(u, 7u)) + bitcast<i32>(max(u, 1u)) + bitcast<i32>(clamp(u, 1u, 9u)) + NEG + bitcast<i32>(COUNT);
}

fn vector_methods(a: vec3<f32>, b: vec3<f32>, s: f32) -> vec3<f32> {
    let k: f32 = dot(a, b) + length(a) + rs_length_squared_vec3(a) + distance(a, b) + rs_distance_squared_vec3(a, b) + rs_min_element_vec3(a) + rs_max_element_vec3(a);
    let v: vec3<f32> = cross(a, b) + normalize(a) + rs_normalize_or_zero_vec3(a) + rs_lerp_vec3(a, b, s) + reflect(a, normalize(b)) + abs(a) + min(a, b) + max(a, b) + clamp(a, vec3<f32>(0.0f, 0.0f, 0.0f), vec3<f32>(1.0f, 1.0f, 1.0f));
    let w: f32 = dot(a, b) + length(a);
    return (v * k) + vec3<f32>(w) + vec4<f32>(a, 1.0f).xyz;
}

// Vec2 and Vec4: constructors, constants, operators and methods.
fn small_and_wide_vectors(a: vec2<f32>, b: vec4<f32>, s: f32) -> vec4<f32> {
    let c2: vec2<f32> = vec2<f32>(s, 1.0f) + vec2<f32>(s) + vec2<f32>(s, -s) + vec2<f32>(0.0f, 0.0f) + vec2<f32>(1.0f, 1.0f) + vec2<f32>(1.0f, 0.0f) + vec2<f32>(0.0f, 1.0f) + vec2<f32>((-1.0f), 0.0f) + vec2<f32>(0.0f, (-1.0f));
    let k2: f32 = dot(a, c2) + length(a) + rs_length_squared_vec2(a) + distance(a, c2) + rs_distance_squared_vec2(a, c2) + rs_min_element_vec2(a) + rs_max_element_vec2(a);
    let v2: vec2<f32> = rs_normalize_or_zero_vec2(a) + rs_lerp_vec2(a, c2, 0.25f) + max(min(abs(a), c2), -c2) - (clamp(a, vec2<f32>((-1.0f), (-1.0f)), vec2<f32>(1.0f, 1.0f)) * 2.0f) + reflect(a, vec2<f32>(0.0f, 1.0f)) + (1.0f / (abs(a) + 1.0f)) + (a % 3.0f);
    let c4: vec4<f32> = vec4<f32>(s, 1.0f, -s, 2.0f) + vec4<f32>(s) + vec4<f32>(1.0f, 2.0f, 3.0f, 4.0f) + vec4<f32>(0.0f, 0.0f, 0.0f, 0.0f) + vec4<f32>(1.0f, 1.0f, 1.0f, 1.0f) + vec4<f32>(1.0f, 0.0f, 0.0f, 0.0f) + vec4<f32>(0.0f, 1.0f, 0.0f, 0.0f) + vec4<f32>(0.0f, 0.0f, 1.0f, 0.0f) + vec4<f32>(0.0f, 0.0f, 0.0f, 1.0f) + vec4<f32>(0.0f, 0.0f, 0.0f, (-1.0f));
    let k4: f32 = dot(b, c4) + length(b) + distance(b, c4) + rs_min_element_vec4(b) + rs_max_element_vec4(b);
    var w: vec4<f32> = rs_lerp_vec4(b, c4, 0.5f) + max(min(abs(b), c4), -c4) + clamp(b, vec4<f32>((-1.0f), (-1.0f), (-1.0f), (-1.0f)), vec4<f32>(1.0f, 1.0f, 1.0f, 1.0f));
    w.w += k2;
    w.x *= v2.x;
    w.y -= v2.y;
    return (w * k4 / (abs(k4) + 1.0f)) + rs_normalize_or_zero_vec4(b);
}

// A loop index cast before it indexes: Rust infers `usize` from the
// index, after the cast.
fn weighted_sum(a: array<f32, 4>) -> f32 {
    var s: f32 = 0.0f;
    {
        let i_end: u32 = 4u;
        for (var i: u32 = 0u; i < i_end; i = i + 1u) {
            let w: f32 = f32(i) + CAST_ONE;
            s += w * a[i];
        }
    }
    return s;
}

fn unit_function(x: f32) {
    let _y: f32 = x * 2.0f;
}
