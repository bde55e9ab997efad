//! The kernel set pose-runtime is built from: one spec per (group, operation).
//!
//! `pose_codegen::catalog!()` expands every entry; `pose kernels --json` lists them with their
//! op counts. The specs are the single source of these closed forms.

/// One kernel of the runtime.
#[derive(Clone, Copy, Debug)]
pub struct Entry {
    /// The runtime type it belongs to (`SO2`, `SE3`, `UnitQuaternion`, `VQPose`, …).
    pub group: &'static str,
    /// The operation: `compose`, `inverse`, `act`, `exp`, `log`, `to_matrix`, `from_matrix`,
    /// `normalize`, a conversion `to_X` / `from_X`, or a line's `closest`, `point_distance`,
    /// `distance`.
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
}
