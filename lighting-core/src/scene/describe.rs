//! The scene description: lights with their formula choices, a material, a
//! camera and objects, validated when built.

use crate::glam::Vec3;
use crate::{Attenuation, LightError, SmoothCone, SpotCone};

/// How a light's power falls with distance: the six falloffs of the model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Falloff {
    /// The lecture's `1 / (q d^2 + l d + c)`.
    Lecture(Attenuation),
    /// The lecture's, clamped to at most 1.
    Clamped(Attenuation),
    /// The lecture's denominator in Horner form (fused multiply-adds).
    Horner(Attenuation),
    /// The lecture's linear drop-off, `max(1 - d / range, 0)`.
    Linear { range: f32 },
    /// Frostbite/Filament/Bevy windowed inverse square.
    WindowedInverseSquare { range: f32 },
    /// glTF KHR_lights_punctual range attenuation; a `range` of 0 or
    /// infinity is a light without a range (no limit: 1/d², with the 1 cm
    /// guard).
    GltfRange { range: f32 },
}

/// How a spot light's edge fades.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Edge {
    /// The lecture's hard cut-off: 1 inside, 0 outside.
    Hard(SpotCone),
    /// The lecture's soft edge, `1 - (1 - a) / (1 - cos)`.
    LectureSoft(SpotCone),
    /// The soft edge without cancellation (`0.5 |l - d|^2`, f64 cone).
    StableSoft(SpotCone),
    /// glTF/Filament/Bevy inner-outer cone.
    SmoothCone(SmoothCone),
}

/// How directions and distances are computed: the lecture's `normalize` and
/// `length`, or the overflow-free, zero-safe forms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Geometry {
    Lecture,
    Stable,
}

/// Which Phong terms a light contributes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Terms {
    pub ambient: bool,
    pub diffuse: bool,
    pub specular: bool,
}

impl Terms {
    /// Ambient, diffuse and specular.
    pub const ALL: Terms = Terms {
        ambient: true,
        diffuse: true,
        specular: true,
    };
}

/// What kind of light, with its own parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Light travelling along `direction` (a unit vector) from far away.
    Directional { direction: Vec3 },
    /// A point light at `position`.
    Point { position: Vec3, falloff: Falloff },
    /// A spot light at `position`, shining along `direction`.
    Spot {
        position: Vec3,
        direction: Vec3,
        falloff: Falloff,
        edge: Edge,
    },
}

/// One light of a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub kind: LightKind,
    pub colour: Vec3,
    pub ambient_intensity: f32,
    pub diffuse_intensity: f32,
    pub terms: Terms,
    pub geometry: Geometry,
}

/// The specular response shared by every surface of a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceMaterial {
    pub specular_intensity: f32,
    pub shininess: f32,
}

/// A pinhole camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub eye: Vec3,
    pub target: Vec3,
    pub up: Vec3,
    /// Vertical field of view in degrees, in (0, 180).
    pub fov_y_degrees: f32,
}

impl Camera {
    /// The view's orthonormal basis `(forward, right, up)` as the ray
    /// caster computes it in f32, or `None` where it does not exist there:
    /// the target at the eye, `up` parallel to the view, or vectors so
    /// small or large that the normalisation underflows or overflows
    /// (eye at -2e38 and target at 2e38: the view direction is infinite).
    pub(crate) fn basis(&self) -> Option<(Vec3, Vec3, Vec3)> {
        let forward = (self.target - self.eye).try_normalize()?;
        let right = forward.cross(self.up).try_normalize()?;
        Some((forward, right, right.cross(forward)))
    }
}

/// Objects the camera sees; each has a linear RGB albedo.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Object {
    /// The plane `y = height`, seen from above.
    Floor { height: f32, albedo: Vec3 },
    Sphere {
        centre: Vec3,
        radius: f32,
        albedo: Vec3,
    },
    /// An axis-aligned box.
    Cuboid { min: Vec3, max: Vec3, albedo: Vec3 },
}

/// A validated scene: build it with [`Scene::new`].
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub name: String,
    pub lights: Vec<Light>,
    pub material: SurfaceMaterial,
    pub camera: Camera,
    pub objects: Vec<Object>,
}

