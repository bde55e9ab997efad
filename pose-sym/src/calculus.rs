//! Differentiation and expansion: what the session's `diff`, `jacobian` and `expand` compute
//! (`taylor` is [`crate::series`]).
//!
//! [`diff`] applies the chain rule through every function the language has. Where a function
//! is not differentiable (`abs` and `sign` at 0, `min`/`max` where the arguments meet, the
//! comparisons) the derivative is the one that holds almost everywhere, written with `sign`
//! and `select` so that it is exact away from that set. `sqrt`, `asin` and `acos` have
//! derivatives that are infinite at the ends of their domains; the formula is returned as it
//! is, and evaluating it there is an error of [`crate::eval`].
//!
//! ```
//! use pose_sym::calculus::diff;
//! use pose_sym::{Expr, Symbol};
//! let th = Expr::sym("theta");
//! let d = diff(&(th.sin() * th.cos()), &Symbol::new("theta"));
//! assert_eq!(d.to_string(), "cos(theta)^2 - sin(theta)^2");
//! ```

use crate::expr::{Expr, Func, Node, Symbol};
use crate::fxhash::FxHashMap;

/// ∂e/∂x, unsimplified (sums collected, constants folded).
pub fn diff(e: &Expr, x: &Symbol) -> Expr {
    let mut memo = FxHashMap::default();
    d(e, x, &mut memo)
}

fn d(e: &Expr, x: &Symbol, memo: &mut FxHashMap<Expr, Expr>) -> Expr {
    if let Some(r) = memo.get(e) {
        return r.clone();
    }
    let zero = Expr::zero;
    let r = match e.node() {
        Node::Num(_) | Node::Pi => zero(),
        Node::Sym(s) => {
            if s == x {
                Expr::one()
            } else {
                zero()
            }
        }
        Node::Add(ts) => Expr::add(ts.iter().map(|t| d(t, x, memo)).collect()),
        Node::Mul(fs) => {
            let mut terms = Vec::with_capacity(fs.len());
            for i in 0..fs.len() {
                let di = d(&fs[i], x, memo);
                if di.is_zero() {
                    continue;
                }
                let mut f: Vec<Expr> = fs.clone();
                f[i] = di;
                terms.push(Expr::mul(f));
            }
            Expr::add(terms)
        }
        Node::Pow(b, k) => {
            let db = d(b, x, memo);
            if db.is_zero() {
                zero()
            } else {
                Expr::mul(vec![Expr::int(*k as i64), b.powi(k - 1), db])
            }
        }
        Node::Call(f, a) => call(*f, a, x, memo),
    };
    memo.insert(e.clone(), r.clone());
    r
}

