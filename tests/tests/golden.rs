//! Golden WGSL: the generated text of every sample model, committed under
//! tests/golden/ and compared here, so any change to the translation shows up
//! as a diff in review. Bless new output with
//! `BLESS=1 cargo test -p lighting-tests --test golden`.

use lighting_core::GpuStruct;
use lighting_tests::{falloff, semantics, shapes, subset};
use std::path::PathBuf;

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("golden")
}

fn cases() -> Vec<(&'static str, String)> {
    vec![
        ("light", lighting_core::light::WGSL.to_string()),
        ("subset", subset::WGSL.to_string()),
        ("semantics", semantics::WGSL.to_string()),
        ("shapes", shapes::WGSL.to_string()),
        ("falloff", falloff::WGSL.to_string()),
        ("many-lights", lighting_tests::many_lights::WGSL.to_string()),
        (
            "kernel-weighted",
            lighting_tests::many_lights::kernels::weighted.info.shader(),
        ),
        (
            "kernel-attenuation",
            lighting_core::light::kernels::attenuation.shader(),
        ),
        (
            "kernel-spot-light",
            lighting_core::light::kernels::spot_light.shader(),
        ),
        (
            "round-trip-nested",
            <shapes::Nested as GpuStruct>::ROUND_TRIP_SHADER.to_string(),
        ),
    ]
}

#[test]
fn generated_wgsl_matches_the_golden_files() {
    let bless = std::env::var("BLESS").map(|v| v == "1").unwrap_or(false);
    let mut stale = Vec::new();
    for (name, text) in cases() {
        let path = golden_dir().join(format!("{name}.wgsl"));
        if bless {
            std::fs::write(&path, text).expect("write golden file");
            continue;
        }
        match std::fs::read_to_string(&path) {
            Ok(golden) if golden == text => {}
            Ok(golden) => {
                let line = golden
                    .lines()
                    .zip(text.lines())
                    .position(|(a, b)| a != b)
                    .map(|i| i + 1)
                    .unwrap_or(golden.lines().count().min(text.lines().count()) + 1);
                stale.push(format!(
                    "{name}.wgsl differs from the generated WGSL from line {line}"
                ));
            }
            Err(e) => stale.push(format!("{name}.wgsl: {e}")),
        }
    }
    assert!(
        stale.is_empty(),
        "golden WGSL is out of date (review the change, then bless with BLESS=1):\n  {}",
        stale.join("\n  ")
    );
}

/// Every committed golden file parses and validates with naga against the
/// WebGPU baseline, independently of the macro.
#[test]
fn every_golden_file_validates_with_naga() {
    let mut count = 0;
    for entry in std::fs::read_dir(golden_dir()).expect("golden dir") {
        let path = entry.expect("entry").path();
        if path.extension().map(|e| e != "wgsl").unwrap_or(true) {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("read");
        let module = naga::front::wgsl::parse_str(&text)
            .unwrap_or_else(|e| panic!("{}: {}", path.display(), e.emit_to_string(&text)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::empty(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{}: {}", path.display(), e.emit_to_string(&text)));
        count += 1;
    }
    assert!(
        count >= cases().len(),
        "expected at least {} golden files, found {count}",
        cases().len()
    );
}

/// Each kernel's shader is assembled at run time from pieces the macro
/// validated together in one module (the items the function needs, by
/// `select`, and the kernel's own bindings and entry points): each of them
/// also validates alone, and holds only that kernel's entry points. The
/// macro validates one kernel per signature (the others are the same text
/// up to names): the attenuation variants share `attenuation`'s, so their
/// shaders are validated here for the first time.
#[test]
fn kernel_shaders_validate_alone() {
    use lighting_core::light::kernels as k;
    let shaders = [
        ("attenuation", k::attenuation.shader()),
        ("attenuation_clamped", k::attenuation_clamped.shader()),
        ("attenuation_horner", k::attenuation_horner.shader()),
        ("attenuation_fma", k::attenuation_fma.shader()),
        ("spot_light", k::spot_light.shader()),
        ("spot_light_stable", k::spot_light_stable.shader()),
        ("shade", k::shade.shader()),
        ("scene_light", k::scene_light.shader()),
        ("cull_radius", k::cull_radius.shader()),
        (
            "mat4_mat",
            lighting_tests::matrices::kernels::mat4_mat.shader(),
        ),
        (
            "transformed",
            lighting_tests::matrices::kernels::transformed.shader(),
        ),
        (
            "weighted",
            lighting_tests::many_lights::kernels::weighted.info.shader(),
        ),
    ];
    for (name, text) in &shaders {
        let module = naga::front::wgsl::parse_str(text)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(text)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::empty(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(text)));
        // Only what the function needs: no other kernel's entry points.
        assert_eq!(module.entry_points.len(), 3, "{name}");
    }
}
