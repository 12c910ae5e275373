//! Spans that cover a whole syntax node.
//!
//! On stable Rust a `Span` cannot be joined, so a node's extent is kept as the
//! spans of its first and last tokens; `syn::Error::new_spanned` then
//! underlines everything between them.

use proc_macro2::{Span, TokenStream, TokenTree};
use quote::ToTokens;

/// The extent of a Rust syntax node: its first and last token.
#[derive(Clone, Copy, Debug)]
pub struct Sp {
    pub start: Span,
    pub end: Span,
}

impl Sp {
    pub fn of<T: ToTokens + ?Sized>(node: &T) -> Sp {
        let tokens = node.to_token_stream();
        let mut iter = tokens.into_iter();
        match iter.next() {
            None => Sp::call_site(),
            Some(first) => {
                let start = first.span();
                let end = iter.last().map(|t| t.span()).unwrap_or(start);
                Sp { start, end }
            }
        }
    }

    /// The extent of an expression, from its first and last tokens found
    /// in the tree: lowering asks for the extent of every node, and writing
    /// each node out as tokens ([`Sp::of`]) would cost time quadratic in the
    /// nesting depth. Kinds it does not know fall back to [`Sp::of`].
    pub fn of_expr(e: &syn::Expr) -> Sp {
        match (first(e), last(e)) {
            (Some(start), Some(end)) => Sp { start, end },
            _ => Sp::of(e),
        }
    }

    /// The extent of a block: its braces.
    pub fn of_block(b: &syn::Block) -> Sp {
        Sp {
            start: b.brace_token.span.open(),
            end: b.brace_token.span.close(),
        }
    }

    /// The extent of a `let` statement: `let` to `;`.
    pub fn of_local(l: &syn::Local) -> Sp {
        if l.attrs.is_empty() {
            Sp {
                start: l.let_token.span,
                end: l.semi_token.span,
            }
        } else {
            Sp::of(l)
        }
    }

    pub fn single(span: Span) -> Sp {
        Sp {
            start: span,
            end: span,
        }
    }

    pub fn call_site() -> Sp {
        Sp::single(Span::call_site())
    }

    pub fn error(self, message: impl std::fmt::Display) -> syn::Error {
        syn::Error::new_spanned(self, message)
    }
}

/// The span of an expression's first token, where the tree says it
/// directly (`None`: ask the tokens). Nodes with attributes start with them.
fn first(e: &syn::Expr) -> Option<Span> {
    use syn::Expr as E;
    match e {
        E::Binary(b) if b.attrs.is_empty() => first(&b.left),
        E::MethodCall(m) if m.attrs.is_empty() => first(&m.receiver),
        E::Field(f) if f.attrs.is_empty() => first(&f.base),
        E::Index(i) if i.attrs.is_empty() => first(&i.expr),
        E::Cast(c) if c.attrs.is_empty() => first(&c.expr),
        E::Call(c) if c.attrs.is_empty() => first(&c.func),
        E::Assign(a) if a.attrs.is_empty() => first(&a.left),
        E::Paren(p) if p.attrs.is_empty() => Some(p.paren_token.span.open()),
        E::Tuple(t) if t.attrs.is_empty() => Some(t.paren_token.span.open()),
        E::Array(a) if a.attrs.is_empty() => Some(a.bracket_token.span.open()),
        E::Lit(l) if l.attrs.is_empty() => Some(l.lit.span()),
        E::Path(p) if p.attrs.is_empty() && p.qself.is_none() => match &p.path.leading_colon {
            Some(c) => Some(c.spans[0]),
            None => p.path.segments.first().map(|s| s.ident.span()),
        },
        E::Unary(u) if u.attrs.is_empty() => match &u.op {
            syn::UnOp::Neg(t) => Some(t.span),
            syn::UnOp::Not(t) => Some(t.span),
            syn::UnOp::Deref(t) => Some(t.span),
            _ => None,
        },
        E::Block(b) if b.attrs.is_empty() && b.label.is_none() => {
            Some(b.block.brace_token.span.open())
        }
        E::If(i) if i.attrs.is_empty() => Some(i.if_token.span),
        E::Return(r) if r.attrs.is_empty() => Some(r.return_token.span),
        _ => None,
    }
}

