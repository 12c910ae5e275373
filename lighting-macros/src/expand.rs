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

/// One entry of the item table.
pub struct ItemInfo {
    pub name: String,
    pub wgsl_name: String,
    pub kind: &'static str,
    pub text: Frag,
    pub deps: Vec<String>,
}

/// Everything generated from a model, before it becomes tokens.
pub struct Generated {
    pub model: Model,
    pub layouts: Vec<crate::layout::StructLayout>,
    pub items: Vec<ItemInfo>,
    pub wgsl: String,
    pub kernels: Vec<KernelInfo>,
    /// The kernels' own texts, each once: `$0`, `$1`, .. where a kernel's
    /// own names go (see [`template_of`]).
    pub templates: Vec<String>,
}

pub struct KernelInfo {
    pub func: usize,
    /// The kernel's own WGSL, as a template of [`Generated::templates`]:
    /// the bindings, its entry points and helpers (the items it needs come
    /// from the item table at run time).
    pub template: usize,
    /// The names the template's `$0`, `$1`, .. stand for.
    pub names: Vec<String>,
    /// The names this kernel made or took from its function (the function's,
    /// its entry points', helpers' and locals'), before templating.
    pub own_names: Vec<String>,
    /// The `@compute` entry point's name (fresh: never a user's name).
    pub entry: String,
    /// The benchmark entry points' names (with the call, without it).
    pub bench_entry: String,
    pub bench_empty_entry: String,
    pub words_in: usize,
    pub words_out: usize,
    pub ops: OpCounts,
}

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

/// naga's validation of a model's texts, running on its own thread while
/// the expansion is written ([`Pending::finish`] waits for it): it needs no
/// tokens, only the texts.
pub struct Pending {
    work: Result<std::thread::JoinHandle<Validated>, Validated>,
    /// For each text, the recorded ranges and the fallback its errors go under.
    places: Vec<(Ranges, Sp)>,
}

type Validated = Vec<(String, Result<(), valid::Failure>)>;

/// Recorded WGSL byte ranges and the tokens each came from.
type Ranges = Vec<(usize, usize, Sp)>;

impl Pending {
    fn new(texts: Vec<(String, Ranges, Sp)>) -> Pending {
        let (texts, places): (Vec<String>, Vec<_>) =
            texts.into_iter().map(|(t, s, f)| (t, (s, f))).unzip();
        let job = move || {
            texts
                .into_iter()
                .map(|t| {
                    let r = valid::check(&t).map(drop);
                    (t, r)
                })
                .collect::<Validated>()
        };
        // Without a thread (none could start), the same work, here.
        let work = std::thread::Builder::new()
            .name("naga validation".into())
            .spawn(job.clone())
            .map_err(|_| job());
        Pending { work, places }
    }

    /// Waits for the validation; each text's failure goes to `errors`, under
    /// the Rust tokens that produced the offending WGSL.
    pub fn finish(self, errors: &mut Errors) {
        let results =
            match self.work {
                Ok(handle) => match handle.join() {
                    Ok(r) => r,
                    Err(_) => {
                        errors.push(Sp::call_site().error(
                            "naga panicked while validating the WGSL generated for this model",
                        ));
                        return;
                    }
                },
                Err(r) => r,
            };
        for ((text, r), (spans, fallback)) in results.into_iter().zip(self.places) {
            if let Err(f) = r {
                errors.push(f.report(&text, &spans, fallback));
            }
        }
    }
}

