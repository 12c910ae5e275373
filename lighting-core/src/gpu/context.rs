//! The context: a wgpu device (its own or the app's), kernel evaluation in
//! chunks, struct round trips, pipeline caches and kernel timing.

use std::sync::{Arc, Mutex};

use crate::value::GpuValue;

pub(super) use super::build::lock;
use super::build::{InFlight, Waited};
use super::{GpuError, GpuTiming};

/// Invocations per workgroup in every kernel shader (`@workgroup_size(64)`).
pub const WORKGROUP_SIZE: u32 = 64;

/// A headless wgpu device and the pipelines built on it.
///
/// ```
/// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
/// use lighting_core::{gpu::GpuContext, light_model};
///
/// #[light_model]
/// mod falloff {
///     pub fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 { 1.0 / (q * d * d + l * d + c) }
/// }
///
/// let ctx = GpuContext::new()?;
/// let out = ctx.eval(falloff::kernels::attenuation, &[(2.0, 1.0, 0.09, 0.032)])?;
/// assert!((out[0] - falloff::attenuation(2.0, 1.0, 0.09, 0.032)).abs() < 1e-6);
/// # Ok::<(), lighting_core::gpu::GpuError>(())
/// ```
pub struct GpuContext {
    pub(super) device: wgpu::Device,
    pub(super) queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    pub(super) limits: wgpu::Limits,
    lost: Arc<Mutex<Option<String>>>,
    pub(super) layouts: Layouts,
    /// Shared with pipeline builds that outlast a wait limit (see
    /// [`GpuContext::set_wait_timeout`]): they cache what they build.
    pipelines: Arc<Mutex<PipelineCache>>,
    /// Render pipelines of scene shaders, by shader text (see
    /// [`crate::scene`]), least recently used first, at most
    /// [`RENDER_PIPELINE_CACHE_CAPACITY`].
    render_pipelines: RenderPipelines,
    /// Layouts of kernels with storage bindings, by the bindings they use.
    pub(super) slice_layouts: Mutex<Vec<(Vec<u32>, wgpu::BindGroupLayout, wgpu::PipelineLayout)>>,
    /// Compute pipeline builds under way on threads of their own (under a
    /// wait limit), by shader and entry point.
    building: Arc<InFlight<(ShaderText, &'static str), ComputeBuild>>,
    /// Scene render pipeline builds under way, by shader text.
    render_building: Arc<InFlight<String, RenderBuild>>,
    /// Dispatch buffers kept between calls (see [`super::pool`]).
    pub(super) buffers: Mutex<super::pool::BufferPool>,
    /// A pause at the start of every pipeline build made on a thread of
    /// its own, in nanoseconds (tests only: see
    /// [`GpuContext::__delay_builds`]).
    build_delay: std::sync::atomic::AtomicU64,
    /// How long a call waits for the GPU (see [`GpuContext::set_wait_timeout`]).
    pub(super) wait_timeout: Option<std::time::Duration>,
    /// This context among all of the process's: what a
    /// [`crate::slices::StorageCache`] keeps its bind group for.
    pub(super) id: u64,
    /// Whether the device was opened here (not the app's, through
    /// [`GpuContext::from_wgpu`]): only then does `destroy` destroy it.
    own: bool,
    /// Whether the adapter renders into `Rgba32Float` targets (the scenes'
    /// unrounded linear colour): not on every GL driver.
    pub(crate) float_targets: bool,
}

/// The next context's [`GpuContext::id`].
static NEXT_CONTEXT_ID: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// Render pipelines and their bind group layouts by shader text, least
/// recently used first; shared with builds that outlast a wait limit.
/// What a compute pipeline build gives.
type ComputeBuild = Result<wgpu::ComputePipeline, GpuError>;

/// What a scene render pipeline build gives: the pipeline and its bind
/// group layout, or the shader's error message.
type RenderBuild = Result<(wgpu::RenderPipeline, wgpu::BindGroupLayout), String>;

type RenderPipelines = Arc<Mutex<Vec<(String, wgpu::RenderPipeline, wgpu::BindGroupLayout)>>>;

/// Why a scene render pipeline was not built: the context's error (a
/// timeout), or the shader's, as its message.
#[derive(Debug)]
pub(crate) enum BuildError {
    Gpu(GpuError),
    Shader(String),
}

impl From<GpuError> for BuildError {
    fn from(e: GpuError) -> BuildError {
        BuildError::Gpu(e)
    }
}

/// How many scene render pipelines a context keeps.
pub const RENDER_PIPELINE_CACHE_CAPACITY: usize = 16;

/// The bind group layouts every kernel and round-trip shader uses, declared
/// rather than derived from the shader: a kernel that reads none of its
/// arguments (a function without parameters) keeps binding 0.
#[derive(Debug)]
pub(super) struct Layouts {
    pub(super) kernel: wgpu::PipelineLayout,
    pub(super) kernel_group: wgpu::BindGroupLayout,
    round_trip: wgpu::PipelineLayout,
    round_trip_group: wgpu::BindGroupLayout,
}

impl Layouts {
    fn new(device: &wgpu::Device) -> Layouts {
        let entry =
            |binding, ty| crate::buffers::buffer_entry(binding, wgpu::ShaderStages::COMPUTE, ty, 0);
        let storage = |read_only| wgpu::BufferBindingType::Storage { read_only };
        let uniform = wgpu::BufferBindingType::Uniform;
        let group = |label, entries: &[wgpu::BindGroupLayoutEntry]| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some(label),
                entries,
            })
        };
        let pipeline = |label, group: &wgpu::BindGroupLayout| {
            device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(label),
                bind_group_layouts: &[Some(group)],
                immediate_size: 0,
            })
        };
        let kernel_group = group(
            "kernel bindings",
            &[
                entry(0, storage(true)),
                entry(1, storage(false)),
                entry(2, uniform),
            ],
        );
        let round_trip_group = group(
            "round trip bindings",
            &[
                entry(0, uniform),
                entry(1, storage(true)),
                entry(2, storage(false)),
            ],
        );
        Layouts {
            kernel: pipeline("kernel", &kernel_group),
            kernel_group,
            round_trip: pipeline("round trip", &round_trip_group),
            round_trip_group,
        }
    }
}

