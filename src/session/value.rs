//! The interpreter's values and how the chapter prints them.

use nalgebra::DMatrix;
use pose_runtime::classic::{Twist2, Twist3};
use pose_runtime::format::{format_g, format_scalar, format_short};
use pose_runtime::plucker::Plucker;
use pose_sym::lang::ast::Ex;
use serde_json::{json, Value as Json};
use std::collections::BTreeMap;
use std::rc::Rc;

/// Which pose class an object is (the Toolbox's `SO2`, `SE2`, `SO3`, `SE3`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseKind {
    /// A 2D rotation; its matrix is 2×2.
    SO2,
    /// A 2D rigid transform; 3×3.
    SE2,
    /// A 3D rotation; 3×3.
    SO3,
    /// A 3D rigid transform; 4×4.
    SE3,
}

impl PoseKind {
    /// The class name as MATLAB prints it.
    pub fn name(self) -> &'static str {
        match self {
            PoseKind::SO2 => "SO2",
            PoseKind::SE2 => "SE2",
            PoseKind::SO3 => "SO3",
            PoseKind::SE3 => "SE3",
        }
    }

    /// The size of its matrix.
    pub fn dim(self) -> usize {
        match self {
            PoseKind::SO2 => 2,
            PoseKind::SE2 | PoseKind::SO3 => 3,
            PoseKind::SE3 => 4,
        }
    }

    /// Whether it carries a translation.
    pub fn rigid(self) -> bool {
        matches!(self, PoseKind::SE2 | PoseKind::SE3)
    }

    /// The Rust type behind it, and that type's size in bytes (what `about` prints).
    pub fn rust_type(self) -> (&'static str, usize) {
        use pose_runtime::types as t;
        match self {
            PoseKind::SO2 => (
                std::any::type_name::<t::SO2<f64>>(),
                std::mem::size_of::<t::SO2<f64>>(),
            ),
            PoseKind::SE2 => (
                std::any::type_name::<t::SE2<f64>>(),
                std::mem::size_of::<t::SE2<f64>>(),
            ),
            PoseKind::SO3 => (
                std::any::type_name::<t::SO3<f64>>(),
                std::mem::size_of::<t::SO3<f64>>(),
            ),
            PoseKind::SE3 => (
                std::any::type_name::<t::SE3<f64>>(),
                std::mem::size_of::<t::SE3<f64>>(),
            ),
        }
    }
}

/// A pose object: a value of pose-runtime's typed API, so that composing, inverting and acting
/// on points run the generated kernels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pose {
    /// `SO2`.
    SO2(pose_runtime::types::SO2<f64>),
    /// `SE2`.
    SE2(pose_runtime::types::SE2<f64>),
    /// `SO3`.
    SO3(pose_runtime::types::SO3<f64>),
    /// `SE3`.
    SE3(pose_runtime::types::SE3<f64>),
}

impl Pose {
    /// Its class.
    pub fn kind(&self) -> PoseKind {
        match self {
            Pose::SO2(_) => PoseKind::SO2,
            Pose::SE2(_) => PoseKind::SE2,
            Pose::SO3(_) => PoseKind::SO3,
            Pose::SE3(_) => PoseKind::SE3,
        }
    }

    /// Its matrix: the rotation, or the homogeneous transform.
    pub fn m(&self) -> DMatrix<f64> {
        let n = self.kind().dim();
        match self {
            Pose::SO2(p) => DMatrix::from_row_slice(n, n, &p.matrix()),
            Pose::SE2(p) => DMatrix::from_row_slice(n, n, &p.matrix()),
            Pose::SO3(p) => DMatrix::from_row_slice(n, n, &p.matrix()),
            Pose::SE3(p) => DMatrix::from_row_slice(n, n, &p.matrix()),
        }
    }

