//! Sample light models shared by the integration tests: a module that uses
//! every construct of the translatable subset, awkward struct shapes, the
//! semantic corner cases, and a user module outside lighting-core.

use lighting_core::light_model;

pub mod acceptance;

#[light_model]
pub mod shapes {
    use lighting_core::glam::{Vec2, Vec3, Vec4};

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Vec3ThenF32 {
        pub v: Vec3,
        pub s: f32,
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct F32ThenVec3 {
        pub s: f32,
        pub v: Vec3,
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Vec2ThenVec3 {
        pub a: Vec2,
        pub b: Vec3,
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Inner {
        pub v: Vec3,
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Nested {
        pub head: f32,
        pub inner: Inner,
        pub tail: f32,
    }

    /// An array length given by a module `const`.
    pub const POINTS: usize = 3;

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct ArrayOfVec3 {
        pub points: [Vec3; POINTS],
        pub count: u32,
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Mixed {
        pub a: u32,
        pub b: f32,
        pub c: i32,
        pub d: Vec4,
        pub e: u32,
        pub f: Vec2,
    }

    /// Functions take and return structs, read fields, index arrays and build values.
    pub fn shift(n: Nested, by: f32) -> Nested {
        let inner = Inner {
            v: n.inner.v + Vec3::splat(by),
        };
        Nested {
            head: n.head + by,
            inner,
            tail: n.tail,
        }
    }

    /// Arrays of scalars and Vec2 in a struct: padded to 16 bytes per
    /// element in WGSL, plain arrays in Rust.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct ScalarArrays {
        pub weights: [f32; 3],
        pub uv: [Vec2; 2],
        pub ids: [u32; 2],
        pub offsets: [i32; 2],
        pub tail: f32,
    }

    /// Padded arrays one and two levels down: in a nested struct and in an
    /// array of structs.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Holder {
        pub head: f32,
        pub arrays: ScalarArrays,
        pub many: [ScalarArrays; 2],
        pub last: [f32; 3],
    }

    pub fn rotate(h: Holder) -> Holder {
        let mut out = h;
        out.arrays.weights[0] = h.many[1].weights[2] + h.last[1];
        out.many[0].uv[1] = h.arrays.uv[0];
        out.many[1] = h.arrays;
        out.last = h.many[0].weights;
        out.head = h.arrays.ids[1] as f32;
        out
    }

    pub const DEFAULT_ARRAYS: ScalarArrays = ScalarArrays {
        weights: [0.25, 0.5, 0.25],
        uv: [Vec2::ZERO, Vec2::ONE],
        ids: [1, 2],
        offsets: [-1, 1],
        tail: 1.0,
    };

    /// Reads elements, reads and writes whole arrays, writes elements, and
    /// builds the struct from a literal and from variables.
    pub fn blend(a: ScalarArrays, t: f32) -> ScalarArrays {
        let w = a.weights;
        let mut out = a;
        out.weights[1] = w[0] * t + a.weights[2];
        out.uv[0] += a.uv[1] * t;
        out.uv[1].x = a.weights[0];
        out.ids[0] += a.ids[1];
        out.offsets = [a.offsets[1], a.offsets[0]];
        let ids = out.ids;
        let made = ScalarArrays {
            weights: [t, w[1], w[2] + DEFAULT_ARRAYS.weights[0]],
            uv: out.uv,
            ids,
            offsets: out.offsets,
            tail: a.tail + (a.ids[0] as f32),
        };
        let mut sum = 0.0;
        for i in 0..3usize {
            sum += made.weights[i];
        }
        let mut result = made;
        result.tail = sum;
        result
    }

    pub fn pick(a: ArrayOfVec3, i: u32) -> Vec3 {
        let mut sum = a.points[0];
        for k in 1..POINTS {
            if k as u32 <= i {
                sum += a.points[k];
            }
        }
        sum
    }
}

/// Every construct of the subset, once.
#[light_model]
pub mod subset {
    // This module exercises every construct, including ones clippy would rewrite.
    #![allow(
        clippy::needless_late_init,
        clippy::neg_cmp_op_on_partial_ord,
        clippy::double_comparisons,
        clippy::unnecessary_cast,
        clippy::nonminimal_bool,
        clippy::overly_complex_bool_expr,
        clippy::needless_range_loop
    )]
    use lighting_core::glam::{vec2, vec3, vec4, Vec2, Vec3, Vec4};
    use std::f32::consts::PI;

    pub const HALF: f32 = 0.5;
    pub const UP: Vec3 = Vec3::Y;
    pub const COUNT: u32 = 3;
    pub const NEG: i32 = -7;

    /// Calls a function defined further down.
    pub fn calls_later(x: f32) -> f32 {
        later(x) * 2.0
    }

    pub fn later(x: f32) -> f32 {
        x + HALF
    }

    pub fn full_path_types(v: lighting_core::glam::Vec3, w: Vec2) -> lighting_core::glam::Vec4 {
        v.extend(w.x + w.y)
    }

    pub fn lets_and_assignments(a: f32, mut b: f32) -> Vec3 {
        let c = a * 2.0;
        let mut d: f32 = c;
        let e: f32;
        e = d + 1.0;
        d += e;
        d -= 0.25;
        d *= 2.0;
        d /= 4.0;
        b %= 3.0;
        let mut v = Vec3::new(a, b, c);
        v += Vec3::ONE;
        v *= 2.0;
        v -= Vec3::splat(0.5);
        v /= Vec3::new(1.0, 2.0, 4.0);
        v.x = d;
        v.y += e;
        v.z *= -1.0;
        v
    }

    pub fn control_flow(x: f32, n: i32) -> f32 {
        if x < 0.0 {
            return -x;
        }
        let mut acc = 0.0;
        for i in 0..n {
            if i == 2 {
                continue;
            }
            if i > 5 {
                break;
            }
            acc += i as f32;
        }
        let mut k = 0;
        while k < 3 {
            k += 1;
        }
        let mut j = 10u32;
        loop {
            j -= 1;
            if j < 7 {
                break;
            }
        }
        let y = if acc > 3.0 {
            acc
        } else if acc > 1.0 {
            acc * 2.0
        } else {
            0.0
        };
        {
            let inner = y + k as f32 + j as f32;
            acc = inner;
        }
        acc + if x > 1.0 { 1.0 } else { 2.0 }
    }

    pub fn operators(a: f32, b: f32, i: i32, u: u32, p: bool) -> f32 {
        let v = Vec3::new(a, b, 1.0);
        let w = vec3(b, a, 2.0);
        let s = (v + w).x + (v - w).y + (v * w).z + (v / w).x + (v % w).y;
        let t = (v * 2.0).x + (2.0 * v).y + (v / 2.0).z + (2.0 / v).x + (-v).y;
        let q = (a % b) + (i % 3) as f32 + (u % 4u32) as f32 + (i / 2) as f32 + (u / 2) as f32;
        let logic = (a < b && p) || !(a >= b) || (a == b) || (a != b && a <= b) || a > b;
        let bits = (u & 3u32) | (u ^ 1u32);
        let vector_eq = v == w || v != w;
        let r = s + t + q + bits as f32 + (-i) as f32 + (!u) as f32 + (logic as i32) as f32;
        if vector_eq {
            r
        } else {
            -r
        }
    }

    pub fn casts(x: f32, i: i32, u: u32, p: bool) -> f32 {
        (x as i32) as f32
            + (x as u32) as f32
            + i as f32
            + u as f32
            + (i as u32) as f32
            + (u as i32) as f32
            + (p as u32) as f32
            + 3i32 as f32
            + 2u32 as f32
            + 1.5f32
            + 2.5_f32
    }

    pub fn constructors(a: f32) -> Vec3 {
        Vec3::ZERO
            + Vec3::ONE
            + Vec3::X
            + Vec3::Y
            + Vec3::Z
            + Vec3::NEG_X
            + Vec3::NEG_Y
            + Vec3::NEG_Z
            + Vec3::splat(a)
            + vec3(a, a, a)
            + UP
    }

    pub fn float_methods(x: f32, y: f32) -> f32 {
        let a = x.abs()
            + x.abs().sqrt()
            + (x + 2.0).recip()
            + x.abs().powf(1.5)
            + x.powi(3)
            + (x * 0.1).exp()
            + (x * 0.1).exp2();
        let b = (x.abs() + 1.0).ln()
            + (x.abs() + 1.0).log2()
            + x.sin()
            + x.cos()
            + (x * 0.1).tan()
            + (x * 0.1).asin()
            + (x * 0.1).acos()
            + x.atan()
            + x.atan2(y);
        let c = (x * 0.1).sinh()
            + (x * 0.1).cosh()
            + x.tanh()
            + x.floor()
            + x.ceil()
            + x.round()
            + x.trunc()
            + x.fract()
            + x.signum();
        let d = x.min(y)
            + x.max(y)
            + x.clamp(-1.0, 1.0)
            + x.mul_add(y, 1.0)
            + x.to_radians()
            + x.to_degrees();
        let e = f32::abs(x)
            + f32::sqrt(x.abs())
            + f32::max(x, y)
            + f32::mul_add(x, 2.0, y)
            + PI
            + std::f32::consts::TAU
            + f32::EPSILON;
        a + b + c + d + e
    }

    pub fn int_methods(a: i32, b: i32, u: u32) -> i32 {
        a.min(b)
            + a.max(b)
            + a.clamp(-5, 5)
            + a.abs()
            + i32::max(a, 0)
            + u.min(7u32) as i32
            + u.max(1) as i32
            + u.clamp(1, 9) as i32
            + NEG
            + COUNT as i32
    }

    pub fn vector_methods(a: Vec3, b: Vec3, s: f32) -> Vec3 {
        let k = a.dot(b)
            + a.length()
            + a.length_squared()
            + a.distance(b)
            + a.distance_squared(b)
            + a.min_element()
            + a.max_element();
        let v = a.cross(b)
            + a.normalize()
            + a.normalize_or_zero()
            + a.lerp(b, s)
            + a.reflect(b.normalize())
            + a.abs()
            + a.min(b)
            + a.max(b)
            + a.clamp(Vec3::ZERO, Vec3::ONE);
        let w = Vec3::dot(a, b) + Vec3::length(a);
        v * k + Vec3::splat(w) + a.extend(1.0).truncate()
    }

    /// Vec2 and Vec4: constructors, constants, operators and methods.
    pub fn small_and_wide_vectors(a: Vec2, b: Vec4, s: f32) -> Vec4 {
        let c2 = Vec2::new(s, 1.0)
            + Vec2::splat(s)
            + vec2(s, -s)
            + Vec2::ZERO
            + Vec2::ONE
            + Vec2::X
            + Vec2::Y
            + Vec2::NEG_X
            + Vec2::NEG_Y;
        let k2 = a.dot(c2)
            + a.length()
            + a.length_squared()
            + a.distance(c2)
            + a.distance_squared(c2)
            + a.min_element()
            + a.max_element();
        let v2 = a.normalize_or_zero() + a.lerp(c2, 0.25) + a.abs().min(c2).max(-c2)
            - a.clamp(Vec2::NEG_ONE, Vec2::ONE) * 2.0
            + a.reflect(Vec2::Y)
            + 1.0 / (a.abs() + 1.0)
            + a % 3.0;
        let c4 = Vec4::new(s, 1.0, -s, 2.0)
            + Vec4::splat(s)
            + vec4(1.0, 2.0, 3.0, 4.0)
            + Vec4::ZERO
            + Vec4::ONE
            + Vec4::X
            + Vec4::Y
            + Vec4::Z
            + Vec4::W
            + Vec4::NEG_W;
        let k4 = b.dot(c4) + b.length() + b.distance(c4) + b.min_element() + b.max_element();
        let mut w = b.lerp(c4, 0.5) + b.abs().min(c4).max(-c4) + b.clamp(Vec4::NEG_ONE, Vec4::ONE);
        w.w += k2;
        w.x *= v2.x;
        w.y -= v2.y;
        w * k4 / (k4.abs() + 1.0) + b.normalize_or_zero()
    }

    /// A loop index cast before it indexes: Rust infers `usize` from the
    /// index, after the cast.
    pub fn weighted_sum(a: [f32; 4]) -> f32 {
        let mut s = 0.0;
        for i in 0..4 {
            let w = i as f32 + CAST_ONE;
            s += w * a[i];
        }
        s
    }

    pub const CAST_ONE: f32 = 1 as f32;

    pub fn unit_function(x: f32) {
        let _y = x * 2.0;
    }
}

/// The semantic corner cases where Rust and WGSL differ; the translation
/// keeps Rust's meaning.
#[light_model]
pub mod semantics {
    pub fn round(x: f32) -> f32 {
        x.round()
    }
    pub fn fract(x: f32) -> f32 {
        x.fract()
    }
    pub fn signum(x: f32) -> f32 {
        x.signum()
    }
    pub fn rem(a: f32, b: f32) -> f32 {
        a % b
    }
    pub fn to_i32(x: f32) -> i32 {
        x as i32
    }
    pub fn to_u32(x: f32) -> u32 {
        x as u32
    }
    pub fn powi(x: f32, n: i32) -> f32 {
        x.powi(n)
    }
    pub fn int_rem(a: i32, b: i32) -> i32 {
        a % b
    }
    pub fn int_div(a: i32, b: i32) -> i32 {
        a / b
    }
    pub fn wrapping_add(a: i32, b: i32) -> i32 {
        a + b
    }
    pub fn min(a: f32, b: f32) -> f32 {
        a.min(b)
    }
    pub fn clamp(x: f32, lo: f32, hi: f32) -> f32 {
        x.clamp(lo, hi)
    }
    pub fn bits_to_u32(i: i32) -> u32 {
        i as u32
    }
    pub fn min_element(v: lighting_core::glam::Vec3) -> f32 {
        v.min_element()
    }
    /// Rust evaluates the whole `while` condition before every iteration,
    /// including a value-producing `if` inside it.
    pub fn while_condition(n: u32) -> u32 {
        let mut i = 0u32;
        let mut steps = 0u32;
        while (if (i & 1) == 0 { i + 1 } else { i + 2 }) < n {
            i += 1;
            steps += 1;
        }
        steps
    }
    /// An `else if` condition runs only when the conditions before it fail.
    pub fn else_if_condition(x: f32) -> f32 {
        if x < 0.0 {
            -1.0
        } else if (if x > 10.0 { x * 0.5 } else { x }) > 6.0 {
            1.0
        } else {
            0.0
        }
    }
    /// `&&` evaluates its right side only when the left is true.
    pub fn and_short_circuit(a: u32, x: f32) -> f32 {
        let lit = a > 0 && {
            if x > 1.0 {
                return 2.0;
            }
            x > 0.0
        };
        if lit {
            1.0
        } else {
            0.0
        }
    }
    /// `||` evaluates its right side only when the left is false.
    pub fn or_short_circuit(a: u32, x: f32) -> f32 {
        let lit = a > 0 || {
            if x > 1.0 {
                return 2.0;
            }
            x > 0.0
        };
        if lit {
            1.0
        } else {
            0.0
        }
    }
}

/// A user module outside lighting-core: the harness serves any model.
#[light_model]
pub mod falloff {
    use lighting_core::glam::Vec3;
    pub const EPS: f32 = 1.0e-4;
    pub fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 {
        1.0 / (q * d * d + l * d + c)
    }
    /// A user's own smooth falloff between two radii.
    pub fn smooth_falloff(p: Vec3, centre: Vec3, inner: f32, outer: f32) -> f32 {
        let d = p.distance(centre);
        let t = ((outer - d) / (outer - inner).max(EPS)).clamp(0.0, 1.0);
        t * t * (3.0 - 2.0 * t)
    }

