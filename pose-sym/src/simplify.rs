//! The simplifier: an egg e-graph whose class analysis is the polynomial normal form.
//!
//! Following design.md §2, no associativity, commutativity, distribution or Pythagoras rewrite
//! is needed. Instead:
//!
//! 1. every e-class carries the normal form of its terms ([`crate::poly`]); `modify` unions any
//!    two classes with the same normal form, links classes whose forms are constant multiples,
//!    and folds constant classes to a number — so polynomial identities in independent angles
//!    are *decided*;
//! 2. compact candidates (`sin`/`cos` of integer multiples and of sums and differences of the
//!    input's angles, and a form collected over the non-trigonometric factors) are seeded only
//!    where their normal form matches a class, which keeps the e-graph to a few hundred nodes;
//! 3. rules for what polynomials cannot say — `atan2`, `asin`, `acos`, `sqrt`, `abs`, `sign`,
//!    `min`, `max`, comparisons and `select` — fire only when [`Assumptions::bound`] proves the
//!    sign or range they need;
//! 4. extraction is canonical: cost = (operation count, tree size), ties broken by the
//!    name-based order of [`crate::expr::cmp_expr`], never by e-class ids. The loop stops on
//!    node, round and work limits (work counted in normal-form atom operations, see
//!    [`crate::poly::Ctx`]), never on wall-clock time, so the output is byte-identical on
//!    every run and machine.

use crate::assume::{Assumptions, Interval};
use crate::expr::{cmp_expr, Expr, Func, Node};
use crate::fxhash::{FxHashMap, FxHashSet};
use crate::ops;
use crate::poly::{poly_expr, Atom, Ctx, Mono, Op, Poly};
use crate::rational::Rat;
use egg::{Analysis, DidMerge, EGraph, Id, Language};
use std::cmp::Ordering;
use std::f64::consts::PI;
use std::sync::Arc;

thread_local! {
    /// The clock egg's rebuild log reads (see [`Simplifier::simplify_all`]).
    static MOCK_CLOCK: quanta::Clock = quanta::Clock::mock().0;
}

/// The default work limit: about seventy times what the chapter's hardest identity spends
/// (RᵀR of rpy2r entry by entry: about 1,400), and a few tenths of a second of normal-form
/// arithmetic at worst.
pub const DEFAULT_WORK_LIMIT: u64 = 100_000;

/// With at most this many base angles, sums and differences of pairs are candidates.
const MAX_PAIRED_ANGLES: usize = 10;

/// With at most this many base angles, sums and differences of triples are candidates.
const MAX_TRIPLED_ANGLES: usize = 6;

/// The normal forms of the outputs with at most this many terms are offered, expanded, as
/// candidates.
const MAX_EXPANDED_TERMS: usize = 16;

/// An e-graph node: an [`Op`] over child e-classes.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ENode {
    /// A constant.
    Num(Rat),
    /// π.
    Pi,
    /// A symbol.
    Sym(crate::expr::Symbol),
    /// A sum of the children.
    Add(Vec<Id>),
    /// A product of the children.
    Mul(Vec<Id>),
    /// An integer power of the one child.
    Pow([Id; 1], i32),
    /// A call.
    Call(Func, Vec<Id>),
}

impl ENode {
    fn op(&self) -> Op {
        match self {
            ENode::Num(r) => Op::Num(*r),
            ENode::Pi => Op::Pi,
            ENode::Sym(s) => Op::Sym(s.clone()),
            ENode::Add(_) => Op::Add,
            ENode::Mul(_) => Op::Mul,
            ENode::Pow(_, k) => Op::Pow(*k),
            ENode::Call(f, _) => Op::Call(*f),
        }
    }
}

impl Language for ENode {
    type Discriminant = Op;

    fn discriminant(&self) -> Op {
        self.op()
    }

    fn matches(&self, other: &Self) -> bool {
        self.op() == other.op() && self.children().len() == other.children().len()
    }

    fn children(&self) -> &[Id] {
        match self {
            ENode::Num(_) | ENode::Pi | ENode::Sym(_) => &[],
            ENode::Add(v) | ENode::Mul(v) | ENode::Call(_, v) => v,
            ENode::Pow(v, _) => v,
        }
    }

    fn children_mut(&mut self) -> &mut [Id] {
        match self {
            ENode::Num(_) | ENode::Pi | ENode::Sym(_) => &mut [],
            ENode::Add(v) | ENode::Mul(v) | ENode::Call(_, v) => v,
            ENode::Pow(v, _) => v,
        }
    }
}

