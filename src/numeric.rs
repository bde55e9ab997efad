//! Numeric evaluation of the chapter's language through pose-runtime (what `pose eval` runs).
//!
//! Values are matrices of f64 (a scalar is 1×1), strings, unit quaternions and twists;
//! functions are the Toolbox's classic ones (`pose_runtime::classic`).

use nalgebra::{DMatrix, Matrix2, Matrix3, Matrix4, Vector3, Vector4, Vector6};
use pose_runtime::classic as c;
use pose_sym::lang::ast::*;
use pose_sym::lang::parse;
use serde_json::{json, Value as Json};
use std::collections::BTreeMap;

/// A numeric value.
#[derive(Clone, Debug, PartialEq)]
pub enum NVal {
    /// A matrix (a scalar is 1×1).
    Mat(DMatrix<f64>),
    /// A string option.
    Str(String),
    /// A unit quaternion `[s, x, y, z]`.
    Quat([f64; 4]),
    /// A 2D twist.
    Twist2(c::Twist2),
    /// A 3D twist.
    Twist3(c::Twist3),
    /// Several outputs.
    List(Vec<NVal>),
}

/// An error at a place in the script.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalError {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is wrong.
    pub message: String,
}

type R<T> = Result<T, EvalError>;

fn err<T>(s: Span, m: impl Into<String>) -> R<T> {
    Err(EvalError {
        line: s.line,
        col: s.col,
        message: m.into(),
    })
}

fn scalar(v: f64) -> NVal {
    NVal::Mat(DMatrix::from_element(1, 1, v))
}

fn from_rows(r: usize, c: usize, data: &[f64]) -> NVal {
    NVal::Mat(DMatrix::from_row_slice(r, c, data))
}

fn fixed<const N: usize, const M: usize>(m: &nalgebra::SMatrix<f64, N, M>) -> NVal {
    NVal::Mat(DMatrix::from_iterator(N, M, m.iter().copied()))
}

fn qinv(q: &[f64; 4]) -> [f64; 4] {
    let v = c::qinv(&Vector4::from(*q));
    [v[0], v[1], v[2], v[3]]
}

fn qmul(a: &[f64; 4], b: &[f64; 4]) -> [f64; 4] {
    let v = c::qqmul(&Vector4::from(*a), &Vector4::from(*b));
    [v[0], v[1], v[2], v[3]]
}

/// `*` and `/` with a quaternion: composition, rotating a 3-vector, `q1 / q2 = q1 · q2⁻¹`.
fn quat_binary(op: &str, x: &NVal, y: &NVal, s: Span) -> R<NVal> {
    match (op, x, y) {
        ("*", NVal::Quat(a), NVal::Quat(b)) => Ok(NVal::Quat(qmul(a, b))),
        ("/", NVal::Quat(a), NVal::Quat(b)) => Ok(NVal::Quat(qmul(a, &qinv(b)))),
        ("*", NVal::Quat(q), NVal::Mat(v)) if v.len() == 3 => {
            let r = c::qvmul(&Vector4::from(*q), &Vector3::new(v[0], v[1], v[2]));
            Ok(fixed(&r))
        }
        _ => err(s, format!("'{op}' is not defined for these operands")),
    }
}

impl NVal {
    /// The value as JSON: numbers, lists of rows, `{"s", "v"}` for quaternions, `{"S", …}`
    /// for twists, lists for several outputs.
    pub fn to_json(&self) -> Json {
        match self {
            NVal::Mat(m) if m.nrows() == 1 && m.ncols() == 1 => json!(m[(0, 0)]),
            NVal::Mat(m) => Json::Array(
                (0..m.nrows())
                    .map(|i| Json::Array((0..m.ncols()).map(|j| json!(m[(i, j)])).collect()))
                    .collect(),
            ),
            NVal::Str(s) => json!(s),
            NVal::Quat(q) => json!({"s": q[0], "v": [q[1], q[2], q[3]]}),
            NVal::Twist2(t) => {
                json!({"S": t.s, "theta": t.theta(), "pole": [t.pole()[0], t.pole()[1]]})
            }
            NVal::Twist3(t) => {
                let p = t.pole();
                json!({"S": t.s, "theta": t.theta(), "pitch": t.pitch(), "pole": [p[0], p[1], p[2]]})
            }
            NVal::List(v) => Json::Array(v.iter().map(NVal::to_json).collect()),
        }
    }
}

