//! The typed API: group axioms and round trips on random elements of every group, checked
//! against nalgebra, and bad input rejected with a typed, explained error.

use nalgebra as na;
use pose_runtime::group::{LieGroup, PoseError};
use pose_runtime::types::{UnitQuaternion, SE2, SE3, SO2, SO3};

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn v3(&mut self) -> [f64; 3] {
        [self.f() * 2.0, self.f() * 2.0, self.f() * 2.0]
    }
}

fn axioms<G: LieGroup<Scalar = f64>>(a: G, b: G, c: G, tol: f64) {
    let ab_c = a.compose(&b).compose(&c);
    let a_bc = a.compose(&b.compose(&c));
    assert!(ab_c.distance(&a_bc) < tol, "associativity");
    assert!(
        a.compose(&G::identity()).distance(&a) < tol,
        "right identity"
    );
    assert!(
        G::identity().compose(&a).distance(&a) < tol,
        "left identity"
    );
    assert!(
        a.compose(&a.inverse()).distance(&G::identity()) < tol,
        "inverse"
    );
    assert!(G::exp(&a.log()).distance(&a) < tol, "exp(log(a)) = a");
}

#[test]
fn group_axioms_hold_for_every_group() {
    let mut r = Rng(3);
    for _ in 0..2000 {
        let s2 = |r: &mut Rng| SO2::new(r.f() * 3.0);
        axioms(s2(&mut r), s2(&mut r), s2(&mut r), 1e-14);
        let e2 = |r: &mut Rng| SE2::new(r.f(), r.f(), r.f() * 3.0);
        axioms(e2(&mut r), e2(&mut r), e2(&mut r), 1e-13);
        let s3 = |r: &mut Rng| <SO3 as LieGroup>::exp(&r.v3());
        axioms(s3(&mut r), s3(&mut r), s3(&mut r), 1e-13);
        let e3 = |r: &mut Rng| {
            let w = r.v3();
            SE3::from_parts(<SO3 as LieGroup>::exp(&w), r.v3())
        };
        axioms(e3(&mut r), e3(&mut r), e3(&mut r), 1e-12);
        let q = |r: &mut Rng| UnitQuaternion::new([r.f(), r.f(), r.f(), r.f()]).unwrap();
        axioms(q(&mut r), q(&mut r), q(&mut r), 1e-14);
    }
}

#[test]
fn composition_and_action_agree_with_nalgebra() {
    let mut r = Rng(11);
    for _ in 0..1000 {
        let (w1, w2, t, p) = (r.v3(), r.v3(), r.v3(), r.v3());
        let a = SE3::from_parts(<SO3 as LieGroup>::exp(&w1), t);
        let b = SE3::from_parts(<SO3 as LieGroup>::exp(&w2), p);
        let na_iso = |s: &SE3| na::Matrix4::from_row_slice(&s.matrix());
        let want = na_iso(&a) * na_iso(&b);
        let got = na::Matrix4::from_row_slice(&(a * b).matrix());
        assert!((want - got).abs().max() < 1e-13);
        let pw = na_iso(&a) * na::Vector4::new(p[0], p[1], p[2], 1.0);
        let pg = a * p;
        assert!((0..3).all(|i| (pw[i] - pg[i]).abs() < 1e-13));
        // Quaternion and matrix agree.
        let q = UnitQuaternion::from_so3(&a.rotation());
        assert!(q.components()[0] >= 0.0);
        assert!(q.to_so3().distance(&a.rotation()) < 1e-14);
        let v = q * p;
        let v2 = a.rotation() * p;
        assert!((0..3).all(|i| (v[i] - v2[i]).abs() < 1e-13));
    }
}

