//! Front end: syn's tree becomes the typed IR.
//!
//! Checks that the module stays inside the translatable subset, resolves
//! names and types (with Rust's integer-literal inference), and reports every
//! problem under the Rust tokens responsible. Errors are collected; lowering
//! goes on after an error so one build shows all of them.

use std::collections::{BTreeSet, HashMap};

use quote::ToTokens;
use syn::spanned::Spanned;

use crate::ir::*;
use crate::names::{self, Fresh, Helper, Lane};
use crate::span::{Errors, Sp};

mod body;
mod builtins;
mod call;
mod control;
mod expr;
mod floats;
mod infer;
mod items;
mod place;
mod types;

use body::FnCx;
use items::*;
use types::*;

/// The most parameters a function may take: its kernel's argument tuple
/// implements `GpuArgs` (and `Debug`) up to 12 elements.
const MAX_PARAMS: usize = 12;

/// The deepest a block may be nested in a function (its body included) for
/// every WGSL compiler: naga allows 127 braces, Tint one level less
/// (`valid::MAX_PORTABLE_DEPTH`, which also counts an `if` as two).
pub(crate) const MAX_BLOCK_NESTING: usize = crate::valid::MAX_PORTABLE_DEPTH;

/// Names the attribute adds to the module; user items may not take them.
pub const GENERATED: &[&str] = &["WGSL", "f64", "ITEMS", "kernels", "gpu", "__bound"];

const SUPPORTED_TYPES: &str =
    "f32, i32, u32, bool, Vec2, Vec3, Vec4, Mat2, Mat3, Mat4, a struct of this module, or an \
     array `[T; N]` of them";

const MAT_METHODS: &str = "transpose determinant col (with a literal index), the fields x_axis \
     y_axis z_axis w_axis, `*` by a vector, a matrix or an f32, `+` and `-` of matrices";

const F32_METHODS: &str = "abs sqrt recip powf powi exp exp2 ln log2 sin cos tan asin acos atan \
     atan2 sinh cosh tanh floor ceil round trunc fract signum min max clamp mul_add to_radians \
     to_degrees";

const VEC_METHODS: &str = "dot cross length length_squared distance distance_squared normalize \
     normalize_or_zero lerp reflect abs min max clamp min_element max_element extend truncate \
     floor ceil trunc round fract fract_gl signum recip powf exp exp2 ln log2, and swizzles \
     (`v.xz()`, `v.zyx()`, with `glam::Vec3Swizzles` imported)";

fn has_mat(t: &Ty) -> bool {
    match t {
        Ty::Mat(_) => true,
        Ty::Array(e, _) => has_mat(e),
        _ => false,
    }
}

/// A signature, known before any body is lowered so functions may call each
/// other in any order of definition.
#[derive(Clone, Debug)]
struct Sig {
    params: Vec<Ty>,
    ret: Ty,
}

/// What a name at module scope refers to.
#[derive(Clone, Debug)]
enum Glam {
    /// `Vec2`/`Vec3`/`Vec4`.
    VecType(u8),
    /// `Mat2`/`Mat3`/`Mat4`.
    MatType(u8),
    /// `vec2`/`vec3`/`vec4`.
    VecFn(u8),
    /// `Vec2Swizzles`/`Vec3Swizzles`/`Vec4Swizzles`: traits, in scope for
    /// the CPU code's swizzle methods; no name of their own in the model.
    Swizzles,
}

/// Slice parameters a function may take.
const MAX_SLICES: usize = 4;

