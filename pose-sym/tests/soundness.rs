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
