//! Truncated power series in one variable about a point: what `taylor` computes.
//!
//! A series is built from the expression's tree — sums, products, powers and each function
//! composed with the series of its argument — not by differentiating and substituting, so a
//! removable singularity cancels (`sin(x)/x` is `1 − x²/6 + x⁴/120`), and where the function
//! is not analytic at the point (`abs(x)`, `sqrt(x)`, `1/x`, `max(x, 0)` at 0) the answer is
//! an error saying so, never a wrong polynomial.
//!
//! ```
//! use pose_sym::series::taylor;
//! use pose_sym::{Expr, Symbol};
//! let x = Expr::sym("x");
//! let t = taylor(&(x.sin() / &x), &Symbol::new("x"), &Expr::zero(), 6).unwrap();
//! assert_eq!(t.to_string(), "x^4/120 + 1 - x^2/6");
//! assert!(taylor(&x.abs(), &Symbol::new("x"), &Expr::zero(), 6).is_err());
//! ```

use crate::expr::{Expr, Func, Node, Symbol};
use crate::rational::Rat;
use std::collections::HashMap;

/// How many more terms than asked for are carried, for cancellations (`(1 − cos x)/x²`
/// divides by a series starting at x², so loses two).
const EXTRA: i32 = 8;

/// Why there is no Taylor polynomial.
pub type SeriesError = String;

/// The deepest expression [`taylor`] expands.
pub const MAX_SERIES_DEPTH: u32 = 500;

/// `(x − a)^lo · Σ c[k] (x − a)^k`, known up to but excluding the power `lo + c.len()`.
#[derive(Clone, Debug)]
struct Series {
    lo: i32,
    c: Vec<Expr>,
}

fn is_zero(e: &Expr) -> bool {
    e.is_zero()
        || (!matches!(e.node(), Node::Num(_))
            && crate::simplify::Simplifier::new().simplify(e).is_zero())
}

impl Series {
    fn constant(e: Expr, hi: i32) -> Series {
        Series {
            lo: 0,
            c: vec![e; 1]
                .into_iter()
                .chain((1..hi.max(1)).map(|_| Expr::zero()))
                .collect(),
        }
    }

    fn hi(&self) -> i32 {
        self.lo + self.c.len() as i32
    }

    /// The coefficient of `(x − a)^k` (0 below the series' start).
    fn at(&self, k: i32) -> Expr {
        if k < self.lo || k >= self.hi() {
            Expr::zero()
        } else {
            self.c[(k - self.lo) as usize].clone()
        }
    }

    /// Leading zero coefficients dropped (each one decided by the simplifier).
    fn normalised(mut self) -> Series {
        let k = self.c.iter().take_while(|e| is_zero(e)).count();
        self.c.drain(..k);
        self.lo += k as i32;
        self
    }

    fn add(&self, o: &Series) -> Series {
        let lo = self.lo.min(o.lo);
        let hi = self.hi().min(o.hi());
        Series {
            lo,
            c: (lo..hi).map(|k| &self.at(k) + &o.at(k)).collect(),
        }
    }

    fn scale(&self, e: &Expr) -> Series {
        Series {
            lo: self.lo,
            c: self.c.iter().map(|x| x * e).collect(),
        }
    }

    fn mul(&self, o: &Series) -> Series {
        let n = self.c.len().min(o.c.len());
        Series {
            lo: self.lo + o.lo,
            c: (0..n)
                .map(|k| Expr::add((0..=k).map(|i| &self.c[i] * &o.c[k - i]).collect()))
                .collect(),
        }
    }

    fn recip(&self) -> Result<Series, SeriesError> {
        let s = self.clone().normalised();
        let Some(c0) = s.c.first().cloned() else {
            return Err("it divides by zero at the point".into());
        };
        let inv = c0.recip();
        let mut r: Vec<Expr> = Vec::with_capacity(s.c.len());
        r.push(inv.clone());
        for n in 1..s.c.len() {
            let sum = Expr::add((1..=n).map(|k| &s.c[k] * &r[n - k]).collect());
            r.push(-(sum * &inv));
        }
        Ok(Series { lo: -s.lo, c: r })
    }

    fn powi(&self, k: i32) -> Result<Series, SeriesError> {
        let base = if k < 0 { self.recip()? } else { self.clone() };
        let mut acc = Series::constant(Expr::one(), base.c.len() as i32);
        for _ in 0..k.unsigned_abs() {
            acc = acc.mul(&base);
        }
        Ok(acc)
    }

