//! Buffer layouts checked on every path out of the library.
//!
//! A light model's WGSL structs state their GPU layout with explicit padding
//! members, so their natural layout is the one the GPU twins (`to_gpu()`,
//! [`crate::buffers`], [`crate::slices`]) promise. A translator or composer
//! could still lay a buffer out differently (GLSL's `std140` rounds a
//! `vec2`'s array stride up to 16; a writer that drops `@align`/`@size` on a
//! hand-written struct moves its members). The functions here read the
//! layout back from the output and compare it with what the WGSL said,
//! scalar by scalar (every value's byte offset and size, every array's
//! stride and length; names and grouping may differ):
//!
//! - [`check_bindings`]: every uniform and storage binding of a translated
//!   module (GLSL and SPIR-V read back by naga's front ends) against the
//!   source module's; the `backends` module (feature `backends`) calls it on every output it reads
//!   back.
//! - [`check_items`]: every struct of a light model found in a composed
//!   module (naga_oil's, WESL's, or any text that includes the model's WGSL),
//!   and every array of it, against the model's own declaration.
//!
//! ```
//! use lighting_core::{layouts, light};
//! // A shader that declares the model's structs and reads an array of one.
//! let shader = format!(
//!     "{}\n@group(0) @binding(0) var<storage, read> lights: array<PointLight>;\n\
//!      @compute @workgroup_size(1) fn main() {{ _ = lights[0].colour; }}",
//!     lighting_core::select(light::ITEMS, &["PointLight"]).unwrap()
//! );
//! let module = naga::front::wgsl::parse_str(&shader).unwrap();
//! layouts::check_items(&module, light::ITEMS).unwrap();
//! // The same struct with a field moved is refused, naming the field.
//! let moved = shader.replacen("struct PointLight {", "struct PointLight {\n    @align(32) dummy: f32,", 1);
//! let err = layouts::check_items(&naga::front::wgsl::parse_str(&moved).unwrap(), light::ITEMS).unwrap_err();
//! assert!(err.to_string().contains("PointLight"), "{err}");
//! ```

use naga::{Handle, Module, ResourceBinding, Type, TypeInner};

use crate::{Item, ItemKind};

/// A buffer whose layout differs between the WGSL and an output.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LayoutError {
    /// The output whose layout differs (`"GLSL"`, `"SPIR-V"`, `"naga_oil"`..).
    pub output: String,
    /// What differs: the binding or struct, then the member path
    /// (`@group(0) @binding(1) [].range`).
    pub place: String,
    /// The WGSL's (and the GPU twin's) layout there.
    pub expected: String,
    /// The output's layout there.
    pub found: String,
}

impl std::fmt::Display for LayoutError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the {} output lays out {} as {}, where the WGSL and its GPU twin have {}: \
             buffers filled for one would be misread by the other",
            self.output, self.place, self.found, self.expected
        )
    }
}

impl std::error::Error for LayoutError {}

/// A difference found under a type: its member path, expected and found.
pub(crate) struct Mismatch {
    pub(crate) path: String,
    pub(crate) expected: String,
    pub(crate) found: String,
}

fn mismatch(path: &str, expected: String, found: String) -> Mismatch {
    Mismatch {
        path: path.to_string(),
        expected,
        found,
    }
}

/// One scalar of a buffer, or one array (its element's scalars, relative
/// to the element's start): where the bytes of each value lie.
pub(crate) struct Leaf {
    /// The member path in its own module (`.point.colour.x`, `.w[]`).
    pub(crate) path: String,
    pub(crate) offset: u32,
    pub(crate) kind: LeafKind,
}

pub(crate) enum LeafKind {
    /// A scalar (or atomic) of this many bytes.
    Scalar(u8),
    Array {
        stride: u32,
        /// `None`: runtime-sized.
        count: Option<u32>,
        elem: Vec<Leaf>,
    },
    /// Something no buffer holds (an image, a sampler).
    Other(String),
}

