//! The `pose` command: the chapter's MATLAB sessions, symbolically and numerically.

mod codegen_cmd;
mod eval_cmd;
mod lines;
mod report;
mod run_cmd;
mod simplify_cmd;

use std::process::ExitCode;

pub(crate) const USAGE: &str = "\
usage: pose [--plot-dir DIR]          the REPL: type the chapter's >> lines
       pose <command> [options]

commands:
  run [--plot-dir DIR] [--html] FILE.m   |   run -
        run a script of the chapter's language (numbers through pose-runtime,
        syms/simplify through pose-sym), printing as MATLAB does; figures
        (trplot, trplot2, tranimate, plot_point, plotvol, L.plot, q.plot) are
        written as SVG into DIR (default ./pose-plots); --html also writes
        DIR/index.html of them. Exit status 1 on an error.
  simplify [--json] [--assume A]... 'SCRIPT'
        evaluate SCRIPT symbolically and print its last value simplified.
        SCRIPT is the chapter's language: statements separated by ';' or newlines,
        e.g. 'R = rot2(theta); R*R'. Every unknown name is a real symbol.
        --assume takes 'x in (lo, hi)' (either end may be [ ] for closed),
        'x > 0', or a side relation 's^2 + x^2 + y^2 + z^2 = 1'.
  derive [SEQ]...
        derive and prove the angle-extraction formulas of three-angle sequences
        (all twelve when none is named), e.g. 'pose derive ZYX ZYZ'.
  eval [--json] 'SCRIPT'   |   eval --json -
        evaluate SCRIPT numerically through pose-runtime (the Toolbox's classic
        functions, 'deg', 'xyz', [th, v] = tr2angvec(R), Twist(T).pole ...);
        with '-', one script a line from standard input, one JSON value a line.
  codegen [--lang rust|c|js] 'SPEC'
        print the Rust that pose::kernel! expands SPEC into (or the same kernel as C99
        or JavaScript), e.g.
        pose codegen 'pub fn f(a: UnitQuaternion, p: Vec3) -> Vec3 { a * p }'
  kernels [--json | --lang c|js]
        list the kernels pose-runtime is built from, with their op counts; with
        --lang, print the whole catalog as one C header or one JavaScript module.
  help  print this text.
";

/// The stack the command runs on: deep enough for the parser's nesting limit and the longest
/// chains it accepts, whatever the platform's default for the main thread.
const STACK: usize = 256 << 20;

fn main() -> ExitCode {
    // A panic becomes the statement's error (the session catches it); say nothing more.
    std::panic::set_hook(Box::new(|_| {}));
    // A closed output pipe (`pose kernels | head -1`) ends the command quietly, as it does
    // any Unix filter, instead of a failed write being an error.
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of a signal.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    // A session makes and drops matrices of millions of elements statement after statement:
    // keep them in the heap rather than mapping fresh pages for each (a million points is
    // 24 MB; mapping it costs more than the arithmetic on it). glibc's largest threshold is
    // 32 MB on 64-bit (4 M·sizeof(long)); a larger one is refused and the default kept — the
    // 256 MB asked for before was. With it, and the heap grown 64 MB at a time, the second
    // `tic; P = rand(3, 1e6); Q = homtrans(T, P); toc` of a session took 38–39 ms (was
    // 50–57) and later ones 27–29; the first, on fresh pages, 41–46 (before matrices were
    // shared: now 30–35 the first time, 19–30 after).
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only tunes the allocator's thresholds.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 512 << 20);
        libc::mallopt(libc::M_TOP_PAD, 64 << 20);
    }
    match std::thread::Builder::new()
        .name("pose".into())
        .stack_size(STACK)
        .spawn(command)
    {
        Ok(h) => h.join().unwrap_or_else(|_| ExitCode::from(101)),
        Err(e) => {
            eprintln!("Error: cannot start: {e}");
            ExitCode::from(2)
        }
    }
}

fn command() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(cmd) = args.first() else {
        return run_cmd::repl(&[]);
    };
    let rest = &args[1..];
    match cmd.as_str() {
        "run" => run_cmd::run(rest),
        s if s.starts_with("--plot-dir") => run_cmd::repl(&args),
        "simplify" => simplify_cmd::simplify(rest),
        "derive" => simplify_cmd::derive(rest),
        "codegen" => codegen_cmd::codegen(rest),
        "eval" => eval_cmd::eval(rest),
        "kernels" => codegen_cmd::kernels(rest),
        "help" | "--help" | "-h" => {
            print!("{USAGE}");
            ExitCode::SUCCESS
        }
        "--version" | "-V" => {
            println!("pose {}", env!("CARGO_PKG_VERSION"));
            ExitCode::SUCCESS
        }
        other => {
            eprintln!("Error: unknown command '{other}'\n");
            eprint!("{USAGE}");
            ExitCode::from(2)
        }
    }
}
