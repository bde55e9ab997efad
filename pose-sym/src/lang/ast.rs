//! The syntax tree of a script.

/// Where a construct starts: 1-based line and column.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Span {
    /// Line.
    pub line: usize,
    /// Column.
    pub col: usize,
}

/// An expression with its position.
#[derive(Clone, Debug, PartialEq)]
pub struct Ex {
    /// What it is.
    pub kind: ExKind,
    /// Where it starts.
    pub span: Span,
}

impl Ex {
    /// Moves the kind out, leaving a leaf (`Ex` has a `Drop` of its own, so its fields cannot
    /// be moved out by a pattern).
    pub fn take_kind(&mut self) -> ExKind {
        std::mem::replace(&mut self.kind, ExKind::Colon)
    }
}

impl Drop for Ex {
    /// Drops the tree without recursion: a chain of 100,000 operators is as deep as it is
    /// long, deeper than a thread's stack would take recursively.
    fn drop(&mut self) {
        fn children(k: ExKind, out: &mut Vec<Ex>) {
            match k {
                ExKind::Unary(_, a) | ExKind::Transpose(a) | ExKind::Field(a, _) => out.push(*a),
                ExKind::Lambda(_, a) => out.push(*a),
                ExKind::Binary(_, a, b) => {
                    out.push(*a);
                    out.push(*b);
                }
                ExKind::Call(f, args) => {
                    out.push(*f);
                    out.extend(args);
                }
                ExKind::Matrix(rows) => out.extend(rows.into_iter().flatten()),
                ExKind::Range(a, s, b) => {
                    out.push(*a);
                    out.extend(s.map(|s| *s));
                    out.push(*b);
                }
                ExKind::Num(_)
                | ExKind::Str(_)
                | ExKind::Ident(_)
                | ExKind::Colon
                | ExKind::End => {}
            }
        }
        if matches!(
            self.kind,
            ExKind::Num(_) | ExKind::Str(_) | ExKind::Ident(_) | ExKind::Colon | ExKind::End
        ) {
            return;
        }
        let mut stack = Vec::new();
        children(self.take_kind(), &mut stack);
        while let Some(mut e) = stack.pop() {
            children(e.take_kind(), &mut stack);
        }
    }
}

/// The kinds of expression.
#[derive(Clone, Debug, PartialEq)]
pub enum ExKind {
    /// A number literal as written.
    Num(String),
    /// A string literal.
    Str(String),
    /// A name.
    Ident(String),
    /// A bare `:` inside an index (all of that dimension).
    Colon,
    /// `end` inside an index (the last element).
    End,
    /// A prefix operator.
    Unary(UnOp, Box<Ex>),
    /// A binary operator.
    Binary(BinOp, Box<Ex>, Box<Ex>),
    /// Transpose `'` (or `.'`).
    Transpose(Box<Ex>),
    /// `f(args)`: a call or an index, decided when evaluated.
    Call(Box<Ex>, Vec<Ex>),
    /// `obj.name`.
    Field(Box<Ex>, String),
    /// A matrix literal: rows of elements (each may itself be a matrix, concatenated).
    Matrix(Vec<Vec<Ex>>),
    /// `start:stop` or `start:step:stop`.
    Range(Box<Ex>, Option<Box<Ex>>, Box<Ex>),
    /// `@(params) body`.
    Lambda(Vec<String>, Box<Ex>),
}

/// The target of an assignment.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// `name = …`
    Name(String, Span),
    /// `name(i, j) = …`
    Index(String, Vec<Ex>, Span),
    /// `~` in a multiple assignment: the value is discarded.
    Discard,
}

/// A statement.
#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    /// What it is.
    pub kind: StmtKind,
    /// Where it starts.
    pub span: Span,
    /// Whether its value is displayed (no trailing `;`).
    pub print: bool,
}