/// How many pipelines a context keeps. A light model has one kernel per
/// function; a session that evaluates more distinct shaders than this
/// rebuilds the least recently used one when it comes back.
pub const PIPELINE_CACHE_CAPACITY: usize = 64;

/// Compiled pipelines by shader text and entry point, least recently used
/// first; bounded by [`PIPELINE_CACHE_CAPACITY`].
#[derive(Default)]
struct PipelineCache {
    entries: Vec<(ShaderText, &'static str, wgpu::ComputePipeline)>,
    /// Shader modules by text, least recently used first, at most
    /// [`MODULE_CACHE_CAPACITY`]: the entry points of one shader (a
    /// kernel's evaluation and benchmark entries) share one module.
    modules: Vec<(ShaderText, wgpu::ShaderModule)>,
    /// Set by [`GpuContext::destroy`] on an app's device: a build still
    /// under way keeps nothing.
    closed: bool,
}

/// A compute shader's whole text, as the caches key it, with its hash to
/// compare first. Nothing less than the whole text names a shader: two
/// kernels whose own parts are equal (a function of the same name and
/// signature in two models) call different functions.
#[derive(Clone)]
pub(super) struct ShaderText {
    hash: u64,
    text: Arc<str>,
}

impl ShaderText {
    pub(super) fn new(text: &str) -> ShaderText {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        text.hash(&mut h);
        ShaderText {
            hash: h.finish(),
            text: text.into(),
        }
    }
}

impl PartialEq for ShaderText {
    fn eq(&self, other: &ShaderText) -> bool {
        self.hash == other.hash && self.text == other.text
    }
}

/// How many compute shader modules a context keeps (one per shader: a
/// kernel's entry points share one).
pub const MODULE_CACHE_CAPACITY: usize = 16;

impl PipelineCache {
    /// The module of `shader` when one is kept (now the most recently
    /// used).
    fn module(&mut self, shader: &ShaderText) -> Option<wgpu::ShaderModule> {
        let i = self.modules.iter().position(|(s, _)| s == shader)?;
        let entry = self.modules.remove(i);
        let m = entry.1.clone();
        self.modules.push(entry);
        Some(m)
    }

    /// Keeps `m` as the module of `shader`, the least recently used one
    /// dropped beyond [`MODULE_CACHE_CAPACITY`].
    fn keep_module(&mut self, shader: &ShaderText, m: wgpu::ShaderModule) {
        if self.closed {
            return;
        }
        self.modules.retain(|(s, _)| s != shader);
        if self.modules.len() >= MODULE_CACHE_CAPACITY {
            self.modules.remove(0);
        }
        self.modules.push((shader.clone(), m));
    }

    fn get(&mut self, shader: &ShaderText, entry: &str) -> Option<wgpu::ComputePipeline> {
        let i = self
            .entries
            .iter()
            .position(|(s, e, _)| *e == entry && s == shader)?;
        let hit = self.entries.remove(i);
        let p = hit.2.clone();
        self.entries.push(hit);
        Some(p)
    }

    /// Keeps `p` as the pipeline of `(shader, entry)`. Two threads that
    /// missed the cache together both build it: the second replaces the
    /// first, so a key is never held twice.
    fn insert(&mut self, shader: &ShaderText, entry: &'static str, p: wgpu::ComputePipeline) {
        if self.closed {
            return;
        }
        self.entries
            .retain(|(s, e, _)| !(*e == entry && s == shader));
        if self.entries.len() >= PIPELINE_CACHE_CAPACITY {
            self.entries.remove(0);
        }
        self.entries.push((shader.clone(), entry, p));
    }
}

impl std::fmt::Debug for GpuContext {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GpuContext")
            .field("adapter", &self.adapter_name())
            .finish()
    }
}

pub use crate::items::KernelRef;

/// Limits a context keeps below what the adapter offers: to share a device
/// with other work, or to exercise batch splitting. `None` takes the
/// adapter's own limit.
///
/// ```
/// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
/// use lighting_core::gpu::{GpuContext, GpuOptions};
/// // Storage bindings of at most 64 KiB: large batches go in several dispatches.
/// let ctx = GpuContext::with_options(GpuOptions {
///     max_storage_binding_bytes: Some(64 * 1024),
///     ..GpuOptions::default()
/// })?;
/// assert_eq!(ctx.max_storage_binding_bytes(), 64 * 1024);
/// # Ok::<(), lighting_core::gpu::GpuError>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GpuOptions {
    /// Bytes one storage binding may hold (arguments or results of one dispatch).
    pub max_storage_binding_bytes: Option<u64>,
    /// Workgroups one dispatch may launch along x.
    pub max_workgroups_per_dimension: Option<u32>,
}

impl GpuContext {
    /// Opens a device on the adapter the environment selects (blocking).
    pub fn new() -> Result<GpuContext, GpuError> {
        Self::with_options(GpuOptions::default())
    }

