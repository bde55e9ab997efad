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
/// at the offending token.
#[proc_macro]
pub fn kernel(input: TokenStream) -> TokenStream {
    match pose_sym::codegen::expand(input.into()) {
        Ok(t) => t.into(),
        Err(e) => e.to_compile_error().into(),
    }
}

/// Expands every kernel of pose-runtime's kernel set (`pose_sym::codegen::catalog`); takes
/// the scalar trait path and optionally a lane trait path, e.g.
/// `catalog!(crate::Real, crate::Lanes)` (the straight-line kernels also as `NAME_lanes`).
#[proc_macro]
pub fn catalog(input: TokenStream) -> TokenStream {
    let parser = syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated;
    let paths = match syn::parse::Parser::parse(parser, input) {
        Ok(p) => p.into_iter().collect::<Vec<_>>(),
        Err(e) => return e.to_compile_error().into(),
    };
    let Some(real) = paths.first() else {
        return syn::Error::new(
            proc_macro2::Span::call_site(),
            "catalog!(path::to::Real) needs the scalar trait",
        )
        .to_compile_error()
        .into();
    };
    match pose_sym::codegen::expand_catalog(real, paths.get(1)) {
        Ok(t) => t.into(),
        Err(e) => e.to_compile_error().into(),
    }
}
