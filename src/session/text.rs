//! An expression written back as source text (how a function handle displays).

use pose_sym::lang::ast::{Ex, ExKind};

/// The source text of an expression, fully bracketed where precedence could matter.
///
/// ```
/// use pose::session::text::expr_text;
/// let prog = pose::sym::lang::parse("f = @(theta) tw.T(theta) * X").unwrap();
/// let pose::sym::lang::ast::StmtKind::Assign(_, e) = &prog[0].kind else { panic!() };
/// assert_eq!(expr_text(e), "@(theta) tw.T(theta) * X");
/// ```
pub fn expr_text(e: &Ex) -> String {
    match &e.kind {
        ExKind::Num(n) => n.clone(),
        ExKind::Str(s) => format!("'{s}'"),
        ExKind::Ident(n) => n.clone(),
        ExKind::Colon => ":".into(),
        ExKind::End => "end".into(),
        ExKind::Unary(op, x) => format!("{op}{}", operand(x)),
        ExKind::Binary(op, a, b) => format!("{} {op} {}", operand(a), operand(b)),
        ExKind::Transpose(x) => format!("{}'", operand(x)),
        ExKind::Call(f, args) => format!(
            "{}({})",
            expr_text(f),
            args.iter().map(expr_text).collect::<Vec<_>>().join(", ")
        ),
        ExKind::Field(o, n) => format!("{}.{n}", expr_text(o)),
        ExKind::Matrix(rows) => format!(
            "[{}]",
            rows.iter()
                .map(|r| r.iter().map(expr_text).collect::<Vec<_>>().join(" "))
                .collect::<Vec<_>>()
                .join("; ")
        ),
        ExKind::Range(a, s, b) => match s {
            Some(s) => format!("{}:{}:{}", operand(a), operand(s), operand(b)),
            None => format!("{}:{}", operand(a), operand(b)),
        },
        ExKind::Lambda(p, b) => format!("@({}) {}", p.join(", "), expr_text(b)),
    }
}

fn operand(e: &Ex) -> String {
    match e.kind {
        ExKind::Binary(..) | ExKind::Range(..) | ExKind::Lambda(..) => {
            format!("({})", expr_text(e))
        }
        _ => expr_text(e),
    }
}
