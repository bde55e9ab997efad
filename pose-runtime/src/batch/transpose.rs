//! R → q over arrays of structures on AVX-512, eight matrices at a time: their 72 entries
//! loaded into nine registers and transposed into nine field vectors (an entry of each
//! matrix a register), the lane kernel run on them branch-free, and the four field vectors
//! of the quaternions transposed back. The scalar kernel branches to Shepperd's case, and
//! over rotations in no order its branches are mispredicted (1M random rotations: 15–16 ns
//! a matrix, as nalgebra's); here every matrix takes the same instructions (3.0 ns a matrix
//! in the cache, against nalgebra's 4.4 where its predictor has learnt the input by heart).
//! Each quaternion is the scalar kernel's bits: the transpositions only move them, and the
//! lane kernel at the scalar type is the scalar kernel's arithmetic, its case a select.

use crate::kernels as k;
use core::arch::x86_64::{
    __m512d, _mm512_alignr_epi64, _mm512_castpd_si512, _mm512_castsi512_pd, _mm512_loadu_pd,
    _mm512_mask_blend_pd, _mm512_permutex2var_pd, _mm512_set_epi64, _mm512_shuffle_f64x2,
    _mm512_storeu_pd, _mm512_unpackhi_pd, _mm512_unpacklo_pd,
};

/// The nine entries of eight consecutive matrices (72 values from `p`), each in a register
/// of its own, lane `e` that of matrix `e`. Matrix `e` starts at value `9e`, lane `e` of
/// register `e`: its first eight entries are one `valignq` of registers `e` and `e + 1`, its
/// last one lane `e` of register `e + 1`; the eight rows of eight then transpose as usual.
///
/// # Safety
/// `p` must point at 72 readable values; the processor must have AVX-512F.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn fields9(p: *const f64) -> [__m512d; 9] {
    // SAFETY: the caller passes 72 readable values.
    let v: [__m512d; 9] = core::array::from_fn(|r| unsafe { _mm512_loadu_pd(p.add(8 * r)) });
    macro_rules! align {
        ($e:literal) => {
            _mm512_castsi512_pd(_mm512_alignr_epi64::<$e>(
                _mm512_castpd_si512(v[$e + 1]),
                _mm512_castpd_si512(v[$e]),
            ))
        };
    }
    let rows = [
        v[0],
        align!(1),
        align!(2),
        align!(3),
        align!(4),
        align!(5),
        align!(6),
        align!(7),
    ];
    let mut last = v[1];
    for e in 1..8 {
        last = _mm512_mask_blend_pd(1 << e, last, v[e + 1]);
    }
    let f = transpose8(rows);
    [f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], last]
}

/// The transpose of eight rows of eight: unpacking pairs of rows, then pairs of 128-bit
/// and of 256-bit blocks (24 shuffles).
#[target_feature(enable = "avx512f")]
#[inline]
fn transpose8(r: [__m512d; 8]) -> [__m512d; 8] {
    let a: [__m512d; 8] = core::array::from_fn(|i| {
        let (x, y) = (r[i / 2 * 2], r[i / 2 * 2 + 1]);
        if i % 2 == 0 {
            _mm512_unpacklo_pd(x, y)
        } else {
            _mm512_unpackhi_pd(x, y)
        }
    });
    // Lanes 2j, 2j + 1 of a[2i + h] hold entries 2j + h of rows 2i, 2i + 1.
    const EVEN: i32 = 0b10_00_10_00;
    const ODD: i32 = 0b11_01_11_01;
    let b = [
        _mm512_shuffle_f64x2::<EVEN>(a[0], a[2]),
        _mm512_shuffle_f64x2::<EVEN>(a[1], a[3]),
        _mm512_shuffle_f64x2::<ODD>(a[0], a[2]),
        _mm512_shuffle_f64x2::<ODD>(a[1], a[3]),
        _mm512_shuffle_f64x2::<EVEN>(a[4], a[6]),
        _mm512_shuffle_f64x2::<EVEN>(a[5], a[7]),
        _mm512_shuffle_f64x2::<ODD>(a[4], a[6]),
        _mm512_shuffle_f64x2::<ODD>(a[5], a[7]),
    ];
    [
        _mm512_shuffle_f64x2::<EVEN>(b[0], b[4]),
        _mm512_shuffle_f64x2::<EVEN>(b[1], b[5]),
        _mm512_shuffle_f64x2::<EVEN>(b[2], b[6]),
        _mm512_shuffle_f64x2::<EVEN>(b[3], b[7]),
        _mm512_shuffle_f64x2::<ODD>(b[0], b[4]),
        _mm512_shuffle_f64x2::<ODD>(b[1], b[5]),
        _mm512_shuffle_f64x2::<ODD>(b[2], b[6]),
        _mm512_shuffle_f64x2::<ODD>(b[3], b[7]),
    ]
}