struct ModuleCx {
    glam: HashMap<String, Glam>,
    std_consts: HashMap<String, f32>,
    fns: HashMap<String, usize>,
    sigs: Vec<Sig>,
    /// Each function's parameter names (a slice argument must pass the
    /// caller's slice of the same name).
    sig_param_names: Vec<Vec<String>>,
    consts: HashMap<String, usize>,
    const_tys: Vec<Ty>,
    structs: HashMap<String, usize>,
    struct_fields: Vec<Vec<(String, Ty)>>,
    /// Every WGSL name at module scope: locals must not shadow them.
    module_names: Vec<String>,
    /// The same names as a set, shared by every function's fresh names.
    module_set: std::rc::Rc<std::collections::HashSet<String>>,
    /// Module `const`s with an integer literal value: usable as array lengths.
    int_consts: HashMap<String, u128>,
    /// Module `const`s declared `usize`: a product with one is a `usize`
    /// product (see `FnCx::is_usize_operand`).
    usize_consts: std::collections::HashSet<String>,
    /// The values of module `const`s of type `usize` or `u32` that are
    /// literals or computed from such constants: what bounds a product
    /// (see `FnCx::max_value`).
    uint_consts: HashMap<String, u128>,
}

/// Lowers an inline module. Returns the model; errors go to `errors`.
pub fn lower(items: &[syn::Item], errors: &mut Errors) -> Model {
    let mut cx = ModuleCx {
        glam: HashMap::new(),
        std_consts: HashMap::new(),
        fns: HashMap::new(),
        sigs: Vec::new(),
        sig_param_names: Vec::new(),
        consts: HashMap::new(),
        const_tys: Vec::new(),
        structs: HashMap::new(),
        struct_fields: Vec::new(),
        module_names: Vec::new(),
        module_set: Default::default(),
        int_consts: HashMap::new(),
        usize_consts: Default::default(),
        uint_consts: HashMap::new(),
    };
    let mut model = Model::default();
    let mut taken: HashMap<String, Sp> = HashMap::new();
    // WGSL names of module items, with the Rust name that took each: two
    // Rust names can spell one WGSL name (`abs` is reserved and becomes
    // `abs_`, which an item `abs_` also is).
    let mut wgsl_taken: HashMap<String, String> = HashMap::new();
    let mut claim = |name: &syn::Ident, errors: &mut Errors| {
        let rust = names::plain(name);
        let wgsl = names::wgsl_ident(&rust);
        match wgsl_taken.get(&wgsl) {
            Some(other) if *other != rust => errors.at(
                Sp::of(name),
                format!(
                    "`{rust}` and `{other}` would both be `{wgsl}` in the WGSL (names that WGSL \
                     reserves get a `_` added, `__` names a `u` in front); rename one of them"
                ),
            ),
            _ => {
                wgsl_taken.insert(wgsl, rust);
            }
        }
        // `r#WGSL` is `WGSL`, and `r#foo` is `foo`: raw identifiers name
        // the same items.
        let s = names::plain(name);
        if GENERATED.contains(&s.as_str()) {
            errors.at(
                Sp::of(name),
                format!("`{s}` is added to every light model by #[light_model]; rename this item"),
            );
        }
        if let Some(_prev) = taken.get(&s) {
            errors.at(
                Sp::of(name),
                format!("`{s}` is defined more than once in this light model"),
            );
        }
        taken.insert(s, Sp::of(name));
    };

    // Pass 1: names, imports, and the shapes of structs, consts and functions.
    let mut fn_items = Vec::new();
    let mut const_items = Vec::new();
    let mut struct_items = Vec::new();
    for item in items {
        match item {
            syn::Item::Use(u) => {
                check_attrs(&u.attrs, errors);
                collect_use(&u.tree, &mut Vec::new(), &mut cx, errors);
            }
            syn::Item::Fn(f) => {
                claim(&f.sig.ident, errors);
                fn_items.push(f);
            }
            syn::Item::Const(c) => {
                claim(&c.ident, errors);
                const_items.push(c);
            }
            syn::Item::Struct(s) => {
                claim(&s.ident, errors);
                struct_items.push(s);
            }
            other => reject_item(other, errors),
        }
    }

    for (i, s) in struct_items.iter().enumerate() {
        cx.structs.insert(names::plain(&s.ident), i);
    }
    // Rust takes array lengths of type `usize` only.
    for c in &const_items {
        if is_usize(&c.ty) {
            cx.usize_consts.insert(names::plain(&c.ident));
        }
        if let syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) = &*c.expr
        {
            if is_usize(&c.ty) && matches!(i.suffix(), "" | "usize") {
                if let Ok(v) = i.base10_parse::<u128>() {
                    cx.int_consts.insert(names::plain(&c.ident), v);
                }
            }
        }
    }
    // The values of `usize` and `u32` constants, literal or computed from
    // other constants (`const PIXELS: usize = W * H;`), in as many passes
    // as their dependencies need.
    // A `usize` or `u32` constant's value on the CPU (Rust's, exact; `as
    // u32` keeps the low 32 bits) and on the GPU (naga folds it in `u32`,
    // wrapping at every step): where they differ (`(3_000_000_000 +
    // 3_000_000_000) / 2`), an error, reported once, at the constant whose
    // own expression makes them differ; where they agree, the value bounds
    // products (`FnCx::max_value`).
    let mut cpu: HashMap<String, u128> = HashMap::new();
    let mut gpu: HashMap<String, u128> = HashMap::new();
    let mut differs: std::collections::HashSet<String> = Default::default();
    for _ in 0..=const_items.len() {
        let mut grew = false;
        for c in &const_items {
            let name = names::plain(&c.ident);
            let is_u32 = matches!(&*c.ty, syn::Type::Path(p) if p.path.is_ident("u32"));
            if !(is_usize(&c.ty) || is_u32) || cpu.contains_key(&name) {
                continue;
            }
            // Where Rust gives no value (a constant of a kind not computed
            // here: a call, an `if`), nothing is known: no bound.
            let Some(v) = uint_value(&c.expr, &cpu, u128::MAX) else {
                continue;
            };
            let w = gpu_uint_value(&c.expr, &gpu);
            cpu.insert(name.clone(), v);
            if let Some(w) = w {
                gpu.insert(name.clone(), w);
            }
            grew = true;
            if w == Some(v) {
                cx.uint_consts.insert(name, v);
                continue;
            }
            let mut deps = Vec::new();
            path_names(&c.expr, &mut deps);
            let inherited = deps.iter().any(|d| differs.contains(d));
            differs.insert(name);
            // A literal past `u32::MAX` is reported where it is lowered.
            if !inherited && !has_wide_literal(&c.expr) {
                let on_gpu = match w {
                    Some(w) => format!("{w} on the GPU"),
                    None => "no value on the GPU (a step wraps to a division by zero)".into(),
                };
                errors.at(
                    Sp::of(&*c.expr),
                    format!(
                        "this constant is {v} on the CPU and {on_gpu}, where a `usize` is 32 \
                         bits and naga folds the constant wrapping at 2^32: keep every step of a \
                         `usize` or `u32` constant below 2^32"
                    ),
                );
            }
        }
        if !grew {
            break;
        }
    }
    // Struct fields (may refer to other structs of the module).
    for s in &struct_items {
        model.structs.push(lower_struct(s, &cx, errors));
        cx.struct_fields.push(
            model
                .structs
                .last()
                .map(|st| {
                    st.fields
                        .iter()
                        .map(|f| (f.name.clone(), f.ty.clone()))
                        .collect()
                })
                .unwrap_or_default(),
        );
    }
    check_struct_cycles(&model, errors);

    for (i, c) in const_items.iter().enumerate() {
        cx.consts.insert(names::plain(&c.ident), i);
        let mut ty = lower_type(&c.ty, &cx, errors, TypeUse::Value);
        if has_mat(&ty) {
            errors.at(Sp::of(&c.ty), builtins::MAT_CONST);
            ty = Ty::Error;
        }
        cx.const_tys.push(ty);
    }
    for (i, f) in fn_items.iter().enumerate() {
        cx.fns.insert(names::plain(&f.sig.ident), i);
        if let Some(extra) = f.sig.inputs.iter().nth(MAX_PARAMS) {
            errors.at(
                Sp::of(extra),
                format!(
                    "a light-model function takes at most {MAX_PARAMS} parameters (its kernel's \
                     argument tuple); group the others in a struct of the module"
                ),
            );
        }
        let sig_type = |t: &syn::Type, errors: &mut Errors| -> Ty {
            if is_type_param(t, &f.sig.generics) {
                return Ty::Error;
            }
            lower_type(t, &cx, errors, TypeUse::Param)
        };
        let params: Vec<Ty> = f
            .sig
            .inputs
            .iter()
            .map(|arg| match arg {
                syn::FnArg::Typed(pt) => sig_type(&pt.ty, errors),
                syn::FnArg::Receiver(r) => {
                    errors.at(
                        Sp::of(r),
                        "`self` parameters are not supported: a light model has only free \
                         functions; take the value as an ordinary parameter",
                    );
                    Ty::Error
                }
            })
            .collect();
        let mut ret = match &f.sig.output {
            syn::ReturnType::Default => Ty::Unit,
            syn::ReturnType::Type(_, t) => sig_type(t, errors),
        };
        if let (Ty::Slice(_), syn::ReturnType::Type(_, t)) = (&ret, &f.sig.output) {
            errors.at(
                Sp::of(t),
                "a light-model function cannot return a slice; return a value (a slice is only a parameter: the storage binding it names)",
            );
            ret = Ty::Error;
        }
        if let Some(extra) = f
            .sig
            .inputs
            .iter()
            .zip(&params)
            .filter(|(_, t)| matches!(t, Ty::Slice(_)))
            .nth(MAX_SLICES)
        {
            errors.at(
                Sp::of(extra.0),
                format!(
                    "a light-model function takes at most {MAX_SLICES} slice parameters (with \
                     its kernel's 2 buffers, WebGPU's 8 storage buffers a stage); put lights of \
                     several kinds in one struct"
                ),
            );
        }
        collect_bindings(&f.sig, &params, &mut model.bindings, errors);
        cx.sig_param_names.push(
            f.sig
                .inputs
                .iter()
                .map(|a| match a {
                    syn::FnArg::Typed(pt) => match &*pt.pat {
                        syn::Pat::Ident(pi) => names::plain(&pi.ident),
                        _ => String::new(),
                    },
                    syn::FnArg::Receiver(_) => String::new(),
                })
                .collect(),
        );
        cx.sigs.push(Sig { params, ret });
    }
    cx.module_names = model
        .structs
        .iter()
        .map(|s| s.wgsl_name.clone())
        .chain(
            const_items
                .iter()
                .map(|c| names::wgsl_ident(&names::plain(&c.ident))),
        )
        .chain(
            fn_items
                .iter()
                .map(|f| names::wgsl_ident(&names::plain(&f.sig.ident))),
        )
        .collect();
    // A binding is a module-scope name too: no item may share it.
    for b in &model.bindings {
        if cx.module_names.contains(&b.wgsl_name) {
            errors.at(
                b.sp,
                format!(
                    "the slice parameter `{}` names a module-scope storage binding in WGSL, and \
                     an item of this module has the same name; rename the parameter",
                    b.name
                ),
            );
        }
    }
    cx.module_names
        .extend(model.bindings.iter().map(|b| b.wgsl_name.clone()));
    cx.module_set = std::rc::Rc::new(cx.module_names.iter().cloned().collect());
    model.scope = std::rc::Rc::clone(&cx.module_set);

    // Pass 2: values and bodies.
    for (i, c) in const_items.iter().enumerate() {
        model
            .consts
            .push(lower_const(c, cx.const_tys[i].clone(), &cx, errors));
    }
    let mut call_sites = Vec::new();
    for (i, f) in fn_items.iter().enumerate() {
        let (func, calls) = lower_fn(f, i, &cx, errors);
        model.fns.push(func);
        call_sites.push(calls);
    }
    check_recursion(&model, &call_sites, errors);
    model
}

