//! The fitness of a sized mechanism (section 4.2, eqs. 12 and 13):
//! F = F* + λ_L q_L + λ_T q_T + λ_A q_A.
//!
//! Definitions the paper leaves open, decided here:
//! * **C_H** is the diagonal of the bounding box of every node the problem defines (the
//!   guided nodes at every position, the prescribed joints, the allowed-space vertices);
//!   L_min = C_H/10, λ_L = λ_max/(2 C_H), λ_T = λ_max/2, λ_A = λ_max/C_H (the paper's).
//! * **Link size** (Fig. 7, F* is their sum): the length of the minimum spanning tree of
//!   the link's nodes at the reference position, its joints and (for a guided body) its
//!   guided point. For a bar it is its length; for a ternary plate the two shortest sides
//!   that connect its three joints, the material a designer would need. The ground is not
//!   a link to be built and does not count.
//! * **q_L**: the sum, over every pair of nodes of one body (the ground included), of the
//!   shortfall below L_min (the results contract's definition).
//! * **q_A**: the largest outer distance of any joint to its allowed region over the
//!   precision positions (guided points are the task, not the mechanism, and are left out).
//!   A joint's region is the allowed polygon; a floating prescribed joint's
//!   (`float_radius = r`) is also within its disc, radius r about the prescribed location,
//!   so its distance is the larger of the two outer distances. The disc applies with or
//!   without a polygon, and the forced bounds (`sizing::forced_violations`) take it where the
//!   positions force the pivot (a Burmester point at five positions).
//! * **q_T** (Fig. 8): the watched transmission angles are those of
//!   `linksyn_kinematics::position::transmission` (at every joint between two moving links,
//!   once per loop, between the lines to the joints that carry the loop's force on each
//!   link; not counted on the input link). Each signed angle ψ must keep the sign it has at
//!   the reference position and stay at least δ from 0 and from π: the admissible interval
//!   is [δ, π − δ] when ψ⁰ > 0 and [−π + δ, −δ] otherwise. q_T sums, over the watched
//!   angles, the largest distance of ψ outside the interval (radians). Here, at the
//!   precision positions ([`FitnessModel::evaluate`]); the search and the reported
//!   solutions take the largest along the whole motion instead
//!   ([`super::motion_search`], [`crate::motion`]), of which this is a lower bound.
//!   δ = 15° by default (`delta_deg`).
//!
//! **Sliders** (docs/prismatic.md): a prismatic joint's node S is a point of its block at
//! the block's pin, sliding along a line of its guide. The guide counts in F* by its length,
//! the stroke range (S's travel along the guide, largest minus smallest, over the precision
//! positions) plus the block's length, [`block_length`] = L_min (the ground guide too: it is
//! material to be built, unlike the frame). S is not a point of the guide and coincides with
//! the block's pin, so q_L leaves S out of every pair; instead a stroke range below L_min
//! counts as a shortfall. q_A counts S like any joint (at the positions here, along the motion
//! in `space_violation_continuous`), so the guide's used length lies in the allowed space.

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{Linkage, TransmissionJoint, in_body_frame, outside_interval};
use linksyn_topology::JointType;

use crate::chain_solver::SizedMechanism;
use crate::nodes::{NodeKind, NodeModel};
use crate::problem::{FloatDisc, Problem, outer_distance};
use crate::results::Violations;

/// The fitness terms of one mechanism.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// F = F* + Q.
    pub fitness: f64,
    /// F*, the summed link sizes.
    pub size: f64,
    /// q_L, q_T, q_A.
    pub violations: Violations,
}

/// Everything needed to evaluate mechanisms of one topology.
#[derive(Clone, Debug)]
pub struct FitnessModel {
    /// Node indices of each body (by vertex of the occurrence).
    pub bodies: Vec<Vec<usize>>,
    /// Whether each vertex is the ground.
    pub is_ground: Vec<bool>,
    /// Joint nodes (for q_A).
    pub joints: Vec<usize>,
    /// Joints watched by q_T.
    pub transmission: Vec<TransmissionJoint>,
    /// The allowed-space polygon.
    pub polygon: Option<Vec<[f64; 2]>>,
    /// The floating joints' nodes and discs.
    pub floats: Vec<(usize, FloatDisc)>,
    /// L_min.
    pub l_min: f64,
    /// λ_L, λ_T, λ_A.
    pub lambdas: [f64; 3],
    /// δ, radians.
    pub delta: f64,
    /// The prismatic joints' nodes.
    pub sliders: Vec<usize>,
    /// Per slider of a moving guide: the node, the guide's origin node and its vertex (the
    /// stroke is taken in the guide's frame, `alternative::linkage::guide_travel`).
    pub moving_guides: Vec<(usize, usize, usize)>,
}

