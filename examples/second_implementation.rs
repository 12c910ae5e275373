//! The light model on a second WebGPU implementation: every kernel of
//! lighting-core's model on its typical, stiff and extreme domains, and the
//! default scene's specialised and general fragment shaders, run on wgpu
//! (naga's code) and on Dawn (Chrome's WebGPU: Tint's code), in one run on
//! one machine, each held to the same derived bounds.
//!
//! ```text
//! cargo run -p lighting-examples --example second_implementation [-- N]
//! ```
//!
//! N inputs per kernel and domain (default 200). Writes
//! `target/second-implementation/report.json` (one row per kernel, domain
//! and implementation) and `table.md`. Dawn runs through the `webgpu` npm
//! package (`npm ci --prefix tools/webgpu`) on Mesa 25's lavapipe
//! (`bash tools/webgpu/setup-mesa.sh`, a private copy: Dawn refuses Mesa
//! 22's); without either, the Dawn rows are left out and the report says
//! why. Exits 1 if any lane of either implementation is outside its bound.

use std::path::{Path, PathBuf};
use std::process::Command;

use indicatif::{ProgressBar, ProgressStyle};
use lighting_core::domains::Domain;
use lighting_core::glam::Vec3;
use lighting_core::gpu::{GpuContext, GpuError};
use lighting_core::light::kernels as k;
use lighting_core::parity::{self, ParityReport};
use lighting_core::report::{json_str, num};
use lighting_core::scene::{self, presets, Comparison, GBuffer, Image, Shading};
use lighting_core::{bytemuck, GpuArgs, GpuValue, KernelRef};

/// One row of the report.
struct Row {
    kernel: String,
    domain: String,
    implementation: &'static str,
    adapter: String,
    lanes: usize,
    bounded: usize,
    ambiguous: usize,
    out_of_domain: usize,
    outside: usize,
    gpu_cpu_max_ulp: f64,
    gpu_cpu_p99_ulp: f64,
}

fn kernel_row(r: &ParityReport, domain: &str, implementation: &'static str) -> Row {
    Row {
        kernel: r.kernel.clone(),
        domain: domain.to_string(),
        implementation,
        adapter: r.adapter.clone(),
        lanes: r.lanes,
        bounded: r.bounded,
        ambiguous: r.ambiguous,
        out_of_domain: r.out_of_domain,
        outside: r.violations.len(),
        gpu_cpu_max_ulp: r.cpu_vs_gpu.max_ulp,
        gpu_cpu_p99_ulp: r.cpu_vs_gpu.p99_ulp,
    }
}

/// A scene's row: lanes are surface pixels times 3 channels; a pixel the
/// bound twin could not bound counts as ambiguous.
fn scene_row(name: &str, c: &Comparison, implementation: &'static str, adapter: &str) -> Row {
    Row {
        kernel: name.to_string(),
        domain: "default scene".to_string(),
        implementation,
        adapter: adapter.to_string(),
        lanes: c.pixels * 3,
        bounded: c.bounded_pixels,
        ambiguous: c.pixels - c.bounded_pixels,
        out_of_domain: 0,
        outside: c.outside_bound + c.gpu_f64_outside + c.missing + usize::from(!c.complete()),
        gpu_cpu_max_ulp: c.gpu_cpu.max(),
        gpu_cpu_p99_ulp: c.gpu_cpu.p99(),
    }
}

/// What Dawn's results are checked with once they are back: the kernel
/// and its inputs, or the scene's shading and G-buffer.
type Check = Box<dyn FnOnce(&[u8], &str) -> Result<Row, String>>;

struct Jobs {
    dir: PathBuf,
    manifest: Vec<String>,
    checks: Vec<Check>,
}

impl Jobs {
    fn write(&self, id: usize, name: &str, bytes: &[u8]) {
        std::fs::write(self.dir.join(format!("{id}.{name}.bin")), bytes).expect("write a job file");
    }

    fn shader(&self, id: usize, wgsl: &str) {
        std::fs::write(self.dir.join(format!("{id}.wgsl")), wgsl).expect("write a job's shader");
    }

