//! Small symbolic matrices, with the structure the chapter relies on.
//!
//! A [`Matrix`] remembers whether it is known to be a rotation (SO(n)) or a rigid-body
//! transform (SE(n) in homogeneous form). Products of rotations are rotations, products of
//! rigid transforms are rigid transforms, and the inverse of either is structural — `Rᵀ` and
//! `[Rᵀ −Rᵀt; 0 1]` (Eq. 2.25) — rather than an adjugate over a determinant. A square matrix
//! also remembers how it was built as a product of the chapter's generators (its
//! [`Word`]), which is what the simplifier reasons with before entries.

use crate::expr::Expr;
use crate::word::Word;
use std::fmt;
use std::sync::Arc;

/// What is known about a matrix's structure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// Nothing beyond its entries.
    General,
    /// An orthonormal matrix with determinant +1.
    Rotation,
    /// A homogeneous `[R t; 0 1]` with `R` a rotation.
    Rigid,
}

/// A shape or value error in a matrix operation, with the shapes involved.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MatrixError {
    /// The operands' shapes do not fit the operation.
    Shape {
        /// The operation.
        op: &'static str,
        /// The left operand's shape.
        left: (usize, usize),
        /// The right operand's shape.
        right: (usize, usize),
    },
    /// The operation needs a square matrix.
    NotSquare {
        /// The operation.
        op: &'static str,
        /// The shape given.
        shape: (usize, usize),
    },
    /// The matrix is singular (its determinant simplifies to zero).
    Singular,
    /// An index is outside the matrix.
    Index {
        /// The row asked for (1-based).
        row: usize,
        /// The column asked for (1-based).
        col: usize,
        /// The shape.
        shape: (usize, usize),
    },
    /// Rows of a literal have different lengths.
    Ragged,
    /// A determinant or inverse by cofactor expansion past [`MAX_EXPANDED`] rows (its terms
    /// grow as n!).
    TooLarge {
        /// The operation.
        op: &'static str,
        /// The matrix's order.
        n: usize,
    },
}

/// The largest general matrix whose determinant or inverse is expanded symbolically: an 8x8
/// has 40,320 terms, a 12x12 half a billion.
pub const MAX_EXPANDED: usize = 8;

impl fmt::Display for MatrixError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MatrixError::Shape { op, left, right } => write!(
                f,
                "{op}: shapes {}x{} and {}x{} do not fit",
                left.0, left.1, right.0, right.1
            ),
            MatrixError::NotSquare { op, shape } => {
                write!(f, "{op} needs a square matrix, got {}x{}", shape.0, shape.1)
            }
            MatrixError::Singular => write!(f, "matrix is singular (its determinant is 0)"),
            MatrixError::Index { row, col, shape } => write!(
                f,
                "index ({row},{col}) is outside a {}x{} matrix",
                shape.0, shape.1
            ),
            MatrixError::Ragged => write!(f, "rows have different numbers of columns"),
            MatrixError::TooLarge { op, n } => write!(
                f,
                "{op} of a general {n}x{n} matrix: at most {MAX_EXPANDED}x{MAX_EXPANDED} symbolically (its expansion has n! terms; substitute numbers first)"
            ),
        }
    }
}

impl std::error::Error for MatrixError {}

/// A dense symbolic matrix, row-major.
///
/// ```
/// use pose_sym::{construct::rotz, matrix::{Kind, Matrix}, Expr};
/// let r = rotz(&Expr::sym("a"));
/// assert_eq!(r.kind(), Kind::Rotation);
/// assert_eq!(r.inverse().unwrap(), r.transpose());
/// assert_eq!(Matrix::identity(3).trace().unwrap(), Expr::int(3));
/// ```
#[derive(Clone, Debug, Eq)]
pub struct Matrix {
    rows: usize,
    cols: usize,
    data: Vec<Expr>,
    kind: Kind,
    /// How it was built, when that says more than its entries (`None`: only itself).
    word: Option<Arc<Word>>,
}

impl Matrix {
    /// A matrix from row-major entries. Panics if `data.len() != rows * cols`.
    pub fn new(rows: usize, cols: usize, data: Vec<Expr>) -> Matrix {
        assert_eq!(
            data.len(),
            rows * cols,
            "matrix data does not fit its shape"
        );
        Matrix {
            rows,
            cols,
            data,
            kind: Kind::General,
            word: None,
        }
    }