    /// The value at the point (the power-0 coefficient), or an error at a pole.
    fn value(&self, what: &str) -> Result<Expr, SeriesError> {
        if self.lo < 0 && self.c.iter().any(|e| !is_zero(e)) {
            let s = self.clone().normalised();
            if s.lo < 0 {
                return Err(format!("{what} has a pole at the point"));
            }
        }
        Ok(self.at(0))
    }

    /// The series less its value at the point (so starting at power 1 or later).
    fn tail(&self) -> Series {
        let lo = self.lo.max(1);
        Series {
            lo,
            c: (lo..self.hi()).map(|k| self.at(k)).collect(),
        }
    }

    fn derivative(&self) -> Series {
        Series {
            lo: self.lo - 1,
            c: self
                .c
                .iter()
                .enumerate()
                .map(|(i, e)| e * Expr::int((self.lo + i as i32) as i64))
                .collect(),
        }
    }

    /// `c0 + ∫ self` from the point.
    fn integral(&self, c0: Expr) -> Result<Series, SeriesError> {
        if (self.lo..0).any(|k| !is_zero(&self.at(k))) {
            return Err("its derivative has a pole at the point".into());
        }
        let c = (0..self.hi() + 1)
            .map(|k| {
                if k == 0 {
                    c0.clone()
                } else {
                    self.at(k - 1) * Expr::frac(1, k as i64)
                }
            })
            .collect();
        Ok(Series { lo: 0, c })
    }

    /// `Σ d[j] g^j` for the tail `g` (starting at power ≥ 1), to this series' precision.
    fn compose(g: &Series, d: &[Expr]) -> Series {
        let hi = g.hi();
        let mut acc = Series::constant(d[0].clone(), hi);
        let mut power = Series::constant(Expr::one(), hi);
        for dj in &d[1..] {
            power = power.mul(g);
            if power.lo >= hi {
                break;
            }
            acc = acc.add(&power.scale(dj));
        }
        acc
    }
}

/// The sign of a value at the point, where it is a known nonzero number.
fn sign_at(e: &Expr, what: &str) -> Result<f64, SeriesError> {
    if is_zero(e) {
        return Err(format!("{what} is not analytic where its argument is 0"));
    }
    match crate::eval::eval(e, &Default::default()) {
        Ok(v) if v != 0.0 && v.is_finite() => Ok(v.signum()),
        _ => Err(format!("{what}: the sign of {e} at the point is not known")),
    }
}

struct Builder<'a> {
    x: &'a Symbol,
    at: &'a Expr,
    hi: i32,
    memo: HashMap<Expr, Series>,
}

