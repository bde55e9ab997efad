//! Symbolic values in the one evaluator: how a number meets a symbol, and the Symbolic Math
//! Toolbox functions people reach for (`subs`, `diff`, `jacobian`, `double`, `expand`,
//! `taylor`, `latex`, `char`, `simplify`, `assume`, `rustcode`).
//!
//! A value is numeric or symbolic by itself, not by the statement it is in: an operator or a
//! function with a symbolic operand lifts the numeric ones exactly (each double's shortest
//! decimal as a rational) and computes with pose-sym; `subs` of numbers folds a result back to
//! a number.

use super::value::Value;
use super::{err, Error, Session, R};
use nalgebra::DMatrix;
use pose_sym::calculus;
use pose_sym::expr::Expr;
use pose_sym::lang::ast::Span;
use pose_sym::rational::Rat;
use pose_sym::symbolic::{self as sy, SymValue};
use pose_sym::{Matrix, Symbol};
use std::collections::BTreeMap;

/// The functions whose symbolic side is the session's own (they take numbers too).
pub(super) const SESSION_FUNCTIONS: &[&str] = &[
    "simplify",
    "subs",
    "diff",
    "jacobian",
    "double",
    "expand",
    "taylor",
    "latex",
    "char",
    "rustcode",
    "assume",
    "assumeAlso",
    "sym",
    "disp",
    "display",
    "size",
    "numel",
    "length",
    "isempty",
    "class",
];

/// The most elements of a numeric matrix that meets a symbol (each becomes an exact number).
pub(super) const MAX_LIFTED: usize = 10_000;

/// The most entries one `simplify` takes.
pub(super) const MAX_SIMPLIFIED: usize = 1000;

/// The classes whose objects over symbols this module makes (marked symbolic matrices).
pub(super) const SYMBOLIC_CLASSES: &[&str] = &["SO2", "SE2", "SO3", "SE3"];

/// Whether `name` is one of the functions this module answers for every argument kind.
pub(super) fn is_session_function(name: &str) -> bool {
    SESSION_FUNCTIONS.contains(&name)
}

pub(super) fn sym_err(e: sy::SymError) -> Error {
    Error {
        line: e.line,
        col: e.col,
        message: e.message,
    }
}

/// A double as an exact rational: its shortest decimal (0.3 is 3/10).
pub(super) fn exact_number(x: f64) -> Result<Expr, String> {
    if !x.is_finite() {
        return Err(format!("{x} has no exact symbolic form"));
    }
    // The shortest decimal that reads back as x, exactly (up to 38 digits of numerator and
    // denominator).
    format!("{x}").parse::<Rat>().map(Expr::num).map_err(|_| {
        format!("{x:e} is beyond the exact numbers (at most 38 digits above and below the fraction bar)")
    })
}

/// A numeric matrix as exact symbolic numbers, or which element has none.
pub(super) fn exact(m: &DMatrix<f64>) -> Result<SymValue, String> {
    let mut entries = Vec::with_capacity(m.len());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            entries.push(exact_number(m[(i, j)]).map_err(|e| {
                if m.len() == 1 {
                    e
                } else {
                    format!("element ({}, {}): {e}", i + 1, j + 1)
                }
            })?);
        }
    }
    Ok(SymValue::from_matrix(Matrix::new(
        m.nrows(),
        m.ncols(),
        entries,
    )))
}