/// A numeric session: variables survive errors.
#[derive(Default)]
pub struct Session {
    vars: BTreeMap<String, NVal>,
    /// The name the last statement's value was given (`ans` for an expression).
    pub last_name: String,
}

impl Session {
    /// Runs a script; returns the value of its last statement.
    pub fn run(&mut self, src: &str) -> R<NVal> {
        let prog = parse(src).map_err(|e| EvalError {
            line: e.line,
            col: e.col,
            message: e.message,
        })?;
        let mut last = None;
        for st in &prog {
            last = Some(self.stmt(st)?);
        }
        last.ok_or(EvalError {
            line: 1,
            col: 1,
            message: "the script has no value".into(),
        })
    }

    fn stmt(&mut self, st: &Stmt) -> R<NVal> {
        match &st.kind {
            StmtKind::Expr(e) => {
                let v = self.eval(e)?;
                self.vars.insert("ans".into(), v.clone());
                self.last_name = "ans".into();
                Ok(v)
            }
            StmtKind::Assign(targets, e) => {
                let v = self.eval(e)?;
                let parts = match (&v, targets.len()) {
                    (_, 1) => vec![v.clone()],
                    (NVal::List(items), n) if items.len() >= n => items.clone(),
                    _ => {
                        return err(
                            e.span,
                            format!("this value cannot be split into {} outputs", targets.len()),
                        )
                    }
                };
                for (t, x) in targets.iter().zip(parts) {
                    match t {
                        Target::Name(n, _) => {
                            self.vars.insert(n.clone(), x);
                            self.last_name = n.clone();
                        }
                        Target::Discard => {}
                        Target::Index(_, _, s) => {
                            return err(*s, "indexed assignment is not supported by pose eval")
                        }
                    }
                }
                Ok(v)
            }
            StmtKind::Command(..) => Ok(NVal::List(vec![])),
            _ => err(
                st.span,
                "loops and conditionals are not supported by pose eval",
            ),
        }
    }

    fn mat(&mut self, e: &Ex) -> R<DMatrix<f64>> {
        match self.eval(e)? {
            NVal::Mat(m) => Ok(m),
            _ => err(e.span, "expected a matrix"),
        }
    }

