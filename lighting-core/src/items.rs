//! The item table and kernel descriptors that `#[light_model]` emits.

use crate::value::{GpuArgs, GpuValue};

/// What an item of the table is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ItemKind {
    /// A WGSL helper that gives a built-in Rust's meaning (`rs_round`, ...).
    Helper,
    Struct,
    Const,
    /// A module-scope storage binding: the slice parameter of that name
    /// (see [`crate::slices`]).
    Binding,
    Function,
}

/// One item of a light model: its WGSL text and what it depends on.
#[derive(Clone, Copy, Debug)]
pub struct Item {
    /// The light-model module it belongs to (its Rust name, e.g. `light`).
    pub module: &'static str,
    /// The Rust name (helpers: their WGSL name).
    pub name: &'static str,
    /// The WGSL name (differs from `name` only for WGSL reserved words).
    pub wgsl_name: &'static str,
    pub kind: ItemKind,
    /// This item's own WGSL declaration.
    pub wgsl: &'static str,
    /// WGSL names of the items it uses directly (unique in a module, unlike
    /// Rust names, which a helper may share with a user function).
    pub deps: &'static [&'static str],
}

/// An item asked for by name is not in the table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SelectError {
    pub name: String,
}

impl std::fmt::Display for SelectError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "light model has no item named `{}`", self.name)
    }
}

impl std::error::Error for SelectError {}

/// Marks the items named in `roots` (Rust names) and everything they depend
/// on (by WGSL name); the first unknown root is the error.
pub(crate) fn closure(items: &[Item], roots: &[&str]) -> Result<Vec<bool>, SelectError> {
    let mut keep = vec![false; items.len()];
    let mut stack: Vec<&str> = Vec::new();
    for r in roots {
        let Some(root) = find(items, r) else {
            return Err(SelectError {
                name: r.to_string(),
            });
        };
        stack.push(root.wgsl_name);
    }
    while let Some(n) = stack.pop() {
        if let Some(i) = items.iter().position(|x| x.wgsl_name == n) {
            if !keep[i] {
                keep[i] = true;
                stack.extend(items[i].deps.iter().copied());
            }
        }
    }
    Ok(keep)
}

/// The WGSL of the items named in `roots` and everything they depend on, in
/// table order, and nothing else.
///
/// ```
/// use lighting_core::light_model;
/// #[light_model]
/// mod m {
///     pub const K: f32 = 2.0;
///     pub fn twice(x: f32) -> f32 { x * K }
///     pub fn unused(x: f32) -> f32 { x.round() }
/// }
/// let wgsl = lighting_core::select(m::ITEMS, &["twice"]).unwrap();
/// assert!(wgsl.contains("const K") && wgsl.contains("fn twice"));
/// assert!(!wgsl.contains("unused") && !wgsl.contains("rs_round"));
/// assert!(lighting_core::select(m::ITEMS, &["nope"]).is_err());
/// ```
pub fn select(items: &[Item], roots: &[&str]) -> Result<String, SelectError> {
    let keep = closure(items, roots)?;
    let mut out = String::new();
    for (i, item) in items.iter().enumerate() {
        if keep[i] {
            if !out.is_empty() {
                out.push('\n');
            }
            out.push_str(item.wgsl);
        }
    }
    Ok(out)
}

/// The item a user asks for by its Rust name: the module's own item before a
/// helper of the same name.
pub fn find<'a>(items: &'a [Item], name: &str) -> Option<&'a Item> {
    items
        .iter()
        .find(|i| i.name == name && i.kind != ItemKind::Helper)
        .or_else(|| items.iter().find(|i| i.name == name))
}

/// Operations in a function (its callees included) whose GPU accuracy is
/// bounded by the WGSL accuracy rules rather than correct rounding.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// `+ - *` (correctly rounded: on the GPU either neighbouring f32; may be
    /// fused into fma).
    pub arith: u32,
    /// Divisions (2.5 ULP in WGSL).
    pub div: u32,
    /// Square roots and what is built on them (inherited from inverseSqrt).
    pub sqrt: u32,
    /// `exp`, `exp2`, `ln`, `log2`, `powf`.
    pub exp_log: u32,
    /// Trigonometric and hyperbolic functions.
    pub trig: u32,
}

