//! The polynomial normal form that decides trigonometric identities.
//!
//! An expression is mapped to a polynomial with rational coefficients over *atoms*: symbols,
//! π, `sin` and `cos` of base angles, and opaque calls (`sqrt`, `atan2`, …) whose arguments are
//! themselves in normal form. Sines and cosines of sums and integer multiples are expanded into
//! base angles (Eq. 2.4's entries become atoms), and the result is reduced by `sin²φ → 1 − cos²φ`
//! and by the declared side relations. The leading monomials of these rules are pairwise coprime,
//! so the reduced polynomial is canonical: two polynomial expressions in independent angles are
//! equal exactly when their normal forms are identical (design.md §2).
//!
//! Every operation is exact and checked; `None` means "too large to decide", never a wrong form.

use crate::expr::{Expr, Func, Node, Symbol};
use crate::rational::Rat;
use std::collections::BTreeMap;
use std::sync::Arc;

/// A base angle `base / den`: a monomial (the empty monomial for a plain number) over a
/// positive integer denominator, so `sin(theta/2)` and `sin(theta)` can share one base.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Angle {
    /// The monomial the angle is a multiple of.
    pub base: Mono,
    /// The denominator of the base angle.
    pub den: i64,
}

/// An indeterminate of the normal form.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Atom {
    /// A real symbol.
    Sym(Symbol),
    /// π outside a trigonometric argument.
    Pi,
    /// The sine of a base angle.
    Sin(Angle),
    /// The cosine of a base angle.
    Cos(Angle),
    /// An opaque call over normal-form arguments.
    Fun(Func, Hashed<Vec<Poly>>),
    /// `1/p` for a polynomial with more than one term.
    Recip(Hashed<Poly>),
}

/// A shared value with its hash computed once.
///
/// Opaque atoms nest normal forms inside normal forms (`tan(cos(tan(u)))` holds the sine and
/// cosine of each level twice), so a structural hash of the outer form would walk the whole
/// tree every time it is looked up: exponential in the nesting. The hash is computed once,
/// from the children's cached hashes; equality and order stay structural (the order decides
/// the normal form, so it must not depend on addresses), with a shortcut for one allocation.
#[derive(Clone, Debug)]
pub struct Hashed<T> {
    hash: u64,
    value: Arc<T>,
}

/// The values [`Hashed`] shares, per thread: equal values made on one thread are one
/// allocation, so comparing them is a pointer comparison however deep they nest.
pub trait Interned: std::hash::Hash + Eq + Sized + 'static {
    /// Runs `f` on this type's table (hash → the live values with that hash).
    fn with_table<R>(f: impl FnOnce(&mut InternTable<Self>) -> R) -> R;
}

/// The table behind [`Interned`].
pub type InternTable<T> = crate::fxhash::FxHashMap<u64, Vec<std::sync::Weak<T>>>;

thread_local! {
    static POLYS: std::cell::RefCell<InternTable<Poly>> = Default::default();
    static ARGS: std::cell::RefCell<InternTable<Vec<Poly>>> = Default::default();
    static ATOMS: std::cell::RefCell<InternTable<Atom>> = Default::default();
}

impl Interned for Atom {
    fn with_table<R>(f: impl FnOnce(&mut InternTable<Self>) -> R) -> R {
        ATOMS.with(|t| f(&mut t.borrow_mut()))
    }
}

impl Interned for Poly {
    fn with_table<R>(f: impl FnOnce(&mut InternTable<Self>) -> R) -> R {
        POLYS.with(|t| f(&mut t.borrow_mut()))
    }
}

impl Interned for Vec<Poly> {
    fn with_table<R>(f: impl FnOnce(&mut InternTable<Self>) -> R) -> R {
        ARGS.with(|t| f(&mut t.borrow_mut()))
    }
}

impl<T: Interned> Hashed<T> {
    /// Wraps `value`, hashing it once (from its children's cached hashes) and sharing the
    /// allocation of an equal value made before on this thread.
    pub fn new(value: T) -> Hashed<T> {
        use std::hash::Hasher;
        let mut h = crate::fxhash::FxHasher::default();
        value.hash(&mut h);
        let hash = h.finish();
        let value = T::with_table(|table| {
            let bucket = table.entry(hash).or_default();
            bucket.retain(|w| w.strong_count() > 0);
            if let Some(v) = bucket
                .iter()
                .filter_map(std::sync::Weak::upgrade)
                .find(|v| **v == value)
            {
                return v;
            }
            let v = Arc::new(value);
            bucket.push(Arc::downgrade(&v));
            // Now and then drop the hashes whose values have all gone.
            if table.len() >= 1024 && table.len().is_power_of_two() {
                table.retain(|_, b| b.iter().any(|w| w.strong_count() > 0));
            }
            v
        });
        Hashed { hash, value }
    }
}

