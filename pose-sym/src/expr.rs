//! Hash-consed symbolic expressions.
//!
//! Every [`Expr`] is interned: structurally equal expressions are the same allocation, so
//! equality and hashing are O(1) pointer operations and shared subtrees are stored once.
//! The constructors canonicalise as they build (sums and products are flattened, sorted by a
//! name-based order, like terms and like powers are collected, exact constants folded), so two
//! inputs that differ only by term order or association are the same `Expr`.

use crate::fxhash::FxHashMap;
use crate::rational::Rat;
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::hash::{Hash, Hasher};
use std::sync::{Arc, Mutex, OnceLock, Weak};

/// A named real symbol such as `theta`.
///
/// ```
/// use pose_sym::Symbol;
/// assert_eq!(Symbol::new("theta").name(), "theta");
/// ```
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Symbol(Arc<str>);

impl Symbol {
    /// The symbol called `name`.
    pub fn new(name: &str) -> Symbol {
        Symbol(Arc::from(name))
    }

    /// Its name.
    pub fn name(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// The functions an expression can call. Comparisons evaluate to 1 (true) or 0 (false).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Func {
    /// Square root (principal, of a non-negative argument).
    Sqrt,
    /// Sine.
    Sin,
    /// Cosine.
    Cos,
    /// Tangent.
    Tan,
    /// Inverse sine, in [−π/2, π/2].
    Asin,
    /// Inverse cosine, in [0, π].
    Acos,
    /// Four-quadrant inverse tangent `atan2(y, x)`, in (−π, π].
    Atan2,
    /// `cos_sqrt(x)` = cos √x (cosh √−x for x < 0): an entire function of x, so the
    /// exponentials' cos(θ/2) is `cos_sqrt(θ²/4)` with no square root and no branch at θ = 0
    /// (Stumpff's c₀).
    CosSqrt,
    /// `sinc_sqrt(x)` = sin √x / √x (sinh √−x / √−x for x < 0, 1 at 0): entire, so the
    /// exponentials' sin(θ/2)/θ is `sinc_sqrt(θ²/4)/2` (Stumpff's c₁).
    SincSqrt,
    /// `atan1p_sqrt(x, y)` = atan(√x / (1 + y)) / √x (atanh(√−x / (1 + y)) / √−x for x < 0,
    /// 1/(1 + y) at x = 0): analytic in x at 0, so a unit quaternion's logarithm is
    /// ω = 4·`atan1p_sqrt(|v|², s)`·v for s ≥ 0 — the half-angle tan(θ/4) = |v|/(1 + s), with
    /// no square root, no branch at θ = 0 and one division (eq. 2.22's θ from q).
    Atan1pSqrt,
    /// Absolute value.
    Abs,
    /// Sign: −1, 0 or 1.
    Sign,
    /// The smaller of two values.
    Min,
    /// The larger of two values.
    Max,
    /// `a < b`.
    Lt,
    /// `a <= b`.
    Le,
    /// `a > b`.
    Gt,
    /// `a >= b`.
    Ge,
    /// `a == b`.
    Eq,
    /// `a ~= b`.
    Ne,
    /// `select(c, a, b)`: `a` where `c` is non-zero, else `b`.
    Select,
}

impl Func {
    /// The name used by every printer and the parser.
    pub fn name(self) -> &'static str {
        match self {
            Func::Sqrt => "sqrt",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan2 => "atan2",
            Func::CosSqrt => "cos_sqrt",
            Func::SincSqrt => "sinc_sqrt",
            Func::Atan1pSqrt => "atan1p_sqrt",
            Func::Abs => "abs",
            Func::Sign => "sign",
            Func::Min => "min",
            Func::Max => "max",
            Func::Lt => "lt",
            Func::Le => "le",
            Func::Gt => "gt",
            Func::Ge => "ge",
            Func::Eq => "eq",
            Func::Ne => "ne",
            Func::Select => "select",
        }
    }

    /// How many arguments it takes.
    pub fn arity(self) -> usize {
        match self {
            Func::Sqrt
            | Func::Sin
            | Func::Cos
            | Func::Tan
            | Func::Asin
            | Func::Acos
            | Func::CosSqrt
            | Func::SincSqrt
            | Func::Abs
            | Func::Sign => 1,
            Func::Select => 3,
            _ => 2,
        }
    }

    /// The function with this name, if any.
    pub fn from_name(name: &str) -> Option<Func> {
        Func::ALL.iter().copied().find(|f| f.name() == name)
    }

