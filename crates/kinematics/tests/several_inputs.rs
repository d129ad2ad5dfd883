//! Linkages with several inputs: a five-bar driven by its two cranks jointly (the second
//! on a schedule of the first's angle), against the five-bar's closed form (two circles
//! intersected at every sample); its transmission angles on both input links reported but
//! not counted; a schedule that pulls the cranks apart stops at the dead point where the
//! two couplers stretch out; a 3-DOF six-link loop driven by three inputs (one of them
//! between two moving links) against its closed form; and the structural checks (inputs
//! against mobility, schedule).

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{
    BodyDef, CoupledInput, Defect, InputJoint, Linkage, SimOptions, Target, loops, simulate,
    transmission_joints,
};

const OA: Complex = Complex::new(0.0, 0.0);
const OB: Complex = Complex::new(2.0, 0.0);
const CRANK_A: f64 = 1.0;
const CRANK_B: f64 = 1.2;
const COUPLER_C: f64 = 2.0;
const COUPLER_D: f64 = 1.8;
/// Crank angles of the reference (degrees from the x axis).
const START: (f64, f64) = (60.0, 115.0);

/// The five-bar's joints at absolute crank angles (degrees), by the closed form: R is the
/// intersection of the circles about the cranks' tips on the left of A_tip → B_tip.
/// Nodes: O_A, A_tip, R, B_tip, O_B.
fn closed_form(a_deg: f64, b_deg: f64) -> Option<[Complex; 5]> {
    let pa = OA + Complex::from_polar(CRANK_A, a_deg.to_radians());
    let pb = OB + Complex::from_polar(CRANK_B, b_deg.to_radians());
    let l = (pb - pa).norm();
    let x = (COUPLER_C * COUPLER_C - COUPLER_D * COUPLER_D + l * l) / (2.0 * l);
    let h2 = COUPLER_C * COUPLER_C - x * x;
    (h2 >= 0.0).then(|| {
        let r = pa + (pb - pa) / l * Complex::new(x, h2.sqrt());
        [OA, pa, r, pb, OB]
    })
}

/// The five-bar with crank A (body 1) the input and crank B (body 4) a coupled input on
/// `schedule` (angles relative to the reference, radians).
fn five_bar(schedule: Vec<(f64, f64)>) -> Linkage {
    Linkage {
        bodies: vec![
            BodyDef::new(&[0, 4]),
            BodyDef::new(&[0, 1]),
            BodyDef::new(&[1, 2]),
            BodyDef::new(&[2, 3]),
            BodyDef::new(&[3, 4]),
        ],
        nodes: 5,
        ground: 0,
        input: InputJoint {
            node: 0,
            body_a: 0,
            body_b: 1,
        },
        coupled: vec![CoupledInput {
            joint: InputJoint {
                node: 4,
                body_a: 0,
                body_b: 4,
            },
            schedule,
        }],
        sliders: Vec::new(),
    }
}

/// Drives the five-bar from the reference through crank turns `turns` (degrees relative
/// to the reference, (A, B) per position, the first (0, 0)), both cranks in step.
fn drive(turns: &[(f64, f64)]) -> (Linkage, linksyn_kinematics::position::MotionReport) {
    let schedule = turns
        .iter()
        .map(|&(a, b)| (a.to_radians(), b.to_radians()))
        .collect();
    let linkage = five_bar(schedule);
    let reference = closed_form(START.0, START.1).unwrap().to_vec();
    let targets: Vec<Target> = turns[1..]
        .iter()
        .map(|&(a, b)| Target {
            input: a.to_radians(),
            expected: closed_form(START.0 + a, START.1 + b)
                .map(|p| p.iter().copied().enumerate().collect())
                .unwrap_or_default(),
        })
        .collect();
    let options = SimOptions {
        trace: (0..5).collect(),
        ..SimOptions::default()
    };
    let report = simulate(&linkage, &reference, &targets, &options).unwrap();
    (linkage, report)
}

