//! The whole job: number synthesis → decomposition → sizing for every occurrence, and the
//! `results.json` data of each alternative.
//!
//! Alternatives are processed independently (in parallel by the caller's rayon pool); each
//! one's result depends only on the problem, its occurrence and the run seed, so the file
//! is identical whatever the number of threads.

use rayon::prelude::*;

use crate::decomposition::{DecompositionOutcome, decompose, variables_of};
use crate::initial_graph::InitialGraph;
use crate::motion::{MotionFindings, input_joint};
use crate::nodes::{NodeKind, NodeModel};
use crate::number_synthesis::{Occurrence, SearchSettings, search};
use crate::problem::{BodyRole, Problem};
use crate::results::{
    Alternative, BodyOut, InputOut, JointOut, NodeOut, Results, SCHEMA, SocSummary, Solution,
    Violations,
};
use crate::results::{TransmissionAt, WatchedOut};
use crate::sizing::{AlternativeSizing, SizedSolution, size_alternative};
use linksyn_topology::atlas::AtlasError;

/// Status strings of the contract.
pub mod status {
    /// Sized: it has solutions.
    pub const SIZED: &str = "sized";
    /// No decomposition is solvable by the available modules.
    pub const NOT_DECOMPOSABLE: &str = "not-decomposable";
    /// Decomposable, but no variable values gave a real solution.
    pub const NO_REAL_SOLUTION: &str = "no-real-solution";
}

/// The occurrences of the problem's number synthesis.
pub fn occurrences(
    problem: &Problem,
    settings: &SearchSettings,
) -> Result<Vec<Occurrence>, AtlasError> {
    Ok(search(&InitialGraph::new(problem), settings)?.occurrences)
}

/// Decomposes and sizes one occurrence, giving its `results.json` entry.
pub fn process(problem: &Problem, occurrence: &Occurrence, seed: u64) -> Alternative {
    let outcome = decompose(problem, occurrence);
    let edges = occurrence.edges().iter().map(|&(a, b)| [a, b]).collect();
    let mut alt = Alternative {
        id: occurrence.id,
        links: occurrence.links(),
        joints: occurrence.joints(),
        status: status::NOT_DECOMPOSABLE.into(),
        bounds: Violations::default(),
        solutions: Vec::new(),
        reason: outcome.reason.clone(),
        edges,
        socs: Vec::new(),
        forced: Vec::new(),
        evaluations: 0,
    };
    let DecompositionOutcome {
        best: Some(decomposition),
        ..
    } = outcome
    else {
        return alt;
    };
    alt.socs = decomposition
        .socs
        .iter()
        .map(|s| SocSummary {
            kind: s.kind(),
            links: s.links.clone(),
            nodes: s.node_names.clone(),
            module: s.choice.module.name().into(),
        })
        .collect();
    let sizing: AlternativeSizing = size_alternative(problem, occurrence, &decomposition, seed);
    alt.evaluations = sizing.evaluations;
    alt.bounds = sizing.bounds;
    if sizing.solutions.is_empty() {
        alt.status = status::NO_REAL_SOLUTION.into();
        alt.reason = Some(format!(
            "no variable values within the bounds gave a real solution in {} evaluations",
            sizing.evaluations
        ));
        return alt;
    }
    alt.status = status::SIZED.into();
    alt.reason = None;
    let model = NodeModel::new(problem, occurrence);
    let names: Vec<String> = variables_of(problem, &decomposition)
        .into_iter()
        .map(|v| v.name)
        .collect();
    let watched = crate::motion::linkage(problem, occurrence, &model)
        .map(|l| crate::motion::watched_of(&l))
        .unwrap_or_default();
    // Sizing ranks defect-free solutions first: a defective one never ranks above them.
    alt.solutions = sizing
        .solutions
        .iter()
        .enumerate()
        .map(|(r, s)| {
            let mut out = solution_out(problem, occurrence, &model, s, r + 1, &names);
            out.transmission_joints = watched
                .iter()
                .map(|t| WatchedOut {
                    joint: out.nodes[t.node].name.clone(),
                    through: [
                        out.nodes[t.through.0].name.clone(),
                        out.nodes[t.through.1].name.clone(),
                    ],
                    counted: !t.on_input,
                })
                .collect();
            apply_motion(&mut out, s.motion.clone());
            out
        })
        .collect();
    alt.forced = forced_descriptions(&alt);
    alt
}

/// Writes the motion analysis into a solution.
fn apply_motion(s: &mut Solution, findings: Option<MotionFindings>) {
    match findings {
        Some(f) => {
            s.input.angles_deg = f.input_angles.iter().map(|a| a.to_degrees()).collect();
            s.defects = f.defects;
            s.min_transmission_deg = f.min_transmission_deg;
            s.min_transmission_at = f.min_transmission_at.map(|(input_deg, node)| TransmissionAt {
                joint: s.nodes[node].name.clone(),
                input_deg,
            });
            s.space_violation_continuous = Some(f.space_violation_continuous);
            s.trajectories = Some(f.trajectories);
        }
        None => s.defects = vec!["the motion could not be analysed (no input joint, or the position solver refused the linkage)".into()],
    }
}

/// Words for the bounds: which constraint is forced and by how much.
fn forced_descriptions(alt: &Alternative) -> Vec<String> {
    let mut out = Vec::new();
    let b = alt.bounds;
    if b.space > 0.0 {
        out.push(format!(
            "joints fixed by the precision positions lie up to {:.6} outside the allowed space",
            b.space
        ));
    }
    if b.min_length > 0.0 {
        out.push(format!(
            "nodes fixed by the precision positions are closer than L_min (shortfall {:.6})",
            b.min_length
        ));
    }
    if b.transmission > 0.0 {
        out.push(format!(
            "joints fixed by the precision positions invert a transmission angle ({:.6} rad)",
            b.transmission
        ));
    }
    out
}

