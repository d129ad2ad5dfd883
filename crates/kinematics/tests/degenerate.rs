//! Degenerate inputs give the documented error, never NaN or infinity.

mod common;
use common::*;
use linksyn_kinematics::*;

fn standstill(n: usize) -> Motion {
    Motion {
        p0: c(1.0, 2.0),
        delta: vec![c(0.0, 0.0); n - 1],
        alpha: vec![0.0; n - 1],
    }
}

#[test]
fn identical_positions() {
    let tol = Tolerance::default();
    let m = standstill(3);
    assert!(matches!(
        dyad3_chosen(&m, [0.3, 0.6], &tol),
        Err(ModuleError::Singular(_))
    ));
    assert!(matches!(
        dyad3_pivot(c(0.0, 0.0), &m, &tol),
        Err(ModuleError::Singular(_))
    ));
    assert!(matches!(
        dyad3_circle_point(c(0.0, 0.0), &m, &tol),
        Err(ModuleError::Degenerate(_))
    ));
    assert!(matches!(
        dyad4(&standstill(4), 0.3, &tol),
        Err(ModuleError::Singular(_))
    ));
    assert!(matches!(
        dyad5(&standstill(5), &tol),
        Err(ModuleError::Singular(_))
    ));
    // Two identical poses among the five (positions 3 and 4 repeat).
    let mut m5 = v1_motion(5);
    m5.delta[3] = m5.delta[2];
    m5.alpha[3] = m5.alpha[2];
    match dyad5(&m5, &tol) {
        Ok(o) => assert!(o.solutions.iter().all(all_finite)),
        Err(e) => assert!(matches!(
            e,
            ModuleError::Singular(_) | ModuleError::NoRealSolution
        )),
    }
}

#[test]
fn collinear_circle_point_positions() {
    let tol = Tolerance::default();
    // Pure translation along a line: every point moves on a line, no centre exists.
    let m = Motion {
        p0: c(0.0, 0.0),
        delta: vec![c(1.0, 0.5), c(3.0, 1.5)],
        alpha: vec![0.0, 0.0],
    };
    assert_eq!(
        dyad3_circle_point(c(2.0, 1.0), &m, &tol),
        Err(ModuleError::Degenerate(
            "the three positions of the circle point are collinear"
        ))
    );
    // A point at the pole P12 does not move between positions 0 and 1.
    let p0 = c(2.0, 0.0);
    let alpha = vec![0.4, 0.9];
    let delta = alpha.iter().map(|a| p0 * cis(*a) - p0).collect();
    let m = Motion { p0, delta, alpha };
    assert!(matches!(
        dyad3_circle_point(c(0.0, 0.0), &m, &tol),
        Err(ModuleError::Degenerate(_))
    ));
}

#[test]
fn zero_and_equal_rotations() {
    let tol = Tolerance::default();
    let m = v1_motion(3);
    // β = 0: W never moves.
    assert!(matches!(
        dyad3_chosen(&m, [0.0, 0.0], &tol),
        Err(ModuleError::Singular(_))
    ));
    // β = α: the two columns coincide.
    let (a1, a2) = (m.alpha[0], m.alpha[1]);
    assert!(matches!(
        dyad3_chosen(&m, [a1, a2], &tol),
        Err(ModuleError::Singular(_))
    ));
    // Function generation with γ = φ.
    assert!(matches!(
        function_generation3([0.1, 0.2], [0.5, 0.9], [0.1, 0.2], c(1.0, 0.0), &tol),
        Err(ModuleError::Singular(_))
    ));
    // Triad with two links sharing rotations.
    let r = [0.2, 0.5];
    assert!(matches!(
        triad3(
            c(0.0, 0.0),
            c(1.0, 1.0),
            [c(0.1, 0.0), c(0.0, 0.2)],
            [Some(r), None, Some([0.7, 0.1])],
            r,
            &tol
        ),
        Err(ModuleError::Singular(_))
    ));
}

