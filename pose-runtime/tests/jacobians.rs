//! The generated Jacobians against forward-mode automatic differentiation of the *value*
//! kernels: a dual number implements `Real`, so `compose::<Dual>(x, exp::<Dual>(ε eᵢ))` is
//! x ⊕ εeᵢ exactly to first order, and the result's ε-part, read in the result's tangent
//! (vee(c⁻¹·ċ), written out below per group), is column i of the Jacobian the convention
//! defines. Also central differences for exp and log at the small-angle and near-π ends,
//! 10,000 random inputs per kernel, and the identities Ad(a·b) = Ad(a)·Ad(b),
//! Jr(ξ) = Jl(−ξ), Jr⁻¹·Jr = I numerically.

use pose_runtime::kernels as k;
use pose_runtime::{lanes::Lanes, Real};
use std::f64::consts::PI;
use std::ops::{Add, Div, Mul, Neg, Sub};

const N: usize = 10_000;
const TOL: f64 = 1e-10;

/// A dual number v + d ε, ε² = 0.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
struct D {
    v: f64,
    d: f64,
}

impl D {
    fn c(v: f64) -> D {
        D { v, d: 0.0 }
    }
}

impl Add for D {
    type Output = D;
    fn add(self, o: D) -> D {
        D {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}
impl Sub for D {
    type Output = D;
    fn sub(self, o: D) -> D {
        D {
            v: self.v - o.v,
            d: self.d - o.d,
        }
    }
}
impl Mul for D {
    type Output = D;
    fn mul(self, o: D) -> D {
        D {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}
impl Div for D {
    type Output = D;
    fn div(self, o: D) -> D {
        D {
            v: self.v / o.v,
            d: (self.d * o.v - self.v * o.d) / (o.v * o.v),
        }
    }
}
impl Neg for D {
    type Output = D;
    fn neg(self) -> D {
        D {
            v: -self.v,
            d: -self.d,
        }
    }
}

impl Lanes for D {
    type Mask = bool;
    fn lit(v: f64) -> D {
        D::c(v)
    }
    fn sin(self) -> D {
        D {
            v: self.v.sin(),
            d: self.d * self.v.cos(),
        }
    }
    fn cos(self) -> D {
        D {
            v: self.v.cos(),
            d: -self.d * self.v.sin(),
        }
    }
    fn abs(self) -> D {
        if self.v < 0.0 {
            -self
        } else {
            self
        }
    }
    fn cos_sqrt(self) -> D {
        // d cos √x/dx = −(sin √x/√x)/2.
        D {
            v: Lanes::cos_sqrt(self.v),
            d: -self.d * Lanes::sinc_sqrt(self.v) / 2.0,
        }
    }
    fn sinc_sqrt(self) -> D {
        // d (sin √x/√x)/dx = (cos √x − sin √x/√x)/(2x), or its series near 0.
        let x = self.v;
        let g = if x.abs() < 1e-3 {
            -1.0 / 6.0 + x / 60.0 - x * x / 2520.0
        } else {
            (Lanes::cos_sqrt(x) - Lanes::sinc_sqrt(x)) / (2.0 * x)
        };
        D {
            v: Lanes::sinc_sqrt(x),
            d: self.d * g,
        }
    }
    fn atan1p_sqrt(self, y: D) -> D {
        // F = atan(√x/(1 + y))/√x: ∂F/∂y = −1/((1 + y)² + x), and ∂F/∂x =
        // ((1 + y)/((1 + y)² + x) − F)/(2x), or r³ times g′'s series at u = x/(1 + y)² near 0.
        let (x, d1) = (self.v, 1.0 + y.v);
        let f = Lanes::atan1p_sqrt(x, y.v);
        let q = d1 * d1 + x;
        let u = x / (d1 * d1);
        let fx = if u.abs() < 1e-3 {
            (-1.0 / 3.0 + u * (2.0 / 5.0 - u * (3.0 / 7.0 - u * (4.0 / 9.0 - u * 5.0 / 11.0))))
                / (d1 * d1 * d1)
        } else {
            (d1 / q - f) / (2.0 * x)
        };
        D {
            v: f,
            d: self.d * fx - y.d / q,
        }
    }
    fn lt_mask(self, o: D) -> bool {
        self.v < o.v
    }
    fn le_mask(self, o: D) -> bool {
        self.v <= o.v
    }
    fn gt_mask(self, o: D) -> bool {
        self.v > o.v
    }
    fn ge_mask(self, o: D) -> bool {
        self.v >= o.v
    }
    fn eq_mask(self, o: D) -> bool {
        self.v == o.v
    }
    fn ne_mask(self, o: D) -> bool {
        self.v != o.v
    }
    fn sqrt(self) -> D {
        let s = self.v.sqrt();
        D {
            v: s,
            d: self.d / (2.0 * s),
        }
    }
    fn atan2(self, x: D) -> D {
        let r2 = self.v * self.v + x.v * x.v;
        D {
            v: self.v.atan2(x.v),
            d: (x.v * self.d - self.v * x.d) / r2,
        }
    }
    fn select(m: bool, a: D, b: D) -> D {
        if m {
            a
        } else {
            b
        }
    }
}

impl Real for D {
    fn to_f64(self) -> f64 {
        self.v
    }
    fn tan(self) -> D {
        let t = self.v.tan();
        D {
            v: t,
            d: self.d * (1.0 + t * t),
        }
    }
    fn asin(self) -> D {
        D {
            v: self.v.asin(),
            d: self.d / (1.0 - self.v * self.v).sqrt(),
        }
    }
    fn acos(self) -> D {
        D {
            v: self.v.acos(),
            d: -self.d / (1.0 - self.v * self.v).sqrt(),
        }
    }
    fn sign(self) -> D {
        D::c(if self.v > 0.0 {
            1.0
        } else if self.v < 0.0 {
            -1.0
        } else {
            0.0
        })
    }
    fn min(self, o: D) -> D {
        if o.v < self.v {
            o
        } else {
            self
        }
    }
    fn max(self, o: D) -> D {
        if o.v > self.v {
            o
        } else {
            self
        }
    }
}

struct Rng(u64);
impl Rng {
    fn f(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// A rotation vector of angle in [0, π) (or the given angle) about a random axis.
    fn rotvec(&mut self, angle: Option<f64>) -> [f64; 3] {
        loop {
            let v = [self.f(-1.0, 1.0), self.f(-1.0, 1.0), self.f(-1.0, 1.0)];
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 && n <= 1.0 {
                let a = angle.unwrap_or_else(|| self.f(0.0, PI - 1e-6));
                return v.map(|x| x / n * a);
            }
        }
    }
}

fn lift(v: &[f64]) -> Vec<D> {
    v.iter().map(|x| D::c(*x)).collect()
}

fn unit(n: usize, i: usize) -> Vec<D> {
    (0..n)
        .map(|j| D {
            v: 0.0,
            d: if i == j { 1.0 } else { 0.0 },
        })
        .collect()
}

fn qmul(a: &[f64], b: &[f64]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

fn conj(q: &[f64]) -> [f64; 4] {
    [q[0], -q[1], -q[2], -q[3]]
}

/// 2·vec(q* ⊗ q̇).
fn qtan(q: &[f64], dq: &[f64]) -> Vec<f64> {
    qmul(&conj(q), dq)[1..].iter().map(|x| 2.0 * x).collect()
}

/// Rᵀ·v for a row-major 3×3 R.
fn rtv(r: &[f64], v: &[f64]) -> Vec<f64> {
    (0..3)
        .map(|i| (0..3).map(|k| r[3 * k + i] * v[k]).sum())
        .collect()
}

/// vee(Rᵀ·Ṙ).
fn rtan(r: &[f64], dr: &[f64]) -> Vec<f64> {
    let m = |i: usize, j: usize| (0..3).map(|k| r[3 * k + i] * dr[3 * k + j]).sum::<f64>();
    vec![
        0.5 * (m(2, 1) - m(1, 2)),
        0.5 * (m(0, 2) - m(2, 0)),
        0.5 * (m(1, 0) - m(0, 1)),
    ]
}

/// One group: its value kernels over any `Real`, and how a change of an element is read in
/// its tangent at that element.
trait Group {
    const NAME: &'static str;
    const DIM: usize;
    const PT: usize;
    fn compose<T: Real>(a: &[T], b: &[T]) -> Vec<T>;
    fn inverse<T: Real>(a: &[T]) -> Vec<T>;
    fn act<T: Real>(a: &[T], p: &[T]) -> Vec<T>;
    fn exp<T: Real>(v: &[T]) -> Vec<T>;
    fn log<T: Real>(a: &[T]) -> Vec<T>;
    /// The tangent coordinates of ċ at c: vee(c⁻¹·ċ).
    fn tangent(c: &[f64], dc: &[f64]) -> Vec<f64>;
    /// x ⊕ εeᵢ to first order, exactly.
    fn perturb(x: &[f64], i: usize) -> Vec<D> {
        Self::compose(&lift(x), &Self::exp(&unit(Self::DIM, i)))
    }
}

macro_rules! group {
    ($ty:ident, $name:literal, $n:literal, $dim:literal, $pt:literal, $compose:ident, $inverse:ident, $act:ident, $exp:ident, $log:ident, |$c:ident, $dc:ident| $tangent:expr) => {
        struct $ty;
        impl Group for $ty {
            const NAME: &'static str = $name;
            const DIM: usize = $dim;
            const PT: usize = $pt;
            fn compose<T: Real>(a: &[T], b: &[T]) -> Vec<T> {
                k::$compose(&arr2::<T, $n>(a), &arr2::<T, $n>(b)).to_vec()
            }
            fn inverse<T: Real>(a: &[T]) -> Vec<T> {
                k::$inverse(&arr2::<T, $n>(a)).to_vec()
            }
            fn act<T: Real>(a: &[T], p: &[T]) -> Vec<T> {
                k::$act(&arr2::<T, $n>(a), &arr2::<T, $pt>(p)).to_vec()
            }
            fn exp<T: Real>(v: &[T]) -> Vec<T> {
                k::$exp(&arr2::<T, $dim>(v)).to_vec()
            }
            fn log<T: Real>(a: &[T]) -> Vec<T> {
                k::$log(&arr2::<T, $n>(a)).to_vec()
            }
            fn tangent($c: &[f64], $dc: &[f64]) -> Vec<f64> {
                $tangent
            }
        }
    };
}

fn arr2<T: Copy, const K: usize>(v: &[T]) -> [T; K] {
    core::array::from_fn(|i| v[i])
}

struct So2;
impl Group for So2 {
    const NAME: &'static str = "so2";
    const DIM: usize = 1;
    const PT: usize = 2;
    fn compose<T: Real>(a: &[T], b: &[T]) -> Vec<T> {
        k::so2_compose(&arr2(a), &arr2(b)).to_vec()
    }
    fn inverse<T: Real>(a: &[T]) -> Vec<T> {
        k::so2_inverse(&arr2(a)).to_vec()
    }
    fn act<T: Real>(a: &[T], p: &[T]) -> Vec<T> {
        k::so2_act(&arr2(a), &arr2(p)).to_vec()
    }
    fn exp<T: Real>(v: &[T]) -> Vec<T> {
        k::so2_exp(v[0]).to_vec()
    }
    fn log<T: Real>(a: &[T]) -> Vec<T> {
        vec![k::so2_log(&arr2(a))]
    }
    fn tangent(c: &[f64], dc: &[f64]) -> Vec<f64> {
        vec![c[0] * dc[1] - c[1] * dc[0]]
    }
}

group!(
    Se2,
    "se2",
    4,
    3,
    2,
    se2_compose,
    se2_inverse,
    se2_act,
    se2_exp,
    se2_log,
    |c, dc| {
        let r = [c[0], -c[1], 0.0, c[1], c[0], 0.0, 0.0, 0.0, 1.0];
        let mut v = rtv(&r, &[dc[2], dc[3], 0.0])[..2].to_vec();
        v.push(c[0] * dc[1] - c[1] * dc[0]);
        v
    }
);
group!(
    So3,
    "so3",
    9,
    3,
    3,
    so3_compose,
    so3_inverse,
    so3_act,
    so3_exp,
    so3_log,
    |c, dc| rtan(c, dc)
);
group!(
    Se3,
    "se3",
    12,
    6,
    3,
    se3_compose,
    se3_inverse,
    se3_act,
    se3_exp,
    se3_log,
    |c, dc| {
        let mut v = rtv(c, &dc[9..12]);
        v.extend(rtan(c, dc));
        v
    }
);
group!(
    Quat,
    "quat",
    4,
    3,
    3,
    quat_compose,
    quat_inverse,
    quat_act,
    quat_exp,
    quat_log,
    |c, dc| qtan(c, dc)
);
group!(
    Vq,
    "vq",
    7,
    6,
    3,
    vq_compose,
    vq_inverse,
    vq_act,
    vq_exp,
    vq_log,
    |c, dc| {
        let r = k::quat_to_matrix(&arr2::<f64, 4>(&c[3..7]));
        let mut v = rtv(&r, &dc[..3]);
        v.extend(qtan(&c[3..7], &dc[3..7]));
        v
    }
);
group!(
    Udq,
    "udq",
    8,
    6,
    3,
    udq_compose,
    udq_inverse,
    udq_act,
    udq_exp,
    udq_log,
    |c, dc| {
        // c⁻¹ ⊗ ċ = (r*ṙ, r*ḋ + d*ṙ): ω = 2 vec(r*ṙ), v = 2 vec(r*ḋ + d*ṙ).
        let (r, d) = (&c[..4], &c[4..]);
        let a = qmul(&conj(r), &dc[4..]);
        let b = qmul(&conj(d), &dc[..4]);
        let mut v: Vec<f64> = (1..4).map(|i| 2.0 * (a[i] + b[i])).collect();
        v.extend(qtan(r, &dc[..4]));
        v
    }
);

/// A kernel by name on flat buffers (`pose_runtime::kernels::BY_NAME`).
fn call(name: &str, x: &[f64]) -> Vec<f64> {
    let (_, nin, nout, f) = k::BY_NAME
        .iter()
        .find(|(n, ..)| *n == name)
        .unwrap_or_else(|| panic!("no kernel {name}"));
    assert_eq!(*nin, x.len(), "{name} input length");
    let mut out = vec![0.0; *nout];
    assert!(f(x, &mut out));
    out
}

fn dual_part(v: &[D]) -> Vec<f64> {
    v.iter().map(|x| x.d).collect()
}

fn value(v: &[D]) -> Vec<f64> {
    v.iter().map(|x| x.v).collect()
}

/// The Jacobian (rows × dim, row-major) whose column i is `col(i)`.
fn jacobian(rows: usize, cols: usize, col: impl Fn(usize) -> Vec<f64>) -> Vec<f64> {
    let c: Vec<Vec<f64>> = (0..cols).map(col).collect();
    (0..rows)
        .flat_map(|r| c.iter().map(move |v| v[r]).collect::<Vec<_>>())
        .collect()
}

#[track_caller]
fn close(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(g.is_finite(), "{what}: entry {i} is {g}");
        assert!(
            (g - w).abs() <= tol * (1.0 + w.abs()),
            "{what}: entry {i}: generated {g}, reference {w} (diff {:e})\n got  {got:?}\n want {want:?}",
            (g - w).abs()
        );
    }
}

fn element<G: Group>(rng: &mut Rng) -> Vec<f64> {
    G::exp(&tangent::<G>(rng, None))
}

fn tangent<G: Group>(rng: &mut Rng, angle: Option<f64>) -> Vec<f64> {
    let w = rng.rotvec(angle);
    match G::DIM {
        1 => vec![angle.unwrap_or_else(|| rng.f(-PI + 1e-6, PI - 1e-6))],
        3 if G::PT == 2 => vec![
            rng.f(-2.0, 2.0),
            rng.f(-2.0, 2.0),
            angle.unwrap_or_else(|| rng.f(-PI + 1e-6, PI - 1e-6)),
        ],
        3 => w.to_vec(),
        _ => vec![
            rng.f(-2.0, 2.0),
            rng.f(-2.0, 2.0),
            rng.f(-2.0, 2.0),
            w[0],
            w[1],
            w[2],
        ],
    }
}

fn split(out: &[f64], sizes: &[usize]) -> Vec<Vec<f64>> {
    let mut at = 0;
    sizes
        .iter()
        .map(|n| {
            let v = out[at..at + n].to_vec();
            at += n;
            v
        })
        .collect()
}

fn check_group<G: Group>(n: usize) {
    let mut rng = Rng(0x5eed ^ G::DIM as u64 ^ ((G::NAME.len() as u64) << 8));
    let dim = G::DIM;
    let sz = G::exp(&vec![0.0; dim]).len();
    let pre = G::NAME;
    for case in 0..n {
        let a = element::<G>(&mut rng);
        let b = element::<G>(&mut rng);
        let p: Vec<f64> = (0..G::PT).map(|_| rng.f(-2.0, 2.0)).collect();
        // compose
        let out = split(
            &call(
                &format!("{pre}_compose_with_jacobians"),
                &[a.clone(), b.clone()].concat(),
            ),
            &[sz, dim * dim, dim * dim],
        );
        let c = G::compose(&a, &b);
        close(
            &format!("{pre} compose value, case {case}"),
            &out[0],
            &c,
            1e-14,
        );
        let ja = jacobian(dim, dim, |i| {
            G::tangent(&c, &dual_part(&G::compose(&G::perturb(&a, i), &lift(&b))))
        });
        let jb = jacobian(dim, dim, |i| {
            G::tangent(&c, &dual_part(&G::compose(&lift(&a), &G::perturb(&b, i))))
        });
        close(
            &format!("{pre} compose J_a, case {case}"),
            &out[1],
            &ja,
            TOL,
        );
        close(
            &format!("{pre} compose J_b, case {case}"),
            &out[2],
            &jb,
            TOL,
        );
        // between
        let out = split(
            &call(
                &format!("{pre}_between_with_jacobians"),
                &[a.clone(), b.clone()].concat(),
            ),
            &[sz, dim * dim, dim * dim],
        );
        let between = |x: &[D], y: &[D]| G::compose(&G::inverse(x), y);
        let c = value(&between(&lift(&a), &lift(&b)));
        close(
            &format!("{pre} between value, case {case}"),
            &out[0],
            &c,
            1e-13,
        );
        let ja = jacobian(dim, dim, |i| {
            G::tangent(&c, &dual_part(&between(&G::perturb(&a, i), &lift(&b))))
        });
        let jb = jacobian(dim, dim, |i| {
            G::tangent(&c, &dual_part(&between(&lift(&a), &G::perturb(&b, i))))
        });
        close(
            &format!("{pre} between J_a, case {case}"),
            &out[1],
            &ja,
            TOL,
        );
        close(
            &format!("{pre} between J_b, case {case}"),
            &out[2],
            &jb,
            TOL,
        );
        // inverse
        let out = split(
            &call(&format!("{pre}_inverse_with_jacobian"), &a),
            &[sz, dim * dim],
        );
        let c = G::inverse(&a);
        close(
            &format!("{pre} inverse value, case {case}"),
            &out[0],
            &c,
            1e-14,
        );
        let j = jacobian(dim, dim, |i| {
            G::tangent(&c, &dual_part(&G::inverse(&G::perturb(&a, i))))
        });
        close(&format!("{pre} inverse J, case {case}"), &out[1], &j, TOL);
        // act
        let pt = G::PT;
        let out = split(
            &call(
                &format!("{pre}_act_with_jacobians"),
                &[a.clone(), p.clone()].concat(),
            ),
            &[pt, pt * dim, pt * pt],
        );
        close(
            &format!("{pre} act value, case {case}"),
            &out[0],
            &G::act(&a, &p),
            1e-14,
        );
        let ja = jacobian(pt, dim, |i| {
            dual_part(&G::act(&G::perturb(&a, i), &lift(&p)))
        });
        let jp = jacobian(pt, pt, |i| {
            dual_part(&G::act(&lift(&a), &{
                let mut q = lift(&p);
                q[i].d = 1.0;
                q
            }))
        });
        close(&format!("{pre} act J_a, case {case}"), &out[1], &ja, TOL);
        close(&format!("{pre} act J_p, case {case}"), &out[2], &jp, TOL);
        // adjoint: a·Exp(δ) = Exp(Ad(a) δ)·a, i.e. Ad(a) δ = tangent at a of d/dε (a·Exp(εδ)·a⁻¹) at e.
        let ad = call(&format!("{pre}_adjoint"), &a);
        let e = G::exp(&vec![0.0; dim]);
        let want = jacobian(dim, dim, |i| {
            G::tangent(
                &e,
                &dual_part(&G::compose(&G::perturb(&a, i), &lift(&G::inverse(&a)))),
            )
        });
        close(&format!("{pre} adjoint, case {case}"), &ad, &want, TOL);
        // exp and log at a random tangent
        let xi = tangent::<G>(&mut rng, None);
        check_exp_log::<G>(&xi, &format!("case {case}"));
    }
}

fn check_exp_log<G: Group>(xi: &[f64], what: &str) {
    let pre = G::NAME;
    let dim = G::DIM;
    let sz = G::exp(&vec![0.0; dim]).len();
    let out = split(
        &call(&format!("{pre}_exp_with_jacobian"), xi),
        &[sz, dim * dim],
    );
    let c = G::exp(xi);
    close(&format!("{pre} exp value, {what}"), &out[0], &c, 1e-14);
    let j = jacobian(dim, dim, |i| {
        let mut x = lift(xi);
        x[i].d = 1.0;
        G::tangent(&c, &dual_part(&G::exp(&x)))
    });
    close(&format!("{pre} exp Jr, {what} xi={xi:?}"), &out[1], &j, TOL);
    let jr = call(
        &format!("{pre}_right_jacobian")
            .replace("quat_", "so3_")
            .replace("vq_", "se3_")
            .replace("udq_", "se3_"),
        xi,
    );
    close(
        &format!("{pre} right_jacobian, {what}"),
        &jr,
        &out[1],
        1e-12,
    );
    let a = c;
    let out = split(
        &call(&format!("{pre}_log_with_jacobian"), &a),
        &[dim, dim * dim],
    );
    let l = G::log(&a);
    close(&format!("{pre} log value, {what}"), &out[0], &l, 1e-14);
    let j = jacobian(dim, dim, |i| dual_part(&G::log(&G::perturb(&a, i))));
    close(
        &format!("{pre} log Jr⁻¹, {what} xi={xi:?}"),
        &out[1],
        &j,
        TOL,
    );
}

#[test]
fn so2_jacobians_match_dual_numbers() {
    check_group::<So2>(N);
}

#[test]
fn se2_jacobians_match_dual_numbers() {
    check_group::<Se2>(N);
}

#[test]
fn so3_jacobians_match_dual_numbers() {
    check_group::<So3>(N);
}

#[test]
fn se3_jacobians_match_dual_numbers() {
    check_group::<Se3>(N);
}

#[test]
fn quaternion_jacobians_match_dual_numbers() {
    check_group::<Quat>(N);
}

#[test]
fn vq_jacobians_match_dual_numbers() {
    check_group::<Vq>(N);
}

#[test]
fn dual_quaternion_jacobians_match_dual_numbers() {
    check_group::<Udq>(N);
}

/// θ at the ends where the closed forms are 0/0 or near their singularity.
const ANGLES: [f64; 6] = [0.0, 1e-12, 1e-8, 1e-4, 1.0, PI - 1e-10];

fn check_angles<G: Group>() {
    let mut rng = Rng(77);
    for a in ANGLES {
        for _ in 0..20 {
            let xi = tangent::<G>(&mut rng, Some(a));
            check_exp_log::<G>(&xi, &format!("θ = {a:e}"));
            check_central::<G>(&xi, a);
        }
    }
}

/// `x` with the sign of its quaternion part made to agree with `near`'s (q and −q are the
/// same rotation; a conversion near a half turn may pick either).
fn align<G: Group>(mut x: Vec<f64>, near: &[f64]) -> Vec<f64> {
    let (q, all) = match G::NAME {
        "quat" => (0..4, false),
        "vq" => (3..7, false),
        "udq" => (0..4, true),
        _ => return x,
    };
    let dot: f64 = q.clone().map(|i| x[i] * near[i]).sum();
    if dot < 0.0 {
        let r = if all { 0..x.len() } else { q };
        for i in r {
            x[i] = -x[i];
        }
    }
    x
}

/// Central differences of exp and log (step 1e-6), read in the tangent the same way: an
/// independent check of the dual-number reference itself.
fn check_central<G: Group>(xi: &[f64], angle: f64) {
    let pre = G::NAME;
    let dim = G::DIM;
    let h = 1e-6;
    let c = G::exp(xi);
    let jr = call(&format!("{pre}_exp_with_jacobian"), xi);
    let jr = &jr[jr.len() - dim * dim..];
    let want = jacobian(dim, dim, |i| {
        let mut p = xi.to_vec();
        let mut m = xi.to_vec();
        p[i] += h;
        m[i] -= h;
        let (cp, cm) = (align::<G>(G::exp(&p), &c), align::<G>(G::exp(&m), &c));
        let d: Vec<f64> = cp
            .iter()
            .zip(&cm)
            .map(|(x, y)| (x - y) / (2.0 * h))
            .collect();
        G::tangent(&c, &d)
    });
    close(
        &format!("{pre} exp Jr by central differences at θ = {angle:e}"),
        jr,
        &want,
        1e-7,
    );
    if angle < 1.0 {
        // log by differences needs room on both sides of x (not at the half turn's cut).
        let jl = call(&format!("{pre}_log_with_jacobian"), &c);
        let jl = &jl[jl.len() - dim * dim..];
        let want = jacobian(dim, dim, |i| {
            let mut d = vec![0.0; dim];
            d[i] = h;
            let p = G::log(&G::compose(&c, &G::exp(&d)));
            d[i] = -h;
            let m = G::log(&G::compose(&c, &G::exp(&d)));
            p.iter().zip(&m).map(|(x, y)| (x - y) / (2.0 * h)).collect()
        });
        close(
            &format!("{pre} log Jr⁻¹ by central differences at θ = {angle:e}"),
            jl,
            &want,
            1e-7,
        );
    }
}

#[test]
fn exp_and_log_jacobians_at_the_singular_angles() {
    check_angles::<So2>();
    check_angles::<Se2>();
    check_angles::<So3>();
    check_angles::<Se3>();
    check_angles::<Quat>();
    check_angles::<Vq>();
    check_angles::<Udq>();
}

#[test]
fn log_jacobian_at_exactly_a_half_turn_is_finite() {
    // Jr⁻¹ at θ = π is finite (D = 1/π²): never NaN.
    let q = [0.0, 0.0, 0.0, 1.0];
    let out = call("quat_log_with_jacobian", &q);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    assert!(
        (out[2] - PI).abs() < 1e-15 || (out[2] + PI).abs() < 1e-15,
        "{out:?}"
    );
    // Jr⁻¹(π z) = I + ½[πz]× + (1/π²)[πz]×²: the (0,0) entry is 1 − 1 = 0.
    assert!(out[3].abs() < 1e-15, "{out:?}");
    let r = [-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0];
    let out = call("so3_log_with_jacobian", &r);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    let t = [-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0];
    let out = call("se3_log_with_jacobian", &t);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    let out = call("se2_log_with_jacobian", &[-1.0, 0.0, 1.0, 2.0]);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
}

fn matmul(a: &[f64], b: &[f64], n: usize) -> Vec<f64> {
    (0..n * n)
        .map(|ij| (0..n).map(|k| a[ij / n * n + k] * b[k * n + ij % n]).sum())
        .collect()
}

fn identities<G: Group>() {
    let mut rng = Rng(99);
    let pre = G::NAME;
    let dim = G::DIM;
    let eye: Vec<f64> = (0..dim * dim)
        .map(|i| if i % (dim + 1) == 0 { 1.0 } else { 0.0 })
        .collect();
    let tan = pre
        .replace("quat", "so3")
        .replace("udq", "se3")
        .replace("vq", "se3");
    for _ in 0..1000 {
        let (a, b) = (element::<G>(&mut rng), element::<G>(&mut rng));
        let ab = call(&format!("{pre}_adjoint"), &G::compose(&a, &b));
        let prod = matmul(
            &call(&format!("{pre}_adjoint"), &a),
            &call(&format!("{pre}_adjoint"), &b),
            dim,
        );
        close(&format!("{pre}: Ad(ab) = Ad(a) Ad(b)"), &ab, &prod, 1e-12);
        let xi = tangent::<G>(&mut rng, None);
        let neg: Vec<f64> = xi.iter().map(|x| -x).collect();
        let jr = call(&format!("{tan}_right_jacobian"), &xi);
        close(
            &format!("{pre}: Jr(ξ) = Jl(−ξ)"),
            &jr,
            &call(&format!("{tan}_left_jacobian"), &neg),
            1e-13,
        );
        let jri = call(&format!("{tan}_right_jacobian_inverse"), &xi);
        close(
            &format!("{pre}: Jr⁻¹ Jr = I"),
            &matmul(&jri, &jr, dim),
            &eye,
            1e-9,
        );
        let jl = call(&format!("{tan}_left_jacobian"), &xi);
        let jli = call(&format!("{tan}_left_jacobian_inverse"), &xi);
        close(
            &format!("{pre}: Jl⁻¹ Jl = I"),
            &matmul(&jli, &jl, dim),
            &eye,
            1e-9,
        );
        // Jl = Ad(Exp ξ)·Jr.
        let ad = call(&format!("{pre}_adjoint"), &G::exp(&xi));
        close(
            &format!("{pre}: Jl = Ad(Exp ξ) Jr"),
            &jl,
            &matmul(&ad, &jr, dim),
            1e-12,
        );
        // ad(ξ) is the derivative of Ad(Exp(tξ)) at t = 0.
        let h = 1e-6;
        let scaled = |t: f64| -> Vec<f64> { xi.iter().map(|x| x * t).collect() };
        let (p, m) = (
            call(&format!("{pre}_adjoint"), &G::exp(&scaled(h))),
            call(&format!("{pre}_adjoint"), &G::exp(&scaled(-h))),
        );
        let d: Vec<f64> = p.iter().zip(&m).map(|(x, y)| (x - y) / (2.0 * h)).collect();
        close(
            &format!("{pre}: ad(ξ)"),
            &call(&format!("{tan}_ad"), &xi),
            &d,
            1e-7,
        );
    }
}

#[test]
fn adjoint_and_jacobian_identities() {
    identities::<So2>();
    identities::<Se2>();
    identities::<So3>();
    identities::<Se3>();
    identities::<Quat>();
    identities::<Vq>();
    identities::<Udq>();
}

/// The split (SymForce Pose3) convention: t ⊕ δt = t + δt, q ⊕ δθ = q·Exp(δθ).
#[test]
fn split_convention_jacobians_match_dual_numbers() {
    let mut rng = Rng(5);
    let perturb = |x: &[f64], i: usize| -> Vec<D> {
        let mut t = lift(&x[..3]);
        let mut q = lift(&x[3..7]);
        if i < 3 {
            t[i].d = 1.0;
        } else {
            q = k::quat_compose(
                &arr2::<D, 4>(&q),
                &k::quat_exp(&arr2::<D, 3>(&unit(3, i - 3))),
            )
            .to_vec();
        }
        t.extend(q);
        t
    };
    let tangent = |c: &[f64], dc: &[f64]| -> Vec<f64> {
        let mut v = dc[..3].to_vec();
        v.extend(qtan(&c[3..7], &dc[3..7]));
        v
    };
    for case in 0..N {
        let (a, b) = (element::<Vq>(&mut rng), element::<Vq>(&mut rng));
        let p: Vec<f64> = (0..3).map(|_| rng.f(-2.0, 2.0)).collect();
        let out = split(
            &call(
                "vq_compose_with_jacobians_split",
                &[a.clone(), b.clone()].concat(),
            ),
            &[7, 36, 36],
        );
        let c = Vq::compose(&a, &b);
        close("split compose value", &out[0], &c, 1e-14);
        let ja = jacobian(6, 6, |i| {
            tangent(&c, &dual_part(&Vq::compose(&perturb(&a, i), &lift(&b))))
        });
        let jb = jacobian(6, 6, |i| {
            tangent(&c, &dual_part(&Vq::compose(&lift(&a), &perturb(&b, i))))
        });
        close(
            &format!("split compose J_a, case {case}"),
            &out[1],
            &ja,
            TOL,
        );
        close(
            &format!("split compose J_b, case {case}"),
            &out[2],
            &jb,
            TOL,
        );
        let out = split(
            &call(
                "vq_between_with_jacobians_split",
                &[a.clone(), b.clone()].concat(),
            ),
            &[7, 36, 36],
        );
        let between = |x: &[D], y: &[D]| Vq::compose(&Vq::inverse(x), y);
        let c = value(&between(&lift(&a), &lift(&b)));
        close("split between value", &out[0], &c, 1e-13);
        let ja = jacobian(6, 6, |i| {
            tangent(&c, &dual_part(&between(&perturb(&a, i), &lift(&b))))
        });
        let jb = jacobian(6, 6, |i| {
            tangent(&c, &dual_part(&between(&lift(&a), &perturb(&b, i))))
        });
        close(
            &format!("split between J_a, case {case}"),
            &out[1],
            &ja,
            TOL,
        );
        close(
            &format!("split between J_b, case {case}"),
            &out[2],
            &jb,
            TOL,
        );
        let out = split(&call("vq_inverse_with_jacobian_split", &a), &[7, 36]);
        let c = Vq::inverse(&a);
        close("split inverse value", &out[0], &c, 1e-14);
        let j = jacobian(6, 6, |i| {
            tangent(&c, &dual_part(&Vq::inverse(&perturb(&a, i))))
        });
        close(&format!("split inverse J, case {case}"), &out[1], &j, TOL);
        let out = split(
            &call(
                "vq_act_with_jacobians_split",
                &[a.clone(), p.clone()].concat(),
            ),
            &[3, 18, 9],
        );
        close("split act value", &out[0], &Vq::act(&a, &p), 1e-14);
        let ja = jacobian(3, 6, |i| dual_part(&Vq::act(&perturb(&a, i), &lift(&p))));
        close(&format!("split act J_a, case {case}"), &out[1], &ja, TOL);
    }
}

pose_codegen::kernel! {
    real = pose_runtime::Real;
    /// A point in the camera frame, with its Jacobians with respect to the pose and the point.
    pub fn camera_point(t: SE3, p: Vec3) -> (Vec3, Mat3x6, Mat3) { with_jacobians(inverse(t) * p, t, p) }
    /// The same through the vector–quaternion pose.
    pub fn camera_point_vq(t: VQPose, p: Vec3) -> (Vec3, Mat3x6, Mat3) { with_jacobians(inverse(t) * p, t, p) }
    /// A relative rotation's Jacobian alone, with respect to the first rotation.
    pub fn relative_rotation_jacobian(a: UnitQuaternion, b: UnitQuaternion) -> Mat3 { jacobian(inverse(a) * b, a) }
    /// The exponential's Jacobian by the chain rule through cos √x and sin √x/√x.
    pub fn exp_chain_rule_jacobian(w: Vec3) -> (UnitQuaternion, Mat3) { with_jacobians(exp(w), w) }
}

/// The chain rule through the exponential's cos √x and sin √x/√x (whose derivative switches
/// to its series near 0) gives the right Jacobian Jr(ω) of the closed form in `pose_sym::lie`
/// (the catalog's `quat_exp_with_jacobian`), at every angle from 0 to π.
#[test]
fn the_exponential_differentiated_is_the_right_jacobian() {
    let mut rng = Rng(5);
    let mut ws: Vec<[f64; 3]> = (0..1000).map(|_| rng.rotvec(None)).collect();
    for th in [
        0.0,
        1e-12,
        1e-8,
        1e-4,
        0.5,
        1.5,
        2.0,
        3.0,
        std::f64::consts::PI - 1e-10,
    ] {
        let a = [0.48f64, -0.6, 0.64];
        ws.push(a.map(|x| x * th));
    }
    for w in &ws {
        let (q, got) = exp_chain_rule_jacobian(w);
        assert_eq!(q, k::quat_exp(w));
        let (_, want) = k::quat_exp_with_jacobian(w);
        close(&format!("d exp(w)/dw at {w:?}"), &got, &want, TOL);
    }
}

/// A user's residual written once, differentiated by the generator (`with_jacobians`).
#[test]
fn users_kernels_with_jacobians_match_dual_numbers() {
    let mut rng = Rng(11);
    for case in 0..N {
        let p: Vec<f64> = (0..3).map(|_| rng.f(-2.0, 2.0)).collect();
        let t = element::<Se3>(&mut rng);
        let f = |t: &[D], p: &[D]| Se3::act(&Se3::inverse(t), p);
        let (v, jt, jp) = camera_point(&arr2(&t), &arr2(&p));
        close(
            &format!("camera_point value, case {case}"),
            &v,
            &Se3::act(&Se3::inverse(&t), &p),
            1e-13,
        );
        let want_t = jacobian(3, 6, |i| dual_part(&f(&Se3::perturb(&t, i), &lift(&p))));
        let want_p = jacobian(3, 3, |i| {
            let mut q = lift(&p);
            q[i].d = 1.0;
            dual_part(&f(&lift(&t), &q))
        });
        close(&format!("camera_point J_T, case {case}"), &jt, &want_t, TOL);
        close(&format!("camera_point J_p, case {case}"), &jp, &want_p, TOL);
        let t = element::<Vq>(&mut rng);
        let f = |t: &[D], p: &[D]| Vq::act(&Vq::inverse(t), p);
        let (_, jt, _) = camera_point_vq(&arr2(&t), &arr2(&p));
        let want_t = jacobian(3, 6, |i| dual_part(&f(&Vq::perturb(&t, i), &lift(&p))));
        close(
            &format!("camera_point_vq J_T, case {case}"),
            &jt,
            &want_t,
            TOL,
        );
        let (a, b) = (element::<Quat>(&mut rng), element::<Quat>(&mut rng));
        let c = Quat::compose(&Quat::inverse(&a), &b);
        let j = relative_rotation_jacobian(&arr2(&a), &arr2(&b));
        let want = jacobian(3, 3, |i| {
            Quat::tangent(
                &c,
                &dual_part(&Quat::compose(
                    &Quat::inverse(&Quat::perturb(&a, i)),
                    &lift(&b),
                )),
            )
        });
        close(
            &format!("relative_rotation_jacobian, case {case}"),
            &j,
            &want,
            TOL,
        );
    }
}

/// The typed API (`group::Jacobians`) against nalgebra's own constructions.
#[test]
fn typed_jacobians_agree_with_nalgebra() {
    use nalgebra as na;
    use pose_runtime::group::{Jacobians, LieGroup};
    use pose_runtime::types::{UnitQuaternion, VQPose, SE3, SO3};
    let mut rng = Rng(3);
    for _ in 0..1000 {
        let w = rng.rotvec(None);
        let v = [rng.f(-2.0, 2.0), rng.f(-2.0, 2.0), rng.f(-2.0, 2.0)];
        let nw = na::Vector3::from(w);
        // hat is nalgebra's cross-product matrix, vee its inverse.
        let h = <SO3 as Jacobians>::hat(&w);
        assert!((h - nw.cross_matrix()).abs().max() < 1e-15);
        assert_eq!(<SO3 as Jacobians>::vee(&h), w);
        let xi = [v[0], v[1], v[2], w[0], w[1], w[2]];
        let t = SE3::exp(&xi);
        assert_eq!(<SE3 as Jacobians>::vee(&<SE3 as Jacobians>::hat(&xi)), xi);
        // Ad(T) = [R, t×R; 0, R].
        let r = na::Matrix3::from_row_slice(&t.rotation().matrix());
        let tx = na::Vector3::from(t.translation()).cross_matrix();
        let mut want = na::Matrix6::zeros();
        want.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        want.fixed_view_mut::<3, 3>(0, 3).copy_from(&(tx * r));
        want.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
        assert!((t.adjoint() - want).abs().max() < 1e-14);
        assert!((VQPose::from(t).adjoint() - want).abs().max() < 1e-14);
        // exp_with_jacobian's value is exp; act's point Jacobian is R.
        let (e, _) = SE3::exp_with_jacobian(&xi);
        assert!(e.distance(&t) < 1e-15);
        let (p, _, jp) = t.act_with_jacobians(&v);
        assert_eq!(p, t.act(&v));
        assert!((jp - r).abs().max() < 1e-15);
        // between(a, b) = a⁻¹·b with J_b = I.
        let q = UnitQuaternion::exp(&w);
        let (c, _, jb) = q.between_with_jacobians(&q);
        assert!(c.distance(&UnitQuaternion::identity()) < 1e-15);
        assert_eq!(jb, na::Matrix3::identity());
    }
}
