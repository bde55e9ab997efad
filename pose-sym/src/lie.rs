//! The Lie-group calculus of the chapter's groups in closed form: the adjoint `Ad(x)`, the
//! algebra's `ad(ξ)`, and the right and left Jacobians of the exponential (and their
//! inverses) on the four tangent spaces so(2), se(2), so(3), se(3).
//!
//! Conventions (those of Solà, Deray and Atchuthan, "A micro Lie theory for state estimation
//! in robotics", and of Sophus and manif): a perturbation acts on the right, x ⊕ δ = x·Exp(δ);
//! a twist is ordered as the chapter orders it, moment first — (v₁, v₂, ω) in se(2),
//! (v, ω) in se(3) (Sect. 2.3.3). Then
//!
//! - `Exp(ξ + δ) ≈ Exp(ξ)·Exp(Jr(ξ)·δ)` and `Exp(ξ + δ) ≈ Exp(Jl(ξ)·δ)·Exp(ξ)`;
//! - `x·Exp(δ) = Exp(Ad(x)·δ)·x`, and `Ad(x·y) = Ad(x)·Ad(y)`;
//! - `Jr(ξ) = Jl(−ξ)`, and `ad(ξ)` is the derivative of `Ad(Exp(tξ))` at t = 0.
//!
//! Every function here is exact ([`Form::Exact`], over θ = |ω|, with its 0/0 at θ = 0) or
//! its Taylor series in θ² ([`Form::Series`], three terms, what a kernel uses near 0). The
//! code generator emits both under a branch (`pose_sym::codegen`).
//!
//! ```
//! use pose_sym::lie::{jacobian, Form, Tangent, Which};
//! use pose_sym::simplify::Simplifier;
//! use pose_sym::Expr;
//! // A rotation about z alone: Jr = [sin θ/θ, (1 − cos θ)/θ, 0; …; 0, 0, 1].
//! let th = Expr::sym("theta");
//! let w = [Expr::zero(), Expr::zero(), th.clone()];
//! let jr = jacobian(Tangent::SO3, Which::Right, &w, Form::Exact);
//! let jl = jacobian(Tangent::SO3, Which::Left, &w.clone().map(|x| -x), Form::Exact);
//! let d = Simplifier::new().simplify_matrix(&jr.try_sub(&jl).unwrap());
//! assert!(d.matrix.entries().iter().all(|e| e.is_zero()), "Jr(ξ) = Jl(−ξ)");
//! ```

use crate::construct::skew;
use crate::expr::Expr;
use crate::matrix::Matrix;

/// A tangent space (the Lie algebra of a group), with its dimension.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Tangent {
    /// so(2): an angle θ.
    SO2,
    /// se(2): (v₁, v₂, ω).
    SE2,
    /// so(3): a rotation vector ω.
    SO3,
    /// se(3): (v, ω).
    SE3,
}

impl Tangent {
    /// The number of coordinates.
    pub fn dim(self) -> usize {
        match self {
            Tangent::SO2 => 1,
            Tangent::SE2 | Tangent::SO3 => 3,
            Tangent::SE3 => 6,
        }
    }

    /// The squared rotation angle θ² of a tangent vector (what the series branch tests).
    pub fn angle_squared(self, xi: &[Expr]) -> Expr {
        match self {
            Tangent::SO2 => xi[0].powi(2),
            Tangent::SE2 => xi[2].powi(2),
            Tangent::SO3 => Expr::add(xi.iter().map(|x| x.powi(2)).collect()),
            Tangent::SE3 => Expr::add(xi[3..6].iter().map(|x| x.powi(2)).collect()),
        }
    }

    /// Below this θ² the [`Form::Series`] is used: there its three terms are exact to
    /// rounding, and the exact forms' cancellations are still small above it.
    pub fn series_below(self) -> Expr {
        match self {
            Tangent::SE3 => Expr::frac(1, 10_000),
            _ => Expr::frac(1, 100_000_000),
        }
    }
}

/// Which Jacobian of the exponential.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Which {
    /// `Jr(ξ)`: Exp(ξ + δ) ≈ Exp(ξ)·Exp(Jr δ). The Jacobian of `exp`.
    Right,
    /// `Jl(ξ)`: Exp(ξ + δ) ≈ Exp(Jl δ)·Exp(ξ).
    Left,
    /// `Jr(ξ)⁻¹`: Log(Exp(ξ)·Exp(δ)) ≈ ξ + Jr⁻¹ δ. The Jacobian of `log`.
    RightInverse,
    /// `Jl(ξ)⁻¹`: Log(Exp(δ)·Exp(ξ)) ≈ ξ + Jl⁻¹ δ.
    LeftInverse,
}

