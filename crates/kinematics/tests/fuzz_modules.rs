//! Robustness fuzzing of the precision-position modules (property-based, with proptest).
//!
//! cargo-fuzz (libFuzzer) would need a nightly toolchain, which the build machine does not
//! have, so the fuzzing is done with bounded proptest runs that fit in the ordinary
//! `cargo test` (a few seconds in debug mode). Failure persistence is off: a failing case is
//! printed (shrunk) by proptest and should be kept as an explicit regression test below.
//!
//! Inputs mix ordinary numbers with NaN, ±inf, ±0, subnormals, huge and tiny magnitudes,
//! and values drawn from a small pool so that identical positions, collinear points and
//! equal rotations are frequent. Properties:
//!
//! * no module panics;
//! * every `Ok` holds only finite numbers, an `Outcome` in `Ok` has at least one solution,
//!   and rejected roots carry finite rotations;
//! * a non-finite input gives `Err(InvalidInput)`;
//! * an `Ok` of a linear module satisfies its loop equations (`soc_residual` within the
//!   tolerance the module promises);
//! * data generated from an actual linkage is solved back (where the module is exact).

use linksyn_kinematics::*;
use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};

/// `cases` cases with a fixed seed, so that `cargo test` is deterministic. For a longer,
/// random run: `PROPTEST_CASES=100000 PROPTEST_RNG_SEED=<n> cargo test --test fuzz_modules`.
fn config(cases: u32) -> ProptestConfig {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    ProptestConfig {
        cases: env("PROPTEST_CASES").map_or(cases, |c| c as u32),
        rng_seed: RngSeed::Fixed(env("PROPTEST_RNG_SEED").unwrap_or(0x11_5e_ed)),
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..ProptestConfig::default()
    }
}

fn c(re: f64, im: f64) -> Complex {
    Complex::new(re, im)
}

// ---------------------------------------------------------------------------------------
// Strategies
// ---------------------------------------------------------------------------------------

/// Numbers from a small pool: coincidences (equal rotations, repeated points) are frequent.
fn pooled() -> impl Strategy<Value = f64> {
    prop::sample::select(vec![
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.5,
        2.0,
        std::f64::consts::PI,
        -std::f64::consts::PI,
        std::f64::consts::TAU,
        1e-9,
        1e-12,
        0.3,
        0.3 + 1e-13,
    ])
}

/// Any kind of number, including the nasty ones, with finite magnitudes up to 1e50 (the
/// full range up to `f64::MAX` is [`wild_full`], see `full_range_ok_is_finite`).
fn wild() -> impl Strategy<Value = f64> {
    wild_upto(50)
}

/// Like [`wild`], finite magnitudes up to `f64::MAX`.
fn wild_full() -> impl Strategy<Value = f64> {
    wild_upto(308)
}

fn wild_upto(max_exp: i32) -> impl Strategy<Value = f64> {
    let big = 10f64.powi(max_exp);
    prop_oneof![
        6 => -10.0..10.0f64,
        3 => pooled(),
        1 => prop::sample::select(vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            5e-324,
            1e-308,
            big,
            -big,
            if max_exp >= 308 { f64::MAX } else { big },
            if max_exp >= 308 { f64::MIN } else { -big },
        ]),
        1 => (any::<bool>(), -320i32..=max_exp).prop_map(|(s, e)| {
            let x = 10f64.powi(e);
            if s { -x } else { x }
        }),
        1 => prop::num::f64::ANY.prop_map(move |x| if x.abs() > big { x % big } else { x }),
    ]
}

/// Finite numbers of any magnitude up to 1e50 (no NaN, no infinity).
fn finite() -> impl Strategy<Value = f64> {
    wild().prop_map(|x| if x.is_finite() { x } else { 0.25 })
}

fn wild_full_c() -> impl Strategy<Value = Complex> {
    (wild_full(), wild_full()).prop_map(|(a, b)| c(a, b))
}

fn wild_c() -> impl Strategy<Value = Complex> {
    (wild(), wild()).prop_map(|(a, b)| c(a, b))
}

fn finite_c() -> impl Strategy<Value = Complex> {
    (finite(), finite()).prop_map(|(a, b)| c(a, b))
}

/// Moderate numbers (for the "solve it back" properties).
fn moderate_c() -> impl Strategy<Value = Complex> {
    (-5.0..5.0f64, -5.0..5.0f64).prop_map(|(a, b)| c(a, b))
}

fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![3 => -7.0..7.0f64, 1 => pooled()]
}

/// A motion with exactly `n` positions (lengths right), values wild.
fn motion_n(n: usize) -> impl Strategy<Value = Motion> {
    (
        wild_c(),
        prop::collection::vec(wild_c(), n - 1),
        prop::collection::vec(wild(), n - 1),
    )
        .prop_map(|(p0, delta, alpha)| Motion { p0, delta, alpha })
}

/// A motion with any lengths (mostly wrong ones).
fn motion_any() -> impl Strategy<Value = Motion> {
    (
        wild_c(),
        prop::collection::vec(wild_c(), 0..6),
        prop::collection::vec(wild(), 0..6),
    )
        .prop_map(|(p0, delta, alpha)| Motion { p0, delta, alpha })
}