impl Builder<'_> {
    fn series(&mut self, e: &Expr) -> Result<Series, SeriesError> {
        if let Some(s) = self.memo.get(e) {
            return Ok(s.clone());
        }
        let s = match e.node() {
            Node::Sym(s) if s == self.x => {
                let mut c = vec![self.at.clone(), Expr::one()];
                c.extend((2..self.hi).map(|_| Expr::zero()));
                Series { lo: 0, c }
            }
            Node::Num(_) | Node::Pi | Node::Sym(_) => Series::constant(e.clone(), self.hi),
            Node::Add(ts) => {
                let mut acc = self.series(&ts[0])?;
                for t in &ts[1..] {
                    acc = acc.add(&self.series(t)?);
                }
                acc
            }
            Node::Mul(fs) => {
                let mut acc = self.series(&fs[0])?;
                for f in &fs[1..] {
                    acc = acc.normalised().mul(&self.series(f)?.normalised());
                }
                acc
            }
            Node::Pow(b, k) => self.series(b)?.normalised().powi(*k)?,
            Node::Call(f, a) => self.call(*f, a)?,
        };
        self.memo.insert(e.clone(), s.clone());
        Ok(s)
    }

    fn call(&mut self, f: Func, a: &[Expr]) -> Result<Series, SeriesError> {
        let name = f.name();
        let u = self.series(&a[0])?;
        let u0 = u.value(&format!("the argument of {name}"))?;
        let g = u.tail();
        let n = g.hi().max(1) as usize;
        Ok(match f {
            Func::Sin | Func::Cos => {
                let (s, c) = (u0.sin(), u0.cos());
                let cycle = if f == Func::Sin {
                    [s.clone(), c.clone(), -&s, -&c]
                } else {
                    [c.clone(), -&s, -&c, s.clone()]
                };
                let mut fact = Rat::ONE;
                let mut d = Vec::with_capacity(n);
                for j in 0..n {
                    if j > 0 {
                        fact = fact
                            .checked_mul(Rat::int(j as i64))
                            .ok_or("the series has too many terms")?;
                    }
                    d.push(&cycle[j % 4] * Expr::num(Rat::ONE.checked_div(fact).expect("nonzero")));
                }
                Series::compose(&g, &d)
            }
            Func::Tan => {
                let sin = self.call(Func::Sin, a)?;
                let cos = self.call(Func::Cos, a)?;
                sin.mul(&cos.recip()?)
            }
            Func::Sqrt => self.sqrt_of(&u)?,
            Func::Asin | Func::Acos => {
                // asin u = asin u0 + ∫ u′/√(1 − u²); acos the same, negated.
                let one_minus =
                    Series::constant(Expr::one(), u.hi()).add(&u.mul(&u).scale(&Expr::int(-1)));
                if is_zero(&one_minus.value(name)?) {
                    return Err(format!("{name} is not analytic where its argument is ±1"));
                }
                let root = self.sqrt_of(&one_minus)?;
                let mut d = u.derivative().mul(&root.recip()?);
                if f == Func::Acos {
                    d = d.scale(&Expr::int(-1));
                }
                d.integral(Expr::call(f, vec![u0]))?
            }
            Func::Atan2 => {
                let v = self.series(&a[1])?;
                let v0 = v.value("the second argument of atan2")?;
                if is_zero(&u0) && is_zero(&v0) {
                    return Err("atan2 is not analytic where both its arguments are 0".into());
                }
                // atan2(u, v) = atan2(u0, v0) + ∫ (v u′ − u v′)/(u² + v²).
                let num = v
                    .mul(&u.derivative())
                    .add(&u.mul(&v.derivative()).scale(&Expr::int(-1)));
                let den = u.mul(&u).add(&v.mul(&v));
                num.mul(&den.recip()?).integral(u0.atan2(&v0))?
            }
            Func::Abs => {
                if u.clone().normalised().c.is_empty() {
                    return Ok(u);
                }
                let s = sign_at(&u0, "abs")?;
                u.scale(&Expr::int(s as i64))
            }
            Func::Sign => {
                let s = sign_at(&u0, "sign")?;
                Series::constant(Expr::int(s as i64), u.hi())
            }
            Func::Min | Func::Max => {
                let v = self.series(&a[1])?;
                let diff = u.add(&v.scale(&Expr::int(-1)));
                if diff.clone().normalised().c.is_empty() {
                    return Ok(u);
                }
                let d0 = diff.value(name)?;
                let s = sign_at(&d0, &format!("{name} where its arguments are equal,"))
                    .map_err(|_| format!("{name} is not analytic where its arguments are equal"))?;
                if (s > 0.0) == (f == Func::Max) {
                    u
                } else {
                    v
                }
            }
            Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne => {
                let v = self.series(&a[1])?;
                let d0 = u.add(&v.scale(&Expr::int(-1))).value(name)?;
                let s = sign_at(&d0, name).map_err(|_| {
                    "a comparison is not analytic where its sides are equal".to_string()
                })?;
                let holds = match f {
                    Func::Lt | Func::Le => s < 0.0,
                    Func::Gt | Func::Ge => s > 0.0,
                    Func::Eq => false,
                    _ => true,
                };
                Series::constant(Expr::int(holds as i64), u.hi())
            }
            // The condition's value at the point picks the arm (a comparison that ties
            // there was refused above).
            Func::Select => {
                if is_zero(&u0) {
                    self.series(&a[2])?
                } else {
                    self.series(&a[1])?
                }
            }
            Func::CosSqrt | Func::SincSqrt | Func::Atan1pSqrt => {
                return Err(format!("taylor does not expand {name}"));
            }
        })
    }

    fn sqrt_of(&mut self, s: &Series) -> Result<Series, SeriesError> {
        let s0 = s.value("sqrt")?;
        if is_zero(&s0) {
            return Err("sqrt is not analytic where its argument is 0".into());
        }
        let g = s.tail();
        let n = g.hi().max(1) as usize;
        let r = s0.sqrt();
        let inv = s0.recip();
        let mut d = Vec::with_capacity(n);
        let mut binom = Rat::ONE;
        for j in 0..n {
            if j > 0 {
                binom = binom
                    .checked_mul(
                        Rat::new(1, 2)
                            .checked_sub(Rat::int(j as i64 - 1))
                            .expect("small"),
                    )
                    .and_then(|b| b.checked_div(Rat::int(j as i64)))
                    .ok_or("the series has too many terms")?;
            }
            d.push(&r * Expr::num(binom) * inv.powi(j as i32));
        }
        Ok(Series::compose(&g, &d))
    }
}