/// Writes four field vectors (lane `e` of field `j`: entry `j` of element `e`) as eight
/// consecutive elements of four (32 values at `p`).
///
/// # Safety
/// `p` must point at 32 writable values; the processor must have AVX-512F.
#[target_feature(enable = "avx512f")]
#[inline]
unsafe fn store4(f: [__m512d; 4], p: *mut f64) {
    // Pairs (entries 0, 1 and 2, 3) of the even elements and of the odd ones …
    let a = [
        _mm512_unpacklo_pd(f[0], f[1]),
        _mm512_unpackhi_pd(f[0], f[1]),
        _mm512_unpacklo_pd(f[2], f[3]),
        _mm512_unpackhi_pd(f[2], f[3]),
    ];
    // … the two pairs of each element side by side (elements 0, 2; 4, 6; 1, 3; 5, 7) …
    let lo = _mm512_set_epi64(11, 10, 3, 2, 9, 8, 1, 0);
    let hi = _mm512_set_epi64(15, 14, 7, 6, 13, 12, 5, 4);
    let e02 = _mm512_permutex2var_pd(a[0], lo, a[2]);
    let e46 = _mm512_permutex2var_pd(a[0], hi, a[2]);
    let e13 = _mm512_permutex2var_pd(a[1], lo, a[3]);
    let e57 = _mm512_permutex2var_pd(a[1], hi, a[3]);
    // … and the elements in order, two a register.
    let o = [
        _mm512_shuffle_f64x2::<0b01_00_01_00>(e02, e13),
        _mm512_shuffle_f64x2::<0b11_10_11_10>(e02, e13),
        _mm512_shuffle_f64x2::<0b01_00_01_00>(e46, e57),
        _mm512_shuffle_f64x2::<0b11_10_11_10>(e46, e57),
    ];
    for (i, v) in o.into_iter().enumerate() {
        // SAFETY: the caller passes 32 writable values.
        unsafe { _mm512_storeu_pd(p.add(8 * i), v) };
    }
}

/// The unit quaternion of each rotation matrix (as the scalar kernel `quat_from_matrix`),
/// eight at a time through [`fields9`], the lane kernel over the eight lanes (vectorized by
/// LLVM in this function) and [`store4`]; the last few through the scalar kernel.
///
/// # Safety
/// The processor must have AVX-512F. `input` and `out` have one length.
#[target_feature(enable = "avx512f")]
#[inline]
pub(super) unsafe fn quat_from_matrix(input: &[[f64; 9]], out: &mut [[f64; 4]]) {
    let (ins, in_rest) = input.as_chunks::<8>();
    let (outs, out_rest) = out.as_chunks_mut::<8>();
    for (x, o) in ins.iter().zip(outs) {
        // SAFETY: eight matrices are 72 values, eight quaternions 32.
        let f = unsafe { fields9(x.as_ptr().cast::<f64>()) };
        let mut m = [[0.0; 8]; 9];
        for (m, f) in m.iter_mut().zip(f) {
            // SAFETY: eight values.
            unsafe { _mm512_storeu_pd(m.as_mut_ptr(), f) };
        }
        let mut q = [[0.0; 8]; 4];
        for e in 0..8 {
            let r = k::quat_from_matrix_lanes::<f64>(&core::array::from_fn(|j| m[j][e]));
            for j in 0..4 {
                q[j][e] = r[j];
            }
        }
        // SAFETY: eight values each; 32 writable values at `o`.
        unsafe {
            let q = q.map(|q| _mm512_loadu_pd(q.as_ptr()));
            store4(q, o.as_mut_ptr().cast::<f64>());
        }
    }
    for (x, o) in in_rest.iter().zip(out_rest) {
        *o = k::quat_from_matrix(x);
    }
}
