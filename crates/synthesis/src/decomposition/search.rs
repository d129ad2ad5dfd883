//! The order search of step D2: which SOC to solve next, over every order.
//!
//! A *candidate chain* in a state of knowledge is a path A → x₁ → … → B through nodes whose
//! motion is unknown, between two nodes whose motion is known, one distinct moving link per
//! segment (consecutive nodes on a common link), no longer than the longest chain a module
//! takes ([`max_chain_links`]). Every stretch of a loop between known
//! nodes is one, whatever the loop (minimum basis or not), and so is every chain whose
//! loop closes through parts solved earlier. The search solves a chain a module accepts,
//! marks what it makes known, and goes on; a state from which every node is determined
//! and every link rigid ends a feasible decomposition.
//!
//! The result does not depend on the order in which independent chains are solved, only on
//! the knowledge reached, so the best completion of each state of knowledge is computed
//! once (memoised): the search visits every reachable state, which is few (hundreds for
//! the flap-tab's eight-bars), instead of every sequence. The choice rules add up along a
//! sequence (motion constraints and variables summed, branch combinations multiplied), so
//! the best completion of a state is the best over its chains of the chain's score plus the
//! best completion after it; ties keep the first chain in enumeration order (ascending
//! start node, links and nodes in model order), which makes the choice deterministic.

use std::cmp::Reverse;
use std::collections::HashMap;

use super::knowledge::{Knowledge, Topology, chain_kind};
use super::remainder::Part;
use super::soc::{Soc, max_chain_links};

/// A candidate SOC: its nodes from A to B and the vertex (link) of each segment.
pub(super) struct Chain {
    pub(super) nodes: Vec<usize>,
    pub(super) links: Vec<usize>,
}

/// The quantities of the choice rules, compared lexicographically: most motion
/// constraints, then fewest variables, then fewest branch combinations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) struct Score {
    motion_constraints: usize,
    variables: Reverse<usize>,
    combinations: Reverse<usize>,
}

impl Score {
    const EMPTY: Score = Score {
        motion_constraints: 0,
        variables: Reverse(0),
        combinations: Reverse(1),
    };

    /// This score followed by one more SOC.
    fn with(self, soc: &Soc) -> Score {
        Score {
            motion_constraints: self.motion_constraints + soc.motion_constraints,
            variables: Reverse(self.variables.0 + soc.variable_count()),
            combinations: Reverse(self.combinations.0 * soc.choice.usable),
        }
    }
}

/// The best way to finish from a state: the SOCs in order and their score, and how many
/// solving orders finish from there.
#[derive(Clone)]
pub(super) struct Plan {
    pub(super) socs: Vec<Soc>,
    score: Score,
    pub(super) orders: u64,
}

/// A state from which no chain can be solved, with what blocks it.
pub(super) struct Stuck {
    /// Nodes determined there.
    determined: usize,
    /// The SOCs that led there, described.
    path: Vec<String>,
    /// Nodes still undetermined.
    undetermined: Vec<String>,
    /// Why each candidate chain fails there.
    failures: Vec<String>,
    /// The undetermined part there.
    parts: Vec<Part>,
}

impl Stuck {
    /// The rejection reason: what the furthest order leaves undetermined and why every
    /// chain into it fails.
    pub(super) fn reason(&self, total_nodes: usize, positions: usize) -> String {
        let parts: Vec<String> = self.parts.iter().map(Part::describe).collect();
        const SHOWN: usize = 3;
        let mut failures: Vec<&String> = Vec::new();
        for f in &self.failures {
            if !failures.contains(&f) {
                failures.push(f);
            }
        }
        let more = failures.len().saturating_sub(SHOWN);
        let mut why = if failures.is_empty() {
            format!(
                "no chain of at most {} links through unknown nodes joins two known nodes (no module takes a longer one at {positions} positions)",
                max_chain_links(positions)
            )
        } else {
            failures
                .iter()
                .take(SHOWN)
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join("; ")
        };
        if more > 0 {
            why.push_str(&format!("; and {more} more"));
        }
        let after = if self.path.is_empty() {
            "before any chain".to_string()
        } else {
            format!("after {}", self.path.join(", "))
        };
        format!(
            "no order of chains determines node(s) {}: the furthest order ({} of {} nodes determined, {}) leaves {}; every chain from there fails: {}",
            self.undetermined.join(", "),
            self.determined,
            total_nodes,
            after,
            parts.join("; "),
            why
        )
    }
}

/// The memoised search over states of knowledge.
pub(super) struct OrderSearch<'t, 'a> {
    topo: &'t Topology<'a>,
    memo: HashMap<Knowledge, Option<Plan>>,
    /// The stuck state with the most nodes determined (the first such found).
    pub(super) furthest: Option<Stuck>,
}

impl<'t, 'a> OrderSearch<'t, 'a> {
    pub(super) fn new(topo: &'t Topology<'a>) -> Self {
        OrderSearch {
            topo,
            memo: HashMap::new(),
            furthest: None,
        }
    }

    /// States of knowledge visited.
    pub(super) fn states(&self) -> usize {
        self.memo.len()
    }

    /// The best completion from `k` (None: no order finishes), `path` the nodes of the SOCs
    /// that led to `k`.
    pub(super) fn best(&mut self, k: &Knowledge, path: &mut Vec<Vec<usize>>) -> Option<Plan> {
        if let Some(known) = self.memo.get(k) {
            return known.clone();
        }
        let plan = self.explore(k, path);
        self.memo.insert(k.clone(), plan.clone());
        plan
    }