/// The data of an e-class: the normal form of its terms (`None` if too large to compute).
#[derive(Debug, Clone)]
pub struct ClassData {
    /// The normal form (shared: classes and rules read it without copying).
    pub nf: Option<Arc<Poly>>,
}

/// The normal-form analysis, with the index that makes equal forms one class.
#[derive(Debug, Default)]
pub struct NfAnalysis {
    ctx: Ctx,
    index: FxHashMap<Poly, (Id, Rat)>,
    candidates: FxHashMap<Poly, (Expr, Rat)>,
    seeded: FxHashSet<Poly>,
}

fn opaque_atoms(p: &Poly) -> usize {
    p.atoms()
        .iter()
        .filter(|a| matches!(***a, Atom::Fun(..) | Atom::Recip(_)))
        .count()
}

/// Which of two equal normal forms a merged class keeps: the one with fewer opaque atoms,
/// then fewer terms, then the smaller in the structural order.
fn better_nf(a: &Poly, b: &Poly) -> bool {
    (opaque_atoms(a), a.len(), a) < (opaque_atoms(b), b.len(), b)
}

impl Analysis<ENode> for NfAnalysis {
    type Data = ClassData;

    fn make(egraph: &mut EGraph<ENode, Self>, enode: &ENode, _id: Id) -> ClassData {
        let kids: Option<Vec<Arc<Poly>>> = enode
            .children()
            .iter()
            .map(|c| egraph[*c].data.nf.clone())
            .collect();
        let nf = kids.and_then(|k| {
            let refs: Vec<&Poly> = k.iter().map(|p| &**p).collect();
            egraph.analysis.ctx.nf_op(&enode.op(), &refs)
        });
        ClassData {
            nf: nf.map(Arc::new),
        }
    }

    fn merge(&mut self, to: &mut ClassData, from: ClassData) -> DidMerge {
        match (&to.nf, from.nf) {
            (None, None) => DidMerge(false, false),
            (None, Some(f)) => {
                to.nf = Some(f);
                DidMerge(true, false)
            }
            (Some(_), None) => DidMerge(false, true),
            (Some(t), Some(f)) => {
                if *t == f {
                    DidMerge(false, false)
                } else if better_nf(&f, t) {
                    to.nf = Some(f);
                    DidMerge(true, true)
                } else {
                    DidMerge(false, true)
                }
            }
        }
    }

    fn modify(egraph: &mut EGraph<ENode, Self>, id: Id) {
        let Some(nf) = egraph[id].data.nf.clone() else {
            return;
        };
        // Indexing a class costs its normal form's size (the primitive part, its hash).
        if egraph.analysis.ctx.charge(nf.weight()).is_none() {
            return;
        }
        if let Some(c) = nf.as_const() {
            let n = egraph.add(ENode::Num(c));
            egraph.union(id, n);
            return;
        }
        let Some((prim, lc)) = nf.primitive() else {
            return;
        };
        match egraph.analysis.index.get(&prim).copied() {
            Some((other, lc2)) => {
                if egraph.find(other) != egraph.find(id) {
                    if let Some(ratio) = lc.checked_div(lc2) {
                        link(egraph, id, other, ratio);
                    }
                }
            }
            None => {
                egraph.analysis.index.insert(prim.clone(), (id, lc));
            }
        }
        seed(egraph, id);
    }
}

/// Adds the candidate whose normal form matches class `id`'s, once.
fn seed(egraph: &mut EGraph<ENode, NfAnalysis>, id: Id) {
    let Some(nf) = egraph[id].data.nf.clone() else {
        return;
    };
    let Some((prim, _)) = nf.primitive() else {
        return;
    };
    if egraph.analysis.candidates.contains_key(&prim) && egraph.analysis.seeded.insert(prim.clone())
    {
        let (cand, _) = egraph.analysis.candidates[&prim].clone();
        // The candidate's own class finds `prim` in the index and is linked to this one.
        add_expr(egraph, &cand, &mut FxHashMap::default());
    }
}

