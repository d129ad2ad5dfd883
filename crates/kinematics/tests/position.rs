//! Position analysis: the solver against closed forms, Grashof classes, the V1 linkage of the
//! validation vectors (defects, transmission angles), six-bars, an eight-bar with a triad,
//! an order defect.

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{
    BodyDef, BranchReason, Configuration, Defect, InputJoint, Linkage, Method, PositionSolver,
    SimOptions, SolverOptions, Target, simulate,
};
use std::f64::consts::PI;

fn c(re: f64, im: f64) -> Complex {
    Complex::new(re, im)
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

fn linkage(bodies: &[&[usize]], nodes: usize, input: (usize, usize, usize)) -> Linkage {
    Linkage {
        bodies: bodies.iter().map(|b| BodyDef::new(b)).collect(),
        nodes,
        ground: 0,
        input: InputJoint {
            node: input.0,
            body_a: input.1,
            body_b: input.2,
        },
        coupled: Vec::new(),
        sliders: Vec::new(),
    }
}

fn opts(method: Method) -> SolverOptions {
    SolverOptions {
        method,
        ..SolverOptions::default()
    }
}

/// The point at distances `r1` from `p1` and `r2` from `p2`, on the left of `p1 → p2` when
/// `side > 0`.
fn circle_point(p1: Complex, r1: f64, p2: Complex, r2: f64, side: f64) -> Complex {
    let d = (p2 - p1).norm();
    let l = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    let h = (r1 * r1 - l * l).sqrt();
    p1 + (p2 - p1) / d * c(l, side * h)
}

/// Four-bar O2 = 0, A = 1, B = 2, O4 = 3: ground {0, 3}, crank {0, 1}, coupler {1, 2},
/// rocker {2, 3}; crank a, coupler b, rocker c, ground d; crank at `theta0`; B on side
/// `mode` of the line A → O4. Input: the crank relative to the ground.
fn four_bar(a: f64, b: f64, cc: f64, d: f64, theta0: f64, mode: f64) -> (Linkage, Vec<Complex>) {
    let l = linkage(&[&[0, 3], &[0, 1], &[1, 2], &[2, 3]], 4, (0, 0, 1));
    let pa = Complex::from_polar(a, theta0);
    let o4 = c(d, 0.0);
    let pb = circle_point(pa, b, o4, cc, mode);
    (l, vec![c(0.0, 0.0), pa, pb, o4])
}

/// Freudenstein: the two output angles ψ (of O4 → B) for crank angle φ, from
/// K1 cos ψ − K2 cos φ + K3 = cos(φ − ψ), K1 = d/a, K2 = d/c, K3 = (a² − b² + c² + d²)/(2ac),
/// written P cos ψ + Q sin ψ + R = 0.
fn freudenstein(a: f64, b: f64, cc: f64, d: f64, phi: f64) -> Option<[f64; 2]> {
    let (k1, k2, k3) = (
        d / a,
        d / cc,
        (a * a - b * b + cc * cc + d * d) / (2.0 * a * cc),
    );
    let (p, q, r) = (phi.cos() - k1, phi.sin(), k2 * phi.cos() - k3);
    let m = (p * p + q * q).sqrt();
    let x = -r / m;
    if x.abs() > 1.0 {
        return None;
    }
    let base = q.atan2(p);
    let roots = [base + x.acos(), base - x.acos()];
    for psi in roots {
        let res = k1 * psi.cos() - k2 * phi.cos() + k3 - (phi - psi).cos();
        assert!(res.abs() < 1e-12, "Freudenstein residual {res}");
    }
    Some(roots)
}

fn wrap(t: f64) -> f64 {
    linksyn_kinematics::wrap(t)
}

/// Drives from the reference in `step` increments up to `to` (one solver call per sample),
/// returning every configuration.
fn drive_samples(s: &PositionSolver, to: f64, step: f64) -> Vec<Configuration> {
    let n = (to.abs() / step).ceil() as usize;
    let mut cur = s.reference_configuration();
    let mut out = vec![cur.clone()];
    for k in 1..=n {
        let t = to * k as f64 / n as f64;
        cur = s.drive(&cur, t).expect("no dead point expected");
        out.push(cur.clone());
    }
    out
}

/// All node-pair distances on every body are those of the reference; ground nodes fixed.
fn assert_rigid(l: &Linkage, reference: &[Complex], p: &[Complex], tol: f64) {
    for body in &l.bodies {
        for &i in &body.nodes {
            for &j in &body.nodes {
                let e = ((p[i] - p[j]).norm() - (reference[i] - reference[j]).norm()).abs();
                assert!(e < tol, "distance {i}-{j} changed by {e}");
            }
        }
    }
    for &n in &l.bodies[l.ground].nodes {
        assert!((p[n] - reference[n]).norm() < tol, "ground node {n} moved");
    }
}

fn max_dist(a: &[Complex], b: &[Complex]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0, |m: f64, (x, y)| m.max((x - y).norm()))
}

