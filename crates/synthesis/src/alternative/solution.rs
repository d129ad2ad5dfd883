//! A sized mechanism of an alternative, and its entry in `results.json`.

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::guide_direction;

use crate::chain_solver::SizedMechanism;
use crate::motion::MotionFindings;
use crate::nodes::NodeKind;
use crate::problem::BodyRole;
use crate::results::{
    BodyOut, BodyTask, Defect, FloatOut, InputOut, JointKind, JointOut, NodeOut, Role, Solution,
    TransmissionAt, WatchedOut,
};
use crate::sizing::fitness::{Evaluation, block_length};
use linksyn_kinematics::position::InputJoint;

use super::Alternative;

/// One sized mechanism of an alternative.
#[derive(Clone, Debug)]
pub struct SizedSolution {
    /// Branch chosen in each SOC.
    pub branches: Vec<usize>,
    /// Design variable values (in the order of [`Alternative::variables`]).
    pub values: Vec<f64>,
    /// The mechanism.
    pub mechanism: SizedMechanism,
    /// Its fitness terms.
    pub evaluation: Evaluation,
    /// The motion analysis (`None` when the mechanism could not be analysed).
    pub motion: Option<MotionFindings>,
}

impl SizedSolution {
    /// Whether the motion analysis found no defect.
    pub fn defect_free(&self) -> bool {
        self.motion.as_ref().is_some_and(|m| m.defects.is_empty())
    }
}

