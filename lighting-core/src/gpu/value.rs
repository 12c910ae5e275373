//! Values that cross to the GPU in kernel buffers, flattened to 32-bit words.

use glam::{DMat2, DMat3, DMat4, DVec2, DVec3, DVec4, Mat2, Mat3, Mat4, Vec2, Vec3, Vec4};

use crate::bound::{BMat2, BMat3, BMat4, BVec2, BVec3, BVec4, B};

/// Word `i` of `w`, or 0 past its end.
#[doc(hidden)]
pub fn word(w: &[u32], i: usize) -> u32 {
    w.get(i).copied().unwrap_or(0)
}

/// One lane of a value, for comparing results: floats by ULP, the rest exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Lane {
    F32(f32),
    Int(i64),
    Bool(bool),
}

/// A value a kernel takes or returns. It is written to the kernel's flat
/// `array<u32>` buffers: scalars and vectors lane by lane, structs of a light
/// model as the bytes of their GPU twin (`GpuStruct::to_gpu`, padding
/// included: the kernel reads every field at naga's offset). It has a wide
/// twin for the f64 reference and a bound twin for the error analysis.
///
/// ```
/// use lighting_core::{GpuValue, glam::Vec3};
/// let mut words = Vec::new();
/// Vec3::new(1.0, 2.0, 3.0).write_words(&mut words);
/// assert_eq!(words.len(), 3);
/// assert_eq!(Vec3::read_words(&words), Vec3::new(1.0, 2.0, 3.0));
/// ```
pub trait GpuValue: Copy + std::fmt::Debug + 'static {
    /// The f64 twin's type (`f32 -> f64`, `Vec3 -> DVec3`).
    type Wide: Copy + std::fmt::Debug;
    /// Words this value takes in a kernel buffer.
    const WORDS: usize;
    fn write_words(&self, out: &mut Vec<u32>);
    /// Reads a value from the first `WORDS` words; words past the end of
    /// `words` read as 0 (never a panic: the evaluator checks the count).
    fn read_words(words: &[u32]) -> Self;
    fn widen(&self) -> Self::Wide;
    fn lanes(&self, out: &mut Vec<Lane>);
    /// The lanes of the wide twin, as f64.
    fn wide_lanes(wide: &Self::Wide, out: &mut Vec<f64>);
    /// The type in the error-bound twin (`f32 -> B`, `Vec3 -> BVec3`).
    type Bound: Copy + std::fmt::Debug;
    /// This value as an exact input of the error-bound twin.
    fn to_bound(&self) -> Self::Bound;
    /// The lanes of a bound-twin value.
    fn bound_lanes(b: &Self::Bound, out: &mut Vec<B>);
}

impl GpuValue for f32 {
    type Wide = f64;
    const WORDS: usize = 1;
    fn write_words(&self, out: &mut Vec<u32>) {
        out.push(self.to_bits());
    }
    fn read_words(w: &[u32]) -> Self {
        f32::from_bits(word(w, 0))
    }
    fn widen(&self) -> f64 {
        *self as f64
    }
    fn lanes(&self, out: &mut Vec<Lane>) {
        out.push(Lane::F32(*self));
    }
    fn wide_lanes(w: &f64, out: &mut Vec<f64>) {
        out.push(*w);
    }
    type Bound = B;
    fn to_bound(&self) -> B {
        B::input(*self)
    }
    fn bound_lanes(b: &B, out: &mut Vec<B>) {
        out.push(*b);
    }
}

impl GpuValue for i32 {
    type Wide = i32;
    const WORDS: usize = 1;
    fn write_words(&self, out: &mut Vec<u32>) {
        out.push(*self as u32);
    }
    fn read_words(w: &[u32]) -> Self {
        word(w, 0) as i32
    }
    fn widen(&self) -> i32 {
        *self
    }
    fn lanes(&self, out: &mut Vec<Lane>) {
        out.push(Lane::Int(*self as i64));
    }
    fn wide_lanes(w: &i32, out: &mut Vec<f64>) {
        out.push(*w as f64);
    }
    type Bound = i32;
    fn to_bound(&self) -> i32 {
        *self
    }
    fn bound_lanes(b: &i32, out: &mut Vec<B>) {
        out.push(B::exact(*b as f64));
    }
}