/// Round trip: out to `to` and back to 0 in 1° steps; rigid throughout; returns to the
/// reference. Returns the node positions along the way out.
fn round_trip(l: &Linkage, r: &[Complex], method: Method, to: f64) -> Vec<Vec<Complex>> {
    let s = PositionSolver::new(l, r, opts(method)).unwrap();
    let out = drive_samples(&s, to, deg(1.0));
    let mut cur = out.last().unwrap().clone();
    let mut traj = Vec::new();
    for cfg in &out {
        let p = s.node_positions(cfg);
        assert_rigid(l, r, &p, 1e-9);
        assert!(s.residual(cfg) < 1e-9);
        traj.push(p);
    }
    let n = out.len() - 1;
    for k in (0..n).rev() {
        let t = to * k as f64 / n as f64;
        cur = s.drive(&cur, t).expect("no dead point on the way back");
        let p = s.node_positions(&cur);
        assert_rigid(l, r, &p, 1e-9);
        // Same configuration at the same input on the way back.
        assert!(max_dist(&p, &traj[k]) < 1e-9, "hysteresis at step {k}");
    }
    assert_eq!(cur.input, 0.0);
    assert!(max_dist(&s.node_positions(&cur), r) < 1e-9);
    traj
}

// ---------------------------------------------------------------------------------------
// Four-bar against Freudenstein, both assembly modes, both methods.

#[test]
fn four_bar_matches_freudenstein_both_modes() {
    let (a, b, cc, d) = (1.0, 3.5, 3.0, 4.0);
    let theta0 = deg(30.0);
    for mode in [1.0, -1.0] {
        let (l, r) = four_bar(a, b, cc, d, theta0, mode);
        let psi0 = (r[2] - r[3]).arg();
        let roots0 = freudenstein(a, b, cc, d, theta0).unwrap();
        // Which root is this assembly mode?
        let k = if wrap(roots0[0] - psi0).abs() < 1e-12 {
            0
        } else {
            assert!(wrap(roots0[1] - psi0).abs() < 1e-12);
            1
        };
        for method in [Method::ClosedForm, Method::Newton] {
            let s = PositionSolver::new(&l, &r, opts(method)).unwrap();
            assert_eq!(s.method(), method);
            let samples = drive_samples(&s, 2.0 * PI, deg(1.0));
            assert_eq!(samples.len(), 361);
            for cfg in &samples {
                let p = s.node_positions(cfg);
                let phi = theta0 + cfg.input;
                assert!((p[1] - Complex::from_polar(a, phi)).norm() < 1e-12);
                let psi = (p[2] - p[3]).arg();
                let roots = freudenstein(a, b, cc, d, phi).unwrap();
                assert!(
                    wrap(roots[k] - psi).abs() < 1e-10,
                    "mode {mode} {method:?} at {}: {} vs {}",
                    phi.to_degrees(),
                    psi,
                    roots[k]
                );
                // The other root is the other assembly mode, not this one.
                assert!(wrap(roots[1 - k] - psi).abs() > 1e-3);
            }
            // A full turn of the crank returns the reference.
            let last = s.node_positions(samples.last().unwrap());
            assert!(max_dist(&last, &r) < 1e-10);
        }
    }
}

#[test]
fn closed_form_and_newton_agree_on_a_four_bar() {
    let (l, r) = four_bar(1.0, 3.5, 3.0, 4.0, deg(30.0), 1.0);
    let cf = PositionSolver::new(&l, &r, opts(Method::ClosedForm)).unwrap();
    let nr = PositionSolver::new(&l, &r, opts(Method::Newton)).unwrap();
    let auto = PositionSolver::new(&l, &r, SolverOptions::default()).unwrap();
    assert_eq!(auto.method(), Method::ClosedForm);
    let (mut a, mut b) = (cf.reference_configuration(), nr.reference_configuration());
    for k in 1..=720 {
        let t = -deg(0.5) * k as f64;
        a = cf.drive(&a, t).unwrap();
        b = nr.drive(&b, t).unwrap();
        assert!(max_dist(&cf.node_positions(&a), &nr.node_positions(&b)) < 1e-10);
        for (pa, pb) in a.poses.iter().zip(&b.poses) {
            assert!(
                (pa.phi - pb.phi).abs() < 1e-10,
                "rotations follow continuously"
            );
        }
    }
}

