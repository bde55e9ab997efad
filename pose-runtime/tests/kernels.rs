//! Every generated kernel against (a) pose-sym's numeric evaluation of its definition as
//! written (before simplification) and (b) an independent reference — nalgebra's general
//! matrix product, `Matrix::exp`, its quaternions and isometries, or a round trip — at
//! 2,000 random inputs (200 for the Jacobian kernels, whose definitions are large) plus the
//! singular points, one test a few groups so that they run in parallel.

use nalgebra as na;
use pose_runtime::kernels as k;
use pose_sym::codegen::catalog::CATALOG;
use pose_sym::codegen::model::Kind;
use pose_sym::codegen::{generate_str, Kernel};
use pose_sym::Symbol;
use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI};

const N: usize = 2_000;

struct Rng(u64);
impl Rng {
    fn f(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
    fn quat(&mut self) -> [f64; 4] {
        loop {
            let v = [
                self.f(-1.0, 1.0),
                self.f(-1.0, 1.0),
                self.f(-1.0, 1.0),
                self.f(-1.0, 1.0),
            ];
            let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            if n > 0.1 && n <= 1.0 {
                return v.map(|x| x / n);
            }
        }
    }
}

fn nq(q: &[f64]) -> na::UnitQuaternion<f64> {
    na::UnitQuaternion::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3]))
}

fn qv(q: &na::UnitQuaternion<f64>) -> Vec<f64> {
    vec![q.w, q.i, q.j, q.k]
}

fn m3(v: &[f64]) -> na::Matrix3<f64> {
    na::Matrix3::from_row_slice(&v[..9])
}

fn rows(m: &na::Matrix3<f64>) -> Vec<f64> {
    (0..3)
        .flat_map(|i| (0..3).map(move |j| m[(i, j)]))
        .collect()
}

/// A random value of a kind; `sing` selects one of the singular points where relevant.
fn sample(kind: Kind, r: &mut Rng, sing: Option<f64>) -> Vec<f64> {
    match kind {
        Kind::Scalar => vec![sing.unwrap_or_else(|| r.f(-PI, PI))],
        Kind::Vec(3) => match sing {
            Some(t) => {
                let a = na::Vector3::new(r.f(-1.0, 1.0), r.f(-1.0, 1.0), r.f(-1.0, 1.0))
                    .normalize()
                    * t;
                a.as_slice().to_vec()
            }
            None => (0..3).map(|_| r.f(-2.0, 2.0)).collect(),
        },
        // A Plücker line (moment, direction): the line through two random points.
        Kind::Vec(6) => {
            let p = na::Vector3::new(r.f(-2.0, 2.0), r.f(-2.0, 2.0), r.f(-2.0, 2.0));
            let q = na::Vector3::new(r.f(-2.0, 2.0), r.f(-2.0, 2.0), r.f(-2.0, 2.0));
            let w = p - q;
            let v = p.cross(&w);
            [v.as_slice(), w.as_slice()].concat()
        }
        Kind::Vec(n) => (0..n).map(|_| r.f(-2.0, 2.0)).collect(),
        Kind::SO2 => {
            let t = sing.unwrap_or_else(|| r.f(-PI, PI));
            vec![t.cos(), t.sin()]
        }
        Kind::SE2 => {
            let t = r.f(-PI, PI);
            vec![t.cos(), t.sin(), r.f(-2.0, 2.0), r.f(-2.0, 2.0)]
        }
        Kind::Mat(2) => {
            let t = r.f(-PI, PI);
            vec![t.cos(), -t.sin(), t.sin(), t.cos()]
        }
        Kind::Mat(3) => {
            let a = sample(Kind::SE2, r, None);
            vec![a[0], -a[1], a[2], a[1], a[0], a[3], 0.0, 0.0, 1.0]
        }
        Kind::Mat(4) => {
            let a = sample(Kind::SE3, r, None);
            let m = iso3(&a, &a[9..]);
            (0..4)
                .flat_map(|i| (0..4).map(move |j| m[(i, j)]))
                .collect()
        }
        Kind::Twist3 => {
            let mut v: Vec<f64> = (0..3).map(|_| r.f(-2.0, 2.0)).collect();
            v.extend(sample(Kind::Vec(3), r, sing));
            v
        }
        Kind::Twist2 => vec![
            r.f(-2.0, 2.0),
            r.f(-2.0, 2.0),
            sing.unwrap_or_else(|| r.f(-3.0, 3.0)),
        ],
        Kind::UnitQuaternion => match sing {
            // A rotation of angle t about a random axis.
            Some(t) => {
                let a = na::Unit::new_normalize(na::Vector3::new(
                    r.f(-1.0, 1.0),
                    r.f(-1.0, 1.0),
                    r.f(-1.0, 1.0),
                ));
                qv(&na::UnitQuaternion::from_axis_angle(&a, t))
            }
            None => r.quat().to_vec(),
        },
        Kind::SO3 => match sing {
            Some(t) => {
                let a = na::Unit::new_normalize(na::Vector3::new(
                    r.f(-1.0, 1.0),
                    r.f(-1.0, 1.0),
                    r.f(-1.0, 1.0),
                ));
                rows(na::Rotation3::from_axis_angle(&a, t).matrix())
            }
            None => rows(nq(&r.quat()).to_rotation_matrix().matrix()),
        },
        Kind::SE3 => {
            let mut v = rows(nq(&r.quat()).to_rotation_matrix().matrix());
            v.extend((0..3).map(|_| r.f(-2.0, 2.0)));
            v
        }
        Kind::VQPose => {
            let mut v: Vec<f64> = (0..3).map(|_| r.f(-2.0, 2.0)).collect();
            v.extend(r.quat());
            v
        }
        Kind::UnitDualQuaternion => {
            let q = nq(&r.quat());
            let t = na::Quaternion::new(0.0, r.f(-2.0, 2.0), r.f(-2.0, 2.0), r.f(-2.0, 2.0));
            let d = t * *q.quaternion() * 0.5;
            vec![q.w, q.i, q.j, q.k, d.w, d.i, d.j, d.k]
        }
        other => panic!("no sampler for {other:?}"),
    }
}

