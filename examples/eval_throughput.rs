//! Benchmark: `GpuContext::eval` against a minimal hand-written wgpu host
//! running the same generated kernel shader on the same device, interleaved
//! call by call in one run. Both start from the same argument tuples and end
//! with the results in a `Vec` on the CPU; the minimal host creates its
//! pipeline once, packs the words with a plain loop, and creates its buffers
//! per call, as a straightforward host does. A third column times `eval`
//! with its kept buffers released before each call (`release_buffers`), so
//! that what the kept buffers save shows in the same run.
//!
//! A second table splits batches into several dispatches (storage bindings
//! of 4 MiB) and times one `eval` over the batch, which submits each chunk
//! before reading the one before it, against the same chunks evaluated one
//! `eval` call after another, which waits for each.
//!
//! ```text
//! cargo run -p lighting-examples --example eval_throughput --release [-- ROUNDS]
//! ```

use std::time::Instant;

use lighting_core::bytemuck;
use lighting_core::gpu::{GpuContext, GpuOptions, KernelRef, WORKGROUP_SIZE};
use lighting_core::light::{self, kernels as k};
use lighting_core::wgpu::{self, util::DeviceExt};
use lighting_core::{domains, GpuArgs, GpuValue};

/// The minimal host: one pipeline, fresh buffers per call.
struct Minimal {
    pipeline: wgpu::ComputePipeline,
}

