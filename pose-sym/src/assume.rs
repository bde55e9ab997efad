//! Assumptions on symbols, and the interval arithmetic that turns them into sign facts.
//!
//! A symbol is real by default. It may be declared positive, confined to an open or closed
//! interval (`p in (-pi/2, pi/2)`), or tied to others by a side relation
//! (`s^2 + x^2 + y^2 + z^2 = 1`). The simplifier's rules for `atan2`, `asin`, `acos`, `sqrt`
//! and `abs` only fire when [`Assumptions::bound`] proves the sign or range they need.
//!
//! Bounds are computed in `f64` and widened outward by a relative 1e-12, except at values
//! that are exact multiples of π/2, which are kept exact so that `cos` on `(-pi/2, pi/2)` is
//! proven strictly positive.

use crate::expr::{Expr, Func, Node, Symbol};
use crate::fxhash::FxHashMap;
use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI};

/// A real interval with open or closed ends (infinite ends are open).
///
/// ```
/// use pose_sym::assume::Interval;
/// let i = Interval::open(-1.0, 2.0);
/// assert!(i.contains_zero());
/// assert!(!Interval::new(0.0, true, 1.0, false).contains_zero());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f64,
    /// Whether the lower end is excluded.
    pub lo_open: bool,
    /// Upper end.
    pub hi: f64,
    /// Whether the upper end is excluded.
    pub hi_open: bool,
}

const WIDEN: f64 = 1e-12;

fn snap(v: f64) -> Option<f64> {
    let q = v / FRAC_PI_2;
    let r = q.round();
    ((q - r).abs() < 1e-12).then_some(r * FRAC_PI_2)
}

fn down(v: f64) -> f64 {
    if snap(v).is_some() || v == v.round() {
        v
    } else {
        v - WIDEN * v.abs().max(1.0)
    }
}

fn up(v: f64) -> f64 {
    if snap(v).is_some() || v == v.round() {
        v
    } else {
        v + WIDEN * v.abs().max(1.0)
    }
}

impl Interval {
    /// `[lo, hi]` with the given open flags.
    pub fn new(lo: f64, lo_open: bool, hi: f64, hi_open: bool) -> Interval {
        Interval {
            lo,
            lo_open: lo_open || lo == f64::NEG_INFINITY,
            hi,
            hi_open: hi_open || hi == f64::INFINITY,
        }
    }

    /// The open interval `(lo, hi)`.
    pub fn open(lo: f64, hi: f64) -> Interval {
        Interval::new(lo, true, hi, true)
    }

    /// The closed interval `[lo, hi]`.
    pub fn closed(lo: f64, hi: f64) -> Interval {
        Interval::new(lo, false, hi, false)
    }

    /// The single point `v`.
    pub fn point(v: f64) -> Interval {
        Interval::closed(v, v)
    }

    /// The whole real line.
    pub fn real() -> Interval {
        Interval::open(f64::NEG_INFINITY, f64::INFINITY)
    }

    /// Strictly positive everywhere.
    pub fn is_positive(&self) -> bool {
        self.lo > 0.0 || (self.lo == 0.0 && self.lo_open)
    }

    /// Strictly negative everywhere.
    pub fn is_negative(&self) -> bool {
        self.hi < 0.0 || (self.hi == 0.0 && self.hi_open)
    }

    /// Non-negative everywhere.
    pub fn is_nonneg(&self) -> bool {
        self.lo >= 0.0
    }

    /// Non-positive everywhere.
    pub fn is_nonpos(&self) -> bool {
        self.hi <= 0.0
    }

    /// Whether 0 may be in it.
    pub fn contains_zero(&self) -> bool {
        !self.is_positive() && !self.is_negative()
    }

    /// Whether it lies inside `outer`.
    pub fn within(&self, outer: &Interval) -> bool {
        let lo_ok = self.lo > outer.lo || (self.lo == outer.lo && (self.lo_open || !outer.lo_open));
        let hi_ok = self.hi < outer.hi || (self.hi == outer.hi && (self.hi_open || !outer.hi_open));
        lo_ok && hi_ok
    }

