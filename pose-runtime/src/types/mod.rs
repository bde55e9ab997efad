//! The typed API: SO2, SE2, SO3, SE3 and UnitQuaternion, generic over the scalar, each a
//! plain array in the layout of `pose_sym::codegen::model`, with `*` for composition and for
//! acting on points, and the [`LieGroup`] interface — all through generated kernels.
//!
//! Mapping to the Toolbox: `SO3.Rx(θ)` → [`SO3::rx`], `SO3.rpy(…)` → [`SO3::rpy`],
//! `SO3.eul(…)` → [`SO3::eul`], `SO3.angvec(θ, v)` → [`SO3::angvec`], `R.torpy()` →
//! [`SO3::to_rpy`], `R.toeul()` → [`SO3::to_eul`], `UnitQuaternion(R)` →
//! [`UnitQuaternion::from_so3`], `q.R` → [`UnitQuaternion::to_so3`], `SE3(R, t)` →
//! [`SE3::from_parts`].
//!
//! ```
//! use pose_runtime::types::{SE3, SO3, UnitQuaternion};
//! let a = SE3::from_parts(SO3::rz(0.5), [1.0, 2.0, 3.0]);
//! let p = a * [1.0, 0.0, 0.0];
//! assert!((p[0] - (1.0 + 0.5f64.cos())).abs() < 1e-15);
//! // The book: q = UnitQuaternion(rpy2tr(0.1, 0.2, 0.3)) prints 0.98335 < 0.034271, 0.10602, 0.14357 >.
//! let q = UnitQuaternion::from_so3(&SO3::rpy(0.1, 0.2, 0.3));
//! assert_eq!(q.to_string(), "0.98335 < 0.034271, 0.10602, 0.14357 >");
//! ```

use crate::group::{check_rotation, LieGroup, PoseError};
use crate::kernels as k;
use crate::Real;
#[cfg(feature = "std")]
use core::fmt;
use core::ops::{Div, Mul};

pub(crate) fn max_abs_diff<T: Real>(a: &[T], b: &[T]) -> T {
    a.iter()
        .zip(b)
        .map(|(x, y)| (*x - *y).abs())
        .fold(T::lit(0.0), |m, d| if d > m { d } else { m })
}

macro_rules! group_ops {
    ($ty:ident, $n:literal, $pt:literal, $tan:ty, $compose:ident, $inverse:ident, $act:ident, $exp:expr, $log:expr, $mat:path) => {
        impl<T: Real> LieGroup for $ty<T> {
            type Scalar = T;
            type Point = [T; $pt];
            type Tangent = $tan;
            fn identity() -> Self {
                <$ty<T>>::identity()
            }
            fn compose(&self, o: &Self) -> Self {
                $ty(k::$compose(&self.0, &o.0))
            }
            fn inverse(&self) -> Self {
                $ty(k::$inverse(&self.0))
            }
            fn act(&self, p: &[T; $pt]) -> [T; $pt] {
                k::$act(&self.0, p)
            }
            fn exp(v: &$tan) -> Self {
                let f: fn(&$tan) -> [T; $n] = $exp;
                $ty(f(v))
            }
            fn log(&self) -> $tan {
                let f: fn(&[T; $n]) -> $tan = $log;
                f(&self.0)
            }
            fn distance(&self, o: &Self) -> T {
                max_abs_diff(&$mat(&self.0), &$mat(&o.0))
            }
        }

        impl<T: Real> Mul for $ty<T> {
            type Output = $ty<T>;
            /// Composition.
            fn mul(self, o: $ty<T>) -> $ty<T> {
                self.compose(&o)
            }
        }

        impl<T: Real> Mul<[T; $pt]> for $ty<T> {
            type Output = [T; $pt];
            /// Acting on a point.
            fn mul(self, p: [T; $pt]) -> [T; $pt] {
                self.act(&p)
            }
        }

        impl<T: Real> Div for $ty<T> {
            type Output = $ty<T>;
            /// `a / b = a · b⁻¹` (the book's `q / q` is the identity).
            fn div(self, o: $ty<T>) -> $ty<T> {
                self.compose(&o.inverse())
            }
        }

        impl<T: Real> $ty<T> {
            /// The raw array, in the documented layout.
            pub fn as_array(&self) -> &[T; $n] {
                &self.0
            }
        }
    };
}

