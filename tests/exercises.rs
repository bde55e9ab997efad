//! The chapter's computational exercises (examples/exercises/*.m), each run as a user runs it
//! and its results checked against an independent computation: nalgebra's rotations,
//! products, inverses and `Matrix::exp`, a series summed here, or a derivation by hand.

use nalgebra::{DMatrix, Matrix3, Matrix4, Rotation3, UnitQuaternion, Vector3};
use pose::session::{Session, Value};
use pose::sym::symbolic::SymValue;
use std::path::PathBuf;

struct Run {
    s: Session,
    figures: Vec<String>,
}

fn run(file: &str) -> Run {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("examples/exercises")
        .join(file);
    let src = std::fs::read_to_string(&path).unwrap();
    let dir = std::env::temp_dir().join(format!("pose-ex-{}-{file}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut s = Session::with_plot_dir(dir.clone());
    s.run(&src).unwrap_or_else(|e| panic!("{file}: {e}"));
    let figures = s
        .figures()
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    Run { s, figures }
}

impl Run {
    fn m(&self, name: &str) -> DMatrix<f64> {
        match self.s.var(name) {
            Some(Value::Num(m)) => (**m).clone(),
            Some(Value::Pose(p)) => p.m(),
            other => panic!("{name}: {other:?}"),
        }
    }
    fn x(&self, name: &str) -> f64 {
        let m = self.m(name);
        assert_eq!(m.len(), 1, "{name} is a scalar");
        m[0]
    }
    fn sym(&self, name: &str) -> SymValue {
        match self.s.var(name) {
            Some(Value::Sym(v)) => v.clone(),
            other => panic!("{name}: {other:?}"),
        }
    }
}

fn close(a: &DMatrix<f64>, b: &[f64], tol: f64, what: &str) {
    // b is row-major.
    assert_eq!(a.len(), b.len(), "{what}: size");
    for i in 0..a.nrows() {
        for j in 0..a.ncols() {
            let w = b[i * a.ncols() + j];
            assert!(
                (a[(i, j)] - w).abs() <= tol,
                "{what}({i},{j}): {} vs {w}",
                a[(i, j)]
            );
        }
    }
}

fn rows3(m: &Matrix3<f64>) -> Vec<f64> {
    (0..9).map(|k| m[(k / 3, k % 3)]).collect()
}

fn rows4(m: &Matrix4<f64>) -> Vec<f64> {
    (0..16).map(|k| m[(k / 4, k % 4)]).collect()
}

/// Rz(y) Ry(p) Rx(r), by nalgebra.
fn rpy(r: f64, p: f64, y: f64) -> Matrix3<f64> {
    let ax = |v: Vector3<f64>, a: f64| {
        *Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(v), a).matrix()
    };
    ax(Vector3::z(), y) * ax(Vector3::y(), p) * ax(Vector3::x(), r)
}

#[test]
fn ex02_a_cube_moved_by_a_transform() {
    let r = run("ex02_cube.m");
    assert_eq!(r.figures.len(), 2);
    // 1 cube at the origin and 4 snapshots: 12 edges each.
    assert_eq!(
        r.figures[0].matches("<polyline class=\"plot\"").count(),
        5 * 12
    );
    assert_eq!(
        r.figures[1].matches("<polyline class=\"plot\"").count(),
        4 * 12
    );
    // The last snapshot about all axes, by nalgebra: rpy2tr(θ, θ, θ) on each vertex.
    let th = std::f64::consts::FRAC_PI_2;
    let rot = rpy(th, th, th);
    let q = r.m("Pall");
    let p0 = r.m("P0");
    assert_eq!(q.shape(), (3, 8));
    for j in 0..8 {
        let v = rot * Vector3::new(p0[(0, j)], p0[(1, j)], p0[(2, j)]);
        for i in 0..3 {
            assert!((q[(i, j)] - v[i]).abs() < 1e-12);
        }
        // The vertices are the cube's: every coordinate ±1/2.
        assert!((0..3).all(|i| (p0[(i, j)].abs() - 0.5).abs() < 1e-15));
    }
}

#[test]
fn ex04_a_2d_rotation_its_inverse_and_determinant() {
    let r = run("ex04_rot2.m");
    let rot = nalgebra::Rotation2::new(0.3);
    let v = rot * nalgebra::Vector2::new(1.0, 2.0);
    close(&r.m("v"), &[v.x, v.y], 1e-15, "v");
    close(&r.m("A"), &[1.0, 0.0, 0.0, 1.0], 1e-15, "inv(R)*R");
    close(&r.m("B"), &[1.0, 0.0, 0.0, 1.0], 1e-15, "R*inv(R)");
    assert!((r.x("dR") - 1.0).abs() < 1e-15 && (r.x("dRi") - 1.0).abs() < 1e-15);
    assert!(r.figures[0].contains("{R}"));
}

#[test]
fn ex05_a_3d_rotation_its_inverse_and_determinant() {
    let r = run("ex05_rot3.m");
    let rot = rpy(0.1, 0.2, 0.3);
    close(&r.m("R"), &rows3(&rot), 1e-15, "R");
    let v = rot * Vector3::new(1.0, 2.0, 3.0);
    close(&r.m("v"), v.as_slice(), 1e-14, "v");
    let i = rows3(&Matrix3::identity());
    close(&r.m("A"), &i, 1e-15, "inv(R)*R");
    close(&r.m("B"), &i, 1e-15, "R*inv(R)");
    assert!((r.x("dR") - 1.0).abs() < 1e-15 && (r.x("dRi") - 1.0).abs() < 1e-14);
    assert_eq!(r.figures.len(), 2, "trplot and tranimate");
    assert!(r.figures[1].contains("class=\"animation\""));
}

#[test]
fn ex06_terms_of_the_exponential_series() {
    let r = run("ex06_series.m");
    let v = Vector3::new(2.0, 3.0, 4.0).normalize() * 0.5;
    let s = Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0);
    let e = s.exp();
    // Partial sums here: the fewest terms within half a unit of the fourth decimal.
    let (mut sum, mut term, mut n) = (Matrix3::zeros(), Matrix3::identity(), 0);
    while (sum - e).abs().max() >= 0.5e-4 {
        sum += term;
        n += 1;
        term = term * s / n as f64;
    }
    assert_eq!(r.x("n"), n as f64);
    assert!(n >= 4, "more than the first few terms: {n}");
    close(&r.m("approx"), &rows3(&sum), 1e-15, "partial sum");
    close(&r.m("E"), &rows3(&e), 1e-14, "expm");
}