/// Exact closed forms or their series near θ = 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Form {
    /// The closed forms in θ (0/0 at θ = 0).
    Exact,
    /// Three terms of the Taylor series in θ² of every coefficient.
    Series,
}

/// A polynomial in θ² with rational coefficients `[c0, c1, c2]` as (numerator, denominator).
fn series(t2: &Expr, c: [(i64, i64); 3]) -> Expr {
    Expr::frac(c[0].0, c[0].1)
        + Expr::frac(c[1].0, c[1].1) * t2
        + Expr::frac(c[2].0, c[2].1) * t2.powi(2)
}

/// The coefficient functions of θ the Jacobians are built from.
struct Coef {
    /// (1 − cos θ)/θ² = 2 sin²(θ/2)/θ².
    b: Expr,
    /// (θ − sin θ)/θ³.
    c: Expr,
    /// (1 − (θ/2)·cot(θ/2))/θ² (the inverse Jacobians' ω×² coefficient).
    d: Expr,
    /// (θ² + 2 cos θ − 2)/(2θ⁴) (se(3)'s Q).
    c2: Expr,
    /// (2θ − 3 sin θ + θ cos θ)/(2θ⁵) (se(3)'s Q).
    c3: Expr,
    /// (θ/2)·cot(θ/2) (se(2)'s inverse Jacobians).
    k: Expr,
}

fn coefficients(t2: &Expr, form: Form) -> Coef {
    match form {
        Form::Series => Coef {
            b: series(t2, [(1, 2), (-1, 24), (1, 720)]),
            c: series(t2, [(1, 6), (-1, 120), (1, 5040)]),
            d: series(t2, [(1, 12), (1, 720), (1, 30240)]),
            c2: series(t2, [(1, 24), (-1, 720), (1, 40320)]),
            c3: series(t2, [(1, 120), (-1, 2520), (1, 120960)]),
            k: series(t2, [(1, 1), (-1, 12), (-1, 720)]),
        },
        Form::Exact => {
            let th = t2.sqrt();
            let h = &th / Expr::int(2);
            let (sh, ch) = (h.sin(), h.cos());
            let s = th.sin();
            let sh2 = sh.powi(2);
            let k = &h * &ch / &sh;
            Coef {
                b: Expr::int(2) * &sh2 / t2,
                c: (&th - &s) / (t2 * &th),
                d: (Expr::one() - &k) / t2,
                c2: (t2 - Expr::int(4) * &sh2) / (Expr::int(2) * t2.powi(2)),
                c3: (Expr::int(3) * (&th - &s) - Expr::int(2) * &th * &sh2)
                    / (Expr::int(2) * t2.powi(2) * &th),
                k,
            }
        }
    }
}

/// `[a]×` of a 3-vector.
pub(crate) fn hat3(a: &[Expr]) -> Matrix {
    skew(a).expect("a 3-vector")
}

fn add(a: &Matrix, b: &Matrix) -> Matrix {
    a.try_add(b).expect("same shape")
}

pub(crate) fn mul(a: &Matrix, b: &Matrix) -> Matrix {
    a.try_mul(b).expect("compatible shapes")
}

/// The 2×2 block matrix `[a, b; c, d]` of equal square blocks.
pub fn blocks(a: &Matrix, b: &Matrix, c: &Matrix, d: &Matrix) -> Matrix {
    let top = a.hcat(b).expect("same rows");
    let bottom = c.hcat(d).expect("same rows");
    top.vcat(&bottom).expect("same columns")
}

/// The so(3) Jacobians: Jr = I − B ω× + C ω×², Jl = I + B ω× + C ω×²,
/// Jr⁻¹ = I + ½ω× + D ω×², Jl⁻¹ = I − ½ω× + D ω×².
fn so3(which: Which, w: &[Expr], k: &Coef) -> Matrix {
    let (a, b) = match which {
        Which::Right => (-&k.b, k.c.clone()),
        Which::Left => (k.b.clone(), k.c.clone()),
        Which::RightInverse => (Expr::frac(1, 2), k.d.clone()),
        Which::LeftInverse => (Expr::frac(-1, 2), k.d.clone()),
    };
    so3_form(w, &a, &b)
}

