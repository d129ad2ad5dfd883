//! The `results.json` contract (`linksyn.results/1`), as serde types.
//!
//! The contract (team document `shared/results-schema.md`) fixes the minimum fields; the
//! fields marked *extension* are additions allowed by it ("extend it only by adding
//! fields"). Anyone must be able to check a solution from this file and the problem file
//! alone, so every quantity is stated in problem units, at full double precision (serde
//! writes the shortest round-trip form), and never NaN or infinite.

mod defect;
mod forced;
mod limits;
mod sentence;
mod validate;

use serde::{Deserialize, Serialize};

pub use crate::decomposition::{Module, SocKind};
pub use defect::{Defect, InputAt};
pub use forced::Forced;
pub use limits::{
    ForcedAngle, ForcedOutside, ForcedShort, Limits, PivotRegion, PolygonOffset, RegionGrid,
};
use linksyn_topology::JointType;
pub use validate::{ResultsError, read, validate};

/// Schema identifier written in every file.
pub const SCHEMA: &str = "linksyn.results/1";

/// The schema identifier: written as [`SCHEMA`]; a file with another is not read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Schema;

impl Serialize for Schema {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(SCHEMA)
    }
}

impl<'de> Deserialize<'de> for Schema {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        if text == SCHEMA {
            Ok(Schema)
        } else {
            Err(serde::de::Error::custom(format!(
                "schema {text:?}: expected {SCHEMA:?}"
            )))
        }
    }
}

/// The whole file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Results {
    /// Always [`SCHEMA`].
    pub schema: Schema,
    /// The problem's name.
    pub problem: String,
    /// Number of precision positions.
    pub precision_positions: usize,
    /// L_min = C_H / 10.
    pub l_min: f64,
    /// Every occurrence of the number synthesis, best solutions first.
    pub alternatives: Vec<Alternative>,
    /// *Extension*: C_H, the diagonal of the bounding box of every node the problem defines.
    #[serde(default)]
    pub characteristic_length: f64,
    /// *Extension*: length unit.
    #[serde(default)]
    pub units: String,
    /// *Extension*: the seed of the run.
    #[serde(default)]
    pub seed: u64,
    /// *Extension*: whether every alternative was processed (false for a partial file
    /// left by an interrupted run).
    #[serde(default = "default_true")]
    pub complete: bool,
    /// *Extension*: SHA-256 of the problem file the results were made from (hex), so that
    /// `export` and `simulate` can refuse another problem's `--problem`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub problem_sha256: Option<String>,
}

fn default_true() -> bool {
    true
}

/// The three constraint terms, problem units (transmission: radians).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Violations {
    /// Σ over node pairs of a body of the shortfall below L_min.
    pub min_length: f64,
    /// Accumulated rotation outside the admissible interval (Fig. 8), radians.
    pub transmission: f64,
    /// Largest outer distance of a joint to the allowed polygon over the positions (for a
    /// floating joint, the larger of that and its distance outside its float disc).
    pub space: f64,
}

/// One alternative (an occurrence of the number synthesis).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Alternative {
    /// The occurrence id (as `linksyn topologies`).
    pub id: usize,
    /// Links, the ground included.
    pub links: usize,
    /// Kinematic pairs.
    pub joints: usize,
    /// Sized, not decomposable, or without a real solution.
    pub status: Status,
    /// Lower bounds of the violation terms that no choice of the variables goes below.
    pub bounds: Violations,
    /// Solutions, best first.
    pub solutions: Vec<Solution>,
    /// *Extension*: why the alternative has no solution, in words.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// *Extension*: the joints as pairs of link ids.
    #[serde(default)]
    pub edges: Vec<[u32; 2]>,
    /// *Extension*: the SOCs of the decomposition, in solving order.
    #[serde(default)]
    pub socs: Vec<SocSummary>,
    /// *Extension*: which joints force the bounds, in words.
    #[serde(default)]
    pub forced: Vec<Forced>,
    /// *Extension*: fitness evaluations spent sizing this alternative (no wall times in
    /// the file, so that equal seeds give byte-identical files).
    #[serde(default)]
    pub evaluations: usize,
    /// *Extension*: what limits the alternative (the forced part of each bound above zero
    /// and the smallest problem changes that lift it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<Limits>,
}

