//! What a designer builds from: the link lengths of a sized solution (every pair of nodes on
//! each link, so the guided point's offsets too), the ground pivots, the input angles, and the
//! classical name of the topology where it has one, and each slider's guide.
//!
//! Lengths are measured at the reference position (position 0); a link is rigid, so every
//! position gives the same lengths (to rounding), which the tests check. A slider's node is
//! no point of its guide and sits on its block's pin, so it is in no length and is no pivot:
//! its guide is listed by [`guides`] (docs/prismatic.md).

use crate::results::{JointKind, Solution};

/// The distance between two nodes of one link.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkLength {
    /// The link's id.
    pub body: u32,
    /// The link's name (prescribed bodies) or its role (`synthesized`).
    pub body_name: String,
    /// The two nodes, in the order the link lists them.
    pub from: String,
    /// The second node.
    pub to: String,
    /// Their distance, problem units.
    pub length: f64,
}

fn position0(solution: &Solution, node: &str) -> Option<[f64; 2]> {
    solution
        .nodes
        .iter()
        .find(|n| n.name == node)
        .and_then(|n| n.positions.first().copied())
}

/// Whether `node` is a prismatic joint's node.
fn is_slider(solution: &Solution, node: &str) -> bool {
    solution
        .joints
        .iter()
        .any(|j| j.node == node && j.kind == JointKind::Prismatic)
}

/// Every pair of nodes on each moving link (the ground's pairs are the pivot distances, listed
/// too), in body order, then node order; a slider's node is in no pair.
pub fn link_lengths(solution: &Solution) -> Vec<LinkLength> {
    let mut out = Vec::new();
    for b in &solution.bodies {
        let name = b.name.clone().unwrap_or_else(|| b.role.to_string());
        let nodes: Vec<&String> = b.nodes.iter().filter(|n| !is_slider(solution, n)).collect();
        for (i, &u) in nodes.iter().enumerate() {
            for &v in &nodes[i + 1..] {
                let (Some(p), Some(q)) = (position0(solution, u), position0(solution, v)) else {
                    continue;
                };
                out.push(LinkLength {
                    body: b.id,
                    body_name: name.clone(),
                    from: u.clone(),
                    to: v.clone(),
                    length: (p[0] - q[0]).hypot(p[1] - q[1]),
                });
            }
        }
    }
    out
}

/// The ground pivots: node name and coordinates (position 0; they do not move). A slider's
/// node on the ground is no pivot.
pub fn ground_pivots(solution: &Solution) -> Vec<(String, [f64; 2])> {
    let Some(ground) = solution.ground() else {
        return Vec::new();
    };
    ground
        .nodes
        .iter()
        .filter(|n| !is_slider(solution, n))
        .filter_map(|n| position0(solution, n).map(|p| (n.clone(), p)))
        .collect()
}

/// A slider's guide as built: the line through its node's position 0 along `direction`.
#[derive(Clone, Debug, PartialEq)]
pub struct Guide {
    /// The slider's node.
    pub node: String,
    /// The node's index in `Solution::nodes`.
    pub index: usize,
    /// The block's body id.
    pub block: u32,
    /// The guide's body id.
    pub guide: u32,
    /// The node at position 0.
    pub point: [f64; 2],
    /// The guide's unit direction at position 0.
    pub direction: [f64; 2],
    /// The node's smallest and largest travel along the guide from position 0, over the
    /// precision positions and every sample of the motion (the stroke the guide must carry).
    pub travel: [f64; 2],
    /// The block's length along the guide.
    pub block_length: f64,
}

impl Guide {
    /// The guide's length: the travel plus the block's length.
    pub fn length(&self) -> f64 {
        self.travel[1] - self.travel[0] + self.block_length
    }

    /// The guide line's two ends: the travel plus half a block at each end.
    pub fn ends(&self) -> [[f64; 2]; 2] {
        let [p, u] = [self.point, self.direction];
        let end = |s: f64| [p[0] + s * u[0], p[1] + s * u[1]];
        [
            end(self.travel[0] - self.block_length / 2.0),
            end(self.travel[1] + self.block_length / 2.0),
        ]
    }
}

