//! What is known while simulating the solution of SOCs (step D2), and the effect of solving
//! one SOC: its module, the motion data it takes, and the nodes, rotations and rigid link
//! vectors it makes known.
//!
//! A prismatic (P) joint keeps the relative rotation of its two links constant: when one
//! link's rotation is known, so is the other's (the same), and a link sliding on the ground
//! does not turn. Its node is a point of the block that slides along a line of the guide, so
//! it is never fixed by lying on the ground, nor rigid with its guide. The slider modules
//! (`catalogue::sliders`) take a chain that ends at a slider through its block, on a ground
//! guide or on a moving link of known motion ([`Topology::ends_on_guide`]); the guide-pivot
//! modules a chain through a slider to its guide's new ground pivot; a chain through any
//! other slider fails with that reason, so a topology needing one is not decomposable
//! (never sized as if its slider were a pin).

use linksyn_topology::{JointType, LinkType};

use super::soc::{ModuleChoice, RigidPart, Soc, SocShape, choose_module};
use crate::actuator::Actuator;
use crate::cylinder::Cylinder;
use crate::initial_state::InitialState;
use crate::nodes::{NodeKind, NodeModel};
use crate::number_synthesis::Occurrence;
use crate::problem::{BodyRole, Problem};

/// What is known during the solvability simulation. Component labels are canonical (the
/// smallest initial label of the component), so equal knowledge compares and hashes equal
/// whatever order of SOCs produced it.
#[derive(Clone, PartialEq, Eq, Hash)]
pub(super) struct Knowledge {
    /// Displacements at every position known.
    pub(super) motion: Vec<bool>,
    /// Position at the reference known.
    pub(super) position: Vec<bool>,
    /// Rotation at every position known, per vertex of the occurrence.
    pub(super) rotation: Vec<bool>,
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
    pub(super) fn connected(&self, body: usize, a: usize, b: usize) -> bool {
        self.comp(body, a) == self.comp(body, b)
    }
    pub(super) fn join(&mut self, body: usize, a: usize, b: usize) {
        let (ca, cb) = (self.comp(body, a), self.comp(body, b));
        let label = ca.min(cb);
        for (_, c) in self.component[body].iter_mut() {
            if *c == ca || *c == cb {
                *c = label;
            }
        }
    }
    /// Whether no enforced vector joins `node` to another node of `body`.
    pub(super) fn alone(&self, body: usize, node: usize) -> bool {
        let c = self.comp(body, node);
        self.component[body]
            .iter()
            .all(|&(n, other)| n == node || other != c)
    }
    /// Whether the node's displacements and reference position are both known.
    pub(super) fn determined(&self, node: usize) -> bool {
        self.motion[node] && self.position[node]
    }
}

/// The fixed data of one occurrence for the simulation.
pub(super) struct Topology<'a> {
    problem: &'a Problem,
    pub(super) occurrence: &'a Occurrence,
    pub(super) model: &'a NodeModel,
    /// Per node, the vertices (links) carrying it.
    pub(super) links_of: Vec<Vec<usize>>,
    pub(super) ground: usize,
    pub(super) positions: usize,
    /// The prescribed motion, when the numeric module for rigid links is enabled
    /// ([`super::rigid`]); `None`: closed-form modules only.
    pub(super) numeric: Option<InitialState>,
    /// Per node: a prismatic joint.
    pub(super) slides: Vec<bool>,
    /// The pairs of vertices (links) joined by a prismatic joint.
    sliding_pairs: Vec<(usize, usize)>,
    /// The linear actuator in the supported shape, when the problem has one.
    actuator: Option<Actuator>,
    /// The pivoted cylinder in the supported shape, when the problem has one.
    cylinder: Option<Cylinder>,
}

impl<'a> Topology<'a> {
    pub(super) fn new(
        problem: &'a Problem,
        occurrence: &'a Occurrence,
        model: &'a NodeModel,
    ) -> Self {
        let mut links_of = vec![Vec::new(); model.nodes.len()];
        for (v, (_, nodes)) in model.bodies.iter().enumerate() {
            for &x in nodes {
                links_of[x].push(v);
            }
        }
        let ground = (0..occurrence.links())
            .find(|&v| occurrence.matrix.link(v) == LinkType::Ground)
            .expect("ground");
        let slides: Vec<bool> = model
            .nodes
            .iter()
            .map(|n| {
                matches!(
                    n.kind,
                    NodeKind::Joint {
                        kind: JointType::Prismatic,
                        ..
                    }
                )
            })
            .collect();
        let sliding_pairs = (0..model.nodes.len())
            .filter(|&x| slides[x])
            .map(|x| (links_of[x][0], links_of[x][1]))
            .collect();
        Topology {
            problem,
            occurrence,
            model,
            links_of,
            ground,
            positions: problem.precision_positions,
            numeric: None,
            slides,
            sliding_pairs,
            actuator: Actuator::of(problem, model).ok().flatten(),
            cylinder: Cylinder::of(problem, model).ok().flatten(),
        }
    }

