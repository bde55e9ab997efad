//! Batches: one generated kernel over many elements — a point cloud by one pose, a trajectory
//! of compositions, conversions of many rotations — as array-of-structures slices
//! (`&[[f64; 3]]`: a 3×N column-major buffer is one through the standard `as_chunks`, a
//! slice of nalgebra `Point3`s one through [`points`]) and structure-of-arrays (one slice a
//! field: the actions' `x`, `y`, `z`, and the compositions, inverses and conversions that
//! have lane forms, [`se3_compose_soa`], [`quat_exp_soa`], [`quat_log_soa`] …), which
//! run four elements at a time through the kernels' lane forms (`kernels::*_lanes` over
//! [`crate::lanes::F64x4`]: straight-line code, IEEE per lane, so equal bit for bit), on
//! 256-bit AVX vectors where the processor has them ([`set_avx`]). Where it has AVX-512, the
//! actions on points and a few structure-of-arrays batches run eight elements at a time in a
//! copy of their loop compiled for it, the compiler vectorizing the kernel ([`set_avx512`];
//! `paths.rs`), R → q over arrays of structures eight at a time through a transposition in
//! registers ([`quat_from_matrix`]; `transpose.rs`), and the streamed batches (outputs of
//! [`STREAM_MIN_BYTES`] and more) write whole 64-byte lines, each by one store.
//!
//! Every function checks that its output has the input's length (a [`LengthMismatch`]
//! otherwise) and is the scalar kernel applied element by element, so results equal the
//! scalar kernels bit for bit — except the conversions from angles ([`so3_from_rpy_zyx`],
//! [`so3_from_rpy_xyz`], [`so3_from_rpy_yxz`], [`so3_from_eul`]),
//! which run four elements at a time through the lane kernel on pose's own sine and cosine
//! (`Lanes::sin`, within 1 ulp of the library's; the rotation within 2 ulp of 1 of the
//! scalar kernel's, both within 1 of the exact one): 2× nalgebra's per-element loop, which
//! calls the library's `sincos` three times. The exponential and logarithm ([`quat_exp`],
//! [`quat_log`]) and R → angles ([`so3_to_rpy_zyx`], [`so3_to_rpy_xyz`], [`so3_to_rpy_yxz`],
//! [`so3_to_eul`]) run on lanes too, each lane the scalar kernel's own polynomials (and its
//! branch as a select) and so its bits (3–3.6× nalgebra). With the `rayon` feature, batches
//! of at least [`PARALLEL_MIN`] elements are split over the cores in chunks of [`CHUNK`].
//! The structure-of-arrays batches are in `soa.rs`, the writing past the caches in
//! `stream.rs`.
//!
//! ```
//! use pose_runtime::batch;
//! use pose_runtime::types::{SE3, SO3};
//! let t = SE3::from_parts(SO3::rz(0.5), [1.0, 2.0, 3.0]);
//! let points = vec![[1.0, 0.0, 0.0]; 1000];
//! let mut out = vec![[0.0; 3]; 1000];
//! batch::se3_act(t.as_array(), &points, &mut out).unwrap();
//! assert_eq!(out[999], t * [1.0, 0.0, 0.0]);
//! assert!(batch::se3_act(t.as_array(), &points, &mut out[..10]).is_err());
//! ```

use crate::kernels as k;
use crate::lanes::Wide;
use crate::Real;
use core::fmt;

#[macro_use]
mod paths;
#[cfg(all(feature = "std", target_arch = "x86_64"))]
mod realign;
mod soa;
mod stream;
#[cfg(all(feature = "std", target_arch = "x86_64"))]
mod transpose;
#[cfg(all(feature = "std", target_arch = "x86_64"))]
use paths::avx;
pub use paths::{set_avx, set_avx512};
pub use soa::*;
use stream::streams;
pub use stream::STREAM_MIN_BYTES;
#[cfg(target_arch = "x86_64")]
use stream::{fence, prefetch, stream_act, stream_bytes_sse, stream_pairwise};
#[cfg(all(feature = "std", target_arch = "x86_64"))]
use stream::{map_stream, prefetch_group, stream_groups};

