//! The scalar trait the generated kernels are generic over.

use crate::lanes::Lanes;

/// A real scalar: `f32` or `f64`. The kernels use only these operations — a lane type's
/// arithmetic, literals and functions ([`Lanes`]), comparisons and the functions below — so they need no
/// allocation and nothing beyond `core` (with the `libm` feature, no `std` either).
///
/// ```
/// use pose_runtime::{lanes::Lanes, Real};
/// assert_eq!(<f64 as Lanes>::lit(0.5), 0.5);
/// assert_eq!(Real::asin(1.0f32), core::f32::consts::FRAC_PI_2);
/// ```
pub trait Real: Lanes + PartialOrd {
    /// Whether the type is plain IEEE bits with no padding (f32, f64: true), so that a batch
    /// may write its results with non-temporal stores (`batch::STREAM_MIN_BYTES`).
    const PLAIN: bool = false;
    /// The value as an `f64` (for validation and display).
    fn to_f64(self) -> f64;
    /// Tangent.
    fn tan(self) -> Self;
    /// Inverse sine.
    fn asin(self) -> Self;
    /// Inverse cosine.
    fn acos(self) -> Self;
    /// −1, 0 or 1.
    fn sign(self) -> Self;
    /// The smaller.
    fn min(self, o: Self) -> Self;
    /// The larger.
    fn max(self, o: Self) -> Self;
}

