//! Measuring a family: errors through the twins, costs by differential
//! timing on the GPU and the CPU.

use std::hint::black_box;
use std::time::Instant;

use crate::gpu::{GpuContext, GpuError};
use crate::parity::{self, ulps_from_reference};
use crate::value::{CallShape, GpuArgs, GpuValue, Lane};
use crate::Kernel;

/// Variants of one formula (kernels of the same signature) and the input
/// domains to measure them on. The first variant is the baseline unless
/// [`Family::baseline`] says otherwise.
pub struct Family<A: GpuArgs, O: GpuValue> {
    pub name: String,
    pub variants: Vec<Kernel<A, O>>,
    pub baseline: usize,
    pub domains: Vec<(String, Vec<A>)>,
}

impl<A: GpuArgs, O: GpuValue> Family<A, O> {
    pub fn new(name: &str, variants: Vec<Kernel<A, O>>) -> Self {
        Family {
            name: name.to_string(),
            variants,
            baseline: 0,
            domains: Vec::new(),
        }
    }

    /// Adds an input domain (lighting-core's generators in
    /// [`crate::domains`], or your own inputs).
    pub fn domain(mut self, name: &str, inputs: Vec<A>) -> Self {
        self.domains.push((name.to_string(), inputs));
        self
    }

    /// Marks variant `index` as the baseline costs are compared with.
    pub fn baseline(mut self, index: usize) -> Self {
        // An index past the last variant keeps the first.
        self.baseline = if index < self.variants.len() {
            index
        } else {
            0
        };
        self
    }
}

/// A family of any signature, as [`run`] takes it.
pub trait Runnable {
    fn rows(&self, ctx: &GpuContext, progress: &dyn Fn(&str)) -> Result<Vec<Row>, GpuError>;
    fn steps(&self) -> usize;
}

/// Error of one side against the f64 twin, over every lane where the f64
/// twin is finite. A lane that is infinite there counts as its distance
/// from the f64 result rounded to f32 in f32's ordering (infinity where
/// the result is 1 is 2^30 ULPs, 30 bits), a NaN lane as 2^32 ULPs (32
/// bits, more than any f32 can be wrong): a variant that overflows is
/// never reported as exact.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorStats {
    pub ulp_p50: f64,
    pub ulp_p99: f64,
    pub ulp_max: f64,
    /// `log2(1 + ULP)`, mean and max: bits of error, as Herbie reports it.
    pub bits_mean: f64,
    pub bits_max: f64,
    /// Lanes that are NaN or infinite where f64 is finite.
    pub non_finite: usize,
}

/// The ULPs of a NaN or infinite lane `x` against a finite f64 result
/// (see [`ErrorStats`]).
fn non_finite_ulps(x: f64, reference: f64) -> f64 {
    if x.is_nan() {
        return 2f64.powi(32);
    }
    parity::ulp_distance(x as f32, reference as f32) as f64
}

fn stats(mut ulps: Vec<f64>, non_finite: usize) -> ErrorStats {
    ulps.sort_by(|a, b| a.total_cmp(b));
    let n = ulps.len();
    if n == 0 {
        return ErrorStats {
            non_finite,
            ..Default::default()
        };
    }
    let at = |q: f64| ulps[((n as f64 * q).ceil() as usize).clamp(1, n) - 1];
    let bits: Vec<f64> = ulps.iter().map(|u| (1.0 + u).log2()).collect();
    ErrorStats {
        ulp_p50: at(0.5),
        ulp_p99: at(0.99),
        ulp_max: ulps[n - 1],
        bits_mean: bits.iter().sum::<f64>() / n as f64,
        bits_max: bits.iter().copied().fold(0.0, f64::max),
        non_finite,
    }
}

