//! Numeric expressions: literals, names, operators, matrix literals, ranges, indexing and
//! anonymous functions.

use super::value::{scalar, Lambda, Value};
use super::{err, idents, Session, R};
use nalgebra::DMatrix;
use pose_sym::lang::ast::{Ex, ExKind, Span};
use std::collections::{BTreeMap, BTreeSet};
use std::rc::Rc;

/// Where the size of the dimension being indexed is kept while its index is evaluated (not
/// a name a script can write).
const END: &str = " end";

/// Anonymous functions calling themselves stop at this depth.
const MAX_DEPTH: usize = 64;

impl Session {
    /// Evaluates an expression for one output.
    pub(super) fn eval(&mut self, e: &Ex) -> R<Value> {
        self.eval_n(e, 1)
    }

    /// Evaluates an expression; a call at the top asks for `nargout` outputs (0 when the value
    /// is only displayed, as `tr2angvec(R)` alone prints a sentence).
    pub(super) fn eval_n(&mut self, e: &Ex, nargout: usize) -> R<Value> {
        match &e.kind {
            ExKind::Num(t) => match t.parse::<f64>() {
                Ok(v) => Ok(scalar(v)),
                Err(_) => err(e.span, format!("'{t}' is not a number")),
            },
            ExKind::Str(s) => Ok(Value::Str(s.clone())),
            ExKind::Ident(n) => match self.vars.get(n) {
                Some(v) => Ok(v.clone()),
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
                    ("+", v) => Ok(v),
                    ("-", Value::Num(m)) => Ok(Value::Num(-m)),
                    ("~" | "!", Value::Num(m)) => {
                        Ok(Value::Num(m.map(|a| if a == 0.0 { 1.0 } else { 0.0 })))
                    }
                    (op, v) => err(
                        e.span,
                        format!("'{op}' is not defined for a {}", v.type_name()),
                    ),
                }
            }
            ExKind::Transpose(x) => match self.eval(x)? {
                Value::Num(m) => Ok(Value::Num(m.transpose())),
                // MATLAB's ' on complex values is the conjugate transpose.
                Value::Complex(m) => Ok(Value::Complex(m.adjoint())),
                v => err(e.span, format!("a {} cannot be transposed", v.type_name())),
            },
            ExKind::Binary(op, a, b) => {
                if *op == "&&" || *op == "||" {
                    let x = self.truth(a)?;
                    if (*op == "&&" && !x) || (*op == "||" && x) {
                        return Ok(scalar(x as u8 as f64));
                    }
                    return Ok(scalar(self.truth(b)? as u8 as f64));
                }
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                self.binary(op, x, y, e.span)
            }
            ExKind::Matrix(rows) => self.matrix_literal(rows),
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
                        other => err(
                            f.span,
                            format!("a {} cannot be called or indexed", other.type_name()),
                        ),
                    };
                };
                match self.vars.get(name).cloned() {
                    Some(Value::Num(m)) => self.index(&m, args, e.span),
                    Some(Value::Complex(m)) => self.index_complex(&m, args, e.span),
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
        let mut scope = f.captured.clone();
        for (p, (v, _)) in f.params.iter().zip(args) {
            scope.insert(p.clone(), v);
        }
        let outer = std::mem::replace(&mut self.vars, scope);
        self.depth += 1;
        let r = self.eval(&f.body);
        self.depth -= 1;
        self.vars = outer;
        r
    }

    fn matrix_literal(&mut self, rows: &[Vec<Ex>]) -> R<Value> {
        let mut out: Option<DMatrix<f64>> = None;
        for row in rows {
            let mut r: Option<DMatrix<f64>> = None;
            for el in row {
                let m = match self.eval(el)? {
                    Value::Num(m) => m,
                    v => return err(el.span, format!("a {} cannot go inside [ ]", v.type_name())),
                };
                if m.is_empty() {
                    continue;
                }
                r = Some(match r {
                    None => m,
                    Some(p) if p.nrows() == m.nrows() => {
                        let mut q = p.clone().resize_horizontally(p.ncols() + m.ncols(), 0.0);
                        q.view_mut((0, p.ncols()), (m.nrows(), m.ncols()))
                            .copy_from(&m);
                        q
                    }
                    Some(p) => {
                        return err(
                            el.span,
                            format!(
                                "horizontal concatenation: this element has {} rows, the ones before it {}",
                                m.nrows(),
                                p.nrows()
                            ),
                        )
                    }
                });
            }
            if let Some(r) = r {
                out = Some(match out {
                    None => r,
                    Some(p) if p.ncols() == r.ncols() => {
                        let mut q = p.clone().resize_vertically(p.nrows() + r.nrows(), 0.0);
                        q.view_mut((p.nrows(), 0), (r.nrows(), r.ncols()))
                            .copy_from(&r);
                        q
                    }
                    Some(p) => {
                        return err(
                            row[0].span,
                            format!(
                            "vertical concatenation: this row has {} columns, the rows above {}",
                            r.ncols(),
                            p.ncols()
                        ),
                        )
                    }
                });
            }
        }
        Ok(Value::Num(out.unwrap_or_else(|| DMatrix::zeros(0, 0))))
    }

    /// The positions an index expression picks in a dimension of size `dim`.
    fn positions(&mut self, a: &Ex, dim: usize) -> R<Vec<usize>> {
        match &a.kind {
            ExKind::Colon => return Ok((1..=dim).collect()),
            ExKind::End => return Ok(vec![dim]),
            _ => {}
        }
        let m = match self.with_end(dim, a)? {
            Value::Num(m) => m,
            v => {
                return err(
                    a.span,
                    format!("an index must be numeric, not a {}", v.type_name()),
                )
            }
        };
        let mut out = Vec::with_capacity(m.len());
        for x in m.iter() {
            if x.fract() != 0.0 || *x < 1.0 {
                return err(
                    a.span,
                    format!("index {x} is not a positive integer (indexes start at 1)"),
                );
            }
            let i = *x as usize;
            if i > dim {
                return err(a.span, format!("index {i} is out of range 1..{dim}"));
            }
            out.push(i);
        }
        Ok(out)
    }

    /// Evaluates an index expression with `end` standing for `dim` (restored after, so
    /// A(B(end), end) works).
    fn with_end(&mut self, dim: usize, a: &Ex) -> R<Value> {
        let outer = self.vars.insert(END.into(), scalar(dim as f64));
        let v = self.eval(a);
        match outer {
            Some(o) => self.vars.insert(END.into(), o),
            None => self.vars.remove(END),
        };
        v
    }

    fn index_lists(&mut self, m: &DMatrix<f64>, args: &[Ex], s: Span) -> R<Vec<Vec<usize>>> {
        if args.is_empty() || args.len() > 2 {
            return err(s, "use one or two indexes: A(k) or A(i, j)");
        }
        let mut ix = Vec::new();
        for (k, a) in args.iter().enumerate() {
            let dim = match (args.len(), k) {
                (1, _) => m.len(),
                (_, 0) => m.nrows(),
                _ => m.ncols(),
            };
            ix.push(self.positions(a, dim)?);
        }
        Ok(ix)
    }

    /// Indexing a complex matrix: the same positions as a real one.
    fn index_complex(
        &mut self,
        m: &DMatrix<nalgebra::Complex<f64>>,
        args: &[Ex],
        s: Span,
    ) -> R<Value> {
        let re = m.map(|z| z.re);
        let ix = self.index_lists(&re, args, s)?;
        Ok(Value::Complex(match ix.as_slice() {
            [k] => {
                let vals: Vec<_> = k
                    .iter()
                    .map(|i| m[((i - 1) % m.nrows(), (i - 1) / m.nrows())])
                    .collect();
                DMatrix::from_vec(vals.len(), 1, vals)
            }
            [a, b] => DMatrix::from_fn(a.len(), b.len(), |i, j| m[(a[i] - 1, b[j] - 1)]),
            _ => unreachable!("one or two index lists"),
        }))
    }

    pub(super) fn index(&mut self, m: &DMatrix<f64>, args: &[Ex], s: Span) -> R<Value> {
        let ix = self.index_lists(m, args, s)?;
        Ok(Value::Num(match ix.as_slice() {
            [k] => {
                let vals: Vec<f64> = k
                    .iter()
                    .map(|i| m[((i - 1) % m.nrows(), (i - 1) / m.nrows())])
                    .collect();
                if m.nrows() == 1 {
                    DMatrix::from_row_slice(1, vals.len(), &vals)
                } else {
                    DMatrix::from_row_slice(vals.len(), 1, &vals)
                }
            }
            [a, b] => DMatrix::from_fn(a.len(), b.len(), |i, j| m[(a[i] - 1, b[j] - 1)]),
            _ => unreachable!("one or two index lists"),
        }))
    }

    /// `A(i, j) = v`: assigns into a numeric variable (growing a new one from empty).
    pub(super) fn assign_index(&mut self, name: &str, idx: &[Ex], v: Value, s: Span) -> R<()> {
        let Value::Num(src) = v else {
            return err(s, format!("only numbers can be assigned into '{name}(…)'"));
        };
        let mut m = match self.vars.get(name) {
            Some(Value::Num(m)) => m.clone(),
            None => DMatrix::zeros(0, 0),
            Some(other) => {
                return err(
                    s,
                    format!("'{name}' is a {}: it cannot be indexed", other.type_name()),
                )
            }
        };
        // Indexes may reach past the end: the matrix grows, as MATLAB's does.
        let mut want = Vec::new();
        for (d, a) in idx.iter().enumerate() {
            // `end` is the current size of this dimension (A(end + 1) = x appends).
            let dim = match (idx.len(), d) {
                (1, _) => m.len(),
                (_, 0) => m.nrows(),
                _ => m.ncols(),
            };
            let v = match a.kind {
                ExKind::Colon => None,
                _ => match self.with_end(dim, a)? {
                    Value::Num(k)
                        if k.iter().all(|x| x.fract() == 0.0 && *x >= 1.0 && *x < 1e6) =>
                    {
                        Some(k.iter().map(|x| *x as usize).collect::<Vec<_>>())
                    }
                    _ => {
                        return err(
                            a.span,
                            "an index must be a positive integer (indexes start at 1)",
                        )
                    }
                },
            };
            want.push(v);
        }
        match want.as_slice() {
            [Some(k)] => {
                let top = *k.iter().max().unwrap_or(&0);
                if m.is_empty() {
                    m = DMatrix::zeros(1, top);
                } else if top > m.len() {
                    if m.nrows() == 1 {
                        m = m.resize_horizontally(top, 0.0);
                    } else if m.ncols() == 1 {
                        m = m.resize_vertically(top, 0.0);
                    } else {
                        return err(s, format!("index {top} is out of range 1..{}", m.len()));
                    }
                }
                if src.len() != 1 && src.len() != k.len() {
                    return err(s, format!("{} indexes but {} values", k.len(), src.len()));
                }
                let rows = m.nrows();
                for (n, i) in k.iter().enumerate() {
                    let x = if src.len() == 1 { src[0] } else { src[n] };
                    m[((i - 1) % rows, (i - 1) / rows)] = x;
                }
            }
            [a, b] => {
                let a = a.clone().unwrap_or_else(|| (1..=m.nrows()).collect());
                let b = b.clone().unwrap_or_else(|| (1..=m.ncols()).collect());
                let (r, c) = (
                    m.nrows().max(*a.iter().max().unwrap_or(&0)),
                    m.ncols().max(*b.iter().max().unwrap_or(&0)),
                );
                if (r, c) != m.shape() {
                    let mut g = DMatrix::zeros(r, c);
                    g.view_mut((0, 0), m.shape()).copy_from(&m);
                    m = g;
                }
                if src.len() != 1 && src.shape() != (a.len(), b.len()) {
                    return err(
                        s,
                        format!(
                            "assigning {}x{} values into {}x{} places",
                            src.nrows(),
                            src.ncols(),
                            a.len(),
                            b.len()
                        ),
                    );
                }
                for (ii, i) in a.iter().enumerate() {
                    for (jj, j) in b.iter().enumerate() {
                        m[(i - 1, j - 1)] = if src.len() == 1 {
                            src[0]
                        } else {
                            src[(ii, jj)]
                        };
                    }
                }
            }
            [None] => {
                if src.len() != m.len() && src.len() != 1 {
                    return err(s, "A(:) = v needs as many values as A has elements");
                }
                let n = m.len();
                for k in 0..n {
                    let r = m.nrows();
                    m[(k % r, k / r)] = if src.len() == 1 { src[0] } else { src[k] };
                }
            }
            _ => return err(s, "use one or two indexes: A(k) = v or A(i, j) = v"),
        }
        self.vars.insert(name.to_string(), Value::Num(m));
        Ok(())
    }

    /// Numeric binary operators, elementwise with scalar expansion where MATLAB has it.
    pub(super) fn num_binary(
        &self,
        op: &str,
        x: DMatrix<f64>,
        y: DMatrix<f64>,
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
        let ew = |f: &dyn Fn(f64, f64) -> f64| -> R<Value> {
            if x.shape() == y.shape() {
                Ok(Value::Num(x.zip_map(&y, f)))
            } else if y.len() == 1 {
                Ok(Value::Num(x.map(|a| f(a, y[(0, 0)]))))
            } else if x.len() == 1 {
                Ok(Value::Num(y.map(|b| f(x[(0, 0)], b))))
            } else {
                shape_err(&format!("'{op}'"))
            }
        };
        let b = |c: bool| if c { 1.0 } else { 0.0 };
        match op {
            "+" => ew(&|a, b| a + b),
            "-" => ew(&|a, b| a - b),
            ".*" => ew(&|a, b| a * b),
            "./" => ew(&|a, b| a / b),
            ".^" => ew(&f64::powf),
            "==" => ew(&|p, q| b(p == q)),
            "~=" | "!=" => ew(&|p, q| b(p != q)),
            "<" => ew(&|p, q| b(p < q)),
            "<=" => ew(&|p, q| b(p <= q)),
            ">" => ew(&|p, q| b(p > q)),
            ">=" => ew(&|p, q| b(p >= q)),
            "&" => ew(&|p, q| b(p != 0.0 && q != 0.0)),
            "|" => ew(&|p, q| b(p != 0.0 || q != 0.0)),
            "*" if x.len() == 1 || y.len() == 1 => ew(&|a, b| a * b),
            "*" if x.ncols() == y.nrows() => Ok(Value::Num(&x * &y)),
            "*" => {
                shape_err("'*' (matrix product: columns of the left must equal rows of the right)")
            }
            "/" if y.len() == 1 => ew(&|a, b| a / b),
            "/" => match y.clone().try_inverse() {
                Some(i) if x.ncols() == y.nrows() => Ok(Value::Num(&x * i)),
                _ => shape_err("'/' (needs a square, invertible right operand)"),
            },
            "\\" => match x.clone().try_inverse() {
                Some(i) if x.nrows() == y.nrows() => Ok(Value::Num(i * &y)),
                _ => shape_err("'\\' (needs a square, invertible left operand)"),
            },
            "^" if x.len() == 1 && y.len() == 1 => ew(&f64::powf),
            "^" if x.nrows() == x.ncols() && y.len() == 1 && y[(0, 0)].fract() == 0.0 => {
                let k = y[(0, 0)];
                let base = if k < 0.0 {
                    match x.clone().try_inverse() {
                        Some(i) => i,
                        None => return err(s, "'^': the matrix is singular"),
                    }
                } else {
                    x.clone()
                };
                let mut r = DMatrix::identity(x.nrows(), x.ncols());
                for _ in 0..(k.abs() as u32) {
                    r = &r * &base;
                }
                Ok(Value::Num(r))
            }
            "^" => err(
                s,
                "'^' needs a scalar, or a square matrix to an integer power",
            ),
            _ => err(s, format!("'{op}' is not an operator on numbers")),
        }
    }
}

