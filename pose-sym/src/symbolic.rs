//! The symbolic side of the language's functions and operators: what `rot2`, `*`, `det` …
//! compute when an argument holds symbols. The one evaluator (the `pose` command's session)
//! calls [`call`] and [`binary`] for a value that is symbolic, and the numeric kernels for one
//! that is not.
//!
//! Numbers here are exact (`0.3` is 3/10) and every result is unsimplified: simplification is
//! the caller's choice ([`crate::simplify::Simplifier`]).
//!
//! ```
//! use pose_sym::symbolic::{binary, call, SymValue};
//! use pose_sym::lang::ast::{BinOp, Span};
//! use pose_sym::Expr;
//! let at = Span { line: 1, col: 1 };
//! let th = SymValue::Scalar(Expr::sym("theta"));
//! let r = call("rot2", &[(th, at)], at).unwrap().unwrap();
//! let rr = binary(BinOp::Mul, &r, &r, at).unwrap();
//! let SymValue::Matrix(m) = rr else { panic!() };
//! assert_eq!(m.entry(0, 0).to_string(), "cos(theta)^2 - sin(theta)^2");
//! assert!(call("fprintf", &[], at).unwrap().is_none()); // no symbolic side
//! ```

use crate::construct::{self, RpyOrder, Sequence};
use crate::expr::{Expr, Func};
use crate::lang::ast::*;
use crate::matrix::Matrix;
use crate::quat::Quaternion;
use crate::rational::Rat;
use std::collections::BTreeMap;
use std::fmt;

/// A symbolic value.
#[derive(Clone, Debug, PartialEq)]
pub enum SymValue {
    /// A scalar expression.
    Scalar(Expr),
    /// A matrix (1×1 matrices become scalars).
    Matrix(Matrix),
    /// A quaternion.
    Quat(Quaternion),
    /// A string option such as `'deg'`.
    Str(String),
}

impl SymValue {
    /// A matrix value; a 1×1 matrix becomes a scalar.
    pub fn from_matrix(m: Matrix) -> SymValue {
        if m.shape() == (1, 1) {
            SymValue::Scalar(m.entry(0, 0).clone())
        } else {
            SymValue::Matrix(m)
        }
    }

    /// The value as a matrix (a scalar is 1×1, a quaternion a 1×4 row).
    pub fn to_matrix(&self) -> Option<Matrix> {
        match self {
            SymValue::Scalar(e) => Some(Matrix::new(1, 1, vec![e.clone()])),
            SymValue::Matrix(m) => Some(m.clone()),
            SymValue::Quat(q) => Some(Matrix::new(1, 4, q.to_vec())),
            SymValue::Str(_) => None,
        }
    }

    /// What kind of value this is, for error messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            SymValue::Scalar(_) => "scalar",
            SymValue::Matrix(_) => "matrix",
            SymValue::Quat(_) => "quaternion",
            SymValue::Str(_) => "string",
        }
    }

    /// The same value with `f` applied to every entry (a string is unchanged).
    pub fn map(&self, f: impl Fn(&Expr) -> Expr) -> SymValue {
        match self {
            SymValue::Scalar(e) => SymValue::Scalar(f(e)),
            SymValue::Matrix(m) => SymValue::from_matrix(m.map(f)),
            SymValue::Quat(q) => {
                let [s, x, y, z] = [&q.s, &q.v[0], &q.v[1], &q.v[2]].map(&f);
                SymValue::Quat(Quaternion::new(s, x, y, z))
            }
            SymValue::Str(_) => self.clone(),
        }
    }

    /// The symbols its entries mention, in name order.
    pub fn free_symbols(&self) -> std::collections::BTreeSet<crate::Symbol> {
        let mut out = std::collections::BTreeSet::new();
        if let Some(m) = self.to_matrix() {
            for e in m.entries() {
                out.extend(e.free_symbols());
            }
        }
        out
    }

    /// How many nodes its entries have when written out (saturating at `cap`): printing
    /// costs this much, whatever the sharing inside.
    pub fn written_size(&self, cap: usize) -> usize {
        self.to_matrix().map_or(0, |m| {
            m.entries().iter().fold(0usize, |n, e| {
                n.saturating_add(e.tree_size_capped(cap)).min(cap)
            })
        })
    }

    /// The value on one line, as MATLAB's `char` gives it: `[cos(t), -sin(t); sin(t), cos(t)]`.
    ///
    /// ```
    /// use pose_sym::{construct::rot2, symbolic::SymValue, Expr};
    /// let v = SymValue::Matrix(rot2(&Expr::sym("t")));
    /// assert_eq!(v.one_line(), "[cos(t), -sin(t); sin(t), cos(t)]");
    /// ```
    pub fn one_line(&self) -> String {
        match self {
            SymValue::Scalar(e) => e.to_string(),
            SymValue::Quat(q) => q.to_string(),
            SymValue::Str(s) => s.clone(),
            SymValue::Matrix(m) => {
                let rows: Vec<String> = m
                    .to_rows()
                    .iter()
                    .map(|r| r.iter().map(Expr::to_string).collect::<Vec<_>>().join(", "))
                    .collect();
                format!("[{}]", rows.join("; "))
            }
        }
    }

    /// The value in LaTeX: a `pmatrix` for a matrix, `s \langle x, y, z \rangle` for a
    /// quaternion.
    ///
    /// ```
    /// use pose_sym::{construct::rot2, symbolic::SymValue, Expr};
    /// let v = SymValue::Matrix(rot2(&Expr::sym("theta")));
    /// assert!(v.latex().starts_with("\\begin{pmatrix} \\cos\\left(\\theta\\right) &"));
    /// ```
    pub fn latex(&self) -> String {
        use crate::print::latex;
        match self {
            SymValue::Scalar(e) => latex(e),
            SymValue::Quat(q) => format!(
                "{} \\langle {}, {}, {} \\rangle",
                latex(&q.s),
                latex(&q.v[0]),
                latex(&q.v[1]),
                latex(&q.v[2])
            ),
            SymValue::Str(s) => format!("\\text{{{s}}}"),
            SymValue::Matrix(m) => {
                let rows: Vec<String> = m
                    .to_rows()
                    .iter()
                    .map(|r| r.iter().map(latex).collect::<Vec<_>>().join(" & "))
                    .collect();
                format!(
                    "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
                    rows.join(" \\\\ ")
                )
            }
        }
    }
}

