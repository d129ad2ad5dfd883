//! Decomposition of a topology into single open chains (section 4.1, steps D1 and D2).
//!
//! Step D2 asks for "an order of the single-open chains solvable by the available SOC
//! solvers". linksyn searches every such order ([`search`]): starting from the prescribed
//! data, it repeatedly takes a *chain* — a path through nodes of unknown motion between two
//! nodes of known motion, one link per segment — that a module of [`soc::choose_module`]
//! solves given what earlier SOCs made known (node positions and motions, link rotations),
//! marks its nodes and link rotations known, and goes on, backtracking over every choice.
//! Every stretch of every loop of the graph (the paper's loop-per-loop procedure over
//! minimum cycle bases, Fig. 6, with loops extended through guided points) is such a
//! chain, so every decomposition that procedure finds is found here, and so are those that
//! need a loop outside the minimum bases or chains of different loops interleaved.
//!
//! Rigidity bookkeeping makes the result honest: every SOC segment is a link vector that
//! the equations enforce. Two nodes of a link both determined by other chains, without
//! enforced vectors joining them, are a rigidity condition no SOC imposes: that order is
//! over-constrained there and is abandoned. A decomposition is feasible when every node is
//! known and every link's nodes are connected by enforced vectors, so the sizing
//! determines the whole mechanism.
//!
//! **Rigid links** ([`rigid`]): where no order of chains finishes, the search is run again
//! with one more kind of step, a link whose three nodes are undetermined and each on a body
//! of prescribed motion, solved by the numeric module (`catalogue::rigid`, every real root
//! found a branch) and reported as two SOCs. Closed-form decompositions are kept wherever
//! one exists ([`decompose_on`]).
//!
//! **Choice** among the feasible decompositions: the most motion constraints solved (the
//! paper's rule; here, prescribed motion data entering SOC equations as known data), then
//! fewer GA variables, then fewer solution combinations, then the first in enumeration
//! order (deterministic, see [`search`]).
//!
//! Prismatic joints: a slider keeps its two links' relative rotation (the bookkeeping knows
//! it); the slider modules size a block on a ground guide pinned to a link of known motion,
//! and a block on a link of known motion in the guide of a link pinned to a new ground
//! pivot (the inverted slider-crank);
//! a topology with any other slider is not decomposable, with that reason (see
//! `knowledge`), rather than sized as if its slider were a pin.
//!
//! Where the paper is silent: the ground's own segments are never SOC parts (every ground
//! node is known in displacement); a SOC node whose position the problem prescribes but
//! whose motion is unknown is not supported by any module and makes that chain fail with
//! that reason. A rejected occurrence's reason names the nodes that the furthest order
//! leaves undetermined and why every chain into them fails (over-determined: more
//! equations than unknowns; or a freedom no module chooses).

mod knowledge;
mod remainder;
pub mod rigid;
pub mod search;
pub mod soc;
pub mod successive;
pub mod variables;

use crate::actuator::Actuator;
use crate::nodes::NodeModel;
use crate::number_synthesis::Occurrence;
use crate::problem::Problem;
use knowledge::Topology;
pub use rigid::RigidPart;
use search::OrderSearch;
pub use soc::{Module, ModuleChoice, Soc, SocKind, SocShape, choose_module};
pub use successive::successive_order;
pub use variables::{Variable, VariableKind, variables_of};

/// A feasible decomposition: SOCs in solving order.
#[derive(Clone, Debug)]
pub struct Decomposition {
    /// The SOCs in solving order.
    pub socs: Vec<Soc>,
    /// Prescribed motion data solved (sum over SOCs).
    pub motion_constraints: usize,
    /// Number of solution-branch combinations that can give mechanisms (product of the
    /// usable branches). The paper counts trivial roots too (its eq. (5) eight-bar: "12
    /// problems"); linksyn skips branches that never give a mechanism.
    pub combinations: usize,
    /// The same count with trivial roots included (product of tabulated multiplicities).
    pub tabulated_combinations: usize,
    /// With a linear actuator: the first SOC that takes its pin (whose positions its
    /// stroke variables set; `crate::actuator`).
    pub actuator_soc: Option<usize>,
}