/// The role of a body in the contract's words.
fn role(problem: &Problem, id: u32) -> (&'static str, Option<String>) {
    match problem.body(id) {
        None => ("synthesized", None),
        Some(b) => (
            match b.role {
                BodyRole::Ground => "ground",
                BodyRole::Guided(_) => "guided",
                BodyRole::Actuator { .. } => "actuator",
                BodyRole::Part => "prescribed",
            },
            Some(b.name.clone()),
        ),
    }
}

/// One solution as the contract describes it.
pub fn solution_out(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
    s: &SizedSolution,
    rank: usize,
    variable_names: &[String],
) -> Solution {
    let m = &s.mechanism;
    let bodies = model
        .bodies
        .iter()
        .map(|(id, nodes)| {
            let (role, name) = role(problem, *id);
            BodyOut {
                id: *id,
                role: role.into(),
                name,
                nodes: nodes.iter().map(|&i| model.nodes[i].name.clone()).collect(),
            }
        })
        .collect();
    let nodes = model
        .nodes
        .iter()
        .enumerate()
        .map(|(i, n)| NodeOut {
            name: n.name.clone(),
            positions: m.positions[i].iter().map(|c| [c.re, c.im]).collect(),
        })
        .collect();
    let joints = model
        .nodes
        .iter()
        .filter_map(|n| match &n.kind {
            NodeKind::Joint { bodies, kind, .. } => Some(JointOut {
                node: n.name.clone(),
                kind: kind.name().into(),
                bodies: *bodies,
            }),
            NodeKind::GuidedPoint { .. } => None,
        })
        .collect();
    Solution {
        rank,
        fitness: s.evaluation.fitness,
        size: s.evaluation.size,
        violations: s.evaluation.violations,
        bodies,
        nodes,
        joints,
        input: input_out(problem, occurrence, model, s),
        branches: s.branches.clone(),
        variables: variable_names
            .iter()
            .cloned()
            .zip(s.values.iter().copied())
            .collect(),
        defects: Vec::new(),
        min_transmission_deg: None,
        min_transmission_at: None,
        transmission_joints: Vec::new(),
        space_violation_continuous: None,
        trajectories: None,
    }
}

/// The input joint's angles: rotation of its second body relative to its first, degrees,
/// from position 0, unwrapped position by position (the smallest turn between consecutive
/// positions; the motion analysis refines this along the continuous motion).
fn input_out(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
    s: &SizedSolution,
) -> InputOut {
    let Some(joint) = input_joint(problem, occurrence, model) else {
        return InputOut {
            joint: String::new(),
            angles_deg: Vec::new(),
        };
    };
    let (va, vb) = (joint.body_a, joint.body_b);
    let rel: Vec<f64> = (0..problem.precision_positions)
        .map(|j| s.mechanism.rotations[vb][j] - s.mechanism.rotations[va][j])
        .collect();
    let mut angles = vec![0.0];
    for j in 1..rel.len() {
        let step = linksyn_kinematics::wrap(rel[j] - rel[j - 1]);
        angles.push(angles[j - 1] + step);
    }
    InputOut {
        joint: model.nodes[joint.node].name.clone(),
        angles_deg: angles.iter().map(|a| a.to_degrees()).collect(),
    }
}

/// Orders alternatives as the contract asks, best solutions first: sized ones by their
/// best solution, defect-free first, among those the ones whose smallest transmission
/// angle along the motion is at least δ (`delta_deg`), then by fitness; then the others by
/// id.
pub fn rank_alternatives(alts: &mut [Alternative], delta_deg: f64) {
    alts.sort_by(|a, b| {
        let key = |x: &Alternative| {
            x.solutions.first().map(|s| {
                let below = s.min_transmission_deg.is_some_and(|t| t < delta_deg);
                ((!s.defects.is_empty(), below), s.fitness)
            })
        };
        match (key(a), key(b)) {
            (Some(fa), Some(fb)) => {
                fa.0.cmp(&fb.0)
                    .then(fa.1.total_cmp(&fb.1))
                    .then(a.id.cmp(&b.id))
            }
            (Some(_), None) => std::cmp::Ordering::Less,
            (None, Some(_)) => std::cmp::Ordering::Greater,
            (None, None) => a.id.cmp(&b.id),
        }
    });
}

/// The results file for processed alternatives.
pub fn results(
    problem: &Problem,
    mut alternatives: Vec<Alternative>,
    seed: u64,
    complete: bool,
) -> Results {
    rank_alternatives(&mut alternatives, problem.sizing.delta.to_degrees());
    Results {
        schema: SCHEMA.into(),
        problem: problem.name.clone(),
        precision_positions: problem.precision_positions,
        l_min: problem.l_min(),
        alternatives,
        characteristic_length: problem.characteristic_length(),
        units: problem.units.clone(),
        seed,
        complete,
        problem_sha256: None,
    }
}

/// Processes every occurrence in parallel (on the current rayon pool), calling `done` as
/// each alternative finishes.
pub fn run(
    problem: &Problem,
    occurrences: &[Occurrence],
    seed: u64,
    done: impl Fn(&Alternative) + Sync,
) -> Results {
    let alternatives: Vec<Alternative> = occurrences
        .par_iter()
        .map(|o| {
            let a = process(problem, o, seed);
            done(&a);
            a
        })
        .collect();
    results(problem, alternatives, seed, true)
}
