//! `fprintf` / `sprintf` formats: `%d %i %u %f %e %g %s %c %x` with flags, width and
//! precision, `\n \t \\` escapes, and MATLAB's recycling of the format over the arguments.

use super::value::Value;

/// The largest width or precision a conversion takes.
pub const MAX_FIELD: usize = 1000;
use pose_sym::lang::ast::Span;

enum Arg {
    Num(f64),
    Text(String),
}

/// `%g` with `p` significant digits, trailing zeros removed (C's `%.{p}g`).
pub(super) fn g(x: f64, p: usize) -> String {
    if !x.is_finite() {
        return special(x);
    }
    if x == 0.0 {
        return "0".into();
    }
    let p = p.max(1);
    let e = x.abs().log10().floor() as i32;
    // Rounding may carry into the next decade (9.99995 → 10.000).
    let e = if format!("{:.*e}", p - 1, x)
        .split_once('e')
        .and_then(|(_, x)| x.parse::<i32>().ok())
        .is_some_and(|k| k > e)
    {
        e + 1
    } else {
        e
    };
    if e < -4 || e >= p as i32 {
        let s = format!("{:.*e}", p - 1, x);
        let (m, x) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.')
        } else {
            m
        };
        let (sign, d) = x.strip_prefix('-').map_or(("+", x), |d| ("-", d));
        format!("{m}e{sign}{d:0>2}")
    } else {
        let decimals = (p as i32 - 1 - e).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    }
}

fn special(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x > 0.0 {
        "Inf".into()
    } else {
        "-Inf".into()
    }
}

fn e_fmt(x: f64, p: usize) -> String {
    if !x.is_finite() {
        return special(x);
    }
    let s = format!("{x:.p$e}");
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    let (sign, d) = e.strip_prefix('-').map_or(("+", e), |d| ("-", d));
    format!("{m}e{sign}{d:0>2}")
}

fn unescape(s: &str) -> String {
    let mut out = String::new();
    let mut it = s.chars();
    while let Some(ch) = it.next() {
        if ch != '\\' {
            out.push(ch);
            continue;
        }
        match it.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('\\') => out.push('\\'),
            Some('r') => out.push('\r'),
            Some(o) => {
                out.push('\\');
                out.push(o);
            }
            None => out.push('\\'),
        }
    }
    out
}

