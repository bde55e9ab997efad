//! Printers: MATLAB-like plain text (as the chapter prints symbolic results), LaTeX and Rust.
//!
//! ```
//! use pose_sym::{print, Expr};
//! let t = Expr::sym("theta");
//! let e = (Expr::int(2) * &t).cos() - t.sin() / Expr::int(2);
//! assert_eq!(print::plain(&e), "cos(2*theta) - sin(theta)/2");
//! assert_eq!(print::latex(&e), r"\cos\left(2 \theta\right) - \frac{\sin\left(\theta\right)}{2}");
//! assert_eq!(print::rust(&e), "((2.0 * theta).cos() - (theta.sin() / 2.0))");
//! ```

use crate::expr::{Expr, Func, Node};
use crate::rational::Rat;

/// Sum terms in printing order: positive terms before negative ones (`1 - x`, `x + 1`,
/// `2*cos(theta)^2 - 1`), a constant after the other terms of its sign.
fn print_order(ts: &[Expr]) -> Vec<Expr> {
    let key = |t: &Expr| (t.is_negated(), t.as_num().is_some());
    let mut v = ts.to_vec();
    v.sort_by_key(key);
    v
}

/// Splits a product into (sign, |coefficient|, numerator factors, denominator factors).
fn split_fraction(e: &Expr) -> (bool, Rat, Vec<Expr>, Vec<Expr>) {
    let (c, rest) = e.split_coeff();
    // A second number in a product (one the coefficient could not take exactly) is a
    // factor like any other: printed, never dropped.
    let fs = match rest.node() {
        Node::Mul(fs) => fs.clone(),
        _ if rest.is_one() => vec![],
        _ => vec![rest],
    };
    let mut num = Vec::new();
    let mut den = Vec::new();
    for f in fs {
        match f.node() {
            Node::Pow(b, k) if *k < 0 => den.push(b.powi(-k)),
            _ => num.push(f),
        }
    }
    (c.is_negative(), c.abs(), num, den)
}

/// MATLAB-like plain text: `cos(2*theta)`, `-sin(theta)`, `x^2 + y^2`, `atan2(y, x)`, `pi/2`.
pub fn plain(e: &Expr) -> String {
    let mut s = String::new();
    plain_into(e, &mut s);
    s
}

fn plain_into(e: &Expr, s: &mut String) {
    crate::budget::charge(1);
    match e.node() {
        Node::Num(r) => s.push_str(&r.to_string()),
        Node::Pi => s.push_str("pi"),
        Node::Sym(x) => s.push_str(x.name()),
        Node::Add(ts) => {
            for (i, t) in print_order(ts).iter().enumerate() {
                if i == 0 {
                    plain_into(t, s);
                } else if t.is_negated() {
                    s.push_str(" - ");
                    plain_into(&-t, s);
                } else {
                    s.push_str(" + ");
                    plain_into(t, s);
                }
            }
        }
        Node::Mul(_) | Node::Pow(..) => plain_product(e, s),
        Node::Call(f, args) if f.is_comparison() => {
            let op = match f {
                Func::Lt => "<",
                Func::Le => "<=",
                Func::Gt => ">",
                Func::Ge => ">=",
                Func::Eq => "==",
                _ => "~=",
            };
            s.push('(');
            plain_into(&args[0], s);
            s.push_str(&format!(" {op} "));
            plain_into(&args[1], s);
            s.push(')');
        }
        Node::Call(f, args) => {
            // select(c, a, b) is MATLAB's piecewise(c, a, b), which the session reads back.
            s.push_str(if *f == Func::Select {
                "piecewise"
            } else {
                f.name()
            });
            s.push('(');
            for (i, a) in args.iter().enumerate() {
                if i > 0 {
                    s.push_str(", ");
                }
                plain_into(a, s);
            }
            s.push(')');
        }
    }
}

fn plain_factor(f: &Expr, s: &mut String) {
    match f.node() {
        Node::Add(_) => {
            s.push('(');
            plain_into(f, s);
            s.push(')');
        }
        Node::Pow(b, k) => {
            plain_base(b, s);
            s.push_str(&format!("^{k}"));
        }
        _ => plain_into(f, s),
    }
}

