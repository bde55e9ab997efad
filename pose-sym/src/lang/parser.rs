//! A recursive-descent parser with MATLAB's precedence and its whitespace rules in brackets.

use super::ast::*;
use super::lexer::{lex, Tok, Token};
use super::ParseError;

/// Words that take command syntax (`syms a b`, `hold on`).
const COMMANDS: [&str; 13] = [
    "syms", "format", "clear", "clc", "close", "hold", "figure", "grid", "axis", "more", "clf",
    "about", "help",
];

/// How deeply parentheses, brackets, calls, prefix operators and blocks may nest.
pub const MAX_NESTING: usize = 200;

/// How many operands one chain of binary operators (`1 + 1 + … + 1`) may have.
pub const MAX_CHAIN: usize = 100_000;

struct Parser {
    depth: usize,
    toks: Vec<Token>,
    pos: usize,
    /// For each open bracket, whether whitespace separates elements in it.
    ctx: Vec<bool>,
    index_depth: usize,
}

/// The operator of a token the grammar takes as one.
fn binop(o: &str) -> BinOp {
    BinOp::from_symbol(o).expect("the grammar's operators are BinOps")
}

fn unop(o: &str) -> UnOp {
    match o {
        "-" => UnOp::Neg,
        "+" => UnOp::Plus,
        _ => UnOp::Not,
    }
}

/// Parses a whole script.
///
/// ```
/// use pose_sym::lang::{parse, ast::StmtKind};
/// let prog = parse("syms theta\nR = rot2(theta);\nsimplify(R*R)").unwrap();
/// assert_eq!(prog.len(), 3);
/// assert!(matches!(prog[0].kind, StmtKind::Command(..)));
/// assert!(!prog[1].print);
/// let err = parse("R = rot2(theta").unwrap_err();
/// assert_eq!((err.line, err.col), (1, 15));
/// ```
pub fn parse(src: &str) -> Result<Vec<Stmt>, ParseError> {
    let toks = lex(src)?;
    let mut p = Parser {
        depth: 0,
        toks,
        pos: 0,
        ctx: Vec::new(),
        index_depth: 0,
    };
    let body = p.block(&[])?;
    // MATLAB refuses two local functions of one name in a file.
    let mut defined = std::collections::BTreeSet::new();
    for st in &body {
        if let StmtKind::Function(f) = &st.kind {
            if !defined.insert(f.name.as_str()) {
                return Err(ParseError::new(
                    st.span.line,
                    st.span.col,
                    &format!("the function '{}' is defined twice in this script", f.name),
                ));
            }
        }
    }
    if !matches!(p.peek().tok, Tok::Eof) {
        let t = p.peek();
        return Err(ParseError::new(
            t.line,
            t.col,
            &format!("unexpected {}", describe(&t.tok)),
        ));
    }
    Ok(body)
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Num(n) => format!("number {n}"),
        Tok::Str(s) => format!("string '{s}'"),
        Tok::Ident(s) => format!("name '{s}'"),
        Tok::Kw(k) => format!("keyword '{k}'"),
        Tok::Op(o) => format!("'{o}'"),
        Tok::Newline => "end of line".into(),
        Tok::Eof => "end of input".into(),
    }
}

impl Parser {
    fn peek(&self) -> &Token {
        &self.toks[self.pos.min(self.toks.len() - 1)]
    }

    fn peek_at(&self, k: usize) -> &Token {
        &self.toks[(self.pos + k).min(self.toks.len() - 1)]
    }

    fn next(&mut self) -> Token {
        let t = self.peek().clone();
        if self.pos < self.toks.len() - 1 {
            self.pos += 1;
        }
        t
    }

    fn span(&self) -> Span {
        let t = self.peek();
        Span {
            line: t.line,
            col: t.col,
        }
    }

    fn is_op(&self, o: &str) -> bool {
        matches!(&self.peek().tok, Tok::Op(x) if *x == o)
    }

    fn is_kw(&self, k: &str) -> bool {
        matches!(&self.peek().tok, Tok::Kw(x) if *x == k)
    }

    fn err_here(&self, msg: &str) -> ParseError {
        let t = self.peek();
        ParseError::new(t.line, t.col, msg)
    }

    fn expect_op(&mut self, o: &str, opened: Option<(&str, Span)>) -> Result<(), ParseError> {
        if self.is_op(o) {
            self.next();
            return Ok(());
        }
        let found = describe(&self.peek().tok);
        Err(self.err_here(&match opened {
            Some((b, s)) => format!(
                "expected '{o}' to close '{b}' opened at {}:{}, found {found}",
                s.line, s.col
            ),
            None => format!("expected '{o}', found {found}"),
        }))
    }

