//! Back end: the typed IR becomes WGSL text.
//!
//! The writer records, for every expression and statement, which byte range
//! of the WGSL it produced and which Rust tokens it came from, so a naga error
//! in the generated text can be reported under the user's code.

use crate::ir::*;
use crate::names::{f32_lit, Fresh, Helper, Pad};
use crate::span::Sp;

/// Generated text plus the Rust origin of its byte ranges.
#[derive(Clone, Debug, Default)]
pub struct Frag {
    pub text: String,
    pub spans: Vec<(usize, usize, Sp)>,
}

impl Frag {
    fn push(&mut self, s: &str) {
        self.text.push_str(s);
    }
    fn append(&mut self, other: Frag) {
        let base = self.text.len();
        self.text.push_str(&other.text);
        self.spans.extend(
            other
                .spans
                .into_iter()
                .map(|(a, b, sp)| (a + base, b + base, sp)),
        );
    }
    fn mark(&mut self, start: usize, sp: Sp) {
        self.spans.push((start, self.text.len(), sp));
    }
}

/// The WGSL spelling of a type.
pub fn wgsl_ty(t: &Ty, model: &Model) -> String {
    match t {
        Ty::Bool => "bool".into(),
        Ty::I32 | Ty::IntVar(_) => "i32".into(),
        Ty::U32 => "u32".into(),
        Ty::F32 => "f32".into(),
        Ty::Vec(n) => format!("vec{n}<f32>"),
        Ty::Mat(n) => format!("mat{n}x{n}<f32>"),
        Ty::Struct(i) => model.structs[*i].wgsl_name.clone(),
        Ty::Array(e, n) => format!("array<{}, {n}>", wgsl_ty(e, model)),
        Ty::Slice(e) => format!("array<{}>", wgsl_ty(e, model)),
        Ty::Unit | Ty::Never | Ty::Error => "i32".into(),
    }
}

/// The WGSL spelling of a struct field's type: arrays of scalars and `Vec2`
/// hold padded elements (`array<rs_pad_f32, N>`), so the struct is valid in
/// uniform buffers.
pub fn field_ty(t: &Ty, model: &Model) -> String {
    match t {
        Ty::Array(e, n) => match crate::ir::pad_of(e) {
            Some(p) => format!("array<{}, {n}>", p.struct_name()),
            None => wgsl_ty(t, model),
        },
        _ => wgsl_ty(t, model),
    }
}

/// The padded element type of a struct field, if it is one.
pub fn padded_field(t: &Ty) -> Option<(Pad, u32)> {
    match t {
        Ty::Array(e, n) => crate::ir::pad_of(e).map(|p| (p, *n)),
        _ => None,
    }
}

/// The padded-element structs the struct `s` uses.
pub fn struct_helpers(s: &Struct) -> Vec<Helper> {
    let mut h: Vec<Helper> = s
        .fields
        .iter()
        .filter_map(|f| padded_field(&f.ty).map(|(p, _)| Helper::PadElem(p)))
        .collect();
    h.sort();
    h.dedup();
    h
}

/// The WGSL of every padded-element struct the model's structs use (to be
/// placed before them when they are checked alone).
pub fn struct_prelude(model: &Model) -> String {
    let mut h: Vec<Helper> = model.structs.iter().flat_map(struct_helpers).collect();
    h.sort();
    h.dedup();
    h.into_iter().map(|h| h.wgsl()).collect()
}

/// WGSL ends a line comment at any of these (the spec's line breaks); user
/// text must not end one, or the rest of the line would become WGSL.
const WGSL_LINE_BREAKS: [char; 7] = [
    '\n', '\u{000B}', '\u{000C}', '\r', '\u{0085}', '\u{2028}', '\u{2029}',
];

/// Doc comments as WGSL line comments: every line break of the user's text
/// starts a new `//` comment and other control characters become spaces, so
/// no text of a doc comment is ever outside a comment.
fn doc_comment(doc: &[String], out: &mut Frag) {
    for line in doc {
        for piece in line.split(WGSL_LINE_BREAKS) {
            let piece: String = piece
                .chars()
                .map(|c| if c.is_control() && c != '\t' { ' ' } else { c })
                .collect();
            let piece = piece.trim_end();
            if piece.is_empty() {
                out.push("//\n");
            } else {
                out.push(&format!("// {piece}\n"));
            }
        }
    }
}

