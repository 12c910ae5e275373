//! Error against cost as pictures (feature `plots`): per family, one panel
//! per domain and side (CPU, GPU), mean bits of error against nanoseconds
//! per evaluation, each variant labelled, the Pareto front drawn, and a
//! legend saying what the colours mean.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::measure::{Report, Row};

/// A variant whose cost the timer did not resolve.
const GREY: RGBColor = RGBColor(150, 150, 150);

/// Fonts the labels are drawn with: `LIGHTING_FONT`, else DejaVu Sans
/// where Debian and most distributions put it.
fn font() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let mut paths: Vec<PathBuf> = Vec::new();
        if let Ok(p) = std::env::var("LIGHTING_FONT") {
            paths.push(p.into());
        }
        paths.push("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf".into());
        paths.push("/usr/share/fonts/TTF/DejaVuSans.ttf".into());
        paths.push("/Library/Fonts/Arial.ttf".into());
        paths.push("C:\\Windows\\Fonts\\arial.ttf".into());
        for p in &paths {
            if let Ok(bytes) = std::fs::read(p) {
                let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
                if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok() {
                    return Ok(());
                }
            }
        }
        Err(format!(
            "no font for the plots' labels (tried {}; set LIGHTING_FONT to a .ttf file)",
            paths
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ))
    })
    .clone()
}

fn draw<DB: DrawingBackend>(
    area: DrawingArea<DB, Shift>,
    family: &str,
    rows: &[&Row],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    area.fill(&WHITE).map_err(e)?;
    let mut domains: Vec<&str> = Vec::new();
    for r in rows {
        if !domains.contains(&r.domain.as_str()) {
            domains.push(&r.domain);
        }
    }
    let (title, body) = area.split_vertically(58);
    let title = title
        .titled(
            &format!("{family}: error (mean bits) against cost (ns per evaluation)"),
            ("sans-serif", 22),
        )
        .map_err(e)?;
    // One legend for every panel, under the title, where it hides no point.
    let font = ("sans-serif", 12).into_font();
    let y = 10;
    let mut x = 20;
    title
        .draw(&PathElement::new(
            vec![(x, y), (x + 18, y)],
            RED.stroke_width(2),
        ))
        .map_err(e)?;
    x += 24;
    title
        .draw(&Text::new("Pareto front", (x, y - 7), font.clone()))
        .map_err(e)?;
    x += 100;
    for (colour, label, width) in [
        (RED, "on it: none cheaper and more accurate", 240),
        (BLUE, "off it: another cheaper and more accurate", 250),
        (GREY, "cost below the timer's resolution (at 0)", 0),
    ] {
        title
            .draw(&Circle::new((x + 5, y), 4, colour.filled()))
            .map_err(e)?;
        title
            .draw(&Text::new(label, (x + 14, y - 7), font.clone()))
            .map_err(e)?;
        x += width;
    }
    let panels = body.split_evenly((domains.len().max(1), 2));
    for (k, panel) in panels.iter().enumerate() {
        let (d, gpu) = (domains[k / 2], k % 2 == 1);
        let here: Vec<&&Row> = rows.iter().filter(|r| r.domain == d).collect();
        let all: Vec<(f64, f64, &str, bool)> = here
            .iter()
            .map(|r| {
                if gpu {
                    (r.gpu_ns, r.gpu.bits_mean, r.variant.as_str(), r.pareto_gpu)
                } else {
                    (r.cpu_ns, r.cpu.bits_mean, r.variant.as_str(), r.pareto_cpu)
                }
            })
            .collect();
        // A row without a finite cost or error has no place on the axes:
        // named under the panel's title, never dropped without a word.
        let (pts, missing): (Vec<_>, Vec<_>) = all
            .into_iter()
            .partition(|p| p.0.is_finite() && p.1.is_finite());
        let missing: Vec<&str> = missing.iter().map(|p| p.2).collect();
        let caption = if missing.is_empty() {
            format!("{d}, {}", if gpu { "GPU" } else { "CPU" })
        } else {
            format!(
                "{d}, {} (not drawn, no figure: {})",
                if gpu { "GPU" } else { "CPU" },
                missing.join(", ")
            )
        };
        let xmax = pts.iter().map(|p| p.0).fold(0.0f64, f64::max).max(1e-3) * 1.25;
        let ymax = pts.iter().map(|p| p.1).fold(0.0f64, f64::max).max(0.5) * 1.25;
        let mut chart = ChartBuilder::on(panel)
            .caption(caption, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..xmax, 0.0..ymax)
            .map_err(e)?;
        chart
            .configure_mesh()
            .light_line_style(TRANSPARENT)
            .x_desc("ns / evaluation")
            .y_desc("mean bits of error")
            .label_style(("sans-serif", 11))
            .draw()
            .map_err(e)?;
        let mut front: Vec<(f64, f64)> = pts
            .iter()
            .filter(|p| p.3 && p.0 > 0.0)
            .map(|p| (p.0, p.1))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(front, RED.stroke_width(2)))
            .map_err(e)?;
        chart
            .draw_series(pts.iter().map(|p| {
                // A cost of 0 is below the timer's resolution: unknown,
                // never on the front, and not beaten either.
                let colour = if p.0 <= 0.0 {
                    GREY
                } else if p.3 {
                    RED
                } else {
                    BLUE
                };
                EmptyElement::at((p.0, p.1))
                    + Circle::new((0, 0), 4, colour.filled())
                    + Text::new(p.2.to_string(), (6, -6), ("sans-serif", 11))
            }))
            .map_err(e)?;
    }
    area.present().map_err(e)?;
    Ok(())
}

