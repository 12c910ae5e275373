//! Rendering a scene: the GPU through a real wgpu render pipeline (a
//! full-screen triangle whose fragment shader calls the light model's
//! WGSL), the CPU through the same model's functions, and the comparison of
//! both against the f64 twin, pixel by pixel, with derived bounds.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use super::describe::{Scene, SceneError, SurfaceMaterial};
use super::gbuffer::{GBuffer, Texel};
use super::plan;
use crate::glam::{DVec3, Vec3};
use crate::gpu::{GpuContext, GpuError, Timestamps};
use crate::parity::{ulp_distance, ulps_from_reference};
use crate::{bound, GpuSlices, Kernel, KernelRef, SliceKernel};

/// What can go wrong while rendering. Never a panic.
#[derive(Clone, Debug, PartialEq)]
pub enum RenderError {
    Scene(SceneError),
    Gpu(GpuError),
    /// The shader did not validate (naga, at run time, before wgpu sees it).
    Shader(String),
    /// A public field of a [`Shading`] changed after it was made (its
    /// shader, lights, codes, eye, material or storage): its CPU side still
    /// shades what it was made with, so the GPU does not draw another.
    /// Make a new `Shading` instead.
    Changed {
        field: &'static str,
    },
    /// A width or height of zero, or larger than the device's textures.
    Size {
        width: u32,
        height: u32,
        max: u32,
    },
    /// An app's render target is not what [`read_target`] reads: its
    /// format, or its size against the G-buffer's.
    Target {
        format: wgpu::TextureFormat,
        size: (u32, u32),
        gbuffer: (u32, u32),
    },
    /// The frame has more pixels than the device's largest storage binding
    /// holds as a G-buffer (48 bytes a pixel); each side may still be
    /// within [`RenderError::Size`]'s limit (3000 × 100 renders where
    /// 1700 × 1700 does not).
    Pixels {
        width: u32,
        height: u32,
        max_pixels: u64,
    },
}

impl std::fmt::Display for RenderError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RenderError::Scene(e) => write!(f, "{e}"),
            RenderError::Gpu(e) => write!(f, "{e}"),
            RenderError::Shader(m) => write!(f, "the scene shader does not validate: {m}"),
            RenderError::Changed { field } => write!(
                f,
                "the shading's `{field}` changed after it was made, and its CPU side shades what \
                 it was made with; make a new Shading for other values"
            ),
            RenderError::Size { width, height, max } => write!(
                f,
                "cannot render {width}x{height}: each side must be 1 to {max} pixels on this \
                 device (its largest texture)"
            ),
            RenderError::Target {
                format,
                size,
                gbuffer,
            } => write!(
                f,
                "the render target is {format:?}, {}x{}; read_target reads {LINEAR_FORMAT:?} (the \
                 linear colour, unrounded) of the G-buffer's size, {}x{}",
                size.0, size.1, gbuffer.0, gbuffer.1
            ),
            RenderError::Pixels {
                width,
                height,
                max_pixels,
            } => write!(
                f,
                "cannot render {width}x{height} ({} pixels): this device holds at most \
                 {max_pixels} pixels a frame (its largest storage binding, 48 bytes of G-buffer \
                 a pixel)",
                u64::from(*width) * u64::from(*height)
            ),
        }
    }
}

impl std::error::Error for RenderError {}

impl From<GpuError> for RenderError {
    fn from(e: GpuError) -> Self {
        RenderError::Gpu(e)
    }
}

impl From<SceneError> for RenderError {
    fn from(e: SceneError) -> Self {
        RenderError::Scene(e)
    }
}

/// Validates a shader with naga (the WebGPU baseline), as the macro does at
/// compile time: run-time shaders get the same check before wgpu.
pub fn validate_wgsl(wgsl: &str) -> Result<naga::Module, RenderError> {
    let module = naga::front::wgsl::parse_str(wgsl)
        .map_err(|e| RenderError::Shader(e.emit_to_string(wgsl)))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .map_err(|e| RenderError::Shader(e.emit_to_string(wgsl)))?;
    crate::corpus::record("scene", wgsl);
    Ok(module)
}

/// A shading source: the WGSL that shades a G-buffer texel, and the same
/// shading on the CPU in f32, in f64 and in the error-bound twin.
pub struct Shading<'a> {
    /// The complete fragment shader (bindings and entry points included).
    pub wgsl: String,
    pub(crate) cpu: Box<dyn Fn(&Texel) -> Vec3 + Sync + 'a>,
    pub(crate) reference: Box<dyn Fn(&Texel) -> DVec3 + Sync + 'a>,
    pub(crate) bound: Box<dyn Fn(&Texel) -> bound::BVec3 + Sync + 'a>,
    /// The light words the shader reads (binding 1).
    pub lights: Vec<[f32; 4]>,
    /// Per light, what the general shader branches on (binding 3): kind,
    /// falloff, edge, and geometry and terms as bits; empty for a
    /// specialised shader, which reads none.
    pub codes: Vec<[u32; 4]>,
    pub eye: Vec3,
    pub material: SurfaceMaterial,
    /// The storage bindings of a model's slice parameters (group
    /// [`crate::slices::BINDING_GROUP`]): binding and words; empty unless
    /// made by [`Shading::of_model_slices`].
    pub storage: Vec<(u32, Vec<u32>)>,
    /// What the shading was made with: the GPU side refuses to draw with
    /// other values of the public fields ([`RenderError::Changed`]), so the
    /// GPU and the CPU never shade different things and call the difference
    /// error.
    pub(crate) made: Option<Made>,
}

/// A [`Shading`]'s public fields as it was made, each as a hash of its
/// bits (NaN equal to itself; no second copy of large storage).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Made([(&'static str, u64); 6]);

impl Shading<'_> {
    fn made(&self) -> Made {
        use std::hash::{Hash, Hasher};
        let h = |f: &dyn Fn(&mut std::collections::hash_map::DefaultHasher)| {
            let mut s = std::collections::hash_map::DefaultHasher::new();
            f(&mut s);
            s.finish()
        };
        let bits = |v: &[f32], s: &mut std::collections::hash_map::DefaultHasher| {
            v.iter().for_each(|x| x.to_bits().hash(s))
        };
        let m = &self.material;
        Made([
            ("wgsl", h(&|s| self.wgsl.hash(s))),
            ("lights", h(&|s| bits(self.lights.as_flattened(), s))),
            ("codes", h(&|s| self.codes.hash(s))),
            ("eye", h(&|s| bits(&self.eye.to_array(), s))),
            (
                "material",
                h(&|s| bits(&[m.specular_intensity, m.shininess], s)),
            ),
            ("storage", h(&|s| self.storage.hash(s))),
        ])
    }

    /// The first public field that differs from what the shading was made
    /// with.
    fn changed(&self) -> Option<&'static str> {
        let was = self.made.as_ref()?;
        let now = self.made();
        was.0
            .iter()
            .zip(now.0)
            .find(|(a, b)| a.1 != b.1)
            .map(|(a, _)| a.0)
    }

    fn with_made(mut self) -> Self {
        self.made = Some(self.made());
        self
    }
}

