pose_codegen::kernel! {
    real = pose_runtime::Real;
    pub fn f(a: SE3) -> SE3 { a * c }
}
fn main() {}