/// A function of a light model, ready to run on a GPU: its compute-shader
/// wrapper, its CPU function and its f64 twin.
///
/// `A` is the tuple of parameter types, `O` the result type.
#[derive(Clone, Copy)]
pub struct Kernel<A: GpuArgs, O: GpuValue> {
    pub name: &'static str,
    pub module: &'static str,
    pub wgsl_name: &'static str,
    /// The model's item table (a function that returns it, so that a
    /// descriptor's value does not change when another item's text does):
    /// [`Kernel::shader`] takes the items this function needs from it.
    pub items: fn() -> &'static [Item],
    /// The kernel's own WGSL: the bindings (argument tuples from binding 0,
    /// results to binding 1, the count from the uniform at binding 2), its
    /// entry points and their helpers, with `$0`, `$1`, .. where the names
    /// [`Kernel::kernel_names`] holds go (`$` is no WGSL character). The
    /// kernels of a model's functions with the same argument and result
    /// types share one such text; [`Kernel::kernel_text`] writes the names
    /// in. Validated by naga at compile time together with the model's items.
    pub kernel_wgsl: &'static str,
    /// The names [`Kernel::kernel_wgsl`]'s `$0`, `$1`, .. stand for: the
    /// function's, its entry points' and their helpers' and locals'.
    pub kernel_names: &'static [&'static str],
    /// The name of the shader's `@compute` entry point (a fresh name, never
    /// found by searching the text, which holds the user's doc comments).
    pub entry: &'static str,
    /// The benchmark entry point of the same shader: `count.y` evaluations
    /// per invocation on distinct inputs, folded into one word per
    /// invocation (differential timing in [`crate::report`]).
    pub bench_entry: &'static str,
    /// The same loop without the call: what differential timing subtracts.
    pub bench_empty_entry: &'static str,
    pub words_in: usize,
    pub words_out: usize,
    pub ops: OpCounts,
    /// The CPU function, as written (`fn(A0, A1, ..) -> O`: the model's
    /// function itself; [`GpuArgs::call`] calls it with a tuple).
    pub cpu: A::Fn<O>,
    /// The f64 twin: `None` when the model was compiled without its
    /// functions' twins (lighting-core's `twins` feature off), and then
    /// [`crate::parity::check`], [`crate::report`] and the scene comparisons
    /// give [`crate::gpu::GpuError::NoTwins`].
    pub reference: Option<A::WideFn<O::Wide>>,
    /// The error-bound twin (see [`crate::bound`]); `None` as `reference`.
    pub bound: Option<A::BoundFn<O::Bound>>,
}

/// What every kernel descriptor holds besides its functions: names, the
/// kernel's WGSL and entry points, word counts, operation counts (see
/// [`Kernel`], whose fields of the same names these are).
#[derive(Clone, Copy, Debug)]
pub struct KernelInfo {
    pub name: &'static str,
    pub module: &'static str,
    pub wgsl_name: &'static str,
    /// The model's item table, as in [`Kernel::items`].
    pub items: fn() -> &'static [Item],
    pub kernel_wgsl: &'static str,
    pub kernel_names: &'static [&'static str],
    pub entry: &'static str,
    pub bench_entry: &'static str,
    pub bench_empty_entry: &'static str,
    pub words_in: usize,
    pub words_out: usize,
    pub ops: OpCounts,
}

impl KernelInfo {
    /// A descriptor's names, texts and counts as `#[light_model]` writes
    /// them: `[wgsl_name, entry, bench_entry, bench_empty_entry]`,
    /// `[words_in, words_out]` and `[arith, div, sqrt, exp_log, trig]`.
    #[doc(hidden)]
    #[allow(clippy::too_many_arguments)]
    pub const fn __of(
        items: fn() -> &'static [Item],
        module: &'static str,
        name: &'static str,
        kernel_wgsl: &'static str,
        kernel_names: &'static [&'static str],
        [wgsl_name, entry, bench_entry, bench_empty_entry]: [&'static str; 4],
        [words_in, words_out]: [usize; 2],
        [arith, div, sqrt, exp_log, trig]: [u32; 5],
    ) -> KernelInfo {
        KernelInfo {
            name,
            module,
            wgsl_name,
            items,
            kernel_wgsl,
            kernel_names,
            entry,
            bench_entry,
            bench_empty_entry,
            words_in,
            words_out,
            ops: OpCounts {
                arith,
                div,
                sqrt,
                exp_log,
                trig,
            },
        }
    }

