//! [`Jacobians`] for every group: each method one generated kernel, its row-major arrays
//! read into nalgebra matrices.

use super::{UnitDualQuaternion, UnitQuaternion, VQPose, SE2, SE3, SO2, SO3};
use crate::group::Jacobians;
use crate::kernels as k;
use crate::Real;
use nalgebra as na;

/// A row-major array as an R × C nalgebra matrix.
fn m<T: Real + na::Scalar, R: na::DimName, C: na::DimName>(a: &[T]) -> na::OMatrix<T, R, C>
where
    na::DefaultAllocator: na::allocator::Allocator<R, C>,
{
    na::OMatrix::<T, R, C>::from_row_slice_generic(R::name(), C::name(), a)
}

/// A matrix as a row-major array.
fn rows<T: Real + na::Scalar, R: na::DimName, C: na::DimName, const N: usize>(
    a: &na::OMatrix<T, R, C>,
) -> [T; N]
where
    na::DefaultAllocator: na::allocator::Allocator<R, C>,
{
    let c = a.ncols();
    core::array::from_fn(|i| a[(i / c, i % c)])
}

macro_rules! jacobians {
    ($ty:ident, $wrap:expr, $tan:ty, $d:ty, $p:ty, $alg:ty,
     $adjoint:ident, $ad:ident, $hat:ident, $vee:ident, $compose:ident, $between:ident,
     $inverse:ident, $act:ident, $exp:ident, $log:ident, $jr:ident, $jri:ident, $jl:ident,
     $jli:ident) => {
        impl<T: Real + na::Scalar> Jacobians for $ty<T> {
            type Jacobian = na::OMatrix<T, $d, $d>;
            type ActJacobian = na::OMatrix<T, $p, $d>;
            type PointJacobian = na::OMatrix<T, $p, $p>;
            type Algebra = na::OMatrix<T, $alg, $alg>;
            fn adjoint(&self) -> Self::Jacobian {
                m(&k::$adjoint(self.as_array()))
            }
            fn ad(v: &$tan) -> Self::Jacobian {
                m(&k::$ad(v))
            }
            fn hat(v: &$tan) -> Self::Algebra {
                m(&k::$hat(v))
            }
            fn vee(a: &Self::Algebra) -> $tan {
                k::$vee(&rows(a))
            }
            fn compose_with_jacobians(&self, o: &Self) -> (Self, Self::Jacobian, Self::Jacobian) {
                let (c, a, b) = k::$compose(self.as_array(), o.as_array());
                (($wrap)(c), m(&a), m(&b))
            }
            fn between_with_jacobians(&self, o: &Self) -> (Self, Self::Jacobian, Self::Jacobian) {
                let (c, a, b) = k::$between(self.as_array(), o.as_array());
                (($wrap)(c), m(&a), m(&b))
            }
            fn inverse_with_jacobian(&self) -> (Self, Self::Jacobian) {
                let (c, a) = k::$inverse(self.as_array());
                (($wrap)(c), m(&a))
            }
            fn act_with_jacobians(
                &self,
                p: &Self::Point,
            ) -> (Self::Point, Self::ActJacobian, Self::PointJacobian) {
                let (v, a, b) = k::$act(self.as_array(), p);
                (v, m(&a), m(&b))
            }
            fn exp_with_jacobian(v: &$tan) -> (Self, Self::Jacobian) {
                let (c, j) = k::$exp(v);
                (($wrap)(c), m(&j))
            }
            fn log_with_jacobian(&self) -> ($tan, Self::Jacobian) {
                let (v, j) = k::$log(self.as_array());
                (v, m(&j))
            }
            fn right_jacobian(v: &$tan) -> Self::Jacobian {
                m(&k::$jr(v))
            }
            fn right_jacobian_inverse(v: &$tan) -> Self::Jacobian {
                m(&k::$jri(v))
            }
            fn left_jacobian(v: &$tan) -> Self::Jacobian {
                m(&k::$jl(v))
            }
            fn left_jacobian_inverse(v: &$tan) -> Self::Jacobian {
                m(&k::$jli(v))
            }
        }
    };
}

