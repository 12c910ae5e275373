//! The G-buffer: what the camera sees at each pixel (world position, normal,
//! albedo), ray cast once on the CPU. The GPU and the CPU shade exactly
//! these values, so their images differ only by the lighting.

use super::describe::{Camera, Object, Scene, SceneError};
use crate::glam::Vec3;

/// One visible surface point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Texel {
    pub position: Vec3,
    pub normal: Vec3,
    pub albedo: Vec3,
}

/// Per pixel, row by row from the top: the surface the camera sees, or
/// `None` for the background.
#[derive(Clone, Debug, PartialEq)]
pub struct GBuffer {
    pub width: u32,
    pub height: u32,
    pub texels: Vec<Option<Texel>>,
}

/// The most pixels a G-buffer holds: a 16384 × 16384 frame, the largest
/// texture a GPU renders into.
pub const MAX_PIXELS: u64 = MAX_SIDE as u64 * MAX_SIDE as u64;

/// The longest side of a G-buffer: the largest 2D texture side a GPU
/// renders into (a longer side, such as 268435456 × 1, would be cast only
/// to fail at the render).
pub const MAX_SIDE: u32 = 16384;

impl GBuffer {
    /// Ray casts `scene`'s objects through the centre of every pixel.
    ///
    /// A frame of more than [`MAX_PIXELS`] pixels or with a side longer
    /// than [`MAX_SIDE`] is [`SceneError::Other`] (part `G-buffer`), before
    /// anything is cast or allocated; so is a camera without a basis (a
    /// scene built field by field rather than by [`Scene::new`](super::Scene::new)).
    ///
    /// ```
    /// use lighting_core::scene::{presets, GBuffer};
    /// let s = presets::default_scene();
    /// let g = GBuffer::of(&s, 32, 24)?;
    /// assert_eq!(g.texels.len(), 32 * 24);
    /// assert!(GBuffer::of(&s, 70_000, 70_000).is_err());
    /// assert!(GBuffer::of(&s, 1 << 28, 1).is_err());
    /// # Ok::<(), lighting_core::scene::SceneError>(())
    /// ```
    pub fn of(scene: &Scene, width: u32, height: u32) -> Result<GBuffer, SceneError> {
        let pixels = width as u64 * height as u64;
        if width > MAX_SIDE || height > MAX_SIDE {
            return Err(SceneError::Other {
                part: "G-buffer".to_string(),
                field: "width × height",
                problem: format!("{width} × {height}: each side at most {MAX_SIDE}"),
            });
        }
        if pixels > MAX_PIXELS {
            return Err(SceneError::Other {
                part: "G-buffer".to_string(),
                field: "width × height",
                problem: format!(
                    "{width} × {height} is {pixels} pixels; at most {MAX_PIXELS} (16384 × 16384)"
                ),
            });
        }
        // A scene's fields are public: its camera and objects are checked
        // here too, as `Scene::new` checks them.
        scene.validate()?;
        let Some(rays) = Rays::new(&scene.camera, width, height) else {
            return Err(SceneError::Other {
                part: "camera".to_string(),
                field: "up",
                problem: "the view direction and `up` give no basis in f32".to_string(),
            });
        };
        // Fallible: a frame this machine cannot hold is an error, not an abort.
        let mut texels = Vec::new();
        if texels.try_reserve_exact(pixels as usize).is_err() {
            return Err(SceneError::Other {
                part: "G-buffer".to_string(),
                field: "width × height",
                problem: format!(
                    "{width} × {height} needs {} bytes of memory, which could not be allocated",
                    pixels.saturating_mul(std::mem::size_of::<Option<Texel>>() as u64)
                ),
            });
        }
        for y in 0..height {
            for x in 0..width {
                let d = rays.dir(x, y);
                texels.push(hit(&scene.objects, scene.camera.eye, d));
            }
        }
        Ok(GBuffer {
            width,
            height,
            texels,
        })
    }

    /// [`GBuffer::of`] for a frame that `ctx`'s device can render, checked
    /// before anything is cast or allocated: a side past the device's
    /// largest texture, or more pixels than its largest storage binding
    /// holds (48 bytes a pixel, [`GBuffer::max_pixels_on`]), is
    /// [`SceneError::Other`] naming the device's limit.
    ///
    /// ```
    /// # let Some(ctx) = lighting_core::gpu::test_context().unwrap() else { return Ok(()) };
    /// use lighting_core::scene::{presets, GBuffer};
    /// let s = presets::default_scene();
    /// assert_eq!(GBuffer::for_device(&ctx, &s, 16, 8)?.texels.len(), 128);
    /// let max = GBuffer::max_pixels_on(&ctx);
    /// let err = GBuffer::for_device(&ctx, &s, 16384, 16384).unwrap_err();
    /// assert!(max >= 16384 * 16384 || err.to_string().contains(&max.to_string()), "{err}");
    /// # Ok::<(), lighting_core::scene::SceneError>(())
    /// ```
    pub fn for_device(
        ctx: &crate::gpu::GpuContext,
        scene: &Scene,
        width: u32,
        height: u32,
    ) -> Result<GBuffer, SceneError> {
        let side = ctx.device().limits().max_texture_dimension_2d;
        let max = Self::max_pixels_on(ctx);
        let pixels = width as u64 * height as u64;
        if width > side || height > side || pixels > max {
            return Err(SceneError::Other {
                part: "G-buffer".to_string(),
                field: "width × height",
                problem: format!(
                    "{width} × {height} ({pixels} pixels) does not fit this device: each side at \
                     most {side} (its largest texture), and at most {max} pixels (its largest \
                     storage binding, 48 bytes a pixel)"
                ),
            });
        }
        Self::of(scene, width, height)
    }

