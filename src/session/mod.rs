//! The `pose` interpreter: the chapter's MATLAB sessions, run as written.
//!
//! One evaluator for numbers, symbols and objects. A value is numeric or symbolic by itself:
//! numbers go through pose-runtime (the Toolbox's classic functions and the pose objects); an
//! operator or function with a symbolic operand (one made by `syms`, or computed from one)
//! computes with pose-sym, the numbers beside it lifted exactly; `subs` of numbers folds a
//! result back to a number. Every construct — loops, `if`, lambdas, indexing with `end`,
//! indexed assignment, `fprintf`, plots — is the same for both. Every statement without a `;`
//! prints its value in MATLAB's short format, `name =` first. An error names its line and column, and the session — every
//! variable — is as it was before the statement.
//!
//! ```
//! use pose::session::Session;
//! let mut s = Session::new();
//! s.run("R = rot2(0.2)\ndet(R*R)").unwrap();
//! assert_eq!(s.take_output(), "R =\n    0.9801   -0.1987\n    0.1987    0.9801\nans =\n    1\n");
//! s.run("syms theta\nR = rot2(theta);\nsimplify(R*R)").unwrap();
//! assert_eq!(s.take_output(), "ans =\n [ cos(2*theta), -sin(2*theta)]\n [ sin(2*theta),  cos(2*theta)]\n");
//! let e = s.run("R = rot2(0.3) * [1 2 3]").unwrap_err();
//! assert_eq!((e.line, e.col), (1, 15));
//! assert!(s.var("R").is_some()); // still the symbolic R
//! ```

mod args;
pub mod arrays;
mod builtins;
mod complex;
mod eval;
mod files;
mod indexing;
pub mod interrupt;
pub mod limits;
mod numeric;
mod objects;
pub mod plot;
mod printf;
mod random;
pub mod registry;
mod symbolic;
pub mod text;
pub mod value;
mod vars;

use pose_sym::assume::Assumptions;
use pose_sym::lang::ast::{Ex, ExKind, FunctionDef, Span, Stmt, StmtKind, Target};
use pose_sym::lang::parse;
use pose_sym::simplify::Report;
use pose_sym::symbolic::SymValue;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::path::PathBuf;
use std::rc::Rc;
pub use value::{Mat, Value};

/// An error at a place in the script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is wrong, for a person to act on.
    pub message: String,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.col, self.message
        )
    }
}

impl std::error::Error for Error {}

type R<T> = Result<T, Error>;

fn err<T>(s: Span, m: impl Into<String>) -> R<T> {
    Err(Error {
        line: s.line,
        col: s.col,
        message: m.into(),
    })
}

enum Flow {
    Normal,
    Break,
    Continue,
    Return,
}

/// An interpreter session: variables, the symbolic engine, the figures drawn so far and the
/// text printed since the last [`Session::take_output`].
pub struct Session {
    vars: vars::Vars,
    /// What `syms x positive`, `assume` and `--assume` said about the symbols.
    assumptions: Assumptions,
    /// The result and report of the latest `simplify`.
    last_simplified: Option<(SymValue, Report)>,
    /// The generator of `rand` and `randn` (`rng(seed)` reseeds it).
    random: random::Twister,
    /// When `tic` last started the stopwatch.
    tic: Option<std::time::Instant>,
    /// `pose simplify`'s reading: numbers are exact and unknown names are symbols.
    exact: bool,
    /// The script's local `function` blocks.
    functions: BTreeMap<String, Rc<FunctionDef>>,
    /// A `return` outside any function stopped the script.
    stopped: bool,
    /// Steps taken by the current top-level statement (see [`MAX_STEPS`]).
    steps: usize,
    /// The symbolic work one top-level statement may do ([`limits::MAX_SYMBOLIC_WORK`]
    /// unless [`Session::set_symbolic_work_limit`] lowered it).
    work_limit: u64,
    out: String,
    plots: plot::Plots,
    depth: usize,
}

impl Default for Session {
    fn default() -> Session {
        Session::new()
    }
}

/// Loops stop after this many iterations with an error (a runaway `while`).
const MAX_ITERATIONS: usize = 1_000_000;

/// The work one top-level statement may do: loop iterations and function calls, counted
/// together (nested loops and self-calling functions included).
pub const MAX_STEPS: usize = 2_000_000;

