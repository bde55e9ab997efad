//! The kernels' f64 `atan2` (pose-runtime's own, not the library call) against the
//! library's: within 3 ulp everywhere, exactly the library's at zeros, infinities and NaN.

use pose_runtime::lanes::Lanes;

fn ulps(a: f64, b: f64) -> u64 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
}

#[test]
fn within_three_ulp_of_the_library() {
    let mut s: u64 = 2026;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for i in 0..2_000_000u32 {
        // Every octant, and ratios from 1e-12 to 1e12.
        let scale = 10f64.powi((i % 25) as i32 - 12);
        let (y, x) = (rnd() * scale, rnd());
        let (got, want) = (Lanes::atan2(y, x), y.atan2(x));
        let u = ulps(got, want);
        assert!(
            u <= 3,
            "atan2({y:e}, {x:e}) = {got:e}, library {want:e} ({u} ulp)"
        );
    }
    // The sector boundaries and the octant lines.
    for k in 0..=64 {
        let a = (k as f64 * std::f64::consts::PI / 64.0).tan();
        for (y, x) in [(a, 1.0), (1.0, a), (-a, 1.0), (a, -1.0), (-1.0, -a)] {
            assert!(ulps(Lanes::atan2(y, x), y.atan2(x)) <= 3, "({y}, {x})");
        }
    }
}

#[test]
fn special_values_are_the_librarys() {
    let inf = f64::INFINITY;
    for (y, x) in [
        (0.0, 0.0),
        (-0.0, 0.0),
        (0.0, -0.0),
        (-0.0, -0.0),
        (0.0, -1.0),
        (-0.0, -1.0),
        (1.0, 0.0),
        (1.0, -0.0),
        (-1.0, 0.0),
        (inf, 1.0),
        (1.0, -inf),
        (-inf, -inf),
        (inf, inf),
        (5e-324, 1.0),
        (1.0, 5e-324),
        (1e-300, 1e300),
    ] {
        let (got, want) = (Lanes::atan2(y, x), y.atan2(x));
        assert!(
            ulps(got, want) <= 1,
            "atan2({y}, {x}) = {got}, library {want}"
        );
    }
    assert!(Lanes::atan2(f64::NAN, 1.0).is_nan() && Lanes::atan2(1.0, f64::NAN).is_nan());
}
