//! The Toolbox's objects: operators on them, their properties and methods, and the static
//! constructors (`SO3.Rx(0.3)`, `SE3.exp(S)`, `UnitQuaternion.rpy(…)`).

use super::args::Args;
use super::value::{fixed, rows, scalar, Pose, PoseKind, Value};
use super::{err, Session, R};
use nalgebra::{DMatrix, Matrix2, Matrix3, Matrix4, Vector2, Vector3, Vector4, Vector6};
use pose_runtime::classic::{self as c, Twist2, Twist3};
use pose_runtime::kernels as k;
use pose_runtime::plucker::Plucker;
use pose_sym::lang::ast::BinOp;
use pose_sym::lang::ast::Span;
use pose_sym::symbolic::SymValue;

/// The classes with static constructors.
pub(super) fn is_class(name: &str) -> bool {
    matches!(
        name,
        "SO2" | "SE2" | "SO3" | "SE3" | "UnitQuaternion" | "Twist" | "Plucker"
    )
}

pub(super) fn m3(m: &DMatrix<f64>) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| m[(i, j)])
}

pub(super) fn m4(m: &DMatrix<f64>) -> Matrix4<f64> {
    Matrix4::from_fn(|i, j| m[(i, j)])
}

pub(super) fn dm<const N: usize, const M: usize>(m: &nalgebra::SMatrix<f64, N, M>) -> DMatrix<f64> {
    DMatrix::from_iterator(N, M, m.iter().copied())
}

pub(super) fn quat(v: &Vector4<f64>) -> [f64; 4] {
    [v[0], v[1], v[2], v[3]]
}

fn qv(q: &[f64; 4]) -> Vector4<f64> {
    Vector4::from(*q)
}

pub(super) fn pose(kind: PoseKind, m: DMatrix<f64>) -> Value {
    Value::Pose(Pose::from_checked(kind, &m))
}

/// The rotation matrix of a pose object.
fn rotation(p: &Pose) -> DMatrix<f64> {
    let n = if p.kind().rigid() {
        p.kind().dim() - 1
    } else {
        p.kind().dim()
    };
    p.m().view((0, 0), (n, n)).into_owned()
}

fn translation(p: &Pose) -> Option<DMatrix<f64>> {
    let n = p.kind().dim();
    p.kind()
        .rigid()
        .then(|| p.m().view((0, n - 1), (n - 1, 1)).into_owned())
}

/// A pose acting on points: the columns of `v` (Euclidean, or homogeneous for a transform),
/// each through the typed API's action.
fn act(p: &Pose, v: &DMatrix<f64>, s: Span) -> R<Value> {
    let kind = p.kind();
    let n = if kind.rigid() {
        kind.dim() - 1
    } else {
        kind.dim()
    };
    if v.nrows() == n {
        let mut out = DMatrix::zeros(n, v.ncols());
        p.act_many(v.as_slice(), out.as_mut_slice());
        return Ok(Value::Num(out.into()));
    }
    if kind.rigid() && v.nrows() == n + 1 {
        // (x, w) ↦ (R x + t w, w): the rotation acts on x, the translation scales with w.
        let t = translation(p).expect("a rigid pose");
        let r = Pose::from_checked(
            if n == 2 { PoseKind::SO2 } else { PoseKind::SO3 },
            &rotation(p),
        );
        let mut out = DMatrix::zeros(n + 1, v.ncols());
        for (j, col) in v.column_iter().enumerate() {
            let w = col[n];
            let q = r.act(&col.as_slice()[..n]);
            for i in 0..n {
                out[(i, j)] = q[i] + t[i] * w;
            }
            out[(n, j)] = w;
        }
        return Ok(Value::Num(out.into()));
    }
    err(
        s,
        format!(
            "{} * v needs {n}-vector columns{}, got {}x{}",
            kind.name(),
            if kind.rigid() {
                format!(" (or homogeneous {}-vectors)", n + 1)
            } else {
                String::new()
            },
            v.nrows(),
            v.ncols()
        ),
    )
}

fn qmul(a: &[f64; 4], b: &[f64; 4]) -> [f64; 4] {
    quat(&c::qqmul(&qv(a), &qv(b)))
}

