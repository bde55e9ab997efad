//! Pose arrays: many rotations or poses of one class in one value — the Toolbox's object
//! arrays and spatialmath-python's multi-valued objects (`R = SO3.rpy(A)` for an N×3 `A`,
//! `R.torpy()` its N×3 angles, `R(i)` one of them, `R * P` each acting on its column of P) —
//! every operation on them one call of pose-runtime's batch path (`pose_runtime::batch`), so
//! that a million rotations convert in milliseconds.
//!
//! An array holds two or more values: one is the ordinary object (`SO3.rpy([0.1 0.2 0.3])`,
//! `R(2)`), so nothing that works on one object changes.
//!
//! ```
//! use pose::session::{value::Value, Session};
//! let mut s = Session::new();
//! s.run("R = SO3.rpy([0.1 0.2 0.3; 0 0 0.5]); E = R.torpy(); n = numel(R); R2 = R(2);")
//!     .unwrap();
//! let Some(Value::Num(e)) = s.var("E") else { panic!("E is N×3") };
//! assert_eq!(e.shape(), (2, 3));
//! assert!((e[(1, 2)] - 0.5).abs() < 1e-15);
//! assert!(matches!(s.var("R"), Some(Value::Array(a)) if a.len() == 2));
//! assert!(matches!(s.var("R2"), Some(Value::Pose(_))));
//! ```

use super::value::{Pose, Value};
use super::{err, R};
use pose_runtime::batch as b;
use pose_runtime::kernels as k;
use pose_sym::lang::ast::Span;
use std::borrow::Cow;
use std::rc::Rc;

/// Many values of one class, in the kernels' layouts (shared: a variable read is not a copy).
#[derive(Clone, Debug, PartialEq)]
pub enum PoseArray {
    /// Rotation matrices, each row-major.
    SO3(Rc<Vec<[f64; 9]>>),
    /// Rigid transforms, each (R row-major, t).
    SE3(Rc<Vec<[f64; 12]>>),
    /// Unit quaternions, each [s, x, y, z].
    Quat(Rc<Vec<[f64; 4]>>),
}

/// The batch's length check cannot fail where the caller sized the output as the input.
const SIZED: &str = "the output is sized as the input";

impl PoseArray {
    /// How many values.
    pub fn len(&self) -> usize {
        match self {
            PoseArray::SO3(v) => v.len(),
            PoseArray::SE3(v) => v.len(),
            PoseArray::Quat(v) => v.len(),
        }
    }