    fn in_matrix(&self) -> bool {
        self.ctx.last().copied().unwrap_or(false)
    }

    fn skip_separators(&mut self) {
        while matches!(self.peek().tok, Tok::Newline | Tok::Op(";") | Tok::Op(",")) {
            self.next();
        }
    }

    /// Statements until one of the keywords `stop` (not consumed) or the end of input.
    fn block(&mut self, stop: &[&str]) -> Result<Vec<Stmt>, ParseError> {
        self.nested(|p| p.block_at(stop))
    }

    fn block_at(&mut self, stop: &[&str]) -> Result<Vec<Stmt>, ParseError> {
        let mut out = Vec::new();
        loop {
            self.skip_separators();
            match &self.peek().tok {
                Tok::Eof => return Ok(out),
                Tok::Kw(k) if stop.contains(k) => return Ok(out),
                _ => out.push(self.statement()?),
            }
        }
    }

    fn terminator(&mut self) -> Result<bool, ParseError> {
        match &self.peek().tok {
            Tok::Op(";") => {
                self.next();
                Ok(false)
            }
            Tok::Op(",") | Tok::Newline => {
                self.next();
                Ok(true)
            }
            Tok::Eof => Ok(true),
            Tok::Kw("end" | "else" | "elseif") => Ok(true),
            t => {
                let d = describe(t);
                Err(self.err_here(&format!("unexpected {d} after a complete statement")))
            }
        }
    }

    fn end_block(&mut self, what: &str, start: Span) -> Result<(), ParseError> {
        if self.is_kw("end") {
            self.next();
            Ok(())
        } else {
            Err(self.err_here(&format!(
                "expected 'end' to close '{what}' opened at {}:{}",
                start.line, start.col
            )))
        }
    }

    fn statement(&mut self) -> Result<Stmt, ParseError> {
        let span = self.span();
        let kind = match self.peek().tok.clone() {
            Tok::Kw("for") => {
                self.next();
                let paren = self.is_op("(");
                if paren {
                    self.next();
                }
                let var = match self.next().tok {
                    Tok::Ident(v) => v,
                    _ => {
                        return Err(ParseError::new(
                            span.line,
                            span.col + 4,
                            "expected a loop variable after 'for'",
                        ))
                    }
                };
                self.expect_op("=", None)?;
                let range = self.expr()?;
                if paren {
                    self.expect_op(")", Some(("(", span)))?;
                }
                let body = self.block(&["end"])?;
                self.end_block("for", span)?;
                StmtKind::For(var, range, body)
            }
            Tok::Kw("while") => {
                self.next();
                let cond = self.expr()?;
                let body = self.block(&["end"])?;
                self.end_block("while", span)?;
                StmtKind::While(cond, body)
            }
            Tok::Kw("if") => {
                self.next();
                let mut arms = Vec::new();
                let cond = self.expr()?;
                let body = self.block(&["end", "else", "elseif"])?;
                arms.push((cond, body));
                let mut otherwise = Vec::new();
                loop {
                    if self.is_kw("elseif") {
                        self.next();
                        let c = self.expr()?;
                        let b = self.block(&["end", "else", "elseif"])?;
                        arms.push((c, b));
                    } else if self.is_kw("else") {
                        self.next();
                        otherwise = self.block(&["end"])?;
                    } else {
                        break;
                    }
                }
                self.end_block("if", span)?;
                StmtKind::If(arms, otherwise)
            }
            Tok::Kw("break") => {
                self.next();
                StmtKind::Break
            }
            Tok::Kw("continue") => {
                self.next();
                StmtKind::Continue
            }
            Tok::Kw("return") => {
                self.next();
                StmtKind::Return
            }
            Tok::Kw("function") => {
                self.next();
                StmtKind::Function(std::rc::Rc::new(self.function(span)?))
            }
            Tok::Kw(k) => {
                return Err(self.err_here(&format!("'{k}' without a matching block")));
            }
            Tok::Ident(name) if COMMANDS.contains(&name.as_str()) && self.command_follows() => {
                self.next();
                let mut words = Vec::new();
                while let Tok::Ident(w) | Tok::Num(w) | Tok::Str(w) = self.peek().tok.clone() {
                    words.push(w);
                    self.next();
                }
                StmtKind::Command(name, words)
            }
            Tok::Op("[") if self.multi_assign_follows() => {
                self.next();
                let mut targets = Vec::new();
                loop {
                    let s = self.span();
                    match self.next().tok {
                        Tok::Ident(n) => targets.push(Target::Name(n, s)),
                        Tok::Op("~") => targets.push(Target::Discard),
                        Tok::Op("]") => break,
                        Tok::Op(",") => {}
                        t => {
                            return Err(ParseError::new(
                                s.line,
                                s.col,
                                &format!(
                                    "expected a name in the output list, found {}",
                                    describe(&t)
                                ),
                            ))
                        }
                    }
                }
                self.expect_op("=", None)?;
                StmtKind::Assign(targets, self.expr()?)
            }
            _ => {
                let mut e = self.expr()?;
                if self.is_op("=") {
                    let eq = self.span();
                    self.next();
                    let target = match e.take_kind() {
                        ExKind::Ident(n) => Target::Name(n, e.span),
                        ExKind::Call(mut f, args) => match f.take_kind() {
                            ExKind::Ident(n) => Target::Index(n, args, e.span),
                            _ => {
                                return Err(ParseError::new(
                                    eq.line,
                                    eq.col,
                                    "cannot assign to this expression",
                                ))
                            }
                        },
                        _ => {
                            return Err(ParseError::new(
                                eq.line,
                                eq.col,
                                "cannot assign to this expression",
                            ))
                        }
                    };
                    StmtKind::Assign(vec![target], self.expr()?)
                } else {
                    StmtKind::Expr(e)
                }
            }
        };
        let print = match kind {
            StmtKind::For(..) | StmtKind::While(..) | StmtKind::If(..) | StmtKind::Function(_) => {
                if self.is_op(";") || self.is_op(",") {
                    self.next();
                }
                true
            }
            _ => self.terminator()?,
        };
        Ok(Stmt { kind, span, print })
    }