    fn add(&self, o: &Interval) -> Interval {
        Interval::new(
            down(self.lo + o.lo),
            self.lo_open || o.lo_open,
            up(self.hi + o.hi),
            self.hi_open || o.hi_open,
        )
    }

    fn mul(&self, o: &Interval) -> Interval {
        let ends = [(self.lo, self.lo_open), (self.hi, self.hi_open)];
        let oends = [(o.lo, o.lo_open), (o.hi, o.hi_open)];
        let mut lo = (f64::INFINITY, true);
        let mut hi = (f64::NEG_INFINITY, true);
        for (a, ao) in ends {
            for (b, bo) in oends {
                let v = if a == 0.0 || b == 0.0 { 0.0 } else { a * b };
                // A product with an exact zero factor is attained exactly.
                let exact_zero = (a == 0.0 && !ao) || (b == 0.0 && !bo);
                let open = (ao || bo) && !exact_zero;
                if v < lo.0 || (v == lo.0 && !open) {
                    lo = (v, open);
                }
                if v > hi.0 || (v == hi.0 && !open) {
                    hi = (v, open);
                }
            }
        }
        Interval::new(down(lo.0), lo.1, up(hi.0), hi.1)
    }

    fn neg(&self) -> Interval {
        Interval::new(-self.hi, self.hi_open, -self.lo, self.lo_open)
    }

    fn powi(&self, k: i32) -> Interval {
        if k == 0 {
            return Interval::point(1.0);
        }
        if k < 0 {
            if self.contains_zero() || self.lo == 0.0 || self.hi == 0.0 {
                return Interval::real();
            }
            let inv = Interval::new(1.0 / self.hi, self.hi_open, 1.0 / self.lo, self.lo_open);
            let inv = Interval::new(down(inv.lo), inv.lo_open, up(inv.hi), inv.hi_open);
            return inv.powi(-k);
        }
        let p = |v: f64| v.powi(k);
        if k % 2 == 1 || self.lo >= 0.0 {
            return Interval::new(down(p(self.lo)), self.lo_open, up(p(self.hi)), self.hi_open);
        }
        if self.hi <= 0.0 {
            return Interval::new(down(p(self.hi)), self.hi_open, up(p(self.lo)), self.lo_open);
        }
        let (m, mo) = if -self.lo > self.hi {
            (p(self.lo), self.lo_open)
        } else {
            (p(self.hi), self.hi_open)
        };
        Interval::new(0.0, false, up(m), mo)
    }

    /// The range of `cos` over the interval.
    fn cos(&self) -> Interval {
        self.trig(0.0)
    }

    /// The range of `sin` over the interval: cos shifted by π/2.
    fn sin(&self) -> Interval {
        self.trig(FRAC_PI_2)
    }

    /// Range of `cos(x - shift)`.
    fn trig(&self, shift: f64) -> Interval {
        if !(self.lo.is_finite() && self.hi.is_finite()) || self.hi - self.lo >= 2.0 * PI {
            return Interval::closed(-1.0, 1.0);
        }
        let val = |x: f64| {
            let y = x - shift;
            match snap(y) {
                Some(s) => {
                    let q = (s / FRAC_PI_2).round() as i64;
                    [1.0, 0.0, -1.0, 0.0][q.rem_euclid(4) as usize]
                }
                None => y.cos(),
            }
        };
        let (a, b) = (val(self.lo), val(self.hi));
        let (mut lo, mut hi) = if a < b {
            ((a, self.lo_open), (b, self.hi_open))
        } else if b < a {
            ((b, self.hi_open), (a, self.lo_open))
        } else {
            (
                (a, self.lo_open && self.hi_open),
                (a, self.lo_open && self.hi_open),
            )
        };
        // Interior extremes: cos(x - shift) = 1 at x = shift + 2kπ, −1 at shift + (2k+1)π.
        let inside = |x: f64| {
            (x > self.lo || (x == self.lo && !self.lo_open))
                && (x < self.hi || (x == self.hi && !self.hi_open))
        };
        let k0 = ((self.lo - shift) / PI).floor() as i64 - 1;
        for k in k0..k0 + 4 {
            let x = shift + k as f64 * PI;
            let x = snap(x).unwrap_or(x);
            if inside(x) {
                if k.rem_euclid(2) == 0 {
                    hi = (1.0, false);
                } else {
                    lo = (-1.0, false);
                }
            }
        }
        Interval::new(down(lo.0), lo.1, up(hi.0), hi.1)
    }
}

