//! (feature `wesl`) A light model as a WESL module, for the `wesl` compiler
//! Bevy 0.20 composes its shaders with (`wesl` 0.6), so a shader writes
//! `import lighting::light::{spot_fade_stable, SpotLight};`.
//!
//! `wesl` 0.6 declares `rust-version = "1.97.1"`; it builds on older
//! toolchains with `cargo build --ignore-rust-version`, which is how this
//! feature is tested.
//!
//! [`source`] is the model's WGSL with every declaration `public` (WESL
//! makes an item of another package importable only then); register it at
//! the module path you import it by, with any resolver. [`compile`] does
//! that for a root shader and checks the result:
//!
//! ```
//! use lighting_core::{light, wesl};
//! let shader = "
//! import lighting::light::{spot_fade_stable, attenuation_horner, stable_direction, SpotLight};
//! @group(0) @binding(0) var<uniform> spot: SpotLight;
//! @fragment
//! fn main(@location(0) p: vec3<f32>) -> @location(0) vec4<f32> {
//!     let ray = stable_direction(p, spot.point.position);
//!     let d = distance(spot.point.position, p);
//!     let a = attenuation_horner(d, spot.point.constant, spot.point.linear, spot.point.quadratic);
//!     return vec4<f32>(spot.point.colour * (a * spot_fade_stable(ray, spot.direction, spot.fade_scale)), 1.0);
//! }";
//! let wgsl = wesl::compile(shader, &[("lighting::light", light::WGSL, light::ITEMS)]).unwrap();
//! // The model's items under WESL's names for them: `lighting_light_SpotLight`.
//! assert!(wgsl.contains(&wesl::mangled("lighting::light", "SpotLight").unwrap()));
//! ```
//!
//! A model's slices are its storage bindings, and come along with the
//! functions that read them:
//!
//! ```
//! use lighting_core::{light_model, wesl};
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
//! let shader = "import lighting::lamps::glow;
//! @fragment fn main(@location(0) p: vec3<f32>) -> @location(0) vec4<f32> { return vec4<f32>(glow(p)); }";
//! let wgsl = wesl::compile(shader, &[("lighting::lamps", lamps::WGSL, lamps::ITEMS)]).unwrap();
//! assert!(wgsl.contains("var<storage, read> lighting_lamps_lamps"), "{wgsl}");
//! ```
//!
//! In Bevy 0.20, whose shader loader runs the same compiler, the text of
//! [`source`] is the module to make importable at `lighting::light`.

use crate::items::Item;

/// Why a WESL shader that imports models did not compile.
#[derive(Debug)]
pub enum WeslError {
    /// A module path that is not a WESL path (`lighting::light`).
    Path { path: String, message: String },
    /// The WESL compiler refused the shader (an unknown import, a syntax
    /// error, ...).
    Compile(String),
    /// The compiled WGSL does not validate.
    Invalid(String),
    /// A model's struct is laid out differently in the compiled module.
    Layout(crate::layouts::LayoutError),
}

impl std::fmt::Display for WeslError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WeslError::Path { path, message } => {
                write!(f, "`{path}` is not a WESL module path: {message}")
            }
            WeslError::Compile(e) => write!(f, "WESL: {e}"),
            WeslError::Invalid(e) => write!(f, "the compiled WGSL does not validate: {e}"),
            WeslError::Layout(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for WeslError {}

/// A model's WGSL (its `WGSL` constant, or a `select` of it) as a WESL
/// module: every top-level declaration marked `public`, so that another
/// package can import it.
///
/// ```
/// let m = lighting_core::wesl::source(lighting_core::light::WGSL);
/// assert!(m.contains("public fn spot_fade_stable(") && m.contains("public struct SpotLight"));
/// ```
///
/// The model's hex float literals become exact decimals: `wesl` 0.6 misreads
/// hex floats (`0x1.8p1f` as 24, f32::MAX's as infinity). It prints every
/// float literal again as the shortest decimal of its f32, which naga reads
/// as the same f32; for f32::MAX that decimal lies above it, and Tint
/// refuses it: WGSL that holds f32::MAX does not reach Tint through `wesl`.
pub fn source(wgsl: &str) -> String {
    let wgsl = &exact_decimals(wgsl);
    const KEYWORDS: [&str; 6] = ["fn ", "struct ", "const ", "var", "override ", "alias "];
    let mut out = String::with_capacity(wgsl.len() + 1024);
    for line in wgsl.lines() {
        // A declaration starts at the line's start, after its attributes.
        let mut rest = line;
        let mut attrs = 0;
        while rest.starts_with('@') {
            let end = attribute_end(rest);
            attrs += end;
            let after = &rest[end..];
            let trimmed = after.trim_start();
            attrs += after.len() - trimmed.len();
            rest = trimmed;
        }
        let declares = KEYWORDS
            .iter()
            .any(|k| rest.starts_with(k) && (*k != "var" || rest[3..].starts_with(['<', ' '])));
        if declares && !line.starts_with(char::is_whitespace) {
            out.push_str(&line[..attrs]);
            out.push_str("public ");
            out.push_str(rest);
        } else {
            out.push_str(line);
        }
        out.push('\n');
    }
    out
}

/// The byte length of the attribute `s` starts with (`@name` or
/// `@name(...)`, parentheses balanced).
fn attribute_end(s: &str) -> usize {
    let name = s[1..]
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .map_or(s.len(), |i| i + 1);
    if !s[name..].starts_with('(') {
        return name;
    }
    let mut depth = 0;
    for (i, c) in s[name..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return name + i + 1;
                }
            }
            _ => {}
        }
    }
    s.len()
}

