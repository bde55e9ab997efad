//! Every constructor and conversion of the chapter's Tables 2.1–2.3, in the session as the
//! tables name them (functions, static factories, methods, and methods in functional form),
//! each checked against nalgebra (rotations, `Matrix::exp`, quaternions) or a round trip
//! through another representation; and the classic functions on symbols, substituted and
//! compared with their numeric side.

use nalgebra::{DMatrix, Matrix3, Matrix4, Rotation3, Unit, Vector3};
use pose::session::{Session, Value};

fn session() -> Session {
    let mut s = Session::with_plot_dir(std::env::temp_dir().join("pose-tables"));
    s.run(
        "th = 0.3; e = [0.1 0.2 0.3]; R2 = rot2(th); T2 = trot2(th) * transl2(1, 2);\n\
         R = rpy2r(e); T = transl(1, 2, 3) * rpy2tr(e);",
    )
    .unwrap();
    s
}

/// The value of `expr` as a matrix (objects as their matrix, quaternions as [s v]).
fn val(s: &mut Session, expr: &str) -> DMatrix<f64> {
    s.run(&format!("X__ = {expr};"))
        .unwrap_or_else(|e| panic!("{expr}: {e}"));
    match s.var("X__") {
        Some(Value::Num(m)) => (**m).clone(),
        Some(Value::Pose(p)) => p.m(),
        Some(Value::Quat(q)) => DMatrix::from_row_slice(1, 4, q),
        Some(Value::Twist2(t)) => DMatrix::from_row_slice(3, 1, &t.s),
        Some(Value::Twist3(t)) => DMatrix::from_row_slice(6, 1, &t.s),
        other => panic!("{expr}: {other:?}"),
    }
}

fn check(s: &mut Session, expr: &str, want: &DMatrix<f64>) {
    let got = val(s, expr);
    let flat = |m: &DMatrix<f64>| m.iter().copied().collect::<Vec<_>>();
    let (g, w) = (flat(&got), flat(want));
    assert_eq!(g.len(), w.len(), "{expr}: {got} vs {want}");
    // Vectors compare as vectors, whichever way they stand.
    let (got_v, want_v) = (
        got.nrows() == 1 || got.ncols() == 1,
        want.nrows() == 1 || want.ncols() == 1,
    );
    assert!(
        got.shape() == want.shape() || (got_v && want_v),
        "{expr}: shape {:?}",
        got.shape()
    );
    for (a, b) in g.iter().zip(&w) {
        assert!((a - b).abs() < 1e-12, "{expr}: {got} vs {want}");
    }
}

fn rot(axis: Vector3<f64>, a: f64) -> Matrix3<f64> {
    *Rotation3::from_axis_angle(&Unit::new_normalize(axis), a).matrix()
}

fn d<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_iterator(R, C, m.iter().copied())
}

fn row(v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_row_slice(1, v.len(), v)
}

fn h(r: &Matrix3<f64>, t: [f64; 3]) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    m[(0, 3)] = t[0];
    m[(1, 3)] = t[1];
    m[(2, 3)] = t[2];
    m
}

fn h2(th: f64, x: f64, y: f64) -> nalgebra::Matrix3<f64> {
    let (c, s) = (th.cos(), th.sin());
    nalgebra::Matrix3::new(c, -s, x, s, c, y, 0.0, 0.0, 1.0)
}

