//! Building lights that cannot be bad, the Ogre3D presets, cone parameters
//! computed in f64 on the CPU, and CPU shading with the GPU's functions.

use glam::Vec3;

use crate::model::formulas::light::{self, DirectionalLight, Material, PointLight, SpotLight};

/// Why a light could not be built. Names the parameter and the reason.
#[derive(Clone, Debug, PartialEq)]
pub enum LightError {
    /// A parameter is NaN or infinite.
    NonFinite { parameter: &'static str, value: f32 },
    /// A coefficient or intensity is negative.
    Negative { parameter: &'static str, value: f32 },
    /// The constant coefficient must be positive (the denominator at d = 0).
    ConstantNotPositive { value: f32 },
    /// The cut-off must lie in (0 deg, 90 deg].
    CutoffOutOfRange {
        parameter: &'static str,
        degrees: f64,
    },
    /// A spot cut-off so narrow that `1 - cos(cutoff)` is not a normal
    /// f32 (below about 8.8e-18 deg): the fade's scale `1 / (1 - cos)`
    /// would overflow to infinity.
    CutoffTooNarrow { degrees: f64 },
    /// The inner cone is wider than the outer cone.
    InnerWiderThanOuter {
        inner_degrees: f64,
        outer_degrees: f64,
    },
    /// A direction has no length.
    ZeroDirection { parameter: &'static str },
    /// No Ogre3D preset covers the wanted range.
    RangeBeyondPresets { range: f32, largest: f32 },
    /// A range must be positive.
    RangeNotPositive { value: f32 },
    /// A cull threshold must be positive (the attenuation never reaches 0).
    ThresholdNotPositive { value: f32 },
    /// The attenuation exceeds 1 near the light (constant below 1): the
    /// light would be up to `gain` times brighter than its colour.
    Amplifies { constant: f32, gain: f32 },
}

impl std::fmt::Display for LightError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LightError::NonFinite { parameter, value } => write!(f, "`{parameter}` is {value}; it must be finite"),
            LightError::Negative { parameter, value } => {
                write!(f, "`{parameter}` is {value}; it must not be negative (OpenGL rejects negative attenuation too)")
            }
            LightError::ConstantNotPositive { value } => write!(
                f,
                "`constant` is {value}; it must be > 0, or the attenuation divides by zero at the light (OpenGL's default is 1)"
            ),
            LightError::CutoffOutOfRange { parameter, degrees } => {
                write!(f, "`{parameter}` is {degrees} deg; a spot cut-off must lie in (0, 90] deg")
            }
            LightError::CutoffTooNarrow { degrees } => write!(
                f,
                "the spot cut-off {degrees:e} deg is too narrow: 1 - cos(cutoff) is not a normal f32 \
                 and the fade's scale 1 / (1 - cos) overflows; take at least {:e} deg",
                SpotCone::MIN_DEGREES
            ),
            LightError::InnerWiderThanOuter { inner_degrees, outer_degrees } => write!(
                f,
                "the inner cone ({inner_degrees} deg) is wider than the outer cone ({outer_degrees} deg)"
            ),
            LightError::ZeroDirection { parameter } => write!(f, "`{parameter}` has zero length; a direction needs one"),
            LightError::RangeBeyondPresets { range, largest } => write!(
                f,
                "no Ogre3D preset covers range {range}; the largest is {largest} (use Attenuation::ogre_fit for any range)"
            ),
            LightError::RangeNotPositive { value } => write!(f, "`range` is {value}; it must be > 0"),
            LightError::ThresholdNotPositive { value } => write!(
                f,
                "`threshold` is {value}; it must be > 0 (the attenuation approaches 0 but never reaches it)"
            ),
            LightError::Amplifies { constant, gain } => write!(
                f,
                "`constant` is {constant}: below 1 the denominator drops under 1 near the light, which then shines up to \
                 {gain} times brighter than its colour (use constant >= 1, or PointLight::clamped to cap the attenuation at 1)"
            ),
        }
    }
}