impl<'a> Shading<'a> {
    /// A scene's specialised shading: exactly the model items its lights
    /// use, each light's formulas fixed in the shader.
    pub fn of_scene(scene: &'a Scene) -> Result<Shading<'a>, RenderError> {
        Self::specialised(scene, plan::LOOP_MIN)
    }

    /// As [`Shading::of_scene`] with every light written out, no loops: the
    /// same calls in the same order (for measuring loops against unrolling).
    pub fn of_scene_unrolled(scene: &'a Scene) -> Result<Shading<'a>, RenderError> {
        Self::specialised(scene, usize::MAX)
    }

    fn specialised(scene: &'a Scene, loop_min: usize) -> Result<Shading<'a>, RenderError> {
        scene.validate()?;
        // Checked before the text is made: its size grows with the blocks.
        let blocks = plan::shader_blocks(scene, loop_min);
        if blocks > plan::MAX_SHADER_BLOCKS {
            return Err(SceneError::Other {
                part: format!("scene `{}`", scene.name),
                field: "lights",
                problem: format!(
                    "its specialised shader would write out {blocks} groups of calls (each run \
                     of neighbouring lights with the same choices is one, looped; every other \
                     light one), more than the {} allowed: put equal lights next to each \
                     other, or use Shading::general",
                    plan::MAX_SHADER_BLOCKS
                ),
            }
            .into());
        }
        let wgsl =
            plan::scene_wgsl(scene, loop_min).map_err(|e| RenderError::Shader(e.to_string()))?;
        Ok(Self::scene_side(scene, wgsl))
    }

    /// `wgsl` with the scene's CPU side (its lights' calls in f32, f64 and
    /// the bound twin) and the data the shader reads.
    fn scene_side(scene: &'a Scene, wgsl: String) -> Shading<'a> {
        let mut lights = plan::scene_light_words(scene);
        // A storage binding may not be empty: a scene without lights binds
        // one unused word.
        let words = lights.clone();
        if lights.is_empty() {
            lights.push([0.0; 4]);
        }
        let (eye, material) = (scene.camera.eye, scene.material);
        let (w1, w2, w3) = (words.clone(), words.clone(), words);
        Shading {
            wgsl,
            cpu: Box::new(move |t| plan::shade_f32(scene, &w1, t, eye, &material)),
            reference: Box::new(move |t| plan::shade_f64(scene, &w2, t, eye, &material)),
            bound: Box::new(move |t| plan::shade_bound(scene, &w3, t, eye, &material)),
            lights,
            codes: Vec::new(),
            eye,
            material,
            storage: Vec::new(),
            made: None,
        }
        .with_made()
    }

    /// The general (über) shading of the same scene: one shader for every
    /// scene, each light's kind and formulas read from buffer data at run
    /// time; the CPU side is the scene's own (the same calls in the same
    /// order).
    pub fn general(scene: &'a Scene) -> Result<Shading<'a>, RenderError> {
        scene.validate()?;
        let wgsl = plan::general_wgsl().map_err(|e| RenderError::Shader(e.to_string()))?;
        let mut s = Self::scene_side(scene, wgsl);
        s.codes = scene.lights.iter().map(plan::light_codes).collect();
        if s.codes.is_empty() {
            return Err(RenderError::Shader(
                "the general shader needs at least one light (a storage buffer may not be empty)"
                    .into(),
            ));
        }
        Ok(s.with_made())
    }

    /// A user model's shading function: any `#[light_model]` function
    /// `fn shade(position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) -> Vec3`
    /// (its lights are the model's own constants), given by its kernel
    /// descriptor and the model's WGSL.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::{glam::Vec3, light_model, scene::{self, GBuffer, Shading}};
    /// #[light_model]
    /// mod mine {
    ///     use lighting_core::glam::Vec3;
    ///     pub fn shade(position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) -> Vec3 {
    ///         let l = (Vec3::new(0.0, 4.0, 0.0) - position).normalize();
    ///         albedo * normal.dot(l).max(0.0) + (eye - position).normalize() * 0.0
    ///     }
    /// }
    /// let s = scene::presets::default_scene();
    /// let shading = Shading::of_model(mine::WGSL, mine::kernels::shade, s.camera.eye)?;
    /// let ctx = lighting_core::gpu::GpuContext::new()?;
    /// let g = GBuffer::of(&s, 64, 48)?;
    /// let image = scene::render_gpu(&ctx, &shading, &g)?;
    /// assert_eq!(image.linear.len(), 64 * 48);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn of_model(
        model_wgsl: &str,
        kernel: Kernel<(Vec3, Vec3, Vec3, Vec3), Vec3>,
        eye: Vec3,
    ) -> Result<Shading<'static>, RenderError> {
        // The comparison runs the f64 and error-bound twins.
        let (Some(reference), Some(bound)) = (kernel.reference, kernel.bound) else {
            return Err(RenderError::Gpu(GpuError::NoTwins {
                kernel: format!("{}::{}", kernel.module, kernel.name),
            }));
        };
        reserved(model_wgsl)?;
        // The WGSL must hold the kernel's function and everything it needs,
        // as its own model has them: another model's `shade` of the same
        // signature would draw on the GPU what the CPU does not compute.
        let items = (kernel.items)();
        let keep = crate::items::closure(items, &[kernel.name])
            .map_err(|e| RenderError::Shader(e.to_string()))?;
        if let Some(missing) = items
            .iter()
            .zip(keep)
            .find(|(it, k)| *k && !model_wgsl.contains(it.wgsl))
        {
            return Err(RenderError::Shader(format!(
                "the WGSL given is not `{}::{}`'s: it lacks `{}` as that model declares it; \
                 pass that model's WGSL (or a composition holding it unchanged)",
                kernel.module, kernel.name, missing.0.wgsl_name
            )));
        }
        Ok(Shading {
            wgsl: plan::model_wgsl(model_wgsl, kernel.wgsl_name),
            cpu: Box::new(move |t| (kernel.cpu)(t.position, t.normal, t.albedo, eye)),
            reference: Box::new(move |t| {
                reference(
                    t.position.as_dvec3(),
                    t.normal.as_dvec3(),
                    t.albedo.as_dvec3(),
                    eye.as_dvec3(),
                )
            }),
            bound: Box::new(move |t| {
                use crate::bound::BVec3;
                bound(
                    BVec3::input(t.position),
                    BVec3::input(t.normal),
                    BVec3::input(t.albedo),
                    BVec3::input(eye),
                )
            }),
            lights: vec![[0.0; 4]],
            codes: Vec::new(),
            eye,
            material: SurfaceMaterial {
                specular_intensity: 0.0,
                shininess: 1.0,
            },
            storage: Vec::new(),
            made: None,
        }
        .with_made())
    }

    /// A user model's shading function that takes slices, `fn shade(lights:
    /// &[Light], position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) ->
    /// Vec3` (any slices, anywhere in the signature), with the slices it
    /// reads: the lights' count is known only at run time. The shader holds
    /// the function and what it needs (its storage bindings included); the
    /// slices go to those bindings, and the CPU side calls the function
    /// with the same slices.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::{glam::Vec3, light_model, scene::{self, GBuffer, Shading}};
    /// #[light_model]
    /// mod mine {
    ///     use lighting_core::glam::Vec3;
    ///     pub fn shade(lights: &[Vec3], position: Vec3, normal: Vec3, albedo: Vec3, eye: Vec3) -> Vec3 {
    ///         let mut c = Vec3::ZERO;
    ///         for i in 0..lights.len() {
    ///             c += albedo * normal.dot((lights[i] - position).normalize()).max(0.0);
    ///         }
    ///         c + (eye - position) * 0.0
    ///     }
    /// }
    /// let s = scene::presets::default_scene();
    /// let lights = vec![Vec3::new(0.0, 4.0, 0.0), Vec3::new(3.0, 2.0, 1.0)];
    /// let shading = Shading::of_model_slices(mine::kernels::shade, (lights,), s.camera.eye)?;
    /// let ctx = lighting_core::gpu::GpuContext::new()?;
    /// let g = GBuffer::of(&s, 64, 48)?;
    /// let image = scene::render_gpu(&ctx, &shading, &g)?;
    /// assert_eq!(image.linear.len(), 64 * 48);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn of_model_slices<S: GpuSlices + Sync + Send>(
        kernel: SliceKernel<S, (Vec3, Vec3, Vec3, Vec3), Vec3>,
        slices: S,
        eye: Vec3,
    ) -> Result<Shading<'static>, RenderError>
    where
        S::Wide: Sync + Send,
        S::Bound: Sync + Send,
    {
        let info = kernel.info;
        let name = format!("{}::{}", info.module, info.name);
        // The comparison runs the f64 and error-bound twins.
        let (Some(reference), Some(bound)) = (kernel.reference, kernel.bound) else {
            return Err(RenderError::Gpu(GpuError::NoTwins { kernel: name }));
        };
        let items = crate::select((info.items)(), &[info.name])
            .map_err(|e| RenderError::Shader(e.to_string()))?;
        let k = std::sync::Arc::new(kernel.with(slices));
        let storage: Vec<(u32, Vec<u32>)> = k
            .storage()
            .into_iter()
            .map(|(b, n, w)| {
                if n == 0 {
                    Err(GpuError::EmptySlice {
                        kernel: name.clone(),
                        binding: b,
                    })
                } else {
                    Ok((b, w.to_vec()))
                }
            })
            .collect::<Result<_, _>>()?;
        reserved(&items)?;
        let (k1, k2, k3) = (k.clone(), k.clone(), k);
        Ok(Shading {
            wgsl: plan::model_wgsl(&items, info.wgsl_name),
            cpu: Box::new(move |t| k1.cpu((t.position, t.normal, t.albedo, eye))),
            reference: Box::new(move |t| {
                reference(
                    &k2.wide,
                    (
                        t.position.as_dvec3(),
                        t.normal.as_dvec3(),
                        t.albedo.as_dvec3(),
                        eye.as_dvec3(),
                    ),
                )
            }),
            bound: Box::new(move |t| {
                use crate::bound::BVec3;
                bound(
                    &k3.bound,
                    (
                        BVec3::input(t.position),
                        BVec3::input(t.normal),
                        BVec3::input(t.albedo),
                        BVec3::input(eye),
                    ),
                )
            }),
            lights: vec![[0.0; 4]],
            codes: Vec::new(),
            eye,
            material: SurfaceMaterial {
                specular_intensity: 0.0,
                shininess: 1.0,
            },
            storage,
            made: None,
        }
        .with_made())
    }
}

/// An image: linear RGB as rendered (float), and the 8-bit sRGB view.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub linear: Vec<Vec3>,
    pub srgb: Vec<[u8; 4]>,
    /// Median time of one frame (the render pass alone), in milliseconds.
    pub frame_ms: f64,
}

const LINEAR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;
const VIEW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// Frames timed after one warm-up frame; the median is reported.
const TIMED_FRAMES: usize = 5;

/// A scene ready to draw on a device: its pipeline (cached by shader text),
/// bindings and targets. [`render_gpu`] draws and reads it once; benchmarks
/// draw it many times.
pub struct GpuFrame<'c> {
    ctx: &'c GpuContext,
    pipeline: wgpu::RenderPipeline,
    bind: wgpu::BindGroup,
    /// The slices' storage bindings (group 1), if the shader reads any.
    storage: Option<wgpu::BindGroup>,
    linear_tex: wgpu::Texture,
    view_tex: wgpu::Texture,
    linear_view: wgpu::TextureView,
    view_view: wgpu::TextureView,
    size: wgpu::Extent3d,
    /// The render pass's timestamp queries and their buffers, kept from one
    /// [`GpuFrame::draw`] to the next (where the device has timestamps). A
    /// draw takes them out while it runs and puts them back only if it
    /// completed: after a failed or timed-out frame the read-back buffer
    /// may still be in use, so the next draw makes new ones.
    stamps: std::sync::Mutex<Option<Timestamps>>,
    /// Whether the pipeline came from the context's cache.
    pub cached_pipeline: bool,
}