impl<T> Hashed<T> {
    /// Whether the two share one allocation (for interned values: whether they are equal).
    pub fn same(&self, o: &Self) -> bool {
        Arc::ptr_eq(&self.value, &o.value)
    }
}

impl<T> std::ops::Deref for Hashed<T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.value
    }
}

impl<T: PartialEq> PartialEq for Hashed<T> {
    fn eq(&self, o: &Self) -> bool {
        Arc::ptr_eq(&self.value, &o.value) || (self.hash == o.hash && *self.value == *o.value)
    }
}

impl<T: Eq> Eq for Hashed<T> {}

impl<T: std::hash::Hash> std::hash::Hash for Hashed<T> {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        h.write_u64(self.hash);
    }
}

impl<T: Ord> PartialOrd for Hashed<T> {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

impl<T: Ord> Ord for Hashed<T> {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        if Arc::ptr_eq(&self.value, &o.value) {
            return std::cmp::Ordering::Equal;
        }
        // A structural comparison walks both (exponentially in depth where they share
        // parts): each step is work.
        crate::budget::charge(1);
        self.value.cmp(&o.value)
    }
}

/// An atom shared per thread: equal atoms are one allocation, so a monomial's equality and
/// hash take its atoms' pointers and cached hashes rather than walking them (nested sines
/// share their inner atoms, and a walk as a tree is exponential in the nesting).
pub type AtomRef = Hashed<Atom>;

/// A monomial: atoms with non-zero integer exponents, sorted by atom.
#[derive(Clone, PartialEq, Eq, Hash, Debug, Default)]
pub struct Mono(pub Vec<(AtomRef, i32)>);

/// The derived order (atoms, then exponents, lexicographically), with a shortcut for one
/// allocation; each comparison of two nested atoms (a sine, a call, a reciprocal) is drawn
/// from the work budget, since nesting makes the walk exponentially deep.
impl Ord for Mono {
    fn cmp(&self, o: &Mono) -> std::cmp::Ordering {
        for ((a, ka), (b, kb)) in self.0.iter().zip(&o.0) {
            let c = if a.same(b) {
                std::cmp::Ordering::Equal
            } else {
                if !matches!(**a, Atom::Sym(_) | Atom::Pi)
                    && !matches!(**b, Atom::Sym(_) | Atom::Pi)
                {
                    crate::budget::charge(1);
                }
                a.value.cmp(&b.value)
            };
            let c = c.then(ka.cmp(kb));
            if c != std::cmp::Ordering::Equal {
                return c;
            }
        }
        self.0.len().cmp(&o.0.len())
    }
}

impl PartialOrd for Mono {
    fn partial_cmp(&self, o: &Mono) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

/// A polynomial: monomials with non-zero rational coefficients.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug, Default)]
pub struct Poly(pub BTreeMap<Mono, Rat>);

/// How deeply opaque calls may nest inside a normal form.
pub const MAX_ATOM_DEPTH: usize = 8;

impl Poly {
    /// How deeply opaque calls and reciprocals nest in it, counted up to `cap`.
    pub fn atom_depth(&self, cap: usize) -> usize {
        self.atom_depth_in(cap, &mut crate::fxhash::FxHashMap::default())
    }

    /// [`Poly::atom_depth`], each atom's depth (by its shared allocation and the cap) found
    /// once: the atoms of nested forms are shared, and a walk without the memo is
    /// exponential in their nesting.
    fn atom_depth_in(
        &self,
        cap: usize,
        memo: &mut crate::fxhash::FxHashMap<(*const Atom, usize), usize>,
    ) -> usize {
        if cap == 0 {
            return 0;
        }
        let mut d = 0;
        for m in self.0.keys() {
            for (a, _) in &m.0 {
                let key = (&**a as *const Atom, cap);
                let inner = match memo.get(&key) {
                    Some(&v) => v,
                    None => {
                        crate::budget::charge(1);
                        let v = match &**a {
                            Atom::Fun(_, args) => {
                                let mut deepest = 0;
                                for p in args.iter() {
                                    deepest = deepest.max(p.atom_depth_in(cap - 1, memo));
                                }
                                1 + deepest
                            }
                            Atom::Recip(p) => 1 + p.atom_depth_in(cap - 1, memo),
                            _ => 0,
                        };
                        memo.insert(key, v);
                        v
                    }
                };
                d = d.max(inner);
                if d >= cap {
                    return cap;
                }
            }
        }
        d
    }
}

impl Mono {
    /// The monomial `1`.
    pub fn one() -> Mono {
        Mono(Vec::new())
    }

