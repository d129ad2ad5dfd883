//! Every vector of `precision-position-vectors.md` (a copy ships in docs/reference/).
//!
//! Convention mapping: the file numbers poses 1..5 and measures rotations from pose 1; here
//! pose 1 is position 0, so the file's `β_2` is `beta[0]`, `β_3` is `beta[1]`, and so on.

mod common;
use common::*;
use linksyn_kinematics::*;

const TOL6: f64 = 2e-6;

#[test]
fn v1_table_matches_forward_kinematics() {
    let cranks = [30.0, 60.0, 100.0, 140.0, 190.0];
    for ((p, ang), cr) in v1_table().into_iter().zip(cranks) {
        let (q, phi, _, _) = v1_pose(cr);
        assert!((p - q).norm() < 1e-8, "pose at crank {cr}: {p} vs {q}");
        assert!(ddeg(phi, ang).abs() < 1e-7, "coupler angle at crank {cr}");
    }
    // α2..α5 as listed.
    let m = v1_motion(5);
    let listed = [-8.066433879, -13.492737914, -13.358716088, -5.765278786];
    for (a, l) in m.alpha.iter().zip(listed) {
        assert!(ddeg(*a, l).abs() < 1e-8);
    }
}

#[test]
fn v1_three_positions_free_choice() {
    let m = v1_motion(3);
    let d = dyad3_chosen(&m, [deg(30.0), deg(70.0)], &Tolerance::default()).unwrap();
    assert!((d.w - c(0.866025404, 0.5)).norm() < 1e-8, "W = {}", d.w);
    assert!(
        (d.z - c(-0.691223809, 3.228731894)).norm() < 1e-8,
        "Z = {}",
        d.z
    );
    // Table data has 9 decimals; the pivot inherits ~1e-8 of rounding.
    assert!(d.pivot.norm() < 1e-7, "G = {}", d.pivot);
}

#[test]
fn v1_four_positions_crank_side() {
    let m = v1_motion(4);
    let out = dyad4(&m, deg(30.0), &Tolerance::default()).unwrap();
    assert_eq!(out.solutions.len(), 2);
    assert!(out.rejected.is_empty());
    let orig = out
        .solutions
        .iter()
        .find(|d| ddeg(d.beta[1], 70.0).abs() < 1e-6)
        .expect("branch (70, 110)");
    assert!(ddeg(orig.beta[2], 110.0).abs() < 1e-6);
    assert!(orig.pivot.norm() < 1e-7, "G = {}", orig.pivot);
    let other = out
        .solutions
        .iter()
        .find(|d| ddeg(d.beta[1], 31.128469).abs() < TOL6)
        .expect("branch (31.128469, 3.571655)");
    assert!(ddeg(other.beta[2], 3.571655).abs() < TOL6);
    assert!(
        (other.pivot - c(0.226995834, 9.341048421)).norm() < 1e-7,
        "G = {}",
        other.pivot
    );
    assert!((other.circle_point - c(0.524309983, 7.907744822)).norm() < 1e-7);
}

#[test]
fn v1_four_positions_rocker_side() {
    let m = v1_motion(4);
    let out = dyad4(&m, deg(0.961847), &Tolerance::default()).unwrap();
    let d = out
        .solutions
        .iter()
        .find(|d| ddeg(d.beta[1], 10.838231).abs() < 1e-4)
        .expect("branch (10.838231, 23.933669)");
    assert!(ddeg(d.beta[2], 23.933669).abs() < 1e-4);
    // γ2 is given to 6 decimals only: the pivot is recovered to about 1e-5.
    assert!((d.pivot - c(4.0, 0.0)).norm() < 1e-4, "G = {}", d.pivot);
    assert!((d.circle_point - c(3.379928338, 2.935219095)).norm() < 1e-4);
    // With the exact rocker rotation (from forward kinematics) the pivot is recovered to
    // the precision of the 9-decimal table.
    let (_, _, _, b1) = v1_pose(30.0);
    let (_, _, _, b2) = v1_pose(60.0);
    let g2 = ((b2 - c(4.0, 0.0)) / (b1 - c(4.0, 0.0))).arg();
    assert!(ddeg(g2, 0.961847).abs() < 1e-6);
    let out = dyad4(&m, g2, &Tolerance::default()).unwrap();
    assert!(
        out.solutions
            .iter()
            .any(|d| (d.pivot - c(4.0, 0.0)).norm() < 1e-7 && (d.circle_point - b1).norm() < 1e-7),
        "{:?}",
        out.solutions
    );
}