    /// The object of a class from a matrix already checked to be one of its kind (a
    /// rotation, or a rigid transform with its bottom row [0 … 0 1]).
    pub fn from_checked(kind: PoseKind, m: &DMatrix<f64>) -> Pose {
        use pose_runtime::types as t;
        let at = |i: usize, j: usize| m[(i, j)];
        match kind {
            PoseKind::SO2 => Pose::SO2(t::SO2::from_array_unchecked([at(0, 0), at(1, 0)])),
            PoseKind::SE2 => Pose::SE2(t::SE2::from_array_unchecked([
                at(0, 0),
                at(1, 0),
                at(0, 2),
                at(1, 2),
            ])),
            PoseKind::SO3 => Pose::SO3(t::SO3::from_matrix_unchecked(std::array::from_fn(|k| {
                at(k / 3, k % 3)
            }))),
            PoseKind::SE3 => Pose::SE3(t::SE3::from_array_unchecked(std::array::from_fn(|k| {
                if k < 9 {
                    at(k / 3, k % 3)
                } else {
                    at(k - 9, 3)
                }
            }))),
        }
    }

    /// `a * b` for two poses of one class, by the typed API (`None` for two classes).
    pub fn compose(&self, o: &Pose) -> Option<Pose> {
        Some(match (self, o) {
            (Pose::SO2(a), Pose::SO2(b)) => Pose::SO2(*a * *b),
            (Pose::SE2(a), Pose::SE2(b)) => Pose::SE2(*a * *b),
            (Pose::SO3(a), Pose::SO3(b)) => Pose::SO3(*a * *b),
            (Pose::SE3(a), Pose::SE3(b)) => Pose::SE3(*a * *b),
            _ => return None,
        })
    }

    /// The inverse (the transpose of a rotation; Eq. 2.25 for a transform).
    pub fn inverse(&self) -> Pose {
        use pose_runtime::group::LieGroup;
        match self {
            Pose::SO2(a) => Pose::SO2(a.inverse()),
            Pose::SE2(a) => Pose::SE2(a.inverse()),
            Pose::SO3(a) => Pose::SO3(a.inverse()),
            Pose::SE3(a) => Pose::SE3(a.inverse()),
        }
    }

    /// `T.Ad`: the adjoint (spatialmath's name), through pose-runtime's generated kernel —
    /// `[R, [t]×R; 0, R]` for SE3 with the twist ordered (v, ω), `R` for SO3,
    /// `[R, (t₂, −t₁)ᵀ; 0, 1]` for SE2, `[1]` for SO2.
    pub fn adjoint(&self) -> DMatrix<f64> {
        use pose_runtime::group::Jacobians;
        match self {
            Pose::SO2(a) => DMatrix::from_column_slice(1, 1, a.adjoint().as_slice()),
            Pose::SE2(a) => DMatrix::from_column_slice(3, 3, a.adjoint().as_slice()),
            Pose::SO3(a) => DMatrix::from_column_slice(3, 3, a.adjoint().as_slice()),
            Pose::SE3(a) => DMatrix::from_column_slice(6, 6, a.adjoint().as_slice()),
        }
    }

    /// The pose acting on many points: `flat` holds them one after another (a 2×N or 3×N
    /// column-major matrix), `out` the results — pose-runtime's batch path (the cores share
    /// a long batch).
    pub fn act_many(&self, flat: &[f64], out: &mut [f64]) {
        use pose_runtime::batch as b;
        let done = match self {
            Pose::SO2(a) => in_cache(flat, out, |p, o| b::so2_act(a.as_array(), p, o)),
            Pose::SE2(a) => in_cache(flat, out, |p, o| b::se2_act(a.as_array(), p, o)),
            Pose::SO3(a) => in_cache(flat, out, |p, o| b::so3_act(a.as_array(), p, o)),
            Pose::SE3(a) => in_cache(flat, out, |p, o| b::se3_act(a.as_array(), p, o)),
        };
        done.expect("the caller sized the output as the input");
    }

    /// The pose acting on one point (2 or 3 coordinates, as its class).
    pub fn act(&self, p: &[f64]) -> Vec<f64> {
        match self {
            Pose::SO2(a) => (*a * [p[0], p[1]]).to_vec(),
            Pose::SE2(a) => (*a * [p[0], p[1]]).to_vec(),
            Pose::SO3(a) => (*a * [p[0], p[1], p[2]]).to_vec(),
            Pose::SE3(a) => (*a * [p[0], p[1], p[2]]).to_vec(),
        }
    }
}

