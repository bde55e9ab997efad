//! The session's documented limits: past each one a statement is an error that names it,
//! never an abort or a hang.
//!
//! | what | limit |
//! |---|---|
//! | elements of one matrix, however it is made | [`MAX_ELEMENTS`] (10 million, 80 MB of doubles) |
//! | doubles of one pose array (9 an SO3, 12 an SE3) | [`MAX_ELEMENTS`] ([`check_array`]) |
//! | frames one plot draws (a pose array's `.plot`) | [`super::plot::MAX_FRAMES`] |
//! | nesting of brackets, calls, prefix operators and blocks | `pose_sym::lang::parser::MAX_NESTING` |
//! | operands of one operator chain | `pose_sym::lang::parser::MAX_CHAIN` |
//! | loop iterations and calls of one top-level statement | [`super::MAX_STEPS`] |
//! | calls nested in calls | 64 |
//! | a printf width or precision | 1000 |
//! | a script read from a file or standard input | [`MAX_SCRIPT`] bytes |
//! | a symbolic value printed, in nodes written out | [`MAX_PRINT`] |
//! | a numeric matrix printed, in elements | [`MAX_PRINT_ELEMENTS`] |
//! | the arithmetic of one product, inverse, solve, det, expm, eig … | [`MAX_WORK`] |
//! | the symbolic work of one top-level statement (expressions built, nodes substituted or printed) | [`MAX_SYMBOLIC_WORK`] |
//! | the nesting of a symbolic expression | `pose_sym::budget::MAX_DEPTH` (10,000) |
//! | the nesting of an expression `taylor` expands | `pose_sym::series::MAX_SERIES_DEPTH` (500) |
//! | the nesting of brackets in a kernel spec (`pose codegen`, `kernel!`) | `pose_sym::codegen::MAX_SPEC_NESTING` (128) |

use super::{err, R};
use pose_sym::lang::ast::Span;

/// The most symbolic work one top-level statement may do, in units of
/// [`pose_sym::budget`]: an expression node built (a unit a term or factor), a node
/// substituted, compared or written out. The heaviest statements of the chapter, its
/// exercises and the test suite use under 100,000 (a 42-rotation chain's det 35,000); past
/// this limit, a hundred times that, the statement is an error naming it, within a second
/// or so on this machine.
pub const MAX_SYMBOLIC_WORK: u64 = 10_000_000;

/// The most elements one matrix may have.
pub const MAX_ELEMENTS: usize = 10_000_000;

/// The most arithmetic one operation may do: a product's m·k·n, a solve's or inverse's n³.
pub const MAX_WORK: f64 = 3e8;

/// Fails unless an operation of `work` multiply-adds is within [`MAX_WORK`].
pub fn check_work(work: f64, what: &str, at: Span) -> R<()> {
    if work <= MAX_WORK {
        Ok(())
    } else {
        err(
            at,
            format!("{what} would take {work:.1e} operations, more than the session's limit of {MAX_WORK:.0e}"),
        )
    }
}

/// The largest symbolic value printed, in nodes when written out (sharing undone): past it
/// the value is kept but shown as a note saying to simplify it or substitute values.
pub const MAX_PRINT: usize = 200_000;

/// The note shown for a symbolic value too large to print, if `v` is one.
pub fn too_large(v: &pose_sym::symbolic::SymValue) -> Option<String> {
    let n = v.written_size(MAX_PRINT + 1);
    (n > MAX_PRINT).then(|| {
        format!(
            "a symbolic value of more than {MAX_PRINT} nodes written out: too large to print (simplify it, or subs values and double)"
        )
    })
}

/// The largest numeric matrix printed, in elements: past it the value is kept but shown as a
/// note (formatting ten million numbers takes seconds and a gigabyte).
pub const MAX_PRINT_ELEMENTS: usize = 1_000_000;

/// The note shown for a numeric matrix too large to print, if it is one.
pub fn too_many_to_print(rows: usize, cols: usize) -> Option<String> {
    (rows.saturating_mul(cols) > MAX_PRINT_ELEMENTS).then(|| {
        format!(
            "a {rows}x{cols} matrix: more than {MAX_PRINT_ELEMENTS} elements, too large to print (index part of it, or end the statement with ;)"
        )
    })
}

/// The longest script `pose run` and `pose eval` read, in bytes (64 MiB).
pub const MAX_SCRIPT: u64 = 64 << 20;

/// Fails unless a `rows × cols` matrix is within [`MAX_ELEMENTS`].
pub fn check(rows: usize, cols: usize, at: Span) -> R<()> {
    match rows.checked_mul(cols) {
        Some(n) if n <= MAX_ELEMENTS => Ok(()),
        _ => err(
            at,
            format!(
                "a {rows}x{cols} matrix has too many elements (the session's limit is {MAX_ELEMENTS})"
            ),
        ),
    }
}

/// Fails unless `n` values of `class`, `width` doubles each (a pose array), are within
/// [`MAX_ELEMENTS`] doubles.
pub fn check_array(n: usize, width: usize, class: &str, at: Span) -> R<()> {
    match n.checked_mul(width) {
        Some(e) if e <= MAX_ELEMENTS => Ok(()),
        _ => err(
            at,
            format!(
                "{n} {class} values take {width} doubles each: more than the session's limit of {MAX_ELEMENTS} elements"
            ),
        ),
    }
}