impl Session {
    /// A session whose figures are written to `./pose-plots`.
    pub fn new() -> Session {
        Session::with_plot_dir(PathBuf::from("pose-plots"))
    }

    /// A session that reads as `pose simplify` does: numbers exact (`0.3` is 3/10), every
    /// unknown name a real symbol.
    pub fn exact() -> Session {
        let mut s = Session::new();
        s.exact = true;
        s
    }

    /// A session whose figures are written as SVG files into `dir`.
    pub fn with_plot_dir(dir: PathBuf) -> Session {
        Session {
            vars: vars::Vars::new(),
            assumptions: Assumptions::new(),
            last_simplified: None,
            exact: false,
            functions: BTreeMap::new(),
            stopped: false,
            steps: 0,
            work_limit: limits::MAX_SYMBOLIC_WORK,
            out: String::new(),
            plots: plot::Plots::new(dir),
            random: random::Twister::default(),
            tic: None,
            depth: 0,
        }
    }

    /// A variable's value.
    pub fn var(&self, name: &str) -> Option<&Value> {
        self.vars.get(name)
    }

    /// The text printed since the last call.
    pub fn take_output(&mut self) -> String {
        std::mem::take(&mut self.out)
    }

    /// The SVG files written so far, in order.
    pub fn figures(&self) -> Vec<PathBuf> {
        self.plots.written()
    }

    /// Parses and runs a script, statement by statement. A parse error runs nothing; a
    /// runtime error stops the script at that statement, whose effects are undone.
    pub fn run(&mut self, src: &str) -> Result<(), Error> {
        let prog = parse_script(src)?;
        self.define(&prog);
        for st in &prog {
            self.exec(st)?;
            if self.stopped() {
                break;
            }
        }
        Ok(())
    }

    /// Makes a script's local `function` blocks callable before any statement runs (MATLAB
    /// puts them at the end of the file).
    ///
    /// ```
    /// use pose::session::Session;
    /// let mut s = Session::new();
    /// s.run("y = twice(3)\nfunction r = twice(x)\n  r = 2 * x;\nend").unwrap();
    /// assert_eq!(s.take_output(), "y =\n    6\n");
    /// ```
    pub fn define(&mut self, prog: &[Stmt]) {
        for st in prog {
            if let StmtKind::Function(f) = &st.kind {
                self.functions.insert(f.name.clone(), f.clone());
            }
        }
    }

    /// Sets the symbolic work each top-level statement may do, in units of
    /// [`pose_sym::budget`], at most [`limits::MAX_SYMBOLIC_WORK`] (a larger value is that
    /// limit): a service answering many users, or a fuzzer, may want statements to fail
    /// sooner. Past it a statement is an error naming the limit, and is undone.
    ///
    /// ```
    /// use pose::session::Session;
    /// let mut s = Session::new();
    /// s.set_symbolic_work_limit(1_000);
    /// let e = s.run("syms x; y = x; for i = 1:12, y = sin(y) + cos(y); end; char(y)").unwrap_err();
    /// assert!(e.message.contains("limit of 1000 operations"), "{e}");
    /// s.run("z = 1;").unwrap();
    /// ```
    pub fn set_symbolic_work_limit(&mut self, units: u64) {
        self.work_limit = units.clamp(1, limits::MAX_SYMBOLIC_WORK);
    }

    /// Whether a `return` at the top level ended the script.
    pub fn stopped(&self) -> bool {
        self.stopped
    }