/// A batch over a column-major buffer of P-vectors, in pieces below the batches' streaming
/// threshold (`pose_runtime::batch::STREAM_MIN_BYTES`): the session reads what it computes
/// next, so its results stay in the cache (streamed, `tic; P = rand(3, 1e6); Q = homtrans(T,
/// P); toc` took 43–48 ms against 39–44).
pub fn in_cache<const P: usize, E>(
    input: &[f64],
    out: &mut [f64],
    mut batch: impl FnMut(&[[f64; P]], &mut [[f64; P]]) -> Result<(), E>,
) -> Result<(), E> {
    let piece = pose_runtime::batch::STREAM_MIN_BYTES / (2 * 8 * P);
    let (input, out) = (input.as_chunks::<P>().0, out.as_chunks_mut::<P>().0);
    for (p, o) in input.chunks(piece).zip(out.chunks_mut(piece)) {
        batch(p, o)?;
    }
    Ok(())
}

/// An anonymous function `@(params) body` with the variables it captured.
#[derive(Clone, Debug, PartialEq)]
pub struct Lambda {
    /// The parameter names.
    pub params: Vec<String>,
    /// The body.
    pub body: Ex,
    /// The variables visible where it was written.
    pub captured: BTreeMap<String, Value>,
}

/// A real matrix shared by the values that hold it and copied only when one of them changes
/// it (copy on write): a variable passed to a function, or assigned to another, is not
/// copied — `n = size(P)` of a 3×10⁶ point set took 2–13 ms copying it. Reads through
/// `Deref` (`&DMatrix`); a write through `DerefMut` first makes the matrix its own.
///
/// ```
/// use pose::session::Mat;
/// let a = Mat::from(nalgebra::DMatrix::from_element(2, 2, 1.0));
/// let mut b = a.clone();
/// b[(0, 0)] = 5.0;
/// assert_eq!((a[(0, 0)], b[(0, 0)]), (1.0, 5.0));
/// ```
///
/// A matrix of 0s and 1s may be MATLAB's `logical` class — what comparisons, `~`, `&`, `|`,
/// `isnan`, `any`, `true`, `logical(x)` give — which indexes as a mask (`P(:, P(3, :) > 0)`
/// picks the columns where it is 1) where a matrix of numbers indexes by position.
#[derive(Clone, Debug, PartialEq)]
pub struct Mat(Rc<DMatrix<f64>>, bool);

impl Mat {
    /// The matrix itself, copied only if it is shared.
    pub fn into_matrix(self) -> DMatrix<f64> {
        Rc::try_unwrap(self.0).unwrap_or_else(|m| (*m).clone())
    }

    /// A logical matrix: `m`'s entries made 1 where nonzero (NaN too) and 0 elsewhere.
    pub fn logical(m: DMatrix<f64>) -> Mat {
        Mat(Rc::new(m.map(|x| if x != 0.0 { 1.0 } else { 0.0 })), true)
    }

    /// A logical matrix of entries that are already 0 or 1 (a comparison's).
    pub(super) fn mask(m: DMatrix<f64>) -> Mat {
        debug_assert!(m.iter().all(|x| *x == 0.0 || *x == 1.0));
        Mat(Rc::new(m), true)
    }

    /// The same entries, logical or not as `of` is (a transpose or an index of it).
    pub(super) fn like(m: DMatrix<f64>, of: &Mat) -> Mat {
        Mat(Rc::new(m), of.1)
    }

    /// Whether this is a logical matrix (a mask when it indexes).
    pub fn is_logical(&self) -> bool {
        self.1
    }
}

impl From<DMatrix<f64>> for Mat {
    fn from(m: DMatrix<f64>) -> Mat {
        Mat(Rc::new(m), false)
    }
}

impl std::ops::Deref for Mat {
    type Target = DMatrix<f64>;
    fn deref(&self) -> &DMatrix<f64> {
        &self.0
    }
}

impl std::ops::DerefMut for Mat {
    fn deref_mut(&mut self) -> &mut DMatrix<f64> {
        Rc::make_mut(&mut self.0)
    }
}

