//! Lane types: the arithmetic a SIMD vector shares with a scalar, so that the straight-line
//! kernels (`kernels::*_lanes`) run on four elements at once. [`F64x4`] and [`F32x4`] are
//! plain arrays whose operations are written lane by lane: the compiler turns them into
//! vector instructions for the target features of the function they are compiled in — two
//! SSE2 halves in ordinary code, one 256-bit AVX instruction in the batches' AVX path
//! (`batch::*_soa`). Each lane's `+ − × ÷` is IEEE (no fused multiply-add), so a kernel
//! without calls equals the scalar kernel's result bit for bit in every lane, and so does one
//! that calls `cos_sqrt`, `sinc_sqrt` or `atan1p_sqrt` (the scalar's polynomials in every
//! lane, the scalar function itself where a lane leaves their domain); sine and cosine are
//! pose's own (`sincos.rs`, within 1 ulp of the library's), so a kernel that calls them is
//! within a few ulp of the scalar one. (They replace `wide`'s vectors, which pick
//! their instructions when the crate is compiled and so stayed SSE2 inside an AVX function:
//! the same speed in ordinary code, and the AVX path 2.1× nalgebra for VQPose on points where
//! `wide` gave 1.3×.)

use core::ops::{Add, Div, Mul, Neg, Sub};

/// What a straight-line kernel needs of its scalar: `+ − × ÷`, negation, literals, the
/// functions below, and comparisons giving a per-lane [`Lanes::Mask`] that
/// [`Lanes::select`] takes — a kernel's `select(c, a, b)` without a branch (every
/// [`crate::Real`] is one, with `bool` masks; a SIMD vector is one too, with a mask of bits a
/// lane).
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
    /// Each lane's truth value, as a comparison gives it (`bool` for a scalar).
    type Mask: Copy;
    /// A literal (rounded to this type), in every lane.
    fn lit(v: f64) -> Self;
    /// Sine, in every lane: the library's for `f32` and `f64`, pose's own four at a time for
    /// [`F64x4`] and [`F32x4`] (`sincos.rs`: within 1 ulp of the library's).
    fn sin(self) -> Self;
    /// Cosine, in every lane, as [`Lanes::sin`].
    fn cos(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Square root (IEEE, correctly rounded, in every lane).
    fn sqrt(self) -> Self;
    /// Four-quadrant inverse tangent of `self / x`. For f64 this is pose's own, inlined and
    /// branch-free (within 3 ulp of the library's; the library's at zeros, infinities and
    /// NaN: `atan2.rs`) — the kernels that extract angles spend most of their time here; in
    /// each lane of [`F64x4`] the same operations, so the same bits.
    fn atan2(self, x: Self) -> Self;
    /// cos √x (cosh √−x for x < 0): an entire function of x, so the exponentials need no
    /// branch at θ = 0. For f64, pose's own: polynomials below x = 5.6 (`stumpff.rs`; the
    /// same operations in each lane of [`F64x4`], so the same bits).
    fn cos_sqrt(self) -> Self;
    /// sin √x / √x (sinh √−x / √−x for x < 0, 1 at 0), entire like [`Lanes::cos_sqrt`].
    fn sinc_sqrt(self) -> Self;
    /// atan(√x/(1 + y))/√x of x = `self` (atanh(√−x/(1 + y))/√−x for x < 0, 1/(1 + y) at 0):
    /// a unit quaternion's logarithm is 4·atan1p_sqrt(|v|², s)·v for s ≥ 0. For f64, pose's
    /// own: a polynomial and one compensated division for 0 ≤ y ≤ 1 (`atan1p.rs`; in each
    /// lane of [`F64x4`] too).
    fn atan1p_sqrt(self, y: Self) -> Self;
    /// `self < o`, lane by lane.
    fn lt_mask(self, o: Self) -> Self::Mask;
    /// `self <= o`, lane by lane.
    fn le_mask(self, o: Self) -> Self::Mask;
    /// `self > o`, lane by lane.
    fn gt_mask(self, o: Self) -> Self::Mask;
    /// `self >= o`, lane by lane.
    fn ge_mask(self, o: Self) -> Self::Mask;
    /// `self == o`, lane by lane.
    fn eq_mask(self, o: Self) -> Self::Mask;
    /// `self != o`, lane by lane.
    fn ne_mask(self, o: Self) -> Self::Mask;
    /// `a` in the lanes where `m` holds, `b` elsewhere.
    ///
    /// ```
    /// use pose_runtime::lanes::{F64x4, Lanes};
    /// let x = F64x4::new([-1.0, 0.0, -0.0, 2.0]);
    /// let s = F64x4::select(x.lt_mask(F64x4::lit(0.0)), F64x4::lit(-4.0), F64x4::lit(4.0));
    /// assert_eq!(s.to_array(), [-4.0, 4.0, 4.0, 4.0]);
    /// ```
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
}

