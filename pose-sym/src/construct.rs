//! The chapter's constructors, symbolically: the one place their closed forms are defined.
//!
//! Names follow the Toolbox (Tables 2.1–2.3). Every function builds exact entries, so
//! `rotx(pi/2)` has entries exactly 0 and ±1.
//!
//! ```
//! use pose_sym::{construct::*, Expr};
//! let r = rotx(&(Expr::pi() / Expr::int(2)));
//! assert_eq!(r.to_string(), " [ 1, 0,  0]\n [ 0, 0, -1]\n [ 0, 1,  0]\n");
//! ```

use crate::expr::Expr;
use crate::matrix::{Kind, Matrix, MatrixError};
use crate::word::{Factor, Word};
use std::fmt;
use std::str::FromStr;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

impl Axis {
    /// 0, 1 or 2.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The axis letter.
    pub fn letter(self) -> char {
        ['X', 'Y', 'Z'][self.index()]
    }
}

/// The elementary rotation about an axis (rotx, roty, rotz).
pub fn rot_axis(axis: Axis, t: &Expr) -> Matrix {
    rot_axis_cs(axis, &t.cos(), &t.sin())
        .with_kind(Kind::Rotation)
        .with_word(Some(Word::of(3, Factor::Rot(axis, t.clone()))))
}

/// The entries of the elementary rotation about `axis` whose cosine and sine are `c` and
/// `s` — or any common scale of the two (the angle extraction's unnormalised pair), so the
/// matrix is a general one.
pub fn rot_axis_cs(axis: Axis, c: &Expr, s: &Expr) -> Matrix {
    let (o, z) = (Expr::one(), Expr::zero());
    let (c, s) = (c.clone(), s.clone());
    let d = match axis {
        Axis::X => vec![o, z.clone(), z.clone(), z.clone(), c.clone(), -&s, z, s, c],
        Axis::Y => vec![
            c.clone(),
            z.clone(),
            s.clone(),
            z.clone(),
            o,
            z.clone(),
            -s,
            z,
            c,
        ],
        Axis::Z => vec![c.clone(), -&s, z.clone(), s, c, z.clone(), z.clone(), z, o],
    };
    Matrix::new(3, 3, d)
}

/// `rot2(θ)`: the 2D rotation matrix of Eq. 2.4.
pub fn rot2(t: &Expr) -> Matrix {
    let (c, s) = (t.cos(), t.sin());
    Matrix::new(2, 2, vec![c.clone(), -&s, s, c])
        .with_kind(Kind::Rotation)
        .with_word(Some(Word::of(2, Factor::Rot(Axis::Z, t.clone()))))
}

/// `trot2(θ)`: rot2 as a 3×3 homogeneous transform (Eq. 2.11).
pub fn trot2(t: &Expr) -> Matrix {
    r2t(&rot2(t))
}

/// `transl2(x, y)`: a pure 2D translation (Eq. 2.11).
pub fn transl2(x: &Expr, y: &Expr) -> Matrix {
    Matrix::homogeneous(
        &Matrix::identity(2),
        &Matrix::column(vec![x.clone(), y.clone()]),
    )
}

/// `rotx(θ)`.
pub fn rotx(t: &Expr) -> Matrix {
    rot_axis(Axis::X, t)
}
/// `roty(θ)`.
pub fn roty(t: &Expr) -> Matrix {
    rot_axis(Axis::Y, t)
}
/// `rotz(θ)`.
pub fn rotz(t: &Expr) -> Matrix {
    rot_axis(Axis::Z, t)
}
/// `trotx(θ)`.
pub fn trotx(t: &Expr) -> Matrix {
    r2t(&rotx(t))
}
/// `troty(θ)`.
pub fn troty(t: &Expr) -> Matrix {
    r2t(&roty(t))
}
/// `trotz(θ)`.
pub fn trotz(t: &Expr) -> Matrix {
    r2t(&rotz(t))
}

/// `transl(x, y, z)`: a pure 3D translation (Eq. 2.23).
pub fn transl(x: &Expr, y: &Expr, z: &Expr) -> Matrix {
    Matrix::homogeneous(
        &Matrix::identity(3),
        &Matrix::column(vec![x.clone(), y.clone(), z.clone()]),
    )
}