    /// Whether it holds no values (never, as made by the session: an array holds two or
    /// more).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The class of each value, as the Toolbox names it.
    pub fn class(&self) -> &'static str {
        match self {
            PoseArray::SO3(_) => "SO3",
            PoseArray::SE3(_) => "SE3",
            PoseArray::Quat(_) => "UnitQuaternion",
        }
    }

    /// What kind of value this is, for error messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            PoseArray::SO3(_) => "SO3 array",
            PoseArray::SE3(_) => "SE3 array",
            PoseArray::Quat(_) => "UnitQuaternion array",
        }
    }

    /// The doubles one value takes.
    pub fn width(&self) -> usize {
        match self {
            PoseArray::SO3(_) => 9,
            PoseArray::SE3(_) => 12,
            PoseArray::Quat(_) => 4,
        }
    }

    /// The value of several, or the one object of one.
    pub fn into_value(self) -> Value {
        if self.len() == 1 {
            self.element(0)
        } else {
            Value::Array(self)
        }
    }

    /// The `i`th value (from 0) as the ordinary object.
    pub fn element(&self, i: usize) -> Value {
        use pose_runtime::types as t;
        match self {
            PoseArray::SO3(v) => Value::Pose(Pose::SO3(t::SO3::from_matrix_unchecked(v[i]))),
            PoseArray::SE3(v) => Value::Pose(Pose::SE3(t::SE3::from_array_unchecked(v[i]))),
            PoseArray::Quat(v) => Value::Quat(v[i]),
        }
    }

    /// The `i`th value's 4×4 homogeneous matrix (a rotation's with zero translation).
    pub fn homogeneous(&self, i: usize) -> nalgebra::DMatrix<f64> {
        let mut m = nalgebra::DMatrix::identity(4, 4);
        let (r, t) = match self {
            PoseArray::SO3(v) => (v[i], [0.0; 3]),
            PoseArray::SE3(v) => (
                std::array::from_fn(|j| v[i][j]),
                [v[i][9], v[i][10], v[i][11]],
            ),
            PoseArray::Quat(v) => (k::quat_to_matrix(&v[i]), [0.0; 3]),
        };
        for row in 0..3 {
            for col in 0..3 {
                m[(row, col)] = r[row * 3 + col];
            }
            m[(row, 3)] = t[row];
        }
        m
    }

    /// The values at `idx` (from 0): an array, or the object for one index.
    pub fn pick(&self, idx: &[usize]) -> Value {
        fn sub<const N: usize>(v: &[[f64; N]], idx: &[usize]) -> Rc<Vec<[f64; N]>> {
            Rc::new(idx.iter().map(|&i| v[i]).collect())
        }
        match self {
            PoseArray::SO3(v) => PoseArray::SO3(sub(v, idx)),
            PoseArray::SE3(v) => PoseArray::SE3(sub(v, idx)),
            PoseArray::Quat(v) => PoseArray::Quat(sub(v, idx)),
        }
        .into_value()
    }

    /// The rotation matrices (an SO3 array's own, not copied; an SE3's rotation; a
    /// quaternion's matrix by the batch).
    pub fn rotations(&self) -> Cow<'_, [[f64; 9]]> {
        match self {
            PoseArray::SO3(v) => Cow::Borrowed(v.as_slice()),
            PoseArray::SE3(v) => v.iter().map(|a| std::array::from_fn(|j| a[j])).collect(),
            PoseArray::Quat(v) => {
                let mut r = vec![[0.0; 9]; v.len()];
                b::quat_to_matrix(v, &mut r).expect(SIZED);
                Cow::Owned(r)
            }
        }
    }

    /// The unit quaternions (s ≥ 0 from a matrix, by the batch: Shepperd's method).
    pub fn quaternions(&self) -> Vec<[f64; 4]> {
        match self {
            PoseArray::Quat(v) => v.to_vec(),
            _ => {
                let r = self.rotations();
                let mut q = vec![[0.0; 4]; r.len()];
                b::quat_from_matrix(&r, &mut q).expect(SIZED);
                q
            }
        }
    }

    /// The inverse of each value (by the batch for SE3 and quaternions).
    pub fn inverse(&self) -> PoseArray {
        match self {
            PoseArray::SO3(v) => PoseArray::SO3(Rc::new(v.iter().map(k::so3_inverse).collect())),
            PoseArray::SE3(v) => {
                let mut o = vec![[0.0; 12]; v.len()];
                b::se3_inverse(v, &mut o).expect(SIZED);
                PoseArray::SE3(Rc::new(o))
            }
            PoseArray::Quat(v) => {
                let mut o = vec![[0.0; 4]; v.len()];
                b::quat_inverse(v, &mut o).expect(SIZED);
                PoseArray::Quat(Rc::new(o))
            }
        }
    }

    /// The note shown for an array too large to print (the value is kept), if it is one.
    fn too_many_to_print(&self) -> Option<String> {
        let max = super::limits::MAX_PRINT_ELEMENTS;
        (self.len().saturating_mul(self.width()) > max).then(|| {
            format!(
                "a {} of {}: more than {max} elements, too large to print (index part of it, or end the statement with ;)",
                self.type_name(),
                self.len()
            )
        })
    }

    /// The text displayed after `name =`: each value under its index, `(1) =`, as the
    /// object prints; past the session's print limit a note (the value is kept).
    pub fn display(&self) -> String {
        if let Some(note) = self.too_many_to_print() {
            return format!("    ({note})");
        }
        (0..self.len())
            .map(|i| format!("  ({}) =\n{}", i + 1, self.element(i).display()))
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// The value as JSON: `{"type", "values"}`, each value as the object's JSON.
    pub fn to_json(&self) -> serde_json::Value {
        if let Some(note) = self.too_many_to_print() {
            return serde_json::json!({ "error": note });
        }
        let values: Vec<serde_json::Value> =
            (0..self.len()).map(|i| self.element(i).to_json()).collect();
        serde_json::json!({ "type": self.type_name(), "values": values })
    }
}

/// The rotations of each (roll, pitch, yaw) row, radians, by the batch.
pub fn from_rpy(rpy: &[[f64; 3]], order: pose_runtime::classic::RpyOrder) -> Vec<[f64; 9]> {
    use pose_runtime::classic::RpyOrder;
    let mut r = vec![[0.0; 9]; rpy.len()];
    match order {
        RpyOrder::Zyx => b::so3_from_rpy_zyx(rpy, &mut r),
        RpyOrder::Xyz => b::so3_from_rpy_xyz(rpy, &mut r),
        RpyOrder::Yxz => b::so3_from_rpy_yxz(rpy, &mut r),
    }
    .expect(SIZED);
    r
}

/// The rotations of each ZYZ Euler row (φ, θ, ψ), radians, by the batch.
pub fn from_eul(eul: &[[f64; 3]]) -> Vec<[f64; 9]> {
    let mut r = vec![[0.0; 9]; eul.len()];
    b::so3_from_eul(eul, &mut r).expect(SIZED);
    r
}