    /// The complete compute shader: the items the function needs and the
    /// kernel's own WGSL (see [`Kernel::shader`]).
    pub fn shader(&self) -> String {
        // The macro writes the item table the kernel names; a hand-built
        // descriptor that names a missing function gets its entry points
        // alone, which the evaluator reports as a shader error.
        let mut text = select((self.items)(), &[self.name]).unwrap_or_default();
        text.push('\n');
        text.push_str(&self.kernel_text());
        text
    }

    /// The kernel's own WGSL with its names written in (see
    /// [`Kernel::kernel_wgsl`]).
    pub fn kernel_text(&self) -> String {
        fill_names(self.kernel_wgsl, self.kernel_names)
    }
}

/// `text` with each `$k` replaced by `names[k]`; a `$` that names nothing
/// stays as it is (WGSL has no `$`, so naga reports it).
pub(crate) fn fill_names(text: &str, names: &[&str]) -> String {
    let mut out = String::with_capacity(text.len() + names.iter().map(|n| n.len()).sum::<usize>());
    let mut rest = text;
    while let Some(at) = rest.find('$') {
        out.push_str(&rest[..at]);
        let after = &rest[at + 1..];
        let digits = after.bytes().take_while(u8::is_ascii_digit).count();
        match after[..digits]
            .parse::<usize>()
            .ok()
            .and_then(|k| names.get(k))
        {
            Some(name) => out.push_str(name),
            None => {
                out.push('$');
                out.push_str(&after[..digits]);
            }
        }
        rest = &after[digits..];
    }
    out.push_str(rest);
    out
}

/// Anything the evaluator and [`crate::parity::check`] can run: a
/// [`Kernel`], a reference to one, or a [`crate::slices::SliceKernel`]
/// with its slices.
pub trait KernelRef {
    type Args: GpuArgs;
    type Out: GpuValue;
    /// Names, shader, entry points and word counts.
    fn info(&self) -> KernelInfo;
    /// The CPU function.
    fn cpu(&self, a: Self::Args) -> Self::Out;
    /// The f64 twin (`None`: compiled without twins, see [`Kernel::reference`]).
    fn reference(&self, a: <Self::Args as GpuArgs>::Wide) -> Option<<Self::Out as GpuValue>::Wide>;
    /// The error-bound twin (`None`: compiled without twins).
    fn bound(&self, a: <Self::Args as GpuArgs>::Bound) -> Option<<Self::Out as GpuValue>::Bound>;
    /// Whether the kernel has both twins.
    fn has_twins(&self) -> bool;
    /// The storage buffers the kernel reads besides its arguments: for each,
    /// its binding in group [`crate::slices::BINDING_GROUP`], its element
    /// count and its words. None for a plain [`Kernel`].
    fn storage(&self) -> Vec<(u32, usize, &[u32])> {
        Vec::new()
    }
    /// Where the GPU copy of [`KernelRef::storage`] is kept between
    /// evaluations ([`crate::slices::StorageCache`]); `None`: uploaded at
    /// every evaluation. An implementation that forwards a
    /// [`crate::WithSlices`]'s cache forwards its storage with it.
    fn storage_cache(&self) -> Option<&crate::slices::StorageCache> {
        None
    }
}

impl<A: GpuArgs, O: GpuValue> KernelRef for Kernel<A, O> {
    type Args = A;
    type Out = O;
    fn info(&self) -> KernelInfo {
        KernelInfo {
            name: self.name,
            module: self.module,
            wgsl_name: self.wgsl_name,
            items: self.items,
            kernel_wgsl: self.kernel_wgsl,
            kernel_names: self.kernel_names,
            entry: self.entry,
            bench_entry: self.bench_entry,
            bench_empty_entry: self.bench_empty_entry,
            words_in: self.words_in,
            words_out: self.words_out,
            ops: self.ops,
        }
    }
    fn cpu(&self, a: A) -> O {
        A::call(self.cpu, a)
    }
    fn reference(&self, a: A::Wide) -> Option<O::Wide> {
        Some(A::call_wide(self.reference?, a))
    }
    fn bound(&self, a: A::Bound) -> Option<O::Bound> {
        Some(A::call_bound(self.bound?, a))
    }
    fn has_twins(&self) -> bool {
        self.reference.is_some() && self.bound.is_some()
    }
}

