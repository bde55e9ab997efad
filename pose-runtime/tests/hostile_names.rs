//! Kernels whose parameters are named as every back end's reserved words, library names and
//! the generator's own intermediates (`t1`, `l1`, `out`, `int`, `sqrt`, `NULL`, `Math`,
//! `eval` …), printed as C and JavaScript, compiled with `gcc -std=c99 -Wall -Werror` and
//! run with node, and compared with pose-sym's evaluation of each spec as written (its
//! definition, before any lowering or renaming). A name that shadowed, captured or failed to
//! compile once gave a non-unit quaternion or no program at all (issue 27).

use pose_sym::codegen::foreign::{c_header, js_module};
use pose_sym::codegen::model::Kind;
use pose_sym::codegen::names::{C, JS};
use pose_sym::codegen::{generate_str, Kernel};
use pose_sym::Symbol;
use std::collections::BTreeMap;
use std::process::Command;

/// (spec with A and B for the parameter names, the kinds of A and B).
const TEMPLATES: &[(&str, [&str; 2])] = &[
    ("exp(A * B)", ["Scalar", "Vec3"]),
    ("A * B", ["UnitQuaternion", "Vec3"]),
    ("A * B", ["SO3", "SO3"]),
    ("exp(A * B)", ["Scalar", "Twist3"]),
    ("A * (B * A)", ["SE3", "SE3"]),
    ("inverse(A) * B", ["VQPose", "Vec3"]),
];

fn ret_of(t: usize) -> &'static str {
    ["UnitQuaternion", "Vec3", "SO3", "SE3", "SE3", "Vec3"][t]
}

/// The names to try: both languages' reserved words, the generator's temporaries and lets,
/// and names of a parameter's elements.
fn pool() -> Vec<String> {
    let mut v: Vec<String> = C
        .words
        .iter()
        .chain(JS.words)
        .map(|s| s.to_string())
        .collect();
    v.extend(
        [
            "t1", "t2", "t9", "t_1", "l1", "l2", "l3", "l1001", "out", "r", "x", "a_0",
        ]
        .map(String::from),
    );
    v.sort();
    v.dedup();
    v
}

struct Gen(u64);

impl Gen {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    fn value(&mut self, kind: &str) -> Vec<f64> {
        let quat = |g: &mut Gen| {
            let q = [g.unit(), g.unit(), g.unit(), g.unit()];
            let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            q.map(|x| x / n)
        };
        let rot = |g: &mut Gen| {
            let [s, x, y, z] = quat(g);
            vec![
                1.0 - 2.0 * (y * y + z * z),
                2.0 * (x * y - s * z),
                2.0 * (x * z + s * y),
                2.0 * (x * y + s * z),
                1.0 - 2.0 * (x * x + z * z),
                2.0 * (y * z - s * x),
                2.0 * (x * z - s * y),
                2.0 * (y * z + s * x),
                1.0 - 2.0 * (x * x + y * y),
            ]
        };
        match kind {
            "Scalar" => vec![2.0 * self.unit()],
            "Vec3" => (0..3).map(|_| self.unit()).collect(),
            "Twist3" => (0..6).map(|_| self.unit()).collect(),
            "UnitQuaternion" => quat(self).to_vec(),
            "SO3" => rot(self),
            "SE3" => {
                let mut v = rot(self);
                v.extend((0..3).map(|_| self.unit()));
                v
            }
            _ => {
                let mut v: Vec<f64> = (0..3).map(|_| self.unit()).collect();
                v.extend(quat(self));
                v
            }
        }
    }
}

struct Case {
    kernel: Kernel,
    inputs: Vec<Vec<Vec<f64>>>,
    expected: Vec<Vec<f64>>,
}

/// Every name of the pool as the first and as the second parameter of some template.
fn cases() -> Vec<Case> {
    let names = pool();
    let mut g = Gen(27);
    let mut out = Vec::new();
    for (i, a) in names.iter().enumerate() {
        let b = &names[(i * 7 + 3) % names.len()];
        if a == b {
            continue;
        }
        let t = i % TEMPLATES.len();
        let (body, kinds) = TEMPLATES[t];
        let body = body
            .replace('A', "\u{1}")
            .replace('B', b)
            .replace('\u{1}', a);
        let spec = format!(
            "pub fn k{i}({a}: {}, {b}: {}) -> {} {{ {body} }}",
            kinds[0],
            kinds[1],
            ret_of(t)
        );
        // Rust keywords (`static`, `true`, `fn` …) are not parameters a spec can have.
        let Ok(kernel) = generate_str(&spec) else {
            continue;
        };
        let mut inputs = Vec::new();
        let mut expected = Vec::new();
        for _ in 0..4 {
            let args: Vec<Vec<f64>> = kinds.iter().map(|k| g.value(k)).collect();
            let mut env = BTreeMap::new();
            for ((p, kind), v) in kernel.params.iter().zip(&args) {
                for (s, x) in kind.symbols(p).iter().zip(v) {
                    env.insert(Symbol::new(&s.to_string()), *x);
                }
            }
            expected.push(kernel.definition.eval(&env).unwrap());
            inputs.push(args);
        }
        out.push(Case {
            kernel,
            inputs,
            expected,
        });
    }
    assert!(out.len() > 100, "{} kernels", out.len());
    out
}

