//! Numeric evaluation of an expression at a binding of its symbols.

use crate::expr::{Expr, Func, Node, Symbol};
use crate::fxhash::FxHashMap;
use std::collections::BTreeMap;
use std::fmt;

/// Why an expression could not be evaluated.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// A symbol has no value in the binding.
    Unbound(String),
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EvalError::Unbound(s) => write!(f, "symbol '{s}' has no value"),
        }
    }
}

impl std::error::Error for EvalError {}

/// Evaluates `e` in `f64` with the symbols bound by `env`.
///
/// ```
/// use pose_sym::{eval::eval, Expr, Symbol};
/// use std::collections::BTreeMap;
/// let t = Expr::sym("t");
/// let env = BTreeMap::from([(Symbol::new("t"), 0.5)]);
/// assert!((eval(&(t.sin().powi(2) + t.cos().powi(2)), &env).unwrap() - 1.0).abs() < 1e-15);
/// ```
pub fn eval(e: &Expr, env: &BTreeMap<Symbol, f64>) -> Result<f64, EvalError> {
    let mut memo = FxHashMap::default();
    eval_memo(e, env, &mut memo)
}

fn eval_memo(
    e: &Expr,
    env: &BTreeMap<Symbol, f64>,
    memo: &mut FxHashMap<Expr, f64>,
) -> Result<f64, EvalError> {
    if let Some(v) = memo.get(e) {
        return Ok(*v);
    }
    let mut ev = |x: &Expr| eval_memo(x, env, memo);
    let v = match e.node() {
        Node::Num(r) => r.to_f64(),
        Node::Pi => std::f64::consts::PI,
        Node::Sym(s) => *env
            .get(s)
            .ok_or_else(|| EvalError::Unbound(s.name().to_string()))?,
        Node::Add(ts) => {
            let mut acc = 0.0;
            for t in ts {
                acc += ev(t)?;
            }
            acc
        }
        Node::Mul(fs) => {
            let mut acc = 1.0;
            for f in fs {
                acc *= ev(f)?;
            }
            acc
        }
        Node::Pow(b, k) => ev(b)?.powi(*k),
        Node::Call(f, args) => {
            let mut a = Vec::with_capacity(args.len());
            for x in args {
                a.push(ev(x)?);
            }
            apply(*f, &a)
        }
    };
    memo.insert(e.clone(), v);
    Ok(v)
}

/// cos √x, and cosh √−x for x < 0.
pub fn cos_sqrt(x: f64) -> f64 {
    if x >= 0.0 {
        x.sqrt().cos()
    } else {
        (-x).sqrt().cosh()
    }
}

/// sin √x / √x, sinh √−x / √−x for x < 0, and its series 1 − x/6 + x²/120 for |x| < 1e-4.
pub fn sinc_sqrt(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x / 6.0 + x * x / 120.0
    } else if x > 0.0 {
        x.sqrt().sin() / x.sqrt()
    } else {
        (-x).sqrt().sinh() / (-x).sqrt()
    }
}

/// atan(√x / (1 + y)) / √x, atanh(√−x / (1 + y)) / √−x for x < 0, 1/(1 + y) at x = 0, and
/// NaN for a NaN x.
pub fn atan1p_sqrt(x: f64, y: f64) -> f64 {
    let d = 1.0 + y;
    if x > 0.0 {
        x.sqrt().atan2(d) / x.sqrt()
    } else if x < 0.0 {
        ((-x).sqrt() / d).atanh() / (-x).sqrt()
    } else if x == 0.0 {
        1.0 / d
    } else {
        x
    }
}

/// Applies a function to numeric arguments (comparisons give 1.0 or 0.0).
pub fn apply(f: Func, a: &[f64]) -> f64 {
    let b = |t: bool| if t { 1.0 } else { 0.0 };
    match f {
        Func::Sqrt => a[0].sqrt(),
        Func::Sin => a[0].sin(),
        Func::Cos => a[0].cos(),
        Func::Tan => a[0].tan(),
        Func::Asin => a[0].asin(),
        Func::Acos => a[0].acos(),
        Func::Atan2 => a[0].atan2(a[1]),
        Func::CosSqrt => cos_sqrt(a[0]),
        Func::SincSqrt => sinc_sqrt(a[0]),
        Func::Atan1pSqrt => atan1p_sqrt(a[0], a[1]),
        Func::Abs => a[0].abs(),
        Func::Sign => {
            if a[0] > 0.0 {
                1.0
            } else if a[0] < 0.0 {
                -1.0
            } else {
                0.0
            }
        }
        Func::Min => a[0].min(a[1]),
        Func::Max => a[0].max(a[1]),
        Func::Lt => b(a[0] < a[1]),
        Func::Le => b(a[0] <= a[1]),
        Func::Gt => b(a[0] > a[1]),
        Func::Ge => b(a[0] >= a[1]),
        Func::Eq => b(a[0] == a[1]),
        Func::Ne => b(a[0] != a[1]),
        Func::Select => {
            if a[0] != 0.0 {
                a[1]
            } else {
                a[2]
            }
        }
    }
}