#[test]
fn a_five_bar_driven_by_both_cranks_follows_its_closed_form() {
    let turns = [(0.0, 0.0), (20.0, -15.0), (45.0, -35.0)];
    let (linkage, report) = drive(&turns);
    assert!(report.defect_free(), "{:?}", report.defects);
    assert!(report.positions.iter().all(|p| p.matches != Some(false)));
    // Between positions 0 -> 1 crank A turns 20° and B -15°: B at -15/20 of A's turn.
    let coupled = &linkage.coupled[0];
    assert!((coupled.angle_at(10f64.to_radians()) - (-7.5f64).to_radians()).abs() < 1e-12);
    assert!((coupled.angle_at(32.5f64.to_radians()) - (-25f64).to_radians()).abs() < 1e-12);
    assert!(
        report.samples.len() >= 45,
        "at most 1° of either crank a step"
    );
    for s in &report.samples {
        let a = s.input.to_degrees();
        let b = coupled.angle_at(s.input).to_degrees();
        let expected = closed_form(START.0 + a, START.1 + b).unwrap();
        for (k, p) in s.nodes.iter().enumerate() {
            assert!(
                (p - expected[k]).norm() < 1e-9,
                "node {k} at A {a:.3}°, B {b:.3}°: {p} vs {}",
                expected[k]
            );
        }
    }
}

#[test]
fn the_transmission_angles_of_both_input_links_are_reported_not_counted() {
    let linkage = five_bar(Vec::new());
    let watched = transmission_joints(&linkage, &loops(&linkage));
    let counted: Vec<usize> = watched
        .iter()
        .filter(|t| !t.on_input)
        .map(|t| t.node)
        .collect();
    assert_eq!(counted, vec![2], "only the couplers' joint R: {watched:?}");
    assert!(
        watched.iter().any(|t| t.node == 3 && t.on_input),
        "B_tip is on crank B"
    );
}

#[test]
fn cranks_pulled_apart_stop_where_the_couplers_stretch_out() {
    // Crank A turns to 150°, crank B to 10° (absolute): the tips end 3.9 apart, beyond
    // the couplers' 3.8, so the motion must stop at the stretched-out dead point.
    assert!(closed_form(150.0, 10.0).is_none());
    let (_, report) = drive(&[(0.0, 0.0), (90.0, -105.0)]);
    let dead = report
        .defects
        .iter()
        .find_map(|d| match *d {
            Defect::DeadPoint { at_input, .. } => Some(at_input.to_degrees()),
            _ => None,
        })
        .expect("a dead point");
    // Where the closed form stops closing along the joint interpolation.
    let reach = |a: f64| closed_form(START.0 + a, START.1 - a * 105.0 / 90.0).is_some();
    let (mut lo, mut hi) = (0.0, 90.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if reach(mid) { lo = mid } else { hi = mid }
    }
    assert!(
        (dead - lo).abs() < 1e-3,
        "dead point at {dead}°, the couplers stretch at {lo}°"
    );
}