    /// Every function.
    pub const ALL: [Func; 21] = [
        Func::Sqrt,
        Func::Sin,
        Func::Cos,
        Func::Tan,
        Func::Asin,
        Func::Acos,
        Func::Atan2,
        Func::CosSqrt,
        Func::SincSqrt,
        Func::Atan1pSqrt,
        Func::Abs,
        Func::Sign,
        Func::Min,
        Func::Max,
        Func::Lt,
        Func::Le,
        Func::Gt,
        Func::Ge,
        Func::Eq,
        Func::Ne,
        Func::Select,
    ];

    /// Whether this is a comparison (value 0 or 1).
    pub fn is_comparison(self) -> bool {
        matches!(
            self,
            Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne
        )
    }
}

/// One node of an expression. Children are interned [`Expr`]s.
#[derive(PartialEq, Eq, Hash, Debug)]
pub enum Node {
    /// An exact rational constant.
    Num(Rat),
    /// The exact constant π.
    Pi,
    /// A real symbol.
    Sym(Symbol),
    /// A sum of two or more terms, sorted, like terms collected.
    Add(Vec<Expr>),
    /// A product: an optional rational coefficient first, then sorted factors.
    Mul(Vec<Expr>),
    /// An integer power of a base that is not a product or a number.
    Pow(Expr, i32),
    /// A function call.
    Call(Func, Vec<Expr>),
}

/// An interned, canonical symbolic expression.
///
/// ```
/// use pose_sym::Expr;
/// let x = Expr::sym("x");
/// let y = Expr::sym("y");
/// // Term order and association do not matter: the same expression is built.
/// assert_eq!((&x + &y) + &x, &y + (&x * Expr::int(2)));
/// assert_eq!(format!("{}", (&x + &y) * (&x - &y)), "(x - y)*(x + y)");
/// ```
#[derive(Clone)]
pub struct Expr(Arc<Interned>);

/// A node with the depth of its tree (1 for a leaf), kept so that nesting is bounded.
#[derive(Debug)]
struct Interned {
    node: Node,
    depth: u32,
}

impl PartialEq for Expr {
    fn eq(&self, o: &Expr) -> bool {
        Arc::ptr_eq(&self.0, &o.0)
    }
}
impl Eq for Expr {}
impl Hash for Expr {
    fn hash<H: Hasher>(&self, h: &mut H) {
        (Arc::as_ptr(&self.0) as usize).hash(h)
    }
}

impl fmt::Debug for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", crate::print::plain(self))
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&crate::print::plain(self))
    }
}

struct Interner {
    table: FxHashMap<u64, Vec<Weak<Interned>>>,
    live_at_prune: usize,
    count: usize,
}

fn interner() -> &'static Mutex<Interner> {
    static I: OnceLock<Mutex<Interner>> = OnceLock::new();
    I.get_or_init(|| {
        Mutex::new(Interner {
            table: FxHashMap::default(),
            live_at_prune: 1024,
            count: 0,
        })
    })
}

fn intern(node: Node) -> Expr {
    // A node's work is its size: a sum of n terms was sorted and collected to be built.
    crate::budget::charge(match &node {
        Node::Add(v) | Node::Mul(v) | Node::Call(_, v) => 1 + v.len() as u64,
        _ => 1,
    });
    let depth = 1 + match &node {
        Node::Add(v) | Node::Mul(v) | Node::Call(_, v) => {
            v.iter().map(|c| c.0.depth).max().unwrap_or(0)
        }
        Node::Pow(b, _) => b.0.depth,
        _ => 0,
    };
    if depth > crate::budget::MAX_DEPTH {
        crate::budget::too_deep();
    }
    let mut h = crate::fxhash::FxHasher::default();
    node.hash(&mut h);
    let key = h.finish();
    let mut guard = interner().lock().unwrap_or_else(|p| p.into_inner());
    let it = &mut *guard;
    if let Some(bucket) = it.table.get(&key) {
        for w in bucket {
            if let Some(a) = w.upgrade() {
                if a.node == node {
                    return Expr(a);
                }
            }
        }
    }
    let a = Arc::new(Interned { node, depth });
    it.table.entry(key).or_default().push(Arc::downgrade(&a));
    it.count += 1;
    if it.count > 2 * it.live_at_prune {
        it.table.retain(|_, b| {
            b.retain(|w| w.strong_count() > 0);
            !b.is_empty()
        });
        it.count = it.table.values().map(Vec::len).sum();
        it.live_at_prune = it.count.max(1024);
    }
    Expr(a)
}