    /// Runs one parsed statement. On error the variables are as they were before it.
    pub fn exec(&mut self, st: &Stmt) -> Result<(), Error> {
        let saved = (self.vars.clone(), self.assumptions.clone());
        self.depth = 0;
        self.steps = 0;
        // Even a failure nobody foresaw (a panic) is an error for this statement only.
        let r = match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            pose_sym::budget::within(self.work_limit, || self.stmt(st))
        })) {
            Ok(Ok(r)) => r,
            Ok(Err(e)) => err(st.span, format!("{e}; the statement is undone")),
            Err(p) => {
                let what = p
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| p.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown".into());
                err(
                    st.span,
                    format!("internal error ({what}); the session is as it was before this statement: please report it"),
                )
            }
        };
        if r.is_err() {
            (self.vars, self.assumptions) = saved;
        }
        r.map(|_| ())
    }

    /// Counts one step of work (a statement, a loop iteration, a call) against the budget
    /// of [`MAX_STEPS`] per top-level statement.
    pub(crate) fn step(&mut self, at: Span) -> R<()> {
        self.steps += 1;
        if interrupt::take() {
            return err(at, "interrupted (Ctrl-C): the statement is undone");
        }
        if self.steps > MAX_STEPS {
            return err(
                at,
                format!("the statement ran more than {MAX_STEPS} steps (loop iterations and calls): stopped"),
            );
        }
        Ok(())
    }

    /// Runs a script and returns the name and value of its last statement (what `pose eval`
    /// prints), without printing anything.
    pub fn eval_last(&mut self, src: &str) -> Result<(String, Value), Error> {
        let prog = parse_script(src)?;
        self.define(&prog);
        // The names the last statement with a value shows; their values are read at the end,
        // so that a loop after `x = 2` that changes x is seen.
        let mut last: Option<Vec<String>> = None;
        for st in &prog {
            let quiet = Stmt {
                print: false,
                ..st.clone()
            };
            self.exec(&quiet)?;
            if self.stopped() {
                break;
            }
            let names: Vec<String> = match &st.kind {
                StmtKind::Assign(t, _) => t
                    .iter()
                    .filter_map(|t| match t {
                        Target::Name(n, _) | Target::Index(n, _, _) => Some(n.clone()),
                        Target::Discard => None,
                    })
                    .collect(),
                StmtKind::Expr(e) => match &e.kind {
                    ExKind::Ident(n) if self.vars.contains_key(n) && n != "ans" => {
                        vec![n.clone()]
                    }
                    _ if self.vars.contains_key("ans") => vec!["ans".into()],
                    _ => continue,
                },
                _ => continue,
            };
            if !names.is_empty() {
                last = Some(names);
            }
        }
        self.out.clear();
        let none = || Error {
            line: 1,
            col: 1,
            message: "the script has no value".into(),
        };
        let names = last.ok_or_else(none)?;
        let mut vals: Vec<Value> = names
            .iter()
            .filter_map(|n| self.vars.get(n).cloned())
            .collect();
        match vals.len() {
            0 => Err(none()),
            1 => Ok((names[0].clone(), vals.remove(0))),
            // Several outputs: a list, named by all of them.
            _ => Ok((names.join(", "), Value::List(vals))),
        }
    }

    fn show(&mut self, name: &str, v: &Value) {
        if matches!(v, Value::Nothing) {
            return;
        }
        self.out.push_str(name);
        self.out.push_str(" =\n");
        self.out.push_str(&v.display());
        self.out.push('\n');
    }

    fn block(&mut self, body: &[Stmt]) -> R<Flow> {
        for st in body {
            match self.stmt(st)? {
                Flow::Normal => {}
                f => return Ok(f),
            }
        }
        Ok(Flow::Normal)
    }

    fn stmt(&mut self, st: &Stmt) -> R<Flow> {
        if let StmtKind::Command(name, words) = &st.kind {
            self.command(name, words, st.span)?;
            return Ok(Flow::Normal);
        }
        match &st.kind {
            StmtKind::Expr(e) => {
                let v = self.eval_n(e, 0)?;
                let v = match v {
                    Value::List(mut items) if !items.is_empty() => items.swap_remove(0),
                    Value::List(_) => Value::Nothing,
                    v => v,
                };
                if matches!(v, Value::Nothing) {
                    return Ok(Flow::Normal);
                }
                let name = match &e.kind {
                    ExKind::Ident(n) if self.vars.contains_key(n) => n.clone(),
                    _ => {
                        self.vars.insert("ans".into(), v.clone());
                        "ans".into()
                    }
                };
                if st.print {
                    self.show(&name, &v);
                }
            }
            StmtKind::Assign(targets, e) => {
                let v = self.eval_n(e, targets.len())?;
                let parts = match v {
                    Value::Nothing => return err(e.span, "this call returns no value to assign"),
                    Value::List(items) if items.len() >= targets.len() => items,
                    // [a, b, c] = v splits a symbolic vector into its entries.
                    Value::Sym(v) if targets.len() > 1 => match v.to_matrix() {
                        Some(m) if m.is_vector() && m.entries().len() >= targets.len() => m
                            .entries()
                            .iter()
                            .map(|e| Value::Sym(SymValue::Scalar(e.clone())))
                            .collect(),
                        _ => {
                            return err(
                                e.span,
                                format!(
                                    "this value cannot be split into {} outputs",
                                    targets.len()
                                ),
                            )
                        }
                    },
                    Value::List(items) if targets.len() > 1 => {
                        return err(
                            e.span,
                            format!(
                                "{} outputs requested but this gives {}",
                                targets.len(),
                                items.len()
                            ),
                        )
                    }
                    v if targets.len() == 1 => vec![v],
                    _ => {
                        return err(
                            e.span,
                            format!("this value cannot be split into {} outputs", targets.len()),
                        )
                    }
                };
                for (t, x) in targets.iter().zip(parts) {
                    if let Some(name) = self.assign(t, x)? {
                        if st.print {
                            let v = self.vars[&name].clone();
                            self.show(&name, &v);
                        }
                    }
                }
            }
            StmtKind::For(var, range, body) => {
                let r = self.eval(range)?;
                let cols: Vec<Value> = match &r {
                    Value::Num(m) => (0..m.ncols())
                        .map(|j| Value::Num(m.columns(j, 1).into_owned().into()))
                        .collect(),
                    Value::List(v) => v.clone(),
                    Value::Sym(v) if v.to_matrix().is_some() => {
                        let m = v.to_matrix().expect("a matrix");
                        (0..m.cols())
                            .map(|j| {
                                let col = m.block(0, j, m.rows(), 1).expect("in range");
                                Value::Sym(SymValue::from_matrix(col))
                            })
                            .collect()
                    }
                    other => {
                        return err(
                            range.span,
                            format!(
                                "a for loop needs a range or matrix, not a {}",
                                other.type_name()
                            ),
                        )
                    }
                };
                for c in cols {
                    self.step(st.span)?;
                    self.vars.insert(var.clone(), c);
                    match self.block(body)? {
                        Flow::Break => break,
                        Flow::Return => return Ok(Flow::Return),
                        Flow::Normal | Flow::Continue => {}
                    }
                }
            }
            StmtKind::While(cond, body) => {
                let mut n = 0;
                while self.truth(cond)? {
                    self.step(st.span)?;
                    n += 1;
                    if n > MAX_ITERATIONS {
                        return err(cond.span, "the while loop ran a million times: stopped");
                    }
                    match self.block(body)? {
                        Flow::Break => break,
                        Flow::Return => return Ok(Flow::Return),
                        Flow::Normal | Flow::Continue => {}
                    }
                }
            }
            StmtKind::If(arms, otherwise) => {
                for (c, b) in arms {
                    if self.truth(c)? {
                        return self.block(b);
                    }
                }
                return self.block(otherwise);
            }
            StmtKind::Break => return Ok(Flow::Break),
            StmtKind::Continue => return Ok(Flow::Continue),
            StmtKind::Return => {
                if self.depth == 0 {
                    self.stopped = true;
                }
                return Ok(Flow::Return);
            }
            StmtKind::Function(f) => {
                self.functions.insert(f.name.clone(), f.clone());
            }
            StmtKind::Command(..) => unreachable!("handled above"),
        }
        Ok(Flow::Normal)
    }

    fn truth(&mut self, c: &Ex) -> R<bool> {
        match self.eval(c)? {
            Value::Num(m) => {
                numeric::no_nan_truth(&m, "a condition", c.span)?;
                Ok(!m.is_empty() && m.iter().all(|x| *x != 0.0))
            }
            Value::Str(s) => Ok(!s.is_empty()),
            Value::Sym(v) => {
                let simple = self.simplify_sym(&v);
                match symbolic::constant(&simple) {
                    Some(m) => Ok(!m.is_empty() && m.iter().all(|x| *x != 0.0)),
                    None => symbolic::needs_numbers(c.span, "a condition", &simple),
                }
            }
            other => err(
                c.span,
                format!("a condition must be numeric, not a {}", other.type_name()),
            ),
        }
    }

    fn assign(&mut self, t: &Target, v: Value) -> R<Option<String>> {
        match t {
            Target::Discard => Ok(None),
            Target::Name(n, s) => {
                if matches!(v, Value::Nothing) {
                    return err(*s, "nothing to assign");
                }
                self.vars.insert(n.clone(), v);
                Ok(Some(n.clone()))
            }
            Target::Index(n, idx, s) => {
                self.assign_index(n, idx, v, *s)?;
                Ok(Some(n.clone()))
            }
        }
    }

    fn command(&mut self, name: &str, words: &[String], span: Span) -> R<()> {
        match name {
            "syms" => {
                let mut names: Vec<String> = Vec::new();
                let mut flags: Vec<&String> = Vec::new();
                for w in words {
                    match w.as_str() {
                        "real" | "positive" | "clear" => {
                            if names.is_empty() {
                                return err(
                                    span,
                                    format!("syms: '{w}' comes after the names: syms x y {w}"),
                                );
                            }
                            flags.push(w);
                        }
                        _ => names.push(self.symbol_name(w, span)?),
                    }
                }
                if names.is_empty() {
                    return err(span, "syms needs names: syms theta");
                }
                // As MATLAB's syms: a fresh variable, nothing assumed about it but the flags.
                for n in &names {
                    self.assumptions.forget(n);
                    for w in &flags {
                        self.assume_word(n, &Value::Str((*w).clone()), span)?;
                    }
                }
                for n in names {
                    let v = Value::Sym(SymValue::Scalar(pose_sym::Expr::sym(&n)));
                    self.vars.insert(n, v);
                }
                Ok(())
            }
            "help" => {
                let text = match words {
                    [] => registry::help_index(),
                    [w] => match registry::help(w) {
                        Some(t) => t,
                        None => {
                            let hint = registry::nearest(w)
                                .map(|n| format!(" (did you mean {n}?)"))
                                .unwrap_or_default();
                            return err(span, format!("help: no function '{w}'{hint}"));
                        }
                    },
                    _ => return err(span, "help takes one name: help rotx"),
                };
                self.out.push_str(&text);
                Ok(())
            }
            "about" => {
                if words.is_empty() {
                    return err(span, "about needs a variable name: about T1");
                }
                for w in words {
                    let Some(v) = self.vars.get(w) else {
                        return err(span, format!("about: unknown variable '{w}'"));
                    };
                    let line = about(w, v);
                    self.out.push_str(&line);
                    self.out.push('\n');
                }
                Ok(())
            }
            "clear" => {
                if words.is_empty() || words == ["all"] {
                    self.vars.clear();
                    self.assumptions = Assumptions::new();
                } else {
                    for w in words {
                        self.vars.remove(w);
                        self.assumptions.forget(w);
                    }
                }
                Ok(())
            }
            "figure" => {
                self.plots.new_figure();
                Ok(())
            }
            "clf" => {
                self.plots.clear();
                Ok(())
            }
            "hold" | "grid" | "axis" => self.figure_command(name, words).map_err(|m| Error {
                line: span.line,
                col: span.col,
                message: m,
            }),
            "format" | "clc" | "close" | "more" => Ok(()),
            _ => err(span, format!("unknown command '{name}'")),
        }
    }
}

