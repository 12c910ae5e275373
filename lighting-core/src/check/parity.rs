//! CPU-vs-GPU parity: one source, one answer, measured.
//!
//! [`check`] evaluates a kernel's function three ways over the same inputs
//! (the CPU f32 function, the GPU through wgpu, the f64 twin) and measures
//! each pair: ULP distance (max, p99, mean), largest absolute and relative
//! error, and the worst input. Every lane is also checked against its own
//! acceptance interval from the error-bound twin ([`crate::bound`]): bounds
//! derived from the WGSL accuracy rules of the operations the function uses,
//! per input, not a fixed epsilon.
//!
//! ```
//! # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
//! use lighting_core::{gpu::GpuContext, light_model, parity};
//!
//! #[light_model]
//! mod falloff {
//!     pub fn attenuation(d: f32, c: f32, l: f32, q: f32) -> f32 { 1.0 / (q * d * d + l * d + c) }
//! }
//!
//! let ctx = GpuContext::new()?;
//! let args: Vec<_> = (0..100).map(|i| (i as f32, 1.0, 0.09, 0.032)).collect();
//! let report = parity::check(&ctx, falloff::kernels::attenuation, &args)?;
//! println!("{report}");
//! assert!(report.within_bounds(), "{}", report.failure_message());
//! # Ok::<(), lighting_core::gpu::GpuError>(())
//! ```

use std::fmt;

use crate::bound::{self, B};
use crate::gpu::{GpuContext, GpuError};
use crate::items::KernelRef;
use crate::value::{GpuArgs, GpuValue, Lane};

/// Statistics of one pair of evaluations (e.g. CPU against GPU).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PairStats {
    /// Largest ULP distance (f32 ULPs at the second value; integers: the difference).
    pub max_ulp: f64,
    pub p99_ulp: f64,
    pub mean_ulp: f64,
    pub max_abs: f64,
    pub max_rel: f64,
    /// Index (into the inputs) of the largest ULP distance.
    pub worst_index: Option<usize>,
    /// The result lane of the largest ULP distance (0 for a scalar; `x y z w`
    /// for a vector; struct fields in declaration order, lane by lane).
    pub worst_lane: usize,
    /// The worst input, as `Debug` prints it.
    pub worst_input: String,
    /// Lanes whose difference exceeds the derived bound.
    pub outside_bound: usize,
    /// Largest ratio of difference to derived bound (<= 1 means inside).
    pub worst_bound_ratio: f64,
    /// Lanes left out of the ULP figures (max, p99, mean) because a GPU
    /// value, or the value it is held against, is below 2^-126, where the
    /// GPU may flush it to zero (WGSL allows it): a flushed 2.7e-38 is
    /// 1.8e7 ULP of f32 from 0. Their difference is still held to the bound.
    pub flushable: usize,
}

/// A lane whose difference exceeds its derived bound.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    pub pair: &'static str,
    pub index: usize,
    pub lane: usize,
    pub input: String,
    pub cpu: f64,
    pub gpu: f64,
    pub reference: f64,
    pub bound: f64,
}

/// What [`check`] measured.
#[derive(Clone, Debug, PartialEq)]
pub struct ParityReport {
    pub kernel: String,
    pub adapter: String,
    /// Inputs evaluated.
    pub inputs: usize,
    /// Lanes compared (inputs times result lanes).
    pub lanes: usize,
    pub cpu_vs_gpu: PairStats,
    pub cpu_vs_f64: PairStats,
    pub gpu_vs_f64: PairStats,
    /// Inputs near a branch or discontinuity, where the CPU and the GPU may
    /// legitimately differ: measured, but not held to a bound.
    pub ambiguous: usize,
    /// Inputs outside an operation's WGSL accuracy domain (f32 overflow,
    /// division by a tiny or zero value, `pow` of a non-positive base...).
    pub out_of_domain: usize,
    /// Inputs held to their derived bounds (neither ambiguous nor out of
    /// domain).
    pub bounded: usize,
    /// Lanes where some evaluation is NaN or infinite.
    pub non_finite: usize,
    /// The first lanes outside their bound (at most 8).
    pub violations: Vec<Violation>,
    /// Why inputs were not held to a bound: each operation and source line
    /// that made an input ambiguous or out of domain, with how many inputs
    /// it concerned, most frequent first.
    pub unbounded: Vec<Unbounded>,
    /// The strict tier, reported beside the derived bounds and not
    /// asserted: float lanes where the GPU is more than [`STRICT_ULPS`]
    /// farther from the correctly rounded f64 reference than the CPU is.
    /// The WGSL bounds allow some of this (sin and cos carry an absolute
    /// 2^-11, meaningless near zero); a wrong translation shows up here even
    /// where the specification would accept it.
    pub strict_outside: usize,
    /// The worst lane of the strict tier: input index, GPU ULPs from f64,
    /// the input.
    pub strict_worst: Option<(usize, f64, String)>,
}