impl Expr {
    /// The node at the root.
    pub fn node(&self) -> &Node {
        &self.0.node
    }

    /// The depth of the tree: 1 for a number or a symbol.
    pub fn depth(&self) -> u32 {
        self.0.depth
    }

    /// An exact rational constant.
    pub fn num(r: Rat) -> Expr {
        intern(Node::Num(r))
    }

    /// An integer constant.
    pub fn int(n: i64) -> Expr {
        Expr::num(Rat::int(n))
    }

    /// The rational `n/d`.
    pub fn frac(n: i64, d: i64) -> Expr {
        Expr::num(Rat::new(n, d))
    }

    /// Zero.
    pub fn zero() -> Expr {
        Expr::int(0)
    }

    /// One.
    pub fn one() -> Expr {
        Expr::int(1)
    }

    /// π, exactly.
    pub fn pi() -> Expr {
        intern(Node::Pi)
    }

    /// The real symbol called `name`.
    pub fn sym(name: &str) -> Expr {
        intern(Node::Sym(Symbol::new(name)))
    }

    /// The symbol `s` as an expression.
    pub fn symbol(s: &Symbol) -> Expr {
        intern(Node::Sym(s.clone()))
    }

    /// The constant value, if this is a number.
    pub fn as_num(&self) -> Option<Rat> {
        match self.node() {
            Node::Num(r) => Some(*r),
            _ => None,
        }
    }

    /// Whether this is the number zero.
    pub fn is_zero(&self) -> bool {
        self.as_num().is_some_and(Rat::is_zero)
    }

    /// Whether this is the number one.
    pub fn is_one(&self) -> bool {
        self.as_num().is_some_and(Rat::is_one)
    }

    /// If this is `c·π` for a rational `c` (including 0), that `c`.
    pub fn as_pi_multiple(&self) -> Option<Rat> {
        match self.node() {
            Node::Num(r) if r.is_zero() => Some(Rat::ZERO),
            Node::Pi => Some(Rat::ONE),
            Node::Mul(fs) if fs.len() == 2 && matches!(fs[1].node(), Node::Pi) => fs[0].as_num(),
            _ => None,
        }
    }

    /// Splits off the rational coefficient: `3*x*y` → `(3, x*y)`, `5` → `(5, 1)`.
    pub fn split_coeff(&self) -> (Rat, Expr) {
        match self.node() {
            Node::Num(r) => (*r, Expr::one()),
            Node::Mul(fs) => match fs[0].as_num() {
                Some(c) => {
                    let rest = if fs.len() == 2 {
                        fs[1].clone()
                    } else {
                        intern(Node::Mul(fs[1..].to_vec()))
                    };
                    (c, rest)
                }
                None => (Rat::ONE, self.clone()),
            },
            _ => (Rat::ONE, self.clone()),
        }
    }

    fn base_exp(&self) -> (Expr, i32) {
        match self.node() {
            Node::Pow(b, k) => (b.clone(), *k),
            _ => (self.clone(), 1),
        }
    }

    /// A sum; flattens, collects like terms and folds constants.
    pub fn add(terms: Vec<Expr>) -> Expr {
        let mut flat = Vec::with_capacity(terms.len());
        for t in terms {
            match t.node() {
                Node::Add(ts) => flat.extend(ts.iter().cloned()),
                _ => flat.push(t),
            }
        }
        let mut konst = Rat::ZERO;
        // (rest, coefficient, the one original term while the group has a single term)
        let mut groups: Vec<(Expr, Rat, Option<Expr>)> = Vec::new();
        let mut index: FxHashMap<Expr, usize> = FxHashMap::default();
        for t in flat {
            let (c, rest) = t.split_coeff();
            if rest.is_one() {
                match konst.checked_add(c) {
                    Some(k) => konst = k,
                    None => groups.push((t.clone(), Rat::ONE, Some(t))),
                }
                continue;
            }
            if let Some(&i) = index.get(&rest) {
                if let Some(s) = groups[i].1.checked_add(c) {
                    groups[i].1 = s;
                    groups[i].2 = None;
                    continue;
                }
            }
            index.insert(rest.clone(), groups.len());
            groups.push((rest, c, Some(t)));
        }
        let mut out: Vec<Expr> = groups
            .into_iter()
            .filter(|(_, c, _)| !c.is_zero())
            .map(|(rest, c, orig)| orig.unwrap_or_else(|| Expr::scale(c, rest)))
            .collect();
        if !konst.is_zero() {
            out.push(Expr::num(konst));
        }
        out.sort_by(cmp_term);
        match out.len() {
            0 => Expr::zero(),
            1 => out.pop().expect("one term"),
            _ => intern(Node::Add(out)),
        }
    }

