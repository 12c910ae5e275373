//! WGSL names: reserved words, fresh names, and the helper functions that
//! give WGSL Rust's meaning where the two languages differ.

use std::collections::HashSet;
use std::rc::Rc;

/// WGSL keywords and reserved words (WGSL spec, "Keyword and Token Summary"
/// and "Reserved Words"), plus the predeclared types and built-in functions a
/// light model is likely to shadow. A Rust identifier in this list is renamed
/// by appending `_`.
const RESERVED: &[&str] = &[
    // keywords
    "alias",
    "break",
    "case",
    "const",
    "const_assert",
    "continue",
    "continuing",
    "default",
    "diagnostic",
    "discard",
    "else",
    "enable",
    "false",
    "fn",
    "for",
    "if",
    "let",
    "loop",
    "override",
    "requires",
    "return",
    "struct",
    "switch",
    "true",
    "var",
    "while",
    // reserved words
    "NULL",
    "Self",
    "abstract",
    "active",
    "alignas",
    "alignof",
    "as",
    "asm",
    "asm_fragment",
    "async",
    "attribute",
    "auto",
    "await",
    "become",
    "cast",
    "catch",
    "class",
    "co_await",
    "co_return",
    "co_yield",
    "coherent",
    "column_major",
    "common",
    "compile",
    "compile_fragment",
    "concept",
    "const_cast",
    "consteval",
    "constexpr",
    "constinit",
    "crate",
    "debugger",
    "decltype",
    "delete",
    "demote",
    "demote_to_helper",
    "do",
    "dynamic_cast",
    "enum",
    "explicit",
    "export",
    "extends",
    "extern",
    "external",
    "fallthrough",
    "filter",
    "final",
    "finally",
    "friend",
    "from",
    "fxgroup",
    "get",
    "goto",
    "groupshared",
    "highp",
    "impl",
    "implements",
    "import",
    "inline",
    "instanceof",
    "interface",
    "layout",
    "lowp",
    "macro",
    "macro_rules",
    "match",
    "mediump",
    "meta",
    "mod",
    "module",
    "move",
    "mut",
    "mutable",
    "namespace",
    "new",
    "nil",
    "noexcept",
    "noinline",
    "nointerpolation",
    "non_coherent",
    "noncoherent",
    "noperspective",
    "null",
    "nullptr",
    "of",
    "operator",
    "package",
    "packoffset",
    "partition",
    "pass",
    "patch",
    "pixelfragment",
    "precise",
    "precision",
    "premerge",
    "priv",
    "protected",
    "pub",
    "public",
    "readonly",
    "ref",
    "regardless",
    "register",
    "reinterpret_cast",
    "require",
    "resource",
    "restrict",
    "self",
    "set",
    "shared",
    "sizeof",
    "smooth",
    "snorm",
    "static",
    "static_assert",
    "static_cast",
    "std",
    "subroutine",
    "super",
    "target",
    "template",
    "this",
    "thread_local",
    "throw",
    "trait",
    "try",
    "type",
    "typedef",
    "typeid",
    "typename",
    "typeof",
    "union",
    "unless",
    "unorm",
    "unsafe",
    "unsized",
    "use",
    "using",
    "varying",
    "virtual",
    "volatile",
    "wgsl",
    "where",
    "with",
    "writeonly",
    "yield",
    // predeclared types and enumerants
    "bool",
    "f16",
    "f32",
    "i32",
    "u32",
    "vec2",
    "vec3",
    "vec4",
    "mat2x2",
    "mat2x3",
    "mat2x4",
    "mat3x2",
    "mat3x3",
    "mat3x4",
    "mat4x2",
    "mat4x3",
    "mat4x4",
    "array",
    "atomic",
    "ptr",
    "sampler",
    "sampler_comparison",
    "vec2f",
    "vec3f",
    "vec4f",
    "vec2i",
    "vec3i",
    "vec4i",
    "vec2u",
    "vec3u",
    "vec4u",
    "read",
    "write",
    "read_write",
    "function",
    "private",
    "workgroup",
    "uniform",
    "storage",
    "bitcast",
    // built-in functions
    "abs",
    "acos",
    "acosh",
    "all",
    "any",
    "arrayLength",
    "asin",
    "asinh",
    "atan",
    "atan2",
    "atanh",
    "ceil",
    "clamp",
    "cos",
    "cosh",
    "countLeadingZeros",
    "countOneBits",
    "countTrailingZeros",
    "cross",
    "degrees",
    "determinant",
    "distance",
    "dot",
    "exp",
    "exp2",
    "extractBits",
    "faceForward",
    "firstLeadingBit",
    "firstTrailingBit",
    "floor",
    "fma",
    "fract",
    "frexp",
    "insertBits",
    "inverseSqrt",
    "ldexp",
    "length",
    "log",
    "log2",
    "max",
    "min",
    "mix",
    "modf",
    "normalize",
    "pow",
    "quantizeToF16",
    "radians",
    "reflect",
    "refract",
    "reverseBits",
    "round",
    "saturate",
    "select",
    "sign",
    "sin",
    "sinh",
    "smoothstep",
    "sqrt",
    "step",
    "tan",
    "tanh",
    "transpose",
    "trunc",
    "dpdx",
    "dpdy",
    "fwidth",
    "textureSample",
    "workgroupBarrier",
    "storageBarrier",
];