fn call(f: Func, a: &[Expr], x: &Symbol, memo: &mut FxHashMap<Expr, Expr>) -> Expr {
    let da: Vec<Expr> = a.iter().map(|e| d(e, x, memo)).collect();
    if da.iter().all(Expr::is_zero) {
        return Expr::zero();
    }
    let u = &a[0];
    let du = &da[0];
    let half = Expr::frac(1, 2);
    match f {
        Func::Sqrt => du * &half * u.sqrt().recip(),
        Func::Sin => du * u.cos(),
        Func::Cos => -(du * u.sin()),
        Func::Tan => du * (Expr::one() + u.tan().powi(2)),
        Func::Asin => du * (Expr::one() - u.powi(2)).sqrt().recip(),
        Func::Acos => -(du * (Expr::one() - u.powi(2)).sqrt().recip()),
        Func::Atan2 => {
            // atan2(y, x): (x dy − y dx) / (x² + y²).
            let (y, xx) = (&a[0], &a[1]);
            (xx * &da[0] - y * &da[1]) * (xx.powi(2) + y.powi(2)).recip()
        }
        // d cos√u/du = −sin√u/(2√u); d (sin√u/√u)/du = (cos√u − sin√u/√u)/(2u), which
        // cancels towards u = 0, where its series −1/6 + u/60 − u²/2520 is taken instead.
        Func::CosSqrt => -(du * &half * u.sinc_sqrt()),
        Func::SincSqrt => {
            let series =
                Expr::frac(-1, 6) + u * Expr::frac(1, 60) - u.powi(2) * Expr::frac(1, 2520);
            let exact = (u.cos_sqrt() - u.sinc_sqrt()) * (Expr::int(2) * u).recip();
            let small = Expr::call(Func::Lt, vec![u.abs(), Expr::frac(1, 1000)]);
            du * Expr::call(Func::Select, vec![small, series, exact])
        }
        // F = atan1p_sqrt(x, y) = r·g(u), r = 1/(1 + y), u = x·r², g(u) = atan √u/√u:
        // ∂F/∂y = −1/((1 + y)² + x); ∂F/∂x = r³·g′(u) = ((1 + y)/((1 + y)² + x) − F)/(2x),
        // which cancels towards u = 0, where r³ times the series of g′ is taken instead.
        Func::Atan1pSqrt => {
            let onep = Expr::one() + &a[1];
            let q = onep.powi(2) + u;
            let r = onep.recip();
            let uu = u * r.powi(2);
            let series = Expr::add(
                [(-1, 3), (2, 5), (-3, 7), (4, 9), (-5, 11)]
                    .iter()
                    .enumerate()
                    .map(|(k, &(p, q))| Expr::frac(p, q) * uu.powi(k as i32))
                    .collect(),
            ) * r.powi(3);
            let exact = (&onep * q.recip() - u.atan1p_sqrt(&a[1])) * (Expr::int(2) * u).recip();
            let small = Expr::call(Func::Lt, vec![uu.abs(), Expr::frac(1, 1000)]);
            du * Expr::call(Func::Select, vec![small, series, exact]) - &da[1] * q.recip()
        }
        Func::Abs => du * Expr::call(Func::Sign, vec![u.clone()]),
        Func::Min | Func::Max => {
            let pick_first = if f == Func::Min { Func::Le } else { Func::Ge };
            let c = Expr::call(pick_first, vec![a[0].clone(), a[1].clone()]);
            Expr::call(Func::Select, vec![c, da[0].clone(), da[1].clone()])
        }
        Func::Select => Expr::call(
            Func::Select,
            vec![a[0].clone(), da[1].clone(), da[2].clone()],
        ),
        Func::Sign | Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne => {
            Expr::zero()
        }
    }
}

/// Products multiplied out, integer powers of sums expanded, and the sine and cosine of a sum
/// or of an integer multiple (up to 12) written by the angle-addition formulas — MATLAB's
/// `expand`.
///
/// ```
/// use pose_sym::calculus::expand;
/// use pose_sym::Expr;
/// let (a, b) = (Expr::sym("a"), Expr::sym("b"));
/// assert_eq!(expand(&(&a + &b).powi(2)).to_string(), "2*a*b + a^2 + b^2");
/// assert_eq!(expand(&(&a + &b).sin()).to_string(), "cos(a)*sin(b) + cos(b)*sin(a)");
/// ```
pub fn expand(e: &Expr) -> Expr {
    let mut memo = FxHashMap::default();
    ex(e, &mut memo)
}

fn ex(e: &Expr, memo: &mut FxHashMap<Expr, Expr>) -> Expr {
    if let Some(r) = memo.get(e) {
        return r.clone();
    }
    let r = match e.node() {
        Node::Num(_) | Node::Pi | Node::Sym(_) => e.clone(),
        Node::Add(ts) => Expr::add(ts.iter().map(|t| ex(t, memo)).collect()),
        Node::Mul(fs) => {
            let fs: Vec<Expr> = fs.iter().map(|f| ex(f, memo)).collect();
            fs.iter()
                .skip(1)
                .fold(fs[0].clone(), |acc, f| distribute(&acc, f))
        }
        Node::Pow(b, k) if *k > 1 && *k <= 64 => {
            let b = ex(b, memo);
            (1..*k).fold(b.clone(), |acc, _| distribute(&acc, &b))
        }
        Node::Pow(b, k) => ex(b, memo).powi(*k),
        Node::Call(f, a) => {
            let a: Vec<Expr> = a.iter().map(|x| ex(x, memo)).collect();
            match f {
                Func::Sin | Func::Cos => {
                    let (s, c) = sin_cos(&a[0], memo);
                    if *f == Func::Sin {
                        s
                    } else {
                        c
                    }
                }
                _ => Expr::call(*f, a),
            }
        }
    };
    memo.insert(e.clone(), r.clone());
    r
}