    /// Whether this is `1`.
    pub fn is_one(&self) -> bool {
        self.0.is_empty()
    }

    fn atom(a: AtomRef) -> Mono {
        Mono(vec![(a, 1)])
    }

    /// The product of two monomials.
    pub fn mul(&self, o: &Mono) -> Option<Mono> {
        let (mut i, mut j) = (0, 0);
        let mut out = Vec::with_capacity(self.0.len() + o.0.len());
        while i < self.0.len() || j < o.0.len() {
            let take_left = j >= o.0.len() || (i < self.0.len() && self.0[i].0 < o.0[j].0);
            let take_right = i >= self.0.len() || (j < o.0.len() && o.0[j].0 < self.0[i].0);
            if take_left {
                out.push(self.0[i].clone());
                i += 1;
            } else if take_right {
                out.push(o.0[j].clone());
                j += 1;
            } else {
                let e = self.0[i].1.checked_add(o.0[j].1)?;
                if e != 0 {
                    out.push((self.0[i].0.clone(), e));
                }
                i += 1;
                j += 1;
            }
        }
        Some(Mono(out))
    }

    /// The total degree (sum of exponents).
    pub fn degree(&self) -> i64 {
        self.0.iter().map(|(_, e)| *e as i64).sum()
    }

    fn exp_of(&self, a: &Atom) -> i32 {
        self.0
            .iter()
            .find(|(b, _)| **b == *a)
            .map_or(0, |(_, e)| *e)
    }

    /// `self / d` when `d` divides `self` with non-negative exponents throughout.
    fn divide(&self, d: &Mono) -> Option<Mono> {
        for (a, e) in &d.0 {
            let have = self.exp_of(a);
            if *e <= 0 || have < *e {
                return None;
            }
        }
        let inv = Mono(d.0.iter().map(|(a, e)| (a.clone(), -e)).collect());
        self.mul(&inv)
    }
}

impl Poly {
    /// The zero polynomial.
    pub fn zero() -> Poly {
        Poly(BTreeMap::new())
    }

    /// A constant.
    pub fn constant(r: Rat) -> Poly {
        let mut m = BTreeMap::new();
        if !r.is_zero() {
            m.insert(Mono::one(), r);
        }
        Poly(m)
    }

    /// A single atom.
    pub fn atom(a: Atom) -> Poly {
        Poly(BTreeMap::from([(Mono::atom(Hashed::new(a)), Rat::ONE)]))
    }

    fn mono(m: Mono, c: Rat) -> Poly {
        let mut p = BTreeMap::new();
        if !c.is_zero() {
            p.insert(m, c);
        }
        Poly(p)
    }

    /// The constant value, if it is one.
    pub fn as_const(&self) -> Option<Rat> {
        match self.0.len() {
            0 => Some(Rat::ZERO),
            1 => {
                let (m, c) = self.0.iter().next()?;
                m.is_one().then_some(*c)
            }
            _ => None,
        }
    }

    /// Whether it is zero.
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }

    /// Number of terms.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Its size counting each term's atoms: what an operation on it costs (long monomials —
    /// the expansion of `sin` of a sum of many symbols — cost more per term to compare).
    pub fn weight(&self) -> usize {
        self.0.keys().map(|m| 1 + m.0.len()).sum()
    }

    /// Whether it has no terms (is zero).
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Adds the term `c·m` in place.
    pub(crate) fn add_term(&mut self, m: Mono, c: Rat) -> Option<()> {
        if c.is_zero() {
            return Some(());
        }
        match self.0.get_mut(&m) {
            Some(v) => {
                let s = v.checked_add(c)?;
                if s.is_zero() {
                    self.0.remove(&m);
                } else {
                    *v = s;
                }
            }
            None => {
                self.0.insert(m, c);
            }
        }
        Some(())
    }

    /// `self + o`.
    pub fn add(&self, o: &Poly) -> Option<Poly> {
        let mut r = self.clone();
        for (m, c) in &o.0 {
            r.add_term(m.clone(), *c)?;
        }
        Some(r)
    }

    /// `c · self`.
    pub fn scale(&self, c: Rat) -> Option<Poly> {
        if c.is_zero() {
            return Some(Poly::zero());
        }
        let mut r = BTreeMap::new();
        for (m, v) in &self.0 {
            r.insert(m.clone(), v.checked_mul(c)?);
        }
        Some(Poly(r))
    }

