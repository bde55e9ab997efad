//! Structure-of-arrays loops on AVX-512 over f64 fields that start at different places in
//! their 64-byte lines — as `Vec`s allocated one after another do (16 bytes apart, the
//! allocator's header): a 64-byte load or store that is not on a line touches two, and over
//! such fields the plain element loop ran at half its speed (4,096 points by one SE3:
//! 1.23–1.34 ns a point, 0.59–0.78 with every field on a line). Here every load and store is on a
//! line: each field is read by whole lines, and the eight values of a block are taken from
//! two consecutive lines by one permutation (`vpermt2pd`); each output field is written by
//! whole lines, assembled from two consecutive blocks the same way. The ends — a line that
//! lies partly before a slice or past it — are read and written with masks, which touch
//! only the lanes inside it. The blocks run from the last where the outputs lie a few lines
//! above the inputs modulo 4 KB (as such `Vec`s do), from the first otherwise
//! ([`descending`]). Values are only moved: each element's result is `kernel`'s bits.

use crate::lanes::Wide;
use core::arch::x86_64::{
    __m512d, __m512i, _mm512_load_pd, _mm512_loadu_pd, _mm512_loadu_si512, _mm512_mask_storeu_pd,
    _mm512_maskz_loadu_pd, _mm512_permutex2var_pd, _mm512_setzero_pd, _mm512_store_pd,
    _mm512_storeu_pd,
};

/// Where a slice starts in its line, in values (0–7), and the line's start.
#[inline(always)]
fn line_of(p: *const f64) -> (usize, *const f64) {
    let m = (p as usize / 8) % 8;
    (m, p.wrapping_sub(m))
}

/// The lanes of line `k` (values `8k … 8k + 7` from the line's start) that lie in a slice
/// starting `m` values into its first line and `n` long, as a mask.
#[inline(always)]
fn lanes_in(m: usize, n: usize, k: usize) -> u8 {
    let lo = m.saturating_sub(8 * k).min(8);
    let hi = (m + n).saturating_sub(8 * k).min(8);
    (((1u32 << hi) - 1) & !((1u32 << lo) - 1)) as u8
}

/// The permutation taking lanes `m … m + 7` of two consecutive vectors.
#[target_feature(enable = "avx512f")]
#[inline]
fn from(m: usize) -> __m512i {
    let v: [i64; 8] = core::array::from_fn(|e| (m + e) as i64);
    // SAFETY: eight values.
    unsafe { _mm512_loadu_si512(v.as_ptr().cast()) }
}