impl fmt::Display for SymValue {
    /// The chapter's display: a matrix in rows, a scalar indented, `s < x, y, z >`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SymValue::Scalar(e) => writeln!(f, "    {e}"),
            SymValue::Matrix(m) => write!(f, "{m}"),
            SymValue::Quat(q) => writeln!(f, "{q}"),
            SymValue::Str(s) => writeln!(f, "{s}"),
        }
    }
}

/// An error at a place in the script (an argument of the wrong shape, a singular matrix …).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SymError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SymError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.col, self.message
        )
    }
}

impl std::error::Error for SymError {}

fn err<T>(span: Span, msg: impl Into<String>) -> Result<T, SymError> {
    Err(SymError {
        line: span.line,
        col: span.col,
        message: msg.into(),
    })
}

/// `v * k` for a symbolic scalar `k`.
pub fn scale(v: &SymValue, k: &Expr, span: Span) -> Result<SymValue, SymError> {
    match v {
        SymValue::Scalar(x) => Ok(SymValue::Scalar(x * k)),
        SymValue::Matrix(m) => Ok(SymValue::Matrix(m.scale(k))),
        SymValue::Quat(q) => Ok(SymValue::Quat(q.scale(k))),
        SymValue::Str(_) => err(span, "a string cannot be used in arithmetic"),
    }
}

/// `f` applied entry by entry, a scalar operand expanded to the other's shape.
pub fn elementwise(
    a: &SymValue,
    b: &SymValue,
    span: Span,
    f: impl Fn(&Expr, &Expr) -> Expr,
) -> Result<SymValue, SymError> {
    let (Some(x), Some(y)) = (a.to_matrix(), b.to_matrix()) else {
        return err(span, "a string cannot be used in arithmetic");
    };
    let shape = if x.shape() == (1, 1) {
        y.shape()
    } else if y.shape() == (1, 1) || x.shape() == y.shape() {
        x.shape()
    } else {
        return err(
            span,
            format!(
                "shapes {}x{} and {}x{} do not match",
                x.rows(),
                x.cols(),
                y.rows(),
                y.cols()
            ),
        );
    };
    let at = |m: &Matrix, k: usize| {
        if m.shape() == (1, 1) {
            m.entry(0, 0).clone()
        } else {
            m.entries()[k].clone()
        }
    };
    let d = (0..shape.0 * shape.1)
        .map(|k| f(&at(&x, k), &at(&y, k)))
        .collect();
    Ok(SymValue::from_matrix(Matrix::new(shape.0, shape.1, d)))
}

/// The largest integer exponent of an exact power of an expression (`x^1000`).
pub const MAX_SYMBOLIC_EXPONENT: i64 = 1000;

/// The largest exponent of a symbolic matrix power.
pub const MAX_SYMBOLIC_POWER: i64 = 64;