/// One variant on one domain.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    pub family: String,
    pub variant: String,
    pub baseline: bool,
    pub domain: String,
    pub inputs: usize,
    /// Nanoseconds per evaluation, the harness subtracted (0 when the
    /// function costs less than the method resolves: on lavapipe a few
    /// operations hide behind the loop's loads).
    pub cpu_ns: f64,
    pub gpu_ns: f64,
    /// Cost relative to the family's baseline on the same domain.
    pub cpu_ratio: f64,
    pub gpu_ratio: f64,
    pub cpu: ErrorStats,
    pub gpu: ErrorStats,
    pub bounded: usize,
    pub ambiguous: usize,
    pub out_of_domain: usize,
    /// On the Pareto front of (cost, mean bits of error) of its family and
    /// domain, CPU and GPU separately.
    pub pareto_cpu: bool,
    pub pareto_gpu: bool,
    /// Where the CPU's error comes from: the operations whose own rounding
    /// costs the most bits ([`crate::attribution`]), at most three.
    pub errors_at: Vec<crate::attribution::SiteError>,
}

/// The calibration row: `work_4` does four times the loop of `work_1`.
#[derive(Clone, Debug, PartialEq)]
pub struct Calibration {
    pub cpu_ratio: f64,
    pub gpu_ratio: f64,
    /// Both ratios within 2x to 8x.
    pub ok: bool,
}

/// Everything [`run`] measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    pub adapter: String,
    pub gpu_method: String,
    pub cpu_method: String,
    /// The commit, from the `LIGHTING_COMMIT` or `GITHUB_SHA` variables,
    /// else `git rev-parse HEAD` where git answers.
    pub commit: Option<String>,
    pub rows: Vec<Row>,
    pub calibration: Calibration,
}

#[crate::light_model(twins)]
mod calibration {
    /// 128 dependent multiply-adds.
    pub fn work_1(x: f32) -> f32 {
        let mut y = x;
        for _ in 0..128 {
            y = y * 0.999 + 0.001;
        }
        y
    }

    /// 512 dependent multiply-adds: four times `work_1`.
    pub fn work_4(x: f32) -> f32 {
        let mut y = x;
        for _ in 0..512 {
            y = y * 0.999 + 0.001;
        }
        y
    }
}

/// CPU nanoseconds per evaluation: rounds of at least 2 ms, the same loop
/// calling a function of the same parameters that does no work
/// ([`CallShape::noop`]: the loop, the reads, the indirect call) subtracted,
/// median of 5.
fn cpu_ns<A: CallShape, O: GpuValue>(k: &Kernel<A, O>, inputs: &[A]) -> f64 {
    // Both through a pointer the compiler cannot see through: the same
    // call either way.
    let (f, noop) = (black_box(k.cpu), black_box(A::noop()));
    let time = |call: bool, reps: usize| {
        let t = Instant::now();
        for _ in 0..reps {
            for a in inputs {
                if call {
                    black_box(A::call(f, black_box(*a)));
                } else {
                    black_box(A::call(noop, black_box(*a)));
                }
            }
        }
        t.elapsed().as_secs_f64()
    };
    let mut reps = 1;
    while time(true, reps) < 2e-3 && reps < 1 << 20 {
        reps *= 2;
    }
    let mut samples: Vec<f64> = (0..5)
        .map(|_| (time(true, reps) - time(false, reps)).max(0.0))
        .collect();
    samples.sort_by(|a, b| a.total_cmp(b));
    samples[2] * 1e9 / (reps * inputs.len()) as f64
}

/// GPU nanoseconds per evaluation by differential timing: the benchmark
/// entry with the call minus without, repetitions doubled until a dispatch
/// takes 20 ms, rounds repeated until two agree within 15 % (at most 6).
fn gpu_ns<A: GpuArgs, O: GpuValue>(
    ctx: &GpuContext,
    k: &Kernel<A, O>,
    inputs: &[A],
) -> Result<f64, GpuError> {
    let n = inputs.len().min(ctx.max_items_per_dispatch(k)).min(1 << 16);
    let inputs = &inputs[..n];
    let mut reps = 8u32;
    while ctx.time_kernel(k, inputs, reps, true, 1)? < 20.0 && reps < 1 << 14 {
        reps *= 2;
    }
    let mut last: Option<f64> = None;
    let mut value = 0.0;
    for _ in 0..6 {
        let with = ctx.time_kernel(k, inputs, reps, true, 3)?;
        let without = ctx.time_kernel(k, inputs, reps, false, 3)?;
        value = (with - without).max(0.0) * 1e6 / (reps as f64 * n as f64);
        if let Some(l) = last {
            if (value - l).abs() <= 0.15 * value.max(l) {
                break;
            }
        }
        last = Some(value);
    }
    Ok(value)
}

