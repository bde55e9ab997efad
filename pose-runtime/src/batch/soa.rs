//! Structure-of-arrays batches: one slice a field (the actions' `x`, `y`, `z`; a pose's or a
//! rotation's entries), four elements at a time through the kernels' lane forms, in a copy
//! of the loop compiled for AVX where the processor has it ([`super::set_avx`]), and for the
//! actions, R ↔ q and the quaternion and VQPose inverses eight at a time in one compiled for AVX-512
//! ([`super::set_avx512`]) — for f64, every load and store on a 64-byte line wherever the
//! fields lie (`realign.rs`). Re-exported by [`super`] (`batch::se3_act_soa`,
//! `batch::quat_exp_soa`, …).

#[cfg(all(feature = "std", target_arch = "x86_64"))]
use super::avx;
use super::{check, LengthMismatch, STREAM_MIN_BYTES};
use crate::kernels as k;
use crate::lanes::Wide;

/// A structure-of-arrays action's loop: four points at a time through the lane kernel, the
/// last few through the scalar one. Each action's macro expansion compiles it twice, in
/// ordinary code and in a function for AVX, with the kernels called directly (through a
/// closure or a function pointer the compiler left the lane kernel out of line, compiled
/// without AVX: VQPose 0.8× nalgebra).
macro_rules! soa_loop {
    ($a:ident, $p:ident, $out:ident, $lanes:ident, $kernel:ident, $n:literal) => {{
        let n = $p[0].len();
        let [ox, oy, oz] = $out;
        let (ox, oy, oz) = (&mut **ox, &mut **oy, &mut **oz);
        let al: [T::X4; $n] = core::array::from_fn(|i| T::splat($a[i]));
        let four = n - n % 4;
        for i in (0..four).step_by(4) {
            let ld = |s: &[T]| T::load4(&s[i..i + 4]);
            let r = k::$lanes(&al, &[ld($p[0]), ld($p[1]), ld($p[2])]);
            T::store4(r[0], &mut ox[i..i + 4]);
            T::store4(r[1], &mut oy[i..i + 4]);
            T::store4(r[2], &mut oz[i..i + 4]);
        }
        for i in four..n {
            let r = k::$kernel($a, &[$p[0][i], $p[1][i], $p[2][i]]);
            ox[i] = r[0];
            oy[i] = r[1];
            oz[i] = r[2];
        }
    }};
}

/// A structure-of-arrays loop one element at a time: each input field's value loaded by
/// `$ld`, through `$call` (a lane kernel at the scalar type: its selects the scalar's `if`),
/// each output field's stored — the loop of a batch's AVX-512 copy (`avx512_or!`), which
/// LLVM's loop vectorizer runs eight elements at a time, with no tail of its own to pad.
#[cfg_attr(
    not(all(feature = "std", target_arch = "x86_64")),
    allow(unused_macros)
)]
macro_rules! elements_loop {
    ($n:expr, $out:ident, |$ld:ident| $call:expr) => {{
        for i in 0..$n {
            // SAFETY: i < n, and every slice has length n (checked by the caller).
            let $ld = |s: &[T]| unsafe { *s.get_unchecked(i) };
            let r = $call;
            for j in 0..r.len() {
                // SAFETY: as for the loads.
                unsafe { *$out[j].get_unchecked_mut(i) = r[j] };
            }
        }
    }};
}