/// `kernel` on every element of the fields `input` (element `i`: value `i` of each slice),
/// its results to the fields `out`, eight elements at a time with every load and store on
/// a line (the module's comment). Inlined into the caller's AVX-512 function with the
/// kernel, which LLVM runs on the eight lanes in vectors. (Its steps are macros: a first
/// form, an `#[inline(always)]` function without target features, had its closures
/// compiled apart, without AVX-512 — 29–34 ns a point.)
///
/// # Safety
/// The processor must have AVX-512F; every slice of `input` and `out` has the length of
/// `input[0]`.
#[target_feature(enable = "avx512f")]
#[inline]
pub(super) unsafe fn soa<const A: usize, const O: usize>(
    input: [&[f64]; A],
    out: [&mut [f64]; O],
    kernel: impl Fn(&[f64; A]) -> [f64; O],
) {
    let n = input[0].len();
    if n == 0 {
        return;
    }
    let ins: [(usize, *const f64); A] = core::array::from_fn(|j| line_of(input[j].as_ptr()));
    let outs: [(usize, *mut f64); O] = core::array::from_fn(|j| {
        let (m, p) = line_of(out[j].as_ptr());
        (m, p.cast_mut())
    });
    let take: [__m512i; A] = ins.map(|(m, _)| from(m));
    let put: [__m512i; O] = outs.map(|(m, _)| from(8 - m));
    // SAFETY (the loads and stores below): line `k` of a field is read or written whole
    // only where all its lanes lie in the slice (`k ≥ 1` and `8k + 8 ≤ m + n`: the bound
    // `whole_to` below), else masked to the lanes that do (`lanes_in`): no value outside a
    // slice is touched.
    macro_rules! load {
        ($j:expr, $k:expr, $whole:expr) => {{
            let (m, p) = ins[$j];
            let p = p.wrapping_add(8 * $k);
            if $whole {
                unsafe { _mm512_load_pd(p) }
            } else {
                unsafe { _mm512_maskz_loadu_pd(lanes_in(m, n, $k), p) }
            }
        }};
    }
    macro_rules! store {
        ($j:expr, $k:expr, $v:expr, $whole:expr) => {{
            let (m, p) = outs[$j];
            let p = p.wrapping_add(8 * $k);
            if $whole {
                unsafe { _mm512_store_pd(p, $v) }
            } else {
                unsafe { _mm512_mask_storeu_pd(p, lanes_in(m, n, $k), $v) }
            }
        }};
    }
    let blocks = n.div_ceil(8);
    let up = !descending(&ins, &outs);
    // Block c: its eight values of each field from lines c and c + 1 (one kept from the
    // block before, one read), the kernel on each element, and one line of each output from
    // this block's results and those before (ascending, `$up`: line c, from blocks c − 1
    // and c; descending: line c + 1, from blocks c and c + 1). The direction a literal, so
    // that each loop has its own code (a run-time choice in the loop: SE3 on points 7%
    // slower).
    let mut line: [__m512d; A] =
        core::array::from_fn(|j| load!(j, if up { 0 } else { blocks }, false));
    let mut last: [__m512d; O] = [_mm512_setzero_pd(); O];
    macro_rules! block {
        ($c:expr, $whole:expr, $up:literal) => {{
            let c = $c;
            let mut f = [[0.0; 8]; A];
            for j in 0..A {
                let read = load!(j, if $up { c + 1 } else { c }, $whole);
                let (lo, hi) = if $up {
                    (line[j], read)
                } else {
                    (read, line[j])
                };
                line[j] = read;
                // SAFETY: eight values.
                unsafe {
                    _mm512_storeu_pd(f[j].as_mut_ptr(), _mm512_permutex2var_pd(lo, take[j], hi))
                };
            }
            let r = run8(&kernel, &f);
            for j in 0..O {
                // SAFETY: eight values.
                let v = unsafe { _mm512_loadu_pd(r[j].as_ptr()) };
                let (lo, hi) = if $up { (last[j], v) } else { (v, last[j]) };
                store!(
                    j,
                    if $up { c } else { c + 1 },
                    _mm512_permutex2var_pd(lo, put[j], hi),
                    $whole
                );
                last[j] = v;
            }
        }};
    }
    let lim = |m: &usize| (m + n) / 8;
    let zero = _mm512_setzero_pd();
    if up {
        // Block c reads line c + 1 of each input, whole where 8c + 16 ≤ m + n for every
        // input, and writes line c of each output, whole where c ≥ 1 and 8c + 8 ≤ m' + n —
        // which follows (8c + 8 ≤ m + n − 8 < n ≤ m' + n): both whole for 1 ≤ c < whole_to.
        let whole_to = ins.iter().map(|(m, _)| lim(m)).min().unwrap_or(0);
        let whole_to = whole_to.saturating_sub(1).clamp(1, blocks);
        block!(0, false, true);
        for c in 1..whole_to {
            block!(c, true, true);
        }
        for c in whole_to..blocks {
            block!(c, false, true);
        }
        for j in 0..O {
            store!(
                j,
                blocks,
                _mm512_permutex2var_pd(last[j], put[j], zero),
                false
            );
        }
    } else {
        // Block c reads line c of each input, whole where 1 ≤ c and 8c + 8 ≤ m + n, and
        // writes line c + 1 of each output, whole where 8c + 16 ≤ m' + n.
        let whole_to = ins.iter().map(|(m, _)| lim(m));
        let whole_to = whole_to.chain(outs.iter().map(|(m, _)| lim(m).saturating_sub(1)));
        let whole_to = whole_to.min().unwrap_or(0).clamp(1, blocks);
        for c in (whole_to..blocks).rev() {
            block!(c, false, false);
        }
        for c in (1..whole_to).rev() {
            block!(c, true, false);
        }
        block!(0, false, false);
        for j in 0..O {
            store!(j, 0, _mm512_permutex2var_pd(zero, put[j], last[j]), false);
        }
    }
}

