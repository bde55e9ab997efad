//! Kernels that return a value and its tangent-space Jacobians, and the differentiation of a
//! user's kernel body with respect to its arguments' tangents.
//!
//! Convention: right perturbations, x ⊕ δ = x·Exp(δ), tangents ordered as the chapter
//! orders a twist (v then ω); a Jacobian J of y = f(x) satisfies f(x ⊕ δ) ≈ f(x) ⊕ J δ
//! (for a vector result, ⊕ is +). With the option `"split"` a `VQPose` or `SE3` is perturbed as
//! SymForce's Pose3 is: R ⊕ δθ = R·Exp(δθ), t ⊕ δt = t + δt (tangent (δt, δθ)).
//!
//! | spec call | returns |
//! |---|---|
//! | `compose_with_jacobians(a, b)` | `(a·b, J_a, J_b)`: `Ad(b⁻¹)`, `I` |
//! | `between_with_jacobians(a, b)` | `(a⁻¹·b, J_a, J_b)`: `−Ad((a⁻¹b)⁻¹)`, `I` |
//! | `inverse_with_jacobian(a)` | `(a⁻¹, −Ad(a))` |
//! | `act_with_jacobians(a, p)` | `(a·p, J_a, J_p)`: `[R, −R p×]`, `R` |
//! | `exp_with_jacobian(ξ)` | `(Exp ξ, Jr(ξ))` |
//! | `log_with_jacobian(a)` | `(Log a, Jr⁻¹(Log a))` |
//! | `right_jacobian(ξ)`, `left_jacobian(ξ)`, `right_jacobian_inverse(ξ)`, `left_jacobian_inverse(ξ)` | the matrix |
//! | `adjoint(a)` | `Ad(a)` |
//! | `ad(ξ)` | `ad(ξ)` |
//! | `hat(ξ)`, `vee(X)` | the algebra's matrix (`skew`, `skewa`) and back (`vex`, `vexa`) |
//! | `with_jacobians(body, x, …)` | `(body, ∂body/∂x, …)` by the chain rule |
//! | `jacobian(body, x, …)` | `∂body/∂x, …` alone |
//!
//! ```
//! let k = pose_sym::codegen::generate_str(
//!     "pub fn q(a: UnitQuaternion, b: UnitQuaternion) -> (UnitQuaternion, Mat3, Mat3) { compose_with_jacobians(a, b) }",
//! ).unwrap();
//! assert!(k.ops.total() <= 56, "{}", k.ops.total());
//! assert!(k.source().contains("-> ([T; 4], [T; 9], [T; 9])"));
//! ```

use super::emit::Body;
use super::model::{lets, mat, quat, quat_to_matrix, Fresh, Kind, OpError, Value};
use crate::expr::{Expr, Func, Symbol};
use crate::lie::{self, hat3, mul, Form, Tangent, Which};
use crate::matrix::Matrix;

/// The spec functions this module defines, each with the number of values it takes:
/// checked once, before any argument is looked at.
pub const FUNCTIONS: &[(&str, usize)] = &[
    ("compose_with_jacobians", 2),
    ("between_with_jacobians", 2),
    ("inverse_with_jacobian", 1),
    ("act_with_jacobians", 2),
    ("exp_with_jacobian", 1),
    ("log_with_jacobian", 1),
    ("right_jacobian", 1),
    ("left_jacobian", 1),
    ("right_jacobian_inverse", 1),
    ("left_jacobian_inverse", 1),
    ("adjoint", 1),
    ("ad", 1),
    ("hat", 1),
    ("vee", 1),
];

/// Whether `name` is one of this module's spec functions.
pub fn defines(name: &str) -> bool {
    FUNCTIONS.iter().any(|(n, _)| *n == name)
}

/// The tangent space of a group kind (or of a tangent kind itself).
pub fn tangent_of(kind: Kind) -> Option<Tangent> {
    Some(match kind {
        Kind::SO2 | Kind::Scalar => Tangent::SO2,
        Kind::SE2 | Kind::Twist2 => Tangent::SE2,
        Kind::SO3 | Kind::UnitQuaternion | Kind::Vec(3) => Tangent::SO3,
        Kind::SE3 | Kind::VQPose | Kind::UnitDualQuaternion | Kind::Twist3 => Tangent::SE3,
        _ => return None,
    })
}

