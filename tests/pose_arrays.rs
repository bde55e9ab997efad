//! Pose arrays in the session: `SO3.rpy(A)`, `SE3.rpy(A)`, `UnitQuaternion.rpy(A)` and
//! `SO3.eul(A)` of an N×3 `A` make N values at once (the batch path), `R.torpy()`,
//! `R.toeul()`, `tr2rpy(R)` give N×3 back, `R(i)` is one object, `R * P` acts column by
//! column and `R * S` composes pairwise — each checked against nalgebra, element by element,
//! and against the session's own single objects.

use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use pose::session::arrays::PoseArray;
use pose::session::value::Value;
use pose::session::Session;

fn num(s: &Session, name: &str) -> nalgebra::DMatrix<f64> {
    match s.var(name) {
        Some(Value::Num(m)) => (**m).clone(),
        other => panic!("{name} = {other:?}"),
    }
}

fn array(s: &Session, name: &str) -> PoseArray {
    match s.var(name) {
        Some(Value::Array(a)) => a.clone(),
        other => panic!("{name} = {other:?}"),
    }
}

/// The rotation of roll, pitch, yaw about x, y, z (zyx: R = Rz(yaw)·Ry(pitch)·Rx(roll)).
fn rpy(a: &nalgebra::DMatrix<f64>, i: usize) -> Rotation3<f64> {
    Rotation3::from_euler_angles(a[(i, 0)], a[(i, 1)], a[(i, 2)])
}

#[test]
fn rows_of_angles_make_arrays_that_agree_with_nalgebra() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run(
        "rng(3); n = 20000; A = [(rand(n, 1) - 0.5) * 6, (rand(n, 1) - 0.5) * 3, (rand(n, 1) - 0.5) * 6];
         R = SO3.rpy(A); E = R.torpy(); F = tr2rpy(R, 'deg'); Q = UnitQuaternion.rpy(A);
         D = Q.double(); T = SE3.rpy(A); G = T.torpy(); P = rand(3, n) - 0.5; RP = R * P;
         S = SO3.eul(A); Z = S.toeul(); k = numel(R); R7 = R(7); QR = UnitQuaternion(R).double();",
    )
    .unwrap();
    let a = num(&s, "A");
    let n = a.nrows();
    assert_eq!(num(&s, "k")[(0, 0)], n as f64);
    let (PoseArray::SO3(r), PoseArray::SE3(t)) = (array(&s, "R"), array(&s, "T")) else {
        panic!("classes")
    };
    let (e, f, d, g, p, rp) = (
        num(&s, "E"),
        num(&s, "F"),
        num(&s, "D"),
        num(&s, "G"),
        num(&s, "P"),
        num(&s, "RP"),
    );
    let qr = num(&s, "QR");
    for i in 0..n {
        let want = rpy(&a, i);
        for (j, w) in want.matrix().transpose().iter().enumerate() {
            // Row-major: the transpose's column-major order.
            assert!((r[i][j] - w).abs() < 4e-16, "R({}) entry {j}", i + 1);
            assert!((t[i][j] - w).abs() < 4e-16, "T({}) entry {j}", i + 1);
        }
        assert_eq!(&t[i][9..], &[0.0; 3]);
        // Pitch within ±1.5 and roll, yaw within ±3: the angles come back.
        for j in 0..3 {
            assert!((e[(i, j)] - a[(i, j)]).abs() < 1e-12, "E row {}", i + 1);
            assert!((g[(i, j)] - a[(i, j)]).abs() < 1e-12, "G row {}", i + 1);
            assert!((f[(i, j)] - a[(i, j)].to_degrees()).abs() < 1e-10);
        }
        let q = UnitQuaternion::from_rotation_matrix(&want);
        let sign = if q.w < 0.0 { -1.0 } else { 1.0 };
        for (j, w) in [q.w, q.i, q.j, q.k].iter().enumerate() {
            assert!((d[(i, j)] - sign * w).abs() < 1e-15, "Q({}) {j}", i + 1);
            assert!(
                (qr[(i, j)] - sign * w).abs() < 1e-15,
                "UnitQuaternion(R)({}) {j}",
                i + 1
            );
        }
        let x = want * Vector3::new(p[(0, i)], p[(1, i)], p[(2, i)]);
        for j in 0..3 {
            assert!((rp[(j, i)] - x[j]).abs() < 1e-15, "R * P column {}", i + 1);
        }
    }
    // One element is the ordinary object, the same as the single constructor's.
    s.run("one = SO3.rpy(A(7, :)); r7 = R(7); d = norm(r7.R - one.R);")
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(s.var("r7"), Some(Value::Pose(_))));
    assert!(num(&s, "d")[(0, 0)] < 1e-15);
    // ZYZ Euler: θ = pitch + 1.5 ∈ (0, 3) away from the singular θ = 0, π comes back.
    s.run("A(:, 2) = A(:, 2) + 1.5; S = SO3.eul(A); Z = S.toeul();")
        .unwrap();
    let (a, z) = (num(&s, "A"), num(&s, "Z"));
    for i in 0..n {
        for j in 0..3 {
            assert!((z[(i, j)] - a[(i, j)]).abs() < 1e-11, "toeul row {}", i + 1);
        }
    }
}

