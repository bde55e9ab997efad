//! The entire functions cos √x and sin √x/√x for f64 (Real::cos_sqrt, Real::sinc_sqrt),
//! which the exponentials of rotations are made of: for 0 ≤ x < 2.2 — every rotation up to
//! 170° in the quaternion exponential, where x = θ²/4 — they are two polynomials in x
//! itself, with no square root, no range reduction, no division and no library call; above,
//! √x and the library's sine and cosine. sin √x/√x = 1 + x·S(x) and cos √x = 1 − x/2 +
//! x²·C(x), the cosine's 1 − x/2 carrying its own rounding error forward; x is exact where a
//! square r² would be rounded, so they are more accurate than the library through √x (within
//! 2 ulp of it, tested at a million points in `tests/stumpff.rs`; the quaternion exponential
//! within 2 ulp of an mpmath reference in `tests/explog.rs`).
//!
//! The coefficients were fitted in 60-digit arithmetic (mpmath's `chebyfit`, 8 terms, of
//! (sin √t/√t − 1)/t and (cos √t − 1 + t/2)/t² on [0, (π/2)²·(1 + 1e-6)]; fit errors 3.4e-19
//! and 1.7e-20, below 1e-18 of the values once multiplied by t and t²).

/// sin √t/√t = 1 + t·S(t), highest degree first.
const S: [f64; 8] = [
    2.731444688085806e-15,
    -7.643970290470771e-13,
    1.6058977312265895e-10,
    -2.5052107616993125e-08,
    2.755731921916321e-06,
    -0.00019841269841254974,
    0.008333333333333316,
    -0.16666666666666666,
];
/// cos √t = 1 − t/2 + t²·C(t), highest degree first.
const C: [f64; 8] = [
    -1.5218637973736607e-16,
    4.777877922073926e-14,
    -1.1470712272650119e-11,
    2.0876756602873932e-09,
    -2.755731922156955e-07,
    2.480158730157985e-05,
    -0.001388888888888888,
    0.041666666666666664,
];

/// A degree-7 polynomial, highest degree first, by Estrin's scheme (four independent pairs).
#[inline(always)]
fn poly7(p: &[f64; 8], t: f64) -> f64 {
    let t2 = t * t;
    let t4 = t2 * t2;
    ((p[0] * t + p[1]) * t2 + (p[2] * t + p[3])) * t4 + ((p[4] * t + p[5]) * t2 + (p[6] * t + p[7]))
}

/// Below this, cos √x and sin √x/√x are the polynomials themselves: 2.2, θ < 2.97 (170°) in
/// the quaternion exponential's x = θ²/4. The fit holds to (π/2)², but between 2.2 and
/// (π/2)² the rounding of the evaluation reached 3 ulp of sin √x/√x in `tests/explog.rs`,
/// where the library through √x stays within 2.
const X_POLY: f64 = 2.2;

/// `(cos √x, sin √x/√x)`: for 0 ≤ x < 2.2 the two polynomials at t = x itself, above it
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
        let c = w + (((1.0 - w) - half) + x * x * poly7(&C, x));
        let s = 1.0 + x * poly7(&S, x);
        (c, s)
    } else if x >= X_POLY {
        let r = x.sqrt();
        let (s, c) = trig(r);
        (c, s / r)
    } else {
        library(x)
    }
}
