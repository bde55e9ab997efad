//! The second hostile round (issue 27): each class where pose once printed a confident,
//! wrong answer, now the documented behaviour of MATLAB, the Symbolic Math Toolbox or the
//! book's Toolbox, or a clear error. One test a class; the documentation each follows is
//! cited in it.

use pose::session::Session;

fn session() -> Session {
    Session::with_plot_dir(std::env::temp_dir().join("pose-hostile2"))
}

/// Runs `src` in a fresh session: its printed output, or the error's message.
fn run(src: &str) -> Result<String, String> {
    let mut s = session();
    match s.run(src) {
        Ok(()) => Ok(s.take_output()),
        Err(e) => Err(e.message),
    }
}

/// The numbers `src` prints last as `name = …`, read back.
fn numbers(src: &str) -> Vec<f64> {
    let out = run(src).unwrap_or_else(|e| panic!("{src}: {e}"));
    let body = out.rsplit(" =\n").next().unwrap();
    body.split_whitespace()
        .map(|w| w.trim_matches('\''))
        .map(|w| w.parse::<f64>().unwrap_or_else(|_| panic!("{src}: {out}")))
        .collect()
}

fn fails_with(src: &str, phrase: &str) {
    match run(src) {
        Ok(out) => panic!("{src}: expected an error with '{phrase}', printed {out}"),
        Err(m) => assert!(m.contains(phrase), "{src}: {m}"),
    }
}

#[test]
fn syms_makes_a_fresh_variable_without_assumptions() {
    // MATLAB, syms: "syms x … clears all assumptions" on x (and 'clear' as an option of
    // assume and syms removes them).
    assert_eq!(
        run("syms x; assume(x > 0); syms x; y = simplify(sqrt(x^2))").unwrap(),
        "y =\n    abs(x)\n"
    );
    assert_eq!(
        run("syms x; assume(x > 0); assume(x, 'clear'); y = simplify(sqrt(x^2))").unwrap(),
        "y =\n    abs(x)\n"
    );
    assert_eq!(
        run("syms x; assume(x > 0); syms x clear; y = simplify(sqrt(x^2))").unwrap(),
        "y =\n    abs(x)\n"
    );
    // What is assumed still holds until then, and syms x positive sets it afresh.
    assert_eq!(
        run("syms x; assume(x > 0); y = simplify(sqrt(x^2))").unwrap(),
        "y =\n    x\n"
    );
    assert_eq!(
        run("syms x; assume(x < 0); syms x positive; y = simplify(sqrt(x^2))").unwrap(),
        "y =\n    x\n"
    );
}

#[test]
fn nan_is_neither_true_nor_false() {
    // MATLAB: "NaN's cannot be converted to logicals" for if, while, ~, &, |, && and ||.
    for src in [
        "if NaN, x = 1; end",
        "while NaN, x = 1; end",
        "x = ~NaN",
        "x = NaN && 1",
        "x = 1 && NaN",
        "x = 0 || NaN",
        "x = [1 NaN] & 1",
        "x = 1 | [0 NaN]",
        "if [1 NaN], x = 1; end",
    ] {
        fails_with(src, "NaN");
    }
    // Short-circuiting never looks at what it skips, as in MATLAB.
    assert_eq!(numbers("x = 0 && NaN"), [0.0]);
    assert_eq!(numbers("x = 1 || NaN"), [1.0]);
    // Other values as before: nonzero true, empty false.
    assert_eq!(numbers("if [1 2], x = 1; else, x = 2; end; x"), [1.0]);
    assert_eq!(numbers("if [], x = 1; else, x = 2; end; x"), [2.0]);
    assert_eq!(numbers("x = ~[0 3 Inf]"), [1.0, 0.0, 0.0]);
}

