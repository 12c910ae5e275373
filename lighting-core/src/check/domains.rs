//! Input domains for every function of the light model, from generators.
//!
//! - [`Domain::Typical`]: what a scene uses (distances up to 100, the Ogre
//!   rows, cut-offs of 5-60 deg, shininess 8-128).
//! - [`Domain::Stiff`]: coefficients spread over many orders of magnitude,
//!   cut-offs from 0.01 deg to 2 deg, inner cone almost equal to the outer,
//!   shininess up to 2048.
//! - [`Domain::Extreme`]: d = 0, d near where f32 `d * d` overflows
//!   (1.8e19), subnormals, the light exactly at the fragment, exactly on the
//!   cut-off, huge world coordinates.
//!
//! Generators are deterministic (a fixed-seed xorshift), so every run and
//! every adapter sees the same inputs.
//!
//! ```
//! use lighting_core::domains::{self, Domain};
//! let args = domains::attenuation(Domain::Stiff, 100);
//! assert_eq!(args.len(), 100);
//! assert!(args.iter().all(|a| a.1 > 0.0)); // the constant stays positive
//! ```

use glam::Vec3;

use crate::light::{DirectionalLight, Material, PointLight, SpotLight};

/// Calls `$mac!($($pre)* name => generator, ..)` with every function of the
/// shipped light model (`light::kernels::name`) and the generator of its
/// input domains in this module: one list for the parity suite, the report
/// and the second-implementation run.
///
/// ```
/// macro_rules! count {
///     ($n:ident, $( $kernel:ident => $gen:path ),* $(,)?) => {
///         $( $n += $gen(lighting_core::domains::Domain::Typical, 1).len(); )*
///     };
/// }
/// let mut n = 0;
/// lighting_core::with_light_kernels!(count!(n,));
/// assert_eq!(n, lighting_core::domains::LIGHT_KERNELS);
/// ```
#[macro_export]
macro_rules! with_light_kernels {
    ($mac:ident ! ($($pre:tt)*)) => {
        $mac!($($pre)*
            ambient => $crate::domains::ambient,
            diffuse_factor => $crate::domains::diffuse_factor,
            specular_factor => $crate::domains::specular_factor,
            phong => $crate::domains::phong,
            directional_light => $crate::domains::directional_light,
            linear_falloff => $crate::domains::linear_falloff,
            attenuation => $crate::domains::attenuation,
            attenuation_clamped => $crate::domains::attenuation,
            attenuation_horner => $crate::domains::attenuation,
            attenuation_fma => $crate::domains::attenuation,
            point_light => $crate::domains::point_light_args,
            point_light_stable => $crate::domains::point_light_args,
            angle_to_fragment => $crate::domains::rays,
            hard_cutoff => $crate::domains::angle_and_cutoff,
            spot_fade => $crate::domains::angle_and_cutoff,
            spot_light => $crate::domains::spot_light_args,
            spot_light_stable => $crate::domains::spot_light_args,
            shade => $crate::domains::shade,
            stable_length => $crate::domains::vectors,
            safe_normalize => $crate::domains::vectors,
            half_difference => $crate::domains::position_pairs,
            one_minus_dot => $crate::domains::rays,
            spot_fade_stable => $crate::domains::rays_with_cone,
            hard_cutoff_stable => $crate::domains::rays_with_one_minus_cos,
            cull_radius => $crate::domains::cull_radius,
            inverse_square_windowed => $crate::domains::distance_and_range,
            gltf_range_attenuation => $crate::domains::gltf_distance_and_range,
            unreal_inverse_square => $crate::domains::distances,
            smooth_cone => $crate::domains::smooth_cone,
            inverse_square_windowed_from_squares => $crate::domains::squares_and_inverse_range,
            gltf_viewer_spot_edge => $crate::domains::cone_cosines,
            blinn_phong_specular => $crate::domains::specular_factor,
            blinn_phong_normalized => $crate::domains::specular_factor,
            ggx_distribution => $crate::domains::dot_and_roughness,
            ggx_distribution_stable => $crate::domains::normal_half_roughness,
            smith_ggx_correlated => $crate::domains::dots_and_roughness,
            fresnel_schlick => $crate::domains::fresnel,
            burley_diffuse => $crate::domains::burley,
            microfacet_specular => $crate::domains::microfacet,
        )
    };
}
use crate::model::lights::{SmoothCone, SpotCone, OGRE_PRESETS};

