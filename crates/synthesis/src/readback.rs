//! A solution read back from `results.json` as the input of the motion analysis, from the
//! file alone: the linkage from its bodies, nodes and input joint, the watched transmission
//! angles from the file's `transmission_joints` (or, for a file without them, the rule
//! itself, [`crate::motion::watched_of`]).

use std::collections::HashMap;

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{
    BodyDef, CoupledInput, GuideNormal, InputJoint, Linkage, SliderJoint, TransmissionJoint,
};

use crate::motion::MotionInput;
use crate::problem::FloatDisc;
use crate::results::{Alternative, InputOut, JointKind, Solution};

/// Why a solution of a results file cannot be driven.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ReadbackError {
    /// A name refers to no node of the solution.
    #[error("node {0} is not in the solution's nodes")]
    UnknownNode(String),
    /// A link id refers to no body of the solution.
    #[error("body {0} is not in the solution")]
    UnknownBody(u32),
    /// No body has the ground role.
    #[error("the solution has no ground")]
    NoGround,
    /// The input joint is not among the joints.
    #[error("the input joint {0} is not among the joints")]
    UnknownInput(String),
    /// A prismatic joint without its block, guide and direction, or a watched angle with a
    /// guide normal through no slider.
    #[error("{0}: a slider needs block, guide and direction (and a guide normal a slider's node)")]
    Slider(String),
}

