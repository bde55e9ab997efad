//! MATLAB's core array functions beside the chapter's, as a user with point sets reaches for
//! them: tests (`isnan`, `isinf`, `isfinite`, `isempty`, `isequal`, each logical, and
//! `logical(x)`), reductions of each column or along
//! a dimension (`sum`, `prod`, `mean`, `median`, `std`, `var`, `max`, `min`, `any`, `all`,
//! `[m, i] = max(…)`), the elementwise `max(a, b)` / `min(a, b)`, `cumsum` / `cumprod`,
//! `sort` (`[B, I] = sort(…)`), `find`, `vecnorm`, and `reshape`, `repmat`, `fliplr`,
//! `flipud`. Each works on the matrix's column-major buffer, a column a slice of it, so a
//! 3×10⁶ point set takes milliseconds.
//!
//! ```
//! use pose::session::Session;
//! let mut s = Session::new();
//! s.run("P = [1 4 2; 0 0 2]; c = mean(P, 2); [m, i] = max(P(1, :)); n = vecnorm(P);")
//!     .unwrap();
//! s.run("disp([c' m i])").unwrap();
//! assert_eq!(s.take_output(), "    2.3333    0.6667    4.0000    2.0000\n");
//! ```

use super::args::Args;
use super::value::{yes, Mat, Value};
use super::{err, R};
use nalgebra::DMatrix;
use pose_sym::lang::ast::Span;