/// `I + a·[ω]× + b·[ω]×²`: the shape of every so(3) Jacobian, for coefficients computed
/// elsewhere (the quaternion log's D, from its own half angle).
///
/// ```
/// use pose_sym::lie::so3_form;
/// use pose_sym::Expr;
/// let w = [Expr::zero(), Expr::zero(), Expr::sym("t")];
/// let j = so3_form(&w, &Expr::frac(1, 2), &Expr::zero());
/// assert_eq!(j.entry(1, 0).to_string(), "t/2");
/// ```
pub fn so3_form(w: &[Expr], a: &Expr, b: &Expr) -> Matrix {
    let wx = hat3(w);
    let wx2 = mul(&wx, &wx);
    add(&add(&Matrix::identity(3), &wx.scale(a)), &wx2.scale(b))
}

/// se(3)'s Q(v, ω), the upper-right block of Jl(v, ω) (Barfoot's form).
fn se3_q(v: &[Expr], w: &[Expr], k: &Coef) -> Matrix {
    let (p, t) = (hat3(v), hat3(w));
    let tp = mul(&t, &p);
    let pt = mul(&p, &t);
    let tpt = mul(&tp, &t);
    let tt = mul(&t, &t);
    let ttp = mul(&tt, &p);
    let ptt = mul(&p, &tt);
    let tptt = mul(&tpt, &t);
    let ttpt = mul(&tt, &pt);
    let g1 = add(&add(&tp, &pt), &tpt);
    let g2 = add(&add(&ttp, &ptt), &tpt.scale(&Expr::int(-3)));
    let g3 = add(&tptt, &ttpt);
    add(
        &add(&p.scale(&Expr::frac(1, 2)), &g1.scale(&k.c)),
        &add(&g2.scale(&k.c2), &g3.scale(&k.c3)),
    )
}

/// One of the four Jacobians of the exponential at a tangent vector `xi` (of
/// `tangent.dim()` coordinates), as a dim×dim matrix. For so(2) all four are `[1]`.
///
/// ```
/// use pose_sym::lie::{jacobian, Form, Tangent, Which};
/// use pose_sym::Expr;
/// // At ξ = 0 the series is the identity.
/// let z = vec![Expr::zero(); 6];
/// let j = jacobian(Tangent::SE3, Which::RightInverse, &z, Form::Series);
/// assert_eq!(j.entry(0, 0).to_string(), "1");
/// assert_eq!(j.entry(0, 3).to_string(), "0");
/// ```
pub fn jacobian(tangent: Tangent, which: Which, xi: &[Expr], form: Form) -> Matrix {
    let t2 = tangent.angle_squared(xi);
    let k = coefficients(&t2, form);
    match tangent {
        Tangent::SO2 => Matrix::identity(1),
        Tangent::SO3 => so3(which, xi, &k),
        Tangent::SE2 => {
            let (r1, r2, th) = (&xi[0], &xi[1], &xi[2]);
            let z = Expr::zero();
            match which {
                Which::Right | Which::Left => {
                    // a = sin θ/θ = 1 − θ² C, b = (1 − cos θ)/θ = θ B.
                    let a = Expr::one() - &t2 * &k.c;
                    let b = th * &k.b;
                    let tc = th * &k.c;
                    let (b, s) = if which == Which::Right {
                        (b, Expr::one())
                    } else {
                        (-b, -Expr::one())
                    };
                    Matrix::new(
                        3,
                        3,
                        vec![
                            a.clone(),
                            b.clone(),
                            &tc * r1 - &s * &k.b * r2,
                            -&b,
                            a,
                            &s * &k.b * r1 + &tc * r2,
                            z.clone(),
                            z,
                            Expr::one(),
                        ],
                    )
                }
                Which::RightInverse | Which::LeftInverse => {
                    let j = jacobian(
                        tangent,
                        if which == Which::RightInverse {
                            Which::Right
                        } else {
                            Which::Left
                        },
                        xi,
                        form,
                    );
                    // [M, m; 0, 1]⁻¹ = [M⁻¹, −M⁻¹m; 0, 1], M⁻¹ = [k, ∓θ/2; ±θ/2, k].
                    let h = th / Expr::int(2);
                    let h = if which == Which::RightInverse { h } else { -h };
                    let mi = Matrix::new(2, 2, vec![k.k.clone(), -&h, h, k.k.clone()]);
                    let m = Matrix::column(vec![j.entry(0, 2).clone(), j.entry(1, 2).clone()]);
                    let u = mul(&mi, &m).scale(&Expr::int(-1));
                    Matrix::new(
                        3,
                        3,
                        vec![
                            mi.entry(0, 0).clone(),
                            mi.entry(0, 1).clone(),
                            u.entry(0, 0).clone(),
                            mi.entry(1, 0).clone(),
                            mi.entry(1, 1).clone(),
                            u.entry(1, 0).clone(),
                            z.clone(),
                            z,
                            Expr::one(),
                        ],
                    )
                }
            }
        }
        Tangent::SE3 => {
            let (v, w) = (&xi[..3], &xi[3..6]);
            let zero = Matrix::zeros(3, 3);
            // Jl(v, ω) = [Jl(ω), Q(v, ω); 0, Jl(ω)], Jr(ξ) = Jl(−ξ).
            let neg: Vec<Expr> = xi.iter().map(|x| -x).collect();
            let (v, w) = match which {
                Which::Right | Which::RightInverse => (&neg[..3], &neg[3..6]),
                _ => (v, w),
            };
            let q = se3_q(v, w, &k);
            let inverse = matches!(which, Which::RightInverse | Which::LeftInverse);
            let j = so3(
                if inverse {
                    Which::LeftInverse
                } else {
                    Which::Left
                },
                w,
                &k,
            );
            let upper = if inverse {
                mul(&mul(&j, &q), &j).scale(&Expr::int(-1))
            } else {
                q
            };
            blocks(&j, &upper, &zero, &j)
        }
    }
}

