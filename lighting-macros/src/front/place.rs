//! Places and aggregates: assignment targets, field access, struct literals.

use super::*;

impl FnCx<'_> {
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
                self.note_index(&ix.index);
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
}
