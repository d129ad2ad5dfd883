//! The pivoted cylinder of a problem in one occurrence: which nodes it joins and how it
//! follows its rod end.
//!
//! A pivoted cylinder (`Problem::pivoted_cylinder`) is a linear actuator whose barrel B
//! pivots on the ground at the trunnion G and whose rod R slides in it, the rod end pinned
//! at C to the link it pushes; the prismatic joint's node S sits at C (as every slider's
//! node sits at its block's pin). Its stroke is the input, so at the precision positions it
//! imposes no condition: once C is determined (a prescribed joint on a body of known
//! motion, or placed by the SOCs) the cylinder follows, both bodies turning by
//! `θ_j = arg(C_j − G) − arg(C_0 − G)`, the stroke `s_j = |C_j − G| − |C_0 − G|`, S_j = C_j
//! ([`Cylinder::follow`]). The decomposition knows S and both rotations once C is
//! determined (`decomposition::knowledge`); the chain solver places them after C
//! (`chain_solver`). The cylinder adds no design variable.
//!
//! The supported shape: the barrel carries exactly the trunnion and the slider, the rod
//! exactly the slider and one revolute pin C, prescribed, to a moving link. Any other makes
//! the occurrence not decomposable, with the reason.

use linksyn_kinematics::Complex;

use crate::actuator::rod_end;
use crate::nodes::{NodeKind, NodeModel};
use crate::problem::Problem;

/// The pivoted cylinder's nodes in one occurrence.
#[derive(Clone, Debug, PartialEq)]
pub struct Cylinder {
    /// The prismatic joint's node S (index into the node model).
    pub slider: usize,
    /// The rod end pin C: S sits there at every position.
    pub rod_end: usize,
    /// The trunnion G, the barrel's pivot on the ground.
    pub trunnion: usize,
    /// The barrel's body id (the guide).
    pub barrel: u32,
    /// The rod's body id (the block).
    pub rod: u32,
}

/// The cylinder's motion at the precision positions, from its rod end's.
#[derive(Clone, Debug, PartialEq)]
pub struct CylinderMotion {
    /// S's positions: C's.
    pub slider: Vec<Complex>,
    /// The barrel's (and the rod's) rotation from position 0, radians.
    pub rotations: Vec<f64>,
    /// The strokes `|C_j − G| − |C_0 − G|`, positive as the cylinder extends.
    pub strokes: Vec<f64>,
}

impl Cylinder {
    /// The pivoted cylinder of `problem` in the occurrence of `model`: `Ok(None)` without
    /// one, `Err(reason)` when its barrel or rod is not the supported shape.
    pub fn of(problem: &Problem, model: &NodeModel) -> Result<Option<Cylinder>, String> {
        let Some(c) = problem.pivoted_cylinder() else {
            return Ok(None);
        };
        let name = &c.joint.name;
        let index = |joint: &str| {
            model
                .index(joint)
                .ok_or_else(|| format!("the joint {joint} is not a joint of the occurrence"))
        };
        let (slider, trunnion) = (index(name)?, index(&c.trunnion.name)?);
        let unsupported = |why: String| {
            Err(format!(
                "the pivoted cylinder {name} {why}: a cylinder is sized only with its barrel carrying the trunnion and the slider, and its rod the slider and one prescribed revolute pin (the rod end) to a moving link"
            ))
        };
        let others = |body: u32| -> Vec<usize> {
            model
                .nodes_of(body)
                .iter()
                .copied()
                .filter(|&x| x != slider)
                .collect()
        };
        if others(c.barrel) != [trunnion] {
            return unsupported(format!(
                "has its barrel {} carrying {} joints besides the slider",
                c.barrel,
                others(c.barrel).len()
            ));
        }
        if model.nodes[trunnion].reference.is_none() {
            return unsupported(format!(
                "has a floating trunnion {}",
                model.nodes[trunnion].name
            ));
        }
        let rod_end = match rod_end(model, problem.ground().id, c.rod, slider) {
            Ok(pin) => pin,
            Err(why) => return unsupported(format!("has its rod {} that {why}", c.rod)),
        };
        let node = &model.nodes[rod_end];
        if matches!(
            node.kind,
            NodeKind::Joint {
                prescribed: false,
                ..
            }
        ) {
            return unsupported(format!(
                "has its rod end {} added by the synthesis (its location at the slider's is then not imposed)",
                node.name
            ));
        }
        Ok(Some(Cylinder {
            slider,
            rod_end,
            trunnion,
            barrel: c.barrel,
            rod: c.rod,
        }))
    }

    /// The cylinder following its rod end at `rod_end[j]` about the trunnion at `g`.
    pub fn follow(g: Complex, rod_end: &[Complex]) -> CylinderMotion {
        let c0 = rod_end[0] - g;
        CylinderMotion {
            slider: rod_end.to_vec(),
            rotations: rod_end.iter().map(|c| ((c - g) / c0).arg()).collect(),
            strokes: rod_end.iter().map(|c| (c - g).norm() - c0.norm()).collect(),
        }
    }
}