/// The adjoint of a rotation or rigid motion given by its rotation matrix `r` (n×n) and, for
/// SE(n), its translation `t`: for SE(3) `[R, t×R; 0, R]`, for SE(2) `[R, (t₂, −t₁)ᵀ; 0, 1]`,
/// for SO(3) `R`, for SO(2) `[1]`.
///
/// ```
/// use pose_sym::{construct::rotz, lie::adjoint, Expr};
/// let r = rotz(&Expr::sym("q"));
/// assert_eq!(adjoint(&r, None).entries(), r.entries());
/// ```
pub fn adjoint(r: &Matrix, t: Option<&[Expr]>) -> Matrix {
    match (r.rows(), t) {
        (2, None) => Matrix::identity(1),
        (_, None) => r.clone(),
        (2, Some(t)) => {
            let e = r.entries();
            Matrix::new(
                3,
                3,
                vec![
                    e[0].clone(),
                    e[1].clone(),
                    t[1].clone(),
                    e[2].clone(),
                    e[3].clone(),
                    -&t[0],
                    Expr::zero(),
                    Expr::zero(),
                    Expr::one(),
                ],
            )
        }
        (_, Some(t)) => blocks(r, &mul(&hat3(t), r), &Matrix::zeros(3, 3), r),
    }
}

/// The adjoint of the algebra, `ad(ξ)`: `[ω×, v×; 0, ω×]` in se(3), `[ω J, (v₂, −v₁)ᵀ; 0, 0]`
/// in se(2) (J the quarter turn), `ω×` in so(3), `[0]` in so(2).
///
/// ```
/// use pose_sym::lie::{ad, Tangent};
/// use pose_sym::Expr;
/// let xi: Vec<Expr> = ["v1", "v2", "v3", "w1", "w2", "w3"].iter().map(|s| Expr::sym(s)).collect();
/// let m = ad(Tangent::SE3, &xi);
/// assert_eq!(m.entry(0, 4).to_string(), "-v3");
/// assert_eq!(m.entry(0, 1).to_string(), "-w3");
/// ```
pub fn ad(tangent: Tangent, xi: &[Expr]) -> Matrix {
    match tangent {
        Tangent::SO2 => Matrix::zeros(1, 1),
        Tangent::SO3 => hat3(xi),
        Tangent::SE2 => {
            let z = Expr::zero();
            Matrix::new(
                3,
                3,
                vec![
                    z.clone(),
                    -&xi[2],
                    xi[1].clone(),
                    xi[2].clone(),
                    z.clone(),
                    -&xi[0],
                    z.clone(),
                    z.clone(),
                    z,
                ],
            )
        }
        Tangent::SE3 => {
            let w = hat3(&xi[3..6]);
            blocks(&w, &hat3(&xi[..3]), &Matrix::zeros(3, 3), &w)
        }
    }
}