fn call(name: &str, a: &[Vec<f64>]) -> Vec<f64> {
    fn arr<const N: usize>(v: &[f64]) -> [f64; N] {
        v.try_into().expect("length")
    }
    let x = |i: usize| &a[i];
    match name {
        "so2_compose" => k::so2_compose(&arr(x(0)), &arr(x(1))).to_vec(),
        "so2_inverse" => k::so2_inverse(&arr(x(0))).to_vec(),
        "so2_act" => k::so2_act(&arr(x(0)), &arr(x(1))).to_vec(),
        "so2_exp" => k::so2_exp(x(0)[0]).to_vec(),
        "so2_log" => vec![k::so2_log(&arr(x(0)))],
        "so2_to_matrix" => k::so2_to_matrix(&arr(x(0))).to_vec(),
        "se2_compose" => k::se2_compose(&arr(x(0)), &arr(x(1))).to_vec(),
        "se2_inverse" => k::se2_inverse(&arr(x(0))).to_vec(),
        "se2_act" => k::se2_act(&arr(x(0)), &arr(x(1))).to_vec(),
        "se2_exp" => k::se2_exp(&arr(x(0))).to_vec(),
        "se2_to_matrix" => k::se2_to_matrix(&arr(x(0))).to_vec(),
        "so3_compose" => k::so3_compose(&arr(x(0)), &arr(x(1))).to_vec(),
        "so3_inverse" => k::so3_inverse(&arr(x(0))).to_vec(),
        "so3_act" => k::so3_act(&arr(x(0)), &arr(x(1))).to_vec(),
        "so3_exp" => k::so3_exp(&arr(x(0))).to_vec(),
        "so3_from_rpy_zyx" => k::so3_from_rpy_zyx(&arr(x(0))).to_vec(),
        "so3_from_rpy_xyz" => k::so3_from_rpy_xyz(&arr(x(0))).to_vec(),
        "so3_from_rpy_yxz" => k::so3_from_rpy_yxz(&arr(x(0))).to_vec(),
        "so3_to_rpy_zyx" => k::so3_to_rpy_zyx(&arr(x(0))).to_vec(),
        "so3_to_rpy_xyz" => k::so3_to_rpy_xyz(&arr(x(0))).to_vec(),
        "so3_to_rpy_yxz" => k::so3_to_rpy_yxz(&arr(x(0))).to_vec(),
        "so3_from_eul" => k::so3_from_eul(&arr(x(0))).to_vec(),
        "so3_to_eul" => k::so3_to_eul(&arr(x(0))).to_vec(),
        "se3_compose" => k::se3_compose(&arr(x(0)), &arr(x(1))).to_vec(),
        "se3_inverse" => k::se3_inverse(&arr(x(0))).to_vec(),
        "se3_act" => k::se3_act(&arr(x(0)), &arr(x(1))).to_vec(),
        "se3_to_matrix" => k::se3_to_matrix(&arr(x(0))).to_vec(),
        "quat_compose" => k::quat_compose(&arr(x(0)), &arr(x(1))).to_vec(),
        "quat_inverse" => k::quat_inverse(&arr(x(0))).to_vec(),
        "quat_act" => k::quat_act(&arr(x(0)), &arr(x(1))).to_vec(),
        "quat_exp" => k::quat_exp(&arr(x(0))).to_vec(),
        "quat_log" => k::quat_log(&arr(x(0))).to_vec(),
        "quat_to_matrix" => k::quat_to_matrix(&arr(x(0))).to_vec(),
        "vq_compose" => k::vq_compose(&arr(x(0)), &arr(x(1))).to_vec(),
        "vq_inverse" => k::vq_inverse(&arr(x(0))).to_vec(),
        "vq_act" => k::vq_act(&arr(x(0)), &arr(x(1))).to_vec(),
        "udq_compose" => k::udq_compose(&arr(x(0)), &arr(x(1))).to_vec(),
        "udq_inverse" => k::udq_inverse(&arr(x(0))).to_vec(),
        "so3_from_seq_xyx" => k::so3_from_seq_xyx(&arr(x(0))).to_vec(),
        "so3_to_seq_xyx" => k::so3_to_seq_xyx(&arr(x(0))).to_vec(),
        "so3_from_seq_xzx" => k::so3_from_seq_xzx(&arr(x(0))).to_vec(),
        "so3_to_seq_xzx" => k::so3_to_seq_xzx(&arr(x(0))).to_vec(),
        "so3_from_seq_yxy" => k::so3_from_seq_yxy(&arr(x(0))).to_vec(),
        "so3_to_seq_yxy" => k::so3_to_seq_yxy(&arr(x(0))).to_vec(),
        "so3_from_seq_yzy" => k::so3_from_seq_yzy(&arr(x(0))).to_vec(),
        "so3_to_seq_yzy" => k::so3_to_seq_yzy(&arr(x(0))).to_vec(),
        "so3_from_seq_zxz" => k::so3_from_seq_zxz(&arr(x(0))).to_vec(),
        "so3_to_seq_zxz" => k::so3_to_seq_zxz(&arr(x(0))).to_vec(),
        "so3_from_seq_zyz" => k::so3_from_seq_zyz(&arr(x(0))).to_vec(),
        "so3_to_seq_zyz" => k::so3_to_seq_zyz(&arr(x(0))).to_vec(),
        "so3_from_seq_xyz" => k::so3_from_seq_xyz(&arr(x(0))).to_vec(),
        "so3_to_seq_xyz" => k::so3_to_seq_xyz(&arr(x(0))).to_vec(),
        "so3_from_seq_xzy" => k::so3_from_seq_xzy(&arr(x(0))).to_vec(),
        "so3_to_seq_xzy" => k::so3_to_seq_xzy(&arr(x(0))).to_vec(),
        "so3_from_seq_yxz" => k::so3_from_seq_yxz(&arr(x(0))).to_vec(),
        "so3_to_seq_yxz" => k::so3_to_seq_yxz(&arr(x(0))).to_vec(),
        "so3_from_seq_yzx" => k::so3_from_seq_yzx(&arr(x(0))).to_vec(),
        "so3_to_seq_yzx" => k::so3_to_seq_yzx(&arr(x(0))).to_vec(),
        "so3_from_seq_zxy" => k::so3_from_seq_zxy(&arr(x(0))).to_vec(),
        "so3_to_seq_zxy" => k::so3_to_seq_zxy(&arr(x(0))).to_vec(),
        "so3_from_seq_zyx" => k::so3_from_seq_zyx(&arr(x(0))).to_vec(),
        "so3_to_seq_zyx" => k::so3_to_seq_zyx(&arr(x(0))).to_vec(),
        "se2_log" => k::se2_log(&arr(x(0))).to_vec(),
        "se3_exp" => k::se3_exp(&arr(x(0))).to_vec(),
        "se3_log" => k::se3_log(&arr(x(0))).to_vec(),
        "so3_rotx" => k::so3_rotx(x(0)[0]).to_vec(),
        "so3_roty" => k::so3_roty(x(0)[0]).to_vec(),
        "so3_rotz" => k::so3_rotz(x(0)[0]).to_vec(),
        "so3_to_angvec" => k::so3_to_angvec(&arr(x(0))).to_vec(),
        "so3_to_eul_flip" => k::so3_to_eul_flip(&arr(x(0))).to_vec(),
        "twist2_theta" => vec![k::twist2_theta(&arr(x(0)))],
        "twist2_revolute" => k::twist2_revolute(&arr(x(0))).to_vec(),
        "twist2_prismatic" => k::twist2_prismatic(&arr(x(0))).to_vec(),
        "twist3_revolute" => k::twist3_revolute(&arr(x(0)), &arr(x(1)), x(2)[0]).to_vec(),
        "twist3_prismatic" => k::twist3_prismatic(&arr(x(0))).to_vec(),
        "twist3_line" => k::twist3_line(&arr(x(0))).to_vec(),
        "twist2_pole" => k::twist2_pole(&arr(x(0))).to_vec(),
        "twist3_theta" => vec![k::twist3_theta(&arr(x(0)))],
        "twist3_pitch" => vec![k::twist3_pitch(&arr(x(0)))],
        "twist3_pole" => k::twist3_pole(&arr(x(0))).to_vec(),
        "so2_from_matrix" => k::so2_from_matrix(&arr(x(0))).to_vec(),
        "se2_from_matrix" => k::se2_from_matrix(&arr(x(0))).to_vec(),
        "se3_from_matrix" => k::se3_from_matrix(&arr(x(0))).to_vec(),
        "vq_exp" => k::vq_exp(&arr(x(0))).to_vec(),
        "vq_log" => k::vq_log(&arr(x(0))).to_vec(),
        "udq_act" => k::udq_act(&arr(x(0)), &arr(x(1))).to_vec(),
        "udq_exp" => k::udq_exp(&arr(x(0))).to_vec(),
        "udq_log" => k::udq_log(&arr(x(0))).to_vec(),
        "so3_from_angvec" => k::so3_from_angvec(x(0)[0], &arr(x(1))).to_vec(),
        "so3_from_oa" => k::so3_from_oa(&arr(x(0)), &arr(x(1))).to_vec(),
        "so3_trnorm" => k::so3_trnorm(&arr(x(0))).to_vec(),
        "vq_to_se3" => k::vq_to_se3(&arr(x(0))).to_vec(),
        "vq_from_se3" => k::vq_from_se3(&arr(x(0))).to_vec(),
        "udq_to_se3" => k::udq_to_se3(&arr(x(0))).to_vec(),
        "udq_from_se3" => k::udq_from_se3(&arr(x(0))).to_vec(),
        "so3_log" => k::so3_log(&arr(x(0))).to_vec(),
        "quat_from_matrix" => k::quat_from_matrix(&arr(x(0))).to_vec(),
        "plucker_from_points" => k::plucker_from_points(&arr(x(0)), &arr(x(1))).to_vec(),
        "quat_normalize" => k::quat_normalize(&arr(x(0))).to_vec(),
        "udq_normalize" => k::udq_normalize(&arr(x(0))).to_vec(),
        "plucker_point" => k::plucker_point(&arr(x(0))).to_vec(),
        "plucker_closest" => k::plucker_closest(&arr(x(0)), &arr(x(1))).to_vec(),
        "plucker_point_distance" => vec![k::plucker_point_distance(&arr(x(0)), &arr(x(1)))],
        "plucker_distance" => vec![k::plucker_distance(&arr(x(0)), &arr(x(1)))],
        other => {
            // The kernels with Jacobians, by name on flat buffers (their references are the
            // dual numbers of tests/jacobians.rs).
            let (_, nin, nout, f) = k::BY_NAME
                .iter()
                .find(|(n, ..)| *n == other)
                .unwrap_or_else(|| panic!("kernel {other} has no test binding"));
            let flat: Vec<f64> = a.concat();
            assert_eq!(flat.len(), *nin);
            let mut out = vec![0.0; *nout];
            assert!(f(&flat, &mut out));
            out
        }
    }
}