    /// A matrix from rows; an error if they have different lengths.
    pub fn from_rows(rows: Vec<Vec<Expr>>) -> Result<Matrix, MatrixError> {
        let r = rows.len();
        let c = rows.first().map_or(0, Vec::len);
        if rows.iter().any(|row| row.len() != c) {
            return Err(MatrixError::Ragged);
        }
        Ok(Matrix::new(r, c, rows.into_iter().flatten().collect()))
    }

    /// A column vector.
    pub fn column(v: Vec<Expr>) -> Matrix {
        Matrix::new(v.len(), 1, v)
    }

    /// The `n`×`n` identity (a rotation; its word is empty).
    pub fn identity(n: usize) -> Matrix {
        let mut m = Matrix::zeros(n, n);
        for i in 0..n {
            m.data[i * n + i] = Expr::one();
        }
        m.kind = Kind::Rotation;
        m.word = Some(Arc::new(Word::identity(n)));
        m
    }

    /// A matrix of zeros.
    pub fn zeros(rows: usize, cols: usize) -> Matrix {
        Matrix::new(rows, cols, vec![Expr::zero(); rows * cols])
    }

    /// The same matrix, declared to have structure `kind`.
    ///
    /// The declaration is trusted: it selects the structural inverse.
    pub fn with_kind(mut self, kind: Kind) -> Matrix {
        self.kind = kind;
        self
    }

    /// Its structure.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// How it was built as a product of the chapter's generators (see [`crate::word`]): the
    /// recorded word, or for a square matrix with none the word of the matrix itself.
    /// `None` for a matrix that is not square.
    ///
    /// ```
    /// use pose_sym::{construct::*, Expr};
    /// let r = rpy2r(&Expr::sym("r"), &Expr::sym("p"), &Expr::sym("y"), RpyOrder::Zyx);
    /// assert_eq!(r.word().unwrap().to_string(), "rotz(y)*roty(p)*rotx(r)");
    /// ```
    pub fn word(&self) -> Option<Word> {
        match &self.word {
            Some(w) => Some((**w).clone()),
            None if self.rows == self.cols => Some(Word::atom(self)),
            None => None,
        }
    }

    /// The recorded word, if one says more than the matrix itself.
    pub(crate) fn known_word(&self) -> Option<&Word> {
        self.word.as_deref()
    }

    /// The same matrix without its word.
    pub(crate) fn without_word(&self) -> Matrix {
        Matrix {
            word: None,
            ..self.clone()
        }
    }

    /// The same matrix recorded as built by `w` (which must multiply out to its entries).
    pub(crate) fn with_word(mut self, w: Option<Word>) -> Matrix {
        self.word = w.filter(|w| !w.is_opaque()).map(Arc::new);
        self
    }