#[test]
fn v1_five_positions_burmester() {
    let m = v1_motion(5);
    let out = dyad5(&m, &Tolerance::default()).unwrap();
    assert_eq!(out.solutions.len(), 4, "{:#?}", out.solutions);
    let (_, _, a1, b1) = v1_pose(30.0);
    assert!(
        out.solutions
            .iter()
            .any(|d| d.pivot.norm() < 1e-6 && (d.circle_point - a1).norm() < 1e-6)
    );
    assert!(
        out.solutions
            .iter()
            .any(|d| (d.pivot - c(4.0, 0.0)).norm() < 1e-6 && (d.circle_point - b1).norm() < 1e-6)
    );
    // The spurious roots β2 = α2 and β2 = 0 were met and rejected.
    assert!(out.rejected.iter().any(|r| r.reason == Rejection::Trivial));
    assert!(
        out.rejected
            .iter()
            .any(|r| r.reason == Rejection::ZeroRotation)
    );
    for d in &out.solutions {
        assert!(all_finite(d));
        assert!(ddeg(d.beta[0], 0.0).abs() > 1e-3);
        assert!(ddeg(d.beta[0], -8.066433879).abs() > 1e-3);
    }
}

fn v2_motion() -> Motion {
    let p = [c(0.0, 0.0), c(-0.907, 0.0), c(-1.447, 0.0)];
    let ang = [111.8, 191.1, 237.4].map(deg);
    Motion::from_poses(&p, &ang).unwrap()
}

#[test]
fn v2_left_dyad() {
    let m = v2_motion();
    let out = dyad3_pivot(c(-1.788, -1.994), &m, &Tolerance::default()).unwrap();
    assert_eq!(out.solutions.len(), 1);
    assert_eq!(out.rejected.len(), 1);
    let t = &out.rejected[0];
    assert_eq!(t.reason, Rejection::Trivial);
    assert!(ddeg(t.rotations[0], 79.3).abs() < 1e-6 && ddeg(t.rotations[1], 125.6).abs() < 1e-6);
    let d = &out.solutions[0];
    assert!(ddeg(d.beta[0], 18.241198).abs() < TOL6 && ddeg(d.beta[1], 37.070131).abs() < TOL6);
    assert!((d.w - c(1.943206, 1.528674)).norm() < TOL6, "W = {}", d.w);
    assert!((d.z - c(-0.155206, 0.465326)).norm() < TOL6, "Z = {}", d.z);
}

#[test]
fn v2_right_dyad() {
    let m = v2_motion();
    let out = dyad3_pivot(c(0.212, -1.994), &m, &Tolerance::default()).unwrap();
    assert_eq!(out.solutions.len(), 1);
    assert_eq!(out.rejected[0].reason, Rejection::Trivial);
    let d = &out.solutions[0];
    assert!(ddeg(d.beta[0], 31.158945).abs() < TOL6 && ddeg(d.beta[1], 41.699247).abs() < TOL6);
    assert!((d.w - c(-0.395002, 2.459958)).norm() < TOL6, "U = {}", d.w);
    assert!((d.z - c(0.183002, -0.465958)).norm() < TOL6, "S = {}", d.z);
}