    /// After `function`: `name`, `name(a, b)`, `y = name(a)` or `[y, z] = name(a)`, then the
    /// body up to its `end` (or, MATLAB's other style, up to the next `function` or the end
    /// of the file).
    fn function(&mut self, start: Span) -> Result<FunctionDef, ParseError> {
        let name_at = |p: &mut Parser, what: &str| -> Result<String, ParseError> {
            match p.next().tok {
                Tok::Ident(n) => Ok(n),
                t => Err(ParseError::new(
                    start.line,
                    start.col,
                    &format!(
                        "expected {what} in the function line, found {}",
                        describe(&t)
                    ),
                )),
            }
        };
        // MATLAB refuses a name used twice among the inputs or among the outputs.
        let once = |names: &[String], n: &str, at: Span, what: &str| {
            if names.iter().any(|m| m == n) {
                Err(ParseError::new(
                    at.line,
                    at.col,
                    &format!("the {what} '{n}' is named twice in the function line"),
                ))
            } else {
                Ok(())
            }
        };
        let mut outputs = Vec::new();
        if self.is_op("[") {
            self.next();
            loop {
                let at = self.span();
                match self.next().tok {
                    Tok::Ident(n) => {
                        once(&outputs, &n, at, "output")?;
                        outputs.push(n)
                    }
                    Tok::Op(",") => {}
                    Tok::Op("]") => break,
                    t => {
                        return Err(self
                            .err_here(&format!("expected an output name, found {}", describe(&t))))
                    }
                }
            }
            self.expect_op("=", None)?;
        }
        let mut name = name_at(self, "the function's name")?;
        if outputs.is_empty() && self.is_op("=") {
            self.next();
            outputs.push(name);
            name = name_at(self, "the function's name")?;
        }
        let mut params = Vec::new();
        if self.is_op("(") {
            let open = self.span();
            self.next();
            loop {
                let at = self.span();
                match self.next().tok {
                    Tok::Ident(n) => {
                        once(&params, &n, at, "input")?;
                        params.push(n)
                    }
                    Tok::Op(",") => {}
                    Tok::Op(")") => break,
                    Tok::Op("~") => params.push("~".into()),
                    t => {
                        return Err(ParseError::new(
                            open.line,
                            open.col,
                            &format!("expected a parameter name, found {}", describe(&t)),
                        ))
                    }
                }
            }
        }
        let body = self.block(&["end", "function"])?;
        if self.is_kw("end") {
            self.next();
        }
        Ok(FunctionDef {
            name,
            params,
            outputs,
            body,
        })
    }