fn terms(e: &Expr) -> Vec<Expr> {
    match e.node() {
        Node::Add(ts) => ts.clone(),
        _ => vec![e.clone()],
    }
}

fn distribute(a: &Expr, b: &Expr) -> Expr {
    let (ta, tb) = (terms(a), terms(b));
    let mut out = Vec::with_capacity(ta.len() * tb.len());
    for x in &ta {
        for y in &tb {
            out.push(x * y);
        }
    }
    Expr::add(out)
}

/// sin and cos of an (expanded) angle, through the angle-addition formulas.
fn sin_cos(u: &Expr, memo: &mut FxHashMap<Expr, Expr>) -> (Expr, Expr) {
    let ts = terms(u);
    if ts.len() > 1 {
        let (mut s, mut c) = (Expr::zero(), Expr::one());
        for t in &ts {
            let (st, ct) = sin_cos(t, memo);
            let s2 = distribute(&s, &ct) + distribute(&c, &st);
            let c2 = distribute(&c, &ct) - distribute(&s, &st);
            s = s2;
            c = c2;
        }
        return (s, c);
    }
    let (k, rest) = u.split_coeff();
    if k.is_integer() && k.numer().abs() > 1 && k.numer().abs() <= 12 && !rest.is_one() {
        let n = k.numer();
        let (s1, c1) = (rest.sin(), rest.cos());
        let (mut s, mut c) = (s1.clone(), c1.clone());
        for _ in 1..n.abs() {
            let s2 = distribute(&s, &c1) + distribute(&c, &s1);
            let c2 = distribute(&c, &c1) - distribute(&s, &s1);
            s = s2;
            c = c2;
        }
        return if n < 0 { (-s, c) } else { (s, c) };
    }
    let _ = memo;
    (u.sin(), u.cos())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::eval;

    fn at(e: &Expr, v: f64) -> f64 {
        let env = [(Symbol::new("x"), v)].into_iter().collect();
        eval(e, &env).unwrap()
    }

    /// Every derivative rule against a central difference at points inside the domains.
    #[test]
    fn derivatives_match_central_differences() {
        let x = Expr::sym("x");
        let two = Expr::int(2);
        let cases = [
            x.sin() * x.cos(),
            x.tan(),
            (&x * &x + Expr::one()).sqrt(),
            (&x / &two).asin(),
            (&x / &two).acos(),
            x.sin().atan2(&(x.cos() + &two)),
            (x.sin() - Expr::frac(1, 3)).abs(),
            x.powi(-3) * x.sin(),
            Expr::call(Func::Min, vec![x.sin(), x.cos()]),
            Expr::call(Func::Max, vec![x.sin(), x.cos()]),
        ];
        let sx = Symbol::new("x");
        for e in &cases {
            let de = diff(e, &sx);
            for p in [0.3, 0.7, 1.1] {
                let h = 1e-6;
                let fd = (at(e, p + h) - at(e, p - h)) / (2.0 * h);
                let an = at(&de, p);
                assert!(
                    (fd - an).abs() < 1e-6 * an.abs().max(1.0),
                    "{e}: {an} vs {fd}"
                );
            }
        }
    }

    #[test]
    fn taylor_of_sine_is_the_series() {
        let x = Expr::sym("x");
        let t = crate::series::taylor(&x.sin(), &Symbol::new("x"), &Expr::zero(), 6).unwrap();
        // Three terms: x, -x^3/6 and x^5/120 (the x^2, x^4 coefficients vanish).
        assert!(matches!(t.node(), Node::Add(ts) if ts.len() == 3), "{t}");
        for p in [0.01, 0.1] {
            assert!((at(&t, p) - f64::sin(p)).abs() < p.powi(7) / 5040.0 * 1.01);
        }
    }

    #[test]
    fn expansion_agrees_numerically() {
        let x = Expr::sym("x");
        let e = (x.sin() + Expr::int(2)).powi(3) * (Expr::int(3) * &x).cos();
        let f = expand(&e);
        assert!(!matches!(f.node(), Node::Mul(_)));
        for p in [0.2, 1.3, -2.0] {
            assert!((at(&e, p) - at(&f, p)).abs() < 1e-12);
        }
    }
}
