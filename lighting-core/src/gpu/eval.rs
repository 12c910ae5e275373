//! Running kernels: `eval` and `run_words` over batches split into chunks
//! that fit the device's limits, the storage bindings of slice parameters,
//! the dispatch buffers kept between calls (see [`super::pool`]) and kernel
//! benchmark timing.

use crate::value::{GpuArgs, GpuValue};

use super::context::{buffers_bind_group, lock, Mapping, ShaderText, WORKGROUP_SIZE};
use super::pool::DispatchBuffers;
use super::{GpuContext, GpuError, KernelRef, Timestamps};

/// The most bytes of argument words, or of result words, that one dispatch
/// of [`GpuContext::eval`] carries: a larger batch goes in several
/// dispatches (fewer where the device's storage binding limit is smaller).
/// Each chunk's arguments are packed just before their upload, and each
/// chunk is submitted before the one before it is read, so the CPU packs
/// and reads while the GPU computes. On lavapipe `spot_light_stable` over
/// 1e6 inputs (80 MB of arguments) took 420 ms in one dispatch and 215-250
/// ms in chunks of 1 to 32 MiB (docs/benchmarks.md, "`eval` against a minimal host").
pub const EVAL_CHUNK_BYTES: u64 = 16 << 20;

/// A kernel's storage bindings (group [`crate::slices::BINDING_GROUP`]):
/// the pipeline layout that declares them and the bind group of the
/// buffers that hold them.
struct StorageGroup {
    layout: wgpu::PipelineLayout,
    group: wgpu::BindGroup,
}

/// A chunk submitted and not yet read: its buffers, its submission, the
/// signal of its read-back copy's mapping, and how many result words it
/// has.
struct Sent {
    set: DispatchBuffers,
    mapping: Mapping,
    out_bytes: u64,
    words: usize,
}

impl GpuContext {
    /// How many sets of dispatch buffers the context keeps for its next
    /// calls, and the bytes they hold: at most
    /// [`BUFFER_POOL_SETS`](super::pool::BUFFER_POOL_SETS) sets and
    /// [`BUFFER_POOL_BYTES`](super::pool::BUFFER_POOL_BYTES) bytes. A call
    /// takes the smallest kept set its arguments and results fit (sizes are
    /// rounded up to powers of two) and gives it back when its results are
    /// read; a call that fails drops its set.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::{gpu::GpuContext, light};
    /// let ctx = GpuContext::new()?;
    /// ctx.eval(light::kernels::attenuation, &[(2.0, 1.0, 0.09, 0.032); 100])?;
    /// assert_eq!(ctx.kept_buffers().0, 1);
    /// ctx.release_buffers();
    /// assert_eq!(ctx.kept_buffers(), (0, 0));
    /// # Ok::<(), lighting_core::gpu::GpuError>(())
    /// ```
    pub fn kept_buffers(&self) -> (usize, u64) {
        let pool = lock(&self.buffers);
        (pool.len(), pool.bytes())
    }

    /// Drops the dispatch buffers the context keeps between calls (see
    /// [`GpuContext::kept_buffers`]); the next call makes new ones.
    pub fn release_buffers(&self) {
        lock(&self.buffers).clear();
    }