fn qinv(a: &[f64; 4]) -> [f64; 4] {
    quat(&c::qinv(&qv(a)))
}

pub(super) fn qunit(a: &[f64; 4]) -> [f64; 4] {
    k::quat_normalize(&pose_runtime::group::in_norm_range(*a))
}

/// A unit quaternion from a rotation matrix, scalar part made non-negative.
pub(super) fn quat_of(r: &Matrix3<f64>) -> Value {
    Value::Quat(quat(&c::r2q(r)))
}

impl Session {
    /// Any binary operator: numbers, then the objects' `*`, `/` and `.*`.
    pub(super) fn binary(&mut self, op: BinOp, x: Value, y: Value, s: Span) -> R<Value> {
        match (op, x, y) {
            (_, Value::Num(a), Value::Num(b)) => self.num_binary(op, &a, &b, s),
            (_, x, y) if x.is_symbolic() || y.is_symbolic() => self.sym_binary(op, &x, &y, s),
            (BinOp::Mul, Value::Pose(a), Value::Pose(b)) if a.kind() == b.kind() => {
                Ok(Value::Pose(a.compose(&b).expect("one class")))
            }
            (BinOp::Div, Value::Pose(a), Value::Pose(b)) if a.kind() == b.kind() => {
                Ok(Value::Pose(a.compose(&b.inverse()).expect("one class")))
            }
            (BinOp::Mul | BinOp::Div, Value::Pose(a), Value::Pose(b)) => err(
                s,
                format!(
                    "'{op}' needs two poses of one class, got {} and {}",
                    a.kind().name(),
                    b.kind().name()
                ),
            ),
            (BinOp::Mul, Value::Pose(a), Value::Num(v)) => act(&a, &v, s),
            (BinOp::Mul, Value::Array(a), Value::Num(v)) => super::arrays::act(&a, &v, s),
            (BinOp::Mul, x @ Value::Array(_), y) | (BinOp::Mul, x, y @ Value::Array(_))
                if matches!(y, Value::Array(_) | Value::Pose(_) | Value::Quat(_))
                    && matches!(x, Value::Array(_) | Value::Pose(_) | Value::Quat(_)) =>
            {
                super::arrays::compose(&x, &y, s)
            }
            (BinOp::Mul, Value::Quat(a), Value::Quat(b)) => Ok(Value::Quat(qmul(&a, &b))),
            (BinOp::Div, Value::Quat(a), Value::Quat(b)) => Ok(Value::Quat(qmul(&a, &qinv(&b)))),
            (BinOp::ElMul, Value::Quat(a), Value::Quat(b)) => Ok(Value::Quat(qunit(&qmul(&a, &b)))),
            (BinOp::ElDiv, Value::Quat(a), Value::Quat(b)) => {
                Ok(Value::Quat(qunit(&qmul(&a, &qinv(&b)))))
            }
            (BinOp::Mul, Value::Quat(q), Value::Num(v)) if v.nrows() == 3 => {
                // q·p·q⁻¹ for each column, by the batch path.
                let mut out = DMatrix::zeros(3, v.ncols());
                super::value::in_cache(v.as_slice(), out.as_mut_slice(), |p, o| {
                    pose_runtime::batch::quat_act(&q, p, o)
                })
                .expect("sized as the input");
                Ok(Value::Num(out.into()))
            }
            (BinOp::Mul, Value::Twist3(a), Value::Twist3(b)) => Ok(Value::Twist3(a.compose(&b))),
            (BinOp::Mul, Value::Twist2(a), Value::Twist2(b)) => Ok(Value::Twist2(a.compose(&b))),
            (BinOp::Mul, Value::Num(k), Value::Twist3(t))
            | (BinOp::Mul, Value::Twist3(t), Value::Num(k))
                if k.len() == 1 =>
            {
                Ok(Value::Twist3(Twist3 {
                    s: t.s.map(|x| x * k[(0, 0)]),
                }))
            }
            (BinOp::Mul, Value::Num(k), Value::Twist2(t))
            | (BinOp::Mul, Value::Twist2(t), Value::Num(k))
                if k.len() == 1 =>
            {
                Ok(Value::Twist2(Twist2 {
                    s: t.s.map(|x| x * k[(0, 0)]),
                }))
            }
            (op, x, y) => err(
                s,
                format!(
                    "'{op}' is not defined for a {} and a {}",
                    x.type_name(),
                    y.type_name()
                ),
            ),
        }
    }

