//! GPU layout of light-model structs, read back from naga.
//!
//! Every struct is laid out so that one declaration is valid both in the
//! uniform and in the storage address space, and as the element of an array
//! in either: its size is a multiple of 16 (so an array's stride is), members
//! of struct type and arrays start at a multiple of 16. Arrays whose element
//! stride is not a multiple of 16 (`[f32; N]`, `[Vec2; N]`, `[i32; N]`,
//! `[u32; N]`) hold padded elements (`names::Pad`); arrays of arrays are
//! rejected.
//!
//! The layout is first computed by naga from a declaration with `@align` and
//! `@size` attributes (the rules above, in WGSL's own terms). The emitted
//! declaration then states it with explicit `u32` padding members instead
//! (`Struct::pads`), so that its natural layout is the GPU layout: naga's
//! writers (GLSL, HLSL, MSL, SPIR-V, WGSL) and naga_oil drop the attributes,
//! and a struct that needed them would change its offsets on the way out.
//! The padded declaration is parsed again and must give the same offsets and
//! size, and the module is validated with a uniform and a storage binding of
//! every struct.

use crate::back;
use crate::ir::*;
use crate::span::{Errors, Sp};

#[derive(Clone, Debug, Default, PartialEq)]
pub struct StructLayout {
    pub size: u32,
    /// Byte offset of every field, in declaration order.
    pub offsets: Vec<u32>,
}

fn round_up(align: u32, x: u32) -> u32 {
    x.div_ceil(align) * align
}

/// Lays out every struct of `model` and sets its padding
/// ([`Struct::pads`]). Errors go under the offending field.
pub fn layout(model: &mut Model, errors: &mut Errors) -> Vec<StructLayout> {
    let n = model.structs.len();
    if n == 0 {
        return Vec::new();
    }
    let mut fatal = false;
    for s in &model.structs {
        for f in &s.fields {
            if let Err(msg) = check_array(&f.ty, model) {
                errors.at(f.sp, msg);
                fatal = true;
            }
        }
    }
    if fatal {
        return vec![StructLayout::default(); n];
    }
    let mut layouts: Vec<StructLayout> = vec![StructLayout::default(); n];
    let mut pads: Vec<Vec<u32>> = vec![Vec::new(); n];
    // Sizes of nested structs feed `@size` attributes: iterate to a fixed point
    // (nesting depth is at most the number of structs).
    for _ in 0..=n {
        let attrs: Vec<Vec<String>> = model
            .structs
            .iter()
            .map(|s| {
                s.fields
                    .iter()
                    .enumerate()
                    .map(|(i, f)| attr_for(i, &f.ty, &layouts))
                    .collect()
            })
            .collect();
        let mut text = back::struct_prelude(model);
        for (s, a) in model.structs.iter().zip(&attrs) {
            text.push_str(&back::write_struct(s, model, a).text);
        }
        let module = match naga::front::wgsl::parse_str(&text) {
            Ok(m) => m,
            Err(e) => {
                errors.at(
                    model.structs[0].sp,
                    format!(
                        "the struct layout could not be parsed by naga: {}",
                        e.message()
                    ),
                );
                return layouts;
            }
        };
        let next = read_layouts(model, &module);
        // The padding that gives each field its offset in a declaration
        // without attributes: the gap between a field's offset and the end
        // of the one before (its natural size), and the tail to the size.
        pads = model
            .structs
            .iter()
            .map(|s| match struct_members(&module, &s.wgsl_name) {
                Some((members, span)) => {
                    let mut cursor = 0;
                    let mut p: Vec<u32> = members
                        .iter()
                        .map(|m| {
                            let gap = m.offset.saturating_sub(cursor) / 4;
                            cursor = m.offset + module.types[m.ty].inner.size(module.to_ctx());
                            gap
                        })
                        .collect();
                    p.push(span.saturating_sub(cursor) / 4);
                    p
                }
                None => Vec::new(),
            })
            .collect();
        let stable = next == layouts;
        layouts = next;
        if stable {
            break;
        }
    }
    for (s, p) in model.structs.iter_mut().zip(pads) {
        s.pads = p;
    }
    // The padded declarations, without attributes, must lay out the same.
    let mut text = back::struct_prelude(model);
    for s in &model.structs {
        text.push_str(&back::write_struct(s, model, &[]).text);
    }
    match naga::front::wgsl::parse_str(&text) {
        Ok(module) => {
            let padded = read_layouts(model, &module);
            for ((s, want), got) in model.structs.iter().zip(&layouts).zip(&padded) {
                if want != got {
                    errors.at(
                        s.sp,
                        format!(
                            "internal error: the padded WGSL declaration of `{}` lays out as {got:?}, \
                             not as its GPU layout {want:?}",
                            s.name
                        ),
                    );
                }
            }
        }
        Err(e) => errors.at(
            model.structs[0].sp,
            format!(
                "the padded struct layout could not be parsed by naga: {}",
                e.message()
            ),
        ),
    }
    validate_bindings(model, errors);
    layouts
}

