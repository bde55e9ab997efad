//! `atan1p_sqrt(x, y)` = atan(√x/(1 + y))/√x, the quarter-angle function a unit quaternion's
//! logarithm is made of: its values against the library's atan and atanh on both sides of
//! x = 0, its folding at 0, the half-angle identity it stands for, and both partial
//! derivatives against central differences — including at x = 0, where ∂/∂x is its series.

use pose_sym::calculus::diff;
use pose_sym::eval::eval;
use pose_sym::{Expr, Symbol};
use std::collections::BTreeMap;

fn at(e: &Expr, x: f64, y: f64) -> f64 {
    let env = BTreeMap::from([(Symbol::new("x"), x), (Symbol::new("y"), y)]);
    eval(e, &env).unwrap()
}

#[test]
fn values_on_both_sides_of_zero() {
    let (x, y) = (Expr::sym("x"), Expr::sym("y"));
    let f = x.atan1p_sqrt(&y);
    for yv in [0.0f64, 0.3, 1.0, 4.0] {
        for v in [1e-12f64, 1e-5, 0.3, 0.6, 2.0, 9.0] {
            let (r, d) = (v.sqrt(), 1.0 + yv);
            let want = (r / d).atan() / r;
            assert!((at(&f, v, yv) - want).abs() < 2e-16, "({v}, {yv})");
            if r < d {
                let want = (r / d).atanh() / r;
                assert!((at(&f, -v, yv) - want).abs() < 1e-15 * want, "(-{v}, {yv})");
            }
        }
        assert_eq!(at(&f, 0.0, yv), 1.0 / (1.0 + yv));
    }
    assert_eq!(
        Expr::zero().atan1p_sqrt(&Expr::int(1)),
        Expr::frac(1, 2),
        "folds at 0"
    );
    // For a unit quaternion (s, v), tan(θ/4) = |v|/(1 + s): 4·|v|·F(|v|², s) = 2·atan2(|v|, s).
    for th in [1e-9f64, 0.3, 1.5, 3.0, std::f64::consts::PI - 1e-10] {
        let (s, n) = ((th / 2.0).cos(), (th / 2.0).sin());
        let got = 4.0 * n * at(&f, n * n, s);
        assert!(
            (got - 2.0 * n.atan2(s)).abs() < 1e-15 * th.max(1.0),
            "θ = {th}"
        );
    }
}

#[test]
fn partial_derivatives_match_central_differences() {
    let (x, y) = (Expr::sym("x"), Expr::sym("y"));
    let f = x.atan1p_sqrt(&y);
    let scaled = (x.clone() * Expr::int(3)).atan1p_sqrt(&(y.clone() * y.clone()));
    for e in [f, scaled] {
        let dx = diff(&e, &Symbol::new("x"));
        let dy = diff(&e, &Symbol::new("y"));
        for yv in [0.0, 0.4, 1.0] {
            for v in [-0.1, -1e-4, 0.0, 1e-7, 1e-3, 0.2, 0.9, 3.0] {
                let h = 1e-5;
                let fx = (at(&e, v + h, yv) - at(&e, v - h, yv)) / (2.0 * h);
                let fy = (at(&e, v, yv + h) - at(&e, v, yv - h)) / (2.0 * h);
                let (gx, gy) = (at(&dx, v, yv), at(&dy, v, yv));
                assert!(
                    (gx - fx).abs() < 1e-8 * (1.0 + fx.abs()),
                    "∂x {e} at ({v}, {yv}): {gx} vs {fx}"
                );
                assert!(
                    (gy - fy).abs() < 1e-8 * (1.0 + fy.abs()),
                    "∂y {e} at ({v}, {yv}): {gy} vs {fy}"
                );
            }
        }
    }
}
