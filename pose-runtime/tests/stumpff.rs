//! The kernels' f64 `cos_sqrt` and `sinc_sqrt` (cos √x and sin √x/√x: pose-runtime's own
//! polynomials below 2.2, the library's functions above and below 0) against the library's
//! cos, sin, cosh and sinh through √x: within 2 ulp at a million points from 1e-12 to 100 of
//! both signs (plus what the library's own rounding of √x moves it by), exactly 1 at 0, NaN
//! for NaN.

use pose_runtime::Real;

fn ulp(x: f64) -> f64 {
    let a = x.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// The polynomials below 2.2 against the library through √x corrected for the rounding of
/// r = √x (its error e = (x − r²)/2r from an exact fused x − r², then cos(r + e) = cos r −
/// e·sin r and sin(r + e)/(r + e) = sin r/r + e·(cos r − sin r/r)/r: without it the library
/// itself is off by up to |sin r|·ulp(r)/2, large against cos √x near its zero at (π/2)²),
/// within 2 ulp (of 1/2 where cos √x < 1/2); above 2.2 the library through √x itself, cosh and sinh below 0, and
/// exactly 1 at 0.
#[test]
fn cos_sqrt_and_sinc_sqrt_agree_with_the_library() {
    let mut s: u64 = 99;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for i in 0..1_000_000u32 {
        let x = rnd() * 10f64.powi((i % 14) as i32 - 12) * if i % 5 == 0 { -1.0 } else { 1.0 };
        let r = x.abs().sqrt();
        let (c, sn) = if x >= 2.2 {
            // Above the polynomials: the library through √x.
            (r.cos(), r.sin() / r)
        } else if x > 0.0 {
            let e = (-r).mul_add(r, x) / (2.0 * r);
            let (sr, cr) = r.sin_cos();
            (cr - e * sr, sr / r + e * (cr - sr / r) / r)
        } else if x < 0.0 {
            (r.cosh(), r.sinh() / r)
        } else {
            (1.0, 1.0)
        };
        let (gc, gs) = (Real::cos_sqrt(x), Real::sinc_sqrt(x));
        // Below cos √x = 1/2 the polynomial 1 − x/2 + x²C(x) cancels: its error is bounded
        // in ulps of 1/2, not of the value (as the quaternion exponential's scalar part is
        // in tests/explog.rs).
        assert!(
            (gc - c).abs() <= 2.0 * ulp(c.abs().max(0.5)),
            "cos_sqrt({x:e}) = {gc:e}, reference {c:e}"
        );
        assert!(
            (gs - sn).abs() <= 2.0 * ulp(sn),
            "sinc_sqrt({x:e}) = {gs:e}, reference {sn:e}"
        );
    }
    assert_eq!(
        (Real::cos_sqrt(0.0f64), Real::sinc_sqrt(0.0f64)),
        (1.0, 1.0)
    );
    assert!(Real::cos_sqrt(f64::NAN).is_nan() && Real::sinc_sqrt(f64::NAN).is_nan());
    // f32 takes the library's functions and the series near 0.
    assert_eq!(Real::sinc_sqrt(0.0f32), 1.0);
    assert!((Real::cos_sqrt(2.0f32) - 2f32.sqrt().cos()).abs() < 1e-6);
}