/// The span of an expression's last token, as [`first`].
fn last(e: &syn::Expr) -> Option<Span> {
    use syn::Expr as E;
    match e {
        E::Binary(b) if b.attrs.is_empty() => last(&b.right),
        E::Assign(a) if a.attrs.is_empty() => last(&a.right),
        E::MethodCall(m) if m.attrs.is_empty() => Some(m.paren_token.span.close()),
        E::Call(c) if c.attrs.is_empty() => Some(c.paren_token.span.close()),
        E::Field(f) if f.attrs.is_empty() => Some(match &f.member {
            syn::Member::Named(i) => i.span(),
            syn::Member::Unnamed(i) => i.span,
        }),
        E::Index(i) if i.attrs.is_empty() => Some(i.bracket_token.span.close()),
        E::Paren(p) if p.attrs.is_empty() => Some(p.paren_token.span.close()),
        E::Tuple(t) if t.attrs.is_empty() => Some(t.paren_token.span.close()),
        E::Array(a) if a.attrs.is_empty() => Some(a.bracket_token.span.close()),
        E::Lit(l) if l.attrs.is_empty() => Some(l.lit.span()),
        E::Path(p) if p.attrs.is_empty() && p.qself.is_none() => match p.path.segments.last() {
            Some(s) if s.arguments.is_none() => Some(s.ident.span()),
            _ => None,
        },
        E::Unary(u) if u.attrs.is_empty() => last(&u.expr),
        E::Block(b) if b.attrs.is_empty() && b.label.is_none() => {
            Some(b.block.brace_token.span.close())
        }
        E::If(i) if i.attrs.is_empty() => match &i.else_branch {
            Some((_, e)) => last(e),
            None => Some(i.then_branch.brace_token.span.close()),
        },
        E::Return(r) if r.attrs.is_empty() => match &r.expr {
            Some(e) => last(e),
            None => Some(r.return_token.span),
        },
        E::Cast(c) if c.attrs.is_empty() => match &*c.ty {
            syn::Type::Path(p) if p.qself.is_none() => match p.path.segments.last() {
                Some(s) if s.arguments.is_none() => Some(s.ident.span()),
                _ => None,
            },
            _ => None,
        },
        _ => None,
    }
}

impl ToTokens for Sp {
    fn to_tokens(&self, tokens: &mut TokenStream) {
        let mut a = proc_macro2::Ident::new("start", self.start);
        a.set_span(self.start);
        tokens.extend([TokenTree::Ident(a)]);
        let b = proc_macro2::Ident::new("end", self.end);
        tokens.extend([TokenTree::Ident(b)]);
    }
}

/// Collects errors so one build reports all of them.
#[derive(Default)]
pub struct Errors {
    errors: Option<syn::Error>,
}

impl Errors {
    pub fn push(&mut self, e: syn::Error) {
        match &mut self.errors {
            Some(all) => all.combine(e),
            None => self.errors = Some(e),
        }
    }

    pub fn at(&mut self, sp: Sp, message: impl std::fmt::Display) {
        self.push(sp.error(message));
    }

    pub fn is_empty(&self) -> bool {
        self.errors.is_none()
    }

    /// How many errors were collected.
    pub fn count(&self) -> usize {
        self.errors
            .as_ref()
            .map_or(0, |e| e.clone().into_iter().count())
    }

    pub fn into_error(self) -> Option<syn::Error> {
        self.errors
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ends(sp: Sp) -> (proc_macro2::LineColumn, proc_macro2::LineColumn) {
        (sp.start.start(), sp.end.end())
    }

    /// The tree's first and last tokens are the written-out tokens' first
    /// and last, for every kind `of_expr` knows and nested mixes of them.
    #[test]
    fn of_expr_agrees_with_the_tokens() {
        let src = "fn f() {
            let a = (x + 1.0) * y.max(2.0) - -z[3].w;
            let b = if c { 1.0 } else if d { 2.0 } else { v.x as f32 };
            let c = g(a, b).dot(Vec3::new(1.0, 2.0, 3.0)).y;
            let d = [1.0, 2.0][i] + (1.0, 2.0).0 + { k } + ::core::f32::consts::PI;
            let e = !p && *q;
            let f = Vec3::ZERO;
            let g = m.max::<f32>(1.0);
            let h = x as Vec3;
            w = a + b;
            return a * b;
        }";
        let file: syn::ItemFn = syn::parse_str(src).unwrap();
        let mut n = 0;
        struct V<'a>(&'a mut usize);
        impl<'ast> syn::visit::Visit<'ast> for V<'_> {
            fn visit_expr(&mut self, e: &'ast syn::Expr) {
                assert_eq!(
                    ends(Sp::of_expr(e)),
                    ends(Sp::of(e)),
                    "{}",
                    quote::quote!(#e)
                );
                *self.0 += 1;
                syn::visit::visit_expr(self, e);
            }
        }
        syn::visit::Visit::visit_item_fn(&mut V(&mut n), &file);
        assert!(n > 60, "{n}");
        for stmt in &file.block.stmts {
            if let syn::Stmt::Local(l) = stmt {
                assert_eq!(ends(Sp::of_local(l)), ends(Sp::of(l)));
            }
        }
        assert_eq!(ends(Sp::of_block(&file.block)), ends(Sp::of(&*file.block)));
    }
}