/// The motion of the tip of an actual dyad `g + w e^{iβ} + z e^{iα}` over `n` positions,
/// with rotations from the pool part of the time (equal and zero rotations).
fn dyad_motion(n: usize) -> impl Strategy<Value = (Motion, Complex, Complex, Complex, Vec<f64>)> {
    (
        moderate_c(),
        moderate_c(),
        moderate_c(),
        prop::collection::vec(angle(), n - 1),
        prop::collection::vec(angle(), n - 1),
    )
        .prop_map(move |(g, w, z, beta, alpha)| {
            let p0 = g + w + z;
            let delta = (0..n - 1)
                .map(|j| g + w * cis(beta[j]) + z * cis(alpha[j]) - p0)
                .collect();
            (Motion { p0, delta, alpha }, g, w, z, beta)
        })
}

fn tolerance() -> impl Strategy<Value = Tolerance> {
    prop_oneof![
        3 => Just(Tolerance::default()),
        1 => (
            prop::sample::select(vec![0.0, 1e-300, 1e-14, 1e-10, 1e-3, 1.0]),
            prop::sample::select(vec![0.0, 1e-12, 1e-6, 0.1, 4.0]),
            prop::sample::select(vec![0.0, 1e-300, 1e-10, 1e-3, 1.0]),
            prop::sample::select(vec![0.0, 1e-12, 1e-8, 1e-2, 1e10]),
            0usize..200,
        )
            .prop_map(|(singular, angle, geometric, residual, scan_samples)| Tolerance {
                singular,
                angle,
                geometric,
                residual,
                scan_samples,
            }),
    ]
}

/// A cheaper tolerance for the five-position scan (debug builds are slow).
fn fast5() -> Tolerance {
    Tolerance {
        scan_samples: 360,
        ..Tolerance::default()
    }
}

// ---------------------------------------------------------------------------------------
// Checks
// ---------------------------------------------------------------------------------------

fn fin(z: Complex) -> bool {
    z.re.is_finite() && z.im.is_finite()
}

fn motion_finite(m: &Motion) -> bool {
    fin(m.p0) && m.delta.iter().all(|z| fin(*z)) && m.alpha.iter().all(|a| a.is_finite())
}

fn check_dyad(d: &Dyad) -> Result<(), TestCaseError> {
    prop_assert!(
        fin(d.w) && fin(d.z) && fin(d.pivot) && fin(d.circle_point),
        "non-finite dyad {d:?}"
    );
    prop_assert!(
        d.beta.iter().chain(&d.alpha).all(|x| x.is_finite()),
        "non-finite rotation in {d:?}"
    );
    Ok(())
}

fn check_outcome(o: &Outcome<Dyad>) -> Result<(), TestCaseError> {
    prop_assert!(!o.solutions.is_empty(), "Ok outcome without solutions");
    for d in &o.solutions {
        check_dyad(d)?;
    }
    for r in &o.rejected {
        prop_assert!(
            r.rotations.iter().all(|x| x.is_finite()),
            "non-finite rejected root {r:?}"
        );
    }
    Ok(())
}

/// Relative residual of the dyad's loop equations for the motion.
fn dyad_residual(d: &Dyad, m: &Motion) -> f64 {
    soc_residual(&[d.w, d.z], &[&d.beta[..], &m.alpha[..]], &m.delta, None)
}

