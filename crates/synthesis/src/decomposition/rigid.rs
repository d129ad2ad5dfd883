//! Rigid links for the numeric module ([`crate::catalogue::rigid`]): the order search's
//! step that no chain gives.
//!
//! The rigid sub-system taken is a moving link L of unknown rotation with three nodes, all
//! undetermined, each on another link whose motion the problem prescribes (the ground, for
//! a new pivot; a guided body with prescribed rotations). Each node has its two reference
//! coordinates as unknowns, L its two rotations, and L's rigidity gives 2·2 equations per
//! node beyond the first: 8 and 8 at three positions, isolated solutions, which no
//! closed-form module computes. The flap-tab's "link joined to the ground, the flap and the
//! tab" is one. The anchors' motion being data, the roots are found once, when the
//! decomposition is searched: their number is the step's branch count, and a rigid link
//! with no real root found is a reason, not a step.
//!
//! Not covered (the general deliverable): rigid parts of several links (the 10-link
//! atlas's chains of four links and more), more positions, and anchors whose motion earlier
//! SOCs determine (their roots would change with every design variable).

use super::knowledge::{Knowledge, Topology};
use super::soc::{Module, ModuleChoice, Soc, SocShape};
use crate::catalogue::rigid::{MAX_ROOTS, anchor_motion, roots};
use crate::initial_state::InitialState;
use linksyn_kinematics::{Motion, Tolerance};

/// A rigid link the numeric module can take in some state: its vertex and, per node (in
/// the module's order, the ground's last), the node, its anchor link (vertex) and the
/// anchor's prescribed node (`None` on the ground).
#[derive(Clone, Debug, PartialEq)]
pub struct RigidPart {
    /// Vertex of the rigid link.
    pub link: usize,
    /// Its nodes, in the module's order.
    pub nodes: [usize; 3],
    /// Per node: anchor vertex and the anchor's prescribed node (`None` on the ground).
    pub anchors: [(usize, Option<usize>); 3],
    /// Per node of the SOC this part is reported as: index among `nodes`, `None` for an
    /// anchor node.
    pub path: Vec<Option<usize>>,
    /// The second SOC of the pair: it takes the first one's branch.
    pub second: bool,
}

