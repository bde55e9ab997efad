//! The chapter's MATLAB-like language: lexer, syntax tree and parser.
//!
//! One parser for everything the `pose` command reads (its session, `pose run`, `pose eval`,
//! `pose simplify`). The grammar is MATLAB's: `;` suppresses display, `'` transposes after a value
//! and quotes a string elsewhere, whitespace separates matrix elements (`[a -b]` has two),
//! `-2^2` is `-(2^2)`, `end` and `:` work inside indexes.

pub mod ast;
pub mod lexer;
pub mod parser;

pub use parser::parse;
use std::fmt;

/// A syntax error, with the line and column where it was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is wrong.
    pub message: String,
}

impl ParseError {
    /// An error at (line, col).
    pub fn new(line: usize, col: usize, message: &str) -> ParseError {
        ParseError {
            line,
            col,
            message: message.to_string(),
        }
    }
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.col, self.message
        )
    }
}

impl std::error::Error for ParseError {}
