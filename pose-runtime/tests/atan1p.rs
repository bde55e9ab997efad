//! `Lanes::atan1p_sqrt` (atan(√x/(1 + y))/√x, the quaternion logarithm's quarter-angle
//! function) against a high-precision reference: mpmath at 60 digits, rounded once
//! (`data/atan1p_reference.py`, which makes the same 20,000 inputs from the same integer
//! generator with IEEE basic operations only). In the polynomial's domain (0 ≤ y ≤ 1,
//! 0 ≤ x/(1 + y)² < 65/64) f64 is within 2 ulp; outside it the library's composition answers,
//! within 4 (there atanh near 1 amplifies the rounding of its argument). f32 within 1 ulp of
//! the library's f64 composition at f32's own inputs.

use pose_runtime::lanes::Lanes;

mod reference_rng;
use reference_rng::Rng;

/// The script's inputs, and whether each is in the polynomial's domain.
fn inputs(n: usize) -> Vec<(f64, f64, bool)> {
    let mut r = Rng(1105);
    (0..n)
        .map(|i| {
            let e = 2f64.powi(-(1 + r.k(45) as i32));
            let kind = r.k(3);
            if i % 4 == 3 {
                let y = r.u() * 9.0;
                let sq = (1.0 + y) * (1.0 + y);
                match kind {
                    0 => (-(r.u() * 0.8) * (1.0 + y) * (1.0 + y), y, false),
                    1 => ((1.0625 + r.u() * 4.0) * (1.0 + y) * (1.0 + y), y, false),
                    _ => {
                        let x = r.u() * sq;
                        (x, 1.0 + y + e, false)
                    }
                }
            } else {
                let y = match kind {
                    0 => r.u(),
                    1 => r.u() * e,
                    _ => 1.0 - r.u() * e,
                };
                let t = match r.k(3) {
                    0 => r.u() * e,
                    1 => r.u(),
                    _ => 1.0 - r.u() * e,
                };
                (t * (1.0 + y) * (1.0 + y), y, true)
            }
        })
        .collect()
}

fn reference() -> Vec<f64> {
    include_str!("data/atan1p_reference.txt")
        .lines()
        .map(|h| f64::from_bits(u64::from_str_radix(h, 16).expect("hex bits")))
        .collect()
}

fn ulps64(a: f64, b: f64) -> u64 {
    (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
}

fn ulps32(a: f32, b: f32) -> u32 {
    (a.to_bits() as i32 - b.to_bits() as i32).unsigned_abs()
}

#[test]
fn within_two_ulp_of_the_reference() {
    let want = reference();
    let pts = inputs(want.len());
    assert_eq!(want.len(), 20_000);
    let (mut poly, mut lib) = ((0, 0.0, 0.0), (0, 0.0, 0.0));
    let mut inside = 0;
    for (&(x, y, dom), &r) in pts.iter().zip(&want) {
        assert!(r > 0.0 && r.is_finite(), "reference at ({x}, {y})");
        let e = ulps64(x.atan1p_sqrt(y), r);
        let worst = if dom { &mut poly } else { &mut lib };
        if e > worst.0 {
            *worst = (e, x, y);
        }
        inside += dom as usize;
    }
    assert_eq!(inside, 15_000);
    eprintln!("f64: polynomial {poly:?}, library {lib:?}");
    assert!(poly.0 <= 2, "{} ulp at {:?}", poly.0, (poly.1, poly.2));
    assert!(lib.0 <= 4, "{} ulp at {:?}", lib.0, (lib.1, lib.2));
}

#[test]
fn f32_within_an_ulp() {
    let mut worst = 0;
    for &(x, y, _) in &inputs(20_000) {
        let (x, y) = (x as f32, y as f32);
        let (xd, d) = (x as f64, 1.0 + y as f64);
        let want = if xd > 0.0 {
            (xd.sqrt() / d).atan() / xd.sqrt()
        } else {
            ((-xd).sqrt() / d).atanh() / (-xd).sqrt()
        };
        worst = worst.max(ulps32(x.atan1p_sqrt(y), want as f32));
    }
    assert!(worst <= 1, "{worst} ulp");
}

#[test]
fn zero_infinity_and_nan() {
    assert_eq!(0f64.atan1p_sqrt(0.0), 1.0);
    assert_eq!(0f64.atan1p_sqrt(1.0), 0.5);
    assert_eq!((-0f64).atan1p_sqrt(1.0), 0.5);
    assert_eq!(f64::INFINITY.atan1p_sqrt(0.0), 0.0);
    assert!(f64::NAN.atan1p_sqrt(0.0).is_nan());
    assert!(0.5f64.atan1p_sqrt(f64::NAN).is_nan());
    // At θ = π (s = 0, |v| = 1): 4·F = π.
    assert!((4.0 * 1f64.atan1p_sqrt(0.0) - std::f64::consts::PI).abs() <= 4.5e-16);
}