/// A binary operator (`+ - * / \\ ^ .* ./ .^`, comparisons, `& |`) on symbolic values.
pub fn binary(op: BinOp, x: &SymValue, y: &SymValue, span: Span) -> Result<SymValue, SymError> {
    use SymValue::*;
    let mat_err = |e: crate::matrix::MatrixError| SymError {
        line: span.line,
        col: span.col,
        message: e.to_string(),
    };
    match (op, x, y) {
        (BinOp::Add, Quat(a), Quat(b)) => Ok(Quat(a.add(b))),
        (BinOp::Sub, Quat(a), Quat(b)) => Ok(Quat(a.sub(b))),
        (BinOp::Mul, Quat(a), Quat(b)) => Ok(Quat(a.mul(b))),
        (BinOp::Mul, Quat(a), Scalar(k)) | (BinOp::Mul, Scalar(k), Quat(a)) => Ok(Quat(a.scale(k))),
        (BinOp::Mul, Quat(q), Matrix(v)) if v.is_vector() && v.entries().len() == 3 => {
            let e = v.entries();
            let r = q.rotate(&[e[0].clone(), e[1].clone(), e[2].clone()]);
            Ok(Matrix(crate::Matrix::column(r.to_vec())))
        }
        (BinOp::Div, Quat(a), Quat(b)) => Ok(Quat(a.mul(&b.inverse()))),
        (BinOp::Div, Quat(a), Scalar(k)) => Ok(Quat(a.scale(&k.recip()))),
        (_, Quat(_), _) | (_, _, Quat(_)) => err(
            span,
            format!("'{op}' is not defined for these quaternion operands"),
        ),
        (BinOp::Add, ..) => elementwise(x, y, span, |a, b| a + b),
        (BinOp::Sub, ..) => elementwise(x, y, span, |a, b| a - b),
        (BinOp::ElMul, ..) => elementwise(x, y, span, |a, b| a * b),
        (BinOp::ElDiv, ..) => elementwise(x, y, span, |a, b| a / b),
        (BinOp::Mul, Matrix(a), Matrix(b)) => {
            a.try_mul(b).map(SymValue::from_matrix).map_err(mat_err)
        }
        (BinOp::Mul, ..) => elementwise(x, y, span, |a, b| a * b),
        (BinOp::Div, _, Scalar(b)) => {
            if b.is_zero() {
                return err(span, "division by zero");
            }
            elementwise(x, y, span, |a, b| a / b)
        }
        // The shapes first: inverting is the expensive part, and is wasted where they do
        // not fit.
        (BinOp::Div, Matrix(a), Matrix(b)) => {
            if a.shape().1 != b.shape().1 || b.shape().0 != b.shape().1 {
                return Err(mat_err(crate::matrix::MatrixError::Shape {
                    op: "/",
                    left: a.shape(),
                    right: b.shape(),
                }));
            }
            let inv = b.inverse().map_err(mat_err)?;
            a.try_mul(&inv).map(SymValue::from_matrix).map_err(mat_err)
        }
        (BinOp::LeftDiv, Matrix(a), Matrix(b)) => {
            if a.shape().0 != b.shape().0 || a.shape().0 != a.shape().1 {
                return Err(mat_err(crate::matrix::MatrixError::Shape {
                    op: "\\",
                    left: a.shape(),
                    right: b.shape(),
                }));
            }
            let inv = a.inverse().map_err(mat_err)?;
            inv.try_mul(b).map(SymValue::from_matrix).map_err(mat_err)
        }
        (BinOp::Pow, Matrix(m), Scalar(k)) => match k.as_num() {
            // A symbolic power multiplies out: past a few dozen factors nothing can be done
            // with the result.
            Some(r) if r.is_integer() && r.numer().abs() > MAX_SYMBOLIC_POWER as i128 => err(
                span,
                format!(
                    "a symbolic matrix to the power {} : at most {MAX_SYMBOLIC_POWER} (substitute values first)",
                    r.numer()
                ),
            ),
            Some(r) if r.is_integer() => {
                m.pow(r.numer() as i64).map(SymValue::from_matrix).map_err(mat_err)
            }
            _ => err(
                span,
                format!("a matrix power needs an integer exponent, got {k}"),
            ),
        },
        (BinOp::Pow | BinOp::ElPow, _, Scalar(k)) => {
            let Some(r) = k.as_num() else {
                return err(span, format!("the exponent {k} must be a number"));
            };
            if r.is_negative() {
                let zero = x
                    .to_matrix()
                    .is_some_and(|m| m.entries().iter().any(Expr::is_zero));
                if zero {
                    return err(span, "division by zero (0 to a negative power)");
                }
            }
            if r.is_integer() && r.numer().abs() > MAX_SYMBOLIC_EXPONENT as i128 {
                return err(
                    span,
                    format!(
                        "the exponent {r} is too large for an exact power (at most {MAX_SYMBOLIC_EXPONENT}): substitute values first"
                    ),
                );
            }
            if r.is_integer() {
                let n = r.numer() as i32;
                elementwise(x, y, span, |a, _| a.powi(n))
            } else if r == Rat::new(1, 2) {
                elementwise(x, y, span, |a, _| a.sqrt())
            } else if r == Rat::new(-1, 2) {
                elementwise(x, y, span, |a, _| a.sqrt().recip())
            } else {
                err(
                    span,
                    format!("only integer and ±1/2 powers are exact here, got {r}"),
                )
            }
        }
        (BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge, ..) => {
            let f = match op {
                BinOp::Eq => Func::Eq,
                BinOp::Ne => Func::Ne,
                BinOp::Lt => Func::Lt,
                BinOp::Le => Func::Le,
                BinOp::Gt => Func::Gt,
                _ => Func::Ge,
            };
            elementwise(x, y, span, |a, b| Expr::call(f, vec![a.clone(), b.clone()]))
        }
        (BinOp::AndAnd | BinOp::And, ..) => elementwise(x, y, span, |a, b| {
            let nb = Expr::call(Func::Ne, vec![b.clone(), Expr::zero()]);
            Expr::call(Func::Select, vec![a.clone(), nb, Expr::zero()])
        }),
        (BinOp::OrOr | BinOp::Or, ..) => elementwise(x, y, span, |a, b| {
            let nb = Expr::call(Func::Ne, vec![b.clone(), Expr::zero()]);
            Expr::call(Func::Select, vec![a.clone(), Expr::one(), nb])
        }),
        _ => err(
            span,
            format!(
                "'{op}' is not defined for a {} and a {}",
                x.type_name(),
                y.type_name()
            ),
        ),
    }
}