/// The strict tier's allowance: ULPs of f32 beyond the CPU's own distance
/// from the f64 reference.
pub const STRICT_ULPS: f64 = 8.0;

/// One cause of inputs not being held to a bound: the first flag an input
/// raised (what came after it, such as the division by the zero length a
/// `sqrt(0)` flagged, is its consequence), with how many inputs it
/// concerned, the first of them, and how many further flags those inputs
/// raised after it.
#[derive(Clone, Debug, PartialEq)]
pub struct Unbounded {
    pub reason: bound::Reason,
    pub inputs: usize,
    pub first_index: usize,
    pub first_input: String,
    /// Further distinct flags raised after the cause, over those inputs.
    pub consequences: usize,
}

impl ParityReport {
    /// No bounded lane exceeded its derived bound.
    pub fn within_bounds(&self) -> bool {
        self.cpu_vs_gpu.outside_bound == 0
            && self.cpu_vs_f64.outside_bound == 0
            && self.gpu_vs_f64.outside_bound == 0
    }

    /// A message naming the kernel, the adapter, the input and the three values.
    pub fn failure_message(&self) -> String {
        let mut s = format!(
            "parity of `{}` on `{}` failed: {} lane(s) outside their derived bounds\n",
            self.kernel,
            self.adapter,
            self.cpu_vs_gpu.outside_bound
                + self.cpu_vs_f64.outside_bound
                + self.gpu_vs_f64.outside_bound
        );
        for v in &self.violations {
            s.push_str(&format!(
                "  {}: input #{} {} lane {}: cpu {:e}, gpu {:e}, f64 {:e}; allowed difference {:e}\n",
                v.pair, v.index, v.input, v.lane, v.cpu, v.gpu, v.reference, v.bound
            ));
        }
        s
    }

    /// Panics with [`ParityReport::failure_message`] unless within bounds.
    pub fn assert_within_bounds(&self) {
        assert!(self.within_bounds(), "{}", self.failure_message());
    }
}