    /// `obj.name` without parentheses: a property, or a method that takes no arguments.
    pub(super) fn property(&mut self, o: &Value, name: &str, s: Span) -> R<Value> {
        self.method(o, name, Vec::new(), s)
    }

    /// `obj.name(args)`.
    pub(super) fn method(
        &mut self,
        o: &Value,
        name: &str,
        vals: Vec<(Value, Span)>,
        s: Span,
    ) -> R<Value> {
        if let Value::Sym(v) = o {
            if let Some(out) = self.sym_method(v, name, vals.clone(), s)? {
                return Ok(out);
            }
        }
        let mut a = Args::new(name, s, vals);
        let no_args = |a: &Args| a.count(&[0]);
        match (o, name) {
            (Value::Sym(SymValue::Quat(q)), "s") => {
                no_args(&a).map(|_| Value::Sym(SymValue::Scalar(q.s.clone())))
            }
            (Value::Sym(SymValue::Quat(q)), "v") => no_args(&a)
                .map(|_| Value::Sym(SymValue::Matrix(pose_sym::Matrix::new(1, 3, q.v.to_vec())))),
            (Value::Sym(SymValue::Quat(q)), "R") => {
                no_args(&a).map(|_| Value::Sym(SymValue::Matrix(q.to_rotation())))
            }
            (Value::Quat(q), "s") => no_args(&a).map(|_| scalar(q[0])),
            (Value::Quat(q), "v") => no_args(&a).map(|_| rows(1, 3, &q[1..])),
            (Value::Quat(q), "R") => no_args(&a).map(|_| fixed(&c::q2r(&qv(q)))),
            (Value::Quat(q), "T") => no_args(&a).map(|_| fixed(&c::r2t(&c::q2r(&qv(q))))),
            (Value::Quat(q), "inv" | "conj") => no_args(&a).map(|_| Value::Quat(qinv(q))),
            (Value::Quat(q), "unit") => no_args(&a).map(|_| Value::Quat(qunit(q))),
            (Value::Quat(q), "norm") => {
                no_args(&a).map(|_| scalar(q.iter().map(|x| x * x).sum::<f64>().sqrt()))
            }
            (Value::Quat(q), "double") => no_args(&a).map(|_| rows(1, 4, q)),
            (Value::Quat(q), "SO3") => {
                no_args(&a).map(|_| pose(PoseKind::SO3, dm(&c::q2r(&qv(q)))))
            }
            (Value::Quat(q), "SE3") => {
                no_args(&a).map(|_| pose(PoseKind::SE3, dm(&c::r2t(&c::q2r(&qv(q))))))
            }
            (Value::Quat(q), "toeul" | "torpy" | "toangvec") => {
                let r = c::q2r(&qv(q));
                rotation_to(name, &r, &mut a)
            }
            (Value::Quat(q), "interp") => {
                a.count(&[2])?;
                let Value::Quat(q2) = a.val(0).clone() else {
                    return a.fail(0, "interp takes a UnitQuaternion and a fraction in [0, 1]");
                };
                let t = a.num(1)?;
                Ok(Value::Quat(slerp(q, &q2, t)))
            }
            (Value::Quat(q), "plot") => {
                let r = c::q2r(&qv(q));
                self.plot_frame(dm(&c::r2t(&r)), false, a)
            }
            (Value::Twist2(t), "S") => no_args(&a).map(|_| rows(3, 1, &t.s)),
            (Value::Twist2(t), "ad") => {
                no_args(&a).map(|_| rows(3, 3, &pose_runtime::kernels::se2_ad(&t.s)))
            }
            (Value::Twist2(t), "v") => no_args(&a).map(|_| rows(2, 1, &t.s[..2])),
            (Value::Twist2(t), "w") => no_args(&a).map(|_| scalar(t.s[2])),
            (Value::Twist2(t), "theta") => no_args(&a).map(|_| scalar(t.theta())),
            (Value::Twist2(t), "pole") => no_args(&a).map(|_| fixed(&t.pole())),
            (Value::Twist2(t), "se") => no_args(&a).map(|_| fixed(&t.se())),
            (Value::Twist2(t), "T" | "exp" | "SE2" | "SE") => {
                let m = fixed(&t.t(motion(&a)?));
                Ok(if name.starts_with("SE") {
                    match m {
                        Value::Num(m) => pose(PoseKind::SE2, m.into_matrix()),
                        v => v,
                    }
                } else {
                    m
                })
            }
            (Value::Twist3(t), "S") => no_args(&a).map(|_| rows(6, 1, &t.s)),
            (Value::Twist3(t), "ad") => {
                no_args(&a).map(|_| rows(6, 6, &pose_runtime::kernels::se3_ad(&t.s)))
            }
            (Value::Twist3(t), "v") => no_args(&a).map(|_| fixed(&t.v())),
            (Value::Twist3(t), "w") => no_args(&a).map(|_| fixed(&t.w())),
            (Value::Twist3(t), "theta") => no_args(&a).map(|_| scalar(t.theta())),
            (Value::Twist3(t), "pitch") => no_args(&a).map(|_| scalar(t.pitch())),
            (Value::Twist3(t), "pole") => no_args(&a).map(|_| fixed(&t.pole())),
            (Value::Twist3(t), "se") => no_args(&a).map(|_| fixed(&t.se())),
            (Value::Twist3(t), "line") => no_args(&a).map(|_| Value::Line(t.plucker())),
            (Value::Twist3(t), "T" | "exp" | "SE3" | "SE") => {
                let m = dm(&t.t(motion(&a)?));
                Ok(if name.starts_with("SE") {
                    pose(PoseKind::SE3, m)
                } else {
                    Value::Num(m.into())
                })
            }
            (Value::Line(l), "v") => no_args(&a).map(|_| rows(3, 1, &l.moment())),
            (Value::Line(l), "w") => no_args(&a).map(|_| rows(3, 1, &l.direction())),
            (Value::Line(l), "pp") => no_args(&a).map(|_| rows(3, 1, &l.point())),
            (Value::Line(l), "point") => {
                // L.point(λ): the point λ along the unit direction from the point nearest
                // the origin (L.point with no λ is that point), as the Toolbox's.
                let p0 = l.point();
                if a.is_empty() {
                    return Ok(rows(3, 1, &p0));
                }
                a.count(&[1])?;
                let lams = a.mat(0)?;
                let w = l.direction();
                let n = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
                let mut out = DMatrix::zeros(3, lams.len());
                for (j, lam) in lams.iter().enumerate() {
                    for i in 0..3 {
                        out[(i, j)] = p0[i] + lam * w[i] / n;
                    }
                }
                Ok(Value::Num(out.into()))
            }
            (Value::Line(l), "closest") => {
                a.count(&[1])?;
                let p = a.vecn(0, 3)?;
                let p = [p[0], p[1], p[2]];
                Ok(Value::List(vec![
                    rows(3, 1, &l.closest(&p)),
                    scalar(l.distance_to_point(&p)),
                ]))
            }
            (Value::Line(l), "distance") => {
                a.count(&[1])?;
                let Value::Line(m) = a.val(0) else {
                    return a.fail(0, "distance takes another Plucker line");
                };
                Ok(scalar(l.distance(m)))
            }
            (Value::Line(l), "plot") => self.plot_line(*l, a),
            (Value::Pose(p), "T") => no_args(&a).map(|_| {
                Value::Num(if p.kind().rigid() {
                    p.m().clone().into()
                } else {
                    homogeneous(&p.m()).into()
                })
            }),
            (Value::Pose(p), "R") => no_args(&a).map(|_| Value::Num(rotation(p).into())),
            (Value::Pose(p), "t" | "transl") => match translation(p) {
                Some(t) => no_args(&a).map(|_| Value::Num(t.into())),
                None => err(s, format!("an {} has no translation", p.kind().name())),
            },
            (Value::Pose(p), "double") => no_args(&a).map(|_| Value::Num(p.m().into())),
            (Value::Pose(p), "inv") => no_args(&a).map(|_| Value::Pose(p.inverse())),
            (Value::Pose(p), "Ad") => no_args(&a).map(|_| Value::Num(p.adjoint().into())),
            (Value::Pose(p), "theta" | "angle")
                if p.kind().dim() == 2 || p.kind() == PoseKind::SE2 =>
            {
                no_args(&a)?;
                let r = rotation(p);
                Ok(scalar(r[(1, 0)].atan2(r[(0, 0)])))
            }
            (Value::Pose(p), "log") => {
                no_args(&a)?;
                Ok(Value::Num(match p.kind() {
                    PoseKind::SO2 => dm(&c::trlog2(&Matrix2::from_fn(|i, j| p.m()[(i, j)]))).into(),
                    PoseKind::SE2 => dm(&c::trlog2_se2(&m3(&p.m()))).into(),
                    PoseKind::SO3 => dm(&c::trlog(&m3(&p.m()))).into(),
                    PoseKind::SE3 => dm(&c::trlog_se3(&m4(&p.m()))).into(),
                }))
            }
            (Value::Pose(p), "Twist") => {
                no_args(&a)?;
                match p.kind() {
                    PoseKind::SE2 => Ok(Value::Twist2(Twist2::from_matrix(&m3(&p.m())))),
                    PoseKind::SE3 => Ok(Value::Twist3(Twist3::from_matrix(&m4(&p.m())))),
                    k => err(s, format!("an {} has no twist: use SE2 or SE3", k.name())),
                }
            }
            (Value::Pose(p), "UnitQuaternion")
                if p.kind().dim() >= 3 && p.kind() != PoseKind::SE2 =>
            {
                no_args(&a)?;
                Ok(quat_of(&m3(&rotation(p))))
            }
            (Value::Pose(p), "toeul" | "torpy" | "toangvec")
                if p.kind() == PoseKind::SO3 || p.kind() == PoseKind::SE3 =>
            {
                rotation_to(name, &m3(&rotation(p)), &mut a)
            }
            (Value::Pose(p), "SO3") if p.kind() == PoseKind::SE3 => {
                no_args(&a).map(|_| pose(PoseKind::SO3, rotation(p)))
            }
            (Value::Pose(p), "SE3") if p.kind() == PoseKind::SO3 => {
                no_args(&a).map(|_| pose(PoseKind::SE3, homogeneous(&p.m())))
            }
            (Value::Pose(p), "SO2") if p.kind() == PoseKind::SE2 => {
                no_args(&a).map(|_| pose(PoseKind::SO2, rotation(p)))
            }
            (Value::Pose(p), "SE2") if p.kind() == PoseKind::SO2 => {
                no_args(&a).map(|_| pose(PoseKind::SE2, homogeneous(&p.m())))
            }
            (Value::Pose(p), "plot") => {
                let two_d = p.kind().dim() == 2 || p.kind() == PoseKind::SE2;
                let m = match p.kind() {
                    PoseKind::SO2 => lift2(&homogeneous(&p.m())),
                    PoseKind::SE2 => lift2(&p.m()),
                    PoseKind::SO3 => homogeneous(&p.m()),
                    PoseKind::SE3 => p.m().clone(),
                };
                self.plot_frame(m, two_d, a)
            }
            (Value::Pose(p), "interp") => {
                a.count(&[2])?;
                let Value::Pose(q) = a.val(0).clone() else {
                    return a.fail(0, "interp takes another pose and a fraction in [0, 1]");
                };
                if q.kind() != p.kind() || p.kind() != PoseKind::SE3 {
                    return a.fail(0, "interp works between two SE3 poses");
                }
                let t = a.num(1)?;
                Ok(pose(
                    PoseKind::SE3,
                    dm(&interp_se3(&m4(&p.m()), &m4(&q.m()), t)),
                ))
            }
            (Value::Array(arr), "plot") => {
                let ms = (0..arr.len()).map(|i| arr.homogeneous(i)).collect();
                self.plot_frames(ms, a)
            }
            (Value::Array(arr), _) => array_method(arr, name, &mut a, s),
            (Value::Func(f), _) => err(
                s,
                format!(
                    "a function handle has no '.{name}' (call it: f({}))",
                    f.params.join(", ")
                ),
            ),
            (o, _) => err(
                s,
                format!("a {} has no property or method '{name}'", o.type_name()),
            ),
        }
    }

