//! The language of the `pose` command, statement by statement, as a MATLAB user expects it.

use pose::session::Session;

/// Runs a script in a fresh session and returns what it printed.
fn out(script: &str) -> String {
    let mut s = Session::with_plot_dir(std::env::temp_dir().join("pose-language"));
    s.run(script).unwrap_or_else(|e| panic!("{script}: {e}"));
    s.take_output()
}

#[test]
fn display_ans_and_semicolons() {
    assert_eq!(
        out("x = 2;\nx\n3 + x\nans * 2"),
        "x =\n    2\nans =\n    5\nans =\n    10\n"
    );
    assert_eq!(out("'text'"), "ans =\n    'text'\n");
    assert_eq!(out("x = 0.001234"), "x =\n    0.0012\n");
    assert_eq!(out("x = -0.0001234"), "x =\n   -1.2340e-04\n");
    assert_eq!(out("x = []"), "x =\n     []\n");
}

#[test]
fn matrices_concatenation_transpose_ranges() {
    assert_eq!(out("P = [3; 2];\n[P; 1]'"), "ans =\n    3    2    1\n");
    assert_eq!(
        out("[eye(2), [5; 6]]"),
        "ans =\n    1    0    5\n    0    1    6\n"
    );
    assert_eq!(
        out("r = 0:0.5:2"),
        "r =\n         0    0.5000    1.0000    1.5000    2.0000\n"
    );
    assert_eq!(out("numel(0:0.3:15)"), "ans =\n    51\n");
    assert_eq!(out("numel(5:-1:1)"), "ans =\n    5\n");
    assert_eq!(out("size(zeros(2, 3))"), "ans =\n    2    3\n");
    assert_eq!(
        out("ones(2) .* [1 2; 3 4] - 1"),
        "ans =\n    0    1\n    2    3\n"
    );
    assert_eq!(out("[1 2; 3 4] ^ 2"), "ans =\n     7    10\n    15    22\n");
}

#[test]
fn indexing_and_assignment() {
    assert_eq!(
        out("A = [1 2 3; 4 5 6];\nA(2, end)\nA(:, 2)'\nA(end)"),
        "ans =\n    6\nans =\n    2    5\nans =\n    6\n"
    );
    assert_eq!(
        out("A = eye(2);\nA(1, 2) = 7;\nA(3, 3) = 1"),
        "A =\n    1    7    0\n    0    1    0\n    0    0    1\n"
    );
    assert_eq!(out("v(3) = 2"), "v =\n    0    0    2\n");
    assert_eq!(
        out("a = [1 2 3];\na(end + 1) = 4"),
        "a =\n    1    2    3    4\n"
    );
    assert_eq!(
        out("B = eye(2);\nB(end, end + 1) = 5"),
        "B =\n    1    0    0\n    0    1    5\n"
    );
    assert_eq!(
        out("R = rotx(0.3);\nR(end, end - 1)"),
        "ans =\n    0.2955\n"
    );
}

/// Matrices are shared between the values that hold them and copied when one changes
/// (`session::Mat`): a change to a copy, or to a function's argument, leaves the original as it
/// was — MATLAB's value semantics.
#[test]
fn a_changed_copy_leaves_the_original() {
    assert_eq!(
        out(
            "A = [1 2; 3 4];\nB = A;\nB(1, 1) = 9;\nA\nB\nC = bump(A);\nA\nC\nA(2, 2) = -1;\nB\n\
             function y = bump(x)\n  x(1) = 100;\n  y = x;\nend\n"
        ),
        "A =\n    1    2\n    3    4\nB =\n    9    2\n    3    4\nA =\n    1    2\n    3    4\n\
         C =\n    100      2\n      3      4\nB =\n    9    2\n    3    4\n"
    );
    // A million points passed to a function and assigned are not copied: the same buffer.
    let mut s = Session::new();
    s.run("P = rand(3, 1e6); Q = P; n = size(P);").unwrap();
    let addr = |n: &str| match s.var(n) {
        Some(pose::session::Value::Num(m)) => m.as_ptr(),
        other => panic!("{n}: {other:?}"),
    };
    assert_eq!(addr("P"), addr("Q"));
}