fn invalid_if_non_finite<T: std::fmt::Debug>(
    non_finite: bool,
    r: &Result<T, ModuleError>,
) -> Result<(), TestCaseError> {
    if non_finite {
        prop_assert!(
            matches!(r, Err(ModuleError::InvalidInput(_))),
            "non-finite input gave {r:?}"
        );
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(800))]

    #[test]
    fn solve_soc_never_panics_and_ok_is_finite(
        rots in prop::collection::vec(prop::collection::vec(wild(), 0..4), 0..4),
        rhs in prop::collection::vec(wild_c(), 0..4),
        closure in prop::option::of(wild_c()),
        tol in tolerance(),
    ) {
        let r = solve_soc(&rots, &rhs, closure, &tol);
        let non_finite = rots.iter().flatten().any(|x| !x.is_finite())
            || rhs.iter().chain(closure.iter()).any(|z| !fin(*z));
        let shaped = !rots.is_empty() && rots.iter().all(|r| r.len() == rhs.len());
        if shaped {
            invalid_if_non_finite(non_finite, &r)?;
        }
        match &r {
            Ok(z) => {
                prop_assert_eq!(z.len(), rots.len());
                prop_assert!(z.iter().all(|z| fin(*z)), "non-finite links {z:?}");
                let res = soc_residual(z, &rots, &rhs, closure);
                prop_assert!(res <= tol.residual, "residual {res} > {}", tol.residual);
            }
            Err(ModuleError::InvalidInput(_) | ModuleError::Singular(_)) => {}
            Err(e) => prop_assert!(false, "undocumented error {e:?}"),
        }
    }

    #[test]
    fn soc_residual_never_panics(
        z in prop::collection::vec(wild_c(), 0..4),
        rots in prop::collection::vec(prop::collection::vec(wild(), 0..4), 0..4),
        rhs in prop::collection::vec(wild_c(), 0..4),
        closure in prop::option::of(wild_c()),
    ) {
        let _ = soc_residual(&z, &rots, &rhs, closure);
    }

    #[test]
    fn dyad3_chosen_random(m in motion_n(3), beta in (wild(), wild()), tol in tolerance()) {
        let beta_in = [beta.0, beta.1];
        let r = dyad3_chosen(&m, beta_in, &tol);
        invalid_if_non_finite(!motion_finite(&m) || !beta.0.is_finite() || !beta.1.is_finite(), &r)?;
        match &r {
            Ok(d) => {
                check_dyad(d)?;
                // With the rotations as given (`d.beta` is wrapped, which is inexact for
                // angles of 1e10 rad and more).
                let res = soc_residual(&[d.w, d.z], &[&beta_in[..], &m.alpha[..]], &m.delta, None);
                prop_assert!(res <= tol.residual, "residual {res}");
            }
            Err(ModuleError::InvalidInput(_) | ModuleError::Singular(_)) => {}
            Err(e) => prop_assert!(false, "undocumented error {e:?}"),
        }
    }

    #[test]
    fn dyad3_pivot_random(m in motion_n(3), a0 in wild_c(), tol in tolerance()) {
        let r = dyad3_pivot(a0, &m, &tol);
        invalid_if_non_finite(!motion_finite(&m) || !fin(a0), &r)?;
        if let Ok(o) = &r {
            check_outcome(o)?;
        }
    }

    #[test]
    fn dyad3_circle_point_random(m in motion_n(3), c0 in wild_c(), tol in tolerance()) {
        let r = dyad3_circle_point(c0, &m, &tol);
        invalid_if_non_finite(!motion_finite(&m) || !fin(c0), &r)?;
        match &r {
            Ok(d) => check_dyad(d)?,
            Err(ModuleError::InvalidInput(_) | ModuleError::Degenerate(_)) => {}
            Err(e) => prop_assert!(false, "undocumented error {e:?}"),
        }
    }

    #[test]
    fn dyad4_random(m in motion_n(4), beta1 in wild(), tol in tolerance()) {
        let r = dyad4(&m, beta1, &tol);
        invalid_if_non_finite(!motion_finite(&m) || !beta1.is_finite(), &r)?;
        if let Ok(o) = &r {
            check_outcome(o)?;
        }
    }

    #[test]
    fn triad3_random(
        a0 in wild_c(),
        b0 in wild_c(),
        delta in (wild_c(), wild_c()),
        known in prop::collection::vec(prop::option::of((wild(), wild())), 3),
        chosen in (wild(), wild()),
        tol in tolerance(),
    ) {
        let known: Vec<Option<[f64; 2]>> = known.into_iter().map(|k| k.map(|(a, b)| [a, b])).collect();
        let known = [known[0], known[1], known[2]];
        let r = triad3(a0, b0, [delta.0, delta.1], known, [chosen.0, chosen.1], &tol);
        let one_unknown = known.iter().filter(|k| k.is_none()).count() == 1;
        if !one_unknown {
            prop_assert!(matches!(r, Err(ModuleError::InvalidInput(_))), "{r:?}");
        }
        let rot = known.map(|k| k.unwrap_or([chosen.0, chosen.1]));
        let non_finite = !fin(a0) || !fin(b0) || !fin(delta.0) || !fin(delta.1)
            || rot.iter().flatten().any(|x| !x.is_finite());
        invalid_if_non_finite(non_finite, &r)?;
        match &r {
            Ok(t) => {
                prop_assert!(t.links.iter().chain(&t.joints).all(|z| fin(*z)), "{t:?}");
                prop_assert!(t.rotations.iter().flatten().all(|x| x.is_finite()), "{t:?}");
                prop_assert!(
                    t.joints.iter().all(|z| fin(*z)),
                    "non-finite joints {t:?}"
                );
            }
            Err(ModuleError::InvalidInput(_) | ModuleError::Singular(_)) => {}
            Err(e) => prop_assert!(false, "undocumented error {e:?}"),
        }
    }

    #[test]
    fn function_generation3_random(
        phi in (wild(), wild()),
        psi in (wild(), wild()),
        gamma in (wild(), wild()),
        u in wild_c(),
        tol in tolerance(),
    ) {
        let r = function_generation3([phi.0, phi.1], [psi.0, psi.1], [gamma.0, gamma.1], u, &tol);
        let non_finite = !fin(u)
            || [phi.0, phi.1, psi.0, psi.1, gamma.0, gamma.1].iter().any(|x| !x.is_finite());
        invalid_if_non_finite(non_finite, &r)?;
        match &r {
            Ok(f) => prop_assert!(
                fin(f.w) && fin(f.z) && fin(f.u) && fin(f.ground),
                "non-finite {f:?}"
            ),
            Err(ModuleError::InvalidInput(_) | ModuleError::Singular(_)) => {}
            Err(e) => prop_assert!(false, "undocumented error {e:?}"),
        }
    }

    #[test]
    fn path_with_timing3_random(
        points in (wild_c(), wild_c(), wild_c()),
        timing in (wild(), wild()),
        coupler in (wild(), wild()),
        tol in tolerance(),
    ) {
        let r = path_with_timing3(
            [points.0, points.1, points.2],
            [timing.0, timing.1],
            [coupler.0, coupler.1],
            &tol,
        );
        let non_finite = !fin(points.0) || !fin(points.1) || !fin(points.2)
            || [timing.0, timing.1, coupler.0, coupler.1].iter().any(|x| !x.is_finite());
        invalid_if_non_finite(non_finite, &r)?;
        match &r {
            Ok(d) => check_dyad(d)?,
            Err(ModuleError::InvalidInput(_) | ModuleError::Singular(_)) => {}
            Err(e) => prop_assert!(false, "undocumented error {e:?}"),
        }
    }

    #[test]
    fn wrong_lengths_are_invalid_input(m in motion_any(), x in finite_c(), tol in tolerance()) {
        let n = m.positions();
        let ok_len = m.delta.len() == m.alpha.len();
        for (want, r) in [
            (3, dyad3_chosen(&m, [0.1, 0.2], &tol).map(|_| ())),
            (3, dyad3_pivot(x, &m, &tol).map(|_| ())),
            (3, dyad3_circle_point(x, &m, &tol).map(|_| ())),
            (4, dyad4(&m, 0.3, &tol).map(|_| ())),
        ] {
            if !ok_len || n != want {
                prop_assert!(matches!(r, Err(ModuleError::InvalidInput(_))), "{r:?}");
            }
        }
        if !ok_len || n != 5 {
            let r = dyad5(&m, &fast5());
            prop_assert!(matches!(r, Err(ModuleError::InvalidInput(_))), "{r:?}");
        }
    }

    #[test]
    fn from_poses_never_panics(
        points in prop::collection::vec(wild_c(), 0..6),
        angles in prop::collection::vec(wild(), 0..6),
    ) {
        match Motion::from_poses(&points, &angles) {
            Ok(m) => {
                prop_assert!(motion_finite(&m));
                prop_assert_eq!(m.positions(), points.len());
            }
            Err(e) => prop_assert!(matches!(e, ModuleError::InvalidInput(_)), "{e:?}"),
        }
    }

    /// Data from an actual dyad: the linear three-position module gives it back.
    #[test]
    fn dyad3_chosen_solves_back((m, _g, w, z, beta) in dyad_motion(3)) {
        let tol = Tolerance::default();
        let beta = [beta[0], beta[1]];
        // No skip for a link that does not move (β ≈ 0 mod 2π, within the angle tolerance):
        // that is `Err(Singular)` since the rank decision treats still rotations as zero
        // (`bug_still_link_is_not_singular_*`, fixed).
        if let Ok(d) = dyad3_chosen(&m, beta, &tol) {
            check_dyad(&d)?;
            // The module accepted the system as regular and its solution satisfies the loop
            // equations, so it is the linkage itself unless the system is badly conditioned.
            let res = soc_residual(&[d.w, d.z], &[&beta[..], &m.alpha[..]], &m.delta, None);
            prop_assert!(res <= 1e-8, "residual {res}");
            let scale = 1.0 + w.norm() + z.norm();
            let err = (d.w - w).norm() + (d.z - z).norm();
            if err > 1e-6 * scale {
                // Accept it only if the system is nearly singular.
                let (b, a) = (beta.map(cis_m1), [m.alpha[0], m.alpha[1]].map(cis_m1));
                let det = (b[0] * a[1] - b[1] * a[0]).norm();
                let size = b[0].norm() * a[1].norm() + b[1].norm() * a[0].norm();
                prop_assert!(
                    det <= 1e-4 * size,
                    "w {:?} vs {w:?}, z {:?} vs {z:?} (det {det}, size {size})",
                    d.w,
                    d.z
                );
            }
        }
    }

    /// Data from an actual dyad with its pivot chosen: the pivot module either finds a dyad
    /// through that pivot or reports a documented degeneracy.
    #[test]
    fn dyad3_pivot_on_actual_dyads((m, g, _w, _z, _beta) in dyad_motion(3)) {
        let tol = Tolerance::default();
        match dyad3_pivot(g, &m, &tol) {
            Ok(o) => {
                check_outcome(&o)?;
                for d in &o.solutions {
                    let scale = 1.0 + d.w.norm() + d.z.norm() + m.p0.norm();
                    prop_assert!((d.pivot - g).norm() <= 1e-6 * scale, "pivot {:?} vs {g:?}", d.pivot);
                    prop_assert!(dyad_residual(d, &m) <= 1e-8);
                }
            }
            Err(e) => prop_assert!(!matches!(e, ModuleError::InvalidInput(_)), "{e:?}"),
        }
    }

    /// Circle point of an actual dyad: the centre found is equidistant from the three
    /// positions of the circle point.
    #[test]
    fn dyad3_circle_point_on_actual_dyads((m, g, w, _z, _beta) in dyad_motion(3)) {
        let tol = Tolerance::default();
        let c0 = g + w;
        match dyad3_circle_point(c0, &m, &tol) {
            Ok(d) => {
                check_dyad(&d)?;
                let pos = |j: usize| m.p0 + m.delta[j] - d.z * cis(m.alpha[j]);
                let r0 = (c0 - d.pivot).norm();
                let scale = 1.0 + r0 + c0.norm();
                for j in 0..2 {
                    let rj = (pos(j) - d.pivot).norm();
                    prop_assert!((rj - r0).abs() <= 1e-6 * scale, "radius {rj} vs {r0}");
                }
            }
            Err(e) => prop_assert!(matches!(e, ModuleError::Degenerate(_)), "{e:?}"),
        }
    }

    #[test]
    fn dyad4_on_actual_dyads((m, _g, _w, _z, beta) in dyad_motion(4)) {
        let tol = Tolerance::default();
        match dyad4(&m, beta[0], &tol) {
            Ok(o) => {
                check_outcome(&o)?;
                for d in &o.solutions {
                    // No skip for a root at which a position is still for both links: that
                    // position's row is zero for the rank decision, so such a root is rejected
                    // as singular instead of giving a dyad fitted to rounding noise.
                    let res = dyad_residual(d, &m);
                    prop_assert!(res <= 1e-8, "residual {res} for {d:?}");
                }
            }
            Err(e) => prop_assert!(!matches!(e, ModuleError::InvalidInput(_)), "{e:?}"),
        }
    }
}

