//! What limits a design (issue 15): for each bound above zero, the part the precision
//! positions force and the smallest changes to the problem that lift it.
//!
//! The bounds (`sizing::forced_violations`) say *that* no choice of the variables meets a
//! constraint; the designer's next question is what to change. The forced nodes depend on
//! prescribed data only (see `ChainSolver::forced_nodes`), so each change can be computed
//! without sizing again: a prescribed ground pivot moved over a grid ([`region`]), the
//! allowed polygon enlarged ([`offset`]), the largest L_min the forced lengths allow.
//! [`summary`] words the problem-level conclusion.

pub mod offset;
pub mod region;
pub mod summary;

use std::collections::BTreeSet;

use linksyn_kinematics::Complex;

use crate::alternative::Alternative;
use crate::chain_solver::SizedMechanism;
use crate::nodes::NodeKind;
use crate::problem::outer_distance;
use crate::results::{ForcedAngle, ForcedOutside, ForcedShort, Limits, Violations};
use crate::sizing::fitness::outside_at_positions;

/// Forced node positions (`None`: not forced), as `ChainSolver::solve_forced` gives them.
pub type ForcedPositions = Vec<Option<Vec<Complex>>>;

/// What limits `alt`, whose bounds are `bounds`, for the branch combinations of its
/// solutions (`combinations`); `None` when every bound is zero.
pub fn analyse(
    alt: &Alternative<'_>,
    combinations: &[Vec<usize>],
    bounds: &Violations,
) -> Option<Limits> {
    if bounds.space <= 0.0 && bounds.min_length <= 0.0 && bounds.transmission <= 0.0 {
        return None;
    }
    let solved: Vec<(Vec<usize>, ForcedPositions)> = combinations
        .iter()
        .filter_map(|b| Some((b.clone(), alt.solver().solve_forced(b).ok()?)))
        .collect();
    // The combination with the least forced space violation: the bound's own.
    let (_, pos) = solved
        .iter()
        .min_by(|a, b| forced_space(alt, &a.1).total_cmp(&forced_space(alt, &b.1)))?;
    let mut limits = Limits::default();
    if bounds.space > 0.0 {
        limits.outside = outside_joints(alt, pos);
        let pivots = pivots_of(alt, &limits.outside);
        limits.pivot_regions = pivots
            .iter()
            .filter_map(|&k| region::pivot_region(alt, k, &solved))
            .collect();
        limits.polygon_offset = offset::enlarged_polygon(alt, pos);
    }
    if bounds.min_length > 0.0 {
        let (short, largest) = short_pairs(alt, pos);
        limits.short = short;
        limits.largest_l_min = largest;
    }
    if bounds.transmission > 0.0 {
        limits.inverted = inverted_angles(alt, pos);
    }
    Some(limits)
}

/// The joint nodes of the alternative.
fn is_joint(alt: &Alternative<'_>, i: usize) -> bool {
    matches!(alt.model.nodes[i].kind, NodeKind::Joint { .. })
}

/// How far joint node `i` at `c` lies outside its region: the allowed polygon and, for a
/// floating joint, its disc (the larger of the two, as in q_A; 0 inside both).
fn excess(alt: &Alternative<'_>, i: usize, c: Complex) -> f64 {
    let p = [c.re, c.im];
    let polygon = alt
        .problem
        .allowed_space
        .as_ref()
        .map_or(0.0, |poly| outer_distance(poly, p));
    let disc = alt.model.nodes[i].float.map_or(0.0, |d| d.excess(p));
    polygon.max(disc)
}

/// The largest distance of a forced joint outside its region (the allowed polygon, a
/// floating joint's disc; 0 without either).
pub fn forced_space(alt: &Alternative<'_>, pos: &ForcedPositions) -> f64 {
    pos.iter()
        .enumerate()
        .filter(|(i, _)| is_joint(alt, *i))
        .filter_map(|(i, p)| Some((i, p.as_ref()?)))
        .flat_map(|(i, p)| p.iter().map(move |&c| excess(alt, i, c)))
        .fold(0.0, f64::max)
}

/// Every forced joint outside its region (the polygon, a floating joint's disc), at its
/// worst position, worst first.
fn outside_joints(alt: &Alternative<'_>, pos: &ForcedPositions) -> Vec<ForcedOutside> {
    let mut out: Vec<ForcedOutside> = Vec::new();
    for (i, p) in pos.iter().enumerate() {
        let Some(p) = p.as_ref().filter(|_| is_joint(alt, i)) else {
            continue;
        };
        let (j, by) =
            p.iter()
                .map(|&c| excess(alt, i, c))
                .enumerate()
                .fold(
                    (0, 0.0),
                    |best, (j, d)| if d > best.1 { (j, d) } else { best },
                );
        if by > 0.0 {
            let (nodes, rotations) = dependencies(alt, i);
            out.push(ForcedOutside {
                joint: alt.model.nodes[i].name.clone(),
                position: j,
                by,
                at: [p[j].re, p[j].im],
                prescribed_nodes: nodes,
                prescribed_rotations: rotations,
            });
        }
    }
    out.sort_by(|a, b| b.by.total_cmp(&a.by).then(a.joint.cmp(&b.joint)));
    out
}

