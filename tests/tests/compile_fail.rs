//! Compile-fail suite: every mistake outside the light-model subset is a
//! compile error from `#[light_model]`, under the Rust tokens responsible,
//! saying what is supported instead. One file per mistake in `tests/ui/`.

#[test]
fn compile_fail() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
