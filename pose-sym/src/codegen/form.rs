//! The generator's third stage: which form is emitted — the definition as written, or its
//! simplification under the inputs' side relations where that is small enough to try and
//! has fewer operations once lowered (a lane kernel takes the form its scalar kernel took).

use super::emit::{self, Body, Lowered};
use super::model::Kind;
use super::{MAX_SIMPLIFY_NODES, MAX_SIMPLIFY_WRITTEN};
use crate::simplify::Simplifier;

/// The body emitted, its lowering (in `lanes`' syntax when given), and whether it is the
/// simplified form.
pub(crate) fn choose(
    raw: Body,
    params: &[(String, Kind)],
    lanes: Option<(&dyn emit::Syntax, bool)>,
) -> (Body, Lowered, bool) {
    // The simplified variant, under the inputs' side relations.
    let mut asm = crate::assume::Assumptions::new();
    for (p, k) in params {
        for (l, r) in k.relations(&k.symbols(p)) {
            asm.assume_relation(l, r);
        }
    }
    let simp = Simplifier::with_assumptions(asm);
    let lr = emit::lower(&raw);
    // The simplified variant is tried when the inlined definition is small enough to be
    // worth it (large branchy bodies such as SE(3) log are emitted as defined).
    let inlined = raw.inline_lets();
    let size: usize = {
        let mut seen = crate::fxhash::FxHashSet::default();
        for leaf in inlined.leaves() {
            for e in leaf {
                e.visit(&mut |x| {
                    seen.insert(x.clone());
                });
            }
        }
        seen.len()
    };
    // Sharing hides how large a polynomial normal form gets: a chain of products has few
    // distinct nodes but an expansion exponential in its length. The written-out size
    // bounds that work, so long chains are emitted as defined (near-linear in the chain).
    let written: usize = inlined
        .leaves()
        .iter()
        .flat_map(|l| l.iter())
        .fold(0usize, |n, e| {
            n.saturating_add(e.tree_size_capped(MAX_SIMPLIFY_WRITTEN + 1))
        });
    let try_simplified = match lanes {
        Some((_, simplified)) => simplified,
        None => size <= MAX_SIMPLIFY_NODES && written <= MAX_SIMPLIFY_WRITTEN,
    };
    let candidate = try_simplified.then(|| {
        let b = inlined.map(&mut |v| simp.simplify_all(v).exprs);
        let l = emit::lower(&b);
        (b, l)
    });
    let (body, mut lowered, is_simp) = match candidate {
        Some((b, l)) if lanes.is_some() || l.ops.total() < lr.ops.total() => (b, l, true),
        _ => (raw, lr, false),
    };
    if let Some((syntax, _)) = lanes {
        lowered.body = emit::lower_in(&body.selects(), syntax).body;
    }

    (body, lowered, is_simp)
}
