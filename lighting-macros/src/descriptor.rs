//! The `kernels` module (one descriptor per function), written as Rust text.
//!
//! It holds no token of the user's: names, counts, types and WGSL texts,
//! all generated. So it is written as text and lexed by rustc in one call,
//! where building it token by token costs a call into the compiler for
//! every group. A model's descriptors are a good part of its expansion, and
//! every rebuild of the crate writes them again; their text changes only
//! when a function's signature or kernel does (rustc keeps what it checked
//! of them when it does not).
//!
//! Every string from the model goes in as a Rust string literal (`{:?}`),
//! never as code. Every name goes in through [`names::rust_ident_text`].

use std::fmt::Write;

use crate::generated::{Generated, KernelInfo};
use crate::ir::*;
use crate::names;

/// A string as a Rust string literal: `str`'s `Debug` escapes the quote,
/// the backslash and every control character.
fn lit(s: &str) -> String {
    format!("{s:?}")
}

/// The Rust type of a model type, as the descriptors name it (from the
/// `kernels` module: the model's structs are `super::Name`).
pub fn rust_ty(t: &Ty, model: &Model) -> String {
    match t {
        Ty::Bool => "bool".into(),
        Ty::I32 | Ty::IntVar(_) => "i32".into(),
        Ty::U32 => "u32".into(),
        Ty::F32 => "f32".into(),
        Ty::Vec(2) => "::lighting_core::glam::Vec2".into(),
        Ty::Vec(3) => "::lighting_core::glam::Vec3".into(),
        Ty::Vec(_) => "::lighting_core::glam::Vec4".into(),
        Ty::Mat(2) => "::lighting_core::glam::Mat2".into(),
        Ty::Mat(3) => "::lighting_core::glam::Mat3".into(),
        Ty::Mat(_) => "::lighting_core::glam::Mat4".into(),
        Ty::Struct(i) => format!("super::{}", names::rust_ident_text(&model.structs[*i].name)),
        Ty::Array(e, n) => format!("[{}; {n}usize]", rust_ty(e, model)),
        // A kernel's slices travel as vectors (`lighting_core::GpuSlices`).
        Ty::Slice(e) => format!("::std::vec::Vec<{}>", rust_ty(e, model)),
        Ty::Unit | Ty::Never | Ty::Error => "()".into(),
    }
}

/// A kernel's visibility: a private function's kernel is visible where the
/// function is (the module, one level up from `kernels`), not beyond.
fn kernel_vis(v: Option<&syn::Visibility>) -> String {
    match v {
        Some(syn::Visibility::Public(_)) => "pub".into(),
        Some(syn::Visibility::Restricted(r)) => {
            let path: Vec<String> = r
                .path
                .segments
                .iter()
                .map(|s| s.ident.to_string())
                .collect();
            let path = path.join("::");
            match path.split("::").next() {
                Some("crate") => format!("pub(in {path})"),
                Some("super") => format!("pub(in super::{path})"),
                _ => "pub(super)".into(),
            }
        }
        _ => "pub(super)".into(),
    }
}