impl std::error::Error for LightError {}

fn finite(parameter: &'static str, value: f32) -> Result<f32, LightError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(LightError::NonFinite { parameter, value })
    }
}

fn non_negative(parameter: &'static str, value: f32) -> Result<f32, LightError> {
    finite(parameter, value)?;
    if value < 0.0 {
        Err(LightError::Negative { parameter, value })
    } else {
        Ok(value)
    }
}

fn finite_vec(parameter: &'static str, v: Vec3) -> Result<Vec3, LightError> {
    for c in v.to_array() {
        finite(parameter, c)?;
    }
    Ok(v)
}

fn direction(parameter: &'static str, v: Vec3) -> Result<Vec3, LightError> {
    finite_vec(parameter, v)?;
    let d = v.as_dvec3();
    let len = d.length();
    if len == 0.0 || !len.is_finite() {
        return Err(LightError::ZeroDirection { parameter });
    }
    Ok((d / len).as_vec3())
}

/// The lecture's attenuation coefficients, validated.
///
/// ```
/// use lighting_core::Attenuation;
/// let a = Attenuation::new(1.0, 0.09, 0.032).unwrap();
/// assert_eq!(a.amplification(), None);
/// // A constant below 1 makes the light brighter than its colour near the source:
/// let bright = Attenuation::new(0.5, 0.0, 1.0).unwrap();
/// assert_eq!(bright.amplification(), Some(2.0));
/// assert!(Attenuation::new(0.0, 0.1, 0.1).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuation {
    pub constant: f32,
    pub linear: f32,
    pub quadratic: f32,
}

impl Attenuation {
    /// Validates `1 / (quadratic d^2 + linear d + constant)`: all finite,
    /// none negative, `constant > 0`.
    pub fn new(constant: f32, linear: f32, quadratic: f32) -> Result<Attenuation, LightError> {
        non_negative("constant", constant)?;
        if constant <= 0.0 {
            return Err(LightError::ConstantNotPositive { value: constant });
        }
        non_negative("linear", linear)?;
        non_negative("quadratic", quadratic)?;
        Ok(Attenuation {
            constant,
            linear,
            quadratic,
        })
    }

    /// As [`Attenuation::new`], and refuses the amplification the lecture
    /// warns about: a constant below 1 is [`LightError::Amplifies`], so the
    /// attenuation of the result never exceeds 1 at any distance.
    ///
    /// ```
    /// use lighting_core::{Attenuation, LightError};
    /// assert!(Attenuation::non_amplifying(1.0, 0.09, 0.032).is_ok());
    /// assert_eq!(
    ///     Attenuation::non_amplifying(0.25, 0.0, 1.0),
    ///     Err(LightError::Amplifies { constant: 0.25, gain: 4.0 })
    /// );
    /// ```
    pub fn non_amplifying(
        constant: f32,
        linear: f32,
        quadratic: f32,
    ) -> Result<Attenuation, LightError> {
        let a = Attenuation::new(constant, linear, quadratic)?;
        match a.amplification() {
            Some(gain) => Err(LightError::Amplifies { constant, gain }),
            None => Ok(a),
        }
    }

    /// The lecture's warning, detected: with `constant < 1` the attenuation
    /// near the light exceeds 1 (the light is brighter than its colour), by
    /// up to `1 / constant`. `None` when it never exceeds 1.
    pub fn amplification(&self) -> Option<f32> {
        if self.constant < 1.0 {
            Some(1.0 / self.constant)
        } else {
            None
        }
    }

    /// The attenuation at `distance` (the model's own function).
    ///
    /// ```
    /// use lighting_core::Attenuation;
    /// let a = Attenuation::new(1.0, 0.5, 0.25).unwrap();
    /// assert_eq!(a.at(2.0), 1.0 / (0.25 * 4.0 + 0.5 * 2.0 + 1.0));
    /// ```
    pub fn at(&self, distance: f32) -> f32 {
        light::attenuation(distance, self.constant, self.linear, self.quadratic)
    }

