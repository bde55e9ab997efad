//! The simplifier at scale: det and RᵀR of chains R = R·rotx/roty/rotz(aᵢ) of N = 2 … 40
//! rotations, and T·T⁻¹ of an N-joint arm (each joint trotz(q)·transl(a, 0, d)·trotx(α)),
//! each timed from building the chain to the simplified output. Run with
//! `cargo bench -p pose-sym --bench scaling`; the README quotes its table.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use pose_sym::construct::*;
use pose_sym::matrix::Matrix;
use pose_sym::simplify::Simplifier;
use pose_sym::Expr;
use std::hint::black_box;

fn s(n: String) -> Expr {
    Expr::sym(&n)
}

fn chain(n: usize) -> Matrix {
    let mut r = Matrix::identity(3);
    for i in 0..n {
        let axis = [Axis::Y, Axis::Z, Axis::X][i % 3];
        r = &r * &rot_axis(axis, &s(format!("a{i}")));
    }
    r
}

fn arm(n: usize) -> Matrix {
    let mut t = Matrix::identity(4);
    for i in 0..n {
        let joint = &(&trotz(&s(format!("q{i}")))
            * &transl(&s(format!("a{i}")), &Expr::zero(), &s(format!("d{i}"))))
            * &trotx(&s(format!("alpha{i}")));
        t = &t * &joint;
    }
    t
}

fn check(decided: bool, what: &str, n: usize) {
    assert!(decided, "{what} of {n} was not decided");
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("scaling");
    for n in [2, 4, 6, 8, 10, 20, 30, 40] {
        g.bench_with_input(BenchmarkId::new("det_chain", n), &n, |b, &n| {
            b.iter(|| {
                let out = Simplifier::new().simplify_all(&[chain(n).det().unwrap()]);
                check(out.exprs[0].is_one(), "det", n);
                black_box(out)
            })
        });
        g.bench_with_input(BenchmarkId::new("rtr_chain", n), &n, |b, &n| {
            b.iter(|| {
                let r = chain(n);
                let out = Simplifier::new().simplify_matrix(&(&r.transpose() * &r));
                check(out.matrix == Matrix::identity(3), "RᵀR", n);
                black_box(out)
            })
        });
    }
    for n in [1, 2, 3, 4, 5, 6, 10, 20, 40] {
        g.bench_with_input(BenchmarkId::new("tinv_arm", n), &n, |b, &n| {
            b.iter(|| {
                let t = arm(n);
                let out = Simplifier::new().simplify_matrix(&(&t * &t.inverse().unwrap()));
                check(out.matrix == Matrix::identity(4), "T·T⁻¹", n);
                black_box(out)
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
