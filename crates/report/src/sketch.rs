//! Schematic sketches of mechanisms in the style of the paper's Figs. 4(b) and 11:
//! prescribed nodes at their coordinates, ground pivots hatched, binary links as bars,
//! ternary and higher links as shaded polygons.
//!
//! Before sizing, synthesized joints have no coordinates: they are placed by a spring
//! relaxation in which the prescribed nodes are pinned and the nodes of one link attract
//! each other, so the sketch shows the topology near the prescribed parts.

use crate::svg::{Svg, escape};

/// A node of the sketch: a joint or a guided point.
#[derive(Clone, Debug)]
pub struct SketchNode {
    /// Label shown next to prescribed nodes ("E4", "N1").
    pub name: String,
    /// Coordinates, where known (prescribed joints, guided points, sized mechanisms).
    pub fixed: Option<(f64, f64)>,
    /// Whether it is a guided point rather than a joint.
    pub guided_point: bool,
    /// Whether the joint is on the ground (drawn as a hatched pivot).
    pub ground_pivot: bool,
}

/// A link of the sketch.
#[derive(Clone, Debug)]
pub struct SketchLink {
    /// Label ("L1").
    pub label: String,
    /// The ground is not drawn as a body: its joints are drawn as pivots.
    pub ground: bool,
    /// Prescribed bodies are shaded darker.
    pub prescribed: bool,
    /// Indices of its nodes.
    pub nodes: Vec<usize>,
}

/// Places the free nodes: spring relaxation with pinned nodes, deterministic.
pub fn place_nodes(nodes: &[SketchNode], links: &[SketchLink]) -> Vec<(f64, f64)> {
    let fixed: Vec<(f64, f64)> = nodes.iter().filter_map(|n| n.fixed).collect();
    let (cx, cy, scale) = if fixed.is_empty() {
        (0.0, 0.0, 1.0)
    } else {
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for &(x, y) in &fixed {
            x0 = x0.min(x);
            y0 = y0.min(y);
            x1 = x1.max(x);
            y1 = y1.max(y);
        }
        let d = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt().max(1e-3);
        ((x0 + x1) / 2.0, (y0 + y1) / 2.0, d)
    };
    let n = nodes.len();
    let free: Vec<usize> = (0..n).filter(|&i| nodes[i].fixed.is_none()).collect();
    let mut p: Vec<(f64, f64)> = nodes
        .iter()
        .map(|nd| nd.fixed.unwrap_or((cx, cy)))
        .collect();
    for (k, &i) in free.iter().enumerate() {
        let a = std::f64::consts::TAU * (k as f64 + 0.5) / free.len().max(1) as f64;
        p[i] = (
            cx + 0.4 * scale * a.cos(),
            cy - 0.25 * scale - 0.3 * scale * a.sin().abs(),
        );
    }
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for l in links.iter().filter(|l| !l.ground) {
        for (a, &u) in l.nodes.iter().enumerate() {
            for &v in &l.nodes[a + 1..] {
                pairs.push((u, v));
            }
        }
    }
    let rest = 0.35 * scale;
    for step in 0..400 {
        let t = 0.02 * scale * (1.0 - step as f64 / 400.0);
        let mut d = vec![(0.0, 0.0); n];
        for &(u, v) in &pairs {
            let (dx, dy) = (p[v].0 - p[u].0, p[v].1 - p[u].1);
            let len = (dx * dx + dy * dy).sqrt().max(1e-9);
            let f = (len - rest) / len * 0.5;
            d[u].0 += dx * f;
            d[u].1 += dy * f;
            d[v].0 -= dx * f;
            d[v].1 -= dy * f;
        }
        for i in 0..n {
            for j in 0..n {
                if i != j {
                    let (dx, dy) = (p[i].0 - p[j].0, p[i].1 - p[j].1);
                    let len2 = (dx * dx + dy * dy).max(1e-6 * scale * scale);
                    let f = 0.02 * scale * scale / len2;
                    d[i].0 += dx * f;
                    d[i].1 += dy * f;
                }
            }
        }
        for &i in &free {
            let len = (d[i].0 * d[i].0 + d[i].1 * d[i].1).sqrt().max(1e-12);
            let s = len.min(t);
            p[i].0 += d[i].0 / len * s;
            p[i].1 += d[i].1 / len * s;
        }
    }
    p
}

