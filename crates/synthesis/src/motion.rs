//! Motion analysis of sized mechanisms (issue "continuous motion"): the input is driven
//! from position 0 through every precision position in order with the position solver of
//! `linksyn_kinematics::position`, which reports branch, order and dead-point defects and
//! the transmission angles along the way; here the mechanism is built from a sized
//! solution and the findings are turned into `results.json` fields.
//!
//! The input angles: the sizing knows the input joint's rotation at each position only
//! modulo a turn. The motion analysis first tries the interpretation in which the input
//! keeps turning in the direction of its first (smallest) step, reaching each next
//! position by turning on (so a crank may pass a full turn: +270° and −90° differ); when
//! that motion is not defect-free it also tries the smallest turn between consecutive
//! positions, and keeps the report with fewer defects (the first on a tie). The chosen
//! angles, unwrapped along the motion, are the `input.angles_deg` of the file.
//!
//! Several inputs: the further input joints (a 2- or 3-DOF problem's) are driven jointly
//! with the first: between consecutive precision positions every input turns linearly
//! from its angle at the one to its angle at the next, all in step (each further input a
//! `CoupledInput` of the position solver on a schedule of the first input's angle, which
//! remains the motion's parameter). Each further input's angles are unwrapped the way the
//! first's are (turning on in the direction of its own first step, or the smallest turns),
//! in the same interpretation. The order defect concerns the first input; a further input
//! may reverse (it is a motor of its own). The chosen angles are the file's
//! `further_inputs`.
//!
//! A linear actuator (the linkage's input a slider, `Linkage::input_slider`): the input
//! values are strokes, the pin's travel along the guide in length units, known exactly at
//! each position (no turn to unwrap), so there is one interpretation, the strokes from
//! position 0. The sample step is then a length, [`stroke_step`]. The actuator body does not
//! turn: the trajectories' `input_deg` are zero and the strokes are `input_strokes`.

use std::borrow::Cow;

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{
    BranchReason, Defect as KinematicDefect, InputJoint, Linkage, MotionReport, SimOptions, Target,
    TransmissionJoint, loops, outside_interval, simulate, transmission_joints,
};

use crate::problem::{FloatDisc, outer_distance};
use crate::results::{Defect, InputAt, Trajectories};
use crate::sizing::fitness::float_excess;

/// What the motion analysis found for one solution.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionFindings {
    /// Input angles at the precision positions, radians from position 0, unwrapped along
    /// the motion; for a stroke input ([`MotionFindings::input_is_stroke`]) the strokes
    /// from position 0, length units.
    pub input_angles: Vec<f64>,
    /// The input is a slider's stroke (a linear actuator), not a joint's angle.
    pub input_is_stroke: bool,
    /// The same for each further input (several inputs; empty for one).
    pub coupled_angles: Vec<Vec<f64>>,
    /// Defects (empty when none).
    pub defects: Vec<Defect>,
    /// The smallest transmission angle along the motion, degrees: over the watched angles
    /// not on the input link ([`watched_of`]) and every sample, the folded angle
    /// min(|ψ|, 180° − |ψ|). `None` when no angle is watched.
    pub min_transmission_deg: Option<f64>,
    /// Where the smallest transmission angle occurs: the input angle (degrees from
    /// position 0; for a stroke input the stroke, length units) and the joint's node name
    /// index.
    pub min_transmission_at: Option<(f64, usize)>,
    /// q_T along the motion (radians): per counted watched angle, the largest distance
    /// outside its admissible interval over the samples and the precision positions,
    /// summed (see `sizing::fitness`).
    pub transmission_outside: f64,
    /// Largest outer distance of a joint to the allowed space over every sample.
    pub space_violation_continuous: f64,
    /// Sampled motion of every node.
    pub trajectories: Trajectories,
}

/// Degrees between samples of the motion.
pub const SAMPLE_STEP_DEG: f64 = 2.0;