/// Records `a = ratio · b` (and `b = a / ratio`, so either side can be extracted through
/// the other).
fn link(egraph: &mut EGraph<ENode, NfAnalysis>, a: Id, b: Id, ratio: Rat) {
    if ratio.is_one() {
        egraph.union(a, b);
        return;
    }
    let Some(inv) = Rat::ONE.checked_div(ratio) else {
        return;
    };
    let k = egraph.add(ENode::Num(ratio));
    let m = egraph.add(ENode::Mul(vec![k, b]));
    egraph.union(a, m);
    let k = egraph.add(ENode::Num(inv));
    let m = egraph.add(ENode::Mul(vec![k, a]));
    egraph.union(b, m);
}

fn add_expr(
    egraph: &mut EGraph<ENode, NfAnalysis>,
    e: &Expr,
    memo: &mut FxHashMap<Expr, Id>,
) -> Id {
    if let Some(id) = memo.get(e) {
        return *id;
    }
    let kids: Vec<Id> = e
        .children()
        .iter()
        .map(|c| add_expr(egraph, c, memo))
        .collect();
    let node = match e.node() {
        Node::Num(r) => ENode::Num(*r),
        Node::Pi => ENode::Pi,
        Node::Sym(s) => ENode::Sym(s.clone()),
        Node::Add(_) => ENode::Add(kids),
        Node::Mul(_) => ENode::Mul(kids),
        Node::Pow(_, k) => ENode::Pow([kids[0]], *k),
        Node::Call(f, _) => ENode::Call(*f, kids),
    };
    let id = egraph.add(node);
    memo.insert(e.clone(), id);
    id
}

/// Why the simplifier stopped before it ran out of things to try.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Limit {
    /// The e-graph reached this many nodes.
    Nodes(usize),
    /// This many rounds of rules ran without the e-graph settling.
    Rounds(usize),
    /// The normal forms spent this much work (monomial operations, see [`crate::poly::Ctx`]).
    Work(u64),
    /// The simplification spent this share of the work budget ([`crate::budget`]): nodes
    /// built and compared.
    Budget(u64),
}

/// The share of the work budget ([`crate::budget`]) one simplification may spend: the
/// heaviest of the chapter's and the suite's use under 200,000.
pub const SIMPLIFY_WORK: u64 = 5_000_000;

impl std::fmt::Display for Limit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Limit::Nodes(n) => write!(f, "node limit of {n} e-nodes reached"),
            Limit::Rounds(n) => write!(f, "round limit of {n} rounds reached"),
            Limit::Work(n) => write!(f, "work limit of {n} normal-form operations reached"),
            Limit::Budget(n) => write!(f, "work budget of {n} expression operations spent"),
        }
    }
}

/// What a simplification did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Report {
    /// Operations in the input (design.md §3 counting).
    pub ops_before: usize,
    /// Operations in the output.
    pub ops_after: usize,
    /// E-nodes in the final e-graph.
    pub egraph_nodes: usize,
    /// E-classes in the final e-graph.
    pub egraph_classes: usize,
    /// Rounds of rules run.
    pub rounds: usize,
    /// Set when a limit stopped the search; the output is then the best form found.
    pub limit: Option<Limit>,
    /// Set when a normal form was abandoned for size (the output is still correct).
    pub gave_up_normal_form: bool,
    /// The work the normal forms spent (see [`Simplifier::work_limit`]).
    pub work: u64,
}

impl Report {
    /// Whether a limit was hit.
    pub fn limit_hit(&self) -> bool {
        self.limit.is_some()
    }
}

/// The result of simplifying a list of expressions.
#[derive(Clone, Debug)]
pub struct Simplified {
    /// The simplified expressions, in input order.
    pub exprs: Vec<Expr>,
    /// What happened.
    pub report: Report,
}

/// The result of simplifying a matrix.
#[derive(Clone, Debug)]
pub struct SimplifiedMatrix {
    /// The simplified matrix.
    pub matrix: crate::matrix::Matrix,
    /// What happened.
    pub report: Report,
}

/// A configured simplifier.
///
/// ```
/// use pose_sym::{simplify::Simplifier, Expr};
/// let (a, b) = (Expr::sym("a"), Expr::sym("b"));
/// let e = a.cos() * b.cos() - a.sin() * b.sin();
/// assert_eq!(Simplifier::new().simplify(&e).to_string(), "cos(a + b)");
/// ```
#[derive(Clone, Debug)]
pub struct Simplifier {
    /// What is assumed about the symbols.
    pub assumptions: Assumptions,
    /// Stop once the e-graph has this many nodes.
    pub node_limit: usize,
    /// Stop after this many rounds of rules.
    pub round_limit: usize,
    /// Stop once the normal forms have spent this much work (atom operations): what bounds
    /// the cost of any input, deterministically.
    pub work_limit: u64,
}