#[test]
fn dyad4_spurious_roots_rejected() {
    let tol = Tolerance::default();
    let m = v1_motion(4);
    // β_1 = α_1: one branch is the trivial root, the other a genuine dyad.
    let out = dyad4(&m, m.alpha[0], &tol).unwrap();
    assert!(out.rejected.iter().any(|r| r.reason == Rejection::Trivial));
    assert!(
        out.solutions
            .iter()
            .all(|d| all_finite(d) && reproduces(d, &m, 1e-8))
    );
    // β_1 = 0: one branch is the zero root.
    let out = dyad4(&m, 0.0, &tol).unwrap();
    assert!(
        out.rejected
            .iter()
            .any(|r| r.reason == Rejection::ZeroRotation)
    );
    assert!(
        out.solutions
            .iter()
            .all(|d| all_finite(d) && reproduces(d, &m, 1e-8))
    );
}

#[test]
fn dyad4_no_real_solution_somewhere() {
    // For many motions some choices of β_1 leave the compatibility triangle open.
    let tol = Tolerance::default();
    let mut rng = Rng(5);
    let mut none = 0;
    for _ in 0..20 {
        let m = random_dyad(&mut rng, 4).motion;
        for i in 0..360 {
            match dyad4(&m, (i as f64).to_radians(), &tol) {
                Ok(o) => {
                    assert!(
                        o.solutions
                            .iter()
                            .all(|d| all_finite(d) && reproduces(d, &m, 1e-7))
                    )
                }
                Err(ModuleError::NoRealSolution) => none += 1,
                Err(ModuleError::TrivialRoot | ModuleError::Singular(_)) => {}
                Err(e) => panic!("unexpected {e}"),
            }
        }
    }
    assert!(none > 0);
}

#[test]
fn invalid_inputs() {
    let tol = Tolerance::default();
    let m = v1_motion(4);
    assert!(matches!(
        dyad3_pivot(c(0.0, 0.0), &m, &tol),
        Err(ModuleError::InvalidInput(_))
    ));
    assert!(matches!(dyad5(&m, &tol), Err(ModuleError::InvalidInput(_))));
    assert!(matches!(
        dyad4(&m, f64::NAN, &tol),
        Err(ModuleError::InvalidInput(_))
    ));
    let mut bad = v1_motion(3);
    bad.delta[1] = c(f64::INFINITY, 0.0);
    assert!(matches!(
        dyad3_chosen(&bad, [0.1, 0.2], &tol),
        Err(ModuleError::InvalidInput(_))
    ));
    assert!(matches!(
        dyad3_pivot(c(f64::NAN, 0.0), &v1_motion(3), &tol),
        Err(ModuleError::InvalidInput(_))
    ));
    assert!(matches!(
        Motion::from_poses(&[c(0.0, 0.0)], &[0.0, 1.0]),
        Err(ModuleError::InvalidInput(_))
    ));
    assert!(matches!(
        triad3(
            c(0.0, 0.0),
            c(1.0, 0.0),
            [c(0.1, 0.0); 2],
            [None, None, Some([0.1, 0.2])],
            [0.3, 0.4],
            &tol
        ),
        Err(ModuleError::InvalidInput(_))
    ));
    // Non-square linear system.
    assert!(matches!(
        solve_soc(
            &[[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]],
            &[c(1.0, 0.0); 3],
            None,
            &tol
        ),
        Err(ModuleError::InvalidInput(_))
    ));
}

/// A sweep over near-degenerate choices: every Ok is finite, every Err is typed.
#[test]
fn never_nan() {
    let tol = Tolerance::default();
    let m = v1_motion(3);
    for i in -50..=50 {
        let e = i as f64 * 1e-9;
        let beta = [m.alpha[0] + e, m.alpha[1] - e];
        if let Ok(d) = dyad3_chosen(&m, beta, &tol) {
            assert!(all_finite(&d));
        }
        if let Ok(d) = dyad3_chosen(&m, [e, -e], &tol) {
            assert!(all_finite(&d));
        }
        // Pivots near the moving point itself.
        if let Ok(o) = dyad3_pivot(m.p0 + c(e, e), &m, &tol) {
            assert!(o.solutions.iter().all(all_finite));
        }
    }
}