fn plain_base(b: &Expr, s: &mut String) {
    let atomic = match b.node() {
        Node::Num(r) => r.is_integer() && !r.is_negative(),
        Node::Sym(_) | Node::Pi | Node::Call(..) => true,
        _ => false,
    };
    if atomic {
        plain_into(b, s);
    } else {
        s.push('(');
        plain_into(b, s);
        s.push(')');
    }
}

fn plain_product(e: &Expr, s: &mut String) {
    let (neg, c, num, den) = split_fraction(e);
    if neg {
        s.push('-');
    }
    let mut parts = Vec::new();
    if c.numer() != 1 || num.is_empty() {
        parts.push(c.numer().to_string());
    }
    for f in &num {
        let mut t = String::new();
        plain_factor(f, &mut t);
        parts.push(t);
    }
    s.push_str(&parts.join("*"));
    let mut dparts = Vec::new();
    if c.denom() != 1 {
        dparts.push(c.denom().to_string());
    }
    for f in &den {
        let mut t = String::new();
        plain_factor(f, &mut t);
        dparts.push(t);
    }
    if !dparts.is_empty() {
        s.push('/');
        if dparts.len() > 1 {
            s.push('(');
            s.push_str(&dparts.join("*"));
            s.push(')');
        } else {
            s.push_str(&dparts[0]);
        }
    }
}

const GREEK: [&str; 24] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "varphi",
];

fn latex_symbol(name: &str) -> String {
    let (head, sub) = match name.split_once('_') {
        Some((h, t)) => (h, Some(t)),
        None => (name, None),
    };
    let head = if GREEK.contains(&head) {
        format!("\\{head}")
    } else {
        head.to_string()
    };
    match sub {
        Some(t) => format!("{head}_{{{}}}", latex_symbol(t)),
        None => head,
    }
}

/// LaTeX: `\cos\left(2 \theta\right)`, `\frac{a}{b}`, `\sqrt{x}`.
pub fn latex(e: &Expr) -> String {
    let s = latex_node(e);
    // Each level builds its text from its operands' texts: the copying is the work.
    crate::budget::charge(1 + s.len() as u64 / 16);
    s
}

