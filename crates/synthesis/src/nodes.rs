//! The nodes of a mechanism: its joints and guided points, named as in `results.json`.
//!
//! Every joint is a node: a prescribed joint keeps its name from the problem file ("E4"), a
//! synthesized joint to the ground is the pivot `P<k>` of link k, any other joint between
//! links a < b is `J<a>_<b>`. Every guided body adds its guided point ("N1") as a node of
//! its own, even where it would coincide with a joint. A body's nodes are its joints and,
//! for a guided body, its guided point.
//!
//! A floating prescribed joint (`float_radius`) keeps its name but has no reference
//! position: the decomposition and the sizing treat it as a new ground pivot, and its disc
//! ([`Node::float`]) bounds where it may end.

use linksyn_topology::JointType;

use crate::number_synthesis::Occurrence;
use crate::problem::{FloatDisc, Point, Problem};

/// What a node is.
#[derive(Clone, Debug, PartialEq)]
pub enum NodeKind {
    /// A kinematic pair between two bodies (ids, smaller first).
    Joint {
        /// The two bodies.
        bodies: [u32; 2],
        /// The pair's type.
        kind: JointType,
        /// Whether the problem prescribes it (with its location).
        prescribed: bool,
    },
    /// The guided point of a guided body.
    GuidedPoint {
        /// The guided body.
        body: u32,
    },
}

/// One node of the mechanism.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Name as in `results.json`.
    pub name: String,
    /// Joint or guided point.
    pub kind: NodeKind,
    /// Coordinates in the reference position, where the problem gives them (not for a
    /// floating joint: its location is sized).
    pub reference: Option<Point>,
    /// A floating prescribed joint's disc (its prescribed location and radius).
    pub float: Option<FloatDisc>,
}

impl Node {
    /// Whether the node is a joint with the ground (`ground` is the ground's id).
    pub fn is_on(&self, body: u32) -> bool {
        match &self.kind {
            NodeKind::Joint { bodies, .. } => bodies.contains(&body),
            NodeKind::GuidedPoint { body: b } => *b == body,
        }
    }
}

/// The nodes of an occurrence and, per body, which nodes it carries.
#[derive(Clone, Debug)]
pub struct NodeModel {
    /// Every node: joints in the order of the occurrence's edges, then guided points.
    pub nodes: Vec<Node>,
    /// `(body id, node indices)` for every body, in the order of the occurrence's link ids.
    pub bodies: Vec<(u32, Vec<usize>)>,
}

impl NodeModel {
    /// The nodes of `occurrence` for `problem`.
    pub fn new(problem: &Problem, occurrence: &Occurrence) -> Self {
        let ground = problem.ground().id;
        let mut nodes = Vec::new();
        for (a, b, kind) in occurrence.typed_edges() {
            let prescribed = problem.joints.iter().find(|j| {
                let mut p = j.bodies;
                p.sort_unstable();
                p == [a, b]
            });
            let (name, reference) = match prescribed {
                Some(j) if j.float_radius.is_some() => (j.name.clone(), None),
                Some(j) => (j.name.clone(), Some(j.location)),
                None if a == ground => (format!("P{b}"), None),
                None if b == ground => (format!("P{a}"), None),
                None => (format!("J{a}_{b}"), None),
            };
            nodes.push(Node {
                name,
                kind: NodeKind::Joint {
                    bodies: [a, b],
                    kind,
                    prescribed: prescribed.is_some(),
                },
                reference,
                float: prescribed.and_then(|j| j.float_disc()),
            });
        }
        for body in problem.guided_bodies() {
            let task = body.task().expect("guided bodies have tasks");
            nodes.push(Node {
                name: task.node.clone(),
                kind: NodeKind::GuidedPoint { body: body.id },
                reference: Some(task.reference),
                float: None,
            });
        }
        let bodies = occurrence
            .link_ids
            .iter()
            .map(|&id| {
                (
                    id,
                    (0..nodes.len()).filter(|&i| nodes[i].is_on(id)).collect(),
                )
            })
            .collect();
        NodeModel { nodes, bodies }
    }

    /// Index of the node with the given name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.nodes.iter().position(|n| n.name == name)
    }

    /// The nodes of body `id`.
    pub fn nodes_of(&self, id: u32) -> &[usize] {
        self.bodies
            .iter()
            .find(|(b, _)| *b == id)
            .map_or(&[], |(_, n)| n.as_slice())
    }
}
