//! `pose run FILE.m`, `pose run -`, and `pose` alone: the REPL.

use pose::session::{is_incomplete, parse_script, Session};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Options shared by `pose run` and the REPL.
struct Opts {
    plot_dir: PathBuf,
    file: Option<String>,
    /// `--html`: also write an index page of the figures.
    html: bool,
}

fn opts(args: &[String], want_file: bool) -> Result<Opts, String> {
    let mut o = Opts {
        plot_dir: PathBuf::from("pose-plots"),
        file: None,
        html: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--plot-dir" => match it.next() {
                Some(d) => o.plot_dir = PathBuf::from(d),
                None => return Err("--plot-dir needs a directory".into()),
            },
            "--html" if want_file => o.html = true,
            s if s.starts_with("--plot-dir=") => {
                o.plot_dir = PathBuf::from(&s["--plot-dir=".len()..]);
            }
            s if want_file && o.file.is_none() && (s == "-" || !s.starts_with('-')) => {
                o.file = Some(s.to_string());
            }
            s => return Err(format!("unexpected argument '{s}'")),
        }
    }
    Ok(o)
}

/// Runs a whole script: parse errors stop it before it starts, a runtime error stops it at
/// that statement; either exits with status 1.
pub fn run(args: &[String]) -> ExitCode {
    let o = match opts(args, true) {
        Ok(o) if o.file.is_some() => o,
        Ok(_) => {
            eprintln!("Error: usage: pose run [--plot-dir DIR] [--html] FILE.m   (or - for standard input)");
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("Error: {e}");
            return ExitCode::from(2);
        }
    };
    let file = o.file.expect("checked");
    let src = match read_script(&file) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("Error: {e}");
            return ExitCode::from(2);
        }
    };
    let prog = match parse_script(&src) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("Error: {file}: {e}");
            return ExitCode::from(1);
        }
    };
    let mut s = Session::with_plot_dir(o.plot_dir);
    s.define(&prog);
    let mut out = std::io::stdout();
    let mut status = ExitCode::SUCCESS;
    for st in &prog {
        if s.stopped() {
            break;
        }
        let r = s.exec(st);
        let _ = out.write_all(s.take_output().as_bytes());
        let _ = out.flush();
        if let Err(e) = r {
            eprintln!("Error: {file}: {e}");
            status = ExitCode::from(1);
            break;
        }
    }
    if o.html {
        match s.write_index(&file) {
            Ok(path) => println!("index: {}", path.display()),
            Err(e) => {
                eprintln!("Error: --html: could not write the index page: {e}");
                return ExitCode::from(1);
            }
        }
    }
    status
}

const BANNER: &str =
    "pose — the chapter's MATLAB sessions (type 'help' for the commands, Ctrl-D to leave)";

/// `pose` alone: a REPL. On a terminal it has line editing and history; otherwise it reads
/// lines from standard input. An error is printed and the session goes on.
pub fn repl(args: &[String]) -> ExitCode {
    let o = match opts(args, false) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("Error: {e}");
            return ExitCode::from(2);
        }
    };
    let mut s = Session::with_plot_dir(o.plot_dir);
    if std::io::stdin().is_terminal() {
        // Ctrl-C interrupts the running statement, not the session.
        pose::session::interrupt::install();
        interactive(&mut s)
    } else {
        piped(&mut s)
    }
}

/// Runs one complete entry and prints what it printed, or its error.
fn entry(s: &mut Session, src: &str, out: &mut impl Write, errs: &mut impl Write) -> bool {
    let r = s.run(src);
    let _ = out.write_all(s.take_output().as_bytes());
    let _ = out.flush();
    match r {
        Ok(()) => true,
        Err(e) => {
            let _ = writeln!(errs, "Error: {e}");
            let _ = errs.flush();
            false
        }
    }
}

fn needs_more(src: &str) -> bool {
    match parse_script(src) {
        Ok(_) => false,
        Err(e) => is_incomplete(src, &e),
    }
}