#[test]
fn ishomog_and_isrot_test_the_shape_and_with_check_the_contents() {
    // The Toolbox's ishomog(T) tests the size alone; ishomog(T, 'check') also the rotation
    // (‖RᵀR − I‖ and |det R − 1| within 10 eps) and the bottom row [0 0 0 1]. Likewise isrot,
    // isrot2 and ishomog2.
    let bad_row = "T = [rotx(0.3) [1;2;3]; 1 0 0 1];";
    assert_eq!(numbers(&format!("{bad_row} x = ishomog(T)")), [1.0]);
    assert_eq!(
        numbers(&format!("{bad_row} x = ishomog(T, 'check')")),
        [0.0]
    );
    assert_eq!(
        numbers("x = ishomog(transl(1, 2, 3) * trotx(0.4), 'check')"),
        [1.0]
    );
    assert_eq!(numbers("x = ishomog(ones(4))"), [1.0]);
    assert_eq!(numbers("x = ishomog(ones(4), 'check')"), [0.0]);
    assert_eq!(numbers("x = ishomog(eye(3))"), [0.0]);
    assert_eq!(numbers("x = isrot(ones(3))"), [1.0]);
    assert_eq!(numbers("x = isrot(ones(3), 'check')"), [0.0]);
    assert_eq!(numbers("x = isrot(rotz(2), 'check')"), [1.0]);
    // A reflection is orthonormal but has det −1.
    assert_eq!(numbers("x = isrot(diag([1 1 -1]), 'check')"), [0.0]);
    assert_eq!(numbers("x = isrot2(rot2(1), 'check')"), [1.0]);
    assert_eq!(numbers("x = isrot2(2 * rot2(1), 'check')"), [0.0]);
    assert_eq!(numbers("x = ishomog2(trot2(1), 'check')"), [1.0]);
    assert_eq!(
        numbers("T = trot2(1); T(3, 1) = 1e-3; x = [ishomog2(T) ishomog2(T, 'check')]"),
        [1.0, 0.0]
    );
    // 1e-13 off orthonormal is past 10 eps.
    assert_eq!(
        numbers("R = rotx(0.3); R(1, 1) = R(1, 1) + 1e-13; x = [isrot(R) isrot(R, 'check')]"),
        [1.0, 0.0]
    );
    fails_with("x = isrot(eye(3), 'verify')", "unknown option");
}

#[test]
fn norms_of_huge_and_tiny_vectors_neither_overflow_nor_underflow() {
    // The direction of [1e308 1e308 0 0] is that of [1 1 0 0].
    let h = 0.5f64.sqrt();
    for (src, want) in [
        (
            "q = UnitQuaternion([1e308 1e308 0 0]); x = q.double",
            [h, h, 0.0, 0.0],
        ),
        (
            "q = UnitQuaternion([1e-310 -1e-310 0 0]); x = q.double",
            [h, -h, 0.0, 0.0],
        ),
    ] {
        let got = numbers(src);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-4, "{src}: {got:?}");
        }
    }
    let want = numbers("x = angvec2r(1, [1 1 0])");
    for v in ["[1e308 1e308 0]", "[1e-310 1e-310 0]", "[1e200 1e200 0]"] {
        let got = numbers(&format!("x = angvec2r(1, {v})"));
        assert_eq!(got.len(), 9);
        for (g, w) in got.iter().zip(&want) {
            assert!((g - w).abs() < 1e-4, "{v}: {got:?}");
        }
    }
    fails_with("q = UnitQuaternion([0 0 0 0])", "zero norm");
    // In the typed API too, to full precision, against the rotation about [1 1 0].
    use pose_runtime::types::{UnitQuaternion, SO3};
    let q = UnitQuaternion::new([1e308, 1e308, 0.0, 0.0]).unwrap();
    assert!((q.as_array()[0] - h).abs() < 1e-15 && (q.as_array()[1] - h).abs() < 1e-15);
    let r = SO3::<f64>::angvec(1.0, [1e-300, 1e-300, 0.0]).unwrap();
    let s = SO3::angvec(1.0, [1.0, 1.0, 0.0]).unwrap();
    for (a, b) in r.as_array().iter().zip(s.as_array()) {
        assert!((a - b).abs() < 1e-15, "{r:?} {s:?}");
    }
}