impl Minimal {
    fn new(ctx: &GpuContext, shader: &str, entry: &str) -> Minimal {
        let device = ctx.device();
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("minimal host"),
            source: wgpu::ShaderSource::Wgsl(shader.into()),
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("minimal host"),
            layout: None,
            module: &module,
            entry_point: Some(entry),
            compilation_options: Default::default(),
            cache: None,
        });
        Minimal { pipeline }
    }

    fn eval<K: KernelRef>(&self, ctx: &GpuContext, args: &[K::Args]) -> Vec<K::Out> {
        let (device, queue) = (ctx.device(), ctx.queue());
        let (wi, wo) = (<K::Args as GpuArgs>::WORDS, <K::Out as GpuValue>::WORDS);
        let mut words = Vec::with_capacity(args.len() * wi);
        for a in args {
            a.write_words(&mut words);
        }
        let n = args.len();
        let src = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: bytemuck::cast_slice(&words),
            usage: wgpu::BufferUsages::STORAGE,
        });
        let bytes = (n * wo * 4) as u64;
        let dst = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: bytes,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let count = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: None,
            contents: bytemuck::cast_slice(&[n as u32, 0, 0, 0]),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let staging = device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: bytes,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &self.pipeline.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: src.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: dst.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: count.as_entire_binding(),
                },
            ],
        });
        let mut enc = device.create_command_encoder(&Default::default());
        {
            let mut pass = enc.begin_compute_pass(&Default::default());
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &bind, &[]);
            pass.dispatch_workgroups((n as u32).div_ceil(WORKGROUP_SIZE), 1, 1);
        }
        enc.copy_buffer_to_buffer(&dst, 0, &staging, 0, bytes);
        queue.submit([enc.finish()]);
        staging
            .slice(..)
            .map_async(wgpu::MapMode::Read, |r| r.expect("map"));
        device
            .poll(wgpu::PollType::Wait {
                submission_index: None,
                timeout: None,
            })
            .expect("poll");
        let view = staging.get_mapped_range(..).expect("mapped");
        let w: &[u32] = bytemuck::cast_slice(&view);
        w.chunks_exact(wo).map(K::Out::read_words).collect()
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn bench<K: KernelRef + Copy>(
    ctx: &GpuContext,
    kernel: K,
    args: &[K::Args],
    rounds: usize,
) -> (f64, f64, f64)
where
    K::Out: PartialEq + std::fmt::Debug,
{
    let kd = kernel.info();
    let minimal = Minimal::new(ctx, &kd.shader(), kd.entry);
    // Warm-up: both pipelines built, results equal.
    let a = ctx.eval(kernel, args).expect("eval");
    let b = minimal.eval::<K>(ctx, args);
    assert!(
        a.iter()
            .zip(&b)
            .all(|(x, y)| format!("{x:?}") == format!("{y:?}")),
        "same shader, same results"
    );
    let (mut te, mut tf, mut tm) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds {
        let t = Instant::now();
        std::hint::black_box(ctx.eval(kernel, args).expect("eval"));
        te.push(t.elapsed().as_secs_f64() * 1e3);
        ctx.release_buffers();
        let t = Instant::now();
        std::hint::black_box(ctx.eval(kernel, args).expect("eval"));
        tf.push(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        std::hint::black_box(minimal.eval::<K>(ctx, args));
        tm.push(t.elapsed().as_secs_f64() * 1e3);
    }
    (median(te), median(tf), median(tm))
}

/// One `eval` over `args` (its chunks overlapped) against one `eval` per
/// chunk in turn, medians of `rounds` interleaved calls, and the chunks.
fn chunked<K: KernelRef + Copy>(
    ctx: &GpuContext,
    kernel: K,
    args: &[K::Args],
    rounds: usize,
) -> (f64, f64, usize)
where
    K::Out: PartialEq + std::fmt::Debug,
{
    let per = ctx.max_items_per_dispatch(kernel);
    let whole = ctx.eval(kernel, args).expect("eval");
    let mut parts = Vec::new();
    for c in args.chunks(per) {
        parts.extend(ctx.eval(kernel, c).expect("eval"));
    }
    assert!(whole == parts, "the same chunks, the same results");
    let (mut to, mut ts) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        let t = Instant::now();
        std::hint::black_box(ctx.eval(kernel, args).expect("eval"));
        to.push(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        for c in args.chunks(per) {
            std::hint::black_box(ctx.eval(kernel, c).expect("eval"));
        }
        ts.push(t.elapsed().as_secs_f64() * 1e3);
    }
    (median(to), median(ts), args.len().div_ceil(per))
}

fn main() {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(9);
    let ctx = GpuContext::new().expect("a GPU adapter (install mesa-vulkan-drivers for lavapipe)");
    println!(
        "adapter: {}; median of {rounds} interleaved calls\n",
        ctx.adapter_name()
    );
    println!(
        "| kernel | inputs | eval (ms) | eval, buffers released (ms) | minimal host (ms) | eval / host | released / host |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let _ = light::WGSL;
    for &n in &[1_000usize, 100_000, 1_000_000] {
        let att = domains::attenuation(domains::Domain::Typical, n);
        let (e, f, m) = bench(&ctx, k::attenuation, &att, rounds);
        println!(
            "| attenuation | {n} | {e:.2} | {f:.2} | {m:.2} | {:.2}x | {:.2}x |",
            e / m,
            f / m
        );
        let spot = domains::spot_light_args(domains::Domain::Typical, n);
        let (e, f, m) = bench(&ctx, k::spot_light_stable, &spot, rounds);
        println!(
            "| spot_light_stable | {n} | {e:.2} | {f:.2} | {m:.2} | {:.2}x | {:.2}x |",
            e / m,
            f / m
        );
    }
    let split = GpuContext::with_options(GpuOptions {
        max_storage_binding_bytes: Some(4 << 20),
        ..GpuOptions::default()
    })
    .expect("a GPU adapter");
    println!("\nStorage bindings of 4 MiB: batches in several dispatches.\n");
    println!("| kernel | inputs | dispatches | one eval, chunks overlapped (ms) | one eval per chunk (ms) | ratio |");
    println!("|---|---:|---:|---:|---:|---:|");
    let n = 1_000_000;
    let att = domains::attenuation(domains::Domain::Typical, n);
    let (o, q, c) = chunked(&split, k::attenuation, &att, rounds);
    println!(
        "| attenuation | {n} | {c} | {o:.2} | {q:.2} | {:.2}x |",
        o / q
    );
    let spot = domains::spot_light_args(domains::Domain::Typical, n);
    let (o, q, c) = chunked(&split, k::spot_light_stable, &spot, rounds);
    println!(
        "| spot_light_stable | {n} | {c} | {o:.2} | {q:.2} | {:.2}x |",
        o / q
    );
}