    /// Ogre3D's fit for any range: `1 / (1 + 4.5 x + 75 x^2)` with
    /// `x = d / range`. The table's rows are hand-tuned near it, not on it:
    /// their linear terms deviate from the fit by -6.7 % to +8.9 % and their
    /// quadratic terms by -4.4 % to +17.6 % (the range-7 row), so the fit is
    /// for ranges the table lacks, not a replacement of its rows.
    ///
    /// ```
    /// use lighting_core::{ogre, Attenuation};
    /// let fit = Attenuation::ogre_fit(50.0).unwrap();
    /// // The table's row for range 50 is (1, 0.09, 0.032): the fit gives 0.09 and 0.03.
    /// assert!((fit.linear - ogre::RANGE_50.attenuation.linear).abs() < 1e-6);
    /// assert!((fit.quadratic - 0.03).abs() < 1e-6);
    /// assert!(Attenuation::ogre_fit(-1.0).is_err());
    /// ```
    pub fn ogre_fit(range: f32) -> Result<Attenuation, LightError> {
        finite("range", range)?;
        if range <= 0.0 {
            return Err(LightError::RangeNotPositive { value: range });
        }
        Attenuation::new(1.0, 4.5 / range, 75.0 / (range * range))
    }

    /// The distance at which the attenuation falls to `threshold`, for
    /// culling and light ranges: the model's `cull_radius`, evaluated by its
    /// f64 twin so that no input cancels, rounded once to f32. Zero when the
    /// light never reaches `threshold`.
    ///
    /// ```
    /// use lighting_core::{ogre, LightError};
    /// let a = ogre::RANGE_50.attenuation;
    /// let r = a.cull_radius(1.0 / 255.0).unwrap();
    /// assert!((a.at(r) - 1.0 / 255.0).abs() < 1e-6);
    /// assert!(matches!(a.cull_radius(0.0), Err(LightError::ThresholdNotPositive { .. })));
    /// ```
    pub fn cull_radius(&self, threshold: f32) -> Result<f32, LightError> {
        finite("threshold", threshold)?;
        if threshold <= 0.0 {
            return Err(LightError::ThresholdNotPositive { value: threshold });
        }
        Ok(light::f64::cull_radius(
            self.constant as f64,
            self.linear as f64,
            self.quadratic as f64,
            threshold as f64,
        ) as f32)
    }
}

/// A row of the Ogre3D point-light attenuation table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OgrePreset {
    pub range: f32,
    pub attenuation: Attenuation,
}

const fn ogre(range: f32, constant: f32, linear: f32, quadratic: f32) -> OgrePreset {
    OgrePreset {
        range,
        attenuation: Attenuation {
            constant,
            linear,
            quadratic,
        },
    }
}

/// The Ogre3D attenuation table (wiki.ogre3d.org, "Point Light Attenuation"):
/// range, constant, linear, quadratic. In Ogre the range is a hard cut; at the
/// range these rows still give 1.06-1.30 % (about 3/255).
pub const OGRE_PRESETS: [OgrePreset; 12] = [
    ogre(7.0, 1.0, 0.7, 1.8),
    ogre(13.0, 1.0, 0.35, 0.44),
    ogre(20.0, 1.0, 0.22, 0.20),
    ogre(32.0, 1.0, 0.14, 0.07),
    ogre(50.0, 1.0, 0.09, 0.032),
    ogre(65.0, 1.0, 0.07, 0.017),
    ogre(100.0, 1.0, 0.045, 0.0075),
    ogre(160.0, 1.0, 0.027, 0.0028),
    ogre(200.0, 1.0, 0.022, 0.0019),
    ogre(325.0, 1.0, 0.014, 0.0007),
    ogre(600.0, 1.0, 0.007, 0.0002),
    ogre(3250.0, 1.0, 0.0014, 0.000007),
];