    fn command_follows(&self) -> bool {
        let n = self.peek_at(1);
        match &n.tok {
            Tok::Ident(_) | Tok::Num(_) => n.space_before,
            Tok::Newline | Tok::Eof | Tok::Op(";") | Tok::Op(",") => true,
            _ => false,
        }
    }

    fn multi_assign_follows(&self) -> bool {
        let mut k = 1;
        loop {
            match &self.peek_at(k).tok {
                Tok::Ident(_) | Tok::Op(",") | Tok::Op("~") => k += 1,
                Tok::Op("]") => return matches!(self.peek_at(k + 1).tok, Tok::Op("=")),
                _ => return false,
            }
        }
    }

    /// An expression.
    fn expr(&mut self) -> Result<Ex, ParseError> {
        self.nested(|p| p.binary(0))
    }

    /// Runs `f` one level deeper, or fails at [`MAX_NESTING`].
    fn nested<T>(
        &mut self,
        f: impl FnOnce(&mut Parser) -> Result<T, ParseError>,
    ) -> Result<T, ParseError> {
        if self.depth >= MAX_NESTING {
            return Err(self.err_here(&format!(
                "nesting deeper than {MAX_NESTING} levels (parentheses, brackets, calls, unary operators or blocks): split the expression with variables"
            )));
        }
        self.depth += 1;
        let r = f(self);
        self.depth -= 1;
        r
    }

    /// Counts one more operand of a chain, failing at [`MAX_CHAIN`].
    fn chain(&self, n: &mut usize) -> Result<(), ParseError> {
        *n += 1;
        if *n >= MAX_CHAIN {
            return Err(self.err_here(&format!(
                "more than {MAX_CHAIN} operands in one expression: build it in a loop"
            )));
        }
        Ok(())
    }

    fn binary(&mut self, level: usize) -> Result<Ex, ParseError> {
        const LEVELS: [&[&str]; 6] = [
            &["||"],
            &["&&"],
            &["|"],
            &["&"],
            &["==", "~=", "<", "<=", ">", ">="],
            &[":"],
        ];
        if level == LEVELS.len() {
            return self.additive();
        }
        if level == 5 {
            return self.range();
        }
        let mut lhs = self.binary(level + 1)?;
        let mut n = 0;
        while let Tok::Op(o) = self.peek().tok {
            if !LEVELS[level].contains(&o) {
                break;
            }
            self.chain(&mut n)?;
            let span = self.span();
            self.next();
            let rhs = self.binary(level + 1)?;
            lhs = Ex {
                kind: ExKind::Binary(binop(o), Box::new(lhs), Box::new(rhs)),
                span,
            };
        }
        Ok(lhs)
    }

    fn range(&mut self) -> Result<Ex, ParseError> {
        let span = self.span();
        if self.index_depth > 0 && self.is_op(":") {
            let n = &self.peek_at(1).tok;
            if matches!(n, Tok::Op(")" | ",")) {
                self.next();
                return Ok(Ex {
                    kind: ExKind::Colon,
                    span,
                });
            }
        }
        let a = self.additive()?;
        if !self.is_op(":") {
            return Ok(a);
        }
        self.next();
        let b = self.additive()?;
        if self.is_op(":") {
            self.next();
            let c = self.additive()?;
            return Ok(Ex {
                kind: ExKind::Range(Box::new(a), Some(Box::new(b)), Box::new(c)),
                span,
            });
        }
        Ok(Ex {
            kind: ExKind::Range(Box::new(a), None, Box::new(b)),
            span,
        })
    }

    fn element_boundary(&self) -> bool {
        if !self.in_matrix() {
            return false;
        }
        let t = self.peek();
        t.space_before && !self.peek_at(1).space_before
    }

    fn additive(&mut self) -> Result<Ex, ParseError> {
        let mut lhs = self.multiplicative()?;
        let mut n = 0;
        while let Tok::Op(o @ ("+" | "-")) = self.peek().tok {
            if self.element_boundary() {
                break;
            }
            self.chain(&mut n)?;
            let span = self.span();
            self.next();
            let rhs = self.multiplicative()?;
            lhs = Ex {
                kind: ExKind::Binary(binop(o), Box::new(lhs), Box::new(rhs)),
                span,
            };
        }
        Ok(lhs)
    }