/// `r2t(R)`: a rotation as a homogeneous transform with zero translation.
pub fn r2t(r: &Matrix) -> Matrix {
    Matrix::homogeneous(r, &Matrix::zeros(r.rows(), 1))
}

/// `t2r(T)`: the rotation part of a homogeneous transform.
pub fn t2r(t: &Matrix) -> Result<Matrix, MatrixError> {
    let n = t.rows().saturating_sub(1);
    let r = t.block(0, 0, n, n)?;
    Ok(if t.kind() == Kind::Rigid {
        let w = t.word().and_then(|w| w.rotation_part());
        r.with_kind(Kind::Rotation).with_word(w)
    } else {
        r
    })
}

/// One of the twelve three-angle sequences of Sect. 2.2.1.2: six Eulerian (first axis =
/// last: `ZYZ`, …) and six Cardanian (all different: `ZYX`, …). The matrix is
/// `R = R_a(θ₁)·R_b(θ₂)·R_c(θ₃)`.
///
/// ```
/// use pose_sym::construct::Sequence;
/// let s: Sequence = "zyz".parse().unwrap();
/// assert!(s.is_eulerian());
/// assert_eq!(Sequence::ALL.len(), 12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Sequence(pub [Axis; 3]);

impl Sequence {
    /// All twelve sequences, Eulerian first.
    pub const ALL: [Sequence; 12] = {
        use Axis::*;
        [
            Sequence([X, Y, X]),
            Sequence([X, Z, X]),
            Sequence([Y, X, Y]),
            Sequence([Y, Z, Y]),
            Sequence([Z, X, Z]),
            Sequence([Z, Y, Z]),
            Sequence([X, Y, Z]),
            Sequence([X, Z, Y]),
            Sequence([Y, X, Z]),
            Sequence([Y, Z, X]),
            Sequence([Z, X, Y]),
            Sequence([Z, Y, X]),
        ]
    };

    /// Whether the first and last axes are the same (an Euler sequence proper).
    pub fn is_eulerian(&self) -> bool {
        self.0[0] == self.0[2]
    }

    /// The rotation matrix for angles (θ₁, θ₂, θ₃).
    pub fn matrix(&self, a: &[Expr; 3]) -> Matrix {
        let m = &rot_axis(self.0[0], &a[0]) * &rot_axis(self.0[1], &a[1]);
        &m * &rot_axis(self.0[2], &a[2])
    }
}

impl fmt::Display for Sequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.0 {
            write!(f, "{}", a.letter())?;
        }
        Ok(())
    }
}

/// The error for a bad argument to a constructor.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArgError(pub String);

impl fmt::Display for ArgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ArgError {}

impl From<MatrixError> for ArgError {
    fn from(e: MatrixError) -> ArgError {
        ArgError(e.to_string())
    }
}

impl FromStr for Sequence {
    type Err = ArgError;
    fn from_str(s: &str) -> Result<Sequence, ArgError> {
        let axes: Vec<Axis> = s
            .chars()
            .map(|c| match c.to_ascii_lowercase() {
                'x' => Some(Axis::X),
                'y' => Some(Axis::Y),
                'z' => Some(Axis::Z),
                _ => None,
            })
            .collect::<Option<_>>()
            .ok_or_else(|| {
                ArgError(format!(
                    "'{s}' is not an axis sequence such as 'zyz' or 'zyx'"
                ))
            })?;
        if axes.len() != 3 || axes[0] == axes[1] || axes[1] == axes[2] {
            return Err(ArgError(format!(
                "'{s}' is not one of the twelve sequences (three axes, no two consecutive equal)"
            )));
        }
        Ok(Sequence([axes[0], axes[1], axes[2]]))
    }
}

/// `eul2r(φ, θ, ψ)` = Rz(φ)·Ry(θ)·Rz(ψ) (Eq. 2.14).
pub fn eul2r(phi: &Expr, theta: &Expr, psi: &Expr) -> Matrix {
    Sequence([Axis::Z, Axis::Y, Axis::Z]).matrix(&[phi.clone(), theta.clone(), psi.clone()])
}

