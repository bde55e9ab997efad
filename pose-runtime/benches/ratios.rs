//! Interleaved ratios: each kernel and its nalgebra (and glam) counterpart run in turn, 31
//! rounds of 1024 inputs × 200, and the fastest round of each is kept — the minimum is what
//! survives a noisy machine. Prints `op  other/pose` (above 1: pose is faster), then the
//! batches' rows (`common/batch_rows.rs`: 4,096 and 1M elements against nalgebra and glam
//! loops and a plain copy of the same bytes). Run with
//! `cargo bench -p pose-runtime --bench ratios`.

use nalgebra as na;
use pose_runtime::kernels as k;
use std::hint::black_box;
use std::time::Instant;

mod common;
use common::{Inputs, N};

const REPS: usize = 200;
const ROUNDS: usize = 31;

/// The fastest of `ROUNDS` rounds of each closure, run in turn.
fn race(fs: &mut [&mut dyn FnMut()]) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; fs.len()];
    for _ in 0..ROUNDS {
        for (i, f) in fs.iter_mut().enumerate() {
            let t = Instant::now();
            for _ in 0..REPS {
                f();
            }
            best[i] = best[i].min(t.elapsed().as_secs_f64());
        }
    }
    best
}

fn report(op: &str, names: &[&str], t: &[f64]) {
    let others: Vec<String> = names[1..]
        .iter()
        .zip(&t[1..])
        .map(|(n, x)| format!("{n} {:.2}", x / t[0]))
        .collect();
    println!(
        "{op:16} pose {:6.2} ns/op   {}",
        t[0] * 1e9 / (REPS * N) as f64,
        others.join("   ")
    );
}

fn main() {
    let Inputs {
        qs,
        qs2,
        ps,
        na_q,
        na_q2,
        gl_q,
        gl_q2,
        na_p,
        gl_p,
        se3,
        se3b,
        na_iso: ni,
        na_iso2: ni2,
        na_isom: nm,
        na_isom2: nm2,
        gl_aff: ga,
        gl_aff2: ga2,
        vq,
        vq2,
        mats,
        na_rot,
        ..
    } = Inputs::new();
    let each = |f: &mut dyn FnMut(usize)| {
        for i in 0..N {
            f(i)
        }
    };

    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::quat_compose(&qs[i], &qs2[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(na_q[i] * na_q2[i]);
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(gl_q[i] * gl_q2[i]);
            })
        },
    ]);
    report("quat compose", &["pose", "nalgebra", "glam"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::quat_act(&qs[i], &ps[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(na_q[i] * na_p[i]);
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(gl_q[i] * gl_p[i]);
            })
        },
    ]);
    report("quat act", &["pose", "nalgebra", "glam"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::se3_compose(&se3[i], &se3b[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(nm[i] * nm2[i]);
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(ni[i] * ni2[i]);
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(ga[i] * ga2[i]);
            })
        },
    ]);
    report(
        "SE3 compose",
        &["pose", "nalgebra (R,t)", "nalgebra (q,t)", "glam"],
        &t,
    );
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::se3_act(&se3[i], &ps[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(nm[i] * na::Point3::from(na_p[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(ni[i] * na::Point3::from(na_p[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(ga[i].transform_point3(gl_p[i]));
            })
        },
    ]);
    report(
        "SE3 act",
        &["pose", "nalgebra (R,t)", "nalgebra (q,t)", "glam"],
        &t,
    );
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::se3_inverse(&se3[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(nm[i].inverse());
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(ga[i].inverse());
            })
        },
    ]);
    report("SE3 inverse", &["pose", "nalgebra (R,t)", "glam"], &t);
    // The vector–quaternion pose is nalgebra's Isometry3 representation.
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::vq_compose(&vq[i], &vq2[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(ni[i] * ni2[i]);
            })
        },
    ]);
    report("VQ compose", &["pose", "nalgebra (q,t)"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::vq_act(&vq[i], &ps[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(ni[i] * na::Point3::from(na_p[i]));
            })
        },
    ]);
    report("VQ act", &["pose", "nalgebra (q,t)"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::quat_exp(&ps[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(na::UnitQuaternion::from_scaled_axis(na_p[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(glam::DQuat::from_scaled_axis(gl_p[i]));
            })
        },
    ]);
    report("quat exp", &["pose", "nalgebra", "glam"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::quat_log(&qs[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(na_q[i].scaled_axis());
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(gl_q[i].to_scaled_axis());
            })
        },
    ]);
    report("quat log", &["pose", "nalgebra", "glam"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::quat_to_matrix(&qs[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(na_q[i].to_rotation_matrix());
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(glam::DMat3::from_quat(gl_q[i]));
            })
        },
    ]);
    report("quat → matrix", &["pose", "nalgebra", "glam"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::quat_from_matrix(&mats[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(na::UnitQuaternion::from_rotation_matrix(&na_rot[i]));
            })
        },
    ]);
    report("matrix → quat", &["pose", "nalgebra"], &t);
    let t = race(&mut [
        &mut || {
            each(&mut |i| {
                black_box(k::so3_to_rpy_zyx(&mats[i]));
            })
        },
        &mut || {
            each(&mut |i| {
                black_box(na_rot[i].euler_angles());
            })
        },
    ]);
    report("tr2rpy", &["pose", "nalgebra euler_angles"], &t);
    // The batches (the `batches` bench's rows): against per-element nalgebra and glam loops,
    // and against the copy floor, the memory's own limit.
    println!();
    println!("batches (one core; `--features rayon` for every core):");
    common::batch_rows::rows(4096, 31, 200);
    common::batch_rows::rows(1_000_000, 11, 1);
}
