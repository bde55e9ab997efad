//! Kernel specs whose kernel and parameter names are drawn from every back end's reserved
//! words, library names and the generator's own temporaries: each kernel, printed as C and
//! as JavaScript, declares every name once and none reserved (a parameter named `l1`, `t2`
//! or `sqrt` was captured, shadowed or would not compile), a reserved kernel name is an
//! error, and the emitted body evaluates as the definition does.
#![no_main]
use libfuzzer_sys::fuzz_target;
use pose::sym::codegen::foreign::{c_header, js_module};
use pose::sym::codegen::generate_str;
use pose::sym::codegen::names::{Reserved, C, JS};
use std::collections::{BTreeMap, BTreeSet};

const TEMPLATES: &[(&str, [&str; 2], &str)] = &[
    ("exp(A * B)", ["Scalar", "Vec3"], "UnitQuaternion"),
    ("A * B", ["UnitQuaternion", "Vec3"], "Vec3"),
    ("A * B", ["SO3", "SO3"], "SO3"),
    ("exp(A * B)", ["Scalar", "Twist3"], "SE3"),
    ("inverse(A) * B", ["VQPose", "Vec3"], "Vec3"),
    ("A * (B * A)", ["SE3", "SE3"], "SE3"),
    ("log(A * B)", ["SO3", "SO3"], "Vec3"),
    (
        "with_jacobians(exp(A * B), B)",
        ["Scalar", "Vec3"],
        "(UnitQuaternion, Mat3)",
    ),
];

const EXTRA: &[&str] = &[
    "t1", "t2", "t9", "t_", "l1", "l2", "l3", "l1001", "r", "a_0", "w_x", "k",
];

fn pool() -> Vec<&'static str> {
    let mut v: Vec<&str> = C
        .words
        .iter()
        .chain(JS.words)
        .chain(EXTRA)
        .copied()
        .collect();
    v.sort();
    v.dedup();
    v
}

/// The names one printed function declares (parameters and `const`s), each once, none
/// reserved.
fn check(lang: &Reserved, src: &str) {
    // A stack of blocks: a name is declared once in its block and the blocks around it (the
    // two arms of a branch each have their own).
    let mut blocks: Vec<BTreeSet<String>> = vec![BTreeSet::new()];
    let declare = |blocks: &mut Vec<BTreeSet<String>>, n: &str, line: &str| {
        let n = n.trim();
        let allowed = n == "out" && lang.language == "C";
        assert!(
            !lang.words.contains(&n) || allowed,
            "{}: '{n}' declared in {line}",
            lang.language
        );
        assert!(
            blocks.iter().all(|b| !b.contains(n)),
            "{}: '{n}' declared twice, at {line}",
            lang.language
        );
        blocks.last_mut().unwrap().insert(n.to_string());
    };
    for line in src.lines() {
        let l = line.trim();
        if l.starts_with('}') {
            blocks.pop();
        }
        let header = l
            .strip_prefix("static inline ")
            .or_else(|| l.strip_prefix("export function "));
        if let Some(h) = header {
            blocks = vec![BTreeSet::new()];
            let inside = &h[h.find('(').unwrap() + 1..h.rfind(')').unwrap()];
            for p in inside.split(',').filter(|p| !p.trim().is_empty()) {
                // `const double a[3]`, `double a`, `double out[4]` (C) or `a` (JS).
                let last = p.trim().rsplit(' ').next().unwrap_or("");
                declare(&mut blocks, last.split('[').next().unwrap_or(""), l);
            }
        } else if let Some(rest) = l.strip_prefix("const ") {
            let words: Vec<&str> = rest.split_whitespace().collect();
            // `const double name = …` (C) or `const name = …` (JS).
            let name = if words.get(1) == Some(&"=") {
                words[0]
            } else {
                words[1]
            };
            declare(&mut blocks, name, l);
        }
        if l.ends_with('{') && header.is_none() {
            blocks.push(BTreeSet::new());
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let [t, a, b, k, x, y] = match data {
        [t, a, b, k, x, y, ..] => [*t, *a, *b, *k, *x, *y],
        _ => return,
    };
    let names = pool();
    let pick = |i: u8| names[i as usize % names.len()];
    let (tpl, kinds, ret) = TEMPLATES[t as usize % TEMPLATES.len()];
    let (a, b) = (pick(a), pick(b));
    let kernel_name = if k % 4 == 0 { pick(k / 4) } else { "kern" };
    let body = tpl
        .replace('A', "\u{1}")
        .replace('B', b)
        .replace('\u{1}', a);
    let spec = format!(
        "pub fn {kernel_name}({a}: {}, {b}: {}) -> {ret} {{ {body} }}",
        kinds[0], kinds[1]
    );
    let Ok(kernel) = generate_str(&spec) else {
        return;
    };
    for (lang, text) in [
        (&C, c_header(std::slice::from_ref(&kernel))),
        (&JS, js_module(std::slice::from_ref(&kernel))),
    ] {
        match text {
            Ok(src) => check(lang, &src),
            Err(e) => assert!(
                lang.words.contains(&kernel_name) && e.contains("reserved"),
                "{spec}: {e}"
            ),
        }
    }
    // The emitted body against the definition, at one input of the bytes (group values
    // need not be valid: both sides are the same formulas).
    let mut env = BTreeMap::new();
    let mut v = 0.1 + x as f64 / 300.0;
    for (p, kind) in &kernel.params {
        for s in kind.symbols(p) {
            v = (v * 1.7 + y as f64 / 500.0 + 0.13) % 1.0;
            env.insert(pose::sym::Symbol::new(&s.to_string()), v - 0.5);
        }
    }
    if let (Ok(got), Ok(want)) = (kernel.body.eval(&env), kernel.definition.eval(&env)) {
        for (g, w) in got.iter().zip(&want) {
            if g.is_finite() && w.is_finite() {
                assert!(
                    (g - w).abs() <= 1e-6 * (1.0 + w.abs()),
                    "{spec}: {got:?} against {want:?}"
                );
            }
        }
    }
});