/// *Extension*: a SOC as reported.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SocSummary {
    /// Dyad, triad, …
    #[serde(rename = "type")]
    pub kind: SocKind,
    /// Link ids from A to B.
    pub links: Vec<u32>,
    /// Node names from A to B.
    pub nodes: Vec<String>,
    /// The precision-position module that solves it.
    pub module: Module,
}

/// A sized mechanism.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Solution {
    /// 1 for the best.
    pub rank: usize,
    /// F = F* + Q (eqs. 12–13).
    pub fitness: f64,
    /// F*: the summed link sizes.
    pub size: f64,
    /// The constraint terms.
    pub violations: Violations,
    /// Every link with its nodes.
    pub bodies: Vec<BodyOut>,
    /// Every node with its positions.
    pub nodes: Vec<NodeOut>,
    /// Every kinematic pair.
    pub joints: Vec<JointOut>,
    /// The driven joint.
    pub input: InputOut,
    /// *Extension* (several inputs): the further driven joints, in the problem's order,
    /// each with its angles at the precision positions like `input`'s; the motion analysis
    /// drives all inputs jointly (see [`Trajectories::further_inputs_deg`]). Absent with
    /// one input.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub further_inputs: Vec<InputOut>,
    /// *Extension*: the solution branch chosen in each SOC.
    #[serde(default)]
    pub branches: Vec<usize>,
    /// *Extension*: the design variables (name, value).
    #[serde(default)]
    pub variables: Vec<(String, f64)>,
    /// *Extension* (motion analysis): defects found when driving the input continuously;
    /// empty when none.
    #[serde(default)]
    pub defects: Vec<Defect>,
    /// *Extension*: the smallest transmission angle along the motion, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_transmission_deg: Option<f64>,
    /// *Extension*: where the smallest transmission angle occurs: the joint's node and the
    /// input angle (degrees from position 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_transmission_at: Option<TransmissionAt>,
    /// *Extension*: the watched transmission angles (the definition of q_T and of
    /// `min_transmission_deg`): at `joint`, between the lines to the two joints `through`
    /// that carry the loop's force on each of its links; `counted` is false for the angles
    /// of the input link, reported but not constrained.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub transmission_joints: Vec<WatchedOut>,
    /// *Extension*: the largest outer distance of any joint to the allowed space along the
    /// whole motion (not only at the precision positions).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub space_violation_continuous: Option<f64>,
    /// *Extension*: sampled continuous motion.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trajectories: Option<Trajectories>,
    /// *Extension* (function generation): the structural error of every output with a
    /// function y = f(x), along the whole range of x.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub function_errors: Vec<FunctionError>,
}

impl Solution {
    /// Index (in [`Solution::bodies`]) of the ground, if the solution has one.
    pub fn ground_index(&self) -> Option<usize> {
        self.bodies.iter().position(|b| b.role == Role::Ground)
    }

    /// The defects as the sentences of the file.
    pub fn defect_sentences(&self) -> Vec<String> {
        self.defects.iter().map(Defect::to_string).collect()
    }

    /// The ground body, if the solution has one.
    pub fn ground(&self) -> Option<&BodyOut> {
        self.ground_index().map(|i| &self.bodies[i])
    }
}

/// What became of an alternative.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Sized: it has solutions.
    Sized,
    /// No decomposition is solvable by the available modules.
    NotDecomposable,
    /// Decomposable, but no variable values gave a real solution.
    NoRealSolution,
}

impl Status {
    /// The contract's word.
    pub fn name(self) -> &'static str {
        match self {
            Status::Sized => "sized",
            Status::NotDecomposable => "not-decomposable",
            Status::NoRealSolution => "no-real-solution",
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.name())
    }
}