/// Whether `name` may not be used as a WGSL identifier as it is.
pub fn is_reserved(name: &str) -> bool {
    RESERVED.contains(&name) || name.starts_with("__") || name == "_" || name.starts_with("rs_")
}

/// The WGSL spelling of a Rust identifier: unchanged unless reserved.
pub fn wgsl_ident(rust: &str) -> String {
    let rust = rust.strip_prefix("r#").unwrap_or(rust);
    if rust == "_" {
        "unused".to_string()
    } else if rust.starts_with("__") {
        // WGSL reserves the `__` prefix itself: a suffix would not lift it.
        format!("u{rust}")
    } else if is_reserved(rust) {
        format!("{rust}_")
    } else {
        rust.to_string()
    }
}

/// An identifier's name without `r#` (`unraw().to_string()` in one step:
/// every conversion of a compiler identifier to text goes through the
/// compiler's symbol table, and the front end asks for thousands).
pub fn plain(ident: &proc_macro2::Ident) -> String {
    let s = ident.to_string();
    match s.strip_prefix("r#") {
        Some(r) => r.to_string(),
        None => s,
    }
}

/// A path's segments by their plain names (`r#` removed).
pub fn segments(path: &syn::Path) -> Vec<String> {
    path.segments.iter().map(|s| plain(&s.ident)).collect()
}

/// Hands out names that collide neither with each other nor with `taken`.
#[derive(Default, Clone, Debug)]
pub struct Fresh {
    /// Names taken for every `Fresh` of a module (its items' names), shared
    /// rather than copied into each function's.
    base: Rc<HashSet<String>>,
    used: HashSet<String>,
}

impl Fresh {
    pub fn with_taken<'a>(taken: impl IntoIterator<Item = &'a String>) -> Fresh {
        Fresh {
            base: Rc::default(),
            used: taken.into_iter().cloned().collect(),
        }
    }

    /// Names free of `base` and of each other; `base` is shared, so a
    /// function's names cost what the function holds, not what its module
    /// does.
    pub fn over(base: &Rc<HashSet<String>>) -> Fresh {
        Fresh {
            base: Rc::clone(base),
            used: HashSet::new(),
        }
    }

    fn taken(&self, name: &str) -> bool {
        self.used.contains(name) || self.base.contains(name)
    }

    pub fn reserve(&mut self, name: &str) {
        self.used.insert(name.to_string());
    }

    /// `base` if free, else `base_1`, `base_2`, ...
    pub fn name(&mut self, base: &str) -> String {
        let name = first_free(base, |n| self.taken(n));
        self.used.insert(name.clone());
        name
    }

    /// Names for one scope inside this one (a function's locals): free of
    /// every name here, and of each other, without copying the names here
    /// (a model's kernels each take a scope of the module's names).
    pub fn scope(&self) -> Scope<'_> {
        Scope {
            outer: self,
            used: HashSet::new(),
        }
    }
}

/// Fresh names of an inner scope: see [`Fresh::scope`].
pub struct Scope<'a> {
    outer: &'a Fresh,
    used: HashSet<String>,
}

impl Scope<'_> {
    /// `base` if neither this scope nor the outer one took it, else
    /// `base_1`, `base_2`, ...
    pub fn name(&mut self, base: &str) -> String {
        let name = first_free(base, |n| self.used.contains(n) || self.outer.taken(n));
        self.used.insert(name.clone());
        name
    }
}

