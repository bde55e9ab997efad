//! The functions: the Toolbox's classic ones (through `pose_runtime::classic`), the object
//! constructors, and the MATLAB builtins the chapter uses.

use super::args::Args;
use super::objects::{dm, homogeneous, m3, m4, oa, plucker, pose, quat_of, rpy_order, v2};
use super::value::{fixed, rows, scalar, PoseKind, Value};
use super::{err, printf, Session, R};
use nalgebra::{DMatrix, Matrix2, Vector3, Vector4, Vector6};
use pose_runtime::classic::{self as c, Twist2, Twist3};
use pose_sym::lang::ast::{Ex, Span};

/// How the error for a name that is neither a variable nor a function begins.
pub(super) const UNKNOWN: &str = "unknown function or variable";

impl Session {
    /// Calls a function by name. `nargout` is how many outputs the caller takes (0 when the
    /// value is only displayed). A symbolic argument sends the call to its symbolic side.
    pub(super) fn call(&mut self, name: &str, args: &[Ex], s: Span, nargout: usize) -> R<Value> {
        let vals = self.eval_args(args)?;
        if let Some(f) = self.functions.get(name).cloned() {
            return self.call_function(&f, vals, s, nargout);
        }
        // A method in functional form: toeul(R) for R.toeul (Table 2.3).
        if super::registry::lookup(name).is_none() {
            if let Some((
                o @ (Value::Pose(_)
                | Value::Array(_)
                | Value::Quat(_)
                | Value::Twist2(_)
                | Value::Twist3(_)
                | Value::Line(_)),
                _,
            )) = vals.first()
            {
                let o = o.clone();
                return self.method(&o, name, vals[1..].to_vec(), s);
            }
        }
        let Some(f) = super::registry::lookup(name) else {
            let hint = super::registry::nearest(name)
                .map(|n| format!(" (did you mean {n}?)"))
                .unwrap_or_default();
            return err(s, format!("{UNKNOWN} '{name}'{hint}"));
        };
        super::registry::check_options(f, &vals, s)?;
        if super::symbolic::is_session_function(name) || vals.iter().any(|(v, _)| v.is_symbolic()) {
            return self.sym_call(name, vals, s, nargout);
        }
        self.call_values(name, vals, s, nargout)
    }

    /// Calls the numeric side of a function on evaluated arguments.
    pub(super) fn call_values(
        &mut self,
        name: &str,
        vals: Vec<(Value, Span)>,
        s: Span,
        nargout: usize,
    ) -> R<Value> {
        let mut a = Args::new(name, s, vals);
        self.builtin(name, &mut a, nargout)
    }

