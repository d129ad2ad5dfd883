//! What the dimensional synthesis can size today, checked before any work is done.
//!
//! The atlas and the number synthesis type joints as revolute or prismatic (the paper's joint
//! code 2), but the precision-position modules, the fitness, the motion analysis and the
//! drawings treat every joint as a pin. A prismatic joint sized as a revolute one is a wrong
//! answer that looks right, so until sliders are supported end to end (issue 16) `decompose`
//! and `synth` refuse such a problem with the reason; `atlas` and `topologies`, which only
//! enumerate, still accept it.

use linksyn_topology::JointType;

use super::error::{ErrorDetails, ErrorKind, ProblemError};
use super::model::Problem;

/// `Ok` when every joint the problem can contain is one the sizing handles (revolute); else
/// the error naming `file`, the field that admits the unsupported joint, and why.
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
            format!(
                "joint {} is {}: only revolute joints can be sized yet (a slider would be sized and drawn as a pin)",
                j.name,
                kind_name(j.kind)
            ),
            "`linksyn topologies` lists the topologies; to size them, make the joint revolute",
        ));
    }
    if let Some(&kind) = problem
        .atlas
        .joint_types
        .iter()
        .find(|&&k| k != JointType::Revolute)
    {
        let field = if problem.atlas.name.is_some() {
            "atlas.name"
        } else {
            "atlas.joint_types"
        };
        return Err(refuse(
            field.to_string(),
            format!(
                "the atlas admits {} joints, which the decomposition and sizing cannot handle yet (they would be sized and drawn as pins)",
                kind_name(kind)
            ),
            "`linksyn topologies` lists the topologies with sliders; to size, use a revolute-only atlas (e.g. name = \"RigidOneDofR\" or joint_types = [\"revolute\"])",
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