/// The body of the `kernels` module: the descriptors, their shared texts
/// and types, and one assertion that the shaders read the words the Rust
/// side writes.
pub fn kernels(g: &Generated, items: &[syn::Item], module: &str, twins: bool) -> String {
    if g.kernels.is_empty() {
        return String::new();
    }
    let mut t = String::new();
    // The names the module's own items take, none a function's: the
    // descriptors are named after the functions; `lc` is `::lighting_core`,
    // and no function's name starts with it (the descriptors' types are
    // `{lc}_K{i}`, the shared texts `{lc}_TEXT_{i}`).
    let mut lc = String::from("__lc");
    while g.model.fns.iter().any(|f| f.name.starts_with(&lc)) {
        lc.push('_');
    }
    let _ = writeln!(t, "use ::lighting_core as {lc};");
    // The descriptors hold the table through a function: a constant holding
    // the table itself would be evaluated again (the whole table validated)
    // whenever any item's text changes.
    let _ = writeln!(
        t,
        "#[inline] fn {lc}_items() -> &'static [::lighting_core::Item] {{ super::ITEMS }}"
    );
    // The kernels' texts, each once.
    for (i, text) in g.templates.iter().enumerate() {
        let _ = writeln!(t, "const {lc}_TEXT_{i}: &str = {};", lit(text));
    }
    let mut sigs: Vec<(Vec<Ty>, String)> = Vec::new();
    let mut words: Vec<String> = Vec::new();
    for k in &g.kernels {
        let name = &g.model.fns[k.func].name;
        let vis = items.iter().find_map(|i| match i {
            syn::Item::Fn(f) if syn::ext::IdentExt::unraw(&f.sig.ident) == name => Some(&f.vis),
            _ => None,
        });
        let w = descriptor(
            &g.model,
            k,
            &lc,
            module,
            &kernel_vis(vis),
            twins,
            &mut sigs,
            &mut t,
        );
        // Kernels of one signature assert the same words: once each.
        if !words.contains(&w) {
            words.push(w);
        }
    }
    for (i, (_, ty)) in sigs.iter().enumerate() {
        let _ = writeln!(t, "#[allow(non_camel_case_types)] type {lc}_K{i} = {ty};");
    }
    let _ = writeln!(
        t,
        "const _: () = ::core::assert!({}, \"kernel words differ from the argument and result types' words\");",
        words.join(" && ")
    );
    t
}

