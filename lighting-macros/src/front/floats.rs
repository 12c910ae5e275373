//! Rust's float-literal fallback: a float literal written without a suffix
//! has the type its uses give it, and `f64` where nothing does
//! (`let mut t = 0.0; while t < 1.0 { t += 0.1 }` counts in `f64`). A
//! light model has no `f64` (the WGSL computes every float in `f32`), so a
//! literal that Rust leaves at `f64` would make the CPU and the GPU compute
//! different things without a word. This pass finds them.
//!
//! It follows Rust's unification over the typed IR: the operands of an
//! arithmetic operator or a comparison, a `let` and its value, an
//! assignment's two sides, an `if`'s branches and an array's elements share
//! one type; a parameter, a typed `let`, a constant, a call's argument, a
//! method's receiver or argument, a constructor's argument, a field, a
//! returned value and the function's result are `f32`. A class of literals
//! that reaches none of those is `f64` in Rust. It is reported where it is
//! observed, the only places an `f64` changes what the function computes:
//! the operand of a comparison or of a cast (`as`), whose results are typed
//! apart from their operands; and only where the two types can give other
//! values: a class that computes (an arithmetic operator), a comparison of
//! a literal `f32` rounds (`16777217.0`), or a cast whose result differs
//! for one of its literals (`16777217.0 as i32`; not `2.5 as i32`, nor
//! `0.1 as f32` through a `let`, whose `f64` rounds to the `f32` literal).

use super::*;

/// Union-find over the float values of one function: node 0 is `f32` (a
/// known type), then one node per local, then one per untyped literal.
struct Classes {
    parent: Vec<usize>,
    /// Per root: whether the class computes (an arithmetic operator joins
    /// it).
    computes: Vec<bool>,
    /// The untyped literals: node, span, and value as an `f64` and as the
    /// `f32` literal, in source order.
    literals: Vec<(usize, Sp, f64, f32)>,
    /// Where a comparison (`None`) or a cast to a type reads a node.
    observations: Vec<(usize, Option<Ty>)>,
}

const F32: usize = 0;

impl Classes {
    fn node(&mut self) -> usize {
        self.parent.push(self.parent.len());
        self.computes.push(false);
        self.parent.len() - 1
    }
    fn root(&mut self, mut n: usize) -> usize {
        while self.parent[n] != n {
            self.parent[n] = self.parent[self.parent[n]];
            n = self.parent[n];
        }
        n
    }
    fn union(&mut self, a: Option<usize>, b: Option<usize>) -> Option<usize> {
        let (a, b) = match (a, b) {
            (Some(a), Some(b)) => (self.root(a), self.root(b)),
            (x, None) | (None, x) => return x,
        };
        if a == b {
            return Some(a);
        }
        // `f32` stays the root of its class.
        let (keep, gone) = if b == F32 { (b, a) } else { (a, b) };
        self.parent[gone] = keep;
        self.computes[keep] |= self.computes[gone];
        Some(keep)
    }
    fn typed(&mut self, n: Option<usize>) {
        self.union(n, Some(F32));
    }
    /// A comparison (`to: None`) or a cast to `to` reads `n`'s class.
    fn observe(&mut self, n: Option<usize>, to: Option<&Ty>) {
        if let Some(n) = n {
            self.observations.push((n, to.cloned()));
        }
    }
    fn computes(&mut self, n: Option<usize>) -> Option<usize> {
        if let Some(n) = n {
            let r = self.root(n);
            self.computes[r] = true;
        }
        n
    }
}

/// Whether a literal, moved but not computed with, gives another result
/// as its `f64` value `wide` than as its `f32` value `narrow`: under a
/// comparison (`to: None`) if `f32` rounds it (its order against another
/// such literal may differ), under a cast if the cast's results differ
/// (`wide as f32` rounds twice, from the decimal to `f64` and on).
fn observed_differs(wide: f64, narrow: f32, to: Option<&Ty>) -> bool {
    match to {
        None => narrow as f64 != wide,
        Some(Ty::F32) => (wide as f32).to_bits() != narrow.to_bits(),
        Some(Ty::I32) => wide as i32 != narrow as i32,
        Some(Ty::U32) => wide as u32 != narrow as u32,
        Some(_) => narrow as f64 != wide,
    }
}