/// `base`, `base_1`, `base_2`, ..: the first that `taken` says is free.
fn first_free(base: &str, taken: impl Fn(&str) -> bool) -> String {
    if !taken(base) {
        return base.to_string();
    }
    (1..)
        .map(|i| format!("{base}_{i}"))
        .find(|c| !taken(c))
        .unwrap_or_default()
}

/// Helper functions emitted into the WGSL where a built-in would not keep
/// Rust's meaning. Each is an item of the module's item table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Helper {
    /// `f32::round`: half away from zero (WGSL `round` is half to even).
    Round,
    /// `f32::fract`: `x - trunc(x)` (WGSL `fract` is `x - floor(x)`).
    Fract,
    /// `f32::signum`: `1.0` for `+0.0`, `-1.0` for `-0.0` (WGSL `sign` gives 0).
    Signum,
    /// `f32::powi`: compiler-rt's `__powisf2` loop, bit for bit.
    Powi,
    /// `f32::powf`: IEEE pow's values at zeros, infinities, one and negative
    /// bases (WGSL's `pow` is exp2(y * log2(x)), undefined there).
    Powf,
    /// `f32::atan2`: IEEE atan2's values at zeros and infinities (outside
    /// WGSL's accuracy domain).
    Atan2,
    /// `f32 % f32`: `x % inf == x` (WGSL's `x - y * trunc(x / y)` is NaN there).
    Rem,
    /// `f32 as i32`: saturating.
    F32ToI32,
    /// `f32 as u32`: saturating.
    F32ToU32,
    /// glam `normalize_or_zero`.
    NormalizeOrZero(u8),
    /// glam `length_squared`.
    LengthSquared(u8),
    /// glam `distance_squared`.
    DistanceSquared(u8),
    /// glam `lerp`.
    Lerp(u8),
    /// glam `min_element`.
    MinElement(u8),
    /// glam `max_element`.
    MaxElement(u8),
    /// An array element of a struct field padded to the 16-byte stride of
    /// uniform buffers: `struct rs_pad_f32 { v: f32, _pad_a: u32, .. }` (see [`Pad`]).
    PadElem(Pad),
    /// `array<rs_pad_E, N>` to `array<E, N>`: reading a padded field whole.
    Unpad(Pad, u32),
    /// `array<E, N>` to `array<rs_pad_E, N>`: writing a padded field whole.
    Repad(Pad, u32),
    /// A glam component-wise method whose scalar is a helper: the scalar
    /// helper applied to each lane (`Vec3::round` is `f32::round` per lane).
    Lanes(Lane, u8),
}

/// The scalar helpers glam applies lane by lane.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Lane {
    Round,
    Fract,
    Signum,
    /// `powf(self, n: f32)`: one exponent for every lane.
    Powf,
}

impl Lane {
    /// The method's Rust name.
    pub fn rust_name(self) -> &'static str {
        match self {
            Lane::Round => "round",
            Lane::Fract => "fract",
            Lane::Signum => "signum",
            Lane::Powf => "powf",
        }
    }

    /// The scalar helper applied to each lane.
    pub fn scalar(self) -> Helper {
        match self {
            Lane::Round => Helper::Round,
            Lane::Fract => Helper::Fract,
            Lane::Signum => Helper::Signum,
            Lane::Powf => Helper::Powf,
        }
    }
}

/// Element types whose arrays are padded inside structs: their natural
/// stride (4 or 8 bytes) is not the multiple of 16 uniform buffers need.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Pad {
    F32,
    I32,
    U32,
    Vec2,
}

impl Pad {
    /// The WGSL element type.
    pub fn wgsl(self) -> &'static str {
        match self {
            Pad::F32 => "f32",
            Pad::I32 => "i32",
            Pad::U32 => "u32",
            Pad::Vec2 => "vec2<f32>",
        }
    }

    /// The element's part of helper names.
    fn suffix(self) -> &'static str {
        match self {
            Pad::F32 => "f32",
            Pad::I32 => "i32",
            Pad::U32 => "u32",
            Pad::Vec2 => "vec2",
        }
    }

    /// The padded element struct's name (`rs_pad_f32`).
    pub fn struct_name(self) -> String {
        format!("rs_pad_{}", self.suffix())
    }

    /// Words of padding after the element's value (to 16 bytes).
    pub fn words(self) -> u32 {
        match self {
            Pad::Vec2 => 2,
            _ => 3,
        }
    }

    /// The padded element's constructor around a value's WGSL text:
    /// `rs_pad_f32(x, 0u, 0u, 0u)`.
    pub fn construct(self, value: &str) -> String {
        let zeros: String = (0..self.words()).map(|_| ", 0u").collect();
        format!("{}({value}{zeros})", self.struct_name())
    }
}

