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
/// ```
pub fn format_short(rows: &[Vec<f64>]) -> String {
    let all_int = rows
        .iter()
        .flatten()
        .all(|v| v.fract() == 0.0 && v.abs() < 1e9);
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            r.iter()
                .map(|v| {
                    if all_int {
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
        cells.iter().flatten().map(String::len).max().unwrap_or(1) + 4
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
