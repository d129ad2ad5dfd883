//! Reading a results file without trusting it: after serde has checked the types (and the
//! schema identifier), the structure every reader relies on is checked too, so that a damaged
//! or hand-edited file gives one clear error instead of a panic or a nonsense drawing.
//!
//! Checked, per solution: every node named once, with one finite position per precision
//! position; exactly one ground body; every body's nodes exist; every joint sits on a known
//! node between two different known bodies; the input joint is one of the joints, with one
//! finite angle per precision position; the sampled trajectories, when present, have one row
//! per node and one sample per input angle; the alternative's SOCs name its nodes and links,
//! one link fewer than nodes; a prismatic joint names its block and guide (its two bodies)
//! and a finite unit direction, and its node lies on the guide's line at every position
//! (seen from the guide on a moving one; docs/prismatic.md); a linear actuator (a prismatic input joint) has
//! one stroke per position, its node's travel along the guide, zero angles, and one stroke
//! per trajectory sample; no other input has strokes; a watched angle's two guide normals
//! (`guide_normals`) are unit normals of the sliders at its `through`, `guide_normal` one of
//! them. Across the file: alternative ids unique, and the
//! number of precision positions in 2..=5.

use std::collections::HashSet;

use super::{Results, Solution};
use crate::problem::{MAX_PRECISION_POSITIONS, MIN_PRECISION_POSITIONS};

/// What is wrong with a results file, in one line (the caller adds the path).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ResultsError(pub String);

/// Parses and validates the text of a results file.
pub fn read(text: &str) -> Result<Results, ResultsError> {
    let results: Results = serde_json::from_str(text)
        .map_err(|e| ResultsError(format!("not a linksyn results file: {e}")))?;
    validate(&results)?;
    Ok(results)
}

/// Checks the structure of `results` (see the module docs).
pub fn validate(results: &Results) -> Result<(), ResultsError> {
    let n = results.precision_positions;
    if !(MIN_PRECISION_POSITIONS..=MAX_PRECISION_POSITIONS).contains(&n) {
        return Err(ResultsError(format!(
            "precision_positions = {n}, expected {MIN_PRECISION_POSITIONS} to {MAX_PRECISION_POSITIONS}"
        )));
    }
    let mut ids = HashSet::new();
    for alt in &results.alternatives {
        if !ids.insert(alt.id) {
            return Err(ResultsError(format!(
                "alternative {} appears twice",
                alt.id
            )));
        }
        for (i, soc) in alt.socs.iter().enumerate() {
            if soc.nodes.len() < 2 || soc.links.len() + 1 != soc.nodes.len() {
                return Err(ResultsError(format!(
                    "alternative {}: SOC {i} has {} nodes and {} links (expected one link fewer than nodes, at least one)",
                    alt.id,
                    soc.nodes.len(),
                    soc.links.len()
                )));
            }
        }
        for sol in &alt.solutions {
            solution(sol, n)
                .and_then(|()| socs_in(alt, sol))
                .map_err(|why| {
                    ResultsError(format!(
                        "alternative {}, solution {}: {why}",
                        alt.id, sol.rank
                    ))
                })?;
        }
    }
    Ok(())
}

/// The SOCs' nodes and links are the solution's.
fn socs_in(alt: &super::Alternative, sol: &Solution) -> Result<(), String> {
    for (i, soc) in alt.socs.iter().enumerate() {
        if let Some(m) = soc
            .nodes
            .iter()
            .find(|m| !sol.nodes.iter().any(|n| &n.name == *m))
        {
            return Err(format!("SOC {i} names node {m}, which is not in the nodes"));
        }
        if let Some(l) = soc
            .links
            .iter()
            .find(|l| !sol.bodies.iter().any(|b| b.id == **l))
        {
            return Err(format!(
                "SOC {i} names link {l}, which is not in the bodies"
            ));
        }
    }
    Ok(())
}

