//! The Lie calculus of `pose_sym::lie` as symbolic identities, each decided by the simplifier
//! (the difference of the two sides simplifies to zero, entry by entry).

use pose_sym::assume::Assumptions;
use pose_sym::calculus::diff;
use pose_sym::construct::{rotx, roty, rotz, skew};
use pose_sym::lie::{ad, adjoint, jacobian, Form, Tangent, Which};
use pose_sym::simplify::Simplifier;
use pose_sym::{Expr, Matrix, Symbol};

fn s(n: &str) -> Expr {
    Expr::sym(n)
}

#[track_caller]
fn zero(simp: &Simplifier, what: &str, a: &Matrix, b: &Matrix) {
    let d = simp.simplify_matrix(&a.try_sub(b).unwrap());
    for (i, e) in d.matrix.entries().iter().enumerate() {
        assert!(e.is_zero(), "{what}: entry {i} is {e}, not 0");
    }
}

fn vec3(a: &str, b: &str, c: &str) -> Vec<Expr> {
    vec![s(a), s(b), s(c)]
}

fn col(m: &Matrix, t: &[Expr]) -> Vec<Expr> {
    m.try_mul(&Matrix::column(t.to_vec()))
        .unwrap()
        .entries()
        .to_vec()
}

#[test]
fn adjoint_of_a_product_is_the_product_of_adjoints() {
    let simp = Simplifier::new();
    // SE(3): x = (Rz(a)·Ry(b), t), y = (Rx(c), u).
    let r1 = rotz(&s("a")).try_mul(&roty(&s("b"))).unwrap();
    let r2 = rotx(&s("c"));
    let (t, u) = (vec3("t1", "t2", "t3"), vec3("u1", "u2", "u3"));
    let r12 = r1.try_mul(&r2).unwrap();
    let t12: Vec<Expr> = col(&r1, &u).iter().zip(&t).map(|(x, y)| x + y).collect();
    let lhs = adjoint(&r12, Some(&t12));
    let rhs = adjoint(&r1, Some(&t))
        .try_mul(&adjoint(&r2, Some(&u)))
        .unwrap();
    zero(&simp, "Ad(xy) = Ad(x) Ad(y) in SE(3)", &lhs, &rhs);
    // SE(2).
    let (p, q) = (
        pose_sym::construct::rot2(&s("a")),
        pose_sym::construct::rot2(&s("b")),
    );
    let (t, u) = (vec![s("t1"), s("t2")], vec![s("u1"), s("u2")]);
    let t12: Vec<Expr> = col(&p, &u).iter().zip(&t).map(|(x, y)| x + y).collect();
    let lhs = adjoint(&p.try_mul(&q).unwrap(), Some(&t12));
    let rhs = adjoint(&p, Some(&t))
        .try_mul(&adjoint(&q, Some(&u)))
        .unwrap();
    zero(&simp, "Ad(xy) = Ad(x) Ad(y) in SE(2)", &lhs, &rhs);
}

#[test]
fn adjoint_of_unit_quaternions_is_multiplicative_under_the_unit_norm() {
    // Ad(q) = R(q) in the shared-doubling form, which is a rotation only when |q| = 1.
    let q = |p: &str| ["s", "x", "y", "z"].map(|c| s(&format!("{p}{c}")));
    let (a, b) = (q("a"), q("b"));
    let mut asm = Assumptions::new();
    for v in [&a, &b] {
        asm.assume_relation(
            Expr::add(v.iter().map(|x| x.powi(2)).collect()),
            Expr::one(),
        );
    }
    let simp = Simplifier::with_assumptions(asm);
    let quat = |v: &[Expr; 4]| {
        pose_sym::quat::Quaternion::new(v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone())
    };
    let r = |v: &[Expr]| Matrix::new(3, 3, pose_sym::codegen::model::quat_to_matrix(v));
    let ab = quat(&a).mul(&quat(&b)).to_vec();
    zero(
        &simp,
        "R(a⊗b) = R(a) R(b)",
        &r(&ab),
        &r(&a).try_mul(&r(&b)).unwrap(),
    );
}

#[test]
fn right_jacobian_is_the_left_at_the_opposite_vector() {
    let simp = Simplifier::new();
    for (t, xi) in [
        (Tangent::SO3, vec3("w1", "w2", "w3")),
        (Tangent::SE2, vec3("v1", "v2", "w")),
        (
            Tangent::SE3,
            ["v1", "v2", "v3", "w1", "w2", "w3"].map(s).to_vec(),
        ),
    ] {
        let neg: Vec<Expr> = xi.iter().map(|x| -x).collect();
        for form in [Form::Exact, Form::Series] {
            for (r, l) in [
                (Which::Right, Which::Left),
                (Which::RightInverse, Which::LeftInverse),
            ] {
                zero(
                    &simp,
                    &format!("{t:?} {r:?}(ξ) = {l:?}(−ξ), {form:?}"),
                    &jacobian(t, r, &xi, form),
                    &jacobian(t, l, &neg, form),
                );
            }
        }
    }
}

#[test]
fn inverse_jacobians_are_inverses_about_one_axis() {
    // About z: Jr⁻¹·Jr = I for every θ > 0, decided over the half-angle identities.
    let mut asm = Assumptions::new();
    asm.assume_positive("theta");
    let simp = Simplifier::with_assumptions(asm);
    let th = s("theta");
    let w = vec![Expr::zero(), Expr::zero(), th.clone()];
    for (j, ji) in [
        (Which::Right, Which::RightInverse),
        (Which::Left, Which::LeftInverse),
    ] {
        let a = jacobian(Tangent::SO3, j, &w, Form::Exact);
        let b = jacobian(Tangent::SO3, ji, &w, Form::Exact);
        zero(
            &simp,
            &format!("{ji:?}·{j:?} = I"),
            &b.try_mul(&a).unwrap(),
            &Matrix::identity(3),
        );
    }
    // se(2) with ω = θ: the same, with the moment column.
    let xi = vec![s("v1"), s("v2"), th.clone()];
    let a = jacobian(Tangent::SE2, Which::Right, &xi, Form::Exact);
    let b = jacobian(Tangent::SE2, Which::RightInverse, &xi, Form::Exact);
    zero(
        &simp,
        "se(2) Jr⁻¹·Jr = I",
        &b.try_mul(&a).unwrap(),
        &Matrix::identity(3),
    );
}

#[test]
fn derivative_of_a_rotation_about_z_is_skew_z_times_r() {
    let simp = Simplifier::new();
    let th = Symbol::new("theta");
    let r = rotz(&Expr::symbol(&th));
    let dr = r.map(|e| diff(e, &th));
    let want = skew(&[Expr::zero(), Expr::zero(), Expr::one()])
        .unwrap()
        .try_mul(&r)
        .unwrap();
    zero(&simp, "d/dθ rotz(θ) = [z]× rotz(θ)", &dr, &want);
    // And ad(ξ) in so(3) is the skew matrix: the derivative of Ad(Exp(tω)) at t = 0.
    let w = vec3("w1", "w2", "w3");
    zero(
        &simp,
        "ad(ω) = [ω]×",
        &ad(Tangent::SO3, &w),
        &skew(&w).unwrap(),
    );
}