#[test]
fn control_flow_and_comparisons() {
    assert_eq!(
        out("s = 0;\nfor k = 1:4\n  if k == 2\n    continue\n  elseif k > 3\n    break\n  end\n  s = s + k;\nend\ns"),
        "s =\n    4\n"
    );
    assert_eq!(
        out("n = 0;\nwhile n < 3\n n = n + 1;\nend\nn"),
        "n =\n    3\n"
    );
    assert_eq!(out("[1 2 3] >= 2"), "ans =\n    0    1    1\n");
    assert_eq!(out("x = 1 && 0 || 1"), "x =\n    1\n");
}

#[test]
fn printing_functions() {
    assert_eq!(out("disp(pi)"), "    3.1416\n");
    assert_eq!(out("disp('hello')"), "hello\n");
    assert_eq!(
        out("fprintf('%d items, %5.2f each, %g total, %s\\n', 3, 1.5, 4.5, 'ok')"),
        "3 items,  1.50 each, 4.5 total, ok\n"
    );
    assert_eq!(out("fprintf('%d ', [1 2 3]); fprintf('\\n')"), "1 2 3 \n");
    assert_eq!(
        out("s = sprintf('%e|%-4d|%04d', 12345.678, 7, 42)"),
        "s =\n    '1.234568e+04|7   |0042'\n"
    );
    assert_eq!(
        out("sprintf('%g %g %g', 0.0001, 1e-5, 123456789)"),
        "ans =\n    '0.0001 1e-05 1.23457e+08'\n"
    );
}

#[test]
fn multiple_returns_and_options() {
    assert_eq!(
        out("[th, w] = trlog(rotx(0.3));\nth\nw'"),
        "th =\n    0.3000\nans =\n    1    0    0\n"
    );
    assert_eq!(
        out("[~, v] = tr2angvec(rotz(0.5));\nround(v)"),
        "ans =\n    0    0    1\n"
    );
    assert_eq!(
        out("tr2rpy(rpy2r(10, 20, 30, 'deg'), 'deg')"),
        "ans =\n   10.0000   20.0000   30.0000\n"
    );
    assert_eq!(
        out("tr2rpy(rpy2r(0.1, 0.2, 0.3, 'xyz'), 'xyz')"),
        "ans =\n    0.1000    0.2000    0.3000\n"
    );
}

#[test]
fn anonymous_functions_capture_values() {
    assert_eq!(
        out("k = 2;\nf = @(x) k * x + 1;\nk = 10;\nf(3)"),
        "ans =\n    7\n"
    );
    assert_eq!(
        out("f = @(t) rotz(t);\ng = @(t) f(t) * f(t);\nnorm(g(0.25) - rotz(0.5)) < 1e-15"),
        "ans =\n    1\n"
    );
}

#[test]
fn symbols_and_numbers_together() {
    // A number used in a symbolic statement is exact; simplify of a number is the number.
    assert_eq!(
        out("syms a\nk = 2;\nsimplify(rot2(a) * rot2(k*a))"),
        "ans =\n [ cos(3*a), -sin(3*a)]\n [ sin(3*a),  cos(3*a)]\n"
    );
    assert_eq!(out("simplify(0.25)"), "ans =\n    0.2500\n");
    assert_eq!(
        out("syms t\nR = rot2(t);\ndisp(R)\ndisp(simplify(det(R)))"),
        " [ cos(t), -sin(t)]\n [ sin(t),  cos(t)]\n    1\n"
    );
    // A name bound to a number again is numeric again.
    assert_eq!(out("syms t\nx = t;\nx = 3;\nx * 2"), "ans =\n    6\n");
}