fn module_path(path: &str) -> Result<wesl_crate::syntax::ModulePath, WeslError> {
    let ident = |c: &str| {
        c.chars()
            .next()
            .is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
            && c.chars().all(|x| x.is_ascii_alphanumeric() || x == '_')
    };
    if !path.split("::").all(ident) {
        return Err(WeslError::Path {
            path: path.to_string(),
            message: "components are identifiers joined by `::`".to_string(),
        });
    }
    path.parse::<wesl_crate::syntax::ModulePath>()
        .map_err(|e| WeslError::Path {
            path: path.to_string(),
            message: e.to_string(),
        })
}

/// The name WESL's default mangler gives `item` of the module at `path`
/// in the compiled WGSL (`lighting_light_SpotLight`).
pub fn mangled(path: &str, item: &str) -> Result<String, WeslError> {
    use wesl_crate::Mangler;
    Ok(wesl_crate::mangler::EscapeMangler.mangle(&module_path(path)?, item))
}

/// Compiles the WESL shader `root`, which imports items of the `models`
/// (each: the module path it imports by, the model's WGSL, its item
/// table), with `wesl`'s default options; validates the WGSL with naga (the
/// WebGPU baseline) and checks every imported struct's layout against the
/// model's.
pub fn compile(root: &str, models: &[(&str, &str, &[Item])]) -> Result<String, WeslError> {
    use std::borrow::Cow;
    let mut resolver = wesl_crate::resolver::VirtualResolver::new();
    for (path, wgsl, _) in models {
        resolver.add_module(module_path(path)?, Cow::Owned(source(wgsl)));
    }
    resolver.add_module(
        wesl_crate::syntax::ModulePath::new_root(),
        Cow::Owned(root.to_string()),
    );
    let wgsl =
        wesl_crate::Compiler::new_with_resolver(wesl_crate::CompileOptions::default(), resolver)
            .compile_root()
            .map_err(|e| WeslError::Compile(e.to_string()))?
            .to_string();
    let module = naga::front::wgsl::parse_str(&wgsl)
        .map_err(|e| WeslError::Invalid(e.emit_to_string(&wgsl)))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .map_err(|e| WeslError::Invalid(e.emit_to_string(&wgsl)))?;
    for (path, _, items) in models {
        let p = module_path(path)?;
        crate::layouts::check_items_named(&module, items, "wesl", &|name| {
            use wesl_crate::Mangler;
            wesl_crate::mangler::EscapeMangler.mangle(&p, name)
        })
        .map_err(WeslError::Layout)?;
    }
    crate::corpus::record("wesl", &wgsl);
    Ok(wgsl)
}

/// `wgsl` with every hex float literal (`0x1.fffffep127f`, as the macro
/// writes those no decimal reads the same in naga and Tint) as the exact
/// decimal of its value.
fn exact_decimals(wgsl: &str) -> String {
    let b = wgsl.as_bytes();
    let mut out = String::with_capacity(wgsl.len());
    let mut i = 0;
    while i < b.len() {
        let starts = b[i] == b'0'
            && b.get(i + 1).is_some_and(|c| *c == b'x' || *c == b'X')
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'));
        if starts {
            let mut j = i + 2;
            while j < b.len() && (b[j].is_ascii_hexdigit() || b[j] == b'.') {
                j += 1;
            }
            if j < b.len() && (b[j] == b'p' || b[j] == b'P') {
                let mut k = j + 1;
                if k < b.len() && (b[k] == b'+' || b[k] == b'-') {
                    k += 1;
                }
                while k < b.len() && b[k].is_ascii_digit() {
                    k += 1;
                }
                let f = k < b.len() && b[k] == b'f';
                if let (true, Some(v)) = (f, hex_float(&wgsl[i + 2..j], &wgsl[j + 1..k])) {
                    out.push_str(&exact_decimal(v));
                    out.push('f');
                    i = k + 1;
                    continue;
                }
            }
        }
        out.push(b[i] as char);
        i += 1;
    }
    out
}

/// The value of a hex float's digits (`1.fffffe`) and binary exponent
/// (`127`), exactly, as f64 (every f32 is one).
fn hex_float(digits: &str, exponent: &str) -> Option<f64> {
    let (int, frac) = digits.split_once('.').unwrap_or((digits, ""));
    let mut m: u64 = 0;
    let mut shift: i32 = 0;
    for c in int.chars().chain(frac.chars()) {
        m = m.checked_mul(16)? + c.to_digit(16)? as u64;
    }
    shift -= 4 * frac.len() as i32;
    let e: i32 = exponent.parse().ok()?;
    let v = m as f64 * 2f64.powi(e + shift);
    v.is_finite().then_some(v)
}