/// The named presets: `ogre::RANGE_50` and so on.
pub mod ogre {
    use super::{OgrePreset, OGRE_PRESETS};
    pub const RANGE_7: OgrePreset = OGRE_PRESETS[0];
    pub const RANGE_13: OgrePreset = OGRE_PRESETS[1];
    pub const RANGE_20: OgrePreset = OGRE_PRESETS[2];
    pub const RANGE_32: OgrePreset = OGRE_PRESETS[3];
    pub const RANGE_50: OgrePreset = OGRE_PRESETS[4];
    pub const RANGE_65: OgrePreset = OGRE_PRESETS[5];
    pub const RANGE_100: OgrePreset = OGRE_PRESETS[6];
    pub const RANGE_160: OgrePreset = OGRE_PRESETS[7];
    pub const RANGE_200: OgrePreset = OGRE_PRESETS[8];
    pub const RANGE_325: OgrePreset = OGRE_PRESETS[9];
    pub const RANGE_600: OgrePreset = OGRE_PRESETS[10];
    pub const RANGE_3250: OgrePreset = OGRE_PRESETS[11];
}

/// The smallest Ogre3D preset whose range covers `range`.
///
/// ```
/// let p = lighting_core::ogre_preset_for_range(40.0).unwrap();
/// assert_eq!(p.range, 50.0);
/// assert_eq!(p.attenuation.linear, 0.09);
/// assert!(lighting_core::ogre_preset_for_range(5000.0).is_err());
/// ```
pub fn ogre_preset_for_range(range: f32) -> Result<OgrePreset, LightError> {
    finite("range", range)?;
    if range <= 0.0 {
        return Err(LightError::RangeNotPositive { value: range });
    }
    OGRE_PRESETS
        .iter()
        .find(|p| p.range >= range)
        .copied()
        .ok_or(LightError::RangeBeyondPresets {
            range,
            largest: OGRE_PRESETS[11].range,
        })
}

/// A spot cone's parameters, computed in f64 on the CPU from the cut-off
/// angle: `cos(cutoff)`, `1 - cos(cutoff)` as `2 sin^2(cutoff / 2)` (exact
/// even where f32's `cos` rounds to 1, below about 0.014 deg) and the fade's
/// scale `1 / (1 - cos)`, with `offset = -cos * scale`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotCone {
    pub cos_cutoff: f32,
    pub one_minus_cos: f32,
    pub scale: f32,
    pub offset: f32,
}

impl SpotCone {
    /// The narrowest cut-off, in degrees, whose `1 - cos` is a normal f32
    /// (`2 asin(sqrt(f32::MIN_POSITIVE / 2))`, about 8.8e-18 deg): every
    /// parameter of a narrower cone would be infinite or subnormal.
    pub const MIN_DEGREES: f64 = 8.82e-18;

    /// Every parameter is finite, and `one_minus_cos` a normal f32, or the
    /// cut-off is an error ([`LightError::CutoffOutOfRange`] outside (0, 90]
    /// deg, [`LightError::CutoffTooNarrow`] below [`SpotCone::MIN_DEGREES`]).
    ///
    /// ```
    /// let c = lighting_core::SpotCone::from_degrees(0.01).unwrap();
    /// assert_eq!(c.cos_cutoff, 1.0);            // f32 cannot tell cos(0.01 deg) from 1
    /// assert!(c.one_minus_cos > 1.5e-8);       // but 1 - cos is still exact
    /// assert!(lighting_core::SpotCone::from_degrees(95.0).is_err());
    /// assert!(lighting_core::SpotCone::from_degrees(1e-18).is_err());
    /// ```
    pub fn from_degrees(cutoff_degrees: f64) -> Result<SpotCone, LightError> {
        if !cutoff_degrees.is_finite() || cutoff_degrees <= 0.0 || cutoff_degrees > 90.0 {
            return Err(LightError::CutoffOutOfRange {
                parameter: "cutoff",
                degrees: cutoff_degrees,
            });
        }
        let theta = cutoff_degrees.to_radians();
        let half = (theta / 2.0).sin();
        let one_minus_cos = 2.0 * half * half;
        let scale = 1.0 / one_minus_cos;
        let cos = theta.cos();
        let cone = SpotCone {
            cos_cutoff: cos as f32,
            one_minus_cos: one_minus_cos as f32,
            scale: scale as f32,
            offset: (-cos * scale) as f32,
        };
        if !cone.one_minus_cos.is_normal() || !cone.scale.is_finite() || !cone.offset.is_finite() {
            return Err(LightError::CutoffTooNarrow {
                degrees: cutoff_degrees,
            });
        }
        Ok(cone)
    }
}

