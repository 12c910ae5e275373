//! Benchmark: how long a driver takes to build and first run a compute
//! shader that keeps an array indexed at run time, by where the array lives
//! and how long it is. It explains the `array_pipelines` times: on lavapipe
//! the cost is in the driver's compilation of arrays in function memory,
//! which any WGSL that keeps a model's array by value has.
//!
//! ```text
//! MESA_SHADER_CACHE_DISABLE=true cargo run -p lighting-examples --example array_memory --release [-- MAX]
//! ```
//!
//! Each shader copies `N` floats from a storage buffer into the array in a
//! loop and sums them back in another loop, with a run-time index: the same
//! work per invocation in each row, only the array's address space (or
//! shape) differs (the workgroup row runs one invocation per workgroup, so
//! that each has the array to itself; the others 64).
//! `MAX` leaves out the lengths above it (default 256; 1024 takes about a
//! minute a row on lavapipe). These shaders are probes of the driver, not
//! light math: they have no Rust source.

use std::time::Instant;

use lighting_core::gpu::GpuContext;
use lighting_core::wgpu;

/// The shader of `(where, n)`: its array, the copy in and the sum out.
fn shader(place: &str, n: usize) -> String {
    let (decl, at, wg) = match place {
        // A `var` in the function, as a model function's array parameter
        // or local is.
        "function" => (String::new(), format!("var v: array<f32, {n}>;"), 64),
        // A module-scope `var<private>`: the same memory to the driver.
        "private" => (
            format!("var<private> v: array<f32, {n}>;"),
            String::new(),
            64,
        ),
        // The same floats as `vec4`s, indexed by element and component.
        "function, vec4" => (
            String::new(),
            format!("var v4: array<vec4<f32>, {}>;", n / 4),
            64,
        ),
        // Workgroup memory, one invocation per workgroup (compute only;
        // shared by a workgroup's invocations, so not a function's array).
        "workgroup" => (
            format!("var<workgroup> v: array<f32, {n}>;"),
            String::new(),
            1,
        ),
        _ => unreachable!(),
    };
    let (store, load) = if place == "function, vec4" {
        ("v4[i / 4u][i % 4u]", "v4[i / 4u][i % 4u]")
    } else {
        ("v[i]", "v[i]")
    };
    format!(
        "struct Args {{ a: array<f32, {n}> }}\n\
         @group(0) @binding(0) var<storage, read_write> buf: array<Args>;\n\
         {decl}\n\
         @compute @workgroup_size({wg})\n\
         fn main(@builtin(global_invocation_id) id: vec3<u32>) {{\n\
         {at}\n\
         for (var i = 0u; i < {n}u; i++) {{ {store} = buf[0].a[i]; }}\n\
         var s = 0.0;\n\
         for (var i = 0u; i < {n}u; i++) {{ s += {load}; }}\n\
         buf[1].a[id.x % {n}u] = s;\n}}\n"
    )
}

/// The same sum read straight from the storage buffer (no array).
fn storage_shader(n: usize) -> String {
    format!(
        "struct Args {{ a: array<f32, {n}> }}\n\
         @group(0) @binding(0) var<storage, read_write> buf: array<Args>;\n\
         @compute @workgroup_size(64)\n\
         fn main(@builtin(global_invocation_id) id: vec3<u32>) {{\n\
         var s = 0.0;\n\
         for (var i = 0u; i < {n}u; i++) {{ s += buf[0].a[i]; }}\n\
         buf[1].a[id.x % {n}u] = s;\n}}\n"
    )
}

/// Seconds to create the pipeline, and to create it, dispatch one
/// workgroup and wait for it (lavapipe compiles at the first dispatch).
fn time(ctx: &GpuContext, wgsl: &str, n: usize) -> (f64, f64) {
    let d = ctx.device();
    let buf = d.create_buffer(&wgpu::BufferDescriptor {
        label: Some("array_memory"),
        size: (8 * n) as u64,
        usage: wgpu::BufferUsages::STORAGE,
        mapped_at_creation: false,
    });
    let t = Instant::now();
    let module = d.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("array_memory"),
        source: wgpu::ShaderSource::Wgsl(wgsl.into()),
    });
    let pipeline = d.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("array_memory"),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let created = t.elapsed().as_secs_f64();
    let bind = d.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("array_memory"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: buf.as_entire_binding(),
        }],
    });
    let mut enc = d.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(1, 1, 1);
    }
    ctx.queue().submit([enc.finish()]);
    d.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
    (created, t.elapsed().as_secs_f64())
}

fn main() {
    let max: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(256);
    let ctx = GpuContext::new().expect("a GPU adapter (install mesa-vulkan-drivers for lavapipe)");
    println!("adapter: {}\n", ctx.adapter_name());
    println!("| array in | length | pipeline created (s) | built and first run (s) |");
    println!("|---|---:|---:|---:|");
    for n in [32usize, 64, 128, 256, 512, 1024] {
        if n > max {
            break;
        }
        for place in ["function", "private", "function, vec4", "workgroup"] {
            let (c, r) = time(&ctx, &shader(place, n), n);
            println!("| {place} | {n} | {c:.3} | {r:.3} |");
        }
        let (c, r) = time(&ctx, &storage_shader(n), n);
        println!("| storage buffer (no array) | {n} | {c:.3} | {r:.3} |");
    }
}
