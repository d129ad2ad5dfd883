//! The rules that turn an alternative's topology into a drivable linkage: which joint is
//! the input, and which joints the transmission angle watches.

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{
    BodyDef, CoupledInput, InputJoint, Linkage, SliderJoint, TransmissionJoint, guide_direction,
    in_body_frame,
};
use linksyn_topology::JointType;

use crate::decomposition::Decomposition;
use crate::nodes::{NodeKind, NodeModel};
use crate::number_synthesis::Occurrence;
use crate::problem::Problem;

/// The mechanism as a linkage for the position solver: bodies in the occurrence's vertex
/// order, its ground and input joint, its further input joints as coupled inputs (their
/// schedules set per mechanism by the motion analysis), its prismatic joints as sliders
/// ([`sliders_of`]).
pub fn linkage(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
    decomposition: &Decomposition,
) -> Option<Linkage> {
    let ground = occurrence.vertex(problem.ground().id)?;
    let sliders = sliders_of(problem, occurrence, model, decomposition)?;
    // A slider's node is a point of its block, not of its guide.
    let bodies = model
        .bodies
        .iter()
        .enumerate()
        .map(|(v, (_, nodes))| {
            let own: Vec<usize> = nodes
                .iter()
                .copied()
                .filter(|&x| !sliders.iter().any(|s| s.node == x && s.guide == v))
                .collect();
            BodyDef::new(&own)
        })
        .collect();
    Some(Linkage {
        bodies,
        nodes: model.nodes.len(),
        ground,
        input: input_joint(problem, occurrence, model)?,
        coupled: further_inputs(problem, model)
            .into_iter()
            .map(|(node, a, b)| {
                Some(CoupledInput {
                    joint: InputJoint {
                        node,
                        body_a: occurrence.vertex(a)?,
                        body_b: occurrence.vertex(b)?,
                    },
                    schedule: Vec::new(),
                })
            })
            .collect::<Option<Vec<_>>>()?,
        sliders,
    })
}

/// The prismatic joints as the position solver's sliders, guide and block as
/// [`slider_roles`] says; the node is a point of the block. The guide's direction depends
/// on the mechanism: here `1`, or a linear actuator's [`guide_reference`], set per mechanism
/// by [`with_guides`].
pub fn sliders_of(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
    decomposition: &Decomposition,
) -> Option<Vec<SliderJoint>> {
    model
        .nodes
        .iter()
        .enumerate()
        .filter_map(|(x, n)| Some((x, slider_roles(problem, decomposition, x, n)?)))
        .map(|(node, [guide, block])| {
            Some(SliderJoint {
                node,
                block: occurrence.vertex(block)?,
                guide: occurrence.vertex(guide)?,
                direction: guide_reference(problem, &model.nodes[node])
                    .unwrap_or(Complex::new(1.0, 0.0)),
            })
        })
        .collect()
}

/// The ids of a prismatic joint's `[guide, block]`: the guide is the ground when the joint
/// is on it, a pivoted cylinder's barrel (`Problem::pivoted_cylinder`), else its first
/// body. `None` for a node that is no prismatic joint.
pub fn guide_and_block(problem: &Problem, node: &crate::nodes::Node) -> Option<[u32; 2]> {
    let ground = problem.ground().id;
    if let Some(c) = problem
        .pivoted_cylinder()
        .filter(|c| c.joint.name == node.name)
    {
        return Some([c.barrel, c.rod]);
    }
    match node.kind {
        NodeKind::Joint {
            bodies: [a, b],
            kind: JointType::Prismatic,
            ..
        } => Some(if b == ground { [b, a] } else { [a, b] }),
        _ => None,
    }
}

/// The ids of the prismatic joint at node `x`'s `[guide, block]`: the block the body the
/// decomposition places the node on ([`Decomposition::slider_block`]: a block on a ground
/// guide, or the inverted slider-crank's link of known motion), the guide the other body;
/// without such a SOC, [`guide_and_block`]'s rule. `None` for a node that is no prismatic
/// joint.
pub fn slider_roles(
    problem: &Problem,
    decomposition: &Decomposition,
    x: usize,
    node: &crate::nodes::Node,
) -> Option<[u32; 2]> {
    let [guide, block] = guide_and_block(problem, node)?;
    Some(match decomposition.slider_block(x) {
        Some(b) if b == guide => [block, guide],
        _ => [guide, block],
    })
}

/// The linkage of one mechanism: each slider's guide direction is the line of its node's
/// positions in the guide's frame at position 0 ([`guide_travel`]; the largest
/// displacement from position 0; the slider modules put every position on that line).
///
/// A linear actuator's guide (the input slider) keeps the orientation of its direction
/// before, its [`guide_reference`], so that its strokes count along the prescribed
/// direction, or along `e^{iγ}` of the sized one (γ in [−90°, 90°]).
pub fn with_guides(
    mut linkage: Linkage,
    positions: &[Vec<Complex>],
    rotations: &[Vec<f64>],
) -> Linkage {
    let input = linkage.input_slider().map(|s| s.node);
    let directions: Vec<Option<Complex>> = linkage
        .sliders
        .iter()
        .map(|s| guide_direction(&guide_travel(&linkage, s, positions, rotations)))
        .collect();
    for (s, u) in linkage.sliders.iter_mut().zip(directions) {
        if let Some(u) = u {
            s.direction = if input == Some(s.node) {
                oriented(u, s.direction)
            } else {
                u
            };
        }
    }
    linkage
}

