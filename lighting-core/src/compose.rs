//! Composing selections of several light models into one WGSL source.
//!
//! Each selection is an item table and root names; each brings its roots and
//! exactly their dependencies, once. Items of different models that share a
//! WGSL name are resolved predictably:
//!
//! - identical declarations (the same helper, the same struct written the
//!   same way) are emitted once;
//! - different declarations are all renamed to `{module}_{name}` (for
//!   example `light_PointLight` and `mine_PointLight`), in their own text and
//!   in every selected item of their model that refers to them;
//! - a name that two different declarations would still share after that
//!   (two models of the same module name) is [`ComposeError::Conflict`];
//! - storage bindings (the slice parameters of [`crate::slices`]) of
//!   different models are different buffers, whatever their names and
//!   declarations: a name they share is renamed as above, and a binding
//!   number in group 1 they share is renumbered: the first keeps its
//!   number, each later one takes the next free number, and
//!   [`ComposedName::binding`] says which. A model selected twice keeps
//!   one binding.
//!
//! [`compose_with_names`] also returns the mapping, so callers know what to
//! call. The result is validated by naga.

use crate::items::{closure, Item, ItemKind};

/// Why models could not be composed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ComposeError {
    /// A root name is not in its table.
    NotFound { module: String, name: String },
    /// Two different items would have the same WGSL name.
    Conflict {
        name: String,
        first: String,
        second: String,
    },
    /// The composed WGSL does not validate.
    Invalid(String),
}

impl std::fmt::Display for ComposeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ComposeError::NotFound { module, name } => {
                write!(f, "light model `{module}` has no item named `{name}`")
            }
            ComposeError::Conflict {
                name,
                first,
                second,
            } if first == second => {
                let module = first.split("::").next().unwrap_or(first);
                write!(
                    f,
                    "two different light models are both named `{module}`, and each has its own \
                     `{first}`: they cannot both have the WGSL name `{name}`; give one of the \
                     modules another name (the `mod` under `#[light_model]`)"
                )
            }
            ComposeError::Conflict {
                name,
                first,
                second,
            } => write!(
                f,
                "`{first}` and `{second}` are different items that both need the WGSL name `{name}`"
            ),
            ComposeError::Invalid(m) => write!(f, "the composed WGSL does not validate: {m}"),
        }
    }
}

impl std::error::Error for ComposeError {}

/// Where an item ended up in the composed source.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ComposedName {
    pub module: &'static str,
    /// The Rust name (helpers: their WGSL name).
    pub name: &'static str,
    /// Its WGSL name in the model's own WGSL.
    pub wgsl_name: &'static str,
    /// Its WGSL name in the composed source.
    pub composed: String,
    /// A storage binding's binding number (in group
    /// [`crate::slices::BINDING_GROUP`]) in the composed source; `None`
    /// for other items.
    pub binding: Option<u32>,
}

