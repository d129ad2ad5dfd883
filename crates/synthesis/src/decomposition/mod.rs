//! Decomposition of a topology into single open chains (section 4.1, steps D1 and D2).
//!
//! For every minimum cycle basis of the mechanism's graph, every order of its loops and
//! both orientations of each loop, the loops are processed in turn:
//!
//! 1. **Extension** (Fig. 6b): a loop passing through a guided body passes through its
//!    guided point, so the body's segment `J_in → J_out` becomes `J_in → N → J_out`.
//! 2. **Splitting** (Fig. 6c): the loop's nodes are classified as known (displacements
//!    known: guided points, ground nodes, nodes solved by earlier SOCs) or unknown; the
//!    loop is cut at known nodes, starting from its first known node in the orientation,
//!    and every stretch with unknown nodes is a SOC.
//! 3. **Solvability** (D2): each SOC in turn must match a module of [`soc::choose_module`]
//!    given what earlier SOCs made known (node positions and motions, link rotations);
//!    solving it makes its nodes and link rotations known, passing motion on.
//!
//! Rigidity bookkeeping makes the result honest: every SOC segment is a link vector that
//! the equations enforce. A segment between two nodes already determined, on a link whose
//! enforced vectors do not yet connect them, is a rigidity condition no SOC imposes: the
//! decomposition is over-constrained there and is rejected. At the end, every node must be
//! known and every link's nodes connected by enforced vectors; otherwise the sizing would
//! not determine the mechanism.
//!
//! **Choice** among the feasible decompositions: the most motion constraints solved (the
//! paper's rule; here, prescribed motion data entering SOC equations as known data), then
//! fewer GA variables, then fewer solution combinations, then the first in enumeration
//! order (bases, then loop orders, then orientations, all deterministic).
//!
//! Where the paper is silent: the ground's own segments are never SOC parts (every ground
//! node is known in displacement, so the loop is always cut there); a SOC node whose
//! position the problem prescribes but whose motion is unknown is not supported by any
//! module and makes the decomposition fail with that reason.

pub mod soc;
pub mod variables;

use std::collections::BTreeSet;

use linksyn_topology::LinkType;
use linksyn_topology::cycles::{Cycle, minimum_cycle_bases};

use crate::nodes::{NodeKind, NodeModel};
use crate::number_synthesis::Occurrence;
use crate::problem::{BodyRole, Problem};
pub use soc::{Module, ModuleChoice, Soc, SocKind, SocShape, choose_module};
pub use variables::{Variable, VariableKind, variables_of};

/// At most this many minimum cycle bases are explored per topology (documented cap; the
/// eight- and ten-link flap-tab topologies have at most a handful).
pub const MAX_BASES: usize = 64;

/// A feasible decomposition: loops and SOCs in solving order.
#[derive(Clone, Debug)]
pub struct Decomposition {
    /// The loops, as link ids in traversal order (after orientation), in processing order.
    pub loops: Vec<Vec<u32>>,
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
}

/// The outcome of decomposing one occurrence.
#[derive(Clone, Debug)]
pub struct DecompositionOutcome {
    /// The best decomposition, if any is feasible.
    pub best: Option<Decomposition>,
    /// Why none is, when none is (the failure of the attempt that got furthest).
    pub reason: Option<String>,
    /// Decompositions tried (basis × loop order × orientations).
    pub tried: usize,
    /// Of which feasible.
    pub feasible: usize,
    /// Minimum cycle bases found.
    pub bases: usize,
}

/// What is known during the solvability simulation.
#[derive(Clone)]
struct Knowledge {
    /// Displacements at every position known.
    motion: Vec<bool>,
    /// Position at the reference known.
    position: Vec<bool>,
    /// Rotation at every position known, per vertex of the occurrence.
    rotation: Vec<bool>,
    /// Per vertex: component label of each node of that body under enforced vectors.
    component: Vec<Vec<(usize, usize)>>,
}

impl Knowledge {
    fn comp(&self, body: usize, node: usize) -> usize {
        self.component[body]
            .iter()
            .find(|(n, _)| *n == node)
            .map(|(_, c)| *c)
            .expect("node of body")
    }
    fn connected(&self, body: usize, a: usize, b: usize) -> bool {
        self.comp(body, a) == self.comp(body, b)
    }
    fn join(&mut self, body: usize, a: usize, b: usize) {
        let (ca, cb) = (self.comp(body, a), self.comp(body, b));
        for (_, c) in self.component[body].iter_mut() {
            if *c == cb {
                *c = ca;
            }
        }
    }
}

/// The fixed data of one occurrence for the simulation.
struct Topology<'a> {
    problem: &'a Problem,
    occurrence: &'a Occurrence,
    model: &'a NodeModel,
    /// Node index of the joint between vertices u and v.
    joint: Vec<Vec<Option<usize>>>,
    /// Guided point of each vertex, if it is a guided body.
    guided_point: Vec<Option<usize>>,
    ground: usize,
    positions: usize,
}