    fn scale(c: Rat, e: Expr) -> Expr {
        if c.is_one() {
            return e;
        }
        match e.node() {
            Node::Mul(fs) => {
                let mut v = Vec::with_capacity(fs.len() + 1);
                v.push(Expr::num(c));
                v.extend(fs.iter().cloned());
                intern(Node::Mul(v))
            }
            Node::Num(r) => match r.checked_mul(c) {
                Some(v) => Expr::num(v),
                None => intern(Node::Mul(vec![Expr::num(c), e])),
            },
            _ => intern(Node::Mul(vec![Expr::num(c), e])),
        }
    }

    /// A product; flattens, collects like powers and folds constants.
    pub fn mul(factors: Vec<Expr>) -> Expr {
        let mut flat = Vec::with_capacity(factors.len());
        for f in factors {
            match f.node() {
                Node::Mul(fs) => flat.extend(fs.iter().cloned()),
                _ => flat.push(f),
            }
        }
        let mut coeff = Rat::ONE;
        let mut groups: Vec<(Expr, i32)> = Vec::new();
        let mut index: FxHashMap<Expr, usize> = FxHashMap::default();
        for f in flat {
            if let Some(r) = f.as_num() {
                match coeff.checked_mul(r) {
                    Some(c) => coeff = c,
                    None => groups.push((f, 1)),
                }
                continue;
            }
            let (b, k) = f.base_exp();
            if let Some(&i) = index.get(&b) {
                if let Some(s) = groups[i].1.checked_add(k) {
                    groups[i].1 = s;
                    continue;
                }
            }
            index.insert(b.clone(), groups.len());
            groups.push((b, k));
        }
        if coeff.is_zero() {
            return Expr::zero();
        }
        let mut out: Vec<Expr> = groups
            .into_iter()
            .filter(|(_, k)| *k != 0)
            .map(|(b, k)| Expr::pow_raw(b, k))
            .collect();
        // A power of a number folds into the coefficient.
        let mut rest = Vec::with_capacity(out.len());
        for f in out.drain(..) {
            // A number the coefficient cannot take exactly (its product overflows) stays a
            // factor of its own: never dropped.
            match f.as_num().and_then(|r| coeff.checked_mul(r)) {
                Some(c) => coeff = c,
                None => rest.push(f),
            }
        }
        rest.sort_by(cmp_factor);
        if rest.is_empty() {
            return Expr::num(coeff);
        }
        if coeff.is_one() && rest.len() == 1 {
            return rest.pop().expect("one factor");
        }
        // A number times a sum distributes, as in SymPy: 2*(x + y) is 2*x + 2*y.
        if let [only] = rest.as_slice() {
            if let Node::Add(ts) = only.node() {
                let c = Expr::num(coeff);
                return Expr::add(
                    ts.iter()
                        .map(|t| Expr::mul(vec![c.clone(), t.clone()]))
                        .collect(),
                );
            }
        }
        if !coeff.is_one() {
            rest.insert(0, Expr::num(coeff));
        }
        intern(Node::Mul(rest))
    }

    fn pow_raw(b: Expr, k: i32) -> Expr {
        match k {
            0 => Expr::one(),
            1 => b,
            _ => match b.node() {
                Node::Num(r) => match r.checked_pow(k) {
                    Some(v) => Expr::num(v),
                    None => intern(Node::Pow(b.clone(), k)),
                },
                _ => intern(Node::Pow(b, k)),
            },
        }
    }

    /// `self^k` for an integer `k`.
    pub fn powi(&self, k: i32) -> Expr {
        match self.node() {
            Node::Mul(fs) => Expr::mul(fs.iter().map(|f| f.powi(k)).collect()),
            Node::Pow(b, j) => match j.checked_mul(k) {
                Some(e) => Expr::pow_raw(b.clone(), e),
                None => intern(Node::Pow(self.clone(), k)),
            },
            Node::Num(r) if r.is_zero() && k < 0 => intern(Node::Pow(self.clone(), k)),
            _ => Expr::pow_raw(self.clone(), k),
        }
    }

    /// `1/self`.
    pub fn recip(&self) -> Expr {
        self.powi(-1)
    }

