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
//! The structure-of-arrays batches are in `soa.rs`.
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
#[cfg(all(feature = "std", target_arch = "x86_64"))]
mod transpose;
#[cfg(all(feature = "std", target_arch = "x86_64"))]
use paths::avx;
pub use paths::{set_avx, set_avx512};
pub use soa::*;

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

/// Outputs of at least this many bytes are written with non-temporal stores by the actions on
/// point sets (on one core), the pairwise compositions and the conversions (f32 and f64 on
/// x86_64), whose inputs are then prefetched in software too: past the caches an ordinary
/// store first reads its line, a third of the memory traffic of a transform; streaming skips
/// the read (1M points by one SE3 on one core: 1.18× → 0.74–0.94× a plain copy's time over
/// runs, on one machine; on another 1.1–1.4×, written by whole lines, `groups`). Below it
/// the output stays in the cache for what reads it next.
pub const STREAM_MIN_BYTES: usize = 8 << 20;

/// Whether `out` is written with non-temporal stores: x86_64, plain bits ([`Real::PLAIN`]),
/// at least [`STREAM_MIN_BYTES`], 16-byte aligned, and a pair of elements a multiple of 16
/// bytes (the outputs streamed before [`groups`] wrote whole lines, which need neither; kept,
/// as measured and tested).
fn streams<T: Real, const P: usize>(out: &[[T; P]]) -> bool {
    cfg!(target_arch = "x86_64")
        && T::PLAIN
        && core::mem::size_of_val(out) >= STREAM_MIN_BYTES
        && (out.as_ptr() as usize).is_multiple_of(16)
        && core::mem::size_of::<[[T; P]; 2]>().is_multiple_of(16)
}

/// How far ahead of the element being read the streamed batches ask for their inputs.
const PREFETCH_BYTES: usize = 2048;

/// Asks the cache for the input `PREFETCH_BYTES` past `x[i]`: a batch past the caches whose
/// kernel is long (the logarithm's 100 instructions) covers too few elements in the
/// processor's window for the hardware prefetcher's pace (1M logarithms: 18.4 ns an element
/// without, 11.2 with, 10.4 from the cache). A hint: an address past the end does not fault.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn prefetch<A>(x: &[A], i: usize) {
    use core::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
    let p = x
        .as_ptr()
        .wrapping_add(i)
        .cast::<i8>()
        .wrapping_add(PREFETCH_BYTES);
    // SAFETY: SSE is part of x86_64, and a prefetch is a hint that never faults.
    unsafe { _mm_prefetch::<_MM_HINT_T0>(p) };
}

/// `kernel(a, p)` for each point by [`groups`] with SSE2's stores ([`line_sse`]), on
/// one core: split over two cores (the `rayon` feature) the streamed actions measured slower
/// than the ordinary ones (1M points by one SE3: 1.56× the copy floor against 0.78×), so a
/// parallel batch does not stream. Out of line, and only where [`streams`] holds, so that
/// the ordinary path's inlining is untouched; the kernel a function item, so inlined.
#[cfg(target_arch = "x86_64")]
#[inline(never)]
fn stream_act<T: Real, const N: usize, const P: usize>(
    a: &[T; N],
    points: &[[T; P]],
    out: &mut [[T; P]],
    kernel: impl Fn(&[T; N], &[T; P]) -> [T; P],
) {
    let run = |lo, o: &mut [[T; P]]| {
        prefetch_group(points, lo);
        for (p, o) in points[lo..lo + o.len()].iter().zip(o) {
            *o = kernel(a, p);
        }
    };
    // SAFETY: `line_sse` copies a line (`groups` passes lines); SSE2 is part of x86_64.
    unsafe { groups(out, run, |d, s| line_sse(d, s)) }
}

