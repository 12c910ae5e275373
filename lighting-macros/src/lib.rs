//! The `#[light_model]` attribute.
//!
//! A light model is an inline Rust module of plain functions, constants and
//! `use`s of glam. The attribute keeps every item unchanged (the CPU code) and
//! adds, inside the module:
//!
//! - `WGSL`: the whole module translated to WGSL, parsed and validated by naga
//!   at compile time against the WebGPU baseline;
//! - `f64`: a twin of every function in f64 (`f32 -> f64`, `VecN -> DVecN`),
//!   the reference for accuracy figures;
//! - `ITEMS`: the item table (name, WGSL text, dependencies) so a consumer can
//!   take part of a module with exactly what it depends on;
//! - `kernels`: one descriptor per function, with a naga-validated compute
//!   shader that wraps it, for evaluation on a GPU.
//!
//! The pipeline is visible in the modules: `front` turns syn's tree into a
//! typed IR (`ir`) and rejects what is outside the subset, `layout` lays out
//! structs with naga, `back` writes WGSL text while recording which Rust
//! tokens produced which bytes, `valid` runs naga and maps its spans back,
//! `twin` writes the f64 and error-bound twins and `expand` assembles the
//! output tokens. Everything runs on `proc_macro2` types so it is unit-tested
//! in this crate; the entry point below only hands off.
#![forbid(unsafe_code)]

mod back;
mod descriptor;
mod expand;
mod front;
mod ir;
mod layout;
mod names;
mod span;
mod twin;
mod valid;

#[cfg(test)]
mod fuzz;

use proc_macro::TokenStream;

/// Translates an inline module of light-model functions to WGSL, validated by
/// naga at compile time, and adds its f64 twin, item table and GPU kernels.
///
/// See the `lighting_core` crate documentation for the supported subset and
/// the table of Rust-versus-WGSL semantic choices.
#[proc_macro_attribute]
pub fn light_model(args: TokenStream, item: TokenStream) -> TokenStream {
    // lighting-core's `twins` feature turns this crate's on: the functions'
    // f64 and error-bound twins, for checks and reports.
    expand::light_model_with(args.into(), item.into(), cfg!(feature = "twins"), |text| {
        text.parse::<TokenStream>()
            .map(Into::into)
            .map_err(|e| e.to_string())
    })
    .into()
}
