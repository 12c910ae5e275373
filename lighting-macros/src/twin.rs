//! The f64 twin: the module's items with `f32 -> f64` and `VecN -> DVecN`.
//!
//! The twin is a syntactic rewrite of the user's own code, so it is the same
//! algorithm evaluated in f64: the reference for every accuracy figure.

use proc_macro2::Span;
use syn::visit_mut::{self, VisitMut};

struct ToF64;

fn rename(ident: &mut syn::Ident) {
    let new = match ident.to_string().as_str() {
        "f32" => "f64",
        "Vec2" => "DVec2",
        "Vec3" => "DVec3",
        "Vec4" => "DVec4",
        "vec2" => "dvec2",
        "vec3" => "dvec3",
        "vec4" => "dvec4",
        _ => return,
    };
    *ident = syn::Ident::new(new, ident.span());
}

impl VisitMut for ToF64 {
    fn visit_path_segment_mut(&mut self, seg: &mut syn::PathSegment) {
        rename(&mut seg.ident);
        visit_mut::visit_path_segment_mut(self, seg);
    }

    fn visit_use_path_mut(&mut self, p: &mut syn::UsePath) {
        rename(&mut p.ident);
        visit_mut::visit_use_path_mut(self, p);
    }

    fn visit_use_name_mut(&mut self, n: &mut syn::UseName) {
        rename(&mut n.ident);
    }

    fn visit_use_rename_mut(&mut self, r: &mut syn::UseRename) {
        rename(&mut r.ident);
        rename(&mut r.rename);
    }

    fn visit_lit_mut(&mut self, lit: &mut syn::Lit) {
        match lit {
            syn::Lit::Float(f) if f.suffix() == "f32" => {
                let digits = f.base10_digits().to_string();
                *f = syn::LitFloat::new(&format!("{digits}f64"), f.span());
            }
            syn::Lit::Int(i) if i.suffix() == "f32" => {
                let digits = i.base10_digits().to_string();
                *lit = syn::Lit::Float(syn::LitFloat::new(&format!("{digits}f64"), i.span()));
            }
            _ => {}
        }
    }

    fn visit_item_use_mut(&mut self, u: &mut syn::ItemUse) {
        // The twin lives one module deeper: `self::` and `super::` shift by one.
        if let syn::UseTree::Path(p) = &mut u.tree {
            if p.ident == "self" {
                p.ident = syn::Ident::new("super", p.ident.span());
            } else if p.ident == "super" {
                let inner = std::mem::replace(
                    &mut u.tree,
                    syn::UseTree::Name(syn::UseName { ident: syn::Ident::new("super", Span::call_site()) }),
                );
                u.tree = syn::UseTree::Path(syn::UsePath {
                    ident: syn::Ident::new("super", Span::call_site()),
                    colon2_token: Default::default(),
                    tree: Box::new(inner),
                });
            }
        }
        visit_mut::visit_item_use_mut(self, u);
    }
}

/// The twin of the module's items.
pub fn twin(items: &[syn::Item]) -> Vec<syn::Item> {
    let mut out = Vec::new();
    for item in items {
        let mut item = item.clone();
        ToF64.visit_item_mut(&mut item);
        out.push(item);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn rewrites_types_paths_and_suffixes() {
        let item: syn::Item = syn::parse2(quote! {
            fn f(a: f32, v: Vec3) -> f32 { let k = 2.0f32; f32::sqrt(a) * v.dot(Vec3::ONE) * k * std::f32::consts::PI * vec3(1.0, 2.0, 3.0).x }
        })
        .unwrap();
        let out = twin(&[item]);
        let s = quote!(#(#out)*).to_string();
        assert!(s.contains("a : f64"), "{s}");
        assert!(s.contains("v : DVec3"), "{s}");
        assert!(s.contains("2.0f64"), "{s}");
        assert!(s.contains("f64 :: sqrt"), "{s}");
        assert!(s.contains("DVec3 :: ONE"), "{s}");
        assert!(s.contains("std :: f64 :: consts :: PI"), "{s}");
        assert!(s.contains("dvec3"), "{s}");
    }

    #[test]
    fn rewrites_glam_imports() {
        let item: syn::Item =
            syn::parse2(quote! { use lighting_core::glam::{Vec3, vec3, Vec2 as V2}; }).unwrap();
        let out = twin(&[item]);
        let s = quote!(#(#out)*).to_string();
        assert!(s.contains("DVec3") && s.contains("dvec3") && s.contains("DVec2 as V2"), "{s}");
    }
}
