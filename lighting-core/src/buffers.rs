//! Arrays of lights in GPU buffers: the bytes and the matching WGSL
//! declarations, for `array<T, N>` in a uniform buffer and a runtime-sized
//! `array<T>` in a storage buffer.
//!
//! A light-model struct's GPU twin already has WGSL's size, which is a
//! multiple of 16 (the struct's first member is `@align(16)`), so the array
//! stride is the twin's size in both address spaces.
//!
//! ```
//! use lighting_core::{buffers, light::DirectionalLight, glam::Vec3};
//! let l = DirectionalLight::new(Vec3::ONE, 0.1, Vec3::NEG_Y, 0.8).unwrap();
//! let bytes = buffers::uniform_array_bytes(&[l, l], 8).unwrap();
//! assert_eq!(bytes.len(), 8 * buffers::stride::<DirectionalLight>());
//! assert_eq!(
//!     buffers::uniform_array_wgsl::<DirectionalLight>(0, 1, "lights", 8),
//!     "@group(0) @binding(1) var<uniform> lights: array<DirectionalLight, 8>;"
//! );
//! assert!(buffers::uniform_array_bytes(&[l, l], 1).is_err());
//! ```

use crate::GpuStruct;

/// The smallest `max_uniform_buffer_binding_size` WebGPU guarantees.
pub const MAX_UNIFORM_BYTES: usize = 65536;

/// Why an array of lights does not fit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ArrayError {
    /// More lights than the array's declared length.
    TooMany { lights: usize, capacity: usize },
    /// `array<T, 0>` is not valid WGSL.
    ZeroCapacity,
    /// The uniform array is larger than WebGPU guarantees for one binding.
    TooLarge { bytes: usize, max: usize },
}

impl std::fmt::Display for ArrayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArrayError::TooMany { lights, capacity } => {
                write!(f, "{lights} lights do not fit an array of {capacity}")
            }
            ArrayError::ZeroCapacity => write!(f, "a uniform array needs a length of at least 1"),
            ArrayError::TooLarge { bytes, max } => write!(
                f,
                "a uniform array of {bytes} bytes exceeds the {max} bytes WebGPU guarantees per binding; use a storage buffer"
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
    let bytes = capacity * stride::<T>();
    if bytes > MAX_UNIFORM_BYTES {
        return Err(ArrayError::TooLarge {
            bytes,
            max: MAX_UNIFORM_BYTES,
        });
    }
    let mut out = storage_array_bytes(lights);
    out.resize(bytes, 0);
    Ok(out)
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

/// `@group(g) @binding(b) var<uniform> name: array<T, capacity>;`
pub fn uniform_array_wgsl<T: GpuStruct>(
    group: u32,
    binding: u32,
    name: &str,
    capacity: usize,
) -> String {
    format!(
        "@group({group}) @binding({binding}) var<uniform> {name}: array<{}, {capacity}>;",
        T::WGSL_NAME
    )
}

/// `@group(g) @binding(b) var<storage, read> name: array<T>;`
///
/// ```
/// use lighting_core::{buffers, light::SpotLight};
/// assert_eq!(
///     buffers::storage_array_wgsl::<SpotLight>(1, 0, "spots"),
///     "@group(1) @binding(0) var<storage, read> spots: array<SpotLight>;"
/// );
/// ```
pub fn storage_array_wgsl<T: GpuStruct>(group: u32, binding: u32, name: &str) -> String {
    format!(
        "@group({group}) @binding({binding}) var<storage, read> {name}: array<{}>;",
        T::WGSL_NAME
    )
}