fn vec_ty(n: u8) -> String {
    format!("vec{n}<f32>")
}

fn components(n: u8) -> &'static [&'static str] {
    &["x", "y", "z", "w"][..n as usize]
}

impl Helper {
    pub fn wgsl_name(self) -> String {
        match self {
            Helper::Round => "rs_round".into(),
            Helper::Fract => "rs_fract".into(),
            Helper::Signum => "rs_signum".into(),
            Helper::Powi => "rs_powi".into(),
            Helper::Powf => "rs_powf".into(),
            Helper::Atan2 => "rs_atan2".into(),
            Helper::Rem => "rs_rem".into(),
            Helper::F32ToI32 => "rs_f32_to_i32".into(),
            Helper::F32ToU32 => "rs_f32_to_u32".into(),
            Helper::NormalizeOrZero(n) => format!("rs_normalize_or_zero_vec{n}"),
            Helper::LengthSquared(n) => format!("rs_length_squared_vec{n}"),
            Helper::DistanceSquared(n) => format!("rs_distance_squared_vec{n}"),
            Helper::Lerp(n) => format!("rs_lerp_vec{n}"),
            Helper::MinElement(n) => format!("rs_min_element_vec{n}"),
            Helper::MaxElement(n) => format!("rs_max_element_vec{n}"),
            Helper::PadElem(p) => p.struct_name(),
            Helper::Unpad(p, n) => format!("rs_unpad_{}_x{n}", p.suffix()),
            Helper::Repad(p, n) => format!("rs_repad_{}_x{n}", p.suffix()),
            Helper::Lanes(l, n) => format!("{}_vec{n}", l.scalar().wgsl_name()),
        }
    }

    /// The helpers this one's WGSL uses.
    pub fn deps(self) -> Vec<Helper> {
        match self {
            Helper::Unpad(p, _) | Helper::Repad(p, _) => vec![Helper::PadElem(p)],
            Helper::Lanes(l, _) => vec![l.scalar()],
            _ => Vec::new(),
        }
    }

