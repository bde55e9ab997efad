//! The other back ends: C99 and JavaScript, printed from the same lowered, simplified form
//! as the Rust kernels ([`emit::lower_to`] with another [`Syntax`]) — the same array
//! layouts, the same operations, the same op count in the doc comment.
//!
//! ```
//! use pose_sym::codegen::{foreign::{c_source, js_source, CScalar}, generate_str};
//! let k = generate_str("pub fn so2_compose(a: SO2, b: SO2) -> SO2 { a * b }").unwrap();
//! let c = c_source(&k, CScalar::Double).unwrap();
//! assert!(c.contains("static inline void so2_compose(const double a[2], const double b[2], double out[2])"), "{c}");
//! let js = js_source(&k).unwrap();
//! assert!(js.contains("export function so2_compose(a, b) {"), "{js}");
//! ```

use super::emit::{self, comparison, Syntax};
use super::Kernel;
use crate::expr::Func;

/// The scalar type of the C back end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CScalar {
    /// `double`; functions keep the kernel's name.
    Double,
    /// `float`; functions are named with a `_f` suffix.
    Float,
}

impl CScalar {
    fn ty(self) -> &'static str {
        match self {
            CScalar::Double => "double",
            CScalar::Float => "float",
        }
    }
}

/// C99 over `<tgmath.h>` (so one spelling serves `double` and `float`); outputs are stored
/// through `out`, or returned for a scalar.
struct CSyntax {
    scalar: CScalar,
    returns_scalar: bool,
}

impl Syntax for CSyntax {
    fn lit(&self, text: &str) -> String {
        match self.scalar {
            CScalar::Double => text.to_string(),
            CScalar::Float => format!("{text}f"),
        }
    }

    fn call(&self, f: Func, a: &[String]) -> String {
        let ty = self.scalar.ty();
        match f {
            Func::Lt | Func::Le | Func::Gt | Func::Ge | Func::Eq | Func::Ne => {
                format!("({} {} {})", a[0], comparison(f), a[1])
            }
            Func::Select => format!("({} ? {} : {})", a[0], a[1], a[2]),
            Func::Abs => format!("fabs({})", a[0]),
            Func::Min => format!("fmin({}, {})", a[0], a[1]),
            Func::Max => format!("fmax({}, {})", a[0], a[1]),
            Func::Sign => format!("(({ty})(({x} > 0) - ({x} < 0)))", x = a[0]),
            Func::Atan2 => format!("atan2({}, {})", a[0], a[1]),
            Func::CosSqrt => format!("({x} >= 0 ? cos(sqrt({x})) : cosh(sqrt(-({x}))))", x = a[0]),
            Func::SincSqrt => format!(
                "(fabs({x}) < {small} ? 1 - {x} / 6 + {x} * {x} / 120 : \
                 ({x} > 0 ? sin(sqrt({x})) / sqrt({x}) : sinh(sqrt(-({x}))) / sqrt(-({x}))))",
                x = a[0],
                small = self.lit("1e-4")
            ),
            Func::Atan1pSqrt => format!(
                "({x} > 0 ? atan2(sqrt({x}), 1 + {y}) / sqrt({x}) : \
                 ({x} < 0 ? atanh(sqrt(-({x})) / (1 + {y})) / sqrt(-({x})) : 1 / (1 + {y})))",
                x = a[0],
                y = a[1]
            ),
            _ => format!("{}({})", f.name(), a[0]),
        }
    }

    fn bind(&self, name: &str, value: &str) -> String {
        format!("const {} {name} = {value};", self.scalar.ty())
    }

    fn branch(&self, cond: &str, then: &str, otherwise: &str) -> String {
        format!("if ({cond}) {{ {then} }} else {{ {otherwise} }}")
    }

