//! Lowering symbolic outputs to straight-line Rust: common subexpressions across all outputs,
//! greedy sharing of partial products and sums, `if`/`else` for branches, and the op count.
//!
//! Expressions are lowered to an SSA list of binary operations. Products and sums are first
//! kept n-ary; then the pair of operands occurring together in the most products (then sums)
//! is bound to a temporary, repeatedly, so `2*x*y`, `2*x*z` share `2*x` and `cos(y)*sin(p)*sin(r)`,
//! `sin(y)*sin(p)*sin(r)` share `sin(p)*sin(r)`. What remains is lowered left to right.

use crate::expr::{Expr, Func, Node};
use crate::ops::OpCount;
use crate::rational::Rat;
use proc_macro2::TokenStream;
use std::collections::BTreeMap;

/// The symbolic result of a kernel: output values, possibly under branches.
#[derive(Clone, Debug, PartialEq)]
pub enum Body {
    /// The outputs, in the layout of the return type.
    Leaf(Vec<Expr>),
    /// `let name = value;` then `body` (an intermediate the definition names, kept as a
    /// temporary when the unsimplified form is the cheaper one).
    Let {
        /// The symbol the body uses for the value.
        name: crate::expr::Symbol,
        /// The value.
        value: Expr,
        /// The rest.
        body: Box<Body>,
    },
    /// `if cond { then } else { otherwise }`; `cond` is a comparison.
    Branch {
        /// The condition (a comparison call).
        cond: Expr,
        /// Taken when the condition holds.
        then: Box<Body>,
        /// Taken otherwise.
        otherwise: Box<Body>,
    },
}

impl Body {
    /// The names of every symbol the body mentions (inputs and its lets' names).
    pub fn symbols(&self, out: &mut std::collections::BTreeSet<String>) {
        let mut add = |e: &Expr| {
            for s in e.free_symbols() {
                out.insert(s.name().to_string());
            }
        };
        match self {
            Body::Leaf(v) => v.iter().for_each(&mut add),
            Body::Let { name, value, body } => {
                add(value);
                out.insert(name.name().to_string());
                body.symbols(out);
            }
            Body::Branch {
                cond,
                then,
                otherwise,
            } => {
                add(cond);
                then.symbols(out);
                otherwise.symbols(out);
            }
        }
    }

    /// Replaces every leaf by the body `f` makes of it (which may add lets or branches).
    pub fn flat_map(&self, f: &mut impl FnMut(&[Expr]) -> Body) -> Body {
        match self {
            Body::Leaf(v) => f(v),
            Body::Let { name, value, body } => Body::Let {
                name: name.clone(),
                value: value.clone(),
                body: Box::new(body.flat_map(f)),
            },
            Body::Branch {
                cond,
                then,
                otherwise,
            } => Body::Branch {
                cond: cond.clone(),
                then: Box::new(then.flat_map(f)),
                otherwise: Box::new(otherwise.flat_map(f)),
            },
        }
    }

    /// Combines two bodies leaf by leaf into bodies.
    pub fn flat_zip(&self, o: &Body, f: &mut impl FnMut(&[Expr], &[Expr]) -> Body) -> Body {
        self.flat_map(&mut |a| o.flat_map(&mut |b| f(a, b)))
    }

    /// Applies `f` to every leaf.
    pub fn map(&self, f: &mut impl FnMut(&[Expr]) -> Vec<Expr>) -> Body {
        self.flat_map(&mut |v| Body::Leaf(f(v)))
    }

    /// The same body with every `Let` substituted into what follows it.
    pub fn inline_lets(&self) -> Body {
        self.inline_with(&BTreeMap::new())
    }

    fn inline_with(&self, env: &BTreeMap<crate::expr::Symbol, Expr>) -> Body {
        match self {
            Body::Leaf(v) => Body::Leaf(v.iter().map(|e| e.subs(env)).collect()),
            Body::Let { name, value, body } => {
                let mut env = env.clone();
                env.insert(name.clone(), value.subs(&env));
                body.inline_with(&env)
            }
            Body::Branch {
                cond,
                then,
                otherwise,
            } => Body::Branch {
                cond: cond.subs(env),
                then: Box::new(then.inline_with(env)),
                otherwise: Box::new(otherwise.inline_with(env)),
            },
        }
    }

    /// Combines two bodies leaf by leaf (branches of both are nested).
    pub fn zip(&self, o: &Body, f: &mut impl FnMut(&[Expr], &[Expr]) -> Vec<Expr>) -> Body {
        self.flat_zip(o, &mut |a, b| Body::Leaf(f(a, b)))
    }

    /// Evaluates numerically at a binding of the parameters' symbols, following branches.
    pub fn eval(
        &self,
        env: &std::collections::BTreeMap<crate::expr::Symbol, f64>,
    ) -> Result<Vec<f64>, crate::eval::EvalError> {
        match self {
            Body::Leaf(v) => v.iter().map(|e| crate::eval::eval(e, env)).collect(),
            Body::Let { name, value, body } => {
                let mut env = env.clone();
                let x = crate::eval::eval(value, &env)?;
                env.insert(name.clone(), x);
                body.eval(&env)
            }
            Body::Branch {
                cond,
                then,
                otherwise,
            } => {
                if crate::eval::eval(cond, env)? != 0.0 {
                    then.eval(env)
                } else {
                    otherwise.eval(env)
                }
            }
        }
    }