    /// The helper's WGSL definition.
    pub fn wgsl(self) -> String {
        let name = self.wgsl_name();
        match self {
            Helper::Round => format!(
                "// Rust `f32::round`: halfway cases away from zero.\n\
                 fn {name}(x: f32) -> f32 {{\n    let t = trunc(x);\n    \
                 return select(t, t + sign(x), abs(x - t) >= 0.5f);\n}}\n"
            ),
            Helper::Fract => format!(
                "// Rust `f32::fract`: x - trunc(x).\n\
                 fn {name}(x: f32) -> f32 {{\n    return x - trunc(x);\n}}\n"
            ),
            Helper::Signum => format!(
                "// Rust `f32::signum`: the sign bit decides, so +0 gives 1 and -0 gives -1.\n\
                 fn {name}(x: f32) -> f32 {{\n    \
                 return select(1.0f, -1.0f, (bitcast<u32>(x) & 0x80000000u) != 0u);\n}}\n"
            ),
            Helper::Powi => format!(
                "// Rust `f32::powi`: the square-and-multiply loop of compiler-rt's __powisf2.\n\
                 fn {name}(x: f32, n: i32) -> f32 {{\n    var a = x;\n    var b = n;\n    \
                 var r = 1.0f;\n    loop {{\n        if (b & 1) != 0 {{\n            r = r * a;\n        }}\n        \
                 b = b / 2;\n        if b == 0 {{\n            break;\n        }}\n        a = a * a;\n    }}\n    \
                 return select(r, 1.0f / r, n < 0);\n}}\n"
            ),
            // Classified by the bits, not by comparisons: WGSL may assume no
            // NaN or infinity at run time, and Rust maps NaN to 0.
            // NaN and infinity are never WGSL constants (a shader-creation
            // error): they are made from the operand's bits at run time.
            Helper::Powf => format!(
                "// Rust `f32::powf` (IEEE pow): zeros, infinities, 1, NaN and negative bases decided on the bits;\n\
                 // WGSL's pow (exp2(y * log2(x))) only for |x|^y with finite x != 0 and finite y.\n\
                 fn {name}(x: f32, y: f32) -> f32 {{\n    \
                 let bx = bitcast<u32>(x);\n    let by = bitcast<u32>(y);\n    \
                 let ax = bx & 0x7fffffffu;\n    let ay = by & 0x7fffffffu;\n    \
                 let inf = bitcast<f32>(0x7f800000u | (bx & 0u));\n    \
                 let nan = bitcast<f32>(0x7fc00000u | (bx & 0u));\n    \
                 // |y| >= 2^24 is an even integer; below, trunc and i32 are exact.\n    \
                 let big = ay >= 0x4b800000u;\n    \
                 let yint = big || trunc(y) == y;\n    \
                 let odd = !big && yint && (i32(y) & 1) != 0;\n    \
                 var m = pow(bitcast<f32>(ax), y);\n    \
                 if ax == 0u || ax == 0x7f800000u {{\n        \
                 m = select(inf, 0.0f, (ax == 0u) == ((by >> 31u) == 0u));\n    }}\n    \
                 if ay == 0x7f800000u {{\n        \
                 m = select(select(0.0f, inf, (ax < 0x3f800000u) == ((by >> 31u) != 0u)), 1.0f, ax == 0x3f800000u);\n    }}\n    \
                 var r = select(m, -m, odd && (bx >> 31u) != 0u);\n    \
                 if (bx >> 31u) != 0u && ax != 0u && ax < 0x7f800000u && !yint {{\n        r = nan;\n    }}\n    \
                 if ax > 0x7f800000u || ay > 0x7f800000u {{\n        r = nan;\n    }}\n    \
                 if ay == 0u || bx == 0x3f800000u {{\n        r = 1.0f;\n    }}\n    \
                 return r;\n}}\n"
            ),
            Helper::Atan2 => format!(
                "// Rust `f32::atan2` (IEEE atan2): zeros and infinities decided on the bits, the sign\n\
                 // always y's; WGSL's atan2 (accurate for normal, finite operands) for the rest.\n\
                 fn {name}(y: f32, x: f32) -> f32 {{\n    \
                 let by = bitcast<u32>(y);\n    let bx = bitcast<u32>(x);\n    \
                 let ay = by & 0x7fffffffu;\n    let ax = bx & 0x7fffffffu;\n    \
                 let xneg = (bx >> 31u) != 0u;\n    \
                 var r = abs(atan2(y, x));\n    \
                 if ax == 0u {{\n        r = 1.57079637f;\n    }}\n    \
                 if ay == 0u {{\n        r = select(0.0f, 3.14159274f, xneg);\n    }}\n    \
                 if ax == 0x7f800000u {{\n        \
                 r = select(select(0.0f, 3.14159274f, xneg), select(0.785398185f, 2.35619450f, xneg), ay == 0x7f800000u);\n    \
                 }} else if ay == 0x7f800000u {{\n        r = 1.57079637f;\n    }}\n    \
                 r = bitcast<f32>(bitcast<u32>(r) | (by & 0x80000000u));\n    \
                 return select(r, y + x, ax > 0x7f800000u || ay > 0x7f800000u);\n}}\n"
            ),
            Helper::Rem => format!(
                "// Rust `f32 % f32` (fmod): a finite x % an infinite y is x; WGSL's x - y * trunc(x / y) otherwise.\n\
                 fn {name}(x: f32, y: f32) -> f32 {{\n    \
                 let inf_y = (bitcast<u32>(y) & 0x7fffffffu) == 0x7f800000u;\n    \
                 let finite_x = (bitcast<u32>(x) & 0x7fffffffu) < 0x7f800000u;\n    \
                 return select(x % y, x, inf_y && finite_x);\n}}\n"
            ),
            Helper::F32ToI32 => format!(
                "// Rust `f32 as i32`: NaN gives 0, out of range saturates (2^31 is 0x4f000000).\n\
                 fn {name}(x: f32) -> i32 {{\n    \
                 let b = bitcast<u32>(x);\n    let m = b & 0x7fffffffu;\n    \
                 let sat = select(2147483647i, -2147483647i - 1i, (b >> 31u) != 0u);\n    \
                 return select(select(i32(x), sat, m >= 0x4f000000u), 0i, m > 0x7f800000u);\n}}\n"
            ),
            Helper::F32ToU32 => format!(
                "// Rust `f32 as u32`: NaN and negatives give 0, out of range saturates (2^32 is 0x4f800000).\n\
                 fn {name}(x: f32) -> u32 {{\n    \
                 let b = bitcast<u32>(x);\n    let m = b & 0x7fffffffu;\n    \
                 let v = select(select(u32(x), 4294967295u, m >= 0x4f800000u), 0u, (b >> 31u) != 0u);\n    \
                 return select(v, 0u, m > 0x7f800000u);\n}}\n"
            ),
            Helper::NormalizeOrZero(n) => {
                let t = vec_ty(n);
                format!(
                    "// glam `normalize_or_zero`: v * (1 / |v|) when that reciprocal is finite and positive, else zero.\n\
                     // Decided on dot(v, v) in [2^-126, f32::MAX] (finite: below the bits of infinity), never on\n\
                     // sqrt(0) or 1 / 0: WGSL leaves sqrt undefined at 0 and below 2^-126, so a vector shorter\n\
                     // than 2^-63 gives zero.\n\
                     fn {name}(v: {t}) -> {t} {{\n    let d = dot(v, v);\n    \
                     return select({t}(0.0f), v * (1.0f / sqrt(d)), d >= {min} && bitcast<u32>(d) < 0x7f800000u);\n}}\n",
                    // Written as every other literal (`f32_lit`). f32::MAX
                    // is no literal here: its shortest decimal lies above
                    // it (Tint refuses it), and its hex float is one the
                    // WESL compiler misreads (as infinity).
                    min = f32_lit(f32::MIN_POSITIVE),
                )
            }
            Helper::LengthSquared(n) => {
                let t = vec_ty(n);
                format!(
                    "// glam `length_squared`: dot(v, v).\n\
                     fn {name}(v: {t}) -> f32 {{\n    return dot(v, v);\n}}\n"
                )
            }
            Helper::DistanceSquared(n) => {
                let t = vec_ty(n);
                format!(
                    "// glam `distance_squared`: |a - b|^2.\n\
                     fn {name}(a: {t}, b: {t}) -> f32 {{\n    let d = a - b;\n    return dot(d, d);\n}}\n"
                )
            }
            Helper::Lerp(n) => {
                let t = vec_ty(n);
                format!(
                    "// glam `lerp`: a * (1 - s) + b * s.\n\
                     fn {name}(a: {t}, b: {t}, s: f32) -> {t} {{\n    return a * (1.0f - s) + b * s;\n}}\n"
                )
            }
            Helper::MinElement(n) | Helper::MaxElement(n) => {
                // glam: `let min = |a, b| if a < b { a } else { b }; min(x, min(y, z))`
                let (f, op) = if matches!(self, Helper::MinElement(_)) {
                    ("min", "<")
                } else {
                    ("max", ">")
                };
                let c = components(n);
                let t = vec_ty(n);
                let mut body = format!("    var m = v.{};\n", c[n as usize - 1]);
                for comp in c[..n as usize - 1].iter().rev() {
                    body.push_str(&format!("    m = select(m, v.{comp}, v.{comp} {op} m);\n"));
                }
                format!(
                    "// glam `{f}_element`: `if a {op} b {{ a }} else {{ b }}`, folded from the last lane.\n\
                     fn {name}(v: {t}) -> f32 {{\n{body}    return m;\n}}\n"
                )
            }
            Helper::Lanes(l, n) => {
                let t = vec_ty(n);
                let f = l.scalar().wgsl_name();
                let (params, extra) = match l {
                    Lane::Powf => (format!("v: {t}, y: f32"), ", y"),
                    _ => (format!("v: {t}"), ""),
                };
                let lanes: Vec<String> = components(n)
                    .iter()
                    .map(|c| format!("{f}(v.{c}{extra})"))
                    .collect();
                format!(
                    "// glam's component-wise `{}`: Rust's scalar meaning in every lane.\n\
                     fn {name}({params}) -> {t} {{\n    return {t}({});\n}}\n",
                    l.rust_name(),
                    lanes.join(", ")
                )
            }
            Helper::PadElem(p) => format!(
                "// An array element of a struct field, padded to the 16-byte stride uniform buffers need\n\
                 // (with members, not attributes, so every consumer keeps the stride).\n\
                 struct {name} {{\n    v: {},\n{}}}\n",
                p.wgsl(),
                (0..p.words() as usize)
                    .map(|k| format!("    {}: u32,\n", pad_member(k)))
                    .collect::<String>()
            ),
            Helper::Unpad(p, n) => format!(
                "// A padded struct field read whole: `array<{e}, {n}>`.\n\
                 fn {name}(a: array<{s}, {n}>) -> array<{e}, {n}> {{\n    \
                 var r: array<{e}, {n}>;\n    \
                 for (var i = 0u; i < {n}u; i = i + 1u) {{\n        r[i] = a[i].v;\n    }}\n    \
                 return r;\n}}\n",
                e = p.wgsl(),
                s = p.struct_name()
            ),
            Helper::Repad(p, n) => format!(
                "// An `array<{e}, {n}>` stored whole into a padded struct field.\n\
                 fn {name}(a: array<{e}, {n}>) -> array<{s}, {n}> {{\n    \
                 var r: array<{s}, {n}>;\n    \
                 for (var i = 0u; i < {n}u; i = i + 1u) {{\n        r[i].v = a[i];\n    }}\n    \
                 return r;\n}}\n",
                e = p.wgsl(),
                s = p.struct_name()
            ),
        }
    }
}