    /// `self − o`.
    pub fn sub(&self, o: &Poly) -> Option<Poly> {
        self.add(&o.scale(Rat::MINUS_ONE)?)
    }

    /// `self · o` without reduction.
    pub fn mul_raw(&self, o: &Poly) -> Option<Poly> {
        let mut r = Poly::zero();
        for (m1, c1) in &self.0 {
            for (m2, c2) in &o.0 {
                r.add_term(m1.mul(m2)?, c1.checked_mul(*c2)?)?;
            }
        }
        Some(r)
    }

    /// Splits into (primitive part, leading coefficient): the primitive part has coefficient 1
    /// on its first monomial, so constant multiples share one primitive part.
    pub fn primitive(&self) -> Option<(Poly, Rat)> {
        let (_, lc) = self.0.iter().next()?;
        let lc = *lc;
        Some((self.scale(Rat::ONE.checked_div(lc)?)?, lc))
    }

    /// The atoms it mentions (sorted, deduplicated).
    pub fn atoms(&self) -> Vec<AtomRef> {
        let mut v: Vec<AtomRef> = self
            .0
            .keys()
            .flat_map(|m| m.0.iter().map(|(a, _)| a.clone()))
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// The maximum total degree of its monomials.
    pub fn degree(&self) -> i64 {
        self.0.keys().map(Mono::degree).max().unwrap_or(0)
    }
}

/// A side relation `lead = tail` used as a rewrite from its leading monomial.
#[derive(Clone, Debug)]
struct Relation {
    lead: Mono,
    tail: Poly,
}

/// The context of one simplification: base-angle denominators, side relations and the work
/// budget.
///
/// Work is counted in atom operations: a product of `m` and `n` terms costs the atoms of the
/// `m·n` terms it builds, a sum the atoms of the terms it adds, a reduction step those it
/// brings in (see [`Poly::weight`]). Once the budget is spent every further normal form is
/// `None` (too large to compute), so a caller stops deterministically —
/// the same input spends the same work on every machine.
#[derive(Clone, Debug)]
pub struct Ctx {
    den: BTreeMap<Mono, i64>,
    relations: Vec<Relation>,
    /// Set when a reduction was abandoned for size or the budget ran out.
    pub gave_up: std::cell::Cell<bool>,
    work: std::cell::Cell<u64>,
    budget: u64,
}

impl Default for Ctx {
    fn default() -> Ctx {
        Ctx {
            den: BTreeMap::new(),
            relations: Vec::new(),
            gave_up: std::cell::Cell::new(false),
            work: std::cell::Cell::new(0),
            budget: u64::MAX,
        }
    }
}

const MAX_MULTIPLE: i64 = 16;
const MAX_REDUCTION_STEPS: usize = 200_000;

fn lcm(a: i64, b: i64) -> Option<i64> {
    let (mut x, mut y) = (a, b);
    while y != 0 {
        let t = x % y;
        x = y;
        y = t;
    }
    (a / x).checked_mul(b)
}

impl Ctx {
    /// A context for expressions `exprs`: every base monomial of a trigonometric argument gets
    /// the least common denominator of its coefficients, so `sin(t/2)` and `sin(t)` expand over
    /// the one base angle `t/2`.
    pub fn for_exprs<'a>(exprs: impl IntoIterator<Item = &'a Expr>) -> Ctx {
        let plain = Ctx::default();
        let mut den: BTreeMap<Mono, i64> = BTreeMap::new();
        for e in exprs {
            e.visit(&mut |x| {
                if let Node::Call(Func::Sin | Func::Cos | Func::Tan, a) = x.node() {
                    if let Some(p) = plain.nf(&a[0]) {
                        for (m, c) in &p.0 {
                            let d = den.entry(m.clone()).or_insert(1);
                            if let Ok(cd) = i64::try_from(c.denom()) {
                                *d = lcm(*d, cd).unwrap_or(*d);
                            }
                        }
                    }
                }
            });
        }
        Ctx {
            den,
            ..Ctx::default()
        }
    }