#[test]
fn table_2_1_two_dimensions() {
    let mut s = session();
    let th = 0.3f64;
    let r2 = d(nalgebra::Rotation2::new(th).matrix());
    let t_th = d(&h2(th, 0.0, 0.0));
    let t12 = d(&h2(0.0, 1.0, 2.0));
    // T2 = trot2(θ)·transl2(1, 2): its translation is R·(1, 2).
    let t2 = h2(th, 0.0, 0.0) * h2(0.0, 1.0, 2.0);
    let t2d = d(&t2);
    let (tx, ty) = (t2[(0, 2)], t2[(1, 2)]);
    // se(2) of a twist (v, ω), exponentiated by nalgebra.
    let se2 =
        |v: [f64; 3]| nalgebra::Matrix3::new(0.0, -v[2], v[0], v[2], 0.0, v[1], 0.0, 0.0, 0.0);
    let e2 = |v: [f64; 3]| d(&se2(v).exp());
    for (expr, want) in [
        // t
        ("transl2([1 2])", t12.clone()),
        // A prismatic twist has a unit direction, as the Toolbox's.
        (
            "Twist('T', [1 2]).S",
            row(&[1.0 / 5f64.sqrt(), 2.0 / 5f64.sqrt(), 0.0]),
        ),
        ("SE2([1 2])", t12.clone()),
        // θ
        ("rot2(th)", r2.clone()),
        ("trot2(th)", t_th.clone()),
        ("Twist('R', [1 2]).S", row(&[2.0, -1.0, 1.0])),
        ("SO2(th)", r2.clone()),
        ("SE2(th)", t_th.clone()),
        // R
        ("r2t(R2)", t_th.clone()),
        ("SO2(R2)", r2.clone()),
        ("SE2(R2)", t_th.clone()),
        // T
        ("transl2(T2)", row(&[tx, ty])),
        ("t2r(T2)", r2.clone()),
        ("SE2(T2)", t2d.clone()),
        ("expm(skewa(Twist(T2).S))", t2d.clone()),
        // twist vector
        ("trexp2(th)", r2.clone()),
        ("trexp2([1 2 th])", e2([1.0, 2.0, th])),
        ("Twist([1 2 th]).S", row(&[1.0, 2.0, th])),
        ("SO2.exp(th)", r2.clone()),
        ("SE2.exp([1 2 th])", e2([1.0, 2.0, th])),
        // Twist
        ("Twist([1 2 th]).T", e2([1.0, 2.0, th])),
        ("Twist([1 2 th]).SE", e2([1.0, 2.0, th])),
        // SO2
        ("SO2(th).theta", row(&[th])),
        ("SO2(th).R", r2.clone()),
        ("SO2(th).T", t_th.clone()),
        ("SO2(th).log", d(&nalgebra::Matrix2::new(0.0, -th, th, 0.0))),
        ("SO2(th).SE2", t_th.clone()),
        // SE2
        ("SE2(T2).t", row(&[tx, ty])),
        ("SE2(T2).theta", row(&[th])),
        ("SE2(T2).R", r2.clone()),
        ("SE2(T2).T", t2d.clone()),
        ("expm(SE2(T2).log)", t2d.clone()),
        ("SE2(T2).Twist.T", t2d.clone()),
        ("SE2(T2).SO2", r2.clone()),
    ] {
        check(&mut s, expr, &want);
    }
}