/// Which inputs to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Domain {
    Typical,
    Stiff,
    Extreme,
}

impl Domain {
    pub const ALL: [Domain; 3] = [Domain::Typical, Domain::Stiff, Domain::Extreme];

    pub fn name(self) -> &'static str {
        match self {
            Domain::Typical => "typical",
            Domain::Stiff => "stiff",
            Domain::Extreme => "extreme",
        }
    }
}

/// A small deterministic generator (xorshift64*).
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f32 {
        (lo + (hi - lo) * self.unit()) as f32
    }
    /// Log-uniform in [10^lo, 10^hi].
    pub fn decades(&mut self, lo: f64, hi: f64) -> f32 {
        10f64.powf(lo + (hi - lo) * self.unit()) as f32
    }
    /// One element of a non-empty array, uniformly. An empty array is a
    /// compile-time error; [`Rng::choose`] takes a slice.
    ///
    /// ```
    /// let mut rng = lighting_core::domains::Rng::new(7);
    /// assert!([1.0f32, 2.0, 3.0].contains(&rng.pick(&[1.0, 2.0, 3.0])));
    /// assert_eq!(rng.choose::<f32>(&[]), None);
    /// ```
    pub fn pick<T: Copy, const N: usize>(&mut self, xs: &[T; N]) -> T {
        const { assert!(N > 0, "Rng::pick needs a non-empty array") };
        xs[(self.next_u64() % N as u64) as usize]
    }
    /// One element of a slice, uniformly; `None` for an empty slice.
    pub fn choose<T: Copy>(&mut self, xs: &[T]) -> Option<T> {
        if xs.is_empty() {
            return None;
        }
        Some(xs[(self.next_u64() % xs.len() as u64) as usize])
    }
    pub fn unit_vec(&mut self) -> Vec3 {
        loop {
            let v = glam::DVec3::new(
                self.unit() * 2.0 - 1.0,
                self.unit() * 2.0 - 1.0,
                self.unit() * 2.0 - 1.0,
            );
            let l = v.length();
            if l > 0.1 && l <= 1.0 {
                return (v / l).as_vec3();
            }
        }
    }
}

/// Distances that f32 treats badly.
pub const EXTREME_DISTANCES: [f32; 10] = [
    0.0, 1.0e-40, 1.0e-30, 1.0e-20, 1.0e-10, 1.0e10, 1.0e18, 1.8e19, 1.0e20, 3.0e30,
];

fn distance(rng: &mut Rng, d: Domain) -> f32 {
    match d {
        Domain::Typical => rng.range(0.0, 100.0),
        Domain::Stiff => rng.decades(-6.0, 6.0),
        Domain::Extreme => rng.pick(&EXTREME_DISTANCES),
    }
}

fn coefficients(rng: &mut Rng, d: Domain) -> (f32, f32, f32) {
    match d {
        Domain::Typical => {
            let p = rng.pick(&OGRE_PRESETS).attenuation;
            (p.constant, p.linear, p.quadratic)
        }
        Domain::Stiff => (
            rng.decades(-3.0, 3.0),
            rng.decades(-8.0, 2.0),
            rng.decades(-10.0, 2.0),
        ),
        Domain::Extreme => (
            rng.pick(&[1.0e-30, 1.0e-6, 1.0, 1.0e6]),
            rng.pick(&[0.0, 1.0e-30, 1.0, 1.0e10]),
            rng.pick(&[0.0, 1.0e-38, 1.0, 1.0e30]),
        ),
    }
}