/// The last value of a script as `pose simplify` gives it, simplified.
#[derive(Clone, Debug)]
pub struct Simplified {
    /// The name it was assigned to, or `ans`.
    pub name: String,
    /// The simplified value.
    pub value: SymValue,
    /// What the simplifier did.
    pub report: Report,
}

/// Runs a script as `pose simplify` reads it — numbers exact (`0.3` is 3/10), every unknown
/// name a real symbol — and returns its last value simplified under `assumptions` (a script
/// that ends in `simplify(…)` is not simplified twice: the report is that call's).
///
/// ```
/// use pose::session::simplify_script;
/// let out = simplify_script("R = rot2(theta); R*R'", Default::default()).unwrap();
/// assert_eq!(out.value.one_line(), "[1, 0; 0, 1]");
/// ```
pub fn simplify_script(src: &str, assumptions: Assumptions) -> Result<Simplified, Error> {
    let mut s = Session::new();
    s.exact = true;
    s.assumptions = assumptions;
    let (name, v) = s.eval_last(src)?;
    let value = match v {
        Value::Sym(x) => x,
        other => symbolic::lift(&other, Span { line: 1, col: 1 })?,
    };
    if value
        .to_matrix()
        .is_some_and(|m| m.entries().len() > symbolic::MAX_SIMPLIFIED)
    {
        return err(
            Span { line: 1, col: 1 },
            format!(
                "the value has more than {} entries: simplify takes at most that many",
                symbolic::MAX_SIMPLIFIED
            ),
        );
    }
    let (value, report) = match s.last_simplified.take() {
        Some((x, r)) if x == value => (x, r),
        _ => {
            let x = s.simplify_sym(&value);
            let r = s.last_simplified.take().map(|p| p.1).unwrap_or_default();
            (x, r)
        }
    };
    Ok(Simplified {
        name,
        value,
        report,
    })
}

