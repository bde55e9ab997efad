//! The uniform Lie-group interface of the typed API (Sophus's shape): every group composes,
//! inverts, acts on points, and has exp/log and a matrix, all through generated kernels.

use crate::Real;
use core::fmt;

/// A Lie group of poses or rotations.
///
/// ```
/// use pose_runtime::group::LieGroup;
/// use pose_runtime::types::SO3;
/// let r = SO3::rz(0.3);
/// let id = r.compose(&r.inverse());
/// assert!(id.distance(&SO3::identity()) < 1e-15);
/// assert!((SO3::exp(&r.log()).distance(&r)) < 1e-15);
/// ```
pub trait LieGroup: Sized + Copy {
    /// The scalar.
    type Scalar: Real;
    /// A point the group acts on (`[T; 2]` or `[T; 3]`).
    type Point;
    /// The tangent vector (the twist or rotation vector).
    type Tangent;
    /// The identity.
    fn identity() -> Self;
    /// `self · o`.
    fn compose(&self, o: &Self) -> Self;
    /// `self⁻¹`.
    fn inverse(&self) -> Self;
    /// `self · p`.
    fn act(&self, p: &Self::Point) -> Self::Point;
    /// The exponential map.
    fn exp(v: &Self::Tangent) -> Self;
    /// The principal logarithm.
    fn log(&self) -> Self::Tangent;
    /// The largest absolute difference between the two elements' matrices.
    fn distance(&self, o: &Self) -> Self::Scalar;
}

/// Tangent-space calculus on a group, as nalgebra matrices: the adjoint, hat/vee, the
/// Jacobians of the exponential and the operations with their Jacobians — every one a
/// generated kernel (`pose_sym::codegen::jacobian`, closed forms in `pose_sym::lie`).
///
/// Convention (Solà et al.'s "micro Lie theory", Sophus, manif): perturbations on the right,
/// x ⊕ δ = x·Exp(δ), tangents ordered as the chapter orders a twist, (v, ω); a Jacobian J of
/// y = f(x) satisfies f(x ⊕ δ) ≈ f(x) ⊕ Jδ. The Toolbox's `T.Ad` is [`Jacobians::adjoint`],
/// `tw.ad` is [`Jacobians::ad`].
///
/// ```
/// use pose_runtime::group::{Jacobians, LieGroup};
/// use pose_runtime::types::{UnitQuaternion, SO3};
/// let (a, b) = (UnitQuaternion::rpy(0.1, 0.2, 0.3), UnitQuaternion::rpy(-0.3, 0.5, 1.0));
/// let (ab, ja, jb) = a.compose_with_jacobians(&b);
/// assert!(ab.distance(&(a * b)) < 1e-15);
/// // ∂(a·b)/∂a = Ad(b⁻¹) = R(b)ᵀ, ∂(a·b)/∂b = I.
/// let rb = nalgebra::Matrix3::from_row_slice(&b.to_so3().matrix());
/// assert!((ja - rb.transpose()).abs().max() < 1e-15);
/// assert_eq!(jb, nalgebra::Matrix3::identity());
/// // Jr⁻¹(ξ)·Jr(ξ) = I.
/// let w = [0.3, -0.2, 0.9];
/// let i = UnitQuaternion::right_jacobian_inverse(&w) * UnitQuaternion::right_jacobian(&w);
/// assert!((i - nalgebra::Matrix3::identity()).abs().max() < 1e-14);
/// ```
pub trait Jacobians: LieGroup {
    /// A dim × dim matrix of the tangent (the adjoint, the Jacobians).
    type Jacobian;
    /// ∂(x·p)/∂x: point dimension × dim.
    type ActJacobian;
    /// ∂(x·p)/∂p: point dimension square.
    type PointJacobian;
    /// The Lie algebra's matrix of a tangent vector (`skew`, `skewa`).
    type Algebra;
    /// `Ad(x)`: x·Exp(δ) = Exp(Ad(x)·δ)·x.
    fn adjoint(&self) -> Self::Jacobian;
    /// `ad(ξ)`, the adjoint of the algebra.
    fn ad(v: &Self::Tangent) -> Self::Jacobian;
    /// The algebra's matrix of ξ.
    fn hat(v: &Self::Tangent) -> Self::Algebra;
    /// The tangent vector of an algebra matrix (its antisymmetric part).
    fn vee(m: &Self::Algebra) -> Self::Tangent;
    /// `(a·b, ∂/∂a, ∂/∂b)`.
    fn compose_with_jacobians(&self, o: &Self) -> (Self, Self::Jacobian, Self::Jacobian);
    /// `(a⁻¹·b, ∂/∂a, ∂/∂b)`.
    fn between_with_jacobians(&self, o: &Self) -> (Self, Self::Jacobian, Self::Jacobian);
    /// `(a⁻¹, ∂/∂a)`.
    fn inverse_with_jacobian(&self) -> (Self, Self::Jacobian);
    /// `(a·p, ∂/∂a, ∂/∂p)`.
    fn act_with_jacobians(
        &self,
        p: &Self::Point,
    ) -> (Self::Point, Self::ActJacobian, Self::PointJacobian);
    /// `(Exp ξ, Jr(ξ))`.
    fn exp_with_jacobian(v: &Self::Tangent) -> (Self, Self::Jacobian);
    /// `(Log a, Jr⁻¹(Log a))`; finite at a half turn.
    fn log_with_jacobian(&self) -> (Self::Tangent, Self::Jacobian);
    /// `Jr(ξ)`: Exp(ξ + δ) ≈ Exp(ξ)·Exp(Jr δ).
    fn right_jacobian(v: &Self::Tangent) -> Self::Jacobian;
    /// `Jr(ξ)⁻¹`.
    fn right_jacobian_inverse(v: &Self::Tangent) -> Self::Jacobian;
    /// `Jl(ξ)`: Exp(ξ + δ) ≈ Exp(Jl δ)·Exp(ξ).
    fn left_jacobian(v: &Self::Tangent) -> Self::Jacobian;
    /// `Jl(ξ)⁻¹`.
    fn left_jacobian_inverse(v: &Self::Tangent) -> Self::Jacobian;
}