    fn builtin(&mut self, name: &str, a: &mut Args, nargout: usize) -> R<Value> {
        let s = a.span;
        let deg = a.flag("deg");
        a.flag("rad");
        let ang = |v: f64| if deg { v.to_radians() } else { v };
        if let (1, Some(Value::Complex(m))) = (a.len(), (!a.is_empty()).then(|| a.val(0))) {
            if let Some(v) = super::complex::function(name, m) {
                return Ok(v);
            }
        }
        if let Some(v) = super::numeric::function(name, a, nargout)? {
            return Ok(v);
        }
        Ok(match name {
            // Constants (MATLAB lets them be called: pi, eps).
            "pi" => {
                a.count(&[0])?;
                scalar(std::f64::consts::PI)
            }
            "eps" => {
                a.count(&[0])?;
                scalar(f64::EPSILON)
            }
            // 2D.
            "rot2" => fixed(&c::rot2(ang(a.nums(1)?[0]))),
            "trot2" => fixed(&c::trot2(ang(a.nums(1)?[0]))),
            "transl2" => {
                if a.len() == 1 && a.mat(0)?.shape() == (3, 3) {
                    let t = a.square(0, &[3])?;
                    a.check_bottom(0, &t)?;
                    fixed(&c::transl2_of(&m3(&t)))
                } else {
                    let v = a.nums(2)?;
                    fixed(&c::transl2(v[0], v[1]))
                }
            }
            "SO2" => match a.len() {
                0 => pose(PoseKind::SO2, DMatrix::identity(2, 2)),
                _ => {
                    a.count(&[1])?;
                    let m = a.mat(0)?;
                    if m.len() == 1 {
                        pose(PoseKind::SO2, dm(&c::rot2(ang(m[(0, 0)]))))
                    } else {
                        let r = a.square(0, &[2])?;
                        a.check_rotation(0, r.transpose().as_slice(), 2)?;
                        pose(PoseKind::SO2, r)
                    }
                }
            },
            "SE2" => match a.len() {
                0 => pose(PoseKind::SE2, DMatrix::identity(3, 3)),
                1 if a.mat(0)?.shape() == (3, 3) => {
                    let t = a.square(0, &[3])?;
                    let r = t.view((0, 0), (2, 2)).into_owned();
                    a.check_rotation(0, r.transpose().as_slice(), 2)?;
                    a.check_bottom(0, &t)?;
                    pose(PoseKind::SE2, t)
                }
                1 if a.mat(0)?.shape() == (2, 2) => {
                    let r = a.square(0, &[2])?;
                    a.check_rotation(0, r.transpose().as_slice(), 2)?;
                    pose(PoseKind::SE2, homogeneous(&r))
                }
                1 => {
                    let v = a.mat(0)?;
                    let v: Vec<f64> = match v.len() {
                        // SE2(theta): a pure rotation (Table 2.1).
                        1 => vec![0.0, 0.0, a.num(0)?],
                        2 => a.vecn(0, 2)?,
                        _ => a.vecn(0, 3)?,
                    };
                    let th = v.get(2).map_or(0.0, |t| ang(*t));
                    pose(
                        PoseKind::SE2,
                        dm(&(c::transl2(v[0], v[1]) * c::trot2(th))),
                    )
                }
                _ => {
                    a.count(&[2, 3])?;
                    let x = a.num(0)?;
                    let y = a.num(1)?;
                    let th = if a.len() == 3 { ang(a.num(2)?) } else { 0.0 };
                    pose(PoseKind::SE2, dm(&(c::transl2(x, y) * c::trot2(th))))
                }
            },
            "skew" => match a.mat(0)?.len() {
                1 => {
                    a.count(&[1])?;
                    fixed(&c::skew2(a.num(0)?))
                }
                _ => {
                    a.count(&[1])?;
                    fixed(&c::skew(&a.vec3(0)?))
                }
            },
            "vex" => {
                a.count(&[1])?;
                let m = a.square(0, &[2, 3])?;
                if m.nrows() == 2 {
                    scalar(c::vex2(&Matrix2::from_fn(|i, j| m[(i, j)])))
                } else {
                    fixed(&c::vex(&m3(&m)))
                }
            }
            "skewa" => {
                a.count(&[1])?;
                match a.mat(0)?.len() {
                    3 => fixed(&c::skewa2(&Vector3::from_vec(a.vecn(0, 3)?))),
                    _ => fixed(&c::skewa(&Vector6::from_vec(a.vecn(0, 6)?))),
                }
            }
            "vexa" => {
                a.count(&[1])?;
                match a.square(0, &[3, 4])?.nrows() {
                    3 => fixed(&c::vexa2(&m3(&*a.mat(0)?))),
                    _ => fixed(&c::vexa(&m4(&*a.mat(0)?))),
                }
            }
            "trexp2" => {
                a.count(&[1, 2])?;
                let m = a.mat(0)?;
                let k = if a.len() == 2 { a.num(1)? } else { 1.0 };
                match (m.len(), m.shape()) {
                    (1, _) => fixed(&c::trexp2(m[(0, 0)] * k)),
                    (3, (3, 1) | (1, 3)) => {
                        fixed(&c::trexp2_twist(&(Vector3::from_vec(a.vecn(0, 3)?) * k)))
                    }
                    (_, (2, 2)) => fixed(&c::trexp2(m[(1, 0)] * k)),
                    (_, (3, 3)) => fixed(&c::trexp2_twist(&(c::vexa2(&m3(&m)) * k))),
                    _ => return a.fail(0, "trexp2 takes a scalar, a 3-vector, or a 2x2 or 3x3 matrix"),
                }
            }
            "trlog2" => {
                a.count(&[1])?;
                let m = a.square(0, &[2, 3])?;
                if m.nrows() == 2 {
                    a.check_rotation(0, m.transpose().as_slice(), 2)?;
                    fixed(&c::trlog2(&Matrix2::from_fn(|i, j| m[(i, j)])))
                } else {
                    let r = m.view((0, 0), (2, 2)).into_owned();
                    a.check_rotation(0, r.transpose().as_slice(), 2)?;
                    a.check_bottom(0, &m)?;
                    fixed(&c::trlog2_se2(&m3(&m)))
                }
            }
            // 3D rotation.
            "rotx" => fixed(&c::rotx(ang(a.nums(1)?[0]))),
            "roty" => fixed(&c::roty(ang(a.nums(1)?[0]))),
            "rotz" => fixed(&c::rotz(ang(a.nums(1)?[0]))),
            "trotx" => fixed(&c::trotx(ang(a.nums(1)?[0]))),
            "troty" => fixed(&c::troty(ang(a.nums(1)?[0]))),
            "trotz" => fixed(&c::trotz(ang(a.nums(1)?[0]))),
            "eul2r" | "eul2tr" => {
                let v = a.nums(3)?;
                let r = c::eul2r(ang(v[0]), ang(v[1]), ang(v[2]));
                if name == "eul2r" {
                    fixed(&r)
                } else {
                    fixed(&c::r2t(&r))
                }
            }
            "tr2eul" => {
                let flip = a.flag("flip");
                a.count(&[1])?;
                if let Value::Array(arr) = a.val(0) {
                    // One row per rotation, by the batch.
                    return Ok(super::arrays::to_eul(&arr.rotations(), flip, deg));
                }
                let e = c::tr2eul(&a.rot3(0)?, flip);
                fixed(&(if deg { e.map(f64::to_degrees) } else { e }).transpose())
            }
            "rpy2r" | "rpy2tr" => {
                let order = rpy_order(a);
                if a.len() == 1 && super::arrays::angle_rows(a.val(0), false).is_some() {
                    return a.fail(
                        0,
                        format!("{name} takes one (roll, pitch, yaw): for many rows A, SO3.rpy(A) or SE3.rpy(A) makes an array of that many (R.torpy() gives the rows back)"),
                    );
                }
                let v = a.nums(3)?;
                let r = c::rpy2r(ang(v[0]), ang(v[1]), ang(v[2]), order);
                if name == "rpy2r" {
                    fixed(&r)
                } else {
                    fixed(&c::r2t(&r))
                }
            }
            "tr2rpy" => {
                let order = rpy_order(a);
                a.count(&[1])?;
                if let Value::Array(arr) = a.val(0) {
                    // One row per rotation, by the batch.
                    return Ok(super::arrays::to_rpy(&arr.rotations(), order, deg));
                }
                let e = c::tr2rpy(&a.rot3(0)?, order);
                fixed(&(if deg { e.map(f64::to_degrees) } else { e }).transpose())
            }
            "angvec2r" | "angvec2tr" => {
                a.count(&[2])?;
                let t = ang(a.num(0)?);
                let v = a.vec3(1)?;
                if v.iter().all(|x| *x == 0.0) {
                    return a.fail(1, format!("{name}: the axis has zero length"));
                }
                let r = c::angvec2r(t, &v);
                if name == "angvec2r" {
                    fixed(&r)
                } else {
                    fixed(&c::r2t(&r))
                }
            }
            "tr2angvec" => {
                a.count(&[1])?;
                let (t, v) = c::tr2angvec(&a.rot3(0)?);
                // The angle in the unit asked for ('deg' as the Toolbox's option).
                let (t, unit) = if deg { (t.to_degrees(), "deg") } else { (t, "rad") };
                if nargout == 0 {
                    self.out.push_str(&format!(
                        "Rotation: {t:.6} {unit} x [{:.6} {:.6} {:.6}]\n",
                        v[0], v[1], v[2]
                    ));
                    return Ok(Value::Nothing);
                }
                Value::List(vec![scalar(t), fixed(&v.transpose())])
            }
            "oa2r" | "oa2tr" => {
                a.count(&[2])?;
                let r = oa(a)?;
                if name == "oa2r" {
                    fixed(&r)
                } else {
                    fixed(&c::r2t(&r))
                }
            }
            "trexp" => {
                a.count(&[1, 2])?;
                let m = a.mat(0)?;
                let k = if a.len() == 2 { a.num(1)? } else { 1.0 };
                match (m.len(), m.shape()) {
                    (3, (3, 1) | (1, 3)) => fixed(&c::trexp(&(a.vec3(0)? * k))),
                    (6, (6, 1) | (1, 6)) => {
                        fixed(&c::trexp_twist(&(Vector6::from_vec(a.vecn(0, 6)?) * k)))
                    }
                    (_, (3, 3)) => fixed(&c::trexp(&(c::vex(&m3(&m)) * k))),
                    (_, (4, 4)) => fixed(&c::trexp_twist(&(c::vexa(&m4(&m)) * k))),
                    _ => {
                        return a.fail(
                            0,
                            "trexp takes a 3- or 6-vector, or a 3x3 or 4x4 (augmented) skew-symmetric matrix",
                        )
                    }
                }
            }
            "trlog" => {
                a.count(&[1])?;
                let m = a.square(0, &[3, 4])?;
                if m.nrows() == 3 {
                    let r = a.rot3(0)?;
                    if nargout >= 2 {
                        let (th, axis) = c::trlog_angle_axis(&r);
                        return Ok(Value::List(vec![scalar(th), fixed(&axis)]));
                    }
                    fixed(&c::trlog(&r))
                } else {
                    let t = a.transform3(0)?;
                    let l = c::trlog_se3(&t);
                    if nargout >= 2 {
                        let s = c::vexa(&l);
                        let th = Vector3::new(s[3], s[4], s[5]).norm();
                        let th = if th > 0.0 {
                            th
                        } else {
                            Vector3::new(s[0], s[1], s[2]).norm()
                        };
                        let unit = if th > 0.0 { s / th } else { s };
                        return Ok(Value::List(vec![scalar(th), fixed(&unit)]));
                    }
                    fixed(&l)
                }
            }
            "trnorm" => {
                a.count(&[1])?;
                let m = a.square(0, &[3, 4])?;
                if m.iter().any(|x| !x.is_finite()) {
                    return a.fail(0, "trnorm: the matrix has a NaN or infinite entry");
                }
                let r = m3(&m);
                if r.determinant().abs() < 1e-12 {
                    return a.fail(0, "trnorm: the matrix is singular: there is no rotation to recover");
                }
                let n = pose_runtime::kernels::so3_trnorm(&to_rows9(&r));
                let n = nalgebra::Matrix3::from_row_slice(&n);
                if m.nrows() == 3 {
                    fixed(&n)
                } else {
                    let mut t = m.clone();
                    t.view_mut((0, 0), (3, 3)).copy_from(&dm(&n));
                    Value::Num(t.into())
                }
            }
            "r2t" => {
                a.count(&[1])?;
                Value::Num(homogeneous(&a.square(0, &[2, 3])?).into())
            }
            "t2r" => {
                a.count(&[1])?;
                let m = a.square(0, &[3, 4])?;
                let n = m.nrows() - 1;
                Value::Num(m.view((0, 0), (n, n)).into_owned().into())
            }
            "transl" => {
                if let (1, Some(Value::Array(arr))) = (a.len(), a.vals_first()) {
                    // The translations of an SE3 array, one row each (the Toolbox's
                    // transl of 4×4×N).
                    let mut none = Args::new(name, s, Vec::new());
                    return super::objects::array_method(&arr.clone(), "t", &mut none, s);
                }
                if a.len() == 1 && a.mat(0)?.shape() == (4, 4) {
                    let t = a.square(0, &[4])?;
                    a.check_bottom(0, &t)?;
                    fixed(&c::transl_of(&m4(&t)))
                } else {
                    let v = a.nums(3)?;
                    fixed(&c::transl(v[0], v[1], v[2]))
                }
            }
            "trinv" => {
                a.count(&[1])?;
                let m = a.square(0, &[3, 4])?;
                a.check_bottom(0, &m)?;
                if m.nrows() == 4 {
                    fixed(&c::trinv(&a.transform3(0)?))
                } else {
                    let r = m.view((0, 0), (2, 2)).transpose();
                    a.check_rotation(0, r.as_slice(), 2)?;
                    let p = super::value::Pose::from_checked(PoseKind::SE2, &m);
                    Value::Num(p.inverse().m().into())
                }
            }
            "e2h" => {
                a.count(&[1])?;
                let m = columns(a.mat(0)?);
                let (n, k) = m.shape();
                // Each column and a 1 after it, written once.
                let mut h = Vec::with_capacity((n + 1) * k);
                for j in 0..k {
                    h.extend_from_slice(&m.as_slice()[j * n..(j + 1) * n]);
                    h.push(1.0);
                }
                Value::Num(DMatrix::from_vec(n + 1, k, h).into())
            }
            "h2e" => {
                a.count(&[1])?;
                let m = columns(a.mat(0)?);
                if m.nrows() < 2 {
                    return a.fail(0, "h2e needs homogeneous vectors of at least 2 elements");
                }
                let n = m.nrows() - 1;
                let mut e = Vec::with_capacity(n * m.ncols());
                for (j, c) in m.as_slice().chunks_exact(n + 1).enumerate() {
                    let w = c[n];
                    if w == 0.0 {
                        return a.fail(0, format!("h2e: column {} is a point at infinity (last element 0)", j + 1));
                    }
                    e.extend(c[..n].iter().map(|x| x / w));
                }
                Value::Num(DMatrix::from_vec(n, m.ncols(), e).into())
            }
            "homtrans" => {
                a.count(&[2])?;
                let t = a.square(0, &[3, 4])?;
                a.check_bottom(0, &t)?;
                let p = a.mat(1)?;
                let n = t.nrows() - 1;
                let p = if p.nrows() == 1 && p.ncols() == n {
                    std::borrow::Cow::Owned(p.transpose())
                } else {
                    p
                };
                if p.nrows() != n {
                    return a.fail(1, format!("homtrans: the points must be {n}-vector columns"));
                }
                if n == 3 {
                    // R·p + t for each column by the batch path (the kernel is R·p + t for any
                    // 3×3 R, so a homogeneous matrix need not be rigid).
                    let a: [f64; 12] = std::array::from_fn(|k| {
                        if k < 9 {
                            t[(k / 3, k % 3)]
                        } else {
                            t[(k - 9, 3)]
                        }
                    });
                    let mut out = DMatrix::zeros(3, p.ncols());
                    super::value::in_cache(p.as_slice(), out.as_mut_slice(), |p, o| {
                        pose_runtime::batch::se3_act(&a, p, o)
                    })
                    .expect("sized as the input");
                    Value::Num(out.into())
                } else {
                    let mut out = t.view((0, 0), (n, n)) * &*p;
                    for mut col in out.column_iter_mut() {
                        col += t.view((0, n), (n, 1));
                    }
                    Value::Num(out.into())
                }
            }
            "r2q" => {
                a.count(&[1])?;
                let q = c::r2q(&a.rot3(0)?);
                fixed(&q.transpose())
            }
            "q2r" => {
                a.count(&[1])?;
                let q = Vector4::from_vec(a.vecn(0, 4)?);
                if q.norm() == 0.0 {
                    return a.fail(0, "q2r: the quaternion is zero");
                }
                fixed(&c::q2r(&q))
            }
            "qqmul" => {
                a.count(&[2])?;
                let p = Vector4::from_vec(a.vecn(0, 4)?);
                fixed(&c::qqmul(&p, &Vector4::from_vec(a.vecn(1, 4)?)).transpose())
            }
            "qinv" => {
                a.count(&[1])?;
                fixed(&c::qinv(&Vector4::from_vec(a.vecn(0, 4)?)).transpose())
            }
            "qvmul" => {
                a.count(&[2])?;
                let q = Vector4::from_vec(a.vecn(0, 4)?);
                fixed(&c::qvmul(&q, &a.vec3(1)?).transpose())
            }
            // Objects.
            "SO3" | "SE3" | "UnitQuaternion" if !a.is_empty() && matches!(a.val(0), Value::Array(_)) => {
                a.count(&[1])?;
                let Value::Array(arr) = a.val(0) else {
                    return a.fail(0, format!("{name} of an array takes the array alone"));
                };
                let arr = arr.clone();
                let mut none = Args::new(name, s, Vec::new());
                return super::objects::array_method(&arr, name, &mut none, s);
            }
            "SO3" => match a.len() {
                0 => pose(PoseKind::SO3, DMatrix::identity(3, 3)),
                _ => {
                    a.count(&[1])?;
                    if let Value::Quat(q) = a.val(0) {
                        pose(PoseKind::SO3, dm(&c::q2r(&Vector4::from(*q))))
                    } else {
                        pose(PoseKind::SO3, dm(&a.rot3(0)?))
                    }
                }
            },
            "SE3" => match a.len() {
                0 => pose(PoseKind::SE3, DMatrix::identity(4, 4)),
                1 => match a.val(0) {
                    Value::Quat(q) => pose(PoseKind::SE3, dm(&c::r2t(&c::q2r(&Vector4::from(*q))))),
                    _ => {
                        let m = a.mat(0)?;
                        match m.shape() {
                            (4, 4) => pose(PoseKind::SE3, dm(&a.transform3(0)?)),
                            (3, 3) => pose(PoseKind::SE3, dm(&c::r2t(&a.rot3(0)?))),
                            (r, 3) if r >= 2 => {
                                // One translation a row: an SE3 array (the Toolbox's SE3(XYZ); a
                                // 3×3 is a rotation, as there).
                                super::limits::check_array(r, 12, "SE3", s)?;
                                let eye = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
                                let t: Vec<[f64; 12]> = (0..r)
                                    .map(|i| {
                                        super::arrays::se3(&eye, [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
                                    })
                                    .collect();
                                Value::Array(super::arrays::PoseArray::SE3(std::rc::Rc::new(t)))
                            }
                            _ => {
                                let v = a.vec3(0)?;
                                pose(PoseKind::SE3, dm(&c::transl(v[0], v[1], v[2])))
                            }
                        }
                    }
                },
                2 => {
                    let r = a.rot3(0)?;
                    let t = a.vec3(1)?;
                    let mut m = c::r2t(&r);
                    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&t);
                    pose(PoseKind::SE3, dm(&m))
                }
                _ => {
                    let v = a.nums(3)?;
                    pose(PoseKind::SE3, dm(&c::transl(v[0], v[1], v[2])))
                }
            },
            "UnitQuaternion" => match a.len() {
                0 => Value::Quat([1.0, 0.0, 0.0, 0.0]),
                _ => {
                    a.count(&[1])?;
                    let m = a.mat(0)?;
                    match m.shape() {
                        (3, 3) | (4, 4) => quat_of(&a.rot3(0)?),
                        _ => {
                            let v = a.vecn(0, 4)?;
                            if v.iter().any(|x| !x.is_finite()) {
                                return a.fail(0, "UnitQuaternion: an element is NaN or infinite");
                            }
                            if v.iter().all(|x| *x == 0.0) {
                                return a.fail(
                                    0,
                                    "UnitQuaternion: [0 0 0 0] has zero norm: a rotation needs a non-zero quaternion",
                                );
                            }
                            // As given, normalised (a norm that neither overflows nor
                            // underflows): the Toolbox keeps the sign (only
                            // UnitQuaternion(R) chooses s >= 0).
                            Value::Quat(super::objects::qunit(&[v[0], v[1], v[2], v[3]]))
                        }
                    }
                }
            },
            "Quaternion" => {
                return a.fail(
                    0,
                    "Quaternion (non-unit) values are not in the pose language yet: use UnitQuaternion, or qqmul on 4-vectors",
                )
            }
            "Twist" => self.twist(a)?,
            "Plucker" => {
                a.count(&[2])?;
                plucker(a)?
            }
            // MATLAB builtins.
            "readmatrix" => {
                a.arity(&[1])?;
                let Value::Str(path) = a.val(0).clone() else {
                    return a.fail(0, "readmatrix takes a file name, e.g. readmatrix('points.csv')");
                };
                Value::Num((super::files::read(&path, a.span_of(0))?).into())
            }
            "writematrix" => {
                let (Some(Value::Str(path)), 2) = (a.items_get(1), a.len()) else {
                    return err(s, "writematrix takes a matrix and a file name, e.g. writematrix(P, 'points.csv')");
                };
                let m = a.mat(0)?;
                super::files::write(&m, &path, a.span_of(1))?;
                Value::Nothing
            }
            "tic" => {
                a.arity(&[0])?;
                self.tic = Some(std::time::Instant::now());
                Value::Nothing
            }
            "toc" => {
                a.arity(&[0])?;
                let Some(t) = self.tic else {
                    return err(s, "toc: call tic first to start the stopwatch");
                };
                let secs = t.elapsed().as_secs_f64();
                if nargout == 0 {
                    self.out.push_str(&format!("Elapsed time is {secs:.6} seconds.\n"));
                    Value::Nothing
                } else {
                    scalar(secs)
                }
            }
            "rng" => {
                let seed = match a.len() {
                    1 if matches!(a.val(0), Value::Str(x) if x.eq_ignore_ascii_case("default")) => 0.0,
                    1 => a.num(0)?,
                    _ => return err(s, "rng takes a seed (a whole number from 0 to 4294967295) or 'default'"),
                };
                if seed.fract() != 0.0 || !(0.0..=u32::MAX as f64).contains(&seed) {
                    return a.fail(0, "rng: the seed must be a whole number from 0 to 4294967295");
                }
                self.random = super::random::Twister::new(seed as u32);
                Value::Nothing
            }
            "eye" | "zeros" | "ones" | "rand" | "randn" | "Inf" | "inf" | "NaN" | "nan" | "true" | "false" => {
                let d = match a.len() {
                    0 => vec![1.0, 1.0],
                    1 => {
                        let m = a.mat(0)?;
                        if m.len() == 2 {
                            vec![m[0], m[1]]
                        } else {
                            let n = a.num(0)?;
                            vec![n, n]
                        }
                    }
                    _ => {
                        a.count(&[2])?;
                        vec![a.num(0)?, a.num(1)?]
                    }
                };
                if d.iter().any(|x| x.fract() != 0.0 || *x < 0.0 || !x.is_finite()) {
                    return err(s, format!("{name}: sizes must be whole numbers, not negative"));
                }
                if d.iter().any(|x| *x > super::limits::MAX_ELEMENTS as f64) {
                    return err(s, format!("{name}: a size is more than {}, the session's limit", super::limits::MAX_ELEMENTS));
                }
                let (r, k) = (d[0] as usize, d[1] as usize);
                super::limits::check(r, k, s)?;
                Value::Num(match name {
                    "eye" => DMatrix::identity(r, k).into(),
                    "zeros" => DMatrix::zeros(r, k).into(),
                    // Column-major, as MATLAB fills them.
                    "rand" => DMatrix::from_vec(r, k, self.random.uniforms(r * k)).into(),
                    "randn" => DMatrix::from_vec(r, k, self.random.normals(r * k)).into(),
                    "Inf" | "inf" => DMatrix::from_element(r, k, f64::INFINITY).into(),
                    "NaN" | "nan" => DMatrix::from_element(r, k, f64::NAN).into(),
                    "true" => super::value::Mat::mask(DMatrix::from_element(r, k, 1.0)),
                    "false" => super::value::Mat::mask(DMatrix::zeros(r, k)),
                    _ => DMatrix::from_element(r, k, 1.0).into(),
                })
            }
            "det" => {
                if let Some(m) = (!a.is_empty()).then(|| a.mat(0).ok()).flatten() {
                    super::limits::check_work(1.0 * (m.nrows() as f64).powi(3), "det", s)?;
                }
                a.count(&[1])?;
                let m = a.mat(0)?;
                if m.nrows() != m.ncols() {
                    return a.fail(0, format!("det needs a square matrix, got {}x{}", m.nrows(), m.ncols()));
                }
                scalar(m.determinant())
            }
            "inv" => {
                if let Some(m) = (!a.is_empty()).then(|| a.mat(0).ok()).flatten() {
                    super::limits::check_work(1.0 * (m.nrows() as f64).powi(3), "inv", s)?;
                }
                a.count(&[1])?;
                match a.val(0).clone() {
                    Value::Quat(q) => Value::Quat(super::objects::quat(&c::qinv(&Vector4::from(q)))),
                    Value::Pose(p) => Value::Pose(p.inverse()),
                    _ => {
                        let m = a.mat(0)?;
                        if m.nrows() != m.ncols() {
                            return a.fail(0, format!("inv needs a square matrix, got {}x{}", m.nrows(), m.ncols()));
                        }
                        match m.into_owned().try_inverse() {
                            Some(i) => Value::Num(i.into()),
                            None => return a.fail(0, "inv: the matrix is singular"),
                        }
                    }
                }
            }
            "expm" => {
                if let Some(m) = (!a.is_empty()).then(|| a.mat(0).ok()).flatten() {
                    super::limits::check_work(20.0 * (m.nrows() as f64).powi(3), "expm", s)?;
                }
                a.count(&[1])?;
                let m = a.mat(0)?;
                if m.nrows() != m.ncols() {
                    return a.fail(0, format!("expm needs a square matrix, got {}x{}", m.nrows(), m.ncols()));
                }
                if m.iter().any(|x| !x.is_finite()) {
                    return a.fail(0, "expm: the matrix has a NaN or infinite entry");
                }
                Value::Num(m.exp().into())
            }
            "logm" => {
                if let Some(m) = (!a.is_empty()).then(|| a.mat(0).ok()).flatten() {
                    super::limits::check_work(20.0 * (m.nrows() as f64).powi(3), "logm", s)?;
                }
                a.count(&[1])?;
                let m = a.square(0, &[2, 3, 4])?;
                logm(a, &m)?
            }
            "transpose" => {
                a.count(&[1])?;
                Value::Num((a.mat(0)?.transpose()).into())
            }
            "conj" => {
                a.arity(&[1])?;
                match a.val(0) {
                    Value::Quat(q) => Value::Quat([q[0], -q[1], -q[2], -q[3]]),
                    _ => Value::Num(a.mat(0)?.into_owned().into()),
                }
            }
            "imag" => {
                a.count(&[1])?;
                Value::Num((a.mat(0)?.map(|_| 0.0)).into())
            }
            "seq2r" => {
                let Some(seq) = a.take_str() else {
                    return err(s, "seq2r needs a sequence such as 'ZYX' or 'ZXZ' after the angles");
                };
                let Some(q) = pose_runtime::types::Sequence::ALL
                    .iter()
                    .find(|q| format!("{q:?}").eq_ignore_ascii_case(&seq))
                else {
                    return err(s, format!("seq2r: '{seq}' is not one of the twelve sequences (XYX … ZYX)"));
                };
                let v = a.nums(3)?;
                let m = q.matrix(&[ang(v[0]), ang(v[1]), ang(v[2])]);
                rows(3, 3, &m)
            }
            "sqrt" | "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "exp" | "log" | "abs"
            | "round" | "floor" | "ceil" | "fix" | "sign" | "deg2rad" | "rad2deg" | "real" => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                // Each function's own loop (not one through a function pointer), so the
                // simple ones inline and vectorize, and the argument borrowed: sqrt(P) over
                // 3×10⁶ entries 4.8–6.4 ms against 9.8–11.9.
                macro_rules! each {
                    ($($n:literal => $f:expr,)*) => {
                        match name {
                            $($n => m.map($f),)*
                            _ => m.into_owned(),
                        }
                    };
                }
                Value::Num(
                    each! {
                        "sqrt" => f64::sqrt,
                        "sin" => f64::sin,
                        "cos" => f64::cos,
                        "tan" => f64::tan,
                        "asin" => f64::asin,
                        "acos" => f64::acos,
                        "atan" => f64::atan,
                        "exp" => f64::exp,
                        "log" => f64::ln,
                        "abs" => f64::abs,
                        "round" => f64::round,
                        "floor" => f64::floor,
                        "ceil" => f64::ceil,
                        "fix" => f64::trunc,
                        "sign" => |x: f64| if x == 0.0 { 0.0 } else { x.signum() },
                        "deg2rad" => f64::to_radians,
                        "rad2deg" => f64::to_degrees,
                    }
                    .into(),
                )
            }
            "angle" => {
                a.count(&[1])?;
                Value::Num((a.mat(0)?.map(|x| if x < 0.0 { std::f64::consts::PI } else { 0.0 })).into())
            }
            "piecewise" => {
                a.count(&[3])?;
                let c = a.num(0)?;
                if c.is_nan() {
                    return a.fail(0, "piecewise: the condition is NaN, which is neither true nor false");
                }
                a.val(if c != 0.0 { 1 } else { 2 }).clone()
            }
            "atan2" | "mod" | "rem" | "power" | "hypot" => {
                a.count(&[2])?;
                let (x, y) = (a.mat(0)?, a.mat(1)?);
                let f: fn(f64, f64) -> f64 = match name {
                    "atan2" => f64::atan2,
                    "mod" => |p, q| if q == 0.0 { p } else { p - (p / q).floor() * q },
                    "rem" => |p, q| if q == 0.0 { p } else { p % q },
                    "hypot" => f64::hypot,
                    _ => f64::powf,
                };
                match (x.len(), y.len()) {
                    (1, _) => Value::Num(y.map(|q| f(x[0], q)).into()),
                    (_, 1) => Value::Num(x.map(|p| f(p, y[0])).into()),
                    _ if x.shape() == y.shape() => Value::Num(x.zip_map(&y, f).into()),
                    _ => return err(s, format!("{name}: the shapes {}x{} and {}x{} do not match", x.nrows(), x.ncols(), y.nrows(), y.ncols())),
                }
            }
            "norm" => {
                a.count(&[1])?;
                match a.val(0) {
                    Value::Quat(q) => scalar(q.iter().map(|x| x * x).sum::<f64>().sqrt()),
                    _ => {
                        let m = a.mat(0)?;
                        if m.is_empty() {
                            // MATLAB: the norm of [] is 0.
                            scalar(0.0)
                        } else if m.nrows() == 1 || m.ncols() == 1 {
                            scalar(m.norm())
                        } else {
                            let (r, c) = (m.nrows() as f64, m.ncols() as f64);
                            super::limits::check_work(10.0 * r * c * r.min(c), "norm", s)?;
                            // The 2-norm of a matrix: its largest singular value.
                            scalar(m.singular_values().max())
                        }
                    }
                }
            }
            "cross" | "dot" => {
                a.count(&[2])?;
                let (x, y) = (a.mat(0)?, a.mat(1)?);
                if x.len() != y.len() || (name == "cross" && x.len() != 3) {
                    return err(
                        s,
                        format!(
                            "{name} needs two vectors of the same length{}, got {} and {} elements",
                            if name == "cross" { " (3)" } else { "" },
                            x.len(),
                            y.len()
                        ),
                    );
                }
                if name == "dot" {
                    scalar(x.iter().zip(y.iter()).map(|(p, q)| p * q).sum())
                } else {
                    let r = a.vec3(0)?.cross(&a.vec3(1)?);
                    if x.nrows() == 1 {
                        fixed(&r.transpose())
                    } else {
                        fixed(&r)
                    }
                }
            }
            "trace" => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                if !m.is_square() {
                    return a.fail(0, format!("trace needs a square matrix, got {}x{}", m.nrows(), m.ncols()));
                }
                scalar(m.trace())
            }
            "size" => {
                a.arity(&[1, 2])?;
                let (r, k) = match a.val(0) {
                    Value::Num(m) => m.shape(),
                    // MATLAB's '' is 0x0; any other string a row of characters.
                    Value::Str(t) if t.is_empty() => (0, 0),
                    Value::Str(t) => (1, t.chars().count()),
                    Value::Array(v) => (1, v.len()),
                    _ => (1, 1),
                };
                if a.len() == 2 {
                    match a.num(1)? as usize {
                        1 => scalar(r as f64),
                        2 => scalar(k as f64),
                        _ => scalar(1.0),
                    }
                } else if nargout >= 2 {
                    Value::List(vec![scalar(r as f64), scalar(k as f64)])
                } else {
                    rows(1, 2, &[r as f64, k as f64])
                }
            }
            "numel" | "length" | "numrows" | "numcols" => {
                a.arity(&[1])?;
                let (r, k) = match a.val(0) {
                    Value::Num(m) => m.shape(),
                    Value::Str(t) => (1, t.chars().count()),
                    Value::Array(v) => (1, v.len()),
                    _ => (1, 1),
                };
                scalar(match name {
                    "numel" => r * k,
                    "length" if r * k == 0 => 0,
                    "length" => r.max(k),
                    "numrows" => r,
                    _ => k,
                } as f64)
            }
            "diag" => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                if m.nrows() == 1 || m.ncols() == 1 {
                    super::limits::check(m.len(), m.len(), s)?;
                    Value::Num(DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(m.len(), m.iter().copied())).into())
                } else {
                    let n = m.nrows().min(m.ncols());
                    Value::Num(DMatrix::from_fn(n, 1, |i, _| m[(i, i)]).into())
                }
            }
            "linspace" => {
                a.count(&[2, 3])?;
                let (x, y) = (a.num(0)?, a.num(1)?);
                let n = if a.len() == 3 { a.num(2)? } else { 100.0 };
                if n.fract() != 0.0 || !(1.0..=1e7).contains(&n) {
                    return a.fail(2, "linspace: the count must be a whole number from 1 to 10000000");
                }
                let n = n as usize;
                let v: Vec<f64> = (0..n)
                    .map(|k| if n == 1 { y } else { x + (y - x) * k as f64 / (n - 1) as f64 })
                    .collect();
                rows(1, n, &v)
            }
            "isrot" | "ishomog" | "isrot2" | "ishomog2" => {
                // As the Toolbox: the shape alone, and with 'check' the rotation part
                // (‖RᵀR − I‖₂ and |det R − 1| within 10 eps) and a homogeneous bottom row.
                let check = a.flag("check");
                a.count(&[1])?;
                let m = a.mat(0)?;
                let n = match name {
                    "isrot" => 3,
                    "ishomog" => 4,
                    "isrot2" => 2,
                    _ => 3,
                };
                let homog = name.starts_with("ishomog");
                let ok = m.shape() == (n, n)
                    && (!check || {
                        let k = if homog { n - 1 } else { n };
                        let r = m.view((0, 0), (k, k)).into_owned();
                        let e = r.transpose() * &r - DMatrix::identity(k, k);
                        let tol = 10.0 * f64::EPSILON;
                        let bottom = (0..n).all(|j| m[(n - 1, j)] == if j == n - 1 { 1.0 } else { 0.0 });
                        e.iter().all(|x| x.is_finite())
                            && e.clone().symmetric_eigenvalues().amax() <= tol
                            && (r.determinant() - 1.0).abs() <= tol
                            && (!homog || bottom)
                    });
                super::value::yes(ok)
            }
            "disp" => {
                a.arity(&[1])?;
                let text = match a.val(0) {
                    Value::Str(t) => t.clone(),
                    v => v.display(),
                };
                self.out.push_str(&text);
                self.out.push('\n');
                Value::Nothing
            }
            "num2str" => {
                a.arity(&[1])?;
                match a.val(0) {
                    Value::Num(m) if m.len() == 1 => Value::Str(printf::g(m[0], 4)),
                    v => Value::Str(v.display().trim().to_string()),
                }
            }
            "fprintf" | "sprintf" => {
                let items: Vec<(Value, Span)> = std::mem::replace(a, Args::new(name, s, vec![])).into();
                let Some((Value::Str(fmt), _)) = items.first() else {
                    return err(s, format!("{name} needs a format string first, e.g. {name}('%f\\n', x)"));
                };
                let text = printf::format(fmt, &items[1..]).map_err(|m| super::Error {
                    line: s.line,
                    col: s.col,
                    message: format!("{name}: {m}"),
                })?;
                if name == "sprintf" {
                    Value::Str(text)
                } else {
                    self.out.push_str(&text);
                    Value::Nothing
                }
            }
            "eig" => {
                if let Some(m) = (!a.is_empty()).then(|| a.mat(0).ok()).flatten() {
                    super::limits::check_work(30.0 * (m.nrows() as f64).powi(3), "eig", s)?;
                }
                a.count(&[1])?;
                super::complex::eig(a, nargout)?
            }
            "tripleangle" => {
                let a = std::mem::replace(a, Args::new(name, s, Vec::new()));
                return self.tripleangle(a, deg);
            }
            // Plots.
            "plotvol" => {
                a.count(&[1])?;
                let m = a.mat(0)?;
                if m.len() != 4 && m.len() != 6 && m.len() != 1 {
                    return a.fail(0, "plotvol takes [xmin xmax ymin ymax], [xmin xmax ymin ymax zmin zmax] or a half-width");
                }
                let v: Vec<f64> = m.iter().copied().collect();
                let b = if v.len() == 1 {
                    vec![-v[0], v[0], -v[0], v[0], -v[0], v[0]]
                } else {
                    v
                };
                if b.chunks(2).any(|p| p[0] >= p[1] || p[0].is_nan() || p[1].is_nan()) {
                    return a.fail(0, "plotvol: each minimum must be below its maximum");
                }
                self.plotvol(b)?
            }
            "trplot" | "trplot2" => {
                if a.is_empty() {
                    return err(s, format!("{name} needs a pose to draw: {name}(T)"));
                }
                let (m, two_d) = self.frame_of(a, name == "trplot2")?;
                self.plot_frame(m, two_d, std::mem::replace(a, Args::new(name, s, vec![])))?
            }
            "tranimate" | "tranimate2" => {
                self.tranimate(std::mem::replace(a, Args::new(name, s, vec![])), name == "tranimate2")?
            }
            "plot" | "plot3" | "line" => {
                self.plot_lines(std::mem::replace(a, Args::new(name, s, vec![])), name)?
            }
            "axis" => match a.len() {
                1 => match a.val(0).clone() {
                    Value::Str(w) => {
                        self.figure_command("axis", &[w]).map_err(|m| super::Error {
                            line: s.line,
                            col: s.col,
                            message: m,
                        })?;
                        Value::Nothing
                    }
                    _ => self.axis_limits(a)?,
                },
                _ => return err(s, "axis takes [xmin xmax ymin ymax (zmin zmax)] or a setting such as 'equal'"),
            },
            "view" => self.view(a)?,
            "xlabel" | "ylabel" | "zlabel" | "title" => self.label(a, name)?,
            "plot_point" => {
                self.plot_point(std::mem::replace(a, Args::new(name, s, vec![])))?
            }
            _ => return err(s, format!("{UNKNOWN} '{name}'")),
        })
    }

    fn twist(&mut self, a: &mut Args) -> R<Value> {
        let revolute = a.flag("R");
        let prismatic = a.flag("T");
        if revolute || prismatic {
            let v: Vec<Vec<f64>> = (0..a.len())
                .map(|i| a.mat(i).map(|m| m.iter().copied().collect()))
                .collect::<R<_>>()?;
            let nonzero = |i: usize, x: &[f64]| -> R<()> {
                if x.iter().all(|e| *e == 0.0) {
                    return a.fail(i, "Twist: the direction has zero length");
                }
                Ok(())
            };
            return Ok(match (revolute, v.as_slice()) {
                (true, [p]) if p.len() == 2 => Value::Twist2(Twist2::revolute(&v2(p))),
                (false, [d]) if d.len() == 2 => {
                    nonzero(0, d)?;
                    Value::Twist2(Twist2::prismatic(&v2(d)))
                }
                (false, [d]) if d.len() == 3 => {
                    nonzero(0, d)?;
                    Value::Twist3(Twist3::prismatic(&Vector3::from_vec(d.clone())))
                }
                (true, [w, q]) | (true, [w, q, _]) if w.len() == 3 && q.len() == 3 => {
                    nonzero(0, w)?;
                    let pitch = match v.get(2) {
                        Some(p) if p.len() == 1 => p[0],
                        Some(_) => return a.fail(2, "Twist('R', a, q, pitch): the pitch is a scalar"),
                        None => 0.0,
                    };
                    Value::Twist3(Twist3::revolute(
                        &Vector3::from_vec(w.clone()),
                        &Vector3::from_vec(q.clone()),
                        pitch,
                    ))
                }
                _ => {
                    return err(
                        a.span,
                        "use Twist('R', C) or Twist('T', d) in 2D, Twist('R', a, q[, pitch]) or Twist('T', d) in 3D, or Twist(T)",
                    )
                }
            });
        }
        a.count(&[1])?;
        let m = a.mat(0)?;
        Ok(match m.shape() {
            (3, 3) => {
                let r = m.view((0, 0), (2, 2)).into_owned();
                a.check_rotation(0, r.transpose().as_slice(), 2)?;
                a.check_bottom(0, &m)?;
                Value::Twist2(Twist2::from_matrix(&m3(&m)))
            }
            (4, 4) => Value::Twist3(Twist3::from_matrix(&a.transform3(0)?)),
            (1, 3) | (3, 1) => {
                let v = a.vecn(0, 3)?;
                Value::Twist2(Twist2 {
                    s: [v[0], v[1], v[2]],
                })
            }
            (1, 6) | (6, 1) => {
                let v = a.vecn(0, 6)?;
                Value::Twist3(Twist3 {
                    s: [v[0], v[1], v[2], v[3], v[4], v[5]],
                })
            }
            (r, k) => {
                return a.fail(
                    0,
                    format!(
                        "Twist(x) needs a 3x3 or 4x4 transform, or a 3- or 6-vector, got {r}x{k}"
                    ),
                )
            }
        })
    }
}

