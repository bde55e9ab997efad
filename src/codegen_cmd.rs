//! `pose codegen` and `pose kernels`.

use pose_sym::codegen::{catalog::CATALOG, foreign, generate_str};
use serde_json::json;
use std::process::ExitCode;
use std::time::Instant;

/// The languages the generator prints.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Lang {
    Rust,
    C,
    Js,
}

/// Splits `--lang L` off the arguments.
fn lang_of(args: &[String]) -> Result<(Lang, Vec<String>), String> {
    let mut lang = None;
    let mut rest = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--lang" {
            let l = it.next().ok_or("--lang needs a language: rust, c or js")?;
            lang = Some(match l.as_str() {
                "rust" => Lang::Rust,
                "c" => Lang::C,
                "js" => Lang::Js,
                other => {
                    return Err(format!(
                        "--lang: unknown language '{other}' (rust, c or js)"
                    ))
                }
            });
        } else {
            rest.push(a.clone());
        }
    }
    Ok((lang.unwrap_or(Lang::Rust), rest))
}

/// Prints generated source, or its error (exit 1).
fn print_or_fail(text: Result<String, String>) -> ExitCode {
    match text {
        Ok(t) => {
            print!("{t}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("Error: {e}");
            ExitCode::from(1)
        }
    }
}

/// `pose codegen [--lang rust|c|js] 'SPEC'`: prints the expansion of one kernel spec.
pub fn codegen(args: &[String]) -> ExitCode {
    let (lang, rest) = match lang_of(args) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("Error: {e}");
            return ExitCode::from(2);
        }
    };
    let [spec] = rest.as_slice() else {
        eprintln!("Error: pose codegen needs one spec, e.g. pose codegen 'pub fn f(a: SO2, b: SO2) -> SO2 {{ a * b }}'");
        return ExitCode::from(2);
    };
    match generate_str(spec) {
        Ok(k) => print_or_fail(match lang {
            Lang::Rust => Ok(k.source()),
            Lang::C => foreign::c_header(std::slice::from_ref(&k)),
            Lang::Js => foreign::js_module(std::slice::from_ref(&k)),
        }),
        Err(e) => {
            let start = e.span().start();
            eprintln!(
                "Error: line {}, column {}: {e}",
                start.line,
                start.column + 1
            );
            ExitCode::from(1)
        }
    }
}

/// `pose kernels [--json | --lang c|js]`: the kernel set pose-runtime is built from, with op
/// counts, or the whole catalog as one C header or one JavaScript module.
pub fn kernels(args: &[String]) -> ExitCode {
    let (lang, rest) = match lang_of(args) {
        Ok(x) => x,
        Err(e) => {
            eprintln!("Error: {e}");
            return ExitCode::from(2);
        }
    };
    if lang != Lang::Rust || args.iter().any(|a| a == "--lang") {
        if !rest.is_empty() || lang == Lang::Rust {
            eprintln!("Error: pose kernels --lang takes c or js and nothing else (the Rust kernels are pose-runtime's)");
            return ExitCode::from(2);
        }
        let mut ks = Vec::new();
        for e in CATALOG {
            match generate_str(e.spec) {
                Ok(k) => ks.push(k),
                Err(err) => {
                    eprintln!("Error: {}: {err}", e.spec);
                    return ExitCode::from(1);
                }
            }
        }
        return print_or_fail(match lang {
            Lang::C => foreign::c_header(&ks),
            _ => foreign::js_module(&ks),
        });
    }
    let json_out = match rest.as_slice() {
        [] => false,
        [a] if a == "--json" => true,
        _ => {
            eprintln!("Error: pose kernels takes --json or --lang c|js");
            return ExitCode::from(2);
        }
    };
    let start = Instant::now();
    let mut rows = Vec::new();
    for e in CATALOG {
        let k = match generate_str(e.spec) {
            Ok(k) => k,
            Err(err) => {
                eprintln!("Error: {}: {err}", e.spec);
                return ExitCode::from(1);
            }
        };
        let c = k.ops;
        rows.push(json!({
            "name": k.name,
            "group": e.group,
            "op": e.op,
            "ops": c.total(),
            "breakdown": {"mul": c.mul, "add": c.add, "neg": c.neg, "div": c.div, "call": c.call},
        }));
    }
    if json_out {
        println!("{}", serde_json::Value::Array(rows));
    } else {
        println!("{:<22} {:<20} {:<14} {:>4}", "kernel", "group", "op", "ops");
        for r in &rows {
            println!(
                "{:<22} {:<20} {:<14} {:>4}",
                r["name"].as_str().unwrap_or(""),
                r["group"].as_str().unwrap_or(""),
                r["op"].as_str().unwrap_or(""),
                r["ops"]
            );
        }
        println!(
            "{} kernels generated in {:.0} ms",
            rows.len(),
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    ExitCode::SUCCESS
}