/// The longest array a light model may declare.
const MAX_ARRAY_LEN: u32 = 1024;

fn reject_item(item: &syn::Item, errors: &mut Errors) {
    let (what, hint) = match item {
        syn::Item::Static(_) => (
            "`static` items",
            "use a `const`; WGSL has no mutable module-scope state in a light model",
        ),
        syn::Item::Impl(_) => (
            "`impl` blocks",
            "write free functions that take the struct as a parameter",
        ),
        syn::Item::Enum(_) => ("enums", "use `u32` constants or a `bool`"),
        syn::Item::Trait(_) => ("traits", "write free functions"),
        syn::Item::Type(_) => ("type aliases", "write the type itself"),
        syn::Item::Mod(_) => (
            "nested modules",
            "put each light model in its own #[light_model] module",
        ),
        syn::Item::Macro(_) => (
            "macros",
            "write the items out; the translator sees only plain items",
        ),
        syn::Item::Union(_) => ("unions", "use a struct"),
        syn::Item::ExternCrate(_) | syn::Item::ForeignMod(_) => (
            "extern items",
            "a light model can call only its own functions",
        ),
        _ => (
            "this item",
            "a light model holds `use` of glam, `const`, `struct` and `fn` items",
        ),
    };
    errors.at(
        Sp::of(item),
        format!("{what} are not supported in a light model; {hint}"),
    );
}

