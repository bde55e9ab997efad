//! Complex values, for `eig` (Sect. 2.2.1.5: the eigenvalues of a rotation are 1 and
//! cos θ ± i sin θ): indexing, `angle`, `real`, `imag`, `abs`, `conj`, and MATLAB's display.

use super::args::Args;
use super::value::Value;
use super::R;
use nalgebra::{Complex, DMatrix};

/// `eig(A)`: the eigenvalues (a column), or with two outputs `[V, D]`: unit eigenvectors as
/// columns and the eigenvalues on D's diagonal. The order is ascending real part, then
/// descending imaginary part (LAPACK's order is unspecified; for a rotation this gives the
/// book's cos θ + i sin θ, cos θ − i sin θ, 1); each eigenvector's largest component is made
/// real and positive (LAPACK leaves its sign open — the book's first column is its negative).
pub(super) fn eig(a: &Args, nargout: usize) -> R<Value> {
    let m = a.mat(0)?;
    if m.nrows() != m.ncols() || m.is_empty() {
        return a.fail(
            0,
            format!("eig needs a square matrix, got {}x{}", m.nrows(), m.ncols()),
        );
    }
    if m.iter().any(|x| !x.is_finite()) {
        return a.fail(0, "eig: the matrix has a NaN or infinite entry");
    }
    let n = m.nrows();
    let mut vals: Vec<Complex<f64>> = m.clone().complex_eigenvalues().iter().copied().collect();
    vals.sort_by(|x, y| {
        x.re.partial_cmp(&y.re)
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(y.im.partial_cmp(&x.im).unwrap_or(std::cmp::Ordering::Equal))
    });
    // Rounding leaves pairs like 1 ± 1e-17i; call those real.
    for v in vals.iter_mut() {
        if v.im.abs() < 1e-14 * v.norm().max(1.0) {
            v.im = 0.0;
        }
    }
    if nargout < 2 {
        return Ok(Value::Complex(DMatrix::from_vec(n, 1, vals)));
    }
    let mc: DMatrix<Complex<f64>> = m.map(|x| Complex::new(x, 0.0));
    let mut vecs = DMatrix::<Complex<f64>>::zeros(n, n);
    for (j, lam) in vals.iter().enumerate() {
        // The null vector of A − λI: the right singular vector of its smallest singular value.
        let shifted = &mc - DMatrix::<Complex<f64>>::identity(n, n) * *lam;
        let svd = shifted.svd(false, true);
        let vt = svd.v_t.expect("asked for V");
        let k = (0..n)
            .min_by(|x, y| svd.singular_values[*x].total_cmp(&svd.singular_values[*y]))
            .expect("n > 0");
        let mut v: Vec<Complex<f64>> = (0..n).map(|i| vt[(k, i)].conj()).collect();
        let big = (0..n)
            .max_by(|x, y| v[*x].norm().total_cmp(&v[*y].norm()))
            .expect("n > 0");
        let phase = v[big].conj() / v[big].norm();
        let norm = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        for z in v.iter_mut() {
            *z = *z * phase / norm;
        }
        v[big].im = 0.0;
        for (i, z) in v.into_iter().enumerate() {
            vecs[(i, j)] = z;
        }
    }
    let d = DMatrix::from_fn(n, n, |i, j| {
        if i == j {
            vals[i]
        } else {
            Complex::new(0.0, 0.0)
        }
    });
    Ok(Value::List(vec![Value::Complex(vecs), Value::Complex(d)]))
}

/// A complex entry as MATLAB prints it: `0.9339 + 0.3574i`.
fn entry(z: Complex<f64>) -> String {
    let (sign, im) = if z.im < 0.0 {
        ('-', -z.im)
    } else {
        ('+', z.im.abs())
    };
    format!("{:.4} {sign} {:.4}i", z.re, im)
}

/// The display of a complex matrix, a row a line.
pub(super) fn display(m: &DMatrix<Complex<f64>>) -> String {
    let cells: Vec<Vec<String>> = (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| entry(m[(i, j)])).collect())
        .collect();
    let w = cells.iter().flatten().map(String::len).max().unwrap_or(0);
    cells
        .iter()
        .map(|r| r.iter().map(|c| format!("  {c:>w$}")).collect::<String>())
        .collect::<Vec<_>>()
        .join("\n")
}

/// `angle`, `real`, `imag`, `abs`, `conj` of a complex value.
pub(super) fn function(name: &str, m: &DMatrix<Complex<f64>>) -> Option<Value> {
    Some(match name {
        "angle" => Value::Num(m.map(|z| z.im.atan2(z.re)).into()),
        "real" => Value::Num(m.map(|z| z.re).into()),
        "imag" => Value::Num(m.map(|z| z.im).into()),
        "abs" => Value::Num(m.map(|z| z.norm()).into()),
        "conj" => Value::Complex(m.map(|z| z.conj())),
        _ => return None,
    })
}