#[test]
fn table_2_2_three_dimensions() {
    let mut s = session();
    let (a, b, c) = (0.1f64, 0.2, 0.3);
    let rpy = rot(Vector3::z(), c) * rot(Vector3::y(), b) * rot(Vector3::x(), a);
    let eul = rot(Vector3::z(), a) * rot(Vector3::y(), b) * rot(Vector3::z(), c);
    let av = rot(Vector3::x(), 0.3);
    let t = h(&Matrix3::identity(), [1.0, 2.0, 3.0]) * h(&rpy, [0.0; 3]);
    let (r, tt) = (d(&rpy), d(&t));
    let q = nalgebra::UnitQuaternion::from_matrix(&rpy);
    let qv = row(&[q.w, q.i, q.j, q.k]);
    let skew = |w: [f64; 3]| Matrix3::new(0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0);
    let se3 = |v: [f64; 6]| {
        let mut m = Matrix4::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&skew([v[3], v[4], v[5]]));
        m[(0, 3)] = v[0];
        m[(1, 3)] = v[1];
        m[(2, 3)] = v[2];
        d(&m.exp())
    };
    let tw = [1.0, 2.0, 3.0, 0.1, 0.2, 0.3];
    let so3e = d(&skew([0.1, 0.2, 0.3]).exp());
    let (ang, axis) = {
        let (ax, an) = Rotation3::from_matrix_unchecked(rpy).axis_angle().unwrap();
        (an, ax.into_inner())
    };
    let t3 = |m: &Matrix3<f64>| d(&h(m, [0.0; 3]));
    let cases: Vec<(&str, DMatrix<f64>)> = vec![
        (
            "transl([1 2 3])",
            d(&h(&Matrix3::identity(), [1.0, 2.0, 3.0])),
        ),
        (
            "Twist('T', [1 2 3]).S",
            row(&[
                1.0 / 14f64.sqrt(),
                2.0 / 14f64.sqrt(),
                3.0 / 14f64.sqrt(),
                0.0,
                0.0,
                0.0,
            ]),
        ),
        ("SE3([1 2 3])", d(&h(&Matrix3::identity(), [1.0, 2.0, 3.0]))),
        ("eul2r(e)", d(&eul)),
        ("eul2tr(e)", t3(&eul)),
        ("UnitQuaternion.eul(e).R", d(&eul)),
        ("SO3.eul(e)", d(&eul)),
        ("SE3.eul(e)", t3(&eul)),
        ("rpy2r(e)", r.clone()),
        ("rpy2tr(e)", t3(&rpy)),
        ("UnitQuaternion.rpy(e)", qv.clone()),
        ("SO3.rpy(e)", r.clone()),
        ("SE3.rpy(e)", t3(&rpy)),
        ("angvec2r(0.3, [1 0 0])", d(&av)),
        ("angvec2tr(0.3, [1 0 0])", t3(&av)),
        ("UnitQuaternion.angvec(0.3, [1 0 0]).R", d(&av)),
        ("SO3.angvec(0.3, [1 0 0])", d(&av)),
        ("SE3.angvec(0.3, [1 0 0])", t3(&av)),
        // R
        ("eul2r(tr2eul(R))", r.clone()),
        ("tr2rpy(R)", row(&[a, b, c])),
        ("angvec2r(tr2angvec(R), axis_)", r.clone()),
        ("r2t(R)", t3(&rpy)),
        ("trexp(trlog(R))", r.clone()),
        ("UnitQuaternion(R)", qv.clone()),
        ("SO3(R)", r.clone()),
        ("SE3(R)", t3(&rpy)),
        // T
        ("transl(T)", row(&[1.0, 2.0, 3.0])),
        ("eul2r(tr2eul(T))", r.clone()),
        ("tr2rpy(T)", row(&[a, b, c])),
        ("t2r(T)", r.clone()),
        ("expm(trlog(T))", tt.clone()),
        ("Twist(T).T", tt.clone()),
        ("UnitQuaternion(T)", qv.clone()),
        ("SO3(T)", r.clone()),
        ("SE3(T)", tt.clone()),
        // twist vector
        ("trexp([0.1 0.2 0.3])", so3e.clone()),
        ("trexp([1 2 3 0.1 0.2 0.3])", se3(tw)),
        ("Twist([1 2 3 0.1 0.2 0.3]).S", row(&tw)),
        ("SO3.exp([0.1 0.2 0.3])", so3e.clone()),
        ("SE3.exp([1 2 3 0.1 0.2 0.3])", se3(tw)),
        // Twist
        ("Twist([1 2 3 0.1 0.2 0.3]).T", se3(tw)),
        ("Twist([1 2 3 0.1 0.2 0.3]).SE", se3(tw)),
        // UnitQuaternion
        ("eul2r(UnitQuaternion(R).toeul)", r.clone()),
        ("UnitQuaternion(R).torpy", row(&[a, b, c])),
        ("UnitQuaternion(R).R", r.clone()),
        ("UnitQuaternion(R).T", t3(&rpy)),
        ("UnitQuaternion(R).SO3", r.clone()),
        ("UnitQuaternion(R).SE3", t3(&rpy)),
        // SO3
        ("SO3(R).torpy", row(&[a, b, c])),
        ("eul2r(SO3(R).toeul)", r.clone()),
        ("SO3(R).R", r.clone()),
        ("SO3(R).T", t3(&rpy)),
        ("expm(SO3(R).log)", r.clone()),
        ("SO3(R).UnitQuaternion", qv.clone()),
        ("SO3(R).SE3", t3(&rpy)),
        // SE3
        ("SE3(T).t", row(&[1.0, 2.0, 3.0])),
        ("SE3(T).torpy", row(&[a, b, c])),
        ("SE3(T).R", r.clone()),
        ("SE3(T).T", tt.clone()),
        ("expm(SE3(T).log)", tt.clone()),
        ("SE3(T).Twist.T", tt.clone()),
        ("SE3(T).UnitQuaternion", qv.clone()),
        ("SE3(T).SO3", r.clone()),
    ];
    s.run(&format!("axis_ = [{} {} {}];", axis[0], axis[1], axis[2]))
        .unwrap();
    check(&mut s, "tr2angvec(R)", &row(&[ang]));
    for (expr, want) in &cases {
        check(&mut s, expr, want);
    }
}