fn skew(w: &[f64]) -> na::Matrix3<f64> {
    na::Matrix3::new(0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0)
}

fn iso3(r: &[f64], t: &[f64]) -> na::Matrix4<f64> {
    let mut m = na::Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&m3(r));
    m[(0, 3)] = t[0];
    m[(1, 3)] = t[1];
    m[(2, 3)] = t[2];
    m
}

fn se3_of(m: &na::Matrix4<f64>) -> Vec<f64> {
    let mut v: Vec<f64> = (0..3)
        .flat_map(|i| (0..3).map(move |j| m[(i, j)]))
        .collect();
    v.extend([m[(0, 3)], m[(1, 3)], m[(2, 3)]]);
    v
}

fn vq_iso(v: &[f64]) -> na::Isometry3<f64> {
    na::Isometry3::from_parts(na::Translation3::new(v[0], v[1], v[2]), nq(&v[3..7]))
}

fn vq_of(i: &na::Isometry3<f64>) -> Vec<f64> {
    let mut v = i.translation.vector.as_slice().to_vec();
    v.extend(qv(&i.rotation));
    v
}

fn udq_iso(v: &[f64]) -> na::Isometry3<f64> {
    let r = na::Quaternion::new(v[0], v[1], v[2], v[3]);
    let d = na::Quaternion::new(v[4], v[5], v[6], v[7]);
    let t = d * r.conjugate() * 2.0;
    na::Isometry3::from_parts(
        na::Translation3::new(t.i, t.j, t.k),
        na::UnitQuaternion::new_unchecked(r),
    )
}

fn rot_axis(axis: usize, t: f64) -> na::Matrix3<f64> {
    let a = [
        na::Vector3::x_axis(),
        na::Vector3::y_axis(),
        na::Vector3::z_axis(),
    ][axis];
    *na::Rotation3::from_axis_angle(&a, t).matrix()
}

/// R = R_a(v0) R_b(v1) R_c(v2) for a sequence such as "zxz", by nalgebra's axis rotations.
fn seq_matrix(seq: &str, v: &[f64]) -> na::Matrix3<f64> {
    let ax = |c: u8| (c - b'x') as usize;
    let b = seq.as_bytes();
    rot_axis(ax(b[0]), v[0]) * rot_axis(ax(b[1]), v[1]) * rot_axis(ax(b[2]), v[2])
}

