//! Expansion: assembles the output of `#[light_model]`.
//!
//! The user's items come out unchanged; beside them go `WGSL`, the f64 twin,
//! the item table and the kernel descriptors. On any error the user's items
//! are still emitted, with stubs for the generated names, so the build shows
//! the real errors and no cascade of "cannot find" errors.

use proc_macro2::{Span, TokenStream};
use quote::{format_ident, quote, quote_spanned};
use syn::ext::IdentExt;

use crate::back::{self, Frag};
use crate::descriptor;
use crate::front;
use crate::ir::*;
use crate::layout::StructLayout;
use crate::names::{self, Fresh, Helper, Pad};
use crate::span::{Errors, Sp};
use crate::twin;
use crate::valid;

mod kernel;
mod pending;
mod structs;
mod table;

use kernel::*;
use pending::*;
use structs::*;
use table::*;

/// Expands `#[light_model]`. `twins`: whether models get their f64 and
/// error-bound twins without asking (`#[light_model(twins)]` always does).
/// Generated text is lexed by `proc_macro2` (the tests' entry).
#[cfg(test)]
pub fn light_model(args: TokenStream, item: TokenStream, twins: bool) -> TokenStream {
    light_model_with(args, item, twins, |text| {
        text.parse::<TokenStream>().map_err(|e| e.to_string())
    })
}

/// Turns generated Rust text into tokens (see `descriptor`).
pub type Lex = fn(&str) -> Result<TokenStream, String>;

/// [`light_model`], lexing generated text with `lex`: the compiler's own
/// lexer in the macro (text this crate writes needs no second lexer to
/// check it first, which `proc_macro2`'s parse runs), `proc_macro2`'s in
/// tests.
pub fn light_model_with(
    args: TokenStream,
    item: TokenStream,
    twins: bool,
    lex: Lex,
) -> TokenStream {
    match expand(args, item, twins, lex) {
        Ok(t) => t,
        Err(e) => e.to_compile_error(),
    }
}

pub use crate::generated::{Generated, ItemInfo, KernelInfo};

fn expand(args: TokenStream, item: TokenStream, twins: bool, lex: Lex) -> syn::Result<TokenStream> {
    // The one argument: `twins`, for a model whose own crate uses its twins
    // whatever the features.
    let twins = match syn::parse2::<Option<syn::Ident>>(args.clone()) {
        Ok(None) => twins,
        Ok(Some(i)) if i == "twins" => true,
        _ => {
            return Err(syn::Error::new_spanned(
                args,
                "#[light_model] takes no arguments but `twins` (`#[light_model(twins)]`: \
                 the f64 and error-bound twins even without lighting-core's `twins` feature)",
            ))
        }
    };
    let (module, written) =
        match syn::parse::Parser::parse2(parse_module, item.clone()) {
            Ok(m) => m,
            Err(_) => return Err(syn::Error::new_spanned(
                item,
                "#[light_model] goes on an inline module: `#[light_model] pub mod name { ... }`",
            )),
        };
    let Some((_, items)) = &module.content else {
        return Err(syn::Error::new_spanned(
            &module,
            "#[light_model] needs the module's items inline: `mod name { ... }`, not `mod name;`",
        ));
    };
    let mut errors = Errors::default();
    let Some((generated, pending)) = start(&module.ident.to_string(), items, &mut errors) else {
        return Ok(emit(&module, items, &written, None, twins, errors, lex));
    };
    // The expansion is written while naga validates; it is kept only if
    // the WGSL validated.
    let tokens = emit(
        &module,
        items,
        &written,
        Some(&generated),
        twins,
        Errors::default(),
        lex,
    );
    pending.finish(&mut errors);
    if errors.is_empty() {
        Ok(tokens)
    } else {
        Ok(emit(&module, items, &written, None, twins, errors, lex))
    }
}