mod dual;
pub mod interop;
mod jacobians;
mod quaternion;
mod sequence;
mod vq;
pub use dual::UnitDualQuaternion;
pub use quaternion::Quaternion;
pub use sequence::Sequence;
pub use vq::VQPose;

/// A 2D rotation, stored `[cos θ, sin θ]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SO2<T = f64>([T; 2]);

impl<T: Real> SO2<T> {
    /// The identity.
    pub fn identity() -> SO2<T> {
        SO2([T::lit(1.0), T::lit(0.0)])
    }
    /// `SO2(θ)`.
    pub fn new(theta: T) -> SO2<T> {
        SO2(k::so2_exp(theta))
    }
    /// From `[cos θ, sin θ]`, trusted.
    pub fn from_array_unchecked(a: [T; 2]) -> SO2<T> {
        SO2(a)
    }
    /// The angle in (−π, π].
    pub fn angle(&self) -> T {
        k::so2_log(&self.0)
    }
    /// The 2×2 matrix, row-major.
    pub fn matrix(&self) -> [T; 4] {
        k::so2_to_matrix(&self.0)
    }
}

group_ops!(
    SO2,
    2,
    2,
    T,
    so2_compose,
    so2_inverse,
    so2_act,
    |t| k::so2_exp(*t),
    |a| k::so2_log(a),
    k::so2_to_matrix
);

/// A 2D rigid transform, stored `[cos θ, sin θ, x, y]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SE2<T = f64>([T; 4]);

impl<T: Real> SE2<T> {
    /// The identity.
    pub fn identity() -> SE2<T> {
        SE2([T::lit(1.0), T::lit(0.0), T::lit(0.0), T::lit(0.0)])
    }
    /// `SE2(x, y, θ)`.
    pub fn new(x: T, y: T, theta: T) -> SE2<T> {
        let [c, s] = k::so2_exp(theta);
        SE2([c, s, x, y])
    }
    /// From `[cos θ, sin θ, x, y]`, trusted.
    pub fn from_array_unchecked(a: [T; 4]) -> SE2<T> {
        SE2(a)
    }
    /// The 3×3 homogeneous matrix, row-major.
    pub fn matrix(&self) -> [T; 9] {
        k::se2_to_matrix(&self.0)
    }
}

group_ops!(
    SE2,
    4,
    2,
    [T; 3],
    se2_compose,
    se2_inverse,
    se2_act,
    |s| k::se2_exp(s),
    |a| k::se2_log(a),
    k::se2_to_matrix
);

/// A 3D rotation matrix, row-major.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SO3<T = f64>([T; 9]);