impl<'c> GpuFrame<'c> {
    /// Validates the shader with naga, checks the device's limits, builds
    /// (or reuses) the pipeline and uploads the G-buffer and the lights.
    pub fn new(
        ctx: &'c GpuContext,
        shading: &Shading<'_>,
        g: &GBuffer,
    ) -> Result<GpuFrame<'c>, RenderError> {
        ctx.check_lost()?;
        if !ctx.float_targets {
            // The linear colour is compared unrounded: no f16 stand-in.
            return Err(GpuError::Unsuitable {
                limit: "Rgba32Float render targets (the scene's linear colour, unrounded)"
                    .to_string(),
                have: 0,
                need: 1,
            }
            .into());
        }
        if let Some(field) = shading.changed() {
            return Err(RenderError::Changed { field });
        }
        let device = ctx.device();
        let max = device.limits().max_texture_dimension_2d;
        if g.width == 0 || g.height == 0 || g.width > max || g.height > max {
            return Err(RenderError::Size {
                width: g.width,
                height: g.height,
                max,
            });
        }
        validate_wgsl(&shading.wgsl)?;
        // The G-buffer, the lights and their codes, then one per slice.
        ctx.check_storage_buffers("the scene's fragment shader", 3 + shading.storage.len())?;
        let storage_max = device.limits().max_storage_buffer_binding_size as usize;
        let light_bytes = shading.lights.len() * 16;
        if light_bytes > storage_max {
            return Err(SceneError::TooManyLights {
                lights: shading.lights.len() / plan::WORDS_PER_LIGHT,
                max: storage_max / (16 * plan::WORDS_PER_LIGHT),
            }
            .into());
        }
        // Each slice against the binding size, as `eval` checks it, before
        // wgpu sees a buffer it would refuse.
        for (binding, words) in &shading.storage {
            let bytes = words.len() as u64 * 4;
            if bytes > storage_max as u64 {
                return Err(GpuError::SliceTooLarge {
                    kernel: "the scene's fragment shader".to_string(),
                    binding: *binding,
                    bytes,
                    max_bytes: storage_max as u64,
                }
                .into());
            }
        }
        // Three vec4s (48 bytes) a pixel, checked before they are made.
        if g.texels.len().saturating_mul(48) > storage_max {
            return Err(RenderError::Pixels {
                width: g.width,
                height: g.height,
                max_pixels: (storage_max / 48) as u64,
            });
        }
        let gwords = g.words();
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        // The build catches its own errors (it may run on a thread of its
        // own, under a wait limit): one that raised any is not cached.
        let build = {
            let device = device.clone();
            let wgsl = shading.wgsl.to_string();
            let slots: Vec<u32> = shading.storage.iter().map(|(b, _)| *b).collect();
            move || {
                let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
                let built = build_pipeline(&device, &wgsl, &slots);
                match pollster::block_on(scope.pop()) {
                    Some(e) => Err(e.to_string()),
                    None => Ok(built),
                }
            }
        };
        let (pipeline, group_layout, cached_pipeline) = ctx
            .render_pipeline(&shading.wgsl, build)
            .map_err(|e| match e {
            crate::gpu::BuildError::Gpu(e) => RenderError::Gpu(e),
            crate::gpu::BuildError::Shader(m) => RenderError::Shader(m),
        })?;
        let buffer = |label, contents: &[u8], usage| {
            crate::gpu::upload(device, ctx.queue(), label, contents, usage)
        };
        let gbuf = buffer(
            "g-buffer",
            bytemuck::cast_slice(&gwords),
            wgpu::BufferUsages::STORAGE,
        );
        let lights = buffer(
            "lights",
            bytemuck::cast_slice(&shading.lights),
            wgpu::BufferUsages::STORAGE,
        );
        let codes: Vec<[u32; 4]> = if shading.codes.is_empty() {
            vec![[0; 4]]
        } else {
            shading.codes.clone()
        };
        let codes = buffer(
            "light codes",
            bytemuck::cast_slice(&codes),
            wgpu::BufferUsages::STORAGE,
        );
        let frame_words = frame_words(shading, g);
        let frame = buffer(
            "frame",
            bytemuck::cast_slice(&frame_words),
            wgpu::BufferUsages::UNIFORM,
        );
        let bind = crate::gpu::buffers_bind_group(
            device,
            &group_layout,
            "scene",
            &[&gbuf, &lights, &frame, &codes],
        );
        let storage = if shading.storage.is_empty() {
            None
        } else {
            Some(crate::slices::bind_group(
                device,
                ctx.queue(),
                &pipeline.get_bind_group_layout(crate::slices::BINDING_GROUP),
                shading.storage.iter().map(|(b, w)| (*b, &w[..])),
            ))
        };
        let size = wgpu::Extent3d {
            width: g.width,
            height: g.height,
            depth_or_array_layers: 1,
        };
        let texture = |format, label| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size,
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            })
        };
        let linear_tex = texture(LINEAR_FORMAT, "linear");
        let view_tex = texture(VIEW_FORMAT, "view");
        let linear_view = linear_tex.create_view(&Default::default());
        let view_view = view_tex.create_view(&Default::default());
        if let Some(e) = pollster::block_on(scope.pop()) {
            // A pipeline that raised an error is not kept for the next frame.
            ctx.forget_render_pipeline(&shading.wgsl);
            ctx.lost_after_error()?;
            return Err(RenderError::Shader(e.to_string()));
        }
        Ok(GpuFrame {
            ctx,
            pipeline,
            bind,
            storage,
            linear_tex,
            view_tex,
            linear_view,
            view_view,
            size,
            stamps: std::sync::Mutex::new(Timestamps::of(ctx)),
            cached_pipeline,
        })
    }

    /// Whether timestamp queries are kept for the next [`GpuFrame::draw`]
    /// (a test hook: false on a device without timestamps).
    #[doc(hidden)]
    pub fn __keeps_timestamps(&self) -> bool {
        self.stamps.lock().map(|s| s.is_some()).unwrap_or(false)
    }

    /// Draws one frame and waits for it: the milliseconds of the render
    /// pass, from timestamp queries at its start and end where the device
    /// has them ([`GpuContext::timing`]), otherwise from submission to
    /// completion.
    pub fn draw(&self) -> Result<f64, RenderError> {
        self.ctx.check_lost()?;
        let device = self.ctx.device();
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        // The kept queries, or new ones where another draw holds them or
        // the last one failed.
        let stamps = self
            .stamps
            .lock()
            .ok()
            .and_then(|mut s| s.take())
            .or_else(|| Timestamps::of(self.ctx));
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let attach = |view| {
                Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })
            };
            let mut rp = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[attach(&self.linear_view), attach(&self.view_view)],
                depth_stencil_attachment: None,
                timestamp_writes: stamps.as_ref().map(|t| t.render_writes()),
                occlusion_query_set: None,
                multiview_mask: None,
            });
            rp.set_pipeline(&self.pipeline);
            rp.set_bind_group(0, &self.bind, &[]);
            if let Some(s) = &self.storage {
                rp.set_bind_group(crate::slices::BINDING_GROUP, s, &[]);
            }
            rp.draw(0..3, 0..1);
        }
        let ms = crate::gpu::submit_timed(
            device,
            self.ctx.queue(),
            encoder,
            stamps.as_ref(),
            self.ctx.wait_timeout(),
        )?;
        if let Some(e) = pollster::block_on(scope.pop()) {
            self.ctx.lost_after_error()?;
            return Err(RenderError::Shader(e.to_string()));
        }
        if let (Some(t), Ok(mut kept)) = (stamps, self.stamps.lock()) {
            *kept = Some(t);
        }
        Ok(ms)
    }

    /// The last frame drawn, read back (`frame_ms` left 0).
    pub fn read(&self) -> Result<Image, RenderError> {
        self.ctx.check_lost()?;
        let linear_bytes = read_texture(self.ctx, &self.linear_tex, self.size, 16)?;
        let view_bytes = read_texture(self.ctx, &self.view_tex, self.size, 4)?;
        let linear = bytemuck::cast_slice::<u8, [f32; 4]>(&linear_bytes)
            .iter()
            .map(|p| Vec3::new(p[0], p[1], p[2]))
            .collect();
        let srgb = bytemuck::cast_slice::<u8, [u8; 4]>(&view_bytes).to_vec();
        Ok(Image {
            width: self.size.width,
            height: self.size.height,
            linear,
            srgb,
            frame_ms: 0.0,
        })
    }
}

