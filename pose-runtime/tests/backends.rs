//! The C and JavaScript back ends against the Rust kernels: every catalog kernel printed as
//! C99 (compiled with `gcc -std=c99 -Wall -Werror`) and as an ES module (run with node), run
//! at 1,000 inputs each — valid group elements, a tenth of them at the identity and a tenth
//! at a half turn — and compared with the Rust kernel on the same inputs within 1e-13.

use pose_runtime::kernels::BY_NAME;
use pose_sym::codegen::catalog::CATALOG;
use pose_sym::codegen::foreign::{c_header, js_module};
use pose_sym::codegen::model::Kind;
use pose_sym::codegen::{generate_str, Kernel};
use std::path::{Path, PathBuf};
use std::process::Command;

const N: usize = 1000;

/// A small deterministic generator (an LCG), so every run sees the same inputs.
struct Gen(u64);

impl Gen {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }

    /// A unit quaternion: random, the identity (case 0) or a half turn (case 1).
    fn quat(&mut self, case: usize) -> [f64; 4] {
        let v = [
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
            self.range(-1.0, 1.0),
        ];
        let nv = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-3);
        let th = match case {
            0 => 0.0,
            1 => std::f64::consts::PI,
            _ => self.range(-3.1, 3.1),
        };
        let (s, c) = (th / 2.0).sin_cos();
        [c, s * v[0] / nv, s * v[1] / nv, s * v[2] / nv]
    }

    fn rot3(&mut self, case: usize) -> [f64; 9] {
        let [s, x, y, z] = self.quat(case);
        [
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
    }

    fn angle(&mut self, case: usize) -> f64 {
        match case {
            0 => 0.0,
            1 => std::f64::consts::PI,
            _ => self.range(-3.1, 3.1),
        }
    }

    /// The elements of a valid value of `kind`.
    fn value(&mut self, kind: Kind, case: usize) -> Vec<f64> {
        let t = |g: &mut Gen, n: usize| (0..n).map(|_| g.range(-2.0, 2.0)).collect::<Vec<_>>();
        match kind {
            Kind::Scalar => vec![self.angle(case)],
            Kind::Vec(n) => t(self, n),
            Kind::Twist2 | Kind::Twist3 => t(self, kind.size()),
            Kind::SO2 | Kind::Mat(2) => {
                let a = self.angle(case);
                if kind == Kind::SO2 {
                    vec![a.cos(), a.sin()]
                } else {
                    vec![a.cos(), -a.sin(), a.sin(), a.cos()]
                }
            }
            Kind::SE2 => {
                let a = self.angle(case);
                let mut v = vec![a.cos(), a.sin()];
                v.extend(t(self, 2));
                v
            }
            Kind::SO3 | Kind::Mat(3) => self.rot3(case).to_vec(),
            Kind::SE3 => {
                let mut v = self.rot3(case).to_vec();
                v.extend(t(self, 3));
                v
            }
            Kind::Mat(4) => {
                let r = self.rot3(case);
                let p = t(self, 3);
                let mut v = Vec::new();
                for i in 0..3 {
                    v.extend(&r[3 * i..3 * i + 3]);
                    v.push(p[i]);
                }
                v.extend([0.0, 0.0, 0.0, 1.0]);
                v
            }
            Kind::UnitQuaternion => self.quat(case).to_vec(),
            Kind::VQPose => {
                let mut v = t(self, 3);
                v.extend(self.quat(case));
                v
            }
            Kind::UnitDualQuaternion => {
                let q = self.quat(case);
                let p = t(self, 3);
                // d = ½ (0, p) q
                let (s, x, y, z) = (q[0], q[1], q[2], q[3]);
                let d = [
                    0.5 * (-p[0] * x - p[1] * y - p[2] * z),
                    0.5 * (p[0] * s + p[1] * z - p[2] * y),
                    0.5 * (-p[0] * z + p[1] * s + p[2] * x),
                    0.5 * (p[0] * y - p[1] * x + p[2] * s),
                ];
                let mut v = q.to_vec();
                v.extend(d);
                v
            }
            Kind::Mat(n) => t(self, n * n),
            Kind::Jac(r, c) => t(self, r * c),
        }
    }
}