impl<T: Real> SO3<T> {
    /// The identity.
    pub fn identity() -> SO3<T> {
        SO3::rx(T::lit(0.0))
    }
    /// `SO3.Rx(θ)`.
    pub fn rx(theta: T) -> SO3<T> {
        SO3(k::so3_rotx(theta))
    }
    /// `SO3.Ry(θ)`.
    pub fn ry(theta: T) -> SO3<T> {
        SO3(k::so3_roty(theta))
    }
    /// `SO3.Rz(θ)`.
    pub fn rz(theta: T) -> SO3<T> {
        SO3(k::so3_rotz(theta))
    }
    /// `SO3.rpy(roll, pitch, yaw)` in the default `zyx` order (Eq. 2.15).
    pub fn rpy(roll: T, pitch: T, yaw: T) -> SO3<T> {
        SO3(k::so3_from_rpy_zyx(&[roll, pitch, yaw]))
    }
    /// `SO3.eul(φ, θ, ψ)` (ZYZ, Eq. 2.14).
    pub fn eul(phi: T, theta: T, psi: T) -> SO3<T> {
        SO3(k::so3_from_eul(&[phi, theta, psi]))
    }
    /// `SO3.angvec(θ, v)` (Eq. 2.18); `v` need not be unit.
    pub fn angvec(theta: T, v: [T; 3]) -> Result<SO3<T>, PoseError> {
        if v.iter().all(|x| x.to_f64() == 0.0) {
            return Err(PoseError::ZeroNorm);
        }
        Ok(SO3(k::so3_from_angvec(
            theta,
            &crate::group::in_norm_range(v),
        )))
    }
    /// From a row-major matrix, validated (finite, orthonormal within
    /// [`crate::group::ORTHONORMAL_TOLERANCE`], determinant +1).
    pub fn from_matrix(r: [T; 9]) -> Result<SO3<T>, PoseError> {
        let f: [f64; 9] = r.map(Real::to_f64);
        check_rotation(&f, 3)?;
        Ok(SO3(r))
    }
    /// From a row-major matrix, trusted to be a rotation.
    pub fn from_matrix_unchecked(r: [T; 9]) -> SO3<T> {
        SO3(r)
    }
    /// `SO3.oa(o, a)`: the frame whose y axis is along `o` and z axis along `a` (Eq. 2.19).
    pub fn oa(o: [T; 3], a: [T; 3]) -> Result<SO3<T>, PoseError> {
        if o.iter().all(|x| x.to_f64() == 0.0) || a.iter().all(|x| x.to_f64() == 0.0) {
            return Err(PoseError::ZeroNorm);
        }
        SO3::from_matrix(k::so3_from_oa(&o, &a))
    }
    /// Any of the twelve three-angle sequences.
    pub fn from_sequence(seq: Sequence, angles: [T; 3]) -> SO3<T> {
        SO3(seq.matrix(&angles))
    }
    /// The angles of any of the twelve sequences.
    pub fn to_sequence(&self, seq: Sequence) -> [T; 3] {
        seq.angles(&self.0)
    }
    /// `R.toangvec()`: the angle in [0, π] and the unit axis.
    pub fn to_angvec(&self) -> (T, [T; 3]) {
        let a = k::so3_to_angvec(&self.0);
        (a[0], [a[1], a[2], a[3]])
    }
    /// `R.UnitQuaternion`.
    pub fn to_quaternion(&self) -> UnitQuaternion<T> {
        UnitQuaternion::from_so3(self)
    }
    /// `R.torpy()`: (roll, pitch, yaw), zyx.
    pub fn to_rpy(&self) -> [T; 3] {
        k::so3_to_rpy_zyx(&self.0)
    }
    /// `R.toeul()`: (φ, θ, ψ) with θ ∈ [0, π].
    pub fn to_eul(&self) -> [T; 3] {
        k::so3_to_eul(&self.0)
    }
    /// The matrix, row-major.
    pub fn matrix(&self) -> [T; 9] {
        self.0
    }
}

group_ops!(
    SO3,
    9,
    3,
    [T; 3],
    so3_compose,
    so3_inverse,
    so3_act,
    |w| k::so3_exp(w),
    |a| k::so3_log(a),
    so3_identity_matrix
);

fn so3_identity_matrix<T: Real>(a: &[T; 9]) -> [T; 9] {
    *a
}

/// A 3D rigid transform: `R` row-major, then `t`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SE3<T = f64>([T; 12]);