/// What is assumed about the symbols of a simplification.
///
/// ```
/// use pose_sym::{assume::Assumptions, Expr};
/// let mut a = Assumptions::new();
/// a.assume_interval("p", &(-Expr::pi() / Expr::int(2)), true, &(Expr::pi() / Expr::int(2)), true);
/// assert!(a.bound(&Expr::sym("p").cos()).is_positive());
/// assert!(!a.bound(&Expr::sym("q").cos()).is_positive());
/// ```
#[derive(Clone, Debug, Default)]
pub struct Assumptions {
    intervals: BTreeMap<Symbol, Interval>,
    relations: Vec<(Expr, Expr)>,
}

impl Assumptions {
    /// No assumptions: every symbol is an unconstrained real.
    pub fn new() -> Assumptions {
        Assumptions::default()
    }

    /// Declares `name > 0`.
    pub fn assume_positive(&mut self, name: &str) {
        self.intersect(name, Interval::open(0.0, f64::INFINITY));
    }

    /// Declares `name` in the interval from `lo` to `hi` (constant expressions such as `-pi/2`).
    /// Returns false if an end is not a constant.
    pub fn assume_interval(
        &mut self,
        name: &str,
        lo: &Expr,
        lo_open: bool,
        hi: &Expr,
        hi_open: bool,
    ) -> bool {
        let env = BTreeMap::new();
        let (Ok(l), Ok(h)) = (crate::eval::eval(lo, &env), crate::eval::eval(hi, &env)) else {
            return false;
        };
        let snapv = |v: f64| snap(v).unwrap_or(v);
        self.intersect(name, Interval::new(snapv(l), lo_open, snapv(h), hi_open));
        true
    }

    /// Declares `name > lo` (or `>=` when `open` is false). False if `lo` is not a constant.
    pub fn assume_lower(&mut self, name: &str, lo: &Expr, open: bool) -> bool {
        match crate::eval::eval(lo, &BTreeMap::new()) {
            Ok(v) => {
                self.intersect(
                    name,
                    Interval::new(snap(v).unwrap_or(v), open, f64::INFINITY, true),
                );
                true
            }
            Err(_) => false,
        }
    }

    /// Declares `name < hi` (or `<=` when `open` is false). False if `hi` is not a constant.
    pub fn assume_upper(&mut self, name: &str, hi: &Expr, open: bool) -> bool {
        match crate::eval::eval(hi, &BTreeMap::new()) {
            Ok(v) => {
                self.intersect(
                    name,
                    Interval::new(f64::NEG_INFINITY, true, snap(v).unwrap_or(v), open),
                );
                true
            }
            Err(_) => false,
        }
    }

    fn intersect(&mut self, name: &str, i: Interval) {
        let e = self
            .intervals
            .entry(Symbol::new(name))
            .or_insert_with(Interval::real);
        if i.lo > e.lo || (i.lo == e.lo && i.lo_open) {
            e.lo = i.lo;
            e.lo_open = i.lo_open;
        }
        if i.hi < e.hi || (i.hi == e.hi && i.hi_open) {
            e.hi = i.hi;
            e.hi_open = i.hi_open;
        }
    }

    /// The first symbol whose assumptions leave no value (an empty interval such as
    /// `x in (1, 0)`, or `x > 1` with `x < 0`), with that interval.
    pub fn contradiction(&self) -> Option<(String, Interval)> {
        self.intervals
            .iter()
            .find(|(_, i)| i.lo > i.hi || (i.lo == i.hi && (i.lo_open || i.hi_open)))
            .map(|(s, i)| (s.name().to_string(), *i))
    }

