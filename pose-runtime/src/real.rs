//! The scalar trait the generated kernels are generic over.

use crate::lanes::Lanes;

/// A real scalar: `f32` or `f64`. The kernels use only these operations — a lane type's
/// arithmetic and literals ([`Lanes`]), comparisons and the functions below — so they need no
/// allocation and nothing beyond `core` (with the `libm` feature, no `std` either).
///
/// ```
/// use pose_runtime::{lanes::Lanes, Real};
/// assert_eq!(<f64 as Lanes>::lit(0.5), 0.5);
/// assert_eq!(Real::atan2(1.0f32, 1.0), core::f32::consts::FRAC_PI_4);
/// ```
pub trait Real: Lanes + PartialOrd {
    /// The value as an `f64` (for validation and display).
    fn to_f64(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Tangent.
    fn tan(self) -> Self;
    /// Inverse sine.
    fn asin(self) -> Self;
    /// Inverse cosine.
    fn acos(self) -> Self;
    /// Four-quadrant inverse tangent of `self / x`. For f64 this is pose's own, inlined and
    /// branch-free (within 3 ulp of the library's; the library's at zeros, infinities and
    /// NaN) — the kernels that extract angles spend most of their time here.
    fn atan2(self, x: Self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// −1, 0 or 1.
    fn sign(self) -> Self;
    /// The smaller.
    fn min(self, o: Self) -> Self;
    /// The larger.
    fn max(self, o: Self) -> Self;
}

macro_rules! real_impl {
    ($t:ty, $m:ident) => {
        impl Real for $t {
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline]
            fn sqrt(self) -> Self {
                $m::sqrt(self)
            }
            #[inline]
            fn sin(self) -> Self {
                $m::sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                $m::cos(self)
            }
            #[inline]
            fn tan(self) -> Self {
                $m::tan(self)
            }
            #[inline]
            fn asin(self) -> Self {
                $m::asin(self)
            }
            #[inline]
            fn acos(self) -> Self {
                $m::acos(self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                $m::atan2(self, x)
            }
            #[inline]
            fn abs(self) -> Self {
                $m::abs(self)
            }
            #[inline]
            fn sign(self) -> Self {
                if self > 0.0 {
                    1.0
                } else if self < 0.0 {
                    -1.0
                } else {
                    0.0
                }
            }
            #[inline]
            fn min(self, o: Self) -> Self {
                if o < self {
                    o
                } else {
                    self
                }
            }
            #[inline]
            fn max(self, o: Self) -> Self {
                if o > self {
                    o
                } else {
                    self
                }
            }
        }
    };
}

#[cfg(feature = "std")]
mod imp {
    use super::Real;
    mod f64m {
        pub fn sqrt(x: f64) -> f64 {
            x.sqrt()
        }
        pub fn sin(x: f64) -> f64 {
            x.sin()
        }
        pub fn cos(x: f64) -> f64 {
            x.cos()
        }
        pub fn tan(x: f64) -> f64 {
            x.tan()
        }
        pub fn asin(x: f64) -> f64 {
            x.asin()
        }
        pub fn acos(x: f64) -> f64 {
            x.acos()
        }
        pub fn atan2(y: f64, x: f64) -> f64 {
            crate::atan2::atan2(y, x, f64::atan2)
        }
        pub fn abs(x: f64) -> f64 {
            x.abs()
        }
    }
    mod f32m {
        pub fn sqrt(x: f32) -> f32 {
            x.sqrt()
        }
        pub fn sin(x: f32) -> f32 {
            x.sin()
        }
        pub fn cos(x: f32) -> f32 {
            x.cos()
        }
        pub fn tan(x: f32) -> f32 {
            x.tan()
        }
        pub fn asin(x: f32) -> f32 {
            x.asin()
        }
        pub fn acos(x: f32) -> f32 {
            x.acos()
        }
        pub fn atan2(y: f32, x: f32) -> f32 {
            y.atan2(x)
        }
        pub fn abs(x: f32) -> f32 {
            x.abs()
        }
    }
    real_impl!(f64, f64m);
    real_impl!(f32, f32m);
}

#[cfg(all(not(feature = "std"), feature = "libm"))]
mod imp {
    use super::Real;
    mod f64m {
        pub use libm::{acos, asin, cos, sin, sqrt, tan};
        pub fn atan2(y: f64, x: f64) -> f64 {
            crate::atan2::atan2(y, x, libm::atan2)
        }
        pub fn abs(x: f64) -> f64 {
            libm::fabs(x)
        }
    }
    mod f32m {
        pub use libm::{
            acosf as acos, asinf as asin, atan2f as atan2, cosf as cos, sinf as sin, sqrtf as sqrt,
            tanf as tan,
        };
        pub fn abs(x: f32) -> f32 {
            libm::fabsf(x)
        }
    }
    real_impl!(f64, f64m);
    real_impl!(f32, f32m);
}
