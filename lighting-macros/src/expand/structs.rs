//! GPU twins of the model's structs (`gpu::Name`), their `GpuStruct` and
//! `GpuValue` impls, and the layout assertions that tie them to WGSL.

use super::*;

/// GPU twins of the structs (`gpu::Name`), their `GpuStruct` and `GpuValue`
/// impls, compile-time layout assertions and round-trip shaders.
pub(super) fn struct_tokens(g: &Generated, items: &[syn::Item], module: &str) -> TokenStream {
    let model = &g.model;
    let mut twins = Vec::new();
    let mut impls = Vec::new();
    for (si, (s, l)) in model.structs.iter().zip(&g.layouts).enumerate() {
        let Some(item) = items.iter().find_map(|i| match i {
            syn::Item::Struct(st) if names::plain(&st.ident) == s.name => Some(st),
            _ => None,
        }) else {
            continue;
        };
        let name = &item.ident;
        let fnames: Vec<&syn::Ident> = item
            .fields
            .iter()
            .filter_map(|f| f.ident.as_ref())
            .collect();
        let ftys: Vec<&syn::Type> = item.fields.iter().map(|f| &f.ty).collect();
        // The GPU twin: fields at naga's offsets, explicit padding between.
        let mut twin_fields = Vec::new();
        let mut conv = Vec::new();
        let mut asserts = Vec::new();
        let mut cursor = 0u32;
        let mut pad = 0usize;
        // Padding fields take names none of the struct's own fields has
        // (a hand-written `_pad0` is common in GPU structs).
        let field_names: Vec<String> = fnames.iter().map(|f| names::plain(f)).collect();
        let pad_name = |pad: &mut usize| loop {
            let name = format!("_pad{pad}");
            *pad += 1;
            if !field_names.contains(&name) {
                return format_ident!("{}", name);
            }
        };
        for (i, f) in s.fields.iter().enumerate() {
            let off = l.offsets.get(i).copied().unwrap_or(cursor);
            if off > cursor {
                let p = pad_name(&mut pad);
                let words = ((off - cursor) / 4) as usize;
                twin_fields.push(quote!(pub #p: [u32; #words]));
                conv.push(quote!(#p: [0; #words]));
            }
            let fname = fnames[i];
            let (ty, size, value) = gpu_field(&f.ty, model, &g.layouts, quote!(self.#fname));
            twin_fields.push(quote!(pub #fname: #ty));
            conv.push(quote!(#fname: #value));
            let off_usize = off as usize;
            let sp = f.sp.start;
            let msg = format!(
                "GPU twin of `{}::{}`: field `{}` is not at naga's offset {off}",
                module, s.name, f.name
            );
            asserts.push(quote_spanned! {sp=>
                ::core::assert!(::core::mem::offset_of!(gpu::#name, #fname) == #off_usize, #msg);
            });
            cursor = off + size;
        }
        if l.size > cursor {
            let p = pad_name(&mut pad);
            let words = ((l.size - cursor) / 4) as usize;
            twin_fields.push(quote!(pub #p: [u32; #words]));
            conv.push(quote!(#p: [0; #words]));
        }
        let size = l.size as usize;
        let size_msg = format!(
            "GPU twin of `{}::{}` is not naga's {size} bytes",
            module, s.name
        );
        let doc = format!(
            "GPU twin of [`super::{0}`]: `#[repr(C)]`, {size} bytes, every field at the offset naga computes for the WGSL struct `{1}` (valid in uniform and storage buffers).",
            s.name, s.wgsl_name
        );
        twins.push(quote! {
            #[doc = #doc]
            #[repr(C)]
            #[derive(Clone, Copy, Debug, PartialEq, ::lighting_core::__private::bytemuck::Pod, ::lighting_core::__private::bytemuck::Zeroable)]
            #[bytemuck(crate = "::lighting_core::__private::bytemuck")]
            pub struct #name { #(#twin_fields),* }
        });
        let (shader, entry) = round_trip_shader(model, &g.layouts, &g.items, si);
        let wgsl_name = &s.wgsl_name;
        // Reading a value back from its twin's words: every field at naga's
        // offset, array elements at their WGSL stride.
        let reads: Vec<TokenStream> = s
            .fields
            .iter()
            .zip(&ftys)
            .enumerate()
            .map(|(k, (f, fty))| {
                let o = l.offsets.get(k).copied().unwrap_or(0) as usize / 4;
                match (&f.ty, strip_type(fty)) {
                    // A Mat3's columns are 16 bytes apart in a struct.
                    (Ty::Mat(3), _) => quote! {
                        ::lighting_core::mat3_from_struct_words(words.get(#o..).unwrap_or(&[]))
                    },
                    (Ty::Array(e, _), _) if **e == Ty::Mat(3) => {
                        let stride = stride_in_struct(e, &g.layouts);
                        quote! {
                            ::core::array::from_fn(|__k| {
                                ::lighting_core::mat3_from_struct_words(
                                    words.get(#o + __k * #stride..).unwrap_or(&[]),
                                )
                            })
                        }
                    }
                    (Ty::Array(e, _), syn::Type::Array(arr)) => {
                        let ety = &arr.elem;
                        let stride = stride_in_struct(e, &g.layouts);
                        quote! {
                            ::core::array::from_fn(|__k| {
                                <#ety as ::lighting_core::GpuValue>::read_words(
                                    words.get(#o + __k * #stride..).unwrap_or(&[]),
                                )
                            })
                        }
                    }
                    _ => quote! {
                        <#fty as ::lighting_core::GpuValue>::read_words(words.get(#o..).unwrap_or(&[]))
                    },
                }
            })
            .collect();
        let words_n = size / 4;
        impls.push(quote! {
            const _: () = {
                ::core::assert!(::core::mem::size_of::<gpu::#name>() == #size, #size_msg);
                #(#asserts)*
            };
            impl ::lighting_core::GpuStruct for #name {
                type Gpu = gpu::#name;
                const WGSL_NAME: &'static str = #wgsl_name;
                const ROUND_TRIP_SHADER: &'static str = #shader;
                const ROUND_TRIP_ENTRY: &'static str = #entry;
                fn to_gpu(&self) -> gpu::#name {
                    gpu::#name { #(#conv),* }
                }
            }
            impl ::lighting_core::GpuValue for #name {
                type Wide = f64::#name;
                /// The GPU twin's size in words: kernels take this struct as
                /// its twin's bytes, padding included.
                const WORDS: usize = #words_n;
                fn write_words(&self, out: &mut ::std::vec::Vec<u32>) {
                    let twin = ::lighting_core::GpuStruct::to_gpu(self);
                    for c in ::lighting_core::__private::bytemuck::bytes_of(&twin).chunks_exact(4) {
                        out.push(u32::from_ne_bytes([c[0], c[1], c[2], c[3]]));
                    }
                }
                fn read_words(words: &[u32]) -> Self {
                    #name { #(#fnames: #reads),* }
                }
                fn widen(&self) -> f64::#name {
                    f64::#name { #(#fnames: ::lighting_core::GpuValue::widen(&self.#fnames)),* }
                }
                fn lanes(&self, out: &mut ::std::vec::Vec<::lighting_core::Lane>) {
                    #(::lighting_core::GpuValue::lanes(&self.#fnames, out);)*
                }
                fn wide_lanes(w: &f64::#name, out: &mut ::std::vec::Vec<::core::primitive::f64>) {
                    #(<#ftys as ::lighting_core::GpuValue>::wide_lanes(&w.#fnames, out);)*
                }
                type Bound = __bound::#name;
                fn to_bound(&self) -> __bound::#name {
                    __bound::#name { #(#fnames: ::lighting_core::GpuValue::to_bound(&self.#fnames)),* }
                }
                fn bound_lanes(b: &__bound::#name, out: &mut ::std::vec::Vec<::lighting_core::bound::B>) {
                    #(<#ftys as ::lighting_core::GpuValue>::bound_lanes(&b.#fnames, out);)*
                }
            }
        });
    }
    if twins.is_empty() {
        return quote!();
    }
    quote! {
        /// GPU twins of this model's structs, laid out as naga lays out their WGSL.
        #[allow(missing_docs)]
        pub mod gpu {
            #(#twins)*
        }
        #(#impls)*
    }
}

/// The twin field type, its size in bytes and the conversion from `value`.
pub(super) fn gpu_field(
    t: &Ty,
    model: &Model,
    layouts: &[crate::layout::StructLayout],
    value: TokenStream,
) -> (TokenStream, u32, TokenStream) {
    match t {
        Ty::F32 => (quote!(f32), 4, value),
        Ty::I32 | Ty::IntVar(_) => (quote!(i32), 4, value),
        Ty::U32 => (quote!(u32), 4, value),
        Ty::Vec(n) => {
            let n = *n as usize;
            (quote!([f32; #n]), 4 * n as u32, quote!(#value.to_array()))
        }
        // WGSL's columns: a Mat3 column is a vec3 padded to 16 bytes.
        Ty::Mat(2) => (quote!([[f32; 2]; 2]), 16, quote!(#value.to_cols_array_2d())),
        Ty::Mat(3) => (
            quote!([[f32; 4]; 3]),
            48,
            quote!(#value.to_cols_array_2d().map(|c| [c[0], c[1], c[2], 0.0])),
        ),
        Ty::Mat(_) => (quote!([[f32; 4]; 4]), 64, quote!(#value.to_cols_array_2d())),
        Ty::Struct(i) => {
            let name = names::rust_ident(&model.structs[*i].name, Span::call_site());
            let size = layouts.get(*i).map(|l| l.size).unwrap_or(0);
            (
                quote!(#name),
                size,
                quote!(::lighting_core::GpuStruct::to_gpu(&#value)),
            )
        }
        Ty::Array(elem, n) => {
            let n = *n as usize;
            match &**elem {
                Ty::Vec(3) => (
                    quote!([[f32; 4]; #n]),
                    16 * n as u32,
                    quote!(::core::array::from_fn(|i| { let v = #value[i]; [v.x, v.y, v.z, 0.0] })),
                ),
                Ty::Vec(4) => (
                    quote!([[f32; 4]; #n]),
                    16 * n as u32,
                    quote!(::core::array::from_fn(|i| #value[i].to_array())),
                ),
                // Padded elements (`names::Pad`): the value, then zeros to 16 bytes.
                e if crate::ir::pad_of(e).is_some() => {
                    let (lane, elem) = match crate::ir::pad_of(e) {
                        Some(Pad::I32) => (quote!(i32), quote!([v, 0, 0, 0])),
                        Some(Pad::U32) => (quote!(u32), quote!([v, 0, 0, 0])),
                        Some(Pad::Vec2) => (quote!(f32), quote!([v.x, v.y, 0.0, 0.0])),
                        _ => (quote!(f32), quote!([v, 0.0, 0.0, 0.0])),
                    };
                    (
                        quote!([[#lane; 4]; #n]),
                        16 * n as u32,
                        quote!(::core::array::from_fn(|i| { let v = #value[i]; #elem })),
                    )
                }
                e @ Ty::Mat(_) => {
                    let (t, size, conv) = gpu_field(e, model, layouts, quote!(#value[i]));
                    (
                        quote!([#t; #n]),
                        size * n as u32,
                        quote!(::core::array::from_fn(|i| #conv)),
                    )
                }
                Ty::Struct(j) => {
                    let name = names::rust_ident(&model.structs[*j].name, Span::call_site());
                    let size = layouts.get(*j).map(|l| l.size).unwrap_or(0);
                    (
                        quote!([#name; #n]),
                        size * n as u32,
                        quote!(::core::array::from_fn(|i| ::lighting_core::GpuStruct::to_gpu(&#value[i]))),
                    )
                }
                _ => (quote!(()), 0, quote!(())),
            }
        }
        Ty::Bool | Ty::Slice(_) | Ty::Unit | Ty::Never | Ty::Error => (quote!(()), 0, quote!(())),
    }
}

/// Number of elements the round-trip shader reads from each buffer.
pub const ROUND_TRIP_ELEMENTS: u32 = 4;