impl Default for Simplifier {
    fn default() -> Self {
        Simplifier::new()
    }
}

struct AngleCand {
    angle: Expr,
    sin: Poly,
    cos: Poly,
    range: Interval,
}

impl Simplifier {
    /// A simplifier with no assumptions and the default limits.
    pub fn new() -> Simplifier {
        Simplifier {
            assumptions: Assumptions::new(),
            node_limit: 20_000,
            round_limit: 12,
            work_limit: DEFAULT_WORK_LIMIT,
        }
    }

    /// A simplifier with these assumptions.
    pub fn with_assumptions(assumptions: Assumptions) -> Simplifier {
        Simplifier {
            assumptions,
            ..Simplifier::new()
        }
    }

    /// Simplifies one expression.
    pub fn simplify(&self, e: &Expr) -> Expr {
        self.simplify_all(std::slice::from_ref(e))
            .exprs
            .pop()
            .unwrap_or_else(|| e.clone())
    }

    /// Simplifies a matrix: first at the matrix level, then every entry in one e-graph.
    ///
    /// A matrix built from the chapter's constructors carries its reduced product of
    /// generators ([`crate::word`]): when that is empty (`RᵀR`, `T·T⁻¹` of any chain) the
    /// answer is the identity without a look at the entries; when factors merged
    /// (`rotz(a)·rotz(b)` → `rotz(a + b)`) the entries simplified are those of the reduced
    /// product, whichever has fewer operations.
    ///
    /// ```
    /// use pose_sym::{construct::*, simplify::Simplifier, matrix::Matrix, Expr};
    /// let mut r = Matrix::identity(3);
    /// for i in 0..40 {
    ///     r = &r * &rot_axis([Axis::X, Axis::Y, Axis::Z][i % 3], &Expr::sym(&format!("a{i}")));
    /// }
    /// let out = Simplifier::new().simplify_matrix(&(&r.transpose() * &r));
    /// assert_eq!(out.matrix, Matrix::identity(3));
    /// assert!(!out.report.limit_hit());
    /// ```
    pub fn simplify_matrix(&self, m: &crate::matrix::Matrix) -> SimplifiedMatrix {
        let ops_of = |m: &crate::matrix::Matrix| ops::total_of(m.entries());
        let mut input = m.clone();
        if let Some(w) = m.known_word() {
            if w.is_empty() {
                return SimplifiedMatrix {
                    matrix: crate::matrix::Matrix::identity(m.rows()).with_kind(m.kind()),
                    report: Report {
                        ops_before: ops_of(m),
                        ..Report::default()
                    },
                };
            }
            if w.is_reduced() {
                let reduced = w.to_matrix();
                if ops_of(&reduced) < ops_of(m) {
                    input = reduced;
                }
            }
        }
        let mut s = self.simplify_all(input.entries());
        s.report.ops_before = ops_of(m);
        SimplifiedMatrix {
            matrix: m.with_entries(s.exprs),
            report: s.report,
        }
    }

    /// Simplifies several expressions together (they share one e-graph and its discoveries).
    pub fn simplify_all(&self, es: &[Expr]) -> Simplified {
        // egg times every rebuild for its log through quanta, whose first clock calibrates the
        // CPU counter for about a millisecond — the whole per-call floor of a small task in a
        // fresh process. The simplifier's decisions never read that clock, so egg gets a mock.
        // Its own share of the work budget, at most what the task has left: past it (nested
        // functions make comparing normal forms exponential) the input is the answer, as at
        // any other limit.
        let run = || MOCK_CLOCK.with(|c| quanta::with_clock(c, || self.simplify_all_clocked(es)));
        match crate::budget::within(SIMPLIFY_WORK, run) {
            Ok(s) => s,
            Err(_) => Simplified {
                exprs: es.to_vec(),
                report: Report {
                    ops_before: ops::total_of(es),
                    ops_after: ops::total_of(es),
                    limit: Some(Limit::Budget(SIMPLIFY_WORK)),
                    ..Report::default()
                },
            },
        }
    }

