//! Expressions: literals, paths, operators and their types.

use super::*;

impl FnCx<'_> {
    pub(super) fn expr(&mut self, e: &syn::Expr, expected: Option<&Ty>) -> Expr {
        let out = self.expr_inner(e, expected);
        self.expect(&out, expected);
        out
    }

    /// An operand of a larger expression.
    pub(super) fn operand(&mut self, e: &syn::Expr, expected: Option<&Ty>) -> Expr {
        self.nesting += 1;
        let out = self.expr(e, expected);
        self.nesting -= 1;
        out
    }

    pub(super) fn expr_inner(&mut self, e: &syn::Expr, expected: Option<&Ty>) -> Expr {
        let sp = Sp::of_expr(e);
        super::check_attrs(expr_attrs(e), self.errors);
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
                        // WGSL has no unary minus on matrices: `m * -1.0`
                        // is the same exact negation, lane by lane.
                        Ty::Mat(_) => {
                            let k = self.float(-1.0, sp);
                            mk(ExprKind::Binary(BinOp::Mul, Box::new(operand), Box::new(k)), t)
                        }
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
                let (to, from) = (self.root_locals(&a.left), self.root_locals(&a.right));
                if let Some(&t) = to.first() {
                    self.link(t, &from);
                }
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
                self.slice_ok = true;
                let base = self.operand(&ix.expr, None);
                self.slice_ok = false;
                self.note_index(&ix.index);
                let index = self.operand(&ix.index, None);
                let it = self.resolve(&index.ty);
                if !matches!(it, Ty::I32 | Ty::U32 | Ty::IntVar(_) | Ty::Error) {
                    let n = self.tyname(&it);
                    return self.err(index.sp, format!("an array index must be an integer, found `{n}`"));
                }
                self.check_usize_index(&index);
                match self.resolve(&base.ty) {
                    Ty::Array(elem, _) | Ty::Slice(elem) => {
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
                // Like rustc, an unsuffixed integer literal cast to an
                // integer type is of that type (`4000000000 as u32` is a
                // u32, not an out-of-range i32).
                // Parentheses vanish in rustc's typing: `(4000000000) as
                // u32` is the same literal.
                let unsuffixed_int = matches!(
                    names::peel(&c.expr),
                    syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Int(i), .. }) if i.suffix().is_empty()
                );
                let hint = (unsuffixed_int && matches!(target, Ty::I32 | Ty::U32)).then(|| target.clone());
                let value = self.operand(&c.expr, hint.as_ref());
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
                // An integer not typed yet may default to `i32` when the
                // function is finished: checked then (`usize_casts`),
                // unless it is known to be at least zero (`i as usize`
                // with `i` over `0..4`), which both sides cast alike.
                let at_least_zero = self.max_value(&c.expr).is_some();
                if is_usize(&c.ty) && matches!(from, Ty::IntVar(_)) && !at_least_zero {
                    self.deferred_usize_casts.push((sp, value.ty.clone()));
                }
                if is_usize(&c.ty) && (from == Ty::F32 || (from == Ty::I32 && !at_least_zero)) {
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
            // A WGSL constant is one expression: an `if` or a block would
            // need statements in front of it, which a constant has nowhere
            // to keep.
            syn::Expr::If(_) | syn::Expr::Block(_) if self.const_mode => self.err(
                sp,
                "`if` and blocks are not supported in a constant of a light model (a WGSL \
                 constant is one expression); give each case its own constant, or compute the \
                 value in a function",
            ),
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
                // `[f(x); N]` evaluates `f(x)` once, as Rust does: a block
                // that binds it, then N copies of the local (a constant
                // holds no calls, and literals or locals cost nothing to
                // repeat).
                let trivial = matches!(
                    v.kind,
                    ExprKind::Local(_) | ExprKind::Lit(..) | ExprKind::Const(_)
                );
                if n > 1 && !trivial && !self.const_mode {
                    let local = self.locals.len();
                    self.locals.push(Local {
                        wgsl_name: self.fresh.name("repeated"),
                        ty: v.ty.clone(),
                        mutable: false,
                    });
                    let elem = Expr {
                        kind: ExprKind::Local(local),
                        ty: v.ty.clone(),
                        sp: v.sp,
                    };
                    let block = Block {
                        stmts: vec![Stmt::Let {
                            local,
                            init: Some(v),
                            sp,
                        }],
                        tail: Some(mk(
                            ExprKind::Construct(ty.clone(), vec![elem; n as usize]),
                            ty.clone(),
                        )),
                        sp,
                    };
                    return mk(ExprKind::Block(Box::new(block)), ty);
                }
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
    pub(super) fn check_hoistable(&mut self, sp: Sp, block: &syn::Block) {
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

    pub(super) fn lit(&mut self, lit: &syn::Lit, sp: Sp, expected: Option<&Ty>) -> Expr {
        let mk = |kind, ty| Expr { kind, ty, sp };
        match lit {
            syn::Lit::Float(f) => match f.suffix() {
                "" | "f32" => match f.base10_parse::<f32>() {
                    Ok(v) if v.is_finite() => {
                        let how = if f.suffix().is_empty() {
                            // f32 holds it, so f64 does too.
                            let wide = f.base10_parse::<f64>().unwrap_or(v as f64);
                            FloatLit::Untyped { wide }
                        } else {
                            FloatLit::Typed
                        };
                        mk(ExprKind::Lit(Lit::Float(v, how)), Ty::F32)
                    }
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
                    "f32" => return mk(ExprKind::Lit(Lit::Float(value as f32, FloatLit::Typed)), Ty::F32),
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

    pub(super) fn float(&self, v: f32, sp: Sp) -> Expr {
        Expr {
            kind: ExprKind::Lit(Lit::Float(v, FloatLit::Typed)),
            ty: Ty::F32,
            sp,
        }
    }

    pub(super) fn path_expr(&mut self, p: &syn::ExprPath, sp: Sp) -> Expr {
        if p.qself.is_some() {
            return self.err(sp, "qualified paths (`<T as Trait>::...`) are not supported in a light model; call the method on the value, e.g. `x.sqrt()`");
        }
        let segs = names::segments(&p.path);
        if segs.len() == 1 {
            let name = &segs[0];
            if let Some(l) = self.lookup(name) {
                if self.const_mode {
                    return self.err(sp, "a constant cannot use local variables");
                }
                if matches!(self.locals[l].ty, Ty::Slice(_)) && !std::mem::take(&mut self.slice_ok)
                {
                    return self.err(sp, format!("the slice `{name}` can be iterated (`for &l in {name}`), indexed (`{name}[i]`), measured (`{name}.len()`) or passed on to a function's slice parameter of the same name, nothing else: on the GPU it is the storage binding `{name}`, not a value"));
                }
                self.slice_ok = false;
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
        if let Some(n) = self.mat_owner(&segs[..segs.len() - 1]) {
            return self.mat_const(n, &last, sp);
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

    pub(super) fn binary(&mut self, b: &syn::ExprBinary, sp: Sp) -> Expr {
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
        // Operands of arithmetic and comparisons share one type in Rust.
        let arith_or_cmp = matches!(
            op,
            BinOp::Add
                | BinOp::Sub
                | BinOp::Mul
                | BinOp::Div
                | BinOp::Rem
                | BinOp::Lt
                | BinOp::Le
                | BinOp::Gt
                | BinOp::Ge
                | BinOp::Eq
                | BinOp::Ne
        );
        let roots = if arith_or_cmp {
            let mut r = self.root_locals(&b.left);
            r.extend(self.root_locals(&b.right));
            self.link_all(&r);
            r
        } else {
            Vec::new()
        };
        // A `usize` module constant makes the product a `usize` one too
        // (`(i * N) % 4`). A product whose largest value is known and below
        // 2^32 (`i * 3` with `i` over `0..N`, `L * 2`) is the same on both
        // sides: accepted. naga evaluates constant `u32` products wrapping,
        // so constants alone are no exception.
        let bounded = self
            .max_value(&b.left)
            .zip(self.max_value(&b.right))
            .and_then(|(x, y)| x.checked_mul(y))
            .is_some_and(|m| m < 1 << 32);
        let known_usize =
            !bounded && (self.is_usize_operand(&b.left) || self.is_usize_operand(&b.right));
        let in_index = self
            .index_products
            .contains(&(b as *const syn::ExprBinary as usize));
        if op == BinOp::Mul && !known_usize && !in_index && !bounded && !roots.is_empty() {
            self.deferred_products.push((Sp::of(&b.op), roots));
        }
        if op == BinOp::Mul && known_usize && !in_index {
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
            // `x op= y` as `x = f(x, y)` where WGSL has no such operator
            // (places have no side effects): bool `^` is `!=`; f32 `%` is
            // the helper, except in a constant, where naga's evaluator
            // computes `%` as Rust does (fmod) and no function is callable.
            let rt = self.resolve(&result);
            let rewritten = match rt {
                Ty::Bool if op == BinOp::BitXor => Some(ExprKind::Binary(
                    BinOp::Ne,
                    Box::new(place.clone()),
                    Box::new(rhs.clone()),
                )),
                Ty::F32 if op == BinOp::Rem && !self.const_mode => {
                    self.deps_helpers.insert(Helper::Rem);
                    Some(ExprKind::Helper(
                        Helper::Rem,
                        vec![place.clone(), rhs.clone()],
                    ))
                }
                _ => None,
            };
            if let Some(kind) = rewritten {
                let value = Expr { kind, ty: rt, sp };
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
        // WGSL has no `^` on bools; `!=` is the same function.
        let op = if op == BinOp::BitXor && self.resolve(&ty) == Ty::Bool {
            BinOp::Ne
        } else {
            op
        };
        if op == BinOp::Rem && self.resolve(&ty) == Ty::F32 && !self.const_mode {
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
    pub(super) fn is_u32_expr(&self, e: &syn::Expr) -> bool {
        match names::peel(e) {
            syn::Expr::Cast(c) => matches!(&*c.ty, syn::Type::Path(p) if p.path.is_ident("u32")),
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.suffix() == "u32",
            e => self
                .local_of(e)
                .is_some_and(|l| self.u32_locals.contains(&l)),
        }
    }

    /// Whether `e` is a `usize` by its syntax: a cast to `usize`, a
    /// `usize` literal, a local declared or initialised as one, or a sum or
    /// difference of such.
    pub(super) fn is_usize_expr(&self, e: &syn::Expr) -> bool {
        match names::peel(e) {
            syn::Expr::Cast(c) => is_usize(&c.ty),
            // A slice's `len()`.
            syn::Expr::MethodCall(m) => m.method == "len" && m.args.is_empty(),
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.suffix() == "usize",
            syn::Expr::Binary(b) if matches!(b.op, syn::BinOp::Add(_) | syn::BinOp::Sub(_)) => {
                self.is_usize_expr(&b.left) || self.is_usize_expr(&b.right)
            }
            e => self
                .local_of(e)
                .is_some_and(|l| self.usize_locals.contains(&l)),
        }
    }

    /// Whether `e` is a `usize` by its syntax (see `is_usize_expr`) or
    /// names a module constant declared `usize` (not shadowed by a local),
    /// or is arithmetic on one (`N / 2`, `k * N`).
    pub(super) fn is_usize_operand(&self, e: &syn::Expr) -> bool {
        self.is_usize_expr(e)
            || match names::peel(e) {
                syn::Expr::Binary(b) if is_arith(&b.op) => {
                    self.is_usize_operand(&b.left) || self.is_usize_operand(&b.right)
                }
                e => self
                    .module_const_name(e)
                    .is_some_and(|n| self.cx.usize_consts.contains(&n)),
            }
    }

    /// The module constant `e` names (`N` or `self::N`), where no local of
    /// that name hides it.
    fn module_const_name(&self, e: &syn::Expr) -> Option<String> {
        let syn::Expr::Path(p) = e else { return None };
        let name = item_path_name(p)?;
        let hidden = p.path.segments.len() == 1 && self.lookup(&name).is_some();
        (!hidden && self.cx.consts.contains_key(&name)).then_some(name)
    }

    /// The largest value `e` can have, where `e` is known at compile time to
    /// lie between 0 and that value, with no step on the way wrapping: a
    /// non-negative integer literal; a `usize` or `u32` module constant
    /// with a known value; a local recorded in `local_max`; a cast to
    /// `usize` of such a value, or to `u32` where it fits; sums and
    /// products of such values that fit their type (`i32::MAX` where the
    /// type may be `i32`, `u32::MAX` for a `u32`); a quotient or remainder
    /// of such a value, or a remainder of an unsigned value by one; and a
    /// constant minus such a value no larger than it (`N - 1 - i`). `None`
    /// where that is not known (an `i32` value may be negative, and
    /// `x as u32 as usize` of a negative `x` is near 2^32 on the GPU and
    /// near 2^64 on the CPU).
    pub(super) fn max_value(&self, e: &syn::Expr) -> Option<u128> {
        match names::peel(e) {
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.base10_parse::<u128>().ok(),
            syn::Expr::Cast(c) => {
                if is_usize(&c.ty) {
                    self.max_value(&c.expr)
                } else if matches!(&*c.ty, syn::Type::Path(p) if p.path.is_ident("u32")) {
                    self.max_value(&c.expr).filter(|&m| m <= u32::MAX as u128)
                } else {
                    None
                }
            }
            syn::Expr::Binary(b) => match b.op {
                syn::BinOp::Add(_) => self.fits(
                    e,
                    self.max_value(&b.left)?
                        .checked_add(self.max_value(&b.right)?)?,
                ),
                syn::BinOp::Mul(_) => self.fits(
                    e,
                    self.max_value(&b.left)?
                        .checked_mul(self.max_value(&b.right)?)?,
                ),
                // A value minus one no larger than its smallest value stays
                // in range (`N - 1 - i`, `i - 1` with `i` over `1..4`);
                // other differences may go below zero.
                syn::BinOp::Sub(_) => {
                    let l = self.max_value(&b.left)?;
                    let r = self.max_value(&b.right)?;
                    (self.min_value(&b.left)? >= r).then_some(l)
                }
                // The divisor is not negative (known, or unsigned): the
                // quotient is at most the dividend.
                syn::BinOp::Div(_) => {
                    if self.max_value(&b.right).is_none() && !self.is_unsigned(&b.right) {
                        return None;
                    }
                    self.max_value(&b.left)
                }
                syn::BinOp::Rem(_) => {
                    let r = self.max_value(&b.right).map(|r| r.saturating_sub(1));
                    match (self.max_value(&b.left), r) {
                        (Some(l), Some(r)) => Some(l.min(r)),
                        (Some(l), None) => Some(l),
                        // Of a value the two sides agree on only (a `u32`,
                        // a `u32` cast to `usize`, a slice's length): a
                        // `usize` below zero (a difference) wraps
                        // differently on the two sides, a `u32` alike.
                        (None, Some(r)) if self.agrees_unsigned(&b.left) => Some(r),
                        _ => None,
                    }
                }
                _ => None,
            },
            e => match self.local_of(e) {
                Some(l) => self.local_max.get(&l).copied(),
                None => self.const_value(e),
            },
        }
    }

    /// A smallest value of `e`, where `e` is known to be at least zero:
    /// its exact value for constants, the start of a `for` variable's range,
    /// sums and products of these; 0 for other values `max_value` bounds.
    pub(super) fn min_value(&self, e: &syn::Expr) -> Option<u128> {
        self.max_value(e)?;
        if let Some(c) = self.const_value(e) {
            return Some(c);
        }
        Some(match names::peel(e) {
            syn::Expr::Binary(b) if matches!(b.op, syn::BinOp::Add(_)) => {
                self.min_value(&b.left)? + self.min_value(&b.right)?
            }
            syn::Expr::Binary(b) if matches!(b.op, syn::BinOp::Mul(_)) => {
                self.min_value(&b.left)? * self.min_value(&b.right)?
            }
            syn::Expr::Cast(c) => self.min_value(&c.expr)?,
            e => self
                .local_of(e)
                .and_then(|l| self.local_min.get(&l).copied())
                .unwrap_or(0),
        })
    }

    /// Whether `e` is an unsigned value with one value on both sides: a
    /// `u32` (see `is_u32_typed`), a `u32` cast to `usize`, or a slice's
    /// `len()`.
    fn agrees_unsigned(&self, e: &syn::Expr) -> bool {
        match names::peel(e) {
            syn::Expr::Cast(c) if is_usize(&c.ty) => self.is_u32_typed(&c.expr),
            syn::Expr::MethodCall(m) => m.method == "len" && m.args.is_empty(),
            e => self.is_u32_typed(e),
        }
    }

    /// Whether `e` is a `u32` (not a `usize`) by what the function says of
    /// it: a `u32` by its syntax, a `u32` parameter, or arithmetic on one.
    fn is_u32_typed(&self, e: &syn::Expr) -> bool {
        if self.is_usize_operand(e) {
            return false;
        }
        match names::peel(e) {
            syn::Expr::Binary(b) if is_arith(&b.op) => {
                self.is_u32_typed(&b.left) || self.is_u32_typed(&b.right)
            }
            e => {
                self.is_u32_expr(e)
                    || self.local_of(e).is_some_and(|l| {
                        self.param_locals.contains(&l)
                            && matches!(self.resolve(&self.locals[l].ty), Ty::U32)
                    })
            }
        }
    }

    /// `m`, where the type of `e` holds it without wrapping on either side:
    /// an unsigned value up to `u32::MAX` (a `usize` is 32 bits on the
    /// GPU), anything else (maybe an `i32`) up to `i32::MAX`.
    fn fits(&self, e: &syn::Expr, m: u128) -> Option<u128> {
        let max = if self.is_unsigned(e) {
            u32::MAX as u128
        } else {
            i32::MAX as u128
        };
        (m <= max).then_some(m)
    }

    /// Whether `e` is unsigned by what the function says of it: a `usize`
    /// or `u32` by its syntax, a local whose type is `u32` by now (a `u32`
    /// parameter), a `usize` or `u32` module constant, or arithmetic on one
    /// (both operands of Rust's arithmetic have one type).
    pub(super) fn is_unsigned(&self, e: &syn::Expr) -> bool {
        if self.is_usize_operand(e) || self.is_u32_expr(e) {
            return true;
        }
        match names::peel(e) {
            syn::Expr::Binary(b) if is_arith(&b.op) => {
                self.is_unsigned(&b.left) || self.is_unsigned(&b.right)
            }
            e => match self.local_of(e) {
                Some(l) => matches!(self.resolve(&self.locals[l].ty), Ty::U32),
                None => self
                    .module_const_name(e)
                    .is_some_and(|n| self.cx.uint_consts.contains_key(&n)),
            },
        }
    }

    /// The exact value of an unsigned expression of literals and module
    /// constants (see `uint_value`), where no local is involved.
    fn const_value(&self, e: &syn::Expr) -> Option<u128> {
        if !self.root_locals(e).is_empty() {
            return None;
        }
        // Every step within the type: `u32::MAX` for an unsigned value (the
        // GPU's usize too), `i32::MAX` where it may be an `i32`.
        let cap = if self.is_unsigned(e) {
            u32::MAX as u128
        } else {
            i32::MAX as u128
        };
        uint_value(e, &self.cx.uint_consts, cap)
    }

    pub(super) fn binary_ty(&mut self, op: BinOp, l: &Ty, r: &Ty, sp: Sp) -> Ty {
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
            BinOp::Rem if l == Ty::Vec(4) || r == Ty::Vec(4) => {
                self.errors.at(
                    sp,
                    "operator `%` on `Vec4` is not one function on every CPU: where glam's Vec4 \
                     is a SIMD type (x86-64, aarch64, wasm with simd128) it computes \
                     `a - floor(a / b) * b`, elsewhere Rust's truncating `%` lane by lane, as \
                     WGSL does; write the one you mean lane by lane, e.g. \
                     `Vec4::new(v.x % b, v.y % b, v.z % b, v.w % b)`",
                );
                Ty::Error
            }
            BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Rem => {
                if op == BinOp::Div {
                    if l.is_float_like() || r.is_float_like() {
                        self.ops.div += 1;
                    }
                } else {
                    self.ops.arith += 1;
                }
                match (&l, &r) {
                    // glam's matrix operators: products by a vector, a
                    // matrix and a scalar, sums and differences.
                    (Ty::Mat(a), Ty::Vec(b)) if a == b && op == BinOp::Mul => {
                        let n = *a as u32;
                        self.ops.arith += 2 * n * n - n - 1;
                        r.clone()
                    }
                    (Ty::Mat(a), Ty::Mat(b)) if a == b && op == BinOp::Mul => {
                        let n = *a as u32;
                        self.ops.arith += n * (2 * n * n - n) - 1;
                        l.clone()
                    }
                    (Ty::Mat(a), Ty::Mat(b)) if a == b && matches!(op, BinOp::Add | BinOp::Sub) => {
                        self.ops.arith += (*a as u32).pow(2) - 1;
                        l.clone()
                    }
                    (Ty::Mat(n), Ty::F32) | (Ty::F32, Ty::Mat(n)) if op == BinOp::Mul => {
                        self.ops.arith += (*n as u32).pow(2) - 1;
                        Ty::Mat(*n)
                    }
                    (Ty::Mat(n), _) | (_, Ty::Mat(n)) => {
                        let (a, b) = (self.tyname(&l), self.tyname(&r));
                        let hint = match (op, &l, &r) {
                            (BinOp::Mul, Ty::Vec(_), Ty::Mat(_)) => "; glam multiplies a column vector on the right: write `m * v`, or `m.transpose() * v` for the row-vector product".to_string(),
                            (BinOp::Div, Ty::Mat(_), Ty::F32) => "; WGSL has no matrix division: multiply by `1.0 / s`".to_string(),
                            _ => format!("; Mat{n} supports `*` by a Vec{n}, a Mat{n} or an f32, and `+` and `-` of two Mat{n}"),
                        };
                        self.errors.at(
                            sp,
                            format!("operator `{}` is not defined for `{a}` and `{b}` in a light model{hint}", op.wgsl()),
                        );
                        Ty::Error
                    }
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
}

/// An expression's own attributes (`#[cfg(..)] x = 1.0;` puts them on the
/// assignment).
fn expr_attrs(e: &syn::Expr) -> &[syn::Attribute] {
    use syn::Expr as E;
    match e {
        E::Array(x) => &x.attrs,
        E::Assign(x) => &x.attrs,
        E::Async(x) => &x.attrs,
        E::Await(x) => &x.attrs,
        E::Binary(x) => &x.attrs,
        E::Block(x) => &x.attrs,
        E::Break(x) => &x.attrs,
        E::Call(x) => &x.attrs,
        E::Cast(x) => &x.attrs,
        E::Closure(x) => &x.attrs,
        E::Const(x) => &x.attrs,
        E::Continue(x) => &x.attrs,
        E::Field(x) => &x.attrs,
        E::ForLoop(x) => &x.attrs,
        E::Group(x) => &x.attrs,
        E::If(x) => &x.attrs,
        E::Index(x) => &x.attrs,
        E::Infer(x) => &x.attrs,
        E::Let(x) => &x.attrs,
        E::Lit(x) => &x.attrs,
        E::Loop(x) => &x.attrs,
        E::Macro(x) => &x.attrs,
        E::Match(x) => &x.attrs,
        E::MethodCall(x) => &x.attrs,
        E::Paren(x) => &x.attrs,
        E::Path(x) => &x.attrs,
        E::Range(x) => &x.attrs,
        E::RawAddr(x) => &x.attrs,
        E::Reference(x) => &x.attrs,
        E::Repeat(x) => &x.attrs,
        E::Return(x) => &x.attrs,
        E::Struct(x) => &x.attrs,
        E::Try(x) => &x.attrs,
        E::TryBlock(x) => &x.attrs,
        E::Tuple(x) => &x.attrs,
        E::Unary(x) => &x.attrs,
        E::Unsafe(x) => &x.attrs,
        E::While(x) => &x.attrs,
        E::Yield(x) => &x.attrs,
        _ => &[],
    }
}
