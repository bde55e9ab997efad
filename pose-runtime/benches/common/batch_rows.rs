//! The batch rows: each batch against per-element nalgebra and glam loops over the same data,
//! in turn, the fastest of several rounds kept; and the copy floor — a plain copy of as many
//! bytes as the batch writes, from its input, and for a batch of two inputs (the
//! compositions) a plain read of the second: the batch's own memory traffic, the memory's own
//! limit for a transform that reads and writes every element. Rows of 1M elements
//! (memory-bound for the actions) and of 4,096 (in cache) print as `row  pose … ms   nalgebra
//! ratio   glam ratio   copy floor …`, ratios as other ÷ pose (above 1: pose is faster) and
//! pose ÷ floor. The `batches` and `ratios` benches print them.

use nalgebra as na;
use pose_runtime::batch as b;
use pose_runtime::kernels as k;
use std::hint::black_box;
use std::time::Instant;

use super::Rng;

/// The fastest of `rounds` rounds of each closure, run in turn (seconds per call).
fn race(rounds: usize, reps: usize, fs: &mut [&mut dyn FnMut()]) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; fs.len()];
    for _ in 0..rounds {
        for (i, f) in fs.iter_mut().enumerate() {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            best[i] = best[i].min(t.elapsed().as_secs_f64() / reps as f64);
        }
    }
    best
}

/// Every element read once, as a plain pass at the memory's pace: the sums of each entry
/// (N independent sums, so the additions do not chain).
fn read_all<const N: usize>(x: &[[f64; N]]) -> [f64; N] {
    let mut acc = [0.0; N];
    for a in x {
        for (s, v) in acc.iter_mut().zip(a) {
            *s += v;
        }
    }
    acc
}

/// The twelve slices of a structure-of-arrays trajectory.
fn fields12(f: &[Vec<f64>; 12]) -> [&[f64]; 12] {
    core::array::from_fn(|j| f[j].as_slice())
}

/// `t[0]` is pose, the last the copy floor (if `floor`), the rest the others.
fn report(row: &str, names: &[&str], t: &[f64], floor: bool) {
    let n = if floor { t.len() - 1 } else { t.len() };
    let others: Vec<String> = names[1..n]
        .iter()
        .zip(&t[1..n])
        .map(|(name, x)| format!("{name} {:.2}", x / t[0]))
        .collect();
    let f = if floor {
        format!(
            "   copy floor {:.3} ms (pose {:.2}× it)",
            t[n] * 1e3,
            t[0] / t[n]
        )
    } else {
        String::new()
    };
    println!(
        "{row:26} pose {:8.3} ms   {}{f}",
        t[0] * 1e3,
        others.join("   ")
    );
}

