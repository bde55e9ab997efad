//! # pose-codegen
//!
//! The `kernel!` proc-macro: a thin shell over [`pose_sym::codegen`], which evaluates each
//! spec over pose-sym, simplifies, eliminates common subexpressions and emits one
//! straight-line function generic over the scalar (see that module for the spec language,
//! the array layouts and the op counting).
//!
//! ```
//! use pose_runtime::Real;
//! pose_codegen::kernel! {
//!     real = pose_runtime::Real;
//!     /// Compose two unit quaternions (the Hamilton product).
//!     pub fn compose(a: UnitQuaternion, b: UnitQuaternion) -> UnitQuaternion { a * b }
//! }
//! let i = [0.0, 1.0, 0.0, 0.0];
//! assert_eq!(compose(&i, &i), [-1.0, 0.0, 0.0, 0.0]);
//! ```

use proc_macro::TokenStream;

/// Expands kernel specs into functions. An optional first line `real = path::to::Real;`
/// names the scalar trait (default `::pose::Real`). A bad spec is a compile error pointing
/// at the offending token (pose-sym's `spec_errors` test checks each message and where it
/// points) — an operator kernels do not define,
///
/// ```compile_fail
/// pose_codegen::kernel! {
///     real = pose_runtime::Real;
///     pub fn f(a: SO3, b: SO3) -> SO3 { a + b }
/// }
/// ```
///
/// a kind there is not,
///
/// ```compile_fail
/// pose_codegen::kernel! {
///     real = pose_runtime::Real;
///     pub fn f(a: SO3, p: Vec5) -> Vec3 { a * p }
/// }
/// ```
///
/// or a body of another kind than the spec returns:
///
/// ```compile_fail
/// pose_codegen::kernel! {
///     real = pose_runtime::Real;
///     pub fn f(a: UnitQuaternion, b: UnitQuaternion) -> SO3 { a * b }
/// }
/// ```
#[proc_macro]
pub fn kernel(input: TokenStream) -> TokenStream {
    match pose_sym::codegen::expand(input.into()) {
        Ok(t) => t.into(),
        Err(e) => e.to_compile_error().into(),
    }
}