    /// The names of the prismatic joints.
    pub(super) fn slider_names(&self) -> Vec<&str> {
        (0..self.model.nodes.len())
            .filter(|&x| self.slides[x])
            .map(|x| self.model.nodes[x].name.as_str())
            .collect()
    }

    /// Whether node `x`, reached through link `block`, is a prismatic joint placed by no
    /// prescription on a guide of known motion: the ground, or a link whose rotation and one
    /// of its points are known and which has two points of its own (a reader sees it turn,
    /// `build_data::GuideFrame`). The end a slider module takes.
    pub(super) fn ends_on_guide(&self, k: &Knowledge, x: usize, block: usize) -> bool {
        if !self.slides[x] || k.position[x] {
            return false;
        }
        let Some(&guide) = self.links_of[x].iter().find(|&&v| v != block) else {
            return false;
        };
        if guide == self.ground {
            return true;
        }
        let points: Vec<usize> = self.model.bodies[guide]
            .1
            .iter()
            .copied()
            .filter(|&y| !self.slides[y])
            .collect();
        k.rotation[guide] && points.len() >= 2 && points.iter().any(|&y| k.determined(y))
    }

    /// Whether node `x` is a prismatic joint on a ground guide, placed by no prescription.
    pub(super) fn ends_on_ground_guide(&self, k: &Knowledge, x: usize) -> bool {
        self.slides[x] && self.links_of[x].contains(&self.ground) && !k.position[x]
    }

    /// Whether node `x` is a linear actuator's pin whose strokes are still to be found (four
    /// and five positions, `crate::actuator`): a chain may end there, the actuator rod's
    /// module taking it (`catalogue::actuators`).
    pub(super) fn ends_at_actuator(&self, k: &Knowledge, x: usize) -> bool {
        self.actuator.as_ref().is_some_and(|a| a.pin == x) && !k.motion[x]
    }

    /// Whether the dyad `nodes` over `links` is the inverted slider-crank's: from a known
    /// node of a link of known rotation (the block) through a prismatic joint not yet
    /// placed to a new ground pivot of the other link (the guide), the shape the
    /// guide-pivot modules take (`catalogue::guide_pivots`).
    fn pivot_slides(&self, k: &Knowledge, nodes: &[usize], links: &[usize]) -> bool {
        let [a, s, g] = nodes else { return false };
        self.slides[*s]
            && k.determined(*a)
            && k.rotation[links[0]]
            && !k.position[*s]
            && !k.position[*g]
            && k.motion[*g]
            && !self.slides[*g]
            && self.links_of[*g].contains(&self.ground)
    }

    /// A prismatic joint keeps its two links' relative rotation: a known rotation on one
    /// side is known on the other, to the fixed point.
    pub(super) fn share_rotations(&self, k: &mut Knowledge) {
        let mut changed = true;
        while changed {
            changed = false;
            for &(a, b) in &self.sliding_pairs {
                if k.rotation[a] != k.rotation[b] {
                    k.rotation[a] = true;
                    k.rotation[b] = true;
                    changed = true;
                }
            }
        }
    }

    /// A pivoted cylinder follows its rod end (`crate::cylinder`): once C is determined, S
    /// (at C) is, and the barrel's and rod's rotations are known (about the trunnion, a
    /// ground node). S is joined to C on the rod; on the barrel it stays alone (it slides
    /// there), so the rigidity bookkeeping never asks it rigid with the trunnion.
    pub(super) fn follow_cylinder(&self, k: &mut Knowledge) {
        let Some(c) = &self.cylinder else { return };
        if !k.determined(c.rod_end) || k.motion[c.slider] {
            return;
        }
        k.motion[c.slider] = true;
        k.position[c.slider] = true;
        let vertex = |id: u32| {
            self.occurrence
                .vertex(id)
                .expect("a cylinder body is a link")
        };
        let (barrel, rod) = (vertex(c.barrel), vertex(c.rod));
        k.rotation[barrel] = true;
        k.rotation[rod] = true;
        k.join(rod, c.slider, c.rod_end);
    }

