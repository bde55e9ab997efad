//! The work budget of symbolic operations: every expression built (each interned node, a
//! unit per term or factor), every node a printer writes out, a substitution visits or a
//! comparison walks draws from the budget of the thread's current task, and no expression
//! may nest past [`MAX_DEPTH`]. Past it the task unwinds with [`Exhausted`] — so no
//! symbolic operation, however it nests (`subs` of `subs`, `sin(s) + cos(s)` forty deep, the
//! printing of a tree of 2^40 nodes), runs without bound. Outside [`within`] the budget is
//! unlimited (the kernel generator, the library's own use).
//!
//! ```
//! use pose_sym::budget::{within, Exhausted};
//! use pose_sym::Expr;
//! let x = Expr::sym("x");
//! // Forty nested sin(s) + cos(s): a small DAG, but 2^40 nodes written out.
//! let mut s = x.clone();
//! for _ in 0..40 {
//!     s = s.sin() + s.cos();
//! }
//! let r = within(100_000, || s.to_string());
//! assert_eq!(r.unwrap_err(), Exhausted::Work { limit: 100_000 });
//! assert_eq!(within(100_000, || x.sin().to_string()).unwrap(), "sin(x)");
//! ```

use std::cell::Cell;

/// The payload a task unwinds with when its budget is spent or an expression would nest
/// past [`MAX_DEPTH`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exhausted {
    /// The budget that was spent, in units of work.
    Work {
        /// The budget.
        limit: u64,
    },
    /// An expression would have nested deeper than this (every walk over it recurses).
    Depth {
        /// [`MAX_DEPTH`].
        limit: u32,
    },
}

/// The deepest expression a task with a budget may build: each operation on an expression
/// walks it recursively, so nesting is bounded where the stack is (`subs(s, x, sin(s))`
/// repeated doubles the depth each time).
pub const MAX_DEPTH: u32 = 10_000;

impl std::fmt::Display for Exhausted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Exhausted::Work { limit } => write!(
                f,
                "the symbolic work passed its limit of {limit} operations (simplify or substitute numbers sooner)"
            ),
            Exhausted::Depth { limit } => write!(
                f,
                "an expression would nest more than {limit} deep (simplify or substitute numbers sooner)"
            ),
        }
    }
}

/// Unwinds with [`Exhausted::Depth`] inside a task with a budget; outside one (the kernel
/// generator, the library's own use) nesting is the caller's business and this returns.
pub fn too_deep() {
    if active() {
        std::panic::resume_unwind(Box::new(Exhausted::Depth { limit: MAX_DEPTH }));
    }
}

thread_local! {
    /// The units the current task has left (near `u64::MAX` outside one: never spent), and
    /// its budget (0 outside one). Two cells, so that a charge is one load, compare and
    /// store.
    static LEFT: Cell<u64> = const { Cell::new(u64::MAX) };
    static LIMIT: Cell<u64> = const { Cell::new(0) };
}

fn active() -> bool {
    LIMIT.with(Cell::get) != 0
}

/// Draws `n` units; unwinds with [`Exhausted`] when the current task's budget is spent.
#[inline]
pub fn charge(n: u64) {
    LEFT.with(|l| {
        let left = l.get();
        if left < n {
            exhausted();
        }
        l.set(left - n);
    })
}

#[cold]
fn exhausted() -> ! {
    let limit = LIMIT.with(Cell::get);
    LEFT.with(|l| l.set(0));
    // resume_unwind, not panic: no panic hook runs, nothing is printed.
    std::panic::resume_unwind(Box::new(Exhausted::Work { limit }))
}

/// The units the current task has used so far (0 outside one).
pub fn used() -> u64 {
    let limit = LIMIT.with(Cell::get);
    if limit == 0 {
        0
    } else {
        limit.saturating_sub(LEFT.with(Cell::get))
    }
}

/// Runs `f` with a budget of `limit` units: its value, or [`Exhausted`] if it spent them. A
/// panic of any other kind goes on unwinding. Nested calls share the outer budget (at most
/// their own).
pub fn within<R>(limit: u64, f: impl FnOnce() -> R) -> Result<R, Exhausted> {
    let (outer_left, outer_limit) = (LEFT.with(Cell::get), LIMIT.with(Cell::get));
    let own = if outer_limit != 0 && outer_left < limit {
        outer_left
    } else {
        limit
    };
    LEFT.with(|l| l.set(own));
    LIMIT.with(|l| l.set(limit.max(1)));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    let spent = own - LEFT.with(Cell::get).min(own);
    LEFT.with(|l| l.set(outer_left.saturating_sub(spent)));
    LIMIT.with(|l| l.set(outer_limit));
    match r {
        Ok(v) => Ok(v),
        Err(p) => match p.downcast::<Exhausted>() {
            Ok(e) => Err(*e),
            Err(p) => std::panic::resume_unwind(p),
        },
    }
}