    fn simplify_all_clocked(&self, es: &[Expr]) -> Simplified {
        let mut ctx = Ctx::for_exprs(es.iter()).with_budget(self.work_limit);
        for (l, r) in self.assumptions.relations() {
            ctx.add_relation(l, r);
        }
        let mut egraph = EGraph::new(NfAnalysis {
            ctx,
            ..NfAnalysis::default()
        });
        let mut memo = FxHashMap::default();
        let roots: Vec<Id> = es
            .iter()
            .map(|e| add_expr(&mut egraph, e, &mut memo))
            .collect();
        egraph.rebuild();

        let mut report = Report {
            ops_before: ops::total_of(es),
            ..Report::default()
        };
        // Outputs whose normal forms are all constants (det R, every entry of RᵀR) are
        // decided: no candidate angles are needed.
        let decided = roots.iter().all(|r| {
            egraph[*r]
                .data
                .nf
                .as_ref()
                .is_some_and(|p| p.as_const().is_some())
        });
        let angles = if decided {
            Vec::new()
        } else {
            self.candidate_angles(&egraph.analysis.ctx)
        };
        for a in &angles {
            for (f, p) in [(a.angle.sin(), &a.sin), (a.angle.cos(), &a.cos)] {
                if let Some((prim, lc)) = p.primitive() {
                    if p.as_const().is_none() {
                        egraph.analysis.candidates.entry(prim).or_insert((f, lc));
                    }
                }
            }
        }
        // Seed the candidates that match a class already present (later classes are seeded
        // by the analysis as they appear).
        let present: Vec<Id> = egraph.classes().map(|c| c.id).collect();
        for id in present {
            seed(&mut egraph, id);
        }
        egraph.rebuild();
        let mut collected: FxHashSet<Arc<Poly>> = FxHashSet::default();
        loop {
            if report.rounds >= self.round_limit {
                report.limit = Some(Limit::Rounds(self.round_limit));
                break;
            }
            if egraph.total_number_of_nodes() > self.node_limit {
                report.limit = Some(Limit::Nodes(self.node_limit));
                break;
            }
            if egraph.analysis.ctx.exhausted() {
                report.limit = Some(Limit::Work(self.work_limit));
                break;
            }
            report.rounds += 1;
            let before = (egraph.total_number_of_nodes(), egraph.number_of_classes());
            let root_set: FxHashSet<Id> = roots.iter().map(|r| egraph.find(*r)).collect();
            let mut found: Vec<(Id, Expr)> = Vec::new();
            for class in egraph.classes() {
                for node in &class.nodes {
                    if let ENode::Call(f, args) = node {
                        if let Some(e) = self.rule(&egraph, *f, args, &angles) {
                            found.push((class.id, e));
                        }
                    }
                }
                // For the outputs: the reduced normal form itself (with side relations applied
                // it can be the cheapest form) and its collection over non-trig factors.
                if let Some(nf) = &class.data.nf {
                    if root_set.contains(&class.id) && !collected.contains(&**nf) {
                        if nf.len() <= MAX_EXPANDED_TERMS {
                            found.push((class.id, poly_expr(nf)));
                        }
                        if let Some(e) = collect_form(nf) {
                            found.push((class.id, e));
                        }
                    }
                }
            }
            for class in egraph.classes() {
                if let Some(nf) = &class.data.nf {
                    collected.insert(nf.clone());
                }
            }
            for (id, e) in found {
                let nid = add_expr(&mut egraph, &e, &mut memo);
                egraph.union(id, nid);
            }
            egraph.rebuild();
            let after = (egraph.total_number_of_nodes(), egraph.number_of_classes());
            if after == before {
                break;
            }
        }
        if report.limit.is_none() && egraph.analysis.ctx.exhausted() {
            report.limit = Some(Limit::Work(self.work_limit));
        }
        report.work = egraph.analysis.ctx.work();
        report.gave_up_normal_form = egraph.analysis.ctx.gave_up.get();
        let best = extract(&egraph);
        let exprs: Vec<Expr> = roots
            .iter()
            .zip(es)
            .map(|(r, e)| {
                best.get(&egraph.find(*r))
                    .map(|(_, x)| x.clone())
                    .unwrap_or_else(|| e.clone())
            })
            .collect();
        report.ops_after = ops::total_of(&exprs);
        report.egraph_nodes = egraph.total_number_of_nodes();
        report.egraph_classes = egraph.number_of_classes();
        Simplified { exprs, report }
    }

