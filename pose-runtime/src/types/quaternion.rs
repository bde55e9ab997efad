//! The general quaternion of Sect. 2.2.1.7: element-wise + and −, scaling, the Hamilton
//! product, conjugate and norm. Rotations use [`super::UnitQuaternion`].

use super::UnitQuaternion;
use crate::group::PoseError;
use crate::kernels as k;
use crate::Real;
#[cfg(feature = "std")]
use core::fmt;
use core::ops::{Add, Mul, Neg, Sub};

/// A quaternion `[s, x, y, z]` of any norm.
///
/// ```
/// use pose_runtime::types::Quaternion;
/// let i = Quaternion::new(0.0, 1.0, 0.0, 0.0);
/// let j = Quaternion::new(0.0, 0.0, 1.0, 0.0);
/// assert_eq!(i * j, Quaternion::new(0.0, 0.0, 0.0, 1.0)); // ij = k
/// assert_eq!((i * i).components(), [-1.0, 0.0, 0.0, 0.0]); // i² = −1
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quaternion<T = f64>([T; 4]);

impl<T: Real> Quaternion<T> {
    /// `s + xi + yj + zk`.
    pub fn new(s: T, x: T, y: T, z: T) -> Quaternion<T> {
        Quaternion([s, x, y, z])
    }
    /// The components `[s, x, y, z]`.
    pub fn components(&self) -> [T; 4] {
        self.0
    }
    /// The components, borrowed.
    pub fn as_array(&self) -> &[T; 4] {
        &self.0
    }
    /// The conjugate `s − v`.
    pub fn conj(&self) -> Quaternion<T> {
        Quaternion(k::quat_inverse(&self.0))
    }
    /// The norm √(s² + |v|²).
    pub fn norm(&self) -> T {
        self.0.iter().fold(T::lit(0.0), |a, x| a + *x * *x).sqrt()
    }
    /// `q.unit()`: the unit quaternion along this one (s made ≥ 0).
    pub fn unit(&self) -> Result<UnitQuaternion<T>, PoseError> {
        UnitQuaternion::new(self.0)
    }
}

impl<T: Real> Add for Quaternion<T> {
    type Output = Quaternion<T>;
    fn add(self, o: Quaternion<T>) -> Quaternion<T> {
        Quaternion(core::array::from_fn(|i| self.0[i] + o.0[i]))
    }
}

impl<T: Real> Sub for Quaternion<T> {
    type Output = Quaternion<T>;
    fn sub(self, o: Quaternion<T>) -> Quaternion<T> {
        Quaternion(core::array::from_fn(|i| self.0[i] - o.0[i]))
    }
}

impl<T: Real> Neg for Quaternion<T> {
    type Output = Quaternion<T>;
    fn neg(self) -> Quaternion<T> {
        Quaternion(self.0.map(|x| -x))
    }
}

impl<T: Real> Mul<T> for Quaternion<T> {
    type Output = Quaternion<T>;
    /// Scaling.
    fn mul(self, k: T) -> Quaternion<T> {
        Quaternion(self.0.map(|x| x * k))
    }
}

impl<T: Real> Mul for Quaternion<T> {
    type Output = Quaternion<T>;
    /// The Hamilton product (Eq. 2.21; bilinear, so the generated product serves any norm).
    fn mul(self, o: Quaternion<T>) -> Quaternion<T> {
        Quaternion(k::quat_compose(&self.0, &o.0))
    }
}

impl<T: Real> From<UnitQuaternion<T>> for Quaternion<T> {
    fn from(q: UnitQuaternion<T>) -> Quaternion<T> {
        Quaternion(q.components())
    }
}

#[cfg(feature = "std")]
impl<T: Real> fmt::Display for Quaternion<T> {
    /// `s < x, y, z >`, as the book prints quaternions.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [s, x, y, z] = self.0.map(|v| crate::format::format_g(v.to_f64()));
        write!(f, "{s} < {x}, {y}, {z} >")
    }
}