/// nalgebra points as the arrays every batch takes, without a copy: a `Point3<T>` is laid out
/// as `[T; 3]` (`#[repr(C)]` over a `#[repr(C)]` matrix over a `#[repr(transparent)]`
/// array), so `se3_act(&t, points(&p), points_mut(&mut out))` transforms a `Vec<Point3>`.
///
/// ```
/// use nalgebra::Point3;
/// use pose_runtime::batch::{points, points_mut, se3_act};
/// let t = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0];
/// let p = vec![Point3::new(1.0, 0.0, 0.0); 5];
/// let mut out = vec![Point3::origin(); 5];
/// se3_act(&t, points(&p), points_mut(&mut out)).unwrap();
/// assert_eq!(out[4], Point3::new(2.0, 2.0, 3.0));
/// ```
pub fn points<T: nalgebra::Scalar>(p: &[nalgebra::Point3<T>]) -> &[[T; 3]] {
    const { assert!(same_layout::<T>()) };
    // SAFETY: Point3<T> has the size, alignment and layout of [T; 3] (see above), and the
    // slice keeps the borrow's lifetime and length.
    unsafe { core::slice::from_raw_parts(p.as_ptr().cast::<[T; 3]>(), p.len()) }
}

/// Whether `Point3<T>` has the size and alignment of `[T; 3]`: the layout `points` relies
/// on, asserted at compile time.
const fn same_layout<T: nalgebra::Scalar>() -> bool {
    use core::mem::{align_of, size_of};
    size_of::<nalgebra::Point3<T>>() == size_of::<[T; 3]>()
        && align_of::<nalgebra::Point3<T>>() == align_of::<[T; 3]>()
}

/// [`points`] for an output.
pub fn points_mut<T: nalgebra::Scalar>(p: &mut [nalgebra::Point3<T>]) -> &mut [[T; 3]] {
    const { assert!(same_layout::<T>()) };
    // SAFETY: as for `points`; the exclusive borrow is carried over.
    unsafe { core::slice::from_raw_parts_mut(p.as_mut_ptr().cast::<[T; 3]>(), p.len()) }
}

/// Batches at least this long are split over the cores (with the `rayon` feature).
pub const PARALLEL_MIN: usize = 65_536;

/// The elements each parallel task takes.
pub const CHUNK: usize = 16_384;

/// Whether a batch of `n` elements is split over the cores.
fn parallel(n: usize) -> bool {
    cfg!(feature = "rayon") && n >= PARALLEL_MIN
}

/// An output slice whose length is not the input's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LengthMismatch {
    /// The input's length (the shorter, for two inputs).
    pub input: usize,
    /// The output's length.
    pub output: usize,
}

impl fmt::Display for LengthMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a batch of {} elements needs an output of {} elements, not {}",
            self.input, self.input, self.output
        )
    }
}

#[cfg(feature = "std")]
impl std::error::Error for LengthMismatch {}

fn check(input: usize, output: usize) -> Result<(), LengthMismatch> {
    if input == output {
        Ok(())
    } else {
        Err(LengthMismatch { input, output })
    }
}

/// `run` on the whole of (input, output), or, for a long batch, on its chunks over the cores.
fn chunks<A: Sync, O: Send>(a: &[A], out: &mut [O], run: impl Fn(&[A], &mut [O]) + Sync) {
    #[cfg(feature = "rayon")]
    if parallel(a.len()) {
        use rayon::prelude::*;
        a.par_chunks(CHUNK)
            .zip(out.par_chunks_mut(CHUNK))
            .for_each(|(a, o)| run(a, o));
        return;
    }
    run(a, out);
}

/// `f` on each (input, input, output) triple, over the cores for a long batch.
fn each2<A: Sync, B: Sync, O: Send>(
    a: &[A],
    b: &[B],
    out: &mut [O],
    f: impl Fn(&A, &B, &mut O) + Sync,
) {
    #[cfg(feature = "rayon")]
    if parallel(a.len()) {
        use rayon::prelude::*;
        a.par_chunks(CHUNK)
            .zip(b.par_chunks(CHUNK))
            .zip(out.par_chunks_mut(CHUNK))
            .for_each(|((a, b), o)| a.iter().zip(b).zip(o).for_each(|((x, y), z)| f(x, y, z)));
        return;
    }
    a.iter().zip(b).zip(out).for_each(|((x, y), z)| f(x, y, z));
}