    /// Integer multiples, sums and differences of the base angles of the input.
    fn candidate_angles(&self, ctx: &Ctx) -> Vec<AngleCand> {
        let pi_mono = Mono(vec![(crate::poly::Hashed::new(Atom::Pi), 1)]);
        let bases: Vec<Expr> = ctx
            .bases()
            .filter(|(m, _)| **m != pi_mono && !m.is_one())
            .map(|(m, d)| {
                crate::poly::angle_expr(&crate::poly::Angle {
                    base: m.clone(),
                    den: d,
                })
            })
            .collect();
        let mut list: Vec<Expr> = Vec::new();
        let n = bases.len();
        for (i, a) in bases.iter().enumerate() {
            for k in 1..=3 {
                list.push(Expr::int(k) * a);
            }
            // Sums of pairs and triples are quadratic and cubic in the number of angles: past
            // a few angles they cost more than they find (a chain of 40 rotations has 4,800).
            if n <= MAX_PAIRED_ANGLES {
                for b in &bases[i + 1..] {
                    for (p, q) in [(1, 1), (1, -1), (2, 1), (2, -1), (1, 2), (1, -2)] {
                        list.push(Expr::int(p) * a + Expr::int(q) * b);
                    }
                }
            }
            if n <= MAX_TRIPLED_ANGLES {
                for (j, b) in bases.iter().enumerate().skip(i + 1) {
                    for c in &bases[j + 1..] {
                        for (q, r) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
                            list.push(a + Expr::int(q) * b + Expr::int(r) * c);
                        }
                    }
                }
            }
        }
        list.sort_by(cmp_expr);
        list.dedup();
        // The candidates share their base angles: one bounder bounds each shared node once.
        let mut bounder = self.assumptions.bounder();
        list.into_iter()
            .filter_map(|angle| {
                let p = ctx.nf(&angle)?;
                let (sin, cos) = ctx.trig(&p)?;
                let range = bounder.bound(&angle);
                Some(AngleCand {
                    angle,
                    sin,
                    cos,
                    range,
                })
            })
            .collect()
    }

    fn bound_nf(&self, p: &Poly) -> Interval {
        self.assumptions.bound(&poly_expr(p))
    }

    /// One rule for a call node whose meaning the normal form cannot express.
    fn rule(
        &self,
        egraph: &EGraph<ENode, NfAnalysis>,
        f: Func,
        args: &[Id],
        angles: &[AngleCand],
    ) -> Option<Expr> {
        let nf = |i: usize| egraph[args[i]].data.nf.as_deref().cloned();
        let ctx = &egraph.analysis.ctx;
        let half_pi = || Expr::pi() / Expr::int(2);
        match f {
            Func::Atan2 => {
                let (y, x) = (nf(0)?, nf(1)?);
                let (by, bx) = (self.bound_nf(&y), self.bound_nf(&x));
                if x.is_zero() {
                    return if by.is_positive() {
                        Some(half_pi())
                    } else if by.is_negative() {
                        Some(-half_pi())
                    } else {
                        None
                    };
                }
                if y.is_zero() {
                    return if bx.is_positive() {
                        Some(Expr::zero())
                    } else if bx.is_negative() {
                        Some(Expr::pi())
                    } else {
                        None
                    };
                }
                let full = Interval::new(-PI, true, PI, false);
                for a in angles {
                    // y = k sin L and x = k cos L exactly when y cos L = x sin L; then
                    // k = y sin L + x cos L.
                    if ctx.mul(&y, &a.cos)? != ctx.mul(&x, &a.sin)? {
                        continue;
                    }
                    let k = ctx.mul(&y, &a.sin)?.add(&ctx.mul(&x, &a.cos)?)?;
                    let bk = self.bound_nf(&k);
                    if bk.is_positive() && a.range.within(&full) {
                        return Some(a.angle.clone());
                    }
                    if bk.is_negative() {
                        if a.range.within(&Interval::new(-PI, true, 0.0, false)) {
                            return Some(&a.angle + Expr::pi());
                        }
                        if a.range.within(&Interval::new(0.0, true, PI, false)) {
                            return Some(&a.angle - Expr::pi());
                        }
                    }
                }
                None
            }
            Func::Asin | Func::Acos => {
                let y = nf(0)?;
                let (target, sign_ok) = if f == Func::Asin {
                    (Interval::closed(-PI / 2.0, PI / 2.0), true)
                } else {
                    (Interval::closed(0.0, PI), false)
                };
                for a in angles {
                    let v = if f == Func::Asin { &a.sin } else { &a.cos };
                    if *v == y && a.range.within(&target) {
                        return Some(a.angle.clone());
                    }
                    if sign_ok && v.scale(Rat::MINUS_ONE)? == y && a.range.within(&target) {
                        return Some(-&a.angle);
                    }
                }
                None
            }
            Func::Sqrt => {
                let p = nf(0)?;
                self.square_root(ctx, &p)
            }
            Func::Abs | Func::Sign => {
                let b = self.bound_nf(&nf(0)?);
                let child = poly_expr(&nf(0)?);
                match f {
                    Func::Abs if b.is_nonneg() => Some(child),
                    Func::Abs if b.is_nonpos() => Some(-child),
                    Func::Sign if b.is_positive() => Some(Expr::one()),
                    Func::Sign if b.is_negative() => Some(Expr::int(-1)),
                    _ => None,
                }
            }
            Func::Min | Func::Max => {
                let d = self.bound_nf(&nf(0)?.sub(&nf(1)?)?);
                let (a, b) = (poly_expr(&nf(0)?), poly_expr(&nf(1)?));
                let first_smaller = if d.is_nonpos() {
                    true
                } else if d.is_nonneg() {
                    false
                } else {
                    return None;
                };
                Some(if (f == Func::Min) == first_smaller {
                    a
                } else {
                    b
                })
            }
            Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne => {
                let diff = nf(0)?.sub(&nf(1)?)?;
                let d = self.bound_nf(&diff);
                let (neg, zero, pos) = (d.is_negative(), diff.is_zero(), d.is_positive());
                let t = match f {
                    Func::Lt if neg || zero || d.is_nonneg() => neg,
                    Func::Le if neg || zero || pos || d.is_nonpos() => !pos,
                    Func::Gt if pos || zero || d.is_nonpos() => pos,
                    Func::Ge if neg || zero || pos || d.is_nonneg() => !neg,
                    Func::Eq if zero || neg || pos => zero,
                    Func::Ne if zero || neg || pos => !zero,
                    _ => return None,
                };
                Some(Expr::int(t as i64))
            }
            Func::Select => {
                let c = nf(0)?.as_const()?;
                let pick = if c.is_zero() { nf(2)? } else { nf(1)? };
                Some(poly_expr(&pick))
            }
            Func::Sin
            | Func::Cos
            | Func::Tan
            | Func::CosSqrt
            | Func::SincSqrt
            | Func::Atan1pSqrt => None,
        }
    }

    /// `sqrt(p)` as `sqrt(λ)·|q|` when `p = λ q²` for a product `q` of the atoms of `p`
    /// (with `sin`/`cos` of each angle as alternatives).
    fn square_root(&self, ctx: &Ctx, p: &Poly) -> Option<Expr> {
        let (prim, lc) = p.primitive()?;
        let mut choices: Vec<Vec<(Expr, Poly)>> = Vec::new();
        let mut angles_done: FxHashSet<crate::poly::Angle> = FxHashSet::default();
        for a in p.atoms() {
            match &*a {
                Atom::Sin(ang) | Atom::Cos(ang) => {
                    if angles_done.insert(ang.clone()) {
                        let s = Poly::atom(Atom::Sin(ang.clone()));
                        let c = Poly::atom(Atom::Cos(ang.clone()));
                        choices.push(vec![
                            (Expr::one(), Poly::constant(Rat::ONE)),
                            (crate::poly::atom_expr(&Atom::Sin(ang.clone())), s),
                            (crate::poly::atom_expr(&Atom::Cos(ang.clone())), c),
                        ]);
                    }
                }
                other => {
                    let maxe = p
                        .0
                        .keys()
                        .flat_map(|m| m.0.iter().filter(|(b, _)| **b == *other).map(|(_, e)| *e))
                        .max()
                        .unwrap_or(0);
                    let mut v = vec![(Expr::one(), Poly::constant(Rat::ONE))];
                    let at = Poly::atom(other.clone());
                    for e in 1..=(maxe / 2).min(3) {
                        v.push((crate::poly::atom_expr(other).powi(e), ctx.pow(&at, e)?));
                    }
                    choices.push(v);
                }
            }
        }
        let total: usize = choices.iter().map(Vec::len).product();
        if total > 729 {
            return None;
        }
        for idx in 0..total {
            let mut rest = idx;
            let mut q_expr = Expr::one();
            let mut q = Poly::constant(Rat::ONE);
            for ch in &choices {
                let (e, pq) = &ch[rest % ch.len()];
                rest /= ch.len();
                q_expr = q_expr * e;
                q = ctx.mul(&q, pq)?;
            }
            let q2 = ctx.mul(&q, &q)?;
            let Some((prim2, lc2)) = q2.primitive() else {
                continue;
            };
            if prim2 != prim {
                continue;
            }
            let lambda = lc.checked_div(lc2)?;
            if lambda.is_negative() {
                return None;
            }
            return Some(match lambda.sqrt_exact() {
                Some(r) => Expr::num(r) * q_expr.abs(),
                None => Expr::num(lambda).sqrt() * q_expr.abs(),
            });
        }
        None
    }
}

