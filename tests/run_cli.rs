//! `pose run FILE.m`, `pose run -` and the REPL on piped input, as a user runs them.

mod common;
use common::pose;
use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("pose-run-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).unwrap()
}

#[test]
fn the_tour_runs_and_draws_its_figures() {
    let dir = tmp("tour");
    let tour = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/chapter2.m");
    let o = pose(&["run", "--plot-dir", dir.to_str().unwrap(), tour], "");
    let out = text(&o.stdout);
    assert!(o.status.success(), "{}\n{}", out, text(&o.stderr));
    for want in [
        "R =\n    0.9801   -0.1987\n    0.1987    0.9801\n",
        "ans =\n [ cos(2*theta), -sin(2*theta)]\n [ sin(2*theta),  cos(2*theta)]\n",
        "q =\n0.98335 < 0.034271, 0.10602, 0.14357 >\n",
        "tw =\n( 2 -1; 1 )\n",
        "L =\n{ 3 -2 0; 0 0 1 }\n",
        "Rotation: 2.000000 rad x [1.000000 0.000000 0.000000]\n",
        "gamma =\n    0.1000    0.2000    0.3000\n",
    ] {
        assert!(out.contains(want), "missing {want:?} in\n{out}");
    }
    let figures: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert_eq!(
        figures.len(),
        4,
        "three figures and the tripleangle page: {figures:?}"
    );
    assert!(out.contains(&format!(
        "tripleangle: {}",
        dir.join("tripleangle.html").display()
    )));
    // --html adds an index page of them.
    let o = pose(
        &["run", "--plot-dir", dir.to_str().unwrap(), "--html", tour],
        "",
    );
    assert!(o.status.success());
    let out = text(&o.stdout);
    assert!(
        out.contains(&format!("index: {}", dir.join("index.html").display())),
        "{out}"
    );
    let index = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for f in ["figure1.svg", "figure2.svg", "figure3.svg"] {
        assert!(index.contains(&format!("<img src=\"{f}\"")), "{index}");
    }
    assert!(index.contains("<a href=\"tripleangle.html\">"), "{index}");
    assert!(out.contains(&format!("Figure 3: {}", dir.join("figure3.svg").display())));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_script_stops_at_its_first_error_with_status_1() {
    let dir = tmp("stop");
    let o = pose(
        &["run", "--plot-dir", dir.to_str().unwrap(), "-"],
        "x = rotx(0.3);\ny = x * [1 2]\nz = 3\n",
    );
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(text(&o.stdout), "");
    let err = text(&o.stderr);
    assert!(
        err.starts_with("Error: -: line 2, column 7: '*'")
            && err.contains("shapes 3x3 and 1x2 do not match"),
        "{err}"
    );
    // A syntax error anywhere runs nothing.
    let o = pose(&["run", "-"], "disp('first')\nx = [1 2\n");
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(text(&o.stdout), "");
    assert!(
        text(&o.stderr).contains("expected ']' to close '[' opened at 2:5"),
        "{}",
        text(&o.stderr)
    );
    // A missing file says so.
    let o = pose(&["run", "no-such-file.m"], "");
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("cannot read no-such-file.m"));
}

#[test]
fn the_repl_survives_errors_and_reads_blocks() {
    let o = pose(
        &["--plot-dir", tmp("repl").to_str().unwrap()],
        "x = 3\nrotx(1, 2)\nx\nfor i = 1:2\n  i\nend\nq = UnitQuaternion([1 0 0 0]);\nq = [q]\nq\ny = [1 2\n3 4]\n",
    );
    let out = text(&o.stdout);
    assert_eq!(
        out,
        "x =\n    3\nx =\n    3\ni =\n    1\ni =\n    2\nq =\n1 < 0, 0, 0 >\ny =\n    1    2\n    3    4\n"
    );
    let err = text(&o.stderr);
    assert!(
        err.contains("Error: line 1, column 1: rotx takes 1 argument, got 2"),
        "{err}"
    );
    assert!(err.contains("cannot go inside [ ]"), "{err}");
    assert_eq!(o.status.code(), Some(1), "an error makes the exit status 1");
}
