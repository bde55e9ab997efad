//! `sin` and `cos` for f64 without the library call, sharing one reduction: k = round(x·2/π)
//! by the 1.5·2⁵² trick (k mod 4 is in the low bits), r = x − k·π/2 with π/2 in three parts
//! (33 + 33 + 53 bits: the products with the first two are exact, the first subtraction is
//! exact by Sterbenz and the second keeps its rounding error as a tail, so r keeps its
//! relative accuracy even at x within 1e-17 of π/2), then
//! degree-13 and degree-14 polynomials on |r| ≤ π/4 and the quadrant by bit operations (no
//! branch a random angle could mispredict). The cosine's 1 − r²/2 carries its own rounding
//! error forward. |x| ≥ 1e6, infinities and NaN go to the library.
//!
//! Within 1 ulp of the library's result (tested at millions of points, `tests/sincos.rs`).
//! Both functions are `#[inline(always)]`, so a kernel that takes the sine and cosine of the
//! same angle (the exponentials, `rpy2r`) computes the reduction once.
//!
//! The coefficients were fitted in 60-digit arithmetic (mpmath's `chebyfit` of
//! (sin √t/√t − 1)/t and (cos √t − 1 + t/2)/t² on [0, (π/4)²·(1 + 1e-6)]; fit errors 2.0e-17
//! and 1.3e-18).

use core::f64::consts::FRAC_2_PI;
/// π/2 = P1 + P2 + P3: the first 33 bits, the next 33, and the rest rounded.
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487959506e-21;
/// 1.5·2⁵²: adding it rounds to an integer held in the low bits of the mantissa.
const MAGIC: f64 = 6755399441055744.0;
/// Below this, k < 2²⁰ and k·P1, k·P2 are exact.
const LIMIT: f64 = 1.0e6;
/// sin r = r + r·t·S(t), t = r², highest degree first.
const S: [f64; 6] = [
    1.5918129154550544e-10,
    -2.5051131843056034e-08,
    2.7557316102543096e-06,
    -0.00019841269836758557,
    0.008333333333330948,
    -0.16666666666666666,
];
/// cos r = 1 − t/2 + t²·C(t), highest degree first.
const C: [f64; 6] = [
    -1.1382632337741214e-11,
    2.087614626718481e-09,
    -2.755731727172395e-07,
    2.4801587298765676e-05,
    -0.0013888888888887398,
    0.041666666666666664,
];

/// A degree-5 polynomial, highest degree first, by Estrin's scheme (three independent pairs).
#[inline(always)]
fn poly5(p: &[f64; 6], t: f64) -> f64 {
    let t2 = t * t;
    ((p[0] * t + p[1]) * t2 + (p[2] * t + p[3])) * t2 + (p[4] * t + p[5])
}

/// `(sin x, cos x)`, falling back to `library` for |x| ≥ 1e6, infinities and NaN.
#[inline(always)]
pub(crate) fn sin_cos(x: f64, library: fn(f64) -> (f64, f64)) -> (f64, f64) {
    const SIGN: u64 = 1 << 63;
    let ax = f64::from_bits(x.to_bits() & !SIGN);
    // Also NaN, which compares false.
    if ax.partial_cmp(&LIMIT) != Some(core::cmp::Ordering::Less) {
        return library(x);
    }
    // sin is odd and cos even: reduce |x|, then give the sine x's sign.
    let big = ax * FRAC_2_PI + MAGIC;
    let k = big - MAGIC;
    let q = big.to_bits();
    // r + lo = |x| − k·π/2: a and b exact, r = a − b with its rounding error kept (TwoSum).
    let (a, b) = (ax - k * P1, k * P2);
    let r = a - b;
    let bb = r - a;
    let lo = ((a - (r - bb)) - (b + bb)) - k * P3;
    let t = r * r;
    let half = 0.5 * t;
    // sin(r + lo) = sin r + lo·cos r, cos(r + lo) = cos r − lo·sin r, to first order in lo
    // (|lo| reaches 2e-15 at k = 2²⁰ through k·P3, so sin r needs its r³ term).
    let s = r + (r * t * poly5(&S, t) + lo * (1.0 - half));
    let w = 1.0 - half;
    let sl = r * lo * (1.0 - t * (1.0 / 6.0));
    let c = w + (((1.0 - w) - half) + (t * t * poly5(&C, t) - sl));
    // Quadrant k mod 4: (s, c), (c, −s), (−s, −c), (−c, s).
    // The swap by masks: a branch on the quadrant would mispredict on random angles.
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let swap = (q & 1).wrapping_neg();
    let (sn, cs) = ((sb & !swap) | (cb & swap), (cb & !swap) | (sb & swap));
    let sin = f64::from_bits(sn ^ ((q & 2) << 62) ^ (x.to_bits() & SIGN));
    let cos = f64::from_bits(cs ^ (((q + 1) & 2) << 62));
    (sin, cos)
}

/// Below this, cos √x and sin √x/√x are the polynomials themselves: (π/4)².
const X_POLY: f64 = 0.6168502750680849;

/// `(cos √x, sin √x/√x)`: for 0 ≤ x < (π/4)² the two polynomials at t = x itself (no square
/// root, no reduction, no division; x exact, so more accurate than through √x), above it
/// through [`sin_cos`] of √x, and for x < 0 (where the fits do not hold) or NaN `library`
/// (cosh and sinh).
#[inline(always)]
pub(crate) fn cos_sinc_sqrt(
    x: f64,
    trig: fn(f64) -> (f64, f64),
    library: fn(f64) -> (f64, f64),
) -> (f64, f64) {
    if (0.0..X_POLY).contains(&x) {
        let half = 0.5 * x;
        let w = 1.0 - half;
        let c = w + (((1.0 - w) - half) + x * x * poly5(&C, x));
        let s = 1.0 + x * poly5(&S, x);
        (c, s)
    } else if x >= X_POLY {
        let r = x.sqrt();
        let (s, c) = sin_cos(r, trig);
        (c, s / r)
    } else {
        library(x)
    }
}