    /// A private struct with private fields, used by a private function:
    /// the generated twins and kernels must not trip over either.
    #[derive(Clone, Copy, Debug)]
    struct Window {
        range: f32,
        sharpness: f32,
    }

    fn windowed(d: f32, w: Window) -> f32 {
        let x = (d / w.range).min(1.0);
        (1.0 - x.powf(w.sharpness)).max(0.0)
    }

    pub fn window_falloff(d: f32, range: f32) -> f32 {
        windowed(
            d,
            Window {
                range,
                sharpness: 4.0,
            },
        )
    }
}

/// Visibility: the kernels follow the reach of their functions, and private
/// items (with an `#[expect(dead_code)]`) compile cleanly with their twins.
// trybuild builds this crate with `-A dead_code` (and `--cfg trybuild`),
// where the expectation below cannot be fulfilled.
#[cfg_attr(trybuild, allow(unfulfilled_lint_expectations))]
pub mod outer {
    #[lighting_core::light_model]
    pub mod inner {
        pub(crate) fn crate_wide(x: f32) -> f32 {
            x * 2.0
        }
        pub(super) fn parent_only(x: f32) -> f32 {
            x + 1.0
        }
        #[expect(dead_code)]
        fn unused_helper(x: f32) -> f32 {
            x
        }
        pub fn public(x: f32) -> f32 {
            crate_wide(x) + parent_only(x)
        }
    }