proptest! {
    // The five-position scan is the expensive one: fewer cases, fewer samples.
    #![proptest_config(config(60))]

    #[test]
    fn dyad5_random(m in motion_n(5)) {
        let r = dyad5(&m, &fast5());
        invalid_if_non_finite(!motion_finite(&m), &r)?;
        if let Ok(o) = &r {
            check_outcome(o)?;
        }
    }

    #[test]
    fn dyad5_on_actual_dyads((m, _g, _w, _z, _beta) in dyad_motion(5)) {
        // No skip for still rotations: a point fixed in several positions gives a
        // continuum of dyads, which is `Err(Singular)` (see
        // `bug_dyad5_continuum_gives_hundreds_of_pairs`, fixed), never more than 4 pairs.
        match dyad5(&m, &fast5()) {
            Ok(o) => {
                check_outcome(&o)?;
                prop_assert!(o.solutions.len() <= 4, "{} Burmester pairs", o.solutions.len());
                for d in &o.solutions {
                    prop_assert!(dyad_residual(d, &m) <= 1e-8);
                }
            }
            Err(e) => prop_assert!(
                matches!(e, ModuleError::Singular(_) | ModuleError::NoRealSolution),
                "{e:?}"
            ),
        }
    }
}

proptest! {
    #![proptest_config(config(500))]

    /// Finite data of any magnitude (huge, tiny, mixed): overflow must not leak out.
    #[test]
    fn huge_and_tiny_magnitudes(
        m3 in (finite_c(), prop::collection::vec(finite_c(), 2), prop::collection::vec(finite(), 2)),
        m4 in (finite_c(), prop::collection::vec(finite_c(), 3), prop::collection::vec(finite(), 3)),
        x in finite_c(),
        b in finite(),
    ) {
        let tol = Tolerance::default();
        let m3 = Motion { p0: m3.0, delta: m3.1, alpha: m3.2 };
        let m4 = Motion { p0: m4.0, delta: m4.1, alpha: m4.2 };
        if let Ok(o) = dyad3_pivot(x, &m3, &tol) {
            check_outcome(&o)?;
        }
        if let Ok(d) = dyad3_circle_point(x, &m3, &tol) {
            check_dyad(&d)?;
        }
        if let Ok(d) = dyad3_chosen(&m3, [b, 0.5 * b + 0.1], &tol) {
            check_dyad(&d)?;
        }
        if let Ok(o) = dyad4(&m4, b, &tol) {
            check_outcome(&o)?;
        }
    }
}

