//! DXF export of a sized mechanism at one precision position.
//!
//! Written by hand, as ASCII DXF R12 (AC1009): the oldest widely read version, opened by
//! every CAD program, and for LINE and CIRCLE entities on named layers it is a few group
//! codes each, so a DXF crate would add a dependency for no gain. The file has the HEADER
//! (version, extents), TABLES (the CONTINUOUS line type and one LAYER per body), ENTITIES
//! and EOF sections. Coordinates are the results' own, in problem units, at full precision.
//!
//! Per body, on its layer (`L0_ground`, `L1_flap`, `L5`): a LINE per edge of the convex hull
//! of its nodes (a single LINE for a bar), a POINT at a guided point. Per joint, a CIRCLE of
//! radius 2 % of the mechanism's size (the diagonal of its bounding box at that position),
//! on the ground's layer for a ground pivot, else on the layer of the joint's first body.
//! The ground body gets no lines: it is the frame, drawn by its pivots.

use std::collections::HashMap;
use std::fmt::Write;

use linksyn_synthesis::results::{BodyOut, Role, Solution};

use crate::sketch::convex_hull;

/// The layer name of a body: `L<id>` and `_<name>` when it has a name (the ground's name is
/// `ground` when it has none), characters other than ASCII letters, digits, `-` and `_`
/// replaced by `_`.
pub fn layer_name(body: &BodyOut) -> String {
    let name = match (&body.name, body.role) {
        (Some(n), _) => Some(n.as_str()),
        (None, Role::Ground) => Some("ground"),
        _ => None,
    };
    let raw = match name {
        Some(n) => format!("L{}_{n}", body.id),
        None => format!("L{}", body.id),
    };
    raw.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// A coordinate at full precision, always with a decimal point.
fn real(x: f64) -> String {
    let s = format!("{x}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

fn pair(out: &mut String, code: i32, value: &str) {
    let _ = writeln!(out, "{code:>3}\n{value}");
}

/// The mechanism at precision position `position` (0-based) as an ASCII DXF R12 file.
pub fn solution_dxf(solution: &Solution, position: usize) -> String {
    let at: HashMap<&str, [f64; 2]> = solution
        .nodes
        .iter()
        .filter_map(|n| n.positions.get(position).map(|&p| (n.name.as_str(), p)))
        .collect();
    let pts: Vec<[f64; 2]> = at.values().copied().collect();
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in &pts {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    if pts.is_empty() {
        (x0, y0, x1, y1) = (0.0, 0.0, 0.0, 0.0);
    }
    let diagonal = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt();
    let radius = if diagonal > 0.0 {
        0.02 * diagonal
    } else {
        0.01
    };
    let ground: Option<u32> = solution.ground().map(|b| b.id);
    let layers: HashMap<u32, String> = solution
        .bodies
        .iter()
        .map(|b| (b.id, layer_name(b)))
        .collect();
    let mut out = String::new();
    header(
        &mut out,
        [x0 - radius, y0 - radius],
        [x1 + radius, y1 + radius],
    );
    tables(&mut out, solution, &layers, ground);
    entities(&mut out, solution, &at, &layers, ground, radius);
    pair(&mut out, 0, "EOF");
    out
}

/// The HEADER section: version and drawing extents.
fn header(out: &mut String, min: [f64; 2], max: [f64; 2]) {
    pair(out, 0, "SECTION");
    pair(out, 2, "HEADER");
    pair(out, 9, "$ACADVER");
    pair(out, 1, "AC1009");
    pair(out, 9, "$INSBASE");
    for (c, v) in [(10, 0.0), (20, 0.0), (30, 0.0)] {
        pair(out, c, &real(v));
    }
    pair(out, 9, "$EXTMIN");
    for (c, v) in [(10, min[0]), (20, min[1]), (30, 0.0)] {
        pair(out, c, &real(v));
    }
    pair(out, 9, "$EXTMAX");
    for (c, v) in [(10, max[0]), (20, max[1]), (30, 0.0)] {
        pair(out, c, &real(v));
    }
    pair(out, 0, "ENDSEC");
}

/// The TABLES section: the line type and one layer per body.
fn tables(
    out: &mut String,
    solution: &Solution,
    layers: &HashMap<u32, String>,
    ground: Option<u32>,
) {
    pair(out, 0, "SECTION");
    pair(out, 2, "TABLES");
    pair(out, 0, "TABLE");
    pair(out, 2, "LTYPE");
    pair(out, 70, "1");
    pair(out, 0, "LTYPE");
    pair(out, 2, "CONTINUOUS");
    pair(out, 70, "0");
    pair(out, 3, "Solid line");
    pair(out, 72, "65");
    pair(out, 73, "0");
    pair(out, 40, "0.0");
    pair(out, 0, "ENDTAB");
    pair(out, 0, "TABLE");
    pair(out, 2, "LAYER");
    pair(out, 70, &solution.bodies.len().to_string());
    for (i, b) in solution.bodies.iter().enumerate() {
        pair(out, 0, "LAYER");
        pair(out, 2, &layers[&b.id]);
        pair(out, 70, "0");
        // ACI colours 1..=6 (red, yellow, green, cyan, blue, magenta), white for the ground.
        let colour = if Some(b.id) == ground { 7 } else { 1 + i % 6 };
        pair(out, 62, &colour.to_string());
        pair(out, 6, "CONTINUOUS");
    }
    pair(out, 0, "ENDTAB");
    pair(out, 0, "ENDSEC");
}

/// The ENTITIES section: each moving body's outline, its points, a circle per joint.
fn entities(
    out: &mut String,
    solution: &Solution,
    at: &HashMap<&str, [f64; 2]>,
    layers: &HashMap<u32, String>,
    ground: Option<u32>,
    radius: f64,
) {
    let joint_nodes: Vec<&str> = solution.joints.iter().map(|j| j.node.as_str()).collect();
    pair(out, 0, "SECTION");
    pair(out, 2, "ENTITIES");
    for b in &solution.bodies {
        let layer = &layers[&b.id];
        let nodes: Vec<(f64, f64)> = b
            .nodes
            .iter()
            .filter_map(|n| at.get(n.as_str()).map(|p| (p[0], p[1])))
            .collect();
        if Some(b.id) != ground {
            let hull = convex_hull(&nodes);
            let edges: Vec<((f64, f64), (f64, f64))> = match hull.len() {
                0 | 1 => Vec::new(),
                2 => vec![(hull[0], hull[1])],
                n => (0..n).map(|i| (hull[i], hull[(i + 1) % n])).collect(),
            };
            for (a, c) in edges {
                pair(out, 0, "LINE");
                pair(out, 8, layer);
                pair(out, 10, &real(a.0));
                pair(out, 20, &real(a.1));
                pair(out, 30, "0.0");
                pair(out, 11, &real(c.0));
                pair(out, 21, &real(c.1));
                pair(out, 31, "0.0");
            }
        }
        for n in &b.nodes {
            if joint_nodes.contains(&n.as_str()) {
                continue;
            }
            if let Some(p) = at.get(n.as_str()) {
                pair(out, 0, "POINT");
                pair(out, 8, layer);
                pair(out, 10, &real(p[0]));
                pair(out, 20, &real(p[1]));
                pair(out, 30, "0.0");
            }
        }
    }
    for j in &solution.joints {
        let Some(p) = at.get(j.node.as_str()) else {
            continue;
        };
        let body = match ground {
            Some(g) if j.bodies.contains(&g) => g,
            _ => j.bodies[0],
        };
        let layer = layers
            .get(&body)
            .cloned()
            .unwrap_or_else(|| "0".to_string());
        pair(out, 0, "CIRCLE");
        pair(out, 8, &layer);
        pair(out, 10, &real(p[0]));
        pair(out, 20, &real(p[1]));
        pair(out, 30, "0.0");
        pair(out, 40, &real(radius));
    }
    pair(out, 0, "ENDSEC");
}