    /// Adds the side relation `lhs = rhs`. Its rewrite runs from the highest-degree monomial
    /// (the alphabetically first among equals), so with `s^2 + x^2 + y^2 + z^2 = 1` every `s^2`
    /// becomes `1 - x^2 - y^2 - z^2`. Returns false if the relation is trivial or too large.
    pub fn add_relation(&mut self, lhs: &Expr, rhs: &Expr) -> bool {
        let Some(p) = self.nf(lhs).zip(self.nf(rhs)).and_then(|(a, b)| a.sub(&b)) else {
            return false;
        };
        let Some(maxdeg) = p.0.keys().map(Mono::degree).max() else {
            return false;
        };
        if maxdeg <= 0 {
            return false;
        }
        let Some((lead, lc)) =
            p.0.iter()
                .find(|(m, _)| m.degree() == maxdeg)
                .map(|(m, c)| (m.clone(), *c))
        else {
            return false;
        };
        let Some(tail) = Poly::mono(lead.clone(), lc)
            .sub(&p)
            .and_then(|t| t.scale(Rat::ONE.checked_div(lc)?))
        else {
            return false;
        };
        self.relations.push(Relation { lead, tail });
        true
    }

    /// The same context with a work budget (see [`Ctx`]).
    pub fn with_budget(mut self, budget: u64) -> Ctx {
        self.budget = budget;
        self
    }

    /// The work spent so far.
    pub fn work(&self) -> u64 {
        self.work.get()
    }

    /// Whether the budget is spent.
    pub fn exhausted(&self) -> bool {
        self.work.get() > self.budget
    }

    /// Spends `n` units of work; `None` once the budget is spent. The units are drawn from
    /// the task's [`crate::budget`] too, so that the many contexts of one statement cannot
    /// together run without bound.
    pub(crate) fn charge(&self, n: usize) -> Option<()> {
        crate::budget::charge(n as u64);
        let w = self.work.get().saturating_add(n as u64);
        self.work.set(w);
        if w > self.budget {
            self.gave_up.set(true);
            return None;
        }
        Some(())
    }

    /// The base angles found in the input: (monomial, denominator), in a fixed order.
    pub fn bases(&self) -> impl Iterator<Item = (&Mono, i64)> {
        self.den.iter().map(|(m, d)| (m, *d))
    }

    fn den_of(&self, m: &Mono, k: Rat) -> Option<i64> {
        match self.den.get(m) {
            Some(d) if k.checked_mul(Rat::int(*d)).is_some_and(Rat::is_integer) => Some(*d),
            _ => i64::try_from(k.denom()).ok(),
        }
    }

    /// Reduces by `sin² → 1 − cos²` and the side relations until nothing applies.
    ///
    /// One pass over a work list of pending terms (smallest monomial first, like terms merged
    /// as they arrive), so the cost is linear in the terms produced, not in steps × size.
    pub fn reduce(&self, p: Poly) -> Option<Poly> {
        if !p.0.keys().any(|m| self.reducible(m)) {
            return Some(p);
        }
        let mut pending = p;
        let mut out = Poly::zero();
        let mut steps = 0;
        while let Some((m, c)) = pending.0.pop_first() {
            match self.reduction_of(&m) {
                None => out.add_term(m, c)?,
                Some(repl) => {
                    steps += 1;
                    if steps > MAX_REDUCTION_STEPS {
                        self.gave_up.set(true);
                        return None;
                    }
                    self.charge(repl.weight() + 1)?;
                    for (m2, c2) in repl.0 {
                        pending.add_term(m2, c2.checked_mul(c)?)?;
                    }
                }
            }
        }
        Some(out)
    }

    /// Whether a rule applies to a monomial (what [`Ctx::reduction_of`] would rewrite).
    fn reducible(&self, m: &Mono) -> bool {
        m.0.iter()
            .any(|(a, e)| matches!(**a, Atom::Sin(_)) && *e >= 2)
            || self.relations.iter().any(|r| m.divide(&r.lead).is_some())
    }

    /// What one monomial rewrites to, if any rule applies.
    fn reduction_of(&self, m: &Mono) -> Option<Poly> {
        for (a, e) in &m.0 {
            if let (Atom::Sin(ang), true) = (&**a, *e >= 2) {
                let s2 = Mono(vec![(a.clone(), 2)]);
                let rest = m.divide(&s2)?;
                let cos = Hashed::new(Atom::Cos(ang.clone()));
                // s² → 1 − c²
                let repl =
                    Poly::constant(Rat::ONE).sub(&Poly::mono(Mono(vec![(cos, 2)]), Rat::ONE));
                return repl?.mul_raw(&Poly::mono(rest, Rat::ONE));
            }
        }
        for r in &self.relations {
            if let Some(q) = m.divide(&r.lead) {
                return r.tail.mul_raw(&Poly::mono(q, Rat::ONE));
            }
        }
        None
    }

    /// `a · b`, reduced.
    pub fn mul(&self, a: &Poly, b: &Poly) -> Option<Poly> {
        // Every product term is built from a term of each: a's atoms b.len() times, b's
        // a.len() times.
        self.charge(
            a.weight()
                .saturating_mul(b.len())
                .saturating_add(b.weight().saturating_mul(a.len())),
        )?;
        self.reduce(a.mul_raw(b)?)
    }

