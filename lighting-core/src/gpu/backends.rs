//! The same shaders for other APIs (feature `backends`): GLSL for OpenGL
//! (the lecture's own audience), HLSL, MSL and SPIR-V, written by naga from
//! the validated WGSL at run time. GLSL is read back by naga's GLSL front
//! end and SPIR-V by its SPIR-V front end, and both are validated again; a
//! shader a back end cannot express is a [`BackendError`].
//!
//! ```
//! use lighting_core::{backends, light};
//! let k = light::kernels::spot_light_stable;
//! let glsl = backends::glsl(&k.shader(), k.entry, lighting_core::backends::Stage::Compute).unwrap();
//! assert!(glsl.contains("#version 450") && glsl.contains("void main()"));
//! let spirv = backends::spirv(&k.shader()).unwrap();
//! assert_eq!(spirv[0], 0x0723_0203); // the SPIR-V magic number
//! assert!(backends::hlsl(&k.shader()).unwrap().contains("[numthreads(64, 1, 1)]"));
//! assert!(backends::msl(&k.shader()).unwrap().contains("kernel void"));
//! ```

pub use naga::ShaderStage as Stage;

/// Why a shader could not be written for a back end, or read back.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BackendError {
    /// The WGSL itself does not parse or validate.
    Wgsl(String),
    /// The back end cannot express the shader.
    Write {
        backend: &'static str,
        message: String,
    },
    /// The back end's output did not read back or validate.
    ReadBack {
        backend: &'static str,
        message: String,
    },
    /// The output, read back, lays a buffer out differently from the WGSL
    /// (and so from the GPU twins that fill it).
    Layout(crate::layouts::LayoutError),
}