fn cutoff_degrees(rng: &mut Rng, d: Domain) -> f64 {
    match d {
        Domain::Typical => rng.range(5.0, 60.0) as f64,
        Domain::Stiff => rng.decades(-2.0, std::f64::consts::LOG10_2) as f64,
        Domain::Extreme => rng.pick(&[1.0e-4, 1.0e-3, 0.014, 89.999, 90.0]),
    }
}

fn position(rng: &mut Rng, d: Domain) -> Vec3 {
    match d {
        Domain::Typical => Vec3::new(
            rng.range(-20.0, 20.0),
            rng.range(-20.0, 20.0),
            rng.range(-20.0, 20.0),
        ),
        Domain::Stiff => rng.unit_vec() * rng.decades(-4.0, 5.0),
        Domain::Extreme => rng.unit_vec() * rng.pick(&[0.0, 1.0e-38, 1.0e5, 1.0e19]),
    }
}

/// A unit vector at `angle` (radians, f64) from `axis`.
fn at_angle(rng: &mut Rng, axis: Vec3, angle: f64) -> Vec3 {
    let a = axis.as_dvec3();
    let mut p = rng.unit_vec().as_dvec3();
    p -= a * a.dot(p);
    let p = if p.length() < 1e-6 {
        a.any_orthonormal_vector()
    } else {
        p.normalize()
    };
    (a * angle.cos() + p * angle.sin()).as_vec3()
}

fn material(rng: &mut Rng, d: Domain) -> Material {
    let shininess = match d {
        Domain::Typical => rng.range(8.0, 128.0),
        Domain::Stiff => rng.decades(0.0, 3.31),
        Domain::Extreme => rng.pick(&[0.0, 1.0, 1.0e4]),
    };
    Material {
        specular_intensity: rng.range(0.0, 1.0),
        shininess,
    }
}

fn point_light(rng: &mut Rng, d: Domain) -> PointLight {
    let (constant, linear, quadratic) = coefficients(rng, d);
    PointLight {
        colour: Vec3::new(
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
        ),
        ambient_intensity: rng.range(0.0, 0.3),
        position: position(rng, d),
        diffuse_intensity: rng.range(0.2, 1.0),
        constant,
        linear,
        quadratic,
        clamp_to_one: (rng.next_u64() % 2) as u32,
    }
}

fn spot_light(rng: &mut Rng, d: Domain) -> SpotLight {
    let cone = SpotCone::from_degrees(cutoff_degrees(rng, d)).unwrap_or(SpotCone {
        cos_cutoff: 0.9,
        one_minus_cos: 0.1,
        scale: 10.0,
        offset: -9.0,
    });
    SpotLight {
        point: point_light(rng, d),
        direction: rng.unit_vec(),
        cos_cutoff: cone.cos_cutoff,
        one_minus_cos_cutoff: cone.one_minus_cos,
        fade_scale: cone.scale,
    }
}

fn directional(rng: &mut Rng) -> DirectionalLight {
    DirectionalLight {
        colour: Vec3::new(
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
            rng.range(0.0, 1.0),
        ),
        ambient_intensity: rng.range(0.0, 0.3),
        direction: rng.unit_vec(),
        diffuse_intensity: rng.range(0.0, 1.0),
    }
}

/// A fragment near a spot light, often inside its cone: (frag_pos, ray) with
/// the ray from the light to the fragment at a chosen angle from the axis.
fn fragment_in_cone(rng: &mut Rng, light: &SpotLight, d: Domain) -> Vec3 {
    let cutoff = (light.cos_cutoff as f64)
        .acos()
        .max(2.0 * ((light.one_minus_cos_cutoff as f64) / 2.0).sqrt().asin());
    let angle = match d {
        Domain::Extreme => rng.pick(&[0.0, cutoff, cutoff * 0.999_999, cutoff * 1.000_001]),
        _ => cutoff * rng.unit() * 1.3,
    };
    let ray = at_angle(rng, light.direction, angle);
    let dist = match d {
        Domain::Extreme => rng.pick(&[0.0, 1.0e-20, 1.0, 1.0e19]),
        _ => rng.range(0.1, 30.0),
    };
    light.point.position + ray * dist
}

