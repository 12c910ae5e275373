//! Error against cost, for any family of `#[light_model]` kernels: per
//! variant and input domain, the CPU and GPU cost of one evaluation, the
//! error against the f64 twin (ULP percentiles and bits, as Herbie reports
//! accuracy), the bounded / ambiguous / out-of-domain counts, and the
//! variants on the Pareto front of error against cost.
//!
//! Costs measure the formula, not the harness: on the GPU by differential
//! timing (each kernel's benchmark entry evaluates the function many times
//! per invocation on distinct inputs; the same loop without the call is
//! subtracted; each dispatch timed by timestamp queries where the device
//! has them (lavapipe does), else by wall time, see `GpuContext::timing`);
//! on the CPU the same subtraction of the harness loop (the function is
//! called through its descriptor there, so a CPU cost includes one
//! indirect, not inlined, call). A cost below what the method resolves is
//! reported as 0 and treated as unknown: no ratio, and not on the Pareto
//! front. Every report carries
//! a calibration row, a kernel doing 4x the work of another, and says
//! plainly when its cost method failed to measure that ratio (2x to 8x).
//!
//! A family of your own in a few lines:
//!
//! ```
//! # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
//! use lighting_core::{gpu::GpuContext, light_model, report::{self, Family}};
//! #[light_model]
//! mod falloffs {
//!     pub fn naive(d: f32, q: f32) -> f32 { 1.0 / (1.0 + q * d * d) }
//!     pub fn horner(d: f32, q: f32) -> f32 { 1.0 / (q * d).mul_add(d, 1.0) }
//! }
//! let inputs: Vec<(f32, f32)> = (1..=256).map(|i| (i as f32 * 0.25, 0.032)).collect();
//! let family = Family::new("falloff", vec![falloffs::kernels::naive, falloffs::kernels::horner])
//!     .domain("typical", inputs);
//! let ctx = GpuContext::new()?;
//! let r = report::run(&ctx, &[&family], &|_| {})?;
//! println!("{}", r.to_markdown());
//! # let dir = std::env::temp_dir().join(format!("lighting-report-doc-{}", std::process::id()));
//! # std::fs::create_dir_all(&dir)?;
//! # std::env::set_current_dir(&dir)?;
//! std::fs::write("report.json", r.to_json())?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod measure;
#[cfg(feature = "plots")]
mod plot;

pub use measure::{json_str, num, run, Calibration, ErrorStats, Family, Report, Row, Runnable};
#[cfg(feature = "plots")]
pub use plot::write_plots;

/// File names for `names`, one each: ASCII letters and digits kept,
/// every other character `-`, and `-2`, `-3`, .. after a name that would
/// repeat an earlier one ("spot light" and "spot-light" both read
/// `spot-light`).
///
/// ```
/// use lighting_core::report::file_stems;
/// assert_eq!(
///     file_stems(&["spot light", "spot-light", "a/b"]),
///     ["spot-light", "spot-light-2", "a-b"]
/// );
/// ```
pub fn file_stems(names: &[&str]) -> Vec<String> {
    let mut stems: Vec<String> = Vec::new();
    for name in names {
        let plain: String = name
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect();
        let mut stem = plain.clone();
        let mut k = 2;
        while stems.contains(&stem) {
            stem = format!("{plain}-{k}");
            k += 1;
        }
        stems.push(stem);
    }
    stems
}

/// Marks the rows on the Pareto front of (cost, error) among rows of the
/// same family and domain: a row is on it when no other row is at least as
/// cheap and at least as accurate, and better in one of the two.
///
/// ```
/// use lighting_core::report::pareto;
/// // (cost, error): the second is slower and less accurate than the first.
/// let front = pareto(&[(1.0, 2.0), (2.0, 3.0), (3.0, 1.0)]);
/// assert_eq!(front, vec![true, false, true]);
/// ```
pub fn pareto(points: &[(f64, f64)]) -> Vec<bool> {
    points
        .iter()
        .map(|&(c, e)| {
            !points.iter().any(|&(c2, e2)| {
                c2 <= c && e2 <= e && (c2 < c || e2 < e) && c2.is_finite() && e2.is_finite()
            }) && c.is_finite()
                && e.is_finite()
        })
        .collect()
}
