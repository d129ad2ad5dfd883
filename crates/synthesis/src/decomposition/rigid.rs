//! How far a numeric module for rigid sub-systems would take the decomposition (issue 12,
//! deliverable 3, whose solver is not implemented): an analysis, not a decomposition.
//!
//! The rigid sub-system looked for is a moving link L of unknown rotation whose every node
//! is undetermined but lies on another link of known motion (known rotation and a node
//! determined: the ground for a new pivot, the flap, the tab, a link solved earlier). Each
//! node then has its two reference coordinates as unknowns, L its n − 1 rotations, and L's
//! rigidity gives 2(n − 1) equations per node beyond the first; with as many equations as
//! unknowns (three nodes at three positions: 8 and 8) the system has isolated solutions,
//! which no closed-form module computes. The flap-tab's "link joined to the ground, the
//! flap and the tab" is one.
//!
//! [`numeric_would_decompose`] searches every order of closed-form chains and such rigid
//! links and tells whether one finishes the mechanism, and with which rigid links.

use std::collections::HashSet;

use super::knowledge::{Knowledge, Topology};
use crate::number_synthesis::Occurrence;
use crate::problem::Problem;

impl Topology<'_> {
    /// The rigid links of state `k` (vertices), see the module docs.
    fn rigid_links(&self, k: &Knowledge) -> Vec<usize> {
        let n = self.positions;
        (0..self.model.bodies.len())
            .filter(|&l| l != self.ground && !k.rotation[l])
            .filter(|&l| {
                let nodes = &self.model.bodies[l].1;
                let anchored = nodes.iter().all(|&x| {
                    !k.determined(x)
                        && self.links_of[x].iter().any(|&b| {
                            b != l
                                && k.rotation[b]
                                && self.model.bodies[b].1.iter().any(|&y| k.determined(y))
                        })
                });
                let unknowns = 2 * nodes.len() + (n - 1);
                let equations = 2 * (n - 1) * nodes.len().saturating_sub(1);
                anchored && unknowns == equations
            })
            .collect()
    }

    /// Solving rigid link `l` numerically: its nodes and rotation become known, each node
    /// joined on `l` and to the determined nodes of its other link.
    fn solve_rigid(&self, k: &mut Knowledge, l: usize) {
        let nodes = self.model.bodies[l].1.clone();
        for &x in &nodes {
            // The anchor: the other link of known motion, before x counts as determined.
            let anchor = self.links_of[x]
                .iter()
                .copied()
                .find(|&b| {
                    b != l
                        && k.rotation[b]
                        && self.model.bodies[b].1.iter().any(|&y| k.determined(y))
                })
                .expect("a rigid link's nodes are anchored");
            let y = *self.model.bodies[anchor]
                .1
                .iter()
                .find(|&&y| k.determined(y))
                .expect("anchored");
            k.motion[x] = true;
            k.position[x] = true;
            k.join(anchor, y, x);
        }
        k.rotation[l] = true;
        for &x in &nodes[1..] {
            k.join(l, nodes[0], x);
        }
    }
}

/// Whether closed-form chains and rigid links solved numerically, in some order, finish the
/// occurrence: the link ids solved numerically along the first such order, or `None`.
pub fn numeric_would_decompose(problem: &Problem, occurrence: &Occurrence) -> Option<Vec<u32>> {
    let model = crate::nodes::NodeModel::new(problem, occurrence);
    let topo = Topology::new(problem, occurrence, &model);
    let mut seen = HashSet::new();
    let mut rigid = Vec::new();
    finishes(&topo, topo.initial_knowledge(), &mut seen, &mut rigid)
        .then(|| {
            rigid
                .iter()
                .map(|&l| occurrence.link_ids[l])
                .collect::<Vec<u32>>()
        })
        .filter(|links| !links.is_empty())
}

/// Depth-first search for a finishing order, each state visited once.
fn finishes(
    topo: &Topology,
    k: Knowledge,
    seen: &mut HashSet<Knowledge>,
    rigid: &mut Vec<usize>,
) -> bool {
    if topo.complete(&k) {
        return true;
    }
    if !seen.insert(k.clone()) {
        return false;
    }
    for chain in topo.chains(&k) {
        let mut next = k.clone();
        if topo.solve_soc(&mut next, chain.nodes, chain.links).is_ok()
            && topo.broken_link(&next).is_none()
            && finishes(topo, next, seen, rigid)
        {
            return true;
        }
    }
    for l in topo.rigid_links(&k) {
        let mut next = k.clone();
        topo.solve_rigid(&mut next, l);
        if topo.broken_link(&next).is_some() {
            continue;
        }
        rigid.push(l);
        if finishes(topo, next, seen, rigid) {
            return true;
        }
        rigid.pop();
    }
    false
}
