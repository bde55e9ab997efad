//! `atan2` for f64 without the library call: the smaller magnitude over the larger, reduced
//! to one of five sectors of [0, π/4] centred at kπ/16 (centre atan(tan(kπ/16)) held in two
//! parts; the reduction (n − t·d)/(d + t·n) needs the one division only), a degree-5
//! Chebyshev fit of atan on |r| ≤ tan(π/32) (truncation error 2.5e-20), then the octant and
//! the sign. Zeros, infinities and NaN go to the library's atan2. Within 1 ulp of the
//! library's result (tested at millions of points, `tests/atan2.rs`), and faster: it is what
//! makes `tr2rpy`, three atan2, fast.
//!
//! The coefficients were fitted in 60-digit arithmetic (mpmath's `chebyfit` of
//! (atan √t/√t − 1)/t on [0, tan²(π/32)·(1 + 1e-6)]).

/// Sector bounds tan((2k+1)π/32), k = 0 … 3.
const BOUND: [f64; 4] = [
    0.09849140335716425,
    0.3033466836073424,
    0.5345111359507917,
    0.8206787908286604,
];
/// tan(kπ/16), rounded.
const TAN_C: [f64; 5] = [
    0.0,
    0.198912367379658,
    0.41421356237309503,
    0.6681786379192989,
    1.0,
];
/// atan(TAN_C) = HI + LO.
const HI: [f64; 5] = [
    0.0,
    0.19634954084936207,
    core::f64::consts::FRAC_PI_8,
    0.5890486225480862,
    core::f64::consts::FRAC_PI_4,
];
const LO: [f64; 5] = [
    0.0,
    6.846802412842648e-18,
    3.060132146563891e-18,
    -5.412106055318847e-18,
    3.061616997868383e-17,
];
/// atan(r) = r + r·t·P(t), t = r², P highest degree first.
const P: [f64; 6] = [
    0.07501369451608236,
    -0.09088836133974702,
    0.1111110070960224,
    -0.14285714262095756,
    0.19999999999980375,
    -0.3333333333333333,
];
const OFF_HI: [f64; 2] = [0.0, core::f64::consts::FRAC_PI_2];
const OFF_LO: [f64; 2] = [0.0, 6.123233995736766e-17];
const PI_OFF_HI: [f64; 2] = [0.0, core::f64::consts::PI];
const PI_OFF_LO: [f64; 2] = [0.0, 1.2246467991473532e-16];
const SGN: [f64; 2] = [1.0, -1.0];

const SIGN: u64 = 1 << 63;

#[inline(always)]
fn abs(x: f64) -> f64 {
    f64::from_bits(x.to_bits() & !SIGN)
}

/// `atan2(y, x)` in (−π, π], falling back to `library` for zeros, infinities and NaN.
#[inline]
pub(crate) fn atan2(y: f64, x: f64, library: fn(f64, f64) -> f64) -> f64 {
    let (ax, ay) = (abs(x), abs(y));
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    // The library for a zero, infinite or NaN larger magnitude, by one unsigned comparison
    // of its bits (den is non-negative: its bits minus one are below those of ∞ minus one
    // exactly when it is positive and finite). A NaN num (with a finite den) makes NaN below.
    if den.to_bits().wrapping_sub(1) >= f64::INFINITY.to_bits() - 1 {
        return library(y, x);
    }
    let k = (num > BOUND[0] * den) as usize
        + (num > BOUND[1] * den) as usize
        + (num > BOUND[2] * den) as usize
        + (num > BOUND[3] * den) as usize;
    let tc = TAN_C[k];
    let r = (num - tc * den) / (den + tc * num);
    let t = r * r;
    // Estrin's scheme: three independent pairs, then two levels.
    let t2 = t * t;
    let p = ((P[0] * t + P[1]) * t2 + (P[2] * t + P[3])) * t2 + (P[4] * t + P[5]);
    let ang = HI[k] + (LO[k] + (r + r * t * p));
    // The octant without branches (random signs would mispredict): ang or π/2 − ang, then
    // ang or π − ang, each constant in two parts.
    let (sw, neg) = (swap as usize, (x.to_bits() >> 63) as usize);
    let ang = (OFF_HI[sw] + SGN[sw] * ang) + OFF_LO[sw];
    let ang = (PI_OFF_HI[neg] + SGN[neg] * ang) + PI_OFF_LO[neg];
    f64::from_bits(ang.to_bits() | (y.to_bits() & SIGN))
}

/// The bits of `a` where `m` is all ones, of `b` where it is zero.
#[inline(always)]
fn pick(m: u64, a: f64, b: f64) -> f64 {
    f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
}

/// All ones if `c`, else zero.
#[inline(always)]
fn mask(c: bool) -> u64 {
    0u64.wrapping_sub(c as u64)
}

/// One lane of [`atan2_4`]: [`atan2`]'s operations past its fallback, each table read and
/// each choice a select of bits instead of an index or a branch (the same constants, so the
/// same result), and whether the lane is one [`atan2`] hands to the library.
#[inline(always)]
fn lane(y: f64, x: f64) -> (f64, bool) {
    let (ax, ay) = (abs(x), abs(y));
    let sw = mask(ay > ax);
    let (num, den) = (pick(sw, ax, ay), pick(sw, ay, ax));
    let special = den.to_bits().wrapping_sub(1) >= f64::INFINITY.to_bits() - 1;
    let g: [u64; 4] = core::array::from_fn(|i| mask(num > BOUND[i] * den));
    // T[k], k the number of bounds exceeded: the comparisons hold for a prefix of the
    // bounds (each product is rounded monotonically), so the highest that holds decides.
    let table = |t: &[f64; 5]| {
        pick(
            g[3],
            t[4],
            pick(g[2], t[3], pick(g[1], t[2], pick(g[0], t[1], t[0]))),
        )
    };
    let tc = table(&TAN_C);
    let r = (num - tc * den) / (den + tc * num);
    let t = r * r;
    let t2 = t * t;
    let p = ((P[0] * t + P[1]) * t2 + (P[2] * t + P[3])) * t2 + (P[4] * t + P[5]);
    let ang = table(&HI) + (table(&LO) + (r + r * t * p));
    let neg = 0u64.wrapping_sub(x.to_bits() >> 63);
    let ang = (pick(sw, OFF_HI[1], OFF_HI[0]) + pick(sw, SGN[1], SGN[0]) * ang)
        + pick(sw, OFF_LO[1], OFF_LO[0]);
    let ang = (pick(neg, PI_OFF_HI[1], PI_OFF_HI[0]) + pick(neg, SGN[1], SGN[0]) * ang)
        + pick(neg, PI_OFF_LO[1], PI_OFF_LO[0]);
    (
        f64::from_bits(ang.to_bits() | (y.to_bits() & SIGN)),
        special,
    )
}

/// [`atan2`] of four lanes without a branch a lane, and `scalar` (the f64 function itself)
/// for all four where one is a zero, an infinity or NaN: each lane's bits are the scalar
/// function's.
#[inline(always)]
pub(crate) fn atan2_4(y: [f64; 4], x: [f64; 4], scalar: fn(f64, f64) -> f64) -> [f64; 4] {
    // Spelled out, and computed before the branch (as `sincos::sin_cos4`).
    let v = [
        lane(y[0], x[0]),
        lane(y[1], x[1]),
        lane(y[2], x[2]),
        lane(y[3], x[3]),
    ];
    if v[0].1 | v[1].1 | v[2].1 | v[3].1 {
        core::array::from_fn(|i| scalar(y[i], x[i]))
    } else {
        [v[0].0, v[1].0, v[2].0, v[3].0]
    }
}