impl<T: Real> SE3<T> {
    /// The identity.
    pub fn identity() -> SE3<T> {
        SE3::from_parts(SO3::identity(), [T::lit(0.0); 3])
    }
    /// `SE3(R, t)`.
    pub fn from_parts(r: SO3<T>, t: [T; 3]) -> SE3<T> {
        let mut a = [T::lit(0.0); 12];
        a[..9].copy_from_slice(&r.0);
        a[9..].copy_from_slice(&t);
        SE3(a)
    }
    /// `SE3(x, y, z)`: a pure translation.
    pub fn transl(x: T, y: T, z: T) -> SE3<T> {
        SE3::from_parts(SO3::identity(), [x, y, z])
    }
    /// `T.R`.
    pub fn rotation(&self) -> SO3<T> {
        let mut r = [T::lit(0.0); 9];
        r.copy_from_slice(&self.0[..9]);
        SO3(r)
    }
    /// `T.t`.
    pub fn translation(&self) -> [T; 3] {
        [self.0[9], self.0[10], self.0[11]]
    }
    /// From a row-major 4×4 homogeneous matrix, validated.
    pub fn from_matrix(m: [T; 16]) -> Result<SE3<T>, PoseError> {
        if let Some(index) = m.iter().position(|v| !v.to_f64().is_finite()) {
            return Err(PoseError::NonFinite { index });
        }
        let bottom = [m[12], m[13], m[14], m[15]].map(Real::to_f64);
        let error = bottom[0]
            .abs()
            .max(bottom[1].abs())
            .max(bottom[2].abs())
            .max((bottom[3] - 1.0).abs());
        if error > 1e-12 {
            return Err(PoseError::NotHomogeneous { error });
        }
        let a = k::se3_from_matrix(&m);
        SO3::from_matrix([a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]])?;
        Ok(SE3(a))
    }
    /// The 4×4 homogeneous matrix, row-major.
    pub fn matrix(&self) -> [T; 16] {
        k::se3_to_matrix(&self.0)
    }
    /// From the raw `[R row-major, t]` array, trusted.
    pub fn from_array_unchecked(a: [T; 12]) -> SE3<T> {
        SE3(a)
    }
    /// `R.SE3`: a pure rotation.
    pub fn from_rotation(r: SO3<T>) -> SE3<T> {
        SE3::from_parts(r, [T::lit(0.0); 3])
    }
    /// `T.Twist`: the twist (v, ω) whose exponential this is.
    pub fn to_twist(&self) -> [T; 6] {
        self.log()
    }
    /// `T1.interp(T2, s)` as the Toolbox interpolates (`trinterp`, `tranimate`): the
    /// rotation along the geodesic R₁·exp(s·log(R₁ᵀR₂)), the translation linearly; `s = 0`
    /// gives `self`, `s = 1` gives `other`.
    pub fn interp(&self, other: &SE3<T>, s: T) -> SE3<T> {
        let ra = self.rotation();
        let w = ra.inverse().compose(&other.rotation()).log();
        let r = ra.compose(&SO3::exp(&w.map(|x| x * s)));
        let (ta, tb) = (self.translation(), other.translation());
        SE3::from_parts(r, core::array::from_fn(|i| ta[i] + (tb[i] - ta[i]) * s))
    }
}

group_ops!(
    SE3,
    12,
    3,
    [T; 6],
    se3_compose,
    se3_inverse,
    se3_act,
    |s| k::se3_exp(s),
    |a| k::se3_log(a),
    k::se3_to_matrix
);

/// A unit quaternion `[s, x, y, z]`, scalar part ≥ 0 at construction (the MATLAB Toolbox's
/// convention), printed `s < x, y, z >`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitQuaternion<T = f64>([T; 4]);