/// The name of padding member `k` of a WGSL struct: `_pad_a`, `_pad_b`,
/// .., `_pad_z`, `_pad_aa`, ..: letters, since naga's writers append `_` to
/// a name that ends in a digit (`_pad0` comes back as `_pad0_`), and
/// naga_oil refuses a module whose member names its writer changed.
pub fn pad_member(k: usize) -> String {
    let mut letters = Vec::new();
    let mut n = k + 1;
    while n > 0 {
        n -= 1;
        letters.push(b'a' + (n % 26) as u8);
        n /= 26;
    }
    letters.reverse();
    format!("_pad_{}", String::from_utf8(letters).unwrap_or_default())
}

/// An f32 literal that every WGSL implementation parses back to the same
/// value: Rust's shortest round-trip decimal where naga (which reads it
/// straight to f32) and Tint (which reads it as an f64, refuses it above
/// f32::MAX and rounds it from there) both get the value, and the exact
/// hexadecimal float elsewhere: `f32::MAX` is `0x1.fffffep127f`, its
/// shortest decimal `3.4028235e38` lying above it.
pub fn f32_lit(v: f32) -> String {
    let s = format!("{v:?}");
    let s = if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    };
    // naga reads a decimal straight to f32; Tint reads it as an f64, refuses
    // it above f32::MAX and rounds it to f32 from there. Where either would
    // not give `v` (only f32::MAX's neighbourhood: the shortest decimal of
    // f32::MAX lies above it), the exact hexadecimal float.
    let read_alike = s
        .parse::<f64>()
        .is_ok_and(|d| d.abs() <= f32::MAX as f64 && d as f32 == v);
    let s = if read_alike || !v.is_finite() {
        s
    } else {
        hex_f32(v)
    };
    if v.is_sign_negative() {
        format!("({s}f)")
    } else {
        format!("{s}f")
    }
}