#[test]
fn inputs_must_match_the_mobility_and_schedules_be_monotone() {
    let reference = closed_form(START.0, START.1).unwrap().to_vec();
    let targets = [Target::angle(0.1)];
    let mut one_input = five_bar(Vec::new());
    one_input.coupled.clear();
    let err = simulate(&one_input, &reference, &targets, &SimOptions::default()).unwrap_err();
    assert!(err.to_string().contains("not a 1-DOF linkage"), "{err}");
    let back_and_forth = five_bar(vec![(0.0, 0.0), (0.2, 0.1), (0.1, 0.3)]);
    let err = simulate(
        &back_and_forth,
        &reference,
        &targets,
        &SimOptions::default(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("strictly monotone"), "{err}");
    let mut wrong_joint = five_bar(Vec::new());
    wrong_joint.coupled[0].joint.node = 2;
    let err = simulate(&wrong_joint, &reference, &targets, &SimOptions::default()).unwrap_err();
    assert!(err.to_string().contains("coupled input 0"), "{err}");
}

/// Where `p` goes when turned by `deg` degrees about `o`.
fn turned(o: Complex, p: Complex, deg: f64) -> Complex {
    o + (p - o) * Complex::from_polar(1.0, deg.to_radians())
}

/// The intersection of the circles about `a` (radius `ra`) and `b` (radius `rb`) on the
/// side `side` (+1: left of a -> b).
fn circles(a: Complex, ra: f64, b: Complex, rb: f64, side: f64) -> Complex {
    let l = (b - a).norm();
    let x = (ra * ra - rb * rb + l * l) / (2.0 * l);
    a + (b - a) / l * Complex::new(x, side * (ra * ra - x * x).sqrt())
}

#[test]
fn a_three_input_loop_follows_its_closed_form() {
    // Ground O1-O2; crank A (O1 -> a), link L1 (a -> r) driven relative to A at a, links
    // L2 (r -> s) and L3 (s -> b), crank B (b -> O2). Nodes: O1 0, a 1, r 2, s 3, b 4, O2 5.
    let (o1, o2) = (Complex::new(0.0, 0.0), Complex::new(3.0, 0.0));
    let (a0, r0, b0) = (
        Complex::new(0.0, 1.0),
        Complex::new(0.9, 1.8),
        Complex::new(3.2, 1.1),
    );
    let (l2, l3) = (1.6, 1.4);
    let s0 = circles(r0, l2, b0, l3, 1.0);
    let joint = |node, body_a, body_b| InputJoint {
        node,
        body_a,
        body_b,
    };
    // Turns (degrees from the reference) at the positions: A, L1 relative to A, B.
    let turns: [(f64, f64, f64); 3] = [(0.0, 0.0, 0.0), (15.0, -10.0, 8.0), (35.0, -25.0, 20.0)];
    let knots = |k: usize| -> Vec<(f64, f64)> {
        let of = |t: &(f64, f64, f64)| [t.0, t.1, t.2][k].to_radians();
        turns.iter().map(|t| (t.0.to_radians(), of(t))).collect()
    };
    let linkage = Linkage {
        bodies: vec![
            BodyDef::new(&[0, 5]),
            BodyDef::new(&[0, 1]),
            BodyDef::new(&[1, 2]),
            BodyDef::new(&[2, 3]),
            BodyDef::new(&[3, 4]),
            BodyDef::new(&[4, 5]),
        ],
        nodes: 6,
        ground: 0,
        input: joint(0, 0, 1),
        coupled: vec![
            CoupledInput {
                joint: joint(1, 1, 2),
                schedule: knots(1),
            },
            CoupledInput {
                joint: joint(5, 0, 5),
                schedule: knots(2),
            },
        ],
        sliders: Vec::new(),
    };
    assert_eq!(linkage.mobility(), 3);
    let place = |ta: f64, tl: f64, tb: f64| -> [Complex; 6] {
        let a = turned(o1, a0, ta);
        let r = turned(a, turned(o1, r0, ta), tl);
        let b = turned(o2, b0, tb);
        [o1, a, r, circles(r, l2, b, l3, 1.0), b, o2]
    };
    let reference = [o1, a0, r0, s0, b0, o2].to_vec();
    let targets: Vec<Target> = turns[1..]
        .iter()
        .map(|t| Target {
            input: t.0.to_radians(),
            expected: place(t.0, t.1, t.2).into_iter().enumerate().collect(),
        })
        .collect();
    let options = SimOptions {
        trace: (0..6).collect(),
        ..SimOptions::default()
    };
    let report = simulate(&linkage, &reference, &targets, &options).unwrap();
    assert!(report.defect_free(), "{:?}", report.defects);
    for smp in &report.samples {
        let [l1, b] = [0, 1].map(|k| linkage.coupled[k].angle_at(smp.input).to_degrees());
        let want = place(smp.input.to_degrees(), l1, b);
        for (k, p) in smp.nodes.iter().enumerate() {
            assert!((p - want[k]).norm() < 1e-9, "node {k}: {p} vs {}", want[k]);
        }
    }
}