const ALLOWED_ATTRS: &[&str] = &[
    "doc", "inline", "allow", "warn", "deny", "expect", "must_use", "derive", "rustfmt",
];

fn check_attrs(attrs: &[syn::Attribute], errors: &mut Errors) {
    for a in attrs {
        let name = a
            .path()
            .segments
            .first()
            .map(|s| names::plain(&s.ident))
            .unwrap_or_default();
        if !ALLOWED_ATTRS.contains(&name.as_str()) {
            errors.at(
                Sp::of(a),
                format!(
                    "attribute `{name}` is not supported in a light model (the CPU and the GPU \
                     must see the same items); allowed: {}",
                    ALLOWED_ATTRS.join(", ")
                ),
            );
        }
    }
}

/// The exact value of an unsigned integer expression of literals and the
/// constants of `consts` (`+`, `-`, `*`, `/`, `%`, bit operations,
/// parentheses and casts to `usize` or `u32`), as Rust computes it, where
/// every value on the way is at most `cap`; `None` where it is not such an
/// expression, where a value passes `cap`, or where Rust would not give a
/// value (a difference below zero, a division by zero).
pub(super) fn uint_value(e: &syn::Expr, consts: &HashMap<String, u128>, cap: u128) -> Option<u128> {
    fold_uint(e, consts, Some(cap))
}

