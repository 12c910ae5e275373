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
