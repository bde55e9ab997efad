//! `pose eval [--json] 'SCRIPT'` and `pose eval --json -` (one script a line on standard input).

use crate::numeric::{NVal, Session};
use serde_json::json;
use std::io::{BufRead, Write};
use std::process::ExitCode;

fn show(v: &NVal) -> String {
    match v {
        NVal::Mat(m) => {
            let rows: Vec<Vec<f64>> = (0..m.nrows())
                .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
                .collect();
            pose_runtime::format::format_short(&rows)
        }
        other => other.to_json().to_string(),
    }
}

/// Runs `pose eval`.
pub fn eval(args: &[String]) -> ExitCode {
    let (json_out, script) = match args {
        [s] => (false, s.as_str()),
        [f, s] if f == "--json" => (true, s.as_str()),
        _ => {
            eprintln!(
                "Error: usage: pose eval [--json] 'SCRIPT' (or --json - to read lines from stdin)"
            );
            return ExitCode::from(2);
        }
    };
    let mut session = Session::default();
    if script == "-" {
        let stdin = std::io::stdin();
        let mut out = std::io::stdout();
        for line in stdin.lock().lines() {
            let Ok(line) = line else { break };
            let v = match session.run(&line) {
                Ok(v) => v.to_json(),
                Err(e) => {
                    json!({"error": format!("line {}, column {}: {}", e.line, e.col, e.message)})
                }
            };
            if writeln!(out, "{v}").and_then(|_| out.flush()).is_err() {
                break;
            }
        }
        return ExitCode::SUCCESS;
    }
    match session.run(script) {
        Ok(v) => {
            if json_out {
                println!("{}", v.to_json());
            } else {
                println!("{} =\n{}", session.last_name, show(&v));
            }
            ExitCode::SUCCESS
        }
        Err(e) => crate::report::error(json_out, e.line, e.col, &e.message),
    }
}