/// The numeric side of one of this module's functions, or `None` for another name.
pub(super) fn function(name: &str, a: &mut Args, nargout: usize) -> R<Option<Value>> {
    Ok(Some(match name {
        "isnan" | "isinf" | "isfinite" => {
            a.count(&[1])?;
            let m = a.mat(0)?;
            Value::Num(Mat::mask(match name {
                "isnan" => m.map(|x| truth(x.is_nan())),
                "isinf" => m.map(|x| truth(x.is_infinite())),
                _ => m.map(|x| truth(x.is_finite())),
            }))
        }
        "isempty" => {
            a.arity(&[1])?;
            yes(match a.val(0) {
                Value::Num(m) => m.is_empty(),
                Value::Str(t) => t.is_empty(),
                Value::Array(v) => v.is_empty(),
                _ => false,
            })
        }
        "isequal" => {
            // Same class, shape and values (NaN equal to nothing), as MATLAB's.
            if a.len() < 2 {
                return a.fail(
                    0,
                    format!("isequal needs at least 2 arguments, got {}", a.len()),
                );
            }
            let first = a.val(0);
            yes((1..a.len()).all(|i| match (first, a.val(i)) {
                (Value::Num(x), Value::Num(y)) => {
                    x.shape() == y.shape() && x.iter().zip(y.iter()).all(|(p, q)| p == q)
                }
                (x, y) => x == y,
            }))
        }
        "logical" => {
            a.count(&[1])?;
            let m = a.mat(0)?;
            if let Some(k) = m.iter().position(|x| x.is_nan()) {
                return a.fail(
                    0,
                    format!(
                        "logical: element {} is NaN, which is neither true nor false",
                        k + 1
                    ),
                );
            }
            Value::Num(Mat::logical(m.into_owned()))
        }
        "max" | "min" if a.len() == 2 => {
            // Elementwise, with scalar expansion; a number wins over NaN, as in MATLAB.
            let (x, y) = (a.mat(0)?, a.mat(1)?);
            let f = if name == "max" { f64::max } else { f64::min };
            match super::eval::elementwise(&x, &y, f) {
                Some(m) => Value::Num(m.into()),
                None => {
                    let (p, q) = (x.shape(), y.shape());
                    return a.fail(
                        1,
                        format!(
                            "{name}: shapes {}x{} and {}x{} do not match",
                            p.0, p.1, q.0, q.1
                        ),
                    );
                }
            }
        }
        "sum" | "prod" | "mean" | "median" | "std" | "var" | "max" | "min" | "any" | "all" => {
            reduce(name, a, nargout)?
        }
        "cumsum" | "cumprod" | "sort" => {
            let descend = name == "sort" && a.flag("descend");
            if name == "sort" {
                a.flag("ascend");
            }
            a.count(&[1, 2])?;
            let m = a.mat(0)?;
            let dim = dimension(a, 1)?;
            let mut places: Vec<f64> = Vec::new();
            let out = along_each(&m, dim, |v| match name {
                "cumsum" => running(v, |s, x| s + x),
                "cumprod" => running(v, |s, x| s * x),
                // The values alone where no one asks where they came from (1M: 49-64 ms,
                // against 229-297 through their indices).
                _ if nargout < 2 => sorted_values(v, descend),
                _ => {
                    let (sorted, index) = sorted(v, descend);
                    places.extend(index.into_iter().map(|i| i as f64 + 1.0));
                    sorted
                }
            });
            if name == "sort" && nargout >= 2 {
                let (r, c) = out.shape();
                let index = if places.len() != out.len() {
                    // Along a dimension past 2: each element is its own, first.
                    DMatrix::from_element(r, c, 1.0)
                } else if along_rows(&m, dim) {
                    // Gathered row by row, as `along_each` took them.
                    DMatrix::from_vec(c, r, places).transpose()
                } else {
                    DMatrix::from_vec(r, c, places)
                };
                Value::List(vec![Value::Num(out.into()), Value::Num(index.into())])
            } else {
                Value::Num(out.into())
            }
        }
        "find" => {
            a.count(&[1, 2])?;
            let m = a.mat(0)?;
            let most = match a.len() {
                2 => {
                    let k = a.num(1)?;
                    if k.fract() != 0.0 || k < 0.0 {
                        return a.fail(
                            1,
                            format!("find: the count must be a whole number, not {k}"),
                        );
                    }
                    k as usize
                }
                _ => usize::MAX,
            };
            let at: Vec<usize> = (0..m.len())
                .filter(|&i| m.as_slice()[i] != 0.0)
                .take(most)
                .collect();
            let column = |v: Vec<f64>| -> Value {
                let n = v.len();
                Value::Num(
                    if m.nrows() == 1 {
                        DMatrix::from_vec(1, n, v)
                    } else {
                        DMatrix::from_vec(n, 1, v)
                    }
                    .into(),
                )
            };
            let r = m.nrows().max(1);
            match nargout {
                0 | 1 => column(at.iter().map(|&i| i as f64 + 1.0).collect()),
                n => {
                    let mut out = vec![
                        column(at.iter().map(|&i| (i % r) as f64 + 1.0).collect()),
                        column(at.iter().map(|&i| (i / r) as f64 + 1.0).collect()),
                    ];
                    if n >= 3 {
                        out.push(column(at.iter().map(|&i| m.as_slice()[i]).collect()));
                    }
                    Value::List(out)
                }
            }
        }
        "vecnorm" => {
            a.count(&[1, 2, 3])?;
            let m = a.mat(0)?;
            let p = if a.len() >= 2 { a.num(1)? } else { 2.0 };
            if p.is_nan() || p <= 0.0 {
                return a.fail(
                    1,
                    format!("vecnorm: the norm's p must be positive (or Inf), not {p}"),
                );
            }
            let dim = match a.len() {
                3 => dimension(a, 2)?,
                _ if m.nrows() == 1 => Some(2),
                _ => Some(1),
            };
            let norm = |v: &[f64]| -> f64 {
                if p == 2.0 {
                    v.iter().map(|x| x * x).sum::<f64>().sqrt()
                } else if p == 1.0 {
                    v.iter().map(|x| x.abs()).sum()
                } else if p.is_infinite() {
                    v.iter().fold(0.0, |s: f64, x| s.max(x.abs()))
                } else {
                    v.iter().map(|x| x.abs().powf(p)).sum::<f64>().powf(1.0 / p)
                }
            };
            let (v, shape) = along(&m, dim, norm);
            Value::Num(DMatrix::from_vec(shape.0, shape.1, v).into())
        }
        "reshape" => {
            a.count(&[2, 3])?;
            let m = a.mat(0)?;
            let (r, c) = sizes(a, m.len())?;
            if r * c != m.len() {
                return a.fail(
                    1,
                    format!("reshape: {} elements cannot make a {r}x{c} matrix", m.len()),
                );
            }
            Value::Num(DMatrix::from_vec(r, c, m.as_slice().to_vec()).into())
        }
        "repmat" => {
            a.count(&[2, 3])?;
            let m = a.mat(0)?;
            let (tr, tc) = sizes(a, 0)?;
            let (r, c) = (m.nrows(), m.ncols());
            let (or, oc) = (r.saturating_mul(tr), c.saturating_mul(tc));
            super::limits::check(or, oc, a.span)?;
            let mut out = Vec::with_capacity(or * oc);
            for j in 0..oc {
                let col = &m.as_slice()[(j % c) * r..(j % c + 1) * r];
                for _ in 0..tr {
                    out.extend_from_slice(col);
                }
            }
            Value::Num(DMatrix::from_vec(or, oc, out).into())
        }
        "fliplr" | "flipud" => {
            a.count(&[1])?;
            let m = a.mat(0)?;
            let (r, c) = m.shape();
            Value::Num(
                if name == "fliplr" {
                    DMatrix::from_fn(r, c, |i, j| m[(i, c - 1 - j)])
                } else {
                    DMatrix::from_fn(r, c, |i, j| m[(r - 1 - i, j)])
                }
                .into(),
            )
        }
        _ => return Ok(None),
    }))
}