/// Degrees between the samples of the confirmation of a defect-free motion. At the sample
/// step, a motion that passes within about 1e-7 of a dead point can step across the fold
/// onto the other assembly branch and still reach every position (flap-tab alternative 12
/// did, at seed 1); a motion reported defect-free is therefore driven again at this finer
/// step, and its defects, if any, are the ones reported. Only the findings of the written
/// solutions and the search's finalists pay for it.
pub const CONFIRM_STEP_DEG: f64 = 0.5;

/// The largest stroke between samples of a linear actuator's motion, for a sample step of
/// `step_deg` at a crank: the smaller of
/// * the distance a crank as long as the mechanism (the largest distance between two of its
///   nodes at position 0) travels when it turns `step_deg`, so a stroke input is sampled
///   about as finely as a crank of the same mechanism would be, and
/// * the stroke over which the bodies turn `step_deg` on average: the strokes' range over
///   the precision positions times `step_deg` over the largest turn of a body between them.
///   A short actuator stroke that swings a flap far (a short lever) is sampled so that no
///   body turns much more than a crank's step between samples.
///
/// `positions[node][j]` are the nodes at the precision positions, `strokes[j]` the input's.
pub fn stroke_step(
    linkage: &Linkage,
    positions: &[Vec<Complex>],
    strokes: &[f64],
    step_deg: f64,
) -> f64 {
    let step = step_deg.to_radians();
    let reference: Vec<Complex> = positions.iter().map(|p| p[0]).collect();
    let span = reference
        .iter()
        .flat_map(|a| reference.iter().map(move |b| (a - b).norm()))
        .fold(0.0, f64::max);
    let travel = strokes
        .iter()
        .fold(f64::NEG_INFINITY, |m: f64, &s| m.max(s))
        - strokes.iter().fold(f64::INFINITY, |m: f64, &s| m.min(s));
    let turn = linkage
        .bodies
        .iter()
        .filter_map(|b| body_turns(&b.nodes, positions))
        .fold(0.0, f64::max);
    if travel.is_finite() && travel > 0.0 && turn > 0.0 {
        (step * span).min(step * travel / turn)
    } else {
        step * span
    }
}

/// The range of a body's rotation over the precision positions (radians, each position's
/// from position 0 in (−π, π]), from two of its nodes apart at position 0; `None` when it
/// has no such pair.
fn body_turns(nodes: &[usize], positions: &[Vec<Complex>]) -> Option<f64> {
    let &n0 = nodes.first()?;
    let &n1 = nodes
        .iter()
        .find(|&&n| (positions[n][0] - positions[n0][0]).norm() > 0.0)?;
    let base = positions[n1][0] - positions[n0][0];
    let turns: Vec<f64> = (0..positions[n0].len())
        .map(|j| ((positions[n1][j] - positions[n0][j]) / base).arg())
        .collect();
    let hi = turns.iter().fold(f64::NEG_INFINITY, |m: f64, &t| m.max(t));
    let lo = turns.iter().fold(f64::INFINITY, |m: f64, &t| m.min(t));
    Some(hi - lo)
}

/// The input's values at every position, from the nodes' `positions[node][j]` and the
/// bodies' `rotations[body][j]`: the input joint's rotation ([`joint_rotation`]), or for a
/// linear actuator (the input a slider on the ground, `Linkage::input_slider`) its strokes,
/// the node's travel from position 0 along the guide's direction at the reference (the
/// position solver's stroke).
pub(crate) fn input_values(
    linkage: &Linkage,
    positions: &[Vec<Complex>],
    rotations: &[Vec<f64>],
) -> Vec<f64> {
    match linkage.input_slider() {
        // Along the guide in its frame: a pivoted cylinder's barrel turns.
        Some(s) => {
            let u = s.direction / s.direction.norm();
            let at = crate::alternative::linkage::guide_travel(linkage, s, positions, rotations);
            at.iter().map(|p| ((p - at[0]) * u.conj()).re).collect()
        }
        None => joint_rotation(linkage.input, rotations),
    }
}

/// The input values at the precision positions from position 0 for a stroke input: the
/// strokes themselves (both interpretations are the same).
fn from_position_0(strokes: &[f64]) -> [Vec<f64>; 2] {
    let s0 = strokes.first().copied().unwrap_or(0.0);
    let rel: Vec<f64> = strokes.iter().map(|s| s - s0).collect();
    [rel.clone(), rel]
}

