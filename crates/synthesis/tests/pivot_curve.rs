//! A prescribed pivot against the centre-point curve (issue 17): V1's crank pivot O2 is a
//! centre point of its coupler's motion (on the curve at four poses, a Burmester point at
//! five); a moved pivot is reported off the curve, and the nearest point reported is a
//! genuine centre point, checked by an independent linear test.

use linksyn_synthesis::pivot_curve::prescribed_pivot_reports;

mod common;

use common::v1_poses::{centre_point_conditions, problem_text};

fn problem(n: usize, pivot: [f64; 2]) -> linksyn_synthesis::Problem {
    linksyn_synthesis::parse(&problem_text(n, pivot, None, 6), "pivot.toml")
        .unwrap()
        .0
}

/// How far g is from being a centre point of the first `n` poses: the largest relative
/// residual of the independent linear test's further conditions.
fn centre_point_residual(n: usize, g: [f64; 2]) -> f64 {
    let poses: Vec<usize> = (0..n).collect();
    centre_point_conditions(&poses, g)
        .iter()
        .map(|(r, scale)| r.abs() / scale)
        .fold(0.0, f64::max)
}

#[test]
fn the_crank_pivot_of_v1_is_on_the_curve_and_a_moved_one_is_not() {
    for n in [4, 5] {
        let on = prescribed_pivot_reports(&problem(n, [0.0, 0.0]));
        assert_eq!(on.len(), 1);
        assert!(
            on[0].distance < 1e-7,
            "{n} poses: O2 off by {}",
            on[0].distance
        );
        assert!(
            centre_point_residual(n, [0.0, 0.0]) < 1e-9,
            "the test itself"
        );
    }
    let moved = [0.3, -0.2];
    let off = prescribed_pivot_reports(&problem(4, moved));
    let r = &off[0];
    let g = r.nearest.unwrap();
    assert!(r.distance > 1e-3, "the moved pivot is off the curve");
    assert!(
        r.distance <= 0.3f64.hypot(0.2) + 1e-12,
        "O2 itself is a curve point"
    );
    assert!(
        centre_point_residual(4, g) < 1e-9,
        "the nearest point is a centre point"
    );
    assert!(
        centre_point_residual(4, moved) > 1e-6,
        "and the moved pivot is not"
    );
    // At five poses the nearest Burmester point of the moved pivot is O2 or another one.
    let r5 = &prescribed_pivot_reports(&problem(5, moved))[0];
    assert!(r5.distance <= 0.3f64.hypot(0.2) + 1e-9);
    assert!(centre_point_residual(5, r5.nearest.unwrap()) < 1e-7);
}
