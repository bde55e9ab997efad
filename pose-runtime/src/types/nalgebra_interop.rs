//! `From` conversions with nalgebra's rotation, isometry and matrix types (f64); from a
//! matrix it is `TryFrom`, validated as the constructors validate.
use super::*;
use nalgebra as na;

impl From<na::Rotation3<f64>> for SO3<f64> {
    fn from(r: na::Rotation3<f64>) -> SO3<f64> {
        let m = r.matrix();
        SO3::from_matrix_unchecked(core::array::from_fn(|k| m[(k / 3, k % 3)]))
    }
}

impl From<SO3<f64>> for na::Rotation3<f64> {
    fn from(r: SO3<f64>) -> na::Rotation3<f64> {
        na::Rotation3::from_matrix_unchecked(na::Matrix3::from_row_slice(&r.0))
    }
}

impl From<na::UnitQuaternion<f64>> for UnitQuaternion<f64> {
    /// The scalar part is made non-negative (the same rotation).
    fn from(q: na::UnitQuaternion<f64>) -> UnitQuaternion<f64> {
        let v = [q.w, q.i, q.j, q.k];
        UnitQuaternion(if v[0] < 0.0 { v.map(|x| -x) } else { v })
    }
}

impl From<UnitQuaternion<f64>> for na::UnitQuaternion<f64> {
    fn from(q: UnitQuaternion<f64>) -> na::UnitQuaternion<f64> {
        na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.0[0], q.0[1], q.0[2], q.0[3]))
    }
}

impl From<na::UnitComplex<f64>> for SO2<f64> {
    fn from(c: na::UnitComplex<f64>) -> SO2<f64> {
        SO2([c.re, c.im])
    }
}

impl From<SO2<f64>> for na::UnitComplex<f64> {
    fn from(r: SO2<f64>) -> na::UnitComplex<f64> {
        na::UnitComplex::from_cos_sin_unchecked(r.0[0], r.0[1])
    }
}

impl From<na::Isometry3<f64>> for SE3<f64> {
    fn from(i: na::Isometry3<f64>) -> SE3<f64> {
        let r: SO3<f64> = i.rotation.to_rotation_matrix().into();
        let t = i.translation.vector;
        SE3::from_parts(r, [t[0], t[1], t[2]])
    }
}

impl From<SE3<f64>> for na::Isometry3<f64> {
    fn from(p: SE3<f64>) -> na::Isometry3<f64> {
        let r: na::Rotation3<f64> = p.rotation().into();
        let t = p.translation();
        na::Isometry3::from_parts(
            na::Translation3::new(t[0], t[1], t[2]),
            na::UnitQuaternion::from_rotation_matrix(&r),
        )
    }
}

impl From<na::Isometry2<f64>> for SE2<f64> {
    fn from(i: na::Isometry2<f64>) -> SE2<f64> {
        SE2([
            i.rotation.re,
            i.rotation.im,
            i.translation.x,
            i.translation.y,
        ])
    }
}

impl From<SE2<f64>> for na::Isometry2<f64> {
    fn from(p: SE2<f64>) -> na::Isometry2<f64> {
        na::Isometry2::from_parts(
            na::Translation2::new(p.0[2], p.0[3]),
            na::UnitComplex::from_cos_sin_unchecked(p.0[0], p.0[1]),
        )
    }
}

impl From<na::Rotation2<f64>> for SO2<f64> {
    fn from(r: na::Rotation2<f64>) -> SO2<f64> {
        SO2([r.matrix()[(0, 0)], r.matrix()[(1, 0)]])
    }
}

impl From<SO2<f64>> for na::Rotation2<f64> {
    fn from(r: SO2<f64>) -> na::Rotation2<f64> {
        na::Rotation2::from_matrix_unchecked(na::Matrix2::new(r.0[0], -r.0[1], r.0[1], r.0[0]))
    }
}

impl From<SO3<f64>> for na::Matrix3<f64> {
    fn from(r: SO3<f64>) -> na::Matrix3<f64> {
        na::Matrix3::from_row_slice(&r.0)
    }
}

impl TryFrom<na::Matrix3<f64>> for SO3<f64> {
    type Error = PoseError;
    /// Checked: finite, orthonormal, det +1.
    fn try_from(m: na::Matrix3<f64>) -> Result<SO3<f64>, PoseError> {
        SO3::from_matrix(core::array::from_fn(|k| m[(k / 3, k % 3)]))
    }
}

impl From<SE3<f64>> for na::Matrix4<f64> {
    fn from(p: SE3<f64>) -> na::Matrix4<f64> {
        na::Matrix4::from_row_slice(&p.matrix())
    }
}

impl TryFrom<na::Matrix4<f64>> for SE3<f64> {
    type Error = PoseError;
    /// Checked: a rotation block and the bottom row [0 0 0 1].
    fn try_from(m: na::Matrix4<f64>) -> Result<SE3<f64>, PoseError> {
        SE3::from_matrix(core::array::from_fn(|k| m[(k / 4, k % 4)]))
    }
}

impl From<VQPose<f64>> for na::Isometry3<f64> {
    fn from(p: VQPose<f64>) -> na::Isometry3<f64> {
        let t = p.translation();
        na::Isometry3::from_parts(na::Translation3::new(t[0], t[1], t[2]), p.rotation().into())
    }
}

impl From<na::Isometry3<f64>> for VQPose<f64> {
    fn from(i: na::Isometry3<f64>) -> VQPose<f64> {
        let t = i.translation.vector;
        VQPose::new([t[0], t[1], t[2]], &i.rotation.into())
    }
}