/// The rotations of each rotation vector (`SO3.exp` of rows): the exponential's batch to
/// unit quaternions (Eq. 2.22), then their matrices.
pub fn exp_rows(w: &[[f64; 3]]) -> PoseArray {
    let mut q = vec![[0.0; 4]; w.len()];
    b::quat_exp(w, &mut q).expect(SIZED);
    let mut r = vec![[0.0; 9]; w.len()];
    b::quat_to_matrix(&q, &mut r).expect(SIZED);
    PoseArray::SO3(Rc::new(r))
}

/// An SE3 value in the kernels' layout: R row-major, then t.
pub fn se3(r: &[f64; 9], t: [f64; 3]) -> [f64; 12] {
    std::array::from_fn(|j| if j < 9 { r[j] } else { t[j - 9] })
}

/// An array of `class` from rotations: SO3, SE3 (zero translation) or unit quaternions.
pub fn of_rotations(class: &str, r: Vec<[f64; 9]>) -> PoseArray {
    match class {
        "SE3" => PoseArray::SE3(Rc::new(r.iter().map(|m| se3(m, [0.0; 3])).collect())),
        "UnitQuaternion" => {
            let mut q = vec![[0.0; 4]; r.len()];
            b::quat_from_matrix(&r, &mut q).expect(SIZED);
            PoseArray::Quat(Rc::new(q))
        }
        _ => PoseArray::SO3(Rc::new(r)),
    }
}

/// The N×M matrix of N rows (angles in degrees with `deg`): N×3 angles or translations,
/// N×4 quaternions [s, x, y, z] (the Toolbox's `q.double`).
pub fn rows<const M: usize>(v: &[[f64; M]], deg: bool) -> Value {
    let scale = |x: f64| if deg { x.to_degrees() } else { x };
    let m = nalgebra::DMatrix::from_fn(v.len(), M, |i, j| scale(v[i][j]));
    Value::Num(m.into())
}

/// The (roll, pitch, yaw) of each rotation as N×3, by the batch (degrees with `deg`).
pub fn to_rpy(r: &[[f64; 9]], order: pose_runtime::classic::RpyOrder, deg: bool) -> Value {
    use pose_runtime::classic::RpyOrder;
    let mut e = vec![[0.0; 3]; r.len()];
    match order {
        RpyOrder::Zyx => b::so3_to_rpy_zyx(r, &mut e),
        RpyOrder::Xyz => b::so3_to_rpy_xyz(r, &mut e),
        RpyOrder::Yxz => b::so3_to_rpy_yxz(r, &mut e),
    }
    .expect(SIZED);
    rows(&e, deg)
}

/// The ZYZ Euler angles of each rotation as N×3: by the batch (θ ≥ 0), or with `flip`
/// (θ ≤ 0) each through the classic `tr2eul` (degrees with `deg`).
pub fn to_eul(r: &[[f64; 9]], flip: bool, deg: bool) -> Value {
    let mut e = vec![[0.0; 3]; r.len()];
    if flip {
        for (o, m) in e.iter_mut().zip(r) {
            let a = pose_runtime::classic::tr2eul(&nalgebra::Matrix3::from_row_slice(m), true);
            *o = [a[0], a[1], a[2]];
        }
    } else {
        b::so3_to_eul(r, &mut e).expect(SIZED);
    }
    rows(&e, deg)
}