/// Whether `obj.name(…)` passes arguments to a method (`tw.T(2)`, `q.plot('frame', 'q')`)
/// rather than indexing a property (`T.R(2, 3)`).
fn takes_arguments(o: &Value, name: &str) -> bool {
    match o {
        Value::Twist2(_) | Value::Twist3(_) => matches!(name, "T" | "exp" | "SE2" | "SE3"),
        Value::Func(_) => true,
        _ => matches!(
            name,
            "plot" | "interp" | "closest" | "distance" | "toeul" | "torpy" | "toangvec"
        ),
    }
}

/// `start:step:stop` as MATLAB computes it (a tolerance on the count, so 0:0.3:15 ends at 15).
fn range(start: f64, step: f64, stop: f64, s: Span) -> R<Value> {
    if !(start.is_finite() && step.is_finite() && stop.is_finite()) {
        return err(s, "a range needs finite numbers");
    }
    if step == 0.0 || (stop - start) / step < 0.0 {
        return Ok(Value::Num(DMatrix::zeros(1, 0)));
    }
    let n = ((stop - start) / step * (1.0 + 1e-12) + 1e-10).floor() as usize + 1;
    if n > 10_000_000 {
        return err(s, format!("the range has {n} elements: too many"));
    }
    Ok(Value::Num(DMatrix::from_fn(1, n, |_, k| {
        start + k as f64 * step
    })))
}