fn rpy_matrix(order: &str, v: &[f64]) -> na::Matrix3<f64> {
    let (roll, pitch, yaw) = (v[0], v[1], v[2]);
    match order {
        "zyx" => *na::Rotation3::from_euler_angles(roll, pitch, yaw).matrix(),
        "xyz" => rot_axis(0, yaw) * rot_axis(1, pitch) * rot_axis(2, roll),
        _ => rot_axis(1, yaw) * rot_axis(0, pitch) * rot_axis(2, roll),
    }
}

/// The independent reference, or `None` where the check is a round trip done in `check`.
fn reference(name: &str, a: &[Vec<f64>]) -> Option<Vec<f64>> {
    let x = |i: usize| &a[i];
    // The antisymmetric part of an n×n row-major matrix as nalgebra computes it.
    let anti = |m: &[f64], n: usize, at: usize| -> na::DMatrix<f64> {
        let d = na::DMatrix::from_fn(n, n, |i, j| m[i * at + j]);
        (&d - d.transpose()) * 0.5
    };
    Some(match name {
        "so2_hat" => vec![0.0, -x(0)[0], x(0)[0], 0.0],
        "so3_hat" => rows(&na::Vector3::new(x(0)[0], x(0)[1], x(0)[2]).cross_matrix()),
        "se2_hat" => {
            let (v1, v2, w) = (x(0)[0], x(0)[1], x(0)[2]);
            vec![0.0, -w, v1, w, 0.0, v2, 0.0, 0.0, 0.0]
        }
        "se3_hat" => {
            let w = na::Vector3::new(x(0)[3], x(0)[4], x(0)[5]).cross_matrix();
            let mut m = na::Matrix4::zeros();
            m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
            for i in 0..3 {
                m[(i, 3)] = x(0)[i];
            }
            (0..4)
                .flat_map(|i| (0..4).map(move |j| m[(i, j)]))
                .collect()
        }
        "so2_vee" => vec![anti(x(0), 2, 2)[(1, 0)]],
        "so3_vee" => {
            let k = anti(x(0), 3, 3);
            vec![k[(2, 1)], k[(0, 2)], k[(1, 0)]]
        }
        "se2_vee" => vec![x(0)[2], x(0)[5], anti(x(0), 2, 3)[(1, 0)]],
        "se3_vee" => {
            let k = anti(x(0), 3, 4);
            vec![x(0)[3], x(0)[7], x(0)[11], k[(2, 1)], k[(0, 2)], k[(1, 0)]]
        }
        "so2_compose" | "so2_act" => {
            let r = na::Matrix2::new(x(0)[0], -x(0)[1], x(0)[1], x(0)[0]);
            // [c, s] of a composition is the first column of the product, as is R·p.
            let b = na::Vector2::new(x(1)[0], x(1)[1]);
            let v = r * b;
            vec![v[0], v[1]]
        }
        "so2_inverse" => {
            let r = na::Matrix2::new(x(0)[0], -x(0)[1], x(0)[1], x(0)[0])
                .try_inverse()
                .unwrap();
            vec![r[(0, 0)], r[(1, 0)]]
        }
        "so2_exp" => {
            let m = na::Matrix2::new(0.0, -x(0)[0], x(0)[0], 0.0).exp();
            vec![m[(0, 0)], m[(1, 0)]]
        }
        "so2_log" => vec![na::UnitComplex::from_cos_sin_unchecked(x(0)[0], x(0)[1]).angle()],
        "so2_to_matrix" => vec![x(0)[0], -x(0)[1], x(0)[1], x(0)[0]],
        "se2_compose" | "se2_inverse" | "se2_act" | "se2_to_matrix" => {
            let m =
                |v: &[f64]| na::Matrix3::new(v[0], -v[1], v[2], v[1], v[0], v[3], 0.0, 0.0, 1.0);
            let a0 = m(x(0));
            match name {
                "se2_compose" => {
                    let p = a0 * m(x(1));
                    vec![p[(0, 0)], p[(1, 0)], p[(0, 2)], p[(1, 2)]]
                }
                "se2_inverse" => {
                    let p = a0.try_inverse().unwrap();
                    vec![p[(0, 0)], p[(1, 0)], p[(0, 2)], p[(1, 2)]]
                }
                "se2_act" => {
                    let p = a0 * na::Vector3::new(x(1)[0], x(1)[1], 1.0);
                    vec![p[0], p[1]]
                }
                _ => (0..3)
                    .flat_map(|i| (0..3).map(move |j| a0[(i, j)]))
                    .collect(),
            }
        }
        "se2_exp" => {
            let s = x(0);
            let m = na::Matrix3::new(0.0, -s[2], s[0], s[2], 0.0, s[1], 0.0, 0.0, 0.0).exp();
            vec![m[(0, 0)], m[(1, 0)], m[(0, 2)], m[(1, 2)]]
        }
        "so3_compose" => rows(&(m3(x(0)) * m3(x(1)))),
        "so3_inverse" => rows(&m3(x(0)).try_inverse().unwrap()),
        "so3_act" => (m3(x(0)) * na::Vector3::from_column_slice(x(1)))
            .as_slice()
            .to_vec(),
        "so3_exp" => rows(&skew(x(0)).exp()),
        "so3_from_rpy_zyx" => rows(&rpy_matrix("zyx", x(0))),
        "so3_from_rpy_xyz" => rows(&rpy_matrix("xyz", x(0))),
        "so3_from_rpy_yxz" => rows(&rpy_matrix("yxz", x(0))),
        n if n.starts_with("so3_from_seq_") => rows(&seq_matrix(&n[13..], x(0))),
        "so3_from_eul" => {
            rows(&(rot_axis(2, x(0)[0]) * rot_axis(1, x(0)[1]) * rot_axis(2, x(0)[2])))
        }
        "se3_compose" => se3_of(&(iso3(x(0), &x(0)[9..]) * iso3(x(1), &x(1)[9..]))),
        "se3_inverse" => se3_of(&iso3(x(0), &x(0)[9..]).try_inverse().unwrap()),
        "se3_act" => {
            let p = iso3(x(0), &x(0)[9..]) * na::Vector4::new(x(1)[0], x(1)[1], x(1)[2], 1.0);
            vec![p[0], p[1], p[2]]
        }
        "se3_exp" => se3_exp_reference(x(0)),
        "so3_rotx" => rows(&rot_axis(0, x(0)[0])),
        "so3_roty" => rows(&rot_axis(1, x(0)[0])),
        "so3_rotz" => rows(&rot_axis(2, x(0)[0])),
        "twist2_theta" => vec![x(0)[2].abs()],
        "twist2_revolute" => {
            let v = na::Vector3::new(x(0)[0], x(0)[1], 0.0).cross(&na::Vector3::z());
            vec![v[0], v[1], 1.0]
        }
        "twist2_prismatic" => {
            let d = na::Vector2::new(x(0)[0], x(0)[1]).normalize();
            vec![d[0], d[1], 0.0]
        }
        "twist3_revolute" => {
            let u = na::Vector3::from_column_slice(x(0)).normalize();
            let v = na::Vector3::from_column_slice(x(1)).cross(&u) + u * x(2)[0];
            vec![v[0], v[1], v[2], u[0], u[1], u[2]]
        }
        "twist3_prismatic" => {
            let d = na::Vector3::from_column_slice(x(0)).normalize();
            vec![d[0], d[1], d[2], 0.0, 0.0, 0.0]
        }
        "twist3_line" => {
            let (v, w) = (
                na::Vector3::from_column_slice(&x(0)[..3]),
                na::Vector3::from_column_slice(&x(0)[3..]),
            );
            let pole = w.cross(&v) / w.norm_squared();
            let m = pole.cross(&w);
            vec![m[0], m[1], m[2], w[0], w[1], w[2]]
        }
        "twist2_pole" => {
            // ω × v / |ω|² with ω along z.
            let w = na::Vector3::new(0.0, 0.0, x(0)[2]);
            let p = w.cross(&na::Vector3::new(x(0)[0], x(0)[1], 0.0)) / w.norm_squared();
            vec![p[0], p[1]]
        }
        "twist3_theta" => vec![na::Vector3::from_column_slice(&x(0)[3..]).norm()],
        "twist3_pitch" => {
            let (v, w) = (
                na::Vector3::from_column_slice(&x(0)[..3]),
                na::Vector3::from_column_slice(&x(0)[3..]),
            );
            vec![w.dot(&v) / w.norm_squared()]
        }
        "twist3_pole" => {
            let (v, w) = (
                na::Vector3::from_column_slice(&x(0)[..3]),
                na::Vector3::from_column_slice(&x(0)[3..]),
            );
            (w.cross(&v) / w.norm_squared()).as_slice().to_vec()
        }
        "so3_from_angvec" => {
            let axis = na::Unit::new_normalize(na::Vector3::from_column_slice(x(1)));
            rows(na::Rotation3::from_axis_angle(&axis, x(0)[0]).matrix())
        }
        "so3_from_oa" => {
            let o = na::Vector3::from_column_slice(x(0));
            let a = na::Vector3::from_column_slice(x(1)).normalize();
            let n = o.cross(&a).normalize();
            let o2 = a.cross(&n);
            rows(&na::Matrix3::from_columns(&[n, o2, a]))
        }
        "so3_trnorm" => x(0).clone(),
        "vq_to_se3" => se3_of(&vq_iso(x(0)).to_homogeneous()),
        "vq_from_se3" | "udq_from_se3" => {
            let rot = na::UnitQuaternion::from_rotation_matrix(
                &na::Rotation3::from_matrix_unchecked(m3(x(0))),
            );
            let mut q = *rot.quaternion();
            if q.w < 0.0 {
                q = -q;
            }
            let t = &x(0)[9..12];
            if name == "vq_from_se3" {
                vec![t[0], t[1], t[2], q.w, q.i, q.j, q.k]
            } else {
                let d = na::Quaternion::new(0.0, t[0], t[1], t[2]) * q * 0.5;
                vec![q.w, q.i, q.j, q.k, d.w, d.i, d.j, d.k]
            }
        }
        "udq_to_se3" => se3_of(&udq_iso(x(0)).to_homogeneous()),
        "udq_act" => (udq_iso(x(0)) * na::Point3::new(x(1)[0], x(1)[1], x(1)[2]))
            .coords
            .as_slice()
            .to_vec(),
        "vq_exp" => {
            // q = exp(ω) as nalgebra's from_scaled_axis (s = cos(θ/2), negative beyond pi);
            // t from nalgebra's Matrix::exp of the se(3) generator.
            let t = se3_exp_reference(x(0));
            let q =
                na::UnitQuaternion::from_scaled_axis(na::Vector3::from_column_slice(&x(0)[3..]));
            let mut v = t[9..12].to_vec();
            v.extend(qv(&q));
            v
        }
        "udq_exp" => reference("udq_from_se3", &[se3_exp_reference(x(0))])?,
        "se3_to_matrix" => {
            let m = iso3(x(0), &x(0)[9..]);
            (0..4)
                .flat_map(|i| (0..4).map(move |j| m[(i, j)]))
                .collect()
        }
        "quat_compose" => qv(&(nq(x(0)) * nq(x(1)))),
        "quat_inverse" => qv(&nq(x(0)).inverse()),
        "quat_act" => (nq(x(0)) * na::Vector3::from_column_slice(x(1)))
            .as_slice()
            .to_vec(),
        "quat_exp" => qv(&na::UnitQuaternion::from_scaled_axis(
            na::Vector3::from_column_slice(x(0)),
        )),
        "quat_to_matrix" => rows(nq(x(0)).to_rotation_matrix().matrix()),
        "quat_from_matrix" => {
            let q = na::UnitQuaternion::from_rotation_matrix(
                &na::Rotation3::from_matrix_unchecked(m3(x(0))),
            );
            let v = qv(&q);
            if v[0] < 0.0 {
                v.iter().map(|c| -c).collect()
            } else {
                v
            }
        }
        "plucker_from_points" => {
            let (p, q) = (v3(x(0)), v3(x(1)));
            let l = plucker_of(&p, &(p - q));
            l.to_vec()
        }
        "plucker_point" => line_origin_point(x(0)).as_slice().to_vec(),
        "quat_normalize" => {
            let q = na::UnitQuaternion::new_normalize(na::Quaternion::new(
                x(0)[0],
                x(0)[1],
                x(0)[2],
                x(0)[3],
            ));
            vec![q.w, q.i, q.j, q.k]
        }
        "plucker_closest" => closest_on_line(x(0), &v3(x(1))).as_slice().to_vec(),
        "plucker_point_distance" => {
            let p = v3(x(1));
            vec![(p - closest_on_line(x(0), &p)).norm()]
        }
        "plucker_distance" => {
            // The closest points of the two lines by least squares (nalgebra's SVD).
            let (pa, pb) = (line_origin_point(x(0)), line_origin_point(x(1)));
            let (ua, ub) = (v3(&x(0)[3..]).normalize(), v3(&x(1)[3..]).normalize());
            let a = na::Matrix3x2::from_columns(&[ua, -ub]);
            let st = a.svd(true, true).solve(&(pb - pa), 1e-14).unwrap();
            vec![(pa + ua * st[0] - pb - ub * st[1]).norm()]
        }
        "vq_compose" => vq_of(&(vq_iso(x(0)) * vq_iso(x(1)))),
        "vq_inverse" => vq_of(&vq_iso(x(0)).inverse()),
        "vq_act" => (vq_iso(x(0)) * na::Point3::new(x(1)[0], x(1)[1], x(1)[2]))
            .coords
            .as_slice()
            .to_vec(),
        _ => return None,
    })
}

