//! Bad input: more than a hundred malformed lines, each one clear, positioned error, and the
//! session exactly as it was; then random and mutated scripts (proptest) that never panic.

use pose::session::{Session, Value};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};

/// A session with the chapter's variables in it.
fn session() -> Session {
    let mut s = Session::with_plot_dir(std::env::temp_dir().join("pose-malformed"));
    s.run(
        "R = rotx(0.3); T = transl(1, 2, 3); q = UnitQuaternion(R); tw = Twist('R', [1 0 0], [0 0 0]);\n\
         P = [3; 2]; syms theta; S = rot2(theta); f = @(t) rotz(t); T1 = SE2(1, 2, 30, 'deg');",
    )
    .unwrap();
    s.take_output();
    s
}

const NAMES: [&str; 9] = ["R", "T", "q", "tw", "P", "theta", "S", "f", "T1"];

fn snapshot(s: &Session) -> Vec<Option<Value>> {
    NAMES.iter().map(|n| s.var(n).cloned()).collect()
}

/// (line, a phrase the message must contain).
const BAD: &[(&str, &str)] = &[
    // Unbalanced brackets and broken syntax.
    ("x = [1 2", "expected ']'"),
    ("x = (1 + 2", "expected ')'"),
    ("x = rotx(0.3", "expected ')'"),
    ("x = [1 2]]", "unexpected"),
    ("x = (1 + 2))", "unexpected"),
    ("x = 1 +", "expected a value"),
    ("x = * 2", "expected a value"),
    ("= 3", "expected a value"),
    ("x = 'abc", "unterminated string"),
    ("x = [1, 2; 3]", "vertical concatenation"),
    ("x = [1 2; 3 4 5]", "vertical concatenation"),
    ("x = [R, [1 2]]", "horizontal concatenation"),
    ("x = 3 $ 4", "unexpected character"),
    ("for i = 1:3", "expected 'end'"),
    ("if 1", "expected 'end'"),
    ("end", "without a matching block"),
    ("x = 1 2", "unexpected"),
    ("[a, b = tr2angvec(R)", "expected"),
    ("x = @(t", "expected"),
    ("x = R(1,", "expected a value"),
    ("x = .5.", "expected"),
    ("x = R.", "expected a property name"),
    // Unknown names.
    (
        "y = nosuchthing",
        "unknown function or variable 'nosuchthing'",
    ),
    (
        "nosuchfunction(1, 2)",
        "unknown function or variable 'nosuchfunction'",
    ),
    ("x = R + zz", "unknown function or variable 'zz'"),
    (
        "x = rotx(pi/2) * unknownmatrix",
        "unknown function or variable 'unknownmatrix'",
    ),
    ("x = q.nosuch", "has no property or method 'nosuch'"),
    ("x = tw.nosuch(2)", "has no property or method 'nosuch'"),
    ("x = T1.nosuch", "has no property or method 'nosuch'"),
    ("x = SO3.nosuch(1)", "has no constructor 'nosuch'"),
    ("x = f.T", "a function handle has no '.T'"),
    ("about nobody", "unknown variable 'nobody'"),
    ("frobnicate", "unknown function or variable 'frobnicate'"),
    (
        "tripleangle('quux')",
        "tripleangle: unknown option 'quux' (argument 1)",
    ),
    (
        "tripleangle(5)",
        "tripleangle: argument 1 is a scalar: give the angles as a 3-vector",
    ),
    ("eig([1 2 3])", "eig needs a square matrix, got 1x3"),
    (
        "e = eig(R); e + 1",
        "not defined for a complex matrix and a scalar",
    ),
    // Wrong argument counts.
    ("rotx(1, 2)", "rotx takes 1 argument, got 2"),
    ("rotx()", "rotx takes 1 argument, got 0"),
    ("rot2()", "rot2 takes 1 argument, got 0"),
    (
        "transl2(1)",
        "argument 1 of transl2 must be a 2-vector, got 1x1",
    ),
    ("transl(1, 2)", "transl takes 3 numbers"),
    ("eul2r(0.1, 0.2)", "eul2r takes 3 numbers"),
    ("rpy2r(1, 2, 3, 4)", "rpy2r takes 3 numbers"),
    ("angvec2r(0.3)", "angvec2r takes 2 arguments, got 1"),
    ("oa2r([1 0 0])", "oa2r takes 2 arguments, got 1"),
    ("tr2rpy()", "tr2rpy takes 1 argument, got 0"),
    ("tr2rpy(R, R)", "tr2rpy takes 1 argument, got 2"),
    ("det()", "det takes 1 argument, got 0"),
    ("inv(R, R)", "inv takes 1 argument, got 2"),
    ("cross([1 2 3])", "cross takes 2 arguments, got 1"),
    ("f()", "this function takes 1 argument, got 0"),
    ("f(1, 2)", "this function takes 1 argument, got 2"),
    ("tw.T(1, 2)", "takes 1 argument, got 2"),
    ("q.plot(1)", "plot takes 0 arguments, got 1"),
    ("q.R(1, 2, 3)", "use one or two indexes"),
    ("Twist('R')", "use Twist('R', C)"),
    (
        "[a, b, c] = tr2angvec(R)",
        "3 outputs requested but this gives 2",
    ),
    ("[a, b] = rotx(0.3)", "cannot be split into 2 outputs"),
    ("x = trplot(R)", "returns no value"),
    // Wrong shapes.
    ("rotx([1 2])", "must be a scalar, got 1x2"),
    ("transl2([1 2 3])", "must be a 2-vector, got 1x3"),
    ("skew([1 2])", "must be a 3-vector, got 1x2"),
    ("vex([1 2 3])", "vex needs a 2x2 or 3x3 matrix, got 1x3"),
    ("vex(eye(4))", "vex needs a 2x2 or 3x3 matrix, got 4x4"),
    (
        "tr2rpy(eye(2))",
        "tr2rpy needs a 3x3 or 4x4 matrix, got 2x2",
    ),
    (
        "tr2eul([1 2 3])",
        "tr2eul needs a 3x3 or 4x4 matrix, got 1x3",
    ),
    ("trlog(eye(2))", "trlog needs a 3x3 or 4x4 matrix, got 2x2"),
    ("trexp([1 2])", "trexp takes a 3- or 6-vector"),
    ("angvec2r(0.3, [1 0])", "must be a 3-vector, got 1x2"),
    ("R * [1 2]", "shapes 3x3 and 1x2 do not match"),
    ("R + eye(2)", "shapes 3x3 and 2x2 do not match"),
    ("[1 2 3] .* [1 2]", "shapes 1x3 and 1x2 do not match"),
    ("det([1 2 3])", "det needs a square matrix, got 1x3"),
    ("inv([1 2; 2 4])", "the matrix is singular"),
    ("inv([1 2 3])", "inv needs a square matrix, got 1x3"),
    ("expm([1 2 3])", "expm needs a square matrix, got 1x3"),
    ("cross([1 2], [3 4])", "same length (3)"),
    (
        "q * [1 2]",
        "is not defined for a UnitQuaternion and a matrix",
    ),
    ("T1 * [1 2 3 4]'", "SE2 * v needs 2-vector columns"),
    (
        "T1 * SE3()",
        "needs two poses of one class, got SE2 and SE3",
    ),
    ("Twist(eye(2))", "Twist(x) needs a 3x3 or 4x4 transform"),
    ("h2e([1 0])'", "is a point at infinity"),
    (
        "homtrans(T, [1 2])",
        "homtrans: the points must be 3-vector columns",
    ),
    ("UnitQuaternion([1 2 3])", "must be a 4-vector, got 1x3"),
    ("P(3)", "index 3 is out of range 1..2"),
    ("P(0)", "not a positive integer"),
    ("P(1.5)", "not a positive integer"),
    ("R(4, 1)", "index 4 is out of range 1..3"),
    ("R(1, 2, 3)", "use one or two indexes"),
    (
        "x = [zeros(6e6, 1); zeros(6e6, 1)]",
        "a 12000000x1 matrix has too many elements (the session's limit is 10000000)",
    ),
    // Indexed assignment: every check before the first write.
    ("P(2, 1) = [1 2 3]", "assigning 1x3 values into 1x1 places"),
    ("P([1 2]) = [1 2 3]", "2 indexes but 3 values"),
    ("R(12) = 1", "index 12 is out of range 1..9"),
    ("P(2e7) = 1", "an index past 10000000, the session's limit"),
    ("P(:) = [1 2 3]", "A(:) = v needs as many values"),
    ("R(1, 2, 3) = 1", "use one or two indexes"),
    ("P(0) = 1", "an index must be a positive integer"),
    ("S(2, 1) = [1 2]", "assigning 1x2 values into 1x1 places"),
    ("q(1)", "'q' is a UnitQuaternion: it cannot be indexed"),
    ("eye(-1)", "sizes must be whole numbers"),
    ("zeros(2.5)", "sizes must be whole numbers"),
    ("x = 1:2:1e9", "too many"),
    ("q'", "cannot be transposed"),
    ("-q", "is not defined for a UnitQuaternion"),
    // Not rotations.
    ("tr2rpy(ones(3))", "not a rotation"),
    ("tr2rpy(2 * eye(3))", "from orthonormal"),
    ("tr2eul(diag([1 1 -1]))", "determinant is -1.000000"),
    ("tr2angvec([1 0 0; 0 1 0; 0 0 2])", "not a rotation"),
    ("UnitQuaternion(ones(3))", "not a rotation"),
    (
        "SO3(diag([-1 1 1]))",
        "(a rotation has +1; -1 is a reflection)",
    ),
    ("SE3(2 * eye(4))", "not a rotation"),
    (
        "SE3([eye(3) [1;2;3]; 1 0 0 1])",
        "not a homogeneous transform",
    ),
    ("SO2([1 1; 0 1])", "not a rotation"),
    ("SE2([1 0 0; 0 1 0; 1 0 1])", "not a homogeneous transform"),
    ("trlog(ones(3))", "not a rotation"),
    ("trlog([1 0 0; 0 NaN 0; 0 0 1])", "is not a finite number"),
    (
        "logm(ones(3))",
        "only rotation matrices and rigid-body transforms",
    ),
    (
        "Twist([eye(3) [1;2;3]; 0 0 1 1])",
        "not a homogeneous transform",
    ),
    ("trnorm(zeros(3))", "the matrix is singular"),
    ("trnorm([1 0 0; 0 Inf 0; 0 0 1])", "NaN or infinite"),
    ("trplot(ones(3))", "not a rotation"),
    // Zero and non-finite quaternions and axes.
    ("UnitQuaternion([0 0 0 0])", "has zero norm"),
    ("UnitQuaternion([1 NaN 0 0])", "NaN or infinite"),
    ("q2r([0 0 0 0])", "the quaternion is zero"),
    ("angvec2r(0.3, [0 0 0])", "the axis has zero length"),
    ("oa2r([0 0 0], [1 0 0])", "the vector has zero length"),
    ("oa2r([1 0 0], [2 0 0])", "o and a are parallel"),
    ("Twist('T', [0 0 0])", "the direction has zero length"),
    ("Plucker([1 2 3], [1 2 3])", "the two points are the same"),
    // Options.
    ("rotx(0.3, 'degrees')", "unknown option 'degrees'"),
    ("tr2rpy(R, 'abc')", "unknown option 'abc'"),
    ("trplot(R, 'frame')", "option 'frame' needs a value"),
    (
        "trplot(R, 'length', 'long')",
        "option 'length' takes a number",
    ),
    ("trplot(R, 'color', 'purple')", "unknown colour 'purple'"),
    ("sprintf('%q', 1)", "unknown conversion '%q'"),
    ("fprintf(3)", "needs a format string first"),
    // Symbolic values with what pose-sym cannot take.
    ("x = S * q", "not defined for these quaternion operands"),
    ("x = rot2(theta) * [1 2 3]", "1"),
    ("if theta > 0\n x = 1;\nend", "substitute values first"),
    ("zeros(theta)", "substitute values first"),
    ("trplot(rotx(theta))", "substitute values first"),
    ("subs(theta, 3, 4)", "must be symbols"),
    ("diff(theta, theta, theta)", "diff takes one variable"),
    (
        "taylor(theta, theta, 'Order', 0)",
        "'Order' must be an integer",
    ),
    ("double(theta)", "substitute values first"),
    ("assume(theta)", "is not a comparison"),
    ("syms 2x", "not a valid symbol name"),
    // Options checked against each function's declaration.
    (
        "det(R, 'deg')",
        "det: unknown option 'deg' (it takes no options)",
    ),
    ("rotx('deg', 30)", "must come after the values"),
    ("tr2rpy(R, 'xyz', 'zyx')", "two orders, 'xyz' and 'zyx'"),
    ("rotxx(1)", "(did you mean rotx?)"),
    ("help rotxx", "did you mean rotx?"),
    // Loops and conditions.
    ("while 1\nend", "a million times"),
    (
        "for i = q\nend",
        "a for loop needs a range or matrix, not a UnitQuaternion",
    ),
    (
        "if q\nend",
        "a condition must be numeric, not a UnitQuaternion",
    ),
];

