//! Benchmark: a light-model function called from another crate against the
//! same code written in the calling crate. `lighting_core::light::point_light`
//! and `spot_light` are compiled in lighting-core; `here::point_light` and
//! `here::spot_light` below are the same source, a plain Rust copy in this
//! crate (the baseline; the run first checks that both give the same bits on
//! every input). Each round times both over the same inputs, interleaved;
//! the figures are medians.
//!
//! ```text
//! cargo run -p lighting-examples --example cross_crate --release [-- ROUNDS]
//! ```

use std::hint::black_box;
use std::time::Instant;

use lighting_core::glam::Vec3;
use lighting_core::light::{self, Material, PointLight, SpotLight};

/// The baseline: the lecture's point and spot light as a user would write
/// them in place, on lighting-core's structs. Keep it the same source as
/// `lighting_core::light` (the run stops if the bits differ).
mod here {
    use super::*;

    fn ambient(colour: Vec3, ambient_intensity: f32) -> Vec3 {
        colour * ambient_intensity
    }

    fn diffuse_factor(normal: Vec3, to_light: Vec3) -> f32 {
        normal.dot(to_light).max(0.0)
    }

    fn specular_factor(normal: Vec3, to_light: Vec3, to_eye: Vec3, shininess: f32) -> f32 {
        if normal.dot(to_light) <= 0.0 {
            return 0.0;
        }
        let reflected = (-to_light).reflect(normal);
        let s = reflected.dot(to_eye).max(0.0);
        if s <= 0.0 {
            0.0
        } else {
            s.powf(shininess)
        }
    }

    fn phong(
        colour: Vec3,
        ambient_intensity: f32,
        diffuse_intensity: f32,
        to_light: Vec3,
        material: Material,
        normal: Vec3,
        to_eye: Vec3,
    ) -> Vec3 {
        let a = ambient(colour, ambient_intensity);
        let d = colour * (diffuse_intensity * diffuse_factor(normal, to_light));
        let s = colour
            * (material.specular_intensity
                * specular_factor(normal, to_light, to_eye, material.shininess));
        a + d + s
    }

    fn attenuation(distance: f32, constant: f32, linear: f32, quadratic: f32) -> f32 {
        1.0 / (quadratic * distance * distance + linear * distance + constant)
    }

    pub fn point_light(
        light: PointLight,
        material: Material,
        frag_pos: Vec3,
        normal: Vec3,
        eye_pos: Vec3,
    ) -> Vec3 {
        let to_light_v = light.position - frag_pos;
        let distance = to_light_v.length();
        let to_light = to_light_v.normalize();
        let to_eye = (eye_pos - frag_pos).normalize();
        let colour = phong(
            light.colour,
            light.ambient_intensity,
            light.diffuse_intensity,
            to_light,
            material,
            normal,
            to_eye,
        );
        let mut a = attenuation(distance, light.constant, light.linear, light.quadratic);
        if light.clamp_to_one != 0 {
            a = a.min(1.0);
        }
        colour * a
    }

    fn spot_fade(angle_to_fragment: f32, cos_cutoff: f32) -> f32 {
        1.0 - (1.0 - angle_to_fragment) / (1.0 - cos_cutoff)
    }

    pub fn spot_light(
        light: SpotLight,
        material: Material,
        frag_pos: Vec3,
        normal: Vec3,
        eye_pos: Vec3,
    ) -> Vec3 {
        let ray = (frag_pos - light.point.position).normalize();
        let a = ray.dot(light.direction);
        if a > light.cos_cutoff {
            let colour = point_light(light.point, material, frag_pos, normal, eye_pos);
            colour * spot_fade(a, light.cos_cutoff)
        } else {
            Vec3::ZERO
        }
    }
}