    /// Evaluates `kernel` once per argument tuple, on the GPU: the arguments
    /// go to a storage buffer (structs as their GPU twins), the kernel's
    /// compute shader calls the function once per tuple, the results come
    /// back in order. Batches larger than one dispatch (at most
    /// [`EVAL_CHUNK_BYTES`] of arguments or results, or what the device's
    /// limits allow) are split, the chunks overlapped.
    ///
    /// ```
    /// # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
    /// use lighting_core::{gpu::GpuContext, light};
    /// let ctx = GpuContext::new()?;
    /// let d: Vec<(f32, f32, f32, f32)> = (0..8).map(|i| (i as f32, 1.0, 0.09, 0.032)).collect();
    /// let gpu = ctx.eval(light::kernels::attenuation, &d)?;
    /// assert_eq!(gpu.len(), 8);
    /// assert_eq!(gpu[0], 1.0);
    /// # Ok::<(), lighting_core::gpu::GpuError>(())
    /// ```
    pub fn eval<K: KernelRef>(&self, kernel: K, args: &[K::Args]) -> Result<Vec<K::Out>, GpuError> {
        let k = kernel.info();
        let name = format!("{}::{}", k.module, k.name);
        // A hand-built descriptor may declare other widths than its types.
        let (wi, wo) = (<K::Args as GpuArgs>::WORDS, <K::Out as GpuValue>::WORDS);
        if k.words_in != wi || k.words_out != wo {
            return Err(GpuError::ShapeMismatch {
                kernel: name,
                expected: wi + wo,
                got: k.words_in + k.words_out,
            });
        }
        let storage = kernel.storage();
        // Each chunk's arguments are packed just before their upload, into
        // one buffer of words reused from chunk to chunk.
        let pack = |items: std::ops::Range<usize>, words: &mut Vec<u32>| {
            for a in &args[items] {
                a.write_words(words);
            }
        };
        let out = self.run_source(
            &name,
            &ShaderText::new(&k.shader()),
            k.entry,
            &pack,
            args.len(),
            (k.words_in, k.words_out),
            &storage,
            kernel.storage_cache(),
        )?;
        Ok(out
            .chunks_exact(k.words_out.max(1))
            .map(K::Out::read_words)
            .collect())
    }

    /// Runs a kernel shader over `items` items of `words_in` input words each
    /// and returns `items * words_out` words. Splits the batch into chunks
    /// that fit the device's dispatch and binding limits. `entry` names the
    /// shader's `@compute` entry point; its bindings are those of
    /// [`crate::Kernel::kernel_wgsl`].
    #[allow(clippy::too_many_arguments)]
    pub fn run_words(
        &self,
        name: &str,
        shader: &'static str,
        entry: &'static str,
        input: &[u32],
        items: usize,
        words_in: usize,
        words_out: usize,
    ) -> Result<Vec<u32>, GpuError> {
        // The batch's own checks first, as `eval` makes them (an empty
        // batch is no work, whatever its input).
        if self.chunk_of(name, items, words_in, words_out)?.is_none() {
            return Ok(Vec::new());
        }
        let expected = items
            .checked_mul(words_in)
            .ok_or_else(|| GpuError::TooManyItems {
                kernel: name.to_string(),
                items,
                max: usize::MAX / words_in.max(1),
            })?;
        if input.len() != expected {
            return Err(GpuError::InputMismatch {
                kernel: name.to_string(),
                expected,
                got: input.len(),
            });
        }
        let pack = |items: std::ops::Range<usize>, words: &mut Vec<u32>| {
            words.extend_from_slice(&input[items.start * words_in..items.end * words_in]);
        };
        self.run_source(
            name,
            &ShaderText::new(shader),
            entry,
            &pack,
            items,
            (words_in, words_out),
            &[],
            None,
        )
    }

