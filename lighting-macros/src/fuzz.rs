//! "The macro never panics, whatever the input": a light model is mutated
//! token by token (deleted, doubled, swapped, replaced by tokens from outside
//! the subset) and every mutant that still lexes goes through the whole
//! pipeline under `catch_unwind`.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::str::FromStr;

use proc_macro2::TokenStream;

const SAMPLE: &str = r#"
pub mod m {
    use lighting_core::glam::{Vec3, Vec2};
    pub const K: f32 = 0.5;
    pub const N: u32 = 4;
    #[derive(Clone, Copy, Debug)]
    pub struct Light { pub position: Vec3, pub range: f32, pub dirs: [Vec3; 2] }
    #[derive(Clone, Copy, Debug)]
    pub struct Pair { pub a: Light, pub n: u32, pub w: [f32; N_W], pub uv: [Vec2; 2] }
    pub const N_W: usize = 3;
    pub fn falloff(d: f32, l: Light) -> f32 {
        let x = (d / l.range).min(1.0);
        let mut w = 1.0 - x * x;
        if w < 0.0 { w = 0.0; } else if w > 1.0 { w = 1.0 }
        w * w / (d * d).max(1.0e-4)
    }
    pub fn sum(p: Pair, v: Vec2) -> f32 {
        let mut t = 0.0f32;
        for i in 0..2usize { t += p.a.dirs[i].length() + v.x; }
        let mut k = 0u32;
        while k < p.n { k += 1; if k == 3 { break; } }
        let mut q = p;
        q.w[1] = p.w[0] + q.uv[1].x;
        q.w = [t, q.w[2], p.w[1]];
        t * K + (k as f32).sqrt() + later(t) as f32 + q.w[0]
    }
    fn later(x: f32) -> i32 { (x.round() as i32).clamp(-5, 5) % 3 }
    pub fn pick(a: bool, b: Vec3) -> Vec3 {
        let c = if a && b.x > 0.0 { b.normalize_or_zero() } else { Vec3::splat(K) };
        c.cross(Vec3::Y).lerp(b, 0.25) * N as f32
    }
}
"#;

/// Tokens from inside and outside the subset that mutations splice in.
const POOL: &[&str] = &[
    "f64", "&", "*", "0", "1.5", "-", "!", "?", ";", ",", ":", "::", "..", "..=", "if", "else",
    "loop", "return", "break", "continue", "mut", "let", "fn", "pub", "struct", "Vec3", "u64",
    "String", "self", "Self", "unsafe", "async", "match", "=>", "'a", "true", "x", "K", "Light",
    "[", "]", "(", ")", "{", "}", "<", ">", "=", "+=", "as", "usize", "i32", "u32", "f32", "1e40",
    "0x10", "\"s\"", "'c'", "#", "impl", "dyn", "where", "in", "for", "while",
];

/// Same-kind replacements keep the syntax and reach type checking, WGSL
/// writing and naga.
const IDENTS: &[&str] = &[
    "f64",
    "u64",
    "String",
    "Vec3",
    "Vec2",
    "Vec4",
    "K",
    "N",
    "x",
    "d",
    "later",
    "falloff",
    "sum",
    "self",
    "bool",
    "usize",
    "i32",
    "u32",
    "f32",
    "length",
    "sqrt",
    "normalize",
    "hypot",
    "Light",
    "Pair",
    "dirs",
    "range",
    "position",
    "a",
    "n",
    "loop",
    "var",
    "fn",
    "array",
    "Box",
    "splat",
    "r#loop",
    "r#match",
    "rs_round",
    "__tmp",
];
const LITERALS: &[&str] = &[
    "0",
    "1",
    "2usize",
    "1u8",
    "3u32",
    "-1i32",
    "0.0",
    "1e40",
    "1e-45",
    "2147483648",
    "4294967296",
    "1.5f32",
    "1f64",
    "true",
    "1024",
    "100000",
    "2147483647",
    "4294967295u32",
];
const OPERATORS: &[&str] = &[
    "+", "-", "*", "/", "%", "<", ">", "<=", ">=", "==", "!=", "&&", "||", "&", "|", "^", "<<",
    ">>", "+=", "-=", "*=", "/=", "%=", "=",
];

