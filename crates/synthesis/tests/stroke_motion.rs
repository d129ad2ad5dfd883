//! Issue 16, the linear actuator's motion stage: `motion::analyse_input` drives a mechanism
//! whose input is a slider by its stroke. An offset slider-crank driven at its block (the
//! block the actuator body on a ground guide) is checked against its closed form: the input
//! values are the strokes (not unwrapped, not converted to degrees), every sample lies on the
//! crank's circle and the coupler's length with the block's pin on the guide, the samples'
//! strokes are the pin's travel, the actuator's rotation is zero; a stroke the mechanism
//! cannot reach is reported as a defect at its stroke, not passed over.

use linksyn_kinematics::position::{BodyDef, InputJoint, Linkage, SliderJoint};
use linksyn_kinematics::{Complex, cis};
use linksyn_synthesis::chain_solver::SizedMechanism;
use linksyn_synthesis::motion::{
    MotionInput, SAMPLE_STEP_DEG, analyse_input, stroke_step, watched_of,
};
use linksyn_synthesis::results::Defect;
use linksyn_synthesis::sizing::motion_search::MotionCheck;

const R: f64 = 1.0;
const L: f64 = 3.2;
const E: f64 = 0.4;

/// The offset slider-crank at crank angle `deg` (closed form, the block on the right):
/// O2, A, B (the coupler's pin on the block, also the slider's node S), P.
fn pose(deg: f64) -> [Complex; 4] {
    let a = cis(deg.to_radians()) * R;
    let b = Complex::new(a.re + (L * L - (E - a.im).powi(2)).sqrt(), E);
    let p = a + Complex::new(0.4, 0.7) * (b - a);
    [Complex::new(0.0, 0.0), a, b, p]
}

/// Nodes O2 = 0, A = 1, B = 2 (coupler–block pin), S = 3 (the actuator's node, at B),
/// P = 4; bodies ground [O2], crank [O2, A], coupler [A, B, P], block [B, S]; the input is
/// the block's stroke along the ground guide y = E.
fn actuated(crank_deg: &[f64]) -> MotionInput {
    let linkage = Linkage {
        bodies: vec![
            BodyDef::new(&[0]),
            BodyDef::new(&[0, 1]),
            BodyDef::new(&[1, 2, 4]),
            BodyDef::new(&[2, 3]),
        ],
        nodes: 5,
        ground: 0,
        input: InputJoint {
            node: 3,
            body_a: 0,
            body_b: 3,
        },
        coupled: Vec::new(),
        sliders: vec![SliderJoint {
            node: 3,
            block: 3,
            guide: 0,
            direction: Complex::new(1.0, 0.0),
        }],
    };
    let poses: Vec<[Complex; 4]> = crank_deg.iter().map(|&d| pose(d)).collect();
    let positions = [0, 1, 2, 2, 3]
        .iter()
        .map(|&k| poses.iter().map(|p| p[k]).collect())
        .collect();
    // Strokes from an arbitrary origin along the guide: the motion takes them from position 0.
    let strokes = poses.iter().map(|p| p[2].re + 7.0).collect();
    MotionInput {
        watched: watched_of(&linkage),
        linkage,
        positions,
        input_rotation: strokes,
        coupled_rotation: Vec::new(),
        delta: 15f64.to_radians(),
        joints: vec![0, 1, 2, 3],
        polygon: None,
        floats: Vec::new(),
    }
}

