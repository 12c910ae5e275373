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
mod generated;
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
/// The module's own items stay as written (the CPU code, `#[inline]` added
/// to functions). Beside them, inside the module, it generates:
///
/// | item | what it is | e.g. for `mod m { pub fn f(x: f32) -> f32 { .. } }` |
/// |---|---|---|
/// | `WGSL` | `&'static str`: the module in WGSL, validated by naga at compile time | `m::WGSL.contains("fn f(x: f32) -> f32")` |
/// | `ITEMS` | the item table (WGSL text and dependencies of every item) for `lighting_core::select` and `compose` | `lighting_core::select(m::ITEMS, &["f"])` |
/// | `f64` | a twin of every function and struct in f64 (`f32 -> f64`, `VecN -> DVecN`): the reference | `m::f64::f(2.0_f64)` |
/// | `__bound` | the error-bound twin (`lighting_core::bound::B`), which `parity` and `report` run (hidden) | - |
/// | `kernels` | one descriptor per function that runs it on a GPU (`ctx.eval`, `parity::check`) | `ctx.eval(m::kernels::f, &[(2.0,)])` |
/// | `gpu` | a `#[repr(C)]` `bytemuck::Pod` twin of every struct at its WGSL offsets, with `GpuStruct` / `GpuValue` impls | `bytemuck::bytes_of(&light.to_gpu())` |
///
/// `#[light_model(twins)]` keeps the function twins whatever lighting-core's
/// features. A construct outside the subset is a compile error under its
/// tokens, saying what to write instead; the subset and every
/// Rust-versus-WGSL choice are in `lighting_core::semantics`, and the
/// `lighting_core` front page runs an example of each item above.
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