    /// The same outputs without a branch: each `Branch` becomes, output by output,
    /// `select(cond, then, otherwise)` of its arms (its lets substituted first) — both arms
    /// computed and one kept, as a lane kernel must (a lane type has masks, not `bool`).
    ///
    /// ```
    /// use pose_sym::codegen::emit::Body;
    /// use pose_sym::{Expr, Func};
    /// let x = Expr::sym("x");
    /// let cond = Expr::call(Func::Lt, vec![x.clone(), Expr::zero()]);
    /// let b = Body::Branch {
    ///     cond: cond.clone(),
    ///     then: Box::new(Body::Leaf(vec![-x.clone()])),
    ///     otherwise: Box::new(Body::Leaf(vec![x.clone()])),
    /// };
    /// let Body::Leaf(v) = b.selects() else { panic!("a branch left") };
    /// assert_eq!(v, [Expr::call(Func::Select, vec![cond, -x.clone(), x])]);
    /// ```
    pub fn selects(&self) -> Body {
        fn flat(b: &Body) -> Vec<Expr> {
            match b {
                Body::Leaf(v) => v.clone(),
                Body::Let { .. } => flat(&b.inline_lets()),
                Body::Branch {
                    cond,
                    then,
                    otherwise,
                } => flat(then)
                    .into_iter()
                    .zip(flat(otherwise))
                    .map(|(a, o)| Expr::call(Func::Select, vec![cond.clone(), a, o]))
                    .collect(),
            }
        }
        match self {
            Body::Leaf(_) => self.clone(),
            Body::Let { name, value, body } => Body::Let {
                name: name.clone(),
                value: value.clone(),
                body: Box::new(body.selects()),
            },
            Body::Branch { .. } => Body::Leaf(flat(self)),
        }
    }

    /// Every leaf, in order.
    pub fn leaves(&self) -> Vec<&[Expr]> {
        match self {
            Body::Leaf(v) => vec![v.as_slice()],
            Body::Let { body, .. } => body.leaves(),
            Body::Branch {
                then, otherwise, ..
            } => {
                let mut l = then.leaves();
                l.extend(otherwise.leaves());
                l
            }
        }
    }
}

type Id = usize;
/// A signed operand of a sum: (negated, value).
type Term = (bool, Id);

#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Op {
    Load(String),
    Lit(String),
    MulN {
        neg: bool,
        num: Vec<Id>,
        den: Vec<Id>,
    },
    AddN(Vec<(bool, Id)>),
    Mul(Id, Id),
    Add(Id, Id),
    Sub(Id, Id),
    Div(Id, Id),
    Neg(Id),
    Call(Func, Vec<Id>),
    /// `1/x`, only as an operand of an n-ary product (pairs with a factor into a division).
    Recip(Id),
}

impl Op {
    /// How many operands it has.
    fn width(&self) -> u64 {
        match self {
            Op::Load(_) | Op::Lit(_) => 0,
            Op::MulN { num, den, .. } => (num.len() + den.len()) as u64,
            Op::AddN(ts) => ts.len() as u64,
            Op::Call(_, a) => a.len() as u64,
            Op::Neg(_) | Op::Recip(_) => 1,
            Op::Mul(..) | Op::Add(..) | Op::Sub(..) | Op::Div(..) => 2,
        }
    }
}

/// One scope of SSA operations (the function body, or one arm of a branch).
#[derive(Default)]
struct Scope {
    ops: Vec<Op>,
    /// Index of the first op belonging to this scope (earlier ids are the outer scopes').
    base: Id,
    memo: BTreeMap<Op, Id>,
    /// After binarisation: the new id of each n-ary-stage id.
    remap: BTreeMap<Id, Id>,
}

impl Scope {
    fn new_id(&self, id: Id) -> Id {
        if id < self.base {
            id
        } else {
            self.remap.get(&id).copied().unwrap_or(id)
        }
    }
}

struct Lowering<'a> {
    outer: Vec<&'a Scope>,
    scope: Scope,
    exprs: std::collections::HashMap<Expr, Id>,
}

fn lit_text(r: Rat) -> String {
    let v = r.to_f64();
    let s = format!("{v:?}");
    if s.contains('.') || s.contains('e') {
        s
    } else {
        format!("{s}.0")
    }
}