fn group_tangent(kind: Kind) -> Result<Tangent, OpError> {
    match kind {
        Kind::Scalar
        | Kind::Vec(_)
        | Kind::Twist2
        | Kind::Twist3
        | Kind::Mat(_)
        | Kind::Jac(..) => Err(format!("{} is not a group element", kind.name())),
        k => tangent_of(k).ok_or_else(|| format!("{} is not a group element", k.name())),
    }
}

/// The rotation matrix and (for SE(n)) the translation of a group element's entries.
fn rt(kind: Kind, a: &[Expr]) -> (Matrix, Option<Vec<Expr>>) {
    match kind {
        Kind::SO2 | Kind::SE2 => {
            let r = Matrix::new(2, 2, vec![a[0].clone(), -&a[1], a[1].clone(), a[0].clone()]);
            (r, (kind == Kind::SE2).then(|| a[2..4].to_vec()))
        }
        Kind::SO3 => (mat(3, a), None),
        Kind::SE3 => (mat(3, a), Some(a[9..12].to_vec())),
        Kind::UnitQuaternion => (Matrix::new(3, 3, quat_to_matrix(a)), None),
        Kind::VQPose => (
            Matrix::new(3, 3, quat_to_matrix(&a[3..7])),
            Some(a[..3].to_vec()),
        ),
        _ => {
            // A unit dual quaternion: t = 2 d r*.
            let t = quat(&a[4..])
                .mul(&quat(&a[..4]).conj())
                .scale(&Expr::int(2));
            (
                Matrix::new(3, 3, quat_to_matrix(&a[..4])),
                Some(t.v.to_vec()),
            )
        }
    }
}

fn neg(m: &Matrix) -> Matrix {
    m.map(|e| -e)
}

/// `Ad(x⁻¹)` from x's rotation and translation: the adjoint of (Rᵀ, −Rᵀt).
fn adjoint_inverse(r: &Matrix, t: &Option<Vec<Expr>>) -> Matrix {
    let rt = r.transpose();
    let ti = t.as_ref().map(|t| {
        mul(&rt, &Matrix::column(t.clone()))
            .entries()
            .iter()
            .map(|e| -e)
            .collect::<Vec<_>>()
    });
    lie::adjoint(&rt, ti.as_deref())
}

/// A body whose leaves are `value` then each matrix's entries.
fn leaf(value: &[Expr], jacobians: &[Matrix]) -> Body {
    let mut v = value.to_vec();
    for j in jacobians {
        v.extend(j.entries().iter().cloned());
    }
    Body::Leaf(v)
}

/// `body` with, after each leaf ξ, one Jacobian of the exponential at ξ (a branch on θ² to
/// its series); ξ's entries are bound to temporaries first.
fn append_exp_jacobian(
    fresh: &mut Fresh,
    tangent: Tangent,
    which: Which,
    body: &Body,
    keep: bool,
) -> Body {
    body.flat_map(&mut |xi| {
        let names = fresh.names(xi.len());
        let x: Vec<Expr> = names.iter().map(Expr::symbol).collect();
        let j = exp_jacobian(tangent, which, &x, if keep { &x } else { &[] });
        lets(names, xi.to_vec(), j)
    })
}

/// `prefix` then one Jacobian of the exponential at ξ: a branch on θ² between its series and
/// its closed form (so(2)'s, `[1]`, needs none).
fn exp_jacobian(tangent: Tangent, which: Which, xi: &[Expr], prefix: &[Expr]) -> Body {
    if tangent == Tangent::SO2 {
        return leaf(prefix, &[Matrix::identity(1)]);
    }
    let arm = |form: Form| leaf(prefix, &[lie::jacobian(tangent, which, xi, form)]);
    Body::Branch {
        cond: Expr::call(
            Func::Lt,
            vec![tangent.angle_squared(xi), tangent.series_below()],
        ),
        then: Box::new(arm(Form::Series)),
        otherwise: Box::new(arm(Form::Exact)),
    }
}

/// The tangent space of a tangent-vector argument of `op`.
fn tangent_arg(op: &str, kind: Kind) -> Result<Tangent, OpError> {
    match kind {
        Kind::Scalar | Kind::Vec(3) | Kind::Twist2 | Kind::Twist3 => {
            Ok(tangent_of(kind).expect("a tangent kind"))
        }
        other => Err(format!(
            "`{op}` takes a tangent vector (Scalar, Vec3, Twist2, Twist3), not {}",
            other.name()
        )),
    }
}

