//! Compile-cost benchmark: the incremental rebuild of a crate holding a
//! ~1000-line light model, with and without `#[light_model]`, side by side.
//!
//! `cargo run -p lighting-examples --example compile_cost --release [-- ROUNDS]`
//!
//! It writes two small crates under `target/compile-cost/`, builds each once,
//! then edits one literal and rebuilds, ROUNDS times (default 5), and reports
//! the median rebuild time of each and their difference.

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

fn write_crate(dir: &Path, core: &Path, body: &str, with_attribute: bool) {
    std::fs::create_dir_all(dir.join("src")).expect("create crate dir");
    std::fs::write(
        dir.join("Cargo.toml"),
        format!(
            "[package]\nname = \"compile-cost-{}\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n[dependencies]\nlighting-core = {{ path = {:?} }}\n\n[workspace]\n\n[profile.dev.package.naga]\nopt-level = 3\n[profile.dev.build-override]\nopt-level = 3\n",
            if with_attribute { "with" } else { "without" },
            core.display().to_string()
        ),
    )
    .expect("write Cargo.toml");
    let attr = if with_attribute {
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
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let core = root
        .join("lighting-core")
        .canonicalize()
        .expect("lighting-core path");
    let base = root.join("target/compile-cost");
    let target = base.join("target");
    let functions = 60;
    let lines = model(functions, 0).lines().count();
    println!(
        "light model of {lines} lines ({functions} functions); {rounds} incremental rebuilds each"
    );
    let mut results = Vec::new();
    for with in [false, true] {
        let dir = base.join(if with { "with" } else { "without" });
        write_crate(&dir, &core, &model(functions, 0), with);
        let first = build(&dir, &target);
        let mut times = Vec::new();
        for r in 1..=rounds {
            write_crate(&dir, &core, &model(functions, r), with);
            times.push(build(&dir, &target));
        }
        let m = median(times.clone());
        println!(
            "{:<28} first build {first:>6.2} s, incremental median {m:.3} s (runs: {})",
            if with {
                "with #[light_model]"
            } else {
                "without the attribute"
            },
            times
                .iter()
                .map(|t| format!("{t:.3}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        results.push(m);
    }
    println!(
        "the attribute adds {:.3} s per incremental rebuild ({:.2}x the plain rebuild)",
        results[1] - results[0],
        results[1] / results[0]
    );
}