fn gen<T>(n: usize, seed: u64, mut f: impl FnMut(&mut Rng) -> T) -> Vec<T> {
    let mut rng = Rng::new(seed);
    (0..n).map(|_| f(&mut rng)).collect()
}

pub fn ambient(d: Domain, n: usize) -> Vec<(Vec3, f32)> {
    gen(n, 1, |r| {
        (
            Vec3::new(r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0)),
            match d {
                Domain::Extreme => r.pick(&[0.0, 1.0e-40, 1.0e30]),
                _ => r.range(0.0, 1.0),
            },
        )
    })
}

pub fn diffuse_factor(d: Domain, n: usize) -> Vec<(Vec3, Vec3)> {
    gen(n, 2, |r| {
        let nrm = r.unit_vec();
        let angle = match d {
            Domain::Typical => r.unit() * std::f64::consts::PI,
            Domain::Stiff => std::f64::consts::FRAC_PI_2 + (r.unit() - 0.5) * 1e-4,
            Domain::Extreme => r.pick(&[0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI]),
        };
        (nrm, at_angle(r, nrm, angle))
    })
}

pub fn specular_factor(d: Domain, n: usize) -> Vec<(Vec3, Vec3, Vec3, f32)> {
    gen(n, 3, |r| {
        let nrm = r.unit_vec();
        let angle = r.unit() * 1.4;
        let l = at_angle(r, nrm, angle);
        let reflected = (-l.as_dvec3()).reflect(nrm.as_dvec3()).as_vec3();
        let spread = match d {
            Domain::Typical => 0.5,
            Domain::Stiff => 1e-3,
            Domain::Extreme => 0.0,
        };
        let angle = r.unit() * spread;
        let e = at_angle(r, reflected, angle);
        (nrm, l, e, material(r, d).shininess)
    })
}

pub fn phong(d: Domain, n: usize) -> Vec<(Vec3, f32, f32, Vec3, Material, Vec3, Vec3)> {
    let s = specular_factor(d, n);
    gen(n, 4, |r| {
        let (nrm, l, e, _) = s[(r.next_u64() % n as u64) as usize];
        (
            Vec3::new(r.range(0.0, 1.0), 0.5, 1.0),
            r.range(0.0, 0.3),
            r.range(0.0, 1.0),
            l,
            material(r, d),
            nrm,
            e,
        )
    })
}

pub fn directional_light(d: Domain, n: usize) -> Vec<(DirectionalLight, Material, Vec3, Vec3)> {
    gen(n, 5, |r| {
        (directional(r), material(r, d), r.unit_vec(), r.unit_vec())
    })
}

pub fn linear_falloff(d: Domain, n: usize) -> Vec<(f32, f32)> {
    gen(n, 6, |r| {
        (
            distance(r, d),
            match d {
                Domain::Typical => r.range(1.0, 200.0),
                Domain::Stiff => r.decades(-3.0, 6.0),
                Domain::Extreme => r.pick(&[1.0e-30, 1.0, 1.0e30]),
            },
        )
    })
}

pub fn attenuation(d: Domain, n: usize) -> Vec<(f32, f32, f32, f32)> {
    gen(n, 7, |r| {
        let (c, l, q) = coefficients(r, d);
        (distance(r, d), c, l, q)
    })
}

pub fn cull_radius(d: Domain, n: usize) -> Vec<(f32, f32, f32, f32)> {
    gen(n, 8, |r| {
        let (c, l, q) = coefficients(r, d);
        let t = match d {
            Domain::Typical => r.pick(&[1.0 / 255.0, 0.01, 0.05]),
            Domain::Stiff => r.decades(-6.0, -0.5),
            Domain::Extreme => r.pick(&[1.0e-30, 1.0e-10, 0.999_999]),
        };
        (c, l, q, t)
    })
}

