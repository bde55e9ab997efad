//! The Toolbox's classic functions (Tables 2.1–2.3) over nalgebra matrices, each a thin
//! layout adapter around a generated kernel of [`crate::kernels`].
//!
//! Names are the book's; where one Toolbox name takes several argument shapes, the Rust
//! names say which (`trexp` of a rotation vector, `trexp_twist` of a twist):
//!
//! | Toolbox | here |
//! |---|---|
//! | `rot2(θ)`, `trot2(θ)`, `transl2(x, y)` / `transl2(T)` | [`rot2`], [`trot2`], [`transl2`] / [`transl2_of`] |
//! | `rotx/y/z(θ)`, `trotx/y/z(θ)`, `transl(x, y, z)` / `transl(T)` | [`rotx`] …, [`trotx`] …, [`transl`] / [`transl_of`] |
//! | `skew`, `vex` (2D and 3D), `skewa`, `vexa` | [`skew2`], [`skew`], [`vex2`], [`vex`], [`skewa2`], [`skewa`], [`vexa2`], [`vexa`] |
//! | `trexp2`, `trlog2`, `trexp`, `trlog` | [`trexp2`], [`trexp2_twist`], [`trlog2`], [`trlog2_se2`], [`trexp`], [`trexp_twist`], [`trlog`], [`trlog_se3`] |
//! | `eul2r`, `eul2tr`, `tr2eul(…, 'flip')` | [`eul2r`], [`eul2tr`], [`tr2eul`] |
//! | `rpy2r`, `rpy2tr`, `tr2rpy` with `'zyx'`/`'xyz'`/`'yxz'` | [`rpy2r`], [`rpy2tr`], [`tr2rpy`] with [`RpyOrder`] |
//! | `angvec2r`, `angvec2tr`, `tr2angvec`, `oa2r` | [`angvec2r`], [`angvec2tr`], [`tr2angvec`], [`oa2r`] |
//! | `r2q`, `q2r`, `qqmul`, `qinv`, `qvmul` | [`r2q`], [`q2r`], [`qqmul`], [`qinv`], [`qvmul`] |
//! | `r2t`, `t2r`, `trinv`, `homtrans`, `e2h`, `h2e` | [`r2t`], [`t2r`], [`trinv`], [`homtrans`], [`e2h`], [`h2e`] |
//!
//! ```
//! use pose_runtime::classic::*;
//! // The chapter: R = rot2(0.2) prints 0.9801 -0.1987; 0.1987 0.9801.
//! let r = rot2(0.2);
//! assert!((r[(0, 1)] + 0.1987).abs() < 5e-5);
//! // tr2eul(eul2r(0.1, 0.2, 0.3)) = (0.1, 0.2, 0.3).
//! let g = tr2eul(&eul2r(0.1, 0.2, 0.3), false);
//! assert!((g - nalgebra::Vector3::new(0.1, 0.2, 0.3)).norm() < 1e-15);
//! ```

use crate::kernels as k;
use nalgebra::{Matrix2, Matrix3, Matrix4, Vector2, Vector3, Vector4, Vector6};

fn m3(a: &[f64; 9]) -> Matrix3<f64> {
    Matrix3::from_row_slice(a)
}

fn a9(m: &Matrix3<f64>) -> [f64; 9] {
    [
        m[(0, 0)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 0)],
        m[(1, 1)],
        m[(1, 2)],
        m[(2, 0)],
        m[(2, 1)],
        m[(2, 2)],
    ]
}

fn se3(t: &Matrix4<f64>) -> [f64; 12] {
    let mut a = [0.0; 12];
    for i in 0..3 {
        for j in 0..3 {
            a[i * 3 + j] = t[(i, j)];
        }
        a[9 + i] = t[(i, 3)];
    }
    a
}

fn m4(a: &[f64; 12]) -> Matrix4<f64> {
    Matrix4::from_row_slice(&k::se3_to_matrix(a))
}

