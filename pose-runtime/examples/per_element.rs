//! One path over N elements, for counting instructions per element with callgrind (steady
//! where timings are noisy): run it at N and 2N and divide the difference by N.
//!
//! `valgrind --tool=callgrind target/release/examples/per_element se3_act_batch 100000`
//!
//! Paths: `setup` (the inputs only, to subtract); `se3_act_scalar` (a loop over the kernel,
//! as every `_scalar` path), `se3_act_batch`, `se3_act_soa`, `se3_act_nalgebra`;
//! `vq_act_soa`, `vq_act_nalgebra`; `quat_exp`, `quat_exp_scalar`, `quat_exp_nalgebra`, and
//! the same for small angles (|ω| < 0.6; the others' |ω| reaches 100, past the
//! polynomials) `quat_exp_small`, `quat_exp_small_scalar`, `quat_exp_small_nalgebra`;
//! `quat_log`, `quat_log_scalar`, `quat_log_nalgebra`; `to_rpy_batch`, `to_rpy_scalar`,
//! `to_rpy_nalgebra`; `from_rpy_batch`, `from_rpy_nalgebra`; `to_quat_batch`,
//! `to_quat_nalgebra`.

use nalgebra as na;
use pose_runtime::batch as b;
use pose_runtime::kernels as k;
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (Some(path), Some(n)) = (
        args.get(1),
        args.get(2).and_then(|n| n.parse::<usize>().ok()),
    ) else {
        eprintln!("usage: per_element PATH N");
        std::process::exit(2);
    };
    let t = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5, -1.0, 2.0];
    let pts: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let x = i as f64 * 1e-3;
            [x.sin(), x.cos(), x]
        })
        .collect();
    // Every path makes the same inputs, so `setup` (which stops here) is what to subtract.
    let quats: Vec<[f64; 4]> = pts
        .iter()
        .map(|w| {
            let q = k::quat_exp(w);
            k::quat_compose(&q, &q)
        })
        .collect();
    let mats: Vec<[f64; 9]> = pts.iter().map(k::so3_from_rpy_zyx).collect();
    // Rotation vectors within 90° (|ω| < 0.6), the exponential's polynomial range.
    let small: Vec<[f64; 3]> = pts
        .iter()
        .map(|p| [0.4 * p[0], 0.4 * p[1], 0.4 * p[0] * p[1]])
        .collect();
    let cols: [Vec<f64>; 3] = core::array::from_fn(|j| pts.iter().map(|p| p[j]).collect());
    let mut ocols: [Vec<f64>; 3] = core::array::from_fn(|_| vec![0.0; n]);
    let mut q4 = vec![[0.0; 4]; n];
    let mut out = vec![[0.0; 3]; n];
    match path.as_str() {
        "setup" => {}
        "se3_act_scalar" => {
            for (o, p) in out.iter_mut().zip(&pts) {
                *o = k::se3_act(&t, p);
            }
        }
        "se3_act_batch" => b::se3_act(&t, &pts, &mut out).unwrap(),
        "se3_act_soa" => {
            let [x, y, z] = &mut ocols;
            b::se3_act_soa(&t, [&cols[0], &cols[1], &cols[2]], [x, y, z]).unwrap();
        }
        "se3_act_nalgebra" => {
            let iso = na::IsometryMatrix3::from_parts(
                na::Translation3::new(t[9], t[10], t[11]),
                na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(&t[..9])),
            );
            for (o, p) in out.iter_mut().zip(&pts) {
                *o = (iso * na::Point3::from(*p)).coords.into();
            }
        }
        "vq_act_soa" => {
            let [x, y, z] = &mut ocols;
            let vq = k::vq_from_se3(&t);
            b::vq_act_soa(&vq, [&cols[0], &cols[1], &cols[2]], [x, y, z]).unwrap();
        }
        "vq_act_nalgebra" => {
            let vq = k::vq_from_se3(&t);
            let iso = na::Isometry3::from_parts(
                na::Translation3::new(vq[0], vq[1], vq[2]),
                na::UnitQuaternion::new_unchecked(na::Quaternion::new(vq[3], vq[4], vq[5], vq[6])),
            );
            for (o, p) in out.iter_mut().zip(&pts) {
                *o = (iso * na::Point3::from(*p)).coords.into();
            }
        }
        "quat_exp" => b::quat_exp(&pts, &mut q4).unwrap(),
        "quat_exp_scalar" => {
            for (o, w) in q4.iter_mut().zip(&pts) {
                *o = k::quat_exp(w);
            }
        }
        "quat_exp_small_scalar" => {
            for (o, w) in q4.iter_mut().zip(&small) {
                *o = k::quat_exp(w);
            }
        }
        "quat_log_scalar" => {
            for (o, q) in out.iter_mut().zip(&quats) {
                *o = k::quat_log(q);
            }
        }
        "to_rpy_scalar" => {
            for (o, m) in out.iter_mut().zip(&mats) {
                *o = k::so3_to_rpy_zyx(m);
            }
        }
        "quat_exp_small" => b::quat_exp(&small, &mut q4).unwrap(),
        "quat_exp_nalgebra" | "quat_exp_small_nalgebra" => {
            let w = if path.contains("small") { &small } else { &pts };
            for (o, w) in q4.iter_mut().zip(w) {
                let q = na::UnitQuaternion::from_scaled_axis(na::Vector3::from(*w));
                *o = [q.w, q.i, q.j, q.k];
            }
        }
        "quat_log" => b::quat_log(&quats, &mut out).unwrap(),
        "quat_log_nalgebra" => {
            for (o, q) in out.iter_mut().zip(&quats) {
                let q =
                    na::UnitQuaternion::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3]));
                *o = q.scaled_axis().into();
            }
        }
        "to_rpy_batch" => b::so3_to_rpy_zyx(&mats, &mut out).unwrap(),
        "to_rpy_nalgebra" => {
            for (o, m) in out.iter_mut().zip(&mats) {
                let r = na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(m));
                let (a, b, c) = r.euler_angles();
                *o = [a, b, c];
            }
        }
        "to_quat_batch" => {
            b::quat_from_matrix(&mats, &mut q4).unwrap();
            black_box(&q4);
        }
        "to_quat_soa" => {
            let f: [Vec<f64>; 9] = core::array::from_fn(|j| mats.iter().map(|m| m[j]).collect());
            let mut o: [Vec<f64>; 4] = core::array::from_fn(|_| vec![0.0; n]);
            let ins: [&[f64]; 9] = core::array::from_fn(|j| f[j].as_slice());
            b::quat_from_matrix_soa(ins, o.each_mut().map(|v| v.as_mut_slice())).unwrap();
            black_box(&o);
        }
        "to_quat_nalgebra" => {
            let mut o = vec![na::UnitQuaternion::identity(); n];
            for (o, m) in o.iter_mut().zip(&mats) {
                let r = na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(m));
                *o = na::UnitQuaternion::from_rotation_matrix(&r);
            }
            black_box(&o);
        }
        "from_rpy_batch" => {
            let mut o9 = vec![[0.0; 9]; n];
            b::so3_from_rpy_zyx(&pts, &mut o9).unwrap();
            black_box(&o9);
        }
        "from_rpy_nalgebra" => {
            let mut o9 = vec![na::Rotation3::identity(); n];
            for (o, v) in o9.iter_mut().zip(&pts) {
                *o = na::Rotation3::from_euler_angles(v[0], v[1], v[2]);
            }
            black_box(&o9);
        }
        other => {
            eprintln!("unknown path {other}");
            std::process::exit(2);
        }
    }
    black_box((&out, &ocols, &q4));
}
