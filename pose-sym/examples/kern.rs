fn main() {
    let specs = [
        "fn q_compose(a: UnitQuaternion, b: UnitQuaternion) -> UnitQuaternion { a * b }",
        "fn q_to_matrix(a: UnitQuaternion) -> SO3 { to_matrix(a) }",
        "fn q_act(a: UnitQuaternion, p: Vec3) -> Vec3 { a * p }",
        "fn so3_exp_q(w: Vec3) -> UnitQuaternion { exp(w) }",
        "fn q_log(q: UnitQuaternion) -> Vec3 { log(q) }",
        "fn vq_compose(a: VQPose, b: VQPose) -> VQPose { a * b }",
        "fn vq_act(a: VQPose, p: Vec3) -> Vec3 { a * p }",
        "fn se3_compose(a: SE3, b: SE3) -> SE3 { a * b }",
        "fn rpy(v: Vec3) -> SO3 { rpy2r(v, \"zyx\") }",
        "fn torpy(r: SO3) -> Vec3 { tr2rpy(r, \"zyx\") }",
        "fn toeul(r: SO3) -> Vec3 { tr2eul(r) }",
        "fn so2_compose(a: SO2, b: SO2) -> SO2 { a * b }",
        "fn so2_act(a: SO2, p: Vec2) -> Vec2 { a * p }",
        "fn so2_exp(t: Scalar) -> SO2 { exp(t) }",
        "fn so2_log(a: SO2) -> Scalar { log(a) }",
        "fn se2_compose(a: SE2, b: SE2) -> SE2 { a * b }",
        "fn se2_inverse(a: SE2) -> SE2 { inverse(a) }",
        "fn se2_act(a: SE2, p: Vec2) -> Vec2 { a * p }",
        "fn se2_exp(t: Twist2) -> SE2 { exp(t) }",
        "fn so3_exp(w: Vec3) -> SO3 { exp(w) }",
        "fn se3_inverse(a: SE3) -> SE3 { inverse(a) }",
        "fn vq_inverse(a: VQPose) -> VQPose { inverse(a) }",
    ];
    for s in specs {
        let st = std::time::Instant::now();
        match pose_sym::codegen::generate_str(s) {
            Ok(k) => println!("{:14} {:3} {:?} simp={} {:?}", k.name, k.ops.total(), k.ops, k.simplified, st.elapsed()),
            Err(e) => println!("{s}: ERROR {e}"),
        }
    }
    if let Some(s) = std::env::args().nth(1) {
        let k = pose_sym::codegen::generate_str(&s).unwrap();
        println!("{}", k.source());
    }
}
