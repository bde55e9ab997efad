//! Deriving the angle-extraction formulas of every three-angle sequence (exercise 12 of the
//! chapter, done by the machine).
//!
//! For a sequence `R = R_a(θ₁) R_b(θ₂) R_c(θ₃)` the simplified matrix has one entry that is
//! `±sin θ₂` (Cardanian) or `±cos θ₂` (Eulerian), and for each outer angle a row or column pair
//! `(g·sin θᵢ, g·cos θᵢ)` with a common factor `g` in θ₂ alone. [`derive()`] finds these entries
//! by their normal forms, writes `θᵢ = atan2(±R_ij, ±R_kl)` and the middle angle with the
//! accurate atan2-over-norm form, and then *proves* each formula: substituting the symbolic
//! matrix and simplifying under the stated assumptions must give back exactly θᵢ. The singular
//! set is where the common factor `g` vanishes (gimbal lock, Sect. 2.2.1.3).

use crate::assume::Assumptions;
use crate::construct::Sequence;
use crate::expr::{Expr, Symbol};
use crate::matrix::Matrix;
use crate::poly::{Atom, Ctx, Mono, Poly};
use crate::simplify::Simplifier;
use std::collections::BTreeMap;

/// The derived extraction formulas of one sequence.
#[derive(Clone, Debug)]
pub struct Extraction {
    /// The sequence.
    pub sequence: Sequence,
    /// The angle symbols θ₁, θ₂, θ₃ (`theta1`, `theta2`, `theta3`).
    pub angles: [Symbol; 3],
    /// The simplified rotation matrix in terms of the angles.
    pub matrix: Matrix,
    /// Each angle as a function of the entry symbols `R11` … `R33`.
    pub formulas: [Expr; 3],
    /// The ranges under which the formulas are exact, as text (`theta2 in (-pi/2, pi/2)`).
    pub assumptions: Vec<String>,
    /// The factor whose vanishing is the singular set (`cos(theta2)` or `sin(theta2)`).
    pub singular: Expr,
    /// Whether the simplifier proved each formula exact under the assumptions.
    pub proven: [bool; 3],
}

/// The symbol for entry (i, j), 1-based: `R11` … `R33`.
pub fn entry_symbol(i: usize, j: usize) -> Expr {
    Expr::sym(&format!("R{}{}", i + 1, j + 1))
}

struct Monomial {
    coeff: crate::Rat,
    mono: Mono,
}

fn single_term(p: &Poly) -> Option<Monomial> {
    if p.len() != 1 {
        return None;
    }
    let (m, c) = p.0.iter().next()?;
    Some(Monomial {
        coeff: *c,
        mono: m.clone(),
    })
}

fn is_angle_of(a: &Atom, sym: &Symbol) -> bool {
    match a {
        Atom::Sin(ang) | Atom::Cos(ang) => {
            ang.base.0.len() == 1 && matches!(&*ang.base.0[0].0, Atom::Sym(s) if s == sym)
        }
        _ => false,
    }
}

/// For an entry `c · f(θ) · g` with `f` = sin or cos of `theta` and `g` free of `theta` and
/// `other`: (is_sin, sign of c, g).
fn split_on(m: &Monomial, theta: &Symbol, other: &Symbol) -> Option<(bool, bool, Mono)> {
    if m.coeff.abs() != crate::Rat::ONE {
        return None;
    }
    let mut trig = None;
    let mut rest = Vec::new();
    for (a, e) in &m.mono.0 {
        if is_angle_of(a, other) {
            return None;
        }
        if is_angle_of(a, theta) {
            if *e != 1 || trig.is_some() {
                return None;
            }
            trig = Some(matches!(**a, Atom::Sin(_)));
        } else {
            rest.push((a.clone(), *e));
        }
    }
    Some((trig?, !m.coeff.is_negative(), Mono(rest)))
}

