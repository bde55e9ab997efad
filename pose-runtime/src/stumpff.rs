//! The entire functions cos √x and sin √x/√x for f64 (Real::cos_sqrt, Real::sinc_sqrt),
//! which the exponentials of rotations are made of: for 0 ≤ x < (π/4)² — a rotation of up to
//! 90° in the quaternion exponential, where x = θ²/4 — they are two polynomials in x itself,
//! with no square root, no range reduction, no division and no library call; above, √x and
//! the library's sine and cosine. The polynomials are those of a sine and cosine kernel on
//! |r| ≤ π/4 at t = r² = x: sin r/r = 1 + t·S(t) and cos r = 1 − t/2 + t²·C(t), the cosine's
//! 1 − t/2 carrying its own rounding error forward; x is exact where r² would be rounded, so
//! they are more accurate than the library through √x (within 2 ulp of it, tested at a
//! million points in `tests/sincos.rs`; the quaternion exponential within 2 ulp of an mpmath
//! reference in `tests/explog.rs`).
//!
//! The coefficients were fitted in 60-digit arithmetic (mpmath's `chebyfit` of
//! (sin √t/√t − 1)/t and (cos √t − 1 + t/2)/t² on [0, (π/4)²·(1 + 1e-6)]; fit errors 2.0e-17
//! and 1.3e-18).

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

/// Below this, cos √x and sin √x/√x are the polynomials themselves: (π/4)².
const X_POLY: f64 = 0.6168502750680849;

/// `(cos √x, sin √x/√x)`: for 0 ≤ x < (π/4)² the two polynomials at t = x itself, above it
/// `trig` (the library's sine and cosine) of √x, and for x < 0 (where the fits do not hold)
/// or NaN `library` (cosh and sinh).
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
        let (s, c) = trig(r);
        (c, s / r)
    } else {
        library(x)
    }
}
