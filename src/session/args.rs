//! A call's evaluated arguments, with the checks every function needs: how many, which
//! shape, which options (`'deg'`, `'frame', '1'`).

use super::value::Value;
use super::{err, R};
use nalgebra::{DMatrix, Matrix3, Matrix4, Vector3};
use pose_sym::lang::ast::Span;

/// The arguments of one call.
pub(super) struct Args {
    pub name: String,
    pub span: Span,
    items: Vec<(Value, Span)>,
}

impl Args {
    /// The first argument, if there is one.
    pub fn vals_first(&self) -> Option<&Value> {
        self.items.first().map(|(v, _)| v)
    }

    pub fn new(name: &str, span: Span, items: Vec<(Value, Span)>) -> Args {
        Args {
            name: name.to_string(),
            span,
            items,
        }
    }

    /// Removes and returns the first argument.
    pub fn shift(&mut self) -> Option<(Value, Span)> {
        (!self.items.is_empty()).then(|| self.items.remove(0))
    }

    /// Removes and returns the first string argument left (a line style such as `'ko'`).
    pub fn take_str(&mut self) -> Option<String> {
        let i = self
            .items
            .iter()
            .position(|x| matches!(x.0, Value::Str(_)))?;
        match self.items.remove(i).0 {
            Value::Str(s) => Some(s),
            _ => None,
        }
    }

    /// The number of (remaining) arguments.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The `i`th argument, if there is one.
    pub fn items_get(&self, i: usize) -> Option<Value> {
        self.items.get(i).map(|x| x.0.clone())
    }

    pub fn val(&self, i: usize) -> &Value {
        &self.items[i].0
    }

    pub fn span_of(&self, i: usize) -> Span {
        self.items.get(i).map_or(self.span, |x| x.1)
    }

    pub fn fail<T>(&self, i: usize, m: impl Into<String>) -> R<T> {
        err(self.span_of(i), m)
    }

    fn is_str(&self, i: usize, s: &str) -> bool {
        matches!(&self.items[i].0, Value::Str(x) if x.eq_ignore_ascii_case(s))
    }

    /// Removes a flag option such as `'deg'`; whether it was there.
    pub fn flag(&mut self, f: &str) -> bool {
        match (0..self.items.len()).find(|&i| self.is_str(i, f)) {
            Some(i) => {
                self.items.remove(i);
                true
            }
            None => false,
        }
    }

    /// Removes an option and its value, such as `'frame', '1'`.
    pub fn opt(&mut self, key: &str) -> R<Option<Value>> {
        let Some(i) = (0..self.items.len()).find(|&i| self.is_str(i, key)) else {
            return Ok(None);
        };
        if i + 1 >= self.items.len() {
            return err(
                self.items[i].1,
                format!("{}: option '{key}' needs a value after it", self.name),
            );
        }
        let v = self.items.remove(i + 1).0;
        self.items.remove(i);
        Ok(Some(v))
    }

    /// A string option's value, such as `'color', 'r'`.
    pub fn opt_str(&mut self, key: &str) -> R<Option<String>> {
        let at = self.span;
        match self.opt(key)? {
            None => Ok(None),
            Some(Value::Str(s)) => Ok(Some(s)),
            Some(v) => err(
                at,
                format!(
                    "{}: option '{key}' takes a string, not a {}",
                    self.name,
                    v.type_name()
                ),
            ),
        }
    }

    /// A numeric option's value, such as `'length', 0.5`.
    pub fn opt_num(&mut self, key: &str) -> R<Option<f64>> {
        let at = self.span;
        match self.opt(key)? {
            None => Ok(None),
            Some(Value::Num(m)) if m.len() == 1 => Ok(Some(m[(0, 0)])),
            Some(v) => err(
                at,
                format!(
                    "{}: option '{key}' takes a number, not a {}",
                    self.name,
                    v.type_name()
                ),
            ),
        }
    }

    /// Fails on a string argument that no option took.
    pub fn no_options(&self) -> R<()> {
        for (i, (v, s)) in self.items.iter().enumerate() {
            if let Value::Str(o) = v {
                return err(
                    *s,
                    format!("{}: unknown option '{o}' (argument {})", self.name, i + 1),
                );
            }
        }
        Ok(())
    }

    /// Fails unless the number of arguments is one of `ok`, or an option is left over.
    pub fn count(&self, ok: &[usize]) -> R<()> {
        self.no_options()?;
        self.arity(ok)
    }