/// `kernel` on each of the eight elements of a block of fields.
#[inline(always)]
fn run8<const A: usize, const O: usize>(
    kernel: &impl Fn(&[f64; A]) -> [f64; O],
    f: &[[f64; 8]; A],
) -> [[f64; 8]; O] {
    let mut r = [[0.0; 8]; O];
    for e in 0..8 {
        let x = kernel(&core::array::from_fn(|j| f[j][e]));
        for j in 0..O {
            r[j][e] = x[j];
        }
    }
    r
}

/// How far past a recent store, modulo 4 KB, a later load meets it: a load whose address
/// equals a pending store's in its low 12 bits waits for it (the processor compares those
/// bits first), so a loop that reads an input line a little past, modulo 4 KB, an output
/// line it has just written waits on every line. Measured over the outputs' distance D
/// above the inputs (4,096 elements, every input at one place modulo 4 KB, every output at
/// another): R → q 2.2 ns a matrix either way except ascending at D = 128, 192, 256 (3.15,
/// 2.58, 2.37) and descending at 4096 − D = 128, 256 (3.03, 2.38); SE3 on points ascending
/// 0.79–0.85 ns at D = 128–384 against 0.71–0.75 elsewhere.
const REACH: usize = 384;

/// Whether to run the blocks from the last: where more (input, output) pairs of lines
/// lie 128 to [`REACH`] bytes apart, modulo 4 KB, with the output above (the ascending
/// loop's loads meeting its recent stores) than with it below (the descending one's). Fields
/// from `Vec`s allocated in turn lie so (outputs a few lines above the inputs): 4,096 R → q
/// from them, in the bench, 1.61–1.78× nalgebra always ascending, 2.23–2.58× so chosen
/// (the two builds alternated; the element loop before it, 3.5 ns a matrix forwards, 2.1
/// backwards).
fn descending<const A: usize, const O: usize>(
    ins: &[(usize, *const f64); A],
    outs: &[(usize, *mut f64); O],
) -> bool {
    let (mut up, mut down) = (0, 0);
    for (_, i) in ins {
        for (_, o) in outs {
            let d = (*o as usize).wrapping_sub(*i as usize) % 4096;
            up += (128..=REACH).contains(&d) as usize;
            down += (4096 - REACH..=4096 - 128).contains(&d) as usize;
        }
    }
    up > down
}

/// A batch's input and output fields as f64 slices.
pub(super) type Fields<'a, const A: usize, const O: usize> = ([&'a [f64]; A], [&'a mut [f64]; O]);

/// `input` and `out` as f64 fields where `T` is f64 (for [`soa`]), else `None`.
pub(super) fn fields<'a, T: Wide, const A: usize, const O: usize>(
    input: [&'a [T]; A],
    out: &'a mut [&mut [T]; O],
) -> Option<Fields<'a, A, O>> {
    let input = input.map(T::as_f64);
    let out = out.each_mut().map(|s| T::as_f64_mut(s));
    if input.iter().any(Option::is_none) || out.iter().any(Option::is_none) {
        return None;
    }
    Some((
        input.map(Option::unwrap_or_default),
        out.map(Option::unwrap_or_default),
    ))
}