fn v3(v: &[f64]) -> na::Vector3<f64> {
    na::Vector3::new(v[0], v[1], v[2])
}

fn plucker_of(p: &na::Vector3<f64>, w: &na::Vector3<f64>) -> [f64; 6] {
    let v = p.cross(w);
    [v[0], v[1], v[2], w[0], w[1], w[2]]
}

/// The point of a line nearest the origin as the minimum-norm solution of x × w = v
/// (nalgebra's SVD pseudo-inverse), not the closed form.
fn line_origin_point(l: &[f64]) -> na::Vector3<f64> {
    let (v, w) = (v3(&l[..3]), v3(&l[3..]));
    // x × w = v  ⇔  [w]ₓ x = −v.
    skew(w.as_slice())
        .svd(true, true)
        .solve(&(-v), 1e-14)
        .unwrap()
}

fn closest_on_line(l: &[f64], p: &na::Vector3<f64>) -> na::Vector3<f64> {
    let x0 = line_origin_point(l);
    let u = v3(&l[3..]).normalize();
    x0 + u * u.dot(&(p - x0))
}

/// nalgebra's `Matrix::exp` of the se(3) generator of a twist (v, ω).
fn se3_exp_reference(s: &[f64]) -> Vec<f64> {
    let (v, w) = (&s[..3], &s[3..]);
    let mut g = na::Matrix4::zeros();
    g.fixed_view_mut::<3, 3>(0, 0).copy_from(&skew(w));
    g[(0, 3)] = v[0];
    g[(1, 3)] = v[1];
    g[(2, 3)] = v[2];
    se3_of(&g.exp())
}