/// Every batch row at `n` elements: the fastest of `rounds` rounds of `reps` calls each.
/// A round of a path on AVX-512 is to be long enough (4,096 elements: 200 calls, 0.6 ms
/// and more) for the processor's 512-bit units to be up to speed again after the other
/// contenders' code (they start slowly after a pause): with 50 calls (0.15 ms) 4,096
/// points by one SE3 over structure of arrays measured 0.97–1.24 ns a point, with 200
/// 0.77 — the AVX2 path 1.49 either way.
pub fn rows(n: usize, rounds: usize, reps: usize) {
    let mut r = Rng(11);
    let q: [f64; 4] = r.quat();
    let mut t = [0.0; 12];
    t[..9].copy_from_slice(&k::quat_to_matrix(&q));
    t[9..].copy_from_slice(&[0.5, -1.0, 2.0]);
    let vq = k::vq_from_se3(&t);
    let pts: Vec<[f64; 3]> = (0..n).map(|_| [r.f(), r.f(), r.f()]).collect();
    let na_pts: Vec<na::Point3<f64>> = pts.iter().map(|p| na::Point3::from(*p)).collect();
    let gl_pts: Vec<glam::DVec3> = pts.iter().map(|p| glam::DVec3::from_array(*p)).collect();
    let na_rot = na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(&t[..9]));
    let na_isom =
        na::IsometryMatrix3::from_parts(na::Translation3::new(t[9], t[10], t[11]), na_rot);
    let na_iso = na::Isometry3::from_parts(
        na::Translation3::new(t[9], t[10], t[11]),
        na::UnitQuaternion::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3])),
    );
    let gl_aff = glam::DAffine3::from_mat3_translation(
        glam::DMat3::from_cols_array(&na_rot.matrix().as_slice().try_into().unwrap()),
        glam::DVec3::new(t[9], t[10], t[11]),
    );
    let gl_q = glam::DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
    let gl_t = glam::DVec3::new(t[9], t[10], t[11]);
    let mut out = vec![[0.0; 3]; n];
    let mut floor3 = vec![[0.0; 3]; n];
    let mut na_out = vec![na::Point3::origin(); n];
    let mut gl_out = vec![glam::DVec3::ZERO; n];

    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || b::se3_act(&t, &pts, &mut out).unwrap(),
            &mut || {
                for (o, p) in na_out.iter_mut().zip(&na_pts) {
                    *o = na_isom * p;
                }
            },
            &mut || {
                for (o, p) in gl_out.iter_mut().zip(&gl_pts) {
                    *o = gl_aff.transform_point3(*p);
                }
            },
            &mut || floor3.copy_from_slice(&pts),
        ],
    );
    black_box((&out, &na_out, &gl_out));
    report(
        &format!("SE3 · {n} points"),
        &["pose", "nalgebra", "glam"],
        &tm,
        true,
    );
    let cols: [Vec<f64>; 3] = core::array::from_fn(|c| pts.iter().map(|p| p[c]).collect());
    let mut ocols: [Vec<f64>; 3] = core::array::from_fn(|_| vec![0.0; n]);
    let mut fcols: [Vec<f64>; 3] = core::array::from_fn(|_| vec![0.0; n]);
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || {
                let [x, y, z] = &mut ocols;
                b::se3_act_soa(&t, [&cols[0], &cols[1], &cols[2]], [x, y, z]).unwrap()
            },
            &mut || {
                for (o, p) in na_out.iter_mut().zip(&na_pts) {
                    *o = na_isom * p;
                }
            },
            &mut || {
                for (o, p) in gl_out.iter_mut().zip(&gl_pts) {
                    *o = gl_aff.transform_point3(*p);
                }
            },
            &mut || {
                for c in 0..3 {
                    fcols[c].copy_from_slice(&cols[c]);
                }
            },
        ],
    );
    black_box((&ocols, &na_out, &gl_out));
    report(
        &format!("SE3 · {n} points, SoA"),
        &["pose", "nalgebra", "glam"],
        &tm,
        true,
    );
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || b::vq_act(&vq, &pts, &mut out).unwrap(),
            &mut || {
                for (o, p) in na_out.iter_mut().zip(&na_pts) {
                    *o = na_iso * p;
                }
            },
            &mut || {
                for (o, p) in gl_out.iter_mut().zip(&gl_pts) {
                    *o = gl_q * *p + gl_t;
                }
            },
            &mut || floor3.copy_from_slice(&pts),
        ],
    );
    black_box((&out, &na_out, &gl_out));
    report(
        &format!("VQPose · {n} points"),
        &["pose", "nalgebra", "glam"],
        &tm,
        true,
    );
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || {
                let [x, y, z] = &mut ocols;
                b::vq_act_soa(&vq, [&cols[0], &cols[1], &cols[2]], [x, y, z]).unwrap()
            },
            &mut || {
                for (o, p) in na_out.iter_mut().zip(&na_pts) {
                    *o = na_iso * p;
                }
            },
            &mut || {
                for (o, p) in gl_out.iter_mut().zip(&gl_pts) {
                    *o = gl_q * *p + gl_t;
                }
            },
            &mut || {
                for c in 0..3 {
                    fcols[c].copy_from_slice(&cols[c]);
                }
            },
        ],
    );
    black_box((&ocols, &na_out, &gl_out));
    report(
        &format!("VQPose · {n} points, SoA"),
        &["pose", "nalgebra", "glam"],
        &tm,
        true,
    );

    // Compositions of two trajectories.
    let poses: Vec<[f64; 12]> = (0..n)
        .map(|_| {
            let mut a = [0.0; 12];
            a[..9].copy_from_slice(&k::quat_to_matrix(&r.quat()));
            a[9..].copy_from_slice(&[r.f(), r.f(), r.f()]);
            a
        })
        .collect();
    let poses2: Vec<[f64; 12]> = poses.iter().rev().copied().collect();
    let na_p = |a: &[f64; 12]| {
        na::IsometryMatrix3::from_parts(
            na::Translation3::new(a[9], a[10], a[11]),
            na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(&a[..9])),
        )
    };
    let na_a: Vec<_> = poses.iter().map(na_p).collect();
    let na_b: Vec<_> = poses2.iter().map(na_p).collect();
    let gl_p = |a: &[f64; 12]| {
        glam::DAffine3::from_mat3_translation(
            glam::DMat3::from_cols_array(&[a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]]),
            glam::DVec3::new(a[9], a[10], a[11]),
        )
    };
    let gl_a: Vec<_> = poses.iter().map(gl_p).collect();
    let gl_b: Vec<_> = poses2.iter().map(gl_p).collect();
    let mut o12 = vec![[0.0; 12]; n];
    let mut floor12 = vec![[0.0; 12]; n];
    let mut na_o = na_a.clone();
    let mut gl_o = gl_a.clone();
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || b::se3_compose(&poses, &poses2, &mut o12).unwrap(),
            &mut || {
                for ((o, x), y) in na_o.iter_mut().zip(&na_a).zip(&na_b) {
                    *o = x * y;
                }
            },
            &mut || {
                for ((o, x), y) in gl_o.iter_mut().zip(&gl_a).zip(&gl_b) {
                    *o = *x * *y;
                }
            },
            &mut || {
                floor12.copy_from_slice(&poses);
                black_box(read_all(&poses2));
            },
        ],
    );
    black_box((&o12, &na_o, &gl_o));
    report(
        &format!("{n} SE3 compositions"),
        &["pose", "nalgebra", "glam"],
        &tm,
        true,
    );
    // The same compositions as structure of arrays (twelve slices a trajectory).
    let fa: [Vec<f64>; 12] = core::array::from_fn(|j| poses.iter().map(|p| p[j]).collect());
    let fb: [Vec<f64>; 12] = core::array::from_fn(|j| poses2.iter().map(|p| p[j]).collect());
    let mut fo: [Vec<f64>; 12] = core::array::from_fn(|_| vec![0.0; n]);
    let mut ff: [Vec<f64>; 12] = core::array::from_fn(|_| vec![0.0; n]);
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || {
                let out: [&mut [f64]; 12] = {
                    let mut it = fo.iter_mut();
                    core::array::from_fn(|_| it.next().unwrap().as_mut_slice())
                };
                b::se3_compose_soa(fields12(&fa), fields12(&fb), out).unwrap()
            },
            &mut || {
                for ((o, x), y) in na_o.iter_mut().zip(&na_a).zip(&na_b) {
                    *o = x * y;
                }
            },
            &mut || {
                for ((o, x), y) in gl_o.iter_mut().zip(&gl_a).zip(&gl_b) {
                    *o = *x * *y;
                }
            },
            &mut || {
                for j in 0..12 {
                    ff[j].copy_from_slice(&fa[j]);
                    black_box(read_all(fb[j].as_chunks::<8>().0));
                }
            },
        ],
    );
    black_box((&fo, &na_o, &gl_o));
    report(
        &format!("{n} SE3 compositions, SoA"),
        &["pose", "nalgebra", "glam"],
        &tm,
        true,
    );

    // Conversions.
    let rpys: Vec<[f64; 3]> = (0..n)
        .map(|_| [3.0 * r.f(), 1.5 * r.f(), 3.0 * r.f()])
        .collect();
    let mats: Vec<[f64; 9]> = poses.iter().map(|a| a[..9].try_into().unwrap()).collect();
    let na_rots: Vec<na::Rotation3<f64>> = na_a.iter().map(|p| p.rotation).collect();
    let mut o9 = vec![[0.0; 9]; n];
    let mut na_r = na_rots.clone();
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || b::so3_from_rpy_zyx(&rpys, &mut o9).unwrap(),
            &mut || {
                for (o, v) in na_r.iter_mut().zip(&rpys) {
                    *o = na::Rotation3::from_euler_angles(v[0], v[1], v[2]);
                }
            },
        ],
    );
    black_box((&o9, &na_r));
    report(&format!("{n} rpy → R"), &["pose", "nalgebra"], &tm, false);
    let mut na_e = vec![(0.0, 0.0, 0.0); n];
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || b::so3_to_rpy_zyx(&mats, &mut out).unwrap(),
            &mut || {
                for (o, m) in na_e.iter_mut().zip(&na_rots) {
                    *o = m.euler_angles();
                }
            },
        ],
    );
    black_box((&out, &na_e));
    report(&format!("{n} R → rpy"), &["pose", "nalgebra"], &tm, false);
    let mut o4 = vec![[0.0; 4]; n];
    let mut na_q = vec![na::UnitQuaternion::identity(); n];
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || b::quat_from_matrix(&mats, &mut o4).unwrap(),
            &mut || {
                for (o, m) in na_q.iter_mut().zip(&na_rots) {
                    *o = na::UnitQuaternion::from_rotation_matrix(m);
                }
            },
        ],
    );
    black_box((&o4, &na_q));
    report(&format!("{n} R → q"), &["pose", "nalgebra"], &tm, false);
    let fm: Vec<Vec<f64>> = (0..9)
        .map(|j| mats.iter().map(|m| m[j]).collect())
        .collect();
    let mut fq: [Vec<f64>; 4] = core::array::from_fn(|_| vec![0.0; n]);
    let tm = race(
        rounds,
        reps,
        &mut [
            &mut || {
                let ins: [&[f64]; 9] = core::array::from_fn(|j| fm[j].as_slice());
                b::quat_from_matrix_soa(ins, fq.each_mut().map(|v| v.as_mut_slice())).unwrap()
            },
            &mut || {
                for (o, m) in na_q.iter_mut().zip(&na_rots) {
                    *o = na::UnitQuaternion::from_rotation_matrix(m);
                }
            },
        ],
    );
    black_box((&fq, &na_q));
    report(&format!("{n} R → q SoA"), &["pose", "nalgebra"], &tm, false);
    let ws: Vec<[f64; 3]> = rpys.clone();
    let na_ws: Vec<na::Vector3<f64>> = ws.iter().map(|w| na::Vector3::from(*w)).collect();
    let tm = race(
        rounds,
        reps,
        &mut [&mut || b::quat_exp(&ws, &mut o4).unwrap(), &mut || {
            for (o, w) in na_q.iter_mut().zip(&na_ws) {
                *o = na::UnitQuaternion::from_scaled_axis(*w);
            }
        }],
    );
    black_box((&o4, &na_q));
    report(&format!("{n} exp → q"), &["pose", "nalgebra"], &tm, false);
    let qs: Vec<[f64; 4]> = o4.clone();
    let mut na_w = vec![na::Vector3::zeros(); n];
    let na_qs = na_q.clone();
    let tm = race(
        rounds,
        reps,
        &mut [&mut || b::quat_log(&qs, &mut out).unwrap(), &mut || {
            for (o, q) in na_w.iter_mut().zip(&na_qs) {
                *o = q.scaled_axis();
            }
        }],
    );
    black_box((&out, &na_w));
    report(&format!("{n} log q"), &["pose", "nalgebra"], &tm, false);
}