    /// Opens a device as [`GpuContext::new`] does, with the device limits
    /// lowered to `options` (never raised above the adapter's). A batch
    /// that does not fit one dispatch goes in several; an argument tuple
    /// wider than one binding is [`GpuError::BatchTooLarge`].
    pub fn with_options(options: GpuOptions) -> Result<GpuContext, GpuError> {
        let zero = |field: &str| {
            Err(GpuError::InvalidOptions(format!(
                "GpuOptions::{field} is 0: no kernel could ever run; use None for the adapter's limit"
            )))
        };
        if options.max_workgroups_per_dimension == Some(0) {
            return zero("max_workgroups_per_dimension");
        }
        if options.max_storage_binding_bytes.is_some_and(|b| b < 4) {
            return zero("max_storage_binding_bytes (below one word)");
        }
        pollster::block_on(Self::new_async(options))
    }

    /// The largest storage binding this context uses, in bytes.
    pub fn max_storage_binding_bytes(&self) -> u64 {
        self.limits.max_storage_buffer_binding_size
    }

    /// The most argument tuples of `kernel` one dispatch takes on this
    /// context's limits: what [`GpuContext::time_kernel`] takes at most.
    /// [`GpuContext::eval`] splits larger batches, and splits at
    /// [`EVAL_CHUNK_BYTES`](super::EVAL_CHUNK_BYTES) where that is fewer.
    pub fn max_items_per_dispatch<K: KernelRef>(&self, kernel: K) -> usize {
        let k = kernel.info();
        self.chunk_items(k.words_in, k.words_out)
    }

    pub(super) fn chunk_items(&self, words_in: usize, words_out: usize) -> usize {
        let max_words = self.limits.max_storage_buffer_binding_size / 4;
        let widest = words_in.max(words_out).max(1) as u64;
        let max_groups = self.limits.max_compute_workgroups_per_dimension as u64;
        (max_words / widest)
            .min(max_groups * WORKGROUP_SIZE as u64)
            .min(u32::MAX as u64) as usize
    }

    async fn new_async(options: GpuOptions) -> Result<GpuContext, GpuError> {
        // Without WGPU_BACKEND, try the primary backends (Vulkan, Metal, DX12)
        // first and fall back to every backend (GL, with the `gles` feature)
        // only if none has an adapter.
        let explicit = std::env::var("WGPU_BACKEND")
            .map(|v| !v.is_empty())
            .unwrap_or(false);
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
        if !explicit {
            desc.backends = wgpu::Backends::PRIMARY;
        }
        let mut backends = desc.backends;
        let mut instance = wgpu::Instance::new(desc);
        let mut adapters = instance.enumerate_adapters(backends).await;
        if adapters.is_empty() && !explicit {
            let mut all = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
            all.backends = wgpu::Backends::all();
            backends = all.backends;
            instance = wgpu::Instance::new(all);
            adapters = instance.enumerate_adapters(backends).await;
        }
        let names: Vec<String> = adapters
            .iter()
            .map(|a| {
                let i = a.get_info();
                format!("{} ({:?})", i.name, i.backend)
            })
            .collect();
        let wanted = std::env::var("WGPU_ADAPTER_NAME")
            .ok()
            .filter(|s| !s.is_empty());
        let adapter = match &wanted {
            Some(w) => {
                let w = w.to_lowercase();
                adapters
                    .into_iter()
                    .find(|a| a.get_info().name.to_lowercase().contains(&w))
            }
            None => instance
                .request_adapter(&wgpu::RequestAdapterOptions {
                    power_preference: wgpu::PowerPreference::from_env()
                        .unwrap_or(wgpu::PowerPreference::HighPerformance),
                    ..Default::default()
                })
                .await
                .ok(),
        };
        let Some(adapter) = adapter else {
            return Err(GpuError::NoAdapter {
                wanted,
                available: names,
            });
        };
        let info = adapter.get_info();
        // The device gets every limit the adapter offers: WebGPU's
        // downlevel defaults (4 storage buffers per stage, 2048-texel
        // textures, 16 KiB uniforms) would refuse kernels with three or
        // four slices, renders with slices, wide frames and large struct
        // round trips that the adapter runs. `GpuOptions` lowers two of them.
        let limits = adapter.limits();
        let base = limits.clone();
        let storage = options
            .max_storage_binding_bytes
            .map_or(limits.max_storage_buffer_binding_size, |b| {
                b.min(limits.max_storage_buffer_binding_size)
            });
        let groups = options
            .max_workgroups_per_dimension
            .map_or(base.max_compute_workgroups_per_dimension, |g| {
                g.min(limits.max_compute_workgroups_per_dimension)
            });
        let (device, queue) = adapter
            .request_device(&wgpu::DeviceDescriptor {
                label: Some("lighting-core"),
                // Timestamp queries where the adapter has them: the
                // report then times the compute pass itself.
                required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
                required_limits: wgpu::Limits {
                    max_storage_buffer_binding_size: storage,
                    max_buffer_size: limits.max_buffer_size,
                    max_compute_workgroups_per_dimension: groups,
                    ..base
                },
                ..Default::default()
            })
            .await
            .map_err(|e| GpuError::RequestDevice(e.to_string()))?;
        let float_targets = renders_float(&adapter);
        Ok(Self::from_parts(device, queue, info, true, float_targets))
    }