/// The members and size of the struct named `name` in `module`.
fn struct_members<'m>(
    module: &'m naga::Module,
    name: &str,
) -> Option<(&'m [naga::StructMember], u32)> {
    module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(name))
        .and_then(|(_, t)| match &t.inner {
            naga::TypeInner::Struct { members, span } => Some((members.as_slice(), *span)),
            _ => None,
        })
}

/// Every struct's size and its fields' offsets (padding members skipped),
/// as naga laid out `module`.
fn read_layouts(model: &Model, module: &naga::Module) -> Vec<StructLayout> {
    model
        .structs
        .iter()
        .map(|s| match struct_members(module, &s.wgsl_name) {
            Some((members, span)) => StructLayout {
                size: span,
                offsets: members
                    .iter()
                    .filter(|m| {
                        s.fields
                            .iter()
                            .any(|f| m.name.as_deref() == Some(f.wgsl_name.as_str()))
                    })
                    .map(|m| m.offset)
                    .collect(),
            },
            None => StructLayout::default(),
        })
        .collect()
}

fn attr_for(index: usize, ty: &Ty, layouts: &[StructLayout]) -> String {
    let mut a = String::new();
    let needs_align = index == 0 || matches!(ty, Ty::Struct(_) | Ty::Array(..));
    if needs_align {
        a.push_str("@align(16) ");
    }
    if let Ty::Struct(i) = ty {
        let size = layouts.get(*i).map(|l| l.size).unwrap_or(0);
        if size > 0 {
            a.push_str(&format!("@size({}) ", round_up(16, size)));
        }
    }
    a
}

/// Arrays in a uniform buffer need an element stride that is a multiple of 16.
fn check_array(ty: &Ty, model: &Model) -> Result<(), String> {
    if let Ty::Array(elem, _) = ty {
        match &**elem {
            // Scalars and Vec2 are padded to 16 bytes per element
            // (`names::Pad`); the rest already have a 16-byte stride.
            Ty::Vec(_) | Ty::Mat(_) | Ty::Struct(_) | Ty::F32 | Ty::I32 | Ty::U32 | Ty::IntVar(_) => Ok(()),
            Ty::Array(..) => Err("arrays of arrays are not supported in a light-model struct; use an array of a struct that holds the inner array".to_string()),
            other => Err(format!(
                "this struct cannot be laid out for a uniform buffer: an array of `{}` has an element \
                 stride of {} bytes, and WGSL's uniform rules need a multiple of 16; use an array of \
                 Vec4 (pack four values per element) or of a struct",
                back::wgsl_ty(other, model),
                match other {
                    Ty::Vec(2) => 8,
                    Ty::Array(..) => 0,
                    _ => 4,
                }
            )),
        }
    } else {
        Ok(())
    }
}

/// Validates a uniform and a storage binding of every struct (and of an
/// array of it), so a layout that WGSL rejects is a compile error.
fn validate_bindings(model: &Model, errors: &mut Errors) {
    let mut text = back::struct_prelude(model);
    for s in &model.structs {
        text.push_str(&back::write_struct(s, model, &[]).text);
    }
    let mut binding = 0;
    for s in &model.structs {
        let n = &s.wgsl_name;
        text.push_str(&format!(
            "@group(0) @binding({b0}) var<uniform> layout_check_u{b0}: {n};\n\
             @group(0) @binding({b1}) var<uniform> layout_check_u{b1}: array<{n}, 2>;\n\
             @group(0) @binding({b2}) var<storage, read> layout_check_s{b2}: array<{n}>;\n",
            b0 = binding,
            b1 = binding + 1,
            b2 = binding + 2
        ));
        binding += 3;
    }
    let fallback = model
        .structs
        .first()
        .map(|s| s.sp)
        .unwrap_or_else(Sp::call_site);
    if let Err(e) = crate::valid::validate(&text, &[], fallback) {
        errors.push(syn::Error::new(
            e.span(),
            format!("a light-model struct cannot be laid out for GPU buffers: {e}"),
        ));
    }
}
