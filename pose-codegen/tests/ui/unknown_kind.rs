pose_codegen::kernel! {
    real = pose_runtime::Real;
    pub fn f(a: SO3, p: Vec5) -> Vec3 { a * p }
}
fn main() {}
