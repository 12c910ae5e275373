//! naga validation of generated WGSL, with errors mapped back to Rust tokens.

use crate::span::Sp;

/// Parses and validates `text` against the WebGPU baseline (no capabilities).
/// On failure, returns an error under the Rust tokens that produced the
/// offending WGSL (the innermost recorded range containing naga's span).
pub fn validate(
    text: &str,
    spans: &[(usize, usize, Sp)],
    fallback: Sp,
) -> Result<naga::Module, syn::Error> {
    check(text).map_err(|f| f.report(text, spans, fallback))
}

/// Why naga rejected a text: its message and labelled byte ranges. Plain
/// data, so that validation can run on another thread than the one holding
/// the tokens ([`Failure::report`] puts it under them).
pub struct Failure {
    message: String,
    ranges: Vec<(std::ops::Range<usize>, String)>,
}

impl Failure {
    /// The compile error under the Rust tokens that produced the offending
    /// WGSL (see [`validate`]).
    pub fn report(&self, text: &str, spans: &[(usize, usize, Sp)], fallback: Sp) -> syn::Error {
        report(text, spans, fallback, &self.message, &self.ranges)
    }
}

/// Parses and validates `text` against the WebGPU baseline (no
/// capabilities); touches no tokens. Nesting is checked first as Tint,
/// Chrome's WGSL compiler, counts it ([`portable_nesting`]), which is
/// stricter than naga.
pub fn check(text: &str) -> Result<naga::Module, Failure> {
    if let Some(at) = portable_nesting(text) {
        return Err(Failure {
            message: STATEMENT_NESTING.to_string(),
            ranges: vec![(at..at + 1, String::new())],
        });
    }
    let module = match naga::front::wgsl::parse_str(text) {
        Ok(m) => m,
        Err(e) => {
            return Err(Failure {
                message: e.message().to_string(),
                ranges: e
                    .labels()
                    .filter_map(|(s, l)| s.to_range().map(|r| (r, l.to_string())))
                    .collect(),
            });
        }
    };
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::empty(),
    );
    if let Err(e) = validator.validate(&module) {
        let mut message = e.to_string();
        let mut src: &dyn std::error::Error = e.as_inner();
        while let Some(next) = src.source() {
            message.push_str(": ");
            message.push_str(&next.to_string());
            src = next;
        }
        let mut ranges: Vec<(std::ops::Range<usize>, String)> = e
            .spans()
            .filter_map(|(s, l)| s.to_range().map(|r| (r, l.clone())))
            .collect();
        // naga labels an invalid expression of a function with the
        // function's span only; the expression's own span, first, puts the
        // error under the Rust tokens of that expression (`7 / z`).
        if let naga::valid::ValidationError::Function {
            handle,
            source: naga::valid::FunctionError::Expression { handle: expr, .. },
            ..
        } = e.as_inner()
        {
            let span = module.functions[*handle].expressions.get_span(*expr);
            if let Some(r) = span.to_range() {
                ranges.insert(0, (r, String::new()));
            }
        }
        return Err(Failure { message, ranges });
    }
    Ok(module)
}

/// The message of a [`portable_nesting`] failure.
const STATEMENT_NESTING: &str = "statement nesting limit reached";

/// The deepest a block may be in a function, as Tint counts: the body is
/// 1, a block statement adds 1, an `if`, `else`, loop or `switch` with its
/// block adds 2, and each `else if` of a chain 1 more for the rest of the
/// chain. Tint refuses a statement deeper than 127, one more than a block's
/// depth (seen with the `webgpu` npm package's Tint: a body with 125 nested
/// blocks passes, 126 do not; a chain of 124 `if`s passes, 125 do not).
pub const MAX_PORTABLE_DEPTH: usize = 126;

/// The byte offset of the first `{` of `text` (generated WGSL) deeper than
/// [`MAX_PORTABLE_DEPTH`] as Tint counts nesting, if any. naga counts only
/// braces (127 with the body): every text it accepts and this passes, Tint
/// accepts too.
pub fn portable_nesting(text: &str) -> Option<usize> {
    const COMPOUND: [&str; 9] = [
        "if",
        "else",
        "for",
        "while",
        "loop",
        "switch",
        "case",
        "default",
        "continuing",
    ];
    struct Frame {
        depth: usize,
        /// `else if` links of the chain of `if`s directly in this block.
        links: usize,
    }
    let b = text.as_bytes();
    let mut frames: Vec<Frame> = Vec::new();
    let mut compound = false;
    let mut parens = 0usize;
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c == b'/' && matches!(b.get(i + 1), Some(b'/' | b'*')) {
            i = skip_comment(text, i);
            continue;
        }
        if c.is_ascii_alphabetic() || c == b'_' {
            let start = i;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            if parens == 0 && COMPOUND.contains(&&text[start..i]) {
                compound = true;
            }
            continue;
        }
        match c {
            b'(' => parens += 1,
            b')' => parens = parens.saturating_sub(1),
            b';' if parens == 0 => compound = false,
            b'{' => {
                let depth = match frames.last() {
                    // A function's body (or a struct's, which holds none).
                    None => 1,
                    Some(parent) if compound => parent.depth + 2 + parent.links,
                    Some(parent) => parent.depth + 1,
                };
                if depth > MAX_PORTABLE_DEPTH {
                    return Some(i);
                }
                frames.push(Frame { depth, links: 0 });
                compound = false;
            }
            b'}' => {
                frames.pop();
                compound = false;
                let rest = skip_space_and_comments(&text[i + 1..]);
                let word = |w: &str| {
                    rest.strip_prefix(w)
                        .map(|r| !r.starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_'))
                        .unwrap_or(false)
                };
                if let Some(parent) = frames.last_mut() {
                    if word("else") {
                        let after = rest["else".len()..].trim_start();
                        if after.starts_with("if")
                            && !after[2..]
                                .starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_')
                        {
                            parent.links += 1;
                        }
                    } else {
                        parent.links = 0;
                    }
                }
            }
            _ => {}
        }
        i += 1;
    }
    None
}