macro_rules! real_impl {
    ($t:ty, $m:ident) => {
        impl Lanes for $t {
            type Mask = bool;
            #[inline]
            fn lit(v: f64) -> $t {
                v as $t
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
            fn abs(self) -> Self {
                $m::abs(self)
            }
            #[inline]
            fn sqrt(self) -> Self {
                $m::sqrt(self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                $m::atan2(self, x)
            }
            #[inline]
            fn cos_sqrt(self) -> Self {
                $m::cos_sinc_sqrt(self).0
            }
            #[inline]
            fn sinc_sqrt(self) -> Self {
                $m::cos_sinc_sqrt(self).1
            }
            #[inline]
            fn atan1p_sqrt(self, y: Self) -> Self {
                $m::atan1p_sqrt(self, y)
            }
            crate::lanes::scalar_masks!();
        }

        impl Real for $t {
            const PLAIN: bool = true;
            #[inline]
            fn to_f64(self) -> f64 {
                self as f64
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

/// `(cos √x, sin √x/√x)` for f32 from the library's functions, with sin √x/√x's series
/// 1 − x/6 + x²/120 below |x| = 1e-3 (where its next term is below f32's rounding).
#[cfg(any(feature = "std", feature = "libm"))]
#[inline]
fn cos_sinc_sqrt_f32(
    x: f32,
    sqrt: fn(f32) -> f32,
    sin_cos: fn(f32) -> (f32, f32),
    cosh_sinh: fn(f32) -> (f32, f32),
) -> (f32, f32) {
    if x >= 0.0 {
        let r = sqrt(x);
        let (s, c) = sin_cos(r);
        let sinc = if x < 1e-3 {
            1.0 - x / 6.0 + x * x / 120.0
        } else {
            s / r
        };
        (c, sinc)
    } else {
        let r = sqrt(-x);
        let (c, s) = cosh_sinh(r);
        let sinc = if x > -1e-3 {
            1.0 - x / 6.0 + x * x / 120.0
        } else {
            s / r
        };
        (c, sinc)
    }
}

/// atan(√x/(1 + y))/√x for f64 from a library's square root, atan2 and atanh, outside the
/// domain of pose's polynomial (`atan1p.rs`).
#[cfg(any(feature = "std", feature = "libm"))]
#[inline]
fn atan1p_sqrt_library(
    x: f64,
    y: f64,
    sqrt: fn(f64) -> f64,
    atan2: fn(f64, f64) -> f64,
    atanh: fn(f64) -> f64,
) -> f64 {
    let d = 1.0 + y;
    if x > 0.0 {
        atan2(sqrt(x), d) / sqrt(x)
    } else if x < 0.0 {
        atanh(sqrt(-x) / d) / sqrt(-x)
    } else if x == 0.0 {
        1.0 / d
    } else {
        x
    }
}

#[cfg(feature = "std")]
mod imp {
    use super::{Lanes, Real};
    mod f64m {
        #[inline]
        pub fn sqrt(x: f64) -> f64 {
            x.sqrt()
        }
        fn trig(x: f64) -> (f64, f64) {
            (x.sin(), x.cos())
        }
        #[inline]
        pub fn sin(x: f64) -> f64 {
            x.sin()
        }
        #[inline]
        pub fn cos(x: f64) -> f64 {
            x.cos()
        }
        #[inline]
        pub fn tan(x: f64) -> f64 {
            x.tan()
        }
        #[inline]
        pub fn asin(x: f64) -> f64 {
            x.asin()
        }
        #[inline]
        pub fn acos(x: f64) -> f64 {
            x.acos()
        }
        #[inline]
        pub fn atan2(y: f64, x: f64) -> f64 {
            crate::atan2::atan2(y, x, f64::atan2)
        }
        fn hyperbolic(x: f64) -> (f64, f64) {
            let r = (-x).sqrt();
            (r.cosh(), r.sinh() / r)
        }
        #[inline(always)]
        pub fn cos_sinc_sqrt(x: f64) -> (f64, f64) {
            crate::stumpff::cos_sinc_sqrt(x, trig, hyperbolic)
        }
        fn atan1p_library(x: f64, y: f64) -> f64 {
            super::super::atan1p_sqrt_library(x, y, f64::sqrt, f64::atan2, f64::atanh)
        }
        #[inline(always)]
        pub fn atan1p_sqrt(x: f64, y: f64) -> f64 {
            crate::atan1p::atan1p_sqrt(x, y, atan1p_library)
        }
        #[inline]
        pub fn abs(x: f64) -> f64 {
            x.abs()
        }
    }
    mod f32m {
        #[inline]
        pub fn sqrt(x: f32) -> f32 {
            x.sqrt()
        }
        #[inline]
        pub fn sin(x: f32) -> f32 {
            x.sin()
        }
        #[inline]
        pub fn cos(x: f32) -> f32 {
            x.cos()
        }
        #[inline]
        pub fn tan(x: f32) -> f32 {
            x.tan()
        }
        #[inline]
        pub fn asin(x: f32) -> f32 {
            x.asin()
        }
        #[inline]
        pub fn acos(x: f32) -> f32 {
            x.acos()
        }
        #[inline]
        pub fn atan2(y: f32, x: f32) -> f32 {
            y.atan2(x)
        }
        #[inline]
        pub fn cos_sinc_sqrt(x: f32) -> (f32, f32) {
            super::super::cos_sinc_sqrt_f32(x, f32::sqrt, f32::sin_cos, |r| (r.cosh(), r.sinh()))
        }
        /// In f64 (pose's, within 2 ulp of f64) and rounded once: within 1 ulp
        /// (`tests/atan1p.rs`), where f32's library composition reached 4.
        #[inline]
        pub fn atan1p_sqrt(x: f32, y: f32) -> f32 {
            super::f64m::atan1p_sqrt(x as f64, y as f64) as f32
        }
        #[inline]
        pub fn abs(x: f32) -> f32 {
            x.abs()
        }
    }
    real_impl!(f64, f64m);
    real_impl!(f32, f32m);
}

#[cfg(all(not(feature = "std"), feature = "libm"))]
mod imp {
    use super::{Lanes, Real};
    mod f64m {
        pub use libm::{acos, asin, cos, sin, sqrt, tan};
        fn trig(x: f64) -> (f64, f64) {
            (libm::sin(x), libm::cos(x))
        }
        fn hyperbolic(x: f64) -> (f64, f64) {
            let r = libm::sqrt(-x);
            (libm::cosh(r), libm::sinh(r) / r)
        }
        #[inline(always)]
        pub fn cos_sinc_sqrt(x: f64) -> (f64, f64) {
            crate::stumpff::cos_sinc_sqrt(x, trig, hyperbolic)
        }
        #[inline]
        pub fn atan2(y: f64, x: f64) -> f64 {
            crate::atan2::atan2(y, x, libm::atan2)
        }
        fn atan1p_library(x: f64, y: f64) -> f64 {
            super::super::atan1p_sqrt_library(x, y, libm::sqrt, libm::atan2, libm::atanh)
        }
        #[inline(always)]
        pub fn atan1p_sqrt(x: f64, y: f64) -> f64 {
            crate::atan1p::atan1p_sqrt(x, y, atan1p_library)
        }
        #[inline]
        pub fn abs(x: f64) -> f64 {
            libm::fabs(x)
        }
    }
    mod f32m {
        pub use libm::{
            acosf as acos, asinf as asin, atan2f as atan2, cosf as cos, sinf as sin, sqrtf as sqrt,
            tanf as tan,
        };
        #[inline]
        pub fn abs(x: f32) -> f32 {
            libm::fabsf(x)
        }
        /// In f64 (pose's, within 2 ulp of f64) and rounded once: within 1 ulp
        /// (`tests/atan1p.rs`), where f32's library composition reached 4.
        #[inline]
        pub fn atan1p_sqrt(x: f32, y: f32) -> f32 {
            super::f64m::atan1p_sqrt(x as f64, y as f64) as f32
        }
        #[inline]
        pub fn cos_sinc_sqrt(x: f32) -> (f32, f32) {
            super::super::cos_sinc_sqrt_f32(
                x,
                libm::sqrtf,
                |r| (libm::sinf(r), libm::cosf(r)),
                |r| (libm::coshf(r), libm::sinhf(r)),
            )
        }
    }
    real_impl!(f64, f64m);
    real_impl!(f32, f32m);
}