/// Formats `args` with `fmt` as MATLAB's `sprintf` does: matrices give their elements in
/// column order, the format repeats while arguments remain.
///
/// The error says which conversion is wrong.
pub(super) fn format(fmt: &str, args: &[(Value, Span)]) -> Result<String, String> {
    let mut flat = Vec::new();
    for (v, _) in args {
        match v {
            Value::Num(m) => flat.extend(m.iter().map(|x| Arg::Num(*x))),
            Value::Str(s) => flat.push(Arg::Text(s.clone())),
            other => flat.push(Arg::Text(other.display().trim().to_string())),
        }
    }
    let fmt = unescape(fmt);
    let chars: Vec<char> = fmt.chars().collect();
    let mut out = String::new();
    let mut next = 0;
    loop {
        let mut used_any = false;
        let mut i = 0;
        while i < chars.len() {
            let ch = chars[i];
            if ch != '%' {
                out.push(ch);
                i += 1;
                continue;
            }
            if chars.get(i + 1) == Some(&'%') {
                out.push('%');
                i += 2;
                continue;
            }
            // %[flags][width][.precision]conv
            let start = i;
            i += 1;
            let mut flags = String::new();
            while i < chars.len() && "-+ 0#".contains(chars[i]) {
                flags.push(chars[i]);
                i += 1;
            }
            let mut width = String::new();
            while i < chars.len() && chars[i].is_ascii_digit() {
                width.push(chars[i]);
                i += 1;
            }
            let mut prec: Option<usize> = None;
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                let mut p = String::new();
                while i < chars.len() && chars[i].is_ascii_digit() {
                    p.push(chars[i]);
                    i += 1;
                }
                prec = Some(p.parse().unwrap_or(usize::MAX));
            }
            // Widths and precisions past a page are typing mistakes, not layouts.
            let too_big = |n: usize| n > MAX_FIELD;
            if width.len() > 6
                || width.parse::<usize>().is_ok_and(too_big)
                || prec.is_some_and(too_big)
            {
                return Err(format!(
                    "'{}': widths and precisions are at most {MAX_FIELD}",
                    chars[start..=i.min(chars.len() - 1)]
                        .iter()
                        .collect::<String>()
                ));
            }
            let Some(&conv) = chars.get(i) else {
                return Err(format!(
                    "the format ends inside a conversion: '{}'",
                    chars[start..].iter().collect::<String>()
                ));
            };
            i += 1;
            if !"diufeEgGscx".contains(conv) {
                return Err(format!("unknown conversion '%{conv}' (use %d %f %g %e %s)"));
            }
            if next >= flat.len() {
                if flat.is_empty() {
                    // No arguments at all: the conversion prints nothing.
                    continue;
                }
                // Out of arguments mid-format: MATLAB stops here.
                return Ok(out);
            }
            let arg = &flat[next];
            next += 1;
            used_any = true;
            let body = match (conv, arg) {
                ('d' | 'i' | 'u', Arg::Num(x)) if x.fract() == 0.0 && x.is_finite() => {
                    let s = format!("{}", *x as i64);
                    if flags.contains('+') && *x >= 0.0 {
                        format!("+{s}")
                    } else {
                        s
                    }
                }
                // A non-integer under %d prints as %e does, as MATLAB's does.
                ('d' | 'i' | 'u', Arg::Num(x)) => e_fmt(*x, prec.unwrap_or(6)),
                ('x', Arg::Num(x)) if x.fract() == 0.0 && *x >= 0.0 => format!("{:x}", *x as u64),
                ('f', Arg::Num(x)) => {
                    if x.is_finite() {
                        let p = prec.unwrap_or(6);
                        let s = format!("{x:.p$}");
                        if flags.contains('+') && *x >= 0.0 {
                            format!("+{s}")
                        } else {
                            s
                        }
                    } else {
                        special(*x)
                    }
                }
                ('e' | 'E', Arg::Num(x)) => {
                    let s = e_fmt(*x, prec.unwrap_or(6));
                    if conv == 'E' {
                        s.to_uppercase()
                    } else {
                        s
                    }
                }
                ('g' | 'G', Arg::Num(x)) => g(*x, prec.unwrap_or(6)),
                ('s', Arg::Text(t)) => match prec {
                    Some(p) => t.chars().take(p).collect(),
                    None => t.clone(),
                },
                ('s', Arg::Num(x)) => g(*x, prec.unwrap_or(5)),
                ('c', Arg::Text(t)) => t.clone(),
                ('c', Arg::Num(x)) => char::from_u32(*x as u32)
                    .map(String::from)
                    .unwrap_or_default(),
                (_, Arg::Text(t)) => t.clone(),
                (c, Arg::Num(x)) => return Err(format!("%{c} cannot print {x}")),
            };
            let w: usize = width.parse().unwrap_or(0);
            let n = body.chars().count();
            if n < w {
                let pad = w - n;
                if flags.contains('-') {
                    out.push_str(&body);
                    out.push_str(&" ".repeat(pad));
                } else if flags.contains('0') && "dfeEgGiu".contains(conv) {
                    let (sign, digits) = match body.strip_prefix('-') {
                        Some(d) => ("-", d),
                        None => ("", body.as_str()),
                    };
                    out.push_str(sign);
                    out.push_str(&"0".repeat(pad));
                    out.push_str(digits);
                } else {
                    out.push_str(&" ".repeat(pad));
                    out.push_str(&body);
                }
            } else {
                out.push_str(&body);
            }
        }
        if !used_any || next >= flat.len() {
            return Ok(out);
        }
    }
}