/// Elements a map batch computes at a time before writing them out.
const PIECE: usize = 256;

/// `kernel(x)` for each input, over the cores for a long batch, by [`map_run`].
#[inline(always)]
fn map_each<T: Real + Send + Sync, const A: usize, const O: usize>(
    input: &[[T; A]],
    out: &mut [[T; O]],
    kernel: impl Fn(&[T; A]) -> [T; O] + Sync,
) {
    let stream = streams(out);
    #[cfg(feature = "rayon")]
    if parallel(input.len()) {
        use rayon::prelude::*;
        input
            .par_chunks(CHUNK)
            .zip(out.par_chunks_mut(CHUNK))
            .for_each(|(a, o)| map_run(a, o, stream, &kernel));
        return;
    }
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    if stream && paths::avx512() {
        let each = |x: &[[T; A]], o: &mut [[T; O]]| {
            for (x, y) in x.iter().zip(o) {
                lanes_only();
                *y = kernel(x);
            }
        };
        // SAFETY: `avx512()` detected AVX-512F on this processor.
        unsafe { map_stream(input, out, each) };
        return;
    }
    map_run(input, out, stream, &kernel);
}

/// `kernel(x)` for each input; where `stream` ([`streams`]), in pieces of [`PIECE`], each
/// computed into a buffer on the stack (in L1) and streamed out, its inputs prefetched, and
/// otherwise in one piece straight into `out` (no buffer to fill). The kernel has this one
/// call site, out of line: a second (a streamed loop beside the ordinary one) cost the
/// ordinary path its inlining — 4,096 R → q fell from 1.28× nalgebra to 0.58×.
#[inline(never)]
fn map_run<T: Real, const A: usize, const O: usize>(
    input: &[[T; A]],
    out: &mut [[T; O]],
    stream: bool,
    kernel: &impl Fn(&[T; A]) -> [T; O],
) {
    let mut buf = stream.then(|| [[T::lit(0.0); O]; PIECE]);
    let piece = if stream { PIECE } else { input.len().max(1) };
    for (a, o) in input.chunks(piece).zip(out.chunks_mut(piece)) {
        let dst = match &mut buf {
            Some(b) => &mut b[..a.len()],
            None => &mut *o,
        };
        for (i, (x, y)) in a.iter().zip(dst.iter_mut()).enumerate() {
            // Always (a hint; in the cache it costs an instruction): behind `if stream` the
            // loop was split in two, a second copy of the kernel (4,096 R → q 1.2 → 0.75×).
            #[cfg(target_arch = "x86_64")]
            prefetch(a, i);
            *y = kernel(x);
        }
        #[cfg(target_arch = "x86_64")]
        if let Some(b) = &buf {
            stream_bytes_sse(o, &b[..a.len()]);
        }
    }
    #[cfg(target_arch = "x86_64")]
    if stream {
        fence();
    }
}

/// An action's loop over points: the scalar kernel on each, and where the batch is marked
/// `avx512`, first in that loop's AVX-512 copy — vectorized by LLVM eight points at a time
/// (4,096 points by one SE3: 2.0× the ordinary loop, by one VQPose 2.3×; in the plane, an
/// SE(2) pose measured 0.8×, so it is not marked).
macro_rules! act_loop {
    ($a:ident, $points:ident, $out:ident, $kernel:ident, $n:literal, $p:literal) => {
        $points.iter().zip($out).for_each(|(p, o)| *o = k::$kernel($a, p))
    };
    (avx512 $a:ident, $points:ident, $out:ident, $kernel:ident, $n:literal, $p:literal) => {
        avx512_or!(<T: Real> ($a: &[T; $n], $points: &[[T; $p]], $out: &mut [[T; $p]]) {
            let k = aligning($out);
            let (p0, p1) = $points.split_at(k);
            let (o0, o1) = $out.split_at_mut(k);
            act_loop!($a, p0, o0, $kernel, $n, $p);
            act_loop!($a, p1, o1, $kernel, $n, $p)
        } else {
            act_loop!($a, $points, $out, $kernel, $n, $p)
        })
    };
}

