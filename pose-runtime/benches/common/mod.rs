//! What the benchmarks share: the input count, a small deterministic generator, and the same
//! inputs in each library's types.
#![allow(dead_code)] // each benchmark uses the inputs it compares

use nalgebra as na;
use pose_runtime::kernels as k;

pub mod batch_rows;

/// Inputs per iteration (as the anchors were measured).
pub const N: usize = 1024;

/// A linear congruential generator: the same inputs on every run.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [−1, 1).
    pub fn f(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    /// A random unit quaternion `[s, x, y, z]`.
    pub fn quat(&mut self) -> [f64; 4] {
        let v = [self.f(), self.f(), self.f(), self.f()];
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        v.map(|x| x / n)
    }
}

/// N inputs of each kind, as pose's arrays and as nalgebra's and glam's types.
pub struct Inputs {
    /// Unit quaternions, and a second set.
    pub qs: Vec<[f64; 4]>,
    pub qs2: Vec<[f64; 4]>,
    /// Points, and rotation vectors.
    pub ps: Vec<[f64; 3]>,
    pub ws: Vec<[f64; 3]>,
    pub na_q: Vec<na::UnitQuaternion<f64>>,
    pub na_q2: Vec<na::UnitQuaternion<f64>>,
    pub gl_q: Vec<glam::DQuat>,
    pub gl_q2: Vec<glam::DQuat>,
    pub na_p: Vec<na::Vector3<f64>>,
    pub gl_p: Vec<glam::DVec3>,
    /// SE(3) poses (R row-major, t), and a second set.
    pub se3: Vec<[f64; 12]>,
    pub se3b: Vec<[f64; 12]>,
    /// The same poses as nalgebra's quaternion isometry, its (R, t) one, and glam's affine.
    pub na_iso: Vec<na::Isometry3<f64>>,
    pub na_iso2: Vec<na::Isometry3<f64>>,
    pub na_isom: Vec<na::IsometryMatrix3<f64>>,
    pub na_isom2: Vec<na::IsometryMatrix3<f64>>,
    pub gl_aff: Vec<glam::DAffine3>,
    pub gl_aff2: Vec<glam::DAffine3>,
    /// The same poses as vector–quaternion poses.
    pub vq: Vec<[f64; 7]>,
    pub vq2: Vec<[f64; 7]>,
    /// The rotations of `qs` as matrices.
    pub mats: Vec<[f64; 9]>,
    pub na_rot: Vec<na::Rotation3<f64>>,
}

impl Inputs {
    /// The inputs, from a fixed seed.
    pub fn new() -> Inputs {
        let mut r = Rng(7);
        let qs: Vec<[f64; 4]> = (0..N).map(|_| r.quat()).collect();
        let qs2: Vec<[f64; 4]> = (0..N).map(|_| r.quat()).collect();
        let ps: Vec<[f64; 3]> = (0..N).map(|_| [r.f(), r.f(), r.f()]).collect();
        let ws: Vec<[f64; 3]> = (0..N).map(|_| [r.f(), r.f(), r.f()]).collect();
        let nq = |q: &[f64; 4]| {
            na::UnitQuaternion::new_unchecked(na::Quaternion::new(q[0], q[1], q[2], q[3]))
        };
        let gq = |q: &[f64; 4]| glam::DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
        let se3: Vec<[f64; 12]> = (0..N)
            .map(|i| {
                let mut a = [0.0; 12];
                a[..9].copy_from_slice(&k::quat_to_matrix(&qs[i]));
                a[9..].copy_from_slice(&ps[i]);
                a
            })
            .collect();
        let se3b: Vec<[f64; 12]> = se3
            .iter()
            .rev()
            .map(|a| {
                let mut b = *a;
                b[9] += 1.0;
                b
            })
            .collect();
        let rot = |a: &[f64; 12]| {
            na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(&a[..9]))
        };
        let iso = |a: &[f64; 12]| {
            na::Isometry3::from_parts(
                na::Translation3::new(a[9], a[10], a[11]),
                na::UnitQuaternion::from_rotation_matrix(&rot(a)),
            )
        };
        let isom = |a: &[f64; 12]| {
            na::IsometryMatrix3::from_parts(na::Translation3::new(a[9], a[10], a[11]), rot(a))
        };
        let aff = |a: &[f64; 12]| {
            glam::DAffine3::from_cols_array(&[
                a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8], a[9], a[10], a[11],
            ])
        };
        let mats: Vec<[f64; 9]> = qs.iter().map(k::quat_to_matrix).collect();
        Inputs {
            na_q: qs.iter().map(nq).collect(),
            na_q2: qs2.iter().map(nq).collect(),
            gl_q: qs.iter().map(gq).collect(),
            gl_q2: qs2.iter().map(gq).collect(),
            na_p: ps
                .iter()
                .map(|p| na::Vector3::new(p[0], p[1], p[2]))
                .collect(),
            gl_p: ps
                .iter()
                .map(|p| glam::DVec3::new(p[0], p[1], p[2]))
                .collect(),
            na_iso: se3.iter().map(iso).collect(),
            na_iso2: se3b.iter().map(iso).collect(),
            na_isom: se3.iter().map(isom).collect(),
            na_isom2: se3b.iter().map(isom).collect(),
            gl_aff: se3.iter().map(aff).collect(),
            gl_aff2: se3b.iter().map(aff).collect(),
            vq: se3.iter().map(k::vq_from_se3).collect(),
            vq2: se3b.iter().map(k::vq_from_se3).collect(),
            na_rot: mats
                .iter()
                .map(|m| na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(m)))
                .collect(),
            mats,
            qs,
            qs2,
            ps,
            ws,
            se3,
            se3b,
        }
    }
}
