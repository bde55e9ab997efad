//! Symbolic evaluation of scripts in the chapter's language (what `pose simplify` runs).
//!
//! Every unknown name is a real symbol; numbers are exact (`0.3` is 3/10); the chapter's
//! constructors build symbolic matrices; the value of the last statement is simplified.
//!
//! ```
//! use pose_sym::script::Session;
//! let mut s = Session::new();
//! let out = s.run("syms theta\nR = rot2(theta);\nsimplify(R*R)").unwrap();
//! assert_eq!(out.name, "ans");
//! assert_eq!(out.value.to_string(), " [ cos(2*theta), -sin(2*theta)]\n [ sin(2*theta),  cos(2*theta)]\n");
//! ```

use crate::assume::Assumptions;
use crate::construct::{self, RpyOrder, Sequence};
use crate::expr::{Expr, Func};
use crate::lang::ast::*;
use crate::lang::parse;
use crate::matrix::Matrix;
use crate::quat::Quaternion;
use crate::rational::Rat;
use crate::simplify::{Report, Simplifier};
use std::collections::BTreeMap;
use std::fmt;

/// A symbolic value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A scalar expression.
    Scalar(Expr),
    /// A matrix (1×1 matrices become scalars).
    Matrix(Matrix),
    /// A quaternion.
    Quat(Quaternion),
    /// A string option such as `'deg'`.
    Str(String),
}

impl Value {
    fn from_matrix(m: Matrix) -> Value {
        if m.shape() == (1, 1) {
            Value::Scalar(m.entry(0, 0).clone())
        } else {
            Value::Matrix(m)
        }
    }

    /// The value as a matrix (a scalar is 1×1, a quaternion a 1×4 row).
    pub fn to_matrix(&self) -> Option<Matrix> {
        match self {
            Value::Scalar(e) => Some(Matrix::new(1, 1, vec![e.clone()])),
            Value::Matrix(m) => Some(m.clone()),
            Value::Quat(q) => Some(Matrix::new(1, 4, q.to_vec())),
            Value::Str(_) => None,
        }
    }

    fn type_name(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "scalar",
            Value::Matrix(_) => "matrix",
            Value::Quat(_) => "quaternion",
            Value::Str(_) => "string",
        }
    }
}

impl fmt::Display for Value {
    /// The chapter's display: a matrix in rows, a scalar indented, `s < x, y, z >`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Scalar(e) => writeln!(f, "    {e}"),
            Value::Matrix(m) => write!(f, "{m}"),
            Value::Quat(q) => writeln!(f, "{q}"),
            Value::Str(s) => writeln!(f, "{s}"),
        }
    }
}

/// An evaluation error at a place in the script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScriptError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ScriptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.col, self.message
        )
    }
}

impl std::error::Error for ScriptError {}

fn err<T>(span: Span, msg: impl Into<String>) -> Result<T, ScriptError> {
    Err(ScriptError {
        line: span.line,
        col: span.col,
        message: msg.into(),
    })
}

/// The last value of a script, simplified.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The name it was assigned to, or `ans`.
    pub name: String,
    /// The simplified value.
    pub value: Value,
    /// What the simplifier did.
    pub report: Report,
}

/// A symbolic session: variables and assumptions.
#[derive(Clone, Debug, Default)]
pub struct Session {
    vars: BTreeMap<String, Value>,
    /// The result and report of the most recent `simplify(...)` call.
    last_simplified: Option<(Value, Report)>,
    /// What is assumed about the symbols.
    pub assumptions: Assumptions,
}

enum Flow {
    Normal,
    Break,
    Continue,
}

impl Session {
    /// An empty session.
    pub fn new() -> Session {
        Session::default()
    }

    /// A variable's value.
    pub fn var(&self, name: &str) -> Option<&Value> {
        self.vars.get(name)
    }

    /// Binds a variable (the interpreter hands numeric values over this way).
    ///
    /// ```
    /// use pose_sym::script::{Session, Value};
    /// use pose_sym::expr::Expr;
    /// let mut s = Session::new();
    /// s.set_var("k", Value::Scalar(Expr::int(2)));
    /// assert_eq!(s.run("k*x").unwrap().value.to_string(), "    2*x\n");
    /// ```
    pub fn set_var(&mut self, name: &str, v: Value) {
        self.vars.insert(name.to_string(), v);
    }

    /// Forgets a variable (after the interpreter rebinds the name to a number).
    pub fn remove_var(&mut self, name: &str) {
        self.vars.remove(name);
    }

    /// Runs one parsed statement as written, without simplifying its value, and returns the
    /// name and value it displays (`None` for a command or a block that assigns nothing).
    ///
    /// ```
    /// use pose_sym::script::Session;
    /// use pose_sym::lang::parse;
    /// let mut s = Session::new();
    /// let prog = parse("syms theta\nR = rot2(theta)").unwrap();
    /// assert!(s.exec(&prog[0]).unwrap().is_none());
    /// let (name, v) = s.exec(&prog[1]).unwrap().unwrap();
    /// assert_eq!(name, "R");
    /// assert_eq!(v.to_string(), " [ cos(theta), -sin(theta)]\n [ sin(theta),  cos(theta)]\n");
    /// ```
    pub fn exec(&mut self, st: &Stmt) -> Result<Option<(String, Value)>, ScriptError> {
        let mut last = None;
        self.stmt(st, &mut last)?;
        Ok(last)
    }

