//! Numeric expressions: literals, names, operators, matrix literals, ranges and anonymous
//! functions (indexing and indexed assignment are `indexing.rs`).

use super::numeric::{no_nan_truth, truth};
use super::symbolic::{self as sym, constant, lift, sym_err};
use super::value::{scalar, yes, Lambda, Mat, Value};
use super::{err, idents, Session, R};
use nalgebra::DMatrix;
use pose_sym::lang::ast::{BinOp, Ex, ExKind, FunctionDef, Span, UnOp};
use pose_sym::symbolic::{self as sy, SymValue};
use pose_sym::{Expr, Matrix};
use std::collections::{BTreeMap, BTreeSet};
use std::rc::Rc;

/// Where the size of the dimension being indexed is kept while its index is evaluated (not
/// a name a script can write).
pub(super) const END: &str = " end";

/// Anonymous functions calling themselves stop at this depth.
const MAX_DEPTH: usize = 64;

impl Session {
    /// Evaluates an expression for one output.
    pub(super) fn eval(&mut self, e: &Ex) -> R<Value> {
        // One output wanted: a call with several gives its first, as MATLAB's.
        match self.eval_n(e, 1)? {
            Value::List(mut v) if !v.is_empty() => Ok(v.swap_remove(0)),
            Value::List(_) => err(e.span, "this call returns no value"),
            v => Ok(v),
        }
    }