/// The linkage with each further input's schedule: at the first input's angle
/// `primary[j]` the `k`-th further input is at `coupled[k][j]`, linear in between.
/// `None` when the first input does not turn strictly one way (the schedule would not be
/// a function of its angle).
pub(crate) fn scheduled<'a>(
    linkage: &'a Linkage,
    primary: &[f64],
    coupled: &[Vec<f64>],
) -> Option<Cow<'a, Linkage>> {
    if linkage.coupled.is_empty() {
        return Some(Cow::Borrowed(linkage));
    }
    let mut out = linkage.clone();
    let up = primary.windows(2).all(|w| w[1] > w[0]);
    let down = primary.windows(2).all(|w| w[1] < w[0]);
    if !(up || down) || coupled.len() != out.coupled.len() {
        return None;
    }
    for (c, angles) in out.coupled.iter_mut().zip(coupled) {
        c.schedule = primary
            .iter()
            .copied()
            .zip(angles.iter().copied())
            .collect();
    }
    Some(Cow::Owned(out))
}

/// The relative rotation of joint `j` (second body against the first) at every position,
/// from the bodies' rotations `rotations[body][position]`.
pub(crate) fn joint_rotation(joint: InputJoint, rotations: &[Vec<f64>]) -> Vec<f64> {
    rotations[joint.body_b]
        .iter()
        .zip(&rotations[joint.body_a])
        .map(|(b, a)| b - a)
        .collect()
}

/// Both unwrappings: turning on in the first step's direction, and smallest turns.
fn unwrappings(rel: &[f64]) -> [Vec<f64>; 2] {
    let tau = std::f64::consts::TAU;
    let wrap = linksyn_kinematics::wrap;
    let first = rel.get(1).map_or(1.0, |r| wrap(r - rel[0]).signum());
    let direction = if first == 0.0 { 1.0 } else { first };
    let mut monotone = vec![0.0];
    let mut smallest = vec![0.0];
    for j in 1..rel.len() {
        let step = wrap(rel[j] - rel[j - 1]);
        smallest.push(smallest[j - 1] + step);
        let turn = (step * direction).rem_euclid(tau) * direction;
        monotone.push(monotone[j - 1] + turn);
    }
    [monotone, smallest]
}

/// The contract's defect for one of the position solver's; `stroke`: the input is a
/// linear actuator's stroke, so the solver's input values are lengths, not radians.
fn describe(d: &KinematicDefect, stroke: bool) -> Defect {
    let at = |v: f64| {
        if stroke {
            InputAt::Stroke(v)
        } else {
            InputAt::Angle(v)
        }
    };
    match *d {
        KinematicDefect::Branch { between, reason } => match reason {
            BranchReason::DeadPoint { at_input } => {
                Defect::branch_dead_point(between.0, between.1, at(at_input))
            }
            BranchReason::ModeChange { error } => {
                Defect::branch_mode_change(between.0, between.1, error)
            }
            // Only the coarse sweep of the search reports this (simulate drives instead).
            BranchReason::Fold => Defect::branch_mode_change(between.0, between.1, 0.0),
        },
        KinematicDefect::DeadPoint { at_input, .. } => Defect::dead_point(at(at_input)),
        KinematicDefect::Order { between } => Defect::Order {
            from: between.0,
            to: between.1,
        },
        KinematicDefect::NotAssembled { position, error } => Defect::not_assembled(position, error),
        KinematicDefect::Stalled { at_input } => Defect::stalled(at(at_input)),
    }
}

/// The transmission angles a mechanism's motion watches: those of
/// `linksyn_kinematics::position::transmission` over the minimum cycle basis of its links.
pub fn watched_of(linkage: &Linkage) -> Vec<TransmissionJoint> {
    transmission_joints(linkage, &loops(linkage))
}

/// The input angles turning on in the direction of the first step (the first of
/// [`unwrappings`]).
pub(crate) fn turning_on(rel: &[f64]) -> Vec<f64> {
    let [monotone, _] = unwrappings(rel);
    monotone
}