// ---------------------------------------------------------------------------------------
// Bugs found by the fuzzing (fixed in the library; kept as regression tests)
// ---------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(300))]

    /// The full finite range, up to `f64::MAX`: results overflow (see the minimal cases).
    #[test]
    fn full_range_ok_is_finite(
        m3 in (wild_full_c(), prop::collection::vec(wild_full_c(), 2), prop::collection::vec(wild_full(), 2)),
        x in wild_full_c(),
        b in (wild_full(), wild_full()),
        tri in (wild_full_c(), wild_full_c()),
    ) {
        let tol = Tolerance::default();
        let m3 = Motion { p0: m3.0, delta: m3.1, alpha: m3.2 };
        if let Ok(o) = dyad3_pivot(x, &m3, &tol) {
            check_outcome(&o)?;
        }
        if let Ok(d) = dyad3_circle_point(x, &m3, &tol) {
            check_dyad(&d)?;
        }
        if let Ok(d) = dyad3_chosen(&m3, [b.0, b.1], &tol) {
            check_dyad(&d)?;
        }
        if let Ok(f) = function_generation3([m3.alpha[0], b.0], [b.1, 0.7], [0.2, -0.4], x, &tol) {
            prop_assert!(fin(f.w) && fin(f.z) && fin(f.ground), "{f:?}");
        }
        if let Ok(t) = triad3(tri.0, tri.1, [m3.delta[0], m3.delta[1]], [Some([b.0, b.1]), Some([0.3, -0.2]), None], [m3.alpha[0], m3.alpha[1]], &tol) {
            prop_assert!(t.links.iter().chain(&t.joints).all(|z| fin(*z)), "{t:?}");
        }
    }
}

/// `dyad3_circle_point` computes the circumcentre with `u |v|² − v |u|²` (cubes of the
/// coordinates), which overflows for coordinates above ~5.6e102: `Ok` with NaN everywhere.
#[test]
fn bug_circle_point_nan_for_coordinates_1e103() {
    let m = Motion {
        p0: c(0.0, 0.0),
        delta: vec![c(0.0, 0.0), c(0.0, 0.0)],
        alpha: vec![1.0, 2.0],
    };
    // 1e102 is fine; 1e103 gives NaN.
    let ok = dyad3_circle_point(c(0.0, 1e102), &m, &Tolerance::default()).unwrap();
    assert!(fin(ok.pivot));
    let r = dyad3_circle_point(c(0.0, 1e103), &m, &Tolerance::default());
    match r {
        Ok(d) => assert!(
            fin(d.pivot) && fin(d.w) && d.beta.iter().all(|b| b.is_finite()),
            "Ok with non-finite numbers: {d:?}"
        ),
        Err(e) => assert!(!matches!(e, ModuleError::InvalidInput(_)), "{e:?}"),
    }
}

