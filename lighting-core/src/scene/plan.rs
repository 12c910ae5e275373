//! A scene's shading as a sequence of light-model calls, one group per
//! light, fixed when the scene is specialised: the WGSL fragment shader that
//! makes those calls on the GPU, and the same calls on the CPU in f32, in
//! f64 (the reference) and in the error-bound twin. Every formula is a
//! function of [`crate::light`]; this file only decides which are called,
//! in which order, with which of the light's parameters.

use super::describe::{Edge, Falloff, Geometry, Light, LightKind, Scene, SurfaceMaterial};
use super::gbuffer::Texel;
use crate::glam::Vec3;

/// `vec4<f32>` per light in the shader's light buffer.
pub const WORDS_PER_LIGHT: usize = 5;

/// A light's parameters as the shader reads them: five `vec4<f32>`:
/// `[colour, ambient]`, `[position, diffuse]`, `[direction, 0]`,
/// `[constant, linear, quadratic, range]`, `[cos_cutoff, 1 - cos, fade or
/// cone scale, cone offset]`.
pub fn light_words(l: &Light) -> [[f32; 4]; WORDS_PER_LIGHT] {
    let (position, direction, falloff, edge) = match l.kind {
        LightKind::Directional { direction } => (Vec3::ZERO, direction, None, None),
        LightKind::Point { position, falloff } => (position, Vec3::ZERO, Some(falloff), None),
        LightKind::Spot {
            position,
            direction,
            falloff,
            edge,
        } => (position, direction, Some(falloff), Some(edge)),
    };
    let direction = direction.normalize_or_zero();
    let f = match falloff {
        Some(Falloff::Lecture(a) | Falloff::Clamped(a) | Falloff::Horner(a)) => {
            [a.constant, a.linear, a.quadratic, 0.0]
        }
        Some(
            Falloff::Linear { range }
            | Falloff::WindowedInverseSquare { range }
            | Falloff::GltfRange { range },
        ) => [0.0, 0.0, 0.0, range],
        None => [0.0; 4],
    };
    let e = match edge {
        Some(Edge::Hard(c) | Edge::LectureSoft(c) | Edge::StableSoft(c)) => {
            [c.cos_cutoff, c.one_minus_cos, c.scale, c.offset]
        }
        Some(Edge::SmoothCone(c)) => [0.0, 0.0, c.scale, c.offset],
        None => [0.0; 4],
    };
    [
        [l.colour.x, l.colour.y, l.colour.z, l.ambient_intensity],
        [position.x, position.y, position.z, l.diffuse_intensity],
        [direction.x, direction.y, direction.z, 0.0],
        f,
        e,
    ]
}

/// All lights of a scene, in order.
pub fn scene_light_words(scene: &Scene) -> Vec<[f32; 4]> {
    scene.lights.iter().flat_map(light_words).collect()
}

fn geometry_fns(g: Geometry) -> (&'static str, &'static str) {
    match g {
        Geometry::Lecture => ("lecture_distance", "lecture_direction"),
        Geometry::Stable => ("stable_distance", "stable_direction"),
    }
}

fn falloff_call(f: &Falloff, d: &str, w3: &str) -> (&'static str, String) {
    match f {
        Falloff::Lecture(_) => (
            "attenuation",
            format!("attenuation({d}, {w3}.x, {w3}.y, {w3}.z)"),
        ),
        Falloff::Clamped(_) => (
            "attenuation_clamped",
            format!("attenuation_clamped({d}, {w3}.x, {w3}.y, {w3}.z)"),
        ),
        Falloff::Horner(_) => (
            "attenuation_horner",
            format!("attenuation_horner({d}, {w3}.x, {w3}.y, {w3}.z)"),
        ),
        Falloff::Linear { .. } => ("linear_falloff", format!("linear_falloff({d}, {w3}.w)")),
        Falloff::WindowedInverseSquare { .. } => (
            "inverse_square_windowed",
            format!("inverse_square_windowed({d}, {w3}.w)"),
        ),
        Falloff::GltfRange { .. } => (
            "gltf_range_attenuation",
            format!("gltf_range_attenuation({d}, {w3}.w)"),
        ),
    }
}