    /// `SO3.Rx(0.3)`, `SE3.rpy(…)`, `UnitQuaternion.angvec(…)`, `SE3.exp(S)`, `Plucker(…)`.
    pub(super) fn static_call(
        &mut self,
        class: &str,
        method: &str,
        vals: Vec<(Value, Span)>,
        s: Span,
    ) -> R<Value> {
        if vals.iter().any(|(v, _)| v.is_symbolic()) {
            return self.sym_static(class, method, vals, s);
        }
        let mut a = Args::new(&format!("{class}.{method}"), s, vals);
        let deg = a.flag("deg");
        let ang = |v: f64| if deg { v.to_radians() } else { v };
        if class == "Plucker" {
            return match method {
                "points" | "pp" => {
                    a.count(&[2])?;
                    plucker(&a)
                }
                "wv" => {
                    a.count(&[2])?;
                    let (w, v) = (a.vecn(0, 3)?, a.vecn(1, 3)?);
                    Plucker::new([v[0], v[1], v[2]], [w[0], w[1], w[2]])
                        .map(Value::Line)
                        .or_else(|e| a.fail(1, format!("Plucker.wv(w, v): {e}")))
                }
                _ => err(
                    s,
                    format!("Plucker has no constructor '{method}' (use Plucker(p1, p2))"),
                ),
            };
        }
        // The Toolbox's order option, taken once (and only by the rpy constructors).
        let order = if method == "rpy" {
            rpy_order(&mut a)
        } else {
            c::RpyOrder::Zyx
        };
        // Many rows of angles, or a vector of angles about one axis (the Toolbox's SO3.Rx(θ)
        // of a vector θ: rpy rows with the other two zero): an array of as many values, by
        // the batch.
        if matches!(class, "SO3" | "SE3" | "UnitQuaternion") && a.len() == 1 {
            let rows = match method {
                "rpy" | "eul" => super::arrays::angle_rows(a.val(0), deg),
                "Rx" | "Ry" | "Rz" => super::arrays::axis_rows(a.val(0), method, deg),
                _ => None,
            };
            if let Some(rows) = rows {
                let width = if class == "SE3" { 12 } else { 9 };
                super::limits::check_array(rows.len(), width, class, s)?;
                let r = if method == "eul" {
                    super::arrays::from_eul(&rows)
                } else {
                    super::arrays::from_rpy(&rows, order)
                };
                return Ok(Value::Array(super::arrays::of_rotations(class, r)));
            }
        }
        let rot: Option<Matrix3<f64>> = match method {
            "Rx" | "Ry" | "Rz" => {
                let th = ang(a.nums(1)?[0]);
                Some(match method {
                    "Rx" => c::rotx(th),
                    "Ry" => c::roty(th),
                    _ => c::rotz(th),
                })
            }
            "eul" => {
                let v = a.nums(3)?;
                Some(c::eul2r(ang(v[0]), ang(v[1]), ang(v[2])))
            }
            "rpy" => {
                let v = a.nums(3)?;
                Some(c::rpy2r(ang(v[0]), ang(v[1]), ang(v[2]), order))
            }
            "angvec" => {
                a.count(&[2])?;
                let v = a.vec3(1)?;
                if v.norm() == 0.0 {
                    return a.fail(1, format!("{}: the axis has zero length", a.name));
                }
                Some(c::angvec2r(ang(a.num(0)?), &v))
            }
            "oa" => {
                a.count(&[2])?;
                Some(oa(&a)?)
            }
            _ => None,
        };
        if let Some(r) = rot {
            return Ok(match class {
                "SO3" => pose(PoseKind::SO3, dm(&r)),
                "SE3" => pose(PoseKind::SE3, dm(&c::r2t(&r))),
                "UnitQuaternion" => quat_of(&r),
                _ => return err(s, format!("{class} has no constructor '{method}'")),
            });
        }
        match (class, method) {
            ("SO2", "exp") => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                let th = if m.len() == 1 {
                    m[(0, 0)]
                } else {
                    let m = a.square(0, &[2])?;
                    m[(1, 0)]
                };
                Ok(pose(PoseKind::SO2, dm(&c::trexp2(th))))
            }
            ("SE2", "exp") => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                let v = if m.len() == 3 {
                    Vector3::from_vec(a.vecn(0, 3)?)
                } else {
                    c::vexa2(&m3(&a.square(0, &[3])?))
                };
                Ok(pose(PoseKind::SE2, dm(&c::trexp2_twist(&v))))
            }
            ("SO3", "exp") => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                if m.nrows() >= 2 && m.ncols() == 3 {
                    // One rotation vector a row: an array, by the exp and q → R batches.
                    super::limits::check_array(m.nrows(), 9, class, s)?;
                    let w: Vec<[f64; 3]> = (0..m.nrows())
                        .map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
                        .collect();
                    return Ok(Value::Array(super::arrays::exp_rows(&w)));
                }
                let w = if m.len() == 3 {
                    a.vec3(0)?
                } else {
                    c::vex(&m3(&a.square(0, &[3])?))
                };
                Ok(pose(PoseKind::SO3, dm(&c::trexp(&w))))
            }
            ("SE3", "exp") => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                let v = if m.len() == 6 {
                    Vector6::from_vec(a.vecn(0, 6)?)
                } else {
                    c::vexa(&m4(&a.square(0, &[4])?))
                };
                Ok(pose(PoseKind::SE3, dm(&c::trexp_twist(&v))))
            }
            _ => err(s, format!("{class} has no constructor '{method}'")),
        }
    }
}