    /// Wraps a device the application opened itself, so that evaluation,
    /// parity checks, round trips and rendering run on the app's own device
    /// and queue. The device must offer what the kernels need: compute
    /// shaders with three storage/uniform buffers per stage and a storage
    /// binding of at least one argument tuple; anything less is
    /// [`GpuError::Unsuitable`].
    ///
    /// Timing ([`report::run`](crate::report::run),
    /// [`GpuContext::time_kernel`], frame times) uses timestamp queries
    /// only where the app's device was opened with
    /// `wgpu::Features::TIMESTAMP_QUERY`; a device opened with
    /// `Default::default()` has none, and costs below the wall clock's
    /// resolution then measure 0 (the report's `gpu_method` says so). Ask
    /// for the feature where the adapter offers it, as below.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::{gpu::{GpuContext, GpuTiming}, light, wgpu};
    /// let instance = wgpu::Instance::default();
    /// let adapter = pollster::block_on(instance.request_adapter(&Default::default())).unwrap();
    /// let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
    ///     // Timestamp queries where the adapter has them (lavapipe does).
    ///     required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
    ///     ..Default::default()
    /// }))
    /// .unwrap();
    /// let ctx = GpuContext::from_wgpu(&adapter, device, queue)?;
    /// if adapter.features().contains(wgpu::Features::TIMESTAMP_QUERY) {
    ///     assert!(matches!(ctx.timing(), GpuTiming::Timestamps { .. }));
    /// }
    /// let out = ctx.eval(light::kernels::attenuation, &[(0.0, 1.0, 0.0, 0.0)])?;
    /// assert_eq!(out, vec![1.0]);
    /// // The app keeps using the same device for its own work:
    /// let _buffer = ctx.device().create_buffer(&wgpu::BufferDescriptor {
    ///     label: None, size: 16, usage: wgpu::BufferUsages::UNIFORM, mapped_at_creation: false,
    /// });
    /// # Ok::<(), lighting_core::gpu::GpuError>(())
    /// ```
    pub fn from_wgpu(
        adapter: &wgpu::Adapter,
        device: wgpu::Device,
        queue: wgpu::Queue,
    ) -> Result<GpuContext, GpuError> {
        let l = device.limits();
        let need = [
            (
                "max_storage_buffers_per_shader_stage",
                l.max_storage_buffers_per_shader_stage as u64,
                2,
            ),
            (
                "max_uniform_buffers_per_shader_stage",
                l.max_uniform_buffers_per_shader_stage as u64,
                1,
            ),
            (
                "max_compute_workgroups_per_dimension",
                l.max_compute_workgroups_per_dimension as u64,
                1,
            ),
            (
                "max_compute_invocations_per_workgroup",
                l.max_compute_invocations_per_workgroup as u64,
                WORKGROUP_SIZE as u64,
            ),
            (
                "max_compute_workgroup_size_x",
                l.max_compute_workgroup_size_x as u64,
                WORKGROUP_SIZE as u64,
            ),
            (
                "max_storage_buffer_binding_size",
                l.max_storage_buffer_binding_size,
                4,
            ),
        ];
        for (limit, have, want) in need {
            if have < want {
                return Err(GpuError::Unsuitable {
                    limit: limit.to_string(),
                    have,
                    need: want,
                });
            }
        }
        let downlevel = adapter.get_downlevel_capabilities();
        if !downlevel
            .flags
            .contains(wgpu::DownlevelFlags::COMPUTE_SHADERS)
        {
            return Err(GpuError::Unsuitable {
                limit: "compute shaders (DownlevelFlags::COMPUTE_SHADERS)".to_string(),
                have: 0,
                need: 1,
            });
        }
        Ok(Self::from_parts(
            device,
            queue,
            adapter.get_info(),
            false,
            renders_float(adapter),
        ))
    }

    /// `own`: the device was opened here, so its loss callback and its
    /// handler of uncaptured errors are this context's. An app's device
    /// keeps the app's handlers; its errors still reach this context
    /// through error scopes.
    fn from_parts(
        device: wgpu::Device,
        queue: wgpu::Queue,
        info: wgpu::AdapterInfo,
        own: bool,
        float_targets: bool,
    ) -> GpuContext {
        let lost = Arc::new(Mutex::new(None));
        if own {
            let lost_cb = Arc::clone(&lost);
            device.set_device_lost_callback(move |reason, message| {
                *lock(&lost_cb) = Some(format!("{reason:?}: {message}"));
            });
            // Errors are caught by error scopes; anything else is logged, not a panic.
            device.on_uncaptured_error(Arc::new(|e: wgpu::Error| {
                eprintln!("lighting-core: uncaptured wgpu error: {e}");
            }));
        }
        let limits = device.limits();
        let layouts = Layouts::new(&device);
        GpuContext {
            device,
            queue,
            info,
            limits,
            lost,
            layouts,
            pipelines: Arc::new(Mutex::new(PipelineCache::default())),
            render_pipelines: Arc::new(Mutex::new(Vec::new())),
            slice_layouts: Mutex::new(Vec::new()),
            building: Arc::default(),
            build_delay: std::sync::atomic::AtomicU64::new(0),
            render_building: Arc::default(),
            buffers: Mutex::new(super::pool::BufferPool::default()),
            wait_timeout: None,
            id: NEXT_CONTEXT_ID.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            own,
            float_targets,
        }
    }

    /// The device this context runs on (its own, or the app's after
    /// [`GpuContext::from_wgpu`]).
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// The queue this context submits to.
    pub fn queue(&self) -> &wgpu::Queue {
        &self.queue
    }

