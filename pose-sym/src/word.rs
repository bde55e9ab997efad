//! Matrices at the matrix level: a square matrix as a product of the chapter's generators.
//!
//! A [`Word`] records how a matrix was built — elementary rotations (`rotx`, `roty`, `rotz`,
//! `rot2` and their homogeneous forms `trotx`…, `trot2`), translations (`transl`, `transl2`)
//! and opaque factors known only by their entries — and is kept reduced as it grows:
//! adjacent rotations about one axis merge (`rotx(a)·rotx(b) = rotx(a + b)`), adjacent
//! translations add, and a factor next to its inverse cancels. The inverse of a word is its
//! reverse with each factor inverted (Eq. 2.25 for a rigid transform: `(AB)⁻¹ = B⁻¹A⁻¹`), and a
//! rotation's transpose is its inverse. So `RᵀR`, `R·Rᵀ` and `T·T⁻¹` of any product of the
//! chapter's constructors reduce to the empty word — the identity — without looking at an
//! entry, and `det(AB) = det A · det B` turns the determinant of a chain into a product of
//! one small determinant per factor. This is what the simplifier reasons with before the
//! entry-level normal form ([`crate::simplify::Simplifier::simplify_matrix`]).
//!
//! [`Matrix`] carries its word; the constructors, products, transposes, inverses and
//! [`Matrix::homogeneous`] keep it, and anything that edits entries drops it.
//!
//! ```
//! use pose_sym::{construct::*, Expr};
//! let (a, b) = (Expr::sym("a"), Expr::sym("b"));
//! let r = &rotx(&a) * &roty(&b);
//! assert!((&r.transpose() * &r).word().unwrap().is_empty()); // RᵀR = I
//! let t = &transl(&a, &b, &Expr::zero()) * &trotz(&a);
//! assert!((&t * &t.inverse().unwrap()).word().unwrap().is_empty()); // T·T⁻¹ = I
//! let z = &rotz(&a) * &rotz(&b);
//! assert_eq!(z.word().unwrap().to_string(), "rotz(a + b)");
//! ```

use crate::construct::{rot_axis, Axis};
use crate::expr::Expr;
use crate::matrix::{Kind, Matrix};
use std::fmt;
use std::sync::Arc;

/// The longest word a matrix keeps; a longer product is treated as one opaque factor.
pub const MAX_FACTORS: usize = 4096;

/// One factor of a [`Word`], as an `n`×`n` matrix for the word's `n`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Factor {
    /// The elementary rotation about an axis by an angle: for `n` = 2 `rot2` (axis z only),
    /// for `n` = 3 `rotx`/`roty`/`rotz` (and `trot2` = `rotz`), for larger `n` the 3×3
    /// rotation in the top-left block of the identity (`trotx`…).
    Rot(Axis, Expr),
    /// The translation `[I t; 0 1]` (`transl`, `transl2`).
    Translation(Vec<Expr>),
    /// A matrix known by its entries alone (it has no word of its own), or its inverse when
    /// the flag is set.
    Atom(Arc<Matrix>, bool),
}

impl Factor {
    /// Its matrix, `n`×`n`.
    pub fn matrix(&self, n: usize) -> Matrix {
        match self {
            Factor::Rot(axis, a) => {
                let r = rot_axis(*axis, a);
                let mut d = Matrix::identity(n).entries().to_vec();
                for i in 0..n.min(3) {
                    for j in 0..n.min(3) {
                        d[i * n + j] = r.entry(i, j).clone();
                    }
                }
                Matrix::new(n, n, d).with_kind(Kind::Rotation)
            }
            Factor::Translation(t) => {
                let mut d = Matrix::identity(n).entries().to_vec();
                for (i, x) in t.iter().enumerate() {
                    d[i * n + n - 1] = x.clone();
                }
                Matrix::new(n, n, d).with_kind(Kind::Rigid)
            }
            Factor::Atom(m, false) => (**m).clone(),
            Factor::Atom(m, true) => m.inverse().unwrap_or_else(|_| (**m).clone()),
        }
    }

    /// Its inverse.
    pub fn inverse(&self) -> Factor {
        match self {
            Factor::Rot(axis, a) => Factor::Rot(*axis, -a),
            Factor::Translation(t) => Factor::Translation(t.iter().map(|x| -x).collect()),
            Factor::Atom(m, inv) => Factor::Atom(m.clone(), !inv),
        }
    }

    /// Its determinant: the cofactor expansion of the generator's own entries
    /// (`cos(a)^2 + sin(a)^2` for a rotation, 1 for a translation).
    pub fn det(&self, n: usize) -> Expr {
        match self {
            Factor::Translation(_) => Expr::one(),
            Factor::Atom(m, inv) => {
                let d = m.det().unwrap_or_else(|_| Expr::one());
                if *inv {
                    d.recip()
                } else {
                    d
                }
            }
            Factor::Rot(..) => self.matrix(n).det().unwrap_or_else(|_| Expr::one()),
        }
    }
}