/// A failure while simulating one decomposition, with how far it got.
struct Failure {
    socs_solved: usize,
    reason: String,
}

impl<'a> Topology<'a> {
    fn new(problem: &'a Problem, occurrence: &'a Occurrence, model: &'a NodeModel) -> Self {
        let n = occurrence.links();
        let mut joint = vec![vec![None; n]; n];
        let mut guided_point = vec![None; n];
        for (i, node) in model.nodes.iter().enumerate() {
            match &node.kind {
                NodeKind::Joint { bodies, .. } => {
                    let (u, v) = (
                        occurrence.vertex(bodies[0]).expect("body"),
                        occurrence.vertex(bodies[1]).expect("body"),
                    );
                    joint[u][v] = Some(i);
                    joint[v][u] = Some(i);
                }
                NodeKind::GuidedPoint { body } => {
                    guided_point[occurrence.vertex(*body).expect("body")] = Some(i)
                }
            }
        }
        let ground = (0..n)
            .find(|&v| occurrence.matrix.link(v) == LinkType::Ground)
            .expect("ground");
        Topology {
            problem,
            occurrence,
            model,
            joint,
            guided_point,
            ground,
            positions: problem.precision_positions,
        }
    }

    fn body_role(&self, v: usize) -> Option<&BodyRole> {
        self.problem
            .body(self.occurrence.link_ids[v])
            .map(|b| &b.role)
    }

    /// The state before any SOC: prescribed data only.
    fn initial_knowledge(&self) -> Knowledge {
        let nn = self.model.nodes.len();
        let nv = self.occurrence.links();
        let mut k = Knowledge {
            motion: vec![false; nn],
            position: vec![false; nn],
            rotation: vec![false; nv],
            component: Vec::with_capacity(nv),
        };
        for v in 0..nv {
            k.rotation[v] = match self.body_role(v) {
                Some(BodyRole::Ground) => true,
                Some(BodyRole::Guided(t)) => t.rotations.is_some(),
                Some(BodyRole::Actuator { rotations }) => rotations.is_some(),
                _ => false,
            };
        }
        for (i, node) in self.model.nodes.iter().enumerate() {
            k.position[i] = node.reference.is_some();
            let on_ground = node.is_on(self.occurrence.link_ids[self.ground]);
            let on_rbg = match &node.kind {
                NodeKind::GuidedPoint { .. } => true,
                NodeKind::Joint { bodies, .. } => bodies.iter().any(|&b| {
                    let v = self.occurrence.vertex(b).expect("body");
                    k.rotation[v] && matches!(self.body_role(v), Some(BodyRole::Guided(_)))
                }),
            };
            k.motion[i] = on_ground || (on_rbg && node.reference.is_some());
        }
        for v in 0..nv {
            let nodes = self.model.nodes_of(self.occurrence.link_ids[v]);
            // Ground nodes are mutually rigid by definition; prescribed nodes of a body
            // with prescribed motion are consistent by the data.
            let fixed_together = v == self.ground || k.rotation[v];
            let comps = nodes
                .iter()
                .map(|&i| {
                    let together =
                        fixed_together && k.motion[i] && (v == self.ground || k.position[i]);
                    (i, if together { usize::MAX } else { i })
                })
                .collect();
            k.component.push(comps);
        }
        k
    }

    /// The node sequence of a loop (a cycle of vertices), extended through guided points:
    /// pairs `(node, link)` where `link` carries the segment from this node to the next.
    /// Entering vertex v from the previous one at their joint, the segment runs along v to
    /// v's guided point (if v is a guided body) and on to the joint with the next vertex.
    fn loop_nodes(&self, cycle: &[usize]) -> Vec<(usize, usize)> {
        let k = cycle.len();
        let mut out = Vec::new();
        for i in 0..k {
            let (prev, cur) = (cycle[(i + k - 1) % k], cycle[i]);
            let entry = self.joint[prev][cur].expect("loop edges are joints");
            out.push((entry, cur));
            if let Some(g) = self.guided_point[cur] {
                out.push((g, cur));
            }
        }
        out
    }

