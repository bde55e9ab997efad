//! Every row of the shared reference vectors through `pose eval --json -`, one script a line
//! in one process, within 1e-12.

mod common;
use serde_json::Value;
use std::process::Command;

fn lit(v: &Value) -> String {
    match v {
        Value::Number(n) => format!("{:?}", n.as_f64().expect("number")),
        Value::Array(rows) if rows.first().is_some_and(Value::is_array) => {
            let r: Vec<String> = rows
                .iter()
                .map(|row| {
                    row.as_array()
                        .unwrap()
                        .iter()
                        .map(lit)
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect();
            format!("[{}]", r.join("; "))
        }
        Value::Array(items) => format!("[{}]", items.iter().map(lit).collect::<Vec<_>>().join(" ")),
        other => panic!("unexpected argument {other}"),
    }
}

/// Runs `pose eval --json -` on `script` and returns its output lines.
fn eval_lines(script: &str) -> Vec<String> {
    let out = common::pose(&["eval", "--json", "-"], script);
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect()
}

fn flat(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(a) => a.iter().flat_map(flat).collect(),
        Value::Number(n) => vec![n.as_f64().unwrap()],
        Value::Object(o) => o.values().flat_map(flat).collect(),
        _ => vec![],
    }
}

#[test]
fn every_reference_row_agrees_through_pose_eval() {
    let text = include_str!("../pose-runtime/tests/data/spatialmath-1.1.18.jsonl");
    let rows: Vec<Value> = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let mut script = String::new();
    for row in &rows {
        let f = row["fn"].as_str().unwrap();
        let args: Vec<String> = row["args"].as_array().unwrap().iter().map(lit).collect();
        let mut call_args = args.join(", ");
        if let Some(o) = row["opts"]["order"].as_str() {
            call_args.push_str(&format!(", '{o}'"));
        }
        if row["opts"]["flip"].as_bool() == Some(true) {
            call_args.push_str(", 'flip'");
        }
        let line = match f {
            "tr2angvec" => format!("[th, v] = tr2angvec({call_args})"),
            "Twist2" | "Twist3" => format!("Twist({call_args})"),
            _ => format!("{f}({call_args})"),
        };
        script.push_str(&line);
        script.push('\n');
    }
    let lines = eval_lines(&script);
    assert_eq!(lines.len(), rows.len(), "one JSON value per script line");
    let mut bad = Vec::new();
    for (row, line) in rows.iter().zip(&lines) {
        let f = row["fn"].as_str().unwrap();
        let got: Value = serde_json::from_str(line).unwrap();
        assert!(got.get("error").is_none(), "{f}: {got}");
        let (g, w) = match f {
            "tr2angvec" => (
                flat(&got),
                [
                    vec![row["out"]["theta"].as_f64().unwrap()],
                    flat(&row["out"]["v"]),
                ]
                .concat(),
            ),
            "Twist2" | "Twist3" => {
                let keys = ["S", "theta", "pitch", "pole"];
                let pick = |v: &Value| keys.iter().flat_map(|k| flat(&v[*k])).collect::<Vec<_>>();
                (pick(&got), pick(&row["out"]))
            }
            _ => (flat(&got), flat(&row["out"])),
        };
        if g.len() != w.len() || g.iter().zip(&w).any(|(a, b)| (a - b).abs() > 1e-12) {
            bad.push(format!("{f}: got {g:?} want {w:?}"));
        }
    }
    assert!(
        bad.is_empty(),
        "{} rows disagree:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn eval_keeps_the_session_after_an_error() {
    let l: Vec<Value> =
        eval_lines("x = 3\nrotx(1, 2)\nrot2(90, 'deg') * [x; 0]\nq = UnitQuaternion([0 0 0 0])\n")
            .iter()
            .map(|s| serde_json::from_str(s).unwrap())
            .collect();
    assert_eq!(l[0], serde_json::json!(3.0));
    assert!(l[1]["error"]
        .as_str()
        .unwrap()
        .contains("rotx takes 1 argument, got 2"));
    let v = flat(&l[2]);
    assert!(v[0].abs() < 1e-15 && (v[1] - 3.0).abs() < 1e-15, "{v:?}");
    assert!(l[3]["error"].as_str().unwrap().contains("non-zero"));
}

#[test]
fn plain_output_is_matlab_short_format() {
    let run = |s: &str| {
        let o = Command::new(env!("CARGO_BIN_EXE_pose"))
            .args(["eval", s])
            .output()
            .unwrap();
        String::from_utf8(o.stdout).unwrap()
    };
    assert_eq!(
        run("R = rot2(0.2)"),
        "R =\n    0.9801   -0.1987\n    0.1987    0.9801\n"
    );
    assert_eq!(run("skew(2)"), "ans =\n     0    -2\n     2     0\n");
    assert_eq!(
        run("rotx(pi/2)"),
        "ans =\n    1.0000         0         0\n         0    0.0000   -1.0000\n         0    1.0000    0.0000\n"
    );
}

#[test]
#[allow(clippy::approx_constant)] // 0.70711 is the book's printed value
fn objects_with_properties_and_methods() {
    let script = "q = UnitQuaternion(rpy2tr(0.1, 0.2, 0.3)); q = q * q; inv(q)\n\
                  q * [1 0 0]'\n\
                  q / q\n\
                  tw = Twist('R', [1 2]); tw.T(2)\n\
                  tw.pole'\n\
                  tw = Twist('T', [1 1])\n\
                  tw = Twist('R', [1 0 0], [0 0 0]); tw.T(0.3)\n\
                  q.nope(2)\n";
    let l: Vec<Value> = eval_lines(script)
        .iter()
        .map(|s| serde_json::from_str(s).unwrap())
        .collect();
    let near = |got: Vec<f64>, want: &[f64]| {
        assert_eq!(got.len(), want.len(), "{got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 5e-5, "{got:?} vs {want:?}");
        }
    };
    // The book: inv(q) = 0.93394 < -0.0674, -0.20851, -0.28236 >.
    near(vec![l[0]["s"].as_f64().unwrap()], &[0.93394]);
    near(flat(&l[0]["v"]), &[-0.0674, -0.20851, -0.28236]);
    near(flat(&l[1]), &[0.7536, 0.5555, -0.3514]);
    near(vec![l[2]["s"].as_f64().unwrap()], &[1.0]);
    near(
        flat(&l[3]),
        &[
            -0.4161, -0.9093, 3.2347, 0.9093, -0.4161, 1.9230, 0.0, 0.0, 1.0,
        ],
    );
    near(flat(&l[4]), &[1.0, 2.0]);
    near(flat(&l[5]["S"]), &[0.70711, 0.70711, 0.0]);
    near(
        flat(&l[6]),
        &[
            1.0, 0.0, 0.0, 0.0, 0.0, 0.9553, -0.2955, 0.0, 0.0, 0.2955, 0.9553, 0.0, 0.0, 0.0, 0.0,
            1.0,
        ],
    );
    assert!(l[7]["error"]
        .as_str()
        .unwrap()
        .contains("has no property or method 'nope'"));
}