/// Parses a script, errors as the session's.
pub fn parse_script(src: &str) -> Result<Vec<Stmt>, Error> {
    parse(src).map_err(|e| Error {
        line: e.line,
        col: e.col,
        message: e.message,
    })
}

/// Whether a parse error only means the input stops early (an open `for`, `[` or `(`, a
/// trailing `...`), so a REPL should read another line.
///
/// ```
/// use pose::session::{is_incomplete, parse_script};
/// for src in ["for i = 1:3", "x = [1 2", "f(1, ...", "if x\n y = 1;\n"] {
///     assert!(is_incomplete(src, &parse_script(src).unwrap_err()), "{src}");
/// }
/// for src in ["x = [1 2)", "x = 1 +", "end"] {
///     assert!(!is_incomplete(src, &parse_script(src).unwrap_err()), "{src}");
/// }
/// ```
pub fn is_incomplete(src: &str, e: &Error) -> bool {
    let body = src.trim_end();
    let lines = body.lines().count().max(1);
    let last = body.lines().last().map_or(0, |l| l.chars().count());
    let at_end = e.line > lines || (e.line == lines && e.col > last);
    body.ends_with("...") || (at_end && e.message.contains("to close"))
}

/// `about x`: the name, the Rust type behind it and its size.
fn about(name: &str, v: &Value) -> String {
    match v {
        Value::Num(m) => format!(
            "{name} [nalgebra::DMatrix<f64>] : {}x{} ({} bytes)",
            m.nrows(),
            m.ncols(),
            m.len() * 8
        ),
        Value::Pose(p) => {
            let (t, size) = p.kind().rust_type();
            format!("{name} [{t}] : 1x1 ({size} bytes)")
        }
        Value::Array(a) => format!(
            "{name} [Vec<[f64; {}]>] : 1x{} ({} bytes)",
            a.width(),
            a.len(),
            a.len() * a.width() * 8
        ),
        Value::Quat(_) => format!(
            "{name} [{}] : 1x1 ({} bytes)",
            std::any::type_name::<pose_runtime::types::UnitQuaternion<f64>>(),
            std::mem::size_of::<pose_runtime::types::UnitQuaternion<f64>>()
        ),
        Value::Twist2(_) => format!(
            "{name} [{}] : 1x1 ({} bytes)",
            std::any::type_name::<pose_runtime::classic::Twist2>(),
            std::mem::size_of::<pose_runtime::classic::Twist2>()
        ),
        Value::Twist3(_) => format!(
            "{name} [{}] : 1x1 ({} bytes)",
            std::any::type_name::<pose_runtime::classic::Twist3>(),
            std::mem::size_of::<pose_runtime::classic::Twist3>()
        ),
        other => format!("{name} [{}] : 1x1", other.type_name()),
    }
}

/// Every name an expression mentions.
pub(crate) fn idents(e: &Ex, out: &mut BTreeSet<String>) {
    match &e.kind {
        ExKind::Ident(n) => {
            out.insert(n.clone());
        }
        ExKind::Num(_) | ExKind::Str(_) | ExKind::Colon | ExKind::End => {}
        ExKind::Unary(_, x) | ExKind::Transpose(x) | ExKind::Field(x, _) => idents(x, out),
        ExKind::Binary(_, a, b) => {
            idents(a, out);
            idents(b, out);
        }
        ExKind::Call(f, a) => {
            idents(f, out);
            a.iter().for_each(|x| idents(x, out));
        }
        ExKind::Matrix(rows) => rows.iter().flatten().for_each(|x| idents(x, out)),
        ExKind::Range(a, s, b) => {
            idents(a, out);
            if let Some(s) = s {
                idents(s, out);
            }
            idents(b, out);
        }
        ExKind::Lambda(params, body) => {
            let mut inner = BTreeSet::new();
            idents(body, &mut inner);
            out.extend(inner.into_iter().filter(|n| !params.contains(n)));
        }
    }
}