    /// Evaluates an expression; a call at the top asks for `nargout` outputs (0 when the value
    /// is only displayed, as `tr2angvec(R)` alone prints a sentence).
    pub(super) fn eval_n(&mut self, e: &Ex, nargout: usize) -> R<Value> {
        match &e.kind {
            ExKind::Num(t) if self.exact => match t.parse::<pose_sym::Rat>() {
                Ok(r) => Ok(Value::Sym(SymValue::Scalar(Expr::num(r)))),
                Err(_) => err(e.span, format!("the number {t} is too large to be exact")),
            },
            ExKind::Num(t) => match t.parse::<f64>() {
                Ok(v) => Ok(scalar(v)),
                Err(_) => err(e.span, format!("'{t}' is not a number")),
            },
            ExKind::Str(s) => Ok(Value::Str(s.clone())),
            ExKind::Ident(n) => match self.vars.get(n) {
                Some(v) => Ok(v.clone()),
                None if self.exact && n == "pi" => Ok(Value::Sym(SymValue::Scalar(Expr::pi()))),
                // pose simplify: every name that is not a function is a real symbol.
                None if self.exact
                    && !self.functions.contains_key(n)
                    && super::registry::lookup(n).is_none() =>
                {
                    Ok(Value::Sym(SymValue::Scalar(Expr::sym(n))))
                }
                None => self.call(n, &[], e.span, nargout),
            },
            ExKind::End => match self.vars.get(END) {
                Some(v) => Ok(v.clone()),
                None => err(e.span, "'end' can only be used inside an index"),
            },
            ExKind::Colon => err(e.span, "':' can only be used inside an index"),
            ExKind::Unary(op, x) => {
                let v = self.eval(x)?;
                match (*op, v) {
                    (UnOp::Plus, v) => Ok(v),
                    (UnOp::Neg, Value::Num(m)) => Ok(Value::Num((-m.into_matrix()).into())),
                    (UnOp::Neg, Value::Sym(v)) => sy::scale(&v, &Expr::int(-1), e.span)
                        .map(Value::Sym)
                        .map_err(sym_err),
                    (UnOp::Not, Value::Sym(v)) => {
                        let zero = SymValue::Scalar(Expr::zero());
                        sy::binary(BinOp::Eq, &v, &zero, e.span)
                            .map(Value::Sym)
                            .map_err(sym_err)
                    }
                    (UnOp::Not, Value::Num(m)) => {
                        no_nan_truth(&m, "'~'", e.span)?;
                        Ok(Value::Num(Mat::mask(m.map(|a| {
                            if a == 0.0 {
                                1.0
                            } else {
                                0.0
                            }
                        }))))
                    }
                    (op, v) => err(
                        e.span,
                        format!("'{op}' is not defined for a {}", v.type_name()),
                    ),
                }
            }
            ExKind::Transpose(x) => match self.eval(x)? {
                Value::Num(m) => Ok(Value::Num(Mat::like(m.transpose(), &m))),
                // MATLAB's ' on complex values is the conjugate transpose.
                Value::Complex(m) => Ok(Value::Complex(m.adjoint())),
                Value::Sym(SymValue::Matrix(m)) => Ok(Value::Sym(SymValue::Matrix(m.transpose()))),
                v @ Value::Sym(SymValue::Scalar(_)) => Ok(v),
                v => err(e.span, format!("a {} cannot be transposed", v.type_name())),
            },
            ExKind::Binary(op, a, b) => {
                if matches!(op, BinOp::AndAnd | BinOp::OrOr) {
                    let x = self.truth(a)?;
                    if (*op == BinOp::AndAnd && !x) || (*op == BinOp::OrOr && x) {
                        return Ok(yes(x));
                    }
                    return Ok(yes(self.truth(b)?));
                }
                // A chain `a + b + c …` is a left spine: walked without recursion, so its
                // length is bounded by the parser's chain limit, not by the stack.
                let mut rights = vec![(*op, &**b, e.span)];
                let mut left = &**a;
                while let ExKind::Binary(o, l, r) = &left.kind {
                    if matches!(o, BinOp::AndAnd | BinOp::OrOr) {
                        break;
                    }
                    rights.push((*o, &**r, left.span));
                    left = &**l;
                }
                let mut acc = self.eval(left)?;
                for (o, r, at) in rights.into_iter().rev() {
                    let y = self.eval(r)?;
                    acc = self.binary(o, acc, y, at)?;
                }
                Ok(acc)
            }
            ExKind::Matrix(rows) => self.matrix_literal(rows),
            ExKind::Range(a, s, b) if self.exact => {
                let mut ends = Vec::new();
                for x in [Some(a), s.as_ref(), Some(b)].into_iter().flatten() {
                    ends.push((self.eval(x)?, x.span));
                }
                exact_range(&ends, e.span)
            }
            ExKind::Range(a, s, b) => {
                let start = self.scalar_of(a, "a range's start")?;
                let step = match s {
                    Some(s) => self.scalar_of(s, "a range's step")?,
                    None => 1.0,
                };
                let stop = self.scalar_of(b, "a range's end")?;
                range(start, step, stop, e.span)
            }
            ExKind::Lambda(params, body) => {
                let mut names = BTreeSet::new();
                idents(body, &mut names);
                let captured: BTreeMap<String, Value> = names
                    .into_iter()
                    .filter(|n| !params.contains(n))
                    .filter_map(|n| self.vars.get(&n).map(|v| (n, v.clone())))
                    .collect();
                Ok(Value::Func(Rc::new(Lambda {
                    params: params.clone(),
                    body: (**body).clone(),
                    captured,
                })))
            }
            ExKind::Field(obj, name) => {
                let o = self.eval(obj)?;
                self.property(&o, name, e.span)
            }
            ExKind::Call(f, args) => {
                if let ExKind::Field(obj, method) = &f.kind {
                    // A static constructor (SO3.Rx(0.3)) or a method (tw.T(2), q.plot()).
                    if let ExKind::Ident(class) = &obj.kind {
                        if !self.vars.contains_key(class) && super::objects::is_class(class) {
                            let vals = self.eval_args(args)?;
                            return self.static_call(class, method, vals, f.span);
                        }
                    }
                    let o = self.eval(obj)?;
                    if !args.is_empty() && !takes_arguments(&o, method) {
                        // A property indexed: T.R(2, 3), tw.S(4).
                        return match self.property(&o, method, f.span)? {
                            Value::Num(m) => self.index(&m, args, e.span),
                            Value::Sym(v) => self.index_sym(&v, args, e.span),
                            other => err(
                                e.span,
                                format!(
                                    "'.{method}' is a {}: it cannot be indexed",
                                    other.type_name()
                                ),
                            ),
                        };
                    }
                    let vals = self.eval_args(args)?;
                    return self.method(&o, method, vals, f.span);
                }
                let ExKind::Ident(name) = &f.kind else {
                    let v = self.eval(f)?;
                    return match v {
                        Value::Func(l) => {
                            let vals = self.eval_args(args)?;
                            self.apply(&l, vals, e.span)
                        }
                        Value::Num(m) => self.index(&m, args, e.span),
                        Value::Sym(v) => self.index_sym(&v, args, e.span),
                        Value::Array(a) => self.index_array(&a, args, e.span),
                        other => err(
                            f.span,
                            format!("a {} cannot be called or indexed", other.type_name()),
                        ),
                    };
                };
                match self.vars.get(name).cloned() {
                    Some(Value::Num(m)) => self.index(&m, args, e.span),
                    Some(Value::Sym(v)) => self.index_sym(&v, args, e.span),
                    Some(Value::Complex(m)) => self.index_complex(&m, args, e.span),
                    Some(Value::Array(a)) => self.index_array(&a, args, e.span),
                    Some(Value::Func(l)) => {
                        let vals = self.eval_args(args)?;
                        self.apply(&l, vals, e.span)
                    }
                    Some(other) => err(
                        f.span,
                        format!("'{name}' is a {}: it cannot be indexed", other.type_name()),
                    ),
                    None => self.call(name, args, f.span, nargout),
                }
            }
        }
    }