    /// `p^k` for an integer `k`; a negative power of a polynomial with several terms becomes
    /// a power of a `Recip` atom.
    pub fn pow(&self, p: &Poly, k: i32) -> Option<Poly> {
        if k >= 0 {
            let mut acc = Poly::constant(Rat::ONE);
            for _ in 0..k {
                acc = self.mul(&acc, p)?;
            }
            return Some(acc);
        }
        if let Some(c) = p.as_const() {
            return Some(Poly::constant(c.checked_pow(k)?));
        }
        if p.len() == 1 {
            let (m, c) = p.0.iter().next()?;
            let inv = Mono(m.0.iter().map(|(a, e)| (a.clone(), -e)).collect());
            let one = Poly::mono(inv, Rat::ONE.checked_div(*c)?);
            return self.pow(&one, -k);
        }
        let (prim, lc) = p.primitive()?;
        let r = Poly::mono(
            Mono(vec![(Hashed::new(Atom::Recip(Hashed::new(prim))), -k)]),
            lc.checked_pow(k)?,
        );
        self.reduce(r)
    }

    /// `(sin n·x, cos n·x)` for a base angle `x` and an integer `n`.
    fn multiple(&self, ang: &Angle, n: i64) -> Option<(Poly, Poly)> {
        let s = Poly::atom(Atom::Sin(ang.clone()));
        let c = Poly::atom(Atom::Cos(ang.clone()));
        let (mut sn, mut cn) = (Poly::zero(), Poly::constant(Rat::ONE));
        for _ in 0..n.unsigned_abs() {
            let s2 = self.mul(&sn, &c)?.add(&self.mul(&cn, &s)?)?;
            let c2 = self.mul(&cn, &c)?.sub(&self.mul(&sn, &s)?)?;
            sn = s2;
            cn = c2;
        }
        if n < 0 {
            sn = sn.scale(Rat::MINUS_ONE)?;
        }
        Some((sn, cn))
    }

    /// `(sin a, cos a)` expanded into base angles, or `None` when the argument has a multiple
    /// too large to expand.
    pub fn trig(&self, arg: &Poly) -> Option<(Poly, Poly)> {
        let mut acc = (Poly::zero(), Poly::constant(Rat::ONE));
        let pi_mono = Mono::atom(Hashed::new(Atom::Pi));
        let mut pi_coeff = Rat::ZERO;
        for (m, k) in &arg.0 {
            let part = if *m == pi_mono {
                pi_coeff = *k;
                continue;
            } else {
                let d = self.den_of(m, *k)?;
                let n = k.checked_mul(Rat::int(d))?.to_i64()?;
                if n.abs() > MAX_MULTIPLE {
                    return None;
                }
                self.multiple(
                    &Angle {
                        base: m.clone(),
                        den: d,
                    },
                    n,
                )?
            };
            acc = self.angle_sum(&acc, &part)?;
        }
        let r = pi_coeff.rem_euclid(Rat::int(2))?;
        let twice = r.checked_mul(Rat::int(2))?;
        let part = if twice.is_integer() {
            let (s, c) = [(0, 1), (1, 0), (0, -1), (-1, 0)][twice.numer() as usize];
            (Poly::constant(Rat::int(s)), Poly::constant(Rat::int(c)))
        } else {
            let ang = Angle {
                base: pi_mono,
                den: i64::try_from(r.denom()).ok()?,
            };
            self.multiple(&ang, i64::try_from(r.numer()).ok()?)?
        };
        self.angle_sum(&acc, &part)
    }

    fn angle_sum(&self, a: &(Poly, Poly), b: &(Poly, Poly)) -> Option<(Poly, Poly)> {
        let s = self.mul(&a.0, &b.1)?.add(&self.mul(&a.1, &b.0)?)?;
        let c = self.mul(&a.1, &b.1)?.sub(&self.mul(&a.0, &b.0)?)?;
        Some((s, c))
    }