/// Every slider's guide (prismatic joints with their block, guide, direction and block
/// length; a joint without them is left out).
pub fn guides(solution: &Solution) -> Vec<Guide> {
    solution
        .joints
        .iter()
        .filter(|j| j.kind == JointKind::Prismatic)
        .filter_map(|j| {
            let index = solution.nodes.iter().position(|n| n.name == j.node)?;
            let (u, block_length) = (j.direction?, j.block_length?);
            let p0 = *solution.nodes[index].positions.first()?;
            let sampled = solution
                .trajectories
                .as_ref()
                .and_then(|t| t.positions.get(index))
                .map_or(&[][..], Vec::as_slice);
            let travel = solution.nodes[index]
                .positions
                .iter()
                .chain(sampled)
                .map(|p| (p[0] - p0[0]) * u[0] + (p[1] - p0[1]) * u[1])
                .fold([0.0f64, 0.0f64], |[lo, hi], s| [lo.min(s), hi.max(s)]);
            Some(Guide {
                node: j.node.clone(),
                index,
                block: j.block?,
                guide: j.guide?,
                point: p0,
                direction: u,
                travel,
                block_length,
            })
        })
        .collect()
}

/// The classical name of a six-link, seven-joint 1-DOF topology: Watt (the two ternary links
/// joined) or Stephenson (not joined), with the kind of link that is the ground; `None` for
/// other topologies. `edges` are the joints as link pairs; `ground` the ground's id.
pub fn classical_name(edges: &[[u32; 2]], ground: u32) -> Option<String> {
    let mut links: Vec<u32> = edges.iter().flatten().copied().collect();
    links.sort_unstable();
    links.dedup();
    if links.len() == 4 && edges.len() == 4 {
        return Some("four-bar".into());
    }
    if links.len() != 6 || edges.len() != 7 {
        return None;
    }
    let degree = |l: u32| edges.iter().filter(|e| e.contains(&l)).count();
    let ternary: Vec<u32> = links.iter().copied().filter(|&l| degree(l) == 3).collect();
    if ternary.len() != 2 || links.iter().any(|&l| !matches!(degree(l), 2 | 3)) {
        return None;
    }
    let joined = |a: u32, b: u32| edges.iter().any(|e| e.contains(&a) && e.contains(&b));
    let ground_kind = if ternary.contains(&ground) {
        "ternary"
    } else {
        "binary"
    };
    if joined(ternary[0], ternary[1]) {
        return Some(format!("Watt six-bar, {ground_kind} ground"));
    }
    // Stephenson: the binary links form a path of one link and a path of two between the
    // ternaries; a binary ground is on one of them.
    let on_single_path = ground_kind == "binary" && ternary.iter().all(|&t| joined(t, ground));
    let place = match (ground_kind, on_single_path) {
        ("ternary", _) => "ternary ground",
        (_, true) => "binary ground joining the ternaries",
        _ => "binary ground on the two-link path",
    };
    Some(format!("Stephenson six-bar, {place}"))
}

#[cfg(test)]
mod tests {
    use super::classical_name;

    #[test]
    fn watt_and_stephenson_are_told_apart() {
        // Watt chain: ternaries 1, 2 joined; paths 1-3-4-2 and 1-5-6-2.
        let watt = [[1, 2], [1, 3], [3, 4], [4, 2], [1, 5], [5, 6], [6, 2]];
        assert_eq!(
            classical_name(&watt, 1).unwrap(),
            "Watt six-bar, ternary ground"
        );
        assert_eq!(
            classical_name(&watt, 3).unwrap(),
            "Watt six-bar, binary ground"
        );
        // Stephenson chain: ternaries 1, 2; paths 1-3-2, 1-4-2, 1-5-6-2.
        let steph = [[1, 3], [3, 2], [1, 4], [4, 2], [1, 5], [5, 6], [6, 2]];
        assert!(classical_name(&steph, 1).unwrap().contains("Stephenson"));
        assert!(
            classical_name(&steph, 3)
                .unwrap()
                .contains("joining the ternaries")
        );
        assert!(classical_name(&steph, 5).unwrap().contains("two-link path"));
        assert_eq!(
            classical_name(&[[0, 1], [1, 2], [2, 3], [3, 0]], 0).unwrap(),
            "four-bar"
        );
        assert_eq!(classical_name(&[[0, 1]], 0), None);
    }
}