/// The value naga gives the same expression (see `uint_value`): every step
/// in `u32`, wrapping (a `usize` is a `u32` in the WGSL); `None` where it is
/// not such an expression or divides by zero.
fn gpu_uint_value(e: &syn::Expr, consts: &HashMap<String, u128>) -> Option<u128> {
    fold_uint(e, consts, None)
}

/// `uint_value` (`cap`: Rust's exact arithmetic, every value at most
/// `cap`) or `gpu_uint_value` (`None`: arithmetic modulo 2^32).
fn fold_uint(e: &syn::Expr, consts: &HashMap<String, u128>, cap: Option<u128>) -> Option<u128> {
    const M: u128 = 1 << 32;
    let v = match names::peel(e) {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) => i.base10_parse::<u128>().ok(),
        syn::Expr::Cast(c) if is_usize(&c.ty) => fold_uint(&c.expr, consts, cap),
        // `as u32` keeps the low 32 bits.
        syn::Expr::Cast(c) if matches!(&*c.ty, syn::Type::Path(p) if p.path.is_ident("u32")) => {
            fold_uint(&c.expr, consts, cap).map(|v| v & u32::MAX as u128)
        }
        syn::Expr::Binary(b) => {
            let l = fold_uint(&b.left, consts, cap)?;
            let r = fold_uint(&b.right, consts, cap)?;
            match (&b.op, cap) {
                (syn::BinOp::Add(_), Some(_)) => l.checked_add(r),
                (syn::BinOp::Sub(_), Some(_)) => l.checked_sub(r),
                (syn::BinOp::Mul(_), Some(_)) => l.checked_mul(r),
                (syn::BinOp::Add(_), None) => Some(l + r),
                (syn::BinOp::Sub(_), None) => Some(l + M - r),
                (syn::BinOp::Mul(_), None) => Some(l * r),
                (syn::BinOp::Div(_), _) => l.checked_div(r),
                (syn::BinOp::Rem(_), _) => l.checked_rem(r),
                (syn::BinOp::BitAnd(_), _) => Some(l & r),
                (syn::BinOp::BitOr(_), _) => Some(l | r),
                (syn::BinOp::BitXor(_), _) => Some(l ^ r),
                _ => None,
            }
        }
        syn::Expr::Path(p) => path_value(p, consts),
        _ => None,
    }?;
    match cap {
        Some(cap) => (v <= cap).then_some(v),
        None => Some(v % M),
    }
}

