//! Preset scenes: the default scene with every light kind, and the stiff
//! and extreme cases, each with the lecture's formulas and with the stable
//! ones.

use super::describe::*;
use super::gbuffer::GBuffer;
use crate::glam::Vec3;
use crate::{Attenuation, SmoothCone, SpotCone};

/// Every preset, one name each: `default`, then the stiff pairs.
pub const NAMES: [&str; 9] = [
    "default",
    "spot-0.5deg-lecture",
    "spot-0.5deg-stable",
    "spot-0.05deg-lecture",
    "spot-0.05deg-stable",
    "light-on-surface-lecture",
    "light-on-surface-stable",
    "far-light-lecture",
    "far-light-stable",
];

/// What each preset shows.
pub fn description(name: &str) -> &'static str {
    match name {
        "default" => "every light kind: a directional, two point and two spot lights, each with other formulas",
        n if n.starts_with("spot-0.5deg") => "a 0.5 deg spot light seen from close by",
        n if n.starts_with("spot-0.05deg") => "a 0.05 deg spot light: f32 cannot tell cos(0.05 deg) from 1 well",
        n if n.starts_with("light-on-surface") => "a point light exactly on the surface point seen at the image centre",
        n if n.starts_with("far-light") => "a light 1e6 units away, attenuation coefficients over 8 orders of magnitude",
        _ => "",
    }
}

fn material() -> SurfaceMaterial {
    SurfaceMaterial {
        specular_intensity: 0.6,
        shininess: 32.0,
    }
}

fn objects() -> Vec<Object> {
    vec![
        Object::Floor {
            height: 0.0,
            albedo: Vec3::new(0.8, 0.8, 0.78),
        },
        Object::Sphere {
            centre: Vec3::new(-1.6, 1.0, 0.0),
            radius: 1.0,
            albedo: Vec3::new(0.9, 0.35, 0.3),
        },
        Object::Cuboid {
            min: Vec3::new(0.8, 0.0, -1.2),
            max: Vec3::new(2.4, 1.4, 0.4),
            albedo: Vec3::new(0.3, 0.45, 0.9),
        },
        Object::Sphere {
            centre: Vec3::new(0.2, 0.45, 1.6),
            radius: 0.45,
            albedo: Vec3::new(0.4, 0.85, 0.4),
        },
    ]
}

fn camera() -> Camera {
    Camera {
        eye: Vec3::new(0.0, 4.5, 8.0),
        target: Vec3::new(0.0, 0.6, 0.0),
        up: Vec3::Y,
        fov_y_degrees: 45.0,
    }
}

fn light(kind: LightKind, colour: Vec3, geometry: Geometry) -> Light {
    Light {
        kind,
        colour,
        ambient_intensity: 0.03,
        diffuse_intensity: 1.0,
        terms: Terms::ALL,
        geometry,
    }
}

fn cone(deg: f64) -> SpotCone {
    SpotCone::from_degrees(deg).unwrap_or(SpotCone {
        cos_cutoff: 0.0,
        one_minus_cos: 1.0,
        scale: 1.0,
        offset: 0.0,
    })
}

fn att(c: f32, l: f32, q: f32) -> Attenuation {
    Attenuation {
        constant: c,
        linear: l,
        quadratic: q,
    }
}