    /// A call of `f`, folding exact values (sin(π/2) = 1, sqrt(9/4) = 3/2, odd symmetry …).
    ///
    /// Panics if the number of arguments is not `f.arity()`.
    pub fn call(f: Func, args: Vec<Expr>) -> Expr {
        assert_eq!(args.len(), f.arity(), "wrong arity for {}", f.name());
        if let Some(v) = fold_call(f, &args) {
            return v;
        }
        intern(Node::Call(f, args))
    }

    /// `sin(self)`.
    pub fn sin(&self) -> Expr {
        Expr::call(Func::Sin, vec![self.clone()])
    }
    /// `cos(self)`.
    pub fn cos(&self) -> Expr {
        Expr::call(Func::Cos, vec![self.clone()])
    }
    /// `tan(self)`.
    pub fn tan(&self) -> Expr {
        Expr::call(Func::Tan, vec![self.clone()])
    }
    /// `sqrt(self)`.
    pub fn sqrt(&self) -> Expr {
        Expr::call(Func::Sqrt, vec![self.clone()])
    }
    /// `abs(self)`.
    pub fn abs(&self) -> Expr {
        Expr::call(Func::Abs, vec![self.clone()])
    }
    /// `atan2(y, x)` with `self` as `y`.
    pub fn atan2(&self, x: &Expr) -> Expr {
        Expr::call(Func::Atan2, vec![self.clone(), x.clone()])
    }
    /// `asin(self)`.
    pub fn asin(&self) -> Expr {
        Expr::call(Func::Asin, vec![self.clone()])
    }
    /// `acos(self)`.
    pub fn acos(&self) -> Expr {
        Expr::call(Func::Acos, vec![self.clone()])
    }
    /// `cos_sqrt(self)` = cos √self.
    pub fn cos_sqrt(&self) -> Expr {
        Expr::call(Func::CosSqrt, vec![self.clone()])
    }
    /// `sinc_sqrt(self)` = sin √self / √self.
    pub fn sinc_sqrt(&self) -> Expr {
        Expr::call(Func::SincSqrt, vec![self.clone()])
    }
    /// `atan1p_sqrt(self, y)` = atan(√self / (1 + y)) / √self.
    ///
    /// ```
    /// use pose_sym::{eval::apply, Func};
    /// // tan(θ/4) = |v|/(1 + s) for the unit quaternion of a quarter turn.
    /// let (s, v) = (0.5f64.sqrt(), 0.5f64.sqrt());
    /// let theta = 4.0 * v * apply(Func::Atan1pSqrt, &[v * v, s]);
    /// assert!((theta - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn atan1p_sqrt(&self, y: &Expr) -> Expr {
        Expr::call(Func::Atan1pSqrt, vec![self.clone(), y.clone()])
    }

    /// Whether it has a leading minus sign that can be pulled out (`-x`, `-2*x*y`, `-3`).
    pub fn is_negated(&self) -> bool {
        match self.node() {
            Node::Num(r) => r.is_negative(),
            Node::Mul(fs) => fs[0].as_num().is_some_and(Rat::is_negative),
            _ => false,
        }
    }

    /// The symbols it mentions, sorted by name.
    pub fn free_symbols(&self) -> BTreeSet<Symbol> {
        let mut out = BTreeSet::new();
        self.visit(&mut |e| {
            if let Node::Sym(s) = e.node() {
                out.insert(s.clone());
            }
        });
        out
    }

    /// Calls `f` on every subexpression, children first, each shared node once.
    pub fn visit(&self, f: &mut impl FnMut(&Expr)) {
        let mut seen = crate::fxhash::FxHashSet::default();
        self.visit_inner(f, &mut seen);
    }

    fn visit_inner(&self, f: &mut impl FnMut(&Expr), seen: &mut crate::fxhash::FxHashSet<Expr>) {
        if !seen.insert(self.clone()) {
            return;
        }
        for c in self.children() {
            c.visit_inner(f, seen);
        }
        f(self);
    }

    /// Its direct children.
    pub fn children(&self) -> Vec<Expr> {
        match self.node() {
            Node::Num(_) | Node::Pi | Node::Sym(_) => vec![],
            Node::Add(v) | Node::Mul(v) | Node::Call(_, v) => v.clone(),
            Node::Pow(b, _) => vec![b.clone()],
        }
    }

    /// Rebuilds this node over new children (same shape), canonicalising again.
    pub fn with_children(&self, ch: Vec<Expr>) -> Expr {
        match self.node() {
            Node::Num(_) | Node::Pi | Node::Sym(_) => self.clone(),
            Node::Add(_) => Expr::add(ch),
            Node::Mul(_) => Expr::mul(ch),
            Node::Pow(_, k) => ch[0].powi(*k),
            Node::Call(f, _) => Expr::call(*f, ch),
        }
    }

    /// Replaces symbols by expressions everywhere.
    ///
    /// ```
    /// use pose_sym::{Expr, Symbol};
    /// use std::collections::BTreeMap;
    /// let e = Expr::sym("a") * Expr::sym("b");
    /// let m = BTreeMap::from([(Symbol::new("a"), Expr::int(3))]);
    /// assert_eq!(e.subs(&m).to_string(), "3*b");
    /// ```
    pub fn subs(&self, map: &BTreeMap<Symbol, Expr>) -> Expr {
        let mut memo = FxHashMap::default();
        self.subs_inner(map, &mut memo)
    }

    fn subs_inner(&self, map: &BTreeMap<Symbol, Expr>, memo: &mut FxHashMap<Expr, Expr>) -> Expr {
        if let Some(v) = memo.get(self) {
            return v.clone();
        }
        crate::budget::charge(1);
        let out = match self.node() {
            Node::Sym(s) => map.get(s).cloned().unwrap_or_else(|| self.clone()),
            Node::Num(_) | Node::Pi => self.clone(),
            _ => {
                let ch = self
                    .children()
                    .iter()
                    .map(|c| c.subs_inner(map, memo))
                    .collect();
                self.with_children(ch)
            }
        };
        memo.insert(self.clone(), out.clone());
        out
    }

    /// The number of nodes in the tree (shared subtrees counted each time they occur).
    pub fn tree_size(&self) -> usize {
        self.tree_size_capped(usize::MAX)
    }

    /// [`Expr::tree_size`], in time linear in the number of distinct nodes, saturating at
    /// `cap`: how large the expression is when written out, without writing it.
    ///
    /// ```
    /// use pose_sym::Expr;
    /// let mut e = Expr::sym("x");
    /// for _ in 0..200 {
    ///     e = (&e + Expr::int(1)).sin() * (&e + Expr::int(2)).cos(); // shares e twice
    /// }
    /// assert_eq!(e.tree_size_capped(1_000_000), 1_000_000);
    /// ```
    pub fn tree_size_capped(&self, cap: usize) -> usize {
        fn go(e: &Expr, cap: usize, memo: &mut FxHashMap<Expr, usize>) -> usize {
            if let Some(n) = memo.get(e) {
                return *n;
            }
            let mut n = 1usize;
            for c in e.children() {
                n = n.saturating_add(go(&c, cap, memo)).min(cap);
            }
            memo.insert(e.clone(), n);
            n
        }
        go(self, cap, &mut FxHashMap::default())
    }
}

