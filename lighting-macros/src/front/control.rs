//! Control flow: `if`, and `for` over ranges and slices.

use super::*;

impl FnCx<'_> {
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
    pub(super) fn slice_for(&mut self, f: &syn::ExprForLoop, sp: Sp) -> Option<Expr> {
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
        // A variable over a range of `usize` ends (`0..lights.len()`) is a
        // `usize` too: a product with it is checked as one.
        let counts_usize = self.is_usize_operand(start) || self.is_usize_operand(end);
        // The variable's largest value, where the end's is known: a product
        // with it may then be proven below 2^32 (see `FnCx::max_value`).
        // (from a start known to be at least zero).
        let from_zero_up = self.max_value(start).is_some() || self.is_unsigned(start);
        let min = self.min_value(start);
        let max = self
            .max_value(end)
            .filter(|_| from_zero_up)
            .map(|m| m.saturating_sub(1));
        let mut range_roots = self.root_locals(start);
        range_roots.extend(self.root_locals(end));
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
        if counts_usize {
            self.usize_locals.push(var);
        }
        if let Some(m) = max {
            self.local_max.insert(var, m);
        }
        if let Some(m) = min {
            self.local_min.insert(var, m);
        }
        self.link(var, &range_roots);
        self.loops.push(false);
        // The WGSL loop sits in a block of its own, which holds the range's
        // end (evaluated once, as Rust does): two braces for the body's one.
        self.blocks += 1;
        let body = self.block(&f.body, Some(&Ty::Unit));
        self.blocks -= 1;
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
}