/// How many of `out`'s first elements to leave out so that the rest starts on a 64-byte line
/// (at most `out.len()`; none if no count below eight does): the AVX-512 actions take those
/// few apart, so that the vectorized loop's 64-byte stores do not split lines (4,096 points
/// by one SE3: 1.16 → 0.94 ns a point; by one VQPose 1.41 → 1.36).
#[cfg(target_arch = "x86_64")]
fn aligning<E>(out: &[E]) -> usize {
    let at = out.as_ptr() as usize;
    (0..8)
        .find(|k| (at + k * core::mem::size_of::<E>()).is_multiple_of(64))
        .unwrap_or(0)
        .min(out.len())
}

/// An action's streamed loop ([`streams`]): the scalar kernel on each point by
/// [`stream_act`], and where the batch is marked `avx512`, first in an AVX-512 copy by
/// [`stream_groups`] (1M points by one SE3: 1.06–1.18× a plain copy's time, against the
/// SSE2 stream's 1.3–1.7×; by one VQPose 1.12–1.27× against 1.6–2.3×).
#[cfg(target_arch = "x86_64")]
macro_rules! act_stream {
    ($a:ident, $points:ident, $out:ident, $kernel:ident, $n:literal, $p:literal) => {
        stream_act($a, $points, $out, k::$kernel::<T>)
    };
    (avx512 $a:ident, $points:ident, $out:ident, $kernel:ident, $n:literal, $p:literal) => {
        avx512_or!(<T: Real> ($a: &[T; $n], $points: &[[T; $p]], $out: &mut [[T; $p]]) {
            // SAFETY: this copy runs only where `avx512()` detected AVX-512F.
            unsafe {
                stream_groups($out, |lo, o| {
                    prefetch_group($points, lo);
                    let x = &$points[lo..lo + o.len()];
                    act_loop!($a, x, o, $kernel, $n, $p)
                })
            }
        } else {
            act_stream!($a, $points, $out, $kernel, $n, $p)
        })
    };
}