#[test]
fn v3_function_generation() {
    let f = function_generation3(
        [deg(5.0), deg(10.0)],
        [deg(50.0), deg(100.0)],
        [deg(-15.0), deg(20.0)],
        c(1.0, 0.0),
        &Tolerance::default(),
    )
    .unwrap();
    assert!(
        (f.w - c(7.462413852, 5.389801485)).norm() < 1e-8,
        "W = {}",
        f.w
    );
    assert!(
        (f.z - c(-0.587594949, 0.467178475)).norm() < 1e-8,
        "Z = {}",
        f.z
    );
    assert!(
        (f.ground - c(5.874819, 5.856980)).norm() < TOL6,
        "O4 - O2 = {}",
        f.ground
    );
}

/// The "Defects" bullet of V1: the dyad with pivot (7.8430520, 5.7650591) and circle point
/// (8.4088537, 6.5610882) should be one of the other two Burmester pairs, and combined
/// with the O2 dyad its transmission angle (angle between coupler A→C and rocker G→C)
/// changes sign between poses 1 and 2, while the original linkage's does not.
#[test]
fn v1_defect_dyad_is_a_burmester_pair() {
    let m = v1_motion(5);
    let out = dyad5(&m, &Tolerance::default()).unwrap();
    let d = out
        .solutions
        .iter()
        .find(|d| (d.pivot - c(7.8430520, 5.7650591)).norm() < 1e-6)
        .unwrap_or_else(|| panic!("not found among {:#?}", out.solutions));
    assert!((d.circle_point - c(8.4088537, 6.5610882)).norm() < 1e-6);
    let crank = out
        .solutions
        .iter()
        .find(|d| d.pivot.norm() < 1e-6)
        .unwrap();
    let rocker = out
        .solutions
        .iter()
        .find(|d| (d.pivot - c(4.0, 0.0)).norm() < 1e-6)
        .unwrap();
    let pos = |d: &Dyad, j: usize| {
        if j == 0 {
            d.circle_point
        } else {
            d.pivot + d.w * cis(d.beta[j - 1])
        }
    };
    let sign = |other: &Dyad, j: usize| {
        let (a, b) = (pos(crank, j), pos(other, j));
        let (cpl, rk) = (b - a, b - other.pivot);
        (cpl.re * rk.im - cpl.im * rk.re).signum()
    };
    let s_orig: Vec<f64> = (0..5).map(|j| sign(rocker, j)).collect();
    assert!(s_orig.iter().all(|s| *s == s_orig[0]), "{s_orig:?}");
    let s_def: Vec<f64> = (0..5).map(|j| sign(d, j)).collect();
    assert_ne!(s_def[0], s_def[1], "{s_def:?}");
}

/// The "Defects" bullet gives the original linkage's transmission angle range as
/// [54.3147, 100.2866] degrees "through poses 1-5". That is the range over a *full* crank
/// revolution (extremes at crank angles 0 and 180); over crank angles 30..190 (poses 1-5)
/// the lower bound is 57.8393 (at pose 1). Both facts are checked here.
#[test]
fn v1_transmission_angle_range() {
    let mu = |cr: f64| {
        let (_, _, a, b) = v1_pose(cr);
        ((b - c(4.0, 0.0)) / (b - a)).arg().to_degrees().abs()
    };
    let range = |from: f64, to: f64| {
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        let steps = ((to - from) * 100.0) as usize;
        for i in 0..=steps {
            let m = mu(from + (to - from) * i as f64 / steps as f64);
            lo = lo.min(m);
            hi = hi.max(m);
        }
        (lo, hi)
    };
    let (lo, hi) = range(0.0, 360.0);
    assert!(
        (lo - 54.3147).abs() < 1e-3 && (hi - 100.2866).abs() < 1e-3,
        "{lo} {hi}"
    );
    let (lo, hi) = range(30.0, 190.0);
    assert!(
        (lo - 57.8393).abs() < 1e-3 && (hi - 100.2866).abs() < 1e-3,
        "{lo} {hi}"
    );
}