struct Args<'a> {
    name: &'a str,
    vals: Vec<&'a (SymValue, Span)>,
    opts: Vec<(String, Span)>,
    span: Span,
}

impl<'a> Args<'a> {
    fn new(name: &'a str, all: &'a [(SymValue, Span)], span: Span) -> Args<'a> {
        let mut vals = Vec::new();
        let mut opts = Vec::new();
        for a in all {
            match &a.0 {
                SymValue::Str(s) => opts.push((s.clone(), a.1)),
                _ => vals.push(a),
            }
        }
        Args {
            name,
            vals,
            opts,
            span,
        }
    }

    fn count(&self, ok: &[usize]) -> Result<(), SymError> {
        if ok.contains(&self.vals.len()) {
            return Ok(());
        }
        let want: Vec<String> = ok.iter().map(usize::to_string).collect();
        err(
            self.span,
            format!(
                "{} takes {} argument(s), got {}",
                self.name,
                want.join(" or "),
                self.vals.len()
            ),
        )
    }

    fn take_opt(&mut self, o: &str) -> bool {
        match self
            .opts
            .iter()
            .position(|(s, _)| s.eq_ignore_ascii_case(o))
        {
            Some(i) => {
                self.opts.remove(i);
                true
            }
            None => false,
        }
    }

    fn no_more_opts(&self) -> Result<(), SymError> {
        match self.opts.first() {
            Some((o, s)) => err(*s, format!("{} does not take the option '{o}'", self.name)),
            None => Ok(()),
        }
    }

    fn scalar(&self, i: usize) -> Result<Expr, SymError> {
        let (v, s) = self.vals[i];
        match v {
            SymValue::Scalar(e) => Ok(e.clone()),
            other => err(
                *s,
                format!(
                    "argument {} of {} must be a scalar, got a {}",
                    i + 1,
                    self.name,
                    other.type_name()
                ),
            ),
        }
    }

    fn vector(&self, i: usize, n: Option<usize>) -> Result<Vec<Expr>, SymError> {
        let (v, s) = self.vals[i];
        let m = v
            .to_matrix()
            .filter(|m| m.is_vector() || m.shape() == (1, 1));
        match m {
            Some(m) if n.is_none_or(|n| m.entries().len() == n) => Ok(m.entries().to_vec()),
            _ => err(
                *s,
                match n {
                    Some(n) => format!("argument {} of {} must be a {n}-vector", i + 1, self.name),
                    None => format!("argument {} of {} must be a vector", i + 1, self.name),
                },
            ),
        }
    }

    fn matrix(&self, i: usize) -> Result<Matrix, SymError> {
        let (v, s) = self.vals[i];
        match v {
            SymValue::Matrix(m) => Ok(m.clone()),
            SymValue::Scalar(e) => Ok(Matrix::new(1, 1, vec![e.clone()])),
            other => err(
                *s,
                format!(
                    "argument {} of {} must be a matrix, got a {}",
                    i + 1,
                    self.name,
                    other.type_name()
                ),
            ),
        }
    }

    fn square(&self, i: usize, n: &[usize]) -> Result<Matrix, SymError> {
        let m = self.matrix(i)?;
        if m.rows() != m.cols() || !n.contains(&m.rows()) {
            let want: Vec<String> = n.iter().map(|k| format!("{k}x{k}")).collect();
            return err(
                self.vals[i].1,
                format!(
                    "{} needs a {} matrix, got {}x{}",
                    self.name,
                    want.join(" or "),
                    m.rows(),
                    m.cols()
                ),
            );
        }
        Ok(m)
    }

    /// Angles from either separate scalars or one vector.
    fn angles(&mut self, n: usize) -> Result<Vec<Expr>, SymError> {
        let deg = self.take_opt("deg");
        let v = if self.vals.len() == 1 && n > 1 {
            self.vector(0, Some(n))?
        } else {
            self.count(&[n])?;
            (0..n).map(|i| self.scalar(i)).collect::<Result<_, _>>()?
        };
        Ok(if deg {
            v.iter().map(|a| a * Expr::pi() / Expr::int(180)).collect()
        } else {
            v
        })
    }
}

