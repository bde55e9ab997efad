//! `cos_sqrt` and `sinc_sqrt` (cos √x and sin √x/√x, Stumpff's c₀ and c₁): their values
//! against the library's cos, sin, cosh and sinh on both sides of 0, their folding at 0,
//! and their derivatives against central differences — including at 0, where the
//! derivative of sin √x/√x is its series.

use pose_sym::calculus::diff;
use pose_sym::eval::eval;
use pose_sym::{Expr, Symbol};
use std::collections::BTreeMap;

fn at(e: &Expr, x: f64) -> f64 {
    let env = BTreeMap::from([(Symbol::new("x"), x)]);
    eval(e, &env).unwrap()
}

#[test]
fn values_on_both_sides_of_zero() {
    let x = Expr::sym("x");
    let (c, s) = (x.cos_sqrt(), x.sinc_sqrt());
    for v in [1e-12f64, 1e-5, 0.3, 0.6, 2.0, 9.0, 30.0] {
        let r = v.sqrt();
        assert!((at(&c, v) - r.cos()).abs() < 1e-15, "cos_sqrt({v})");
        assert!((at(&s, v) - r.sin() / r).abs() < 1e-15, "sinc_sqrt({v})");
        assert!(
            (at(&c, -v) - r.cosh()).abs() < 1e-14 * r.cosh(),
            "cos_sqrt(-{v})"
        );
        assert!(
            (at(&s, -v) - r.sinh() / r).abs() < 1e-14 * r.cosh(),
            "sinc_sqrt(-{v})"
        );
    }
    assert_eq!(Expr::zero().cos_sqrt(), Expr::one());
    assert_eq!(Expr::zero().sinc_sqrt(), Expr::one());
    // Stumpff's half-angle identity c₁(4x) = c₁(x)·c₀(x), i.e. sin 2a/2a = (sin a/a)·cos a.
    for v in [0.01, 0.5, 2.0] {
        assert!((at(&s, 4.0 * v) - at(&s, v) * at(&c, v)).abs() < 1e-15);
    }
}

#[test]
fn derivatives_match_central_differences() {
    let x = Expr::sym("x");
    let sx = Symbol::new("x");
    for f in [
        x.cos_sqrt(),
        x.sinc_sqrt(),
        (x.clone() * Expr::int(3)).sinc_sqrt(),
    ] {
        let d = diff(&f, &sx);
        for v in [-4.0, -0.5, -1e-4, 0.0, 1e-7, 1e-3, 0.2, 1.5, 8.0] {
            let h = 1e-5;
            let fd = (at(&f, v + h) - at(&f, v - h)) / (2.0 * h);
            let got = at(&d, v);
            assert!(
                (got - fd).abs() < 1e-8 * (1.0 + fd.abs()),
                "d/dx {f} at {v}: {got} vs {fd}"
            );
        }
    }
}