    fn scalar_of(&mut self, e: &Ex, what: &str) -> R<f64> {
        match self.eval(e)? {
            Value::Num(m) if m.len() == 1 => Ok(m[(0, 0)]),
            Value::Sym(v) => match constant(&v) {
                Some(m) if m.len() == 1 => Ok(m[(0, 0)]),
                _ => sym::needs_numbers(e.span, what, &v),
            },
            v => err(
                e.span,
                format!("{what} must be a number, not a {}", v.type_name()),
            ),
        }
    }

    pub(super) fn eval_args(&mut self, args: &[Ex]) -> R<Vec<(Value, Span)>> {
        args.iter()
            .map(|a| match a.kind {
                ExKind::Colon => Ok((Value::Str(":".into()), a.span)),
                _ => self.eval(a).map(|v| (v, a.span)),
            })
            .collect()
    }

    /// Calls an anonymous function: its captured variables and parameters only.
    pub(super) fn apply(&mut self, f: &Lambda, args: Vec<(Value, Span)>, s: Span) -> R<Value> {
        if args.len() != f.params.len() {
            return err(
                s,
                format!(
                    "this function takes {} argument{}, got {}",
                    f.params.len(),
                    if f.params.len() == 1 { "" } else { "s" },
                    args.len()
                ),
            );
        }
        if self.depth >= MAX_DEPTH {
            return err(
                s,
                "functions nested too deeply (a function calling itself?)",
            );
        }
        self.step(s)?;
        let mut scope = f.captured.clone();
        for (p, (v, _)) in f.params.iter().zip(args) {
            scope.insert(p.clone(), v);
        }
        let outer = std::mem::replace(&mut self.vars, scope.into());
        self.depth += 1;
        let r = self.eval(&f.body);
        self.depth -= 1;
        self.vars = outer;
        r
    }