/// Without per-sample conditioning the reference's is still recorded and the motion's
/// findings are the same (a Grashof double-rocker's dead point included).
#[test]
fn per_sample_conditioning_off_changes_no_finding() {
    for (l, r) in [
        four_bar(1.0, 3.5, 3.0, 4.0, deg(30.0), 1.0),
        four_bar(3.0, 1.0, 3.5, 2.0, deg(60.0), 1.0),
    ] {
        let targets: Vec<Target> = [90.0, 180.0]
            .iter()
            .map(|&t| Target::angle(deg(t)))
            .collect();
        let on = simulate(&l, &r, &targets, &SimOptions::default()).unwrap();
        let off = SimOptions {
            sample_conditioning: false,
            ..SimOptions::default()
        };
        let off = simulate(&l, &r, &targets, &off).unwrap();
        assert_eq!(on.defects, off.defects);
        assert_eq!(off.samples[0].conditioning, on.samples[0].conditioning);
        assert!(off.samples[1..].iter().all(|s| s.conditioning.is_none()));
        assert_eq!(on.samples.len(), off.samples.len());
    }
}

// ---------------------------------------------------------------------------------------
// Grashof classes.

#[test]
fn crank_rocker_turns_without_dead_points() {
    let (l, r) = four_bar(1.0, 3.5, 3.0, 4.0, deg(30.0), 1.0);
    let targets: Vec<Target> = [90.0, 180.0, 270.0, 360.0]
        .iter()
        .map(|&t| Target::angle(deg(t)))
        .collect();
    for method in [Method::ClosedForm, Method::Newton] {
        let o = SimOptions {
            solver: opts(method),
            trace: vec![2],
            ..SimOptions::default()
        };
        let rep = simulate(&l, &r, &targets, &o).unwrap();
        assert!(rep.defect_free(), "{:?}", rep.defects);
        assert_eq!(rep.samples.len(), 361);
        assert!(rep.positions.iter().all(|p| p.reached));
        assert!(
            rep.samples
                .iter()
                .all(|s| s.conditioning.is_some_and(|c| c > 1e-2))
        );
        // Trajectory of B: on the rocker's circle, closed after a turn.
        for s in &rep.samples {
            assert!(((s.nodes[0] - r[3]).norm() - 3.0).abs() < 1e-12);
        }
        assert!((rep.samples[360].nodes[0] - r[2]).norm() < 1e-10);
    }
}

/// Dead-point checks for a linkage whose input stops at `limits` (absolute angles of the
/// driven link, degrees), starting from `theta0`; `collinear` = the two nodes which with the
/// dead-point joint become collinear.
fn check_dead_points(
    l: &Linkage,
    r: &[Complex],
    theta0: f64,
    limits: (f64, f64),
    collinear: (usize, usize, usize),
) {
    for method in [Method::ClosedForm, Method::Newton] {
        for (dir, lim) in [(1.0, limits.1), (-1.0, limits.0)] {
            let o = SimOptions {
                solver: opts(method),
                ..SimOptions::default()
            };
            let beyond = deg(lim) - theta0 + dir * deg(5.0);
            let rep = simulate(l, r, &[Target::angle(beyond)], &o).unwrap();
            let dead: Vec<(f64, f64)> = rep
                .defects
                .iter()
                .filter_map(|d| match d {
                    Defect::DeadPoint {
                        at_input,
                        conditioning,
                    } => Some((*at_input, *conditioning)),
                    _ => None,
                })
                .collect();
            assert_eq!(dead.len(), 1, "{method:?} {:?}", rep.defects);
            let (at, cond) = dead[0];
            assert!(cond < 1e-4);
            let expect = deg(lim) - theta0;
            assert!(
                (at - expect).abs() < 1e-7,
                "{method:?}: dead point at {} deg, by hand {} deg",
                (at + theta0).to_degrees(),
                lim
            );
            assert!(rep.defects.contains(&Defect::Branch {
                between: (0, 1),
                reason: BranchReason::DeadPoint { at_input: at },
            }));
            assert!(!rep.positions[1].reached);
            assert!(
                rep.samples
                    .iter()
                    .all(|s| s.conditioning.is_some_and(f64::is_finite))
            );
            // At the dead point the two links are collinear.
            let s = PositionSolver::new(l, r, opts(method)).unwrap();
            let cfg = s
                .drive(&s.reference_configuration(), beyond)
                .unwrap_err()
                .last;
            let p = s.node_positions(&cfg);
            let (j, u, v) = collinear;
            let sin = linksyn_kinematics::complex::cross(p[u] - p[j], p[v] - p[j])
                / ((p[u] - p[j]).norm() * (p[v] - p[j]).norm());
            assert!(sin.abs() < 1e-4, "not collinear: {sin}");
        }
    }
}

