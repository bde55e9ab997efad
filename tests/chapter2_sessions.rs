//! Every `>>` block of the chapter (the spec's text, copied into `tests/data/`), run in order
//! in one session, each printed number checked against the book's to the precision the book
//! prints it — except where `conventions.md` documents that the book is wrong, where the right
//! value is checked and the test says so.

use pose::session::Session;

/// A statement as the book types it, and the text the book prints after it.
struct Entry {
    line: usize,
    input: String,
    book: Vec<String>,
}

/// The `>>` entries of the chapter's code blocks, continuation lines (`...`, the body of a
/// `for`) joined to their statement.
fn entries(text: &str) -> Vec<Entry> {
    let mut out: Vec<Entry> = Vec::new();
    let mut in_code = false;
    let mut open: Option<usize> = None; // the entry still reading continuation lines
    let mut current: Option<usize> = None; // the entry whose output follows
    for (n, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            in_code = !in_code;
            open = None;
            current = None;
            continue;
        }
        if !in_code {
            continue;
        }
        if let Some(i) = open {
            out[i].input.push('\n');
            out[i].input.push_str(line);
            if complete(&out[i].input) {
                open = None;
            }
            continue;
        }
        if let Some(rest) = line.trim_start().strip_prefix(">>") {
            out.push(Entry {
                line: n + 1,
                input: rest.trim().to_string(),
                book: Vec::new(),
            });
            let i = out.len() - 1;
            current = Some(i);
            if !complete(&out[i].input) {
                open = Some(i);
            }
        } else if let Some(i) = current {
            out[i].book.push(line.to_string());
        }
    }
    out
}

fn complete(src: &str) -> bool {
    match pose::session::parse_script(src) {
        Ok(_) => true,
        Err(e) => !pose::session::is_incomplete(src, &e),
    }
}

/// A printed number and the half-unit of its last printed digit.
#[derive(Debug, Clone, Copy)]
struct Num {
    value: f64,
    tol: f64,
}

/// The numbers of some printed text: matrices in short format (decimals), quaternions,
/// twists and lines in `%g` (five significant digits). `name =` lines and figure paths are
/// not values.
fn numbers(lines: &[String]) -> Vec<Num> {
    let mut out = Vec::new();
    for l in lines {
        let t = l.trim();
        if t.is_empty() || t.ends_with(" =") || t.starts_with("Figure ") {
            continue;
        }
        let g = t.contains('<') || t.starts_with('(') || t.starts_with('{');
        let cleaned: String = t
            .chars()
            .map(|c| if "(){}<>[];,:".contains(c) { ' ' } else { c })
            .collect();
        // Complex entries print as `re + imi` / `re - imi`: the sign is its own token.
        let mut sign = 1.0;
        for w in cleaned.split_whitespace() {
            if w == "+" || w == "-" {
                sign = if w == "-" { -1.0 } else { 1.0 };
                continue;
            }
            let w = w.strip_suffix('i').unwrap_or(w);
            let Ok(value) = w.parse::<f64>() else {
                continue;
            };
            let value = value * std::mem::replace(&mut sign, 1.0);
            let (mant, exp) = match w.split_once(['e', 'E']) {
                Some((m, e)) => (m, e.parse::<i32>().unwrap()),
                None => (w, 0),
            };
            let decimals = mant.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
            let tol = if g {
                let sig = if value == 0.0 {
                    -5
                } else {
                    value.abs().log10().floor() as i32 - 4
                };
                0.5 * 10f64.powi(sig.min(exp - decimals))
            } else if decimals == 0 && exp == 0 {
                // MATLAB prints exact integers bare (and the book's objects print 1 for 1.0000).
                5e-5
            } else {
                0.5 * 10f64.powi(exp - decimals)
            };
            out.push(Num {
                value,
                tol: tol * 1.0001 + 1e-12,
            });
        }
    }
    out
}

