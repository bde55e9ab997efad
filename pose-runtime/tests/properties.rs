//! Properties of the typed API (proptest, fixed seed): the group axioms on every group,
//! inverse, exp∘log and log∘exp, conversions round-tripping through every other
//! representation, the twelve sequences away from their singular sets, and accuracy at the
//! singular angles — each against an independent reference where one exists (nalgebra).

use nalgebra as na;
use pose_runtime::group::LieGroup;
use pose_runtime::plucker::Plucker;
use pose_runtime::types::{
    Quaternion, Sequence, UnitDualQuaternion, UnitQuaternion, VQPose, SE2, SE3, SO2, SO3,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::f64::consts::{FRAC_PI_2, PI};

fn config() -> Config {
    Config {
        cases: 512,
        rng_seed: RngSeed::Fixed(2026),
        failure_persistence: None,
        ..Config::default()
    }
}

fn angle() -> impl Strategy<Value = f64> {
    -PI..PI
}

fn vec3(r: f64) -> impl Strategy<Value = [f64; 3]> {
    [-r..r, -r..r, -r..r]
}

/// A rotation vector with angle in (0, π − 0.01).
fn rotvec() -> impl Strategy<Value = [f64; 3]> {
    (vec3(1.0), 0.0..PI - 0.01).prop_filter_map("non-zero axis", |(a, t)| {
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        (n > 1e-3).then(|| a.map(|x| x / n * t))
    })
}

fn so3() -> impl Strategy<Value = SO3> {
    rotvec().prop_map(|w| SO3::exp(&w))
}

fn se3() -> impl Strategy<Value = SE3> {
    (so3(), vec3(5.0)).prop_map(|(r, t)| SE3::from_parts(r, t))
}

fn se2() -> impl Strategy<Value = SE2> {
    (-5.0..5.0, -5.0..5.0, angle()).prop_map(|(x, y, t)| SE2::new(x, y, t))
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= tol * y.abs().max(1.0))
}

