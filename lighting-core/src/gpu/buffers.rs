//! Arrays of lights in GPU buffers: the bytes and the matching WGSL
//! declarations, for `array<T, N>` in a uniform buffer and a runtime-sized
//! `array<T>` in a storage buffer.
//!
//! A light-model struct's GPU twin already has WGSL's size, which is a
//! multiple of 16 (the WGSL struct ends in explicit padding members), so the
//! array stride is the twin's size in both address spaces.
//!
//! ```
//! use lighting_core::{buffers, light::DirectionalLight, glam::Vec3};
//! let l = DirectionalLight::new(Vec3::ONE, 0.1, Vec3::NEG_Y, 0.8).unwrap();
//! let bytes = buffers::uniform_array_bytes(&[l, l], 8).unwrap();
//! assert_eq!(bytes.len(), 8 * buffers::stride::<DirectionalLight>());
//! assert_eq!(
//!     buffers::uniform_array_wgsl::<DirectionalLight>(0, 1, "lights", 8).unwrap(),
//!     "@group(0) @binding(1) var<uniform> lights: array<DirectionalLight, 8>;"
//! );
//! // A name is a WGSL identifier, never text that could change the shader:
//! assert!(buffers::uniform_array_wgsl::<DirectionalLight>(0, 1, "x: f32; fn f(", 8).is_err());
//! assert!(buffers::uniform_array_bytes(&[l, l], 1).is_err());
//! ```

use crate::GpuStruct;

/// The smallest `max_uniform_buffer_binding_size` WebGPU guarantees.
pub const MAX_UNIFORM_BYTES: usize = 65536;

/// Why an array of lights does not fit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ArrayError {
    /// A binding name that is not a plain WGSL identifier (or is reserved).
    InvalidName { name: String },
    /// More lights than the array's declared length.
    TooMany { lights: usize, capacity: usize },
    /// `array<T, 0>` is not valid WGSL.
    ZeroCapacity,
    /// The uniform array is larger than WebGPU guarantees for one binding.
    TooLarge { bytes: usize, max: usize },
    /// [`Binding::with_type_name`] for a struct the binding does not hold.
    OtherType { wanted: String, declaration: String },
}

impl std::fmt::Display for ArrayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArrayError::TooMany { lights, capacity } => {
                write!(f, "{lights} lights do not fit an array of {capacity}")
            }
            ArrayError::InvalidName { name } => write!(
                f,
                "`{name}` is not a WGSL identifier one may declare: use ASCII letters, digits \
                 and `_`, not starting with a digit or `__`, and not a WGSL keyword, reserved \
                 word, predeclared type (`f32`, `vec4f`) or built-in function (`sin`)"
            ),
            ArrayError::ZeroCapacity => write!(f, "a uniform array needs a length of at least 1"),
            ArrayError::TooLarge { bytes, max } => write!(
                f,
                "a uniform array of {bytes} bytes exceeds the {max} bytes WebGPU guarantees per binding; use a storage buffer"
            ),
            ArrayError::OtherType { wanted, declaration } => write!(
                f,
                "cannot rename the struct `{wanted}` in `{declaration}`: the binding holds another type"
            ),
        }
    }
}

impl std::error::Error for ArrayError {}

/// Bytes between consecutive elements of `array<T, N>` or `array<T>`.
pub fn stride<T: GpuStruct>() -> usize {
    std::mem::size_of::<T::Gpu>()
}

/// The bytes of `array<T, capacity>` for a uniform buffer: `lights`, then
/// zeroed elements up to `capacity`.
pub fn uniform_array_bytes<T: GpuStruct>(
    lights: &[T],
    capacity: usize,
) -> Result<Vec<u8>, ArrayError> {
    if capacity == 0 {
        return Err(ArrayError::ZeroCapacity);
    }
    if lights.len() > capacity {
        return Err(ArrayError::TooMany {
            lights: lights.len(),
            capacity,
        });
    }
    let bytes = uniform_array_size::<T>(capacity)?;
    let mut out = storage_array_bytes(lights);
    out.resize(bytes, 0);
    Ok(out)
}