impl fmt::Display for ParityReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "parity of {} on {}: {} inputs ({} held to bounds), {} lanes; {} ambiguous, {} out of domain, {} non-finite",
            self.kernel, self.adapter, self.inputs, self.bounded, self.lanes, self.ambiguous, self.out_of_domain, self.non_finite
        )?;
        writeln!(
            f,
            "  {:<11} {:>9} {:>9} {:>9} {:>11} {:>11} {:>9} {:>8}  input with the max ULP",
            "pair", "max ULP", "p99 ULP", "mean ULP", "max abs", "max rel", "err/bound", "outside"
        )?;
        for (name, s) in [
            ("cpu vs gpu", &self.cpu_vs_gpu),
            ("cpu vs f64", &self.cpu_vs_f64),
            ("gpu vs f64", &self.gpu_vs_f64),
        ] {
            // Nothing to point at when every lane agrees; the input itself
            // follows the table, whole.
            let worst = match s.worst_index {
                Some(i) if s.max_ulp > 0.0 || s.max_abs > 0.0 => {
                    format!("#{i} lane {}", s.worst_lane)
                }
                _ => "-".to_string(),
            };
            writeln!(
                f,
                "  {:<11} {:>9.2} {:>9.2} {:>9.3} {:>11.3e} {:>11.3e} {:>9.3} {:>8}  {}",
                name,
                s.max_ulp,
                s.p99_ulp,
                s.mean_ulp,
                s.max_abs,
                s.max_rel,
                s.worst_bound_ratio,
                s.outside_bound,
                worst
            )?;
        }
        let flushable = self.cpu_vs_gpu.flushable.max(self.gpu_vs_f64.flushable);
        if flushable > 0 {
            writeln!(
                f,
                "  (GPU pairs: {flushable} lane(s) with a value below 2^-126, which a GPU may flush to 0, left out of the ULP figures; held to their bounds)"
            )?;
        }
        let mut shown: Vec<usize> = Vec::new();
        for s in [&self.cpu_vs_gpu, &self.cpu_vs_f64, &self.gpu_vs_f64] {
            if let Some(i) = s.worst_index {
                if (s.max_ulp > 0.0 || s.max_abs > 0.0) && !shown.contains(&i) {
                    shown.push(i);
                    writeln!(f, "  input #{i}: {}", s.worst_input)?;
                }
            }
        }
        writeln!(
            f,
            "  strict tier (GPU within {STRICT_ULPS} ULP of f64 beyond the CPU's distance): {} lane(s) outside{}",
            self.strict_outside,
            match &self.strict_worst {
                Some((i, u, input)) => format!(", worst #{i} at {} ULP: {input}", format_ulps(*u)),
                None => String::new(),
            }
        )?;
        for u in &self.unbounded {
            writeln!(
                f,
                "  not bounded, {} input(s): {} (first: #{} {}){}",
                u.inputs,
                u.reason,
                u.first_index,
                u.first_input,
                match u.consequences {
                    0 => String::new(),
                    n => format!("; then {n} flag(s) that follow from it"),
                }
            )?;
        }
        Ok(())
    }
}

/// An ULP figure for tables: plain up to 1e5 (one decimal below 100, none
/// for whole numbers), scientific beyond.
///
/// ```
/// use lighting_core::parity::format_ulps;
/// assert_eq!(format_ulps(2.25), "2.2");
/// assert_eq!(format_ulps(3.0), "3");
/// assert_eq!(format_ulps(56564.0), "56564");
/// assert_eq!(format_ulps(1.1e9), "1.1e9");
/// ```
pub fn format_ulps(x: f64) -> String {
    if x >= 1.0e5 {
        format!("{x:.1e}")
    } else if x >= 100.0 || x == x.round() {
        format!("{x:.0}")
    } else {
        format!("{x:.1}")
    }
}

/// Distance between two f32 values in ULPs: their positions in the ordered
/// sequence of f32 values (so +0 and -0 are 0 apart).
///
/// ```
/// use lighting_core::parity::ulp_distance;
/// assert_eq!(ulp_distance(1.0, 1.0 + f32::EPSILON), 1);
/// assert_eq!(ulp_distance(0.0, -0.0), 0);
/// assert_eq!(ulp_distance(-f32::MIN_POSITIVE, f32::MIN_POSITIVE), 2 * (1 << 23));
/// ```
pub fn ulp_distance(a: f32, b: f32) -> u64 {
    fn ordered(x: f32) -> i64 {
        let bits = x.to_bits() as i32 as i64;
        if bits < 0 {
            i32::MIN as i64 - bits
        } else {
            bits
        }
    }
    (ordered(a) - ordered(b)).unsigned_abs()
}

/// ULPs (of f32, at `reference`) between `x` and an f64 reference.
pub fn ulps_from_reference(x: f64, reference: f64) -> f64 {
    (x - reference).abs() / bound::ulp32(reference)
}

struct Acc {
    /// Whether a GPU value is one side of the pair.
    gpu: bool,
    flushable: usize,
    ulps: Vec<f64>,
    max_abs: f64,
    max_rel: f64,
    worst: Option<(usize, f64)>,
    worst_lane: usize,
    outside: usize,
    worst_ratio: f64,
}

