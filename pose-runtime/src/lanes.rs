//! Lane types: the arithmetic a SIMD vector shares with a scalar, so that the straight-line
//! kernels (`kernels::*_lanes`) run on four elements at once — `wide`'s vectors, whose
//! operations are IEEE per lane (no fused multiply-add), so every lane equals the scalar
//! kernel's result bit for bit.

use core::ops::{Add, Div, Mul, Neg, Sub};

/// What a straight-line kernel needs of its scalar: `+ − × ÷`, negation and literals (every
/// [`crate::Real`] is one; a SIMD vector is one too).
///
/// ```
/// use pose_runtime::lanes::{F64x4, Lanes};
/// use pose_runtime::kernels::{quat_act, quat_act_lanes};
/// let q = [0.9f64.cos(), 0.0, 0.0, 0.9f64.sin()];
/// let ql = q.map(F64x4::splat);
/// let p = [F64x4::new([1.0, 2.0, 3.0, 4.0]), F64x4::splat(0.5), F64x4::splat(-1.0)];
/// let r = quat_act_lanes(&ql, &p);
/// assert_eq!(r[0].to_array()[2], quat_act(&q, &[3.0, 0.5, -1.0])[0]);
/// ```
pub trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A literal (rounded to this type), in every lane.
    fn lit(v: f64) -> Self;
}

impl Lanes for f64 {
    #[inline]
    fn lit(v: f64) -> f64 {
        v
    }
}

impl Lanes for f32 {
    #[inline]
    fn lit(v: f64) -> f32 {
        v as f32
    }
}

macro_rules! lane_type {
    ($(#[$m:meta])* $name:ident, $wide:ty, $t:ty, $n:literal) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $name(pub $wide);

        impl $name {
            /// The lanes.
            #[inline]
            pub fn new(v: [$t; $n]) -> $name {
                $name(<$wide>::new(v))
            }
            /// One value in every lane.
            #[inline]
            pub fn splat(v: $t) -> $name {
                $name(<$wide>::splat(v))
            }
            /// The lanes as an array.
            #[inline]
            pub fn to_array(self) -> [$t; $n] {
                self.0.to_array()
            }
        }

        impl Add for $name {
            type Output = $name;
            #[inline]
            fn add(self, o: $name) -> $name {
                $name(self.0 + o.0)
            }
        }
        impl Sub for $name {
            type Output = $name;
            #[inline]
            fn sub(self, o: $name) -> $name {
                $name(self.0 - o.0)
            }
        }
        impl Mul for $name {
            type Output = $name;
            #[inline]
            fn mul(self, o: $name) -> $name {
                $name(self.0 * o.0)
            }
        }
        impl Div for $name {
            type Output = $name;
            #[inline]
            fn div(self, o: $name) -> $name {
                $name(self.0 / o.0)
            }
        }
        impl Neg for $name {
            type Output = $name;
            #[inline]
            fn neg(self) -> $name {
                $name(-self.0)
            }
        }
        impl Lanes for $name {
            #[inline]
            fn lit(v: f64) -> $name {
                $name::splat(v as $t)
            }
        }
    };
}

lane_type!(
    /// Four f64 lanes (`wide::f64x4`: AVX where the target has it, else two SSE2 halves).
    F64x4, wide::f64x4, f64, 4
);
lane_type!(
    /// Four f32 lanes (`wide::f32x4`).
    F32x4, wide::f32x4, f32, 4
);

/// A scalar with a four-lane vector type: how a structure-of-arrays batch loads four
/// consecutive values into lanes and stores them back.
pub trait Wide: crate::Real + Send + Sync {
    /// The vector of four.
    type X4: Lanes + Send + Sync;
    /// Every lane `v`.
    fn splat(v: Self) -> Self::X4;
    /// Four consecutive values (a structure-of-arrays field).
    fn load4(s: &[Self]) -> Self::X4;
    /// Stores the lanes to four consecutive values.
    fn store4(v: Self::X4, s: &mut [Self]);
}

macro_rules! wide_impl {
    ($t:ty, $x:ident) => {
        impl Wide for $t {
            type X4 = $x;
            #[inline]
            fn splat(v: $t) -> $x {
                $x::splat(v)
            }
            #[inline]
            fn load4(s: &[$t]) -> $x {
                $x::new([s[0], s[1], s[2], s[3]])
            }
            #[inline]
            fn store4(v: $x, s: &mut [$t]) {
                s[..4].copy_from_slice(&v.to_array());
            }
        }
    };
}

wide_impl!(f64, F64x4);
wide_impl!(f32, F32x4);
