//! The one function registry: every function the session knows, declared once — its name,
//! how it is called, which string options it takes, whether it has a symbolic side, and its
//! documentation (what `help rotx` prints).
//!
//! Options are validated here, before either side runs: an unknown option, an option placed
//! before the values, or two rpy orders at once is an error that names it. The numeric side
//! of each function is in `builtins` (over `pose_runtime::classic` and `types`), the symbolic
//! side in [`pose_sym::symbolic`]; a test checks that both sides answer for exactly the names
//! declared here.

use super::value::Value;
use super::{err, R};
use pose_sym::lang::ast::Span;

/// How a function reads its string arguments.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strings {
    /// Only the declared options; any other string is an error.
    Options,
    /// Strings are data (a format, a label, a sequence name, Twist's `'R'`): not checked.
    Data,
}

/// One function of the session.
#[derive(Clone, Copy, Debug)]
pub struct Function {
    /// The name it is called by.
    pub name: &'static str,
    /// How it is called, MATLAB's `help` style: `R = rotx(theta)`.
    pub usage: &'static str,
    /// What it computes.
    pub summary: &'static str,
    /// Where the chapter defines it (`Eq. 2.14`), or empty.
    pub source: &'static str,
    /// Flag options it takes (`'deg'`, `'flip'`, `'xyz'`).
    pub flags: &'static [&'static str],
    /// Key–value options it takes (`'frame', 'A'`).
    pub keys: &'static [&'static str],
    /// How it reads strings.
    pub strings: Strings,
    /// Whether it also takes symbolic arguments.
    pub symbolic: bool,
    /// The group `help` lists it under.
    pub group: &'static str,
}

const DEG: &[&str] = &["deg", "rad"];
const RPY: &[&str] = &["deg", "rad", "zyx", "xyz", "yxz"];
const RPY_ORDERS: &[&str] = &["zyx", "xyz", "yxz"];
const PLOT_KEYS: &[&str] = &[
    "frame",
    "framelabel",
    "color",
    "length",
    "thick",
    "LineWidth",
];
const PLOT_FLAGS: &[&str] = &["rgb", "notext", "arrow", "noarrow", "3d", "anaglyph"];
const ANIM_FLAGS: &[&str] = &[
    "rgb", "notext", "arrow", "noarrow", "3d", "anaglyph", "retain",
];
const ANIM_KEYS: &[&str] = &[
    "frame",
    "framelabel",
    "color",
    "length",
    "thick",
    "LineWidth",
    "fps",
    "nsteps",
];

macro_rules! f {
    ($group:expr, $name:expr, $usage:expr, $summary:expr, $source:expr,
     flags: $flags:expr, keys: $keys:expr, $strings:ident, $sym:expr) => {
        Function {
            name: $name,
            usage: $usage,
            summary: $summary,
            source: $source,
            flags: $flags,
            keys: $keys,
            strings: Strings::$strings,
            symbolic: $sym,
            group: $group,
        }
    };
    ($group:expr, $name:expr, $usage:expr, $summary:expr, $source:expr, $sym:expr) => {
        f!($group, $name, $usage, $summary, $source, flags: &[], keys: &[], Options, $sym)
    };
    ($group:expr, $name:expr, $usage:expr, $summary:expr, $source:expr, deg, $sym:expr) => {
        f!($group, $name, $usage, $summary, $source, flags: DEG, keys: &[], Options, $sym)
    };
}

const D2: &str = "2D rotation and pose";
const D3: &str = "3D rotation";
const POSE: &str = "3D pose";
const QUAT: &str = "quaternions";
const TWIST: &str = "twists, exponentials and lines";
const OBJ: &str = "objects";
const SYM: &str = "symbolic";
const MAT: &str = "MATLAB";
const OUT: &str = "output";
const PLOT: &str = "figures";