pub fn point_light_args(d: Domain, n: usize) -> Vec<(PointLight, Material, Vec3, Vec3, Vec3)> {
    gen(n, 9, |r| {
        let light = point_light(r, d);
        let frag = match d {
            Domain::Extreme if r.unit() < 0.5 => light.position,
            _ => position(r, d),
        };
        (
            light,
            material(r, d),
            frag,
            r.unit_vec(),
            frag + r.unit_vec() * 5.0,
        )
    })
}

pub fn angle_and_cutoff(d: Domain, n: usize) -> Vec<(f32, f32)> {
    gen(n, 10, |r| {
        let cone = SpotCone::from_degrees(cutoff_degrees(r, d)).unwrap_or(SpotCone {
            cos_cutoff: 0.5,
            one_minus_cos: 0.5,
            scale: 2.0,
            offset: -1.0,
        });
        let cut = (cone.cos_cutoff as f64).acos();
        let a = match d {
            Domain::Extreme => r.pick(&[cone.cos_cutoff, 1.0, 0.0]),
            _ => (cut * r.unit() * 1.2).cos() as f32,
        };
        (a, cone.cos_cutoff)
    })
}

pub fn rays(d: Domain, n: usize) -> Vec<(Vec3, Vec3)> {
    gen(n, 11, |r| {
        let axis = r.unit_vec();
        let angle = match d {
            Domain::Typical => r.unit() * 1.0,
            Domain::Stiff => r.decades(-4.0, -1.5) as f64,
            Domain::Extreme => r.pick(&[0.0, 1.0e-7, std::f64::consts::PI]),
        };
        (at_angle(r, axis, angle), axis)
    })
}

/// Pairs of positions: a scene's, positions over many orders of magnitude,
/// and, in the extreme domain, the same point twice and coordinates of
/// opposite sign near `f32::MAX` (where the naive `a - b` overflows).
pub fn position_pairs(d: Domain, n: usize) -> Vec<(Vec3, Vec3)> {
    gen(n, 16, |r| {
        let a = position(r, d);
        match (d, r.next_u64() % 3) {
            (Domain::Extreme, 0) => (a, a),
            (Domain::Extreme, 1) => {
                let big = r.pick(&[1.0e38, 3.0e38, f32::MAX]);
                (r.unit_vec() * big, -r.unit_vec() * big)
            }
            _ => (a, position(r, d)),
        }
    })
}

pub fn rays_with_cone(d: Domain, n: usize) -> Vec<(Vec3, Vec3, f32)> {
    gen(n, 12, |r| {
        let light = spot_light(r, d);
        let frag = fragment_in_cone(r, &light, d);
        let ray = (frag - light.point.position)
            .as_dvec3()
            .normalize_or_zero()
            .as_vec3();
        (ray, light.direction, light.fade_scale.min(f32::MAX))
    })
}

pub fn rays_with_one_minus_cos(d: Domain, n: usize) -> Vec<(Vec3, Vec3, f32)> {
    rays_with_cone(d, n)
        .into_iter()
        .map(|(ray, dir, scale)| (ray, dir, if scale > 0.0 { 1.0 / scale } else { 1.0 }))
        .collect()
}

pub fn spot_light_args(d: Domain, n: usize) -> Vec<(SpotLight, Material, Vec3, Vec3, Vec3)> {
    gen(n, 13, |r| {
        let light = spot_light(r, d);
        let frag = fragment_in_cone(r, &light, d);
        (
            light,
            material(r, d),
            frag,
            r.unit_vec(),
            frag + r.unit_vec() * 3.0,
        )
    })
}

pub fn shade(d: Domain, n: usize) -> Vec<crate::ShadeArgs> {
    gen(n, 14, |r| {
        let frag = position(r, d);
        (
            std::array::from_fn(|_| directional(r)),
            (r.next_u64() % 5) as u32,
            std::array::from_fn(|_| point_light(r, d)),
            (r.next_u64() % 5) as u32,
            std::array::from_fn(|_| spot_light(r, d)),
            (r.next_u64() % 5) as u32,
            material(r, d),
            frag,
            r.unit_vec(),
            frag + r.unit_vec() * 4.0,
        )
    })
}

