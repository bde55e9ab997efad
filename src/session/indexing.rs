//! Indexing and indexed assignment: the positions an index picks (numbers by position,
//! logical masks where true, `:` and `end`), `A(i, j)` of numeric, complex, symbolic values
//! and pose arrays, and `A(i, j) = v` by MATLAB's rules — growing the matrix, every check
//! before the first write, the variable's matrix written in place when nothing else holds it.

use super::eval::END;
use super::symbolic::{self as sym, constant, lift};
use super::value::{scalar, Mat, Value};
use super::{err, Session, R};
use nalgebra::DMatrix;
use pose_sym::lang::ast::{Ex, ExKind, Span};
use pose_sym::symbolic::SymValue;
use pose_sym::{Expr, Matrix};

impl Session {
    /// The positions an index expression picks in a dimension of size `dim`.
    fn positions(&mut self, a: &Ex, dim: usize) -> R<Vec<usize>> {
        match &a.kind {
            ExKind::Colon => return Ok((1..=dim).collect()),
            ExKind::End if dim == 0 => {
                return err(a.span, "index 'end' is 0: this dimension is empty")
            }
            ExKind::End => return Ok(vec![dim]),
            _ => {}
        }
        let m = match self.with_end(dim, a)? {
            Value::Num(m) => m,
            Value::Sym(v) => (match constant(&v) {
                Some(m) => m,
                None => return sym::needs_numbers(a.span, "an index", &v),
            })
            .into(),
            v => {
                return err(
                    a.span,
                    format!("an index must be numeric, not a {}", v.type_name()),
                )
            }
        };
        if m.is_logical() {
            return mask_positions(&m, dim, a.span);
        }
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

    /// The positions `A(k)` or `A(i, j)` picks in a matrix of `shape`.
    fn index_lists(&mut self, shape: (usize, usize), args: &[Ex], s: Span) -> R<Vec<Vec<usize>>> {
        if args.is_empty() || args.len() > 2 {
            return err(s, "use one or two indexes: A(k) or A(i, j)");
        }
        let mut ix = Vec::new();
        for (k, a) in args.iter().enumerate() {
            ix.push(self.positions(a, extent(shape, args.len(), k))?);
        }
        Ok(ix)
    }

    /// Indexing a complex matrix: the same positions as a real one.
    pub(super) fn index_complex(
        &mut self,
        m: &DMatrix<nalgebra::Complex<f64>>,
        args: &[Ex],
        s: Span,
    ) -> R<Value> {
        let ix = self.index_lists(m.shape(), args, s)?;
        Ok(Value::Complex(pick(
            m.shape(),
            &ix,
            |i, j| m[(i, j)],
            |r, c, d| DMatrix::from_row_slice(r, c, &d),
        )))
    }

    /// `m(…)`: the entries the indexes pick (logical if `m` is).
    pub(super) fn index(&mut self, m: &Mat, args: &[Ex], s: Span) -> R<Value> {
        let ix = self.index_lists(m.shape(), args, s)?;
        let picked = pick(
            m.shape(),
            &ix,
            |i, j| m[(i, j)],
            |r, c, d| DMatrix::from_row_slice(r, c, &d),
        );
        Ok(Value::Num(Mat::like(picked, m)))
    }

    /// `R(i)` of a pose array: one value (the object), or an array of several (`R(2:end)`).
    pub(super) fn index_array(
        &mut self,
        a: &super::arrays::PoseArray,
        args: &[Ex],
        s: Span,
    ) -> R<Value> {
        if args.len() != 1 {
            return err(
                s,
                format!("a {} is indexed by one list: R(i), R(2:end)", a.type_name()),
            );
        }
        let ix = self.positions(&args[0], a.len())?;
        if ix.is_empty() {
            return err(
                s,
                format!("the index selects none of the {}", a.type_name()),
            );
        }
        super::limits::check_array(ix.len(), a.width(), a.class(), s)?;
        let ix: Vec<usize> = ix.into_iter().map(|i| i - 1).collect();
        Ok(a.pick(&ix))
    }

    /// Indexing a symbolic matrix: the same positions as a numeric one.
    pub(super) fn index_sym(&mut self, v: &SymValue, args: &[Ex], s: Span) -> R<Value> {
        let Some(m) = v.to_matrix() else {
            return err(s, "a string cannot be indexed");
        };
        let ix = self.index_lists(m.shape(), args, s)?;
        let out = pick(m.shape(), &ix, |i, j| m.entry(i, j).clone(), Matrix::new);
        Ok(Value::Sym(SymValue::from_matrix(out)))
    }

    /// `A(i, j) = v`: assigns into a variable (growing a new one from empty); a symbolic
    /// value or target makes the result symbolic.
    pub(super) fn assign_index(&mut self, name: &str, idx: &[Ex], v: Value, s: Span) -> R<()> {
        let cur = self.vars.get(name).cloned();
        if let Some(
            other @ (Value::Str(_)
            | Value::Complex(_)
            | Value::Quat(_)
            | Value::Pose(_)
            | Value::Array(_)
            | Value::Twist2(_)
            | Value::Twist3(_)
            | Value::Line(_)
            | Value::Func(_)
            | Value::List(_)
            | Value::Nothing),
        ) = &cur
        {
            return err(
                s,
                format!("'{name}' is a {}: it cannot be indexed", other.type_name()),
            );
        }
        let symbolic = v.is_symbolic() || cur.as_ref().is_some_and(Value::is_symbolic);
        if !symbolic {
            let Value::Num(src) = v else {
                return err(
                    s,
                    format!("only numbers and symbols can be assigned into '{name}(…)'"),
                );
            };
            let shape = match &cur {
                Some(Value::Num(m)) => m.shape(),
                _ => (0, 0),
            };
            drop(cur);
            let want = self.assign_positions(shape, idx)?;
            // The variable's matrix taken out of it, so that, held nowhere else, it is
            // written in place (`P(1, j) = x` of a 3×10⁶ point set copied 24 MB); `assign`
            // checks everything before it writes, so on an error it goes back unchanged.
            let old = self.vars.remove(name);
            let existed = old.is_some();
            let mut grid = match old {
                Some(Value::Num(m)) => Grid::from_num(m.into_matrix()),
                _ => Grid::from_num(DMatrix::zeros(0, 0)),
            };
            let done = assign(&mut grid, &want, Grid::from_num(src.into_matrix()), 0.0, s);
            if done.is_ok() || existed {
                let m = DMatrix::from_vec(grid.rows, grid.cols, grid.data);
                self.vars.insert(name.to_string(), Value::Num(m.into()));
            }
            return done;
        }
        let src = lift(&v, s)?.to_matrix().ok_or_else(|| super::Error {
            line: s.line,
            col: s.col,
            message: "a string cannot be assigned into a matrix".into(),
        })?;
        let m = match &cur {
            Some(c) => lift(c, s)?
                .to_matrix()
                .unwrap_or_else(|| Matrix::zeros(0, 0)),
            None => Matrix::zeros(0, 0),
        };
        let mut out = Grid::of_sym(&m);
        let want = self.assign_positions(out.shape(), idx)?;
        assign(&mut out, &want, Grid::of_sym(&src), Expr::zero(), s)?;
        let rows: Vec<Expr> = (0..out.rows)
            .flat_map(|i| (0..out.cols).map(move |j| (i, j)))
            .map(|(i, j)| out.data[i + j * out.rows].clone())
            .collect();
        let m = Matrix::new(out.rows, out.cols, rows);
        self.vars
            .insert(name.to_string(), Value::Sym(SymValue::from_matrix(m)));
        Ok(())
    }

    /// The positions of an indexed assignment (`None` for `:`); they may reach past the end.
    fn assign_positions(
        &mut self,
        shape: (usize, usize),
        idx: &[Ex],
    ) -> R<Vec<Option<Vec<usize>>>> {
        let mut want = Vec::new();
        for (d, a) in idx.iter().enumerate() {
            // `end` is the current size of this dimension (A(end + 1) = x appends).
            let dim = extent(shape, idx.len(), d);
            let v = match a.kind {
                ExKind::Colon => None,
                _ => {
                    let k = match self.with_end(dim, a)? {
                        // A mask: the positions where it is true (past the end they grow
                        // the matrix, as positions do).
                        Value::Num(k) if k.is_logical() => {
                            Some(trues(&k).into_iter().map(|i| i as f64).collect::<Vec<_>>())
                        }
                        Value::Num(k) => Some(k.into_matrix().data.into()),
                        Value::Sym(v) => constant(&v).map(|m| m.data.into()),
                        _ => None,
                    };
                    let limit = super::limits::MAX_ELEMENTS as f64;
                    match k {
                        Some(k)
                            if k.iter()
                                .all(|x| x.fract() == 0.0 && *x >= 1.0 && *x <= limit) =>
                        {
                            Some(k.iter().map(|x| *x as usize).collect::<Vec<_>>())
                        }
                        Some(k) if k.iter().all(|x| x.fract() == 0.0 && *x >= 1.0) => {
                            return err(
                                a.span,
                                format!(
                                "an index past {}, the session's limit on the elements of a matrix",
                                super::limits::MAX_ELEMENTS
                            ),
                            )
                        }
                        _ => {
                            return err(
                                a.span,
                                "an index must be a positive integer (indexes start at 1)",
                            )
                        }
                    }
                }
            };
            want.push(v);
        }
        Ok(want)
    }
}

/// The positions (1-based) where a logical mask is true, in a dimension of `dim`: a mask
/// may be shorter than the dimension, but not true past it.
fn mask_positions(m: &DMatrix<f64>, dim: usize, s: Span) -> R<Vec<usize>> {
    let out = trues(m);
    match out.last() {
        Some(&i) if i > dim => err(
            s,
            format!("a logical index is true at {i}, past the end of a dimension of {dim}"),
        ),
        _ => Ok(out),
    }
}

/// The positions (1-based, in column order) where a mask is true.
fn trues(m: &DMatrix<f64>) -> Vec<usize> {
    (1..=m.len())
        .filter(|&i| m.as_slice()[i - 1] != 0.0)
        .collect()
}

/// The size of the dimension index `k` of `count` runs over in a matrix of `shape`: all its
/// elements for one index, its rows or columns for two.
fn extent(shape: (usize, usize), count: usize, k: usize) -> usize {
    match (count, k) {
        (1, _) => shape.0 * shape.1,
        (_, 0) => shape.0,
        _ => shape.1,
    }
}

/// A matrix as column-major entries, numeric or symbolic alike (what indexed assignment
/// works on).
struct Grid<T> {
    rows: usize,
    cols: usize,
    data: Vec<T>,
}

impl<T> Grid<T> {
    fn shape(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }
}

impl Grid<f64> {
    /// The matrix's own buffer (column-major, as a grid's), not copied.
    fn from_num(m: DMatrix<f64>) -> Grid<f64> {
        let (rows, cols) = m.shape();
        Grid {
            rows,
            cols,
            data: m.data.into(),
        }
    }
}

impl Grid<Expr> {
    fn of_sym(m: &Matrix) -> Grid<Expr> {
        let (r, c) = m.shape();
        Grid {
            rows: r,
            cols: c,
            data: (0..r * c).map(|k| m.entry(k % r, k / r).clone()).collect(),
        }
    }
}

impl<T: Clone> Grid<T> {
    /// The matrix grown to `rows × cols` in place, new places `zero`: new columns of as many
    /// rows are appended to the buffer (column-major), so a loop appending columns does not
    /// copy the matrix each time.
    fn regrow(&mut self, rows: usize, cols: usize, zero: &T) {
        if (rows, cols) == (self.rows, self.cols) {
            return;
        }
        if rows == self.rows {
            self.data.resize(rows * cols, zero.clone());
            self.cols = cols;
            return;
        }
        let mut data = vec![zero.clone(); rows * cols];
        for j in 0..self.cols {
            for i in 0..self.rows {
                data[i + j * rows] = self.data[i + j * self.rows].clone();
            }
        }
        *self = Grid { rows, cols, data };
    }
}

/// `m(want) = src`, MATLAB's rules: a scalar fills every place, a matrix must match, and the
/// target grows to take indexes past its end. Everything is checked before the first write,
/// so on an error `m` is as it was.
fn assign<T: Clone>(
    m: &mut Grid<T>,
    want: &[Option<Vec<usize>>],
    src: Grid<T>,
    zero: T,
    s: Span,
) -> R<()> {
    let one = src.data.len() == 1;
    // The size the assignment grows the matrix to, checked before anything is allocated.
    let (gr, gc) = match want {
        [Some(k)] => {
            let top = *k.iter().max().unwrap_or(&0);
            if m.data.is_empty() || m.rows == 1 {
                (1, top.max(m.cols))
            } else {
                (top.max(m.rows), 1)
            }
        }
        [a, b] => (
            a.as_ref()
                .and_then(|a| a.iter().max().copied())
                .unwrap_or(0)
                .max(m.rows),
            b.as_ref()
                .and_then(|b| b.iter().max().copied())
                .unwrap_or(0)
                .max(m.cols),
        ),
        _ => (m.rows, m.cols),
    };
    super::limits::check(gr, gc, s)?;
    match want {
        [Some(k)] => {
            let top = *k.iter().max().unwrap_or(&0);
            if !m.data.is_empty() && top > m.data.len() && m.rows != 1 && m.cols != 1 {
                return err(
                    s,
                    format!("index {top} is out of range 1..{}", m.data.len()),
                );
            }
            if !one && src.data.len() != k.len() {
                return err(
                    s,
                    format!("{} indexes but {} values", k.len(), src.data.len()),
                );
            }
        }
        [a, b] => {
            let (ra, rb) = (
                a.as_ref().map_or(m.rows, Vec::len),
                b.as_ref().map_or(m.cols, Vec::len),
            );
            if !one && src.shape() != (ra, rb) && src.data.len() != ra * rb {
                return err(
                    s,
                    format!(
                        "assigning {}x{} values into {}x{} places",
                        src.rows, src.cols, ra, rb
                    ),
                );
            }
        }
        [None] => {
            if !one && src.data.len() != m.data.len() {
                return err(s, "A(:) = v needs as many values as A has elements");
            }
        }
        _ => return err(s, "use one or two indexes: A(k) = v or A(i, j) = v"),
    }
    let value = |n: usize| src.data[if one { 0 } else { n }].clone();
    match want {
        [Some(k)] => {
            let top = *k.iter().max().unwrap_or(&0);
            if m.data.is_empty() {
                m.regrow(1, top, &zero);
            } else if top > m.data.len() {
                if m.rows == 1 {
                    m.regrow(1, top, &zero);
                } else {
                    m.regrow(top, 1, &zero);
                }
            }
            for (n, i) in k.iter().enumerate() {
                m.data[i - 1] = value(n);
            }
        }
        [a, b] => {
            let a = a.clone().unwrap_or_else(|| (1..=m.rows).collect());
            let b = b.clone().unwrap_or_else(|| (1..=m.cols).collect());
            let (r, c) = (
                m.rows.max(*a.iter().max().unwrap_or(&0)),
                m.cols.max(*b.iter().max().unwrap_or(&0)),
            );
            m.regrow(r, c, &zero);
            for (jj, j) in b.iter().enumerate() {
                for (ii, i) in a.iter().enumerate() {
                    m.data[(i - 1) + (j - 1) * m.rows] = value(ii + jj * a.len());
                }
            }
        }
        _ => {
            for k in 0..m.data.len() {
                m.data[k] = value(k);
            }
        }
    }
    Ok(())
}

/// The entries `ix` picks from a matrix of `shape` (`get(i, j)`, 0-based), built row-major
/// by `make(rows, cols, data)`: `A(k)` keeps a row vector's orientation, else a column.
fn pick<T, M>(
    shape: (usize, usize),
    ix: &[Vec<usize>],
    get: impl Fn(usize, usize) -> T,
    make: impl Fn(usize, usize, Vec<T>) -> M,
) -> M {
    match ix {
        [k] => {
            let vals: Vec<T> = k
                .iter()
                .map(|i| get((i - 1) % shape.0, (i - 1) / shape.0))
                .collect();
            let n = vals.len();
            if shape.0 == 1 {
                make(1, n, vals)
            } else {
                make(n, 1, vals)
            }
        }
        [a, b] => {
            let mut d = Vec::with_capacity(a.len() * b.len());
            for i in a {
                for j in b {
                    d.push(get(i - 1, j - 1));
                }
            }
            make(a.len(), b.len(), d)
        }
        _ => unreachable!("one or two index lists"),
    }
}