/// Every function, in the order `help` lists them.
pub static FUNCTIONS: &[Function] = &[
    f!(D2, "rot2", "R = rot2(theta)", "2x2 rotation matrix by the angle theta", "Eq. 2.5", deg, true),
    f!(D2, "trot2", "T = trot2(theta)", "3x3 homogeneous transform of a pure rotation", "Eq. 2.11", deg, true),
    f!(D2, "transl2", "T = transl2(x, y) | t = transl2(T)", "3x3 homogeneous transform of a pure translation, or the translation of T", "Eq. 2.11", true),
    f!(D2, "skew", "S = skew(w) | S = skew([wx wy wz])", "the skew-symmetric matrix [w]x of a scalar (2D) or 3-vector (3D)", "Eq. 2.7, 2.19", true),
    f!(D2, "vex", "w = vex(S)", "the scalar or vector of a skew-symmetric matrix (the inverse of skew)", "Eq. 2.7, 2.19", true),
    f!(TWIST, "skewa", "X = skewa([vx vy w]) | X = skewa(S6)", "the augmented skew-symmetric matrix of a 2D or 3D twist", "Sect. 2.1.2.3, 2.2.2.3", true),
    f!(TWIST, "vexa", "s = vexa(X)", "the twist vector of an augmented skew-symmetric matrix", "Sect. 2.1.2.3, 2.2.2.3", true),
    f!(D2, "trexp2", "R = trexp2(S) | T = trexp2(S)", "the matrix exponential of so(2) or se(2)", "Sect. 2.1.1.2", true),
    f!(D2, "trlog2", "S = trlog2(R) | S = trlog2(T)", "the principal logarithm of an SO(2) or SE(2) matrix", "Sect. 2.1.1.2", false),
    f!(D3, "rotx", "R = rotx(theta)", "3x3 rotation about the x-axis", "Sect. 2.2.1.1", deg, true),
    f!(D3, "roty", "R = roty(theta)", "3x3 rotation about the y-axis", "Sect. 2.2.1.1", deg, true),
    f!(D3, "rotz", "R = rotz(theta)", "3x3 rotation about the z-axis", "Sect. 2.2.1.1", deg, true),
    f!(D3, "eul2r", "R = eul2r(phi, theta, psi) | R = eul2r([phi theta psi])", "rotation from ZYZ Euler angles", "Eq. 2.14", deg, true),
    f!(D3, "tr2eul", "eul = tr2eul(R)", "ZYZ Euler angles of a rotation; 'flip' for the solution with theta < 0", "Eq. 2.14", flags: &["deg", "rad", "flip"], keys: &[], Options, true),
    f!(D3, "rpy2r", "R = rpy2r(roll, pitch, yaw) | R = rpy2r(rpy)", "rotation from roll-pitch-yaw angles, order 'zyx' (default), 'xyz' or 'yxz'", "Eq. 2.15, 2.16", flags: RPY, keys: &[], Options, true),
    f!(D3, "tr2rpy", "rpy = tr2rpy(R)", "roll-pitch-yaw angles of a rotation, order 'zyx' (default), 'xyz' or 'yxz'", "Eq. 2.15, 2.16", flags: RPY, keys: &[], Options, true),
    f!(D3, "seq2r", "R = seq2r(a, b, c, 'ZXZ')", "rotation from the angles of any of the twelve Euler/Cardan sequences", "Sect. 2.2.1.2", flags: &[], keys: &[], Data, true),
    f!(D3, "angvec2r", "R = angvec2r(theta, v)", "rotation by theta about the axis v (Rodrigues)", "Eq. 2.18", deg, true),
    f!(D3, "tr2angvec", "[theta, v] = tr2angvec(R)", "the angle and axis of a rotation (prints them with no output)", "Sect. 2.2.1.5", deg, false),
    f!(D3, "oa2r", "R = oa2r(o, a)", "rotation from the orientation (y) and approach (z) vectors", "Eq. 2.17", true),
    f!(D3, "trexp", "R = trexp(S) | R = trexp(w) | T = trexp(S6)", "the matrix exponential of so(3) or se(3), by Rodrigues' formula", "Eq. 2.18, Sect. 2.2.1.6", true),
    f!(D3, "trlog", "S = trlog(R) | [theta, w] = trlog(R)", "the principal logarithm of an SO(3) or SE(3) matrix", "Sect. 2.2.1.6", false),
    f!(D3, "trnorm", "R = trnorm(R)", "the nearest orthonormal rotation (re-orthogonalised columns)", "Sect. 2.3.1", false),
    f!(D3, "isrot", "isrot(R) | isrot(R, 'check')", "whether R is 3x3; with 'check' also orthonormal with det 1 (within 10 eps, as the Toolbox)", "", flags: &["check"], keys: &[], Options, false),
    f!(D3, "isrot2", "isrot2(R) | isrot2(R, 'check')", "whether R is 2x2; with 'check' also orthonormal with det 1 (within 10 eps, as the Toolbox)", "", flags: &["check"], keys: &[], Options, false),
    f!(POSE, "trotx", "T = trotx(theta)", "4x4 homogeneous transform of a rotation about x", "Eq. 2.23", deg, true),
    f!(POSE, "troty", "T = troty(theta)", "4x4 homogeneous transform of a rotation about y", "Eq. 2.23", deg, true),
    f!(POSE, "trotz", "T = trotz(theta)", "4x4 homogeneous transform of a rotation about z", "Eq. 2.23", deg, true),
    f!(POSE, "transl", "T = transl(x, y, z) | t = transl(T)", "4x4 homogeneous transform of a pure translation, or the translation of T", "Eq. 2.23", true),
    f!(POSE, "eul2tr", "T = eul2tr(phi, theta, psi)", "4x4 transform from ZYZ Euler angles", "Eq. 2.14", deg, true),
    f!(POSE, "rpy2tr", "T = rpy2tr(roll, pitch, yaw)", "4x4 transform from roll-pitch-yaw angles", "Eq. 2.15", flags: RPY, keys: &[], Options, true),
    f!(POSE, "angvec2tr", "T = angvec2tr(theta, v)", "4x4 transform of a rotation about an axis", "Eq. 2.18", deg, true),
    f!(POSE, "oa2tr", "T = oa2tr(o, a)", "4x4 transform from orientation and approach vectors", "Eq. 2.17", true),
    f!(POSE, "r2t", "T = r2t(R)", "the homogeneous transform of a rotation matrix", "Eq. 2.23", true),
    f!(POSE, "t2r", "R = t2r(T)", "the rotation part of a homogeneous transform", "Eq. 2.23", true),
    f!(POSE, "trinv", "Ti = trinv(T)", "the inverse of a rigid-body transform, [R' -R't; 0 1]", "Eq. 2.25", false),
    f!(POSE, "e2h", "ph = e2h(p)", "Euclidean to homogeneous coordinates (appends a 1)", "Eq. 2.11", true),
    f!(POSE, "h2e", "p = h2e(ph)", "homogeneous to Euclidean coordinates (divides by the last element)", "Eq. 2.11", true),
    f!(POSE, "homtrans", "p2 = homtrans(T, p)", "points transformed by a homogeneous transform", "Eq. 2.23", false),
    f!(POSE, "ishomog", "ishomog(T) | ishomog(T, 'check')", "whether T is 4x4; with 'check' also a rotation (within 10 eps) above the bottom row [0 0 0 1], as the Toolbox", "", flags: &["check"], keys: &[], Options, false),
    f!(POSE, "ishomog2", "ishomog2(T) | ishomog2(T, 'check')", "whether T is 3x3; with 'check' also a rotation (within 10 eps) above the bottom row [0 0 1], as the Toolbox", "", flags: &["check"], keys: &[], Options, false),
    f!(QUAT, "r2q", "q = r2q(R)", "the unit quaternion [s vx vy vz] of a rotation (s >= 0)", "Eq. 2.22", false),
    f!(QUAT, "q2r", "R = q2r(q)", "the rotation matrix of a unit quaternion", "Sect. 2.2.1.7", true),
    f!(QUAT, "qqmul", "q = qqmul(q1, q2)", "the Hamilton product of two quaternions as vectors", "Eq. 2.21", false),
    f!(QUAT, "qinv", "qi = qinv(q)", "the inverse of a unit quaternion as a vector", "Sect. 2.2.1.7", false),
    f!(QUAT, "qvmul", "v2 = qvmul(q, v)", "a vector rotated by a unit quaternion", "Sect. 2.2.1.7", false),
    f!(QUAT, "conj", "conj(q) | conj(z)", "the conjugate of a quaternion or complex value", "Sect. 2.2.1.7", true),
    f!(OBJ, "SO2", "R = SO2(theta) | SO2(R)", "a 2D rotation object", "Sect. 2.1.1", deg, true),
    f!(OBJ, "SE2", "T = SE2(x, y, theta) | SE2(T)", "a 2D pose object", "Sect. 2.1.2", deg, true),
    f!(OBJ, "SO3", "R = SO3(R) | SO3.Rx(theta) | SO3.rpy(r, p, y) | SO3.eul(…) | SO3.rpy(A)", "a 3D rotation object; of an Nx3 A (or SO3.Rx of a vector, SO3.exp of rows), an array of N (R(i), R.torpy(), R * P)", "Sect. 2.2.1", deg, true),
    f!(OBJ, "SE3", "T = SE3(x, y, z) | SE3(T) | SE3(R, t) | SE3.Rx(theta) | SE3.exp(S)", "a 3D pose object", "Sect. 2.2.2", deg, true),
    f!(OBJ, "UnitQuaternion", "q = UnitQuaternion(R) | UnitQuaternion([s vx vy vz]) | UnitQuaternion.rpy(…)", "a unit quaternion object (s >= 0 at construction); symbolic over symbols", "Eq. 2.22", deg, true),
    f!(OBJ, "Quaternion", "q = Quaternion([s vx vy vz]) | Quaternion(s, v)", "a general quaternion", "Eq. 2.20", true),
    f!(TWIST, "Twist", "tw = Twist('R', C) | Twist('T', d) | Twist('R', a, q, pitch) | Twist(T)", "a 2D or 3D twist (revolute, prismatic, or the log of a pose)", "Sect. 2.1.2.3, 2.2.2.3", flags: &[], keys: &[], Data, false),
    f!(TWIST, "Plucker", "L = Plucker(p1, p2) | Plucker.wv(w, v)", "a Plücker line through two points", "Sect. 2.3.3", false),
    f!(SYM, "sym", "x = sym('x') | sym('x', 'positive') | sym(3)", "a symbol, or a number made exact", "", flags: &[], keys: &[], Data, true),
    f!(SYM, "simplify", "simplify(e)", "the simplest form the e-graph finds, under the session's assumptions", "", true),
    f!(SYM, "subs", "subs(e, x, v) | subs(e, [x y], [1 2]) | subs(e)", "symbols replaced by values; a result with no symbols left is a number", "", true),
    f!(SYM, "diff", "diff(e, x) | diff(e, x, n) | diff(v)", "the derivative of an expression (chain rule through every function); of numbers, the differences", "", true),
    f!(SYM, "jacobian", "J = jacobian(f, [x y z])", "the matrix of partial derivatives of a vector of expressions", "", true),
    f!(SYM, "double", "double(e)", "the number of an expression without symbols", "", true),
    f!(SYM, "expand", "expand(e)", "products multiplied out, powers of sums expanded, sin/cos of sums by angle addition", "", true),
    f!(SYM, "taylor", "taylor(f, x, 'Order', n) | taylor(f, x, a)", "the Taylor polynomial to O(x^n) (default n = 6) about a (default 0)", "", flags: &[], keys: &["Order"], Options, true),
    f!(SYM, "latex", "latex(e)", "LaTeX of an expression or matrix", "", true),
    f!(SYM, "char", "char(e)", "an expression as one line of text", "", true),
    f!(SYM, "rustcode", "rustcode(e)", "the Rust function pose-sym's generator emits for an expression (MATLAB's ccode)", "", true),
    f!(SYM, "assume", "assume(x > 0) | assume(p > -pi/2 & p < pi/2) | assume(x, 'positive') | assume(x, 'clear')", "replaces what is assumed about the symbols (used by simplify); 'clear' forgets it", "", flags: &["clear", "positive", "real"], keys: &[], Options, true),
    f!(SYM, "assumeAlso", "assumeAlso(x < 1)", "adds to what is assumed about the symbols", "", flags: &["positive", "real"], keys: &[], Options, true),
    f!(MAT, "pi", "pi", "the constant π", "", false),
    f!(MAT, "eps", "eps", "the spacing of doubles at 1", "", false),
    f!(MAT, "Inf", "Inf | Inf(n) | Inf(m, n)", "infinity (a matrix of it)", "", false),
    f!(MAT, "inf", "inf | inf(n) | inf(m, n)", "infinity (a matrix of it)", "", false),
    f!(MAT, "NaN", "NaN | NaN(n) | NaN(m, n)", "not a number (a matrix of it)", "", false),
    f!(MAT, "nan", "nan | nan(n) | nan(m, n)", "not a number (a matrix of it)", "", false),
    f!(MAT, "true", "true | true(n) | true(m, n)", "logical 1 (a matrix of it)", "", false),
    f!(MAT, "false", "false | false(n) | false(m, n)", "logical 0 (a matrix of it)", "", false),
    f!(MAT, "logical", "logical(A)", "A as MATLAB's logical class: 1 where nonzero, 0 elsewhere; indexes as a mask", "", false),
    f!(MAT, "eye", "eye(n) | eye(m, n)", "the identity matrix", "", true),
    f!(MAT, "zeros", "zeros(n) | zeros(m, n)", "a matrix of zeros", "", true),
    f!(MAT, "ones", "ones(n) | ones(m, n)", "a matrix of ones", "", true),
    f!(MAT, "readmatrix", "M = readmatrix('points.csv')", "a matrix from a CSV file (commas, spaces, tabs or semicolons; NaN, Inf)", "", flags: &[], keys: &[], Data, false),
    f!(MAT, "writematrix", "writematrix(M, 'points.csv')", "writes a matrix as CSV, numbers that read back exactly", "", flags: &[], keys: &[], Data, false),
    f!(MAT, "rand", "rand(n) | rand(m, n)", "uniform random numbers in (0, 1), MATLAB's Mersenne Twister stream", "", false),
    f!(MAT, "randn", "randn(n) | randn(m, n)", "standard normal random numbers (the same stream; not MATLAB's ziggurat values)", "", false),
    f!(MAT, "rng", "rng(seed) | rng('default')", "reseeds rand and randn (MATLAB's seeds: rng(1); rand gives 0.4170)", "", flags: &["default"], keys: &[], Options, false),
    f!(MAT, "tic", "tic", "starts a stopwatch", "", false),
    f!(MAT, "toc", "toc | t = toc", "the seconds since tic (printed as MATLAB prints them, or returned)", "", false),
    f!(MAT, "det", "det(A)", "the determinant", "", true),
    f!(MAT, "inv", "inv(A)", "the inverse (of a matrix, quaternion or pose)", "", true),
    f!(MAT, "trace", "trace(A)", "the sum of the diagonal", "", true),
    f!(MAT, "transpose", "transpose(A)", "the transpose, A'", "", true),
    f!(MAT, "expm", "expm(A)", "the matrix exponential", "Sect. 2.1.1.2", true),
    f!(MAT, "logm", "logm(A)", "the principal matrix logarithm of a rotation or rigid transform", "Sect. 2.1.1.2", false),
    f!(MAT, "eig", "[x, e] = eig(A)", "eigenvalues (ascending real part) and unit eigenvectors", "", false),
    f!(MAT, "sqrt", "sqrt(x)", "the square root, elementwise", "", true),
    f!(MAT, "sin", "sin(x)", "the sine, elementwise", "", true),
    f!(MAT, "cos", "cos(x)", "the cosine, elementwise", "", true),
    f!(MAT, "tan", "tan(x)", "the tangent, elementwise", "", true),
    f!(MAT, "asin", "asin(x)", "the inverse sine, elementwise", "", true),
    f!(MAT, "acos", "acos(x)", "the inverse cosine, elementwise", "", true),
    f!(MAT, "atan", "atan(x)", "the inverse tangent, elementwise", "", false),
    f!(MAT, "atan2", "atan2(y, x)", "the four-quadrant inverse tangent", "", true),
    f!(SYM, "piecewise", "piecewise(cond, a, b)", "a where cond holds, else b (MATLAB's piecewise with an otherwise value; how a derivative of max, min or abs at a tie prints)", "", true),
    f!(MAT, "exp", "exp(x)", "the exponential, elementwise", "", false),
    f!(MAT, "log", "log(x)", "the natural logarithm, elementwise", "", false),
    f!(MAT, "abs", "abs(x)", "the absolute value, elementwise", "", true),
    f!(MAT, "sign", "sign(x)", "the sign, elementwise", "", true),
    f!(MAT, "floor", "floor(x)", "rounded down", "", false),
    f!(MAT, "ceil", "ceil(x)", "rounded up", "", false),
    f!(MAT, "round", "round(x)", "rounded to the nearest integer", "", false),
    f!(MAT, "fix", "fix(x)", "rounded towards zero", "", false),
    f!(MAT, "real", "real(z)", "the real part", "", false),
    f!(MAT, "imag", "imag(z)", "the imaginary part", "", false),
    f!(MAT, "angle", "angle(z)", "the phase angle of a complex value", "", false),
    f!(MAT, "deg2rad", "deg2rad(d)", "degrees to radians", "", false),
    f!(MAT, "rad2deg", "rad2deg(r)", "radians to degrees", "", false),
    f!(MAT, "mod", "mod(a, m)", "the remainder after floored division", "", false),
    f!(MAT, "rem", "rem(a, m)", "the remainder after truncated division", "", false),
    f!(MAT, "power", "power(a, b)", "a .^ b", "", false),
    f!(MAT, "hypot", "hypot(a, b)", "sqrt(a^2 + b^2) without overflow", "", false),
    f!(MAT, "min", "min(v) | min(a, b) | min(A, [], dim) | [m, i] = min(A)", "the smallest element (of each column, or along dim), or the elementwise minimum; i where it is", "", true),
    f!(MAT, "max", "max(v) | max(a, b) | max(A, [], dim) | [m, i] = max(A)", "the largest element (of each column, or along dim), or the elementwise maximum; i where it is", "", true),
    f!(MAT, "sum", "sum(v) | sum(A, dim)", "the sum of the elements (of each column, or along dim)", "", false),
    f!(MAT, "prod", "prod(v) | prod(A, dim)", "the product of the elements (of each column, or along dim)", "", false),
    f!(MAT, "mean", "mean(v) | mean(A, dim)", "the mean of the elements (of each column, or along dim)", "", false),
    f!(MAT, "median", "median(v) | median(A, dim)", "the middle value (of each column, or along dim); NaN if any is NaN", "", false),
    f!(MAT, "std", "std(v) | std(A, w) | std(A, w, dim)", "the standard deviation (of each column, or along dim); w 0 divides by n - 1, 1 by n", "", false),
    f!(MAT, "var", "var(v) | var(A, w) | var(A, w, dim)", "the variance (of each column, or along dim); w 0 divides by n - 1, 1 by n", "", false),
    f!(MAT, "any", "any(v) | any(A, dim)", "1 if any element is nonzero (NaN not counted; of each column, or along dim)", "", false),
    f!(MAT, "all", "all(v) | all(A, dim)", "1 if every element is nonzero (of each column, or along dim)", "", false),
    f!(MAT, "cumsum", "cumsum(v) | cumsum(A, dim)", "the running sums (down each column, or along dim)", "", false),
    f!(MAT, "cumprod", "cumprod(v) | cumprod(A, dim)", "the running products (down each column, or along dim)", "", false),
    f!(MAT, "sort", "sort(v) | sort(A, dim) | sort(A, 'descend') | [B, I] = sort(A)", "the elements in order (each column, or along dim), NaN last; I where each came from", "", flags: &["ascend", "descend"], keys: &[], Options, false),
    f!(MAT, "find", "find(A) | find(A, k) | [r, c] = find(A) | [r, c, v] = find(A)", "the linear indices (or rows and columns) of the nonzero elements, the first k of them", "", false),
    f!(MAT, "vecnorm", "vecnorm(A) | vecnorm(A, p) | vecnorm(A, p, dim)", "the p-norm (default 2; 1, Inf) of each column (or along dim; a vector's own)", "", false),
    f!(MAT, "isequal", "isequal(A, B, …)", "1 if every argument has A's class, shape and values (NaN equals nothing)", "", flags: &[], keys: &[], Data, false),
    f!(MAT, "isnan", "isnan(A)", "1 where an element is NaN", "", false),
    f!(MAT, "isinf", "isinf(A)", "1 where an element is Inf or -Inf", "", false),
    f!(MAT, "isfinite", "isfinite(A)", "1 where an element is neither Inf nor NaN", "", false),
    f!(MAT, "reshape", "reshape(A, m, n) | reshape(A, [m n]) | reshape(A, [], n)", "the elements (in column order) as an m×n matrix; [] for the size that fits", "", false),
    f!(MAT, "repmat", "repmat(A, m, n) | repmat(A, [m n]) | repmat(A, n)", "A tiled m times down and n across", "", false),
    f!(MAT, "fliplr", "fliplr(A)", "the columns in reverse order", "", false),
    f!(MAT, "flipud", "flipud(A)", "the rows in reverse order", "", false),
    f!(MAT, "norm", "norm(v)", "the Euclidean norm", "", true),
    f!(MAT, "cross", "cross(a, b)", "the cross product of two 3-vectors", "Eq. 2.12", true),
    f!(MAT, "dot", "dot(a, b)", "the dot product", "", true),
    f!(MAT, "diag", "diag(v) | diag(A)", "a diagonal matrix, or the diagonal of a matrix", "", false),
    f!(MAT, "linspace", "linspace(a, b, n)", "n equally spaced values from a to b", "", false),
    f!(MAT, "size", "size(A)", "[rows cols] (of a string too: 1 x its length)", "", flags: &[], keys: &[], Data, true),
    f!(MAT, "numel", "numel(A)", "the number of elements (a string's characters)", "", flags: &[], keys: &[], Data, true),
    f!(MAT, "length", "length(A)", "the larger dimension (a string's length)", "", flags: &[], keys: &[], Data, true),
    f!(MAT, "numrows", "numrows(A)", "the number of rows", "", false),
    f!(MAT, "numcols", "numcols(A)", "the number of columns", "", false),
    f!(MAT, "isempty", "isempty(A)", "1 if A (a matrix, a string, an expression) has no elements", "", flags: &[], keys: &[], Data, true),
    f!(MAT, "class", "class(x)", "the kind of a value: double, sym, char, SE3 …", "", flags: &[], keys: &[], Data, true),
    f!(OUT, "disp", "disp(x)", "prints a value without its name", "", flags: &[], keys: &[], Data, true),
    f!(OUT, "display", "display(x)", "prints a value without its name", "", flags: &[], keys: &[], Data, true),
    f!(OUT, "fprintf", "fprintf(format, x, …)", "prints formatted text (%d %i %u %f %e %g %s %c %x, MATLAB's recycling)", "", flags: &[], keys: &[], Data, false),
    f!(OUT, "sprintf", "s = sprintf(format, x, …)", "formatted text as a string", "", flags: &[], keys: &[], Data, false),
    f!(OUT, "num2str", "num2str(x)", "a number as text", "", false),
    f!(PLOT, "trplot", "trplot(T, 'frame', 'A', 'color', 'b', …)", "draws a 3D coordinate frame", "Fig. 2.13", flags: PLOT_FLAGS, keys: PLOT_KEYS, Options, false),
    f!(PLOT, "trplot2", "trplot2(T, 'frame', 'A', 'color', 'b', …)", "draws a 2D coordinate frame", "Fig. 2.8", flags: PLOT_FLAGS, keys: PLOT_KEYS, Options, false),
    f!(PLOT, "tranimate", "tranimate(T1, T2, 'fps', 10, 'nsteps', 50)", "an animated SVG of a frame moving from T1 to T2", "Fig. 2.17", flags: ANIM_FLAGS, keys: ANIM_KEYS, Options, false),
    f!(PLOT, "tranimate2", "tranimate2(T1, T2)", "an animated SVG of a 2D frame moving from T1 to T2", "", flags: ANIM_FLAGS, keys: ANIM_KEYS, Options, false),
    f!(PLOT, "plot_point", "plot_point(p, 'ko', 'label', 'P')", "draws points with a line style and labels", "Fig. 2.8", flags: &[], keys: &[], Data, false),
    f!(PLOT, "plot", "plot(x, y, 'r--', 'LineWidth', 2)", "a 2D line through points (replaces the figure's contents unless hold on)", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "plot3", "plot3(x, y, z, 'ko')", "a 3D line through points (replaces the figure's contents unless hold on)", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "line", "line(x, y, z)", "adds a line through points to the figure", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "axis", "axis([xmin xmax ymin ymax zmin zmax]) | axis equal", "the figure's axis limits, or a setting", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "view", "view(az, el) | view(3) | view(2)", "the 3D viewpoint in degrees (default -37.5, 30)", "", false),
    f!(PLOT, "xlabel", "xlabel('x')", "the x-axis label", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "ylabel", "ylabel('y')", "the y-axis label", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "zlabel", "zlabel('z')", "the z-axis label", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "title", "title('text')", "the figure's title", "", flags: &[], keys: &[], Data, false),
    f!(PLOT, "plotvol", "plotvol([xmin xmax ymin ymax zmin zmax])", "starts a figure with these axis limits", "", false),
    f!(PLOT, "tripleangle", "tripleangle | tripleangle('eul') | tripleangle('rpy', 'xyz') | tripleangle('ZXZ', [a b c], 'deg')", "writes an interactive page (sliders, the frame in 3D, R and q live, the singular mark) and prints its path", "Fig. 2.14", flags: &["deg"], keys: &[], Data, false),
];