fn errors<A: GpuArgs, O: GpuValue>(
    ctx: &GpuContext,
    k: &Kernel<A, O>,
    inputs: &[A],
) -> Result<(ErrorStats, ErrorStats, parity::ParityReport), GpuError> {
    let Some(reference) = k.reference else {
        return Err(GpuError::NoTwins {
            kernel: format!("{}::{}", k.module, k.name),
        });
    };
    let gpu = ctx.eval(k, inputs)?;
    // The parity counts first, from the same GPU results: they run the CPU
    // function under `catch_unwind`, so a model that panics on an input
    // (integer overflow in a debug build, an index out of bounds) is this
    // call's typed error, `GpuError::CpuPanicked`, before the loop below
    // calls it again.
    let p = parity::check_outputs(ctx.adapter_name(), k, inputs, &gpu)?;
    let (mut cu, mut gu) = (Vec::new(), Vec::new());
    let (mut cn, mut gn) = (0, 0);
    let (mut cl, mut gl, mut fl) = (Vec::new(), Vec::new(), Vec::new());
    for (a, g) in inputs.iter().zip(&gpu) {
        cl.clear();
        gl.clear();
        fl.clear();
        // The f64 twin evaluates other values and may panic where the f32
        // function does not (an index computed in f64 one past the end):
        // that input has no reference and is left out, as in `parity`.
        let wide = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            A::call_wide(reference, a.widen())
        }));
        let Ok(wide) = wide else {
            continue;
        };
        let c = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| A::call(k.cpu, *a)))
            .map_err(|payload| GpuError::CpuPanicked {
                kernel: format!("{}::{}", k.module, k.name),
                input: format!("{a:?}"),
                message: parity::panic_message(payload),
            })?;
        c.lanes(&mut cl);
        g.lanes(&mut gl);
        O::wide_lanes(&wide, &mut fl);
        for ((c, g), f) in cl.iter().zip(&gl).zip(&fl) {
            if !f.is_finite() {
                continue;
            }
            let v = |l: &Lane| match l {
                Lane::F32(x) => *x as f64,
                Lane::Int(i) => *i as f64,
                Lane::Bool(b) => *b as u8 as f64,
            };
            let (cv, gv) = (v(c), v(g));
            if cv.is_finite() {
                cu.push(ulps_from_reference(cv, *f));
            } else {
                cu.push(non_finite_ulps(cv, *f));
                cn += 1;
            }
            if gv.is_finite() {
                gu.push(ulps_from_reference(gv, *f));
            } else {
                gu.push(non_finite_ulps(gv, *f));
                gn += 1;
            }
        }
    }
    Ok((stats(cu, cn), stats(gu, gn), p))
}

impl<A: CallShape, O: GpuValue> Runnable for Family<A, O> {
    fn steps(&self) -> usize {
        self.variants.len() * self.domains.len()
    }

