//! The names a foreign back end may print: each language's reserved words and the library
//! names its printed code calls, and the renaming that keeps a kernel's parameters clear of
//! them (a parameter is positional, so its name is the kernel's own business; a kernel's name
//! is its caller's, so a reserved one is refused rather than changed).

use super::emit::Body;
use super::Kernel;
use crate::expr::{Expr, Symbol};
use std::collections::{BTreeMap, BTreeSet};

/// A target language's names that a kernel may not use.
pub struct Reserved {
    /// The language, for messages.
    pub language: &'static str,
    /// Keywords, library functions and macros, and the printer's own names.
    pub words: &'static [&'static str],
}

/// C99 (with C11's keywords), the `<tgmath.h>`/`<math.h>`/`<complex.h>` names the header
/// includes, common macros, and the printer's own `out`.
pub const C: Reserved = Reserved {
    language: "C",
    words: &[
        "auto",
        "break",
        "case",
        "char",
        "const",
        "continue",
        "default",
        "do",
        "double",
        "else",
        "enum",
        "extern",
        "float",
        "for",
        "goto",
        "if",
        "inline",
        "int",
        "long",
        "register",
        "restrict",
        "return",
        "short",
        "signed",
        "sizeof",
        "static",
        "struct",
        "switch",
        "typedef",
        "union",
        "unsigned",
        "void",
        "volatile",
        "while",
        "_Bool",
        "_Complex",
        "_Imaginary",
        "_Alignas",
        "_Alignof",
        "_Atomic",
        "_Generic",
        "_Noreturn",
        "_Static_assert",
        "_Thread_local",
        "bool",
        "true",
        "false",
        "NULL",
        "EOF",
        "errno",
        "assert",
        "main",
        "out",
        "I",
        "complex",
        "imaginary",
        "_Complex_I",
        "INFINITY",
        "NAN",
        "HUGE_VAL",
        "HUGE_VALF",
        "M_PI",
        "sqrt",
        "cbrt",
        "sin",
        "cos",
        "tan",
        "asin",
        "acos",
        "atan",
        "atan2",
        "sinh",
        "cosh",
        "tanh",
        "asinh",
        "acosh",
        "atanh",
        "exp",
        "exp2",
        "expm1",
        "log",
        "log10",
        "log2",
        "log1p",
        "pow",
        "hypot",
        "fabs",
        "fmin",
        "fmax",
        "fmod",
        "floor",
        "ceil",
        "round",
        "trunc",
        "copysign",
        "fma",
        "erf",
        "erfc",
        "tgamma",
        "lgamma",
        "remainder",
        "nan",
        "isnan",
        "isinf",
        "isfinite",
        "signbit",
        "abs",
        "labs",
        "printf",
        "malloc",
        "free",
        "exit",
    ],
};

/// JavaScript (strict mode, as an ES module is): reserved words, the names strict mode
/// forbids as bindings, and the globals the printed code uses or a reader expects.
pub const JS: Reserved = Reserved {
    language: "JavaScript",
    words: &[
        "break",
        "case",
        "catch",
        "class",
        "const",
        "continue",
        "debugger",
        "default",
        "delete",
        "do",
        "else",
        "enum",
        "export",
        "extends",
        "false",
        "finally",
        "for",
        "function",
        "if",
        "import",
        "in",
        "instanceof",
        "new",
        "null",
        "return",
        "super",
        "switch",
        "this",
        "throw",
        "true",
        "try",
        "typeof",
        "var",
        "void",
        "while",
        "with",
        "yield",
        "let",
        "static",
        "implements",
        "interface",
        "package",
        "private",
        "protected",
        "public",
        "await",
        "async",
        "arguments",
        "eval",
        "undefined",
        "NaN",
        "Infinity",
        "Math",
        "Number",
        "Array",
        "Object",
        "globalThis",
        "console",
    ],
};

impl Reserved {
    fn has(&self, name: &str) -> bool {
        self.words.contains(&name)
    }

    /// The kernel with every parameter whose name is reserved renamed (a `_` appended until
    /// the name is free of the reserved words and of every other name in the kernel), its
    /// body's symbols with it; an error if the kernel's own name is reserved.
    pub fn clear(&self, k: &Kernel) -> Result<Kernel, String> {
        if self.has(&k.name) {
            return Err(format!(
                "the kernel's name '{}' is reserved in {}: rename the kernel",
                k.name, self.language
            ));
        }
        let mut taken: BTreeSet<String> = BTreeSet::new();
        for (p, kind) in &k.params {
            taken.insert(p.clone());
            taken.extend(kind.symbols(p).iter().map(|s| s.to_string()));
        }
        let mut map: BTreeMap<Symbol, Expr> = BTreeMap::new();
        let mut params = Vec::with_capacity(k.params.len());
        for (p, kind) in &k.params {
            if !self.has(p) {
                params.push((p.clone(), *kind));
                continue;
            }
            let mut q = format!("{p}_");
            let clashes = |q: &str, taken: &BTreeSet<String>| {
                self.has(q)
                    || taken.contains(q)
                    || kind
                        .symbols(q)
                        .iter()
                        .any(|s| taken.contains(&s.to_string()))
            };
            while clashes(&q, &taken) {
                q.push('_');
            }
            for (old, new) in kind.symbols(p).iter().zip(kind.symbols(&q)) {
                if let (crate::Node::Sym(o), crate::Node::Sym(_)) = (old.node(), new.node()) {
                    map.insert(o.clone(), new);
                }
            }
            taken.insert(q.clone());
            taken.extend(kind.symbols(&q).iter().map(|s| s.to_string()));
            params.push((q, *kind));
        }
        let mut out = k.clone();
        out.params = params;
        if !map.is_empty() {
            out.body = renamed(&k.body, &map);
        }
        Ok(out)
    }
}

fn renamed(b: &Body, map: &BTreeMap<Symbol, Expr>) -> Body {
    match b {
        Body::Leaf(v) => Body::Leaf(v.iter().map(|e| e.subs(map)).collect()),
        Body::Let { name, value, body } => Body::Let {
            name: name.clone(),
            value: value.subs(map),
            body: Box::new(renamed(body, map)),
        },
        Body::Branch {
            cond,
            then,
            otherwise,
        } => Body::Branch {
            cond: cond.subs(map),
            then: Box::new(renamed(then, map)),
            otherwise: Box::new(renamed(otherwise, map)),
        },
    }
}
