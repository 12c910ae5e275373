//! The function context: blocks, statements, expressions and places.

use super::*;

pub(super) struct FnCx<'a> {
    pub(super) cx: &'a ModuleCx,
    pub(super) errors: &'a mut Errors,
    pub(super) locals: Vec<Local>,
    pub(super) scopes: Vec<Vec<(String, usize)>>,
    pub(super) int_vars: Vec<Option<Ty>>,
    pub(super) ret: Ty,
    pub(super) const_mode: bool,
    pub(super) loops: Vec<bool>,
    pub(super) fresh: Fresh,
    pub(super) deps_fns: BTreeSet<usize>,
    pub(super) deps_consts: BTreeSet<usize>,
    pub(super) deps_helpers: BTreeSet<Helper>,
    pub(super) deps_structs: BTreeSet<usize>,
    pub(super) call_sites: Vec<(usize, Sp)>,
    pub(super) ops: OpCounts,
    /// Depth of expressions nested inside other expressions (for hoisting).
    pub(super) nesting: usize,
    /// Blocks open around the current one (the function body is 1): WGSL
    /// allows 127 nested braces in a function.
    pub(super) blocks: usize,
    /// Locals declared `usize` or initialised from a `usize` expression.
    pub(super) usize_locals: Vec<usize>,
    /// Locals that are `u32` by their syntax (declared so, initialised from a
    /// `u32` cast or literal, or counting over such a range): never an index.
    u32_locals: Vec<usize>,
    /// Locals that are function parameters (never `usize` in a light model).
    pub(super) param_locals: Vec<usize>,
    /// Set while lowering the one place a slice parameter may appear: an
    /// index's base, `.len()`'s receiver, a slice argument of a call.
    pub(super) slice_ok: bool,
}