fn edge_call(e: &Edge, ray: &str, dir: &str, w4: &str) -> (&'static [&'static str], String) {
    match e {
        Edge::Hard(_) => (
            &["hard_cutoff", "angle_to_fragment"],
            format!("hard_cutoff(angle_to_fragment({ray}, {dir}), {w4}.x)"),
        ),
        Edge::LectureSoft(_) => (
            &["lecture_spot_edge", "angle_to_fragment"],
            format!("lecture_spot_edge(angle_to_fragment({ray}, {dir}), {w4}.x)"),
        ),
        Edge::StableSoft(_) => (
            &["stable_spot_edge"],
            format!("stable_spot_edge({ray}, {dir}, {w4}.y, {w4}.z)"),
        ),
        Edge::SmoothCone(_) => (
            &["smooth_cone", "angle_to_fragment"],
            format!("smooth_cone(angle_to_fragment({ray}, {dir}), {w4}.z, {w4}.w)"),
        ),
    }
}

/// The bindings and entry points every scene shader has: the G-buffer at
/// binding 0, the light words at 1, the frame uniform (eye and shininess,
/// specular intensity and width) at 2; a full-screen triangle; a fragment
/// entry writing the linear colour to two targets (float and sRGB).
pub(crate) fn entry_prelude() -> &'static str {
    "
@group(0) @binding(0) var<storage, read> entry_gbuffer: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read> entry_lights: array<vec4<f32>>;
@group(0) @binding(2) var<uniform> entry_frame: array<vec4<f32>, 2>;

struct EntryOut {
    @location(0) linear: vec4<f32>,
    @location(1) view: vec4<f32>,
}

// A triangle that covers the screen: vertices (-1, 1), (3, 1), (-1, -3).
@vertex
fn entry_vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let x = f32((i << 1u) & 2u);
    let y = f32(i & 2u);
    return vec4<f32>(x * 2.0 - 1.0, 1.0 - y * 2.0, 0.0, 1.0);
}
"
}