/// The glTF/Filament/Bevy inner-outer cone: `scale = 1 / max(cos_inner -
/// cos_outer, floor)`, `offset = -cos_outer * scale`, both computed in f64.
/// The engines' floors are constants (the glTF KHR_lights_punctual sample
/// code 1e-3, Filament 1/1024, Bevy 1e-4), which widen every cone narrower
/// than a few degrees: Bevy's makes a 1° cone with inner = outer ramp over
/// 42 % of its width. This one scales with the cone
/// ([`SmoothCone::min_difference`]): two ULPs of f32 at `cos_outer`, the
/// finest ramp the shader's f32 cosine can resolve, so the cone keeps what
/// the f64 parameters say down to a hard step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmoothCone {
    pub scale: f32,
    pub offset: f32,
}

impl SmoothCone {
    /// Bevy's constant floor of `cos_inner - cos_outer` (1e-4), for
    /// comparison: [`SmoothCone::from_degrees`] uses
    /// [`SmoothCone::min_difference`].
    pub const MIN_DIFFERENCE: f64 = 1.0e-4;

    /// The smallest `cos_inner - cos_outer` the scale divides by: two ULPs
    /// of f32 at `cos_outer` (the spacing of the cosines the shader's f32
    /// `cos_angle` can hold there). A narrower ramp is a hard step in f32.
    ///
    /// ```
    /// use lighting_core::SmoothCone;
    /// let c = 30f64.to_radians().cos();
    /// assert!(SmoothCone::min_difference(c) < 1.0e-6);
    /// assert!(SmoothCone::min_difference(c) < SmoothCone::MIN_DIFFERENCE);
    /// ```
    pub fn min_difference(cos_outer: f64) -> f64 {
        let c = cos_outer.abs() as f32;
        2.0 * (c.next_up() as f64 - c as f64)
    }

    /// The cone from its inner and outer half-angles in degrees, each in
    /// (0, 90], inner no wider than outer.
    ///
    /// ```
    /// use lighting_core::{light, SmoothCone};
    /// let c = SmoothCone::from_degrees(20.0, 30.0).unwrap();
    /// let cos_outer = 30f32.to_radians().cos();
    /// assert!(light::smooth_cone(cos_outer, c.scale, c.offset).abs() < 1e-5);
    /// assert_eq!(light::smooth_cone(1.0, c.scale, c.offset), 1.0);
    /// assert!(SmoothCone::from_degrees(40.0, 30.0).is_err());
    /// ```
    pub fn from_degrees(inner_degrees: f64, outer_degrees: f64) -> Result<SmoothCone, LightError> {
        for (p, v) in [("inner", inner_degrees), ("outer", outer_degrees)] {
            if !v.is_finite() || !(0.0..=90.0).contains(&v) || (p == "outer" && v == 0.0) {
                return Err(LightError::CutoffOutOfRange {
                    parameter: p,
                    degrees: v,
                });
            }
        }
        if inner_degrees > outer_degrees {
            return Err(LightError::InnerWiderThanOuter {
                inner_degrees,
                outer_degrees,
            });
        }
        let co = outer_degrees.to_radians().cos();
        // cos_inner - cos_outer = 2 sin((o+i)/2) sin((o-i)/2): no cancellation.
        let (i, o) = (inner_degrees.to_radians(), outer_degrees.to_radians());
        let diff = 2.0 * ((o + i) / 2.0).sin() * ((o - i) / 2.0).sin();
        let scale = 1.0 / diff.max(Self::min_difference(co));
        Ok(SmoothCone {
            scale: scale as f32,
            offset: (-co * scale) as f32,
        })
    }
}