/// A square matrix as a reduced product of [`Factor`]s; the empty word is the identity.
#[derive(Clone, Debug)]
pub struct Word {
    n: usize,
    factors: Vec<Factor>,
    /// Whether a rule merged or cancelled factors on the way (so the product multiplied out
    /// is smaller than the matrix's entries).
    reduced: bool,
}

impl PartialEq for Word {
    /// The same size and factors (how they were reached does not matter).
    fn eq(&self, o: &Word) -> bool {
        self.n == o.n && self.factors == o.factors
    }
}

impl Eq for Word {}

impl Word {
    /// The empty word: the `n`×`n` identity.
    pub fn identity(n: usize) -> Word {
        Word {
            n,
            factors: Vec::new(),
            reduced: false,
        }
    }

    /// The one-factor word of `f`, reduced (a zero angle or translation is the identity).
    pub fn of(n: usize, f: Factor) -> Word {
        let mut w = Word::identity(n);
        w.push(f);
        w
    }

    /// A square matrix as a word of one opaque factor (the identity if it is exactly one).
    pub fn atom(m: &Matrix) -> Word {
        let n = m.rows();
        if *m == Matrix::identity(n) {
            return Word::identity(n);
        }
        Word::of(n, Factor::Atom(Arc::new(m.without_word()), false))
    }

    /// The size of the matrix.
    pub fn size(&self) -> usize {
        self.n
    }

    /// The factors, left to right.
    pub fn factors(&self) -> &[Factor] {
        &self.factors
    }

    /// Whether it is the identity.
    pub fn is_empty(&self) -> bool {
        self.factors.is_empty()
    }

    /// The number of factors.
    pub fn len(&self) -> usize {
        self.factors.len()
    }

    /// Whether a rule merged or cancelled factors as it was built, so that [`Word::to_matrix`]
    /// has simpler entries than the matrix it was recorded on.
    pub fn is_reduced(&self) -> bool {
        self.reduced
    }

    /// Whether it is a single opaque factor (all that is known is the matrix itself).
    pub fn is_opaque(&self) -> bool {
        matches!(self.factors.as_slice(), [Factor::Atom(_, false)])
    }

    /// Multiplies by `f` on the right, merging with the last factor where one rule applies.
    pub fn push(&mut self, f: Factor) {
        match &f {
            Factor::Rot(_, a) if a.is_zero() => return,
            Factor::Translation(t) if t.iter().all(Expr::is_zero) => return,
            _ => {}
        }
        let merged = match (self.factors.last(), &f) {
            (Some(Factor::Rot(x, a)), Factor::Rot(y, b)) if x == y => Some(Factor::Rot(*x, a + b)),
            (Some(Factor::Translation(u)), Factor::Translation(v)) if u.len() == v.len() => Some(
                Factor::Translation(u.iter().zip(v).map(|(p, q)| p + q).collect()),
            ),
            (Some(Factor::Atom(a, i)), Factor::Atom(b, j)) if i != j && a == b => {
                self.factors.pop();
                self.reduced = true;
                return;
            }
            _ => None,
        };
        match merged {
            Some(m) => {
                self.factors.pop();
                self.reduced = true;
                self.push(m);
            }
            None => self.factors.push(f),
        }
    }

    /// The product `self · o`, reduced at the junction; `None` if the sizes differ or the
    /// product would exceed [`MAX_FACTORS`].
    pub fn concat(&self, o: &Word) -> Option<Word> {
        if self.n != o.n || self.len() + o.len() > MAX_FACTORS {
            return None;
        }
        let mut w = self.clone();
        for f in &o.factors {
            w.push(f.clone());
        }
        Some(w)
    }

    /// The inverse: the reversed word with every factor inverted.
    pub fn inverse(&self) -> Word {
        let mut w = Word::identity(self.n);
        for f in self.factors.iter().rev() {
            w.push(f.inverse());
        }
        w
    }

    /// The transpose, where it is again a word: a rotation's transpose is its inverse, an
    /// opaque factor's is the factor of the transposed entries. `None` with a translation
    /// (its transpose is not a transform).
    pub fn transpose(&self) -> Option<Word> {
        let mut w = Word::identity(self.n);
        for f in self.factors.iter().rev() {
            w.push(match f {
                Factor::Rot(..) => f.inverse(),
                Factor::Translation(_) => return None,
                Factor::Atom(m, inv) if m.kind() == Kind::Rotation => Factor::Atom(m.clone(), !inv),
                Factor::Atom(m, inv) => Factor::Atom(Arc::new(m.transpose_entries()), *inv),
            });
        }
        Some(w)
    }

    /// The word of `[M 0; 0 1]` (as `r2t`): one size larger. `None` with a translation.
    pub fn embed(&self) -> Option<Word> {
        let mut w = Word::identity(self.n + 1);
        for f in &self.factors {
            w.push(match f {
                Factor::Rot(..) => f.clone(),
                Factor::Translation(_) => return None,
                Factor::Atom(m, inv) => {
                    let z = Matrix::zeros(self.n, 1);
                    Factor::Atom(Arc::new(Matrix::homogeneous_entries(m, &z)), *inv)
                }
            });
        }
        Some(w)
    }