    fn eval(&mut self, e: &Ex) -> R<NVal> {
        match &e.kind {
            ExKind::Num(t) => match t.parse::<f64>() {
                Ok(v) => Ok(scalar(v)),
                Err(_) => err(e.span, format!("'{t}' is not a number")),
            },
            ExKind::Str(s) => Ok(NVal::Str(s.clone())),
            ExKind::Ident(n) => match self.vars.get(n) {
                Some(v) => Ok(v.clone()),
                None if n == "pi" => Ok(scalar(std::f64::consts::PI)),
                None if n == "eps" => Ok(scalar(f64::EPSILON)),
                None => err(e.span, format!("unknown name '{n}'")),
            },
            ExKind::Unary("-", x) => Ok(NVal::Mat(-self.mat(x)?)),
            ExKind::Unary(_, x) => self.eval(x),
            ExKind::Transpose(x) => Ok(NVal::Mat(self.mat(x)?.transpose())),
            ExKind::Binary(op, a, b) => {
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                match (x, y) {
                    (NVal::Mat(x), NVal::Mat(y)) => self.binary(op, x, y, e.span),
                    (x, y) => quat_binary(op, &x, &y, e.span),
                }
            }
            ExKind::Matrix(rows) => {
                let mut out: Option<DMatrix<f64>> = None;
                for row in rows {
                    let mut r: Option<DMatrix<f64>> = None;
                    for el in row {
                        let m = self.mat(el)?;
                        r = Some(match r {
                            None => m,
                            Some(p) if p.nrows() == m.nrows() => {
                                let mut q =
                                    p.clone().resize_horizontally(p.ncols() + m.ncols(), 0.0);
                                q.view_mut((0, p.ncols()), (m.nrows(), m.ncols()))
                                    .copy_from(&m);
                                q
                            }
                            Some(_) => {
                                return err(el.span, "horizontal concatenation: row counts differ")
                            }
                        });
                    }
                    if let Some(r) = r {
                        out = Some(match out {
                            None => r,
                            Some(p) if p.ncols() == r.ncols() => {
                                let mut q = p.clone().resize_vertically(p.nrows() + r.nrows(), 0.0);
                                q.view_mut((p.nrows(), 0), (r.nrows(), r.ncols()))
                                    .copy_from(&r);
                                q
                            }
                            Some(_) => {
                                return err(
                                    row[0].span,
                                    "vertical concatenation: column counts differ",
                                )
                            }
                        });
                    }
                }
                Ok(NVal::Mat(out.unwrap_or_else(|| DMatrix::zeros(0, 0))))
            }
            ExKind::Call(f, args) => {
                // A method with arguments: tw.T(theta).
                if let ExKind::Field(obj, method) = &f.kind {
                    let o = self.eval(obj)?;
                    let a: Vec<f64> = args
                        .iter()
                        .map(|x| self.mat(x).map(|m| m.iter().copied().collect::<Vec<f64>>()))
                        .collect::<R<Vec<_>>>()?
                        .concat();
                    return match (&o, method.as_str(), a.as_slice()) {
                        (NVal::Twist2(t), "T", [th]) => Ok(fixed(&t.t(*th))),
                        (NVal::Twist3(t), "T", [th]) => Ok(fixed(&t.t(*th))),
                        _ => err(
                            f.span,
                            format!("no method '{method}' taking these arguments here"),
                        ),
                    };
                }
                let ExKind::Ident(name) = &f.kind else {
                    return err(f.span, "expected a function name");
                };
                if let Some(NVal::Mat(m)) = self.vars.get(name).cloned() {
                    return self.index(&m, args, e.span);
                }
                self.call(name, args, f.span)
            }
            ExKind::Field(obj, name) => {
                let v = self.eval(obj)?;
                match (&v, name.as_str()) {
                    (NVal::Quat(q), "s") => Ok(scalar(q[0])),
                    (NVal::Quat(q), "v") => Ok(from_rows(1, 3, &q[1..])),
                    (NVal::Quat(q), "R") => {
                        Ok(fixed(&c::q2r(&Vector4::new(q[0], q[1], q[2], q[3]))))
                    }
                    (NVal::Twist2(t), "S") => Ok(from_rows(3, 1, &t.s)),
                    (NVal::Twist2(t), "theta") => Ok(scalar(t.theta())),
                    (NVal::Twist2(t), "pole") => Ok(fixed(&t.pole())),
                    (NVal::Twist2(t), "T") => Ok(fixed(&t.t(1.0))),
                    (NVal::Twist3(t), "T") => Ok(fixed(&t.t(1.0))),
                    (NVal::Twist3(t), "S") => Ok(from_rows(6, 1, &t.s)),
                    (NVal::Twist3(t), "theta") => Ok(scalar(t.theta())),
                    (NVal::Twist3(t), "pitch") => Ok(scalar(t.pitch())),
                    (NVal::Twist3(t), "pole") => Ok(fixed(&t.pole())),
                    _ => err(e.span, format!("no property '{name}' here")),
                }
            }
            _ => err(e.span, "not supported by pose eval"),
        }
    }

