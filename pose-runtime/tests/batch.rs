//! The batch functions equal the scalar kernels bit for bit, element by element (those that
//! run on lanes with pose's own sine and cosine, their lane kernels bit for bit and the
//! scalar kernels within 1 ulp) — below and above the size at which (with the `rayon`
//! feature) a batch is split over the cores — and refuse an output of the wrong length.

use pose_runtime::batch as b;
use pose_runtime::kernels as k;
use pose_runtime::lanes::F64x4;

/// Equal bits, or both NaN: Rust leaves a NaN's sign and payload unspecified (an optimiser
/// may swap a commutative operation's operands, and with them which NaN propagates).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()))
}

/// Each special input in each position of a group of eight (a lane of the AVX-512 loops;
/// of the four-lane loops too, each group two of theirs), the other seven from `other`:
/// groups of eight, one after another.
fn in_every_position<T: Copy>(special: &[T], mut other: impl FnMut() -> T) -> Vec<T> {
    let mut m = Vec::new();
    for s in special {
        for pos in 0..8 {
            for j in 0..8 {
                m.push(if j == pos { *s } else { other() });
            }
        }
    }
    m
}

/// The loops a batch can take: ordinary code (SSE2), the AVX copies, and the AVX-512 ones
/// (each taken only where this processor has it: elsewhere the narrower one runs again).
const PATHS: [(&str, bool, bool); 3] = [
    ("SSE2", false, false),
    ("AVX", true, false),
    ("AVX-512", true, true),
];

/// The paths this machine can take: AVX-512 asked of a machine without it is the AVX path
/// again (the ratios bench and `set_avx512`'s own test say which was taken), so it is
/// checked where the machine has it.
fn paths() -> Vec<(&'static str, bool, bool)> {
    #[cfg(target_arch = "x86_64")]
    let avx512 = std::is_x86_feature_detected!("avx512f");
    #[cfg(not(target_arch = "x86_64"))]
    let avx512 = false;
    PATHS.into_iter().filter(|p| avx512 || !p.2).collect()
}

/// Held by each test that chooses the path: the choice is global, and tests run on threads
/// side by side (each would still see equal bits, but not the path it asked for).
fn exclusive() -> std::sync::MutexGuard<'static, ()> {
    static PATH: std::sync::Mutex<()> = std::sync::Mutex::new(());
    PATH.lock().unwrap_or_else(|e| e.into_inner())
}

