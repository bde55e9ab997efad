//! `pose simplify` and `pose derive` end to end, through the built binary.

use std::process::{Command, Output};

fn pose(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pose"))
        .args(args)
        .output()
        .expect("the pose binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("utf-8")
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("utf-8")
}

#[test]
fn the_symbolic_session_of_sect_2_1_1_1() {
    let o = pose(&["simplify", "syms theta\nR = rot2(theta)\nsimplify(R*R)"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        "ans =\n [ cos(2*theta), -sin(2*theta)]\n [ sin(2*theta),  cos(2*theta)]\n"
    );
    let o = pose(&["simplify", "syms theta; R = rot2(theta); simplify(det(R))"]);
    assert_eq!(stdout(&o), "ans =\n    1\n");
}

#[test]
fn an_assignment_is_echoed_by_name() {
    let o = pose(&["simplify", "R = rotz(a) * rotz(b)"]);
    assert_eq!(
        stdout(&o),
        "R =\n [ cos(a + b), -sin(a + b), 0]\n [ sin(a + b),  cos(a + b), 0]\n [          0,           0, 1]\n"
    );
}

#[test]
fn json_output_has_every_field() {
    let o = pose(&["simplify", "--json", "rot2(theta)*rot2(theta)"]);
    assert!(o.status.success());
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).expect("one JSON object");
    assert_eq!(
        v["result"],
        "[cos(2*theta), -sin(2*theta); sin(2*theta), cos(2*theta)]"
    );
    assert_eq!(v["rows"], 2);
    assert_eq!(v["cols"], 2);
    assert_eq!(v["entries"][0][1], "-sin(2*theta)");
    assert_eq!(
        v["latex"],
        r"\begin{pmatrix} \cos\left(2 \theta\right) & -\sin\left(2 \theta\right) \\ \sin\left(2 \theta\right) & \cos\left(2 \theta\right) \end{pmatrix}"
    );
    assert_eq!(v["ops_before"], 19);
    assert_eq!(v["ops_after"], 9);
    assert!(v["egraph_nodes"].as_u64().unwrap() > 0);
    assert_eq!(v["limit_hit"], false);
    assert!(v["ms"].as_f64().unwrap() >= 0.0);
    // A quaternion is one row [s, x, y, z]; a scalar is 1x1.
    let o = pose(&[
        "simplify",
        "--json",
        "--assume",
        "s^2 + x^2 + y^2 + z^2 = 1",
        "q = Quaternion(s, x, y, z); q * conj(q)",
    ]);
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["entries"], serde_json::json!([["1", "0", "0", "0"]]));
    assert_eq!(v["result"], "1 < 0, 0, 0 >");
}

