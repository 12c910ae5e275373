// WGSL of light model `semantics`, generated from its Rust source by #[light_model].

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

// glam `min_element`: `if a < b { a } else { b }`, folded from the last lane.
fn rs_min_element_vec3(v: vec3<f32>) -> f32 {
    var m = v.z;
    m = select(m, v.y, v.y < m);
    m = select(m, v.x, v.x < m);
    return m;
}

fn round_(x: f32) -> f32 {
    return rs_round(x);
}

fn fract_(x: f32) -> f32 {
    return rs_fract(x);
}

fn signum(x: f32) -> f32 {
    return rs_signum(x);
}

fn rem(a: f32, b: f32) -> f32 {
    return rs_rem(a, b);
}

fn to_i32(x: f32) -> i32 {
    return rs_f32_to_i32(x);
}

fn to_u32(x: f32) -> u32 {
    return rs_f32_to_u32(x);
}

fn powi(x: f32, n: i32) -> f32 {
    return rs_powi(x, n);
}

fn int_rem(a: i32, b: i32) -> i32 {
    return a % b;
}

fn int_div(a: i32, b: i32) -> i32 {
    return a / b;
}

fn wrapping_add(a: i32, b: i32) -> i32 {
    return a + b;
}

fn min_(a: f32, b: f32) -> f32 {
    return min(a, b);
}

fn clamp_(x: f32, lo: f32, hi: f32) -> f32 {
    return clamp(x, lo, hi);
}

fn bits_to_u32(i: i32) -> u32 {
    return bitcast<u32>(i);
}

fn min_element(v: vec3<f32>) -> f32 {
    return rs_min_element_vec3(v);
}

// Rust evaluates the whole `while` condition before every iteration,
// including a value-producing `if` inside it.
fn while_condition(n: u32) -> u32 {
    var i: u32 = 0u;
    var steps: u32 = 0u;
    loop {
        var tmp: u32;
        if (i & 1u) == 0u {
            tmp = i + 1u;
        } else {
            tmp = i + 2u;
        }
        if !(tmp < n) { break; }
        i += 1u;
        steps += 1u;
    }
    return steps;
}

// An `else if` condition runs only when the conditions before it fail.
fn else_if_condition(x: f32) -> f32 {
    if x < 0.0f {
        return -1.0f;
    } else {
        var tmp: f32;
        if x > 10.0f {
            tmp = x * 0.5f;
        } else {
            tmp = x;
        }
        if tmp > 6.0f {
            return 1.0f;
        } else {
            return 0.0f;
        }
    }
}

// `&&` evaluates its right side only when the left is true.
fn and_short_circuit(a: u32, x: f32) -> f32 {
    var and: bool = a > 0u;
    if and {
        var tmp: bool;
        {
            if x > 1.0f {
                return 2.0f;
            }
            tmp = x > 0.0f;
        }
        and = tmp;
    }
    let lit: bool = and;
    if lit {
        return 1.0f;
    } else {
        return 0.0f;
    }
}

// `||` evaluates its right side only when the left is false.
fn or_short_circuit(a: u32, x: f32) -> f32 {
    var or: bool = a > 0u;
    if !or {
        var tmp: bool;
        {
            if x > 1.0f {
                return 2.0f;
            }
            tmp = x > 0.0f;
        }
        or = tmp;
    }
    let lit: bool = or;
    if lit {
        return 1.0f;
    } else {
        return 0.0f;
    }
}