/// Writes one struct declaration. `attrs[i]` is placed before field `i`
/// (layout attributes from the layout pass).
pub fn write_struct(s: &Struct, model: &Model, attrs: &[String]) -> Frag {
    let mut out = Frag::default();
    doc_comment(&s.doc, &mut out);
    let start = out.text.len();
    out.push(&format!("struct {} {{\n", s.wgsl_name));
    out.mark(start, s.sp);
    let mut pads = pad_names(s);
    for (i, f) in s.fields.iter().enumerate() {
        for _ in 0..pad_words(s, i) {
            out.push(&format!("    {}: u32,\n", pads.next().unwrap_or_default()));
        }
        let start = out.text.len();
        let a = attrs.get(i).map(|a| a.as_str()).unwrap_or("");
        out.push(&format!(
            "    {a}{}: {},\n",
            f.wgsl_name,
            field_ty(&f.ty, model)
        ));
        out.mark(start, f.sp);
    }
    for _ in 0..pad_words(s, s.fields.len()) {
        out.push(&format!("    {}: u32,\n", pads.next().unwrap_or_default()));
    }
    out.push("}\n");
    out
}

/// Words of explicit padding before field `k` of `s` (`k == fields.len()`:
/// after the last field); see [`Struct::pads`].
pub fn pad_words(s: &Struct, k: usize) -> u32 {
    s.pads.get(k).copied().unwrap_or(0)
}

/// The padding members' names, in order: `_pad_a`, `_pad_b`, ..
/// ([`crate::names::pad_member`]), skipping any name a field of the struct
/// has.
fn pad_names(s: &Struct) -> impl Iterator<Item = String> + '_ {
    // naga's writers drop a name's trailing `_`s before they make it
    // unique: a field `_pad_a_` would meet `_pad_a` there.
    (0usize..).map(crate::names::pad_member).filter(|n| {
        s.fields
            .iter()
            .all(|f| f.wgsl_name.trim_end_matches('_') != n)
    })
}

/// The padding arguments of a padded element's constructor (`, 0u, 0u, 0u`).
fn pad_zeros(pad: Pad) -> String {
    (0..pad.words()).map(|_| ", 0u").collect()
}

/// A WGSL constructor of `s` from its fields' values (`args`, in field
/// order), with a `0u` for every padding member.
pub fn construct_text(s: &Struct, args: &[String]) -> String {
    let mut all = Vec::new();
    for (k, a) in args.iter().enumerate() {
        all.extend((0..pad_words(s, k)).map(|_| "0u".to_string()));
        all.push(a.clone());
    }
    all.extend((0..pad_words(s, s.fields.len())).map(|_| "0u".to_string()));
    format!("{}({})", s.wgsl_name, all.join(", "))
}

pub fn write_const(c: &Const, model: &Model) -> Frag {
    let mut w = Writer::new(model, &[], Fresh::default());
    w.const_ctx = true;
    let mut out = Frag::default();
    doc_comment(&c.doc, &mut out);
    let start = out.text.len();
    out.push(&format!(
        "const {}: {} = ",
        c.wgsl_name,
        wgsl_ty(&c.ty, model)
    ));
    let v = w.expr(&c.value, true);
    out.append(v);
    out.push(";\n");
    out.mark(start, c.value.sp);
    out
}