    /// At most how long a call waits for the GPU to finish its work before
    /// it returns [`GpuError::Timeout`]; `None` (the default) waits as long
    /// as the work takes. Without a limit, a model function that never
    /// returns on some input (a loop whose condition stays true) makes
    /// `eval` wait forever. Building a compute pipeline is covered too: under
    /// a limit a pipeline the context has not built yet is built on a thread
    /// of its own (a driver may compile for seconds there; lavapipe compiles
    /// at the first dispatch instead, which the wait covers). A build that
    /// outlasts the limit goes on and caches its pipeline for a later call.
    /// Scene render pipelines are built the same way.
    ///
    /// After a timeout the work may still be running; later calls on this
    /// context wait behind it.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::gpu::GpuContext;
    /// let mut ctx = GpuContext::new()?;
    /// ctx.set_wait_timeout(Some(std::time::Duration::from_secs(10)));
    /// assert_eq!(ctx.wait_timeout(), Some(std::time::Duration::from_secs(10)));
    /// # Ok::<(), lighting_core::gpu::GpuError>(())
    /// ```
    pub fn set_wait_timeout(&mut self, timeout: Option<std::time::Duration>) {
        self.wait_timeout = timeout;
    }

    /// The limit [`GpuContext::set_wait_timeout`] set.
    pub fn wait_timeout(&self) -> Option<std::time::Duration> {
        self.wait_timeout
    }

    /// How [`GpuContext::time_kernel`] measures a dispatch on this device:
    /// timestamp queries around the compute pass where the device has
    /// `TIMESTAMP_QUERY` (a context from [`GpuContext::new`] asks for it
    /// wherever the adapter offers it; one from [`GpuContext::from_wgpu`]
    /// uses it when the app's device was opened with it), wall time from
    /// submission to completion elsewhere.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::gpu::{GpuContext, GpuTiming};
    /// let ctx = GpuContext::new()?;
    /// match ctx.timing() {
    ///     GpuTiming::Timestamps { period_ns } => println!("timestamps, {period_ns} ns a tick"),
    ///     GpuTiming::WallClock => println!("wall time"),
    /// }
    /// # Ok::<(), lighting_core::gpu::GpuError>(())
    /// ```
    pub fn timing(&self) -> GpuTiming {
        if self
            .device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
        {
            GpuTiming::Timestamps {
                period_ns: self.queue.get_timestamp_period(),
            }
        } else {
            GpuTiming::WallClock
        }
    }

    /// The adapter's name, e.g. `llvmpipe (LLVM 15.0.6, 256 bits)`.
    pub fn adapter_name(&self) -> &str {
        &self.info.name
    }

