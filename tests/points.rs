//! Point sets in the session: `rand`/`randn`/`rng` make test data (MATLAB's Mersenne Twister
//! stream), `readmatrix`/`writematrix` bring a user's points in and out as CSV, and a million
//! columns go through `homtrans` — checked column by column against nalgebra — and through
//! the language's arithmetic, reductions and indexed assignment, checked against loops here.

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

#[test]
fn million_column_arithmetic_agrees_with_a_column_loop() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run(
        "rng(4); P = rand(3, 1e6); H = e2h(P); E = h2e(2 * H); su = sum(P); me = mean(P); \
         mx = max(P); mn = min(P); r = sqrt(P); q = P + 1; d = P .* P - 0.5; w = 2 ./ P; \
         a = abs(P - 0.5); Pt = P'; st = sum(Pt); h = h2e(e2h(P(:, 1)'));",
    )
    .unwrap();
    let p = num(&s, "P");
    let (h, e) = (num(&s, "H"), num(&s, "E"));
    let (su, me, mx, mn) = (num(&s, "su"), num(&s, "me"), num(&s, "mx"), num(&s, "mn"));
    let (r, q, d, w, a) = (
        num(&s, "r"),
        num(&s, "q"),
        num(&s, "d"),
        num(&s, "w"),
        num(&s, "a"),
    );
    assert_eq!(h.shape(), (4, 1_000_000));
    assert_eq!(e.shape(), (3, 1_000_000));
    assert_eq!(su.shape(), (1, 1_000_000));
    for j in (0..1_000_000).step_by(991).chain([999_999]) {
        let c = [p[(0, j)], p[(1, j)], p[(2, j)]];
        assert_eq!(h[(3, j)], 1.0, "column {j}");
        let sum = c[0] + c[1] + c[2];
        assert_eq!(su[(0, j)], sum, "column {j}");
        assert_eq!(me[(0, j)], sum / 3.0, "column {j}");
        assert_eq!(mx[(0, j)], c[0].max(c[1]).max(c[2]), "column {j}");
        assert_eq!(mn[(0, j)], c[0].min(c[1]).min(c[2]), "column {j}");
        for i in 0..3 {
            assert_eq!(h[(i, j)], c[i], "column {j}");
            assert_eq!(e[(i, j)], (2.0 * c[i]) / 2.0, "column {j}");
            assert_eq!(r[(i, j)], c[i].sqrt(), "column {j}");
            assert_eq!(q[(i, j)], c[i] + 1.0, "column {j}");
            assert_eq!(d[(i, j)], c[i] * c[i] - 0.5, "column {j}");
            assert_eq!(w[(i, j)], 2.0 / c[i], "column {j}");
            assert_eq!(a[(i, j)], (c[i] - 0.5).abs(), "column {j}");
        }
    }
    // Sums along a long column, in order; a row vector through e2h and back.
    let st = num(&s, "st");
    for i in 0..3 {
        let want = (0..1_000_000).fold(0.0, |acc, j| acc + p[(i, j)]);
        assert_eq!(st[(0, i)], want);
    }
    assert_eq!(num(&s, "h").as_slice(), &[p[(0, 0)], p[(1, 0)], p[(2, 0)]]);
}

#[test]
fn indexed_assignment_into_a_million_columns_writes_in_place_and_fails_cleanly() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run(
        "rng(6); P = rand(3, 1e6); Q = P; P(2, 1e6) = 7; P(:, end + 1) = [1; 2; 3]; \
         for j = 1:1000\n P(1, j) = -j;\nend\n",
    )
    .unwrap();
    let (p, q) = (num(&s, "P"), num(&s, "Q"));
    assert_eq!(p.shape(), (3, 1_000_001));
    assert_eq!(
        q.shape(),
        (3, 1_000_000),
        "the copy Q was not written through"
    );
    assert_eq!(p[(1, 999_999)], 7.0);
    assert_eq!(p.column(1_000_000).as_slice(), &[1.0, 2.0, 3.0]);
    for j in 0..1_000_000 {
        let want0 = if j < 1000 {
            -(j as f64 + 1.0)
        } else {
            q[(0, j)]
        };
        let want1 = if j == 999_999 { 7.0 } else { q[(1, j)] };
        assert!(
            p[(0, j)] == want0 && p[(1, j)] == want1 && p[(2, j)] == q[(2, j)],
            "column {j}"
        );
    }
    // A failed assignment leaves the variable as it was, and does not make a new one.
    let e = s.run("P(1, [1 2]) = [1 2 3]").unwrap_err();
    assert!(
        e.message.contains("assigning 1x3 values into 1x2 places"),
        "{e}"
    );
    assert_eq!(num(&s, "P"), p);
    let e = s.run("y(1, [1 2]) = [1 2 3]").unwrap_err();
    assert!(
        e.message.contains("assigning 1x3 values into 1x2 places"),
        "{e}"
    );
    assert!(s.var("y").is_none());
    // Appending columns one at a time in a loop.
    s.run("A = zeros(2, 0); for j = 1:5000\n A(:, end + 1) = [j; -j];\nend\n")
        .unwrap();
    let a = num(&s, "A");
    assert_eq!(a.shape(), (2, 5000));
    assert!((0..5000).all(|j| a[(0, j)] == (j + 1) as f64 && a[(1, j)] == -((j + 1) as f64)));
}

#[test]
fn a_million_points_filtered_by_a_mask_agree_with_a_loop() {
    let mut s = Session::with_plot_dir(std::env::temp_dir());
    s.run("rng(8); P = rand(3, 1e6); Q = P(:, P(3, :) > 0.5); n = sum(P(3, :) > 0.5); C = P; C(C < 0.1) = 0;")
        .unwrap();
    let (p, q, c) = (num(&s, "P"), num(&s, "Q"), num(&s, "C"));
    let kept: Vec<usize> = (0..1_000_000).filter(|&j| p[(2, j)] > 0.5).collect();
    assert_eq!(q.shape(), (3, kept.len()));
    assert_eq!(num(&s, "n")[(0, 0)], kept.len() as f64);
    for (k, &j) in kept.iter().enumerate() {
        assert!((0..3).all(|i| q[(i, k)] == p[(i, j)]), "column {j}");
    }
    for (a, b) in p.iter().zip(c.iter()) {
        assert_eq!(*b, if *a < 0.1 { 0.0 } else { *a });
    }
}
