//! Every spec function, called with every number of arguments from none to three of each of
//! several kinds, is a kernel or a spec error — never a panic (`log_with_jacobian( )` once
//! indexed its missing argument, and `pose codegen` exited 101 without a word).

use pose_sym::codegen::{generate_str, jacobian};

/// The spec functions outside the Jacobian module, as the generator's own error lists them.
fn value_functions() -> Vec<String> {
    let Err(e) = generate_str("pub fn f(a: SO3) -> SO3 { no_such_function(a) }") else {
        panic!("an unknown function is an error");
    };
    let e = e.to_string();
    let list = e
        .split("use ")
        .nth(1)
        .expect("the error lists the functions");
    let names: Vec<String> = list.split(", ").map(|n| n.trim().to_string()).collect();
    assert!(names.len() > 20, "{e}");
    names
}

#[test]
fn every_spec_function_with_any_arguments_is_a_kernel_or_an_error() {
    let mut names = value_functions();
    names.extend(jacobian::FUNCTIONS.iter().map(|(n, _)| n.to_string()));
    names.extend(["with_jacobians", "jacobian"].map(String::from));
    let kinds = [
        "Scalar",
        "Vec3",
        "SO3",
        "SE3",
        "UnitQuaternion",
        "Twist3",
        "Mat3",
    ];
    let mut calls = 0;
    for name in &names {
        for kind in kinds {
            for n in 0..=3 {
                let args = ["a", "b", "c"][..n].join(", ");
                let spec = format!(
                    "pub fn f(a: {kind}, b: {kind}, c: {kind}) -> (SO3, Mat3) {{ {name}({args}) }}"
                );
                let r = std::panic::catch_unwind(|| generate_str(&spec).map(|_| ()));
                assert!(r.is_ok(), "{spec} panicked");
                calls += 1;
            }
        }
    }
    assert!(calls > 1000, "{calls}");
}