#[test]
fn grashof_double_rocker_dead_points_by_hand() {
    // Shortest link the coupler (b = 1): a Grashof double rocker. Crank a = 3, rocker c = 3.5,
    // ground d = 4. Driven at O2 the crank stops where coupler and rocker are collinear,
    // |A − O4| = c ± b: cos θ = (a² + d² − (c ± b)²) / (2ad).
    let (a, b, cc, d) = (3.0, 1.0, 3.5, 4.0);
    let lim = |s: f64| ((a * a + d * d - (cc + s * b).powi(2)) / (2.0 * a * d)).acos();
    let (lo, hi) = (lim(-1.0).to_degrees(), lim(1.0).to_degrees());
    assert!((lo - 38.624_9).abs() < 1e-3 && (hi - 78.585_0).abs() < 1e-3);
    let theta0 = deg(60.0);
    for mode in [1.0, -1.0] {
        let (l, r) = four_bar(a, b, cc, d, theta0, mode);
        check_dead_points(&l, &r, theta0, (lo, hi), (2, 1, 3));
    }
}

#[test]
fn grashof_double_rocker_driven_by_the_rocker_stops_at_crank_coupler_collinearity() {
    // The same linkage driven at O4: the dead points are the crank–coupler collinearities,
    // |B − O2| = a ± b, with B = O4 + c e^{iψ}: cos ψ = ((a ± b)² − c² − d²) / (2cd).
    let (a, b, cc, d) = (3.0, 1.0, 3.5, 4.0);
    let lim = |s: f64| (((a + s * b).powi(2) - cc * cc - d * d) / (2.0 * cc * d)).acos();
    let (lo, hi) = (lim(1.0).to_degrees(), lim(-1.0).to_degrees());
    assert!(lo < hi);
    let (_, r) = four_bar(a, b, cc, d, deg(60.0), 1.0);
    let psi0 = (r[2] - r[3]).arg();
    assert!(psi0.to_degrees() > lo && psi0.to_degrees() < hi);
    // Input: the rocker (body 3) relative to the ground about O4 (node 3).
    let l = linkage(&[&[0, 3], &[0, 1], &[1, 2], &[2, 3]], 4, (3, 0, 3));
    check_dead_points(&l, &r, psi0, (lo, hi), (1, 0, 2));
}

#[test]
fn non_grashof_triple_rocker_dead_point() {
    // a = 2, b = 3, c = 2.5, d = 4: s + l = 6 > p + q = 5.5. The crank swings through 0
    // between ±acos((a² + d² − (b + c)²)/(2ad)).
    let (a, b, cc, d): (f64, f64, f64, f64) = (2.0, 3.0, 2.5, 4.0);
    let hi = ((a * a + d * d - (b + cc) * (b + cc)) / (2.0 * a * d))
        .acos()
        .to_degrees();
    let (l, r) = four_bar(a, b, cc, d, 0.0, 1.0);
    check_dead_points(&l, &r, 0.0, (-hi, hi), (2, 1, 3));
}

#[test]
fn reference_at_a_dead_point_is_reported() {
    // The Grashof double rocker with coupler and rocker collinear in the reference.
    let (a, b, d) = (3.0, 1.0, 4.0);
    let pa = Complex::from_polar(a, deg(60.0));
    let o4 = c(d, 0.0);
    let pb = pa + (o4 - pa) / (o4 - pa).norm() * b;
    let l = linkage(&[&[0, 3], &[0, 1], &[1, 2], &[2, 3]], 4, (0, 0, 1));
    let r = vec![c(0.0, 0.0), pa, pb, o4];
    let s = PositionSolver::new(&l, &r, SolverOptions::default()).unwrap();
    assert!(!s.has_closed_form()); // the dyad has no assembly sign
    assert!(s.conditioning(&s.reference_configuration()) < 1e-12);
    for dir in [1.0, -1.0] {
        let rep = simulate(
            &l,
            &r,
            &[Target::angle(dir * deg(5.0))],
            &SimOptions::default(),
        )
        .unwrap();
        let dead = rep
            .defects
            .iter()
            .filter(|d| matches!(d, Defect::DeadPoint { at_input, .. } if *at_input == 0.0))
            .count();
        assert_eq!(dead, 1, "{:?}", rep.defects);
        assert!(
            rep.samples
                .iter()
                .all(|s| s.conditioning.is_some_and(f64::is_finite)
                    && s.transmission.iter().all(|t| t.is_finite()))
        );
    }
}

// ---------------------------------------------------------------------------------------
// V1 of the validation vectors (numbers copied from precision-position-vectors.md).