    /// Simulates one decomposition: loops in the given order and orientations.
    fn simulate(&self, loops: &[Vec<usize>]) -> Result<Decomposition, Failure> {
        let mut k = self.initial_knowledge();
        let mut socs: Vec<Soc> = Vec::new();
        for cycle in loops {
            let seq = self.loop_nodes(cycle);
            let len = seq.len();
            let Some(start) = (0..len).find(|&i| k.motion[seq[i].0]) else {
                return Err(Failure {
                    socs_solved: socs.len(),
                    reason: format!("loop {} has no known node", self.names(cycle)),
                });
            };
            // Walk from the first known node; cut at known nodes.
            let mut i = 0;
            while i < len {
                let mut j = i + 1;
                while j < len && !k.motion[seq[(start + j) % len].0] {
                    j += 1;
                }
                // The stretch from seq[a] to the next known node, unknown nodes between.
                let nodes: Vec<usize> = (i..=j).map(|t| seq[(start + t) % len].0).collect();
                let links: Vec<usize> = (i..j).map(|t| seq[(start + t) % len].1).collect();
                i = j;
                if links.iter().all(|&l| l == self.ground) {
                    continue;
                }
                if nodes.len() == 2 {
                    // Two known nodes on one link: enforced already, or over-constrained.
                    let l = links[0];
                    if !k.connected(l, nodes[0], nodes[1]) {
                        return Err(Failure {
                            socs_solved: socs.len(),
                            reason: format!(
                                "over-constrained: nodes {} and {} of link {} are both determined by other chains, so the link's rigidity between them is not imposed",
                                self.model.nodes[nodes[0]].name,
                                self.model.nodes[nodes[1]].name,
                                self.occurrence.link_ids[l]
                            ),
                        });
                    }
                    continue;
                }
                socs.push(
                    self.solve_soc(&mut k, nodes, links)
                        .map_err(|reason| Failure {
                            socs_solved: socs.len(),
                            reason,
                        })?,
                );
            }
        }
        // Completeness: every node known, every link spanned by enforced vectors.
        if let Some(i) = (0..self.model.nodes.len()).find(|&i| !(k.motion[i] && k.position[i])) {
            return Err(Failure {
                socs_solved: socs.len(),
                reason: format!(
                    "node {} is not determined by the chains",
                    self.model.nodes[i].name
                ),
            });
        }
        for v in 0..self.occurrence.links() {
            let c: BTreeSet<usize> = k.component[v].iter().map(|(_, c)| *c).collect();
            if c.len() > 1 {
                return Err(Failure {
                    socs_solved: socs.len(),
                    reason: format!(
                        "link {} is not rigid in the chains: its nodes are determined separately",
                        self.occurrence.link_ids[v]
                    ),
                });
            }
        }
        let motion_constraints = socs.iter().map(|s| s.motion_constraints).sum();
        let combinations = socs.iter().map(|s| s.choice.usable).product();
        let tabulated_combinations = socs.iter().map(|s| s.choice.multiplicity).product();
        Ok(Decomposition {
            loops: loops
                .iter()
                .map(|c| c.iter().map(|&v| self.occurrence.link_ids[v]).collect())
                .collect(),
            socs,
            motion_constraints,
            combinations,
            tabulated_combinations,
        })
    }

    /// Checks one SOC and applies its effect on the knowledge.
    fn solve_soc(
        &self,
        k: &mut Knowledge,
        mut nodes: Vec<usize>,
        mut links: Vec<usize>,
    ) -> Result<Soc, String> {
        let m = links.len();
        // A new ground pivot (position unknown) is always the B end: reverse if needed.
        if !k.position[nodes[0]] && k.position[nodes[m]] {
            nodes.reverse();
            links.reverse();
        }
        let (a, b) = (nodes[0], nodes[m]);
        if let Some(&x) = nodes[1..m].iter().find(|&&x| k.position[x]) {
            return Err(format!(
                "no module for a chain through node {}, whose position is prescribed but whose motion is not",
                self.model.nodes[x].name
            ));
        }
        if !k.position[a] {
            return Err(format!(
                "no module for a chain between two new ground pivots ({} and {})",
                self.model.nodes[a].name, self.model.nodes[b].name
            ));
        }
        let closure = k.position[b];
        let mut shape = SocShape {
            positions: self.positions,
            links: m,
            closure,
            ends_at_new_pivot: !closure,
            unknown_rotation: links.iter().map(|&l| !k.rotation[l]).collect(),
        };
        // The dyad modules expect the unknown rotation on the A side when both ends are
        // known; the equations are symmetric, so reverse to match.
        if closure && m == 2 && shape.unknown_rotation == [false, true] {
            nodes.reverse();
            links.reverse();
            shape.unknown_rotation.reverse();
        }
        let choice = choose_module(&shape).ok_or_else(|| {
            format!(
                "no module solves the {} {} at {} positions ({}; {} link(s) with unknown rotation)",
                match m {
                    2 => "dyad".to_string(),
                    3 => "triad".to_string(),
                    _ => format!("{m}-link chain"),
                },
                self.names_nodes(&nodes),
                self.positions,
                if closure {
                    "both end positions known"
                } else {
                    "ending at a new pivot"
                },
                shape.unknown_rotation.iter().filter(|&&u| u).count()
            )
        })?;
        let np = self.positions - 1;
        let mut motion_constraints = 0;
        for &end in &[nodes[0], nodes[m]] {
            if matches!(self.model.nodes[end].kind, NodeKind::GuidedPoint { .. }) {
                motion_constraints += np;
            }
        }
        for &l in &links {
            if let Some(BodyRole::Guided(t)) = self.body_role(l)
                && t.rotations.is_some()
            {
                motion_constraints += np;
            }
        }
        // Effects: what the module makes known (every node and link rotation of the SOC),
        // segments enforced.
        let known = choice.module.implementation().makes_known();
        for &x in &nodes {
            k.motion[x] |= known.nodes;
            k.position[x] |= known.nodes;
        }
        for (t, &l) in links.iter().enumerate() {
            k.rotation[l] |= known.rotations;
            k.join(l, nodes[t], nodes[t + 1]);
        }
        Ok(Soc {
            links: links.iter().map(|&l| self.occurrence.link_ids[l]).collect(),
            node_names: nodes
                .iter()
                .map(|&x| self.model.nodes[x].name.clone())
                .collect(),
            nodes,
            shape,
            choice,
            motion_constraints,
        })
    }