fn same_kind(tok: &str, rng: &mut Rng) -> Option<String> {
    let first = tok.chars().next()?;
    let pool = if first.is_ascii_digit() || tok == "true" || tok == "false" {
        LITERALS
    } else if first.is_alphabetic() || first == '_' {
        IDENTS
    } else if OPERATORS.contains(&tok) {
        OPERATORS
    } else {
        return None;
    };
    Some(pool[rng.below(pool.len())].to_string())
}

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // SplitMix64
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

fn mutate(tokens: &[String], rng: &mut Rng) -> Vec<String> {
    let mut t = tokens.to_vec();
    if rng.below(2) == 0 {
        // One same-kind replacement.
        for _ in 0..8 {
            let i = rng.below(t.len());
            if let Some(r) = same_kind(&t[i], rng) {
                t[i] = r;
                return t;
            }
        }
    }
    for _ in 0..1 + rng.below(3) {
        if t.is_empty() {
            break;
        }
        let i = rng.below(t.len());
        match rng.below(4) {
            0 => {
                t.remove(i);
            }
            1 => {
                let c = t[i].clone();
                t.insert(i, c);
            }
            2 => {
                let j = rng.below(t.len());
                t.swap(i, j);
            }
            _ => t[i] = POOL[rng.below(POOL.len())].to_string(),
        }
    }
    t
}

#[test]
fn mutated_models_never_panic_the_macro() {
    let base = TokenStream::from_str(SAMPLE).expect("the sample lexes");
    // The sample itself translates cleanly.
    let out = crate::expand::light_model(TokenStream::new(), base.clone(), true).to_string();
    assert!(!out.contains("compile_error"), "{out}");
    let tokens: Vec<String> = base
        .to_string()
        .split_whitespace()
        .map(str::to_string)
        .collect();
    let mut rng = Rng(0x5EED);
    let (mut lexed, mut rejected) = (0, 0);
    for case in 0..1000 {
        let m = mutate(&tokens, &mut rng).join(" ");
        let Ok(ts) = TokenStream::from_str(&m) else {
            continue;
        };
        lexed += 1;
        let args = if case % 50 == 0 {
            TokenStream::from_str("junk").unwrap_or_default()
        } else {
            TokenStream::new()
        };
        let result = catch_unwind(AssertUnwindSafe(|| {
            crate::expand::light_model(args, ts, true).to_string()
        }));
        match result {
            Ok(out) => {
                assert!(!out.is_empty(), "case {case}: empty output for\n{m}");
                if out.contains("compile_error") {
                    rejected += 1;
                }
            }
            Err(_) => panic!("case {case}: the macro panicked on\n{m}"),
        }
    }
    eprintln!("{lexed} mutants lexed, {rejected} rejected");
    // The mutations must reach the translator, and many must be rejected.
    assert!(lexed > 500, "only {lexed} mutants lexed");
    assert!(
        rejected > lexed / 4,
        "only {rejected} of {lexed} mutants rejected"
    );
    // Some mutants still translate: the mutations reach naga, not only syn.
    assert!(
        lexed - rejected > 20,
        "only {} of {lexed} mutants translated",
        lexed - rejected
    );
}

/// Generated models for the classes the adversarial review found: raw
/// identifiers, doc comments with every WGSL line break, long sums, many
/// parameters, arrays near the cap and deep blocks. None may panic; those
/// inside the subset must translate, and no doc comment text may reach the
/// WGSL outside a comment.
#[test]
fn generated_edge_models_never_panic_and_doc_text_stays_in_comments() {
    // Deep blocks and long sums recurse through syn, the front end and naga
    // in a debug build: give them the stack a compiler thread has.
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(edge_models)
        .expect("a test thread")
        .join()
        .expect("the edge models ran");
}