    fn rows(&self, ctx: &GpuContext, progress: &dyn Fn(&str)) -> Result<Vec<Row>, GpuError> {
        let mut rows = Vec::new();
        for (dname, inputs) in &self.domains {
            if inputs.is_empty() {
                return Err(GpuError::NoItems {
                    kernel: format!("domain `{dname}` of family `{}`", self.name),
                });
            }
            let mut here = Vec::new();
            for (vi, k) in self.variants.iter().enumerate() {
                progress(&format!("{} / {} / {}", self.name, k.name, dname));
                let (cpu, gpu, p) = errors(ctx, k, inputs)?;
                let mut errors_at = crate::attribution::attribute(k, inputs)?.sites;
                errors_at.truncate(3);
                here.push(Row {
                    family: self.name.clone(),
                    variant: k.name.to_string(),
                    baseline: vi == self.baseline,
                    domain: dname.clone(),
                    inputs: inputs.len(),
                    cpu_ns: cpu_ns(k, inputs),
                    gpu_ns: gpu_ns(ctx, k, inputs)?,
                    cpu_ratio: 1.0,
                    gpu_ratio: 1.0,
                    cpu,
                    gpu,
                    bounded: p.bounded,
                    ambiguous: p.ambiguous,
                    out_of_domain: p.out_of_domain,
                    pareto_cpu: false,
                    pareto_gpu: false,
                    errors_at,
                });
            }
            let base = here.get(self.baseline).map(|r| (r.cpu_ns, r.gpu_ns));
            if let Some((bc, bg)) = base {
                for r in &mut here {
                    // A cost below the method's resolution measures 0: its
                    // ratios are then unknown (NaN), the baseline's own 1.
                    let ratio = |x: f64, base: f64| {
                        if x > 0.0 && base > 0.0 {
                            x / base
                        } else {
                            f64::NAN
                        }
                    };
                    r.cpu_ratio = if r.baseline { 1.0 } else { ratio(r.cpu_ns, bc) };
                    r.gpu_ratio = if r.baseline { 1.0 } else { ratio(r.gpu_ns, bg) };
                }
            }
            // A cost of 0 is below what the method resolves: unknown, as
            // in the ratios, so neither on the front nor pushing others
            // off it.
            let known = |ns: f64| if ns > 0.0 { ns } else { f64::NAN };
            let front_cpu = super::pareto(
                &here
                    .iter()
                    .map(|r| (known(r.cpu_ns), r.cpu.bits_mean))
                    .collect::<Vec<_>>(),
            );
            let front_gpu = super::pareto(
                &here
                    .iter()
                    .map(|r| (known(r.gpu_ns), r.gpu.bits_mean))
                    .collect::<Vec<_>>(),
            );
            for (r, (c, g)) in here.iter_mut().zip(front_cpu.into_iter().zip(front_gpu)) {
                r.pareto_cpu = c;
                r.pareto_gpu = g;
            }
            rows.extend(here);
        }
        Ok(rows)
    }
}

fn commit() -> Option<String> {
    for v in ["LIGHTING_COMMIT", "GITHUB_SHA"] {
        if let Ok(c) = std::env::var(v) {
            if !c.is_empty() {
                return Some(c);
            }
        }
    }
    let out = std::process::Command::new("git")
        .args(["rev-parse", "HEAD"])
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// Measures every family, then the calibration row. `progress` is called
/// once per variant and domain, with what is being measured.
pub fn run(
    ctx: &GpuContext,
    families: &[&dyn Runnable],
    progress: &dyn Fn(&str),
) -> Result<Report, GpuError> {
    if cfg!(debug_assertions) {
        eprintln!(
            "lighting-core: report::run in a debug build times unoptimised CPU code; \
             run it with --release for costs a release build has"
        );
    }
    let mut rows = Vec::new();
    for f in families {
        rows.extend(f.rows(ctx, progress)?);
    }
    progress("calibration");
    let inputs: Vec<(f32,)> = (0..4096).map(|i| (i as f32 / 4096.0,)).collect();
    let c1 = cpu_ns(&calibration::kernels::work_1, &inputs);
    let c4 = cpu_ns(&calibration::kernels::work_4, &inputs);
    let g1 = gpu_ns(ctx, &calibration::kernels::work_1, &inputs)?;
    let g4 = gpu_ns(ctx, &calibration::kernels::work_4, &inputs)?;
    let (cpu_ratio, gpu_ratio) = (c4 / c1, g4 / g1);
    let ok = (2.0..=8.0).contains(&cpu_ratio) && (2.0..=8.0).contains(&gpu_ratio);
    Ok(Report {
        adapter: ctx.describe(),
        gpu_method: format!(
            "differential timing: each kernel's benchmark entry evaluates the function `reps` \
             times per invocation on distinct inputs ((i + 7919 r) mod n), folding every result \
             word into one output word; the same loop without the call is subtracted; each \
             dispatch timed by {}, repetitions doubled until a dispatch takes 20 ms, the least \
             of 3 dispatches, rounds until two agree within 15 %",
            ctx.timing().describe()
        ),
        cpu_method: format!(
            "the CPU function over the domain's inputs through black_box, rounds of at least 2 \
             ms, minus the same loop calling a function of the same parameters that does no \
             work (the loop, the reads and the call), median of 5{}",
            if cfg!(debug_assertions) {
                " (a debug build: unoptimised code, not a release build's costs)"
            } else {
                ""
            }
        ),
        commit: commit(),
        rows,
        calibration: Calibration {
            cpu_ratio,
            gpu_ratio,
            ok,
        },
    })
}

/// `s` as a JSON string (quotes, backslashes and control characters escaped).
///
/// ```
/// assert_eq!(lighting_core::report::json_str("a\"b\n"), r#""a\"b\u000a""#);
/// ```
pub fn json_str(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// `x` as a JSON number, `null` where it is NaN or infinite (JSON has neither).
pub fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        "null".to_string()
    }
}

