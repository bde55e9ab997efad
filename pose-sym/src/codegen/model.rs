//! The symbolic kinds a kernel works on, their array layouts, and their group operations.
//!
//! Layouts (what the generated functions take and return, `T` the scalar):
//!
//! | kind | array | layout |
//! |---|---|---|
//! | `Scalar` | `T` | |
//! | `Vec2`, `Vec3`, `Vec4`, `Vec6`, `Vec8` | `[T; n]` | a Plücker line is a `Vec6` `[v, w]` (moment first) |
//! | `Mat2`, `Mat3`, `Mat4` | `[T; n²]` | row-major |
//! | `SO2` | `[T; 2]` | `[cos θ, sin θ]` |
//! | `SE2` | `[T; 4]` | `[cos θ, sin θ, x, y]` |
//! | `SO3` | `[T; 9]` | rotation matrix, row-major |
//! | `SE3` | `[T; 12]` | `R` row-major, then `t` |
//! | `UnitQuaternion` | `[T; 4]` | `[s, x, y, z]`, scalar first |
//! | `VQPose` | `[T; 7]` | `[tx, ty, tz, s, x, y, z]` (Sect. 2.2.2.2) |
//! | `UnitDualQuaternion` | `[T; 8]` | real `[s, x, y, z]`, then dual |
//! | `Twist2` | `[T; 3]` | `[v1, v2, ω]` (moment first) |
//! | `Twist3` | `[T; 6]` | `[v1, v2, v3, ω1, ω2, ω3]` |

use super::emit::Body;
use crate::construct::{self, RpyOrder, Sequence};
use crate::expr::{Expr, Func, Symbol};
use crate::matrix::Matrix;
use crate::quat::Quaternion;

/// A symbolic kind, as named in a kernel signature.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// A scalar.
    Scalar,
    /// A vector of length n (2, 3 or 6).
    Vec(usize),
    /// A square matrix of size n (2, 3 or 4).
    Mat(usize),
    /// Any other r×c matrix, row-major (`Mat6`, `Mat3x6`, …): the Jacobians.
    Jac(usize, usize),
    /// A 2D rotation.
    SO2,
    /// A 2D rigid transform.
    SE2,
    /// A 3D rotation matrix.
    SO3,
    /// A 3D rigid transform (R, t).
    SE3,
    /// A unit quaternion.
    UnitQuaternion,
    /// The vector–quaternion pose.
    VQPose,
    /// The unit dual quaternion.
    UnitDualQuaternion,
    /// A 2D twist.
    Twist2,
    /// A 3D twist.
    Twist3,
}

impl Kind {
    /// The kind with this name in a signature.
    pub fn from_name(n: &str) -> Option<Kind> {
        Some(match n {
            "Scalar" => Kind::Scalar,
            "Vec2" => Kind::Vec(2),
            "Vec3" => Kind::Vec(3),
            "Vec4" => Kind::Vec(4),
            "Vec6" => Kind::Vec(6),
            "Vec8" => Kind::Vec(8),
            "Mat2" => Kind::Mat(2),
            "Mat3" => Kind::Mat(3),
            "Mat4" => Kind::Mat(4),
            "SO2" => Kind::SO2,
            "SE2" => Kind::SE2,
            "SO3" => Kind::SO3,
            "SE3" => Kind::SE3,
            "UnitQuaternion" => Kind::UnitQuaternion,
            "VQPose" => Kind::VQPose,
            "UnitDualQuaternion" => Kind::UnitDualQuaternion,
            "Twist2" => Kind::Twist2,
            "Twist3" => Kind::Twist3,
            _ => return Kind::matrix_name(n),
        })
    }

    /// `Mat6` (6×6) or `MatRxC` (R, C from 1 to 8): a Jacobian's kind.
    fn matrix_name(n: &str) -> Option<Kind> {
        let dims = n.strip_prefix("Mat")?;
        let (r, c) = match dims.split_once('x') {
            Some((r, c)) => (r.parse().ok()?, c.parse().ok()?),
            None => {
                let n: usize = dims.parse().ok()?;
                (n, n)
            }
        };
        ((1..=8).contains(&r) && (1..=8).contains(&c)).then(|| Kind::matrix(r, c))
    }

    /// The kind of an r×c matrix: a scalar for 1×1, `VecN` for a column, `MatN` for the
    /// square sizes 2–4, otherwise [`Kind::Jac`].
    pub fn matrix(r: usize, c: usize) -> Kind {
        match (r, c) {
            (1, 1) => Kind::Scalar,
            (r, 1) => Kind::Vec(r),
            (r, c) if r == c && (2..=4).contains(&r) => Kind::Mat(r),
            (r, c) => Kind::Jac(r, c),
        }
    }

    /// All names, for error messages.
    pub const NAMES: &'static str = "Scalar, Vec2, Vec3, Vec4, Vec6, Vec8, Mat2, Mat3, Mat4, Mat6, MatRxC (e.g. Mat3x6), SO2, SE2, SO3, SE3, UnitQuaternion, VQPose, UnitDualQuaternion, Twist2, Twist3";

    /// The name.
    pub fn name(self) -> String {
        match self {
            Kind::Scalar => "Scalar".into(),
            Kind::Vec(n) => format!("Vec{n}"),
            Kind::Mat(n) => format!("Mat{n}"),
            Kind::Jac(r, c) if r == c => format!("Mat{r}"),
            Kind::Jac(r, c) => format!("Mat{r}x{c}"),
            other => format!("{other:?}"),
        }
    }

    /// The names of the array's fields (used to name the loaded values).
    pub fn fields(self) -> Vec<String> {
        let f = |v: &[&str]| v.iter().map(|s| s.to_string()).collect();
        match self {
            Kind::Scalar => vec![String::new()],
            Kind::Vec(n) => (0..n).map(|i| i.to_string()).collect(),
            Kind::Mat(n) => (0..n * n).map(|i| format!("m{}{}", i / n, i % n)).collect(),
            Kind::Jac(r, c) => (0..r * c).map(|i| format!("m{}{}", i / c, i % c)).collect(),
            Kind::SO2 => f(&["c", "s"]),
            Kind::SE2 => f(&["c", "s", "x", "y"]),
            Kind::SO3 => (0..9).map(|i| format!("r{}{}", i / 3, i % 3)).collect(),
            Kind::SE3 => {
                let mut v: Vec<String> = (0..9).map(|i| format!("r{}{}", i / 3, i % 3)).collect();
                v.extend(["tx", "ty", "tz"].map(String::from));
                v
            }
            Kind::UnitQuaternion => f(&["s", "x", "y", "z"]),
            Kind::VQPose => f(&["tx", "ty", "tz", "s", "x", "y", "z"]),
            Kind::UnitDualQuaternion => f(&["rs", "rx", "ry", "rz", "ds", "dx", "dy", "dz"]),
            Kind::Twist2 => f(&["v1", "v2", "w"]),
            Kind::Twist3 => f(&["v1", "v2", "v3", "w1", "w2", "w3"]),
        }
    }

    /// The array length (1 for a scalar, passed by value).
    pub fn size(self) -> usize {
        self.fields().len()
    }

    /// Whether this is the scalar kind (never empty otherwise).
    pub fn is_scalar(self) -> bool {
        self == Kind::Scalar
    }

    /// The symbols a parameter of this kind is loaded into.
    pub fn symbols(self, param: &str) -> Vec<Expr> {
        self.fields()
            .iter()
            .map(|f| {
                if f.is_empty() {
                    Expr::sym(param)
                } else {
                    Expr::sym(&format!("{param}_{f}"))
                }
            })
            .collect()
    }

    /// The side relations its values satisfy (unit norm), as `lhs = 1`.
    pub fn relations(self, syms: &[Expr]) -> Vec<(Expr, Expr)> {
        let sq = |v: &[Expr]| Expr::add(v.iter().map(|x| x.powi(2)).collect());
        match self {
            Kind::SO2 | Kind::SE2 => vec![(sq(&syms[..2]), Expr::one())],
            Kind::UnitQuaternion => vec![(sq(&syms[..4]), Expr::one())],
            Kind::VQPose => vec![(sq(&syms[3..7]), Expr::one())],
            Kind::UnitDualQuaternion => vec![(sq(&syms[..4]), Expr::one())],
            _ => vec![],
        }
    }
}

/// A typed symbolic value: a kind and its entries (possibly under branches).
#[derive(Clone, Debug)]
pub struct Value {
    /// What it is.
    pub kind: Kind,
    /// Its entries in the kind's layout.
    pub body: Body,
}

/// A function of (quaternion, translation) leaves to output entries.
type LeafFn = dyn Fn(&[Expr], &[Expr]) -> Vec<Expr>;

/// An error in a kernel body, with what went wrong (the caller attaches the span).
pub type OpError = String;

pub(super) fn quat(v: &[Expr]) -> Quaternion {
    Quaternion::new(v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone())
}