    /// Forgets what was assumed about `name` (its interval, and the side relations that
    /// mention it): MATLAB's `assume` replaces, `assumeAlso` adds.
    pub fn forget(&mut self, name: &str) {
        let s = Symbol::new(name);
        self.intervals.remove(&s);
        self.relations
            .retain(|(l, r)| !l.free_symbols().contains(&s) && !r.free_symbols().contains(&s));
    }

    /// Adds a fact written as a symbolic comparison, the value of `x > 0`, `p <= pi/2` or
    /// `s^2 + x^2 == 1` in a session: a bound on a symbol, or a side relation. A conjunction
    /// `a < x & x < b` (a `select`) adds both.
    ///
    /// ```
    /// use pose_sym::{assume::Assumptions, expr::Func, Expr};
    /// let mut a = Assumptions::new();
    /// let x = Expr::sym("x");
    /// a.assume_fact(&Expr::call(Func::Gt, vec![x.clone(), Expr::zero()])).unwrap();
    /// assert!(a.bound(&x).is_positive());
    /// assert!(a.assume_fact(&x).is_err());
    /// ```
    pub fn assume_fact(&mut self, e: &Expr) -> Result<(), String> {
        let Node::Call(f, args) = e.node() else {
            return Err(format!(
                "'{e}' is not a comparison: write x > 0, p < pi/2 or an equation a == b"
            ));
        };
        let name_of = |x: &Expr| match x.node() {
            Node::Sym(s) => Some(s.name().to_string()),
            _ => None,
        };
        let konst = |x: &Expr| x.free_symbols().is_empty();
        let bound = |this: &mut Assumptions, x: &Expr, c: &Expr, lower: bool, open: bool| {
            let n = name_of(x).ok_or_else(|| format!("'{x}' must be a symbol to bound it"))?;
            let ok = if lower {
                this.assume_lower(&n, c, open)
            } else {
                this.assume_upper(&n, c, open)
            };
            ok.then_some(())
                .ok_or_else(|| format!("'{c}' is not a number"))
        };
        match (f, args.as_slice()) {
            // select(a, b != 0, 0) is `a & b`.
            (Func::Select, [a, b, z]) if z.is_zero() => {
                self.assume_fact(a)?;
                match b.node() {
                    Node::Call(Func::Ne, nb) if nb[1].is_zero() => self.assume_fact(&nb[0]),
                    _ => self.assume_fact(b),
                }
            }
            (Func::Eq, [l, r]) => {
                self.assume_relation(l.clone(), r.clone());
                Ok(())
            }
            (Func::Gt | Func::Ge | Func::Lt | Func::Le, [l, r]) => {
                let open = matches!(f, Func::Gt | Func::Lt);
                let greater = matches!(f, Func::Gt | Func::Ge);
                if konst(r) {
                    bound(self, l, r, greater, open)
                } else if konst(l) {
                    bound(self, r, l, !greater, open)
                } else {
                    Err(format!("'{e}': one side must be a constant"))
                }
            }
            _ => Err(format!(
                "'{e}' is not a comparison: write x > 0, p < pi/2 or an equation a == b"
            )),
        }
    }

    /// Declares the side relation `lhs = rhs`.
    pub fn assume_relation(&mut self, lhs: Expr, rhs: Expr) {
        self.relations.push((lhs, rhs));
    }

    /// The side relations.
    pub fn relations(&self) -> &[(Expr, Expr)] {
        &self.relations
    }

    /// The interval assumed for a symbol.
    pub fn interval_of(&self, s: &Symbol) -> Interval {
        self.intervals
            .get(s)
            .copied()
            .unwrap_or_else(Interval::real)
    }

    /// A guaranteed enclosure of the values of `e` under these assumptions.
    pub fn bound(&self, e: &Expr) -> Interval {
        self.bounder().bound(e)
    }

    /// A [`Bounder`]: bounds of many expressions that share subexpressions, each shared
    /// node bounded once.
    pub fn bounder(&self) -> Bounder<'_> {
        Bounder {
            assumptions: self,
            memo: FxHashMap::default(),
        }
    }
}