    /// Calls a script's `function`: its inputs, `nargin` and `nargout` in a scope of its
    /// own; its outputs back (several as a list, for `[a, b] = f(x)`).
    pub(super) fn call_function(
        &mut self,
        f: &FunctionDef,
        args: Vec<(Value, Span)>,
        s: Span,
        nargout: usize,
    ) -> R<Value> {
        if args.len() > f.params.len() {
            return err(
                s,
                format!(
                    "{} takes at most {} input{}, got {}",
                    f.name,
                    f.params.len(),
                    if f.params.len() == 1 { "" } else { "s" },
                    args.len()
                ),
            );
        }
        if nargout > f.outputs.len().max(1) {
            return err(
                s,
                format!(
                    "{} gives {} outputs, not {nargout}",
                    f.name,
                    f.outputs.len()
                ),
            );
        }
        if self.depth >= MAX_DEPTH {
            return err(
                s,
                format!(
                    "{} called itself more than {MAX_DEPTH} deep: stopped",
                    f.name
                ),
            );
        }
        self.step(s)?;
        let mut scope = BTreeMap::new();
        let nargin = args.len();
        for (p, (v, _)) in f.params.iter().zip(args) {
            if p != "~" {
                scope.insert(p.clone(), v);
            }
        }
        scope.insert("nargin".to_string(), scalar(nargin as f64));
        scope.insert("nargout".to_string(), scalar(nargout as f64));
        let outer = std::mem::replace(&mut self.vars, scope.into());
        self.depth += 1;
        let r = self.block(&f.body);
        self.depth -= 1;
        let inner = std::mem::replace(&mut self.vars, outer);
        r?;
        let want = nargout.max(1).min(f.outputs.len());
        let mut outs = Vec::with_capacity(want);
        for o in &f.outputs[..want] {
            match inner.get(o) {
                Some(v) => outs.push(v.clone()),
                None if nargout == 0 && outs.is_empty() => return Ok(Value::Nothing),
                None => {
                    return err(
                        s,
                        format!("{}: the output '{o}' was never assigned", f.name),
                    )
                }
            }
        }
        Ok(match outs.len() {
            0 => Value::Nothing,
            1 => outs.pop().expect("one output"),
            _ => Value::List(outs),
        })
    }