#[test]
fn table_2_3_classic_to_objects() {
    let mut s = session();
    let pairs = [
        ("rot2(th)", "SO2(th)"),
        ("trot2(th)", "SE2(th)"),
        ("transl2(1, 2)", "SE2(1, 2)"),
        ("rotx(th)", "SO3.Rx(th)"),
        ("roty(th)", "SO3.Ry(th)"),
        ("rotz(th)", "SO3.Rz(th)"),
        ("trotx(th)", "SE3.Rx(th)"),
        ("troty(th)", "SE3.Ry(th)"),
        ("trotz(th)", "SE3.Rz(th)"),
        ("transl([1 2 3])", "SE3([1 2 3])"),
        ("eul2r(e)", "SO3.eul(e)"),
        ("rpy2r(e)", "SO3.rpy(e)"),
        ("eul2tr(e)", "SE3.eul(e)"),
        ("rpy2tr(e)", "SE3.rpy(e)"),
        ("angvec2r(th, [1 2 3])", "SO3.angvec(th, [1 2 3])"),
        ("angvec2tr(th, [1 2 3])", "SE3.angvec(th, [1 2 3])"),
        ("oa2r([0 1 0], [0 0 1])", "SO3.oa([0 1 0], [0 0 1])"),
        ("oa2tr([0 1 0], [0 0 1])", "SE3.oa([0 1 0], [0 0 1])"),
        ("transl(T)", "SE3(T).transl"),
        ("tr2eul(R)", "SO3(R).toeul"),
        ("tr2rpy(R)", "SO3(R).torpy"),
        ("tr2rpy(T)", "torpy(SE3(T))"),
        ("tr2eul(T)", "toeul(SE3(T))"),
        ("tr2angvec(R)", "SO3(R).toangvec"),
        ("trexp([0.1 0.2 0.3])", "SO3.exp([0.1 0.2 0.3])"),
        ("trexp([1 2 3 0.1 0.2 0.3])", "SE3.exp([1 2 3 0.1 0.2 0.3])"),
        ("trlog(R)", "SO3(R).log"),
        ("trlog(T)", "SE3(T).log"),
    ];
    for (classic, object) in pairs {
        let want = val(&mut s, classic);
        check(&mut s, object, &want);
    }
    // .plot draws what trplot draws.
    s.run("SO3(R).plot; trplot(R); SE3(T).plot();").unwrap();
}

#[test]
fn classic_functions_on_symbols_agree_with_their_numeric_side() {
    let mut s = session();
    s.run("syms a b c x y z real").unwrap();
    let at = "[a b c x y z], [0.3 -0.4 1.1 1 -2 0.5]";
    for f in [
        "rot2(a)",
        "trot2(a)",
        "transl2(x, y)",
        "rotx(a)",
        "roty(a)",
        "rotz(a)",
        "trotx(a)",
        "transl(x, y, z)",
        "eul2r(a, b, c)",
        "eul2tr(a, b, c)",
        "rpy2r(a, b, c)",
        "rpy2r(a, b, c, 'xyz')",
        "rpy2tr(a, b, c)",
        "angvec2r(a, [1 2 3])",
        "skew([x y z])",
        "r2t(rotx(a))",
        "t2r(trotx(a) * transl(x, y, z))",
        "trexp(skew([x y z]))",
        "e2h([x y z])",
        "h2e([x y z 2])",
        "tr2rpy(rpy2r(a, b, c))",
        "UnitQuaternion([cos(a) sin(a) 0 0]).R",
    ] {
        let sym = val(&mut s, &format!("double(subs({f}, {at}))"));
        // The same text with the names holding numbers: the numeric side.
        let mut n = session();
        n.run("a = 0.3; b = -0.4; c = 1.1; x = 1; y = -2; z = 0.5;")
            .unwrap();
        let want = val(&mut n, f);
        let (g, w): (Vec<f64>, Vec<f64>) = (
            sym.iter().copied().collect(),
            want.iter().copied().collect(),
        );
        assert_eq!(g.len(), w.len(), "{f}");
        for (p, q) in g.iter().zip(&w) {
            assert!((p - q).abs() < 1e-13, "{f}: {sym} vs {want}");
        }
    }
}