/// The comparisons and select of a scalar (`Mask = bool`), for `impl Lanes`.
macro_rules! scalar_masks {
    () => {
        #[inline]
        fn lt_mask(self, o: Self) -> bool {
            self < o
        }
        #[inline]
        fn le_mask(self, o: Self) -> bool {
            self <= o
        }
        #[inline]
        fn gt_mask(self, o: Self) -> bool {
            self > o
        }
        #[inline]
        fn ge_mask(self, o: Self) -> bool {
            self >= o
        }
        #[inline]
        fn eq_mask(self, o: Self) -> bool {
            self == o
        }
        #[inline]
        fn ne_mask(self, o: Self) -> bool {
            self != o
        }
        #[inline]
        fn select(m: bool, a: Self, b: Self) -> Self {
            if m {
                a
            } else {
                b
            }
        }
    };
}
pub(crate) use scalar_masks;

/// One comparison lane by lane, to a mask of all ones or all zeros a lane.
macro_rules! lane_cmp {
    ($f:ident, $op:tt, $u:ty) => {
        #[inline(always)]
        fn $f(self, o: Self) -> [$u; 4] {
            let (a, b) = (self.0, o.0);
            core::array::from_fn(|i| if a[i] $op b[i] { <$u>::MAX } else { 0 })
        }
    };
}