/// A structure-of-arrays action's loop: its lane loop (on AVX in the cache, or in SSE2
/// halves), and where the batch is marked `avx512`, first an AVX-512 copy in the cache: for
/// f64 [`super::realign::soa`] (4,096 points by one SE3 from `Vec`s allocated in turn, 16
/// bytes apart in their lines: 0.80 ns a point against the element loop's 1.34 and the AVX
/// lane loop's 1.1–1.2), else the element loop; past the caches (1M points) the element
/// loop measured 0.96× the SSE2 one, so there is none.
macro_rules! act_soa_loop {
    ($in_cache:ident, $a:ident, $p:ident, $out:ident, $kernel:ident, $lanes:ident, $n:literal) => {
        avx_or_portable!(if $in_cache; ($a: &[T; $n], $p: [&[T]; 3], $out: &mut [&mut [T]; 3]) {
            soa_loop!($a, $p, $out, $lanes, $kernel, $n)
        })
    };
    (avx512 $in_cache:ident, $a:ident, $p:ident, $out:ident, $kernel:ident, $lanes:ident, $n:literal) => {
        avx512_or!(if $in_cache; <T: Wide> ($a: &[T; $n], $p: [&[T]; 3], $out: &mut [&mut [T]; 3]) {
            let a64 = T::as_f64($a).and_then(|a| <&[f64; $n]>::try_from(a).ok());
            match (a64, super::realign::fields($p, $out)) {
                // SAFETY: this copy runs only where AVX-512F was detected; the fields have
                // one length (checked by the caller).
                (Some(a), Some((p, out))) => unsafe { super::realign::soa(p, out, |p| k::$lanes(a, p)) },
                _ => elements_loop!($p[0].len(), $out, |ld| k::$lanes($a, &[ld($p[0]), ld($p[1]), ld($p[2])])),
            }
        } else {
            act_soa_loop!($in_cache, $a, $p, $out, $kernel, $lanes, $n)
        })
    };
}

