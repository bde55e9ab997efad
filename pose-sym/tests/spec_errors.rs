//! A bad kernel spec is an error at the offending token: the message, and the line and
//! column `kernel!` reports (the proc-macro turns this error into `compile_error!` at that
//! span; pose-codegen's `compile_fail` doctests check that it does not compile).

/// The error `kernel!` would report for `spec`, and its start (line from 1, column from 0).
fn error_of(spec: &str) -> (String, usize, usize) {
    let tokens: proc_macro2::TokenStream = spec.parse().expect("tokens");
    let e = pose_sym::codegen::expand(tokens).expect_err(spec);
    let at = e.span().start();
    (e.to_string(), at.line, at.column)
}

/// Checks the message, and that the error starts at `token` on the spec's last line.
fn check(body: &str, token: &str, message: &str) {
    let spec = format!("real = pose_runtime::Real;\n{body}");
    let (m, line, column) = error_of(&spec);
    assert_eq!(m, message, "{body}");
    assert_eq!(
        (line, column),
        (2, body.find(token).unwrap()),
        "{body}: the error should start at `{token}`"
    );
}

#[test]
fn an_operator_kernels_do_not_define_is_refused_at_the_operator() {
    check(
        "pub fn f(a: SO3, b: SO3) -> SO3 { a + b }",
        "+",
        "only `*` (compose, act, scale) is defined between kernel values",
    );
}

#[test]
fn a_product_of_kinds_that_do_not_multiply_is_refused_at_the_call() {
    check(
        "pub fn f(a: SO2, p: Vec3) -> Vec3 { act(a, p) }",
        "act",
        "'*' is not defined for SO2 and Vec3",
    );
}

#[test]
fn an_unknown_kind_is_refused_with_the_kinds_there_are() {
    check(
        "pub fn f(a: SO3, p: Vec5) -> Vec3 { a * p }",
        "Vec5",
        "unknown kind `Vec5`: use one of Scalar, Vec2, Vec3, Vec4, Vec6, Vec8, Mat2, Mat3, Mat4, \
         Mat6, MatRxC (e.g. Mat3x6), SO2, SE2, SO3, SE3, UnitQuaternion, VQPose, \
         UnitDualQuaternion, Twist2, Twist3",
    );
}

#[test]
fn a_name_that_is_no_parameter_is_refused_at_the_name() {
    check(
        "pub fn f(a: SE3) -> SE3 { a * c }",
        "c }",
        "unknown name `c`: not a parameter",
    );
}

#[test]
fn a_body_of_another_kind_than_the_return_is_refused_at_the_body() {
    check(
        "pub fn f(a: UnitQuaternion, b: UnitQuaternion) -> SO3 { a * b }",
        "a * b",
        "the body is a UnitQuaternion but the spec returns SO3",
    );
}

#[test]
fn brackets_nested_thousands_deep_are_an_error_not_a_stack_overflow() {
    // Two thousand nested blocks overflowed the parser's stack on a fuzzer's main thread.
    for (open, close) in [("{", "}"), ("(", ")"), ("[", "]")] {
        let spec = format!(
            "pub fn f(a: SO3) -> SO3 {{ {}a{} }}",
            open.repeat(4000),
            close.repeat(4000)
        );
        let e = pose_sym::codegen::generate_str(&spec).expect_err("refused");
        assert!(e.to_string().contains("nest more than 128 deep"), "{e}");
        let tokens: proc_macro2::TokenStream = spec.parse().unwrap();
        assert!(pose_sym::codegen::expand(tokens).is_err());
    }
    // A body nested a little is still read.
    let spec = format!(
        "pub fn f(a: SO3) -> SO3 {{ {}a{} }}",
        "(".repeat(20),
        ")".repeat(20)
    );
    assert!(pose_sym::codegen::generate_str(&spec).is_ok());
}