/// The prescribed data a forced node follows from: (prescribed node names, names of the
/// bodies whose prescribed rotations enter), traced through the forced SOCs in order.
pub fn dependencies(alt: &Alternative<'_>, node: usize) -> (Vec<String>, Vec<String>) {
    let problem = alt.problem;
    let n_nodes = alt.model.nodes.len();
    // Dependencies as (node indices, body ids).
    let mut of_node: Vec<Option<(BTreeSet<usize>, BTreeSet<u32>)>> = (0..n_nodes)
        .map(|i| {
            alt.initial.positions[i]
                .is_some()
                .then(|| (BTreeSet::from([i]), BTreeSet::new()))
        })
        .collect();
    let ground = problem.ground().id;
    let occ = alt.occurrence;
    let mut of_rotation: Vec<Option<BTreeSet<u32>>> = occ
        .link_ids
        .iter()
        .zip(&alt.initial.rotations)
        .map(|(&id, r)| {
            r.as_ref()
                .map(|_| BTreeSet::from_iter((id != ground).then_some(id)))
        })
        .collect();
    for (soc, forced) in alt
        .decomposition
        .socs
        .iter()
        .zip(alt.solver().forced_socs())
    {
        if !forced {
            continue;
        }
        let (mut nodes, mut bodies) = (BTreeSet::new(), BTreeSet::new());
        let ends = [soc.nodes[0], soc.nodes[soc.links.len()]];
        for e in ends {
            if let Some((n, b)) = &of_node[e] {
                nodes.extend(n);
                bodies.extend(b);
            }
        }
        let verts: Vec<usize> = soc.links.iter().filter_map(|&l| occ.vertex(l)).collect();
        for &v in &verts {
            if let Some(b) = &of_rotation[v] {
                bodies.extend(b);
            }
        }
        for &x in &soc.nodes {
            of_node[x].get_or_insert_with(|| (nodes.clone(), bodies.clone()));
        }
        for &v in &verts {
            of_rotation[v].get_or_insert_with(|| bodies.clone());
        }
    }
    let (nodes, bodies) = of_node[node].clone().unwrap_or_default();
    (
        nodes
            .into_iter()
            .map(|i| alt.model.nodes[i].name.clone())
            .collect(),
        bodies
            .into_iter()
            .map(|id| problem.body(id).map_or(id.to_string(), |b| b.name.clone()))
            .collect(),
    )
}

/// The prescribed ground pivots (indices into `problem.joints`) the outside joints
/// depend on.
fn pivots_of(alt: &Alternative<'_>, outside: &[ForcedOutside]) -> Vec<usize> {
    let ground = alt.problem.ground().id;
    let names: BTreeSet<&str> = outside
        .iter()
        .flat_map(|o| o.prescribed_nodes.iter().map(String::as_str))
        .collect();
    alt.problem
        .joints
        .iter()
        .enumerate()
        .filter(|(_, j)| j.bodies.contains(&ground) && names.contains(j.name.as_str()))
        .map(|(k, _)| k)
        .collect()
}

/// Pairs of forced nodes of one body closer than L_min, and the shortest distance between
/// forced nodes of one body.
fn short_pairs(alt: &Alternative<'_>, pos: &ForcedPositions) -> (Vec<ForcedShort>, Option<f64>) {
    let l_min = alt.problem.l_min();
    let mut short = Vec::new();
    let mut shortest: Option<f64> = None;
    for (body, nodes) in &alt.model.bodies {
        for (x, &a) in nodes.iter().enumerate() {
            for &b in &nodes[x + 1..] {
                let (Some(pa), Some(pb)) = (&pos[a], &pos[b]) else {
                    continue;
                };
                let length = (pa[0] - pb[0]).norm();
                shortest = Some(shortest.map_or(length, |s| s.min(length)));
                if length < l_min {
                    short.push(ForcedShort {
                        body: *body,
                        nodes: [
                            alt.model.nodes[a].name.clone(),
                            alt.model.nodes[b].name.clone(),
                        ],
                        length,
                    });
                }
            }
        }
    }
    (short, shortest)
}

/// Watched angles with three forced nodes outside their interval.
fn inverted_angles(alt: &Alternative<'_>, pos: &ForcedPositions) -> Vec<ForcedAngle> {
    let n = alt.problem.precision_positions;
    let m = SizedMechanism {
        positions: pos
            .iter()
            .map(|p| p.clone().unwrap_or_else(|| vec![Complex::new(0.0, 0.0); n]))
            .collect(),
        rotations: Vec::new(),
    };
    let forced = |i: usize| pos[i].is_some();
    alt.watched
        .iter()
        .filter(|t| !t.on_input && forced(t.node) && forced(t.through.0) && forced(t.through.1))
        .map(|t| ForcedAngle {
            joint: alt.model.nodes[t.node].name.clone(),
            by: outside_at_positions(t, &m, alt.problem.sizing.delta),
        })
        .filter(|a| a.by > 0.0)
        .collect()
}
