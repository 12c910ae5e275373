//! Calls: the module's functions, glam constructors and the slice arguments.

use super::*;

impl FnCx<'_> {
    /// The argument for the slice parameter `k` of function `fi`: the
    /// caller's own slice parameter of the same name (both are the storage
    /// binding of that name, which the WGSL call does not pass).
    pub(super) fn slice_arg(&mut self, fi: usize, k: usize, a: &syn::Expr) -> Expr {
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
        let segs = names::segments(&p.path);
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
