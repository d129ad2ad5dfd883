//! What is left when no chain can be solved: the undetermined part of the mechanism, split
//! into coupled parts, each with its count of real equations and unknowns at the precision
//! positions. A part with as many equations as unknowns is a rigid sub-system (isolated
//! solutions, generically) that no closed-form module solves; more equations, it is
//! over-determined; fewer, it has a freedom no module chooses.
//!
//! Counting, with n positions: every undetermined node has 2n unknowns (its position at
//! each; 2 fewer when the problem places it), every link with unknown rotations n − 1; a link imposes rigidity between its
//! *groups* — each undetermined node, and each set of determined nodes already joined by
//! enforced vectors — 2(n − 1) real equations per group beyond the first. The count is
//! generic: it does not see special geometry.

use super::knowledge::{Knowledge, Topology};

/// One coupled undetermined part.
pub(super) struct Part {
    /// Node names.
    nodes: Vec<String>,
    /// Link ids.
    links: Vec<u32>,
    equations: usize,
    unknowns: usize,
}

impl Part {
    /// A sentence for rejection reasons.
    pub(super) fn describe(&self) -> String {
        let (e, u) = (self.equations, self.unknowns);
        let what = if e == u {
            "a rigid system at the positions, isolated solutions no closed-form module computes"
        } else if e > u {
            "over-determined"
        } else {
            "a freedom no module chooses"
        };
        format!(
            "links {} with nodes {} ({e} equations for {u} unknowns: {what})",
            self.links
                .iter()
                .map(u32::to_string)
                .collect::<Vec<_>>()
                .join(", "),
            self.nodes.join(", ")
        )
    }
}

impl Topology<'_> {
    /// The undetermined part of state `k`, split into parts coupled through links.
    pub(super) fn remainder(&self, k: &Knowledge) -> Vec<Part> {
        let nn = self.model.nodes.len();
        let n = self.positions;
        // Union the undetermined nodes that share a link.
        let mut part: Vec<usize> = (0..nn).collect();
        fn root(part: &mut [usize], x: usize) -> usize {
            let mut r = x;
            while part[r] != r {
                r = part[r];
            }
            part[x] = r;
            r
        }
        for (_, nodes) in &self.model.bodies {
            let open: Vec<usize> = nodes
                .iter()
                .copied()
                .filter(|&x| !k.determined(x))
                .collect();
            for w in open.windows(2) {
                let (a, b) = (root(&mut part, w[0]), root(&mut part, w[1]));
                part[b] = a;
            }
        }
        let mut roots: Vec<usize> = (0..nn)
            .filter(|&x| !k.determined(x))
            .map(|x| root(&mut part, x))
            .collect();
        roots.sort_unstable();
        roots.dedup();
        roots
            .into_iter()
            .map(|r| {
                let members: Vec<usize> = (0..nn)
                    .filter(|&x| !k.determined(x) && root(&mut part, x) == r)
                    .collect();
                let mut links = Vec::new();
                let mut equations = 0;
                // A node placed by the problem but of unknown motion lacks 2 unknowns.
                let mut unknowns: usize = members
                    .iter()
                    .map(|&x| 2 * n - 2 * usize::from(k.position[x]))
                    .sum();
                for (v, (id, nodes)) in self.model.bodies.iter().enumerate() {
                    if !nodes.iter().any(|x| members.contains(x)) {
                        continue;
                    }
                    links.push(*id);
                    if !k.rotation[v] {
                        unknowns += n - 1;
                    }
                    // Groups: each member, and each joined set of determined nodes.
                    let mut groups: Vec<usize> = Vec::new();
                    for &x in nodes {
                        if k.determined(x) {
                            if !groups
                                .iter()
                                .any(|&g| k.determined(g) && k.connected(v, g, x))
                            {
                                groups.push(x);
                            }
                        } else if members.contains(&x) {
                            groups.push(x);
                        }
                    }
                    equations += 2 * (n - 1) * groups.len().saturating_sub(1);
                }
                Part {
                    nodes: members
                        .iter()
                        .map(|&x| self.model.nodes[x].name.clone())
                        .collect(),
                    links,
                    equations,
                    unknowns,
                }
            })
            .collect()
    }
}
