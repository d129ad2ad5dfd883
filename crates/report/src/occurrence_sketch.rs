//! The schematic sketch of an occurrence of the number synthesis: its nodes (prescribed
//! ones at their coordinates), links, ground pivots and guided points, before any sizing.

use linksyn_synthesis::Problem;
use linksyn_synthesis::nodes::{NodeKind, NodeModel};
use linksyn_synthesis::number_synthesis::Occurrence;

use crate::sketch::{SketchLink, SketchNode, place_nodes, sketch_svg};

/// The sketch of one occurrence (prescribed nodes at their coordinates).
pub fn occurrence_sketch(problem: &Problem, o: &Occurrence) -> String {
    let ground = problem.ground().id;
    let model = NodeModel::new(problem, o);
    let nodes: Vec<SketchNode> = model
        .nodes
        .iter()
        .map(|n| SketchNode {
            name: n.name.clone(),
            fixed: n.reference.map(|p| (p[0], p[1])),
            guided_point: matches!(n.kind, NodeKind::GuidedPoint { .. }),
            ground_pivot: n.is_on(ground) && matches!(n.kind, NodeKind::Joint { .. }),
        })
        .collect();
    let links: Vec<SketchLink> = model
        .bodies
        .iter()
        .enumerate()
        .map(|(v, (id, idx))| SketchLink {
            label: format!("L{id}"),
            ground: *id == ground,
            prescribed: v < o.prescribed,
            nodes: idx.clone(),
        })
        .collect();
    let positions = place_nodes(&nodes, &links);
    let space: Option<Vec<(f64, f64)>> = problem
        .allowed_space
        .as_ref()
        .map(|a| a.iter().map(|p| (p[0], p[1])).collect());
    sketch_svg(
        &format!("{} — mechanism {}", problem.name, o.id),
        &nodes,
        &links,
        &positions,
        space.as_deref(),
    )
}