/// The end of the comment that starts at `at` (`//` to the line's end;
/// `/* */`, nested, as WGSL's are).
fn skip_comment(text: &str, at: usize) -> usize {
    let b = text.as_bytes();
    if b.get(at + 1) == Some(&b'/') {
        return text[at..].find('\n').map_or(b.len(), |e| at + e);
    }
    let (mut depth, mut i) = (0usize, at);
    while i + 1 < b.len() {
        match (b[i], b[i + 1]) {
            (b'/', b'*') => {
                depth += 1;
                i += 2;
            }
            (b'*', b'/') => {
                depth -= 1;
                i += 2;
                if depth == 0 {
                    return i;
                }
            }
            _ => i += 1,
        }
    }
    b.len()
}

/// `text` after its leading white space and comments.
fn skip_space_and_comments(mut text: &str) -> &str {
    loop {
        text = text.trim_start();
        if text.starts_with("//") || text.starts_with("/*") {
            text = &text[skip_comment(text, 0).min(text.len())..];
        } else {
            return text;
        }
    }
}

fn report(
    text: &str,
    spans: &[(usize, usize, Sp)],
    fallback: Sp,
    message: &str,
    ranges: &[(std::ops::Range<usize>, String)],
) -> syn::Error {
    // naga's brace limit: the `{` it names is one the generated code opens
    // (a hoisted condition's block, an `if`'s body) and has no Rust range
    // of its own; the construct written just before it is the one nested
    // too deep.
    let brace_limit =
        message.contains("brace nesting limit") || message.contains(STATEMENT_NESTING);
    if let (true, Some((r, _))) = (brace_limit, ranges.first()) {
        let sp = innermost(spans, r.start, r.start + 1)
            .or_else(|| preceding(text, spans, r.start))
            .unwrap_or(fallback);
        return sp.error(format!(
            "this code is nested too deep for WGSL: Tint (Chrome's compiler) allows blocks \
             {MAX_PORTABLE_DEPTH} deep in a function, counting the body as 1, each block as 1, \
             each `if`, `else` or loop with its block as 2 and each `else if` of a chain as 1 \
             more (naga allows 127 braces); an `else if` condition or a `&&`/`||` operand that \
             needs statements of its own (a block, an `if` or a `match` inside it) opens blocks \
             too; move the inner part into a function of the module"
        ));
    }
    let (sp, detail) = match ranges.first() {
        Some((r, label)) => {
            // The smallest recorded range holding naga's whole span, else
            // one holding where it starts (a function's whole body has no
            // single range: its header does).
            let sp = innermost(spans, r.start, r.end.max(r.start))
                .or_else(|| innermost(spans, r.start, r.start + 1))
                .unwrap_or(fallback);
            let line_start = text[..r.start.min(text.len())]
                .rfind('\n')
                .map(|i| i + 1)
                .unwrap_or(0);
            let line_end = text[r.start.min(text.len())..]
                .find('\n')
                .map(|i| i + r.start)
                .unwrap_or(text.len());
            let line = text[line_start..line_end].trim();
            let label = if label.is_empty() || label == "see msg" {
                String::new()
            } else {
                format!(" ({label})")
            };
            (sp, format!("{label}\n  in the generated WGSL: `{line}`"))
        }
        // No span from naga: point at the function it names, if any
        // ("Function [0] 'name' is invalid: ...").
        None => (
            function_span(text, spans, message).unwrap_or(fallback),
            String::new(),
        ),
    };
    sp.error(format!(
        "the WGSL generated for this code does not validate: {message}{detail}"
    ))
}

/// The span of the function a naga message names (`Function [i] 'name'`).
fn function_span(text: &str, spans: &[(usize, usize, Sp)], message: &str) -> Option<Sp> {
    let rest = &message[message.find("Function [")?..];
    let name = rest.split('\'').nth(1)?;
    let head = format!("fn {name}(");
    let at = text
        .match_indices(&head)
        .map(|(i, _)| i)
        .find(|&i| i == 0 || text[..i].ends_with('\n'))?;
    innermost(spans, at, at + head.len())
}