    fn explore(&mut self, k: &Knowledge, path: &mut Vec<Vec<usize>>) -> Option<Plan> {
        let topo = self.topo;
        if topo.complete(k) {
            return Some(Plan {
                socs: Vec::new(),
                score: Score::EMPTY,
                orders: 1,
            });
        }
        let mut best: Option<Plan> = None;
        let mut orders = 0u64;
        let mut advanced = false;
        for (next, step) in topo.steps(k) {
            if topo.broken_link(&next).is_some() {
                continue;
            }
            advanced = true;
            path.extend(step.iter().map(|soc| soc.nodes.clone()));
            let rest = self.best(&next, path);
            path.truncate(path.len() - step.len());
            let Some(rest) = rest else { continue };
            orders = orders.saturating_add(rest.orders);
            let score = step.iter().rev().fold(rest.score, |s, soc| s.with(soc));
            if best.as_ref().is_none_or(|b| score > b.score) {
                let mut socs = step;
                socs.extend(rest.socs);
                best = Some(Plan {
                    socs,
                    score,
                    orders: 0,
                });
            }
        }
        if !advanced {
            self.note_stuck(k, path);
        }
        best.map(|b| Plan { orders, ..b })
    }

    /// Records a stuck state if it is the furthest so far, with why every chain fails
    /// there (recomputed here: only the furthest state's messages are ever shown).
    fn note_stuck(&mut self, k: &Knowledge, path: &[Vec<usize>]) {
        let topo = self.topo;
        let nodes = &topo.model.nodes;
        let determined = (0..nodes.len()).filter(|&x| k.determined(x)).count();
        if self
            .furthest
            .as_ref()
            .is_some_and(|f| f.determined >= determined)
        {
            return;
        }
        let describe = |chain: &[usize]| {
            format!(
                "{} {}",
                chain_kind(chain.len() - 1),
                topo.names_nodes(chain)
            )
        };
        let chains = topo.chains(k).into_iter().map(|chain| {
            let mut next = k.clone();
            topo.solve_soc(&mut next, chain.nodes, chain.links)
                .map(|soc| (next, vec![soc]))
        });
        let rigid = topo.rigid_links(k).into_iter().map(|part| {
            let mut next = k.clone();
            topo.solve_rigid(&mut next, &part)
                .map(|socs| (next, socs.to_vec()))
        });
        let failures = chains
            .chain(rigid)
            .map(|step| match step {
                Err(reason) => reason,
                Ok((next, step)) => format!(
                    "solving the {} leaves {}",
                    describe(&step[0].nodes),
                    topo.broken_link(&next).unwrap_or_default()
                ),
            })
            .collect();
        self.furthest = Some(Stuck {
            determined,
            path: path.iter().map(|c| describe(c)).collect(),
            undetermined: (0..nodes.len())
                .filter(|&x| !k.determined(x))
                .map(|x| nodes[x].name.clone())
                .collect(),
            failures,
            parts: topo.remainder(k),
        });
    }
}

impl Topology<'_> {
    /// Every step the search can take in state `k`, with the knowledge after it: each
    /// candidate chain a module solves (one SOC), then each rigid link the numeric module
    /// solves (its two SOCs, see [`super::rigid`]).
    fn steps(&self, k: &Knowledge) -> Vec<(Knowledge, Vec<Soc>)> {
        let mut out = Vec::new();
        for chain in self.chains(k) {
            let mut next = k.clone();
            if let Ok(soc) = self.solve_soc(&mut next, chain.nodes, chain.links) {
                out.push((next, vec![soc]));
            }
        }
        for part in self.rigid_links(k) {
            let mut next = k.clone();
            if let Ok(socs) = self.solve_rigid(&mut next, &part) {
                out.push((next, socs.to_vec()));
            }
        }
        out
    }

    /// Every candidate chain in state `k`, in enumeration order (see the module docs).
    pub(super) fn chains(&self, k: &Knowledge) -> Vec<Chain> {
        let mut out = Vec::new();
        for a in (0..self.model.nodes.len()).filter(|&a| k.motion[a]) {
            let mut chain = Chain {
                nodes: vec![a],
                links: Vec::new(),
            };
            self.extend(k, &mut chain, &mut out);
        }
        out
    }

    /// Depth-first extension of a partial chain through unknown nodes.
    fn extend(&self, k: &Knowledge, chain: &mut Chain, out: &mut Vec<Chain>) {
        let x = *chain.nodes.last().expect("a chain has a start");
        if chain.links.len() == max_chain_links(self.positions) {
            return;
        }
        for &l in &self.links_of[x] {
            if l == self.ground || chain.links.contains(&l) {
                continue;
            }
            for &y in &self.model.bodies[l].1 {
                if chain.nodes.contains(&y) {
                    continue;
                }
                // One link between two determined nodes solves nothing: joined already, or
                // a rigidity no chain imposes (the search rejects that state).
                if chain.links.is_empty() && k.determined(x) && k.determined(y) {
                    continue;
                }
                chain.nodes.push(y);
                chain.links.push(l);
                let actuator_end = self.ends_at_actuator(k, y);
                if k.motion[y] || self.ends_on_guide(k, y, l) || actuator_end {
                    out.push(Chain {
                        nodes: chain.nodes.clone(),
                        links: chain.links.clone(),
                    });
                }
                // A slider's node on a moving guide of known motion ends a chain (the slider
                // modules take it) and may also be passed through (the guide-pivot modules
                // take a chain through a slider to its guide's new ground pivot).
                // A linear actuator's pin whose strokes are still to be found only ends one.
                if !k.motion[y] && !self.ends_on_ground_guide(k, y) && !actuator_end {
                    self.extend(k, chain, out);
                }
                chain.nodes.pop();
                chain.links.pop();
            }
        }
    }
}