/// The motion parameter of `tw.T(θ)`: θ, or 1 for `tw.T` (the twist as it is).
fn motion(a: &Args) -> R<f64> {
    if a.is_empty() {
        return Ok(1.0);
    }
    a.count(&[1])?;
    a.num(0)
}

/// `'zyx'` (default), `'xyz'` or `'yxz'`, removed from the arguments.
pub(super) fn rpy_order(a: &mut Args) -> c::RpyOrder {
    if a.flag("xyz") {
        c::RpyOrder::Xyz
    } else if a.flag("yxz") {
        c::RpyOrder::Yxz
    } else {
        a.flag("zyx");
        c::RpyOrder::Zyx
    }
}

/// `oa2r(o, a)`, with the vectors checked non-zero and not parallel.
pub(super) fn oa(a: &Args) -> R<Matrix3<f64>> {
    let (o, ap) = (a.vec3(0)?, a.vec3(1)?);
    if o.norm() == 0.0 || ap.norm() == 0.0 {
        return a.fail(
            if o.norm() == 0.0 { 0 } else { 1 },
            format!("{}: the vector has zero length", a.name),
        );
    }
    if o.cross(&ap).norm() < 1e-12 * o.norm() * ap.norm() {
        return a.fail(
            1,
            format!("{}: o and a are parallel: they define no frame", a.name),
        );
    }
    Ok(c::oa2r(&o, &ap))
}