/// `kernel(a, b)` for each pair by [`groups`] with SSE2's stores, over the cores for a long
/// batch (where streaming measured faster still: 1M SE3 compositions on two cores 0.79× the
/// copy floor against 0.87–0.97×). Out of line like [`stream_act`].
#[cfg(target_arch = "x86_64")]
#[inline(never)]
fn stream_pairwise<T: Real + Send + Sync, const N: usize>(
    a: &[[T; N]],
    b: &[[T; N]],
    out: &mut [[T; N]],
    kernel: impl Fn(&[T; N], &[T; N]) -> [T; N] + Sync,
) {
    let run = |a: &[[T; N]], b: &[[T; N]], out: &mut [[T; N]]| {
        let run = |lo, o: &mut [[T; N]]| {
            prefetch_group(a, lo);
            prefetch_group(b, lo);
            let n = o.len();
            for ((x, y), o) in a[lo..lo + n].iter().zip(&b[lo..lo + n]).zip(o) {
                *o = kernel(x, y);
            }
        };
        // SAFETY: `line_sse` copies a line (`groups` passes lines); SSE2 is part of x86_64.
        unsafe { groups(out, run, |d, s| line_sse(d, s)) }
    };
    #[cfg(feature = "rayon")]
    if parallel(a.len()) {
        use rayon::prelude::*;
        a.par_chunks(CHUNK)
            .zip(b.par_chunks(CHUNK))
            .zip(out.par_chunks_mut(CHUNK))
            .for_each(|((a, b), o)| run(a, b, o));
        return;
    }
    run(a, b, out);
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

/// `run(x, o)` — the outputs `o` of the inputs `x` — over `input` by [`stream_groups`], the
/// inputs prefetched: the AVX-512 copy of a streamed map, element by element through the
/// kernel (vectorized, the compiler gathering the fields) or, for f64 R → q, eight at a time
/// through `transpose.rs`. Its whole-line stores measured faster than [`map_run`]'s stream
/// as it was, each element's 16-byte pieces as computed (1M q → R: 8.4–8.9 ms against
/// 14.1–14.4; R → q element by element: 8.6–9.7 against 12.1–14.5; a plain copy of the
/// matrices 7.0–7.4).
///
/// # Safety
/// The processor must have AVX-512F.
#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[target_feature(enable = "avx512f")]
#[inline(never)]
unsafe fn map_stream<T: Real, const A: usize, const O: usize>(
    input: &[[T; A]],
    out: &mut [[T; O]],
    run: impl Fn(&[[T; A]], &mut [[T; O]]),
) {
    // SAFETY: the caller's processor has AVX-512F.
    unsafe {
        stream_groups(out, |lo, o| {
            prefetch_group(input, lo);
            run(&input[lo..lo + o.len()], o)
        })
    }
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

/// Elements a streamed AVX-512 batch computes at a time into a buffer on the stack ([`stream_groups`]):
/// a multiple of eight (so the vectorized loop has no tail), whose outputs are whole 64-byte
/// lines. Of 8, 16, 32 and 64, 16 measured fastest (1M points by one SE3: 1.12, 1.17, 1.30,
/// 1.40× the copy floor).
#[cfg(target_arch = "x86_64")]
const GROUP: usize = 16;

/// How far ahead of the group being computed [`stream_groups`] asks for its inputs (of
/// 1,024–8,192 bytes, 4,096 measured fastest: 1M points by one VQPose 1.12–1.17× the copy
/// floor, 1.27× at 2,048).
#[cfg(target_arch = "x86_64")]
const GROUP_AHEAD_BYTES: usize = 4096;

/// Fills `out` by `run(lo, dst)`, which computes elements `lo..lo + dst.len()` into `dst`
/// (and may prefetch their inputs, [`prefetch_group`]): the first few straight into `out`, up
/// to its first 64-byte line ([`aligning`]), then [`GROUP`] at a time into a buffer on the
/// stack, whose bytes go out by `line` — each whole 64-byte line of the output by one call,
/// in a row (non-temporal stores), a line that one group begins and the next ends completed
/// in a line of its own before it is written, so that where the elements' size does not let
/// a group end on a line (32-byte quaternions, 96-byte poses at an odd 16 bytes) only the
/// first and last partial lines take ordinary stores; the last few as usual; a fence at the
/// end. Whole lines in a row: the SSE2 stream of each element's 16-byte pieces as computed
/// left lines half-written in their write-combining buffers, flushed so by loads of the
/// input at the same place modulo 4 KB — 1M points by one SE3 7.8–11× the copy floor at one
/// offset of the output, 1M SE3 compositions 4.0–4.3× at three of four; and each group's
/// partial lines by ordinary stores cost 1M R → q 9.5–9.8 ns a matrix at an odd 16 bytes,
/// against 7.4–8.7 on lines. Always inlined, so that `run` is compiled with its caller's
/// features.
///
/// # Safety
/// `line(d, s)` must copy the 64 bytes at `s` to `d` (a multiple of 64) and be callable on
/// this processor.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn groups<T: Real, const O: usize>(
    out: &mut [[T; O]],
    run: impl Fn(usize, &mut [[T; O]]),
    line: impl Fn(*mut u8, *const u8),
) {
    /// A line's bytes, on a line of the stack.
    #[repr(C, align(64))]
    struct Line([u8; 64]);
    let head = aligning(out);
    let (o0, o1) = out.split_at_mut(head);
    run(0, o0);
    let (outs, out_rest) = o1.as_chunks_mut::<GROUP>();
    let mut buf = [[T::lit(0.0); O]; GROUP];
    let bytes = core::mem::size_of_val(&buf);
    const { assert!(GROUP * core::mem::size_of::<[T; O]>() >= 64) };
    // The bytes of the line before group `g` that the groups before it left: `carry[..left]`.
    let mut carry = Line([0; 64]);
    let mut left = 0;
    let at = outs.as_mut_ptr().cast::<u8>();
    for g in 0..outs.len() {
        run(head + g * GROUP, &mut buf);
        let s = buf.as_ptr().cast::<u8>();
        // SAFETY: `buf` holds `bytes` initialised bytes (plain floats: `streams` checked
        // `T::PLAIN`, so no padding), and so does each group of `outs` (at `d`, from `at`,
        // the pointer to all of them); `bytes` ≥ 64 > `64 - left`; `d - left` is a multiple
        // of 64 (the groups before wrote their whole lines up to it), and every range below
        // lies inside `buf`, `carry` or `outs`.
        unsafe {
            let d = at.add(g * bytes);
            let mut j = if g == 0 {
                let lead = (d as usize).wrapping_neg() % 64;
                copy_short(d, s, lead);
                lead
            } else if left > 0 {
                let k = 64 - left;
                copy_short(carry.0.as_mut_ptr().add(left), s, k);
                line(d.sub(left), carry.0.as_ptr());
                k
            } else {
                0
            };
            while j + 64 <= bytes {
                line(d.add(j), s.add(j));
                j += 64;
            }
            left = bytes - j;
            copy_short(carry.0.as_mut_ptr(), s.add(j), left);
        }
    }
    // SAFETY: the last `left` bytes of `outs` (none if `left` is 0).
    unsafe { copy_short(at.add(outs.len() * bytes - left), carry.0.as_ptr(), left) };
    fence();
    run(head + outs.len() * GROUP, out_rest);
}

/// Orders the streamed stores before what follows.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn fence() {
    // SAFETY: SSE is part of x86_64.
    unsafe { core::arch::x86_64::_mm_sfence() };
}

