//! Generated kernels against nalgebra and glam (f64), in one process, over 1024 independent
//! inputs per iteration (as the anchors were measured). Run with
//! `cargo bench -p pose-runtime --bench kernels`; quote ratios, not absolute times.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra as na;
use pose_runtime::kernels as k;
use std::hint::black_box;

mod common;
use common::{Inputs, N};

fn bench(c: &mut Criterion) {
    let Inputs {
        qs,
        qs2,
        ps,
        ws,
        na_q,
        na_q2,
        gl_q,
        gl_q2,
        na_p,
        gl_p,
        se3,
        se3b,
        na_iso,
        na_iso2,
        na_isom,
        na_isom2,
        gl_aff,
        gl_aff2,
        vq,
        vq2,
        mats,
        na_rot,
    } = Inputs::new();
    let mut g = c.benchmark_group("kernels");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("quat_compose/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::quat_compose(&qs[i], &qs2[i]));
            }
        })
    });
    g.bench_function("quat_compose/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_q[i] * na_q2[i]);
            }
        })
    });
    g.bench_function("quat_compose/glam", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(gl_q[i] * gl_q2[i]);
            }
        })
    });
    g.bench_function("quat_act/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::quat_act(&qs[i], &ps[i]));
            }
        })
    });
    g.bench_function("quat_act/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_q[i] * na_p[i]);
            }
        })
    });
    g.bench_function("quat_act/glam", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(gl_q[i] * gl_p[i]);
            }
        })
    });
    g.bench_function("quat_exp/pose", |b| {
        b.iter(|| {
            for w in &ws {
                black_box(k::quat_exp(w));
            }
        })
    });
    g.bench_function("quat_exp/nalgebra", |b| {
        b.iter(|| {
            for w in &ws {
                black_box(na::UnitQuaternion::from_scaled_axis(na::Vector3::new(
                    w[0], w[1], w[2],
                )));
            }
        })
    });
    g.bench_function("quat_exp/glam", |b| {
        b.iter(|| {
            for w in &ws {
                black_box(glam::DQuat::from_scaled_axis(glam::DVec3::new(
                    w[0], w[1], w[2],
                )));
            }
        })
    });
    g.bench_function("quat_log/pose", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(k::quat_log(q));
            }
        })
    });
    g.bench_function("quat_log/nalgebra", |b| {
        b.iter(|| {
            for q in &na_q {
                black_box(q.scaled_axis());
            }
        })
    });
    g.bench_function("quat_log/glam", |b| {
        b.iter(|| {
            for q in &gl_q {
                black_box(q.to_scaled_axis());
            }
        })
    });
    g.bench_function("se3_compose/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::se3_compose(&se3[i], &se3b[i]));
            }
        })
    });
    g.bench_function("se3_compose/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_iso[i] * na_iso2[i]);
            }
        })
    });
    // Like for like: nalgebra's (R, t) isometry.
    g.bench_function("se3_compose/nalgebra_matrix", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_isom[i] * na_isom2[i]);
            }
        })
    });
    g.bench_function("se3_act/nalgebra_matrix", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_isom[i] * na::Point3::from(na_p[i]));
            }
        })
    });
    g.bench_function("se3_compose/glam", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(gl_aff[i] * gl_aff2[i]);
            }
        })
    });
    g.bench_function("se3_act/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::se3_act(&se3[i], &ps[i]));
            }
        })
    });
    g.bench_function("se3_act/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_iso[i] * na::Point3::from(na_p[i]));
            }
        })
    });
    g.bench_function("se3_act/glam", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(gl_aff[i].transform_point3(gl_p[i]));
            }
        })
    });
    g.bench_function("vq_compose/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::vq_compose(&vq[i], &vq2[i]));
            }
        })
    });
    g.bench_function("vq_compose/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_iso[i] * na_iso2[i]);
            }
        })
    });
    g.bench_function("vq_act/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::vq_act(&vq[i], &ps[i]));
            }
        })
    });
    g.bench_function("vq_act/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_iso[i] * na::Point3::from(na_p[i]));
            }
        })
    });
    g.bench_function("quat_to_matrix/pose", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(k::quat_to_matrix(q));
            }
        })
    });
    g.bench_function("quat_to_matrix/nalgebra", |b| {
        b.iter(|| {
            for q in &na_q {
                black_box(q.to_rotation_matrix());
            }
        })
    });
    g.bench_function("quat_to_matrix/glam", |b| {
        b.iter(|| {
            for q in &gl_q {
                black_box(glam::DMat3::from_quat(*q));
            }
        })
    });
    g.bench_function("quat_inverse/pose", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(k::quat_inverse(q));
            }
        })
    });
    g.bench_function("quat_inverse/nalgebra", |b| {
        b.iter(|| {
            for q in &na_q {
                black_box(q.inverse());
            }
        })
    });
    g.bench_function("quat_inverse/glam", |b| {
        b.iter(|| {
            for q in &gl_q {
                black_box(q.inverse());
            }
        })
    });
    g.bench_function("se3_inverse/pose", |b| {
        b.iter(|| {
            for a in &se3 {
                black_box(k::se3_inverse(a));
            }
        })
    });
    g.bench_function("se3_inverse/nalgebra", |b| {
        b.iter(|| {
            for a in &na_iso {
                black_box(a.inverse());
            }
        })
    });
    g.bench_function("se3_inverse/glam", |b| {
        b.iter(|| {
            for a in &gl_aff {
                black_box(a.inverse());
            }
        })
    });
    let gl_m: Vec<_> = mats
        .iter()
        .map(|m| {
            glam::DMat3::from_cols_array(&[m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]])
        })
        .collect();
    g.bench_function("matrix_to_quat/pose", |b| {
        b.iter(|| {
            for m in &mats {
                black_box(k::quat_from_matrix(m));
            }
        })
    });
    g.bench_function("matrix_to_quat/nalgebra", |b| {
        b.iter(|| {
            for r in &na_rot {
                black_box(na::UnitQuaternion::from_rotation_matrix(r));
            }
        })
    });
    g.bench_function("matrix_to_quat/glam", |b| {
        b.iter(|| {
            for m in &gl_m {
                black_box(glam::DQuat::from_mat3(m));
            }
        })
    });
    g.bench_function("tr2rpy/pose", |b| {
        b.iter(|| {
            for m in &mats {
                black_box(k::so3_to_rpy_zyx(m));
            }
        })
    });
    g.bench_function("tr2rpy/nalgebra", |b| {
        b.iter(|| {
            for r in &na_rot {
                black_box(r.euler_angles());
            }
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