    fn names(&self, cycle: &[usize]) -> String {
        cycle
            .iter()
            .map(|&v| self.occurrence.link_ids[v].to_string())
            .collect::<Vec<_>>()
            .join("-")
    }

    fn names_nodes(&self, nodes: &[usize]) -> String {
        nodes
            .iter()
            .map(|&x| self.model.nodes[x].name.as_str())
            .collect::<Vec<_>>()
            .join(" → ")
    }
}

/// All permutations of `0..n` in lexicographic order.
fn permutations(n: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut p: Vec<usize> = (0..n).collect();
    loop {
        out.push(p.clone());
        let Some(i) = (0..n.saturating_sub(1)).rev().find(|&i| p[i] < p[i + 1]) else {
            return out;
        };
        let j = (i + 1..n).rev().find(|&j| p[j] > p[i]).expect("exists");
        p.swap(i, j);
        p[i + 1..].reverse();
    }
}

/// Decomposes one occurrence: tries every basis, loop order and orientation, and keeps the
/// best feasible decomposition (see the module docs).
pub fn decompose(problem: &Problem, occurrence: &Occurrence) -> DecompositionOutcome {
    decompose_on(problem, occurrence, &NodeModel::new(problem, occurrence))
}

/// [`decompose`] on the occurrence's node model, already built.
pub fn decompose_on(
    problem: &Problem,
    occurrence: &Occurrence,
    model: &NodeModel,
) -> DecompositionOutcome {
    let topo = Topology::new(problem, occurrence, model);
    let bases = minimum_cycle_bases(occurrence.matrix.rows(), MAX_BASES);
    let mut outcome = DecompositionOutcome {
        best: None,
        reason: None,
        tried: 0,
        feasible: 0,
        bases: bases.len(),
    };
    let mut furthest: Option<Failure> = None;
    let better = |a: &Decomposition, b: &Decomposition| {
        let vars = |d: &Decomposition| variables_of(problem, d).len();
        (
            a.motion_constraints,
            std::cmp::Reverse(vars(a)),
            std::cmp::Reverse(a.combinations),
        ) > (
            b.motion_constraints,
            std::cmp::Reverse(vars(b)),
            std::cmp::Reverse(b.combinations),
        )
    };
    for basis in &bases {
        let cycles: Vec<&Cycle> = basis.iter().collect();
        let l = cycles.len();
        for order in permutations(l) {
            for orientation in 0u32..(1 << l) {
                outcome.tried += 1;
                let loops: Vec<Vec<usize>> = order
                    .iter()
                    .enumerate()
                    .map(|(pos, &ci)| {
                        let mut c = cycles[ci].vertices.clone();
                        if orientation & (1 << pos) != 0 {
                            c.reverse();
                        }
                        c
                    })
                    .collect();
                match topo.simulate(&loops) {
                    Ok(d) => {
                        outcome.feasible += 1;
                        if outcome.best.as_ref().is_none_or(|b| better(&d, b)) {
                            outcome.best = Some(d);
                        }
                    }
                    Err(f) => {
                        if furthest
                            .as_ref()
                            .is_none_or(|g| f.socs_solved > g.socs_solved)
                        {
                            furthest = Some(f);
                        }
                    }
                }
            }
        }
    }
    if outcome.best.is_none() {
        outcome.reason = Some(match furthest {
            Some(f) => format!(
                "no decomposition of the {} tried is solvable; the furthest one stopped: {}",
                outcome.tried, f.reason
            ),
            None => "the graph has no loops".to_string(),
        });
    }
    outcome
}