/// The default scene: a dim directional light, a warm point light with the
/// Ogre range-13 attenuation, a cool windowed inverse-square point light, a
/// spot light with the stable soft edge and one with a smooth cone.
pub fn default_scene() -> Scene {
    let lights = vec![
        light(
            LightKind::Directional {
                direction: Vec3::new(-0.3, -1.0, -0.4).normalize(),
            },
            Vec3::new(0.25, 0.25, 0.3),
            Geometry::Lecture,
        ),
        light(
            LightKind::Point {
                position: Vec3::new(-2.5, 2.5, 2.0),
                falloff: Falloff::Lecture(crate::ogre::RANGE_13.attenuation),
            },
            Vec3::new(1.0, 0.75, 0.45),
            Geometry::Lecture,
        ),
        light(
            LightKind::Point {
                position: Vec3::new(3.0, 2.0, 2.5),
                falloff: Falloff::WindowedInverseSquare { range: 9.0 },
            },
            Vec3::new(3.0, 4.0, 6.0),
            Geometry::Stable,
        ),
        light(
            LightKind::Spot {
                position: Vec3::new(0.0, 5.0, 1.0),
                direction: Vec3::new(0.0, -1.0, -0.15).normalize(),
                falloff: Falloff::Horner(att(1.0, 0.09, 0.032)),
                edge: Edge::StableSoft(cone(16.0)),
            },
            Vec3::new(1.0, 1.0, 0.9),
            Geometry::Stable,
        ),
        light(
            LightKind::Spot {
                position: Vec3::new(-3.5, 4.0, -1.5),
                direction: Vec3::new(0.6, -1.0, 0.3).normalize(),
                falloff: Falloff::GltfRange { range: 12.0 },
                edge: Edge::SmoothCone(SmoothCone::from_degrees(10.0, 20.0).unwrap_or(
                    SmoothCone {
                        scale: 1.0,
                        offset: 0.0,
                    },
                )),
            },
            Vec3::new(6.0, 2.0, 8.0),
            Geometry::Stable,
        ),
    ];
    Scene::new("default", lights, material(), camera(), objects())
        .expect("the default scene is valid")
}

/// The lecture's formulas or the stable ones for a stiff preset.
fn formulas(stable: bool, a: Attenuation) -> (Geometry, Falloff) {
    if stable {
        (Geometry::Stable, Falloff::Horner(a))
    } else {
        (Geometry::Lecture, Falloff::Lecture(a))
    }
}

fn soft(stable: bool, c: SpotCone) -> Edge {
    if stable {
        Edge::StableSoft(c)
    } else {
        Edge::LectureSoft(c)
    }
}

/// A preset by name, for a `width` x `height` image (the light-on-surface
/// preset puts its light on the surface point the centre pixel sees).
pub fn by_name(name: &str, width: u32, height: u32) -> Option<Scene> {
    if name == "default" {
        return Some(default_scene());
    }
    let stable = name.ends_with("-stable");
    if !(stable || name.ends_with("-lecture")) || !NAMES.contains(&name) {
        return None;
    }
    let fill = light(
        LightKind::Directional {
            direction: Vec3::new(0.2, -1.0, -0.3).normalize(),
        },
        Vec3::splat(0.08),
        Geometry::Lecture,
    );
    let close = Camera {
        eye: Vec3::new(0.0, 2.2, 2.2),
        target: Vec3::ZERO,
        up: Vec3::Y,
        fov_y_degrees: 30.0,
    };
    let (camera, lights) = if name.starts_with("spot-") {
        let deg = if name.starts_with("spot-0.5deg") {
            0.5
        } else {
            0.05
        };
        let (g, f) = formulas(stable, att(1.0, 0.0, 0.0));
        let spot = light(
            LightKind::Spot {
                position: Vec3::new(0.0, 100.0, 0.0),
                direction: Vec3::NEG_Y,
                falloff: f,
                edge: soft(stable, cone(deg)),
            },
            Vec3::ONE,
            g,
        );
        (close, vec![fill, spot])
    } else if name.starts_with("light-on-surface") {
        // Where the centre pixel's ray meets the scene.
        let probe = Scene::new("probe", vec![], material(), close, objects()).ok()?;
        let g = GBuffer::of(&probe, width, height).ok()?;
        let centre = (height / 2) as usize * width as usize + (width / 2) as usize;
        let at = g.texels.get(centre).copied().flatten()?.position;
        let (g, f) = formulas(stable, att(1.0, 0.7, 1.8));
        let point = light(
            LightKind::Point {
                position: at,
                falloff: f,
            },
            Vec3::new(1.0, 0.9, 0.7),
            g,
        );
        (close, vec![fill, point])
    } else {
        // 1e6 units away; c, l, q spread over 8 orders of magnitude.
        let (g, f) = formulas(stable, att(1.0, 1.0e-4, 1.0e-8));
        let far = light(
            LightKind::Point {
                position: Vec3::new(6.0e5, 8.0e5, 2.0e5),
                falloff: f,
            },
            Vec3::splat(2.0e4),
            g,
        );
        (camera(), vec![fill, far])
    };
    Scene::new(name, lights, material(), camera, objects()).ok()
}