/// `eul2tr(φ, θ, ψ)`: eul2r as a homogeneous transform.
pub fn eul2tr(phi: &Expr, theta: &Expr, psi: &Expr) -> Matrix {
    r2t(&eul2r(phi, theta, psi))
}

/// The roll-pitch-yaw orders of the Toolbox.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum RpyOrder {
    /// R = Rz(yaw)·Ry(pitch)·Rx(roll) (Eq. 2.15), the default.
    #[default]
    Zyx,
    /// R = Rx(yaw)·Ry(pitch)·Rz(roll) (Eq. 2.16).
    Xyz,
    /// R = Ry(yaw)·Rx(pitch)·Rz(roll).
    Yxz,
}

impl RpyOrder {
    /// The three-angle sequence, applied to (yaw, pitch, roll).
    pub fn sequence(self) -> Sequence {
        use Axis::*;
        Sequence(match self {
            RpyOrder::Zyx => [Z, Y, X],
            RpyOrder::Xyz => [X, Y, Z],
            RpyOrder::Yxz => [Y, X, Z],
        })
    }
}

impl FromStr for RpyOrder {
    type Err = ArgError;
    fn from_str(s: &str) -> Result<RpyOrder, ArgError> {
        match s.to_ascii_lowercase().as_str() {
            "zyx" => Ok(RpyOrder::Zyx),
            "xyz" => Ok(RpyOrder::Xyz),
            "yxz" => Ok(RpyOrder::Yxz),
            _ => Err(ArgError(format!(
                "unknown roll-pitch-yaw order '{s}': use 'zyx', 'xyz' or 'yxz'"
            ))),
        }
    }
}

/// `rpy2r(roll, pitch, yaw, order)`.
pub fn rpy2r(roll: &Expr, pitch: &Expr, yaw: &Expr, order: RpyOrder) -> Matrix {
    order
        .sequence()
        .matrix(&[yaw.clone(), pitch.clone(), roll.clone()])
}

/// `rpy2tr(roll, pitch, yaw, order)`.
pub fn rpy2tr(roll: &Expr, pitch: &Expr, yaw: &Expr, order: RpyOrder) -> Matrix {
    r2t(&rpy2r(roll, pitch, yaw, order))
}

fn norm(v: &[Expr]) -> Expr {
    Expr::add(v.iter().map(|x| x.powi(2)).collect()).sqrt()
}

