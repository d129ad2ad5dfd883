//! Sized mechanisms drawn from the `results.json` contract, in the style of the paper's
//! Figs. 12 and 13: the allowed space shaded, the prescribed poses of every guided body,
//! binary links as bars, ternary and higher links as shaded polygons (convex hulls), ground
//! pivots hatched, joints as circles, guided points as diamonds, labels.
//!
//! Every drawing of one solution uses the same world-to-picture transform ([`mechanism_view`]),
//! fitted to every node at every precision position and every sampled trajectory point, so
//! the pictures of one solution line up and a test can map the results' coordinates onto
//! the drawing. Precision positions are numbered from 0, as in the results file.
//!
//! Elements carry classes and data attributes for tests and for the animation of the HTML
//! report: joints are `<circle class="joint" data-node="NAME" data-k="K">` (K: the index of
//! the node in [`Solution::nodes`]), guided points `<polygon class="guided-point">`, links
//! `class="link" data-body="ID" data-nodes="K,K,…"`, a slider's block `<polygon
//! class="slider-block" data-k="K" data-shape="DX,DY …">` (corners as offsets from the
//! node) and its guide `<line class="slider-guide">`.

use std::collections::HashMap;

use linksyn_synthesis::Problem;
use linksyn_synthesis::results::{Role, Solution};

use crate::sketch::convex_hull;
use crate::slider::{SliderShape, sliders};
use crate::svg::{Svg, escape, num};

/// One colour per precision position (cycled beyond six).
pub const POSITION_COLOURS: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
];

/// The colour of precision position `j`.
pub fn position_colour(j: usize) -> &'static str {
    POSITION_COLOURS[j % POSITION_COLOURS.len()]
}

/// Width of every mechanism drawing, user units.
pub const WIDTH: f64 = 600.0;
/// Height of every mechanism drawing, user units.
pub const HEIGHT: f64 = 480.0;
const MARGIN: f64 = 40.0;
const TITLE_BAND: f64 = 36.0;

/// World (problem units, y up) to picture (user units, y down) transform: uniform scale,
/// content centred.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// World x mapped to `ox`.
    pub x0: f64,
    /// World y mapped to `oy`.
    pub y0: f64,
    /// User units per problem unit.
    pub scale: f64,
    /// Picture x of world `x0`.
    pub ox: f64,
    /// Picture y of world `y0`.
    pub oy: f64,
    /// Picture width.
    pub width: f64,
    /// Picture height.
    pub height: f64,
}

impl View {
    /// The transform that fits `points` into a `width` × `height` picture with a margin and
    /// a title band on top.
    pub fn fit(points: &[[f64; 2]], width: f64, height: f64) -> View {
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for p in points
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
        {
            x0 = x0.min(p[0]);
            y0 = y0.min(p[1]);
            x1 = x1.max(p[0]);
            y1 = y1.max(p[1]);
        }
        if x0 > x1 {
            (x0, y0, x1, y1) = (0.0, 0.0, 1.0, 1.0);
        }
        let span = (x1 - x0).max(y1 - y0).max(1e-9);
        let (aw, ah) = (width - 2.0 * MARGIN, height - 2.0 * MARGIN - TITLE_BAND);
        let scale = (aw / (x1 - x0).max(span * 0.2)).min(ah / (y1 - y0).max(span * 0.2));
        View {
            x0,
            y0,
            scale,
            ox: MARGIN + (aw - (x1 - x0) * scale) / 2.0,
            oy: height - MARGIN - (ah - (y1 - y0) * scale) / 2.0,
            width,
            height,
        }
    }

    /// Picture coordinates of a world point.
    pub fn map(&self, p: [f64; 2]) -> (f64, f64) {
        (
            self.ox + (p[0] - self.x0) * self.scale,
            self.oy - (p[1] - self.y0) * self.scale,
        )
    }

    /// World coordinates of a picture point (the inverse of [`View::map`]).
    pub fn unmap(&self, (x, y): (f64, f64)) -> [f64; 2] {
        [
            self.x0 + (x - self.ox) / self.scale,
            self.y0 + (self.oy - y) / self.scale,
        ]
    }
}

/// The transform shared by every drawing of `solution`: fitted to the allowed space, the
/// prescribed poses, every node at every precision position and every trajectory sample.
pub fn mechanism_view(problem: &Problem, solution: &Solution) -> View {
    let mut pts: Vec<[f64; 2]> = problem_points(problem);
    for n in &solution.nodes {
        pts.extend(n.positions.iter().copied());
    }
    if let Some(t) = &solution.trajectories {
        for k in &t.positions {
            pts.extend(k.iter().copied());
        }
    }
    for g in sliders(solution) {
        pts.extend(g.ends);
        // A moving guide's line at every position too.
        if g.frame.is_some() {
            for j in 0..positions_of(solution) {
                let at = |k: usize| solution.nodes.get(k)?.positions.get(j).copied();
                pts.extend(g.now(solution, &at).ends);
            }
        }
    }
    View::fit(&pts, WIDTH, HEIGHT)
}