#[test]
fn objects_compose_and_convert() {
    assert_eq!(
        out("T = SE3(1, 2, 3) * SE3.Rx(pi/2);\nT.t'\nT.R(2, 3)"),
        "ans =\n    1    2    3\nans =\n   -1\n"
    );
    assert_eq!(
        out("a = SO3.rpy(0.1, 0.2, 0.3);\na.torpy()"),
        "ans =\n    0.1000    0.2000    0.3000\n"
    );
    assert_eq!(
        out("q = UnitQuaternion(SO3.Rz(pi/2)) * UnitQuaternion.Rx(0)"),
        "q =\n0.70711 < 0, 0, 0.70711 >\n"
    );
    assert_eq!(
        out("q = UnitQuaternion.Rz(pi);\nq.interp(UnitQuaternion(), 0.5)"),
        "ans =\n0.70711 < 0, 0, 0.70711 >\n"
    );
    assert_eq!(
        out("L = Plucker([0 0 1], [1 0 1]);\nL.point'\nL.distance(Plucker([0 0 0], [0 1 0]))"),
        "ans =\n    0    0    1\nans =\n    1\n"
    );
    assert_eq!(
        out("tw = Twist('R', [1 2]) * Twist('R', [1 2]);\nfprintf('%.12f', tw.theta)"),
        "2.000000000000"
    );
    assert_eq!(
        out("T = SE3.exp([1 0 0 0 0 0]);\nT.t'"),
        "ans =\n    1    0    0\n"
    );
    assert_eq!(
        out("s = SE2(1, 2, pi/2);\ns * [1; 0]"),
        "ans =\n    1\n    3\n"
    );
}

#[test]
fn about_names_the_rust_type() {
    assert_eq!(
        out("x = eye(3);\nabout x"),
        "x [nalgebra::DMatrix<f64>] : 3x3 (72 bytes)\n"
    );
    let a = out("q = UnitQuaternion();\nabout q");
    assert!(
        a.starts_with("q [pose_runtime::types::UnitQuaternion")
            && a.ends_with(" : 1x1 (32 bytes)\n"),
        "{a}"
    );
}

#[test]
fn eig_gives_complex_values_that_index_and_convert() {
    assert_eq!(
        out("[x, e] = eig(rotz(0.3));\ntheta = angle(e(1,1))\nabs(e(2,2))\nreal(e(3,3))\nx(:, 3)'"),
        "theta =\n    0.3000\nans =\n    1\nans =\n    1\nans =\n  0.0000 + 0.0000i  0.0000 + 0.0000i  1.0000 + 0.0000i\n"
    );
    assert_eq!(
        out("eig([2 0; 0 3])"),
        "ans =\n  2.0000 + 0.0000i\n  3.0000 + 0.0000i\n"
    );
    assert_eq!(
        out("imag(conj(eig([0 -1; 1 0])))'"),
        "ans =\n    -1     1\n"
    );
}

#[test]
fn local_functions_in_a_script() {
    let script = "[a, b] = two(3);\nfprintf('%g %g %g\\n', a, b, fact(5));\nfprintf('%d %d\\n', count(), count(1, 2));\nsyms t\ng = two(t)\nfunction [x, y] = two(v)\n  x = v * 2;\n  y = v + 1;\nend\nfunction r = fact(n)\n  if n <= 1\n    r = 1;\n    return\n  end\n  r = n * fact(n - 1);\nend\nfunction n = count(p, q)\n  n = nargin;\nend\n";
    assert_eq!(out(script), "6 4 120\n0 2\ng =\n    2*t\n");
    // MATLAB's other style: no `end`, each function runs to the next.
    assert_eq!(
        out("disp(sq(4))\nfunction y = sq(x)\n y = x^2;\nfunction z = unused(x)\n z = x;\n"),
        "    16\n"
    );
    // A variable of the caller is not seen inside; a function's own are not left behind.
    let mut s = Session::new();
    let e = s
        .run("k = 5;\ny = f(1)\nfunction y = f(x)\n y = x + k;\nend")
        .unwrap_err();
    assert!(e.message.contains("'k'"), "{e}");
    assert!(s
        .run("z = g(2);\nfunction y = g(x)\n w = x;\n y = w;\nend")
        .is_ok());
    assert!(s.var("w").is_none());
}

