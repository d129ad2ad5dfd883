//! What the dimensional synthesis can size today, checked before any work is done.
//!
//! The atlas and the number synthesis type joints as revolute or prismatic (the paper's joint
//! code 2). A prismatic joint the synthesis types is sized end to end in the shape the slider
//! modules take (a block on a ground guide pinned to a link of known motion; any other slider
//! leaves its occurrence not decomposable, with the reason: docs/prismatic.md). A joint the
//! problem **prescribes** as prismatic is sized in two shapes: a block on a ground guide
//! pinned to one moving link (`crate::actuator`), the linear actuator (a prismatic input of
//! the ground on an actuator body, the problem's one input) or a prescribed track (a
//! prismatic joint that is no input, of the ground on a carriage of role "part"); and the
//! pivoted cylinder (a prismatic input between a barrel pinned to the ground at a
//! prescribed trunnion and a rod, `crate::cylinder`). Any other (a second one, another
//! slider between moving bodies, a linear actuator among several inputs) is refused by
//! `decompose` and `synth` with the reason, and on
//! every other path into the library (`Alternative::decompose`) its occurrences are left
//! unsized with [`unsized_joint`]. Flexible hinges and clamped joints are refused the same
//! way. `atlas` and `topologies`, which only enumerate, accept them all.

use linksyn_topology::JointType;

use super::error::{ErrorDetails, ErrorKind, ProblemError};
use super::model::Problem;

/// Why the problem's prescribed joints cannot be sized (the first that is neither revolute
/// nor the supported linear actuator, `Problem::linear_actuator` as the one input, or
/// prescribed track, `Problem::prescribed_track`), or `None` when they can.
pub fn unsized_joint(problem: &Problem) -> Option<String> {
    first_unsized(problem).map(|(_, why)| why)
}

/// The first prescribed joint that cannot be sized, with its index and why.
fn first_unsized(problem: &Problem) -> Option<(usize, String)> {
    problem.joints.iter().enumerate().find_map(|(i, j)| {
        let why = match j.kind {
            JointType::Revolute => return None,
            JointType::Prismatic if !j.bodies.contains(&problem.ground().id) && j.is_input => {
                cylinder_refusal(problem, j)?
            }
            JointType::Prismatic => ground_track_refusal(problem, j)?,
            kind => prescribed_reason(&j.name, kind),
        };
        Some((i, why))
    })
}

/// Why a prescribed prismatic joint is not the one block on a ground guide the sizing takes,
/// or `None` when it is (`crate::actuator`; three to five precision positions, the problem's
/// range): the linear actuator, a prismatic **input** joint of the ground whose other body is
/// an actuator, the only input; or, without one, a prescribed track, a prismatic joint that
/// is no input joining the ground to a body of role "part" (its carriage). A second one, a
/// slider between two moving bodies, a block with a task, a linear actuator among several
/// inputs or prescribed strokes at four and five positions are refused.
fn ground_track_refusal(problem: &Problem, j: &super::Joint) -> Option<String> {
    let name = &j.name;
    let track = problem.ground_track_block().map(|(t, _)| t.id);
    let why = if track.is_some() && track != Some(j.id) {
        "only one prescribed prismatic joint of the ground (a linear actuator or a prescribed track) is sized"
    } else if !j.is_input && track != Some(j.id) {
        "a prescribed track is sized only as a prismatic joint joining the ground to a body of role \"part\" (its carriage)"
    } else if problem.linear_actuator().map(|a| a.id) != Some(j.id) && j.is_input {
        "only a linear actuator is sized: a prismatic input joining the ground to a body of role \"actuator\" (its block)"
    } else if j.is_input && problem.input_joints().len() > 1 {
        "a linear actuator is sized only as the problem's one input"
    } else if j.strokes.is_some() && problem.precision_positions > 3 {
        "prescribed strokes are sized at three precision positions only (at four and five the drive link from the link it pushes to the block's pin would be over-determined; leave `strokes` out and they are sized)"
    } else {
        return None;
    };
    Some(format!(
        "joint {name} is a prescribed prismatic joint: {why}"
    ))
}

/// Why a prescribed prismatic input between two moving bodies is not the pivoted cylinder
/// the sizing takes (`Problem::pivoted_cylinder`, `crate::cylinder`), or `None` when it is:
/// the problem's one input and its one prescribed prismatic joint, its barrel pinned to the
/// ground at a prescribed trunnion.
fn cylinder_refusal(problem: &Problem, j: &super::Joint) -> Option<String> {
    let why = if let Some(shape) = problem.cylinder_shape_refusal(j) {
        format!(
            "a prismatic input between two moving bodies is sized only as a pivoted cylinder (barrel and rod of role \"actuator\" or \"part\", the barrel pinned to the ground at a prescribed trunnion): {shape}"
        )
    } else if problem.input_joints().len() > 1 {
        "a pivoted cylinder is sized only as the problem's one input".to_string()
    } else if problem
        .joints
        .iter()
        .any(|o| o.id != j.id && o.kind == JointType::Prismatic)
    {
        "a pivoted cylinder is sized only as the problem's one prescribed prismatic joint"
            .to_string()
    } else {
        return None;
    };
    Some(format!(
        "joint {} is a prescribed prismatic joint: {why}",
        j.name
    ))
}

fn prescribed_reason(name: &str, kind: JointType) -> String {
    format!(
        "joint {name} is {}: only revolute and (synthesised) prismatic joints can be sized",
        kind_name(kind)
    )
}

/// `Ok` when every joint the problem can contain is one the sizing handles (revolute, and
/// prismatic joints the synthesis adds); else the error naming `file`, the field that
/// admits the unsupported joint, and why.
pub fn check_sizable(problem: &Problem, file: &str) -> Result<(), ProblemError> {
    let refuse = |field: String, message: String, help: &str| -> ProblemError {
        ErrorDetails {
            file: file.to_string(),
            location: None,
            span: 0..0,
            field,
            kind: ErrorKind::Unsupported,
            message,
            help: Some(help.to_string()),
        }
        .into()
    };
    if let Some((i, why)) = first_unsized(problem) {
        return Err(refuse(
            format!("joints[{i}].kind"),
            why,
            "`linksyn topologies` lists the topologies; to size them, make the joint revolute (an RP atlas adds sliders itself)",
        ));
    }
    if let Some(&kind) = problem
        .atlas
        .joint_types
        .iter()
        .find(|&&k| k != JointType::Revolute && k != JointType::Prismatic)
    {
        let field = if problem.atlas.name.is_some() {
            "atlas.name"
        } else {
            "atlas.joint_types"
        };
        return Err(refuse(
            field.to_string(),
            format!(
                "the atlas admits {} joints, which the decomposition and sizing cannot handle",
                kind_name(kind)
            ),
            "`linksyn topologies` lists those topologies; to size, use a revolute or revolute-prismatic atlas (e.g. name = \"RigidOneDofRP\" or joint_types = [\"revolute\", \"prismatic\"])",
        ));
    }
    Ok(())
}

fn kind_name(kind: JointType) -> &'static str {
    match kind {
        JointType::Revolute => "revolute",
        JointType::Prismatic => "prismatic",
        JointType::FlexibleHinge => "flexible-hinge",
        JointType::Clamped => "clamped",
    }
}