impl GpuValue for u32 {
    type Wide = u32;
    const WORDS: usize = 1;
    fn write_words(&self, out: &mut Vec<u32>) {
        out.push(*self);
    }
    fn read_words(w: &[u32]) -> Self {
        word(w, 0)
    }
    fn widen(&self) -> u32 {
        *self
    }
    fn lanes(&self, out: &mut Vec<Lane>) {
        out.push(Lane::Int(*self as i64));
    }
    fn wide_lanes(w: &u32, out: &mut Vec<f64>) {
        out.push(*w as f64);
    }
    type Bound = u32;
    fn to_bound(&self) -> u32 {
        *self
    }
    fn bound_lanes(b: &u32, out: &mut Vec<B>) {
        out.push(B::exact(*b as f64));
    }
}

impl GpuValue for bool {
    type Wide = bool;
    const WORDS: usize = 1;
    fn write_words(&self, out: &mut Vec<u32>) {
        out.push(*self as u32);
    }
    fn read_words(w: &[u32]) -> Self {
        word(w, 0) != 0
    }
    fn widen(&self) -> bool {
        *self
    }
    fn lanes(&self, out: &mut Vec<Lane>) {
        out.push(Lane::Bool(*self));
    }
    fn wide_lanes(w: &bool, out: &mut Vec<f64>) {
        out.push(if *w { 1.0 } else { 0.0 });
    }
    type Bound = bool;
    fn to_bound(&self) -> bool {
        *self
    }
    fn bound_lanes(b: &bool, out: &mut Vec<B>) {
        out.push(B::exact(if *b { 1.0 } else { 0.0 }));
    }
}

macro_rules! vec_value {
    ($v:ty, $d:ty, $b:ty, $n:expr, [$($c:ident),*]) => {
        impl GpuValue for $v {
            type Wide = $d;
            const WORDS: usize = $n;
            fn write_words(&self, out: &mut Vec<u32>) {
                $(out.push(self.$c.to_bits());)*
            }
            fn read_words(w: &[u32]) -> Self {
                let a: [f32; $n] = std::array::from_fn(|i| f32::from_bits(word(w, i)));
                <$v>::from_array(a)
            }
            fn widen(&self) -> $d {
                self.as_dvec()
            }
            fn lanes(&self, out: &mut Vec<Lane>) {
                $(out.push(Lane::F32(self.$c));)*
            }
            fn wide_lanes(w: &$d, out: &mut Vec<f64>) {
                $(out.push(w.$c);)*
            }
            type Bound = $b;
            fn to_bound(&self) -> $b {
                <$b>::input(*self)
            }
            fn bound_lanes(b: &$b, out: &mut Vec<B>) {
                $(out.push(b.$c);)*
            }
        }
    };
}

trait AsDVec<D> {
    fn as_dvec(&self) -> D;
}
impl AsDVec<DVec2> for Vec2 {
    fn as_dvec(&self) -> DVec2 {
        self.as_dvec2()
    }
}
impl AsDVec<DVec3> for Vec3 {
    fn as_dvec(&self) -> DVec3 {
        self.as_dvec3()
    }
}
impl AsDVec<DVec4> for Vec4 {
    fn as_dvec(&self) -> DVec4 {
        self.as_dvec4()
    }
}

vec_value!(Vec2, DVec2, BVec2, 2, [x, y]);
vec_value!(Vec3, DVec3, BVec3, 3, [x, y, z]);
vec_value!(Vec4, DVec4, BVec4, 4, [x, y, z, w]);

