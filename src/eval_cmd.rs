//! `pose eval [--json] 'SCRIPT'` and `pose eval --json -` (one script a line on standard input).

use pose::session::Session;
use serde_json::json;
use std::io::Write;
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
        let mut input = stdin.lock();
        let mut out = std::io::stdout();
        let mut n = 0usize;
        loop {
            let line = match crate::lines::next(&mut input) {
                Ok(Some(l)) => l,
                Ok(None) => break,
                Err(e) => {
                    eprintln!("Error: reading standard input: {e}");
                    return ExitCode::from(2);
                }
            };
            n += 1;
            let v = match line {
                Err(byte) => json!({"error": format!("line {n}: byte {byte} is not UTF-8")}),
                Ok(line) => match session.eval_last(&line) {
                    Ok((_, v)) => v.to_json(),
                    Err(e) => json!({"error": e.to_string()}),
                },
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
            } else if let pose::session::Value::List(vals) = &v {
                // [th, w] = …: each output under its own name, as MATLAB prints them.
                for (n, x) in name.split(", ").zip(vals) {
                    println!("{n} =\n{}", x.display());
                }
            } else {
                println!("{name} =\n{}", v.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => crate::report::error(json_out, e.line, e.col, &e.message),
    }
}