#[test]
fn constructors_round_trip_through_angles() {
    let r: SO3 = SO3::rpy(0.1, 0.2, 0.3);
    let a = r.to_rpy();
    assert!((a[0] - 0.1).abs() < 1e-15 && (a[1] - 0.2).abs() < 1e-15 && (a[2] - 0.3).abs() < 1e-15);
    let e = SO3::<f64>::eul(0.1, 0.2, 0.3).to_eul();
    assert!((e[0] - 0.1).abs() < 1e-15 && (e[2] - 0.3).abs() < 1e-15);
    let z = SO3::angvec(0.3, [0.0, 0.0, 2.0]).unwrap();
    assert!(z.distance(&SO3::rz(0.3)) < 1e-16);
    let f: SO3<f32> = SO3::rz(0.5f32);
    assert!((f.to_rpy()[2] - 0.5).abs() < 1e-6);
    assert!((SO2::<f64>::new(2.5).angle() - 2.5).abs() < 1e-15);
}

#[test]
fn bad_input_gets_a_typed_explained_error() {
    // Not orthonormal: says by how much.
    let e = SO3::from_matrix([1.0, 0.1, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]).unwrap_err();
    assert!(
        matches!(e, PoseError::NotOrthonormal { error, .. } if (error - 0.1).abs() < 1e-12),
        "{e:?}"
    );
    assert!(e.to_string().contains("from orthonormal"), "{e}");
    // A reflection: determinant −1.
    let e = SO3::from_matrix([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]).unwrap_err();
    assert_eq!(e, PoseError::Determinant { det: -1.0 });
    assert!(e.to_string().contains("-1 is a reflection"));
    // NaN: which entry.
    let e = SO3::from_matrix([1.0, 0.0, 0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 1.0]).unwrap_err();
    assert_eq!(e, PoseError::NonFinite { index: 4 });
    // Zero quaternion and zero axis.
    assert_eq!(
        UnitQuaternion::new([0.0; 4]).unwrap_err(),
        PoseError::ZeroNorm
    );
    assert_eq!(SO3::angvec(1.0, [0.0; 3]).unwrap_err(), PoseError::ZeroNorm);
    assert!(matches!(
        UnitQuaternion::new([1.0, f64::INFINITY, 0.0, 0.0]),
        Err(PoseError::NonFinite { index: 1 })
    ));
    // A homogeneous matrix with a bad bottom row.
    let mut m = SE3::transl(1.0, 2.0, 3.0).matrix();
    m[15] = 2.0;
    assert!(matches!(
        SE3::from_matrix(m),
        Err(PoseError::NotHomogeneous { .. })
    ));
    // Valid input is accepted, and a negative-scalar quaternion is made s >= 0.
    assert!(SE3::from_matrix(SE3::transl(1.0, 2.0, 3.0).matrix()).is_ok());
    let q = UnitQuaternion::new([-2.0, 0.0, 0.0, 0.0]).unwrap();
    assert_eq!(q.components(), [1.0, 0.0, 0.0, 0.0]);
}

#[test]
fn conversions_with_nalgebra_round_trip() {
    let mut r = Rng(17);
    for _ in 0..500 {
        let w = r.v3();
        let a = SE3::from_parts(<SO3 as LieGroup>::exp(&w), r.v3());
        let iso: na::Isometry3<f64> = a.into();
        let back: SE3 = iso.into();
        assert!(back.distance(&a) < 1e-14);
        let q: na::UnitQuaternion<f64> = UnitQuaternion::from_so3(&a.rotation()).into();
        assert!(
            (q.to_rotation_matrix().matrix() - na::Matrix3::from_row_slice(&a.rotation().matrix()))
                .abs()
                .max()
                < 1e-14
        );
        let q2: UnitQuaternion = q.into();
        assert!(q2.components()[0] >= 0.0);
        let s = SE2::new(r.f(), r.f(), r.f() * 3.0);
        let i2: na::Isometry2<f64> = s.into();
        let back2: SE2 = i2.into();
        assert!(back2.distance(&s) < 1e-15);
        let c: na::UnitComplex<f64> = SO2::new(0.7).into();
        assert!((c.angle() - 0.7).abs() < 1e-15);
    }
}