    /// Everything wgpu knows about the adapter.
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.info
    }

    /// `name (backend, device type)`, for reports.
    pub fn describe(&self) -> String {
        format!(
            "{} ({:?}, {:?}, driver {})",
            self.info.name, self.info.backend, self.info.device_type, self.info.driver_info
        )
    }

    /// Releases the device now (its memory and pipelines). Every later call
    /// on this context returns [`GpuError::DeviceLost`], as it would after a
    /// driver reset. A context made with [`GpuContext::from_wgpu`] leaves
    /// the app's device alive (the app keeps using it): it drops what it
    /// keeps (buffers, pipelines) and ends only itself.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::{gpu::{GpuContext, GpuError}, light};
    /// let ctx = GpuContext::new()?;
    /// ctx.destroy();
    /// assert!(matches!(
    ///     ctx.eval(light::kernels::attenuation, &[(1.0, 1.0, 0.0, 0.0)]),
    ///     Err(GpuError::DeviceLost(_))
    /// ));
    /// # Ok::<(), GpuError>(())
    /// ```
    pub fn destroy(&self) {
        // The loss first, so that no call (nor a chunk or build still under
        // way on another thread) keeps anything after the caches empty. The
        // loss callback may run later (or not at all on some back ends):
        // recorded here, no call reaches a destroyed device.
        {
            let mut lost = lock(&self.lost);
            if lost.is_none() {
                *lost = Some(if self.own {
                    "the device was destroyed by GpuContext::destroy".to_string()
                } else {
                    "this context was ended by GpuContext::destroy (the app's device lives on)"
                        .to_string()
                });
            }
        }
        lock(&self.buffers).clear();
        if self.own {
            self.device.destroy();
        } else {
            *lock(&self.pipelines) = PipelineCache {
                closed: true,
                ..PipelineCache::default()
            };
            lock(&self.render_pipelines).clear();
            lock(&self.slice_layouts).clear();
        }
    }

    /// After an error scope caught an error: [`GpuError::DeviceLost`] where
    /// the cause is a device that is gone (an app that destroyed the device
    /// it lent to [`GpuContext::from_wgpu`], whose loss callback is the
    /// app's, makes every later object invalid), found by an empty
    /// submission the device refuses, and recorded so later calls stop at
    /// [`GpuContext::check_lost`]. `Ok` where the device is alive: the
    /// error is the caller's to report.
    pub(crate) fn lost_after_error(&self) -> Result<(), GpuError> {
        self.check_lost()?;
        let index = self.queue.submit(std::iter::empty());
        let waited = self.device.poll(wgpu::PollType::Wait {
            submission_index: Some(index),
            timeout: Some(std::time::Duration::from_secs(10)),
        });
        if let Err(e @ wgpu::PollError::WrongSubmissionIndex(..)) = waited {
            let message =
                format!("the device refuses submissions, as a destroyed or lost device does ({e})");
            let mut lost = lock(&self.lost);
            return Err(GpuError::DeviceLost(lost.get_or_insert(message).clone()));
        }
        Ok(())
    }

    /// On wgpu's GL back end, which hands the shader to the driver as GLSL:
    /// a uniform buffer that GLSL's `std140` lays out otherwise than the
    /// WGSL (a matrix of two rows) is [`GpuError::Layout`] before anything
    /// is built, where the GPU would read it from other bytes.
    pub(crate) fn check_gl_layout(&self, wgsl: &str) -> Result<(), GpuError> {
        if self.info.backend != wgpu::Backend::Gl {
            return Ok(());
        }
        let Ok(module) = naga::front::wgsl::parse_str(wgsl) else {
            // wgpu reports the parse error itself.
            return Ok(());
        };
        match crate::layouts::std140_mismatch(&module, |_| true) {
            Some(e) => Err(GpuError::Layout(e)),
            None => Ok(()),
        }
    }

    /// [`GpuError::DeviceLost`] once the device is lost or this context
    /// was ended: every GPU entry point asks first.
    pub(crate) fn check_lost(&self) -> Result<(), GpuError> {
        match lock(&self.lost).clone() {
            Some(m) => Err(GpuError::DeviceLost(m)),
            None => Ok(()),
        }
    }

    /// The compute pipeline of `(shader, entry)`: from the cache, or built
    /// and cached. Under a wait limit (see [`GpuContext::set_wait_timeout`])
    /// the build runs on a thread of its own and the call waits for it at
    /// most that long; a build that outlasts the limit goes on and caches
    /// its pipeline for a later call.
    pub(super) fn pipeline(
        &self,
        name: &str,
        shader: &ShaderText,
        entry: &'static str,
        layout: &wgpu::PipelineLayout,
    ) -> Result<wgpu::ComputePipeline, GpuError> {
        if let Some(p) = lock(&self.pipelines).get(shader, entry) {
            return Ok(p);
        }
        self.check_gl_layout(&shader.text)?;
        let (device, cache) = (self.device.clone(), Arc::clone(&self.pipelines));
        let (name, key, layout) = (name.to_string(), shader.clone(), layout.clone());
        let shader = shader.clone();
        self.run_build(&self.building, (key, entry), move || {
            build_pipeline(&device, &cache, &name, &shader, entry, &layout)
        })?
    }

    /// Runs `build`, the build of `key`: on the calling thread without a
    /// wait limit (after waiting for a build of `key` that an earlier call
    /// under a limit left running, rather than making it a second time),
    /// else on a thread of its own, waiting at most the limit (see
    /// [`super::build`]).
    fn run_build<K, T>(
        &self,
        builds: &Arc<InFlight<K, T>>,
        key: K,
        build: impl FnOnce() -> T + Send + 'static,
    ) -> Result<T, GpuError>
    where
        K: PartialEq + Send + 'static,
        T: Clone + Send + 'static,
    {
        let Some(limit) = self.wait_timeout else {
            return Ok(match builds.wait_for(&key) {
                Some(built) => built,
                None => build(),
            });
        };
        let delay = self.build_delay();
        let waited = builds
            .run(key, limit, move || {
                std::thread::sleep(delay);
                build()
            })
            .map_err(|e| GpuError::Readback(format!("no thread for a pipeline build: {e}")))?;
        match waited {
            Waited::Done(built) => Ok(built),
            Waited::TimedOut => Err(GpuError::Timeout { waited: limit }),
            Waited::Lost => Err(GpuError::Readback(
                "the pipeline build ended without a result".to_string(),
            )),
        }
    }

    /// The render pipeline (and its bind group layout) built for `wgsl`:
    /// from the cache when the same text was built before, else `make`'s,
    /// cached (`make` gives a shader error as its message, and a pipeline
    /// whose build raised one is not cached). Under a wait limit (see
    /// [`GpuContext::set_wait_timeout`]) `make` runs on a thread of its own,
    /// as compute pipeline builds do, and a build that outlasts the limit
    /// goes on and caches its pipeline.
    pub(crate) fn render_pipeline(
        &self,
        wgsl: &str,
        make: impl FnOnce() -> Result<(wgpu::RenderPipeline, wgpu::BindGroupLayout), String>
            + Send
            + 'static,
    ) -> Result<(wgpu::RenderPipeline, wgpu::BindGroupLayout, bool), BuildError> {
        {
            let mut cache = lock(&self.render_pipelines);
            if let Some(i) = cache.iter().position(|(k, _, _)| k == wgsl) {
                let hit = cache.remove(i);
                let out = (hit.1.clone(), hit.2.clone(), true);
                cache.push(hit);
                return Ok(out);
            }
        }
        let cache = Arc::clone(&self.render_pipelines);
        let lost = Arc::clone(&self.lost);
        let key = wgsl.to_string();
        let build = move || -> Result<(wgpu::RenderPipeline, wgpu::BindGroupLayout), String> {
            let (p, l) = make()?;
            let mut cache = lock(&cache);
            // A context destroyed meanwhile keeps nothing (checked under
            // the cache's lock, which `destroy` takes after marking it).
            if lock(&lost).is_some() {
                return Ok((p, l));
            }
            // Another thread may have built the same one meanwhile: replace it.
            cache.retain(|(k, _, _)| *k != key);
            if cache.len() >= RENDER_PIPELINE_CACHE_CAPACITY {
                cache.remove(0);
            }
            cache.push((key, p.clone(), l.clone()));
            Ok((p, l))
        };
        let built = self.run_build(&self.render_building, wgsl.to_string(), build)?;
        let (p, l) = built.map_err(BuildError::Shader)?;
        Ok((p, l, false))
    }

    /// For tests: every pipeline build made on a thread of its own (under
    /// a wait limit) first pauses for `d`, so that a test can see the call
    /// return while its build is still under way. Not for applications.
    #[doc(hidden)]
    pub fn __delay_builds(&self, d: std::time::Duration) {
        let ns = u64::try_from(d.as_nanos()).unwrap_or(u64::MAX);
        self.build_delay
            .store(ns, std::sync::atomic::Ordering::Relaxed);
    }

    fn build_delay(&self) -> std::time::Duration {
        std::time::Duration::from_nanos(self.build_delay.load(std::sync::atomic::Ordering::Relaxed))
    }

    /// How many scene render pipelines the cache holds now (at most
    /// [`RENDER_PIPELINE_CACHE_CAPACITY`]).
    pub fn cached_render_pipelines(&self) -> usize {
        lock(&self.render_pipelines).len()
    }

    /// [`GpuError::TooManyBindings`] unless one shader stage of this device
    /// holds `needed` storage buffers (`what` names the shader).
    pub(crate) fn check_storage_buffers(&self, what: &str, needed: usize) -> Result<(), GpuError> {
        let max = self.limits.max_storage_buffers_per_shader_stage;
        if needed > max as usize {
            return Err(GpuError::TooManyBindings {
                kernel: what.to_string(),
                storage_buffers: needed as u32,
                max,
            });
        }
        Ok(())
    }

    /// Drops the render pipeline of `wgsl` from the cache (it raised an
    /// error: the next frame builds it again).
    pub(crate) fn forget_render_pipeline(&self, wgsl: &str) {
        lock(&self.render_pipelines).retain(|(k, _, _)| k != wgsl);
    }

    /// How many pipelines the cache holds now (at most
    /// [`PIPELINE_CACHE_CAPACITY`]).
    pub fn cached_pipelines(&self) -> usize {
        lock(&self.pipelines).entries.len()
    }
}