/// `v` as a WGSL hexadecimal float, exactly (`0x1.fffffep127` for
/// `f32::MAX`), without a suffix; `-` first where negative.
pub fn hex_f32(v: f32) -> String {
    let bits = v.to_bits();
    let sign = if v.is_sign_negative() { "-" } else { "" };
    let exponent = ((bits >> 23) & 0xff) as i32;
    let mantissa = bits & 0x7f_ffff;
    let (lead, exp) = if exponent == 0 {
        (0, -126)
    } else {
        (1, exponent - 127)
    };
    let digits = format!("{:06x}", mantissa << 1);
    let frac = digits.trim_end_matches('0');
    if frac.is_empty() {
        format!("{sign}0x{lead}p{exp}")
    } else {
        format!("{sign}0x{lead}.{frac}p{exp}")
    }
}

/// Rust's keywords, strict and reserved, of every edition: a name among
/// them is written raw (`r#loop`), which every edition accepts.
const RUST_KEYWORDS: &[&str] = &[
    "abstract", "as", "async", "await", "become", "box", "break", "const", "continue", "do", "dyn",
    "else", "enum", "extern", "false", "final", "fn", "for", "gen", "if", "impl", "in", "let",
    "loop", "macro", "match", "mod", "move", "mut", "override", "priv", "pub", "ref", "return",
    "static", "struct", "trait", "true", "try", "type", "typeof", "unsafe", "unsized", "use",
    "virtual", "where", "while", "yield",
];