#[test]
fn bad_function_calls_are_positioned_errors() {
    let mut s = Session::new();
    let cases = [
        (
            "y = f(1, 2)\nfunction y = f(x)\n y = x;\nend",
            "takes at most 1 input",
        ),
        (
            "[a, b] = f(1)\nfunction y = f(x)\n y = x;\nend",
            "gives 1 outputs, not 2",
        ),
        (
            "y = f(1)\nfunction y = f(x)\n z = x;\nend",
            "'y' was never assigned",
        ),
        (
            "y = f(1)\nfunction y = f(x)\n y = f(x);\nend",
            "called itself more than 64 deep",
        ),
        ("function = f(x)\nend", "the function's name"),
    ];
    for (src, want) in cases {
        let e = s.run(src).unwrap_err();
        assert!(e.message.contains(want), "{src}: {e}");
        assert!(e.line >= 1 && e.col >= 1);
    }
    // `return` at the top level ends the script.
    let mut s = Session::new();
    s.run("x = 1;\nreturn\nx = 2;").unwrap();
    assert!(s.stopped());
    assert_eq!(s.take_output(), "");
}

#[test]
fn help_prints_a_functions_documentation() {
    let h = out("help tr2rpy");
    assert!(h.contains("rpy = tr2rpy(R)"), "{h}");
    assert!(
        h.contains("Options: 'deg', 'rad', 'zyx', 'xyz', 'yxz'"),
        "{h}"
    );
    assert!(h.contains("Eq. 2.15"), "{h}");
    let all = out("help");
    for name in [
        "rot2",
        "tr2rpy",
        "subs",
        "jacobian",
        "trplot",
        "UnitQuaternion",
    ] {
        assert!(
            all.contains(&format!("   {name} ")),
            "{name} missing from help"
        );
    }
}

#[test]
fn objects_compose_and_act_as_nalgebra_multiplies() {
    use nalgebra::{Matrix4, Vector4};
    let mut s = Session::new();
    s.run("A = SE3.rpy(0.1, 0.2, 0.3) * SE3(1, 2, 3);\nB = SE3.Rx(-0.7) * SE3(0.5, 0, -1);\nC = A * B / A;\nM = C.T;\nMa = A.T; Mb = B.T;\np = C * [1; 2; 3];\nh = C * [1; 2; 3; 2];\nabout C").unwrap();
    let get = |n: &str| match s.var(n) {
        Some(pose::session::Value::Num(m)) => (**m).clone(),
        other => panic!("{n}: {other:?}"),
    };
    let m4 = |n: &str| {
        let m = get(n);
        Matrix4::from_fn(|i, j| m[(i, j)])
    };
    let (a, b) = (m4("Ma"), m4("Mb"));
    let c = a * b * a.try_inverse().unwrap();
    assert!((m4("M") - c).abs().max() < 1e-14);
    let p = c * Vector4::new(1.0, 2.0, 3.0, 1.0);
    let h = c * Vector4::new(1.0, 2.0, 3.0, 2.0);
    let (gp, gh) = (get("p"), get("h"));
    for i in 0..3 {
        assert!((gp[i] - p[i]).abs() < 1e-14 && (gh[i] - h[i]).abs() < 1e-14);
    }
    assert_eq!(gh[3], 2.0);
    // The session holds the typed API's value.
    assert!(s
        .take_output()
        .contains("C [pose_runtime::types::SE3] : 1x1 (96 bytes)"));
}