impl<'a> FnCx<'a> {
    pub(super) fn new(
        cx: &'a ModuleCx,
        ret: Ty,
        errors: &'a mut Errors,
        const_mode: bool,
    ) -> FnCx<'a> {
        let mut fresh = Fresh::over(&cx.module_set);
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
            slice_ok: false,
        }
    }

    /// Rust indexes arrays with `usize`; a light model's parameters are never
    /// `usize`, so indexing with one (or with an `i32` value) is a Rust type
    /// error: say so here, once, instead of leaving rustc to report it for
    /// the function and each of its twins.
    pub(super) fn check_usize_index(&mut self, index: &Expr) {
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

    pub(super) fn bind(&mut self, name: &str, local: usize) {
        if let Some(s) = self.scopes.last_mut() {
            s.push((name.to_string(), local));
        }
    }

    pub(super) fn lookup(&self, name: &str) -> Option<usize> {
        for scope in self.scopes.iter().rev() {
            for (n, l) in scope.iter().rev() {
                if n == name {
                    return Some(*l);
                }
            }
        }
        None
    }

    pub(super) fn err(&mut self, sp: Sp, msg: impl std::fmt::Display) -> Expr {
        self.errors.at(sp, msg);
        Expr {
            kind: ExprKind::Lit(Lit::Bool(false)),
            ty: Ty::Error,
            sp,
        }
    }

    pub(super) fn tyname(&self, t: &Ty) -> String {
        ty_name(&self.resolve(t), self.cx)
    }

    pub(super) fn expect(&mut self, e: &Expr, expected: Option<&Ty>) {
        if let Some(t) = expected {
            let t = t.clone();
            self.unify(&e.ty.clone(), &t, e.sp);
        }
    }

    // ---- blocks and statements ----

    pub(super) fn block(&mut self, b: &syn::Block, expected: Option<&Ty>) -> Block {
        self.scopes.push(Vec::new());
        let sp = Sp::of_block(b);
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

    pub(super) fn local(&mut self, l: &syn::Local) -> Option<Stmt> {
        let sp = Sp::of_local(l);
        // `#[cfg]` on a statement would remove it from the CPU function and
        // not from the WGSL: only the allowed attributes pass.
        super::check_attrs(&l.attrs, self.errors);
        let (pat, ty) = match &l.pat {
            syn::Pat::Type(pt) => (&*pt.pat, Some(&*pt.ty)),
            p => (p, None),
        };
        let (name, mutable) = match pat {
            syn::Pat::Ident(pi) if pi.by_ref.is_none() && pi.subpat.is_none() => {
                (names::plain(&pi.ident), pi.mutability.is_some())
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
        let u32_annot = matches!(&l.pat, syn::Pat::Type(pt) if matches!(&*pt.ty, syn::Type::Path(p) if p.path.is_ident("u32")));
        if let Some(i) = l
            .init
            .as_ref()
            .filter(|i| u32_annot && self.is_usize_expr(&i.expr))
        {
            // One error here, not one from rustc for the function and each twin.
            self.errors.at(
                Sp::of(&i.expr),
                "this is a `usize` (a slice's `len()`, an index) and the `let` says `u32`; convert with `as u32`",
            );
        }
        let is_u32_local = u32_annot || l.init.as_ref().is_some_and(|i| self.is_u32_expr(&i.expr));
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
                let unsuffixed_int = matches!(
                    &*c.expr,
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

    pub(super) fn float(&self, v: f32, sp: Sp) -> Expr {
        Expr {
            kind: ExprKind::Lit(Lit::Float(v)),
            ty: Ty::F32,
            sp,
        }
    }

    pub(super) fn path_expr(&mut self, p: &syn::ExprPath, sp: Sp) -> Expr {
        if p.qself.is_some() {
            return self.err(sp, "qualified paths (`<T as Trait>::...`) are not supported in a light model; call the method on the value, e.g. `x.sqrt()`");
        }
        let segs: Vec<String> = p
            .path
            .segments
            .iter()
            .map(|s| names::plain(&s.ident))
            .collect();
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
        match e {
            syn::Expr::Cast(c) => matches!(&*c.ty, syn::Type::Path(p) if p.path.is_ident("u32")),
            syn::Expr::Paren(p) => self.is_u32_expr(&p.expr),
            syn::Expr::Group(g) => self.is_u32_expr(&g.expr),
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.suffix() == "u32",
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
                let name = names::plain(&p.path.segments[0].ident);
                self.lookup(&name)
                    .is_some_and(|l| self.u32_locals.contains(&l))
            }
            _ => false,
        }
    }

    /// Whether `e` is a `usize` by its syntax: a cast to `usize`, a
    /// `usize` literal, a local declared or initialised as one, or a sum or
    /// difference of such.
    pub(super) fn is_usize_expr(&self, e: &syn::Expr) -> bool {
        match e {
            syn::Expr::Cast(c) => is_usize(&c.ty),
            // A slice's `len()`.
            syn::Expr::MethodCall(m) => m.method == "len" && m.args.is_empty(),
            syn::Expr::Paren(p) => self.is_usize_expr(&p.expr),
            syn::Expr::Group(g) => self.is_usize_expr(&g.expr),
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.suffix() == "usize",
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
                let name = names::plain(&p.path.segments[0].ident);
                self.lookup(&name)
                    .is_some_and(|l| self.usize_locals.contains(&l))
            }
            syn::Expr::Binary(b) if matches!(b.op, syn::BinOp::Add(_) | syn::BinOp::Sub(_)) => {
                self.is_usize_expr(&b.left) || self.is_usize_expr(&b.right)
            }
            _ => false,
        }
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

    /// The left side of an assignment: a local, a field or lane of a place,
    /// or an element of a place.
    pub(super) fn place(&mut self, e: &syn::Expr) -> Expr {
        let sp = Sp::of_expr(e);
        match e {
            syn::Expr::Paren(p) => self.place(&p.expr),
            syn::Expr::Path(p) if p.path.segments.len() == 1 && p.qself.is_none() => {
                let name = names::plain(&p.path.segments[0].ident);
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

    pub(super) fn field(&mut self, base: Expr, member: &syn::Member, sp: Sp) -> Expr {
        if self.resolve(&base.ty) == Ty::Error {
            return base;
        }
        let name = match member {
            syn::Member::Named(n) => names::plain(n),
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
            Ty::Mat(n) => {
                let k = ["x_axis", "y_axis", "z_axis", "w_axis"]
                    .iter()
                    .position(|c| *c == name);
                self.mat_column(n, base, k, &format!("field `{name}`"), sp)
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

    pub(super) fn struct_lit(&mut self, s: &syn::ExprStruct, sp: Sp) -> Expr {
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
            .map(|s| names::plain(&s.ident))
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
            super::check_attrs(&fv.attrs, self.errors);
            let fname = match &fv.member {
                syn::Member::Named(n) => names::plain(n),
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

    pub(super) fn if_expr(&mut self, i: &syn::ExprIf, sp: Sp, expected: Option<&Ty>) -> Expr {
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

    /// `for &l in lights` (or `lights.iter()`) over a slice parameter: an
    /// index loop to `arrayLength`, each element copied into `l`. `None`
    /// when the loop is not over a slice.
    fn slice_for(&mut self, f: &syn::ExprForLoop, sp: Sp) -> Option<Expr> {
        let base = match &*f.expr {
            syn::Expr::MethodCall(m) if m.method == "iter" && m.args.is_empty() => &*m.receiver,
            e => e,
        };
        let syn::Expr::Path(p) = base else {
            return None;
        };
        if p.qself.is_some() || p.path.segments.len() != 1 {
            return None;
        }
        let slice_name = names::plain(&p.path.segments[0].ident);
        let sl = self.lookup(&slice_name)?;
        let Ty::Slice(elem) = self.locals[sl].ty.clone() else {
            return None;
        };
        if f.label.is_some() {
            return None;
        }
        let name = match &*f.pat {
            syn::Pat::Reference(r) if r.mutability.is_none() => match &*r.pat {
                syn::Pat::Ident(pi)
                    if pi.by_ref.is_none() && pi.subpat.is_none() && pi.mutability.is_none() =>
                {
                    names::plain(&pi.ident)
                }
                syn::Pat::Wild(_) => "_".to_string(),
                other => {
                    return Some(self.err(
                        Sp::of(other),
                        "a `for` loop over a slice binds one plain name: `for &l in lights`",
                    ));
                }
            },
            other => {
                return Some(self.err(
                    Sp::of(other),
                    format!("a slice yields references: write `for &l in {slice_name}` (each light copied into `l`), or index it in `for i in 0..{slice_name}.len()`"),
                ));
            }
        };
        let slice = Expr {
            kind: ExprKind::Local(sl),
            ty: Ty::Slice(elem.clone()),
            sp,
        };
        let idx = self.locals.len();
        let idx_name = self.fresh.name("i");
        self.locals.push(Local {
            wgsl_name: idx_name,
            ty: Ty::U32,
            mutable: true,
        });
        let start = Expr {
            kind: ExprKind::Lit(Lit::Int(0)),
            ty: Ty::U32,
            sp,
        };
        let end = Expr {
            kind: ExprKind::Builtin("arrayLength", vec![slice.clone()]),
            ty: Ty::U32,
            sp,
        };
        self.scopes.push(Vec::new());
        let var = self.locals.len();
        let wgsl_name = self.fresh.name(&names::wgsl_ident(if name == "_" {
            "light"
        } else {
            &name
        }));
        self.locals.push(Local {
            wgsl_name,
            ty: (*elem).clone(),
            mutable: false,
        });
        if name != "_" {
            self.bind(&name, var);
        }
        self.loops.push(false);
        let mut body = self.block(&f.body, Some(&Ty::Unit));
        self.loops.pop();
        self.scopes.pop();
        let index = Expr {
            kind: ExprKind::Index(
                Box::new(slice),
                Box::new(Expr {
                    kind: ExprKind::Local(idx),
                    ty: Ty::U32,
                    sp,
                }),
            ),
            ty: *elem,
            sp,
        };
        body.stmts.insert(
            0,
            Stmt::Let {
                local: var,
                init: Some(index),
                sp,
            },
        );
        Some(Expr {
            kind: ExprKind::Loop(Box::new(Loop::For {
                var: idx,
                start,
                end,
                body,
            })),
            ty: Ty::Unit,
            sp,
        })
    }

    pub(super) fn for_loop(&mut self, f: &syn::ExprForLoop, sp: Sp) -> Expr {
        if let Some(l) = &f.label {
            return self.err(Sp::of(l), "loop labels are not supported in a light model; WGSL has none: use a `bool` flag, or move the inner loop into a function and `return`");
        }
        if let Some(e) = self.slice_for(f, sp) {
            return e;
        }
        let (name, pat_sp) = match &*f.pat {
            syn::Pat::Ident(pi)
                if pi.by_ref.is_none() && pi.subpat.is_none() && pi.mutability.is_none() =>
            {
                (names::plain(&pi.ident), Sp::of(pi))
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

    /// The argument for the slice parameter `k` of function `fi`: the
    /// caller's own slice parameter of the same name (both are the storage
    /// binding of that name, which the WGSL call does not pass).
    fn slice_arg(&mut self, fi: usize, k: usize, a: &syn::Expr) -> Expr {
        let sp = Sp::of_expr(a);
        let want = self.cx.sig_param_names[fi][k].clone();
        let is_same = match a {
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
                let n = names::plain(&p.path.segments[0].ident);
                n == want
                    && self.lookup(&n).is_some_and(|l| {
                        self.param_locals.contains(&l) && matches!(self.locals[l].ty, Ty::Slice(_))
                    })
            }
            _ => false,
        };
        if !is_same {
            return self.err(
                sp,
                format!(
                    "pass this function's own slice parameter `{want}` here: a slice parameter \
                     is the module-scope storage binding of its name, so `{want}` can only be \
                     passed on as `{want}` (add a parameter `{want}: &[..]` to this function)"
                ),
            );
        }
        self.slice_ok = true;
        let e = self.operand(a, Some(&self.cx.sigs[fi].params[k].clone()));
        self.slice_ok = false;
        e
    }

    pub(super) fn call(&mut self, c: &syn::ExprCall, sp: Sp) -> Expr {
        let syn::Expr::Path(p) = &*c.func else {
            return self.err(Sp::of(&c.func), "only functions of this module and glam constructors can be called in a light model");
        };
        let segs: Vec<String> = p
            .path
            .segments
            .iter()
            .map(|s| names::plain(&s.ident))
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
                    .enumerate()
                    .map(|(k, (a, t))| match t {
                        Ty::Slice(_) => self.slice_arg(fi, k, a),
                        _ => self.operand(a, Some(t)),
                    })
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
        if let Some(n) = self.mat_owner(owner_segs) {
            return self.mat_call(n, &last, &c.args, sp, Sp::of(&p.path));
        }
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