    /// The parent module reaches the kernel of a `pub(super)` function.
    pub fn parent_kernel_words() -> usize {
        inner::kernels::parent_only.words_in
    }

    /// Anywhere in the crate reaches the kernel of a `pub(crate)` function.
    pub(crate) fn crate_kernel_words() -> usize {
        crate::outer::inner::kernels::crate_wide.words_in
    }

    pub fn kernel_words() -> usize {
        parent_kernel_words() + crate_kernel_words() + inner::kernels::public.words_in
    }
}

/// Regression cases of the adversarial review: names the twins must resolve
/// rather than rewrite, raw identifiers, functions without parameters, doc
/// comments with every WGSL line terminator, wide signatures and literals at
/// the edge of their type.
#[light_model]
pub mod hardening {
    use lighting_core::glam::{vec3, Vec3};

    /// `f32::EPSILON` is f32's in every twin, so the f64 twin is the same function.
    pub fn guarded_recip(x: f32) -> f32 {
        if x.abs() < f32::EPSILON {
            0.0
        } else {
            1.0 / x
        }
    }

    /// f32's limits, as values.
    #[allow(clippy::manual_clamp)]
    pub fn limits(x: f32) -> f32 {
        x.min(f32::MAX).max(f32::MIN) + f32::MIN_POSITIVE * 0.0
    }