/// A value as a symbolic one, where it has a symbolic form.
pub(super) fn lift(v: &Value, s: Span) -> R<SymValue> {
    match v {
        Value::Sym(x) => Ok(x.clone()),
        Value::Str(t) => Ok(SymValue::Str(t.clone())),
        Value::Num(m) if m.len() > MAX_LIFTED => err(
            s,
            format!(
                "a numeric matrix of {} elements is too large to combine with symbols (at most {MAX_LIFTED})",
                m.len()
            ),
        ),
        Value::Num(m) => exact(m).map_err(|message| Error {
            line: s.line,
            col: s.col,
            message,
        }),
        Value::Quat(q) => {
            let e: Result<Vec<Expr>, String> = q.iter().map(|x| exact_number(*x)).collect();
            let e = e.map_err(|m| Error {
                line: s.line,
                col: s.col,
                message: format!("the quaternion has no exact form: {m}"),
            })?;
            Ok(SymValue::Quat(pose_sym::quat::Quaternion::new(
                e[0].clone(),
                e[1].clone(),
                e[2].clone(),
                e[3].clone(),
            )))
        }
        Value::Pose(p) => lift(&Value::Num(p.m().into()), s),
        Value::Array(a) => err(
            s,
            format!(
                "a {} of {} cannot be combined with symbols: index one first, R(1)",
                a.type_name(),
                a.len()
            ),
        ),
        other => err(
            s,
            format!(
                "a {} cannot be combined with symbols: use its matrix (T.T, q.R)",
                other.type_name()
            ),
        ),
    }
}

/// The numbers of a symbolic value without symbols (`None` if it has any, or is a string).
pub(super) fn constant(v: &SymValue) -> Option<DMatrix<f64>> {
    let m = v.to_matrix()?;
    let env = BTreeMap::new();
    let mut out = DMatrix::zeros(m.rows(), m.cols());
    for i in 0..m.rows() {
        for j in 0..m.cols() {
            out[(i, j)] = pose_sym::eval::eval(m.entry(i, j), &env).ok()?;
        }
    }
    Some(out)
}

