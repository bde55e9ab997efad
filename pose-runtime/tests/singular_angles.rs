//! Angle extraction at every distance from the singular set (issue 27): for each of the twelve
//! sequences, rotations built by nalgebra (an independent product of elementary rotations, so
//! with rounding in every entry) at distances from 0 to 1e-2 from each singular branch, their
//! angles extracted by pose's kernels and the matrix rebuilt by nalgebra. The rebuilt matrix
//! must equal the original within a few ulp everywhere — the singular branch once took over
//! within 3e-8 of the set and rebuilt the matrix only to 1e-8 there.

use nalgebra::{Rotation3, Unit, Vector3};
use pose_runtime::classic::{tr2eul, tr2rpy, RpyOrder};
use pose_runtime::types::Sequence;

fn axis(c: char) -> Unit<Vector3<f64>> {
    match c {
        'X' => Vector3::x_axis(),
        'Y' => Vector3::y_axis(),
        _ => Vector3::z_axis(),
    }
}

fn rotation(axes: &str, a: [f64; 3]) -> Rotation3<f64> {
    let v: Vec<char> = axes.chars().collect();
    Rotation3::from_axis_angle(&axis(v[0]), a[0])
        * Rotation3::from_axis_angle(&axis(v[1]), a[1])
        * Rotation3::from_axis_angle(&axis(v[2]), a[2])
}

fn row_major(r: &Rotation3<f64>) -> [f64; 9] {
    let m = r.matrix();
    std::array::from_fn(|k| m[(k / 3, k % 3)])
}

fn largest_difference(a: &[f64; 9], b: &[f64; 9]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

const DISTANCES: [f64; 14] = [
    0.0, 1e-300, 1e-20, 1e-17, 1e-16, 1e-15, 1e-14, 1e-12, 1e-10, 1e-8, 2e-8, 3e-8, 1e-6, 1e-2,
];

/// Four ulp of 1.
const TOLERANCE: f64 = 4.0 * f64::EPSILON;

#[test]
fn every_sequence_rebuilds_its_matrix_at_every_distance_from_the_singular_set() {
    let mut worst = (0.0f64, String::new());
    for seq in Sequence::ALL {
        let axes = format!("{seq:?}");
        let middles: Vec<f64> = if seq.is_eulerian() {
            DISTANCES
                .iter()
                .flat_map(|d| [*d, std::f64::consts::PI - d])
                .collect()
        } else {
            let h = std::f64::consts::FRAC_PI_2;
            DISTANCES.iter().flat_map(|d| [h - d, d - h]).collect()
        };
        for mid in middles {
            for (a, c) in [(0.7, -0.2), (-2.9, 3.0), (1.3, 1.3), (0.0, -0.4)] {
                let r = row_major(&rotation(&axes, [a, mid, c]));
                let got = seq.angles(&r);
                let back = row_major(&rotation(&axes, got));
                let d = largest_difference(&r, &back);
                if d > worst.0 {
                    worst = (d, format!("{axes} ({a}, {mid:e}, {c}) -> {got:?}"));
                }
                assert!(
                    d <= TOLERANCE,
                    "{axes} at ({a}, {mid:e}, {c}): angles {got:?} rebuild the matrix only to {d:e}"
                );
            }
        }
    }
    eprintln!("largest difference {:.1e} ({})", worst.0, worst.1);
}

#[test]
fn tr2eul_and_tr2rpy_rebuild_the_matrix_near_and_on_the_singular_set() {
    // The reproductions, and the Toolbox's conventions on the set itself: tr2eul's φ
    // is 0 there, tr2rpy's roll is 0.
    let r = rotation("ZYZ", [0.7, 1e-8, -0.2]);
    let m = r.matrix();
    for flip in [false, true] {
        let e = tr2eul(m, flip);
        let back = rotation("ZYZ", [e[0], e[1], e[2]]);
        assert!(
            (back.matrix() - m).abs().max() <= TOLERANCE,
            "flip {flip}: {e:?} rebuilds to {:e}",
            (back.matrix() - m).abs().max()
        );
    }
    let r = rotation("ZYX", [0.2, std::f64::consts::FRAC_PI_2 - 2e-8, 0.3]);
    let rpy = tr2rpy(r.matrix(), RpyOrder::Zyx);
    let back = rotation("ZYX", [rpy[2], rpy[1], rpy[0]]);
    assert!(
        (back.matrix() - r.matrix()).abs().max() <= TOLERANCE,
        "{rpy:?}"
    );
    let on = tr2eul(rotation("ZYZ", [0.0, 0.0, 0.5]).matrix(), false);
    assert_eq!(on[0], 0.0);
    assert!((on[2] - 0.5).abs() < 1e-15, "{on:?}");
    let on = tr2rpy(
        rotation("ZYX", [0.5, std::f64::consts::FRAC_PI_2, 0.0]).matrix(),
        RpyOrder::Zyx,
    );
    assert_eq!(on[0], 0.0, "{on:?}");
}