    fn binary(&self, op: &str, x: DMatrix<f64>, y: DMatrix<f64>, s: Span) -> R<NVal> {
        let ew = |f: fn(f64, f64) -> f64| -> R<NVal> {
            if x.shape() == y.shape() {
                Ok(NVal::Mat(x.zip_map(&y, f)))
            } else if y.len() == 1 {
                Ok(NVal::Mat(x.map(|a| f(a, y[(0, 0)]))))
            } else if x.len() == 1 {
                Ok(NVal::Mat(y.map(|b| f(x[(0, 0)], b))))
            } else {
                err(
                    s,
                    format!(
                        "shapes {}x{} and {}x{} do not match",
                        x.nrows(),
                        x.ncols(),
                        y.nrows(),
                        y.ncols()
                    ),
                )
            }
        };
        match op {
            "+" => ew(|a, b| a + b),
            "-" => ew(|a, b| a - b),
            ".*" => ew(|a, b| a * b),
            "./" => ew(|a, b| a / b),
            ".^" => ew(f64::powf),
            "*" if x.len() == 1 || y.len() == 1 => ew(|a, b| a * b),
            "*" if x.ncols() == y.nrows() => Ok(NVal::Mat(&x * &y)),
            "*" => err(
                s,
                format!(
                    "*: shapes {}x{} and {}x{} do not fit",
                    x.nrows(),
                    x.ncols(),
                    y.nrows(),
                    y.ncols()
                ),
            ),
            "/" if y.len() == 1 => ew(|a, b| a / b),
            "^" if x.len() == 1 && y.len() == 1 => ew(f64::powf),
            _ => err(s, format!("'{op}' is not supported here")),
        }
    }

    fn index(&mut self, m: &DMatrix<f64>, args: &[Ex], s: Span) -> R<NVal> {
        let mut ix = Vec::new();
        for (k, a) in args.iter().enumerate() {
            let dim = if args.len() == 1 {
                m.len()
            } else if k == 0 {
                m.nrows()
            } else {
                m.ncols()
            };
            let v = match a.kind {
                ExKind::Colon => (1..=dim).collect(),
                ExKind::End => vec![dim],
                _ => {
                    let iv = self.mat(a)?;
                    iv.iter().map(|x| *x as usize).collect::<Vec<_>>()
                }
            };
            if v.iter().any(|i| *i == 0 || *i > dim) {
                return err(a.span, format!("index out of range 1..{dim}"));
            }
            ix.push(v);
        }
        match ix.as_slice() {
            [k] => {
                let vals: Vec<f64> = k
                    .iter()
                    .map(|i| m[((i - 1) % m.nrows(), (i - 1) / m.nrows())])
                    .collect();
                Ok(if m.nrows() == 1 {
                    from_rows(1, vals.len(), &vals)
                } else {
                    from_rows(vals.len(), 1, &vals)
                })
            }
            [a, b] => {
                let vals: Vec<f64> = a
                    .iter()
                    .flat_map(|i| b.iter().map(move |j| m[(i - 1, j - 1)]))
                    .collect();
                Ok(from_rows(a.len(), b.len(), &vals))
            }
            _ => err(s, "use one or two indexes"),
        }
    }