impl Lowering<'_> {
    fn lookup(&self, op: &Op) -> Option<Id> {
        if let Some(id) = self.scope.memo.get(op) {
            return Some(*id);
        }
        self.outer
            .iter()
            .rev()
            .find_map(|s| s.memo.get(op).copied())
    }

    fn push(&mut self, op: Op) -> Id {
        // An operation's work is its width: it is compared with those of its scope, and
        // kept twice (in order, and in the memo).
        crate::budget::charge(1 + op.width());
        if let Some(id) = self.lookup(&op) {
            return id;
        }
        let id = self.scope.base + self.scope.ops.len();
        self.scope.ops.push(op.clone());
        self.scope.memo.insert(op, id);
        id
    }

    fn lit(&mut self, r: Rat) -> Id {
        self.push(Op::Lit(lit_text(r)))
    }

    fn lower(&mut self, e: &Expr) -> Id {
        if let Some(id) = self.exprs.get(e) {
            return *id;
        }
        let id = match e.node() {
            Node::Num(r) => self.lit(*r),
            Node::Pi => self.push(Op::Lit("core::f64::consts::PI".into())),
            Node::Sym(s) => self.push(Op::Load(s.name().to_string())),
            Node::Add(ts) => {
                let terms = ts
                    .iter()
                    .map(|t| {
                        if t.is_negated() {
                            (true, self.lower(&-t))
                        } else {
                            (false, self.lower(t))
                        }
                    })
                    .collect();
                self.push(Op::AddN(terms))
            }
            Node::Pow(b, k) if *k > 0 => {
                // A positive power on its own: repeated products of the base (pair sharing
                // then squares); its copies are charged before they are made.
                crate::budget::charge(*k as u64);
                let bid = self.lower(b);
                self.push(Op::MulN {
                    neg: false,
                    num: vec![bid; *k as usize],
                    den: vec![],
                })
            }
            Node::Mul(_) | Node::Pow(..) => {
                let (c, rest) = e.split_coeff();
                let factors = match rest.node() {
                    Node::Mul(fs) => fs.clone(),
                    _ => vec![rest.clone()],
                };
                let mut num = Vec::new();
                let mut den = Vec::new();
                // A power-of-two denominator is an exact binary literal: multiply by it.
                let pow2 = c.denom() & (c.denom() - 1) == 0;
                if pow2 && c.denom() != 1 {
                    num.push(self.lit(c.abs()));
                } else {
                    if c.numer().abs() != 1 {
                        num.push(self.lit(Rat::int128(c.numer().abs())));
                    }
                    if c.denom() != 1 {
                        den.push(self.lit(Rat::int128(c.denom())));
                    }
                }
                for f in &factors {
                    let (b, k) = match f.node() {
                        Node::Pow(b, k) => (b.clone(), *k),
                        _ => (f.clone(), 1),
                    };
                    // A power contributes its base repeatedly; pair sharing then finds x·x
                    // wherever it recurs (2·x·x shares 2·x with 2·x·y).
                    crate::budget::charge(u64::from(k.unsigned_abs()));
                    let id = self.lower(&b);
                    let target = if k < 0 { &mut den } else { &mut num };
                    for _ in 0..k.unsigned_abs() {
                        target.push(id);
                    }
                }
                for d in den.drain(..) {
                    let r = self.push(Op::Recip(d));
                    num.push(r);
                }
                num.sort_unstable();
                self.push(Op::MulN {
                    neg: c.is_negative(),
                    num,
                    den,
                })
            }
            Node::Call(f, args) => {
                let a = args.iter().map(|x| self.lower(x)).collect();
                self.push(Op::Call(*f, a))
            }
        };
        self.exprs.insert(e.clone(), id);
        id
    }
}

