//! Benchmark: how long the first evaluation of a kernel with an array
//! parameter or result takes (the pipeline build, on lavapipe the driver's
//! compilation), against the array length, beside the second, cached call.
//!
//! ```text
//! MESA_SHADER_CACHE_DISABLE=true cargo run -p lighting-examples --example array_pipelines --release [-- MAX]
//! ```
//!
//! `MAX` leaves out the array rows longer than it (on lavapipe, with its
//! cache off, the 1024-element result takes about 12 minutes).
//!
//! Without `MESA_SHADER_CACHE_DISABLE=true`, Mesa keeps compiled shaders on
//! disk and a second run measures its cache. The last row reads the same
//! 1024 values from a slice parameter (a storage buffer) instead.

use std::time::Instant;

use lighting_core::gpu::{GpuContext, KernelRef};
use lighting_core::{light_model, GpuArgs, GpuValue};

#[light_model]
mod arrays {
    /// Arrays of 16, 256 and 1024 lanes, read in a loop.
    #[allow(clippy::needless_range_loop)]
    pub fn total_16(a: [f32; 16]) -> f32 {
        let mut s = 0.0;
        for i in 0..16 {
            s += a[i];
        }
        s
    }
    #[allow(clippy::needless_range_loop)]
    pub fn total_256(a: [f32; 256]) -> f32 {
        let mut s = 0.0;
        for i in 0..256 {
            s += a[i];
        }
        s
    }
    #[allow(clippy::needless_range_loop)]
    pub fn total_1024(a: [f32; 1024]) -> f32 {
        let mut s = 0.0;
        for i in 0..1024 {
            s += a[i];
        }
        s
    }
    /// The same lengths as results.
    pub fn reversed_16(a: [f32; 16]) -> [f32; 16] {
        let mut out = a;
        for i in 0..16 {
            out[i] = a[15 - i];
        }
        out
    }
    pub fn reversed_256(a: [f32; 256]) -> [f32; 256] {
        let mut out = a;
        for i in 0..256 {
            out[i] = a[255 - i];
        }
        out
    }
    pub fn reversed_1024(a: [f32; 1024]) -> [f32; 1024] {
        let mut out = a;
        for i in 0..1024 {
            out[i] = a[1023 - i];
        }
        out
    }
    /// Any number of values, from a storage buffer.
    #[allow(clippy::needless_range_loop)]
    pub fn total_slice(a: &[f32], scale: f32) -> f32 {
        let mut s = 0.0;
        for i in 0..a.len() {
            s += a[i];
        }
        s * scale
    }
}

/// First and second evaluation of `kernel` on one argument tuple, in
/// seconds, and whether both gave the CPU's result.
fn time<K: KernelRef>(ctx: &GpuContext, kernel: K, a: K::Args) -> (f64, f64, bool)
where
    K::Out: PartialEq,
{
    let want = kernel.cpu(a);
    let t = Instant::now();
    let first = ctx.eval(&kernel, &[a]).expect("first evaluation");
    let cold = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let second = ctx.eval(&kernel, &[a]).expect("second evaluation");
    let warm = t.elapsed().as_secs_f64();
    (cold, warm, first == [want] && second == [want])
}

fn row<K: KernelRef>(ctx: &GpuContext, what: &str, n: usize, kernel: K, a: K::Args)
where
    K::Out: PartialEq,
{
    let max: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(usize::MAX);
    if n > max && !what.starts_with("slice") {
        return;
    }
    let (cold, warm, ok) = time(ctx, kernel, a);
    println!(
        "| {what} | {n} | {} | {:.3} | {:.4} | {} |",
        <K::Args as GpuArgs>::WORDS + <K::Out as GpuValue>::WORDS,
        cold,
        warm,
        if ok { "yes" } else { "NO" }
    );
}

fn main() {
    let ctx = GpuContext::new().expect("a GPU adapter (install mesa-vulkan-drivers for lavapipe)");
    let cache = match std::env::var("MESA_SHADER_CACHE_DISABLE") {
        Ok(v) if v == "true" || v == "1" => "Mesa's shader cache off",
        _ => {
            "Mesa's shader cache as configured (set MESA_SHADER_CACHE_DISABLE=true for cold builds)"
        }
    };
    println!("adapter: {}; {cache}\n", ctx.adapter_name());
    println!("| kernel | length | words | first eval s (pipeline build) | second eval s | equals the CPU |");
    println!("|---|---:|---:|---:|---:|---|");
    let a16: [f32; 16] = std::array::from_fn(|i| i as f32);
    let a256: [f32; 256] = std::array::from_fn(|i| i as f32);
    let a1024: [f32; 1024] = std::array::from_fn(|i| i as f32);
    row(
        &ctx,
        "parameter (`total`)",
        16,
        arrays::kernels::total_16,
        (a16,),
    );
    row(
        &ctx,
        "parameter (`total`)",
        256,
        arrays::kernels::total_256,
        (a256,),
    );
    row(
        &ctx,
        "parameter (`total`)",
        1024,
        arrays::kernels::total_1024,
        (a1024,),
    );
    row(
        &ctx,
        "result (`reversed`)",
        16,
        arrays::kernels::reversed_16,
        (a16,),
    );
    row(
        &ctx,
        "result (`reversed`)",
        256,
        arrays::kernels::reversed_256,
        (a256,),
    );
    row(
        &ctx,
        "result (`reversed`)",
        1024,
        arrays::kernels::reversed_1024,
        (a1024,),
    );
    let slice = arrays::kernels::total_slice.with((a1024.to_vec(),));
    row(&ctx, "slice (`total_slice`)", 1024, &slice, (1.0,));
}
