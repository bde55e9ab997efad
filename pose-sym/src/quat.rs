//! Symbolic quaternions (Sect. 2.2.1.7): `q = s + v₁i + v₂j + v₃k`, written `s < v₁, v₂, v₃ >`.

use crate::expr::Expr;
use crate::matrix::{Kind, Matrix};
use std::fmt;

/// A quaternion with symbolic components, scalar first.
///
/// ```
/// use pose_sym::{quat::Quaternion, Expr};
/// let i = Quaternion::new(Expr::zero(), Expr::one(), Expr::zero(), Expr::zero());
/// // i² = −1 (Eq. 2.21)
/// assert_eq!(i.mul(&i).to_string(), "-1 < 0, 0, 0 >");
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Quaternion {
    /// Scalar part.
    pub s: Expr,
    /// Vector part.
    pub v: [Expr; 3],
}

impl Quaternion {
    /// `s < x, y, z >`.
    pub fn new(s: Expr, x: Expr, y: Expr, z: Expr) -> Quaternion {
        Quaternion { s, v: [x, y, z] }
    }

    /// The pure quaternion `0 < v >` of a vector.
    pub fn pure(v: &[Expr; 3]) -> Quaternion {
        Quaternion {
            s: Expr::zero(),
            v: v.clone(),
        }
    }

    /// The components `[s, x, y, z]`.
    pub fn to_vec(&self) -> Vec<Expr> {
        vec![
            self.s.clone(),
            self.v[0].clone(),
            self.v[1].clone(),
            self.v[2].clone(),
        ]
    }

    /// The Hamilton product `q₁ ∘ q₂ = s₁s₂ − v₁·v₂ < s₁v₂ + s₂v₁ + v₁ × v₂ >`.
    pub fn mul(&self, o: &Quaternion) -> Quaternion {
        let (a, b) = (&self.v, &o.v);
        let dot = Expr::add((0..3).map(|i| &a[i] * &b[i]).collect());
        let cross = [
            &a[1] * &b[2] - &a[2] * &b[1],
            &a[2] * &b[0] - &a[0] * &b[2],
            &a[0] * &b[1] - &a[1] * &b[0],
        ];
        let v = [0, 1, 2].map(|i| &self.s * &b[i] + &o.s * &a[i] + &cross[i]);
        Quaternion {
            s: &self.s * &o.s - dot,
            v,
        }
    }

    /// The conjugate `s < −v >` (the inverse of a unit quaternion).
    pub fn conj(&self) -> Quaternion {
        Quaternion {
            s: self.s.clone(),
            v: [-&self.v[0], -&self.v[1], -&self.v[2]],
        }
    }

    /// `s² + v₁² + v₂² + v₃²`, the squared norm.
    pub fn norm2(&self) -> Expr {
        Expr::add(self.to_vec().iter().map(|x| x.powi(2)).collect())
    }

    /// Element-wise sum.
    pub fn add(&self, o: &Quaternion) -> Quaternion {
        Quaternion {
            s: &self.s + &o.s,
            v: [0, 1, 2].map(|i| &self.v[i] + &o.v[i]),
        }
    }

    /// Element-wise difference.
    pub fn sub(&self, o: &Quaternion) -> Quaternion {
        Quaternion {
            s: &self.s - &o.s,
            v: [0, 1, 2].map(|i| &self.v[i] - &o.v[i]),
        }
    }

    /// Every component times `k`.
    pub fn scale(&self, k: &Expr) -> Quaternion {
        Quaternion {
            s: &self.s * k,
            v: [0, 1, 2].map(|i| &self.v[i] * k),
        }
    }

    /// The inverse `conj(q)/|q|²`.
    pub fn inverse(&self) -> Quaternion {
        self.conj().scale(&self.norm2().recip())
    }

    /// `q ∘ 0<v> ∘ q⁻¹` for a unit quaternion, written with the conjugate.
    pub fn rotate(&self, v: &[Expr; 3]) -> [Expr; 3] {
        let r = self.mul(&Quaternion::pure(v)).mul(&self.conj());
        r.v
    }

    /// The rotation matrix of a unit quaternion, by definition: its columns are the images of
    /// the unit axes under `v ↦ q ∘ v ∘ q⁻¹`. Simplify it under the unit side relation to get
    /// the familiar `1 − 2(y² + z²)` form.
    pub fn to_rotation(&self) -> Matrix {
        let (o, z) = (Expr::one(), Expr::zero());
        let cols = [
            self.rotate(&[o.clone(), z.clone(), z.clone()]),
            self.rotate(&[z.clone(), o.clone(), z.clone()]),
            self.rotate(&[z.clone(), z, o]),
        ];
        let mut d = Vec::with_capacity(9);
        for i in 0..3 {
            for c in &cols {
                d.push(c[i].clone());
            }
        }
        Matrix::new(3, 3, d).with_kind(Kind::Rotation)
    }

    /// The unit quaternion of a rotation of θ about a unit axis (Eq. 2.22):
    /// `cos(θ/2) < v̂ sin(θ/2) >`.
    pub fn from_angvec(theta: &Expr, u: &[Expr; 3]) -> Quaternion {
        let h = theta / Expr::int(2);
        let s = h.sin();
        Quaternion {
            s: h.cos(),
            v: [0, 1, 2].map(|i| &u[i] * &s),
        }
    }
}

impl fmt::Display for Quaternion {
    /// `s < x, y, z >` as the chapter prints quaternions.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} < {}, {}, {} >",
            self.s, self.v[0], self.v[1], self.v[2]
        )
    }
}