/// Matrices: column after column (`to_cols_array`), as the kernel reads
/// them outside a struct.
macro_rules! mat_value {
    ($m:ty, $d:ty, $b:ty, $col:ty, $n:expr, $widen:ident, [$($c:ident),*]) => {
        impl GpuValue for $m {
            type Wide = $d;
            const WORDS: usize = $n * $n;
            fn write_words(&self, out: &mut Vec<u32>) {
                out.extend(self.to_cols_array().iter().map(|x| x.to_bits()));
            }
            fn read_words(w: &[u32]) -> Self {
                let a: [f32; $n * $n] = std::array::from_fn(|i| f32::from_bits(word(w, i)));
                <$m>::from_cols_array(&a)
            }
            fn widen(&self) -> $d {
                self.$widen()
            }
            fn lanes(&self, out: &mut Vec<Lane>) {
                out.extend(self.to_cols_array().iter().map(|x| Lane::F32(*x)));
            }
            fn wide_lanes(w: &$d, out: &mut Vec<f64>) {
                out.extend_from_slice(&w.to_cols_array());
            }
            type Bound = $b;
            fn to_bound(&self) -> $b {
                <$b>::input(*self)
            }
            fn bound_lanes(b: &$b, out: &mut Vec<B>) {
                $(<$col as GpuValue>::bound_lanes(&b.$c, out);)*
            }
        }
    };
}

/// A `Mat3` field read from a struct's words: WGSL puts its columns 16 bytes
/// apart (each `vec3` padded to 16).
///
/// ```
/// use lighting_core::{glam::Vec3, mat3_from_struct_words};
/// let w: Vec<u32> = [1.0f32, 2.0, 3.0, 0.0, 4.0, 5.0, 6.0, 0.0, 7.0, 8.0, 9.0, 0.0]
///     .iter().map(|x| x.to_bits()).collect();
/// assert_eq!(mat3_from_struct_words(&w).y_axis, Vec3::new(4.0, 5.0, 6.0));
/// ```
pub fn mat3_from_struct_words(w: &[u32]) -> Mat3 {
    let col = |k: usize| Vec3::read_words(w.get(4 * k..).unwrap_or(&[]));
    Mat3::from_cols(col(0), col(1), col(2))
}

mat_value!(Mat2, DMat2, BMat2, Vec2, 2, as_dmat2, [x_axis, y_axis]);
mat_value!(
    Mat3,
    DMat3,
    BMat3,
    Vec3,
    3,
    as_dmat3,
    [x_axis, y_axis, z_axis]
);
mat_value!(
    Mat4,
    DMat4,
    BMat4,
    Vec4,
    4,
    as_dmat4,
    [x_axis, y_axis, z_axis, w_axis]
);

impl<T: GpuValue, const N: usize> GpuValue for [T; N] {
    type Wide = [T::Wide; N];
    const WORDS: usize = T::WORDS * N;
    fn write_words(&self, out: &mut Vec<u32>) {
        for v in self {
            v.write_words(out);
        }
    }
    fn read_words(w: &[u32]) -> Self {
        std::array::from_fn(|i| T::read_words(w.get(i * T::WORDS..).unwrap_or(&[])))
    }
    fn widen(&self) -> Self::Wide {
        std::array::from_fn(|i| self[i].widen())
    }
    fn lanes(&self, out: &mut Vec<Lane>) {
        for v in self {
            v.lanes(out);
        }
    }
    fn wide_lanes(w: &Self::Wide, out: &mut Vec<f64>) {
        for v in w {
            T::wide_lanes(v, out);
        }
    }
    type Bound = [T::Bound; N];
    fn to_bound(&self) -> Self::Bound {
        std::array::from_fn(|i| self[i].to_bound())
    }
    fn bound_lanes(b: &Self::Bound, out: &mut Vec<B>) {
        for v in b {
            T::bound_lanes(v, out);
        }
    }
}

