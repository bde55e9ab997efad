pose_codegen::kernel! {
    real = pose_runtime::Real;
    pub fn f(a: UnitQuaternion, b: UnitQuaternion) -> SO3 { a * b }
}
fn main() {}
