//! Error against run time for every formula family of lighting-core's light
//! model (attenuation, range falloffs, point light, spot light, spot fade),
//! on the CPU and on the GPU, against the f64 twin over the typical, stiff
//! and extreme domains, through `lighting_core::report`; and the scene
//! level: for each stiff preset, the image error against f64 against the
//! frame time, lecture against stable.
//!
//! `cargo run -p lighting-examples --example error_vs_cost --release [-- N]`
//!
//! Writes `report.json`, `table.md`, `scenes.json` and one PNG and SVG plot
//! per family to `target/error-vs-cost/`.

use std::path::PathBuf;

use indicatif::{ProgressBar, ProgressStyle};
use lighting_core::domains::{self, Domain};
use lighting_core::gpu::GpuContext;
use lighting_core::light::kernels as k;
use lighting_core::parity::ulps_from_reference;
use lighting_core::report::{self, Family, Runnable};
use lighting_core::scene::{self, presets, GBuffer, Shading};

fn with_domains<A, O>(
    mut f: Family<A, O>,
    gen: impl Fn(Domain, usize) -> Vec<A>,
    n: usize,
) -> Family<A, O>
where
    A: lighting_core::GpuArgs,
    O: lighting_core::GpuValue,
{
    for d in Domain::ALL {
        f = f.domain(d.name(), gen(d, n));
    }
    f
}

/// One stiff preset: image error against the f64 image, and frame time.
struct SceneRow {
    name: &'static str,
    gpu_max_ulp: f64,
    gpu_p99_ulp: f64,
    wrong_8bit: usize,
    pixels: usize,
    frame_ms: f64,
}

fn scene_rows(ctx: &GpuContext, width: u32, height: u32) -> Result<Vec<SceneRow>, String> {
    let mut rows = Vec::new();
    for name in presets::NAMES.iter().filter(|n| **n != "default") {
        let s = presets::by_name(name, width, height).ok_or("preset")?;
        let g = GBuffer::of(&s, width, height).map_err(|e| e.to_string())?;
        let shading = Shading::of_scene(&s).map_err(|e| e.to_string())?;
        let gpu = scene::render_gpu(ctx, &shading, &g).map_err(|e| e.to_string())?;
        let cpu = scene::render_cpu(&shading, &g, &|_| {});
        if let Some(p) = &cpu.panicked {
            return Err(format!("{name}: {p}"));
        }
        let mut ulps = Vec::new();
        let mut wrong = 0;
        for (i, t) in g.texels.iter().enumerate() {
            if t.is_none() {
                continue;
            }
            let (gv, fv) = (gpu.linear[i].to_array(), cpu.reference[i].to_array());
            let mut visibly = false;
            for c in 0..3 {
                if gv[c].is_finite() && fv[c].is_finite() {
                    ulps.push(ulps_from_reference(gv[c] as f64, fv[c]));
                }
                let a = scene::srgb8(gv[c]) as i32;
                let b = scene::srgb8(fv[c] as f32) as i32;
                visibly |= (a - b).abs() > 1 || !gv[c].is_finite();
            }
            wrong += visibly as usize;
        }
        ulps.sort_by(|a, b| a.total_cmp(b));
        let p99 = ulps
            .get(((ulps.len() as f64 * 0.99) as usize).min(ulps.len().saturating_sub(1)))
            .copied()
            .unwrap_or(0.0);
        rows.push(SceneRow {
            name,
            gpu_max_ulp: ulps.last().copied().unwrap_or(0.0),
            gpu_p99_ulp: p99,
            wrong_8bit: wrong,
            pixels: g.surface_pixels(),
            frame_ms: gpu.frame_ms,
        });
    }
    Ok(rows)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    lighting_examples::quiet_mesa();
    let n: usize = match std::env::args().nth(1) {
        Some(a) => a
            .parse()
            .map_err(|_| format!("N must be a whole number of inputs per domain, not `{a}`"))?,
        None => 2048,
    };
    let ctx = GpuContext::new()?;
    println!("adapter: {}", ctx.describe());
    let attenuation = with_domains(
        Family::new(
            "attenuation",
            vec![
                k::attenuation,
                k::attenuation_horner,
                k::attenuation_fma,
                k::attenuation_clamped,
            ],
        ),
        domains::attenuation,
        n,
    );
    let ranges = with_domains(
        Family::new(
            "range falloffs",
            vec![
                k::inverse_square_windowed,
                k::gltf_range_attenuation,
                k::linear_falloff,
            ],
        ),
        domains::distance_and_range,
        n,
    );
    let point = with_domains(
        Family::new("point light", vec![k::point_light, k::point_light_stable]),
        domains::point_light_args,
        n,
    );
    let spot = with_domains(
        Family::new("spot light", vec![k::spot_light, k::spot_light_stable]),
        domains::spot_light_args,
        n,
    );
    let fade = with_domains(
        Family::new(
            "spot fade",
            vec![k::spot_fade, k::lecture_spot_edge, k::hard_cutoff],
        ),
        domains::angle_and_cutoff,
        n,
    );
    let families: [&dyn Runnable; 5] = [&attenuation, &ranges, &point, &spot, &fade];
    let steps: usize = families.iter().map(|f| f.steps()).sum::<usize>() + 1;
    let bar = ProgressBar::new(steps as u64);
    bar.set_style(ProgressStyle::with_template(
        "{bar:30} {pos}/{len} {msg} ({elapsed})",
    )?);
    let r = report::run(&ctx, &families, &|what| {
        bar.set_message(what.to_string());
        bar.inc(1);
    })?;
    bar.finish_and_clear();
    let out = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/error-vs-cost");
    std::fs::create_dir_all(&out)?;
    std::fs::write(out.join("report.json"), r.to_json())?;
    let mut table = r.to_markdown();
    let scenes = scene_rows(&ctx, 160, 120)?;
    table.push_str("\n| stiff scene (160x120) | GPU vs f64 max ULP | p99 ULP | pixels visibly wrong in 8 bits | frame ms |\n|---|---:|---:|---:|---:|\n");
    let mut sj = Vec::new();
    for s in &scenes {
        table.push_str(&format!(
            "| {} | {} | {} | {} of {} | {:.2} |\n",
            s.name,
            lighting_core::parity::format_ulps(s.gpu_max_ulp),
            lighting_core::parity::format_ulps(s.gpu_p99_ulp),
            s.wrong_8bit,
            s.pixels,
            s.frame_ms
        ));
        sj.push(format!(
            "  {{\"scene\": \"{}\", \"gpu_f64_max_ulp\": {}, \"gpu_f64_p99_ulp\": {}, \"wrong_8bit\": {}, \"pixels\": {}, \"frame_ms\": {}}}",
            s.name, s.gpu_max_ulp, s.gpu_p99_ulp, s.wrong_8bit, s.pixels, s.frame_ms
        ));
    }
    std::fs::write(
        out.join("scenes.json"),
        format!("[\n{}\n]\n", sj.join(",\n")),
    )?;
    std::fs::write(out.join("table.md"), &table)?;
    match report::write_plots(&r, &out) {
        Ok(files) => println!("plots: {}", files.len()),
        Err(e) => eprintln!("no plots: {e}"),
    }
    println!("{table}");
    if !r.calibration.ok {
        eprintln!("the cost method failed its calibration: see table.md");
    }
    println!("wrote {}", out.display());
    Ok(())
}