/// The value a path names among `consts` (`N`, `self::N`), or `u32::MAX`
/// and `u32::MIN` (also under `std::` and `core::`).
fn path_value(p: &syn::ExprPath, consts: &HashMap<String, u128>) -> Option<u128> {
    if let Some(n) = item_path_name(p) {
        return consts.get(&n).copied();
    }
    match path_segments(p).as_slice() {
        [.., t, m] if t == "u32" && m == "MAX" => Some(u32::MAX as u128),
        [.., t, m] if t == "u32" && m == "MIN" => Some(0),
        _ => None,
    }
}

/// Whether `e` holds an integer literal past `u32::MAX`, which the front
/// end reports where it lowers it.
fn has_wide_literal(e: &syn::Expr) -> bool {
    match names::peel(e) {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) => i
            .base10_parse::<u128>()
            .map_or(true, |v| v > u32::MAX as u128),
        syn::Expr::Binary(b) => has_wide_literal(&b.left) || has_wide_literal(&b.right),
        syn::Expr::Unary(u) => has_wide_literal(&u.expr),
        syn::Expr::Cast(c) => has_wide_literal(&c.expr),
        _ => false,
    }
}

/// The names of the paths in `e` (`N`, `self::N`), for constants'
/// dependencies.
fn path_names(e: &syn::Expr, out: &mut Vec<String>) {
    match names::peel(e) {
        syn::Expr::Binary(b) => {
            path_names(&b.left, out);
            path_names(&b.right, out);
        }
        syn::Expr::Unary(u) => path_names(&u.expr, out),
        syn::Expr::Cast(c) => path_names(&c.expr, out),
        syn::Expr::Path(p) => out.extend(item_path_name(p)),
        _ => {}
    }
}

/// Whether `op` is one of Rust's arithmetic operators (`+ - * / %`), whose
/// operands and result share one type.
pub(super) fn is_arith(op: &syn::BinOp) -> bool {
    matches!(
        op,
        syn::BinOp::Add(_)
            | syn::BinOp::Sub(_)
            | syn::BinOp::Mul(_)
            | syn::BinOp::Div(_)
            | syn::BinOp::Rem(_)
    )
}

/// A path's segments as plain names (`r#type` as `type`).
fn path_segments(p: &syn::ExprPath) -> Vec<String> {
    p.path
        .segments
        .iter()
        .map(|s| names::plain(&s.ident))
        .collect()
}

/// The module item a path names by its own name: `N` or `self::N`.
pub(super) fn item_path_name(p: &syn::ExprPath) -> Option<String> {
    if p.qself.is_some() {
        return None;
    }
    match path_segments(p).as_slice() {
        [n] => Some(n.clone()),
        [s, n] if s == "self" => Some(n.clone()),
        _ => None,
    }
}