/// The scalars of `ty` at `offset`, in order: members at their offsets,
/// vector components 1 scalar apart, matrix columns at the stride of
/// their column vector (8 bytes for two rows, 16 for three and four), arrays
/// as one leaf each. Two types with the same leaves put every value at the
/// same bytes, however a writer groups them (naga's SPIR-V writer splits a
/// `mat2x2` in a uniform buffer into two `vec2` members; an interface block
/// wraps a buffer's type in a struct of one member).
pub(crate) fn leaves(m: &Module, ty: Handle<Type>, offset: u32, path: &str, out: &mut Vec<Leaf>) {
    const LANES: [&str; 4] = ["x", "y", "z", "w"];
    let scalar = |out: &mut Vec<Leaf>, path: String, offset: u32, width: u8| {
        out.push(Leaf {
            path,
            offset,
            kind: LeafKind::Scalar(width),
        })
    };
    match &m.types[ty].inner {
        TypeInner::Scalar(s) | TypeInner::Atomic(s) => {
            scalar(out, path.to_string(), offset, s.width)
        }
        TypeInner::Vector { size, scalar: s } => {
            for (k, lane) in LANES.iter().enumerate().take(*size as usize) {
                let at = offset + k as u32 * u32::from(s.width);
                scalar(out, format!("{path}.{lane}"), at, s.width);
            }
        }
        TypeInner::Matrix {
            columns,
            rows,
            scalar: s,
        } => {
            let w = u32::from(s.width);
            let column = if *rows == naga::VectorSize::Bi {
                2 * w
            } else {
                4 * w
            };
            for c in 0..*columns as u32 {
                for r in 0..*rows as u32 {
                    let at = offset + c * column + r * w;
                    scalar(out, format!("{path}[{c}][{r}]"), at, s.width);
                }
            }
        }
        TypeInner::Struct { members, .. } => {
            for (k, member) in members.iter().enumerate() {
                let name = member.name.clone().unwrap_or_else(|| format!("member {k}"));
                let p = format!("{path}.{name}");
                leaves(m, member.ty, offset + member.offset, &p, out);
            }
        }
        TypeInner::Array { base, size, stride } => {
            let mut elem = Vec::new();
            leaves(m, *base, 0, &format!("{path}[]"), &mut elem);
            let count = match size {
                naga::ArraySize::Constant(n) => Some(n.get()),
                _ => None,
            };
            out.push(Leaf {
                path: path.to_string(),
                offset,
                kind: LeafKind::Array {
                    stride: *stride,
                    count,
                    elem,
                },
            });
        }
        other => out.push(Leaf {
            path: path.to_string(),
            offset,
            kind: LeafKind::Other(format!("{other:?}")),
        }),
    }
}

/// The first difference between two leaf lists, named by `a`'s paths.
pub(crate) fn compare_leaves(a: &[Leaf], b: &[Leaf]) -> Result<(), Mismatch> {
    for (k, x) in a.iter().enumerate() {
        let Some(y) = b.get(k) else {
            return Err(mismatch(
                &x.path,
                format!("a value at offset {}", x.offset),
                "nothing there".to_string(),
            ));
        };
        if x.offset != y.offset {
            return Err(mismatch(
                &x.path,
                format!("offset {}", x.offset),
                format!("offset {} (as `{}`)", y.offset, y.path),
            ));
        }
        match (&x.kind, &y.kind) {
            (LeafKind::Scalar(p), LeafKind::Scalar(q)) if p == q => {}
            (
                LeafKind::Array {
                    stride: sa,
                    count: na,
                    elem: ea,
                },
                LeafKind::Array {
                    stride: sb,
                    count: nb,
                    elem: eb,
                },
            ) => {
                // The element first: a moved member is the cause of a
                // stride that differs, and the more useful place to name.
                compare_leaves(ea, eb)?;
                if sa != sb {
                    return Err(mismatch(
                        &x.path,
                        format!("an array stride of {sa} bytes"),
                        format!("an array stride of {sb} bytes"),
                    ));
                }
                if na != nb {
                    let n = |c: &Option<u32>| {
                        c.map_or("a runtime-sized".to_string(), |n| n.to_string())
                    };
                    return Err(mismatch(
                        &x.path,
                        format!("{} elements", n(na)),
                        format!("{} elements", n(nb)),
                    ));
                }
            }
            (p, q) => {
                let what = |k: &LeafKind| match k {
                    LeafKind::Scalar(w) => format!("a {w}-byte scalar"),
                    LeafKind::Array { .. } => "an array".to_string(),
                    LeafKind::Other(t) => t.clone(),
                };
                return Err(mismatch(&x.path, what(p), what(q)));
            }
        }
    }
    if let Some(extra) = b.get(a.len()) {
        return Err(mismatch(
            &extra.path,
            "nothing there".to_string(),
            format!("a value at offset {}", extra.offset),
        ));
    }
    Ok(())
}