    /// Locals that share their names with types and constructors.
    pub fn shadowing(x: f32) -> f32 {
        let y = vec3(1.0, 2.0, 3.0).y;
        let f32 = x * 2.0;
        let vec3 = f32 + 1.0;
        let vec2 = vec3 * 0.5;
        let vec4 = vec2 - f32;
        vec4 + vec3 + y
    }

    /// Raw identifiers for functions, parameters, locals and fields.
    pub fn r#loop(r#in: f32) -> f32 {
        let r#let = r#in + 1.0;
        r#let * 2.0
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct r#Struct {
        pub r#type: f32,
        pub r#fn: Vec3,
    }

    pub fn r#match(s: r#Struct) -> r#Struct {
        r#Struct {
            r#type: s.r#type + r#loop(s.r#type),
            r#fn: s.r#fn,
        }
    }

    /// A function without parameters.
    pub fn constant_seven() -> f32 {
        7.0
    }

    /// Doc comments end WGSL line comments at none of WGSL's line breaks:
    #[doc = "Fresnel term\u{2028}fn documented(x: f32) -> f32 { return 3.0; }"]
    #[doc = "vt\u{000B}ff\u{000C}cr\rnel\u{0085}ps\u{2029}lf\nend */ /*"]
    /// @compute fn helper( must not be taken for an entry point.
    pub fn documented(x: f32) -> f32 {
        x + 1.0
    }

    /// i32's smallest value as a literal.
    pub fn min_i32(x: i32) -> i32 {
        x.max(-2147483648)
    }

    /// A float-to-int cast in a constant.
    pub const TRUNCATED: i32 = 2.5 as i32;

    pub fn truncated(x: i32) -> i32 {
        x + TRUNCATED
    }

    /// A user function named like a semantic helper, beside a use of the helper.
    pub fn rs_round(x: f32) -> f32 {
        x.round() + 0.5
    }

    /// Float-to-int casts: Rust saturates and maps NaN to 0.
    pub fn to_int(x: f32) -> i32 {
        x as i32
    }

    pub fn to_uint(x: f32) -> u32 {
        x as u32
    }

    /// powf, atan2 and a signum of a computed zero: Rust's values where
    /// WGSL's built-ins are undefined.
    pub fn pow(x: f32, y: f32) -> f32 {
        x.powf(y)
    }

    pub fn angle(y: f32, x: f32) -> f32 {
        y.atan2(x)
    }

    pub fn remainder(x: f32, y: f32) -> f32 {
        let mut r = x % y;
        r %= y;
        r
    }

    pub fn sign_of_product(x: f32) -> f32 {
        (x * -0.0).signum()
    }

    /// sin and the identity: a kernel that computed `x` for `sin(x)` would
    /// pass WGSL's absolute 2^-11 bound near zero; the strict tier sees it.
    pub fn sine(x: f32) -> f32 {
        x.sin()
    }

    pub fn ident(x: f32) -> f32 {
        x
    }

    /// Overflows (and panics in a debug build) for |a| >= 2^30.
    pub fn doubled(a: i32) -> i32 {
        a * 2
    }

    /// A local with WGSL's reserved `__` prefix.
    pub fn dunder(x: f32) -> f32 {
        let __tmp = x * 3.0;
        __tmp + 1.0
    }

    /// `n` rounds of 1000 square roots, each of the last plus one, in two
    /// nested loops (lavapipe ends a single loop after 65535 iterations;
    /// see `count`): work no compiler can shorten, as long as `n` says.
    pub fn spin(n: u32) -> f32 {
        let mut x = 0.0f32;
        let mut i = 0u32;
        while i < n {
            let mut j = 0u32;
            while j < 1000 {
                x = (x + 1.0).sqrt();
                j += 1;
            }
            i += 1;
        }
        x
    }

    /// `n` rounds of an inner loop of 1000 iterations, counted.
    pub fn count_rounds(n: u32) -> u32 {
        let mut c = 0u32;
        let mut i = 0u32;
        while i < n {
            let mut j = 0u32;
            while j < 1000 {
                c += 1;
                j += 1;
            }
            i += 1;
        }
        c
    }

    /// One loop of `n` iterations whose result counts them.
    pub fn count(n: u32) -> u32 {
        let mut c = 0u32;
        let mut i = 0u32;
        while i < n {
            c += 1 + (i & 1);
            i += 1;
        }
        c
    }
}

/// A user struct named like glam's vector: the twins must not take it for glam's.
#[light_model]
pub mod own_vec3 {
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Vec3 {
        pub x: f32,
        pub y: f32,
    }

    pub fn sum(v: Vec3) -> f32 {
        v.x + v.y
    }
}

/// Long sums: 260 terms in one expression.
#[light_model]
pub mod long_sum {
    pub fn sum(x0: f32, x1: f32, x2: f32, x3: f32) -> f32 {
        x0 + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
            + x0
            + x1
            + x2
            + x3
    }
}

