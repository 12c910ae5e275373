//! Kernels of functions that take slices: lights whose count is known only
//! at run time.
//!
//! A `#[light_model]` function may take slice parameters (`lights:
//! &[PointLight]`). On the CPU it is the function as written. In WGSL the
//! parameter is the module-scope storage binding of its name, `@group(1)
//! @binding(k) var<storage, read> lights: array<PointLight>` (`k`: the order
//! in which the module's slice names first appear, recorded in the item
//! table as an [`ItemKind::Binding`](crate::ItemKind::Binding)),
//! `for &l in lights` is an index loop to `arrayLength(&lights)` that copies
//! each element into `l`, `lights.len()` is `arrayLength(&lights)`, and a
//! call passes the caller's
//! slice of the same name on unchanged. Its kernel is a [`SliceKernel`]:
//! one set of slices, shared by every argument tuple of a batch, bound as
//! those storage buffers.
//!
//! ```
//! # if lighting_core::gpu::test_context()?.is_none() { return Ok(()); }
//! use lighting_core::{gpu::GpuContext, light_model, parity};
//! #[light_model]
//! mod m {
//!     pub fn total(weights: &[f32], x: f32) -> f32 {
//!         let mut s = 0.0;
//!         for &w in weights {
//!             s += w * x;
//!         }
//!         s
//!     }
//! }
//! let ctx = GpuContext::new()?;
//! let k = m::kernels::total.with((vec![1.0, 2.0, 3.0],));
//! assert_eq!(ctx.eval(&k, &[(1.0,), (2.0,)])?, vec![6.0, 12.0]);
//! let report = parity::check(&ctx, &k, &[(0.5,), (1.5,)])?;
//! assert!(report.within_bounds());
//! # Ok::<(), lighting_core::gpu::GpuError>(())
//! ```

use crate::items::{KernelInfo, KernelRef};
use crate::value::{GpuArgs, GpuValue};
use crate::GpuStruct;

/// An element type a slice parameter may hold: its words in a WGSL
/// `array<T>` of a storage buffer.
pub trait SliceElem: GpuValue {
    /// Words from one element to the next (the WGSL array stride: a `Vec3`
    /// takes 4, a struct its GPU twin's size).
    const STRIDE_WORDS: usize;
}

impl SliceElem for f32 {
    const STRIDE_WORDS: usize = 1;
}
impl SliceElem for i32 {
    const STRIDE_WORDS: usize = 1;
}
impl SliceElem for u32 {
    const STRIDE_WORDS: usize = 1;
}
impl SliceElem for glam::Vec2 {
    const STRIDE_WORDS: usize = 2;
}
impl SliceElem for glam::Vec3 {
    const STRIDE_WORDS: usize = 4;
}
impl SliceElem for glam::Vec4 {
    const STRIDE_WORDS: usize = 4;
}
/// A struct of a light model: its twin's size is a multiple of its WGSL
/// alignment, so the stride is the size.
impl<T: GpuStruct + GpuValue> SliceElem for T {
    const STRIDE_WORDS: usize = T::WORDS;
}

/// The bytes of `values` as a WGSL `array<T>` in a storage buffer.
///
/// ```
/// use lighting_core::{glam::Vec3, slices::storage_words};
/// let w = storage_words(&[Vec3::new(1.0, 2.0, 3.0)]);
/// assert_eq!(w, vec![1.0f32.to_bits(), 2.0f32.to_bits(), 3.0f32.to_bits(), 0]);
/// ```
pub fn storage_words<T: SliceElem>(values: &[T]) -> Vec<u32> {
    let mut out = Vec::with_capacity(values.len() * T::STRIDE_WORDS);
    for v in values {
        let start = out.len();
        v.write_words(&mut out);
        out.resize(start + T::STRIDE_WORDS, 0);
    }
    out
}

/// The slices a [`SliceKernel`] takes: a tuple of vectors, one per slice
/// parameter in the order of the signature, with their f64 and bound
/// twins and their storage-buffer words.
pub trait GpuSlices: Clone + std::fmt::Debug + 'static {
    /// The f64 twin's slices.
    type Wide;
    /// The error-bound twin's slices.
    type Bound;
    /// How many slices.
    const COUNT: usize;
    fn widen(&self) -> Self::Wide;
    fn to_bound(&self) -> Self::Bound;
    /// Each slice's elements (for error messages: an empty one cannot be
    /// bound).
    fn lens(&self) -> Vec<usize>;
    /// Each slice as the words of its storage buffer.
    fn storage(&self) -> Vec<Vec<u32>>;
}

