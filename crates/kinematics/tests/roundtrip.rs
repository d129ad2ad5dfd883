//! Round trips: build a random linkage, compute its poses by forward kinematics, feed them to
//! a module and recover the original link vectors among the returned solutions.

mod common;
use common::*;
use linksyn_kinematics::*;
use proptest::prelude::*;

fn well_separated(a: &[f64], b: &[f64], min: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| wrap(x - y).abs() > min) && a.iter().all(|x| wrap(*x).abs() > min)
}

#[test]
fn dyad3_chosen_pivot_and_circle_point_round_trip() {
    let tol = Tolerance::default();
    let mut rng = Rng(1);
    let mut tested = 0;
    for _ in 0..300 {
        let r = random_dyad(&mut rng, 3);
        if !well_separated(&r.beta, &r.motion.alpha, 0.1) {
            continue;
        }
        tested += 1;
        let d = dyad3_chosen(&r.motion, [r.beta[0], r.beta[1]], &tol).unwrap();
        assert!(matches(&d, &r, 1e-9));

        let out = dyad3_pivot(r.g, &r.motion, &tol).unwrap();
        assert_eq!(out.solutions.len(), 1);
        assert!(matches(&out.solutions[0], &r, 1e-7), "{:?}", out);
        assert!(out.rejected.iter().all(|x| x.reason == Rejection::Trivial));

        let d = dyad3_circle_point(r.g + r.w, &r.motion, &tol).unwrap();
        assert!(matches(&d, &r, 1e-8));
        assert!(reproduces(&d, &r.motion, 1e-9));
    }
    assert!(tested > 200);
}

#[test]
fn dyad4_round_trip() {
    let tol = Tolerance::default();
    let mut rng = Rng(2);
    let mut tested = 0;
    for _ in 0..300 {
        let r = random_dyad(&mut rng, 4);
        if !well_separated(&r.beta, &r.motion.alpha, 0.1) {
            continue;
        }
        tested += 1;
        let out = dyad4(&r.motion, r.beta[0], &tol).unwrap();
        assert!(out.solutions.len() <= 2);
        assert!(
            out.solutions.iter().any(|d| matches(d, &r, 1e-7)),
            "{out:?}"
        );
        for d in &out.solutions {
            assert!(all_finite(d) && reproduces(d, &r.motion, 1e-8));
        }
    }
    assert!(tested > 200);
}

#[test]
fn dyad5_round_trip() {
    let tol = Tolerance::default();
    let mut rng = Rng(3);
    let mut tested = 0;
    for case in 0..120 {
        let r = random_dyad(&mut rng, 5);
        if !well_separated(&r.beta, &r.motion.alpha, 0.1) {
            continue;
        }
        tested += 1;
        let out = dyad5(&r.motion, &tol).unwrap();
        assert!(out.solutions.len() <= 4, "case {case}: {out:?}");
        assert!(
            out.solutions.iter().any(|d| matches(d, &r, 1e-6)),
            "case {case}: {out:?}"
        );
        for d in &out.solutions {
            assert!(
                all_finite(d) && reproduces(d, &r.motion, 1e-7),
                "case {case}: {d:?}"
            );
        }
    }
    assert!(tested > 80);
}

fn angle() -> impl Strategy<Value = f64> {
    -2.5f64..2.5
}

fn vector() -> impl Strategy<Value = Complex> {
    (0.3f64..3.0, -3.1f64..3.1).prop_map(|(r, t)| Complex::from_polar(r, t))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, failure_persistence: None, ..ProptestConfig::default() })]

    /// Triad with a moving start node: δ = δ_B − δ_A, closure B_0 − A_0.
    #[test]
    fn triad3_round_trip(
        a0 in vector(), da in prop::array::uniform2(vector()),
        z in prop::array::uniform3(vector()),
        rot in prop::array::uniform3(prop::array::uniform2(angle())),
        unknown in 0usize..3,
    ) {
        let tol = Tolerance::default();
        let b0 = a0 + z[0] + z[1] + z[2];
        let delta = [0, 1].map(|j| (0..3).map(|k| z[k] * cis_m1(rot[k][j])).sum::<Complex>());
        let _ = da; // δ_A enters only through the difference δ_B − δ_A, which is `delta`.
        let mut known = rot.map(Some);
        known[unknown] = None;
        match triad3(a0, b0, delta, known, rot[unknown], &tol) {
            Ok(t) => {
                let s: f64 = z.iter().map(|x| x.norm()).sum();
                for k in 0..3 {
                    // Accuracy degrades with conditioning; near-singular cases report Singular.
                    prop_assert!((t.links[k] - z[k]).norm() < 1e-6 * s, "{:?} vs {:?}", t.links, z);
                }
            }
            Err(ModuleError::Singular(_)) => {}
            Err(e) => prop_assert!(false, "unexpected {e}"),
        }
    }

    /// Linear SOC solver with k links over k+1 positions (no closure).
    #[test]
    fn solve_soc_round_trip(
        z in prop::collection::vec(vector(), 1..5),
        seed in any::<u64>(),
    ) {
        let k = z.len();
        let mut rng = Rng(seed);
        let rot: Vec<Vec<f64>> = (0..k).map(|_| (0..k).map(|_| rng.range(-2.5, 2.5)).collect()).collect();
        let rhs: Vec<Complex> = (0..k).map(|j| (0..k).map(|l| z[l] * cis_m1(rot[l][j])).sum()).collect();
        match solve_soc(&rot, &rhs, None, &Tolerance::default()) {
            Ok(x) => {
                prop_assert!(soc_residual(&x, &rot, &rhs, None) < 1e-8);
                prop_assert!(x.iter().all(|v| v.re.is_finite() && v.im.is_finite()));
            }
            Err(ModuleError::Singular(_)) => {}
            Err(e) => prop_assert!(false, "unexpected {e}"),
        }
    }

    /// Path generation with prescribed timing is the chosen-rotation dyad.
    #[test]
    fn path_with_timing_round_trip(g in vector(), w in vector(), z in vector(),
        b in prop::array::uniform2(angle()), a in prop::array::uniform2(angle())) {
        prop_assume!(well_separated(&b, &a, 0.1));
        let pts = [g + w + z, g + w * cis(b[0]) + z * cis(a[0]), g + w * cis(b[1]) + z * cis(a[1])];
        let d = path_with_timing3(pts, b, a, &Tolerance::default()).unwrap();
        prop_assert!((d.w - w).norm() < 1e-8 && (d.z - z).norm() < 1e-8 && (d.pivot - g).norm() < 1e-8);
    }

    /// Function generation: the result closes the four-bar loop at every position.
    #[test]
    fn function_generation_closes(u in vector(), phi in prop::array::uniform2(angle()),
        psi in prop::array::uniform2(angle()), gamma in prop::array::uniform2(angle())) {
        prop_assume!(well_separated(&phi, &gamma, 0.1));
        let f = function_generation3(phi, psi, gamma, u, &Tolerance::default()).unwrap();
        for j in 0..2 {
            let lhs = f.w * cis(phi[j]) + f.z * cis(gamma[j]) - f.u * cis(psi[j]);
            prop_assert!((lhs - f.ground).norm() < 1e-8 * (f.w.norm() + f.z.norm() + 1.0));
        }
    }
}