fn cross(a: &[Expr], b: &[Expr]) -> [Expr; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// `skew(v)`: for a 1-vector the 2×2 matrix of Eq. 2.7, for a 3-vector that of Eq. 2.19.
pub fn skew(v: &[Expr]) -> Result<Matrix, ArgError> {
    let z = Expr::zero();
    match v {
        [w] => Ok(Matrix::new(2, 2, vec![z.clone(), -w, w.clone(), z])),
        [x, y, w] => Ok(Matrix::new(
            3,
            3,
            vec![
                z.clone(),
                -w,
                y.clone(),
                w.clone(),
                z.clone(),
                -x,
                -y,
                x.clone(),
                z,
            ],
        )),
        _ => Err(ArgError(format!(
            "skew needs a 1- or 3-vector, got {} elements",
            v.len()
        ))),
    }
}

/// `vex(S)`: the vector of a 2×2 or 3×3 skew-symmetric matrix (the inverse of [`skew`]).
/// Takes the antisymmetric part, so it is exact for skew-symmetric input.
pub fn vex(s: &Matrix) -> Result<Vec<Expr>, ArgError> {
    let half = Expr::frac(1, 2);
    match s.shape() {
        (2, 2) => Ok(vec![(s.entry(1, 0) - s.entry(0, 1)) * &half]),
        (3, 3) => Ok(vec![
            (s.entry(2, 1) - s.entry(1, 2)) * &half,
            (s.entry(0, 2) - s.entry(2, 0)) * &half,
            (s.entry(1, 0) - s.entry(0, 1)) * &half,
        ]),
        (r, c) => Err(ArgError(format!(
            "vex needs a 2x2 or 3x3 matrix, got {r}x{c}"
        ))),
    }
}

/// `skewa(v)`: the augmented skew-symmetric matrix of a twist — (v₁, v₂, ω) → 3×3 in se(2),
/// (v₁, v₂, v₃, ω₁, ω₂, ω₃) → 4×4 in se(3) (Sect. 2.3.3).
pub fn skewa(v: &[Expr]) -> Result<Matrix, ArgError> {
    let (lin, ang) = match v.len() {
        3 => (&v[..2], &v[2..]),
        6 => (&v[..3], &v[3..]),
        n => {
            return Err(ArgError(format!(
                "skewa needs a 3- or 6-vector, got {n} elements"
            )))
        }
    };
    let w = skew(ang)?;
    let top = w.hcat(&Matrix::column(lin.to_vec()))?;
    Ok(top.vcat(&Matrix::zeros(1, top.cols()))?)
}

/// `vexa(S)`: the twist of an augmented skew-symmetric matrix (the inverse of [`skewa`]).
pub fn vexa(s: &Matrix) -> Result<Vec<Expr>, ArgError> {
    let n = match s.shape() {
        (3, 3) => 2,
        (4, 4) => 3,
        (r, c) => {
            return Err(ArgError(format!(
                "vexa needs a 3x3 or 4x4 matrix, got {r}x{c}"
            )))
        }
    };
    let mut out: Vec<Expr> = (0..n).map(|i| s.entry(i, n).clone()).collect();
    out.extend(vex(&s.block(0, 0, n, n)?)?);
    Ok(out)
}

/// `e2h(v)`: Euclidean to homogeneous, appending 1.
pub fn e2h(v: &[Expr]) -> Vec<Expr> {
    let mut o = v.to_vec();
    o.push(Expr::one());
    o
}

/// `h2e(v)`: homogeneous to Euclidean, dividing by the last element.
pub fn h2e(v: &[Expr]) -> Result<Vec<Expr>, ArgError> {
    let (last, rest) = v
        .split_last()
        .ok_or_else(|| ArgError("h2e needs a non-empty vector".into()))?;
    if last.is_zero() {
        return Err(ArgError(
            "h2e: the last element is 0 (a point at infinity)".into(),
        ));
    }
    Ok(rest.iter().map(|x| x / last).collect())
}

/// `angvec2r(θ, v)`: Rodrigues' rotation formula, Eq. 2.18, about `v` normalised.
pub fn angvec2r(theta: &Expr, v: &[Expr]) -> Result<Matrix, ArgError> {
    if v.len() != 3 {
        return Err(ArgError(format!(
            "angvec2r needs a 3-vector axis, got {} elements",
            v.len()
        )));
    }
    if v.iter().all(Expr::is_zero) {
        return Err(ArgError("angvec2r: the axis is the zero vector".into()));
    }
    let n = norm(v);
    let u: Vec<Expr> = v.iter().map(|x| x / &n).collect();
    Ok(rodrigues(theta, &u))
}

/// Eq. 2.18 for a unit axis `u`: R = I + sin θ \[u\]× + (1 − cos θ)\[u\]×².
pub fn rodrigues(theta: &Expr, u: &[Expr]) -> Matrix {
    let k = skew(u).expect("a 3-vector");
    let k2 = &k * &k;
    let i = Matrix::identity(3);
    let a = k.scale(&theta.sin());
    let b = k2.scale(&(Expr::one() - theta.cos()));
    i.try_add(&a)
        .and_then(|m| m.try_add(&b))
        .expect("3x3 sums")
        .with_kind(Kind::Rotation)
}

/// `oa2r(o, a)`: the rotation whose y-axis is along `o` and z-axis along `a` (Eq. 2.17):
/// n = o × a, o' = a × n, R = [n/|n| o'/|o'| a/|a|].
pub fn oa2r(o: &[Expr], a: &[Expr]) -> Result<Matrix, ArgError> {
    if o.len() != 3 || a.len() != 3 {
        return Err(ArgError("oa2r needs two 3-vectors".into()));
    }
    if a.iter().all(Expr::is_zero) {
        return Err(ArgError("oa2r: the approach vector a is zero".into()));
    }
    let n = cross(o, a);
    // Exactly parallel (or a zero o): no frame, as the numeric side says.
    if n.iter().all(Expr::is_zero) {
        return Err(ArgError(
            "oa2r: o and a are parallel (their cross product is 0): no frame".into(),
        ));
    }
    let o2 = cross(a, &n);
    let cols = [n.to_vec(), o2.to_vec(), a.to_vec()];
    let cols: Vec<Vec<Expr>> = cols
        .iter()
        .map(|c| {
            let l = norm(c);
            c.iter().map(|x| x / &l).collect()
        })
        .collect();
    let mut d = Vec::with_capacity(9);
    for i in 0..3 {
        for c in &cols {
            d.push(c[i].clone());
        }
    }
    Ok(Matrix::new(3, 3, d).with_kind(Kind::Rotation))
}

/// The exponential of so(2): `expm(skew(θ))` = rot2(θ) (Sect. 2.1.1.2).
pub fn exp_so2(theta: &Expr) -> Matrix {
    rot2(theta)
}

/// The exponential of so(3) for a rotation vector `w` (θ = |w| ≠ 0):
/// R = I + (sin θ/θ)\[w\]× + ((1 − cos θ)/θ²)\[w\]×², Eq. 2.18 with v̂ = w/θ.
pub fn exp_so3(w: &[Expr; 3]) -> Matrix {
    let theta = norm(w);
    let u: Vec<Expr> = w.iter().map(|x| x / &theta).collect();
    rodrigues(&theta, &u)
}

/// The exponential of se(2) for a twist (v₁, v₂, ω) with ω ≠ 0: rotation rot2(ω) and
/// translation V·v with V = [sin ω, −(1 − cos ω); 1 − cos ω, sin ω]/ω, where 1 − cos ω is
/// written 2 sin²(ω/2), which does not cancel for small ω.
pub fn exp_se2(v: &[Expr; 2], w: &Expr) -> Matrix {
    let s = w.sin();
    let omc = Expr::int(2) * (w / Expr::int(2)).sin().powi(2);
    let t = vec![
        (&s * &v[0] - &omc * &v[1]) / w,
        (&omc * &v[0] + &s * &v[1]) / w,
    ];
    Matrix::homogeneous(&rot2(w), &Matrix::column(t))
}

/// The exponential of se(3) for a twist (v, ω) with ω ≠ 0 (Sect. 2.3.3): θ = |ω|, unit axis
/// ŵ = ω/θ, rotation by Eq. 2.18, translation (Iθ + (1 − cos θ)\[ŵ\]× + (θ − sin θ)\[ŵ\]×²)·v/θ.
pub fn exp_se3(v: &[Expr; 3], w: &[Expr; 3]) -> Matrix {
    let theta = norm(w);
    let u: Vec<Expr> = w.iter().map(|x| x / &theta).collect();
    let r = rodrigues(&theta, &u);
    let k = skew(&u).expect("a 3-vector");
    let k2 = &k * &k;
    let g = Matrix::identity(3)
        .scale(&theta)
        .try_add(&k.scale(&(Expr::one() - theta.cos())))
        .and_then(|m| m.try_add(&k2.scale(&(&theta - theta.sin()))))
        .expect("3x3 sums");
    let vn = Matrix::column(v.iter().map(|x| x / &theta).collect());
    let t = &g * &vn;
    Matrix::homogeneous(&r, &t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sequences_parse_and_reject() {
        assert_eq!("ZYX".parse::<Sequence>().unwrap(), RpyOrder::Zyx.sequence());
        assert!("zzx".parse::<Sequence>().is_err());
        assert!("zy".parse::<Sequence>().is_err());
        assert!("abc".parse::<Sequence>().is_err());
    }

    #[test]
    fn skew_vex_round_trip() {
        let v = ["a", "b", "c"].map(Expr::sym).to_vec();
        assert_eq!(vex(&skew(&v).unwrap()).unwrap(), v);
        let t = ["a", "b", "c", "d", "e", "f"].map(Expr::sym).to_vec();
        assert_eq!(vexa(&skewa(&t).unwrap()).unwrap(), t);
        assert!(skew(&v[..2]).is_err());
    }
}