/// The smallest folded angle of the counted watched angles over the samples, degrees,
/// with where it occurs (input angle in degrees, or the stroke when `stroke`, joint node).
fn min_transmission(
    report: &MotionReport,
    watched: &[TransmissionJoint],
    stroke: bool,
) -> Option<(f64, f64, usize)> {
    watched
        .iter()
        .filter(|t| !t.on_input)
        .flat_map(|t| {
            report
                .samples
                .iter()
                .map(move |s| (t.folded_angle(&s.nodes), s.input, t.node))
        })
        .filter(|x| x.0.is_finite())
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(m, at, node)| {
            let at = if stroke { at } else { at.to_degrees() };
            (m.to_degrees(), at, node)
        })
}

/// q_T along the motion: per counted watched angle, the largest distance outside its
/// admissible interval over the samples and the precision positions `positions[node][j]`.
fn transmission_outside(
    report: &MotionReport,
    watched: &[TransmissionJoint],
    positions: &[Vec<Complex>],
    delta: f64,
) -> f64 {
    watched
        .iter()
        .filter(|t| !t.on_input)
        .map(|t| {
            let at = |j: usize| -> Vec<Complex> { positions.iter().map(|p| p[j]).collect() };
            let sign = t.signed_angle(&at(0));
            let along = report
                .samples
                .iter()
                .map(|s| outside_interval(t.signed_angle(&s.nodes), sign, delta));
            let at_positions = (0..positions.first().map_or(0, Vec::len))
                .map(|j| outside_interval(t.signed_angle(&at(j)), sign, delta));
            along.chain(at_positions).fold(0.0, f64::max)
        })
        .fold(0.0, |q, x| q + x)
}

/// A mechanism ready for the motion analysis, independent of where it comes from (the
/// pipeline, or a solution read back from `results.json`).
#[derive(Clone, Debug)]
pub struct MotionInput {
    /// Bodies, ground, input joint.
    pub linkage: Linkage,
    /// `positions[node][j]` at every precision position.
    pub positions: Vec<Vec<Complex>>,
    /// Input rotation (second body relative to the first) at each position, any turn; for
    /// a linear actuator (the linkage's input a slider) the stroke at each position, from
    /// any origin along the guide's direction, length units.
    pub input_rotation: Vec<f64>,
    /// The same for each further input of the linkage (`linkage.coupled`, in its order).
    pub coupled_rotation: Vec<Vec<f64>>,
    /// Transmission angles watched ([`watched_of`]).
    pub watched: Vec<TransmissionJoint>,
    /// δ of q_T, radians.
    pub delta: f64,
    /// Joint nodes (for the continuous space violation).
    pub joints: Vec<usize>,
    /// The allowed space, if any.
    pub polygon: Option<Vec<[f64; 2]>>,
    /// The floating joints' nodes and discs (their share of the space violation).
    pub floats: Vec<(usize, FloatDisc)>,
}