    /// (rows, columns).
    pub fn shape(&self) -> (usize, usize) {
        (self.rows, self.cols)
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Whether it has one column or one row.
    pub fn is_vector(&self) -> bool {
        self.rows == 1 || self.cols == 1
    }

    /// The entries, row-major.
    pub fn entries(&self) -> &[Expr] {
        &self.data
    }

    /// The same shape, structure and word with new entries — equal in value to the old ones
    /// (a simplified form): the structure and the word are kept, not checked. To change
    /// values use [`Matrix::new`] or [`Matrix::map`], which drop them.
    pub fn with_entries(&self, data: Vec<Expr>) -> Matrix {
        Matrix {
            data,
            ..self.clone()
        }
    }

    /// Entry (i, j), 0-based. Panics out of range; see [`Matrix::get`].
    pub fn entry(&self, i: usize, j: usize) -> &Expr {
        &self.data[i * self.cols + j]
    }

    /// Entry (row, col), 1-based as in MATLAB, or an error naming the index.
    pub fn get(&self, row: usize, col: usize) -> Result<&Expr, MatrixError> {
        if row == 0 || col == 0 || row > self.rows || col > self.cols {
            return Err(MatrixError::Index {
                row,
                col,
                shape: self.shape(),
            });
        }
        Ok(self.entry(row - 1, col - 1))
    }

    /// The rows as vectors of entries.
    pub fn to_rows(&self) -> Vec<Vec<Expr>> {
        self.data
            .chunks(self.cols.max(1))
            .map(<[Expr]>::to_vec)
            .collect()
    }

    /// Applies `f` to every entry (the structure is dropped).
    pub fn map(&self, f: impl Fn(&Expr) -> Expr) -> Matrix {
        Matrix::new(self.rows, self.cols, self.data.iter().map(f).collect())
    }

    /// The transpose (a rotation stays a rotation).
    pub fn transpose(&self) -> Matrix {
        let word = self.word().and_then(|w| w.transpose());
        self.transpose_entries().with_word(word)
    }

    /// The transpose without a word.
    pub(crate) fn transpose_entries(&self) -> Matrix {
        let mut d = Vec::with_capacity(self.data.len());
        for j in 0..self.cols {
            for i in 0..self.rows {
                d.push(self.entry(i, j).clone());
            }
        }
        Matrix {
            rows: self.cols,
            cols: self.rows,
            data: d,
            kind: if self.kind == Kind::Rotation {
                Kind::Rotation
            } else {
                Kind::General
            },
            word: None,
        }
    }

    /// The element-wise sum.
    pub fn try_add(&self, o: &Matrix) -> Result<Matrix, MatrixError> {
        self.zip(o, "+", |a, b| a + b)
    }

    /// The element-wise difference.
    pub fn try_sub(&self, o: &Matrix) -> Result<Matrix, MatrixError> {
        self.zip(o, "-", |a, b| a - b)
    }

    fn zip(
        &self,
        o: &Matrix,
        op: &'static str,
        f: impl Fn(&Expr, &Expr) -> Expr,
    ) -> Result<Matrix, MatrixError> {
        if self.shape() != o.shape() {
            return Err(MatrixError::Shape {
                op,
                left: self.shape(),
                right: o.shape(),
            });
        }
        Ok(Matrix::new(
            self.rows,
            self.cols,
            self.data
                .iter()
                .zip(&o.data)
                .map(|(a, b)| f(a, b))
                .collect(),
        ))
    }

    /// Every entry times `s`.
    pub fn scale(&self, s: &Expr) -> Matrix {
        self.map(|e| e * s)
    }

    /// The matrix product; rotation × rotation is a rotation, rigid × rigid is rigid, and the
    /// product of two square matrices records the product of their words.
    pub fn try_mul(&self, o: &Matrix) -> Result<Matrix, MatrixError> {
        if self.cols != o.rows {
            return Err(MatrixError::Shape {
                op: "*",
                left: self.shape(),
                right: o.shape(),
            });
        }
        let word = match (self.word(), o.word()) {
            (Some(a), Some(b)) => a.concat(&b),
            _ => None,
        };
        Ok(self.mul_entries(o).with_word(word))
    }

    /// The product's entries and structure, without a word. The shapes must fit.
    pub(crate) fn mul_entries(&self, o: &Matrix) -> Matrix {
        let mut d = Vec::with_capacity(self.rows * o.cols);
        for i in 0..self.rows {
            for j in 0..o.cols {
                let terms = (0..self.cols)
                    .map(|k| self.entry(i, k) * o.entry(k, j))
                    .collect();
                d.push(Expr::add(terms));
            }
        }
        let kind = match (self.kind, o.kind) {
            (Kind::Rotation, Kind::Rotation) => Kind::Rotation,
            (Kind::Rigid, Kind::Rigid) => Kind::Rigid,
            _ => Kind::General,
        };
        Matrix {
            rows: self.rows,
            cols: o.cols,
            data: d,
            kind,
            word: None,
        }
    }

    fn square(&self, op: &'static str) -> Result<usize, MatrixError> {
        if self.rows != self.cols {
            return Err(MatrixError::NotSquare {
                op,
                shape: self.shape(),
            });
        }
        Ok(self.rows)
    }

    /// The trace.
    pub fn trace(&self) -> Result<Expr, MatrixError> {
        let n = self.square("trace")?;
        Ok(Expr::add(
            (0..n).map(|i| self.entry(i, i).clone()).collect(),
        ))
    }

    /// The determinant. For a product of several factors `det(AB) = det A · det B`: the
    /// product of each factor's cofactor expansion, so a chain of rotations gives one
    /// `cos(a)^2 + sin(a)^2` per rotation. Otherwise the cofactor expansion. Exact either way;
    /// `det R = 1` is something the simplifier proves, factor by factor.
    ///
    /// ```
    /// use pose_sym::{construct::*, Expr};
    /// let r = &rotx(&Expr::sym("a")) * &roty(&Expr::sym("b"));
    /// assert_eq!(
    ///     r.det().unwrap().to_string(),
    ///     "(cos(a)^2 + sin(a)^2)*(cos(b)^2 + sin(b)^2)"
    /// );
    /// ```
    pub fn det(&self) -> Result<Expr, MatrixError> {
        let n = self.square("det")?;
        if let Some(w) = self.known_word() {
            if w.len() != 1 {
                return Ok(w.det());
            }
        }
        if n > MAX_EXPANDED {
            return Err(MatrixError::TooLarge { op: "det", n });
        }
        let idx: Vec<usize> = (0..n).collect();
        Ok(self.minor_det(&idx, &idx))
    }

    fn minor_det(&self, rows: &[usize], cols: &[usize]) -> Expr {
        match rows.len() {
            0 => Expr::one(),
            1 => self.entry(rows[0], cols[0]).clone(),
            2 => {
                self.entry(rows[0], cols[0]) * self.entry(rows[1], cols[1])
                    - self.entry(rows[0], cols[1]) * self.entry(rows[1], cols[0])
            }
            _ => {
                let mut terms = Vec::new();
                for (k, &c) in cols.iter().enumerate() {
                    let a = self.entry(rows[0], c);
                    if a.is_zero() {
                        continue;
                    }
                    let sub: Vec<usize> = cols.iter().copied().filter(|x| *x != c).collect();
                    let m = self.minor_det(&rows[1..], &sub);
                    let t = a * m;
                    terms.push(if k % 2 == 0 { t } else { -t });
                }
                Expr::add(terms)
            }
        }
    }

    /// The inverse: `Rᵀ` for a rotation, `[Rᵀ −Rᵀt; 0 1]` for a rigid transform (Eq. 2.25),
    /// otherwise the adjugate over the determinant (an error if the determinant is zero).
    pub fn inverse(&self) -> Result<Matrix, MatrixError> {
        let n = self.square("inv")?;
        let word = self.word().map(|w| w.inverse());
        match self.kind {
            Kind::Rotation => Ok(self.transpose()),
            Kind::Rigid => {
                let r = self.block(0, 0, n - 1, n - 1)?.with_kind(Kind::Rotation);
                let t = self.block(0, n - 1, n - 1, 1)?;
                let rt = r.transpose();
                let mt = rt.try_mul(&t)?.scale(&Expr::int(-1));
                Ok(Matrix::homogeneous(&rt, &mt).with_word(word))
            }
            Kind::General => {
                if n > MAX_EXPANDED {
                    return Err(MatrixError::TooLarge { op: "inv", n });
                }
                let det = crate::simplify::Simplifier::new().simplify(&self.det()?);
                if det.is_zero() {
                    return Err(MatrixError::Singular);
                }
                let idx: Vec<usize> = (0..n).collect();
                let mut d = Vec::with_capacity(n * n);
                for i in 0..n {
                    for j in 0..n {
                        // adj(A)_{ij} = (−1)^{i+j} M_{ji}
                        let rows: Vec<usize> = idx.iter().copied().filter(|x| *x != j).collect();
                        let cols: Vec<usize> = idx.iter().copied().filter(|x| *x != i).collect();
                        let m = self.minor_det(&rows, &cols);
                        let c = if (i + j) % 2 == 0 { m } else { -m };
                        d.push(c / &det);
                    }
                }
                Ok(Matrix::new(n, n, d).with_word(word))
            }
        }
    }

    /// `self^k`; a negative `k` inverts first.
    pub fn pow(&self, k: i64) -> Result<Matrix, MatrixError> {
        let n = self.square("^")?;
        let base = if k < 0 { self.inverse()? } else { self.clone() };
        let mut acc = Matrix::identity(n).with_kind(match base.kind {
            Kind::General => Kind::General,
            k => k,
        });
        for _ in 0..k.unsigned_abs() {
            acc = acc.try_mul(&base)?;
        }
        Ok(acc)
    }

    /// The `nr`×`nc` block starting at (r0, c0), 0-based.
    pub fn block(&self, r0: usize, c0: usize, nr: usize, nc: usize) -> Result<Matrix, MatrixError> {
        if r0 + nr > self.rows || c0 + nc > self.cols {
            return Err(MatrixError::Index {
                row: r0 + nr,
                col: c0 + nc,
                shape: self.shape(),
            });
        }
        let mut d = Vec::with_capacity(nr * nc);
        for i in r0..r0 + nr {
            for j in c0..c0 + nc {
                d.push(self.entry(i, j).clone());
            }
        }
        Ok(Matrix::new(nr, nc, d))
    }

    /// `[self o]`.
    pub fn hcat(&self, o: &Matrix) -> Result<Matrix, MatrixError> {
        if self.rows != o.rows {
            return Err(MatrixError::Shape {
                op: "horizontal concatenation",
                left: self.shape(),
                right: o.shape(),
            });
        }
        let mut d = Vec::with_capacity(self.data.len() + o.data.len());
        for i in 0..self.rows {
            d.extend_from_slice(&self.data[i * self.cols..(i + 1) * self.cols]);
            d.extend_from_slice(&o.data[i * o.cols..(i + 1) * o.cols]);
        }
        Ok(Matrix::new(self.rows, self.cols + o.cols, d))
    }

    /// `[self; o]`.
    pub fn vcat(&self, o: &Matrix) -> Result<Matrix, MatrixError> {
        if self.cols != o.cols {
            return Err(MatrixError::Shape {
                op: "vertical concatenation",
                left: self.shape(),
                right: o.shape(),
            });
        }
        let mut d = self.data.clone();
        d.extend_from_slice(&o.data);
        Ok(Matrix::new(self.rows + o.rows, self.cols, d))
    }

    /// The homogeneous transform `[R t; 0 1]` (rigid if `R` is a rotation).
    pub fn homogeneous(r: &Matrix, t: &Matrix) -> Matrix {
        let n = r.rows;
        // [R t; 0 1] = transl(t) · r2t(R)
        let word = r.word().and_then(|w| w.embed()).and_then(|e| {
            Word::of(n + 1, crate::word::Factor::Translation(t.data.clone())).concat(&e)
        });
        Matrix::homogeneous_entries(r, t).with_word(word)
    }

    /// `[R t; 0 1]` without a word.
    pub(crate) fn homogeneous_entries(r: &Matrix, t: &Matrix) -> Matrix {
        let n = r.rows;
        let mut d = Vec::with_capacity((n + 1) * (n + 1));
        for i in 0..n {
            d.extend_from_slice(&r.data[i * n..(i + 1) * n]);
            d.push(t.data[i].clone());
        }
        d.extend(std::iter::repeat_n(Expr::zero(), n));
        d.push(Expr::one());
        let kind = if r.kind == Kind::Rotation {
            Kind::Rigid
        } else {
            Kind::General
        };
        Matrix {
            rows: n + 1,
            cols: n + 1,
            data: d,
            kind,
            word: None,
        }
    }
}

impl PartialEq for Matrix {
    /// Equal shape and entries (what is known about the structure does not matter).
    fn eq(&self, o: &Matrix) -> bool {
        self.rows == o.rows && self.cols == o.cols && self.data == o.data
    }
}

impl std::hash::Hash for Matrix {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        (self.rows, self.cols, &self.data).hash(h)
    }
}

impl std::ops::Mul for &Matrix {
    type Output = Matrix;
    /// The matrix product. Panics if the shapes do not fit; [`Matrix::try_mul`] returns an
    /// error instead.
    fn mul(self, o: &Matrix) -> Matrix {
        match self.try_mul(o) {
            Ok(m) => m,
            Err(e) => panic!("{e}"),
        }
    }
}

impl fmt::Display for Matrix {
    /// The chapter's layout: `[ cos(theta), -sin(theta)]` rows, columns right-aligned.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let rows: Vec<Vec<String>> = self
            .to_rows()
            .iter()
            .map(|r| r.iter().map(crate::print::plain).collect())
            .collect();
        f.write_str(&crate::print::plain_matrix(&rows))
    }
}