/// How an entry is checked.
enum Check {
    /// Every printed number within its printed precision.
    Numbers,
    /// The printed text, line by line (symbolic results).
    Text,
    /// The book prints a wrong value; the right ones are these (with a tolerance).
    Corrected(&'static str, Vec<f64>, f64),
    /// A rounding residue: the book's machine printed `book`, ours must be as small.
    Residue(f64),
    /// `about x`: the name, the Rust type and the size.
    About(&'static str, &'static str),
    /// We refuse with this message, by design; the reason is given.
    Refused(&'static str, &'static str),
    /// `tripleangle`: the interactive page is written into the plot directory, its path
    /// printed (tests/tripleangle.rs drives it in a browser).
    Page,
    /// `[x, e] = eig(R)`: e to the printed precision, each column of x up to a unit complex
    /// factor (an eigenvector's phase is a choice; LAPACK's, in the book, is unspecified).
    Eigen,
}

fn check_for(input: &str, book: &[String]) -> Check {
    let book_text = book.join("\n");
    if book_text.contains("theta)") {
        return Check::Text;
    }
    match input {
        "[x,e] = eig(R)" => Check::Eigen,
        "tripleangle" => Check::Page,
        "q = q .* q2;" => Check::Refused(
            "unknown function or variable 'q2'",
            "the book never defines q2: the line only shows the syntax",
        ),
        "about T1" => Check::About("T1", "SE2"),
        "about ans" => Check::About("ans", "DMatrix<f64>"),
        // conventions.md: the pitch is ωᵀv/|ω|²; the book prints ωᵀv = 3.2256 (θ = 0.8896).
        "tw.pitch" => Check::Corrected(
            "pitch = wᵀv/|w|², the book prints wᵀv",
            vec![3.2256 / (0.8896 * 0.8896)],
            2e-3,
        ),
        // conventions.md: the pole is ω × v/|ω|²; the toolbox divides by |ω| only.
        "tw.pole'" if book_text.contains("0.8473") => Check::Corrected(
            "pole = w × v/|w|², the book divides by |w|",
            vec![0.0011 / 0.8896, 0.8473 / 0.8896, -0.4389 / 0.8896],
            2e-4,
        ),
        // Floating-point drift: its size, not its digits, is what the book shows.
        "det(R) - 1" if book_text.contains("e-15") => Check::Residue(4.4409e-15),
        "det(R) - 1" if book_text.contains("e-16") => Check::Residue(2.2204e-16),
        _ => Check::Numbers,
    }
}

#[test]
fn every_session_of_the_chapter_prints_the_books_numbers() {
    let text = include_str!("data/chapter2-representing-pose.md");
    let entries = entries(text);
    assert!(entries.len() >= 120, "found only {} entries", entries.len());
    let dir = std::env::temp_dir().join(format!("pose-chapter-{}", std::process::id()));
    let mut s = Session::with_plot_dir(dir.clone());
    let mut failures = Vec::new();
    let mut checked = 0;
    for e in &entries {
        let r = s.run(&e.input);
        let printed = s.take_output();
        let ours: Vec<String> = printed.lines().map(String::from).collect();
        let at = format!("spec line {}: >> {}", e.line, e.input.replace('\n', " / "));
        match check_for(&e.input, &e.book) {
            Check::Refused(msg, why) => {
                match &r {
                    Err(err) if err.message.contains(msg) => {}
                    other => {
                        failures.push(format!("{at}: expected a refusal ({why}), got {other:?}"))
                    }
                }
                continue;
            }
            _ if r.is_err() => {
                failures.push(format!("{at}: {}", r.unwrap_err()));
                continue;
            }
            Check::Page => {
                let path = ours
                    .first()
                    .and_then(|l| l.strip_prefix("tripleangle: "))
                    .map(std::path::PathBuf::from);
                let ok = path.as_ref().is_some_and(|p| {
                    p.starts_with(&dir)
                        && std::fs::read_to_string(p)
                            .is_ok_and(|h| h.contains("<title>tripleangle</title>"))
                });
                if !ok {
                    failures.push(format!("{at}: no page written: printed {ours:?}"));
                }
            }
            Check::Text => {
                let want: Vec<&str> = e
                    .book
                    .iter()
                    .map(|l| l.trim())
                    .filter(|l| !l.is_empty())
                    .collect();
                let got: Vec<&str> = ours
                    .iter()
                    .map(|l| l.trim())
                    .filter(|l| !l.is_empty())
                    .collect();
                if want != got {
                    failures.push(format!("{at}: printed {got:?}, the book {want:?}"));
                }
            }
            Check::About(name, ty) => {
                let l = ours.first().cloned().unwrap_or_default();
                let ok = l.starts_with(&format!("{name} ["))
                    && l.contains(ty)
                    && l.contains(" : ")
                    && l.ends_with(" bytes)");
                if !ok {
                    failures.push(format!("{at}: printed {l:?}"));
                }
            }
            Check::Corrected(why, want, tol) => {
                let got = numbers(&ours);
                let ok = got.len() == want.len()
                    && got
                        .iter()
                        .zip(&want)
                        .all(|(g, w)| (g.value - w).abs() <= tol);
                if !ok {
                    failures.push(format!(
                        "{at} ({why}): got {got:?}, the right value is {want:?}"
                    ));
                }
            }
            Check::Eigen => {
                let split = |lines: &[String]| -> (Vec<Num>, Vec<Num>) {
                    let at = lines
                        .iter()
                        .position(|l| l.trim() == "e =")
                        .unwrap_or(lines.len());
                    (numbers(&lines[..at]), numbers(&lines[at..]))
                };
                let ((bx, be), (ox, oe)) = (split(&e.book), split(&ours));
                let ok_e = be.len() == 18
                    && oe.len() == 18
                    && be
                        .iter()
                        .zip(&oe)
                        .all(|(w, g)| (g.value - w.value).abs() <= w.tol);
                // x: 3×3 complex, row-major (re, im) pairs; compare columns up to a phase.
                let col = |v: &[Num], j: usize| -> Vec<(f64, f64)> {
                    (0..3)
                        .map(|i| (v[2 * (3 * i + j)].value, v[2 * (3 * i + j) + 1].value))
                        .collect()
                };
                let ok_x = bx.len() == 18
                    && ox.len() == 18
                    && (0..3).all(|j| {
                        let (b, o) = (col(&bx, j), col(&ox, j));
                        // The phase that takes ours onto the book's: c = Σ conj(oᵢ)·bᵢ / |…|.
                        let (mut cr, mut ci) = (0.0, 0.0);
                        for ((br, bi), (or, oi)) in b.iter().zip(&o) {
                            cr += or * br + oi * bi;
                            ci += or * bi - oi * br;
                        }
                        let n = (cr * cr + ci * ci).sqrt();
                        let (cr, ci) = (cr / n, ci / n);
                        // Then every entry agrees to the printed precision (±0.5e-4 each part).
                        b.iter().zip(&o).all(|((br, bi), (or, oi))| {
                            let (pr, pi) = (or * cr - oi * ci, or * ci + oi * cr);
                            ((pr - br).powi(2) + (pi - bi).powi(2)).sqrt() < 1.2e-4
                        })
                    });
                if !(ok_e && ok_x) {
                    failures.push(format!(
                        "{at}: eigen-decomposition differs\n ours: {ours:?}\n book: {:?}",
                        e.book
                    ));
                }
            }
            Check::Residue(book) => {
                let got = numbers(&ours);
                let ok = got.len() == 1
                    && got[0].value.abs() <= 4.0 * book.abs()
                    && got[0].value.abs() < 1e-13;
                if !ok {
                    failures.push(format!("{at}: got {got:?}, the book's residue {book:e}"));
                }
            }
            Check::Numbers => {
                let (want, got) = (numbers(&e.book), numbers(&ours));
                if want.len() != got.len() {
                    failures.push(format!(
                        "{at}: {} numbers printed, the book prints {}\n ours: {ours:?}\n book: {:?}",
                        got.len(),
                        want.len(),
                        e.book
                    ));
                    continue;
                }
                for (g, w) in got.iter().zip(&want) {
                    if (g.value - w.value).abs() > w.tol {
                        failures.push(format!(
                            "{at}: printed {} where the book prints {}",
                            g.value, w.value
                        ));
                    }
                }
            }
        }
        checked += 1;
    }
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!(
        "{} entries, {checked} checked, {} numbers in the book",
        entries.len(),
        entries
            .iter()
            .map(|e| numbers(&e.book).len())
            .sum::<usize>()
    );
    assert!(
        failures.is_empty(),
        "{} of {} entries disagree:\n{}",
        failures.len(),
        entries.len(),
        failures.join("\n")
    );
    assert!(checked >= 115, "only {checked} entries checked");
}

#[test]
fn the_symbolic_session_prints_exactly_as_the_book() {
    let mut s = Session::new();
    s.run("syms theta\nR = rot2(theta)\nsimplify(R*R)\nsimplify(det(R))")
        .unwrap();
    assert_eq!(
        s.take_output(),
        "R =\n [ cos(theta), -sin(theta)]\n [ sin(theta),  cos(theta)]\n\
         ans =\n [ cos(2*theta), -sin(2*theta)]\n [ sin(2*theta),  cos(2*theta)]\n\
         ans =\n    1\n"
    );
}