    /// The layout and bind group of a kernel's storage bindings (none for
    /// a kernel without slices), each slice checked: not empty, not larger
    /// than a binding.
    fn storage_group(
        &self,
        name: &str,
        storage: &[(u32, usize, &[u32])],
        cache: Option<&crate::slices::StorageCache>,
    ) -> Result<Option<StorageGroup>, GpuError> {
        if storage.is_empty() {
            return Ok(None);
        }
        for &(binding, n, words) in storage {
            if n == 0 || words.is_empty() {
                return Err(GpuError::EmptySlice {
                    kernel: name.to_string(),
                    binding,
                });
            }
            let bytes = words.len() as u64 * 4;
            if bytes > self.limits.max_storage_buffer_binding_size {
                return Err(GpuError::SliceTooLarge {
                    kernel: name.to_string(),
                    binding,
                    bytes,
                    max_bytes: self.limits.max_storage_buffer_binding_size,
                });
            }
        }
        // The kernel's input and output buffers, then one per slice.
        self.check_storage_buffers(name, 2 + storage.len())?;
        let key: Vec<u32> = storage.iter().map(|s| s.0).collect();
        // Errors of the layouts and the bind group come back typed (an
        // app's device would otherwise hand them to its uncaptured-error
        // handler, wgpu's default panics), and a layout that failed is not
        // cached.
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let (group_layout, layout) = {
            let cache = lock(&self.slice_layouts);
            match cache.iter().find(|(k, _, _)| *k == key) {
                Some((_, g, l)) => (g.clone(), l.clone()),
                None => {
                    let entries: Vec<wgpu::BindGroupLayoutEntry> = key
                        .iter()
                        .map(|&b| {
                            crate::buffers::buffer_entry(
                                b,
                                wgpu::ShaderStages::COMPUTE,
                                wgpu::BufferBindingType::Storage { read_only: true },
                                0,
                            )
                        })
                        .collect();
                    let g =
                        self.device
                            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                                label: Some("storage bindings of slice parameters"),
                                entries: &entries,
                            });
                    let l = self
                        .device
                        .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                            label: Some("kernel with slices"),
                            bind_group_layouts: &[Some(&self.layouts.kernel_group), Some(&g)],
                            immediate_size: 0,
                        });
                    (g, l)
                }
            }
        };
        // The slices' buffers: kept from this context's last evaluation of
        // the same slices, or uploaded now (and kept if that succeeds).
        let shape = super::slices::storage_shape(storage);
        let kept = cache.and_then(|c| c.get(self.id, &shape));
        let fresh = kept.is_none();
        let group = kept.unwrap_or_else(|| {
            super::slices::bind_group(
                &self.device,
                &self.queue,
                &group_layout,
                storage.iter().map(|(b, _, w)| (*b, *w)),
            )
        });
        if let Some(e) = pollster::block_on(scope.pop()) {
            self.lost_after_error()?;
            return Err(GpuError::Shader {
                kernel: name.to_string(),
                message: e.to_string(),
            });
        }
        if let (true, Some(c)) = (fresh, cache) {
            c.keep(self.id, shape, group.clone());
        }
        let mut cache = lock(&self.slice_layouts);
        if !cache.iter().any(|(k, _, _)| *k == key) {
            cache.push((key, group_layout, layout.clone()));
        }
        Ok(Some(StorageGroup { layout, group }))
    }

    /// How many items one dispatch of a batch of `items` takes, checked
    /// against the device (lost, too many items, an item wider than a
    /// binding); `None` for an empty batch.
    fn chunk_of(
        &self,
        name: &str,
        items: usize,
        words_in: usize,
        words_out: usize,
    ) -> Result<Option<usize>, GpuError> {
        self.check_lost()?;
        if items == 0 {
            return Ok(None);
        }
        if items > u32::MAX as usize {
            return Err(GpuError::TooManyItems {
                kernel: name.to_string(),
                items,
                max: u32::MAX as usize,
            });
        }
        let max_words = self.limits.max_storage_buffer_binding_size / 4;
        let widest = words_in.max(words_out).max(1);
        let chunk = self.chunk_items(words_in, words_out);
        if chunk == 0 {
            return Err(GpuError::BatchTooLarge {
                kernel: name.to_string(),
                words_per_item: widest,
                max_words,
            });
        }
        // At most EVAL_CHUNK_BYTES of arguments or results per dispatch
        // (`widest` is within a binding here, so the product fits).
        Ok(Some(
            chunk.min((EVAL_CHUNK_BYTES as usize / (4 * widest)).max(1)),
        ))
    }

    #[allow(clippy::too_many_arguments)]
    fn run_source(
        &self,
        name: &str,
        shader: &ShaderText,
        entry: &'static str,
        pack: &dyn Fn(std::ops::Range<usize>, &mut Vec<u32>),
        items: usize,
        (words_in, words_out): (usize, usize),
        storage: &[(u32, usize, &[u32])],
        cache: Option<&crate::slices::StorageCache>,
    ) -> Result<Vec<u32>, GpuError> {
        let Some(chunk) = self.chunk_of(name, items, words_in, words_out)? else {
            return Ok(Vec::new());
        };
        let slices = self.storage_group(name, storage, cache)?;
        let layout = slices.as_ref().map_or(&self.layouts.kernel, |s| &s.layout);
        let pipeline = self.pipeline(name, shader, entry, layout)?;
        let slices = slices.as_ref().map(|s| &s.group);
        // Chunk k + 1 is packed, uploaded and submitted before chunk k is
        // waited for and read, so that the CPU's work overlaps the GPU's;
        // each chunk in flight holds its own buffers. One buffer of words
        // serves every chunk's packing (the upload copies it).
        let mut words = Vec::with_capacity(chunk.min(items) * words_in);
        let mut out = Vec::new();
        let mut ahead: Option<Sent> = None;
        let mut start = 0;
        while start < items {
            let n = chunk.min(items - start);
            words.clear();
            pack(start..start + n, &mut words);
            if words.len() != n * words_in {
                return Err(GpuError::InputMismatch {
                    kernel: name.to_string(),
                    expected: n * words_in,
                    got: words.len(),
                });
            }
            let sent = self.submit_chunk(name, &pipeline, slices, &words, n, words_out)?;
            if let Some(before) = ahead.replace(sent) {
                let got = self.finish_chunk(name, before)?;
                if out.is_empty() {
                    out.reserve_exact(items * words_out);
                }
                out.extend_from_slice(&got);
            }
            start += n;
        }
        if let Some(last) = ahead {
            let got = self.finish_chunk(name, last)?;
            if out.is_empty() {
                // One dispatch: its words are the result, no copy.
                out = got;
            } else {
                out.extend_from_slice(&got);
            }
        }
        self.check_lost()?;
        Ok(out)
    }

    /// Times the kernel's benchmark entry over `args` (one invocation per
    /// tuple, at most one dispatch): `reps` evaluations per invocation on
    /// distinct inputs, with the call (`call`) or the same loop without it.
    /// Returns the milliseconds from submission to completion, the least
    /// of `samples` dispatches (at least one) after one warm-up (noise only
    /// adds time).
    pub fn time_kernel<K: KernelRef>(
        &self,
        kernel: K,
        args: &[K::Args],
        reps: u32,
        call: bool,
        samples: usize,
    ) -> Result<f64, GpuError> {
        self.check_lost()?;
        let k = kernel.info();
        let name = format!("benchmark of {}::{}", k.module, k.name);
        let n = args.len();
        if n == 0 {
            return Err(GpuError::NoItems { kernel: name });
        }
        let max = self.chunk_items(k.words_in, k.words_out);
        if n > max {
            return Err(GpuError::TooManyItems {
                kernel: name,
                items: n,
                max,
            });
        }
        let entry = if call {
            k.bench_entry
        } else {
            k.bench_empty_entry
        };
        let storage = kernel.storage();
        let slices = self.storage_group(&name, &storage, kernel.storage_cache())?;
        let layout = slices.as_ref().map_or(&self.layouts.kernel, |s| &s.layout);
        let pipeline = self.pipeline(&name, &ShaderText::new(&k.shader()), entry, layout)?;
        let mut words = Vec::with_capacity(n * k.words_in);
        for a in args {
            a.write_words(&mut words);
        }
        if words.is_empty() {
            words.push(0);
        }
        let device = &self.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let src = super::upload(
            device,
            &self.queue,
            "benchmark input",
            bytemuck::cast_slice(&words),
            wgpu::BufferUsages::STORAGE,
        );
        let count = super::upload(
            device,
            &self.queue,
            "benchmark count",
            bytemuck::cast_slice(&[n as u32, reps, call as u32, 0]),
            wgpu::BufferUsages::UNIFORM,
        );
        let dst = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("benchmark output"),
            size: ((n * k.words_out).max(1) * 4) as u64,
            usage: wgpu::BufferUsages::STORAGE,
            mapped_at_creation: false,
        });
        let bind = buffers_bind_group(
            device,
            &self.layouts.kernel_group,
            "benchmark bindings",
            &[&src, &dst, &count],
        );
        let stamps = Timestamps::of(self);
        // One warm-up, then `samples` timed dispatches (at least one).
        let samples = samples.max(1);
        let mut least = f64::INFINITY;
        for s in 0..=samples {
            let mut encoder = device.create_command_encoder(&Default::default());
            {
                let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                    label: Some("benchmark"),
                    timestamp_writes: stamps.as_ref().map(|t| t.writes()),
                });
                pass.set_pipeline(&pipeline);
                pass.set_bind_group(0, &bind, &[]);
                if let Some(s) = &slices {
                    pass.set_bind_group(crate::slices::BINDING_GROUP, &s.group, &[]);
                }
                pass.dispatch_workgroups((n as u32).div_ceil(WORKGROUP_SIZE), 1, 1);
            }
            let ms = super::timing::submit_timed(
                device,
                &self.queue,
                encoder,
                stamps.as_ref(),
                self.wait_timeout,
            )?;
            if s > 0 {
                least = least.min(ms);
            }
        }
        if let Some(e) = pollster::block_on(scope.pop()) {
            self.lost_after_error()?;
            return Err(GpuError::Shader {
                kernel: name,
                message: e.to_string(),
            });
        }
        self.check_lost()?;
        Ok(least)
    }

    /// Uploads one chunk's arguments into a set of dispatch buffers (kept
    /// or new), submits its dispatch and the copy of its results, and asks
    /// for the copy's mapping; [`GpuContext::finish_chunk`] waits and reads.
    fn submit_chunk(
        &self,
        name: &str,
        pipeline: &wgpu::ComputePipeline,
        slices: Option<&wgpu::BindGroup>,
        input: &[u32],
        items: usize,
        words_out: usize,
    ) -> Result<Sent, GpuError> {
        let device = &self.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let oom = device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        // Bindings may not be empty: pad to one word.
        let inp = if input.is_empty() { &[0u32][..] } else { input };
        let in_bytes = (inp.len() * 4) as u64;
        let out_bytes = ((items * words_out).max(1) * 4) as u64;
        // Buffers from the pool where a kept set fits (see `pool`).
        let taken = lock(&self.buffers).take(in_bytes, out_bytes);
        let reused = taken.is_some();
        let set = taken.unwrap_or_else(|| {
            let max = self
                .limits
                .max_storage_buffer_binding_size
                .min(self.limits.max_buffer_size);
            DispatchBuffers::new(device, &self.layouts.kernel_group, in_bytes, out_bytes, max)
        });
        self.queue
            .write_buffer(&set.input, 0, bytemuck::cast_slice(inp));
        self.queue.write_buffer(
            &set.count,
            0,
            bytemuck::cast_slice(&[items as u32, 0, 0, 0]),
        );
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("kernel"),
        });
        // A kept output buffer holds the last call's words: zero the part
        // this call reads back, as a new buffer is, so that a word the
        // shader does not write (a struct's padding, a hand-written shader
        // of `run_words`) reads as zero, not as another call's result.
        // The same for the input past this call's words (the buffer is
        // bound whole, its size rounded up): a shader that reads
        // `arrayLength(&input)` words sees zeros there, as in a new buffer,
        // not the arguments of a call before.
        if reused {
            encoder.clear_buffer(&set.output, 0, Some(out_bytes));
            if in_bytes < set.input.size() {
                encoder.clear_buffer(&set.input, in_bytes, None);
            }
        }
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("kernel"),
                timestamp_writes: None,
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &set.bind, &[]);
            if let Some(g) = slices {
                pass.set_bind_group(crate::slices::BINDING_GROUP, g, &[]);
            }
            pass.dispatch_workgroups((items as u32).div_ceil(WORKGROUP_SIZE), 1, 1);
        }
        encoder.copy_buffer_to_buffer(&set.output, 0, &set.readback, 0, out_bytes);
        if let Some(e) = pollster::block_on(oom.pop()) {
            return Err(GpuError::Readback(format!("{name}: out of memory: {e}")));
        }
        let mapping = self.submit_read(name, encoder, &set.readback, out_bytes, scope)?;
        Ok(Sent {
            set,
            mapping,
            out_bytes,
            words: items * words_out,
        })
    }

    /// Waits for a submitted chunk (under the context's wait limit), reads
    /// its result words and gives its buffers back to the pool. A chunk
    /// that fails or times out drops its buffers: the GPU may still use
    /// them.
    fn finish_chunk(&self, name: &str, sent: Sent) -> Result<Vec<u32>, GpuError> {
        let mut words = self.read_mapped(sent.mapping, &sent.set.readback, sent.out_bytes)?;
        if words.len() < sent.words {
            return Err(GpuError::ShapeMismatch {
                kernel: name.to_string(),
                expected: sent.words,
                got: words.len(),
            });
        }
        words.truncate(sent.words);
        // A context destroyed meanwhile keeps no buffers (checked under
        // the pool's lock, which `destroy` takes after marking the loss).
        let mut pool = lock(&self.buffers);
        if self.check_lost().is_ok() {
            pool.give(sent.set);
        }
        Ok(words)
    }
}