    fn matrix_literal(&mut self, rows: &[Vec<Ex>]) -> R<Value> {
        let mut vals: Vec<Vec<(Value, Span)>> = Vec::with_capacity(rows.len());
        for row in rows {
            let mut r = Vec::with_capacity(row.len());
            for el in row {
                r.push((self.eval(el)?, el.span));
            }
            vals.push(r);
        }
        if vals.iter().flatten().any(|(v, _)| v.is_symbolic()) {
            return sym_literal(&vals);
        }
        // The shapes checked first, row by row; then the result written once, column by
        // column, each a run of the parts' columns (`[P; P]` of 3×10⁶ points copied its
        // parts four times over).
        let mut blocks: Vec<(usize, Vec<&DMatrix<f64>>)> = Vec::new();
        let mut width = None;
        for (row, ex) in vals.iter().zip(rows) {
            let mut height = None;
            let mut parts = Vec::new();
            for (v, at) in row {
                let m = match v {
                    Value::Num(m) => &**m,
                    v => return err(*at, format!("a {} cannot go inside [ ]", v.type_name())),
                };
                if m.is_empty() {
                    continue;
                }
                match height {
                    Some(h) if h != m.nrows() => {
                        return err(
                            *at,
                            format!(
                                "horizontal concatenation: this element has {} rows, the ones before it {h}",
                                m.nrows(),
                            ),
                        )
                    }
                    _ => height = Some(m.nrows()),
                }
                parts.push(m);
            }
            let Some(h) = height else { continue };
            let w: usize = parts.iter().map(|m| m.ncols()).sum();
            match width {
                Some(c) if c != w => {
                    return err(
                        ex[0].span,
                        format!(
                            "vertical concatenation: this row has {w} columns, the rows above {c}"
                        ),
                    )
                }
                _ => width = Some(w),
            }
            blocks.push((h, parts));
        }
        let (r, c) = (
            blocks.iter().map(|b| b.0).sum::<usize>(),
            width.unwrap_or(0),
        );
        if let Some(first) = rows.iter().flatten().next() {
            super::limits::check(r, c, first.span)?;
        }
        let data = if let [(_, parts)] = &blocks[..] {
            // One row of parts: column-major, the parts' buffers one after another. A copy of
            // the first, grown once to the whole (growing can extend a buffer into the heap's
            // top, where asking for the whole past glibc's 32 MB mapping threshold takes fresh
            // pages: [P, P] of 3×10⁶ points 15–21 ms against 31–38), then the rest appended —
            // linear in the elements (a copy of everything so far for each part made
            // 200,000 numbers in [ ] take 10 s).
            let mut data = parts[0].as_slice().to_vec();
            data.reserve_exact(r * c - data.len());
            for m in &parts[1..] {
                data.extend_from_slice(m.as_slice());
            }
            data
        } else {
            let mut data = Vec::with_capacity(r * c);
            // For each row of parts: which part, and which of its columns, is next.
            let mut at = vec![(0usize, 0usize); blocks.len()];
            for _ in 0..c {
                for ((h, parts), (k, j)) in blocks.iter().zip(at.iter_mut()) {
                    let m = parts[*k];
                    // A few entries: copied in a loop, not a call of memcpy each.
                    data.extend(m.as_slice()[*j * h..(*j + 1) * h].iter().copied());
                    *j += 1;
                    if *j == m.ncols() {
                        (*k, *j) = (*k + 1, 0);
                    }
                }
            }
            data
        };
        let m = DMatrix::from_vec(if c == 0 { 0 } else { r }, c, data);
        // Logical parts make a logical whole ([true false]); any number makes numbers.
        let logical = !blocks.is_empty()
            && vals.iter().flatten().all(|(v, _)| match v {
                Value::Num(p) => p.is_empty() || p.is_logical(),
                _ => false,
            });
        Ok(Value::Num(if logical { Mat::mask(m) } else { m.into() }))
    }