/// Parses `mod name { items }` as syn's `ItemMod` does, and keeps the tokens
/// of each item as written: the expansion gives them back as they came
/// (writing syn's tree out again would make every token anew).
fn parse_module(input: syn::parse::ParseStream) -> syn::Result<(syn::ItemMod, Vec<TokenStream>)> {
    let mut attrs = input.call(syn::Attribute::parse_outer)?;
    let vis: syn::Visibility = input.parse()?;
    let unsafety: Option<syn::Token![unsafe]> = input.parse()?;
    let mod_token: syn::Token![mod] = input.parse()?;
    let ident: syn::Ident = input.call(syn::Ident::parse_any)?;
    let lookahead = input.lookahead1();
    let (mut content, mut semi, mut written) = (None, None, Vec::new());
    if lookahead.peek(syn::Token![;]) {
        semi = Some(input.parse()?);
    } else if lookahead.peek(syn::token::Brace) {
        let body;
        let brace = syn::braced!(body in input);
        attrs.extend(body.call(syn::Attribute::parse_inner)?);
        let mut items = Vec::new();
        while !body.is_empty() {
            let begin = body.cursor();
            items.push(body.parse::<syn::Item>()?);
            let end = body.cursor();
            let mut tokens = TokenStream::new();
            let mut c = begin;
            while c != end {
                let Some((tt, next)) = c.token_tree() else {
                    break;
                };
                tokens.extend([tt]);
                c = next;
            }
            written.push(tokens);
        }
        content = Some((brace, items));
    } else {
        return Err(lookahead.error());
    }
    let module = syn::ItemMod {
        attrs,
        vis,
        unsafety,
        mod_token,
        ident,
        content,
        semi,
    };
    Ok((module, written))
}

/// Runs the pipeline on a module's items: lower, write WGSL, validate.
#[cfg(test)]
pub fn generate(module_name: &str, items: &[syn::Item], errors: &mut Errors) -> Option<Generated> {
    let (generated, pending) = start(module_name, items, errors)?;
    pending.finish(errors);
    errors.is_empty().then_some(generated)
}

/// [`generate`] up to validation, which it starts (see [`Pending`]).
pub fn start(
    module_name: &str,
    items: &[syn::Item],
    errors: &mut Errors,
) -> Option<(Generated, Pending)> {
    let mut model = front::lower(items, errors);
    if !errors.is_empty() {
        return None;
    }
    let layouts = crate::layout::layout(&mut model, errors);
    if !errors.is_empty() {
        return None;
    }
    let infos = item_table(&model);
    let (wgsl, spans) = join(module_name, &infos, None);
    let mut texts: Vec<(String, Ranges, Sp)> = model
        .structs
        .iter()
        .enumerate()
        .map(|(si, s)| {
            let text = round_trip_shader(&model, &layouts, &infos, si).0;
            (text, Vec::new(), s.sp)
        })
        .collect();
    // The model's items and every kernel's entry points in one module: one
    // parse and one validation for all of them (the module comes first, so
    // an error in it is the one naga reports, under the model's tokens). Each kernel ships its
    // own shader (the items it needs, the bindings, its entry points and
    // helpers: the same text, piece for piece), so a pipeline compiles only
    // what its function uses.
    let taken: Vec<String> = infos.iter().map(|i| i.wgsl_name.clone()).collect();
    let mut module_names = Fresh::with_taken(&taken);
    let io = KernelIo {
        input: module_names.name("kernel_in"),
        output: module_names.name("kernel_out"),
        count: module_names.name("kernel_count"),
    };
    let bindings = format!(
        "\n// Kernel bindings: arguments and results as 32-bit words.\n\
         @group(0) @binding(0) var<storage, read> {}: array<u32>;\n\
         @group(0) @binding(1) var<storage, read_write> {}: array<u32>;\n\
         @group(0) @binding(2) var<uniform> {}: vec4<u32>;\n",
        io.input, io.output, io.count
    );
    let mut all = wgsl.clone();
    all.push_str(&bindings);
    let helpers = std::cell::RefCell::new(Vec::new());
    let mut kernel_spans = spans.clone();
    let mut kernels = Vec::new();
    // Kernels of functions with the same argument and result types are the
    // same text up to the kernel's own names and the callee's (`$0`, `$1`,
    // ..: `template_of`). A template holds every type the kernel writes and
    // the arity of the call, and nothing in the subset is valid in one
    // calling context and not in another (no derivatives, barriers or
    // workgroup memory): one kernel of each template is validated, and
    // stands for the others. Each template is emitted once.
    let mut templates: Vec<String> = Vec::new();
    for (fi, f) in model.fns.iter().enumerate() {
        let first_helper = helpers.borrow().len();
        let mut chunk = String::new();
        if let Some(mut k) = kernel(
            &model,
            &layouts,
            fi,
            &mut module_names,
            &io,
            &helpers,
            &mut chunk,
        ) {
            for h in &helpers.borrow()[first_helper..] {
                chunk.push('\n');
                chunk.push_str(h);
            }
            k.own_names
                .extend((first_helper..helpers.borrow().len()).map(|i| format!("rs_load_{i}")));
            let (template, names) = template_of(&format!("{bindings}{chunk}"), &k.own_names);
            k.template = match templates.iter().position(|t| *t == template) {
                Some(t) => t,
                None => {
                    kernel_spans.push((all.len(), all.len() + chunk.len(), f.name_sp));
                    all.push_str(&chunk);
                    templates.push(template);
                    templates.len() - 1
                }
            };
            k.names = names;
            kernels.push(k);
        }
    }
    texts.push((all, kernel_spans, Sp::call_site()));
    let generated = Generated {
        model,
        layouts,
        items: infos,
        wgsl,
        kernels,
        templates,
    };
    Some((generated, Pending::new(texts)))
}