fn build_pipeline(
    device: &wgpu::Device,
    wgsl: &str,
    storage: &[u32],
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("scene"),
        source: wgpu::ShaderSource::Wgsl(wgsl.into()),
    });
    let entry =
        |binding, ty| crate::buffers::buffer_entry(binding, wgpu::ShaderStages::FRAGMENT, ty, 0);
    let ro = wgpu::BufferBindingType::Storage { read_only: true };
    // Binding 3 (light codes) is read by the general shader only; a
    // specialised shader leaves it unused.
    let group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("scene bindings"),
        entries: &[
            entry(0, ro),
            entry(1, ro),
            entry(2, wgpu::BufferBindingType::Uniform),
            entry(3, ro),
        ],
    });
    let slices: Vec<wgpu::BindGroupLayoutEntry> = storage.iter().map(|&b| entry(b, ro)).collect();
    let slice_layout = (!slices.is_empty()).then(|| {
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("slice bindings"),
            entries: &slices,
        })
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("scene"),
        bind_group_layouts: &match &slice_layout {
            Some(l) => vec![Some(&group_layout), Some(l)],
            None => vec![Some(&group_layout)],
        },
        immediate_size: 0,
    });
    let target = |format| {
        Some(wgpu::ColorTargetState {
            format,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        })
    };
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("scene"),
        layout: Some(&layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("entry_vs"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("entry_fs"),
            compilation_options: Default::default(),
            targets: &[target(LINEAR_FORMAT), target(VIEW_FORMAT)],
        }),
        multiview_mask: None,
        cache: None,
    });
    (pipeline, group_layout)
}

