//! Front end: syn's tree becomes the typed IR.
//!
//! Checks that the module stays inside the translatable subset, resolves
//! names and types (with Rust's integer-literal inference), and reports every
//! problem under the Rust tokens responsible. Errors are collected; lowering
//! goes on after an error so one build shows all of them.

use std::collections::{BTreeSet, HashMap};

use quote::ToTokens;
use syn::ext::IdentExt;
use syn::spanned::Spanned;

use crate::ir::*;
use crate::names::{self, Fresh, Helper};
use crate::span::{Errors, Sp};

/// The most parameters a function may take: its kernel's argument tuple
/// implements `GpuArgs` (and `Debug`) up to 12 elements.
const MAX_PARAMS: usize = 12;

/// WGSL's limit on brace-enclosed statements nested in a function.
const MAX_BLOCK_NESTING: usize = 127;

/// Names the attribute adds to the module; user items may not take them.
pub const GENERATED: &[&str] = &["WGSL", "f64", "ITEMS", "kernels", "gpu", "__bound"];

const SUPPORTED_TYPES: &str =
    "f32, i32, u32, bool, Vec2, Vec3, Vec4, a struct of this module, or an array `[T; N]` of them";

const F32_METHODS: &str = "abs sqrt recip powf powi exp exp2 ln log2 sin cos tan asin acos atan \
     atan2 sinh cosh tanh floor ceil round trunc fract signum min max clamp mul_add to_radians \
     to_degrees";

const VEC_METHODS: &str = "dot cross length length_squared distance distance_squared normalize \
     normalize_or_zero lerp reflect abs min max clamp min_element max_element extend truncate";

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
    /// `vec2`/`vec3`/`vec4`.
    VecFn(u8),
}

struct ModuleCx {
    glam: HashMap<String, Glam>,
    std_consts: HashMap<String, f32>,
    fns: HashMap<String, usize>,
    sigs: Vec<Sig>,
    consts: HashMap<String, usize>,
    const_tys: Vec<Ty>,
    structs: HashMap<String, usize>,
    struct_fields: Vec<Vec<(String, Ty)>>,
    /// Every WGSL name at module scope: locals must not shadow them.
    module_names: Vec<String>,
    /// Module `const`s with an integer literal value: usable as array lengths.
    int_consts: HashMap<String, u128>,
}