#[test]
fn vectors_of_angles_and_rows_of_rotation_vectors_make_arrays() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run(
        "th = linspace(-3, 3, 301); X = SO3.Rx(th); Y = SE3.Ry(th, 'deg'); Z = UnitQuaternion.Rz(th');
         rng(5); W = (rand(1000, 3) - 0.5) * 2 * pi / sqrt(3); E = SO3.exp(W); n = numel(Z);",
    )
    .unwrap();
    assert_eq!(num(&s, "n")[(0, 0)], 301.0);
    let th = num(&s, "th");
    let (PoseArray::SO3(x), PoseArray::SE3(y), PoseArray::Quat(z)) =
        (array(&s, "X"), array(&s, "Y"), array(&s, "Z"))
    else {
        panic!("classes")
    };
    for (i, &t) in th.iter().enumerate() {
        let close = |a: &[f64], r: Rotation3<f64>, what: &str| {
            for (j, w) in r.matrix().transpose().iter().enumerate() {
                assert!((a[j] - w).abs() < 4e-16, "{what}({}) entry {j}", i + 1);
            }
        };
        close(
            &x[i],
            Rotation3::from_axis_angle(&Vector3::x_axis(), t),
            "Rx",
        );
        close(
            &y[i][..9],
            Rotation3::from_axis_angle(&Vector3::y_axis(), t.to_radians()),
            "Ry",
        );
        let q = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), t);
        let sign = if q.w < 0.0 { -1.0 } else { 1.0 };
        for (j, w) in [q.w, q.i, q.j, q.k].iter().enumerate() {
            assert!((z[i][j] - sign * w).abs() < 4e-16, "Rz({}) {j}", i + 1);
        }
    }
    // exp of rotation vectors up to |ω| = π: Rodrigues' formula, nalgebra's.
    let (w, PoseArray::SO3(e)) = (num(&s, "W"), array(&s, "E")) else {
        panic!("class")
    };
    for i in 0..w.nrows() {
        let r = Rotation3::new(Vector3::new(w[(i, 0)], w[(i, 1)], w[(i, 2)]));
        for (j, v) in r.matrix().transpose().iter().enumerate() {
            assert!((e[i][j] - v).abs() < 1e-15, "exp row {} entry {j}", i + 1);
        }
    }
}