/// Every point the problem defines, plus the tips of the pose markers and the box of every
/// floating joint's disc.
fn problem_points(problem: &Problem) -> Vec<[f64; 2]> {
    let mut pts = problem.defined_nodes();
    for j in &problem.joints {
        if let Some(r) = j.float_radius {
            let [x, y] = j.location;
            pts.extend([[x - r, y - r], [x + r, y + r]]);
        }
    }
    let size = marker_length(problem);
    for b in problem.guided_bodies() {
        let task = b.task().expect("guided bodies have a task");
        if let Some(rot) = &task.rotations {
            for (p, r) in task.positions().iter().zip(rot) {
                pts.push([p[0] + size * r.cos(), p[1] + size * r.sin()]);
            }
        }
    }
    pts
}

/// Length of the pose markers: 8 % of C_H.
fn marker_length(problem: &Problem) -> f64 {
    let c = problem.characteristic_length();
    if c > 0.0 { 0.08 * c } else { 0.1 }
}

/// A link of a solution, ready to draw.
#[derive(Clone, Debug)]
pub(crate) struct LinkGeo {
    pub id: u32,
    pub label: String,
    pub prescribed: bool,
    /// Node indices (into `Solution::nodes`), in the body's order.
    pub nodes: Vec<usize>,
}

/// The solution's structure resolved to node indices.
pub(crate) struct Geo<'a> {
    pub solution: &'a Solution,
    /// Per node: a guided point (not a joint).
    pub guided: Vec<bool>,
    /// Per node: whether a joint sits there.
    pub joint: Vec<bool>,
    /// Per node: a joint of the ground (drawn as a hatched pivot).
    pub pivot: Vec<bool>,
    /// The non-ground links.
    pub links: Vec<LinkGeo>,
    /// The sliders (block and guide, [`crate::slider`]).
    pub sliders: Vec<SliderShape>,
}

impl<'a> Geo<'a> {
    pub fn new(problem: &Problem, solution: &'a Solution) -> Geo<'a> {
        let n = solution.nodes.len();
        let index: HashMap<&str, usize> = solution
            .nodes
            .iter()
            .enumerate()
            .map(|(k, nd)| (nd.name.as_str(), k))
            .collect();
        let mut joint = vec![false; n];
        let mut pivot = vec![false; n];
        let sliders = sliders(solution);
        let ground: Option<u32> = solution
            .ground()
            .map(|b| b.id)
            .or_else(|| Some(problem.ground().id));
        for j in &solution.joints {
            if let Some(&k) = index.get(j.node.as_str()) {
                joint[k] = true;
                // A slider on the ground is drawn as its block and guide, not as a pivot.
                if ground.is_some_and(|g| j.bodies.contains(&g))
                    && !sliders.iter().any(|s| s.k == k)
                {
                    pivot[k] = true;
                }
            }
        }
        let task_nodes: Vec<&str> = problem
            .guided_bodies()
            .iter()
            .filter_map(|b| b.task().map(|t| t.node.as_str()))
            .collect();
        let mut guided = vec![false; n];
        for b in &solution.bodies {
            for name in &b.nodes {
                if let Some(&k) = index.get(name.as_str())
                    && !joint[k]
                    && (task_nodes.contains(&name.as_str()) || b.role == Role::Guided)
                {
                    guided[k] = true;
                }
            }
        }
        let links = solution
            .bodies
            .iter()
            .filter(|b| Some(b.id) != ground && b.role != Role::Ground)
            .map(|b| LinkGeo {
                id: b.id,
                label: match &b.name {
                    Some(name) => format!("L{} {name}", b.id),
                    None => format!("L{}", b.id),
                },
                prescribed: b.role != Role::Synthesized || problem.body(b.id).is_some(),
                nodes: b
                    .nodes
                    .iter()
                    .filter_map(|name| index.get(name.as_str()).copied())
                    .collect(),
            })
            .collect();
        Geo {
            solution,
            guided,
            joint,
            pivot,
            links,
            sliders,
        }
    }

    /// The direction (radians from the world x axis) from the guided point of body `id` to
    /// the body's first joint at position 0, less the prescribed rotation at position 0: the
    /// body's reference direction; 0 when the body has no such nodes.
    pub fn reference_angle(&self, problem: &Problem, id: u32) -> f64 {
        let Some(link) = self.links.iter().find(|l| l.id == id) else {
            return 0.0;
        };
        let guided = link.nodes.iter().find(|&&k| self.guided[k]);
        let joint = link.nodes.iter().find(|&&k| self.joint[k]);
        let (Some(p), Some(q)) = (
            guided.and_then(|&k| self.at(k, 0)),
            joint.and_then(|&k| self.at(k, 0)),
        ) else {
            return 0.0;
        };
        if p == q {
            return 0.0;
        }
        let rot0 = problem
            .body(id)
            .and_then(|b| b.task())
            .and_then(|t| t.rotations.as_ref())
            .and_then(|r| r.first().copied())
            .unwrap_or(0.0);
        (q[1] - p[1]).atan2(q[0] - p[0]) - rot0
    }

    /// Node `k` at precision position `j`.
    pub fn at(&self, k: usize, j: usize) -> Option<[f64; 2]> {
        self.solution.nodes.get(k)?.positions.get(j).copied()
    }
}

/// The order in which the nodes of a link are drawn: the bar's two ends, or the indices of
/// the convex hull's vertices (counter-clockwise in the world). Computed once, it stays valid
/// through a rigid motion. `None` for a link with fewer than two distinct points.
pub(crate) fn outline(
    nodes: &[usize],
    at: &dyn Fn(usize) -> Option<[f64; 2]>,
) -> Option<Vec<usize>> {
    let pts: Vec<(usize, (f64, f64))> = nodes
        .iter()
        .filter_map(|&k| at(k).map(|p| (k, (p[0], p[1]))))
        .collect();
    let hull = convex_hull(&pts.iter().map(|&(_, p)| p).collect::<Vec<_>>());
    if hull.len() < 2 {
        return None;
    }
    Some(
        hull.iter()
            .map(|q| {
                pts.iter()
                    .find(|(_, p)| p == q)
                    .expect("a hull vertex is a node")
                    .0
            })
            .collect(),
    )
}

/// How a state of the mechanism is painted.
pub(crate) struct Paint<'c> {
    /// `None`: the usual grey links; `Some`: everything in that colour (overlays).
    pub colour: Option<&'c str>,
    /// Node and link labels.
    pub labels: bool,
    /// Opacity of the links.
    pub opacity: f64,
    /// Prefix of the ids of the document (several drawings inline in one HTML page).
    pub ids: &'c str,
}

