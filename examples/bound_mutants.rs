//! Mutation testing of the GPU bounds: can a wrong shader hide inside them?
//!
//! ```text
//! cargo run --release -p lighting-examples --example bound_mutants [-- N]
//! ```
//!
//! Each function of lighting-core's light model has its WGSL mutated, one
//! change at a time, in its own body: an arithmetic operator swapped (`+`
//! and `-`, `*` and `/`), a comparison made strict or loose, a builtin
//! replaced by its sibling (`min`/`max`, `floor`/`ceil`, `sqrt` by
//! `inverseSqrt`, ...), a literal scaled by 1 + 2^-6. Every mutant that naga
//! accepts runs on the GPU over the function's typical, stiff and extreme
//! domains (N inputs each, default 200) and its outputs are held to the
//! derived bounds (`parity::check_outputs`). A mutant is caught when some
//! bounded lane lies outside its bound; an escaped mutant is listed with
//! why: no output changed on these inputs (equivalent here), or every
//! change stayed inside a bound or on a lane the analysis does not bound.
//! Writes `target/bound-mutants/report.md`.

use std::fmt::Write as _;

use indicatif::{ProgressBar, ProgressStyle};
use lighting_core::domains::Domain;
use lighting_core::gpu::GpuContext;
use lighting_core::light::kernels as k;
use lighting_core::parity;
use lighting_core::scene::validate_wgsl;
use lighting_core::{GpuArgs, GpuValue, KernelRef};

/// The byte range of the body of `fn name(` in `shader`, braces excluded.
fn body_of(shader: &str, name: &str) -> Option<(usize, usize)> {
    let start = shader.find(&format!("\nfn {name}("))?;
    let open = start + shader[start..].find('{')?;
    let mut depth = 0;
    for (i, c) in shader[open..].char_indices() {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some((open + 1, open + i));
                }
            }
            _ => {}
        }
    }
    None
}

/// One mutation: what it does, and the body it gives.
struct Mutant {
    what: String,
    body: String,
}

const OPERATORS: [(&str, &str); 10] = [
    (" + ", " - "),
    (" - ", " + "),
    (" * ", " / "),
    (" / ", " * "),
    (" < ", " <= "),
    (" <= ", " < "),
    (" > ", " >= "),
    (" >= ", " > "),
    (" && ", " || "),
    (" || ", " && "),
];

const BUILTINS: [(&str, &str); 10] = [
    ("min(", "max("),
    ("max(", "min("),
    ("floor(", "ceil("),
    ("ceil(", "floor("),
    ("sqrt(", "inverseSqrt("),
    ("exp(", "exp2("),
    ("exp2(", "exp("),
    ("log(", "log2("),
    ("sin(", "cos("),
    ("cos(", "sin("),
];

/// Whether the byte before `i` ends an identifier (so `max(` inside
/// `rs_max(` is not a builtin call).
fn at_word_start(body: &str, i: usize) -> bool {
    i == 0 || !body.as_bytes()[i - 1].is_ascii_alphanumeric() && body.as_bytes()[i - 1] != b'_'
}

fn mutants(body: &str) -> Vec<Mutant> {
    let mut out = Vec::new();
    let context = |i: usize| {
        let a = body[..i].rfind('\n').map_or(0, |p| p + 1);
        let b = body[i..].find('\n').map_or(body.len(), |p| i + p);
        body[a..b].trim().to_string()
    };
    for (from, to) in OPERATORS {
        for (i, _) in body.match_indices(from) {
            let mut m = body.to_string();
            m.replace_range(i..i + from.len(), to);
            out.push(Mutant {
                what: format!("`{}` -> `{}` in `{}`", from.trim(), to.trim(), context(i)),
                body: m,
            });
        }
    }
    for (from, to) in BUILTINS {
        for (i, _) in body.match_indices(from) {
            if !at_word_start(body, i) {
                continue;
            }
            let mut m = body.to_string();
            m.replace_range(i..i + from.len(), to);
            out.push(Mutant {
                what: format!("`{from}` -> `{to}` in `{}`", context(i)),
                body: m,
            });
        }
    }
    // Decimal f32 literals (`0.5f`, `1e-4f`): scaled by 1 + 2^-6.
    let bytes = body.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit() && at_word_start(body, i);
        if !starts {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < bytes.len()
            && (bytes[j].is_ascii_digit()
                || bytes[j] == b'.'
                || bytes[j] == b'e'
                || (bytes[j] == b'-' && j > i && bytes[j - 1] == b'e'))
        {
            j += 1;
        }
        if j < bytes.len() && bytes[j] == b'f' {
            if let Ok(v) = body[i..j].parse::<f32>() {
                if v != 0.0 {
                    let scaled = v * (1.0 + 1.0 / 64.0);
                    let mut m = body.to_string();
                    m.replace_range(i..=j, &format!("{scaled:e}f"));
                    out.push(Mutant {
                        what: format!("`{}f` -> `{scaled:e}f` in `{}`", &body[i..j], context(i)),
                        body: m,
                    });
                }
            }
        }
        i = j.max(i + 1);
    }
    out
}

/// How one mutant fared.
enum Fate {
    Invalid,
    Caught,
    Equivalent,
    Inside,
}

#[derive(Default)]
struct Tally {
    mutants: usize,
    invalid: usize,
    caught: usize,
    escaped: Vec<String>,
}