/// Convex hull (counter-clockwise), for drawing links with three or more nodes.
pub fn convex_hull(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut pts = points.to_vec();
    pts.sort_by(|a, b| a.partial_cmp(b).expect("finite coordinates"));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut hull: Vec<(f64, f64)> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// The sketch as an SVG document. `positions` are world coordinates (y up) of every node.
pub fn sketch_svg(
    title: &str,
    nodes: &[SketchNode],
    links: &[SketchLink],
    positions: &[(f64, f64)],
    allowed_space: Option<&[(f64, f64)]>,
) -> String {
    let mut all: Vec<(f64, f64)> = positions.to_vec();
    if let Some(a) = allowed_space {
        all.extend_from_slice(a);
    }
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for &(x, y) in &all {
        x0 = x0.min(x);
        y0 = y0.min(y);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    let span = (x1 - x0).max(y1 - y0).max(1e-6);
    let (w, h, margin) = (520.0, 420.0, 40.0);
    let s = ((w - 2.0 * margin) / (x1 - x0).max(span * 0.2))
        .min((h - 2.0 * margin - 20.0) / (y1 - y0).max(span * 0.2));
    let map = |(x, y): (f64, f64)| (margin + (x - x0) * s, h - margin - (y - y0) * s);
    let mut svg = Svg::new(w, h);
    svg.text(w / 2.0, 20.0, 14.0, title);
    svg.raw(
        r#"<defs><pattern id="hatch" width="6" height="6" patternUnits="userSpaceOnUse" patternTransform="rotate(45)"><line x1="0" y1="0" x2="0" y2="6" stroke="black" stroke-width="1.2"/></pattern></defs>"#,
    );
    if let Some(a) = allowed_space {
        let pts: Vec<(f64, f64)> = a.iter().map(|&q| map(q)).collect();
        svg.polygon(
            &pts,
            r##"fill="#eef6ee" stroke="#4a8a4a" stroke-width="1" stroke-dasharray="5 3""##,
        );
    }
    for l in links.iter().filter(|l| !l.ground) {
        let pts: Vec<(f64, f64)> = l.nodes.iter().map(|&i| map(positions[i])).collect();
        let fill = if l.prescribed { "#9fb7d9" } else { "#d9d9d9" };
        if pts.len() == 2 {
            svg.line(
                pts[0].0,
                pts[0].1,
                pts[1].0,
                pts[1].1,
                r##"stroke="#333" stroke-width="5" stroke-linecap="round""##,
            );
        } else if pts.len() > 2 {
            let hull = convex_hull(&pts);
            svg.polygon(
                &hull,
                &format!(r##"fill="{fill}" fill-opacity="0.8" stroke="#333" stroke-width="1.5""##),
            );
        }
        if !pts.is_empty() {
            let c = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
            let k = pts.len() as f64;
            svg.text(c.0 / k, c.1 / k - 6.0, 11.0, &l.label);
        }
    }
    for (i, nd) in nodes.iter().enumerate() {
        let (x, y) = map(positions[i]);
        if nd.ground_pivot {
            svg.ground_pivot(x, y, "hatch");
        }
        if nd.guided_point {
            svg.polygon(
                &[(x, y - 5.0), (x + 5.0, y), (x, y + 5.0), (x - 5.0, y)],
                r#"fill="black""#,
            );
        } else {
            svg.circle(
                x,
                y,
                3.5,
                r#"fill="white" stroke="black" stroke-width="1.5""#,
            );
        }
        if nd.fixed.is_some() {
            svg.raw(&format!(
                r#"<text x="{}" y="{}" font-size="11" font-family="sans-serif">{}</text>"#,
                crate::svg::num(x + 7.0),
                crate::svg::num(y - 6.0),
                escape(&nd.name)
            ));
        }
    }
    svg.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_of_a_square_with_an_inner_point() {
        let h = convex_hull(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5)]);
        assert_eq!(h.len(), 4);
        assert!(!h.contains(&(0.5, 0.5)));
    }

    #[test]
    fn pinned_nodes_stay_and_free_nodes_move_apart() {
        let nodes = vec![
            SketchNode {
                name: "A".into(),
                fixed: Some((0.0, 0.0)),
                guided_point: false,
                ground_pivot: true,
            },
            SketchNode {
                name: "B".into(),
                fixed: Some((1.0, 0.0)),
                guided_point: true,
                ground_pivot: false,
            },
            SketchNode {
                name: "x".into(),
                fixed: None,
                guided_point: false,
                ground_pivot: false,
            },
            SketchNode {
                name: "y".into(),
                fixed: None,
                guided_point: false,
                ground_pivot: false,
            },
        ];
        let links = vec![
            SketchLink {
                label: "L1".into(),
                ground: false,
                prescribed: false,
                nodes: vec![0, 2],
            },
            SketchLink {
                label: "L2".into(),
                ground: false,
                prescribed: true,
                nodes: vec![2, 3, 1],
            },
        ];
        let p = place_nodes(&nodes, &links);
        assert_eq!(p[0], (0.0, 0.0));
        assert_eq!(p[1], (1.0, 0.0));
        let d = ((p[2].0 - p[3].0).powi(2) + (p[2].1 - p[3].1).powi(2)).sqrt();
        assert!(d > 0.05, "free nodes are kept apart: {d}");
        assert!(p.iter().all(|q| q.0.is_finite() && q.1.is_finite()));
        let svg = sketch_svg(
            "t",
            &nodes,
            &links,
            &p,
            Some(&[(-1.0, -1.0), (2.0, -1.0), (2.0, 1.0)]),
        );
        assert_eq!(svg.matches("url(#hatch)").count(), 1, "one ground pivot");
        assert!(svg.contains(">L2</text>") && svg.contains(">B</text>"));
    }
}