/// Whether a `let` declares its type `usize`.
fn ty_annot_is_usize(l: &syn::Local) -> bool {
    matches!(&l.pat, syn::Pat::Type(pt) if is_usize(&pt.ty))
}

fn docs(attrs: &[syn::Attribute]) -> Vec<String> {
    let mut out = Vec::new();
    for a in attrs {
        if let syn::Meta::NameValue(nv) = &a.meta {
            if nv.path.is_ident("doc") {
                if let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) = &nv.value
                {
                    for line in s.value().lines() {
                        out.push(
                            line.strip_prefix(' ')
                                .unwrap_or(line)
                                .trim_end()
                                .to_string(),
                        );
                    }
                }
            }
        }
    }
    out
}

fn f32_const(name: &str) -> Option<f32> {
    use std::f32::consts as c;
    Some(match name {
        "PI" => c::PI,
        "TAU" => c::TAU,
        "E" => c::E,
        "FRAC_PI_2" => c::FRAC_PI_2,
        "FRAC_PI_3" => c::FRAC_PI_3,
        "FRAC_PI_4" => c::FRAC_PI_4,
        "FRAC_PI_6" => c::FRAC_PI_6,
        "FRAC_PI_8" => c::FRAC_PI_8,
        "FRAC_1_PI" => c::FRAC_1_PI,
        "FRAC_2_PI" => c::FRAC_2_PI,
        "FRAC_2_SQRT_PI" => c::FRAC_2_SQRT_PI,
        "SQRT_2" => c::SQRT_2,
        "FRAC_1_SQRT_2" => c::FRAC_1_SQRT_2,
        "LN_2" => c::LN_2,
        "LN_10" => c::LN_10,
        "LOG2_E" => c::LOG2_E,
        "LOG10_E" => c::LOG10_E,
        "LOG2_10" => c::LOG2_10,
        "LOG10_2" => c::LOG10_2,
        _ => return None,
    })
}

/// The type a block evaluates to.
pub fn block_ty(b: &Block) -> Ty {
    if let Some(t) = &b.tail {
        return t.ty.clone();
    }
    if b.stmts
        .iter()
        .any(|s| matches!(s, Stmt::Expr(e) if e.ty == Ty::Never))
    {
        return Ty::Never;
    }
    Ty::Unit
}

fn pattern_idents(p: &syn::Pat, out: &mut Vec<String>) {
    match p {
        syn::Pat::Ident(i) => out.push(names::plain(&i.ident)),
        syn::Pat::Tuple(t) => t.elems.iter().for_each(|e| pattern_idents(e, out)),
        syn::Pat::TupleStruct(t) => t.elems.iter().for_each(|e| pattern_idents(e, out)),
        syn::Pat::Struct(s) => s.fields.iter().for_each(|f| pattern_idents(&f.pat, out)),
        syn::Pat::Slice(s) => s.elems.iter().for_each(|e| pattern_idents(e, out)),
        syn::Pat::Type(t) => pattern_idents(&t.pat, out),
        syn::Pat::Reference(r) => pattern_idents(&r.pat, out),
        syn::Pat::Paren(p) => pattern_idents(&p.pat, out),
        _ => {}
    }
}

fn is_usize(t: &syn::Type) -> bool {
    matches!(t, syn::Type::Path(p) if p.path.is_ident("usize"))
}

fn macro_msg(m: &syn::Macro) -> String {
    let name = m
        .path
        .segments
        .last()
        .map(|s| names::plain(&s.ident))
        .unwrap_or_default();
    format!(
        "macros are not supported in a light model (`{name}!` has no WGSL counterpart); write the \
         code out with the supported subset"
    )
}

/// Whether `t` is a bare type parameter of `generics`. Generics have their
/// own error; a parameter is not reported again at every use.
fn is_type_param(t: &syn::Type, generics: &syn::Generics) -> bool {
    match t {
        syn::Type::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
            let name = &p.path.segments[0].ident;
            generics.type_params().any(|g| &g.ident == name)
        }
        _ => false,
    }
}