impl Acc {
    fn new(gpu: bool) -> Acc {
        Acc {
            gpu,
            flushable: 0,
            ulps: Vec::new(),
            max_abs: 0.0,
            max_rel: 0.0,
            worst: None,
            worst_lane: 0,
            outside: 0,
            worst_ratio: 0.0,
        }
    }

    fn add(&mut self, index: usize, lane: usize, ulps: f64, a: f64, b: f64) {
        let abs = (a - b).abs();
        let tiny = |x: f64| x.abs() < f32::MIN_POSITIVE as f64;
        if self.gpu && ulps > 0.0 && (tiny(a) || tiny(b)) {
            self.flushable += 1;
            self.max_abs = self.max_abs.max(abs);
            return;
        }
        self.ulps.push(ulps);
        self.max_abs = self.max_abs.max(abs);
        if b != 0.0 {
            self.max_rel = self.max_rel.max(abs / b.abs());
        }
        if self.worst.map(|(_, u)| ulps > u).unwrap_or(true) {
            self.worst = Some((index, ulps));
            self.worst_lane = lane;
        }
    }

    fn bound(&mut self, diff: f64, bound: f64) -> bool {
        let ratio = if bound > 0.0 {
            diff / bound
        } else if diff == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        self.worst_ratio = self.worst_ratio.max(ratio);
        if diff > bound {
            self.outside += 1;
            false
        } else {
            true
        }
    }

    fn finish<A: fmt::Debug>(mut self, args: &[A]) -> PairStats {
        self.ulps.sort_by(|a, b| a.total_cmp(b));
        let n = self.ulps.len();
        let p99 = if n == 0 {
            0.0
        } else {
            self.ulps[((n as f64 * 0.99).ceil() as usize).clamp(1, n) - 1]
        };
        let mean = if n == 0 {
            0.0
        } else {
            self.ulps.iter().sum::<f64>() / n as f64
        };
        PairStats {
            max_ulp: self.ulps.last().copied().unwrap_or(0.0),
            p99_ulp: p99,
            mean_ulp: mean,
            max_abs: self.max_abs,
            max_rel: self.max_rel,
            worst_index: self.worst.map(|w| w.0),
            worst_lane: self.worst_lane,
            worst_input: self
                .worst
                .map(|w| format!("{:?}", args[w.0]))
                .unwrap_or_default(),
            outside_bound: self.outside,
            worst_bound_ratio: self.worst_ratio,
            flushable: self.flushable,
        }
    }
}

fn lane_f64(l: &Lane) -> f64 {
    match l {
        Lane::F32(x) => *x as f64,
        Lane::Int(i) => *i as f64,
        Lane::Bool(b) => *b as u8 as f64,
    }
}

/// Why an input whose f64 or bound twin panicked is not held to a bound.
const TWIN_PANICKED: &str = "the f64 or error-bound twin panicked where the f32 function did not \
     (a value computed in f64 that the f32 code does not reach, such as an index one past the end)";

/// Counts one more input not held to a bound for `reason`, its cause
/// (grouped by kind, operation and source place), with `consequences`
/// further flags after it, keeping the first such input.
fn count_reason(
    unbounded: &mut Vec<Unbounded>,
    reason: bound::Reason,
    consequences: usize,
    index: usize,
    input: &impl std::fmt::Debug,
) {
    let key = |r: &bound::Reason| (r.ambiguous, r.why, r.file, r.line, r.column);
    match unbounded
        .iter_mut()
        .find(|u| key(&u.reason) == key(&reason))
    {
        Some(u) => {
            u.inputs += 1;
            u.consequences += consequences;
        }
        None => unbounded.push(Unbounded {
            reason,
            inputs: 1,
            first_index: index,
            first_input: format!("{input:?}"),
            consequences,
        }),
    }
}

pub(crate) fn panic_message(payload: Box<dyn std::any::Any + Send>) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".to_string())
}