/// A script from a file or standard input (`-`), at most
/// [`pose::session::limits::MAX_SCRIPT`] bytes of UTF-8.
fn read_script(file: &str) -> Result<String, String> {
    use std::io::Read;
    let limit = pose::session::limits::MAX_SCRIPT;
    let mut bytes = Vec::new();
    let r = if file == "-" {
        std::io::stdin()
            .lock()
            .take(limit + 1)
            .read_to_end(&mut bytes)
    } else {
        std::fs::File::open(file).and_then(|f| f.take(limit + 1).read_to_end(&mut bytes))
    };
    let name = if file == "-" { "standard input" } else { file };
    r.map_err(|e| format!("cannot read {name}: {e}"))?;
    if bytes.len() as u64 > limit {
        return Err(format!(
            "{name} is longer than {limit} bytes, the limit for a script"
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let b = e.as_bytes();
        let line = b[..at].iter().filter(|c| **c == b'\n').count() + 1;
        format!("{name}: line {line}: byte {} is not UTF-8", at + 1)
    })
}

fn piped(s: &mut Session) -> ExitCode {
    let stdin = std::io::stdin();
    let mut input = stdin.lock();
    let (mut out, mut errs) = (std::io::stdout(), std::io::stderr());
    let mut pending = String::new();
    let mut ok = true;
    let mut n = 0usize;
    loop {
        // A bad byte is an error for its line, and the session goes on.
        let line = match crate::lines::next(&mut input) {
            Ok(Some(Ok(l))) => l,
            Ok(Some(Err(byte))) => {
                n += 1;
                let _ = writeln!(
                    errs,
                    "Error: line {n}: byte {byte} is not UTF-8; the line is skipped"
                );
                ok = false;
                continue;
            }
            Ok(None) => break,
            Err(e) => {
                let _ = writeln!(errs, "Error: reading standard input: {e}");
                return ExitCode::from(2);
            }
        };
        n += 1;
        pending.push_str(&line);
        pending.push('\n');
        if needs_more(&pending) {
            continue;
        }
        ok &= entry(s, &pending, &mut out, &mut errs);
        pending.clear();
    }
    if !pending.trim().is_empty() {
        ok &= entry(s, &pending, &mut out, &mut errs);
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

fn history_file() -> Option<PathBuf> {
    std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".pose_history"))
}

fn interactive(s: &mut Session) -> ExitCode {
    use rustyline::error::ReadlineError;
    let mut rl = match rustyline::DefaultEditor::new() {
        Ok(r) => r,
        Err(e) => {
            eprintln!("Error: cannot start line editing ({e}); reading plain lines");
            return piped(s);
        }
    };
    let hist = history_file();
    if let Some(h) = &hist {
        let _ = rl.load_history(h);
    }
    println!("{BANNER}");
    let (mut out, mut errs) = (std::io::stdout(), std::io::stderr());
    let mut pending = String::new();
    loop {
        let prompt = if pending.is_empty() { ">> " } else { ".. " };
        match rl.readline(prompt) {
            Ok(line) => {
                if pending.is_empty() && matches!(line.trim(), "exit" | "quit") {
                    break;
                }
                pending.push_str(&line);
                pending.push('\n');
                if needs_more(&pending) {
                    continue;
                }
                let _ = rl.add_history_entry(pending.trim_end());
                entry(s, &pending, &mut out, &mut errs);
                pending.clear();
            }
            Err(ReadlineError::Interrupted) => {
                pending.clear();
                // A Ctrl-C at the prompt is not meant for the next statement.
                pose::session::interrupt::take();
            }
            Err(ReadlineError::Eof) => break,
            Err(e) => {
                eprintln!("Error: {e}");
                break;
            }
        }
    }
    if let Some(h) = &hist {
        let _ = rl.save_history(h);
    }
    ExitCode::SUCCESS
}
