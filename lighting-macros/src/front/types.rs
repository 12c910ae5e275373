//! Type lowering and type names.

use super::*;

#[derive(Clone, Copy, PartialEq)]
pub(super) enum TypeUse {
    /// A function parameter or result, a local, a constant.
    Value,
    Param,
    /// A struct field: must be host-shareable.
    Field,
}

pub(super) fn lower_type(ty: &syn::Type, cx: &ModuleCx, errors: &mut Errors, usage: TypeUse) -> Ty {
    // Only errors need the extent: writing the type out as tokens for
    // every type lowered costs more than lowering it.
    let sp = || Sp::of(ty);
    match ty {
        syn::Type::Paren(p) => lower_type(&p.elem, cx, errors, usage),
        syn::Type::Group(g) => lower_type(&g.elem, cx, errors, usage),
        syn::Type::Tuple(t) if t.elems.is_empty() => Ty::Unit,
        syn::Type::Tuple(_) => {
            errors.at(
                sp(),
                "tuples are not supported in a light model; use a struct of this module",
            );
            Ty::Error
        }
        syn::Type::Reference(r)
            if usage == TypeUse::Param && matches!(&*r.elem, syn::Type::Slice(_)) =>
        {
            let syn::Type::Slice(sl) = &*r.elem else {
                return Ty::Error;
            };
            if let Some(m) = &r.mutability {
                errors.at(
                    Sp::of(m),
                    "a slice parameter is a read-only storage binding on the GPU; write `&[T]`, not `&mut [T]`",
                );
                return Ty::Error;
            }
            if let Some(lt) = &r.lifetime {
                errors.at(
                    Sp::of(lt),
                    format!(
                        "a slice parameter takes no lifetime: write `&[T]`, not `&{lt} [T]`; \
                         a caller's `&{lt} [T]` passes as `&[T]`"
                    ),
                );
                return Ty::Error;
            }
            let elem = lower_type(&sl.elem, cx, errors, TypeUse::Field);
            match elem {
                Ty::F32 | Ty::I32 | Ty::U32 | Ty::Vec(_) | Ty::Struct(_) | Ty::Error => {
                    Ty::Slice(Box::new(elem))
                }
                other => {
                    errors.at(
                        Sp::of(&sl.elem),
                        format!(
                            "a slice parameter holds `f32`, `i32`, `u32`, `Vec2`/`Vec3`/`Vec4` or a struct of this module, not `{}`; put it in a struct field",
                            ty_name(&other, cx)
                        ),
                    );
                    Ty::Error
                }
            }
        }
        syn::Type::Reference(_) | syn::Type::Ptr(_) => {
            let slices = if usage == TypeUse::Param {
                "; a parameter may be a slice `&[T]` (lights whose count is known at run time)"
            } else {
                ""
            };
            errors.at(
                sp(),
                format!(
                    "references and pointers are not supported in a light model; pass values \
                     (every light-model type is `Copy`){slices}"
                ),
            );
            Ty::Error
        }
        syn::Type::Array(a) => {
            let elem = lower_type(&a.elem, cx, errors, usage);
            let n = array_len(&a.len, cx);
            match n {
                Some(n) if n > 0 && n <= MAX_ARRAY_LEN => Ty::Array(Box::new(elem), n),
                _ => {
                    errors.at(
                        Sp::of(&a.len),
                        format!(
                            "the length of an array in a light model must be an integer literal \
                             or a `usize` module `const` with a literal value, from 1 to {MAX_ARRAY_LEN} \
                             (arrays are passed by value, element by element); for lights whose \
                             count is known at run time take a slice parameter `&[T]`"
                        ),
                    );
                    Ty::Error
                }
            }
        }
        syn::Type::Path(p) if p.qself.is_none() => {
            let segs = names::segments(&p.path);
            let last = segs.last().cloned().unwrap_or_default();
            if p.path.segments.iter().any(|s| !s.arguments.is_empty()) {
                let msg = match last.as_str() {
                    "Vec" | "Box" | "Rc" | "Arc" | "HashMap" | "VecDeque" | "BTreeMap" => format!(
                        "`{last}` is a heap type and cannot go to the GPU; use a fixed array `[T; N]`, or a slice parameter `&[T]` for lights whose count is known at run time"
                    ),
                    "Option" | "Result" => format!(
                        "`{last}` is not supported in a light model (WGSL has no sum types); return a value and a `bool` or `u32` flag in a struct"
                    ),
                    _ => format!("generic types are not supported in a light model (WGSL has no generics); use {SUPPORTED_TYPES}"),
                };
                errors.at(sp(), msg);
                return Ty::Error;
            }
            let t = if segs.len() == 1 {
                match last.as_str() {
                    "f32" => Some(Ty::F32),
                    "i32" => Some(Ty::I32),
                    "u32" => Some(Ty::U32),
                    "bool" => Some(Ty::Bool),
                    "usize" => Some(Ty::U32),
                    _ => match cx.glam.get(&last) {
                        Some(Glam::VecType(n)) => Some(Ty::Vec(*n)),
                        Some(Glam::MatType(n)) => Some(Ty::Mat(*n)),
                        _ => cx.structs.get(&last).map(|i| Ty::Struct(*i)),
                    },
                }
            } else if segs.iter().any(|s| s == "glam") {
                match items::glam_item(&last) {
                    Some(Glam::VecType(n)) => Some(Ty::Vec(n)),
                    Some(Glam::MatType(n)) => Some(Ty::Mat(n)),
                    _ => None,
                }
            } else {
                None
            };
            match t {
                Some(t) => {
                    if last == "usize" && usage != TypeUse::Value {
                        errors.at(
                            sp(),
                            "`usize` has no GPU counterpart of the same width; use `u32` here \
                             (`usize` is allowed for locals, casts and array indices)",
                        );
                        return Ty::Error;
                    }
                    if usage == TypeUse::Field && t == Ty::Bool {
                        errors.at(
                            sp(),
                            "`bool` cannot be stored in a GPU buffer (it is not host-shareable in \
                             WGSL); use `u32` with 0 and 1",
                        );
                        return Ty::Error;
                    }
                    t
                }
                None => {
                    let msg = match last.as_str() {
                        "f64" => "`f64` is not available in WGSL's baseline (no SHADER_F64); use \
                                  `f32` (the macro generates the f64 twin `f64::` for reference)"
                            .to_string(),
                        "String" | "str" => "strings are not supported in a light model: GPU \
                                             code has no text; keep names on the CPU and give the \
                                             light a `u32` id instead"
                            .to_string(),
                        "Vec" | "Box" | "Rc" | "Arc" | "HashMap" | "VecDeque" => format!(
                            "`{last}` is a heap type and cannot go to the GPU; use a fixed \
                             array `[T; N]`, or a slice parameter `&[T]` for lights whose \
                             count is known at run time"
                        ),
                        "DVec2" | "DVec3" | "DVec4" => {
                            "f64 vectors are not available in WGSL's baseline; use Vec2/Vec3/Vec4"
                                .to_string()
                        }
                        "i8" | "i16" | "i64" | "i128" | "u8" | "u16" | "u64" | "u128" | "isize" => {
                            format!("`{last}` has no WGSL counterpart; use `i32` or `u32`")
                        }
                        "DMat2" | "DMat3" | "DMat4" => {
                            "f64 matrices are not available in WGSL's baseline; use Mat2/Mat3/Mat4"
                                .to_string()
                        }
                        "Mat3A" | "Vec3A" => format!(
                            "`{last}` is glam's 16-byte-aligned SIMD variant; use `{}` (its WGSL \
                             layout is the same: the struct twin pads it)",
                            &last[..4]
                        ),
                        "Affine2" | "Affine3A" | "Quat" | "DQuat" | "DAffine3" => format!(
                            "`{last}` is not supported in a light model; use Mat2/Mat3/Mat4 \
                             (for an affine transform, a Mat4 or a Mat3 and a Vec3)"
                        ),
                        "Vec2" | "Vec3" | "Vec4" | "Mat2" | "Mat3" | "Mat4" => format!(
                            "`{last}` is not imported in this light model: add `use lighting_core::glam::{last};` (glob imports are not supported)"
                        ),
                        _ => format!(
                            "type `{}` is not supported in a light model; use {SUPPORTED_TYPES}",
                            ty.to_token_stream().to_string().replace(' ', "")
                        ),
                    };
                    errors.at(sp(), msg);
                    Ty::Error
                }
            }
        }
        _ => {
            errors.at(
                sp(),
                format!("this type is not supported in a light model; use {SUPPORTED_TYPES}"),
            );
            Ty::Error
        }
    }
}

pub(super) fn ty_name(t: &Ty, cx: &ModuleCx) -> String {
    match t {
        Ty::Unit => "()".into(),
        Ty::Never => "!".into(),
        Ty::Bool => "bool".into(),
        Ty::I32 => "i32".into(),
        Ty::U32 => "u32".into(),
        Ty::F32 => "f32".into(),
        Ty::Vec(n) => format!("Vec{n}"),
        Ty::Mat(n) => format!("Mat{n}"),
        Ty::IntVar(_) => "{integer}".into(),
        Ty::Struct(i) => cx
            .structs
            .iter()
            .find(|(_, v)| **v == *i)
            .map(|(k, _)| k.clone())
            .unwrap_or_default(),
        Ty::Array(e, n) => format!("[{}; {n}]", ty_name(e, cx)),
        Ty::Slice(e) => format!("&[{}]", ty_name(e, cx)),
        Ty::Error => "{error}".into(),
    }
}
