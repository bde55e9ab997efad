//! The simplifier at scale: chains of rotations and a robot arm decided at the matrix level,
//! and a bounded, deterministic amount of work for any input.

use pose_sym::construct::*;
use pose_sym::eval::eval;
use pose_sym::matrix::Matrix;
use pose_sym::simplify::{Limit, Simplifier, DEFAULT_WORK_LIMIT};
use pose_sym::Expr;
use pose_sym::Symbol;
use std::collections::BTreeMap;
use std::time::{Duration, Instant};

fn s(n: &str) -> Expr {
    Expr::sym(n)
}

/// R = R·rotx/roty/rotz(aᵢ), the chain of `../shared/notes/anchors.md`.
fn chain(n: usize) -> Matrix {
    let mut r = Matrix::identity(3);
    for i in 0..n {
        let axis = [Axis::Y, Axis::Z, Axis::X][i % 3];
        r = &r * &rot_axis(axis, &s(&format!("a{i}")));
    }
    r
}

/// A robot arm: each joint trotz(q)·transl(a, 0, d)·trotx(α) (chapter 7's DH form).
fn arm(joints: usize) -> Matrix {
    let mut t = Matrix::identity(4);
    for i in 0..joints {
        let (q, a, d, al) = (
            s(&format!("q{i}")),
            s(&format!("a{i}")),
            s(&format!("d{i}")),
            s(&format!("alpha{i}")),
        );
        t = &(&(&t * &trotz(&q)) * &transl(&a, &Expr::zero(), &d)) * &trotx(&al);
    }
    t
}

#[test]
fn chains_and_an_arm_are_decided_at_the_matrix_level() {
    let simp = Simplifier::new();
    for n in [6, 10, 20, 40] {
        let r = chain(n);
        let det = simp.simplify_all(&[r.det().unwrap()]);
        assert_eq!(det.exprs, vec![Expr::one()], "det of a {n}-chain");
        assert!(!det.report.limit_hit(), "{n}: {:?}", det.report);
        let rtr = simp.simplify_matrix(&(&r.transpose() * &r));
        assert_eq!(rtr.matrix, Matrix::identity(3), "RᵀR of a {n}-chain");
        assert!(!rtr.report.limit_hit());
        let rrt = simp.simplify_matrix(&(&r * &r.inverse().unwrap()));
        assert_eq!(rrt.matrix, Matrix::identity(3), "R·R⁻¹ of a {n}-chain");
    }
    let t = arm(6);
    let out = simp.simplify_matrix(&(&t * &t.inverse().unwrap()));
    assert_eq!(out.matrix, Matrix::identity(4));
    assert!(!out.report.limit_hit());
    let det = simp.simplify_all(&[t.det().unwrap()]);
    assert_eq!(det.exprs, vec![Expr::one()]);
}

#[test]
fn the_matrix_level_answers_agree_with_the_entries() {
    // The identity the words give is what the entries say: evaluate both at a point.
    let r = chain(7);
    let t = arm(3);
    let mut env: BTreeMap<Symbol, f64> = BTreeMap::new();
    for i in 0..7 {
        env.insert(Symbol::new(&format!("a{i}")), 0.3 + 0.7 * i as f64);
    }
    for (i, name) in ["q", "a", "d", "alpha"].iter().enumerate() {
        for j in 0..3 {
            env.insert(
                Symbol::new(&format!("{name}{j}")),
                0.2 * (i + 1) as f64 - 0.45 * j as f64,
            );
        }
    }
    for m in [&r.transpose() * &r, &t * &t.inverse().unwrap()] {
        let n = m.rows();
        for i in 0..n {
            for j in 0..n {
                let v = eval(m.entry(i, j), &env).unwrap();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((v - want).abs() < 1e-12, "({i},{j}) = {v}");
            }
        }
    }
    let d = eval(&r.det().unwrap(), &env).unwrap();
    assert!((d - 1.0).abs() < 1e-12);
    // A merged product evaluates like the entries it stands for.
    let z = &(&rotz(&s("a0")) * &rotz(&s("a1"))) * &rotz(&s("a2"));
    let w = z.word().unwrap();
    assert_eq!(w.to_string(), "rotz(a0 + a1 + a2)");
    let reduced = w.to_matrix();
    for (x, y) in z.entries().iter().zip(reduced.entries()) {
        assert!((eval(x, &env).unwrap() - eval(y, &env).unwrap()).abs() < 1e-12);
    }
    let out = Simplifier::new().simplify_matrix(&z);
    assert_eq!(out.matrix, rotz(&(s("a0") + s("a1") + s("a2"))));
}

