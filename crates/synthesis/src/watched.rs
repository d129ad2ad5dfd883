//! Which joints the transmission-angle constraint watches (the rule of q_T, see
//! [`crate::sizing::fitness`]), in one place for the pipeline and for a solution read back
//! from `results.json`.
//!
//! Every joint inside a SOC (not at its ends) joins the segment of the link before it and
//! the segment of the link after it; the angle between those two SOC vectors is watched,
//! unless the joint is on the input link (the actuator drives through its alignment).

use linksyn_kinematics::position::{InputJoint, TransmissionJoint};

/// One SOC as the rule needs it: its nodes from A to B and, per segment, the index of the
/// body (in the linkage's order) that carries it.
pub struct SocPath<'s> {
    /// Node indices from A to B.
    pub nodes: &'s [usize],
    /// Body index of each segment (`nodes.len() − 1` of them).
    pub bodies: &'s [usize],
}

/// The watched joints of the SOCs in solving order: every interior SOC node that
/// `is_joint`, unless it is `on_input_link`. `input` marks angles touching an input body
/// (see [`TransmissionJoint::on_input`]).
pub fn watched_joints<'s>(
    socs: impl IntoIterator<Item = SocPath<'s>>,
    is_joint: impl Fn(usize) -> bool,
    on_input_link: impl Fn(usize) -> bool,
    input: Option<&InputJoint>,
) -> Vec<TransmissionJoint> {
    let touches_input = |b: usize| input.is_some_and(|i| b == i.body_a || b == i.body_b);
    let mut out = Vec::new();
    for soc in socs {
        for k in 0..soc.nodes.len().saturating_sub(2) {
            let node = soc.nodes[k + 1];
            if !is_joint(node) || on_input_link(node) {
                continue;
            }
            let bodies = (soc.bodies[k], soc.bodies[k + 1]);
            out.push(TransmissionJoint {
                node,
                bodies,
                through: (soc.nodes[k], soc.nodes[k + 2]),
                on_input: touches_input(bodies.0) || touches_input(bodies.1),
            });
        }
    }
    out
}

/// The signed angle ψ at a watched joint between its two SOC vectors, from the segment
/// after it to the segment before it: `arg((a − o) / (b − o))`, the angle whose sign q_T
/// keeps (NaN when a vector is degenerate).
pub fn soc_angle(
    t: &TransmissionJoint,
    positions: impl Fn(usize) -> linksyn_kinematics::Complex,
) -> f64 {
    let (o, a, b) = (
        positions(t.node),
        positions(t.through.0),
        positions(t.through.1),
    );
    ((a - o) / (b - o)).arg()
}