/// The kinds of statement.
#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    /// An expression; its value becomes `ans` unless it is a bare name.
    Expr(Ex),
    /// `a = e`, `a(i) = e` or `[a, b] = e`.
    Assign(Vec<Target>, Ex),
    /// Command syntax: `syms a b`, `format long`, `hold on`.
    Command(String, Vec<String>),
    /// `for v = e … end`.
    For(String, Ex, Vec<Stmt>),
    /// `while c … end`.
    While(Ex, Vec<Stmt>),
    /// `if c … elseif c … else … end`: the (condition, body) arms and the else body.
    If(Vec<(Ex, Vec<Stmt>)>, Vec<Stmt>),
    /// `break`.
    Break,
    /// `continue`.
    Continue,
    /// `return` (from a function, or the rest of a script).
    Return,
    /// A local `function` block: defined when the script is loaded, callable from anywhere
    /// in it.
    Function(std::rc::Rc<FunctionDef>),
}

/// `function [out1, out2] = name(in1, in2) … end`.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionDef {
    /// Its name.
    pub name: String,
    /// The input names, in order.
    pub params: Vec<String>,
    /// The output names, in order.
    pub outputs: Vec<String>,
    /// The statements.
    pub body: Vec<Stmt>,
}

/// A prefix operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    /// `-x`.
    Neg,
    /// `+x`.
    Plus,
    /// `~x` (logical not).
    Not,
}

/// A binary operator.
///
/// ```
/// use pose_sym::lang::ast::BinOp;
/// assert_eq!(BinOp::from_symbol(".*"), Some(BinOp::ElMul));
/// assert_eq!(BinOp::ElMul.symbol(), ".*");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `+`.
    Add,
    /// `-`.
    Sub,
    /// `*`: the matrix product.
    Mul,
    /// `/`: `a * inv(b)`.
    Div,
    /// `\`: `inv(a) * b`.
    LeftDiv,
    /// `^`: the matrix power.
    Pow,
    /// `.*`.
    ElMul,
    /// `./`.
    ElDiv,
    /// `.^`.
    ElPow,
    /// `==`.
    Eq,
    /// `~=` (or `!=`).
    Ne,
    /// `<`.
    Lt,
    /// `<=`.
    Le,
    /// `>`.
    Gt,
    /// `>=`.
    Ge,
    /// `&`, elementwise.
    And,
    /// `|`, elementwise.
    Or,
    /// `&&`, short-circuit.
    AndAnd,
    /// `||`, short-circuit.
    OrOr,
}

impl UnOp {
    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        match self {
            UnOp::Neg => "-",
            UnOp::Plus => "+",
            UnOp::Not => "~",
        }
    }
}

impl BinOp {
    const ALL: [(BinOp, &'static str); 19] = [
        (BinOp::Add, "+"),
        (BinOp::Sub, "-"),
        (BinOp::Mul, "*"),
        (BinOp::Div, "/"),
        (BinOp::LeftDiv, "\\"),
        (BinOp::Pow, "^"),
        (BinOp::ElMul, ".*"),
        (BinOp::ElDiv, "./"),
        (BinOp::ElPow, ".^"),
        (BinOp::Eq, "=="),
        (BinOp::Ne, "~="),
        (BinOp::Lt, "<"),
        (BinOp::Le, "<="),
        (BinOp::Gt, ">"),
        (BinOp::Ge, ">="),
        (BinOp::And, "&"),
        (BinOp::Or, "|"),
        (BinOp::AndAnd, "&&"),
        (BinOp::OrOr, "||"),
    ];

    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        BinOp::ALL
            .iter()
            .find(|(o, _)| *o == self)
            .map(|(_, s)| *s)
            .expect("every operator is listed")
    }

    /// The operator written `s` (`!=` is `~=`).
    pub fn from_symbol(s: &str) -> Option<BinOp> {
        if s == "!=" {
            return Some(BinOp::Ne);
        }
        BinOp::ALL.iter().find(|(_, t)| *t == s).map(|(o, _)| *o)
    }
}

impl std::fmt::Display for BinOp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.symbol())
    }
}

impl std::fmt::Display for UnOp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.symbol())
    }
}