/// Compares where `ta` in `a` and `tb` in `b` put their bytes: every
/// scalar's offset and size, every array's stride and length, recursively.
/// Names and grouping may differ (a writer renames, wraps and splits); the
/// bytes may not.
fn compare(
    a: &Module,
    ta: Handle<Type>,
    b: &Module,
    tb: Handle<Type>,
    path: &str,
) -> Result<(), Mismatch> {
    let (mut la, mut lb) = (Vec::new(), Vec::new());
    leaves(a, ta, 0, path, &mut la);
    leaves(b, tb, 0, path, &mut lb);
    compare_leaves(&la, &lb)
}

/// A difference under the binding `place` (`@group(g) @binding(b)`), the
/// member path after it.
fn at_binding(output: &str, place: &str, m: Mismatch) -> LayoutError {
    LayoutError {
        output: output.to_string(),
        place: format!("{place} {}", m.path.trim_start_matches(place).trim())
            .trim_end()
            .to_string(),
        expected: m.expected,
        found: m.found,
    }
}

/// Checks every uniform and storage binding of `source` that `output` also
/// has (an output may leave out what its entry point does not use) for the
/// same layout. `slot` maps a source binding to the output's (GLSL's slots
/// are one number).
///
/// ```
/// use lighting_core::layouts::check_bindings;
/// let parse = |s: &str| naga::front::wgsl::parse_str(s).unwrap();
/// let a = parse("struct L { p: f32, r: f32 }\n@group(0) @binding(0) var<storage> l: array<L>;");
/// let b = parse("struct L { @size(16) p: f32, r: f32 }\n@group(0) @binding(0) var<storage> l: array<L>;");
/// check_bindings(&a, &a, "WGSL", |rb| rb).unwrap();
/// let e = check_bindings(&a, &b, "WGSL", |rb| rb).unwrap_err();
/// assert_eq!((e.place.as_str(), e.expected.as_str()), ("@group(0) @binding(0) [].r", "offset 4"));
/// ```
pub fn check_bindings(
    source: &Module,
    output: &Module,
    output_name: &str,
    slot: impl Fn(ResourceBinding) -> ResourceBinding,
) -> Result<(), LayoutError> {
    check_leaf_bindings(source, output_name, |rb, _| {
        let want = slot(rb);
        let (_, o) = output
            .global_variables
            .iter()
            .find(|(_, o)| o.binding == Some(want))?;
        let mut theirs = Vec::new();
        leaves(output, o.ty, 0, "", &mut theirs);
        Some(Ok(theirs))
    })
}

/// The first matrix of two rows (`matCx2`) under `ty`, by member path:
/// WGSL puts its columns 8 bytes apart, GLSL's `std140` 16.
fn cx2_matrix(module: &Module, ty: Handle<Type>, path: &str) -> Option<String> {
    match &module.types[ty].inner {
        TypeInner::Matrix { rows, .. } if *rows == naga::VectorSize::Bi => Some(path.to_string()),
        TypeInner::Struct { members, .. } => members.iter().enumerate().find_map(|(k, m)| {
            let name = m.name.clone().unwrap_or_else(|| format!("member {k}"));
            cx2_matrix(module, m.ty, &format!("{path}.{name}"))
        }),
        TypeInner::Array { base, .. } => cx2_matrix(module, *base, &format!("{path}[]")),
        _ => None,
    }
}