/// [`groups`] in the AVX-512 copies, each whole line by one 64-byte store ([`line_avx512`]).
///
/// # Safety
/// The processor must have AVX-512F.
#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn stream_groups<T: Real, const O: usize>(
    out: &mut [[T; O]],
    run: impl Fn(usize, &mut [[T; O]]),
) {
    // SAFETY: `line_avx512` copies a line; this function's callers run only where AVX-512F
    // was detected.
    unsafe { groups(out, run, |d, s| line_avx512(d, s)) }
}

/// Asks the cache for the lines of the group at `x[lo..]`, [`GROUP_AHEAD_BYTES`] ahead (a
/// hint: an address past the end does not fault).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn prefetch_group<A>(x: &[A], lo: usize) {
    use core::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
    let p = x.as_ptr().wrapping_add(lo).cast::<i8>();
    let p = p.wrapping_add(GROUP_AHEAD_BYTES);
    for line in (0..GROUP * core::mem::size_of::<A>()).step_by(64) {
        // SAFETY: SSE is part of x86_64, and a prefetch is a hint that never faults.
        unsafe { _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(line)) };
    }
}

/// Copies the 64 bytes at `s` to the line at `d` by one 64-byte non-temporal store.
///
/// # Safety
/// `d` must be a multiple of 64; both valid for 64 bytes; the processor must have AVX-512F.
#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn line_avx512(d: *mut u8, s: *const u8) {
    use core::arch::x86_64::{__m512i, _mm512_loadu_si512, _mm512_stream_si512};
    // SAFETY: as the caller vouches.
    unsafe { _mm512_stream_si512(d.cast::<__m512i>(), _mm512_loadu_si512(s.cast::<__m512i>())) }
}

/// [`line_avx512`] by SSE2's 16-byte non-temporal stores, four in a row.
///
/// # Safety
/// `d` must be a multiple of 64; both valid for 64 bytes.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn line_sse(d: *mut u8, s: *const u8) {
    use core::arch::x86_64::{__m128i, _mm_loadu_si128, _mm_stream_si128};
    for k in 0..4 {
        // SAFETY: as the caller vouches; SSE2 is part of x86_64.
        unsafe {
            _mm_stream_si128(
                d.add(16 * k).cast::<__m128i>(),
                _mm_loadu_si128(s.add(16 * k).cast::<__m128i>()),
            )
        }
    }
}

/// Copies `src` to `dst` (of one length) past the cache: each whole 64-byte line of `dst` by
/// [`line_sse`], in a row, the bytes before the first and after the last whole line by
/// ordinary stores (a piece of [`map_run`]'s stream).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn stream_bytes_sse<T: Real, const O: usize>(dst: &mut [[T; O]], src: &[[T; O]]) {
    let bytes = core::mem::size_of_val(src).min(core::mem::size_of_val(dst));
    let (d, s) = (dst.as_mut_ptr().cast::<u8>(), src.as_ptr().cast::<u8>());
    let lead = ((d as usize).wrapping_neg() % 64).min(bytes);
    let end = lead + (bytes - lead) / 64 * 64;
    // SAFETY: `src` and `dst` are distinct slices of at least `bytes` initialised bytes
    // (plain floats: `streams` checked `T::PLAIN`, so no padding), every range below lies
    // inside them, and `d + lead` is a multiple of 64.
    unsafe {
        copy_short(d, s, lead);
        for j in (lead..end).step_by(64) {
            line_sse(d.add(j), s.add(j));
        }
        copy_short(d.add(end), s.add(end), bytes - end);
    }
}

/// Copies `n` bytes (fewer than a line) by ordinary stores: the library's `memcpy` (the loops
/// of eight bytes and then one that this was, LLVM turned into two calls of it anyway).
///
/// # Safety
/// `s` and `d` must be valid for `n` bytes and not overlap.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
unsafe fn copy_short(d: *mut u8, s: *const u8, n: usize) {
    // SAFETY: as the caller vouches.
    unsafe { core::ptr::copy_nonoverlapping(s, d, n) }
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
