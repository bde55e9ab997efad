//! The lanes' sine and cosine (`sincos.rs`, through `Lanes::sin`/`Lanes::cos` of `F64x4`
//! and `F32x4`) against the library's, one value at a time: within 1 ulp at 200,000
//! arguments — uniform over a turn, log-uniform up to the reduction's limit 2¹⁹·π/2, the
//! doubles nearest multiples of π/2 (where the reduction cancels) and their neighbours,
//! zeros, subnormals, the limit's neighbours, infinities and NaN; and the batch conversion
//! rpy → R that runs on them against the scalar kernel at 10,000 random angles and, with it,
//! against an exact reference at 4,000.

use pose_runtime::lanes::{F32x4, F64x4, Lanes};
use pose_runtime::{batch, kernels};

mod reference_rng;

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The distance in ulps between two doubles of one sign (or both zero).
fn ulps(a: f64, b: f64) -> u64 {
    if a == b || (a.is_nan() && b.is_nan()) {
        return 0;
    }
    let key = |x: f64| {
        let b = x.to_bits() as i64;
        if b < 0 {
            i64::MIN - b
        } else {
            b
        }
    };
    key(a).abs_diff(key(b))
}

fn arguments() -> Vec<f64> {
    let mut r = Rng(7);
    let limit = 524288.0 * core::f64::consts::FRAC_PI_2;
    let mut x = Vec::new();
    for _ in 0..80_000 {
        x.push((2.0 * r.f() - 1.0) * core::f64::consts::PI);
    }
    for _ in 0..80_000 {
        let m = (r.f() * 80.0 - 60.0).exp2() * if r.f() < 0.5 { -1.0 } else { 1.0 };
        x.push((m * 2.0).clamp(-limit, limit));
    }
    for i in 0..10_000 {
        // The multiples of π/2 from 1 up (near 0 the tiny arguments above cover it: stepping
        // down from 0.0's bits would leave the floats).
        let k = if i < 5000 {
            (i + 1) as f64
        } else {
            (r.f() * 524287.0).floor() + 1.0
        };
        let c = k * core::f64::consts::FRAC_PI_2;
        let mut v = c;
        for _ in 0..2 {
            v = f64::from_bits(v.to_bits() - 1);
        }
        for _ in 0..5 {
            x.push(v);
            x.push(-v);
            v = f64::from_bits(v.to_bits() + 1);
        }
    }
    x.extend([
        0.0,
        -0.0,
        f64::MIN_POSITIVE,
        -5e-324,
        1e-300,
        1.5e-8,
        limit,
        -limit,
        f64::from_bits(limit.to_bits() + 1),
        1e6,
        1e300,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ]);
    while x.len() % 4 != 0 {
        x.push(1.0);
    }
    x
}

#[test]
fn f64_lanes_within_one_ulp_of_the_library() {
    let x = arguments();
    let (mut worst_s, mut worst_c, mut differ) = (0, 0, 0);
    for c in x.chunks(4) {
        let v = F64x4::new([c[0], c[1], c[2], c[3]]);
        let (s, co) = (Lanes::sin(v).to_array(), Lanes::cos(v).to_array());
        for i in 0..4 {
            let (ds, dc) = (ulps(s[i], c[i].sin()), ulps(co[i], c[i].cos()));
            assert!(
                ds <= 1,
                "sin({:e}) = {:e}, library {:e}",
                c[i],
                s[i],
                c[i].sin()
            );
            assert!(
                dc <= 1,
                "cos({:e}) = {:e}, library {:e}",
                c[i],
                co[i],
                c[i].cos()
            );
            worst_s = worst_s.max(ds);
            worst_c = worst_c.max(dc);
            differ += usize::from(ds + dc > 0);
        }
    }
    assert_eq!(
        Lanes::sin(F64x4::splat(-0.0)).to_array()[0].to_bits(),
        (-0.0f64).to_bits()
    );
    println!(
        "{} arguments: worst sin {worst_s} ulp, cos {worst_c}; {differ} differ from the library",
        x.len()
    );
}

#[test]
fn f32_lanes_within_one_ulp_of_the_library() {
    let x: Vec<f32> = arguments().iter().map(|&v| v as f32).collect();
    for c in x.chunks(4) {
        let v = F32x4::new([c[0], c[1], c[2], c[3]]);
        let (s, co) = (Lanes::sin(v).to_array(), Lanes::cos(v).to_array());
        for i in 0..4 {
            let ds = ulps(s[i] as f64, c[i].sin() as f64) / (1 << 29);
            let dc = ulps(co[i] as f64, c[i].cos() as f64) / (1 << 29);
            assert!(
                ds <= 1 && dc <= 1,
                "sin/cos({:e}) = {:e} {:e}",
                c[i],
                s[i],
                co[i]
            );
        }
    }
}

