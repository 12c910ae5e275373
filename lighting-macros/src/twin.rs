//! The f64 twin: the module's items with `f32 -> f64` and `VecN -> DVecN`.
//!
//! The twin is a syntactic rewrite of the user's own code, so it is the same
//! algorithm evaluated in f64: the reference for every accuracy figure.

use proc_macro2::Span;

use crate::names;
use syn::visit_mut::{self, VisitMut};

struct ToF64;

/// The f64 name of a glam item (`Vec3 -> DVec3`, `vec3 -> dvec3`).
fn glam_f64(name: &str) -> Option<&'static str> {
    Some(match name {
        "Vec2" => "DVec2",
        "Vec3" => "DVec3",
        "Vec4" => "DVec4",
        "vec2" => "dvec2",
        "vec3" => "dvec3",
        "vec4" => "dvec4",
        "Mat2" => "DMat2",
        "Mat3" => "DMat3",
        "Mat4" => "DMat4",
        _ => return None,
    })
}

/// f32's associated constants that are values of f32, not of the twin's type:
/// the twin keeps their f32 value, widened exactly, so it is the same function.
const F32_VALUES: [&str; 4] = ["MAX", "MIN", "EPSILON", "MIN_POSITIVE"];

/// Rewrites a path by what its segments name, never by a bare name alone:
/// `f32::X` (f32 as the first of several segments), `..::f32::consts::..`,
/// and the item after a `glam` segment. A one-segment path is a local, a
/// constant, a function or a struct of the module (or an imported glam item,
/// which the rewritten `use` aliases), so it is left alone.
fn rewrite_f64_path(path: &mut syn::Path) {
    let n = path.segments.len();
    if n < 2 {
        return;
    }
    let mut after_glam = false;
    for k in 0..n {
        let ident = names::plain(&path.segments[k].ident);
        // `glam::f32::Vec3` is `glam::f64::DVec3`.
        if after_glam && ident == "f32" {
            path.segments[k].ident = syn::Ident::new("f64", path.segments[k].ident.span());
            continue;
        }
        if after_glam {
            if let Some(d) = glam_f64(&ident) {
                path.segments[k].ident = syn::Ident::new(d, path.segments[k].ident.span());
            }
            after_glam = false;
            continue;
        }
        after_glam = ident == "glam";
        let next_is_consts = path
            .segments
            .get(k + 1)
            .is_some_and(|s| names::plain(&s.ident) == "consts");
        let first = k == 0 && path.leading_colon.is_none();
        if ident == "f32" && (first || next_is_consts) {
            path.segments[k].ident = syn::Ident::new("f64", path.segments[k].ident.span());
        }
    }
}

impl VisitMut for ToF64 {
    /// A `const fn` model function's twins are plain functions: what is
    /// `const` on `f32` need not be on `f64`, and operators on bounds are
    /// not `const` at all.
    fn visit_signature_mut(&mut self, sig: &mut syn::Signature) {
        sig.constness = None;
        visit_mut::visit_signature_mut(self, sig);
    }

    fn visit_type_mut(&mut self, t: &mut syn::Type) {
        if let syn::Type::Path(p) = t {
            if p.qself.is_none()
                && p.path.leading_colon.is_none()
                && p.path.segments.len() == 1
                && names::plain(&p.path.segments[0].ident) == "f32"
            {
                *t = syn::Type::Path(syn::TypePath {
                    qself: None,
                    path: syn::Ident::new("f64", Span::call_site()).into(),
                });
                return;
            }
        }
        visit_mut::visit_type_mut(self, t);
    }