/// The statement written just before position `at` of `text`: of the
/// recorded ranges that start on the last line before `at` that has any,
/// the outermost (a line's statement, not the last operand in it).
fn preceding(text: &str, spans: &[(usize, usize, Sp)], at: usize) -> Option<Sp> {
    let last = spans.iter().map(|s| s.0).filter(|&a| a < at).max()?;
    let line_start = text[..last.min(text.len())]
        .rfind('\n')
        .map_or(0, |i| i + 1);
    spans
        .iter()
        .filter(|(a, _, _)| (line_start..at).contains(a))
        .max_by_key(|(a, b, _)| (b - a, std::cmp::Reverse(*a)))
        .map(|(_, _, sp)| *sp)
}

/// The smallest recorded range that contains `start..end`.
pub fn innermost(spans: &[(usize, usize, Sp)], start: usize, end: usize) -> Option<Sp> {
    spans
        .iter()
        .filter(|(a, b, _)| *a <= start && end <= *b)
        .min_by_key(|(a, b, _)| b - a)
        .map(|(_, _, sp)| *sp)
}

#[cfg(test)]
mod tests {

    fn blocks(b: usize) -> String {
        format!(
            "fn f(x: f32) -> f32 {{\n{}return x;{}\n}}\n",
            "{ ".repeat(b),
            " }".repeat(b)
        )
    }

    /// A chain of `k` `if`s inside `d` blocks, with `inner` blocks inside
    /// its last `if`.
    fn chain(d: usize, k: usize, inner: usize) -> String {
        let mut c = "if x > 0.0 { return 1.0; }".to_string();
        for i in 1..k {
            if i + 1 == k {
                c.push_str(&format!(
                    " else if x > {i}.0 {{ {}return 2.0;{} }}",
                    "{ ".repeat(inner),
                    " }".repeat(inner)
                ));
            } else {
                c.push_str(&format!(" else if x > {i}.0 {{ return {i}.0; }}"));
            }
        }
        format!(
            "fn f(x: f32) -> f32 {{\n{}{c}{}\n return x;\n}}\n",
            "{ ".repeat(d),
            " }".repeat(d)
        )
    }

    #[test]
    fn nesting_is_refused_exactly_where_tint_refuses_it() {
        use super::portable_nesting as p;
        // Tint 0.6.2's (the `webgpu` npm package) own boundaries, measured.
        assert!(p(&blocks(125)).is_none() && p(&blocks(126)).is_some());
        assert!(p(&chain(0, 124, 0)).is_none() && p(&chain(0, 125, 0)).is_some());
        assert!(p(&chain(50, 74, 0)).is_none() && p(&chain(50, 75, 0)).is_some());
        assert!(p(&chain(100, 24, 0)).is_none() && p(&chain(100, 25, 0)).is_some());
        assert!(p(&chain(0, 2, 122)).is_none() && p(&chain(0, 2, 123)).is_some());
        assert!(p(&chain(0, 10, 114)).is_none() && p(&chain(0, 10, 115)).is_some());
        // naga accepts all of these but the two deepest plain blocks.
        assert!(naga::front::wgsl::parse_str(&chain(0, 125, 0)).is_ok());
        assert!(naga::front::wgsl::parse_str(&blocks(126)).is_ok());
        // Comments and parentheses do not count; a chain ends where its
        // last block does.
        let text = "fn f(x: f32) -> f32 {\n// { { {\n/* { { /* { */ } */\nfor (var i = 0; i < 2; i++) { }\nif x > 0.0 { } else if x > 1.0 { }\nif x > 2.0 { }\nreturn x;\n}\n";
        assert!(p(text).is_none());
        // A comment between `}` and `else if` does not end the chain.
        let commented = chain(0, 125, 0).replace("} else if", "} // more\n /* and */ else if");
        assert!(p(&commented).is_some());
    }

    use super::*;

    #[test]
    fn valid_wgsl_passes_and_invalid_reports_naga_message() {
        assert!(validate(
            "fn f(x: f32) -> f32 { return x * 2.0; }",
            &[],
            Sp::call_site()
        )
        .is_ok());
        let err = validate(
            "fn f(x: f32) -> f32 { return x * true; }",
            &[],
            Sp::call_site(),
        )
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
        assert!(err.contains("does not validate"), "{err}");
    }

    #[test]
    fn f64_is_rejected_by_the_baseline() {
        let err = validate("fn f(x: f64) -> f64 { return x; }", &[], Sp::call_site());
        assert!(err.is_err());
    }

    #[test]
    fn innermost_picks_the_smallest_containing_range() {
        let a = Sp::call_site();
        let spans = vec![(0, 100, a), (10, 20, a), (12, 14, a)];
        assert!(innermost(&spans, 12, 13).is_some());
        assert!(innermost(&spans, 150, 160).is_none());
    }
}