fn se2(t: &Matrix3<f64>) -> [f64; 4] {
    [t[(0, 0)], t[(1, 0)], t[(0, 2)], t[(1, 2)]]
}

fn m3_of_se2(a: &[f64; 4]) -> Matrix3<f64> {
    Matrix3::from_row_slice(&k::se2_to_matrix(a))
}

/// `rot2(θ)`: the 2D rotation matrix (Eq. 2.4).
pub fn rot2(theta: f64) -> Matrix2<f64> {
    Matrix2::from_row_slice(&k::so2_to_matrix(&k::so2_exp(theta)))
}

/// `trot2(θ)`: rot2 as a homogeneous transform.
pub fn trot2(theta: f64) -> Matrix3<f64> {
    let [c, s] = k::so2_exp(theta);
    m3_of_se2(&[c, s, 0.0, 0.0])
}

/// `transl2(x, y)`: a pure 2D translation.
pub fn transl2(x: f64, y: f64) -> Matrix3<f64> {
    m3_of_se2(&[1.0, 0.0, x, y])
}

/// `transl2(T)`: the translation of a 2D transform.
pub fn transl2_of(t: &Matrix3<f64>) -> Vector2<f64> {
    Vector2::new(t[(0, 2)], t[(1, 2)])
}

/// `rotx(θ)`.
pub fn rotx(theta: f64) -> Matrix3<f64> {
    m3(&k::so3_rotx(theta))
}

/// `roty(θ)`.
pub fn roty(theta: f64) -> Matrix3<f64> {
    m3(&k::so3_roty(theta))
}

/// `rotz(θ)`.
pub fn rotz(theta: f64) -> Matrix3<f64> {
    m3(&k::so3_rotz(theta))
}

/// `r2t(R)`: a rotation as a homogeneous transform.
pub fn r2t(r: &Matrix3<f64>) -> Matrix4<f64> {
    let mut a = [0.0; 12];
    a[..9].copy_from_slice(&a9(r));
    m4(&a)
}

/// `t2r(T)`: the rotation of a homogeneous transform.
pub fn t2r(t: &Matrix4<f64>) -> Matrix3<f64> {
    t.fixed_view::<3, 3>(0, 0).into_owned()
}

/// `trotx(θ)`.
pub fn trotx(theta: f64) -> Matrix4<f64> {
    r2t(&rotx(theta))
}

/// `troty(θ)`.
pub fn troty(theta: f64) -> Matrix4<f64> {
    r2t(&roty(theta))
}

/// `trotz(θ)`.
pub fn trotz(theta: f64) -> Matrix4<f64> {
    r2t(&rotz(theta))
}

/// `transl(x, y, z)`: a pure 3D translation.
pub fn transl(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    m4(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, x, y, z])
}

/// `transl(T)`: the translation of a 3D transform.
pub fn transl_of(t: &Matrix4<f64>) -> Vector3<f64> {
    Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)])
}

/// `skew(ω)` of a 1-vector: the 2×2 matrix of Eq. 2.7.
pub fn skew2(w: f64) -> Matrix2<f64> {
    Matrix2::new(0.0, -w, w, 0.0)
}

/// `skew(v)` of a 3-vector: Eq. 2.19.
pub fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}

/// `vex(S)` of a 2×2 skew-symmetric matrix (its antisymmetric part).
pub fn vex2(s: &Matrix2<f64>) -> f64 {
    0.5 * (s[(1, 0)] - s[(0, 1)])
}

/// `vex(S)` of a 3×3 skew-symmetric matrix (its antisymmetric part).
pub fn vex(s: &Matrix3<f64>) -> Vector3<f64> {
    0.5 * Vector3::new(
        s[(2, 1)] - s[(1, 2)],
        s[(0, 2)] - s[(2, 0)],
        s[(1, 0)] - s[(0, 1)],
    )
}

/// `skewa(v)` of a 2D twist (v₁, v₂, ω): the 3×3 element of se(2).
pub fn skewa2(s: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -s[2], s[0], s[2], 0.0, s[1], 0.0, 0.0, 0.0)
}