#[test]
fn a_function_or_a_parameter_named_twice_is_refused() {
    // MATLAB: "Function 'f' has already been declared within this scope", and a name may be
    // an input, or an output, only once.
    fails_with(
        "x = f(1)\nfunction y = f(a)\ny = 1;\nend\nfunction y = f(a)\ny = 2;\nend\n",
        "the function 'f' is defined twice",
    );
    fails_with(
        "x = f(1, 2)\nfunction y = f(a, a)\ny = a;\nend\n",
        "the input 'a' is named twice",
    );
    fails_with(
        "x = f(1)\nfunction [y, y] = f(a)\ny = a;\nend\n",
        "the output 'y' is named twice",
    );
    // Ignored inputs may repeat; an input may also be an output.
    assert_eq!(
        numbers("x = f(1, 2)\nfunction y = f(~, ~)\ny = 3;\nend\n"),
        [3.0]
    );
    assert_eq!(
        numbers("x = f(4)\nfunction a = f(a)\na = a + 1;\nend\n"),
        [5.0]
    );
}

#[test]
fn tr2angvec_gives_degrees_when_asked() {
    // The Toolbox's tr2angvec(R, 'deg'): "the angle in degrees".
    assert_eq!(
        run("tr2angvec(rotx(0.5), 'deg')").unwrap(),
        format!(
            "Rotation: {:.6} deg x [1.000000 0.000000 0.000000]\n",
            0.5f64.to_degrees()
        )
    );
    // The value itself, printed to 15 digits.
    let got = numbers("[th, v] = tr2angvec(roty(-1.2), 'deg'); x = sprintf('%.15g', th)");
    assert!((got[0] - 1.2f64.to_degrees()).abs() < 1e-12, "{got:?}");
    let got = numbers("[th, v] = tr2angvec(roty(-1.2)); x = sprintf('%.15g', th)");
    assert!((got[0] - 1.2).abs() < 1e-12, "{got:?}");
}

