//! `pose codegen` and `pose kernels`.

use pose_sym::codegen::{catalog::CATALOG, generate_str};
use serde_json::json;
use std::process::ExitCode;
use std::time::Instant;

/// `pose codegen 'SPEC'`: prints the expansion of one kernel spec.
pub fn codegen(args: &[String]) -> ExitCode {
    let [spec] = args else {
        eprintln!("Error: pose codegen needs one spec, e.g. pose codegen 'pub fn f(a: SO2, b: SO2) -> SO2 {{ a * b }}'");
        return ExitCode::from(2);
    };
    match generate_str(spec) {
        Ok(k) => {
            print!("{}", k.source());
            ExitCode::SUCCESS
        }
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

/// `pose kernels [--json]`: the kernel set pose-runtime is built from, with op counts.
pub fn kernels(args: &[String]) -> ExitCode {
    let json_out = match args {
        [] => false,
        [a] if a == "--json" => true,
        _ => {
            eprintln!("Error: pose kernels takes only --json");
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
