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
/// capabilities); touches no tokens.
pub fn check(text: &str) -> Result<naga::Module, Failure> {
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
    let brace_limit = message.contains("brace nesting limit");
    if let (true, Some((r, _))) = (brace_limit, ranges.first()) {
        let sp = innermost(spans, r.start, r.start + 1)
            .or_else(|| preceding(text, spans, r.start))
            .unwrap_or(fallback);
        return sp.error(format!(
            "this code is nested too deep for WGSL, which allows {} nested blocks in a \
             function (its body included): each `if`, `else`, loop and block counts, and so does \
             an `else if` condition or a `&&`/`||` operand that needs statements of its own \
             (a block, an `if` or a `match` inside it); move the inner part into a function of \
             the module",
            crate::front::MAX_BLOCK_NESTING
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