fn mat_err(span: Span) -> impl Fn(crate::matrix::MatrixError) -> SymError {
    move |e| SymError {
        line: span.line,
        col: span.col,
        message: e.to_string(),
    }
}

fn arg_err(span: Span) -> impl Fn(construct::ArgError) -> SymError {
    move |e| SymError {
        line: span.line,
        col: span.col,
        message: e.0,
    }
}

fn row(v: Vec<Expr>) -> SymValue {
    SymValue::from_matrix(Matrix::new(1, v.len(), v))
}

fn col(v: Vec<Expr>) -> SymValue {
    SymValue::from_matrix(Matrix::column(v))
}

/// The extraction formulas of `seq` applied to the entries of `r`.
fn extract_angles(seq: Sequence, r: &Matrix) -> Option<[Expr; 3]> {
    let x = crate::derive::derive(seq)?;
    let binding: BTreeMap<crate::Symbol, Expr> = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| {
            (
                crate::Symbol::new(&format!("R{}{}", i + 1, j + 1)),
                r.entry(i, j).clone(),
            )
        })
        .collect();
    Some(x.formulas.map(|f| f.subs(&binding)))
}

fn rotation_part(a: &Args, i: usize) -> Result<Matrix, SymError> {
    let m = a.square(i, &[3, 4])?;
    let r = if m.rows() == 4 {
        construct::t2r(&m).map_err(mat_err(a.span))?
    } else {
        m
    };
    check_exact_rotation(&r, a.vals[i].1, a.name)?;
    Ok(r)
}

/// A matrix without symbols must be a rotation, as the numeric side requires: orthonormal
/// and of determinant 1 (within 1e-9). A matrix with symbols is taken as it says.
fn check_exact_rotation(r: &Matrix, at: Span, name: &str) -> Result<(), SymError> {
    let env = BTreeMap::new();
    let vals: Option<Vec<f64>> = r
        .entries()
        .iter()
        .map(|e| crate::eval::eval(e, &env).ok())
        .collect();
    let Some(v) = vals else {
        return Ok(());
    };
    let n = r.rows();
    let mut dev: f64 = 0.0;
    for i in 0..n {
        for j in 0..n {
            let dot: f64 = (0..n).map(|k| v[k * n + i] * v[k * n + j]).sum();
            dev = dev.max((dot - if i == j { 1.0 } else { 0.0 }).abs());
        }
    }
    let det = if n == 3 {
        v[0] * (v[4] * v[8] - v[5] * v[7]) - v[1] * (v[3] * v[8] - v[5] * v[6])
            + v[2] * (v[3] * v[7] - v[4] * v[6])
    } else {
        1.0
    };
    if dev > 1e-9 || (det - 1.0).abs() > 1e-9 {
        return err(
            at,
            format!(
                "{name} needs a rotation matrix: this one's columns are {dev:.3e} from orthonormal (det {det:.4})"
            ),
        );
    }
    Ok(())
}

