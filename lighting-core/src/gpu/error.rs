//! What went wrong on the GPU side, as a typed error.

/// What went wrong on the GPU side. Never a panic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GpuError {
    /// No adapter matched; lists the adapters that exist.
    NoAdapter {
        wanted: Option<String>,
        available: Vec<String>,
    },
    /// The adapter refused to open a device.
    RequestDevice(String),
    /// wgpu rejected a kernel's shader or pipeline.
    Shader { kernel: String, message: String },
    /// The device's back end would lay a buffer of the shader out
    /// differently from the WGSL (wgpu's GL back end: a matrix of two rows
    /// in a uniform buffer, whose columns GLSL's `std140` puts 16 bytes
    /// apart): refused, never misread.
    Layout(crate::layouts::LayoutError),
    /// One argument tuple or one result is larger than a storage binding.
    BatchTooLarge {
        kernel: String,
        words_per_item: usize,
        max_words: u64,
    },
    /// More argument tuples than one call takes: `max` (a `u32` count for
    /// an evaluation, which is split into dispatches; one dispatch's worth
    /// for a benchmark).
    TooManyItems {
        kernel: String,
        items: usize,
        max: usize,
    },
    /// A call that needs at least one argument tuple got none (a benchmark,
    /// or a report's domain).
    NoItems { kernel: String },
    /// The device was lost.
    DeviceLost(String),
    /// Submitting, waiting or reading back failed.
    Readback(String),
    /// The GPU did not finish a call's work, or the device a pipeline's
    /// build (a kernel's or a scene's), within the context's wait limit
    /// ([`GpuContext::set_wait_timeout`](super::GpuContext::set_wait_timeout));
    /// the work may still be running.
    Timeout { waited: std::time::Duration },
    /// [`GpuContext::run_words`](super::GpuContext::run_words) was given a different number of input
    /// words than `items * words_in`.
    InputMismatch {
        kernel: String,
        expected: usize,
        got: usize,
    },
    /// [`GpuOptions`](super::GpuOptions) that no kernel could run under.
    InvalidOptions(String),
    /// A device passed to [`GpuContext::from_wgpu`](super::GpuContext::from_wgpu) lacks a limit or
    /// capability the kernels need.
    Unsuitable { limit: String, have: u64, need: u64 },
    /// The CPU function panicked (for example on integer overflow in a
    /// debug build) while a parity check evaluated it.
    CpuPanicked {
        kernel: String,
        input: String,
        message: String,
    },
    /// A slice given to a [`crate::SliceKernel`] is empty: WebGPU binds
    /// no empty buffer, and a runtime-sized array holds at least one
    /// element.
    EmptySlice { kernel: String, binding: u32 },
    /// A kernel or render needs more storage buffers in one shader stage
    /// than the device offers (its own buffers plus one per slice).
    TooManyBindings {
        kernel: String,
        storage_buffers: u32,
        max: u32,
    },
    /// A slice is larger than a storage binding holds on this device.
    SliceTooLarge {
        kernel: String,
        binding: u32,
        bytes: u64,
        max_bytes: u64,
    },
    /// A kernel returned a different number of words than it declares.
    ShapeMismatch {
        kernel: String,
        expected: usize,
        got: usize,
    },
    /// A check needs the f64 and error-bound twins of a kernel whose model
    /// was compiled without them (lighting-core's `twins` feature off).
    NoTwins { kernel: String },
}

impl std::fmt::Display for GpuError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GpuError::NoAdapter { wanted, available } => {
                match wanted {
                    Some(w) => write!(f, "no GPU adapter named like `{w}`")?,
                    None => write!(f, "no GPU adapter found")?,
                }
                if available.is_empty() {
                    write!(
                        f,
                        "; no adapter exists at all (install a Vulkan driver, e.g. Mesa's \
                         `mesa-vulkan-drivers` for the software rasteriser lavapipe)"
                    )
                } else {
                    write!(f, "; available: {}", available.join(", "))
                }
            }
            GpuError::RequestDevice(m) => write!(f, "the adapter could not open a device: {m}"),
            GpuError::Timeout { waited } => write!(
                f,
                "the GPU did not finish within {waited:?} (the context's wait limit, \
                 GpuContext::set_wait_timeout): its work or a pipeline's build may still be \
                 running, and later calls on the context wait behind it"
            ),
            GpuError::Shader { kernel, message } => {
                write!(
                    f,
                    "the GPU rejected the shader of kernel `{kernel}`: {message}"
                )
            }
            GpuError::BatchTooLarge {
                kernel,
                words_per_item,
                max_words,
            } => write!(
                f,
                "kernel `{kernel}` needs {words_per_item} words per item, more than a storage \
                 binding holds on this device ({max_words} words)"
            ),
            GpuError::TooManyItems { kernel, items, max } => write!(
                f,
                "kernel `{kernel}` got {items} argument tuples; at most {max} fit in one call"
            ),
            GpuError::NoItems { kernel } => write!(
                f,
                "`{kernel}` got no argument tuples; it needs at least one"
            ),
            GpuError::TooManyBindings {
                kernel,
                storage_buffers,
                max,
            } => write!(
                f,
                "`{kernel}` needs {storage_buffers} storage buffers in one shader stage (one per \
                 slice beside its own); this device offers {max} \
                 (max_storage_buffers_per_shader_stage)"
            ),
            GpuError::DeviceLost(m) => write!(f, "the GPU device was lost: {m}"),
            GpuError::InvalidOptions(m) => write!(f, "invalid GPU options: {m}"),
            GpuError::Unsuitable { limit, have, need } => write!(
                f,
                "the device cannot run light-model kernels: {limit} is {have}, they need {need}"
            ),
            GpuError::CpuPanicked {
                kernel,
                input,
                message,
            } => write!(
                f,
                "the CPU function of `{kernel}` panicked at input {input}: {message}"
            ),
            GpuError::Readback(m) => write!(f, "reading results back from the GPU failed: {m}"),
            GpuError::Layout(e) => write!(f, "{e}"),
            GpuError::NoTwins { kernel } => write!(
                f,
                "kernel `{kernel}` has no f64 and error-bound twins: its model was compiled \
                 without lighting-core's `twins` feature; turn it on where the check runs \
                 (`lighting-core = {{ features = [\"twins\"] }}` in `[dev-dependencies]`)"
            ),
            GpuError::EmptySlice { kernel, binding } => write!(
                f,
                "kernel `{kernel}` was given an empty slice for binding {binding} of group {}: \
                 a storage binding holds at least one element (WebGPU binds no empty buffer); \
                 handle the empty case on the CPU",
                crate::slices::BINDING_GROUP
            ),
            GpuError::SliceTooLarge {
                kernel,
                binding,
                bytes,
                max_bytes,
            } => write!(
                f,
                "kernel `{kernel}` was given {bytes} bytes for binding {binding} of group {}, more \
                 than a storage binding holds on this device ({max_bytes} bytes)",
                crate::slices::BINDING_GROUP
            ),
            GpuError::InputMismatch {
                kernel,
                expected,
                got,
            } => write!(
                f,
                "kernel `{kernel}` was given {got} input words, expected {expected} \
                 (items times words per item)"
            ),
            GpuError::ShapeMismatch {
                kernel,
                expected,
                got,
            } => write!(
                f,
                "kernel `{kernel}` returned {got} words, expected {expected}"
            ),
        }
    }
}

impl std::error::Error for GpuError {}
