//! # pose-runtime
//!
//! The numeric side of pose. Its kernels are expansions of `pose_codegen::catalog!`: every
//! closed form is defined once, symbolically, in pose-sym, and generated here — nothing in this
//! crate hand-writes a formula. The array layouts are those of
//! `pose_sym::codegen::model` (e.g. a unit quaternion is `[s, x, y, z]`, an SE(3) pose is
//! `R` row-major then `t`).
//!
//! ```
//! use pose_runtime::kernels::{quat_act, quat_exp};
//! // A quarter turn about z takes x to y.
//! let q = quat_exp(&[0.0, 0.0, core::f64::consts::FRAC_PI_2]);
//! let p = quat_act(&q, &[1.0, 0.0, 0.0]);
//! assert!((p[0]).abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15);
//! ```

#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

mod atan1p;
mod atan2;
pub mod batch;
pub mod classic;
#[cfg(feature = "std")]
pub mod format;
pub mod group;
pub mod lanes;
pub mod plucker;
mod real;
mod sincos;
mod stumpff;
pub mod types;
pub use real::Real;

/// The generated kernels, one per (group, operation) of `pose_sym::codegen::catalog`.
/// Each function's documentation carries its formula and op count.
pub mod kernels {
    pose_codegen::catalog!(crate::Real, crate::lanes::Lanes);
}