struct Case {
    kernel: Kernel,
    nin: usize,
    nout: usize,
    inputs: Vec<f64>,
    expected: Vec<f64>,
}

/// Every catalog kernel with its inputs and the Rust kernel's outputs.
fn cases() -> Vec<Case> {
    assert_eq!(BY_NAME.len(), CATALOG.len());
    let mut g = Gen(2026);
    let mut out = Vec::new();
    for (e, (name, nin, nout, f)) in CATALOG.iter().zip(BY_NAME) {
        let kernel = generate_str(e.spec).unwrap();
        assert_eq!(kernel.name, *name);
        let mut inputs = Vec::with_capacity(N * nin);
        let mut expected = Vec::with_capacity(N * nout);
        for i in 0..N {
            let case = i % 10;
            let x: Vec<f64> = kernel
                .params
                .iter()
                .flat_map(|(_, k)| g.value(*k, case))
                .collect();
            assert_eq!(x.len(), *nin, "{name}");
            let mut y = vec![0.0; *nout];
            assert!(f(&x, &mut y), "{name}");
            inputs.extend(x);
            expected.extend(y);
        }
        out.push(Case {
            kernel,
            nin: *nin,
            nout: *nout,
            inputs,
            expected,
        });
    }
    out
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pose-backends-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write_f64s(path: &Path, cases: &[Case]) {
    let bytes: Vec<u8> = cases
        .iter()
        .flat_map(|c| c.inputs.iter())
        .flat_map(|v| v.to_le_bytes())
        .collect();
    std::fs::write(path, bytes).unwrap();
}

/// Compares a back end's outputs (all kernels, in order) with the Rust kernels'.
fn compare(lang: &str, bytes: &[u8], cases: &[Case]) {
    let got: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let want: usize = cases.iter().map(|c| c.expected.len()).sum();
    assert_eq!(got.len(), want, "{lang}: output length");
    let mut at = 0;
    let mut worst = (0.0f64, String::new());
    for c in cases {
        for (i, e) in c.expected.iter().enumerate() {
            let v = got[at + i];
            let ok = (v.is_nan() && e.is_nan()) || (v - e).abs() <= 1e-13;
            let err = (v - e).abs();
            if err > worst.0 {
                worst = (err, c.kernel.name.clone());
            }
            assert!(
                ok,
                "{lang} {}: output {} of input {}: {v} against Rust's {e}",
                c.kernel.name,
                i % c.nout,
                i / c.nout
            );
        }
        at += c.expected.len();
    }
    eprintln!(
        "{lang}: {} kernels × {N} inputs agree; largest difference {:.1e} ({})",
        cases.len(),
        worst.0,
        worst.1
    );
}

fn have(cmd: &str, arg: &str) -> bool {
    Command::new(cmd)
        .arg(arg)
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn c_kernels_compile_cleanly_and_agree_with_rust() {
    if !have("gcc", "--version") {
        eprintln!("skipped: gcc is not installed");
        return;
    }
    let cases = cases();
    let d = scratch("c");
    let kernels: Vec<Kernel> = cases.iter().map(|c| c.kernel.clone()).collect();
    std::fs::write(d.join("pose.h"), c_header(&kernels).unwrap()).unwrap();
    let mut main = String::from(
        "#include \"pose.h\"\n#include <stdio.h>\nint main(void) {\n    double in[64], out[128];\n    int i;\n    (void)out;\n",
    );
    for c in &cases {
        let mut args = Vec::new();
        let mut offset = 0;
        for (_, k) in &c.kernel.params {
            args.push(if k.is_scalar() {
                format!("in[{offset}]")
            } else {
                format!("in + {offset}")
            });
            offset += k.size();
        }
        let call = if c.kernel.ret.is_scalar() {
            format!("out[0] = {}({});", c.kernel.name, args.join(", "))
        } else {
            args.push("out".into());
            format!("{}({});", c.kernel.name, args.join(", "))
        };
        main.push_str(&format!(
            "    for (i = 0; i < {N}; i++) {{\n        if (fread(in, sizeof(double), {nin}, stdin) != {nin}) return 1;\n        {call}\n        fwrite(out, sizeof(double), {nout}, stdout);\n    }}\n",
            nin = c.nin,
            nout = c.nout,
        ));
    }
    main.push_str("    return 0;\n}\n");
    std::fs::write(d.join("main.c"), main).unwrap();
    let exe = d.join("kernels");
    let cc = Command::new("gcc")
        .args(["-std=c99", "-Wall", "-Werror", "-O1", "-o"])
        .arg(&exe)
        .arg(d.join("main.c"))
        .arg("-lm")
        .output()
        .unwrap();
    assert!(
        cc.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&cc.stderr)
    );
    // The float variants compile too.
    let mut fmain = String::from(
        "#include \"pose.h\"\nint main(void) {\n    float a[16] = {1}, b[16] = {1}, out[16];\n",
    );
    let so3 = cases
        .iter()
        .find(|c| c.kernel.name == "so3_compose")
        .unwrap();
    assert_eq!(so3.kernel.params.len(), 2);
    fmain.push_str("    so3_compose_f(a, b, out);\n    return (int)out[0] - 1;\n}\n");
    std::fs::write(d.join("float.c"), fmain).unwrap();
    let cc = Command::new("gcc")
        .args(["-std=c99", "-Wall", "-Werror", "-o"])
        .arg(d.join("float"))
        .arg(d.join("float.c"))
        .arg("-lm")
        .output()
        .unwrap();
    assert!(
        cc.status.success(),
        "gcc (float): {}",
        String::from_utf8_lossy(&cc.stderr)
    );
    let input = d.join("in.bin");
    write_f64s(&input, &cases);
    let run = Command::new(&exe)
        .stdin(std::fs::File::open(&input).unwrap())
        .output()
        .unwrap();
    assert!(run.status.success(), "the C driver failed");
    compare("C", &run.stdout, &cases);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn js_kernels_agree_with_rust() {
    if !have("node", "--version") {
        eprintln!("skipped: node is not installed");
        return;
    }
    let cases = cases();
    let d = scratch("js");
    let kernels: Vec<Kernel> = cases.iter().map(|c| c.kernel.clone()).collect();
    std::fs::write(d.join("pose.mjs"), js_module(&kernels).unwrap()).unwrap();
    let mut main = String::from(
        "import * as K from './pose.mjs';\nimport { readFileSync, writeFileSync } from 'node:fs';\nconst buf = readFileSync(process.argv[2]);\nconst x = new Float64Array(buf.buffer, buf.byteOffset, buf.length / 8);\nconst out = [];\nlet at = 0;\nfunction arg(n) { const v = Array.from(x.subarray(at, at + n)); at += n; return v; }\n",
    );
    for c in &cases {
        let args: Vec<String> = c
            .kernel
            .params
            .iter()
            .map(|(_, k)| {
                if k.is_scalar() {
                    "arg(1)[0]".to_string()
                } else {
                    format!("arg({})", k.size())
                }
            })
            .collect();
        let push = if c.kernel.ret.is_scalar() {
            "out.push(r);"
        } else {
            "out.push(...r);"
        };
        main.push_str(&format!(
            "for (let i = 0; i < {N}; i++) {{ const r = K.{}({}); {push} }}\n",
            c.kernel.name,
            args.join(", ")
        ));
    }
    main.push_str("writeFileSync(process.argv[3], Buffer.from(new Float64Array(out).buffer));\n");
    std::fs::write(d.join("main.mjs"), main).unwrap();
    let input = d.join("in.bin");
    write_f64s(&input, &cases);
    let output = d.join("out.bin");
    let run = Command::new("node")
        .arg(d.join("main.mjs"))
        .arg(&input)
        .arg(&output)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "node: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    compare("JavaScript", &std::fs::read(&output).unwrap(), &cases);
    let _ = std::fs::remove_dir_all(&d);
}
