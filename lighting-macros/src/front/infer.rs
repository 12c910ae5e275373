//! Rust's integer-literal inference: unify, resolve, zonk.

use super::*;

impl FnCx<'_> {
    pub(super) fn resolve(&self, t: &Ty) -> Ty {
        match t {
            Ty::IntVar(k) => match &self.int_vars[*k] {
                Some(inner) => self.resolve(inner),
                None => Ty::IntVar(*k),
            },
            Ty::Array(e, n) => Ty::Array(Box::new(self.resolve(e)), *n),
            other => other.clone(),
        }
    }

    pub(super) fn new_int_var(&mut self) -> Ty {
        self.int_vars.push(None);
        Ty::IntVar(self.int_vars.len() - 1)
    }

    /// Unifies two types; reports a mismatch at `sp`. Returns the joined type.
    pub(super) fn unify(&mut self, a: &Ty, b: &Ty, sp: Sp) -> Ty {
        let a = self.resolve(a);
        let b = self.resolve(b);
        match (&a, &b) {
            (Ty::Error, _) | (_, Ty::Error) => Ty::Error,
            (Ty::Never, t) | (t, Ty::Never) => t.clone(),
            (Ty::IntVar(i), Ty::IntVar(j)) => {
                if i != j {
                    self.int_vars[*i] = Some(Ty::IntVar(*j));
                }
                b
            }
            (Ty::IntVar(i), t @ (Ty::I32 | Ty::U32)) | (t @ (Ty::I32 | Ty::U32), Ty::IntVar(i)) => {
                self.int_vars[*i] = Some(t.clone());
                t.clone()
            }
            _ if a == b => a,
            _ => {
                let hint = match (&a, &b) {
                    (Ty::IntVar(_), Ty::F32) | (Ty::F32, Ty::IntVar(_)) => {
                        "; write the integer literal as a float (`2.0`, not `2`)"
                    }
                    _ => "",
                };
                let (an, bn) = (self.tyname(&a), self.tyname(&b));
                self.errors.at(
                    sp,
                    format!("mismatched types: expected `{bn}`, found `{an}`{hint}"),
                );
                Ty::Error
            }
        }
    }

    // ---- finishing: resolve integer literal types ----

    pub(super) fn zonk_ty(&self, t: &mut Ty) {
        let r = self.resolve(t);
        *t = match r {
            Ty::IntVar(_) => Ty::I32,
            Ty::Array(mut e, n) => {
                self.zonk_ty(&mut e);
                Ty::Array(e, n)
            }
            other => other,
        };
    }

    pub(super) fn zonk_expr(&self, e: &mut Expr) {
        self.zonk_ty(&mut e.ty);
        match &mut e.kind {
            ExprKind::Lit(_)
            | ExprKind::Local(_)
            | ExprKind::Const(_)
            | ExprKind::Break
            | ExprKind::Continue => {}
            ExprKind::Unary(_, a) | ExprKind::Field(a, _) => self.zonk_expr(a),
            ExprKind::Cast(a, t) => {
                self.zonk_expr(a);
                self.zonk_ty(t);
            }
            ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) | ExprKind::Assign(a, _, b) => {
                self.zonk_expr(a);
                self.zonk_expr(b);
            }
            ExprKind::Call(_, args) | ExprKind::Builtin(_, args) | ExprKind::Helper(_, args) => {
                args.iter_mut().for_each(|a| self.zonk_expr(a))
            }
            ExprKind::Construct(t, args) => {
                self.zonk_ty(t);
                args.iter_mut().for_each(|a| self.zonk_expr(a))
            }
            ExprKind::If(c, t, e2) => {
                self.zonk_expr(c);
                self.zonk_block(t);
                if let Some(e2) = e2 {
                    self.zonk_expr(e2);
                }
            }
            ExprKind::Block(b) => self.zonk_block(b),
            ExprKind::Loop(l) => match &mut **l {
                Loop::For {
                    start, end, body, ..
                } => {
                    self.zonk_expr(start);
                    self.zonk_expr(end);
                    self.zonk_block(body);
                }
                Loop::While { cond, body } => {
                    self.zonk_expr(cond);
                    self.zonk_block(body);
                }
                Loop::Forever { body } => self.zonk_block(body),
            },
            ExprKind::Return(v) => {
                if let Some(v) = v {
                    self.zonk_expr(v);
                }
            }
        }
    }

    pub(super) fn zonk_block(&self, b: &mut Block) {
        for s in &mut b.stmts {
            match s {
                Stmt::Let { init, .. } => {
                    if let Some(i) = init {
                        self.zonk_expr(i);
                    }
                }
                Stmt::Expr(e) => self.zonk_expr(e),
            }
        }
        if let Some(t) = &mut b.tail {
            self.zonk_expr(t);
        }
    }
}
