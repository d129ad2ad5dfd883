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

/// How a moving guide moves, from `results.json` alone: a node of the guide of its own (the
/// frame's origin) and two nodes rigid with the guide or, for a guide with a single node of
/// its own (the inverted slider-crank's sleeve), with its block (a slider keeps the two
/// turning together), at distinct places at position 0 (indices into `Solution::nodes`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuideFrame {
    /// A node of the guide.
    pub origin: usize,
    /// Two nodes whose line turns with the guide.
    pub pair: (usize, usize),
}

impl GuideFrame {
    /// The frame of the guide of prismatic joint `joint`; `None` on the ground or when the
    /// bodies have no such nodes.
    pub fn of(solution: &Solution, joint: &crate::results::JointOut) -> Option<GuideFrame> {
        let (guide, block) = (joint.guide?, joint.block?);
        if solution.ground().is_some_and(|g| g.id == guide) {
            return None;
        }
        let index = |n: &str| solution.nodes.iter().position(|m| m.name == n);
        let own = |id: u32| -> Vec<usize> {
            let guided = |n: &str| {
                solution
                    .joints
                    .iter()
                    .any(|j| j.node == n && j.guide == Some(id) && j.block != Some(id))
            };
            solution
                .bodies
                .iter()
                .find(|b| b.id == id)
                .map_or(Vec::new(), |b| {
                    b.nodes
                        .iter()
                        .filter(|n| !guided(n))
                        .filter_map(|n| index(n))
                        .collect()
                })
        };
        let at0 = |k: usize| solution.nodes[k].positions.first().copied();
        let origin = *own(guide).first()?;
        let pair = [guide, block].into_iter().find_map(|b| {
            let nodes = own(b);
            nodes.iter().enumerate().find_map(|(i, &a)| {
                nodes[i + 1..]
                    .iter()
                    .find(|&&c| matches!((at0(a), at0(c)), (Some(p), Some(q)) if p != q))
                    .map(|&c| (a, c))
            })
        });
        // A pivoted cylinder (`crate::cylinder`): a barrel with its trunnion alone, a rod
        // whose nodes all sit at the rod end. Its axis runs through the trunnion, so the
        // barrel turns with the line from the trunnion to the slider's node.
        let pair = pair.or_else(|| {
            let s = index(&joint.node)?;
            (own(guide).len() == 1 && matches!((at0(origin), at0(s)), (Some(p), Some(q)) if p != q))
                .then_some((origin, s))
        })?;
        Some(GuideFrame { origin, pair })
    }

    /// The guide's motion from position 0 where the nodes are at `at`: the rotation (unit,
    /// `[cos, sin]`) and the rigid map of a point at position 0, `O + R (X − O_0)`.
    pub fn motion(
        &self,
        at0: impl Fn(usize) -> Option<[f64; 2]>,
        at: impl Fn(usize) -> Option<[f64; 2]>,
    ) -> Option<GuideMotion> {
        let (p0, q0, o0) = (at0(self.pair.0)?, at0(self.pair.1)?, at0(self.origin)?);
        let (p, q, o) = (at(self.pair.0)?, at(self.pair.1)?, at(self.origin)?);
        let turn = (q[1] - p[1]).atan2(q[0] - p[0]) - (q0[1] - p0[1]).atan2(q0[0] - p0[0]);
        Some(GuideMotion {
            rotation: [turn.cos(), turn.sin()],
            from: o0,
            to: o,
        })
    }
}

/// A guide's rigid motion from position 0 (see [`GuideFrame::motion`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuideMotion {
    /// The rotation, `[cos θ, sin θ]`.
    pub rotation: [f64; 2],
    /// The frame's origin at position 0.
    pub from: [f64; 2],
    /// The origin now.
    pub to: [f64; 2],
}

impl GuideMotion {
    /// A point of the guide at position 0, where it is now.
    pub fn map(&self, x: [f64; 2]) -> [f64; 2] {
        let d = [x[0] - self.from[0], x[1] - self.from[1]];
        let [c, s] = self.rotation;
        [
            self.to[0] + c * d[0] - s * d[1],
            self.to[1] + s * d[0] + c * d[1],
        ]
    }

    /// Where a point now is in the guide's frame at position 0 (the inverse of [`Self::map`]).
    pub fn back(&self, x: [f64; 2]) -> [f64; 2] {
        let d = [x[0] - self.to[0], x[1] - self.to[1]];
        let [c, s] = self.rotation;
        [
            self.from[0] + c * d[0] + s * d[1],
            self.from[1] - s * d[0] + c * d[1],
        ]
    }

    /// A direction at position 0, turned with the guide.
    pub fn turn(&self, u: [f64; 2]) -> [f64; 2] {
        let [c, s] = self.rotation;
        [c * u[0] - s * u[1], s * u[0] + c * u[1]]
    }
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
    /// On a moving guide, how it moves (the line and the travel are in its frame at
    /// position 0); `None` on the ground.
    pub frame: Option<GuideFrame>,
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
            let frame = GuideFrame::of(solution, j);
            let travel = states(solution)
                .filter_map(|at| {
                    let p = at(index)?;
                    // Seen from a moving guide frozen at position 0.
                    Some(match frame {
                        None => p,
                        Some(f) => f.motion(|k| position0_of(solution, k), &at)?.back(p),
                    })
                })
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
                frame,
            })
        })
        .collect()
}

/// Where node `k` (`Solution::nodes` index) is at position 0.
pub fn position0_of(solution: &Solution, k: usize) -> Option<[f64; 2]> {
    solution.nodes.get(k)?.positions.first().copied()
}

/// Every state of a solution, each as where a node is (`Solution::nodes` index): the
/// precision positions, then every sample of the motion.
fn states(solution: &Solution) -> impl Iterator<Item = impl Fn(usize) -> Option<[f64; 2]>> {
    let positions = solution.nodes.first().map_or(0, |n| n.positions.len());
    let samples = solution
        .trajectories
        .as_ref()
        .and_then(|t| t.positions.first())
        .map_or(0, Vec::len);
    (0..positions)
        .map(|j| (Some(j), None))
        .chain((0..samples).map(|i| (None, Some(i))))
        .map(move |(j, i)| {
            move |k: usize| match (j, i) {
                (Some(j), _) => solution.nodes.get(k)?.positions.get(j).copied(),
                (_, Some(i)) => solution
                    .trajectories
                    .as_ref()?
                    .positions
                    .get(k)?
                    .get(i)
                    .copied(),
                _ => None,
            }
        })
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