#[test]
fn arrays_compose_pairwise_and_with_one_object() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run(
        "rng(4); A = rand(500, 3) - 0.5; B = rand(500, 3) - 0.5;
         R = SO3.rpy(A); S = SO3.rpy(B); C = (R * S).torpy(); L = (R * S(1)).torpy();
         I = (R * R.inv()).torpy(); Q = UnitQuaternion.rpy(A); W = (Q * UnitQuaternion.rpy(B)).double();
         T = SE3.rpy(A); U = (T * SE3(1, 2, 3)); V = U(5); t5 = transl(V); ts = U.t;",
    )
    .unwrap();
    let (a, b, c, l, i, w) = (
        num(&s, "A"),
        num(&s, "B"),
        num(&s, "C"),
        num(&s, "L"),
        num(&s, "I"),
        num(&s, "W"),
    );
    for k in 0..500 {
        let want = rpy(&a, k) * rpy(&b, k);
        let (x, y, z) = want.euler_angles();
        let lw = (rpy(&a, k) * rpy(&b, 0)).euler_angles();
        for (j, v) in [x, y, z].iter().enumerate() {
            assert!((c[(k, j)] - v).abs() < 1e-12, "R * S row {}", k + 1);
            assert!(i[(k, j)].abs() < 1e-12);
        }
        for (j, v) in [lw.0, lw.1, lw.2].iter().enumerate() {
            assert!((l[(k, j)] - v).abs() < 1e-12, "R * S(1) row {}", k + 1);
        }
        let q = UnitQuaternion::from_rotation_matrix(&want);
        let dot = w[(k, 0)] * q.w + w[(k, 1)] * q.i + w[(k, 2)] * q.j + w[(k, 3)] * q.k;
        assert!((dot.abs() - 1.0).abs() < 1e-14, "Q * Q' row {}", k + 1);
    }
    // SE3 of rows of translations (the Toolbox's SE3(XYZ)) composed with the rotations:
    // (I, tᵢ)·(Rᵢ, 0) = (Rᵢ, tᵢ), so transl gives the rows back and torpy the angles; a 3×3
    // is still a rotation.
    s.run("P = rand(500, 3); X = SE3(P) * T; XP = transl(X); XA = X.torpy(); E = SE3(eye(3));")
        .unwrap();
    assert_eq!(num(&s, "XP"), num(&s, "P"));
    let xa = num(&s, "XA");
    assert!((0..500).all(|k| (0..3).all(|j| (xa[(k, j)] - a[(k, j)]).abs() < 1e-12)));
    assert!(matches!(s.var("E"), Some(Value::Pose(_))));
    // (R, 0)·(I, (1, 2, 3)): the translation is R·(1, 2, 3), in U(5) and in row 5 of U.t.
    let (t5, ts) = (num(&s, "t5"), num(&s, "ts"));
    assert_eq!(ts.shape(), (500, 3));
    let x = rpy(&a, 4) * Vector3::new(1.0, 2.0, 3.0);
    for j in 0..3 {
        assert!((t5[j] - x[j]).abs() < 1e-14, "{t5}");
        assert_eq!(ts[(4, j)], t5[j]);
    }
}

#[test]
fn bad_uses_of_arrays_are_errors_that_keep_the_session() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run("A = [0.1 0.2 0.3; 0.4 0.5 0.6; 0 0 0]; R = SO3.rpy(A);")
        .unwrap();
    for (src, want) in [
        (
            "R * ones(3, 2)",
            "acts on a 3x3 matrix (a column each) or on one 3-vector, got 3x2",
        ),
        (
            "R * SO3.rpy(A(1:2, :))",
            "needs one length (or one object), got 3 and 2",
        ),
        ("R(4)", "index 4 is out of range 1..3"),
        ("R(1, 2)", "is indexed by one list"),
        ("R(1) = 3", "it cannot be indexed"),
        ("R.log()", "index one for the rest: R(1).log"),
        ("rpy2r(A)", "SO3.rpy(A) or SE3.rpy(A) makes an array"),
        ("R * UnitQuaternion()", "needs poses of one class"),
        (
            "x = SE3.rpy(zeros(1e6, 3))",
            "1000000 SE3 values take 12 doubles each",
        ),
        (
            "x = R(ones(1, 2e6))",
            "2000000 SO3 values take 9 doubles each",
        ),
        (
            "syms x; R * [x; 0; 0]",
            "cannot be combined with symbols: index one first, R(1)",
        ),
    ] {
        let e = s.run(src).unwrap_err();
        assert!(e.message.contains(want), "{src}: {e}");
        // Nothing typed is lost.
        assert!(
            matches!(s.var("R"), Some(Value::Array(a)) if a.len() == 3),
            "{src}"
        );
    }
    // As JSON (`pose eval --json`): each value as the object's JSON.
    let j = s.var("R").unwrap().to_json();
    assert_eq!(j["type"], "SO3 array");
    assert_eq!(j["values"].as_array().map(Vec::len), Some(3));
    assert_eq!(j["values"][2]["T"][0][0], 1.0);
    // Printed: each value under its index; past the print limit, a note.
    s.run("R(2:3)").unwrap();
    let out = s.take_output();
    assert!(
        out.starts_with("ans =\n  (1) =\n") && out.contains("  (2) =\n    1    0    0"),
        "{out}"
    );
    s.run("B = SO3.rpy(zeros(200000, 3))").unwrap();
    assert!(s
        .take_output()
        .contains("a SO3 array of 200000: more than 1000000 elements"));
}