/// What is wrong with a scene: the light (or other part) and the field.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneError {
    /// Light number `light` (in the order given) has a bad `field`.
    Light {
        light: usize,
        field: &'static str,
        error: LightError,
    },
    /// A light's attenuation makes it brighter than its colour near the
    /// source (constant below 1) and the scene did not ask for that.
    Amplifying { light: usize, gain: f32 },
    /// The material, the camera or an object has a bad `field`.
    Other {
        part: String,
        field: &'static str,
        problem: String,
    },
    /// More lights than the device's bindings hold.
    TooManyLights { lights: usize, max: usize },
}

impl std::fmt::Display for SceneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SceneError::Light {
                light,
                field,
                error,
            } => {
                write!(f, "light {light}: `{field}`: {error}")
            }
            SceneError::Amplifying { light, gain } => write!(
                f,
                "light {light}: `falloff`: the attenuation exceeds 1 near the light (up to {gain}x \
                 its colour); use a constant >= 1, a clamped falloff, or Scene::allow_amplifying"
            ),
            SceneError::Other {
                part,
                field,
                problem,
            } => write!(f, "{part}: `{field}`: {problem}"),
            SceneError::TooManyLights { lights, max } => write!(
                f,
                "the scene has {lights} lights; this device's storage binding holds at most {max}"
            ),
        }
    }
}

impl std::error::Error for SceneError {}

fn light_err(light: usize, field: &'static str) -> impl Fn(LightError) -> SceneError {
    move |error| SceneError::Light {
        light,
        field,
        error,
    }
}

fn check_vec(light: usize, field: &'static str, v: Vec3) -> Result<(), SceneError> {
    if v.is_finite() {
        Ok(())
    } else {
        let bad = v
            .to_array()
            .into_iter()
            .find(|c| !c.is_finite())
            .unwrap_or(f32::NAN);
        Err(SceneError::Light {
            light,
            field,
            error: LightError::NonFinite {
                parameter: field,
                value: bad,
            },
        })
    }
}

fn check_scalar(light: usize, field: &'static str, x: f32) -> Result<(), SceneError> {
    if !x.is_finite() {
        return Err(light_err(light, field)(LightError::NonFinite {
            parameter: field,
            value: x,
        }));
    }
    if x < 0.0 {
        return Err(light_err(light, field)(LightError::Negative {
            parameter: field,
            value: x,
        }));
    }
    Ok(())
}

fn check_direction(light: usize, field: &'static str, v: Vec3) -> Result<(), SceneError> {
    check_vec(light, field, v)?;
    // Also a direction too long to normalise in f32 (its length overflows).
    if v.normalize_or_zero() == Vec3::ZERO {
        return Err(light_err(light, field)(LightError::ZeroDirection {
            parameter: field,
        }));
    }
    Ok(())
}

fn check_falloff(light: usize, f: &Falloff, allow_amplifying: bool) -> Result<(), SceneError> {
    match f {
        Falloff::Lecture(a) | Falloff::Clamped(a) | Falloff::Horner(a) => {
            Attenuation::new(a.constant, a.linear, a.quadratic)
                .map_err(light_err(light, "falloff"))?;
            if let (Falloff::Lecture(_) | Falloff::Horner(_), Some(gain), false) =
                (f, a.amplification(), allow_amplifying)
            {
                return Err(SceneError::Amplifying { light, gain });
            }
        }
        // glTF: a light without a range (0 in the glTF Sample Viewer, or
        // infinity) has no limit: 1/d^2 everywhere.
        Falloff::GltfRange { range } if *range == 0.0 || *range == f32::INFINITY => {}
        Falloff::Linear { range }
        | Falloff::WindowedInverseSquare { range }
        | Falloff::GltfRange { range } => {
            check_scalar(light, "falloff.range", *range)?;
            if *range <= 0.0 {
                return Err(light_err(light, "falloff.range")(
                    LightError::RangeNotPositive { value: *range },
                ));
            }
        }
    }
    Ok(())
}

