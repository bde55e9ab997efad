//! Kernels with Jacobians against a direct nalgebra implementation of the same formulas, in
//! one process over the same 1024 inputs: unit-quaternion compose with both Jacobians
//! (R(b)ᵀ and I), the Pose3 compose in SymForce's split convention (6×6 blocks), and the
//! quaternion log with Jr⁻¹. Run with `cargo bench -p pose-runtime --bench jacobians`;
//! quote ratios (nalgebra time ÷ pose time), not absolute times.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra as na;
use pose_runtime::kernels as k;
use std::hint::black_box;

mod common;
use common::{Inputs, N};

/// ∂(a·b)/∂a = R(b)ᵀ, ∂(a·b)/∂b = I, with nalgebra's quaternion product and matrix.
fn na_quat_compose(
    a: &na::UnitQuaternion<f64>,
    b: &na::UnitQuaternion<f64>,
) -> (na::UnitQuaternion<f64>, na::Matrix3<f64>, na::Matrix3<f64>) {
    (
        a * b,
        b.to_rotation_matrix().matrix().transpose(),
        na::Matrix3::identity(),
    )
}

/// The split convention: (t_a + R_a t_b, q_a q_b), J_a = [I, −R_a[t_b]×; 0, R_bᵀ],
/// J_b = [R_a, 0; 0, I].
fn na_pose3_compose(
    a: &na::Isometry3<f64>,
    b: &na::Isometry3<f64>,
) -> (na::Isometry3<f64>, na::Matrix6<f64>, na::Matrix6<f64>) {
    let ra = a.rotation.to_rotation_matrix().into_inner();
    let rb = b.rotation.to_rotation_matrix().into_inner();
    let mut ja = na::Matrix6::identity();
    ja.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-ra * b.translation.vector.cross_matrix()));
    ja.fixed_view_mut::<3, 3>(3, 3).copy_from(&rb.transpose());
    let mut jb = na::Matrix6::identity();
    jb.fixed_view_mut::<3, 3>(0, 0).copy_from(&ra);
    (a * b, ja, jb)
}

/// ω = Log q (nalgebra's scaled axis), Jr⁻¹(ω) = I + ½[ω]× + D[ω]×², D = (1 − (θ/2)cot(θ/2))/θ²
/// (its series 1/12 + θ²/720 near 0).
fn na_quat_log(q: &na::UnitQuaternion<f64>) -> (na::Vector3<f64>, na::Matrix3<f64>) {
    let w = q.scaled_axis();
    let t2 = w.norm_squared();
    let d = if t2 < 1e-8 {
        1.0 / 12.0 + t2 / 720.0
    } else {
        let h = t2.sqrt() / 2.0;
        (1.0 - h * h.cos() / h.sin()) / t2
    };
    let k = w.cross_matrix();
    (w, na::Matrix3::identity() + k * 0.5 + k * k * d)
}

fn bench(c: &mut Criterion) {
    let Inputs {
        qs,
        qs2,
        na_q,
        na_q2,
        vq,
        vq2,
        na_iso,
        na_iso2,
        ..
    } = Inputs::new();
    // The two sides compute the same thing.
    for i in 0..N {
        let (_, ja, _) = k::quat_compose_with_jacobians(&qs[i], &qs2[i]);
        let (_, na_ja, _) = na_quat_compose(&na_q[i], &na_q2[i]);
        assert!((na::Matrix3::from_row_slice(&ja) - na_ja).abs().max() < 1e-14);
        let (_, ja, jb) = k::vq_compose_with_jacobians_split(&vq[i], &vq2[i]);
        let (_, na_ja, na_jb) = na_pose3_compose(&na_iso[i], &na_iso2[i]);
        assert!((na::Matrix6::from_row_slice(&ja) - na_ja).abs().max() < 1e-14);
        assert!((na::Matrix6::from_row_slice(&jb) - na_jb).abs().max() < 1e-14);
        let (w, j) = k::quat_log_with_jacobian(&qs[i]);
        let (na_w, na_j) = na_quat_log(&na_q[i]);
        // nalgebra's scaled axis takes the shorter way round: compare where s ≥ 0.
        if qs[i][0] >= 0.0 {
            assert!((na::Vector3::from(w) - na_w).abs().max() < 1e-12);
            assert!((na::Matrix3::from_row_slice(&j) - na_j).abs().max() < 1e-12);
        }
    }
    let mut g = c.benchmark_group("jacobians");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("quat_compose_with_jacobians/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::quat_compose_with_jacobians(&qs[i], &qs2[i]));
            }
        })
    });
    g.bench_function("quat_compose_with_jacobians/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_quat_compose(&na_q[i], &na_q2[i]));
            }
        })
    });
    g.bench_function("pose3_compose_with_jacobians/pose", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(k::vq_compose_with_jacobians_split(&vq[i], &vq2[i]));
            }
        })
    });
    g.bench_function("pose3_compose_with_jacobians/nalgebra", |b| {
        b.iter(|| {
            for i in 0..N {
                black_box(na_pose3_compose(&na_iso[i], &na_iso2[i]));
            }
        })
    });
    g.bench_function("quat_log_with_jacobian/pose", |b| {
        b.iter(|| {
            for q in &qs {
                black_box(k::quat_log_with_jacobian(q));
            }
        })
    });
    g.bench_function("quat_log_with_jacobian/nalgebra", |b| {
        b.iter(|| {
            for q in &na_q {
                black_box(na_quat_log(q));
            }
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
