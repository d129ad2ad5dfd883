//! `--out DIR` of `linksyn topologies`: per occurrence an SVG of its graph and a schematic
//! sketch, and an index page that shows them all.

use std::fmt::Write as _;
use std::path::Path;

use linksyn_report::occurrence_sketch::occurrence_sketch;
use linksyn_report::topology_graph::graph_svg;
use linksyn_synthesis::Problem;
use linksyn_synthesis::number_synthesis::NumberSynthesis;

use crate::output::write_atomic;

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