/// An atan2 pair `(σ_s R_s, σ_c R_c)` for an outer angle and its common factor.
fn find_pair(
    nfs: &[Option<Monomial>],
    theta: &Symbol,
    other: &Symbol,
) -> Option<(Expr, Expr, Mono, [usize; 2])> {
    let split: Vec<Option<(bool, bool, Mono)>> = nfs
        .iter()
        .map(|m| m.as_ref().and_then(|m| split_on(m, theta, other)))
        .collect();
    for (i, a) in split.iter().enumerate() {
        let Some((true, sa, ga)) = a else { continue };
        for (j, b) in split.iter().enumerate() {
            let Some((false, sb, gb)) = b else { continue };
            let same_line = i / 3 == j / 3 || i % 3 == j % 3;
            if same_line && ga == gb && !ga.is_one() {
                let sign = |e: Expr, s: bool| if s { e } else { -e };
                let y = sign(entry_symbol(i / 3, i % 3), *sa);
                let x = sign(entry_symbol(j / 3, j % 3), *sb);
                return Some((y, x, ga.clone(), [i, j]));
            }
        }
    }
    None
}

/// The extraction at the singular set of a sequence, in the Toolbox's convention: for
/// Cardanian sequences the last angle is set to 0 and the first takes the combination; for
/// Eulerian ones the first is set to 0 and the last takes the sum (conventions.md).
#[derive(Clone, Debug)]
pub struct Singular {
    /// The (signed) entry that is ±1 exactly at the singularity: ±sin θ₂ or ±cos θ₂.
    pub mid: Expr,
    /// The formula for the angle that takes the combination.
    pub combined: Expr,
    /// Whether θ₁ (rather than θ₃) is the one set to 0.
    pub zero_first: bool,
}

/// Derives the singular-case formula of `seq` and checks it on both singular branches
/// (θ₂ = ±π/2 for Cardanian, θ₂ = 0 and π for Eulerian sequences): at each, the matrix rebuilt
/// from the formula with the zeroed angle must equal the original.
pub fn derive_singular(seq: Sequence) -> Option<Singular> {
    let x = derive(seq)?;
    let zero_first = seq.is_eulerian();
    let names = ["theta1", "theta2", "theta3"];
    let angles = names.map(Expr::sym);
    let pi = Expr::pi();
    let mids = if zero_first {
        [Expr::zero(), pi.clone()]
    } else {
        [&pi / Expr::int(2), -&pi / Expr::int(2)]
    };
    let keep = if zero_first { 2 } else { 0 };
    let simp = Simplifier::new();
    // Matrices at each singular branch with the zeroed angle at 0.
    let mats: Vec<Matrix> = mids
        .iter()
        .map(|m| {
            let mut a = angles.clone();
            a[1] = m.clone();
            a[2 - keep] = Expr::zero();
            simp.simplify_matrix(&seq.matrix(&a)).matrix
        })
        .collect();
    let (sin, cos) = (angles[keep].sin(), angles[keep].cos());
    let signed = |m: &Matrix, k: usize, neg: bool| {
        let e = m.entries()[k].clone();
        if neg {
            -e
        } else {
            e
        }
    };
    for i in 0..9 {
        for j in 0..9 {
            for (ni, nj) in [(false, false), (true, false), (false, true), (true, true)] {
                let ok = mats
                    .iter()
                    .all(|m| signed(m, i, ni) == sin && signed(m, j, nj) == cos);
                if ok {
                    let e = |k: usize, n: bool| {
                        let r = entry_symbol(k / 3, k % 3);
                        if n {
                            -r
                        } else {
                            r
                        }
                    };
                    let crate::Node::Call(crate::Func::Atan2, a) = x.formulas[1].node() else {
                        return None;
                    };
                    let mid = if zero_first {
                        a[1].clone()
                    } else {
                        a[0].clone()
                    };
                    return Some(Singular {
                        mid,
                        combined: e(i, ni).atan2(&e(j, nj)),
                        zero_first,
                    });
                }
            }
        }
    }
    None
}