/// `skewa(v)` of a 3D twist (v, ω): the 4×4 element of se(3).
pub fn skewa(s: &Vector6<f64>) -> Matrix4<f64> {
    let w = skew(&Vector3::new(s[3], s[4], s[5]));
    let mut m = Matrix4::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    m[(0, 3)] = s[0];
    m[(1, 3)] = s[1];
    m[(2, 3)] = s[2];
    m
}

/// `vexa(S)` of a 3×3 se(2) matrix.
pub fn vexa2(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(m[(0, 2)], m[(1, 2)], 0.5 * (m[(1, 0)] - m[(0, 1)]))
}

/// `vexa(S)` of a 4×4 se(3) matrix.
pub fn vexa(m: &Matrix4<f64>) -> Vector6<f64> {
    let w = vex(&m.fixed_view::<3, 3>(0, 0).into_owned());
    Vector6::new(m[(0, 3)], m[(1, 3)], m[(2, 3)], w[0], w[1], w[2])
}

/// `trexp2(θ)`: the exponential of so(2), rot2(θ).
pub fn trexp2(theta: f64) -> Matrix2<f64> {
    rot2(theta)
}

/// `trexp2(S)` of a 2D twist (v₁, v₂, ω): the exponential of se(2).
pub fn trexp2_twist(s: &Vector3<f64>) -> Matrix3<f64> {
    m3_of_se2(&k::se2_exp(&[s[0], s[1], s[2]]))
}

/// `trlog2(R)`: the principal logarithm of a 2D rotation, as the skew matrix of θ ∈ (−π, π]
/// (atan2, correct beyond ±π/2 where spatialmath 1.1.18's atan is not).
pub fn trlog2(r: &Matrix2<f64>) -> Matrix2<f64> {
    skew2(k::so2_log(&[r[(0, 0)], r[(1, 0)]]))
}

/// `trlog2(T)`: the logarithm of a 2D rigid transform, as a 3×3 se(2) matrix.
pub fn trlog2_se2(t: &Matrix3<f64>) -> Matrix3<f64> {
    skewa2(&Vector3::from(k::se2_log(&se2(t))))
}

/// `trexp(ω)`: the exponential of so(3) (Rodrigues, Eq. 2.18).
pub fn trexp(w: &Vector3<f64>) -> Matrix3<f64> {
    m3(&k::so3_exp(&[w[0], w[1], w[2]]))
}

/// `trexp(S)` of a twist (v, ω): the exponential of se(3) (Sect. 2.3.3).
pub fn trexp_twist(s: &Vector6<f64>) -> Matrix4<f64> {
    m4(&k::se3_exp(&[s[0], s[1], s[2], s[3], s[4], s[5]]))
}

/// `trlog(R)`: the principal logarithm of a rotation (angle in [0, π]) as a skew matrix;
/// accurate to ~1e-14 at every angle, including near and at π.
pub fn trlog(r: &Matrix3<f64>) -> Matrix3<f64> {
    skew(&Vector3::from(k::so3_log(&a9(r))))
}

/// `[theta, w] = trlog(R)`: the rotation angle in [0, π] and the unit axis (the axis is
/// zero for the identity; at exactly π its sign is the kernel's deterministic choice).
pub fn trlog_angle_axis(r: &Matrix3<f64>) -> (f64, Vector3<f64>) {
    let w = Vector3::from(k::so3_log(&a9(r)));
    let theta = w.norm();
    (theta, if theta > 0.0 { w / theta } else { w })
}

/// `trlog(T)`: the logarithm of a rigid transform as a 4×4 se(3) matrix.
pub fn trlog_se3(t: &Matrix4<f64>) -> Matrix4<f64> {
    skewa(&Vector6::from(k::se3_log(&se3(t))))
}