/// Replaces the most frequent operand pair in n-ary products, then sums, by a binary op.
/// Each pair counted and each operation rewritten is a unit of [`crate::budget`] work (a
/// session's `rustcode` of a sum of thousands of terms stops at the session's limit).
fn share_pairs(scope: &mut Scope) {
    loop {
        let mut count: BTreeMap<(Id, Id), usize> = BTreeMap::new();
        for op in &scope.ops {
            if let Op::MulN { num, .. } = op {
                // Each distinct pair of factors once per product (x·x·y has x·x once); the
                // pairs are charged before they are made.
                let n = num.len() as u64;
                crate::budget::charge(n * n.saturating_sub(1) / 2);
                let mut pairs = Vec::new();
                for i in 0..num.len() {
                    for j in i + 1..num.len() {
                        pairs.push((num[i], num[j]));
                    }
                }
                pairs.sort_unstable();
                pairs.dedup();
                for p in pairs {
                    *count.entry(p).or_default() += 1;
                }
            }
        }
        let best = count
            .iter()
            .filter(|(_, c)| **c >= 2)
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
            .map(|(p, _)| *p);
        let Some((u, v)) = best else { break };
        let id = scope.base + scope.ops.len();
        let recip = |x: Id| match scope.ops.get(x.wrapping_sub(scope.base)) {
            Some(Op::Recip(d)) if x >= scope.base => Some(*d),
            _ => None,
        };
        let op = match (recip(u), recip(v)) {
            (None, Some(d)) => Op::Div(u, d),
            (Some(d), None) => Op::Div(v, d),
            _ => Op::Mul(u, v),
        };
        scope.ops.push(op);
        crate::budget::charge(scope.ops.len() as u64);
        for op in scope.ops.iter_mut() {
            if let Op::MulN { num, .. } = op {
                let Some(i) = num.iter().position(|x| *x == u) else {
                    continue;
                };
                let mut rest = num.clone();
                rest.remove(i);
                let Some(j) = rest.iter().position(|x| *x == v) else {
                    continue;
                };
                rest.remove(j);
                rest.push(id);
                rest.sort_unstable();
                *num = rest;
            }
        }
    }
    loop {
        let mut count: BTreeMap<(Term, Term), usize> = BTreeMap::new();
        for op in &scope.ops {
            if let Op::AddN(ts) = op {
                let n = ts.len() as u64;
                crate::budget::charge(n * n.saturating_sub(1) / 2);
                let mut keys = Vec::new();
                for i in 0..ts.len() {
                    for j in i + 1..ts.len() {
                        let (a, b) = if ts[i].1 <= ts[j].1 {
                            (ts[i], ts[j])
                        } else {
                            (ts[j], ts[i])
                        };
                        // Normalise the sign pattern so a - b and -a + b count together.
                        let key = if a.0 {
                            ((false, a.1), (!b.0, b.1))
                        } else {
                            (a, b)
                        };
                        keys.push(key);
                    }
                }
                // Each distinct pair of terms once per sum.
                keys.sort_unstable();
                keys.dedup();
                for key in keys {
                    *count.entry(key).or_default() += 1;
                }
            }
        }
        let best = count
            .iter()
            .filter(|(_, c)| **c >= 2)
            .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))
            .map(|(p, _)| *p);
        let Some(((_, u), (bneg, v))) = best else {
            break;
        };
        let id = scope.base + scope.ops.len();
        scope
            .ops
            .push(if bneg { Op::Sub(u, v) } else { Op::Add(u, v) });
        crate::budget::charge(scope.ops.len() as u64);
        for op in scope.ops.iter_mut() {
            if let Op::AddN(ts) = op {
                let iu = ts.iter().position(|t| t.1 == u);
                let iv = ts.iter().position(|t| t.1 == v);
                let (Some(iu), Some(iv)) = (iu, iv) else {
                    continue;
                };
                let (su, sv) = (ts[iu].0, ts[iv].0);
                // Matches u ± v (sign +) or -(u ± v) (sign -).
                let sign = if !su && sv == bneg {
                    Some(false)
                } else if su && sv != bneg {
                    Some(true)
                } else {
                    None
                };
                if let Some(s) = sign {
                    let (hi, lo) = if iu > iv { (iu, iv) } else { (iv, iu) };
                    ts.remove(hi);
                    ts.remove(lo);
                    ts.push((s, id));
                    ts.sort_by_key(|t| t.1);
                }
            }
        }
    }
}

/// Lowers the remaining n-ary ops to binary ones, renumbering, in dependency order.
fn binarize(scope: &Scope) -> Scope {
    let mut out = Scope {
        base: scope.base,
        ..Scope::default()
    };
    let mut map: BTreeMap<Id, Id> = BTreeMap::new();
    fn emit(out: &mut Scope, op: Op) -> Id {
        if let Some(id) = out.memo.get(&op) {
            return *id;
        }
        let id = out.base + out.ops.len();
        out.ops.push(op.clone());
        out.memo.insert(op, id);
        id
    }
    // Ops may refer to later ids (pairs created after the n-ary ops that use them), so
    // process in dependency order with an explicit stack.
    fn get(id: Id, scope: &Scope, out: &mut Scope, map: &mut BTreeMap<Id, Id>) -> Id {
        if id < scope.base {
            return id;
        }
        if let Some(m) = map.get(&id) {
            return *m;
        }
        let op = scope.ops[id - scope.base].clone();
        let r = match op {
            Op::Load(_) | Op::Lit(_) => emit(out, op),
            Op::Mul(a, b) => {
                let (a, b) = (get(a, scope, out, map), get(b, scope, out, map));
                emit(out, Op::Mul(a, b))
            }
            Op::Add(a, b) => {
                let (a, b) = (get(a, scope, out, map), get(b, scope, out, map));
                emit(out, Op::Add(a, b))
            }
            Op::Sub(a, b) => {
                let (a, b) = (get(a, scope, out, map), get(b, scope, out, map));
                emit(out, Op::Sub(a, b))
            }
            Op::Div(a, b) => {
                let (a, b) = (get(a, scope, out, map), get(b, scope, out, map));
                emit(out, Op::Div(a, b))
            }
            Op::Neg(a) => {
                let a = get(a, scope, out, map);
                emit(out, Op::Neg(a))
            }
            Op::Call(f, args) => {
                let a = args.iter().map(|x| get(*x, scope, out, map)).collect();
                emit(out, Op::Call(f, a))
            }
            Op::Recip(d) => {
                let d = get(d, scope, out, map);
                let one = emit(out, Op::Lit("1.0".into()));
                emit(out, Op::Div(one, d))
            }
            Op::MulN { neg, num, den } => {
                let mut dens: Vec<Id> = den.clone();
                let mut nums: Vec<Id> = Vec::new();
                for x in &num {
                    match scope.ops.get(x.wrapping_sub(scope.base)) {
                        Some(Op::Recip(d)) if *x >= scope.base => dens.push(*d),
                        _ => nums.push(*x),
                    }
                }
                let num: Vec<Id> = nums.iter().map(|x| get(*x, scope, out, map)).collect();
                let den: Vec<Id> = dens.iter().map(|x| get(*x, scope, out, map)).collect();
                // A balanced tree: the same count as a chain, a shorter dependency path.
                let prod = |out: &mut Scope, v: &[Id]| -> Option<Id> {
                    let mut level: Vec<Id> = v.to_vec();
                    while level.len() > 1 {
                        level = level
                            .chunks(2)
                            .map(|c| {
                                if c.len() == 2 {
                                    emit(out, Op::Mul(c[0], c[1]))
                                } else {
                                    c[0]
                                }
                            })
                            .collect();
                    }
                    level.first().copied()
                };
                let n = prod(out, &num);
                let d = prod(out, &den);
                let v = match (n, d) {
                    (Some(n), None) => n,
                    (Some(n), Some(d)) => emit(out, Op::Div(n, d)),
                    (None, Some(d)) => {
                        let one = emit(out, Op::Lit("1.0".into()));
                        emit(out, Op::Div(one, d))
                    }
                    (None, None) => emit(out, Op::Lit("1.0".into())),
                };
                if neg {
                    emit(out, Op::Neg(v))
                } else {
                    v
                }
            }
            Op::AddN(ts) => {
                let ts: Vec<(bool, Id)> = ts
                    .iter()
                    .map(|(s, x)| (*s, get(*x, scope, out, map)))
                    .collect();
                // A balanced signed tree, positives interleaved with negatives so that every
                // negative pairs into a subtraction: n − 1 ops, plus one negation only when
                // every term is negative.
                let (pos, neg): (Vec<Term>, Vec<Term>) = ts.iter().partition(|t| !t.0);
                let mut level: Vec<(bool, Id)> = Vec::with_capacity(ts.len());
                let (mut pi, mut ni) = (pos.iter(), neg.iter());
                loop {
                    match (pi.next(), ni.next()) {
                        (None, None) => break,
                        (p, n) => level.extend(p.into_iter().chain(n).copied()),
                    }
                }
                while level.len() > 1 {
                    level = level
                        .chunks(2)
                        .map(|c| match c {
                            [(false, a), (false, b)] => (false, emit(out, Op::Add(*a, *b))),
                            [(false, a), (true, b)] => (false, emit(out, Op::Sub(*a, *b))),
                            [(true, a), (false, b)] => (false, emit(out, Op::Sub(*b, *a))),
                            [(true, a), (true, b)] => (true, emit(out, Op::Add(*a, *b))),
                            _ => c[0],
                        })
                        .collect();
                }
                let (negative, acc) = level[0];
                if negative {
                    emit(out, Op::Neg(acc))
                } else {
                    acc
                }
            }
        };
        map.insert(id, r);
        r
    }
    for id in scope.base..scope.base + scope.ops.len() {
        get(id, scope, &mut out, &mut map);
    }
    out.remap = map;
    out
}