/// Renders the G-buffer with `shading`'s shader through a wgpu render
/// pipeline on `ctx`'s device, to a float target and an sRGB target, and
/// reads both back; `frame_ms` is the median of 5 frames after one warm-up.
pub fn render_gpu(
    ctx: &GpuContext,
    shading: &Shading<'_>,
    g: &GBuffer,
) -> Result<Image, RenderError> {
    let frame = GpuFrame::new(ctx, shading, g)?;
    frame.draw()?;
    let mut times = Vec::new();
    for _ in 0..TIMED_FRAMES {
        times.push(frame.draw()?);
    }
    times.sort_by(|a, b| a.total_cmp(b));
    let mut image = frame.read()?;
    image.frame_ms = times[times.len() / 2];
    Ok(image)
}

/// The scene shader's frame uniform (binding 2) for `shading` over `g`: the
/// eye and shininess, then the specular intensity and the frame's size, for
/// a pipeline of one's own that runs [`Shading::wgsl`].
///
/// ```
/// use lighting_core::scene::{frame_words, presets, GBuffer, Shading};
/// let s = presets::default_scene();
/// let (shading, g) = (Shading::of_scene(&s)?, GBuffer::of(&s, 8, 6)?);
/// let w = frame_words(&shading, &g);
/// assert_eq!((w[1][1], w[1][2]), (8.0, 6.0));
/// assert_eq!(w[0][..3], s.camera.eye.to_array());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_words(shading: &Shading<'_>, g: &GBuffer) -> [[f32; 4]; 2] {
    let e = shading.eye;
    [
        [e.x, e.y, e.z, shading.material.shininess],
        [
            shading.material.specular_intensity,
            g.width as f32,
            g.height as f32,
            0.0,
        ],
    ]
}

/// An app's own render target, read back: `texture` (format `Rgba32Float`,
/// usage `COPY_SRC`, one texel per pixel of `g`) as an [`Image`] (the sRGB
/// view computed from it), checked against `g`'s size.
pub fn read_target(
    ctx: &GpuContext,
    texture: &wgpu::Texture,
    g: &GBuffer,
) -> Result<Image, RenderError> {
    ctx.check_lost()?;
    let size = texture.size();
    if texture.format() != LINEAR_FORMAT || (size.width, size.height) != (g.width, g.height) {
        return Err(RenderError::Target {
            format: texture.format(),
            size: (size.width, size.height),
            gbuffer: (g.width, g.height),
        });
    }
    let bytes = read_texture(ctx, texture, size, 16)?;
    let linear: Vec<Vec3> = bytemuck::cast_slice::<u8, [f32; 4]>(&bytes)
        .iter()
        .map(|p| Vec3::new(p[0], p[1], p[2]))
        .collect();
    let srgb = linear
        .iter()
        .map(|c| [srgb8(c.x), srgb8(c.y), srgb8(c.z), 255])
        .collect();
    Ok(Image {
        width: size.width,
        height: size.height,
        linear,
        srgb,
        frame_ms: 0.0,
    })
}

/// An app's own pipeline checked: its render target (see [`read_target`])
/// against `shading`'s CPU side on the G-buffer the app shaded, pixel by
/// pixel, with the derived bounds: the same [`Comparison`] the scenes give.
/// `shading` is the model function the app's shader calls
/// ([`Shading::of_model`]), `g` the positions, normals and albedos it
/// shaded (a [`GBuffer`]'s `words()` are one storage buffer of them).
pub fn compare_target(
    ctx: &GpuContext,
    texture: &wgpu::Texture,
    g: &GBuffer,
    shading: &Shading<'_>,
) -> Result<Comparison, RenderError> {
    let image = read_target(ctx, texture, g)?;
    let cpu = render_cpu(shading, g, &|_| {});
    Ok(compare(g, &image, &cpu))
}

/// A texture's texels, rows unpadded.
/// A model whose WGSL takes a name the scene shader keeps is a typed
/// error naming it, not a redefinition naga reports in the composed shader.
fn reserved(model_wgsl: &str) -> Result<(), RenderError> {
    match plan::reserved_name(model_wgsl) {
        Some(name) => Err(RenderError::Shader(format!(
            "the model's WGSL names `{name}`: the scene shader keeps `EntryOut` and every name \
             starting with `entry_` for its bindings, entry points and locals; rename it"
        ))),
        None => Ok(()),
    }
}