/// Writes `<dir>/<family>.png` and `.svg` for every family of the report
/// (the Pareto front in red) and returns the files written; file names are
/// [`file_stems`](super::file_stems) of the family names.
pub fn write_plots(report: &Report, dir: &Path) -> Result<Vec<PathBuf>, String> {
    font()?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut families: Vec<&str> = Vec::new();
    for r in &report.rows {
        if !families.contains(&r.family.as_str()) {
            families.push(&r.family);
        }
    }
    let mut written = Vec::new();
    let stems = super::file_stems(&families);
    for (i, fam) in families.into_iter().enumerate() {
        let rows: Vec<&Row> = report.rows.iter().filter(|r| r.family == fam).collect();
        let domains = rows
            .iter()
            .map(|r| &r.domain)
            .collect::<std::collections::BTreeSet<_>>()
            .len();
        let size = (900, 62 + 260 * domains.max(1) as u32);
        let stem = &stems[i];
        let png = dir.join(format!("{stem}.png"));
        let svg = dir.join(format!("{stem}.svg"));
        draw(
            BitMapBackend::new(&png, size).into_drawing_area(),
            fam,
            &rows,
        )?;
        draw(SVGBackend::new(&svg, size).into_drawing_area(), fam, &rows)?;
        written.push(png);
        written.push(svg);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::super::measure::{Calibration, ErrorStats, Report, Row};

    fn row(variant: &str, gpu_ns: f64, bits: f64, front: bool) -> Row {
        Row {
            family: "f".to_string(),
            variant: variant.to_string(),
            baseline: false,
            domain: "d".to_string(),
            inputs: 1,
            cpu_ns: 1.0,
            gpu_ns,
            cpu_ratio: 1.0,
            gpu_ratio: 1.0,
            cpu: ErrorStats::default(),
            gpu: ErrorStats {
                bits_mean: bits,
                ..ErrorStats::default()
            },
            bounded: 1,
            ambiguous: 0,
            out_of_domain: 0,
            pareto_cpu: true,
            pareto_gpu: front,
            errors_at: Vec::new(),
        }
    }

    #[test]
    fn unresolved_costs_are_grey_and_rows_without_figures_are_named() {
        let r = Report {
            adapter: "test".to_string(),
            gpu_method: String::new(),
            cpu_method: String::new(),
            commit: None,
            rows: vec![
                row("measured", 2.0, 1.0, true),
                row("unresolved", 0.0, 3.0, false),
                row("failed", 1.0, f64::NAN, false),
            ],
            calibration: Calibration {
                cpu_ratio: 4.0,
                gpu_ratio: 4.0,
                ok: true,
            },
        };
        let dir = std::env::temp_dir().join(format!("lighting-plot-test-{}", std::process::id()));
        let written = match super::write_plots(&r, &dir) {
            Ok(w) => w,
            // A machine without the font: the typed error says what to set.
            Err(e) => {
                assert!(e.contains("LIGHTING_FONT"), "{e}");
                return;
            }
        };
        let svg = written
            .iter()
            .find(|p| p.extension().is_some_and(|x| x == "svg"))
            .expect("an SVG");
        let text = std::fs::read_to_string(svg).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
        assert!(text.contains("not drawn, no figure: failed"), "{text}");
        // The unresolved variant is grey (#969696), in the legend and at
        // its point; the measured one on the front is red.
        assert!(text.matches("#969696").count() >= 2, "{text}");
        assert!(text.contains("#FF0000"), "{text}");
    }
}