/// `eul2r(φ, θ, ψ)` = Rz(φ)·Ry(θ)·Rz(ψ) (Eq. 2.14).
pub fn eul2r(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    m3(&k::so3_from_eul(&[phi, theta, psi]))
}

/// `eul2tr(φ, θ, ψ)`.
pub fn eul2tr(phi: f64, theta: f64, psi: f64) -> Matrix4<f64> {
    r2t(&eul2r(phi, theta, psi))
}

/// `tr2eul(R)`: ZYZ angles with θ ∈ [0, π] (θ ∈ [−π, 0] with `flip`); at θ = 0 or π, φ = 0
/// and ψ takes the sum (conventions.md).
pub fn tr2eul(r: &Matrix3<f64>, flip: bool) -> Vector3<f64> {
    let a = a9(r);
    Vector3::from(if flip {
        k::so3_to_eul_flip(&a)
    } else {
        k::so3_to_eul(&a)
    })
}

/// The roll-pitch-yaw orders of the Toolbox.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RpyOrder {
    /// R = Rz(yaw)·Ry(pitch)·Rx(roll) (Eq. 2.15), the default.
    #[default]
    Zyx,
    /// R = Rx(yaw)·Ry(pitch)·Rz(roll) (Eq. 2.16).
    Xyz,
    /// R = Ry(yaw)·Rx(pitch)·Rz(roll).
    Yxz,
}

/// `rpy2r(roll, pitch, yaw, order)`.
pub fn rpy2r(roll: f64, pitch: f64, yaw: f64, order: RpyOrder) -> Matrix3<f64> {
    let v = [roll, pitch, yaw];
    m3(&match order {
        RpyOrder::Zyx => k::so3_from_rpy_zyx(&v),
        RpyOrder::Xyz => k::so3_from_rpy_xyz(&v),
        RpyOrder::Yxz => k::so3_from_rpy_yxz(&v),
    })
}

/// `rpy2tr(roll, pitch, yaw, order)`.
pub fn rpy2tr(roll: f64, pitch: f64, yaw: f64, order: RpyOrder) -> Matrix4<f64> {
    r2t(&rpy2r(roll, pitch, yaw, order))
}

/// `tr2rpy(R, order)`: (roll, pitch, yaw) with pitch ∈ [−π/2, π/2]; at pitch = ±π/2 roll = 0
/// and yaw takes the combination (the Toolbox's convention, not nalgebra's).
pub fn tr2rpy(r: &Matrix3<f64>, order: RpyOrder) -> Vector3<f64> {
    let a = a9(r);
    Vector3::from(match order {
        RpyOrder::Zyx => k::so3_to_rpy_zyx(&a),
        RpyOrder::Xyz => k::so3_to_rpy_xyz(&a),
        RpyOrder::Yxz => k::so3_to_rpy_yxz(&a),
    })
}

/// `angvec2r(θ, v)`: Rodrigues' formula about `v` normalised (Eq. 2.18).
pub fn angvec2r(theta: f64, v: &Vector3<f64>) -> Matrix3<f64> {
    let v = crate::group::in_norm_range([v[0], v[1], v[2]]);
    m3(&k::so3_from_angvec(theta, &v))
}

/// `angvec2tr(θ, v)`.
pub fn angvec2tr(theta: f64, v: &Vector3<f64>) -> Matrix4<f64> {
    r2t(&angvec2r(theta, v))
}

/// `[θ, v] = tr2angvec(R)`: the angle in [0, π] and the unit axis (0 for the identity).
pub fn tr2angvec(r: &Matrix3<f64>) -> (f64, Vector3<f64>) {
    let [t, x, y, z] = k::so3_to_angvec(&a9(r));
    (t, Vector3::new(x, y, z))
}

/// `oa2r(o, a)`: the rotation whose y-axis is along `o` and z-axis along `a` (Eq. 2.17).
pub fn oa2r(o: &Vector3<f64>, a: &Vector3<f64>) -> Matrix3<f64> {
    m3(&k::so3_from_oa(&[o[0], o[1], o[2]], &[a[0], a[1], a[2]]))
}