fn have(cmd: &str) -> bool {
    Command::new(cmd)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

fn scratch(what: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("pose-names-{what}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn check(lang: &str, printed: &str, cases: &[Case]) {
    let got: Vec<f64> = printed
        .split_whitespace()
        .map(|w| w.parse().unwrap_or_else(|_| panic!("{lang}: {w}")))
        .collect();
    let want: Vec<f64> = cases
        .iter()
        .flat_map(|c| c.expected.iter().flatten().copied())
        .collect();
    assert_eq!(got.len(), want.len(), "{lang}: output count");
    let mut at = 0;
    for c in cases {
        for e in &c.expected {
            for (k, w) in e.iter().enumerate() {
                let x = got[at];
                assert!(
                    (x - w).abs() <= 1e-12 * (1.0 + w.abs()),
                    "{lang}: {} output {k}: {x} against the definition's {w}\n{:?}",
                    c.kernel.name,
                    c.kernel.params
                );
                at += 1;
            }
        }
    }
}

fn literal(v: &[f64]) -> String {
    let s: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
    s.join(", ")
}

#[test]
fn c_kernels_with_hostile_names_compile_cleanly_and_agree_with_the_definition() {
    if !have("gcc") {
        eprintln!("skipped: gcc is not installed");
        return;
    }
    let cases = cases();
    let d = scratch("c");
    let kernels: Vec<Kernel> = cases.iter().map(|c| c.kernel.clone()).collect();
    std::fs::write(d.join("k.h"), c_header(&kernels).unwrap()).unwrap();
    let mut main =
        String::from("#include \"k.h\"\n#include <stdio.h>\nint main(void) {\n    double r[16];\n");
    for (ci, c) in cases.iter().enumerate() {
        for (ii, args) in c.inputs.iter().enumerate() {
            let mut call = Vec::new();
            for (ai, a) in args.iter().enumerate() {
                if a.len() == 1 && c.kernel.params[ai].1 == Kind::Scalar {
                    call.push(format!("{:e}", a[0]));
                } else {
                    let v = format!("v{ci}_{ii}_{ai}");
                    main.push_str(&format!(
                        "    const double {v}[{}] = {{{}}};\n",
                        a.len(),
                        literal(a)
                    ));
                    call.push(v);
                }
            }
            call.push("r".into());
            main.push_str(&format!(
                "    {}({});\n    for (int i = 0; i < {}; i++) printf(\"%.17g\\n\", r[i]);\n",
                c.kernel.name,
                call.join(", "),
                c.kernel.ret.size()
            ));
        }
    }
    main.push_str("    return 0;\n}\n");
    std::fs::write(d.join("main.c"), &main).unwrap();
    let cc = Command::new("gcc")
        .args(["-std=c99", "-Wall", "-Werror", "-O0", "-o"])
        .arg(d.join("main"))
        .arg(d.join("main.c"))
        .arg("-lm")
        .output()
        .unwrap();
    assert!(
        cc.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&cc.stderr)
    );
    let run = Command::new(d.join("main")).output().unwrap();
    assert!(run.status.success());
    check("C", &String::from_utf8_lossy(&run.stdout), &cases);
    eprintln!("C: {} kernels with hostile names agree", cases.len());
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn js_kernels_with_hostile_names_run_and_agree_with_the_definition() {
    if !have("node") {
        eprintln!("skipped: node is not installed");
        return;
    }
    let cases = cases();
    let d = scratch("js");
    let kernels: Vec<Kernel> = cases.iter().map(|c| c.kernel.clone()).collect();
    std::fs::write(d.join("k.mjs"), js_module(&kernels).unwrap()).unwrap();
    let mut main = String::from("import * as K from './k.mjs';\nconst out = [];\n");
    for c in &cases {
        for args in &c.inputs {
            let call: Vec<String> = args
                .iter()
                .zip(&c.kernel.params)
                .map(|(a, (_, k))| {
                    if *k == Kind::Scalar {
                        format!("{:e}", a[0])
                    } else {
                        format!("[{}]", literal(a))
                    }
                })
                .collect();
            main.push_str(&format!(
                "{{ const r = K.{}({}); out.push(...(Array.isArray(r) ? r : [r])); }}\n",
                c.kernel.name,
                call.join(", ")
            ));
        }
    }
    main.push_str("console.log(out.map(x => x.toPrecision(17)).join('\\n'));\n");
    std::fs::write(d.join("main.mjs"), &main).unwrap();
    let run = Command::new("node")
        .arg(d.join("main.mjs"))
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "node: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    check("JavaScript", &String::from_utf8_lossy(&run.stdout), &cases);
    eprintln!(
        "JavaScript: {} kernels with hostile names agree",
        cases.len()
    );
    let _ = std::fs::remove_dir_all(&d);
}