    /// Numeric binary operators, elementwise with scalar expansion where MATLAB has it.
    pub(super) fn num_binary(
        &self,
        op: BinOp,
        x: &DMatrix<f64>,
        y: &DMatrix<f64>,
        s: Span,
    ) -> R<Value> {
        let shape_err = |what: &str| {
            err(
                s,
                format!(
                    "{what}: shapes {}x{} and {}x{} do not match",
                    x.nrows(),
                    x.ncols(),
                    y.nrows(),
                    y.ncols()
                ),
            )
        };
        // A macro, not a closure taking the operator: each arm's loop is then its own,
        // the operator inlined. `lg!` for the comparisons and logical operators: a
        // predicate, whose results make a logical matrix.
        macro_rules! ew {
            ($f:expr) => {
                ew!($f, Mat::from)
            };
            ($f:expr, $make:expr) => {
                match elementwise(x, y, $f) {
                    Some(m) => Ok(Value::Num($make(m))),
                    None => shape_err(&format!("'{op}'")),
                }
            };
        }
        macro_rules! lg {
            ($p:expr) => {
                ew!(|a, b| truth(($p)(a, b)), Mat::mask)
            };
        }
        match op {
            BinOp::Add => ew!(|a, b| a + b),
            BinOp::Sub => ew!(|a, b| a - b),
            BinOp::ElMul => ew!(|a, b| a * b),
            BinOp::ElDiv => ew!(|a, b| a / b),
            BinOp::ElPow => ew!(f64::powf),
            BinOp::Eq => lg!(|p, q| p == q),
            BinOp::Ne => lg!(|p, q| p != q),
            BinOp::Lt => lg!(|p, q| p < q),
            BinOp::Le => lg!(|p, q| p <= q),
            BinOp::Gt => lg!(|p, q| p > q),
            BinOp::Ge => lg!(|p, q| p >= q),
            BinOp::And | BinOp::Or => {
                no_nan_truth(x, &format!("'{op}'"), s)?;
                no_nan_truth(y, &format!("'{op}'"), s)?;
                if op == BinOp::And {
                    lg!(|p: f64, q: f64| p != 0.0 && q != 0.0)
                } else {
                    lg!(|p: f64, q: f64| p != 0.0 || q != 0.0)
                }
            }
            BinOp::Mul if x.len() == 1 || y.len() == 1 => ew!(|a, b| a * b),
            BinOp::Mul if x.ncols() == y.nrows() => {
                super::limits::check(x.nrows(), y.ncols(), s)?;
                let work = x.nrows() as f64 * x.ncols() as f64 * y.ncols() as f64;
                super::limits::check_work(work, "'*'", s)?;
                Ok(Value::Num((x * y).into()))
            }
            BinOp::Mul => {
                shape_err("'*' (matrix product: columns of the left must equal rows of the right)")
            }
            BinOp::Div if y.len() == 1 => ew!(|a, b| a / b),
            BinOp::Div if !y.is_square() || x.ncols() != y.nrows() => {
                shape_err("'/' (needs a square right operand with as many columns as the left)")
            }
            BinOp::Div => {
                let work = (y.nrows() as f64).powi(3) + x.len() as f64 * y.nrows() as f64;
                super::limits::check_work(work, "'/'", s)?;
                match y.clone().try_inverse() {
                    Some(i) => Ok(Value::Num((x * i).into())),
                    None => err(s, "'/': the right operand is singular"),
                }
            }
            BinOp::LeftDiv if !x.is_square() || x.nrows() != y.nrows() => {
                shape_err("'\\' (needs a square left operand with as many rows as the right)")
            }
            BinOp::LeftDiv => {
                let work = (x.nrows() as f64).powi(3) + y.len() as f64 * x.nrows() as f64;
                super::limits::check_work(work, "'\\'", s)?;
                match x.clone().try_inverse() {
                    Some(i) => Ok(Value::Num((i * y).into())),
                    None => err(s, "'\\': the left operand is singular"),
                }
            }
            BinOp::Pow if x.len() == 1 && y.len() == 1 => ew!(f64::powf),
            BinOp::Pow if x.nrows() == x.ncols() && y.len() == 1 && y[(0, 0)].fract() == 0.0 => {
                let k = y[(0, 0)];
                if k.abs() > 1e15 {
                    return err(s, "'^': the exponent is too large");
                }
                let n = x.nrows() as f64;
                super::limits::check_work(2.0 * n.powi(3) * (k.abs().log2() + 2.0), "'^'", s)?;
                let mut base = if k < 0.0 {
                    match x.clone().try_inverse() {
                        Some(i) => i,
                        None => return err(s, "'^': the matrix is singular"),
                    }
                } else {
                    x.clone()
                };
                // Repeated squaring: as many products as the exponent has bits.
                let mut r = DMatrix::identity(x.nrows(), x.ncols());
                let mut n = k.abs() as u64;
                while n > 0 {
                    if n & 1 == 1 {
                        r = &r * &base;
                    }
                    n >>= 1;
                    if n > 0 {
                        base = &base * &base;
                    }
                }
                Ok(Value::Num(r.into()))
            }
            BinOp::Pow => err(
                s,
                "'^' needs a scalar, or a square matrix to an integer power",
            ),
            _ => err(s, format!("'{op}' is not an operator on numbers")),
        }
    }
}