/// The result of lowering: tokens of the function body and its op count.
pub struct Lowered {
    /// The body of the function, an expression block.
    pub body: TokenStream,
    /// Operation count (worst branch).
    pub ops: OpCount,
}

fn count_op(op: &Op, c: &mut OpCount) {
    match op {
        Op::Mul(..) => c.mul += 1,
        Op::Add(..) | Op::Sub(..) => c.add += 1,
        Op::Div(..) => c.div += 1,
        Op::Neg(_) => c.neg += 1,
        Op::Call(..) => c.call += 1,
        _ => {}
    }
}

/// How a target language writes the pieces of a lowered body. One lowering (common
/// subexpressions, shared pairs, branches, the op count) serves every language; a `Syntax`
/// only prints. [`RUST`] is what `kernel!` emits; C99 and JavaScript are the other back ends
/// ([`super::foreign`]).
///
/// The pieces other than calls default to Rust's (what the Rust syntaxes share: [`RUST`],
/// [`LANES`]); a foreign language writes them all.
pub trait Syntax {
    /// A literal number, from its shortest round-trip decimal text (always with `.` or `e`).
    fn lit(&self, text: &str) -> String {
        format!("<T>::lit({text})")
    }
    /// A call (comparisons and `select` included) on printed arguments.
    fn call(&self, f: Func, args: &[String]) -> String;
    /// `name = value` as a statement.
    fn bind(&self, name: &str, value: &str) -> String {
        format!("let {name} = {value};")
    }
    /// `if cond { then } else { otherwise }` around two printed blocks.
    fn branch(&self, cond: &str, then: &str, otherwise: &str) -> String {
        format!("if {cond} {{ {then} }} else {{ {otherwise} }}")
    }
    /// The outputs, ending a block.
    fn outputs(&self, values: &[String]) -> String {
        format!("[{}]", values.join(", "))
    }
}

/// Rust, generic over the scalar `T: Real` (`<T>::lit(2.0)`, `x.atan2(y)`); a block ends in
/// the output array.
pub struct RustSyntax;

/// The Rust syntax.
pub const RUST: RustSyntax = RustSyntax;