impl<K: KernelRef + ?Sized> KernelRef for &K {
    type Args = K::Args;
    type Out = K::Out;
    fn info(&self) -> KernelInfo {
        (**self).info()
    }
    fn cpu(&self, a: K::Args) -> K::Out {
        (**self).cpu(a)
    }
    fn reference(&self, a: <K::Args as GpuArgs>::Wide) -> Option<<K::Out as GpuValue>::Wide> {
        (**self).reference(a)
    }
    fn bound(&self, a: <K::Args as GpuArgs>::Bound) -> Option<<K::Out as GpuValue>::Bound> {
        (**self).bound(a)
    }
    fn has_twins(&self) -> bool {
        (**self).has_twins()
    }
    fn storage(&self) -> Vec<(u32, usize, &[u32])> {
        (**self).storage()
    }
    fn storage_cache(&self) -> Option<&crate::slices::StorageCache> {
        (**self).storage_cache()
    }
}

impl<A: GpuArgs, O: GpuValue> Kernel<A, O> {
    /// The descriptor of a model function without its twins, as
    /// `#[light_model]` writes it (no field names: a model's descriptors
    /// are a good part of its expansion, which every rebuild compiles).
    #[doc(hidden)]
    pub const fn __new(info: KernelInfo, cpu: A::Fn<O>) -> Self {
        Kernel::__parts(info, cpu, None, None)
    }

    /// The descriptor of a model function with its f64 and bound twins, as
    /// `#[light_model]` writes it.
    #[doc(hidden)]
    pub const fn __with_twins(
        info: KernelInfo,
        cpu: A::Fn<O>,
        reference: A::WideFn<O::Wide>,
        bound: A::BoundFn<O::Bound>,
    ) -> Self {
        Kernel::__parts(info, cpu, Some(reference), Some(bound))
    }

    const fn __parts(
        info: KernelInfo,
        cpu: A::Fn<O>,
        reference: Option<A::WideFn<O::Wide>>,
        bound: Option<A::BoundFn<O::Bound>>,
    ) -> Self {
        Kernel {
            name: info.name,
            module: info.module,
            wgsl_name: info.wgsl_name,
            items: info.items,
            kernel_wgsl: info.kernel_wgsl,
            kernel_names: info.kernel_names,
            entry: info.entry,
            bench_entry: info.bench_entry,
            bench_empty_entry: info.bench_empty_entry,
            words_in: info.words_in,
            words_out: info.words_out,
            ops: info.ops,
            cpu,
            reference,
            bound,
        }
    }

    /// The complete compute shader: the items the function needs (by
    /// [`select`]) and [`Kernel::kernel_wgsl`], assembled on demand (the
    /// evaluator builds it once per context and pipeline).
    ///
    /// ```
    /// let k = lighting_core::light::kernels::attenuation;
    /// let shader = k.shader();
    /// assert!(shader.contains("fn attenuation(") && shader.contains(k.entry));
    /// assert!(!shader.contains("fn spot_light(")); // only what it needs
    /// ```
    pub fn shader(&self) -> String {
        self.info().shader()
    }

    /// The kernel's own WGSL with its names written in: its entry points and
    /// helpers, without the items.
    ///
    /// ```
    /// let k = lighting_core::light::kernels::attenuation;
    /// assert!(k.kernel_text().contains(&format!("fn {}(", k.entry)));
    /// assert!(!k.kernel_text().contains('$'));
    /// ```
    pub fn kernel_text(&self) -> String {
        self.info().kernel_text()
    }
}

impl<A: GpuArgs, O: GpuValue> std::fmt::Debug for Kernel<A, O> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Kernel")
            .field("name", &format!("{}::{}", self.module, self.name))
            .field("words_in", &self.words_in)
            .field("words_out", &self.words_out)
            .field("ops", &self.ops)
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::fill_names;

    #[test]
    fn names_fill_their_places_and_nothing_else() {
        assert_eq!(
            fill_names("fn $0() { $1($0); } $10 $9 $ $x", &["a", "b"]),
            "fn a() { b(a); } $10 $9 $ $x"
        );
        let names: Vec<String> = (0..12).map(|i| format!("n{i}")).collect();
        let names: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        assert_eq!(fill_names("$11($1, $0)", &names), "n11(n1, n0)");
        assert_eq!(fill_names("no names", &[]), "no names");
    }
}