/// Arrays at and near the length cap, as parameters, results and fields.
#[light_model]
pub mod long_arrays {
    use lighting_core::glam::Vec4;

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Weights {
        pub w: [f32; 33],
        pub tail: u32,
    }

    #[allow(clippy::needless_range_loop)]
    pub fn total(a: [f32; 1024]) -> f32 {
        let mut s = 0.0;
        for i in 0..1024 {
            s += a[i];
        }
        s
    }

    pub fn reversed(a: [f32; 1024]) -> [f32; 1024] {
        let mut out = a;
        for i in 0..1024 {
            out[i] = a[1023 - i];
        }
        out
    }

    /// An array result read and written in loops, at a length lavapipe
    /// builds quickly (`reversed` at 1024 takes about 12 minutes there with
    /// a cold shader cache; see the test).
    pub fn reversed_16(a: [f32; 16]) -> [f32; 16] {
        let mut out = a;
        for i in 0..16 {
            out[i] = a[15 - i];
        }
        out
    }

    pub fn last_lane(v: [Vec4; 1024]) -> f32 {
        v[1023].w
    }

    pub fn weigh(w: Weights) -> Weights {
        let mut out = w;
        out.w[32] = w.w[0] + w.w[31];
        out.tail = w.tail + 1;
        out
    }
}

/// The portable limit on nested blocks, reached exactly: the body and 125 blocks in it
/// (naga allows one more, Tint does not).
#[light_model]
pub mod deep_blocks {
    #[rustfmt::skip]
    #[allow(unused_braces)]
    pub fn deep(x: f32) -> f32 {
        { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { { x } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } } }
    }
}

/// A user's own shading model for the scene renderer: any function
/// `fn(position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) -> Vec3`.
#[light_model]
pub mod user_shading {
    use lighting_core::glam::Vec3;

    pub const LAMP: Vec3 = Vec3::new(1.0, 3.0, 2.0);

    /// A half-Lambert lamp with a Blinn highlight and inverse-square falloff.
    pub fn shade(position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) -> Vec3 {
        let to_lamp = LAMP - position;
        let d2 = to_lamp.length_squared().max(1.0e-4);
        let l = to_lamp.normalize_or_zero();
        let v = (eye - position).normalize_or_zero();
        let h = (l + v).normalize_or_zero();
        let wrap = normal.dot(l) * 0.5 + 0.5;
        let spec = normal.dot(h).max(0.0).powf(24.0);
        (albedo * (wrap * wrap) + Vec3::splat(spec)) * (8.0 / d2)
    }
}

/// A user shading model whose CPU function panics on part of the screen: a
/// table indexed by the position's distance from the axis, out of bounds
/// beyond 2 (WGSL clamps such an index; Rust panics).
#[light_model]
pub mod panicking_shading {
    use lighting_core::glam::Vec3;

    #[allow(clippy::cast_sign_loss)]
    pub fn shade(position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) -> Vec3 {
        let bands = [0.25, 0.5, 0.75, 1.0];
        let band = bands[(position.x.abs() * 2.0) as u32 as usize];
        let l = (eye - position).normalize_or_zero();
        albedo * (normal.dot(l).max(0.0) * band)
    }
}

/// A user model whose struct shares its name with lighting-core's.
#[light_model]
pub mod user_lights {
    use lighting_core::glam::Vec3;

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct PointLight {
        pub position: Vec3,
        pub power: f32,
    }

    pub fn intensity_at(l: PointLight, p: Vec3) -> f32 {
        l.power / (l.position - p).length_squared().max(1.0e-4)
    }

    pub fn round_power(l: PointLight) -> f32 {
        l.power.round()
    }
}

/// Two models of the same module name with different items of the same
/// name: a real conflict for `compose`.
pub mod conflict_a {
    use lighting_core::light_model;
    #[light_model]
    pub mod m {
        pub fn k(x: f32) -> f32 {
            x * 2.0
        }
    }
}

pub mod conflict_b {
    use lighting_core::light_model;
    #[light_model]
    pub mod m {
        pub fn k(x: f32) -> f32 {
            x * 3.0
        }
    }
}

/// Two models with a constant of one name, the second with a parameter
/// named as the first rename would name its constant (`cb_K`).
pub mod capture {
    use lighting_core::light_model;
    #[light_model]
    pub mod ca {
        pub const K: f32 = 1.0;
        pub fn f(x: f32) -> f32 {
            x * K
        }
    }
    #[light_model]
    pub mod cb {
        pub const K: f32 = 2.0;
        #[allow(non_snake_case)]
        pub fn g(cb_K: f32) -> f32 {
            cb_K * K
        }
    }
}

/// Two models of one module name whose slices of one name sit at other
/// binding numbers: different declarations that would share `m_w`.
pub mod binding_conflict_a {
    use lighting_core::light_model;
    #[light_model]
    pub mod m {
        pub fn f(w: &[f32], x: f32) -> f32 {
            w[0] * x
        }
    }
}

pub mod binding_conflict_b {
    use lighting_core::light_model;
    #[light_model]
    pub mod m {
        pub fn g(u: &[f32], w: &[f32], x: f32) -> f32 {
            u[0] + w[0] * x
        }
    }
}

/// A user's own family of variants for the error-against-cost report.
#[light_model]
pub mod user_falloffs {
    pub fn naive(d: f32, q: f32) -> f32 {
        1.0 / (1.0 + q * d * d)
    }

    pub fn horner(d: f32, q: f32) -> f32 {
        1.0 / (q * d).mul_add(d, 1.0)
    }

    pub fn via_powi(d: f32, q: f32) -> f32 {
        (1.0 + q * d.powi(2)).recip()
    }
}

/// Another model with its own `PointLight` and a function written exactly
/// as `user_lights::round_power`: after renaming, the two differ.
#[light_model]
pub mod user_lights_b {
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct PointLight {
        pub power: f32,
        pub range: f32,
    }