    fn simplifier(&self) -> Simplifier {
        Simplifier::with_assumptions(self.assumptions.clone())
    }

    /// Runs a script and returns its last value, simplified. A parse error names its line and
    /// column; nothing runs then.
    pub fn run(&mut self, src: &str) -> Result<Outcome, ScriptError> {
        let prog = parse(src).map_err(|e| ScriptError {
            line: e.line,
            col: e.col,
            message: e.message,
        })?;
        let mut last: Option<(String, Value)> = None;
        self.block(&prog, &mut last)?;
        let (name, value) = last.ok_or_else(|| ScriptError {
            line: 1,
            col: 1,
            message: "the script has no value to simplify".into(),
        })?;
        // A script ending in simplify(...) is not simplified twice: its report is the call's.
        let (value, report) = match self.last_simplified.take() {
            Some((v, r)) if v == value => (v, r),
            _ => self.simplify_value(&value),
        };
        Ok(Outcome {
            name,
            value,
            report,
        })
    }

    /// Simplifies a value under the session's assumptions.
    pub fn simplify_value(&self, v: &Value) -> (Value, Report) {
        let s = self.simplifier();
        match v {
            Value::Scalar(e) => {
                let r = s.simplify_all(std::slice::from_ref(e));
                (Value::Scalar(r.exprs[0].clone()), r.report)
            }
            Value::Matrix(m) => {
                let r = s.simplify_matrix(m);
                (Value::Matrix(r.matrix), r.report)
            }
            Value::Quat(q) => {
                let r = s.simplify_all(&q.to_vec());
                let e = r.exprs;
                (
                    Value::Quat(Quaternion::new(
                        e[0].clone(),
                        e[1].clone(),
                        e[2].clone(),
                        e[3].clone(),
                    )),
                    r.report,
                )
            }
            Value::Str(_) => (v.clone(), Report::default()),
        }
    }

    fn block(
        &mut self,
        body: &[Stmt],
        last: &mut Option<(String, Value)>,
    ) -> Result<Flow, ScriptError> {
        for st in body {
            match self.stmt(st, last)? {
                Flow::Normal => {}
                f => return Ok(f),
            }
        }
        Ok(Flow::Normal)
    }

    fn stmt(&mut self, st: &Stmt, last: &mut Option<(String, Value)>) -> Result<Flow, ScriptError> {
        match &st.kind {
            StmtKind::Expr(e) => {
                let v = self.eval(e)?;
                let name = match &e.kind {
                    ExKind::Ident(n) if self.vars.contains_key(n) => n.clone(),
                    _ => {
                        self.vars.insert("ans".into(), v.clone());
                        "ans".to_string()
                    }
                };
                *last = Some((name, v));
            }
            StmtKind::Assign(targets, e) => {
                let v = self.eval(e)?;
                if targets.len() == 1 {
                    let name = self.assign(&targets[0], v.clone(), e.span)?;
                    if let Some(n) = name {
                        *last = Some((n.clone(), self.vars[&n].clone()));
                    }
                } else {
                    let m = v.to_matrix().filter(Matrix::is_vector);
                    let Some(m) = m.filter(|m| m.entries().len() >= targets.len()) else {
                        return err(
                            e.span,
                            format!("this value cannot be split into {} outputs", targets.len()),
                        );
                    };
                    for (t, x) in targets.iter().zip(m.entries()) {
                        if let Some(n) = self.assign(t, Value::Scalar(x.clone()), e.span)? {
                            *last = Some((n.clone(), self.vars[&n].clone()));
                        }
                    }
                }
            }
            StmtKind::Command(name, words) => self.command(name, words, st.span)?,
            StmtKind::For(var, range, body) => {
                let r = self.eval(range)?;
                let cols: Vec<Value> = match r.to_matrix() {
                    Some(m) => (0..m.cols())
                        .map(|j| Value::from_matrix(m.block(0, j, m.rows(), 1).expect("in range")))
                        .collect(),
                    None => return err(range.span, "a for loop needs a numeric range"),
                };
                for c in cols {
                    self.vars.insert(var.clone(), c);
                    if let Flow::Break = self.block(body, last)? {
                        break;
                    }
                }
            }
            StmtKind::While(cond, body) => {
                let mut n = 0;
                while self.truth(cond)? {
                    n += 1;
                    if n > 100_000 {
                        return err(cond.span, "while loop ran 100000 times: stopped");
                    }
                    if let Flow::Break = self.block(body, last)? {
                        break;
                    }
                }
            }
            StmtKind::If(arms, otherwise) => {
                for (c, b) in arms {
                    if self.truth(c)? {
                        return self.block(b, last);
                    }
                }
                return self.block(otherwise, last);
            }
            StmtKind::Break => return Ok(Flow::Break),
            StmtKind::Continue => return Ok(Flow::Continue),
        }
        Ok(Flow::Normal)
    }