/// A method of a pose array: the conversions by the batch (`.torpy`, `.toeul`, `.double`,
/// `.UnitQuaternion`, `.SO3`, `.SE3`, `.inv`), each giving one value per element.
pub(super) fn array_method(
    arr: &super::arrays::PoseArray,
    name: &str,
    a: &mut Args,
    s: Span,
) -> R<Value> {
    use super::arrays::{self as ar, PoseArray};
    use std::rc::Rc;
    match (arr, name) {
        (_, "torpy") => {
            let order = rpy_order(a);
            a.count(&[0])?;
            Ok(ar::to_rpy(&arr.rotations(), order, false))
        }
        (_, "toeul") => {
            let flip = a.flag("flip");
            a.count(&[0])?;
            Ok(ar::to_eul(&arr.rotations(), flip, false))
        }
        (_, "inv") => {
            a.count(&[0])?;
            Ok(Value::Array(arr.inverse()))
        }
        (PoseArray::SE3(v), "t") => {
            a.count(&[0])?;
            let t: Vec<[f64; 3]> = v.iter().map(|x| [x[9], x[10], x[11]]).collect();
            Ok(ar::rows(&t, false))
        }
        (PoseArray::Quat(q), "double") => {
            a.count(&[0])?;
            Ok(ar::rows(q, false))
        }
        (PoseArray::SO3(_) | PoseArray::SE3(_), "UnitQuaternion") => {
            a.count(&[0])?;
            Ok(Value::Array(PoseArray::Quat(Rc::new(arr.quaternions()))))
        }
        (PoseArray::Quat(_) | PoseArray::SE3(_), "SO3") => {
            a.count(&[0])?;
            Ok(Value::Array(PoseArray::SO3(Rc::new(arr.rotations().into_owned()))))
        }
        (PoseArray::SO3(_) | PoseArray::Quat(_), "SE3") => {
            a.count(&[0])?;
            super::limits::check_array(arr.len(), 12, "SE3", s)?;
            Ok(Value::Array(ar::of_rotations("SE3", arr.rotations().into_owned())))
        }
        _ => err(
            s,
            format!(
                "a {} of {} has no method '{name}' here (the arrays convert with .torpy, .toeul, .UnitQuaternion, .SO3, .SE3, .inv{}; index one for the rest: R(1).{name})",
                arr.type_name(),
                arr.len(),
                match arr {
                    PoseArray::Quat(_) => ", .double",
                    PoseArray::SE3(_) => ", .t",
                    PoseArray::SO3(_) => "",
                }
            ),
        ),
    }
}