/// The Taylor polynomial of `e` in `x` about `at` with the terms of degree below `order`
/// (MATLAB's `taylor(f, x, a, 'Order', n)`), or why there is none: `e` is not analytic at the
/// point (a pole, `abs`/`sqrt`/`max`/`sign` where their argument is 0 or ties, an unknown sign).
pub fn taylor(e: &Expr, x: &Symbol, at: &Expr, order: usize) -> Result<Expr, SeriesError> {
    // The series of a node is built from its children's, recursively, each level a few
    // kilobytes of stack: deeper than this would overflow a thread's stack (a test's 2 MB)
    // well before the budget's depth limit.
    if e.depth() > MAX_SERIES_DEPTH {
        return Err(format!(
            "the expression nests {} deep, more than the {MAX_SERIES_DEPTH} a series is taken of (simplify it or substitute numbers first)",
            e.depth()
        ));
    }
    let order = order as i32;
    let mut b = Builder {
        x,
        at,
        hi: order + EXTRA,
        memo: HashMap::new(),
    };
    let s = b.series(e)?;
    s.value("the expression")?;
    if s.hi() < order {
        return Err(format!(
            "taylor: more than {EXTRA} terms cancel at the point; the series is not known to order {order}"
        ));
    }
    let offset = Expr::symbol(x) - at;
    let terms: Vec<Expr> = (0..order)
        .map(|k| s.at(k))
        .enumerate()
        .filter(|(_, c)| !c.is_zero())
        .map(|(k, c)| c * offset.powi(k as i32))
        .collect();
    Ok(Expr::add(terms))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(e: &Expr, x: f64) -> f64 {
        crate::eval::eval(e, &[(Symbol::new("x"), x)].into_iter().collect()).unwrap()
    }

    #[test]
    fn series_agree_with_the_functions_to_their_order() {
        let x = Expr::sym("x");
        let one = Expr::one();
        let cases: Vec<(Expr, f64)> = vec![
            (x.sin() / &x, 0.0),
            ((&one - x.cos()) / x.powi(2), 0.0),
            (x.tan(), 0.0),
            (x.asin(), 0.0),
            (x.acos(), 0.3),
            ((&one + &x).sqrt(), 0.0),
            (x.atan2(&(&one + &x)), 0.0),
            ((&x - Expr::int(2)).abs() * x.cos(), 0.0),
            (Expr::call(Func::Max, vec![x.clone(), one.clone()]), 0.0),
            (x.sin().powi(2) / (&x * x.cos()), 0.0),
            (x.recip(), 1.5),
            (x.sin().sqrt(), 1.0),
        ];
        for (e, a) in cases {
            let t = taylor(
                &e,
                &Symbol::new("x"),
                &Expr::num(crate::Rat::new((a * 10.0) as i64, 10)),
                6,
            )
            .unwrap_or_else(|m| panic!("{e}: {m}"));
            // The error of a degree-5 polynomial is O(h^6): half of h gives a 64th (a 20th
            // here, for the next term's share).
            let (h1, h2) = (0.1, 0.05);
            let err = |h: f64| (at(&t, a + h) - at(&e, a + h)).abs();
            assert!(err(h1) < 1e-4, "{e} about {a}: {t}: {}", err(h1));
            assert!(err(h2) < 1e-12 + err(h1) / 20.0, "{e} about {a}: {t}");
        }
    }

    #[test]
    fn where_the_function_is_not_analytic_it_says_so() {
        let x = Expr::sym("x");
        let xs = Symbol::new("x");
        let zero = Expr::zero();
        for (e, phrase) in [
            (x.abs(), "abs is not analytic"),
            (
                Expr::call(Func::Max, vec![x.clone(), zero.clone()]),
                "max is not analytic",
            ),
            (x.recip(), "pole"),
            (x.sqrt(), "sqrt is not analytic"),
            (
                Expr::call(Func::Sign, vec![x.clone()]),
                "sign is not analytic",
            ),
            ((&Expr::one() - &x).asin().abs(), "not analytic"),
            (x.atan2(&x), "atan2 is not analytic"),
            (Expr::sym("a") * x.abs(), "abs is not analytic"),
            ((&x + Expr::sym("a")).abs(), "not known"),
        ] {
            let r = taylor(&e, &xs, &zero, 6);
            assert!(matches!(&r, Err(m) if m.contains(phrase)), "{e}: {r:?}");
        }
    }
}
