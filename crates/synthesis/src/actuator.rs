//! The linear actuator of a problem in one occurrence: which nodes it moves and how.
//!
//! A linear actuator (`Problem::linear_actuator`) is a grounded cylinder: its block slides
//! on a ground guide through the prescribed location S_0 (the block's pin at the reference
//! position) along the direction u = e^{iγ}, γ prescribed (`direction_deg`) or a design
//! variable. The block does not turn, so its node S is at S_j = S_0 + s_j u, the strokes s_j
//! (s_0 = 0) being design variables: S is the analogue of a crank's pivot whose motion is
//! chosen rather than fixed. The block is pinned at S to one link (its rod end, the pin C
//! placed at S as every slider's block is drawn centred on its pin, docs/prismatic.md), so
//! once the strokes are chosen C's positions are known and the chain from a node of known
//! motion through an unknown pin to C is a dyad with a moving end, `DyadKnownEnds`:
//! `Z1 (e^{iα_j} − 1) + Z2 (e^{iβ_j} − 1) = δ_C^j − δ_P^j`, `Z1 + Z2 = C_0 − P_0`.
//!
//! The supported shape: the block carries exactly one joint besides S, a revolute pin to a
//! body other than the ground. Any other block (a pin to the ground, a second slider, a
//! ternary block) makes the occurrence not decomposable, with the reason.

use linksyn_kinematics::{Complex, cis};
use linksyn_topology::JointType;

use crate::catalogue::Track;
use crate::nodes::{NodeKind, NodeModel};
use crate::problem::Problem;

/// The one joint of `block` besides the slider's node `slider`, a revolute pin to a moving
/// link (its rod end), or why the block has none: the shape a linear actuator's block, a
/// prescribed track's carriage and a pivoted cylinder's rod (`crate::cylinder`) share.
pub(crate) fn rod_end(
    model: &NodeModel,
    ground: u32,
    block: u32,
    slider: usize,
) -> Result<usize, String> {
    let others: Vec<usize> = model
        .nodes_of(block)
        .iter()
        .copied()
        .filter(|&x| x != slider)
        .collect();
    let &[pin] = others.as_slice() else {
        return Err(format!(
            "carries {} joints besides the slider",
            others.len()
        ));
    };
    let node = &model.nodes[pin];
    match node.kind {
        NodeKind::Joint { kind, .. } if kind != JointType::Revolute => Err(format!(
            "is joined by the {} joint {}",
            kind.name(),
            node.name
        )),
        _ if node.is_on(ground) => Err(format!("is pinned to the ground at {}", node.name)),
        _ => Ok(pin),
    }
}

/// The linear actuator's nodes in one occurrence.
#[derive(Clone, Debug, PartialEq)]
pub struct Actuator {
    /// The prismatic joint's node S (index into the node model).
    pub slider: usize,
    /// The block's pin C, its rod end to the link it drives: at S at every position.
    pub pin: usize,
    /// The block's body id.
    pub block: u32,
    /// S_0, the prescribed location.
    pub origin: Complex,
    /// The guide's direction at the reference position, radians, when prescribed.
    pub direction: Option<f64>,
    /// The strokes at every precision position (the first 0), when prescribed (a timing):
    /// then they are no design variables (three positions only, `problem::check_sizable`).
    pub strokes: Option<Vec<f64>>,
    /// Whether the block is driven (the linear actuator, the problem's input), rather than
    /// moved by the mechanism (a prescribed track, `Problem::prescribed_track`).
    pub driven: bool,
}

impl Actuator {
    /// The actuator of `problem` in the occurrence of `model` (or its prescribed track:
    /// `Problem::ground_track_block`): `Ok(None)` without one, `Err(reason)` when its block is
    /// not the supported shape.
    pub fn of(problem: &Problem, model: &NodeModel) -> Result<Option<Actuator>, String> {
        let Some((joint, block)) = problem.ground_track_block() else {
            return Ok(None);
        };
        let what = if joint.is_input {
            "linear actuator"
        } else {
            "prescribed track"
        };
        let ground = problem.ground().id;
        let slider = model
            .index(&joint.name)
            .ok_or_else(|| format!("the {what} {} is not a joint of the occurrence", joint.name))?;
        let pin = rod_end(model, ground, block, slider).map_err(|why| {
            format!(
                "the block {block} of the {what} {} {why}: a block on a prescribed guide of the ground is sized only pinned at its rod end to one moving link",
                joint.name
            )
        })?;
        Ok(Some(Actuator {
            slider,
            pin,
            block,
            origin: Complex::new(joint.location[0], joint.location[1]),
            direction: joint.direction,
            strokes: joint.strokes.clone(),
            driven: joint.is_input,
        }))
    }

    /// Whether the strokes are known before any SOC, design variables (or prescribed), for a
    /// block `driven` or not at `positions` precision positions: a driven one's at three,
    /// where the rod from the link it pushes is then a dyad with a moving end. At four and
    /// five that dyad would be over-determined, so the rod's pin on that link is chosen
    /// instead and the strokes are found (`catalogue::actuators`, the module
    /// `actuator-rod`); and so they are for a prescribed track at any number of positions
    /// (the mechanism moves its block: its strokes are no free choice).
    pub fn strokes_known_first(driven: bool, positions: usize) -> bool {
        driven && positions == 3
    }

    /// [`Self::strokes_known_first`] for this block.
    pub fn strokes_first(&self, positions: usize) -> bool {
        Self::strokes_known_first(self.driven, positions)
    }

    /// The track: through S_0 along the guide direction `gamma`.
    pub fn track(&self, gamma: f64) -> Track {
        Track {
            origin: self.origin,
            direction: cis(gamma),
        }
    }

    /// S's (and C's) positions for the guide direction `gamma` and the strokes at
    /// positions 1 … n − 1.
    pub fn positions(&self, gamma: f64, strokes: &[f64]) -> Vec<Complex> {
        let u = cis(gamma);
        std::iter::once(self.origin)
            .chain(strokes.iter().map(|&s| self.origin + u * s))
            .collect()
    }
}