/// ω = Log q and Jr⁻¹(ω) = I + ½[ω]× + D[ω]×² from the quaternion itself: with s ≥ 0 (q's
/// sign flipped if not), D = (1 − (θ/2)·cot(θ/2))/θ² from the quarter angle
/// (`model::quat_log_factors`) costs no further trigonometry; near 0, D = 1/12.
fn quat_log_jr_inverse(fresh: &mut Fresh, q: &[Expr]) -> Body {
    let v = &q[1..4];
    let n2n = fresh.names(1);
    let n2 = Expr::symbol(&n2n[0]);
    let mut arm = |sign: i64, small: bool| {
        let (f, d) = super::model::quat_log_factors(&q[0], &n2, sign, small);
        let wn = fresh.names(3);
        let w: Vec<Expr> = wn.iter().map(Expr::symbol).collect();
        let j = lie::so3_form(&w, &Expr::frac(1, 2), &d);
        lets(wn, v.iter().map(|x| &f * x).collect(), leaf(&w, &[j]))
    };
    let tiny = Expr::call(Func::Lt, vec![n2.clone(), Expr::frac(1, 10_i64.pow(16))]);
    let mut by_sign = |sign: i64| Body::Branch {
        cond: tiny.clone(),
        then: Box::new(arm(sign, true)),
        otherwise: Box::new(arm(sign, false)),
    };
    let (neg, pos) = (by_sign(-1), by_sign(1));
    lets(
        n2n,
        vec![Expr::add(v.iter().map(|x| x.powi(2)).collect())],
        Body::Branch {
            cond: Expr::call(Func::Lt, vec![q[0].clone(), Expr::zero()]),
            then: Box::new(neg),
            otherwise: Box::new(pos),
        },
    )
}

/// The split (SymForce Pose3) convention's Jacobians of a `VQPose` or `SE3`.
fn split(
    op: &str,
    kind: Kind,
    args: &[Vec<Expr>],
    fresh: &mut Fresh,
) -> Result<(Vec<Kind>, Body), OpError> {
    let i3 = Matrix::identity(3);
    let z3 = Matrix::zeros(3, 3);
    let blocks = lie::blocks;
    let parts = |n: usize| {
        let mut v = vec![kind];
        v.extend(std::iter::repeat_n(Kind::Jac(6, 6), n));
        v
    };
    let (ra, ta) = rt(kind, &args[0]);
    let ta = ta.expect("a pose");
    let value_of = |t: Vec<Expr>, q: Vec<Expr>| -> Vec<Expr> {
        if kind == Kind::VQPose {
            let mut v = t;
            v.extend(q);
            v
        } else {
            let mut v = q;
            v.extend(t);
            v
        }
    };
    let rot_entries = |a: &[Expr]| -> Vec<Expr> {
        if kind == Kind::VQPose {
            a[3..7].to_vec()
        } else {
            a[..9].to_vec()
        }
    };
    let col = |v: &[Expr]| Matrix::column(v.to_vec());
    // The rotation part of a product (quaternion or matrix).
    let rot_mul = |x: &[Expr], y: &[Expr]| -> Vec<Expr> {
        if kind == Kind::VQPose {
            quat(x).mul(&quat(y)).to_vec()
        } else {
            mul(&mat(3, x), &mat(3, y)).entries().to_vec()
        }
    };
    let rot_inv = |x: &[Expr]| -> Vec<Expr> {
        if kind == Kind::VQPose {
            quat(x).conj().to_vec()
        } else {
            mat(3, x).transpose().entries().to_vec()
        }
    };
    Ok(match op {
        "compose_with_jacobians" => {
            let (rb, tb) = rt(kind, &args[1]);
            let tb = tb.expect("a pose");
            let t: Vec<Expr> = mul(&ra, &col(&tb))
                .entries()
                .iter()
                .zip(&ta)
                .map(|(x, y)| y + x)
                .collect();
            let q = rot_mul(&rot_entries(&args[0]), &rot_entries(&args[1]));
            let ja = blocks(&i3, &neg(&mul(&ra, &hat3(&tb))), &z3, &rb.transpose());
            let jb = blocks(&ra, &z3, &z3, &i3);
            (parts(2), leaf(&value_of(t, q), &[ja, jb]))
        }
        "between_with_jacobians" => {
            let (_, tb) = rt(kind, &args[1]);
            let tb = tb.expect("a pose");
            let rat = ra.transpose();
            let d: Vec<Expr> = tb.iter().zip(&ta).map(|(x, y)| x - y).collect();
            let names = fresh.names(3);
            let ct: Vec<Expr> = names.iter().map(Expr::symbol).collect();
            let q = rot_mul(&rot_inv(&rot_entries(&args[0])), &rot_entries(&args[1]));
            let (rc, _) = rt(kind, &value_of(ct.clone(), q.clone()));
            let ja = blocks(&neg(&rat), &hat3(&ct), &z3, &neg(&rc.transpose()));
            let jb = blocks(&rat, &z3, &z3, &i3);
            let body = leaf(&value_of(ct, q), &[ja, jb]);
            (
                parts(2),
                lets(names, mul(&rat, &col(&d)).entries().to_vec(), body),
            )
        }
        "inverse_with_jacobian" => {
            let rat = ra.transpose();
            let names = fresh.names(3);
            let ct: Vec<Expr> = names.iter().map(Expr::symbol).collect();
            let q = rot_inv(&rot_entries(&args[0]));
            let j = blocks(&neg(&rat), &hat3(&ct), &z3, &neg(&ra));
            let tv: Vec<Expr> = mul(&rat, &col(&ta)).entries().iter().map(|e| -e).collect();
            (parts(1), lets(names, tv, leaf(&value_of(ct, q), &[j])))
        }
        "act_with_jacobians" => {
            let p = &args[1];
            let v: Vec<Expr> = mul(&ra, &col(p))
                .entries()
                .iter()
                .zip(&ta)
                .map(|(x, y)| y + x)
                .collect();
            let ja = i3.hcat(&neg(&mul(&ra, &hat3(p)))).expect("3 rows");
            (
                vec![Kind::Vec(3), Kind::Jac(3, 6), Kind::Mat(3)],
                leaf(&v, &[ja, ra.clone()]),
            )
        }
        other => {
            return Err(format!(
                "`{other}` has no \"split\" form: compose, between, inverse and act have"
            ))
        }
    })
}