jacobians!(
    SE2,
    SE2::from_array_unchecked,
    [T; 3],
    na::U3,
    na::U2,
    na::U3,
    se2_adjoint,
    se2_ad,
    se2_hat,
    se2_vee,
    se2_compose_with_jacobians,
    se2_between_with_jacobians,
    se2_inverse_with_jacobian,
    se2_act_with_jacobians,
    se2_exp_with_jacobian,
    se2_log_with_jacobian,
    se2_right_jacobian,
    se2_right_jacobian_inverse,
    se2_left_jacobian,
    se2_left_jacobian_inverse
);
jacobians!(
    SO3,
    SO3::from_matrix_unchecked,
    [T; 3],
    na::U3,
    na::U3,
    na::U3,
    so3_adjoint,
    so3_ad,
    so3_hat,
    so3_vee,
    so3_compose_with_jacobians,
    so3_between_with_jacobians,
    so3_inverse_with_jacobian,
    so3_act_with_jacobians,
    so3_exp_with_jacobian,
    so3_log_with_jacobian,
    so3_right_jacobian,
    so3_right_jacobian_inverse,
    so3_left_jacobian,
    so3_left_jacobian_inverse
);
jacobians!(
    UnitQuaternion,
    UnitQuaternion::new_unchecked,
    [T; 3],
    na::U3,
    na::U3,
    na::U3,
    quat_adjoint,
    so3_ad,
    so3_hat,
    so3_vee,
    quat_compose_with_jacobians,
    quat_between_with_jacobians,
    quat_inverse_with_jacobian,
    quat_act_with_jacobians,
    quat_exp_with_jacobian,
    quat_log_with_jacobian,
    so3_right_jacobian,
    so3_right_jacobian_inverse,
    so3_left_jacobian,
    so3_left_jacobian_inverse
);
jacobians!(
    SE3,
    SE3::from_array_unchecked,
    [T; 6],
    na::U6,
    na::U3,
    na::U4,
    se3_adjoint,
    se3_ad,
    se3_hat,
    se3_vee,
    se3_compose_with_jacobians,
    se3_between_with_jacobians,
    se3_inverse_with_jacobian,
    se3_act_with_jacobians,
    se3_exp_with_jacobian,
    se3_log_with_jacobian,
    se3_right_jacobian,
    se3_right_jacobian_inverse,
    se3_left_jacobian,
    se3_left_jacobian_inverse
);
jacobians!(
    VQPose,
    VQPose::from_array_unchecked,
    [T; 6],
    na::U6,
    na::U3,
    na::U4,
    vq_adjoint,
    se3_ad,
    se3_hat,
    se3_vee,
    vq_compose_with_jacobians,
    vq_between_with_jacobians,
    vq_inverse_with_jacobian,
    vq_act_with_jacobians,
    vq_exp_with_jacobian,
    vq_log_with_jacobian,
    se3_right_jacobian,
    se3_right_jacobian_inverse,
    se3_left_jacobian,
    se3_left_jacobian_inverse
);
jacobians!(
    UnitDualQuaternion,
    UnitDualQuaternion::from_array_unchecked,
    [T; 6],
    na::U6,
    na::U3,
    na::U4,
    udq_adjoint,
    se3_ad,
    se3_hat,
    se3_vee,
    udq_compose_with_jacobians,
    udq_between_with_jacobians,
    udq_inverse_with_jacobian,
    udq_act_with_jacobians,
    udq_exp_with_jacobian,
    udq_log_with_jacobian,
    se3_right_jacobian,
    se3_right_jacobian_inverse,
    se3_left_jacobian,
    se3_left_jacobian_inverse
);

/// SO(2): a one-dimensional tangent (the angle), so its Jacobians are 1×1.
impl<T: Real + na::Scalar> Jacobians for SO2<T> {
    type Jacobian = na::Matrix1<T>;
    type ActJacobian = na::Matrix2x1<T>;
    type PointJacobian = na::Matrix2<T>;
    type Algebra = na::Matrix2<T>;
    fn adjoint(&self) -> na::Matrix1<T> {
        na::Matrix1::new(k::so2_adjoint(self.as_array()))
    }
    fn ad(v: &T) -> na::Matrix1<T> {
        na::Matrix1::new(k::so2_ad(*v))
    }
    fn hat(v: &T) -> na::Matrix2<T> {
        m(&k::so2_hat(*v))
    }
    fn vee(a: &na::Matrix2<T>) -> T {
        k::so2_vee(&rows(a))
    }
    fn compose_with_jacobians(&self, o: &Self) -> (Self, na::Matrix1<T>, na::Matrix1<T>) {
        let (c, a, b) = k::so2_compose_with_jacobians(self.as_array(), o.as_array());
        (
            SO2::from_array_unchecked(c),
            na::Matrix1::new(a),
            na::Matrix1::new(b),
        )
    }
    fn between_with_jacobians(&self, o: &Self) -> (Self, na::Matrix1<T>, na::Matrix1<T>) {
        let (c, a, b) = k::so2_between_with_jacobians(self.as_array(), o.as_array());
        (
            SO2::from_array_unchecked(c),
            na::Matrix1::new(a),
            na::Matrix1::new(b),
        )
    }
    fn inverse_with_jacobian(&self) -> (Self, na::Matrix1<T>) {
        let (c, a) = k::so2_inverse_with_jacobian(self.as_array());
        (SO2::from_array_unchecked(c), na::Matrix1::new(a))
    }
    fn act_with_jacobians(&self, p: &[T; 2]) -> ([T; 2], na::Matrix2x1<T>, na::Matrix2<T>) {
        let (v, a, b) = k::so2_act_with_jacobians(self.as_array(), p);
        (v, m(&a), m(&b))
    }
    fn exp_with_jacobian(v: &T) -> (Self, na::Matrix1<T>) {
        let (c, j) = k::so2_exp_with_jacobian(*v);
        (SO2::from_array_unchecked(c), na::Matrix1::new(j))
    }
    fn log_with_jacobian(&self) -> (T, na::Matrix1<T>) {
        let (v, j) = k::so2_log_with_jacobian(self.as_array());
        (v, na::Matrix1::new(j))
    }
    fn right_jacobian(v: &T) -> na::Matrix1<T> {
        na::Matrix1::new(k::so2_right_jacobian(*v))
    }
    fn right_jacobian_inverse(v: &T) -> na::Matrix1<T> {
        na::Matrix1::new(k::so2_right_jacobian_inverse(*v))
    }
    fn left_jacobian(v: &T) -> na::Matrix1<T> {
        na::Matrix1::new(k::so2_left_jacobian(*v))
    }
    fn left_jacobian_inverse(v: &T) -> na::Matrix1<T> {
        na::Matrix1::new(k::so2_left_jacobian_inverse(*v))
    }
}
