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
pub mod pool;
pub mod slices;
mod timing;
pub(crate) mod value;

pub(crate) use context::buffers_bind_group;
pub use context::*;
pub use error::GpuError;
pub use eval::EVAL_CHUNK_BYTES;
pub(crate) use timing::{submit_timed, wait, Timestamps};
pub use timing::{timestamp_ms, GpuTiming};