/// Calls the symbolic side of a function: `Ok(None)` where the function has none (`fprintf`,
/// a plot), so that the caller can say what to do instead. String arguments are options
/// (`'deg'`, `'xyz'`).
pub fn call(
    name: &str,
    all: &[(SymValue, Span)],
    span: Span,
) -> Result<Option<SymValue>, SymError> {
    let mut a = Args::new(name, all, span);
    let unary = |a: &Args, f: Func| -> Result<SymValue, SymError> {
        a.count(&[1])?;
        a.no_more_opts()?;
        let (v, _) = a.vals[0];
        elementwise(v, v, span, |x, _| Expr::call(f, vec![x.clone()]))
    };
    let out = match name {
        "sin" => unary(&a, Func::Sin)?,
        "cos" => unary(&a, Func::Cos)?,
        "tan" => unary(&a, Func::Tan)?,
        "asin" => unary(&a, Func::Asin)?,
        "acos" => unary(&a, Func::Acos)?,
        "sqrt" => unary(&a, Func::Sqrt)?,
        "abs" => unary(&a, Func::Abs)?,
        "sign" => unary(&a, Func::Sign)?,
        "piecewise" => {
            a.count(&[3])?;
            let [c, x, y] = [0, 1, 2].map(|i| a.scalar(i));
            SymValue::Scalar(Expr::call(Func::Select, vec![c?, x?, y?]))
        }
        "atan2" | "min" | "max" => {
            a.count(&[2])?;
            let f = Func::from_name(name).expect("known function");
            elementwise(&a.vals[0].0, &a.vals[1].0, span, |x, y| {
                Expr::call(f, vec![x.clone(), y.clone()])
            })?
        }
        "rot2" | "trot2" | "rotx" | "roty" | "rotz" | "trotx" | "troty" | "trotz" => {
            let t = a.angles(1)?.remove(0);
            a.no_more_opts()?;
            SymValue::Matrix(match name {
                "rot2" => construct::rot2(&t),
                "trot2" => construct::trot2(&t),
                "rotx" => construct::rotx(&t),
                "roty" => construct::roty(&t),
                "rotz" => construct::rotz(&t),
                "trotx" => construct::trotx(&t),
                "troty" => construct::troty(&t),
                _ => construct::trotz(&t),
            })
        }
        "transl2" | "transl" => {
            let n = if name == "transl2" { 2 } else { 3 };
            if a.vals.len() == 1 {
                if let SymValue::Matrix(m) = &a.vals[0].0 {
                    if m.shape() == (n + 1, n + 1) {
                        return Ok(Some(col((0..n).map(|i| m.entry(i, n).clone()).collect())));
                    }
                }
            }
            let v = if a.vals.len() == 1 {
                a.vector(0, Some(n))?
            } else {
                a.count(&[n])?;
                (0..n).map(|i| a.scalar(i)).collect::<Result<_, _>>()?
            };
            SymValue::Matrix(if n == 2 {
                construct::transl2(&v[0], &v[1])
            } else {
                construct::transl(&v[0], &v[1], &v[2])
            })
        }
        "eul2r" | "eul2tr" => {
            let v = a.angles(3)?;
            a.no_more_opts()?;
            let r = construct::eul2r(&v[0], &v[1], &v[2]);
            SymValue::Matrix(if name == "eul2r" {
                r
            } else {
                construct::r2t(&r)
            })
        }
        "rpy2r" | "rpy2tr" => {
            let mut order = RpyOrder::Zyx;
            for o in ["zyx", "xyz", "yxz"] {
                if a.take_opt(o) {
                    order = o.parse().map_err(arg_err(span))?;
                }
            }
            let v = a.angles(3)?;
            a.no_more_opts()?;
            let r = construct::rpy2r(&v[0], &v[1], &v[2], order);
            SymValue::Matrix(if name == "rpy2r" {
                r
            } else {
                construct::r2t(&r)
            })
        }
        "seq2r" => {
            let Some((seq, sspan)) = a.opts.first().cloned() else {
                return err(span, "seq2r needs a sequence such as 'ZYX' or 'ZXZ'");
            };
            a.opts.remove(0);
            let seq: Sequence = seq.parse().map_err(arg_err(sspan))?;
            let v = a.angles(3)?;
            a.no_more_opts()?;
            SymValue::Matrix(seq.matrix(&[v[0].clone(), v[1].clone(), v[2].clone()]))
        }
        "tr2rpy" | "tr2eul" => {
            a.count(&[1])?;
            let seq = if name == "tr2eul" {
                "zyz".parse().map_err(arg_err(span))?
            } else {
                let mut order = RpyOrder::Zyx;
                for o in ["zyx", "xyz", "yxz"] {
                    if a.take_opt(o) {
                        order = o.parse().map_err(arg_err(span))?;
                    }
                }
                order.sequence()
            };
            a.no_more_opts()?;
            let r = rotation_part(&a, 0)?;
            let [t1, t2, t3] = extract_angles(seq, &r).ok_or_else(|| SymError {
                line: span.line,
                col: span.col,
                message: "no extraction formula for this sequence".into(),
            })?;
            row(if name == "tr2eul" {
                vec![t1, t2, t3]
            } else {
                vec![t3, t2, t1]
            })
        }
        "angvec2r" | "angvec2tr" => {
            a.count(&[2])?;
            let deg = a.take_opt("deg");
            a.no_more_opts()?;
            let mut t = a.scalar(0)?;
            if deg {
                t = t * Expr::pi() / Expr::int(180);
            }
            let r = construct::angvec2r(&t, &a.vector(1, Some(3))?).map_err(arg_err(span))?;
            SymValue::Matrix(if name == "angvec2r" {
                r
            } else {
                construct::r2t(&r)
            })
        }
        "oa2r" | "oa2tr" => {
            a.count(&[2])?;
            let r = construct::oa2r(&a.vector(0, Some(3))?, &a.vector(1, Some(3))?)
                .map_err(arg_err(span))?;
            SymValue::Matrix(if name == "oa2r" {
                r
            } else {
                construct::r2t(&r)
            })
        }
        "skew" => {
            a.count(&[1])?;
            SymValue::Matrix(construct::skew(&a.vector(0, None)?).map_err(arg_err(a.vals[0].1))?)
        }
        "skewa" => {
            a.count(&[1])?;
            SymValue::Matrix(construct::skewa(&a.vector(0, None)?).map_err(arg_err(a.vals[0].1))?)
        }
        "vex" => {
            a.count(&[1])?;
            col(construct::vex(&a.matrix(0)?).map_err(arg_err(a.vals[0].1))?)
        }
        "vexa" => {
            a.count(&[1])?;
            col(construct::vexa(&a.matrix(0)?).map_err(arg_err(a.vals[0].1))?)
        }
        "e2h" => {
            a.count(&[1])?;
            col(construct::e2h(&a.vector(0, None)?))
        }
        "h2e" => {
            a.count(&[1])?;
            col(construct::h2e(&a.vector(0, None)?).map_err(arg_err(a.vals[0].1))?)
        }
        "r2t" => {
            a.count(&[1])?;
            SymValue::Matrix(construct::r2t(&a.square(0, &[2, 3])?))
        }
        "t2r" => {
            a.count(&[1])?;
            SymValue::Matrix(construct::t2r(&a.square(0, &[3, 4])?).map_err(mat_err(span))?)
        }
        "expm" | "trexp" | "trexp2" => {
            a.count(&[1])?;
            let m = match &a.vals[0].0 {
                SymValue::Scalar(t) if name == "trexp2" => {
                    return Ok(Some(SymValue::Matrix(construct::exp_so2(t))))
                }
                SymValue::Scalar(_) | SymValue::Matrix(_)
                    if name != "expm" && a.vector(0, None).is_ok() =>
                {
                    let v = a.vector(0, None)?;
                    match v.len() {
                        3 if name == "trexp" => construct::skew(&v).map_err(arg_err(span))?,
                        3 => construct::skewa(&v).map_err(arg_err(span))?,
                        6 => construct::skewa(&v).map_err(arg_err(span))?,
                        n => {
                            return err(
                                a.vals[0].1,
                                format!("{name} of a {n}-vector is not defined"),
                            )
                        }
                    }
                }
                _ => a.matrix(0)?,
            };
            SymValue::Matrix(expm_structured(&m).ok_or_else(|| SymError {
                line: a.vals[0].1.line,
                col: a.vals[0].1.col,
                message: "symbolic expm needs a skew-symmetric (so(2), so(3)) or augmented skew (se(2), se(3)) matrix".into(),
            })?)
        }
        "Quaternion" | "UnitQuaternion" => {
            let q = match a.vals.len() {
                1 => match &a.vals[0].0 {
                    SymValue::Quat(q) => q.clone(),
                    SymValue::Matrix(m) if m.shape() == (3, 3) || m.shape() == (4, 4) => {
                        return err(a.vals[0].1, "a quaternion from a symbolic matrix is not supported; use Quaternion(s, x, y, z)");
                    }
                    _ => {
                        let v = a.vector(0, Some(4))?;
                        Quaternion::new(v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone())
                    }
                },
                2 => {
                    let v = a.vector(1, Some(3))?;
                    Quaternion::new(a.scalar(0)?, v[0].clone(), v[1].clone(), v[2].clone())
                }
                4 => Quaternion::new(a.scalar(0)?, a.scalar(1)?, a.scalar(2)?, a.scalar(3)?),
                _ => {
                    return err(
                        span,
                        "Quaternion takes (s, x, y, z), (s, v) or a 4-vector [s x y z]",
                    )
                }
            };
            if name == "UnitQuaternion" && q.to_vec().iter().all(Expr::is_zero) {
                return err(
                    span,
                    "UnitQuaternion: [0 0 0 0] has zero norm: a rotation needs a non-zero quaternion",
                );
            }
            SymValue::Quat(q)
        }
        "conj" => {
            a.count(&[1])?;
            match &a.vals[0].0 {
                SymValue::Quat(q) => SymValue::Quat(q.conj()),
                v => v.clone(),
            }
        }
        "q2r" => {
            a.count(&[1])?;
            match &a.vals[0].0 {
                SymValue::Quat(q) => SymValue::Matrix(q.to_rotation()),
                _ => return err(a.vals[0].1, "q2r needs a quaternion"),
            }
        }
        "inv" => {
            a.count(&[1])?;
            match &a.vals[0].0 {
                SymValue::Quat(q) => SymValue::Quat(q.inverse()),
                SymValue::Scalar(x) if !x.is_zero() => SymValue::Scalar(x.recip()),
                SymValue::Scalar(_) => return err(a.vals[0].1, "inv of 0"),
                _ => SymValue::from_matrix(a.matrix(0)?.inverse().map_err(mat_err(a.vals[0].1))?),
            }
        }
        "det" | "trace" => {
            a.count(&[1])?;
            let m = a.matrix(0)?;
            let r = if name == "det" { m.det() } else { m.trace() };
            SymValue::Scalar(r.map_err(mat_err(a.vals[0].1))?)
        }
        "transpose" => {
            a.count(&[1])?;
            SymValue::from_matrix(a.matrix(0)?.transpose())
        }
        "norm" => {
            a.count(&[1])?;
            let v = a.vector(0, None)?;
            SymValue::Scalar(Expr::add(v.iter().map(|x| x.powi(2)).collect()).sqrt())
        }
        "dot" | "cross" => {
            a.count(&[2])?;
            let (x, y) = (a.vector(0, None)?, a.vector(1, None)?);
            if x.len() != y.len() || (name == "cross" && x.len() != 3) {
                return err(
                    span,
                    format!("{name} needs two vectors of the same length (3 for cross)"),
                );
            }
            if name == "dot" {
                SymValue::Scalar(Expr::add(x.iter().zip(&y).map(|(p, q)| p * q).collect()))
            } else {
                col(vec![
                    &x[1] * &y[2] - &x[2] * &y[1],
                    &x[2] * &y[0] - &x[0] * &y[2],
                    &x[0] * &y[1] - &x[1] * &y[0],
                ])
            }
        }
        "eye" | "zeros" | "ones" => {
            a.count(&[0, 1, 2])?;
            let dim = |i: usize| -> Result<usize, SymError> {
                let n = a.scalar(i)?;
                match n.as_num() {
                    Some(r) if r.is_integer() && r.numer() >= 0 && r.numer() <= 64 => {
                        Ok(r.numer() as usize)
                    }
                    Some(_) => err(a.vals[i].1, format!("{name} needs a size from 0 to 64")),
                    None => err(
                        a.vals[i].1,
                        format!("{name} needs a numeric size, not {n}: substitute values first"),
                    ),
                }
            };
            let (r, c) = match a.vals.len() {
                0 => (1, 1),
                1 => (dim(0)?, dim(0)?),
                _ => (dim(0)?, dim(1)?),
            };
            SymValue::from_matrix(match name {
                "eye" if r == c => Matrix::identity(r),
                "eye" => {
                    let mut m = Matrix::zeros(r, c).entries().to_vec();
                    for i in 0..r.min(c) {
                        m[i * c + i] = Expr::one();
                    }
                    Matrix::new(r, c, m)
                }
                "zeros" => Matrix::zeros(r, c),
                _ => Matrix::new(r, c, vec![Expr::one(); r * c]),
            })
        }
        _ => return Ok(None),
    };
    Ok(Some(out))
}