    fn truth(&mut self, c: &Ex) -> Result<bool, ScriptError> {
        let v = self.eval(c)?;
        let s = self.simplify_value(&v).0;
        let m = s.to_matrix();
        let vals: Option<Vec<Rat>> = m
            .as_ref()
            .and_then(|m| m.entries().iter().map(Expr::as_num).collect());
        match vals {
            Some(v) => Ok(!v.is_empty() && v.iter().all(|x| !x.is_zero())),
            None => err(c.span, "the condition is symbolic: its truth is not known"),
        }
    }

    fn assign(&mut self, t: &Target, v: Value, at: Span) -> Result<Option<String>, ScriptError> {
        match t {
            Target::Discard => Ok(None),
            Target::Name(n, _) => {
                self.vars.insert(n.clone(), v);
                Ok(Some(n.clone()))
            }
            Target::Index(n, idx, span) => {
                let Some(Value::Scalar(x)) = Some(v) else {
                    return err(at, "only a scalar can be assigned into an element");
                };
                let cur = self.vars.get(n).and_then(Value::to_matrix);
                let Some(m) = cur else {
                    return err(*span, format!("'{n}' is not a matrix variable"));
                };
                let (i, j) = self.index_pair(&m, idx, *span)?;
                let mut d = m.entries().to_vec();
                d[i * m.cols() + j] = x;
                self.vars.insert(
                    n.clone(),
                    Value::from_matrix(Matrix::new(m.rows(), m.cols(), d)),
                );
                Ok(Some(n.clone()))
            }
        }
    }

    fn command(&mut self, name: &str, words: &[String], span: Span) -> Result<(), ScriptError> {
        match name {
            "syms" => {
                let mut names = Vec::new();
                for w in words {
                    match w.as_str() {
                        "real" => {}
                        "positive" => names
                            .iter()
                            .for_each(|n: &String| self.assumptions.assume_positive(n)),
                        _ => names.push(w.clone()),
                    }
                }
                for n in names {
                    self.vars.insert(n.clone(), Value::Scalar(Expr::sym(&n)));
                }
                Ok(())
            }
            "clear" => {
                if words.is_empty() {
                    self.vars.clear();
                } else {
                    for w in words {
                        self.vars.remove(w);
                    }
                }
                Ok(())
            }
            "format" | "clc" | "close" | "hold" | "figure" | "grid" | "axis" | "more" | "clf"
            | "about" => Ok(()),
            _ => err(span, format!("unknown command '{name}'")),
        }
    }

    fn index_pair(
        &mut self,
        m: &Matrix,
        idx: &[Ex],
        span: Span,
    ) -> Result<(usize, usize), ScriptError> {
        let n = m.entries().len();
        let get = |s: &mut Session, e: &Ex, end: usize| -> Result<usize, ScriptError> {
            let v = match e.kind {
                ExKind::End => return Ok(end),
                _ => s.eval(e)?,
            };
            match v {
                Value::Scalar(x) => match x.as_num() {
                    Some(r) if r.is_integer() && r.numer() >= 1 => Ok(r.numer() as usize),
                    _ => err(e.span, format!("index must be a positive integer, got {x}")),
                },
                other => err(
                    e.span,
                    format!(
                        "index must be a positive integer, got a {}",
                        other.type_name()
                    ),
                ),
            }
        };
        match idx {
            [k] => {
                let k = get(self, k, n)?;
                if k > n {
                    return err(span, format!("index {k} exceeds the {n} elements"));
                }
                // MATLAB's linear indexing is column-major.
                let k = k - 1;
                Ok((k % m.rows(), k / m.rows()))
            }
            [a, b] => {
                let i = get(self, a, m.rows())?;
                let j = get(self, b, m.cols())?;
                if i > m.rows() || j > m.cols() {
                    return err(
                        span,
                        format!(
                            "index ({i},{j}) is outside a {}x{} matrix",
                            m.rows(),
                            m.cols()
                        ),
                    );
                }
                Ok((i - 1, j - 1))
            }
            _ => err(span, "use one or two indexes"),
        }
    }