#[test]
fn each_malformed_line_is_one_clear_error_and_the_session_survives() {
    assert!(BAD.len() >= 100, "only {} lines", BAD.len());
    let mut s = session();
    let before = snapshot(&s);
    let mut problems = Vec::new();
    for (line, want) in BAD {
        match s.run(line) {
            Ok(()) => problems.push(format!(
                "{line:?}: no error (printed {:?})",
                s.take_output()
            )),
            Err(e) => {
                let lines = line.lines().count() + 1;
                if !e.message.contains(want) {
                    problems.push(format!("{line:?}: {:?} does not say {want:?}", e.message));
                }
                if e.line == 0 || e.col == 0 || e.line > lines {
                    problems.push(format!("{line:?}: position {}:{}", e.line, e.col));
                }
                if e.message.len() < 12 || e.message.contains("panicked") {
                    problems.push(format!("{line:?}: unhelpful message {:?}", e.message));
                }
            }
        }
        s.take_output();
        if snapshot(&s) != before {
            problems.push(format!("{line:?} changed the session's variables"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // And it still works.
    s.run("x = R * [1; 0; 0]").unwrap();
    assert!(s.take_output().starts_with("x =\n    1\n"));
}

const TOKENS: &[&str] = &[
    "R",
    "T",
    "q",
    "tw",
    "P",
    "theta",
    "S",
    "f",
    "T1",
    "x",
    "rotx",
    "rot2",
    "transl",
    "trplot",
    "tr2rpy",
    "eul2r",
    "Twist",
    "UnitQuaternion",
    "SE3",
    "SO3.Rx",
    "inv",
    "det",
    "simplify",
    "eye",
    "sprintf",
    "for",
    "if",
    "end",
    "1",
    "0",
    "0.3",
    "pi",
    "'R'",
    "'deg'",
    "(",
    ")",
    "[",
    "]",
    ";",
    ",",
    "\n",
    "'",
    "+",
    "-",
    "*",
    "/",
    ".*",
    "^",
    "=",
    "==",
    ":",
    ".",
    "@(t)",
    "...",
    "'%d'",
    "~",
    "&&",
    " ",
];

/// Random token soup and mutated chapter lines: every one is a value or a positioned error,
/// never a panic, and the session keeps working.
#[test]
fn random_and_mutated_scripts_never_panic() {
    let chapter: Vec<String> = include_str!("data/chapter2-representing-pose.md")
        .lines()
        .filter_map(|l| {
            l.trim_start()
                .strip_prefix(">>")
                .map(|s| s.trim().to_string())
        })
        .collect();
    let soup = prop::collection::vec(prop::sample::select(TOKENS), 0..24).prop_map(|t| t.concat());
    let mutated = (
        prop::sample::select(chapter),
        any::<usize>(),
        prop::sample::select(TOKENS),
        0..3usize,
    )
        .prop_map(|(line, at, tok, op)| {
            let mut chars: Vec<char> = line.chars().collect();
            let i = if chars.is_empty() {
                0
            } else {
                at % chars.len()
            };
            match op {
                0 => {
                    chars.splice(i..i, tok.chars());
                }
                1 if !chars.is_empty() => {
                    chars.remove(i);
                }
                _ => chars.truncate(i),
            }
            chars.into_iter().collect::<String>()
        });
    let config = Config {
        cases: 3000,
        rng_seed: RngSeed::Fixed(0x5eed_2026),
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let s = std::cell::RefCell::new(session());
    runner
        .run(&prop_oneof![soup, mutated], |src| {
            let mut s = s.borrow_mut();
            if let Err(e) = s.run(&src) {
                assert!(
                    e.line >= 1 && e.col >= 1 && !e.message.is_empty(),
                    "{src:?}: {e:?}"
                );
            }
            s.take_output();
            // The same text as `pose simplify` reads it (exact numbers, unknown names symbols).
            if let Err(e) = pose::session::simplify_script(&src, Default::default()) {
                assert!(e.line >= 1 && e.col >= 1, "{src:?}: {e:?}");
            }
            Ok(())
        })
        .unwrap();
    let mut fresh = session();
    fresh.run("y = det(R)").unwrap();
    assert_eq!(fresh.take_output(), "y =\n    1\n");
}
