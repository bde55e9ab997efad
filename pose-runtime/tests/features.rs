//! The optional `approx` and `serde` traits (run by `cargo test --workspace`, whose root
//! package turns both features on).
#![cfg(all(feature = "approx", feature = "serde"))]

use pose_runtime::group::LieGroup;
use pose_runtime::plucker::Plucker;
use pose_runtime::types::{
    Quaternion, UnitDualQuaternion, UnitQuaternion, VQPose, SE2, SE3, SO2, SO3,
};

/// Through JSON and back (serde_json's float parsing may differ in the last ulp, so the
/// tests compare with approx).
fn round_trip<T>(v: &T) -> T
where
    T: serde::Serialize + serde::de::DeserializeOwned,
{
    serde_json::from_str(&serde_json::to_string(v).unwrap()).unwrap()
}

#[test]
fn every_type_serialises_as_its_array_and_comes_back() {
    let a = SE3::from_parts(SO3::rpy(0.1, 0.2, 0.3), [1.0, 2.0, 3.0]);
    approx::assert_relative_eq!(round_trip(&a), a, epsilon = 1e-15);
    approx::assert_relative_eq!(round_trip(&a.rotation()), a.rotation(), epsilon = 1e-15);
    approx::assert_relative_eq!(round_trip(&SO2::new(0.4)), SO2::new(0.4), epsilon = 1e-15);
    approx::assert_relative_eq!(
        round_trip(&SE2::new(1.0, 2.0, 0.4)),
        SE2::new(1.0, 2.0, 0.4),
        epsilon = 1e-15
    );
    let q = UnitQuaternion::from_so3(&a.rotation());
    approx::assert_relative_eq!(round_trip(&q), q, epsilon = 1e-15);
    approx::assert_relative_eq!(
        round_trip(&VQPose::from(a)),
        VQPose::from(a),
        epsilon = 1e-15
    );
    approx::assert_relative_eq!(
        round_trip(&UnitDualQuaternion::from(a)),
        UnitDualQuaternion::from(a),
        epsilon = 1e-15
    );
    let l = Plucker::from_points([1.0, 2.0, 3.0], [0.0, 1.0, 0.0]).unwrap();
    approx::assert_relative_eq!(round_trip(&l), l, epsilon = 1e-15);
    approx::assert_relative_eq!(
        round_trip(&Quaternion::new(1.0, 2.0, 3.0, 4.0)),
        Quaternion::new(1.0, 2.0, 3.0, 4.0),
        epsilon = 1e-15
    );
    assert_eq!(serde_json::to_string(&SO2::new(0.0)).unwrap(), "[1.0,0.0]");
}

#[test]
fn deserialising_checks_as_the_constructors_do() {
    let bad = |s: &str| -> String { serde_json::from_str::<SO3>(s).unwrap_err().to_string() };
    assert!(bad("[1,0,0, 0,1,0, 0,0,2]").contains("not a rotation"));
    assert!(bad("[1,0,0, 0,1,0, 0,0,-1]").contains("determinant"));
    assert!(serde_json::from_str::<UnitQuaternion>("[1, 1, 0, 0]")
        .unwrap_err()
        .to_string()
        .contains("from orthonormal"));
    assert!(serde_json::from_str::<Plucker>("[1, 0, 0, 1, 0, 0]")
        .unwrap_err()
        .to_string()
        .contains("not a line"));
    assert!(
        serde_json::from_str::<SE3>("[1,0,0, 0,1,0, 0,0,1, 1,2]").is_err(),
        "too short"
    );
}

#[test]
fn approx_compares_entry_by_entry() {
    let r = SO3::rz(0.3);
    approx::assert_relative_eq!(r.compose(&r.inverse()), SO3::identity(), epsilon = 1e-15);
    approx::assert_abs_diff_ne!(SO3::rz(0.3), SO3::rz(0.3 + 1e-9), epsilon = 1e-12);
    let a = SE3::exp(&[0.1, 0.2, 0.3, 0.3, 0.2, 0.1]);
    approx::assert_relative_eq!(SE3::exp(&a.log()), a, epsilon = 1e-14);
    approx::assert_relative_eq!(
        VQPose::from(a) * VQPose::from(a).inverse(),
        VQPose::identity(),
        epsilon = 1e-15
    );
    approx::assert_relative_eq!(
        SO3::<f32>::rx(0.5).compose(&SO3::rx(-0.5)),
        SO3::identity(),
        epsilon = 1e-6
    );
}
