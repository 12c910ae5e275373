//! Kernels: the compute-shader wrapper of each function (reading its
//! arguments from 32-bit words, calling it, writing its result), the
//! templates kernels of one signature share, and the round-trip shaders of
//! structs.

use super::*;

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
    // The lengths of `own`'s names (a bit each, up to 63): most words of a
    // kernel are WGSL's, and their lengths rule them out at once.
    let lengths = own.iter().fold(0u64, |m, n| m | (1u64 << n.len().min(63)));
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
        if lengths & (1u64 << word.len().min(63)) != 0 && own.iter().any(|n| n == word) {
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
pub(super) fn stride_in_struct(e: &Ty, layouts: &[StructLayout]) -> usize {
    match e {
        Ty::Struct(j) => layouts.get(*j).map_or(0, |l| l.size as usize / 4),
        Ty::Mat(n) => *n as usize * column_stride(*n, true),
        _ => 4,
    }
}

/// Words between the columns of a `MatN`: in a struct WGSL's (a `Mat3`
/// column is a `vec3` aligned to 16 bytes), elsewhere packed.
pub(super) fn column_stride(n: u8, in_struct: bool) -> usize {
    match (n, in_struct) {
        (3, true) => 4,
        _ => n as usize,
    }
}

/// Where a value's words lie in a kernel buffer.
pub(super) struct Place<'a> {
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
pub(super) const UNROLL_MAX: u32 = 4;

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
                back::construct_text(s, &fields)
            }
            Ty::Array(e, n) if *n > UNROLL_MAX => {
                let start = *off;
                let stride = self.stride(e, in_struct);
                let pad = if in_struct {
                    crate::ir::pad_of(e)
                } else {
                    None
                };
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
                    Some(p) => p.construct(&v),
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
                let pad = if in_struct {
                    crate::ir::pad_of(e)
                } else {
                    None
                };
                let elems: Vec<String> = (0..*n as usize)
                    .map(|k| {
                        let mut eo = start + k * stride;
                        let v = self.load(e, &mut eo, in_struct);
                        match pad {
                            Some(p) => p.construct(&v),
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
                let member = if in_struct && crate::ir::pad_of(e).is_some() {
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
pub(super) fn typed_args(params: &[&crate::ir::Param]) -> bool {
    params.iter().all(|p| packed(&p.ty))
        && params
            .iter()
            .any(|p| matches!(&p.ty, Ty::Array(_, n) if *n > UNROLL_MAX))
}

/// Whether `t`'s WGSL layout is its packed words: an `f32`, `i32` or
/// `u32`, or an array of them (4-byte alignment, no padding).
fn packed(t: &Ty) -> bool {
    match t {
        Ty::F32 | Ty::I32 | Ty::U32 => true,
        Ty::Array(e, _) => packed(e),
        _ => false,
    }
}

/// Whether a kernel writes its result whole to a typed view of binding 1
/// instead of word by word: where the result is an array laid out as its
/// packed words and long enough to be written in a loop. The word-by-word
/// loop indexes the result value at run time, which needs a copy of it in
/// function memory (on lavapipe a 256-element result's build took 32.0 s
/// with the copy, 27.8 s without).
pub(super) fn typed_result(ret: &Ty) -> bool {
    matches!(ret, Ty::Array(_, n) if *n > UNROLL_MAX) && packed(ret)
}

/// Operation counts of a function and everything it calls: its own counts
/// plus each callee's total (a callee counted once per caller that calls
/// it), each function's total computed once, so a call graph with many
/// paths to one function (layers of functions that each call every
/// function of the next) costs time linear in its calls, not in its paths.
pub(super) fn total_ops(model: &Model, fi: usize) -> OpCounts {
    #[derive(Clone, Copy, PartialEq)]
    enum State {
        New,
        Open,
        Done(OpCounts),
    }
    let mut state = vec![State::New; model.fns.len()];
    let mut stack = vec![(fi, false)];
    while let Some((f, callees_done)) = stack.pop() {
        match (state[f], callees_done) {
            (State::New, false) => {
                state[f] = State::Open;
                stack.push((f, true));
                stack.extend(model.fns[f].calls.iter().map(|&c| (c, false)));
            }
            (State::Open, true) => {
                let mut total = model.fns[f].ops;
                for &c in &model.fns[f].calls {
                    // A callee still open is a cycle (recursion, reported
                    // by the front end): it adds nothing.
                    if let State::Done(o) = state[c] {
                        total.add(&o);
                    }
                }
                state[f] = State::Done(total);
            }
            _ => {}
        }
    }
    match state[fi] {
        State::Done(o) => o,
        _ => OpCounts::default(),
    }
}

/// The bindings every kernel of a model shares.
pub(super) struct KernelIo {
    pub(super) input: String,
    pub(super) output: String,
    pub(super) count: String,
}

/// Appends to `shader` the entry point that evaluates function `fi` over a
/// batch (arguments come from a storage buffer, never constants, which naga
/// would fold; one invocation per argument tuple) and its two benchmark
/// entries. Entry points and helpers take module-scope names from
/// `module_names`; long-array helpers go to `helpers`, written once after
/// every kernel.
pub(super) fn kernel(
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
    // Typed writes (see `typed_result`): the view of binding 1.
    let out_view =
        typed_result(&f.ret).then(|| module_names.name(&format!("kernel_out_{}", f.wgsl_name)));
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
    if let Some(view) = &out_view {
        shader.push_str(&format!(
            "\n// The results of `{name}` as an array of its result type: its words are the result's \
             ({words_out}, no padding), written whole to binding 1.\n\
             @group(0) @binding(1) var<storage, read_write> {view}: array<{ret_ty}>;\n",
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
         let {result}: {ret_ty} = {call}({i} * {words_in}u);\n",
        name = f.name
    ));
    if out_view.is_none() {
        shader.push_str(&format!("    let {base_out} = {i} * {words_out}u;\n"));
    }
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
    match &out_view {
        Some(view) => shader.push_str(&format!("    {view}[{i}] = {result};\n")),
        None => dst.store(&f.ret, &result, &mut off, false, shader),
    }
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
    own_names.extend(out_view);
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

/// A compute shader that reads `ROUND_TRIP_ELEMENTS` values of struct `si`
/// from a uniform array (binding 0) and a storage array (binding 1), and
/// writes every lane, flat, to binding 2: what comes back must equal what
/// the CPU wrote, field by field.
/// Returns the shader and its entry point's name.
pub(super) fn round_trip_shader(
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