impl DirectionalLight {
    /// ```
    /// use lighting_core::{glam::Vec3, light::DirectionalLight};
    /// let l = DirectionalLight::new(Vec3::ONE, 0.1, Vec3::new(0.0, -2.0, 0.0), 0.8).unwrap();
    /// assert_eq!(l.direction, Vec3::NEG_Y);
    /// assert!(DirectionalLight::new(Vec3::ONE, 0.1, Vec3::ZERO, 0.8).is_err());
    /// ```
    pub fn new(
        colour: Vec3,
        ambient_intensity: f32,
        direction_: Vec3,
        diffuse_intensity: f32,
    ) -> Result<Self, LightError> {
        Ok(DirectionalLight {
            colour: finite_vec("colour", colour)?,
            ambient_intensity: non_negative("ambient_intensity", ambient_intensity)?,
            direction: direction("direction", direction_)?,
            diffuse_intensity: non_negative("diffuse_intensity", diffuse_intensity)?,
        })
    }
}

impl PointLight {
    /// A point light with the lecture's attenuation. Attenuation above 1 near
    /// the light is allowed, as the lecture describes; see
    /// [`PointLight::clamped`] and [`Attenuation::amplification`].
    ///
    /// ```
    /// use lighting_core::{glam::Vec3, light::PointLight, ogre};
    /// let p = PointLight::new(Vec3::ONE, 0.1, Vec3::ZERO, 1.0, ogre::RANGE_50.attenuation).unwrap();
    /// assert_eq!(p.linear, 0.09);
    /// ```
    pub fn new(
        colour: Vec3,
        ambient_intensity: f32,
        position: Vec3,
        diffuse_intensity: f32,
        attenuation: Attenuation,
    ) -> Result<Self, LightError> {
        let a = Attenuation::new(
            attenuation.constant,
            attenuation.linear,
            attenuation.quadratic,
        )?;
        Ok(PointLight {
            colour: finite_vec("colour", colour)?,
            ambient_intensity: non_negative("ambient_intensity", ambient_intensity)?,
            position: finite_vec("position", position)?,
            diffuse_intensity: non_negative("diffuse_intensity", diffuse_intensity)?,
            constant: a.constant,
            linear: a.linear,
            quadratic: a.quadratic,
            clamp_to_one: 0,
        })
    }

    /// The same light with its attenuation clamped to at most 1 (the
    /// lecture's amplification switched off).
    ///
    /// ```
    /// use lighting_core::{glam::Vec3, light::{self, PointLight}, Attenuation};
    /// let bright = Attenuation::new(0.25, 0.0, 1.0).unwrap(); // up to 4x near the light
    /// let p = PointLight::new(Vec3::ONE, 0.0, Vec3::ZERO, 1.0, bright).unwrap().clamped();
    /// assert_eq!(p.clamp_to_one, 1);
    /// assert_eq!(light::attenuation_clamped(0.1, p.constant, p.linear, p.quadratic), 1.0);
    /// ```
    pub fn clamped(mut self) -> Self {
        self.clamp_to_one = 1;
        self
    }

    pub fn attenuation(&self) -> Attenuation {
        Attenuation {
            constant: self.constant,
            linear: self.linear,
            quadratic: self.quadratic,
        }
    }
}

