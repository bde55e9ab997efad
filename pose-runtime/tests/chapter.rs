//! The chapter's numeric `>>` examples, with the book's printed numbers (to the printed
//! precision), through the classic and typed APIs. Where conventions.md says the book is
//! wrong, the right value is checked and the book's is related to it.

use nalgebra::{Matrix3, Vector3};
use pose_runtime::classic::*;
use pose_runtime::types::{UnitQuaternion, SO3};
use std::f64::consts::PI;

/// Agreement to the book's 4 printed decimals.
fn book<const R: usize, const C: usize>(got: &nalgebra::SMatrix<f64, R, C>, want: &[f64]) {
    let g: Vec<f64> = (0..R)
        .flat_map(|i| (0..C).map(move |j| got[(i, j)]))
        .collect();
    assert_eq!(g.len(), want.len());
    for (a, b) in g.iter().zip(want) {
        assert!((a - b).abs() <= 5e-5 + 1e-12, "got {g:?}\nbook {want:?}");
    }
}

#[test]
fn sect_2_1_1_rotation_in_2d() {
    let r = rot2(0.2);
    book(&r, &[0.9801, -0.1987, 0.1987, 0.9801]);
    assert!((r.determinant() - 1.0).abs() < 1e-15);
    assert!(((r * r).determinant() - 1.0).abs() < 1e-15);
    let r = rot2(0.3);
    let s = trlog2(&r);
    book(&s, &[0.0, -0.3, 0.3, 0.0]);
    book(&skew2(2.0), &[0.0, -2.0, 2.0, 0.0]);
    assert_eq!(vex2(&skew2(2.0)), 2.0);
    assert!((vex2(&s) - 0.3).abs() < 1e-15);
    book(&trexp2(vex2(&s)), &[0.9553, -0.2955, 0.2955, 0.9553]);
}

#[test]
fn sect_2_1_2_pose_in_2d() {
    let t1 = transl2(1.0, 2.0) * trot2(30f64.to_radians());
    book(&t1, &[0.8660, -0.5, 1.0, 0.5, 0.8660, 2.0, 0.0, 0.0, 1.0]);
    let t2 = transl2(2.0, 1.0);
    book(&t2, &[1.0, 0.0, 2.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0]);
    book(
        &(t1 * t2),
        &[0.8660, -0.5, 2.2321, 0.5, 0.8660, 3.8660, 0.0, 0.0, 1.0],
    );
    let p1 = t1.try_inverse().unwrap() * Vector3::new(3.0, 2.0, 1.0);
    book(&p1, &[1.7321, -1.0, 1.0]);
    // Rotation about the point C = (1, 2) (Sect. 2.1.2.2).
    let r = trot2(2.0);
    let rc = transl2(1.0, 2.0) * r * transl2(-1.0, -2.0);
    book(
        &rc,
        &[
            -0.4161, -0.9093, 3.2347, 0.9093, -0.4161, 1.9230, 0.0, 0.0, 1.0,
        ],
    );
    // Twist(T) for T = transl2(2, 3) * trot2(0.5) is ( 2.7082 2.4372; 0.5 ), and tw.T = T.
    let t = transl2(2.0, 3.0) * trot2(0.5);
    let tw = Twist2::from_matrix(&t);
    book(&Vector3::from(tw.s), &[2.7082, 2.4372, 0.5]);
    book(
        &tw.t(1.0),
        &[0.8776, -0.4794, 2.0, 0.4794, 0.8776, 3.0, 0.0, 0.0, 1.0],
    );
}