pub(super) fn mat(n: usize, v: &[Expr]) -> Matrix {
    Matrix::new(n, n, v[..n * n].to_vec())
}

pub(super) fn cross(a: &[Expr], b: &[Expr]) -> Vec<Expr> {
    vec![
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// The product of two rotations (row-major, the first nine entries of `a` and `b`): rows 1
/// and 2 as dot products, row 3 as their cross product — a product of rotations is a
/// rotation, whose rows are orthonormal and right-handed (6 fewer ops than the general
/// product: 39, not 45).
fn rotation_product(a: &[Expr], b: &[Expr]) -> Vec<Expr> {
    let row = |i: usize| -> Vec<Expr> {
        (0..3)
            .map(|j| Expr::add((0..3).map(|k| &a[3 * i + k] * &b[3 * k + j]).collect()))
            .collect()
    };
    let (r0, r1) = (row(0), row(1));
    let r2 = cross(&r0, &r1);
    [r0, r1, r2].concat()
}

/// The one supply of names for the intermediate values of one kernel: every `let` of every
/// operation draws from it, so no two share a name, and it skips the names it was told to
/// avoid — the parameters and their elements — so no intermediate captures an input (a
/// parameter named `l1` once became the first `let`'s value).
#[derive(Default)]
pub struct Fresh {
    next: usize,
    taken: std::collections::BTreeSet<String>,
}

impl Fresh {
    /// A supply that never gives one of `taken`.
    pub fn avoiding(taken: impl IntoIterator<Item = String>) -> Fresh {
        Fresh {
            next: 0,
            taken: taken.into_iter().collect(),
        }
    }

    /// `n` fresh names `l1`, `l2`, … (skipping the names to avoid).
    pub fn names(&mut self, n: usize) -> Vec<Symbol> {
        (0..n)
            .map(|_| loop {
                self.next += 1;
                let name = format!("l{}", self.next);
                if !self.taken.contains(&name) {
                    break Symbol::new(&name);
                }
            })
            .collect()
    }
}

/// Wraps `body` in `let`s binding `names` to `values`.
pub(super) fn lets(names: Vec<Symbol>, values: Vec<Expr>, body: Body) -> Body {
    names
        .into_iter()
        .zip(values)
        .rev()
        .fold(body, |b, (name, value)| Body::Let {
            name,
            value,
            body: Box::new(b),
        })
}

/// `q · v · q⁻¹` in the cross-product form — t = 2 u × v, v' = v + s t + u × t — which costs
/// 30 ops where the expanded polynomial costs 43.
fn rotate_cross(
    fresh: &mut Fresh,
    q: &[Expr],
    v: &[Expr],
    then: impl FnOnce(Vec<Expr>) -> Body,
) -> Body {
    let (s, u) = (&q[0], &q[1..4]);
    let wn = fresh.names(3);
    let w: Vec<Expr> = wn.iter().map(Expr::symbol).collect();
    let tn = fresh.names(3);
    let t: Vec<Expr> = tn.iter().map(Expr::symbol).collect();
    let ut = cross(u, &t);
    let inner = then((0..3).map(|i| &v[i] + s * &t[i] + &ut[i]).collect());
    let tv: Vec<Expr> = w.iter().map(|x| Expr::int(2) * x).collect();
    lets(wn, cross(u, v), lets(tn, tv, inner))
}

impl Value {
    fn leaf(kind: Kind, v: Vec<Expr>) -> Value {
        Value {
            kind,
            body: Body::Leaf(v),
        }
    }

    /// The value of a parameter.
    pub fn param(kind: Kind, name: &str) -> Value {
        Value::leaf(kind, kind.symbols(name))
    }

    /// A literal scalar.
    pub fn scalar(e: Expr) -> Value {
        Value::leaf(Kind::Scalar, vec![e])
    }

    fn map(&self, kind: Kind, mut f: impl FnMut(&[Expr]) -> Vec<Expr>) -> Value {
        Value {
            kind,
            body: self.body.map(&mut f),
        }
    }

    fn zip(
        &self,
        o: &Value,
        kind: Kind,
        mut f: impl FnMut(&[Expr], &[Expr]) -> Vec<Expr>,
    ) -> Value {
        Value {
            kind,
            body: self.body.zip(&o.body, &mut f),
        }
    }

    /// `a * b`: composition of two group elements, action on a point, a matrix product,
    /// or scaling.
    pub fn mul(&self, o: &Value, fresh: &mut Fresh) -> Result<Value, OpError> {
        use Kind::*;
        Ok(match (self.kind, o.kind) {
            (Scalar, k) => self.zip(o, k, |a, b| b.iter().map(|x| &a[0] * x).collect()),
            (SO2, SO2) => self.zip(o, SO2, |a, b| {
                vec![&a[0] * &b[0] - &a[1] * &b[1], &a[1] * &b[0] + &a[0] * &b[1]]
            }),
            (SE2, SE2) => self.zip(o, SE2, |a, b| {
                vec![
                    &a[0] * &b[0] - &a[1] * &b[1],
                    &a[1] * &b[0] + &a[0] * &b[1],
                    &a[2] + &a[0] * &b[2] - &a[1] * &b[3],
                    &a[3] + &a[1] * &b[2] + &a[0] * &b[3],
                ]
            }),
            (SO2, Vec(2)) => self.zip(o, Vec(2), |a, p| {
                vec![&a[0] * &p[0] - &a[1] * &p[1], &a[1] * &p[0] + &a[0] * &p[1]]
            }),
            (SE2, Vec(2)) => self.zip(o, Vec(2), |a, p| {
                vec![
                    &a[2] + &a[0] * &p[0] - &a[1] * &p[1],
                    &a[3] + &a[1] * &p[0] + &a[0] * &p[1],
                ]
            }),
            (SO3, SO3) => self.zip(o, SO3, rotation_product),
            (Mat(3), Mat(3)) | (Mat(2), Mat(2)) | (Mat(4), Mat(4)) => {
                let n = if self.kind == SO3 {
                    3
                } else if let Mat(n) = self.kind {
                    n
                } else {
                    3
                };
                self.zip(o, self.kind, |a, b| {
                    (&mat(n, a) * &mat(n, b)).entries().to_vec()
                })
            }
            (SO3, Vec(3)) | (Mat(3), Vec(3)) => self.zip(o, Vec(3), |a, p| {
                (&mat(3, a) * &Matrix::column(p.to_vec()))
                    .entries()
                    .to_vec()
            }),
            (SE3, SE3) => self.zip(o, SE3, |a, b| {
                let ra = mat(3, a);
                let mut v = rotation_product(a, b);
                let t = &ra * &Matrix::column(b[9..12].to_vec());
                v.extend((0..3).map(|i| &a[9 + i] + t.entry(i, 0)));
                v
            }),
            (SE3, Vec(3)) => self.zip(o, Vec(3), |a, p| {
                let t = &mat(3, a) * &Matrix::column(p.to_vec());
                (0..3).map(|i| &a[9 + i] + t.entry(i, 0)).collect()
            }),
            (UnitQuaternion, UnitQuaternion) => {
                self.zip(o, UnitQuaternion, |a, b| quat(a).mul(&quat(b)).to_vec())
            }
            (UnitQuaternion, Vec(3)) => Value {
                kind: Vec(3),
                body: self
                    .body
                    .flat_zip(&o.body, &mut |q, p| rotate_cross(fresh, q, p, Body::Leaf)),
            },
            (VQPose, VQPose) => Value {
                kind: VQPose,
                body: self.body.flat_zip(&o.body, &mut |a, b| {
                    let q = quat(&a[3..7]).mul(&quat(&b[3..7])).to_vec();
                    rotate_cross(fresh, &a[3..7], &b[0..3], |r| {
                        let mut v: std::vec::Vec<Expr> = (0..3).map(|i| &a[i] + &r[i]).collect();
                        v.extend(q);
                        Body::Leaf(v)
                    })
                }),
            },
            (VQPose, Vec(3)) => Value {
                kind: Vec(3),
                body: self.body.flat_zip(&o.body, &mut |a, p| {
                    rotate_cross(fresh, &a[3..7], p, |r| {
                        Body::Leaf((0..3).map(|i| &a[i] + &r[i]).collect())
                    })
                }),
            },
            (UnitDualQuaternion, Vec(3)) => Value {
                kind: Vec(3),
                body: self.body.flat_zip(&o.body, &mut |a, p| {
                    // t = 2 d r*, then the rotation of the real part and the shift.
                    let t = quat(&a[4..])
                        .mul(&quat(&a[..4]).conj())
                        .scale(&Expr::int(2));
                    rotate_cross(fresh, &a[..4], p, |r| {
                        Body::Leaf((0..3).map(|i| &t.v[i] + &r[i]).collect())
                    })
                }),
            },
            (UnitDualQuaternion, UnitDualQuaternion) => self.zip(o, UnitDualQuaternion, |a, b| {
                let (r1, d1, r2, d2) = (quat(&a[..4]), quat(&a[4..]), quat(&b[..4]), quat(&b[4..]));
                let mut v = r1.mul(&r2).to_vec();
                v.extend(r1.mul(&d2).add(&d1.mul(&r2)).to_vec());
                v
            }),
            (a, b) => {
                return Err(format!(
                    "'*' is not defined for {} and {}",
                    a.name(),
                    b.name()
                ))
            }
        })
    }

    pub(super) fn single(&self) -> Result<Vec<Expr>, OpError> {
        match self.body.inline_lets() {
            Body::Leaf(v) => Ok(v),
            _ => Err("this operation needs an operand without branches".into()),
        }
    }

    /// The group inverse.
    pub fn inverse(&self, fresh: &mut Fresh) -> Result<Value, OpError> {
        use Kind::*;
        Ok(match self.kind {
            SO2 => self.map(SO2, |a| vec![a[0].clone(), -&a[1]]),
            SE2 => self.map(SE2, |a| {
                vec![
                    a[0].clone(),
                    -&a[1],
                    -(&a[0] * &a[2] + &a[1] * &a[3]),
                    &a[1] * &a[2] - &a[0] * &a[3],
                ]
            }),
            SO3 => self.map(SO3, |a| mat(3, a).transpose().entries().to_vec()),
            SE3 => self.map(SE3, |a| {
                let rt = mat(3, a).transpose();
                let t = &rt * &Matrix::column(a[9..12].to_vec());
                let mut v = rt.entries().to_vec();
                v.extend((0..3).map(|i| -t.entry(i, 0)));
                v
            }),
            UnitQuaternion => self.map(UnitQuaternion, |a| quat(a).conj().to_vec()),
            VQPose => Value {
                kind: VQPose,
                body: self.body.flat_map(&mut |a| {
                    let qc = quat(&a[3..7]).conj().to_vec();
                    rotate_cross(fresh, &qc, &a[0..3], |r| {
                        let mut v: std::vec::Vec<Expr> = r.iter().map(|x| -x).collect();
                        v.extend(qc.clone());
                        Body::Leaf(v)
                    })
                }),
            },
            UnitDualQuaternion => self.map(UnitDualQuaternion, |a| {
                let mut v = quat(&a[..4]).conj().to_vec();
                v.extend(quat(&a[4..]).conj().to_vec());
                v
            }),
            // A general matrix: the adjugate over the determinant (a matrix kind says nothing
            // of orthonormality, so not the transpose), refused where the determinant is 0.
            Mat(n) => {
                let mut failed = None;
                let v = self.map(Mat(n), |a| match mat(n, a).inverse() {
                    Ok(m) => m.entries().to_vec(),
                    Err(e) => {
                        failed = Some(e);
                        a.to_vec()
                    }
                });
                if let Some(e) = failed {
                    return Err(format!("inverse of a {}: {e}", self.kind.name()));
                }
                v
            }
            k => return Err(format!("inverse is not defined for {}", k.name())),
        })
    }

    /// The exponential map into the group `target`.
    pub fn exp(&self, target: Kind, fresh: &mut Fresh) -> Result<Value, OpError> {
        use Kind::*;
        let small = |t2: &Expr| Expr::call(Func::Lt, vec![t2.clone(), Expr::frac(1, 100_000_000)]);
        Ok(match (self.kind, target) {
            (Scalar, SO2) => self.map(SO2, |a| vec![a[0].cos(), a[0].sin()]),
            (Vec(3), SO3) => {
                let w = self.single()?;
                let t2 = Expr::add(w.iter().map(|x| x.powi(2)).collect());
                // Rodrigues with θ = |w|; near 0 the Taylor forms of sin θ/θ and (1 − cos θ)/θ².
                let exact = construct::exp_so3(&[w[0].clone(), w[1].clone(), w[2].clone()]);
                let k = construct::skew(&w).expect("3-vector");
                let k2 = &k * &k;
                let taylor = Matrix::identity(3)
                    .try_add(&k.scale(&(Expr::one() - &t2 / Expr::int(6))))
                    .and_then(|m| m.try_add(&k2.scale(&(Expr::frac(1, 2) - &t2 / Expr::int(24)))))
                    .expect("3x3");
                Value {
                    kind: SO3,
                    body: Body::Branch {
                        cond: small(&t2),
                        then: Box::new(Body::Leaf(taylor.entries().to_vec())),
                        otherwise: Box::new(Body::Leaf(exact.entries().to_vec())),
                    },
                }
            }
            (Vec(3), UnitQuaternion) => {
                let w = self.single()?;
                // q = cos(θ/2) < sin(θ/2)/θ · w > (Eq. 2.22), as the entire functions
                // cos √x and sin √x/√x of x = θ²/4: no square root, no branch at θ = 0, and
                // (in pose-runtime's f64) polynomials up to 3π/2 with no trigonometry at all.
                let t2n = fresh.names(1);
                let t2v = Expr::add(w.iter().map(|x| x.powi(2)).collect());
                let x = Expr::symbol(&t2n[0]) * Expr::frac(1, 4);
                let k = x.sinc_sqrt() * Expr::frac(1, 2);
                let mut q = vec![x.cos_sqrt()];
                q.extend(w.iter().map(|c| &k * c));
                Value {
                    kind: UnitQuaternion,
                    body: lets(t2n, vec![t2v], Body::Leaf(q)),
                }
            }
            (Twist3, SE3) => {
                let a = self.single()?;
                let (v, w) = (&a[..3], &a[3..]);
                let t2n = fresh.names(1);
                let t2 = Expr::symbol(&t2n[0]);
                let t2v = Expr::add(w.iter().map(|x| x.powi(2)).collect());
                // T = [R, V v] with R = I + A K + B K², V = I + B K + C K², K = [ω]×,
                // A = sin θ/θ, B = (1 − cos θ)/θ² = 2 sin²(θ/2)/θ², C = (θ − sin θ)/θ³
                // (Sect. 2.3.3 for a non-unit twist); near θ = 0 their Taylor forms.
                let th = t2.sqrt();
                let exact = [
                    th.sin() / &th,
                    Expr::int(2) * (&th / Expr::int(2)).sin().powi(2) / &t2,
                    (&th - th.sin()) / (&t2 * &th),
                ];
                let taylor = [
                    Expr::one() - &t2 / Expr::int(6),
                    Expr::frac(1, 2) - &t2 / Expr::int(24),
                    Expr::frac(1, 6) - &t2 / Expr::int(120),
                ];
                let mut arm = |coef: [Expr; 3]| {
                    let cn = fresh.names(3);
                    let c: std::vec::Vec<Expr> = cn.iter().map(Expr::symbol).collect();
                    let k = construct::skew(w).expect("3-vector");
                    // K² = ω ωᵀ − θ² I.
                    let k2: std::vec::Vec<Expr> = (0..9)
                        .map(|ij| {
                            let (i, j) = (ij / 3, ij % 3);
                            let p = &w[i] * &w[j];
                            if i == j {
                                p - &t2
                            } else {
                                p
                            }
                        })
                        .collect();
                    let mut out: std::vec::Vec<Expr> = (0..9)
                        .map(|ij| {
                            let id = if ij % 4 == 0 {
                                Expr::one()
                            } else {
                                Expr::zero()
                            };
                            id + &c[0] * k.entries()[ij].clone() + &c[1] * &k2[ij]
                        })
                        .collect();
                    let un = fresh.names(3);
                    let u: std::vec::Vec<Expr> = un.iter().map(Expr::symbol).collect();
                    let uu = cross(w, &u);
                    out.extend((0..3).map(|i| &v[i] + &c[1] * &u[i] + &c[2] * &uu[i]));
                    lets(cn, coef.to_vec(), lets(un, cross(w, v), Body::Leaf(out)))
                };
                let (te, ee) = (arm(taylor), arm(exact));
                Value {
                    kind: SE3,
                    body: lets(
                        t2n,
                        vec![t2v],
                        Body::Branch {
                            cond: small(&t2),
                            then: Box::new(te),
                            otherwise: Box::new(ee),
                        },
                    ),
                }
            }
            (Twist2, SE2) => {
                let a = self.single()?;
                let w = &a[2];
                let exact = construct::exp_se2(&[a[0].clone(), a[1].clone()], w);
                // Near ω = 0: V = [A, −B; B, A] with A = sin ω/ω ≈ 1 − ω²/6 and
                // B = (1 − cos ω)/ω ≈ ω/2 − ω³/24 (two terms each, so that V's derivative is
                // right to O(ω²) as well — what a Jacobian through this kernel sees).
                let w2 = w.powi(2);
                let (ca, cb) = (
                    Expr::one() - &w2 / Expr::int(6),
                    w * (Expr::frac(1, 2) - &w2 / Expr::int(24)),
                );
                let taylor = vec![
                    w.cos(),
                    w.sin(),
                    &ca * &a[0] - &cb * &a[1],
                    &cb * &a[0] + &ca * &a[1],
                ];
                let e = exact.entries();
                Value {
                    kind: SE2,
                    body: Body::Branch {
                        cond: small(&w.powi(2)),
                        then: Box::new(Body::Leaf(taylor)),
                        otherwise: Box::new(Body::Leaf(vec![
                            e[0].clone(),
                            e[3].clone(),
                            e[2].clone(),
                            e[5].clone(),
                        ])),
                    },
                }
            }
            (Twist3, VQPose) => Value {
                kind: VQPose,
                body: self.body.flat_map(&mut |a| vq_exp(fresh, a)),
            },
            (Twist3, UnitDualQuaternion) => self.exp(SE3, fresh)?.convert(target, fresh)?,
            (k, t) => {
                return Err(format!(
                    "exp from {} to {} is not defined",
                    k.name(),
                    t.name()
                ))
            }
        })
    }

    /// The principal logarithm.
    pub fn log(&self, fresh: &mut Fresh) -> Result<Value, OpError> {
        use Kind::*;
        Ok(match self.kind {
            SO2 => self.map(Scalar, |a| vec![a[1].atan2(&a[0])]),
            UnitQuaternion => Value {
                kind: Vec(3),
                body: self.body.flat_map(&mut |q| quat_log(q)),
            },
            // Through the quaternion (Shepperd), whose atan2 log is accurate up to π.
            SO3 => Value {
                kind: Vec(3),
                body: self
                    .body
                    .flat_map(&mut |r| shepperd(r, fresh))
                    .flat_map(&mut |q| quat_log(q)),
            },
            SE2 => Value {
                kind: Twist2,
                body: self.body.flat_map(&mut |a| se2_log(a)),
            },
            SE3 => Value {
                kind: Twist3,
                body: self.body.flat_map(&mut |a| {
                    let t = a[9..12].to_vec();
                    shepperd(&a[..9], fresh)
                        .flat_map(&mut |q| quat_log(q))
                        .flat_map(&mut |w| se3_log_translation(fresh, w, &t))
                }),
            },
            VQPose => Value {
                kind: Twist3,
                body: self.body.flat_map(&mut |a| vq_log(fresh, a)),
            },
            UnitDualQuaternion => self.convert(SE3, fresh)?.log(fresh)?,
            k => return Err(format!("log is not defined for {}", k.name())),
        })
    }

    /// The unit quaternion of a rotation matrix, scalar part made non-negative (the Toolbox's
    /// convention at construction), its cases as branches.
    pub fn from_matrix(&self, fresh: &mut Fresh) -> Result<Value, OpError> {
        self.from_matrix_in(Cases::Branches, fresh)
    }

    /// [`from_matrix`](Self::from_matrix) with Shepperd's four cases written as `cases` says
    /// (the lane kernels select them).
    pub fn from_matrix_in(&self, cases: Cases, fresh: &mut Fresh) -> Result<Value, OpError> {
        match self.kind {
            Kind::Mat(2) => return Ok(self.map(Kind::SO2, |m| vec![m[0].clone(), m[2].clone()])),
            Kind::Mat(3) => {
                return Ok(self.map(Kind::SE2, |m| {
                    vec![m[0].clone(), m[3].clone(), m[2].clone(), m[5].clone()]
                }))
            }
            Kind::Mat(4) => {
                return Ok(self.map(Kind::SE3, |m| {
                    let mut v: Vec<Expr> = [0, 1, 2, 4, 5, 6, 8, 9, 10]
                        .iter()
                        .map(|i| m[*i].clone())
                        .collect();
                    v.extend([m[3].clone(), m[7].clone(), m[11].clone()]);
                    v
                }))
            }
            _ => {}
        }
        if self.kind != Kind::SO3 {
            return Err(format!(
                "from_matrix needs an SO3, got {}",
                self.kind.name()
            ));
        }
        Ok(Value {
            kind: Kind::UnitQuaternion,
            body: self
                .body
                .flat_map(&mut |r| shepperd_nonneg(r, cases, fresh)),
        })
    }

    /// The matrix of a group element (rotation matrix of a quaternion, homogeneous matrix of
    /// a pose).
    pub fn to_matrix(&self) -> Result<Value, OpError> {
        use Kind::*;
        Ok(match self.kind {
            SO2 => self.map(Mat(2), |a| {
                vec![a[0].clone(), -&a[1], a[1].clone(), a[0].clone()]
            }),
            SE2 => self.map(Mat(3), |a| {
                let z = Expr::zero();
                vec![
                    a[0].clone(),
                    -&a[1],
                    a[2].clone(),
                    a[1].clone(),
                    a[0].clone(),
                    a[3].clone(),
                    z.clone(),
                    z,
                    Expr::one(),
                ]
            }),
            UnitQuaternion => self.map(SO3, quat_to_matrix),
            SE3 => self.map(Mat(4), |a| {
                Matrix::homogeneous(&mat(3, a), &Matrix::column(a[9..12].to_vec()))
                    .entries()
                    .to_vec()
            }),
            k => return Err(format!("to_matrix is not defined for {}", k.name())),
        })
    }

    /// Conversion to another representation of the same group element: SE3 ↔ unit dual
    /// quaternion (real part q, dual part ½ t q), SE3 ↔ vector–quaternion pose, SO3 ↔ unit
    /// quaternion.
    pub fn convert(&self, target: Kind, fresh: &mut Fresh) -> Result<Value, OpError> {
        use Kind::*;
        // The unit quaternion (s ≥ 0) of an SE3 leaf's rotation, then `f` of (q, t).
        let mut from_se3 = |f: &LeafFn| {
            self.body.flat_map(&mut |a| {
                let t = a[9..12].to_vec();
                shepperd_nonneg(&a[..9], Cases::Branches, fresh).map(&mut |q| f(q, &t))
            })
        };
        Ok(match (self.kind, target) {
            (SO3, UnitQuaternion) => self.from_matrix(fresh)?,
            (UnitQuaternion, SO3) => self.to_matrix()?,
            (SE3, VQPose) => Value {
                kind: VQPose,
                body: from_se3(&|q, t| {
                    let mut v = t.to_vec();
                    v.extend(q.iter().cloned());
                    v
                }),
            },
            (VQPose, SE3) => self.map(SE3, |a| {
                let mut v = quat_to_matrix(&a[3..7]);
                v.extend(a[..3].iter().cloned());
                v
            }),
            (SE3, UnitDualQuaternion) => Value {
                kind: UnitDualQuaternion,
                body: from_se3(&|q, t| {
                    let r = quat(q);
                    let d = Quaternion::new(Expr::zero(), t[0].clone(), t[1].clone(), t[2].clone())
                        .mul(&r)
                        .scale(&Expr::frac(1, 2));
                    let mut v = r.to_vec();
                    v.extend(d.to_vec());
                    v
                }),
            },
            (UnitDualQuaternion, SE3) => self.map(SE3, |a| {
                let (r, d) = (quat(&a[..4]), quat(&a[4..]));
                let t = d.mul(&r.conj()).scale(&Expr::int(2));
                let mut v = quat_to_matrix(&a[..4]);
                v.extend(t.v.iter().cloned());
                v
            }),
            (a, b) => return Err(format!("no conversion from {} to {}", a.name(), b.name())),
        })
    }

    /// `angvec2r(θ, v)`: Rodrigues' formula (Eq. 2.18) about `v` normalised.
    pub fn angvec2r(&self, v: &Value) -> Result<Value, OpError> {
        if self.kind != Kind::Scalar || v.kind != Kind::Vec(3) {
            return Err("angvec2r takes a Scalar angle and a Vec3 axis".into());
        }
        Ok(self.zip(v, Kind::SO3, |t, a| {
            construct::angvec2r(&t[0], a)
                .map(|m| m.entries().to_vec())
                .unwrap_or_default()
        }))
    }

    /// `oa2r(o, a)`: the rotation with y-axis along `o` and z-axis along `a` (Eq. 2.17).
    pub fn oa2r(&self, a: &Value) -> Result<Value, OpError> {
        if self.kind != Kind::Vec(3) || a.kind != Kind::Vec(3) {
            return Err("oa2r takes two Vec3".into());
        }
        Ok(self.zip(a, Kind::SO3, |o, a| {
            construct::oa2r(o, a)
                .map(|m| m.entries().to_vec())
                .unwrap_or_default()
        }))
    }

    /// `normalize(q)`: a 4-vector to the unit quaternion q/|q| (Sect. 2.3.1); an 8-vector
    /// (real, dual) to the nearest unit dual quaternion: r' = r/|r| and, with d₁ = d/|r|,
    /// d' = d₁ − r'(r'·d₁), so that |r'| = 1 and r'·d' = 0 (Sect. 2.3.4).
    pub fn normalize(&self) -> Result<Value, OpError> {
        let dot = |a: &[Expr], b: &[Expr]| Expr::add(a.iter().zip(b).map(|(x, y)| x * y).collect());
        match self.kind {
            Kind::Vec(4) => Ok(self.map(Kind::UnitQuaternion, |q| {
                let n = dot(q, q).sqrt();
                q.iter().map(|x| x / &n).collect()
            })),
            Kind::Vec(8) => Ok(self.map(Kind::UnitDualQuaternion, |a| {
                let n = dot(&a[..4], &a[..4]).sqrt();
                let r: Vec<Expr> = a[..4].iter().map(|x| x / &n).collect();
                let d1: Vec<Expr> = a[4..].iter().map(|x| x / &n).collect();
                let k = dot(&r, &d1);
                let mut out = r.clone();
                out.extend((0..4).map(|i| &d1[i] - &(&k * &r[i])));
                out
            })),
            k => Err(format!(
                "normalize takes a Vec4 (quaternion) or Vec8 (dual quaternion), got {}",
                k.name()
            )),
        }
    }

    /// `trnorm(R)` (Sect. 2.3.1): re-orthonormalise from the o (y) and a (z) columns.
    pub fn trnorm(&self) -> Result<Value, OpError> {
        if self.kind != Kind::SO3 {
            return Err(format!("trnorm needs an SO3, got {}", self.kind.name()));
        }
        Ok(self.map(Kind::SO3, |r| {
            let o = [r[1].clone(), r[4].clone(), r[7].clone()];
            let a = [r[2].clone(), r[5].clone(), r[8].clone()];
            construct::oa2r(&o, &a)
                .map(|m| m.entries().to_vec())
                .unwrap_or_default()
        }))
    }

    /// `rpy2r(v, order)`: roll, pitch, yaw to a rotation matrix.
    pub fn rpy2r(&self, order: &str) -> Result<Value, OpError> {
        let order: RpyOrder = order.parse().map_err(|e: construct::ArgError| e.0)?;
        if self.kind != Kind::Vec(3) {
            return Err(format!("rpy2r needs a Vec3, got {}", self.kind.name()));
        }
        Ok(self.map(Kind::SO3, |a| {
            construct::rpy2r(&a[0], &a[1], &a[2], order)
                .entries()
                .to_vec()
        }))
    }

    /// `rotx(θ)`, `roty(θ)`, `rotz(θ)`: an elementary rotation.
    pub fn rot_axis(&self, axis: construct::Axis) -> Result<Value, OpError> {
        if self.kind != Kind::Scalar {
            return Err(format!(
                "an elementary rotation takes a Scalar, got {}",
                self.kind.name()
            ));
        }
        Ok(self.map(Kind::SO3, |a| {
            construct::rot_axis(axis, &a[0]).entries().to_vec()
        }))
    }

    /// `tr2angvec(R)`: `[θ, v̂]` with θ in [0, π]; the axis is 0 for the identity.
    pub fn to_angvec(&self, fresh: &mut Fresh) -> Result<Value, OpError> {
        let w = self.log(fresh)?;
        if w.kind != Kind::Vec(3) {
            return Err(format!("tr2angvec needs an SO3, got {}", self.kind.name()));
        }
        Ok(Value {
            kind: Kind::Vec(4),
            body: w.body.flat_map(&mut |w| {
                let t2 = Expr::add(w.iter().map(|x| x.powi(2)).collect());
                let t = t2.sqrt();
                let mut exact = vec![t.clone()];
                exact.extend(w.iter().map(|x| x / &t));
                Body::Branch {
                    cond: Expr::call(Func::Eq, vec![t2, Expr::zero()]),
                    then: Box::new(Body::Leaf(vec![Expr::zero(); 4])),
                    otherwise: Box::new(Body::Leaf(exact)),
                }
            }),
        })
    }

    /// A twist's `theta` (|ω|), `pitch` (ωᵀv/|ω|²) or `pole` (ω × v/|ω|², a point on the
    /// axis; in 2D (−v₂, v₁)/ω) — conventions.md.
    pub fn twist_property(&self, what: &str) -> Result<Value, OpError> {
        match (self.kind, what) {
            (Kind::Twist2, "theta") => Ok(self.map(Kind::Scalar, |s| vec![s[2].abs()])),
            (Kind::Twist2, "pole") => {
                Ok(self.map(Kind::Vec(2), |s| vec![-&s[1] / &s[2], &s[0] / &s[2]]))
            }
            (Kind::Twist3, "theta") => Ok(self.map(Kind::Scalar, |s| {
                vec![Expr::add(s[3..].iter().map(|x| x.powi(2)).collect()).sqrt()]
            })),
            (Kind::Twist3, "pitch") => Ok(self.map(Kind::Scalar, |s| {
                let w2 = Expr::add(s[3..].iter().map(|x| x.powi(2)).collect());
                vec![Expr::add((0..3).map(|i| &s[3 + i] * &s[i]).collect()) / w2]
            })),
            (Kind::Twist3, "pole") => Ok(self.map(Kind::Vec(3), |s| {
                let w2 = Expr::add(s[3..].iter().map(|x| x.powi(2)).collect());
                cross(&s[3..], &s[..3]).iter().map(|c| c / &w2).collect()
            })),
            (k, w) => Err(format!("{w} is not a property of {}", k.name())),
        }
    }

    /// `Twist('R', a, q, p)`: rotation about the axis along `a` through `q` with pitch `p`:
    /// (q × â + p â, â) (Sect. 2.3.3). In 2D, `Twist('R', c)` about the point `c`: (c₂, −c₁; 1).
    pub fn revolute(args: &[&Value]) -> Result<Value, OpError> {
        match args {
            [c] if c.kind == Kind::Vec(2) => {
                Ok(c.map(Kind::Twist2, |c| vec![c[1].clone(), -&c[0], Expr::one()]))
            }
            [a, q, p]
                if a.kind == Kind::Vec(3) && q.kind == Kind::Vec(3) && p.kind == Kind::Scalar =>
            {
                let aq = a.zip(q, Kind::Vec(6), |a, q| [a, q].concat());
                Ok(aq.zip(p, Kind::Twist3, |aq, p| {
                    let n = Expr::add(aq[..3].iter().map(|x| x.powi(2)).collect()).sqrt();
                    let u: Vec<Expr> = aq[..3].iter().map(|x| x / &n).collect();
                    let m = cross(&aq[3..], &u);
                    let mut v: Vec<Expr> = (0..3).map(|i| &m[i] + &p[0] * &u[i]).collect();
                    v.extend(u);
                    v
                }))
            }
            _ => Err(
                "revolute takes a Vec2 point, or a Vec3 axis, a Vec3 point and a Scalar pitch"
                    .into(),
            ),
        }
    }

    /// `Twist('T', a)`: translation along `a`: (â, 0).
    pub fn prismatic(&self) -> Result<Value, OpError> {
        let (kind, n) = match self.kind {
            Kind::Vec(2) => (Kind::Twist2, 2),
            Kind::Vec(3) => (Kind::Twist3, 3),
            k => {
                return Err(format!(
                    "prismatic takes a Vec2 or Vec3 direction, got {}",
                    k.name()
                ))
            }
        };
        Ok(self.map(kind, |a| {
            let l = Expr::add(a.iter().map(|x| x.powi(2)).collect()).sqrt();
            let mut v: Vec<Expr> = a.iter().map(|x| x / &l).collect();
            v.extend(std::iter::repeat_n(
                Expr::zero(),
                if n == 2 { 1 } else { 3 },
            ));
            v
        }))
    }

    /// `tw.line`: the Plücker line of a twist's screw axis, (moment, direction) =
    /// (v − pitch·ω, ω), the moment being pole × ω.
    pub fn twist_line(&self) -> Result<Value, OpError> {
        if self.kind != Kind::Twist3 {
            return Err(format!("line needs a Twist3, got {}", self.kind.name()));
        }
        Ok(self.map(Kind::Vec(6), |s| {
            let w2 = Expr::add(s[3..].iter().map(|x| x.powi(2)).collect());
            let pitch = Expr::add((0..3).map(|i| &s[3 + i] * &s[i]).collect()) / w2;
            let mut v: Vec<Expr> = (0..3).map(|i| &s[i] - &pitch * &s[3 + i]).collect();
            v.extend(s[3..].iter().cloned());
            v
        }))
    }

    /// `plucker(p, q)`: the Plücker line through two points, (moment, direction) =
    /// (p × w, w) with w = p − q — the moment as the book prints a twist's line (pole × ω).
    pub fn plucker(&self, q: &Value) -> Result<Value, OpError> {
        if self.kind != Kind::Vec(3) || q.kind != Kind::Vec(3) {
            return Err("plucker takes two Vec3 points".into());
        }
        Ok(self.zip(q, Kind::Vec(6), |p, q| {
            let w: Vec<Expr> = (0..3).map(|i| &p[i] - &q[i]).collect();
            let mut l = cross(p, &w);
            l.extend(w);
            l
        }))
    }

    /// `line_point(l)`: the point of a line nearest the origin, w × v/|w|².
    pub fn line_point(&self) -> Result<Value, OpError> {
        if self.kind != Kind::Vec(6) {
            return Err(format!(
                "line_point needs a Vec6 line, got {}",
                self.kind.name()
            ));
        }
        Ok(self.map(Kind::Vec(3), |l| {
            let w2 = Expr::add(l[3..].iter().map(|x| x.powi(2)).collect());
            cross(&l[3..], &l[..3]).iter().map(|c| c / &w2).collect()
        }))
    }

    /// `line_closest(l, p)`: the point of a line nearest p, p₀ + w (w·(p − p₀))/|w|² with p₀
    /// the point nearest the origin.
    pub fn line_closest(&self, p: &Value) -> Result<Value, OpError> {
        if self.kind != Kind::Vec(6) || p.kind != Kind::Vec(3) {
            return Err("line_closest takes a Vec6 line and a Vec3 point".into());
        }
        Ok(self.zip(p, Kind::Vec(3), |l, p| {
            let (v, w) = (&l[..3], &l[3..]);
            let w2 = Expr::add(w.iter().map(|x| x.powi(2)).collect());
            let p0: Vec<Expr> = cross(w, v).iter().map(|c| c / &w2).collect();
            let along = Expr::add((0..3).map(|i| &w[i] * &(&p[i] - &p0[i])).collect()) / &w2;
            (0..3).map(|i| &p0[i] + &(&along * &w[i])).collect()
        }))
    }

    /// `line_point_distance(l, p)`: the distance from p to a line, |p × w − v|/|w| (the
    /// moment of the parallel line through p, less the line's own).
    pub fn line_point_distance(&self, p: &Value) -> Result<Value, OpError> {
        if self.kind != Kind::Vec(6) || p.kind != Kind::Vec(3) {
            return Err("line_point_distance takes a Vec6 line and a Vec3 point".into());
        }
        Ok(self.zip(p, Kind::Scalar, |l, p| {
            let (v, w) = (&l[..3], &l[3..]);
            let m = cross(p, w);
            let d2 = Expr::add((0..3).map(|i| (&m[i] - &v[i]).powi(2)).collect());
            let w2 = Expr::add(w.iter().map(|x| x.powi(2)).collect());
            vec![(d2 / w2).sqrt()]
        }))
    }

    /// `line_distance(a, b)`: the distance between two skew lines, |w_a·v_b + w_b·v_a| /
    /// |w_a × w_b| (the reciprocal product over the sine of their angle). Parallel lines make
    /// the denominator 0: use `line_point_distance` with a point of one.
    pub fn line_distance(&self, o: &Value) -> Result<Value, OpError> {
        if self.kind != Kind::Vec(6) || o.kind != Kind::Vec(6) {
            return Err("line_distance takes two Vec6 lines".into());
        }
        Ok(self.zip(o, Kind::Scalar, |a, b| {
            let recip = Expr::add(
                (0..3)
                    .map(|i| &a[3 + i] * &b[i] + &b[3 + i] * &a[i])
                    .collect(),
            );
            let x = cross(&a[3..], &b[3..]);
            let x2 = Expr::add(x.iter().map(|c| c.powi(2)).collect());
            vec![recip.abs() / x2.sqrt()]
        }))
    }

    /// `seq2r(v, seq)`: angles of any of the twelve sequences to a rotation matrix.
    pub fn seq2r(&self, seq: &str) -> Result<Value, OpError> {
        let seq: Sequence = seq.parse().map_err(|e: construct::ArgError| e.0)?;
        if self.kind != Kind::Vec(3) {
            return Err(format!("seq2r needs a Vec3, got {}", self.kind.name()));
        }
        Ok(self.map(Kind::SO3, |a| {
            seq.matrix(&[a[0].clone(), a[1].clone(), a[2].clone()])
                .entries()
                .to_vec()
        }))
    }

    /// `eul2r(v)`: ZYZ Euler angles to a rotation matrix.
    pub fn eul2r(&self) -> Result<Value, OpError> {
        if self.kind != Kind::Vec(3) {
            return Err(format!("eul2r needs a Vec3, got {}", self.kind.name()));
        }
        Ok(self.map(Kind::SO3, |a| {
            construct::eul2r(&a[0], &a[1], &a[2]).entries().to_vec()
        }))
    }

    /// `tr2rpy(R, order)` / `tr2eul(R)`: the derived extraction formulas of pose-sym, with the
    /// Toolbox's convention at the singularity (conventions.md): for RPY roll = 0 and yaw takes
    /// the combination, for ZYZ φ = 0 and ψ takes the sum.
    pub fn extract_angles(&self, seq: Sequence, rpy: bool, flip: bool) -> Result<Value, OpError> {
        if self.kind != Kind::SO3 {
            return Err(format!(
                "angle extraction needs an SO3, got {}",
                self.kind.name()
            ));
        }
        let x = crate::derive::derive(seq).ok_or("no extraction formulas for this sequence")?;
        let single = crate::derive::derive_singular(seq)
            .ok_or("no singular-case formula for this sequence")?;
        let r = self.single()?;
        let bind = |f: &Expr| {
            let m: std::collections::BTreeMap<Symbol, Expr> = (0..9)
                .map(|k| {
                    (
                        Symbol::new(&format!("R{}{}", k / 3 + 1, k % 3 + 1)),
                        r[k].clone(),
                    )
                })
                .collect();
            f.subs(&m)
        };
        // `flip` takes the other solution: the middle angle's common factor negated.
        let flipped = |f: &Expr| -> Expr {
            match f.node() {
                crate::Node::Call(Func::Atan2, a) if flip => {
                    let is_sqrt = |e: &Expr| matches!(e.node(), crate::Node::Call(Func::Sqrt, _));
                    if is_sqrt(&a[0]) {
                        (-&a[0]).atan2(&a[1])
                    } else if is_sqrt(&a[1]) {
                        a[0].atan2(&-&a[1])
                    } else {
                        (-&a[0]).atan2(&-&a[1])
                    }
                }
                _ => f.clone(),
            }
        };
        let [f1, f2, f3] = x.formulas.clone().map(|f| bind(&flipped(&f)));
        // The angle the singular case keeps, read off R with the other outer angle's rotation
        // removed: R' = A(−θ₁)·R (Eulerian, θ₁ zeroed at the set) or R·C(−θ₃) (Cardanian, θ₃
        // zeroed). R' is then B(θ₂)C(θ₃) (or A(θ₁)B(θ₂)), whose row (column) on B's axis is
        // C's alone whatever θ₂ is — the entries the singular formula reads. So the kept
        // angle is exact at every distance from the set, and an outer angle made inaccurate
        // there (its atan2 of two small entries) is compensated in the other: the matrix
        // rebuilds to a few ulp everywhere, where the book's formula for the kept angle
        // rebuilt it to 1e-8 within 3e-8 of the set. The removed rotation's (sin, cos) are the
        // zeroed angle's atan2 arguments, unnormalised: both entries read share their scale.
        let zeroed = if single.zero_first { 0 } else { 2 };
        let f_zeroed = flipped(&x.formulas[zeroed]);
        let crate::Node::Call(Func::Atan2, za) = f_zeroed.node() else {
            return Err("the zeroed angle's formula is not an atan2".into());
        };
        let (zs, zc) = (bind(&za[0]), bind(&za[1]));
        let undo = construct::rot_axis_cs(seq.0[zeroed], &zc, &-&zs);
        let rm = mat(3, &r);
        let removed = if single.zero_first {
            &undo * &rm
        } else {
            &rm * &undo
        };
        let kept = {
            let m: std::collections::BTreeMap<Symbol, Expr> = (0..9)
                .map(|k| {
                    (
                        Symbol::new(&format!("R{}{}", k / 3 + 1, k % 3 + 1)),
                        removed.entries()[k].clone(),
                    )
                })
                .collect();
            single.combined.subs(&m)
        };
        let (f1, f3) = if single.zero_first {
            (f1, kept)
        } else {
            (kept, f3)
        };
        // Singular (the zeroed angle 0, as the Toolbox puts it) only where the middle angle's
        // sine, the square root in its formula, is below one ulp: the rebuilt matrix is then
        // within an ulp, and the zeroed angle's atan2 no longer reads two rounding errors.
        let mid = sine_of_middle(&x.formulas[1])
            .map(|e| bind(&e))
            .ok_or("the middle angle's formula has no square root")?;
        let sing = bind(&single.combined);
        let order = |a: Expr, b: Expr, c: Expr| if rpy { vec![c, b, a] } else { vec![a, b, c] };
        let regular = order(f1, f2.clone(), f3);
        let singular = if single.zero_first {
            order(Expr::zero(), f2, sing)
        } else {
            order(sing, f2, Expr::zero())
        };
        Ok(Value {
            kind: Kind::Vec(3),
            body: Body::Branch {
                cond: Expr::call(Func::Lt, vec![mid, Expr::num(crate::Rat::new(1, 1 << 52))]),
                then: Box::new(Body::Leaf(singular)),
                otherwise: Box::new(Body::Leaf(regular)),
            },
        })
    }
}

/// `select(x < 0, −k, k)`: k with x's sign (k for x = 0), as a select rather than a branch —
/// the kernels choose a quaternion's representative by it, and a random rotation's sign is
/// random.
/// The square root in a middle angle's `atan2` formula: the magnitude of its sine.
fn sine_of_middle(f: &Expr) -> Option<Expr> {
    let crate::Node::Call(Func::Atan2, a) = f.node() else {
        return None;
    };
    a.iter()
        .find(|x| matches!(x.node(), crate::Node::Call(Func::Sqrt, _)))
        .cloned()
}

fn signed(x: &Expr, k: i64) -> Expr {
    Expr::call(
        Func::Select,
        vec![
            Expr::call(Func::Lt, vec![x.clone(), Expr::zero()]),
            Expr::int(-k),
            Expr::int(k),
        ],
    )
}

/// The principal logarithm of a unit quaternion as a rotation vector, from the quarter angle:
/// for the representative with s ≥ 0 (θ ∈ [0, π]), tan(θ/4) = |v|/(1 + s), so
/// ω = 4·atan(|v|/(1 + s))/|v|·v = ±4·atan1p_sqrt(|v|², |s|)·v — one division, no square
/// root, and no branch (at θ = 0 the function is 1/(1 + s); the sign is a select of ±4, since
/// random rotations have random signs). The inverse of eq. 2.22.
fn quat_log(q: &[Expr]) -> Body {
    let v = &q[1..4];
    let n2 = Expr::add(v.iter().map(|x| x.powi(2)).collect());
    let f = signed(&q[0], 4) * n2.atan1p_sqrt(&q[0].abs());
    Body::Leaf(v.iter().map(|x| &f * x).collect())
}

/// How a model with several cases is written: as branches (the scalar kernels: one case's
/// work), or as one straight line that selects each case's inputs and outputs (the lane
/// kernels: every lane may take another case, and only the selected work is done once).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cases {
    /// `if`/`else` between the cases.
    Branches,
    /// Selects of the cases' inputs before the shared arithmetic, and of its outputs after.
    Selects,
}

/// Shepperd's method: the quaternion of a rotation matrix from its largest of (trace,
/// diagonal), so the square root is never of a small number.
pub(super) fn shepperd(r: &[Expr], fresh: &mut Fresh) -> Body {
    shepperd_with(r, false, Cases::Branches, fresh)
}

/// Shepperd's method with the representative s ≥ 0: the trace case's s = √(1 + tr)/2 is
/// never negative, and each diagonal case is multiplied by select(s < 0, −1, 1) — a product,
/// not a branch, since a random rotation's sign is random (the branch mispredicted half the
/// time: R → q at 1M rotations ran at 0.78× nalgebra).
pub(super) fn shepperd_nonneg(r: &[Expr], cases: Cases, fresh: &mut Fresh) -> Body {
    shepperd_with(r, true, cases, fresh)
}

/// One case of Shepperd's method: the argument of its square root, and where each of
/// [s, x, y, z] comes from — `None` for the case's own component (arg/S = S/4, S = 2·√arg),
/// else the numerator that is divided by S. So each component is one product by 1/S, and the
/// lane form selects the numerators (the argument among them) before one product each.
type ShepperdCase = (Expr, [Option<Expr>; 4]);

fn shepperd_with(r: &[Expr], nonneg: bool, cases: Cases, fresh: &mut Fresh) -> Body {
    let e = |i: usize, j: usize| r[i * 3 + j].clone();
    let one = Expr::one();
    let trace = e(0, 0) + e(1, 1) + e(2, 2);
    let (a, b, c) = (e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1));
    let (p01, p02, p12) = (e(0, 1) + e(1, 0), e(0, 2) + e(2, 0), e(1, 2) + e(2, 1));
    // Each case's square-root argument, 1 + r_kk − (the other two) (1 + tr for the trace), as
    // the two sums its branch is lowered to: the select form binds them by lets (so they are
    // not regrouped with the other cases' terms), and each lane is the scalar kernel's bits.
    let halves = [
        (&one + e(0, 0), e(1, 1) + e(2, 2)),
        (&one - e(1, 1), e(0, 0) - e(2, 2)),
        (&one - e(0, 0), e(1, 1) - e(2, 2)),
        (&one - e(0, 0), e(2, 2) - e(1, 1)),
    ];
    let arg = |k: usize| &halves[k].0 + &halves[k].1;
    let table: [ShepperdCase; 4] = [
        (
            arg(0),
            [None, Some(a.clone()), Some(b.clone()), Some(c.clone())],
        ),
        (
            arg(1),
            [Some(a), None, Some(p01.clone()), Some(p02.clone())],
        ),
        (arg(2), [Some(b), Some(p01), None, Some(p12.clone())]),
        (arg(3), [Some(c), Some(p02), Some(p12), None]),
    ];
    // The four components from the square root's argument and the numerators.
    let finish = |arg: &Expr, from: [Option<&Expr>; 4], sign_it: bool| {
        let big = Expr::int(2) * arg.sqrt();
        let inv = big.recip();
        let sxyz: Vec<Expr> = from
            .iter()
            .map(|n| match n {
                None => arg * &inv,
                Some(n) => *n * &inv,
            })
            .collect();
        if nonneg && sign_it {
            let sign = signed(&sxyz[0], 1);
            return sxyz.iter().map(|x| x * &sign).collect();
        }
        sxyz
    };
    // The case: trace > 0, else the largest diagonal entry (the first of equals).
    let ge = |a: Expr, b: Expr| Expr::call(Func::Ge, vec![a, b]);
    let positive = |x: Expr| Expr::call(Func::Gt, vec![x, Expr::zero()]);
    let mut conds = [
        positive(trace.clone()),
        ge(e(0, 0), e(1, 1)),
        ge(e(0, 0), e(2, 2)),
        ge(e(1, 1), e(2, 2)),
    ];
    match cases {
        Cases::Branches => {
            let leaf = |k: usize| {
                let (arg, from) = &table[k];
                let from = [0, 1, 2, 3].map(|i| from[i].as_ref());
                Body::Leaf(finish(arg, from, k != 0))
            };
            let branch = |cond: &Expr, then: Body, otherwise: Body| Body::Branch {
                cond: cond.clone(),
                then: Box::new(then),
                otherwise: Box::new(otherwise),
            };
            branch(
                &conds[0],
                leaf(0),
                branch(
                    &conds[1],
                    branch(&conds[2], leaf(1), leaf(3)),
                    branch(&conds[3], leaf(2), leaf(3)),
                ),
            )
        }
        Cases::Selects => {
            // The halves, and r00 + r11 of the trace (as the branch form sums it), by lets.
            let names = fresh.names(9);
            let h: Vec<Expr> = names.iter().map(Expr::symbol).collect();
            conds[0] = positive(&h[8] + e(2, 2));
            // The same choice as the branches, as nested selects of the four cases' values.
            let pick = |v: [Expr; 4]| {
                let sel =
                    |c: &Expr, a: Expr, b: Expr| Expr::call(Func::Select, vec![c.clone(), a, b]);
                let [v0, v1, v2, v3] = v;
                sel(
                    &conds[0],
                    v0,
                    sel(
                        &conds[1],
                        sel(&conds[2], v1, v3.clone()),
                        sel(&conds[3], v2, v3),
                    ),
                )
            };
            let d = [0, 1, 2, 3].map(|k| &h[2 * k] + &h[2 * k + 1]);
            let big = Expr::int(2) * pick(d.clone()).sqrt();
            let inv = big.recip();
            // Each component's numerator selected, then one product: 16 selects in all.
            let sxyz: Vec<Expr> = (0..4)
                .map(|i| {
                    let n = [0, 1, 2, 3].map(|k| match &table[k].1[i] {
                        None => d[k].clone(),
                        Some(n) => n.clone(),
                    });
                    pick(n) * &inv
                })
                .collect();
            // In the trace case s = arg/S > 0, so the sign is 1 there and the product exact.
            let out = if nonneg {
                let sign = signed(&sxyz[0], 1);
                sxyz.iter().map(|x| x * &sign).collect()
            } else {
                sxyz
            };
            let mut values: Vec<Expr> = halves.into_iter().flat_map(|(u, v)| [u, v]).collect();
            values.push(e(0, 0) + e(1, 1));
            lets(names, values, Body::Leaf(out))
        }
    }
}