impl Alternative<'_> {
    /// The role of a body in the contract's words.
    fn role(&self, id: u32) -> (Role, Option<String>) {
        match self.problem.body(id) {
            None => (Role::Synthesized, None),
            Some(b) => (
                match b.role {
                    BodyRole::Ground => Role::Ground,
                    // An output is guided in rotation about its pivot.
                    BodyRole::Guided(_) | BodyRole::Output(_) => Role::Guided,
                    BodyRole::Actuator { .. } => Role::Actuator,
                    BodyRole::Part => Role::Prescribed,
                },
                Some(b.name.clone()),
            ),
        }
    }

    /// The guide direction at position 0 of the slider at node `i`: along its node's travel
    /// in the guide's frame (`linkage::guide_travel`).
    fn guide_direction_of(&self, i: usize, m: &SizedMechanism) -> Option<Complex> {
        let travel = match &self.linkage {
            Some(l) => {
                let s = l.sliders.iter().find(|s| s.node == i)?;
                super::linkage::guide_travel(l, s, &m.positions, &m.rotations)
            }
            None => m.positions[i].clone(),
        };
        guide_direction(&travel)
    }

    /// A sized solution as the contract describes it, with its rank (1 for the best).
    pub fn to_solution(&self, s: &SizedSolution, rank: usize) -> Solution {
        let model = &self.model;
        let m = &s.mechanism;
        let bodies = model
            .bodies
            .iter()
            .map(|(id, nodes)| {
                let (role, name) = self.role(*id);
                BodyOut {
                    id: *id,
                    role,
                    task: self.problem.body(*id).and_then(|b| {
                        matches!(b.role, BodyRole::Output(_)).then_some(BodyTask::Function)
                    }),
                    name,
                    nodes: nodes.iter().map(|&i| model.nodes[i].name.clone()).collect(),
                }
            })
            .collect();
        let nodes = model
            .nodes
            .iter()
            .enumerate()
            .map(|(i, n)| NodeOut {
                name: n.name.clone(),
                positions: m.positions[i].iter().map(|c| [c.re, c.im]).collect(),
            })
            .collect();
        // The input joint lists its bodies in drive order: `input.angles_deg` is the rotation
        // of its second body relative to its first (the contract), which a reader recomputes
        // from these bodies. The node model keeps the smaller id first, which for a problem
        // whose input joint names its bodies the other way round would reverse the drive.
        // The same holds for every further input.
        let driven: Vec<(usize, u32, u32)> = super::linkage::input_node(self.problem, model)
            .into_iter()
            .chain(super::linkage::further_inputs(self.problem, model))
            .collect();
        let joints = model
            .nodes
            .iter()
            .enumerate()
            .filter_map(|(i, n)| match &n.kind {
                NodeKind::Joint { bodies, kind, .. } => {
                    let mut joint = JointOut::pin(
                        n.name.clone(),
                        JointKind::from(*kind),
                        match driven.iter().find(|d| d.0 == i) {
                            Some(&(_, from, to)) => [from, to],
                            None => *bodies,
                        },
                    );
                    if let Some([guide, block]) =
                        super::linkage::slider_roles(self.problem, &self.decomposition, i, n)
                    {
                        let u = self
                            .guide_direction_of(i, m)
                            .unwrap_or(Complex::new(1.0, 0.0));
                        let u = u / u.norm();
                        let u = match super::linkage::guide_reference(self.problem, n) {
                            Some(r) => super::linkage::oriented(u, r),
                            None => u,
                        };
                        (joint.guide, joint.block) = (Some(guide), Some(block));
                        joint.direction = Some([u.re, u.im]);
                        joint.block_length = Some(block_length(self.problem.l_min()));
                    }
                    joint.float = n.float.map(|d| FloatOut {
                        location: d.centre,
                        radius: d.radius,
                    });
                    Some(joint)
                }
                NodeKind::GuidedPoint { .. } => None,
            })
            .collect();
        let mut out = Solution {
            rank,
            fitness: s.evaluation.fitness,
            size: s.evaluation.size,
            violations: s.evaluation.violations,
            bodies,
            nodes,
            joints,
            input: self.input_out(s),
            further_inputs: self.further_inputs_out(s),
            branches: s.branches.clone(),
            variables: self
                .variables
                .iter()
                .map(|v| v.name.clone())
                .zip(s.values.iter().copied())
                .collect(),
            defects: Vec::new(),
            min_transmission_deg: None,
            min_transmission_at: None,
            transmission_joints: Vec::new(),
            space_violation_continuous: None,
            trajectories: None,
            function_errors: self.function_errors(m),
        };
        out.transmission_joints = self
            .watched
            .iter()
            .map(|t| t.oriented(&m.positions))
            .map(|t| WatchedOut {
                joint: out.nodes[t.node].name.clone(),
                through: [
                    out.nodes[t.through.0].name.clone(),
                    out.nodes[t.through.1].name.clone(),
                ],
                counted: !t.on_input,
                guide_normal: t.across.map(|g| [g.normal.re, g.normal.im]),
                guide_normals: match (t.across_other, t.normals()) {
                    (Some(_), [Some(a), Some(b)]) => {
                        Some([[a.normal.re, a.normal.im], [b.normal.re, b.normal.im]])
                    }
                    _ => None,
                },
            })
            .collect();
        apply_motion(&mut out, s.motion.clone());
        out
    }

    /// The input joint's angles: rotation of its second body relative to its first,
    /// degrees, from position 0, unwrapped position by position (the smallest turn between
    /// consecutive positions; the motion analysis refines this along the continuous
    /// motion).
    ///
    /// A linear actuator's are its strokes (its angles zero), from the mechanism itself, so
    /// that a solution whose motion is not analysed still states them.
    fn input_out(&self, s: &SizedSolution) -> InputOut {
        let Some(linkage) = self.linkage.as_ref() else {
            return InputOut {
                joint: String::new(),
                angles_deg: Vec::new(),
                strokes: Vec::new(),
            };
        };
        if linkage.input_slider().is_some() {
            let m = &s.mechanism;
            let oriented = super::linkage::with_guides(linkage.clone(), &m.positions, &m.rotations);
            let strokes = crate::motion::input_values(&oriented, &m.positions, &m.rotations);
            return InputOut {
                joint: self.model.nodes[linkage.input.node].name.clone(),
                angles_deg: vec![0.0; strokes.len()],
                strokes,
            };
        }
        self.joint_angles_out(linkage.input, s)
    }

    /// The further input joints' angles, as [`Self::input_out`]'s (empty with one input).
    fn further_inputs_out(&self, s: &SizedSolution) -> Vec<InputOut> {
        self.linkage.as_ref().map_or(Vec::new(), |l| {
            l.coupled
                .iter()
                .map(|c| self.joint_angles_out(c.joint, s))
                .collect()
        })
    }

    /// One driven joint's angles, position by position (see [`Self::input_out`]).
    fn joint_angles_out(&self, joint: InputJoint, s: &SizedSolution) -> InputOut {
        let rel = crate::motion::joint_rotation(joint, &s.mechanism.rotations);
        let mut angles = vec![0.0];
        for j in 1..rel.len() {
            let step = linksyn_kinematics::wrap(rel[j] - rel[j - 1]);
            angles.push(angles[j - 1] + step);
        }
        InputOut {
            joint: self.model.nodes[joint.node].name.clone(),
            angles_deg: angles.iter().map(|a| a.to_degrees()).collect(),
            strokes: Vec::new(),
        }
    }
}

/// Writes the motion analysis into a solution.
fn apply_motion(s: &mut Solution, findings: Option<MotionFindings>) {
    match findings {
        Some(f) => {
            if f.input_is_stroke {
                s.input.angles_deg = vec![0.0; f.input_angles.len()];
                s.input.strokes.clone_from(&f.input_angles);
            } else {
                s.input.angles_deg = f.input_angles.iter().map(|a| a.to_degrees()).collect();
            }
            for (out, angles) in s.further_inputs.iter_mut().zip(&f.coupled_angles) {
                out.angles_deg = angles.iter().map(|a| a.to_degrees()).collect();
            }
            s.defects = f.defects;
            s.min_transmission_deg = f.min_transmission_deg;
            s.min_transmission_at = f.min_transmission_at.map(|(at, node)| TransmissionAt {
                joint: s.nodes[node].name.clone(),
                input_deg: if f.input_is_stroke { 0.0 } else { at },
                input_stroke: f.input_is_stroke.then_some(at),
            });
            s.space_violation_continuous = Some(f.space_violation_continuous);
            s.trajectories = Some(f.trajectories);
        }
        None => s.defects = vec![Defect::NotAnalysed],
    }
}