impl Scene {
    /// Validates and builds a scene. Every light must have finite
    /// positions, finite non-negative colours and intensities, unit-able
    /// directions, and a falloff whose attenuation is not above 1 at any
    /// distance where it is a polynomial (`Lecture`, `Horner`; see
    /// [`Scene::allow_amplifying`]; `Clamped` clamps it). The range-based
    /// falloffs are accepted as they are: `WindowedInverseSquare` and
    /// `GltfRange` fall off as 1/d² inside their window and reach up to 10⁴
    /// at the light (their guard, `max(d², 1e-4)`). Cones come validated
    /// from [`SpotCone`] / [`SmoothCone`] (cut-off in (0°, 90°]); a cone
    /// built field by field must keep `one_minus_cos` equal to
    /// 1 - `cos_cutoff` within f32 rounding.
    ///
    /// ```
    /// use lighting_core::glam::Vec3;
    /// use lighting_core::scene::{self, Falloff, Geometry, Light, LightKind, Scene, SceneError, Terms};
    /// use lighting_core::Attenuation;
    /// let bad = Light {
    ///     kind: LightKind::Point { position: Vec3::new(f32::NAN, 1.0, 0.0), falloff: Falloff::Linear { range: 5.0 } },
    ///     colour: Vec3::ONE, ambient_intensity: 0.1, diffuse_intensity: 1.0,
    ///     terms: Terms::ALL, geometry: Geometry::Stable,
    /// };
    /// let base = scene::presets::default_scene();
    /// let e = Scene::new("bad", vec![bad], base.material, base.camera, base.objects.clone()).unwrap_err();
    /// assert!(matches!(e, SceneError::Light { light: 0, field: "position", .. }), "{e}");
    /// ```
    pub fn new(
        name: &str,
        lights: Vec<Light>,
        material: SurfaceMaterial,
        camera: Camera,
        objects: Vec<Object>,
    ) -> Result<Scene, SceneError> {
        Self::build(name, lights, material, camera, objects, false)
    }

    /// As [`Scene::new`], accepting falloffs that exceed 1 near the light
    /// (the lecture's warning, shown on purpose).
    pub fn allow_amplifying(
        name: &str,
        lights: Vec<Light>,
        material: SurfaceMaterial,
        camera: Camera,
        objects: Vec<Object>,
    ) -> Result<Scene, SceneError> {
        Self::build(name, lights, material, camera, objects, true)
    }

    fn build(
        name: &str,
        lights: Vec<Light>,
        material: SurfaceMaterial,
        camera: Camera,
        objects: Vec<Object>,
        allow_amplifying: bool,
    ) -> Result<Scene, SceneError> {
        check_parts(&lights, &material, &camera, &objects, allow_amplifying)?;
        Ok(Scene {
            name: name.to_string(),
            lights,
            material,
            camera,
            objects,
        })
    }

    /// Checks the scene as [`Scene::allow_amplifying`] does: its fields are
    /// public, so a scene changed field by field (a NaN position, a zero
    /// shininess) is checked again where it is shaded
    /// ([`Shading::of_scene`](super::Shading::of_scene) and the others)
    /// and cast ([`GBuffer::of`](super::GBuffer::of)).
    ///
    /// ```
    /// use lighting_core::scene::presets;
    /// let mut s = presets::default_scene();
    /// assert!(s.validate().is_ok());
    /// s.material.shininess = f32::NAN;
    /// assert!(s.validate().unwrap_err().to_string().contains("shininess"));
    /// ```
    pub fn validate(&self) -> Result<(), SceneError> {
        check_parts(
            &self.lights,
            &self.material,
            &self.camera,
            &self.objects,
            true,
        )
    }
}