pub fn vectors(d: Domain, n: usize) -> Vec<(Vec3,)> {
    gen(n, 15, |r| {
        let s = match d {
            Domain::Typical => r.range(0.01, 100.0),
            Domain::Stiff => r.decades(-18.0, 18.0),
            Domain::Extreme => r.pick(&[0.0, 1.0e-40, 1.0e-20, 1.0e19, 1.0e20, 3.0e38]),
        };
        (r.unit_vec() * s,)
    })
}

pub fn distance_and_range(d: Domain, n: usize) -> Vec<(f32, f32)> {
    gen(n, 16, |r| {
        let range = match d {
            Domain::Typical => r.range(1.0, 100.0),
            Domain::Stiff => r.decades(-3.0, 6.0),
            Domain::Extreme => r.pick(&[1.0e-20, 1.0, 1.0e30]),
        };
        (distance(r, d), range)
    })
}

pub fn distances(d: Domain, n: usize) -> Vec<(f32,)> {
    gen(n, 17, |r| (distance(r, d),))
}

/// A cone's inner and outer half-angles in degrees: wide, narrow-ramped
/// (stiff), or hard (inner = outer) on the extreme domain.
fn cone_degrees(r: &mut Rng, d: Domain) -> (f64, f64) {
    match d {
        Domain::Typical => {
            let o = r.range(10.0, 60.0) as f64;
            (o * r.unit(), o)
        }
        Domain::Stiff => {
            let o = r.range(1.0, 45.0) as f64;
            (o - r.decades(-3.0, -1.0) as f64, o)
        }
        Domain::Extreme => {
            let o = r.pick(&[1.0e-3, 45.0, 90.0]);
            (o, o)
        }
    }
}

pub fn smooth_cone(d: Domain, n: usize) -> Vec<(f32, f32, f32)> {
    gen(n, 18, |r| {
        let (inner, outer) = cone_degrees(r, d);
        let cone = SmoothCone::from_degrees(inner, outer).unwrap_or(SmoothCone {
            scale: 1.0,
            offset: 0.0,
        });
        let angle = outer.to_radians() * r.unit() * 1.2;
        (angle.cos() as f32, cone.scale, cone.offset)
    })
}

/// How many functions [`with_light_kernels!`] lists.
pub const LIGHT_KERNELS: usize = 39;

/// `distance_and_range`, with lights without a range (0 and infinity) on
/// the extreme domain.
pub fn gltf_distance_and_range(d: Domain, n: usize) -> Vec<(f32, f32)> {
    gen(n, 19, |r| {
        let range = match d {
            Domain::Typical => r.range(1.0, 100.0),
            Domain::Stiff => r.decades(-3.0, 6.0),
            Domain::Extreme => r.pick(&[1.0e-20, 1.0, 1.0e30, 0.0, f32::INFINITY]),
        };
        (distance(r, d), range)
    })
}

/// Bevy's form: the squared distance and the inverse squared range.
pub fn squares_and_inverse_range(d: Domain, n: usize) -> Vec<(f32, f32)> {
    distance_and_range(d, n)
        .into_iter()
        .map(|(x, range)| {
            let (x, range) = (x as f64, range as f64);
            (
                (x * x).min(f32::MAX as f64) as f32,
                (1.0 / (range * range)) as f32,
            )
        })
        .collect()
}

/// A spot's `(cos_angle, cos_outer, cos_inner)`: cones as
/// [`smooth_cone`] draws them (hard ones, with inner = outer, on the
/// extreme domain), angles inside, across and outside the edge.
pub fn cone_cosines(d: Domain, n: usize) -> Vec<(f32, f32, f32)> {
    gen(n, 20, |r| {
        let (inner, outer) = cone_degrees(r, d);
        let angle = outer * 1.3 * r.unit();
        (
            angle.to_radians().cos() as f32,
            outer.to_radians().cos() as f32,
            inner.to_radians().cos() as f32,
        )
    })
}