    /// The word of the rotation block of a rigid transform (as `t2r`): the rotation part of a
    /// product of rigid transforms is the product of their rotation parts. `None` unless every
    /// factor is rigid.
    pub fn rotation_part(&self) -> Option<Word> {
        if self.n < 3 {
            return None;
        }
        let mut w = Word::identity(self.n - 1);
        for f in &self.factors {
            match f {
                Factor::Rot(..) => w.push(f.clone()),
                Factor::Translation(_) => {}
                Factor::Atom(m, inv) if m.kind() == Kind::Rigid => {
                    let r = m.block(0, 0, self.n - 1, self.n - 1).ok()?;
                    w.push(Factor::Atom(Arc::new(r.with_kind(Kind::Rotation)), *inv));
                }
                Factor::Atom(..) => return None,
            }
        }
        Some(w)
    }

    /// `det(AB) = det A · det B`: the product of the factors' own determinants.
    pub fn det(&self) -> Expr {
        Expr::mul(self.factors.iter().map(|f| f.det(self.n)).collect())
    }

    /// The matrix the word stands for, multiplied out (and carrying this word).
    pub fn to_matrix(&self) -> Matrix {
        let mut acc = Matrix::identity(self.n);
        for f in &self.factors {
            acc = acc.mul_entries(&f.matrix(self.n));
        }
        acc.with_word(Some(self.clone()))
    }
}

impl fmt::Display for Word {
    /// The product in the Toolbox's names, e.g. `trotz(q)*transl(a, 0, d)*inv(A)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.factors.is_empty() {
            return write!(f, "eye({})", self.n);
        }
        for (i, x) in self.factors.iter().enumerate() {
            if i > 0 {
                f.write_str("*")?;
            }
            match x {
                Factor::Rot(_, a) if self.n == 2 => write!(f, "rot2({a})")?,
                Factor::Rot(axis, a) => {
                    let t = if self.n > 3 { "t" } else { "" };
                    write!(f, "{t}rot{}({a})", axis.letter().to_ascii_lowercase())?
                }
                Factor::Translation(t) => {
                    let v: Vec<String> = t.iter().map(Expr::to_string).collect();
                    let two = if t.len() == 2 { "2" } else { "" };
                    write!(f, "transl{two}({})", v.join(", "))?
                }
                Factor::Atom(m, inv) => {
                    let rows: Vec<String> = m
                        .to_rows()
                        .iter()
                        .map(|r| r.iter().map(Expr::to_string).collect::<Vec<_>>().join(", "))
                        .collect();
                    let body = format!("[{}]", rows.join("; "));
                    if *inv {
                        write!(f, "inv({body})")?
                    } else {
                        f.write_str(&body)?
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::construct::*;

    fn s(n: &str) -> Expr {
        Expr::sym(n)
    }

    #[test]
    fn opposite_angles_and_translations_cancel() {
        let a = s("a");
        let mut w = Word::of(3, Factor::Rot(Axis::X, a.clone()));
        w.push(Factor::Rot(Axis::X, -&a));
        assert!(w.is_empty());
        let t = vec![s("x"), s("y"), Expr::int(2)];
        let mut w = Word::of(4, Factor::Translation(t.clone()));
        w.push(Factor::Translation(t.iter().map(|x| -x).collect()));
        assert!(w.is_empty());
    }

    #[test]
    fn every_factor_multiplies_out_to_its_constructor() {
        let a = s("a");
        let cases = [
            (rot2(&a), Word::of(2, Factor::Rot(Axis::Z, a.clone()))),
            (rotx(&a), Word::of(3, Factor::Rot(Axis::X, a.clone()))),
            (troty(&a), Word::of(4, Factor::Rot(Axis::Y, a.clone()))),
            (trot2(&a), Word::of(3, Factor::Rot(Axis::Z, a.clone()))),
            (
                transl(&a, &s("b"), &s("c")),
                Word::of(4, Factor::Translation(vec![a.clone(), s("b"), s("c")])),
            ),
        ];
        for (m, w) in cases {
            assert_eq!(m.word().as_ref(), Some(&w), "{m}");
            assert_eq!(w.to_matrix(), m, "{w}");
        }
    }

    #[test]
    fn a_general_factor_and_its_inverse_cancel() {
        let m = Matrix::from_rows(vec![vec![s("a"), s("b")], vec![s("c"), s("d")]]).unwrap();
        let w = Word::atom(&m);
        assert!(w.concat(&w.inverse()).unwrap().is_empty());
        assert_eq!(w.concat(&w).unwrap().len(), 2);
        // (M⁻¹)ᵀ·Mᵀ = I, and a transposed general matrix is a word of its own
        let mt = m.transpose();
        assert!((&m.inverse().unwrap().transpose() * &mt)
            .word()
            .unwrap()
            .is_empty());
        assert!(mt.word().unwrap().is_opaque());
        assert!((&mt.transpose() * &m.inverse().unwrap())
            .word()
            .unwrap()
            .is_empty());
        // det(M·M) = det M · det M
        assert_eq!(
            w.concat(&w).unwrap().det(),
            m.det().unwrap() * m.det().unwrap()
        );
    }
}