/// The outcome of decomposing one occurrence.
#[derive(Clone, Debug)]
pub struct DecompositionOutcome {
    /// The best decomposition, if any is feasible.
    pub best: Option<Decomposition>,
    /// Why none is, when none is: what the furthest order leaves undetermined and why.
    pub reason: Option<String>,
    /// States of knowledge the order search visited.
    pub states: usize,
    /// Feasible solving orders (sequences of SOCs; saturates at `u64::MAX`).
    pub orders: u64,
}

/// Decomposes one occurrence: searches every solving order and keeps the best feasible
/// decomposition (see the module docs).
pub fn decompose(problem: &Problem, occurrence: &Occurrence) -> DecompositionOutcome {
    decompose_on(problem, occurrence, &NodeModel::new(problem, occurrence))
}

/// [`decompose`] on the occurrence's node model, already built: the closed-form modules
/// first; only when no order of them finishes, the numeric module for rigid links too (a
/// closed-form decomposition is exact and needs no root-finding, so it is kept wherever
/// one exists; the choice rules then apply among the orders of the search that succeeds).
pub fn decompose_on(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
) -> DecompositionOutcome {
    let closed = decompose_with(problem, occurrence, model, false);
    if closed.best.is_some() {
        return closed;
    }
    let numeric = decompose_with(problem, occurrence, model, true);
    DecompositionOutcome {
        states: closed.states + numeric.states,
        ..numeric
    }
}

/// The order search with the closed-form modules only (`numeric` false) or with the
/// numeric module for rigid links too.
pub fn decompose_with(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
    numeric: bool,
) -> DecompositionOutcome {
    let actuator = match Actuator::of(problem, model)
        .and_then(|a| crate::cylinder::Cylinder::of(problem, model).map(|_| a))
    {
        Ok(a) => a,
        Err(reason) => {
            return DecompositionOutcome {
                best: None,
                reason: Some(reason),
                states: 0,
                orders: 0,
            };
        }
    };
    let mut topo = Topology::new(problem, occurrence, model);
    if numeric {
        topo = topo.with_numeric();
    }
    let mut search = OrderSearch::new(&topo);
    let plan = search.best(&topo.initial_knowledge(), &mut Vec::new());
    let states = search.states();
    let Some(plan) = plan else {
        let sliders = topo.slider_names();
        let reason = match &search.furthest {
            // The equation counts of a stuck state take every joint for a pin: not told.
            _ if !sliders.is_empty() => format!(
                "no order of chains determines it with its prismatic joint(s) {}: the slider modules take only a block on a ground guide pinned to a link of known motion, or a block on a link of known motion in the guide of a link pinned to a new ground pivot (and a linear actuator's block pinned to a link a dyad reaches; at four and five positions, that dyad's first link of known motion)",
                sliders.join(", ")
            ),
            Some(stuck) => stuck.reason(topo.model.nodes.len(), topo.positions),
            None => "no order of chains solves it".to_string(),
        };
        return DecompositionOutcome {
            best: None,
            reason: Some(reason),
            states,
            orders: 0,
        };
    };
    let socs = plan.socs;
    let actuator_soc = actuator.and_then(|a| socs.iter().position(|s| s.nodes.contains(&a.pin)));
    DecompositionOutcome {
        best: Some(Decomposition {
            actuator_soc,
            motion_constraints: socs.iter().map(|s| s.motion_constraints).sum(),
            combinations: socs.iter().map(|s| s.choice.usable).product(),
            tabulated_combinations: socs.iter().map(|s| s.choice.multiplicity).product(),
            socs,
        }),
        reason: None,
        states,
        orders: plan.orders,
    }
}

impl Decomposition {
    /// Whether it uses the numeric module for rigid links.
    pub fn is_numeric(&self) -> bool {
        self.socs.iter().any(|s| s.rigid.is_some())
    }

    /// The block of the prismatic joint at `node` (its link id): the link through which
    /// the SOC that places the node reaches it, the body the node is a point of (a block on
    /// a ground guide, or the inverted slider-crank's link of known motion,
    /// `catalogue::guide_pivots`); `None` when no SOC places it after a link.
    pub fn slider_block(&self, node: usize) -> Option<u32> {
        self.socs.iter().find_map(|s| {
            let t = s.nodes.iter().position(|&x| x == node)?;
            t.checked_sub(1).map(|t| s.links[t])
        })
    }
}