fn latex_node(e: &Expr) -> String {
    match e.node() {
        Node::Num(r) if r.is_integer() => r.to_string(),
        Node::Num(r) => {
            let sign = if r.is_negative() { "-" } else { "" };
            format!("{sign}\\frac{{{}}}{{{}}}", r.numer().abs(), r.denom())
        }
        Node::Pi => "\\pi".into(),
        Node::Sym(x) => latex_symbol(x.name()),
        Node::Add(ts) => {
            let mut s = String::new();
            for (i, t) in print_order(ts).iter().enumerate() {
                if i == 0 {
                    s.push_str(&latex(t));
                } else if t.is_negated() {
                    s.push_str(" - ");
                    s.push_str(&latex(&-t));
                } else {
                    s.push_str(" + ");
                    s.push_str(&latex(t));
                }
            }
            s
        }
        Node::Mul(_) | Node::Pow(..) => {
            let (neg, c, num, den) = split_fraction(e);
            let factor = |f: &Expr| match f.node() {
                Node::Add(_) => format!("\\left({}\\right)", latex(f)),
                Node::Pow(b, k) => {
                    let base = match b.node() {
                        Node::Sym(_) | Node::Pi => latex(b),
                        Node::Num(r) if r.is_integer() && !r.is_negative() => latex(b),
                        _ => format!("\\left({}\\right)", latex(b)),
                    };
                    format!("{base}^{{{k}}}")
                }
                _ => latex(f),
            };
            // Juxtaposed, but a number after a number takes \cdot (`10 10` would read as
            // one number).
            let join = |c: i128, fs: &[Expr]| {
                let mut s = String::new();
                let mut last_number = false;
                if c != 1 || fs.is_empty() {
                    s.push_str(&c.to_string());
                    last_number = true;
                }
                for f in fs {
                    let number = f.as_num().is_some()
                        || matches!(f.node(), Node::Pow(b, _) if b.as_num().is_some());
                    if !s.is_empty() {
                        s.push_str(if number && last_number {
                            " \\cdot "
                        } else {
                            " "
                        });
                    }
                    s.push_str(&factor(f));
                    last_number = number;
                }
                s
            };
            let sign = if neg { "-" } else { "" };
            let n = join(c.numer(), &num);
            if den.is_empty() && c.denom() == 1 {
                format!("{sign}{n}")
            } else {
                format!("{sign}\\frac{{{n}}}{{{}}}", join(c.denom(), &den))
            }
        }
        Node::Call(f, args) => {
            let a: Vec<String> = args.iter().map(latex).collect();
            match f {
                Func::Select => format!(
                    "\\begin{{cases}} {} & {} \\\\ {} & \\text{{otherwise}} \\end{{cases}}",
                    a[1], a[0], a[2]
                ),
                Func::Sqrt => format!("\\sqrt{{{}}}", a[0]),
                Func::Abs => format!("\\left|{}\\right|", a[0]),
                Func::Sin | Func::Cos | Func::Tan => {
                    format!("\\{}\\left({}\\right)", f.name(), a[0])
                }
                Func::Asin | Func::Acos => {
                    format!("\\{}\\left({}\\right)", &f.name().replace('a', "arc"), a[0])
                }
                Func::CosSqrt => format!("\\cos\\sqrt{{{}}}", a[0]),
                Func::SincSqrt => format!("\\frac{{\\sin\\sqrt{{{0}}}}}{{\\sqrt{{{0}}}}}", a[0]),
                Func::Atan1pSqrt => format!(
                    "\\frac{{\\arctan\\frac{{\\sqrt{{{0}}}}}{{1 + {1}}}}}{{\\sqrt{{{0}}}}}",
                    a[0], a[1]
                ),
                Func::Lt => format!("{} < {}", a[0], a[1]),
                Func::Le => format!("{} \\le {}", a[0], a[1]),
                Func::Gt => format!("{} > {}", a[0], a[1]),
                Func::Ge => format!("{} \\ge {}", a[0], a[1]),
                Func::Eq => format!("{} = {}", a[0], a[1]),
                Func::Ne => format!("{} \\ne {}", a[0], a[1]),
                _ => format!(
                    "\\operatorname{{{}}}\\left({}\\right)",
                    f.name(),
                    a.join(", ")
                ),
            }
        }
    }
}

/// Rust (f64 method-call syntax), every compound operand parenthesised.
pub fn rust(e: &Expr) -> String {
    let s = rust_node(e);
    // Each level builds its text from its operands' texts: the copying is the work.
    crate::budget::charge(1 + s.len() as u64 / 16);
    s
}

