//! One alternative: a decomposable occurrence with everything the later stages need, built
//! once and handed down by reference (sizing, motion, the results file).
//!
//! Before this type, every stage got the loose pair (problem, occurrence) and rebuilt the
//! node model, the variables, the initial state, the watched joints and the linkage for
//! itself. Now they are computed here, once per occurrence, and the rules that define them
//! (which joint drives, which joints the transmission angle watches) live in
//! [`linkage`] (`linkage::watched`).

mod function_error;
pub mod linkage;
mod solution;

use linksyn_kinematics::position::{Linkage, TransmissionJoint};

use crate::chain_solver::{ChainSolver, SizedMechanism, SolveError};
use crate::decomposition::{
    Decomposition, DecompositionOutcome, Variable, decompose_on, variables_of,
};
use crate::initial_state::InitialState;
use crate::motion::{MotionFindings, MotionInput, analyse_input};
use crate::nodes::{NodeKind, NodeModel};
use crate::number_synthesis::Occurrence;
use crate::problem::Problem;
use crate::sizing::fitness::{Evaluation, FitnessModel};
pub use function_error::FUNCTION_SAMPLES;
pub use solution::SizedSolution;

/// A decomposable occurrence of the number synthesis, ready to be sized and analysed.
#[derive(Clone, Debug)]
pub struct Alternative<'a> {
    /// The problem.
    pub problem: &'a Problem,
    /// The occurrence (topology with the prescribed parts placed).
    pub occurrence: &'a Occurrence,
    /// Its nodes (joints and guided points) and bodies.
    pub model: NodeModel,
    /// The chosen decomposition into SOCs.
    pub decomposition: Decomposition,
    /// The design variables with their bounds, SOC by SOC.
    pub variables: Vec<Variable>,
    /// The joints whose transmission angle is watched (q_T and the motion's minimum).
    pub watched: Vec<TransmissionJoint>,
    /// The mechanism as the position solver sees it (bodies, ground, input joint); `None`
    /// when it has no joint to drive.
    pub linkage: Option<Linkage>,
    /// What the problem fixes before any SOC is solved.
    pub initial: InitialState,
    solver: ChainSolver,
    fitness: FitnessModel,
}

impl<'a> Alternative<'a> {
    /// Decomposes `occurrence`; the alternative when a decomposition is feasible, else the
    /// outcome that says why none is. A prismatic joint decomposes only in the shape the
    /// slider modules size (a block on a ground guide pinned to a link of known motion),
    /// which every later stage takes (docs/prismatic.md).
    pub fn decompose(
        problem: &'a Problem,
        occurrence: &'a Occurrence,
    ) -> Result<Self, DecompositionOutcome> {
        let model = NodeModel::new(problem, occurrence);
        let mut outcome = decompose_on(problem, occurrence, &model);
        if let Some(why) = crate::problem::unsized_joint(problem) {
            outcome.best = None;
            outcome.reason = Some(why);
        }
        match outcome.best.take() {
            Some(d) => Ok(Self::new(problem, occurrence, model, d)),
            None => Err(outcome),
        }
    }

    /// The alternative of `occurrence` with a given decomposition (of that occurrence, on
    /// `model`).
    pub fn new(
        problem: &'a Problem,
        occurrence: &'a Occurrence,
        model: NodeModel,
        decomposition: Decomposition,
    ) -> Self {
        let variables = variables_of(problem, &decomposition);
        let initial = InitialState::new(problem, occurrence, &model);
        let linkage = linkage::linkage(problem, occurrence, &model, &decomposition);
        let watched = linkage::watched(problem, occurrence, &model, &decomposition);
        let solver = ChainSolver::new(
            occurrence,
            &model,
            &decomposition,
            &variables,
            &initial,
            problem.precision_positions,
        );
        let fitness = FitnessModel::new(problem, &model, &watched).with_guides_of(linkage.as_ref());
        Alternative {
            problem,
            occurrence,
            model,
            decomposition,
            variables,
            watched,
            linkage,
            initial,
            solver,
            fitness,
        }
    }

    /// The variables' bounds `(lower, upper)`, in their order.
    pub fn bounds(&self) -> Vec<(f64, f64)> {
        self.variables.iter().map(|v| (v.lower, v.upper)).collect()
    }

    /// The variables' names, in their order.
    pub fn variable_names(&self) -> Vec<String> {
        self.variables.iter().map(|v| v.name.clone()).collect()
    }

    /// Usable solution branches per SOC.
    pub fn branch_counts(&self) -> Vec<usize> {
        self.solver.branch_counts()
    }

    /// The nodes no variable can move (see [`ChainSolver::forced_nodes`]).
    pub fn forced_nodes(&self) -> Vec<bool> {
        self.solver.forced_nodes()
    }

    /// The compiled decomposition.
    pub fn solver(&self) -> &ChainSolver {
        &self.solver
    }

    /// The fitness model (its terms, for bounds).
    pub fn fitness(&self) -> &FitnessModel {
        &self.fitness
    }

    /// The mechanism for variable values `x` and one solution branch per SOC.
    pub fn solve(&self, x: &[f64], branches: &[usize]) -> Result<SizedMechanism, SolveError> {
        self.solver.solve(x, branches)
    }

    /// The fitness terms of a mechanism of this alternative.
    pub fn evaluate(&self, m: &SizedMechanism) -> Evaluation {
        self.fitness.evaluate(m)
    }

    /// The motion analysis input of a mechanism of this alternative (`None` without a
    /// linkage).
    pub fn motion_input(&self, m: &SizedMechanism) -> Option<MotionInput> {
        let linkage = linkage::with_guides(self.linkage.clone()?, &m.positions, &m.rotations);
        let rotation = |joint| crate::motion::joint_rotation(joint, &m.rotations);
        Some(MotionInput {
            input_rotation: crate::motion::input_values(&linkage, &m.positions, &m.rotations),
            coupled_rotation: linkage.coupled.iter().map(|c| rotation(c.joint)).collect(),
            linkage,
            positions: m.positions.clone(),
            watched: self
                .watched
                .iter()
                .map(|t| t.oriented(&m.positions))
                .collect(),
            delta: self.problem.sizing.delta,
            joints: (0..self.model.nodes.len())
                .filter(|&k| matches!(self.model.nodes[k].kind, NodeKind::Joint { .. }))
                .collect(),
            polygon: self.problem.allowed_space.clone(),
            floats: crate::sizing::fitness::floats_of(&self.model),
        })
    }

    /// Drives a mechanism of this alternative through its positions (`None` when it cannot
    /// be analysed: no input joint, or the position solver refused the linkage).
    pub fn drive(&self, m: &SizedMechanism) -> Option<MotionFindings> {
        analyse_input(&self.motion_input(m)?)
    }
}