/// `function_generation3`: `W`, `Z` pass the checks, but `ground = W + Z − U` overflows.
/// Here with an ordinary `u`: a subnormal input rotation makes W ~ 7.8e307.
#[test]
fn bug_function_generation3_ground_overflows() {
    for (phi, psi, gamma, u) in [
        (
            [-1.0, -1.3458103131551204e-308],
            [0.0, 0.3],
            [6.8008539890578605, 0.0],
            c(-3.55603067407953, 0.0),
        ),
        (
            [0.0, 1.1387191136556736],
            [-6.938163091679232, 4.466037565011578],
            [0.9947772214260553, std::f64::consts::TAU],
            c(1e308, 0.0),
        ),
    ] {
        if let Ok(f) = function_generation3(phi, psi, gamma, u, &Tolerance::default()) {
            assert!(
                fin(f.w) && fin(f.z) && fin(f.ground),
                "Ok with non-finite numbers: {f:?}"
            );
        }
    }
}

/// `dyad3_circle_point` computes β by the complex division `(C_j − G) / W`, which
/// overflows to NaN once |W| exceeds ~1.3e154 (num-complex squares the divisor). With the
/// degeneracy threshold at 0 a nearly collinear triple gives such a W from ordinary data.
#[test]
fn bug_circle_point_nan_beta_for_large_w() {
    let m = Motion {
        p0: c(1e50, 0.0),
        delta: vec![c(0.0, -4.804268324531629), c(1.0, 0.8982513904970983)],
        alpha: vec![0.0, 1e-8],
    };
    let tol = Tolerance {
        geometric: 0.0,
        ..Tolerance::default()
    };
    if let Ok(d) = dyad3_circle_point(c(1e-112, 0.0), &m, &tol) {
        assert!(
            fin(d.w) && fin(d.pivot) && d.beta.iter().all(|b| b.is_finite()),
            "Ok with non-finite numbers: {d:?}"
        );
    }
}

/// `triad3`: the links pass the checks, but the joint `A_0 + Z_1 + Z_2` overflows.
#[test]
fn bug_triad3_joint_overflows() {
    let r = triad3(
        c(0.0, 0.0),
        c(1e308, 0.0),
        [c(0.0, 0.0), c(0.0, 0.0)],
        [
            Some([-1.0825255100638282, std::f64::consts::TAU]),
            Some([0.0, -6.663851836306171]),
            None,
        ],
        [-0.8093873011590318, -0.5353729115806714],
        &Tolerance::default(),
    );
    if let Ok(t) = r {
        assert!(
            t.links.iter().chain(&t.joints).all(|z| fin(*z)),
            "Ok with non-finite numbers: {t:?}"
        );
    }
}

/// `path_with_timing3` (that is `dyad3_chosen`): `W`, `Z` pass the checks, but the
/// circle point `P_0 − Z` overflows.
#[test]
fn bug_path_with_timing3_circle_point_overflows() {
    let r = path_with_timing3(
        [c(0.0, f64::MAX), c(0.0, 0.0), c(0.0, 0.0)],
        [1.6621585933198717, 7.779903771083928],
        [-2.0964991907744492, 0.0],
        &Tolerance::default(),
    );
    if let Ok(d) = r {
        assert!(
            fin(d.w) && fin(d.z) && fin(d.pivot) && fin(d.circle_point),
            "Ok with non-finite numbers: {d:?}"
        );
    }
}

/// A link turning by a full turn (2π, e.g. 360° converted to radians) does not move: its
/// column `e^{iβ} − 1` is zero, exactly as for β = 0, which gives `Err(Singular)`. With
/// β = 2π the column is ~2.4e-16 instead of 0 and the rank test (relative to the column's
/// own norm, so blind to a column that is tiny next to the others) accepts it: `Ok` with an
/// arbitrary W (here the data come from W = 0, and the module returns W ≈ 0.86 + 1.21i,
/// which fits the loop equations only because W is multiplied by ~1e-16).
#[test]
fn bug_still_link_is_not_singular_full_turn() {
    let tol = Tolerance::default();
    let m = Motion {
        p0: c(-2.0039402478629578, 4.177480916091728),
        delta: vec![
            c(3.039293684496665, -8.693581732345326),
            c(0.07792274520243447, 0.0364934431991486),
        ],
        alpha: vec![-3.3635054881090576, -0.018571392690487843],
    };
    assert!(matches!(
        dyad3_chosen(&m, [0.0, 0.0], &tol),
        Err(ModuleError::Singular(_))
    ));
    let tau = std::f64::consts::TAU;
    let r = dyad3_chosen(&m, [tau, tau], &tol);
    assert!(matches!(r, Err(ModuleError::Singular(_))), "{r:?}");
}

/// The same with β = [1e-12, 1e-12] (below the 1e-6 rad angle tolerance, so "zero" by the
/// crate's own policy): data from W = 0, Z = −3.5126i; the module returns
/// W ≈ −0.2835 − 0.0893i, Z ≈ 4.9e-10 + 0.98905i (relative residual ~1e-10, accepted).
#[test]
fn bug_still_link_is_not_singular_tiny_rotation() {
    let tol = Tolerance::default();
    let m = Motion {
        p0: c(0.0, -3.512576976200911),
        delta: vec![
            c(1.7315578836324865, 0.4564512737195945),
            c(3.003650073780711, 1.6915104623102555),
        ],
        alpha: vec![0.5154879075777685, -5.257416634885071],
    };
    let r = dyad3_chosen(&m, [1e-12, 1e-12], &tol);
    match r {
        Err(ModuleError::Singular(_)) => {}
        Ok(d) => assert!(
            d.w.norm() < 1e-6,
            "W should be 0 (the data come from W = 0), got {:?}",
            d.w
        ),
        Err(e) => panic!("{e:?}"),
    }
}

