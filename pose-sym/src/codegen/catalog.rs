//! The kernel set pose-runtime is built from: one spec per (group, operation).
//!
//! [`super::committed`] generates every entry into pose-runtime's committed kernel files; `pose kernels --json` lists them with their
//! op counts. The specs are the single source of these closed forms.

/// One kernel of the runtime.
#[derive(Clone, Copy, Debug)]
pub struct Entry {
    /// The runtime type it belongs to (`SO2`, `SE3`, `UnitQuaternion`, `VQPose`, …).
    pub group: &'static str,
    /// The operation: `compose`, `inverse`, `act`, `exp`, `log`, `to_matrix`, `from_matrix`,
    /// `normalize`, a conversion `to_X` / `from_X`, a line's `closest`, `point_distance`,
    /// `distance`, or one with Jacobians (`compose_with_jacobians`, `between_with_jacobians`,
    /// `inverse_with_jacobian`, `act_with_jacobians`, `exp_with_jacobian`, `log_with_jacobian`,
    /// `adjoint`; on a tangent space `right_jacobian`, `right_jacobian_inverse`,
    /// `left_jacobian`, `left_jacobian_inverse`, `ad`, `hat`, `vee`; VQPose's `*_split` in SymForce's Pose3
    /// convention — see [`super::jacobian`]).
    pub op: &'static str,
    /// The spec.
    pub spec: &'static str,
}

macro_rules! entries {
    ($($group:literal $op:literal $spec:literal;)*) => {
        /// Every kernel, in a fixed order.
        pub const CATALOG: &[Entry] = &[$(Entry { group: $group, op: $op, spec: $spec }),*];
    };
}

