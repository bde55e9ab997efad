//! The kernels' f64 `sin` and `cos` (pose-runtime's own reduction and polynomials, not the
//! library call) against the library's: within 1 ulp at every magnitude up to 1e6 and next to
//! every multiple of π/2 the reduction meets, the library's beyond and at the special values.

use pose_runtime::Real;

fn ulps(a: f64, b: f64) -> u64 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
}

fn check(x: f64) {
    for (got, want, f) in [
        (Real::sin(x), x.sin(), "sin"),
        (Real::cos(x), x.cos(), "cos"),
    ] {
        let u = ulps(got, want);
        assert!(u <= 1, "{f}({x:e}) = {got:e}, library {want:e} ({u} ulp)");
    }
}

#[test]
fn within_one_ulp_of_the_library() {
    let mut s: u64 = 2026;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for i in 0..2_000_000u32 {
        // Magnitudes from 1e-12 to 1e6, both signs.
        let scale = 10f64.powi((i % 19) as i32 - 12);
        check(rnd() * scale);
    }
}

#[test]
fn next_to_the_multiples_of_a_right_angle() {
    // Where the reduced argument is tiny, its relative accuracy is the whole answer.
    for k in -4000i32..=4000 {
        let m = k as f64 * std::f64::consts::FRAC_PI_2;
        let mut x = m;
        for _ in 0..8 {
            check(x);
            check(-x);
            x = f64::from_bits(x.to_bits() + 1);
        }
        let mut x = m;
        for _ in 0..8 {
            check(x);
            x = f64::from_bits(x.to_bits().wrapping_sub(1));
        }
    }
    // The half angles of the exponential near θ = π.
    for d in [0.0, 1e-16, 1e-12, 1e-10, 1e-8, 1e-4] {
        check(std::f64::consts::FRAC_PI_2 - d);
        check(std::f64::consts::PI - d);
    }
}

#[test]
fn special_values_are_the_librarys() {
    for x in [
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        1e-300,
        999_999.999,
        1e6,
        -1e6,
        1e300,
        f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        let (s, c) = (Real::sin(x), Real::cos(x));
        assert!(
            s.to_bits() == x.sin().to_bits()
                || ulps(s, x.sin()) <= 1
                || (s.is_nan() && x.sin().is_nan()),
            "sin({x:e}) = {s:e}"
        );
        assert!(
            c.to_bits() == x.cos().to_bits()
                || ulps(c, x.cos()) <= 1
                || (c.is_nan() && x.cos().is_nan()),
            "cos({x:e}) = {c:e}"
        );
    }
    assert!(Real::sin(f64::NAN).is_nan() && Real::cos(f64::NAN).is_nan());
    assert_eq!(Real::sin(-0.0f64).to_bits(), (-0.0f64).to_bits());
}

/// cos √x and sin √x/√x: the polynomials below (π/4)² against the library through √x (whose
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