/// `<defs>` with the hatch pattern of the ground pivots.
pub(crate) fn defs(svg: &mut Svg, ids: &str) {
    svg.raw(&format!(
        r#"<defs><pattern id="{ids}hatch" width="6" height="6" patternUnits="userSpaceOnUse" patternTransform="rotate(45)"><line x1="0" y1="0" x2="0" y2="6" stroke="black" stroke-width="1.2"/></pattern></defs>"#
    ));
}

/// The allowed space, shaded.
pub(crate) fn draw_allowed_space(svg: &mut Svg, problem: &Problem, view: &View) {
    if let Some(a) = &problem.allowed_space {
        let pts: Vec<(f64, f64)> = a.iter().map(|&q| view.map(q)).collect();
        svg.polygon(
            &pts,
            r##"class="allowed-space" fill="#eef6ee" stroke="#4a8a4a" stroke-width="1" stroke-dasharray="5 3""##,
        );
    }
    // A floating prescribed joint's own allowed region (`float_radius`): the disc about its
    // prescribed location, in the allowed space's colours with a finer dash.
    for j in &problem.joints {
        if let Some(r) = j.float_radius {
            let (x, y) = view.map(j.location);
            svg.circle(
                x,
                y,
                r * view.scale,
                &format!(
                    r##"class="float-disc" data-joint="{}" fill="#eef6ee" fill-opacity="0.6" stroke="#4a8a4a" stroke-width="1" stroke-dasharray="2 2""##,
                    escape(&j.name)
                ),
            );
        }
    }
}