/// Whether values of `t` are floats or arrays of them (a glam vector or a
/// struct is `f32` by its type).
fn carries_float(t: &Ty) -> bool {
    match t {
        Ty::F32 => true,
        Ty::Array(e, _) | Ty::Slice(e) => carries_float(e),
        _ => false,
    }
}

impl FnCx<'_> {
    /// Reports each class of untyped float literals that Rust types `f64`
    /// and a comparison or cast observes, at its first literal.
    /// `what` names the code: "function" or "constant".
    pub(super) fn float_fallback(&mut self, body: &Block, what: &str) {
        let mut c = Classes {
            parent: Vec::new(),
            computes: Vec::new(),
            literals: Vec::new(),
            observations: Vec::new(),
        };
        c.node(); // F32
        for _ in 0..self.locals.len() {
            c.node();
        }
        for &l in self.param_locals.iter().chain(&self.typed_locals) {
            c.typed(Some(1 + l));
        }
        let tail = walk_block(&mut c, body);
        c.typed(tail);
        // Per class: whether what observes it gives another result in
        // `f64` than in `f32`.
        let mut differs: Vec<usize> = Vec::new();
        for (n, to) in c.observations.clone() {
            let r = c.root(n);
            if r == F32 || differs.contains(&r) {
                continue;
            }
            let mut lits = Vec::new();
            for k in 0..c.literals.len() {
                if c.root(c.literals[k].0) == r {
                    lits.push((c.literals[k].2, c.literals[k].3));
                }
            }
            if c.computes[r]
                || lits
                    .iter()
                    .any(|&(w, v)| observed_differs(w, v, to.as_ref()))
            {
                differs.push(r);
            }
        }
        let mut reported = Vec::new();
        for (n, sp, _, _) in c.literals.clone() {
            let r = c.root(n);
            if differs.contains(&r) && !reported.contains(&r) {
                reported.push(r);
                self.errors.at(
                    sp,
                    format!(
                        "this float literal is `f64` in Rust: nothing in the {what} gives it a \
                         type (a parameter, a typed `let`, a call, the return value), so Rust \
                         falls back to `f64`, which a comparison or cast then reads, while the \
                         WGSL computes in `f32`; write it with its type (`0.1_f32`) or give its \
                         `let` one (`let t: f32 = ...`)"
                    ),
                );
            }
        }
    }
}

fn walk_block(c: &mut Classes, b: &Block) -> Option<usize> {
    for s in &b.stmts {
        match s {
            Stmt::Let { local, init, .. } => {
                if let Some(init) = init {
                    let v = walk(c, init);
                    if carries_float(&init.ty) {
                        c.union(Some(1 + local), v);
                    }
                }
            }
            Stmt::Expr(e) => {
                walk(c, e);
            }
        }
    }
    b.tail.as_ref().and_then(|t| walk(c, t))
}

/// The class of `e`'s value where it is a float (or an array or slice of
/// them), after joining the classes its parts share. A float value the
/// walk gives no class comes from something typed (a field, a call): `f32`.
fn walk(c: &mut Classes, e: &Expr) -> Option<usize> {
    let v = walk_parts(c, e);
    if v.is_none() && carries_float(&e.ty) {
        return Some(F32);
    }
    v
}

