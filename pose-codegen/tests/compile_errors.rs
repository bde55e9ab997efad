//! A bad spec is a compile error at the offending token.

#[test]
fn bad_specs_fail_to_compile_with_a_span() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
