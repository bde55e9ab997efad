//! Which instructions a batch's loop is compiled for: each loop that gains from wider
//! vectors is compiled more than once — as ordinary code (SSE2 on x86_64), in a copy for AVX
//! (the lane loops: `kernels::*_lanes` on [`crate::lanes::F64x4`], one 256-bit vector), and
//! for some batches in a copy for AVX-512 — and the copy this processor can run is chosen at
//! the call (`std`'s feature detection; without `std`, the ordinary code). Every copy gives
//! the same bits: the kernels' `+ − × ÷ √` are IEEE in each element, in the same order, with
//! no fused multiply-add. [`set_avx`] and [`set_avx512`] forbid the wider copies, to compare
//! them.

/// Runs `$body` (a batch's loop over lanes, its parameters `$p`) in a copy compiled for AVX
/// when the processor has it and `$also` holds, else as ordinary code (SSE2 halves): the
/// lane kernel, always inlined, is compiled with the features of the function it is in.
macro_rules! avx_or_portable {
    (if $also:expr; ($($p:ident: $t:ty),*) $body:block) => {{
        /// The loop compiled for AVX (the lane kernel inlined into it).
        ///
        /// # Safety
        /// The processor must have AVX.
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        #[target_feature(enable = "avx")]
        unsafe fn with_avx<T: Wide>($($p: $t),*) $body
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        let on = avx() && $also;
        #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
        let on = {
            let _ = $also;
            false
        };
        if on {
            // SAFETY: `avx()` detected AVX on this processor.
            #[cfg(all(feature = "std", target_arch = "x86_64"))]
            unsafe {
                with_avx($($p),*)
            };
        } else $body
    }};
    (($($p:ident: $t:ty),*) $body:block) => {
        avx_or_portable!(if true; ($($p: $t),*) $body)
    };
}

/// Runs `$one` — a loop of a branch-free kernel over the elements one at a time (the scalar
/// kernel, or a lane kernel at the scalar type, whose select is the scalar's `if`) — in a
/// copy compiled for AVX-512 when the processor has it, [`set_avx512`] allows and `$also`
/// holds, and `$other` otherwise. In that copy LLVM's loop vectorizer runs the loop eight f64 elements
/// at a time (sixteen f32), gathering arrays of structures with its own two-source permutes:
/// the lane loops' explicit transposition into four lanes cost more than it saved, there.
macro_rules! avx512_or {
    (<$g:ident: $bound:path> ($($p:ident: $t:ty),*) $one:block else $other:block) => {
        avx512_or!(if true; <$g: $bound> ($($p: $t),*) $one else $other)
    };
    (if $also:expr; <$g:ident: $bound:path> ($($p:ident: $t:ty),*) $one:block else $other:block) => {{
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        {
            /// The element loop compiled for AVX-512.
            ///
            /// # Safety
            /// The processor must have AVX-512F.
            #[target_feature(enable = "avx512f")]
            unsafe fn with_avx512<$g: $bound>($($p: $t),*) $one
            if $crate::batch::paths::avx512() && $also {
                // SAFETY: `avx512()` detected AVX-512F on this processor.
                unsafe { with_avx512($($p),*) }
            } else $other
        }
        #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
        {
            let _ = $also;
            $other
        }
    }};
}

use core::sync::atomic::{AtomicBool, Ordering};

/// Whether the batches may take their AVX and AVX-512 copies (true unless [`set_avx`] said
/// otherwise).
static AVX: AtomicBool = AtomicBool::new(true);

/// Whether the batches may take their AVX-512 copies (true unless [`set_avx512`] said
/// otherwise).
static AVX512: AtomicBool = AtomicBool::new(true);

/// Allows (the default) or forbids the wider copies of the batches' loops — AVX and AVX-512
/// both — for comparing them with the ordinary code: all give the same bits. Returns whether
/// the AVX copies are taken on this machine now (AVX present, allowed, and the `std` feature
/// to detect it).
///
/// ```
/// use pose_runtime::batch;
/// let t = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0];
/// let x = vec![1.0; 9];
/// let run = || {
///     let (mut ox, mut oy, mut oz) = (vec![0.0; 9], vec![0.0; 9], vec![0.0; 9]);
///     batch::se3_act_soa(&t, [&x, &x, &x], [&mut ox, &mut oy, &mut oz]).unwrap();
///     (ox, oy, oz)
/// };
/// batch::set_avx(false);
/// let portable = run();
/// batch::set_avx(true);
/// assert_eq!(run(), portable);
/// ```
pub fn set_avx(allow: bool) -> bool {
    AVX.store(allow, Ordering::Relaxed);
    avx()
}

/// Allows (the default) or forbids the AVX-512 copies of the batches' loops (the actions on
/// points, the SE3, SO3, quaternion and VQPose actions, R ↔ q and the quaternion and
/// VQPose inverses over structure of arrays, [`super::quat_from_matrix`] over arrays of structures, the streamed
/// outputs' 64-byte stores), leaving the AVX ones as [`set_avx`] says, for comparing the
/// two: both give the same bits. Returns whether the AVX-512 copies are taken on this
/// machine now (AVX-512F present, allowed here and by [`set_avx`], and `std`).
///
/// ```
/// use pose_runtime::batch;
/// let v = [0.8f64.cos(), 0.0, 0.8f64.sin(), 0.0, 1.0, 2.0, 3.0];
/// let p: Vec<[f64; 3]> = (0..20).map(|i| [i as f64, 1.0, -2.0]).collect();
/// let run = || {
///     let mut out = vec![[0.0; 3]; 20];
///     batch::vq_act(&v, &p, &mut out).unwrap();
///     out
/// };
/// batch::set_avx512(false);
/// let avx = run();
/// batch::set_avx512(true);
/// assert_eq!(run(), avx);
/// ```
pub fn set_avx512(allow: bool) -> bool {
    AVX512.store(allow, Ordering::Relaxed);
    avx512()
}

/// Whether this call of a batch takes its AVX copy.
#[inline]
pub(super) fn avx() -> bool {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    {
        AVX.load(Ordering::Relaxed) && std::is_x86_feature_detected!("avx")
    }
    #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
    {
        false
    }
}

/// Whether this call of a batch takes its AVX-512 copy.
#[inline]
pub(super) fn avx512() -> bool {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    {
        AVX.load(Ordering::Relaxed)
            && AVX512.load(Ordering::Relaxed)
            && std::is_x86_feature_detected!("avx512f")
    }
    #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
    {
        false
    }
}