/// The orientation of a linear actuator's guide direction, by which its strokes count: the
/// prescribed direction (`direction_deg`), else +x (the sized γ lies in [−90°, 90°]); a
/// pivoted cylinder's from its trunnion to the rod end's location (S_0 − G), so that its
/// strokes count positive as it extends. `None` for a node that is no linear actuator (any
/// orientation of its line will do).
pub fn guide_reference(problem: &Problem, node: &crate::nodes::Node) -> Option<Complex> {
    if let Some(c) = problem
        .pivoted_cylinder()
        .filter(|c| c.joint.name == node.name)
    {
        let [s, g] = [c.joint.location, c.trunnion.location];
        let axis = Complex::new(s[0] - g[0], s[1] - g[1]);
        return Some(axis / axis.norm());
    }
    let (joint, _) = problem
        .ground_track_block()
        .filter(|(j, _)| j.name == node.name)?;
    Some(linksyn_kinematics::cis(joint.direction.unwrap_or(0.0)))
}

/// `u` or `−u`, whichever points along `reference` (`u` when `reference` is normal to it).
pub fn oriented(u: Complex, reference: Complex) -> Complex {
    if (reference.conj() * u).re < 0.0 {
        -u
    } else {
        u
    }
}

/// A slider's node at every precision position seen from its guide frozen at position 0
/// (`kinematics::position::in_body_frame`, the guide's first own node as origin and its
/// rotations): on a ground guide the node's positions themselves. The node travels along
/// a line of these, the guide's line at position 0.
pub fn guide_travel(
    linkage: &Linkage,
    s: &SliderJoint,
    positions: &[Vec<Complex>],
    rotations: &[Vec<f64>],
) -> Vec<Complex> {
    let origin = linkage.bodies[s.guide].nodes.first();
    let frame = match origin {
        Some(&o) if s.guide != linkage.ground => {
            Some((positions[o].as_slice(), rotations[s.guide].as_slice()))
        }
        _ => None,
    };
    in_body_frame(&positions[s.node], frame)
}

/// The driven joint: the problem's (first) input joint, the rotation of its second body
/// relative to its first; a problem without one is driven at its first revolute joint on
/// the ground (in node order), the moving link relative to the ground, so its motion can
/// still be analysed and reported.
pub fn input_joint(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
) -> Option<InputJoint> {
    let (node, a, b) = input_node(problem, model)?;
    Some(InputJoint {
        node,
        body_a: occurrence.vertex(a)?,
        body_b: occurrence.vertex(b)?,
    })
}

/// The driven joint as (node index, id of the body measured from, id of the driven body);
/// see [`input_joint`].
pub fn input_node(problem: &Problem, model: &NodeModel) -> Option<(usize, u32, u32)> {
    if let Some(j) = problem.input_joints().first() {
        let node = model.index(&j.name)?;
        // A linear actuator drives its block along its guide (the stroke).
        if let Some([guide, block]) = guide_and_block(problem, &model.nodes[node]) {
            return Some((node, guide, block));
        }
        return Some((node, j.bodies[0], j.bodies[1]));
    }
    let ground_id = problem.ground().id;
    model
        .nodes
        .iter()
        .enumerate()
        .find_map(|(i, n)| match &n.kind {
            // A slider is an input only when the problem names it (a linear actuator).
            NodeKind::Joint { bodies, kind, .. }
                if bodies.contains(&ground_id) && *kind != JointType::Prismatic =>
            {
                let other = if bodies[0] == ground_id {
                    bodies[1]
                } else {
                    bodies[0]
                };
                Some((i, ground_id, other))
            }
            _ => None,
        })
}

/// The problem's further input joints (after the first, which [`input_node`] drives), in
/// the problem's order, as (node index, id of the body measured from, id of the driven
/// body): a problem with several inputs drives them all, jointly.
pub fn further_inputs(problem: &Problem, model: &NodeModel) -> Vec<(usize, u32, u32)> {
    problem
        .input_joints()
        .iter()
        .skip(1)
        .filter_map(|j| Some((model.index(&j.name)?, j.bodies[0], j.bodies[1])))
        .collect()
}

/// The transmission angles the alternative watches (q_T and the motion's minimum): those
/// of `linksyn_kinematics::position::transmission` on its linkage (none without one).
pub fn watched(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
    decomposition: &Decomposition,
) -> Vec<TransmissionJoint> {
    linkage(problem, occurrence, model, decomposition)
        .map(|l| crate::motion::watched_of(&l))
        .unwrap_or_default()
}
