//! Prints the WGSL of the lecture's light model, evaluates it on the CPU and
//! shows what a scene that needs only spot lights would include.

use lighting_core::glam::Vec3;
use lighting_core::light::{self, Material, PointLight, SpotLight};
use lighting_core::{ogre, select};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--wgsl") {
        print!("{}", light::WGSL);
        return Ok(());
    }
    println!(
        "light model: {} items, {} bytes of naga-validated WGSL",
        light::ITEMS.len(),
        light::WGSL.len()
    );
    println!("\n// --- the lecture's attenuation, as WGSL ---");
    println!("{}", select(light::ITEMS, &["attenuation"])?);

    println!("--- attenuation on the CPU: f32 function and its f64 twin (Ogre range 50) ---");
    let a = ogre::RANGE_50.attenuation;
    for d in [0.0f32, 1.0, 5.0, 10.0, 25.0, 50.0] {
        let f = light::attenuation(d, a.constant, a.linear, a.quadratic);
        let r = light::f64::attenuation(
            d as f64,
            a.constant as f64,
            a.linear as f64,
            a.quadratic as f64,
        );
        println!(
            "  d = {d:>5}: f32 {f:.9}  f64 {r:.9}  diff {:.2e}",
            (f as f64 - r).abs()
        );
    }

    println!("\n--- the lecture's soft edge at a 0.01 deg cut-off ---");
    let cone = lighting_core::SpotCone::from_degrees(0.01)?;
    let inside = 0.005f64.to_radians();
    let dir = Vec3::NEG_Y;
    let ray = Vec3::new(inside.sin() as f32, -(inside.cos() as f32), 0.0);
    let naive = light::spot_fade(light::angle_to_fragment(ray, dir), cone.cos_cutoff);
    let stable = light::spot_fade_stable(ray, dir, cone.scale);
    println!(
        "  f32 cos(cut-off) = {} (1 - cos is {} in f32)",
        cone.cos_cutoff,
        1.0 - cone.cos_cutoff
    );
    println!("  lecture fade: {naive}   stable fade: {stable}   exact: 0.75");

    let point = PointLight::new(Vec3::ONE, 0.1, Vec3::new(0.0, 3.0, 0.0), 1.0, a)?;
    let spot = SpotLight::new(point, Vec3::NEG_Y, 25.0)?;
    let material = Material::new(0.5, 32.0)?;
    let c = light::spot_light(
        spot,
        material,
        Vec3::ZERO,
        Vec3::Y,
        Vec3::new(0.0, 2.0, 4.0),
    );
    println!("\n--- a spot light on the CPU: colour {c:.6} ---");
    let spot_only = select(light::ITEMS, &["spot_light_stable"])?;
    println!(
        "a scene with only stable spot lights needs {} of {} WGSL bytes (no directional light, no PBR falloffs)",
        spot_only.len(),
        light::WGSL.len()
    );
    Ok(())
}
