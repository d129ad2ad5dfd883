//! The motion inside the search: every candidate the optimiser keeps is driven from its
//! first to its last precision position by the coarse sweep of
//! `linksyn_kinematics::position::sweep` (early exit at the first defect), and the search
//! treats defects as constraints.
//!
//! ## The value the optimiser minimises
//!
//! * a defect-free candidate: its fitness `F`, with q_T counted **along the motion** (the
//!   swept samples and the precision positions), not only at the positions;
//! * a candidate with a defect (branch, order, dead point; or one the position solver
//!   refuses): `D (2 − p) + min(F, λ_max)`, where `D = DEFECT_TIER · λ_max` and `p ∈ [0, 1]`
//!   the fraction of the input travel covered before the first defect. So a defective
//!   candidate is worse than every defect-free one whose fitness is below `D` (ten times
//!   the no-solution penalty of the paper: any fitness met in practice), and among
//!   defective ones, those that get further are better (a slope toward defect-free);
//! * no solution: `NO_SOLUTION_TIER · λ_max`, worse than any solution.
//!
//! The position terms are a lower bound of the value (q_T along the motion includes the
//! positions, the tiers exceed any fitness), so [`crate::optimize::Objective::evaluate_below`]
//! skips the sweep of a trial whose position fitness already loses to its target.
//!
//! Finalists are confirmed by the fine motion analysis ([`crate::motion`]); the fitness
//! reported is the one of that analysis.

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{
    Linkage, SweepOptions, Target, TransmissionJoint, loops, sweep, transmission_joints,
};

use super::fitness::outside_at_positions;
use crate::alternative::linkage::with_guides;
use crate::chain_solver::SizedMechanism;

/// A defective candidate costs at least this many λ_max (see the module documentation).
pub const DEFECT_TIER: f64 = 10.0;
/// A candidate without a solution costs this many λ_max.
pub const NO_SOLUTION_TIER: f64 = 40.0;

/// What the coarse sweep says of one candidate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionVerdict {
    /// No defect between the first and the last precision position.
    pub defect_free: bool,
    /// Fraction of the input travel covered before the first defect (1 when defect-free).
    pub progress: f64,
    /// q_T along the swept motion, the precision positions included (radians).
    pub transmission: f64,
}

/// The motion check of one alternative: its linkage and its watched transmission angles.
#[derive(Clone, Debug)]
pub struct MotionCheck {
    linkage: Linkage,
    watched: Vec<TransmissionJoint>,
    options: SweepOptions,
    delta: f64,
}

impl MotionCheck {
    /// The check of `linkage` with margin `delta` (radians) for q_T.
    pub fn new(linkage: Linkage, delta: f64) -> Self {
        let loops = loops(&linkage);
        let watched = transmission_joints(&linkage, &loops);
        MotionCheck {
            options: SweepOptions {
                loops: Some(loops),
                ..SweepOptions::default()
            },
            linkage,
            watched,
            delta,
        }
    }

    /// The watched transmission angles (those `on_input` are reported, not counted).
    pub fn watched(&self) -> &[TransmissionJoint] {
        &self.watched
    }

    /// The linkage.
    pub fn linkage(&self) -> &Linkage {
        &self.linkage
    }

    /// Sweeps the candidate from position 0 through its positions in order, the input
    /// turning on in the direction of its first step (the interpretation the motion
    /// analysis tries first).
    pub fn check(&self, m: &SizedMechanism) -> MotionVerdict {
        let positions = &m.positions;
        let n = positions.first().map_or(0, Vec::len);
        let at_positions: Vec<f64> = self
            .watched
            .iter()
            .map(|t| outside_at_positions(t, m, self.delta))
            .collect();
        let refused = MotionVerdict {
            defect_free: false,
            progress: 0.0,
            transmission: self
                .watched
                .iter()
                .zip(&at_positions)
                .filter(|(t, _)| !t.on_input)
                .fold(0.0, |q, (_, &p)| q + p),
        };
        let rotation = |joint| crate::motion::joint_rotation(joint, &m.rotations);
        // A slider's guide lies along its node's positions, per mechanism.
        let guided = if self.linkage.sliders.is_empty() {
            std::borrow::Cow::Borrowed(&self.linkage)
        } else {
            std::borrow::Cow::Owned(with_guides(self.linkage.clone(), positions, &m.rotations))
        };
        let reference: Vec<Complex> = positions.iter().map(|p| p[0]).collect();
        // A linear actuator is swept by its strokes, at a length step (see `crate::motion`).
        let stroke = guided.input_slider().is_some();
        let (angles, options) = if stroke {
            let strokes = crate::motion::input_values(&guided, positions, &m.rotations);
            let step = self.options.step.to_degrees();
            let options = SweepOptions {
                step: crate::motion::stroke_step(&guided, positions, &strokes, step),
                ..self.options.clone()
            };
            (strokes, std::borrow::Cow::Owned(options))
        } else {
            let angles = crate::motion::turning_on(&rotation(self.linkage.input));
            (angles, std::borrow::Cow::Borrowed(&self.options))
        };
        let coupled: Vec<Vec<f64>> = self
            .linkage
            .coupled
            .iter()
            .map(|c| crate::motion::turning_on(&rotation(c.joint)))
            .collect();
        // Several inputs: each further one on its schedule (see `crate::motion`).
        let Some(linkage) = crate::motion::scheduled(&guided, &angles, &coupled) else {
            return refused;
        };
        let targets: Vec<Target> = (1..n)
            .map(|j| Target {
                input: angles[j],
                expected: (0..positions.len()).map(|k| (k, positions[k][j])).collect(),
            })
            .collect();
        let Ok(report) = sweep(&linkage, &reference, &targets, &options) else {
            return refused;
        };
        let transmission = report
            .transmission
            .iter()
            .zip(&at_positions)
            .filter(|(r, _)| !r.joint.on_input)
            .fold(0.0, |q, (r, &p)| q + r.outside(self.delta).max(p));
        MotionVerdict {
            defect_free: report.defect_free(),
            progress: report.progress,
            transmission,
        }
    }
}

/// The value the search minimises (see the module documentation): `fitness` is the
/// candidate's fitness with q_T along the motion.
pub fn search_value(lambda_max: f64, fitness: f64, verdict: &MotionVerdict) -> f64 {
    if verdict.defect_free {
        fitness
    } else {
        DEFECT_TIER * lambda_max * (2.0 - verdict.progress.clamp(0.0, 1.0))
            + fitness.min(lambda_max)
    }
}