/// Writes a kernel's descriptor (and, for a function with slices, its
/// glue) to `t`; returns the condition that its word counts are its
/// types'.
#[allow(clippy::too_many_arguments)]
fn descriptor(
    model: &Model,
    k: &KernelInfo,
    lc: &str,
    module: &str,
    vis: &str,
    twins: bool,
    sigs: &mut Vec<(Vec<Ty>, String)>,
    t: &mut String,
) -> String {
    let f = &model.fns[k.func];
    let name = names::rust_ident_text(&f.name);
    let is_slice = |p: &&Param| matches!(p.ty, Ty::Slice(_));
    let tuple = |tys: Vec<String>| {
        let mut s = String::from("(");
        for ty in tys {
            s.push_str(&ty);
            s.push_str(", ");
        }
        s.push(')');
        s
    };
    let args_ty = tuple(
        f.params
            .iter()
            .filter(|p| !is_slice(p))
            .map(|p| rust_ty(&p.ty, model))
            .collect(),
    );
    let ret_ty = rust_ty(&f.ret, model);
    let (wi, wo) = (k.words_in, k.words_out);
    let OpCounts {
        arith,
        div,
        sqrt,
        exp_log,
        trig,
    } = k.ops;
    let kernel_names: Vec<String> = k.names.iter().map(|n| lit(n)).collect();
    // What every descriptor holds besides its functions (`KernelInfo`'s
    // fields, which `Kernel` also has), by position.
    let info = format!(
        "{lc}::KernelInfo::__of({lc}_items, {}, {}, {lc}_TEXT_{}, &[{}], [{}, {}, {}, {}], \
         [{wi}usize, {wo}usize], [{arith}u32, {div}u32, {sqrt}u32, {exp_log}u32, {trig}u32])",
        lit(module),
        lit(&f.name),
        k.template,
        kernel_names.join(", "),
        lit(&f.wgsl_name),
        lit(&k.entry),
        lit(&k.bench_entry),
        lit(&k.bench_empty_entry),
    );
    let words = format!(
        "(<{args_ty} as ::lighting_core::GpuArgs>::WORDS == {wi}usize \
         && <{ret_ty} as ::lighting_core::GpuValue>::WORDS == {wo}usize)"
    );
    let slice_tys: Vec<String> = f
        .params
        .iter()
        .filter(is_slice)
        .map(|p| rust_ty(&p.ty, model))
        .collect();
    if slice_tys.is_empty() {
        // The descriptor holds the model's function and twins themselves
        // (`GpuArgs::Fn` is the function type of the parameters), built by
        // the descriptor's type, named once per signature: the
        // constructor's type arguments turn the functions into its
        // function pointers.
        let key: Vec<Ty> = f
            .params
            .iter()
            .map(|p| p.ty.clone())
            .chain([f.ret.clone()])
            .collect();
        let at = match sigs.iter().position(|(k, _)| *k == key) {
            Some(at) => at,
            None => {
                sigs.push((key, format!("::lighting_core::Kernel<{args_ty}, {ret_ty}>")));
                sigs.len() - 1
            }
        };
        let value = if twins {
            format!(
                "{lc}_K{at}::__with_twins({info}, super::{name}, super::f64::{name}, super::__bound::{name})"
            )
        } else {
            format!("{lc}_K{at}::__new({info}, super::{name})")
        };
        let _ = writeln!(
            t,
            "#[doc = {}]\n{vis} const {name}: ::lighting_core::Kernel<{args_ty}, {ret_ty}> = {value};",
            lit(&format!("Kernel descriptor of `{module}::{}`.", f.name)),
        );
        return words;
    }
    // A function with slices takes them first in its glue (`s`), in the
    // world of each twin. The call's arguments go in the signature's
    // order: slices from `s` (`&s.k`, a `&Vec<T>` that derefs to the
    // `&[T]` parameter), the rest from the argument tuple `a`.
    let bindings: Vec<String> = f
        .params
        .iter()
        .filter(is_slice)
        .map(|p| {
            let b = model
                .bindings
                .iter()
                .position(|b| b.wgsl_name == p.wgsl_name)
                // The front end makes every slice parameter a binding of
                // its own name: a slice without one would read another's
                // buffer, so this is loud, never binding 0.
                .expect("every slice parameter is one of the model's storage bindings");
            format!("{b}u32")
        })
        .collect();
    let (mut ns, mut na) = (0usize, 0usize);
    let call_args: Vec<String> = f
        .params
        .iter()
        .map(|p| {
            if matches!(p.ty, Ty::Slice(_)) {
                ns += 1;
                format!("&s.{}", ns - 1)
            } else {
                na += 1;
                format!("a.{}", na - 1)
            }
        })
        .collect();
    let call_args = call_args.join(", ");
    let slices_ty = tuple(slice_tys);
    let (cpu, reference, bound) = (
        format!("{lc}_cpu_{}", f.name),
        format!("{lc}_f64_{}", f.name),
        format!("{lc}_bound_{}", f.name),
    );
    let twin_fields = if twins {
        format!("reference: ::core::option::Option::Some({reference}), bound: ::core::option::Option::Some({bound}),")
    } else {
        "reference: ::core::option::Option::None, bound: ::core::option::Option::None,".into()
    };
    let _ = writeln!(
        t,
        "#[doc = {}]\n{vis} const {name}: ::lighting_core::SliceKernel<{slices_ty}, {args_ty}, {ret_ty}> = \
         ::lighting_core::SliceKernel {{ info: {info}, bindings: &[{}], cpu: {cpu}, {twin_fields} }};",
        lit(&format!(
            "Kernel descriptor of `{module}::{}`, which takes slices: give them with `.with(..)`.",
            f.name
        )),
        bindings.join(", "),
    );
    // `#[inline]`: compiled where a kernel is used, not in every crate that
    // defines a model (the twins they call are `#[inline]` too).
    let _ = writeln!(
        t,
        "#[allow(non_snake_case, unused_variables)] #[inline] \
         fn {cpu}(s: &{slices_ty}, a: {args_ty}) -> {ret_ty} {{ super::{name}({call_args}) }}"
    );
    if twins {
        let _ = writeln!(
            t,
            "#[allow(non_snake_case, unused_variables)] #[inline] \
             fn {reference}(s: &<{slices_ty} as ::lighting_core::GpuSlices>::Wide, \
             a: <{args_ty} as ::lighting_core::GpuArgs>::Wide) -> <{ret_ty} as ::lighting_core::GpuValue>::Wide \
             {{ super::f64::{name}({call_args}) }}\n\
             #[allow(non_snake_case, unused_variables)] #[inline] \
             fn {bound}(s: &<{slices_ty} as ::lighting_core::GpuSlices>::Bound, \
             a: <{args_ty} as ::lighting_core::GpuArgs>::Bound) -> <{ret_ty} as ::lighting_core::GpuValue>::Bound \
             {{ super::__bound::{name}({call_args}) }}"
        );
    }
    words
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn strings_go_in_as_literals_whatever_they_hold() {
        for s in [
            "plain",
            "a \"quoted\" word",
            "back\\slash",
            "\"); panic!(\"",
            "line\nbreak\r\ttab\0nul",
            "*/ // /* \u{7f} \u{200b} é ∞",
            "r#\"raw\"#",
        ] {
            let parsed: syn::LitStr = syn::parse_str(&lit(s)).expect("a string literal");
            assert_eq!(parsed.value(), s);
        }
    }

    #[test]
    fn keywords_are_raw_and_what_no_identifier_takes_is_refused() {
        assert_eq!(names::rust_ident_text("attenuation"), "attenuation");
        assert_eq!(names::rust_ident_text("loop"), "r#loop");
        assert_eq!(names::rust_ident_text("gen"), "r#gen");
        for bad in ["self", "Self", "super", "crate", "_", ""] {
            assert_eq!(names::rust_ident_text(bad), "__invalid", "{bad}");
        }
    }

    /// The `kernels` module of a model, parsed as Rust.
    fn kernels_of(model: proc_macro2::TokenStream, twins: bool) -> (String, syn::File) {
        let module: syn::ItemMod = syn::parse2(model).expect("a module");
        let items = module.content.map(|c| c.1).unwrap_or_default();
        let mut errors = crate::span::Errors::default();
        let g = crate::expand::generate("m", &items, &mut errors).expect("translates");
        let text = kernels(&g, &items, "m", twins);
        let file = syn::parse_file(&text).unwrap_or_else(|e| panic!("{e}:\n{text}"));
        (text, file)
    }

    #[test]
    fn the_descriptors_are_rust_with_raw_names_shared_types_and_slice_glue() {
        let (text, file) = kernels_of(
            quote! {
                mod m {
                    use glam::Vec3;
                    pub fn r#loop(r#in: f32) -> f32 { r#in * 2.0 }
                    pub(crate) fn twice(x: f32) -> f32 { x + x }
                    fn hidden(v: Vec3) -> f32 { v.x }
                    pub fn pick(v: &[f32], i: u32) -> f32 { v[i as usize] }
                }
            },
            true,
        );
        assert!(
            text.contains(
                "pub const r#loop: ::lighting_core::Kernel<(f32, ), f32> = __lc_K0::__with_twins("
            ),
            "{text}"
        );
        assert!(
            text.contains("super::r#loop, super::f64::r#loop, super::__bound::r#loop)"),
            "{text}"
        );
        // One type per signature: `loop` and `twice` share it.
        assert!(
            text.contains(
                "pub(in crate) const twice: ::lighting_core::Kernel<(f32, ), f32> = __lc_K0::"
            ),
            "{text}"
        );
        assert!(text.contains("pub(super) const hidden: ::lighting_core::Kernel<(::lighting_core::glam::Vec3, ), f32> = __lc_K1::"), "{text}");
        assert_eq!(text.matches("type __lc_K").count(), 2, "{text}");
        // The slice kernel's glue calls the function with `&s.0` first.
        assert!(text.contains("fn __lc_cpu_pick(s: &(::std::vec::Vec<f32>, ), a: (u32, )) -> f32 { super::pick(&s.0, a.0) }"), "{text}");
        assert!(
            text.contains("reference: ::core::option::Option::Some(__lc_f64_pick)"),
            "{text}"
        );
        // Descriptors, their types, the texts, glue and one assertion.
        let consts = file
            .items
            .iter()
            .filter(|i| matches!(i, syn::Item::Const(c) if c.ident != "_" && !c.ident.to_string().contains("TEXT")))
            .count();
        assert_eq!(consts, 4);
        assert_eq!(text.matches("::core::assert!(").count(), 1);
        let (without, _) = kernels_of(quote! { mod m { pub fn f(x: f32) -> f32 { x } } }, false);
        assert!(
            without.contains("__lc_K0::__new(") && !without.contains("f64"),
            "{without}"
        );
    }

    #[test]
    fn the_alias_of_lighting_core_is_a_prefix_no_function_takes() {
        let (text, _) = kernels_of(
            quote! { mod m { pub fn __lc_x(x: f32) -> f32 { x } pub fn __lc_(x: f32) -> f32 { x } } },
            true,
        );
        assert!(text.contains("use ::lighting_core as __lc__;"), "{text}");
        assert!(text.contains("type __lc___K0"), "{text}");
    }
}