/// An array length: an integer literal, or a `usize` module `const` with a
/// literal value (`const N: usize = 4;`).
fn array_len(e: &syn::Expr, cx: &ModuleCx) -> Option<u32> {
    match e {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) => i.base10_parse::<u32>().ok(),
        syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => cx
            .int_consts
            .get(&names::plain(&p.path.segments[0].ident))
            .and_then(|v| u32::try_from(*v).ok()),
        _ => None,
    }
}

/// Whether a loop body holds a `break value` for this loop (not for a
/// nested one, and not inside a closure).
fn body_breaks_with_value(body: &syn::Block) -> bool {
    struct Finder(bool);
    impl<'ast> syn::visit::Visit<'ast> for Finder {
        fn visit_expr_break(&mut self, b: &'ast syn::ExprBreak) {
            if b.expr.is_some() && b.label.is_none() {
                self.0 = true;
            }
        }
        fn visit_expr_loop(&mut self, _: &'ast syn::ExprLoop) {}
        fn visit_expr_while(&mut self, _: &'ast syn::ExprWhile) {}
        fn visit_expr_for_loop(&mut self, _: &'ast syn::ExprForLoop) {}
        fn visit_expr_closure(&mut self, _: &'ast syn::ExprClosure) {}
    }
    let mut f = Finder(false);
    syn::visit::Visit::visit_block(&mut f, body);
    f.0
}

struct AssignFinder(bool);

impl<'ast> syn::visit::Visit<'ast> for AssignFinder {
    fn visit_expr_assign(&mut self, _: &'ast syn::ExprAssign) {
        self.0 = true;
    }
    fn visit_expr_binary(&mut self, b: &'ast syn::ExprBinary) {
        use syn::BinOp as B;
        if matches!(
            b.op,
            B::AddAssign(_)
                | B::SubAssign(_)
                | B::MulAssign(_)
                | B::DivAssign(_)
                | B::RemAssign(_)
                | B::BitAndAssign(_)
                | B::BitOrAssign(_)
                | B::BitXorAssign(_)
        ) {
            self.0 = true;
        }
        syn::visit::visit_expr_binary(self, b);
    }
}

#[allow(dead_code)]
fn span_of<T: Spanned>(t: &T) -> proc_macro2::Span {
    t.span()
}

/// Records the storage binding of every slice parameter of `sig`: one per
/// name in the module, in order of first appearance; a name used with two
/// element types is an error (it is one WGSL variable).
fn collect_bindings(
    sig: &syn::Signature,
    params: &[Ty],
    bindings: &mut Vec<Binding>,
    errors: &mut Errors,
) {
    for (arg, ty) in sig.inputs.iter().zip(params) {
        let (Ty::Slice(elem), syn::FnArg::Typed(pt)) = (ty, arg) else {
            continue;
        };
        let syn::Pat::Ident(pi) = &*pt.pat else {
            errors.at(
                Sp::of(&pt.pat),
                "a slice parameter needs a plain name: it names the storage binding",
            );
            continue;
        };
        if let Some(m) = &pi.mutability {
            errors.at(
                Sp::of(m),
                "a slice parameter cannot be `mut`: it is the module-scope storage binding of its name",
            );
        }
        let name = names::plain(&pi.ident);
        let wgsl_name = names::wgsl_ident(&name);
        match bindings.iter().find(|b| b.wgsl_name == wgsl_name) {
            Some(b) if b.elem != **elem && **elem != Ty::Error && b.elem != Ty::Error => {
                errors.at(
                    Sp::of(&pt.ty),
                    format!(
                        "the slice parameter `{name}` has another element type here than where it \
                         is first declared; a slice parameter names one storage binding of the \
                         module, so every `{name}` has one type: rename one of them"
                    ),
                );
            }
            Some(_) => {}
            None => bindings.push(Binding {
                name,
                wgsl_name,
                elem: (**elem).clone(),
                sp: Sp::of(&pi.ident),
            }),
        }
    }
}
