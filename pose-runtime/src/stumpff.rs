//! The entire functions cos √x and sin √x/√x for f64 (Lanes::cos_sqrt, Lanes::sinc_sqrt),
//! which the exponentials of rotations are made of: for 0 ≤ x < 5.6 — every rotation up to
//! 3π/2 in the quaternion exponential, where x = θ²/4 — they are polynomials in x itself,
//! with no square root, no range reduction, no division and no library call; above, √x and
//! the library's sine and cosine. Two ranges, [0, 2.2) and [2.2, 5.6), each with its pair of
//! polynomials about its centre (0 and 3.875): the second took the library's sin and cos
//! out of the larger angles (4,096 exponentials of |ω| up to 4.5: 1.65× → 2.0× nalgebra; a
//! million: 1.5× → 2.0×). On the first, sin √x/√x = 1 + x·S(x) and cos √x = 1 − x/2 + x²·C(x), the
//! cosine's 1 − x/2 carrying its own rounding error forward; x is exact where a square r²
//! would be rounded, so they are more accurate than the library through √x (within 2 ulp of
//! it, tested at a million points of each range in `tests/stumpff.rs`; the quaternion
//! exponential within 2 ulp of an mpmath reference in `tests/explog.rs`).
//!
//! The coefficients were fitted in 60-digit arithmetic (mpmath's `chebyfit`): on the first
//! range, 8 terms of (sin √t/√t − 1)/t and (cos √t − 1 + t/2)/t² on [0, (π/2)²·(1 + 1e-6)]
//! (fit errors 3.4e-19 and 1.7e-20, below 1e-18 of the values once multiplied by t and t²);
//! on the second, 10 terms of sin √x/√x and cos √x in t = x − 3.875 on [2.2, 5.6] (fit errors
//! 7.1e-21 and 1.5e-19).

/// sin √x/√x = 1 + x·S0(x) on [0, 2.2), highest degree first.
const S0: [f64; 8] = [
    2.731444688085806e-15,
    -7.643970290470771e-13,
    1.6058977312265895e-10,
    -2.5052107616993125e-08,
    2.755731921916321e-06,
    -0.00019841269841254974,
    0.008333333333333316,
    -0.16666666666666666,
];
/// sin √x/√x = S1_A + t·S1(t) on [2.2, 5.6), t = x − 3.875.
const S1: [f64; 9] = [
    -7.489081821721159e-18,
    2.537753258587315e-15,
    -6.818711612803998e-13,
    1.409902807526107e-10,
    -2.155058573873327e-08,
    2.3050039505646416e-06,
    -0.00015927960286160768,
    0.006261012585382561,
    -0.1104072486415217,
];
const S1_A: f64 = 0.4683521017022708;
/// cos √x = A₀ + A₁·t + t²·C(t), highest degree first: on [0, 2.2) A₀ = 1, A₁ = −½.
const C: [[f64; 8]; 2] = [
    [
        -1.5218637973736607e-16,
        4.777877922073926e-14,
        -1.1470712272650119e-11,
        2.0876756602873932e-09,
        -2.755731922156955e-07,
        2.480158730157985e-05,
        -0.001388888888888888,
        0.041666666666666664,
    ],
    [
        -1.4089136665154818e-16,
        4.261964218217354e-14,
        -1.0070734888357423e-11,
        1.7958821381018976e-09,
        -2.3050039505542193e-07,
        1.9909950357707957e-05,
        -0.0010435020975637609,
        0.027601812160380424,
    ],
];
const C_A0: [f64; 2] = [1.0, -0.3873040752695224];
const C_A1: [f64; 2] = [-0.5, -0.2341760508511354];
/// Each range's centre: t = x − CENTRE is exact (0, or Sterbenz's lemma on [2.2, 5.6)).
const CENTRE: [f64; 2] = [0.0, 3.875];

/// A degree-7 polynomial, highest degree first, by Estrin's scheme (four independent pairs).
#[inline(always)]
fn poly7(p: &[f64; 8], t: f64) -> f64 {
    let t2 = t * t;
    let t4 = t2 * t2;
    ((p[0] * t + p[1]) * t2 + (p[2] * t + p[3])) * t4 + ((p[4] * t + p[5]) * t2 + (p[6] * t + p[7]))
}

