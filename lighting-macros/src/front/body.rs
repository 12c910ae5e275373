//! The function context: locals and scopes, blocks and statements. The
//! rest of a function body is lowered in `expr` (literals, paths,
//! operators), `place` (assignment targets, fields, struct literals),
//! `control` (`if`, `for`) and `call` (calls), all methods of [`FnCx`].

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
    /// Blocks open around the current one (the function body is 1): see
    /// `MAX_BLOCK_NESTING`.
    pub(super) blocks: usize,
    /// Whether the nesting limit was reported (once per function).
    pub(super) nesting_reported: bool,
    /// Locals declared `usize` or initialised from a `usize` expression.
    pub(super) usize_locals: Vec<usize>,
    /// Pairs of locals that share one integer type by what the function
    /// does with them (operands of one arithmetic operator or comparison,
    /// a `let` and its value, an assignment), and the locals at the root of
    /// an index (a `usize` in Rust): with them, `usize_products` finds the
    /// locals Rust makes `usize` only from a later use.
    pub(super) int_links: Vec<(usize, usize)>,
    pub(super) index_locals: Vec<usize>,
    /// Products not known to be of a `usize` where they were lowered: the
    /// operator's span and the locals at the root of its operands.
    pub(super) deferred_products: Vec<(Sp, Vec<usize>)>,
    /// Products that are an index themselves, or a term of one (through
    /// `+`, `-` and `*` only), by the address of their syntax node: past
    /// 2^32 such an index is out of bounds on the CPU, which panics, so no
    /// wrapped value goes unnoticed. A `/` or `%` between the product and
    /// the index (`(i * 2654435761) % n`) brings a wrapped value back in
    /// range, and is checked.
    pub(super) index_products: Vec<usize>,
    /// Locals that are `u32` by their syntax (declared so, initialised from a
    /// `u32` cast or literal, or counting over such a range): never an index.
    pub(super) u32_locals: Vec<usize>,
    /// Locals that are function parameters (never `usize` in a light model).
    pub(super) param_locals: Vec<usize>,
    /// The largest value of locals Rust never changes whose largest value is
    /// known at compile time: `for` variables over a range whose end is
    /// (`0..N`), `let`s of such values. A product of such values whose
    /// largest value is below 2^32 is the same on the CPU and the GPU.
    pub(super) local_max: std::collections::HashMap<usize, u128>,
    /// The smallest value of `for` variables whose range starts at a
    /// known value (`1..4`: 1), for differences (`i - 1`).
    pub(super) local_min: std::collections::HashMap<usize, u128>,
    /// Casts to `usize` of integers whose type was not known where they
    /// were lowered: the cast's span and the operand's type (see
    /// `usize_casts`).
    pub(super) deferred_usize_casts: Vec<(Sp, Ty)>,
    /// Locals declared with a type (`let t: f32 = 0.0`).
    pub(super) typed_locals: Vec<usize>,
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
            nesting_reported: false,
            usize_locals: Vec::new(),
            int_links: Vec::new(),
            index_locals: Vec::new(),
            deferred_products: Vec::new(),
            index_products: Vec::new(),
            u32_locals: Vec::new(),
            param_locals: Vec::new(),
            local_max: Default::default(),
            local_min: Default::default(),
            deferred_usize_casts: Vec::new(),
            typed_locals: Vec::new(),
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

    /// The local `e` names, when it is a plain one-segment path to one.
    pub(super) fn local_of(&self, e: &syn::Expr) -> Option<usize> {
        match e {
            syn::Expr::Path(p) if p.qself.is_none() && p.path.segments.len() == 1 => {
                self.lookup(&names::plain(&p.path.segments[0].ident))
            }
            _ => None,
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

    // ---- the `usize` product check, after the fact ----

    /// The locals at the root of `e`'s integer arithmetic: `e` itself when
    /// it names a local, else the roots of the operands of `+ - * / %`,
    /// negation and parentheses (a cast, a call, a field or an index is of
    /// its own type, and ends the search).
    pub(super) fn root_locals(&self, e: &syn::Expr) -> Vec<usize> {
        let mut out = Vec::new();
        self.collect_roots(e, &mut out, 0);
        out
    }

    fn collect_roots(&self, e: &syn::Expr, out: &mut Vec<usize>, depth: usize) {
        if depth > 64 {
            return;
        }
        match names::peel(e) {
            syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Neg(_)) => {
                self.collect_roots(&u.expr, out, depth + 1)
            }
            syn::Expr::Binary(b) if is_arith(&b.op) => {
                self.collect_roots(&b.left, out, depth + 1);
                self.collect_roots(&b.right, out, depth + 1);
            }
            e => out.extend(self.local_of(e)),
        }
    }

    /// Records what an index tells of the `usize` check: the locals at its
    /// root are `usize`s (see `index_locals`), and the products it is a sum
    /// or product of are accepted (see `index_products`).
    pub(super) fn note_index(&mut self, index: &syn::Expr) {
        let roots = self.root_locals(index);
        self.index_locals.extend(roots);
        let mut stack = vec![index];
        while let Some(e) = stack.pop() {
            match names::peel(e) {
                syn::Expr::Binary(b)
                    if matches!(
                        b.op,
                        syn::BinOp::Add(_) | syn::BinOp::Sub(_) | syn::BinOp::Mul(_)
                    ) =>
                {
                    if matches!(b.op, syn::BinOp::Mul(_)) {
                        self.index_products
                            .push(b as *const syn::ExprBinary as usize);
                    }
                    stack.push(&b.left);
                    stack.push(&b.right);
                }
                _ => {}
            }
        }
    }

    /// Records that `local` shares its integer type with each of `others`.
    pub(super) fn link(&mut self, local: usize, others: &[usize]) {
        for &o in others {
            self.int_links.push((local, o));
        }
    }

    /// Records that the locals of `roots` share one integer type.
    pub(super) fn link_all(&mut self, roots: &[usize]) {
        if let Some((&first, rest)) = roots.split_first() {
            self.link(first, rest);
        }
    }

    /// After the body: a product one of whose root locals is a `usize` by
    /// what the function does with it (declared one, or linked to an index
    /// or to a `usize` local) is the error a `usize` product is where it is
    /// known (`let k = 5; let m = k * 1_000_000_000; v[m % 4]`).
    pub(super) fn usize_products(&mut self) {
        if self.deferred_products.is_empty() {
            return;
        }
        let n = self.locals.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(parent: &mut [usize], mut x: usize) -> usize {
            while parent[x] != x {
                parent[x] = parent[parent[x]];
                x = parent[x];
            }
            x
        }
        for &(a, b) in &self.int_links {
            if a < n && b < n {
                let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
                parent[ra] = rb;
            }
        }
        let mut usize_root = vec![false; n];
        for &l in self.usize_locals.iter().chain(&self.index_locals) {
            if l < n {
                let r = find(&mut parent, l);
                usize_root[r] = true;
            }
        }
        let products = std::mem::take(&mut self.deferred_products);
        for (sp, roots) in products {
            if roots
                .iter()
                .any(|&l| l < n && usize_root[find(&mut parent, l)])
            {
                self.errors.at(
                    sp,
                    "`*` on `usize` can exceed 2^32, where the CPU's 64-bit usize and the GPU's \
                     32-bit one disagree (this operand is a `usize` by a later use); multiply in \
                     `u32` and convert the result with `as usize`",
                );
            }
        }
    }

    /// After the body: a cast to `usize` of an integer that is an `i32` by
    /// now, or still untyped and so an `i32` by Rust's default, is the
    /// error an `i32 as usize` is where it is known (`let d = 1 - 3;
    /// d as usize`: 2^64 - 2 on the CPU, 2^32 - 2 on the GPU).
    pub(super) fn usize_casts(&mut self) {
        for (sp, ty) in std::mem::take(&mut self.deferred_usize_casts) {
            if matches!(self.resolve(&ty), Ty::I32 | Ty::IntVar(_)) {
                self.errors.at(
                    sp,
                    "`i32 as usize` has different values on the CPU (64-bit usize) and the GPU \
                     (32-bit) where the value is negative (this integer is an `i32`, by a later \
                     use or by Rust's default); cast a `u32` instead (`x as u32 as usize` keeps \
                     the GPU's value on both)",
                );
            }
        }
    }

    // ---- blocks and statements ----

    pub(super) fn block(&mut self, b: &syn::Block, expected: Option<&Ty>) -> Block {
        self.scopes.push(Vec::new());
        let sp = Sp::of_block(b);
        self.blocks += 1;
        // Once per function: a `for` adds a level of its own (see
        // `for_loop`), so the depth may pass the limit by two.
        if self.blocks > MAX_BLOCK_NESTING && !self.nesting_reported {
            self.nesting_reported = true;
            self.errors.at(
                sp,
                format!(
                    "this block is nested {} deep in the WGSL (a `for` loop's body counts two); WGSL \
                     allows {MAX_BLOCK_NESTING} nested blocks in a function (its body included): move \
                     the inner part into a function of the module",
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
        if declared.is_some() {
            self.typed_locals.push(local);
        }
        if let Some(i) = &l.init {
            let roots = self.root_locals(&i.expr);
            self.link(local, &roots);
        }
        let is_usize_local = ty_annot_is_usize(l)
            || l.init
                .as_ref()
                .is_some_and(|i| self.is_usize_operand(&i.expr));
        let immutable = match &l.pat {
            syn::Pat::Ident(pi) => pi.mutability.is_none(),
            syn::Pat::Type(pt) => {
                matches!(&*pt.pat, syn::Pat::Ident(pi) if pi.mutability.is_none())
            }
            _ => false,
        };
        if let Some(m) = l
            .init
            .as_ref()
            .filter(|_| immutable)
            .and_then(|i| self.max_value(&i.expr))
        {
            self.local_max.insert(local, m);
        }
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
}
