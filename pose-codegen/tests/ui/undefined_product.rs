pose_codegen::kernel! {
    real = pose_runtime::Real;
    pub fn f(a: SO2, p: Vec3) -> Vec3 { act(a, p) }
}
fn main() {}