/// The Rust identifier, as text, for a name the front end stored without
/// its `r#` (the name of a user's identifier): raw where the name is a Rust
/// keyword (`loop` -> `r#loop`); `__invalid` for the names no identifier,
/// raw or not, can take.
pub fn rust_ident_text(name: &str) -> String {
    if matches!(name, "self" | "Self" | "super" | "crate" | "_") || name.is_empty() {
        "__invalid".to_string()
    } else if RUST_KEYWORDS.contains(&name) {
        format!("r#{name}")
    } else {
        name.to_string()
    }
}

/// [`rust_ident_text`] as an identifier.
pub fn rust_ident(name: &str, span: proc_macro2::Span) -> proc_macro2::Ident {
    match rust_ident_text(name).strip_prefix("r#") {
        Some(raw) => proc_macro2::Ident::new_raw(raw, span),
        None => proc_macro2::Ident::new(&rust_ident_text(name), span),
    }
}

/// `e` without the parentheses and invisible groups around it.
pub(crate) fn peel(mut e: &syn::Expr) -> &syn::Expr {
    loop {
        match e {
            syn::Expr::Paren(p) => e = &p.expr,
            syn::Expr::Group(g) => e = &g.expr,
            _ => return e,
        }
    }
}

/// The name an item defines in its module, if it has one.
pub fn item_name(i: &syn::Item) -> Option<String> {
    let id = match i {
        syn::Item::Const(c) => &c.ident,
        syn::Item::Fn(f) => &f.sig.ident,
        syn::Item::Struct(s) => &s.ident,
        syn::Item::Mod(m) => &m.ident,
        syn::Item::Static(s) => &s.ident,
        syn::Item::Enum(e) => &e.ident,
        syn::Item::Type(t) => &t.ident,
        syn::Item::Trait(t) => &t.ident,
        syn::Item::Union(u) => &u.ident,
        _ => return None,
    };
    // `r#foo` names `foo`.
    Some(plain(id))
}

#[cfg(test)]
mod literal_tests {
    use super::f32_lit;

    /// The f32 naga reads `lit` as, from a module-scope constant.
    fn naga_value(lit: &str) -> f32 {
        let module = naga::front::wgsl::parse_str(&format!("const c: f32 = {lit};"))
            .unwrap_or_else(|e| panic!("{lit}: {}", e.message()));
        let (_, c) = module.constants.iter().next().unwrap();
        match module.global_expressions[c.init] {
            naga::Expression::Literal(naga::Literal::F32(v)) => v,
            ref other => panic!("{lit}: {other:?}"),
        }
    }

    #[test]
    fn every_f32_literal_reads_back_as_its_value_in_naga_and_as_tint_reads_it() {
        let mut values = vec![
            f32::MAX,
            f32::MIN,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::EPSILON,
            f32::from_bits(1),
            f32::from_bits(0x007f_ffff),
            f32::from_bits(0x7f7f_fffe),
            0.1,
            1.0e-4,
            -2.5,
            16_777_217.0,
            3.4028233e38,
        ];
        // A deterministic spread of bit patterns over every binade.
        let mut x: u32 = 0x9e37_79b9;
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            let v = f32::from_bits(x);
            if v.is_finite() {
                values.push(v);
            }
        }
        for v in values {
            let lit = f32_lit(v);
            assert_eq!(naga_value(&lit).to_bits(), v.to_bits(), "{v:e}: {lit}");
            let bare = lit.trim_start_matches('(').trim_end_matches(')');
            let bare = bare.strip_suffix('f').unwrap_or(bare);
            if !bare.contains("0x") {
                // Tint's reading: an f64, within f32's range, rounded to f32.
                let d: f64 = bare.parse().unwrap();
                assert!(d.abs() <= f32::MAX as f64, "{v:e}: {lit}");
                assert_eq!((d as f32).to_bits(), v.to_bits(), "{v:e}: {lit}");
            }
        }
        assert_eq!(f32_lit(f32::MAX), "0x1.fffffep127f");
        assert_eq!(f32_lit(0.5), "0.5f");
    }
}
