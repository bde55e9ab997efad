//! Optional traits on every type: `approx`'s `AbsDiffEq`/`RelativeEq` (feature `approx`),
//! comparing the stored arrays entry by entry, and `serde` (feature `serde`), as the stored
//! array; deserializing checks what the constructors check (a rotation is orthonormal, a
//! quaternion unit, a line's moment orthogonal to its direction).
//!
//! ```
//! # #[cfg(feature = "approx")] {
//! use pose_runtime::types::SO3;
//! use pose_runtime::group::LieGroup;
//! let r = SO3::rz(0.3);
//! approx::assert_relative_eq!(r.compose(&r.inverse()), SO3::identity(), epsilon = 1e-15);
//! # }
//! ```

#[cfg(any(feature = "approx", feature = "serde"))]
use super::*;
#[cfg(any(feature = "approx", feature = "serde"))]
use crate::plucker::Plucker;

#[cfg(feature = "approx")]
macro_rules! approx_eq {
    ($($ty:ident),*) => {$(
        impl<T: Real + approx::AbsDiffEq<Epsilon = T>> approx::AbsDiffEq for $ty<T> {
            type Epsilon = T;
            fn default_epsilon() -> T {
                T::default_epsilon()
            }
            fn abs_diff_eq(&self, o: &Self, eps: T) -> bool {
                self.as_array().iter().zip(o.as_array()).all(|(a, b)| a.abs_diff_eq(b, eps))
            }
        }

        impl<T: Real + approx::RelativeEq<Epsilon = T>> approx::RelativeEq for $ty<T> {
            fn default_max_relative() -> T {
                T::default_max_relative()
            }
            fn relative_eq(&self, o: &Self, eps: T, rel: T) -> bool {
                self.as_array().iter().zip(o.as_array()).all(|(a, b)| a.relative_eq(b, eps, rel))
            }
        }
    )*};
}

#[cfg(feature = "approx")]
approx_eq!(
    SO2,
    SE2,
    SO3,
    SE3,
    UnitQuaternion,
    Quaternion,
    VQPose,
    UnitDualQuaternion,
    Plucker
);

#[cfg(feature = "serde")]
macro_rules! serde_as_array {
    ($($ty:ident, $n:literal, $check:expr;)*) => {$(
        impl<T: Real + serde::Serialize> serde::Serialize for $ty<T> {
            fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                self.as_array().serialize(s)
            }
        }

        impl<'de, T: Real + serde::Deserialize<'de>> serde::Deserialize<'de> for $ty<T> {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let a = <[T; $n]>::deserialize(d)?;
                let check: fn([T; $n]) -> Result<$ty<T>, crate::group::PoseError> = $check;
                check(a).map_err(serde::de::Error::custom)
            }
        }
    )*};
}

/// Accepts a quaternion only if it is unit within the orthonormality tolerance.
#[cfg(feature = "serde")]
fn unit<T: Real>(q: &[T]) -> Result<(), crate::group::PoseError> {
    if let Some(index) = q.iter().position(|v| !v.to_f64().is_finite()) {
        return Err(crate::group::PoseError::NonFinite { index });
    }
    let n: f64 = q.iter().map(|x| x.to_f64() * x.to_f64()).sum();
    if (n - 1.0).abs() > crate::group::ORTHONORMAL_TOLERANCE {
        return Err(crate::group::PoseError::NotOrthonormal {
            error: (n - 1.0).abs(),
            tolerance: crate::group::ORTHONORMAL_TOLERANCE,
        });
    }
    Ok(())
}

#[cfg(feature = "serde")]
serde_as_array! {
    SO2, 2, |a| { unit(&a)?; Ok(SO2::from_array_unchecked(a)) };
    SE2, 4, |a| { unit(&a[..2])?; Ok(SE2::from_array_unchecked(a)) };
    SO3, 9, SO3::from_matrix;
    SE3, 12, |a| {
        SO3::from_matrix([a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8]])?;
        if let Some(index) = a[9..].iter().position(|v| !v.to_f64().is_finite()) {
            return Err(crate::group::PoseError::NonFinite { index: 9 + index });
        }
        Ok(SE3::from_array_unchecked(a))
    };
    UnitQuaternion, 4, |a| { unit(&a)?; Ok(UnitQuaternion::new_unchecked(a)) };
    Quaternion, 4, |a| Ok(Quaternion::new(a[0], a[1], a[2], a[3]));
    VQPose, 7, |a| { unit(&a[3..])?; Ok(VQPose::from_array_unchecked(a)) };
    UnitDualQuaternion, 8, |a| { unit(&a[..4])?; UnitDualQuaternion::normalize(a) };
    Plucker, 6, |a| Plucker::new([a[0], a[1], a[2]], [a[3], a[4], a[5]]);
}