/// Evaluates `kernel` on the CPU, on the GPU and in f64 over `args`, and
/// measures every pair against the others and against the derived bounds.
pub fn check<K: KernelRef>(
    ctx: &GpuContext,
    kernel: K,
    args: &[K::Args],
) -> Result<ParityReport, GpuError> {
    // Before any GPU work: a kernel without twins has nothing to check.
    require_twins(&kernel)?;
    let gpu = ctx.eval(&kernel, args)?;
    check_outputs(ctx.adapter_name(), kernel, args, &gpu)
}

fn require_twins<K: KernelRef>(kernel: &K) -> Result<(), GpuError> {
    if kernel.has_twins() {
        return Ok(());
    }
    let k = kernel.info();
    Err(GpuError::NoTwins {
        kernel: format!("{}::{}", k.module, k.name),
    })
}

/// [`check`] on GPU results already evaluated (`gpu[i]` of `args[i]` on
/// the adapter `adapter`): the report runs the GPU once for its own
/// statistics and the parity counts, and results from another WebGPU
/// implementation (Dawn) are held to the same bounds this way.
///
/// ```
/// use lighting_core::{light, parity};
/// let args = [(2.0f32, 1.0f32, 0.09f32, 0.032f32)];
/// // The CPU's own results stand in for another GPU's here.
/// let gpu = [light::attenuation(2.0, 1.0, 0.09, 0.032)];
/// let r = parity::check_outputs("another GPU", light::kernels::attenuation, &args, &gpu).unwrap();
/// assert!(r.violations.is_empty() && r.bounded == 1, "{r}");
/// ```
pub fn check_outputs<K: KernelRef>(
    adapter: &str,
    kernel: K,
    args: &[K::Args],
    gpu: &[K::Out],
) -> Result<ParityReport, GpuError> {
    require_twins(&kernel)?;
    let k = kernel.info();
    let mut report = ParityReport {
        kernel: format!("{}::{}", k.module, k.name),
        adapter: adapter.to_string(),
        inputs: args.len(),
        lanes: 0,
        cpu_vs_gpu: PairStats::default(),
        cpu_vs_f64: PairStats::default(),
        gpu_vs_f64: PairStats::default(),
        ambiguous: 0,
        out_of_domain: 0,
        bounded: 0,
        non_finite: 0,
        violations: Vec::new(),
        unbounded: Vec::new(),
        strict_outside: 0,
        strict_worst: None,
    };
    let (mut cg, mut cf, mut gf) = (Acc::new(true), Acc::new(false), Acc::new(true));
    let (mut cl, mut gl, mut fl, mut bl) = (Vec::new(), Vec::new(), Vec::new(), Vec::<B>::new());
    for (i, (a, g)) in args.iter().zip(gpu).enumerate() {
        cl.clear();
        gl.clear();
        fl.clear();
        bl.clear();
        // The CPU function is user code: a panic (integer overflow in a
        // debug build) is this input's typed error.
        let c = match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| kernel.cpu(*a))) {
            Ok(c) => c,
            Err(payload) => {
                return Err(GpuError::CpuPanicked {
                    kernel: report.kernel,
                    input: format!("{a:?}"),
                    message: panic_message(payload),
                })
            }
        };
        // The twins evaluate the same code on other values: one may panic
        // where the f32 function does not (an index computed in f64 that
        // lands one past the end). That input has no reference: ambiguous.
        let twins = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let wide = kernel.reference(a.widen());
            bound::reset_flags();
            let b = kernel.bound(a.to_bound());
            (wide, b, bound::flags(), bound::reasons())
        }));
        let (wide, b, flags, reasons) = match twins {
            Ok((Some(wide), Some(b), flags, reasons)) => (wide, b, flags, reasons),
            Ok(_) => {
                return Err(GpuError::NoTwins {
                    kernel: report.kernel,
                })
            }
            Err(_) => {
                report.ambiguous += 1;
                let reason = bound::Reason {
                    ambiguous: true,
                    why: TWIN_PANICKED,
                    file: "",
                    line: 0,
                    column: 0,
                    operand: f64::NAN,
                };
                count_reason(&mut report.unbounded, reason, 0, i, a);
                continue;
            }
        };
        // The first flag is the cause; the distinct ones after it are
        // counted under it.
        let mut seen: Vec<(bool, &str, &str, u32, u32)> = Vec::new();
        for r in &reasons {
            let key = (r.ambiguous, r.why, r.file, r.line, r.column);
            if !seen.contains(&key) {
                seen.push(key);
            }
        }
        if let Some(cause) = reasons.into_iter().next() {
            count_reason(&mut report.unbounded, cause, seen.len() - 1, i, a);
        }
        c.lanes(&mut cl);
        g.lanes(&mut gl);
        K::Out::wide_lanes(&wide, &mut fl);
        K::Out::bound_lanes(&b, &mut bl);
        if flags.ambiguous > 0 {
            report.ambiguous += 1;
        }
        if flags.out_of_domain > 0 {
            report.out_of_domain += 1;
        }
        let bounded = flags.bounded();
        // A GPU-only domain exit (`sin` beyond pi) leaves the CPU and f64
        // results bounded: their pair is still checked.
        let cpu_bounded = flags.cpu_bounded();
        if bounded {
            report.bounded += 1;
        }
        for lane in 0..cl.len().min(gl.len()).min(fl.len()) {
            report.lanes += 1;
            let (cv, gv, fv) = (lane_f64(&cl[lane]), lane_f64(&gl[lane]), fl[lane]);
            let finite = cv.is_finite() && gv.is_finite() && fv.is_finite();
            if finite {
                let cg_ulps = match (&cl[lane], &gl[lane]) {
                    (Lane::F32(x), Lane::F32(y)) => ulp_distance(*x, *y) as f64,
                    _ => (cv - gv).abs(),
                };
                let is_float = matches!(cl[lane], Lane::F32(_));
                let (cu, gu) = if is_float {
                    (ulps_from_reference(cv, fv), ulps_from_reference(gv, fv))
                } else {
                    ((cv - fv).abs(), (gv - fv).abs())
                };
                cg.add(i, lane, cg_ulps, cv, gv);
                cf.add(i, lane, cu, cv, fv);
                gf.add(i, lane, gu, gv, fv);
                if is_float && gu > cu + STRICT_ULPS {
                    report.strict_outside += 1;
                    if report.strict_worst.as_ref().is_none_or(|w| gu > w.1) {
                        report.strict_worst = Some((i, gu, format!("{a:?}")));
                    }
                }
            } else {
                report.non_finite += 1;
            }
            // Where the analysis bounds the result (a finite reference), a NaN
            // or infinity on one side is an infinite difference: a violation
            // unless its bound is infinite too.
            if !cpu_bounded || !fv.is_finite() {
                continue;
            }
            let diff = |x: f64, y: f64| {
                if x.is_finite() && y.is_finite() {
                    (x - y).abs()
                } else {
                    f64::INFINITY
                }
            };
            let e = bl.get(lane).copied().unwrap_or_default();
            for (pair, acc, diff, allowed) in [
                ("cpu vs gpu", &mut cg, diff(cv, gv), e.ec + e.eg),
                ("cpu vs f64", &mut cf, diff(cv, fv), e.ec + e.ef),
                ("gpu vs f64", &mut gf, diff(gv, fv), e.eg + e.ef),
            ] {
                if !bounded && pair != "cpu vs f64" {
                    continue;
                }
                // A lane with a non-finite value holds only its infinite pairs
                // to their bounds.
                if !finite && (diff.is_finite() || !allowed.is_finite()) {
                    continue;
                }
                if !acc.bound(diff, allowed) && report.violations.len() < 8 {
                    report.violations.push(Violation {
                        pair,
                        index: i,
                        lane,
                        input: format!("{a:?}"),
                        cpu: cv,
                        gpu: gv,
                        reference: fv,
                        bound: allowed,
                    });
                }
            }
        }
    }
    report.cpu_vs_gpu = cg.finish(args);
    report.cpu_vs_f64 = cf.finish(args);
    report.gpu_vs_f64 = gf.finish(args);
    report
        .unbounded
        .sort_by_key(|u| std::cmp::Reverse(u.inputs));
    Ok(report)
}