/// The length of a slider's block along its guide: L_min, the shortest link the problem
/// admits (drawn so; counted in the guide's length).
pub fn block_length(l_min: f64) -> f64 {
    l_min
}

/// A slider node's stroke range over the precision positions: its largest minus its
/// smallest travel along the line of its positions (0 when it does not move).
pub fn stroke_range(positions: &[Complex]) -> f64 {
    let Some(u) = linksyn_kinematics::position::guide_direction(positions) else {
        return 0.0;
    };
    let u = u / u.norm();
    let along = positions.iter().map(|p| (u.conj() * (p - positions[0])).re);
    let (lo, hi) = along.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
        (lo.min(s), hi.max(s))
    });
    hi - lo
}

/// The floating joints of a node model: their nodes and discs.
pub fn floats_of(model: &NodeModel) -> Vec<(usize, FloatDisc)> {
    (0..model.nodes.len())
        .filter_map(|i| Some((i, model.nodes[i].float?)))
        .collect()
}

/// The largest distance of a floating joint outside its disc, over the positions that
/// `positions(node)` gives (0 without floating joints): their share of q_A.
pub fn float_excess<I: Iterator<Item = Complex>>(
    floats: &[(usize, FloatDisc)],
    positions: impl Fn(usize) -> I,
) -> f64 {
    floats
        .iter()
        .flat_map(|(i, d)| positions(*i).map(|c| d.excess([c.re, c.im])))
        .fold(0.0, f64::max)
}

impl FitnessModel {
    /// The model for an occurrence of a problem, with its watched transmission angles.
    pub fn new(problem: &Problem, model: &NodeModel, watched: &[TransmissionJoint]) -> Self {
        let c_h = problem.characteristic_length();
        let lambda_max = problem.sizing.lambda_max;
        let ground = problem.ground().id;
        let bodies: Vec<Vec<usize>> = model.bodies.iter().map(|(_, n)| n.clone()).collect();
        let is_joint = |i: usize| matches!(model.nodes[i].kind, NodeKind::Joint { .. });
        FitnessModel {
            is_ground: model.bodies.iter().map(|(id, _)| *id == ground).collect(),
            joints: (0..model.nodes.len()).filter(|&i| is_joint(i)).collect(),
            bodies,
            transmission: watched.to_vec(),
            polygon: problem.allowed_space.clone(),
            floats: floats_of(model),
            l_min: c_h / 10.0,
            lambdas: [lambda_max / (2.0 * c_h), lambda_max / 2.0, lambda_max / c_h],
            delta: problem.sizing.delta,
            sliders: (0..model.nodes.len())
                .filter(|&i| {
                    matches!(
                        model.nodes[i].kind,
                        NodeKind::Joint {
                            kind: JointType::Prismatic,
                            ..
                        }
                    )
                })
                .collect(),
            moving_guides: Vec::new(),
        }
    }

    /// The model with the sliders on moving guides of `linkage` taken in their guides'
    /// frames.
    pub fn with_guides_of(mut self, linkage: Option<&Linkage>) -> Self {
        self.moving_guides = linkage
            .into_iter()
            .flat_map(|l| {
                l.sliders.iter().filter_map(|s| {
                    let origin = *l.bodies[s.guide].nodes.first()?;
                    (s.guide != l.ground).then_some((s.node, origin, s.guide))
                })
            })
            .collect();
        self
    }

    /// A slider node's stroke range over the precision positions, in its guide's frame.
    fn stroke_of(&self, m: &SizedMechanism, s: usize) -> f64 {
        match self.moving_guides.iter().find(|g| g.0 == s) {
            Some(&(_, o, v)) => stroke_range(&in_body_frame(
                &m.positions[s],
                Some((&m.positions[o], &m.rotations[v])),
            )),
            None => stroke_range(&m.positions[s]),
        }
    }

    /// Evaluates a mechanism.
    pub fn evaluate(&self, m: &SizedMechanism) -> Evaluation {
        let p = &m.positions;
        let size: f64 = self
            .bodies
            .iter()
            .zip(&self.is_ground)
            .filter(|(_, g)| !**g)
            .map(|(nodes, _)| {
                spanning_tree_length(&nodes.iter().map(|&i| p[i][0]).collect::<Vec<_>>())
            })
            .sum::<f64>()
            + self
                .sliders
                .iter()
                .map(|&s| self.stroke_of(m, s) + block_length(self.l_min))
                .sum::<f64>();
        let violations = Violations {
            min_length: self.min_length_term(m, |_| true),
            transmission: self.transmission_term(m, |_| true),
            space: self.space_term(m, |_| true),
        };
        let e = Evaluation {
            fitness: 0.0,
            size,
            violations,
        };
        self.with_transmission(e, violations.transmission)
    }