fn check_parts(
    lights: &[Light],
    material: &SurfaceMaterial,
    camera: &Camera,
    objects: &[Object],
    allow_amplifying: bool,
) -> Result<(), SceneError> {
    {
        for (i, l) in lights.iter().enumerate() {
            check_vec(i, "colour", l.colour)?;
            // A light emits no negative light, as its intensities are not
            // negative.
            if let Some(&c) = l.colour.to_array().iter().find(|c| **c < 0.0) {
                return Err(light_err(i, "colour")(LightError::Negative {
                    parameter: "colour",
                    value: c,
                }));
            }
            check_scalar(i, "ambient_intensity", l.ambient_intensity)?;
            check_scalar(i, "diffuse_intensity", l.diffuse_intensity)?;
            match &l.kind {
                LightKind::Directional { direction } => {
                    check_direction(i, "direction", *direction)?
                }
                LightKind::Point { position, falloff } => {
                    check_vec(i, "position", *position)?;
                    check_falloff(i, falloff, allow_amplifying)?;
                }
                LightKind::Spot {
                    position,
                    direction,
                    falloff,
                    edge,
                } => {
                    check_vec(i, "position", *position)?;
                    check_direction(i, "direction", *direction)?;
                    check_falloff(i, falloff, allow_amplifying)?;
                    if let Edge::SmoothCone(c) = edge {
                        if !(c.scale.is_finite() && c.offset.is_finite()) {
                            return Err(light_err(i, "edge")(LightError::NonFinite {
                                parameter: "smooth cone scale/offset",
                                value: if c.scale.is_finite() {
                                    c.offset
                                } else {
                                    c.scale
                                },
                            }));
                        }
                    }
                    if let Edge::Hard(c) | Edge::LectureSoft(c) | Edge::StableSoft(c) = edge {
                        // `one_minus_cos` is 1 - `cos_cutoff` computed
                        // without cancellation: a cone built field by field
                        // must keep them one cone, within the f32 rounding
                        // of `cos_cutoff` (at most EPSILON on [0, 1]), or the
                        // hard and soft edges would describe different cones.
                        let ok = c.one_minus_cos > 0.0
                            && c.one_minus_cos.is_finite()
                            && c.scale.is_finite()
                            && c.offset.is_finite()
                            && (0.0..=1.0).contains(&c.cos_cutoff)
                            && ((1.0 - c.cos_cutoff as f64) - c.one_minus_cos as f64).abs()
                                <= f32::EPSILON as f64;
                        if !ok {
                            return Err(light_err(i, "edge")(LightError::CutoffOutOfRange {
                                parameter: "cutoff",
                                degrees: f64::NAN,
                            }));
                        }
                    }
                }
            }
        }
        let other = |part: &str, field: &'static str, problem: &str| SceneError::Other {
            part: part.to_string(),
            field,
            problem: problem.to_string(),
        };
        if !(material.specular_intensity.is_finite() && material.specular_intensity >= 0.0) {
            return Err(other(
                "material",
                "specular_intensity",
                "must be finite and >= 0",
            ));
        }
        if !(material.shininess.is_finite() && material.shininess > 0.0) {
            return Err(other("material", "shininess", "must be finite and > 0"));
        }
        let c = camera;
        if !(c.eye.is_finite() && c.target.is_finite() && c.up.is_finite()) {
            return Err(other("camera", "eye", "eye, target and up must be finite"));
        }
        if (c.target - c.eye).length_squared() == 0.0 {
            return Err(other("camera", "target", "the target is at the eye"));
        }
        if (c.target - c.eye).cross(c.up).length_squared() == 0.0 {
            return Err(other(
                "camera",
                "up",
                "`up` is parallel to the view direction",
            ));
        }
        if c.basis().is_none() {
            return Err(other(
                "camera",
                "up",
                "the view direction and `up` give no basis in f32 (a vector too small or too \
                 large to normalise, or `up` nearly parallel to the view)",
            ));
        }
        if !(c.fov_y_degrees > 0.0 && c.fov_y_degrees < 180.0) {
            return Err(other("camera", "fov_y_degrees", "must lie in (0, 180)"));
        }
        for (k, o) in objects.iter().enumerate() {
            let part = format!("object {k}");
            let ok = match o {
                Object::Floor { height, albedo } => height.is_finite() && albedo.is_finite(),
                Object::Sphere {
                    centre,
                    radius,
                    albedo,
                } => {
                    centre.is_finite() && radius.is_finite() && *radius > 0.0 && albedo.is_finite()
                }
                Object::Cuboid { min, max, albedo } => {
                    min.is_finite()
                        && max.is_finite()
                        && min.cmplt(*max).all()
                        && albedo.is_finite()
                }
            };
            if !ok {
                return Err(other(
                    &part,
                    "shape",
                    "must be finite, with a positive size",
                ));
            }
        }
        Ok(())
    }
}
