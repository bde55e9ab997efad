//! How the commands report a positioned error: `Error: line L, column C: …` on standard
//! error, or one JSON object `{"error", "line", "col"}` with `--json`; exit status 1.

use serde_json::json;
use std::process::ExitCode;

/// Reports an error at (line, col) and returns the failing exit code.
pub fn error(json_out: bool, line: usize, col: usize, message: &str) -> ExitCode {
    if json_out {
        println!("{}", json!({"error": message, "line": line, "col": col}));
    } else {
        eprintln!("Error: line {line}, column {col}: {message}");
    }
    ExitCode::from(1)
}