fn to_rows9(r: &nalgebra::Matrix3<f64>) -> [f64; 9] {
    std::array::from_fn(|k| r[(k / 3, k % 3)])
}

/// `logm` of a rotation or rigid transform: the closed forms (principal logarithm).
fn logm(a: &Args, m: &DMatrix<f64>) -> R<Value> {
    let n = m.nrows();
    let rot = |k: usize| m.view((0, 0), (k, k)).transpose();
    let is_rot = |k: usize| pose_runtime::group::check_rotation(rot(k).as_slice(), k).is_ok();
    let bottom_ok = (0..n).all(|j| {
        (m[(n - 1, j)] - if j == n - 1 { 1.0 } else { 0.0 }).abs()
            <= pose_runtime::group::ORTHONORMAL_TOLERANCE
    });
    Ok(match n {
        2 if is_rot(2) => fixed(&c::trlog2(&Matrix2::from_fn(|i, j| m[(i, j)]))),
        3 if is_rot(3) => fixed(&c::trlog(&m3(m))),
        3 if bottom_ok && is_rot(2) => fixed(&c::trlog2_se2(&m3(m))),
        4 if bottom_ok && is_rot(3) => fixed(&c::trlog_se3(&m4(m))),
        _ => {
            return a.fail(
                0,
                "logm: only rotation matrices and rigid-body transforms are supported (their principal logarithm)",
            )
        }
    })
}

/// A row vector as a column (`e2h`, `h2e` take either), anything else as it is.
fn columns(m: std::borrow::Cow<'_, DMatrix<f64>>) -> std::borrow::Cow<'_, DMatrix<f64>> {
    if m.nrows() == 1 {
        std::borrow::Cow::Owned(m.transpose())
    } else {
        m
    }
}