/// Why raw data is not a valid group element.
#[derive(Clone, Debug, PartialEq)]
pub enum PoseError {
    /// An entry is NaN or infinite.
    NonFinite {
        /// Which entry (0-based, row-major).
        index: usize,
    },
    /// The columns are not orthonormal: the largest entry of |RᵀR − I|.
    NotOrthonormal {
        /// How far from orthonormal.
        error: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
    },
    /// The determinant is not +1 (a reflection has −1).
    Determinant {
        /// The determinant.
        det: f64,
    },
    /// The bottom row of a homogeneous matrix is not `[0 … 0 1]`.
    NotHomogeneous {
        /// The largest deviation.
        error: f64,
    },
    /// A quaternion, axis or direction of zero length (or a line through one point twice).
    ZeroNorm,
    /// A line's moment is not orthogonal to its direction: |v·ŵ|.
    NotPlucker {
        /// How far from orthogonal.
        error: f64,
    },
}

impl fmt::Display for PoseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PoseError::NonFinite { index } => {
                write!(f, "entry {index} (row-major) is not a finite number")
            }
            PoseError::NotOrthonormal { error, tolerance } => write!(
                f,
                "not a rotation: columns are {error:.3e} from orthonormal (tolerance {tolerance:.0e}); use trnorm to repair"
            ),
            PoseError::Determinant { det } => write!(
                f,
                "not a rotation: determinant is {det:.6} (a rotation has +1; -1 is a reflection)"
            ),
            PoseError::NotHomogeneous { error } => write!(
                f,
                "not a homogeneous transform: the bottom row is {error:.3e} from [0 ... 0 1]"
            ),
            PoseError::ZeroNorm => write!(f, "zero length: a rotation needs a non-zero quaternion or axis, a line a non-zero direction"),
            PoseError::NotPlucker { error } => write!(
                f,
                "not a line: the moment is {error:.3e} from orthogonal to the direction"
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for PoseError {}

/// The tolerance on |RᵀR − I| (largest entry) for a matrix to be accepted as a rotation.
pub const ORTHONORMAL_TOLERANCE: f64 = 1e-9;

/// Checks a row-major n×n matrix is finite, orthonormal within [`ORTHONORMAL_TOLERANCE`],
/// and has determinant +1.
pub fn check_rotation(r: &[f64], n: usize) -> Result<(), PoseError> {
    if let Some(index) = r.iter().position(|v| !v.is_finite()) {
        return Err(PoseError::NonFinite { index });
    }
    let mut error: f64 = 0.0;
    for i in 0..n {
        for j in 0..n {
            let dot: f64 = (0..n).map(|k| r[k * n + i] * r[k * n + j]).sum();
            let want = if i == j { 1.0 } else { 0.0 };
            error = error.max((dot - want).abs());
        }
    }
    if error > ORTHONORMAL_TOLERANCE {
        let det = det(r, n);
        if det < 0.0 && (det + 1.0).abs() < 1e-6 {
            return Err(PoseError::Determinant { det });
        }
        return Err(PoseError::NotOrthonormal {
            error,
            tolerance: ORTHONORMAL_TOLERANCE,
        });
    }
    let det = det(r, n);
    if (det - 1.0).abs() > 1e-6 {
        return Err(PoseError::Determinant { det });
    }
    Ok(())
}

fn det(r: &[f64], n: usize) -> f64 {
    if n == 2 {
        r[0] * r[3] - r[1] * r[2]
    } else {
        r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6])
            + r[2] * (r[3] * r[7] - r[4] * r[6])
    }
}

/// `v` brought into the range where the sum of its squares neither overflows nor underflows,
/// for a kernel that divides by its norm (a direction or a unit quaternion is the same for
/// every positive multiple): divided by its largest magnitude when that lies outside
/// [1e-18, 1e18] (whose squares, four of them summed, are normal in f32 as in f64), else
/// unchanged. `[1e308, 1e308, 0, 0]` as a quaternion is then ½√2 (1, 1, 0, 0), not 0.
///
/// ```
/// use pose_runtime::group::in_norm_range;
/// assert_eq!(in_norm_range([1e308, -1e308, 0.0]), [1.0, -1.0, 0.0]);
/// assert_eq!(in_norm_range([3.0, 4.0]), [3.0, 4.0]);
/// ```
pub fn in_norm_range<T: Real, const N: usize>(v: [T; N]) -> [T; N] {
    let m = v.iter().fold(T::lit(0.0), |a, x| a.max(x.abs()));
    let f = m.to_f64();
    if f == 0.0 || !f.is_finite() || (1e-18..=1e18).contains(&f) {
        v
    } else {
        v.map(|x| x / m)
    }
}