/// `f` of each pair of entries of `x` and `y`, with MATLAB's implicit expansion: a dimension
/// of 1 in one operand stretches to the other's (a scalar with anything; `P - c`, a 3×N
/// point set less a 3×1 centroid; a column with a row gives their table); `None` where a
/// dimension differs and neither is 1. `f` is a function item or a closure without
/// captures per operator, so each operator's loop is compiled on its own, inlined (`P + 1`
/// over 3×10⁶ entries, pages reused: 4.5–6.9 ms, against 10.1–15.2 with a `&dyn Fn` call an
/// entry and the operands copied).
#[inline(always)]
pub(super) fn elementwise(
    x: &DMatrix<f64>,
    y: &DMatrix<f64>,
    f: impl Fn(f64, f64) -> f64,
) -> Option<DMatrix<f64>> {
    if x.shape() == y.shape() {
        return Some(x.zip_map(y, f));
    } else if y.len() == 1 {
        let b = y[(0, 0)];
        return Some(x.map(|a| f(a, b)));
    } else if x.len() == 1 {
        let a = x[(0, 0)];
        return Some(y.map(|b| f(a, b)));
    }
    let stretch = |p: usize, q: usize| match (p, q) {
        _ if p == q => Some(p),
        (1, _) => Some(q),
        (_, 1) => Some(p),
        _ => None,
    };
    let (r, c) = (
        stretch(x.nrows(), y.nrows())?,
        stretch(x.ncols(), y.ncols())?,
    );
    // Column by column: each operand's column j (or its only one), each entry i (or its only
    // one).
    fn column(m: &DMatrix<f64>, j: usize) -> &[f64] {
        let k = if m.ncols() == 1 { 0 } else { j };
        &m.as_slice()[k * m.nrows()..(k + 1) * m.nrows()]
    }
    let mut out = Vec::with_capacity(r * c);
    for j in 0..c {
        let (a, b) = (column(x, j), column(y, j));
        match (a.len(), b.len()) {
            (p, q) if p == q => out.extend(a.iter().zip(b).map(|(a, b)| f(*a, *b))),
            (1, _) => out.extend(b.iter().map(|b| f(a[0], *b))),
            _ => out.extend(a.iter().map(|a| f(*a, b[0]))),
        }
    }
    Some(DMatrix::from_vec(r, c, out))
}

/// Whether `obj.name(…)` passes arguments to a method (`tw.T(2)`, `q.plot('frame', 'q')`)
/// rather than indexing a property (`T.R(2, 3)`).
fn takes_arguments(o: &Value, name: &str) -> bool {
    match o {
        Value::Twist2(_) | Value::Twist3(_) => matches!(name, "T" | "exp" | "SE2" | "SE3" | "SE"),
        Value::Func(_) => true,
        _ => matches!(
            name,
            "plot" | "interp" | "closest" | "distance" | "toeul" | "torpy" | "toangvec" | "point"
        ),
    }
}

/// `start:step:stop` as MATLAB computes it (a tolerance on the count, so 0:0.3:15 ends at 15).
fn range(start: f64, step: f64, stop: f64, s: Span) -> R<Value> {
    if !(start.is_finite() && step.is_finite() && stop.is_finite()) {
        return err(s, "a range needs finite numbers");
    }
    if step == 0.0 || (stop - start) / step < 0.0 {
        return Ok(Value::Num(DMatrix::zeros(1, 0).into()));
    }
    let count = ((stop - start) / step * (1.0 + 1e-12) + 1e-10).floor() + 1.0;
    if count.is_nan() || count > super::limits::MAX_ELEMENTS as f64 {
        return err(
            s,
            format!(
                "the range has {count:e} elements: too many (the session's limit is {})",
                super::limits::MAX_ELEMENTS
            ),
        );
    }
    let n = count as usize;
    Ok(Value::Num(
        DMatrix::from_fn(1, n, |_, k| start + k as f64 * step).into(),
    ))
}

