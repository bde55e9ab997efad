//! Hostile input through the command as a user runs it: deep nesting, long chains, long
//! scripts. Each ends in a positioned error or the right answer, quickly, never an abort.

mod common;
use std::time::{Duration, Instant};

fn run(script: &str) -> (i32, String, String, Duration) {
    let t = Instant::now();
    let o = common::pose(&["run", "-"], script);
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
        t.elapsed(),
    )
}

#[test]
fn deep_nesting_is_a_positioned_error() {
    for (open, close) in [("(", ")"), ("[", "]"), ("sin(", ")"), ("-", ""), ("~", "")] {
        let src = format!("x = {}1{}\n", open.repeat(5000), close.repeat(5000));
        let (code, _, err, t) = run(&src);
        assert_eq!(code, 1, "{open}: {err}");
        assert!(
            err.contains("nesting deeper than 200 levels"),
            "{open}: {err}"
        );
        assert!(err.contains("line 1, column"), "{err}");
        assert!(t < Duration::from_secs(10), "{open}: {t:?}");
    }
    // Blocks too.
    let src = format!("{}x = 1;\n{}", "if 1\n".repeat(1000), "end\n".repeat(1000));
    let (code, _, err, _) = run(&src);
    assert_eq!(code, 1);
    assert!(err.contains("nesting deeper than 200 levels"), "{err}");
    // Within the limit it works.
    let src = format!("x = {}1{}\n", "(".repeat(150), ")".repeat(150));
    let (code, out, err, _) = run(&src);
    assert_eq!((code, out.as_str()), (0, "x =\n    1\n"), "{err}");
}

#[test]
fn long_chains_and_scripts_run_in_linear_time() {
    // A flat sum of 90,000 terms: the right answer.
    let src = format!("x = {}\n", vec!["1"; 90_000].join("+"));
    let (code, out, err, t) = run(&src);
    assert_eq!((code, out.as_str()), (0, "x =\n    90000\n"), "{err}");
    assert!(t < Duration::from_secs(20), "{t:?}");
    // Past the documented chain length: an error naming it.
    let src = format!("x = {}\n", vec!["1"; 100_001].join("*"));
    let (code, _, err, _) = run(&src);
    assert_eq!(code, 1);
    assert!(err.contains("more than 100000 operands"), "{err}");
    // 20,000 statements: linear, not quadratic.
    let src = format!("x = 0;\n{}x\n", "x = x + 1;\n".repeat(20_000));
    let (code, out, err, t) = run(&src);
    assert_eq!((code, out.as_str()), (0, "x =\n    20000\n"), "{err}");
    assert!(t < Duration::from_secs(20), "{t:?}");
}