impl Topology<'_> {
    /// The anchor of node `x` off link `l`: a link of prescribed motion carrying it and
    /// (off the ground) a prescribed node of that link other than those in `avoid`.
    fn anchor(
        &self,
        initial: &InitialState,
        l: usize,
        x: usize,
        avoid: &[usize],
    ) -> Option<(usize, Option<usize>)> {
        if self.links_of[x].contains(&self.ground) {
            return Some((self.ground, None));
        }
        self.links_of[x]
            .iter()
            .copied()
            .filter(|&b| b != l && initial.rotations[b].is_some())
            .find_map(|b| {
                let nodes = &self.model.bodies[b].1;
                nodes
                    .iter()
                    .copied()
                    .find(|y| initial.positions[*y].is_some() && !avoid.contains(y))
                    .map(|y| (b, Some(y)))
            })
    }

    /// The rigid links of state `k` (see the module docs); none without the numeric module.
    pub(super) fn rigid_links(&self, k: &Knowledge) -> Vec<RigidPart> {
        let Some(initial) = self.numeric.as_ref() else {
            return Vec::new();
        };
        if self.positions != 3 {
            return Vec::new();
        }
        (0..self.model.bodies.len())
            .filter(|&l| l != self.ground && !k.rotation[l])
            .filter_map(|l| {
                let nodes = &self.model.bodies[l].1;
                // Revolute joints only: the anchors carry the nodes as pins.
                if nodes.len() != 3 || nodes.iter().any(|&x| k.determined(x) || self.slides[x]) {
                    return None;
                }
                let mut ordered = nodes.clone();
                // The ground's node last (at most one: two would pin the link).
                ordered.sort_by_key(|&x| self.links_of[x].contains(&self.ground));
                let mut used = Vec::new();
                let mut anchors = Vec::new();
                for &x in &ordered {
                    let a = self.anchor(initial, l, x, &used)?;
                    used.extend(a.1);
                    anchors.push(a);
                }
                let grounded = anchors.iter().filter(|a| a.1.is_none()).count();
                (grounded <= 1).then(|| RigidPart {
                    link: l,
                    nodes: [ordered[0], ordered[1], ordered[2]],
                    anchors: [anchors[0], anchors[1], anchors[2]],
                    path: Vec::new(),
                    second: false,
                })
            })
            .collect()
    }

    /// The anchors' motions of a rigid link, from the prescribed data.
    fn anchor_motions(&self, initial: &InitialState, part: &RigidPart) -> [Motion; 3] {
        std::array::from_fn(|i| {
            let (b, y) = part.anchors[i];
            anchor_motion(
                y.and_then(|y| initial.positions[y].as_deref()),
                initial.rotations[b].as_deref().expect("prescribed anchor"),
            )
        })
    }

    /// Solves rigid link `part` numerically: its two SOCs (see
    /// [`crate::catalogue::rigid`]), with its nodes and rotation made known, or why not (no
    /// real root found).
    pub(super) fn solve_rigid(
        &self,
        k: &mut Knowledge,
        part: &RigidPart,
    ) -> Result<[Soc; 2], String> {
        let initial = self.numeric.as_ref().expect("numeric module enabled");
        let found = roots(&self.anchor_motions(initial, part), &Tolerance::default())
            .map(|r| r.len())
            .unwrap_or(0);
        let [x0, x1, x2] = part.nodes;
        let l = part.link;
        if found == 0 {
            return Err(format!(
                "link {} with nodes {}, {} and {} on links {} of prescribed motion forms a rigid system at the positions with no real solution found",
                self.occurrence.link_ids[l],
                self.model.nodes[x0].name,
                self.model.nodes[x1].name,
                self.model.nodes[x2].name,
                part.anchors
                    .iter()
                    .map(|a| self.occurrence.link_ids[a.0].to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        let [(b0, y0), (b1, y1), (b2, y2)] = part.anchors;
        let (y0, y1) = (y0.expect("off the ground"), y1.expect("off the ground"));
        let first = self.rigid_soc(
            k,
            part,
            &[(y0, None), (x0, Some(0)), (x1, Some(1)), (y1, None)],
            &[b0, l, b1],
            (MAX_ROOTS, found),
        );
        let mut path = vec![(x0, Some(0)), (x2, Some(2))];
        let mut links = vec![l];
        if let Some(y2) = y2 {
            path.push((y2, None));
            links.push(b2);
        }
        let second = self.rigid_soc(
            k,
            &RigidPart {
                second: true,
                ..part.clone()
            },
            &path,
            &links,
            (1, 1),
        );
        Ok([first, second])
    }

    /// One SOC of a rigid link, and its effect on the knowledge: `path` the SOC's nodes with
    /// their index among the link's nodes (`None`: an anchor), `(multiplicity, usable)` its
    /// branches.
    fn rigid_soc(
        &self,
        k: &mut Knowledge,
        part: &RigidPart,
        path: &[(usize, Option<usize>)],
        links: &[usize],
        (multiplicity, usable): (usize, usize),
    ) -> Soc {
        let nodes: Vec<usize> = path.iter().map(|p| p.0).collect();
        let m = links.len();
        // Known at B before this SOC: an anchor node; not: a new ground pivot.
        let closure = k.position[nodes[m]];
        let shape = SocShape {
            positions: self.positions,
            links: m,
            closure,
            ends_at_new_pivot: !closure,
            unknown_rotation: links.iter().map(|&v| !k.rotation[v]).collect(),
            ends_at_slider: false,
            ends_at_actuator: false,
            pivot_slides: false,
        };
        let choice = ModuleChoice {
            module: Module::RigidTernary,
            chosen_rotations: Vec::new(),
            chosen_pivot: false,
            chosen_pin: false,
            multiplicity,
            usable,
        };
        let rigid = RigidPart {
            path: path.iter().map(|p| p.1).collect(),
            ..part.clone()
        };
        self.solved(k, nodes, links, shape, choice, Some(rigid))
    }
}