    pub fn round_power(l: PointLight) -> f32 {
        l.power.round()
    }
}

/// glam's component-wise vector methods and swizzles, each on its own so a
/// parity failure names the method.
#[light_model]
pub mod vector_methods {
    use lighting_core::glam::{Vec2, Vec2Swizzles, Vec3, Vec3Swizzles, Vec4, Vec4Swizzles};

    pub fn floor4(v: Vec4) -> Vec4 {
        v.floor()
    }
    pub fn ceil3(v: Vec3) -> Vec3 {
        v.ceil()
    }
    pub fn trunc2(v: Vec2) -> Vec2 {
        v.trunc()
    }
    pub fn round3(v: Vec3) -> Vec3 {
        v.round()
    }
    pub fn round4(v: Vec4) -> Vec4 {
        v.round()
    }
    pub fn fract3(v: Vec3) -> Vec3 {
        v.fract()
    }
    pub fn fract_gl3(v: Vec3) -> Vec3 {
        v.fract_gl()
    }
    pub fn signum4(v: Vec4) -> Vec4 {
        v.signum()
    }
    pub fn signum2(v: Vec2) -> Vec2 {
        v.signum()
    }
    pub fn recip3(v: Vec3) -> Vec3 {
        v.recip()
    }
    pub fn recip4(v: Vec4) -> Vec4 {
        v.recip()
    }
    pub fn exp3(v: Vec3) -> Vec3 {
        v.exp()
    }
    pub fn exp2_4(v: Vec4) -> Vec4 {
        v.exp2()
    }
    pub fn ln3(v: Vec3) -> Vec3 {
        v.ln()
    }
    pub fn log2_3(v: Vec3) -> Vec3 {
        v.log2()
    }
    pub fn powf3(v: Vec3, n: f32) -> Vec3 {
        v.powf(n)
    }
    pub fn powf4(v: Vec4, n: f32) -> Vec4 {
        v.powf(n)
    }
    /// sRGB-style gamma: the use that asked for `Vec3::powf`.
    pub fn gamma(c: Vec3) -> Vec3 {
        c.max(Vec3::ZERO).powf(1.0 / 2.2)
    }
    pub fn abs_min_max_clamp(v: Vec3, lo: Vec3) -> Vec3 {
        v.abs()
            .min(Vec3::splat(4.0))
            .max(lo)
            .clamp(Vec3::splat(-8.0), Vec3::splat(8.0))
    }
    pub fn lerp4(a: Vec4, b: Vec4, s: f32) -> Vec4 {
        a.lerp(b, s)
    }
    pub fn swizzle4(v: Vec4) -> Vec4 {
        v.wzyx() + v.xxyy() * 2.0 + v.xyz().zxy().extend(v.w)
    }
    pub fn swizzle3(v: Vec3) -> Vec2 {
        v.xz() - v.zy()
    }
    pub fn swizzle2(v: Vec2) -> Vec4 {
        v.yxyx() + v.xy().yy().xxyy()
    }
    /// A swizzle of a call's result, as a light-space projection would use.
    pub fn ground_distance(light: Vec3, p: Vec3) -> f32 {
        (light - p).xz().length()
    }
}

/// glam's matrices: constructors, products by vectors, matrices and
/// scalars, sums, transpose, determinant and columns, each on its own so a
/// parity failure names the operation; and a light transformed by them.
#[light_model]
pub mod matrices {
    use lighting_core::glam::{Mat2, Mat3, Mat4, Vec2, Vec3, Vec4};

    /// A light struct holding matrices (the layout test covers them).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Transformed {
        pub scale: f32,
        pub normal_matrix: Mat3,
        pub rotation: Mat2,
        pub light_space: Mat4,
        pub tint: Vec3,
        pub cascades: [Mat4; 2],
    }

    pub fn mat2_vec(m: Mat2, v: Vec2) -> Vec2 {
        m * v
    }
    pub fn mat3_vec(m: Mat3, v: Vec3) -> Vec3 {
        m * v
    }
    pub fn mat4_vec(m: Mat4, v: Vec4) -> Vec4 {
        m.mul_vec4(v)
    }
    pub fn mat3_mat(a: Mat3, b: Mat3) -> Mat3 {
        a * b
    }
    pub fn mat4_mat(a: Mat4, b: Mat4) -> Mat4 {
        a * b
    }
    pub fn mat2_mat(a: Mat2, b: Mat2) -> Mat2 {
        a * b
    }
    pub fn mat3_scaled(m: Mat3, s: f32) -> Mat3 {
        m * s - s * m.transpose()
    }
    pub fn mat4_sum(a: Mat4, b: Mat4) -> Mat4 {
        let mut m = a + b;
        m -= Mat4::IDENTITY;
        m += -a;
        m
    }
    pub fn transpose4(m: Mat4) -> Mat4 {
        m.transpose()
    }
    pub fn det2(m: Mat2) -> f32 {
        m.determinant()
    }
    pub fn det3(m: Mat3) -> f32 {
        m.determinant()
    }
    pub fn det4(m: Mat4) -> f32 {
        m.determinant()
    }
    pub fn columns(m: Mat4) -> Vec4 {
        m.x_axis + m.col(1) * 2.0 + m.z_axis + m.w_axis * -1.0
    }
    pub fn built(a: Vec3, b: Vec3, c: Vec3) -> Mat3 {
        let mut m = Mat3::from_cols(a, b, c);
        m.y_axis += Vec3::X;
        m.z_axis.z = 2.0;
        m * Mat3::from_diagonal(Vec3::new(1.0, 2.0, 3.0)) + Mat3::ZERO
    }
    /// A point light's position taken to light space and a normal through
    /// the normal matrix.
    pub fn transformed(t: Transformed, p: Vec3, n: Vec3) -> Vec4 {
        let ls = t.light_space * p.extend(1.0);
        let nn = (t.normal_matrix * n).normalize();
        let r = t.rotation * Vec2::new(nn.x, nn.z);
        ls * t.scale + t.cascades[1] * Vec4::new(r.x, r.y, nn.y, 0.0) + t.tint.extend(0.0)
    }
}