const V1_CRANK: [f64; 5] = [30.0, 60.0, 100.0, 140.0, 190.0];
const V1_P: [(f64, f64); 5] = [
    (0.174801595, 3.728731894),
    (0.268674712, 4.159805696),
    (-0.092459305, 4.285702839),
    (-0.692576982, 3.943863576),
    (-1.348198154, 3.108187805),
];
const V1_COUPLER: [f64; 5] = [
    44.089157209,
    36.022723330,
    30.596419295,
    30.730441121,
    38.323878423,
];

/// V1: O2 = 0, A = 1, B = 2, O4 = 3, P = 4; ground {0, 3}, crank {0, 1}, coupler {1, 2, 4},
/// rocker {2, 3}, at pose 1.
fn v1() -> (Linkage, Vec<Complex>) {
    let l = linkage(&[&[0, 3], &[0, 1], &[1, 2, 4], &[2, 3]], 5, (0, 0, 1));
    let a = Complex::from_polar(1.0, deg(30.0));
    let o4 = c(4.0, 0.0);
    let b = circle_point(a, 3.5, o4, 3.0, 1.0); // left of A → O4
    let p = a + c(0.5, 0.8) * (b - a);
    (l, vec![c(0.0, 0.0), a, b, o4, p])
}

/// Expected A, B, P at pose j (0-based) from the table.
fn v1_expected(j: usize) -> Vec<(usize, Complex)> {
    let a = Complex::from_polar(1.0, deg(V1_CRANK[j]));
    let b = a + Complex::from_polar(3.5, deg(V1_COUPLER[j]));
    vec![(1, a), (2, b), (4, c(V1_P[j].0, V1_P[j].1))]
}

fn v1_targets(poses: &[usize]) -> Vec<Target> {
    poses
        .iter()
        .map(|&j| Target {
            input: deg(V1_CRANK[j] - V1_CRANK[0]),
            expected: v1_expected(j),
        })
        .collect()
}

/// The transmission angle at B (node 2) between coupler (through A) and rocker (through O4).
fn at_b(rep: &linksyn_kinematics::position::MotionReport) -> usize {
    rep.transmission
        .iter()
        .position(|t| t.joint.node == 2 && t.joint.through == (1, 3))
        .expect("transmission angle at B")
}

#[test]
fn v1_reference_matches_the_table() {
    let (_, r) = v1();
    assert!((r[4] - c(V1_P[0].0, V1_P[0].1)).norm() < 1e-8);
    assert!(((r[2] - r[1]).arg().to_degrees() - V1_COUPLER[0]).abs() < 1e-7);
}

#[test]
fn v1_is_defect_free_through_poses_1_to_5() {
    let (l, r) = v1();
    for method in [Method::ClosedForm, Method::Newton] {
        let o = SimOptions {
            solver: opts(method),
            trace: vec![4],
            ..SimOptions::default()
        };
        let rep = simulate(&l, &r, &v1_targets(&[1, 2, 3, 4]), &o).unwrap();
        assert!(rep.defect_free(), "{:?}", rep.defects);
        assert_eq!(rep.direction, 1.0);
        for (j, p) in rep.positions.iter().enumerate().skip(1) {
            assert!(p.reached && p.matches == Some(true), "pose {}", j + 1);
            assert!(p.error.unwrap() < 1e-8);
            // The traced coupler point is the table's P at the precision positions.
            let s = &rep.samples[p.sample.unwrap()];
            assert!((s.nodes[0] - c(V1_P[j].0, V1_P[j].1)).norm() < 1e-8);
        }
        assert_eq!(rep.samples.len(), 161);
        // Transmission angle at B over poses 1-5: [57.8393, 100.2866] degrees.
        let t = &rep.transmission[at_b(&rep)];
        assert_eq!(t.joint.bodies, (2, 3));
        assert!(
            (t.min.to_degrees() - 57.8393).abs() < 1e-4,
            "{}",
            t.min.to_degrees()
        );
        assert!(
            (t.max.to_degrees() - 100.2866).abs() < 1e-4,
            "{}",
            t.max.to_degrees()
        );
        assert_eq!(t.min_at, 0);
        assert!((rep.samples[t.max_at].input.to_degrees() - 150.0).abs() < 1e-9);
        assert!(!t.sign_change);
        // Every transmission angle: at A (crank–coupler, through O2 and B) and at B.
        assert_eq!(rep.transmission.len(), 2);
        // The crank–coupler angle is on the input link: not a transmission quality.
        let (k, worst) = rep.min_transmission.unwrap();
        assert_eq!(k, at_b(&rep));
        assert!((worst.to_degrees() - 57.8393).abs() < 1e-4);
        assert!(
            rep.transmission
                .iter()
                .any(|t| t.joint.on_input && t.joint.node == 1)
        );
        // Sampled crank monotone.
        assert!(rep.samples.windows(2).all(|w| w[1].input > w[0].input));
    }
}