fn close(got: &[f64], want: &[f64], tol: f64) -> bool {
    got.len() == want.len()
        && got
            .iter()
            .zip(want)
            .all(|(g, w)| (g - w).abs() <= tol * w.abs().max(1.0))
}

/// Round-trip checks for kernels whose reference is another kernel's inverse.
fn round_trip(name: &str, a: &[Vec<f64>], got: &[f64]) -> Option<bool> {
    let x = |i: usize| &a[i];
    Some(match name {
        "udq_normalize" => {
            // Unit (|r| = 1, r·d = 0), the same rotation, and the same translation
            // 2·(d/|r|)·conj(r/|r|), computed with nalgebra's quaternions.
            let q = |v: &[f64]| na::Quaternion::new(v[0], v[1], v[2], v[3]);
            let (r, d) = (q(&got[..4]), q(&got[4..]));
            let n = q(&x(0)[..4]).norm();
            let (r0, d0) = (q(&x(0)[..4]) / n, q(&x(0)[4..]) / n);
            let t = (d * r.conjugate()) * 2.0;
            let t0 = (d0 * r0.conjugate()) * 2.0;
            (r.norm() - 1.0).abs() < 1e-14
                && r.dot(&d).abs() < 1e-13
                && (r - r0).norm() < 1e-14
                && t.w.abs() < 1e-13
                && (t.imag() - t0.imag()).norm() < 1e-13 * t0.imag().norm().max(1.0)
        }
        "so3_to_rpy_zyx" | "so3_to_rpy_xyz" | "so3_to_rpy_yxz" => {
            let order = &name[11..];
            // Rebuild the matrix from the angles (nalgebra) and compare; pitch in [-pi/2, pi/2].
            close(&rows(&rpy_matrix(order, got)), x(0), 1e-13) && got[1].abs() <= FRAC_PI_2 + 1e-15
        }
        "so3_to_eul" => {
            let m = rot_axis(2, got[0]) * rot_axis(1, got[1]) * rot_axis(2, got[2]);
            close(&rows(&m), x(0), 1e-13) && got[1] >= 0.0 && got[1] <= PI
        }
        "se2_log" => {
            let s = got;
            let m = na::Matrix3::new(0.0, -s[2], s[0], s[2], 0.0, s[1], 0.0, 0.0, 0.0).exp();
            let back = [m[(0, 0)], m[(1, 0)], m[(0, 2)], m[(1, 2)]];
            close(&back, x(0), 1e-13) && s[2].abs() <= PI
        }
        "so3_to_angvec" => {
            let axis = na::Unit::new_normalize(na::Vector3::from_column_slice(&got[1..]));
            let back = rows(na::Rotation3::from_axis_angle(&axis, got[0]).matrix());
            close(&back, x(0), 1e-13) && got[0] >= 0.0 && got[0] <= PI
        }
        "so3_to_eul_flip" => {
            let m = rot_axis(2, got[0]) * rot_axis(1, got[1]) * rot_axis(2, got[2]);
            close(&rows(&m), x(0), 1e-13) && got[1] <= 0.0 && got[1] >= -PI
        }
        "so2_from_matrix" => close(&call("so2_to_matrix", &[got.to_vec()]), x(0), 0.0),
        "se2_from_matrix" => close(&call("se2_to_matrix", &[got.to_vec()]), x(0), 0.0),
        "se3_from_matrix" => close(&call("se3_to_matrix", &[got.to_vec()]), x(0), 0.0),
        "vq_log" | "udq_log" => {
            let back = se3_exp_reference(got);
            let direct = if name == "vq_log" {
                se3_of(&vq_iso(x(0)).to_homogeneous())
            } else {
                se3_of(&udq_iso(x(0)).to_homogeneous())
            };
            let n = got[3..].iter().map(|c| c * c).sum::<f64>().sqrt();
            close(&back, &direct, 1e-13) && n <= PI + 1e-15
        }
        "se3_log" => {
            let (v, w) = (&got[..3], &got[3..]);
            let mut g = na::Matrix4::zeros();
            g.fixed_view_mut::<3, 3>(0, 0).copy_from(&skew(w));
            g[(0, 3)] = v[0];
            g[(1, 3)] = v[1];
            g[(2, 3)] = v[2];
            let n = w.iter().map(|c| c * c).sum::<f64>().sqrt();
            close(&se3_of(&g.exp()), x(0), 1e-13) && n <= PI + 1e-15
        }
        "so3_log" => {
            let back = rows(na::Rotation3::new(na::Vector3::from_column_slice(got)).matrix());
            let n = got.iter().map(|v| v * v).sum::<f64>().sqrt();
            close(&back, x(0), 1e-13) && n <= PI + 1e-15
        }
        n if n.starts_with("so3_to_seq_") => {
            let seq = &n[11..];
            let b = seq.as_bytes();
            let mid_ok = if b[0] == b[2] {
                got[1] >= 0.0 && got[1] <= PI
            } else {
                got[1].abs() <= FRAC_PI_2 + 1e-15
            };
            close(&rows(&seq_matrix(seq, got)), x(0), 1e-13) && mid_ok
        }
        "quat_log" => {
            // exp(log q) = ±q, and the angle is the principal one.
            let back = qv(&na::UnitQuaternion::from_scaled_axis(
                na::Vector3::from_column_slice(got),
            ));
            let neg: Vec<f64> = back.iter().map(|v| -v).collect();
            let n = got.iter().map(|v| v * v).sum::<f64>().sqrt();
            (close(&back, x(0), 1e-13) || close(&neg, x(0), 1e-13)) && n <= PI + 1e-15
        }
        "udq_compose" => {
            let p = udq_iso(x(0)) * udq_iso(x(1));
            let g = udq_iso(got);
            close(&vq_of(&g)[..3], &vq_of(&p)[..3], 1e-13)
                && close(
                    &rows(g.rotation.to_rotation_matrix().matrix()),
                    &rows(p.rotation.to_rotation_matrix().matrix()),
                    1e-13,
                )
        }
        "udq_inverse" => {
            let p = udq_iso(x(0)).inverse();
            let g = udq_iso(got);
            close(&vq_of(&g)[..3], &vq_of(&p)[..3], 1e-13)
        }
        _ => return None,
    })
}