entries! {
    "SO2" "compose" "pub fn so2_compose(a: SO2, b: SO2) -> SO2 { a * b }";
    "SO2" "inverse" "pub fn so2_inverse(a: SO2) -> SO2 { inverse(a) }";
    "SO2" "act" "pub fn so2_act(a: SO2, p: Vec2) -> Vec2 { a * p }";
    "SO2" "exp" "pub fn so2_exp(theta: Scalar) -> SO2 { exp(theta) }";
    "SO2" "log" "pub fn so2_log(a: SO2) -> Scalar { log(a) }";
    "SO2" "to_matrix" "pub fn so2_to_matrix(a: SO2) -> Mat2 { to_matrix(a) }";
    "SO2" "from_matrix" "pub fn so2_from_matrix(m: Mat2) -> SO2 { from_matrix(m) }";
    "SE2" "compose" "pub fn se2_compose(a: SE2, b: SE2) -> SE2 { a * b }";
    "SE2" "inverse" "pub fn se2_inverse(a: SE2) -> SE2 { inverse(a) }";
    "SE2" "act" "pub fn se2_act(a: SE2, p: Vec2) -> Vec2 { a * p }";
    "SE2" "exp" "pub fn se2_exp(s: Twist2) -> SE2 { exp(s) }";
    "SE2" "log" "pub fn se2_log(a: SE2) -> Twist2 { log(a) }";
    "SE2" "to_matrix" "pub fn se2_to_matrix(a: SE2) -> Mat3 { to_matrix(a) }";
    "SE2" "from_matrix" "pub fn se2_from_matrix(m: Mat3) -> SE2 { from_matrix(m) }";
    "SO3" "compose" "pub fn so3_compose(a: SO3, b: SO3) -> SO3 { a * b }";
    "SO3" "inverse" "pub fn so3_inverse(a: SO3) -> SO3 { inverse(a) }";
    "SO3" "act" "pub fn so3_act(a: SO3, p: Vec3) -> Vec3 { a * p }";
    "SO3" "exp" "pub fn so3_exp(w: Vec3) -> SO3 { exp(w) }";
    "SO3" "from_rotx" "pub fn so3_rotx(theta: Scalar) -> SO3 { rotx(theta) }";
    "SO3" "from_roty" "pub fn so3_roty(theta: Scalar) -> SO3 { roty(theta) }";
    "SO3" "from_rotz" "pub fn so3_rotz(theta: Scalar) -> SO3 { rotz(theta) }";
    "SO3" "to_angvec" "pub fn so3_to_angvec(r: SO3) -> Vec4 { tr2angvec(r) }";
    "SO3" "to_eul_flip" "pub fn so3_to_eul_flip(r: SO3) -> Vec3 { tr2eul(r, \"zyz\", \"flip\") }";
    "SO3" "from_angvec" "pub fn so3_from_angvec(theta: Scalar, v: Vec3) -> SO3 { angvec2r(theta, v) }";
    "SO3" "from_oa" "pub fn so3_from_oa(o: Vec3, a: Vec3) -> SO3 { oa2r(o, a) }";
    "SO3" "to_normalized" "pub fn so3_trnorm(r: SO3) -> SO3 { trnorm(r) }";
    "SO3" "log" "pub fn so3_log(r: SO3) -> Vec3 { log(r) }";
    "SO3" "from_rpy_zyx" "pub fn so3_from_rpy_zyx(v: Vec3) -> SO3 { rpy2r(v, \"zyx\") }";
    "SO3" "from_rpy_xyz" "pub fn so3_from_rpy_xyz(v: Vec3) -> SO3 { rpy2r(v, \"xyz\") }";
    "SO3" "from_rpy_yxz" "pub fn so3_from_rpy_yxz(v: Vec3) -> SO3 { rpy2r(v, \"yxz\") }";
    "SO3" "to_rpy_zyx" "pub fn so3_to_rpy_zyx(r: SO3) -> Vec3 { tr2rpy(r, \"zyx\") }";
    "SO3" "to_rpy_xyz" "pub fn so3_to_rpy_xyz(r: SO3) -> Vec3 { tr2rpy(r, \"xyz\") }";
    "SO3" "to_rpy_yxz" "pub fn so3_to_rpy_yxz(r: SO3) -> Vec3 { tr2rpy(r, \"yxz\") }";
    "SO3" "from_eul" "pub fn so3_from_eul(v: Vec3) -> SO3 { eul2r(v) }";
    "SO3" "to_eul" "pub fn so3_to_eul(r: SO3) -> Vec3 { tr2eul(r) }";
    "SO3" "from_seq_xyx" "pub fn so3_from_seq_xyx(v: Vec3) -> SO3 { seq2r(v, \"XYX\") }";
    "SO3" "to_seq_xyx" "pub fn so3_to_seq_xyx(r: SO3) -> Vec3 { tr2eul(r, \"XYX\") }";
    "SO3" "from_seq_xzx" "pub fn so3_from_seq_xzx(v: Vec3) -> SO3 { seq2r(v, \"XZX\") }";
    "SO3" "to_seq_xzx" "pub fn so3_to_seq_xzx(r: SO3) -> Vec3 { tr2eul(r, \"XZX\") }";
    "SO3" "from_seq_yxy" "pub fn so3_from_seq_yxy(v: Vec3) -> SO3 { seq2r(v, \"YXY\") }";
    "SO3" "to_seq_yxy" "pub fn so3_to_seq_yxy(r: SO3) -> Vec3 { tr2eul(r, \"YXY\") }";
    "SO3" "from_seq_yzy" "pub fn so3_from_seq_yzy(v: Vec3) -> SO3 { seq2r(v, \"YZY\") }";
    "SO3" "to_seq_yzy" "pub fn so3_to_seq_yzy(r: SO3) -> Vec3 { tr2eul(r, \"YZY\") }";
    "SO3" "from_seq_zxz" "pub fn so3_from_seq_zxz(v: Vec3) -> SO3 { seq2r(v, \"ZXZ\") }";
    "SO3" "to_seq_zxz" "pub fn so3_to_seq_zxz(r: SO3) -> Vec3 { tr2eul(r, \"ZXZ\") }";
    "SO3" "from_seq_zyz" "pub fn so3_from_seq_zyz(v: Vec3) -> SO3 { seq2r(v, \"ZYZ\") }";
    "SO3" "to_seq_zyz" "pub fn so3_to_seq_zyz(r: SO3) -> Vec3 { tr2eul(r, \"ZYZ\") }";
    "SO3" "from_seq_xyz" "pub fn so3_from_seq_xyz(v: Vec3) -> SO3 { seq2r(v, \"XYZ\") }";
    "SO3" "to_seq_xyz" "pub fn so3_to_seq_xyz(r: SO3) -> Vec3 { tr2eul(r, \"XYZ\") }";
    "SO3" "from_seq_xzy" "pub fn so3_from_seq_xzy(v: Vec3) -> SO3 { seq2r(v, \"XZY\") }";
    "SO3" "to_seq_xzy" "pub fn so3_to_seq_xzy(r: SO3) -> Vec3 { tr2eul(r, \"XZY\") }";
    "SO3" "from_seq_yxz" "pub fn so3_from_seq_yxz(v: Vec3) -> SO3 { seq2r(v, \"YXZ\") }";
    "SO3" "to_seq_yxz" "pub fn so3_to_seq_yxz(r: SO3) -> Vec3 { tr2eul(r, \"YXZ\") }";
    "SO3" "from_seq_yzx" "pub fn so3_from_seq_yzx(v: Vec3) -> SO3 { seq2r(v, \"YZX\") }";
    "SO3" "to_seq_yzx" "pub fn so3_to_seq_yzx(r: SO3) -> Vec3 { tr2eul(r, \"YZX\") }";
    "SO3" "from_seq_zxy" "pub fn so3_from_seq_zxy(v: Vec3) -> SO3 { seq2r(v, \"ZXY\") }";
    "SO3" "to_seq_zxy" "pub fn so3_to_seq_zxy(r: SO3) -> Vec3 { tr2eul(r, \"ZXY\") }";
    "SO3" "from_seq_zyx" "pub fn so3_from_seq_zyx(v: Vec3) -> SO3 { seq2r(v, \"ZYX\") }";
    "SO3" "to_seq_zyx" "pub fn so3_to_seq_zyx(r: SO3) -> Vec3 { tr2eul(r, \"ZYX\") }";
    "Twist2" "from_revolute" "pub fn twist2_revolute(c: Vec2) -> Twist2 { revolute(c) }";
    "Twist2" "from_prismatic" "pub fn twist2_prismatic(d: Vec2) -> Twist2 { prismatic(d) }";
    "Twist3" "from_revolute" "pub fn twist3_revolute(a: Vec3, q: Vec3, p: Scalar) -> Twist3 { revolute(a, q, p) }";
    "Twist3" "from_prismatic" "pub fn twist3_prismatic(d: Vec3) -> Twist3 { prismatic(d) }";
    "Twist3" "to_line" "pub fn twist3_line(s: Twist3) -> Vec6 { line(s) }";
    "Twist2" "to_theta" "pub fn twist2_theta(s: Twist2) -> Scalar { theta(s) }";
    "Twist2" "to_pole" "pub fn twist2_pole(s: Twist2) -> Vec2 { pole(s) }";
    "Twist3" "to_theta" "pub fn twist3_theta(s: Twist3) -> Scalar { theta(s) }";
    "Twist3" "to_pitch" "pub fn twist3_pitch(s: Twist3) -> Scalar { pitch(s) }";
    "Twist3" "to_pole" "pub fn twist3_pole(s: Twist3) -> Vec3 { pole(s) }";
    "Plucker" "from_points" "pub fn plucker_from_points(p: Vec3, q: Vec3) -> Vec6 { plucker(p, q) }";
    "Plucker" "to_point" "pub fn plucker_point(l: Vec6) -> Vec3 { line_point(l) }";
    "Plucker" "closest" "pub fn plucker_closest(l: Vec6, p: Vec3) -> Vec3 { line_closest(l, p) }";
    "Plucker" "point_distance" "pub fn plucker_point_distance(l: Vec6, p: Vec3) -> Scalar { line_point_distance(l, p) }";
    "Plucker" "distance" "pub fn plucker_distance(a: Vec6, b: Vec6) -> Scalar { line_distance(a, b) }";
    "SE3" "compose" "pub fn se3_compose(a: SE3, b: SE3) -> SE3 { a * b }";
    "SE3" "inverse" "pub fn se3_inverse(a: SE3) -> SE3 { inverse(a) }";
    "SE3" "act" "pub fn se3_act(a: SE3, p: Vec3) -> Vec3 { a * p }";
    "SE3" "exp" "pub fn se3_exp(s: Twist3) -> SE3 { exp(s) }";
    "SE3" "log" "pub fn se3_log(a: SE3) -> Twist3 { log(a) }";
    "SE3" "to_matrix" "pub fn se3_to_matrix(a: SE3) -> Mat4 { to_matrix(a) }";
    "SE3" "from_matrix" "pub fn se3_from_matrix(m: Mat4) -> SE3 { from_matrix(m) }";
    "UnitQuaternion" "compose" "pub fn quat_compose(a: UnitQuaternion, b: UnitQuaternion) -> UnitQuaternion { a * b }";
    "UnitQuaternion" "inverse" "pub fn quat_inverse(a: UnitQuaternion) -> UnitQuaternion { inverse(a) }";
    "UnitQuaternion" "act" "pub fn quat_act(a: UnitQuaternion, p: Vec3) -> Vec3 { a * p }";
    "UnitQuaternion" "exp" "pub fn quat_exp(w: Vec3) -> UnitQuaternion { exp(w) }";
    "UnitQuaternion" "log" "pub fn quat_log(a: UnitQuaternion) -> Vec3 { log(a) }";
    "UnitQuaternion" "to_matrix" "pub fn quat_to_matrix(a: UnitQuaternion) -> SO3 { to_matrix(a) }";
    "UnitQuaternion" "from_matrix" "pub fn quat_from_matrix(r: SO3) -> UnitQuaternion { from_matrix(r) }";
    "UnitQuaternion" "normalize" "pub fn quat_normalize(q: Vec4) -> UnitQuaternion { normalize(q) }";
    "VQPose" "compose" "pub fn vq_compose(a: VQPose, b: VQPose) -> VQPose { a * b }";
    "VQPose" "inverse" "pub fn vq_inverse(a: VQPose) -> VQPose { inverse(a) }";
    "VQPose" "act" "pub fn vq_act(a: VQPose, p: Vec3) -> Vec3 { a * p }";
    "VQPose" "exp" "pub fn vq_exp(s: Twist3) -> VQPose { exp(s) }";
    "VQPose" "log" "pub fn vq_log(a: VQPose) -> Twist3 { log(a) }";
    "VQPose" "to_se3" "pub fn vq_to_se3(a: VQPose) -> SE3 { convert(a) }";
    "VQPose" "from_se3" "pub fn vq_from_se3(a: SE3) -> VQPose { convert(a) }";
    "UnitDualQuaternion" "compose" "pub fn udq_compose(a: UnitDualQuaternion, b: UnitDualQuaternion) -> UnitDualQuaternion { a * b }";
    "UnitDualQuaternion" "inverse" "pub fn udq_inverse(a: UnitDualQuaternion) -> UnitDualQuaternion { inverse(a) }";
    "UnitDualQuaternion" "act" "pub fn udq_act(a: UnitDualQuaternion, p: Vec3) -> Vec3 { a * p }";
    "UnitDualQuaternion" "exp" "pub fn udq_exp(s: Twist3) -> UnitDualQuaternion { exp(s) }";
    "UnitDualQuaternion" "log" "pub fn udq_log(a: UnitDualQuaternion) -> Twist3 { log(a) }";
    "UnitDualQuaternion" "normalize" "pub fn udq_normalize(a: Vec8) -> UnitDualQuaternion { normalize(a) }";
    "UnitDualQuaternion" "to_se3" "pub fn udq_to_se3(a: UnitDualQuaternion) -> SE3 { convert(a) }";
    "UnitDualQuaternion" "from_se3" "pub fn udq_from_se3(a: SE3) -> UnitDualQuaternion { convert(a) }";
    "SO2" "compose_with_jacobians" "pub fn so2_compose_with_jacobians(a: SO2, b: SO2) -> (SO2, Scalar, Scalar) { compose_with_jacobians(a, b) }";
    "SO2" "between_with_jacobians" "pub fn so2_between_with_jacobians(a: SO2, b: SO2) -> (SO2, Scalar, Scalar) { between_with_jacobians(a, b) }";
    "SO2" "inverse_with_jacobian" "pub fn so2_inverse_with_jacobian(a: SO2) -> (SO2, Scalar) { inverse_with_jacobian(a) }";
    "SO2" "act_with_jacobians" "pub fn so2_act_with_jacobians(a: SO2, p: Vec2) -> (Vec2, Vec2, Mat2) { act_with_jacobians(a, p) }";
    "SO2" "exp_with_jacobian" "pub fn so2_exp_with_jacobian(s: Scalar) -> (SO2, Scalar) { exp_with_jacobian(s) }";
    "SO2" "log_with_jacobian" "pub fn so2_log_with_jacobian(a: SO2) -> (Scalar, Scalar) { log_with_jacobian(a) }";
    "SO2" "adjoint" "pub fn so2_adjoint(a: SO2) -> Scalar { adjoint(a) }";
    "SE2" "compose_with_jacobians" "pub fn se2_compose_with_jacobians(a: SE2, b: SE2) -> (SE2, Mat3, Mat3) { compose_with_jacobians(a, b) }";
    "SE2" "between_with_jacobians" "pub fn se2_between_with_jacobians(a: SE2, b: SE2) -> (SE2, Mat3, Mat3) { between_with_jacobians(a, b) }";
    "SE2" "inverse_with_jacobian" "pub fn se2_inverse_with_jacobian(a: SE2) -> (SE2, Mat3) { inverse_with_jacobian(a) }";
    "SE2" "act_with_jacobians" "pub fn se2_act_with_jacobians(a: SE2, p: Vec2) -> (Vec2, Mat2x3, Mat2) { act_with_jacobians(a, p) }";
    "SE2" "exp_with_jacobian" "pub fn se2_exp_with_jacobian(s: Twist2) -> (SE2, Mat3) { exp_with_jacobian(s) }";
    "SE2" "log_with_jacobian" "pub fn se2_log_with_jacobian(a: SE2) -> (Twist2, Mat3) { log_with_jacobian(a) }";
    "SE2" "adjoint" "pub fn se2_adjoint(a: SE2) -> Mat3 { adjoint(a) }";
    "SO3" "compose_with_jacobians" "pub fn so3_compose_with_jacobians(a: SO3, b: SO3) -> (SO3, Mat3, Mat3) { compose_with_jacobians(a, b) }";
    "SO3" "between_with_jacobians" "pub fn so3_between_with_jacobians(a: SO3, b: SO3) -> (SO3, Mat3, Mat3) { between_with_jacobians(a, b) }";
    "SO3" "inverse_with_jacobian" "pub fn so3_inverse_with_jacobian(a: SO3) -> (SO3, Mat3) { inverse_with_jacobian(a) }";
    "SO3" "act_with_jacobians" "pub fn so3_act_with_jacobians(a: SO3, p: Vec3) -> (Vec3, Mat3, Mat3) { act_with_jacobians(a, p) }";
    "SO3" "exp_with_jacobian" "pub fn so3_exp_with_jacobian(s: Vec3) -> (SO3, Mat3) { exp_with_jacobian(s) }";
    "SO3" "log_with_jacobian" "pub fn so3_log_with_jacobian(a: SO3) -> (Vec3, Mat3) { log_with_jacobian(a) }";
    "SO3" "adjoint" "pub fn so3_adjoint(a: SO3) -> Mat3 { adjoint(a) }";
    "SE3" "compose_with_jacobians" "pub fn se3_compose_with_jacobians(a: SE3, b: SE3) -> (SE3, Mat6, Mat6) { compose_with_jacobians(a, b) }";
    "SE3" "between_with_jacobians" "pub fn se3_between_with_jacobians(a: SE3, b: SE3) -> (SE3, Mat6, Mat6) { between_with_jacobians(a, b) }";
    "SE3" "inverse_with_jacobian" "pub fn se3_inverse_with_jacobian(a: SE3) -> (SE3, Mat6) { inverse_with_jacobian(a) }";
    "SE3" "act_with_jacobians" "pub fn se3_act_with_jacobians(a: SE3, p: Vec3) -> (Vec3, Mat3x6, Mat3) { act_with_jacobians(a, p) }";
    "SE3" "exp_with_jacobian" "pub fn se3_exp_with_jacobian(s: Twist3) -> (SE3, Mat6) { exp_with_jacobian(s) }";
    "SE3" "log_with_jacobian" "pub fn se3_log_with_jacobian(a: SE3) -> (Twist3, Mat6) { log_with_jacobian(a) }";
    "SE3" "adjoint" "pub fn se3_adjoint(a: SE3) -> Mat6 { adjoint(a) }";
    "UnitQuaternion" "compose_with_jacobians" "pub fn quat_compose_with_jacobians(a: UnitQuaternion, b: UnitQuaternion) -> (UnitQuaternion, Mat3, Mat3) { compose_with_jacobians(a, b) }";
    "UnitQuaternion" "between_with_jacobians" "pub fn quat_between_with_jacobians(a: UnitQuaternion, b: UnitQuaternion) -> (UnitQuaternion, Mat3, Mat3) { between_with_jacobians(a, b) }";
    "UnitQuaternion" "inverse_with_jacobian" "pub fn quat_inverse_with_jacobian(a: UnitQuaternion) -> (UnitQuaternion, Mat3) { inverse_with_jacobian(a) }";
    "UnitQuaternion" "act_with_jacobians" "pub fn quat_act_with_jacobians(a: UnitQuaternion, p: Vec3) -> (Vec3, Mat3, Mat3) { act_with_jacobians(a, p) }";
    "UnitQuaternion" "exp_with_jacobian" "pub fn quat_exp_with_jacobian(s: Vec3) -> (UnitQuaternion, Mat3) { exp_with_jacobian(s) }";
    "UnitQuaternion" "log_with_jacobian" "pub fn quat_log_with_jacobian(a: UnitQuaternion) -> (Vec3, Mat3) { log_with_jacobian(a) }";
    "UnitQuaternion" "adjoint" "pub fn quat_adjoint(a: UnitQuaternion) -> Mat3 { adjoint(a) }";
    "VQPose" "compose_with_jacobians" "pub fn vq_compose_with_jacobians(a: VQPose, b: VQPose) -> (VQPose, Mat6, Mat6) { compose_with_jacobians(a, b) }";
    "VQPose" "between_with_jacobians" "pub fn vq_between_with_jacobians(a: VQPose, b: VQPose) -> (VQPose, Mat6, Mat6) { between_with_jacobians(a, b) }";
    "VQPose" "inverse_with_jacobian" "pub fn vq_inverse_with_jacobian(a: VQPose) -> (VQPose, Mat6) { inverse_with_jacobian(a) }";
    "VQPose" "act_with_jacobians" "pub fn vq_act_with_jacobians(a: VQPose, p: Vec3) -> (Vec3, Mat3x6, Mat3) { act_with_jacobians(a, p) }";
    "VQPose" "exp_with_jacobian" "pub fn vq_exp_with_jacobian(s: Twist3) -> (VQPose, Mat6) { exp_with_jacobian(s) }";
    "VQPose" "log_with_jacobian" "pub fn vq_log_with_jacobian(a: VQPose) -> (Twist3, Mat6) { log_with_jacobian(a) }";
    "VQPose" "adjoint" "pub fn vq_adjoint(a: VQPose) -> Mat6 { adjoint(a) }";
    "UnitDualQuaternion" "compose_with_jacobians" "pub fn udq_compose_with_jacobians(a: UnitDualQuaternion, b: UnitDualQuaternion) -> (UnitDualQuaternion, Mat6, Mat6) { compose_with_jacobians(a, b) }";
    "UnitDualQuaternion" "between_with_jacobians" "pub fn udq_between_with_jacobians(a: UnitDualQuaternion, b: UnitDualQuaternion) -> (UnitDualQuaternion, Mat6, Mat6) { between_with_jacobians(a, b) }";
    "UnitDualQuaternion" "inverse_with_jacobian" "pub fn udq_inverse_with_jacobian(a: UnitDualQuaternion) -> (UnitDualQuaternion, Mat6) { inverse_with_jacobian(a) }";
    "UnitDualQuaternion" "act_with_jacobians" "pub fn udq_act_with_jacobians(a: UnitDualQuaternion, p: Vec3) -> (Vec3, Mat3x6, Mat3) { act_with_jacobians(a, p) }";
    "UnitDualQuaternion" "exp_with_jacobian" "pub fn udq_exp_with_jacobian(s: Twist3) -> (UnitDualQuaternion, Mat6) { exp_with_jacobian(s) }";
    "UnitDualQuaternion" "log_with_jacobian" "pub fn udq_log_with_jacobian(a: UnitDualQuaternion) -> (Twist3, Mat6) { log_with_jacobian(a) }";
    "UnitDualQuaternion" "adjoint" "pub fn udq_adjoint(a: UnitDualQuaternion) -> Mat6 { adjoint(a) }";
    "SO2" "right_jacobian" "pub fn so2_right_jacobian(s: Scalar) -> Scalar { right_jacobian(s) }";
    "SO2" "right_jacobian_inverse" "pub fn so2_right_jacobian_inverse(s: Scalar) -> Scalar { right_jacobian_inverse(s) }";
    "SO2" "left_jacobian" "pub fn so2_left_jacobian(s: Scalar) -> Scalar { left_jacobian(s) }";
    "SO2" "left_jacobian_inverse" "pub fn so2_left_jacobian_inverse(s: Scalar) -> Scalar { left_jacobian_inverse(s) }";
    "SO2" "ad" "pub fn so2_ad(s: Scalar) -> Scalar { ad(s) }";
    "SE2" "right_jacobian" "pub fn se2_right_jacobian(s: Twist2) -> Mat3 { right_jacobian(s) }";
    "SE2" "right_jacobian_inverse" "pub fn se2_right_jacobian_inverse(s: Twist2) -> Mat3 { right_jacobian_inverse(s) }";
    "SE2" "left_jacobian" "pub fn se2_left_jacobian(s: Twist2) -> Mat3 { left_jacobian(s) }";
    "SE2" "left_jacobian_inverse" "pub fn se2_left_jacobian_inverse(s: Twist2) -> Mat3 { left_jacobian_inverse(s) }";
    "SE2" "ad" "pub fn se2_ad(s: Twist2) -> Mat3 { ad(s) }";
    "SO3" "right_jacobian" "pub fn so3_right_jacobian(s: Vec3) -> Mat3 { right_jacobian(s) }";
    "SO3" "right_jacobian_inverse" "pub fn so3_right_jacobian_inverse(s: Vec3) -> Mat3 { right_jacobian_inverse(s) }";
    "SO3" "left_jacobian" "pub fn so3_left_jacobian(s: Vec3) -> Mat3 { left_jacobian(s) }";
    "SO3" "left_jacobian_inverse" "pub fn so3_left_jacobian_inverse(s: Vec3) -> Mat3 { left_jacobian_inverse(s) }";
    "SO3" "ad" "pub fn so3_ad(s: Vec3) -> Mat3 { ad(s) }";
    "SE3" "right_jacobian" "pub fn se3_right_jacobian(s: Twist3) -> Mat6 { right_jacobian(s) }";
    "SE3" "right_jacobian_inverse" "pub fn se3_right_jacobian_inverse(s: Twist3) -> Mat6 { right_jacobian_inverse(s) }";
    "SE3" "left_jacobian" "pub fn se3_left_jacobian(s: Twist3) -> Mat6 { left_jacobian(s) }";
    "SE3" "left_jacobian_inverse" "pub fn se3_left_jacobian_inverse(s: Twist3) -> Mat6 { left_jacobian_inverse(s) }";
    "SE3" "ad" "pub fn se3_ad(s: Twist3) -> Mat6 { ad(s) }";
    "VQPose" "compose_with_jacobians_split" "pub fn vq_compose_with_jacobians_split(a: VQPose, b: VQPose) -> (VQPose, Mat6, Mat6) { compose_with_jacobians(a, b, \"split\") }";
    "VQPose" "between_with_jacobians_split" "pub fn vq_between_with_jacobians_split(a: VQPose, b: VQPose) -> (VQPose, Mat6, Mat6) { between_with_jacobians(a, b, \"split\") }";
    "VQPose" "inverse_with_jacobian_split" "pub fn vq_inverse_with_jacobian_split(a: VQPose) -> (VQPose, Mat6) { inverse_with_jacobian(a, \"split\") }";
    "VQPose" "act_with_jacobians_split" "pub fn vq_act_with_jacobians_split(a: VQPose, p: Vec3) -> (Vec3, Mat3x6, Mat3) { act_with_jacobians(a, p, \"split\") }";
    "SO2" "hat" "pub fn so2_hat(s: Scalar) -> Mat2 { hat(s) }";
    "SO2" "vee" "pub fn so2_vee(m: Mat2) -> Scalar { vee(m) }";
    "SE2" "hat" "pub fn se2_hat(s: Twist2) -> Mat3 { hat(s) }";
    "SE2" "vee" "pub fn se2_vee(m: Mat3) -> Twist2 { vee(m) }";
    "SO3" "hat" "pub fn so3_hat(s: Vec3) -> Mat3 { hat(s) }";
    "SO3" "vee" "pub fn so3_vee(m: Mat3) -> Vec3 { vee(m) }";
    "SE3" "hat" "pub fn se3_hat(s: Twist3) -> Mat4 { hat(s) }";
    "SE3" "vee" "pub fn se3_vee(m: Mat4) -> Twist3 { vee(m) }";
}