/// Bounds expressions under [`Assumptions`], remembering the bound of every node it has
/// seen: an expression is a DAG (`subs(s, x, sin(s))` shares `s` twice), and walking it as
/// a tree would take time exponential in its depth. Each node bounded is a unit of
/// [`crate::budget`] work.
pub struct Bounder<'a> {
    assumptions: &'a Assumptions,
    memo: FxHashMap<Expr, Interval>,
}

impl Bounder<'_> {
    /// A guaranteed enclosure of the values of `e`.
    pub fn bound(&mut self, e: &Expr) -> Interval {
        if let Some(i) = self.memo.get(e) {
            return *i;
        }
        crate::budget::charge(1);
        let i = self.bound_node(e);
        if e.depth() > 1 {
            self.memo.insert(e.clone(), i);
        }
        i
    }

    fn bound_node(&mut self, e: &Expr) -> Interval {
        match e.node() {
            Node::Num(r) => {
                let v = r.to_f64();
                if r.is_integer() {
                    Interval::point(v)
                } else {
                    Interval::closed(down(v), up(v))
                }
            }
            Node::Pi => Interval::point(PI),
            Node::Sym(s) => self.assumptions.interval_of(s),
            Node::Add(ts) => ts
                .iter()
                .map(|t| self.bound(t))
                .fold(Interval::point(0.0), |a, b| a.add(&b)),
            Node::Mul(fs) => {
                // A constant factor times π is kept exact, so `-pi/2` bounds exactly.
                if let Some(c) = e.as_pi_multiple() {
                    let v = c.to_f64() * PI;
                    return Interval::point(snap(v).unwrap_or(v));
                }
                fs.iter()
                    .map(|f| self.bound(f))
                    .fold(Interval::point(1.0), |a, b| a.mul(&b))
            }
            Node::Pow(b, k) => self.bound(b).powi(*k),
            Node::Call(f, a) => self.bound_call(*f, a),
        }
    }

    fn bound_call(&mut self, f: Func, a: &[Expr]) -> Interval {
        let mut b = |i: usize| self.bound(&a[i]);
        match f {
            Func::Sin => b(0).sin(),
            Func::Cos => b(0).cos(),
            Func::Sqrt => {
                let x = b(0);
                Interval::new(
                    down(x.lo.max(0.0).sqrt()),
                    x.lo_open && x.lo > 0.0,
                    up(x.hi.sqrt()),
                    x.hi_open,
                )
            }
            Func::Abs => {
                let x = b(0);
                if x.is_nonneg() {
                    x
                } else if x.is_nonpos() {
                    x.neg()
                } else {
                    Interval::new(0.0, false, (-x.lo).max(x.hi), true)
                }
            }
            Func::Asin => Interval::closed(-FRAC_PI_2, FRAC_PI_2),
            Func::Acos => Interval::closed(0.0, PI),
            // Bounded for x ≥ 0 (cos and sinc of a real angle); cosh and sinh beyond.
            Func::CosSqrt if b(0).is_nonneg() => Interval::closed(-1.0, 1.0),
            Func::SincSqrt if b(0).is_nonneg() => Interval::closed(-0.22, 1.0),
            // atan(t)/t ∈ (0, 1] for t ≥ 0, over 1 + y ≥ 1.
            Func::Atan1pSqrt if b(0).is_nonneg() && b(1).is_nonneg() => {
                Interval::new(0.0, true, 1.0, false)
            }
            Func::Atan2 => {
                let y = b(0);
                if y.is_positive() {
                    Interval::open(0.0, PI)
                } else if y.is_negative() {
                    Interval::open(-PI, 0.0)
                } else {
                    Interval::new(-PI, true, PI, false)
                }
            }
            Func::Sign => Interval::closed(-1.0, 1.0),
            Func::Min | Func::Max => {
                let (x, y) = (b(0), b(1));
                if f == Func::Min {
                    Interval::new(x.lo.min(y.lo), true, x.hi.min(y.hi), false)
                } else {
                    Interval::new(x.lo.max(y.lo), false, x.hi.max(y.hi), true)
                }
            }
            f if f.is_comparison() => Interval::closed(0.0, 1.0),
            Func::Select => {
                let (x, y) = (b(1), b(2));
                Interval::new(x.lo.min(y.lo), false, x.hi.max(y.hi), false)
            }
            _ => Interval::real(),
        }
    }
}

