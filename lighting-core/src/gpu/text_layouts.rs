//! Buffer layouts read back from the MSL and HLSL that naga writes
//! (feature `backends`), which no naga front end reads: a small reader of
//! their struct, `typedef` and buffer declarations lays each buffer out by
//! the language's own rules (C's for Metal; HLSL's constant-buffer packing)
//! and gives its scalars' byte offsets, so `crate::layouts` compares them
//! with the WGSL's as it does GLSL's and SPIR-V's.
//!
//! Only what naga writes is read: `struct Name { T m; T m[N]; };`, `typedef
//! T name[N];`, MSL entry-point parameters `constant T& name
//! [[buffer(K)]]`, and HLSL `cbuffer name : register(bK, spaceS) { .. }`.
//! Padding naga adds of its own (MSL `char _padN[K];`, HLSL `int _padN_M;`)
//! holds no value. HLSL storage buffers are `ByteAddressBuffer`s that naga
//! loads at the WGSL's byte offsets, with no declaration to read: the
//! uniform buffers (`cbuffer`s) are what HLSL lays out by rules of its own.

use std::collections::HashMap;

use crate::layouts::{Leaf, LeafKind};

/// The bytes and alignment of a type, and its scalars.
#[derive(Clone)]
struct Laid {
    size: u32,
    align: u32,
    leaves: Vec<(String, u32, Kind)>,
    /// A struct (HLSL: the next member starts on a new register).
    is_struct: bool,
    /// HLSL: starts on a new 16-byte register (arrays, matrices, structs).
    register: bool,
}

/// A leaf without its path's prefix (built into [`Leaf`]s at the end).
#[derive(Clone)]
enum Kind {
    Scalar,
    /// `count`: `None` for a runtime-sized array (naga writes one as
    /// `typedef T name[1];`).
    Array {
        stride: u32,
        count: Option<u32>,
        elem: Vec<(String, u32, Kind)>,
    },
}

fn to_leaves(items: &[(String, u32, Kind)], prefix: &str) -> Vec<Leaf> {
    items
        .iter()
        .map(|(path, offset, kind)| Leaf {
            path: format!("{prefix}{path}"),
            offset: *offset,
            kind: match kind {
                Kind::Scalar => LeafKind::Scalar(4),
                Kind::Array {
                    stride,
                    count,
                    elem,
                } => LeafKind::Array {
                    stride: *stride,
                    count: *count,
                    elem: to_leaves(elem, &format!("{prefix}{path}[]")),
                },
            },
        })
        .collect()
}

fn shifted(items: &[(String, u32, Kind)], by: u32, prefix: &str) -> Vec<(String, u32, Kind)> {
    items
        .iter()
        .map(|(p, o, k)| (format!("{prefix}{p}"), o + by, k.clone()))
        .collect()
}

/// The language whose rules lay the declarations out.
#[derive(Clone, Copy, PartialEq)]
pub(crate) enum Lang {
    Msl,
    Hlsl,
}

/// One member declaration: its type name, its name, its array length.
struct Member {
    ty: String,
    name: String,
    count: Option<u32>,
}

fn member(decl: &str) -> Option<Member> {
    let decl = decl.trim();
    let (decl, count) = match decl.find('[') {
        Some(at) => {
            let n = decl[at + 1..].trim_end_matches(']').trim().parse().ok()?;
            (&decl[..at], Some(n))
        }
        None => (decl, None),
    };
    let mut words: Vec<&str> = decl
        .split_whitespace()
        .filter(|w| !matches!(*w, "row_major" | "column_major" | "const"))
        .collect();
    let name = words.pop()?.to_string();
    let ty = words.pop()?.trim_start_matches("metal::").to_string();
    Some(Member { ty, name, count })
}

/// The declarations of a text: struct bodies and typedefs by name.
pub(crate) struct Decls<'a> {
    lang: Lang,
    structs: HashMap<String, &'a str>,
    typedefs: HashMap<String, (String, u32)>,
    laid: HashMap<String, Laid>,
}