/// The operations that return Jacobians or adjoints (referenced in tests/jacobians.rs).
fn is_jacobian(op: &str) -> bool {
    op.contains("jacobian") || op == "adjoint" || op == "ad"
}

fn singular_points(e: &pose_sym::codegen::catalog::Entry) -> Vec<f64> {
    match (e.group, e.op) {
        (_, "exp") | (_, "log") => vec![0.0, 1e-12, 1e-8, 1e-4, PI - 1e-10, PI],
        _ => vec![],
    }
}

fn env_for(kernel: &Kernel, inputs: &[Vec<f64>]) -> BTreeMap<Symbol, f64> {
    let mut env = BTreeMap::new();
    for ((p, kind), vals) in kernel.params.iter().zip(inputs) {
        for (s, v) in kind.symbols(p).iter().zip(vals) {
            env.insert(Symbol::new(&s.to_string()), *v);
        }
    }
    env
}

/// Every kernel of these catalog groups against its definition and a reference.
fn check_groups(groups: &[&str]) {
    let mut rng = Rng(2026);
    let mut checked = 0;
    let entries: Vec<_> = CATALOG
        .iter()
        .filter(|e| groups.contains(&e.group))
        .collect();
    assert!(!entries.is_empty(), "{groups:?}");
    for e in &entries {
        let kernel = generate_str(e.spec).unwrap();
        let sings = singular_points(e);
        // The Jacobian kernels: their definition at a tenth of the inputs here.
        let n = if is_jacobian(e.op) { N / 10 } else { N };
        let cases = n + sings.len();
        for case in 0..cases {
            let sing = sings
                .get(case.wrapping_sub(n))
                .copied()
                .filter(|_| case >= n);
            let inputs: Vec<Vec<f64>> = kernel
                .params
                .iter()
                .map(|(_, kd)| sample(*kd, &mut rng, sing))
                .collect();
            let got = call(&kernel.name, &inputs);
            // (a) the definition as written, evaluated by pose-sym.
            let def = kernel.definition.eval(&env_for(&kernel, &inputs)).unwrap();
            assert!(
                close(&got, &def, 1e-13),
                "{}: {inputs:?}\n generated {got:?}\n definition {def:?}",
                kernel.name
            );
            // (b) an independent reference.
            if is_jacobian(e.op) {
                // Forward-mode dual numbers through the value kernels: tests/jacobians.rs.
            } else if let Some(want) = reference(&kernel.name, &inputs) {
                assert!(
                    close(&got, &want, 1e-13),
                    "{}: {inputs:?}\n generated {got:?}\n reference {want:?}",
                    kernel.name
                );
            } else {
                let ok = round_trip(&kernel.name, &inputs, &got)
                    .unwrap_or_else(|| panic!("{} has no reference", kernel.name));
                assert!(
                    ok,
                    "{}: round trip failed for {inputs:?} -> {got:?}",
                    kernel.name
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= N / 10 * entries.len());
}

/// The catalog's groups as the tests below split them: each test checks one slice.
const SPLIT: [&[&str]; 5] = [
    &["SO2", "SE2", "Twist2", "Twist3", "Plucker"],
    &["SO3"],
    &["SE3", "UnitQuaternion"],
    &["VQPose"],
    &["UnitDualQuaternion"],
];

#[test]
fn every_so2_se2_twist_and_line_kernel_matches_its_definition_and_a_reference() {
    check_groups(SPLIT[0]);
}

#[test]
fn every_so3_kernel_matches_its_definition_and_a_reference() {
    check_groups(SPLIT[1]);
}

#[test]
fn every_se3_and_unit_quaternion_kernel_matches_its_definition_and_a_reference() {
    check_groups(SPLIT[2]);
}

#[test]
fn every_vq_pose_kernel_matches_its_definition_and_a_reference() {
    check_groups(SPLIT[3]);
}

#[test]
fn every_unit_dual_quaternion_kernel_matches_its_definition_and_a_reference() {
    check_groups(SPLIT[4]);
}

#[test]
fn every_catalog_group_is_checked() {
    for e in CATALOG {
        assert!(
            SPLIT.iter().any(|g| g.contains(&e.group)),
            "{} is not checked",
            e.group
        );
    }
}

#[test]
fn angle_extraction_follows_the_toolbox_at_gimbal_lock() {
    for (order, f) in [
        ("zyx", k::so3_to_rpy_zyx as fn(&[f64; 9]) -> [f64; 3]),
        ("xyz", k::so3_to_rpy_xyz),
        ("yxz", k::so3_to_rpy_yxz),
    ] {
        for pitch in [FRAC_PI_2, -FRAC_PI_2] {
            let m: [f64; 9] = rows(&rpy_matrix(order, &[0.3, pitch, 0.5]))
                .try_into()
                .unwrap();
            let got = f(&m);
            assert_eq!(got[0], 0.0, "{order}: roll is set to 0 at pitch {pitch}");
            assert!((got[1] - pitch).abs() < 1e-15);
            assert!(
                close(&rows(&rpy_matrix(order, &got)), &m, 1e-15),
                "{order} {pitch}: {got:?}"
            );
        }
    }
    // ZYZ at theta = 0: phi = 0 and psi takes the sum.
    let m: [f64; 9] = rows(&(rot_axis(2, 0.1) * rot_axis(2, 0.3)))
        .try_into()
        .unwrap();
    let got = k::so3_to_eul(&m);
    assert_eq!(got[0], 0.0);
    assert!(
        (got[2] - 0.4).abs() < 1e-15 && got[1].abs() < 1e-15,
        "{got:?}"
    );
    // The book: tr2eul(eul2r(0.1, 0.2, 0.3)) = (0.1, 0.2, 0.3).
    let got = k::so3_to_eul(&k::so3_from_eul(&[0.1, 0.2, 0.3]));
    assert!(close(&got, &[0.1, 0.2, 0.3], 1e-15), "{got:?}");
}

#[test]
fn all_twelve_sequences_round_trip_at_their_singular_sets() {
    let names = [
        "xyx", "xzx", "yxy", "yzy", "zxz", "zyz", "xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
    ];
    for seq in names {
        let euler = seq.as_bytes()[0] == seq.as_bytes()[2];
        let mids: &[f64] = if euler {
            &[0.0, PI]
        } else {
            &[FRAC_PI_2, -FRAC_PI_2]
        };
        for &mid in mids {
            let m: [f64; 9] = rows(&seq_matrix(seq, &[0.4, mid, -0.7]))
                .try_into()
                .unwrap();
            let got = call(&format!("so3_to_seq_{seq}"), &[m.to_vec()]);
            // The Toolbox convention: one outer angle is 0 and the other takes the combination.
            let zero = if euler { got[0] } else { got[2] };
            assert_eq!(zero, 0.0, "{seq} at {mid}: {got:?}");
            assert!(
                close(&rows(&seq_matrix(seq, &got)), &m, 1e-15),
                "{seq} at {mid}: {got:?}"
            );
        }
    }
}

#[test]
fn trnorm_restores_orthonormality() {
    let mut rng = Rng(5);
    for _ in 0..1000 {
        let mut m: [f64; 9] = sample(Kind::SO3, &mut rng, None).try_into().unwrap();
        for v in m.iter_mut() {
            *v += rng.f(-1e-3, 1e-3);
        }
        let r = m3(&k::so3_trnorm(&m));
        assert!((r.transpose() * r - na::Matrix3::identity()).norm() < 1e-14);
        assert!((r.determinant() - 1.0).abs() < 1e-14);
    }
}

#[test]
fn so3_log_is_accurate_near_zero_and_pi() {
    // A rotation about a fixed axis: the log must return angle·axis to ~1e-14, where
    // nalgebra's scaled_axis errs by 8e-7 at pi - 1e-10.
    let axis = na::Unit::new_normalize(na::Vector3::new(0.3, -0.5, 0.8));
    for t in [0.0, 1e-12, 1e-8, 1e-4, 1.0, 3.0, PI - 1e-10] {
        let m: [f64; 9] = rows(na::Rotation3::from_axis_angle(&axis, t).matrix())
            .try_into()
            .unwrap();
        let got = k::so3_log(&m);
        let want = axis.into_inner() * t;
        for i in 0..3 {
            assert!(
                (got[i] - want[i]).abs() <= 1e-14 * t.max(1.0),
                "angle {t}: {got:?} vs {want:?}"
            );
        }
    }
    // At exactly pi the axis sign is a choice: the rotation must round-trip.
    let m: [f64; 9] = rows(na::Rotation3::from_axis_angle(&axis, PI).matrix())
        .try_into()
        .unwrap();
    let got = k::so3_log(&m);
    let n = got.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!((n - PI).abs() < 1e-14, "{got:?}");
    let back = rows(na::Rotation3::new(na::Vector3::from_column_slice(&got)).matrix());
    assert!(close(&back, &m, 1e-14));
}

#[test]
fn exp_and_log_are_accurate_near_zero_and_pi() {
    for t in [0.0, 1e-12, 1e-8, 1e-4, 1.0, PI - 1e-10, PI] {
        let w = [0.0, 0.0, t];
        let q = k::quat_exp(&w);
        assert!(
            (q[0] - (t / 2.0).cos()).abs() < 1e-16 && (q[3] - (t / 2.0).sin()).abs() < 1e-16,
            "{t}: {q:?}"
        );
        let back = k::quat_log(&q);
        assert!(
            (back[2] - t).abs() <= 1e-14 * t.max(1e-300),
            "log at {t}: {back:?}"
        );
    }
}

#[test]
fn op_counts_are_at_or_below_the_anchors() {
    let bar = [
        ("quat_compose", 28),
        ("quat_to_matrix", 28),
        ("quat_act", 30),
        ("quat_exp", 15),
        ("quat_log", 19),
        ("vq_compose", 61),
        ("vq_act", 33),
        ("se3_compose", 57),
        ("so3_from_rpy_zyx", 25),
        ("so3_to_rpy_zyx", 33),
        ("so2_compose", 6),
        ("so2_act", 6),
        ("so2_exp", 2),
        ("so2_log", 3),
        ("se2_compose", 14),
        ("se2_inverse", 8),
        ("se2_act", 8),
        ("se2_exp", 18),
        // SymForce's Pose3 is a quaternion and a translation: its "true SE(3)" exp and log
        // compare with the vector-quaternion pose.
        ("vq_exp", 63),
        ("vq_log", 81),
    ];
    for (name, max) in bar {
        let e = CATALOG
            .iter()
            .find(|e| e.spec.contains(&format!("fn {name}(")))
            .unwrap();
        let ops = generate_str(e.spec).unwrap().ops.total();
        assert!(ops <= max, "{name}: {ops} ops, the bar is {max}");
    }
}
