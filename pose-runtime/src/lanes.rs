//! Lane types: the arithmetic a SIMD vector shares with a scalar, so that the straight-line
//! kernels (`kernels::*_lanes`) run on four elements at once. [`F64x4`] and [`F32x4`] are
//! plain arrays whose operations are written lane by lane: the compiler turns them into
//! vector instructions for the target features of the function they are compiled in — two
//! SSE2 halves in ordinary code, one 256-bit AVX instruction in the batches' AVX path
//! (`batch::*_soa`). Each lane's `+ − × ÷` is IEEE (no fused multiply-add), so a kernel
//! without calls equals the scalar kernel's result bit for bit in every lane; sine and cosine
//! are pose's own (`sincos.rs`, within 1 ulp of the library's), so a kernel that calls them is
//! within a few ulp of the scalar one. (They replace `wide`'s vectors, which pick
//! their instructions when the crate is compiled and so stayed SSE2 inside an AVX function:
//! the same speed in ordinary code, and the AVX path 2.1× nalgebra for VQPose on points where
//! `wide` gave 1.3×.)

use core::ops::{Add, Div, Mul, Neg, Sub};

/// What a straight-line kernel needs of its scalar: `+ − × ÷`, negation, literals, sine and
/// cosine (every [`crate::Real`] is one; a SIMD vector is one too).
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
    /// Sine, in every lane: the library's for `f32` and `f64`, pose's own four at a time for
    /// [`F64x4`] and [`F32x4`] (`sincos.rs`: within 1 ulp of the library's).
    fn sin(self) -> Self;
    /// Cosine, in every lane, as [`Lanes::sin`].
    fn cos(self) -> Self;
}

macro_rules! lane_type {
    ($(#[$m:meta])* $name:ident, $t:ty, $sin_cos:ident) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[repr(C, align(16))]
        pub struct $name(pub [$t; 4]);

        impl $name {
            /// The lanes.
            #[inline(always)]
            pub fn new(v: [$t; 4]) -> $name {
                $name(v)
            }
            /// One value in every lane.
            #[inline(always)]
            pub fn splat(v: $t) -> $name {
                $name([v; 4])
            }
            /// The lanes as an array.
            #[inline(always)]
            pub fn to_array(self) -> [$t; 4] {
                self.0
            }
        }

        lane_op!($name, Add, add, +);
        lane_op!($name, Sub, sub, -);
        lane_op!($name, Mul, mul, *);
        lane_op!($name, Div, div, /);

        impl Neg for $name {
            type Output = $name;
            #[inline(always)]
            fn neg(self) -> $name {
                let a = self.0;
                $name([-a[0], -a[1], -a[2], -a[3]])
            }
        }

        impl Lanes for $name {
            #[inline(always)]
            fn lit(v: f64) -> $name {
                $name::splat(v as $t)
            }
            #[inline(always)]
            fn sin(self) -> $name {
                $name($sin_cos(self.0).0)
            }
            #[inline(always)]
            fn cos(self) -> $name {
                $name($sin_cos(self.0).1)
            }
        }
    };
}

/// The library's (sin, cos) of one f64: where the lanes are beyond pose's reduction.
fn library(x: f64) -> (f64, f64) {
    (<f64 as Lanes>::sin(x), <f64 as Lanes>::cos(x))
}

/// (sin, cos) of four f64 lanes (`sincos.rs`).
#[inline(always)]
fn sin_cos(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    crate::sincos::sin_cos4(x, library)
}

/// (sin, cos) of four f32 lanes: in f64 and rounded once.
#[inline(always)]
fn sin_cos_f32(x: [f32; 4]) -> ([f32; 4], [f32; 4]) {
    let (s, c) = sin_cos([x[0] as f64, x[1] as f64, x[2] as f64, x[3] as f64]);
    let f = |v: [f64; 4]| [v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32];
    (f(s), f(c))
}

/// One binary operation lane by lane.
macro_rules! lane_op {
    ($name:ident, $tr:ident, $f:ident, $op:tt) => {
        impl $tr for $name {
            type Output = $name;
            #[inline(always)]
            fn $f(self, o: $name) -> $name {
                let (a, b) = (self.0, o.0);
                $name([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}

lane_type!(
    /// Four f64 lanes: two SSE2 halves, or one AVX vector where the function is compiled for
    /// AVX.
    F64x4, f64, sin_cos
);
lane_type!(
    /// Four f32 lanes (one SSE vector).
    F32x4, f32, sin_cos_f32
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
    /// Four values into lanes (from four elements of an array of structures).
    fn pack(v: [Self; 4]) -> Self::X4;
    /// The lanes as four values.
    fn unpack(v: Self::X4) -> [Self; 4];
}

macro_rules! wide_impl {
    ($t:ty, $x:ident) => {
        impl Wide for $t {
            type X4 = $x;
            #[inline(always)]
            fn splat(v: $t) -> $x {
                $x::splat(v)
            }
            #[inline(always)]
            fn load4(s: &[$t]) -> $x {
                $x::new([s[0], s[1], s[2], s[3]])
            }
            #[inline(always)]
            fn store4(v: $x, s: &mut [$t]) {
                s[..4].copy_from_slice(&v.to_array());
            }
            #[inline(always)]
            fn pack(v: [$t; 4]) -> $x {
                $x::new(v)
            }
            #[inline(always)]
            fn unpack(v: $x) -> [$t; 4] {
                v.to_array()
            }
        }
    };
}

wide_impl!(f64, F64x4);
wide_impl!(f32, F32x4);
