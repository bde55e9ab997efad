//! Numbers and symbols agree: an expression drawn from the bytes over the chapter's
//! constructors is evaluated numerically at a value, and symbolically then substituted; the
//! two must match (or both fail).
#![no_main]
use libfuzzer_sys::fuzz_target;
use pose::session::{Session, Value};

/// A matrix expression of `a` and `b` from the bytes (3x3 rotations and their products).
fn expr(data: &mut &[u8], depth: usize) -> String {
    let Some((&c, rest)) = data.split_first() else {
        return "eye(3)".into();
    };
    *data = rest;
    let leaf = [
        "rotx(a)",
        "roty(b)",
        "rotz(a + b)",
        "rpy2r(a, b, 0.5)",
        "eul2r(b, a, 1)",
        "angvec2r(a, [1 2 3])",
        "trexp(skew([a b 1]))",
    ];
    // Shallow enough that every case runs in milliseconds (the symbolic inverse of a sum
    // of products grows fast): inv only of a rotation.
    if depth > 3 || c < 128 {
        return leaf[c as usize % leaf.len()].into();
    }
    let l = expr(data, depth + 1);
    let r = expr(data, depth + 1);
    match c % 4 {
        0 => format!("({l}) * ({r})"),
        1 => format!("({l})'"),
        2 => format!("({l}) + ({r})"),
        _ => format!("inv({}) * ({r})", leaf[c as usize % leaf.len()]),
    }
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 2 {
        return;
    }
    let (a, b) = (data[0] as f64 / 40.0 - 3.0, data[1] as f64 / 40.0 - 3.0);
    let mut rest = &data[2..];
    let e = expr(&mut rest, 0);
    let mut n = Session::new();
    let num = n.run(&format!("a = {a:?}; b = {b:?}; M = {e};"));
    let mut s = Session::new();
    let sym = s.run(&format!(
        "syms a b\nM = double(subs({e}, [a b], [{a:?} {b:?}]));"
    ));
    match (num, sym) {
        (Ok(()), Ok(())) => {
            let (Some(Value::Num(x)), Some(Value::Num(y))) = (n.var("M"), s.var("M")) else {
                panic!("{e}: not numbers");
            };
            let (x, y) = (&**x, &**y);
            let scale = x.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            assert!(
                (x - y).abs().max() <= 1e-9 * scale,
                "{e} at a={a}, b={b}:\n{x}\n{y}"
            );
        }
        (Err(_), Err(_)) => {}
        (n, s) => panic!("{e} at a={a}, b={b}: numeric {n:?}, symbolic {s:?}"),
    }
});