/// The bytes of a uniform `array<T, capacity>`: at least one element and at
/// most the 64 KiB WebGPU guarantees.
fn uniform_array_size<T: GpuStruct>(capacity: usize) -> Result<usize, ArrayError> {
    if capacity == 0 {
        return Err(ArrayError::ZeroCapacity);
    }
    // Saturating: a capacity near usize::MAX would wrap to a small size.
    let bytes = capacity.saturating_mul(stride::<T>());
    if bytes > MAX_UNIFORM_BYTES {
        return Err(ArrayError::TooLarge {
            bytes,
            max: MAX_UNIFORM_BYTES,
        });
    }
    Ok(bytes)
}

/// The bytes of a runtime-sized `array<T>` for a storage buffer.
///
/// ```
/// use lighting_core::{buffers, glam::Vec3, light::PointLight, ogre};
/// let p = PointLight::new(Vec3::ONE, 0.1, Vec3::ZERO, 1.0, ogre::RANGE_20.attenuation).unwrap();
/// let bytes = buffers::storage_array_bytes(&[p; 3]);
/// assert_eq!(bytes.len(), 3 * buffers::stride::<PointLight>());
/// ```
pub fn storage_array_bytes<T: GpuStruct>(lights: &[T]) -> Vec<u8> {
    let mut out = Vec::with_capacity(lights.len() * stride::<T>());
    for l in lights {
        out.extend_from_slice(bytemuck::bytes_of(&l.to_gpu()));
    }
    out
}

/// Checks that `name` is a plain WGSL identifier a declaration may use:
/// user text goes into the shader only as an identifier.
pub fn check_name(name: &str) -> Result<&str, ArrayError> {
    let invalid = || ArrayError::InvalidName {
        name: name.to_string(),
    };
    let plain = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !plain {
        return Err(invalid());
    }
    // Keywords, reserved words and the `__` prefix: naga, which knows
    // WGSL's lists, decides (the name is a plain identifier by now, so it
    // cannot change what the probe means).
    let probe = format!("const {name}: i32 = 0;");
    naga::front::wgsl::parse_str(&probe).map_err(|_| invalid())?;
    // WGSL lets a module shadow its predeclared types and built-in
    // functions (`f32`, `vec4f`, `sin`), but a binding or struct so named
    // would change what the declarations around it mean (`array<f32>` over
    // a struct's bytes). A name nothing declares is "no definition in
    // scope" used as a type and called as a function; a predeclared one is
    // something else in one of the two.
    let unknown = |probe: String| {
        matches!(naga::front::wgsl::parse_str(&probe),
            Err(e) if e.message().contains("no definition in scope"))
    };
    if unknown(format!("alias probe = {name};")) && unknown(format!("fn probe() {{ {name}(); }}")) {
        Ok(name)
    } else {
        Err(invalid())
    }
}

/// `T`'s WGSL name, checked as [`check_name`] checks a binding's: the
/// derive writes a plain identifier, and a hand-written `GpuStruct` impl's
/// name goes into declarations only if it is one.
fn struct_name<T: GpuStruct>() -> Result<&'static str, ArrayError> {
    check_name(T::WGSL_NAME)?;
    Ok(T::WGSL_NAME)
}

/// `@group(g) @binding(b) var<uniform> name: array<T, capacity>;`
/// (after [`crate::compose_with_names`] renamed `T`, take
/// [`Binding::of_array`] and [`Binding::with_type_name`]).
pub fn uniform_array_wgsl<T: GpuStruct>(
    group: u32,
    binding: u32,
    name: &str,
    capacity: usize,
) -> Result<String, ArrayError> {
    let name = check_name(name)?;
    let ty = struct_name::<T>()?;
    uniform_array_size::<T>(capacity)?;
    Ok(format!(
        "@group({group}) @binding({binding}) var<uniform> {name}: array<{ty}, {capacity}>;"
    ))
}

