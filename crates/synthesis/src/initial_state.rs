//! What the problem fixes before any SOC is solved: the motion of prescribed nodes and the
//! rotations of bodies with prescribed motion. The chain solver starts from it; a SOC's
//! module fills in the rest.

use linksyn_kinematics::{Complex, cis};
use linksyn_topology::JointType;

use crate::actuator::Actuator;
use crate::cylinder::Cylinder;
use crate::nodes::{NodeKind, NodeModel};
use crate::number_synthesis::Occurrence;
use crate::problem::{BodyRole, Problem};

/// Known motion before any SOC, per node and per link of one occurrence.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialState {
    /// `positions[node]`: the node's positions at every precision position, when the
    /// problem fixes them (guided points, ground joints, prescribed joints of bodies with
    /// prescribed motion).
    pub positions: Vec<Option<Vec<Complex>>>,
    /// Nodes whose displacements are known (zero) although their position is not: new
    /// ground pivots (not a slider on the ground: it slides).
    pub fixed_unplaced: Vec<bool>,
    /// `rotations[v]`: the rotation of the link at vertex `v` from position 0 at every
    /// position (0 at position 0), when the problem fixes it (the ground, guided bodies and
    /// actuators with prescribed rotations).
    pub rotations: Vec<Option<Vec<f64>>>,
    /// The linear actuator, when the problem has one in the supported shape: its node S
    /// and pin C have no positions here (they follow the chosen strokes, set by the chain
    /// solver).
    pub actuator: Option<Actuator>,
    /// The pivoted cylinder, when the problem has one in the supported shape: its node S and
    /// its bodies' rotations follow its rod end, set by the chain solver
    /// (`crate::cylinder`).
    pub cylinder: Option<Cylinder>,
}

impl InitialState {
    /// The prescribed motion of `occurrence` for `problem`, on its node model.
    pub fn new(problem: &Problem, occurrence: &Occurrence, model: &NodeModel) -> Self {
        let n = problem.precision_positions;
        let mut rotations: Vec<Option<Vec<f64>>> = occurrence
            .link_ids
            .iter()
            .map(|&id| match problem.body(id).map(|b| &b.role) {
                Some(BodyRole::Ground) => Some(vec![0.0; n]),
                Some(BodyRole::Guided(t)) => t.rotations.clone(),
                Some(BodyRole::Actuator { rotations }) => rotations.clone(),
                Some(BodyRole::Output(t)) => Some(t.rotations.clone()),
                _ => None,
            })
            .collect();
        let ground_id = problem.ground().id;
        let mut positions = vec![None; model.nodes.len()];
        let mut fixed_unplaced = vec![false; model.nodes.len()];
        for (i, node) in model.nodes.iter().enumerate() {
            match &node.kind {
                NodeKind::GuidedPoint { body } => {
                    let b = problem.body(*body).expect("guided body");
                    positions[i] = Some(
                        problem
                            .guided_positions(b)
                            .iter()
                            .map(|p| Complex::new(p[0], p[1]))
                            .collect(),
                    );
                }
                NodeKind::Joint { bodies, kind, .. } => match node.reference {
                    // A slider on the ground moves along its guide.
                    None => {
                        fixed_unplaced[i] =
                            bodies.contains(&ground_id) && *kind != JointType::Prismatic
                    }
                    Some(r) => {
                        let p0 = Complex::new(r[0], r[1]);
                        positions[i] = if bodies.contains(&ground_id) {
                            Some(vec![p0; n])
                        } else {
                            carried_by_task(problem, bodies, p0)
                        };
                    }
                },
            }
        }
        // A linear actuator's node and pin move with the strokes, which are chosen.
        let actuator = Actuator::of(problem, model).ok().flatten();
        if let Some(a) = &actuator {
            positions[a.slider] = None;
            positions[a.pin] = None;
            // The block slides on the ground: it does not turn.
            rotations[occurrence.vertex(a.block).expect("the block is a link")] =
                Some(vec![0.0; n]);
        }
        let cylinder = Cylinder::of(problem, model).ok().flatten();
        if let Some(c) = &cylinder {
            positions[c.slider] = None;
        }
        InitialState {
            positions,
            fixed_unplaced,
            rotations,
            actuator,
            cylinder,
        }
    }
}

/// A prescribed joint on a body with prescribed motion follows the body: its positions
/// from the first such body's prescribed point (guided node or output pivot) and
/// rotations.
fn carried_by_task(problem: &Problem, bodies: &[u32; 2], p0: Complex) -> Option<Vec<Complex>> {
    let n = problem.precision_positions;
    bodies.iter().find_map(|&b| {
        let (points, rot) = problem.prescribed_motion(problem.body(b).expect("body"))?;
        let g: Vec<Complex> = points.iter().map(|p| Complex::new(p[0], p[1])).collect();
        Some((0..n).map(|j| g[j] + (p0 - g[0]) * cis(rot[j])).collect())
    })
}
