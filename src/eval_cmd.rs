//! `pose eval [--json] 'SCRIPT'` and `pose eval --json -` (one script a line on standard input).

use pose::session::Session;
use serde_json::json;
use std::io::{BufRead, Write};
use std::process::ExitCode;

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
    let mut session = Session::new();
    if script == "-" {
        let stdin = std::io::stdin();
        let mut out = std::io::stdout();
        for line in stdin.lock().lines() {
            let Ok(line) = line else { break };
            let v = match session.eval_last(&line) {
                Ok((_, v)) => v.to_json(),
                Err(e) => json!({"error": e.to_string()}),
            };
            if writeln!(out, "{v}").and_then(|_| out.flush()).is_err() {
                break;
            }
        }
        return ExitCode::SUCCESS;
    }
    match session.eval_last(script) {
        Ok((name, v)) => {
            if json_out {
                println!("{}", v.to_json());
            } else {
                println!("{name} =\n{}", v.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => crate::report::error(json_out, e.line, e.col, &e.message),
    }
}