fn names(v: &SymValue) -> String {
    v.free_symbols()
        .iter()
        .map(|s| s.name().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The error for a symbolic value where a number is needed.
pub(super) fn needs_numbers<T>(s: Span, what: &str, v: &SymValue) -> R<T> {
    let n = names(v);
    let first = n.split(", ").next().unwrap_or("x").to_string();
    err(
        s,
        format!(
            "{what} needs numbers, but this holds the symbols {n}: substitute values first, e.g. subs(expr, {first}, 0.5)"
        ),
    )
}

/// The symbols of an argument such as `x`, `[x y z]` or `th`.
fn symbols_of(v: &Value, s: Span, what: &str) -> R<Vec<Symbol>> {
    let Value::Sym(x) = v else {
        return err(s, format!("{what} must be symbols (made by syms)"));
    };
    let Some(m) = x.to_matrix() else {
        return err(s, format!("{what} must be symbols (made by syms)"));
    };
    m.entries()
        .iter()
        .map(|e| match e.node() {
            pose_sym::Node::Sym(sym) => Ok(sym.clone()),
            _ => err(
                s,
                format!("{what} must be symbols, but '{e}' is an expression"),
            ),
        })
        .collect()
}

impl Session {
    /// A binary operator with a symbolic operand.
    pub(super) fn sym_binary(
        &self,
        op: pose_sym::lang::ast::BinOp,
        x: &Value,
        y: &Value,
        s: Span,
    ) -> R<Value> {
        let (a, b) = (lift(x, s)?, lift(y, s)?);
        sy::binary(op, &a, &b, s).map(Value::Sym).map_err(sym_err)
    }

    /// Simplifies under the session's assumptions, remembering the report for
    /// `pose simplify --json`.
    pub(super) fn simplify_sym(&mut self, v: &SymValue) -> SymValue {
        let s = pose_sym::simplify::Simplifier::with_assumptions(self.assumptions.clone());
        let (out, report) = match v {
            SymValue::Scalar(e) => {
                let r = s.simplify_all(std::slice::from_ref(e));
                (SymValue::Scalar(r.exprs[0].clone()), r.report)
            }
            SymValue::Matrix(m) => {
                let r = s.simplify_matrix(m);
                (SymValue::Matrix(r.matrix), r.report)
            }
            SymValue::Quat(q) => {
                let r = s.simplify_all(&q.to_vec());
                let e = r.exprs;
                (
                    SymValue::Quat(pose_sym::quat::Quaternion::new(
                        e[0].clone(),
                        e[1].clone(),
                        e[2].clone(),
                        e[3].clone(),
                    )),
                    r.report,
                )
            }
            SymValue::Str(_) => (v.clone(), Default::default()),
        };
        self.last_simplified = Some((out.clone(), report));
        out
    }

    /// A function called with a symbolic argument, or one of the session's symbolic
    /// functions.
    pub(super) fn sym_call(
        &mut self,
        name: &str,
        vals: Vec<(Value, Span)>,
        s: Span,
        nargout: usize,
    ) -> R<Value> {
        if is_session_function(name) {
            return self.session_function(name, vals, s, nargout);
        }
        if SYMBOLIC_CLASSES.contains(&name) {
            return self.sym_object(name, &vals, s);
        }
        let mut args = Vec::with_capacity(vals.len());
        for (v, sp) in &vals {
            args.push((lift(v, *sp)?, *sp));
        }
        if let Some(v) = sy::call(name, &args, s).map_err(sym_err)? {
            return Ok(Value::Sym(v));
        }
        // No symbolic side: a symbolic value without symbols is a number.
        let mut nums = Vec::with_capacity(vals.len());
        for ((v, sp), (x, _)) in vals.into_iter().zip(&args) {
            nums.push(match v {
                Value::Sym(_) => match constant(x) {
                    Some(m) => (Value::Num(m.into()), sp),
                    None => return needs_numbers(sp, &format!("'{name}'"), x),
                },
                v => (v, sp),
            });
        }
        self.call_values(name, nums, s, nargout)
    }

    fn session_function(
        &mut self,
        name: &str,
        vals: Vec<(Value, Span)>,
        s: Span,
        nargout: usize,
    ) -> R<Value> {
        let arity = |ok: &[usize]| -> R<()> {
            if ok.contains(&vals.len()) {
                Ok(())
            } else {
                let want: Vec<String> = ok.iter().map(usize::to_string).collect();
                err(
                    s,
                    format!(
                        "{name} takes {} argument(s), got {}",
                        want.join(" or "),
                        vals.len()
                    ),
                )
            }
        };
        let sym_at = |i: usize| -> R<SymValue> { lift(&vals[i].0, vals[i].1) };
        match name {
            "sym" => {
                arity(&[1, 2])?;
                match &vals[0].0 {
                    Value::Str(n) => {
                        let n = self.symbol_name(n, vals[0].1)?;
                        if vals.len() == 2 {
                            self.assume_word(&n, &vals[1].0, vals[1].1)?;
                        }
                        Ok(Value::Sym(SymValue::Scalar(Expr::sym(&n))))
                    }
                    v => Ok(Value::Sym(lift(v, vals[0].1)?)),
                }
            }
            "simplify" => {
                arity(&[1])?;
                match &vals[0].0 {
                    Value::Sym(v) if v.to_matrix().is_some_and(|m| m.entries().len() > MAX_SIMPLIFIED) => err(
                        vals[0].1,
                        format!("simplify takes at most {MAX_SIMPLIFIED} entries at once: simplify parts of it"),
                    ),
                    Value::Sym(v) => {
                        let out = self.simplify_sym(v);
                        Ok(Value::Sym(out))
                    }
                    // A numeric value is already as simple as it gets.
                    v => Ok(v.clone()),
                }
            }
            "double" => {
                arity(&[1])?;
                match &vals[0].0 {
                    Value::Sym(v) => match constant(v) {
                        Some(m) => Ok(Value::Num(m.into())),
                        None => needs_numbers(vals[0].1, "double", v),
                    },
                    Value::Num(m) => Ok(Value::Num(m.clone())),
                    other => err(
                        vals[0].1,
                        format!("double of a {} is not defined", other.type_name()),
                    ),
                }
            }
            "subs" => self.subs(&vals, s),
            "diff" => self.diff(&vals, s),
            "jacobian" => {
                arity(&[1, 2])?;
                let f = sym_at(0)?;
                let Some(fm) = f
                    .to_matrix()
                    .filter(|m| m.is_vector() || m.shape() == (1, 1))
                else {
                    return err(
                        vals[0].1,
                        "jacobian needs a scalar or a vector of expressions",
                    );
                };
                let xs = match vals.get(1) {
                    Some((v, sp)) => symbols_of(v, *sp, "jacobian's second argument")?,
                    None => f.free_symbols().into_iter().collect(),
                };
                let n = fm.entries().len();
                let mut d = Vec::with_capacity(n * xs.len());
                for e in fm.entries() {
                    for x in &xs {
                        d.push(calculus::diff(e, x));
                    }
                }
                Ok(Value::Sym(SymValue::from_matrix(Matrix::new(
                    n,
                    xs.len(),
                    d,
                ))))
            }
            "expand" => {
                arity(&[1])?;
                Ok(Value::Sym(sym_at(0)?.map(calculus::expand)))
            }
            "taylor" => self.taylor(&vals, s),
            "latex" | "char" => {
                arity(&[1])?;
                let v = sym_at(0)?;
                Ok(Value::Str(if name == "latex" {
                    v.latex()
                } else {
                    v.one_line()
                }))
            }
            "rustcode" => {
                arity(&[1])?;
                let v = sym_at(0)?;
                let Some(m) = v.to_matrix() else {
                    return err(vals[0].1, "rustcode needs an expression, not a string");
                };
                let text = pose_sym::codegen::expression_source("f", m.entries());
                Ok(Value::Str(text))
            }
            "assume" | "assumeAlso" => {
                arity(&[1, 2])?;
                let v = sym_at(0)?;
                if vals.len() == 2 {
                    for x in symbols_of(&vals[0].0, vals[0].1, "assume's first argument")? {
                        if name == "assume" {
                            self.assumptions.forget(x.name());
                        }
                        self.assume_word(x.name(), &vals[1].0, vals[1].1)?;
                    }
                    return Ok(Value::Nothing);
                }
                let SymValue::Scalar(e) = &v else {
                    return err(vals[0].1, "assume takes one condition such as x > 0");
                };
                if name == "assume" {
                    for x in e.free_symbols() {
                        self.assumptions.forget(x.name());
                    }
                }
                self.assumptions.assume_fact(e).map_err(|m| Error {
                    line: vals[0].1.line,
                    col: vals[0].1.col,
                    message: m,
                })?;
                if let Some((n, _)) = self.assumptions.contradiction() {
                    return err(
                        vals[0].1,
                        format!("{name}: the assumptions on {n} leave no value: they contradict each other"),
                    );
                }
                Ok(Value::Nothing)
            }
            "disp" | "display" => {
                arity(&[1])?;
                let text = match &vals[0].0 {
                    Value::Str(t) => t.clone(),
                    v => v.display(),
                };
                self.out.push_str(&text);
                self.out.push('\n');
                Ok(Value::Nothing)
            }
            "class" => {
                arity(&[1])?;
                Ok(Value::Str(
                    match &vals[0].0 {
                        Value::Sym(_) => "sym",
                        Value::Num(m) if m.is_logical() => "logical",
                        Value::Num(_) => "double",
                        Value::Str(_) => "char",
                        Value::Func(_) => "function_handle",
                        other => other.type_name(),
                    }
                    .into(),
                ))
            }
            // The shape functions: a symbolic value's shape, else the numeric builtin's.
            _ => {
                let shape = |v: &Value| match v {
                    Value::Sym(x) => x.to_matrix().map(|m| m.shape()),
                    _ => None,
                };
                match vals.first().and_then(|(v, _)| shape(v)) {
                    Some((r, c)) if vals.len() == 1 => {
                        let n = (r * c) as f64;
                        Ok(match name {
                            "size" if nargout >= 2 => Value::List(vec![
                                super::value::scalar(r as f64),
                                super::value::scalar(c as f64),
                            ]),
                            "size" => super::value::rows(1, 2, &[r as f64, c as f64]),
                            "numel" => super::value::scalar(n),
                            "length" => {
                                super::value::scalar(if n == 0.0 { 0.0 } else { r.max(c) as f64 })
                            }
                            _ => super::value::yes(n == 0.0),
                        })
                    }
                    _ => self.call_values(name, vals, s, nargout),
                }
            }
        }
    }

    /// `subs(f)`, `subs(f, old, new)`: symbols replaced by values (numbers or expressions),
    /// elementwise for vectors of symbols; a result without symbols is a number again.
    fn subs(&mut self, vals: &[(Value, Span)], s: Span) -> R<Value> {
        let f = match vals.first() {
            Some((v, sp)) => lift(v, *sp)?,
            None => return err(s, "subs needs an expression: subs(f, x, 1)"),
        };
        let mut map: BTreeMap<Symbol, Expr> = BTreeMap::new();
        match vals.len() {
            1 => {
                // subs(f): every symbol that names a variable holding a number or expression.
                for x in f.free_symbols() {
                    match self.vars.get(x.name()) {
                        Some(Value::Sym(SymValue::Scalar(e))) if *e == Expr::symbol(&x) => {}
                        Some(v @ (Value::Num(_) | Value::Sym(_))) => {
                            let SymValue::Scalar(e) = lift(v, s)? else {
                                return err(s, format!("subs: '{}' holds a matrix", x.name()));
                            };
                            map.insert(x, e);
                        }
                        _ => {}
                    }
                }
            }
            3 => {
                let olds = symbols_of(&vals[1].0, vals[1].1, "subs' second argument")?;
                let new = lift(&vals[2].0, vals[2].1)?;
                let Some(nm) = new.to_matrix() else {
                    return err(vals[2].1, "subs needs values, not a string");
                };
                let news: Vec<Expr> = if nm.entries().len() == olds.len() {
                    nm.entries().to_vec()
                } else if olds.len() == 1 && nm.shape() == (1, 1) {
                    vec![nm.entry(0, 0).clone()]
                } else {
                    return err(
                        vals[2].1,
                        format!(
                            "subs: {} symbols but {} values",
                            olds.len(),
                            nm.entries().len()
                        ),
                    );
                };
                map.extend(olds.into_iter().zip(news));
            }
            n => {
                return err(
                    s,
                    format!("subs takes (f), or (f, old, new), got {n} arguments"),
                )
            }
        }
        let out = f.map(|e| e.subs(&map));
        Ok(self.fold(out))
    }

    /// A symbolic value with no symbols left as a number (outside `pose simplify`, whose
    /// numbers stay exact).
    pub(super) fn fold(&self, v: SymValue) -> Value {
        if !self.exact && v.free_symbols().is_empty() {
            if let Some(m) = constant(&v) {
                return Value::Num(m.into());
            }
        }
        Value::Sym(v)
    }

    /// `diff(f)`, `diff(f, x)`, `diff(f, x, n)`; on numbers, MATLAB's differences.
    fn diff(&mut self, vals: &[(Value, Span)], s: Span) -> R<Value> {
        let Some((first, fs)) = vals.first() else {
            return err(s, "diff needs an expression: diff(f, x)");
        };
        if let Value::Num(m) = first {
            if vals.len() != 1 {
                return err(
                    s,
                    "diff of numbers takes one argument (the differences of a vector)",
                );
            }
            let v: Vec<f64> = m.iter().copied().collect();
            let d: Vec<f64> = v.windows(2).map(|w| w[1] - w[0]).collect();
            let (r, c) = if m.nrows() == 1 {
                (1, d.len())
            } else {
                (d.len(), 1)
            };
            return Ok(Value::Num(DMatrix::from_vec(r, c, d).into()));
        }
        let f = lift(first, *fs)?;
        let mut order = 1usize;
        let mut var: Option<Symbol> = None;
        for (v, sp) in &vals[1..] {
            match v {
                Value::Num(m) if m.len() == 1 && m[0].fract() == 0.0 && m[0] >= 0.0 => {
                    if m[0] > 64.0 {
                        return err(*sp, "diff: the order can be at most 64");
                    }
                    order = m[0] as usize;
                }
                _ => {
                    let x = symbols_of(v, *sp, "diff's variable")?;
                    if x.len() != 1 || var.is_some() {
                        return err(*sp, "diff takes one variable: diff(f, x) or diff(f, x, n)");
                    }
                    var = x.into_iter().next();
                }
            }
        }
        let x = match var {
            Some(x) => x,
            None => {
                let fsyms = f.free_symbols();
                match fsyms.len() {
                    0 => Symbol::new("x"),
                    1 => fsyms.into_iter().next().expect("one symbol"),
                    _ => {
                        return err(
                            s,
                            format!(
                                "diff: {} has the symbols {}: say which, diff(f, x)",
                                "the expression",
                                names(&f)
                            ),
                        )
                    }
                }
            }
        };
        let mut out = f;
        for _ in 0..order {
            out = out.map(|e| calculus::diff(e, &x));
        }
        Ok(Value::Sym(out))
    }

    /// `taylor(f, x)`, `taylor(f, x, a)`, with `'Order', n` (default 6, as MATLAB's).
    fn taylor(&mut self, vals: &[(Value, Span)], s: Span) -> R<Value> {
        let mut pos = Vec::new();
        let mut order = 6usize;
        let mut i = 0;
        while i < vals.len() {
            match &vals[i].0 {
                Value::Str(k) if k.eq_ignore_ascii_case("order") => {
                    // A number, or an exact one (in `pose simplify` every number is exact).
                    let n = match vals.get(i + 1) {
                        Some((Value::Num(m), sp)) if m.len() == 1 => Some((m[0], *sp)),
                        Some((Value::Sym(SymValue::Scalar(e)), sp)) => {
                            e.as_num().map(|r| (r.to_f64(), *sp))
                        }
                        _ => None,
                    };
                    let Some((n, sp)) = n else {
                        return err(vals[i].1, "'Order' needs a positive integer after it");
                    };
                    if n.fract() != 0.0 || !(1.0..=64.0).contains(&n) {
                        return err(sp, "'Order' must be an integer from 1 to 64");
                    }
                    order = n as usize;
                    i += 2;
                }
                Value::Str(k) => {
                    return err(
                        vals[i].1,
                        format!("taylor does not take the option '{k}' (it takes 'Order', n)"),
                    )
                }
                _ => {
                    pos.push(&vals[i]);
                    i += 1;
                }
            }
        }
        let Some((fv, fs)) = pos.first() else {
            return err(s, "taylor needs an expression: taylor(f, x, 'Order', 3)");
        };
        let f = lift(fv, *fs)?;
        let x = match pos.get(1) {
            Some((v, sp)) => {
                let xs = symbols_of(v, *sp, "taylor's variable")?;
                if xs.len() != 1 {
                    return err(*sp, "taylor takes one variable");
                }
                xs[0].clone()
            }
            None => match f.free_symbols().into_iter().next() {
                Some(x) if f.free_symbols().len() == 1 => x,
                _ => return err(s, "taylor: say which variable, taylor(f, x)"),
            },
        };
        let at = match pos.get(2) {
            Some((v, sp)) => match lift(v, *sp)? {
                SymValue::Scalar(e) => e,
                _ => return err(*sp, "taylor's expansion point must be a scalar"),
            },
            None => Expr::zero(),
        };
        if pos.len() > 3 {
            return err(pos[3].1, "taylor takes (f, x, a) and 'Order', n");
        }
        let failed = std::cell::RefCell::new(None);
        let t = f.map(|e| match pose_sym::series::taylor(e, &x, &at, order) {
            Ok(t) => t,
            Err(m) => {
                failed.borrow_mut().get_or_insert(m);
                e.clone()
            }
        });
        let failed = failed.into_inner();
        match failed {
            Some(m) => err(s, format!("taylor: {m}")),
            None => Ok(Value::Sym(t)),
        }
    }

    /// A name for a new symbol, checked.
    pub(super) fn symbol_name(&self, n: &str, s: Span) -> R<String> {
        let ok = n.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if ok {
            Ok(n.to_string())
        } else {
            err(s, format!("'{n}' is not a valid symbol name"))
        }
    }

    /// `'real'`, `'positive'` for a symbol (from `syms x positive`, `sym('x', 'positive')`,
    /// `assume(x, 'positive')`).
    pub(super) fn assume_word(&mut self, n: &str, w: &Value, s: Span) -> R<()> {
        match w {
            Value::Str(k) if k == "real" => Ok(()),
            // MATLAB's assume(x, 'clear') and syms x clear: nothing assumed about x.
            Value::Str(k) if k == "clear" => {
                self.assumptions.forget(n);
                Ok(())
            }
            Value::Str(k) if k == "positive" => {
                self.assumptions.assume_positive(n);
                Ok(())
            }
            Value::Str(k) => err(
                s,
                format!(
                    "unknown assumption '{k}': use 'real', 'positive' or 'clear', or assume(x > 0)"
                ),
            ),
            _ => err(s, "the assumption must be 'real', 'positive' or 'clear'"),
        }
    }
}

/// The classic function a static constructor stands for: `SE3.rpy` is `rpy2tr`.
fn classic_of(class: &str, method: &str) -> Option<&'static str> {
    let rigid = class == "SE3";
    Some(match (method, rigid) {
        ("Rx", false) => "rotx",
        ("Ry", false) => "roty",
        ("Rz", false) => "rotz",
        ("Rx", true) => "trotx",
        ("Ry", true) => "troty",
        ("Rz", true) => "trotz",
        ("rpy", false) => "rpy2r",
        ("rpy", true) => "rpy2tr",
        ("eul", false) => "eul2r",
        ("eul", true) => "eul2tr",
        ("angvec", false) => "angvec2r",
        ("angvec", true) => "angvec2tr",
        ("oa", false) => "oa2r",
        ("oa", true) => "oa2tr",
        ("exp", _) => "trexp",
        _ => return None,
    })
}

impl Session {
    /// `SO2`, `SE2`, `SO3`, `SE3` of symbols: the matrix, marked as the rotation or rigid
    /// transform it is, so that products stay one and `inv` is Eq. 2.25.
    pub(super) fn sym_object(&mut self, class: &str, vals: &[(Value, Span)], s: Span) -> R<Value> {
        use pose_sym::matrix::Kind;
        let mut args = Vec::with_capacity(vals.len());
        for (v, sp) in vals {
            args.push((lift(v, *sp)?, *sp));
        }
        let call = |name: &str, args: &[(SymValue, Span)]| -> R<SymValue> {
            sy::call(name, args, s)
                .map_err(sym_err)?
                .ok_or_else(|| Error {
                    line: s.line,
                    col: s.col,
                    message: format!("{name} has no symbolic form"),
                })
        };
        let shape = args
            .first()
            .and_then(|(v, _)| v.to_matrix())
            .map(|m| m.shape());
        let m = match (class, args.len(), shape) {
            ("SO2", 1, Some((1, 1))) => call("rot2", &args)?,
            ("SO2", 1, Some((2, 2))) | ("SO3", 1, Some((3, 3))) => args[0].0.clone(),
            ("SO3", 1, Some((4, 4))) => call("t2r", &args)?,
            ("SE2", 1, Some((3, 3))) | ("SE3", 1, Some((4, 4))) => args[0].0.clone(),
            ("SE2", 1, Some((2, 2))) | ("SE3", 1, Some((3, 3))) => call("r2t", &args)?,
            ("SE2", 1, Some((1, 1))) => call("trot2", &args)?,
            ("SE2", 2 | 3, _) => {
                let t = call("transl2", &args[..2])?;
                let r = match args.get(2) {
                    Some(th) => call("trot2", std::slice::from_ref(th))?,
                    None => SymValue::Matrix(Matrix::identity(3)),
                };
                sy::binary(pose_sym::lang::ast::BinOp::Mul, &t, &r, s).map_err(sym_err)?
            }
            ("SE3", 3, _) => call("transl", &args)?,
            ("SE3", 2, Some((3, 3))) => {
                let r = args[0].0.to_matrix().expect("a matrix");
                let t = args[1].0.to_matrix().filter(|t| t.entries().len() == 3);
                let Some(t) = t else {
                    return err(args[1].1, "SE3(R, t) needs a 3-vector t");
                };
                SymValue::Matrix(Matrix::homogeneous(
                    &r,
                    &Matrix::column(t.entries().to_vec()),
                ))
            }
            _ => {
                return err(
                    s,
                    format!("{class} of symbols takes the forms of its numbers (help {class})"),
                )
            }
        };
        let Some(mat) = m.to_matrix() else {
            return err(s, format!("{class} needs a matrix"));
        };
        let (n, rigid) = match class {
            "SO2" => (2, false),
            "SE2" => (3, true),
            "SO3" => (3, false),
            _ => (4, true),
        };
        if mat.shape() != (n, n) {
            return err(
                s,
                format!(
                    "{class} needs a {n}x{n} matrix, got {}x{}",
                    mat.rows(),
                    mat.cols()
                ),
            );
        }
        let kind = if rigid { Kind::Rigid } else { Kind::Rotation };
        Ok(Value::Sym(SymValue::Matrix(mat.with_kind(kind))))
    }

    /// `SO3.Rx(theta)`, `SE3.rpy(r, p, y)` … of symbols: the classic function's symbolic side.
    pub(super) fn sym_static(
        &mut self,
        class: &str,
        method: &str,
        vals: Vec<(Value, Span)>,
        s: Span,
    ) -> R<Value> {
        let Some(f) = classic_of(class, method).filter(|_| class == "SO3" || class == "SE3") else {
            return err(
                s,
                format!("{class}.{method} takes numbers only: substitute values first"),
            );
        };
        let m = self.sym_call(f, vals, s, 1)?;
        self.sym_object(class, &[(m, s)], s)
    }

    /// A property or method of a symbolic rotation or transform: `.R`, `.t`, `.T`, `.inv`,
    /// `.torpy`, `.toeul`, `.SO3`, `.SE3`, `.double`.
    pub(super) fn sym_method(
        &mut self,
        v: &SymValue,
        name: &str,
        vals: Vec<(Value, Span)>,
        s: Span,
    ) -> R<Option<Value>> {
        use pose_sym::matrix::Kind;
        let Some(m) = v.to_matrix() else {
            return Ok(None);
        };
        let (r, c) = m.shape();
        let homogeneous = r == c && (r == 3 || r == 4) && m.kind() == Kind::Rigid;
        let mut args = vec![(Value::Sym(v.clone()), s)];
        args.extend(vals);
        let out = match name {
            "R" if homogeneous => self.sym_call("t2r", args, s, 1)?,
            "R" if m.kind() == Kind::Rotation => Value::Sym(v.clone()),
            "t" | "transl" if homogeneous => {
                let t = m.block(0, c - 1, r - 1, 1).map_err(|e| Error {
                    line: s.line,
                    col: s.col,
                    message: e.to_string(),
                })?;
                Value::Sym(SymValue::from_matrix(t))
            }
            "T" if homogeneous => Value::Sym(v.clone()),
            "T" if m.kind() == Kind::Rotation => self.sym_call("r2t", args, s, 1)?,
            "inv" => self.sym_call("inv", args, s, 1)?,
            "Ad" if homogeneous || m.kind() == Kind::Rotation => {
                // pose_sym::lie::adjoint of (R, t): [R, [t]×R; 0, R] for SE3.
                let n = if homogeneous { r - 1 } else { r };
                let rot = m.block(0, 0, n, n).expect("square");
                let t: Option<Vec<pose_sym::Expr>> =
                    homogeneous.then(|| (0..n).map(|i| m.entry(i, c - 1).clone()).collect());
                Value::Sym(SymValue::from_matrix(pose_sym::lie::adjoint(
                    &rot,
                    t.as_deref(),
                )))
            }
            "double" => self.session_function("double", args, s, 1)?,
            "torpy" => self.sym_call("tr2rpy", args, s, 1)?,
            "toeul" => self.sym_call("tr2eul", args, s, 1)?,
            "SO3" if (r, c) == (4, 4) => self.sym_object("SO3", &args, s)?,
            "SE3" if (r, c) == (3, 3) => self.sym_object("SE3", &args, s)?,
            _ => return Ok(None),
        };
        Ok(Some(out))
    }
}