/// [`generate`] up to validation, which it starts (see [`Pending`]).
pub fn start(
    module_name: &str,
    items: &[syn::Item],
    errors: &mut Errors,
) -> Option<(Generated, Pending)> {
    let model = front::lower(items, errors);
    if !errors.is_empty() {
        return None;
    }
    let layouts = crate::layout::layout(&model, errors);
    if !errors.is_empty() {
        return None;
    }
    let infos = item_table(&model, &layouts);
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

/// `text` with each identifier of `own` replaced by `$k`, numbered in the
/// order of first appearance, and the names in that order: two kernels whose
/// texts differ only in their own names get the same template, and
/// `lighting_core`'s `fill_names(template, names)` gives `text` back (an
/// identifier is a maximal run of ASCII alphanumerics, `_` and non-ASCII
/// characters; generated WGSL has no `$`).
pub fn template_of(text: &str, own: &[String]) -> (String, Vec<String>) {
    debug_assert!(!text.contains('$'));
    // By bytes: ASCII alphanumerics, `_` and every byte of a non-ASCII
    // character (what the generator's identifiers are made of; a run
    // starts and ends on a character boundary).
    let is_ident = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || b >= 0x80;
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut names: Vec<String> = Vec::new();
    let (mut at, mut copied) = (0, 0);
    while at < bytes.len() {
        if !is_ident(bytes[at]) {
            at += 1;
            continue;
        }
        let start = at;
        while at < bytes.len() && is_ident(bytes[at]) {
            at += 1;
        }
        let word = &text[start..at];
        if own.iter().any(|n| n == word) {
            let k = match names.iter().position(|n| n == word) {
                Some(k) => k,
                None => {
                    names.push(word.to_string());
                    names.len() - 1
                }
            };
            out.push_str(&text[copied..start]);
            out.push('$');
            let _ = std::fmt::Write::write_fmt(&mut out, format_args!("{k}"));
            copied = at;
        }
    }
    out.push_str(&text[copied..]);
    (out, names)
}

fn item_table(model: &Model, layouts: &[crate::layout::StructLayout]) -> Vec<ItemInfo> {
    let scope = back::module_scope(model);
    let fns: Vec<(Frag, Vec<Helper>)> = model
        .fns
        .iter()
        .map(|f| back::write_fn_in(f, model, &scope))
        .collect();
    let mut helpers: Vec<Helper> = model
        .fns
        .iter()
        .flat_map(|f| f.helpers.iter().copied())
        .chain(fns.iter().flat_map(|(_, h)| h.iter().copied()))
        .chain(model.structs.iter().flat_map(back::struct_helpers))
        .collect();
    // Helpers written with other helpers bring them along.
    let mut i = 0;
    while i < helpers.len() {
        for d in helpers[i].deps() {
            if !helpers.contains(&d) {
                helpers.push(d);
            }
        }
        i += 1;
    }
    helpers.sort();
    helpers.dedup();
    let mut infos = Vec::new();
    for h in helpers {
        infos.push(ItemInfo {
            name: h.wgsl_name(),
            wgsl_name: h.wgsl_name(),
            kind: "Helper",
            text: Frag {
                text: h.wgsl(),
                spans: vec![],
            },
            deps: h.deps().into_iter().map(|d| d.wgsl_name()).collect(),
        });
    }
    for (s, l) in model.structs.iter().zip(layouts) {
        infos.push(ItemInfo {
            name: s.name.clone(),
            wgsl_name: s.wgsl_name.clone(),
            kind: "Struct",
            text: back::write_struct(s, model, &l.attrs),
            deps: s
                .structs
                .iter()
                .map(|&i| model.structs[i].wgsl_name.clone())
                .chain(back::struct_helpers(s).into_iter().map(|h| h.wgsl_name()))
                .collect(),
        });
    }
    for c in &model.consts {
        infos.push(ItemInfo {
            name: c.name.clone(),
            wgsl_name: c.wgsl_name.clone(),
            kind: "Const",
            text: back::write_const(c, model),
            deps: c
                .structs
                .iter()
                .map(|&i| model.structs[i].wgsl_name.clone())
                .chain(c.consts.iter().map(|&i| model.consts[i].wgsl_name.clone()))
                .collect(),
        });
    }
    for (k, b) in model.bindings.iter().enumerate() {
        let mut deps = Vec::new();
        if let Ty::Struct(i) = b.elem {
            deps.push(model.structs[i].wgsl_name.clone());
        }
        infos.push(ItemInfo {
            name: b.name.clone(),
            wgsl_name: b.wgsl_name.clone(),
            kind: "Binding",
            text: Frag {
                text: format!(
                    "// The slice parameter `{}`: a runtime-sized array in a storage buffer.\n\
                     @group({}) @binding({k}) var<storage, read> {}: {};\n",
                    b.name,
                    crate::ir::BINDING_GROUP,
                    b.wgsl_name,
                    back::wgsl_ty(&Ty::Slice(Box::new(b.elem.clone())), model)
                ),
                spans: vec![],
            },
            deps,
        });
    }
    for (f, (text, used)) in model.fns.iter().zip(fns) {
        infos.push(ItemInfo {
            name: f.name.clone(),
            wgsl_name: f.wgsl_name.clone(),
            kind: "Function",
            text,
            deps: f
                .helpers
                .iter()
                .chain(&used)
                .map(|h| h.wgsl_name())
                .chain(
                    f.structs
                        .iter()
                        .map(|&i| model.structs[i].wgsl_name.clone()),
                )
                .chain(f.consts.iter().map(|&i| model.consts[i].wgsl_name.clone()))
                .chain(f.calls.iter().map(|&i| model.fns[i].wgsl_name.clone()))
                .chain(
                    f.params
                        .iter()
                        .filter(|p| matches!(p.ty, Ty::Slice(_)))
                        .map(|p| p.wgsl_name.clone()),
                )
                .collect(),
        });
    }
    infos
}

/// The items (all, or those marked in `only`) as one WGSL text, in table order.
fn join(
    module_name: &str,
    infos: &[ItemInfo],
    only: Option<&[bool]>,
) -> (String, Vec<(usize, usize, Sp)>) {
    let mut out = Frag::default();
    out.text.push_str(&format!(
        "// WGSL of light model `{module_name}`, generated from its Rust source by #[light_model].\n"
    ));
    for (i, info) in infos.iter().enumerate() {
        if only.map(|o| !o[i]).unwrap_or(false) {
            continue;
        }
        out.text.push('\n');
        let base = out.text.len();
        out.text.push_str(&info.text.text);
        out.spans.extend(
            info.text
                .spans
                .iter()
                .map(|(a, b, sp)| (a + base, b + base, *sp)),
        );
    }
    (out.text, out.spans)
}

/// Marks `root` (a WGSL name) and everything it depends on. Dependencies
/// are WGSL names, which are unique in a module (a user function named
/// `rs_round` is `rs_round_` beside the helper `rs_round`).
fn closure(infos: &[ItemInfo], root: &str) -> Vec<bool> {
    let mut keep = vec![false; infos.len()];
    let mut stack = vec![root.to_string()];
    while let Some(n) = stack.pop() {
        if let Some(i) = infos.iter().position(|x| x.wgsl_name == n) {
            if !keep[i] {
                keep[i] = true;
                stack.extend(infos[i].deps.iter().cloned());
            }
        }
    }
    keep
}

/// Words (u32) a value of `t` takes in a kernel's flat buffers: scalars and
/// vectors lane by lane, structs as their GPU twin (naga's size, padding
/// included), arrays outside structs element after element.
pub fn words(t: &Ty, layouts: &[StructLayout]) -> usize {
    match t {
        Ty::Bool | Ty::I32 | Ty::U32 | Ty::F32 | Ty::IntVar(_) => 1,
        Ty::Vec(n) => *n as usize,
        Ty::Mat(n) => (*n as usize).pow(2),
        Ty::Struct(i) => layouts.get(*i).map_or(0, |l| l.size as usize / 4),
        Ty::Array(e, n) => words(e, layouts) * *n as usize,
        // A slice is its storage binding, not in the kernel's words.
        Ty::Slice(_) | Ty::Unit | Ty::Never | Ty::Error => 0,
    }
}

/// Words between elements of an array field inside a struct (the WGSL
/// stride: 16 bytes for vectors, the struct's size for structs).
fn stride_in_struct(e: &Ty, layouts: &[StructLayout]) -> usize {
    match e {
        Ty::Struct(j) => layouts.get(*j).map_or(0, |l| l.size as usize / 4),
        Ty::Mat(n) => *n as usize * column_stride(*n, true),
        _ => 4,
    }
}

/// Words between the columns of a `MatN`: in a struct WGSL's (a `Mat3`
/// column is a `vec3` aligned to 16 bytes), elsewhere packed.
fn column_stride(n: u8, in_struct: bool) -> usize {
    match (n, in_struct) {
        (3, true) => 4,
        _ => n as usize,
    }
}

/// Where a value's words lie in a kernel buffer.
struct Place<'a> {
    model: &'a Model,
    layouts: &'a [StructLayout],
    buf: &'a str,
    base: String,
    /// Loop nesting of the array being read or written (names its index).
    depth: usize,
    /// Functions that read long arrays in a loop, emitted before the entry
    /// point (names start with `rs_`, which no user item keeps).
    helpers: &'a std::cell::RefCell<Vec<String>>,
    /// `Some(acc)`: [`Place::store`] folds each word into `acc` with `^`
    /// instead of writing it (the benchmark entry's sink).
    xor: Option<&'a str>,
}