/// Builds the body of a Jacobian spec call `op(args…)` with options `opts`; `target` is the
/// return's first kind (exp's target group). Returns the kinds of the tuple and the body.
pub fn build(
    op: &str,
    args: &[Value],
    opts: &[String],
    target: Kind,
    fresh: &mut Fresh,
) -> Result<(Vec<Kind>, Body), OpError> {
    let want = |n: usize| {
        if args.len() == n {
            Ok(())
        } else {
            Err(format!(
                "`{op}` takes {n} value argument(s), got {}",
                args.len()
            ))
        }
    };
    match FUNCTIONS.iter().find(|(n, _)| *n == op) {
        Some((_, n)) => want(*n)?,
        None => return Err(format!("`{op}` is not a Jacobian function")),
    }
    let is_split = match opts {
        [] => false,
        [o] if o == "split" => true,
        [o, ..] => {
            return Err(format!(
                "`{op}`: unknown option \"{o}\" (the one option is \"split\")"
            ))
        }
    };
    let entries: Vec<Vec<Expr>> = args.iter().map(|a| a.single()).collect::<Result<_, _>>()?;
    if is_split {
        let kind = args.first().map(|a| a.kind).unwrap_or(Kind::Scalar);
        if !matches!(kind, Kind::VQPose | Kind::SE3) {
            return Err(format!(
                "the \"split\" convention is for VQPose and SE3, not {}",
                kind.name()
            ));
        }
        if op == "act_with_jacobians" {
            if args[1].kind != Kind::Vec(3) {
                return Err(format!(
                    "`{op}` acts on a Vec3, not {}",
                    args[1].kind.name()
                ));
            }
        } else {
            if args.iter().any(|a| a.kind != kind) {
                return Err(format!("`{op}` needs two {}", kind.name()));
            }
        }
        return split(op, kind, &entries, fresh);
    }
    let jacobian_of_exp = |which: Which, fresh: &mut Fresh| -> Result<(Vec<Kind>, Body), OpError> {
        let t = tangent_arg(op, args[0].kind)?;
        let n = t.dim();
        Ok((
            vec![Kind::matrix(n, n)],
            append_exp_jacobian(fresh, t, which, &args[0].body, false),
        ))
    };
    match op {
        "right_jacobian" => jacobian_of_exp(Which::Right, fresh),
        "left_jacobian" => jacobian_of_exp(Which::Left, fresh),
        "right_jacobian_inverse" => jacobian_of_exp(Which::RightInverse, fresh),
        "left_jacobian_inverse" => jacobian_of_exp(Which::LeftInverse, fresh),
        "ad" => {
            let t = tangent_arg(op, args[0].kind)?;
            let n = t.dim();
            Ok((
                vec![Kind::matrix(n, n)],
                leaf(&[], &[lie::ad(t, &entries[0])]),
            ))
        }
        "hat" => {
            let t = tangent_arg(op, args[0].kind)?;
            let m = match t {
                Tangent::SO2 | Tangent::SO3 => crate::construct::skew(&entries[0]),
                _ => crate::construct::skewa(&entries[0]),
            }
            .map_err(|e| e.0)?;
            Ok((vec![Kind::matrix(m.rows(), m.cols())], leaf(&[], &[m])))
        }
        "vee" => {
            // The tangent kind of an algebra matrix: Mat2 → so(2), Mat3 → so(3) (se(2) when
            // the spec returns a Twist2), Mat4 → se(3).
            let n = match args[0].kind {
                Kind::Mat(n) => n,
                other => {
                    return Err(format!(
                        "`vee` takes a Mat2, Mat3 or Mat4, not {}",
                        other.name()
                    ))
                }
            };
            let m = Matrix::new(n, n, entries[0].clone());
            let (kind, v) = match (n, target) {
                (2, _) => (Kind::Scalar, crate::construct::vex(&m)),
                (3, Kind::Twist2) => (Kind::Twist2, crate::construct::vexa(&m)),
                (3, _) => (Kind::Vec(3), crate::construct::vex(&m)),
                _ => (Kind::Twist3, crate::construct::vexa(&m)),
            };
            Ok((vec![kind], Body::Leaf(v.map_err(|e| e.0)?)))
        }
        "adjoint" => {
            let k = args[0].kind;
            let n = group_tangent(k)?.dim();
            let (r, t) = rt(k, &entries[0]);
            Ok((
                vec![Kind::matrix(n, n)],
                leaf(&[], &[lie::adjoint(&r, t.as_deref())]),
            ))
        }
        "exp_with_jacobian" => {
            let value = args[0].exp(target, fresh)?;
            let t = group_tangent(target)?;
            if tangent_of(args[0].kind) != Some(t) {
                return Err(format!(
                    "`exp` from {} to {} is not defined",
                    args[0].kind.name(),
                    target.name()
                ));
            }
            let n = t.dim();
            // The exponential's own leaves, then Jr at its argument's own entries (a
            // parameter's symbols), so that θ², θ and the half-angle functions are shared.
            let xs = &entries[0];
            let body = value
                .body
                .flat_map(&mut |v| exp_jacobian(t, Which::Right, xs, v));
            Ok((vec![target, Kind::matrix(n, n)], body))
        }
        "log_with_jacobian" if matches!(args[0].kind, Kind::UnitQuaternion | Kind::SO3) => {
            let q = match args[0].kind {
                Kind::SO3 => super::model::shepperd(&entries[0], fresh),
                _ => Body::Leaf(entries[0].clone()),
            };
            Ok((
                vec![Kind::Vec(3), Kind::matrix(3, 3)],
                q.flat_map(&mut |q| quat_log_jr_inverse(fresh, q)),
            ))
        }
        "log_with_jacobian" => {
            let k = args[0].kind;
            let t = group_tangent(k)?;
            let value = args[0].log(fresh)?;
            let n = t.dim();
            let body = append_exp_jacobian(fresh, t, Which::RightInverse, &value.body, true);
            Ok((vec![value.kind, Kind::matrix(n, n)], body))
        }
        "inverse_with_jacobian" => {
            let k = args[0].kind;
            let t = group_tangent(k)?;
            let value = args[0].inverse(fresh)?;
            let (r, tr) = rt(k, &entries[0]);
            let j = neg(&lie::adjoint(&r, tr.as_deref()));
            let n = t.dim();
            Ok((
                vec![k, Kind::matrix(n, n)],
                value
                    .body
                    .flat_map(&mut |v| leaf(v, std::slice::from_ref(&j))),
            ))
        }
        "compose_with_jacobians" | "between_with_jacobians" => {
            let k = args[0].kind;
            let t = group_tangent(k)?;
            if args[1].kind != k {
                return Err(format!(
                    "`{op}` needs two {}, got {} and {}",
                    k.name(),
                    k.name(),
                    args[1].kind.name()
                ));
            }
            let n = t.dim();
            let eye = Matrix::identity(n);
            let body = if op == "compose_with_jacobians" {
                let value = args[0].mul(&args[1], fresh)?;
                let (rb, tb) = rt(k, &entries[1]);
                let ja = adjoint_inverse(&rb, &tb);
                value
                    .body
                    .flat_map(&mut |v| leaf(v, &[ja.clone(), eye.clone()]))
            } else {
                let value = args[0].inverse(fresh)?.mul(&args[1], fresh)?;
                value.body.flat_map(&mut |c| {
                    let (rc, tc) = rt(k, c);
                    leaf(c, &[neg(&adjoint_inverse(&rc, &tc)), eye.clone()])
                })
            };
            Ok((vec![k, Kind::matrix(n, n), Kind::matrix(n, n)], body))
        }
        "act_with_jacobians" => {
            let k = args[0].kind;
            let t = group_tangent(k)?;
            let value = args[0].mul(&args[1], fresh)?;
            let (r, _) = rt(k, &entries[0]);
            let p = &entries[1];
            let d = r.rows();
            if args[1].kind != Kind::Vec(d) {
                return Err(format!(
                    "`{op}`: {} acts on a Vec{d}, not {}",
                    k.name(),
                    args[1].kind.name()
                ));
            }
            // ∂(R p)/∂θ: R·[1]×p in 2D, −R·p× in 3D; ∂/∂v = R for SE(n).
            let rot = if d == 2 {
                mul(&r, &Matrix::column(vec![-&p[1], p[0].clone()]))
            } else {
                neg(&mul(&r, &hat3(p)))
            };
            let ja = if matches!(t, Tangent::SE2 | Tangent::SE3) {
                r.hcat(&rot).expect("same rows")
            } else {
                rot
            };
            let n = t.dim();
            let body = value
                .body
                .flat_map(&mut |v| leaf(v, &[ja.clone(), r.clone()]));
            Ok((
                vec![Kind::Vec(d), Kind::matrix(d, n), Kind::matrix(d, d)],
                body,
            ))
        }
        other => Err(format!("unknown Jacobian function `{other}`")),
    }
}