/// The group axioms, the inverse and the action, for any group.
fn axioms<G: LieGroup<Scalar = f64>>(a: G, b: G, c: G, p: G::Point, tol: f64) -> bool
where
    G::Point: Copy + AsRef<[f64]>,
{
    let assoc = a
        .compose(&b.compose(&c))
        .distance(&a.compose(&b).compose(&c))
        < tol;
    let ident = a.compose(&G::identity()).distance(&a) < tol
        && G::identity().compose(&a).distance(&a) < tol;
    let inv = a.compose(&a.inverse()).distance(&G::identity()) < tol;
    let act = close(
        a.compose(&b).act(&p).as_ref(),
        a.act(&b.act(&p)).as_ref(),
        tol,
    );
    assoc && ident && inv && act
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn so2_and_se2_are_groups(a in angle(), b in angle(), c in angle(), x in se2(), y in se2(), z in se2()) {
        prop_assert!(axioms(SO2::new(a), SO2::new(b), SO2::new(c), [1.0, 2.0], 1e-14));
        prop_assert!(axioms(x, y, z, [0.5, -1.0], 1e-13));
        // exp∘log and log∘exp.
        prop_assert!((SO2::exp(&SO2::new(a).log()).distance(&SO2::new(a))) < 1e-15);
        prop_assert!((SO2::new(a).log() - a).abs() < 1e-14);
        prop_assert!(SE2::exp(&x.log()).distance(&x) < 1e-13);
    }

    #[test]
    fn the_3d_groups_are_groups(a in se3(), b in se3(), c in se3(), p in vec3(3.0)) {
        prop_assert!(axioms(a.rotation(), b.rotation(), c.rotation(), p, 1e-14));
        prop_assert!(axioms(a, b, c, p, 1e-13));
        let q = |s: &SE3| UnitQuaternion::from_so3(&s.rotation());
        prop_assert!(axioms(q(&a), q(&b), q(&c), p, 1e-14));
        let v = |s: &SE3| VQPose::from(*s);
        prop_assert!(axioms(v(&a), v(&b), v(&c), p, 1e-13));
        let d = |s: &SE3| UnitDualQuaternion::from(*s);
        prop_assert!(axioms(d(&a), d(&b), d(&c), p, 1e-13));
    }

    #[test]
    fn composition_matches_nalgebra(a in se3(), b in se3(), p in vec3(3.0)) {
        let iso = |s: &SE3| na::Isometry3::<f64>::from(*s);
        let want = iso(&a) * iso(&b);
        let got = na::Isometry3::<f64>::from(a * b);
        prop_assert!((want.to_homogeneous() - got.to_homogeneous()).abs().max() < 1e-13);
        let w = iso(&a) * na::Point3::from(p);
        let g = a * p;
        prop_assert!(close(&g, w.coords.as_slice(), 1e-13));
        // The other two representations of the same poses compose to the same pose.
        let vq = VQPose::from(a) * VQPose::from(b);
        let dq = UnitDualQuaternion::from(a) * UnitDualQuaternion::from(b);
        prop_assert!(vq.to_se3().distance(&(a * b)) < 1e-13);
        prop_assert!(dq.to_se3().distance(&(a * b)) < 1e-13);
    }

    #[test]
    fn exp_and_log_round_trip(w in rotvec(), v in vec3(3.0)) {
        // log∘exp on so(3) and se(3) (angle below π), exp∘log on the groups.
        let r = SO3::exp(&w);
        prop_assert!(close(&r.log(), &w, 1e-12));
        let q = UnitQuaternion::exp(&w);
        prop_assert!(close(&q.log(), &w, 1e-12));
        prop_assert!(q.to_so3().distance(&r) < 1e-14);
        let s = [v[0], v[1], v[2], w[0], w[1], w[2]];
        for g in [SE3::exp(&s).log(), VQPose::exp(&s).log(), UnitDualQuaternion::exp(&s).log()] {
            prop_assert!(close(&g, &s, 1e-11), "{g:?} vs {s:?}");
        }
        // nalgebra's exponential of the generator.
        let m = na::Matrix3::new(0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0).exp();
        let want: Vec<f64> = (0..9).map(|k| m[(k / 3, k % 3)]).collect();
        prop_assert!(close(&r.matrix(), &want, 1e-13));
    }

    #[test]
    fn conversions_round_trip_through_every_representation(a in se3()) {
        let r = a.rotation();
        // SO3 → quaternion → SO3, → angle-vector → SO3, → rpy → SO3, → Euler → SO3.
        prop_assert!(UnitQuaternion::from_so3(&r).to_so3().distance(&r) < 1e-14);
        let (t, v) = r.to_angvec();
        prop_assert!(SO3::angvec(t, v).unwrap().distance(&r) < 1e-13);
        prop_assert!((0.0..=PI).contains(&t));
        let [ro, pi, ya] = r.to_rpy();
        prop_assert!(SO3::rpy(ro, pi, ya).distance(&r) < 1e-13);
        let [ph, th, ps] = r.to_eul();
        prop_assert!(SO3::eul(ph, th, ps).distance(&r) < 1e-13);
        // SE3 → vector–quaternion → SE3, → dual quaternion → SE3, → twist → SE3.
        prop_assert!(VQPose::from(a).to_se3().distance(&a) < 1e-14);
        prop_assert!(UnitDualQuaternion::from(a).to_se3().distance(&a) < 1e-14);
        prop_assert!(SE3::exp(&a.to_twist()).distance(&a) < 1e-12);
        // nalgebra's quaternion of the same rotation (up to sign).
        let nq = na::UnitQuaternion::from_rotation_matrix(&na::Rotation3::from(r));
        let q = UnitQuaternion::from_so3(&r).components();
        let s = if nq.w * q[0] < 0.0 { -1.0 } else { 1.0 };
        prop_assert!(close(&q, &[s * nq.w, s * nq.i, s * nq.j, s * nq.k], 1e-14));
    }

    #[test]
    fn twelve_sequences_round_trip_away_from_singular_sets(a in angle(), b in 0.05..(PI - 0.05), c in angle()) {
        for seq in Sequence::ALL {
            let mid = if seq.is_eulerian() { b } else { b - FRAC_PI_2 };
            let r = SO3::from_sequence(seq, [a, mid, c]);
            let back = r.to_sequence(seq);
            prop_assert!(close(&back, &[a, mid, c], 1e-12), "{seq:?}: {back:?} vs {:?}", [a, mid, c]);
        }
    }

    #[test]
    fn gimbal_lock_still_reproduces_the_matrix(a in angle(), c in angle(), up in any::<bool>()) {
        let p = if up { FRAC_PI_2 } else { -FRAC_PI_2 };
        let r = SO3::rpy(a, p, c);
        let [ro, pi, ya] = r.to_rpy();
        prop_assert_eq!(ro, 0.0);
        prop_assert!(SO3::rpy(ro, pi, ya).distance(&r) < 1e-12);
        for seq in Sequence::ALL {
            let mid = if seq.is_eulerian() { if up { 0.0 } else { PI } } else { p };
            let r = SO3::from_sequence(seq, [a, mid, c]);
            let back = r.to_sequence(seq);
            prop_assert!(SO3::from_sequence(seq, back).distance(&r) < 1e-12, "{seq:?}");
        }
    }

    #[test]
    fn quaternion_algebra_matches_nalgebra(a in [-3.0..3.0f64, -3.0..3.0, -3.0..3.0, -3.0..3.0], b in [-3.0..3.0f64, -3.0..3.0, -3.0..3.0, -3.0..3.0], k in -2.0..2.0f64) {
        let (p, q) = (Quaternion::new(a[0], a[1], a[2], a[3]), Quaternion::new(b[0], b[1], b[2], b[3]));
        let (np, nq) = (na::Quaternion::new(a[0], a[1], a[2], a[3]), na::Quaternion::new(b[0], b[1], b[2], b[3]));
        let v = |q: &na::Quaternion<f64>| [q.w, q.i, q.j, q.k];
        prop_assert!(close(&(p * q).components(), &v(&(np * nq)), 1e-13));
        prop_assert!(close(&(p + q).components(), &v(&(np + nq)), 1e-15));
        prop_assert!(close(&(p - q).components(), &v(&(np - nq)), 1e-15));
        prop_assert!(close(&(p * k).components(), &v(&(np * k)), 1e-15));
        prop_assert!(close(&p.conj().components(), &v(&np.conjugate()), 1e-15));
        prop_assert!((p.norm() - np.norm()).abs() < 1e-14);
        if let Ok(u) = p.unit() {
            let n = na::UnitQuaternion::new_normalize(np);
            let s = if n.w < 0.0 { -1.0 } else { 1.0 };
            prop_assert!(close(&u.components(), &[s * n.w, s * n.i, s * n.j, s * n.k], 1e-14));
        }
    }

    #[test]
    fn slerp_and_interp_follow_the_geodesic(a in se3(), b in se3(), s in 0.0..1.0f64) {
        let (qa, qb) = (UnitQuaternion::from_so3(&a.rotation()), UnitQuaternion::from_so3(&b.rotation()));
        let got = qa.slerp(&qb, s).components();
        let na_q = |q: &UnitQuaternion| {
            let c = q.components();
            na::UnitQuaternion::new_normalize(na::Quaternion::new(c[0], c[1], c[2], c[3]))
        };
        let want = na_q(&qa).slerp(&na_q(&qb), s);
        let sign = if want.w * got[0] < 0.0 { -1.0 } else { 1.0 };
        prop_assert!(close(&got, &[sign * want.w, sign * want.i, sign * want.j, sign * want.k], 1e-12));
        prop_assert!(a.interp(&b, 0.0).distance(&a) < 1e-12);
        prop_assert!(a.interp(&b, 1.0).distance(&b) < 1e-11);
        // The Toolbox's interpolation is nalgebra's lerp_slerp: translation linear, rotation
        // along the geodesic.
        let want = na::Isometry3::from(a).lerp_slerp(&na::Isometry3::from(b), s);
        let got = na::Isometry3::<f64>::from(a.interp(&b, s));
        prop_assert!((want.to_homogeneous() - got.to_homogeneous()).abs().max() < 1e-12);
    }

    #[test]
    fn lines_through_two_points(p in vec3(3.0), q in vec3(3.0), r in vec3(3.0), s in -2.0..2.0f64) {
        prop_assume!((0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>() > 1e-2);
        let l = Plucker::from_points(p, q).unwrap();
        // Points of the line are at distance 0; the nearest point is orthogonal to w.
        let on: [f64; 3] = core::array::from_fn(|i| p[i] + s * (q[i] - p[i]));
        prop_assert!(l.distance_to_point(&on) < 1e-12);
        let x = l.point();
        let w = l.direction();
        prop_assert!((x[0] * w[0] + x[1] * w[1] + x[2] * w[2]).abs() < 1e-12);
        // The closest point to r: r − closest is orthogonal to w, and as far as the distance.
        let c = l.closest(&r);
        let d: [f64; 3] = core::array::from_fn(|i| r[i] - c[i]);
        prop_assert!((d[0] * w[0] + d[1] * w[1] + d[2] * w[2]).abs() < 1e-11);
        let dn = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        prop_assert!((dn - l.distance_to_point(&r)).abs() < 1e-12);
        // A parallel line through r is as far as r is.
        let m = Plucker::from_points(r, core::array::from_fn(|i| r[i] + w[i])).unwrap();
        prop_assert!((l.distance(&m) - dn).abs() < 1e-11);
        prop_assert!((l.distance(&m) - m.distance(&l)).abs() < 1e-11);
    }

    #[test]
    fn f32_follows_f64(w in rotvec(), t in vec3(5.0)) {
        let a = SE3::from_parts(SO3::exp(&w), t);
        let w32 = w.map(|x| x as f32);
        let b = SE3::from_parts(SO3::<f32>::exp(&w32), t.map(|x| x as f32));
        let (m64, m32) = (a.matrix(), b.matrix());
        prop_assert!(m64.iter().zip(&m32).all(|(x, y)| (x - f64::from(*y)).abs() < 1e-5));
    }
}

#[test]
fn accuracy_at_the_singular_angles() {
    for t in [0.0, 1e-12, 1e-8, 1e-4, PI - 1e-10, PI] {
        for axis in [[1.0, 0.0, 0.0], [0.0, 0.6, 0.8], [0.48, -0.6, 0.64]] {
            let w = axis.map(|x: f64| x * t);
            let r = SO3::exp(&w);
            // Against nalgebra's general matrix exponential.
            let m = na::Matrix3::new(0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0).exp();
            let want: Vec<f64> = (0..9).map(|k| m[(k / 3, k % 3)]).collect();
            assert!(close(&r.matrix(), &want, 1e-14), "exp at {t}");
            let back = r.log();
            let q = UnitQuaternion::exp(&w);
            if t < PI {
                assert!(close(&back, &w, 1e-14), "SO3 log at {t}: {back:?}");
                assert!(close(&q.log(), &w, 1e-14), "quaternion log at {t}");
            } else {
                // At exactly π the axis sign is a choice: the rotation must be the same.
                assert!(SO3::exp(&back).distance(&r) < 1e-14, "SO3 log at π");
                assert!(UnitQuaternion::exp(&q.log()).to_so3().distance(&r) < 1e-14);
            }
            let s = [0.3, -0.2, 0.1, w[0], w[1], w[2]];
            let g = SE3::exp(&s);
            assert!(SE3::exp(&g.log()).distance(&g) < 1e-12, "SE3 log at {t}");
        }
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    use pose_runtime::group::PoseError;
    assert_eq!(UnitQuaternion::new([0.0; 4]), Err(PoseError::ZeroNorm));
    assert!(matches!(
        UnitQuaternion::new([1.0, f64::NAN, 0.0, 0.0]),
        Err(PoseError::NonFinite { index: 1 })
    ));
    assert!(matches!(
        SO3::from_matrix([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]),
        Err(PoseError::Determinant { .. })
    ));
    assert!(matches!(
        SO3::oa([1.0, 0.0, 0.0], [0.0; 3]),
        Err(PoseError::ZeroNorm)
    ));
    assert!(matches!(
        SO3::oa([1.0, 0.0, 0.0], [2.0, 0.0, 0.0]),
        Err(PoseError::NotOrthonormal { .. } | PoseError::NonFinite { .. })
    ));
    assert_eq!(
        Plucker::from_points([1.0, 2.0, 3.0], [1.0, 2.0, 3.0]),
        Err(PoseError::ZeroNorm)
    );
    let e = Plucker::new([1.0, 0.0, 0.0], [1.0, 0.0, 0.0]).unwrap_err();
    assert!(e.to_string().contains("from orthogonal"), "{e}");
    assert!(matches!(
        UnitDualQuaternion::normalize([0.0; 8]),
        Err(PoseError::ZeroNorm)
    ));
    let d = UnitDualQuaternion::normalize([2.0f64, 0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0]).unwrap();
    let a = d.as_array();
    assert!((a[0] - 1.0).abs() < 1e-15 && a[4].abs() < 1e-15, "{a:?}");
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn division_composes_with_the_inverse(a in se3(), b in se3(), w in rotvec()) {
        let iso = |s: &SE3| na::Isometry3::<f64>::from(*s);
        let want = (iso(&a) * iso(&b).inverse()).to_homogeneous();
        let got = na::Isometry3::<f64>::from(a / b).to_homogeneous();
        prop_assert!((want - got).abs().max() < 1e-13);
        let q = UnitQuaternion::exp(&w);
        prop_assert!((q / q).distance(&UnitQuaternion::identity()) < 1e-15);
        // [theta, w] = trlog(R) against nalgebra's angle and axis.
        let r = na::Rotation3::from_scaled_axis(na::Vector3::from(w));
        let (t, axis) = pose_runtime::classic::trlog_angle_axis(r.matrix());
        let (na_axis, na_t) = r.axis_angle().unwrap();
        prop_assert!((t - na_t).abs() < 1e-9 && (axis - na_axis.into_inner()).norm() < 1e-9);
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn nalgebra_conversions_round_trip(a in se3(), t in angle()) {
        let r2 = SO2::new(t);
        let n2: na::Rotation2<f64> = r2.into();
        prop_assert!((n2.angle() - t).abs() < 1e-14);
        prop_assert!(SO2::from(n2).distance(&r2) < 1e-15);
        prop_assert!(SO2::from(na::UnitComplex::from_angle(t)).distance(&r2) < 1e-15);
        let m3: na::Matrix3<f64> = a.rotation().into();
        prop_assert!(SO3::try_from(m3).unwrap().distance(&a.rotation()) < 1e-15);
        let m4: na::Matrix4<f64> = a.into();
        prop_assert!((m4 - na::Isometry3::from(a).to_homogeneous()).abs().max() < 1e-14);
        prop_assert!(SE3::try_from(m4).unwrap().distance(&a) < 1e-15);
        let v = VQPose::from(a);
        let i: na::Isometry3<f64> = v.into();
        prop_assert!(VQPose::from(i).distance(&v) < 1e-15);
        prop_assert!(SE3::from(i).distance(&a) < 1e-14);
    }
}

#[test]
fn matrices_that_are_not_poses_do_not_convert() {
    use pose_runtime::group::PoseError;
    assert!(matches!(
        SO3::try_from(na::Matrix3::new(
            1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0
        )),
        Err(PoseError::NotOrthonormal { .. })
    ));
    let mut m = na::Matrix4::identity();
    m[(3, 0)] = 1.0;
    assert!(matches!(
        SE3::try_from(m),
        Err(PoseError::NotHomogeneous { .. })
    ));
}