    /// q_L over the node pairs for which `keep(node)` holds for both nodes, and the stroke
    /// ranges of the sliders whose node `keep`s (a slider's node is in no pair).
    pub fn min_length_term(&self, m: &SizedMechanism, keep: impl Fn(usize) -> bool) -> f64 {
        let kept = |x: usize| keep(x) && !self.sliders.contains(&x);
        let mut q = 0.0;
        for nodes in &self.bodies {
            for (x, &a) in nodes.iter().enumerate() {
                for &b in &nodes[x + 1..] {
                    if kept(a) && kept(b) {
                        q += (self.l_min - (m.positions[a][0] - m.positions[b][0]).norm()).max(0.0);
                    }
                }
            }
        }
        for &s in self.sliders.iter().filter(|&&s| keep(s)) {
            q += (self.l_min - self.stroke_of(m, s)).max(0.0);
        }
        q
    }

    /// q_A over the joints for which `keep(node)` holds.
    pub fn space_term(&self, m: &SizedMechanism, keep: impl Fn(usize) -> bool) -> f64 {
        let polygon = self.polygon.as_ref().map_or(0.0, |poly| {
            self.joints
                .iter()
                .filter(|&&i| keep(i))
                .flat_map(|&i| {
                    m.positions[i]
                        .iter()
                        .map(|c| outer_distance(poly, [c.re, c.im]))
                })
                .fold(0.0, f64::max)
        });
        let kept: Vec<(usize, FloatDisc)> = self
            .floats
            .iter()
            .filter(|(i, _)| keep(*i))
            .copied()
            .collect();
        polygon.max(float_excess(&kept, |i| m.positions[i].iter().copied()))
    }

    /// q_T at the precision positions over the counted watched angles whose three nodes
    /// all satisfy `keep`: for each, the largest distance outside its interval.
    pub fn transmission_term(&self, m: &SizedMechanism, keep: impl Fn(usize) -> bool) -> f64 {
        self.transmission
            .iter()
            .filter(|t| !t.on_input && keep(t.node) && keep(t.through.0) && keep(t.through.1))
            .fold(0.0, |q, t| q + outside_at_positions(t, m, self.delta))
    }

    /// The evaluation with q_T replaced by `transmission` (q_T along the motion).
    pub fn with_transmission(&self, e: Evaluation, transmission: f64) -> Evaluation {
        let violations = Violations {
            transmission,
            ..e.violations
        };
        let [ll, lt, la] = self.lambdas;
        Evaluation {
            fitness: e.size
                + ll * violations.min_length
                + lt * violations.transmission
                + la * violations.space,
            size: e.size,
            violations,
        }
    }
}

/// The largest distance of a watched angle outside its admissible interval (margin
/// `delta`) over the precision positions of `m`.
/// At a slider, the angle is taken against the normal of this mechanism's guide
/// ([`TransmissionJoint::oriented`]).
pub fn outside_at_positions(t: &TransmissionJoint, m: &SizedMechanism, delta: f64) -> f64 {
    let t = t.oriented(&m.positions);
    let psi = |j: usize| {
        t.signed_angle_of(|n| Some(m.positions[n][j]))
            .unwrap_or(0.0)
    };
    let sign = psi(0);
    (0..m.positions[t.node].len())
        .map(|j| outside_interval(psi(j), sign, delta))
        .fold(0.0, f64::max)
}

/// Length of the minimum spanning tree of points (Prim's algorithm; a handful of points).
pub fn spanning_tree_length(points: &[Complex]) -> f64 {
    let n = points.len();
    if n < 2 {
        return 0.0;
    }
    let mut in_tree = vec![false; n];
    let mut best = vec![f64::INFINITY; n];
    best[0] = 0.0;
    let mut total = 0.0;
    for _ in 0..n {
        let (u, _) = (0..n).filter(|&i| !in_tree[i]).map(|i| (i, best[i])).fold(
            (usize::MAX, f64::INFINITY),
            |acc, x| {
                if x.1 < acc.1 { x } else { acc }
            },
        );
        if u == usize::MAX {
            break;
        }
        in_tree[u] = true;
        total += best[u];
        for v in 0..n {
            if !in_tree[v] {
                best[v] = best[v].min((points[u] - points[v]).norm());
            }
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spanning_trees_of_bars_and_plates() {
        let c = |x, y| Complex::new(x, y);
        assert_eq!(spanning_tree_length(&[c(0.0, 0.0), c(3.0, 4.0)]), 5.0);
        // Right triangle 3-4-5: the two shorter sides.
        assert_eq!(
            spanning_tree_length(&[c(0.0, 0.0), c(3.0, 0.0), c(0.0, 4.0)]),
            7.0
        );
        assert_eq!(spanning_tree_length(&[c(1.0, 1.0)]), 0.0);
    }
}