/// The argument tuple of a kernel: `(f32,)`, `(f32, Vec3)`, ...
///
/// ```
/// use lighting_core::GpuArgs;
/// let mut words = Vec::new();
/// (1.0f32, 2u32).write_words(&mut words);
/// assert_eq!(words, vec![1.0f32.to_bits(), 2]);
/// assert_eq!(<(f32, u32) as GpuArgs>::WORDS, 2);
/// ```
pub trait GpuArgs: Copy + std::fmt::Debug + 'static {
    type Wide: Copy + std::fmt::Debug;
    type Bound: Copy + std::fmt::Debug;
    fn to_bound(&self) -> Self::Bound;
    const WORDS: usize;
    fn write_words(&self, out: &mut Vec<u32>);
    fn widen(&self) -> Self::Wide;
    /// The type of a function that takes these parameters one by one and
    /// returns `O`: what a kernel descriptor holds for the CPU function.
    type Fn<O>: Copy;
    /// The same for the f64 twin (each parameter widened).
    type WideFn<O>: Copy;
    /// The same for the error-bound twin.
    type BoundFn<O>: Copy;
    /// Calls `f` with the tuple's elements as its arguments.
    fn call<O>(f: Self::Fn<O>, a: Self) -> O;
    /// Calls the f64 twin `f` with the widened tuple's elements.
    fn call_wide<O>(f: Self::WideFn<O>, a: Self::Wide) -> O;
    /// Calls the error-bound twin `f` with the bound tuple's elements.
    fn call_bound<O>(f: Self::BoundFn<O>, a: Self::Bound) -> O;
}

/// A function of a parameter tuple's shape that does no work: what the
/// report's CPU timing subtracts (the loop, the arguments' reads, an
/// indirect call and its return), so that a cost is the function's own, as
/// it is once inlined into a caller (model functions are `#[inline]`).
/// Implemented for every tuple that is [`GpuArgs`].
pub trait CallShape: GpuArgs {
    /// `|_, _, ..| 0.0`, one parameter per element.
    fn noop() -> Self::Fn<f32>;
}

macro_rules! args_tuple {
    ($($t:ident $i:tt),*) => {
        impl<$($t: GpuValue),*> CallShape for ($($t,)*) {
            fn noop() -> Self::Fn<f32> {
                |$(_: $t),*| 0.0
            }
        }
        impl<$($t: GpuValue),*> GpuArgs for ($($t,)*) {
            type Wide = ($($t::Wide,)*);
            type Bound = ($($t::Bound,)*);
            #[allow(clippy::unused_unit)]
            fn to_bound(&self) -> Self::Bound {
                ($(self.$i.to_bound(),)*)
            }
            const WORDS: usize = 0 $(+ $t::WORDS)*;
            #[allow(unused_variables)]
            fn write_words(&self, out: &mut Vec<u32>) {
                $(self.$i.write_words(out);)*
            }
            #[allow(clippy::unused_unit)]
            fn widen(&self) -> Self::Wide {
                ($(self.$i.widen(),)*)
            }
            type Fn<O> = fn($($t),*) -> O;
            type WideFn<O> = fn($($t::Wide),*) -> O;
            type BoundFn<O> = fn($($t::Bound),*) -> O;
            #[allow(unused_variables)]
            #[inline]
            fn call<O>(f: Self::Fn<O>, a: Self) -> O {
                f($(a.$i),*)
            }
            #[allow(unused_variables)]
            #[inline]
            fn call_wide<O>(f: Self::WideFn<O>, a: Self::Wide) -> O {
                f($(a.$i),*)
            }
            #[allow(unused_variables)]
            #[inline]
            fn call_bound<O>(f: Self::BoundFn<O>, a: Self::Bound) -> O {
                f($(a.$i),*)
            }
        }
    };
}

args_tuple!();
args_tuple!(A 0);
args_tuple!(A 0, B 1);
args_tuple!(A 0, B 1, C 2);
args_tuple!(A 0, B 1, C 2, D 3);
args_tuple!(A 0, B 1, C 2, D 3, E 4);
args_tuple!(A 0, B 1, C 2, D 3, E 4, F 5);
args_tuple!(A 0, B 1, C 2, D 3, E 4, F 5, G 6);
args_tuple!(A 0, B 1, C 2, D 3, E 4, F 5, G 6, H 7);
args_tuple!(A 0, B 1, C 2, D 3, E 4, F 5, G 6, H 7, I 8);
args_tuple!(A 0, B 1, C 2, D 3, E 4, F 5, G 6, H 7, I 8, J 9);
args_tuple!(A 0, B 1, C 2, D 3, E 4, F 5, G 6, H 7, I 8, J 9, K 10);
args_tuple!(A 0, B 1, C 2, D 3, E 4, F 5, G 6, H 7, I 8, J 9, K 10, L 11);
