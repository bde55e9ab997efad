//! `pose run FILE.m`, `pose run -`, and `pose` alone: the REPL.

use pose::session::{is_incomplete, parse_script, Session};
use std::io::{BufRead, IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Options shared by `pose run` and the REPL.
struct Opts {
    plot_dir: PathBuf,
    file: Option<String>,
}

fn opts(args: &[String], want_file: bool) -> Result<Opts, String> {
    let mut o = Opts {
        plot_dir: PathBuf::from("pose-plots"),
        file: None,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--plot-dir" => match it.next() {
                Some(d) => o.plot_dir = PathBuf::from(d),
                None => return Err("--plot-dir needs a directory".into()),
            },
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
            eprintln!("Error: usage: pose run [--plot-dir DIR] FILE.m   (or - for standard input)");
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("Error: {e}");
            return ExitCode::from(2);
        }
    };
    let file = o.file.expect("checked");
    let src = if file == "-" {
        let mut s = String::new();
        if let Err(e) = std::io::Read::read_to_string(&mut std::io::stdin(), &mut s) {
            eprintln!("Error: cannot read standard input: {e}");
            return ExitCode::from(2);
        }
        s
    } else {
        match std::fs::read_to_string(&file) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("Error: cannot read {file}: {e}");
                return ExitCode::from(2);
            }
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
    for st in &prog {
        if s.stopped() {
            break;
        }
        let r = s.exec(st);
        let _ = out.write_all(s.take_output().as_bytes());
        let _ = out.flush();
        if let Err(e) = r {
            eprintln!("Error: {file}: {e}");
            return ExitCode::from(1);
        }
    }
    ExitCode::SUCCESS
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

fn piped(s: &mut Session) -> ExitCode {
    let stdin = std::io::stdin();
    let (mut out, mut errs) = (std::io::stdout(), std::io::stderr());
    let mut pending = String::new();
    let mut ok = true;
    for line in stdin.lock().lines() {
        let Ok(line) = line else { break };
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