/// `a * b` where one side or both are arrays of one class: pairwise for two arrays of one
/// length (by the batch), each with the one object otherwise.
pub fn compose(a: &Value, b_: &Value, at: Span) -> R<Value> {
    type Pairwise<const N: usize> =
        fn(&[[f64; N]], &[[f64; N]], &mut [[f64; N]]) -> Result<(), b::LengthMismatch>;
    fn pairwise<const N: usize>(
        x: &[[f64; N]],
        y: &[[f64; N]],
        batch: Pairwise<N>,
    ) -> Vec<[f64; N]> {
        let mut o = vec![[0.0; N]; x.len()];
        batch(x, y, &mut o).expect(SIZED);
        o
    }
    let mismatch = |n: usize, m: usize| {
        err(
            at,
            format!("'*' of two pose arrays needs one length (or one object), got {n} and {m}"),
        )
    };
    use PoseArray as P;
    let out = match (a, b_) {
        (Value::Array(P::SO3(x)), Value::Array(P::SO3(y))) if x.len() == y.len() => {
            P::SO3(Rc::new(pairwise(x, y, b::so3_compose)))
        }
        (Value::Array(P::SE3(x)), Value::Array(P::SE3(y))) if x.len() == y.len() => {
            P::SE3(Rc::new(pairwise(x, y, b::se3_compose)))
        }
        (Value::Array(P::Quat(x)), Value::Array(P::Quat(y))) if x.len() == y.len() => {
            P::Quat(Rc::new(pairwise(x, y, b::quat_compose)))
        }
        (Value::Array(x), Value::Array(y)) if x.class() == y.class() => {
            return mismatch(x.len(), y.len())
        }
        (Value::Array(P::SO3(x)), Value::Pose(Pose::SO3(p))) => P::SO3(Rc::new(
            x.iter().map(|r| k::so3_compose(r, p.as_array())).collect(),
        )),
        (Value::Pose(Pose::SO3(p)), Value::Array(P::SO3(y))) => P::SO3(Rc::new(
            y.iter().map(|r| k::so3_compose(p.as_array(), r)).collect(),
        )),
        (Value::Array(P::SE3(x)), Value::Pose(Pose::SE3(p))) => P::SE3(Rc::new(
            x.iter().map(|t| k::se3_compose(t, p.as_array())).collect(),
        )),
        (Value::Pose(Pose::SE3(p)), Value::Array(P::SE3(y))) => P::SE3(Rc::new(
            y.iter().map(|t| k::se3_compose(p.as_array(), t)).collect(),
        )),
        (Value::Array(P::Quat(x)), Value::Quat(q)) => {
            P::Quat(Rc::new(x.iter().map(|a| k::quat_compose(a, q)).collect()))
        }
        (Value::Quat(q), Value::Array(P::Quat(y))) => {
            P::Quat(Rc::new(y.iter().map(|a| k::quat_compose(q, a)).collect()))
        }
        (x, y) => {
            return err(
                at,
                format!(
                    "'*' needs poses of one class, got a {} and a {}",
                    x.type_name(),
                    y.type_name()
                ),
            )
        }
    };
    Ok(Value::Array(out))
}

/// `A * P`: the `i`th value acting on the `i`th column of the 3×N `p`, or each value on the
/// one point of a 3×1 `p` (a 3×N result either way).
pub fn act(a: &PoseArray, p: &nalgebra::DMatrix<f64>, at: Span) -> R<Value> {
    let n = a.len();
    if p.nrows() != 3 || (p.ncols() != n && p.ncols() != 1) {
        return err(
            at,
            format!(
                "a {} of {n} acts on a 3x{n} matrix (a column each) or on one 3-vector, got {}x{}",
                a.type_name(),
                p.nrows(),
                p.ncols()
            ),
        );
    }
    let col = |j: usize| -> [f64; 3] {
        let j = if p.ncols() == 1 { 0 } else { j };
        [p[(0, j)], p[(1, j)], p[(2, j)]]
    };
    let mut out = nalgebra::DMatrix::zeros(3, n);
    for j in 0..n {
        let q = match a {
            PoseArray::SO3(v) => k::so3_act(&v[j], &col(j)),
            PoseArray::SE3(v) => k::se3_act(&v[j], &col(j)),
            PoseArray::Quat(v) => k::quat_act(&v[j], &col(j)),
        };
        out.column_mut(j).copy_from_slice(&q);
    }
    Ok(Value::Num(out.into()))
}

/// The (roll, pitch, yaw) rows of a vector of two or more angles about the x (`Rx`), y
/// (`Ry`) or z axis (`Rz`), in radians (`deg`: converted), or `None` where the argument is
/// not such a vector.
pub fn axis_rows(v: &Value, method: &str, deg: bool) -> Option<Vec<[f64; 3]>> {
    let Value::Num(m) = v else { return None };
    (m.len() >= 2 && (m.nrows() == 1 || m.ncols() == 1)).then(|| {
        m.iter()
            .map(|&t| {
                let t = if deg { t.to_radians() } else { t };
                match method {
                    "Rx" => [t, 0.0, 0.0],
                    "Ry" => [0.0, t, 0.0],
                    _ => [0.0, 0.0, t],
                }
            })
            .collect()
    })
}

/// The rows of an N×3 matrix (N ≥ 2) given as one argument, in radians (`deg`: converted),
/// or `None` where the argument is not one (the single-object forms take it).
pub fn angle_rows(v: &Value, deg: bool) -> Option<Vec<[f64; 3]>> {
    let Value::Num(m) = v else { return None };
    (m.nrows() >= 2 && m.ncols() == 3).then(|| {
        (0..m.nrows())
            .map(|i| {
                let r = [m[(i, 0)], m[(i, 1)], m[(i, 2)]];
                if deg {
                    r.map(f64::to_radians)
                } else {
                    r
                }
            })
            .collect()
    })
}
