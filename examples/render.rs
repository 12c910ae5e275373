//! Renders a scene on the GPU (a wgpu render pipeline whose fragment shader
//! calls the light model's WGSL) and on the CPU (the same model's
//! functions), compares both against the f64 twin, and writes the images,
//! the shader and the figures under `target/render/<scene>/`.
//!
//! ```text
//! cargo run -p lighting-examples --example render [-- --list | --scene NAME|all] [--size WxH]
//! ```

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use indicatif::{ProgressBar, ProgressStyle};
use lighting_core::gpu::GpuContext;
use lighting_core::report::{json_str, num};
use lighting_core::scene::{self, presets, Comparison, GBuffer, Shading};

const USAGE: &str = "usage: render [--list] [--scene NAME|all] [--size WxH]
  --list         list the preset scenes, one a line, name first
  --scene NAME   render one preset (default: default); `all` renders every preset
  --size WxH     image size in pixels (default 320x240)
  --help         this text
Writes target/render/<scene>/{gpu.png,cpu.png,diff.png,shader.wgsl,uber.wgsl,figures.json};
a scene rendered again (at any size) overwrites its folder; figures.json states the size.";

struct Args {
    help: bool,
    list: bool,
    scenes: Vec<String>,
    width: u32,
    height: u32,
}

fn parse(args: &[String]) -> Result<Args, String> {
    let mut a = Args {
        help: false,
        list: false,
        scenes: vec!["default".to_string()],
        width: 320,
        height: 240,
    };
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--list" => a.list = true,
            "--scene" => {
                let name = it.next().ok_or("--scene needs a name (see --list)")?;
                a.scenes = if name == "all" {
                    presets::NAMES.iter().map(|s| s.to_string()).collect()
                } else if presets::NAMES.contains(&name.as_str()) {
                    vec![name.clone()]
                } else {
                    return Err(format!("no scene named `{name}` (see --list)"));
                };
            }
            "--size" => {
                let s = it.next().ok_or("--size needs WxH, e.g. 320x240")?;
                let (w, h) = s
                    .split_once('x')
                    .ok_or_else(|| format!("--size `{s}`: expected WxH, e.g. 320x240"))?;
                let parse = |v: &str| {
                    v.parse::<u32>()
                        .ok()
                        .filter(|&v| (1..=4096).contains(&v))
                        .ok_or_else(|| {
                            format!("--size `{s}`: sides must be whole numbers from 1 to 4096")
                        })
                };
                a.width = parse(w)?;
                a.height = parse(h)?;
            }
            "--help" | "-h" => a.help = true,
            other => return Err(format!("unknown argument `{other}`")),
        }
    }
    Ok(a)
}

/// What figures.json's fields mean, with their units.
const LEGEND: &str = "width, height: pixels. pixels: surface pixels (the background is black on both \
sides). bounded_pixels: surface pixels the error-bound twin could bound; outside_bound: bounded pixels \
whose GPU-CPU difference exceeds the derived bound (must be 0); cpu_f64_outside, gpu_f64_outside: the \
same against the f64 twin; missing: surface pixels an image lacks. *_ulp: units in the last place of \
f32 between two images' linear colour, per channel, max or 99th percentile over bounded pixels; \
flushable: channels left out of the GPU pairs' *_ulp because a value is below 2^-126 (a GPU may flush it to 0; still held to the bound); \
*_8bit: difference of the 8-bit sRGB views. non_finite_gpu_cpu_f64: NaN or infinite surface pixels. \
black_but_lit: pixels f64 lights that the GPU leaves black. wgsl_bytes: the shader's size. \
*_frame_ms: milliseconds a frame (GPU: the render pass, median of 5; CPU: f32 shading on all cores). \
diff_scale: the linear colour difference that is white in diff.png (black is 0; magenta: non-finite; the strip at its foot is that scale). \
unbounded: why pixels were not bounded, with their counts.";