/// `.toeul`, `.torpy`, `.toangvec` of a rotation.
fn rotation_to(name: &str, r: &Matrix3<f64>, a: &mut Args) -> R<Value> {
    match name {
        "toeul" => {
            let flip = a.flag("flip");
            a.count(&[0])?;
            Ok(fixed(&c::tr2eul(r, flip).transpose()))
        }
        "torpy" => {
            let order = rpy_order(a);
            a.count(&[0])?;
            Ok(fixed(&c::tr2rpy(r, order).transpose()))
        }
        _ => {
            a.count(&[0])?;
            let (t, v) = c::tr2angvec(r);
            Ok(Value::List(vec![scalar(t), fixed(&v.transpose())]))
        }
    }
}

/// A rotation matrix padded to a homogeneous one.
pub(super) fn homogeneous(r: &DMatrix<f64>) -> DMatrix<f64> {
    let n = r.nrows();
    let mut t = DMatrix::identity(n + 1, n + 1);
    t.view_mut((0, 0), (n, n)).copy_from(r);
    t
}

/// A 3×3 planar transform as a 4×4 one in the z = 0 plane.
pub(super) fn lift2(t: &DMatrix<f64>) -> DMatrix<f64> {
    let mut m = DMatrix::identity(4, 4);
    m.view_mut((0, 0), (2, 2))
        .copy_from(&t.view((0, 0), (2, 2)));
    m[(0, 3)] = t[(0, 2)];
    m[(1, 3)] = t[(1, 2)];
    m
}