#[test]
fn ex08_five_ways_to_one_rotation() {
    let r = run("ex08_angvec.m");
    let axis = nalgebra::Unit::new_normalize(Vector3::new(2.0, 3.0, 4.0));
    let want = Rotation3::from_axis_angle(&axis, 0.5);
    for name in ["R1", "R2", "R3", "R4"] {
        close(&r.m(name), &rows3(want.matrix()), 1e-14, name);
    }
    let q = UnitQuaternion::from_axis_angle(&axis, 0.5);
    close(&r.m("qv"), &[q.w, q.i, q.j, q.k], 1e-15, "quaternion");
}

#[test]
fn ex10_a_transform_its_inverse_and_a_point() {
    let r = run("ex10_transform.m");
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&rpy(0.1, 0.2, 0.3));
    t[(0, 3)] = 1.0;
    t[(1, 3)] = 2.0;
    t[(2, 3)] = 3.0;
    close(&r.m("T"), &rows4(&t), 1e-15, "T");
    let p = t * nalgebra::Vector4::new(1.0, 2.0, 3.0, 1.0);
    close(&r.m("p"), p.as_slice(), 1e-14, "T*p");
    let i = rows4(&Matrix4::identity());
    close(&r.m("A"), &i, 1e-14, "inv(T)*T");
    close(&r.m("B"), &i, 1e-14, "T*inv(T)");
    assert!(r.figures[0].contains("class=\"animation\""));
}

#[test]
fn ex11_the_relative_rotation_both_ways() {
    let r = run("ex11_relative.m");
    let ra = Rotation3::from_axis_angle(&Vector3::x_axis(), 0.3)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), 0.2);
    let rb = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.5)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), -0.1);
    let rab = ra.inverse() * rb;
    close(&r.m("RAB"), &rows3(rab.matrix()), 1e-15, "RAB");
    close(&r.m("RBA"), &rows3(rab.inverse().matrix()), 1e-15, "RBA");
    let (axis, angle) = rab.axis_angle().unwrap();
    // Both ways: the same angle, opposite axes.
    assert!((r.x("thAB") - angle).abs() < 1e-14 && (r.x("thBA") - angle).abs() < 1e-14);
    close(&r.m("vAB"), axis.as_slice(), 1e-14, "vAB");
    close(&r.m("vBA"), (-axis.into_inner()).as_slice(), 1e-14, "vBA");
    // The twist of a pure rotation: no v, and w = θ·axis.
    let w = axis.into_inner() * angle;
    close(&r.m("SAB"), &[0.0, 0.0, 0.0, w.x, w.y, w.z], 1e-14, "twist");
}

#[test]
fn ex12_the_angles_from_the_symbolic_matrix() {
    let r = run("ex12_rpy_symbolic.m");
    // Under the ranges assumed, each extraction formula simplifies to its angle exactly.
    for (name, sym) in [("pitch", "p"), ("roll", "r"), ("yaw", "y")] {
        assert_eq!(r.sym(name).one_line(), sym, "{name}");
    }
    // R·z is the third column: checked at a point against nalgebra.
    let mut s = r.s;
    s.run("zn = double(subs(z, [r p y], [0.3 -0.4 1.2]));")
        .unwrap();
    let Some(Value::Num(zn)) = s.var("zn") else {
        panic!()
    };
    let col = rpy(0.3, -0.4, 1.2).column(2).into_owned();
    close(zn, col.as_slice(), 1e-15, "R*z");
}