/// The batch's entries against the scalar kernel's: within 2 ulp of 1, the entries' scale —
/// each within 1 ulp of 1 of the exact rotation (the reference test below), on either side —
/// and the same bits with and without AVX.
#[test]
fn rpy_batch_within_one_ulp_of_the_scalar_kernel() {
    let mut r = Rng(3);
    let n = 10_003;
    let mut rpy: Vec<[f64; 3]> = (0..n)
        .map(|_| [6.3 * r.f() - 3.15, 3.2 * r.f() - 1.6, 6.3 * r.f() - 3.15])
        .collect();
    let h = core::f64::consts::FRAC_PI_2;
    rpy[..6].copy_from_slice(&[
        [0.0, h, 0.0],
        [0.3, -h, 0.2],
        [0.0, 0.0, 0.0],
        [-0.0, -0.0, -0.0],
        [core::f64::consts::PI, 0.0, -core::f64::consts::PI],
        [1e-12, 1e-8, -1e-12],
    ]);
    let mut out = vec![[0.0; 9]; n];
    batch::so3_from_rpy_zyx(&rpy, &mut out).unwrap();
    let (mut exact, mut worst) = (0, 0);
    for (v, o) in rpy.iter().zip(&out) {
        let s = kernels::so3_from_rpy_zyx(v);
        for (a, b) in o.iter().zip(&s) {
            assert!(
                (a - b).abs() <= f64::EPSILON,
                "rpy {v:?}: {a:e} against {b:e}"
            );
            if b.abs() > 1e-3 {
                worst = worst.max(ulps(*a, *b));
            }
        }
        exact += usize::from(o == &s);
    }
    println!("{n} rotations: {exact} bit for bit; entries above 1e-3 within {worst} ulp");
    let on = batch::set_avx(false);
    let mut portable = vec![[0.0; 9]; n];
    batch::so3_from_rpy_zyx(&rpy, &mut portable).unwrap();
    batch::set_avx(true);
    assert_eq!(portable, out, "AVX path (taken: {on}) and SSE2 path");
}

/// The inputs of `data/rpy_reference.py`, made the same way.
fn reference_inputs(n: usize) -> Vec<[f64; 3]> {
    use core::f64::consts::{FRAC_PI_2, PI};
    let mut r = reference_rng::Rng(2015);
    (0..n)
        .map(|i| {
            let e = (-(1.0 + r.k(50) as f64)).exp2();
            let sign = |r: &mut reference_rng::Rng| if r.u() < 0.5 { 1.0 } else { -1.0 };
            match i % 4 {
                0 => {
                    let a = (2.0 * r.u() - 1.0) * PI;
                    let b = (2.0 * r.u() - 1.0) * FRAC_PI_2;
                    [a, b, (2.0 * r.u() - 1.0) * PI]
                }
                1 => {
                    let s = sign(&mut r);
                    let a = (2.0 * r.u() - 1.0) * PI;
                    let b = s * (FRAC_PI_2 - r.u() * e);
                    [a, b, (2.0 * r.u() - 1.0) * PI]
                }
                2 => core::array::from_fn(|_| (2.0 * r.u() - 1.0) * e),
                _ => core::array::from_fn(|_| {
                    let s = sign(&mut r);
                    s * (PI - r.u() * e)
                }),
            }
        })
        .collect()
}

/// Against the exact rotation (mpmath at 60 digits, `data/rpy_reference.txt`), the batch on
/// lanes is as accurate as the scalar kernel on the library's sine: at 4,000 angle triples —
/// uniform, at the gimbal lock, near 0 and near ±π — every entry of both within 1 ulp of 1
/// (2.2e-16, the entries' scale: each is a sum of products of sines and cosines, accurate to
/// its terms), and their root-mean-square errors within a tenth of each other.
#[test]
fn rpy_batch_as_accurate_as_the_scalar_kernel() {
    let truth: Vec<[f64; 9]> = include_str!("data/rpy_reference.txt")
        .lines()
        .map(|l| {
            let v: Vec<f64> = l
                .split(' ')
                .map(|h| f64::from_bits(u64::from_str_radix(h, 16).unwrap()))
                .collect();
            v.try_into().unwrap()
        })
        .collect();
    assert_eq!(truth.len(), 4000);
    let rpy = reference_inputs(truth.len());
    let mut out = vec![[0.0; 9]; rpy.len()];
    batch::so3_from_rpy_zyx(&rpy, &mut out).unwrap();
    let (mut worst, mut sq) = ([0.0f64; 2], [0.0f64; 2]);
    for ((v, o), t) in rpy.iter().zip(&out).zip(&truth) {
        let s = kernels::so3_from_rpy_zyx(v);
        for j in 0..9 {
            for (k, got) in [o[j], s[j]].into_iter().enumerate() {
                let e = (got - t[j]).abs() / f64::EPSILON;
                assert!(e <= 1.0, "{v:?} entry {j}: {got:e}, exact {:e}", t[j]);
                worst[k] = worst[k].max(e);
                sq[k] += e * e;
            }
        }
    }
    let rms = sq.map(|s| (s / (9.0 * truth.len() as f64)).sqrt());
    assert!((rms[0] - rms[1]).abs() <= 0.1 * rms[1], "rms {rms:?}");
    println!(
        "ulps of 1: lanes worst {:.2} rms {:.3}; scalar worst {:.2} rms {:.3}",
        worst[0], rms[0], worst[1], rms[1]
    );
}
