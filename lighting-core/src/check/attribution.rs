//! Where a function loses its bits: each operation's share of the error.
//!
//! For each input the error-bound twin is evaluated three ways: exactly (in
//! f64), with every operation's result rounded to f32 as the CPU's f32 code
//! rounds it (that is the f32 function itself), and once per operation with
//! that operation's result alone rounded to f32. The last measures what one
//! rounding does to the output (its local error, amplified by everything
//! after it): the error an operation is responsible for. Operations are
//! named by their place in the model's source (`#[track_caller]` through the
//! twin), and ranked by their mean error over the inputs.
//!
//! ```
//! use lighting_core::{attribution, domains::{self, Domain}, light};
//! let args = domains::angle_and_cutoff(Domain::Stiff, 100);
//! let a = attribution::attribute(light::kernels::spot_fade, &args).unwrap();
//! // The lecture's fade on narrow cones: the subtraction `1 - cos_cutoff`
//! // and the division by it carry the error.
//! let top = &a.sites[0];
//! assert!(top.site.file.ends_with("formulas.rs") && top.share > 0.2, "{a}");
//! ```

use std::fmt;

use crate::bound::{self, Site, B};
use crate::gpu::GpuError;
use crate::items::KernelRef;
use crate::value::{GpuArgs, GpuValue, Lane};

/// One operation's part in a function's error.
#[derive(Clone, Debug, PartialEq)]
pub struct SiteError {
    pub site: Site,
    /// The source line, when the file can be read from here.
    pub source: Option<String>,
    /// Mean over the inputs of the output's error, in bits (log2 of 1 +
    /// ULPs of f32 at the exact output, the worst lane), with this
    /// operation's result alone rounded to f32.
    pub mean_bits: f64,
    /// The largest such error, in ULPs of f32.
    pub max_ulps: f64,
    /// `mean_bits` against the sum over every operation.
    pub share: f64,
}

/// What [`attribute`] measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Attribution {
    pub kernel: String,
    pub inputs: usize,
    /// Inputs left out: the exact output is not finite, or a twin panicked.
    pub left_out: usize,
    /// Mean over the inputs of the f32 function's own error, in bits.
    pub total_mean_bits: f64,
    /// The operations whose rounding changes the output, most error first.
    pub sites: Vec<SiteError>,
}

impl fmt::Display for Attribution {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}: {} inputs ({} left out), f32 error {:.1} mean bits; by operation:",
            self.kernel, self.inputs, self.left_out, self.total_mean_bits
        )?;
        writeln!(
            f,
            "  {:>6} {:>9} {:>10}  where",
            "share", "mean bits", "max ULP"
        )?;
        for s in &self.sites {
            writeln!(
                f,
                "  {:>5.1}% {:>9.2} {:>10}  {}:{}:{}{}",
                100.0 * s.share,
                s.mean_bits,
                crate::parity::format_ulps(s.max_ulps),
                s.site.file,
                s.site.line,
                s.site.column,
                s.source
                    .as_deref()
                    .map(|l| format!("  `{}`", l.trim()))
                    .unwrap_or_default()
            )?;
        }
        Ok(())
    }
}

/// The error of `got` against the exact `want`, per lane, worst lane, in
/// ULPs of f32 at `want` (infinite where one is not finite and the other is).
fn ulps(got: impl IntoIterator<Item = f64>, want: &[B]) -> f64 {
    got.into_iter()
        .zip(want)
        .map(|(g, w)| {
            let d = (g - w.v).abs();
            if d == 0.0 {
                0.0
            } else if d.is_finite() {
                d / bound::ulp32(w.v)
            } else {
                f64::INFINITY
            }
        })
        .fold(0.0, f64::max)
}

fn bits(u: f64) -> f64 {
    (1.0 + u).log2().min(64.0)
}

/// The source line of `site`, read relative to the working directory or
/// the workspace above it.
fn source_line(site: Site) -> Option<String> {
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    [
        std::path::PathBuf::from(site.file),
        here.join("..").join(site.file),
    ]
    .iter()
    .find_map(|p| std::fs::read_to_string(p).ok())
    .and_then(|text| text.lines().nth(site.line as usize - 1).map(str::to_string))
}

/// Attributes `kernel`'s f32 error over `args` to its operations (see the
/// module docs). A kernel without twins is [`GpuError::NoTwins`].
pub fn attribute<K: KernelRef>(kernel: K, args: &[K::Args]) -> Result<Attribution, GpuError> {
    let info = kernel.info();
    let name = format!("{}::{}", info.module, info.name);
    let run = |a: &K::Args, site: Option<Site>| {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            bound::with_rounding_at(site, || {
                let out = kernel.bound(a.to_bound());
                out.map(|o| {
                    let mut lanes = Vec::new();
                    K::Out::bound_lanes(&o, &mut lanes);
                    lanes
                })
            })
        }))
        .ok()
    };
    let mut totals: Vec<(Site, f64, f64, usize)> = Vec::new();
    let (mut total_bits, mut counted, mut left_out) = (0.0, 0usize, 0usize);
    for a in args {
        let Some((exact, sites)) = run(a, None) else {
            left_out += 1;
            continue;
        };
        let Some(exact) = exact else {
            return Err(GpuError::NoTwins { kernel: name });
        };
        if exact.iter().any(|b| !b.v.is_finite()) {
            left_out += 1;
            continue;
        }
        // The f32 function itself.
        let mut cpu = Vec::new();
        match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| kernel.cpu(*a))) {
            Ok(c) => c.lanes(&mut cpu),
            Err(_) => {
                left_out += 1;
                continue;
            }
        }
        let f32_err = ulps(
            cpu.iter().map(|c| match *c {
                Lane::F32(x) => x as f64,
                Lane::Int(i) => i as f64,
                Lane::Bool(b) => b as u8 as f64,
            }),
            &exact,
        );
        total_bits += bits(f32_err);
        counted += 1;
        for site in sites {
            let Some((Some(got), _)) = run(a, Some(site)) else {
                continue;
            };
            let u = ulps(got.iter().map(|b| b.v), &exact);
            let k = match totals.iter().position(|t| t.0 == site) {
                Some(k) => k,
                None => {
                    totals.push((site, 0.0, 0.0, 0));
                    totals.len() - 1
                }
            };
            totals[k].1 += bits(u);
            totals[k].2 = totals[k].2.max(u);
            totals[k].3 += 1;
        }
    }
    let n = counted.max(1) as f64;
    let mut sites: Vec<SiteError> = totals
        .into_iter()
        .filter(|t| t.2 > 0.0)
        .map(|(site, b, max, _)| SiteError {
            site,
            source: source_line(site),
            mean_bits: b / n,
            max_ulps: max,
            share: 0.0,
        })
        .collect();
    let sum: f64 = sites.iter().map(|s| s.mean_bits).sum();
    for s in &mut sites {
        s.share = if sum > 0.0 { s.mean_bits / sum } else { 0.0 };
    }
    sites.sort_by(|a, b| b.mean_bits.total_cmp(&a.mean_bits));
    Ok(Attribution {
        kernel: name,
        inputs: args.len(),
        left_out,
        total_mean_bits: total_bits / n,
        sites,
    })
}