/// The fragment entry's head: the pixel's G-buffer texel, background black.
/// Its locals are `p`, `n`, `albedo` and `eye` (and `width`, `g`, `g0`,
/// `frag`), each after `local`: a scene's own bodies name them plainly; a
/// user model's shader prefixes them with `entry_`, which no name of the
/// model may start with ([`reserved_name`]).
fn fragment_head(local: &str) -> String {
    format!(
        "
@fragment
fn entry_fs(@builtin(position) {local}frag: vec4<f32>) -> EntryOut {{
    let {local}width = u32(entry_frame[1].y);
    let {local}g = (u32({local}frag.y) * {local}width + u32({local}frag.x)) * 3u;
    let {local}g0 = entry_gbuffer[{local}g];
    if {local}g0.w == 0.0 {{
        return EntryOut(vec4<f32>(0.0, 0.0, 0.0, 1.0), vec4<f32>(0.0, 0.0, 0.0, 1.0));
    }}
    let {local}p = {local}g0.xyz;
    let {local}n = entry_gbuffer[{local}g + 1u].xyz;
    let {local}albedo = entry_gbuffer[{local}g + 2u].xyz;
    let {local}eye = entry_frame[0].xyz;
"
    )
}

fn fragment_tail(local: &str, colour: &str) -> String {
    format!(
        "    let {local}c = {colour};\n    return EntryOut(vec4<f32>({local}c, 1.0), vec4<f32>({local}c, 1.0));\n}}\n"
    )
}

/// The first name in `model_wgsl` (comments aside) that the scene shader
/// keeps for itself: `EntryOut`, or one that starts with `entry_` (its
/// bindings, entry points and the fragment entry's locals).
pub(crate) fn reserved_name(model_wgsl: &str) -> Option<String> {
    let mut code = String::with_capacity(model_wgsl.len());
    let mut rest = model_wgsl;
    while !rest.is_empty() {
        match (rest.find("//"), rest.find("/*")) {
            (Some(l), b) if b.is_none_or(|b| l < b) => {
                code.push_str(&rest[..l]);
                // A line comment ends at any of WGSL's line breaks, as in
                // naga's lexer (not only at `\n`).
                let breaks = [
                    '\n', '\r', '\u{b}', '\u{c}', '\u{85}', '\u{2028}', '\u{2029}',
                ];
                rest = rest[l..].find(breaks).map_or("", |e| &rest[l + e..]);
            }
            (_, Some(b)) => {
                code.push_str(&rest[..b]);
                rest = rest[b + 2..]
                    .find("*/")
                    .map_or("", |e| &rest[b + 2 + e + 2..]);
            }
            _ => {
                code.push_str(rest);
                rest = "";
            }
        }
    }
    code.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .find(|w| *w == "EntryOut" || w.starts_with("entry_"))
        .map(str::to_string)
}

/// Lights in a row with the same choices this many or more share a loop.
pub const LOOP_MIN: usize = 2;

/// Whether two lights make the same calls (their parameters aside).
fn same_choices(a: &Light, b: &Light) -> bool {
    use std::mem::discriminant as d;
    let kinds = match (&a.kind, &b.kind) {
        (LightKind::Directional { .. }, LightKind::Directional { .. }) => true,
        (LightKind::Point { falloff: fa, .. }, LightKind::Point { falloff: fb, .. }) => {
            d(fa) == d(fb)
        }
        (
            LightKind::Spot {
                falloff: fa,
                edge: ea,
                ..
            },
            LightKind::Spot {
                falloff: fb,
                edge: eb,
                ..
            },
        ) => d(fa) == d(fb) && d(ea) == d(eb),
        _ => false,
    };
    kinds && a.terms == b.terms && a.geometry == b.geometry
}

/// One light's calls; `w(i)` is its `i`th parameter word, `sfx` keeps the
/// names of written-out lights apart.
fn light_code(
    l: &Light,
    w: &dyn Fn(usize) -> String,
    sfx: &str,
    used: &mut Vec<&'static str>,
) -> String {
    let ai = if l.terms.ambient {
        format!("{}.w", w(0))
    } else {
        "0.0f".into()
    };
    let di = if l.terms.diffuse {
        format!("{}.w", w(1))
    } else {
        "0.0f".into()
    };
    let mat = if l.terms.specular {
        "mat"
    } else {
        "mat_nospec"
    };
    let to_eye = format!("to_eye_{}", geom_tag(l.geometry));
    let (distf, dirf) = geometry_fns(l.geometry);
    match &l.kind {
        LightKind::Directional { .. } => {
            used.push("scene_directional");
            format!(
                "    total = total + scene_directional({}.xyz, {ai}, {di}, {}.xyz, {mat}, n, {to_eye});\n",
                w(0),
                w(2)
            )
        }
        LightKind::Point { falloff, .. } => {
            used.extend([distf, dirf, "scene_light"]);
            let (ff, call) = falloff_call(falloff, &format!("d{sfx}"), &w(3));
            used.push(ff);
            format!(
                "    let d{sfx} = {distf}({pos}.xyz, p);\n    let l{sfx} = {dirf}({pos}.xyz, p);\n    let f{sfx} = {call};\n    \
                 total = total + scene_light({c}.xyz, {ai}, {di}, l{sfx}, {mat}, n, {to_eye}, f{sfx}, 1.0f);\n",
                pos = w(1),
                c = w(0)
            )
        }
        LightKind::Spot { falloff, edge, .. } => {
            used.extend([distf, dirf, "scene_light"]);
            let (ef, ecall) =
                edge_call(edge, &format!("ray{sfx}"), &format!("{}.xyz", w(2)), &w(4));
            used.extend(ef.iter().copied());
            let (ff, fcall) = falloff_call(falloff, &format!("d{sfx}"), &w(3));
            used.push(ff);
            format!(
                "    let ray{sfx} = {dirf}(p, {pos}.xyz);\n    let e{sfx} = {ecall};\n    if e{sfx} > 0.0f {{\n        \
                 let d{sfx} = {distf}({pos}.xyz, p);\n        let l{sfx} = {dirf}({pos}.xyz, p);\n        let f{sfx} = {fcall};\n        \
                 total = total + scene_light({c}.xyz, {ai}, {di}, l{sfx}, {mat}, n, {to_eye}, f{sfx}, e{sfx});\n    }}\n",
                pos = w(1),
                c = w(0)
            )
        }
    }
}

/// At most how many groups of calls a specialised shader writes out (a
/// loop over a run of equal lights is one, a light on its own one): about
/// 300 bytes of WGSL each, so 4096 is a shader of about a megabyte, past
/// which drivers compile for a long time.
pub const MAX_SHADER_BLOCKS: usize = 4096;

/// How many groups of calls [`scene_body`] writes out for `scene`.
pub(crate) fn shader_blocks(scene: &Scene, loop_min: usize) -> usize {
    let (mut k, mut blocks) = (0, 0usize);
    while k < scene.lights.len() {
        let mut end = k + 1;
        while end < scene.lights.len() && same_choices(&scene.lights[k], &scene.lights[end]) {
            end += 1;
        }
        blocks += if end - k >= loop_min { 1 } else { end - k };
        k = end;
    }
    blocks
}

/// The body of a scene's fragment shader and the model items it calls: one
/// group of calls per light, in the scene's order, each with the formulas
/// the light chose; switched-off terms are constant zeros.
pub(crate) fn scene_body(scene: &Scene, loop_min: usize) -> (String, Vec<&'static str>) {
    let mut used: Vec<&'static str> = vec!["surface_colour", "Material"];
    let mut body = String::new();
    let spec_on = scene.lights.iter().any(|l| l.terms.specular);
    let spec_off = scene.lights.iter().any(|l| !l.terms.specular);
    if spec_on {
        body.push_str(&material_decl("mat", "entry_frame[1].x"));
    }
    if spec_off {
        body.push_str(&material_decl("mat_nospec", "0.0f"));
    }
    for g in [Geometry::Lecture, Geometry::Stable] {
        if scene.lights.iter().any(|l| l.geometry == g) {
            let (_, dirf) = geometry_fns(g);
            used.push(dirf);
            body.push_str(&format!(
                "    let to_eye_{} = {dirf}(eye, p);\n",
                geom_tag(g)
            ));
        }
    }
    body.push_str("    var total = vec3<f32>(0.0f);\n");
    // Runs of lights with the same choices share one loop with constant
    // bounds (the shader's size then does not grow with their number);
    // a light on its own is written out.
    let mut k = 0;
    while k < scene.lights.len() {
        let l = &scene.lights[k];
        let mut end = k + 1;
        while end < scene.lights.len() && same_choices(l, &scene.lights[end]) {
            end += 1;
        }
        if end - k >= loop_min {
            body.push_str(&format!(
                "    // lights {k}..{end}: {}\n    for (var k = {k}u; k < {end}u; k = k + 1u) {{\n        let b = k * {WORDS_PER_LIGHT}u;\n",
                describe_light(l)
            ));
            let w = |i: usize| format!("entry_lights[b + {i}u]");
            let code = light_code(l, &w, "", &mut used);
            for line in code.lines() {
                body.push_str("    ");
                body.push_str(line);
                body.push('\n');
            }
            body.push_str("    }\n");
        } else {
            for (j, l) in scene.lights.iter().enumerate().take(end).skip(k) {
                let b = j * WORDS_PER_LIGHT;
                let w = |i: usize| format!("entry_lights[{}u]", b + i);
                body.push_str(&format!("    // light {j}: {}\n", describe_light(l)));
                body.push_str(&light_code(l, &w, &format!("_{j}"), &mut used));
            }
        }
        k = end;
    }
    used.sort_unstable();
    used.dedup();
    (body, used)
}

fn geom_tag(g: Geometry) -> &'static str {
    match g {
        Geometry::Lecture => "lecture",
        Geometry::Stable => "stable",
    }
}

/// A one-line description of a light's choices, for shader comments and reports.
pub fn describe_light(l: &Light) -> String {
    let falloff = |f: &Falloff| match f {
        Falloff::Lecture(_) => "lecture attenuation",
        Falloff::Clamped(_) => "clamped attenuation",
        Falloff::Horner(_) => "Horner attenuation",
        Falloff::Linear { .. } => "linear drop-off",
        Falloff::WindowedInverseSquare { .. } => "windowed inverse square",
        Falloff::GltfRange { .. } => "glTF range",
    };
    let edge = |e: &Edge| match e {
        Edge::Hard(_) => "hard cut-off",
        Edge::LectureSoft(_) => "lecture soft edge",
        Edge::StableSoft(_) => "stable soft edge",
        Edge::SmoothCone(_) => "smooth cone",
    };
    let kind = match &l.kind {
        LightKind::Directional { .. } => "directional".to_string(),
        LightKind::Point { falloff: f, .. } => format!("point, {}", falloff(f)),
        LightKind::Spot {
            falloff: f,
            edge: e,
            ..
        } => format!("spot, {}, {}", falloff(f), edge(e)),
    };
    let t = l.terms;
    format!(
        "{kind}, {} geometry, terms:{}{}{}",
        geom_tag(l.geometry),
        if t.ambient { " ambient" } else { "" },
        if t.diffuse { " diffuse" } else { "" },
        if t.specular { " specular" } else { "" }
    )
}

/// The scene's fragment shader: the model items its lights use (through the
/// item table, with their dependencies), the bindings and the entry points.
/// `loop_min`: runs of at least this many equal lights share a loop
/// ([`LOOP_MIN`]; `usize::MAX` writes every light out).
pub(crate) fn scene_wgsl(scene: &Scene, loop_min: usize) -> Result<String, crate::SelectError> {
    let (body, used) = scene_body(scene, loop_min);
    let model = crate::select(crate::light::ITEMS, &used)?;
    // The scene's name is user text: only its printable characters go into
    // the comment (a WGSL line break would end it).
    let name: String = scene
        .name
        .chars()
        .map(|c| {
            if c.is_control() || matches!(c, '\u{2028}' | '\u{2029}') {
                ' '
            } else {
                c
            }
        })
        .collect();
    Ok(format!(
        "// Shader of scene `{}`: {} light(s), specialised.\n{model}\n{}{}{body}{}",
        name,
        scene.lights.len(),
        entry_prelude(),
        fragment_head(""),
        fragment_tail("", "surface_colour(albedo, total)")
    ))
}

/// Codes of a light for the general shader: `[kind, falloff, edge, bits]`,
/// kind 0 directional, 1 point, 2 spot; falloff 0 lecture, 1 clamped, 2
/// Horner, 3 linear, 4 windowed inverse square, 5 glTF range; edge 0 hard,
/// 1 lecture soft, 2 stable soft, 3 smooth cone; bits: 1 stable geometry,
/// 16 ambient, 32 diffuse, 64 specular.
pub fn light_codes(l: &Light) -> [u32; 4] {
    let falloff = |f: &Falloff| match f {
        Falloff::Lecture(_) => 0,
        Falloff::Clamped(_) => 1,
        Falloff::Horner(_) => 2,
        Falloff::Linear { .. } => 3,
        Falloff::WindowedInverseSquare { .. } => 4,
        Falloff::GltfRange { .. } => 5,
    };
    let edge = |e: &Edge| match e {
        Edge::Hard(_) => 0,
        Edge::LectureSoft(_) => 1,
        Edge::StableSoft(_) => 2,
        Edge::SmoothCone(_) => 3,
    };
    let (kind, f, e) = match &l.kind {
        LightKind::Directional { .. } => (0, 0, 0),
        LightKind::Point { falloff: f, .. } => (1, falloff(f), 0),
        LightKind::Spot {
            falloff: f,
            edge: e,
            ..
        } => (2, falloff(f), edge(e)),
    };
    let t = l.terms;
    let bits = (l.geometry == Geometry::Stable) as u32
        | (t.ambient as u32) << 4
        | (t.diffuse as u32) << 5
        | (t.specular as u32) << 6;
    [kind, f, e, bits]
}

/// Every item any light of any scene may call, for the general shader.
const GENERAL_ITEMS: [&str; 20] = [
    "surface_colour",
    "Material",
    "lecture_distance",
    "lecture_direction",
    "stable_distance",
    "stable_direction",
    "scene_light",
    "scene_directional",
    "attenuation",
    "attenuation_clamped",
    "attenuation_horner",
    "linear_falloff",
    "inverse_square_windowed",
    "gltf_range_attenuation",
    "hard_cutoff",
    "angle_to_fragment",
    "lecture_spot_edge",
    "stable_spot_edge",
    "smooth_cone",
    "spot_fade",
];

/// A `Material` variable with the frame's shininess, its fields assigned
/// one by one: the WGSL struct has padding members (its natural layout is its
/// GPU layout), which a constructor call would have to name.
fn material_decl(name: &str, specular_intensity: &str) -> String {
    format!(
        "    var {name}: Material;\n    {name}.specular_intensity = {specular_intensity};\n    \
         {name}.shininess = entry_frame[0].w;\n"
    )
}

/// The general shader (an über-shader, the baseline engines ship): every
/// light kind and formula, chosen per light at run time from the codes at
/// binding 3, the light count from the buffer's length. It makes the same
/// calls as a specialised shader, in the same order, for each light.
pub(crate) fn general_wgsl() -> Result<String, crate::SelectError> {
    let model = crate::select(crate::light::ITEMS, &GENERAL_ITEMS)?;
    let body = material_decl("mat", "entry_frame[1].x")
        + &material_decl("mat_nospec", "0.0f")
        + "    let to_eye_lecture = lecture_direction(eye, p);
    let to_eye_stable = stable_direction(eye, p);
    var total = vec3<f32>(0.0f);
    let count = arrayLength(&entry_codes);
    for (var k = 0u; k < count; k = k + 1u) {
        let code = entry_codes[k];
        let b = k * 5u;
        let w0 = entry_lights[b];
        let w1 = entry_lights[b + 1u];
        let w2 = entry_lights[b + 2u];
        let w3 = entry_lights[b + 3u];
        let w4 = entry_lights[b + 4u];
        let stable = (code.w & 1u) != 0u;
        let ai = select(0.0f, w0.w, (code.w & 16u) != 0u);
        let di = select(0.0f, w1.w, (code.w & 32u) != 0u);
        var mt = mat_nospec;
        if (code.w & 64u) != 0u {
            mt = mat;
        }
        var to_eye = to_eye_lecture;
        if stable {
            to_eye = to_eye_stable;
        }
        if code.x == 0u {
            total = total + scene_directional(w0.xyz, ai, di, w2.xyz, mt, n, to_eye);
            continue;
        }
        var edge = 1.0f;
        if code.x == 2u {
            var ray: vec3<f32>;
            if stable {
                ray = stable_direction(p, w1.xyz);
            } else {
                ray = lecture_direction(p, w1.xyz);
            }
            switch code.z {
                case 0u: {
                    edge = hard_cutoff(angle_to_fragment(ray, w2.xyz), w4.x);
                }
                case 1u: {
                    edge = lecture_spot_edge(angle_to_fragment(ray, w2.xyz), w4.x);
                }
                case 2u: {
                    edge = stable_spot_edge(ray, w2.xyz, w4.y, w4.z);
                }
                default: {
                    edge = smooth_cone(angle_to_fragment(ray, w2.xyz), w4.z, w4.w);
                }
            }
            if !(edge > 0.0f) {
                continue;
            }
        }
        var d: f32;
        var l: vec3<f32>;
        if stable {
            d = stable_distance(w1.xyz, p);
            l = stable_direction(w1.xyz, p);
        } else {
            d = lecture_distance(w1.xyz, p);
            l = lecture_direction(w1.xyz, p);
        }
        var f: f32;
        switch code.y {
            case 0u: {
                f = attenuation(d, w3.x, w3.y, w3.z);
            }
            case 1u: {
                f = attenuation_clamped(d, w3.x, w3.y, w3.z);
            }
            case 2u: {
                f = attenuation_horner(d, w3.x, w3.y, w3.z);
            }
            case 3u: {
                f = linear_falloff(d, w3.w);
            }
            case 4u: {
                f = inverse_square_windowed(d, w3.w);
            }
            default: {
                f = gltf_range_attenuation(d, w3.w);
            }
        }
        total = total + scene_light(w0.xyz, ai, di, l, mt, n, to_eye, f, edge);
    }
";
    Ok(format!(
        "// General shader: every light kind and formula, chosen per light at run time.\n{model}\n{}\n@group(0) @binding(3) var<storage, read> entry_codes: array<vec4<u32>>;\n{}{body}{}",
        entry_prelude(),
        fragment_head(""),
        fragment_tail("", "surface_colour(albedo, total)")
    ))
}

/// The fragment shader for a user model's shading function `wgsl_name`,
/// which takes `(position, normal, albedo, eye)` and returns the colour.
pub(crate) fn model_wgsl(model_wgsl: &str, wgsl_name: &str) -> String {
    format!(
        "{model_wgsl}\n{}{}{}",
        entry_prelude(),
        fragment_head("entry_"),
        fragment_tail(
            "entry_",
            &format!("{wgsl_name}(entry_p, entry_n, entry_albedo, entry_eye)")
        )
    )
}

/// The CPU side of [`scene_body`]: the same calls in the same order, in
/// the world of one twin of the model (f32, f64 or the error bounds).
macro_rules! scene_eval {
    ($name:ident, $($m:ident)::+, $V:ty, $s:expr, $v:expr) => {
        // `total = total + x`, as the shader writes it.
        #[allow(clippy::assign_op_pattern)]
        pub(crate) fn $name(
            scene: &Scene,
            words: &[[f32; 4]],
            t: &Texel,
            eye: Vec3,
            material: &SurfaceMaterial,
        ) -> $V {
            use $($m)::+ as m;
            let s = $s;
            let v = $v;
            let p = v(t.position);
            let n = v(t.normal);
            let e = v(eye);
            let mat = m::Material {
                specular_intensity: s(material.specular_intensity),
                shininess: s(material.shininess),
            };
            let mat_nospec = m::Material {
                specular_intensity: s(0.0),
                shininess: s(material.shininess),
            };
            // As the shader: only the eye directions some light uses.
            let uses = |g| scene.lights.iter().any(|l| l.geometry == g);
            let to_eye_lecture = uses(Geometry::Lecture).then(|| m::lecture_direction(e, p));
            let to_eye_stable = uses(Geometry::Stable).then(|| m::stable_direction(e, p));
            let mut total = v(Vec3::ZERO);
            for (k, l) in scene.lights.iter().enumerate() {
                let w = &words[k * WORDS_PER_LIGHT..(k + 1) * WORDS_PER_LIGHT];
                let xyz = |i: usize| v(Vec3::new(w[i][0], w[i][1], w[i][2]));
                let ai = if l.terms.ambient { s(w[0][3]) } else { s(0.0) };
                let di = if l.terms.diffuse { s(w[1][3]) } else { s(0.0) };
                let mt = if l.terms.specular { mat } else { mat_nospec };
                let to_eye = match l.geometry {
                    Geometry::Lecture => to_eye_lecture,
                    Geometry::Stable => to_eye_stable,
                }
                .unwrap_or(v(Vec3::ZERO));
                let dist = |a, b| match l.geometry {
                    Geometry::Lecture => m::lecture_distance(a, b),
                    Geometry::Stable => m::stable_distance(a, b),
                };
                let dir = |a, b| match l.geometry {
                    Geometry::Lecture => m::lecture_direction(a, b),
                    Geometry::Stable => m::stable_direction(a, b),
                };
                let fall = |f: &Falloff, d| match f {
                    Falloff::Lecture(_) => m::attenuation(d, s(w[3][0]), s(w[3][1]), s(w[3][2])),
                    Falloff::Clamped(_) => m::attenuation_clamped(d, s(w[3][0]), s(w[3][1]), s(w[3][2])),
                    Falloff::Horner(_) => m::attenuation_horner(d, s(w[3][0]), s(w[3][1]), s(w[3][2])),
                    Falloff::Linear { .. } => m::linear_falloff(d, s(w[3][3])),
                    Falloff::WindowedInverseSquare { .. } => m::inverse_square_windowed(d, s(w[3][3])),
                    Falloff::GltfRange { .. } => m::gltf_range_attenuation(d, s(w[3][3])),
                };
                match &l.kind {
                    LightKind::Directional { .. } => {
                        total = total + m::scene_directional(xyz(0), ai, di, xyz(2), mt, n, to_eye);
                    }
                    LightKind::Point { falloff, .. } => {
                        let d = dist(xyz(1), p);
                        let tl = dir(xyz(1), p);
                        let f = fall(falloff, d);
                        total = total + m::scene_light(xyz(0), ai, di, tl, mt, n, to_eye, f, s(1.0));
                    }
                    LightKind::Spot { falloff, edge, .. } => {
                        let ray = dir(p, xyz(1));
                        let sd = xyz(2);
                        let ed = match edge {
                            Edge::Hard(_) => m::hard_cutoff(m::angle_to_fragment(ray, sd), s(w[4][0])),
                            Edge::LectureSoft(_) => {
                                m::lecture_spot_edge(m::angle_to_fragment(ray, sd), s(w[4][0]))
                            }
                            Edge::StableSoft(_) => m::stable_spot_edge(ray, sd, s(w[4][1]), s(w[4][2])),
                            Edge::SmoothCone(_) => {
                                m::smooth_cone(m::angle_to_fragment(ray, sd), s(w[4][2]), s(w[4][3]))
                            }
                        };
                        if ed > s(0.0) {
                            let d = dist(xyz(1), p);
                            let tl = dir(xyz(1), p);
                            let f = fall(falloff, d);
                            total = total + m::scene_light(xyz(0), ai, di, tl, mt, n, to_eye, f, ed);
                        }
                    }
                }
            }
            m::surface_colour(v(t.albedo), total)
        }
    };
}

scene_eval!(shade_f32, crate::light, Vec3, |x: f32| x, |x: Vec3| x);
scene_eval!(
    shade_f64,
    crate::light::f64,
    crate::glam::DVec3,
    |x: f32| x as f64,
    |x: Vec3| x.as_dvec3()
);
scene_eval!(
    shade_bound,
    crate::light::__bound,
    crate::bound::BVec3,
    crate::bound::B::input,
    crate::bound::BVec3::input
);

#[cfg(test)]
mod tests {
    use super::reserved_name;

    #[test]
    fn reserved_names_are_found_in_code_and_not_in_comments() {
        assert_eq!(reserved_name("fn entry_fs() {}"), Some("entry_fs".into()));
        assert_eq!(
            reserved_name("struct EntryOut { x: f32 }"),
            Some("EntryOut".into())
        );
        assert_eq!(reserved_name("// entry_fs\n/* EntryOut */ fn f() {}"), None);
        assert_eq!(reserved_name("fn entryway() {} // ends in a comment"), None);
        assert_eq!(reserved_name("/* open comment entry_x"), None);
        // A line comment ends at every WGSL line break, as naga reads it.
        for br in ["\r", "\u{b}", "\u{c}", "\u{85}", "\u{2028}", "\u{2029}"] {
            assert_eq!(
                reserved_name(&format!("// a comment{br}fn entry_x() {{}}")),
                Some("entry_x".into()),
                "{br:?}"
            );
        }
        // The scene shaders' own model passes.
        assert_eq!(reserved_name(crate::light::WGSL), None);
    }
}