/// Folds calls whose value is exact or follows from symmetry.
fn fold_call(f: Func, a: &[Expr]) -> Option<Expr> {
    let n = |i: usize| a[i].as_num();
    match f {
        Func::Sin | Func::Cos | Func::Tan => {
            if let Some(c) = a[0].as_pi_multiple() {
                let r = c.rem_euclid(Rat::int(2))?;
                let half = Rat::new(1, 2);
                if r.checked_mul(Rat::int(2))?.is_integer() {
                    let q = r.checked_div(half)?.numer(); // quadrant 0..3
                    let (s, co) = [(0, 1), (1, 0), (0, -1), (-1, 0)][q as usize];
                    return match f {
                        Func::Sin => Some(Expr::int(s)),
                        Func::Cos => Some(Expr::int(co)),
                        _ if co != 0 => Some(Expr::int(s * co)),
                        _ => None,
                    };
                }
            }
            if a[0].is_negated() {
                let pos = -&a[0];
                return Some(match f {
                    Func::Cos => pos.cos(),
                    Func::Sin => -pos.sin(),
                    _ => -pos.tan(),
                });
            }
            None
        }
        Func::Asin if a[0].is_negated() => Some(-(-&a[0]).asin()),
        Func::Asin | Func::Acos => match n(0)? {
            r if r.is_zero() => Some(if f == Func::Asin {
                Expr::zero()
            } else {
                Expr::pi() * Expr::frac(1, 2)
            }),
            r if r.is_one() => Some(if f == Func::Asin {
                Expr::pi() * Expr::frac(1, 2)
            } else {
                Expr::zero()
            }),
            r if r == Rat::MINUS_ONE && f == Func::Acos => Some(Expr::pi()),
            _ => None,
        },
        Func::CosSqrt | Func::SincSqrt => n(0).filter(|r| r.is_zero()).map(|_| Expr::one()),
        Func::Atan1pSqrt => {
            let one_plus = Expr::one() + Expr::num(n(1)?);
            n(0).filter(|r| r.is_zero()).map(|_| one_plus.recip())
        }
        Func::Sqrt => {
            let r = n(0)?;
            r.sqrt_exact().map(Expr::num)
        }
        Func::Abs => {
            if let Some(r) = n(0) {
                return Some(Expr::num(r.abs()));
            }
            if matches!(a[0].node(), Node::Pi) {
                return Some(Expr::pi());
            }
            if a[0].is_negated() {
                return Some((-&a[0]).abs());
            }
            // What is never negative is its own absolute value: |abs u|, |sqrt u|, |u^(2k)|
            // and a comparison (0 or 1). Without this, sqrt(abs(x)^2) = |abs x| nests abs
            // without end in the simplifier.
            let nonnegative = match a[0].node() {
                Node::Call(g, _) => matches!(g, Func::Abs | Func::Sqrt) || g.is_comparison(),
                Node::Pow(_, k) => k % 2 == 0,
                _ => false,
            };
            if nonnegative {
                return Some(a[0].clone());
            }
            None
        }
        Func::Sign => {
            let r = n(0)?;
            Some(Expr::int(r.numer().signum() as i64))
        }
        Func::Min | Func::Max => {
            if a[0] == a[1] {
                return Some(a[0].clone());
            }
            let (x, y) = (n(0)?, n(1)?);
            Some(Expr::num(if (f == Func::Min) == (x <= y) { x } else { y }))
        }
        Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne => {
            let (x, y) = (n(0)?, n(1)?);
            let t = match f {
                Func::Lt => x < y,
                Func::Le => x <= y,
                Func::Gt => x > y,
                Func::Ge => x >= y,
                Func::Eq => x == y,
                _ => x != y,
            };
            Some(Expr::int(t as i64))
        }
        Func::Select => {
            if a[1] == a[2] {
                return Some(a[1].clone());
            }
            let c = n(0)?;
            Some(if c.is_zero() {
                a[2].clone()
            } else {
                a[1].clone()
            })
        }
        Func::Atan2 => {
            let (y, x) = (n(0)?, n(1)?);
            let half_pi = Expr::pi() * Expr::frac(1, 2);
            if y.is_zero() && x > Rat::ZERO {
                Some(Expr::zero())
            } else if y.is_zero() && x < Rat::ZERO {
                Some(Expr::pi())
            } else if x.is_zero() && y > Rat::ZERO {
                Some(half_pi)
            } else if x.is_zero() && y < Rat::ZERO {
                Some(-half_pi)
            } else if x == y && x > Rat::ZERO {
                Some(Expr::pi() * Expr::frac(1, 4))
            } else {
                None
            }
        }
    }
}