/// Drives a mechanism from position 0 through its precision positions in order.
pub fn analyse_input(input: &MotionInput) -> Option<MotionFindings> {
    let nodes = input.positions.len();
    let n = input.positions.first()?.len();
    let reference: Vec<Complex> = input.positions.iter().map(|p| p[0]).collect();
    let stroke = input.linkage.input_slider().is_some();
    let step = |deg: f64| {
        if stroke {
            stroke_step(&input.linkage, &input.positions, &input.input_rotation, deg)
        } else {
            deg.to_radians()
        }
    };
    let options = SimOptions {
        step: step(SAMPLE_STEP_DEG),
        trace: (0..nodes).collect(),
        // Nothing downstream reads a sample's conditioning (stops are classified by their own).
        sample_conditioning: false,
        ..SimOptions::default()
    };
    // An interpretation of the input angles: the first input's, and each further one's.
    type Angles = (Vec<f64>, Vec<Vec<f64>>);
    let run_at = |(angles, coupled): &Angles, options: &SimOptions| -> Option<MotionReport> {
        let targets: Vec<Target> = (1..n)
            .map(|j| Target {
                input: angles[j],
                expected: (0..nodes).map(|k| (k, input.positions[k][j])).collect(),
            })
            .collect();
        let linkage = scheduled(&input.linkage, angles, coupled)?;
        simulate(&linkage, &reference, &targets, options).ok()
    };
    let run = |angles: &Angles| run_at(angles, &options);
    let [monotone, smallest] = if stroke {
        from_position_0(&input.input_rotation)
    } else {
        unwrappings(&input.input_rotation)
    };
    let further: Vec<[Vec<f64>; 2]> = input
        .coupled_rotation
        .iter()
        .map(|r| unwrappings(r))
        .collect();
    let interpretation = |i: usize, first: Vec<f64>| -> Angles {
        (first, further.iter().map(|u| u[i].clone()).collect())
    };
    let monotone = interpretation(0, monotone);
    let smallest = interpretation(1, smallest);
    let mut best = (monotone.clone(), run(&monotone)?);
    if !best.1.defect_free()
        && smallest != monotone
        && let Some(r) = run(&smallest)
        && r.defects.len() < best.1.defects.len()
    {
        best = (smallest, r);
    }
    let ((angles, coupled_angles), mut report) = best;
    if report.defect_free() {
        let finer = SimOptions {
            step: step(CONFIRM_STEP_DEG),
            trace: Vec::new(),
            sample_conditioning: false,
            ..SimOptions::default()
        };
        if let Some(confirmation) = run_at(&(angles.clone(), coupled_angles.clone()), &finer) {
            report.defects = confirmation.defects;
        }
    }
    let driven = scheduled(&input.linkage, &angles, &coupled_angles)?;
    let space = input.polygon.as_ref().map_or(0.0, |poly| {
        report
            .samples
            .iter()
            .flat_map(|s| input.joints.iter().map(move |&k| s.nodes[k]))
            .map(|c| outer_distance(poly, [c.re, c.im]))
            .fold(0.0, f64::max)
    });
    let space = space.max(float_excess(&input.floats, |k| {
        report.samples.iter().map(move |s| s.nodes[k])
    }));
    let trajectories = Trajectories {
        input_deg: report
            .samples
            .iter()
            .map(|s| if stroke { 0.0 } else { s.input.to_degrees() })
            .collect(),
        input_strokes: if stroke {
            report.samples.iter().map(|s| s.input).collect()
        } else {
            Vec::new()
        },
        further_inputs_deg: driven
            .coupled
            .iter()
            .map(|c| {
                report
                    .samples
                    .iter()
                    .map(|s| c.angle_at(s.input).to_degrees())
                    .collect()
            })
            .collect(),
        positions: (0..nodes)
            .map(|k| {
                report
                    .samples
                    .iter()
                    .map(|s| [s.nodes[k].re, s.nodes[k].im])
                    .collect()
            })
            .collect(),
    };
    let worst = min_transmission(&report, &input.watched, stroke);
    let transmission = transmission_outside(&report, &input.watched, &input.positions, input.delta);
    Some(MotionFindings {
        input_angles: angles,
        input_is_stroke: stroke,
        coupled_angles,
        defects: report.defects.iter().map(|d| describe(d, stroke)).collect(),
        min_transmission_deg: worst.map(|w| w.0),
        min_transmission_at: worst.map(|w| (w.1, w.2)),
        transmission_outside: transmission,
        space_violation_continuous: space,
        trajectories,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unwrapping_keeps_turning_or_takes_the_smallest_step() {
        let d = |x: f64| x.to_radians();
        let [mono, small] = unwrappings(&[0.0, d(40.0), d(-60.0)]);
        assert!((mono[2] - d(300.0)).abs() < 1e-12, "turning on: 0, 40, 300");
        assert!(
            (small[2] - d(-60.0)).abs() < 1e-12,
            "smallest steps: 0, 40, -60"
        );
        let [mono, _] = unwrappings(&[0.0, d(-30.0), d(-80.0)]);
        assert!((mono[2] - d(-80.0)).abs() < 1e-12);
    }
}