#[test]
fn block_comments_quaternion_signs_and_points_on_lines() {
    // %{ … %} alone on their lines comment out what is between, nested too.
    assert_eq!(
        out("x = 1;\n%{\nx = 2;\n  %{\n  x = 3;\n  %}\n%}\ny = x"),
        "y =\n    1\n"
    );
    // A quaternion given with s < 0 keeps its sign (the Toolbox's); from a matrix s >= 0.
    let q = out("q = UnitQuaternion([-2 0 0 0]); fprintf('%g %g\\n', q.s, UnitQuaternion(q.R).s)");
    assert_eq!(q, "-1 1\n");
    // L.point(λ): λ along the unit direction from the point nearest the origin.
    let p = out("L = Plucker([1 1 0], [1 1 4]); disp(L.point([0 2])')");
    assert_eq!(p, "     1     1     0\n     1     1    -2\n");
}

#[test]
fn reductions_along_a_dimension_and_elementwise_extrema() {
    // MATLAB: sum(A, 2) a column of row sums, sum(A, 1) the column sums (also of a row),
    // a dimension past the matrix's each element itself; max(A, [], dim); max(a, b)
    // elementwise with scalar expansion, a number winning over NaN.
    assert_eq!(out("sum([1 2; 3 4], 2)"), "ans =\n    3\n    7\n");
    assert_eq!(out("sum([1 2; 3 4], 1)"), "ans =\n    4    6\n");
    assert_eq!(out("sum([1 2 3], 1)"), "ans =\n    1    2    3\n");
    assert_eq!(
        out("mean([1 2; 3 5], 2)"),
        "ans =\n    1.5000\n    4.0000\n"
    );
    assert_eq!(out("prod([1 2; 3 4], 2)'"), "ans =\n     2    12\n");
    assert_eq!(
        out("prod([1 2; 3 4], 3)"),
        "ans =\n    1    2\n    3    4\n"
    );
    assert_eq!(out("max([1 7; 3 4], [], 2)'"), "ans =\n    7    4\n");
    assert_eq!(out("min([1 7; 3 4], [], 1)"), "ans =\n    1    4\n");
    assert_eq!(
        out("max([1 5; 2 0], [3 2; 1 1])"),
        "ans =\n    3    5\n    2    1\n"
    );
    assert_eq!(out("min([1 NaN 3], 2)"), "ans =\n    1    2    2\n");
    assert_eq!(out("max(4, [1 5])"), "ans =\n    4    5\n");
    let mut s = Session::new();
    for (line, want) in [
        (
            "max([1 2], [1 2 3])",
            "max: shapes 1x2 and 1x3 do not match",
        ),
        (
            "sum([1 2], 0)",
            "the dimension must be a positive whole number, not 0",
        ),
        (
            "mean([1 2], 1.5)",
            "the dimension must be a positive whole number, not 1.5",
        ),
        (
            "max([1 2], 3, 2)",
            "max(A, [], dim): the second argument must be []",
        ),
        ("sum([1 2], 1, 2)", "sum takes 1 or 2 arguments, got 3"),
    ] {
        let e = s.run(line).unwrap_err();
        assert!(e.message.contains(want), "{line}: {e}");
    }
}

#[test]
fn inf_and_nan_make_matrices_and_print_as_matlab() {
    assert_eq!(out("Inf"), "ans =\n    Inf\n");
    assert_eq!(out("size(Inf(2, 3))"), "ans =\n    2    3\n");
    assert_eq!(out("nan(2) == nan(2)"), "ans =\n    0    0\n    0    0\n");
    assert_eq!(
        out("[1 Inf; -Inf 2]"),
        "ans =\n     1   Inf\n  -Inf     2\n"
    );
    assert_eq!(out("[0.5 NaN]"), "ans =\n    0.5000       NaN\n");
}