/// The polynomial collected over its non-trigonometric factors, e.g.
/// `x·cos a·cos b − x·sin a·sin b + y` → `x·(cos a cos b − sin a sin b) + y`, whose
/// trigonometric coefficients are then matched against the candidates.
fn collect_form(p: &Poly) -> Option<Expr> {
    let is_trig = |a: &Atom| matches!(a, Atom::Sin(_) | Atom::Cos(_));
    let mut groups: std::collections::BTreeMap<Mono, Poly> = std::collections::BTreeMap::new();
    for (m, c) in &p.0 {
        let (t, o): (Vec<_>, Vec<_>) = m.0.iter().cloned().partition(|(a, _)| is_trig(a));
        groups.entry(Mono(o)).or_default().add_term(Mono(t), *c)?;
    }
    if groups.len() == p.len()
        || groups.len() == 1 && groups.keys().next().is_some_and(Mono::is_one)
    {
        return None;
    }
    Some(Expr::add(
        groups
            .iter()
            .map(|(m, coef)| {
                poly_expr(&Poly(std::collections::BTreeMap::from([(
                    m.clone(),
                    Rat::ONE,
                )])))
                    * poly_expr(coef)
            })
            .collect(),
    ))
}

type Cost = (usize, usize);

fn size_memo(e: &Expr, memo: &mut FxHashMap<Expr, usize>) -> usize {
    if let Some(v) = memo.get(e) {
        return *v;
    }
    let v = 1 + e
        .children()
        .iter()
        .map(|c| size_memo(c, memo))
        .sum::<usize>();
    memo.insert(e.clone(), v);
    v
}