    fn visit_expr_mut(&mut self, e: &mut syn::Expr) {
        if let syn::Expr::Path(p) = e {
            let segs = names::segments(&p.path);
            // `f32::MAX`, or the same constant by `std::f32::MAX`,
            // `core::f32::MAX` or `::core::primitive::f32::MAX`: f32's value.
            let n = segs.len();
            let f32_const = n >= 2
                && segs[n - 2] == "f32"
                && if n == 2 {
                    p.path.leading_colon.is_none()
                } else {
                    std_prefix(&p.path.segments, n - 2)
                };
            if p.qself.is_none() && f32_const && F32_VALUES.contains(&segs[n - 1].as_str()) {
                let c = &p.path.segments[n - 1].ident;
                *e = syn::parse_quote!((::core::primitive::f32::#c as ::core::primitive::f64));
                return;
            }
            // `Vec3::MAX` (or `glam::Vec3::MIN`, or an alias's): f32's
            // extremes in every lane, not DVec3's, as `f32::MAX` above.
            let n = segs.len();
            let scalar = ["f32", "f64", "i32", "u32", "usize", "isize", "i64", "u64"];
            // `self::MAX` is the model's own constant, not a vector's.
            let module = ["self", "super", "crate"];
            if p.qself.is_none()
                && n >= 2
                && (segs[n - 1] == "MAX" || segs[n - 1] == "MIN")
                && !scalar.contains(&segs[n - 2].as_str())
                && !module.contains(&segs[n - 2].as_str())
            {
                let c = p.path.segments[n - 1].ident.clone();
                let mut ty = p.path.clone();
                ty.segments.pop();
                ty.segments.pop_punct();
                rewrite_f64_path(&mut ty);
                *e = syn::parse_quote!(#ty::splat(::core::primitive::f32::#c as ::core::primitive::f64));
                return;
            }
        }
        visit_mut::visit_expr_mut(self, e);
    }

    fn visit_path_mut(&mut self, path: &mut syn::Path) {
        rewrite_f64_path(path);
        visit_mut::visit_path_mut(self, path);
    }

    fn visit_lit_mut(&mut self, lit: &mut syn::Lit) {
        match lit {
            syn::Lit::Float(f) if f.suffix() == "f32" => {
                *f = float_lit(f.base10_digits(), true, f.span()).into();
            }
            syn::Lit::Int(i) if i.suffix() == "f32" => {
                *lit = syn::Lit::Float(float_lit(i.base10_digits(), true, i.span()).into());
            }
            _ => {}
        }
    }

    fn visit_item_use_mut(&mut self, u: &mut syn::ItemUse) {
        // The twin lives one module deeper: `self::` and `super::` shift by one.
        if let syn::UseTree::Path(p) = &mut u.tree {
            if p.ident == "self" {
                p.ident = syn::Ident::new("super", p.ident.span());
            } else if p.ident == "super" {
                let inner = std::mem::replace(
                    &mut u.tree,
                    syn::UseTree::Name(syn::UseName {
                        ident: syn::Ident::new("super", Span::call_site()),
                    }),
                );
                u.tree = syn::UseTree::Path(syn::UsePath {
                    ident: syn::Ident::new("super", Span::call_site()),
                    colon2_token: Default::default(),
                    tree: Box::new(inner),
                });
            }
        }
        rewrite_use(&mut u.tree, false);
    }
}

/// glam imports become the f64 items under the name the module uses
/// (`use glam::Vec3` -> `use glam::DVec3 as Vec3`), so every use of the name
/// in the module means the f64 item without renaming anything else; `f32`
/// before `consts` becomes `f64`.
fn rewrite_use(tree: &mut syn::UseTree, after_glam: bool) {
    match tree {
        syn::UseTree::Path(p) => {
            if names::plain(&p.ident) == "f32"
                && matches!(&*p.tree, syn::UseTree::Path(q) if names::plain(&q.ident) == "consts")
            {
                p.ident = syn::Ident::new("f64", p.ident.span());
            }
            // `glam::f32::Vec3` is `glam::f64::DVec3`.
            if after_glam && names::plain(&p.ident) == "f32" {
                p.ident = syn::Ident::new("f64", p.ident.span());
                rewrite_use(&mut p.tree, true);
                return;
            }
            let glam = names::plain(&p.ident) == "glam";
            rewrite_use(&mut p.tree, glam);
        }
        syn::UseTree::Group(g) => g.items.iter_mut().for_each(|t| rewrite_use(t, after_glam)),
        syn::UseTree::Name(n) if after_glam => {
            if let Some(d) = glam_f64(&names::plain(&n.ident)) {
                let rename = n.ident.clone();
                *tree = syn::UseTree::Rename(syn::UseRename {
                    ident: syn::Ident::new(d, rename.span()),
                    as_token: Default::default(),
                    rename,
                });
            }
        }
        syn::UseTree::Rename(r) if after_glam => {
            if let Some(d) = glam_f64(&names::plain(&r.ident)) {
                r.ident = syn::Ident::new(d, r.ident.span());
            }
        }
        _ => {}
    }
}

/// `i32`, `u32`, `usize` or `bool`: types whose constants carry no rounding.
fn is_int_ty(t: &syn::Type) -> bool {
    matches!(t, syn::Type::Path(p) if ["i32", "u32", "usize", "bool"].iter().any(|n| p.path.is_ident(n)))
}

/// The twin of the module's items.
pub fn twin(items: &[syn::Item]) -> Vec<syn::Item> {
    let mut out = Vec::new();
    for item in items {
        // Integer constants are the same in f64: the twin names the
        // module's own, so a const-evaluation error is reported once.
        if let syn::Item::Const(c) = item {
            if is_int_ty(&c.ty) {
                let (attrs, name, ty) = (&c.attrs, &c.ident, &c.ty);
                out.push(syn::parse_quote! { #(#attrs)* pub const #name: #ty = super::#name; });
                continue;
            }
        }
        let mut item = item.clone();
        ToF64.visit_item_mut(&mut item);
        out.push(item);
    }
    make_public(&mut out);
    out
}

/// Twin items are reached from the generated code around them (kernels, the
/// `GpuValue` impls): they are public whatever the user's item is, so a
/// private struct, field or function never shows up as a privacy error in
/// code the user did not write.
///
/// `#[expect(..)]` attributes are dropped: an expectation about the user's
/// item (`dead_code` on a private helper) does not hold for its public twin.
fn make_public(items: &mut [syn::Item]) {
    let public: syn::Visibility = syn::parse_quote!(pub);
    let no_expect =
        |attrs: &mut Vec<syn::Attribute>| attrs.retain(|a| !a.path().is_ident("expect"));
    for item in items {
        match item {
            syn::Item::Struct(s) => {
                s.vis = public.clone();
                no_expect(&mut s.attrs);
                for f in s.fields.iter_mut() {
                    f.vis = public.clone();
                    no_expect(&mut f.attrs);
                }
            }
            syn::Item::Fn(f) => {
                f.vis = public.clone();
                no_expect(&mut f.attrs);
            }
            syn::Item::Const(c) => {
                c.vis = public.clone();
                no_expect(&mut c.attrs);
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn rewrites_types_paths_and_suffixes() {
        let item: syn::Item = syn::parse2(quote! {
            fn f(a: f32, v: Vec3) -> f32 { let k = 2.0f32; f32::sqrt(a) * v.dot(Vec3::ONE) * k * std::f32::consts::PI * vec3(1.0, 2.0, 3.0).x }
        })
        .unwrap();
        let out = twin(&[item]);
        let s = quote!(#(#out)*).to_string();
        assert!(s.contains("a : f64"), "{s}");
        assert!(s.contains("v : Vec3"), "{s}");
        // Literals are made from their values: `2.0f32` is `2f64`.
        assert!(s.contains("let k = 2f64"), "{s}");
        assert!(s.contains("f64 :: sqrt"), "{s}");
        assert!(s.contains("Vec3 :: ONE"), "{s}");
        assert!(s.contains("std :: f64 :: consts :: PI"), "{s}");
        assert!(s.contains("vec3 (1.0"), "{s}");
    }

    #[test]
    fn literals_made_from_values_keep_the_values_of_their_digits() {
        for d in [
            "0.1",
            "2.0",
            "1",
            "16777217",
            "0.30000000000000004",
            "3.4028235e38",
            "3.4028236e38",
            "1e-45",
            "7e-46",
            "1.17549435e-38",
            "123456789.123456789e-3",
            "1e39",
            "1e309",
        ] {
            for wide in [true, false] {
                let text = float_lit(d, wide, Span::call_site()).to_string();
                let (digits, suffix) = text.split_at(text.len() - 3);
                assert_eq!(suffix, if wide { "f64" } else { "f32" }, "{d}: {text}");
                if wide {
                    assert_eq!(digits.parse::<f64>(), d.parse::<f64>(), "{d}: {text}");
                } else {
                    assert_eq!(digits.parse::<f32>(), d.parse::<f32>(), "{d}: {text}");
                }
            }
        }
    }

    #[test]
    fn rewrites_glam_imports() {
        let item: syn::Item =
            syn::parse2(quote! { use lighting_core::glam::{Vec3, vec3, Vec2 as V2}; }).unwrap();
        let out = twin(&[item]);
        let s = quote!(#(#out)*).to_string();
        assert!(
            s.contains("DVec3 as Vec3") && s.contains("dvec3 as vec3") && s.contains("DVec2 as V2"),
            "{s}"
        );
    }
}

/// The error-bound twin: `f32 -> lighting_core::bound::B`,
/// `VecN -> lighting_core::bound::BVecN`, literals to `B::lit`, casts through
/// `lighting_core::bound::Cast`, constants from their f32/f64 pair.
///
/// Inside function bodies and signatures the paths go through `lb`, the
/// name under which the caller's `__bound` module imports
/// `::lighting_core::bound` (an alias no item of the model takes): a
/// literal is `lb::B::lit(..)`, a third of the tokens of the absolute path,
/// and a model's twin is mostly literals and scalar types.
pub fn bound_twin(items: &[syn::Item], lb: &str) -> Vec<syn::Item> {
    let to_bound = ToBound { lb };
    let mut aliases = std::collections::HashMap::new();
    let mut out = Vec::new();
    for item in items {
        if let syn::Item::Use(u) = item {
            let mut leaves = Vec::new();
            use_leaves(&u.tree, &mut Vec::new(), &mut leaves);
            for (prefix, ident, alias) in leaves {
                let target = match ident.as_str() {
                    "Vec2" | "Vec3" | "Vec4" | "vec2" | "vec3" | "vec4" => {
                        let b = format!(
                            "{}{}",
                            if ident.starts_with('V') {
                                "BVec"
                            } else {
                                "bvec"
                            },
                            &ident[ident.len() - 1..]
                        );
                        aliases.insert(alias.clone(), ident.clone());
                        format!("::lighting_core::bound::{b}")
                    }
                    "Mat2" | "Mat3" | "Mat4" => {
                        aliases.insert(alias.clone(), ident.clone());
                        format!("::lighting_core::bound::BMat{}", &ident[3..])
                    }
                    _ if prefix.iter().any(|s| s == "consts") => {
                        format!("::lighting_core::bound::consts::{ident}")
                    }
                    _ => continue,
                };
                let tokens: proc_macro2::TokenStream = format!("use {target} as {alias};")
                    .parse()
                    .unwrap_or_default();
                if let Ok(item) = syn::parse2::<syn::Item>(tokens) {
                    out.push(item);
                }
            }
        }
    }
    for item in items {
        match item {
            syn::Item::Use(_) => {}
            syn::Item::Const(c) => {
                let name = &c.ident;
                let vis = &c.vis;
                let attrs = &c.attrs;
                let kind = const_kind(&c.ty, &aliases);
                let int = is_int_ty(&c.ty);
                let ty = &c.ty;
                let tokens = match kind {
                    // Integer constants carry no rounding error: the CPU's value.
                    None if int => {
                        quote::quote! { #(#attrs)* #vis const #name: #ty = super::#name; }
                    }
                    Some(b) => {
                        let b: proc_macro2::TokenStream = b.parse().unwrap_or_default();
                        quote::quote! { #(#attrs)* #vis const #name: #b = #b::from_pair(super::#name, super::f64::#name); }
                    }
                    // Arrays and structs of floats: each float from its
                    // f32/f64 pair, by the constant's type (the expression
                    // may hold operators, which are not `const` on bounds).
                    None => match bound_const_value(
                        ty,
                        &quote::quote!(super::#name),
                        &quote::quote!(super::f64::#name),
                        items,
                        &aliases,
                        0,
                    ) {
                        Some(v) => {
                            let mut bty = (*c.ty).clone();
                            to_bound.clone().visit_type_mut(&mut bty);
                            quote::quote! { #(#attrs)* #vis const #name: #bty = #v; }
                        }
                        None => {
                            let mut c = c.clone();
                            to_bound.clone().visit_item_const_mut(&mut c);
                            quote::quote!(#c)
                        }
                    },
                };
                if let Ok(item) = syn::parse2::<syn::Item>(tokens) {
                    out.push(item);
                }
            }
            syn::Item::Struct(s) => {
                let mut s = s.clone();
                s.attrs.retain(|a| !a.path().is_ident("derive"));
                s.attrs
                    .push(syn::parse_quote!(#[derive(Clone, Copy, Debug, PartialEq)]));
                to_bound.clone().visit_item_struct_mut(&mut s);
                out.push(syn::Item::Struct(s));
            }
            other => {
                let mut other = other.clone();
                to_bound.clone().visit_item_mut(&mut other);
                out.push(other);
            }
        }
    }
    make_public(&mut out);
    out
}

/// The name under which `__bound` imports `::lighting_core::bound`: `__lb`,
/// or with `_`s added until no item or import of the model takes it.
pub fn bound_alias(items: &[syn::Item]) -> String {
    let mut taken = Vec::new();
    for item in items {
        match item {
            syn::Item::Use(u) => {
                let mut leaves = Vec::new();
                use_leaves(&u.tree, &mut Vec::new(), &mut leaves);
                taken.extend(leaves.into_iter().map(|(_, _, alias)| alias));
            }
            other => taken.extend(crate::names::item_name(other)),
        }
    }
    let mut lb = String::from("__lb");
    while taken.contains(&lb) {
        lb.push('_');
    }
    lb
}

fn use_leaves(
    tree: &syn::UseTree,
    prefix: &mut Vec<String>,
    out: &mut Vec<(Vec<String>, String, String)>,
) {
    match tree {
        syn::UseTree::Path(p) => {
            prefix.push(names::plain(&p.ident));
            use_leaves(&p.tree, prefix, out);
            prefix.pop();
        }
        syn::UseTree::Group(g) => g.items.iter().for_each(|t| use_leaves(t, prefix, out)),
        syn::UseTree::Name(n) => {
            out.push((prefix.clone(), names::plain(&n.ident), n.ident.to_string()))
        }
        syn::UseTree::Rename(r) => {
            out.push((prefix.clone(), names::plain(&r.ident), r.rename.to_string()))
        }
        syn::UseTree::Glob(_) => {}
    }
}

/// `Some(bound type)` for f32 and glam vector constants.
/// The bound twin's value of a constant of type `ty` whose CPU value is
/// at `p32` and f64 twin's at `p64`: floats and float vectors from their
/// pair, integers and `bool`s as they are, arrays of literal length
/// element by element, the model's structs field by field. `None` where
/// the type is none of these (the caller converts the expression instead).
fn bound_const_value(
    ty: &syn::Type,
    p32: &proc_macro2::TokenStream,
    p64: &proc_macro2::TokenStream,
    items: &[syn::Item],
    aliases: &std::collections::HashMap<String, String>,
    depth: usize,
) -> Option<proc_macro2::TokenStream> {
    // Nesting deeper than this is no light model's: give up, not recurse.
    if depth > 8 {
        return None;
    }
    if is_int_ty(ty) {
        return Some(p32.clone());
    }
    if let Some(b) = const_kind(ty, aliases) {
        let b: proc_macro2::TokenStream = b.parse().ok()?;
        return Some(quote::quote! { #b::from_pair(#p32, #p64) });
    }
    match ty {
        syn::Type::Paren(t) => bound_const_value(&t.elem, p32, p64, items, aliases, depth + 1),
        syn::Type::Array(a) => {
            let syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(n),
                ..
            }) = &a.len
            else {
                return None;
            };
            let n: usize = n.base10_parse().ok()?;
            if n > 4096 {
                return None;
            }
            let elems = (0..n)
                .map(|i| {
                    let i = proc_macro2::Literal::usize_unsuffixed(i);
                    bound_const_value(
                        &a.elem,
                        &quote::quote!(#p32[#i]),
                        &quote::quote!(#p64[#i]),
                        items,
                        aliases,
                        depth + 1,
                    )
                })
                .collect::<Option<Vec<_>>>()?;
            Some(quote::quote! { [#(#elems),*] })
        }
        syn::Type::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
            let name = names::plain(&p.path.segments[0].ident);
            let def = items.iter().find_map(|i| match i {
                syn::Item::Struct(s) if names::plain(&s.ident) == name => Some(s),
                _ => None,
            })?;
            let syn::Fields::Named(fields) = &def.fields else {
                return None;
            };
            let inits = fields
                .named
                .iter()
                .map(|f| {
                    let fname = f.ident.as_ref()?;
                    let v = bound_const_value(
                        &f.ty,
                        &quote::quote!(#p32.#fname),
                        &quote::quote!(#p64.#fname),
                        items,
                        aliases,
                        depth + 1,
                    )?;
                    Some(quote::quote!(#fname: #v))
                })
                .collect::<Option<Vec<_>>>()?;
            let ident = &p.path.segments[0].ident;
            Some(quote::quote! { #ident { #(#inits),* } })
        }
        _ => None,
    }
}

fn const_kind(
    ty: &syn::Type,
    aliases: &std::collections::HashMap<String, String>,
) -> Option<String> {
    let syn::Type::Path(p) = ty else { return None };
    let last = names::plain(&p.path.segments.last()?.ident);
    let glam = p
        .path
        .segments
        .iter()
        .any(|s| names::plain(&s.ident) == "glam");
    let resolved = if p.path.segments.len() == 1 {
        if last == "f32" {
            return Some("::lighting_core::bound::B".into());
        }
        aliases.get(&last).cloned()?
    } else if glam {
        last
    } else {
        return None;
    };
    match resolved.as_str() {
        "Vec2" | "Vec3" | "Vec4" => Some(format!("::lighting_core::bound::BVec{}", &resolved[3..])),
        _ => None,
    }
}

/// The bound twin's rewriter; `lb` is the alias of `::lighting_core::bound`.
#[derive(Clone, Copy)]
struct ToBound<'a> {
    lb: &'a str,
}

/// The `f64` (`wide`) or `f32` literal of the decimal `digits` at `span`.
///
/// Built from the value (`str::parse` rounds correctly, as rustc does a
/// literal), which makes the literal without lexing it again; a value
/// beyond the type's range keeps its digits (rustc reports it).
fn float_lit(digits: &str, wide: bool, span: Span) -> proc_macro2::Literal {
    let mut lit = match (wide, digits.parse::<f64>(), digits.parse::<f32>()) {
        (true, Ok(v), _) if v.is_finite() => proc_macro2::Literal::f64_suffixed(v),
        (false, _, Ok(v)) if v.is_finite() => proc_macro2::Literal::f32_suffixed(v),
        _ => {
            let suffix = if wide { "f64" } else { "f32" };
            let digits = float_digits(digits);
            return syn::LitFloat::new(&format!("{digits}{suffix}"), span).token();
        }
    };
    lit.set_span(span);
    lit
}

fn float_digits(d: &str) -> String {
    if d.contains('.') || d.contains('e') || d.contains('E') {
        d.to_string()
    } else {
        format!("{d}.0")
    }
}

/// Whether the first `k` segments are `std`, `core` or `primitive`: a path
/// to a primitive type's module (`std::f32`, `core::primitive::f32`).
fn std_prefix<P>(segments: &syn::punctuated::Punctuated<syn::PathSegment, P>, k: usize) -> bool {
    segments.iter().take(k).all(|s| {
        matches!(
            names::plain(&s.ident).as_str(),
            "std" | "core" | "primitive"
        )
    })
}

/// The path `a::b::c` of `s` (`::a::b::c` when `s` starts with `::`),
/// built from its segments (every caller writes a path of identifiers).
/// Its identifiers take the span of `at` (the path they replace), which
/// resolves as the call site does (a proc macro's call-site hygiene is the
/// user's): an expression that contains the path keeps the model's source
/// location. (`Span::to` of spans from two syntax contexts is the
/// macro's call site, so a comparison `x < f32::MAX` would otherwise name
/// the `#[light_model]` attribute in the flags it raises; `located_at`
/// keeps the context, and with it that fallback.)
fn bound_path(s: &str, at: Span) -> syn::Path {
    let sp = at;
    let mut path = syn::Path {
        leading_colon: s.starts_with("::").then(Default::default),
        segments: syn::punctuated::Punctuated::new(),
    };
    for seg in s.trim_start_matches("::").split("::") {
        path.segments.push(syn::Ident::new(seg, sp).into());
    }
    path
}

fn rewrite_path(path: &mut syn::Path, lb: &str) {
    let segs = names::segments(path);
    if segs.is_empty() {
        return;
    }
    let at = path
        .segments
        .first()
        .map_or_else(Span::call_site, |s| s.ident.span());
    // std::f32::consts::PI
    if let Some(i) = segs
        .windows(2)
        .position(|w| w[0] == "f32" && w[1] == "consts")
    {
        if let Some(name) = segs.get(i + 2) {
            *path = bound_path(&format!("{lb}::consts::{name}"), at);
            return;
        }
    }
    // `f32::MAX`, and the same constant by `std::f32::MAX`,
    // `core::f32::MAX` or `::core::primitive::f32::MAX`.
    let f = segs.iter().position(|s| s == "f32");
    let plain_f32 = f == Some(0) && path.leading_colon.is_none();
    let std_f32 = f.is_some_and(|k| k > 0 && std_prefix(&path.segments, k));
    if let (Some(k), true) = (f, plain_f32 || std_f32) {
        let rest: Vec<String> = segs[k + 1..].to_vec();
        let mut s = format!("{lb}::B");
        for r in rest {
            s.push_str("::");
            s.push_str(&r);
        }
        *path = bound_path(&s, at);
        return;
    }
    if let Some(g) = segs.iter().position(|s| s == "glam") {
        // `glam::f32::Vec3` names `glam::Vec3`.
        let g = if segs.get(g + 1).is_some_and(|s| s == "f32") {
            g + 1
        } else {
            g
        };
        if let Some(item) = segs.get(g + 1) {
            let b = match item.as_str() {
                "Vec2" | "Vec3" | "Vec4" => format!("BVec{}", &item[3..]),
                "vec2" | "vec3" | "vec4" => format!("bvec{}", &item[3..]),
                "Mat2" | "Mat3" | "Mat4" => format!("BMat{}", &item[3..]),
                _ => return,
            };
            let mut s = format!("{lb}::{b}");
            for r in &segs[g + 2..] {
                s.push_str("::");
                s.push_str(r);
            }
            *path = bound_path(&s, at);
        }
    }
}

impl VisitMut for ToBound<'_> {
    /// See `ToF64::visit_signature_mut`.
    fn visit_signature_mut(&mut self, sig: &mut syn::Signature) {
        sig.constness = None;
        visit_mut::visit_signature_mut(self, sig);
    }

    fn visit_path_mut(&mut self, path: &mut syn::Path) {
        visit_mut::visit_path_mut(self, path);
        rewrite_path(path, self.lb);
    }

    fn visit_expr_mut(&mut self, e: &mut syn::Expr) {
        match e {
            // A one-segment path is a local, a constant, a function or an
            // imported name (aliased by the rewritten `use`): never `f32`.
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {}
            syn::Expr::Lit(l) => {
                let digits = match &l.lit {
                    syn::Lit::Float(f) if f.suffix() == "" || f.suffix() == "f32" => {
                        Some(f.base10_digits().to_string())
                    }
                    syn::Lit::Int(i) if i.suffix() == "f32" => Some(i.base10_digits().to_string()),
                    _ => None,
                };
                if let Some(d) = digits {
                    let wide = float_lit(&d, true, l.lit.span());
                    let narrow = float_lit(&d, false, l.lit.span());
                    // The literal's own span: a flag raised by an operation
                    // on it names the model's source line (the alias too:
                    // a call-site token first would make a comparison with
                    // the literal span the attribute, see `bound_path`).
                    // Tokens, not a parsed expression: a call, printed as is.
                    let lb = syn::Ident::new(self.lb, l.lit.span());
                    *e = syn::Expr::Verbatim(
                        quote::quote_spanned!(l.lit.span()=> #lb::B::lit(#wide, #narrow)),
                    );
                }
            }
            syn::Expr::Cast(c) => {
                self.visit_expr_mut(&mut c.expr);
                let target = match &*c.ty {
                    syn::Type::Path(p) => p.path.segments.last().map(|s| names::plain(&s.ident)),
                    _ => None,
                };
                // `4000000000 as u32`: rustc types the literal by the cast;
                // a call would make it an `i32` that overflows.
                // Parentheses vanish in rustc's typing: `(4000000000) as u32`
                // is the same literal.
                let int_lit = matches!(crate::names::peel(&c.expr), syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Int(i), .. }) if i.suffix().is_empty());
                if int_lit && matches!(target.as_deref(), Some("i32" | "u32" | "usize")) {
                    return;
                }
                let f = match target.as_deref() {
                    Some("f32") => "to_b",
                    Some("i32") => "to_i32",
                    Some("u32") => "to_u32",
                    Some("usize") => "to_usize",
                    _ => return,
                };
                let inner = &c.expr;
                let sp = syn::spanned::Spanned::span(&c.as_token);
                let f = syn::Ident::new(f, sp);
                let lb = syn::Ident::new(self.lb, sp);
                *e = syn::Expr::Verbatim(quote::quote_spanned!(sp=> #lb::Cast::#f(#inner)));
            }
            _ => visit_mut::visit_expr_mut(self, e),
        }
    }
}

#[cfg(test)]
mod bound_tests {
    use super::*;
    use quote::quote;

    #[test]
    fn bound_twin_rewrites_literals_types_casts_and_consts() {
        let items: syn::File = syn::parse2(quote! {
            use lighting_core::glam::{Vec3, vec3};
            use std::f32::consts::PI;
            pub const EPS: f32 = 1.0e-4;
            pub const UP: Vec3 = Vec3::Y;
            fn f(a: f32, n: i32) -> f32 { let v = vec3(1.0, 2.0, 3.0); a * 2.0 + n as f32 + f32::MAX + PI + v.x }
        })
        .unwrap();
        let out = bound_twin(&items.items, "__lb");
        let s = quote!(#(#out)*).to_string();
        assert!(
            s.contains("use :: lighting_core :: bound :: BVec3 as Vec3"),
            "{s}"
        );
        assert!(
            s.contains("use :: lighting_core :: bound :: bvec3 as vec3"),
            "{s}"
        );
        assert!(
            s.contains("use :: lighting_core :: bound :: consts :: PI as PI"),
            "{s}"
        );
        assert!(
            s.contains("B :: from_pair (super :: EPS , super :: f64 :: EPS)"),
            "{s}"
        );
        assert!(s.contains("BVec3 :: from_pair (super :: UP"), "{s}");
        assert!(s.contains("__lb :: B :: lit (2f64 , 2f32)"), "{s}");
        assert!(s.contains("__lb :: Cast :: to_b (n)"), "{s}");
        assert!(s.contains("__lb :: B :: MAX"), "{s}");
        assert!(s.contains("a : __lb :: B"), "{s}");
        assert!(s.contains("-> __lb :: B"), "{s}");
    }

    #[test]
    fn the_alias_of_the_bound_module_is_a_name_the_model_leaves_free() {
        let items: syn::File = syn::parse2(quote! {
            use lighting_core::glam::Vec3 as __lb;
            pub fn __lb_() -> f32 { 1.0 }
            pub fn f(x: f32) -> f32 { x }
        })
        .unwrap();
        assert_eq!(bound_alias(&items.items), "__lb__");
        assert_eq!(bound_alias(&items.items[2..]), "__lb");
    }
}
