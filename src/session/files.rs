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
    let meta = std::fs::metadata(path).or_else(|e| err(at, format!("readmatrix: {path}: {e}")))?;
    if meta.len() > MAX_SCRIPT {
        return err(
            at,
            format!("readmatrix: {path} is more than {MAX_SCRIPT} bytes, the session's limit"),
        );
    }
    let text = std::fs::read_to_string(Path::new(path))
        .or_else(|e| err(at, format!("readmatrix: {path}: {e}")))?;
    let mut data = Vec::new();
    let mut cols = None;
    let mut rows = 0;
    for (l, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line
            .split([',', ';', '\t', ' '])
            .filter(|f| !f.is_empty())
            .collect();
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
            let v = match f.to_ascii_lowercase().as_str() {
                "nan" => f64::NAN,
                "inf" | "+inf" => f64::INFINITY,
                "-inf" => f64::NEG_INFINITY,
                _ => f.parse::<f64>().or_else(|_| {
                    err(
                        at,
                        format!(
                            "readmatrix: {path} line {}, field {}: '{f}' is not a number",
                            l + 1,
                            k + 1
                        ),
                    )
                })?,
            };
            data.push(v);
        }
        rows += 1;
    }
    let cols = cols.unwrap_or(0);
    check(rows, cols, at)?;
    Ok(DMatrix::from_row_slice(rows, cols, &data))
}

fn field(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else if v.is_infinite() {
        if v > 0.0 { "Inf" } else { "-Inf" }.into()
    } else {
        format!("{v}")
    }
}

/// Writes a matrix as CSV (shortest decimals that read back exactly).
pub fn write(m: &DMatrix<f64>, path: &str, at: Span) -> R<()> {
    let mut s = String::with_capacity(m.len() * 20);
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            if j > 0 {
                s.push(',');
            }
            let _ = write!(s, "{}", field(m[(i, j)]));
        }
        s.push('\n');
    }
    std::fs::write(path, s).or_else(|e| err(at, format!("writematrix: {path}: {e}")))
}