/// Derives and proves the extraction formulas of `seq`; `None` if the structure is not found
/// (which does not happen for the twelve sequences).
///
/// ```
/// use pose_sym::{construct::Sequence, derive::derive};
/// let x = derive("ZYX".parse::<Sequence>().unwrap()).unwrap();
/// assert_eq!(x.formulas[0].to_string(), "atan2(R21, R11)");
/// assert_eq!(x.formulas[1].to_string(), "atan2(-R31, sqrt(R32^2 + R33^2))");
/// assert_eq!(x.formulas[2].to_string(), "atan2(R32, R33)");
/// assert_eq!(x.proven, [true, true, true]);
/// ```
pub fn derive(seq: Sequence) -> Option<Extraction> {
    let names = ["theta1", "theta2", "theta3"];
    let syms = names.map(Symbol::new);
    let angles = names.map(Expr::sym);
    let raw = seq.matrix(&angles);
    let matrix = Simplifier::new().simplify_matrix(&raw).matrix;
    let ctx = Ctx::for_exprs(matrix.entries());
    let nfs: Vec<Option<Monomial>> = matrix
        .entries()
        .iter()
        .map(|e| ctx.nf(e).as_ref().and_then(single_term))
        .collect();

    let (y1, x1, g1, _) = find_pair(&nfs, &syms[0], &syms[2])?;
    let (y3, x3, g3, used3) = find_pair(&nfs, &syms[2], &syms[0])?;
    if g1 != g3 {
        return None;
    }
    // The middle angle: the entry that is ±sin θ₂ (Cardanian) or ±cos θ₂ (Eulerian).
    let want_sin = !seq.is_eulerian();
    let target = if want_sin {
        angles[1].sin()
    } else {
        angles[1].cos()
    };
    let tp = ctx.nf(&target)?;
    let neg_tp = tp.scale(crate::Rat::MINUS_ONE)?;
    let mut mid = None;
    for (k, e) in matrix.entries().iter().enumerate() {
        let p = ctx.nf(e)?;
        if p == tp || p == neg_tp {
            let r = entry_symbol(k / 3, k % 3);
            mid = Some(if p == tp { r } else { -r });
            break;
        }
    }
    let m = mid?;
    let (a, b) = (
        entry_symbol(used3[0] / 3, used3[0] % 3),
        entry_symbol(used3[1] / 3, used3[1] % 3),
    );
    let norm = (a.powi(2) + b.powi(2)).sqrt();
    let f2 = if want_sin {
        m.atan2(&norm)
    } else {
        norm.atan2(&m)
    };
    let formulas = [y1.atan2(&x1), f2, y3.atan2(&x3)];

    let pi = Expr::pi();
    let half = &pi / Expr::int(2);
    let mut asm = Assumptions::new();
    for s in [names[0], names[2]] {
        asm.assume_interval(s, &-&pi, true, &pi, false);
    }
    let mut text = vec![
        "theta1 in (-pi, pi]".to_string(),
        if want_sin {
            "theta2 in (-pi/2, pi/2)".to_string()
        } else {
            "theta2 in (0, pi)".to_string()
        },
        "theta3 in (-pi, pi]".to_string(),
    ];
    if want_sin {
        asm.assume_interval(names[1], &-&half, true, &half, true);
    } else {
        asm.assume_interval(names[1], &Expr::zero(), true, &pi, true);
    }
    text.sort();
    let binding: BTreeMap<Symbol, Expr> = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| {
            (
                Symbol::new(&format!("R{}{}", i + 1, j + 1)),
                raw.entry(i, j).clone(),
            )
        })
        .collect();
    let prover = Simplifier::with_assumptions(asm);
    let proven = [0, 1, 2].map(|i| prover.simplify(&formulas[i].subs(&binding)) == angles[i]);
    let singular = crate::poly::poly_expr(&Poly(BTreeMap::from([(g1, crate::Rat::ONE)])));
    Some(Extraction {
        sequence: seq,
        angles: syms,
        matrix,
        formulas,
        assumptions: text,
        singular,
        proven,
    })
}
