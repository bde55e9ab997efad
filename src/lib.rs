//! # pose
//!
//! The mathematics of position, orientation and pose (chapter 2 of *Robotics, Vision and
//! Control*), symbolic-first. This facade re-exports the member crates:
//!
//! - [`sym`] — symbolic expressions, the e-graph simplifier, the chapter's constructors;
//! - [`runtime`] — the numeric kernels, generated from `sym`'s definitions;
//! - [`kernel!`] — the code generator, for kernels of your own:
//!
//! ```
//! pose::kernel! {
//!     /// Compose two poses (Eq. 2.24).
//!     pub fn se3_compose(a: SE3, b: SE3) -> SE3 { a * b }
//!     pub fn so3_exp(w: Vec3) -> UnitQuaternion { exp(w) }
//!     pub fn rpy_from_matrix(r: SO3) -> Vec3 { tr2rpy(r, "zyx") }
//! }
//! let q = so3_exp(&[0.0, 0.0, 0.5f64]);
//! assert!((q[0] - 0.25f64.cos()).abs() < 1e-16);
//! let rpy = rpy_from_matrix(&pose::runtime::kernels::so3_from_rpy_zyx(&[0.1, 0.2, 0.3f32]));
//! assert!((rpy[2] - 0.3).abs() < 1e-6);
//! ```

pub use pose_codegen::kernel;
pub use pose_runtime as runtime;
pub use pose_runtime::Real;
pub use pose_sym as sym;

pub mod session;

/// README.md's Rust examples, run as doctests so that they stay true.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
