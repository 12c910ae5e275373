//! One source of light math for the CPU and the GPU.
//!
//! Write a light model once, in Rust, inside a [`light_model`] module. The
//! module's functions stay ordinary CPU functions on [`glam`]; the attribute
//! adds their WGSL (validated by naga at compile time), an f64 twin for
//! reference, an item table, and kernel descriptors that run any function on
//! a GPU.
//!
//! ```
//! use lighting_core::light_model;
//!
//! #[light_model]
//! pub mod falloff {
//!     pub const EPS: f32 = 1.0e-4;
//!     pub fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 {
//!         1.0 / (q * d * d + l * d + c)
//!     }
//! }
//!
//! let cpu = falloff::attenuation(2.0, 1.0, 0.09, 0.032);
//! let reference = falloff::f64::attenuation(2.0, 1.0, 0.09, 0.032);
//! assert!((cpu as f64 - reference).abs() < 1e-7);
//! assert!(falloff::WGSL.contains("fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32"));
//! assert_eq!(falloff::kernels::attenuation.words_in, 4);
//! ```
//!
//! ## Start here
//!
//! | you want to | use |
//! |---|---|
//! | write light math once | [`light_model`] on an inline module; [`light`] is the shipped model (the lecture, stable and physically based variants) |
//! | render a scene on the GPU and the CPU and compare | [`scene`]: [`scene::presets`], [`scene::Shading`], [`scene::render_gpu`], [`scene::render_cpu`], [`scene::compare`] |
//! | call the model from your own pipeline | `MODEL::WGSL` or [`select`] (a function and exactly its dependencies), [`compose`] (several models in one source), [`buffers::Binding`] (declaration, layout entry and bytes), the `naga_oil` feature for `#import`, the `wesl` feature for WESL's `import` (Bevy 0.20) |
//! | check your own pipeline against the CPU | [`gpu::GpuContext::from_wgpu`], then [`parity::check`] per function or [`scene::compare_target`] per pixel |
//! | compare variants on error against cost | [`report`] |
//! | find where a function loses its bits | [`attribution::attribute`] (each operation's share, by source line and column) |
//! | know what a "bounded" lane promises | [`bound`] (WGSL's rules as the WebGPU CTS reads them) |
//! | know what a Rust construct means in WGSL | [`semantics`] (the subset and every Rust-versus-WGSL choice) |
//! | check a layout on another output path | [`layouts`], the `backends` feature (GLSL, HLSL, MSL, SPIR-V) |
//!
//! Features: `twins` (default) gives every model function its f64 and
//! error-bound twins, which [`parity`], [`report`] and the [`scene`]
//! comparisons run; without it a model compiles faster and those checks
//! return [`gpu::GpuError::NoTwins`] (`#[light_model(twins)]` keeps a model's
//! twins whatever the features). `plots`, `naga_oil`, `wesl`, `backends` and
//! `gles` add the report's plots, naga_oil composition, WESL modules, naga's
//! other back ends and wgpu's GL back end.
#![forbid(unsafe_code)]

extern crate self as lighting_core;

/// bytemuck, the version the GPU twins derive `Pod` with: `bytes_of` on a
/// twin gives its buffer bytes.
pub use bytemuck;
pub use glam;
pub use lighting_macros::light_model;
/// wgpu, the version lighting-core runs on: wrap an app's own device with
/// [`gpu::GpuContext::from_wgpu`] without a second wgpu dependency.
pub use wgpu;

#[cfg(feature = "backends")]
pub use gpu::backends;
pub use gpu::buffers;
pub use gpu::layouts;
mod check;
pub use check::{attribution, bound, domains, parity};
mod compose;
pub mod corpus;
pub mod gpu;
mod items;
mod model;
#[cfg(feature = "naga_oil")]
pub mod naga_oil;
pub mod report;
#[cfg(feature = "wesl")]
pub mod wesl;
pub use compose::{compose, compose_with_names, ComposeError, ComposedName};
pub mod scene;
pub mod semantics {
    #![doc = include_str!("../SEMANTICS.md")]
}
pub use gpu::slices;
pub(crate) use gpu::value;

pub use model::light;
pub use model::lights::{
    ogre, ogre_preset_for_range, shade, Attenuation, Fragment, GltfRange, LightError, Lights,
    OgrePreset, ShadeArgs, SmoothCone, SpotCone, OGRE_PRESETS,
};

pub use items::{select, Item, ItemKind, Kernel, KernelInfo, KernelRef, OpCounts, SelectError};
pub use slices::{GpuSlices, SliceElem, SliceKernel, StorageCache, WithSlices};
pub use value::{mat3_from_struct_words, CallShape, GpuArgs, GpuValue, Lane};

/// A struct declared in a light model: it has a GPU twin with WGSL's layout.
///
/// The twin is `#[repr(C)]` with explicit padding; its size and every field
/// offset are asserted at compile time against the layout naga computes for
/// the emitted WGSL struct, which is valid in uniform and storage buffers.
///
/// ```
/// use lighting_core::{light_model, GpuStruct, glam::Vec3};
/// #[light_model]
/// mod lights {
///     use lighting_core::glam::Vec3;
///     #[derive(Clone, Copy, Debug)]
///     pub struct Point { pub position: Vec3, pub range: f32 }
/// }
/// let p = lights::Point { position: Vec3::new(1.0, 2.0, 3.0), range: 10.0 };
/// let gpu = p.to_gpu();
/// assert_eq!(std::mem::size_of_val(&gpu), 16); // vec3 then f32 fills one 16-byte slot
/// assert_eq!(lighting_core::bytemuck::bytes_of(&gpu).len(), 16);
/// ```
pub trait GpuStruct {
    /// The `#[repr(C)]` twin with explicit padding, laid out as WGSL lays out
    /// the struct.
    type Gpu: bytemuck::Pod;
    /// The struct's name in WGSL.
    const WGSL_NAME: &'static str;
    /// A compute shader that copies every field of 4 values read from a
    /// uniform array and 4 read from a storage array to a flat buffer (see
    /// [`gpu::GpuContext::round_trip`]).
    const ROUND_TRIP_SHADER: &'static str;
    /// The name of the round-trip shader's `@compute` entry point.
    const ROUND_TRIP_ENTRY: &'static str = "round_trip_main";
    fn to_gpu(&self) -> Self::Gpu;
}

#[doc(hidden)]
pub mod __private {
    pub use bytemuck;
}

/// The README's usage example, compiled as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;
