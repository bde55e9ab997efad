//! sin and cos of four f64 lanes at once, branch-free, for the lane kernels
//! (`Lanes::sin`/`Lanes::cos` of [`crate::lanes::F64x4`]): the library's sin and cos are one
//! value at a time, three `sincos` calls a rotation from (roll, pitch, yaw) — the whole cost
//! of the conversion (Eq. 2.15), for nalgebra as for pose's scalar kernel.
//!
//! The argument is reduced by x − n·π/2 with n = round(2x/π) and π/2 in three 33-bit pieces
//! and a tail (Cody and Waite's reduction as fdlibm's `__ieee754_rem_pio2` does it for
//! |x| < 2¹⁹·π/2, every round taken instead of branching on the cancellation: each product
//! n·pᵢ is exact, each difference's error kept by Dekker's fast two-sum), to y₀ + y₁ with
//! |y₀| ≤ π/4; then fdlibm's kernels `__kernel_sin`/`__kernel_cos` (degree-13 and -14
//! polynomials with the tail's first-order term, evaluated in Estrin's order) and the
//! quadrant n mod 4 as selects. Every
//! operation is IEEE per lane (no fused multiply-add), so a lane's result does not depend on
//! the other lanes or on the vector width. Beyond 2¹⁹·π/2, and for infinities and NaN, the
//! four lanes take the library's functions instead. Within 1 ulp of the library's sin and
//! cos (`tests/sincos.rs`: 200,000 arguments up to the limit, multiples of π/2 among them).

/// Beyond this |x| (2¹⁹·π/2) the lanes take the library's sin and cos: where n·pᵢ stops being
/// exact.
pub(crate) const LIMIT: f64 = 823_549.664_582_642_7;

/// The sign bit.
const SIGN: u64 = 1 << 63;
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;
/// 1.5·2⁵²: x + M − M rounds x to an integer (ties to even) for |x| < 2⁵¹.
const ROUND: f64 = 6_755_399_441_055_744.0;
/// π/2 = P1 + P2 + P3 + P3T; P1, P2, P3 have 33 significant bits (fdlibm's pio2_1, pio2_2,
/// pio2_3, pio2_3t).
const P1: f64 = 1.570_796_326_734_125_6;
const P2: f64 = 6.077_100_506_303_966e-11;
const P3: f64 = 2.022_266_248_711_166_5e-21;
const P3T: f64 = 8.478_427_660_368_9e-32;

// fdlibm's k_sin.c and k_cos.c (FreeBSD msun) coefficients.
const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_006_8e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;
const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// a − b as a rounded difference and its error (Dekker's fast two-sum: exact where
/// |a| ≥ |b|, and where the difference is exact, as in the reduction's cancellations).
#[inline(always)]
fn fast_diff(a: f64, b: f64) -> (f64, f64) {
    let s = a - b;
    (s, (a - s) - b)
}

/// (sin x, cos x) of one lane, for |x| ≤ [`LIMIT`]: straight-line, so four of them side by
/// side are one vector computation.
#[inline(always)]
fn lane(x: f64) -> (f64, f64) {
    let t = x * TWO_OVER_PI + ROUND;
    let n = t - ROUND;
    // x − n·P1 is exact (n·P1 is, and within a factor 2 of x when n ≠ 0).
    let r0 = x - n * P1;
    let (r1, e1) = fast_diff(r0, n * P2);
    let (r2, e2) = fast_diff(r1, n * P3);
    // The kernels take the head and a tail of the reduced argument unnormalised (the tail
    // is within an ulp of the head, and enters them to first order): y₀ = r2 right after
    // the last difference, so that the polynomials start nine cycles sooner — a lane's
    // chain of dependent operations, not the count, bounds a batch's pace.
    let (y0, y1) = (r2, (e1 + e2) - n * P3T);
    // __kernel_sin(y0, y1, 1) and __kernel_cos(y0, y1), their polynomials in Estrin's
    // order rather than Horner's: a shorter chain of dependent operations, which bounds
    // a batch's pace (a reduction and both polynomials are over 100 operations a lane).
    let z = y0 * y0;
    let w = z * z;
    let v = z * y0;
    let r = (S2 + z * S3) + w * ((S4 + z * S5) + w * S6);
    let s = y0 - ((z * (0.5 * y1 - v * r) - y1) - v * S1);
    let r = z * ((C1 + z * C2) + w * C3) + (w * w) * ((C4 + z * C5) + w * C6);
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (((1.0 - w) - hz) + (z * r - y0 * y1));
    // The quadrant n mod 4 is t's last two bits (t = n + 1.5·2⁵² holds n in its low bits,
    // 2⁵¹ ≡ 0 mod 4): bit 0 swaps sin and cos, bit 1 of n (of n + 1) negates sin (cos).
    // Bit operations only (SSE2 has no 64-bit compare): the swap by an xor under a mask.
    let q = t.to_bits();
    let (sb, cb) = (s.to_bits(), c.to_bits());
    let d = (sb ^ cb) & 0u64.wrapping_sub(q & 1);
    let sv = f64::from_bits(sb ^ d ^ ((q << 62) & SIGN));
    let cv = f64::from_bits(cb ^ d ^ ((q.wrapping_add(1) << 62) & SIGN));
    (sv, cv)
}

/// (sin, cos) of each of four lanes; `library` for all four where one lies beyond
/// [`LIMIT`] or is not finite.
#[inline(always)]
pub(crate) fn sin_cos4(x: [f64; 4], library: fn(f64) -> (f64, f64)) -> ([f64; 4], [f64; 4]) {
    let within = (x[0].abs() <= LIMIT) & (x[1].abs() <= LIMIT);
    let within = within & (x[2].abs() <= LIMIT) & (x[3].abs() <= LIMIT);
    // Spelled out (`array::map` was left out of line: a call a lane), and the lanes' values
    // computed before the branch for the library's, not in one of its arms: so that a
    // kernel's sin x and cos x, two calls of this function, share one computation.
    let mut r = [lane(x[0]), lane(x[1]), lane(x[2]), lane(x[3])];
    if !within {
        r = [library(x[0]), library(x[1]), library(x[2]), library(x[3])];
    }
    (
        [r[0].0, r[1].0, r[2].0, r[3].0],
        [r[0].1, r[1].1, r[2].1, r[3].1],
    )
}

#[cfg(test)]
mod tests {
    /// The constants are fdlibm's bit for bit.
    #[test]
    fn constants() {
        let bits = [
            (super::P1, 0x3FF921FB54400000u64),
            (super::P2, 0x3DD0B4611A600000),
            (super::P3, 0x3BA3198A2E000000),
            (super::P3T, 0x397B839A252049C1),
            (super::S1, 0xBFC5555555555549),
            (super::S2, 0x3F8111111110F8A6),
            (super::S3, 0xBF2A01A019C161D5),
            (super::S4, 0x3EC71DE357B1FE7D),
            (super::S5, 0xBE5AE5E68A2B9CEB),
            (super::S6, 0x3DE5D93A5ACFD57C),
            (super::C1, 0x3FA555555555554C),
            (super::C2, 0xBF56C16C16C15177),
            (super::C3, 0x3EFA01A019CB1590),
            (super::C4, 0xBE927E4F809C52AD),
            (super::C5, 0x3E21EE9EBDB4B1C4),
            (super::C6, 0xBDA8FAE9BE8838D4),
        ];
        for (i, (v, b)) in bits.iter().enumerate() {
            assert_eq!(v.to_bits(), *b, "constant {i}");
        }
        assert_eq!(super::LIMIT, 524288.0 * core::f64::consts::FRAC_PI_2);
    }
}