impl GpuContext {
    /// Proves a struct's GPU layout on the device: writes four values through
    /// their GPU twins into a uniform buffer (`array<T, 4>`) and into a storage
    /// buffer (`array<T>`), lets a compute shader copy every field of every
    /// element to a flat buffer, and returns the words read from the uniform
    /// copy and from the storage copy. Each must equal the values' own
    /// [`GpuValue::write_words`] lanes.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::{glam::Vec3, gpu::GpuContext, light::PointLight, ogre, GpuValue};
    /// let ctx = GpuContext::new()?;
    /// let p = PointLight::new(Vec3::ONE, 0.1, Vec3::new(1.0, 2.0, 3.0), 1.0, ogre::RANGE_50.attenuation).unwrap();
    /// let lights = [p; 4];
    /// let (uniform, storage) = ctx.round_trip(&lights)?;
    /// let mut expected = Vec::new();
    /// for l in &lights { l.write_words(&mut expected); }
    /// assert_eq!(uniform, expected);
    /// assert_eq!(storage, expected);
    /// # Ok::<(), lighting_core::gpu::GpuError>(())
    /// ```
    pub fn round_trip<T: crate::GpuStruct + GpuValue>(
        &self,
        values: &[T; 4],
    ) -> Result<(Vec<u32>, Vec<u32>), GpuError> {
        self.check_lost()?;
        let name = format!("round trip of {}", T::WGSL_NAME);
        let pipeline = self.pipeline(
            &name,
            &ShaderText::new(T::ROUND_TRIP_SHADER),
            T::ROUND_TRIP_ENTRY,
            &self.layouts.round_trip,
        )?;
        let uniform_bytes = crate::buffers::uniform_array_bytes(values, 4)
            .map_err(|e| GpuError::Readback(format!("{name}: {e}")))?;
        let bytes = crate::buffers::storage_array_bytes(values);
        let device = &self.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let uniform = super::upload(
            device,
            &self.queue,
            "round trip uniform",
            &uniform_bytes,
            wgpu::BufferUsages::UNIFORM,
        );
        let storage = super::upload(
            device,
            &self.queue,
            "round trip storage",
            &bytes,
            wgpu::BufferUsages::STORAGE,
        );
        let words = 8 * T::WORDS;
        let out_bytes = (words.max(1) * 4) as u64;
        let dst = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("round trip out"),
            size: out_bytes,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let layout = &self.layouts.round_trip_group;
        let bind = buffers_bind_group(device, layout, "round trip", &[&uniform, &storage, &dst]);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("round trip"),
        });
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("round trip"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups(1, 1, 1);
        }
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("round trip readback"),
            size: out_bytes,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let out = self.read_back(&name, encoder, &dst, &readback, out_bytes, scope)?;
        let half = 4 * T::WORDS;
        match (out.get(..half), out.get(half..words)) {
            (Some(u), Some(s)) => Ok((u.to_vec(), s.to_vec())),
            _ => Err(GpuError::ShapeMismatch {
                kernel: name,
                expected: words,
                got: out.len(),
            }),
        }
    }

    /// Copies `bytes` of `src` into `readback`, submits `encoder` and reads
    /// the copy back (see [`GpuContext::submit_read`] and
    /// [`GpuContext::read_mapped`]).
    fn read_back(
        &self,
        name: &str,
        mut encoder: wgpu::CommandEncoder,
        src: &wgpu::Buffer,
        readback: &wgpu::Buffer,
        bytes: u64,
        scope: wgpu::ErrorScopeGuard,
    ) -> Result<Vec<u32>, GpuError> {
        encoder.copy_buffer_to_buffer(src, 0, readback, 0, bytes);
        let mapping = self.submit_read(name, encoder, readback, bytes, scope)?;
        self.read_mapped(mapping, readback, bytes)
    }

    /// Submits `encoder` (which copies results into `readback`), turns an
    /// error of `scope` into [`GpuError::Shader`], and asks for the first
    /// `bytes` of `readback` to be mapped once the submission is done.
    pub(super) fn submit_read(
        &self,
        name: &str,
        encoder: wgpu::CommandEncoder,
        readback: &wgpu::Buffer,
        bytes: u64,
        scope: wgpu::ErrorScopeGuard,
    ) -> Result<Mapping, GpuError> {
        let index = self.queue.submit([encoder.finish()]);
        if let Some(e) = pollster::block_on(scope.pop()) {
            self.lost_after_error()?;
            return Err(GpuError::Shader {
                kernel: name.to_string(),
                message: e.to_string(),
            });
        }
        let (tx, mapped) = std::sync::mpsc::channel();
        readback
            .slice(..bytes)
            .map_async(wgpu::MapMode::Read, move |r| {
                let _ = tx.send(r);
            });
        Ok(Mapping { index, mapped })
    }

    /// Waits for a [`GpuContext::submit_read`] (under the context's wait
    /// limit) and returns the first `bytes` of `readback` as words,
    /// unmapped again.
    pub(super) fn read_mapped(
        &self,
        mapping: Mapping,
        readback: &wgpu::Buffer,
        bytes: u64,
    ) -> Result<Vec<u32>, GpuError> {
        super::timing::wait(&self.device, mapping.index, self.wait_timeout)?;
        self.check_lost()?;
        mapping
            .mapped
            .recv()
            .map_err(|e| GpuError::Readback(e.to_string()))?
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        let words = {
            let view = readback
                .get_mapped_range(..bytes)
                .map_err(|e| GpuError::Readback(e.to_string()))?;
            bytemuck::cast_slice::<u8, u32>(&view).to_vec()
        };
        readback.unmap();
        Ok(words)
    }
}

