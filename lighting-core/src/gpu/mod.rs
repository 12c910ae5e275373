//! Evaluating light-model functions on a real GPU through wgpu.
//!
//! [`GpuContext::new`] opens a headless device on whatever adapter exists
//! (the standard wgpu variables `WGPU_BACKEND`, `WGPU_ADAPTER_NAME` and
//! `WGPU_POWER_PREF` choose one). On machines without a GPU that is Mesa's
//! software Vulkan driver, lavapipe (`llvmpipe`): a real Vulkan
//! implementation, not a mock. [`GpuContext::eval`] runs a kernel descriptor
//! (emitted by `#[light_model]` for every function) over a batch of argument
//! tuples: arguments go through a storage buffer, never constants, so naga
//! cannot fold them on the CPU.
#[cfg(feature = "backends")]
pub mod backends;
pub mod buffers;
mod build;
mod context;
mod error;
mod eval;
pub mod layouts;
pub mod pool;
pub mod slices;
#[cfg(feature = "backends")]
mod text_layouts;
mod timing;
pub(crate) mod value;

pub(crate) use context::buffers_bind_group;
pub use context::*;
pub use error::GpuError;
pub use eval::EVAL_CHUNK_BYTES;
pub(crate) use timing::{submit_timed, wait, Timestamps};
pub use timing::{timestamp_ms, GpuTiming};

/// A buffer that holds `contents` (padded to WebGPU's 4-byte copy
/// alignment, at least 4 bytes), written through the queue. Not made mapped:
/// on a device the app destroyed the buffer is invalid, and a mapped
/// creation (`create_buffer_init`) panics on reading its range where this
/// reports the error to the caller's error scope.
pub(crate) fn upload(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    label: &str,
    contents: &[u8],
    usage: wgpu::BufferUsages,
) -> wgpu::Buffer {
    let align = wgpu::COPY_BUFFER_ALIGNMENT;
    let size = (contents.len() as u64).div_ceil(align).max(1) * align;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    if contents.len() as u64 == size {
        queue.write_buffer(&buffer, 0, contents);
    } else if !contents.is_empty() {
        let mut padded = contents.to_vec();
        padded.resize(size as usize, 0);
        queue.write_buffer(&buffer, 0, &padded);
    }
    buffer
}

/// Runs a future to completion on this thread: wgpu's adapter and device
/// requests and buffer maps, so an app that opens its own device needs no
/// executor crate of its own (the one lighting-core blocks with).
///
/// ```
/// use lighting_core::{gpu::block_on, wgpu};
/// let instance = wgpu::Instance::default();
/// // `None` where the machine has no adapter.
/// let adapter = block_on(instance.request_adapter(&Default::default())).ok();
/// # let _ = adapter;
/// ```
pub fn block_on<F: std::future::Future>(f: F) -> F::Output {
    pollster::block_on(f)
}
