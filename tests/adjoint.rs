//! `T.Ad` and `tw.ad` in the session (spatialmath's names), numerically against nalgebra's
//! block construction and symbolically through pose_sym::lie.

use nalgebra as na;
use pose::session::{Session, Value};

fn num(s: &Session, name: &str) -> na::DMatrix<f64> {
    match s.var(name) {
        Some(Value::Num(m)) => (**m).clone(),
        other => panic!("{name} is {other:?}"),
    }
}

#[test]
fn adjoint_of_a_pose_and_of_a_twist() {
    let mut s = Session::new();
    s.run("T = SE3(1, 2, 3) * SE3.Rx(0.3); A = T.Ad; R = T.R; t = T.t;\ntw = Twist([1 2 3 0.1 0.2 0.3]); a = tw.ad;\nB = SE2(1, 2, 0.5).Ad; C = SO3.Rz(0.5).Ad; D = Twist([1 2 0.3]).ad;")
        .unwrap();
    let (a, r, t) = (num(&s, "A"), num(&s, "R"), num(&s, "t"));
    let r3 = na::Matrix3::from_fn(|i, j| r[(i, j)]);
    let tx = na::Vector3::new(t[0], t[1], t[2]).cross_matrix();
    let mut want = na::DMatrix::zeros(6, 6);
    want.view_mut((0, 0), (3, 3)).copy_from(&r3);
    want.view_mut((0, 3), (3, 3)).copy_from(&(tx * r3));
    want.view_mut((3, 3), (3, 3)).copy_from(&r3);
    assert!((a - want).abs().max() < 1e-15);
    // ad(v, ω) = [ω×, v×; 0, ω×].
    let ad = num(&s, "a");
    let (v, w) = (
        na::Vector3::new(1.0, 2.0, 3.0),
        na::Vector3::new(0.1, 0.2, 0.3),
    );
    let mut want = na::DMatrix::zeros(6, 6);
    want.view_mut((0, 0), (3, 3)).copy_from(&w.cross_matrix());
    want.view_mut((0, 3), (3, 3)).copy_from(&v.cross_matrix());
    want.view_mut((3, 3), (3, 3)).copy_from(&w.cross_matrix());
    assert!((ad - want).abs().max() < 1e-15);
    let b = num(&s, "B");
    let (c5, s5) = (0.5f64.cos(), 0.5f64.sin());
    let want = na::DMatrix::from_row_slice(3, 3, &[c5, -s5, 2.0, s5, c5, -1.0, 0.0, 0.0, 1.0]);
    assert!((b - want).abs().max() < 1e-15);
    assert!(
        (num(&s, "C")
            - na::DMatrix::from_row_slice(3, 3, &[c5, -s5, 0.0, s5, c5, 0.0, 0.0, 0.0, 1.0]))
        .abs()
        .max()
            < 1e-15
    );
    let want = na::DMatrix::from_row_slice(3, 3, &[0.0, -0.3, 2.0, 0.3, 0.0, -1.0, 0.0, 0.0, 0.0]);
    assert!((num(&s, "D") - want).abs().max() < 1e-15);
    // A class without an adjoint says so, and the session keeps its variables.
    assert!(s.run("q = UnitQuaternion(SO3.Rx(0.1)); q.Ad").is_err());
    assert!(s.var("A").is_some());
}

#[test]
fn symbolic_adjoint_is_multiplicative() {
    let mut s = Session::new();
    s.run("syms a b x y z real\nT1 = SE3(rotz(a)) * SE3(x, y, z); T2 = SE3(rotx(b));\nd = simplify((T1 * T2).Ad - T1.Ad * T2.Ad)")
        .unwrap();
    let out = s.take_output();
    assert!(!out.contains("sin") && !out.contains("cos"), "{out}");
    assert_eq!(out.matches('0').count(), 36, "{out}");
}