    /// The same topology with the numeric module for rigid links enabled.
    pub(super) fn with_numeric(mut self) -> Self {
        self.numeric = Some(InitialState::new(self.problem, self.occurrence, self.model));
        self
    }

    fn body_role(&self, v: usize) -> Option<&BodyRole> {
        self.problem
            .body(self.occurrence.link_ids[v])
            .map(|b| &b.role)
    }

    /// The state before any SOC: prescribed data only.
    pub(super) fn initial_knowledge(&self) -> Knowledge {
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
                Some(BodyRole::Output(_)) => true,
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
                    k.rotation[v]
                        && matches!(
                            self.body_role(v),
                            Some(BodyRole::Guided(_) | BodyRole::Output(_))
                        )
                }),
            };
            k.motion[i] = !self.slides[i] && (on_ground || (on_rbg && node.reference.is_some()));
        }
        self.share_rotations(&mut k);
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
        // A linear actuator's node S and pin C coincide on the block, at the prescribed
        // location at the reference. At three positions they are known once the strokes
        // are chosen (design variables); at four and five their motion is found by the
        // SOC ending at C (`ends_at_actuator`).
        if let Some(a) = &self.actuator {
            for x in [a.slider, a.pin] {
                k.motion[x] = a.strokes_first(self.positions);
                k.position[x] = true;
            }
            let block = self
                .occurrence
                .vertex(a.block)
                .expect("the block is a link");
            k.join(block, a.slider, a.pin);
        }
        self.follow_cylinder(&mut k);
        k
    }

    /// Checks one SOC and applies its effect on the knowledge.
    pub(super) fn solve_soc(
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
        let a = nodes[0];
        let slider_end = self.ends_on_guide(k, nodes[m], links[m - 1]);
        let actuator_end = self.ends_at_actuator(k, nodes[m]);
        if self.ends_at_actuator(k, a) {
            return Err(format!(
                "the {} {} starts at the linear actuator's pin {}, whose strokes only a rod from a link of known motion finds",
                chain_kind(m),
                self.names_nodes(&nodes),
                self.model.nodes[a].name
            ));
        }
        let pivot_slides = self.pivot_slides(k, &nodes, &links);
        if let Some(&x) = nodes[..m]
            .iter()
            .chain(if slider_end { None } else { Some(&nodes[m]) })
            .filter(|&&x| !(pivot_slides && x == nodes[1]))
            .find(|&&x| self.slides[x])
        {
            return Err(format!(
                "the {} {} passes through the prismatic joint {}, which no module takes (a slider module takes a chain ending at a block on a guide of known motion, the ground or a moving link, or through a block on a link of known motion to its guide's new ground pivot)",
                chain_kind(m),
                self.names_nodes(&nodes),
                self.model.nodes[x].name
            ));
        }
        if let Some(&x) = nodes[1..m].iter().find(|&&x| k.position[x]) {
            return Err(format!(
                "the {} {} passes through node {}, whose position is prescribed but whose motion is not, which no module takes",
                chain_kind(m),
                self.names_nodes(&nodes),
                self.model.nodes[x].name
            ));
        }
        if !k.position[a] {
            return Err(format!(
                "the {} {} joins two new ground pivots, which no module takes",
                chain_kind(m),
                self.names_nodes(&nodes)
            ));
        }
        let closure = k.position[nodes[m]];
        let mut shape = SocShape {
            positions: self.positions,
            links: m,
            closure,
            ends_at_new_pivot: !closure && !slider_end,
            unknown_rotation: links.iter().map(|&l| !k.rotation[l]).collect(),
            ends_at_slider: slider_end,
            pivot_slides,
            ends_at_actuator: actuator_end,
        };
        // The dyad modules expect the unknown rotation on the A side when both ends are
        // known; the equations are symmetric, so reverse to match.
        if closure && !actuator_end && m == 2 && shape.unknown_rotation == [false, true] {
            nodes.reverse();
            links.reverse();
            shape.unknown_rotation.reverse();
        }
        let choice = choose_module(&shape).ok_or_else(|| {
            let (equations, unknowns) = shape.balance();
            format!(
                "the {} {} ({}, {} unknown rotation set(s)) {}",
                chain_kind(m),
                self.names_nodes(&nodes),
                if actuator_end {
                    "ending at the linear actuator's pin on its track"
                } else if closure {
                    "both end positions known"
                } else if slider_end {
                    "ending at a slider on a ground guide"
                } else if pivot_slides {
                    "through a slider to its guide's new pivot"
                } else {
                    "ending at a new pivot"
                },
                shape.unknown_rotation.iter().filter(|&&u| u).count(),
                if equations > unknowns {
                    format!("is over-determined: {equations} equations for {unknowns} unknowns")
                } else {
                    format!(
                        "has {equations} equations for {unknowns} unknowns, a freedom no module chooses"
                    )
                }
            )
        })?;
        let soc = self.solved(k, nodes, &links, shape, choice, None);
        // The actuator's node S moves with its pin C, found now.
        if let Some(a) = self.actuator.as_ref().filter(|_| actuator_end) {
            k.motion[a.slider] = true;
        }
        Ok(soc)
    }

    /// The SOC through `nodes` and `links` solved by `choice`, with its effect on the
    /// knowledge: every node of the SOC known, every link's rotation known, segments
    /// enforced.
    pub(super) fn solved(
        &self,
        k: &mut Knowledge,
        nodes: Vec<usize>,
        links: &[usize],
        shape: SocShape,
        choice: ModuleChoice,
        rigid: Option<RigidPart>,
    ) -> Soc {
        let motion_constraints = self.motion_constraints(&nodes, links);
        for &x in &nodes {
            k.motion[x] = true;
            k.position[x] = true;
        }
        for (t, &l) in links.iter().enumerate() {
            k.rotation[l] = true;
            k.join(l, nodes[t], nodes[t + 1]);
        }
        self.share_rotations(k);
        self.follow_cylinder(k);
        Soc {
            links: links.iter().map(|&l| self.occurrence.link_ids[l]).collect(),
            node_names: nodes
                .iter()
                .map(|&x| self.model.nodes[x].name.clone())
                .collect(),
            nodes,
            shape,
            choice,
            motion_constraints,
            rigid,
        }
    }

    /// The prescribed motion data a SOC through `nodes` and `links` takes as known: n − 1
    /// displacements per end that is a guided point, n − 1 rotations per link with
    /// prescribed rotations (a guided body's, or a function generator's output link).
    pub(super) fn motion_constraints(&self, nodes: &[usize], links: &[usize]) -> usize {
        let np = self.positions - 1;
        let ends = [nodes[0], nodes[nodes.len() - 1]]
            .iter()
            .filter(|&&end| matches!(self.model.nodes[end].kind, NodeKind::GuidedPoint { .. }))
            .count();
        let rotations = links
            .iter()
            .filter(|&&l| match self.body_role(l) {
                Some(BodyRole::Guided(t)) => t.rotations.is_some(),
                Some(BodyRole::Output(_)) => true,
                _ => false,
            })
            .count();
        np * (ends + rotations)
    }

    pub(super) fn names_nodes(&self, nodes: &[usize]) -> String {
        nodes
            .iter()
            .map(|&x| self.model.nodes[x].name.as_str())
            .collect::<Vec<_>>()
            .join(" → ")
    }

    /// A link with two determined nodes not joined by enforced link vectors: no later SOC
    /// can join them (every SOC segment ends at a node not yet determined), so the link's
    /// rigidity between them would never be imposed.
    pub(super) fn broken_link(&self, k: &Knowledge) -> Option<String> {
        for (v, (id, nodes)) in self.model.bodies.iter().enumerate() {
            // A slider's node is rigid with its block, not with its guide (the ground, or a
            // moving link the slider module never joins it on): left out where no SOC
            // joined it to another node of the body.
            let determined: Vec<usize> = nodes
                .iter()
                .copied()
                .filter(|&x| k.determined(x) && !(self.slides[x] && k.alone(v, x)))
                .collect();
            if let Some(&b) = determined
                .iter()
                .find(|&&b| !k.connected(v, determined[0], b))
            {
                return Some(format!(
                    "nodes {} and {} of link {id} are determined by different chains, so the link's rigidity between them is not imposed",
                    self.model.nodes[determined[0]].name, self.model.nodes[b].name
                ));
            }
        }
        None
    }

    /// Every node determined and every link rigid (no broken link): the sizing determines
    /// the whole mechanism.
    pub(super) fn complete(&self, k: &Knowledge) -> bool {
        (0..self.model.nodes.len()).all(|x| k.determined(x)) && self.broken_link(k).is_none()
    }
}

/// "dyad", "triad" or "m-link chain", for messages.
pub(super) fn chain_kind(m: usize) -> String {
    match m {
        1 => "single link".to_string(),
        2 => "dyad".to_string(),
        3 => "triad".to_string(),
        _ => format!("{m}-link chain"),
    }
}
