//! Exercise 12 by the machine: extraction formulas for all twelve sequences, proven
//! symbolically and checked numerically on random angles inside their assumptions.

use pose_sym::construct::Sequence;
use pose_sym::derive::{derive, entry_symbol};
use pose_sym::eval::eval;
use pose_sym::Symbol;
use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI};

#[test]
fn all_twelve_sequences_have_proven_formulas() {
    for seq in Sequence::ALL {
        let x = derive(seq).unwrap_or_else(|| panic!("no formulas for {seq}"));
        assert_eq!(x.proven, [true, true, true], "{seq}");
        let expect_singular = if seq.is_eulerian() {
            "sin(theta2)"
        } else {
            "cos(theta2)"
        };
        assert_eq!(x.singular.to_string(), expect_singular, "{seq}");
    }
}

#[test]
fn the_textbook_zyz_and_rpy_formulas_come_out() {
    let zyz = derive("ZYZ".parse().unwrap()).unwrap();
    let f: Vec<String> = zyz.formulas.iter().map(|e| e.to_string()).collect();
    assert_eq!(
        f,
        [
            "atan2(R23, R13)",
            "atan2(sqrt(R31^2 + R32^2), R33)",
            "atan2(R32, -R31)"
        ]
    );
    let zyx = derive("ZYX".parse().unwrap()).unwrap();
    let f: Vec<String> = zyx.formulas.iter().map(|e| e.to_string()).collect();
    assert_eq!(
        f,
        [
            "atan2(R21, R11)",
            "atan2(-R31, sqrt(R32^2 + R33^2))",
            "atan2(R32, R33)"
        ]
    );
}

#[test]
fn formulas_recover_random_angles_numerically() {
    let mut state = 12345u64;
    let mut rand = |lo: f64, hi: f64| {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((state >> 11) as f64 / (1u64 << 53) as f64)
    };
    for seq in Sequence::ALL {
        let x = derive(seq).unwrap();
        for _ in 0..200 {
            let mid = if seq.is_eulerian() {
                rand(0.01, PI - 0.01)
            } else {
                rand(-FRAC_PI_2 + 0.01, FRAC_PI_2 - 0.01)
            };
            let angles = [rand(-PI + 0.01, PI), mid, rand(-PI + 0.01, PI)];
            let env: BTreeMap<Symbol, f64> = x.angles.iter().cloned().zip(angles).collect();
            // The numeric matrix, from the unsimplified construction.
            let m = seq.matrix(&x.angles.clone().map(|s| pose_sym::Expr::symbol(&s)));
            let mut renv = BTreeMap::new();
            for i in 0..3 {
                for j in 0..3 {
                    let name = Symbol::new(&entry_symbol(i, j).to_string());
                    renv.insert(name, eval(m.entry(i, j), &env).unwrap());
                }
            }
            for (k, (f, want)) in x.formulas.iter().zip(angles).enumerate() {
                let got = eval(f, &renv).unwrap();
                assert!(
                    (got - want).abs() < 1e-12,
                    "{seq} theta{}: {got} vs {want}",
                    k + 1
                );
            }
        }
    }
}