macro_rules! lane_type {
    (
        $(#[$m:meta])* $name:ident, $t:ty, $u:ty,
        $sin_cos:ident, $cos_sinc_sqrt:ident, $atan1p:ident, $atan2:ident
    ) => {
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
            type Mask = [$u; 4];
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
            #[inline(always)]
            fn abs(self) -> $name {
                let a = self.0;
                // The sign bit cleared (the library's abs, without its call where it has one).
                let m = <$u>::MAX >> 1;
                $name(core::array::from_fn(|i| <$t>::from_bits(a[i].to_bits() & m)))
            }
            #[inline(always)]
            fn sqrt(self) -> $name {
                let a = self.0;
                $name(core::array::from_fn(|i| <$t as Lanes>::sqrt(a[i])))
            }
            #[inline(always)]
            fn atan2(self, x: $name) -> $name {
                $name($atan2(self.0, x.0))
            }
            #[inline(always)]
            fn cos_sqrt(self) -> $name {
                $name($cos_sinc_sqrt(self.0).0)
            }
            #[inline(always)]
            fn sinc_sqrt(self) -> $name {
                $name($cos_sinc_sqrt(self.0).1)
            }
            #[inline(always)]
            fn atan1p_sqrt(self, y: $name) -> $name {
                $name($atan1p(self.0, y.0))
            }
            lane_cmp!(lt_mask, <, $u);
            lane_cmp!(le_mask, <=, $u);
            lane_cmp!(gt_mask, >, $u);
            lane_cmp!(ge_mask, >=, $u);
            lane_cmp!(eq_mask, ==, $u);
            lane_cmp!(ne_mask, !=, $u);
            #[inline(always)]
            fn select(m: [$u; 4], a: $name, b: $name) -> $name {
                let (a, b) = (a.0, b.0);
                $name(core::array::from_fn(|i| {
                    <$t>::from_bits((a[i].to_bits() & m[i]) | (b[i].to_bits() & !m[i]))
                }))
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

/// The scalar f64 (cos √x, sin √x/√x): where a lane is beyond the polynomials.
fn cos_sinc_sqrt_f64(x: f64) -> (f64, f64) {
    (<f64 as Lanes>::cos_sqrt(x), <f64 as Lanes>::sinc_sqrt(x))
}

/// (cos √x, sin √x/√x) of four f64 lanes (`stumpff.rs`), each lane's bits the scalar's.
#[inline(always)]
fn cos_sinc_sqrt(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    crate::stumpff::cos_sinc_sqrt4(x, cos_sinc_sqrt_f64)
}

/// The scalar f64 atan1p_sqrt: where a lane is outside the polynomial's domain.
fn atan1p_sqrt_f64(x: f64, y: f64) -> f64 {
    <f64 as Lanes>::atan1p_sqrt(x, y)
}

/// atan1p_sqrt of four f64 lanes (`atan1p.rs`), each lane's bits the scalar's.
#[inline(always)]
fn atan1p_sqrt(x: [f64; 4], y: [f64; 4]) -> [f64; 4] {
    crate::atan1p::atan1p_sqrt4(x, y, atan1p_sqrt_f64)
}

/// The scalar f64 atan2: where a lane is a zero, an infinity or NaN.
fn atan2_f64(y: f64, x: f64) -> f64 {
    <f64 as Lanes>::atan2(y, x)
}

/// atan2 of four f64 lanes (`atan2.rs`), each lane's bits the scalar's.
#[inline(always)]
fn atan2(y: [f64; 4], x: [f64; 4]) -> [f64; 4] {
    crate::atan2::atan2_4(y, x, atan2_f64)
}

/// atan2 of four f32 lanes, each the scalar f32's.
#[inline(always)]
fn atan2_f32(y: [f32; 4], x: [f32; 4]) -> [f32; 4] {
    core::array::from_fn(|i| <f32 as Lanes>::atan2(y[i], x[i]))
}

/// (cos √x, sin √x/√x) of four f32 lanes, each the scalar f32's.
#[inline(always)]
fn cos_sinc_sqrt_f32(x: [f32; 4]) -> ([f32; 4], [f32; 4]) {
    (
        x.map(<f32 as Lanes>::cos_sqrt),
        x.map(<f32 as Lanes>::sinc_sqrt),
    )
}

/// atan1p_sqrt of four f32 lanes, each the scalar f32's.
#[inline(always)]
fn atan1p_sqrt_f32(x: [f32; 4], y: [f32; 4]) -> [f32; 4] {
    core::array::from_fn(|i| <f32 as Lanes>::atan1p_sqrt(x[i], y[i]))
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
    F64x4, f64, u64, sin_cos, cos_sinc_sqrt, atan1p_sqrt, atan2
);
lane_type!(
    /// Four f32 lanes (one SSE vector).
    F32x4, f32, u32, sin_cos_f32, cos_sinc_sqrt_f32, atan1p_sqrt_f32, atan2_f32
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
    /// The values as f64, where `Self` is f64 (the loops that handle f64 fields by whole
    /// 64-byte lines, `batch/realign.rs`); `None` otherwise.
    ///
    /// ```
    /// use pose_runtime::lanes::Wide;
    /// assert_eq!(f64::as_f64(&[1.0, 2.0]), Some(&[1.0, 2.0][..]));
    /// assert_eq!(f32::as_f64(&[1.0, 2.0]), None);
    /// ```
    fn as_f64(s: &[Self]) -> Option<&[f64]> {
        let _ = s;
        None
    }
    /// [`Wide::as_f64`] of a mutable slice.
    fn as_f64_mut(s: &mut [Self]) -> Option<&mut [f64]> {
        let _ = s;
        None
    }
}

macro_rules! wide_impl {
    ($t:ty, $x:ident { $($f64:item)* }) => {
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
            $($f64)*
        }
    };
}

wide_impl!(f64, F64x4 {
    #[inline(always)]
    fn as_f64(s: &[f64]) -> Option<&[f64]> {
        Some(s)
    }
    #[inline(always)]
    fn as_f64_mut(s: &mut [f64]) -> Option<&mut [f64]> {
        Some(s)
    }
});
wide_impl!(f32, F32x4 {});