#[test]
fn assumptions_decide_atan2() {
    let script = "R = rpy2r(r, p, y); atan2(R(3,2), R(3,3))";
    let o = pose(&[
        "simplify",
        "--assume",
        "p in (-pi/2, pi/2)",
        "--assume",
        "r in (-pi, pi]",
        script,
    ]);
    assert_eq!(stdout(&o), "ans =\n    r\n");
    let o = pose(&["simplify", script]);
    assert_eq!(
        stdout(&o),
        "ans =\n    atan2(cos(p)*sin(r), cos(p)*cos(r))\n"
    );
    let o = pose(&["simplify", "--assume", "x > 0", "sqrt(x^2) + abs(-x)"]);
    assert_eq!(stdout(&o), "ans =\n    2*x\n");
    let o = pose(&["simplify", "--assume", "p in (1, 2", "p"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("not an interval"), "{}", stderr(&o));
}

#[test]
fn output_is_byte_identical_for_permuted_and_reassociated_input() {
    let variants = [
        "cos(a)*cos(b)*x - sin(a)*sin(b)*x + y",
        "y + (x*cos(b)*cos(a) - x*(sin(b)*sin(a)))",
        "(-(sin(a)*sin(b)) + cos(b)*cos(a))*x + y",
        "y - x*sin(b)*sin(a) + (cos(a)*(cos(b)*x))",
    ];
    let outs: Vec<String> = variants
        .iter()
        .map(|v| stdout(&pose(&["simplify", "--json", v])))
        .map(|s| {
            let v: serde_json::Value = serde_json::from_str(s.trim()).unwrap();
            v["result"].as_str().unwrap().to_string()
        })
        .collect();
    assert_eq!(outs[0], "x*cos(a + b) + y");
    for o in &outs {
        assert_eq!(o, &outs[0]);
    }
    // And the same bytes from separate runs of a larger task.
    let task =
        "T = transl(x, y, z) * rpy2tr(r, p, w); R = rpy2r(r, p, w, 'xyz'); [T(1:3,1:3)*R' ; R*R']";
    let a = stdout(&pose(&["simplify", task]));
    let b = stdout(&pose(&["simplify", task]));
    assert_eq!(a, b);
}

#[test]
fn parse_errors_name_line_and_column() {
    let o = pose(&["simplify", "R = rot2(theta);\nS = [1 2; 3"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o).trim(),
        "Error: line 2, column 12: expected ']' to close '[' opened at 2:5"
    );
    let o = pose(&["simplify", "x = 3 +"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("line 1, column 8"), "{}", stderr(&o));
    let o = pose(&["simplify", "rotx(1, 2, 3)"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("rotx takes 1 argument(s), got 3"),
        "{}",
        stderr(&o)
    );
    let o = pose(&["simplify", "[1 2] * [3 4]"]);
    assert!(
        stderr(&o).contains("shapes 1x2 and 1x2 do not fit"),
        "{}",
        stderr(&o)
    );
    let o = pose(&["simplify", "--json", "a = (1"]);
    let v: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!((v["line"].as_u64(), v["col"].as_u64()), (Some(1), Some(7)));
}

#[test]
fn derive_prints_proven_formulas() {
    let o = pose(&["derive", "ZYX"]);
    assert!(o.status.success());
    let out = stdout(&o);
    assert!(
        out.contains("theta1 = atan2(R21, R11)    [proven]"),
        "{out}"
    );
    assert!(out.contains("singular where cos(theta2) = 0"), "{out}");
    let o = pose(&["derive", "ZZX"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn exact_non_rotations_divisions_by_zero_and_contradictions_are_errors() {
    for (script, want) in [
        ("0^(-1) - 0^(-1)", "division by zero"),
        ("[1 2] .^ -1 - [0 1] .^ (-1)", "division by zero"),
        ("tr2eul(ones(3))", "needs a rotation matrix"),
        ("tr2rpy(2 * eye(3))", "needs a rotation matrix"),
        ("oa2r([a b c], [a b c])", "o and a are parallel"),
        ("oa2r([1 0 0], [0 0 0])", "the approach vector a is zero"),
        ("UnitQuaternion([0 0 0 0])", "zero norm"),
        // Found by the simplify fuzz target: work without end, now bounded.
        ("9/y99898.^4898.^4898.^43", "too large for an exact power"),
        ("666:66666", "an exact range has at most 1000 elements"),
    ] {
        let o = pose(&["simplify", script]);
        assert_eq!(o.status.code(), Some(1), "{script}");
        assert!(stderr(&o).contains(want), "{script}: {}", stderr(&o));
    }
    // A rotation without symbols is still fine.
    let o = pose(&["simplify", "tr2rpy(rotx(1/2))"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for assume in [&["x in (1, 0)"][..], &["x > 1", "x < 0"]] {
        let mut args = vec!["simplify"];
        for a in assume {
            args.extend(["--assume", a]);
        }
        args.push("sqrt(x^2)");
        let o = pose(&args);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            stderr(&o).contains("the assumptions on x leave no value"),
            "{}",
            stderr(&o)
        );
    }
}

/// `R = eye(3); R = R * rotx/roty/rotz(a_i); …` as a script.
fn chain_script(n: usize) -> String {
    let mut s = String::from("R = eye(3);");
    for i in 1..=n {
        let f = ["roty", "rotz", "rotx"][i % 3];
        s.push_str(&format!(" R = R * {f}(a{i});"));
    }
    s
}

fn json(script: &str) -> serde_json::Value {
    let o = pose(&["simplify", "--json", script]);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("one JSON object")
}

#[test]
fn chains_and_a_six_joint_arm_are_decided_with_no_limit_hit() {
    let eye = |n: usize| -> serde_json::Value {
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| if i == j { "1" } else { "0" })
                    .collect::<Vec<_>>()
            })
            .collect::<Vec<_>>()
            .into()
    };
    for n in [6, 10, 20, 40] {
        let d = json(&format!("{} det(R)", chain_script(n)));
        assert_eq!(d["result"], "1", "det of {n}: {d}");
        assert_eq!(d["limit_hit"], false);
        let d = json(&format!("{} R.'*R", chain_script(n)));
        assert_eq!(d["entries"], eye(3), "RᵀR of {n}: {d}");
        assert_eq!(d["limit_hit"], false);
    }
    let mut arm = String::from("T = eye(4);");
    for i in 1..=6 {
        arm.push_str(&format!(
            " T = T * trotz(q{i}) * transl(a{i}, 0, d{i}) * trotx(alpha{i});"
        ));
    }
    let d = json(&format!("{arm} T*inv(T)"));
    assert_eq!(d["entries"], eye(4), "{d}");
    assert_eq!(d["limit_hit"], false);
}

#[test]
fn a_hard_input_stops_at_the_work_limit_with_its_best_form() {
    // det of a 12-chain from its entries alone (a literal drops the structure).
    let d = json(&format!(
        "{} M = [R(1,:); R(2,:); R(3,:)]; det(M)",
        chain_script(12)
    ));
    assert_eq!(d["limit_hit"], true, "{d}");
    assert!(d["limit"].as_str().unwrap().contains("work limit"), "{d}");
    assert!(d["work"].as_u64().unwrap() > 100_000);
    let d = json("sqrt(abs(x)^2)");
    assert_eq!(d["result"], "abs(x)");
    assert!(d["ms"].as_f64().unwrap() < 1000.0);
}