fn rank(e: &Expr) -> u8 {
    match e.node() {
        Node::Num(_) => 0,
        Node::Pi => 1,
        Node::Sym(_) => 2,
        Node::Pow(..) => 3,
        Node::Call(..) => 4,
        Node::Mul(_) => 5,
        Node::Add(_) => 6,
    }
}

/// Compares two factors of a product: by base, then by exponent.
fn cmp_factor(a: &Expr, b: &Expr) -> Ordering {
    if a == b {
        return Ordering::Equal;
    }
    let (ba, ka) = a.base_exp();
    let (bb, kb) = b.base_exp();
    cmp_atom(&ba, &bb).then(ka.cmp(&kb))
}

fn cmp_atom(a: &Expr, b: &Expr) -> Ordering {
    if a == b {
        return Ordering::Equal;
    }
    // Comparing two distinct trees walks them (exponentially in depth where they share
    // nodes): each step is work.
    crate::budget::charge(1);
    match (a.node(), b.node()) {
        (Node::Num(x), Node::Num(y)) => x.cmp(y),
        (Node::Sym(x), Node::Sym(y)) => x.name().cmp(y.name()),
        (Node::Call(f, xs), Node::Call(g, ys)) => f
            .name()
            .cmp(g.name())
            .then_with(|| cmp_lists(xs, ys, cmp_expr)),
        (Node::Add(xs), Node::Add(ys)) => cmp_lists(xs, ys, cmp_term),
        _ => rank(a).cmp(&rank(b)),
    }
}

fn cmp_lists(xs: &[Expr], ys: &[Expr], f: fn(&Expr, &Expr) -> Ordering) -> Ordering {
    for (x, y) in xs.iter().zip(ys) {
        let o = f(x, y);
        if o != Ordering::Equal {
            return o;
        }
    }
    xs.len().cmp(&ys.len())
}