/// `expm` of a matrix with the structure of so(2), so(3), se(2) or se(3), by its closed form.
fn expm_structured(m: &Matrix) -> Option<Matrix> {
    let zero = |e: &Expr| e.is_zero();
    let skew_ok = |m: &Matrix, n: usize| {
        (0..n).all(|i| zero(m.entry(i, i)))
            && (0..n).all(|i| (0..n).all(|j| (m.entry(i, j) + m.entry(j, i)).is_zero()))
    };
    match m.shape() {
        (2, 2) if skew_ok(m, 2) => Some(construct::exp_so2(m.entry(1, 0))),
        (3, 3) if skew_ok(m, 3) => {
            let w = construct::vex(m).ok()?;
            Some(construct::exp_so3(&[
                w[0].clone(),
                w[1].clone(),
                w[2].clone(),
            ]))
        }
        (3, 3) if (0..3).all(|j| zero(m.entry(2, j))) && skew_ok(&m.block(0, 0, 2, 2).ok()?, 2) => {
            Some(construct::exp_se2(
                &[m.entry(0, 2).clone(), m.entry(1, 2).clone()],
                m.entry(1, 0),
            ))
        }
        (4, 4) if (0..4).all(|j| zero(m.entry(3, j))) && skew_ok(&m.block(0, 0, 3, 3).ok()?, 3) => {
            let w = construct::vex(&m.block(0, 0, 3, 3).ok()?).ok()?;
            let v = [
                m.entry(0, 3).clone(),
                m.entry(1, 3).clone(),
                m.entry(2, 3).clone(),
            ];
            Some(construct::exp_se3(
                &v,
                &[w[0].clone(), w[1].clone(), w[2].clone()],
            ))
        }
        _ => None,
    }
}