/// The derivative of x ⊕ δ = x·Exp(δ) with respect to δᵢ at δ = 0, in x's entries: one vector
/// of x's layout per tangent coordinate (for a vector or scalar x, the unit vectors).
pub fn tangent_directions(kind: Kind, x: &[Expr]) -> Result<Vec<Vec<Expr>>, OpError> {
    let z = Expr::zero;
    let unit = |n: usize, i: usize| -> Vec<Expr> {
        (0..n)
            .map(|j| if i == j { Expr::one() } else { z() })
            .collect()
    };
    let e3 = |i: usize| unit(3, i);
    // q ⊗ [0, eᵢ/2].
    let qdir = |q: &[Expr], i: usize| -> Vec<Expr> {
        let mut d = vec![z()];
        d.extend(e3(i).into_iter().map(|x| x / Expr::int(2)));
        quat(q).mul(&quat(&d)).to_vec()
    };
    // R·[eᵢ]× (row-major).
    let rdir = |r: &[Expr], i: usize| mul(&mat(3, r), &hat3(&e3(i))).entries().to_vec();
    Ok(match kind {
        Kind::Scalar => vec![vec![Expr::one()]],
        Kind::Vec(n) => (0..n).map(|i| unit(n, i)).collect(),
        Kind::Twist2 => (0..3).map(|i| unit(3, i)).collect(),
        Kind::Twist3 => (0..6).map(|i| unit(6, i)).collect(),
        Kind::Mat(n) => (0..n * n).map(|i| unit(n * n, i)).collect(),
        Kind::Jac(r, c) => (0..r * c).map(|i| unit(r * c, i)).collect(),
        Kind::SO2 => vec![vec![-&x[1], x[0].clone()]],
        Kind::SE2 => {
            let (c, s) = (&x[0], &x[1]);
            vec![
                vec![z(), z(), c.clone(), s.clone()],
                vec![z(), z(), -s, c.clone()],
                vec![-s, c.clone(), z(), z()],
            ]
        }
        Kind::SO3 => (0..3).map(|i| rdir(x, i)).collect(),
        Kind::SE3 => {
            let r = mat(3, x);
            let mut v: Vec<Vec<Expr>> = (0..3)
                .map(|i| {
                    let mut d = vec![z(); 9];
                    d.extend(mul(&r, &Matrix::column(e3(i))).entries().iter().cloned());
                    d
                })
                .collect();
            v.extend((0..3).map(|i| {
                let mut d = rdir(x, i);
                d.extend([z(), z(), z()]);
                d
            }));
            v
        }
        Kind::UnitQuaternion => (0..3).map(|i| qdir(x, i)).collect(),
        Kind::VQPose => {
            let r = Matrix::new(3, 3, quat_to_matrix(&x[3..7]));
            let mut v: Vec<Vec<Expr>> = (0..3)
                .map(|i| {
                    let mut d = mul(&r, &Matrix::column(e3(i))).entries().to_vec();
                    d.extend([z(), z(), z(), z()]);
                    d
                })
                .collect();
            v.extend((0..3).map(|i| {
                let mut d = vec![z(), z(), z()];
                d.extend(qdir(&x[3..7], i));
                d
            }));
            v
        }
        Kind::UnitDualQuaternion => {
            // Exp(δ) to first order: real [1, ω/2], dual [0, v/2]; x ⊗ that.
            let (r, d) = (quat(&x[..4]), quat(&x[4..]));
            let half = |i: usize| {
                let mut q = vec![z()];
                q.extend(e3(i).into_iter().map(|x| x / Expr::int(2)));
                quat(&q)
            };
            let mut v: Vec<Vec<Expr>> = (0..3)
                .map(|i| {
                    let mut o = vec![z(); 4];
                    o.extend(r.mul(&half(i)).to_vec());
                    o
                })
                .collect();
            v.extend((0..3).map(|i| {
                let mut o = r.mul(&half(i)).to_vec();
                o.extend(d.mul(&half(i)).to_vec());
                o
            }));
            v
        }
    })
}

