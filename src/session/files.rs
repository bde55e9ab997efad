//! `readmatrix` and `writematrix`: a user's own points in and out as CSV — one row a line,
//! fields separated by commas (or spaces, tabs or semicolons when reading), numbers written
//! to round-trip exactly, `NaN`, `Inf` and `-Inf` by name.

use super::limits::{check, MAX_SCRIPT};
use super::{err, R};
use nalgebra::DMatrix;
use pose_sym::lang::ast::Span;
use std::fmt::Write;
use std::path::Path;

/// Reads a matrix from a CSV file; every field must be a number and every row as long as
/// the first.
pub fn read(path: &str, at: Span) -> R<DMatrix<f64>> {
    // Read at most one byte past the limit, whatever the file is: a device such as
    // /dev/zero reports no length and never ends.
    let file = std::fs::File::open(Path::new(path))
        .or_else(|e| err(at, format!("readmatrix: {path}: {e}")))?;
    let mut bytes = Vec::new();
    std::io::Read::read_to_end(&mut std::io::Read::take(file, MAX_SCRIPT + 1), &mut bytes)
        .or_else(|e| err(at, format!("readmatrix: {path}: {e}")))?;
    if bytes.len() as u64 > MAX_SCRIPT {
        return err(
            at,
            format!("readmatrix: {path} is more than {MAX_SCRIPT} bytes, the session's limit"),
        );
    }
    let text = match String::from_utf8(bytes) {
        Ok(t) => t,
        Err(e) => {
            return err(
                at,
                format!(
                    "readmatrix: {path}: byte {} is not UTF-8 text",
                    e.utf8_error().valid_up_to() + 1
                ),
            )
        }
    };
    let mut data = Vec::new();
    let mut cols = None;
    let mut rows = 0;
    // One buffer for every line's fields (a million lines, a million vectors otherwise).
    let mut fields: Vec<&str> = Vec::new();
    for (l, line) in text.lines().enumerate() {
        let line = line.trim_matches(|c: char| c == ' ' || c == '\r');
        if line.is_empty() {
            continue;
        }
        fields.clear();
        split_fields(line, &mut fields);
        match cols {
            None => cols = Some(fields.len()),
            Some(n) if n != fields.len() => {
                return err(
                    at,
                    format!(
                        "readmatrix: {path} line {}: {} fields where the first row has {n}",
                        l + 1,
                        fields.len()
                    ),
                )
            }
            _ => {}
        }
        for (k, f) in fields.iter().enumerate() {
            let v = match number(f) {
                Some(v) => v,
                None => {
                    return err(
                        at,
                        format!(
                            "readmatrix: {path} line {}, field {}: '{f}' is not a number",
                            l + 1,
                            k + 1
                        ),
                    )
                }
            };
            data.push(v);
        }
        rows += 1;
    }
    let cols = cols.unwrap_or(0);
    check(rows, cols, at)?;
    Ok(DMatrix::from_row_slice(rows, cols, &data))
}

/// The fields of a line as MATLAB's readmatrix reads them: a comma, semicolon or tab ends
/// a field, so two in a row leave an empty field between them (read as NaN); runs of spaces
/// separate fields as one.
fn split_fields<'a>(line: &'a str, fields: &mut Vec<&'a str>) {
    // Closures, not the arrays of separators clippy suggests: those read 1M rows in
    // 420-437 ms, these in 257-299.
    #[allow(clippy::manual_pattern_char_comparison)]
    let hard = |c: char| matches!(c, ',' | ';' | '\t');
    if !line.contains(hard) {
        fields.extend(line.split(' ').filter(|f| !f.is_empty()));
        return;
    }
    for part in line.split(hard) {
        let part = part.trim_matches(' ');
        if part.is_empty() {
            fields.push("");
        } else {
            fields.extend(part.split(' ').filter(|f| !f.is_empty()));
        }
    }
}

/// A field's number: decimal (Rust's `f64` syntax: `1e-7`, `.5`, `+3`), or `NaN`, `Inf`,
/// `-Inf`, `Infinity` in any case — all of which Rust's parser takes.
fn number(f: &str) -> Option<f64> {
    if f.is_empty() {
        return Some(f64::NAN);
    }
    f.parse::<f64>().ok()
}

/// Writes a matrix as CSV (shortest decimals that read back exactly).
pub fn write(m: &DMatrix<f64>, path: &str, at: Span) -> R<()> {
    let mut s = String::with_capacity(m.len() * 20);
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            if j > 0 {
                s.push(',');
            }
            let v = m[(i, j)];
            if v.is_nan() {
                s.push_str("NaN");
            } else if v.is_infinite() {
                s.push_str(if v > 0.0 { "Inf" } else { "-Inf" });
            } else {
                let _ = write!(s, "{v}");
            }
        }
        s.push('\n');
    }
    std::fs::write(path, s).or_else(|e| err(at, format!("writematrix: {path}: {e}")))
}
