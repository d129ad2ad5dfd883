//! Interim: the motion input of a solution read back from `results.json`, a copy of
//! `crates/cli/src/simulate_cmd.rs`'s `motion_input` until issue 11 moves it into the
//! library (`linksyn_synthesis::readback::motion_input`); then this file goes.

use std::collections::HashMap;

use anyhow::anyhow;
use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{BodyDef, InputJoint, Linkage};
use linksyn_synthesis::motion::MotionInput;
use linksyn_synthesis::results::{Alternative, Solution};
use linksyn_synthesis::sizing::fitness::TransmissionJoint;

/// The motion input of a solution, from the file's bodies, nodes, joints and SOCs.
pub fn motion_input(
    alt: &Alternative,
    sol: &Solution,
    polygon: Option<Vec<[f64; 2]>>,
) -> anyhow::Result<MotionInput> {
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
            .ok_or_else(|| anyhow!("node {name} is not in the solution's nodes"))
    };
    let mut bodies = Vec::new();
    for b in &sol.bodies {
        bodies.push(BodyDef::new(
            &b.nodes
                .iter()
                .map(|n| node(n))
                .collect::<anyhow::Result<Vec<_>>>()?,
        ));
    }
    let body = |id: u32| {
        sol.bodies
            .iter()
            .position(|b| b.id == id)
            .ok_or_else(|| anyhow!("body {id} is not in the solution"))
    };
    let ground = sol
        .bodies
        .iter()
        .position(|b| b.role == "ground")
        .ok_or_else(|| anyhow!("the solution has no ground"))?;
    let input_joint = sol
        .joints
        .iter()
        .find(|j| j.node == sol.input.joint)
        .ok_or_else(|| {
            anyhow!(
                "the input joint {} is not among the joints",
                sol.input.joint
            )
        })?;
    let (a, b) = (body(input_joint.bodies[0])?, body(input_joint.bodies[1])?);
    let input_link = &sol.bodies[b].nodes;
    let mut watched = Vec::new();
    for s in &alt.socs {
        for w in s.nodes.windows(3) {
            let is_joint = sol.joints.iter().any(|j| j.node == w[1]);
            if is_joint && !input_link.contains(&w[1]) {
                watched.push(TransmissionJoint {
                    node: node(&w[1])?,
                    a: node(&w[0])?,
                    b: node(&w[2])?,
                });
            }
        }
    }
    Ok(MotionInput {
        linkage: Linkage {
            bodies,
            nodes: sol.nodes.len(),
            ground,
            input: InputJoint {
                node: node(&sol.input.joint)?,
                body_a: a,
                body_b: b,
            },
        },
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
        input_rotation: sol
            .input
            .angles_deg
            .iter()
            .map(|d| d.to_radians())
            .collect(),
        watched,
        joints: sol
            .joints
            .iter()
            .map(|j| node(&j.node))
            .collect::<anyhow::Result<Vec<_>>>()?,
        polygon,
    })
}