/// The function called `name`.
pub fn lookup(name: &str) -> Option<&'static Function> {
    FUNCTIONS.iter().find(|f| f.name == name)
}

/// The name closest to a misspelt one, for "did you mean".
pub fn nearest(name: &str) -> Option<&'static str> {
    let dist = |a: &str, b: &str| -> usize {
        let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.iter().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, cb) in b.iter().enumerate() {
                let cur = row[j + 1];
                row[j + 1] = (prev + (ca != cb) as usize).min(row[j] + 1).min(cur + 1);
                prev = cur;
            }
        }
        row[b.len()]
    };
    FUNCTIONS
        .iter()
        .map(|f| (dist(&name.to_lowercase(), &f.name.to_lowercase()), f.name))
        .filter(|(d, _)| *d <= 2)
        .min()
        .map(|(_, n)| n)
}

/// Checks a call's string options against the declaration: each must be a flag or key the
/// function takes, given after the values, and at most one rpy order.
pub fn check_options(f: &Function, args: &[(Value, Span)], at: Span) -> R<()> {
    if f.strings == Strings::Data {
        return Ok(());
    }
    let is = |s: &str, list: &[&str]| list.iter().any(|o| o.eq_ignore_ascii_case(s));
    let mut order: Option<(&str, Span)> = None;
    let mut last_value = None;
    let mut first_option = None;
    let mut i = 0;
    while i < args.len() {
        match &args[i].0 {
            Value::Str(s) if is(s, f.keys) => {
                first_option.get_or_insert(i);
                i += 2;
                continue;
            }
            Value::Str(s) if is(s, f.flags) => {
                first_option.get_or_insert(i);
                if is(s, RPY_ORDERS) {
                    if let Some((o, _)) = order.filter(|(o, _)| !o.eq_ignore_ascii_case(s)) {
                        return err(
                            args[i].1,
                            format!("{}: two orders, '{o}' and '{s}': give one", f.name),
                        );
                    }
                    order = Some((s.as_str(), args[i].1));
                }
            }
            Value::Str(s) => {
                let takes: Vec<String> = f
                    .flags
                    .iter()
                    .chain(f.keys)
                    .map(|o| format!("'{o}'"))
                    .collect();
                let hint = if takes.is_empty() {
                    "it takes no options".to_string()
                } else {
                    format!("it takes {}", takes.join(", "))
                };
                return err(
                    args[i].1,
                    format!("{}: unknown option '{s}' ({hint})", f.name),
                );
            }
            _ => last_value = Some(i),
        }
        i += 1;
    }
    if let (Some(o), Some(v)) = (first_option, last_value) {
        if o < v {
            let Value::Str(s) = &args[o].0 else {
                unreachable!("an option is a string")
            };
            return err(
                args[o].1,
                format!(
                    "{}: the option '{s}' must come after the values ({})",
                    f.name, f.usage
                ),
            );
        }
    }
    let _ = at;
    Ok(())
}