/// The role of a body of a solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// The frame.
    Ground,
    /// A body with a task (guided through positions).
    Guided,
    /// The actuator's body.
    Actuator,
    /// A body the problem prescribes without a task.
    Prescribed,
    /// A link the synthesis added.
    Synthesized,
}

impl Role {
    /// The contract's word.
    pub fn name(self) -> &'static str {
        match self {
            Role::Ground => "ground",
            Role::Guided => "guided",
            Role::Actuator => "actuator",
            Role::Prescribed => "prescribed",
            Role::Synthesized => "synthesized",
        }
    }
}

impl std::fmt::Display for Role {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.pad(self.name())
    }
}

/// The type of a kinematic pair of a solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointKind {
    /// A pin.
    Revolute,
    /// A slider.
    Prismatic,
    /// A compliant hinge.
    FlexibleHinge,
    /// A rigid connection.
    Clamped,
}

impl From<JointType> for JointKind {
    fn from(t: JointType) -> Self {
        match t {
            JointType::Revolute => JointKind::Revolute,
            JointType::Prismatic => JointKind::Prismatic,
            JointType::FlexibleHinge => JointKind::FlexibleHinge,
            JointType::Clamped => JointKind::Clamped,
        }
    }
}

/// A body of a solution.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BodyOut {
    /// Problem id, or a new id for synthesized links.
    pub id: u32,
    /// Ground, guided, actuator, prescribed part or synthesized link.
    pub role: Role,
    /// Name for prescribed bodies.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Names of all its nodes.
    pub nodes: Vec<String>,
    /// *Extension*: which task a `guided` body has, where the role alone does not tell:
    /// `"function"` for the output link of a function-generation task (its role stays
    /// `guided`: it is guided in rotation about its pivot, so readers of the role are
    /// unchanged). Absent on every other body.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub task: Option<BodyTask>,
}

/// *Extension*: the task of a body where its role does not tell it ([`BodyOut::task`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BodyTask {
    /// The output link of a function-generation task: its rotation about its grounded
    /// pivot is prescribed against the input's.
    Function,
}

/// A node of a solution.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NodeOut {
    /// Name (E4, P5, J1_5, N1).
    pub name: String,
    /// Absolute coordinates at each precision position.
    pub positions: Vec<[f64; 2]>,
}

/// A kinematic pair of a solution.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JointOut {
    /// The node where it sits.
    pub node: String,
    /// Revolute, prismatic, …
    pub kind: JointKind,
    /// The two links it connects.
    pub bodies: [u32; 2],
    /// *Extension* (a prismatic joint): the body the node is fixed in, which slides.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub block: Option<u32>,
    /// *Extension* (a prismatic joint): the body carrying the guide line.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guide: Option<u32>,
    /// *Extension* (a prismatic joint): the guide's unit direction at position 0; the node
    /// lies at every position on the guide's line through its position 0 with this
    /// direction turned with the guide, and block and guide keep their relative rotation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub direction: Option<[f64; 2]>,
    /// *Extension* (a prismatic joint): the block's length along the guide (L_min; the
    /// guide's counted length is the stroke range plus this), problem units.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub block_length: Option<f64>,
    /// *Extension* (a floating prescribed joint, `float_radius`): the prescribed location
    /// and the radius it may float within; its sized location is its node's. Its distance
    /// outside this disc counts in `violations.space`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub float: Option<FloatOut>,
}

/// Where a floating prescribed joint was asked to be.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FloatOut {
    /// The prescribed location (the problem file's `location`).
    pub location: [f64; 2],
    /// The radius within which it may float, problem units.
    pub radius: f64,
}

impl JointOut {
    /// A joint that is not a slider: kind and bodies only.
    pub fn pin(node: String, kind: JointKind, bodies: [u32; 2]) -> Self {
        JointOut {
            node,
            kind,
            bodies,
            block: None,
            guide: None,
            direction: None,
            block_length: None,
            float: None,
        }
    }
}

