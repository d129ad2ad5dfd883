//! The transmission angle checked by hand: a four-bar against the law of cosines with the
//! crank angle (Freudenstein's transmission angle), a Watt six-bar against the law of
//! cosines in each of its two four-bar loops; which joints are watched; the coarse sweep
//! against the fine simulation (same defects, early exit, q_T).

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{
    BodyDef, Defect, InputJoint, Linkage, SimOptions, SweepOptions, Target, TransmissionJoint,
    fold, loops, outside_interval, simulate, sweep, transmission_joints,
};
use std::f64::consts::PI;

fn c(re: f64, im: f64) -> Complex {
    Complex::new(re, im)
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

/// The angle at `o` of the triangle (o, a, b) by the law of cosines, in [0, π].
fn law_of_cosines(o: Complex, a: Complex, b: Complex) -> f64 {
    let (p, q, r) = ((a - o).norm(), (b - o).norm(), (a - b).norm());
    ((p * p + q * q - r * r) / (2.0 * p * q))
        .clamp(-1.0, 1.0)
        .acos()
}

/// Four-bar O2 = 0, A = 1, B = 2, O4 = 3 with crank a, coupler b, rocker c, ground d, the
/// crank at 0 and B above the ground line.
fn four_bar(a: f64, b: f64, cc: f64, d: f64) -> (Linkage, Vec<Complex>) {
    let l = linkage(&[&[0, 3], &[0, 1], &[1, 2], &[2, 3]], 4, (0, 0, 1));
    let pa = c(a, 0.0);
    let o4 = c(d, 0.0);
    let e = (o4 - pa).norm();
    let x = (b * b - cc * cc + e * e) / (2.0 * e);
    let h = (b * b - x * x).sqrt();
    let pb = pa + (o4 - pa) / e * c(x, h);
    (l, vec![c(0.0, 0.0), pa, pb, o4])
}

#[test]
fn four_bar_watches_the_coupler_rocker_joint_with_the_classical_angle() {
    let (a, b, cc, d) = (1.0, 3.5, 3.0, 4.0);
    let (l, r) = four_bar(a, b, cc, d);
    assert_eq!(loops(&l), vec![vec![0, 1, 2, 3]]);
    let watched = transmission_joints(&l, &loops(&l));
    assert_eq!(
        watched,
        vec![
            // A: crank–coupler, on the input link (reported, not counted).
            TransmissionJoint {
                node: 1,
                bodies: (1, 2),
                through: (0, 2),
                on_input: true,
                across: None,
                across_other: None
            },
            // B: coupler (through A) – rocker (through O4).
            TransmissionJoint {
                node: 2,
                bodies: (2, 3),
                through: (1, 3),
                on_input: false,
                across: None,
                across_other: None
            },
        ]
    );
    // A full crank turn: at every sample, μ at B from the crank angle alone:
    // cos μ = (b² + c² − (a² + d² − 2ad cos θ)) / (2bc).
    let rep = simulate(
        &l,
        &r,
        &[Target::angle(2.0 * PI)],
        &SimOptions {
            trace: vec![0, 1, 2, 3],
            ..SimOptions::default()
        },
    )
    .unwrap();
    assert!(rep.defect_free());
    let k = rep
        .transmission
        .iter()
        .position(|t| t.joint.node == 2)
        .unwrap();
    let mut smallest = f64::INFINITY;
    for s in &rep.samples {
        let theta = s.input;
        let diag2 = a * a + d * d - 2.0 * a * d * theta.cos();
        let mu = ((b * b + cc * cc - diag2) / (2.0 * b * cc)).acos();
        assert!((s.transmission[k].abs() - mu).abs() < 1e-9, "θ = {theta}");
        smallest = smallest.min(mu.min(PI - mu));
    }
    // The smallest folded angle is at θ = 0: μ = acos((b² + c² − (d − a)²)/(2bc)).
    let mu0 = ((b * b + cc * cc - (d - a) * (d - a)) / (2.0 * b * cc)).acos();
    let (idx, worst) = rep.min_transmission.unwrap();
    assert_eq!(idx, k);
    assert!((worst - mu0.min(PI - mu0)).abs() < 1e-9 && (worst - smallest).abs() < 1e-12);
}

/// Watt six-bar: ground {O2, O4, O6}, crank {O2, A}, coupler {A, B}, ternary rocker
/// {B, O4, C}, ternary coupler {C, D, Q} (Q a point, not a joint), rocker {D, O6}.
/// Nodes O2 = 0, A = 1, B = 2, O4 = 3, C = 4, D = 5, O6 = 6, Q = 7.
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
        Complex::from_polar(1.0, 60f64.to_radians()),
        c(2.2, 2.9),
        c(4.0, 0.0),
        c(5.0, 2.5),
        c(6.8, 3.2),
        c(7.0, 0.0),
        c(6.0, 4.0),
    ];
    (l, r)
}