/// The coefficient and the non-numeric factors of a term, borrowed (no allocation).
fn factors_of(e: &Expr) -> (Rat, &[Expr]) {
    match e.node() {
        Node::Num(r) => (*r, &[]),
        Node::Mul(fs) => match fs[0].as_num() {
            Some(c) => (c, &fs[1..]),
            None => (Rat::ONE, fs),
        },
        _ => (Rat::ONE, std::slice::from_ref(e)),
    }
}

/// Compares two terms of a sum: by their non-numeric factors, then by coefficient.
fn cmp_term(a: &Expr, b: &Expr) -> Ordering {
    if a == b {
        return Ordering::Equal;
    }
    let (ca, fa) = factors_of(a);
    let (cb, fb) = factors_of(b);
    cmp_lists(fa, fb, cmp_factor).then(ca.cmp(&cb))
}

/// The canonical total order on expressions: name-based and independent of interning order,
/// so sorting and tie-breaking by it are deterministic on every run.
pub fn cmp_expr(a: &Expr, b: &Expr) -> Ordering {
    cmp_term(a, b).then_with(|| {
        if a == b {
            Ordering::Equal
        } else {
            // Distinct expressions that compare equal as terms differ deeper; fall back to text.
            crate::print::plain(a).cmp(&crate::print::plain(b))
        }
    })
}

impl PartialOrd for Expr {
    fn partial_cmp(&self, o: &Expr) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Expr {
    fn cmp(&self, o: &Expr) -> Ordering {
        cmp_expr(self, o)
    }
}

macro_rules! binop {
    ($tr:ident, $m:ident, $body:expr) => {
        impl std::ops::$tr<Expr> for Expr {
            type Output = Expr;
            fn $m(self, o: Expr) -> Expr {
                let f: fn(&Expr, &Expr) -> Expr = $body;
                f(&self, &o)
            }
        }
        impl std::ops::$tr<&Expr> for Expr {
            type Output = Expr;
            fn $m(self, o: &Expr) -> Expr {
                let f: fn(&Expr, &Expr) -> Expr = $body;
                f(&self, o)
            }
        }
        impl std::ops::$tr<Expr> for &Expr {
            type Output = Expr;
            fn $m(self, o: Expr) -> Expr {
                let f: fn(&Expr, &Expr) -> Expr = $body;
                f(self, &o)
            }
        }
        impl std::ops::$tr<&Expr> for &Expr {
            type Output = Expr;
            fn $m(self, o: &Expr) -> Expr {
                let f: fn(&Expr, &Expr) -> Expr = $body;
                f(self, o)
            }
        }
    };
}

binop!(Add, add, |a, b| Expr::add(vec![a.clone(), b.clone()]));
binop!(Sub, sub, |a, b| Expr::add(vec![
    a.clone(),
    Expr::mul(vec![Expr::int(-1), b.clone()])
]));
binop!(Mul, mul, |a, b| Expr::mul(vec![a.clone(), b.clone()]));
binop!(Div, div, |a, b| Expr::mul(vec![a.clone(), b.recip()]));

impl std::ops::Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr::mul(vec![Expr::int(-1), self])
    }
}
impl std::ops::Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr::mul(vec![Expr::int(-1), self.clone()])
    }
}

impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}

impl From<Rat> for Expr {
    fn from(r: Rat) -> Expr {
        Expr::num(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interning_shares_equal_trees() {
        let a = Expr::sym("x").sin() + Expr::sym("y");
        let b = Expr::sym("y") + Expr::sym("x").sin();
        assert!(Arc::ptr_eq(&a.0, &b.0));
    }

    #[test]
    fn exact_values_at_multiples_of_half_pi() {
        let half = Expr::pi() / Expr::int(2);
        assert_eq!(half.sin(), Expr::one());
        assert_eq!(half.cos(), Expr::zero());
        assert_eq!(
            (Expr::pi() * Expr::int(3) / Expr::int(2)).sin(),
            Expr::int(-1)
        );
        assert_eq!((-Expr::sym("t")).sin(), -Expr::sym("t").sin());
        assert_eq!((-Expr::sym("t")).cos(), Expr::sym("t").cos());
    }

    #[test]
    fn collects_terms_and_powers() {
        let x = Expr::sym("x");
        assert_eq!(&x * &x, x.powi(2));
        assert_eq!(&x - &x, Expr::zero());
        assert_eq!((&x * &x) / &x, x);
        assert_eq!((Expr::int(2) * &x).powi(2), Expr::int(4) * x.powi(2));
    }
}