#[test]
fn sect_2_2_1_rotations_in_3d() {
    book(
        &rotx(PI / 2.0),
        &[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
    );
    book(
        &(rotx(PI / 2.0) * roty(PI / 2.0)),
        &[0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    );
    book(
        &(roty(PI / 2.0) * rotx(PI / 2.0)),
        &[0.0, 1.0, 0.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0],
    );
    // Euler angles (Sect. 2.2.1.2).
    let r = eul2r(0.1, 0.2, 0.3);
    book(
        &r,
        &[
            0.9021, -0.3836, 0.1977, 0.3875, 0.9216, 0.0198, -0.1898, 0.0587, 0.9801,
        ],
    );
    book(
        &(rotz(0.1) * roty(0.2) * rotz(0.3)),
        &[
            0.9021, -0.3836, 0.1977, 0.3875, 0.9216, 0.0198, -0.1898, 0.0587, 0.9801,
        ],
    );
    book(&tr2eul(&r, false), &[0.1, 0.2, 0.3]);
    let r = eul2r(0.1, -0.2, 0.3);
    book(
        &r,
        &[
            0.9021, -0.3836, -0.1977, 0.3875, 0.9216, -0.0198, 0.1898, -0.0587, 0.9801,
        ],
    );
    let g = tr2eul(&r, false);
    book(&g, &[-3.0416, 0.2, -2.8416]);
    book(
        &eul2r(g[0], g[1], g[2]),
        &[
            0.9021, -0.3836, -0.1977, 0.3875, 0.9216, -0.0198, 0.1898, -0.0587, 0.9801,
        ],
    );
    // theta = 0: phi = 0 and psi takes the sum.
    let r = eul2r(0.1, 0.0, 0.3);
    book(
        &r,
        &[0.9211, -0.3894, 0.0, 0.3894, 0.9211, 0.0, 0.0, 0.0, 1.0],
    );
    book(&tr2eul(&r, false), &[0.0, 0.0, 0.4]);
    // Roll-pitch-yaw.
    let r = rpy2r(0.1, 0.2, 0.3, RpyOrder::Zyx);
    book(
        &r,
        &[
            0.9363, -0.2751, 0.2184, 0.2896, 0.9564, -0.0370, -0.1987, 0.0978, 0.9752,
        ],
    );
    book(&tr2rpy(&r, RpyOrder::Zyx), &[0.1, 0.2, 0.3]);
    // Two vectors (Sect. 2.2.1.4).
    book(
        &oa2r(&Vector3::new(0.0, 1.0, 0.0), &Vector3::new(1.0, 0.0, 0.0)),
        &[0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0],
    );
    // Angle and axis (Sect. 2.2.1.5).
    let (th, v) = tr2angvec(&r);
    assert!((th - 0.3655).abs() < 5e-5);
    book(&v, &[0.1886, 0.5834, 0.7900]);
    book(
        &angvec2r(PI / 2.0, &Vector3::new(1.0, 0.0, 0.0)),
        &[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0],
    );
}

#[test]
fn sect_2_2_1_6_matrix_exponentials() {
    let r = rotx(0.3);
    book(
        &r,
        &[1.0, 0.0, 0.0, 0.0, 0.9553, -0.2955, 0.0, 0.2955, 0.9553],
    );
    let s = trlog(&r);
    book(&s, &[0.0, 0.0, 0.0, 0.0, 0.0, -0.3, 0.0, 0.3, 0.0]);
    book(&vex(&s), &[0.3, 0.0, 0.0]);
    // [th, w] = trlog(R): 0.3 about x.
    let w = vex(&s);
    assert!((w.norm() - 0.3).abs() < 1e-15);
    book(&(w / w.norm()), &[1.0, 0.0, 0.0]);
    book(
        &trexp(&w),
        &[1.0, 0.0, 0.0, 0.0, 0.9553, -0.2955, 0.0, 0.2955, 0.9553],
    );
    book(
        &skew(&Vector3::new(1.0, 2.0, 3.0)),
        &[0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0],
    );
    book(&vex(&skew(&Vector3::new(1.0, 2.0, 3.0))), &[1.0, 2.0, 3.0]);
}

#[test]
fn sect_2_2_1_7_unit_quaternions() {
    let q = UnitQuaternion::from_so3(
        &SO3::from_matrix(a9(&rpy2r(0.1, 0.2, 0.3, RpyOrder::Zyx))).unwrap(),
    );
    assert_eq!(q.to_string(), "0.98335 < 0.034271, 0.10602, 0.14357 >");
    let q = q * q;
    use pose_runtime::group::LieGroup;
    assert_eq!(
        q.inverse().to_string(),
        "0.93394 < -0.0674, -0.20851, -0.28236 >"
    );
    assert_eq!((q * q.inverse()).to_string(), "1 < 0, 0, 0 >");
    let r = Matrix3::from_row_slice(&q.to_so3().matrix());
    book(
        &r,
        &[
            0.7536, -0.4993, 0.4275, 0.5555, 0.8315, -0.0081, -0.3514, 0.2436, 0.9040,
        ],
    );
    book(
        &Vector3::from(q * [1.0, 0.0, 0.0]),
        &[0.7536, 0.5555, -0.3514],
    );
    // The classic functions agree.
    let qc = r2q(&rpy2r(0.1, 0.2, 0.3, RpyOrder::Zyx));
    book(&qc, &[0.98335, 0.034271, 0.10602, 0.14357]);
    book(
        &qvmul(&qqmul(&qc, &qc), &Vector3::new(1.0, 0.0, 0.0)),
        &[0.7536, 0.5555, -0.3514],
    );
}

fn a9(m: &Matrix3<f64>) -> [f64; 9] {
    core::array::from_fn(|k| m[(k / 3, k % 3)])
}

#[test]
fn sect_2_2_2_pose_in_3d_and_twists() {
    let t = transl(1.0, 0.0, 0.0) * trotx(PI / 2.0) * transl(0.0, 1.0, 0.0);
    book(
        &t,
        &[
            1.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0,
        ],
    );
    book(&t2r(&t), &[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0]);
    book(&transl_of(&t), &[1.0, 0.0, 1.0]);
    // tw = Twist(transl(1, 2, 3) * eul2tr(0.3, 0.4, 0.5)).
    let t = transl(1.0, 2.0, 3.0) * eul2tr(0.3, 0.4, 0.5);
    let tw = Twist3::from_matrix(&t);
    let s = nalgebra::Vector6::from(tw.s);
    let book_s = [1.1204, 1.6446, 3.1778, 0.041006, 0.4087, 0.78907];
    for (a, b) in s.iter().zip(book_s) {
        assert!((a - b).abs() < 5e-5, "{s:?}");
    }
    assert!((tw.theta() - 0.8896).abs() < 5e-5);
    // conventions.md: the book prints pitch = ωᵀv = 3.2256; the pitch is ωᵀv/|ω|².
    let w2 = tw.theta().powi(2);
    assert!((tw.pitch() * w2 - 3.2256).abs() < 5e-5);
    // The book's pole divides ω × v by |ω| only; the point on the axis divides by |ω|².
    book(&(tw.pole() * tw.theta()), &[0.0011, 0.8473, -0.4389]);
    book(
        &tw.t(1.0),
        &[
            t[(0, 0)],
            t[(0, 1)],
            t[(0, 2)],
            t[(0, 3)],
            t[(1, 0)],
            t[(1, 1)],
            t[(1, 2)],
            t[(1, 3)],
            t[(2, 0)],
            t[(2, 1)],
            t[(2, 2)],
            t[(2, 3)],
            0.0,
            0.0,
            0.0,
            1.0,
        ],
    );
}

#[test]
fn sect_2_3_1_normalization() {
    let mut r: Matrix3<f64> = Matrix3::identity();
    for _ in 0..100 {
        r *= rpy2r(0.2, 0.3, 0.4, RpyOrder::Zyx);
    }
    // The book's drift is 4.4409e-15; ours is of that order.
    assert!((r.determinant() - 1.0).abs() < 1e-13);
    let n = Matrix3::from_row_slice(&pose_runtime::kernels::so3_trnorm(&a9(&r)));
    assert!((n.determinant() - 1.0).abs() < 1e-15);
    assert!((n.transpose() * n - Matrix3::identity()).abs().max() < 1e-15);
}

#[test]
#[allow(clippy::approx_constant)] // 0.70711 is the book's printed value, checked as printed
fn sect_2_1_2_3_and_2_2_2_3_twist_constructors() {
    // tw = Twist('R', C) for C = (1, 2) is ( 2 -1; 1 ); tw.T(2) is RC; the pole is C.
    let tw = Twist2::revolute(&nalgebra::Vector2::new(1.0, 2.0));
    assert_eq!(tw.s, [2.0, -1.0, 1.0]);
    book(
        &tw.t(2.0),
        &[
            -0.4161, -0.9093, 3.2347, 0.9093, -0.4161, 1.9230, 0.0, 0.0, 1.0,
        ],
    );
    book(&tw.pole(), &[1.0, 2.0]);
    // tw = Twist('T', [1 1]) is ( 0.70711 0.70711; 0 ); tw.T(sqrt(2)) is transl2(1, 1).
    let tw = Twist2::prismatic(&nalgebra::Vector2::new(1.0, 1.0));
    book(&Vector3::from(tw.s), &[0.70711, 0.70711, 0.0]);
    book(
        &tw.t(2f64.sqrt()),
        &[1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0],
    );
    // 3D: Twist('R', [1 0 0], [0 0 0]) is (0 0 0; 1 0 0); tw.T(0.3) is trotx(0.3).
    let tw = Twist3::revolute(&Vector3::x(), &Vector3::zeros(), 0.0);
    assert_eq!(tw.s.map(|v| v.abs()), [0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    book(
        &tw.t(0.3),
        &[
            1.0, 0.0, 0.0, 0.0, 0.0, 0.9553, -0.2955, 0.0, 0.0, 0.2955, 0.9553, 0.0, 0.0, 0.0, 0.0,
            1.0,
        ],
    );
    let (m, d) = tw.line();
    book(&m, &[0.0, 0.0, 0.0]);
    book(&d, &[1.0, 0.0, 0.0]);
    // t2 = tw * tw is (0 0 0; 2 0 0), and tr2angvec(t2.T) is 2 rad about x.
    let t2 = tw.compose(&tw);
    book(
        &nalgebra::Vector6::from(t2.s),
        &[0.0, 0.0, 0.0, 2.0, 0.0, 0.0],
    );
    let (th, v) = tr2angvec(&t2r(&t2.t(1.0)));
    assert!((th - 2.0).abs() < 1e-15);
    book(&v, &[1.0, 0.0, 0.0]);
    // Twist('T', [0 1 0]).T(2) is transl(0, 2, 0).
    let tw = Twist3::prismatic(&Vector3::y());
    book(
        &tw.t(2.0),
        &[
            1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        ],
    );
    // Twist('R', [0 0 1], [2 3 2], 0.5).line is { 3 -2 0; 0 0 1 }.
    let tw = Twist3::revolute(&Vector3::z(), &Vector3::new(2.0, 3.0, 2.0), 0.5);
    let (m, d) = tw.line();
    book(&m, &[3.0, -2.0, 0.0]);
    book(&d, &[0.0, 0.0, 1.0]);
}