    fn call(&mut self, name: &str, args: &[Ex], s: Span) -> R<NVal> {
        let mut vals = Vec::new();
        let mut opts = Vec::new();
        for a in args {
            match self.eval(a)? {
                NVal::Str(o) => opts.push(o.to_lowercase()),
                v => vals.push((v, a.span)),
            }
        }
        let deg = opts.iter().any(|o| o == "deg");
        let ang = |v: f64| if deg { v.to_radians() } else { v };
        let want = |n: usize| -> R<()> {
            if vals.len() == n {
                Ok(())
            } else {
                err(
                    s,
                    format!("{name} takes {n} argument(s), got {}", vals.len()),
                )
            }
        };
        let m_of = |i: usize| -> R<DMatrix<f64>> {
            match &vals[i].0 {
                NVal::Mat(m) => Ok(m.clone()),
                _ => err(
                    vals[i].1,
                    format!("argument {} of {name} must be a matrix", i + 1),
                ),
            }
        };
        let sq = |i: usize, n: usize| -> R<DMatrix<f64>> {
            let m = m_of(i)?;
            if m.shape() != (n, n) {
                return err(
                    vals[i].1,
                    format!(
                        "{name} needs a {n}x{n} matrix, got {}x{}",
                        m.nrows(),
                        m.ncols()
                    ),
                );
            }
            Ok(m)
        };
        let vecn = |i: usize, n: usize| -> R<Vec<f64>> {
            let m = m_of(i)?;
            if m.len() != n {
                return err(
                    vals[i].1,
                    format!("argument {} of {name} must have {n} elements", i + 1),
                );
            }
            Ok(m.iter().copied().collect())
        };
        let nums = |n: usize| -> R<Vec<f64>> {
            if vals.len() == 1 && n > 1 {
                return vecn(0, n);
            }
            want(n)?;
            (0..n).map(|i| vecn(i, 1).map(|v| v[0])).collect()
        };
        let m2 = |m: DMatrix<f64>| Matrix2::from_iterator(m.iter().copied());
        let m3 = |m: DMatrix<f64>| Matrix3::from_iterator(m.iter().copied());
        let m4 = |m: DMatrix<f64>| Matrix4::from_iterator(m.iter().copied());
        let order = match opts
            .iter()
            .find(|o| ["zyx", "xyz", "yxz"].contains(&o.as_str()))
            .map(String::as_str)
        {
            Some("xyz") => c::RpyOrder::Xyz,
            Some("yxz") => c::RpyOrder::Yxz,
            _ => c::RpyOrder::Zyx,
        };
        Ok(match name {
            "rot2" => fixed(&c::rot2(ang(nums(1)?[0]))),
            "trot2" => fixed(&c::trot2(ang(nums(1)?[0]))),
            "rotx" => fixed(&c::rotx(ang(nums(1)?[0]))),
            "roty" => fixed(&c::roty(ang(nums(1)?[0]))),
            "rotz" => fixed(&c::rotz(ang(nums(1)?[0]))),
            "trotx" => fixed(&c::trotx(ang(nums(1)?[0]))),
            "troty" => fixed(&c::troty(ang(nums(1)?[0]))),
            "trotz" => fixed(&c::trotz(ang(nums(1)?[0]))),
            "transl2" => {
                let v = nums(2)?;
                fixed(&c::transl2(v[0], v[1]))
            }
            "transl" => {
                let v = nums(3)?;
                fixed(&c::transl(v[0], v[1], v[2]))
            }
            "skew" => match m_of(0)?.len() {
                1 => fixed(&c::skew2(vecn(0, 1)?[0])),
                _ => fixed(&c::skew(&Vector3::from_vec(vecn(0, 3)?))),
            },
            "vex" => match m_of(0)?.nrows() {
                2 => scalar(c::vex2(&m2(sq(0, 2)?))),
                _ => fixed(&c::vex(&m3(sq(0, 3)?))),
            },
            "skewa" => match m_of(0)?.len() {
                3 => fixed(&c::skewa2(&Vector3::from_vec(vecn(0, 3)?))),
                _ => fixed(&c::skewa(&Vector6::from_vec(vecn(0, 6)?))),
            },
            "vexa" => match m_of(0)?.nrows() {
                3 => fixed(&c::vexa2(&m3(sq(0, 3)?))),
                _ => fixed(&c::vexa(&m4(sq(0, 4)?))),
            },
            "trexp2" => match m_of(0)?.len() {
                1 => fixed(&c::trexp2(vecn(0, 1)?[0])),
                _ => fixed(&c::trexp2_twist(&Vector3::from_vec(vecn(0, 3)?))),
            },
            "trlog2" => match m_of(0)?.nrows() {
                2 => fixed(&c::trlog2(&m2(sq(0, 2)?))),
                _ => fixed(&c::trlog2_se2(&m3(sq(0, 3)?))),
            },
            "trexp" => match m_of(0)?.len() {
                3 => fixed(&c::trexp(&Vector3::from_vec(vecn(0, 3)?))),
                _ => fixed(&c::trexp_twist(&Vector6::from_vec(vecn(0, 6)?))),
            },
            "trlog" => match m_of(0)?.nrows() {
                3 => fixed(&c::trlog(&m3(sq(0, 3)?))),
                _ => fixed(&c::trlog_se3(&m4(sq(0, 4)?))),
            },
            "eul2r" | "eul2tr" => {
                let v = nums(3)?;
                let r = c::eul2r(ang(v[0]), ang(v[1]), ang(v[2]));
                if name == "eul2r" {
                    fixed(&r)
                } else {
                    fixed(&c::r2t(&r))
                }
            }
            "tr2eul" => {
                fixed(&c::tr2eul(&m3(sq(0, 3)?), opts.iter().any(|o| o == "flip")).transpose())
            }
            "rpy2r" | "rpy2tr" => {
                let v = nums(3)?;
                let r = c::rpy2r(ang(v[0]), ang(v[1]), ang(v[2]), order);
                if name == "rpy2r" {
                    fixed(&r)
                } else {
                    fixed(&c::r2t(&r))
                }
            }
            "tr2rpy" => fixed(&c::tr2rpy(&m3(sq(0, 3)?), order).transpose()),
            "angvec2r" | "angvec2tr" => {
                want(2)?;
                let t = ang(vecn(0, 1)?[0]);
                let r = c::angvec2r(t, &Vector3::from_vec(vecn(1, 3)?));
                if name == "angvec2r" {
                    fixed(&r)
                } else {
                    fixed(&c::r2t(&r))
                }
            }
            "tr2angvec" => {
                let (t, v) = c::tr2angvec(&m3(sq(0, 3)?));
                NVal::List(vec![scalar(t), fixed(&v.transpose())])
            }
            "oa2r" => {
                want(2)?;
                fixed(&c::oa2r(
                    &Vector3::from_vec(vecn(0, 3)?),
                    &Vector3::from_vec(vecn(1, 3)?),
                ))
            }
            "r2q" => {
                let q = c::r2q(&m3(sq(0, 3)?));
                fixed(&q.transpose())
            }
            "q2r" => fixed(&c::q2r(&Vector4::from_vec(vecn(0, 4)?))),
            "qqmul" => {
                want(2)?;
                fixed(
                    &c::qqmul(
                        &Vector4::from_vec(vecn(0, 4)?),
                        &Vector4::from_vec(vecn(1, 4)?),
                    )
                    .transpose(),
                )
            }
            "qinv" => fixed(&c::qinv(&Vector4::from_vec(vecn(0, 4)?)).transpose()),
            "qvmul" => {
                want(2)?;
                fixed(
                    &c::qvmul(
                        &Vector4::from_vec(vecn(0, 4)?),
                        &Vector3::from_vec(vecn(1, 3)?),
                    )
                    .transpose(),
                )
            }
            "trinv" => fixed(&c::trinv(&m4(sq(0, 4)?))),
            "homtrans" => {
                want(2)?;
                fixed(&c::homtrans(
                    &m4(sq(0, 4)?),
                    &Vector3::from_vec(vecn(1, 3)?),
                ))
            }
            "h2e" => fixed(&c::h2e(&Vector4::from_vec(vecn(0, 4)?))),
            "e2h" => fixed(&c::e2h(&Vector3::from_vec(vecn(0, 3)?))),
            "UnitQuaternion" => match vals.len() {
                1 if m_of(0)?.shape() == (3, 3) => {
                    let q = c::r2q(&m3(sq(0, 3)?));
                    NVal::Quat([q[0], q[1], q[2], q[3]])
                }
                1 if m_of(0)?.shape() == (4, 4) => {
                    let q = c::r2q(&m3(sq(0, 4)?.view((0, 0), (3, 3)).into_owned()));
                    NVal::Quat([q[0], q[1], q[2], q[3]])
                }
                _ => {
                    let v = vecn(0, 4)?;
                    let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                    if n == 0.0 || !n.is_finite() {
                        return err(
                            vals[0].1,
                            "a unit quaternion needs a finite, non-zero 4-vector",
                        );
                    }
                    let n = if v[0] < 0.0 { -n } else { n };
                    NVal::Quat([v[0] / n, v[1] / n, v[2] / n, v[3] / n])
                }
            },
            "Twist" if opts.iter().any(|o| o == "r" || o == "t") => {
                let revolute = opts.iter().any(|o| o == "r");
                let v: Vec<Vec<f64>> = vals
                    .iter()
                    .map(|(v, _)| match v {
                        NVal::Mat(m) => m.iter().copied().collect(),
                        _ => vec![],
                    })
                    .collect();
                match (revolute, v.as_slice()) {
                    (true, [c]) if c.len() == 2 => {
                        NVal::Twist2(c::Twist2::revolute(&nalgebra::Vector2::new(c[0], c[1])))
                    }
                    (false, [d]) if d.len() == 2 => {
                        NVal::Twist2(c::Twist2::prismatic(&nalgebra::Vector2::new(d[0], d[1])))
                    }
                    (false, [d]) if d.len() == 3 => {
                        NVal::Twist3(c::Twist3::prismatic(&Vector3::from_vec(d.clone())))
                    }
                    (true, [a, q]) if a.len() == 3 && q.len() == 3 => {
                        NVal::Twist3(c::Twist3::revolute(
                            &Vector3::from_vec(a.clone()),
                            &Vector3::from_vec(q.clone()),
                            0.0,
                        ))
                    }
                    (true, [a, q, p]) if a.len() == 3 && q.len() == 3 && p.len() == 1 => {
                        NVal::Twist3(c::Twist3::revolute(
                            &Vector3::from_vec(a.clone()),
                            &Vector3::from_vec(q.clone()),
                            p[0],
                        ))
                    }
                    _ => return err(
                        s,
                        "use Twist('R', C), Twist('T', d), Twist('R', a, q[, pitch]) or Twist(T)",
                    ),
                }
            }
            "Twist" => {
                want(1)?;
                let m = m_of(0)?;
                match m.shape() {
                    (3, 3) => NVal::Twist2(c::Twist2::from_matrix(&m3(m))),
                    (4, 4) => NVal::Twist3(c::Twist3::from_matrix(&m4(m))),
                    (r, k) => {
                        return err(
                            vals[0].1,
                            format!("Twist(T) needs a 3x3 or 4x4 transform, got {r}x{k}"),
                        )
                    }
                }
            }
            "sin" => scalar(nums(1)?[0].sin()),
            "cos" => scalar(nums(1)?[0].cos()),
            "sqrt" => scalar(nums(1)?[0].sqrt()),
            "atan2" => {
                let v = nums(2)?;
                scalar(v[0].atan2(v[1]))
            }
            "det" => scalar(m_of(0)?.determinant()),
            "inv" if matches!(vals.first(), Some((NVal::Quat(_), _))) => {
                let NVal::Quat(q) = &vals[0].0 else {
                    unreachable!("matched above")
                };
                NVal::Quat(qinv(q))
            }
            "inv" => match m_of(0)?.try_inverse() {
                Some(i) => NVal::Mat(i),
                None => return err(vals[0].1, "matrix is singular"),
            },
            "eye" => {
                let n = nums(1)?[0] as usize;
                NVal::Mat(DMatrix::identity(n, n))
            }
            _ => return err(s, format!("unknown function '{name}'")),
        })
    }
}
