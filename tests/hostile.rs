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

#[test]
fn matrix_literals_parse_and_build_in_linear_time() {
    // 200,000 numbers in one [ ]: a statement of a pasted data set (each element once
    // appended to a copy of all before it: 10 s). Four times the elements take about four
    // times as long, not sixteen.
    let literal = |n: usize| {
        let v: Vec<String> = (0..n).map(|i| format!("{}.5", i % 1000)).collect();
        format!("x = [{}];\ndisp(size(x))\n", v.join(" "))
    };
    let (code, out, err, small) = run(&literal(50_000));
    assert_eq!((code, out.trim()), (0, "1    50000"), "{err}");
    let (code, out, err, big) = run(&literal(200_000));
    assert_eq!(
        (code, out.split_whitespace().collect::<Vec<_>>()),
        (0, vec!["1", "200000"]),
        "{err}"
    );
    assert!(big < Duration::from_secs(10), "{big:?}");
    assert!(
        big < small * 10 + Duration::from_millis(300),
        "50,000 in {small:?}, 200,000 in {big:?}"
    );
}

fn pose_args(args: &[&str], stdin: &[u8]) -> (i32, String, String) {
    let o = common::pose(args, stdin);
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn a_bad_line_is_an_error_and_the_session_goes_on() {
    // eval --json -: an invalid byte is that line's error.
    let (code, out, _) = pose_args(&["eval", "--json", "-"], b"x = 1\n\xff\nx + 1\n");
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "1.0");
    assert!(lines[1].contains("byte 1 is not UTF-8"), "{out}");
    assert_eq!(lines[2], "2.0");
    // The piped REPL the same, exit 1 for the failed line.
    let (code, out, err) = pose_args(&[], b"x = 1\n\xff\nx + 1\n");
    assert_eq!(code, 1);
    assert!(out.contains("ans =\n    2"), "{out}");
    assert!(err.contains("line 2: byte 1 is not UTF-8"), "{err}");
    // A script file with a bad byte names where.
    let (code, _, err) = pose_args(&["run", "-"], b"x = 1;\ny = '\xfe';\n");
    assert_eq!(code, 2);
    assert!(err.contains("line 2: byte 13 is not UTF-8"), "{err}");
}

#[test]
fn eval_prints_every_output_and_the_final_values() {
    let (_, out, _) = pose_args(&["eval", "[th, w] = tr2angvec(rotx(0.3))"], b"");
    assert!(out.starts_with("th =\n    0.3000\nw =\n"), "{out}");
    let (_, out, _) = pose_args(&["eval", "x = 2; for i=1:3, x = x*x; end"], b"");
    assert_eq!(out, "x =\n    256\n");
    // JSON keeps Inf and NaN, as strings.
    let (_, out, _) = pose_args(&["eval", "--json", "[Inf -Inf NaN 1]"], b"");
    assert_eq!(out.trim(), r#"[["Inf","-Inf","NaN",1.0]]"#);
}

#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_the_command_quietly() {
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_pose"))
        .arg("kernels")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    use std::os::unix::process::ExitStatusExt;
    // Ended by SIGPIPE, as any filter is, with nothing said.
    assert_eq!(o.status.signal(), Some(13), "{:?}", o.status);
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn ctrl_c_interrupts_the_statement_and_keeps_the_session() {
    let mut s = pose::session::Session::new();
    s.run("x = 1;").unwrap();
    pose::session::interrupt::request();
    let e = s
        .run("x = 2; for k = 1:1000000, x = x + 1; end")
        .unwrap_err();
    assert!(e.message.contains("interrupted (Ctrl-C)"), "{e}");
    // The statements before the interrupted one stand; the loop's own work is undone.
    s.run("y = x").unwrap();
    assert_eq!(s.take_output(), "y =\n    2\n");
}

#[test]
fn huge_symbolic_values_are_kept_and_not_printed() {
    let t = Instant::now();
    let (code, out, err, _) = run("syms theta\nR = rot2(theta)^30\ns = size(R)\n");
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("R =\n    (a symbolic value of more than 200000 nodes written out"),
        "{out}"
    );
    assert!(out.contains("s =\n    2    2"), "{out}");
    assert!(t.elapsed() < Duration::from_secs(10));
    // Wide entries print (a product of 18 rotations has entries of more than 65,535
    // characters, past what a format width takes).
    let (code, out, err, _) =
        run("syms a b c\nR = eye(3); for k = 1:6, R = R * rotx(a) * roty(b) * rotz(c); end\nR\n");
    assert_eq!(code, 0, "{err}");
    assert!(out.lines().any(|l| l.len() > 65_535), "wide entries");
}

#[test]
fn huge_numeric_matrices_are_kept_and_not_printed() {
    // Found by the session fuzz target: `5:8000405` printed eight million numbers (1.2 s,
    // 700 MB). The value is kept; its display is a note.
    let (code, out, err, took) = run("x = 5:8000405\nn = numel(x)\ny = x(1:3)\n");
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains(
            "x =\n    (a 1x8000401 matrix: more than 1000000 elements, too large to print"
        ),
        "{out}"
    );
    assert!(out.contains("n =\n    8000401"), "{out}");
    assert!(out.contains("y =\n    5    6    7"), "{out}");
    assert!(took < Duration::from_secs(5), "{took:?}");
}
