//! A light model as a composable module for naga_oil's `Composer` (the
//! shader composer Bevy uses), so a shader can `#import` its items:
//!
//! ```
//! use lighting_core::{light, naga_oil::descriptor};
//! use naga_oil::compose::{Composer, NagaModuleDescriptor};
//! let mut composer = Composer::default();
//! composer.add_composable_module(descriptor(light::ITEMS, "lighting::light")).unwrap();
//! let shader = "
//! #import lighting::light::{spot_fade_stable, attenuation_horner, stable_direction, SpotLight}
//! @group(0) @binding(0) var<uniform> spot: SpotLight;
//! @fragment
//! fn main(@location(0) p: vec3<f32>) -> @location(0) vec4<f32> {
//!     let ray = stable_direction(p, spot.point.position);
//!     let d = distance(spot.point.position, p);
//!     let a = attenuation_horner(d, spot.point.constant, spot.point.linear, spot.point.quadratic);
//!     let f = spot_fade_stable(ray, spot.direction, spot.fade_scale);
//!     return vec4<f32>(spot.point.colour * (a * f), 1.0);
//! }";
//! let module = composer
//!     .make_naga_module(NagaModuleDescriptor { source: shader, file_path: "shade.wgsl", ..Default::default() })
//!     .unwrap();
//! assert!(module.functions.iter().any(|(_, f)| f.name.as_deref().is_some_and(|n| n.contains("spot_fade_stable"))));
//! ```
//!
//! A model's slice parameters are its storage bindings (see
//! [`crate::slices`]); they come with the module, at their group and
//! binding, and a shader that imports a function reading one reads the
//! same buffer:
//!
//! ```
//! use lighting_core::{light_model, naga_oil::descriptor};
//! use naga_oil::compose::{Composer, NagaModuleDescriptor};
//! #[light_model]
//! mod lamps {
//!     use lighting_core::glam::Vec3;
//!     pub fn glow(lamps: &[Vec3], p: Vec3) -> f32 {
//!         let mut s = 0.0;
//!         for i in 0..lamps.len() {
//!             s += 1.0 / (1.0 + (lamps[i] - p).length_squared());
//!         }
//!         s
//!     }
//! }
//! let mut composer = Composer::default();
//! composer.add_composable_module(descriptor(lamps::ITEMS, "lighting::lamps")).unwrap();
//! let shader = "
//! #import lighting::lamps::glow
//! @fragment
//! fn main(@location(0) p: vec3<f32>) -> @location(0) vec4<f32> {
//!     return vec4<f32>(vec3<f32>(glow(p)), 1.0);
//! }";
//! let module = composer
//!     .make_naga_module(NagaModuleDescriptor { source: shader, file_path: "glow.wgsl", ..Default::default() })
//!     .unwrap();
//! let binding = module.global_variables.iter().find_map(|(_, g)| g.binding.clone()).unwrap();
//! assert_eq!((binding.group, binding.binding), (1, 0));
//! ```
//!
//! The model's structs keep their layout through naga_oil: their WGSL
//! states it with explicit padding members, not `@align`/`@size` (which
//! naga_oil's writer drops), so an imported `array<Material>` has the
//! stride of `Material`'s GPU twin and a struct passes as a value.
//! [`check_layouts`] checks a composed module for it:
//!
//! ```
//! use lighting_core::{light, naga_oil::{check_layouts, descriptor}};
//! use naga_oil::compose::{Composer, NagaModuleDescriptor};
//! let mut composer = Composer::default();
//! composer.add_composable_module(descriptor(light::ITEMS, "lighting::light")).unwrap();
//! let shader = "
//! #import lighting::light::{Material, phong}
//! @group(0) @binding(0) var<storage, read> materials: array<Material>;
//! @fragment
//! fn main(@location(0) n: vec3<f32>) -> @location(0) vec4<f32> {
//!     // A struct from the buffer, passed by value to the model's function.
//!     return vec4<f32>(phong(n, 0.1, 0.9, n, materials[1], n, n), 1.0);
//! }";
//! let module = composer
//!     .make_naga_module(NagaModuleDescriptor { source: shader, file_path: "m.wgsl", ..Default::default() })
//!     .unwrap();
//! check_layouts(&module, light::ITEMS, "lighting::light").unwrap();
//! ```