/// The exact decimal of a finite f64 (a binary fraction has one).
fn exact_decimal(v: f64) -> String {
    let s = format!("{v:.1100}");
    let s = s.trim_end_matches('0');
    if s.ends_with('.') {
        format!("{s}0")
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_floats_become_their_exact_decimals() {
        let w = "const A: f32 = 0x1.fffffep127f;\nconst B: f32 = 0x1p-149f;\nconst C = 0x1.8p1f;\nlet x = 0x7f800000u;\n";
        let out = exact_decimals(w);
        assert!(
            out.contains("340282346638528859811704183484516925440.0f"),
            "{out}"
        );
        let b = out.lines().nth(1).unwrap();
        let lit = b
            .trim_start_matches("const B: f32 = ")
            .trim_end_matches("f;");
        assert_eq!(lit.parse::<f64>().unwrap(), f32::from_bits(1) as f64, "{b}");
        assert!(out.contains("const C = 3.0f;"), "{out}");
        // Integers stay as they are.
        assert!(out.contains("0x7f800000u"), "{out}");
    }

    #[test]
    fn declarations_become_public_and_nothing_else_changes() {
        let w = "struct S {\n    a: f32,\n}\n@group(1) @binding(0) var<storage, read> lights: array<S>;\nconst K: f32 = 1.0f;\nfn f(x: f32) -> f32 {\n    var y = x;\n    return y;\n}\n";
        let out = source(w);
        assert!(out.contains("public struct S {"), "{out}");
        assert!(
            out.contains("@group(1) @binding(0) public var<storage, read> lights"),
            "{out}"
        );
        assert!(out.contains("public const K"), "{out}");
        assert!(out.contains("public fn f("), "{out}");
        // Locals are not declarations of the module.
        assert!(out.contains("    var y = x;"), "{out}");
    }

    #[test]
    fn imported_structs_keep_their_layout_or_it_is_an_error() {
        use crate::layouts::shapes;
        let root = "import lighting::shapes::{Scalars, ScalarThenVec3};\n\
                    @group(0) @binding(0) var<uniform> a: Scalars;\n\
                    @group(0) @binding(1) var<storage, read> b: array<ScalarThenVec3>;\n\
                    @fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(a.power, b[0].v); }";
        let wgsl = compile(root, &[("lighting::shapes", shapes::WGSL, shapes::ITEMS)]).unwrap();
        assert!(
            wgsl.contains(&mangled("lighting::shapes", "ScalarThenVec3").unwrap()),
            "{wgsl}"
        );
        // The same import of a text whose struct gained a member first.
        let tampered =
            shapes::WGSL.replacen("struct Scalars {", "struct Scalars {\n    extra_: f32,", 1);
        assert_ne!(tampered, shapes::WGSL);
        match compile(root, &[("lighting::shapes", &tampered, shapes::ITEMS)]) {
            Err(WeslError::Layout(e)) => assert_eq!(e.output, "wesl"),
            other => panic!("{other:?}"),
        }
    }

    /// Bevy's own signature, `getDistanceAttenuation(distanceSquare,
    /// inverseRangeSquared)`, as one call of the model: no square root.
    #[test]
    fn an_override_of_bevys_distance_attenuation_is_one_call() {
        let root = "import lighting::light::{inverse_square_windowed_from_squares, smooth_cone};\n\
                    fn getDistanceAttenuation(distanceSquare: f32, inverseRangeSquared: f32) -> f32 {\n\
                        return inverse_square_windowed_from_squares(distanceSquare, inverseRangeSquared);\n\
                    }\n\
                    @fragment fn main(@location(0) d2: f32, @location(1) cd: f32) -> @location(0) vec4<f32> {\n\
                        return vec4<f32>(getDistanceAttenuation(d2, 0.01) * smooth_cone(cd, 20.0, -19.0));\n\
                    }";
        let wgsl = compile(
            root,
            &[("lighting::light", crate::light::WGSL, crate::light::ITEMS)],
        )
        .unwrap();
        let body = &wgsl[wgsl.find("fn getDistanceAttenuation").unwrap()..];
        let body = &body[..body.find('}').unwrap()];
        assert!(!body.contains("sqrt"), "{body}");
        assert!(wgsl.contains(
            &mangled("lighting::light", "inverse_square_windowed_from_squares").unwrap()
        ));
    }

    #[test]
    fn bad_imports_and_paths_are_errors() {
        let items = crate::light::ITEMS;
        let unknown = "import lighting::light::no_such_item;\n@fragment fn main() -> @location(0) vec4<f32> { return vec4<f32>(no_such_item()); }";
        assert!(matches!(
            compile(unknown, &[("lighting::light", crate::light::WGSL, items)]),
            Err(WeslError::Compile(_))
        ));
        assert!(matches!(
            mangled("not a path!", "x"),
            Err(WeslError::Path { .. })
        ));
    }
}