impl<T: Real> UnitQuaternion<T> {
    /// The identity `1 < 0, 0, 0 >`.
    pub fn identity() -> UnitQuaternion<T> {
        UnitQuaternion([T::lit(1.0), T::lit(0.0), T::lit(0.0), T::lit(0.0)])
    }
    /// From `[s, x, y, z]`, normalised, with s made non-negative; an error for a zero or
    /// non-finite quaternion.
    pub fn new(q: [T; 4]) -> Result<UnitQuaternion<T>, PoseError> {
        if let Some(index) = q.iter().position(|v| !v.to_f64().is_finite()) {
            return Err(PoseError::NonFinite { index });
        }
        if q.iter().all(|x| x.to_f64() == 0.0) {
            return Err(PoseError::ZeroNorm);
        }
        let u = k::quat_normalize(&crate::group::in_norm_range(q));
        Ok(UnitQuaternion(if u[0].to_f64() < 0.0 {
            u.map(|x| -x)
        } else {
            u
        }))
    }
    /// `UnitQuaternion.rpy(roll, pitch, yaw)` (zyx).
    pub fn rpy(roll: T, pitch: T, yaw: T) -> UnitQuaternion<T> {
        UnitQuaternion::from_so3(&SO3::rpy(roll, pitch, yaw))
    }
    /// `UnitQuaternion.eul(φ, θ, ψ)` (ZYZ).
    pub fn eul(phi: T, theta: T, psi: T) -> UnitQuaternion<T> {
        UnitQuaternion::from_so3(&SO3::eul(phi, theta, psi))
    }
    /// `UnitQuaternion.angvec(θ, v)`.
    pub fn angvec(theta: T, v: [T; 3]) -> Result<UnitQuaternion<T>, PoseError> {
        Ok(UnitQuaternion::from_so3(&SO3::angvec(theta, v)?))
    }
    /// `q.unit()`: renormalised (after drift), s kept ≥ 0.
    pub fn unit(&self) -> UnitQuaternion<T> {
        UnitQuaternion::new(self.0).unwrap_or_else(|_| UnitQuaternion::identity())
    }
    /// `q1 .* q2`: the product, renormalised.
    pub fn mul_unit(&self, o: &UnitQuaternion<T>) -> UnitQuaternion<T> {
        UnitQuaternion(k::quat_normalize(&k::quat_compose(&self.0, &o.0)))
    }
    /// `q.interp(q2, s)`: spherical linear interpolation, the shorter way round.
    pub fn slerp(&self, o: &UnitQuaternion<T>, s: T) -> UnitQuaternion<T> {
        let dot = (0..4).fold(T::lit(0.0), |a, i| a + self.0[i] * o.0[i]);
        let o = if dot.to_f64() < 0.0 {
            o.0.map(|x| -x)
        } else {
            o.0
        };
        let rel = k::quat_compose(&k::quat_inverse(&self.0), &o);
        let w = k::quat_log(&rel).map(|x| x * s);
        UnitQuaternion(k::quat_compose(&self.0, &k::quat_exp(&w)))
    }
    /// `q.toangvec()`.
    pub fn to_angvec(&self) -> (T, [T; 3]) {
        self.to_so3().to_angvec()
    }
    /// `UnitQuaternion(R)` (Shepperd's method, s ≥ 0).
    pub fn from_so3(r: &SO3<T>) -> UnitQuaternion<T> {
        UnitQuaternion(k::quat_from_matrix(&r.0))
    }
    /// `q.R`.
    pub fn to_so3(&self) -> SO3<T> {
        SO3(k::quat_to_matrix(&self.0))
    }
    /// The components `[s, x, y, z]`.
    pub fn components(&self) -> [T; 4] {
        self.0
    }
    /// From `[s, x, y, z]`, trusted to be unit.
    pub fn new_unchecked(q: [T; 4]) -> UnitQuaternion<T> {
        UnitQuaternion(q)
    }
}

group_ops!(
    UnitQuaternion,
    4,
    3,
    [T; 3],
    quat_compose,
    quat_inverse,
    quat_act,
    |w| k::quat_exp(w),
    |a| k::quat_log(a),
    k::quat_to_matrix
);

#[cfg(feature = "std")]
impl<T: Real> fmt::Display for UnitQuaternion<T> {
    /// `0.98335 < 0.034271, 0.10602, 0.14357 >`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [s, x, y, z] = self.0.map(|v| crate::format::format_g(v.to_f64()));
        write!(f, "{s} < {x}, {y}, {z} >")
    }
}

mod nalgebra_interop;

#[cfg(feature = "std")]
mod display {
    //! Matrices print in MATLAB's short format, as the chapter prints `R =` values.
    use super::*;
    use crate::format::format_short;

    fn rows<T: Real>(m: &[T], n: usize) -> Vec<Vec<f64>> {
        m.chunks(n)
            .map(|r| r.iter().map(|v| v.to_f64()).collect())
            .collect()
    }

    impl<T: Real> fmt::Display for SO2<T> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&format_short(&rows(&self.matrix(), 2)))
        }
    }

    impl<T: Real> fmt::Display for SE2<T> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&format_short(&rows(&self.matrix(), 3)))
        }
    }

    impl<T: Real> fmt::Display for SO3<T> {
        /// ```
        /// use pose_runtime::types::SO3;
        /// assert_eq!(SO3::<f64>::rx(std::f64::consts::FRAC_PI_2).to_string(),
        ///     "    1.0000         0         0\n         0    0.0000   -1.0000\n         0    1.0000    0.0000");
        /// ```
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&format_short(&rows(&self.0, 3)))
        }
    }

    impl<T: Real> fmt::Display for SE3<T> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(&format_short(&rows(&self.matrix(), 4)))
        }
    }
}
