//! The chapter's identities, derived by the simplifier: exact printed output, and every
//! simplification checked numerically against the unsimplified input.

use pose_sym::assume::parse_assumption;
use pose_sym::assume::Assumptions;
use pose_sym::construct::*;
use pose_sym::eval::eval;
use pose_sym::matrix::Matrix;
use pose_sym::quat::Quaternion;
use pose_sym::simplify::Simplifier;
use pose_sym::{Expr, Symbol};
use std::collections::BTreeMap;

fn s(n: &str) -> Expr {
    Expr::sym(n)
}

fn half_pi() -> Expr {
    Expr::pi() / Expr::int(2)
}

/// A deterministic pseudo-random stream in [lo, hi).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Checks that `a` and `b` agree at 50 random bindings of their symbols in (-3, 3).
fn assert_same_values(a: &Matrix, b: &Matrix) {
    assert_eq!(a.shape(), b.shape());
    let mut syms = std::collections::BTreeSet::new();
    for e in a.entries().iter().chain(b.entries()) {
        syms.extend(e.free_symbols());
    }
    let mut rng = Lcg(7);
    for _ in 0..50 {
        let env: BTreeMap<Symbol, f64> = syms
            .iter()
            .map(|x| (x.clone(), rng.next(-3.0, 3.0)))
            .collect();
        for (x, y) in a.entries().iter().zip(b.entries()) {
            let (u, v) = (eval(x, &env).unwrap(), eval(y, &env).unwrap());
            assert!(
                (u - v).abs() < 1e-9 * (1.0 + u.abs()),
                "{x} = {u} but {y} = {v}"
            );
        }
    }
}

fn simplified(m: &Matrix) -> Matrix {
    let out = Simplifier::new().simplify_matrix(m);
    assert!(!out.report.limit_hit(), "limit hit: {:?}", out.report);
    assert_same_values(m, &out.matrix);
    out.matrix
}

fn text(m: &Matrix) -> String {
    m.to_string()
}

#[test]
fn rot2_squared_is_rot2_of_twice_the_angle() {
    let r = rot2(&s("theta"));
    let out = simplified(&(&r * &r));
    assert_eq!(
        text(&out),
        " [ cos(2*theta), -sin(2*theta)]\n [ sin(2*theta),  cos(2*theta)]\n"
    );
    let out = simplified(&(&(&r * &r) * &r));
    assert_eq!(text(&out), text(&rot2(&(Expr::int(3) * s("theta")))));
}

#[test]
fn determinants_of_rotations_are_one() {
    let one = Matrix::new(1, 1, vec![Expr::one()]);
    let dets = [
        rot2(&s("theta")).det().unwrap(),
        rpy2r(&s("r"), &s("p"), &s("y"), RpyOrder::Zyx)
            .det()
            .unwrap(),
        eul2r(&s("phi"), &s("theta"), &s("psi")).det().unwrap(),
    ];
    for d in dets {
        assert_ne!(
            d,
            Expr::one(),
            "the determinant must be derived, not assumed"
        );
        let m = Matrix::new(1, 1, vec![d]);
        assert_eq!(simplified(&m), one);
    }
}

#[test]
fn rpy_matrices_are_orthonormal_in_every_order() {
    for order in [RpyOrder::Zyx, RpyOrder::Xyz, RpyOrder::Yxz] {
        let r = rpy2r(&s("r"), &s("p"), &s("y"), order);
        assert_eq!(simplified(&(&r.transpose() * &r)), Matrix::identity(3));
        assert_eq!(simplified(&(&r * &r.transpose())), Matrix::identity(3));
    }
}

#[test]
fn rotations_about_one_axis_add() {
    let out = simplified(&(&rotz(&s("a")) * &rotz(&s("b"))));
    assert_eq!(text(&out), text(&rotz(&(s("a") + s("b")))));
    assert_eq!(
        text(&out),
        " [ cos(a + b), -sin(a + b), 0]\n [ sin(a + b),  cos(a + b), 0]\n [          0,           0, 1]\n"
    );
}

