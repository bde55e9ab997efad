//! Tokens of the chapter's MATLAB-like language.

use super::ParseError;

/// What a token is.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    /// A number literal, as written (`0.3`, `1e-3`).
    Num(String),
    /// A quoted string (`'deg'`), without the quotes.
    Str(String),
    /// An identifier.
    Ident(String),
    /// A keyword: `for`, `if`, `elseif`, `else`, `while`, `end`, `break`, `continue`, `function`.
    Kw(&'static str),
    /// Punctuation or an operator (`(`, `==`, `.*`, `'` for transpose …).
    Op(&'static str),
    /// A line break (a statement separator).
    Newline,
    /// The end of the input.
    Eof,
}

/// A token with where it starts and whether whitespace came before it (which separates matrix
/// elements: `[a -b]` has two).
#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    /// The token.
    pub tok: Tok,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// Whether whitespace precedes it on the same line.
    pub space_before: bool,
}

const KEYWORDS: [&str; 10] = [
    "for", "if", "elseif", "else", "while", "end", "break", "continue", "function", "return",
];

const OPS: [&str; 30] = [
    "...", "==", "~=", "!=", "<=", ">=", "&&", "||", ".*", "./", ".^", ".'", "(", ")", "[", "]",
    "{", "}", ",", ";", "=", "<", ">", "+", "-", "*", "/", "\\", "^", ":",
];
const OPS1: [&str; 6] = ["~", "!", "@", ".", "&", "|"];