    /// Fails unless the number of arguments is one of `ok` (strings count as arguments).
    pub fn arity(&self, ok: &[usize]) -> R<()> {
        if ok.contains(&self.items.len()) {
            return Ok(());
        }
        let want = match ok {
            [n] => format!("{n}"),
            _ => {
                let (last, rest) = ok.split_last().expect("non-empty");
                format!(
                    "{} or {last}",
                    rest.iter()
                        .map(|n| n.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
        };
        err(
            self.span,
            format!(
                "{} takes {want} argument{}, got {}",
                self.name,
                if ok == [1] { "" } else { "s" },
                self.items.len()
            ),
        )
    }

    /// Argument `i` as a numeric matrix (a pose object gives its matrix), borrowed where it
    /// is one: a million-column point set is not copied to be read.
    pub fn mat(&self, i: usize) -> R<std::borrow::Cow<'_, DMatrix<f64>>> {
        match self.items.get(i).map(|x| &x.0) {
            Some(Value::Num(m)) => Ok(std::borrow::Cow::Borrowed(m)),
            Some(Value::Pose(p)) => Ok(std::borrow::Cow::Owned(p.m())),
            Some(v) => self.fail(
                i,
                format!(
                    "argument {} of {} must be numeric, not a {}",
                    i + 1,
                    self.name,
                    v.type_name()
                ),
            ),
            None => err(
                self.span,
                format!("{} needs at least {} arguments", self.name, i + 1),
            ),
        }
    }

    /// Argument i as a scalar.
    pub fn num(&self, i: usize) -> R<f64> {
        let m = self.mat(i)?;
        if m.len() != 1 {
            return self.fail(
                i,
                format!(
                    "argument {} of {} must be a scalar, got {}x{}",
                    i + 1,
                    self.name,
                    m.nrows(),
                    m.ncols()
                ),
            );
        }
        Ok(m[(0, 0)])
    }

    /// Argument i as a vector of n elements (row or column).
    pub fn vecn(&self, i: usize, n: usize) -> R<Vec<f64>> {
        let m = self.mat(i)?;
        if m.len() != n || (m.nrows() != 1 && m.ncols() != 1) {
            return self.fail(
                i,
                format!(
                    "argument {} of {} must be a {n}-vector, got {}x{}",
                    i + 1,
                    self.name,
                    m.nrows(),
                    m.ncols()
                ),
            );
        }
        Ok(m.iter().copied().collect())
    }

    pub fn vec3(&self, i: usize) -> R<Vector3<f64>> {
        Ok(Vector3::from_vec(self.vecn(i, 3)?))
    }

    /// n scalars, or one n-vector.
    pub fn nums(&self, n: usize) -> R<Vec<f64>> {
        self.no_options()?;
        if self.items.len() == 1 && n > 1 {
            return self.vecn(0, n);
        }
        if self.items.len() != n && n == 1 {
            return err(
                self.span,
                format!("{} takes 1 argument, got {}", self.name, self.items.len()),
            );
        }
        if self.items.len() != n {
            return err(
                self.span,
                format!(
                    "{} takes {n} numbers (or one {n}-vector), got {} argument{}",
                    self.name,
                    self.items.len(),
                    if self.items.len() == 1 { "" } else { "s" }
                ),
            );
        }
        (0..n).map(|i| self.num(i)).collect()
    }

    /// Argument i as a square matrix of one of the sizes `n`.
    pub fn square(&self, i: usize, n: &[usize]) -> R<DMatrix<f64>> {
        let m = self.mat(i)?;
        if m.nrows() != m.ncols() || !n.contains(&m.nrows()) {
            let want = n
                .iter()
                .map(|k| format!("{k}x{k}"))
                .collect::<Vec<_>>()
                .join(" or ");
            return self.fail(
                i,
                format!(
                    "{} needs a {want} matrix, got {}x{}",
                    self.name,
                    m.nrows(),
                    m.ncols()
                ),
            );
        }
        Ok(m.into_owned())
    }

    /// Argument i as a 3D rotation: a 3×3 rotation matrix or the rotation of a 4×4
    /// transform, checked orthonormal with det +1.
    pub fn rot3(&self, i: usize) -> R<Matrix3<f64>> {
        let m = self.square(i, &[3, 4])?;
        let r = Matrix3::from_fn(|a, b| m[(a, b)]);
        self.check_rotation(i, r.transpose().as_slice(), 3)?;
        Ok(r)
    }

    /// Argument i as a 4×4 homogeneous transform, checked.
    pub fn transform3(&self, i: usize) -> R<Matrix4<f64>> {
        let m = self.square(i, &[4])?;
        let t = Matrix4::from_fn(|a, b| m[(a, b)]);
        let r = Matrix3::from_fn(|a, b| m[(a, b)]);
        self.check_rotation(i, r.transpose().as_slice(), 3)?;
        self.check_bottom(i, &m)?;
        Ok(t)
    }

    /// Fails unless row-major `r` is a rotation.
    pub fn check_rotation(&self, i: usize, r: &[f64], n: usize) -> R<()> {
        pose_runtime::group::check_rotation(r, n)
            .or_else(|e| self.fail(i, format!("argument {} of {}: {e}", i + 1, self.name)))
    }

    /// Fails unless the bottom row of a homogeneous matrix is [0 … 0 1].
    pub fn check_bottom(&self, i: usize, m: &DMatrix<f64>) -> R<()> {
        let n = m.nrows();
        let dev = (0..n)
            .map(|j| (m[(n - 1, j)] - if j == n - 1 { 1.0 } else { 0.0 }).abs())
            .fold(0.0, f64::max);
        if dev > pose_runtime::group::ORTHONORMAL_TOLERANCE || dev.is_nan() {
            return self.fail(
                i,
                format!(
                    "argument {} of {}: not a homogeneous transform: the bottom row is {dev:.3e} from [0 ... 0 1]",
                    i + 1,
                    self.name
                ),
            );
        }
        Ok(())
    }
}

impl From<Args> for Vec<(Value, Span)> {
    fn from(a: Args) -> Vec<(Value, Span)> {
        a.items
    }
}