/// The moment of the twist of an SE(3) element from its rotation vector ω and translation t:
/// v = V⁻¹t = t − ½ ω×t + D ω×(ω×t), D = (1 − (θ/2)·cot(θ/2))/θ²; near θ = 0,
/// D ≈ 1/12 + θ²/720.
fn se3_log_translation(fresh: &mut Fresh, w: &[Expr], t: &[Expr]) -> Body {
    let wn = fresh.names(3);
    let ws: Vec<Expr> = wn.iter().map(Expr::symbol).collect();
    let t2n = fresh.names(1);
    let t2 = Expr::symbol(&t2n[0]);
    let un = fresh.names(3);
    let u: Vec<Expr> = un.iter().map(Expr::symbol).collect();
    let uu = cross(&ws, &u);
    let half = t2.sqrt() / Expr::int(2);
    let exact = (Expr::one() - &half * half.cos() / half.sin()) / &t2;
    let taylor = Expr::frac(1, 12) + &t2 / Expr::int(720);
    let arm = |d: Expr| {
        let mut out: Vec<Expr> = (0..3)
            .map(|i| &t[i] - Expr::frac(1, 2) * &u[i] + &d * &uu[i])
            .collect();
        out.extend(ws.iter().cloned());
        Body::Leaf(out)
    };
    let body = Body::Branch {
        cond: Expr::call(Func::Lt, vec![t2.clone(), Expr::frac(1, 100_000_000)]),
        then: Box::new(arm(taylor)),
        otherwise: Box::new(arm(exact)),
    };
    let t2v = Expr::add(ws.iter().map(|x| x.powi(2)).collect());
    lets(
        wn,
        w.to_vec(),
        lets(t2n, vec![t2v], lets(un, cross(&ws, t), body)),
    )
}