fn read_texture(
    ctx: &GpuContext,
    texture: &wgpu::Texture,
    size: wgpu::Extent3d,
    texel_bytes: u32,
) -> Result<Vec<u8>, GpuError> {
    let device = ctx.device();
    let row = size.width * texel_bytes;
    let padded =
        row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    // In u64: a 16384-texel-wide frame of 16-byte texels is 2^32 bytes.
    let bytes = padded as u64 * size.height as u64;
    let max = device.limits().max_buffer_size;
    if bytes > max {
        return Err(GpuError::Readback(format!(
            "reading back a {}x{} frame takes a {bytes}-byte buffer; this device's \
             max_buffer_size is {max}",
            size.width, size.height
        )));
    }
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("texture readback"),
        size: bytes,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(size.height),
            },
        },
        size,
    );
    let index = ctx.queue().submit([encoder.finish()]);
    if let Some(e) = pollster::block_on(scope.pop()) {
        ctx.lost_after_error()?;
        return Err(GpuError::Readback(e.to_string()));
    }
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    crate::gpu::wait(device, index, ctx.wait_timeout())?;
    rx.recv()
        .map_err(|e| GpuError::Readback(e.to_string()))?
        .map_err(|e| GpuError::Readback(e.to_string()))?;
    let mut out = Vec::with_capacity(row as usize * size.height as usize);
    {
        let view = buffer
            .get_mapped_range(..)
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        for y in 0..size.height as usize {
            let start = y * padded as usize;
            out.extend_from_slice(&view[start..start + row as usize]);
        }
    }
    buffer.unmap();
    Ok(out)
}

/// The CPU image (f32, the model's CPU functions), its time, and the f64
/// reference and per-pixel bounds.
#[derive(Clone, Debug)]
pub struct CpuImages {
    pub cpu: Vec<Vec3>,
    /// The f32 pass alone, over all threads, in milliseconds.
    pub frame_ms: f64,
    pub reference: Vec<DVec3>,
    /// Per pixel: the bound twin's result and why it is not held to a bound.
    pub bounds: Vec<(bound::BVec3, Vec<bound::Reason>)>,
    /// A pixel whose shading panicked on the CPU (a user model's function,
    /// or one of its twins, that overflows or indexes out of bounds there),
    /// if one did: the first one a thread met (threads shade rows apart, so
    /// which one can differ between runs). Every thread stopped shading
    /// then and the later passes did not run: the pixels left are NaN, and
    /// [`compare`] compares nothing ([`Comparison::cpu_panicked`]).
    pub panicked: Option<PixelPanic>,
}

/// A pixel whose CPU shading panicked, the pass it panicked in, and the
/// panic's message.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelPanic {
    pub x: u32,
    pub y: u32,
    /// `"f32"` (the model's CPU function), `"f64"` (its f64 twin) or
    /// `"bound"` (its error-bound twin).
    pub pass: &'static str,
    pub message: String,
}

impl std::fmt::Display for PixelPanic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let pass = match self.pass {
            "f32" => "the model's CPU function",
            "f64" => "the model's f64 twin",
            _ => "the model's error-bound twin",
        };
        write!(
            f,
            "{pass} panicked at pixel ({}, {}): {}",
            self.x, self.y, self.message
        )
    }
}

/// One pass over the G-buffer, rows split over the threads. A panic of
/// `f` (user code) is caught: the first one is recorded in `panicked` and
/// every thread stops shading, leaving `failed` in the pixels not shaded.
fn rows_in_parallel<T: Send + Clone>(
    g: &GBuffer,
    (background, failed): (T, T),
    f: &(dyn Fn(&Texel) -> T + Sync),
    progress: &(dyn Fn(usize) + Sync),
    (pass, panicked): (&'static str, &Mutex<Option<PixelPanic>>),
) -> Vec<T> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .max(1);
    let w = g.width as usize;
    if w == 0 || g.texels.is_empty() {
        return Vec::new();
    }
    let rows_per = (g.height as usize).div_ceil(threads).max(1);
    let stop = AtomicBool::new(panicked.lock().unwrap_or_else(|e| e.into_inner()).is_some());
    let mut out = vec![background.clone(); g.texels.len()];
    std::thread::scope(|s| {
        for (ci, (chunk, texels)) in out
            .chunks_mut(rows_per * w)
            .zip(g.texels.chunks(rows_per * w))
            .enumerate()
        {
            let (bg, failed, stop) = (background.clone(), failed.clone(), &stop);
            s.spawn(move || {
                for (row, (o, t)) in chunk.chunks_mut(w).zip(texels.chunks(w)).enumerate() {
                    for (x, (o, t)) in o.iter_mut().zip(t).enumerate() {
                        let Some(t) = t else {
                            *o = bg.clone();
                            continue;
                        };
                        if stop.load(Ordering::Relaxed) {
                            *o = failed.clone();
                            continue;
                        }
                        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| f(t))) {
                            Ok(v) => *o = v,
                            Err(payload) => {
                                *o = failed.clone();
                                stop.store(true, Ordering::Relaxed);
                                let mut first = panicked.lock().unwrap_or_else(|e| e.into_inner());
                                if first.is_none() {
                                    *first = Some(PixelPanic {
                                        x: x as u32,
                                        y: (ci * rows_per + row) as u32,
                                        pass,
                                        message: crate::parity::panic_message(payload),
                                    });
                                }
                            }
                        }
                    }
                    progress(1);
                }
            });
        }
    });
    out
}

/// Shades every pixel on the CPU with all cores: the f32 image (timed),
/// then the f64 reference and the bound twin. `progress` is called once per
/// row and pass (3 passes). A model function that panics on a pixel is
/// reported in [`CpuImages::panicked`], not raised (a panic of `progress`
/// itself, the caller's code, is).
pub fn render_cpu(
    shading: &Shading<'_>,
    g: &GBuffer,
    progress: &(dyn Fn(usize) + Sync),
) -> CpuImages {
    let panicked = Mutex::new(None);
    let t = Instant::now();
    let cpu = rows_in_parallel(
        g,
        (Vec3::ZERO, Vec3::NAN),
        &*shading.cpu,
        progress,
        ("f32", &panicked),
    );
    let frame_ms = t.elapsed().as_secs_f64() * 1e3;
    let reference = rows_in_parallel(
        g,
        (DVec3::ZERO, DVec3::NAN),
        &*shading.reference,
        progress,
        ("f64", &panicked),
    );
    let bounded = |t: &Texel| {
        bound::reset_flags();
        let b = (shading.bound)(t);
        (b, bound::reasons())
    };
    let bounds = rows_in_parallel(
        g,
        (
            (bound::BVec3::input(Vec3::ZERO), Vec::new()),
            (bound::BVec3::input(Vec3::NAN), Vec::new()),
        ),
        &bounded,
        progress,
        ("bound", &panicked),
    );
    CpuImages {
        cpu,
        frame_ms,
        reference,
        bounds,
        panicked: panicked.into_inner().unwrap_or_else(|e| e.into_inner()),
    }
}