#[test]
fn v1_transmission_range_over_a_full_revolution() {
    let (l, r) = v1();
    let rep = simulate(&l, &r, &[Target::angle(2.0 * PI)], &SimOptions::default()).unwrap();
    assert!(rep.defect_free());
    let t = &rep.transmission[at_b(&rep)];
    assert!(
        (t.min.to_degrees() - 54.3147).abs() < 1e-4,
        "{}",
        t.min.to_degrees()
    );
    assert!((t.max.to_degrees() - 100.2866).abs() < 1e-4);
    // The minimum at crank angle 0 (input 330°), by the law of cosines.
    assert!((rep.samples[t.min_at].input.to_degrees() - 330.0).abs() < 1e-9);
    let mu0 = ((3.5f64.powi(2) + 9.0 - 9.0) / (2.0 * 3.5 * 3.0)).acos();
    assert!((t.min - mu0).abs() < 1e-12);
}

#[test]
fn v1_with_the_other_rocker_dyad_has_a_branch_defect() {
    // O2 dyad + the dyad with ground pivot G and circle point C (pose 1).
    // Nodes O2 = 0, A = 1, C = 2, G = 3, P = 4.
    let g = c(7.8430520, 5.7650591);
    let c1 = c(8.4088537, 6.5610882);
    let a1 = Complex::from_polar(1.0, deg(30.0));
    let p1 = c(V1_P[0].0, V1_P[0].1);
    let l = linkage(&[&[0, 3], &[0, 1], &[1, 2, 4], &[2, 3]], 5, (0, 0, 1));
    let r = vec![c(0.0, 0.0), a1, c1, g, p1];
    let targets: Vec<Target> = (1..5)
        .map(|j| {
            let alpha = deg(V1_COUPLER[j] - V1_COUPLER[0]);
            let pj = c(V1_P[j].0, V1_P[j].1);
            let cj = pj + (c1 - p1) * Complex::from_polar(1.0, alpha);
            // The numbers are a synthesized dyad: C stays on its circle about G.
            assert!(((cj - g).norm() - (c1 - g).norm()).abs() < 1e-6);
            Target {
                input: deg(V1_CRANK[j] - V1_CRANK[0]),
                expected: vec![
                    (1, Complex::from_polar(1.0, deg(V1_CRANK[j]))),
                    (2, cj),
                    (4, pj),
                ],
            }
        })
        .collect();
    for method in [Method::ClosedForm, Method::Newton] {
        let o = SimOptions {
            solver: opts(method),
            ..SimOptions::default()
        };
        let rep = simulate(&l, &r, &targets, &o).unwrap();
        assert!(
            rep.defects.iter().any(|d| matches!(
                d,
                Defect::Branch {
                    between: (0, 1),
                    ..
                }
            )),
            "{method:?}: {:?}",
            rep.defects
        );
        assert!(
            !rep.defects
                .iter()
                .any(|d| matches!(d, Defect::NotAssembled { .. }))
        );
        assert!(
            !rep.defects
                .iter()
                .any(|d| matches!(d, Defect::Order { .. }))
        );
        assert_ne!(rep.positions[1].matches, Some(true));
        // This crank turns through all four angles: the continuation reaches them, in the
        // other assembly mode of the C dyad.
        assert!(rep.positions.iter().all(|p| p.reached));
        for d in &rep.defects {
            match d {
                Defect::Branch {
                    reason: BranchReason::ModeChange { error },
                    ..
                } => assert!(*error > 0.1),
                other => panic!("unexpected {other:?}"),
            }
        }
        // The transmission angle at C (coupler through A, rocker through G) changes sign
        // between the synthesized poses 1 and 2.
        let k = rep
            .transmission
            .iter()
            .position(|t| t.joint.node == 2 && t.joint.through == (1, 3))
            .unwrap();
        let s0 = rep.positions[0].expected_transmission[k].unwrap();
        let s1 = rep.positions[1].expected_transmission[k].unwrap();
        assert!(s0 * s1 < 0.0, "{s0} {s1}");
        // ... while along the continuous motion it keeps its sign.
        assert!(!rep.transmission[k].sign_change);
        for p in &rep.positions {
            assert!(p.expected_transmission[k].unwrap().is_finite());
        }
    }
}