fn figures_json(
    c: &Comparison,
    wgsl_bytes: usize,
    gpu_ms: f64,
    cpu_ms: f64,
    adapter: &str,
    diff_scale: f32,
) -> String {
    let reasons: Vec<String> = c
        .unbounded
        .iter()
        .map(|(r, n)| format!("{{\"reason\": {}, \"pixels\": {n}}}", json_str(r)))
        .collect();
    format!(
        "{{\n  \"width\": {},\n  \"height\": {},\n  \"pixels\": {},\n  \"bounded_pixels\": {},\n  \
         \"outside_bound\": {},\n  \"cpu_f64_outside\": {},\n  \"gpu_f64_outside\": {},\n  \"missing\": {},\n  \"flushable\": {},\n  \"gpu_cpu_max_ulp\": {},\n  \"gpu_cpu_p99_ulp\": {},\n  \
         \"gpu_cpu_max_8bit\": {},\n  \"gpu_f64_max_ulp\": {},\n  \"gpu_f64_p99_ulp\": {},\n  \
         \"cpu_f64_max_ulp\": {},\n  \"cpu_f64_p99_ulp\": {},\n  \"gpu_cpu_max_ulp_rgb\": [{}],\n  \
         \"non_finite_gpu_cpu_f64\": [{}, {}, {}],\n  \"black_but_lit\": {},\n  \"wgsl_bytes\": {wgsl_bytes},\n  \
         \"gpu_frame_ms\": {},\n  \"cpu_frame_ms\": {},\n  \"diff_scale\": {},\n  \"adapter\": {},\n  \"unbounded\": [{}],\n  \"legend\": {}\n}}\n",
        c.width,
        c.height,
        c.pixels,
        c.bounded_pixels,
        c.outside_bound,
        c.cpu_f64_outside,
        c.gpu_f64_outside,
        c.missing,
        c.flushable,
        num(c.gpu_cpu.max()),
        num(c.gpu_cpu.p99()),
        c.gpu_cpu_max_8bit,
        num(c.gpu_f64.max()),
        num(c.gpu_f64.p99()),
        num(c.cpu_f64.max()),
        num(c.cpu_f64.p99()),
        c.gpu_cpu.max_ulp.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", "),
        c.non_finite[0],
        c.non_finite[1],
        c.non_finite[2],
        c.black_but_lit,
        num(gpu_ms),
        num(cpu_ms),
        num(diff_scale as f64),
        json_str(adapter),
        reasons.join(", "),
        json_str(LEGEND)
    )
}