/// A matrix literal with a symbolic element: every element lifted, concatenated exactly.
/// `[R t; 0 … 0 1]` written as a literal: the homogeneous transform of R and t, which keeps
/// R's product of generators (`transl(t)·r2t(R)`), so products of such literals are reasoned
/// about as the constructors' are.
fn homogeneous_literal(vals: &[Vec<(Value, Span)>]) -> R<Option<Matrix>> {
    let [top, bottom] = vals else {
        return Ok(None);
    };
    let [(r, ra), (t, ta)] = top.as_slice() else {
        return Ok(None);
    };
    let (Some(r), Some(t)) = (lift(r, *ra)?.to_matrix(), lift(t, *ta)?.to_matrix()) else {
        return Ok(None);
    };
    let n = r.rows();
    if !(2..=3).contains(&n) || r.cols() != n || t.shape() != (n, 1) {
        return Ok(None);
    }
    let mut last = Vec::new();
    for (v, at) in bottom {
        match lift(v, *at)?.to_matrix() {
            Some(m) if m.rows() == 1 => last.extend(m.entries().iter().cloned()),
            _ => return Ok(None),
        }
    }
    let ok = last.len() == n + 1 && last[..n].iter().all(|e| e.is_zero()) && last[n].is_one();
    Ok(ok.then(|| Matrix::homogeneous(&r, &t)))
}

fn sym_literal(vals: &[Vec<(Value, Span)>]) -> R<Value> {
    if let Some(m) = homogeneous_literal(vals)? {
        return Ok(Value::Sym(SymValue::from_matrix(m)));
    }
    let mut acc: Option<Matrix> = None;
    for row in vals {
        let mut r: Option<Matrix> = None;
        for (v, at) in row {
            let Some(m) = lift(v, *at)?.to_matrix() else {
                return err(*at, "a string cannot be a matrix element");
            };
            if m.entries().is_empty() {
                continue;
            }
            r = Some(match r {
                None => m,
                Some(p) => p.hcat(&m).or_else(|x| err(*at, x.to_string()))?,
            });
        }
        if let (Some(r), Some((_, at))) = (r, row.first()) {
            acc = Some(match acc {
                None => r,
                Some(p) => p.vcat(&r).or_else(|x| err(*at, x.to_string()))?,
            });
        }
    }
    Ok(Value::Sym(match acc {
        Some(m) => SymValue::from_matrix(m),
        None => SymValue::Matrix(Matrix::zeros(0, 0)),
    }))
}

/// The most elements an exact range (`pose simplify`'s) may have.
const MAX_EXACT_RANGE: usize = 1000;

/// `a:b` or `a:s:b` in `pose simplify`: exact rational steps.
fn exact_range(ends: &[(Value, Span)], s: Span) -> R<Value> {
    let mut r = Vec::with_capacity(3);
    for (v, at) in ends {
        let x = match v {
            Value::Sym(SymValue::Scalar(e)) => e.as_num(),
            Value::Num(m) if m.len() == 1 => m[0].to_string().parse().ok(),
            _ => None,
        };
        match x {
            Some(x) => r.push(x),
            None => return err(*at, "a range needs numeric ends"),
        }
    }
    let (lo, st, hi) = match r.as_slice() {
        [a, b] => (*a, pose_sym::Rat::ONE, *b),
        [a, st, b] => (*a, *st, *b),
        _ => unreachable!("two or three ends"),
    };
    if st.is_zero() {
        return Ok(Value::Sym(SymValue::Matrix(Matrix::zeros(1, 0))));
    }
    let mut v = Vec::new();
    let mut x = lo;
    while (st > pose_sym::Rat::ZERO && x <= hi) || (st < pose_sym::Rat::ZERO && x >= hi) {
        v.push(Expr::num(x));
        if v.len() > MAX_EXACT_RANGE {
            return err(
                s,
                format!(
                    "an exact range has at most {MAX_EXACT_RANGE} elements (this one has more)"
                ),
            );
        }
        x = match x.checked_add(st) {
            Some(n) => n,
            None => break,
        };
    }
    Ok(Value::Sym(SymValue::from_matrix(Matrix::new(
        1,
        v.len(),
        v,
    ))))
}