#[test]
fn order_defect() {
    // Poses 1, 2, 4, 3: the crank has to turn back from 140° to 100°.
    let (l, r) = v1();
    let rep = simulate(&l, &r, &v1_targets(&[1, 3, 2]), &SimOptions::default()).unwrap();
    assert_eq!(rep.defects, vec![Defect::Order { between: (2, 3) }]);
    // The positions are still reached (the input reverses), in the synthesized configuration.
    assert!(
        rep.positions
            .iter()
            .all(|p| p.matches != Some(false) && p.reached)
    );
    // Angles 0, 40, 20 degrees (no expected positions).
    let rep = simulate(
        &l,
        &r,
        &[Target::angle(deg(40.0)), Target::angle(deg(20.0))],
        &SimOptions::default(),
    )
    .unwrap();
    assert_eq!(rep.defects, vec![Defect::Order { between: (1, 2) }]);
    // Negative travel is fine when monotone.
    let rep = simulate(
        &l,
        &r,
        &[Target::angle(deg(-40.0)), Target::angle(deg(-90.0))],
        &SimOptions::default(),
    )
    .unwrap();
    assert_eq!(rep.direction, -1.0);
    assert!(rep.defect_free());
}

#[test]
fn not_assembled_targets_are_reported() {
    let (l, r) = v1();
    let mut t = v1_targets(&[1]);
    t[0].expected[2].1 += c(0.1, 0.0); // P moved off the coupler
    let rep = simulate(&l, &r, &t, &SimOptions::default()).unwrap();
    assert!(
        rep.defects
            .iter()
            .any(|d| matches!(d, Defect::NotAssembled { position: 1, .. }))
    );
}

// ---------------------------------------------------------------------------------------
// Six-bars and an eight-bar.

/// Watt six-bar (ground = ternary link T1 = {O2, O4, O6}, ternary rocker T2 = {B, O4, C}
/// adjacent to it at O4): nodes O2 = 0, A = 1, B = 2, O4 = 3, C = 4, D = 5, O6 = 6, Q = 7
/// (a point of link 5). Bodies: 0 ground {0, 3, 6}, 1 crank {0, 1}, 2 coupler {1, 2},
/// 3 T2 {2, 3, 4}, 4 {4, 5, 7}, 5 {5, 6}.
fn watt() -> (Linkage, Vec<Complex>) {
    let l = linkage(
        &[
            &[0, 3, 6],
            &[0, 1],
            &[1, 2],
            &[2, 3, 4],
            &[4, 5, 7],
            &[5, 6],
        ],
        8,
        (0, 0, 1),
    );
    let r = vec![
        c(0.0, 0.0),
        Complex::from_polar(1.0, deg(60.0)),
        c(2.2, 2.9),
        c(4.0, 0.0),
        c(5.0, 2.5),
        c(6.8, 3.2),
        c(7.0, 0.0),
        c(6.0, 4.0),
    ];
    (l, r)
}

/// Stephenson six-bar (ternary links not adjacent): ground T1 {O2, O4, O6}, crank {O2, A},
/// ternary coupler T2 {A, B, C}, rocker {B, O4}, {C, D}, {D, O6}. Nodes O2 = 0, A = 1, B = 2,
/// O4 = 3, C = 4, D = 5, O6 = 6. Driven at O2 it is a crank and two dyads; driven at O6
/// (`triad = true`, body 5 relative to the ground) T2 with {A,O2}, {B,O4}, {C,D} is a triad.
fn stephenson(triad: bool) -> (Linkage, Vec<Complex>) {
    let input = if triad { (6, 0, 5) } else { (0, 0, 1) };
    let l = linkage(
        &[&[0, 3, 6], &[0, 1], &[1, 2, 4], &[2, 3], &[4, 5], &[5, 6]],
        7,
        input,
    );
    let r = vec![
        c(0.0, 0.0),
        Complex::from_polar(1.0, deg(60.0)),
        c(3.1, 2.6),
        c(4.0, 0.0),
        c(1.6, 3.9),
        // D and O6: away from dead points for either input.
        if triad { c(-0.5, 2.6) } else { c(-1.2, 3.4) },
        if triad { c(-1.5, 2.0) } else { c(-2.0, 0.5) },
    ];
    (l, r)
}

/// Eight-bar with an Assur group of class 3: ground {O1, O2, O3, O4}, crank {O1, A}, the triad
/// {A, E1, F} – {E1, E2, E3} – {E2, O2}, {E3, O3}, then the dyad {F, H}, {H, O4}.
/// Nodes O1 = 0, A = 1, E1 = 2, F = 3, E2 = 4, E3 = 5, O2 = 6, O3 = 7, H = 8, O4 = 9.
fn eight_bar() -> (Linkage, Vec<Complex>) {
    let l = linkage(
        &[
            &[0, 6, 7, 9],
            &[0, 1],
            &[1, 2, 3],
            &[2, 4, 5],
            &[4, 6],
            &[5, 7],
            &[3, 8],
            &[8, 9],
        ],
        10,
        (0, 0, 1),
    );
    let r = vec![
        c(0.0, 0.0),
        c(0.8, 0.6),
        c(2.5, 2.0),
        c(1.8, 2.6),
        c(4.0, 2.5),
        c(3.2, 0.8),
        c(5.5, 0.5),
        c(3.5, -1.5),
        c(0.5, 3.8),
        c(-1.0, 2.5),
    ];
    (l, r)
}