fn err_json(e: &ErrorStats) -> String {
    format!(
        "{{\"ulp_p50\": {}, \"ulp_p99\": {}, \"ulp_max\": {}, \"bits_mean\": {}, \"bits_max\": {}, \"non_finite\": {}}}",
        num(e.ulp_p50),
        num(e.ulp_p99),
        num(e.ulp_max),
        num(e.bits_mean),
        num(e.bits_max),
        e.non_finite
    )
}

impl Report {
    /// Every figure as JSON (`report.json`).
    pub fn to_json(&self) -> String {
        let rows: Vec<String> = self
            .rows
            .iter()
            .map(|r| {
                format!(
                    "    {{\"family\": {}, \"variant\": {}, \"baseline\": {}, \"domain\": {}, \"inputs\": {}, \
                     \"cpu_ns\": {}, \"gpu_ns\": {}, \"cpu_ratio\": {}, \"gpu_ratio\": {}, \"cpu\": {}, \"gpu\": {}, \
                     \"bounded\": {}, \"ambiguous\": {}, \"out_of_domain\": {}, \"pareto_cpu\": {}, \"pareto_gpu\": {}, \"errors_at\": [{}]}}",
                    json_str(&r.family),
                    json_str(&r.variant),
                    r.baseline,
                    json_str(&r.domain),
                    r.inputs,
                    num(r.cpu_ns),
                    num(r.gpu_ns),
                    num(r.cpu_ratio),
                    num(r.gpu_ratio),
                    err_json(&r.cpu),
                    err_json(&r.gpu),
                    r.bounded,
                    r.ambiguous,
                    r.out_of_domain,
                    r.pareto_cpu,
                    r.pareto_gpu,
                    r.errors_at
                        .iter()
                        .map(|e| format!(
                            "{{\"file\": {}, \"line\": {}, \"column\": {}, \"share\": {}, \"mean_bits\": {}}}",
                            json_str(e.site.file),
                            e.site.line,
                            e.site.column,
                            num(e.share),
                            num(e.mean_bits)
                        ))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
            .collect();
        format!(
            "{{\n  \"adapter\": {},\n  \"gpu_method\": {},\n  \"cpu_method\": {},\n  \"commit\": {},\n  \
             \"calibration\": {{\"cpu_ratio\": {}, \"gpu_ratio\": {}, \"ok\": {}}},\n  \"rows\": [\n{}\n  ]\n}}\n",
            json_str(&self.adapter),
            json_str(&self.gpu_method),
            json_str(&self.cpu_method),
            self.commit.as_deref().map_or("null".to_string(), json_str),
            num(self.calibration.cpu_ratio),
            num(self.calibration.gpu_ratio),
            self.calibration.ok,
            rows.join(",\n")
        )
    }

    /// The table (`table.md`), with the method and the calibration.
    pub fn to_markdown(&self) -> String {
        let f = parity::format_ulps;
        let mut s = format!(
            "Adapter: {}. GPU cost: {}. CPU cost: {}.\n\n",
            self.adapter, self.gpu_method, self.cpu_method
        );
        s.push_str(&format!(
            "Calibration (a kernel with 4x the work of another): CPU {:.2}x, GPU {:.2}x: {}\n\n",
            self.calibration.cpu_ratio,
            self.calibration.gpu_ratio,
            if self.calibration.ok {
                "the cost method resolves it"
            } else {
                "THE COST METHOD FAILED: a 4x kernel did not measure between 2x and 8x, so the costs below are not trustworthy"
            }
        ));
        s.push_str("| family | variant | domain | CPU ns/eval | CPU vs base | GPU ns/eval | GPU vs base | CPU ULP p50 / p99 / max | GPU ULP p50 / p99 / max | CPU bits mean / max | GPU bits mean / max | non-finite CPU / GPU | bounded / ambiguous / out of domain | Pareto CPU / GPU | CPU error mostly at |\n");
        s.push_str("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n");
        // Names are the user's: a `|`, a backtick or a line break would
        // break the table.
        let cell = |t: &str| -> String {
            t.chars()
                .map(|c| match c {
                    '\n' | '\r' => ' ',
                    '`' => '\'',
                    c => c,
                })
                .collect::<String>()
                .replace('|', "\\|")
        };
        for r in &self.rows {
            s.push_str(&format!(
                "| {} | `{}`{} | {} | {:.2} | {} | {:.3} | {} | {} / {} / {} | {} / {} / {} | {:.2} / {:.1} | {:.2} / {:.1} | {} / {} | {} / {} / {} of {} | {} / {} | {} |\n",
                cell(&r.family),
                cell(&r.variant),
                if r.baseline { " (base)" } else { "" },
                cell(&r.domain),
                r.cpu_ns,
                ratio_cell(r.cpu_ratio),
                r.gpu_ns,
                ratio_cell(r.gpu_ratio),
                f(r.cpu.ulp_p50),
                f(r.cpu.ulp_p99),
                f(r.cpu.ulp_max),
                f(r.gpu.ulp_p50),
                f(r.gpu.ulp_p99),
                f(r.gpu.ulp_max),
                r.cpu.bits_mean,
                r.cpu.bits_max,
                r.gpu.bits_mean,
                r.gpu.bits_max,
                r.cpu.non_finite,
                r.gpu.non_finite,
                r.bounded,
                r.ambiguous,
                r.out_of_domain,
                r.inputs,
                if r.pareto_cpu { "yes" } else { "-" },
                if r.pareto_gpu { "yes" } else { "-" },
                r.errors_at
                    .first()
                    .map(|e| format!(
                        "{}:{}:{} ({:.0} %)",
                        cell(e.site.file.rsplit('/').next().unwrap_or(e.site.file)),
                        e.site.line,
                        e.site.column,
                        100.0 * e.share
                    ))
                    .unwrap_or_else(|| "-".to_string()),
            ));
        }
        if self
            .rows
            .iter()
            .any(|r| !r.cpu_ratio.is_finite() || !r.gpu_ratio.is_finite())
        {
            s.push_str(
                "\n`-` in a \"vs base\" column: the variant's or the baseline's cost was below \
                 what the cost method resolves (it measured 0 ns), so their ratio is unknown; \
                 such a variant is on no Pareto front and pushes none off it.\n",
            );
        }
        s
    }
}

/// A cost ratio as the table shows it: `1.23x`, or `-` where it is unknown.
fn ratio_cell(r: f64) -> String {
    if r.is_finite() {
        format!("{r:.2}x")
    } else {
        "-".to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::{Calibration, ErrorStats, Report, Row};

    #[test]
    fn user_names_cannot_break_the_markdown_table() {
        let row = Row {
            family: "a | b\nc".to_string(),
            variant: "x`y".to_string(),
            baseline: false,
            domain: "d|\r".to_string(),
            inputs: 1,
            cpu_ns: 1.0,
            gpu_ns: 1.0,
            cpu_ratio: 1.0,
            gpu_ratio: 1.0,
            cpu: ErrorStats::default(),
            gpu: ErrorStats::default(),
            bounded: 1,
            ambiguous: 0,
            out_of_domain: 0,
            pareto_cpu: true,
            pareto_gpu: true,
            errors_at: Vec::new(),
        };
        let r = Report {
            adapter: "test".to_string(),
            gpu_method: String::new(),
            cpu_method: String::new(),
            commit: None,
            rows: vec![row],
            calibration: Calibration {
                cpu_ratio: 4.0,
                gpu_ratio: 4.0,
                ok: true,
            },
        };
        let md = r.to_markdown();
        let line = md
            .lines()
            .find(|l| l.contains("x'y"))
            .expect("the row, on one line");
        // The row has as many unescaped cell separators as the header.
        let header = md.lines().find(|l| l.starts_with("| family")).unwrap();
        let cells = |l: &str| l.replace("\\|", "").matches('|').count();
        assert_eq!(cells(line), cells(header), "{line}");
        assert!(
            line.contains("a \\| b c") && line.contains("d\\|"),
            "{line}"
        );
    }
}