use std::collections::HashMap;
use std::sync::{LazyLock, Mutex};

pub use naga_oil as upstream;
use naga_oil::compose::{ComposableModuleDescriptor, ShaderLanguage};

use crate::Item;

/// Texts made for `'static` descriptors: a table's source once per first
/// binding that changes it (a table without slices has one text, whatever
/// `first` is), however often and under however many names it is asked
/// for, and a file path once per module name. What they hold grows only
/// with the distinct texts and names a program uses; finding one is a hash
/// lookup.
static SOURCES: LazyLock<Mutex<HashMap<SourceKey, &'static str>>> = LazyLock::new(Mutex::default);
/// A table (its address and length) and the first binding of its slices
/// (0 for a table without slices).
type SourceKey = (usize, usize, u32);
static PATHS: LazyLock<Mutex<HashMap<String, &'static str>>> = LazyLock::new(Mutex::default);

/// The model's items (all of them, in table order) as a naga_oil module
/// named `name`, whose items a shader imports with `#import name::{..}`.
/// Its slices' storage bindings keep their numbers (`@group(1)
/// @binding(k)`, k from 0); [`descriptor_with_first_binding`] moves them.
pub fn descriptor(items: &'static [Item], name: &str) -> ComposableModuleDescriptor<'static> {
    descriptor_with_first_binding(items, name, 0)
}

/// [`descriptor`] with the model's slice binding `k` at `first + k`: two
/// models with slices imported into one shader need bindings of their own
/// (naga rejects two globals at one binding in an entry point), and the app
/// binds its buffers at the numbers it chose.
///
/// ```
/// use lighting_core::{light_model, naga_oil::{descriptor, descriptor_with_first_binding}};
/// use naga_oil::compose::{Composer, NagaModuleDescriptor};
/// #[light_model]
/// mod lamps {
///     pub fn glow(gains: &[f32], x: f32) -> f32 {
///         let mut s = 0.0;
///         for &g in gains {
///             s += g * x;
///         }
///         s
///     }
/// }
/// #[light_model]
/// mod tints {
///     pub fn tint(weights: &[f32], x: f32) -> f32 {
///         let mut s = 0.0;
///         for &w in weights {
///             s += w + x;
///         }
///         s
///     }
/// }
/// // A table's text is made once, whatever name it is imported under.
/// let (a, b) = (descriptor(lamps::ITEMS, "one"), descriptor(lamps::ITEMS, "two"));
/// assert!(std::ptr::eq(a.source, b.source));
/// assert_eq!((a.file_path, b.file_path), ("one.wgsl", "two.wgsl"));
/// let mut composer = Composer::default();
/// composer.add_composable_module(descriptor(lamps::ITEMS, "lighting::lamps")).unwrap();
/// // Both models' slice is binding 0 of group 1: the second moves to 1.
/// let moved = descriptor_with_first_binding(tints::ITEMS, "lighting::tints", 1);
/// assert!(moved.source.contains("@group(1) @binding(1) var<storage, read> weights"));
/// composer.add_composable_module(moved).unwrap();
/// let shader = "
/// #import lighting::lamps::glow
/// #import lighting::tints::tint
/// @fragment
/// fn main(@location(0) p: vec3<f32>) -> @location(0) vec4<f32> {
///     return vec4<f32>(vec3<f32>(glow(p.x) + tint(p.y)), 1.0);
/// }";
/// let module = composer
///     .make_naga_module(NagaModuleDescriptor { source: shader, file_path: "two.wgsl", ..Default::default() })
///     .unwrap();
/// let mut bindings: Vec<(u32, u32)> = module
///     .global_variables
///     .iter()
///     .filter_map(|(_, g)| g.binding.clone().map(|b| (b.group, b.binding)))
///     .collect();
/// bindings.sort();
/// assert_eq!(bindings, [(1, 0), (1, 1)]);
/// naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::empty())
///     .validate(&module)
///     .unwrap();
/// ```
pub fn descriptor_with_first_binding(
    items: &'static [Item],
    name: &str,
    first: u32,
) -> ComposableModuleDescriptor<'static> {
    // Only slices' bindings move: without any, every `first` is one text.
    let first = if items.iter().any(|i| i.kind == crate::ItemKind::Binding) {
        first
    } else {
        0
    };
    let key = (items.as_ptr() as usize, items.len(), first);
    let source = {
        let mut sources = SOURCES.lock().unwrap_or_else(|p| p.into_inner());
        match sources.get(&key) {
            Some(s) => *s,
            None => {
                let text: String = items
                    .iter()
                    .map(|i| match crate::compose::binding_number(i.wgsl) {
                        Some(k) if i.kind == crate::ItemKind::Binding && first > 0 => {
                            crate::compose::with_binding_number(i.wgsl, k, k.saturating_add(first))
                        }
                        _ => i.wgsl.to_string(),
                    })
                    .collect::<Vec<_>>()
                    .join("\n");
                let source: &'static str = Box::leak(text.into_boxed_str());
                sources.insert(key, source);
                source
            }
        }
    };
    let path = {
        let mut paths = PATHS.lock().unwrap_or_else(|p| p.into_inner());
        match paths.get(name) {
            Some(p) => *p,
            None => {
                let path: &'static str = Box::leak(format!("{name}.wgsl").into_boxed_str());
                paths.insert(name.to_string(), path);
                path
            }
        }
    };
    ComposableModuleDescriptor {
        source,
        file_path: path,
        language: ShaderLanguage::Wgsl,
        as_name: Some(name.to_string()),
        ..Default::default()
    }
}

