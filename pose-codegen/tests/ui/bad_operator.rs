pose_codegen::kernel! {
    real = pose_runtime::Real;
    pub fn f(a: SO3, b: SO3) -> SO3 { a + b }
}
fn main() {}
