//! The simplification suite of `../shared/notes/anchors.md`, one benchmark per task, each
//! timed from building the input to the simplified output (what SymPy's `simplify` is timed
//! on). Run with `cargo bench -p pose-sym --bench simplify`.

use criterion::{criterion_group, criterion_main, Criterion};
use pose_sym::assume::parse_assumption;
use pose_sym::assume::Assumptions;
use pose_sym::construct::*;
use pose_sym::matrix::Matrix;
use pose_sym::simplify::Simplifier;
use pose_sym::Expr;
use std::hint::black_box;

fn s(n: &str) -> Expr {
    Expr::sym(n)
}

fn half_pi() -> Expr {
    Expr::pi() / Expr::int(2)
}

fn simp(m: &Matrix) -> Matrix {
    Simplifier::new().simplify_matrix(m).matrix
}

type Task = (&'static str, Box<dyn Fn() -> Matrix>);

fn tasks() -> Vec<Task> {
    vec![
        (
            "rot2_squared",
            Box::new(|| {
                let r = rot2(&s("theta"));
                simp(&(&r * &r))
            }),
        ),
        (
            "det_rot2",
            Box::new(|| simp(&Matrix::new(1, 1, vec![rot2(&s("theta")).det().unwrap()]))),
        ),
        (
            "det_rpy2r",
            Box::new(|| {
                let r = rpy2r(&s("r"), &s("p"), &s("y"), RpyOrder::Zyx);
                simp(&Matrix::new(1, 1, vec![r.det().unwrap()]))
            }),
        ),
        (
            "det_eul2r",
            Box::new(|| {
                let r = eul2r(&s("phi"), &s("theta"), &s("psi"));
                simp(&Matrix::new(1, 1, vec![r.det().unwrap()]))
            }),
        ),
        (
            "rtr_rpy2r",
            Box::new(|| {
                let r = rpy2r(&s("r"), &s("p"), &s("y"), RpyOrder::Zyx);
                simp(&(&r.transpose() * &r))
            }),
        ),
        (
            "rotz_sum",
            Box::new(|| simp(&(&rotz(&s("a")) * &rotz(&s("b"))))),
        ),
        (
            "cyclic_rule",
            Box::new(|| {
                let o = rotx(&half_pi());
                simp(&(&(&o * &roty(&s("theta"))) * &o.transpose()))
            }),
        ),
        (
            "gimbal_lock",
            Box::new(|| simp(&(&(&roty(&s("p")) * &rotz(&half_pi())) * &rotx(&s("y"))))),
        ),
        (
            "se3_times_inverse",
            Box::new(|| {
                let t = &transl(&s("x"), &s("y"), &s("z"))
                    * &rpy2tr(&s("r"), &s("p"), &s("w"), RpyOrder::Zyx);
                simp(&(&t * &t.inverse().unwrap()))
            }),
        ),
        (
            "rot2_cubed",
            Box::new(|| {
                let r = rot2(&s("theta"));
                simp(&(&(&r * &r) * &r))
            }),
        ),
        (
            "atan2_roll",
            Box::new(|| {
                let mut asm = Assumptions::new();
                parse_assumption("p in (-pi/2, pi/2)", &mut asm).unwrap();
                parse_assumption("r in (-pi, pi]", &mut asm).unwrap();
                let r = rpy2r(&s("r"), &s("p"), &s("y"), RpyOrder::Zyx);
                let e = r.entry(2, 1).atan2(r.entry(2, 2));
                Matrix::new(1, 1, vec![Simplifier::with_assumptions(asm).simplify(&e)])
            }),
        ),
    ]
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("simplify");
    for (name, f) in tasks() {
        g.bench_function(name, |b| b.iter(|| black_box(f())));
    }
    g.bench_function("whole_suite", |b| {
        let ts = tasks();
        b.iter(|| {
            for (_, f) in &ts {
                black_box(f());
            }
        })
    });
    // The ten tasks SymPy answers (benches/sympy_suite.py times the same ten), without
    // atan2_roll, which SymPy's simplify does not reach.
    g.bench_function("ten_tasks", |b| {
        let ts: Vec<Task> = tasks()
            .into_iter()
            .filter(|(n, _)| *n != "atan2_roll")
            .collect();
        assert_eq!(ts.len(), 10);
        b.iter(|| {
            for (_, f) in &ts {
                black_box(f());
            }
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