/// The exponential of a twist (v, ω) as a vector–quaternion pose: q = exp(ω) (Eq. 2.22) and
/// t = V v = v + B ω×v + C ω×(ω×v), with the half-angle sine and cosine of the quaternion
/// reused: B = 2 sin²(θ/2)/θ², C = (θ − 2 sin(θ/2) cos(θ/2))/θ³.
fn vq_exp(fresh: &mut Fresh, a: &[Expr]) -> Body {
    let (v, w) = (&a[..3], &a[3..6]);
    let t2n = fresh.names(1);
    let t2 = Expr::symbol(&t2n[0]);
    let t2v = Expr::add(w.iter().map(|x| x.powi(2)).collect());
    let mut arm = |q: Vec<Expr>, b: Expr, c: Expr| {
        let un = fresh.names(3);
        let u: Vec<Expr> = un.iter().map(Expr::symbol).collect();
        let uu = cross(w, &u);
        let mut out: Vec<Expr> = (0..3).map(|i| &v[i] + &b * &u[i] + &c * &uu[i]).collect();
        out.extend(q);
        lets(un, cross(w, v), Body::Leaf(out))
    };
    let th = t2.sqrt();
    let h = &th / Expr::int(2);
    let (sh, ch) = (h.sin(), h.cos());
    let k = &sh / &th;
    let mut qe = vec![ch.clone()];
    qe.extend(w.iter().map(|x| &k * x));
    let exact = arm(
        qe,
        Expr::int(2) * sh.powi(2) / &t2,
        (&th - Expr::int(2) * &sh * &ch) / (&t2 * &th),
    );
    let kt = Expr::frac(1, 2) - &t2 / Expr::int(48);
    let mut qt = vec![Expr::one() - &t2 / Expr::int(8)];
    qt.extend(w.iter().map(|x| &kt * x));
    let taylor = arm(
        qt,
        Expr::frac(1, 2) - &t2 / Expr::int(24),
        Expr::frac(1, 6) - &t2 / Expr::int(120),
    );
    lets(
        t2n,
        vec![t2v],
        Body::Branch {
            cond: Expr::call(Func::Lt, vec![t2.clone(), Expr::frac(1, 100_000_000)]),
            then: Box::new(taylor),
            otherwise: Box::new(exact),
        },
    )
}