/// The same measurement without a GPU: CPU f32 against the f64 twin only,
/// with the CPU bounds. Useful where no adapter exists. A kernel without
/// twins is [`GpuError::NoTwins`].
///
/// ```
/// use lighting_core::{domains::{self, Domain}, light, parity};
/// let args = domains::attenuation(Domain::Stiff, 200);
/// let s = parity::check_cpu(&light::kernels::attenuation, &args)?;
/// assert_eq!(s.outside_bound, 0, "{s:?}");
/// assert!(s.max_ulp < 16.0);
/// # Ok::<(), lighting_core::gpu::GpuError>(())
/// ```
pub fn check_cpu<A: GpuArgs, O: GpuValue>(
    kernel: &crate::Kernel<A, O>,
    args: &[A],
) -> Result<PairStats, GpuError> {
    let (Some(reference), Some(bound)) = (kernel.reference, kernel.bound) else {
        return Err(GpuError::NoTwins {
            kernel: format!("{}::{}", kernel.module, kernel.name),
        });
    };
    let mut acc = Acc::new(false);
    let (mut cl, mut fl, mut bl) = (Vec::new(), Vec::new(), Vec::<B>::new());
    for (i, a) in args.iter().enumerate() {
        cl.clear();
        fl.clear();
        bl.clear();
        let c = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| A::call(kernel.cpu, *a)))
            .map_err(|payload| GpuError::CpuPanicked {
                kernel: format!("{}::{}", kernel.module, kernel.name),
                input: format!("{a:?}"),
                message: panic_message(payload),
            })?;
        c.lanes(&mut cl);
        // A twin that panics where the f32 function does not: no reference
        // for this input (see `check`).
        let twins = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let wide = A::call_wide(reference, a.widen());
            bound::reset_flags();
            let b = A::call_bound(bound, a.to_bound());
            (wide, b, bound::flags())
        }));
        let Ok((wide, b, flags)) = twins else {
            continue;
        };
        O::wide_lanes(&wide, &mut fl);
        O::bound_lanes(&b, &mut bl);
        for lane in 0..cl.len().min(fl.len()) {
            let (cv, fv) = (lane_f64(&cl[lane]), fl[lane]);
            if !(cv.is_finite() && fv.is_finite()) {
                let e = bl.get(lane).copied().unwrap_or_default();
                if fv.is_finite() && flags.cpu_bounded() {
                    // A bounded finite reference: a NaN or infinity is a violation.
                    acc.bound(f64::INFINITY, e.ec + e.ef);
                }
                continue;
            }
            let u = if matches!(cl[lane], Lane::F32(_)) {
                ulps_from_reference(cv, fv)
            } else {
                (cv - fv).abs()
            };
            acc.add(i, lane, u, cv, fv);
            if flags.cpu_bounded() {
                let e = bl.get(lane).copied().unwrap_or_default();
                acc.bound((cv - fv).abs(), e.ec + e.ef);
            }
        }
    }
    Ok(acc.finish(args))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulp_distance_counts_representable_values() {
        assert_eq!(ulp_distance(1.0, 1.0), 0);
        assert_eq!(ulp_distance(1.0, f32::from_bits(1.0f32.to_bits() + 1)), 1);
        assert_eq!(ulp_distance(0.0, -0.0), 0);
        assert_eq!(ulp_distance(f32::from_bits(1), -f32::from_bits(1)), 2);
    }

    #[test]
    fn reference_ulps_are_fractional() {
        let third = 1.0f64 / 3.0;
        // f32's 1/3 is 11184811 * 2^-25, the f64 one 11184810.67 * 2^-25
        // (to f64's rounding, 1e-16 of it): a third of an ULP, not rounded
        // to a whole one.
        let u = ulps_from_reference((third as f32) as f64, third);
        assert!((u - 1.0 / 3.0).abs() < 1e-6, "{u}");
    }
}
