//! A symbolic exploration in one session, as a reader of the chapter would do it, each result
//! checked against an independent computation: a hand derivation, central differences of
//! pose-runtime's numeric rpy2r, the cosine series, nalgebra's matrix inverse.

use nalgebra::{DMatrix, Matrix4};
use pose::runtime::classic::{rpy2r, RpyOrder};
use pose::session::{Session, Value};
use pose::sym::symbolic::SymValue;

fn run(s: &mut Session, src: &str) {
    if let Err(e) = s.run(src) {
        panic!("{src}: {e}");
    }
}

fn sym(s: &Session, name: &str) -> SymValue {
    match s.var(name) {
        Some(Value::Sym(v)) => v.clone(),
        other => panic!("{name} is {other:?}"),
    }
}

fn num(s: &Session, name: &str) -> DMatrix<f64> {
    match s.var(name) {
        Some(Value::Num(m)) => (**m).clone(),
        other => panic!("{name} is {other:?}"),
    }
}

#[test]
fn the_derivative_of_a_rotation_is_its_skew_generator() {
    // d/dθ Rz(θ) · Rz(θ)ᵀ = [ẑ]×: by hand, Rz' = [-s -c 0; c -s 0; 0 0 0], times Rzᵀ.
    let mut s = Session::new();
    run(
        &mut s,
        "syms th\nS = simplify(diff(rotz(th), th) * rotz(th)');",
    );
    let m = sym(&s, "S").to_matrix().unwrap();
    let want = [["0", "-1", "0"], ["1", "0", "0"], ["0", "0", "0"]];
    for (i, row) in want.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            assert_eq!(m.entry(i, j).to_string(), *w, "({i}, {j})");
        }
    }
}

#[test]
fn jacobian_of_the_rpy_z_axis_agrees_with_central_differences() {
    let mut s = Session::new();
    run(
        &mut s,
        "syms r p y real\nR = rpy2r(r, p, y);\nJ = jacobian(R(:, 3), [r p y]);\nJn = double(subs(J, [r p y], [0.3 -0.7 1.1]));",
    );
    let jn = num(&s, "Jn");
    assert_eq!(jn.shape(), (3, 3));
    let at = [0.3, -0.7, 1.1];
    let h = 1e-6;
    for k in 0..3 {
        let (mut a, mut b) = (at, at);
        a[k] += h;
        b[k] -= h;
        let ra = rpy2r(a[0], a[1], a[2], RpyOrder::Zyx);
        let rb = rpy2r(b[0], b[1], b[2], RpyOrder::Zyx);
        for i in 0..3 {
            let fd = (ra[(i, 2)] - rb[(i, 2)]) / (2.0 * h);
            assert!(
                (fd - jn[(i, k)]).abs() < 1e-8,
                "J({i},{k}) {} vs {fd}",
                jn[(i, k)]
            );
        }
    }
}

#[test]
fn latex_of_a_simplified_result() {
    let mut s = Session::new();
    run(
        &mut s,
        "syms theta\nL = latex(simplify(rot2(theta) * rot2(theta)));",
    );
    let Some(Value::Str(l)) = s.var("L") else {
        panic!("latex gives a string")
    };
    assert_eq!(
        l,
        "\\begin{pmatrix} \\cos\\left(2 \\theta\\right) & -\\sin\\left(2 \\theta\\right) \\\\ \\sin\\left(2 \\theta\\right) & \\cos\\left(2 \\theta\\right) \\end{pmatrix}"
    );
}

#[test]
fn taylor_of_rotx_is_the_small_angle_approximation() {
    // Order 3 keeps the terms of degree 2: 1 - θ²/2 on the diagonal, ±θ off it.
    let mut s = Session::new();
    run(
        &mut s,
        "syms th\nA = taylor(rotx(th), th, 'Order', 3);\nfor t = [1e-3 1e-2 1e-1]\n d = double(subs(A, th, t)) - rotx(t);\n e(end + 1) = max(max(abs(d)));\nend",
    );
    let e = num(&s, "e");
    for (k, t) in [1e-3f64, 1e-2, 1e-1].iter().enumerate() {
        // The first term left out is θ³/6 (sin) or θ⁴/24 (cos).
        assert!(e[k] <= t.powi(3) / 6.0 * 1.001, "θ = {t}: error {}", e[k]);
        assert!(e[k] >= t.powi(3) / 6.0 * 0.9, "θ = {t}: error {}", e[k]);
    }
    let a = sym(&s, "A").to_matrix().unwrap();
    assert_eq!(a.entry(1, 2).to_string(), "-th");
}

#[test]
fn a_transform_with_symbolic_translation_times_its_inverse_is_the_identity() {
    let mut s = Session::new();
    run(
        &mut s,
        "syms theta tx ty tz\nT = trotx(theta);\nT(1:3, 4) = [tx; ty; tz];\nI = simplify(T * inv(T));\nN = double(subs(T, [theta tx ty tz], [0.4 1 -2 3]));",
    );
    let i = sym(&s, "I").to_matrix().unwrap();
    for r in 0..4 {
        for c in 0..4 {
            let want = if r == c { "1" } else { "0" };
            assert_eq!(i.entry(r, c).to_string(), want);
        }
    }
    // The assignment put the translation where nalgebra's inverse expects it.
    let n = num(&s, "N");
    let m = Matrix4::from_fn(|r, c| n[(r, c)]);
    let inv = m.try_inverse().unwrap();
    assert!((inv[(0, 3)] + 1.0).abs() < 1e-12);
    assert!(((m * inv) - Matrix4::identity()).abs().max() < 1e-12);
}

