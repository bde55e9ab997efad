//! Plücker lines: a line in space as (moment, direction), the moment being p × w for any
//! point p of the line — the form the book prints a twist's screw axis in
//! (`Twist('R', [0 0 1], [2 3 2], 0.5).line` = `{ 3 -2 0; 0 0 1 }`, Sect. 2.2.2.3).
//! Every closed form is a generated kernel.
//!
//! ```
//! use pose_runtime::plucker::Plucker;
//! // The z-axis shifted to x = 1, and the y-axis: they pass 1 apart.
//! let a = Plucker::from_points([1.0f64, 0.0, 0.0], [1.0, 0.0, 1.0]).unwrap();
//! let b = Plucker::from_points([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]).unwrap();
//! assert!((a.distance(&b) - 1.0).abs() < 1e-15);
//! assert_eq!(a.point(), [1.0, 0.0, 0.0]);
//! ```

use crate::group::PoseError;
use crate::kernels as k;
use crate::lanes::Lanes;
use crate::Real;
#[cfg(feature = "std")]
use core::fmt;

/// A line: `[v₁, v₂, v₃, w₁, w₂, w₃]`, moment then direction (w ≠ 0, v ⟂ w).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plucker<T = f64>([T; 6]);

impl<T: Real> Plucker<T> {
    /// `Plucker(p, q)`: the line through two points, directed from q to p.
    pub fn from_points(p: [T; 3], q: [T; 3]) -> Result<Plucker<T>, PoseError> {
        if let Some(index) = p.iter().chain(&q).position(|v| !v.to_f64().is_finite()) {
            return Err(PoseError::NonFinite { index });
        }
        if p == q {
            return Err(PoseError::ZeroNorm);
        }
        Ok(Plucker(k::plucker_from_points(&p, &q)))
    }

    /// From a moment and a direction, checked: the direction non-zero, the two orthogonal
    /// (the Plücker constraint) within 1e-9 relative.
    pub fn new(v: [T; 3], w: [T; 3]) -> Result<Plucker<T>, PoseError> {
        let l = [v[0], v[1], v[2], w[0], w[1], w[2]];
        if let Some(index) = l.iter().position(|x| !x.to_f64().is_finite()) {
            return Err(PoseError::NonFinite { index });
        }
        let f = l.map(Real::to_f64);
        let nw = Lanes::sqrt(f[3] * f[3] + f[4] * f[4] + f[5] * f[5]);
        if nw == 0.0 {
            return Err(PoseError::ZeroNorm);
        }
        let nv = Lanes::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
        let dot = (f[0] * f[3] + f[1] * f[4] + f[2] * f[5]).abs();
        if dot > 1e-9 * nw * nv.max(1.0) {
            return Err(PoseError::NotPlucker { error: dot / nw });
        }
        Ok(Plucker(l))
    }

    /// From `[v, w]`, trusted to be a line.
    pub fn new_unchecked(l: [T; 6]) -> Plucker<T> {
        Plucker(l)
    }

    /// The moment v.
    pub fn moment(&self) -> [T; 3] {
        [self.0[0], self.0[1], self.0[2]]
    }

    /// The direction w.
    pub fn direction(&self) -> [T; 3] {
        [self.0[3], self.0[4], self.0[5]]
    }

    /// `[v, w]`.
    pub fn as_array(&self) -> &[T; 6] {
        &self.0
    }

    /// The point of the line nearest the origin.
    pub fn point(&self) -> [T; 3] {
        k::plucker_point(&self.0)
    }

    /// The point of the line nearest `p`.
    pub fn closest(&self, p: &[T; 3]) -> [T; 3] {
        k::plucker_closest(&self.0, p)
    }

    /// The distance from `p` to the line.
    pub fn distance_to_point(&self, p: &[T; 3]) -> T {
        k::plucker_point_distance(&self.0, p)
    }

    /// The shortest distance between two lines (for parallel ones, from a point of one to
    /// the other).
    pub fn distance(&self, o: &Plucker<T>) -> T {
        let (a, b) = (self.direction(), o.direction());
        let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let na = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let nb = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
        if (dot / (na * nb)).abs().to_f64() > 1.0 - 1e-10 {
            o.distance_to_point(&self.point())
        } else {
            k::plucker_distance(&self.0, &o.0)
        }
    }
}

#[cfg(feature = "std")]
impl<T: Real> fmt::Display for Plucker<T> {
    /// `{ 3 -2 0; 0 0 1 }`, as the book prints a line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let g = |s: &[T]| {
            s.iter()
                .map(|x| crate::format::format_g(x.to_f64()))
                .collect::<Vec<_>>()
                .join(" ")
        };
        write!(f, "{{ {}; {} }}", g(&self.0[..3]), g(&self.0[3..]))
    }
}
