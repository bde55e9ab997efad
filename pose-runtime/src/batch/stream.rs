//! Writing batches past the caches: outputs of [`STREAM_MIN_BYTES`] and more go out by
//! non-temporal stores, whole 64-byte lines in a row, their inputs prefetched in software —
//! where an ordinary store would first read its line (a third of a transform's memory
//! traffic). [`groups`] computes a few elements at a time into a buffer on the stack and
//! writes its lines; [`stream_act`] and [`stream_pairwise`] are the actions' and
//! compositions' streamed loops with SSE2's stores, [`stream_groups`] and [`map_stream`]
//! the AVX-512 copies' (64-byte stores); [`stream_bytes_sse`] streams a buffer that
//! `map_run` filled.

#[cfg(target_arch = "x86_64")]
use super::aligning;
#[cfg(feature = "rayon")]
use super::{parallel, CHUNK};
use crate::Real;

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
pub(super) fn streams<T: Real, const P: usize>(out: &[[T; P]]) -> bool {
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
pub(super) fn prefetch<A>(x: &[A], i: usize) {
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
pub(super) fn stream_act<T: Real, const N: usize, const P: usize>(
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
pub(super) fn stream_pairwise<T: Real + Send + Sync, const N: usize>(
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

/// `run(x, o)` — the outputs `o` of the inputs `x` — over `input` by [`stream_groups`], the
/// inputs prefetched: the AVX-512 copy of a streamed map, element by element through the
/// kernel (vectorized, the compiler gathering the fields) or, for f64 R → q, eight at a time
/// through `transpose.rs`. Its whole-line stores measured faster than [`map_run`](super::map_run)'s stream
/// as it was, each element's 16-byte pieces as computed (1M q → R: 8.4–8.9 ms against
/// 14.1–14.4; R → q element by element: 8.6–9.7 against 12.1–14.5; a plain copy of the
/// matrices 7.0–7.4).
///
/// # Safety
/// The processor must have AVX-512F.
#[cfg(all(feature = "std", target_arch = "x86_64"))]
#[target_feature(enable = "avx512f")]
#[inline(never)]
pub(super) unsafe fn map_stream<T: Real, const A: usize, const O: usize>(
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
pub(super) fn fence() {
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
pub(super) unsafe fn stream_groups<T: Real, const O: usize>(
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
pub(super) fn prefetch_group<A>(x: &[A], lo: usize) {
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
/// ordinary stores (a piece of [`map_run`](super::map_run)'s stream).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub(super) fn stream_bytes_sse<T: Real, const O: usize>(dst: &mut [[T; O]], src: &[[T; O]]) {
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