#[test]
fn array_functions_behave_as_matlabs() {
    // Each expectation is MATLAB's documented result for the same call.
    let cases: &[(&str, &str)] = &[
        ("isnan([1 NaN Inf])", "ans =\n    0    1    0\n"),
        ("isinf([1 NaN -Inf])", "ans =\n    0    0    1\n"),
        ("isfinite([1 NaN -Inf])", "ans =\n    1    0    0\n"),
        (
            "[isempty([]) isempty(zeros(0, 3)) isempty('') isempty(3)]",
            "ans =\n    1    1    1    0\n",
        ),
        (
            "[any([0 0 NaN]) all([1 NaN]) any([]) all([])]",
            "ans =\n    0    1    0    1\n",
        ),
        ("any([0 1; 0 0])", "ans =\n    0    1\n"),
        ("all([1 1; 0 1], 2)'", "ans =\n    1    0\n"),
        ("median([3 1 2 10])", "ans =\n    2.5000\n"),
        ("median([3 1; 2 5; 9 0])", "ans =\n    3    1\n"),
        ("median([1 NaN 3])", "ans =\n    NaN\n"),
        ("var([1 2; 3 5])", "ans =\n    2.0000    4.5000\n"),
        ("std([2 4 4 4 5 5 7 9], 1)", "ans =\n    2\n"),
        ("var([2 4 4 4 5 5 7 9], 0) * 7", "ans =\n    32\n"),
        ("std([1 3; 5 7], 0, 2)'", "ans =\n    1.4142    1.4142\n"),
        ("std(5)", "ans =\n    0\n"),
        ("cumsum([1 2; 3 4])", "ans =\n    1    2\n    4    6\n"),
        ("cumsum([1 2 3])", "ans =\n    1    3    6\n"),
        ("cumsum([1 2; 3 4], 2)", "ans =\n    1    3\n    3    7\n"),
        ("cumprod([1 2 3 4])", "ans =\n     1     2     6    24\n"),
        ("sort([3 1 2])", "ans =\n    1    2    3\n"),
        ("sort([0 NaN -Inf 2], 'descend')", "ans =\n   NaN     2     0  -Inf\n"),
        ("rng(3); x = rand(1, 5000); x(7) = NaN; s = sort(x, 'descend'); [t, i] = sort(x, 'descend'); isequaln = @(a, b) all(a == b | (isnan(a) & isnan(b))); [isequaln(s, t) isequaln(x(i), t) isnan(s(1))]", "ans =\n    1    1    1\n"),
        ("sort([3 NaN 1 2])", "ans =\n    1    2    3  NaN\n"),
        (
            "sort([3 1; 1 0; 2 5])",
            "ans =\n    1    0\n    2    1\n    3    5\n",
        ),
        (
            "sort([3 1 2; 0 5 4], 2, 'descend')",
            "ans =\n    3    2    1\n    5    4    0\n",
        ),
        (
            "[B, I] = sort([3 1 NaN 2], 'descend')",
            "B =\n  NaN    3    2    1\nI =\n    3    1    4    2\n",
        ),
        (
            "[B, I] = sort([3 1; 1 0; 2 5]); I",
            "I =\n    2    2\n    3    1\n    1    3\n",
        ),
        (
            "[B, I] = sort([3 1 2; 0 5 4], 2); I",
            "I =\n    2    3    1\n    1    3    2\n",
        ),
        ("[B, I] = sort([2 1 2 1]); I", "I =\n    2    4    1    3\n"),
        ("find([0 3 0 5])", "ans =\n    2    4\n"),
        ("find([0; 3; 0; 5])'", "ans =\n    2    4\n"),
        ("find([0 1; 1 1], 2)'", "ans =\n    2    3\n"),
        ("size(find([0 0]))", "ans =\n    1    0\n"),
        (
            "[r, c] = find([0 1; 1 1]); [r c]",
            "ans =\n    2    1\n    1    2\n    2    2\n",
        ),
        ("[r, c, v] = find([0 7; 8 0]); v'", "ans =\n    8    7\n"),
        ("[m, i] = max([1 5 5 2])", "m =\n    5\ni =\n    2\n"),
        (
            "[m, i] = min([4 2; 1 3], [], 2); [m i]",
            "ans =\n    2    2\n    1    1\n",
        ),
        ("[m, i] = max([NaN 1 NaN])", "m =\n    1\ni =\n    2\n"),
        ("max([NaN NaN])", "ans =\n    NaN\n"),
        ("vecnorm([3 4])", "ans =\n    5\n"),
        ("vecnorm([3 0; 4 2])", "ans =\n    5    2\n"),
        ("vecnorm([3 4; 4 3], 1, 2)'", "ans =\n    7    7\n"),
        ("vecnorm([3 -4], Inf)", "ans =\n    4\n"),
        (
            "reshape(1:6, 2, 3)",
            "ans =\n    1    3    5\n    2    4    6\n",
        ),
        (
            "reshape(1:6, [], 2)'",
            "ans =\n    1    2    3\n    4    5    6\n",
        ),
        ("size(reshape(1:6, [3 2]))", "ans =\n    3    2\n"),
        (
            "repmat([1 2], 2, 2)",
            "ans =\n    1    2    1    2\n    1    2    1    2\n",
        ),
        (
            "repmat([1; 2], [1 3])",
            "ans =\n    1    1    1\n    2    2    2\n",
        ),
        ("repmat(7, 2)", "ans =\n    7    7\n    7    7\n"),
        ("fliplr([1 2 3])", "ans =\n    3    2    1\n"),
        (
            "[isequal([1 2], [1 2]) isequal([1 2], [1 2], [1 3]) isequal([1 2], [1; 2])]",
            "ans =\n    1    0    0\n",
        ),
        (
            "[isequal(NaN, NaN) isequal('ab', 'ab') isequal(rotx(0.1), rotx(0.1))]",
            "ans =\n    0    1    1\n",
        ),
        ("flipud([1 2; 3 4])", "ans =\n    3    4\n    1    2\n"),
    ];
    for (script, want) in cases {
        assert_eq!(out(script), *want, "{script}");
    }
    let mut s = Session::new();
    for (line, want) in [
        (
            "reshape(1:6, 4, 2)",
            "reshape: 6 elements cannot make a 4x2 matrix",
        ),
        (
            "reshape(1:6, [], 4)",
            "reshape: 6 elements cannot be split into 4 parts",
        ),
        ("repmat([1 2], 1e4, 1e4)", "limit"),
        ("repmat([1 2], -1, 2)", "a size must be a whole number"),
        (
            "reshape(1:6, [2 3], 1)",
            "reshape: a size must be one number",
        ),
        (
            "vecnorm([1 2], 0)",
            "vecnorm: the norm's p must be positive",
        ),
        ("std([1 2], 2)", "std(A, w): w must be 0 (n - 1) or 1 (n)"),
        (
            "max([1 2], [], 0)",
            "the dimension must be a positive whole number, not 0",
        ),
        ("find([1 2], -1)", "find: the count must be a whole number"),
        ("sort([1 2], 'sideways')", "unknown option 'sideways'"),
        ("isnan(1, 2)", "isnan takes 1 argument, got 2"),
    ] {
        let e = s.run(line).unwrap_err();
        assert!(e.message.contains(want), "{line}: {e}");
    }
}