impl std::fmt::Display for BackendError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BackendError::Wgsl(m) => write!(f, "the WGSL does not validate: {m}"),
            BackendError::Write { backend, message } => {
                write!(f, "{backend} cannot express this shader: {message}")
            }
            BackendError::ReadBack { backend, message } => {
                write!(f, "the {backend} output does not read back: {message}")
            }
            BackendError::Layout(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for BackendError {}

fn validator() -> naga::valid::Validator {
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
}

/// Out-of-range indices clamped into range in the HLSL, MSL and SPIR-V
/// output, as wgpu does for the WGSL: WGSL defines such an access (an
/// in-range element or zero), where naga's translators leave it unchecked
/// by default, which is undefined behaviour there (the HLSL clamps arrays
/// in function memory; D3D bounds buffer accesses itself). naga 30's GLSL writer
/// applies these policies to image loads only: in the GLSL an index out of
/// range is unchecked (a GL context with robust buffer access bounds
/// buffer accesses; arrays in function memory stay unchecked).
fn bounds() -> naga::proc::BoundsCheckPolicies {
    use naga::proc::BoundsCheckPolicy::Restrict;
    naga::proc::BoundsCheckPolicies {
        index: Restrict,
        buffer: Restrict,
        image_load: Restrict,
        ..Default::default()
    }
}

fn module(wgsl: &str) -> Result<(naga::Module, naga::valid::ModuleInfo), BackendError> {
    let m = naga::front::wgsl::parse_str(wgsl)
        .map_err(|e| BackendError::Wgsl(e.emit_to_string(wgsl)))?;
    let info = validator()
        .validate(&m)
        .map_err(|e| BackendError::Wgsl(e.emit_to_string(wgsl)))?;
    Ok((m, info))
}

/// GLSL 4.50 (core) for one entry point, read back and validated. naga's
/// GLSL front end lacks some of what its writer emits (`gl_VertexID` for a
/// vertex shader's `vertex_index`): such a shader is
/// [`BackendError::ReadBack`], not returned unchecked.
pub fn glsl(wgsl: &str, entry: &str, stage: Stage) -> Result<String, BackendError> {
    use naga::back::glsl;
    let (m, info) = module(wgsl)?;
    // Explicit binding slots (group * 16 + binding), so the output states
    // its bindings as WGSL does. A binding the formula cannot give its own
    // slot (16 or more, or a slot past 255) is an error, never a slot that
    // another binding shares or a truncated one.
    let mut binding_map = glsl::BindingMap::default();
    for (_, g) in m.global_variables.iter() {
        if let Some(rb) = &g.binding {
            let slot = u64::from(rb.group) * 16 + u64::from(rb.binding);
            if rb.binding >= 16 || slot > u64::from(u8::MAX) {
                return Err(BackendError::Write {
                    backend: "GLSL",
                    message: format!(
                        "@group({}) @binding({}) has no GLSL slot of its own: slots are \
                         group * 16 + binding, for bindings below 16 and slots up to 255",
                        rb.group, rb.binding
                    ),
                });
            }
            binding_map.insert(*rb, slot as u8);
        }
    }
    let options = glsl::Options {
        version: glsl::Version::Desktop(450),
        binding_map,
        ..Default::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: stage,
        entry_point: entry.to_string(),
        multiview: None,
    };
    let write = |e: glsl::Error| BackendError::Write {
        backend: "GLSL",
        message: e.to_string(),
    };
    if let Some(index) = m
        .entry_points
        .iter()
        .position(|ep| ep.name == entry && ep.stage == stage)
    {
        let ep = info.get_entry_point(index);
        if let Some(e) = crate::layouts::std140_mismatch(&m, |g| !ep[g].is_empty()) {
            return Err(BackendError::Layout(e));
        }
    }
    let mut out = String::new();
    glsl::Writer::new(&mut out, &m, &info, &options, &pipeline, bounds())
        .map_err(write)?
        .write()
        .map_err(write)?;
    let back = naga::front::glsl::Frontend::default()
        .parse(&naga::front::glsl::Options::from(stage), &out)
        .map_err(|e| BackendError::ReadBack {
            backend: "GLSL",
            message: e.emit_to_string(&out),
        })?;
    validator()
        .validate(&back)
        .map_err(|e| BackendError::ReadBack {
            backend: "GLSL",
            message: e.to_string(),
        })?;
    // The buffers as GLSL lays them out (std140, std430), against the WGSL.
    crate::layouts::check_bindings(&m, &back, "GLSL", |rb| naga::ResourceBinding {
        group: 0,
        binding: rb.group * 16 + rb.binding,
    })
    .map_err(BackendError::Layout)?;
    Ok(out)
}

/// The entry point [`glsl_library`] adds to write a module's items.
const LIBRARY_ENTRY: &str = "lighting_glsl_library_entry";

/// GLSL 4.50 (core) of a module's items alone, for a GLSL engine to include:
/// its structs, its buffer blocks and every function, with no entry point,
/// `#version` or workgroup size of its own. Written, read back, validated
/// and layout-checked as [`glsl`] does it, through a compute entry point
/// that uses every buffer (so every function is written, and every block
/// is checked), which is then left out.
///
/// ```
/// use lighting_core::{backends, light};
/// let lib = backends::glsl_library(light::WGSL).unwrap();
/// assert!(lib.contains("float spot_fade(") && lib.contains("struct SpotLight"));
/// assert!(!lib.contains("void main") && !lib.contains("#version"));
/// ```
pub fn glsl_library(wgsl: &str) -> Result<String, BackendError> {
    let (m, _) = module(wgsl)?;
    if m.entry_points.iter().any(|e| e.name == LIBRARY_ENTRY) {
        return Err(BackendError::Write {
            backend: "GLSL",
            message: format!("the module already has an entry point named `{LIBRARY_ENTRY}`"),
        });
    }
    // naga writes the functions whose use of the buffers the entry point's
    // covers: it calls each function, with zero values (every parameter of
    // a model function is constructible), and takes each buffer's length.
    let mut uses = String::new();
    for (_, g) in m.global_variables.iter() {
        let (Some(name), Some(_)) = (&g.name, &g.binding) else {
            continue;
        };
        if let naga::TypeInner::Array {
            size: naga::ArraySize::Dynamic,
            ..
        } = m.types[g.ty].inner
        {
            uses.push_str(&format!(
                "    let _u{} = arrayLength(&{name});\n",
                uses.len()
            ));
        }
    }
    for (_, f) in m.functions.iter() {
        let Some(name) = &f.name else { continue };
        let args: Option<Vec<String>> = f
            .arguments
            .iter()
            .map(|a| wgsl_type(&m, a.ty).map(|t| format!("{t}()")))
            .collect();
        let Some(args) = args else {
            return Err(BackendError::Write {
                backend: "GLSL",
                message: format!("`{name}` takes a parameter no zero value can be written for"),
            });
        };
        let call = format!("{name}({})", args.join(", "));
        if f.result.is_some() {
            uses.push_str(&format!("    let _u{} = {call};\n", uses.len()));
        } else {
            uses.push_str(&format!("    {call};\n"));
        }
    }
    let shader =
        format!("{wgsl}\n@compute @workgroup_size(1)\nfn {LIBRARY_ENTRY}() {{\n{uses}}}\n");
    let full = glsl(&shader, LIBRARY_ENTRY, Stage::Compute)?;
    // What is the entry point's own: the version, extensions, the
    // workgroup size and `main`.
    let mut out = String::new();
    let mut lines = full.lines().peekable();
    while let Some(line) = lines.next() {
        let t = line.trim_start();
        if t.starts_with("#version")
            || t.starts_with("#extension")
            || t.starts_with("layout(local_size")
        {
            continue;
        }
        if t.starts_with("void main(") {
            let mut depth = line.matches('{').count() as i64 - line.matches('}').count() as i64;
            for l in lines.by_ref() {
                depth += l.matches('{').count() as i64 - l.matches('}').count() as i64;
                if depth <= 0 {
                    break;
                }
            }
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    Ok(out.trim().to_string() + "\n")
}

/// A type's WGSL name, where it has a zero-value constructor.
fn wgsl_type(m: &naga::Module, ty: naga::Handle<naga::Type>) -> Option<String> {
    use naga::{ScalarKind, TypeInner};
    let scalar = |s: naga::Scalar| match (s.kind, s.width) {
        (ScalarKind::Float, 4) => Some("f32"),
        (ScalarKind::Sint, 4) => Some("i32"),
        (ScalarKind::Uint, 4) => Some("u32"),
        (ScalarKind::Bool, _) => Some("bool"),
        _ => None,
    };
    let t = &m.types[ty];
    match &t.inner {
        TypeInner::Scalar(s) => scalar(*s).map(str::to_string),
        TypeInner::Vector { size, scalar: s } => {
            Some(format!("vec{}<{}>", *size as u8, scalar(*s)?))
        }
        TypeInner::Matrix {
            columns,
            rows,
            scalar: s,
        } => Some(format!(
            "mat{}x{}<{}>",
            *columns as u8,
            *rows as u8,
            scalar(*s)?
        )),
        TypeInner::Struct { .. } => t.name.clone(),
        TypeInner::Array {
            base,
            size: naga::ArraySize::Constant(len),
            ..
        } => Some(format!("array<{}, {len}>", wgsl_type(m, *base)?)),
        _ => None,
    }
}

/// HLSL (shader model 5.1), every entry point. A binding's register
/// space is its group: a group past 254 (no space of its own: naga writes
/// sampler index buffers in space 255) is an error, never a space another
/// group shares.
pub fn hlsl(wgsl: &str) -> Result<String, BackendError> {
    use naga::back::hlsl;
    let (m, info) = module(wgsl)?;
    if let Some(rb) = m
        .global_variables
        .iter()
        .filter_map(|(_, g)| g.binding)
        .find(|rb| rb.group >= u32::from(u8::MAX))
    {
        return Err(BackendError::Write {
            backend: "HLSL",
            message: format!(
                "@group({}) @binding({}) has no HLSL register space of its own: spaces are \
                 groups 0 to 254 (naga keeps space 255 for its sampler index buffers)",
                rb.group, rb.binding
            ),
        });
    }
    let options = hlsl::Options {
        shader_model: hlsl::ShaderModel::V5_1,
        ..Default::default()
    };
    let pipeline = hlsl::PipelineOptions::default();
    let mut out = String::new();
    hlsl::Writer::new(&mut out, &options, &pipeline)
        .write(&m, &info, None)
        .map_err(|e| BackendError::Write {
            backend: "HLSL",
            message: e.to_string(),
        })?;
    // Constant buffers as HLSL packs the structs naga wrote, against the
    // WGSL (storage buffers are byte-addressed at the WGSL's offsets).
    let mut cbuffers = super::text_layouts::hlsl_cbuffers(&out);
    crate::layouts::check_leaf_bindings(&m, "HLSL", |rb, g| {
        (g.space == naga::AddressSpace::Uniform)
            .then(|| cbuffers.remove(&(rb.group, rb.binding)))
            .flatten()
    })
    .map_err(BackendError::Layout)?;
    Ok(out)
}

/// Metal's argument table sizes: buffers, textures and samplers.
const MSL_SLOTS: (u32, u32, u32) = (31, 128, 16);

/// MSL (Metal 2.0), every entry point, with explicit argument slots:
/// buffers, textures and samplers each numbered from 0 in `(group,
/// binding)` order, the same in every entry point, and the buffer of
/// runtime-sized arrays' lengths after the buffers (naga's default gives
/// every resource the placeholder `[[user(fake0)]]`, which states no
/// binding). More resources than Metal's tables hold are an error.
///
/// ```
/// let wgsl = "@group(0) @binding(0) var<storage, read> a: array<f32>;\n\
///     @group(1) @binding(3) var<storage, read_write> b: array<f32>;\n\
///     @compute @workgroup_size(1) fn main() { b[0] = a[arrayLength(&a) - 1u]; }";
/// let out = lighting_core::backends::msl(wgsl).unwrap();
/// assert!(out.contains("[[buffer(0)]]") && out.contains("[[buffer(1)]]"), "{out}");
/// assert!(!out.contains("fake"), "{out}");
/// ```
pub fn msl(wgsl: &str) -> Result<String, BackendError> {
    use naga::back::msl;
    let (m, info) = module(wgsl)?;
    let mut bound: Vec<(naga::ResourceBinding, naga::Handle<naga::Type>)> = m
        .global_variables
        .iter()
        .filter_map(|(_, g)| g.binding.map(|b| (b, g.ty)))
        .collect();
    bound.sort_by_key(|(b, _)| (b.group, b.binding));
    let (mut buffers, mut textures, mut samplers) = (0u32, 0u32, 0u32);
    let mut resources = msl::BindingMap::new();
    let full = |what: &str, max: u32| BackendError::Write {
        backend: "MSL",
        message: format!("more {what} than Metal's {max} argument slots"),
    };
    for (rb, ty) in bound {
        let mut target = msl::BindTarget::default();
        match m.types[ty].inner {
            naga::TypeInner::Image { .. } => {
                if textures >= MSL_SLOTS.1 {
                    return Err(full("textures", MSL_SLOTS.1));
                }
                target.texture = Some(textures as u8);
                textures += 1;
            }
            naga::TypeInner::Sampler { .. } => {
                if samplers >= MSL_SLOTS.2 {
                    return Err(full("samplers", MSL_SLOTS.2));
                }
                target.sampler = Some(msl::BindSamplerTarget::Resource(samplers as u8));
                samplers += 1;
            }
            _ => {
                if buffers >= MSL_SLOTS.0 {
                    return Err(full("buffers", MSL_SLOTS.0));
                }
                target.buffer = Some(buffers as u8);
                buffers += 1;
            }
        }
        resources.insert(rb, target);
    }
    let sizes_buffer = (buffers < MSL_SLOTS.0).then_some(buffers as u8);
    let per_entry_point_map = m
        .entry_points
        .iter()
        .map(|ep| {
            (
                ep.name.clone(),
                msl::EntryPointResources {
                    resources: resources.clone(),
                    immediates_buffer: None,
                    sizes_buffer,
                },
            )
        })
        .collect();
    let options = msl::Options {
        lang_version: (2, 0),
        per_entry_point_map,
        fake_missing_bindings: false,
        bounds_check_policies: bounds(),
        ..Default::default()
    };
    let (out, translated) =
        msl::write_string(&m, &info, &options, &msl::PipelineOptions::default()).map_err(|e| {
            BackendError::Write {
                backend: "MSL",
                message: e.to_string(),
            }
        })?;
    // naga leaves out an entry point it cannot write (one that reads a
    // runtime-sized array with no slot left for the lengths' buffer), and
    // says so only here: an error, never a shader without it.
    for (ep, name) in m.entry_points.iter().zip(&translated.entry_point_names) {
        if let Err(e) = name {
            return Err(BackendError::Write {
                backend: "MSL",
                message: format!("entry point `{}`: {e}", ep.name),
            });
        }
    }
    // The buffers as Metal lays out the structs naga wrote, against the WGSL.
    let mut buffers = super::text_layouts::msl_buffers(&out);
    crate::layouts::check_leaf_bindings(&m, "MSL", |rb, _| {
        let slot = resources.get(&rb)?.buffer?;
        buffers.remove(&u32::from(slot))
    })
    .map_err(BackendError::Layout)?;
    Ok(out)
}

/// SPIR-V words, read back by naga's SPIR-V front end and validated. A
/// module without entry points (a bare light model) becomes a SPIR-V
/// linkage module, which naga's front end cannot read back: that is
/// [`BackendError::ReadBack`]; give it a shader with entry points.
pub fn spirv(wgsl: &str) -> Result<Vec<u32>, BackendError> {
    use naga::back::spv;
    let (m, info) = module(wgsl)?;
    let options = spv::Options {
        bounds_check_policies: bounds(),
        ..Default::default()
    };
    let words = spv::write_vec(&m, &info, &options, None).map_err(|e| BackendError::Write {
        backend: "SPIR-V",
        message: e.to_string(),
    })?;
    let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    let back = naga::front::spv::parse_u8_slice(&bytes, &Default::default()).map_err(|e| {
        BackendError::ReadBack {
            backend: "SPIR-V",
            message: e.to_string(),
        }
    })?;
    validator()
        .validate(&back)
        .map_err(|e| BackendError::ReadBack {
            backend: "SPIR-V",
            message: e.to_string(),
        })?;
    crate::layouts::check_bindings(&m, &back, "SPIR-V", |rb| rb).map_err(BackendError::Layout)?;
    Ok(words)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layouts::{shape_shaders, shapes};

    #[test]
    fn the_light_model_and_a_scene_shader_in_every_back_end() {
        let wgsl = crate::light::WGSL;
        assert!(!hlsl(wgsl).unwrap().is_empty());
        assert!(!msl(wgsl).unwrap().is_empty());
        // Without an entry point naga writes a SPIR-V linkage module, which
        // its own SPIR-V front end does not read: a typed error, not a panic.
        assert!(matches!(spirv(wgsl), Err(BackendError::ReadBack { .. })));
        assert_eq!(
            spirv(&crate::light::kernels::spot_light.shader()).unwrap()[0],
            0x0723_0203
        );
        let s = crate::scene::presets::default_scene();
        let shader = crate::scene::Shading::of_scene(&s).unwrap().wgsl;
        let g = glsl(&shader, "entry_fs", Stage::Fragment).unwrap_or_else(|e| panic!("{e}"));
        assert!(g.contains("void main()"));
        // naga's GLSL front end does not know desktop GL's `gl_VertexID`,
        // which its GLSL writer emits for `vertex_index`: not read back.
        match glsl(&shader, "entry_vs", Stage::Vertex) {
            Err(BackendError::ReadBack { message, .. }) => assert!(message.contains("gl_VertexID")),
            other => panic!("{other:?}"),
        }
        assert!(spirv(&shader).is_ok());
        assert!(hlsl(&shader).unwrap().contains("entry_fs"));
        let k = crate::light::kernels::point_light_stable;
        assert!(glsl(&k.shader(), k.entry, Stage::Compute).is_ok());
        // A shader that does not validate is a typed error, not a panic.
        assert!(matches!(spirv("fn f( {"), Err(BackendError::Wgsl(_))));
    }

    #[crate::light_model]
    mod lamps {
        use crate::glam::Vec3;
        pub fn glow(lamps: &[Vec3], p: Vec3) -> f32 {
            let mut s = 0.0;
            for &q in lamps {
                s += 1.0 / (1.0 + (q - p).length_squared());
            }
            s
        }
    }

    /// A compute shader that copies `name` from a uniform array to a
    /// storage array and back: both layouts, every member used.
    fn buffers_of(name: &str) -> String {
        format!(
            "{}\n{}",
            crate::select(shapes::ITEMS, &[name]).unwrap(),
            shape_shaders::copy_shader(name)
        )
    }

    #[test]
    fn every_struct_shape_keeps_its_layout_in_glsl_and_spirv() {
        for name in shape_shaders::STD140_SAFE {
            let w = buffers_of(name);
            // Each read back and compared with the WGSL, binding by binding.
            glsl(&w, "main", Stage::Compute).unwrap_or_else(|e| panic!("{name}: {e}\n{w}"));
            spirv(&w).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        // MSL and HLSL are laid out from their own declarations (Metal's C
        // rules, HLSL's constant-buffer packing), every shape, Mat2 too.
        for name in shape_shaders::STD140_SAFE.iter().chain(&["Matrices"]) {
            let w = buffers_of(name);
            hlsl(&w).unwrap_or_else(|e| panic!("{name}: {e}"));
            msl(&w).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        // A `Mat2` (columns 8 bytes apart in WGSL) in a uniform block:
        // GLSL's std140 puts its columns 16 apart. Never silently.
        match glsl(&buffers_of("Matrices"), "main", Stage::Compute) {
            Err(BackendError::Layout(e)) => {
                assert!(e.place.contains("rotation"), "{e}");
            }
            other => panic!("{other:?}"),
        }
        spirv(&buffers_of("Matrices")).unwrap();
    }

    /// A bare model (no entry point) through HLSL and MSL: libraries of
    /// its structs and every function, their layouts checked as for any
    /// shader.
    #[test]
    fn hlsl_and_msl_of_a_model_without_entry_points_are_libraries() {
        for (name, text) in [
            ("HLSL", hlsl(crate::light::WGSL).unwrap()),
            ("MSL", msl(crate::light::WGSL).unwrap()),
        ] {
            for want in ["spot_fade(", "microfacet_specular(", "struct SpotLight"] {
                assert!(text.contains(want), "{name}: {want}");
            }
        }
    }

    #[test]
    fn a_glsl_library_keeps_every_function_and_checks_every_block() {
        // A model with a storage slice, a uniform and a plain function.
        let w = "struct Lamp { power: f32, range: f32, _pad_a: u32, _pad_b: u32 }\n\
                 @group(1) @binding(0) var<storage, read> lamps: array<Lamp>;\n\
                 @group(0) @binding(2) var<uniform> gain: vec4<f32>;\n\
                 fn twice(x: f32) -> f32 { return 2.0f * x; }\n\
                 fn total() -> f32 { var s = 0.0f; for (var i = 0u; i < arrayLength(&lamps); i++) { s += lamps[i].power; } return s * gain.x; }\n";
        let lib = glsl_library(w).unwrap();
        for want in [
            "float twice(",
            "float total(",
            "struct Lamp",
            "buffer",
            "uniform",
        ] {
            assert!(lib.contains(want), "{want}: {lib}");
        }
        assert!(
            !lib.contains("void main") && !lib.contains("local_size"),
            "{lib}"
        );
        // The same blocks with a stride GLSL would change: refused.
        let aligned = "struct Lamp { @align(16) power: f32, range: f32 }\n\
                       @group(0) @binding(0) var<storage, read> lamps: array<Lamp>;\n\
                       fn first() -> f32 { return lamps[0].power; }\n";
        assert!(matches!(
            glsl_library(aligned),
            Err(BackendError::Layout(_))
        ));
        // Bad WGSL is its own error.
        assert!(matches!(
            glsl_library("fn f( {"),
            Err(BackendError::Wgsl(_))
        ));
    }

    #[test]
    fn a_layout_that_needs_attributes_is_refused_where_glsl_drops_them() {
        // Hand-written WGSL whose stride comes from `@align`: GLSL's std430
        // lays `array<Lamp>` out 8 bytes apart, the WGSL 16.
        let w = "struct Lamp { @align(16) power: f32, range: f32 }\n\
                 @group(0) @binding(0) var<storage, read_write> lamps: array<Lamp>;\n\
                 @compute @workgroup_size(1) fn main() { lamps[0] = lamps[1]; }\n";
        match glsl(w, "main", Stage::Compute) {
            Err(BackendError::Layout(e)) => {
                assert_eq!(e.output, "GLSL");
                assert!(e.place.starts_with("@group(0) @binding(0)"), "{e}");
                assert!(e.expected.contains("16") && e.found.contains('8'), "{e}");
            }
            other => panic!("{other:?}"),
        }
        // SPIR-V states every offset and stride: it keeps them.
        spirv(w).unwrap();
        // The model's own struct of the same fields states its padding.
        let own = buffers_of("Scalars");
        assert!(own.contains("_pad_a: u32"), "{own}");
        glsl(&own, "main", Stage::Compute).unwrap();
    }

    #[test]
    fn slices_are_storage_buffers_in_every_back_end() {
        let k = lamps::kernels::glow.info;
        let shader = k.shader();
        let g = glsl(&shader, k.entry, Stage::Compute).unwrap_or_else(|e| panic!("{e}"));
        // A shader storage block with a runtime-sized array, read back.
        assert!(g.contains("buffer") && g.contains(".length()"), "{g}");
        assert!(hlsl(&shader).unwrap().contains("ByteAddressBuffer"));
        // Every buffer in a slot of its own, the slice's length in the
        // sizes buffer after them; no placeholder binding.
        let m = msl(&shader).unwrap();
        assert!(m.contains("kernel void"), "{m}");
        assert!(!m.contains("fake"), "{m}");
        let slots: Vec<&str> = m.matches("[[buffer(").collect();
        assert!(slots.len() >= 4, "{m}");
        for n in 0..4 {
            assert!(m.contains(&format!("[[buffer({n})]]")), "{m}");
        }
        assert_eq!(spirv(&shader).unwrap()[0], 0x0723_0203);
    }

    #[test]
    fn indices_are_clamped_into_range_in_every_back_end() {
        let wgsl = "@group(0) @binding(0) var<storage, read_write> out: array<f32, 4>;\n\
            @group(0) @binding(1) var<uniform> at: vec4<u32>;\n\
            @compute @workgroup_size(1) fn main() {\n\
                var a = array<f32, 4>(1.0, 2.0, 3.0, 4.0);\n\
                out[at.y] = a[at.x];\n}";
        // Each index of the WGSL, clamped to 3 (`min(.., 3u)`), but in
        // GLSL, whose writer clamps image loads only (see `bounds`).
        let g = glsl(wgsl, "main", Stage::Compute).unwrap();
        assert!(g.contains("a[_e13]"), "{g}");
        // HLSL: the array in function memory (D3D bounds buffer accesses).
        let h = hlsl(wgsl).unwrap();
        assert!(h.contains("a[min(uint(_e13), 3u)]"), "{h}");
        let m = msl(wgsl).unwrap();
        assert!(m.matches("min(").count() >= 2, "{m}");
        let words = spirv(wgsl).unwrap();
        // GLSL.std.450 UMin is instruction 38 of the extended set.
        let umin = words
            .windows(5)
            .filter(|w| w[0] >> 16 >= 6 && w[0] & 0xffff == 12 && w[4] == 38)
            .count();
        assert!(umin >= 2, "{umin} UMin in the SPIR-V");
    }

    #[test]
    fn a_group_without_an_hlsl_space_or_past_metals_slots_is_an_error() {
        let shader = |group: u32| {
            format!(
                "@group(0) @binding(0) var<storage, read_write> a: array<u32>;\n\
                 @group({group}) @binding(0) var<storage, read_write> b: array<u32>;\n\
                 @compute @workgroup_size(1) fn main() {{ a[0] = b[0]; }}"
            )
        };
        // Group 256 would be space 0, group 0's.
        match hlsl(&shader(256)) {
            Err(BackendError::Write { message, .. }) => {
                assert!(message.contains("@group(256)"), "{message}")
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            hlsl(&shader(255)),
            Err(BackendError::Write { .. })
        ));
        assert!(hlsl(&shader(254)).unwrap().contains("space254"));
        // `n` one-word buffers, each written by `main`, and `tail`: the
        // declarations, and the statements to end `main` with.
        let buffers = |n: u32, tail: (&str, &str)| {
            let (mut decls, mut body) = (String::new(), String::new());
            for i in 0..n {
                decls.push_str(&format!(
                    "@group(0) @binding({i}) var<storage, read_write> b{i}: array<u32, 1>;\n"
                ));
                body.push_str(&format!("b{i}[0] = 1u; "));
            }
            format!(
                "{decls}{}\n@compute @workgroup_size(1) fn main() {{ {body} {} }}",
                tail.0, tail.1
            )
        };
        // 32 buffers: one more than Metal's table.
        assert!(matches!(
            msl(&buffers(32, ("", ""))),
            Err(BackendError::Write { .. })
        ));
        // 31 buffers, one of them runtime-sized: no slot for the lengths'
        // buffer, so the entry point cannot be written: an error, not a
        // shader without it.
        let full = buffers(
            30,
            (
                "@group(0) @binding(30) var<storage, read_write> r: array<u32>;",
                "r[0] = arrayLength(&r);",
            ),
        );
        match msl(&full) {
            Err(BackendError::Write { message, .. }) => {
                assert!(message.contains("main"), "{message}")
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_binding_without_a_glsl_slot_of_its_own_is_an_error() {
        let shader = |group: u32, binding: u32| {
            format!(
                "@group(0) @binding(0) var<storage, read_write> a: array<u32>;\n\
                 @group({group}) @binding({binding}) var<storage, read_write> b: array<u32>;\n\
                 @compute @workgroup_size(1) fn main() {{ a[0] = b[0]; }}"
            )
        };
        // Binding 16 of group 0 would take slot 16, group 1's binding 0.
        for (group, binding) in [(0, 16), (16, 0), (3, 40)] {
            match glsl(&shader(group, binding), "main", Stage::Compute) {
                Err(BackendError::Write { message, .. }) => {
                    assert!(
                        message.contains(&format!("@binding({binding})")),
                        "{message}"
                    )
                }
                other => panic!("({group}, {binding}): {other:?}"),
            }
        }
        let ok = glsl(&shader(1, 15), "main", Stage::Compute).unwrap();
        assert!(ok.contains("binding = 31"), "{ok}");
    }
}