macro_rules! act {
    ($($(#[$m:meta])* $name:ident, $kernel:ident, $n:literal, $p:literal $(, $wide:ident)?;)*) => {$(
        $(#[$m])*
        pub fn $name<T: Real + Send + Sync>(
            a: &[T; $n],
            points: &[[T; $p]],
            out: &mut [[T; $p]],
        ) -> Result<(), LengthMismatch> {
            check(points.len(), out.len())?;
            #[cfg(target_arch = "x86_64")]
            if streams(out) && !parallel(points.len()) {
                act_stream!($($wide)? a, points, out, $kernel, $n, $p);
                return Ok(());
            }
            chunks(points, out, |points, out| act_loop!($($wide)? a, points, out, $kernel, $n, $p));
            Ok(())
        }
    )*};
}

act! {
    /// `R·p` for each point (`so3_act`).
    so3_act, so3_act, 9, 3, avx512;
    /// `R·p + t` for each point (`se3_act`).
    se3_act, se3_act, 12, 3, avx512;
    /// `q·p·q⁻¹` for each point (`quat_act`).
    quat_act, quat_act, 4, 3, avx512;
    /// `q·p·q⁻¹ + t` for each point (`vq_act`).
    vq_act, vq_act, 7, 3, avx512;
    /// The unit dual quaternion's action on each point (`udq_act`).
    udq_act, udq_act, 8, 3, avx512;
    /// `R·p` in the plane for each point (`so2_act`).
    so2_act, so2_act, 2, 2, avx512;
    /// `R·p + t` in the plane for each point (`se2_act`).
    se2_act, se2_act, 4, 2;
}

macro_rules! pairwise {
    ($($(#[$m:meta])* $name:ident, $kernel:ident, $n:literal;)*) => {$(
        $(#[$m])*
        pub fn $name<T: Real + Send + Sync>(
            a: &[[T; $n]],
            b: &[[T; $n]],
            out: &mut [[T; $n]],
        ) -> Result<(), LengthMismatch> {
            check(a.len().min(b.len()), out.len())?;
            check(a.len(), b.len())?;
            #[cfg(target_arch = "x86_64")]
            if streams(out) {
                stream_pairwise(a, b, out, k::$kernel::<T>);
                return Ok(());
            }
            each2(a, b, out, |x, y, o| *o = k::$kernel(x, y));
            Ok(())
        }
    )*};
}

pairwise! {
    /// `aᵢ·bᵢ` for rotation matrices.
    so3_compose, so3_compose, 9;
    /// `aᵢ·bᵢ` for (R, t) poses.
    se3_compose, se3_compose, 12;
    /// `aᵢ·bᵢ` for unit quaternions.
    quat_compose, quat_compose, 4;
    /// `aᵢ·bᵢ` for vector–quaternion poses.
    vq_compose, vq_compose, 7;
    /// `aᵢ·bᵢ` for unit dual quaternions.
    udq_compose, udq_compose, 8;
    /// `aᵢ·bᵢ` in SE(2).
    se2_compose, se2_compose, 4;
}

macro_rules! map {
    ($($(#[$m:meta])* $name:ident, $kernel:ident, $a:literal, $o:literal;)*) => {$(
        $(#[$m])*
        pub fn $name<T: Real + Send + Sync>(
            input: &[[T; $a]],
            out: &mut [[T; $o]],
        ) -> Result<(), LengthMismatch> {
            check(input.len(), out.len())?;
            map_each(input, out, k::$kernel::<T>);
            Ok(())
        }
    )*};
}

map! {
    /// The inverse of each (R, t) pose.
    se3_inverse, se3_inverse, 12, 12;
    /// The inverse of each vector–quaternion pose.
    vq_inverse, vq_inverse, 7, 7;
    /// The inverse (conjugate) of each unit quaternion.
    quat_inverse, quat_inverse, 4, 4;
    /// The rotation matrix of each unit quaternion.
    quat_to_matrix, quat_to_matrix, 4, 9;
}

/// The unit quaternion of each rotation matrix (Shepperd, s ≥ 0; the nine entries
/// row-major, s, x, y, z out), each the scalar kernel `quat_from_matrix`'s bits. On AVX-512,
/// for f64, eight at a time branch-free: the matrices transposed in registers into fields,
/// through the lane kernel (`quat_from_matrix_lanes`, the case a select) and back
/// (`transpose.rs`) — where the scalar kernel's branch to Shepperd's case, over rotations in
/// no order, is mispredicted (1M random rotations: 15–16 ns a matrix, as nalgebra's loop);
/// elsewhere through the scalar kernel (the lane form over four lanes, behind the
/// transposition of nine fields in and four out, measured at half its speed).
///
/// ```
/// use pose_runtime::{batch, kernels};
/// let r: Vec<[f64; 9]> = (0..20).map(|i| kernels::so3_from_rpy_zyx(&[0.3 * i as f64, 1.0, -2.0])).collect();
/// let mut q = vec![[0.0; 4]; 20];
/// batch::quat_from_matrix(&r, &mut q).unwrap();
/// assert!(r.iter().zip(&q).all(|(r, q)| *q == kernels::quat_from_matrix(r)));
/// ```
pub fn quat_from_matrix<T: Real + Send + Sync + 'static>(
    input: &[[T; 9]],
    out: &mut [[T; 4]],
) -> Result<(), LengthMismatch> {
    check(input.len(), out.len())?;
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    if paths::avx512() && core::any::TypeId::of::<T>() == core::any::TypeId::of::<f64>() {
        // SAFETY: T is f64, so the slices' elements are `[f64; 9]` and `[f64; 4]`.
        let (input, out) = unsafe {
            (
                core::slice::from_raw_parts(input.as_ptr().cast::<[f64; 9]>(), input.len()),
                core::slice::from_raw_parts_mut(out.as_mut_ptr().cast::<[f64; 4]>(), out.len()),
            )
        };
        let stream = streams(out);
        chunks(input, out, |i, o| {
            // SAFETY: `avx512()` detected AVX-512F on this processor.
            unsafe { quat_from_matrix_avx512(i, o, stream) }
        });
        return Ok(());
    }
    map_each(input, out, k::quat_from_matrix::<T>);
    Ok(())
}

/// [`transpose::quat_from_matrix`], past the caches (`stream`, [`streams`]) by
/// [`map_stream`].
///
/// # Safety
/// The processor must have AVX-512F. `input` and `out` have one length.
#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[target_feature(enable = "avx512f")]
#[inline(never)]
unsafe fn quat_from_matrix_avx512(input: &[[f64; 9]], out: &mut [[f64; 4]], stream: bool) {
    // SAFETY: the caller's processor has AVX-512F; each call's slices have one length.
    unsafe {
        if stream {
            map_stream(input, out, |x, o| transpose::quat_from_matrix(x, o));
        } else {
            transpose::quat_from_matrix(input, out)
        }
    }
}

/// Keeps LLVM's loop vectorizer off a lane loop (an empty `asm!`, which it cannot widen), so
/// that the lanes are the elements of one group of four. Left to it, a loop of arithmetic
/// alone (R → q, the compositions) was vectorized across groups — each vector the same lane
/// of four consecutive groups, gathered with strided loads — and ran slower than the scalar
/// kernel (4,096 R → q over structure of arrays: 6 ns an element against 4).
#[inline(always)]
pub(crate) fn lanes_only() {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: an empty instruction sequence: it touches no memory, stack or flags.
    unsafe {
        core::arch::asm!("", options(nomem, nostack, preserves_flags));
    }
}

/// A lane map's loop over arrays of structures: four elements at a time gathered into lanes,
/// through the lane kernel, and scattered back; the last few padded to four (with copies of
/// the first), so that every element takes the same lane code wherever it lies.
macro_rules! lanes_loop {
    ($input:ident, $out:ident, $lanes:ident, $a:literal, $o:literal) => {{
        let (ins, in_rest) = $input.as_chunks::<4>();
        let (outs, out_rest) = $out.as_chunks_mut::<4>();
        let four = |x: &[[T; $a]; 4], o: &mut [[T; $o]]| {
            let l: [T::X4; $a] =
                core::array::from_fn(|j| T::pack([x[0][j], x[1][j], x[2][j], x[3][j]]));
            let r = k::$lanes(&l);
            let mut t = [[T::lit(0.0); 4]; $o];
            for j in 0..$o {
                T::store4(r[j], &mut t[j]);
            }
            for (i, e) in o.iter_mut().enumerate() {
                for (j, v) in e.iter_mut().enumerate() {
                    *v = t[j][i];
                }
            }
        };
        for (x, o) in ins.iter().zip(outs) {
            lanes_only();
            four(x, o);
        }
        if let Some(first) = in_rest.first() {
            let x: [[T; $a]; 4] = core::array::from_fn(|i| *in_rest.get(i).unwrap_or(first));
            four(&x, out_rest);
        }
    }};
}

macro_rules! map_lanes {
    ($($(#[$m:meta])* $name:ident, $lanes:ident, $a:literal, $o:literal;)*) => {$(
        $(#[$m])*
        pub fn $name<T: Wide>(
            input: &[[T; $a]],
            out: &mut [[T; $o]],
        ) -> Result<(), LengthMismatch> {
            check(input.len(), out.len())?;
            fn run<T: Wide>(input: &[[T; $a]], out: &mut [[T; $o]]) {
                avx_or_portable!((input: &[[T; $a]], out: &mut [[T; $o]]) {
                    lanes_loop!(input, out, $lanes, $a, $o)
                })
            }
            #[cfg(feature = "rayon")]
            if parallel(input.len()) {
                use rayon::prelude::*;
                input
                    .par_chunks(CHUNK)
                    .zip(out.par_chunks_mut(CHUNK))
                    .for_each(|(a, o)| run(a, o));
                return Ok(());
            }
            run(input, out);
            Ok(())
        }
    )*};
}

map_lanes! {
    /// The rotation matrix of each (roll, pitch, yaw), zyx (Eq. 2.15), four at a time through
    /// `so3_from_rpy_zyx_lanes`: pose's own sine and cosine over lanes (`Lanes::sin`), where
    /// the scalar kernel calls the library's — within 2 ulp of 1 of its entries, not bit for
    /// bit (`tests/sincos.rs`).
    ///
    /// ```
    /// use pose_runtime::{batch, kernels};
    /// let rpy = vec![[0.1, 0.2, 0.3]; 5];
    /// let mut r = vec![[0.0; 9]; 5];
    /// batch::so3_from_rpy_zyx(&rpy, &mut r).unwrap();
    /// let one = kernels::so3_from_rpy_zyx(&[0.1f64, 0.2, 0.3]);
    /// assert!(r[4].iter().zip(one).all(|(a, b)| (a - b).abs() <= 2.0 * f64::EPSILON));
    /// ```
    so3_from_rpy_zyx, so3_from_rpy_zyx_lanes, 3, 9;
    /// The rotation matrix of each (roll, pitch, yaw), xyz (Eq. 2.16), as
    /// [`so3_from_rpy_zyx`].
    so3_from_rpy_xyz, so3_from_rpy_xyz_lanes, 3, 9;
    /// The rotation matrix of each (roll, pitch, yaw), yxz, as [`so3_from_rpy_zyx`].
    so3_from_rpy_yxz, so3_from_rpy_yxz_lanes, 3, 9;
    /// The rotation matrix of each ZYZ Euler triple (φ, θ, ψ) (Eq. 2.14), as
    /// [`so3_from_rpy_zyx`].
    so3_from_eul, so3_from_eul_lanes, 3, 9;
    /// The unit quaternion of each rotation vector (eq. 2.22), four at a time through
    /// `quat_exp_lanes`: the scalar kernel's polynomials in every lane, so its bits
    /// (`tests/batch.rs`).
    ///
    /// ```
    /// use pose_runtime::{batch, kernels};
    /// let w = vec![[0.1, -0.2, 0.3]; 5];
    /// let mut q = vec![[0.0; 4]; 5];
    /// batch::quat_exp(&w, &mut q).unwrap();
    /// assert_eq!(q[4], kernels::quat_exp(&[0.1f64, -0.2, 0.3]));
    /// ```
    quat_exp, quat_exp_lanes, 3, 4;
    /// The rotation vector of each unit quaternion, four at a time through `quat_log_lanes`
    /// (the sign of s a select of bits), each the scalar kernel's bits, as [`quat_exp`].
    quat_log, quat_log_lanes, 4, 3;
    /// The (roll, pitch, yaw), zyx (the inverse of Eq. 2.15), of each rotation matrix, four
    /// at a time through `so3_to_rpy_zyx_lanes`: the gimbal-lock branch taken as selects and
    /// pose's atan2 in every lane, so each the scalar kernel's bits, as [`quat_exp`].
    ///
    /// ```
    /// use pose_runtime::{batch, kernels};
    /// let r = vec![kernels::so3_from_rpy_zyx(&[0.1f64, 0.2, 0.3]); 5];
    /// let mut rpy = vec![[0.0; 3]; 5];
    /// batch::so3_to_rpy_zyx(&r, &mut rpy).unwrap();
    /// assert_eq!(rpy[4], kernels::so3_to_rpy_zyx(&r[4]));
    /// ```
    so3_to_rpy_zyx, so3_to_rpy_zyx_lanes, 9, 3;
    /// The (roll, pitch, yaw), xyz (the inverse of Eq. 2.16), of each rotation matrix, as
    /// [`so3_to_rpy_zyx`].
    so3_to_rpy_xyz, so3_to_rpy_xyz_lanes, 9, 3;
    /// The (roll, pitch, yaw), yxz, of each rotation matrix, as [`so3_to_rpy_zyx`].
    so3_to_rpy_yxz, so3_to_rpy_yxz_lanes, 9, 3;
    /// The ZYZ Euler angles (φ, θ, ψ) of each rotation matrix (the inverse of Eq. 2.14, θ ≥ 0;
    /// `tr2eul`), as [`so3_to_rpy_zyx`].
    so3_to_eul, so3_to_eul_lanes, 9, 3;
}
