//! Error against run time: every formula variant of a family (the lecture's,
//! the stable rewrites, the physically based falloffs), on the CPU and on the
//! GPU, measured against the f64 twin over the typical, stiff and extreme
//! domains, beside its cost per evaluation.
//!
//! `cargo run -p lighting-examples --example error_vs_cost --release [-- N]`
//!
//! Costs are wall-clock times, reported as ratios to the lecture's form of the
//! same family run side by side on the same inputs: the CPU time of one call
//! (`N` inputs, repeated until 50 ms have passed, median of 5), and the GPU
//! time of one `eval` of the whole batch (upload, dispatch and read-back
//! included: on a software adapter that is mostly the CPU again). Errors are
//! the p99 and max ULP distance to the f64 twin. Writes `table.md` and
//! `plot.svg` (accuracy against cost) to `target/error-vs-cost/`.

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

use lighting_core::domains::{self, Domain};
use lighting_core::gpu::{GpuContext, KernelRef};
use lighting_core::light::kernels as k;
use lighting_core::parity::{self, format_ulps as ulps};
use lighting_core::{GpuArgs, GpuValue, Kernel};

/// One measured row.
struct Row {
    family: &'static str,
    variant: &'static str,
    domain: Domain,
    cpu_ns: f64,
    gpu_ns: Option<f64>,
    cpu_p99: f64,
    cpu_max: f64,
    gpu_p99: Option<f64>,
    gpu_max: Option<f64>,
    bounded: Option<usize>,
    inputs: usize,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// Nanoseconds per CPU evaluation: the batch repeated until 50 ms have
/// passed, median of 5 such runs.
fn cpu_ns<A: GpuArgs, O: GpuValue>(kernel: &Kernel<A, O>, args: &[A]) -> f64 {
    // Warm-up: caches, branch predictors and the clock settle first.
    let start = Instant::now();
    while start.elapsed() < Duration::from_millis(20) {
        for a in args {
            black_box((kernel.cpu)(black_box(*a)));
        }
    }
    let runs = (0..5)
        .map(|_| {
            let start = Instant::now();
            let mut n = 0usize;
            while start.elapsed() < Duration::from_millis(50) {
                for a in args {
                    black_box((kernel.cpu)(black_box(*a)));
                }
                n += args.len();
            }
            start.elapsed().as_nanos() as f64 / n as f64
        })
        .collect();
    median(runs)
}

/// Nanoseconds per input of one GPU `eval` of the whole batch, median of 5
/// after one warm-up (which builds the pipeline).
fn gpu_ns<K: KernelRef + Copy>(ctx: &GpuContext, kernel: K, args: &[K::Args]) -> Option<f64> {
    ctx.eval(kernel, args).ok()?;
    let mut runs = Vec::new();
    for _ in 0..5 {
        let start = Instant::now();
        ctx.eval(kernel, args).ok()?;
        runs.push(start.elapsed().as_nanos() as f64 / args.len() as f64);
    }
    Some(median(runs))
}

macro_rules! measure {
    ($rows:expr, $ctx:expr, $n:expr, $family:expr, $( $kernel:ident => $gen:path ),* $(,)?) => {
        $(
            for d in Domain::ALL {
                let args = $gen(d, $n);
                let cpu = parity::check_cpu(&k::$kernel, &args);
                let (gpu_ns, gpu_p99, gpu_max, bounded) = match $ctx {
                    Some(ctx) => match parity::check(ctx, &k::$kernel, &args) {
                        Ok(r) => (
                            gpu_ns(ctx, &k::$kernel, &args),
                            Some(r.gpu_vs_f64.p99_ulp),
                            Some(r.gpu_vs_f64.max_ulp),
                            Some(r.bounded),
                        ),
                        Err(e) => {
                            eprintln!("{}: {e}", stringify!($kernel));
                            (None, None, None, None)
                        }
                    },
                    None => (None, None, None, None),
                };
                $rows.push(Row {
                    family: $family,
                    variant: stringify!($kernel),
                    domain: d,
                    cpu_ns: cpu_ns(&k::$kernel, &args),
                    gpu_ns,
                    cpu_p99: cpu.p99_ulp,
                    cpu_max: cpu.max_ulp,
                    gpu_p99,
                    gpu_max,
                    bounded,
                    inputs: args.len(),
                });
            }
        )*
    };
}

fn opt(x: Option<f64>, f: impl Fn(f64) -> String) -> String {
    x.map(f).unwrap_or_else(|| "-".to_string())
}

fn table(rows: &[Row], adapter: &str) -> String {
    let mut s = format!(
        "Adapter: {adapter}\n\n| family | variant | domain | CPU ns/eval | CPU cost ratio | GPU ns/eval (batch) | GPU cost ratio | cpu-f64 p99 / max ULP | gpu-f64 p99 / max ULP | bounded inputs |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n"
    );
    for r in rows {
        // The family's first variant, on the same domain, is the baseline.
        let base = rows
            .iter()
            .find(|b| b.family == r.family && b.domain == r.domain)
            .unwrap_or(r);
        let cpu_ratio = r.cpu_ns / base.cpu_ns;
        let gpu_ratio = match (r.gpu_ns, base.gpu_ns) {
            (Some(a), Some(b)) => Some(a / b),
            _ => None,
        };
        let _ = writeln!(
            s,
            "| {} | `{}` | {} | {:.2} | {:.2}x | {} | {} | {} / {} | {} / {} | {} |",
            r.family,
            r.variant,
            r.domain.name(),
            r.cpu_ns,
            cpu_ratio,
            opt(r.gpu_ns, |x| format!("{x:.1}")),
            opt(gpu_ratio, |x| format!("{x:.2}x")),
            ulps(r.cpu_p99),
            ulps(r.cpu_max),
            opt(r.gpu_p99, ulps),
            opt(r.gpu_max, ulps),
            r.bounded
                .map(|b| format!("{b} / {}", r.inputs))
                .unwrap_or_else(|| "-".to_string()),
        );
    }
    s
}

/// Accuracy (p99 ULP to f64, log scale, GPU where measured, else CPU)
/// against CPU cost (ns per evaluation, log scale), one point per variant
/// and domain.
fn plot(rows: &[Row]) -> String {
    let (w, h, m) = (900.0, 560.0, 70.0);
    let xs: Vec<f64> = rows.iter().map(|r| r.cpu_ns.max(1e-3).log10()).collect();
    let ys: Vec<f64> = rows
        .iter()
        .map(|r| (1.0 + r.gpu_p99.unwrap_or(r.cpu_p99)).log10())
        .collect();
    let span = |v: &[f64]| {
        let lo = v.iter().cloned().fold(f64::INFINITY, f64::min).floor();
        let hi = v.iter().cloned().fold(f64::NEG_INFINITY, f64::max).ceil();
        (lo, if hi > lo { hi } else { lo + 1.0 })
    };
    let (x0, x1) = span(&xs);
    let (y0, y1) = span(&ys);
    let px = |x: f64| m + (x - x0) / (x1 - x0) * (w - 2.0 * m);
    let py = |y: f64| h - m - (y - y0) / (y1 - y0) * (h - 2.0 * m);
    let colour = |d: Domain| match d {
        Domain::Typical => "#1b9e77",
        Domain::Stiff => "#d95f02",
        Domain::Extreme => "#7570b3",
    };
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"11\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <line x1=\"{m}\" y1=\"{yb}\" x2=\"{xr}\" y2=\"{yb}\" stroke=\"black\"/>\n\
         <line x1=\"{m}\" y1=\"{m}\" x2=\"{m}\" y2=\"{yb}\" stroke=\"black\"/>\n\
         <text x=\"{cx}\" y=\"{xl}\" text-anchor=\"middle\">CPU cost, ns per evaluation (log)</text>\n\
         <text x=\"16\" y=\"{cy}\" transform=\"rotate(-90 16 {cy})\" text-anchor=\"middle\">p99 error against f64, 1 + ULP (log; GPU)</text>\n",
        yb = h - m,
        xr = w - m,
        cx = w / 2.0,
        xl = h - 20.0,
        cy = h / 2.0,
    );
    for e in (x0 as i32)..=(x1 as i32) {
        let x = px(e as f64);
        let _ = writeln!(
            s,
            "<text x=\"{x}\" y=\"{}\" text-anchor=\"middle\">1e{e}</text>",
            h - m + 16.0
        );
    }
    for e in (y0 as i32)..=(y1 as i32) {
        let y = py(e as f64);
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{y}\" text-anchor=\"end\">1e{e}</text>",
            m - 6.0
        );
    }
    for ((r, x), y) in rows.iter().zip(&xs).zip(&ys) {
        let (cx, cy) = (px(*x), py(*y));
        let _ = writeln!(
            s,
            "<circle cx=\"{cx:.1}\" cy=\"{cy:.1}\" r=\"4\" fill=\"{}\"/><text x=\"{:.1}\" y=\"{:.1}\">{} ({})</text>",
            colour(r.domain),
            cx + 6.0,
            cy - 4.0,
            r.variant,
            r.domain.name()
        );
    }
    s.push_str("</svg>\n");
    s
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(2048);
    let ctx = match GpuContext::new() {
        Ok(c) => Some(c),
        Err(e) => {
            eprintln!("no GPU ({e}); measuring the CPU only");
            None
        }
    };
    let adapter = ctx
        .as_ref()
        .map(|c| c.describe())
        .unwrap_or_else(|| "none".to_string());
    let c = ctx.as_ref();
    let mut rows = Vec::new();
    measure!(rows, c, n, "attenuation",
        attenuation => domains::attenuation,
        attenuation_horner => domains::attenuation,
        attenuation_fma => domains::attenuation,
        attenuation_clamped => domains::attenuation,
    );
    measure!(rows, c, n, "falloff (d, range)",
        inverse_square_windowed => domains::distance_and_range,
        gltf_range_attenuation => domains::distance_and_range,
    );
    measure!(rows, c, n, "point light",
        point_light => domains::point_light_args,
        point_light_stable => domains::point_light_args,
    );
    measure!(rows, c, n, "spot light",
        spot_light => domains::spot_light_args,
        spot_light_stable => domains::spot_light_args,
    );
    let t = table(&rows, &adapter);
    println!("{n} inputs per row\n\n{t}");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/error-vs-cost");
    std::fs::create_dir_all(&dir)?;
    std::fs::write(dir.join("table.md"), &t)?;
    std::fs::write(dir.join("plot.svg"), plot(&rows))?;
    println!("wrote {}", dir.display());
    Ok(())
}