/// MATLAB's refusal to read NaN as a truth value (`if NaN`, `~NaN`, `NaN & 1`, `NaN && 1`:
/// "NaN's cannot be converted to logicals"): the error naming the first NaN element.
pub(super) fn no_nan_truth(m: &nalgebra::DMatrix<f64>, what: &str, s: Span) -> R<()> {
    match m.iter().position(|x| x.is_nan()) {
        None => Ok(()),
        Some(_) if m.len() == 1 => err(
            s,
            format!(
                "{what}: NaN cannot be converted to a logical value (it is neither true nor false)"
            ),
        ),
        Some(k) => err(
            s,
            format!(
                "{what}: element {} is NaN, which cannot be converted to a logical value",
                k + 1
            ),
        ),
    }
}

/// 1 for true, 0 for false: MATLAB's logical values as numbers.
pub(super) fn truth(c: bool) -> f64 {
    if c {
        1.0
    } else {
        0.0
    }
}

/// The reductions: each column of a matrix (a vector whole), or along `dim` (the last
/// argument; `max(A, [], dim)` for the extrema, `std(A, w, dim)` with w = 0 for n − 1 and 1
/// for n). `[m, i] = max(…)` and `min` also give where each extreme is (the first, NaN
/// skipped: all NaN gives NaN at 1).
fn reduce(name: &str, a: &mut Args, nargout: usize) -> R<Value> {
    let extremum = matches!(name, "max" | "min");
    let spread = matches!(name, "std" | "var");
    a.count(if extremum || spread {
        &[1, 2, 3]
    } else {
        &[1, 2]
    })?;
    // (Two arguments to max and min are the elementwise form, taken before this.)
    let m = a.mat(0)?;
    if m.is_empty() {
        return match name {
            "any" => Ok(yes(false)),
            "all" => Ok(yes(true)),
            _ => a.fail(0, format!("{name} of an empty matrix")),
        };
    }
    let mut w = 0.0;
    if a.len() >= 2 && (extremum || spread) {
        let second = a.mat(1)?;
        match (extremum, second.len()) {
            (true, 0) => {}
            (true, _) => {
                return a.fail(
                    1,
                    format!("{name}(A, [], dim): the second argument must be []"),
                )
            }
            (false, 0) => {}
            (false, 1) if second[(0, 0)] == 0.0 || second[(0, 0)] == 1.0 => w = second[(0, 0)],
            _ => return a.fail(1, format!("{name}(A, w): w must be 0 (n - 1) or 1 (n)")),
        }
    }
    // The dimension is the last argument: (A, dim), or (A, [], dim) and (A, w, dim); a
    // vector's default is along it, a matrix's down its columns.
    let dim = dimension(a, if extremum || spread { 2 } else { 1 })?;
    let dim = dim.or(if m.nrows() == 1 { Some(2) } else { Some(1) });
    if extremum && nargout >= 2 {
        let (best, shape) = along(&m, dim, |v| extreme(v, name == "max"));
        let value = best.iter().map(|b| b.0).collect();
        let index = best.iter().map(|b| b.1 as f64 + 1.0).collect();
        return Ok(Value::List(vec![
            Value::Num(DMatrix::from_vec(shape.0, shape.1, value).into()),
            Value::Num(DMatrix::from_vec(shape.0, shape.1, index).into()),
        ]));
    }
    let f = |v: &[f64]| -> f64 {
        match name {
            "sum" => v.iter().sum(),
            "prod" => v.iter().product(),
            "mean" => v.iter().sum::<f64>() / v.len() as f64,
            "median" => median(v),
            "std" => variance(v, w).sqrt(),
            "var" => variance(v, w),
            "max" | "min" => extreme(v, name == "max").0,
            "any" => truth(v.iter().any(|x| *x != 0.0 && !x.is_nan())),
            _ => truth(v.iter().all(|x| *x != 0.0)),
        }
    };
    let (v, shape) = along(&m, dim, f);
    let out = DMatrix::from_vec(shape.0, shape.1, v);
    Ok(Value::Num(if matches!(name, "any" | "all") {
        Mat::mask(out)
    } else {
        out.into()
    }))
}