/// Adds one assumption written as text: `NAME in (LO, HI)` (either end may be `[`/`]`
/// for closed), `NAME > E`, `NAME >= E`, `NAME < E`, `NAME <= E`, or a side relation
/// `LHS = RHS` such as `s^2 + x^2 + y^2 + z^2 = 1`. Ends are constant expressions (`-pi/2`).
///
/// ```
/// use pose_sym::{assume::{parse_assumption, Assumptions}, Expr};
/// let mut a = Assumptions::new();
/// parse_assumption("p in (-pi/2, pi/2)", &mut a).unwrap();
/// assert!(a.bound(&Expr::sym("p").cos()).is_positive());
/// assert!(parse_assumption("p in (1, 2", &mut a).is_err());
/// ```
pub fn parse_assumption(text: &str, into: &mut Assumptions) -> Result<(), String> {
    let t = text.trim();
    let constant = |src: &str| -> Result<Expr, String> {
        let x = read_scalar(src)?;
        if x.free_symbols().is_empty() {
            Ok(x)
        } else {
            Err(format!("'{}' must be a constant such as -pi/2", src.trim()))
        }
    };
    let name_ok = |n: &str| {
        !n.is_empty()
            && n.chars().all(|c| c.is_alphanumeric() || c == '_')
            && !n.starts_with(|c: char| c.is_ascii_digit())
    };
    if let Some((name, range)) = t.split_once(" in ") {
        let name = name.trim();
        if !name_ok(name) {
            return Err(format!("'{name}' is not a symbol name"));
        }
        let r = range.trim();
        let (open_lo, open_hi) = match (r.chars().next(), r.chars().last()) {
            (Some(a @ ('(' | '[')), Some(b @ (')' | ']'))) if r.len() >= 2 => (a == '(', b == ')'),
            _ => {
                return Err(format!(
                    "'{r}' is not an interval: write (lo, hi), [lo, hi], (lo, hi] or [lo, hi)"
                ))
            }
        };
        let inner = &r[1..r.len() - 1];
        let Some((lo, hi)) = inner.split_once(',') else {
            return Err(format!("'{r}' needs two ends separated by a comma"));
        };
        let (lo, hi) = (constant(lo)?, constant(hi)?);
        if !into.assume_interval(name, &lo, open_lo, &hi, open_hi) {
            return Err(format!("the ends of '{r}' are not numbers"));
        }
        return no_contradiction(into);
    }
    for op in [">=", "<=", ">", "<"] {
        if let Some((name, bound)) = t.split_once(op) {
            let name = name.trim();
            if !name_ok(name) {
                return Err(format!("'{name}' is not a symbol name"));
            }
            let b = constant(bound)?;
            let ok = match op {
                ">" => into.assume_lower(name, &b, true),
                ">=" => into.assume_lower(name, &b, false),
                "<" => into.assume_upper(name, &b, true),
                _ => into.assume_upper(name, &b, false),
            };
            return if ok {
                no_contradiction(into)
            } else {
                Err(format!("'{bound}' is not a number"))
            };
        }
    }
    let eq = t.replace("==", "=");
    if let Some((l, r)) = eq.split_once('=') {
        let side = read_scalar;
        into.assume_relation(side(l)?, side(r)?);
        return Ok(());
    }
    Err(format!(
        "cannot read the assumption '{t}': write 'x in (lo, hi)', 'x > 0' or an equation 'a = b'"
    ))
}

/// An error naming the symbol the assumptions leave without a value, if any.
fn no_contradiction(a: &Assumptions) -> Result<(), String> {
    match a.contradiction() {
        Some((n, i)) => Err(format!(
            "the assumptions on {n} leave no value ({}{}, {}{})",
            if i.lo_open { "(" } else { "[" },
            i.lo,
            i.hi,
            if i.hi_open { ")" } else { "]" }
        )),
        None => Ok(()),
    }
}

