//! MATLAB's `format short`, as the chapter prints matrices: integers without decimals in
//! right-aligned columns, anything else with four decimals (an exact zero as `0`, a rounding
//! residue as `0.0000`, as the chapter prints `rotx(pi/2)`).

use std::fmt::Write;

/// Formats the rows of a matrix in MATLAB's short format, one line a row.
///
/// ```
/// use pose_runtime::format::format_short;
/// assert_eq!(format_short(&[vec![0.0, -2.0], vec![2.0, 0.0]]), "     0    -2\n     2     0");
/// assert_eq!(format_short(&[vec![0.98006, -0.19867]]), "    0.9801   -0.1987");
/// assert_eq!(format_short(&[vec![1.0, f64::INFINITY], vec![f64::NEG_INFINITY, f64::NAN]]), "     1   Inf\n  -Inf   NaN");
/// assert_eq!(format_short(&[vec![0.5, f64::INFINITY]]), "    0.5000       Inf");
/// ```
pub fn format_short(rows: &[Vec<f64>]) -> String {
    // Inf and NaN print as MATLAB's words and leave the other entries' format alone.
    let all_int = rows
        .iter()
        .flatten()
        .filter(|v| v.is_finite())
        .all(|v| v.fract() == 0.0 && v.abs() < 1e9);
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|v| {
                    if !v.is_finite() {
                        format_scalar(*v)
                    } else if all_int {
                        format!("{}", *v as i64)
                    } else if *v == 0.0 {
                        // An exact zero prints bare; a rounding residue prints 0.0000.
                        "0".to_string()
                    } else if v.abs() >= 1e5 || (v.abs() < 1e-4 && *v != 0.0 && v.abs() >= 5e-5) {
                        format!("{v:.4e}")
                    } else {
                        format!("{v:.4}")
                    }
                })
                .collect()
        })
        .collect();
    let width = if all_int {
        // An integer's digits and four spaces; Inf, -Inf or NaN and two.
        let room = |(v, c): (&f64, &String)| c.len() + if v.is_finite() { 4 } else { 2 };
        let cells_of = rows.iter().flatten().zip(cells.iter().flatten());
        cells_of.map(room).max().unwrap_or(5).max(5)
    } else {
        10
    };
    let mut out = String::new();
    for (i, r) in cells.iter().enumerate() {
        if i > 0 {
            out.push('\n');
        }
        for c in r {
            let _ = write!(out, "{c:>width$}");
        }
    }
    out
}

/// MATLAB's `%g` with 5 significant digits, as the chapter prints quaternions and twists
/// (`0.98335`, `0.034271`, `2.7082`, `0.5`, `1`).
///
/// ```
/// use pose_runtime::format::format_g;
/// assert_eq!(format_g(0.034271234), "0.034271");
/// assert_eq!(format_g(2.0), "2");
/// assert_eq!(format_g(-0.0), "0");
/// assert_eq!(format_g(4.4409e-15), "4.4409e-15");
/// ```
pub fn format_g(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let e = v.abs().log10().floor() as i32;
    if !(-5..5).contains(&e) {
        let s = format!("{v:.4e}");
        // Rust writes 4.4409e-15; MATLAB's %g writes the same mantissa, two-digit exponent.
        return match s.split_once('e') {
            Some((m, x)) => {
                let m = if m.contains('.') {
                    m.trim_end_matches('0').trim_end_matches('.')
                } else {
                    m
                };
                let (sign, d) = x.strip_prefix('-').map_or(("+", x), |d| ("-", d));
                format!("{m}e{sign}{d:0>2}")
            }
            None => s,
        };
    }
    let decimals = (4 - e).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A scalar in MATLAB's short format: an integer bare, `0.3000` with four decimals between
/// 0.001 and 1000, `4.4409e-15` otherwise.
///
/// ```
/// use pose_runtime::format::format_scalar;
/// assert_eq!(format_scalar(1.0), "1");
/// assert_eq!(format_scalar(0.3), "0.3000");
/// assert_eq!(format_scalar(4.440892098500626e-15), "4.4409e-15");
/// assert_eq!(format_scalar(-2.220446049250313e-16), "-2.2204e-16");
/// ```
pub fn format_scalar(v: f64) -> String {
    if v.is_nan() {
        return "NaN".into();
    }
    if v.is_infinite() {
        return if v > 0.0 { "Inf".into() } else { "-Inf".into() };
    }
    if v.fract() == 0.0 && v.abs() < 1e9 {
        return format!("{}", v as i64);
    }
    if (1e-3..1e3).contains(&v.abs()) {
        return format!("{v:.4}");
    }
    let s = format!("{v:.4e}");
    match s.split_once('e') {
        Some((m, x)) => {
            let (sign, d) = x.strip_prefix('-').map_or(("+", x), |d| ("-", d));
            format!("{m}e{sign}{d:0>2}")
        }
        None => s,
    }
}