/// Arrays longer than this are read and written in WGSL loops, so a
/// kernel's size does not grow with the array length.
const UNROLL_MAX: u32 = 4;

impl Place<'_> {
    /// Words between array elements of type `e`: their WGSL stride inside a
    /// struct, packed elsewhere.
    fn stride(&self, e: &Ty, in_struct: bool) -> usize {
        if in_struct {
            stride_in_struct(e, self.layouts)
        } else {
            words(e, self.layouts)
        }
    }

    fn word(&self, off: usize) -> String {
        format!("{}[{} + {off}u]", self.buf, self.base)
    }

    /// WGSL that reads a value of `t` starting at word `*off`, and advances
    /// `*off` past it. Inside a struct (`in_struct`), array elements are at
    /// their WGSL stride.
    fn load(&self, t: &Ty, off: &mut usize, in_struct: bool) -> String {
        let mut next = || {
            let w = self.word(*off);
            *off += 1;
            w
        };
        match t {
            Ty::F32 => format!("bitcast<f32>({})", next()),
            Ty::I32 | Ty::IntVar(_) => format!("bitcast<i32>({})", next()),
            Ty::U32 => next(),
            Ty::Bool => format!("({} != 0u)", next()),
            Ty::Vec(n) => {
                let lanes: Vec<String> = (0..*n)
                    .map(|_| format!("bitcast<f32>({})", next()))
                    .collect();
                format!("vec{n}<f32>({})", lanes.join(", "))
            }
            Ty::Mat(n) => {
                let start = *off;
                let cs = column_stride(*n, in_struct);
                let cols: Vec<String> = (0..*n as usize)
                    .map(|c| {
                        let mut co = start + c * cs;
                        self.load(&Ty::Vec(*n), &mut co, in_struct)
                    })
                    .collect();
                *off = start + *n as usize * cs;
                format!("mat{n}x{n}<f32>({})", cols.join(", "))
            }
            Ty::Struct(i) => {
                let s = &self.model.structs[*i];
                let start = *off;
                let l = self.layouts.get(*i);
                let fields: Vec<String> = s
                    .fields
                    .iter()
                    .enumerate()
                    .map(|(k, f)| {
                        let mut fo = start
                            + l.and_then(|l| l.offsets.get(k))
                                .map_or(0, |o| *o as usize / 4);
                        self.load(&f.ty, &mut fo, true)
                    })
                    .collect();
                *off = start + l.map_or(0, |l| l.size as usize / 4);
                format!("{}({})", s.wgsl_name, fields.join(", "))
            }
            Ty::Array(e, n) if *n > UNROLL_MAX => {
                let start = *off;
                let stride = self.stride(e, in_struct);
                let pad = if in_struct { Pad::of(e) } else { None };
                let ty = match pad {
                    Some(p) => format!("array<{}, {n}>", p.struct_name()),
                    None => back::wgsl_ty(t, self.model),
                };
                let name = format!("rs_load_{}", self.helpers.borrow().len());
                // Reserve the name before the element's own helpers.
                self.helpers.borrow_mut().push(String::new());
                let k = format!("rs_k{}", self.depth);
                let elem = Place {
                    base: format!("rs_base + {k} * {stride}u"),
                    depth: self.depth + 1,
                    ..*self
                };
                let v = elem.load(e, &mut 0, in_struct);
                let v = match pad {
                    Some(p) => format!("{}({v})", p.struct_name()),
                    None => v,
                };
                let body = format!(
                    "fn {name}(rs_base: u32) -> {ty} {{\n    var rs_v: {ty};\n    \
                     for (var {k}: u32 = 0u; {k} < {n}u; {k} = {k} + 1u) {{\n        \
                     rs_v[{k}] = {v};\n    }}\n    return rs_v;\n}}\n"
                );
                let index: usize = name["rs_load_".len()..].parse().unwrap_or(0);
                if let Some(slot) = self.helpers.borrow_mut().get_mut(index) {
                    *slot = body;
                }
                *off = start + *n as usize * stride;
                format!("{name}({} + {start}u)", self.base)
            }
            Ty::Array(e, n) => {
                let start = *off;
                let stride = self.stride(e, in_struct);
                // In a struct, scalars and Vec2 sit in padded elements.
                let pad = if in_struct { Pad::of(e) } else { None };
                let elems: Vec<String> = (0..*n as usize)
                    .map(|k| {
                        let mut eo = start + k * stride;
                        let v = self.load(e, &mut eo, in_struct);
                        match pad {
                            Some(p) => format!("{}({v})", p.struct_name()),
                            None => v,
                        }
                    })
                    .collect();
                *off = start + *n as usize * stride;
                let ty = match pad {
                    Some(p) => format!("array<{}, {n}>", p.struct_name()),
                    None => back::wgsl_ty(t, self.model),
                };
                format!("{ty}({})", elems.join(", "))
            }
            Ty::Slice(_) | Ty::Unit | Ty::Never | Ty::Error => String::new(),
        }
    }

    /// WGSL statements that write `value` of type `t` from word `*off`, the
    /// layout [`Place::load`] reads.
    fn store(&self, t: &Ty, value: &str, off: &mut usize, in_struct: bool, out: &mut String) {
        match t {
            Ty::F32 | Ty::I32 | Ty::IntVar(_) | Ty::U32 | Ty::Bool => {
                let v = match t {
                    Ty::F32 | Ty::I32 | Ty::IntVar(_) => format!("bitcast<u32>({value})"),
                    Ty::Bool => format!("select(0u, 1u, {value})"),
                    _ => value.to_string(),
                };
                match self.xor {
                    Some(acc) => out.push_str(&format!("    {acc} = {acc} ^ {v};\n")),
                    None => out.push_str(&format!("    {} = {v};\n", self.word(*off))),
                }
                *off += 1;
            }
            Ty::Vec(n) => {
                for c in ["x", "y", "z", "w"].iter().take(*n as usize) {
                    self.store(&Ty::F32, &format!("{value}.{c}"), off, in_struct, out);
                }
            }
            Ty::Mat(n) => {
                let start = *off;
                let cs = column_stride(*n, in_struct);
                for c in 0..*n as usize {
                    let mut co = start + c * cs;
                    self.store(
                        &Ty::Vec(*n),
                        &format!("{value}[{c}]"),
                        &mut co,
                        in_struct,
                        out,
                    );
                }
                *off = start + *n as usize * cs;
            }
            Ty::Struct(i) => {
                let start = *off;
                let l = self.layouts.get(*i);
                for (k, f) in self.model.structs[*i].fields.iter().enumerate() {
                    let mut fo = start
                        + l.and_then(|l| l.offsets.get(k))
                            .map_or(0, |o| *o as usize / 4);
                    self.store(
                        &f.ty,
                        &format!("{value}.{}", f.wgsl_name),
                        &mut fo,
                        true,
                        out,
                    );
                }
                *off = start + l.map_or(0, |l| l.size as usize / 4);
            }
            Ty::Array(e, n) => {
                let start = *off;
                let stride = self.stride(e, in_struct);
                let member = if in_struct && Pad::of(e).is_some() {
                    ".v"
                } else {
                    ""
                };
                if *n > UNROLL_MAX {
                    let k = format!("rs_k{}", self.depth);
                    let elem = Place {
                        base: format!("{} + {start}u + {k} * {stride}u", self.base),
                        depth: self.depth + 1,
                        ..*self
                    };
                    let mut body = String::new();
                    elem.store(
                        e,
                        &format!("{value}[{k}]{member}"),
                        &mut 0,
                        in_struct,
                        &mut body,
                    );
                    out.push_str(&format!(
                        "    for (var {k}: u32 = 0u; {k} < {n}u; {k} = {k} + 1u) {{\n"
                    ));
                    for line in body.lines() {
                        out.push_str(&format!("    {line}\n"));
                    }
                    out.push_str("    }\n");
                } else {
                    for k in 0..*n as usize {
                        let mut eo = start + k * stride;
                        self.store(e, &format!("{value}[{k}]{member}"), &mut eo, in_struct, out);
                    }
                }
                *off = start + *n as usize * stride;
            }
            Ty::Slice(_) | Ty::Unit | Ty::Never | Ty::Error => {}
        }
    }
}