    /// A kernel over `args`: on wgpu now, on Dawn once its words are back.
    fn kernel<K>(&mut self, ctx: &GpuContext, kernel: K, domain: Domain, args: Vec<K::Args>) -> Row
    where
        K: KernelRef + Copy + 'static,
    {
        let info = kernel.info();
        let wgpu = parity::check(ctx, kernel, &args)
            .unwrap_or_else(|e| panic!("{} on wgpu: {e}", info.name));
        let id = self.checks.len();
        let mut words = Vec::new();
        for a in &args {
            a.write_words(&mut words);
        }
        self.shader(id, &info.shader());
        self.write(id, "in", bytemuck::cast_slice(&words));
        let words_out = <K::Out as GpuValue>::WORDS;
        self.manifest.push(format!(
            "{{\"id\": {id}, \"kind\": \"kernel\", \"name\": \"{}\", \"entry\": \"{}\", \"items\": {}, \"words_out\": {words_out}}}",
            info.name,
            info.entry,
            args.len()
        ));
        let d = domain.name();
        self.checks
            .push(Box::new(move |bytes: &[u8], adapter: &str| {
                let words: Vec<u32> = bytes
                    .chunks_exact(4)
                    .map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]))
                    .collect();
                if words.len() < args.len() * words_out {
                    return Err(format!(
                        "{} words back, {} expected",
                        words.len(),
                        args.len() * words_out
                    ));
                }
                let outs: Vec<K::Out> = words
                    .chunks_exact(words_out.max(1))
                    .take(args.len())
                    .map(K::Out::read_words)
                    .collect();
                parity::check_outputs(adapter, kernel, &args, &outs)
                    .map(|r| kernel_row(&r, d, "dawn"))
                    .map_err(|e: GpuError| e.to_string())
            }));
        kernel_row(&wgpu, d, "wgpu")
    }

    /// A scene shading of `g`: on wgpu now, on Dawn once its texels are back.
    fn scene(
        &mut self,
        ctx: &GpuContext,
        name: &'static str,
        shading: Shading<'static>,
        g: GBuffer,
    ) -> Row {
        let cpu = scene::render_cpu(&shading, &g, &|_| {});
        let image = scene::render_gpu(ctx, &shading, &g).expect("render on wgpu");
        let wgpu = scene_row(
            name,
            &scene::compare(&g, &image, &cpu),
            "wgpu",
            ctx.adapter_name(),
        );
        let id = self.checks.len();
        self.shader(id, &shading.wgsl);
        self.write(id, "gbuffer", bytemuck::cast_slice(&g.words()));
        self.write(id, "lights", bytemuck::cast_slice(&shading.lights));
        self.write(
            id,
            "frame",
            bytemuck::cast_slice(&scene::frame_words(&shading, &g)),
        );
        let bindings = if shading.codes.is_empty() {
            "[0, 1, 2]"
        } else {
            self.write(id, "codes", bytemuck::cast_slice(&shading.codes));
            "[0, 1, 2, 3]"
        };
        self.manifest.push(format!(
            "{{\"id\": {id}, \"kind\": \"scene\", \"name\": \"{name}\", \"width\": {}, \"height\": {}, \"bindings\": {bindings}}}",
            g.width, g.height
        ));
        self.checks
            .push(Box::new(move |bytes: &[u8], adapter: &str| {
                let n = (g.width * g.height) as usize;
                if bytes.len() < n * 20 {
                    return Err(format!("{} bytes back, {} expected", bytes.len(), n * 20));
                }
                let (linear, srgb) = bytes.split_at(n * 16);
                let linear: Vec<Vec3> = linear
                    .chunks_exact(16)
                    .map(|t| {
                        let f = |k: usize| f32::from_le_bytes([t[k], t[k + 1], t[k + 2], t[k + 3]]);
                        Vec3::new(f(0), f(4), f(8))
                    })
                    .collect();
                let srgb: Vec<[u8; 4]> = srgb[..n * 4]
                    .chunks_exact(4)
                    .map(|t| [t[0], t[1], t[2], t[3]])
                    .collect();
                let image = Image {
                    width: g.width,
                    height: g.height,
                    linear,
                    srgb,
                    frame_ms: 0.0,
                };
                Ok(scene_row(
                    name,
                    &scene::compare(&g, &image, &cpu),
                    "dawn",
                    adapter,
                ))
            }));
        wgpu
    }
}

/// Why Dawn gave no rows: not set up here (a skip, said clearly), or it
/// ran and a job failed (a failure of the run).
enum NoDawn {
    Skipped(String),
    Failed(String),
}

