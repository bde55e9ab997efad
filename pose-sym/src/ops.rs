//! Operation counts, counted as design.md §3 says so figures compare with the published
//! anchors: each binary + − × ÷ is one op, a negation one op, each call (sin, sqrt, atan2, min …)
//! one op, `x*x` one op; loads, stores and literals are free. Shared subtrees are counted each
//! time they occur (this is the cost of an expression tree, before common-subexpression
//! elimination).

use crate::expr::{Expr, Node};
use crate::fxhash::FxHashMap;
use std::ops::AddAssign;

/// An operation count with its breakdown.
///
/// ```
/// use pose_sym::{ops::count, Expr};
/// let t = Expr::sym("t");
/// let c = count(&(t.cos().powi(2) - t.sin().powi(2)));
/// assert_eq!((c.mul, c.add, c.call, c.total()), (2, 1, 2, 5));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct OpCount {
    /// Multiplications.
    pub mul: usize,
    /// Additions and subtractions.
    pub add: usize,
    /// Negations.
    pub neg: usize,
    /// Divisions.
    pub div: usize,
    /// Function calls.
    pub call: usize,
}

impl OpCount {
    /// The total number of operations.
    pub fn total(&self) -> usize {
        self.mul + self.add + self.neg + self.div + self.call
    }
}

impl AddAssign for OpCount {
    fn add_assign(&mut self, o: OpCount) {
        self.mul += o.mul;
        self.add += o.add;
        self.neg += o.neg;
        self.div += o.div;
        self.call += o.call;
    }
}

/// Counts the operations of `e` as written (each occurrence of a shared subtree counts).
///
/// This walks the tree: for an expression whose shared form is much smaller than its tree
/// (a long product of matrices) use [`total_memo`].
pub fn count(e: &Expr) -> OpCount {
    let mut c = OpCount::default();
    count_into(e, &mut c);
    c
}

fn count_into(e: &Expr, c: &mut OpCount) {
    match e.node() {
        Node::Num(_) | Node::Pi | Node::Sym(_) => {}
        Node::Add(ts) => {
            c.add += ts.len() - 1;
            if ts.iter().all(Expr::is_negated) {
                c.neg += 1;
            }
            for t in ts {
                if t.is_negated() {
                    count_unsigned(t, c);
                } else {
                    count_into(t, c);
                }
            }
        }
        Node::Mul(_) | Node::Pow(..) => {
            if e.is_negated() {
                c.neg += 1;
            }
            count_unsigned(e, c);
        }
        Node::Call(_, args) => {
            c.call += 1;
            for a in args {
                count_into(a, c);
            }
        }
    }
}

/// Counts a product or power ignoring its sign.
fn count_unsigned(e: &Expr, c: &mut OpCount) {
    let (coeff, rest) = e.split_coeff();
    let factors = match rest.node() {
        Node::Mul(fs) => fs.clone(),
        Node::Num(_) => vec![],
        _ => vec![rest.clone()],
    };
    let mut num = usize::from(coeff.numer().abs() != 1);
    let mut den = usize::from(coeff.denom() != 1);
    for f in &factors {
        match f.node() {
            Node::Pow(b, k) => {
                c.mul += k.unsigned_abs() as usize - 1;
                count_into(b, c);
                if *k < 0 {
                    den += 1;
                } else {
                    num += 1;
                }
            }
            _ => {
                count_into(f, c);
                num += 1;
            }
        }
    }
    c.mul += num.saturating_sub(1) + den.saturating_sub(1);
    if den > 0 {
        c.div += 1;
    }
}

/// The total of [`count`], memoised over shared subtrees (for extraction, which costs many
/// candidate trees that share their children), so it takes time linear in the shared form
/// even where the tree is exponentially larger (the count then saturates at `usize::MAX`).
pub fn total_memo(e: &Expr, memo: &mut FxHashMap<Expr, usize>) -> usize {
    if let Some(v) = memo.get(e) {
        return *v;
    }
    let v = match e.node() {
        Node::Num(_) | Node::Pi | Node::Sym(_) => 0,
        Node::Add(ts) => {
            let mut c = ts.len() - 1 + usize::from(ts.iter().all(Expr::is_negated));
            for t in ts {
                // A negated product's sign is absorbed into the subtraction.
                let absorbed = usize::from(t.is_negated() && matches!(t.node(), Node::Mul(_)));
                c = c.saturating_add(total_memo(t, memo) - absorbed);
            }
            c
        }
        Node::Mul(_) | Node::Pow(..) => {
            let (coeff, rest) = e.split_coeff();
            let factors = match rest.node() {
                Node::Mul(fs) => fs.clone(),
                Node::Num(_) => vec![],
                _ => vec![rest.clone()],
            };
            let mut c = usize::from(e.is_negated());
            let mut num = usize::from(coeff.numer().abs() != 1);
            let mut den = usize::from(coeff.denom() != 1);
            for f in &factors {
                match f.node() {
                    Node::Pow(b, k) => {
                        c = c
                            .saturating_add(k.unsigned_abs() as usize - 1)
                            .saturating_add(total_memo(b, memo));
                        if *k < 0 {
                            den += 1;
                        } else {
                            num += 1;
                        }
                    }
                    _ => {
                        c = c.saturating_add(total_memo(f, memo));
                        num += 1;
                    }
                }
            }
            c.saturating_add(num.saturating_sub(1) + den.saturating_sub(1) + usize::from(den > 0))
        }
        Node::Call(_, args) => args
            .iter()
            .fold(1usize, |c, a| c.saturating_add(total_memo(a, memo))),
    };
    memo.insert(e.clone(), v);
    v
}

/// The total operations of several expressions as written, in time linear in their shared
/// form (saturating).
pub fn total_of<'a>(es: impl IntoIterator<Item = &'a Expr>) -> usize {
    let mut memo = FxHashMap::default();
    es.into_iter()
        .fold(0usize, |c, e| c.saturating_add(total_memo(e, &mut memo)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_like_the_anchors() {
        let [a, b, x] = ["a", "b", "x"].map(Expr::sym);
        assert_eq!(count(&(-&x)).total(), 1);
        assert_eq!(count(&(&a - &b)).total(), 1);
        assert_eq!(count(&(&x * &x)).total(), 1);
        assert_eq!(count(&(&x / Expr::int(2))).total(), 1);
        assert_eq!(count(&(&a / (&b * &x))).total(), 2);
        assert_eq!(count(&(Expr::int(2) * &x).sin()).total(), 2);
        assert_eq!(count(&(-(&a * &b) - &x)).total(), 3);
    }

    #[test]
    fn memoised_total_agrees() {
        let [a, b, x] = ["a", "b", "x"].map(Expr::sym);
        let es = [
            -(&a * &b) - &x,
            (&a / (&b * x.sin())) - Expr::frac(3, 2) * a.powi(-2),
            -(&a + &b).powi(3) * Expr::int(-2) + (a.cos() * b.sin()).atan2(&x),
            Expr::int(-3) - &a,
            -&a - &b,
        ];
        for e in es {
            assert_eq!(
                total_memo(&e, &mut FxHashMap::default()),
                count(&e).total(),
                "{e}"
            );
        }
    }
}