    fn multiplicative(&mut self) -> Result<Ex, ParseError> {
        let mut lhs = self.unary()?;
        let mut n = 0;
        while let Tok::Op(o @ ("*" | "/" | ".*" | "./" | "\\")) = self.peek().tok {
            self.chain(&mut n)?;
            let span = self.span();
            self.next();
            let rhs = self.unary()?;
            lhs = Ex {
                kind: ExKind::Binary(binop(o), Box::new(lhs), Box::new(rhs)),
                span,
            };
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Ex, ParseError> {
        if let Tok::Op(o @ ("-" | "+" | "~")) = self.peek().tok {
            let span = self.span();
            self.next();
            let e = self.nested(|p| p.unary())?;
            return Ok(Ex {
                kind: ExKind::Unary(unop(o), Box::new(e)),
                span,
            });
        }
        self.power()
    }

    fn power(&mut self) -> Result<Ex, ParseError> {
        let mut base = self.postfix()?;
        let mut n = 0;
        while let Tok::Op(o @ ("^" | ".^")) = self.peek().tok {
            self.chain(&mut n)?;
            let span = self.span();
            self.next();
            let exp = if let Tok::Op(u @ ("-" | "+")) = self.peek().tok {
                let s = self.span();
                self.next();
                let e = self.postfix()?;
                Ex {
                    kind: ExKind::Unary(unop(u), Box::new(e)),
                    span: s,
                }
            } else {
                self.postfix()?
            };
            base = Ex {
                kind: ExKind::Binary(binop(o), Box::new(base), Box::new(exp)),
                span,
            };
        }
        Ok(base)
    }

    fn postfix(&mut self) -> Result<Ex, ParseError> {
        let mut e = self.primary()?;
        loop {
            let span = self.span();
            if self.is_op("(") {
                if self.in_matrix() && self.peek().space_before {
                    break;
                }
                self.next();
                self.ctx.push(false);
                self.index_depth += 1;
                let args = self.args(")", span);
                self.index_depth -= 1;
                self.ctx.pop();
                let at = e.span;
                e = Ex {
                    kind: ExKind::Call(Box::new(e), args?),
                    span: at,
                };
            } else if self.is_op(".") && !self.peek().space_before {
                self.next();
                match self.next().tok {
                    Tok::Ident(n) => {
                        let at = e.span;
                        e = Ex {
                            kind: ExKind::Field(Box::new(e), n),
                            span: at,
                        }
                    }
                    t => {
                        return Err(ParseError::new(
                            span.line,
                            span.col + 1,
                            &format!("expected a property name after '.', found {}", describe(&t)),
                        ))
                    }
                }
            } else if self.is_op("'") || self.is_op(".'") {
                self.next();
                e = Ex {
                    kind: ExKind::Transpose(Box::new(e)),
                    span,
                };
            } else {
                break;
            }
        }
        Ok(e)
    }

    fn args(&mut self, close: &str, open: Span) -> Result<Vec<Ex>, ParseError> {
        let mut args = Vec::new();
        while matches!(self.peek().tok, Tok::Newline) {
            self.next();
        }
        if self.is_op(close) {
            self.next();
            return Ok(args);
        }
        loop {
            args.push(self.expr()?);
            if self.is_op(",") {
                self.next();
                continue;
            }
            self.expect_op(close, Some(("(", open)))?;
            return Ok(args);
        }
    }

    fn primary(&mut self) -> Result<Ex, ParseError> {
        let span = self.span();
        let t = self.next();
        let kind = match t.tok {
            Tok::Num(n) => ExKind::Num(n),
            Tok::Str(s) => ExKind::Str(s),
            Tok::Ident(n) => ExKind::Ident(n),
            Tok::Kw("end") if self.index_depth > 0 => ExKind::End,
            Tok::Op("(") => {
                self.ctx.push(false);
                let saved = self.index_depth;
                self.index_depth = 0;
                let e = self.expr();
                self.index_depth = saved;
                self.ctx.pop();
                let mut e = e?;
                self.expect_op(")", Some(("(", span)))?;
                return Ok(Ex {
                    kind: e.take_kind(),
                    span,
                });
            }
            Tok::Op("{") => {
                return Err(ParseError::new(
                    span.line,
                    span.col,
                    "cell arrays ({…}) are not in the pose language: use [ ] for a matrix, or a variable each",
                ))
            }
            Tok::Op("[") => {
                self.ctx.push(true);
                let saved = self.index_depth;
                self.index_depth = 0;
                let rows = self.matrix_rows("]", span);
                self.index_depth = saved;
                self.ctx.pop();
                ExKind::Matrix(rows?)
            }
            Tok::Op("@") => {
                self.expect_op("(", None)?;
                let mut params = Vec::new();
                loop {
                    match self.next().tok {
                        Tok::Ident(p) => params.push(p),
                        Tok::Op(",") => {}
                        Tok::Op(")") => break,
                        t => {
                            return Err(ParseError::new(
                                span.line,
                                span.col,
                                &format!(
                                    "expected a parameter name in @(...), found {}",
                                    describe(&t)
                                ),
                            ))
                        }
                    }
                }
                self.ctx.push(false);
                let body = self.expr();
                self.ctx.pop();
                ExKind::Lambda(params, Box::new(body?))
            }
            other => {
                return Err(ParseError::new(
                    t.line,
                    t.col,
                    &format!("expected a value, found {}", describe(&other)),
                ))
            }
        };
        Ok(Ex { kind, span })
    }

    fn matrix_rows(&mut self, close: &str, open: Span) -> Result<Vec<Vec<Ex>>, ParseError> {
        let mut rows: Vec<Vec<Ex>> = vec![Vec::new()];
        // How many elements the row had at its last comma (0 at a row's start).
        let mut elements_at_comma = 0;
        loop {
            match &self.peek().tok {
                Tok::Op(c) if *c == close => {
                    self.next();
                    break;
                }
                Tok::Op(";") | Tok::Newline => {
                    self.next();
                    if rows.last().is_some_and(|r| !r.is_empty()) {
                        rows.push(Vec::new());
                    }
                    elements_at_comma = 0;
                }
                Tok::Op(",") => {
                    // A comma ends an element: one with none before it ([1,,2], [,1]) is
                    // MATLAB's parse error, not an empty element.
                    let after_element = rows.last().is_some_and(|r| r.len() > elements_at_comma);
                    if !after_element {
                        return Err(self.err_here("expected a value before ','"));
                    }
                    self.next();
                    elements_at_comma = rows.last().map_or(0, Vec::len);
                }
                Tok::Eof => {
                    return Err(self.err_here(&format!(
                        "expected '{close}' to close '{}' opened at {}:{}",
                        if close == "]" { "[" } else { "{" },
                        open.line,
                        open.col
                    )))
                }
                _ => {
                    let e = self.expr()?;
                    if let Some(r) = rows.last_mut() {
                        r.push(e);
                    }
                }
            }
        }
        if rows.last().is_some_and(Vec::is_empty) {
            rows.pop();
        }
        Ok(rows)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(src: &str) -> ExKind {
        match parse(src).unwrap().remove(0).kind {
            StmtKind::Expr(mut e) => e.take_kind(),
            k => panic!("not an expression: {k:?}"),
        }
    }

    #[test]
    fn whitespace_separates_matrix_elements() {
        let ExKind::Matrix(rows) = one("[a -b; c - d, e]") else {
            panic!()
        };
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[0].len(), 2);
        assert_eq!(rows[1].len(), 2);
        let ExKind::Matrix(rows) = one("[f(1) (2)]") else {
            panic!()
        };
        assert_eq!(rows[0].len(), 2);
    }

    #[test]
    fn unary_minus_binds_looser_than_power() {
        let ExKind::Unary(UnOp::Neg, inner) = one("-2^2") else {
            panic!()
        };
        assert!(matches!(inner.kind, ExKind::Binary(BinOp::Pow, ..)));
    }

    #[test]
    fn statements_and_errors() {
        let p = parse("[th, v] = tr2angvec(R)\nfor i = 1:3\n x = i;\nend").unwrap();
        assert!(matches!(&p[0].kind, StmtKind::Assign(t, _) if t.len() == 2));
        assert!(matches!(&p[1].kind, StmtKind::For(v, _, b) if v == "i" && b.len() == 1));
        let e = parse("x = [1 2").unwrap_err();
        assert!(e.message.contains("opened at 1:5"), "{}", e.message);
        let e = parse("for i = 1:3\n x = i;").unwrap_err();
        assert!(e.message.contains("'end'"), "{}", e.message);
        let e = parse("a = = 2").unwrap_err();
        assert_eq!((e.line, e.col), (1, 5));
    }

    #[test]
    fn index_end_and_colon() {
        let ExKind::Call(_, args) = one("R(end, :)") else {
            panic!()
        };
        assert_eq!(args[0].kind, ExKind::End);
        assert_eq!(args[1].kind, ExKind::Colon);
    }
}