/// `@group(g) @binding(b) var<storage, read> name: array<T>;` (under a
/// composed name: [`Binding::with_type_name`]).
///
/// ```
/// use lighting_core::{buffers, light::SpotLight};
/// assert_eq!(
///     buffers::storage_array_wgsl::<SpotLight>(1, 0, "spots").unwrap(),
///     "@group(1) @binding(0) var<storage, read> spots: array<SpotLight>;"
/// );
/// ```
pub fn storage_array_wgsl<T: GpuStruct>(
    group: u32,
    binding: u32,
    name: &str,
) -> Result<String, ArrayError> {
    let name = check_name(name)?;
    let ty = struct_name::<T>()?;
    Ok(format!(
        "@group({group}) @binding({binding}) var<storage, read> {name}: array<{ty}>;"
    ))
}

/// Where a binding lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BindingKind {
    /// `var<uniform>`: one struct, or `array<T, N>` of at most 64 KiB.
    Uniform,
    /// `var<storage, read>`: one struct, or a runtime-sized `array<T>`.
    Storage,
}

/// One binding of a light struct or an array of them, from one call: the
/// WGSL declaration, the matching `wgpu` layout entry and the buffer's bytes,
/// so declaration, layout and data cannot drift apart.
///
/// ```
/// use lighting_core::{buffers::{self, BindingKind}, glam::Vec3, light::{self, DirectionalLight}, wgpu};
/// let l = DirectionalLight::new(Vec3::ONE, 0.1, Vec3::NEG_Y, 0.8).unwrap();
/// let b = buffers::Binding::of_struct(&l, "sun", 0, 2, BindingKind::Uniform, wgpu::ShaderStages::FRAGMENT).unwrap();
/// assert_eq!(b.wgsl, "@group(0) @binding(2) var<uniform> sun: DirectionalLight;");
/// assert_eq!(b.layout.binding, 2);
/// assert_eq!(b.bytes.len(), buffers::stride::<DirectionalLight>());
/// let many = buffers::Binding::of_array(&[l, l, l], "suns", 0, 3, BindingKind::Storage, wgpu::ShaderStages::FRAGMENT).unwrap();
/// assert_eq!(many.wgsl, "@group(0) @binding(3) var<storage, read> suns: array<DirectionalLight>;");
/// ```
#[derive(Clone, Debug)]
pub struct Binding {
    pub wgsl: String,
    pub layout: wgpu::BindGroupLayoutEntry,
    pub bytes: Vec<u8>,
}

/// A buffer binding's layout entry, without dynamic offsets or arrays of
/// bindings: what every binding of this crate is.
pub(crate) fn buffer_entry(
    binding: u32,
    visibility: wgpu::ShaderStages,
    ty: wgpu::BufferBindingType,
    min_bytes: usize,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty,
            has_dynamic_offset: false,
            min_binding_size: std::num::NonZeroU64::new(min_bytes as u64),
        },
        count: None,
    }
}

fn layout_entry(
    binding: u32,
    kind: BindingKind,
    visibility: wgpu::ShaderStages,
    min_bytes: usize,
) -> wgpu::BindGroupLayoutEntry {
    let ty = match kind {
        BindingKind::Uniform => wgpu::BufferBindingType::Uniform,
        BindingKind::Storage => wgpu::BufferBindingType::Storage { read_only: true },
    };
    buffer_entry(binding, visibility, ty, min_bytes)
}