impl Syntax for RustSyntax {
    fn call(&self, f: Func, a: &[String]) -> String {
        match f {
            Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne => {
                format!("({} {} {})", a[0], comparison(f), a[1])
            }
            Func::Select => format!("(if {} {{ {} }} else {{ {} }})", a[0], a[1], a[2]),
            Func::Atan2 | Func::Atan1pSqrt | Func::Min | Func::Max => {
                format!("{}.{}({})", a[0], f.name(), a[1])
            }
            _ => format!("{}.{}()", a[0], f.name()),
        }
    }
}

/// Rust over a lane type (`T: Lanes`, `kernels::*_lanes`): as [`RUST`] but for comparisons,
/// which give a mask (`a.lt_mask(b)`), and `select`, which takes one
/// (`<T>::select(m, a, b)`) — no `bool` and no `if`, so one kernel serves four lanes.
pub struct LaneSyntax;

/// The lane syntax.
pub const LANES: LaneSyntax = LaneSyntax;

impl Syntax for LaneSyntax {
    fn call(&self, f: Func, a: &[String]) -> String {
        match f {
            Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne => {
                let name = match f {
                    Func::Lt => "lt",
                    Func::Le => "le",
                    Func::Gt => "gt",
                    Func::Ge => "ge",
                    Func::Eq => "eq",
                    _ => "ne",
                };
                format!("{}.{name}_mask({})", a[0], a[1])
            }
            Func::Select => format!("<T>::select({}, {}, {})", a[0], a[1], a[2]),
            _ => RUST.call(f, a),
        }
    }
}

/// The operator of a comparison call.
pub fn comparison(f: Func) -> &'static str {
    match f {
        Func::Lt => "<",
        Func::Le => "<=",
        Func::Gt => ">",
        Func::Ge => ">=",
        Func::Eq => "==",
        _ => "!=",
    }
}

struct Emitter<'a> {
    syntax: &'a dyn Syntax,
    /// The temporaries' prefix (`t`, or longer where an input is named `t1`).
    prefix: String,
    /// The values referred to by what has been printed (so a scope before a branch binds only
    /// what the arms use).
    used: std::cell::RefCell<std::collections::BTreeSet<Id>>,
}

/// How inner scopes refer to the values of outer ones.
type Names = BTreeMap<Id, String>;