/// The prescribed poses of every guided body: its guided point at every position (a small
/// cross, numbered) and, for rigid-body guidance, a short line at the prescribed rotation
/// from the body's reference direction, `reference(body id)` (radians from the world x
/// axis; a solution's drawings use the direction from the guided point to a joint of the
/// body at position 0, so that a correct mechanism's edge lies on every marker; the problem
/// alone has none and uses the x axis). `current` is emphasised.
pub(crate) fn draw_poses(
    svg: &mut Svg,
    problem: &Problem,
    view: &View,
    current: Option<usize>,
    reference: &dyn Fn(u32) -> f64,
) {
    let len = marker_length(problem);
    for b in problem.guided_bodies() {
        let task = b.task().expect("guided bodies have a task");
        let r0 = reference(b.id);
        for (j, p) in task.positions().iter().enumerate() {
            let (x, y) = view.map(*p);
            let colour = position_colour(j);
            let width = if current == Some(j) { 2.5 } else { 1.2 };
            svg.raw(&format!(
                r#"<g class="pose" data-body="{}" data-position="{j}">"#,
                b.id
            ));
            if let Some(rot) = task.rotations.as_ref().and_then(|r| r.get(j)) {
                let a = r0 + rot;
                let (tx, ty) = view.map([p[0] + len * a.cos(), p[1] + len * a.sin()]);
                svg.line(
                    x,
                    y,
                    tx,
                    ty,
                    &format!(r#"stroke="{colour}" stroke-width="{width}""#),
                );
            }
            let s = 4.0;
            svg.line(
                x - s,
                y - s,
                x + s,
                y + s,
                &format!(r#"stroke="{colour}" stroke-width="{width}""#),
            );
            svg.line(
                x - s,
                y + s,
                x + s,
                y - s,
                &format!(r#"stroke="{colour}" stroke-width="{width}""#),
            );
            svg.raw(&format!(
                r#"<text x="{}" y="{}" font-size="9" font-family="sans-serif" fill="{colour}">{j}</text>"#,
                num(x - 12.0),
                num(y + 12.0)
            ));
            svg.raw("</g>");
        }
    }
}

fn points_attr(pts: &[(f64, f64)]) -> String {
    pts.iter()
        .map(|(x, y)| format!("{},{}", num(*x), num(*y)))
        .collect::<Vec<_>>()
        .join(" ")
}

fn list(ks: &[usize]) -> String {
    ks.iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(",")
}

/// Draws one state of the mechanism; `at(k)` gives node `k`'s world position.
pub(crate) fn draw_state(
    svg: &mut Svg,
    geo: &Geo,
    view: &View,
    at: &dyn Fn(usize) -> Option<[f64; 2]>,
    outline_at: &dyn Fn(usize) -> Option<[f64; 2]>,
    paint: &Paint,
) {
    let ids = paint.ids;
    let map = |k: usize| at(k).map(|p| view.map(p));
    let stroke = paint.colour.unwrap_or("#333");
    // Polygons first, bars over them.
    let mut bars: Vec<(&LinkGeo, Vec<usize>)> = Vec::new();
    for l in &geo.links {
        let Some(order) = outline(&l.nodes, outline_at) else {
            continue;
        };
        if order.len() == 2 {
            bars.push((l, order));
            continue;
        }
        let pts: Vec<(f64, f64)> = order.iter().filter_map(|&k| map(k)).collect();
        let fill = match (paint.colour, l.prescribed) {
            (Some(c), _) => c,
            (None, true) => "#9fb7d9",
            (None, false) => "#d9d9d9",
        };
        svg.raw(&format!(
            r#"<polygon class="link" data-body="{}" data-nodes="{}" points="{}" fill="{fill}" fill-opacity="{}" stroke="{stroke}" stroke-width="1.5" stroke-linejoin="round"/>"#,
            l.id,
            list(&order),
            points_attr(&pts),
            num(0.75 * paint.opacity),
        ));
    }
    for (l, order) in &bars {
        let (Some(a), Some(b)) = (map(order[0]), map(order[1])) else {
            continue;
        };
        svg.raw(&format!(
            r#"<line class="link" data-body="{}" data-nodes="{}" x1="{}" y1="{}" x2="{}" y2="{}" stroke="{stroke}" stroke-opacity="{}" stroke-width="5" stroke-linecap="round"/>"#,
            l.id,
            list(order),
            num(a.0),
            num(a.1),
            num(b.0),
            num(b.1),
            num(paint.opacity),
        ));
    }
    draw_sliders(svg, geo, view, at, paint);
    // Ground pivots (they do not move; drawn under the joint circles).
    for k in (0..geo.solution.nodes.len()).filter(|&k| geo.pivot[k]) {
        let Some((x, y)) = map(k) else { continue };
        svg.polygon(
            &[(x, y), (x - 8.0, y + 12.0), (x + 8.0, y + 12.0)],
            r#"class="ground-pivot" fill="white" stroke="black" stroke-width="1.2""#,
        );
        svg.rect(
            x - 11.0,
            y + 12.0,
            22.0,
            6.0,
            &format!(r#"fill="url(#{ids}hatch)" stroke="none""#),
        );
    }
    for (k, node) in geo.solution.nodes.iter().enumerate() {
        let Some((x, y)) = map(k) else { continue };
        let name = escape(&node.name);
        if geo.joint[k] {
            svg.raw(&format!(
                r#"<circle class="joint" data-node="{name}" data-k="{k}" cx="{}" cy="{}" r="3.5" fill="white" stroke="{}" stroke-width="1.5"/>"#,
                num(x),
                num(y),
                paint.colour.unwrap_or("black"),
            ));
        } else if geo.guided[k] {
            svg.raw(&format!(
                r#"<polygon class="guided-point" data-node="{name}" data-k="{k}" points="{}" fill="{}"/>"#,
                points_attr(&diamond(x, y)),
                paint.colour.unwrap_or("black"),
            ));
        }
        if paint.labels && (geo.joint[k] || geo.guided[k]) {
            let Some(text) = node_label(geo, k) else {
                continue;
            };
            svg.raw(&format!(
                r#"<text class="node-label" data-k="{k}" x="{}" y="{}" font-size="10" font-family="sans-serif">{}</text>"#,
                num(x + 7.0),
                num(y - 6.0),
                escape(&text),
            ));
        }
    }
    if paint.labels {
        for l in &geo.links {
            let pts: Vec<(f64, f64)> = l.nodes.iter().filter_map(|&k| map(k)).collect();
            if pts.is_empty() {
                continue;
            }
            let c = label_point(&pts);
            svg.raw(&format!(
                r##"<text class="link-label" data-nodes="{}" x="{}" y="{}" font-size="11" text-anchor="middle" font-family="sans-serif" fill="#224">{}</text>"##,
                list(&l.nodes),
                num(c.0),
                num(c.1),
                escape(&l.label),
            ));
        }
    }
}

/// Each slider's guide (a fixed line, or carried by its moving guide) and its block at
/// `at(k)`: a polygon that carries its corners as offsets from the node in `data-shape`, so
/// the animation moves it with the node (the block does not turn on a ground guide).
fn draw_sliders(
    svg: &mut Svg,
    geo: &Geo,
    view: &View,
    at: &dyn Fn(usize) -> Option<[f64; 2]>,
    paint: &Paint,
) {
    let stroke = paint.colour.unwrap_or("#333");
    let offsets = |pts: &[(f64, f64)], (cx, cy): (f64, f64)| {
        pts.iter()
            .map(|(x, y)| format!("{},{}", num(x - cx), num(y - cy)))
            .collect::<Vec<_>>()
            .join(" ")
    };
    for g in &geo.sliders {
        let g = &g.now(geo.solution, at);
        let (a, b) = (view.map(g.ends[0]), view.map(g.ends[1]));
        // A moving guide turns in the animation: its ends as offsets from the frame's
        // origin node, turned as the line between its pair of nodes ([`moving_guide`]).
        let turning = moving_guide(g, view, at);
        let line_data = match (&turning, g.frame.and_then(|f| Some((f, at(f.origin)?)))) {
            (Some(t), Some((f, o))) => format!(
                r#" data-k="{}" {t} data-shape="{}""#,
                f.origin,
                offsets(&[a, b], view.map(o))
            ),
            _ => String::new(),
        };
        svg.raw(&format!(
            r#"<line class="slider-guide" data-body="{}"{line_data} x1="{}" y1="{}" x2="{}" y2="{}" stroke="{stroke}" stroke-opacity="{}" stroke-width="2"/>"#,
            g.guide,
            num(a.0),
            num(a.1),
            num(b.0),
            num(b.1),
            num(paint.opacity),
        ));
        let Some(c) = at(g.k) else { continue };
        let corners: Vec<(f64, f64)> = g.corners(c).iter().map(|&p| view.map(p)).collect();
        let shape = offsets(&corners, view.map(c));
        let turn = turning.map_or(String::new(), |t| format!(" {t}"));
        svg.raw(&format!(
            r##"<polygon class="slider-block" data-body="{}" data-k="{}"{turn} data-shape="{shape}" points="{}" fill="{}" fill-opacity="{}" stroke="{stroke}" stroke-width="1.5"/>"##,
            g.block,
            g.k,
            points_attr(&corners),
            paint.colour.unwrap_or("#e8c77a"),
            num(0.85 * paint.opacity),
        ));
    }
}

/// The attributes by which the animation turns a moving guide's line and block:
/// `data-turn="P,Q"` (the two nodes whose line turns with the guide) and `data-ref="DX,DY"`
/// (that line in picture coordinates in this drawing's state); `None` on a ground guide.
fn moving_guide(
    g: &SliderShape,
    view: &View,
    at: &dyn Fn(usize) -> Option<[f64; 2]>,
) -> Option<String> {
    let f = g.frame?;
    let (p, q) = (view.map(at(f.pair.0)?), view.map(at(f.pair.1)?));
    Some(format!(
        r#"data-turn="{},{}" data-ref="{},{}""#,
        f.pair.0,
        f.pair.1,
        num(q.0 - p.0),
        num(q.1 - p.1)
    ))
}

/// The label of node `k`: its name; a slider's node that sits at another joint (its block's
/// pin, where linksyn places it, docs/prismatic.md) has none, and that joint's label names
/// both (`J2_6 · E3`), so the two names are not printed over each other.
fn node_label(geo: &Geo, k: usize) -> Option<String> {
    let nodes = &geo.solution.nodes;
    let at = |i: usize| nodes[i].positions.first().copied();
    let together = |i: usize, j: usize| match (at(i), at(j)) {
        (Some(a), Some(b)) => i != j && geo.joint[i] && (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-9,
        _ => false,
    };
    let slider = |i: usize| geo.sliders.iter().any(|s| s.k == i);
    if slider(k) && (0..nodes.len()).any(|i| !slider(i) && together(i, k)) {
        return None;
    }
    let mut text = nodes[k].name.clone();
    for i in (0..nodes.len()).filter(|&i| slider(i) && together(i, k)) {
        text.push_str(" · ");
        text.push_str(&nodes[i].name);
    }
    Some(text)
}

/// The vertices of the diamond marking a guided point.
pub(crate) fn diamond(x: f64, y: f64) -> [(f64, f64); 4] {
    [(x, y - 5.0), (x + 5.0, y), (x, y + 5.0), (x - 5.0, y)]
}

/// Where a link's label goes (picture coordinates): beside a bar's midpoint, 12 units
/// along the normal that points up (below the point for a bar of no length); above the
/// centroid of a polygon. The animation's script
/// repeats this rule.
pub(crate) fn label_point(pts: &[(f64, f64)]) -> (f64, f64) {
    if pts.len() == 2 {
        let (dx, dy) = (pts[1].0 - pts[0].0, pts[1].1 - pts[0].1);
        let len = (dx * dx + dy * dy).sqrt();
        let (mx, my) = ((pts[0].0 + pts[1].0) / 2.0, (pts[0].1 + pts[1].1) / 2.0);
        if len > 0.0 {
            let (mut nx, mut ny) = (-dy / len, dx / len);
            if ny > 0.0 || (ny == 0.0 && nx < 0.0) {
                (nx, ny) = (-nx, -ny);
            }
            return (mx + 12.0 * nx, my + 12.0 * ny + 4.0);
        }
        // A bar of no length (a slider's block, its node at its pin): below the node, clear
        // of the node's label above it.
        return (mx, my + 18.0);
    }
    let c = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    (c.0 / pts.len() as f64, c.1 / pts.len() as f64 - 8.0)
}

/// The title and the one-line caption of a solution's drawing.
pub(crate) fn heading(svg: &mut Svg, title: &str, caption: &str) {
    svg.text(WIDTH / 2.0, 18.0, 14.0, title);
    svg.text(WIDTH / 2.0, 33.0, 10.0, caption);
}

fn caption(s: &Solution) -> String {
    format!(
        "fitness {} · size {} · violations: min length {}, transmission {}, space {}",
        crate::svg::fmt(s.fitness),
        crate::svg::fmt(s.size),
        crate::svg::fmt(s.violations.min_length),
        crate::svg::fmt(s.violations.transmission),
        crate::svg::fmt(s.violations.space),
    )
}

/// The mechanism at precision position `position` (0-based), as the paper's Fig. 12.
/// Nodes without a position `position` are left out.
pub fn mechanism_svg(
    problem: &Problem,
    alternative: usize,
    solution: &Solution,
    position: usize,
) -> String {
    mechanism_svg_ids(problem, (alternative, solution), position, "")
}

pub(crate) fn mechanism_svg_ids(
    problem: &Problem,
    (alternative, solution): (usize, &Solution),
    position: usize,
    ids: &str,
) -> String {
    let view = mechanism_view(problem, solution);
    let geo = Geo::new(problem, solution);
    let mut svg = Svg::new(view.width, view.height);
    defs(&mut svg, ids);
    heading(
        &mut svg,
        &format!(
            "{}: alternative {alternative}, rank {}, position {} of 0–{}",
            problem.name,
            solution.rank,
            position,
            problem.precision_positions.saturating_sub(1)
        ),
        &caption(solution),
    );
    draw_allowed_space(&mut svg, problem, &view);
    draw_poses(&mut svg, problem, &view, Some(position), &|b| {
        geo.reference_angle(problem, b)
    });
    let at = |k: usize| geo.at(k, position);
    draw_state(
        &mut svg,
        &geo,
        &view,
        &at,
        &at,
        &Paint {
            colour: None,
            labels: true,
            opacity: 1.0,
            ids,
        },
    );
    scale_bar(&mut svg, &view, &problem.units);
    svg.finish()
}

/// Every precision position overlaid, one colour per position, with a legend.
pub fn solution_positions_svg(
    problem: &Problem,
    alternative: usize,
    solution: &Solution,
) -> String {
    solution_positions_svg_ids(problem, (alternative, solution), "")
}

pub(crate) fn solution_positions_svg_ids(
    problem: &Problem,
    (alternative, solution): (usize, &Solution),
    ids: &str,
) -> String {
    let view = mechanism_view(problem, solution);
    let geo = Geo::new(problem, solution);
    let n = positions_of(solution);
    let mut svg = Svg::new(view.width, view.height);
    defs(&mut svg, ids);
    heading(
        &mut svg,
        &format!(
            "{}: alternative {alternative}, rank {}, the {n} precision positions (reference solid)",
            problem.name, solution.rank
        ),
        &caption(solution),
    );
    draw_allowed_space(&mut svg, problem, &view);
    draw_poses(&mut svg, problem, &view, None, &|b| {
        geo.reference_angle(problem, b)
    });
    // The other positions as ghosted copies under the reference position, drawn solid.
    for j in (1..n).chain((n > 0).then_some(0)) {
        let at = |k: usize| geo.at(k, j);
        let outline_at = |k: usize| geo.at(k, 0);
        let ghost = j != 0;
        svg.raw(&format!(
            r#"<g class="position{}" data-position="{j}">"#,
            if ghost { " ghost" } else { "" }
        ));
        draw_state(
            &mut svg,
            &geo,
            &view,
            &at,
            &outline_at,
            &Paint {
                colour: Some(position_colour(j)),
                labels: !ghost,
                opacity: if ghost { 0.25 } else { 1.0 },
                ids,
            },
        );
        svg.raw("</g>");
    }
    legend(&mut svg, n);
    scale_bar(&mut svg, &view, &problem.units);
    svg.finish()
}

/// Number of precision positions in a solution.
pub(crate) fn positions_of(solution: &Solution) -> usize {
    solution
        .nodes
        .iter()
        .map(|n| n.positions.len())
        .max()
        .unwrap_or(0)
}

fn legend(svg: &mut Svg, n: usize) {
    for j in 0..n {
        let x = 12.0 + 82.0 * j as f64;
        let y = HEIGHT - 14.0;
        svg.rect(
            x,
            y - 8.0,
            10.0,
            10.0,
            &format!(r#"fill="{}""#, position_colour(j)),
        );
        svg.raw(&format!(
            r#"<text x="{}" y="{}" font-size="10" font-family="sans-serif">position {j}</text>"#,
            num(x + 14.0),
            num(y + 1.0)
        ));
    }
}

/// The continuous trajectories of the guided points (thick) and of the moving joints (thin),
/// from the sampled motion in `solution.trajectories`, with the precision positions marked,
/// over the mechanism at position 0 (faint), as the paper's Fig. 13. Without sampled motion,
/// the precision positions are joined by dashed straight lines and the picture says so.
pub fn trajectories_svg(problem: &Problem, alternative: usize, solution: &Solution) -> String {
    trajectories_svg_ids(problem, (alternative, solution), "")
}

pub(crate) fn trajectories_svg_ids(
    problem: &Problem,
    (alternative, solution): (usize, &Solution),
    ids: &str,
) -> String {
    let view = mechanism_view(problem, solution);
    let geo = Geo::new(problem, solution);
    let n = positions_of(solution);
    let mut svg = Svg::new(view.width, view.height);
    defs(&mut svg, ids);
    let sampled = sampled_positions(solution);
    heading(
        &mut svg,
        &format!(
            "{}: alternative {alternative}, rank {}, trajectories",
            problem.name, solution.rank
        ),
        &match (&sampled, &solution.trajectories) {
            (Some(_), Some(t)) => format!(
                "{} samples of the input from {}° to {}°",
                t.input_deg.len(),
                crate::svg::fmt(t.input_deg.first().copied().unwrap_or(0.0)),
                crate::svg::fmt(t.input_deg.last().copied().unwrap_or(0.0))
            ),
            _ => "no sampled motion in the results: precision positions joined by straight lines"
                .to_string(),
        },
    );
    draw_allowed_space(&mut svg, problem, &view);
    let at = |k: usize| geo.at(k, 0);
    draw_state(
        &mut svg,
        &geo,
        &view,
        &at,
        &at,
        &Paint {
            colour: Some("#bbbbbb"),
            labels: false,
            opacity: 0.35,
            ids,
        },
    );
    draw_poses(&mut svg, problem, &view, None, &|b| {
        geo.reference_angle(problem, b)
    });
    for (k, node) in solution.nodes.iter().enumerate() {
        if geo.pivot[k] || !(geo.joint[k] || geo.guided[k]) {
            continue;
        }
        let path: Vec<(f64, f64)> = match &sampled {
            Some(s) => s[k].iter().map(|&p| view.map(p)).collect(),
            None => node.positions.iter().map(|&p| view.map(p)).collect(),
        };
        if path.len() < 2 {
            continue;
        }
        let (stroke, width) = if geo.guided[k] {
            ("#b03060", 2.2)
        } else {
            ("#777777", 1.0)
        };
        let dash = if sampled.is_none() {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        svg.raw(&format!(
            r#"<polyline class="trajectory" data-node="{}" points="{}" fill="none" stroke="{stroke}" stroke-width="{width}"{dash}/>"#,
            escape(&node.name),
            points_attr(&path)
        ));
        let end = path[path.len() - 1];
        svg.raw(&format!(
            r#"<text x="{}" y="{}" font-size="10" font-family="sans-serif" fill="{stroke}">{}</text>"#,
            num(end.0 + 6.0),
            num(end.1 + 10.0),
            escape(&node.name)
        ));
        for j in 0..n {
            if let Some(p) = geo.at(k, j) {
                let (x, y) = view.map(p);
                svg.rect(
                    x - 2.5,
                    y - 2.5,
                    5.0,
                    5.0,
                    &format!(
                        r#"class="precision-mark" data-position="{j}" fill="{}""#,
                        position_colour(j)
                    ),
                );
            }
        }
    }
    legend(&mut svg, n);
    scale_bar(&mut svg, &view, &problem.units);
    svg.finish()
}

/// `positions[k][s]` of the sampled motion, when it is present and consistent with the
/// nodes (one series per node, all of the same length, at least two samples).
pub(crate) fn sampled_positions(solution: &Solution) -> Option<&Vec<Vec<[f64; 2]>>> {
    let t = solution.trajectories.as_ref()?;
    let len = t.positions.first()?.len();
    (t.positions.len() == solution.nodes.len()
        && len >= 2
        && t.positions.iter().all(|s| s.len() == len))
    .then_some(&t.positions)
}

/// The problem at a glance: the allowed space (with the disc of every floating joint), the
/// prescribed poses, the prescribed joints (ground pivots hatched).
pub fn problem_svg(problem: &Problem) -> String {
    problem_svg_ids(problem, "")
}

pub(crate) fn problem_svg_ids(problem: &Problem, ids: &str) -> String {
    let view = View::fit(&problem_points(problem), WIDTH, HEIGHT);
    let mut svg = Svg::new(view.width, view.height);
    defs(&mut svg, ids);
    heading(
        &mut svg,
        &format!("{}: the problem", problem.name),
        &format!(
            "{} precision positions · units {}",
            problem.precision_positions, problem.units
        ),
    );
    draw_allowed_space(&mut svg, problem, &view);
    draw_poses(&mut svg, problem, &view, None, &|_| 0.0);
    let ground = problem.ground().id;
    for j in &problem.joints {
        let (x, y) = view.map(j.location);
        if j.bodies.contains(&ground) {
            svg.ground_pivot(x, y, &format!("{ids}hatch"));
        }
        svg.circle(
            x,
            y,
            3.5,
            r#"fill="white" stroke="black" stroke-width="1.5""#,
        );
        let label = if j.is_input {
            format!("{} (input)", j.name)
        } else {
            j.name.clone()
        };
        svg.raw(&format!(
            r#"<text x="{}" y="{}" font-size="10" font-family="sans-serif">{}</text>"#,
            num(x + 7.0),
            num(y - 6.0),
            escape(&label)
        ));
    }
    for b in problem.guided_bodies() {
        let task = b.task().expect("guided bodies have a task");
        let (x, y) = view.map(task.reference);
        svg.raw(&format!(
            r##"<text x="{}" y="{}" font-size="11" font-family="sans-serif" fill="#224">{}</text>"##,
            num(x + 8.0),
            num(y - 10.0),
            escape(&format!("{} ({}, L{})", task.node, b.name, b.id))
        ));
    }
    legend(&mut svg, problem.precision_positions);
    scale_bar(&mut svg, &view, &problem.units);
    svg.finish()
}

/// A bar of a round length (1, 2 or 5 × 10^k problem units, at most a fifth of the width)
/// in the bottom-right corner, so that a distance can be read off any drawing.
pub(crate) fn scale_bar(svg: &mut Svg, view: &View, units: &str) {
    let target = view.width / 5.0 / view.scale;
    let base = 10f64.powf(target.log10().floor());
    let length = [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * base)
        .find(|&l| l <= target)
        .unwrap_or(base);
    let (x1, y) = (view.width - 14.0, view.height - 12.0);
    let x0 = x1 - length * view.scale;
    let style = r#"class="scale-bar" stroke="black" stroke-width="2""#;
    svg.line(x0, y, x1, y, style);
    svg.line(x0, y - 4.0, x0, y + 2.0, style);
    svg.line(x1, y - 4.0, x1, y + 2.0, style);
    svg.text(
        (x0 + x1) / 2.0,
        y - 6.0,
        10.0,
        &format!("{} {units}", crate::svg::fmt(length)),
    );
}