    fn outputs(&self, values: &[String]) -> String {
        if self.returns_scalar {
            return format!("return {};", values[0]);
        }
        values
            .iter()
            .enumerate()
            .map(|(i, v)| format!("out[{i}] = {v};"))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// JavaScript (an ES module): outputs are returned as an array, or a number for a scalar.
struct JsSyntax {
    returns_scalar: bool,
}

impl Syntax for JsSyntax {
    fn lit(&self, text: &str) -> String {
        text.to_string()
    }

    fn call(&self, f: Func, a: &[String]) -> String {
        match f {
            Func::Lt | Func::Le | Func::Gt | Func::Ge => {
                format!("({} {} {})", a[0], comparison(f), a[1])
            }
            Func::Eq => format!("({} === {})", a[0], a[1]),
            Func::Ne => format!("({} !== {})", a[0], a[1]),
            Func::Select => format!("({} ? {} : {})", a[0], a[1], a[2]),
            Func::Atan2 | Func::Min | Func::Max => {
                format!("Math.{}({}, {})", f.name(), a[0], a[1])
            }
            Func::CosSqrt => format!(
                "({x} >= 0 ? Math.cos(Math.sqrt({x})) : Math.cosh(Math.sqrt(-({x}))))",
                x = a[0]
            ),
            Func::SincSqrt => format!(
                "(Math.abs({x}) < 1e-4 ? 1 - {x} / 6 + {x} * {x} / 120 : \
                 ({x} > 0 ? Math.sin(Math.sqrt({x})) / Math.sqrt({x}) \
                 : Math.sinh(Math.sqrt(-({x}))) / Math.sqrt(-({x}))))",
                x = a[0]
            ),
            Func::Atan1pSqrt => format!(
                "({x} > 0 ? Math.atan2(Math.sqrt({x}), 1 + {y}) / Math.sqrt({x}) : \
                 ({x} < 0 ? Math.atanh(Math.sqrt(-({x})) / (1 + {y})) / Math.sqrt(-({x})) \
                 : 1 / (1 + {y})))",
                x = a[0],
                y = a[1]
            ),
            _ => format!("Math.{}({})", f.name(), a[0]),
        }
    }

    fn bind(&self, name: &str, value: &str) -> String {
        format!("const {name} = {value};")
    }

    fn branch(&self, cond: &str, then: &str, otherwise: &str) -> String {
        format!("if ({cond}) {{ {then} }} else {{ {otherwise} }}")
    }

    fn outputs(&self, values: &[String]) -> String {
        if self.returns_scalar {
            format!("return {};", values[0])
        } else {
            format!("return [{}];", values.join(", "))
        }
    }
}

/// The doc line every back end carries: the op count and which form was emitted.
fn summary(k: &Kernel) -> String {
    format!(
        "{}: generated by pose-codegen: {}",
        k.name,
        super::ops_line(k.ops, k.simplified)
    )
}

/// Each parameter with its kind and layout, for the doc comment.
fn layout(k: &Kernel) -> String {
    let mut v: Vec<String> = k
        .params
        .iter()
        .map(|(p, kind)| describe(p, *kind))
        .collect();
    if k.parts.len() > 1 {
        let parts: Vec<String> = k.parts.iter().map(|p| p.name()).collect();
        v.push(format!(
            "returns out[{}]: {} one after another (matrices row-major)",
            k.ret.size(),
            parts.join(", ")
        ));
    } else {
        v.push(format!("returns {}", describe("out", k.ret)));
    }
    v.join("; ")
}

fn describe(p: &str, kind: super::model::Kind) -> String {
    if kind.is_scalar() {
        format!("{p}: Scalar")
    } else {
        format!("{p}: {} [{}]", kind.name(), kind.fields().join(", "))
    }
}

/// The parameters' own names, which the printed function declares besides their elements.
fn param_names(k: &Kernel) -> std::collections::BTreeSet<String> {
    k.params.iter().map(|(p, _)| p.clone()).collect()
}

/// The statements that load each used element of each array parameter (`a_c = a[0]`).
fn loads(k: &Kernel, decl: &dyn Fn(&str, &str) -> String) -> Vec<String> {
    let mut used = std::collections::BTreeSet::new();
    k.body.symbols(&mut used);
    let mut out = Vec::new();
    for (p, kind) in &k.params {
        if kind.is_scalar() {
            continue;
        }
        for (i, s) in kind.symbols(p).iter().enumerate() {
            let name = s.to_string();
            if used.contains(&name) {
                out.push(decl(&name, &format!("{p}[{i}]")));
            }
        }
    }
    out
}

/// One kernel as a C99 `static inline` function: array parameters as `const T p[n]`, an
/// array result written to `T out[n]`, a scalar result returned. A parameter named as a C
/// keyword or library name is renamed ([`super::names::C`]); a kernel so named is an error.
pub fn c_source(k: &Kernel, scalar: CScalar) -> Result<String, String> {
    let k = &super::names::C.clear(k)?;
    let ty = scalar.ty();
    let returns_scalar = k.ret.is_scalar();
    let syntax = CSyntax {
        scalar,
        returns_scalar,
    };
    let (body, _) = emit::lower_to_avoiding(&k.body, &syntax, &param_names(k));
    let name = match scalar {
        CScalar::Double => k.name.clone(),
        CScalar::Float => format!("{}_f", k.name),
    };
    let mut params: Vec<String> = k
        .params
        .iter()
        .map(|(p, kind)| {
            if kind.is_scalar() {
                format!("{ty} {p}")
            } else {
                format!("const {ty} {p}[{}]", kind.size())
            }
        })
        .collect();
    let ret = if returns_scalar {
        ty.to_string()
    } else {
        params.push(format!("{ty} out[{}]", k.ret.size()));
        "void".to_string()
    };
    let mut s = format!("/* {}\n * {} */\n", summary(k), layout(k));
    s.push_str(&format!(
        "static inline {ret} {name}({}) {{\n",
        params.join(", ")
    ));
    for l in loads(k, &|n, v| format!("const {ty} {n} = {v};")) {
        s.push_str(&format!("    {l}\n"));
    }
    s.push_str(&layout_lines(&body, "    "));
    s.push_str("}\n");
    Ok(s)
}

/// Breaks printed statements into lines, one statement a line, blocks indented by `unit`
/// (the C and JavaScript bodies have braces only around branches).
fn layout_lines(body: &str, unit: &str) -> String {
    let mut out = String::new();
    let mut depth = 1;
    let mut line = String::new();
    let flush = |line: &mut String, depth: usize, out: &mut String| {
        let t = line.trim();
        if !t.is_empty() {
            out.push_str(&unit.repeat(depth));
            out.push_str(t);
            out.push('\n');
        }
        line.clear();
    };
    for ch in body.chars() {
        match ch {
            ';' => {
                line.push(';');
                flush(&mut line, depth, &mut out);
            }
            '{' => {
                line.push('{');
                flush(&mut line, depth, &mut out);
                depth += 1;
            }
            '}' => {
                flush(&mut line, depth, &mut out);
                depth = depth.saturating_sub(1);
                line.push('}');
            }
            // A branch is the last statement of its block, so only ` else {` follows a `}`.
            _ => line.push(ch),
        }
    }
    flush(&mut line, depth, &mut out);
    out
}

/// One kernel as an exported JavaScript function on arrays of numbers. A parameter named as
/// a reserved word or a global the code needs is renamed ([`super::names::JS`]); a kernel so
/// named is an error.
pub fn js_source(k: &Kernel) -> Result<String, String> {
    let k = &super::names::JS.clear(k)?;
    let syntax = JsSyntax {
        returns_scalar: k.ret.is_scalar(),
    };
    let (body, _) = emit::lower_to_avoiding(&k.body, &syntax, &param_names(k));
    let params: Vec<&str> = k.params.iter().map(|(p, _)| p.as_str()).collect();
    let mut s = format!("/** {}\n * {} */\n", summary(k), layout(k));
    s.push_str(&format!(
        "export function {}({}) {{\n",
        k.name,
        params.join(", ")
    ));
    for l in loads(k, &|n, v| format!("const {n} = {v};")) {
        s.push_str(&format!("  {l}\n"));
    }
    s.push_str(&layout_lines(&body, "  "));
    s.push_str("}\n");
    Ok(s)
}

/// Expressions as one JavaScript function of `params` (what a page that needs a formula the
/// catalog has no kernel for embeds, e.g. `tripleangle`'s singular sets): a number for one
/// expression, an array for several.
///
/// ```
/// use pose_sym::{codegen::foreign::js_expression_function, Expr};
/// let f = js_expression_function("s", &["t"], &[Expr::sym("t").cos()]);
/// assert!(f.contains("function s(t) {") && f.contains("Math.cos(t)"), "{f}");
/// assert!(f.contains("return "), "{f}");
/// ```
pub fn js_expression_function(name: &str, params: &[&str], exprs: &[crate::Expr]) -> String {
    let syntax = JsSyntax {
        returns_scalar: exprs.len() == 1,
    };
    let (body, _) = emit::lower_to(&super::emit::Body::Leaf(exprs.to_vec()), &syntax);
    let mut s = format!("function {name}({}) {{\n", params.join(", "));
    s.push_str(&layout_lines(&body, "  "));
    s.push_str("}\n");
    s
}

/// A C99 header of kernels, each in `double` and in `float` (`_f`).
pub fn c_header(kernels: &[Kernel]) -> Result<String, String> {
    let mut s = String::from(
        "/* Generated by pose-codegen from pose's kernel specs: C99, one header.\n * Arrays are row-major in the layouts the Rust kernels use. */\n#ifndef POSE_KERNELS_H\n#define POSE_KERNELS_H\n#include <tgmath.h>\n\n",
    );
    for scalar in [CScalar::Double, CScalar::Float] {
        for k in kernels {
            s.push_str(&c_source(k, scalar)?);
            s.push('\n');
        }
    }
    s.push_str("#endif\n");
    Ok(s)
}

/// An ES module of kernels.
pub fn js_module(kernels: &[Kernel]) -> Result<String, String> {
    let mut s = String::from(
        "// Generated by pose-codegen from pose's kernel specs: an ES module.\n// Arrays are row-major in the layouts the Rust kernels use.\n\n",
    );
    for k in kernels {
        s.push_str(&js_source(k)?);
        s.push('\n');
    }
    Ok(s)
}