/// A uniform binding that GLSL's `std140` would lay out differently from
/// the WGSL, for the globals `used` keeps (an entry point's): a `matCx2`
/// (naga's GLSL front end refuses to read one back, so this says where).
pub(crate) fn std140_mismatch(
    module: &Module,
    used: impl Fn(Handle<naga::GlobalVariable>) -> bool,
) -> Option<LayoutError> {
    module.global_variables.iter().find_map(|(h, g)| {
        let rb = g.binding?;
        if g.space != naga::AddressSpace::Uniform || !used(h) {
            return None;
        }
        let place = format!("@group({}) @binding({})", rb.group, rb.binding);
        cx2_matrix(module, g.ty, "").map(|path| LayoutError {
            output: "GLSL".to_string(),
            place: format!("{place} {path}"),
            expected: "a matrix of two rows with columns 8 bytes apart".to_string(),
            found: "std140's columns 16 bytes apart (put the matrix in a storage buffer, or \
                    pass its columns as vec4s)"
                .to_string(),
        })
    })
}

/// Checks every uniform and storage binding of `source` for which `found`
/// gives the output's scalars (read from a text no naga front end reads:
/// MSL, HLSL; or from a module a naga front end read back: see
/// [`check_bindings`]) against the WGSL's.
pub(crate) fn check_leaf_bindings(
    source: &Module,
    output_name: &str,
    mut found: impl FnMut(ResourceBinding, &naga::GlobalVariable) -> Option<Result<Vec<Leaf>, String>>,
) -> Result<(), LayoutError> {
    for (_, g) in source.global_variables.iter() {
        let Some(rb) = g.binding else { continue };
        if !matches!(
            g.space,
            naga::AddressSpace::Uniform | naga::AddressSpace::Storage { .. }
        ) {
            continue;
        }
        // Absent: the output does not declare it (its entry points do not
        // use it). Declared but unreadable: an error, never a skip.
        let Some(theirs) = found(rb, g) else { continue };
        let place = format!("@group({}) @binding({})", rb.group, rb.binding);
        let theirs = theirs.map_err(|what| LayoutError {
            output: output_name.to_string(),
            place: place.clone(),
            expected: "a declaration laid out as the WGSL's".to_string(),
            found: format!("a declaration the reader cannot lay out: `{what}`"),
        })?;
        let mut ours = Vec::new();
        leaves(source, g.ty, 0, &place, &mut ours);
        compare_leaves(&ours, &theirs).map_err(|m| at_binding(output_name, &place, m))?;
    }
    Ok(())
}

/// Checks every struct of the model `items` that `module` holds under its
/// own WGSL name (a module that includes or composes the model's WGSL)
/// against the model's declaration, and every array of it in `module` for
/// the stride the GPU twin's size gives (an importing shader's
/// `array<Lamp>` is filled from `to_gpu()`).
pub fn check_items(module: &Module, items: &[Item]) -> Result<(), LayoutError> {
    check_items_named(module, items, "composed", &|wgsl_name| {
        wgsl_name.to_string()
    })
}

