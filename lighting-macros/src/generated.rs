//! What the expansion makes of a model before it becomes tokens: the item
//! table's entries, the kernels, their templates. The descriptors and the
//! expansion both read it (`descriptor.rs`, `expand/`), so it lives apart
//! from either.

use crate::back::Frag;
use crate::ir::*;

/// One entry of the item table.
pub struct ItemInfo {
    pub name: String,
    pub wgsl_name: String,
    pub kind: &'static str,
    pub text: Frag,
    pub deps: Vec<String>,
}

/// Everything generated from a model, before it becomes tokens.
pub struct Generated {
    pub model: Model,
    pub layouts: Vec<crate::layout::StructLayout>,
    pub items: Vec<ItemInfo>,
    pub wgsl: String,
    pub kernels: Vec<KernelInfo>,
    /// The kernels' own texts, each once: `$0`, `$1`, .. where a kernel's
    /// own names go (see `expand::template_of`).
    pub templates: Vec<String>,
}

pub struct KernelInfo {
    pub func: usize,
    /// The kernel's own WGSL, as a template of [`Generated::templates`]:
    /// the bindings, its entry points and helpers (the items it needs come
    /// from the item table at run time).
    pub template: usize,
    /// The names the template's `$0`, `$1`, .. stand for.
    pub names: Vec<String>,
    /// The names this kernel made or took from its function (the function's,
    /// its entry points', helpers' and locals'), before templating.
    pub own_names: Vec<String>,
    /// The `@compute` entry point's name (fresh: never a user's name).
    pub entry: String,
    /// The benchmark entry points' names (with the call, without it).
    pub bench_entry: String,
    pub bench_empty_entry: String,
    pub words_in: usize,
    pub words_out: usize,
    pub ops: OpCounts,
}
