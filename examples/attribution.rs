//! Where the light model's functions lose their bits, per operation.
//!
//! ```text
//! cargo run --release -p lighting-examples --example attribution [-- N]
//! ```
//!
//! For the lecture's spot fade and spot light, and the stable forms beside
//! them, on the stiff domain (narrow cones), N inputs each (default 400):
//! each operation's share of the f32 function's error
//! (`lighting_core::attribution`). Writes `target/attribution/table.md`.

use lighting_core::attribution::{self, Attribution};
use lighting_core::domains::{self, Domain};
use lighting_core::light::kernels as k;

fn table(a: &Attribution, rows: usize) -> String {
    let mut s = format!(
        "**`{}`**, stiff domain, {} inputs: f32 error {:.1} mean bits\n\n| share | mean bits | max ULP | where | source |\n|---:|---:|---:|---|---|\n",
        a.kernel, a.inputs - a.left_out, a.total_mean_bits
    );
    for e in a.sites.iter().take(rows) {
        s.push_str(&format!(
            "| {:.1} % | {:.2} | {} | {}:{}:{} | `{}` |\n",
            100.0 * e.share,
            e.mean_bits,
            lighting_core::parity::format_ulps(e.max_ulps),
            e.site.file.rsplit('/').next().unwrap_or(e.site.file),
            e.site.line,
            e.site.column,
            e.source.as_deref().map(str::trim).unwrap_or("")
        ));
    }
    s
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("N: a number of inputs"))
        .unwrap_or(400);
    let d = Domain::Stiff;
    let mut md = String::new();
    let runs = [
        attribution::attribute(k::spot_fade, &domains::angle_and_cutoff(d, n)),
        attribution::attribute(k::spot_fade_stable, &domains::rays_with_cone(d, n)),
        attribution::attribute(k::spot_light, &domains::spot_light_args(d, n)),
        attribution::attribute(k::spot_light_stable, &domains::spot_light_args(d, n)),
    ];
    for a in runs {
        let a = a.expect("the model has twins");
        println!("{a}");
        md.push_str(&table(&a, 6));
        md.push('\n');
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace")
        .canonicalize()
        .expect("the workspace")
        .join("target/attribution");
    std::fs::create_dir_all(&dir).expect("create target/attribution");
    std::fs::write(dir.join("table.md"), md).expect("write the table");
    println!("wrote {}", dir.join("table.md").display());
}