#[test]
fn readmatrix_keeps_empty_fields_and_bounds_what_it_reads() {
    // MATLAB's readmatrix: an empty field between delimiters is NaN, so no column shifts;
    // runs of spaces separate as one.
    let dir = std::env::temp_dir().join(format!("pose-hostile2-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("empty.csv");
    std::fs::write(&csv, "1,,3\n,5,6\n7,8,\n").unwrap();
    let got = numbers(&format!("x = readmatrix('{}')", csv.display()));
    let nan = f64::NAN;
    let want = [1.0, nan, 3.0, nan, 5.0, 6.0, 7.0, 8.0, nan];
    assert_eq!(got.len(), 9);
    for (g, w) in got.iter().zip(want) {
        assert!(g == &w || (g.is_nan() && w.is_nan()), "{got:?}");
    }
    let ws = dir.join("spaces.csv");
    std::fs::write(&ws, "1 2   3\n  4\t5\t6\n").unwrap();
    assert_eq!(
        numbers(&format!("x = readmatrix('{}')", ws.display())),
        [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    );
    // A device with no end is read up to the limit, then refused.
    let t = std::time::Instant::now();
    fails_with("x = readmatrix('/dev/zero')", "more than");
    assert!(t.elapsed() < std::time::Duration::from_secs(20));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_symbolic_division_checks_shapes_before_inverting_and_bounds_the_expansion() {
    // MATLAB: A/B needs as many columns in A as B has, B square; the inverse is not begun
    // where they do not fit (it took a second for eye(99)).
    let t = std::time::Instant::now();
    fails_with(
        "syms theta; S = rot2(theta); x = S/(-eye(99))",
        "shapes 2x2 and 99x99 do not fit",
    );
    fails_with(
        "syms theta; S = rot2(theta); x = S\\ones(3, 1)",
        "do not fit",
    );
    assert!(
        t.elapsed() < std::time::Duration::from_millis(500),
        "{:?}",
        t.elapsed()
    );
    // A general symbolic matrix past 8x8 has n! terms: an error naming the limit.
    fails_with("syms a; M = a*ones(9) + eye(9); x = det(M)", "at most 8x8");
    fails_with("syms a; M = a*ones(9) + eye(9); x = [1:9]/M", "at most 8x8");
    // What fits still works: [1 2]/R = [1 2] Rᵀ for a rotation.
    assert_eq!(
        run("syms theta; S = rot2(theta); x = [1 2]/S").unwrap(),
        "x =\n [ cos(theta) - 2*sin(theta), 2*cos(theta) + sin(theta)]\n"
    );
}

#[test]
fn strings_commas_and_braces_mean_what_matlab_says() {
    // MATLAB: a char row vector is 1xN ('' is 0x0); class 'char'.
    assert_eq!(numbers("x = numel('abc')"), [3.0]);
    assert_eq!(numbers("x = length('abcd')"), [4.0]);
    assert_eq!(numbers("x = size('abc')"), [1.0, 3.0]);
    assert_eq!(numbers("x = size('')"), [0.0, 0.0]);
    assert_eq!(numbers("[r, c] = size('abcd'); x = [r c]"), [1.0, 4.0]);
    assert_eq!(numbers("[r, c] = size(ones(2, 3)); x = [r c]"), [2.0, 3.0]);
    assert_eq!(run("x = class('abc')").unwrap(), "x =\n    'char'\n");
    // [1,,2] is a parse error in MATLAB, not [1 2]; a trailing comma is allowed.
    fails_with("x = [1,,2]", "expected a value before ','");
    fails_with("x = [,1]", "expected a value before ','");
    fails_with("x = [1;,2]", "expected a value before ','");
    assert_eq!(numbers("x = [1,2,]"), [1.0, 2.0]);
    // {1, 2} is a cell array in MATLAB, which pose does not have: an error, not [1 2].
    fails_with("x = {1, 2}", "cell arrays");
}

#[test]
fn control_characters_in_titles_leave_the_figure_well_formed() {
    // XML 1.0 allows no control character but tab, line feed and carriage return, nor
    // U+FFFE/U+FFFF, even escaped: each becomes U+FFFD.
    let dir = std::env::temp_dir().join(format!("pose-hostile2-svg-{}", std::process::id()));
    let mut s = Session::with_plot_dir(dir.clone());
    s.run("plot([1 2], [3 4]); title('a\u{1}b\u{b}c\u{fffe}<&>'); xlabel('\u{0}q')")
        .unwrap();
    let svg = std::fs::read_to_string(dir.join("figure1.svg")).unwrap();
    for c in svg.chars() {
        let ok = ((c as u32) >= 0x20 || matches!(c, '\t' | '\n' | '\r'))
            && c != '\u{fffe}'
            && c != '\u{ffff}';
        assert!(ok, "{:?} in the figure", c);
    }
    assert!(
        svg.contains("a\u{fffd}b\u{fffd}c\u{fffd}&lt;&amp;&gt;"),
        "{svg}"
    );
    assert!(svg.contains("\u{fffd}q"), "{svg}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn taylor_refuses_what_is_not_analytic_and_takes_the_limit_where_it_is() {
    // MATLAB's taylor: the Taylor polynomial exists only where f is analytic; sin(x)/x has a
    // removable singularity at 0, whose series is 1 - x^2/6 + x^4/120.
    for (f, phrase) in [
        ("abs(x)", "abs is not analytic"),
        ("max(x, 0)", "max is not analytic"),
        ("1/x", "pole"),
        ("sqrt(x)", "sqrt is not analytic"),
        ("sign(x)", "sign is not analytic"),
    ] {
        fails_with(&format!("syms x; y = taylor({f}, x)"), phrase);
    }
    assert_eq!(
        run("syms x; y = taylor(sin(x)/x, x)").unwrap(),
        "y =\n    x^4/120 + 1 - x^2/6\n"
    );
    assert_eq!(
        run("syms x; y = taylor(abs(x - 2), x, 'Order', 3)").unwrap(),
        "y =\n    2 - x\n"
    );
    // Exact numbers after 'Order', as pose simplify makes every number.
    assert_eq!(
        run("syms x; y = taylor(cos(x), x, 'Order', sym(4))").unwrap(),
        "y =\n    1 - x^2/2\n"
    );
}

#[test]
fn exact_numbers_past_two_to_the_63_print_every_factor() {
    // Exact integers and fractions up to 38 digits fold; past that a product of numbers stays
    // a product, every factor printed (one was dropped: 4294967296*4294967297 printed
    // 4294967296).
    assert_eq!(
        run("x = char(sym(4294967296)*sym(4294967297))").unwrap(),
        "x =\n    '18446744078004518912'\n"
    );
    assert_eq!(
        run("x = char(sym(123456789)^3)").unwrap(),
        "x =\n    '1881676371789154860897069'\n"
    );
    // A 16-digit decimal next to a symbol is exact (it was called an Inf or NaN).
    assert_eq!(
        run("syms x; y = x + 0.0028942893050953804").unwrap(),
        "y =\n    x + 7235723262738451/2500000000000000000\n"
    );
    // Past 38 digits: each factor kept, in every printer, and the value right.
    let out = run("w = sym(10)^30 * sym(10)^31; c = char(w), l = latex(w), v = double(w)").unwrap();
    let (ten30, ten31) = (
        "1".to_string() + &"0".repeat(30),
        "1".to_string() + &"0".repeat(31),
    );
    assert!(out.contains(&format!("'{ten30}*{ten31}'")), "{out}");
    assert!(out.contains(&format!("'{ten30} \\cdot {ten31}'")), "{out}");
    assert!(out.contains("1.0000e+61"), "{out}");
    // A double beyond the exact numbers is an error that says so.
    fails_with("syms x; y = 10^40 * x", "beyond the exact numbers");
    fails_with(
        "syms x; y = [1 NaN] * x",
        "element (1, 2): NaN has no exact symbolic form",
    );
}

#[test]
fn symbolic_work_is_bounded_and_the_session_survives_it() {
    // Every symbolic operation draws on one budget a statement (the limits table): nested
    // subs, sin/cos chains forty deep and their printing, simplifying, expanding, LaTeX and
    // differentiation end in a value or an error naming the limit, quickly, and the
    // variables are as they were.
    let setup = "syms x; s = x; for i=1:40, s = sin(s) + cos(s); end";
    for (stmt, phrase) in [
        ("c = char(s);", "symbolic work passed its limit"),
        ("c = latex(s);", "symbolic work passed its limit"),
        ("c = expand(s);", "symbolic work passed its limit"),
        ("c = char(simplify(s));", "symbolic work passed its limit"),
        (
            "for i=1:30, s = subs(s, x, sin(s)); end",
            "nest more than 10000 deep",
        ),
    ] {
        let mut ses = session();
        ses.run(setup).unwrap();
        let t = std::time::Instant::now();
        let e = ses.run(stmt).expect_err(stmt);
        assert!(e.message.contains(phrase), "{stmt}: {e}");
        assert!(
            t.elapsed() < std::time::Duration::from_secs(10),
            "{stmt}: {:?}",
            t.elapsed()
        );
        // The session goes on with s as it was.
        ses.run("y = double(subs(s, x, 0.25));").unwrap();
    }
    // A series of an expression nested 8,192 deep (within the budget's depth) recursed past
    // the stack of the thread it ran on (found by the budget fuzz target: a segfault on its
    // 8 MB main thread; this test's thread has 2 MB): an error naming the depth.
    fails_with(
        "syms x; s = x; for i = 1:13, s = subs(s, x, sin(s)); end; c = taylor(s, x, 'Order', 3);",
        "nests 8192 deep, more than the 500",
    );
    // The code of an expression nested 8,192 deep writes its single-use values inline, and
    // formatting it recursed past the stack (a segfault in the budget fuzz target): the
    // code is printed unformatted instead. On a thread of a main thread's 8 MB, as the
    // fuzzer's: the walks of an expression this deep need more than a test thread's 2 MB
    // (the `pose` command runs statements on a larger stack).
    let r = std::thread::Builder::new()
        .stack_size(8 << 20)
        .spawn(|| {
            run(
                "syms x; s = subs(x, x, x + x); for i = 1:12, s = subs(s, x, sin(s)); end; \
                 c = rustcode(s);",
            )
        })
        .unwrap()
        .join()
        .unwrap();
    if let Err(m) = r {
        assert!(m.contains("limit"), "{m}");
    }
    // The subs loop ends (a value here) within the budget's time.
    let t = std::time::Instant::now();
    let r = run("syms x; s = x; for i=1:20, s = subs(s, x, x + s); end");
    assert!(
        t.elapsed() < std::time::Duration::from_secs(20),
        "{:?}",
        t.elapsed()
    );
    if let Err(m) = r {
        assert!(m.contains("limit"), "{m}");
    }
    // Inputs the budget fuzz target found, each once minutes of work the budget did not see:
    // the simplifier's interval bounds of its candidate angles walked a shared expression as
    // a tree; the normal form's atom depth did the same; and generating code for a sum of
    // thousands of terms counted every pair of operands (minutes, gigabytes), and a huge
    // power was lowered to that many factors. Each now ends
    // in a value or the limit's error within seconds.
    for script in [
        "syms x; s = x; for i = 1:4, s = s * s + x; end; for i = 1:3, s = atan2(s, x + 2); end; \
         for i = 1:3, s = subs(s, x, sin(s)); end; for i = 1:2, s = sin(s) + cos(s); end; \
         c = simplify(s);",
        "syms x; s = x; for i = 1:3, s = s * s + x; end; s = atan2(s, x + 2); \
         for i = 1:3, s = subs(s, x, x + s); end; for i = 1:3, s = sin(s) + cos(s); end; \
         c = simplify(s);",
        "syms x; s = x; for i = 1:8, s = subs(s, x, s^2); end; s = abs(s) - max(s, x); \
         s = subs(s, x, x + s); c = rustcode(s);",
        // A power of 2^27 lowered to that many copies of its base: gigabytes before the
        // budget saw it.
        "syms x; s = subs(x, x, x + x); for i = 1:9, s = subs(s, x, s^2); end; \
         s = subs(s, x, x + s); c = rustcode(s);",
        // The normal form's own work limit is per context, and a simplification makes many:
        // seconds of polynomial products the statement's budget did not see.
        "syms x; s = x; for i = 1:8, s = subs(s, x, s^2); end; \
         for i = 1:3, s = subs(s, x, sin(s)); end; s = subs(s, x, s^2); \
         for i = 1:4, s = subs(s, x, sin(s)); end; c = simplify(s);",
    ] {
        // As the budget fuzz target runs them, at a hundredth of the session's limit: work
        // the budget sees then stops in milliseconds.
        let mut ses = session();
        ses.set_symbolic_work_limit(100_000);
        let t = std::time::Instant::now();
        if let Err(e) = ses.run(script) {
            assert!(e.message.contains("limit"), "{script}: {e}");
        }
        assert!(
            t.elapsed() < std::time::Duration::from_secs(1),
            "{script}: {:?}",
            t.elapsed()
        );
    }
    // Small work is untouched: a simplification of a nested expression still happens.
    assert_eq!(
        run("syms x; y = simplify(sin(x)^2 + cos(x)^2)").unwrap(),
        "y =\n    1\n"
    );
}

#[test]
fn a_derivative_at_a_tie_prints_as_a_function_of_the_language() {
    // select(...) was printed, which the language does not have; MATLAB writes the same
    // case split as piecewise(cond, a, b), which now reads back.
    let out = run("syms x; d = diff(max(x, 1), x)").unwrap();
    assert_eq!(out, "d =\n    piecewise((x >= 1), 1, 0)\n");
    let back = run(
        "syms x; d = piecewise((x >= 1), 1, 0); v = [double(subs(d, x, 2)) double(subs(d, x, 0))]",
    );
    assert_eq!(back.unwrap(), "v =\n    1    0\n");
    assert_eq!(numbers("v = piecewise(0, 5, 6)"), [6.0]);
    fails_with("v = piecewise(NaN, 5, 6)", "NaN");
}