fn finite(p: &[f64; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}

fn solution(sol: &Solution, n: usize) -> Result<(), String> {
    let mut names = HashSet::new();
    for node in &sol.nodes {
        if !names.insert(node.name.as_str()) {
            return Err(format!("node {} is named twice", node.name));
        }
        if node.positions.len() != n {
            return Err(format!(
                "node {} has {} positions, expected {n}",
                node.name,
                node.positions.len()
            ));
        }
        if !node.positions.iter().all(finite) {
            return Err(format!(
                "node {} has a position that is not finite",
                node.name
            ));
        }
    }
    let grounds = sol
        .bodies
        .iter()
        .filter(|b| b.role == super::Role::Ground)
        .count();
    if grounds != 1 {
        return Err(format!("{grounds} ground bodies, expected exactly one"));
    }
    let mut body_ids = HashSet::new();
    for b in &sol.bodies {
        if !body_ids.insert(b.id) {
            return Err(format!("body {} appears twice", b.id));
        }
        if let Some(missing) = b.nodes.iter().find(|m| !names.contains(m.as_str())) {
            return Err(format!(
                "body {} names node {missing}, which is not in the nodes",
                b.id
            ));
        }
    }
    for j in &sol.joints {
        if !names.contains(j.node.as_str()) {
            return Err(format!("joint {} sits on no node of the solution", j.node));
        }
        if j.bodies[0] == j.bodies[1] {
            return Err(format!(
                "joint {} joins body {} to itself",
                j.node, j.bodies[0]
            ));
        }
        if let Some(b) = j.bodies.iter().find(|b| !body_ids.contains(b)) {
            return Err(format!(
                "joint {} names body {b}, which is not in the bodies",
                j.node
            ));
        }
    }
    for j in sol
        .joints
        .iter()
        .filter(|j| j.kind == super::JointKind::Prismatic)
    {
        slider(sol, j)?;
    }
    let further = sol.further_inputs.iter().map(|i| ("further input", i));
    for (what, input) in std::iter::once(("input", &sol.input)).chain(further) {
        if !sol.joints.iter().any(|j| j.node == input.joint) {
            return Err(format!(
                "the {what} joint {} is not one of the joints",
                input.joint
            ));
        }
        if input.angles_deg.len() != n || !input.angles_deg.iter().all(|a| a.is_finite()) {
            return Err(format!(
                "the {what} has {} angles, expected {n} finite ones",
                input.angles_deg.len()
            ));
        }
    }
    strokes(sol, n)?;
    for w in &sol.transmission_joints {
        guide_normals(sol, w)?;
    }
    if let Some(t) = &sol.trajectories {
        let samples = t.input_deg.len();
        let stroked = !sol.input.strokes.is_empty();
        if stroked == t.input_strokes.is_empty() || (stroked && t.input_strokes.len() != samples) {
            return Err(format!(
                "the trajectories' input_strokes are not one per sample of a linear actuator's {samples}"
            ));
        }
        if t.positions.len() != sol.nodes.len()
            || t.positions.iter().any(|row| row.len() != samples)
        {
            return Err(format!(
                "the trajectories do not have one row of {samples} samples per node"
            ));
        }
        let further = &t.further_inputs_deg;
        if further.len() != sol.further_inputs.len() || further.iter().any(|r| r.len() != samples) {
            return Err(format!(
                "the trajectories do not have one row of {samples} samples per further input"
            ));
        }
    }
    Ok(())
}

/// A linear actuator (the input joint prismatic): `input.strokes` has one finite stroke per
/// position, the input node's travel from position 0 along the guide's direction, and the
/// input's angles are zero (its body does not turn); any other input has no strokes.
fn strokes(sol: &Solution, n: usize) -> Result<(), String> {
    let input = &sol.input;
    let actuator = sol
        .joints
        .iter()
        .find(|j| j.node == input.joint && j.kind == super::JointKind::Prismatic);
    let Some(j) = actuator else {
        return if input.strokes.is_empty() {
            Ok(())
        } else {
            Err(format!(
                "the input joint {} is not prismatic but has strokes",
                input.joint
            ))
        };
    };
    if input.strokes.len() != n || !input.strokes.iter().all(|s| s.is_finite()) {
        return Err(format!(
            "the linear actuator {} has {} strokes, expected {n} finite ones",
            j.node,
            input.strokes.len()
        ));
    }
    if input.angles_deg.iter().any(|a| a.abs() > 1e-9) {
        return Err(format!(
            "the linear actuator {} has nonzero angles: its body does not turn",
            j.node
        ));
    }
    let (Some(u), Some(node)) = (j.direction, sol.nodes.iter().position(|m| m.name == j.node))
    else {
        return Ok(());
    };
    // On a moving guide (a pivoted cylinder's barrel) the travel is in the guide's frame.
    let Some(seen) = travel_in_guide(sol, j, node) else {
        return Ok(());
    };
    let p0 = seen[0];
    let scale = seen
        .iter()
        .map(|p| (p[0] - p0[0]).hypot(p[1] - p0[1]))
        .fold(1.0, f64::max);
    for (k, (p, s)) in seen.iter().zip(&input.strokes).enumerate() {
        let travel = u[0] * (p[0] - p0[0]) + u[1] * (p[1] - p0[1]);
        if (travel - s).abs() > ON_GUIDE * scale {
            return Err(format!(
                "the linear actuator {}'s stroke {s} at position {k} is not its node's travel {travel}",
                j.node
            ));
        }
    }
    Ok(())
}

/// The positions of node `k`, the prismatic joint `j`'s, in its guide's frame frozen at
/// position 0: on the ground the positions themselves; on a moving guide seen through
/// [`crate::build_data::GuideFrame`] (`None` when the file gives no frame or a position is
/// missing, which [`on_moving_guide`] reports).
fn travel_in_guide(sol: &Solution, j: &super::JointOut, k: usize) -> Option<Vec<[f64; 2]>> {
    if sol.ground().is_some_and(|g| Some(g.id) == j.guide) {
        return Some(sol.nodes[k].positions.clone());
    }
    let frame = crate::build_data::GuideFrame::of(sol, j)?;
    let at0 = |x: usize| crate::build_data::position0_of(sol, x);
    (0..sol.nodes[k].positions.len())
        .map(|pos| {
            let at = |x: usize| sol.nodes.get(x)?.positions.get(pos).copied();
            Some(frame.motion(at0, at)?.back(at(k)?))
        })
        .collect()
}

/// A slider on a moving guide: its node, seen from the guide frozen at position 0
/// ([`crate::build_data::GuideFrame`]: a node of the guide as origin, the rotation of two
/// nodes of the guide or, for a guide with one, of its block), lies on the line through its
/// position 0 along `direction` at every position.
fn on_moving_guide(sol: &Solution, j: &super::JointOut, u: [f64; 2]) -> Result<(), String> {
    let err = |why: &str| format!("prismatic joint {}: {why}", j.node);
    let frame = crate::build_data::GuideFrame::of(sol, j).ok_or_else(|| {
        err("its moving guide has no node of its own, or neither it nor its block two distinct nodes")
    })?;
    let Some(k) = sol.nodes.iter().position(|n| n.name == j.node) else {
        return Ok(());
    };
    let at0 = |x: usize| crate::build_data::position0_of(sol, x);
    let seen: Vec<[f64; 2]> = (0..sol.nodes[k].positions.len())
        .map(|pos| {
            let at = |x: usize| sol.nodes.get(x)?.positions.get(pos).copied();
            let p = at(k).ok_or_else(|| err("a position is missing"))?;
            let motion = frame
                .motion(at0, at)
                .ok_or_else(|| err("a position of its guide is missing"))?;
            Ok(motion.back(p))
        })
        .collect::<Result<_, String>>()?;
    let p0 = seen[0];
    let scale = seen
        .iter()
        .map(|p| (p[0] - p0[0]).hypot(p[1] - p0[1]))
        .fold(1.0, f64::max);
    for (pos, p) in seen.iter().enumerate() {
        let off = u[0] * (p[1] - p0[1]) - u[1] * (p[0] - p0[0]);
        if !off.is_finite() || off.abs() > ON_GUIDE * scale {
            return Err(err(&format!(
                "{off:e} off its moving guide's line at position {pos}"
            )));
        }
    }
    Ok(())
}

/// A watched angle's two guide normals (`guide_normals`, where both lines at a pin are
/// normals): each a finite unit vector normal to the direction of the prismatic joint at
/// its `through`, and `guide_normal` present and one of them.
fn guide_normals(sol: &Solution, w: &super::WatchedOut) -> Result<(), String> {
    let Some(normals) = w.guide_normals else {
        return Ok(());
    };
    let err = |why: String| format!("watched angle at {}: {why}", w.joint);
    if !w.guide_normal.is_some_and(|g| normals.contains(&g)) {
        return Err(err(
            "guide_normals without a guide_normal that is one of them".into(),
        ));
    }
    for (through, g) in w.through.iter().zip(normals) {
        let Some(u) = sol
            .joints
            .iter()
            .find(|j| &j.node == through && j.kind == super::JointKind::Prismatic)
            .and_then(|j| j.direction)
        else {
            return Err(err(format!(
                "guide_normals given for {through}, which is no slider's node"
            )));
        };
        let unit = ((g[0] * g[0] + g[1] * g[1]).sqrt() - 1.0).abs() <= 1e-9;
        if !finite(&g) || !unit || (g[0] * u[0] + g[1] * u[1]).abs() > 1e-9 {
            return Err(err(format!(
                "{g:?} is not the unit normal of {through}'s guide"
            )));
        }
    }
    Ok(())
}

/// Relative tolerance of a slider's node on its guide line (the modules place it exactly).
const ON_GUIDE: f64 = 1e-7;

/// A prismatic joint: block and guide are its two bodies, the direction a finite unit
/// vector, and the node on the guide's line at every position (seen from a moving guide
/// frozen at position 0, [`on_moving_guide`]).
fn slider(sol: &Solution, j: &super::JointOut) -> Result<(), String> {
    let (Some(block), Some(guide), Some(u)) = (j.block, j.guide, j.direction) else {
        return Err(format!(
            "prismatic joint {} lacks its block, guide or direction",
            j.node
        ));
    };
    if !(j.bodies.contains(&block) && j.bodies.contains(&guide) && block != guide) {
        return Err(format!(
            "prismatic joint {}: block {block} and guide {guide} are not its bodies {:?}",
            j.node, j.bodies
        ));
    }
    if !finite(&u) || ((u[0] * u[0] + u[1] * u[1]).sqrt() - 1.0).abs() > 1e-9 {
        return Err(format!(
            "prismatic joint {}: direction {u:?} is not a unit vector",
            j.node
        ));
    }
    let on_ground = sol.ground().is_some_and(|g| g.id == guide);
    let Some(node) = sol.nodes.iter().find(|n| n.name == j.node) else {
        return Ok(());
    };
    if !on_ground {
        return on_moving_guide(sol, j, u);
    }
    if let Some(p0) = node.positions.first() {
        let scale = node
            .positions
            .iter()
            .map(|p| (p[0] - p0[0]).hypot(p[1] - p0[1]))
            .fold(1.0, f64::max);
        for (k, p) in node.positions.iter().enumerate() {
            let off = u[0] * (p[1] - p0[1]) - u[1] * (p[0] - p0[0]);
            if off.abs() > ON_GUIDE * scale {
                return Err(format!(
                    "prismatic joint {} is {off:e} off its guide line at position {k}",
                    j.node
                ));
            }
        }
    }
    Ok(())
}