/// Reads one scalar expression of assumption text (`-pi/2`, `s^2 + x^2`): numbers are exact,
/// `pi` is π, any other name a symbol, and the operators and functions are the language's.
fn read_scalar(src: &str) -> Result<Expr, String> {
    use crate::lang::ast::{Ex, ExKind, Stmt, StmtKind};
    use crate::symbolic::{binary, call, SymValue};
    fn read(e: &Ex) -> Result<SymValue, String> {
        let m = |x: crate::symbolic::SymError| x.message;
        Ok(match &e.kind {
            ExKind::Num(t) => SymValue::Scalar(Expr::num(
                t.parse()
                    .map_err(|_| format!("the number {t} is too large to be exact"))?,
            )),
            ExKind::Ident(n) if n == "pi" => SymValue::Scalar(Expr::pi()),
            ExKind::Ident(n) => SymValue::Scalar(Expr::sym(n)),
            ExKind::Unary(crate::lang::ast::UnOp::Neg, x) => binary(
                crate::lang::ast::BinOp::Sub,
                &SymValue::Scalar(Expr::zero()),
                &read(x)?,
                e.span,
            )
            .map_err(m)?,
            ExKind::Unary(crate::lang::ast::UnOp::Plus, x) => read(x)?,
            ExKind::Binary(op, a, b) => binary(*op, &read(a)?, &read(b)?, e.span).map_err(m)?,
            ExKind::Call(f, args) => {
                let ExKind::Ident(name) = &f.kind else {
                    return Err("a function name is needed here".into());
                };
                let vals = args
                    .iter()
                    .map(|a| read(a).map(|v| (v, a.span)))
                    .collect::<Result<Vec<_>, _>>()?;
                call(name, &vals, e.span)
                    .map_err(m)?
                    .ok_or_else(|| format!("'{name}' cannot be used in an assumption"))?
            }
            _ => return Err("an assumption is made of numbers, names and operators".into()),
        })
    }
    let prog =
        crate::lang::parse(src).map_err(|e| format!("in '{}': {}", src.trim(), e.message))?;
    let [Stmt {
        kind: StmtKind::Expr(e),
        ..
    }] = prog.as_slice()
    else {
        return Err(format!("'{}' is not an expression", src.trim()));
    };
    match read(e)? {
        SymValue::Scalar(x) => Ok(x),
        _ => Err(format!("'{}' must be a scalar", src.trim())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn half_pi() -> Expr {
        Expr::pi() / Expr::int(2)
    }

    #[test]
    fn cos_on_open_half_circle_is_positive() {
        let mut a = Assumptions::new();
        a.assume_interval("p", &-half_pi(), true, &half_pi(), true);
        let c = a.bound(&Expr::sym("p").cos());
        assert!(c.is_positive(), "{c:?}");
        assert_eq!(c.hi, 1.0);
        // On the closed interval cos reaches 0: not strictly positive.
        let mut a = Assumptions::new();
        a.assume_interval("p", &-half_pi(), false, &half_pi(), false);
        assert!(!a.bound(&Expr::sym("p").cos()).is_positive());
        assert!(a.bound(&Expr::sym("p").cos()).is_nonneg());
    }

    #[test]
    fn sin_on_open_zero_pi_is_positive() {
        let mut a = Assumptions::new();
        a.assume_interval("b", &Expr::zero(), true, &Expr::pi(), true);
        assert!(a.bound(&Expr::sym("b").sin()).is_positive());
        assert!(!a.bound(&Expr::sym("b").cos()).is_positive());
    }

    #[test]
    fn products_and_squares() {
        let mut a = Assumptions::new();
        a.assume_positive("x");
        let x = Expr::sym("x");
        assert!(a.bound(&(&x * &x + Expr::one())).is_positive());
        assert!(a.bound(&(-&x)).is_negative());
        assert!(a.bound(&Expr::sym("y").powi(2)).is_nonneg());
        let inner = Interval::new(-PI, true, PI, false);
        let mut a = Assumptions::new();
        a.assume_interval("r", &-Expr::pi(), true, &Expr::pi(), false);
        assert!(a.bound(&Expr::sym("r")).within(&inner));
    }
}