/// Argument `i` as a dimension (1 down the columns, 2 along the rows, more: each element),
/// or `None` if there is no argument `i`.
fn dimension(a: &Args, i: usize) -> R<Option<usize>> {
    if i >= a.len() {
        return Ok(None);
    }
    let d = a.num(i)?;
    if d.fract() != 0.0 || d < 1.0 {
        return a.fail(
            i,
            format!(
                "{}: the dimension must be a positive whole number, not {d}",
                a.name
            ),
        );
    }
    Ok(Some(d as usize))
}

/// Whether a vector-preserving function (cumsum, sort) of `m` runs along its rows.
fn along_rows(m: &DMatrix<f64>, dim: Option<usize>) -> bool {
    dim == Some(2) || (dim.is_none() && m.nrows() == 1)
}

/// `f` of each column of `m` (`dim` 1), of each row (2), or of each element alone (3 and
/// more), with the shape of the result.
fn along<T>(
    m: &DMatrix<f64>,
    dim: Option<usize>,
    f: impl Fn(&[f64]) -> T,
) -> (Vec<T>, (usize, usize)) {
    let (r, c) = m.shape();
    match dim {
        Some(1) => (
            (0..c)
                .map(|j| f(&m.as_slice()[j * r..(j + 1) * r]))
                .collect(),
            (1, c),
        ),
        Some(2) => {
            let t = m.transpose();
            (
                (0..r)
                    .map(|i| f(&t.as_slice()[i * c..(i + 1) * c]))
                    .collect(),
                (r, 1),
            )
        }
        _ => (m.iter().map(|x| f(&[*x])).collect(), (r, c)),
    }
}

/// `f` of each column of `m`, or each row (`along_rows`), each giving as many values as it
/// takes, in `m`'s shape; along a dimension past 2, `m` as it is.
fn along_each(
    m: &DMatrix<f64>,
    dim: Option<usize>,
    mut f: impl FnMut(&[f64]) -> Vec<f64>,
) -> DMatrix<f64> {
    let (r, c) = m.shape();
    if m.is_empty() || dim.is_some_and(|d| d > 2) {
        return m.clone();
    }
    if along_rows(m, dim) {
        let t = m.transpose();
        let v: Vec<f64> = (0..r)
            .flat_map(|i| f(&t.as_slice()[i * c..(i + 1) * c]))
            .collect();
        DMatrix::from_vec(c, r, v).transpose()
    } else {
        let v: Vec<f64> = (0..c)
            .flat_map(|j| f(&m.as_slice()[j * r..(j + 1) * r]))
            .collect();
        DMatrix::from_vec(r, c, v)
    }
}

/// The running totals of `v` under `op`.
fn running(v: &[f64], op: impl Fn(f64, f64) -> f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(v.len());
    let mut acc = None;
    for &x in v {
        let s = acc.map_or(x, |s| op(s, x));
        out.push(s);
        acc = Some(s);
    }
    out
}

/// MATLAB's sorting order: ascending, or descending, with NaN last ascending and first
/// descending.
fn order(x: f64, y: f64, descend: bool) -> std::cmp::Ordering {
    use std::cmp::Ordering::{Equal, Greater, Less};
    match (x.is_nan(), y.is_nan()) {
        (true, true) => Equal,
        (true, false) => {
            if descend {
                Less
            } else {
                Greater
            }
        }
        (false, true) => {
            if descend {
                Greater
            } else {
                Less
            }
        }
        _ if descend => y.partial_cmp(&x).expect("not NaN"),
        _ => x.partial_cmp(&y).expect("not NaN"),
    }
}