/// One WGSL source holding each selection with its dependencies, once,
/// naga-validated. Items of different models that share a WGSL name:
/// identical declarations are emitted once; different ones are all renamed
/// `{module}_{name}` (the module's leading `_`s left out: `__m` gives
/// `m_{name}`; `{module}_{name}_1`, `_2`, .. where that is already
/// an identifier of the selected texts, a parameter say), in their own text
/// and in every selected item of their model that refers to them; a name
/// two different declarations would still share after that is
/// [`ComposeError::Conflict`]. [`compose_with_names`]
/// also returns the mapping.
///
/// ```
/// use lighting_core::{compose, light, light_model};
/// #[light_model]
/// mod mine {
///     use lighting_core::glam::Vec3;
///     #[derive(Clone, Copy, Debug)]
///     pub struct PointLight { pub position: Vec3, pub power: f32 }
///     pub fn reach(l: PointLight) -> f32 { l.power.sqrt() }
/// }
/// let wgsl = compose(&[
///     (light::ITEMS, &["spot_light_stable"][..]),
///     (mine::ITEMS, &["reach"][..]),
/// ])
/// .unwrap();
/// assert!(wgsl.contains("struct light_PointLight") && wgsl.contains("struct mine_PointLight"));
/// assert!(wgsl.contains("fn reach(l: mine_PointLight)"));
/// ```
pub fn compose(selections: &[(&'static [Item], &[&str])]) -> Result<String, ComposeError> {
    compose_with_names(selections).map(|(wgsl, _)| wgsl)
}

/// As [`compose`], with the name every selected item has in the result.
pub fn compose_with_names(
    selections: &[(&'static [Item], &[&str])],
) -> Result<(String, Vec<ComposedName>), ComposeError> {
    // A model is its table: two models may share a module name.
    let table = |t: usize| selections[t].0.as_ptr() as usize;
    // The selected items of each table, in table order.
    let mut chosen: Vec<(usize, &'static Item)> = Vec::new();
    for (t, (items, roots)) in selections.iter().enumerate() {
        let keep = closure(items, roots).map_err(|e| ComposeError::NotFound {
            module: items.first().map_or("?", |i| i.module).to_string(),
            name: e.name,
        })?;
        chosen.extend(
            items
                .iter()
                .enumerate()
                .filter(|(i, _)| keep[*i])
                .map(|(_, it)| (t, it)),
        );
    }
    // Names shared by different declarations get module-qualified names.
    // Renaming one item changes the text of the items that use it, which
    // may make two formerly identical declarations differ: repeat until no
    // new clash appears.
    let mut renamed: Vec<(usize, &'static str, String)> = Vec::new();
    // Every identifier of the selected texts: a new name must be none of
    // them, or a parameter or local of that name (the macro keeps a
    // model's locals clear of its own items' names, not of another
    // model's) would capture the references renamed to it.
    let words = {
        let seen = std::cell::RefCell::new(std::collections::HashSet::new());
        for (_, it) in &chosen {
            rename_idents(it.wgsl, &|id| {
                seen.borrow_mut().insert(id.to_string());
                None
            });
        }
        seen.into_inner()
    };
    let lookup = |renamed: &[(usize, &'static str, String)], t: usize, n: &str| -> Option<String> {
        renamed
            .iter()
            .find(|(u, m, _)| *u == t && *m == n)
            .map(|(_, _, q)| q.clone())
    };
    loop {
        let texts: Vec<String> = chosen
            .iter()
            .map(|(t, it)| rename_idents(it.wgsl, &|id| lookup(&renamed, *t, id)))
            .collect();
        let mut added = Vec::new();
        for (k, (t, a)) in chosen.iter().enumerate() {
            if lookup(&renamed, *t, a.wgsl_name).is_some() {
                continue;
            }
            // Two models' storage bindings are two buffers, however alike
            // their declarations and module names: only a model's own
            // binding (its table's) is shared.
            let distinct_bindings = |b: &Item, u: usize| {
                a.kind == ItemKind::Binding && b.kind == ItemKind::Binding && table(u) != table(*t)
            };
            let clash = chosen.iter().enumerate().any(|(j, (u, b))| {
                j != k
                    && u != t
                    && b.wgsl_name == a.wgsl_name
                    && (texts[j] != texts[k] || distinct_bindings(b, *u))
            });
            if clash {
                // WGSL reserves names that start with `__`: a module named
                // `__m` qualifies as `m_helper`.
                let base = match a.module.trim_start_matches('_') {
                    "" => format!("m_{}", a.wgsl_name),
                    m => format!("{m}_{}", a.wgsl_name),
                };
                // Another table's item of the same module and name takes
                // the same new name (and is a conflict if it differs).
                let taken = |n: &str| {
                    words.contains(n)
                        || renamed.iter().chain(&added).any(|(u, m, q)| {
                            let same_item = *m == a.wgsl_name
                                && chosen_module(&chosen, *u) == a.module
                                && !(a.kind == ItemKind::Binding && table(*u) != table(*t));
                            q == n && !same_item
                        })
                };
                let mut name = base.clone();
                let mut k = 1;
                while taken(&name) {
                    name = format!("{base}_{k}");
                    k += 1;
                }
                added.push((*t, a.wgsl_name, name));
            }
        }
        if added.is_empty() {
            break;
        }
        renamed.extend(added);
    }
    let mut out = String::from("// Composed light models.\n");
    let mut emitted: Vec<(String, &'static Item, String)> = Vec::new();
    let mut names = Vec::new();
    // Binding numbers taken so far, with the declaration that holds each
    // (identical declarations are one binding, as they are one item).
    let mut bindings: Vec<(u32, String, usize)> = Vec::new();
    // The number each binding item got, by its model (its table), name
    // and own text: a model selected twice keeps the number its first
    // selection was given; another model's binding, of whatever module
    // name, is numbered (and, where it clashes, renamed) on its own.
    let mut numbered: Vec<(usize, &'static str, &'static str, u32, String)> = Vec::new();
    for (t, item) in &chosen {
        let composed =
            lookup(&renamed, *t, item.wgsl_name).unwrap_or_else(|| item.wgsl_name.to_string());
        let mut text = rename_idents(item.wgsl, &|id| lookup(&renamed, *t, id));
        let mut binding = None;
        let again = numbered
            .iter()
            .find(|(m, n, w, _, _)| *m == table(*t) && *n == item.wgsl_name && *w == item.wgsl);
        if let Some((_, _, _, number, first_text)) =
            again.filter(|_| item.kind == ItemKind::Binding)
        {
            text = first_text.clone();
            binding = Some(*number);
        } else if item.kind == ItemKind::Binding {
            if let Some(b) = binding_number(&text) {
                let number = match bindings.iter().find(|x| x.0 == b) {
                    Some((_, held, owner)) if *held == text && *owner == table(*t) => b,
                    Some(_) => {
                        let mut free = 0;
                        while bindings.iter().any(|x| x.0 == free) {
                            free += 1;
                        }
                        text = with_binding_number(&text, b, free);
                        free
                    }
                    None => b,
                };
                if !bindings.iter().any(|x| x.0 == number) {
                    bindings.push((number, text.clone(), table(*t)));
                }
                numbered.push((table(*t), item.wgsl_name, item.wgsl, number, text.clone()));
                binding = Some(number);
            }
        }
        names.push(ComposedName {
            module: item.module,
            name: item.name,
            wgsl_name: item.wgsl_name,
            composed: composed.clone(),
            binding,
        });
        match emitted.iter().find(|(n, _, _)| *n == composed) {
            Some((_, _, other_text)) if *other_text == text => continue,
            Some((_, other, _)) => {
                return Err(ComposeError::Conflict {
                    name: composed,
                    first: format!("{}::{}", other.module, other.name),
                    second: format!("{}::{}", item.module, item.name),
                })
            }
            None => {}
        }
        emitted.push((composed, item, text.clone()));
        out.push('\n');
        out.push_str(&text);
    }
    let module = naga::front::wgsl::parse_str(&out)
        .map_err(|e| ComposeError::Invalid(e.emit_to_string(&out)))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    )
    .validate(&module)
    .map_err(|e| ComposeError::Invalid(e.emit_to_string(&out)))?;
    crate::corpus::record("compose", &out);
    Ok((out, names))
}

/// The module of selection `t`'s items.
fn chosen_module(chosen: &[(usize, &'static Item)], t: usize) -> &'static str {
    chosen
        .iter()
        .find(|(u, _)| *u == t)
        .map_or("", |(_, it)| it.module)
}

/// A binding item's text with its `@binding(from)` as `@binding(to)`.
pub(crate) fn with_binding_number(text: &str, from: u32, to: u32) -> String {
    text.replacen(&format!("@binding({from})"), &format!("@binding({to})"), 1)
}

/// The `N` of the `@binding(N)` a binding item's text declares.
pub(crate) fn binding_number(text: &str) -> Option<u32> {
    let at = text.find("@binding(")? + "@binding(".len();
    let end = text[at..].find(')')? + at;
    text[at..end].trim().parse().ok()
}

/// Rewrites the identifiers `rename` maps, in WGSL text the macro wrote:
/// comments are left alone, and so are member names (after `.`, and the
/// `name:` declarations inside a struct body), which are not module names.
pub(crate) fn rename_idents(text: &str, rename: &dyn Fn(&str) -> Option<String>) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let mut in_struct = false;
    let mut depth = 0usize;
    let mut struct_depth = 0usize;
    let mut prev_significant = b' ';
    while i < b.len() {
        let c = b[i];
        if c == b'/' && b.get(i + 1) == Some(&b'/') {
            let end = text[i..].find('\n').map_or(b.len(), |e| i + e);
            out.push_str(&text[i..end]);
            i = end;
            continue;
        }
        // A number is one token, its suffix and exponent included (`2.0f`,
        // `1e-5f`, `3u`, `0x1p4f`): never an identifier to rename.
        if c.is_ascii_digit() {
            let start = i;
            let hex = text[i..].starts_with("0x") || text[i..].starts_with("0X");
            i += 1;
            while i < b.len() {
                let d = b[i];
                let exponent_sign = (d == b'+' || d == b'-')
                    && if hex {
                        matches!(b[i - 1], b'p' | b'P')
                    } else {
                        matches!(b[i - 1], b'e' | b'E')
                    };
                if d.is_ascii_alphanumeric() || d == b'_' || d == b'.' || exponent_sign {
                    i += 1;
                } else {
                    break;
                }
            }
            out.push_str(&text[start..i]);
            prev_significant = b'0';
            continue;
        }
        if c.is_ascii_alphabetic() || c == b'_' || c >= 0x80 {
            let start = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_' || b[i] >= 0x80) {
                i += 1;
            }
            let word = &text[start..i];
            let rest = text[i..].trim_start();
            let member_decl = in_struct
                && depth == struct_depth + 1
                && rest.starts_with(':')
                && !rest.starts_with("::");
            let member_use = prev_significant == b'.';
            // `@size(..)`, `@group(..)`: attribute names are WGSL's own.
            let attribute = prev_significant == b'@';
            match rename(word) {
                Some(n) if !member_decl && !member_use && !attribute => out.push_str(&n),
                _ => out.push_str(word),
            }
            prev_significant = b'a';
            continue;
        }
        match c {
            b'{' => {
                if ends_with_struct_name(&out) {
                    in_struct = true;
                    struct_depth = depth;
                }
                depth += 1;
            }
            b'}' => {
                depth = depth.saturating_sub(1);
                if in_struct && depth == struct_depth {
                    in_struct = false;
                }
            }
            _ => {}
        }
        if !c.is_ascii_whitespace() {
            prev_significant = c;
        }
        out.push(c as char);
        i += 1;
    }
    out
}

/// Whether the text written so far ends with `struct NAME` (before `{`).
fn ends_with_struct_name(out: &str) -> bool {
    let t = out.trim_end();
    let mut words = t
        .rsplit(|c: char| c.is_whitespace())
        .filter(|w| !w.is_empty());
    let _name = words.next();
    words.next() == Some("struct")
}

#[cfg(test)]
mod tests {
    use super::rename_idents;

    #[test]
    fn renames_module_names_but_not_members_or_comments() {
        let text = "// PointLight in a comment\nstruct PointLight {\n    PointLight: f32,\n    b: vec3<f32>,\n}\nfn f(l: PointLight) -> f32 {\n    let PointLight_2 = 1.0f;\n    return l.PointLight + PointLight_2;\n}\n";
        let r = rename_idents(text, &|n| {
            (n == "PointLight").then(|| "m_PointLight".to_string())
        });
        assert!(r.contains("// PointLight in a comment"), "{r}");
        assert!(r.contains("struct m_PointLight {"), "{r}");
        assert!(r.contains("    PointLight: f32,"), "{r}");
        assert!(r.contains("fn f(l: m_PointLight)"), "{r}");
        assert!(r.contains("l.PointLight + PointLight_2"), "{r}");
    }

    #[test]
    fn numbers_and_attribute_names_are_never_renamed() {
        let text = "struct S {\n    @align(16) @size(16) v: f32,\n}\nfn g(x: f32) -> f32 {\n    return f(x) * 2.0f + 1e-5f + f32(3u) + 0x1p4f + 1e+3f;\n}\n";
        let r = rename_idents(text, &|n| {
            matches!(n, "f" | "u" | "e" | "size" | "align" | "p").then(|| format!("m_{n}"))
        });
        assert!(r.contains("@align(16) @size(16) v: f32"), "{r}");
        assert!(
            r.contains("return m_f(x) * 2.0f + 1e-5f + f32(3u) + 0x1p4f + 1e+3f;"),
            "{r}"
        );
    }
}