/// Whether a kernel reads its arguments as a struct of its parameters
/// instead of word by word: where the struct's WGSL layout is the tuple's
/// packed words (every parameter an `f32`, `i32` or `u32`, or an array of
/// them: 4-byte alignment, no padding) and a parameter is an array long
/// enough to be read in a loop. Loaded whole from storage, such an array
/// needs no copy in function memory indexed at run time, which costs
/// lavapipe's compiler time growing with the length (a 256-element
/// parameter: 8.2 s to 4.7 s for the pipeline's first dispatch).
fn typed_args(params: &[&crate::ir::Param]) -> bool {
    fn packed(t: &Ty) -> bool {
        match t {
            Ty::F32 | Ty::I32 | Ty::U32 => true,
            Ty::Array(e, _) => packed(e),
            _ => false,
        }
    }
    params.iter().all(|p| packed(&p.ty))
        && params
            .iter()
            .any(|p| matches!(&p.ty, Ty::Array(_, n) if *n > UNROLL_MAX))
}

/// Operation counts of a function and everything it calls.
fn total_ops(model: &Model, fi: usize) -> OpCounts {
    let mut total = OpCounts::default();
    let mut stack = vec![(fi, 0usize)];
    while let Some((f, depth)) = stack.pop() {
        if depth > 64 {
            break;
        }
        total.add(&model.fns[f].ops);
        stack.extend(model.fns[f].calls.iter().map(|&c| (c, depth + 1)));
    }
    total
}

/// The bindings every kernel of a model shares.
struct KernelIo {
    input: String,
    output: String,
    count: String,
}