/// Lowers an inline module. Returns the model; errors go to `errors`.
pub fn lower(items: &[syn::Item], errors: &mut Errors) -> Model {
    let mut cx = ModuleCx {
        glam: HashMap::new(),
        std_consts: HashMap::new(),
        fns: HashMap::new(),
        sigs: Vec::new(),
        consts: HashMap::new(),
        const_tys: Vec::new(),
        structs: HashMap::new(),
        struct_fields: Vec::new(),
        module_names: Vec::new(),
        int_consts: HashMap::new(),
    };
    let mut model = Model::default();
    let mut taken: HashMap<String, Sp> = HashMap::new();
    let mut claim = |name: &syn::Ident, errors: &mut Errors| {
        let s = name.to_string();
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
        cx.structs.insert(s.ident.unraw().to_string(), i);
    }
    // Rust takes array lengths of type `usize` only.
    for c in &const_items {
        if let syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) = &*c.expr
        {
            if is_usize(&c.ty) && matches!(i.suffix(), "" | "usize") {
                if let Ok(v) = i.base10_parse::<u128>() {
                    cx.int_consts.insert(c.ident.unraw().to_string(), v);
                }
            }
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
        cx.consts.insert(c.ident.unraw().to_string(), i);
        let ty = lower_type(&c.ty, &cx, errors, TypeUse::Value);
        cx.const_tys.push(ty);
    }
    for (i, f) in fn_items.iter().enumerate() {
        cx.fns.insert(f.sig.ident.unraw().to_string(), i);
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
        let params = f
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
        let ret = match &f.sig.output {
            syn::ReturnType::Default => Ty::Unit,
            syn::ReturnType::Type(_, t) => sig_type(t, errors),
        };
        cx.sigs.push(Sig { params, ret });
    }
    cx.module_names = model
        .structs
        .iter()
        .map(|s| s.wgsl_name.clone())
        .chain(
            const_items
                .iter()
                .map(|c| names::wgsl_ident(&c.ident.unraw().to_string())),
        )
        .chain(
            fn_items
                .iter()
                .map(|f| names::wgsl_ident(&f.sig.ident.unraw().to_string())),
        )
        .collect();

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
            .map(|s| s.ident.unraw().to_string())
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

fn collect_use(
    tree: &syn::UseTree,
    prefix: &mut Vec<String>,
    cx: &mut ModuleCx,
    errors: &mut Errors,
) {
    match tree {
        syn::UseTree::Path(p) => {
            prefix.push(p.ident.unraw().to_string());
            collect_use(&p.tree, prefix, cx, errors);
            prefix.pop();
        }
        syn::UseTree::Group(g) => {
            for t in &g.items {
                collect_use(t, prefix, cx, errors);
            }
        }
        syn::UseTree::Name(n) => use_leaf(&n.ident, &n.ident, prefix, cx, errors),
        syn::UseTree::Rename(r) => use_leaf(&r.ident, &r.rename, prefix, cx, errors),
        syn::UseTree::Glob(g) => errors.at(
            Sp::of(g),
            "glob imports are not supported in a light model; name the items, e.g. \
             `use lighting_core::glam::{Vec3, vec3};`",
        ),
    }
}

fn use_leaf(
    ident: &syn::Ident,
    alias: &syn::Ident,
    prefix: &[String],
    cx: &mut ModuleCx,
    errors: &mut Errors,
) {
    let name = ident.unraw().to_string();
    let is_glam = prefix.iter().any(|s| s == "glam");
    let is_consts = prefix.len() >= 2
        && prefix[prefix.len() - 1] == "consts"
        && prefix[prefix.len() - 2] == "f32";
    let glam = match name.as_str() {
        "Vec2" => Some(Glam::VecType(2)),
        "Vec3" => Some(Glam::VecType(3)),
        "Vec4" => Some(Glam::VecType(4)),
        "vec2" => Some(Glam::VecFn(2)),
        "vec3" => Some(Glam::VecFn(3)),
        "vec4" => Some(Glam::VecFn(4)),
        _ => None,
    };
    if is_glam {
        match glam {
            Some(g) => {
                cx.glam.insert(alias.to_string(), g);
            }
            None => errors.at(
                Sp::of(ident),
                format!(
                    "glam's `{name}` is not supported in a light model; the glam items it \
                     translates are Vec2, Vec3, Vec4, vec2, vec3 and vec4"
                ),
            ),
        }
    } else if is_consts {
        match f32_const(&name) {
            Some(v) => {
                cx.std_consts.insert(alias.to_string(), v);
            }
            None => errors.at(
                Sp::of(ident),
                format!("`f32::consts::{name}` is not a known constant"),
            ),
        }
    } else {
        errors.at(
            Sp::of(ident),
            format!(
                "`use` of `{}` is not supported in a light model; only glam's Vec2, Vec3, Vec4, \
                 vec2, vec3, vec4 and `std::f32::consts` items can be imported",
                prefix
                    .iter()
                    .cloned()
                    .chain([name.clone()])
                    .collect::<Vec<_>>()
                    .join("::")
            ),
        )
    }
}

#[derive(Clone, Copy, PartialEq)]
enum TypeUse {
    /// A function parameter or result, a local, a constant.
    Value,
    Param,
    /// A struct field: must be host-shareable.
    Field,
}

fn lower_type(ty: &syn::Type, cx: &ModuleCx, errors: &mut Errors, usage: TypeUse) -> Ty {
    let sp = Sp::of(ty);
    match ty {
        syn::Type::Paren(p) => lower_type(&p.elem, cx, errors, usage),
        syn::Type::Group(g) => lower_type(&g.elem, cx, errors, usage),
        syn::Type::Tuple(t) if t.elems.is_empty() => Ty::Unit,
        syn::Type::Tuple(_) => {
            errors.at(
                sp,
                "tuples are not supported in a light model; use a struct of this module",
            );
            Ty::Error
        }
        syn::Type::Reference(_) | syn::Type::Ptr(_) => {
            errors.at(
                sp,
                "references and pointers are not supported in a light model; pass values \
                 (every light-model type is `Copy`)",
            );
            Ty::Error
        }
        syn::Type::Array(a) => {
            let elem = lower_type(&a.elem, cx, errors, usage);
            let n = array_len(&a.len, cx);
            match n {
                Some(n) if n > 0 && n <= MAX_ARRAY_LEN => Ty::Array(Box::new(elem), n),
                _ => {
                    errors.at(
                        Sp::of(&a.len),
                        format!(
                            "the length of an array in a light model must be an integer literal \
                             or a `usize` module `const` with a literal value, from 1 to {MAX_ARRAY_LEN} \
                             (arrays are passed by value, element by element); for more lights \
                             use a storage buffer (`lighting_core::buffers`)"
                        ),
                    );
                    Ty::Error
                }
            }
        }
        syn::Type::Path(p) if p.qself.is_none() => {
            let segs: Vec<String> = p
                .path
                .segments
                .iter()
                .map(|s| s.ident.unraw().to_string())
                .collect();
            let last = segs.last().cloned().unwrap_or_default();
            if p.path.segments.iter().any(|s| !s.arguments.is_empty()) {
                let msg = match last.as_str() {
                    "Vec" | "Box" | "Rc" | "Arc" | "HashMap" | "VecDeque" | "BTreeMap" => format!(
                        "`{last}` is a heap type and cannot go to the GPU; use a fixed array `[T; N]` (for many lights, a storage buffer: `lighting_core::buffers`)"
                    ),
                    "Option" | "Result" => format!(
                        "`{last}` is not supported in a light model (WGSL has no sum types); return a value and a `bool` or `u32` flag in a struct"
                    ),
                    _ => format!("generic types are not supported in a light model (WGSL has no generics); use {SUPPORTED_TYPES}"),
                };
                errors.at(sp, msg);
                return Ty::Error;
            }
            let t = if segs.len() == 1 {
                match last.as_str() {
                    "f32" => Some(Ty::F32),
                    "i32" => Some(Ty::I32),
                    "u32" => Some(Ty::U32),
                    "bool" => Some(Ty::Bool),
                    "usize" => Some(Ty::U32),
                    _ => match cx.glam.get(&last) {
                        Some(Glam::VecType(n)) => Some(Ty::Vec(*n)),
                        _ => cx.structs.get(&last).map(|i| Ty::Struct(*i)),
                    },
                }
            } else if segs.iter().any(|s| s == "glam") {
                match last.as_str() {
                    "Vec2" => Some(Ty::Vec(2)),
                    "Vec3" => Some(Ty::Vec(3)),
                    "Vec4" => Some(Ty::Vec(4)),
                    _ => None,
                }
            } else {
                None
            };
            match t {
                Some(t) => {
                    if last == "usize" && usage != TypeUse::Value {
                        errors.at(
                            sp,
                            "`usize` has no GPU counterpart of the same width; use `u32` here \
                             (`usize` is allowed for locals, casts and array indices)",
                        );
                        return Ty::Error;
                    }
                    if usage == TypeUse::Field && t == Ty::Bool {
                        errors.at(
                            sp,
                            "`bool` cannot be stored in a GPU buffer (it is not host-shareable in \
                             WGSL); use `u32` with 0 and 1",
                        );
                        return Ty::Error;
                    }
                    t
                }
                None => {
                    let msg = match last.as_str() {
                        "f64" => "`f64` is not available in WGSL's baseline (no SHADER_F64); use \
                                  `f32` (the macro generates the f64 twin `f64::` for reference)"
                            .to_string(),
                        "String" | "str" => "strings are not supported in a light model: GPU \
                                             code has no text; keep names on the CPU and give the \
                                             light a `u32` id instead"
                            .to_string(),
                        "Vec" | "Box" | "Rc" | "Arc" | "HashMap" | "VecDeque" => format!(
                            "`{last}` is a heap type and cannot go to the GPU; use a fixed \
                             array `[T; N]` (for many lights, a storage buffer: \
                             `lighting_core::buffers`)"
                        ),
                        "DVec2" | "DVec3" | "DVec4" => {
                            "f64 vectors are not available in WGSL's baseline; use Vec2/Vec3/Vec4"
                                .to_string()
                        }
                        "i8" | "i16" | "i64" | "i128" | "u8" | "u16" | "u64" | "u128" | "isize" => {
                            format!("`{last}` has no WGSL counterpart; use `i32` or `u32`")
                        }
                        "Vec2" | "Vec3" | "Vec4" => format!(
                            "`{last}` is not imported in this light model: add `use lighting_core::glam::{last};` (glob imports are not supported)"
                        ),
                        _ => format!(
                            "type `{}` is not supported in a light model; use {SUPPORTED_TYPES}",
                            ty.to_token_stream().to_string().replace(' ', "")
                        ),
                    };
                    errors.at(sp, msg);
                    Ty::Error
                }
            }
        }
        _ => {
            errors.at(
                sp,
                format!("this type is not supported in a light model; use {SUPPORTED_TYPES}"),
            );
            Ty::Error
        }
    }
}

fn lower_struct(s: &syn::ItemStruct, cx: &ModuleCx, errors: &mut Errors) -> Struct {
    check_attrs(&s.attrs, errors);
    // Kernel arguments are copied and printed in reports: every light-model
    // value is `Clone + Copy + Debug`.
    let mut derived = Vec::new();
    for a in &s.attrs {
        if a.path().is_ident("derive") {
            if let Ok(paths) = a.parse_args_with(
                syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated,
            ) {
                derived.extend(
                    paths
                        .iter()
                        .filter_map(|p| p.segments.last().map(|s| s.ident.unraw().to_string())),
                );
            }
        }
    }
    if !s.generics.params.is_empty() {
        errors.at(
            Sp::of(&s.generics),
            "generic structs are not supported in a light model (WGSL has no generics); write one struct per field type",
        );
    }
    let mut fields = Vec::new();
    let mut structs = BTreeSet::new();
    let before = errors.count();
    match &s.fields {
        syn::Fields::Named(named) => {
            for f in &named.named {
                check_attrs(&f.attrs, errors);
                let ty = if is_type_param(&f.ty, &s.generics) {
                    Ty::Error
                } else {
                    lower_type(&f.ty, cx, errors, TypeUse::Field)
                };
                collect_struct_refs(&ty, &mut structs);
                let name = f.ident.as_ref().map(|i| i.unraw().to_string()).unwrap_or_default();
                fields.push(Field {
                    wgsl_name: names::wgsl_ident(&name),
                    name,
                    ty,
                    sp: Sp::of(f),
                });
            }
            if fields.is_empty() {
                errors.at(
                    Sp::of(&s.ident),
                    "a light-model struct needs at least one field (WGSL has no empty structs)",
                );
            }
        }
        syn::Fields::Unnamed(f) => errors.at(
            Sp::of(f),
            "tuple structs are not supported in a light model; give the fields names",
        ),
        syn::Fields::Unit => errors.at(
            Sp::of(&s.ident),
            "unit structs are not supported in a light model (WGSL has no empty structs); give it a named field",
        ),
    }
    let missing: Vec<&str> = ["Clone", "Copy", "Debug"]
        .into_iter()
        .filter(|d| !derived.iter().any(|x| x == d))
        .collect();
    // A field that cannot go to the GPU has its own error; `Copy` could not be
    // derived for it anyway.
    if !missing.is_empty() && errors.count() == before {
        errors.at(
            Sp::of(&s.ident),
            format!(
                "a light-model struct must derive Clone, Copy and Debug (missing: {}); add \
                 `#[derive(Clone, Copy, Debug)]`",
                missing.join(", ")
            ),
        );
    }
    let name = s.ident.unraw().to_string();
    Struct {
        wgsl_name: names::wgsl_ident(&name),
        name,
        doc: docs(&s.attrs),
        fields,
        sp: Sp::of(&s.ident),
        structs: structs.into_iter().collect(),
    }
}

fn collect_struct_refs(ty: &Ty, out: &mut BTreeSet<usize>) {
    match ty {
        Ty::Struct(i) => {
            out.insert(*i);
        }
        Ty::Array(e, _) => collect_struct_refs(e, out),
        _ => {}
    }
}

fn check_struct_cycles(model: &Model, errors: &mut Errors) {
    fn visit(i: usize, model: &Model, stack: &mut Vec<usize>) -> bool {
        if stack.contains(&i) {
            return true;
        }
        stack.push(i);
        let cyc = model.structs[i]
            .structs
            .iter()
            .any(|&j| visit(j, model, stack));
        stack.pop();
        cyc
    }
    for (i, s) in model.structs.iter().enumerate() {
        if visit(i, model, &mut Vec::new()) {
            errors.at(
                s.sp,
                format!(
                    "struct `{}` contains itself; WGSL structs cannot be recursive",
                    s.name
                ),
            );
        }
    }
}

fn lower_const(c: &syn::ItemConst, ty: Ty, cx: &ModuleCx, errors: &mut Errors) -> Const {
    check_attrs(&c.attrs, errors);
    let mut f = FnCx::new(cx, Ty::Unit, errors, true);
    let value = f.expr(&c.expr, Some(&ty));
    let consts = f.deps_consts.iter().copied().collect();
    collect_struct_refs(&ty, &mut f.deps_structs);
    let structs = f.deps_structs.iter().copied().collect();
    let mut value = value;
    f.zonk_expr(&mut value);
    let name = c.ident.unraw().to_string();
    Const {
        wgsl_name: names::wgsl_ident(&name),
        name,
        doc: docs(&c.attrs),
        ty,
        value,
        consts,
        structs,
    }
}

fn lower_fn(
    f: &syn::ItemFn,
    index: usize,
    cx: &ModuleCx,
    errors: &mut Errors,
) -> (Function, Vec<(usize, Sp)>) {
    check_attrs(&f.attrs, errors);
    let sig = &f.sig;
    if let Some(u) = &sig.unsafety {
        errors.at(
            Sp::of(u),
            "`unsafe` is not supported in a light model; the subset is safe Rust: remove `unsafe`",
        );
    }
    if let Some(a) = &sig.asyncness {
        errors.at(
            Sp::of(a),
            "`async` functions are not supported in a light model (a shader function runs to completion); write a plain `fn`",
        );
    }
    if let Some(a) = &sig.abi {
        errors.at(
            Sp::of(a),
            "`extern` functions are not supported in a light model; write a plain `fn` with Rust's ABI",
        );
    }
    if !sig.generics.params.is_empty() {
        errors.at(
            Sp::of(&sig.generics),
            "generic functions are not supported in a light model (WGSL has no generics); \
             write one function per type",
        );
    }
    if let Some(v) = &sig.variadic {
        errors.at(
            Sp::of(v),
            "variadic functions are not supported in a light model; give every parameter a name and a type",
        );
    }
    let s = &cx.sigs[index];
    let mut fx = FnCx::new(cx, s.ret.clone(), errors, false);
    let mut params = Vec::new();
    for (arg, ty) in sig.inputs.iter().zip(&s.params) {
        if let syn::FnArg::Typed(pt) = arg {
            let (name, mutable, name_sp) = match &*pt.pat {
                syn::Pat::Ident(pi) if pi.by_ref.is_none() && pi.subpat.is_none() => (
                    pi.ident.unraw().to_string(),
                    pi.mutability.is_some(),
                    Sp::of(&pi.ident),
                ),
                syn::Pat::Wild(w) => ("_".to_string(), false, Sp::of(w)),
                other => {
                    fx.errors.at(
                        Sp::of(other),
                        "patterns are not supported in light-model parameters; use a plain name",
                    );
                    ("_".to_string(), false, Sp::of(other))
                }
            };
            let _ = name_sp;
            let param_wgsl = fx.fresh.name(&names::wgsl_ident(&name));
            let local_wgsl = if mutable {
                fx.fresh.name(&names::wgsl_ident(&name))
            } else {
                param_wgsl.clone()
            };
            let local = fx.locals.len();
            fx.locals.push(Local {
                wgsl_name: local_wgsl,
                ty: ty.clone(),
                mutable,
            });
            fx.param_locals.push(local);
            if name != "_" {
                fx.bind(&name, local);
            }
            params.push(Param {
                local,
                wgsl_name: param_wgsl,
                ty: ty.clone(),
            });
        }
    }
    let mut body = fx.block(&f.block, Some(&s.ret.clone()));
    if s.ret != Ty::Unit {
        let body_ty = block_ty(&body);
        let sp = body.tail.as_ref().map(|t| t.sp).unwrap_or(body.sp);
        fx.unify(&body_ty, &s.ret.clone(), sp);
    }
    fx.zonk_block(&mut body);
    for l in 0..fx.locals.len() {
        let mut t = fx.locals[l].ty.clone();
        fx.zonk_ty(&mut t);
        fx.locals[l].ty = t;
    }
    let mut used_structs = BTreeSet::new();
    collect_struct_refs(&s.ret, &mut used_structs);
    for l in &fx.locals {
        collect_struct_refs(&l.ty, &mut used_structs);
    }
    fx.deps_structs.extend(used_structs);
    let name = sig.ident.unraw().to_string();
    let func = Function {
        wgsl_name: names::wgsl_ident(&name),
        name,
        name_sp: Sp::of(&sig.ident),
        doc: docs(&f.attrs),
        params,
        ret: s.ret.clone(),
        locals: fx.locals,
        body,
        calls: fx.deps_fns.iter().copied().collect(),
        consts: fx.deps_consts.iter().copied().collect(),
        helpers: fx.deps_helpers.iter().copied().collect(),
        structs: fx.deps_structs.iter().copied().collect(),
        ops: fx.ops,
    };
    (func, fx.call_sites)
}

fn check_recursion(model: &Model, call_sites: &[Vec<(usize, Sp)>], errors: &mut Errors) {
    // Tarjan-free: a function is recursive when it can reach itself.
    let n = model.fns.len();
    for start in 0..n {
        for &(callee, sp) in &call_sites[start] {
            let mut seen = vec![false; n];
            let mut stack = vec![callee];
            let mut found = false;
            while let Some(f) = stack.pop() {
                if f == start {
                    found = true;
                    break;
                }
                if seen[f] {
                    continue;
                }
                seen[f] = true;
                stack.extend(call_sites[f].iter().map(|(c, _)| *c));
            }
            if found {
                errors.at(
                    sp,
                    format!(
                        "recursion is not supported in a light model (WGSL forbids it): `{}` \
                         calls back into `{}`; rewrite it as a loop",
                        model.fns[callee].name, model.fns[start].name
                    ),
                );
            }
        }
    }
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

struct FnCx<'a> {
    cx: &'a ModuleCx,
    errors: &'a mut Errors,
    locals: Vec<Local>,
    scopes: Vec<Vec<(String, usize)>>,
    int_vars: Vec<Option<Ty>>,
    ret: Ty,
    const_mode: bool,
    loops: Vec<bool>,
    fresh: Fresh,
    deps_fns: BTreeSet<usize>,
    deps_consts: BTreeSet<usize>,
    deps_helpers: BTreeSet<Helper>,
    deps_structs: BTreeSet<usize>,
    call_sites: Vec<(usize, Sp)>,
    ops: OpCounts,
    /// Depth of expressions nested inside other expressions (for hoisting).
    nesting: usize,
    /// Blocks open around the current one (the function body is 1): WGSL
    /// allows 127 nested braces in a function.
    blocks: usize,
    /// Locals declared `usize` or initialised from a `usize` expression.
    usize_locals: Vec<usize>,
    /// Locals that are `u32` by their syntax (declared so, initialised from a
    /// `u32` cast or literal, or counting over such a range): never an index.
    u32_locals: Vec<usize>,
    /// Locals that are function parameters (never `usize` in a light model).
    param_locals: Vec<usize>,
}

fn ty_name(t: &Ty, cx: &ModuleCx) -> String {
    match t {
        Ty::Unit => "()".into(),
        Ty::Never => "!".into(),
        Ty::Bool => "bool".into(),
        Ty::I32 => "i32".into(),
        Ty::U32 => "u32".into(),
        Ty::F32 => "f32".into(),
        Ty::Vec(n) => format!("Vec{n}"),
        Ty::IntVar(_) => "{integer}".into(),
        Ty::Struct(i) => cx
            .structs
            .iter()
            .find(|(_, v)| **v == *i)
            .map(|(k, _)| k.clone())
            .unwrap_or_default(),
        Ty::Array(e, n) => format!("[{}; {n}]", ty_name(e, cx)),
        Ty::Error => "{error}".into(),
    }
}

impl<'a> FnCx<'a> {
    fn new(cx: &'a ModuleCx, ret: Ty, errors: &'a mut Errors, const_mode: bool) -> FnCx<'a> {
        let mut fresh = Fresh::with_taken(&cx.module_names);
        fresh.reserve("unused");
        FnCx {
            cx,
            errors,
            locals: Vec::new(),
            scopes: vec![Vec::new()],
            int_vars: Vec::new(),
            ret,
            const_mode,
            loops: Vec::new(),
            fresh,
            deps_fns: BTreeSet::new(),
            deps_consts: BTreeSet::new(),
            deps_helpers: BTreeSet::new(),
            deps_structs: BTreeSet::new(),
            call_sites: Vec::new(),
            ops: OpCounts::default(),
            nesting: 0,
            blocks: 0,
            usize_locals: Vec::new(),
            u32_locals: Vec::new(),
            param_locals: Vec::new(),
        }
    }

    /// Rust indexes arrays with `usize`; a light model's parameters are never
    /// `usize`, so indexing with one (or with an `i32` value) is a Rust type
    /// error: say so here, once, instead of leaving rustc to report it for
    /// the function and each of its twins.
    fn check_usize_index(&mut self, index: &Expr) {
        // An untyped integer used as an index is a `usize`, as Rust infers.
        if let Ty::IntVar(_) = self.resolve(&index.ty) {
            self.unify(&index.ty.clone(), &Ty::U32, index.sp);
        }
        let ty = self.resolve(&index.ty);
        let bad = match &index.kind {
            ExprKind::Local(l) => {
                (self.param_locals.contains(l) || self.u32_locals.contains(l)) && ty != Ty::Error
            }
            _ => false,
        } || ty == Ty::I32;
        if bad {
            let n = self.tyname(&index.ty.clone());
            self.errors.at(
                index.sp,
                format!(
                    "Rust indexes arrays with `usize`, and this index is `{n}`; write `[i as usize]`"
                ),
            );
        }
    }

    fn bind(&mut self, name: &str, local: usize) {
        if let Some(s) = self.scopes.last_mut() {
            s.push((name.to_string(), local));
        }
    }

    fn lookup(&self, name: &str) -> Option<usize> {
        for scope in self.scopes.iter().rev() {
            for (n, l) in scope.iter().rev() {
                if n == name {
                    return Some(*l);
                }
            }
        }
        None
    }

    fn err(&mut self, sp: Sp, msg: impl std::fmt::Display) -> Expr {
        self.errors.at(sp, msg);
        Expr {
            kind: ExprKind::Lit(Lit::Bool(false)),
            ty: Ty::Error,
            sp,
        }
    }

    fn tyname(&self, t: &Ty) -> String {
        ty_name(&self.resolve(t), self.cx)
    }

    fn resolve(&self, t: &Ty) -> Ty {
        match t {
            Ty::IntVar(k) => match &self.int_vars[*k] {
                Some(inner) => self.resolve(inner),
                None => Ty::IntVar(*k),
            },
            Ty::Array(e, n) => Ty::Array(Box::new(self.resolve(e)), *n),
            other => other.clone(),
        }
    }

    fn new_int_var(&mut self) -> Ty {
        self.int_vars.push(None);
        Ty::IntVar(self.int_vars.len() - 1)
    }

    /// Unifies two types; reports a mismatch at `sp`. Returns the joined type.
    fn unify(&mut self, a: &Ty, b: &Ty, sp: Sp) -> Ty {
        let a = self.resolve(a);
        let b = self.resolve(b);
        match (&a, &b) {
            (Ty::Error, _) | (_, Ty::Error) => Ty::Error,
            (Ty::Never, t) | (t, Ty::Never) => t.clone(),
            (Ty::IntVar(i), Ty::IntVar(j)) => {
                if i != j {
                    self.int_vars[*i] = Some(Ty::IntVar(*j));
                }
                b
            }
            (Ty::IntVar(i), t @ (Ty::I32 | Ty::U32)) | (t @ (Ty::I32 | Ty::U32), Ty::IntVar(i)) => {
                self.int_vars[*i] = Some(t.clone());
                t.clone()
            }
            _ if a == b => a,
            _ => {
                let hint = match (&a, &b) {
                    (Ty::IntVar(_), Ty::F32) | (Ty::F32, Ty::IntVar(_)) => {
                        "; write the integer literal as a float (`2.0`, not `2`)"
                    }
                    _ => "",
                };
                let (an, bn) = (self.tyname(&a), self.tyname(&b));
                self.errors.at(
                    sp,
                    format!("mismatched types: expected `{bn}`, found `{an}`{hint}"),
                );
                Ty::Error
            }
        }
    }

    fn expect(&mut self, e: &Expr, expected: Option<&Ty>) {
        if let Some(t) = expected {
            let t = t.clone();
            self.unify(&e.ty.clone(), &t, e.sp);
        }
    }

    // ---- blocks and statements ----

    fn block(&mut self, b: &syn::Block, expected: Option<&Ty>) -> Block {
        self.scopes.push(Vec::new());
        let sp = Sp::of(b);
        self.blocks += 1;
        if self.blocks == MAX_BLOCK_NESTING + 1 {
            self.errors.at(
                sp,
                format!(
                    "this block is nested {} deep; WGSL allows {MAX_BLOCK_NESTING} nested blocks in a \
                     function (its body included): move the inner part into a function of the module",
                    self.blocks
                ),
            );
        }
        let mut stmts = Vec::new();
        let mut tail = None;
        let n = b.stmts.len();
        for (i, s) in b.stmts.iter().enumerate() {
            match s {
                syn::Stmt::Local(l) => {
                    if let Some(st) = self.local(l) {
                        stmts.push(st);
                    }
                }
                syn::Stmt::Item(it) => {
                    self.errors.at(
                        Sp::of(it),
                        "items inside a function body are not supported in a light model; move \
                         them to module level",
                    );
                }
                syn::Stmt::Macro(m) => {
                    self.errors.at(Sp::of(m), macro_msg(&m.mac));
                }
                syn::Stmt::Expr(e, semi) => {
                    if semi.is_none() && i + 1 == n {
                        let e = self.expr(e, expected);
                        tail = Some(e);
                    } else {
                        let e = self.expr(e, None);
                        if semi.is_none()
                            && !matches!(self.resolve(&e.ty), Ty::Unit | Ty::Never | Ty::Error)
                        {
                            let t = self.tyname(&e.ty);
                            self.errors
                                .at(e.sp, format!("expected `()`, found `{t}`; add a `;`"));
                        }
                        stmts.push(Stmt::Expr(e));
                    }
                }
            }
        }
        self.scopes.pop();
        self.blocks -= 1;
        Block { stmts, tail, sp }
    }

    fn local(&mut self, l: &syn::Local) -> Option<Stmt> {
        let sp = Sp::of(l);
        let (pat, ty) = match &l.pat {
            syn::Pat::Type(pt) => (&*pt.pat, Some(&*pt.ty)),
            p => (p, None),
        };
        let (name, mutable) = match pat {
            syn::Pat::Ident(pi) if pi.by_ref.is_none() && pi.subpat.is_none() => {
                (pi.ident.unraw().to_string(), pi.mutability.is_some())
            }
            syn::Pat::Wild(_) => ("_".to_string(), false),
            other => {
                self.errors.at(
                    Sp::of(other),
                    "patterns are not supported in a light model; bind one plain name per `let`",
                );
                // Still check the value, and bind the names so later uses do
                // not add "cannot find" errors.
                if let Some(init) = &l.init {
                    let _ = self.expr(&init.expr, None);
                }
                let mut names = Vec::new();
                pattern_idents(other, &mut names);
                for n in names {
                    let local = self.locals.len();
                    self.locals.push(Local {
                        wgsl_name: n.clone(),
                        ty: Ty::Error,
                        mutable: true,
                    });
                    self.bind(&n, local);
                }
                return None;
            }
        };
        let declared = ty.map(|t| lower_type(t, self.cx, self.errors, TypeUse::Value));
        let init = match &l.init {
            Some(init) => {
                if let Some((_, d)) = &init.diverge {
                    self.errors.at(
                        Sp::of(d),
                        "`let ... else` is not supported in a light model; use `if`",
                    );
                }
                let e = self.expr(&init.expr, declared.as_ref());
                Some(e)
            }
            None => None,
        };
        let ty = match (&declared, &init) {
            (Some(t), _) => t.clone(),
            (None, Some(e)) => {
                if self.resolve(&e.ty) == Ty::Unit {
                    self.errors
                        .at(sp, "a `let` of type `()` has no WGSL counterpart");
                }
                e.ty.clone()
            }
            (None, None) => {
                self.errors
                    .at(sp, "a `let` without a value needs a type: `let x: f32;`");
                Ty::Error
            }
        };
        let wgsl_name = self.fresh.name(&names::wgsl_ident(&name));
        let local = self.locals.len();
        let is_usize_local =
            ty_annot_is_usize(l) || l.init.as_ref().is_some_and(|i| self.is_usize_expr(&i.expr));
        if is_usize_local {
            self.usize_locals.push(local);
        }
        let is_u32_local = matches!(&l.pat, syn::Pat::Type(pt) if matches!(&*pt.ty, syn::Type::Path(p) if p.path.is_ident("u32")))
            || l.init.as_ref().is_some_and(|i| self.is_u32_expr(&i.expr));
        if is_u32_local {
            self.u32_locals.push(local);
        }
        self.locals.push(Local {
            wgsl_name,
            ty,
            mutable: mutable || init.is_none(),
        });
        if name != "_" {
            self.bind(&name, local);
        }
        Some(Stmt::Let { local, init, sp })
    }

    // ---- expressions ----

    fn expr(&mut self, e: &syn::Expr, expected: Option<&Ty>) -> Expr {
        let out = self.expr_inner(e, expected);
        self.expect(&out, expected);
        out
    }

    /// An operand of a larger expression.
    fn operand(&mut self, e: &syn::Expr, expected: Option<&Ty>) -> Expr {
        self.nesting += 1;
        let out = self.expr(e, expected);
        self.nesting -= 1;
        out
    }

    fn expr_inner(&mut self, e: &syn::Expr, expected: Option<&Ty>) -> Expr {
        let sp = Sp::of(e);
        let mk = |kind, ty| Expr { kind, ty, sp };
        match e {
            syn::Expr::Paren(p) => self.expr_inner(&p.expr, expected),
            syn::Expr::Group(g) => self.expr_inner(&g.expr, expected),
            syn::Expr::Lit(l) => self.lit(&l.lit, sp, expected),
            syn::Expr::Path(p) => self.path_expr(p, sp),
            syn::Expr::Unary(u) => {
                let operand = self.operand(&u.expr, expected);
                let t = self.resolve(&operand.ty);
                match u.op {
                    syn::UnOp::Neg(_) => match t {
                        Ty::F32 | Ty::Vec(_) | Ty::I32 | Ty::IntVar(_) | Ty::Error => {
                            self.ops.arith += 0;
                            mk(ExprKind::Unary(UnOp::Neg, Box::new(operand)), t)
                        }
                        _ => {
                            let n = self.tyname(&t);
                            self.err(sp, format!("cannot negate a value of type `{n}`"))
                        }
                    },
                    syn::UnOp::Not(_) => match t {
                        Ty::Bool => mk(ExprKind::Unary(UnOp::Not, Box::new(operand)), t),
                        Ty::I32 | Ty::U32 | Ty::IntVar(_) => {
                            mk(ExprKind::Unary(UnOp::BitNot, Box::new(operand)), t)
                        }
                        Ty::Error => operand,
                        _ => {
                            let n = self.tyname(&t);
                            self.err(sp, format!("cannot apply `!` to a value of type `{n}`"))
                        }
                    },
                    syn::UnOp::Deref(_) => self.err(
                        sp,
                        "dereferencing is not supported in a light model (there are no references)",
                    ),
                    _ => self.err(sp, "this unary operator is not supported in a light model; supported: `-` and `!`"),
                }
            }
            syn::Expr::Binary(b) => self.binary(b, sp),
            syn::Expr::Assign(a) => {
                let place = self.place(&a.left);
                let value = self.operand(&a.right, Some(&place.ty.clone()));
                mk(
                    ExprKind::Assign(Box::new(place), None, Box::new(value)),
                    Ty::Unit,
                )
            }
            syn::Expr::Call(c) => self.call(c, sp),
            syn::Expr::MethodCall(m) => self.method_call(m, sp),
            syn::Expr::Field(f) => {
                let base = self.operand(&f.base, None);
                self.field(base, &f.member, sp)
            }
            syn::Expr::Index(ix) => {
                let base = self.operand(&ix.expr, None);
                let index = self.operand(&ix.index, None);
                let it = self.resolve(&index.ty);
                if !matches!(it, Ty::I32 | Ty::U32 | Ty::IntVar(_) | Ty::Error) {
                    let n = self.tyname(&it);
                    return self.err(index.sp, format!("an array index must be an integer, found `{n}`"));
                }
                self.check_usize_index(&index);
                match self.resolve(&base.ty) {
                    Ty::Array(elem, _) => {
                        let elem = *elem;
                        mk(ExprKind::Index(Box::new(base), Box::new(index)), elem)
                    }
                    Ty::Error => base,
                    other => {
                        let n = self.tyname(&other);
                        self.err(
                            sp,
                            format!(
                                "only arrays can be indexed in a light model, not `{n}`; use `.x`, `.y`, `.z`, `.w` for vector lanes"
                            ),
                        )
                    }
                }
            }
            syn::Expr::Cast(c) => {
                let target = lower_type(&c.ty, self.cx, self.errors, TypeUse::Value);
                let target = if is_usize(&c.ty) { Ty::U32 } else { target };
                let value = self.operand(&c.expr, None);
                let from = self.resolve(&value.ty);
                let ok = matches!(
                    (&from, &target),
                    (Ty::F32 | Ty::I32 | Ty::U32 | Ty::IntVar(_), Ty::F32 | Ty::I32 | Ty::U32)
                        | (Ty::Bool, Ty::I32 | Ty::U32)
                        | (Ty::Error, _)
                        | (_, Ty::Error)
                );
                // `usize` is 64 bits on the CPU and 32 on the GPU: they agree
                // on values below 2^32, which a `u32` (or a literal) always
                // is, while a negative i32 or a large f32 gives 2^64-sized
                // values on the CPU only.
                if is_usize(&c.ty) && matches!(from, Ty::I32 | Ty::F32) {
                    let a = self.tyname(&from);
                    return self.err(sp, format!("`{a} as usize` has different values on the CPU (64-bit usize) and the GPU (32-bit); cast a `u32` instead (`x as u32 as usize` keeps the GPU's value on both)"));
                }
                if !ok {
                    let (a, b) = (self.tyname(&from), self.tyname(&target));
                    return self.err(sp, format!("cannot cast `{a}` to `{b}` in a light model; `as` converts between f32, i32, u32 (and bool to an integer)"));
                }
                // `i as f32` with `i` still untyped: like Rust, wait; a later
                // use may make it `usize` (an index), else it defaults to
                // `i32` when the function is finished.
                if from == Ty::F32 && target == Ty::I32 {
                    self.deps_helpers.insert(Helper::F32ToI32);
                }
                if from == Ty::F32 && target == Ty::U32 {
                    self.deps_helpers.insert(Helper::F32ToU32);
                }
                mk(ExprKind::Cast(Box::new(value), target.clone()), target)
            }
            syn::Expr::If(i) => self.if_expr(i, sp, expected),
            syn::Expr::Block(b) => {
                if let Some(l) = &b.label {
                    return self.err(Sp::of(l), "labels are not supported in a light model; WGSL has none: use a `bool` flag, or move the inner loop into a function and `return`");
                }
                self.check_hoistable(sp, &b.block);
                let block = self.block(&b.block, expected);
                let ty = block_ty(&block);
                mk(ExprKind::Block(Box::new(block)), ty)
            }
            syn::Expr::ForLoop(f) => self.for_loop(f, sp),
            syn::Expr::While(w) => {
                if let Some(l) = &w.label {
                    return self.err(Sp::of(l), "loop labels are not supported in a light model; WGSL has none: use a `bool` flag, or move the inner loop into a function and `return`");
                }
                if self.const_mode {
                    return self.err(sp, "loops are not allowed in a constant");
                }
                let cond = self.operand(&w.cond, Some(&Ty::Bool));
                self.loops.push(false);
                let body = self.block(&w.body, Some(&Ty::Unit));
                self.loops.pop();
                mk(ExprKind::Loop(Box::new(Loop::While { cond, body })), Ty::Unit)
            }
            syn::Expr::Loop(l) => {
                if let Some(l) = &l.label {
                    return self.err(Sp::of(l), "loop labels are not supported in a light model; WGSL has none: use a `bool` flag, or move the inner loop into a function and `return`");
                }
                self.loops.push(false);
                let body = self.block(&l.body, Some(&Ty::Unit));
                let has_break = self.loops.pop().unwrap_or(false);
                let valued = body_breaks_with_value(&l.body);
                let ty = if valued {
                    Ty::Error
                } else if has_break {
                    Ty::Unit
                } else {
                    Ty::Never
                };
                mk(ExprKind::Loop(Box::new(Loop::Forever { body })), ty)
            }
            syn::Expr::Break(b) => {
                if b.label.is_some() || b.expr.is_some() {
                    // The loop still ends here: it gets type `()`, and its
                    // value is an error already reported (no follow-up error
                    // about a loop that never ends).
                    if let Some(flag) = self.loops.last_mut() {
                        *flag = true;
                    }
                    return self.err(sp, "`break` with a label or a value is not supported in a light model; assign the value to a `let mut` declared before the loop, then `break`");
                }
                match self.loops.last_mut() {
                    Some(flag) => {
                        *flag = true;
                        mk(ExprKind::Break, Ty::Never)
                    }
                    None => self.err(sp, "`break` outside of a loop"),
                }
            }
            syn::Expr::Continue(c) => {
                if c.label.is_some() {
                    return self.err(sp, "`continue` with a label is not supported in a light model");
                }
                if self.loops.is_empty() {
                    return self.err(sp, "`continue` outside of a loop");
                }
                mk(ExprKind::Continue, Ty::Never)
            }
            syn::Expr::Return(r) => {
                let ret = self.ret.clone();
                let value = r.expr.as_ref().map(|v| self.operand(v, Some(&ret)));
                if value.is_none() && ret != Ty::Unit {
                    let n = self.tyname(&ret);
                    self.errors.at(sp, format!("this function returns `{n}`; write `return value;`"));
                }
                mk(ExprKind::Return(value.map(Box::new)), Ty::Never)
            }
            syn::Expr::Struct(s) => self.struct_lit(s, sp),
            syn::Expr::Array(a) => {
                let mut elems: Vec<Expr> = Vec::new();
                let mut elem_ty: Option<Ty> = match expected.map(|t| self.resolve(t)) {
                    Some(Ty::Array(e, _)) => Some(*e),
                    _ => None,
                };
                for el in &a.elems {
                    let v = self.operand(el, elem_ty.as_ref());
                    if elem_ty.is_none() {
                        elem_ty = Some(v.ty.clone());
                    }
                    elems.push(v);
                }
                if elems.is_empty() {
                    return self.err(sp, "empty arrays are not supported in a light model");
                }
                let ty = Ty::Array(Box::new(elem_ty.unwrap_or(Ty::Error)), elems.len() as u32);
                mk(ExprKind::Construct(ty.clone(), elems), ty)
            }
            syn::Expr::Repeat(r) => {
                let n = array_len(&r.len, self.cx);
                let Some(n) = n.filter(|n| *n > 0 && *n <= MAX_ARRAY_LEN) else {
                    return self.err(Sp::of(&r.len), format!("the length of `[x; N]` must be an integer literal or a `usize` module `const` with a literal value, from 1 to {MAX_ARRAY_LEN}"));
                };
                let elem_ty = match expected.map(|t| self.resolve(t)) {
                    Some(Ty::Array(e, _)) => Some(*e),
                    _ => None,
                };
                let v = self.operand(&r.expr, elem_ty.as_ref());
                let ty = Ty::Array(Box::new(v.ty.clone()), n);
                mk(ExprKind::Construct(ty.clone(), vec![v; n as usize]), ty)
            }
            syn::Expr::Closure(_) => self.err(
                sp,
                "closures are not supported in a light model; write a `fn` item in the module",
            ),
            syn::Expr::Reference(_) => self.err(
                sp,
                "references are not supported in a light model; pass the value (every light-model type is `Copy`)",
            ),
            syn::Expr::Macro(m) => self.err(sp, macro_msg(&m.mac)),
            syn::Expr::Tuple(t) if t.elems.is_empty() => mk(ExprKind::Block(Box::new(Block { stmts: vec![], tail: None, sp })), Ty::Unit),
            syn::Expr::Tuple(_) => self.err(sp, "tuples are not supported in a light model; use a struct of this module"),
            syn::Expr::Match(_) => self.err(sp, "`match` is not supported in a light model; use `if` / `else if`"),
            syn::Expr::Range(_) => self.err(sp, "ranges are supported only as `for i in a..b`"),
            syn::Expr::Try(_) => self.err(sp, "`?` is not supported in a light model (there are no `Result`s on the GPU)"),
            syn::Expr::Unsafe(_) => self.err(sp, "`unsafe` is not supported in a light model; the subset is safe Rust: remove the `unsafe` block"),
            syn::Expr::Let(_) => self.err(sp, "`if let` / `while let` are not supported in a light model; compare with `==`"),
            syn::Expr::Async(_) | syn::Expr::Await(_) => self.err(sp, "`async` / `.await` are not supported in a light model; a shader function runs to completion"),
            syn::Expr::Const(_) => self.err(sp, "`const` blocks are not supported in a light model; use a module `const`"),
            _ => self.err(sp, "this expression is not supported in a light model; see SEMANTICS.md in lighting-core for the subset (operators, calls, glam constructors and methods, `if`, loops, blocks, struct literals, fields, indexing)"),
        }
    }

    /// A value-producing `if` or block inside a larger expression is hoisted
    /// in front of that expression's statement. That keeps Rust's order of
    /// evaluation only if it assigns nothing, so anything else is rejected.
    fn check_hoistable(&mut self, sp: Sp, block: &syn::Block) {
        if self.nesting == 0 {
            return;
        }
        let mut finder = AssignFinder(false);
        syn::visit::Visit::visit_block(&mut finder, block);
        if finder.0 {
            self.errors.at(
                sp,
                "a block that assigns to variables cannot be used inside a larger expression in a \
                 light model; compute it in a `let` first",
            );
        }
    }

    fn lit(&mut self, lit: &syn::Lit, sp: Sp, expected: Option<&Ty>) -> Expr {
        let mk = |kind, ty| Expr { kind, ty, sp };
        match lit {
            syn::Lit::Float(f) => match f.suffix() {
                "" | "f32" => match f.base10_parse::<f32>() {
                    Ok(v) if v.is_finite() => mk(ExprKind::Lit(Lit::Float(v)), Ty::F32),
                    _ => self.err(sp, "this float literal does not fit in f32"),
                },
                "f64" => self.err(
                    sp,
                    "`f64` is not available in WGSL's baseline; write the literal without suffix or with `f32`",
                ),
                s => self.err(sp, format!("unknown literal suffix `{s}`")),
            },
            syn::Lit::Int(i) => {
                let value = match i.base10_parse::<i128>() {
                    Ok(v) => v,
                    Err(_) => return self.err(sp, "this integer literal is too large"),
                };
                let ty = match i.suffix() {
                    "" => match expected.map(|t| self.resolve(t)) {
                        Some(Ty::F32) => {
                            return self.err(
                                sp,
                                format!("expected `f32`, found an integer; write `{value}.0`"),
                            )
                        }
                        Some(t @ (Ty::I32 | Ty::U32 | Ty::IntVar(_))) => t,
                        _ => self.new_int_var(),
                    },
                    "i32" => Ty::I32,
                    "u32" | "usize" => Ty::U32,
                    "f32" => return mk(ExprKind::Lit(Lit::Float(value as f32)), Ty::F32),
                    s => return self.err(sp, format!("`{s}` has no WGSL counterpart; use `i32` or `u32`")),
                };
                if value > u32::MAX as i128 {
                    return self.err(sp, "this integer literal does not fit in 32 bits");
                }
                mk(ExprKind::Lit(Lit::Int(value)), ty)
            }
            syn::Lit::Bool(b) => mk(ExprKind::Lit(Lit::Bool(b.value)), Ty::Bool),
            syn::Lit::Str(_) | syn::Lit::ByteStr(_) | syn::Lit::CStr(_) => {
                self.err(sp, "strings are not supported in a light model: GPU code has no text; use numbers (a `u32` id, an enum-like `const`)")
            }
            syn::Lit::Char(_) | syn::Lit::Byte(_) => {
                self.err(sp, "characters are not supported in a light model; use `u32`")
            }
            _ => self.err(sp, "this literal is not supported in a light model; use a float, integer or `bool` literal"),
        }
    }

    fn float(&self, v: f32, sp: Sp) -> Expr {
        Expr {
            kind: ExprKind::Lit(Lit::Float(v)),
            ty: Ty::F32,
            sp,
        }
    }

    fn path_expr(&mut self, p: &syn::ExprPath, sp: Sp) -> Expr {
        if p.qself.is_some() {
            return self.err(sp, "qualified paths (`<T as Trait>::...`) are not supported in a light model; call the method on the value, e.g. `x.sqrt()`");
        }
        let segs: Vec<String> = p
            .path
            .segments
            .iter()
            .map(|s| s.ident.unraw().to_string())
            .collect();
        if segs.len() == 1 {
            let name = &segs[0];
            if let Some(l) = self.lookup(name) {
                if self.const_mode {
                    return self.err(sp, "a constant cannot use local variables");
                }
                return Expr {
                    kind: ExprKind::Local(l),
                    ty: self.locals[l].ty.clone(),
                    sp,
                };
            }
            if let Some(&c) = self.cx.consts.get(name) {
                self.deps_consts.insert(c);
                return Expr {
                    kind: ExprKind::Const(c),
                    ty: self.cx.const_tys[c].clone(),
                    sp,
                };
            }
            if let Some(&v) = self.cx.std_consts.get(name) {
                return self.float(v, sp);
            }
            if self.cx.fns.contains_key(name) {
                return self.err(sp, "functions are not values in a light model; call it");
            }
            return self.err(sp, format!("cannot find `{name}` in this light model"));
        }
        let last = segs.last().cloned().unwrap_or_default();
        let owner = segs[segs.len() - 2].clone();
        // `std::f32::consts::PI`, `f32::consts::PI`, `core::f32::consts::PI`
        if owner == "consts" && segs.len() >= 3 && segs[segs.len() - 3] == "f32" {
            return match f32_const(&last) {
                Some(v) => self.float(v, sp),
                None => self.err(sp, format!("`f32::consts::{last}` is not a known constant")),
            };
        }
        if let Some(n) = self.vec_owner(&segs[..segs.len() - 1]) {
            return self.vec_const(n, &last, sp);
        }
        match (owner.as_str(), last.as_str()) {
            ("f32", "MAX") => return self.float(f32::MAX, sp),
            ("f32", "MIN") => return self.float(f32::MIN, sp),
            ("f32", "EPSILON") => return self.float(f32::EPSILON, sp),
            ("f32", "MIN_POSITIVE") => return self.float(f32::MIN_POSITIVE, sp),
            ("f32", "INFINITY" | "NEG_INFINITY" | "NAN") => {
                return self.err(sp, format!("`f32::{last}` cannot be written in WGSL, which assumes finite math; use `f32::MAX`"))
            }
            ("i32", "MAX") => return Expr { kind: ExprKind::Lit(Lit::Int(i32::MAX as i128)), ty: Ty::I32, sp },
            ("i32", "MIN") => return Expr { kind: ExprKind::Lit(Lit::Int(i32::MIN as i128)), ty: Ty::I32, sp },
            ("u32", "MAX") => return Expr { kind: ExprKind::Lit(Lit::Int(u32::MAX as i128)), ty: Ty::U32, sp },
            ("u32", "MIN") => return Expr { kind: ExprKind::Lit(Lit::Int(0)), ty: Ty::U32, sp },
            ("self", name) => {
                if let Some(&c) = self.cx.consts.get(name) {
                    self.deps_consts.insert(c);
                    return Expr { kind: ExprKind::Const(c), ty: self.cx.const_tys[c].clone(), sp };
                }
            }
            _ => {}
        }
        self.err(
            sp,
            format!(
                "`{}` is not supported in a light model; paths may name this module's items, \
                 `VecN::` constants, `f32::consts::` and `f32::MAX`/`MIN`/`EPSILON`/`MIN_POSITIVE`",
                segs.join("::")
            ),
        )
    }

    /// `Vec3` (imported) or `glam::Vec3` / `lighting_core::glam::Vec3` as a path prefix.
    fn vec_owner(&self, segs: &[String]) -> Option<u8> {
        let last = segs.last()?;
        if segs.len() == 1 {
            if let Some(Glam::VecType(n)) = self.cx.glam.get(last) {
                return Some(*n);
            }
            return None;
        }
        if segs.iter().any(|s| s == "glam") {
            return match last.as_str() {
                "Vec2" => Some(2),
                "Vec3" => Some(3),
                "Vec4" => Some(4),
                _ => None,
            };
        }
        None
    }

    fn vec_const(&mut self, n: u8, name: &str, sp: Sp) -> Expr {
        let lanes: Option<Vec<f32>> = match name {
            "ZERO" => Some(vec![0.0; n as usize]),
            "ONE" => Some(vec![1.0; n as usize]),
            "NEG_ONE" => Some(vec![-1.0; n as usize]),
            "MAX" => Some(vec![f32::MAX; n as usize]),
            "MIN" => Some(vec![f32::MIN; n as usize]),
            _ => {
                let (neg, axis) = match name.strip_prefix("NEG_") {
                    Some(a) => (true, a),
                    None => (false, name),
                };
                let idx = match axis {
                    "X" => Some(0),
                    "Y" => Some(1),
                    "Z" if n >= 3 => Some(2),
                    "W" if n >= 4 => Some(3),
                    _ => None,
                };
                idx.map(|i| {
                    let mut v = vec![0.0f32; n as usize];
                    v[i] = if neg { -1.0 } else { 1.0 };
                    v
                })
            }
        };
        match lanes {
            Some(l) => {
                let args = l.into_iter().map(|v| self.float(v, sp)).collect();
                Expr { kind: ExprKind::Construct(Ty::Vec(n), args), ty: Ty::Vec(n), sp }
            }
            None => self.err(
                sp,
                format!("`Vec{n}::{name}` is not supported in a light model; use ZERO, ONE, NEG_ONE, MIN, MAX, X, Y, Z, W or NEG_X..."),
            ),
        }
    }

    fn binary(&mut self, b: &syn::ExprBinary, sp: Sp) -> Expr {
        use syn::BinOp as B;
        let (op, assign) = match b.op {
            B::Add(_) => (BinOp::Add, false),
            B::Sub(_) => (BinOp::Sub, false),
            B::Mul(_) => (BinOp::Mul, false),
            B::Div(_) => (BinOp::Div, false),
            B::Rem(_) => (BinOp::Rem, false),
            B::And(_) => (BinOp::And, false),
            B::Or(_) => (BinOp::Or, false),
            B::BitAnd(_) => (BinOp::BitAnd, false),
            B::BitOr(_) => (BinOp::BitOr, false),
            B::BitXor(_) => (BinOp::BitXor, false),
            B::Eq(_) => (BinOp::Eq, false),
            B::Ne(_) => (BinOp::Ne, false),
            B::Lt(_) => (BinOp::Lt, false),
            B::Le(_) => (BinOp::Le, false),
            B::Gt(_) => (BinOp::Gt, false),
            B::Ge(_) => (BinOp::Ge, false),
            B::AddAssign(_) => (BinOp::Add, true),
            B::SubAssign(_) => (BinOp::Sub, true),
            B::MulAssign(_) => (BinOp::Mul, true),
            B::DivAssign(_) => (BinOp::Div, true),
            B::RemAssign(_) => (BinOp::Rem, true),
            B::BitAndAssign(_) => (BinOp::BitAnd, true),
            B::BitOrAssign(_) => (BinOp::BitOr, true),
            B::BitXorAssign(_) => (BinOp::BitXor, true),
            B::Shl(_) | B::Shr(_) | B::ShlAssign(_) | B::ShrAssign(_) => {
                return self.err(
                    Sp::of(&b.op),
                    "shifts are not supported in a light model (Rust and WGSL disagree on \
                     out-of-range shift amounts); multiply or divide by a power of two",
                )
            }
            _ => {
                return self.err(
                    Sp::of(&b.op),
                    "this operator is not supported in a light model",
                )
            }
        };
        // `usize` is 64 bits on the CPU and 32 on the GPU. A product is what
        // takes values of `u32` range past 2^32 (`a as usize * 1000000`),
        // where the two disagree; `/`, `%` and bit operations cannot
        // enlarge them, and sums of indices stay far below.
        if op == BinOp::Mul && (self.is_usize_expr(&b.left) || self.is_usize_expr(&b.right)) {
            return self.err(
                Sp::of(&b.op),
                "`*` on `usize` can exceed 2^32, where the CPU's 64-bit usize and the GPU's \
                 32-bit one disagree; multiply in `u32` and convert the result with `as usize`",
            );
        }
        if assign {
            let place = self.place(&b.left);
            let rhs = self.operand(&b.right, None);
            let pt = place.ty.clone();
            let result = self.binary_ty(op, &pt, &rhs.ty.clone(), sp);
            self.unify(&result, &pt, sp);
            if op == BinOp::Rem && self.resolve(&result) == Ty::F32 {
                // `x %= y` as `x = rs_rem(x, y)`: places have no side effects.
                self.deps_helpers.insert(Helper::Rem);
                let value = Expr {
                    kind: ExprKind::Helper(Helper::Rem, vec![place.clone(), rhs]),
                    ty: Ty::F32,
                    sp,
                };
                return Expr {
                    kind: ExprKind::Assign(Box::new(place), None, Box::new(value)),
                    ty: Ty::Unit,
                    sp,
                };
            }
            return Expr {
                kind: ExprKind::Assign(Box::new(place), Some(op), Box::new(rhs)),
                ty: Ty::Unit,
                sp,
            };
        }
        let lhs = self.operand(&b.left, None);
        let rhs = self.operand(&b.right, None);
        let ty = self.binary_ty(op, &lhs.ty.clone(), &rhs.ty.clone(), sp);
        if op == BinOp::Rem && self.resolve(&ty) == Ty::F32 {
            self.deps_helpers.insert(Helper::Rem);
            return Expr {
                kind: ExprKind::Helper(Helper::Rem, vec![lhs, rhs]),
                ty,
                sp,
            };
        }
        Expr {
            kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)),
            ty,
            sp,
        }
    }

    /// Whether `e` is a `u32` by its syntax: a cast to `u32`, a `u32`
    /// literal, or a local known to be one.
    fn is_u32_expr(&self, e: &syn::Expr) -> bool {
        match e {
            syn::Expr::Cast(c) => matches!(&*c.ty, syn::Type::Path(p) if p.path.is_ident("u32")),
            syn::Expr::Paren(p) => self.is_u32_expr(&p.expr),
            syn::Expr::Group(g) => self.is_u32_expr(&g.expr),
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.suffix() == "u32",
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
                let name = p.path.segments[0].ident.unraw().to_string();
                self.lookup(&name)
                    .is_some_and(|l| self.u32_locals.contains(&l))
            }
            _ => false,
        }
    }

    /// Whether `e` is a `usize` by its syntax: a cast to `usize`, a
    /// `usize` literal, a local declared or initialised as one, or a sum or
    /// difference of such.
    fn is_usize_expr(&self, e: &syn::Expr) -> bool {
        match e {
            syn::Expr::Cast(c) => is_usize(&c.ty),
            syn::Expr::Paren(p) => self.is_usize_expr(&p.expr),
            syn::Expr::Group(g) => self.is_usize_expr(&g.expr),
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.suffix() == "usize",
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
                let name = p.path.segments[0].ident.unraw().to_string();
                self.lookup(&name)
                    .is_some_and(|l| self.usize_locals.contains(&l))
            }
            syn::Expr::Binary(b) if matches!(b.op, syn::BinOp::Add(_) | syn::BinOp::Sub(_)) => {
                self.is_usize_expr(&b.left) || self.is_usize_expr(&b.right)
            }
            _ => false,
        }
    }

    fn binary_ty(&mut self, op: BinOp, l: &Ty, r: &Ty, sp: Sp) -> Ty {
        let (l, r) = (self.resolve(l), self.resolve(r));
        if matches!(l, Ty::Error) || matches!(r, Ty::Error) {
            return Ty::Error;
        }
        let mismatch = |s: &mut Self| {
            let (a, b) = (s.tyname(&l), s.tyname(&r));
            let hint = if (l == Ty::F32 && r.is_int()) || (r == Ty::F32 && l.is_int()) {
                "; Rust does not mix integers and floats: write float literals as `2.0`, or convert with `as f32`"
            } else {
                ""
            };
            s.errors.at(
                sp,
                format!(
                    "operator `{}` is not defined for `{a}` and `{b}` in a light model{hint}",
                    op.wgsl()
                ),
            );
            Ty::Error
        };
        match op {
            BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Rem => {
                if op == BinOp::Div {
                    if l.is_float_like() || r.is_float_like() {
                        self.ops.div += 1;
                    }
                } else {
                    self.ops.arith += 1;
                }
                match (&l, &r) {
                    (Ty::Vec(a), Ty::Vec(b)) if a == b => l.clone(),
                    (Ty::Vec(_), Ty::F32) => l.clone(),
                    (Ty::F32, Ty::Vec(_)) => r.clone(),
                    (Ty::F32, Ty::F32) => Ty::F32,
                    (a, b) if a.is_int() && b.is_int() => self.unify(a, b, sp),
                    _ => mismatch(self),
                }
            }
            BinOp::And | BinOp::Or => match (&l, &r) {
                (Ty::Bool, Ty::Bool) => Ty::Bool,
                _ => mismatch(self),
            },
            BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor => match (&l, &r) {
                (Ty::Bool, Ty::Bool) => Ty::Bool,
                (a, b) if a.is_int() && b.is_int() => self.unify(a, b, sp),
                _ => mismatch(self),
            },
            BinOp::Eq | BinOp::Ne => match (&l, &r) {
                (Ty::Vec(a), Ty::Vec(b)) if a == b => Ty::Bool,
                (Ty::F32, Ty::F32) | (Ty::Bool, Ty::Bool) => Ty::Bool,
                (a, b) if a.is_int() && b.is_int() => {
                    self.unify(a, b, sp);
                    Ty::Bool
                }
                _ => mismatch(self),
            },
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => match (&l, &r) {
                (Ty::F32, Ty::F32) => Ty::Bool,
                (a, b) if a.is_int() && b.is_int() => {
                    self.unify(a, b, sp);
                    Ty::Bool
                }
                _ => mismatch(self),
            },
        }
    }

    /// The left side of an assignment: a local, a field or lane of a place,
    /// or an element of a place.
    fn place(&mut self, e: &syn::Expr) -> Expr {
        let sp = Sp::of(e);
        match e {
            syn::Expr::Paren(p) => self.place(&p.expr),
            syn::Expr::Path(p) if p.path.segments.len() == 1 && p.qself.is_none() => {
                let name = p.path.segments[0].ident.unraw().to_string();
                match self.lookup(&name) {
                    Some(l) => {
                        self.locals[l].mutable = true;
                        Expr { kind: ExprKind::Local(l), ty: self.locals[l].ty.clone(), sp }
                    }
                    None => self.err(sp, format!("cannot assign to `{name}`: only local variables can be assigned in a light model")),
                }
            }
            syn::Expr::Field(f) => {
                let base = self.place(&f.base);
                self.field(base, &f.member, sp)
            }
            syn::Expr::Index(ix) => {
                let base = self.place(&ix.expr);
                let index = self.operand(&ix.index, None);
                self.check_usize_index(&index);
                match self.resolve(&base.ty) {
                    Ty::Array(elem, _) => {
                        let elem = *elem;
                        Expr { kind: ExprKind::Index(Box::new(base), Box::new(index)), ty: elem, sp }
                    }
                    Ty::Error => base,
                    _ => self.err(sp, "only arrays can be indexed in a light model"),
                }
            }
            _ => self.err(sp, "this cannot be assigned to in a light model; assign to a local variable, its field or its element"),
        }
    }

    fn field(&mut self, base: Expr, member: &syn::Member, sp: Sp) -> Expr {
        if self.resolve(&base.ty) == Ty::Error {
            return base;
        }
        let name = match member {
            syn::Member::Named(n) => n.unraw().to_string(),
            syn::Member::Unnamed(_) => {
                return self.err(sp, "tuple fields are not supported in a light model");
            }
        };
        match self.resolve(&base.ty) {
            Ty::Vec(n) => {
                let idx = ["x", "y", "z", "w"].iter().position(|c| *c == name);
                match idx {
                    Some(i) if i < n as usize => Expr {
                        kind: ExprKind::Field(Box::new(base), name),
                        ty: Ty::F32,
                        sp,
                    },
                    _ => self.err(sp, format!("`Vec{n}` has no field `{name}`")),
                }
            }
            Ty::Struct(s) => {
                let found = self.cx.struct_fields[s]
                    .iter()
                    .find(|(f, _)| *f == name)
                    .cloned();
                match found {
                    Some((f, t)) => Expr {
                        kind: ExprKind::Field(Box::new(base), names::wgsl_ident(&f)),
                        ty: t,
                        sp,
                    },
                    None => {
                        let sn = self.tyname(&Ty::Struct(s));
                        self.err(sp, format!("struct `{sn}` has no field `{name}`"))
                    }
                }
            }
            Ty::Error => base,
            other => {
                let n = self.tyname(&other);
                self.err(sp, format!("`{n}` has no fields"))
            }
        }
    }

    fn struct_lit(&mut self, s: &syn::ExprStruct, sp: Sp) -> Expr {
        if let Some(r) = &s.rest {
            return self.err(
                Sp::of(r),
                "`..base` is not supported in a light-model struct literal; list every field",
            );
        }
        let name = s
            .path
            .segments
            .last()
            .map(|s| s.ident.unraw().to_string())
            .unwrap_or_default();
        let Some(&si) = self.cx.structs.get(&name) else {
            return self.err(
                Sp::of(&s.path),
                format!("`{name}` is not a struct of this light model"),
            );
        };
        self.deps_structs.insert(si);
        let fields = self.cx.struct_fields[si].clone();
        let mut values: Vec<Option<Expr>> = vec![None; fields.len()];
        for fv in &s.fields {
            let fname = match &fv.member {
                syn::Member::Named(n) => n.unraw().to_string(),
                syn::Member::Unnamed(_) => {
                    self.errors.at(
                        Sp::of(fv),
                        "tuple fields are not supported in a light model",
                    );
                    continue;
                }
            };
            match fields.iter().position(|(f, _)| *f == fname) {
                Some(i) => {
                    let t = fields[i].1.clone();
                    let v = self.operand(&fv.expr, Some(&t));
                    values[i] = Some(v);
                }
                None => self.errors.at(
                    Sp::of(&fv.member),
                    format!("struct `{name}` has no field `{fname}`"),
                ),
            }
        }
        let mut args = Vec::new();
        for (i, v) in values.into_iter().enumerate() {
            match v {
                Some(v) => args.push(v),
                None => {
                    return self.err(sp, format!("missing field `{}` in `{name}`", fields[i].0));
                }
            }
        }
        Expr {
            kind: ExprKind::Construct(Ty::Struct(si), args),
            ty: Ty::Struct(si),
            sp,
        }
    }

    fn if_expr(&mut self, i: &syn::ExprIf, sp: Sp, expected: Option<&Ty>) -> Expr {
        self.check_hoistable(sp, &i.then_branch);
        // The condition keeps the nesting of the `if`: inside a larger
        // expression the whole `if` is hoisted, so an assignment in its
        // condition would run ahead of operands written before it.
        let cond = self.expr(&i.cond, Some(&Ty::Bool));
        let then = self.block(&i.then_branch, expected);
        let then_ty = block_ty(&then);
        let (els, ty) = match &i.else_branch {
            Some((_, e)) => {
                let exp = if then_ty == Ty::Never {
                    expected.cloned()
                } else {
                    Some(then_ty.clone())
                };
                let els = match &**e {
                    syn::Expr::If(_) | syn::Expr::Block(_) => self.expr(e, exp.as_ref()),
                    other => self.expr(other, exp.as_ref()),
                };
                let ty = self.unify(&then_ty, &els.ty.clone(), els.sp);
                (Some(Box::new(els)), ty)
            }
            None => {
                if !matches!(self.resolve(&then_ty), Ty::Unit | Ty::Never | Ty::Error) {
                    self.errors.at(
                        sp,
                        "an `if` without `else` has type `()`; add an `else` branch",
                    );
                }
                (None, Ty::Unit)
            }
        };
        Expr {
            kind: ExprKind::If(Box::new(cond), Box::new(then), els),
            ty,
            sp,
        }
    }

    fn for_loop(&mut self, f: &syn::ExprForLoop, sp: Sp) -> Expr {
        if let Some(l) = &f.label {
            return self.err(Sp::of(l), "loop labels are not supported in a light model; WGSL has none: use a `bool` flag, or move the inner loop into a function and `return`");
        }
        let (name, pat_sp) = match &*f.pat {
            syn::Pat::Ident(pi)
                if pi.by_ref.is_none() && pi.subpat.is_none() && pi.mutability.is_none() =>
            {
                (pi.ident.unraw().to_string(), Sp::of(pi))
            }
            syn::Pat::Wild(w) => ("_".to_string(), Sp::of(w)),
            other => {
                return self.err(
                    Sp::of(other),
                    "a `for` loop in a light model binds one plain name",
                )
            }
        };
        let _ = pat_sp;
        let range = match &*f.expr {
            syn::Expr::Range(r) => r,
            syn::Expr::Paren(p) => match &*p.expr {
                syn::Expr::Range(r) => r,
                other => {
                    return self.err(
                        Sp::of(other),
                        "a `for` loop in a light model runs over an integer range `a..b`",
                    )
                }
            },
            other => {
                return self.err(
                    Sp::of(other),
                    "a `for` loop in a light model runs over an integer range `a..b`",
                )
            }
        };
        let (Some(start), Some(end)) = (&range.start, &range.end) else {
            return self.err(
                Sp::of(range),
                "a `for` range in a light model needs both ends: `a..b`",
            );
        };
        if let syn::RangeLimits::Closed(c) = range.limits {
            return self.err(
                Sp::of(&c),
                "inclusive ranges are not supported in a light model; write `a..b + 1`",
            );
        }
        let counts_u32 = self.is_u32_expr(start) || self.is_u32_expr(end);
        let start = self.operand(start, None);
        let end = self.operand(end, None);
        let t = self.unify(&start.ty.clone(), &end.ty.clone(), Sp::of(range));
        if !matches!(
            self.resolve(&t),
            Ty::I32 | Ty::U32 | Ty::IntVar(_) | Ty::Error
        ) {
            let n = self.tyname(&t);
            return self.err(
                Sp::of(range),
                format!("a `for` range in a light model is over `i32` or `u32`, not `{n}`"),
            );
        }
        self.scopes.push(Vec::new());
        let wgsl_name = self
            .fresh
            .name(&names::wgsl_ident(if name == "_" { "i" } else { &name }));
        let var = self.locals.len();
        self.locals.push(Local {
            wgsl_name,
            ty: t,
            mutable: true,
        });
        if name != "_" {
            self.bind(&name, var);
        }
        if counts_u32 {
            self.u32_locals.push(var);
        }
        self.loops.push(false);
        let body = self.block(&f.body, Some(&Ty::Unit));
        self.loops.pop();
        self.scopes.pop();
        Expr {
            kind: ExprKind::Loop(Box::new(Loop::For {
                var,
                start,
                end,
                body,
            })),
            ty: Ty::Unit,
            sp,
        }
    }

    fn call(&mut self, c: &syn::ExprCall, sp: Sp) -> Expr {
        let syn::Expr::Path(p) = &*c.func else {
            return self.err(Sp::of(&c.func), "only functions of this module and glam constructors can be called in a light model");
        };
        let segs: Vec<String> = p
            .path
            .segments
            .iter()
            .map(|s| s.ident.unraw().to_string())
            .collect();
        if p.path.segments.iter().any(|s| !s.arguments.is_empty()) {
            return self.err(sp, "generic arguments are not supported in a light model");
        }
        if segs.len() == 1 {
            let name = &segs[0];
            if let Some(l) = self.lookup(name) {
                if self.locals[l].ty == Ty::Error {
                    return Expr {
                        kind: ExprKind::Lit(Lit::Bool(false)),
                        ty: Ty::Error,
                        sp,
                    };
                }
                return self.err(sp, format!("`{name}` is a variable, not a function"));
            }
            if let Some(&fi) = self.cx.fns.get(name) {
                if self.const_mode {
                    return self.err(sp, "a constant cannot call functions in a light model (WGSL constants are evaluated without them)");
                }
                let sig = self.cx.sigs[fi].clone();
                if sig.params.len() != c.args.len() {
                    return self.err(
                        sp,
                        format!(
                            "`{name}` takes {} argument(s) but {} were given",
                            sig.params.len(),
                            c.args.len()
                        ),
                    );
                }
                let args = c
                    .args
                    .iter()
                    .zip(&sig.params)
                    .map(|(a, t)| self.operand(a, Some(t)))
                    .collect();
                self.deps_fns.insert(fi);
                self.call_sites.push((fi, sp));
                return Expr {
                    kind: ExprKind::Call(fi, args),
                    ty: sig.ret,
                    sp,
                };
            }
            if let Some(Glam::VecFn(n)) = self.cx.glam.get(name) {
                return self.vec_ctor(*n, &c.args, sp);
            }
            return self.err(sp, format!("cannot find function `{name}` in this light model; a light model can call its own functions, glam's vec2/vec3/vec4, and the supported methods"));
        }
        // `Vec3::new`, `Vec3::splat`, `f32::sqrt(x)`, `Vec3::dot(a, b)`, `i32::max(a, b)`.
        let last = segs.last().cloned().unwrap_or_default();
        let owner_segs = &segs[..segs.len() - 1];
        if let Some(n) = self.vec_owner(owner_segs) {
            match last.as_str() {
                "new" => return self.vec_ctor(n, &c.args, sp),
                "splat" => {
                    if c.args.len() != 1 {
                        return self.err(sp, "`splat` takes one argument");
                    }
                    let v = self.operand(&c.args[0], Some(&Ty::F32));
                    return Expr {
                        kind: ExprKind::Construct(Ty::Vec(n), vec![v]),
                        ty: Ty::Vec(n),
                        sp,
                    };
                }
                _ => {
                    let mut args = c.args.iter();
                    let Some(recv) = args.next() else {
                        return self.err(
                            sp,
                            format!("`Vec{n}::{last}` needs the vector as its first argument"),
                        );
                    };
                    let recv = self.operand(recv, Some(&Ty::Vec(n)));
                    let rest: Vec<&syn::Expr> = args.collect();
                    return self.method(recv, &last, &rest, sp, Sp::of(&p.path));
                }
            }
        }
        if owner_segs.len() == 1 {
            let owner = &owner_segs[0];
            let ty = match owner.as_str() {
                "f32" => Some(Ty::F32),
                "i32" => Some(Ty::I32),
                "u32" => Some(Ty::U32),
                _ => None,
            };
            if let Some(t) = ty {
                let mut args = c.args.iter();
                let Some(recv) = args.next() else {
                    return self.err(
                        sp,
                        format!("`{owner}::{last}` needs its value as the first argument"),
                    );
                };
                let recv = self.operand(recv, Some(&t));
                let rest: Vec<&syn::Expr> = args.collect();
                return self.method(recv, &last, &rest, sp, Sp::of(&p.path));
            }
        }
        self.err(sp, format!("`{}` cannot be called in a light model; a light model can call its own functions, glam constructors, and the supported methods", segs.join("::")))
    }

    fn vec_ctor(
        &mut self,
        n: u8,
        args: &syn::punctuated::Punctuated<syn::Expr, syn::token::Comma>,
        sp: Sp,
    ) -> Expr {
        if args.len() != n as usize {
            return self.err(
                sp,
                format!(
                    "`Vec{n}::new` takes {n} f32 arguments, {} given",
                    args.len()
                ),
            );
        }
        let args = args
            .iter()
            .map(|a| self.operand(a, Some(&Ty::F32)))
            .collect();
        Expr {
            kind: ExprKind::Construct(Ty::Vec(n), args),
            ty: Ty::Vec(n),
            sp,
        }
    }

    fn method_call(&mut self, m: &syn::ExprMethodCall, sp: Sp) -> Expr {
        if let Some(t) = &m.turbofish {
            return self.err(
                Sp::of(t),
                "generic arguments are not supported in a light model",
            );
        }
        let recv = self.operand(&m.receiver, None);
        let args: Vec<&syn::Expr> = m.args.iter().collect();
        self.method(recv, &m.method.to_string(), &args, sp, Sp::of(&m.method))
    }

    fn method(&mut self, recv: Expr, name: &str, args: &[&syn::Expr], sp: Sp, name_sp: Sp) -> Expr {
        if self.const_mode {
            return self.err(sp, "a constant in a light model can use literals, operators, other constants and glam constructors, not method calls");
        }
        let rt = self.resolve(&recv.ty);
        let arity = |s: &mut Self, n: usize| -> bool {
            if args.len() != n {
                s.errors.at(
                    sp,
                    format!(
                        "`{name}` takes {n} argument(s) besides the receiver, {} given",
                        args.len()
                    ),
                );
                false
            } else {
                true
            }
        };
        let argv = |s: &mut Self, tys: &[Ty]| -> Vec<Expr> {
            args.iter()
                .zip(tys)
                .map(|(a, t)| s.operand(a, Some(t)))
                .collect()
        };
        let builtin = |f: &'static str, mut a: Vec<Expr>, ty: Ty| {
            a.insert(0, recv.clone());
            Expr {
                kind: ExprKind::Builtin(f, a),
                ty,
                sp,
            }
        };
        match rt {
            Ty::Error => recv,
            Ty::F32 => {
                let f = |s: &str| -> Option<&'static str> {
                    Some(match s {
                        "abs" => "abs",
                        "sqrt" => "sqrt",
                        "exp" => "exp",
                        "exp2" => "exp2",
                        "ln" => "log",
                        "log2" => "log2",
                        "sin" => "sin",
                        "cos" => "cos",
                        "tan" => "tan",
                        "asin" => "asin",
                        "acos" => "acos",
                        "atan" => "atan",
                        "sinh" => "sinh",
                        "cosh" => "cosh",
                        "tanh" => "tanh",
                        "floor" => "floor",
                        "ceil" => "ceil",
                        "trunc" => "trunc",
                        _ => return None,
                    })
                };
                if let Some(w) = f(name) {
                    if !arity(self, 0) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    match name {
                        "sqrt" => self.ops.sqrt += 1,
                        "exp" | "exp2" | "ln" | "log2" => self.ops.exp_log += 1,
                        "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "sinh" | "cosh"
                        | "tanh" => self.ops.trig += 1,
                        _ => {}
                    }
                    return builtin(w, vec![], Ty::F32);
                }
                match name {
                    // Rust's values where WGSL's accuracy domain ends (zeros,
                    // infinities, negative bases): the helpers decide those
                    // on the bits and call the built-in for the rest.
                    "powf" | "atan2" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32]);
                        let h = if name == "powf" { self.ops.exp_log += 2; Helper::Powf } else { self.ops.trig += 1; Helper::Atan2 };
                        self.deps_helpers.insert(h);
                        let mut all = vec![recv];
                        all.extend(a);
                        Expr { kind: ExprKind::Helper(h, all), ty: Ty::F32, sp }
                    }
                    "min" | "max" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32]);
                        builtin(if name == "min" { "min" } else { "max" }, a, Ty::F32)
                    }
                    "clamp" | "mul_add" => {
                        if !arity(self, 2) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32, Ty::F32]);
                        if name == "mul_add" { self.ops.arith += 1; }
                        builtin(if name == "clamp" { "clamp" } else { "fma" }, a, Ty::F32)
                    }
                    "powi" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::I32]);
                        self.deps_helpers.insert(Helper::Powi);
                        self.ops.arith += 4;
                        let mut all = vec![recv];
                        all.extend(a);
                        Expr { kind: ExprKind::Helper(Helper::Powi, all), ty: Ty::F32, sp }
                    }
                    "round" | "fract" | "signum" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        let h = match name { "round" => Helper::Round, "fract" => Helper::Fract, _ => Helper::Signum };
                        self.deps_helpers.insert(h);
                        Expr { kind: ExprKind::Helper(h, vec![recv]), ty: Ty::F32, sp }
                    }
                    "recip" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        self.ops.div += 1;
                        let one = self.float(1.0, sp);
                        Expr { kind: ExprKind::Binary(BinOp::Div, Box::new(one), Box::new(recv)), ty: Ty::F32, sp }
                    }
                    "to_radians" | "to_degrees" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        // The constants of Rust's own implementation (library/core/src/num/f32.rs).
                        let k = if name == "to_radians" { std::f32::consts::PI / 180.0 } else { 57.295_78_f32 };
                        self.ops.arith += 1;
                        let k = self.float(k, sp);
                        Expr { kind: ExprKind::Binary(BinOp::Mul, Box::new(recv), Box::new(k)), ty: Ty::F32, sp }
                    }
                    "sin_cos" => self.err(name_sp, "`sin_cos` is not supported in a light model; call `sin()` and `cos()` separately"),
                    "hypot" => self.err(name_sp, "`hypot` is not supported in a light model; write `(x * x + y * y).sqrt()` or use `Vec2::length`"),
                    "log10" | "log" => self.err(name_sp, format!("`{name}` is not supported in a light model; use `log2()` (or `ln()`) and divide by the base's logarithm")),
                    "exp_m1" | "ln_1p" | "cbrt" => self.err(name_sp, format!("`{name}` is not supported in a light model (WGSL has no counterpart); write it with the supported methods")),
                    "is_nan" | "is_finite" | "is_infinite" => self.err(name_sp, format!("`{name}` is not supported in a light model: WGSL assumes finite math, so NaN and infinity tests are indeterminate on the GPU")),
                    _ => self.err(name_sp, format!("method `{name}` is not supported on f32 in a light model; supported: {F32_METHODS}")),
                }
            }
            Ty::I32 | Ty::U32 | Ty::IntVar(_) => match name {
                "min" | "max" => {
                    if !arity(self, 1) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    let a = argv(self, std::slice::from_ref(&rt));
                    builtin(if name == "min" { "min" } else { "max" }, a, rt)
                }
                "clamp" => {
                    if !arity(self, 2) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    let a = argv(self, &[rt.clone(), rt.clone()]);
                    builtin("clamp", a, rt)
                }
                "abs" if rt != Ty::U32 => {
                    if !arity(self, 0) {
                        return self.err(sp, "wrong number of arguments");
                    }
                    builtin("abs", vec![], rt)
                }
                _ => {
                    let n = self.tyname(&rt);
                    self.err(name_sp, format!("method `{name}` is not supported on `{n}` in a light model; supported: min max clamp abs"))
                }
            },
            Ty::Vec(n) => {
                let v = Ty::Vec(n);
                let helper = |s: &mut Self, h: Helper, mut a: Vec<Expr>, ty: Ty| {
                    s.deps_helpers.insert(h);
                    a.insert(0, recv.clone());
                    Expr {
                        kind: ExprKind::Helper(h, a),
                        ty,
                        sp,
                    }
                };
                match name {
                    "dot" | "distance" | "distance_squared" | "reflect" | "min" | "max" | "cross" => {
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, std::slice::from_ref(&v));
                        match name {
                            "dot" => { self.ops.arith += 2 * n as u32 - 1; builtin("dot", a, Ty::F32) }
                            "distance" => { self.ops.arith += 3 * n as u32 - 1; self.ops.sqrt += 1; builtin("distance", a, Ty::F32) }
                            "distance_squared" => { self.ops.arith += 3 * n as u32 - 1; helper(self, Helper::DistanceSquared(n), a, Ty::F32) }
                            "reflect" => { self.ops.arith += 4 * n as u32; builtin("reflect", a, v) }
                            "min" => builtin("min", a, v),
                            "max" => builtin("max", a, v),
                            _ => {
                                if n != 3 { return self.err(name_sp, "`cross` is defined for Vec3 only"); }
                                self.ops.arith += 9;
                                builtin("cross", a, v)
                            }
                        }
                    }
                    "length" | "length_squared" | "normalize" | "normalize_or_zero" | "abs" | "min_element" | "max_element" | "truncate" => {
                        if !arity(self, 0) { return self.err(sp, "wrong number of arguments"); }
                        match name {
                            "length" => { self.ops.arith += 2 * n as u32 - 1; self.ops.sqrt += 1; builtin("length", vec![], Ty::F32) }
                            "length_squared" => { self.ops.arith += 2 * n as u32 - 1; helper(self, Helper::LengthSquared(n), vec![], Ty::F32) }
                            "normalize" => { self.ops.arith += 3 * n as u32 - 1; self.ops.sqrt += 1; self.ops.div += 1; builtin("normalize", vec![], v) }
                            "normalize_or_zero" => { self.ops.arith += 3 * n as u32 - 1; self.ops.sqrt += 1; self.ops.div += 1; helper(self, Helper::NormalizeOrZero(n), vec![], v) }
                            "abs" => builtin("abs", vec![], v),
                            "min_element" => helper(self, Helper::MinElement(n), vec![], Ty::F32),
                            "max_element" => helper(self, Helper::MaxElement(n), vec![], Ty::F32),
                            _ => {
                                if n == 2 { return self.err(name_sp, "`truncate` is defined for Vec3 and Vec4"); }
                                let lanes = if n == 4 { "xyz" } else { "xy" };
                                Expr { kind: ExprKind::Field(Box::new(recv), lanes.to_string()), ty: Ty::Vec(n - 1), sp }
                            }
                        }
                    }
                    "clamp" => {
                        if !arity(self, 2) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[v.clone(), v.clone()]);
                        builtin("clamp", a, v)
                    }
                    "lerp" => {
                        if !arity(self, 2) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[v.clone(), Ty::F32]);
                        self.ops.arith += 3 * n as u32 + 1;
                        helper(self, Helper::Lerp(n), a, v)
                    }
                    "extend" => {
                        if n == 4 { return self.err(name_sp, "`extend` is defined for Vec2 and Vec3"); }
                        if !arity(self, 1) { return self.err(sp, "wrong number of arguments"); }
                        let a = argv(self, &[Ty::F32]);
                        let mut all = vec![recv];
                        all.extend(a);
                        Expr { kind: ExprKind::Construct(Ty::Vec(n + 1), all), ty: Ty::Vec(n + 1), sp }
                    }
                    "length_recip" => self.err(name_sp, "`length_recip` is not supported in a light model; write `1.0 / v.length()`"),
                    _ => self.err(name_sp, format!("method `{name}` is not supported on Vec{n} in a light model; supported: {VEC_METHODS}")),
                }
            }
            other => {
                let n = self.tyname(&other);
                let hint = match (&other, name) {
                    (Ty::Array(_, len), "len") => {
                        format!("; the length is fixed: write `{len}` (or a module `const`)")
                    }
                    (Ty::Array(..), _) => {
                        "; arrays support indexing `a[i]` only: loop with `for i in 0..N`"
                            .to_string()
                    }
                    (Ty::Bool, _) => {
                        "; `bool` has no methods here: use `if`, `&&`, `||` and `!`".to_string()
                    }
                    (Ty::Struct(_), _) => {
                        "; there are no `impl` blocks in a light model: call a free function of \
                         the module with the struct as a parameter"
                            .to_string()
                    }
                    _ => String::new(),
                };
                self.err(
                    name_sp,
                    format!("method `{name}` is not supported on `{n}` in a light model{hint}"),
                )
            }
        }
    }

    // ---- finishing: resolve integer literal types ----

    fn zonk_ty(&self, t: &mut Ty) {
        let r = self.resolve(t);
        *t = match r {
            Ty::IntVar(_) => Ty::I32,
            Ty::Array(mut e, n) => {
                self.zonk_ty(&mut e);
                Ty::Array(e, n)
            }
            other => other,
        };
    }

    fn zonk_expr(&self, e: &mut Expr) {
        self.zonk_ty(&mut e.ty);
        match &mut e.kind {
            ExprKind::Lit(_)
            | ExprKind::Local(_)
            | ExprKind::Const(_)
            | ExprKind::Break
            | ExprKind::Continue => {}
            ExprKind::Unary(_, a) | ExprKind::Field(a, _) => self.zonk_expr(a),
            ExprKind::Cast(a, t) => {
                self.zonk_expr(a);
                self.zonk_ty(t);
            }
            ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) | ExprKind::Assign(a, _, b) => {
                self.zonk_expr(a);
                self.zonk_expr(b);
            }
            ExprKind::Call(_, args) | ExprKind::Builtin(_, args) | ExprKind::Helper(_, args) => {
                args.iter_mut().for_each(|a| self.zonk_expr(a))
            }
            ExprKind::Construct(t, args) => {
                self.zonk_ty(t);
                args.iter_mut().for_each(|a| self.zonk_expr(a))
            }
            ExprKind::If(c, t, e2) => {
                self.zonk_expr(c);
                self.zonk_block(t);
                if let Some(e2) = e2 {
                    self.zonk_expr(e2);
                }
            }
            ExprKind::Block(b) => self.zonk_block(b),
            ExprKind::Loop(l) => match &mut **l {
                Loop::For {
                    start, end, body, ..
                } => {
                    self.zonk_expr(start);
                    self.zonk_expr(end);
                    self.zonk_block(body);
                }
                Loop::While { cond, body } => {
                    self.zonk_expr(cond);
                    self.zonk_block(body);
                }
                Loop::Forever { body } => self.zonk_block(body),
            },
            ExprKind::Return(v) => {
                if let Some(v) = v {
                    self.zonk_expr(v);
                }
            }
        }
    }

    fn zonk_block(&self, b: &mut Block) {
        for s in &mut b.stmts {
            match s {
                Stmt::Let { init, .. } => {
                    if let Some(i) = init {
                        self.zonk_expr(i);
                    }
                }
                Stmt::Expr(e) => self.zonk_expr(e),
            }
        }
        if let Some(t) = &mut b.tail {
            self.zonk_expr(t);
        }
    }
}

fn pattern_idents(p: &syn::Pat, out: &mut Vec<String>) {
    match p {
        syn::Pat::Ident(i) => out.push(i.ident.unraw().to_string()),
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
        .map(|s| s.ident.unraw().to_string())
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
            .get(&p.path.segments[0].ident.unraw().to_string())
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