#[test]
fn cyclic_and_anticyclic_rules_of_sect_2_2_1_3() {
    let t = s("theta");
    let h = half_pi();
    type R = fn(&Expr) -> Matrix;
    // (outer, inner, result, outer transposed on the left)
    let rules: [(R, R, R, bool); 6] = [
        (rotx, roty, rotz, false),
        (roty, rotz, rotx, false),
        (rotz, rotx, roty, false),
        (roty, rotx, rotz, true),
        (rotz, roty, rotx, true),
        (rotx, rotz, roty, true),
    ];
    for (outer, inner, result, anti) in rules {
        let o = outer(&h);
        let lhs = if anti {
            &(&o.transpose() * &inner(&t)) * &o
        } else {
            &(&o * &inner(&t)) * &o.transpose()
        };
        assert_eq!(simplified(&lhs), result(&t));
    }
}

#[test]
fn gimbal_lock_of_the_lunar_module() {
    let (p, y) = (s("p"), s("y"));
    let lhs = &(&roty(&p) * &rotz(&half_pi())) * &rotx(&y);
    let rhs = &rotz(&half_pi()) * &rotx(&(&p + &y));
    let out = simplified(&lhs);
    assert_eq!(text(&out), text(&simplified(&rhs)));
    assert_eq!(
        text(&out),
        " [ 0, -cos(p + y), sin(p + y)]\n [ 1,           0,          0]\n [ 0,  sin(p + y), cos(p + y)]\n"
    );
}

#[test]
fn a_pose_times_its_structural_inverse_is_the_identity() {
    let t = &transl(&s("x"), &s("y"), &s("z")) * &rpy2tr(&s("r"), &s("p"), &s("w"), RpyOrder::Zyx);
    let inv = t.inverse().unwrap();
    // Eq. 2.25: the inverse is structural, with no division.
    assert!(inv.entries().iter().all(|e| !e.to_string().contains('/')));
    assert_eq!(simplified(&(&t * &inv)), Matrix::identity(4));
    assert_eq!(simplified(&(&inv * &t)), Matrix::identity(4));
}

#[test]
fn roll_from_an_rpy_matrix_needs_the_pitch_range() {
    let r = rpy2r(&s("r"), &s("p"), &s("y"), RpyOrder::Zyx);
    let e = r.entry(2, 1).atan2(r.entry(2, 2));
    let mut asm = Assumptions::new();
    parse_assumption("p in (-pi/2, pi/2)", &mut asm).unwrap();
    parse_assumption("r in (-pi, pi]", &mut asm).unwrap();
    assert_eq!(Simplifier::with_assumptions(asm).simplify(&e), s("r"));
    // Without the pitch range cos(p) may be negative: atan2 must not be cancelled.
    let mut asm = Assumptions::new();
    parse_assumption("r in (-pi, pi]", &mut asm).unwrap();
    let out = Simplifier::with_assumptions(asm).simplify(&e);
    assert_ne!(out, s("r"));
    assert!(out.to_string().starts_with("atan2("), "{out}");
    // With pitch in (pi/2, 3pi/2) the factor is negative: the answer shifts by pi.
    let mut asm = Assumptions::new();
    parse_assumption("p in (pi/2, 3*pi/2)", &mut asm).unwrap();
    parse_assumption("r in (0, pi]", &mut asm).unwrap();
    assert_eq!(
        Simplifier::with_assumptions(asm).simplify(&e).to_string(),
        "r - pi"
    );
}

