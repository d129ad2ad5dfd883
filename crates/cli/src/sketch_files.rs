//! `--out DIR` of `linksyn topologies`: per occurrence an SVG of its graph and a schematic
//! sketch, and an index page that shows them all.

use std::fmt::Write as _;
use std::path::Path;

use linksyn_report::sketch::{SketchLink, SketchNode, place_nodes, sketch_svg};
use linksyn_report::topology_graph::graph_svg;
use linksyn_synthesis::Problem;
use linksyn_synthesis::nodes::{NodeKind, NodeModel};
use linksyn_synthesis::number_synthesis::{NumberSynthesis, Occurrence};

use crate::output::write_atomic;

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

/// Writes the graph and sketch of every occurrence and `index.html`.
pub fn write_topologies(
    dir: &Path,
    problem: &Problem,
    result: &NumberSynthesis,
) -> anyhow::Result<()> {
    let mut index = String::new();
    let _ = write!(
        index,
        "<!doctype html><html><head><meta charset=\"utf-8\"><title>{0} topologies</title>\
         <style>body{{font-family:sans-serif}} figure{{display:inline-block;margin:8px;border:1px solid #ccc}}</style>\
         </head><body><h1>{0}: {1} topologies</h1>",
        linksyn_report::svg::escape(&problem.name),
        result.occurrences.len()
    );
    for o in &result.occurrences {
        let labels: Vec<String> = o.link_ids.iter().map(u32::to_string).collect();
        let prescribed: Vec<bool> = (0..o.links()).map(|v| v < o.prescribed).collect();
        let graph_name = format!("occurrence-{:03}-graph.svg", o.id);
        let sketch_name = format!("occurrence-{:03}-sketch.svg", o.id);
        let title = format!(
            "mechanism {}: {} links, {} joints",
            o.id,
            o.links(),
            o.joints()
        );
        write_atomic(
            &dir.join(&graph_name),
            graph_svg(&title, &o.matrix, &labels, &prescribed).as_bytes(),
        )?;
        write_atomic(
            &dir.join(&sketch_name),
            occurrence_sketch(problem, o).as_bytes(),
        )?;
        let _ = write!(
            index,
            "<figure><img src=\"{graph_name}\" width=\"320\"><img src=\"{sketch_name}\" width=\"400\"><figcaption>{title}</figcaption></figure>"
        );
    }
    index.push_str("</body></html>\n");
    write_atomic(&dir.join("index.html"), index.as_bytes())
}