    /// The most pixels `ctx`'s device renders in one frame: its largest
    /// storage binding over the G-buffer's 48 bytes a pixel, and at most
    /// [`MAX_PIXELS`].
    pub fn max_pixels_on(ctx: &crate::gpu::GpuContext) -> u64 {
        let limits = ctx.device().limits();
        let side = u64::from(limits.max_texture_dimension_2d);
        (limits.max_storage_buffer_binding_size / 48)
            .min(side * side)
            .min(MAX_PIXELS)
    }

    /// Pixels that show a surface.
    pub fn surface_pixels(&self) -> usize {
        self.texels.iter().filter(|t| t.is_some()).count()
    }

    /// The G-buffer as the shader reads it: three `vec4<f32>` per pixel
    /// (position and a hit flag, normal, albedo).
    pub fn words(&self) -> Vec<[f32; 4]> {
        let mut out = Vec::with_capacity(self.texels.len() * 3);
        for t in &self.texels {
            match t {
                Some(t) => {
                    out.push([t.position.x, t.position.y, t.position.z, 1.0]);
                    out.push([t.normal.x, t.normal.y, t.normal.z, 0.0]);
                    out.push([t.albedo.x, t.albedo.y, t.albedo.z, 0.0]);
                }
                None => out.extend([[0.0; 4]; 3]),
            }
        }
        out
    }
}

struct Rays {
    forward: Vec3,
    right: Vec3,
    up: Vec3,
    half_h: f32,
    half_w: f32,
    width: u32,
    height: u32,
}

impl Rays {
    fn new(c: &Camera, width: u32, height: u32) -> Option<Rays> {
        let (forward, right, up) = c.basis()?;
        let half_h = (c.fov_y_degrees.to_radians() * 0.5).tan();
        let half_w = half_h * width as f32 / height as f32;
        Some(Rays {
            forward,
            right,
            up,
            half_h,
            half_w,
            width,
            height,
        })
    }

    fn dir(&self, x: u32, y: u32) -> Vec3 {
        let u = ((x as f32 + 0.5) / self.width as f32 * 2.0 - 1.0) * self.half_w;
        let v = (1.0 - (y as f32 + 0.5) / self.height as f32 * 2.0) * self.half_h;
        (self.forward + self.right * u + self.up * v).normalize()
    }
}

fn hit(objects: &[Object], eye: Vec3, d: Vec3) -> Option<Texel> {
    let mut best: Option<(f32, Vec3, Vec3)> = None;
    let mut consider = |t: f32, n: Vec3, albedo: Vec3| {
        if t > 1e-4 && best.is_none_or(|b| t < b.0) {
            best = Some((t, n, albedo));
        }
    };
    for o in objects {
        match *o {
            Object::Floor { height, albedo } => {
                if d.y < 0.0 && eye.y > height {
                    consider((height - eye.y) / d.y, Vec3::Y, albedo);
                }
            }
            Object::Sphere {
                centre,
                radius,
                albedo,
            } => {
                let oc = eye - centre;
                let b = oc.dot(d);
                let c = oc.length_squared() - radius * radius;
                let disc = b * b - c;
                if disc >= 0.0 {
                    let t = -b - disc.sqrt();
                    let n = (eye + d * t - centre).normalize();
                    consider(t, n, albedo);
                }
            }
            Object::Cuboid { min, max, albedo } => {
                let inv = d.recip();
                let t0 = (min - eye) * inv;
                let t1 = (max - eye) * inv;
                let near = t0.min(t1);
                let far = t0.max(t1);
                let t_near = near.max_element();
                let t_far = far.min_element();
                if t_near <= t_far && t_far > 0.0 {
                    let axis = if near.x >= near.y && near.x >= near.z {
                        Vec3::X * -d.x.signum()
                    } else if near.y >= near.z {
                        Vec3::Y * -d.y.signum()
                    } else {
                        Vec3::Z * -d.z.signum()
                    };
                    consider(t_near, axis, albedo);
                }
            }
        }
    }
    best.map(|(t, n, albedo)| Texel {
        position: eye + d * t,
        normal: n,
        albedo,
    })
}