/// A degree-8 polynomial, highest degree first: t·(degree 7) + the constant.
#[inline(always)]
fn poly8(p: &[f64; 9], t: f64) -> f64 {
    let t2 = t * t;
    let t4 = t2 * t2;
    let lo = (p[5] * t + p[6]) * t2 + (p[7] * t + p[8]);
    let hi = ((p[0] * t + p[1]) * t2 + (p[2] * t + p[3])) * t + p[4];
    hi * t4 + lo
}

/// Below this, cos √x and sin √x/√x come from the first range's polynomials (θ < 2.97, 170°,
/// in the quaternion exponential's x = θ²/4); from here to [`X_MAX`] the second's. (The
/// first's fit holds to (π/2)², but between 2.2 and (π/2)² its rounding reached 3 ulp of
/// sin √x/√x in `tests/explog.rs`.)
const X_SPLIT: f64 = 2.2;

/// The polynomials' end: 5.6, θ < 4.73 (3π/2) in the quaternion exponential.
const X_MAX: f64 = 5.6;

/// The pair from range `k`'s polynomials (a constant `k` once inlined: the coefficients are
/// immediate, not loaded through an index, which measured 5.3 → 9.3 ns an exponential).
#[inline(always)]
fn range(k: usize, x: f64) -> (f64, f64) {
    let t = x - CENTRE[k];
    // A₀ + A₁t carried with its rounding error (exact on [0, 2) where A₁t = −t/2).
    let h = C_A1[k] * t;
    let w = C_A0[k] + h;
    let c = w + (((C_A0[k] - w) + h) + t * t * poly7(&C[k], t));
    let s = if k == 0 {
        1.0 + t * poly7(&S0, t)
    } else {
        S1_A + t * poly8(&S1, t)
    };
    (c, s)
}

/// `(cos √x, sin √x/√x)`: for 0 ≤ x < 5.6 a polynomial pair in x itself, by x's range; above,
/// `trig`
/// (the library's sine and cosine) of √x, and for x < 0 (where the fits do not hold) or NaN
/// `library` (cosh and sinh).
#[inline(always)]
pub(crate) fn cos_sinc_sqrt(
    x: f64,
    trig: fn(f64) -> (f64, f64),
    library: fn(f64) -> (f64, f64),
) -> (f64, f64) {
    if (0.0..X_SPLIT).contains(&x) {
        range(0, x)
    } else if (X_SPLIT..X_MAX).contains(&x) {
        range(1, x)
    } else if x >= X_MAX {
        let r = crate::lanes::Lanes::sqrt(x);
        let (s, c) = trig(r);
        (c, s / r)
    } else {
        library(x)
    }
}

/// [`cos_sinc_sqrt`] of four lanes: both ranges' polynomials in every lane, one kept by a
/// select of bits (no branch a lane), and `scalar` (the f64 function itself) for all four
/// where one is outside [0, 5.6) — so each lane's bits are the scalar function's.
#[inline(always)]
pub(crate) fn cos_sinc_sqrt4(x: [f64; 4], scalar: fn(f64) -> (f64, f64)) -> ([f64; 4], [f64; 4]) {
    let lane = |i: usize| {
        let (c0, s0) = range(0, x[i]);
        let (c1, s1) = range(1, x[i]);
        let m = 0u64.wrapping_sub((x[i] < X_SPLIT) as u64);
        let pick = |a: f64, b: f64| f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m));
        (pick(c0, c1), pick(s0, s1))
    };
    let within = |i: usize| (x[i] >= 0.0) & (x[i] < X_MAX);
    // Spelled out, and computed before the branch (as `sincos::sin_cos4`).
    let mut r = [lane(0), lane(1), lane(2), lane(3)];
    if !(within(0) & within(1) & within(2) & within(3)) {
        r = [scalar(x[0]), scalar(x[1]), scalar(x[2]), scalar(x[3])];
    }
    (
        [r[0].0, r[1].0, r[2].0, r[3].0],
        [r[0].1, r[1].1, r[2].1, r[3].1],
    )
}