impl Emitter<'_> {
    /// Lowers a body in the context of the outer scopes; returns statements and count.
    fn block(
        &self,
        body: &Body,
        outer: &[&Scope],
        names: &Names,
        outer_exprs: &std::collections::HashMap<Expr, Id>,
    ) -> (String, OpCount) {
        let base = outer.last().map_or(0, |s| s.base + s.ops.len());
        let mut low = Lowering {
            outer: outer.to_vec(),
            scope: Scope {
                base,
                ..Scope::default()
            },
            exprs: outer_exprs.clone(),
        };
        let mut body = body;
        while let Body::Let {
            name,
            value,
            body: rest,
        } = body
        {
            let id = low.lower(value);
            low.exprs.insert(Expr::symbol(name), id);
            body = rest;
        }
        let (roots, arms) = match body {
            Body::Leaf(outs) => (outs.iter().map(|e| low.lower(e)).collect::<Vec<_>>(), None),
            Body::Let { .. } => unreachable!("lets were consumed above"),
            Body::Branch {
                cond,
                then,
                otherwise,
            } => (vec![low.lower(cond)], Some((then, otherwise))),
        };
        let mut scope = low.scope;
        share_pairs(&mut scope);
        let bin = binarize(&scope);
        let roots: Vec<Id> = roots.iter().map(|r| bin.new_id(*r)).collect();
        match arms {
            None => self.emit_scope(&bin, &roots, names),
            Some((then, otherwise)) => {
                let mut exprs = outer_exprs.clone();
                for (e, id) in &low.exprs {
                    exprs.insert(e.clone(), bin.new_id(*id));
                }
                // Every value of this scope gets a name, so the arms can use any of them; only
                // those the arms (or the condition) use are then bound.
                let inner_names = self.name_all(&bin, names);
                let mut scopes = outer.to_vec();
                scopes.push(&bin);
                let before = self.used.take();
                let (t_text, t_ops) = self.block(then, &scopes, &inner_names, &exprs);
                let used_then = self.used.take();
                let (e_text, e_ops) = self.block(otherwise, &scopes, &inner_names, &exprs);
                let mut used = self.used.take();
                used.extend(before);
                used.extend(used_then);
                used.insert(roots[0]);
                *self.used.borrow_mut() = used;
                let (stmts, ops) = self.bind_live(&bin, &inner_names);
                let worst = if t_ops.total() >= e_ops.total() {
                    t_ops
                } else {
                    e_ops
                };
                let mut c = ops;
                c += worst;
                let cond = &inner_names[&roots[0]];
                let branch = self.syntax.branch(cond, &t_text, &e_text);
                (format!("{stmts}{branch}"), c)
            }
        }
    }

    fn name(&self, id: Id) -> String {
        format!("{}{}", self.prefix, id)
    }

    fn op_text(&self, op: &Op, arg: &dyn Fn(Id) -> String) -> String {
        match op {
            Op::Load(name) => name.clone(),
            Op::Lit(t) => self.syntax.lit(t),
            Op::Mul(a, b) => format!("({} * {})", arg(*a), arg(*b)),
            Op::Add(a, b) => format!("({} + {})", arg(*a), arg(*b)),
            Op::Sub(a, b) => format!("({} - {})", arg(*a), arg(*b)),
            Op::Div(a, b) => format!("({} / {})", arg(*a), arg(*b)),
            Op::Neg(a) => format!("(-{})", arg(*a)),
            Op::Call(f, args) => {
                let a: Vec<String> = args.iter().map(|x| arg(*x)).collect();
                self.syntax.call(*f, &a)
            }
            Op::MulN { .. } | Op::AddN(_) | Op::Recip(_) => unreachable!("binarized"),
        }
    }

    /// The name of each value of a scope before a branch: a temporary for an op, the text
    /// itself for a load or literal.
    fn name_all(&self, s: &Scope, names: &Names) -> Names {
        let mut names = names.clone();
        for (i, op) in s.ops.iter().enumerate() {
            let id = s.base + i;
            let n = if matches!(op, Op::Load(_) | Op::Lit(_)) {
                self.op_text(op, &|_| String::new())
            } else {
                self.name(id)
            };
            names.insert(id, n);
        }
        names
    }

    /// Refers to a value by its name, recording the use.
    fn refer(&self, names: &Names, id: Id) -> String {
        self.used.borrow_mut().insert(id);
        names[&id].clone()
    }

    /// Binds the ops of a scope that what was printed after it uses (directly or through
    /// other ops of the scope), in order.
    fn bind_live(&self, s: &Scope, names: &Names) -> (String, OpCount) {
        let mut live = vec![false; s.ops.len()];
        {
            let used = self.used.borrow();
            for (i, l) in live.iter_mut().enumerate() {
                *l = used.contains(&(s.base + i));
            }
        }
        for i in (0..s.ops.len()).rev() {
            if live[i] {
                for c in children(&s.ops[i]) {
                    if c >= s.base {
                        live[c - s.base] = true;
                    }
                }
            }
        }
        let mut stmts = String::new();
        let mut c = OpCount::default();
        for (i, op) in s.ops.iter().enumerate() {
            if !live[i] || matches!(op, Op::Load(_) | Op::Lit(_)) {
                continue;
            }
            count_op(op, &mut c);
            let expr = self.op_text(op, &|x| self.refer(names, x));
            stmts.push_str(&self.syntax.bind(&names[&(s.base + i)], &expr));
            stmts.push(' ');
        }
        (stmts, c)
    }

    /// Emits a scope's live ops, inlining single-use values, then the outputs.
    fn emit_scope(&self, s: &Scope, outs: &[Id], names: &Names) -> (String, OpCount) {
        let mut live = vec![false; s.ops.len()];
        let mut stack: Vec<Id> = outs.to_vec();
        while let Some(id) = stack.pop() {
            if id < s.base || live[id - s.base] {
                continue;
            }
            live[id - s.base] = true;
            stack.extend(children(&s.ops[id - s.base]));
        }
        let mut uses = vec![0usize; s.ops.len()];
        for (i, op) in s.ops.iter().enumerate() {
            if live[i] {
                for c in children(op) {
                    if c >= s.base {
                        uses[c - s.base] += 1;
                    }
                }
            }
        }
        for o in outs {
            if *o >= s.base {
                uses[*o - s.base] += 2;
            }
        }
        let mut c = OpCount::default();
        let mut stmts = String::new();
        let mut names = names.clone();
        for (i, op) in s.ops.iter().enumerate() {
            if !live[i] {
                continue;
            }
            let id = s.base + i;
            count_op(op, &mut c);
            let expr = self.op_text(op, &|x| self.refer(&names, x));
            let trivial = matches!(op, Op::Load(_) | Op::Lit(_));
            if uses[i] <= 1 || trivial {
                names.insert(id, expr);
            } else {
                let n = self.name(id);
                stmts.push_str(&self.syntax.bind(&n, &expr));
                stmts.push(' ');
                names.insert(id, n);
            }
        }
        let out: Vec<String> = outs.iter().map(|o| self.refer(&names, *o)).collect();
        stmts.push_str(&self.syntax.outputs(&out));
        (stmts, c)
    }
}

fn children(op: &Op) -> Vec<Id> {
    match op {
        Op::Load(_) | Op::Lit(_) => vec![],
        Op::Mul(a, b) | Op::Add(a, b) | Op::Sub(a, b) | Op::Div(a, b) => vec![*a, *b],
        Op::Neg(a) => vec![*a],
        Op::Call(_, a) => a.clone(),
        Op::Recip(a) => vec![*a],
        Op::MulN { num, den, .. } => num.iter().chain(den).copied().collect(),
        Op::AddN(ts) => ts.iter().map(|t| t.1).collect(),
    }
}

/// Where an expression stands: as a number, or as a condition (a branch's, or the first
/// argument of `select`).
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum Position {
    Value,
    Condition,
}

