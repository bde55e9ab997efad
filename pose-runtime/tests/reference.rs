//! Every row of the shared reference vectors (spatialmath-python 1.1.18, corrected where that
//! package is wrong — see tests/data/README.md) through the classic API, within 1e-12.

use nalgebra::{Matrix2, Matrix3, Matrix4, Vector3, Vector4, Vector6};
use pose_runtime::classic::*;
use serde_json::Value;

const TOL: f64 = 1e-12;

fn num(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

fn flat(v: &Value) -> Vec<f64> {
    match v {
        Value::Array(a) => a.iter().flat_map(flat).collect(),
        Value::Number(_) => vec![num(v)],
        other => panic!("not numeric: {other}"),
    }
}

fn rows(v: &Value) -> usize {
    v.as_array().map_or(0, Vec::len)
}

fn mat_flat<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Vec<f64> {
    (0..R)
        .flat_map(|i| (0..C).map(move |j| m[(i, j)]))
        .collect()
}

fn m2(v: &Value) -> Matrix2<f64> {
    Matrix2::from_row_slice(&flat(v))
}
fn m3(v: &Value) -> Matrix3<f64> {
    Matrix3::from_row_slice(&flat(v))
}
fn m4(v: &Value) -> Matrix4<f64> {
    Matrix4::from_row_slice(&flat(v))
}
fn v3(v: &Value) -> Vector3<f64> {
    Vector3::from_row_slice(&flat(v))
}
fn v4(v: &Value) -> Vector4<f64> {
    Vector4::from_row_slice(&flat(v))
}

fn order(opts: &Value) -> RpyOrder {
    match opts["order"].as_str().unwrap_or("zyx") {
        "xyz" => RpyOrder::Xyz,
        "yxz" => RpyOrder::Yxz,
        _ => RpyOrder::Zyx,
    }
}

/// What the classic API computes for one row, flattened as the row's `out` is.
fn compute(f: &str, a: &[Value], opts: &Value) -> Vec<f64> {
    match f {
        "rot2" => mat_flat(&rot2(num(&a[0]))),
        "trot2" => mat_flat(&trot2(num(&a[0]))),
        "rotx" => mat_flat(&rotx(num(&a[0]))),
        "roty" => mat_flat(&roty(num(&a[0]))),
        "rotz" => mat_flat(&rotz(num(&a[0]))),
        "trotx" => mat_flat(&trotx(num(&a[0]))),
        "troty" => mat_flat(&troty(num(&a[0]))),
        "trotz" => mat_flat(&trotz(num(&a[0]))),
        "skew" => match flat(&a[0]).as_slice() {
            [w] => mat_flat(&skew2(*w)),
            _ => mat_flat(&skew(&v3(&a[0]))),
        },
        "vex" => match rows(&a[0]) {
            2 => vec![vex2(&m2(&a[0]))],
            _ => vex(&m3(&a[0])).as_slice().to_vec(),
        },
        "skewa" => match flat(&a[0]).len() {
            3 => mat_flat(&skewa2(&v3(&a[0]))),
            _ => mat_flat(&skewa(&Vector6::from_row_slice(&flat(&a[0])))),
        },
        "vexa" => match rows(&a[0]) {
            3 => vexa2(&m3(&a[0])).as_slice().to_vec(),
            _ => vexa(&m4(&a[0])).as_slice().to_vec(),
        },
        "trexp2" => match flat(&a[0]).as_slice() {
            [t] => mat_flat(&trexp2(*t)),
            _ => mat_flat(&trexp2_twist(&v3(&a[0]))),
        },
        "trlog2" => match rows(&a[0]) {
            2 => mat_flat(&trlog2(&m2(&a[0]))),
            _ => mat_flat(&trlog2_se2(&m3(&a[0]))),
        },
        "trexp" => match flat(&a[0]).len() {
            3 => mat_flat(&trexp(&v3(&a[0]))),
            _ => mat_flat(&trexp_twist(&Vector6::from_row_slice(&flat(&a[0])))),
        },
        "trlog" => match rows(&a[0]) {
            3 => mat_flat(&trlog(&m3(&a[0]))),
            _ => mat_flat(&trlog_se3(&m4(&a[0]))),
        },
        "transl2" => mat_flat(&transl2(num(&a[0]), num(&a[1]))),
        "transl" => mat_flat(&transl(num(&a[0]), num(&a[1]), num(&a[2]))),
        "eul2r" => mat_flat(&eul2r(num(&a[0]), num(&a[1]), num(&a[2]))),
        "eul2tr" => mat_flat(&eul2tr(num(&a[0]), num(&a[1]), num(&a[2]))),
        "tr2eul" => tr2eul(&m3(&a[0]), opts["flip"].as_bool().unwrap_or(false))
            .as_slice()
            .to_vec(),
        "rpy2r" => mat_flat(&rpy2r(num(&a[0]), num(&a[1]), num(&a[2]), order(opts))),
        "rpy2tr" => mat_flat(&rpy2tr(num(&a[0]), num(&a[1]), num(&a[2]), order(opts))),
        "tr2rpy" => tr2rpy(&m3(&a[0]), order(opts)).as_slice().to_vec(),
        "angvec2r" => mat_flat(&angvec2r(num(&a[0]), &v3(&a[1]))),
        "angvec2tr" => mat_flat(&angvec2tr(num(&a[0]), &v3(&a[1]))),
        "tr2angvec" => {
            let (t, v) = tr2angvec(&m3(&a[0]));
            let mut o = vec![t];
            o.extend(v.iter());
            o
        }
        "oa2r" => mat_flat(&oa2r(&v3(&a[0]), &v3(&a[1]))),
        "r2q" => r2q(&m3(&a[0])).as_slice().to_vec(),
        "q2r" => mat_flat(&q2r(&v4(&a[0]))),
        "qqmul" => qqmul(&v4(&a[0]), &v4(&a[1])).as_slice().to_vec(),
        "qinv" => qinv(&v4(&a[0])).as_slice().to_vec(),
        "qvmul" => qvmul(&v4(&a[0]), &v3(&a[1])).as_slice().to_vec(),
        "trinv" => mat_flat(&trinv(&m4(&a[0]))),
        "homtrans" => homtrans(&m4(&a[0]), &v3(&a[1])).as_slice().to_vec(),
        "h2e" => h2e(&v4(&a[0])).as_slice().to_vec(),
        "Twist2" => {
            let tw = Twist2::from_matrix(&m3(&a[0]));
            let mut o = tw.s.to_vec();
            o.push(tw.theta());
            o.extend(tw.pole().iter());
            o
        }
        "Twist3" => {
            let tw = Twist3::from_matrix(&m4(&a[0]));
            let mut o = tw.s.to_vec();
            o.extend([tw.theta(), tw.pitch()]);
            o.extend(tw.pole().iter());
            o
        }
        other => panic!("no binding for {other}"),
    }
}

/// The row's expected output, flattened in the order `compute` produces.
fn expected(f: &str, out: &Value) -> Vec<f64> {
    match f {
        "tr2angvec" => {
            let mut o = vec![num(&out["theta"])];
            o.extend(flat(&out["v"]));
            o
        }
        "Twist2" => {
            let mut o = flat(&out["S"]);
            o.push(num(&out["theta"]));
            o.extend(flat(&out["pole"]));
            o
        }
        "Twist3" => {
            let mut o = flat(&out["S"]);
            o.extend([num(&out["theta"]), num(&out["pitch"])]);
            o.extend(flat(&out["pole"]));
            o
        }
        _ => flat(out),
    }
}

#[test]
fn every_reference_row_agrees_through_the_classic_api() {
    let text = include_str!("data/spatialmath-1.1.18.jsonl");
    let mut n = 0;
    let mut failures = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let row: Value = serde_json::from_str(line).expect("a JSON row");
        let f = row["fn"].as_str().expect("fn");
        let args = row["args"].as_array().expect("args");
        let got = compute(f, args, &row["opts"]);
        let want = expected(f, &row["out"]);
        let ok =
            got.len() == want.len() && got.iter().zip(&want).all(|(g, w)| (g - w).abs() <= TOL);
        if !ok {
            failures.push(format!(
                "{f} {}: got {got:?}\n    want {want:?}",
                row["opts"]
            ));
        }
        n += 1;
    }
    assert_eq!(n, 612, "every row was read");
    assert!(
        failures.is_empty(),
        "{} of {n} rows disagree:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