#[test]
fn a_slider_crank_driven_by_its_stroke_follows_its_closed_form() {
    let crank = [20.0, 55.0, 90.0];
    let input = actuated(&crank);
    let f = analyse_input(&input).expect("analysed");
    assert!(f.defects.is_empty(), "{:?}", f.defects);
    assert!(f.input_is_stroke);
    let b0 = pose(crank[0])[2].re;
    for (j, &d) in crank.iter().enumerate() {
        assert!((f.input_angles[j] - (pose(d)[2].re - b0)).abs() < 1e-12);
    }
    let t = &f.trajectories;
    assert!(t.input_deg.iter().all(|&d| d == 0.0));
    assert_eq!(t.input_strokes.len(), t.positions[0].len());
    // Driven from B far left (90°) to right is a stroke of about 0.9: at the sample step a
    // length, the motion has many samples, and the precision positions are samples.
    let step = stroke_step(
        &input.linkage,
        &input.positions,
        &input.input_rotation,
        SAMPLE_STEP_DEG,
    );
    let travel = f.input_angles.iter().fold(0.0f64, |m, s| m.max(s.abs()));
    assert!(t.input_strokes.len() as f64 >= travel / step);
    for (j, &s) in f.input_angles.iter().enumerate() {
        assert!(
            t.input_strokes.iter().any(|&x| (x - s).abs() < 1e-12),
            "position {j}"
        );
    }
    let at = |k: usize, s: usize| Complex::new(t.positions[k][s][0], t.positions[k][s][1]);
    for s in 0..t.input_strokes.len() {
        let (o, a, b, sl, p) = (at(0, s), at(1, s), at(2, s), at(3, s), at(4, s));
        assert!(o.norm() < 1e-9);
        assert!(((a - o).norm() - R).abs() < 1e-9, "sample {s}");
        assert!(((b - a).norm() - L).abs() < 1e-9, "sample {s}");
        assert!(
            (b.im - E).abs() < 1e-9 && (sl - b).norm() < 1e-9,
            "sample {s}"
        );
        assert!((b.re - b0 - t.input_strokes[s]).abs() < 1e-9, "sample {s}");
        // P rigid with the coupler: its place in the coupler's frame is the reference one.
        let frame = (p - a) / (b - a);
        assert!((frame - Complex::new(0.4, 0.7)).norm() < 1e-9, "sample {s}");
    }
    // The smallest angle is reported at a stroke within the travel, not at an angle.
    let (at_stroke, _) = f.min_transmission_at.expect("watched");
    let (lo, hi) = t
        .input_strokes
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    assert!((lo..=hi).contains(&at_stroke));
}

/// A precision position past the block's reach (the crank and coupler in line at
/// x = sqrt((R + L)² − E²)) cannot be reached by driving the stroke: a defect.
/// The stroke step is the smaller of a crank's step as long as the mechanism and the stroke
/// over which the bodies turn a crank's step on average: with a short stroke that swings the
/// crank through 70°, the second, and then the crank turns at most a few sample steps
/// between any two samples of the motion.
#[test]
fn a_short_stroke_that_swings_a_link_far_is_sampled_by_the_link_s_turn() {
    let crank = [20.0, 55.0, 90.0];
    let input = actuated(&crank);
    let step = SAMPLE_STEP_DEG.to_radians();
    // Independently: the crank turns 70° (the coupler less), the block travels B's range.
    let b: Vec<f64> = crank.iter().map(|&d| pose(d)[2].re).collect();
    let travel = b.iter().fold(f64::NEG_INFINITY, |m: f64, &x| m.max(x))
        - b.iter().fold(f64::INFINITY, |m: f64, &x| m.min(x));
    let reference: Vec<Complex> = input.positions.iter().map(|p| p[0]).collect();
    let span = reference
        .iter()
        .flat_map(|a| reference.iter().map(move |c| (a - c).norm()))
        .fold(0.0, f64::max);
    let by_turn = step * travel / 70f64.to_radians();
    assert!(by_turn < step * span, "the case is the short stroke's");
    let got = stroke_step(
        &input.linkage,
        &input.positions,
        &input.input_rotation,
        SAMPLE_STEP_DEG,
    );
    assert!(
        (got - by_turn).abs() < 1e-12 * by_turn,
        "{got} vs {by_turn}"
    );
    let f = analyse_input(&input).expect("analysed");
    let t = &f.trajectories;
    let crank_at = |s: usize| Complex::new(t.positions[1][s][0], t.positions[1][s][1]).arg();
    let widest = (1..t.input_strokes.len())
        .map(|s| (crank_at(s) - crank_at(s - 1)).abs().to_degrees())
        .fold(0.0, f64::max);
    // The crank's rate per stroke varies along the motion (slowest near 90°): within 2.5
    // sample steps. (By the mechanism's span alone the step would be `step · span`, seven
    // samples or so for the 70°, 10° apart on average.)
    assert!(
        widest <= 2.5 * SAMPLE_STEP_DEG,
        "the crank turns {widest}° between samples"
    );
}

