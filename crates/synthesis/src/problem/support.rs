//! What the dimensional synthesis can size today, checked before any work is done.
//!
//! The atlas and the number synthesis type joints as revolute or prismatic (the paper's joint
//! code 2). A prismatic joint the synthesis types is sized end to end in the shape the slider
//! modules take (a block on a ground guide pinned to a link of known motion; any other slider
//! leaves its occurrence not decomposable, with the reason: docs/prismatic.md). A joint the
//! problem **prescribes** as prismatic (a linear actuator, a prescribed track) is not sized
//! yet: its stroke input and prescribed guide are not in the modules, so `decompose` and
//! `synth` refuse it with the reason, and on every other path into the library
//! (`Alternative::decompose`) its occurrences are left unsized with [`unsized_joint`].
//! Flexible hinges and clamped joints are refused the same way. `atlas` and `topologies`,
//! which only enumerate, accept them all.

use linksyn_topology::JointType;

use super::error::{ErrorDetails, ErrorKind, ProblemError};
use super::model::Problem;

/// Why the problem's prescribed joints cannot be sized (the first that is not revolute), or
/// `None` when they can.
pub fn unsized_joint(problem: &Problem) -> Option<String> {
    problem
        .joints
        .iter()
        .find(|j| j.kind != JointType::Revolute)
        .map(|j| prescribed_reason(&j.name, j.kind))
}

fn prescribed_reason(name: &str, kind: JointType) -> String {
    match kind {
        JointType::Prismatic => format!(
            "joint {name} is a prescribed prismatic joint: only sliders the synthesis adds (a block on a ground guide) are sized yet, not a prescribed slider or linear actuator"
        ),
        _ => format!(
            "joint {name} is {}: only revolute and (synthesised) prismatic joints can be sized",
            kind_name(kind)
        ),
    }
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
    if let Some((i, j)) = problem
        .joints
        .iter()
        .enumerate()
        .find(|(_, j)| j.kind != JointType::Revolute)
    {
        return Err(refuse(
            format!("joints[{i}].kind"),
            prescribed_reason(&j.name, j.kind),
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