#[test]
fn watt_six_bar_angles_are_those_of_its_two_loops() {
    let (l, r) = watt();
    // Two four-bar loops: ground–crank–coupler–rocker and ground–rocker–coupler 2–rocker 2.
    assert_eq!(loops(&l), vec![vec![0, 1, 2, 3], vec![0, 3, 4, 5]]);
    let watched = transmission_joints(&l, &loops(&l));
    let triples: Vec<(usize, (usize, usize), bool)> = watched
        .iter()
        .map(|t| (t.node, t.through, t.on_input))
        .collect();
    assert_eq!(
        triples,
        vec![
            (1, (0, 2), true),  // A: the crank's joint
            (2, (1, 3), false), // B: coupler through A, ternary rocker through O4 (loop 1)
            (4, (3, 5), false), // C: ternary rocker through O4 (loop 2), coupler 2 through D
            (5, (4, 6), false), // D: coupler 2 through C (not the point Q), rocker 2 through O6
        ]
    );
    let rep = simulate(
        &l,
        &r,
        &[Target::angle(50f64.to_radians())],
        &SimOptions {
            trace: (0..8).collect(),
            ..SimOptions::default()
        },
    )
    .unwrap();
    assert!(rep.defect_free(), "{:?}", rep.defects);
    let mut smallest = f64::INFINITY;
    for s in &rep.samples {
        let p = &s.nodes;
        for (k, t) in watched.iter().enumerate() {
            let mu = law_of_cosines(p[t.node], p[t.through.0], p[t.through.1]);
            assert!((s.transmission[k].abs() - mu).abs() < 1e-9);
            if !t.on_input {
                smallest = smallest.min(mu.min(PI - mu));
            }
        }
    }
    assert!((rep.min_transmission.unwrap().1 - smallest).abs() < 1e-12);
    // At the reference, by hand: at B the angle A–B–O4 of the triangle with sides
    // |AB|, |BO4|, |AO4|.
    let at_b = law_of_cosines(r[2], r[1], r[3]);
    assert!((rep.samples[0].transmission[1].abs() - at_b).abs() < 1e-12);
}

#[test]
fn the_admissible_interval_keeps_the_reference_side() {
    let d = 15f64.to_radians();
    assert_eq!(outside_interval(1.0, 1.0, d), 0.0);
    assert!((outside_interval(0.1, 1.0, d) - (d - 0.1)).abs() < 1e-15);
    assert!((outside_interval(PI - 0.1, 1.0, d) - (d - 0.1)).abs() < 1e-12);
    // The other side: outside by more than δ.
    assert!((outside_interval(-0.2, 1.0, d) - (d + 0.2)).abs() < 1e-15);
    assert_eq!(outside_interval(-1.0, -1.0, d), 0.0);
    assert_eq!(fold(-2.5), PI - 2.5);
}

#[test]
fn sweep_agrees_with_simulate_and_stops_at_the_first_defect() {
    // A Grashof crank-rocker: defect-free over a full turn; q_T of the coarse sweep is at
    // most the fine one's (fewer samples of the same motion) and close to it.
    let (l, r) = four_bar(1.0, 3.5, 3.0, 4.0);
    let t = [Target::angle(2.0 * PI)];
    let fine = simulate(&l, &r, &t, &SimOptions::default()).unwrap();
    let coarse = sweep(&l, &r, &t, &SweepOptions::default()).unwrap();
    assert!(coarse.defect_free() && fine.defect_free());
    assert_eq!(coarse.progress, 1.0);
    let delta = 60f64.to_radians(); // above the smallest angle (54.3°): q_T > 0
    let (qf, qc) = (
        fine.transmission_outside(delta),
        coarse.transmission_outside(delta),
    );
    assert!(qf > 0.0 && qc <= qf + 1e-12 && qf - qc < 0.01, "{qf} {qc}");
    let (_, worst, _) = coarse.smallest().unwrap();
    assert!((worst - fine.min_transmission.unwrap().1).abs() < 0.01);

    // A triple rocker driven past its dead point: the sweep stops there.
    let (a, b, cc, d): (f64, f64, f64, f64) = (2.0, 3.0, 2.5, 4.0);
    let hi = ((a * a + d * d - (b + cc) * (b + cc)) / (2.0 * a * d)).acos();
    let (l, r) = four_bar(a, b, cc, d);
    let t = [Target::angle(hi + 0.2)];
    let fine = simulate(&l, &r, &t, &SimOptions::default()).unwrap();
    let coarse = sweep(&l, &r, &t, &SweepOptions::default()).unwrap();
    assert!(!fine.defect_free());
    match coarse.defect {
        Some(Defect::DeadPoint { at_input, .. } | Defect::Stalled { at_input }) => {
            assert!((at_input - hi).abs() < 1e-3)
        }
        other => panic!("{other:?}"),
    }
    assert!(coarse.progress > 0.0 && coarse.progress < 1.0);
    assert!((coarse.progress - hi / (hi + 0.2)).abs() < 1e-3);
    // An order defect: nothing is swept.
    let t = [Target::angle(0.4), Target::angle(0.2)];
    let coarse = sweep(&l, &r, &t, &SweepOptions::default()).unwrap();
    assert_eq!(coarse.defect, Some(Defect::Order { between: (1, 2) }));
    assert_eq!(coarse.progress, 0.0);
}