/// A motion in which the circle point of the generating dyad is fixed at positions 0, 2, 3
/// and 4 (W does not rotate there: β = [−0.508, 2π, 2π, 0]) has a continuum of Burmester
/// dyads (any pivot on the bisector of C_0 C_1). `dyad5` documents "at most four" pairs and
/// `Err(Singular)` for degenerate equations, but returns hundreds of "solutions" (the
/// scan's samples of the continuum; 207 with 360 samples).
#[test]
fn bug_dyad5_continuum_gives_hundreds_of_pairs() {
    let m = Motion {
        p0: c(0.0, 6.4194206467648485),
        delta: vec![
            c(0.886613918186102, -0.23025287824568963),
            c(4.272135756586504, -6.2955124297108505),
            c(-0.8196966070364459, -9.120918342594303),
            c(4.501191469065767, -5.532370375263409),
        ],
        alpha: vec![
            0.0,
            -1.9491550226187258,
            2.9623342896893403,
            -1.7756231318153557,
        ],
    };
    match dyad5(&m, &fast5()) {
        Ok(o) => assert!(
            o.solutions.len() <= 4,
            "{} Burmester pairs",
            o.solutions.len()
        ),
        Err(e) => assert!(matches!(e, ModuleError::Singular(_)), "{e:?}"),
    }
}

#[test]
fn regression_circle_point_centre_is_scale_free() {
    // Guards bug 1 (dyad3_circle_point NaN for huge coordinates or a huge W): the
    // circumcentre is computed translated and scaled, so the same figure at any scale up
    // to ~1e300 gives the same (scaled) centre and finite β, and a centre that cannot be
    // represented is an error, never an `Ok` holding NaN.
    let tol = Tolerance::default();
    let alpha = vec![0.3, 0.8];
    let unit = dyad3_circle_point(
        c(1.0, 1.0),
        &{
            let p0 = c(2.0, 0.0);
            let delta = alpha.iter().map(|a| p0 * cis(*a) - p0).collect();
            Motion {
                p0,
                delta,
                alpha: alpha.clone(),
            }
        },
        &tol,
    )
    .unwrap();
    for s in [1e-200, 1e103, 1e200, 1e300] {
        let p0 = c(2.0 * s, 0.0);
        let delta = alpha.iter().map(|a| p0 * cis(*a) - p0).collect();
        let m = Motion {
            p0,
            delta,
            alpha: alpha.clone(),
        };
        let d = dyad3_circle_point(c(s, s), &m, &tol).unwrap();
        check_dyad(&d).unwrap();
        assert!(
            d.pivot.norm() <= 1e-12 * s,
            "scale {s}: pivot {:?}",
            d.pivot
        );
        for j in 0..2 {
            assert!(
                (d.beta[j] - unit.beta[j]).abs() < 1e-12,
                "scale {s}: {:?}",
                d.beta
            );
        }
    }
    // Nearly collinear points with the degeneracy threshold off: W far beyond 1e154.
    let m = Motion {
        p0: c(1e50, 0.0),
        delta: vec![c(0.0, -4.804268324531629), c(1.0, 0.8982513904970983)],
        alpha: vec![0.0, 1e-8],
    };
    let tol0 = Tolerance {
        geometric: 0.0,
        ..Tolerance::default()
    };
    match dyad3_circle_point(c(1e-112, 0.0), &m, &tol0) {
        Ok(d) => check_dyad(&d).unwrap(),
        Err(e) => assert!(
            matches!(e, ModuleError::InvalidInput(_) | ModuleError::Degenerate(_)),
            "{e:?}"
        ),
    }
    // A centre beyond f64::MAX: a documented error.
    let m = Motion {
        p0: c(0.0, 0.0),
        delta: vec![c(0.0, 0.0), c(0.0, 0.0)],
        alpha: vec![1.0, 2.0],
    };
    let r = dyad3_circle_point(c(f64::MAX, f64::MAX), &m, &tol);
    assert!(matches!(r, Err(ModuleError::InvalidInput(_))), "{r:?}");
}

#[test]
fn regression_overflowing_results_are_invalid_input() {
    // Guards bug 2 (Ok results holding inf because a derived sum overflows): the triad's
    // joint, the function generator's ground and the dyad's circle point near f64::MAX are
    // `Err(InvalidInput)` ("input magnitudes too large"), not `Ok` with infinities.
    let tol = Tolerance::default();
    let t = triad3(
        c(-1e308, 0.0),
        c(1e308, 0.0),
        [c(0.0, 0.0), c(0.0, 0.0)],
        [Some([-1.08, 0.4]), Some([0.0, -0.5]), None],
        [-0.81, -0.54],
        &tol,
    );
    assert!(matches!(t, Err(ModuleError::InvalidInput(_))), "{t:?}");
    let f = function_generation3(
        [0.0, 1.1387191136556736],
        [-6.938163091679232, 4.466037565011578],
        [0.9947772214260553, 0.5],
        c(1e308, 0.0),
        &tol,
    );
    if let Ok(f) = f {
        assert!(fin(f.w) && fin(f.z) && fin(f.ground), "{f:?}");
    }
    let r = path_with_timing3(
        [c(0.0, f64::MAX), c(0.0, 0.0), c(0.0, 0.0)],
        [1.6621585933198717, 7.779903771083928],
        [-2.0964991907744492, 0.0],
        &tol,
    );
    assert!(matches!(r, Err(ModuleError::InvalidInput(_))), "{r:?}");
    // Ordinary data still solves.
    let ok = path_with_timing3(
        [c(0.0, 1.0), c(0.5, 1.2), c(0.9, 1.1)],
        [0.4, 0.9],
        [-0.1, -0.3],
        &tol,
    );
    assert!(ok.is_ok(), "{ok:?}");
}