#[test]
fn a_stroke_beyond_the_reach_is_a_defect() {
    let mut input = actuated(&[20.0, 55.0, 90.0]);
    let reach = ((R + L).powi(2) - E * E).sqrt();
    input.input_rotation[1] = reach + 0.05 + 7.0;
    input.input_rotation[2] = reach + 0.1 + 7.0;
    let f = analyse_input(&input).expect("analysed");
    assert!(!f.defects.is_empty());
    // The dead point is reported at its stroke from position 0 (the pin's travel to the
    // reach), a length, never as an angle.
    let dead = reach - pose(20.0)[2].re;
    for d in &f.defects {
        match *d {
            Defect::DeadPoint {
                at_input_deg,
                at_input_stroke,
            }
            | Defect::BranchDeadPoint {
                at_input_deg,
                at_input_stroke,
                ..
            } => {
                assert_eq!(at_input_deg, 0.0, "{d}");
                let s = at_input_stroke.expect("a stroke");
                // Kept to the four significant digits the sentence prints.
                assert!((s - dead).abs() < 1e-3 * dead, "{d}: {dead}");
                assert!(d.to_string().contains("at stroke"), "{d}");
            }
            _ => {}
        }
    }
    assert!(
        f.defects
            .iter()
            .any(|d| matches!(d, Defect::DeadPoint { .. } | Defect::BranchDeadPoint { .. }))
    );
    // No sample is past the reach: the motion stops rather than passing through.
    for b in &f.trajectories.positions[2] {
        assert!(b[0] <= reach + 1e-9, "{b:?}");
    }
}

/// The sized mechanism of `input` for the search's sweep: its nodes' positions and its
/// bodies' rotations (ground, crank, coupler, block).
fn sized(input: &MotionInput, crank_deg: &[f64]) -> SizedMechanism {
    let turn = |k0: usize, k1: usize| -> Vec<f64> {
        let d = |j: usize| input.positions[k1][j] - input.positions[k0][j];
        (0..crank_deg.len()).map(|j| (d(j) / d(0)).arg()).collect()
    };
    SizedMechanism {
        positions: input.positions.clone(),
        rotations: vec![
            vec![0.0; crank_deg.len()],
            turn(0, 1),
            turn(1, 2),
            vec![0.0; crank_deg.len()],
        ],
    }
}

/// The search's sweep drives a linear actuator by its strokes too: the slider-crank through
/// its positions on one branch is defect-free; a last position on the other assembly branch
/// (the block left of the crank) is not reached by any stroke on this one.
#[test]
fn the_search_sweeps_a_linear_actuator_by_its_stroke() {
    let crank = [20.0, 55.0, 90.0];
    let input = actuated(&crank);
    let check = MotionCheck::new(input.linkage.clone(), input.delta);
    let verdict = check.check(&sized(&input, &crank));
    assert!(verdict.defect_free, "{verdict:?}");
    assert!((verdict.progress - 1.0).abs() < 1e-12);

    let mut other = input.clone();
    let a = pose(90.0)[1];
    let left = Complex::new(a.re - (L * L - (E - a.im).powi(2)).sqrt(), E);
    let p = a + Complex::new(0.4, 0.7) * (left - a);
    other.positions[2][2] = left;
    other.positions[3][2] = left;
    other.positions[4][2] = p;
    let verdict = check.check(&sized(&other, &crank));
    assert!(!verdict.defect_free);
    assert!(verdict.progress < 1.0);
}
