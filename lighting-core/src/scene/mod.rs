//! Scenes: a validated description of lights (each with its formulas), a
//! material, a camera and objects; its shader, specialised to exactly what
//! its lights use; and its rendering on the GPU (a real wgpu render
//! pipeline) and on the CPU (the same model functions), compared pixel by
//! pixel against the f64 twin.
//!
//! The geometry is deferred: a G-buffer of world position, normal and
//! albedo is ray cast once on the CPU, and both sides shade exactly those
//! values, so every difference between the images is the lighting's.
//!
//! ```
//! # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
//! use lighting_core::{gpu::GpuContext, scene::{self, GBuffer, Shading}};
//! let s = scene::presets::default_scene();
//! let g = GBuffer::of(&s, 160, 120)?;
//! let shading = Shading::of_scene(&s)?;
//! let ctx = GpuContext::new()?;
//! let gpu = scene::render_gpu(&ctx, &shading, &g)?;
//! let cpu = scene::render_cpu(&shading, &g, &|_| {});
//! let c = scene::compare(&g, &gpu, &cpu);
//! assert_eq!(c.outside_bound, 0);
//! println!("GPU vs CPU: max {} ULP", c.gpu_cpu.max());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod describe;
mod gbuffer;
mod image_files;
mod plan;
pub mod presets;
mod render;

pub use describe::{
    Camera, Edge, Falloff, Geometry, Light, LightKind, Object, Scene, SceneError, SurfaceMaterial,
    Terms,
};
pub use gbuffer::{GBuffer, Texel, MAX_PIXELS, MAX_SIDE};
pub use image_files::{difference_image, write_png, DifferenceImage, ImageError, LEGEND_HEIGHT};
pub use plan::{
    describe_light, light_codes, light_words, scene_light_words, MAX_SHADER_BLOCKS, WORDS_PER_LIGHT,
};
pub use render::{
    compare, compare_target, frame_words, image_ulps, read_target, render_cpu, render_gpu, srgb8,
    validate_wgsl, ChannelStats, Comparison, CpuImages, GpuFrame, Image, PixelPanic, RenderError,
    Shading,
};