/// A value of the `pose` language.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A real matrix; a scalar is 1×1.
    Num(Mat),
    /// A string (an option such as `'deg'`, or text).
    Str(String),
    /// A complex matrix (what `eig` returns).
    Complex(DMatrix<nalgebra::Complex<f64>>),
    /// A symbolic scalar or matrix (from `syms`).
    Sym(pose_sym::symbolic::SymValue),
    /// A unit quaternion `[s, x, y, z]`, s ≥ 0 at construction.
    Quat([f64; 4]),
    /// A 2D twist.
    Twist2(Twist2),
    /// A 3D twist.
    Twist3(Twist3),
    /// A Plücker line.
    Line(Plucker),
    /// An SO2/SE2/SO3/SE3 object.
    Pose(Pose),
    /// Two or more SO3, SE3 or UnitQuaternion values (`SO3.rpy(A)` of an N×3 `A`).
    Array(super::arrays::PoseArray),
    /// An anonymous function.
    Func(Rc<Lambda>),
    /// The outputs of a call with several (`[th, v] = tr2angvec(R)`).
    List(Vec<Value>),
    /// What a command such as `trplot` returns: nothing to display.
    Nothing,
}

/// A number as JSON: finite ones as numbers, the others as the strings `"Inf"`, `"-Inf"` and
/// `"NaN"` (JSON has no such numbers; `null` would lose which it was).
pub fn num_json(x: f64) -> Json {
    if x.is_finite() {
        json!(x)
    } else if x.is_nan() {
        json!("NaN")
    } else if x > 0.0 {
        json!("Inf")
    } else {
        json!("-Inf")
    }
}

/// A 1×1 numeric value.
pub fn scalar(v: f64) -> Value {
    Value::Num(DMatrix::from_element(1, 1, v).into())
}

/// A 1×1 logical value (MATLAB's `true` or `false`).
pub fn yes(c: bool) -> Value {
    Value::Num(Mat::mask(DMatrix::from_element(
        1,
        1,
        if c { 1.0 } else { 0.0 },
    )))
}

/// A numeric matrix from row-major data.
pub fn rows(r: usize, c: usize, data: &[f64]) -> Value {
    Value::Num(DMatrix::from_row_slice(r, c, data).into())
}

/// A numeric value from a fixed-size nalgebra matrix.
pub fn fixed<const N: usize, const M: usize>(m: &nalgebra::SMatrix<f64, N, M>) -> Value {
    Value::Num(DMatrix::from_iterator(N, M, m.iter().copied()).into())
}

fn mat_rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// `%g` with the sign of a negative zero kept, as the book prints `(-0 -0 -0; 1 0 0)`.
fn g_signed(v: f64) -> String {
    if v == 0.0 && v.is_sign_negative() {
        "-0".into()
    } else {
        format_g(v)
    }
}

fn join_g(v: &[f64]) -> String {
    v.iter().map(|x| g_signed(*x)).collect::<Vec<_>>().join(" ")
}

/// A 2D twist as the book prints it: `( 2 -1; 1 )`.
pub fn twist2_text(t: &Twist2) -> String {
    format!("( {}; {} )", join_g(&t.s[..2]), g_signed(t.s[2]))
}

/// A 3D twist as the book prints it: `( 1.1204 1.6446 3.1778; 0.041006 0.4087 0.78907 )`.
pub fn twist3_text(t: &Twist3) -> String {
    format!("( {}; {} )", join_g(&t.s[..3]), join_g(&t.s[3..]))
}

impl Value {
    /// Whether the value holds symbols (or exact symbolic numbers).
    pub fn is_symbolic(&self) -> bool {
        matches!(self, Value::Sym(_))
    }