/// `r2q(R)`: the unit quaternion `[s, x, y, z]` of a rotation, with s ≥ 0.
pub fn r2q(r: &Matrix3<f64>) -> Vector4<f64> {
    Vector4::from(k::quat_from_matrix(&a9(r)))
}

/// `q2r(q)`: the rotation matrix of a unit quaternion `[s, x, y, z]`.
pub fn q2r(q: &Vector4<f64>) -> Matrix3<f64> {
    m3(&k::quat_to_matrix(&[q[0], q[1], q[2], q[3]]))
}

/// `qqmul(q1, q2)`: the Hamilton product.
pub fn qqmul(a: &Vector4<f64>, b: &Vector4<f64>) -> Vector4<f64> {
    Vector4::from(k::quat_compose(
        &[a[0], a[1], a[2], a[3]],
        &[b[0], b[1], b[2], b[3]],
    ))
}

/// `qinv(q)`: the inverse (conjugate) of a unit quaternion.
pub fn qinv(q: &Vector4<f64>) -> Vector4<f64> {
    Vector4::from(k::quat_inverse(&[q[0], q[1], q[2], q[3]]))
}

/// `qvmul(q, v)`: the vector rotated by a unit quaternion.
pub fn qvmul(q: &Vector4<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::from(k::quat_act(&[q[0], q[1], q[2], q[3]], &[v[0], v[1], v[2]]))
}

/// `trinv(T)`: the structural inverse of a rigid transform, `[Rᵀ −Rᵀt; 0 1]` (Eq. 2.25).
pub fn trinv(t: &Matrix4<f64>) -> Matrix4<f64> {
    m4(&k::se3_inverse(&se3(t)))
}

/// `homtrans(T, p)`: a point transformed by a rigid transform.
pub fn homtrans(t: &Matrix4<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    Vector3::from(k::se3_act(&se3(t), &[p[0], p[1], p[2]]))
}

/// `e2h(p)`: Euclidean to homogeneous.
pub fn e2h(p: &Vector3<f64>) -> Vector4<f64> {
    Vector4::new(p[0], p[1], p[2], 1.0)
}

/// `h2e(p)`: homogeneous to Euclidean (divides by the last element).
pub fn h2e(p: &Vector4<f64>) -> Vector3<f64> {
    Vector3::new(p[0] / p[3], p[1] / p[3], p[2] / p[3])
}

/// A 2D twist (v₁, v₂, ω), moment first as the book prints it (`( 2 -1; 1 )`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist2 {
    /// The twist vector `[v₁, v₂, ω]`.
    pub s: [f64; 3],
}

impl Twist2 {
    /// `Twist('R', C)`: unit rotation about the point `C`.
    pub fn revolute(c: &Vector2<f64>) -> Twist2 {
        Twist2 {
            s: k::twist2_revolute(&[c[0], c[1]]),
        }
    }

    /// `Twist('T', d)`: unit translation along `d`.
    pub fn prismatic(d: &Vector2<f64>) -> Twist2 {
        Twist2 {
            s: k::twist2_prismatic(&[d[0], d[1]]),
        }
    }

    /// `Twist(T)`: the twist of a 2D transform (its logarithm).
    pub fn from_matrix(t: &Matrix3<f64>) -> Twist2 {
        Twist2 {
            s: k::se2_log(&se2(t)),
        }
    }

    /// `tw.theta`: |ω|.
    pub fn theta(&self) -> f64 {
        k::twist2_theta(&self.s)
    }

    /// `tw.pole`: the point the rotation is about.
    pub fn pole(&self) -> Vector2<f64> {
        Vector2::from(k::twist2_pole(&self.s))
    }

    /// `tw.T(θ)`: exp(θ·S).
    pub fn t(&self, theta: f64) -> Matrix3<f64> {
        trexp2_twist(&(Vector3::from(self.s) * theta))
    }