/// Splits source text into tokens. Comments run from `%` to the end of the line; `...`
/// continues a line.
pub fn lex(src: &str) -> Result<Vec<Token>, ParseError> {
    let chars: Vec<char> = src.chars().collect();
    let mut out: Vec<Token> = Vec::new();
    let (mut i, mut line, mut col) = (0usize, 1usize, 1usize);
    let mut space = false;
    let (mut brackets, mut counted) = (0i32, 0usize);
    while i < chars.len() {
        let c = chars[i];
        if c == ' ' || c == '\t' || c == '\r' {
            space = true;
            i += 1;
            col += 1;
            continue;
        }
        if c == '%' || c == '#' {
            // `%{` alone on a line opens a block comment up to a line that is `%}` alone
            // (they nest, as MATLAB's).
            let alone = |at: usize, mark: char| -> bool {
                let start = chars[..at]
                    .iter()
                    .rposition(|c| *c == '\n')
                    .map_or(0, |k| k + 1);
                let end = chars[at..]
                    .iter()
                    .position(|c| *c == '\n')
                    .map_or(chars.len(), |k| at + k);
                let text: String = chars[start..end].iter().collect();
                text.trim() == format!("%{mark}")
            };
            if c == '%' && chars.get(i + 1) == Some(&'{') && alone(i, '{') {
                let mut depth = 0usize;
                while i < chars.len() {
                    let line_start = i;
                    let end = chars[i..]
                        .iter()
                        .position(|c| *c == '\n')
                        .map_or(chars.len(), |k| i + k);
                    let text: String = chars[line_start..end].iter().collect();
                    match text.trim() {
                        "%{" => depth += 1,
                        "%}" => depth -= 1,
                        _ => {}
                    }
                    i = end;
                    if depth == 0 {
                        break;
                    }
                    if i < chars.len() {
                        // The newline inside the comment.
                        i += 1;
                        line += 1;
                        col = 1;
                    }
                }
                if depth > 0 {
                    return Err(ParseError::new(
                        line,
                        1,
                        "a %{ block comment is not closed by %}",
                    ));
                }
                continue;
            }
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
            continue;
        }
        if c == '\n' {
            out.push(Token {
                tok: Tok::Newline,
                line,
                col,
                space_before: space,
            });
            i += 1;
            line += 1;
            col = 1;
            space = false;
            continue;
        }
        let start_col = col;
        let prev_value = out.last().is_some_and(|t| {
            matches!(
                &t.tok,
                Tok::Num(_)
                    | Tok::Ident(_)
                    | Tok::Str(_)
                    | Tok::Kw("end")
                    | Tok::Op(")" | "]" | "}" | "'" | ".'")
            )
        });
        let push = |out: &mut Vec<Token>, tok: Tok, space: bool| {
            out.push(Token {
                tok,
                line,
                col: start_col,
                space_before: space,
            })
        };
        // A quote right after a value transposes it — after a space too, outside [ ] and { }
        // (`vex(S) '`), unless a command word starts the line (`disp 'hi'`). Anywhere else it
        // opens a string.
        // The bracket depth, kept up to date with the tokens pushed since last time (a
        // running count: lexing stays linear).
        for t in &out[counted..] {
            match t.tok {
                Tok::Op("[" | "{") => brackets += 1,
                Tok::Op("]" | "}") => brackets -= 1,
                _ => {}
            }
        }
        counted = out.len();
        let command_word = !out.is_empty()
            && matches!(out[out.len() - 1].tok, Tok::Ident(_))
            && (out.len() == 1
                || matches!(out[out.len() - 2].tok, Tok::Newline | Tok::Op(";" | ",")));
        if c == '\'' && prev_value && (!space || (brackets <= 0 && !command_word)) {
            push(&mut out, Tok::Op("'"), space);
            i += 1;
            col += 1;
            space = false;
            continue;
        }
        if c == '\'' || c == '"' {
            let q = c;
            let mut s = String::new();
            i += 1;
            col += 1;
            loop {
                match chars.get(i) {
                    None | Some('\n') => {
                        return Err(ParseError::new(line, start_col, "unterminated string"));
                    }
                    Some(&ch) if ch == q => {
                        if chars.get(i + 1) == Some(&q) {
                            s.push(q);
                            i += 2;
                            col += 2;
                        } else {
                            i += 1;
                            col += 1;
                            break;
                        }
                    }
                    Some(&ch) => {
                        s.push(ch);
                        i += 1;
                        col += 1;
                    }
                }
            }
            push(&mut out, Tok::Str(s), space);
            space = false;
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit)) {
            let st = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i < chars.len()
                && chars[i] == '.'
                && !matches!(chars.get(i + 1), Some('*' | '/' | '^' | '\''))
            {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    i = j;
                    while i < chars.len() && chars[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            let text: String = chars[st..i].iter().collect();
            col += i - st;
            push(&mut out, Tok::Num(text), space);
            space = false;
            continue;
        }
        if c.is_alphabetic() || c == '_' {
            let st = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let word: String = chars[st..i].iter().collect();
            col += i - st;
            let after_dot = out.last().is_some_and(|t| t.tok == Tok::Op(".") && !space);
            let tok = match KEYWORDS.iter().find(|k| **k == word) {
                Some(k) if !after_dot => Tok::Kw(k),
                _ => Tok::Ident(word),
            };
            push(&mut out, tok, space);
            space = false;
            continue;
        }
        let rest: String = chars[i..chars.len().min(i + 3)].iter().collect();
        let op = OPS
            .iter()
            .chain(OPS1.iter())
            .find(|o| rest.starts_with(**o))
            .copied();
        let Some(op) = op else {
            return Err(ParseError::new(
                line,
                col,
                &format!("unexpected character '{c}'"),
            ));
        };
        let n = op.chars().count();
        i += n;
        col += n;
        if op == "..." {
            // Line continuation: skip to after the newline.
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
            if i < chars.len() {
                i += 1;
                line += 1;
                col = 1;
            }
            space = true;
            continue;
        }
        let op = if op == "!=" {
            "~="
        } else if op == "!" {
            "~"
        } else {
            op
        };
        push(&mut out, Tok::Op(op), space);
        space = false;
    }
    out.push(Token {
        tok: Tok::Eof,
        line,
        col,
        space_before: space,
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(s: &str) -> Vec<Tok> {
        lex(s).unwrap().into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn transpose_versus_string() {
        // The book writes `vex(S) '`: a transpose after a space, outside brackets.
        assert_eq!(
            kinds("f(a) '"),
            vec![
                Tok::Ident("f".into()),
                Tok::Op("("),
                Tok::Ident("a".into()),
                Tok::Op(")"),
                Tok::Op("'"),
                Tok::Eof
            ]
        );
        // A command word at the start of a line takes a quoted argument.
        assert_eq!(
            kinds("disp 'x'"),
            vec![Tok::Ident("disp".into()), Tok::Str("x".into()), Tok::Eof]
        );
        assert_eq!(
            kinds("[a 'b']"),
            vec![
                Tok::Op("["),
                Tok::Ident("a".into()),
                Tok::Str("b".into()),
                Tok::Op("]"),
                Tok::Eof
            ]
        );
    }

    #[test]
    fn numbers_and_comments() {
        assert_eq!(
            kinds("1.5e-3 % c\n2.*x"),
            vec![
                Tok::Num("1.5e-3".into()),
                Tok::Newline,
                Tok::Num("2".into()),
                Tok::Op(".*"),
                Tok::Ident("x".into()),
                Tok::Eof
            ]
        );
        let e = lex("'abc").unwrap_err();
        assert_eq!((e.line, e.col), (1, 1));
        let e = lex("a = $").unwrap_err();
        assert_eq!((e.line, e.col), (1, 5));
    }
}