macro_rules! act_soa {
    ($($(#[$m:meta])* $name:ident, $kernel:ident, $lanes:ident, $n:literal $(, $wide:ident)?;)*) => {$(
        $(#[$m])*
        pub fn $name<T: Wide>(
            a: &[T; $n],
            p: [&[T]; 3],
            out: [&mut [T]; 3],
        ) -> Result<(), LengthMismatch> {
            let n = p[0].len();
            for s in &p[1..] {
                check(n, s.len())?;
            }
            for s in &out {
                check(n, s.len())?;
            }
            // On AVX the lane kernel runs on 256-bit vectors (VQPose on 4,096 points: 2.1×
            // nalgebra, against 1.3× in SSE2 halves) — but past the caches (outputs of
            // STREAM_MIN_BYTES) the SSE2 loop:
            // there 32-byte stores that split cache lines measured slower (1M points by one
            // SE3: 0.81× nalgebra's time against 0.93×).
            let in_cache = 3 * n * core::mem::size_of::<T>() < STREAM_MIN_BYTES;
            over_cores(n, p, out, |p, mut out| {
                let out = &mut out;
                act_soa_loop!($($wide)? in_cache, a, p, out, $kernel, $lanes, $n)
            });
            Ok(())
        }
    )*};
}

act_soa! {
    /// `R·p + t` on points given as three coordinate slices (structure of arrays), written
    /// to three output slices, four points at a time through `se3_act_lanes` (over the cores with `rayon`, as the
    /// arrays-of-structures batches).
    ///
    /// ```
    /// use pose_runtime::batch::se3_act_soa;
    /// let t = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0];
    /// let (x, y, z) = (vec![1.0; 7], vec![0.0; 7], vec![0.0; 7]);
    /// let (mut ox, mut oy, mut oz) = (vec![0.0; 7], vec![0.0; 7], vec![0.0; 7]);
    /// se3_act_soa(&t, [&x, &y, &z], [&mut ox, &mut oy, &mut oz]).unwrap();
    /// assert_eq!((ox[6], oy[6], oz[6]), (2.0, 2.0, 3.0));
    /// ```
    se3_act_soa, se3_act, se3_act_lanes, 12, avx512;
    /// `R·p` on points as three coordinate slices.
    so3_act_soa, so3_act, so3_act_lanes, 9, avx512;
    /// `q·p·q⁻¹` on points as three coordinate slices.
    quat_act_soa, quat_act, quat_act_lanes, 4, avx512;
    /// `q·p·q⁻¹ + t` on points as three coordinate slices.
    vq_act_soa, vq_act, vq_act_lanes, 7, avx512;
}

/// A structure-of-arrays loop over `n` elements: four at a time, each input field loaded
/// into lanes by `$ld` (four consecutive values of its slice), through `$call` (a lane
/// kernel), and each output field stored to four consecutive values of its slice; the last
/// few padded to four (with copies of the last element), so that every element takes the
/// same lane code wherever it lies.
macro_rules! soa_lanes_loop {
    ($n:expr, $out:ident, |$ld:ident| $call:expr) => {{
        let n = $n;
        let four = n - n % 4;
        for i in (0..four).step_by(4) {
            super::lanes_only();
            // SAFETY: i + 4 <= four <= n, and every slice has length n (checked by the
            // caller): bounds checks of 20-odd slices a step took more time than the kernel.
            let $ld = |s: &[T]| T::load4(unsafe { s.get_unchecked(i..i + 4) });
            let r = $call;
            // Indexed, not `zip(r)`: the array moved into an iterator went through the stack
            // (SE3 compositions 4× slower).
            for j in 0..r.len() {
                // SAFETY: as for the loads.
                T::store4(r[j], unsafe { $out[j].get_unchecked_mut(i..i + 4) });
            }
        }
        if four < n {
            let $ld = |s: &[T]| T::pack(core::array::from_fn(|m| s[(four + m).min(n - 1)]));
            let r = $call;
            for (o, v) in $out.iter_mut().zip(r) {
                o[four..].copy_from_slice(&T::unpack(v)[..n - four]);
            }
        }
    }};
}

/// Runs `run` over the `n` elements: with the `rayon` feature and at least
/// [`PARALLEL_MIN`](super::PARALLEL_MIN) of them, on chunks of [`CHUNK`](super::CHUNK) spread
/// over the cores (the chunk of every input and output slice at the same positions), and
/// otherwise once on the whole. A chunk is a multiple of four long, and each lane's result
/// depends on its element alone, so the bits do not depend on the split.
fn over_cores<'a, T: Wide, const A: usize, const O: usize>(
    n: usize,
    input: [&'a [T]; A],
    out: [&'a mut [T]; O],
    run: impl Fn([&[T]; A], [&mut [T]; O]) + Sync,
) {
    #[cfg(feature = "rayon")]
    if super::parallel(n) {
        use rayon::prelude::*;
        const { assert!(super::CHUNK.is_multiple_of(4)) };
        let mut rest = out;
        let mut pieces = Vec::with_capacity(n.div_ceil(super::CHUNK));
        let mut lo = 0;
        while lo < n {
            let len = super::CHUNK.min(n - lo);
            let head: [&mut [T]; O] = core::array::from_fn(|j| {
                let (h, t) = core::mem::take(&mut rest[j]).split_at_mut(len);
                rest[j] = t;
                h
            });
            pieces.push((lo, len, head));
            lo += len;
        }
        pieces
            .into_par_iter()
            .for_each(|(lo, len, o)| run(core::array::from_fn(|j| &input[j][lo..lo + len]), o));
        return;
    }
    let _ = n;
    run(input, out);
}

/// Every slice of `s` has length `n`.
fn check_all<T>(n: usize, s: &[&[T]]) -> Result<(), LengthMismatch> {
    s.iter().try_for_each(|s| check(n, s.len()))
}

/// A structure-of-arrays map's loop: its lane loop (on AVX, or in SSE2 halves), and where
/// the batch is marked `avx512`, first an AVX-512 copy for outputs in the cache: for f64
/// [`super::realign::soa`] (4,096 R → q from `Vec`s allocated in turn: 2.2–2.4× nalgebra in
/// the bench, 1.12–1.33× by the element loop; against the AVX lane loop, q → R 2.5–2.6 ns
/// an element against 3.9, the quaternion inverse 0.95–0.99 against 1.9–2.0, the VQPose
/// one 2.7–2.8 against 3.3 — the SE3 inverse's 24 fields 5.9–6.1 against 6.1, so it is not
/// marked), else the element loop (1.1–1.8× the AVX lane loop, as the fields lie; 1M,
/// 0.99×).
macro_rules! map_soa_loop {
    ($input:ident, $out:ident, $n:ident, $lanes:ident, $a:literal, $o:literal) => {
        avx_or_portable!(($input: [&[T]; $a], $out: &mut [&mut [T]; $o], $n: usize) {
            soa_lanes_loop!($n, $out, |ld| k::$lanes(&core::array::from_fn(|j| ld($input[j]))))
        })
    };
    (avx512 $input:ident, $out:ident, $n:ident, $lanes:ident, $a:literal, $o:literal) => {
        avx512_or!(if $o * $n * core::mem::size_of::<T>() < STREAM_MIN_BYTES; <T: Wide> ($input: [&[T]; $a], $out: &mut [&mut [T]; $o], $n: usize) {
            match super::realign::fields($input, $out) {
                // SAFETY: as in `act_soa_loop`.
                Some((input, out)) => unsafe { super::realign::soa(input, out, |x| k::$lanes(x)) },
                None => elements_loop!($n, $out, |ld| k::$lanes(&core::array::from_fn(|j| ld($input[j])))),
            }
        } else {
            map_soa_loop!($input, $out, $n, $lanes, $a, $o)
        })
    };
}

macro_rules! map_soa {
    ($($(#[$m:meta])* $name:ident, $lanes:ident, $a:literal, $o:literal $(, $wide:ident)?;)*) => {$(
        $(#[$m])*
        pub fn $name<T: Wide>(
            input: [&[T]; $a],
            out: [&mut [T]; $o],
        ) -> Result<(), LengthMismatch> {
            let n = input[0].len();
            check_all(n, &input)?;
            out.iter().try_for_each(|s| check(n, s.len()))?;
            over_cores(n, input, out, |input, mut out| {
                let (n, out) = (input[0].len(), &mut out);
                map_soa_loop!($($wide)? input, out, n, $lanes, $a, $o);
            });
            Ok(())
        }
    )*};
}

map_soa! {
    /// The unit quaternion of each rotation vector, structure of arrays: three slices
    /// (ωx, ωy, ωz) in, four (s, x, y, z) out, four elements at a time through
    /// `quat_exp_lanes` — each the scalar kernel's bits, as [`quat_exp`](super::quat_exp)
    /// (over the cores with `rayon`).
    ///
    /// ```
    /// use pose_runtime::{batch, kernels};
    /// let (x, y, z) = (vec![0.1; 5], vec![-0.2; 5], vec![0.3; 5]);
    /// let mut q = [vec![0.0; 5], vec![0.0; 5], vec![0.0; 5], vec![0.0; 5]];
    /// let [s, qx, qy, qz] = &mut q;
    /// batch::quat_exp_soa([&x, &y, &z], [s, qx, qy, qz]).unwrap();
    /// let one = kernels::quat_exp(&[0.1f64, -0.2, 0.3]);
    /// assert_eq!([q[0][4], q[1][4], q[2][4], q[3][4]], one);
    /// ```
    quat_exp_soa, quat_exp_lanes, 3, 4;
    /// The rotation vector of each unit quaternion, structure of arrays (s, x, y, z in;
    /// ωx, ωy, ωz out), as [`quat_log`](super::quat_log).
    quat_log_soa, quat_log_lanes, 4, 3;
    /// The rotation matrix of each unit quaternion, structure of arrays (s, x, y, z in; the
    /// nine entries out, row-major).
    quat_to_matrix_soa, quat_to_matrix_lanes, 4, 9, avx512;
    /// The unit quaternion (s ≥ 0) of each rotation matrix, structure of arrays (the nine
    /// entries in, row-major; s, x, y, z out), four at a time through
    /// `quat_from_matrix_lanes`: Shepperd's case chosen in each lane, its square root's
    /// argument and numerators selected — one square root and one division for the four,
    /// where the scalar kernel branches to its case — each the scalar kernel's bits (on
    /// AVX-512 the same lane kernel at the scalar type, eight at a time).
    ///
    /// ```
    /// use pose_runtime::{batch, kernels};
    /// let r = kernels::so3_from_rpy_zyx(&[0.1f64, 3.0, -2.0]);
    /// let m: [Vec<f64>; 9] = r.map(|v| vec![v; 5]);
    /// let mut q: [Vec<f64>; 4] = core::array::from_fn(|_| vec![0.0; 5]);
    /// let ins: [&[f64]; 9] = core::array::from_fn(|j| m[j].as_slice());
    /// batch::quat_from_matrix_soa(ins, q.each_mut().map(|v| v.as_mut_slice())).unwrap();
    /// assert_eq!([q[0][4], q[1][4], q[2][4], q[3][4]], kernels::quat_from_matrix(&r));
    /// ```
    quat_from_matrix_soa, quat_from_matrix_lanes, 9, 4, avx512;
    /// The (roll, pitch, yaw), zyx, of each rotation matrix, structure of arrays (the nine
    /// entries in, row-major; roll, pitch, yaw out), as [`so3_to_rpy_zyx`](super::so3_to_rpy_zyx).
    so3_to_rpy_zyx_soa, so3_to_rpy_zyx_lanes, 9, 3;
    /// The rotation matrix of each (roll, pitch, yaw), zyx (Eq. 2.15), structure of arrays,
    /// as [`so3_from_rpy_zyx`](super::so3_from_rpy_zyx) (pose's own sine and cosine over lanes).
    so3_from_rpy_zyx_soa, so3_from_rpy_zyx_lanes, 3, 9;
    /// The inverse of each (R, t) pose, structure of arrays (the twelve fields, R row-major
    /// then t).
    se3_inverse_soa, se3_inverse_lanes, 12, 12;
    /// The inverse (conjugate) of each unit quaternion, structure of arrays.
    quat_inverse_soa, quat_inverse_lanes, 4, 4, avx512;
    /// The inverse of each vector–quaternion pose, structure of arrays.
    vq_inverse_soa, vq_inverse_lanes, 7, 7, avx512;
}

macro_rules! pairwise_soa {
    ($($(#[$m:meta])* $name:ident, $lanes:ident, $n:literal;)*) => {$(
        $(#[$m])*
        pub fn $name<T: Wide>(
            a: [&[T]; $n],
            b: [&[T]; $n],
            out: [&mut [T]; $n],
        ) -> Result<(), LengthMismatch> {
            let n = a[0].len();
            check_all(n, &a)?;
            check_all(n, &b)?;
            out.iter().try_for_each(|s| check(n, s.len()))?;
            let ab: [&[T]; 2 * $n] = core::array::from_fn(|j| if j < $n { a[j] } else { b[j - $n] });
            over_cores(n, ab, out, |ab, mut out| {
                let a: [&[T]; $n] = core::array::from_fn(|j| ab[j]);
                let b: [&[T]; $n] = core::array::from_fn(|j| ab[$n + j]);
                let (n, out) = (a[0].len(), &mut out);
                avx_or_portable!((a: [&[T]; $n], b: [&[T]; $n], out: &mut [&mut [T]; $n], n: usize) {
                    soa_lanes_loop!(n, out, |ld| k::$lanes(
                        &core::array::from_fn(|j| ld(a[j])),
                        &core::array::from_fn(|j| ld(b[j]))
                    ))
                });
            });
            Ok(())
        }
    )*};
}

pairwise_soa! {
    /// `aᵢ·bᵢ` for (R, t) poses, structure of arrays: each pose's twelve fields (R row-major,
    /// then t) as twelve slices, four compositions at a time through `se3_compose_lanes` —
    /// each the scalar kernel's bits (over the cores with `rayon`).
    ///
    /// ```
    /// use pose_runtime::{batch, kernels};
    /// let t = [0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0];
    /// // Six poses, each field a slice.
    /// let a: [Vec<f64>; 12] = t.map(|v| vec![v; 6]);
    /// let mut c: [Vec<f64>; 12] = core::array::from_fn(|_| vec![0.0; 6]);
    /// let ins: [&[f64]; 12] = core::array::from_fn(|j| a[j].as_slice());
    /// let out = c.each_mut().map(|v| v.as_mut_slice());
    /// batch::se3_compose_soa(ins, ins, out).unwrap();
    /// let one = kernels::se3_compose(&t, &t);
    /// assert!((0..12).all(|j| c[j][5] == one[j]));
    /// ```
    se3_compose_soa, se3_compose_lanes, 12;
    /// `aᵢ·bᵢ` for rotation matrices, structure of arrays.
    so3_compose_soa, so3_compose_lanes, 9;
    /// `aᵢ·bᵢ` for unit quaternions, structure of arrays.
    quat_compose_soa, quat_compose_lanes, 4;
    /// `aᵢ·bᵢ` for vector–quaternion poses, structure of arrays.
    vq_compose_soa, vq_compose_lanes, 7;
    /// `aᵢ·bᵢ` for unit dual quaternions, structure of arrays.
    udq_compose_soa, udq_compose_lanes, 8;
    /// `aᵢ·bᵢ` in SE(2), structure of arrays.
    se2_compose_soa, se2_compose_lanes, 4;
}
