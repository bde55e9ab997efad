//! # pose-sym
//!
//! Symbolic expressions and matrices for the mathematics of pose (chapter 2 of *Robotics,
//! Vision and Control*), with an e-graph simplifier that derives the chapter's identities:
//! rot2(θ)² = rot2(2θ), det R = 1, RᵀR = I, gimbal lock, and the RPY/Euler extraction formulas.
//!
//! ```
//! use pose_sym::{construct::rot2, simplify::Simplifier, Expr};
//! let r = rot2(&Expr::sym("theta"));
//! let out = Simplifier::new().simplify_matrix(&(&r * &r));
//! assert_eq!(out.matrix.entry(0, 0).to_string(), "cos(2*theta)");
//! assert_eq!(out.matrix.entry(0, 1).to_string(), "-sin(2*theta)");
//! ```

#![warn(missing_docs)]

pub mod assume;
pub mod budget;
pub mod calculus;
#[cfg(feature = "codegen")]
pub mod codegen;
pub mod construct;
pub mod derive;
pub mod eval;
pub mod expr;
mod fxhash;
pub mod lang;
pub mod lie;
pub mod matrix;
pub mod ops;
pub mod poly;
pub mod print;
pub mod quat;
pub mod rational;
pub mod series;
pub mod simplify;
pub mod symbolic;
pub mod word;

pub use expr::{Expr, Func, Node, Symbol};
pub use matrix::Matrix;
pub use rational::Rat;