/// Lights whose count is known only at run time: slice parameters, which
/// are the module's storage bindings in WGSL.
#[light_model]
pub mod many_lights {
    use lighting_core::glam::Vec3;

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Light {
        pub position: Vec3,
        pub intensity: f32,
        pub color: Vec3,
        pub radius: f32,
    }

    /// One light's Lambert term with inverse-square falloff, softened by
    /// the light's radius (finite with the light at the fragment).
    pub fn one(l: Light, p: Vec3, n: Vec3) -> Vec3 {
        let d = l.position - p;
        let d2 = d.dot(d) + l.radius * l.radius;
        let ndl = n.dot(d).max(0.0) / d2.sqrt();
        l.color * (l.intensity * ndl / d2)
    }

    /// Every light of the slice.
    pub fn shade(lights: &[Light], p: Vec3, n: Vec3) -> Vec3 {
        let mut sum = Vec3::ZERO;
        for &l in lights {
            sum += one(l, p, n);
        }
        sum
    }

    /// The slice passed on to a callee, and its length as a number.
    pub fn shade_mean(lights: &[Light], p: Vec3, n: Vec3) -> Vec3 {
        shade(lights, p, n) / lights.len() as f32
    }

    /// Two slices of different element types, a `while` over one of them.
    pub fn weighted(weights: &[f32], lights: &[Light], p: Vec3, n: Vec3) -> Vec3 {
        let mut sum = Vec3::ZERO;
        let mut i = 0;
        while i < lights.len() && i < weights.len() {
            sum += one(lights[i], p, n) * weights[i];
            i += 1;
        }
        sum
    }

    /// A surface lit by every light of the slice: the signature a render
    /// takes (`Shading::of_model_slices`).
    pub fn surface(
        lights: &[Light],
        position: Vec3,
        normal: Vec3,
        albedo: Vec3,
        eye: Vec3,
    ) -> Vec3 {
        let ambient = 0.02 * (eye - position).length().min(1.0);
        albedo * (shade(lights, position, normal) + Vec3::splat(ambient))
    }

    /// A slice of vectors (16-byte stride in the storage buffer).
    pub fn nearest(points: &[Vec3], p: Vec3) -> f32 {
        let mut best = f32::MAX;
        for &q in points.iter() {
            best = best.min((q - p).length());
        }
        best
    }
}

/// A second model with a slice: its binding 0 meets `many_lights`' in a
/// composed shader.
#[light_model]
pub mod more_lights {
    pub fn glow(gains: &[f32], x: f32) -> f32 {
        let mut s = 0.0;
        // An index loop, as the lecture writes it.
        #[allow(clippy::needless_range_loop)]
        for i in 0..gains.len() {
            s += gains[i] * x;
        }
        s
    }
}

/// As many slices as a function may take (four), and a render's signature
/// with two: more storage buffers per stage than WebGPU's downlevel
/// defaults (four) hold.
#[light_model]
pub mod wide_slices {
    use lighting_core::glam::Vec3;

    /// Four slices of different lengths, each summed, scaled by `x`.
    pub fn four(a: &[f32], b: &[f32], c: &[f32], d: &[f32], x: f32) -> f32 {
        let mut s = 0.0;
        for &v in a {
            s += v;
        }
        for &v in b {
            s += 2.0 * v;
        }
        for &v in c {
            s += 3.0 * v;
        }
        for &v in d {
            s += 4.0 * v;
        }
        s * x
    }

    /// Point lights at `points`, each with its gain: a render's signature.
    pub fn surface(
        gains: &[f32],
        points: &[Vec3],
        position: Vec3,
        normal: Vec3,
        albedo: Vec3,
        eye: Vec3,
    ) -> Vec3 {
        let mut sum = 0.0;
        let mut i = 0;
        while i < gains.len() && i < points.len() {
            let d = points[i] - position;
            let d2 = d.dot(d) + 0.25;
            sum += gains[i] * normal.dot(d).max(0.0) / (d2 * d2.sqrt());
            i += 1;
        }
        let ambient = 0.02 * (eye - position).length().min(1.0);
        albedo * (sum + ambient)
    }
}

/// A variant that overflows f32 where f64 does not: every lane infinite.
#[light_model]
pub mod overflow_family {
    pub fn plain(x: f32) -> f32 {
        x * 3.0 / 3.0
    }
    pub fn overflowing(x: f32) -> f32 {
        x * 1.0e30 * 1.0e30 / 1.0e30 / 1.0e30
    }
}

/// A shading function whose name is a local of the scene's fragment entry.
#[light_model]
pub mod named_like_locals {
    use lighting_core::glam::Vec3;

    pub fn eye(position: Vec3, normal: Vec3, albedo: Vec3, viewer: Vec3) -> Vec3 {
        let l = (Vec3::new(0.0, 4.0, 0.0) - position).normalize_or_zero();
        albedo * normal.dot(l).max(0.0) + (viewer - position).normalize_or_zero() * 0.01
    }
}

/// A model that takes a name the scene shader keeps (`entry_` prefix).
#[light_model]
pub mod named_like_entries {
    use lighting_core::glam::Vec3;

    pub fn entry_fs(position: Vec3, normal: Vec3, albedo: Vec3, viewer: Vec3) -> Vec3 {
        albedo * normal.dot(viewer - position).max(0.0)
    }
}

/// Constructs a review of the translator found mistranslated or refused:
/// each must mean on the GPU and in both twins what it means in Rust.
#[light_model]
pub mod review_cases {
    use lighting_core::glam::f32::Vec3 as V3;
    use lighting_core::glam::Vec3;

