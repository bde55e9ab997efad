//! Soundness of the symbolic core where it once gave a wrong answer or none.

use pose_sym::eval::eval;
use pose_sym::simplify::Simplifier;
use pose_sym::{Expr, Rat};

/// A product whose rational coefficient overflows keeps every factor (one was dropped:
/// a·b at a = -0.2250000000000001, b = 0.10000000000000009 was -0.225).
#[test]
fn an_overflowing_coefficient_drops_no_factor() {
    let a: Rat = "-0.2250000000000001".parse().unwrap();
    let b: Rat = "0.10000000000000009".parse().unwrap();
    let p = Expr::mul(vec![Expr::num(a), Expr::num(b), Expr::sym("x")]);
    let env = [(pose_sym::Symbol::new("x"), 2.0)].into_iter().collect();
    let want = -0.2250000000000001 * 0.10000000000000009 * 2.0;
    assert!((eval(&p, &env).unwrap() - want).abs() < 1e-15, "{p}");
}

/// sqrt(|u|²) is |u| at once (the normal form nested abs without end).
#[test]
fn square_roots_of_squared_absolute_values_are_quick() {
    let (x, y) = (Expr::sym("x"), Expr::sym("y"));
    for (e, want) in [
        (x.abs().powi(2).sqrt(), "abs(x)"),
        ((&x * &y).abs().powi(2).sqrt(), "abs(x*y)"),
    ] {
        let t = std::time::Instant::now();
        let r = Simplifier::new().simplify_all(&[e]);
        assert_eq!(r.exprs[0].to_string(), want);
        assert!(t.elapsed().as_millis() < 500);
    }
}

/// Calls of different functions on the same argument stay different (the rendering memo was
/// keyed by the shared argument list alone, so asin(x) − acos(x) simplified to 0 and
/// abs(x)·sign(x) to abs(x)²).
#[test]
fn different_functions_of_one_argument_stay_different() {
    let x = Expr::sym("x");
    let simp = Simplifier::new();
    for (e, at) in [
        (x.asin() - x.acos(), 0.3),
        (
            x.abs() * Expr::call(pose_sym::expr::Func::Sign, vec![x.clone()]),
            -0.5,
        ),
        (x.cos_sqrt() - x.sinc_sqrt(), 2.0),
        (x.abs() - x.sqrt(), 0.25),
    ] {
        let s = simp.simplify(&e);
        let env = [(pose_sym::Symbol::new("x"), at)].into_iter().collect();
        let (a, b) = (eval(&e, &env).unwrap(), eval(&s, &env).unwrap());
        assert!(
            (a - b).abs() < 1e-12,
            "{e} simplified to {s}: {a} vs {b} at x = {at}"
        );
    }
}