/// Per-channel error figures of one pair of images.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ChannelStats {
    /// Max and p99 ULP distance per channel (R, G, B), over surface pixels.
    pub max_ulp: [f64; 3],
    pub p99_ulp: [f64; 3],
}

impl ChannelStats {
    pub fn max(&self) -> f64 {
        self.max_ulp.iter().copied().fold(0.0, f64::max)
    }
    pub fn p99(&self) -> f64 {
        self.p99_ulp.iter().copied().fold(0.0, f64::max)
    }
}

fn stats(mut per: [Vec<f64>; 3]) -> ChannelStats {
    let mut s = ChannelStats::default();
    for (c, v) in per.iter_mut().enumerate() {
        v.sort_by(|a, b| a.total_cmp(b));
        if let Some(m) = v.last() {
            s.max_ulp[c] = *m;
            s.p99_ulp[c] = v[((v.len() as f64 * 0.99).ceil() as usize).clamp(1, v.len()) - 1];
        }
    }
    s
}

/// GPU against CPU and each against f64, with how many pixels were held to
/// a derived bound and why the others were not.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Comparison {
    pub width: u32,
    pub height: u32,
    /// Pixels that show a surface (the background is black on both).
    pub pixels: usize,
    /// Surface pixels whose bound twin raised no flag.
    pub bounded_pixels: usize,
    /// Bounded pixels whose GPU-CPU difference exceeds the bound (any channel).
    pub outside_bound: usize,
    /// Bounded pixels whose CPU value is farther from the f64 twin's than
    /// the CPU's and the twin's bounds together allow (any channel).
    pub cpu_f64_outside: usize,
    /// The same for the GPU's value, with the GPU's bound.
    pub gpu_f64_outside: usize,
    pub gpu_cpu: ChannelStats,
    pub gpu_f64: ChannelStats,
    pub cpu_f64: ChannelStats,
    /// Largest difference of the 8-bit sRGB views.
    pub gpu_cpu_max_8bit: u8,
    /// Surface pixels that are NaN or infinite on the GPU / the CPU / in f64.
    pub non_finite: [usize; 3],
    /// Surface pixels the f64 image lights that are black, NaN or infinite
    /// on the GPU: light lost to the formula. Lit means a channel's f64
    /// value exceeds the GPU's and the twin's error bounds together (so
    /// black is outside the GPU's bound), or, for a pixel without a derived
    /// bound, is at least `f32::MIN_POSITIVE`.
    pub black_but_lit: usize,
    /// Why pixels were not held to a bound: reason and pixel count, most
    /// frequent first.
    pub unbounded: Vec<(String, usize)>,
    /// Surface pixels that one of the images lacks (an image of another
    /// size than the G-buffer): compared nowhere, so a comparison is sound
    /// only where this is 0 (see [`Comparison::complete`]).
    pub missing: usize,
    /// The CPU shading panicked ([`CpuImages::panicked`], written out):
    /// nothing was compared.
    pub cpu_panicked: Option<String>,
    /// Channels left out of the GPU pairs' ULP figures because the GPU's
    /// value or the one it is held against is below 2^-126, which a GPU may
    /// flush to 0 (millions of ULP of f32 for a difference WGSL allows);
    /// their differences are still held to the bounds.
    pub flushable: usize,
}

impl Comparison {
    /// Whether every surface pixel was compared (no image was short, the
    /// CPU shading did not panic, no image is NaN or infinite at every
    /// surface pixel) and
    /// every bounded pixel is within its bounds: GPU against CPU, and each
    /// against the f64 twin.
    pub fn complete(&self) -> bool {
        // An image with surface pixels but not one finite pixel compared
        // nothing (every pixel unbounded), whatever the counts say.
        let all_non_finite = self.pixels > 0 && self.non_finite.iter().any(|&n| n >= self.pixels);
        !all_non_finite
            && self.missing == 0
            && self.cpu_panicked.is_none()
            && self.outside_bound == 0
            && self.cpu_f64_outside == 0
            && self.gpu_f64_outside == 0
    }
}

/// A summary for people: the frame, the verdict, how many pixels were held
/// to a bound and how many left it, the GPU's distance from the CPU and
/// f64 in ULP, and why pixels were not bounded (the three most frequent).
///
/// ```
/// use lighting_core::scene::{self, presets, GBuffer, Shading};
/// let s = presets::default_scene();
/// let g = GBuffer::of(&s, 8, 6)?;
/// let shading = Shading::of_scene(&s)?;
/// let cpu = scene::render_cpu(&shading, &g, &|_| {});
/// // The CPU's own image in the GPU's place: every pixel within bounds.
/// let image = scene::Image { width: 8, height: 6, linear: cpu.cpu.clone(), srgb: vec![[0; 4]; 48], frame_ms: 0.0 };
/// let text = scene::compare(&g, &image, &cpu).to_string();
/// assert!(text.starts_with("8x6: complete"), "{text}");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
impl std::fmt::Display for Comparison {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::parity::format_ulps as u;
        writeln!(
            f,
            "{}x{}: {}; {} surface pixels, {} held to a derived bound, {} outside it \
             (GPU vs CPU), {} GPU and {} CPU pixels outside their bound against f64",
            self.width,
            self.height,
            if self.complete() {
                "complete"
            } else {
                "NOT complete"
            },
            self.pixels,
            self.bounded_pixels,
            self.outside_bound,
            self.gpu_f64_outside,
            self.cpu_f64_outside,
        )?;
        for (pair, st) in [("GPU vs CPU", &self.gpu_cpu), ("GPU vs f64", &self.gpu_f64)] {
            writeln!(
                f,
                "  {pair}: max {} ULP, p99 {} ULP",
                u(st.max()),
                u(st.p99())
            )?;
        }
        if self.flushable > 0 {
            writeln!(
                f,
                "  ({} channel(s) with a value below 2^-126, which a GPU may flush to 0, left out of the ULP figures; held to their bounds)",
                self.flushable
            )?;
        }
        if self.non_finite.iter().any(|&n| n > 0) {
            writeln!(
                f,
                "  NaN or infinite pixels: GPU {}, CPU {}, f64 {}",
                self.non_finite[0], self.non_finite[1], self.non_finite[2]
            )?;
        }
        if self.missing > 0 {
            writeln!(f, "  {} surface pixels missing from an image", self.missing)?;
        }
        if let Some(p) = &self.cpu_panicked {
            writeln!(f, "  the CPU shading panicked: {p}")?;
        }
        for (reason, n) in self.unbounded.iter().take(3) {
            writeln!(f, "  not bounded, {n} pixels: {reason}")?;
        }
        Ok(())
    }
}

