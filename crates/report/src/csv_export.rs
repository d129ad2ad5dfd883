//! CSV for building and comparing: one solution's build sheet (link lengths, ground pivots,
//! input angles) and the ranking of a run. Written with the `csv` crate, so that names with
//! commas or quotes stay one field.

use linksyn_synthesis::build_data::{classical_name, ground_pivots, guides, link_lengths};
use linksyn_synthesis::results::{Results, Solution};

fn write_rows(header: &[&str], rows: Vec<Vec<String>>) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header).expect("writing to memory");
    for r in rows {
        w.write_record(&r).expect("writing to memory");
    }
    String::from_utf8(w.into_inner().expect("writing to memory")).expect("CSV of UTF-8 text")
}

fn num(x: f64) -> String {
    format!("{x}")
}

/// The build sheet of a solution: rows `length` (a pair of nodes of one link and their
/// distance), `pivot` (a ground pivot and its coordinates), `guide` (a slider: its guide body,
/// the node, the guide's length in `value`, its point at position 0 in `x`, `y`; the
/// direction and travel are in `results.json`) and `input_deg` (the input angle at each
/// precision position, degrees from position 0), in problem units.
pub fn solution_csv(solution: &Solution) -> String {
    let mut rows = Vec::new();
    for l in link_lengths(solution) {
        rows.push(vec![
            "length".into(),
            l.body.to_string(),
            l.body_name,
            l.from,
            l.to,
            String::new(),
            num(l.length),
            String::new(),
            String::new(),
        ]);
    }
    let ground = solution.ground().map_or(0, |b| b.id);
    for (node, p) in ground_pivots(solution) {
        rows.push(vec![
            "pivot".into(),
            ground.to_string(),
            "ground".into(),
            node,
            String::new(),
            String::new(),
            String::new(),
            num(p[0]),
            num(p[1]),
        ]);
    }
    for g in guides(solution) {
        rows.push(vec![
            "guide".into(),
            g.guide.to_string(),
            String::new(),
            g.node.clone(),
            String::new(),
            String::new(),
            num(g.length()),
            num(g.point[0]),
            num(g.point[1]),
        ]);
    }
    for (j, a) in solution.input.angles_deg.iter().enumerate() {
        rows.push(vec![
            "input_deg".into(),
            String::new(),
            String::new(),
            solution.input.joint.clone(),
            String::new(),
            j.to_string(),
            num(*a),
            String::new(),
            String::new(),
        ]);
    }
    write_rows(
        &[
            "item",
            "link",
            "link_name",
            "node_a",
            "node_b",
            "position",
            "value",
            "x",
            "y",
        ],
        rows,
    )
}

/// The ranking of a run: one row per alternative in the file's order (best first), its best
/// solution's fitness, terms and defects beside the bounds, and the topology's classical name.
pub fn ranking_csv(results: &Results) -> String {
    let rows = results
        .alternatives
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let best = a.solutions.first();
            let ground = best.and_then(Solution::ground).map_or(0, |b| b.id);
            let opt = |f: &dyn Fn(&Solution) -> String| best.map_or(String::new(), f);
            vec![
                (i + 1).to_string(),
                a.id.to_string(),
                a.links.to_string(),
                a.status.to_string(),
                classical_name(&a.edges, ground).unwrap_or_default(),
                opt(&|s| num(s.fitness)),
                opt(&|s| num(s.size)),
                opt(&|s| num(s.violations.min_length)),
                opt(&|s| num(s.violations.transmission)),
                opt(&|s| num(s.violations.space)),
                num(a.bounds.min_length),
                num(a.bounds.transmission),
                num(a.bounds.space),
                opt(&|s| s.defects.is_empty().to_string()),
                opt(&|s| s.min_transmission_deg.map_or(String::new(), num)),
                opt(&|s| {
                    s.min_transmission_at
                        .as_ref()
                        .map_or(String::new(), |t| t.joint.clone())
                }),
            ]
        })
        .collect();
    write_rows(
        &[
            "rank",
            "alternative",
            "links",
            "status",
            "topology",
            "fitness",
            "size",
            "min_length",
            "transmission",
            "space",
            "bound_min_length",
            "bound_transmission",
            "bound_space",
            "defect_free",
            "min_transmission_deg",
            "min_transmission_joint",
        ],
        rows,
    )
}