/// What `help name` prints.
pub fn help(name: &str) -> Option<String> {
    let f = lookup(name)?;
    let mut s = format!(" {}  {}\n\n    {}\n", f.name, f.summary, f.usage);
    if !f.flags.is_empty() || !f.keys.is_empty() {
        let o: Vec<String> = f
            .flags
            .iter()
            .map(|o| format!("'{o}'"))
            .chain(f.keys.iter().map(|k| format!("'{k}', value")))
            .collect();
        s.push_str(&format!("\n    Options: {}\n", o.join(", ")));
    }
    if f.symbolic {
        s.push_str("\n    Takes symbolic arguments too (syms).\n");
    }
    if !f.source.is_empty() {
        s.push_str(&format!("\n    See the chapter: {}.\n", f.source));
    }
    Some(s)
}

/// What `help` alone prints: every function, by group.
pub fn help_index() -> String {
    let mut out = String::from(" Functions (help NAME for one):\n");
    let mut group = "";
    for f in FUNCTIONS {
        if f.group != group {
            group = f.group;
            out.push_str(&format!("\n {group}\n"));
        }
        out.push_str(&format!("   {:<15} {}\n", f.name, f.summary));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    /// The names of the match arms `"a" | "b" => …` in a source file.
    fn arm_names(src: &str) -> BTreeSet<String> {
        let mut out = BTreeSet::new();
        let mut pending = String::new();
        for line in src.lines() {
            let t = line.trim();
            if !(t.starts_with('"') || (t.starts_with("| \"") && !pending.is_empty())) {
                pending.clear();
                continue;
            }
            pending.push_str(t);
            pending.push(' ');
            if let Some((head, _)) = pending.split_once("=>") {
                let names: Vec<&str> = head.split('|').map(str::trim).collect();
                if names
                    .iter()
                    .all(|n| n.len() > 2 && n.starts_with('"') && n.ends_with('"'))
                {
                    out.extend(names.iter().map(|n| n.trim_matches('"').to_string()));
                }
                pending.clear();
            }
        }
        out
    }

    #[test]
    fn every_function_is_declared_once_with_the_sides_it_has() {
        let mut seen = BTreeSet::new();
        for f in FUNCTIONS {
            assert!(seen.insert(f.name), "{} declared twice", f.name);
        }
        // The numeric side answers for every declared name, and for no other.
        let mut numeric = arm_names(include_str!("builtins.rs"));
        numeric.extend(arm_names(include_str!("numeric.rs")));
        assert!(numeric.len() > 100 && numeric.contains("tr2rpy") && numeric.contains("abs"));
        let own: BTreeSet<String> = super::super::symbolic::SESSION_FUNCTIONS
            .iter()
            .map(|s| s.to_string())
            .collect();
        for n in &numeric {
            assert!(
                lookup(n).is_some(),
                "builtins.rs answers for '{n}', which is not declared"
            );
        }
        for f in FUNCTIONS {
            assert!(
                numeric.contains(f.name) || own.contains(f.name),
                "'{}' is declared but nothing answers for it",
                f.name
            );
        }
        // The symbolic side is there exactly where it is declared.
        let at = Span { line: 1, col: 1 };
        let classes = super::super::symbolic::SYMBOLIC_CLASSES;
        for f in FUNCTIONS
            .iter()
            .filter(|f| !own.contains(f.name) && !classes.contains(&f.name))
        {
            let has = !matches!(pose_sym::symbolic::call(f.name, &[], at), Ok(None));
            assert_eq!(has, f.symbolic, "'{}': symbolic side", f.name);
        }
        for f in FUNCTIONS.iter().filter(|f| own.contains(f.name)) {
            assert!(
                f.symbolic,
                "'{}' is the session's symbolic function",
                f.name
            );
        }
    }

    #[test]
    fn options_are_checked_against_the_declaration() {
        let at = Span { line: 1, col: 1 };
        let n = |x: f64| (super::super::value::scalar(x), at);
        let s = |x: &str| (Value::Str(x.into()), at);
        let rotx = lookup("rotx").unwrap();
        assert!(check_options(rotx, &[n(30.0), s("deg")], at).is_ok());
        let e = check_options(rotx, &[n(30.0), s("degrees")], at).unwrap_err();
        assert!(e
            .message
            .contains("unknown option 'degrees' (it takes 'deg', 'rad')"));
        let e = check_options(lookup("det").unwrap(), &[n(1.0), s("deg")], at).unwrap_err();
        assert!(e.message.contains("it takes no options"), "{e}");
        let e = check_options(rotx, &[s("deg"), n(30.0)], at).unwrap_err();
        assert!(e.message.contains("must come after the values"), "{e}");
        let rpy = lookup("tr2rpy").unwrap();
        let e = check_options(rpy, &[n(1.0), s("xyz"), s("zyx")], at).unwrap_err();
        assert!(e.message.contains("two orders"), "{e}");
        assert!(check_options(rpy, &[n(1.0), s("xyz"), s("deg")], at).is_ok());
        let tr = lookup("trplot").unwrap();
        assert!(check_options(tr, &[n(1.0), s("frame"), s("A"), s("rgb")], at).is_ok());
    }

    #[test]
    fn help_says_what_a_function_is() {
        let h = help("rotx").unwrap();
        assert!(h.contains("R = rotx(theta)") && h.contains("'deg'") && h.contains("symbolic"));
        assert!(help("nope").is_none());
        assert_eq!(nearest("rotz_"), Some("rotz"));
        let all = help_index();
        assert!(FUNCTIONS.iter().all(|f| all.contains(f.name)));
    }
}