fn walk_parts(c: &mut Classes, e: &Expr) -> Option<usize> {
    let float = carries_float(&e.ty);
    let typed = |float: bool| float.then_some(F32);
    match &e.kind {
        ExprKind::Lit(Lit::Float(narrow, FloatLit::Untyped { wide })) => {
            let n = c.node();
            c.literals.push((n, e.sp, *wide, *narrow));
            Some(n)
        }
        ExprKind::Lit(_) | ExprKind::Const(_) => typed(float),
        ExprKind::Local(l) => float.then_some(1 + l),
        ExprKind::Unary(_, a) => {
            let v = walk(c, a);
            if float {
                v
            } else {
                None
            }
        }
        ExprKind::Binary(op, a, b) => {
            let (va, vb) = (walk(c, a), walk(c, b));
            let (fa, fb) = (carries_float(&a.ty), carries_float(&b.ty));
            match op {
                BinOp::And | BinOp::Or => None,
                BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => {
                    let v = c.union(va, vb);
                    c.observe(v, None);
                    None
                }
                _ if fa && fb => {
                    let v = c.union(va, vb);
                    c.computes(v)
                }
                _ => {
                    // A float beside a vector or matrix is `f32`.
                    c.typed(va);
                    c.typed(vb);
                    typed(float)
                }
            }
        }
        // `%` of two floats is a helper, but Rust's operator.
        ExprKind::Helper(Helper::Rem, args) if args.len() == 2 && float => {
            let (a, b) = (walk(c, &args[0]), walk(c, &args[1]));
            let v = c.union(a, b);
            c.computes(v)
        }
        ExprKind::Construct(Ty::Array(..), elems) => {
            let mut v = None;
            for x in elems {
                let n = walk(c, x);
                v = c.union(v, n);
            }
            v
        }
        ExprKind::Call(_, args)
        | ExprKind::Builtin(_, args)
        | ExprKind::Helper(_, args)
        | ExprKind::Construct(_, args) => {
            for a in args {
                let v = walk(c, a);
                c.typed(v);
            }
            typed(float)
        }
        ExprKind::Field(a, _) => {
            let v = walk(c, a);
            c.typed(v);
            typed(float)
        }
        ExprKind::Index(a, i) => {
            let v = walk(c, a);
            walk(c, i);
            if float {
                v
            } else {
                None
            }
        }
        ExprKind::Cast(a, t) => {
            let v = walk(c, a);
            // Rust types a literal cast straight to `f32` (`0.1 as f32`,
            // `-0.1 as f32`) as `f32`: the cast is its expected type.
            let inner = match &a.kind {
                ExprKind::Unary(UnOp::Neg, x) => &x.kind,
                k => k,
            };
            let literal = matches!(
                inner,
                ExprKind::Lit(Lit::Float(_, FloatLit::Untyped { .. }))
            );
            if literal && *t == Ty::F32 {
                c.typed(v);
            } else {
                c.observe(v, Some(t));
            }
            typed(carries_float(t))
        }
        ExprKind::If(cond, then, other) => {
            walk(c, cond);
            let a = walk_block(c, then);
            let b = other.as_ref().and_then(|o| walk(c, o));
            if float {
                c.union(a, b)
            } else {
                None
            }
        }
        ExprKind::Block(b) => {
            let v = walk_block(c, b);
            if float {
                v
            } else {
                None
            }
        }
        ExprKind::Loop(l) => {
            match &**l {
                Loop::For {
                    start, end, body, ..
                } => {
                    walk(c, start);
                    walk(c, end);
                    walk_block(c, body);
                }
                Loop::While { cond, body } => {
                    walk(c, cond);
                    walk_block(c, body);
                }
                Loop::Forever { body } => {
                    walk_block(c, body);
                }
            }
            None
        }
        ExprKind::Return(v) => {
            let v = v.as_ref().and_then(|v| walk(c, v));
            c.typed(v);
            None
        }
        ExprKind::Break | ExprKind::Continue => None,
        ExprKind::Assign(place, op, value) => {
            let (p, v) = (walk(c, place), walk(c, value));
            if carries_float(&place.ty) && carries_float(&value.ty) {
                let v = c.union(p, v);
                if op.is_some() {
                    c.computes(v);
                }
            } else {
                c.typed(v);
            }
            None
        }
    }
}