fn better(c: Cost, e: &Expr, old: &(Cost, Expr)) -> bool {
    match c.cmp(&old.0) {
        Ordering::Less => true,
        Ordering::Greater => false,
        Ordering::Equal => cmp_expr(e, &old.1) == Ordering::Less,
    }
}

/// Canonical extraction: every class's cheapest term by (op count, size), ties broken by the
/// name-based expression order. Terms are rebuilt through the canonicalising constructors, so
/// the result does not depend on the order in which nodes entered the e-graph.
fn extract(egraph: &EGraph<ENode, NfAnalysis>) -> FxHashMap<Id, (Cost, Expr)> {
    let mut best: FxHashMap<Id, (Cost, Expr)> = FxHashMap::default();
    let mut op_memo = FxHashMap::default();
    let mut size = FxHashMap::default();
    for _ in 0..64 {
        let mut changed = false;
        for class in egraph.classes() {
            for node in &class.nodes {
                let kids: Option<Vec<Expr>> = node
                    .children()
                    .iter()
                    .map(|c| best.get(&egraph.find(*c)).map(|(_, e)| e.clone()))
                    .collect();
                let Some(kids) = kids else { continue };
                let e = match node {
                    ENode::Num(r) => Expr::num(*r),
                    ENode::Pi => Expr::pi(),
                    ENode::Sym(s) => Expr::symbol(s),
                    ENode::Add(_) => Expr::add(kids),
                    ENode::Mul(_) => Expr::mul(kids),
                    ENode::Pow(_, k) => kids[0].powi(*k),
                    ENode::Call(f, _) => Expr::call(*f, kids),
                };
                let c = (ops::total_memo(&e, &mut op_memo), size_memo(&e, &mut size));
                let upd = match best.get(&class.id) {
                    None => true,
                    Some(old) => better(c, &e, old),
                };
                if upd {
                    best.insert(class.id, (c, e));
                    changed = true;
                }
            }
        }
        if !changed {
            break;
        }
    }
    best
}