fn emit(
    module: &syn::ItemMod,
    items: &[syn::Item],
    written: &[TokenStream],
    g: Option<&Generated>,
    twins: bool,
    errors: Errors,
    lex: Lex,
) -> TokenStream {
    let attrs: Vec<&syn::Attribute> = module
        .attrs
        .iter()
        .filter(|a| matches!(a.style, syn::AttrStyle::Outer))
        .collect();
    let inner_attrs: Vec<&syn::Attribute> = module
        .attrs
        .iter()
        .filter(|a| !matches!(a.style, syn::AttrStyle::Outer))
        .collect();
    let vis = &module.vis;
    let ident = &module.ident;
    let unsafety = &module.unsafety;
    // Model functions are called per pixel and per light from other crates:
    // `#[inline]` lets them inline there as if written in place (the user's
    // own inline attribute, if any, wins). Nothing else changes: the items
    // go out as the tokens they came in.
    let has_inline = |attrs: &[syn::Attribute]| attrs.iter().any(|a| a.path().is_ident("inline"));
    let needs_inline = |i: &syn::Item| matches!(i, syn::Item::Fn(f) if !has_inline(&f.attrs));
    let user_items: Vec<TokenStream> = items
        .iter()
        .zip(written)
        .map(|(i, w)| {
            if needs_inline(i) {
                quote!(#[inline] #w)
            } else {
                w.clone()
            }
        })
        .collect();
    // The twins are derived from code that translated; after an error they
    // would only add misleading errors about types the user never wrote.
    // Without the functions' twins (no `twins` feature) the crate compiles
    // only what an application runs: the functions, the WGSL, the kernels;
    // the twins of structs and constants stay (the structs' `GpuValue`
    // names them).
    let without_fns: Vec<syn::Item>;
    let twin_input = if twins {
        items
    } else {
        without_fns = items
            .iter()
            .filter(|i| !matches!(i, syn::Item::Fn(_)))
            .cloned()
            .collect();
        &without_fns
    };
    // The bound twin's alias of `::lighting_core::bound` (see `bound_twin`).
    let lb = twin::bound_alias(items);
    let (mut twin_items, mut bound_items) = match g {
        Some(_) => (twin::twin(twin_input), twin::bound_twin(twin_input, &lb)),
        None => (Vec::new(), Vec::new()),
    };
    // The twins are written from the tree, `#[inline]` added as on the
    // user's functions.
    let inline: syn::Attribute = syn::parse_quote!(#[inline]);
    for i in twin_items.iter_mut().chain(&mut bound_items) {
        if let syn::Item::Fn(f) = i {
            if !has_inline(&f.attrs) {
                f.attrs.push(inline.clone());
            }
        }
    }
    let compile_errors = errors.into_error().map(|e| e.to_compile_error());
    let mod_name = ident.to_string();
    let lb = format_ident!("{}", lb);

    let structs = match g {
        Some(g) => struct_tokens(g, items, &mod_name),
        None => quote!(),
    };
    let (wgsl, table, kernels) = match g {
        Some(g) => {
            let wgsl = &g.wgsl;
            let module_name = names::plain(ident);
            // The table is written as tokens: its text changes with every
            // edit of an item, and a table lexed from text (a source file
            // of its own, new at every edit) made rustc check more again.
            let entries = g.items.iter().map(|i| {
                let module_name = &module_name;
                let name = &i.name;
                let wname = &i.wgsl_name;
                let kind = format_ident!("{}", i.kind);
                let text = text_lit(&i.text.text, lex);
                let deps = &i.deps;
                quote! {
                    ::lighting_core::Item {
                        module: #module_name,
                        name: #name,
                        wgsl_name: #wname,
                        kind: ::lighting_core::ItemKind::#kind,
                        wgsl: #text,
                        deps: &[#(#deps),*],
                    }
                }
            });
            let table = quote! {
                /// The item table: every item's WGSL and what it depends on.
                pub const ITEMS: &[::lighting_core::Item] = &[#(#entries),*];
            };
            // The descriptors are written as text and lexed once (see
            // `descriptor`).
            let kernels: TokenStream = lex(&descriptor::kernels(g, items, &mod_name, twins))
                .unwrap_or_else(|e| {
                    syn::Error::new(
                        Span::call_site(),
                        format!("the generated kernel descriptors do not lex: {e}"),
                    )
                    .to_compile_error()
                });
            let wgsl = text_lit(wgsl, lex);
            (quote!(#wgsl), table, kernels)
        }
        None => (
            quote!(""),
            quote! { pub const ITEMS: &[::lighting_core::Item] = &[]; },
            quote!(),
        ),
    };
    let doc_wgsl = format!(
        "The WGSL of light model `{mod_name}`: every item translated from its Rust source, \
         parsed and validated by naga at compile time."
    );
    // A user item that takes a generated name has its own error already; the
    // generated item is left out so rustc adds no duplicate-name error.
    let user_names: Vec<String> = items.iter().filter_map(names::item_name).collect();
    let unless_taken = |name: &str, tokens: TokenStream| {
        if user_names.iter().any(|n| n == name) {
            quote!()
        } else {
            tokens
        }
    };
    let wgsl_item = unless_taken(
        "WGSL",
        quote! {
            #[doc = #doc_wgsl]
            pub const WGSL: &str = #wgsl;
        },
    );
    let table = unless_taken("ITEMS", table);
    let structs = unless_taken("gpu", structs);
    let f64_item = unless_taken(
        "f64",
        quote! {
            /// The f64 twin of every item (`f32 -> f64`, `VecN -> DVecN`): the
            /// reference for accuracy measurements.
            #[allow(dead_code, missing_docs, unused_imports, unused_mut, unused_variables, clippy::all, clippy::pedantic)]
            pub mod f64 {
                #(#twin_items)*
            }
        },
    );
    let bound_item = unless_taken(
        "__bound",
        quote! {
            /// The error-bound twin of every item (see `lighting_core::bound`):
            /// first-order bounds on the CPU, GPU and f64 errors of each result.
            #[doc(hidden)]
            #[allow(dead_code, missing_docs, unused_imports, unused_mut, unused_variables, unused_parens, clippy::all, clippy::pedantic)]
            pub mod __bound {
                use ::lighting_core::bound as #lb;
                #(#bound_items)*
            }
        },
    );
    // The kernels name the item table: without it (a user item took the
    // name, an error already) they are left out too.
    let kernels = unless_taken("ITEMS", kernels);
    let kernels_item = unless_taken(
        "kernels",
        quote! {
            /// One descriptor per function: its compute-shader wrapper, its CPU
            /// function and its f64 twin, for evaluation on a GPU.
            #[allow(non_upper_case_globals, clippy::all)]
            pub mod kernels {
                #kernels
            }
        },
    );
    quote! {
        #(#attrs)*
        #vis #unsafety mod #ident {
            #(#inner_attrs)*
            #(#user_items)*

            #compile_errors

            #wgsl_item

            #table

            #structs

            #f64_item

            #bound_item

            #kernels_item
        }
    }
}

/// A string literal of generated text (WGSL), written raw (`r#"..."#`)
/// and lexed by `lex` (the compiler's lexer, in one step), where
/// `Literal::string` escapes the text character by character on the way.
/// Text with a carriage return, which a raw string cannot hold, is escaped.
fn text_lit(s: &str, lex: Lex) -> TokenStream {
    if !s.contains('\r') {
        let mut hashes = String::from("#");
        while s.contains(&format!("\"{hashes}")) {
            hashes.push('#');
        }
        if let Ok(t) = lex(&format!("r{hashes}\"{s}\"{hashes}")) {
            return t;
        }
    }
    quote!(#s)
}

/// A type without the parentheses and invisible groups (`macro_rules!`
/// `$t:ty`) that the front end also looks through.
fn strip_type(t: &syn::Type) -> &syn::Type {
    match t {
        syn::Type::Paren(p) => strip_type(&p.elem),
        syn::Type::Group(g) => strip_type(&g.elem),
        _ => t,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_text_goes_out_as_a_literal_of_the_same_value() {
        let lex: Lex = |t| t.parse::<TokenStream>().map_err(|e| e.to_string());
        for s in [
            "fn f() {}",
            "a \"# b",
            "a \"## b \"# c",
            "ends with \"",
            "carriage\r\nreturn",
            "back\\slash \\n not an escape",
            "",
        ] {
            let tokens = text_lit(s, lex);
            let lit: syn::LitStr = syn::parse2(tokens).expect("one string literal");
            assert_eq!(lit.value(), s);
        }
    }
    use quote::quote;

    fn gen(tokens: TokenStream) -> Result<Generated, String> {
        let module: syn::ItemMod = syn::parse2(tokens).map_err(|e| e.to_string())?;
        let items = module.content.map(|c| c.1).unwrap_or_default();
        let mut errors = Errors::default();
        let g = generate("m", &items, &mut errors);
        match errors.into_error() {
            Some(e) => Err(e
                .into_iter()
                .map(|e| e.to_string())
                .collect::<Vec<_>>()
                .join("\n")),
            None => g.ok_or_else(|| "no output".to_string()),
        }
    }

    #[test]
    fn attenuation_translates_and_validates() {
        let g = gen(quote! {
            mod m {
                pub const EPS: f32 = 1.0e-4;
                pub fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 { 1.0 / (q * d * d + l * d + c) }
            }
        })
        .expect("translates");
        assert!(
            g.wgsl
                .contains("fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32"),
            "{}",
            g.wgsl
        );
        assert!(g.wgsl.contains("const EPS: f32 = 0.0001f;"), "{}", g.wgsl);
        assert_eq!(g.kernels.len(), 1);
        assert_eq!(g.kernels[0].words_in, 4);
        assert_eq!(g.kernels[0].ops.div, 1);
    }

    #[test]
    fn operation_counts_of_a_call_graph_with_many_paths_are_computed_once_per_function() {
        // 20 layers of 4 functions, each calling all 4 of the next layer
        // and doing one addition: 4^19 paths from a first-layer function,
        // which a walk of every path would take hours over. A function of
        // layer k counts 1 + 4 * (the next layer's count), so the first
        // layer's is (4^20 - 1) / 3, more than a u32 holds: the count
        // saturates.
        let (layers, width) = (20usize, 4usize);
        let mut src = String::from("mod m {");
        for k in 0..layers {
            for j in 0..width {
                let body = if k + 1 == layers {
                    "x + 1.0".to_string()
                } else {
                    let calls: Vec<String> =
                        (0..width).map(|i| format!("f{}_{i}(x)", k + 1)).collect();
                    format!("x + ({})", calls.join(" * "))
                };
                src.push_str(&format!("pub fn f{k}_{j}(x: f32) -> f32 {{ {body} }}"));
            }
        }
        src.push('}');
        // (A walk of every path would not finish: the test would hang.)
        let g = gen(src.parse().expect("tokens")).expect("translates");
        let ops = |name: &str| {
            let k = g
                .kernels
                .iter()
                .find(|k| g.model.fns[k.func].name == name)
                .expect("a kernel");
            k.ops.arith
        };
        // The last layer: one addition. The one before: 1 + 3 products +
        // 4 callees of 1 each.
        assert_eq!(ops("f19_0"), 1);
        assert_eq!(ops("f18_0"), 1 + 3 + 4);
        // Layer k: a(k) = 4 + 4 a(k+1), checked where it still fits.
        let mut a = 1u64;
        for k in (0..layers - 1).rev() {
            a = 4 + 4 * a;
            let want = u32::try_from(a).unwrap_or(u32::MAX);
            assert_eq!(
                u64::from(ops(&format!("f{k}_3"))),
                u64::from(want),
                "layer {k}"
            );
        }
        assert_eq!(ops("f0_0"), u32::MAX);
    }

    #[test]
    fn errors_are_collected() {
        let err = gen(quote! {
            mod m {
                pub fn a(x: f64) -> f32 { let c = |y| y; 1.0 }
                pub fn b(x: &f32) -> f32 { println!("hi"); 1.0 }
            }
        })
        .err()
        .unwrap_or_default();
        assert!(err.contains("f64"), "{err}");
        assert!(err.contains("closures"), "{err}");
        assert!(err.contains("references"), "{err}");
        assert!(err.contains("macros"), "{err}");
    }

    #[test]
    fn recursion_is_rejected() {
        let err = gen(quote! {
            mod m {
                pub fn a(x: f32) -> f32 { b(x) }
                pub fn b(x: f32) -> f32 { if x > 0.0 { a(x - 1.0) } else { x } }
            }
        })
        .err()
        .unwrap_or_default();
        assert!(err.contains("recursion"), "{err}");
    }

    #[test]
    fn integer_literals_take_their_type_from_use() {
        let g = gen(quote! {
            mod m {
                pub fn f(n: u32) -> u32 { let mut acc = 0; for i in 0..n { acc += i; } acc }
            }
        })
        .expect("translates");
        assert!(g.wgsl.contains("var acc: u32 = 0u;"), "{}", g.wgsl);
        assert!(g.wgsl.contains("for (var i: u32 = 0u;"), "{}", g.wgsl);
    }

    #[test]
    fn shadowing_gets_unique_wgsl_names() {
        let g = gen(quote! {
            mod m {
                pub fn f(x: f32) -> f32 { let y = x * 2.0; let y = y + 1.0; let length = y; length }
            }
        })
        .expect("translates");
        assert!(g.wgsl.contains("let y_1: f32"), "{}", g.wgsl);
        assert!(g.wgsl.contains("let length_: f32"), "{}", g.wgsl);
    }

    #[test]
    fn if_expressions_in_operands_are_hoisted() {
        let g = gen(quote! {
            mod m {
                pub fn f(x: f32) -> f32 { 1.0 + if x > 0.0 { x } else { -x } }
            }
        })
        .expect("translates");
        assert!(g.wgsl.contains("var tmp: f32;"), "{}", g.wgsl);
    }

    /// What `lighting_core`'s `fill_names` does with a template.
    fn fill(template: &str, names: &[String]) -> String {
        let mut out = template.to_string();
        // Highest index first, so `$1` does not eat the start of `$10`.
        for (k, n) in names.iter().enumerate().rev() {
            out = out.replace(&format!("${k}"), n);
        }
        out
    }

    #[test]
    fn templates_replace_whole_identifiers_only() {
        let own: Vec<String> = ["f", "größe", "k_1"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let text = "fn f(größe: f32) -> f32 { return f_2(größe) + k_1 + k_10 + größer; } // f";
        let (t, names) = template_of(text, &own);
        assert_eq!(
            t,
            "fn $0($1: f32) -> f32 { return f_2($1) + $2 + k_10 + größer; } // $0"
        );
        assert_eq!(names, ["f", "größe", "k_1"]);
        assert_eq!(fill(&t, &names), text);
        // Twelve names: `$10` and `$11` are not `$1` followed by a digit.
        let own: Vec<String> = (0..12).map(|i| format!("n{i}")).collect();
        let text = own.join(" + ");
        let (t, names) = template_of(&text, &own);
        assert!(t.ends_with("$10 + $11"), "{t}");
        assert_eq!(fill(&t, &names), text);
    }

    #[test]
    fn kernels_of_one_signature_share_a_template_that_gives_each_text_back() {
        let g = gen(quote! {
            mod m {
                use glam::Vec3;
                pub fn a(x: f32, v: Vec3) -> f32 { x * v.x }
                pub fn b(y: f32, w: Vec3) -> f32 { y + w.y }
                pub fn c(x: f32, v: Vec3) -> Vec3 { v * x }
                pub fn d(a: [f32; 8]) -> f32 { a[7] }
                pub fn e(a: [f32; 8]) -> f32 { a[0] }
            }
        })
        .expect("translates");
        let k = |name: &str| {
            g.kernels
                .iter()
                .find(|k| g.model.fns[k.func].name == name)
                .expect("kernel")
        };
        assert_eq!(k("a").template, k("b").template);
        assert_ne!(k("a").template, k("c").template);
        // Long arrays bring helpers of their own (`rs_load_N`): named too.
        assert_eq!(k("d").template, k("e").template);
        assert_eq!(g.templates.len(), 3);
        for name in ["a", "b", "c", "d", "e"] {
            let k = k(name);
            let text = fill(&g.templates[k.template], &k.names);
            assert!(!text.contains('$'), "{text}");
            assert!(text.contains(&format!("fn {}(", k.entry)), "{text}");
            assert!(text.contains(&format!("return {name}(")), "{text}");
            // Each text is what the kernel generator wrote for this function.
            let (again, names) = template_of(&text, &k.own_names);
            assert_eq!((&again, &names), (&g.templates[k.template], &k.names));
        }
    }

    #[test]
    fn without_twins_the_functions_have_none_and_the_structs_keep_theirs() {
        let model = quote! {
            mod m {
                #[derive(Clone, Copy, Debug)]
                pub struct S { pub x: f32 }
                pub const K: f32 = 2.0;
                pub fn f(s: S) -> f32 { s.x * K }
                pub fn g(v: &[f32], i: u32) -> f32 { v[i as usize] }
            }
        };
        let words = |t: TokenStream| t.to_string().replace(' ', "");
        let without = words(light_model(TokenStream::new(), model.clone(), false));
        let with = words(light_model(TokenStream::new(), model.clone(), true));
        // The twins of the functions are not written; those of the struct
        // and the constant are (the struct's `GpuValue` names them).
        assert!(with.contains("pubfnf(s:S)->f64"), "{with}");
        assert!(!without.contains("pubfnf(s:S)->f64"), "{without}");
        assert!(without.contains("pubmodf64{"), "{without}");
        assert!(without.contains("pubconstK:f64"), "{without}");
        assert!(without.contains("pubstructS{pubx:f64"), "{without}");
        assert!(!without.contains("super::f64::f"), "{without}");
        assert!(!without.contains("__lc_f64_g"), "{without}");
        // `f`'s descriptor is built without twins, `g`'s (it takes a
        // slice) has `None` for them.
        assert!(
            without.contains("=__lc_K0::__new(__lc::KernelInfo::__of("),
            "{without}"
        );
        assert!(!without.contains("__with_twins"), "{without}");
        assert_eq!(
            without
                .matches("reference:::core::option::Option::None")
                .count(),
            1
        );
        assert!(
            with.contains(",super::f,super::f64::f,super::__bound::f)"),
            "{with}"
        );
        assert!(
            with.contains("reference:::core::option::Option::Some(__lc_f64_g)"),
            "{with}"
        );
        // `#[light_model(twins)]` asks for them whatever the default.
        let asked = words(light_model(quote!(twins), model.clone(), false));
        assert_eq!(asked, with);
        let wrong = light_model(quote!(twin), model, false).to_string();
        assert!(wrong.contains("takes no arguments but `twins`"), "{wrong}");
    }
}
