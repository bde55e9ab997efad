//! atan(√x/(1 + y))/√x for f64 (`Lanes::atan1p_sqrt`), which the logarithm of a unit
//! quaternion is made of: with s ≥ 0 and v its vector part, tan(θ/4) = |v|/(1 + s), so
//! ω = 4·atan1p_sqrt(|v|², s)·v — one division, no square root, no branch at θ = 0 and no
//! octant (the quarter angle is in [0, π/4]).
//!
//! With r = 1/(1 + y) and u = x·r² (in [0, 1] for a unit quaternion),
//! atan1p_sqrt(x, y) = r·g(u), g(u) = atan √u/√u = 1 + G(u − ½), G a degree-20 polynomial
//! centred in the domain, where its terms are well conditioned (Σ|cₖ||u − ½|ᵏ is 0.26 against
//! |G| up to 0.21; in powers of u itself, 1.36). 1/(1 + y) is compensated: the sum's error
//! dl = (1 + y) − d and the division's residual 1 − r·d are both exact (the residual from
//! 26-bit halves of r and d, Dekker's product without a fused multiply-add, which the
//! baseline x86-64 lacks), and the correction they make is added with the polynomial's part
//! before the final rounding — uncompensated, the logarithm reached 3 ulp of |ω| in
//! `tests/explog.rs`. Within 2 ulp of an mpmath reference (`tests/atan1p.rs`; u's own
//! rounding, three products, moves the result by up to half an ulp near u = 1). Outside
//! 0 ≤ y ≤ 1, 0 ≤ u < 65/64, and for NaN, the library's atan2 (atanh for x < 0).
//!
//! The coefficients were fitted in 60-digit arithmetic (mpmath's `chebyfit`, 21 terms, of
//! atan √(w + ½)/√(w + ½) − 1 on [−½, 65/64 − ½]; fit error 6.8e-18).

/// atan √u/√u − 1 = G(u − ½), highest degree first.
const G: [f64; 21] = [
    1.152116473340584e-05,
    -2.000733634764383e-05,
    1.6079120227417353e-05,
    -2.3212039858077607e-05,
    4.589773139198733e-05,
    -7.440974042388294e-05,
    0.00011627995065835873,
    -0.00018680555205950224,
    0.00030285046214144796,
    -0.0004931612980131429,
    0.0008088248202934268,
    -0.0013384048705578613,
    0.0022387040524083283,
    -0.003795205231368943,
    0.0065456999210458736,
    -0.011551426785177612,
    0.021049375193897865,
    -0.04024690928200787,
    0.08340740482843371,
    -0.20375308470043635,
    -0.1295802486328968,
];

/// The polynomial's domain in u: [0, U_MAX).
const U_MAX: f64 = 65.0 / 64.0;

/// G(t) by Estrin's scheme: ten independent pairs, then four levels.
#[inline(always)]
fn g(t: f64) -> f64 {
    // c_k = G[20 − k], the coefficient of t^k.
    let pair = |k: usize| G[20 - k] + G[19 - k] * t;
    let t2 = t * t;
    let t4 = t2 * t2;
    let t8 = t4 * t4;
    let r = |k: usize| pair(k) + pair(k + 2) * t2;
    let s0 = r(0) + r(4) * t4;
    let s1 = r(8) + r(12) * t4;
    let s2 = r(16) + G[0] * t4;
    (s0 + s1 * t8) + s2 * (t8 * t8)
}

/// a = hi + lo exactly, hi the leading 26 significant bits (the low 27 bits of the
/// significand cleared) and lo the rest (at most 27 bits): the products of parts are exact
/// but for lo·lo, whose rounding (2⁻¹⁰⁷ here) the residual does not feel.
#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    let hi = f64::from_bits(a.to_bits() & !((1 << 27) - 1));
    (hi, a - hi)
}

/// 1 + y, r = 1/(1 + y) and u = x·r²: what decides the domain.
#[inline(always)]
fn reduce(x: f64, y: f64) -> (f64, f64, f64) {
    let d = 1.0 + y;
    let r = 1.0 / d;
    (d, r, x * (r * r))
}

/// Whether (y, u) is in the polynomial's domain: one unsigned comparison each (the bits of
/// non-negative floats are ordered, and a negative number or NaN compares above).
#[inline(always)]
fn within(y: f64, u: f64) -> bool {
    (y.to_bits() <= 1f64.to_bits()) & (u.to_bits() < U_MAX.to_bits())
}

/// The polynomial's value from [`reduce`]'s (d, r, u), in the domain.
#[inline(always)]
fn polynomial(y: f64, d: f64, r: f64, u: f64) -> f64 {
    let dl = (1.0 - d) + y;
    let (rh, rl) = split(r);
    let (dh, dd) = split(d);
    let e = (((1.0 - rh * dh) - rh * dd) - rl * dh) - rl * dd;
    // r·(1 + G) = r + (r·(e − r·dl) + r·G): the correction of r and the polynomial's
    // part, both small, summed before the one rounding that matters. u − ½ is exact for
    // u ≥ ¼ (Sterbenz), and its rounding below moves G by under 2e-17.
    r + (r * (e - r * dl) + r * g(u - 0.5))
}

/// atan(√x/(1 + y))/√x: the polynomial where 0 ≤ y ≤ 1 and 0 ≤ u = x/(1 + y)² < 65/64, else
/// `library`.
#[inline(always)]
pub(crate) fn atan1p_sqrt(x: f64, y: f64, library: fn(f64, f64) -> f64) -> f64 {
    let (d, r, u) = reduce(x, y);
    if within(y, u) {
        polynomial(y, d, r, u)
    } else {
        library(x, y)
    }
}

/// [`atan1p_sqrt`] of four lanes, the polynomial in every lane without a branch, and
/// `scalar` (the f64 function itself) for all four where one is outside the domain: each
/// lane's bits are the scalar function's.
#[inline(always)]
pub(crate) fn atan1p_sqrt4(x: [f64; 4], y: [f64; 4], scalar: fn(f64, f64) -> f64) -> [f64; 4] {
    let lane = |i: usize| {
        let (d, r, u) = reduce(x[i], y[i]);
        (polynomial(y[i], d, r, u), within(y[i], u))
    };
    // Spelled out, and computed before the branch (as `sincos::sin_cos4`).
    let v = [lane(0), lane(1), lane(2), lane(3)];
    if v[0].1 & v[1].1 & v[2].1 & v[3].1 {
        [v[0].0, v[1].0, v[2].0, v[3].0]
    } else {
        [
            scalar(x[0], y[0]),
            scalar(x[1], y[1]),
            scalar(x[2], y[2]),
            scalar(x[3], y[3]),
        ]
    }
}