    /// `tw.v`: the moment.
    pub fn v(&self) -> Vector2<f64> {
        Vector2::new(self.s[0], self.s[1])
    }

    /// `tw.w`: the rotation.
    pub fn w(&self) -> f64 {
        self.s[2]
    }

    /// `tw.se`: the se(2) generator (augmented skew-symmetric).
    pub fn se(&self) -> Matrix3<f64> {
        skewa2(&Vector3::from(self.s))
    }

    /// `tw1 * tw2` = log(exp(tw1)·exp(tw2)).
    pub fn compose(&self, o: &Twist2) -> Twist2 {
        Twist2::from_matrix(&(self.t(1.0) * o.t(1.0)))
    }
}

/// A 3D twist (v, ω), moment first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist3 {
    /// The twist vector `[v₁, v₂, v₃, ω₁, ω₂, ω₃]`.
    pub s: [f64; 6],
}

impl Twist3 {
    /// `Twist('R', a, q, p)`: rotation about the axis along `a` through `q`, pitch `p`.
    pub fn revolute(a: &Vector3<f64>, q: &Vector3<f64>, pitch: f64) -> Twist3 {
        Twist3 {
            s: k::twist3_revolute(&[a[0], a[1], a[2]], &[q[0], q[1], q[2]], pitch),
        }
    }

    /// `Twist('T', d)`: unit translation along `d`.
    pub fn prismatic(d: &Vector3<f64>) -> Twist3 {
        Twist3 {
            s: k::twist3_prismatic(&[d[0], d[1], d[2]]),
        }
    }

    /// `tw.line`: the Plücker line of the screw axis as (moment, direction).
    pub fn line(&self) -> (Vector3<f64>, Vector3<f64>) {
        let l = k::twist3_line(&self.s);
        (
            Vector3::new(l[0], l[1], l[2]),
            Vector3::new(l[3], l[4], l[5]),
        )
    }

    /// `tw.line` as a [`crate::plucker::Plucker`] object.
    pub fn plucker(&self) -> crate::plucker::Plucker<f64> {
        crate::plucker::Plucker::new_unchecked(k::twist3_line(&self.s))
    }

    /// `tw.v`: the moment.
    pub fn v(&self) -> Vector3<f64> {
        Vector3::new(self.s[0], self.s[1], self.s[2])
    }

    /// `tw.w`: the direction of the screw axis (times the rotation).
    pub fn w(&self) -> Vector3<f64> {
        Vector3::new(self.s[3], self.s[4], self.s[5])
    }

    /// `tw.se`: the se(3) generator (augmented skew-symmetric, Eq. 2.30).
    pub fn se(&self) -> Matrix4<f64> {
        skewa(&Vector6::from(self.s))
    }

    /// `tw1 * tw2` = log(exp(tw1)·exp(tw2)).
    pub fn compose(&self, o: &Twist3) -> Twist3 {
        Twist3::from_matrix(&(self.t(1.0) * o.t(1.0)))
    }

    /// `Twist(T)`: the twist of a rigid transform (its logarithm).
    pub fn from_matrix(t: &Matrix4<f64>) -> Twist3 {
        Twist3 {
            s: k::se3_log(&se3(t)),
        }
    }

    /// `tw.theta`: |ω|.
    pub fn theta(&self) -> f64 {
        k::twist3_theta(&self.s)
    }

    /// `tw.pitch`: ωᵀv/|ω|² (the book prints ωᵀv, equal only for a unit twist).
    pub fn pitch(&self) -> f64 {
        k::twist3_pitch(&self.s)
    }

    /// `tw.pole`: ω × v/|ω|², a point on the screw axis.
    pub fn pole(&self) -> Vector3<f64> {
        Vector3::from(k::twist3_pole(&self.s))
    }

    /// `tw.T(θ)`: exp(θ·S).
    pub fn t(&self, theta: f64) -> Matrix4<f64> {
        trexp_twist(&(Vector6::from(self.s) * theta))
    }
}
