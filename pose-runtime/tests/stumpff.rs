//! The kernels' f64 `cos_sqrt` and `sinc_sqrt` (cos √x and sin √x/√x: pose-runtime's own
//! polynomials below (π/4)², the library's functions above and below 0) against the library's
//! cos, sin, cosh and sinh through √x: within 2 ulp at a million points from 1e-12 to 100 of
//! both signs, exactly 1 at 0, NaN for NaN.

use pose_runtime::Real;

fn ulps(a: f64, b: f64) -> u64 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
}

/// The polynomials below (π/4)² against the library through √x (whose
/// own rounding of √x makes it the less accurate of the two: within 2 ulp), the reduction
/// above, cosh and sinh below 0, and exactly 1 at 0.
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
        let (c, sn) = if x >= 0.0 {
            (r.cos(), if r > 0.0 { r.sin() / r } else { 1.0 })
        } else {
            (r.cosh(), r.sinh() / r)
        };
        let (gc, gs) = (Real::cos_sqrt(x), Real::sinc_sqrt(x));
        assert!(ulps(gc, c) <= 2, "cos_sqrt({x:e}) = {gc:e}, library {c:e}");
        assert!(
            ulps(gs, sn) <= 2,
            "sinc_sqrt({x:e}) = {gs:e}, library {sn:e}"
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