/// Appends to `shader` the entry point that evaluates function `fi` over a
/// batch (arguments come from a storage buffer, never constants, which naga
/// would fold; one invocation per argument tuple) and its two benchmark
/// entries. Entry points and helpers take module-scope names from
/// `module_names`; long-array helpers go to `helpers`, written once after
/// every kernel.
fn kernel(
    model: &Model,
    layouts: &[StructLayout],
    fi: usize,
    module_names: &mut Fresh,
    io: &KernelIo,
    helpers: &std::cell::RefCell<Vec<String>>,
    shader: &mut String,
) -> Option<KernelInfo> {
    let f = &model.fns[fi];
    if matches!(f.ret, Ty::Unit | Ty::Never | Ty::Error) {
        return None;
    }
    let main = module_names.name(&format!("kernel_{}", f.wgsl_name));
    let bench = module_names.name(&format!("kernel_bench_{}", f.wgsl_name));
    let bench_empty = module_names.name(&format!("kernel_bench_empty_{}", f.wgsl_name));
    let call = module_names.name(&format!("kernel_call_{}", f.wgsl_name));
    let fold = module_names.name(&format!("kernel_fold_{}", f.wgsl_name));
    // Typed reads (see `typed_args`): the tuple's struct and its view of
    // binding 0, module-scope names.
    let value_params: Vec<&crate::ir::Param> = f
        .params
        .iter()
        .filter(|p| !matches!(p.ty, Ty::Slice(_)))
        .collect();
    let typed_view = typed_args(&value_params).then(|| {
        (
            module_names.name(&format!("kernel_args_{}", f.wgsl_name)),
            module_names.name(&format!("kernel_in_{}", f.wgsl_name)),
        )
    });
    // Locals: never the name of a module-scope item they could shadow.
    let mut fresh = module_names.scope();
    let (input, output, count) = (&io.input, &io.output, &io.count);
    let id = fresh.name("id");
    let i = fresh.name("i");
    let base_in = fresh.name("base_in");
    let base_out = fresh.name("base_out");
    let result = fresh.name("result");
    let words_in: usize = f.params.iter().map(|p| words(&p.ty, layouts)).sum();
    let words_out = words(&f.ret, layouts);
    let ret_ty = back::wgsl_ty(&f.ret, model);
    // Typed reads: the tuple's struct and its view of binding 0.
    if let Some((st, view)) = &typed_view {
        let fields: Vec<String> = value_params
            .iter()
            .map(|p| format!("    {}: {},\n", p.wgsl_name, back::wgsl_ty(&p.ty, model)))
            .collect();
        shader.push_str(&format!(
            "\n// The argument tuple of `{name}` as a struct: its words are the tuple's \
             ({words_in}, no padding), read whole from binding 0.\n\
             struct {st} {{\n{}}}\n\
             @group(0) @binding(0) var<storage, read> {view}: array<{st}>;\n",
            fields.concat(),
            name = f.name
        ));
    }
    // The arguments of one tuple, read from the words at `base_in`, and the
    // call: one function that the evaluation entry and the benchmark entry
    // share. Slice parameters are the model's storage bindings: the call
    // does not pass them (the callee reads its bindings).
    shader.push_str(&format!(
        "\n// Reads one argument tuple of `{name}` ({words_in} word(s) from `{base_in}`) and calls it.\n\
         fn {call}({base_in}: u32) -> {ret_ty} {{\n",
        name = f.name
    ));
    let src = Place {
        model,
        layouts,
        buf: input,
        base: base_in.clone(),
        depth: 0,
        helpers,
        xor: None,
    };
    // The reads, written once and used by both functions below: from the
    // typed view (see `typed_args`), or word by word.
    let mut off = 0;
    let mut args: Vec<String> = Vec::new();
    let mut loads = String::new();
    let tuple = typed_view.as_ref().map(|_| {
        let t = fresh.name("tuple");
        loads.push_str(&format!("    let {t} = {base_in} / {words_in}u;\n"));
        t
    });
    for p in &value_params {
        let a = fresh.name(&format!("arg_{}", p.wgsl_name));
        let l = match (&typed_view, &tuple) {
            (Some((_, view)), Some(t)) => format!("{view}[{t}].{}", p.wgsl_name),
            _ => src.load(&p.ty, &mut off, false),
        };
        loads.push_str(&format!(
            "    let {a}: {} = {l};\n",
            back::wgsl_ty(&p.ty, model)
        ));
        args.push(a);
    }
    shader.push_str(&loads);
    shader.push_str(&format!(
        "    return {}({});\n}}\n",
        f.wgsl_name,
        args.join(", ")
    ));
    // The same reads without the call, their words folded: what the empty
    // benchmark entry does in place of the call (the same loads, as values).
    let acc = fresh.name("acc");
    shader.push_str(&format!(
        "\n// Reads one argument tuple of `{name}` as `{call}` does, and folds its words.\n\
         fn {fold}({base_in}: u32) -> u32 {{\n    var {acc}: u32 = 0u;\n",
        name = f.name
    ));
    shader.push_str(&loads);
    let sink = Place {
        xor: Some(&acc),
        base: base_in.clone(),
        ..src
    };
    for (p, a) in value_params.iter().zip(&args) {
        sink.store(&p.ty, a, &mut 0, false, shader);
    }
    shader.push_str(&format!("    return {acc};\n}}\n"));
    shader.push_str(&format!(
        "\n// Evaluates `{name}` once per invocation: {words_in} argument word(s) in, {words_out} result word(s) out.\n\
         @compute @workgroup_size(64)\n\
         fn {main}(@builtin(global_invocation_id) {id}: vec3<u32>) {{\n    \
         let {i} = {id}.x;\n    if {i} >= {count}.x {{\n        return;\n    }}\n    \
         let {result}: {ret_ty} = {call}({i} * {words_in}u);\n    \
         let {base_out} = {i} * {words_out}u;\n",
        name = f.name
    ));
    let mut off = 0;
    let dst = Place {
        model,
        layouts,
        buf: output,
        base: base_out.clone(),
        depth: 0,
        helpers,
        xor: None,
    };
    dst.store(&f.ret, &result, &mut off, false, shader);
    shader.push_str("}\n");
    // The benchmark entries: `count.y` evaluations per invocation, each on
    // another input (index `(i + r * 7919) % n`, unknown to the compiler),
    // every result word folded into one word written at the end so none can
    // be dropped; the empty entry runs the same loop and folds the argument
    // words instead of reading them as values and calling the function
    // (differential timing). Two entries, not a branch: a SIMD
    // implementation may run both sides of a branch it cannot prove uniform.
    let (r, j) = (fresh.name("r"), fresh.name("j"));
    for (entry, with_call) in [(&bench, true), (&bench_empty, false)] {
        shader.push_str(&format!(
            "\n// Benchmark entry of `{name}`{}: repeated evaluations, folded (see lighting_core::report).\n\
             @compute @workgroup_size(64)\n\
             fn {entry}(@builtin(global_invocation_id) {id}: vec3<u32>) {{\n    \
             let {i} = {id}.x;\n    if {i} >= {count}.x {{\n        return;\n    }}\n    \
             var {acc}: u32 = 0u;\n    \
             for (var {r}: u32 = 0u; {r} < {count}.y; {r} = {r} + 1u) {{\n    \
             let {j} = ({i} + {r} * 7919u) % {count}.x;\n    \
             let {base_in} = {j} * {words_in}u;\n",
            if with_call { "" } else { ", without the call" },
            name = f.name
        ));
        if with_call {
            shader.push_str(&format!(
                "    let {result}: {ret_ty} = {call}({base_in});\n"
            ));
            let mut folded = String::new();
            sink.store(&f.ret, &result, &mut 0, false, &mut folded);
            shader.push_str(&folded);
        } else {
            shader.push_str(&format!("    {acc} = {acc} ^ {fold}({base_in});\n"));
        }
        shader.push_str(&format!(
            "    }}\n    {output}[{i} * {words_out}u] = {acc};\n}}\n"
        ));
    }
    let mut own_names = vec![
        f.name.clone(),
        f.wgsl_name.clone(),
        main.clone(),
        bench.clone(),
        bench_empty.clone(),
        call,
        fold,
    ];
    own_names.extend(args);
    own_names.extend(typed_view.into_iter().flat_map(|(st, view)| [st, view]));
    Some(KernelInfo {
        func: fi,
        template: 0,
        names: Vec::new(),
        own_names,
        entry: main,
        bench_entry: bench,
        bench_empty_entry: bench_empty,
        words_in,
        words_out,
        ops: total_ops(model, fi),
    })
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
            let module_name = ident.unraw().to_string();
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
    let user_names: Vec<String> = items.iter().filter_map(item_name).collect();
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
    Some(id.to_string())
}

