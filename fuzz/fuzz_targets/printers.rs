//! The plain printer against the reader: an expression built from the bytes (exact numbers
//! up to 38 digits and past them, symbols, sums, products, powers and the language's
//! functions), printed, read back by a session as `pose simplify` reads, must be the same
//! expression — no factor dropped, no precedence lost, no name the language lacks.
#![no_main]
use libfuzzer_sys::fuzz_target;
use pose::sym::{Expr, Func, Rat};

fn build(data: &[u8]) -> Option<Expr> {
    let mut stack: Vec<Expr> = Vec::new();
    let mut it = data.iter().copied();
    while let Some(op) = it.next() {
        let pop = |s: &mut Vec<Expr>| s.pop();
        let e = match op % 16 {
            0 => Expr::int(it.next()? as i64 - 100),
            1 => {
                // A big integer: up to 16 bytes.
                let n = (it.next()? % 16) as usize + 1;
                let mut v: i128 = 0;
                for _ in 0..n {
                    v = v.wrapping_mul(256).wrapping_add(it.next()? as i128);
                }
                Expr::num(Rat::int128(v / 2))
            }
            2 => Expr::num(Rat::new(
                it.next()? as i64 - 100,
                it.next()? as i64 % 50 + 1,
            )),
            3 => Expr::sym(["x", "y", "theta"][(it.next()? % 3) as usize]),
            4 => Expr::pi(),
            5 => {
                let (b, a) = (pop(&mut stack)?, pop(&mut stack)?);
                a + b
            }
            6 => {
                let (b, a) = (pop(&mut stack)?, pop(&mut stack)?);
                a * b
            }
            7 => {
                let (b, a) = (pop(&mut stack)?, pop(&mut stack)?);
                a - b
            }
            8 => {
                let (b, a) = (pop(&mut stack)?, pop(&mut stack)?);
                if b.is_zero() {
                    return None;
                }
                a / b
            }
            9 => pop(&mut stack)?.powi((it.next()? % 7) as i32 - 3),
            10 => pop(&mut stack)?.sin(),
            11 => pop(&mut stack)?.cos(),
            12 => pop(&mut stack)?.sqrt(),
            13 => pop(&mut stack)?.abs(),
            14 => {
                let (b, a) = (pop(&mut stack)?, pop(&mut stack)?);
                a.atan2(&b)
            }
            _ => {
                let (b, a) = (pop(&mut stack)?, pop(&mut stack)?);
                let f = [Func::Min, Func::Max][(it.next()? % 2) as usize];
                Expr::call(f, vec![a, b])
            }
        };
        if e.tree_size_capped(200) >= 200 {
            return None;
        }
        stack.push(e);
    }
    stack.pop()
}

fuzz_target!(|data: &[u8]| {
    let Some(e) = build(data) else {
        return;
    };
    let printed = e.to_string();
    let mut s = pose::session::Session::exact();
    match s.run(&format!("v = {printed};")) {
        Ok(()) => {}
        // A value the reader refuses (a division by zero folded at read, an exponent past its
        // limit) is not a printer's fault; any other refusal is.
        Err(m) if m.message.contains("division by zero") || m.message.contains("too large") => {
            return
        }
        Err(m) => panic!("{printed:?} does not read back: {m}"),
    }
    let Some(pose::session::Value::Sym(pose::sym::symbolic::SymValue::Scalar(back))) = s.var("v")
    else {
        // A number read back is a number printed.
        if let Some(pose::session::Value::Num(_)) = s.var("v") {
            assert!(e.free_symbols().is_empty(), "{printed:?}");
        }
        return;
    };
    if back == &e {
        return;
    }
    // The reader may build the same value in another canonical form (`-(a - b)/c` against
    // `(b - a)/c`): equal values, then — exactly, with rationals for the symbols, where no
    // function or π is left; else numerically at three points.
    let points = [
        [Rat::new(3, 7), Rat::new(-2, 5), Rat::new(5, 3)],
        [Rat::new(-11, 4), Rat::new(1, 9), Rat::new(2, 1)],
        [Rat::new(1, 2), Rat::new(7, 3), Rat::new(-3, 8)],
    ];
    // Huge constants make the value ill-conditioned (cos of 10^37): no numeric verdict.
    let mut huge = false;
    e.visit(&mut |n| {
        if let Some(r) = n.as_num() {
            huge |= r.to_f64().abs() > 1e6 || r.denom() > 1_000_000;
        }
    });
    for p in points {
        let m: std::collections::BTreeMap<pose::sym::Symbol, Expr> = ["x", "y", "theta"]
            .iter()
            .zip(p)
            .map(|(n, r)| (pose::sym::Symbol::new(n), Expr::num(r)))
            .collect();
        let (a, b) = (e.subs(&m), back.subs(&m));
        if let (Some(x), Some(y)) = (a.as_num(), b.as_num()) {
            assert_eq!(x, y, "{printed:?} reads back as {back}");
            continue;
        }
        let env = Default::default();
        // Where a nudge of 1e-12 in the point moves the value (cos of 10^21), the two forms'
        // roundings decide the digits: no numeric verdict there.
        let nudged: std::collections::BTreeMap<pose::sym::Symbol, Expr> = ["x", "y", "theta"]
            .iter()
            .zip(p)
            .map(|(n, r)| {
                let r = r.checked_mul(Rat::new(1_000_000_000_001, 1_000_000_000_000));
                (pose::sym::Symbol::new(n), Expr::num(r.unwrap_or(Rat::ONE)))
            })
            .collect();
        // A sine or cosine of an argument past 10^4 turns the two forms' last-bit roundings
        // of that argument into differences of 1e-12 and more, which a pole downstream
        // amplifies (cos of 3.9e8 under a division: 4e-6 seen): no numeric verdict there.
        let mut wild = false;
        a.visit(&mut |s| {
            if let pose::sym::Node::Call(Func::Sin | Func::Cos, args) = s.node() {
                if pose::sym::eval::eval(&args[0], &env).is_ok_and(|v: f64| v.abs() > 1e4) {
                    wild = true;
                }
            }
        });
        let steady = !wild && match (
            pose::sym::eval::eval(&a, &env),
            pose::sym::eval::eval(&e.subs(&nudged), &env),
        ) {
            (Ok(x), Ok(z)) => (x - z).abs() <= 1e-7 * (1.0 + x.abs()),
            _ => false,
        };
        match (
            pose::sym::eval::eval(&a, &env),
            pose::sym::eval::eval(&b, &env),
        ) {
            (Ok(x), Ok(y)) if steady && !huge && x.is_finite() && y.is_finite() => assert!(
                // A dropped factor or a lost parenthesis moves the value by far more; a
                // sine near its root amplifies the two forms' roundings (1e-8 seen).
                (x - y).abs() <= 1e-6 * (1.0 + x.abs()),
                "{printed:?} reads back as {back}: {x} against {y}"
            ),
            _ => {}
        }
    }
});