/// `v` sorted in [`order`]: by IEEE total order with every NaN made a positive quiet one,
/// so NaN goes last, then reversed for descending (equal values are indistinguishable but
/// for the sign of zero, which this orders −0 before +0 ascending).
fn sorted_values(v: &[f64], descend: bool) -> Vec<f64> {
    let mut s: Vec<f64> = v
        .iter()
        .map(|x| if x.is_nan() { f64::NAN } else { *x })
        .collect();
    s.sort_unstable_by(f64::total_cmp);
    if descend {
        s.reverse();
    }
    s
}

/// `v` sorted (stably) in [`order`], and where each value came from.
fn sorted(v: &[f64], descend: bool) -> (Vec<f64>, Vec<usize>) {
    let mut index: Vec<usize> = (0..v.len()).collect();
    index.sort_by(|&i, &j| order(v[i], v[j], descend));
    (index.iter().map(|&i| v[i]).collect(), index)
}

/// The middle value of `v` (the mean of the two middle ones for an even count); NaN if any
/// entry is NaN.
fn median(v: &[f64]) -> f64 {
    if v.iter().any(|x| x.is_nan()) {
        return f64::NAN;
    }
    let s = sorted_values(v, false);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        (s[n / 2 - 1] + s[n / 2]) / 2.0
    }
}

/// The variance of `v` about its mean, divided by n − 1 (`w` 0; 0 for one value) or n (1).
fn variance(v: &[f64], w: f64) -> f64 {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let ss: f64 = v.iter().map(|x| (x - mean) * (x - mean)).sum();
    if w == 1.0 {
        ss / n
    } else if v.len() == 1 {
        0.0
    } else {
        ss / (n - 1.0)
    }
}

/// The largest (or smallest) value of `v` and where it first is, NaN skipped; all NaN gives
/// NaN at 0.
fn extreme(v: &[f64], max: bool) -> (f64, usize) {
    let mut best: Option<(f64, usize)> = None;
    for (i, &x) in v.iter().enumerate() {
        if x.is_nan() {
            continue;
        }
        if best.is_none_or(|(b, _)| if max { x > b } else { x < b }) {
            best = Some((x, i));
        }
    }
    best.unwrap_or((f64::NAN, 0))
}

/// The sizes of `reshape(A, m, n)` / `reshape(A, [m n])` (one of them `[]`: as many as
/// `total` elements make) and `repmat(A, m, n)` / `repmat(A, [m n])` / `repmat(A, n)`.
fn sizes(a: &Args, total: usize) -> R<(usize, usize)> {
    let whole = |i: usize, x: f64| -> R<usize> {
        if x.fract() != 0.0 || x < 0.0 || x > super::limits::MAX_ELEMENTS as f64 {
            return a.fail(
                i,
                format!(
                    "{}: a size must be a whole number from 0 to {}, not {x}",
                    a.name,
                    super::limits::MAX_ELEMENTS
                ),
            );
        }
        Ok(x as usize)
    };
    let given: Vec<(usize, Option<f64>)> = if a.len() == 3 {
        // Each a number, or `[]` for reshape's size that fits.
        (1..3)
            .map(|i| match &*a.mat(i)? {
                m if m.is_empty() => Ok((i, None)),
                m if m.len() == 1 => Ok((i, Some(m[0]))),
                _ => a.fail(i, format!("{}: a size must be one number", a.name)),
            })
            .collect::<R<_>>()?
    } else {
        let v = a.mat(1)?;
        match v.len() {
            1 if a.name == "repmat" => vec![(1, Some(v[0])), (1, Some(v[0]))],
            2 => vec![(1, Some(v[0])), (1, Some(v[1]))],
            _ => return a.fail(1, format!("{}: give the sizes as m, n or [m n]", a.name)),
        }
    };
    let mut out = [0usize; 2];
    let mut open = None;
    for (k, (i, x)) in given.into_iter().enumerate() {
        match x {
            Some(x) => out[k] = whole(i, x)?,
            None if a.name == "reshape" && open.is_none() => open = Some(k),
            None => return a.fail(i, format!("{}: a size must be a number", a.name)),
        }
    }
    if let Some(k) = open {
        let other = out[1 - k];
        if other == 0 || !total.is_multiple_of(other) {
            return a.fail(
                1,
                format!("reshape: {total} elements cannot be split into {other} parts"),
            );
        }
        out[k] = total / other;
    }
    Ok((out[0], out[1]))
}