macro_rules! slices_tuple {
    ($($t:ident $i:tt),*) => {
        impl<$($t: SliceElem),*> GpuSlices for ($(Vec<$t>,)*) {
            type Wide = ($(Vec<$t::Wide>,)*);
            type Bound = ($(Vec<$t::Bound>,)*);
            const COUNT: usize = [$($i),*].len();
            fn widen(&self) -> Self::Wide {
                ($(self.$i.iter().map(GpuValue::widen).collect(),)*)
            }
            fn to_bound(&self) -> Self::Bound {
                ($(self.$i.iter().map(GpuValue::to_bound).collect(),)*)
            }
            fn lens(&self) -> Vec<usize> {
                vec![$(self.$i.len()),*]
            }
            fn storage(&self) -> Vec<Vec<u32>> {
                vec![$(storage_words(&self.$i)),*]
            }
        }
    };
}

slices_tuple!(A 0);
slices_tuple!(A 0, B 1);
slices_tuple!(A 0, B 1, C 2);
slices_tuple!(A 0, B 1, C 2, D 3);

/// The kernel of a light-model function with slice parameters (see the
/// [module](self)): `S` the tuple of its slices as vectors, `A` the tuple of
/// its other parameters, `O` its result. Give it slices with
/// [`SliceKernel::with`] to evaluate or check it.
pub struct SliceKernel<S: GpuSlices, A: GpuArgs, O: GpuValue> {
    /// Names, shader and word counts, as for any kernel (the words are
    /// those of `A`).
    pub info: KernelInfo,
    /// The binding (in group [`BINDING_GROUP`]) of each slice of `S`.
    pub bindings: &'static [u32],
    /// The CPU function, as written.
    pub cpu: fn(&S, A) -> O,
    /// The f64 twin (`None`: compiled without twins, see
    /// [`crate::Kernel::reference`]).
    pub reference: Option<SliceFn<S::Wide, A::Wide, O::Wide>>,
    /// The error-bound twin (`None`: compiled without twins).
    pub bound: Option<SliceFn<S::Bound, A::Bound, O::Bound>>,
}

/// A function of slices `S` and an argument tuple `A` (a slice kernel's
/// twins, in their worlds).
pub type SliceFn<S, A, O> = fn(&S, A) -> O;

// By hand: the fields are `Copy` whatever `S` is.
impl<S: GpuSlices, A: GpuArgs, O: GpuValue> Clone for SliceKernel<S, A, O> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S: GpuSlices, A: GpuArgs, O: GpuValue> Copy for SliceKernel<S, A, O> {}

/// The bind group of every light model's storage bindings.
pub const BINDING_GROUP: u32 = 1;

impl<S: GpuSlices, A: GpuArgs, O: GpuValue> SliceKernel<S, A, O> {
    /// This kernel with its slices: what [`crate::gpu::GpuContext::eval`]
    /// and [`crate::parity::check`] take. The slices' twins and storage
    /// words are made once, here.
    pub fn with(&self, slices: S) -> WithSlices<S, A, O> {
        WithSlices {
            kernel: *self,
            wide: slices.widen(),
            bound: slices.to_bound(),
            words: std::sync::Arc::new(slices.storage()),
            slices,
            uploaded: std::sync::Arc::new(StorageCache::new()),
        }
    }
}

impl<S: GpuSlices, A: GpuArgs, O: GpuValue> std::fmt::Debug for SliceKernel<S, A, O> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SliceKernel")
            .field("name", &format!("{}::{}", self.info.module, self.info.name))
            .field("bindings", &self.bindings)
            .field("words_in", &self.info.words_in)
            .field("words_out", &self.info.words_out)
            .finish()
    }
}

/// A [`SliceKernel`] with its slices (from [`SliceKernel::with`]).
///
/// The slices' f64 and bound twins and their storage words are made once,
/// from the slices given, and the storage buffers are uploaded at the first
/// evaluation on a context and kept for the next evaluation on the same
/// context ([`StorageCache`]: one context at a time). The fields are
/// private so that none of these can fall out of step with the slices the
/// CPU function reads. Make another with [`SliceKernel::with`] for other
/// slices.
#[derive(Clone)]
pub struct WithSlices<S: GpuSlices, A: GpuArgs, O: GpuValue> {
    kernel: SliceKernel<S, A, O>,
    slices: S,
    pub(crate) wide: S::Wide,
    pub(crate) bound: S::Bound,
    /// Shared by clones, so that the words a kept bind group was made
    /// from are the same memory for all of them (see [`StorageCache`]).
    words: std::sync::Arc<Vec<Vec<u32>>>,
    /// Shared by clones: they hold the same slices.
    uploaded: std::sync::Arc<StorageCache>,
}

impl<S: GpuSlices, A: GpuArgs, O: GpuValue> WithSlices<S, A, O> {
    /// The kernel.
    pub fn kernel(&self) -> &SliceKernel<S, A, O> {
        &self.kernel
    }

    /// The slices, as the CPU function reads them.
    pub fn slices(&self) -> &S {
        &self.slices
    }
}