/// Spherical linear interpolation, the shorter way round (the typed API's).
pub(super) fn slerp(a: &[f64; 4], b: &[f64; 4], t: f64) -> [f64; 4] {
    use pose_runtime::types::UnitQuaternion as Q;
    Q::new_unchecked(*a)
        .slerp(&Q::new_unchecked(*b), t)
        .components()
}

/// Interpolation between poses as the Toolbox does it (the typed API's `SE3::interp`).
pub(super) fn interp_se3(a: &Matrix4<f64>, b: &Matrix4<f64>, t: f64) -> Matrix4<f64> {
    use pose_runtime::types::SE3;
    let typed = |m: &Matrix4<f64>| {
        SE3::from_array_unchecked(k::se3_from_matrix(&std::array::from_fn(|i| {
            m[(i / 4, i % 4)]
        })))
    };
    typed(a).interp(&typed(b), t).into()
}

/// `Plucker(p1, p2)`: the line through two points.
pub(super) fn plucker(a: &Args) -> R<Value> {
    let (p, q) = (a.vecn(0, 3)?, a.vecn(1, 3)?);
    Plucker::from_points([p[0], p[1], p[2]], [q[0], q[1], q[2]])
        .map(Value::Line)
        .or_else(|e| match e {
            pose_runtime::group::PoseError::ZeroNorm => a.fail(
                1,
                "Plucker(p1, p2): the two points are the same: they define no line",
            ),
            e => a.fail(0, format!("Plucker(p1, p2): {e}")),
        })
}

/// The 2D pieces the builtins share.
pub(super) fn v2(v: &[f64]) -> Vector2<f64> {
    Vector2::new(v[0], v[1])
}