impl Binding {
    /// The same binding with the struct `T` named `type_name` in its
    /// declaration: the name [`crate::compose_with_names`] gave `T` where
    /// two models' structs collided (`mine_PointLight`). `type_name` must
    /// be a plain WGSL identifier.
    ///
    /// ```
    /// use lighting_core::{buffers::{self, BindingKind}, glam::Vec3, light::PointLight, ogre, wgpu};
    /// let p = PointLight::new(Vec3::ONE, 0.1, Vec3::ZERO, 1.0, ogre::RANGE_20.attenuation).unwrap();
    /// let l = [p; 2];
    /// let b = buffers::Binding::of_array(&l, "lamps", 0, 1, BindingKind::Storage, wgpu::ShaderStages::FRAGMENT)?
    ///     .with_type_name::<PointLight>("light_PointLight")?;
    /// assert_eq!(b.wgsl, "@group(0) @binding(1) var<storage, read> lamps: array<light_PointLight>;");
    /// assert!(buffers::Binding::of_array(&l, "lamps", 0, 1, BindingKind::Storage, wgpu::ShaderStages::FRAGMENT)?
    ///     .with_type_name::<PointLight>("x; y").is_err());
    /// # Ok::<(), buffers::ArrayError>(())
    /// ```
    pub fn with_type_name<T: GpuStruct>(mut self, type_name: &str) -> Result<Binding, ArrayError> {
        let type_name = check_name(type_name)?;
        // The declaration is `... name: T;`, `: array<T>;` or
        // `: array<T, N>;`: the type follows the last `: `, and `T` is
        // matched as a whole name (a struct named `arr` is not the start
        // of `array`, nor `Light` of `LightSet`).
        let other = || ArrayError::OtherType {
            wanted: T::WGSL_NAME.to_string(),
            declaration: self.wgsl.clone(),
        };
        let at = self.wgsl.rfind(": ").ok_or_else(other)? + 2;
        let ty = &self.wgsl[at..];
        let (start, rest) = match ty.strip_prefix("array<") {
            Some(inner) => {
                let end = inner.find([',', '>']).ok_or_else(other)?;
                ("array<".len(), &inner[end..])
            }
            None => (0, ty.strip_suffix(';').map_or("", |_| ";")),
        };
        let named = &ty[start..ty.len() - rest.len()];
        if named != T::WGSL_NAME {
            return Err(other());
        }
        let renamed = format!("{}{type_name}{rest}", &ty[..start]);
        self.wgsl.replace_range(at.., &renamed);
        Ok(self)
    }

    /// One struct.
    pub fn of_struct<T: GpuStruct>(
        value: &T,
        name: &str,
        group: u32,
        binding: u32,
        kind: BindingKind,
        visibility: wgpu::ShaderStages,
    ) -> Result<Binding, ArrayError> {
        let name = check_name(name)?;
        let ty = struct_name::<T>()?;
        let space = match kind {
            BindingKind::Uniform => "uniform",
            BindingKind::Storage => "storage, read",
        };
        let bytes = bytemuck::bytes_of(&value.to_gpu()).to_vec();
        Ok(Binding {
            wgsl: format!("@group({group}) @binding({binding}) var<{space}> {name}: {ty};"),
            layout: layout_entry(binding, kind, visibility, bytes.len()),
            bytes,
        })
    }

    /// An array: `array<T, len>` in a uniform buffer (its length is the
    /// slice's), a runtime-sized `array<T>` in a storage buffer.
    pub fn of_array<T: GpuStruct>(
        values: &[T],
        name: &str,
        group: u32,
        binding: u32,
        kind: BindingKind,
        visibility: wgpu::ShaderStages,
    ) -> Result<Binding, ArrayError> {
        let (wgsl, bytes) = match kind {
            BindingKind::Uniform => (
                uniform_array_wgsl::<T>(group, binding, name, values.len())?,
                uniform_array_bytes(values, values.len())?,
            ),
            BindingKind::Storage => {
                if values.is_empty() {
                    return Err(ArrayError::ZeroCapacity);
                }
                (
                    storage_array_wgsl::<T>(group, binding, name)?,
                    storage_array_bytes(values),
                )
            }
        };
        // A uniform `array<T, N>` needs all N elements bound; a runtime
        // array at least one.
        let min = match kind {
            BindingKind::Uniform => bytes.len(),
            BindingKind::Storage => stride::<T>(),
        };
        Ok(Binding {
            wgsl,
            layout: layout_entry(binding, kind, visibility, min),
            bytes,
        })
    }
}