impl SpotLight {
    /// ```
    /// use lighting_core::{glam::Vec3, light::{PointLight, SpotLight}, Attenuation};
    /// let p = PointLight::new(Vec3::ONE, 0.0, Vec3::Y, 1.0, Attenuation::new(1.0, 0.0, 0.0).unwrap()).unwrap();
    /// let s = SpotLight::new(p, Vec3::NEG_Y, 20.0).unwrap();
    /// assert!((s.cos_cutoff - 20f32.to_radians().cos()).abs() < 1e-7);
    /// assert!(SpotLight::new(p, Vec3::NEG_Y, 0.0).is_err());
    /// ```
    pub fn new(
        point: PointLight,
        direction_: Vec3,
        cutoff_degrees: f64,
    ) -> Result<Self, LightError> {
        let cone = SpotCone::from_degrees(cutoff_degrees)?;
        Ok(SpotLight {
            point,
            direction: direction("direction", direction_)?,
            cos_cutoff: cone.cos_cutoff,
            one_minus_cos_cutoff: cone.one_minus_cos,
            fade_scale: cone.scale,
        })
    }
}

impl Material {
    /// A Phong material: specular intensity and shininess, both finite and
    /// not negative.
    ///
    /// ```
    /// use lighting_core::{light::Material, LightError};
    /// assert!(Material::new(0.5, 32.0).is_ok());
    /// assert!(matches!(
    ///     Material::new(0.5, -1.0),
    ///     Err(LightError::Negative { parameter: "shininess", .. })
    /// ));
    /// ```
    pub fn new(specular_intensity: f32, shininess: f32) -> Result<Self, LightError> {
        Ok(Material {
            specular_intensity: non_negative("specular_intensity", specular_intensity)?,
            shininess: non_negative("shininess", shininess)?,
        })
    }
}

/// A fragment to shade.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    pub position: Vec3,
    pub normal: Vec3,
    pub eye: Vec3,
    pub material: Material,
}

/// A set of lights for [`shade`]: any number of directional, point and spot
/// lights (the model's `shade` takes up to four of each per call).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Lights {
    pub directionals: Vec<DirectionalLight>,
    pub points: Vec<PointLight>,
    pub spots: Vec<SpotLight>,
}

fn zero_point() -> PointLight {
    PointLight {
        colour: Vec3::ZERO,
        ambient_intensity: 0.0,
        position: Vec3::ZERO,
        diffuse_intensity: 0.0,
        constant: 1.0,
        linear: 0.0,
        quadratic: 0.0,
        clamp_to_one: 0,
    }
}

/// The capacity of one call of the model's `shade` per light kind.
const PER_CALL: usize = 4;

/// The arguments of the model's `shade` (also its GPU kernel's).
pub type ShadeArgs = (
    [DirectionalLight; 4],
    u32,
    [PointLight; 4],
    u32,
    [SpotLight; 4],
    u32,
    Material,
    Vec3,
    Vec3,
    Vec3,
);

impl Lights {
    /// The arguments of the model's `shade` for the first four lights of
    /// each kind (unused slots hold dark lights and are not counted).
    pub fn shade_args(&self, f: &Fragment) -> ShadeArgs {
        self.call_args(0, f)
    }

    /// The arguments of call `c`: lights `4c .. 4c + 4` of each kind.
    fn call_args(&self, c: usize, f: &Fragment) -> ShadeArgs {
        let zd = DirectionalLight {
            colour: Vec3::ZERO,
            ambient_intensity: 0.0,
            direction: Vec3::NEG_Y,
            diffuse_intensity: 0.0,
        };
        let zp = zero_point();
        let zs = SpotLight {
            point: zp,
            direction: Vec3::NEG_Y,
            cos_cutoff: 1.0,
            one_minus_cos_cutoff: 0.0,
            fade_scale: 0.0,
        };
        let at = |len: usize| len.saturating_sub(PER_CALL * c).min(PER_CALL) as u32;
        let k = PER_CALL * c;
        (
            std::array::from_fn(|i| self.directionals.get(k + i).copied().unwrap_or(zd)),
            at(self.directionals.len()),
            std::array::from_fn(|i| self.points.get(k + i).copied().unwrap_or(zp)),
            at(self.points.len()),
            std::array::from_fn(|i| self.spots.get(k + i).copied().unwrap_or(zs)),
            at(self.spots.len()),
            f.material,
            f.position,
            f.normal,
            f.eye,
        )
    }
}