    /// What kind of value this is, for error messages and `about`.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Num(m) if m.len() == 1 => "scalar",
            Value::Num(_) => "matrix",
            Value::Str(_) => "string",
            Value::Complex(_) => "complex matrix",
            Value::Sym(_) => "symbolic value",
            Value::Quat(_) => "UnitQuaternion",
            Value::Twist2(_) => "Twist (2D)",
            Value::Twist3(_) => "Twist (3D)",
            Value::Line(_) => "Plucker",
            Value::Pose(p) => p.kind().name(),
            Value::Array(a) => a.type_name(),
            Value::Func(_) => "function_handle",
            Value::List(_) => "list of outputs",
            Value::Nothing => "nothing",
        }
    }

    /// The text displayed after `name =` (no trailing newline).
    pub fn display(&self) -> String {
        match self {
            Value::Num(m) if m.is_empty() => "     []".into(),
            Value::Num(m) if m.len() > super::limits::MAX_PRINT_ELEMENTS => format!(
                "    ({})",
                super::limits::too_many_to_print(m.nrows(), m.ncols()).unwrap_or_default()
            ),
            Value::Complex(m) if m.len() > super::limits::MAX_PRINT_ELEMENTS => format!(
                "    ({})",
                super::limits::too_many_to_print(m.nrows(), m.ncols()).unwrap_or_default()
            ),
            // MATLAB indents a scalar four columns, the minus sign taking the fourth.
            Value::Num(m) if m.len() == 1 && m[(0, 0)] < 0.0 => {
                format!("   {}", format_scalar(m[(0, 0)]))
            }
            Value::Num(m) if m.len() == 1 => format!("    {}", format_scalar(m[(0, 0)])),
            Value::Num(m) => format_short(&mat_rows(m)),
            Value::Str(s) => format!("    '{s}'"),
            Value::Complex(m) => super::complex::display(m),
            Value::Sym(v) => match super::limits::too_large(v) {
                Some(note) => format!("    ({note})"),
                None => v.to_string().trim_end_matches('\n').to_string(),
            },
            Value::Quat(q) => {
                let [s, x, y, z] = q.map(format_g);
                format!("{s} < {x}, {y}, {z} >")
            }
            Value::Twist2(t) => twist2_text(t),
            Value::Twist3(t) => twist3_text(t),
            Value::Line(l) => l.to_string(),
            Value::Pose(p) => format_short(&mat_rows(&p.m())),
            Value::Array(a) => a.display(),
            Value::Func(f) => format!(
                "    @({}) {}",
                f.params.join(", "),
                super::text::expr_text(&f.body)
            ),
            Value::List(v) => v.first().map(Value::display).unwrap_or_default(),
            Value::Nothing => String::new(),
        }
    }

    /// The value as JSON (what `pose eval --json` prints): numbers, lists of rows,
    /// `{"s", "v"}` for a quaternion, `{"S", …}` for a twist, `{"type", "T"}` for an object,
    /// `{"v", "w"}` for a line, a list for several outputs.
    pub fn to_json(&self) -> Json {
        let m_json = |m: &DMatrix<f64>| {
            Json::Array(
                mat_rows(m)
                    .into_iter()
                    .map(|r| Json::Array(r.into_iter().map(num_json).collect()))
                    .collect(),
            )
        };
        match self {
            Value::Num(m) if m.len() > super::limits::MAX_PRINT_ELEMENTS => {
                json!({ "error": super::limits::too_many_to_print(m.nrows(), m.ncols()) })
            }
            Value::Complex(m) if m.len() > super::limits::MAX_PRINT_ELEMENTS => {
                json!({ "error": super::limits::too_many_to_print(m.nrows(), m.ncols()) })
            }
            Value::Num(m) if m.len() == 1 => num_json(m[(0, 0)]),
            Value::Num(m) => m_json(m),
            Value::Str(s) => json!(s),
            Value::Complex(m) => Json::Array(
                (0..m.nrows())
                    .map(|i| {
                        Json::Array(
                            (0..m.ncols())
                                .map(|j| json!({"re": m[(i, j)].re, "im": m[(i, j)].im}))
                                .collect(),
                        )
                    })
                    .collect(),
            ),
            Value::Sym(v) => match super::limits::too_large(v) {
                Some(note) => json!({ "error": note }),
                None => json!(v.to_string().trim_end()),
            },
            Value::Quat(q) => json!({"s": q[0], "v": [q[1], q[2], q[3]]}),
            Value::Twist2(t) => {
                json!({"S": t.s, "theta": t.theta(), "pole": [t.pole()[0], t.pole()[1]]})
            }
            Value::Twist3(t) => {
                let p = t.pole();
                json!({"S": t.s, "theta": t.theta(), "pitch": t.pitch(), "pole": [p[0], p[1], p[2]]})
            }
            Value::Line(l) => json!({"v": l.moment(), "w": l.direction()}),
            Value::Pose(p) => json!({"type": p.kind().name(), "T": m_json(&p.m())}),
            Value::Array(a) => a.to_json(),
            Value::Func(_) => json!(self.display().trim()),
            Value::List(v) => Json::Array(v.iter().map(Value::to_json).collect()),
            Value::Nothing => Json::Null,
        }
    }
}