#[test]
fn implicit_expansion_stretches_dimensions_of_one() {
    // MATLAB (R2016b on): a dimension of 1 stretches to the other operand's.
    assert_eq!(
        out("[1 2; 3 4] - [1; 2]"),
        "ans =\n    0    1\n    1    2\n"
    );
    assert_eq!(
        out("[1 2; 3 4] .* [10 100]"),
        "ans =\n     10    200\n     30    400\n"
    );
    assert_eq!(
        out("[1; 2] + [10 20 30]"),
        "ans =\n    11    21    31\n    12    22    32\n"
    );
    assert_eq!(
        out("[1 2; 3 4] >= [2 2]"),
        "ans =\n    0    1\n    1    1\n"
    );
    assert_eq!(
        out("max([1 5; 2 0], [3; 1])"),
        "ans =\n    3    5\n    2    1\n"
    );
    assert_eq!(
        out("size(zeros(0, 1) + zeros(1, 3))"),
        "ans =\n    0    3\n"
    );
    // Centring a point set on its centroid.
    assert_eq!(
        out("P = [1 2 3; 4 6 8]; Q = P - mean(P, 2)"),
        "Q =\n    -1     0     1\n    -2     0     2\n"
    );
    let mut s = Session::new();
    for line in [
        "[1 2 3] - [1 2]",
        "[1 2; 3 4] + [1 2 3]",
        "zeros(0, 2) + [1; 2]",
    ] {
        let e = s.run(line).unwrap_err();
        assert!(e.message.contains("do not match"), "{line}: {e}");
    }
}

