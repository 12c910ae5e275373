//! Benchmark: frame time of each scene's specialised shader (equal lights in
//! loops), the same with every light written out, and the general (über)
//! shader, on the same adapter in one run, interleaved frame by frame,
//! median of 15 frames after 3 warm-up frames, 1024x1024.
//!
//! ```text
//! cargo run -p lighting-examples --example specialise --release
//! ```

use lighting_core::glam::Vec3;
use lighting_core::gpu::GpuContext;
use lighting_core::scene::{
    self, presets, Edge, Falloff, GBuffer, Geometry, GpuFrame, Light, LightKind, Scene, Shading,
    Terms,
};
use lighting_core::{Attenuation, SpotCone};

const SIZE: u32 = 1024;
const WARM_UP: usize = 3;
const FRAMES: usize = 15;

fn point(k: usize, n: usize) -> Light {
    let a = k as f32 / n as f32 * std::f32::consts::TAU;
    Light {
        kind: LightKind::Point {
            position: Vec3::new(3.0 * a.cos(), 1.5 + 0.5 * (k % 3) as f32, 3.0 * a.sin()),
            falloff: Falloff::Horner(Attenuation::new(1.0, 0.22, 0.2).expect("valid")),
        },
        colour: Vec3::new(0.5 + 0.5 * a.cos().abs(), 0.6, 0.5 + 0.5 * a.sin().abs())
            * (4.0 / n as f32),
        ambient_intensity: 0.02,
        diffuse_intensity: 1.0,
        terms: Terms::ALL,
        geometry: Geometry::Stable,
    }
}

fn spot(x: f32) -> Light {
    Light {
        kind: LightKind::Spot {
            position: Vec3::new(x, 5.0, 1.0),
            direction: Vec3::new(-x * 0.1, -1.0, -0.2).normalize(),
            falloff: Falloff::Horner(Attenuation::new(1.0, 0.09, 0.032).expect("valid")),
            edge: Edge::StableSoft(SpotCone::from_degrees(18.0).expect("valid")),
        },
        colour: Vec3::ONE,
        ambient_intensity: 0.02,
        diffuse_intensity: 1.0,
        terms: Terms::ALL,
        geometry: Geometry::Stable,
    }
}

fn with_lights(name: &str, lights: Vec<Light>) -> Scene {
    let d = presets::default_scene();
    Scene::new(name, lights, d.material, d.camera, d.objects).expect("a valid scene")
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let ctx = GpuContext::new()?;
    println!("adapter: {}", ctx.describe());
    println!("{SIZE}x{SIZE}, median of {FRAMES} frames after {WARM_UP} warm-up, specialised and general interleaved\n");
    let scenes = vec![
        with_lights("1 point light", vec![point(0, 1)]),
        with_lights("4 point lights", (0..4).map(|k| point(k, 4)).collect()),
        with_lights("16 point lights", (0..16).map(|k| point(k, 16)).collect()),
        with_lights("2 spot lights (stable edge)", vec![spot(-1.5), spot(1.5)]),
        presets::default_scene(),
    ];
    println!("| scene | specialised ms | unrolled ms | general ms | general / specialised time | specialised WGSL bytes | unrolled bytes | general WGSL bytes | WGSL ratio | images |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|");
    for s in &scenes {
        let g = GBuffer::of(s, SIZE, SIZE)?;
        let spec = Shading::of_scene(s)?;
        let unrolled = Shading::of_scene_unrolled(s)?;
        let general = Shading::general(s)?;
        let fs = GpuFrame::new(&ctx, &spec, &g)?;
        let fu = GpuFrame::new(&ctx, &unrolled, &g)?;
        let fg = GpuFrame::new(&ctx, &general, &g)?;
        for _ in 0..WARM_UP {
            fs.draw()?;
            fu.draw()?;
            fg.draw()?;
        }
        let (mut ts, mut tu, mut tg) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..FRAMES {
            ts.push(fs.draw()?);
            tu.push(fu.draw()?);
            tg.push(fg.draw()?);
        }
        let (a, b) = (fs.read()?, fg.read()?);
        let (ulps, differ) = scene::image_ulps(&a, &b);
        let (ulps_u, differ_u) = scene::image_ulps(&a, &fu.read()?);
        let differ = differ + differ_u;
        let ulps = ulps.max(ulps_u);
        let (ms, mu, mg) = (median(ts), median(tu), median(tg));
        let same = if differ == 0 {
            "bit for bit".to_string()
        } else {
            format!("{differ} px differ, max {ulps} ULP")
        };
        println!(
            "| {} | {ms:.2} | {mu:.2} | {mg:.2} | {:.2}x | {} | {} | {} | {:.2} | {same} |",
            s.name,
            mg / ms,
            spec.wgsl.len(),
            unrolled.wgsl.len(),
            general.wgsl.len(),
            spec.wgsl.len() as f64 / general.wgsl.len() as f64
        );
    }
    Ok(())
}