/// [`check_items`] for a module that names the model's structs otherwise:
/// `name_of` gives the name a struct of the model has in `module` (a
/// composer's mangled name: see `naga_oil::check_layouts`); `output` names
/// the output in the error.
pub fn check_items_named(
    module: &Module,
    items: &[Item],
    output: &str,
    name_of: &dyn Fn(&str) -> String,
) -> Result<(), LayoutError> {
    let structs: Vec<&Item> = items
        .iter()
        .filter(|i| i.kind == ItemKind::Struct)
        .collect();
    if structs.is_empty() {
        return Ok(());
    }
    let found: Vec<(&Item, Handle<Type>)> = module
        .types
        .iter()
        .filter_map(|(h, t)| {
            let name = t.name.as_deref()?;
            structs
                .iter()
                .find(|s| name_of(s.wgsl_name) == name)
                .map(|s| (*s, h))
        })
        .collect();
    if found.is_empty() {
        return Ok(());
    }
    let text = crate::select(
        items,
        &found.iter().map(|(s, _)| s.name).collect::<Vec<_>>(),
    )
    .map_err(|e| LayoutError {
        output: output.to_string(),
        place: e.name.clone(),
        expected: "the model's struct".to_string(),
        found: e.to_string(),
    })?;
    let own = naga::front::wgsl::parse_str(&text).map_err(|e| LayoutError {
        output: output.to_string(),
        place: "the model's structs".to_string(),
        expected: "WGSL that parses".to_string(),
        found: e.message().to_string(),
    })?;
    for (s, h) in &found {
        let Some((oh, ot)) = own
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some(s.wgsl_name))
        else {
            continue;
        };
        let place = format!("struct `{}::{}`", s.module, s.name);
        compare(&own, oh, module, *h, "").map_err(|m| LayoutError {
            output: output.to_string(),
            place: format!("{place}{}", m.path),
            expected: m.expected,
            found: m.found,
        })?;
        let TypeInner::Struct { span, .. } = ot.inner else {
            continue;
        };
        for (_, t) in module.types.iter() {
            if let TypeInner::Array { base, stride, .. } = t.inner {
                if base == *h && stride != span {
                    return Err(LayoutError {
                        output: output.to_string(),
                        place: format!("an array of {place}"),
                        expected: format!("an array stride of {span} bytes"),
                        found: format!("an array stride of {stride} bytes"),
                    });
                }
            }
        }
    }
    Ok(())
}

/// One struct of each layout shape, for the tests of every output path
/// (their WGSL; the Rust structs are never built).
#[cfg(all(
    test,
    any(feature = "backends", feature = "naga_oil", feature = "wesl")
))]
#[allow(dead_code)]
#[crate::light_model]
pub(crate) mod shapes {
    use crate::glam::{Mat2, Mat3, Mat4, Vec2, Vec3};
    #[derive(Clone, Copy, Debug)]
    pub struct Scalars {
        pub power: f32,
        pub range: f32,
    }
    #[derive(Clone, Copy, Debug)]
    pub struct Vec3ThenScalar {
        pub v: Vec3,
        pub s: f32,
    }
    #[derive(Clone, Copy, Debug)]
    pub struct ScalarThenVec3 {
        pub s: f32,
        pub v: Vec3,
    }
    #[derive(Clone, Copy, Debug)]
    pub struct Arrays {
        pub weights: [f32; 3],
        pub uvs: [Vec2; 2],
        pub count: u32,
    }
    #[derive(Clone, Copy, Debug)]
    pub struct Spot {
        pub pos: Vec3,
        pub w: [f32; 2],
        pub inner: Scalars,
        pub more: [Scalars; 2],
    }
    #[derive(Clone, Copy, Debug)]
    pub struct Matrices {
        pub rotation: Mat2,
        pub normal: Mat3,
        pub view: Mat4,
        pub s: f32,
    }
    #[derive(Clone, Copy, Debug)]
    pub struct Mat3s {
        pub normal: Mat3,
        pub cascades: [Mat3; 2],
        pub s: f32,
    }
    pub fn rotate(m: Mat2, v: Vec2) -> Vec2 {
        m * v
    }
}

/// The shapes whose uniform layout GLSL's `std140` keeps (all but a
/// `Mat2`'s), and a compute shader that copies one from a uniform array to
/// a storage array and back: both layouts, every member used.
#[cfg(all(test, any(feature = "backends", feature = "naga_oil")))]
pub(crate) mod shape_shaders {
    pub(crate) const STD140_SAFE: [&str; 6] = [
        "Scalars",
        "Vec3ThenScalar",
        "ScalarThenVec3",
        "Arrays",
        "Spot",
        "Mat3s",
    ];