/// The driven joint and its angles.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InputOut {
    /// Node name of the input joint.
    pub joint: String,
    /// Rotation of the second body relative to the first, degrees, from position 0,
    /// unwrapped along the motion (zero for a linear actuator: its body does not turn).
    pub angles_deg: Vec<f64>,
    /// *Extension* (linear actuator, the input a prismatic joint): the stroke at each
    /// precision position, the actuator pin's travel along its guide from position 0,
    /// problem units.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub strokes: Vec<f64>,
}

/// *Extension*: a watched transmission angle (see [`Solution::transmission_joints`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WatchedOut {
    /// The joint's node name.
    pub joint: String,
    /// The node names of the joints carrying the loop's force on its two links.
    pub through: [String; 2],
    /// Counted in q_T and in the smallest transmission angle (not on the input link).
    pub counted: bool,
    /// *Extension* (at the pin of a slider's block on a ground guide): the unit normal of
    /// the guide, `[nx, ny]`, which is the line on the side whose `through` is the slider's
    /// node (the block carries the force across its guide; docs/prismatic.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guide_normal: Option<[f64; 2]>,
    /// *Extension* (at a pin where the lines on both sides run to sliders' nodes, a block
    /// pinned to another block): the two guides' unit normals in the order of `through`,
    /// each the line on its side; `guide_normal` is one of them (docs/prismatic.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guide_normals: Option<[[f64; 2]; 2]>,
}

/// *Extension*: where along the motion a transmission angle is smallest.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransmissionAt {
    /// The joint's node name.
    pub joint: String,
    /// Input angle, degrees from position 0 (zero for a linear actuator).
    pub input_deg: f64,
    /// *Extension* (linear actuator): the stroke there, problem units from position 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub input_stroke: Option<f64>,
}

/// *Extension*: the motion sampled between the precision positions.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trajectories {
    /// Input angle of each sample, degrees relative to position 0 (zero at every sample
    /// for a linear actuator: its body does not turn).
    pub input_deg: Vec<f64>,
    /// *Extension* (linear actuator, the input a prismatic joint): the stroke of each
    /// sample, the actuator pin's travel along its guide from position 0, problem units.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub input_strokes: Vec<f64>,
    /// *Extension* (several inputs): each further input's angle at each sample (in the
    /// order of [`Solution::further_inputs`]), degrees relative to position 0: between
    /// consecutive precision positions every input turns linearly, in step with the first.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub further_inputs_deg: Vec<Vec<f64>>,
    /// `positions[k][s]`: node `k` (in the order of [`Solution::nodes`]) at sample `s`.
    pub positions: Vec<Vec<[f64; 2]>>,
}

/// *Extension*: the structural error of a function generator's output along the whole
/// range of x: the mechanism driven from the first precision point down to the start and up
/// to the end of the range, the output link's rotation against the one f asks for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FunctionError {
    /// The output body's id.
    pub body: u32,
    /// Its name.
    pub name: String,
    /// f, as in the problem file.
    pub expression: String,
    /// The range of x.
    pub x_range: [f64; 2],
    /// The precision points (Chebyshev spacing).
    pub precision_x: Vec<f64>,
    /// The largest |generated − desired| output rotation over the samples, degrees.
    pub max_abs_error_deg: f64,
    /// The same in units of y (the output's rotation scaled to f's range).
    pub max_abs_error_y: f64,
    /// Whether the whole range was reached (false: the drive stopped at a dead point, and
    /// the samples end there).
    pub complete: bool,
    /// x at each sample, ascending.
    pub x: Vec<f64>,
    /// The input's rotation at each sample, degrees from position 0.
    pub input_deg: Vec<f64>,
    /// The output rotation f asks for, degrees from position 0.
    pub desired_deg: Vec<f64>,
    /// The output rotation the mechanism gives, degrees from position 0.
    pub generated_deg: Vec<f64>,
}