/// A function's WGSL and the helpers its text uses beyond `f.helpers`
/// (conversions of padded struct fields). Its locals' fresh names are
/// taken over the module's names (`Model::scope`).
pub fn write_fn_helpers(f: &Function, model: &Model) -> (Frag, Vec<Helper>) {
    let mut fresh = Fresh::over(&model.scope);
    for n in f
        .locals
        .iter()
        .map(|l| &l.wgsl_name)
        .chain(f.params.iter().map(|p| &p.wgsl_name))
    {
        fresh.reserve(n);
    }
    let mut w = Writer::new(model, &f.locals, fresh);
    doc_comment(&f.doc, &mut w.out);
    let start = w.out.text.len();
    let params: Vec<String> = f
        .params
        .iter()
        .filter(|p| !matches!(p.ty, Ty::Slice(_)))
        .map(|p| format!("{}: {}", p.wgsl_name, wgsl_ty(&p.ty, model)))
        .collect();
    let ret = if f.ret == Ty::Unit {
        String::new()
    } else {
        format!(" -> {}", wgsl_ty(&f.ret, model))
    };
    w.out.push(&format!(
        "fn {}({}){ret} {{\n",
        f.wgsl_name,
        params.join(", ")
    ));
    w.out.mark(start, f.name_sp);
    w.indent = 1;
    for p in &f.params {
        let l = &f.locals[p.local];
        if l.wgsl_name != p.wgsl_name {
            w.line(&format!(
                "var {}: {} = {};",
                l.wgsl_name,
                wgsl_ty(&l.ty, model),
                p.wgsl_name
            ));
        }
    }
    let target = if f.ret == Ty::Unit {
        Target::Discard
    } else {
        Target::Return
    };
    w.block_body(&f.body, &target);
    w.out.push("}\n");
    let mut used = w.used;
    used.sort();
    used.dedup();
    (w.out, used)
}

/// Where the value of a block or `if` goes.
#[derive(Clone, Debug)]
enum Target {
    Discard,
    Return,
    Assign(String),
}

struct Writer<'m> {
    model: &'m Model,
    locals: &'m [Local],
    fresh: Fresh,
    out: Frag,
    indent: usize,
    /// Helpers the text uses (padded-field conversions).
    used: Vec<Helper>,
    /// Writing a `const` initialiser: no function calls allowed.
    const_ctx: bool,
}