/// The GPU copy of a kernel's slices: the bind group of their storage
/// buffers, made by a context's first evaluation of a [`WithSlices`] and
/// reused by its later ones on that context; an evaluation on another
/// context uploads its own and keeps that one instead. It lives as long as
/// the `WithSlices` and its clones, and only a `WithSlices` makes one. A
/// kept group is reused only for the same storage: the same bindings,
/// element counts and word slices, by address and length (a `WithSlices`'s
/// words never change, and its clones share them). A hand-written
/// [`KernelRef`] that returns a `WithSlices`'s cache must return its
/// storage too.
#[derive(Debug)]
pub struct StorageCache {
    /// The context that made the bind group (see `GpuContext::id`), the
    /// bindings and element counts it holds, and the group.
    kept: std::sync::Mutex<Option<Kept>>,
    /// How many times the slices were uploaded into this cache.
    uploads: std::sync::atomic::AtomicUsize,
}

/// A kept bind group and what it was made for.
#[derive(Debug)]
struct Kept {
    context: u64,
    shape: Vec<StorageShape>,
    group: wgpu::BindGroup,
}

/// What identifies one storage binding's contents: its binding, element
/// count, and the address and length of its words.
pub(crate) type StorageShape = (u32, usize, usize, usize);

/// The shapes of `storage` (see [`StorageShape`]).
pub(crate) fn storage_shape(storage: &[(u32, usize, &[u32])]) -> Vec<StorageShape> {
    storage
        .iter()
        .map(|&(b, n, w)| (b, n, w.as_ptr() as usize, w.len()))
        .collect()
}

impl StorageCache {
    fn new() -> StorageCache {
        StorageCache {
            kept: std::sync::Mutex::new(None),
            uploads: std::sync::atomic::AtomicUsize::new(0),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Option<Kept>> {
        self.kept.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The bind group kept for context `context` and storage of this
    /// `shape`, if any.
    pub(crate) fn get(&self, context: u64, shape: &[StorageShape]) -> Option<wgpu::BindGroup> {
        self.lock()
            .as_ref()
            .filter(|k| k.context == context && k.shape == shape)
            .map(|k| k.group.clone())
    }

    /// Keeps `group`, just uploaded on context `context`, in place of any
    /// other.
    pub(crate) fn keep(&self, context: u64, shape: Vec<StorageShape>, group: wgpu::BindGroup) {
        self.uploads
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        *self.lock() = Some(Kept {
            context,
            shape,
            group,
        });
    }

    /// Whether a bind group is kept (for any context).
    pub fn is_kept(&self) -> bool {
        self.lock().is_some()
    }

    /// How many times the slices were uploaded and kept here: once per
    /// context switch, not once per evaluation.
    pub fn uploads(&self) -> usize {
        self.uploads.load(std::sync::atomic::Ordering::Relaxed)
    }
}

impl<S: GpuSlices, A: GpuArgs, O: GpuValue> std::fmt::Debug for WithSlices<S, A, O> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WithSlices")
            .field("kernel", &self.kernel)
            .field("lens", &self.slices.lens())
            .finish()
    }
}

impl<S: GpuSlices, A: GpuArgs, O: GpuValue> KernelRef for WithSlices<S, A, O> {
    type Args = A;
    type Out = O;
    fn info(&self) -> KernelInfo {
        self.kernel.info
    }
    fn cpu(&self, a: A) -> O {
        (self.kernel.cpu)(&self.slices, a)
    }
    fn reference(&self, a: A::Wide) -> Option<O::Wide> {
        Some((self.kernel.reference?)(&self.wide, a))
    }
    fn bound(&self, a: A::Bound) -> Option<O::Bound> {
        Some((self.kernel.bound?)(&self.bound, a))
    }
    fn has_twins(&self) -> bool {
        self.kernel.reference.is_some() && self.kernel.bound.is_some()
    }
    fn storage_cache(&self) -> Option<&StorageCache> {
        Some(&self.uploaded)
    }
    fn storage(&self) -> Vec<(u32, usize, &[u32])> {
        self.kernel
            .bindings
            .iter()
            .zip(self.slices.lens())
            .zip(self.words.iter())
            .map(|((&b, n), w)| (b, n, &w[..]))
            .collect()
    }
}

/// The bind group of a kernel's or a shader's slices: one storage buffer per
/// `(binding, words)`, at group [`BINDING_GROUP`] of `layout`.
pub(crate) fn bind_group<'a>(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    layout: &wgpu::BindGroupLayout,
    slices: impl Iterator<Item = (u32, &'a [u32])>,
) -> wgpu::BindGroup {
    let buffers: Vec<(u32, wgpu::Buffer)> = slices
        .map(|(b, words)| {
            let buf = super::upload(
                device,
                queue,
                &format!("slice at binding {b}"),
                bytemuck::cast_slice(words),
                wgpu::BufferUsages::STORAGE,
            );
            (b, buf)
        })
        .collect();
    let entries: Vec<wgpu::BindGroupEntry> = buffers
        .iter()
        .map(|(b, buf)| wgpu::BindGroupEntry {
            binding: *b,
            resource: buf.as_entire_binding(),
        })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("slices"),
        layout,
        entries: &entries,
    })
}
