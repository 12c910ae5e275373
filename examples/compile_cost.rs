//! Compile-cost benchmark: the incremental rebuild of a crate holding a
//! light model of 10 to 120 functions, with and without `#[light_model]`, side by side.
//!
//! `cargo run -p lighting-examples --example compile_cost --release [-- ROUNDS [FUNCTIONS...]]`
//!
//! For each model size (default 10, 60 and 120 functions) it writes two
//! small crates under `target/compile-cost/`, builds each once, then edits
//! one literal and rebuilds both, interleaved, ROUNDS times (default 5), and
//! reports the median rebuild time of each and their ratio. A third crate
//! has the attribute without the functions' f64 and error-bound twins
//! (lighting-core with `default-features = false`: what an application's own
//! build compiles when its tests alone turn `twins` on). With
//! `COMPILE_COST_BASELINE=<another checkout>/lighting-core`, a fourth crate
//! built against that version runs in the same rounds.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

fn model(functions: usize, edit: usize) -> String {
    let mut s = String::from("use lighting_core::glam::Vec3;\n\n");
    for i in 0..functions {
        let k = if i == 0 { edit } else { i };
        s.push_str(&format!(
            r#"/// Variant {i} of a point light's falloff and shading.
pub fn falloff_{i}(light_pos: Vec3, frag_pos: Vec3, normal: Vec3, c: f32, l: f32, q: f32) -> Vec3 {{
    let to_light = light_pos - frag_pos;
    let d = to_light.length();
    let dir = to_light.normalize_or_zero();
    let diffuse = normal.dot(dir).max(0.0);
    let mut att = 1.0 / ((q * d + l) * d + c);
    if att > 1.0 {{
        att = 1.0;
    }}
    let mut acc = Vec3::ZERO;
    for j in 0..3 {{
        acc += Vec3::splat(j as f32 * {k}.0e-3);
    }}
    let spec = (dir.reflect(normal).dot(Vec3::Y)).max(0.0).powf(16.0);
    (acc + Vec3::ONE * diffuse + Vec3::splat(spec)) * att
}}

"#
        ));
    }
    s
}

/// The crates measured: the plain module, the attribute, the attribute
/// without twins.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Plain,
    Attribute,
    NoTwins,
}

fn write_crate(dir: &Path, core: &Path, body: &str, kind: Kind) {
    std::fs::create_dir_all(dir.join("src")).expect("create crate dir");
    let (name, features) = match kind {
        Kind::Plain => ("without", ""),
        Kind::Attribute => ("with", ""),
        Kind::NoTwins => ("no-twins", ", default-features = false"),
    };
    std::fs::write(
        dir.join("Cargo.toml"),
        format!(
            "[package]\nname = \"compile-cost-{name}\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n[dependencies]\nlighting-core = {{ path = {:?}{features} }}\n\n[workspace]\n\n[profile.dev.package.naga]\nopt-level = 3\n[profile.dev.build-override]\nopt-level = 3\n",
            core.display().to_string()
        ),
    )
    .expect("write Cargo.toml");
    let attr = if kind != Kind::Plain {
        "#[lighting_core::light_model]\n"
    } else {
        ""
    };
    let src = format!("#![allow(dead_code)]\n{attr}pub mod model {{\n{body}}}\n");
    std::fs::write(dir.join("src/lib.rs"), src).expect("write lib.rs");
}

fn build(dir: &Path, target: &Path) -> f64 {
    let start = Instant::now();
    let status = Command::new(env!("CARGO"))
        .arg("build")
        .arg("--quiet")
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", target)
        .status()
        .expect("run cargo");
    assert!(status.success(), "build of {} failed", dir.display());
    start.elapsed().as_secs_f64()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let rounds: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(5);
    let mut sizes: Vec<usize> = args.filter_map(|s| s.parse().ok()).collect();
    if sizes.is_empty() {
        sizes = vec![10, 60, 120];
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let core = root
        .join("lighting-core")
        .canonicalize()
        .expect("lighting-core path");
    // Another checkout's lighting-core, measured in the same rounds (an A/B
    // of two versions of the attribute).
    let baseline = std::env::var("COMPILE_COST_BASELINE").ok().map(|p| {
        PathBuf::from(p)
            .canonicalize()
            .expect("COMPILE_COST_BASELINE path")
    });
    let base = root.join("target/compile-cost");
    // (directory, lighting-core, with the attribute, target directory)
    let mut crates = vec![
        (
            base.join("without"),
            core.clone(),
            Kind::Plain,
            base.join("target"),
        ),
        (
            base.join("with"),
            core.clone(),
            Kind::Attribute,
            base.join("target"),
        ),
        (
            base.join("no-twins"),
            core.clone(),
            Kind::NoTwins,
            base.join("target"),
        ),
    ];
    if let Some(b) = &baseline {
        crates.push((
            base.join("baseline"),
            b.clone(),
            Kind::Attribute,
            base.join("target-baseline"),
        ));
    }
    println!("{rounds} incremental rebuilds per crate, the crates interleaved\n");
    let extra = if baseline.is_some() {
        " baseline s | baseline ratio |"
    } else {
        ""
    };
    println!(
        "| functions | lines | plain module s | with #[light_model] s | ratio | without twins s | ratio |{extra}"
    );
    println!(
        "|---:|---:|---:|---:|---:|---:|---:|{}",
        if baseline.is_some() { "---:|---:|" } else { "" }
    );
    for functions in sizes {
        let lines = model(functions, 0).lines().count();
        for (dir, core, with, target) in &crates {
            write_crate(dir, core, &model(functions, 0), *with);
            build(dir, target);
        }
        let mut times = vec![Vec::new(); crates.len()];
        for r in 1..=rounds {
            for (k, (dir, core, with, target)) in crates.iter().enumerate() {
                write_crate(dir, core, &model(functions, r), *with);
                times[k].push(build(dir, target));
            }
        }
        let m: Vec<f64> = times.into_iter().map(median).collect();
        let mut row = format!(
            "| {functions} | {lines} | {:.3} | {:.3} | {:.2}x | {:.3} | {:.2}x |",
            m[0],
            m[1],
            m[1] / m[0],
            m[2],
            m[2] / m[0]
        );
        if let Some(b) = m.get(3) {
            row.push_str(&format!(" {b:.3} | {:.2}x |", b / m[0]));
        }
        println!("{row}");
    }
}