impl<'m> Writer<'m> {
    fn new(model: &'m Model, locals: &'m [Local], fresh: Fresh) -> Writer<'m> {
        Writer {
            model,
            locals,
            fresh,
            out: Frag::default(),
            indent: 0,
            used: Vec::new(),
            const_ctx: false,
        }
    }

    /// If `e` is a struct field holding padded elements: their kind and count.
    fn padded(&self, e: &Expr) -> Option<(Pad, u32)> {
        let ExprKind::Field(base, name) = &e.kind else {
            return None;
        };
        let Ty::Struct(i) = base.ty else {
            return None;
        };
        let f = self
            .model
            .structs
            .get(i)?
            .fields
            .iter()
            .find(|f| &f.wgsl_name == name)?;
        padded_field(&f.ty)
    }

    /// A field access as stored, without unpadding.
    fn field_raw(&mut self, e: &Expr) -> Frag {
        let mut f = Frag::default();
        if let ExprKind::Field(base, name) = &e.kind {
            let b = self.expr(base, false);
            f.append(b);
            f.push(&format!(".{name}"));
        }
        f.mark(0, e.sp);
        f
    }

    /// `value` (an `array<E, N>`) converted for a padded field.
    fn repad(&mut self, value: &Expr, pad: Pad, n: u32) -> Frag {
        let mut f = Frag::default();
        let elem = pad.struct_name();
        if self.padded(value) == Some((pad, n)) {
            // Another padded field of the same shape: copied as stored.
            return self.field_raw(value);
        }
        match &value.kind {
            // A literal array: pad its elements in place (also valid in `const`).
            ExprKind::Construct(Ty::Array(..), elems) => {
                f.push(&format!("array<{elem}, {n}>("));
                for (k, a) in elems.iter().enumerate() {
                    if k > 0 {
                        f.push(", ");
                    }
                    f.push(&format!("{elem}("));
                    let a = self.expr(a, true);
                    f.append(a);
                    f.push(&format!("{})", pad_zeros(pad)));
                }
                f.push(")");
            }
            // A `const` initialiser cannot call a function: element by element.
            _ if self.const_ctx => {
                let v = self.expr(value, false);
                f.push(&format!("array<{elem}, {n}>("));
                for k in 0..n {
                    if k > 0 {
                        f.push(", ");
                    }
                    f.push(&format!("{elem}("));
                    f.append(v.clone());
                    f.push(&format!("[{k}]{})", pad_zeros(pad)));
                }
                f.push(")");
            }
            _ => {
                let h = Helper::Repad(pad, n);
                self.used.push(h);
                self.used.push(Helper::PadElem(pad));
                f.push(&format!("{}(", h.wgsl_name()));
                let v = self.expr(value, true);
                f.append(v);
                f.push(")");
            }
        }
        f
    }

    fn pad(&mut self) {
        for _ in 0..self.indent {
            self.out.push("    ");
        }
    }

    fn line(&mut self, s: &str) {
        self.pad();
        self.out.push(s);
        self.out.push("\n");
    }

    /// A statement line built from a fragment, recorded against `sp`.
    fn stmt(&mut self, prefix: &str, frag: Frag, suffix: &str, sp: Sp) {
        self.pad();
        let start = self.out.text.len();
        self.out.push(prefix);
        self.out.append(frag);
        self.out.push(suffix);
        self.out.mark(start, sp);
        self.out.push("\n");
    }

    fn ty(&self, t: &Ty) -> String {
        wgsl_ty(t, self.model)
    }

    fn block_body(&mut self, b: &Block, target: &Target) {
        for s in &b.stmts {
            self.stmt_ir(s);
        }
        if let Some(t) = &b.tail {
            self.value(t, target);
        }
    }

    fn stmt_ir(&mut self, s: &Stmt) {
        match s {
            Stmt::Let { local, init, sp } => {
                let l = &self.locals[*local];
                let name = l.wgsl_name.clone();
                let ty = self.ty(&l.ty);
                let keyword = if l.mutable || matches!(l.ty, Ty::Array(..)) {
                    "var"
                } else {
                    "let"
                };
                match init {
                    None => {
                        let f = Frag::default();
                        self.stmt(&format!("var {name}: {ty}"), f, ";", *sp);
                    }
                    Some(e) if is_compound(e) => {
                        self.stmt(&format!("var {name}: {ty}"), Frag::default(), ";", *sp);
                        self.value(e, &Target::Assign(name));
                    }
                    Some(e) => {
                        let f = self.expr(e, true);
                        self.stmt(&format!("{keyword} {name}: {ty} = "), f, ";", *sp);
                    }
                }
            }
            Stmt::Expr(e) => self.stmt_expr(e),
        }
    }

    /// Emits `e` and delivers its value to `target`.
    fn value(&mut self, e: &Expr, target: &Target) {
        match &e.kind {
            ExprKind::If(..) | ExprKind::Block(_) => self.compound(e, target),
            _ if e.ty == Ty::Never || e.ty == Ty::Unit => {
                self.stmt_expr(e);
                if let (Target::Return, Ty::Unit) = (target, &e.ty) {
                    // a unit-returning body: nothing to return
                }
            }
            _ => {
                let f = self.expr(e, true);
                match target {
                    Target::Discard => self.stmt("_ = ", f, ";", e.sp),
                    Target::Return => self.stmt("return ", f, ";", e.sp),
                    Target::Assign(n) => {
                        let n = format!("{n} = ");
                        self.stmt(&n, f, ";", e.sp)
                    }
                }
            }
        }
    }

    /// An `if` or block statement whose branches deliver to `target`.
    fn compound(&mut self, e: &Expr, target: &Target) {
        match &e.kind {
            ExprKind::If(cond, then, els) => {
                let c = self.expr(cond, true);
                self.stmt("if ", c, " {", cond.sp);
                self.indent += 1;
                self.block_body(then, target);
                self.indent -= 1;
                let mut els = els.as_deref();
                loop {
                    match els {
                        None => {
                            self.line("}");
                            break;
                        }
                        Some(
                            inner @ Expr {
                                kind: ExprKind::If(c2, ..),
                                ..
                            },
                        ) if hoists(c2) => {
                            // The condition needs statements of its own: they
                            // must run only when the earlier conditions failed.
                            self.line("} else {");
                            self.indent += 1;
                            self.compound(inner, target);
                            self.indent -= 1;
                            self.line("}");
                            break;
                        }
                        Some(Expr {
                            kind: ExprKind::If(c2, t2, e2),
                            ..
                        }) => {
                            let c = self.expr(c2, true);
                            self.stmt("} else if ", c, " {", c2.sp);
                            self.indent += 1;
                            self.block_body(t2, target);
                            self.indent -= 1;
                            els = e2.as_deref();
                        }
                        Some(other) => {
                            self.line("} else {");
                            self.indent += 1;
                            match &other.kind {
                                ExprKind::Block(b) => self.block_body(b, target),
                                _ => self.value(other, target),
                            }
                            self.indent -= 1;
                            self.line("}");
                            break;
                        }
                    }
                }
            }
            ExprKind::Block(b) => {
                self.line("{");
                self.indent += 1;
                self.block_body(b, target);
                self.indent -= 1;
                self.line("}");
            }
            _ => self.value(e, target),
        }
    }

    fn stmt_expr(&mut self, e: &Expr) {
        match &e.kind {
            ExprKind::If(..) | ExprKind::Block(_) => self.compound(e, &Target::Discard),
            ExprKind::Loop(l) => self.loop_ir(l, e.sp),
            ExprKind::Return(None) => self.stmt("return", Frag::default(), ";", e.sp),
            ExprKind::Return(Some(v)) => self.value(v, &Target::Return),
            ExprKind::Break => self.stmt("break", Frag::default(), ";", e.sp),
            ExprKind::Continue => self.stmt("continue", Frag::default(), ";", e.sp),
            ExprKind::Assign(place, None, value) if self.padded(place).is_some() => {
                let (pad, n) = self.padded(place).unwrap_or((Pad::F32, 0));
                let mut f = self.field_raw(place);
                f.push(" = ");
                let v = self.repad(value, pad, n);
                f.append(v);
                self.stmt("", f, ";", e.sp);
            }
            ExprKind::Assign(place, op, value) => {
                let mut f = self.expr(place, true);
                let op = match op {
                    Some(op) => format!(" {}= ", op.wgsl()),
                    None => " = ".to_string(),
                };
                f.push(&op);
                let v = self.expr(value, true);
                f.append(v);
                self.stmt("", f, ";", e.sp);
            }
            ExprKind::Call(..) if e.ty == Ty::Unit => {
                let f = self.expr(e, true);
                self.stmt("", f, ";", e.sp);
            }
            _ if e.ty == Ty::Unit => {}
            _ => {
                let f = self.expr(e, true);
                self.stmt("_ = ", f, ";", e.sp);
            }
        }
    }

    fn loop_ir(&mut self, l: &Loop, sp: Sp) {
        match l {
            Loop::For {
                var,
                start,
                end,
                body,
            } => {
                let local = &self.locals[*var];
                let (name, ty) = (local.wgsl_name.clone(), self.ty(&local.ty));
                let one = if local.ty == Ty::U32 { "1u" } else { "1i" };
                // Rust evaluates the end of the range once, before the loop.
                self.line("{");
                self.indent += 1;
                let end_name = self.fresh.name(&format!("{name}_end"));
                let ef = self.expr(end, true);
                self.stmt(&format!("let {end_name}: {ty} = "), ef, ";", end.sp);
                let mut head = Frag::default();
                head.push(&format!("for (var {name}: {ty} = "));
                let sf = self.expr(start, true);
                head.append(sf);
                head.push(&format!(
                    "; {name} < {end_name}; {name} = {name} + {one}) {{"
                ));
                self.stmt("", head, "", sp);
                self.indent += 1;
                self.block_body(body, &Target::Discard);
                self.indent -= 1;
                self.line("}");
                self.indent -= 1;
                self.line("}");
            }
            Loop::While { cond, body } if hoists(cond) => {
                // Rust evaluates the condition before every iteration: its
                // statements go inside the loop, ahead of the test.
                self.stmt("loop {", Frag::default(), "", sp);
                self.indent += 1;
                let c = self.expr(cond, true);
                self.stmt("if !(", c, ") { break; }", cond.sp);
                self.block_body(body, &Target::Discard);
                self.indent -= 1;
                self.line("}");
            }
            Loop::While { cond, body } => {
                let c = self.expr(cond, true);
                self.stmt("while ", c, " {", sp);
                self.indent += 1;
                self.block_body(body, &Target::Discard);
                self.indent -= 1;
                self.line("}");
            }
            Loop::Forever { body } => {
                self.stmt("loop {", Frag::default(), "", sp);
                self.indent += 1;
                self.block_body(body, &Target::Discard);
                self.indent -= 1;
                self.line("}");
            }
        }
    }

    /// An expression; `top` is false for operands (which get parentheses).
    fn expr(&mut self, e: &Expr, top: bool) -> Frag {
        let mut f = Frag::default();
        let start = 0;
        match &e.kind {
            ExprKind::Lit(Lit::Float(v, _)) => f.push(&f32_lit(*v)),
            ExprKind::Lit(Lit::Int(v)) => {
                let v = *v;
                match e.ty {
                    Ty::U32 => f.push(&format!("{v}u")),
                    _ if v == i32::MIN as i128 => f.push("i32(-2147483648)"),
                    _ if v < 0 => f.push(&format!("({v}i)")),
                    _ => f.push(&format!("{v}i")),
                }
            }
            ExprKind::Lit(Lit::Bool(b)) => f.push(if *b { "true" } else { "false" }),
            ExprKind::Local(l) => f.push(&self.locals[*l].wgsl_name),
            ExprKind::Const(c) => f.push(&self.model.consts[*c].wgsl_name),
            ExprKind::Unary(op, a) => {
                // `-2147483648` is Rust's `i32::MIN` literal; WGSL's
                // `2147483648i` is not representable, so the negation is
                // folded into the literal.
                if let (UnOp::Neg, ExprKind::Lit(Lit::Int(v)), false) =
                    (op, &a.kind, e.ty == Ty::U32)
                {
                    let lit = Expr {
                        kind: ExprKind::Lit(Lit::Int(-*v)),
                        ..e.clone()
                    };
                    return self.expr(&lit, top);
                }
                let o = match op {
                    UnOp::Neg => "-",
                    UnOp::Not => "!",
                    UnOp::BitNot => "~",
                };
                if !top {
                    f.push("(");
                }
                f.push(o);
                let a = self.expr(a, false);
                f.append(a);
                if !top {
                    f.push(")");
                }
            }
            ExprKind::Binary(op @ (BinOp::And | BinOp::Or), a, b) if hoists(b) => {
                // `b` needs statements of its own: they run only when `a`
                // does not decide the result, as in Rust.
                let tmp = self
                    .fresh
                    .name(if *op == BinOp::And { "and" } else { "or" });
                let af = self.expr(a, true);
                self.stmt(&format!("var {tmp}: bool = "), af, ";", a.sp);
                let test = if *op == BinOp::And {
                    format!("if {tmp} {{")
                } else {
                    format!("if !{tmp} {{")
                };
                // Recorded against `b`, whose statements the block holds.
                self.stmt(&test, Frag::default(), "", b.sp);
                self.indent += 1;
                let bf = self.expr(b, true);
                self.stmt(&format!("{tmp} = "), bf, ";", b.sp);
                self.indent -= 1;
                self.line("}");
                f.push(&tmp);
            }
            ExprKind::Binary(op, a, b) => {
                let vec_cmp = matches!(a.ty, Ty::Vec(_)) && matches!(op, BinOp::Eq | BinOp::Ne);
                if vec_cmp {
                    f.push(if *op == BinOp::Eq { "all(" } else { "any(" });
                } else if !top {
                    f.push("(");
                }
                // A left operand of the same precedence needs no parentheses
                // (WGSL's + - and * / % chains are left-associative): long
                // sums stay flat instead of nesting one level per term,
                // which WGSL front ends limit.
                let chain = |o: &BinOp| match o {
                    BinOp::Add | BinOp::Sub => 1,
                    BinOp::Mul | BinOp::Div | BinOp::Rem => 2,
                    BinOp::BitAnd => 3,
                    BinOp::BitOr => 4,
                    BinOp::BitXor => 5,
                    BinOp::And => 6,
                    BinOp::Or => 7,
                    _ => 0,
                };
                let flat = !vec_cmp
                    && chain(op) != 0
                    && matches!(&a.kind, ExprKind::Binary(inner, ..) if chain(inner) == chain(op) && !hoists(a));
                let a = self.expr(a, flat);
                f.append(a);
                f.push(&format!(" {} ", op.wgsl()));
                let b = self.expr(b, false);
                f.append(b);
                if vec_cmp || !top {
                    f.push(")");
                }
            }
            ExprKind::Call(fi, args) => {
                let name = self.model.fns[*fi].wgsl_name.clone();
                self.call(&mut f, &name, args);
            }
            ExprKind::Builtin(name, args) => self.call(&mut f, name, args),
            ExprKind::Helper(h, args) => {
                let name = h.wgsl_name();
                self.call(&mut f, &name, args);
            }
            ExprKind::Construct(Ty::Struct(si), args) => {
                let fields: Vec<Option<(Pad, u32)>> = self.model.structs[*si]
                    .fields
                    .iter()
                    .map(|fl| padded_field(&fl.ty))
                    .collect();
                let st = &self.model.structs[*si];
                let pads: Vec<u32> = (0..=st.fields.len()).map(|k| pad_words(st, k)).collect();
                f.push(&st.wgsl_name.clone());
                f.push("(");
                let mut first = true;
                let mut sep = |f: &mut Frag| {
                    if !std::mem::take(&mut first) {
                        f.push(", ");
                    }
                };
                for (k, a) in args.iter().enumerate() {
                    for _ in 0..pads.get(k).copied().unwrap_or(0) {
                        sep(&mut f);
                        f.push("0u");
                    }
                    sep(&mut f);
                    let v = match fields.get(k).copied().flatten() {
                        Some((pad, n)) => self.repad(a, pad, n),
                        None => self.expr(a, true),
                    };
                    f.append(v);
                }
                for _ in 0..pads.get(args.len()).copied().unwrap_or(0) {
                    sep(&mut f);
                    f.push("0u");
                }
                f.push(")");
            }
            ExprKind::Construct(t, args) => {
                let name = self.ty(t);
                self.call(&mut f, &name, args);
            }
            ExprKind::Field(..) if self.const_ctx && self.padded(e).is_some() => {
                let (pad, n) = self.padded(e).unwrap_or((Pad::F32, 0));
                let raw = self.field_raw(e);
                f.push(&format!("array<{}, {n}>(", pad.wgsl()));
                for k in 0..n {
                    if k > 0 {
                        f.push(", ");
                    }
                    f.append(raw.clone());
                    f.push(&format!("[{k}].v"));
                }
                f.push(")");
            }
            ExprKind::Field(..) if self.padded(e).is_some() => {
                // A padded field read whole: back to `array<E, N>`.
                let (pad, n) = self.padded(e).unwrap_or((Pad::F32, 0));
                let h = Helper::Unpad(pad, n);
                self.used.push(h);
                self.used.push(Helper::PadElem(pad));
                f.push(&format!("{}(", h.wgsl_name()));
                let raw = self.field_raw(e);
                f.append(raw);
                f.push(")");
            }
            ExprKind::Field(base, name) => {
                let b = self.expr(base, false);
                f.append(b);
                f.push(&format!(".{name}"));
            }
            ExprKind::Index(base, index) if self.padded(base).is_some() => {
                // One element of a padded field: its `v`.
                let b = self.field_raw(base);
                f.append(b);
                f.push("[");
                let i = self.expr(index, true);
                f.append(i);
                f.push("].v");
            }
            ExprKind::Index(base, index) => {
                let b = self.expr(base, false);
                f.append(b);
                f.push("[");
                let i = self.expr(index, true);
                f.append(i);
                f.push("]");
            }
            ExprKind::Cast(v, to) => {
                let from = v.ty.clone();
                let inner = self.expr(v, true);
                match (&from, to) {
                    (a, b) if a == b => {
                        f.push("(");
                        f.append(inner);
                        f.push(")");
                    }
                    // A constant cannot call the helper; it is never NaN or
                    // infinite (WGSL rejects those in constants), so the
                    // saturating cast is a const-expression of the value.
                    (Ty::F32, Ty::I32 | Ty::U32) if self.const_ctx => {
                        let (t, max, limit) = if *to == Ty::I32 {
                            ("i32", "2147483647i", "2147483648.0f")
                        } else {
                            ("u32", "4294967295u", "4294967296.0f")
                        };
                        f.push(&format!("select({t}("));
                        f.append(inner.clone());
                        f.push(&format!("), {max}, "));
                        f.append(inner);
                        f.push(&format!(" >= {limit})"));
                    }
                    (Ty::F32, Ty::I32) | (Ty::F32, Ty::U32) => {
                        let h = if *to == Ty::I32 {
                            Helper::F32ToI32
                        } else {
                            Helper::F32ToU32
                        };
                        f.push(&format!("{}(", h.wgsl_name()));
                        f.append(inner);
                        f.push(")");
                    }
                    (Ty::I32, Ty::U32) | (Ty::U32, Ty::I32) => {
                        f.push(&format!("bitcast<{}>(", self.ty(to)));
                        f.append(inner);
                        f.push(")");
                    }
                    (Ty::Bool, _) => {
                        let one = if *to == Ty::U32 { "1u" } else { "1i" };
                        let zero = if *to == Ty::U32 { "0u" } else { "0i" };
                        f.push(&format!("select({zero}, {one}, "));
                        f.append(inner);
                        f.push(")");
                    }
                    _ => {
                        f.push(&format!("{}(", self.ty(to)));
                        f.append(inner);
                        f.push(")");
                    }
                }
            }
            ExprKind::If(..) | ExprKind::Block(_) => {
                // Hoisted in front of the statement being written.
                let tmp = self.fresh.name("tmp");
                let ty = self.ty(&e.ty);
                // Recorded against the expression: the block that follows
                // has no range of its own (see `valid::preceding`).
                self.stmt(&format!("var {tmp}: {ty};"), Frag::default(), "", e.sp);
                self.compound(e, &Target::Assign(tmp.clone()));
                f.push(&tmp);
            }
            ExprKind::Loop(_)
            | ExprKind::Return(_)
            | ExprKind::Break
            | ExprKind::Continue
            | ExprKind::Assign(..) => {
                // Diverging or unit expressions in operand position: emit them
                // as statements; their "value" is never used.
                self.stmt_expr(e);
                let tmp = self.fresh.name("unreachable");
                let ty = self.ty(&e.ty);
                self.line(&format!("var {tmp}: {ty};"));
                f.push(&tmp);
            }
        }
        f.mark(start, e.sp);
        f
    }

    fn call(&mut self, f: &mut Frag, name: &str, args: &[Expr]) {
        f.push(name);
        f.push("(");
        let mut written = 0;
        for a in args {
            // A slice is its module-scope binding: a callee reads it
            // there, and `arrayLength` takes its address.
            let slice = matches!(a.ty, Ty::Slice(_));
            if slice && name != "arrayLength" {
                continue;
            }
            if written > 0 {
                f.push(", ");
            }
            if slice {
                f.push("&");
            }
            let a = self.expr(a, true);
            f.append(a);
            written += 1;
        }
        f.push(")");
    }
}

/// Whether writing `e` as an expression emits statements in front of it
/// (a value-producing `if` or block, or a diverging expression somewhere in
/// it).
fn hoists(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Lit(_) | ExprKind::Local(_) | ExprKind::Const(_) => false,
        ExprKind::Unary(_, a) | ExprKind::Field(a, _) | ExprKind::Cast(a, _) => hoists(a),
        ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => hoists(a) || hoists(b),
        ExprKind::Call(_, args)
        | ExprKind::Builtin(_, args)
        | ExprKind::Helper(_, args)
        | ExprKind::Construct(_, args) => args.iter().any(hoists),
        ExprKind::If(..)
        | ExprKind::Block(_)
        | ExprKind::Loop(_)
        | ExprKind::Return(_)
        | ExprKind::Break
        | ExprKind::Continue
        | ExprKind::Assign(..) => true,
    }
}

fn is_compound(e: &Expr) -> bool {
    matches!(e.kind, ExprKind::If(..) | ExprKind::Block(_))
}