fn edge_models() {
    const BREAKS: [&str; 7] = [
        "\n", "\u{000B}", "\u{000C}", "\r", "\u{0085}", "\u{2028}", "\u{2029}",
    ];
    let mut rng = Rng(0xED6E);
    let mut translated = 0;
    for case in 0..120 {
        let kind = case % 6;
        let (src, inside) = match kind {
            0 => {
                let name =
                    ["r#loop", "r#match", "r#fn", "r#in", "r#struct", "r#type"][rng.below(6)];
                let local = ["r#let", "r#while", "r#var", "r#override"][rng.below(4)];
                (
                    format!(
                        "mod m {{ pub fn {name}({local}: f32) -> f32 {{ let r#mut = {local} * 2.0; r#mut }} \
                         #[derive(Clone, Copy, Debug)] pub struct r#Self2 {{ pub r#as: f32 }} \
                         pub fn g(s: r#Self2) -> f32 {{ {name}(s.r#as) }} }}"
                    ),
                    true,
                )
            }
            1 => {
                let b = BREAKS[rng.below(BREAKS.len())];
                let doc =
                    format!("text{b}fn injected() -> f32 {{ return 3.0; }}{b}@compute fn helper(");
                (
                    format!("mod m {{ #[doc = {doc:?}] pub fn f(x: f32) -> f32 {{ x + 1.0 }} }}"),
                    true,
                )
            }
            2 => {
                let n = 150 + rng.below(200);
                let terms: Vec<&str> = (0..n).map(|k| ["a", "b"][k % 2]).collect();
                (
                    format!(
                        "mod m {{ pub fn f(a: f32, b: f32) -> f32 {{ {} }} }}",
                        terms.join(" + ")
                    ),
                    true,
                )
            }
            3 => {
                let n = 10 + rng.below(6);
                let params: Vec<String> = (0..n).map(|k| format!("p{k}: f32")).collect();
                let sum: Vec<String> = (0..n).map(|k| format!("p{k}")).collect();
                (
                    format!(
                        "mod m {{ pub fn f({}) -> f32 {{ {} }} }}",
                        params.join(", "),
                        sum.join(" + ")
                    ),
                    n <= 12,
                )
            }
            4 => {
                let n = [1, 4, 5, 32, 33, 255, 1024, 1025][rng.below(8)];
                (
                    format!(
                        "mod m {{ #[derive(Clone, Copy, Debug)] pub struct S {{ pub w: [f32; {n}] }} \
                         pub fn f(a: [f32; {n}], s: S) -> [f32; {n}] {{ let mut o = a; o[0] = s.w[{n} - 1]; o }} }}"
                    ),
                    n <= 1024,
                )
            }
            _ => {
                let n = 120 + rng.below(12);
                (
                    format!(
                        "mod m {{ pub fn f(x: f32) -> f32 {{ {}x{} }} }}",
                        "{ ".repeat(n),
                        " }".repeat(n)
                    ),
                    n < crate::valid::MAX_PORTABLE_DEPTH,
                )
            }
        };
        let ts = TokenStream::from_str(&src).expect("generated models lex");
        let result = catch_unwind(AssertUnwindSafe(|| {
            let module: syn::ItemMod = syn::parse2(ts.clone()).expect("generated models parse");
            let items = module.content.map(|c| c.1).unwrap_or_default();
            let mut errors = crate::span::Errors::default();
            let g = crate::expand::generate("m", &items, &mut errors);
            (g.map(|g| g.wgsl), errors.into_error().is_none())
        }));
        let (wgsl, ok) = match result {
            Ok(v) => v,
            Err(_) => panic!("case {case}: the macro panicked on\n{src}"),
        };
        assert_eq!(ok, inside, "case {case}: accepted = {ok} for\n{src}");
        if ok {
            translated += 1;
            let wgsl = wgsl.unwrap_or_default();
            for line in wgsl.lines() {
                if line.contains("injected") || line.contains("helper(") {
                    assert!(line.trim_start().starts_with("//"), "case {case}: {line:?}");
                }
            }
            for b in &BREAKS[1..] {
                assert!(!wgsl.contains(b), "case {case}: {b:?} reached the WGSL");
            }
        }
    }
    assert!(
        translated > 60,
        "only {translated} generated models translated"
    );
}
