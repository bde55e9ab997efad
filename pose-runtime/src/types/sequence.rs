//! The twelve three-angle sequences of Sect. 2.2.1.2: six Eulerian (XYX … ZYZ) and six
//! Cardanian (XYZ … ZYX), each `R = R_a(θ₁)·R_b(θ₂)·R_c(θ₃)`, both ways through generated
//! kernels (the extraction formulas `pose derive` proves).

use crate::kernels as k;
use crate::Real;

/// A rotation sequence, named by its axes in the order the rotations multiply.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(clippy::upper_case_acronyms)]
pub enum Sequence {
    /// Rx·Ry·Rx.
    XYX,
    /// Rx·Rz·Rx.
    XZX,
    /// Ry·Rx·Ry.
    YXY,
    /// Ry·Rz·Ry.
    YZY,
    /// Rz·Rx·Rz.
    ZXZ,
    /// Rz·Ry·Rz: the Toolbox's Euler angles (Eq. 2.14).
    ZYZ,
    /// Rx·Ry·Rz: roll-pitch-yaw `'xyz'` reversed (Eq. 2.16 is Rx(yaw)·Ry(pitch)·Rz(roll)).
    XYZ,
    /// Rx·Rz·Ry.
    XZY,
    /// Ry·Rx·Rz.
    YXZ,
    /// Ry·Rz·Rx: the Apollo IMU's gimbals (Sect. 2.2.1.3).
    YZX,
    /// Rz·Rx·Ry.
    ZXY,
    /// Rz·Ry·Rx: yaw-pitch-roll (Eq. 2.15).
    ZYX,
}

impl Sequence {
    /// All twelve, Eulerian first.
    pub const ALL: [Sequence; 12] = [
        Sequence::XYX,
        Sequence::XZX,
        Sequence::YXY,
        Sequence::YZY,
        Sequence::ZXZ,
        Sequence::ZYZ,
        Sequence::XYZ,
        Sequence::XZY,
        Sequence::YXZ,
        Sequence::YZX,
        Sequence::ZXY,
        Sequence::ZYX,
    ];

    /// Whether the first and last axes are the same (singular where θ₂ ∈ {0, π}); a
    /// Cardanian sequence is singular where θ₂ = ±π/2.
    pub fn is_eulerian(self) -> bool {
        matches!(
            self,
            Sequence::XYX
                | Sequence::XZX
                | Sequence::YXY
                | Sequence::YZY
                | Sequence::ZXZ
                | Sequence::ZYZ
        )
    }

    /// The row-major rotation matrix of the angles.
    ///
    /// ```
    /// use pose_runtime::types::Sequence;
    /// let r = Sequence::ZYX.matrix(&[0.3, 0.2, 0.1f64]);
    /// let a = Sequence::ZYX.angles(&r);
    /// assert!((a[0] - 0.3).abs() < 1e-15 && (a[2] - 0.1).abs() < 1e-15);
    /// ```
    pub fn matrix<T: Real>(self, a: &[T; 3]) -> [T; 9] {
        match self {
            Sequence::XYX => k::so3_from_seq_xyx(a),
            Sequence::XZX => k::so3_from_seq_xzx(a),
            Sequence::YXY => k::so3_from_seq_yxy(a),
            Sequence::YZY => k::so3_from_seq_yzy(a),
            Sequence::ZXZ => k::so3_from_seq_zxz(a),
            Sequence::ZYZ => k::so3_from_seq_zyz(a),
            Sequence::XYZ => k::so3_from_seq_xyz(a),
            Sequence::XZY => k::so3_from_seq_xzy(a),
            Sequence::YXZ => k::so3_from_seq_yxz(a),
            Sequence::YZX => k::so3_from_seq_yzx(a),
            Sequence::ZXY => k::so3_from_seq_zxy(a),
            Sequence::ZYX => k::so3_from_seq_zyx(a),
        }
    }

    /// The angles of a rotation: θ₂ ∈ [0, π] (Eulerian) or [−π/2, π/2] (Cardanian); at the
    /// singular set θ₁ = 0 and θ₃ takes the combination.
    pub fn angles<T: Real>(self, r: &[T; 9]) -> [T; 3] {
        match self {
            Sequence::XYX => k::so3_to_seq_xyx(r),
            Sequence::XZX => k::so3_to_seq_xzx(r),
            Sequence::YXY => k::so3_to_seq_yxy(r),
            Sequence::YZY => k::so3_to_seq_yzy(r),
            Sequence::ZXZ => k::so3_to_seq_zxz(r),
            Sequence::ZYZ => k::so3_to_seq_zyz(r),
            Sequence::XYZ => k::so3_to_seq_xyz(r),
            Sequence::XZY => k::so3_to_seq_xzy(r),
            Sequence::YXZ => k::so3_to_seq_yxz(r),
            Sequence::YZX => k::so3_to_seq_yzx(r),
            Sequence::ZXY => k::so3_to_seq_zxy(r),
            Sequence::ZYX => k::so3_to_seq_zyx(r),
        }
    }
}