#[test]
fn general_factors_multiply_their_determinants() {
    let m = Matrix::from_rows(vec![vec![s("a"), s("b")], vec![s("c"), s("d")]]).unwrap();
    let p = &(&m * &rot2(&s("t"))) * &m;
    let d = Simplifier::new().simplify_all(&[p.det().unwrap()]);
    let dm = m.det().unwrap();
    let want = Simplifier::new().simplify(&(&dm * &dm));
    assert_eq!(d.exprs[0], want);
    // A product of a matrix and its inverse is the identity however it is grouped.
    let inv = m.inverse().unwrap();
    let out = Simplifier::new().simplify_matrix(
        &(&(&inv * &rot2(&s("t"))) * &rot2(&-s("t")))
            .try_mul(&m)
            .unwrap(),
    );
    assert_eq!(out.matrix, Matrix::identity(2));
}

/// A small deterministic generator (an LCG), so the test's inputs are the same on every run.
struct Gen(u64);

impl Gen {
    fn next(&mut self, n: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) % n
    }

    fn sym(&mut self) -> Expr {
        s(["a", "b", "c", "x", "y"][self.next(5) as usize])
    }

    /// Nested trig, abs, sqrt, powers, sums and products.
    fn expr(&mut self, depth: u32) -> Expr {
        if depth == 0 || self.next(4) == 0 {
            return match self.next(4) {
                0 => Expr::int(self.next(5) as i64 - 2),
                1 => Expr::pi() / Expr::int(1 + self.next(4) as i64),
                _ => self.sym(),
            };
        }
        let a = self.expr(depth - 1);
        match self.next(11) {
            0 => a.sin(),
            1 => a.cos(),
            2 => a.abs(),
            3 => a.sqrt(),
            4 => a.powi(self.next(7) as i32 - 2),
            5 => a.atan2(&self.expr(depth - 1)),
            6 => a.tan(),
            7 | 8 => a + self.expr(depth - 1),
            _ => a * self.expr(depth - 1),
        }
    }

    /// The entries of a product of up to 20 elementary rotations (as entries alone when
    /// `plain`, so only the entry-level simplifier can decide them).
    fn rotations(&mut self, plain: bool) -> Vec<Expr> {
        let n = 1 + self.next(20) as usize;
        let mut r = Matrix::identity(3);
        for _ in 0..n {
            let axis = [Axis::X, Axis::Y, Axis::Z][self.next(3) as usize];
            let a = if self.next(3) == 0 {
                self.expr(1)
            } else {
                self.sym()
            };
            r = &r * &rot_axis(axis, &a);
        }
        let m = match self.next(3) {
            0 => &r.transpose() * &r,
            1 => Matrix::new(1, 1, vec![r.det().unwrap()]),
            _ => r,
        };
        if plain {
            m.map(Expr::clone).entries().to_vec()
        } else {
            m.entries().to_vec()
        }
    }
}

#[test]
fn any_input_stops_within_its_budget() {
    let simp = Simplifier::new();
    let mut g = Gen(2026);
    let (mut stopped, mut worst) = (0, Duration::ZERO);
    for case in 0..1000 {
        let plain = case % 2 == 0;
        let es = if case % 4 < 2 {
            vec![g.expr(6)]
        } else {
            g.rotations(plain)
        };
        let t = Instant::now();
        let out = simp.simplify_all(&es);
        let took = t.elapsed();
        worst = worst.max(took);
        let r = &out.report;
        assert!(took < Duration::from_secs(10), "case {case} took {took:?}");
        if r.work > DEFAULT_WORK_LIMIT {
            assert_eq!(
                r.limit,
                Some(Limit::Work(DEFAULT_WORK_LIMIT)),
                "case {case}"
            );
        }
        if r.limit_hit() {
            stopped += 1;
        } else {
            assert!(r.work <= DEFAULT_WORK_LIMIT, "case {case}");
        }
        assert_eq!(out.exprs.len(), es.len());
    }
    // Some inputs are hard enough to stop early, and none took long.
    assert!(stopped > 0, "no input reached a limit");
    eprintln!("{stopped} of 1000 stopped at a limit; the slowest took {worst:?}");
}

#[test]
fn a_stopped_simplification_is_deterministic() {
    // The work budget, not the clock, decides where it stops: the same answer every time.
    // det of a 9-chain from its entries alone (`map` drops the word).
    let r = Matrix::new(1, 1, vec![chain(9).map(Expr::clone).det().unwrap()]);
    let mut simp = Simplifier::new();
    simp.work_limit = 20_000;
    let first = simp.simplify_matrix(&r);
    assert_eq!(first.report.limit, Some(Limit::Work(20_000)));
    for _ in 0..3 {
        let again = simp.simplify_matrix(&r);
        assert_eq!(again.matrix, first.matrix);
        assert_eq!(again.report, first.report);
    }
}