/// A submitted read-back copy: its submission, and the signal that its
/// buffer was mapped.
pub(super) struct Mapping {
    index: wgpu::SubmissionIndex,
    mapped: std::sync::mpsc::Receiver<Result<(), wgpu::BufferAsyncError>>,
}

/// Builds the compute pipeline of `(shader, entry)` on `device` (its shader
/// module from `cache` where the same text was built before) and caches it;
/// a validation error comes back as [`GpuError::Shader`] and is not cached.
fn build_pipeline(
    device: &wgpu::Device,
    cache: &Mutex<PipelineCache>,
    name: &str,
    shader: &ShaderText,
    entry: &'static str,
    layout: &wgpu::PipelineLayout,
) -> Result<wgpu::ComputePipeline, GpuError> {
    // Error scopes are the thread's own: this one catches this build's.
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    // The module is parsed and validated outside the cache's lock: other
    // calls' lookups do not wait for it.
    let kept = lock(cache).module(shader);
    let module = match kept {
        Some(m) => m,
        None => {
            let m = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(name),
                source: wgpu::ShaderSource::Wgsl((*shader.text).into()),
            });
            lock(cache).keep_module(shader, m.clone());
            m
        }
    };
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(name),
        layout: Some(layout),
        module: &module,
        entry_point: Some(entry),
        compilation_options: Default::default(),
        cache: None,
    });
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(GpuError::Shader {
            kernel: name.to_string(),
            message: e.to_string(),
        });
    }
    // Only a shader the device accepted: a test's deliberately invalid
    // WGSL is no text a second compiler must accept.
    crate::corpus::record("compute", &shader.text);
    lock(cache).insert(shader, entry, pipeline.clone());
    Ok(pipeline)
}

/// For tests: a context, or `None` after saying loudly why there is none:
/// only where no adapter exists (`GpuError::NoAdapter`), and not even then
/// with `LIGHTING_REQUIRE_GPU=1`. Any other failure (options refused, a
/// device request that fails) is the test's error: never a skip.
///
/// ```
/// if let Some(ctx) = lighting_core::gpu::test_context().unwrap() {
///     println!("testing on {}", ctx.adapter_name());
/// }
/// ```
pub fn test_context() -> Result<Option<GpuContext>, GpuError> {
    test_context_with(GpuOptions::default())
}

/// [`test_context`] with lowered limits (see [`GpuOptions`]).
pub fn test_context_with(options: GpuOptions) -> Result<Option<GpuContext>, GpuError> {
    match GpuContext::with_options(options) {
        Ok(ctx) => Ok(Some(ctx)),
        Err(e @ GpuError::NoAdapter { .. }) => {
            if std::env::var("LIGHTING_REQUIRE_GPU")
                .map(|v| v == "1")
                .unwrap_or(false)
            {
                Err(e)
            } else {
                eprintln!(
                    "\n*** GPU TEST SKIPPED: {e}\n*** (set LIGHTING_REQUIRE_GPU=1 to make this an error)\n"
                );
                Ok(None)
            }
        }
        Err(e) => Err(e),
    }
}

/// A bind group of whole buffers, binding `i` the `i`-th.
pub(crate) fn buffers_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    label: &str,
    buffers: &[&wgpu::Buffer],
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry> = buffers
        .iter()
        .enumerate()
        .map(|(i, b)| wgpu::BindGroupEntry {
            binding: i as u32,
            resource: b.as_entire_binding(),
        })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &entries,
    })
}

/// Whether `adapter` renders into `Rgba32Float` textures.
fn renders_float(adapter: &wgpu::Adapter) -> bool {
    adapter
        .get_texture_format_features(wgpu::TextureFormat::Rgba32Float)
        .allowed_usages
        .contains(wgpu::TextureUsages::RENDER_ATTACHMENT)
}