/// The largest ULP distance between two images (over pixels finite in
/// both) and how many pixels differ at all; pixels that only one image has
/// (images of different sizes) count as differing.
pub fn image_ulps(a: &Image, b: &Image) -> (u64, usize) {
    let mut max = 0;
    let mut differ = a.linear.len().abs_diff(b.linear.len());
    for (p, q) in a.linear.iter().zip(&b.linear) {
        let mut any = false;
        for (x, y) in p.to_array().into_iter().zip(q.to_array()) {
            if x.to_bits() != y.to_bits() {
                any = true;
                if x.is_finite() && y.is_finite() {
                    max = max.max(ulp_distance(x, y));
                }
            }
        }
        differ += any as usize;
    }
    (max, differ)
}

/// The 8-bit sRGB encoding of a linear value in [0, 1] (what the sRGB
/// render target stores), for CPU images.
pub fn srgb8(linear: f32) -> u8 {
    let x = if linear.is_nan() {
        0.0
    } else {
        linear.clamp(0.0, 1.0)
    };
    let s = if x <= 0.003_130_8 {
        12.92 * x
    } else {
        1.055 * x.powf(1.0 / 2.4) - 0.055
    };
    (s * 255.0).round() as u8
}

/// Compares the GPU image, the CPU images and the f64 reference.
pub fn compare(g: &GBuffer, gpu: &Image, cpu: &CpuImages) -> Comparison {
    let mut c = Comparison {
        width: g.width,
        height: g.height,
        pixels: g.surface_pixels(),
        ..Default::default()
    };
    if let Some(p) = &cpu.panicked {
        c.cpu_panicked = Some(p.to_string());
        return c;
    }
    let (mut gc, mut gf, mut cf) = (
        [Vec::new(), Vec::new(), Vec::new()],
        [Vec::new(), Vec::new(), Vec::new()],
        [Vec::new(), Vec::new(), Vec::new()],
    );
    let mut reasons: Vec<(String, usize, usize)> = Vec::new();
    for (i, t) in g.texels.iter().enumerate() {
        if t.is_none() {
            continue;
        }
        // A surface pixel an image lacks (an image of another size than
        // the G-buffer, a short read-back) is counted, not skipped.
        let (Some(&gv), Some(&cv), Some(&fv), Some((b, why)), Some(g8)) = (
            gpu.linear.get(i),
            cpu.cpu.get(i),
            cpu.reference.get(i),
            cpu.bounds.get(i),
            gpu.srgb.get(i),
        ) else {
            c.missing += 1;
            continue;
        };
        let ga = gv.to_array();
        let ca = cv.to_array();
        let fa = fv.to_array();
        let ba = [b.x, b.y, b.z];
        if !gv.is_finite() {
            c.non_finite[0] += 1;
        }
        if !cv.is_finite() {
            c.non_finite[1] += 1;
        }
        if !fv.is_finite() {
            c.non_finite[2] += 1;
        }
        // Lit: a channel whose f64 value is farther from zero than the
        // GPU's and the twin's error bounds together reach, so a black GPU
        // pixel there is outside its bound; where no bound was derived, a
        // channel f32 holds as a normal number.
        let lit = (0..3).any(|k| {
            if why.is_empty() {
                fa[k] > ba[k].eg + ba[k].ef
            } else {
                fa[k] >= f32::MIN_POSITIVE as f64
            }
        });
        let black = ga.iter().all(|&x| x == 0.0) || !gv.is_finite();
        if lit && black {
            c.black_but_lit += 1;
        }
        if why.is_empty() {
            c.bounded_pixels += 1;
            let outside = (0..3).any(|k| {
                let d = (ga[k] as f64 - ca[k] as f64).abs();
                // NaN differences are outside too (a bounded pixel has none).
                let inside = d <= ba[k].ec + ba[k].eg;
                !inside && ga[k].to_bits() != ca[k].to_bits()
            });
            if outside {
                c.outside_bound += 1;
            }
            // Each against the f64 twin, within its bound and the twin's.
            let off = |v: &[f32; 3], e: &dyn Fn(usize) -> f64| {
                (0..3).any(|k| {
                    let d = (v[k] as f64 - fa[k]).abs();
                    // A NaN difference is outside too.
                    let inside = d <= e(k) + ba[k].ef;
                    !inside
                })
            };
            if off(&ca, &|k| ba[k].ec) {
                c.cpu_f64_outside += 1;
            }
            if off(&ga, &|k| ba[k].eg) {
                c.gpu_f64_outside += 1;
            }
        } else {
            // The first flag is the pixel's cause; the distinct flags after
            // it follow from it and are counted under it.
            let key = |r: &crate::bound::Reason| {
                format!(
                    "{}: {} at {}:{}:{}",
                    if r.ambiguous {
                        "ambiguous"
                    } else {
                        "out of domain"
                    },
                    r.why,
                    r.file,
                    r.line,
                    r.column
                )
            };
            let mut seen: Vec<String> = Vec::new();
            for r in why.iter() {
                let k = key(r);
                if !seen.contains(&k) {
                    seen.push(k);
                }
            }
            if let Some(cause) = seen.first() {
                match reasons.iter_mut().find(|(k, _, _)| k == cause) {
                    Some(e) => {
                        e.1 += 1;
                        e.2 += seen.len() - 1;
                    }
                    None => reasons.push((cause.clone(), 1, seen.len() - 1)),
                }
            }
        }
        let tiny = |x: f64| x.abs() < f32::MIN_POSITIVE as f64;
        for k in 0..3 {
            let flushable =
                |other: f64| ga[k] as f64 != other && (tiny(ga[k] as f64) || tiny(other));
            if ga[k].is_finite() && ca[k].is_finite() {
                if flushable(ca[k] as f64) {
                    c.flushable += 1;
                } else {
                    gc[k].push(ulp_distance(ga[k], ca[k]) as f64);
                }
            }
            if fa[k].is_finite() {
                if ga[k].is_finite() && !flushable(fa[k]) {
                    gf[k].push(ulps_from_reference(ga[k] as f64, fa[k]));
                }
                if ca[k].is_finite() {
                    cf[k].push(ulps_from_reference(ca[k] as f64, fa[k]));
                }
            }
        }
        for (g8, cv) in g8.iter().zip(ca) {
            let d = (*g8 as i16 - srgb8(cv) as i16).unsigned_abs() as u8;
            c.gpu_cpu_max_8bit = c.gpu_cpu_max_8bit.max(d);
        }
    }
    reasons.sort_by_key(|r| std::cmp::Reverse(r.1));
    c.unbounded = reasons
        .into_iter()
        .map(|(k, n, then)| match then {
            0 => (k, n),
            t => (format!("{k}; then {t} flag(s) that follow from it"), n),
        })
        .collect();
    c.gpu_cpu = stats(gc);
    c.gpu_f64 = stats(gf);
    c.cpu_f64 = stats(cf);
    c
}
