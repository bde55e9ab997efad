//! The symbolic work budget: a random chain of nested `subs`, `sin`/`cos` compositions and
//! sums, then a random operation on the result (print, LaTeX, simplify, expand, diff,
//! taylor, rustcode, double) ends in a value or the limit's error (the limit lowered to a
//! hundredth so that inputs run fast) — never a hang (libFuzzer's
//! timeout), an abort or an internal error — and the session survives it.
#![no_main]
use libfuzzer_sys::fuzz_target;

const STEPS: [&str; 8] = [
    "s = subs(s, x, x + s);",
    "s = subs(s, x, sin(s));",
    "s = sin(s) + cos(s);",
    "s = s * s + x;",
    "s = subs(s, x, s^2);",
    "s = cos(s) / (1 + s^2);",
    "s = abs(s) - max(s, x);",
    "s = atan2(s, x + 2);",
];

const LAST: [&str; 9] = [
    "c = char(s);",
    "c = latex(s);",
    "c = simplify(s);",
    "c = expand(s);",
    "c = diff(s, x);",
    "c = taylor(s, x, 'Order', 3);",
    "c = rustcode(s);",
    "c = double(subs(s, x, 0.3));",
    "s",
];

fuzz_target!(|data: &[u8]| {
    let Some((&last, steps)) = data.split_last() else {
        return;
    };
    if steps.len() > 60 {
        return;
    }
    let mut script = String::from("syms x; s = x;");
    for b in steps {
        // A step, repeated 1-4 times in a loop.
        let (step, times) = (STEPS[(b % 8) as usize], 1 + (b / 8) % 4);
        script.push_str(&format!(" for i = 1:{times}, {step} end"));
    }
    let mut session = pose::session::Session::new();
    // A hundredth of the session's limit: the same checks are reached (each operation's
    // charge, the limit's error, the undo), a hundred times sooner, so that a campaign
    // runs millions of inputs rather than thousands.
    session.set_symbolic_work_limit(100_000);
    for stmt in [script.as_str(), LAST[(last % 9) as usize]] {
        if let Err(e) = session.run(stmt) {
            assert!(!e.message.contains("internal error"), "{stmt}: {e}");
        }
    }
    session.run("y = 1;").expect("the session survives");
});