fn rust_node(e: &Expr) -> String {
    match e.node() {
        Node::Num(r) if r.is_integer() => format!("{}.0", r.numer()),
        Node::Num(r) => format!("({}.0 / {}.0)", r.numer(), r.denom()),
        Node::Pi => "core::f64::consts::PI".into(),
        Node::Sym(x) => x.name().to_string(),
        Node::Add(ts) => {
            let mut s = String::from("(");
            for (i, t) in print_order(ts).iter().enumerate() {
                if i == 0 {
                    s.push_str(&rust(t));
                } else if t.is_negated() {
                    s.push_str(" - ");
                    s.push_str(&rust(&-t));
                } else {
                    s.push_str(" + ");
                    s.push_str(&rust(t));
                }
            }
            s.push(')');
            s
        }
        Node::Pow(b, k) if *k > 0 => format!("{}.powi({k})", rust(b)),
        Node::Pow(..) | Node::Mul(_) => {
            let (neg, c, num, den) = split_fraction(e);
            let join = |c: i128, fs: &[Expr]| {
                let mut parts = Vec::new();
                if c != 1 || fs.is_empty() {
                    parts.push(format!("{c}.0"));
                }
                parts.extend(fs.iter().map(rust));
                if parts.len() == 1 {
                    parts.pop().unwrap_or_default()
                } else {
                    format!("({})", parts.join(" * "))
                }
            };
            let n = join(c.numer(), &num);
            let body = if den.is_empty() && c.denom() == 1 {
                n
            } else {
                format!("({n} / {})", join(c.denom(), &den))
            };
            if neg {
                format!("(-{body})")
            } else {
                body
            }
        }
        Node::Call(f, args) => {
            let a: Vec<String> = args.iter().map(rust).collect();
            let cmp = |op: &str| format!("(if {} {op} {} {{ 1.0 }} else {{ 0.0 }})", a[0], a[1]);
            match f {
                Func::Atan2 => format!("{}.atan2({})", a[0], a[1]),
                Func::Min => format!("{}.min({})", a[0], a[1]),
                Func::Max => format!("{}.max({})", a[0], a[1]),
                Func::Sign => format!(
                    "(if {0} > 0.0 {{ 1.0 }} else if {0} < 0.0 {{ -1.0 }} else {{ 0.0 }})",
                    a[0]
                ),
                Func::Lt => cmp("<"),
                Func::Le => cmp("<="),
                Func::Gt => cmp(">"),
                Func::Ge => cmp(">="),
                Func::Eq => cmp("=="),
                Func::Ne => cmp("!="),
                Func::Select => format!("(if {} != 0.0 {{ {} }} else {{ {} }})", a[0], a[1], a[2]),
                Func::CosSqrt => format!(
                    "(if {0} >= 0.0 {{ {0}.sqrt().cos() }} else {{ (-{0}).sqrt().cosh() }})",
                    a[0]
                ),
                Func::SincSqrt => format!(
                    "(if {0}.abs() < 1e-4 {{ 1.0 - {0} / 6.0 + {0} * {0} / 120.0 }} else if {0} > 0.0 \
                     {{ {0}.sqrt().sin() / {0}.sqrt() }} else {{ (-{0}).sqrt().sinh() / (-{0}).sqrt() }})",
                    a[0]
                ),
                Func::Atan1pSqrt => format!(
                    "(if {0} > 0.0 {{ {0}.sqrt().atan2(1.0 + {1}) / {0}.sqrt() }} else if {0} < 0.0 \
                     {{ ((-{0}).sqrt() / (1.0 + {1})).atanh() / (-{0}).sqrt() }} else {{ 1.0 / (1.0 + {1}) }})",
                    a[0], a[1]
                ),
                _ => format!("{}.{}()", a[0], f.name()),
            }
        }
    }
}

/// A matrix of plain-text entries in the chapter's layout, columns right-aligned:
///
/// ```text
///  [ cos(theta), -sin(theta)]
///  [ sin(theta),  cos(theta)]
/// ```
pub fn plain_matrix(entries: &[Vec<String>]) -> String {
    let cols = entries.first().map_or(0, Vec::len);
    let widths: Vec<usize> = (0..cols)
        .map(|j| {
            entries
                .iter()
                .map(|r| r[j].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = String::new();
    for row in entries {
        out.push_str(" [ ");
        let cells: Vec<String> = row
            .iter()
            .zip(&widths)
            .map(|(c, w)| {
                // Padded by hand: a format width cannot exceed 65535.
                let pad = w.saturating_sub(c.chars().count());
                format!("{}{c}", " ".repeat(pad))
            })
            .collect();
        out.push_str(&cells.join(", "));
        out.push_str("]\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_forms() {
        let x = Expr::sym("x");
        let y = Expr::sym("y");
        assert_eq!(plain(&(Expr::pi() / Expr::int(2))), "pi/2");
        assert_eq!(plain(&-(x.powi(2))), "-x^2");
        assert_eq!(plain(&(&x + &y).powi(2)), "(x + y)^2");
        assert_eq!(plain(&(&x / (&y * &x.sin()))), "x/(y*sin(x))");
        assert_eq!(plain(&(Expr::int(1) - &x)), "1 - x");
        assert_eq!(plain(&(&x - Expr::int(1))), "x - 1");
        assert_eq!(plain(&(x.powi(2) + y.powi(2)).sqrt()), "sqrt(x^2 + y^2)");
        assert_eq!(plain(&Expr::frac(-3, 4)), "-3/4");
        assert_eq!(plain(&y.atan2(&x)), "atan2(y, x)");
    }

    #[test]
    fn matrix_layout_matches_the_chapter() {
        let m = vec![
            vec!["cos(theta)".to_string(), "-sin(theta)".to_string()],
            vec!["sin(theta)".to_string(), "cos(theta)".to_string()],
        ];
        assert_eq!(
            plain_matrix(&m),
            " [ cos(theta), -sin(theta)]\n [ sin(theta),  cos(theta)]\n"
        );
    }
}
