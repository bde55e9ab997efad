//! The vector–quaternion pose of Sect. 2.2.2.2 (which the MATLAB Toolbox lacks): 7 numbers,
//! singularity free, composed as (t₁ + q₁·t₂, q₁q₂).

use super::{max_abs_diff, UnitQuaternion, SE3};
use crate::group::LieGroup;
use crate::kernels as k;
use crate::Real;
use core::ops::{Div, Mul};

/// A pose `[tx, ty, tz, s, x, y, z]`: translation, then a unit quaternion.
///
/// ```
/// use pose_runtime::group::LieGroup;
/// use pose_runtime::types::{SE3, SO3, VQPose};
/// let a = SE3::from_parts(SO3::rz(0.5), [1.0, 2.0, 3.0]);
/// let v = VQPose::from(a);
/// assert!((v * v).to_se3().distance(&(a * a)) < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VQPose<T = f64>([T; 7]);

impl<T: Real> VQPose<T> {
    /// The identity.
    pub fn identity() -> VQPose<T> {
        VQPose::new([T::lit(0.0); 3], &UnitQuaternion::identity())
    }
    /// From a translation and an orientation.
    pub fn new(t: [T; 3], q: &UnitQuaternion<T>) -> VQPose<T> {
        let q = q.components();
        VQPose([t[0], t[1], t[2], q[0], q[1], q[2], q[3]])
    }
    /// From `[tx, ty, tz, s, x, y, z]`, trusted (the quaternion unit).
    pub fn from_array_unchecked(a: [T; 7]) -> VQPose<T> {
        VQPose(a)
    }
    /// The translation.
    pub fn translation(&self) -> [T; 3] {
        [self.0[0], self.0[1], self.0[2]]
    }
    /// The orientation.
    pub fn rotation(&self) -> UnitQuaternion<T> {
        UnitQuaternion::new_unchecked([self.0[3], self.0[4], self.0[5], self.0[6]])
    }
    /// As an (R, t) pose.
    pub fn to_se3(&self) -> SE3<T> {
        SE3::from_array_unchecked(k::vq_to_se3(&self.0))
    }
    /// The 4×4 homogeneous matrix, row-major.
    pub fn matrix(&self) -> [T; 16] {
        vq_matrix(&self.0)
    }
}

fn vq_matrix<T: Real>(a: &[T; 7]) -> [T; 16] {
    k::se3_to_matrix(&k::vq_to_se3(a))
}

impl<T: Real> From<SE3<T>> for VQPose<T> {
    fn from(p: SE3<T>) -> VQPose<T> {
        VQPose(k::vq_from_se3(p.as_array()))
    }
}

group_ops!(
    VQPose,
    7,
    3,
    [T; 6],
    vq_compose,
    vq_inverse,
    vq_act,
    |s| k::vq_exp(s),
    |a| k::vq_log(a),
    vq_matrix
);