/// The motion input of solution `sol` of alternative `alt`; `polygon` is the allowed space
/// (from the problem file, when given).
pub fn motion_input(
    _alt: &Alternative,
    sol: &Solution,
    polygon: Option<Vec<[f64; 2]>>,
    delta: f64,
) -> Result<MotionInput, ReadbackError> {
    let index: HashMap<&str, usize> = sol
        .nodes
        .iter()
        .enumerate()
        .map(|(i, n)| (n.name.as_str(), i))
        .collect();
    let node = |name: &str| {
        index
            .get(name)
            .copied()
            .ok_or_else(|| ReadbackError::UnknownNode(name.to_string()))
    };
    let nodes_of = |names: &[String]| names.iter().map(|n| node(n)).collect::<Result<Vec<_>, _>>();
    let body = |id: u32| {
        sol.bodies
            .iter()
            .position(|b| b.id == id)
            .ok_or(ReadbackError::UnknownBody(id))
    };
    let sliders = sol
        .joints
        .iter()
        .filter(|j| j.kind == JointKind::Prismatic)
        .map(|j| {
            let (Some(block), Some(guide), Some(u)) = (j.block, j.guide, j.direction) else {
                return Err(ReadbackError::Slider(j.node.clone()));
            };
            Ok(SliderJoint {
                node: node(&j.node)?,
                block: body(block)?,
                guide: body(guide)?,
                direction: Complex::new(u[0], u[1]),
            })
        })
        .collect::<Result<Vec<_>, ReadbackError>>()?;
    // A slider's node is a point of its block, not of its guide.
    let bodies = sol
        .bodies
        .iter()
        .enumerate()
        .map(|(v, b)| {
            let own: Vec<usize> = nodes_of(&b.nodes)?
                .into_iter()
                .filter(|&x| !sliders.iter().any(|s| s.node == x && s.guide == v))
                .collect();
            Ok(BodyDef::new(&own))
        })
        .collect::<Result<Vec<_>, ReadbackError>>()?;
    let ground = sol.ground_index().ok_or(ReadbackError::NoGround)?;
    let driven = |input: &InputOut| -> Result<InputJoint, ReadbackError> {
        let joint = sol
            .joints
            .iter()
            .find(|j| j.node == input.joint)
            .ok_or_else(|| ReadbackError::UnknownInput(input.joint.clone()))?;
        // A slider input drives its block along its guide (a pivoted cylinder's barrel
        // need not be the first of its bodies).
        let [a, b] = match (joint.guide, joint.block) {
            (Some(guide), Some(block)) => [guide, block],
            _ => joint.bodies,
        };
        Ok(InputJoint {
            node: node(&input.joint)?,
            body_a: body(a)?,
            body_b: body(b)?,
        })
    };
    let input = driven(&sol.input)?;
    let coupled = sol
        .further_inputs
        .iter()
        .map(|i| {
            Ok(CoupledInput {
                joint: driven(i)?,
                schedule: Vec::new(),
            })
        })
        .collect::<Result<Vec<_>, ReadbackError>>()?;
    let joints = sol
        .joints
        .iter()
        .map(|j| node(&j.node))
        .collect::<Result<Vec<_>, _>>()?;
    let linkage = Linkage {
        bodies,
        nodes: sol.nodes.len(),
        ground,
        input,
        coupled,
        sliders,
    };
    let watched = if sol.transmission_joints.is_empty() {
        crate::motion::watched_of(&linkage)
    } else {
        let on = |x: usize, y: usize| {
            linkage
                .bodies
                .iter()
                .position(|bd| bd.nodes.contains(&x) && bd.nodes.contains(&y))
                .unwrap_or(linkage.ground)
        };
        sol.transmission_joints
            .iter()
            .map(|w| {
                let n = node(&w.joint)?;
                let (t0, t1) = (node(&w.through[0])?, node(&w.through[1])?);
                let bad = || ReadbackError::Slider(w.joint.clone());
                // The normal `g` of slider `slider`'s guide; on a moving guide it turns with
                // the guide, from its reference.
                let normal_of = |slider: &SliderJoint, g: [f64; 2]| {
                    let mut normal = GuideNormal::on(&linkage, slider).ok_or_else(bad)?;
                    normal.normal = Complex::new(g[0], g[1]);
                    if let Some(turn) = &mut normal.turn {
                        let at = |x: usize| {
                            let p = sol.nodes[x].positions.first().ok_or_else(bad)?;
                            Ok::<_, ReadbackError>(Complex::new(p[0], p[1]))
                        };
                        turn.reference = at(turn.pair.1)? - at(turn.pair.0)?;
                    }
                    Ok::<_, ReadbackError>(normal)
                };
                let slider_at = |t: usize| linkage.sliders.iter().find(|s| s.node == t);
                let (across, across_other) = match (w.guide_normal, w.guide_normals) {
                    // Both sides' normals, in the order of `through`: `across` the one
                    // `guide_normal` names.
                    (Some(g), Some([g0, g1])) => {
                        let n0 = normal_of(slider_at(t0).ok_or_else(bad)?, g0)?;
                        let n1 = normal_of(slider_at(t1).ok_or_else(bad)?, g1)?;
                        if g == g1 && g != g0 {
                            (Some(n1), Some(n0))
                        } else {
                            (Some(n0), Some(n1))
                        }
                    }
                    (None, Some(_)) => return Err(bad()),
                    (Some(g), None) => {
                        // The `through` whose slider's guide the normal is normal to.
                        let n = Complex::new(g[0], g[1]);
                        let slider = [t0, t1]
                            .into_iter()
                            .filter_map(slider_at)
                            .min_by(|a, b| {
                                let along = |s: &SliderJoint| {
                                    (s.direction.conj() * n).re.abs() / s.direction.norm()
                                };
                                along(a).total_cmp(&along(b))
                            })
                            .ok_or_else(bad)?;
                        (Some(normal_of(slider, g)?), None)
                    }
                    (None, None) => (None, None),
                };
                Ok(TransmissionJoint {
                    node: n,
                    bodies: (on(n, t0), on(n, t1)),
                    through: (t0, t1),
                    on_input: !w.counted,
                    across,
                    across_other,
                })
            })
            .collect::<Result<Vec<_>, ReadbackError>>()?
    };
    // A linear actuator's input values are its strokes (the motion's parameter).
    let input_rotation = if linkage.input_slider().is_some() {
        sol.input.strokes.clone()
    } else {
        radians(&sol.input)
    };
    Ok(MotionInput {
        linkage,
        positions: sol
            .nodes
            .iter()
            .map(|n| {
                n.positions
                    .iter()
                    .map(|p| Complex::new(p[0], p[1]))
                    .collect()
            })
            .collect(),
        input_rotation,
        coupled_rotation: sol.further_inputs.iter().map(radians).collect(),
        watched,
        delta,
        joints,
        polygon,
        floats: sol
            .joints
            .iter()
            .filter_map(|j| {
                let f = j.float?;
                let disc = FloatDisc {
                    centre: f.location,
                    radius: f.radius,
                };
                Some(node(&j.node).map(|n| (n, disc)))
            })
            .collect::<Result<Vec<_>, _>>()?,
    })
}

/// A driven joint's angles in radians.
fn radians(input: &InputOut) -> Vec<f64> {
    input.angles_deg.iter().map(|d| d.to_radians()).collect()
}