/// Checks every struct of the model `items`, imported as the naga_oil
/// module `name` (the name given to [`descriptor`]), in a module naga_oil
/// composed: each under naga_oil's mangled name for that module (another
/// model's struct of the same name is another module's), against the
/// model's own declaration, and every array of one for the GPU twin's
/// stride (see [`crate::layouts::check_items`]).
pub fn check_layouts(
    module: &naga::Module,
    items: &[Item],
    name: &str,
) -> Result<(), crate::layouts::LayoutError> {
    crate::layouts::check_items_named(module, items, "naga_oil", &|wgsl_name| {
        naga_oil::compose::Composer::decorated_name(Some(name), wgsl_name)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layouts::{shape_shaders, shapes};
    use naga_oil::compose::{Composer, NagaModuleDescriptor};

    fn compose(source: &str) -> naga::Module {
        let mut composer = Composer::default();
        composer
            .add_composable_module(descriptor(shapes::ITEMS, "lighting::shapes"))
            .unwrap();
        composer
            .make_naga_module(NagaModuleDescriptor {
                source,
                file_path: "shapes.wgsl",
                ..Default::default()
            })
            .unwrap_or_else(|e| panic!("{e:?}\n{source}"))
    }

    #[test]
    fn every_struct_shape_keeps_its_layout_through_an_import() {
        for name in shape_shaders::STD140_SAFE.iter().chain(&["Matrices"]) {
            let source = format!(
                "#import lighting::shapes::{name}\n{}",
                shape_shaders::copy_shader(name)
            );
            let module = compose(&source);
            // The check finds the struct under naga_oil's name for it.
            let mangled =
                naga_oil::compose::Composer::decorated_name(Some("lighting::shapes"), name);
            assert!(
                module
                    .types
                    .iter()
                    .any(|(_, t)| t.name.as_deref() == Some(&*mangled)),
                "{name}: no {mangled}"
            );
            check_layouts(&module, shapes::ITEMS, "lighting::shapes")
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            // The composed shader written back as WGSL, as Bevy hands it on:
            // a text for the corpus (Tint checks it in CI).
            let info = naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::empty(),
            )
            .validate(&module)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
            let text = naga::back::wgsl::write_string(
                &module,
                &info,
                naga::back::wgsl::WriterFlags::empty(),
            )
            .unwrap();
            crate::corpus::record("naga_oil", &text);
            // And binding by binding, against the model's own declaration.
            let own = naga::front::wgsl::parse_str(&format!(
                "{}\n{}",
                crate::select(shapes::ITEMS, &[name]).unwrap(),
                shape_shaders::copy_shader(name)
            ))
            .unwrap();
            crate::layouts::check_bindings(&own, &module, "naga_oil", |rb| rb)
                .unwrap_or_else(|e| panic!("{name}: {e}"));
        }
    }

    #[test]
    fn a_layout_stated_with_attributes_is_found_changed_by_naga_oil() {
        // naga_oil writes an imported module's header back without
        // `@align`/`@size`: a hand-written struct that needs them comes out
        // with another stride, and the check says so.
        let lamp = "struct Lamp { @align(16) power: f32, range: f32 }\n";
        let mut composer = Composer::default();
        composer
            .add_composable_module(ComposableModuleDescriptor {
                source: lamp,
                file_path: "lamp.wgsl",
                as_name: Some("lamps".to_string()),
                ..Default::default()
            })
            .unwrap();
        let user = "@group(0) @binding(0) var<storage, read_write> ls: array<Lamp>;\n\
                    @compute @workgroup_size(1) fn main() { ls[0] = ls[1]; }\n";
        let module = composer
            .make_naga_module(NagaModuleDescriptor {
                source: &format!("#import lamps::Lamp\n{user}"),
                file_path: "user.wgsl",
                ..Default::default()
            })
            .unwrap();
        let own = naga::front::wgsl::parse_str(&format!("{lamp}{user}")).unwrap();
        let e = crate::layouts::check_bindings(&own, &module, "naga_oil", |rb| rb).unwrap_err();
        assert!(e.expected.contains("16") && e.found.contains('8'), "{e}");
    }

    /// A user's field named like the padding: the padding takes other names.
    #[crate::light_model]
    mod user_pads {
        use crate::glam::Vec3;
        #[derive(Clone, Copy, Debug)]
        pub struct P {
            pub _pad_a: f32,
            pub v: Vec3,
            pub w: f32,
        }
        pub fn f(p: P) -> f32 {
            p._pad_a + p.v.x + p.w
        }
    }

    #[test]
    fn padding_never_takes_a_users_field_name_through_an_import() {
        assert_eq!(
            user_pads::f(user_pads::P {
                _pad_a: 1.0,
                v: crate::glam::Vec3::X,
                w: 1.0
            }),
            3.0
        );
        let mut composer = Composer::default();
        composer
            .add_composable_module(descriptor(user_pads::ITEMS, "user::pads"))
            .unwrap();
        let module = composer
            .make_naga_module(NagaModuleDescriptor {
                source: "#import user::pads::{P, f}\n\
                         @group(0) @binding(0) var<storage, read_write> ps: array<P>;\n\
                         @compute @workgroup_size(1) fn main() { ps[0].v.x = f(ps[1]); }",
                file_path: "pads.wgsl",
                ..Default::default()
            })
            .unwrap_or_else(|e| panic!("{e:?}"));
        check_layouts(&module, user_pads::ITEMS, "user::pads").unwrap();
    }

    #[test]
    fn a_table_without_slices_has_one_source_whatever_the_first_binding() {
        let a = descriptor_with_first_binding(shapes::ITEMS, "s", 0);
        let b = descriptor_with_first_binding(shapes::ITEMS, "s", 7);
        assert!(std::ptr::eq(a.source, b.source));
    }
}
