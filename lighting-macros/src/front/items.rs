//! Module items: uses, structs, consts, functions, and the cycle and recursion checks.

use super::*;

pub(super) fn collect_use(
    tree: &syn::UseTree,
    prefix: &mut Vec<String>,
    cx: &mut ModuleCx,
    errors: &mut Errors,
) {
    match tree {
        syn::UseTree::Path(p) => {
            prefix.push(names::plain(&p.ident));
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

/// The glam items a light model translates, by their glam name.
pub(super) fn glam_item(name: &str) -> Option<Glam> {
    Some(match name {
        "Vec2" => Glam::VecType(2),
        "Vec3" => Glam::VecType(3),
        "Vec4" => Glam::VecType(4),
        "Mat2" => Glam::MatType(2),
        "Mat3" => Glam::MatType(3),
        "Mat4" => Glam::MatType(4),
        "vec2" => Glam::VecFn(2),
        "vec3" => Glam::VecFn(3),
        "vec4" => Glam::VecFn(4),
        "Vec2Swizzles" | "Vec3Swizzles" | "Vec4Swizzles" => Glam::Swizzles,
        _ => return None,
    })
}

pub(super) fn use_leaf(
    ident: &syn::Ident,
    alias: &syn::Ident,
    prefix: &[String],
    cx: &mut ModuleCx,
    errors: &mut Errors,
) {
    let name = names::plain(ident);
    let is_glam = prefix.iter().any(|s| s == "glam");
    let is_consts = prefix.len() >= 2
        && prefix[prefix.len() - 1] == "consts"
        && prefix[prefix.len() - 2] == "f32";
    let glam = glam_item(&name);
    if is_glam {
        match glam {
            Some(g) => {
                cx.glam.insert(alias.to_string(), g);
            }
            None => errors.at(
                Sp::of(ident),
                format!(
                    "glam's `{name}` is not supported in a light model; the glam items it \
                     translates are Vec2, Vec3, Vec4, vec2, vec3, vec4, Mat2, Mat3, Mat4 and the \
                     swizzle traits Vec2Swizzles, Vec3Swizzles and Vec4Swizzles"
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

pub(super) fn lower_struct(s: &syn::ItemStruct, cx: &ModuleCx, errors: &mut Errors) -> Struct {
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
                        .filter_map(|p| p.segments.last().map(|s| names::plain(&s.ident))),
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
                let name = f.ident.as_ref().map(names::plain).unwrap_or_default();
                let wgsl_name = names::wgsl_ident(&name);
                // `r#loop` and `loop_` would both be the WGSL field `loop_`.
                if let Some(other) = fields
                    .iter()
                    .find(|o: &&Field| o.wgsl_name == wgsl_name && o.name != name)
                {
                    errors.at(
                        Sp::of(f),
                        format!(
                            "fields `{name}` and `{}` would both be `{wgsl_name}` in the WGSL \
                             (names that WGSL reserves get a `_` added); rename one of them",
                            other.name
                        ),
                    );
                }
                fields.push(Field {
                    wgsl_name,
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
    let name = names::plain(&s.ident);
    Struct {
        wgsl_name: names::wgsl_ident(&name),
        name,
        doc: docs(&s.attrs),
        fields,
        sp: Sp::of(&s.ident),
        structs: structs.into_iter().collect(),
        pads: Vec::new(),
    }
}

pub(super) fn collect_struct_refs(ty: &Ty, out: &mut BTreeSet<usize>) {
    match ty {
        Ty::Struct(i) => {
            out.insert(*i);
        }
        Ty::Array(e, _) => collect_struct_refs(e, out),
        _ => {}
    }
}

pub(super) fn check_struct_cycles(model: &Model, errors: &mut Errors) {
    pub(super) fn visit(i: usize, model: &Model, stack: &mut Vec<usize>) -> bool {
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

pub(super) fn lower_const(c: &syn::ItemConst, ty: Ty, cx: &ModuleCx, errors: &mut Errors) -> Const {
    check_attrs(&c.attrs, errors);
    let mut f = FnCx::new(cx, Ty::Unit, errors, true);
    // A type already reported wrong: its value would only repeat the error.
    let value = if ty == Ty::Error {
        f.float(0.0, Sp::of(&c.expr))
    } else {
        f.expr(&c.expr, Some(&ty))
    };
    // Casts to `usize` of integers left to Rust's `i32` default
    // (`(1 - 3) as usize`), as in a function.
    f.usize_casts();
    // Float literals Rust leaves at `f64` (`(0.5 + 0.25) as u32`).
    f.float_fallback(
        &Block {
            stmts: Vec::new(),
            tail: Some(value.clone()),
            sp: value.sp,
        },
        "constant",
    );
    let consts = f.deps_consts.iter().copied().collect();
    collect_struct_refs(&ty, &mut f.deps_structs);
    let structs = f.deps_structs.iter().copied().collect();
    let mut value = value;
    f.zonk_expr(&mut value);
    let name = names::plain(&c.ident);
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

pub(super) fn lower_fn(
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
            // `#[cfg]` on a parameter would remove it from the CPU function
            // and not from the WGSL: only the allowed attributes pass.
            super::check_attrs(&pt.attrs, fx.errors);
            let (name, mutable, name_sp) = match &*pt.pat {
                syn::Pat::Ident(pi) if pi.by_ref.is_none() && pi.subpat.is_none() => (
                    names::plain(&pi.ident),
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
            // A slice parameter is the module-scope binding of its name
            // (which no local takes: it is a module name).
            let param_wgsl = if matches!(ty, Ty::Slice(_)) {
                names::wgsl_ident(&name)
            } else {
                fx.fresh.name(&names::wgsl_ident(&name))
            };
            let local_wgsl = if mutable && !matches!(ty, Ty::Slice(_)) {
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
    fx.usize_products();
    fx.usize_casts();
    fx.float_fallback(&body, "function");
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
    let name = names::plain(&sig.ident);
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

pub(super) fn check_recursion(model: &Model, call_sites: &[Vec<(usize, Sp)>], errors: &mut Errors) {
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