    fn index(&mut self, v: &Value, idx: &[Ex], span: Span) -> Result<Value, ScriptError> {
        let Some(m) = v.to_matrix() else {
            return err(span, "a string cannot be indexed");
        };
        // Ranges and ':' select blocks.
        let sel = |s: &mut Session, e: &Ex, end: usize| -> Result<Vec<usize>, ScriptError> {
            match &e.kind {
                ExKind::Colon => Ok((1..=end).collect()),
                ExKind::End => Ok(vec![end]),
                _ => {
                    let v = s.eval(e)?;
                    let mm = v.to_matrix().filter(Matrix::is_vector);
                    let Some(mm) = mm else {
                        return err(e.span, "index must be a number or a vector of numbers");
                    };
                    mm.entries()
                        .iter()
                        .map(|x| match x.as_num() {
                            Some(r)
                                if r.is_integer()
                                    && r.numer() >= 1
                                    && r.numer() as usize <= end =>
                            {
                                Ok(r.numer() as usize)
                            }
                            _ => err(e.span, format!("index {x} is out of range 1..{end}")),
                        })
                        .collect()
                }
            }
        };
        match idx {
            [k] => {
                let n = m.entries().len();
                let ks = sel(self, k, n)?;
                let vals: Vec<Expr> = ks
                    .iter()
                    .map(|k| {
                        let k = k - 1;
                        m.entry(k % m.rows(), k / m.rows()).clone()
                    })
                    .collect();
                let out = if m.rows() == 1 {
                    Matrix::new(1, vals.len(), vals)
                } else {
                    Matrix::column(vals)
                };
                Ok(Value::from_matrix(out))
            }
            [a, b] => {
                let is = sel(self, a, m.rows())?;
                let js = sel(self, b, m.cols())?;
                let mut d = Vec::new();
                for i in &is {
                    for j in &js {
                        d.push(m.entry(i - 1, j - 1).clone());
                    }
                }
                Ok(Value::from_matrix(Matrix::new(is.len(), js.len(), d)))
            }
            _ => err(span, "use one or two indexes"),
        }
    }

    /// Evaluates an expression.
    pub fn eval(&mut self, e: &Ex) -> Result<Value, ScriptError> {
        match &e.kind {
            ExKind::Num(t) => match t.parse::<Rat>() {
                Ok(r) => Ok(Value::Scalar(Expr::num(r))),
                Err(_) => err(e.span, format!("the number {t} is too large to be exact")),
            },
            ExKind::Str(s) => Ok(Value::Str(s.clone())),
            ExKind::Ident(n) => Ok(match self.vars.get(n) {
                Some(v) => v.clone(),
                None if n == "pi" => Value::Scalar(Expr::pi()),
                None if n == "eye" => Value::Scalar(Expr::one()),
                None => Value::Scalar(Expr::sym(n)),
            }),
            ExKind::Colon | ExKind::End => {
                err(e.span, "':' and 'end' are only allowed inside an index")
            }
            ExKind::Unary(op, x) => {
                let v = self.eval(x)?;
                match *op {
                    "+" => Ok(v),
                    "-" => self.scale(&v, &Expr::int(-1), e.span),
                    _ => self.elementwise(&v, &Value::Scalar(Expr::zero()), e.span, |a, _| {
                        Expr::call(Func::Eq, vec![a.clone(), Expr::zero()])
                    }),
                }
            }
            ExKind::Binary(op, a, b) => {
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                self.binary(op, &x, &y, e.span)
            }
            ExKind::Transpose(x) => match self.eval(x)? {
                Value::Matrix(m) => Ok(Value::Matrix(m.transpose())),
                v @ Value::Scalar(_) => Ok(v),
                other => err(
                    e.span,
                    format!("a {} cannot be transposed", other.type_name()),
                ),
            },
            ExKind::Field(obj, name) => {
                let v = self.eval(obj)?;
                match (&v, name.as_str()) {
                    (Value::Quat(q), "s") => Ok(Value::Scalar(q.s.clone())),
                    (Value::Quat(q), "v") => Ok(Value::Matrix(Matrix::new(1, 3, q.v.to_vec()))),
                    (Value::Quat(q), "R") => Ok(Value::Matrix(q.to_rotation())),
                    _ => err(
                        e.span,
                        format!("a {} has no property '{name}'", v.type_name()),
                    ),
                }
            }
            ExKind::Matrix(rows) => {
                let mut acc: Option<Matrix> = None;
                for row in rows {
                    let mut r: Option<Matrix> = None;
                    for el in row {
                        let v = self.eval(el)?;
                        let Some(m) = v.to_matrix() else {
                            return err(el.span, "a string cannot be a matrix element");
                        };
                        r = Some(match r {
                            None => m,
                            Some(p) => p.hcat(&m).or_else(|x| err(el.span, x.to_string()))?,
                        });
                    }
                    if let Some(r) = r {
                        acc = Some(match acc {
                            None => r,
                            Some(p) => p.vcat(&r).or_else(|x| err(row[0].span, x.to_string()))?,
                        });
                    }
                }
                Ok(match acc {
                    Some(m) => Value::from_matrix(m),
                    None => Value::Matrix(Matrix::zeros(0, 0)),
                })
            }
            ExKind::Range(a, step, b) => {
                let num = |s: &mut Session, x: &Ex| -> Result<Rat, ScriptError> {
                    match s.eval(x)? {
                        Value::Scalar(v) => match v.as_num() {
                            Some(r) => Ok(r),
                            None => err(x.span, "a range needs numeric ends"),
                        },
                        _ => err(x.span, "a range needs numeric ends"),
                    }
                };
                let lo = num(self, a)?;
                let st = match step {
                    Some(s) => num(self, s)?,
                    None => Rat::ONE,
                };
                let hi = num(self, b)?;
                if st.is_zero() {
                    return err(e.span, "a range step cannot be 0");
                }
                let mut v = Vec::new();
                let mut x = lo;
                while (st > Rat::ZERO && x <= hi) || (st < Rat::ZERO && x >= hi) {
                    v.push(Expr::num(x));
                    if v.len() > 100_000 {
                        return err(e.span, "range has more than 100000 elements");
                    }
                    x = match x.checked_add(st) {
                        Some(n) => n,
                        None => break,
                    };
                }
                Ok(Value::from_matrix(Matrix::new(1, v.len(), v)))
            }
            ExKind::Lambda(..) => err(
                e.span,
                "anonymous functions need the numeric interpreter (pose run)",
            ),
            ExKind::Call(f, args) => {
                if let ExKind::Ident(name) = &f.kind {
                    if let Some(v) = self.vars.get(name).cloned() {
                        return self.index(&v, args, e.span);
                    }
                    let mut vals = Vec::with_capacity(args.len());
                    for a in args {
                        vals.push((self.eval(a)?, a.span));
                    }
                    return self.call(name, &vals, f.span);
                }
                let v = self.eval(f)?;
                self.index(&v, args, e.span)
            }
        }
    }