#[test]
fn unit_quaternion_times_its_conjugate_is_one() {
    let q = Quaternion::new(s("s"), s("x"), s("y"), s("z"));
    let mut asm = Assumptions::new();
    parse_assumption("s^2 + x^2 + y^2 + z^2 = 1", &mut asm).unwrap();
    let simp = Simplifier::with_assumptions(asm);
    let out = simp.simplify_all(&q.mul(&q.conj()).to_vec());
    assert_eq!(
        out.exprs,
        vec![Expr::one(), Expr::zero(), Expr::zero(), Expr::zero()]
    );
    // Without the side relation it is the squared norm.
    let out = Simplifier::new().simplify_all(&q.mul(&q.conj()).to_vec());
    assert_eq!(out.exprs[0].to_string(), "s^2 + x^2 + y^2 + z^2");
    // The rotation matrix of a unit quaternion in its familiar form.
    let r = simp.simplify_matrix(&q.to_rotation()).matrix;
    assert_eq!(r.entry(0, 0).to_string(), "1 - 2*y^2 - 2*z^2");
    assert_eq!(r.entry(0, 1).to_string(), "2*x*y - 2*s*z");
}

#[test]
fn rodrigues_about_z_is_rotz() {
    let r = angvec2r(&s("t"), &[Expr::zero(), Expr::zero(), Expr::int(2)]).unwrap();
    assert_eq!(simplified(&r), rotz(&s("t")));
    let e = simplified(&exp_so3(&[Expr::zero(), s("t"), Expr::zero()]));
    let mut asm = Assumptions::new();
    parse_assumption("t > 0", &mut asm).unwrap();
    let e = Simplifier::with_assumptions(asm).simplify_matrix(&e).matrix;
    assert_eq!(e, roty(&s("t")));
}

#[test]
fn limits_are_reported_and_the_best_form_returned() {
    let r = rpy2r(&s("r"), &s("p"), &s("y"), RpyOrder::Zyx);
    // The entries alone (`map` drops the word, which would decide RᵀR = I at once).
    let m = (&r.transpose() * &r).map(Expr::clone);
    let mut simp = Simplifier::new();
    simp.node_limit = 5;
    let out = simp.simplify_matrix(&m);
    assert_eq!(out.report.limit, Some(pose_sym::simplify::Limit::Nodes(5)));
    assert_same_values(&m, &out.matrix);
    let mut simp = Simplifier::new();
    simp.round_limit = 0;
    let out = simp.simplify_matrix(&m);
    assert_eq!(out.report.limit, Some(pose_sym::simplify::Limit::Rounds(0)));
    assert_same_values(&m, &out.matrix);
    let mut simp = Simplifier::new();
    simp.work_limit = 100;
    let out = simp.simplify_matrix(&m);
    assert_eq!(out.report.limit, Some(pose_sym::simplify::Limit::Work(100)));
    assert!(out.report.work > 100);
    assert_same_values(&m, &out.matrix);
    // Decided with the default budget, using a small part of it.
    let out = Simplifier::new().simplify_matrix(&m);
    assert_eq!(out.matrix, pose_sym::matrix::Matrix::identity(3));
    assert!(out.report.work < pose_sym::simplify::DEFAULT_WORK_LIMIT / 50);
}

#[test]
fn polynomial_identities_in_independent_angles_are_decided() {
    let (t, a, b) = (s("t"), s("a"), s("b"));
    let three = Expr::int(3);
    let zero_cases = [
        (&three * &t).sin() - &three * t.sin() + Expr::int(4) * t.sin().powi(3),
        (&t + half_pi()).cos() + t.sin(),
        (&t - Expr::pi()).sin() + t.sin(),
        (Expr::int(2) * &a + &b).cos()
            - ((Expr::int(2) * &a).cos() * b.cos() - (Expr::int(2) * &a).sin() * b.sin()),
        (&a - &b).sin().powi(2) + (&a - &b).cos().powi(2) - Expr::one(),
        (&t / Expr::int(2)).sin().powi(2) * Expr::int(2) - Expr::one() + t.cos(),
    ];
    for e in zero_cases {
        assert_eq!(Simplifier::new().simplify(&e), Expr::zero(), "{e}");
    }
    // A non-identity is not reduced to zero.
    let e = (Expr::int(2) * &t).sin() - t.sin();
    assert_ne!(Simplifier::new().simplify(&e), Expr::zero());
}