/// The tangent coordinates of a change `dc` of a value `c` of `kind`: `dc` itself for a
/// vector, vee(c⁻¹·dc) for a group element (the inverse of [`tangent_directions`]).
pub fn tangent_components(kind: Kind, c: &[Expr], dc: &[Expr]) -> Result<Vec<Expr>, OpError> {
    let two = Expr::int(2);
    // 2·vec(q* ⊗ dq).
    let qv = |q: &[Expr], dq: &[Expr]| -> Vec<Expr> {
        quat(q)
            .conj()
            .mul(&quat(dq))
            .v
            .iter()
            .map(|x| &two * x)
            .collect()
    };
    let vee = |r: &[Expr], dr: &[Expr]| -> Vec<Expr> {
        let m = mul(&mat(3, r).transpose(), &mat(3, dr));
        crate::construct::vex(&m).expect("3x3")
    };
    Ok(match kind {
        Kind::Scalar
        | Kind::Vec(_)
        | Kind::Twist2
        | Kind::Twist3
        | Kind::Mat(_)
        | Kind::Jac(..) => dc.to_vec(),
        Kind::SO2 => vec![&c[0] * &dc[1] - &c[1] * &dc[0]],
        Kind::SE2 => {
            let (co, s) = (&c[0], &c[1]);
            vec![
                co * &dc[2] + s * &dc[3],
                co * &dc[3] - s * &dc[2],
                co * &dc[1] - s * &dc[0],
            ]
        }
        Kind::SO3 => vee(c, dc),
        Kind::SE3 => {
            let rt = mat(3, c).transpose();
            let mut v = mul(&rt, &Matrix::column(dc[9..12].to_vec()))
                .entries()
                .to_vec();
            v.extend(vee(c, dc));
            v
        }
        Kind::UnitQuaternion => qv(c, dc),
        Kind::VQPose => {
            let rt = Matrix::new(3, 3, quat_to_matrix(&c[3..7])).transpose();
            let mut v = mul(&rt, &Matrix::column(dc[..3].to_vec()))
                .entries()
                .to_vec();
            v.extend(qv(&c[3..7], &dc[3..7]));
            v
        }
        Kind::UnitDualQuaternion => {
            // c⁻¹ ⊗ dc = (r*·dr, r*·dd + d*·dr): ω = 2 vec(r* dr), v = 2 vec(r* dd + d* dr).
            let (r, d) = (quat(&c[..4]).conj(), quat(&c[4..]).conj());
            let w = r.mul(&quat(&dc[..4]));
            let u = r.mul(&quat(&dc[4..])).add(&d.mul(&quat(&dc[..4])));
            let mut v: Vec<Expr> = u.v.iter().map(|x| &two * x).collect();
            v.extend(w.v.iter().map(|x| &two * x));
            v
        }
    })
}