/// The body with every truth value in its place: a comparison used as a number (an output,
/// an operand: `(a > b) + 1`, MATLAB's 1 or 0) becomes `select(cmp, 1, 0)`, and a number used
/// as a condition becomes `x ≠ 0` — so no back end prints a `bool` where a number is
/// expected, or a number where a `bool` is (`rustcode(a > b)` did not compile).
fn truth_in_place(body: &Body) -> Body {
    fn walk(
        e: &Expr,
        at: Position,
        memo: &mut std::collections::HashMap<(Expr, Position), Expr>,
    ) -> Expr {
        if let Some(v) = memo.get(&(e.clone(), at)) {
            return v.clone();
        }
        let rebuilt = match e.node() {
            Node::Call(Func::Select, a) => Expr::call(
                Func::Select,
                vec![
                    walk(&a[0], Position::Condition, memo),
                    walk(&a[1], Position::Value, memo),
                    walk(&a[2], Position::Value, memo),
                ],
            ),
            _ => {
                let ch: Vec<Expr> = e
                    .children()
                    .iter()
                    .map(|c| walk(c, Position::Value, memo))
                    .collect();
                if ch.is_empty() {
                    e.clone()
                } else {
                    e.with_children(ch)
                }
            }
        };
        let comparison = matches!(rebuilt.node(), Node::Call(f, _) if f.is_comparison());
        let v = match (at, comparison) {
            (Position::Value, true) => {
                Expr::call(Func::Select, vec![rebuilt, Expr::one(), Expr::zero()])
            }
            (Position::Condition, false) => Expr::call(Func::Ne, vec![rebuilt, Expr::zero()]),
            _ => rebuilt,
        };
        memo.insert((e.clone(), at), v.clone());
        v
    }
    fn body_walk(b: &Body, memo: &mut std::collections::HashMap<(Expr, Position), Expr>) -> Body {
        match b {
            Body::Leaf(v) => Body::Leaf(v.iter().map(|e| walk(e, Position::Value, memo)).collect()),
            Body::Let { name, value, body } => Body::Let {
                name: name.clone(),
                value: walk(value, Position::Value, memo),
                body: Box::new(body_walk(body, memo)),
            },
            Body::Branch {
                cond,
                then,
                otherwise,
            } => Body::Branch {
                cond: walk(cond, Position::Condition, memo),
                then: Box::new(body_walk(then, memo)),
                otherwise: Box::new(body_walk(otherwise, memo)),
            },
        }
    }
    body_walk(body, &mut Default::default())
}

/// Lowers a body to the statements of a function body in `syntax`, ending in its outputs
/// (every branch ends in them), and the op count of the worst branch.
pub fn lower_to(body: &Body, syntax: &dyn Syntax) -> (String, OpCount) {
    lower_to_avoiding(body, syntax, &Default::default())
}

/// [`lower_to`], the temporaries also clear of `names` (what the function prints besides the
/// body's symbols: its array parameters' own names, in C and JavaScript).
pub fn lower_to_avoiding(
    body: &Body,
    syntax: &dyn Syntax,
    names: &std::collections::BTreeSet<String>,
) -> (String, OpCount) {
    let body = &truth_in_place(body);
    // A temporary may never take the name of an input (`t1` as a parameter would otherwise
    // be shadowed by the first temporary): the prefix grows until no input has its form.
    let mut inputs = names.clone();
    body.symbols(&mut inputs);
    let mut prefix = "t".to_string();
    while inputs.iter().any(|n| {
        n.strip_prefix(prefix.as_str())
            .is_some_and(|d| !d.is_empty() && d.chars().all(|c| c.is_ascii_digit()))
    }) {
        prefix.push('_');
    }
    let e = Emitter {
        syntax,
        prefix,
        used: Default::default(),
    };
    e.block(body, &[], &Names::new(), &std::collections::HashMap::new())
}

/// The functions a lowered body calls (comparisons and `select` included), each once, in
/// the order first called: what decides whether a kernel has a lane form (only the
/// functions a lane type has).
///
/// ```
/// use pose_sym::codegen::emit::{calls, Body};
/// use pose_sym::{Expr, Func};
/// let th = Expr::sym("theta");
/// let body = Body::Leaf(vec![th.cos(), th.sin() * th.cos()]);
/// assert_eq!(calls(&body), [Func::Cos, Func::Sin]);
/// ```
pub fn calls(body: &Body) -> Vec<Func> {
    struct Probe(std::cell::RefCell<Vec<Func>>);
    impl Syntax for Probe {
        fn call(&self, f: Func, args: &[String]) -> String {
            let mut seen = self.0.borrow_mut();
            if !seen.contains(&f) {
                seen.push(f);
            }
            RUST.call(f, args)
        }
    }
    let probe = Probe(Default::default());
    lower_to(body, &probe);
    probe.0.into_inner()
}

/// Lowers a body to the tokens of a Rust function body (an expression block ending in the
/// output array), generic over the scalar `T`.
pub fn lower(body: &Body) -> Lowered {
    lower_in(body, &RUST)
}

/// [`lower`] in a Rust syntax: [`RUST`], or [`LANES`] for a lane kernel.
pub fn lower_in(body: &Body, syntax: &dyn Syntax) -> Lowered {
    let (text, ops) = lower_to(body, syntax);
    let body = format!("{{ {text} }}")
        .parse()
        .expect("the Rust syntaxes print valid tokens");
    Lowered { body, ops }
}