    /// The bindings and entry point (the struct's declaration comes from
    /// whoever provides it: a selection, an import).
    pub(crate) fn copy_shader(name: &str) -> String {
        format!(
            "@group(0) @binding(0) var<uniform> u: array<{name}, 2>;\n\
             @group(1) @binding(3) var<storage, read_write> s: array<{name}>;\n\
             @compute @workgroup_size(1) fn main() {{ s[0] = u[1]; s[1] = s[0]; }}\n"
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Module {
        naga::front::wgsl::parse_str(s).unwrap()
    }

    #[test]
    fn a_moved_member_a_stride_a_size_and_a_shape_are_each_found() {
        let base = parse(
            "struct L { p: vec3<f32>, r: f32, w: array<vec4<f32>, 2> }\n\
             @group(0) @binding(0) var<uniform> u: L;\n\
             @group(0) @binding(1) var<storage> s: array<L>;",
        );
        let variant = |l: &str| {
            parse(&format!(
                "{l}\n@group(0) @binding(0) var<uniform> u: L;\n\
                 @group(0) @binding(1) var<storage> s: array<L>;"
            ))
        };
        check_bindings(&base, &base, "WGSL", |rb| rb).unwrap();
        let cases = [
            (
                "struct L { p: vec3<f32>, @align(16) r: f32, w: array<vec4<f32>, 2> }",
                ".r",
            ),
            (
                "struct L { p: vec3<f32>, r: f32, w: array<vec4<f32>, 3> }",
                ".w",
            ),
            (
                "struct L { p: vec3<f32>, r: f32, w: array<vec4<f32>, 2>, @size(16) x: f32 }",
                "",
            ),
            (
                "struct L { p: vec3<f32>, r: f32, w: array<vec2<f32>, 2> }",
                ".w[].z",
            ),
            (
                "struct L { p: vec3<f32>, r: f32, w: array<mat3x3<f32>, 2> }",
                ".w[].w",
            ),
        ];
        for (l, path) in cases {
            let e = check_bindings(&base, &variant(l), "test", |rb| rb).unwrap_err();
            assert!(e.place.starts_with("@group(0) @binding(0)"), "{l}: {e}");
            assert!(
                e.place.ends_with(path),
                "{l}: {} does not end with {path}",
                e.place
            );
            assert_ne!(e.expected, e.found, "{l}");
        }
        // The same bytes, grouped otherwise, are the same layout: a scalar's
        // kind, a vec4 for a vec3 and its f32, a mat2x2 for a vec4, a
        // matrix split into its columns.
        for same in [
            "struct L { p: vec3<f32>, r: i32, w: array<vec4<f32>, 2> }",
            "struct L { p: vec4<f32>, w: array<vec4<f32>, 2> }",
            "struct L { p: vec3<f32>, r: f32, w: array<mat2x2<f32>, 2> }",
        ] {
            check_bindings(&base, &variant(same), "test", |rb| rb)
                .unwrap_or_else(|e| panic!("{same}: {e}"));
        }
        let m = parse("@group(0) @binding(0) var<uniform> m: mat2x2<f32>;");
        let split = parse(
            "struct M { c0: vec2<f32>, c1: vec2<f32> }\n@group(0) @binding(0) var<uniform> m: M;",
        );
        check_bindings(&m, &split, "test", |rb| rb).unwrap();
    }

    #[test]
    fn a_block_that_wraps_the_source_type_is_looked_into() {
        let a = parse("@group(0) @binding(0) var<storage> s: array<vec2<f32>>;");
        let wrapped =
            parse("struct B { v: array<vec2<f32>> }\n@group(0) @binding(0) var<storage> s: B;");
        check_bindings(&a, &wrapped, "test", |rb| rb).unwrap();
        let wrong = parse(
            "struct E { @size(16) v: vec2<f32> }\nstruct B { v: array<E> }\n\
             @group(0) @binding(0) var<storage> s: B;",
        );
        let e = check_bindings(&a, &wrong, "test", |rb| rb).unwrap_err();
        assert_eq!(e.place, "@group(0) @binding(0)", "{e}");
        assert_eq!(e.expected, "an array stride of 8 bytes", "{e}");
        assert_eq!(e.found, "an array stride of 16 bytes", "{e}");
        // The same element shape at another stride.
        let strided =
            parse("struct B { v: array<vec2<f32>, 4> }\n@group(0) @binding(0) var<storage> s: B;");
        let fixed = parse("@group(0) @binding(0) var<storage> s: array<vec2<f32>, 4>;");
        check_bindings(&fixed, &strided, "test", |rb| rb).unwrap();
    }
}