/// Shades a fragment on the CPU with the very functions the GPU runs
/// (`light::shade`). Lights beyond the first four of each kind are summed in
/// further calls of the same function.
///
/// ```
/// use lighting_core::{glam::Vec3, light::*, shade, Fragment, Lights, Attenuation};
/// let lights = Lights {
///     directionals: vec![DirectionalLight::new(Vec3::ONE, 0.1, Vec3::NEG_Y, 0.5).unwrap()],
///     points: vec![PointLight::new(Vec3::X, 0.0, Vec3::new(0.0, 1.0, 0.0), 1.0, Attenuation::new(1.0, 0.0, 1.0).unwrap()).unwrap()],
///     spots: vec![],
/// };
/// let f = Fragment { position: Vec3::ZERO, normal: Vec3::Y, eye: Vec3::new(0.0, 5.0, 5.0), material: Material::new(0.5, 32.0).unwrap() };
/// let c = shade(&lights, &f);
/// assert!(c.x > c.y); // the red point light adds to the white directional light
/// ```
pub fn shade(lights: &Lights, fragment: &Fragment) -> Vec3 {
    let calls = lights
        .directionals
        .len()
        .max(lights.points.len())
        .max(lights.spots.len())
        .div_ceil(PER_CALL);
    let mut total = Vec3::ZERO;
    for c in 0..calls {
        let a = lights.call_args(c, fragment);
        total += light::shade(a.0, a.1, a.2, a.3, a.4, a.5, a.6, a.7, a.8, a.9);
    }
    total
}

/// A glTF light's range (KHR_lights_punctual `range`), named, so that a
/// distance cannot be passed for it: `light::gltf_range_attenuation` takes
/// `(distance, range)`, the glTF Sample Viewer's `getRangeAttenuation`
/// `(range, distance)`, and both are `(f32, f32)`.
///
/// ```
/// use lighting_core::{light, GltfRange};
/// let r = GltfRange::new(10.0).unwrap();
/// assert_eq!(r.attenuation(2.0), light::gltf_range_attenuation(2.0, 10.0));
/// assert_eq!(r.attenuation(10.0), 0.0);
/// // No range: 1/d^2 everywhere (the 1 cm guard at the light).
/// assert_eq!(GltfRange::NONE.attenuation(1000.0), 1.0e-6);
/// assert_eq!(GltfRange::new(0.0).unwrap(), GltfRange::NONE);
/// assert!(GltfRange::new(-1.0).is_err() && GltfRange::new(f32::NAN).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GltfRange {
    range: f32,
}

impl GltfRange {
    /// A light without a range (glTF's absent `range`): no limit.
    pub const NONE: GltfRange = GltfRange { range: 0.0 };

    /// A range in scene units: positive (infinity and 0 mean no limit);
    /// negative or NaN is [`LightError::RangeNotPositive`].
    pub fn new(range: f32) -> Result<GltfRange, LightError> {
        if range.is_nan() || range < 0.0 {
            return Err(LightError::RangeNotPositive { value: range });
        }
        Ok(if range == f32::INFINITY {
            GltfRange::NONE
        } else {
            GltfRange { range }
        })
    }

    /// The range (0 for a light without one).
    pub fn range(self) -> f32 {
        self.range
    }

    /// The attenuation at `distance`:
    /// `light::gltf_range_attenuation(distance, range)`.
    pub fn attenuation(self, distance: f32) -> f32 {
        light::gltf_range_attenuation(distance, self.range)
    }
}