/// Makes the batches take `path` (one of [`PATHS`]), and returns its name.
fn take(path: (&'static str, bool, bool)) -> &'static str {
    let (name, avx, avx512) = path;
    b::set_avx(avx);
    let on = b::set_avx512(avx512);
    assert!(avx512 || !on, "AVX-512 forbidden but taken");
    name
}

struct Rng(u64);
impl Rng {
    fn f(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn quat(&mut self) -> [f64; 4] {
        let q = [self.f(), self.f(), self.f(), self.f()];
        let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        q.map(|x| x / n)
    }
    fn se3(&mut self) -> [f64; 12] {
        let mut a = [0.0; 12];
        a[..9].copy_from_slice(&k::quat_to_matrix(&self.quat()));
        for x in &mut a[9..] {
            *x = 3.0 * self.f();
        }
        a
    }
}

#[test]
fn batches_equal_the_scalar_kernels_bit_for_bit() {
    let _path = exclusive();
    let mut r = Rng(1);
    // 10,000 elements, and 100,000 (past PARALLEL_MIN: split over the cores with rayon).
    const { assert!(10_000 < b::PARALLEL_MIN && 100_000 >= b::PARALLEL_MIN) };
    for n in [10_000, 100_000] {
        let t = r.se3();
        let q = r.quat();
        let v: [f64; 7] = k::vq_from_se3(&t);
        let pts: Vec<[f64; 3]> = (0..n).map(|_| [r.f(), r.f(), r.f()]).collect();
        let poses: Vec<[f64; 12]> = (0..n).map(|_| r.se3()).collect();
        let poses2: Vec<[f64; 12]> = (0..n).map(|_| r.se3()).collect();
        let quats: Vec<[f64; 4]> = (0..n).map(|_| r.quat()).collect();
        let quats2: Vec<[f64; 4]> = (0..n).map(|_| r.quat()).collect();
        let rpys: Vec<[f64; 3]> = (0..n)
            .map(|_| [3.0 * r.f(), 1.5 * r.f(), 3.0 * r.f()])
            .collect();
        let mats: Vec<[f64; 9]> = quats.iter().map(k::quat_to_matrix).collect();

        let mut o3 = vec![[0.0; 3]; n];
        b::se3_act(&t, &pts, &mut o3).unwrap();
        assert!(o3.iter().zip(&pts).all(|(o, p)| *o == k::se3_act(&t, p)));
        b::vq_act(&v, &pts, &mut o3).unwrap();
        assert!(o3.iter().zip(&pts).all(|(o, p)| *o == k::vq_act(&v, p)));
        b::quat_act(&q, &pts, &mut o3).unwrap();
        assert!(o3.iter().zip(&pts).all(|(o, p)| *o == k::quat_act(&q, p)));
        let mut o12 = vec![[0.0; 12]; n];
        b::se3_compose(&poses, &poses2, &mut o12).unwrap();
        assert!((0..n).all(|i| o12[i] == k::se3_compose(&poses[i], &poses2[i])));
        b::se3_inverse(&poses, &mut o12).unwrap();
        assert!((0..n).all(|i| o12[i] == k::se3_inverse(&poses[i])));
        let mut o4 = vec![[0.0; 4]; n];
        b::quat_compose(&quats, &quats2, &mut o4).unwrap();
        assert!((0..n).all(|i| o4[i] == k::quat_compose(&quats[i], &quats2[i])));
        b::quat_from_matrix(&mats, &mut o4).unwrap();
        assert!((0..n).all(|i| o4[i] == k::quat_from_matrix(&mats[i])));
        let mut o9 = vec![[0.0; 9]; n];
        // rpy → R runs on lanes (pose's own sine and cosine): each element equals the lane
        // kernel's, and the scalar kernel's (the library's sine) within 2 ulp of 1, each of
        // them within 1 of the exact rotation (tests/sincos.rs).
        b::so3_from_rpy_zyx(&rpys, &mut o9).unwrap();
        assert!((0..n).all(|i| {
            let l = k::so3_from_rpy_zyx_lanes(&rpys[i].map(F64x4::splat));
            o9[i] == l.map(|v| v.to_array()[0])
        }));
        assert!((0..n).all(|i| o9[i]
            .iter()
            .zip(k::so3_from_rpy_zyx(&rpys[i]))
            .all(|(a, b)| (a - b).abs() <= 2.0 * f64::EPSILON)));
        type Angles = (
            fn(&[[f64; 3]], &mut [[f64; 9]]) -> Result<(), b::LengthMismatch>,
            fn(&[F64x4; 3]) -> [F64x4; 9],
            fn(&[f64; 3]) -> [f64; 9],
        );
        let others: [Angles; 3] = [
            (
                b::so3_from_rpy_xyz,
                k::so3_from_rpy_xyz_lanes,
                k::so3_from_rpy_xyz,
            ),
            (
                b::so3_from_rpy_yxz,
                k::so3_from_rpy_yxz_lanes,
                k::so3_from_rpy_yxz,
            ),
            (b::so3_from_eul, k::so3_from_eul_lanes, k::so3_from_eul),
        ];
        for (batch, lanes, scalar) in others {
            batch(&rpys, &mut o9).unwrap();
            for (o, v) in o9.iter().zip(&rpys) {
                assert_eq!(*o, lanes(&v.map(F64x4::splat)).map(|x| x.to_array()[0]));
                let s = scalar(v);
                assert!(o
                    .iter()
                    .zip(s)
                    .all(|(a, b)| (a - b).abs() <= 2.0 * f64::EPSILON));
            }
        }
        b::so3_to_rpy_zyx(&mats, &mut o3).unwrap();
        assert!((0..n).all(|i| o3[i] == k::so3_to_rpy_zyx(&mats[i])));
        b::quat_log(&quats, &mut o3).unwrap();
        assert!((0..n).all(|i| o3[i] == k::quat_log(&quats[i])));
        // Structure of arrays.
        let (x, y, z): (Vec<f64>, Vec<f64>, Vec<f64>) = (
            pts.iter().map(|p| p[0]).collect(),
            pts.iter().map(|p| p[1]).collect(),
            pts.iter().map(|p| p[2]).collect(),
        );
        let (mut ox, mut oy, mut oz) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        // Every path: SSE2 halves, AVX vectors, AVX-512 (each where this machine has it).
        for path in paths() {
            let on = b::set_avx(path.1);
            assert!(path.1 || !on, "AVX forbidden but taken");
            take(path);
            b::se3_act_soa(&t, [&x, &y, &z], [&mut ox, &mut oy, &mut oz]).unwrap();
            assert!((0..n).all(|i| [ox[i], oy[i], oz[i]] == k::se3_act(&t, &pts[i])));
            b::vq_act_soa(&v, [&x, &y, &z], [&mut ox, &mut oy, &mut oz]).unwrap();
            assert!((0..n).all(|i| [ox[i], oy[i], oz[i]] == k::vq_act(&v, &pts[i])));
            b::quat_act_soa(&q, [&x, &y, &z], [&mut ox, &mut oy, &mut oz]).unwrap();
            assert!((0..n).all(|i| [ox[i], oy[i], oz[i]] == k::quat_act(&q, &pts[i])));
            // An odd length: the last points through the scalar kernel.
            let m = n - 3;
            b::so3_act_soa(
                &t[..9].try_into().unwrap(),
                [&x[..m], &y[..m], &z[..m]],
                [&mut ox[..m], &mut oy[..m], &mut oz[..m]],
            )
            .unwrap();
            let r: [f64; 9] = t[..9].try_into().unwrap();
            assert!((0..m).all(|i| [ox[i], oy[i], oz[i]] == k::so3_act(&r, &pts[i])));
            // f32 lanes too.
            let (x32, y32, z32): (Vec<f32>, Vec<f32>, Vec<f32>) = (
                x.iter().map(|&v| v as f32).collect(),
                y.iter().map(|&v| v as f32).collect(),
                z.iter().map(|&v| v as f32).collect(),
            );
            let t32 = t.map(|v| v as f32);
            let mut o32 = [vec![0.0f32; n], vec![0.0f32; n], vec![0.0f32; n]];
            let [a32, b32, c32] = &mut o32;
            b::se3_act_soa(&t32, [&x32, &y32, &z32], [a32, b32, c32]).unwrap();
            assert!((0..n).all(|i| [o32[0][i], o32[1][i], o32[2][i]]
                == k::se3_act(&t32, &[x32[i], y32[i], z32[i]])));
        }
        // A 3×N column-major buffer (the session's point sets) is a slice of points.
        let flat: Vec<f64> = pts.iter().flatten().copied().collect();
        let (cols, rest) = flat.as_chunks::<3>();
        assert!(rest.is_empty());
        let mut o = vec![[0.0; 3]; n];
        b::se3_act(&t, cols, &mut o).unwrap();
        assert!(o.iter().zip(&pts).all(|(o, p)| *o == k::se3_act(&t, p)));
    }
}

/// The actions on points equal the scalar kernels bit for bit on every path (the AVX-512
/// loops are the scalar kernel vectorized by the compiler, eight points at a time): special
/// points (zeros of both signs, infinities, NaN, subnormals, huge and tiny values) in every
/// position of a group of eight, every length from 0 to 17 (the loop's tail), and 10,000
/// random points, in f64 and f32 — for every group.
#[test]
fn actions_on_points_equal_the_scalar_kernels_on_every_path() {
    let _path = exclusive();
    let mut r = Rng(31);
    let t = r.se3();
    let q = r.quat();
    let v: [f64; 7] = k::vq_from_se3(&t);
    let u = k::udq_exp(&[0.3, -0.2, 0.1, 1.0, 2.0, 3.0]);
    let rot: [f64; 9] = t[..9].try_into().unwrap();
    let (inf, nan, tiny) = (f64::INFINITY, f64::NAN, f64::MIN_POSITIVE / 8.0);
    let special = [
        [0.0, -0.0, 0.0],
        [-0.0, -0.0, -0.0],
        [inf, 1.0, 2.0],
        [1.0, -inf, 2.0],
        [nan, 0.0, 1.0],
        [1.0, 2.0, nan],
        [tiny, -tiny, tiny],
        [1e300, -1e300, 1e300],
        [1e-300, 3.0, -1e-300],
    ];
    let mut pts = in_every_position(&special, || [r.f(), r.f(), r.f()]);
    pts.extend((0..10_000).map(|_| [r.f(), r.f(), r.f()].map(|x| 10.0 * x)));
    let c = 0.7f64;
    let plane = [c.cos(), c.sin()];
    let se2 = [c.cos(), c.sin(), 1.5, -2.0];
    let p2: Vec<[f64; 2]> = pts.iter().map(|p| [p[0], p[1]]).collect();
    for path in paths() {
        let name = take(path);
        for n in (0..=17).chain([pts.len()]) {
            let (p, p2) = (&pts[..n], &p2[..n]);
            let mut o = vec![[0.0; 3]; n];
            macro_rules! check {
                ($batch:ident, $a:expr) => {{
                    b::$batch($a, p, &mut o).unwrap();
                    for (o, x) in o.iter().zip(p) {
                        let want = k::$batch($a, x);
                        assert!(
                            same_bits(o, &want),
                            "{} {x:?} ({name}, {n})",
                            stringify!($batch)
                        );
                    }
                }};
            }
            check!(so3_act, &rot);
            check!(se3_act, &t);
            check!(quat_act, &q);
            check!(vq_act, &v);
            check!(udq_act, &u);
            let mut o2 = vec![[0.0; 2]; n];
            b::so2_act(&plane, p2, &mut o2).unwrap();
            assert!(o2
                .iter()
                .zip(p2)
                .all(|(o, x)| same_bits(o, &k::so2_act(&plane, x))));
            b::se2_act(&se2, p2, &mut o2).unwrap();
            assert!(o2
                .iter()
                .zip(p2)
                .all(|(o, x)| same_bits(o, &k::se2_act(&se2, x))));
            // f32: sixteen points a vector on AVX-512.
            let p32: Vec<[f32; 3]> = p.iter().map(|x| x.map(|v| v as f32)).collect();
            let (t32, v32) = (t.map(|x| x as f32), v.map(|x| x as f32));
            let mut o32 = vec![[0.0f32; 3]; n];
            b::se3_act(&t32, &p32, &mut o32).unwrap();
            assert!(o32.iter().zip(&p32).all(|(o, x)| {
                let w = k::se3_act(&t32, x);
                (0..3).all(|j| o[j].to_bits() == w[j].to_bits() || (o[j].is_nan() && w[j].is_nan()))
            }));
            b::vq_act(&v32, &p32, &mut o32).unwrap();
            assert!(o32.iter().zip(&p32).all(|(o, x)| {
                let w = k::vq_act(&v32, x);
                (0..3).all(|j| o[j].to_bits() == w[j].to_bits() || (o[j].is_nan() && w[j].is_nan()))
            }));
        }
    }
    take(PATHS[2]);
}

#[test]
fn a_wrong_output_length_is_an_error_not_a_panic() {
    let pts = vec![[0.0; 3]; 5];
    let mut out = vec![[0.0; 3]; 4];
    let t = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    let e = b::se3_act(&t, &pts, &mut out).unwrap_err();
    assert_eq!(
        e.to_string(),
        "a batch of 5 elements needs an output of 5 elements, not 4"
    );
    let a = vec![[1.0, 0.0, 0.0, 0.0]; 3];
    let c = vec![[1.0, 0.0, 0.0, 0.0]; 2];
    let mut o = vec![[0.0; 4]; 2];
    assert!(
        b::quat_compose(&a, &c, &mut o).is_err(),
        "inputs of two lengths"
    );
    let (x, y) = (vec![0.0; 3], vec![0.0; 2]);
    let (mut ox, mut oy, mut oz) = (vec![0.0; 3], vec![0.0; 3], vec![0.0; 3]);
    assert!(b::se3_act_soa(&t, [&x, &y, &x], [&mut ox, &mut oy, &mut oz]).is_err());
}

/// nalgebra points go through the batches in place of arrays, and agree with nalgebra's own
/// isometry applied point by point.
#[test]
fn nalgebra_points_are_batches() {
    use nalgebra as na;
    let mut r = Rng(9);
    let t = r.se3();
    let iso = na::Isometry3::from_parts(
        na::Translation3::new(t[9], t[10], t[11]),
        na::UnitQuaternion::from_rotation_matrix(&na::Rotation3::from_matrix_unchecked(
            na::Matrix3::from_row_slice(&t[..9]),
        )),
    );
    let p: Vec<na::Point3<f64>> = (0..10_001)
        .map(|_| na::Point3::new(r.f(), r.f(), r.f()))
        .collect();
    let mut out = vec![na::Point3::origin(); p.len()];
    b::se3_act(&t, b::points(&p), b::points_mut(&mut out)).unwrap();
    for (o, x) in out.iter().zip(&p) {
        assert_eq!(*o, na::Point3::from(k::se3_act(&t, &[x.x, x.y, x.z])));
        assert!((o - iso * x).norm() < 1e-14);
    }
    assert!(b::se3_act(&t, b::points(&p), b::points_mut(&mut out[..3])).is_err());
}

/// Outputs past `STREAM_MIN_BYTES` are written with non-temporal stores: still the scalar
/// kernels' results bit for bit, for the actions, the compositions and the conversions, odd
/// lengths, and an output that is not 16-byte aligned (which takes the
/// ordinary path).
#[test]
fn streamed_outputs_equal_the_scalar_kernels() {
    let _path = exclusive();
    let mut r = Rng(21);
    let n = b::STREAM_MIN_BYTES / 24 + 1001;
    let pts: Vec<[f64; 3]> = (0..n).map(|_| [r.f(), r.f(), r.f()]).collect();
    let t = r.se3();
    let q = r.quat();
    let mut vq = [0.0; 7];
    vq[..3].copy_from_slice(&[r.f(), r.f(), r.f()]);
    vq[3..].copy_from_slice(&q);
    let mut out = vec![[0.0; 3]; n + 7];
    // The allocator's 16-byte alignment: even shifts stream, odd ones do not; shifts 0, 2, 4
    // and 6 start the output at each 16-byte place in a 64-byte line (so the AVX-512 stream
    // leaves 0 to 7 points to its head), and n is 14 past a multiple of its group of 16.
    assert_eq!(out.as_ptr() as usize % 16, 0);
    assert_eq!(n % 16, 14);
    let rot: [f64; 9] = t[..9].try_into().unwrap();
    let u = k::udq_exp(&[0.3, -0.2, 0.1, 1.0, 2.0, 3.0]);
    let plane = [0.6, 0.8];
    let p2: Vec<[f64; 2]> = (0..b::STREAM_MIN_BYTES / 16 + 1001)
        .map(|_| [r.f(), r.f()])
        .collect();
    let mut out2 = vec![[0.0; 2]; p2.len() + 7];
    for path in paths() {
        let name = take(path);
        for shift in [0, 1, 2, 4, 6] {
            let o = &mut out[shift..shift + n];
            o.fill([f64::NAN; 3]);
            b::se3_act(&t, &pts, o).unwrap();
            assert!(
                o.iter().zip(&pts).all(|(o, p)| *o == k::se3_act(&t, p)),
                "{name} {shift}"
            );
            b::vq_act(&vq, &pts, o).unwrap();
            assert!(o.iter().zip(&pts).all(|(o, p)| *o == k::vq_act(&vq, p)));
            b::quat_act(&q, &pts, o).unwrap();
            assert!(o.iter().zip(&pts).all(|(o, p)| *o == k::quat_act(&q, p)));
            b::so3_act(&rot, &pts, o).unwrap();
            assert!(o.iter().zip(&pts).all(|(o, p)| *o == k::so3_act(&rot, p)));
            b::udq_act(&u, &pts, o).unwrap();
            assert!(o.iter().zip(&pts).all(|(o, p)| *o == k::udq_act(&u, p)));
            let o2 = &mut out2[shift..shift + p2.len()];
            b::so2_act(&plane, &p2, o2).unwrap();
            assert!(o2.iter().zip(&p2).all(|(o, p)| *o == k::so2_act(&plane, p)));
        }
    }
    take(PATHS[2]);
    // Pairwise compositions past the threshold, and one fewer than a whole pair, on every
    // path, the output at each 32-byte place in a line (where 96-byte poses do not let a
    // group of them end on a line, so a line is carried from one group to the next) — and
    // unit quaternions (32 bytes) at each 16-byte place.
    let m = b::STREAM_MIN_BYTES / 96 + 3;
    let (ta, tb): (Vec<[f64; 12]>, Vec<[f64; 12]>) = (0..m).map(|_| (r.se3(), r.se3())).unzip();
    let mut tc = vec![[0.0; 12]; m + 3];
    let mq = b::STREAM_MIN_BYTES / 32 + 5;
    let (qa, qb): (Vec<[f64; 4]>, Vec<[f64; 4]>) = (0..mq).map(|_| (r.quat(), r.quat())).unzip();
    let mut qc = vec![[0.0; 4]; mq + 3];
    for path in paths() {
        let name = take(path);
        for shift in 0..4 {
            // Poisoned first, so that an element the batch leaves unwritten fails.
            let c = &mut tc[shift..shift + m];
            c.fill([f64::NAN; 12]);
            b::se3_compose(&ta, &tb, c).unwrap();
            assert!(
                c.iter()
                    .zip(ta.iter().zip(&tb))
                    .all(|(c, (a, b))| *c == k::se3_compose(a, b)),
                "{name} {shift}"
            );
            let c = &mut qc[shift..shift + mq];
            c.fill([f64::NAN; 4]);
            b::quat_compose(&qa, &qb, c).unwrap();
            assert!(c
                .iter()
                .zip(qa.iter().zip(&qb))
                .all(|(c, (a, b))| *c == k::quat_compose(a, b)));
        }
    }
    take(PATHS[2]);
    // Conversions: the logarithms and exponentials of an odd number of rotations, both ways
    // past the threshold (24 and 32 bytes an element), aligned and not.
    let nq = n | 1;
    let qs: Vec<[f64; 4]> = (0..nq).map(|_| r.quat()).collect();
    let mut w = vec![[0.0; 3]; nq + 1];
    let mut q4 = vec![[0.0; 4]; nq + 1];
    for shift in [0, 1] {
        let o = &mut w[shift..shift + nq];
        b::quat_log(&qs, o).unwrap();
        assert!(o.iter().zip(&qs).all(|(o, q)| *o == k::quat_log(q)));
        let o4 = &mut q4[shift..shift + nq];
        b::quat_exp(o, o4).unwrap();
        assert!(o4.iter().zip(&*o).all(|(e, w)| *e == k::quat_exp(w)));
    }
    // The maps past the threshold (q → R writes 72 bytes an element, R → q 32, the inverse
    // 96), on every path and at each 16-byte place in a line, poisoned first.
    let nm = b::STREAM_MIN_BYTES / 32 + 9;
    let qm: Vec<[f64; 4]> = (0..nm).map(|_| r.quat()).collect();
    let rm: Vec<[f64; 9]> = qm.iter().map(k::quat_to_matrix).collect();
    let tm: Vec<[f64; 12]> = (0..b::STREAM_MIN_BYTES / 96 + 9).map(|_| r.se3()).collect();
    let (mut m9, mut m4, mut m12) = (
        vec![[0.0; 9]; nm + 8],
        vec![[0.0; 4]; nm + 8],
        vec![[0.0; 12]; tm.len() + 8],
    );
    for path in paths() {
        let name = take(path);
        for shift in [0, 1, 2, 3, 4, 6] {
            let o = &mut m9[shift..shift + nm];
            o.fill([f64::NAN; 9]);
            b::quat_to_matrix(&qm, o).unwrap();
            assert!(
                o.iter().zip(&qm).all(|(o, q)| *o == k::quat_to_matrix(q)),
                "{name} {shift}"
            );
            let o = &mut m4[shift..shift + nm];
            o.fill([f64::NAN; 4]);
            b::quat_from_matrix(&rm, o).unwrap();
            assert!(o.iter().zip(&rm).all(|(o, m)| *o == k::quat_from_matrix(m)));
            let o = &mut m12[shift..shift + tm.len()];
            o.fill([f64::NAN; 12]);
            b::se3_inverse(&tm, o).unwrap();
            assert!(o.iter().zip(&tm).all(|(o, t)| *o == k::se3_inverse(t)));
        }
    }
    take(PATHS[2]);
    let pts32: Vec<[f32; 3]> = pts.iter().map(|p| p.map(|x| x as f32)).collect();
    let t32 = t.map(|x| x as f32);
    let mut o32 = vec![[0.0f32; 3]; n];
    b::se3_act(&t32, &pts32, &mut o32).unwrap();
    assert!(o32
        .iter()
        .zip(&pts32)
        .all(|(o, p)| *o == k::se3_act(&t32, p)));
}

/// The exponential and logarithm batches run on lanes (`quat_exp_lanes`, `quat_log_lanes`):
/// each element is the scalar kernel's bits, at the polynomials' seams and ends, beyond them
/// (where a lane falls back to the scalar function), and on input that is not a unit
/// quaternion — in every position of a group of eight, on every path (SSE2, AVX, AVX-512).
#[test]
fn exp_and_log_lanes_are_the_scalar_kernels_bits() {
    let _path = exclusive();
    let mut r = Rng(99);
    // |ω| = 2√x: the seam x = 2.2 (θ ≈ 2.966), the end x = 5.6 (θ ≈ 4.733), and beyond.
    let seam = 2.0 * 2.2f64.sqrt();
    let end = 2.0 * 5.6f64.sqrt();
    let mut angles = vec![
        0.0,
        1e-300,
        1e-12,
        1e-8,
        1.0,
        core::f64::consts::PI - 1e-10,
        core::f64::consts::PI,
        7.0,
        1e6,
        f64::INFINITY,
        f64::NAN,
    ];
    for c in [seam, end] {
        let mut v = c;
        for _ in 0..3 {
            v = f64::from_bits(v.to_bits() - 1);
        }
        for _ in 0..6 {
            angles.push(v);
            v = f64::from_bits(v.to_bits() + 1);
        }
    }
    for _ in 0..200 {
        angles.push(r.f() * 6.0);
    }
    let same = |a: &[f64], b: &[f64]| same_bits(a, b);
    let mut w = Vec::new();
    for (i, th) in angles.iter().enumerate() {
        let a = [r.f() - 0.5, r.f() - 0.5, r.f() - 0.5];
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        // Each angle in every position of a group: three neighbours of ordinary angles.
        for k in 0..4 {
            for j in 0..4 {
                let t = if j == k {
                    *th
                } else {
                    0.5 + (i + j) as f64 * 1e-3
                };
                w.push(a.map(|x| x / n * t));
            }
        }
    }
    let mut q: Vec<[f64; 4]> = Vec::new();
    for s in [-0.0, 0.0, -0.3, 0.3, 1.0, -1.0, 2.0, f64::NAN] {
        // Scalar parts that are signed zeros, negative, beyond 1 (not a unit quaternion).
        for k in 0..4 {
            for j in 0..4 {
                q.push(if j == k {
                    [s, 0.6, 0.0, 0.8]
                } else {
                    [0.5, 0.5, 0.5, 0.5]
                });
            }
        }
    }
    // Beyond the polynomial's domain (|v|²/(1 + |s|)² ≥ 65/64), and the zero quaternion.
    for v in [
        [0.0, 2.0, 0.0, 0.0],
        [0.1, 3.0, 1.0, 0.0],
        [-1e-3, 0.0, 0.0, 1.1],
    ] {
        q.extend([v, [0.5; 4], [0.5; 4], [0.5; 4]]);
    }
    q.push([0.0; 4]);
    q.push([2.0, 0.0, 0.0, 0.0]);
    for path in paths() {
        let avx = take(path);
        let mut e = vec![[0.0; 4]; w.len()];
        b::quat_exp(&w, &mut e).unwrap();
        for (e, w) in e.iter().zip(&w) {
            assert!(same(e, &k::quat_exp(w)), "exp {w:?} ({avx})");
        }
        let mut l = vec![[0.0; 3]; q.len()];
        b::quat_log(&q, &mut l).unwrap();
        for (l, q) in l.iter().zip(&q) {
            assert!(same(l, &k::quat_log(q)), "log {q:?} ({avx})");
        }
        // And the logarithms of the exponentials (unit quaternions of every angle).
        let mut l = vec![[0.0; 3]; e.len()];
        b::quat_log(&e, &mut l).unwrap();
        for (l, q) in l.iter().zip(&e) {
            assert!(same(l, &k::quat_log(q)), "log {q:?} ({avx})");
        }
    }
    take(PATHS[2]);
}

/// R → rpy (zyx, xyz, yxz) and R → ZYZ Euler run on lanes (`so3_to_rpy_zyx_lanes` …: the
/// singular branch as selects, pose's atan2 in every lane): each element is the scalar kernel's
/// bits, at and near gimbal lock
/// (pitch ±π/2), at roll/yaw ±π and 0 (signed zeros), at exact rotations about one axis, on
/// matrices that are not rotations, with an infinity or NaN entry — each in every position
/// of a group of eight, on every path (SSE2, AVX, AVX-512).
#[test]
fn rpy_lanes_are_the_scalar_kernels_bits() {
    let _path = exclusive();
    let mut r = Rng(17);
    let h = core::f64::consts::FRAC_PI_2;
    let pi = core::f64::consts::PI;
    let mut special: Vec<[f64; 9]> = Vec::new();
    for p in [h, -h, h - 1e-8, -h + 1e-12, h - 2e-8, 0.0, -0.0, 1e-300] {
        for a in [0.0, -0.0, pi, -pi, 1.0, pi - 1e-10] {
            special.push(k::so3_from_rpy_zyx(&[a, p, 0.5]));
            special.push(k::so3_from_rpy_zyx(&[0.5, p, a]));
        }
    }
    let mut odd = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    special.push(odd);
    odd[7] = -0.0;
    odd[8] = -1.0;
    special.push(odd);
    special.push([0.0; 9]);
    special.push([2.0; 9]);
    special.push([f64::NAN; 9]);
    let mut inf = k::so3_from_rpy_zyx(&[0.3, 0.2, 0.1]);
    inf[0] = f64::INFINITY;
    special.push(inf);
    // And near the other orders' and ZYZ's singular points.
    special.extend([
        k::so3_from_rpy_xyz(&[0.3, h, 0.2]),
        k::so3_from_rpy_xyz(&[0.3, -h, -0.0]),
        k::so3_from_rpy_yxz(&[0.3, h, pi]),
        k::so3_from_rpy_yxz(&[0.3, -h + 1e-12, 0.2]),
        k::so3_from_eul(&[0.3, 0.0, 0.2]),
        k::so3_from_eul(&[0.3, 1e-12, 0.2]),
        k::so3_from_eul(&[0.3, pi, 0.2]),
        k::so3_from_eul(&[-0.0, pi - 1e-10, pi]),
    ]);
    let m = in_every_position(&special, || {
        k::so3_from_rpy_zyx(&[3.0 * r.f(), 1.5 * r.f(), 3.0 * r.f()])
    });
    let same = |a: &[f64; 3], b: &[f64; 3]| same_bits(a, b);
    type Angles = (
        fn(&[[f64; 9]], &mut [[f64; 3]]) -> Result<(), b::LengthMismatch>,
        fn(&[f64; 9]) -> [f64; 3],
    );
    let all: [Angles; 4] = [
        (b::so3_to_rpy_zyx, k::so3_to_rpy_zyx),
        (b::so3_to_rpy_xyz, k::so3_to_rpy_xyz),
        (b::so3_to_rpy_yxz, k::so3_to_rpy_yxz),
        (b::so3_to_eul, k::so3_to_eul),
    ];
    for path in paths() {
        let avx = take(path);
        for (i, (batch, scalar)) in all.iter().enumerate() {
            let mut o = vec![[0.0; 3]; m.len()];
            batch(&m, &mut o).unwrap();
            for (o, m) in o.iter().zip(&m) {
                assert!(same(o, &scalar(m)), "order {i}: {m:?} ({avx})");
            }
        }
    }
    take(PATHS[2]);
}

/// R → q over structure of arrays, and on AVX-512 over arrays of structures, runs on lanes
/// (`quat_from_matrix_lanes`: Shepperd's case chosen per lane, its square root's argument and
/// numerators selected): each element is the scalar kernel's bits in each of the four cases,
/// at their boundaries (trace 0, equal diagonal entries), at θ = 0, 1e-12, 1e-8, π − 1e-10
/// and π about the axes and between them, with signed zeros, on matrices that are not
/// rotations (a negative square-root argument), with an infinity or NaN entry — each in
/// every position of a group of eight, on every path (SSE2, AVX, AVX-512); over arrays of
/// structures also at every length up to 17 from every start in a group of eight.
#[test]
fn matrix_to_quaternion_lanes_are_the_scalar_kernels_bits() {
    let _path = exclusive();
    let mut r = Rng(23);
    let pi = core::f64::consts::PI;
    let mut special: Vec<[f64; 9]> = Vec::new();
    let s3 = 1.0 / 3f64.sqrt();
    let axes = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [s3, s3, s3],
        [s3, -s3, s3],
        [
            0.0,
            -core::f64::consts::FRAC_1_SQRT_2,
            core::f64::consts::FRAC_1_SQRT_2,
        ],
    ];
    for a in axes {
        for th in [
            0.0,
            1e-12,
            1e-8,
            0.5,
            2.0,
            pi / 2.0,
            2.0 * pi / 3.0,
            pi - 1e-10,
            pi,
        ] {
            for sgn in [1.0, -1.0] {
                let w = a.map(|x| sgn * th * x);
                special.push(k::quat_to_matrix(&k::quat_exp(&w)));
            }
        }
    }
    // Exact boundaries: trace 0 (a rotation of 2π/3 about a diagonal, entries exact), equal
    // diagonal entries with a non-positive trace, signed zeros.
    special.push([0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    special.push([-0.0, 1.0, -0.0, -0.0, -0.0, 1.0, 1.0, -0.0, -0.0]);
    special.push([-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0]);
    special.push([-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]);
    special.push([1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0]);
    special.push([-0.5, 0.0, 0.0, 0.0, -0.5, 0.0, 0.0, 0.0, -0.5]);
    special.push([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    special.push([0.0; 9]);
    special.push([-2.0, 0.0, 0.0, 0.0, -2.0, 0.0, 0.0, 0.0, -2.0]);
    special.push([f64::NAN; 9]);
    let mut odd = k::quat_to_matrix(&r.quat());
    odd[4] = f64::INFINITY;
    special.push(odd);
    odd[4] = f64::NAN;
    special.push(odd);
    let mut m = in_every_position(&special, || k::quat_to_matrix(&r.quat()));
    m.extend((0..10_000).map(|_| k::quat_to_matrix(&r.quat())));
    for path in paths() {
        let avx = take(path);
        let f = fields(&m);
        let o = soa_out(m.len(), |o| b::quat_from_matrix_soa(ins(&f), o).unwrap());
        for (o, m) in o.iter().zip(&m) {
            assert!(
                same_bits(o, &k::quat_from_matrix(m)),
                "{m:?} ({avx}): {o:?}"
            );
        }
        let mut o = vec![[0.0; 4]; m.len()];
        b::quat_from_matrix(&m, &mut o).unwrap();
        for (o, m) in o.iter().zip(&m) {
            assert!(
                same_bits(o, &k::quat_from_matrix(m)),
                "AoS {m:?} ({avx}): {o:?}"
            );
        }
        for lo in 0..8 {
            for len in 0..=17 {
                let (m, o) = (&m[lo..lo + len], &mut o[..len]);
                o.fill([f64::NAN; 4]);
                b::quat_from_matrix(m, o).unwrap();
                assert!(
                    o.iter()
                        .zip(m)
                        .all(|(o, m)| same_bits(o, &k::quat_from_matrix(m))),
                    "AoS from {lo}, {len} ({avx})"
                );
            }
        }
        // f32 takes the scalar kernel on every path (the transposition is f64's).
        let m32: Vec<[f32; 9]> = m.iter().map(|m| m.map(|x| x as f32)).collect();
        let mut o32 = vec![[0.0f32; 4]; m32.len()];
        b::quat_from_matrix(&m32, &mut o32).unwrap();
        assert!(
            o32.iter()
                .zip(&m32)
                .all(|(o, m)| same_bits(&o.map(f64::from), &k::quat_from_matrix(m).map(f64::from))),
            "f32 ({avx})"
        );
    }
    take(PATHS[2]);
}

/// Structure of arrays from an array of structures: one slice a field.
fn fields<const A: usize>(v: &[[f64; A]]) -> Vec<Vec<f64>> {
    (0..A).map(|j| v.iter().map(|e| e[j]).collect()).collect()
}

/// The slices of `fields`, borrowed as a batch takes them.
fn ins<const A: usize>(f: &[Vec<f64>]) -> [&[f64]; A] {
    core::array::from_fn(|j| f[j].as_slice())
}

/// Runs a structure-of-arrays batch on outputs of `n` elements, returned as structures.
fn soa_out<const O: usize>(n: usize, run: impl FnOnce([&mut [f64]; O])) -> Vec<[f64; O]> {
    let mut f = vec![vec![0.0; n]; O];
    let out: [&mut [f64]; O] = f
        .iter_mut()
        .map(|v| v.as_mut_slice())
        .collect::<Vec<_>>()
        .try_into()
        .unwrap();
    run(out);
    (0..n).map(|i| core::array::from_fn(|j| f[j][i])).collect()
}

/// The structure-of-arrays conversions and compositions equal the scalar kernels bit for
/// bit (rpy → R: its lane kernel, as the array-of-structures batch), at every length modulo
/// eight, on every path (SSE2, AVX, AVX-512); a field of the wrong length is an error.
#[test]
fn structure_of_arrays_batches_equal_the_scalar_kernels() {
    let _path = exclusive();
    let mut r = Rng(5);
    // And 100,003: past PARALLEL_MIN, so split over the cores with rayon, its last chunk
    // three elements past a multiple of four.
    const { assert!(100_003 >= b::PARALLEL_MIN && 100_003 % b::CHUNK % 4 == 3) };
    for n in [0, 1, 2, 3, 4, 5, 6, 7, 13, 1001, 100_003] {
        let qs: Vec<[f64; 4]> = (0..n).map(|_| r.quat()).collect();
        let qs2: Vec<[f64; 4]> = (0..n).map(|_| r.quat()).collect();
        let ws: Vec<[f64; 3]> = (0..n)
            .map(|_| [r.f(), r.f(), r.f()].map(|x| 2.0 * x))
            .collect();
        let ts: Vec<[f64; 12]> = (0..n).map(|_| r.se3()).collect();
        let ts2: Vec<[f64; 12]> = (0..n).map(|_| r.se3()).collect();
        let rs: Vec<[f64; 9]> = ts.iter().map(|t| t[..9].try_into().unwrap()).collect();
        let rs2: Vec<[f64; 9]> = ts2.iter().map(|t| t[..9].try_into().unwrap()).collect();
        let vq = |q: &[f64; 4], t: &[f64; 12]| -> [f64; 7] {
            [q[0], q[1], q[2], q[3], t[9], t[10], t[11]]
        };
        let vs: Vec<[f64; 7]> = qs.iter().zip(&ts).map(|(q, t)| vq(q, t)).collect();
        let vs2: Vec<[f64; 7]> = qs2.iter().zip(&ts2).map(|(q, t)| vq(q, t)).collect();
        let tw = |w: &[f64; 3], t: &[f64; 12]| [w[0], w[1], w[2], t[9], t[10], t[11]];
        let udq: Vec<[f64; 8]> = ws
            .iter()
            .zip(&ts)
            .map(|(w, t)| k::udq_exp(&tw(w, t)))
            .collect();
        let udq2: Vec<[f64; 8]> = ws
            .iter()
            .zip(&ts2)
            .map(|(w, t)| k::udq_exp(&tw(w, t)))
            .collect();
        let se2: Vec<[f64; 4]> = ws.iter().map(k::se2_exp).collect();
        let se2b: Vec<[f64; 4]> = ws.iter().map(|w| k::se2_exp(&[w[1], w[2], w[0]])).collect();
        for path in paths() {
            take(path);
            let (fq, fw, ft, fv) = (fields(&qs), fields(&ws), fields(&ts), fields(&vs));
            let e = soa_out(n, |o| b::quat_exp_soa(ins(&fw), o).unwrap());
            assert!(e.iter().zip(&ws).all(|(e, w)| *e == k::quat_exp(w)));
            let l = soa_out(n, |o| b::quat_log_soa(ins(&fq), o).unwrap());
            assert!(l.iter().zip(&qs).all(|(l, q)| *l == k::quat_log(q)));
            let m = soa_out(n, |o| b::quat_to_matrix_soa(ins(&fq), o).unwrap());
            assert!(m.iter().zip(&qs).all(|(m, q)| *m == k::quat_to_matrix(q)));
            let rpy = soa_out(n, |o| b::so3_from_rpy_zyx_soa(ins(&fw), o).unwrap());
            let mut aos = vec![[0.0; 9]; n];
            b::so3_from_rpy_zyx(&ws, &mut aos).unwrap();
            assert_eq!(rpy, aos);
            let fr = fields(&rs);
            let a = soa_out(n, |o| b::so3_to_rpy_zyx_soa(ins(&fr), o).unwrap());
            assert!(a.iter().zip(&rs).all(|(a, m)| *a == k::so3_to_rpy_zyx(m)));
            let q = soa_out(n, |o| b::quat_from_matrix_soa(ins(&fr), o).unwrap());
            assert!(q.iter().zip(&rs).all(|(q, m)| *q == k::quat_from_matrix(m)));
            let i = soa_out(n, |o| b::se3_inverse_soa(ins(&ft), o).unwrap());
            assert!(i.iter().zip(&ts).all(|(i, t)| *i == k::se3_inverse(t)));
            let i = soa_out(n, |o| b::quat_inverse_soa(ins(&fq), o).unwrap());
            assert!(i.iter().zip(&qs).all(|(i, q)| *i == k::quat_inverse(q)));
            let i = soa_out(n, |o| b::vq_inverse_soa(ins(&fv), o).unwrap());
            assert!(i.iter().zip(&vs).all(|(i, v)| *i == k::vq_inverse(v)));
            macro_rules! pair {
                ($batch:ident, $kernel:ident, $a:expr, $b:expr) => {{
                    let (fa, fb) = (fields($a), fields($b));
                    let c = soa_out(n, |o| b::$batch(ins(&fa), ins(&fb), o).unwrap());
                    let want = $a.iter().zip($b.iter()).map(|(x, y)| k::$kernel(x, y));
                    assert!(c.iter().copied().eq(want), "{} at {n}", stringify!($batch));
                }};
            }
            pair!(se3_compose_soa, se3_compose, &ts, &ts2);
            pair!(so3_compose_soa, so3_compose, &rs, &rs2);
            pair!(quat_compose_soa, quat_compose, &qs, &qs2);
            pair!(vq_compose_soa, vq_compose, &vs, &vs2);
            pair!(udq_compose_soa, udq_compose, &udq, &udq2);
            pair!(se2_compose_soa, se2_compose, &se2, &se2b);
        }
    }
    take(PATHS[2]);
    // A field of the wrong length, in and out.
    let (x, short) = (vec![0.0; 5], vec![0.0; 4]);
    let mut o: [Vec<f64>; 4] = core::array::from_fn(|_| vec![0.0; 5]);
    let [o0, o1, o2, o3] = &mut o;
    assert_eq!(
        b::quat_exp_soa([&x, &short, &x], [o0, o1, o2, o3]),
        Err(b::LengthMismatch {
            input: 5,
            output: 4
        })
    );
    let mut o: [Vec<f64>; 4] = core::array::from_fn(|_| vec![0.0; 5]);
    let [o0, o1, o2, o3] = &mut o;
    let mut o3s = o3[..4].to_vec();
    assert!(b::quat_exp_soa([&x, &x, &x], [o0, o1, o2, &mut o3s]).is_err());
    let q = [&x[..], &x, &x, &short];
    let mut c: [Vec<f64>; 4] = core::array::from_fn(|_| vec![0.0; 5]);
    let [c0, c1, c2, c3] = &mut c;
    assert!(b::quat_compose_soa([&x, &x, &x, &x], q, [c0, c1, c2, c3]).is_err());
}

/// In f32 the lane batches (exp, log, R → rpy, rpy → R; F32x4, each lane the scalar f32
/// function) equal the f32 kernels bit for bit — the sine and cosine in f64 rounded once, as
/// the f32 kernel's are not, so rpy → R within 2 ulp of 1.
#[test]
fn f32_lane_batches_equal_the_f32_kernels() {
    let mut r = Rng(23);
    let n = 1003;
    let f = |v: &[f64]| -> Vec<f32> { v.iter().map(|&x| x as f32).collect() };
    let ws: Vec<[f32; 3]> = (0..n)
        .map(|_| {
            f(&[4.0 * r.f(), 4.0 * r.f(), 4.0 * r.f()])
                .try_into()
                .unwrap()
        })
        .collect();
    let qs: Vec<[f32; 4]> = (0..n).map(|_| f(&r.quat()).try_into().unwrap()).collect();
    let ms: Vec<[f32; 9]> = (0..n)
        .map(|_| f(&k::quat_to_matrix(&r.quat())).try_into().unwrap())
        .collect();
    let same = |a: &[f32], b: &[f32]| {
        a.iter()
            .zip(b)
            .all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()))
    };
    let mut q = vec![[0.0f32; 4]; n];
    b::quat_exp(&ws, &mut q).unwrap();
    assert!(q.iter().zip(&ws).all(|(q, w)| same(q, &k::quat_exp(w))));
    let mut w = vec![[0.0f32; 3]; n];
    b::quat_log(&qs, &mut w).unwrap();
    assert!(w.iter().zip(&qs).all(|(w, q)| same(w, &k::quat_log(q))));
    b::so3_to_rpy_zyx(&ms, &mut w).unwrap();
    assert!(w
        .iter()
        .zip(&ms)
        .all(|(w, m)| same(w, &k::so3_to_rpy_zyx(m))));
    let mut m = vec![[0.0f32; 9]; n];
    b::so3_from_rpy_zyx(&ws, &mut m).unwrap();
    for (m, a) in m.iter().zip(&ws) {
        let s = k::so3_from_rpy_zyx(a);
        assert!(m
            .iter()
            .zip(s)
            .all(|(x, y)| (x - y).abs() <= 2.0 * f32::EPSILON));
    }
}

/// Runs a structure-of-arrays batch on `input`'s fields, each field (inputs, then outputs)
/// starting `at[j]` values into a 64-byte line of its own, all in one buffer — the outputs
/// after the inputs, or (`outputs_first`) before them, so that the batch meets outputs
/// both a little above and a little below its inputs modulo 4 KB — with NaN all around the
/// outputs; checks each element against `want` bit for bit and that nothing outside the
/// outputs was written.
fn check_placed<const A: usize, const O: usize>(
    input: &[[f64; A]],
    at: &[usize],
    outputs_first: bool,
    run: impl FnOnce([&[f64]; A], [&mut [f64]; O]),
    want: impl Fn(&[f64; A]) -> [f64; O],
    what: &str,
) {
    let n = input.len();
    let stride = (n + 16).next_multiple_of(8);
    let mut buf = vec![f64::NAN; stride * (A + O) + 8];
    let base = buf.as_ptr().align_offset(64);
    let slot = |j: usize| {
        let s = if outputs_first { (j + O) % (A + O) } else { j };
        base + s * stride + at[j]
    };
    for (j, f) in fields(input).iter().enumerate() {
        buf[slot(j)..slot(j) + n].copy_from_slice(f);
    }
    let os: Vec<usize> = (A..A + O).map(slot).collect();
    {
        // Every field split off the one buffer, in address order.
        let mut order: Vec<usize> = (0..A + O).collect();
        order.sort_by_key(|&j| slot(j));
        let mut piece: Vec<Option<&mut [f64]>> = (0..A + O).map(|_| None).collect();
        let (mut rest, mut used) = (&mut buf[..], 0);
        for j in order {
            let (f, tail) = rest[slot(j) - used..].split_at_mut(n);
            piece[j] = Some(f);
            (rest, used) = (tail, slot(j) + n);
        }
        let mut piece = piece.into_iter().map(Option::unwrap_or_default);
        let ins: [&[f64]; A] = core::array::from_fn(|_| &*piece.next().unwrap_or_default());
        let outs: [&mut [f64]; O] = core::array::from_fn(|_| piece.next().unwrap_or_default());
        run(ins, outs);
    }
    for (i, x) in input.iter().enumerate() {
        let w = want(x);
        let got: [f64; O] = core::array::from_fn(|j| buf[os[j] + i]);
        assert!(
            same_bits(&got, &w),
            "{what} at {at:?}, {n} long, element {i}: {got:?}"
        );
    }
    let field = |x: usize| (0..A + O).any(|j| (slot(j)..slot(j) + n).contains(&x));
    assert!(
        (0..buf.len()).all(|x| field(x) || buf[x].is_nan()),
        "{what} wrote outside its outputs: at {at:?}, {n} long"
    );
}

/// The structure-of-arrays batches whose AVX-512 path reads and writes by whole lines
/// (`batch/realign.rs`: the actions, R ↔ q, the quaternion and VQPose inverses) equal the scalar kernels bit for bit wherever each field starts in
/// its line — each input and output field at its own offset (all equal, all different,
/// mixed), at every length 0–40 (blocks of eight, their ends, lines wholly or partly
/// inside a field) — and write nothing outside their outputs, on every path.
#[test]
fn structure_of_arrays_fields_anywhere_in_their_lines_equal_the_scalar_kernels() {
    let _path = exclusive();
    let mut r = Rng(41);
    let t = r.se3();
    let q = r.quat();
    let v: [f64; 7] = k::vq_from_se3(&t);
    let rot: [f64; 9] = t[..9].try_into().unwrap();
    let mut offsets: Vec<[usize; 14]> = (0..8).map(|s| [s; 14]).collect();
    offsets.extend((0..8).map(|s| core::array::from_fn(|j| (j + s) % 8)));
    offsets.extend((0..8).map(|s| core::array::from_fn(|j| (3 * j + s) % 8)));
    offsets.push(core::array::from_fn(|j| [0, 2, 4, 6][j % 4]));
    let pts: Vec<[f64; 3]> = (0..40).map(|_| [r.f(), r.f(), r.f()]).collect();
    let mats: Vec<[f64; 9]> = (0..40).map(|_| k::quat_to_matrix(&r.quat())).collect();
    let quats: Vec<[f64; 4]> = (0..40).map(|_| r.quat()).collect();
    let vqs: Vec<[f64; 7]> = (0..40)
        .map(|_| {
            let (q, t) = (r.quat(), [r.f(), r.f(), r.f()]);
            [q[0], q[1], q[2], q[3], t[0], t[1], t[2]]
        })
        .collect();
    for path in paths() {
        let name = take(path);
        for n in 0..=40 {
            let (p, m) = (&pts[..n], &mats[..n]);
            let (qs, vs) = (&quats[..n], &vqs[..n]);
            for (at, first) in offsets.iter().flat_map(|a| [(a, false), (a, true)]) {
                // Each batch (its leading arguments), its input, and the scalar kernel.
                macro_rules! each {
                    ($($batch:ident($($a:expr),*), $input:expr, $want:expr;)*) => {$(
                        check_placed(
                            $input,
                            at,
                            first,
                            |i, o| b::$batch($($a,)* i, o).unwrap(),
                            $want,
                            &format!("{} ({name}, outputs first: {first})", stringify!($batch)),
                        );
                    )*};
                }
                each! {
                    se3_act_soa(&t), p, |x| k::se3_act(&t, x);
                    so3_act_soa(&rot), p, |x| k::so3_act(&rot, x);
                    quat_act_soa(&q), p, |x| k::quat_act(&q, x);
                    vq_act_soa(&v), p, |x| k::vq_act(&v, x);
                    quat_from_matrix_soa(), m, k::quat_from_matrix;
                    quat_to_matrix_soa(), qs, k::quat_to_matrix;
                    quat_inverse_soa(), qs, k::quat_inverse;
                    vq_inverse_soa(), vs, k::vq_inverse;
                }
            }
        }
    }
    take(PATHS[2]);
}