/// GPU twins of the structs (`gpu::Name`), their `GpuStruct` and `GpuValue`
/// impls, compile-time layout assertions and round-trip shaders.
fn struct_tokens(g: &Generated, items: &[syn::Item], module: &str) -> TokenStream {
    let model = &g.model;
    let mut twins = Vec::new();
    let mut impls = Vec::new();
    for (si, (s, l)) in model.structs.iter().zip(&g.layouts).enumerate() {
        let Some(item) = items.iter().find_map(|i| match i {
            syn::Item::Struct(st) if st.ident.unraw() == s.name => Some(st),
            _ => None,
        }) else {
            continue;
        };
        let name = &item.ident;
        let fnames: Vec<&syn::Ident> = item
            .fields
            .iter()
            .filter_map(|f| f.ident.as_ref())
            .collect();
        let ftys: Vec<&syn::Type> = item.fields.iter().map(|f| &f.ty).collect();
        // The GPU twin: fields at naga's offsets, explicit padding between.
        let mut twin_fields = Vec::new();
        let mut conv = Vec::new();
        let mut asserts = Vec::new();
        let mut cursor = 0u32;
        let mut pad = 0usize;
        // Padding fields take names none of the struct's own fields has
        // (a hand-written `_pad0` is common in GPU structs).
        let field_names: Vec<String> = fnames.iter().map(|f| f.unraw().to_string()).collect();
        let pad_name = |pad: &mut usize| loop {
            let name = format!("_pad{pad}");
            *pad += 1;
            if !field_names.contains(&name) {
                return format_ident!("{}", name);
            }
        };
        for (i, f) in s.fields.iter().enumerate() {
            let off = l.offsets.get(i).copied().unwrap_or(cursor);
            if off > cursor {
                let p = pad_name(&mut pad);
                let words = ((off - cursor) / 4) as usize;
                twin_fields.push(quote!(pub #p: [u32; #words]));
                conv.push(quote!(#p: [0; #words]));
            }
            let fname = fnames[i];
            let (ty, size, value) = gpu_field(&f.ty, model, &g.layouts, quote!(self.#fname));
            twin_fields.push(quote!(pub #fname: #ty));
            conv.push(quote!(#fname: #value));
            let off_usize = off as usize;
            let sp = f.sp.start;
            let msg = format!(
                "GPU twin of `{}::{}`: field `{}` is not at naga's offset {off}",
                module, s.name, f.name
            );
            asserts.push(quote_spanned! {sp=>
                ::core::assert!(::core::mem::offset_of!(gpu::#name, #fname) == #off_usize, #msg);
            });
            cursor = off + size;
        }
        if l.size > cursor {
            let p = pad_name(&mut pad);
            let words = ((l.size - cursor) / 4) as usize;
            twin_fields.push(quote!(pub #p: [u32; #words]));
            conv.push(quote!(#p: [0; #words]));
        }
        let size = l.size as usize;
        let size_msg = format!(
            "GPU twin of `{}::{}` is not naga's {size} bytes",
            module, s.name
        );
        let doc = format!(
            "GPU twin of [`super::{0}`]: `#[repr(C)]`, {size} bytes, every field at the offset naga computes for the WGSL struct `{1}` (valid in uniform and storage buffers).",
            s.name, s.wgsl_name
        );
        twins.push(quote! {
            #[doc = #doc]
            #[repr(C)]
            #[derive(Clone, Copy, Debug, PartialEq, ::lighting_core::__private::bytemuck::Pod, ::lighting_core::__private::bytemuck::Zeroable)]
            #[bytemuck(crate = "::lighting_core::__private::bytemuck")]
            pub struct #name { #(#twin_fields),* }
        });
        let (shader, entry) = round_trip_shader(model, &g.layouts, &g.items, si);
        let wgsl_name = &s.wgsl_name;
        // Reading a value back from its twin's words: every field at naga's
        // offset, array elements at their WGSL stride.
        let reads: Vec<TokenStream> = s
            .fields
            .iter()
            .zip(&ftys)
            .enumerate()
            .map(|(k, (f, fty))| {
                let o = l.offsets.get(k).copied().unwrap_or(0) as usize / 4;
                match (&f.ty, strip_type(fty)) {
                    // A Mat3's columns are 16 bytes apart in a struct.
                    (Ty::Mat(3), _) => quote! {
                        ::lighting_core::mat3_from_struct_words(words.get(#o..).unwrap_or(&[]))
                    },
                    (Ty::Array(e, _), _) if **e == Ty::Mat(3) => {
                        let stride = stride_in_struct(e, &g.layouts);
                        quote! {
                            ::core::array::from_fn(|__k| {
                                ::lighting_core::mat3_from_struct_words(
                                    words.get(#o + __k * #stride..).unwrap_or(&[]),
                                )
                            })
                        }
                    }
                    (Ty::Array(e, _), syn::Type::Array(arr)) => {
                        let ety = &arr.elem;
                        let stride = stride_in_struct(e, &g.layouts);
                        quote! {
                            ::core::array::from_fn(|__k| {
                                <#ety as ::lighting_core::GpuValue>::read_words(
                                    words.get(#o + __k * #stride..).unwrap_or(&[]),
                                )
                            })
                        }
                    }
                    _ => quote! {
                        <#fty as ::lighting_core::GpuValue>::read_words(words.get(#o..).unwrap_or(&[]))
                    },
                }
            })
            .collect();
        let words_n = size / 4;
        impls.push(quote! {
            const _: () = {
                ::core::assert!(::core::mem::size_of::<gpu::#name>() == #size, #size_msg);
                #(#asserts)*
            };
            impl ::lighting_core::GpuStruct for #name {
                type Gpu = gpu::#name;
                const WGSL_NAME: &'static str = #wgsl_name;
                const ROUND_TRIP_SHADER: &'static str = #shader;
                const ROUND_TRIP_ENTRY: &'static str = #entry;
                fn to_gpu(&self) -> gpu::#name {
                    gpu::#name { #(#conv),* }
                }
            }
            impl ::lighting_core::GpuValue for #name {
                type Wide = f64::#name;
                /// The GPU twin's size in words: kernels take this struct as
                /// its twin's bytes, padding included.
                const WORDS: usize = #words_n;
                fn write_words(&self, out: &mut ::std::vec::Vec<u32>) {
                    let twin = ::lighting_core::GpuStruct::to_gpu(self);
                    for c in ::lighting_core::__private::bytemuck::bytes_of(&twin).chunks_exact(4) {
                        out.push(u32::from_ne_bytes([c[0], c[1], c[2], c[3]]));
                    }
                }
                fn read_words(words: &[u32]) -> Self {
                    #name { #(#fnames: #reads),* }
                }
                fn widen(&self) -> f64::#name {
                    f64::#name { #(#fnames: ::lighting_core::GpuValue::widen(&self.#fnames)),* }
                }
                fn lanes(&self, out: &mut ::std::vec::Vec<::lighting_core::Lane>) {
                    #(::lighting_core::GpuValue::lanes(&self.#fnames, out);)*
                }
                fn wide_lanes(w: &f64::#name, out: &mut ::std::vec::Vec<::core::primitive::f64>) {
                    #(<#ftys as ::lighting_core::GpuValue>::wide_lanes(&w.#fnames, out);)*
                }
                type Bound = __bound::#name;
                fn to_bound(&self) -> __bound::#name {
                    __bound::#name { #(#fnames: ::lighting_core::GpuValue::to_bound(&self.#fnames)),* }
                }
                fn bound_lanes(b: &__bound::#name, out: &mut ::std::vec::Vec<::lighting_core::bound::B>) {
                    #(<#ftys as ::lighting_core::GpuValue>::bound_lanes(&b.#fnames, out);)*
                }
            }
        });
    }
    if twins.is_empty() {
        return quote!();
    }
    quote! {
        /// GPU twins of this model's structs, laid out as naga lays out their WGSL.
        #[allow(missing_docs)]
        pub mod gpu {
            #(#twins)*
        }
        #(#impls)*
    }
}

/// The twin field type, its size in bytes and the conversion from `value`.
fn gpu_field(
    t: &Ty,
    model: &Model,
    layouts: &[crate::layout::StructLayout],
    value: TokenStream,
) -> (TokenStream, u32, TokenStream) {
    match t {
        Ty::F32 => (quote!(f32), 4, value),
        Ty::I32 | Ty::IntVar(_) => (quote!(i32), 4, value),
        Ty::U32 => (quote!(u32), 4, value),
        Ty::Vec(n) => {
            let n = *n as usize;
            (quote!([f32; #n]), 4 * n as u32, quote!(#value.to_array()))
        }
        // WGSL's columns: a Mat3 column is a vec3 padded to 16 bytes.
        Ty::Mat(2) => (quote!([[f32; 2]; 2]), 16, quote!(#value.to_cols_array_2d())),
        Ty::Mat(3) => (
            quote!([[f32; 4]; 3]),
            48,
            quote!(#value.to_cols_array_2d().map(|c| [c[0], c[1], c[2], 0.0])),
        ),
        Ty::Mat(_) => (quote!([[f32; 4]; 4]), 64, quote!(#value.to_cols_array_2d())),
        Ty::Struct(i) => {
            let name = names::rust_ident(&model.structs[*i].name, Span::call_site());
            let size = layouts.get(*i).map(|l| l.size).unwrap_or(0);
            (
                quote!(#name),
                size,
                quote!(::lighting_core::GpuStruct::to_gpu(&#value)),
            )
        }
        Ty::Array(elem, n) => {
            let n = *n as usize;
            match &**elem {
                Ty::Vec(3) => (
                    quote!([[f32; 4]; #n]),
                    16 * n as u32,
                    quote!(::core::array::from_fn(|i| { let v = #value[i]; [v.x, v.y, v.z, 0.0] })),
                ),
                Ty::Vec(4) => (
                    quote!([[f32; 4]; #n]),
                    16 * n as u32,
                    quote!(::core::array::from_fn(|i| #value[i].to_array())),
                ),
                // Padded elements (`names::Pad`): the value, then zeros to 16 bytes.
                e if Pad::of(e).is_some() => {
                    let (lane, elem) = match Pad::of(e) {
                        Some(Pad::I32) => (quote!(i32), quote!([v, 0, 0, 0])),
                        Some(Pad::U32) => (quote!(u32), quote!([v, 0, 0, 0])),
                        Some(Pad::Vec2) => (quote!(f32), quote!([v.x, v.y, 0.0, 0.0])),
                        _ => (quote!(f32), quote!([v, 0.0, 0.0, 0.0])),
                    };
                    (
                        quote!([[#lane; 4]; #n]),
                        16 * n as u32,
                        quote!(::core::array::from_fn(|i| { let v = #value[i]; #elem })),
                    )
                }
                e @ Ty::Mat(_) => {
                    let (t, size, conv) = gpu_field(e, model, layouts, quote!(#value[i]));
                    (
                        quote!([#t; #n]),
                        size * n as u32,
                        quote!(::core::array::from_fn(|i| #conv)),
                    )
                }
                Ty::Struct(j) => {
                    let name = names::rust_ident(&model.structs[*j].name, Span::call_site());
                    let size = layouts.get(*j).map(|l| l.size).unwrap_or(0);
                    (
                        quote!([#name; #n]),
                        size * n as u32,
                        quote!(::core::array::from_fn(|i| ::lighting_core::GpuStruct::to_gpu(&#value[i]))),
                    )
                }
                _ => (quote!(()), 0, quote!(())),
            }
        }
        Ty::Bool | Ty::Slice(_) | Ty::Unit | Ty::Never | Ty::Error => (quote!(()), 0, quote!(())),
    }
}

/// Number of elements the round-trip shader reads from each buffer.
pub const ROUND_TRIP_ELEMENTS: u32 = 4;

/// A compute shader that reads `ROUND_TRIP_ELEMENTS` values of struct `si`
/// from a uniform array (binding 0) and a storage array (binding 1), and
/// writes every lane, flat, to binding 2: what comes back must equal what
/// the CPU wrote, field by field.
/// Returns the shader and its entry point's name.
fn round_trip_shader(
    model: &Model,
    layouts: &[StructLayout],
    items: &[ItemInfo],
    si: usize,
) -> (String, String) {
    let s = &model.structs[si];
    let keep = closure(items, &s.wgsl_name);
    let (mut text, _) = join(&format!("round trip of {}", s.name), items, Some(&keep));
    let taken: Vec<String> = items.iter().map(|i| i.wgsl_name.clone()).collect();
    let mut fresh = Fresh::with_taken(&taken);
    let (u, st, out, main, i, b) = (
        fresh.name("round_trip_uniform"),
        fresh.name("round_trip_storage"),
        fresh.name("round_trip_out"),
        fresh.name("round_trip_main"),
        fresh.name("i"),
        fresh.name("base"),
    );
    let n = ROUND_TRIP_ELEMENTS;
    let ty = Ty::Struct(si);
    let w = words(&ty, layouts);
    text.push_str(&format!(
        "
@group(0) @binding(0) var<uniform> {u}: array<{name}, {n}>;
         @group(0) @binding(1) var<storage, read> {st}: array<{name}>;
         @group(0) @binding(2) var<storage, read_write> {out}: array<u32>;

         @compute @workgroup_size(1)
fn {main}() {{
",
        name = s.wgsl_name
    ));
    for (src, first) in [(&u, 0u32), (&st, n)] {
        text.push_str(&format!(
            "    for (var {i}: u32 = 0u; {i} < {n}u; {i} = {i} + 1u) {{
        let {b} = ({i} + {first}u) * {w}u;
"
        ));
        let mut body = String::new();
        let mut off = 0;
        let helpers = std::cell::RefCell::new(Vec::new());
        let dst = Place {
            model,
            layouts,
            buf: &out,
            base: b.clone(),
            depth: 0,
            helpers: &helpers,
            xor: None,
        };
        // Fields are read from the buffer in place: a copy of a struct with
        // a long array into a local makes lavapipe's compiler take minutes.
        dst.store(&ty, &format!("{src}[{i}]"), &mut off, false, &mut body);
        for line in body.lines() {
            text.push_str("    ");
            text.push_str(line);
            text.push('\n');
        }
        text.push_str("    }\n");
    }
    text.push_str("}\n");
    (text, main)
}

/// The visibility of a function's kernel, which sits one module further
/// down (in `kernels`): the same reach as the function. `pub`, `pub(crate)`
/// and `pub(in crate::..)` stay; a private function's kernel is visible in the
/// light-model module (`pub(super)`); a path relative to `super` gets one
/// more `super`.
#[cfg(test)]
mod tests {
    use super::*;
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