/// `with_jacobians(body, x, …)`: the body's value, then for each named parameter `x` the
/// Jacobian of the body with respect to x's tangent, by the chain rule through every entry
/// (`pose_sym::calculus::diff`) along [`tangent_directions`], read back in the result's
/// tangent by [`tangent_components`].
pub fn differentiate(value: &Value, wrt: &[(String, Kind)]) -> Result<(Vec<Kind>, Body), OpError> {
    let dim = |k: Kind| tangent_directions(k, &k.symbols("p")).map(|d| d.len());
    let out_dim = match value.kind {
        k @ (Kind::Scalar
        | Kind::Vec(_)
        | Kind::Twist2
        | Kind::Twist3
        | Kind::Mat(_)
        | Kind::Jac(..)) => k.size(),
        k => dim(k)?,
    };
    let mut kinds = vec![value.kind];
    for (_, k) in wrt {
        kinds.push(Kind::matrix(out_dim, dim(*k)?));
    }
    let mut err = None;
    let inlined = value.body.inline_lets();
    let body = inlined.map(&mut |c| {
        let mut out = c.to_vec();
        let mut columns_of: Vec<Vec<Vec<Expr>>> = Vec::new();
        for (p, k) in wrt {
            let syms: Vec<Symbol> = k
                .symbols(p)
                .iter()
                .map(|s| match s.node() {
                    crate::expr::Node::Sym(s) => s.clone(),
                    _ => unreachable!("parameter symbols are symbols"),
                })
                .collect();
            let xs: Vec<Expr> = syms.iter().map(Expr::symbol).collect();
            let dirs = match tangent_directions(*k, &xs) {
                Ok(d) => d,
                Err(e) => {
                    err = Some(e);
                    return out.clone();
                }
            };
            // ∂c/∂xₖ for every output entry and element.
            let partial: Vec<Vec<Expr>> = c
                .iter()
                .map(|e| syms.iter().map(|s| crate::calculus::diff(e, s)).collect())
                .collect();
            let mut cols = Vec::new();
            for d in &dirs {
                let dc: Vec<Expr> = partial
                    .iter()
                    .map(|row| Expr::add(row.iter().zip(d).map(|(a, b)| a * b).collect()))
                    .collect();
                match tangent_components(value.kind, c, &dc) {
                    Ok(v) => cols.push(v),
                    Err(e) => {
                        err = Some(e);
                        return out.clone();
                    }
                }
            }
            columns_of.push(cols);
        }
        for cols in columns_of {
            // Row-major: row i is output coordinate i, column j tangent coordinate j.
            for i in 0..out_dim {
                for col in &cols {
                    out.push(col[i].clone());
                }
            }
        }
        out
    });
    match err {
        Some(e) => Err(e),
        None => Ok((kinds, body)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_and_components_are_inverse_at_a_point() {
        // For every group kind, reading a direction back gives the unit vector.
        let th = 0.7f64;
        let q = [(th / 2.0).cos(), 0.0, 0.0, (th / 2.0).sin()];
        let r = [
            th.cos(),
            -th.sin(),
            0.0,
            th.sin(),
            th.cos(),
            0.0,
            0.0,
            0.0,
            1.0,
        ];
        // d = ½ (0, t) ⊗ q: a valid dual part.
        let t = [1.0, 2.0, 3.0];
        let d = [
            -0.5 * (t[0] * q[1] + t[1] * q[2] + t[2] * q[3]),
            0.5 * (t[0] * q[0] + t[1] * q[3] - t[2] * q[2]),
            0.5 * (t[1] * q[0] + t[2] * q[1] - t[0] * q[3]),
            0.5 * (t[2] * q[0] + t[0] * q[2] - t[1] * q[1]),
        ];
        let cases: Vec<(Kind, Vec<f64>)> = vec![
            (Kind::SO2, vec![th.cos(), th.sin()]),
            (Kind::SE2, vec![th.cos(), th.sin(), 1.0, 2.0]),
            (Kind::SO3, r.to_vec()),
            (Kind::SE3, [r.to_vec(), t.to_vec()].concat()),
            (Kind::UnitQuaternion, q.to_vec()),
            (Kind::VQPose, [t.to_vec(), q.to_vec()].concat()),
            (Kind::UnitDualQuaternion, [q.to_vec(), d.to_vec()].concat()),
        ];
        for (k, x) in cases {
            let xs = k.symbols("x");
            let env: std::collections::BTreeMap<Symbol, f64> = xs
                .iter()
                .zip(&x)
                .map(|(e, v)| match e.node() {
                    crate::expr::Node::Sym(s) => (s.clone(), *v),
                    _ => unreachable!(),
                })
                .collect();
            let dirs = tangent_directions(k, &xs).unwrap();
            for (i, d) in dirs.iter().enumerate() {
                let v = tangent_components(k, &xs, d).unwrap();
                for (j, e) in v.iter().enumerate() {
                    let got = crate::eval::eval(e, &env).unwrap();
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!(
                        (got - want).abs() < 1e-12,
                        "{k:?} direction {i} component {j}: {got}"
                    );
                }
            }
        }
    }
}