/// What a quaternion's logarithm is made of, for the arm with s's sign `sign` (q flipped to
/// s ≥ 0) and |u| tiny or not, from |u|² = `n2`: the factor f with ω = f·u (4F with
/// F = atan1p_sqrt(|u|², s), tan(θ/4) = |u|/(1 + s) as in [`quat_log`]; 2/s when tiny) and
/// D = (1 − (θ/2)·cot(θ/2))/θ² — the ω×² coefficient of V⁻¹ and of Jr⁻¹ — with θ/2 = 2|u|F
/// and cot(θ/2) = s/|u|: with g = 4F, D = (1 − g·s/2)/(|u|²·g²), no square root and no
/// further trigonometry (1/12 when tiny).
pub(super) fn quat_log_factors(s0: &Expr, n2: &Expr, sign: i64, small: bool) -> (Expr, Expr) {
    let s = s0 * Expr::int(sign);
    if small {
        (Expr::int(2 * sign) / &s, Expr::frac(1, 12))
    } else {
        let g = Expr::int(4) * n2.atan1p_sqrt(&s);
        let d = (Expr::one() - &g * &s * Expr::frac(1, 2)) / (n2 * g.powi(2));
        (Expr::int(sign) * g, d)
    }
}

/// The logarithm of a vector–quaternion pose as a twist: ω from the quaternion log, and
/// v = t − ½ ω×t + D ω×(ω×t) with D = (1 − (θ/2)·cot(θ/2))/θ², from the quaternion itself
/// ([`quat_log_factors`]).
fn vq_log(fresh: &mut Fresh, a: &[Expr]) -> Body {
    let t = &a[..3];
    let (s0, u) = (&a[3], &a[4..7]);
    let n2n = fresh.names(1);
    let n2 = Expr::symbol(&n2n[0]);
    let n2v = Expr::add(u.iter().map(|x| x.powi(2)).collect());
    let mut arm = |sign: i64, small: bool| {
        let (f, d) = quat_log_factors(s0, &n2, sign, small);
        let wn = fresh.names(3);
        let w: Vec<Expr> = wn.iter().map(Expr::symbol).collect();
        let cn = fresh.names(3);
        let c: Vec<Expr> = cn.iter().map(Expr::symbol).collect();
        let cc = cross(&w, &c);
        let mut out: Vec<Expr> = (0..3)
            .map(|i| &t[i] - Expr::frac(1, 2) * &c[i] + &d * &cc[i])
            .collect();
        out.extend(w.iter().cloned());
        let wv: Vec<Expr> = u.iter().map(|x| &f * x).collect();
        lets(wn, wv, lets(cn, cross(&w, t), Body::Leaf(out)))
    };
    let tiny = Expr::call(Func::Lt, vec![n2.clone(), Expr::frac(1, 10_i64.pow(16))]);
    let by_sign = |sign: i64, arm: &mut dyn FnMut(i64, bool) -> Body| Body::Branch {
        cond: tiny.clone(),
        then: Box::new(arm(sign, true)),
        otherwise: Box::new(arm(sign, false)),
    };
    let neg = by_sign(-1, &mut arm);
    let pos = by_sign(1, &mut arm);
    lets(
        n2n,
        vec![n2v],
        Body::Branch {
            cond: Expr::call(Func::Lt, vec![s0.clone(), Expr::zero()]),
            then: Box::new(neg),
            otherwise: Box::new(pos),
        },
    )
}