impl<'a> Decls<'a> {
    pub(crate) fn read(text: &'a str, lang: Lang) -> Decls<'a> {
        let mut structs = HashMap::new();
        let mut typedefs = HashMap::new();
        let mut rest = text;
        while let Some(at) = rest.find("struct ") {
            let after = &rest[at + "struct ".len()..];
            let (Some(open), Some(close)) = (after.find('{'), after.find('}')) else {
                break;
            };
            let name = after[..open].trim();
            if open < close && !name.contains(|c: char| c.is_whitespace() || c == ';' || c == '(') {
                structs.insert(name.to_string(), &after[open + 1..close]);
            }
            rest = &after[open.min(close)..];
        }
        for line in text.lines() {
            if let Some(t) = line.trim().strip_prefix("typedef ") {
                if let Some(m) = member(t.trim_end_matches(';')) {
                    if let Some(n) = m.count {
                        typedefs.insert(m.name, (m.ty, n));
                    }
                }
            }
        }
        Decls {
            lang,
            structs,
            typedefs,
            laid: HashMap::new(),
        }
    }

    fn scalar(&self) -> Laid {
        Laid {
            size: 4,
            align: 4,
            leaves: vec![(String::new(), 0, Kind::Scalar)],
            is_struct: false,
            register: false,
        }
    }

    /// `(lanes, bytes a lane, size, align)` of a vector type name.
    fn vector(ty: &str) -> Option<(u32, bool)> {
        let (base, n) = ty.split_at(ty.len().checked_sub(1)?);
        let n: u32 = n.parse().ok()?;
        let packed = base.starts_with("packed_");
        let base = base.trim_start_matches("packed_");
        (matches!(base, "float" | "int" | "uint") && (2..=4).contains(&n)).then_some((n, packed))
    }

    fn lay(&mut self, ty: &str) -> Option<Laid> {
        if let Some(l) = self.laid.get(ty) {
            return Some(l.clone());
        }
        const LANES: [&str; 4] = [".x", ".y", ".z", ".w"];
        let laid = if matches!(ty, "float" | "int" | "uint" | "atomic_uint" | "atomic_int") {
            self.scalar()
        } else if let Some((n, packed)) = Self::vector(ty) {
            let leaves = (0..n)
                .map(|k| (LANES[k as usize].to_string(), 4 * k, Kind::Scalar))
                .collect();
            let (size, align) = match (self.lang, n, packed) {
                (Lang::Msl, 3, false) => (16, 16),
                (Lang::Msl, _, true) => (4 * n, 4),
                (Lang::Msl, _, _) => (4 * n, 4 * n),
                (Lang::Hlsl, _, _) => (4 * n, 4),
            };
            Laid {
                size,
                align,
                leaves,
                is_struct: false,
                register: false,
            }
        } else if let Some((cols, rows)) = ty
            .strip_prefix("float")
            .and_then(|d| d.split_once('x'))
            .and_then(|(c, r)| Some((c.parse::<u32>().ok()?, r.parse::<u32>().ok()?)))
        {
            // MSL: `floatCxR`, C columns of `floatR`. HLSL (row_major, as
            // naga writes it): each of the C rows, a WGSL column, on a
            // register of its own.
            let (column, align) = match self.lang {
                Lang::Msl if rows == 2 => (8, 8),
                Lang::Msl => (16, 16),
                Lang::Hlsl => (16, 4),
            };
            let leaves = (0..cols)
                .flat_map(|c| {
                    (0..rows)
                        .map(move |r| (format!("[{c}][{r}]"), c * column + 4 * r, Kind::Scalar))
                })
                .collect();
            let size = match self.lang {
                Lang::Msl => cols * column,
                Lang::Hlsl => column * (cols - 1) + 4 * rows,
            };
            Laid {
                size,
                align,
                leaves,
                is_struct: false,
                register: true,
            }
        } else if let Some((elem, n)) = self.typedefs.get(ty).cloned() {
            // naga's typedefs are its runtime-sized arrays (`[1]`).
            let mut a = self.array(&elem, n)?;
            if let Some((_, _, Kind::Array { count, .. })) = a.leaves.first_mut() {
                *count = None;
            }
            a
        } else {
            let body = *self.structs.get(ty)?;
            self.structure(body)?
        };
        self.laid.insert(ty.to_string(), laid.clone());
        Some(laid)
    }

    fn array(&mut self, elem: &str, n: u32) -> Option<Laid> {
        let e = self.lay(elem)?;
        let stride = match self.lang {
            Lang::Msl => e.size.div_ceil(e.align) * e.align,
            Lang::Hlsl => e.size.div_ceil(16) * 16,
        };
        let size = match self.lang {
            Lang::Msl => stride * n,
            Lang::Hlsl => stride * n.saturating_sub(1) + e.size,
        };
        Some(Laid {
            size,
            align: e.align,
            leaves: vec![(
                String::new(),
                0,
                Kind::Array {
                    stride,
                    count: Some(n),
                    elem: e.leaves,
                },
            )],
            is_struct: e.is_struct,
            register: true,
        })
    }

    /// A struct body (or a cbuffer's), laid out member by member.
    fn structure(&mut self, body: &str) -> Option<Laid> {
        let (mut cursor, mut align) = (0u32, 1u32);
        let mut leaves = Vec::new();
        let mut after_struct = false;
        for decl in body.split(';').filter(|d| !d.trim().is_empty()) {
            let m = member(decl)?;
            // naga's own padding: bytes, no value.
            if m.ty == "char" && m.name.starts_with("_pad") {
                cursor += m.count.unwrap_or(1);
                continue;
            }
            let is_naga_pad = self.lang == Lang::Hlsl
                && m.name.strip_prefix("_pad").is_some_and(|r| {
                    r.split_once('_').is_some_and(|(a, b)| {
                        !a.is_empty()
                            && !b.is_empty()
                            && a.bytes().all(|c| c.is_ascii_digit())
                            && b.bytes().all(|c| c.is_ascii_digit())
                    })
                });
            let laid = match m.count {
                Some(n) => self.array(&m.ty, n)?,
                None => self.lay(&m.ty)?,
            };
            let offset = match self.lang {
                Lang::Msl => cursor.div_ceil(laid.align) * laid.align,
                Lang::Hlsl => {
                    let crosses = cursor % 16 + laid.size > 16;
                    if laid.register || laid.is_struct || after_struct || crosses {
                        cursor.div_ceil(16) * 16
                    } else {
                        cursor
                    }
                }
            };
            cursor = offset + laid.size;
            align = align.max(laid.align);
            after_struct = laid.is_struct;
            if !is_naga_pad {
                leaves.extend(shifted(&laid.leaves, offset, &format!(".{}", m.name)));
            }
        }
        let size = match self.lang {
            Lang::Msl => cursor.div_ceil(align) * align,
            Lang::Hlsl => cursor,
        };
        Some(Laid {
            size,
            align,
            leaves,
            is_struct: true,
            register: true,
        })
    }
}

/// The buffers an MSL text's entry points take, by `[[buffer(K)]]` slot:
/// each one's scalars.
pub(crate) fn msl_buffers(text: &str) -> HashMap<u32, Result<Vec<Leaf>, String>> {
    let mut decls = Decls::read(text, Lang::Msl);
    let mut out = HashMap::new();
    for (at, _) in text.match_indices("[[buffer(") {
        let Ok(slot) = text[at + "[[buffer(".len()..]
            .split(')')
            .next()
            .unwrap_or("")
            .parse::<u32>()
        else {
            continue;
        };
        // The parameter's declaration: back to the `(` or `,` before it.
        let start = text[..at].rfind([',', '(']).map_or(0, |p| p + 1);
        let decl = text[start..at].trim().replace('&', " ");
        let read = match member(&decl) {
            Some(m) => decls
                .lay(&m.ty)
                .map(|l| to_leaves(&l.leaves, ""))
                .ok_or(m.ty),
            None => Err(decl.clone()),
        };
        out.insert(slot, read);
    }
    out
}

/// The constant buffers of an HLSL text, by `(space, register)`: each
/// one's scalars, laid out by HLSL's packing rules.
pub(crate) fn hlsl_cbuffers(text: &str) -> HashMap<(u32, u32), Result<Vec<Leaf>, String>> {
    let mut decls = Decls::read(text, Lang::Hlsl);
    let mut out = HashMap::new();
    let mut rest = text;
    while let Some(at) = rest.find("cbuffer ") {
        let after = &rest[at + "cbuffer ".len()..];
        let (Some(open), Some(close)) = (after.find('{'), after.find('}')) else {
            break;
        };
        let head = &after[..open];
        let reg = head
            .split("register(")
            .nth(1)
            .and_then(|r| r.split(')').next())
            .unwrap_or("");
        let mut parts = reg.split(',').map(str::trim);
        let register = parts
            .next()
            .and_then(|b| b.strip_prefix('b'))
            .and_then(|b| b.parse::<u32>().ok());
        let space = parts
            .next()
            .and_then(|s| s.strip_prefix("space"))
            .and_then(|s| s.parse::<u32>().ok())
            .unwrap_or(0);
        if let (Some(register), true) = (register, open < close) {
            let body = &after[open + 1..close];
            let read = decls
                .structure(body)
                .map(|l| to_leaves(&l.leaves, ""))
                .ok_or_else(|| body.trim().to_string());
            out.insert((space, register), read);
        }
        rest = &after[close..];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layouts::{check_leaf_bindings, shape_shaders, shapes};

    fn shader(name: &str) -> (naga::Module, String) {
        let wgsl = format!(
            "{}\n{}",
            crate::select(shapes::ITEMS, &[name]).unwrap(),
            shape_shaders::copy_shader(name)
        );
        (naga::front::wgsl::parse_str(&wgsl).unwrap(), wgsl)
    }

    /// `u` is buffer 0 in the MSL, `s` buffer 1 (`backends::msl`'s order).
    fn msl_check(module: &naga::Module, text: &str) -> Result<(), crate::layouts::LayoutError> {
        let mut buffers = msl_buffers(text);
        check_leaf_bindings(module, "MSL", |rb, _| buffers.remove(&rb.group))
    }

    fn hlsl_check(module: &naga::Module, text: &str) -> Result<(), crate::layouts::LayoutError> {
        let mut cbuffers = hlsl_cbuffers(text);
        check_leaf_bindings(module, "HLSL", |rb, g| {
            (g.space == naga::AddressSpace::Uniform)
                .then(|| cbuffers.remove(&(rb.group, rb.binding)))
                .flatten()
        })
    }

    #[test]
    fn the_readers_find_every_buffer_and_a_changed_declaration() {
        let (module, wgsl) = shader("ScalarThenVec3");
        let msl = crate::backends::msl(&wgsl).unwrap();
        let hlsl = crate::backends::hlsl(&wgsl).unwrap();
        let read = msl_buffers(&msl);
        assert_eq!(read.len(), 3, "{msl}"); // u, s, the sizes
        assert!(read.values().all(Result::is_ok), "{msl}");
        assert_eq!(hlsl_cbuffers(&hlsl).len(), 1, "{hlsl}");
        msl_check(&module, &msl).unwrap();
        hlsl_check(&module, &hlsl).unwrap();
        // A vec3 Metal aligns to 16 and sizes 16 (not naga's packed one):
        // the member after it moves.
        let moved = msl.replace("metal::packed_float3 v;", "metal::float3 v;");
        assert_ne!(moved, msl);
        let e = msl_check(&module, &moved).unwrap_err();
        assert!(
            e.place.contains("_pad_d") && e.expected == "offset 28",
            "{e}"
        );
        // HLSL's packing: a float4 where the WGSL has a vec3 and its padding
        // is another set of values.
        let moved = hlsl.replace("float3 v;", "float4 v;");
        assert_ne!(moved, hlsl);
        assert!(hlsl_check(&module, &moved).is_err());
        // A declaration the reader cannot lay out is an error, never a skip.
        let unknown = msl.replace("metal::packed_float3 v;", "metal::mystery_t v;");
        let e = msl_check(&module, &unknown).unwrap_err();
        assert!(e.found.contains("cannot lay out"), "{e}");
    }

    #[test]
    fn hlsl_packs_arrays_structs_and_matrices_on_registers() {
        // `float a[2]; float b;`: elements 16 apart, `b` in the last one's
        // register; a struct ends its register; a matrix's rows 16 apart.
        let text = "struct S { float x; };\n\
                    cbuffer c : register(b0) { float a[2]; float b; S s; float t; row_major float3x3 m; float u; }";
        let cb = hlsl_cbuffers(text);
        let leaves = cb[&(0, 0)].as_ref().unwrap();
        let offsets: Vec<u32> = leaves.iter().map(|l| l.offset).collect();
        // a, b, s.x, t, m (9 scalars), u
        assert_eq!(offsets[..4], [0, 20, 32, 48], "{offsets:?}");
        let m: Vec<u32> = offsets[4..13].to_vec();
        assert_eq!(m, [64, 68, 72, 80, 84, 88, 96, 100, 104], "{offsets:?}");
        assert_eq!(offsets[13], 108, "{offsets:?}");
        match &leaves[0].kind {
            LeafKind::Array { stride, count, .. } => assert_eq!((*stride, *count), (16, Some(2))),
            _ => panic!("an array"),
        }
    }
}