/// Runs the jobs on Dawn: its rows, or why there are none.
fn run_dawn(root: &Path, jobs: Jobs) -> Result<Vec<Row>, NoDawn> {
    let mesa = std::env::var_os("LIGHTING_DAWN_MESA")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target/mesa25"));
    let icd = mesa.join("lvp.json");
    if !icd.exists() {
        return Err(NoDawn::Skipped(format!(
            "no Mesa 25 lavapipe at {} (Dawn refuses Mesa 22's): run `bash tools/webgpu/setup-mesa.sh`",
            mesa.display()
        )));
    }
    if !root.join("tools/webgpu/node_modules/webgpu").exists() {
        return Err(NoDawn::Skipped(
            "the webgpu npm package is not installed: run `npm ci --prefix tools/webgpu`".into(),
        ));
    }
    std::fs::write(
        jobs.dir.join("manifest.json"),
        format!("{{\"jobs\": [\n{}\n]}}\n", jobs.manifest.join(",\n")),
    )
    .map_err(|e| NoDawn::Failed(e.to_string()))?;
    let out = Command::new("node")
        .arg(root.join("tools/webgpu/run.mjs"))
        .arg(&jobs.dir)
        .env("VK_ICD_FILENAMES", &icd)
        .env("LD_LIBRARY_PATH", mesa.join("usr/lib/x86_64-linux-gnu"))
        .output()
        .map_err(|e| NoDawn::Skipped(format!("node could not be started: {e}")))?;
    let stderr = String::from_utf8_lossy(&out.stderr).trim().to_string();
    match out.status.code() {
        Some(0) => {}
        // run.mjs: Dawn offers no adapter on this machine.
        Some(2) => return Err(NoDawn::Skipped(format!("Dawn got no adapter: {stderr}"))),
        code => {
            return Err(NoDawn::Failed(format!(
                "Dawn's runner failed (exit {code:?}): {stderr}"
            )))
        }
    }
    let result = std::fs::read_to_string(jobs.dir.join("result.json"))
        .map_err(|e| NoDawn::Failed(e.to_string()))?;
    // A job that raised an error on Dawn is a failure of the run.
    if result.contains("\"error\": \"") {
        return Err(NoDawn::Failed(format!(
            "jobs failed on Dawn: {stderr} (see {})",
            jobs.dir.join("result.json").display()
        )));
    }
    let adapter = result
        .split("\"adapter\": \"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or("Dawn")
        .to_string();
    let mut rows = Vec::new();
    for (id, check) in jobs.checks.into_iter().enumerate() {
        let bytes = std::fs::read(jobs.dir.join(format!("{id}.out.bin"))).map_err(|e| {
            NoDawn::Failed(format!(
                "job {id}: no result from Dawn ({e}); see {}",
                jobs.dir.join("result.json").display()
            ))
        })?;
        rows.push(check(&bytes, &adapter).map_err(|e| NoDawn::Failed(format!("job {id}: {e}")))?);
    }
    Ok(rows)
}

fn main() {
    lighting_examples::quiet_mesa();
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| {
            a.parse()
                .expect("N: a number of inputs per kernel and domain")
        })
        .unwrap_or(200);
    let root = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace")
        .canonicalize()
        .expect("the workspace");
    let out_dir = root.join("target/second-implementation");
    let dir = out_dir.join("jobs");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create target/second-implementation/jobs");
    let ctx = GpuContext::new().expect("a GPU adapter for wgpu");
    let mut jobs = Jobs {
        dir,
        manifest: Vec::new(),
        checks: Vec::new(),
    };
    let mut rows = Vec::new();
    let bar = ProgressBar::new(lighting_core::domains::LIGHT_KERNELS as u64 * 3 + 2).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} wgpu: {msg}")
            .expect("a progress template"),
    );
    macro_rules! all {
        ($( $kernel:ident => $gen:path ),* $(,)?) => {
            $(
                for d in Domain::ALL {
                    bar.set_message(stringify!($kernel));
                    rows.push(jobs.kernel(&ctx, k::$kernel, d, $gen(d, n)));
                    bar.inc(1);
                }
            )*
        };
    }
    lighting_core::with_light_kernels!(all!());
    let s: &'static scene::Scene = Box::leak(Box::new(presets::default_scene()));
    let (w, h) = (64, 48);
    for (name, shading) in [
        ("scene: default, specialised", Shading::of_scene(s)),
        ("scene: default, general", Shading::general(s)),
    ] {
        bar.set_message(name);
        let g = GBuffer::of(s, w, h).expect("a G-buffer");
        rows.push(jobs.scene(&ctx, name, shading.expect("the default scene's shading"), g));
        bar.inc(1);
    }
    bar.finish_and_clear();
    eprintln!(
        "Dawn: {} jobs through tools/webgpu/run.mjs ...",
        jobs.checks.len()
    );
    let dawn = run_dawn(&root, jobs);
    let skipped = match dawn {
        Ok(d) => {
            rows.extend(d);
            None
        }
        Err(NoDawn::Skipped(why)) => {
            eprintln!("Dawn skipped: {why}");
            Some(why)
        }
        Err(NoDawn::Failed(why)) => {
            eprintln!("second_implementation: {why}");
            std::process::exit(1);
        }
    };
    rows.sort_by(|a, b| {
        (&a.kernel, &a.domain, a.implementation).cmp(&(&b.kernel, &b.domain, b.implementation))
    });
    let json_rows: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "    {{\"kernel\": {}, \"domain\": {}, \"implementation\": {}, \"adapter\": {}, \"lanes\": {}, \"bounded\": {}, \"ambiguous\": {}, \"out_of_domain\": {}, \"outside\": {}, \"gpu_cpu_max_ulp\": {}, \"gpu_cpu_p99_ulp\": {}}}",
                json_str(&r.kernel),
                json_str(&r.domain),
                json_str(r.implementation),
                json_str(&r.adapter),
                r.lanes,
                r.bounded,
                r.ambiguous,
                r.out_of_domain,
                r.outside,
                num(r.gpu_cpu_max_ulp),
                num(r.gpu_cpu_p99_ulp)
            )
        })
        .collect();
    let report = format!(
        "{{\n  \"inputs_per_domain\": {n},\n  \"dawn_skipped\": {},\n  \"legend\": {},\n  \"rows\": [\n{}\n  ]\n}}\n",
        skipped.as_deref().map_or("null".to_string(), json_str),
        json_str("one row per kernel (or scene shader), domain and implementation; lanes: result lanes (scenes: surface pixels x 3); bounded, ambiguous, out_of_domain: inputs (scenes: pixels) held to a derived bound, not held for an ambiguous input, outside WGSL's accuracy domain; outside: lanes beyond their bound (must be 0); gpu_cpu_*_ulp: ULP between the implementation's result and the CPU's"),
        json_rows.join(",\n")
    );
    std::fs::write(out_dir.join("report.json"), report).expect("write report.json");
    let mut table = String::from(
        "| kernel | domain | implementation | lanes | bounded | ambiguous | out of domain | outside | GPU-CPU max ULP | p99 ULP |\n|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n",
    );
    for r in &rows {
        table.push_str(&format!(
            "| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.kernel.trim_start_matches("light::"),
            r.domain,
            r.implementation,
            r.lanes,
            r.bounded,
            r.ambiguous,
            r.out_of_domain,
            r.outside,
            parity::format_ulps(r.gpu_cpu_max_ulp),
            parity::format_ulps(r.gpu_cpu_p99_ulp)
        ));
    }
    std::fs::write(out_dir.join("table.md"), &table).expect("write table.md");
    let adapters: std::collections::BTreeSet<(&str, &str)> = rows
        .iter()
        .map(|r| (r.implementation, r.adapter.as_str()))
        .collect();
    for (i, a) in adapters {
        println!("{i}: {a}");
    }
    let outside: usize = rows.iter().map(|r| r.outside).sum();
    let dawn_rows = rows.iter().filter(|r| r.implementation == "dawn").count();
    println!(
        "{} rows ({dawn_rows} on Dawn), {outside} lanes outside their bound; wrote {}",
        rows.len(),
        out_dir.join("report.json").display()
    );
    if outside > 0 {
        for r in rows.iter().filter(|r| r.outside > 0) {
            eprintln!(
                "outside: {} on {} ({}): {} lanes",
                r.kernel, r.domain, r.implementation, r.outside
            );
        }
        std::process::exit(1);
    }
}