    /// The normal form of a call over normal-form arguments.
    pub fn call(&self, f: Func, args: &[&Poly]) -> Option<Poly> {
        let consts: Option<Vec<Rat>> = args.iter().map(|a| a.as_const()).collect();
        if let Some(cs) = &consts {
            let folded = Expr::call(f, cs.iter().map(|c| Expr::num(*c)).collect());
            if let Some(v) = folded.as_num() {
                return Some(Poly::constant(v));
            }
        }
        let opaque = || {
            // Opaque calls nest in the normal form; past a depth comparing them costs more
            // than it finds (sqrt(abs(x)^2) nested abs without end), so the normal form of a
            // call that deep is not computed.
            if args
                .iter()
                .any(|a| a.atom_depth(MAX_ATOM_DEPTH) >= MAX_ATOM_DEPTH)
            {
                return None;
            }
            Some(Poly::atom(Atom::Fun(
                f,
                Hashed::new(args.iter().map(|a| (*a).clone()).collect()),
            )))
        };
        match f {
            Func::Sin | Func::Cos | Func::Tan => {
                let Some((s, c)) = self.trig(args[0]) else {
                    return opaque();
                };
                match f {
                    Func::Sin => Some(s),
                    Func::Cos => Some(c),
                    _ => self.mul(&s, &self.pow(&c, -1)?),
                }
            }
            _ => opaque(),
        }
    }

    /// The normal form of an expression, or `None` if it is too large to compute.
    ///
    /// ```
    /// use pose_sym::{poly::Ctx, Expr};
    /// let t = Expr::sym("t");
    /// let ctx = Ctx::default();
    /// let lhs = (Expr::int(2) * &t).cos();
    /// let rhs = t.cos().powi(2) - t.sin().powi(2);
    /// assert_eq!(ctx.nf(&lhs), ctx.nf(&rhs));
    /// ```
    pub fn nf(&self, e: &Expr) -> Option<Poly> {
        let mut memo = crate::fxhash::FxHashMap::default();
        self.nf_memo(e, &mut memo)
    }

    fn nf_memo(
        &self,
        e: &Expr,
        memo: &mut crate::fxhash::FxHashMap<Expr, Option<Poly>>,
    ) -> Option<Poly> {
        if let Some(v) = memo.get(e) {
            return v.clone();
        }
        let mut kids = Vec::new();
        for c in e.children() {
            kids.push(self.nf_memo(&c, memo)?);
        }
        let refs: Vec<&Poly> = kids.iter().collect();
        let v = self.nf_node(e.node(), &refs);
        memo.insert(e.clone(), v.clone());
        v
    }

    /// The normal form of one node given its children's normal forms.
    pub fn nf_node(&self, node: &Node, kids: &[&Poly]) -> Option<Poly> {
        self.nf_op(&Op::of(node), kids)
    }

    /// The normal form of an operator applied to normal-form operands.
    pub fn nf_op(&self, op: &Op, kids: &[&Poly]) -> Option<Poly> {
        match op {
            Op::Num(r) => Some(Poly::constant(*r)),
            Op::Pi => Some(Poly::atom(Atom::Pi)),
            Op::Sym(s) => self.reduce(Poly::atom(Atom::Sym(s.clone()))),
            Op::Add => {
                self.charge(kids.iter().map(|k| k.weight()).sum())?;
                let mut acc = Poly::zero();
                for k in kids {
                    for (m, c) in &k.0 {
                        acc.add_term(m.clone(), *c)?;
                    }
                }
                Some(acc)
            }
            Op::Mul => {
                let mut acc = Poly::constant(Rat::ONE);
                for k in kids {
                    acc = self.mul(&acc, k)?;
                }
                Some(acc)
            }
            Op::Pow(k) => self.pow(kids[0], *k),
            Op::Call(f) => self.call(*f, kids),
        }
    }
}

/// An operator without its operands: what the normal form of a node depends on besides its
/// children (shared by expressions and e-graph nodes).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Op {
    /// A constant.
    Num(Rat),
    /// π.
    Pi,
    /// A symbol.
    Sym(Symbol),
    /// A sum.
    Add,
    /// A product.
    Mul,
    /// An integer power.
    Pow(i32),
    /// A call.
    Call(Func),
}

impl Op {
    /// The operator of an expression node.
    pub fn of(node: &Node) -> Op {
        match node {
            Node::Num(r) => Op::Num(*r),
            Node::Pi => Op::Pi,
            Node::Sym(s) => Op::Sym(s.clone()),
            Node::Add(_) => Op::Add,
            Node::Mul(_) => Op::Mul,
            Node::Pow(_, k) => Op::Pow(*k),
            Node::Call(f, _) => Op::Call(*f),
        }
    }
}

/// Renders an atom as an expression.
pub fn atom_expr(a: &Atom) -> Expr {
    atom_expr_in(a, &mut Default::default())
}

/// Rendered opaque atoms, by the address of their shared payload and the function applied
/// to it: nested normal forms share their inner atoms, so rendering each once keeps the work
/// linear in the shared form. (Calls share an argument list — `asin(x)` and `acos(x)` hold
/// the same `[x]` — so the function is part of the key.)
type RenderMemo = crate::fxhash::FxHashMap<(usize, Option<Func>), Expr>;