#[test]
fn logical_values_index_as_masks() {
    // MATLAB: comparisons, ~, &, |, isnan, any/all, true/false and logical() give logical
    // values, which index by where they are true; numbers index by position.
    let cases: &[(&str, &str)] = &[
        ("class(1 == 1)", "ans =\n    'logical'\n"),
        ("class(~[1 0 2])", "ans =\n    'logical'\n"),
        ("class([1 2] & [0 1])", "ans =\n    'logical'\n"),
        ("class(isnan(1))", "ans =\n    'logical'\n"),
        ("class(any([1 0]))", "ans =\n    'logical'\n"),
        ("class(true(2))", "ans =\n    'logical'\n"),
        ("class(1 && 0)", "ans =\n    'logical'\n"),
        ("class(isrot(eye(3)))", "ans =\n    'logical'\n"),
        ("x = [4 5]; x([1 && 1, 0 || 0])", "ans =\n    4\n"),
        ("class([true false])", "ans =\n    'logical'\n"),
        ("class([true 2])", "ans =\n    'double'\n"),
        ("class((1 == 1) + 1)", "ans =\n    'double'\n"),
        ("class(logical([2 0]))", "ans =\n    'logical'\n"),
        ("logical([2 0 -1])", "ans =\n    1    0    1\n"),
        (
            "P = [1 2 3 4; 5 6 7 8]; P(:, P(1, :) > 2)",
            "ans =\n    3    4\n    7    8\n",
        ),
        ("x = [5 6 7]; x([true false true])", "ans =\n    5    7\n"),
        ("x = 1:5; x(logical([1 0 1]))", "ans =\n    1    3\n"),
        ("A = [1 2; 3 4]; A(A > 1)'", "ans =\n    3    2    4\n"),
        ("x = 1:4; m = x > 2; x(m')", "ans =\n    3    4\n"),
        (
            "x = 1:4; m = x > 2; y = m(2:end); x(y)",
            "ans =\n    2    3\n",
        ),
        ("x = [1 NaN 3]; x(~isnan(x))", "ans =\n    1    3\n"),
        ("x = [5 6 7]; x(x > 5) = 0", "x =\n    5    0    0\n"),
        (
            "A = [1 -2; -3 4]; A(A < 0) = [10 20]",
            "A =\n     1    20\n    10     4\n",
        ),
        (
            "x = 1:3; x(logical([0 0 0 0 1])) = 9",
            "x =\n    1    2    3    0    9\n",
        ),
        ("size(zeros(3, 4)(:, false(1, 4)))", "ans =\n    3    0\n"),
    ];
    for (script, want) in cases {
        assert_eq!(out(script), *want, "{script}");
    }
    let mut s = Session::new();
    for (line, want) in [
        (
            "x = 1:3; x(logical([0 0 0 1]))",
            "a logical index is true at 4, past the end of a dimension of 3",
        ),
        ("x = 1:3; x([1 0 1])", "index 0 is not a positive integer"),
        ("logical([1 NaN])", "logical: element 2 is NaN"),
    ] {
        let e = s.run(line).unwrap_err();
        assert!(e.message.contains(want), "{line}: {e}");
    }
}
