//! Point sets in the session: `rand`/`randn`/`rng` make test data (MATLAB's Mersenne Twister
//! stream), `readmatrix`/`writematrix` bring a user's points in and out as CSV, and a million
//! columns go through `homtrans` — checked column by column against nalgebra.

use nalgebra::{Matrix4, Vector4};
use pose::session::value::Value;
use pose::session::Session;

fn num(s: &Session, name: &str) -> nalgebra::DMatrix<f64> {
    match s.var(name) {
        Some(Value::Num(m)) => (**m).clone(),
        other => panic!("{name} = {other:?}"),
    }
}

#[test]
fn rand_follows_matlabs_stream_and_rng_repeats_it() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run("rng(1); a = rand(1, 3); rng(1); b = rand(1, 3); rng('default'); c = rand(2, 2); n = randn(2, 500000);")
        .unwrap();
    let (a, b, c) = (num(&s, "a"), num(&s, "b"), num(&s, "c"));
    assert_eq!(a, b);
    // MATLAB: rng(1); rand(1, 3) and rng default; rand(2, 2) (column-major).
    for (x, w) in a.iter().zip([0.4170, 0.7203, 0.0001]) {
        assert!((x - w).abs() < 5e-5, "{a}");
    }
    for (x, w) in c.iter().zip([0.8147, 0.9058, 0.1270, 0.9134]) {
        assert!((x - w).abs() < 5e-5, "{c}");
    }
    let n = num(&s, "n");
    let mean = n.mean();
    let var = n.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n.len() as f64;
    assert!(
        mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
        "{mean} {var}"
    );
    let e = s.run("rng(-1)").unwrap_err();
    assert!(
        e.message.contains("whole number from 0 to 4294967295"),
        "{e}"
    );
}

#[test]
fn a_million_points_through_homtrans_agree_with_a_column_loop() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run("rng(2); P = rand(3, 1e6); T = transl(1, -2, 0.5) * trotx(0.3) * troty(-1.2); Q = homtrans(T, P);")
        .unwrap();
    let (p, q) = (num(&s, "P"), num(&s, "Q"));
    assert_eq!(q.shape(), (3, 1_000_000));
    let t = Matrix4::from_iterator(num(&s, "T").iter().copied());
    for j in (0..1_000_000).step_by(997) {
        let x = t * Vector4::new(p[(0, j)], p[(1, j)], p[(2, j)], 1.0);
        for i in 0..3 {
            assert!((q[(i, j)] - x[i]).abs() < 1e-14, "column {j}");
        }
    }
}

#[test]
fn points_round_trip_through_csv_and_bad_files_are_named() {
    let d = std::env::temp_dir().join(format!("pose-points-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let f = d.join("p.csv");
    let mut s = Session::with_plot_dir(d.clone());
    s.run(&format!(
        "rng(5); P = [rand(3, 40); zeros(1, 40)]; P(4, 1) = NaN; P(2, 3) = Inf; P(1, 2) = -Inf; writematrix(P, '{}'); Q = readmatrix('{}');",
        f.display(),
        f.display()
    ))
    .unwrap();
    let (p, q) = (num(&s, "P"), num(&s, "Q"));
    assert_eq!(p.shape(), q.shape());
    for (a, b) in p.iter().zip(q.iter()) {
        assert!(a == b || (a.is_nan() && b.is_nan()), "{a} {b}");
    }
    std::fs::write(&f, "1, 2\n3 x\n").unwrap();
    let e = s
        .run(&format!("readmatrix('{}')", f.display()))
        .unwrap_err();
    assert!(
        e.message.contains("line 2, field 2: 'x' is not a number"),
        "{e}"
    );
    std::fs::write(&f, "1;2\n3\n").unwrap();
    let e = s
        .run(&format!("readmatrix('{}')", f.display()))
        .unwrap_err();
    assert!(
        e.message
            .contains("line 2: 1 fields where the first row has 2"),
        "{e}"
    );
    let e = s
        .run(&format!("readmatrix('{}')", d.join("none.csv").display()))
        .unwrap_err();
    assert!(e.message.contains("none.csv"), "{e}");
    // The session's variables are intact after the errors.
    assert_eq!(num(&s, "P").shape(), (4, 40));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn objects_act_on_a_million_columns_by_the_batch_path() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run("rng(3); P = rand(3, 1e6); T = SE3(1, -2, 0.5) * SE3.rpy(0.1, 0.2, 0.3); Q = T * P; R = T.R; t = T.t; q = UnitQuaternion(R); Qq = q * P; S = SO3(R) * P;")
        .unwrap();
    let (p, q, qq, so) = (num(&s, "P"), num(&s, "Q"), num(&s, "Qq"), num(&s, "S"));
    let r = nalgebra::Matrix3::from_iterator(num(&s, "R").iter().copied());
    let t = num(&s, "t");
    for j in (0..1_000_000).step_by(991) {
        let x = nalgebra::Vector3::new(p[(0, j)], p[(1, j)], p[(2, j)]);
        let rx = r * x;
        for i in 0..3 {
            assert!((q[(i, j)] - rx[i] - t[i]).abs() < 1e-14, "T * P column {j}");
            assert!((qq[(i, j)] - rx[i]).abs() < 1e-14, "q * P column {j}");
            assert!((so[(i, j)] - rx[i]).abs() < 1e-14, "R * P column {j}");
        }
    }
}

#[test]
fn tic_and_toc_time_a_statement() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run("tic; x = 1; e = toc;").unwrap();
    let e = num(&s, "e")[(0, 0)];
    assert!((0.0..10.0).contains(&e), "{e}");
    s.run("tic; toc").unwrap();
    let out = s.take_output();
    assert!(
        out.starts_with("Elapsed time is ") && out.ends_with(" seconds.\n"),
        "{out}"
    );
    let mut fresh = Session::new();
    let err = fresh.run("toc").unwrap_err();
    assert!(err.message.contains("call tic first"), "{err}");
}
