//! How a context times a dispatch or a render pass: timestamp queries
//! where the device has them, wall time otherwise.

use super::{GpuContext, GpuError};

/// Waits for submission `index` to finish, at most `timeout` (`None`: as
/// long as it takes; see [`GpuContext::set_wait_timeout`]).
pub(crate) fn wait(
    device: &wgpu::Device,
    index: wgpu::SubmissionIndex,
    timeout: Option<std::time::Duration>,
) -> Result<(), GpuError> {
    match device.poll(wgpu::PollType::Wait {
        submission_index: Some(index),
        timeout,
    }) {
        Ok(_) => Ok(()),
        Err(wgpu::PollError::Timeout) => Err(GpuError::Timeout {
            waited: timeout.unwrap_or_default(),
        }),
        // A submission that did not go through: the device is gone (an app
        // that destroyed the device it lent, or a loss nothing reported).
        Err(e @ wgpu::PollError::WrongSubmissionIndex(..)) => Err(GpuError::DeviceLost(format!(
            "the device refused the submission, as a destroyed or lost device does ({e})"
        ))),
    }
}

/// Submits `encoder` (resolving `stamps` into it first) and waits for it:
/// the pass's milliseconds by its timestamps where there are any, else the
/// submission's wall time.
pub(crate) fn submit_timed(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    mut encoder: wgpu::CommandEncoder,
    stamps: Option<&Timestamps>,
    timeout: Option<std::time::Duration>,
) -> Result<f64, GpuError> {
    if let Some(t) = stamps {
        t.resolve(&mut encoder);
    }
    let start = std::time::Instant::now();
    let index = queue.submit([encoder.finish()]);
    wait(device, index.clone(), timeout)?;
    let wall = start.elapsed().as_secs_f64() * 1e3;
    match stamps {
        Some(t) => t.ms(device, index, wall, timeout),
        None => Ok(wall),
    }
}

/// How a context times a dispatch ([`GpuContext::timing`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GpuTiming {
    /// Timestamp queries written at the start and end of the compute pass;
    /// `period_ns` is the length of one tick.
    Timestamps { period_ns: f32 },
    /// Wall time from submission to completion (the device has no
    /// `TIMESTAMP_QUERY`): it includes the submission's own overhead, which
    /// differential timing subtracts.
    WallClock,
}

impl GpuTiming {
    /// The method in words, for reports.
    pub fn describe(&self) -> &'static str {
        match self {
            GpuTiming::Timestamps { .. } => {
                "timestamp queries at the start and end of the compute pass"
            }
            GpuTiming::WallClock => {
                "wall time from submission to completion (the device has no timestamp queries: \
                 costs below the wall clock's resolution measure 0; open the device with \
                 `required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY`, as \
                 GpuContext::new does, to time the compute pass itself)"
            }
        }
    }
}

/// Milliseconds between two raw timestamps of `period_ns` nanoseconds a
/// tick; a counter that went backwards (a reset between the two) is `None`.
///
/// ```
/// use lighting_core::gpu::timestamp_ms;
/// assert_eq!(timestamp_ms(1_000_000, 3_000_000, 1.0), Some(2.0));
/// assert_eq!(timestamp_ms(0, 1_000, 0.5), Some(0.0005));
/// assert_eq!(timestamp_ms(5, 4, 1.0), None);
/// ```
pub fn timestamp_ms(start: u64, end: u64, period_ns: f32) -> Option<f64> {
    (end >= start).then(|| (end - start) as f64 * period_ns as f64 / 1e6)
}

/// The two timestamps of a timed pass (a benchmark's compute pass, a scene's
/// render pass): the query set, the buffer it resolves into, the buffer read
/// back, and the length of a tick.
pub(crate) struct Timestamps {
    period_ns: f32,
    set: wgpu::QuerySet,
    resolved: wgpu::Buffer,
    readback: wgpu::Buffer,
}

impl Timestamps {
    /// Timestamps for a pass on `ctx`'s device, where it has them
    /// ([`GpuContext::timing`]).
    pub(crate) fn of(ctx: &GpuContext) -> Option<Timestamps> {
        match ctx.timing() {
            GpuTiming::Timestamps { period_ns } => Some(Timestamps::new(ctx.device(), period_ns)),
            GpuTiming::WallClock => None,
        }
    }

    fn new(device: &wgpu::Device, period_ns: f32) -> Timestamps {
        let buffer = |label, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        Timestamps {
            period_ns,
            set: device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("benchmark timestamps"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            }),
            resolved: buffer(
                "benchmark timestamps, resolved",
                wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            ),
            readback: buffer(
                "benchmark timestamps, read back",
                wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            ),
        }
    }

    pub(crate) fn writes(&self) -> wgpu::ComputePassTimestampWrites<'_> {
        wgpu::ComputePassTimestampWrites {
            query_set: &self.set,
            beginning_of_pass_write_index: Some(0),
            end_of_pass_write_index: Some(1),
        }
    }

    pub(crate) fn render_writes(&self) -> wgpu::RenderPassTimestampWrites<'_> {
        wgpu::RenderPassTimestampWrites {
            query_set: &self.set,
            beginning_of_pass_write_index: Some(0),
            end_of_pass_write_index: Some(1),
        }
    }

    pub(crate) fn resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.resolve_query_set(&self.set, 0..2, &self.resolved, 0);
        encoder.copy_buffer_to_buffer(&self.resolved, 0, &self.readback, 0, 16);
    }

    /// The pass's milliseconds, after the submission that resolved the
    /// stamps completed; `wall`, the submission's wall time, if the counter
    /// was reset between the two stamps (it only adds time).
    pub(crate) fn ms(
        &self,
        device: &wgpu::Device,
        index: wgpu::SubmissionIndex,
        wall: f64,
        timeout: Option<std::time::Duration>,
    ) -> Result<f64, GpuError> {
        let (a, b) = self.read(device, index, timeout)?;
        Ok(timestamp_ms(a, b, self.period_ns).unwrap_or(wall))
    }

    /// The two raw timestamps, after submission `index`, which resolved
    /// them, completed (the mapping's wait under the same limit).
    fn read(
        &self,
        device: &wgpu::Device,
        index: wgpu::SubmissionIndex,
        timeout: Option<std::time::Duration>,
    ) -> Result<(u64, u64), GpuError> {
        let (tx, rx) = std::sync::mpsc::channel();
        self.readback
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                let _ = tx.send(r);
            });
        wait(device, index, timeout)?;
        rx.recv()
            .map_err(|e| GpuError::Readback(e.to_string()))?
            .map_err(|e| GpuError::Readback(e.to_string()))?;
        let stamps = {
            let view = self
                .readback
                .get_mapped_range(..)
                .map_err(|e| GpuError::Readback(e.to_string()))?;
            let words: &[u64] = bytemuck::cast_slice(&view);
            (words[0], words[1])
        };
        self.readback.unmap();
        Ok(stamps)
    }
}