#[test]
fn regression_still_links_and_positions_are_singular() {
    // Guards bug 3 (a link or a position that does not move was not `Singular`): whole
    // turns and rotations below the angle tolerance count as no rotation in the rank
    // decision, in `solve_soc` and in the nonlinear modules' link solve (dyad4's root at a
    // position still for both links, which gave a "dyad" with links of ~1e9).
    let tol = Tolerance::default();
    let tau = std::f64::consts::TAU;
    let rhs = [c(1.0, -2.0), c(0.3, 0.1)];
    for still in [[tau, tau], [1e-12, 1e-12], [0.0, -tau], [2.0 * tau, 1e-9]] {
        let r = solve_soc(&[still, [0.7, -1.3]], &rhs, None, &tol);
        assert!(
            matches!(r, Err(ModuleError::Singular(_))),
            "{still:?}: {r:?}"
        );
        // A position at which no link moves (position 2 repeats the reference).
        let r = solve_soc(&[[0.4, still[0]], [0.7, still[1]]], &rhs, None, &tol);
        assert!(
            matches!(r, Err(ModuleError::Singular(_))),
            "{still:?}: {r:?}"
        );
    }
    // A still link is fine when the closure fixes it (a triad with a link that does not
    // turn): the rank is full and the solution is the linkage.
    let z = [c(1.0, 0.2), c(0.4, 1.3), c(-0.6, 0.5)];
    let rot = [[tau, tau], [-0.2, 0.1], [0.9, 1.4]];
    let delta: [Complex; 2] = [0, 1].map(|j| (0..3).map(|k| z[k] * cis_m1(rot[k][j])).sum());
    let t = triad3(
        c(0.0, 0.0),
        z[0] + z[1] + z[2],
        delta,
        [Some(rot[0]), None, Some(rot[2])],
        rot[1],
        &tol,
    )
    .unwrap();
    for (got, want) in t.links.iter().zip(&z) {
        assert!((got - want).norm() < 1e-12, "{t:?}");
    }
    // dyad4 at a nearly still configuration: W = −4.75i, Z = 0, α = [−5.6, 1e-9, 0]. The
    // second branch was accepted with links of ~5e9; now every solution fits the data.
    let m = Motion {
        p0: c(0.0, -4.751789763144412),
        delta: vec![
            c(2.4895062853627166, 8.799241357452065),
            c(-2.134166979015829, 8.997356540242905),
            c(3.0211645263285245, 8.419496247853647),
        ],
        alpha: vec![-5.616801498927548, 1e-9, 0.0],
    };
    if let Ok(o) = dyad4(&m, 2.5901586885559493, &tol) {
        for d in &o.solutions {
            assert!(d.w.norm() + d.z.norm() < 1e3, "spurious dyad {d:?}");
            assert!(dyad_residual(d, &m) <= 1e-8, "{d:?}");
        }
    }
}

#[test]
fn regression_dyad5_continuum_is_singular() {
    // Guards bug 4 (dyad5 returned hundreds of "Burmester pairs" for a motion with a
    // continuum of dyads): the continuum is `Err(Singular)` at any scan resolution, and an
    // `Ok` never holds more than four pairs.
    let m = Motion {
        p0: c(0.0, 6.4194206467648485),
        delta: vec![
            c(0.886613918186102, -0.23025287824568963),
            c(4.272135756586504, -6.2955124297108505),
            c(-0.8196966070364459, -9.120918342594303),
            c(4.501191469065767, -5.532370375263409),
        ],
        alpha: vec![
            0.0,
            -1.9491550226187258,
            2.9623342896893403,
            -1.7756231318153557,
        ],
    };
    for samples in [64, 360, 3600] {
        let tol = Tolerance {
            scan_samples: samples,
            ..Tolerance::default()
        };
        let r = dyad5(&m, &tol);
        assert!(
            matches!(r, Err(ModuleError::Singular(_))),
            "{samples}: {r:?}"
        );
    }
    // A regular five-position task still gives its pairs.
    let (g, w, z) = (c(0.5, -1.0), c(1.0, 0.3), c(0.4, 2.0));
    let beta = [0.5, 1.1, 1.8, 2.6];
    let alpha = vec![-0.12, -0.2, -0.18, -0.05];
    let p0 = g + w + z;
    let delta = (0..4)
        .map(|j| g + w * cis(beta[j]) + z * cis(alpha[j]) - p0)
        .collect();
    let o = dyad5(&Motion { p0, delta, alpha }, &fast5()).unwrap();
    assert!((1..=4).contains(&o.solutions.len()));
    assert!(o.solutions.iter().any(|d| (d.pivot - g).norm() < 1e-8));
}