    fn scale(&self, v: &Value, k: &Expr, span: Span) -> Result<Value, ScriptError> {
        match v {
            Value::Scalar(x) => Ok(Value::Scalar(x * k)),
            Value::Matrix(m) => Ok(Value::Matrix(m.scale(k))),
            Value::Quat(q) => Ok(Value::Quat(q.scale(k))),
            Value::Str(_) => err(span, "a string cannot be used in arithmetic"),
        }
    }

    fn elementwise(
        &self,
        a: &Value,
        b: &Value,
        span: Span,
        f: impl Fn(&Expr, &Expr) -> Expr,
    ) -> Result<Value, ScriptError> {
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
        Ok(Value::from_matrix(Matrix::new(shape.0, shape.1, d)))
    }

    fn binary(&mut self, op: &str, x: &Value, y: &Value, span: Span) -> Result<Value, ScriptError> {
        use Value::*;
        let mat_err = |e: crate::matrix::MatrixError| ScriptError {
            line: span.line,
            col: span.col,
            message: e.to_string(),
        };
        match (op, x, y) {
            ("+", Quat(a), Quat(b)) => Ok(Quat(a.add(b))),
            ("-", Quat(a), Quat(b)) => Ok(Quat(a.sub(b))),
            ("*", Quat(a), Quat(b)) => Ok(Quat(a.mul(b))),
            ("*", Quat(a), Scalar(k)) | ("*", Scalar(k), Quat(a)) => Ok(Quat(a.scale(k))),
            ("*", Quat(q), Matrix(v)) if v.is_vector() && v.entries().len() == 3 => {
                let e = v.entries();
                let r = q.rotate(&[e[0].clone(), e[1].clone(), e[2].clone()]);
                Ok(Matrix(crate::Matrix::column(r.to_vec())))
            }
            ("/", Quat(a), Quat(b)) => Ok(Quat(a.mul(&b.inverse()))),
            ("/", Quat(a), Scalar(k)) => Ok(Quat(a.scale(&k.recip()))),
            (_, Quat(_), _) | (_, _, Quat(_)) => err(
                span,
                format!("'{op}' is not defined for these quaternion operands"),
            ),
            ("+", ..) => self.elementwise(x, y, span, |a, b| a + b),
            ("-", ..) => self.elementwise(x, y, span, |a, b| a - b),
            (".*", ..) => self.elementwise(x, y, span, |a, b| a * b),
            ("./", ..) => self.elementwise(x, y, span, |a, b| a / b),
            ("*", Matrix(a), Matrix(b)) => a.try_mul(b).map(Value::from_matrix).map_err(mat_err),
            ("*", ..) => self.elementwise(x, y, span, |a, b| a * b),
            ("/", _, Scalar(b)) => {
                if b.is_zero() {
                    return err(span, "division by zero");
                }
                self.elementwise(x, y, span, |a, b| a / b)
            }
            ("/", Matrix(a), Matrix(b)) => {
                let inv = b.inverse().map_err(mat_err)?;
                a.try_mul(&inv).map(Value::from_matrix).map_err(mat_err)
            }
            ("\\", Matrix(a), Matrix(b)) => {
                let inv = a.inverse().map_err(mat_err)?;
                inv.try_mul(b).map(Value::from_matrix).map_err(mat_err)
            }
            ("^", Matrix(m), Scalar(k)) => match k.as_num() {
                Some(r) if r.is_integer() => {
                    m.pow(r.numer()).map(Value::from_matrix).map_err(mat_err)
                }
                _ => err(
                    span,
                    format!("a matrix power needs an integer exponent, got {k}"),
                ),
            },
            ("^" | ".^", _, Scalar(k)) => {
                let Some(r) = k.as_num() else {
                    return err(span, format!("the exponent {k} must be a number"));
                };
                if r.is_integer() && r.numer().abs() <= i32::MAX as i64 {
                    let n = r.numer() as i32;
                    self.elementwise(x, y, span, |a, _| a.powi(n))
                } else if r == Rat::new(1, 2) {
                    self.elementwise(x, y, span, |a, _| a.sqrt())
                } else if r == Rat::new(-1, 2) {
                    self.elementwise(x, y, span, |a, _| a.sqrt().recip())
                } else {
                    err(
                        span,
                        format!("only integer and ±1/2 powers are exact here, got {r}"),
                    )
                }
            }
            ("==" | "~=" | "<" | "<=" | ">" | ">=", ..) => {
                let f = match op {
                    "==" => Func::Eq,
                    "~=" => Func::Ne,
                    "<" => Func::Lt,
                    "<=" => Func::Le,
                    ">" => Func::Gt,
                    _ => Func::Ge,
                };
                self.elementwise(x, y, span, |a, b| Expr::call(f, vec![a.clone(), b.clone()]))
            }
            ("&&" | "&", ..) => self.elementwise(x, y, span, |a, b| {
                let nb = Expr::call(Func::Ne, vec![b.clone(), Expr::zero()]);
                Expr::call(Func::Select, vec![a.clone(), nb, Expr::zero()])
            }),
            ("||" | "|", ..) => self.elementwise(x, y, span, |a, b| {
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

    fn call(
        &mut self,
        name: &str,
        args: &[(Value, Span)],
        span: Span,
    ) -> Result<Value, ScriptError> {
        builtin(self, name, args, span)
    }
}

struct Args<'a> {
    name: &'a str,
    vals: Vec<&'a (Value, Span)>,
    opts: Vec<(String, Span)>,
    span: Span,
}

impl<'a> Args<'a> {
    fn new(name: &'a str, all: &'a [(Value, Span)], span: Span) -> Args<'a> {
        let mut vals = Vec::new();
        let mut opts = Vec::new();
        for a in all {
            match &a.0 {
                Value::Str(s) => opts.push((s.clone(), a.1)),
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

    fn count(&self, ok: &[usize]) -> Result<(), ScriptError> {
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

    fn no_more_opts(&self) -> Result<(), ScriptError> {
        match self.opts.first() {
            Some((o, s)) => err(*s, format!("{} does not take the option '{o}'", self.name)),
            None => Ok(()),
        }
    }

    fn scalar(&self, i: usize) -> Result<Expr, ScriptError> {
        let (v, s) = self.vals[i];
        match v {
            Value::Scalar(e) => Ok(e.clone()),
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

    fn vector(&self, i: usize, n: Option<usize>) -> Result<Vec<Expr>, ScriptError> {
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

    fn matrix(&self, i: usize) -> Result<Matrix, ScriptError> {
        let (v, s) = self.vals[i];
        match v {
            Value::Matrix(m) => Ok(m.clone()),
            Value::Scalar(e) => Ok(Matrix::new(1, 1, vec![e.clone()])),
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

    fn square(&self, i: usize, n: &[usize]) -> Result<Matrix, ScriptError> {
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
    fn angles(&mut self, n: usize) -> Result<Vec<Expr>, ScriptError> {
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

fn mat_err(span: Span) -> impl Fn(crate::matrix::MatrixError) -> ScriptError {
    move |e| ScriptError {
        line: span.line,
        col: span.col,
        message: e.to_string(),
    }
}

fn arg_err(span: Span) -> impl Fn(construct::ArgError) -> ScriptError {
    move |e| ScriptError {
        line: span.line,
        col: span.col,
        message: e.0,
    }
}

fn row(v: Vec<Expr>) -> Value {
    Value::from_matrix(Matrix::new(1, v.len(), v))
}

fn col(v: Vec<Expr>) -> Value {
    Value::from_matrix(Matrix::column(v))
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

fn rotation_part(a: &Args, i: usize) -> Result<Matrix, ScriptError> {
    let m = a.square(i, &[3, 4])?;
    if m.rows() == 4 {
        construct::t2r(&m).map_err(mat_err(a.span))
    } else {
        Ok(m)
    }
}

fn builtin(
    s: &mut Session,
    name: &str,
    all: &[(Value, Span)],
    span: Span,
) -> Result<Value, ScriptError> {
    let mut a = Args::new(name, all, span);
    let unary = |a: &Args, f: Func| -> Result<Value, ScriptError> {
        a.count(&[1])?;
        a.no_more_opts()?;
        let (v, _) = a.vals[0];
        s.elementwise(v, v, span, |x, _| Expr::call(f, vec![x.clone()]))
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
        "atan2" | "min" | "max" => {
            a.count(&[2])?;
            let f = Func::from_name(name).expect("known function");
            s.elementwise(&a.vals[0].0, &a.vals[1].0, span, |x, y| {
                Expr::call(f, vec![x.clone(), y.clone()])
            })?
        }
        "simplify" => {
            a.count(&[1])?;
            let (v, r) = s.simplify_value(&a.vals[0].0);
            s.last_simplified = Some((v.clone(), r));
            v
        }
        "rot2" | "trot2" | "rotx" | "roty" | "rotz" | "trotx" | "troty" | "trotz" => {
            let t = a.angles(1)?.remove(0);
            a.no_more_opts()?;
            Value::Matrix(match name {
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
                if let Value::Matrix(m) = &a.vals[0].0 {
                    if m.shape() == (n + 1, n + 1) {
                        return Ok(col((0..n).map(|i| m.entry(i, n).clone()).collect()));
                    }
                }
            }
            let v = if a.vals.len() == 1 {
                a.vector(0, Some(n))?
            } else {
                a.count(&[n])?;
                (0..n).map(|i| a.scalar(i)).collect::<Result<_, _>>()?
            };
            Value::Matrix(if n == 2 {
                construct::transl2(&v[0], &v[1])
            } else {
                construct::transl(&v[0], &v[1], &v[2])
            })
        }
        "eul2r" | "eul2tr" => {
            let v = a.angles(3)?;
            a.no_more_opts()?;
            let r = construct::eul2r(&v[0], &v[1], &v[2]);
            Value::Matrix(if name == "eul2r" {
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
            Value::Matrix(if name == "rpy2r" {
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
            Value::Matrix(seq.matrix(&[v[0].clone(), v[1].clone(), v[2].clone()]))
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
            let [t1, t2, t3] = extract_angles(seq, &r).ok_or_else(|| ScriptError {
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
            Value::Matrix(if name == "angvec2r" {
                r
            } else {
                construct::r2t(&r)
            })
        }
        "oa2r" | "oa2tr" => {
            a.count(&[2])?;
            let r = construct::oa2r(&a.vector(0, Some(3))?, &a.vector(1, Some(3))?)
                .map_err(arg_err(span))?;
            Value::Matrix(if name == "oa2r" {
                r
            } else {
                construct::r2t(&r)
            })
        }
        "skew" => {
            a.count(&[1])?;
            Value::Matrix(construct::skew(&a.vector(0, None)?).map_err(arg_err(a.vals[0].1))?)
        }
        "skewa" => {
            a.count(&[1])?;
            Value::Matrix(construct::skewa(&a.vector(0, None)?).map_err(arg_err(a.vals[0].1))?)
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
            Value::Matrix(construct::r2t(&a.square(0, &[2, 3])?))
        }
        "t2r" => {
            a.count(&[1])?;
            Value::Matrix(construct::t2r(&a.square(0, &[3, 4])?).map_err(mat_err(span))?)
        }
        "expm" | "trexp" | "trexp2" => {
            a.count(&[1])?;
            let m = match &a.vals[0].0 {
                Value::Scalar(t) if name == "trexp2" => {
                    return Ok(Value::Matrix(construct::exp_so2(t)))
                }
                Value::Scalar(_) | Value::Matrix(_)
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
            Value::Matrix(expm_structured(&m).ok_or_else(|| ScriptError {
                line: a.vals[0].1.line,
                col: a.vals[0].1.col,
                message: "symbolic expm needs a skew-symmetric (so(2), so(3)) or augmented skew (se(2), se(3)) matrix".into(),
            })?)
        }
        "Quaternion" | "UnitQuaternion" => {
            let q = match a.vals.len() {
                1 => match &a.vals[0].0 {
                    Value::Quat(q) => q.clone(),
                    Value::Matrix(m) if m.shape() == (3, 3) || m.shape() == (4, 4) => {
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
            Value::Quat(q)
        }
        "conj" => {
            a.count(&[1])?;
            match &a.vals[0].0 {
                Value::Quat(q) => Value::Quat(q.conj()),
                v => v.clone(),
            }
        }
        "q2r" => {
            a.count(&[1])?;
            match &a.vals[0].0 {
                Value::Quat(q) => Value::Matrix(q.to_rotation()),
                _ => return err(a.vals[0].1, "q2r needs a quaternion"),
            }
        }
        "inv" => {
            a.count(&[1])?;
            match &a.vals[0].0 {
                Value::Quat(q) => Value::Quat(q.inverse()),
                Value::Scalar(x) if !x.is_zero() => Value::Scalar(x.recip()),
                Value::Scalar(_) => return err(a.vals[0].1, "inv of 0"),
                _ => Value::from_matrix(a.matrix(0)?.inverse().map_err(mat_err(a.vals[0].1))?),
            }
        }
        "det" | "trace" => {
            a.count(&[1])?;
            let m = a.matrix(0)?;
            let r = if name == "det" { m.det() } else { m.trace() };
            Value::Scalar(r.map_err(mat_err(a.vals[0].1))?)
        }
        "transpose" => {
            a.count(&[1])?;
            Value::from_matrix(a.matrix(0)?.transpose())
        }
        "norm" => {
            a.count(&[1])?;
            let v = a.vector(0, None)?;
            Value::Scalar(Expr::add(v.iter().map(|x| x.powi(2)).collect()).sqrt())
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
                Value::Scalar(Expr::add(x.iter().zip(&y).map(|(p, q)| p * q).collect()))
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
            let dim = |i: usize| -> Result<usize, ScriptError> {
                match a.scalar(i)?.as_num() {
                    Some(r) if r.is_integer() && r.numer() >= 0 && r.numer() <= 64 => {
                        Ok(r.numer() as usize)
                    }
                    _ => err(a.vals[i].1, format!("{name} needs a size from 0 to 64")),
                }
            };
            let (r, c) = match a.vals.len() {
                0 => (1, 1),
                1 => (dim(0)?, dim(0)?),
                _ => (dim(0)?, dim(1)?),
            };
            Value::from_matrix(match name {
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
        _ => return err(span, format!("unknown function '{name}'")),
    };
    Ok(out)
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

/// Adds one assumption written as text: `NAME in (LO, HI)` (either end may be `[`/`]`
/// for closed), `NAME > E`, `NAME >= E`, `NAME < E`, `NAME <= E`, or a side relation
/// `LHS = RHS` such as `s^2 + x^2 + y^2 + z^2 = 1`. Ends are constant expressions (`-pi/2`).
///
/// ```
/// use pose_sym::{assume::Assumptions, script::parse_assumption, Expr};
/// let mut a = Assumptions::new();
/// parse_assumption("p in (-pi/2, pi/2)", &mut a).unwrap();
/// assert!(a.bound(&Expr::sym("p").cos()).is_positive());
/// assert!(parse_assumption("p in (1, 2", &mut a).is_err());
/// ```
pub fn parse_assumption(text: &str, into: &mut Assumptions) -> Result<(), String> {
    let t = text.trim();
    let constant = |src: &str| -> Result<Expr, String> {
        let mut s = Session::new();
        let prog = parse(src).map_err(|e| format!("in '{src}': {}", e.message))?;
        let [Stmt {
            kind: StmtKind::Expr(e),
            ..
        }] = prog.as_slice()
        else {
            return Err(format!("'{src}' is not an expression"));
        };
        match s.eval(e).map_err(|e| e.message)? {
            Value::Scalar(x) if x.free_symbols().is_empty() => Ok(x),
            _ => Err(format!("'{src}' must be a constant such as -pi/2")),
        }
    };
    let name_ok = |n: &str| {
        !n.is_empty()
            && n.chars().all(|c| c.is_alphanumeric() || c == '_')
            && !n.starts_with(|c: char| c.is_ascii_digit())
    };
    if let Some((name, range)) = t.split_once(" in ") {
        let name = name.trim();
        if !name_ok(name) {
            return Err(format!("'{name}' is not a symbol name"));
        }
        let r = range.trim();
        let (open_lo, open_hi) = match (r.chars().next(), r.chars().last()) {
            (Some(a @ ('(' | '[')), Some(b @ (')' | ']'))) if r.len() >= 2 => (a == '(', b == ')'),
            _ => {
                return Err(format!(
                    "'{r}' is not an interval: write (lo, hi), [lo, hi], (lo, hi] or [lo, hi)"
                ))
            }
        };
        let inner = &r[1..r.len() - 1];
        let Some((lo, hi)) = inner.split_once(',') else {
            return Err(format!("'{r}' needs two ends separated by a comma"));
        };
        let (lo, hi) = (constant(lo)?, constant(hi)?);
        if !into.assume_interval(name, &lo, open_lo, &hi, open_hi) {
            return Err(format!("the ends of '{r}' are not numbers"));
        }
        return Ok(());
    }
    for op in [">=", "<=", ">", "<"] {
        if let Some((name, bound)) = t.split_once(op) {
            let name = name.trim();
            if !name_ok(name) {
                return Err(format!("'{name}' is not a symbol name"));
            }
            let b = constant(bound)?;
            let ok = match op {
                ">" => into.assume_lower(name, &b, true),
                ">=" => into.assume_lower(name, &b, false),
                "<" => into.assume_upper(name, &b, true),
                _ => into.assume_upper(name, &b, false),
            };
            return if ok {
                Ok(())
            } else {
                Err(format!("'{bound}' is not a number"))
            };
        }
    }
    let eq = t.replace("==", "=");
    if let Some((l, r)) = eq.split_once('=') {
        let side = |src: &str| -> Result<Expr, String> {
            let mut s = Session::new();
            let prog = parse(src).map_err(|e| format!("in '{}': {}", src.trim(), e.message))?;
            let [Stmt {
                kind: StmtKind::Expr(e),
                ..
            }] = prog.as_slice()
            else {
                return Err(format!("'{}' is not an expression", src.trim()));
            };
            match s.eval(e).map_err(|e| e.message)? {
                Value::Scalar(x) => Ok(x),
                _ => Err(format!("'{}' must be a scalar", src.trim())),
            }
        };
        into.assume_relation(side(l)?, side(r)?);
        return Ok(());
    }
    Err(format!(
        "cannot read the assumption '{t}': write 'x in (lo, hi)', 'x > 0' or an equation 'a = b'"
    ))
}