/// Fragments on a 64x64 grid of a floor with a bumped normal, lit from above.
fn fragments() -> Vec<(Vec3, Vec3)> {
    (0..64 * 64)
        .map(|i| {
            let (x, z) = ((i % 64) as f32 / 8.0 - 4.0, (i / 64) as f32 / 8.0 - 4.0);
            let n = Vec3::new(0.1 * (x * 1.7).sin(), 1.0, 0.1 * (z * 2.3).cos()).normalize();
            (Vec3::new(x, 0.0, z), n)
        })
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

type Shade<L> = fn(L, Material, Vec3, Vec3, Vec3) -> Vec3;

/// Nanoseconds per call of `f` over every fragment, `reps` times.
fn time<L: Copy>(
    f: Shade<L>,
    l: L,
    m: Material,
    eye: Vec3,
    frags: &[(Vec3, Vec3)],
    reps: usize,
) -> f64 {
    let t = Instant::now();
    let mut acc = Vec3::ZERO;
    for _ in 0..reps {
        for &(p, n) in frags {
            acc += f(
                black_box(l),
                black_box(m),
                black_box(p),
                black_box(n),
                black_box(eye),
            );
        }
    }
    black_box(acc);
    t.elapsed().as_secs_f64() * 1e9 / (reps * frags.len()) as f64
}

/// Bit-equality of the two on every fragment: the baseline must be the same code.
fn same<L: Copy>(
    a: Shade<L>,
    b: Shade<L>,
    l: L,
    m: Material,
    eye: Vec3,
    frags: &[(Vec3, Vec3)],
) -> bool {
    frags.iter().all(|&(p, n)| {
        let (x, y) = (a(l, m, p, n, eye), b(l, m, p, n, eye));
        x.to_array().map(f32::to_bits) == y.to_array().map(f32::to_bits)
    })
}

fn main() {
    let rounds: usize = match std::env::args().nth(1).map(|a| a.parse()) {
        None => 15,
        Some(Ok(r)) if r > 0 => r,
        Some(_) => {
            eprintln!("usage: cross_crate [ROUNDS > 0]");
            std::process::exit(2);
        }
    };
    let frags = fragments();
    let material = Material {
        specular_intensity: 0.5,
        shininess: 32.0,
    };
    let eye = Vec3::new(0.0, 3.0, 6.0);
    let point = PointLight {
        colour: Vec3::new(1.0, 0.9, 0.8),
        ambient_intensity: 0.05,
        position: Vec3::new(0.5, 2.0, -0.5),
        diffuse_intensity: 0.9,
        constant: 1.0,
        linear: 0.09,
        quadratic: 0.032,
        clamp_to_one: 0,
    };
    let cos_cutoff = 25f64.to_radians().cos();
    let spot = SpotLight {
        point,
        direction: Vec3::new(0.2, -1.0, 0.1).normalize(),
        cos_cutoff: cos_cutoff as f32,
        one_minus_cos_cutoff: (1.0 - cos_cutoff) as f32,
        fade_scale: (1.0 / (1.0 - cos_cutoff)) as f32,
    };
    if !same(
        light::point_light,
        here::point_light,
        point,
        material,
        eye,
        &frags,
    ) || !same(
        light::spot_light,
        here::spot_light,
        spot,
        material,
        eye,
        &frags,
    ) {
        eprintln!("cross_crate: the in-crate copy no longer computes the same bits as lighting_core::light");
        std::process::exit(1);
    }
    // Repetitions for rounds of about 20 ms each.
    let mut reps = 1;
    while time(light::point_light, point, material, eye, &frags, reps)
        * ((reps * frags.len()) as f64)
        < 2e7
    {
        reps *= 2;
    }
    let (mut pl, mut ph, mut sl, mut sh) = (vec![], vec![], vec![], vec![]);
    for r in 0..rounds + 2 {
        let t = [
            time(light::point_light, point, material, eye, &frags, reps),
            time(here::point_light, point, material, eye, &frags, reps),
            time(light::spot_light, spot, material, eye, &frags, reps),
            time(here::spot_light, spot, material, eye, &frags, reps),
        ];
        // Two warm-up rounds.
        if r >= 2 {
            pl.push(t[0]);
            ph.push(t[1]);
            sl.push(t[2]);
            sh.push(t[3]);
        }
    }
    println!(
        "{} fragments x {reps} per round, median of {rounds} interleaved rounds; same bits on every input\n",
        frags.len()
    );
    println!("| function | from lighting-core ns | in this crate ns | ratio |");
    println!("|---|---:|---:|---:|");
    for (name, a, b) in [("point_light", pl, ph), ("spot_light", sl, sh)] {
        let (a, b) = (median(a), median(b));
        println!("| {name} | {a:.2} | {b:.2} | {:.3}x |", a / b);
    }
}