/// The logarithm of an SE(2) element as a twist (v₁, v₂, ω): ω = atan2(s, c) and
/// v = V⁻¹ t with V⁻¹ = [k, ω/2; −ω/2, k], k = (ω/2)·cot(ω/2); near ω = 0, k ≈ 1 − ω²/12.
fn se2_log(a: &[Expr]) -> Body {
    let w = a[1].atan2(&a[0]);
    let half = &w / Expr::int(2);
    let (x, y) = (&a[2], &a[3]);
    let out = |k: Expr| Body::Leaf(vec![&k * x + &half * y, &k * y - &half * x, w.clone()]);
    Body::Branch {
        cond: Expr::call(Func::Lt, vec![w.powi(2), Expr::frac(1, 100_000_000)]),
        then: Box::new(out(Expr::one() - w.powi(2) / Expr::int(12))),
        otherwise: Box::new(out(&half * half.cos() / half.sin())),
    }
}

/// The rotation matrix of a unit quaternion in the shared-doubling form
/// (t = 2v; R = I + s\[t\]× + \[v\]×\[t\]×), whose products share `2x`, `2y`, `2z`.
pub fn quat_to_matrix(a: &[Expr]) -> Vec<Expr> {
    let (s, x, y, z) = (&a[0], &a[1], &a[2], &a[3]);
    let two = Expr::int(2);
    let (tx, ty, tz) = (&two * x, &two * y, &two * z);
    let one = Expr::one();
    vec![
        &one - (&ty * y + &tz * z),
        &tx * y - &tz * s,
        &tx * z + &ty * s,
        &tx * y + &tz * s,
        &one - (&tx * x + &tz * z),
        &ty * z - &tx * s,
        &tx * z - &ty * s,
        &ty * z + &tx * s,
        &one - (&tx * x + &ty * y),
    ]
}