fn render(ctx: &GpuContext, name: &str, width: u32, height: u32, out: &Path) -> Result<(), String> {
    let s = presets::by_name(name, width, height)
        .ok_or_else(|| format!("scene `{name}` cannot be built at {width}x{height}"))?;
    let g = GBuffer::of(&s, width, height).map_err(|e| e.to_string())?;
    let shading = Shading::of_scene(&s).map_err(|e| e.to_string())?;
    let gpu = scene::render_gpu(ctx, &shading, &g).map_err(|e| e.to_string())?;
    // The general (über) shader of the same scene, for comparison.
    let general = Shading::general(&s).map_err(|e| e.to_string())?;
    let uber = scene::render_gpu(ctx, &general, &g).map_err(|e| e.to_string())?;
    let (uber_ulps, uber_differ) = scene::image_ulps(&gpu, &uber);
    let bar = ProgressBar::new(3 * height as u64);
    bar.set_style(
        ProgressStyle::with_template("  CPU {bar:30} {pos}/{len} rows ({elapsed})")
            .map_err(|e| e.to_string())?,
    );
    let cpu = scene::render_cpu(&shading, &g, &|n| bar.inc(n as u64));
    bar.finish_and_clear();
    if let Some(p) = &cpu.panicked {
        return Err(format!("{name}: {p}"));
    }
    let c = scene::compare(&g, &gpu, &cpu);
    let dir = out.join(name);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let write_png = |file: &str, h: u32, rgba: &[[u8; 4]]| {
        scene::write_png(&dir.join(file), width, h, rgba).map_err(|e| e.to_string())
    };
    write_png("gpu.png", height, &gpu.srgb)?;
    let cpu8: Vec<[u8; 4]> = cpu
        .cpu
        .iter()
        .map(|v| [scene::srgb8(v.x), scene::srgb8(v.y), scene::srgb8(v.z), 255])
        .collect();
    write_png("cpu.png", height, &cpu8)?;
    let diff = scene::difference_image(&gpu.linear, &cpu.cpu, width, height);
    write_png("diff.png", diff.height, &diff.rgba)?;
    let scale = diff.scale;
    std::fs::write(dir.join("shader.wgsl"), &shading.wgsl).map_err(|e| e.to_string())?;
    std::fs::write(dir.join("uber.wgsl"), &general.wgsl).map_err(|e| e.to_string())?;
    let mut json = figures_json(
        &c,
        shading.wgsl.len(),
        gpu.frame_ms,
        cpu.frame_ms,
        &ctx.describe(),
        scale,
    );
    // Drop the closing brace and add the general shader's figures.
    json.truncate(json.trim_end().len() - 1);
    json.truncate(json.trim_end().len());
    json.push_str(&format!(
        ",\n  \"uber_wgsl_bytes\": {},\n  \"uber_frame_ms\": {},\n  \"specialised_frame_ms\": {},\n  \
         \"specialised_vs_uber_max_ulp\": {uber_ulps},\n  \"specialised_vs_uber_pixels_differing\": {uber_differ}\n}}\n",
        general.wgsl.len(),
        num(uber.frame_ms),
        num(gpu.frame_ms)
    ));
    std::fs::write(dir.join("figures.json"), json).map_err(|e| e.to_string())?;
    println!("{name} ({width}x{height}): {}", presets::description(name));
    for (k, l) in s.lights.iter().enumerate() {
        println!("  light {k}: {}", scene::describe_light(l));
    }
    println!(
        "  pixels {} (surface), {} held to a derived bound, {} outside it",
        c.pixels, c.bounded_pixels, c.outside_bound
    );
    for (pair, st) in [
        ("GPU vs CPU", &c.gpu_cpu),
        ("GPU vs f64", &c.gpu_f64),
        ("CPU vs f64", &c.cpu_f64),
    ] {
        println!(
            "  {pair}: max ULP R {} G {} B {}; p99 ULP R {} G {} B {}",
            fmt(st.max_ulp[0]),
            fmt(st.max_ulp[1]),
            fmt(st.max_ulp[2]),
            fmt(st.p99_ulp[0]),
            fmt(st.p99_ulp[1]),
            fmt(st.p99_ulp[2])
        );
    }
    println!(
        "  max 8-bit difference GPU vs CPU: {}; diff.png scale: white = {:e} (linear)",
        c.gpu_cpu_max_8bit, scale
    );
    println!(
        "  non-finite pixels GPU/CPU/f64: {}/{}/{}; lit in f64 but black or non-finite on the GPU: {}",
        c.non_finite[0], c.non_finite[1], c.non_finite[2], c.black_but_lit
    );
    println!(
        "  bounded pixels outside their bound against f64: CPU {}, GPU {}",
        c.cpu_f64_outside, c.gpu_f64_outside
    );
    for (r, n) in c.unbounded.iter().take(6) {
        println!("  not bounded, {n} pixel(s): {r}");
    }
    println!(
        "  frame: GPU {:.2} ms (render pass, median of 5), CPU {:.2} ms (f32, all cores); shader {} bytes",
        gpu.frame_ms,
        cpu.frame_ms,
        shading.wgsl.len()
    );
    println!(
        "  general (uber) shader: {} bytes ({:.2}x), {:.2} ms a frame; specialised vs general: max {} ULP, {} pixel(s) differ",
        general.wgsl.len(),
        general.wgsl.len() as f64 / shading.wgsl.len() as f64,
        uber.frame_ms,
        uber_ulps,
        uber_differ
    );
    println!("  wrote {}", dir.display());
    Ok(())
}

fn fmt(x: f64) -> String {
    lighting_core::parity::format_ulps(x)
}

fn main() -> ExitCode {
    lighting_examples::quiet_mesa();
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let args = match parse(&argv) {
        Ok(a) => a,
        Err(e) => {
            if !e.is_empty() {
                eprintln!("render: {e}");
            }
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    if args.help {
        println!("{USAGE}");
        return ExitCode::SUCCESS;
    }
    if args.list {
        let wide = presets::NAMES.iter().map(|n| n.len()).max().unwrap_or(0);
        for n in presets::NAMES {
            println!("{n:wide$}  {}", presets::description(n));
        }
        return ExitCode::SUCCESS;
    }
    let ctx = match GpuContext::new() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("render: {e}");
            return ExitCode::FAILURE;
        }
    };
    println!("adapter: {}", ctx.describe());
    // The workspace's target folder, as a plain path (no `examples/..`).
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let root = root.canonicalize().unwrap_or(root);
    let out: PathBuf = root.join("target/render");
    for name in &args.scenes {
        if let Err(e) = render(&ctx, name, args.width, args.height, &out) {
            eprintln!("render: {name}: {e}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}
