//! The unit dual quaternion of Sect. 2.3.4: r + εd with r a unit quaternion (the rotation)
//! and d = ½ t r (the translation); composition is the dual-quaternion product.

use super::{max_abs_diff, SE3};
use crate::group::{LieGroup, PoseError};
use crate::kernels as k;
use crate::Real;
use core::ops::{Div, Mul};

/// A unit dual quaternion `[rs, rx, ry, rz, ds, dx, dy, dz]`: real part, then dual part.
///
/// ```
/// use pose_runtime::group::LieGroup;
/// use pose_runtime::types::{SE3, SO3, UnitDualQuaternion};
/// let a = SE3::from_parts(SO3::rx(0.3), [1.0, 0.0, 2.0]);
/// let d = UnitDualQuaternion::from(a);
/// assert!((d * d.inverse()).to_se3().distance(&SE3::identity()) < 1e-15);
/// assert!((d * [0.0, 1.0, 0.0])[2] - (2.0 + 0.3f64.sin()) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDualQuaternion<T = f64>([T; 8]);

impl<T: Real> UnitDualQuaternion<T> {
    /// The identity `1 + ε0`.
    pub fn identity() -> UnitDualQuaternion<T> {
        let mut a = [T::lit(0.0); 8];
        a[0] = T::lit(1.0);
        UnitDualQuaternion(a)
    }
    /// From any 8 numbers (real, dual), normalised: |r| = 1 and r·d = 0 (the nearest unit
    /// dual quaternion); an error for a zero real part or a non-finite entry.
    pub fn normalize(a: [T; 8]) -> Result<UnitDualQuaternion<T>, PoseError> {
        if let Some(index) = a.iter().position(|v| !v.to_f64().is_finite()) {
            return Err(PoseError::NonFinite { index });
        }
        if a[..4].iter().all(|x| x.to_f64() == 0.0) {
            return Err(PoseError::ZeroNorm);
        }
        Ok(UnitDualQuaternion(k::udq_normalize(&a)))
    }
    /// From `[real, dual]`, trusted to be a unit dual quaternion.
    pub fn from_array_unchecked(a: [T; 8]) -> UnitDualQuaternion<T> {
        UnitDualQuaternion(a)
    }
    /// As an (R, t) pose.
    pub fn to_se3(&self) -> SE3<T> {
        SE3::from_array_unchecked(k::udq_to_se3(&self.0))
    }
    /// The 4×4 homogeneous matrix, row-major.
    pub fn matrix(&self) -> [T; 16] {
        udq_matrix(&self.0)
    }
}

fn udq_matrix<T: Real>(a: &[T; 8]) -> [T; 16] {
    k::se3_to_matrix(&k::udq_to_se3(a))
}

impl<T: Real> From<SE3<T>> for UnitDualQuaternion<T> {
    fn from(p: SE3<T>) -> UnitDualQuaternion<T> {
        UnitDualQuaternion(k::udq_from_se3(p.as_array()))
    }
}

group_ops!(
    UnitDualQuaternion,
    8,
    3,
    [T; 6],
    udq_compose,
    udq_inverse,
    udq_act,
    |s| k::udq_exp(s),
    |a| k::udq_log(a),
    udq_matrix
);