#[test]
fn every_construct_is_the_same_for_numbers_and_symbols() {
    let mut s = Session::new();
    run(
        &mut s,
        "syms theta\nR = rot2(theta);\nfor k = 1:2\n fprintf('%d\\n', k);\n R = R * rot2(theta);\nend\nc = R(end - 1, 1);\nsyms a\nf = @(x) rot2(x) * rot2(a);\nG = simplify(f(theta));\nv = double(subs(G(2, 1), [a theta], [0.2 0.3]));",
    );
    assert_eq!(s.take_output(), "1\n2\n");
    assert!((num(&s, "v")[0] - 0.5f64.sin()).abs() < 1e-15);
    let c = sym(&s, "c");
    assert!(c.free_symbols().len() == 1);
    // An error in a symbolic statement leaves every variable as it was.
    assert!(s.run("G = G * [1 2 3]").is_err());
    assert!(matches!(s.var("G"), Some(Value::Sym(_))));
}

#[test]
fn objects_over_symbols() {
    let mut s = Session::new();
    run(
        &mut s,
        "syms r p y x real\nT = SE3(rpy2tr(r, p, y)) * SE3(x, 0, 0);\nt = T.t;\nI = simplify(T * inv(T));\nA = SO3.Rx(r);\nN = double(subs(T, [r p y x], [0.1 0.2 0.3 2]));\nM = SE3.rpy(0.1, 0.2, 0.3) * SE3(2, 0, 0);\nMm = M.T;",
    );
    // The symbolic pose, substituted, is the numeric one.
    let (n, m) = (num(&s, "N"), num(&s, "Mm"));
    assert!((n - m).abs().max() < 1e-15);
    // Its translation is R·(x, 0, 0): the first column times x.
    let t = sym(&s, "t").to_matrix().unwrap();
    assert_eq!(t.entry(2, 0).to_string(), "-x*sin(p)");
    let i = sym(&s, "I").to_matrix().unwrap();
    assert!((0..4).all(|k| i.entry(k, k).to_string() == "1"));
    assert_eq!(
        sym(&s, "A").to_matrix().unwrap().entry(1, 2).to_string(),
        "-sin(r)"
    );
    // Where a class has no symbolic form the error says what to do.
    let e = s.run("q = UnitQuaternion.rpy(r, p, y)").unwrap_err();
    assert!(e.message.contains("substitute values first"), "{e}");
}

#[test]
fn numbers_and_symbols_agree_where_coefficients_overflow() {
    // Found by the differential fuzz target: an exact product of two 17-digit decimals
    // overflowed and lost a factor.
    let mut s = Session::new();
    run(
        &mut s,
        "syms a b\nM = double(subs(roty(b)' + trexp(skew([a b 1])), [a b], [-0.2250000000000001 0.10000000000000009]));\na = -0.2250000000000001; b = 0.10000000000000009;\nN = roty(b)' + trexp(skew([a b 1]));",
    );
    assert!((num(&s, "M") - num(&s, "N")).abs().max() < 1e-12);
}

#[test]
fn transforms_written_as_literals_reason_like_the_constructors() {
    // [R t; 0 0 0 1] keeps R's product of generators: a chain of sixteen such literals and its
    // inverse is the identity without expanding the entries, and the literal's entries are
    // the ones written.
    let mut s = Session::new();
    let mut src = String::from("syms q1 q2 q3 q4 q5 q6 q7 q8 l real\nT = eye(4);\n");
    for i in 1..=8 {
        src.push_str(&format!(
            "T = T * [rotz(q{i}) [l; 0; 0]; 0 0 0 1] * [roty(q{i}) [0; 0; l]; 0 0 0 1];\n"
        ));
    }
    src.push_str(
        "I = simplify(T * inv(T)); D = simplify(det(T));\nA = [rotz(q1) [l; 2; 0]; 0 0 0 1];",
    );
    run(&mut s, &src);
    let i = sym(&s, "I").to_matrix().unwrap();
    for r in 0..4 {
        for c in 0..4 {
            let e = i.entry(r, c);
            assert!(
                if r == c { e.is_one() } else { e.is_zero() },
                "({r}, {c}) = {e}"
            );
        }
    }
    assert!(sym(&s, "D").to_matrix().unwrap().entry(0, 0).is_one());
    let a = sym(&s, "A").to_matrix().unwrap();
    assert_eq!(a.entry(0, 0).to_string(), "cos(q1)");
    assert_eq!(a.entry(0, 3).to_string(), "l");
    assert_eq!(a.entry(1, 3).to_string(), "2");
    assert!(a.entry(3, 3).is_one() && a.entry(3, 0).is_zero());
    assert!(
        a.word().is_some(),
        "the literal carries its product of generators"
    );
}