fn newton_vs_closed_form(l: &Linkage, r: &[Complex], to: f64) {
    let a = round_trip(l, r, Method::ClosedForm, to);
    let b = round_trip(l, r, Method::Newton, to);
    for (pa, pb) in a.iter().zip(&b) {
        assert!(max_dist(pa, pb) < 1e-9);
    }
}

#[test]
fn watt_six_bar_round_trip() {
    let (l, r) = watt();
    let s = PositionSolver::new(&l, &r, SolverOptions::default()).unwrap();
    assert!(s.has_closed_form());
    newton_vs_closed_form(&l, &r, deg(60.0));
    newton_vs_closed_form(&l, &r, deg(-60.0));
    let rep = simulate(
        &l,
        &r,
        &[Target::angle(deg(30.0)), Target::angle(deg(60.0))],
        &SimOptions {
            trace: vec![7],
            ..SimOptions::default()
        },
    )
    .unwrap();
    assert!(rep.defect_free(), "{:?}", rep.defects);
    // Watched: one angle per joint between moving links and loop (the two four-bar loops;
    // the checks by hand are in tests/transmission.rs).
    let nodes: Vec<usize> = rep.transmission.iter().map(|t| t.joint.node).collect();
    assert_eq!(nodes, vec![1, 2, 4, 5], "{:?}", rep.transmission);
    assert!(rep.min_transmission.unwrap().1 > 0.0);
}

#[test]
fn stephenson_six_bar_round_trip() {
    let (l, r) = stephenson(false);
    let s = PositionSolver::new(&l, &r, SolverOptions::default()).unwrap();
    assert!(s.has_closed_form());
    newton_vs_closed_form(&l, &r, deg(45.0));
    newton_vs_closed_form(&l, &r, deg(-45.0));
}

#[test]
fn stephenson_six_bar_with_a_triad_round_trip() {
    let (l, r) = stephenson(true);
    let s = PositionSolver::new(&l, &r, SolverOptions::default()).unwrap();
    assert!(!s.has_closed_form());
    assert_eq!(s.method(), Method::Newton);
    assert!(PositionSolver::new(&l, &r, opts(Method::ClosedForm)).is_err());
    round_trip(&l, &r, Method::Newton, deg(20.0));
    round_trip(&l, &r, Method::Newton, deg(-20.0));
}

#[test]
fn eight_bar_with_a_triad_round_trip() {
    let (l, r) = eight_bar();
    let s = PositionSolver::new(&l, &r, SolverOptions::default()).unwrap();
    assert!(!s.has_closed_form());
    let out = round_trip(&l, &r, Method::Newton, deg(40.0));
    round_trip(&l, &r, Method::Newton, deg(-40.0));
    // The triad really moves.
    assert!((out.last().unwrap()[2] - r[2]).norm() > 0.05);
    let rep = simulate(&l, &r, &[Target::angle(deg(40.0))], &SimOptions::default()).unwrap();
    assert!(rep.defect_free(), "{:?}", rep.defects);
}

// ---------------------------------------------------------------------------------------
// Input validation.

#[test]
fn invalid_linkages_are_errors() {
    let (l, r) = four_bar(1.0, 3.5, 3.0, 4.0, 0.5, 1.0);
    // A five-bar (2 DOF).
    let five = linkage(&[&[0, 4], &[0, 1], &[1, 2], &[2, 3], &[3, 4]], 5, (0, 0, 1));
    let r5 = vec![
        c(0.0, 0.0),
        c(0.0, 1.0),
        c(1.0, 2.0),
        c(2.0, 1.0),
        c(2.0, 0.0),
    ];
    assert!(PositionSolver::new(&five, &r5, SolverOptions::default()).is_err());
    assert!(PositionSolver::new(&l, &r[..3], SolverOptions::default()).is_err());
    let mut bad = r.clone();
    bad[2] = c(f64::NAN, 0.0);
    assert!(PositionSolver::new(&l, &bad, SolverOptions::default()).is_err());
    let mut li = l.clone();
    li.input.node = 2;
    assert!(PositionSolver::new(&li, &r, SolverOptions::default()).is_err());
    assert!(
        simulate(
            &l,
            &r,
            &[Target::angle(f64::INFINITY)],
            &SimOptions::default()
        )
        .is_err()
    );
}
