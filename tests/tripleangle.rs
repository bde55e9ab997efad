//! `tripleangle` in a real browser: Debian's Chromium loads the page headless, driven by its
//! address (`?seq=…&a1=…`, degrees); the displayed matrix must be `rpy2r` / `eul2r` of the
//! same angles (nalgebra as the reference), the singular mark must show at pitch = ±90° for
//! 'rpy' and θ = 0 for 'eul' and nowhere else tried, and a screenshot is saved.

use nalgebra::{Rotation3, Vector3};
use pose::session::Session;
use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser"].into_iter().find(|c| {
        Command::new(c)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    })
}

/// Runs headless Chromium on `url` with extra arguments; its standard output.
fn browse(browser: &str, profile: &Path, args: &[&str], url: &str) -> String {
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(url)
        .output()
        .expect("chromium runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The numbers in `data-values` of the element with this id.
fn values(dom: &str, id: &str) -> Vec<f64> {
    let at = dom
        .find(&format!("id=\"{id}\""))
        .unwrap_or_else(|| panic!("no #{id} in {dom}"));
    let rest = &dom[at..];
    let start = rest.find("data-values=\"[").expect("data-values") + "data-values=\"[".len();
    let end = rest[start..].find(']').expect("a closing ]") + start;
    rest[start..end]
        .split(',')
        .map(|x| x.trim().parse().unwrap())
        .collect()
}

fn singular(dom: &str) -> bool {
    let at = dom.find("id=\"singular\"").expect("#singular");
    let rest = &dom[at..at + 60];
    assert!(rest.contains("data-singular="), "{rest}");
    rest.contains("data-singular=\"true\"")
}

fn page() -> (PathBuf, PathBuf) {
    let d = std::env::temp_dir().join(format!("pose-tripleangle-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let mut s = Session::with_plot_dir(d.clone());
    s.run("tripleangle").unwrap();
    let printed = s.take_output();
    let path = PathBuf::from(
        printed
            .trim()
            .strip_prefix("tripleangle: ")
            .unwrap_or_else(|| panic!("{printed}")),
    );
    assert!(path.starts_with(&d));
    (d, path)
}

#[test]
fn the_page_shows_rpy2r_and_marks_the_singular_sets() {
    let Some(browser) = chromium() else {
        eprintln!("skipped: Chromium is not installed (Debian's chromium package)");
        return;
    };
    let (dir, path) = page();
    let html = std::fs::read_to_string(&path).unwrap();
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "self-contained"
    );
    let profile = dir.join("profile");
    let url = |q: &str| format!("file://{}?{q}", path.display());
    let deg = std::f64::consts::PI / 180.0;
    for (r, p, y) in [(10.0, 20.0, 30.0), (-40.0, 65.0, 170.0), (0.0, -90.0, 45.0)] {
        let dom = browse(
            browser,
            &profile,
            &["--dump-dom"],
            &url(&format!("seq=rpy&a1={r}&a2={p}&a3={y}")),
        );
        let got = values(&dom, "matrix");
        let want = Rotation3::from_euler_angles(r * deg, p * deg, y * deg);
        for i in 0..3 {
            for j in 0..3 {
                let e = (got[3 * i + j] - want[(i, j)]).abs();
                assert!(e < 1e-4, "rpy ({r}, {p}, {y}): R({i},{j}) off by {e}");
            }
        }
        // The quaternion shown is that rotation's.
        let q = values(&dom, "quat");
        let nq = nalgebra::UnitQuaternion::from_rotation_matrix(&want);
        let sign = if q[0] * nq.w < 0.0 { -1.0 } else { 1.0 };
        for (a, b) in q.iter().zip([nq.w, nq.i, nq.j, nq.k]) {
            assert!((a - sign * b).abs() < 1e-4, "q {q:?} against {nq:?}");
        }
        assert_eq!(singular(&dom), p.abs() == 90.0, "rpy pitch {p}");
    }
    for (p, want) in [(90.0, true), (-90.0, true), (89.9, false), (0.0, false)] {
        let dom = browse(
            browser,
            &profile,
            &["--dump-dom"],
            &url(&format!("seq=rpy&a1=20&a2={p}&a3=-30")),
        );
        assert_eq!(singular(&dom), want, "rpy pitch {p}");
    }
    // Euler ZYZ: singular at θ = 0.
    for (t, want) in [(0.0, true), (30.0, false), (-0.1, false)] {
        let dom = browse(
            browser,
            &profile,
            &["--dump-dom"],
            &url(&format!("seq=eul&a1=15&a2={t}&a3=40")),
        );
        assert_eq!(singular(&dom), want, "eul theta {t}");
        let got = values(&dom, "matrix");
        // eul2r = Rz(φ)·Ry(θ)·Rz(ψ)
        let want_r = Rotation3::from_axis_angle(&Vector3::z_axis(), 15.0 * deg)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), t * deg)
            * Rotation3::from_axis_angle(&Vector3::z_axis(), 40.0 * deg);
        for i in 0..3 {
            for j in 0..3 {
                assert!((got[3 * i + j] - want_r[(i, j)]).abs() < 1e-4);
            }
        }
    }
    // A screenshot of the page at a singular attitude.
    let shot = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("tripleangle.png");
    let _ = std::fs::remove_file(&shot);
    browse(
        browser,
        &profile,
        &[
            "--window-size=1000,760",
            &format!("--screenshot={}", shot.display()),
        ],
        &url("seq=rpy&a1=10&a2=90&a3=30"),
    );
    let png = std::fs::read(&shot).expect("a screenshot");
    assert!(
        png.starts_with(b"\x89PNG") && png.len() > 5000,
        "{} bytes",
        png.len()
    );
    eprintln!("screenshot: {}", shot.display());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_arguments_name_themselves_and_the_directory_must_be_writable() {
    let d = std::env::temp_dir().join(format!("pose-tripleangle-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let mut s = Session::with_plot_dir(d.clone());
    let e = s.run("tripleangle('rpy', 'bogus')").unwrap_err();
    assert!(
        e.message.contains("unknown option 'bogus' (argument 2)"),
        "{e}"
    );
    s.run("tripleangle('ZXZ', [10 20 30], 'deg')").unwrap();
    s.run("tripleangle('rpy', 'xyz')").unwrap();
    let printed = s.take_output();
    assert!(
        printed.contains("tripleangle.html") && printed.contains("tripleangle2.html"),
        "{printed}"
    );
    let html = std::fs::read_to_string(d.join("tripleangle.html")).unwrap();
    assert!(html.contains(r#"<option value="ZXZ" selected>"#));
    assert!(html.contains(r#"id="a2" min="-180" max="180" step="0.1" value="20""#));
    assert!(std::fs::read_to_string(d.join("tripleangle2.html"))
        .unwrap()
        .contains(r#"<option value="rpy-xyz" selected>"#));
    // A plot directory that is a file is a clear error.
    let file = d.join("not-a-dir");
    std::fs::write(&file, "x").unwrap();
    let mut s = Session::with_plot_dir(file);
    let e = s.run("tripleangle").unwrap_err();
    assert!(
        e.message
            .contains("could not write the page into the plot directory"),
        "{e}"
    );
    let _ = std::fs::remove_dir_all(&d);
}