/// Runs `shader` in place of the kernel's own over every domain's inputs.
fn fate<K: KernelRef + Copy>(
    ctx: &GpuContext,
    kernel: K,
    shader: String,
    inputs: &[Vec<K::Args>],
    originals: &[Vec<u32>],
) -> Fate {
    if validate_wgsl(&shader).is_err() {
        return Fate::Invalid;
    }
    let shader: &'static str = Box::leak(shader.into_boxed_str());
    let words_out = <K::Out as GpuValue>::WORDS;
    let mut changed = false;
    for (args, original) in inputs.iter().zip(originals) {
        let Ok(out) = run(ctx, kernel, shader, args) else {
            return Fate::Invalid;
        };
        changed |= &out != original;
        let outs: Vec<K::Out> = out
            .chunks_exact(words_out.max(1))
            .map(K::Out::read_words)
            .collect();
        let r = parity::check_outputs("mutant", kernel, args, &outs).expect("the twins");
        if r.cpu_vs_gpu.outside_bound + r.gpu_vs_f64.outside_bound > 0 {
            return Fate::Caught;
        }
    }
    if changed {
        Fate::Inside
    } else {
        Fate::Equivalent
    }
}

/// `shader` in place of the kernel's own, over `args`: the output words.
fn run<K: KernelRef>(
    ctx: &GpuContext,
    kernel: K,
    shader: &'static str,
    args: &[K::Args],
) -> Result<Vec<u32>, lighting_core::gpu::GpuError> {
    let info = kernel.info();
    let mut words = Vec::new();
    for a in args {
        a.write_words(&mut words);
    }
    let words_in = words.len() / args.len().max(1);
    ctx.run_words(
        info.name,
        shader,
        info.entry,
        &words,
        args.len(),
        words_in,
        <K::Out as GpuValue>::WORDS,
    )
}

/// The kernel's own outputs, as words; its bounds hold on this adapter.
fn original<K: KernelRef + Copy>(ctx: &GpuContext, kernel: K, args: &[K::Args]) -> Vec<u32> {
    let shader: &'static str = Box::leak(kernel.info().shader().into_boxed_str());
    let words_out = <K::Out as GpuValue>::WORDS;
    let out = run(ctx, kernel, shader, args).expect("the kernel itself runs");
    let outs: Vec<K::Out> = out
        .chunks_exact(words_out.max(1))
        .map(K::Out::read_words)
        .collect();
    let r = parity::check_outputs("original", kernel, args, &outs).expect("the twins");
    assert!(
        r.within_bounds(),
        "the unmutated {} is outside its bounds: {}",
        kernel.info().name,
        r.failure_message()
    );
    out
}

fn main() {
    lighting_examples::quiet_mesa();
    let n: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("N: a number of inputs per domain"))
        .unwrap_or(200);
    let ctx = GpuContext::new().expect("a GPU adapter");
    let adapter = ctx.adapter_name();
    let mut total = Tally::default();
    let mut rows = String::new();
    let bar = ProgressBar::new(lighting_core::domains::LIGHT_KERNELS as u64).with_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} {msg}").expect("a progress template"),
    );
    macro_rules! all {
        ($( $kernel:ident => $gen:path ),* $(,)?) => {
            $({
                let kernel = k::$kernel;
                let info = kernel.info();
                bar.set_message(info.name);
                let shader = info.shader();
                let inputs: Vec<_> = Domain::ALL.iter().map(|&d| $gen(d, n)).collect();
                let originals: Vec<Vec<u32>> =
                    inputs.iter().map(|args| original(&ctx, kernel, args)).collect();
                let mut t = Tally::default();
                if let Some((a, b)) = body_of(&shader, info.name) {
                    for m in mutants(&shader[a..b]) {
                        let text = format!("{}{}{}", &shader[..a], m.body, &shader[b..]);
                        t.mutants += 1;
                        match fate(&ctx, kernel, text, &inputs, &originals) {
                            Fate::Invalid => t.invalid += 1,
                            Fate::Caught => t.caught += 1,
                            Fate::Equivalent => t.escaped.push(format!("{}: {} (no output changed on these inputs)", info.name, m.what)),
                            Fate::Inside => t.escaped.push(format!("{}: {} (every change inside a bound or on a lane not bounded)", info.name, m.what)),
                        }
                    }
                }
                let run = t.mutants - t.invalid;
                let _ = writeln!(rows, "| `{}` | {} | {} | {} | {} |", info.name, t.mutants, run, t.caught, run - t.caught);
                total.mutants += t.mutants;
                total.invalid += t.invalid;
                total.caught += t.caught;
                total.escaped.extend(t.escaped);
                bar.inc(1);
            })*
        };
    }
    lighting_core::with_light_kernels!(all!());
    bar.finish_and_clear();
    let run = total.mutants - total.invalid;
    let mut md = format!(
        "Adapter: {adapter}; {n} inputs per domain, 3 domains.\n\n\
         {} of {run} mutants caught ({} made, {} refused by naga); {} escaped.\n\n\
         | function | mutants | valid | caught | escaped |\n|---|---:|---:|---:|---:|\n{rows}\n",
        total.caught,
        total.mutants,
        total.invalid,
        run - total.caught
    );
    md.push_str("Escaped:\n\n");
    for e in &total.escaped {
        let _ = writeln!(md, "- {e}");
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace")
        .canonicalize()
        .expect("the workspace")
        .join("target/bound-mutants");
    std::fs::create_dir_all(&dir).expect("create target/bound-mutants");
    std::fs::write(dir.join("report.md"), &md).expect("write the report");
    println!(
        "{} of {run} mutants caught, {} escaped ({} refused by naga); wrote {}",
        total.caught,
        run - total.caught,
        total.invalid,
        dir.join("report.md").display()
    );
}