fn atom_expr_in(a: &Atom, memo: &mut RenderMemo) -> Expr {
    let key = match a {
        Atom::Fun(f, args) => (Arc::as_ptr(&args.value) as *const () as usize, Some(*f)),
        Atom::Recip(p) => (Arc::as_ptr(&p.value) as *const () as usize, None),
        _ => (0, None),
    };
    if let Some(e) = memo.get(&key).filter(|_| key.0 != 0) {
        return e.clone();
    }
    let e = match a {
        Atom::Sym(s) => Expr::symbol(s),
        Atom::Pi => Expr::pi(),
        Atom::Sin(ang) => angle_expr_in(ang, memo).sin(),
        Atom::Cos(ang) => angle_expr_in(ang, memo).cos(),
        Atom::Fun(f, args) => Expr::call(*f, args.iter().map(|p| poly_expr_in(p, memo)).collect()),
        Atom::Recip(p) => poly_expr_in(p, memo).recip(),
    };
    if key.0 != 0 {
        memo.insert(key, e.clone());
    }
    e
}

/// The base angle `base/den` as an expression.
pub fn angle_expr(ang: &Angle) -> Expr {
    angle_expr_in(ang, &mut Default::default())
}

fn angle_expr_in(ang: &Angle, memo: &mut RenderMemo) -> Expr {
    mono_expr(&ang.base, memo) * Expr::frac(1, ang.den)
}

fn mono_expr(m: &Mono, memo: &mut RenderMemo) -> Expr {
    Expr::mul(
        m.0.iter()
            .map(|(a, e)| atom_expr_in(a, memo).powi(*e))
            .collect(),
    )
}

/// Renders a normal form as an (expanded) expression.
pub fn poly_expr(p: &Poly) -> Expr {
    poly_expr_in(p, &mut Default::default())
}

fn poly_expr_in(p: &Poly, memo: &mut RenderMemo) -> Expr {
    Expr::add(
        p.0.iter()
            .map(|(m, c)| Expr::num(*c) * mono_expr(m, memo))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t() -> Expr {
        Expr::sym("t")
    }

    #[test]
    fn multiple_and_sum_angles_expand() {
        let ctx = Ctx::default();
        let a = Expr::sym("a");
        let b = Expr::sym("b");
        let lhs = (&a + &b).sin();
        let rhs = a.sin() * b.cos() + a.cos() * b.sin();
        assert_eq!(ctx.nf(&lhs), ctx.nf(&rhs));
        let three = (Expr::int(3) * t()).sin();
        let expanded = Expr::int(3) * t().sin() - Expr::int(4) * t().sin().powi(3);
        assert_eq!(ctx.nf(&three), ctx.nf(&expanded));
    }

    #[test]
    fn half_angles_share_a_base() {
        let exprs = [t().sin(), (t() / Expr::int(2)).sin()];
        let ctx = Ctx::for_exprs(exprs.iter());
        let double = Expr::int(2) * (t() / Expr::int(2)).sin() * (t() / Expr::int(2)).cos();
        assert_eq!(ctx.nf(&t().sin()), ctx.nf(&double));
    }

    #[test]
    fn pi_shifts_are_exact() {
        let ctx = Ctx::default();
        let e = (t() + Expr::pi() / Expr::int(2)).sin();
        assert_eq!(ctx.nf(&e), ctx.nf(&t().cos()));
        let e = (t() - Expr::pi()).cos();
        assert_eq!(ctx.nf(&e), ctx.nf(&-t().cos()));
    }

    #[test]
    fn side_relation_reduces() {
        let mut ctx = Ctx::default();
        let [s, x, y, z] = ["s", "x", "y", "z"].map(Expr::sym);
        let norm = s.powi(2) + x.powi(2) + y.powi(2) + z.powi(2);
        assert!(ctx.add_relation(&norm, &Expr::one()));
        assert_eq!(ctx.nf(&norm).unwrap().as_const(), Some(Rat::ONE));
        assert_eq!(
            ctx.nf(&(s.powi(4))),
            ctx.nf(&(Expr::one() - x.powi(2) - y.powi(2) - z.powi(2)).powi(2))
        );
    }

    #[test]
    fn tan_is_sin_over_cos() {
        let ctx = Ctx::default();
        let lhs = t().tan() * t().cos();
        assert_eq!(ctx.nf(&lhs), ctx.nf(&t().sin()));
    }
}
