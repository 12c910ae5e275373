//! The item table: every item's WGSL with what it depends on, and the
//! module's WGSL joined from it.

use super::*;

pub(super) fn item_table(model: &Model) -> Vec<ItemInfo> {
    let fns: Vec<(Frag, Vec<Helper>)> = model
        .fns
        .iter()
        .map(|f| back::write_fn_helpers(f, model))
        .collect();
    let mut helpers: Vec<Helper> = model
        .fns
        .iter()
        .flat_map(|f| f.helpers.iter().copied())
        .chain(fns.iter().flat_map(|(_, h)| h.iter().copied()))
        .chain(model.structs.iter().flat_map(back::struct_helpers))
        .collect();
    // Helpers written with other helpers bring them along.
    let mut i = 0;
    while i < helpers.len() {
        for d in helpers[i].deps() {
            if !helpers.contains(&d) {
                helpers.push(d);
            }
        }
        i += 1;
    }
    helpers.sort();
    helpers.dedup();
    let mut infos = Vec::new();
    for h in helpers {
        infos.push(ItemInfo {
            name: h.wgsl_name(),
            wgsl_name: h.wgsl_name(),
            kind: "Helper",
            text: Frag {
                text: h.wgsl(),
                spans: vec![],
            },
            deps: h.deps().into_iter().map(|d| d.wgsl_name()).collect(),
        });
    }
    for s in &model.structs {
        infos.push(ItemInfo {
            name: s.name.clone(),
            wgsl_name: s.wgsl_name.clone(),
            kind: "Struct",
            text: back::write_struct(s, model, &[]),
            deps: s
                .structs
                .iter()
                .map(|&i| model.structs[i].wgsl_name.clone())
                .chain(back::struct_helpers(s).into_iter().map(|h| h.wgsl_name()))
                .collect(),
        });
    }
    for c in &model.consts {
        infos.push(ItemInfo {
            name: c.name.clone(),
            wgsl_name: c.wgsl_name.clone(),
            kind: "Const",
            text: back::write_const(c, model),
            deps: c
                .structs
                .iter()
                .map(|&i| model.structs[i].wgsl_name.clone())
                .chain(c.consts.iter().map(|&i| model.consts[i].wgsl_name.clone()))
                .collect(),
        });
    }
    for (k, b) in model.bindings.iter().enumerate() {
        let mut deps = Vec::new();
        if let Ty::Struct(i) = b.elem {
            deps.push(model.structs[i].wgsl_name.clone());
        }
        infos.push(ItemInfo {
            name: b.name.clone(),
            wgsl_name: b.wgsl_name.clone(),
            kind: "Binding",
            text: Frag {
                text: format!(
                    "// The slice parameter `{}`: a runtime-sized array in a storage buffer.\n\
                     @group({}) @binding({k}) var<storage, read> {}: {};\n",
                    b.name,
                    crate::ir::BINDING_GROUP,
                    b.wgsl_name,
                    back::wgsl_ty(&Ty::Slice(Box::new(b.elem.clone())), model)
                ),
                spans: vec![],
            },
            deps,
        });
    }
    for (f, (text, used)) in model.fns.iter().zip(fns) {
        infos.push(ItemInfo {
            name: f.name.clone(),
            wgsl_name: f.wgsl_name.clone(),
            kind: "Function",
            text,
            deps: f
                .helpers
                .iter()
                .chain(&used)
                .map(|h| h.wgsl_name())
                .chain(
                    f.structs
                        .iter()
                        .map(|&i| model.structs[i].wgsl_name.clone()),
                )
                .chain(f.consts.iter().map(|&i| model.consts[i].wgsl_name.clone()))
                .chain(f.calls.iter().map(|&i| model.fns[i].wgsl_name.clone()))
                .chain(
                    f.params
                        .iter()
                        .filter(|p| matches!(p.ty, Ty::Slice(_)))
                        .map(|p| p.wgsl_name.clone()),
                )
                .collect(),
        });
    }
    infos
}

/// The items (all, or those marked in `only`) as one WGSL text, in table order.
pub(super) fn join(
    module_name: &str,
    infos: &[ItemInfo],
    only: Option<&[bool]>,
) -> (String, Vec<(usize, usize, Sp)>) {
    let mut out = Frag::default();
    out.text.push_str(&format!(
        "// WGSL of light model `{module_name}`, generated from its Rust source by #[light_model].\n"
    ));
    for (i, info) in infos.iter().enumerate() {
        if only.map(|o| !o[i]).unwrap_or(false) {
            continue;
        }
        out.text.push('\n');
        let base = out.text.len();
        out.text.push_str(&info.text.text);
        out.spans.extend(
            info.text
                .spans
                .iter()
                .map(|(a, b, sp)| (a + base, b + base, *sp)),
        );
    }
    (out.text, out.spans)
}

/// Marks `root` (a WGSL name) and everything it depends on. Dependencies
/// are WGSL names, which are unique in a module (a user function named
/// `rs_round` is `rs_round_` beside the helper `rs_round`).
pub(super) fn closure(infos: &[ItemInfo], root: &str) -> Vec<bool> {
    let mut keep = vec![false; infos.len()];
    let mut stack = vec![root.to_string()];
    while let Some(n) = stack.pop() {
        if let Some(i) = infos.iter().position(|x| x.wgsl_name == n) {
            if !keep[i] {
                keep[i] = true;
                stack.extend(infos[i].deps.iter().cloned());
            }
        }
    }
    keep
}