#[test]
fn ex15_t_times_its_inverse_is_the_identity() {
    let r = run("ex15_tinv.m");
    for name in ["I1", "I2"] {
        let m = r.sym(name).to_matrix().unwrap();
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(m.entry(i, j).to_string(), if i == j { "1" } else { "0" });
            }
        }
    }
}

#[test]
fn ex16_the_inverse_is_not_the_transpose() {
    let r = run("ex16_transpose.m");
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(Rotation3::from_axis_angle(&Vector3::x_axis(), 0.3).matrix());
    t[(0, 3)] = 1.0;
    t[(1, 3)] = 2.0;
    t[(2, 3)] = 3.0;
    let d = t.try_inverse().unwrap() - t.transpose();
    close(&r.m("D"), &rows4(&d), 1e-14, "inv(T) - T'");
    // The 2-norm of D, by nalgebra's SVD.
    let n = d.svd(false, false).singular_values.max();
    assert!((r.x("nT") - n).abs() < 1e-12 && n > 1.0);
    assert!(r.x("nR") < 1e-15);
}

#[test]
fn ex17_rotation_about_a_point() {
    let r = run("ex17_rc.m");
    // By hand: T(c) R T(-c) = [R, c - R c; 0 1].
    let rc = r.sym("RC").to_matrix().unwrap();
    assert_eq!(rc.entry(0, 0).to_string(), "cos(theta)");
    let (th, cx, cy) = (2.0f64, 1.0, 2.0);
    let (c, s) = (th.cos(), th.sin());
    let want = [
        c,
        -s,
        cx - (c * cx - s * cy),
        s,
        c,
        cy - (s * cx + c * cy),
        0.0,
        0.0,
        1.0,
    ];
    close(&r.m("RCn"), &want, 1e-15, "RC");
    // And the book prints RC = [-0.4161 -0.9093 3.2347; 0.9093 -0.4161 1.9230; 0 0 1].
    close(
        &r.m("RCn"),
        &[
            -0.4161, -0.9093, 3.2347, 0.9093, -0.4161, 1.9230, 0.0, 0.0, 1.0,
        ],
        5e-5,
        "the book's RC",
    );
}

#[test]
fn ex18_negative_angles_round_trip() {
    let r = run("ex18_negative.m");
    let a = r.m("angles");
    let back = r.m("rpy_back");
    for k in 0..3 {
        // nalgebra's euler_angles returns (roll, pitch, yaw) of Rz Ry Rx: the same convention.
        let (ro, pi, ya) =
            Rotation3::from_matrix_unchecked(rpy(a[(k, 0)], a[(k, 1)], a[(k, 2)])).euler_angles();
        close(
            &back.rows(k, 1).into_owned(),
            &[ro, pi, ya],
            1e-14,
            "nalgebra",
        );
        close(
            &back.rows(k, 1).into_owned(),
            &[a[(k, 0)], a[(k, 1)], a[(k, 2)]],
            1e-14,
            "round trip",
        );
    }
    // ZYZ with a negative theta comes back different, as the same rotation.
    let e = r.m("eul_back");
    assert!(e[1] > 0.0 && (e[0] - 0.1).abs() > 1.0);
    assert!(r.x("same") < 1e-15);
}

#[test]
fn ex19_exponentials_of_matrices_do_not_add() {
    let r = run("ex19_exp.m");
    let sk = |v: Vector3<f64>| Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0);
    let (x, y) = (
        sk(Vector3::new(0.3, 0.0, 0.0)),
        sk(Vector3::new(0.0, 0.4, 0.0)),
    );
    let d = x.exp() * y.exp() - (x + y).exp();
    close(&r.m("D"), &rows3(&d), 1e-14, "D");
    assert!(r.x("nD") > 0.05);
    // The second-order term of the difference is the commutator's half; the rest is O(3).
    let c = (x * y - y * x) / 2.0;
    close(&r.m("C"), &rows3(&c), 1e-15, "C");
    assert!((d - c).abs().max() < 0.02);
}

#[test]
fn ex20_the_cameras_attitude() {
    let r = run("ex20_camera.m");
    // By hand: x = y × z = [0 0 -1] × [0 1 0] = [1 0 0]; the columns are x, y, z.
    close(
        &r.m("R"),
        &[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0],
        1e-15,
        "R",
    );
    // A rotation of −90° about x: q = cos 45° < −sin 45°, 0, 0 >.
    let Some(Value::Quat(q)) = r.s.var("q") else {
        panic!("q is a quaternion")
    };
    let h = std::f64::consts::FRAC_1_SQRT_2;
    for (g, w) in q.iter().zip([h, -h, 0.0, 0.0]) {
        assert!((g - w).abs() < 1e-15, "{q:?}");
    }
}