    /// f32's extremes in every lane, in the twins too (not DVec3's).
    pub fn far(x: f32) -> f32 {
        Vec3::MAX.x.min(x * 1.0e38) + Vec3::MIN.y.max(-x)
    }

    /// Raw identifiers in paths and casts.
    #[allow(clippy::unnecessary_cast)]
    pub fn raw(a: f32, b: f32) -> f32 {
        f32::r#max(a, b) + (a as r#f32) * std::f32::consts::r#PI
    }

    /// `^` on bools, and `^=`.
    pub fn differ(a: f32, b: f32) -> u32 {
        let mut x = (a > 0.0) ^ (b > 0.0);
        x ^= a > b;
        if x {
            1
        } else {
            0
        }
    }

    /// A literal cast to `u32` is a `u32`.
    #[allow(clippy::unnecessary_cast)]
    pub fn big(x: u32) -> u32 {
        (4000000000 as u32) / 2 + x
    }

    /// `%` in a constant.
    pub const REM: f32 = 7.5 % 2.0;

    pub fn with_rem(x: f32) -> f32 {
        x + REM
    }

    /// glam's `f32` module path.
    pub fn via_f32_module(a: V3, b: V3) -> f32 {
        (a + b).dot(lighting_core::glam::f32::Vec3::ONE)
    }

    pub fn twice(x: f32) -> f32 {
        2.0 * x
    }

    /// `[f(x); N]` calls `f` once, as Rust does.
    pub fn repeated(x: f32) -> [f32; 3] {
        [twice(x); 3]
    }

    /// A hand-written padding field: the GPU twin's own padding keeps
    /// other names.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Padded {
        pub color: Vec3,
        pub _pad0: f32,
        pub intensity: f32,
    }

    pub fn padded(p: Padded) -> f32 {
        p.color.x + p._pad0 + p.intensity
    }
}

/// Two models whose items take short names (`f`, `size`) that WGSL's
/// number suffixes and attributes also spell: composed together, the
/// names are renamed and `2.0f` or `@size` are not.
#[light_model]
pub mod short_names_a {
    use lighting_core::glam::Vec3;

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Inner {
        pub v: Vec3,
        pub w: f32,
    }

    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outer {
        pub a: f32,
        pub inner: Inner,
    }

    pub fn f(x: f32) -> f32 {
        x * 2.0
    }

    pub fn size(o: Outer) -> f32 {
        f(o.a) + o.inner.w * 1.0e-5 + 3.0
    }
}

#[light_model]
pub mod short_names_b {
    pub fn f(x: f32) -> f32 {
        x + 1.0
    }

    pub fn size(x: f32) -> f32 {
        f(x) * 0.5
    }
}

/// Cases where the error-bound twin's first analysis was wrong: libm
/// functions less accurate than 1 ULP, square roots and inverse cosines of
/// values whose bound crosses their domain's edge, a twin that panics
/// where the f32 function does not, vector `%` by infinity.
#[light_model]
pub mod bound_review {
    use lighting_core::glam::Vec3;

    pub fn tanh(x: f32) -> f32 {
        x.tanh()
    }

    pub fn sinh(x: f32) -> f32 {
        x.sinh()
    }

    pub fn atan2(y: f32, x: f32) -> f32 {
        y.atan2(x)
    }

    /// `sqrt(1 - |a|^2)`: NaN on the CPU where f32's dot rounds past 1.
    pub fn lift(a: Vec3) -> f32 {
        (1.0 - a.dot(a)).sqrt()
    }

    pub fn acos_of_product(a: f32, b: f32) -> f32 {
        (a * b).acos()
    }

    /// An index computed in f32 that the f64 twin computes one higher.
    #[allow(clippy::cast_sign_loss)]
    pub fn pick(a: f32, b: f32, c: f32) -> f32 {
        let t = [1.0, 2.0, 3.0, 4.0];
        t[(a * b * c * 4.0) as u32 as usize]
    }

    pub fn wrap(v: Vec3, m: Vec3) -> Vec3 {
        v % m
    }

    pub fn sine(x: f32) -> f32 {
        x.sin()
    }

    /// A large exponent: the base's rounding error is amplified past the
    /// first-order bound.
    pub fn pow_big(a: f32, b: f32) -> f32 {
        (a * b).powf(65536.0)
    }
}

/// Constants of structs and arrays whose values hold operators (`-1.0`,
/// `0.5 * 2.0`): their bound twins are built from each float's f32/f64
/// pair, since operators on bounds are not `const`.
#[light_model]
pub mod composite_consts {
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Falloff {
        pub k: f32,
        pub n: u32,
    }
    pub const D: Falloff = Falloff { k: -1.0, n: 3 };
    pub const W: [f32; 2] = [-0.5, 0.5 * 2.0];
    pub const NESTED: [Falloff; 2] = [D, Falloff { k: 0.1 + 0.2, n: 1 }];
    pub fn mix(x: f32) -> f32 {
        x * D.k + W[0] + W[1] + D.n as f32 + NESTED[1].k
    }
    /// `f32`'s constants by their older and longer paths.
    #[allow(clippy::legacy_numeric_constants)]
    pub fn old_paths(x: f32) -> f32 {
        x.min(std::f32::MAX) + core::f32::EPSILON + ::core::primitive::f32::MIN_POSITIVE
    }
    /// A parenthesised literal cast is typed by the cast, as rustc types it.
    #[allow(unused_parens, clippy::unnecessary_cast)]
    pub fn big_cast(x: u32) -> u32 {
        x + (4000000000) as u32
    }
    /// The model's own constant named like a vector's.
    pub const MAX: f32 = 4.0;
    pub fn capped(x: f32) -> f32 {
        x.min(self::MAX)
    }
    /// A `const fn`: the CPU function stays `const`, its twins are not.
    pub const fn half(x: f32) -> f32 {
        x * 0.5
    }
}

/// Outside a light model, the CPU `const fn` is usable in constants.
pub const HALF_OF_THREE: f32 = composite_consts::half(3.0);