/// A roughness (the perceptual roughness squared): rough to mirror-like;
/// 0 and 1 on the extreme domain.
fn roughness(r: &mut Rng, d: Domain) -> f32 {
    match d {
        Domain::Typical => r.range(0.05, 1.0),
        Domain::Stiff => r.decades(-4.0, -1.0),
        Domain::Extreme => r.pick(&[0.0, 1.0e-4, 1.0]),
    }
}

/// A cosine between two unit vectors: any, near 1 (stiff), 0 or 1.
fn cosine(r: &mut Rng, d: Domain) -> f32 {
    match d {
        Domain::Typical => r.range(0.0, 1.0),
        Domain::Stiff => 1.0 - r.decades(-7.0, -2.0),
        Domain::Extreme => r.pick(&[0.0, 1.0, 1.0e-4]),
    }
}

/// `(n.h, roughness)` for [`crate::light::ggx_distribution`].
pub fn dot_and_roughness(d: Domain, n: usize) -> Vec<(f32, f32)> {
    gen(n, 21, |r| (cosine(r, d), roughness(r, d)))
}

/// `(normal, half vector, roughness)`: the half vector near the normal on
/// the stiff domain, where a smooth surface's highlight peaks.
pub fn normal_half_roughness(d: Domain, n: usize) -> Vec<(Vec3, Vec3, f32)> {
    gen(n, 22, |r| {
        let nrm = r.unit_vec();
        let angle = match d {
            Domain::Typical => r.unit() * 1.5,
            Domain::Stiff => r.decades(-5.0, -2.0) as f64,
            Domain::Extreme => r.pick(&[0.0, 1.0e-7, std::f64::consts::FRAC_PI_2]),
        };
        (nrm, at_angle(r, nrm, angle), roughness(r, d))
    })
}

/// `(n.v, n.l, roughness)` for [`crate::light::smith_ggx_correlated`]:
/// positive cosines (the engines clamp n.v to 1e-4).
pub fn dots_and_roughness(d: Domain, n: usize) -> Vec<(f32, f32, f32)> {
    gen(n, 23, |r| {
        let a = cosine(r, d).max(1.0e-4);
        let b = cosine(r, d).max(1.0e-4);
        (a, b, roughness(r, d))
    })
}

/// `(v.h, f0, f90)` for [`crate::light::fresnel_schlick`]: dielectric and
/// metallic reflectances.
pub fn fresnel(d: Domain, n: usize) -> Vec<(f32, Vec3, f32)> {
    gen(n, 24, |r| {
        let f0 = match d {
            Domain::Extreme => Vec3::splat(r.pick(&[0.0, 1.0])),
            _ => Vec3::new(r.range(0.02, 1.0), r.range(0.02, 1.0), r.range(0.02, 1.0)),
        };
        (cosine(r, d), f0, 1.0)
    })
}

/// `(n.v, n.l, l.h, roughness)` for [`crate::light::burley_diffuse`].
pub fn burley(d: Domain, n: usize) -> Vec<(f32, f32, f32, f32)> {
    gen(n, 25, |r| {
        (cosine(r, d), cosine(r, d), cosine(r, d), roughness(r, d))
    })
}

/// `(normal, to_light, to_eye, roughness, f0)` for
/// [`crate::light::microfacet_specular`]: the eye near the mirror direction
/// on the stiff domain, grazing light and view on the extreme one.
pub fn microfacet(d: Domain, n: usize) -> Vec<(Vec3, Vec3, Vec3, f32, Vec3)> {
    let s = specular_factor(d, n);
    gen(n, 26, |r| {
        let (nrm, l, e, _) = s[(r.next_u64() % n.max(1) as u64) as usize];
        (nrm, l, e, roughness(r, d), Vec3::splat(r.range(0.02, 1.0)))
    })
}
