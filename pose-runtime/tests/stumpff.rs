//! The kernels' f64 `cos_sqrt` and `sinc_sqrt` (cos √x and sin √x/√x: pose-runtime's own
//! polynomials on [0, 2.2) and [2.2, 5.6), the library's functions outside) against the
//! library's cos and sin through √x, corrected for its rounding of √x: within 2 ulp at a
//! million points of each range; outside them, the library's own values.

use pose_runtime::lanes::Lanes;

fn ulp(x: f64) -> f64 {
    let a = x.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// The polynomials, at a million points of [0, 2.2) from 1e-12 up and a million of [2.2, 5.6)
/// (θ from 170° to 3π/2 in the quaternion exponential), against the library through
/// √x corrected for the rounding of r = √x (its error e = (x − r²)/2r from an exact fused
/// x − r², then cos(r + e) = cos r − e·sin r and sin(r + e)/(r + e) = sin r/r + e·(cos r −
/// sin r/r)/r: without it the library itself is off by up to |sin r|·ulp(r)/2, large against
/// cos √x near its zero at (π/2)²), within 2 ulp (of 1/2 where cos √x < 1/2).
#[test]
fn the_polynomials_agree_with_the_library() {
    let mut s: u64 = 99;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for i in 0..2_000_000u32 {
        let x = if i % 2 == 0 {
            2.2 * rnd() * 10f64.powi(-((i / 2 % 13) as i32))
        } else {
            2.2 + 3.4 * rnd()
        };
        let r = x.sqrt();
        let e = (-r).mul_add(r, x) / (2.0 * r);
        let (sr, cr) = r.sin_cos();
        let (c, sn) = (cr - e * sr, sr / r + e * (cr - sr / r) / r);
        let (gc, gs) = (Lanes::cos_sqrt(x), Lanes::sinc_sqrt(x));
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
}

/// Outside the polynomials' range the functions are the library's: through √x from 5.6 up,
/// cosh and sinh of √−x below 0; exactly 1 at 0, NaN for NaN; f32 through the library with
/// the series near 0.
#[test]
fn outside_the_polynomials_the_library_answers() {
    for x in [5.6, 6.0, 9.0, 1e3, 1e12] {
        let r = f64::sqrt(x);
        assert_eq!(Lanes::cos_sqrt(x), r.cos(), "cos_sqrt({x})");
        assert_eq!(Lanes::sinc_sqrt(x), r.sin() / r, "sinc_sqrt({x})");
    }
    for x in [-1e-9, -0.5, -4.0, -100.0] {
        let r = f64::sqrt(-x);
        assert_eq!(Lanes::cos_sqrt(x), r.cosh(), "cos_sqrt({x})");
        assert_eq!(Lanes::sinc_sqrt(x), r.sinh() / r, "sinc_sqrt({x})");
    }
    assert_eq!(
        (Lanes::cos_sqrt(0.0f64), Lanes::sinc_sqrt(0.0f64)),
        (1.0, 1.0)
    );
    assert!(Lanes::cos_sqrt(f64::NAN).is_nan() && Lanes::sinc_sqrt(f64::NAN).is_nan());
    assert_eq!(Lanes::sinc_sqrt(0.0f32), 1.0);
    assert!((Lanes::cos_sqrt(2.0f32) - 2f32.sqrt().cos()).abs() < 1e-6);
}
