//! The results report: one self-contained HTML page (inline CSS, JS and SVG; no network),
//! and [`write_report`], which also writes the per-solution SVG and DXF files and a PNG of
//! the best solution.
//!
//! Elements a test can query: `table#alternatives` (the ranked table), per animated
//! solution a `figure.animation` holding `svg.mechanism-animation`, `button.play` (play /
//! pause) and `input.scrub` (a range over the frames), and the frames as JSON in
//! `script.anim-data`.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::Path;

use linksyn_synthesis::Problem;
use linksyn_synthesis::results::{
    Alternative, JointKind, Results, Role, Solution, Status, Violations,
};
use linksyn_topology::{JointType, LinkType, TypeMatrix};

use crate::mechanism::{
    Geo, Paint, View, defs, draw_allowed_space, draw_poses, draw_state, mechanism_svg_ids,
    mechanism_view, positions_of, problem_svg_ids, sampled_positions, solution_positions_svg,
    solution_positions_svg_ids, trajectories_svg_ids,
};
use crate::svg::{Svg, escape, num};

/// At most this many sized alternatives are shown in full (the table lists them all).
pub const MAX_ALTERNATIVES_SHOWN: usize = 20;
/// Per shown alternative, the solutions of ranks 2..=this are drawn in a collapsed section.
pub const MAX_RANK_SHOWN: usize = 4;
/// A violation term at most this is "met".
const MET: f64 = 1e-9;

pub use crate::svg::fmt;

/// The alternatives in report order: the file's own ranking (`linksyn synth` puts sized
/// alternatives with a defect-free best solution first, by fitness, then sized ones with
/// defects only), sized ones before the others. Returns indices into
/// `results.alternatives`.
pub fn ranked(results: &Results) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..results.alternatives.len()).collect();
    // A stable sort keeps the file order within each group.
    idx.sort_by_key(|&i| results.alternatives[i].solutions.is_empty());
    idx
}

/// The sized alternatives drawn in full, in report order (at most
/// [`MAX_ALTERNATIVES_SHOWN`]).
pub fn shown_alternatives(results: &Results) -> Vec<&Alternative> {
    ranked(results)
        .into_iter()
        .map(|i| &results.alternatives[i])
        .filter(|a| !a.solutions.is_empty())
        .take(MAX_ALTERNATIVES_SHOWN)
        .collect()
}

const STYLE: &str = r#"
body{font-family:"DejaVu Sans",Verdana,sans-serif;margin:1.5em;color:#222;max-width:1400px}
h1{font-size:1.5em}h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ccc}
h3{font-size:1.05em}
table{border-collapse:collapse;margin:.5em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.2em .5em;text-align:right}
th{background:#f2f2f2}td.text,th.text{text-align:left}
tr.unsized td{color:#888}
td.violated{background:#fde4e4}td.met{background:#e6f4e6}td.impossible{background:#f7d0a8}
.figures{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}
figure{margin:0;border:1px solid #ddd;padding:4px;background:#fff;flex:0 1 420px}
figure.animation{flex-basis:620px}
figure svg{max-width:100%;height:auto;display:block}
figcaption{font-size:.85em;color:#555;padding:2px}
.controls{display:flex;gap:8px;align-items:center;padding:4px}
.controls input{flex:1}
.frame-label{font-size:.85em;font-family:monospace;min-width:16em}
details{margin:.8em 0}summary{cursor:pointer;font-weight:bold}summary h2{display:inline;border:none}
dl.legend{display:grid;grid-template-columns:max-content 1fr;gap:.1em 1em;font-size:.85em;margin:.5em 0}
dl.legend dt{font-weight:bold}dl.legend dd{margin:0}
td.ids{max-width:60em;word-wrap:break-word}
#alternatives{font-size:.8em}#alternatives td.text{max-width:22em}
.note{color:#555;font-size:.9em}
.build{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}caption{font-weight:bold;text-align:left}
"#;

const SCRIPT_HEAD: &str = r#"
(function () {
  'use strict';
  // As mechanism::label_point: beside a bar (below a bar of no length), above a polygon's
  // centroid.
  function labelPoint(pts) {
    if (pts.length === 2) {
      var dx = pts[1][0] - pts[0][0], dy = pts[1][1] - pts[0][1];
      var len = Math.sqrt(dx * dx + dy * dy);
      var mx = (pts[0][0] + pts[1][0]) / 2, my = (pts[0][1] + pts[1][1]) / 2;
      if (len > 0) {
        var nx = -dy / len, ny = dx / len;
        if (ny > 0 || (ny === 0 && nx < 0)) { nx = -nx; ny = -ny; }
        return [mx + 12 * nx, my + 12 * ny + 4];
      }
      return [mx, my + 18];
    }
    var x = 0, y = 0;
    for (var i = 0; i < pts.length; i++) { x += pts[i][0]; y += pts[i][1]; }
    return [x / pts.length, y / pts.length - 8];
  }
  function setup(fig) {
    var svg = fig.querySelector('svg.mechanism-animation');
    var dataEl = fig.querySelector('script.anim-data');
    var play = fig.querySelector('button.play');
    var scrub = fig.querySelector('input.scrub');
    var label = fig.querySelector('.frame-label');
    if (!svg || !dataEl || !play || !scrub) { return; }
    var data = JSON.parse(dataEl.textContent);
    var frames = data.frames;
    if (!frames || frames.length === 0) { return; }
    var items = [];
    var els = svg.querySelectorAll('[data-nodes],[data-k]');
    for (var i = 0; i < els.length; i++) {
      var el = els[i];
      items.push({
        el: el,
        nodes: el.hasAttribute('data-nodes') ? el.getAttribute('data-nodes').split(',').map(Number) : null,
        k: el.hasAttribute('data-k') ? Number(el.getAttribute('data-k')) : -1
      });
    }
    function show(f) {
      var fr = frames[f];
      for (var i = 0; i < items.length; i++) {
        var it = items[i], el = it.el, tag = el.tagName.toLowerCase();
        if (it.nodes) {
          var pts = [];
          for (var j = 0; j < it.nodes.length; j++) { var p = fr[it.nodes[j]]; if (p) { pts.push(p); } }
          if (pts.length === 0) { continue; }
          if (tag === 'line' && pts.length >= 2) {
            el.setAttribute('x1', pts[0][0]); el.setAttribute('y1', pts[0][1]);
            el.setAttribute('x2', pts[1][0]); el.setAttribute('y2', pts[1][1]);
          } else if (tag === 'polygon') {
            el.setAttribute('points', pts.map(function (p) { return p[0] + ',' + p[1]; }).join(' '));
          } else if (tag === 'text') {
            var c = labelPoint(pts);
            el.setAttribute('x', c[0]); el.setAttribute('y', c[1]);
          }
        } else if (it.k >= 0 && fr[it.k]) {
          var q = fr[it.k];
          if (tag === 'circle') {
            el.setAttribute('cx', q[0]); el.setAttribute('cy', q[1]);
"#;

/// The animation's extra case for a slider's block (a polygon with `data-shape`:
/// its corners as offsets from the node), written only into reports with sliders so that
/// the others keep their bytes.
const SCRIPT_SLIDER: &str = r#"          } else if (tag === 'polygon' && el.hasAttribute('data-shape')) {
            el.setAttribute('points', el.getAttribute('data-shape').split(' ').map(function (d) {
              var o = d.split(','); return (q[0] + Number(o[0])) + ',' + (q[1] + Number(o[1]));
            }).join(' '));
"#;

/// The animation's case for a slider on a moving guide (`data-turn`, `data-ref`: its line's
/// ends and its block's corners as offsets from their node, turned as the line between two
/// nodes of the guide or its block turns), written only into reports with such sliders.
const SCRIPT_MOVING_SLIDER: &str = r#"          } else if (el.hasAttribute('data-turn')) {
            var t = el.getAttribute('data-turn').split(',').map(Number);
            var r = el.getAttribute('data-ref').split(',').map(Number);
            var a = fr[t[0]], b = fr[t[1]];
            if (!a || !b) { continue; }
            var dx = b[0] - a[0], dy = b[1] - a[1];
            var len = Math.sqrt((dx * dx + dy * dy) * (r[0] * r[0] + r[1] * r[1])) || 1;
            var c = (dx * r[0] + dy * r[1]) / len, s = (dy * r[0] - dx * r[1]) / len;
            var pts = el.getAttribute('data-shape').split(' ').map(function (d) {
              var o = d.split(',').map(Number);
              return [q[0] + c * o[0] - s * o[1], q[1] + s * o[0] + c * o[1]];
            });
            if (tag === 'line') {
              el.setAttribute('x1', pts[0][0]); el.setAttribute('y1', pts[0][1]);
              el.setAttribute('x2', pts[1][0]); el.setAttribute('y2', pts[1][1]);
            } else {
              el.setAttribute('points', pts.map(function (p) { return p[0] + ',' + p[1]; }).join(' '));
            }
"#;

const SCRIPT_TAIL: &str = r#"          } else if (tag === 'polygon') {
            el.setAttribute('points', [[q[0], q[1] - 5], [q[0] + 5, q[1]], [q[0], q[1] + 5], [q[0] - 5, q[1]]]
              .map(function (p) { return p[0] + ',' + p[1]; }).join(' '));
          } else if (tag === 'text') {
            el.setAttribute('x', q[0] + 7); el.setAttribute('y', q[1] - 6);
          }
        }
      }
      scrub.value = String(f);
      fig.setAttribute('data-frame', String(f));
      if (label) { label.textContent = data.labels[f] || ''; }
    }
    var timer = null, current = 0;
    var speed = fig.querySelector('select.speed');
    function stop() {
      if (timer !== null) { clearInterval(timer); timer = null; }
      play.textContent = 'Play';
    }
    function start() {
      var factor = speed ? Number(speed.value) || 1 : 1;
      play.textContent = 'Pause';
      timer = setInterval(function () {
        current = (current + 1) % frames.length;
        show(current);
      }, (data.interval_ms || 50) / factor);
    }
    play.addEventListener('click', function () {
      if (timer !== null) { stop(); return; }
      start();
    });
    if (speed) {
      speed.addEventListener('change', function () {
        if (timer !== null) { clearInterval(timer); timer = null; start(); }
      });
    }
    // Jump to a precision position: the frame nearest it (data.marks).
    var marks = fig.querySelectorAll('button.mark');
    for (var m = 0; m < marks.length; m++) {
      marks[m].addEventListener('click', function (e) {
        stop();
        current = Number(e.target.getAttribute('data-frame')) || 0;
        show(current);
      });
    }
    scrub.addEventListener('input', function () {
      stop();
      current = Number(scrub.value) || 0;
      show(current);
    });
    show(0);
    // For tests and demos: the figure says it is ready; `#autoplay` starts every animation.
    fig.setAttribute('data-ready', String(frames.length));
    if (location.hash === '#autoplay') { play.click(); }
  }
  // Script errors are recorded on the page, so a headless test can read them from the DOM.
  window.addEventListener('error', function (e) {
    document.body.setAttribute('data-js-errors', (Number(document.body.getAttribute('data-js-errors')) || 0) + 1);
  });
  var figs = document.querySelectorAll('figure.animation');
  for (var i = 0; i < figs.length; i++) { setup(figs[i]); }
  // For tests: the laid-out page height, readable from the DOM.
  document.body.setAttribute('data-page-height', String(document.documentElement.scrollHeight));
})();
"#;

/// The whole report as one self-contained HTML page.
pub fn report_html(problem: &Problem, results: &Results) -> String {
    let mut h = String::new();
    let title = format!("{}: linksyn results", results.problem);
    let _ = write!(
        h,
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{}</title>\n<link rel=\"icon\" href=\"data:,\">\n<style>{STYLE}</style>\n</head>\n<body>\n",
        escape(&title)
    );
    let sized = results
        .alternatives
        .iter()
        .filter(|a| !a.solutions.is_empty())
        .count();
    let _ = writeln!(h, "<h1>{}</h1>", escape(&title));
    let _ = writeln!(
        h,
        "<p>{} alternatives, {sized} sized · {} precision positions · L<sub>min</sub> = {} {} · seed {}{}</p>",
        results.alternatives.len(),
        results.precision_positions,
        fmt(results.l_min),
        escape(&results.units),
        results.seed,
        if results.complete {
            ""
        } else {
            " · <strong>partial file: the run was interrupted</strong>"
        }
    );
    let shown = shown_alternatives(results);
    let first_limited = shown.iter().copied().find(|a| a.limits.is_some());
    let hints = linksyn_synthesis::advice::hints(problem, results);
    if !hints.is_empty() {
        h.push_str("<section id=\"hints\">\n<h2>Hints</h2>\n<ul>\n");
        for hint in hints {
            let _ = writeln!(h, "<li>{}</li>", escape(&hint));
        }
        h.push_str("</ul>\n</section>\n");
    }
    crate::limits_html::limits_section(&mut h, problem, results, first_limited);
    problem_section(&mut h, problem);
    table(&mut h, results);
    not_decomposable_summary(&mut h, results);
    if sized > shown.len() {
        let _ = writeln!(
            h,
            "<p class=\"note\">The {} best sized alternatives are drawn below; the table lists all {sized}.</p>",
            shown.len()
        );
    }
    for (k, alt) in shown.into_iter().enumerate() {
        alternative_section(&mut h, problem, alt, &results.units, k == 0);
    }
    let with_sliders = results.alternatives.iter().any(|a| {
        a.solutions
            .iter()
            .any(|s| s.joints.iter().any(|j| j.kind == JointKind::Prismatic))
    });
    let slider = if with_sliders { SCRIPT_SLIDER } else { "" };
    let moving = results.alternatives.iter().any(|a| {
        a.solutions.iter().any(|s| {
            let ground = s.ground().map(|g| g.id);
            s.joints
                .iter()
                .any(|j| j.kind == JointKind::Prismatic && j.guide.is_some() && j.guide != ground)
        })
    });
    let moving = if moving { SCRIPT_MOVING_SLIDER } else { "" };
    let _ = write!(
        h,
        "<script>{SCRIPT_HEAD}{moving}{slider}{SCRIPT_TAIL}</script>\n</body>\n</html>\n"
    );
    h
}

fn problem_section(h: &mut String, problem: &Problem) {
    let _ = writeln!(h, "<section id=\"problem\">\n<h2>The problem</h2>");
    let _ = writeln!(
        h,
        "<div class=\"figures\"><figure>{}<figcaption>Allowed space (shaded), prescribed poses (crosses, numbered by position; the short line shows the prescribed rotation from the x axis), prescribed joints.</figcaption></figure><div>",
        problem_svg_ids(problem, "problem-")
    );
    for b in problem.guided_bodies() {
        let task = b.task().expect("guided bodies have a task");
        let _ = writeln!(
            h,
            "<h3>L{} {}: {} of node {}</h3>\n<table class=\"poses\"><tr><th>position</th><th>x</th><th>y</th><th>rotation (°)</th></tr>",
            b.id,
            escape(&b.name),
            if task.is_rigid_body_guidance() {
                "rigid-body guidance"
            } else {
                "path following"
            },
            escape(&task.node)
        );
        for (j, p) in task.positions().iter().enumerate() {
            let rot = task
                .rotations
                .as_ref()
                .and_then(|r| r.get(j))
                .map(|r| fmt(r.to_degrees()))
                .unwrap_or_else(|| "free".to_string());
            let _ = writeln!(
                h,
                "<tr><td>{j}</td><td>{}</td><td>{}</td><td>{rot}</td></tr>",
                fmt(p[0]),
                fmt(p[1])
            );
        }
        h.push_str("</table>\n");
    }
    if !problem.joints.is_empty() {
        h.push_str("<h3>Prescribed joints</h3>\n<table class=\"prescribed-joints\"><tr><th class=\"text\">joint</th><th>bodies</th><th>x</th><th>y</th><th class=\"text\">input</th></tr>\n");
        for j in &problem.joints {
            let _ = writeln!(
                h,
                "<tr><td class=\"text\">{}</td><td>{}–{}</td><td>{}</td><td>{}</td><td class=\"text\">{}</td></tr>",
                escape(&j.name),
                j.bodies[0],
                j.bodies[1],
                fmt(j.location[0]),
                fmt(j.location[1]),
                if j.is_input { "yes" } else { "" }
            );
        }
        h.push_str("</table>\n");
    }
    if let Some(a) = &problem.allowed_space {
        let _ = writeln!(
            h,
            "<p>Allowed space: a polygon of {} vertices: {}.</p>",
            a.len(),
            a.iter()
                .map(|p| format!("({}, {})", fmt(p[0]), fmt(p[1])))
                .collect::<Vec<_>>()
                .join(", ")
        );
    } else {
        h.push_str("<p>No allowed space: no space constraint.</p>\n");
    }
    h.push_str("</div></div>\n</section>\n");
}

/// A value for people: [`fmt`], with anything at most the tolerance (1e-9, `MET`) shown as 0
/// (1.4e-11 is a zero of the arithmetic, not a violation).
pub fn fmt0(x: f64) -> String {
    if x.abs() <= MET {
        "0".to_string()
    } else {
        fmt(x)
    }
}

/// A term's cell beside its bound's; `degrees` converts both from radians.
fn term_cells(h: &mut String, value: Option<f64>, bound: f64, degrees: bool) {
    let shown = |x: f64| fmt0(if degrees { x.to_degrees() } else { x });
    match value {
        Some(v) => {
            let class = if v <= MET {
                "met"
            } else if bound > MET && v <= bound * (1.0 + 1e-6) + MET {
                "impossible"
            } else {
                "violated"
            };
            let _ = write!(h, "<td class=\"{class}\">{}</td>", shown(v));
        }
        None => h.push_str("<td></td>"),
    }
    let _ = write!(h, "<td>{}</td>", shown(bound));
}

/// What each column of the ranked table means (`dl.legend`).
const TABLE_LEGEND: &[(&str, &str)] = &[
    ("#", "rank in this table"),
    (
        "id",
        "the occurrence id, as `linksyn topologies` numbers it (a link opens its drawings)",
    ),
    (
        "links, joints",
        "links (the ground included) and kinematic pairs",
    ),
    ("status", "sized (it has solutions) or why not"),
    (
        "best fitness",
        "the sizing's objective for the best solution: size plus weighted violations (eqs. 12-13)",
    ),
    (
        "size",
        "the material: sum over links of the spanning length of their joints, problem units",
    ),
    (
        "min length",
        "sum of the shortfalls of link dimensions below L_min, problem units",
    ),
    (
        "transmission (°)",
        "rotation of the watched angles outside their admissible interval at the precision positions, degrees",
    ),
    (
        "space",
        "largest distance of a joint outside the allowed space over the positions, problem units",
    ),
    (
        "best / bound",
        "the best solution's value / the lowest value no choice of the design variables goes below (what the positions force)",
    ),
    (
        "lift",
        "the smallest problem changes that bring the bounds to zero (see What limits these designs)",
    ),
    (
        "notes",
        "why an alternative has no solution, defects of the best solution (its section says which joints force a bound)",
    ),
];

fn table(h: &mut String, results: &Results) {
    h.push_str("<section id=\"ranking\">\n<h2>Alternatives, ranked</h2>\n");
    h.push_str(
        "<p class=\"note\">Decomposable alternatives as linksyn ranks them (defect-free best solutions first, then by fitness), then the others; \
         the not-decomposable ones are grouped below by reason. Each violation term (best solution) stands beside its bound: \
         green met, red violated, orange violated no more than the bound forces. Values below 1e-9 are shown as 0.</p>\n",
    );
    h.push_str("<dl class=\"legend\">");
    for (term, meaning) in TABLE_LEGEND {
        let _ = write!(h, "<dt>{}</dt><dd>{}</dd>", escape(term), escape(meaning));
    }
    h.push_str("</dl>\n");
    h.push_str(
        "<table id=\"alternatives\">\n<thead><tr><th rowspan=\"2\">#</th><th rowspan=\"2\">id</th><th rowspan=\"2\">links</th><th rowspan=\"2\">joints</th>\
         <th rowspan=\"2\" class=\"text\">status</th><th rowspan=\"2\">best fitness</th><th rowspan=\"2\">size</th>\
         <th colspan=\"2\">min length</th><th colspan=\"2\">transmission (°)</th><th colspan=\"2\">space</th><th rowspan=\"2\" class=\"text\">lift</th><th rowspan=\"2\" class=\"text\">notes</th></tr>\n\
         <tr><th>best</th><th>bound</th><th>best</th><th>bound</th><th>best</th><th>bound</th></tr></thead>\n<tbody>\n",
    );
    let shown: Vec<usize> = shown_alternatives(results).iter().map(|a| a.id).collect();
    let listed = ranked(results)
        .into_iter()
        .map(|i| &results.alternatives[i])
        .filter(|a| a.status != Status::NotDecomposable);
    for (r, a) in listed.enumerate() {
        table_row(h, a, r + 1, shown.contains(&a.id), &results.units);
    }
    h.push_str("</tbody>\n</table>\n</section>\n");
}

fn table_row(h: &mut String, a: &Alternative, rank: usize, shown: bool, units: &str) {
    let best = a.solutions.first();
    let id = if shown {
        format!("<a href=\"#alt-{0}\">{0}</a>", a.id)
    } else {
        a.id.to_string()
    };
    let _ = write!(
        h,
        "<tr class=\"{}\" data-id=\"{}\"><td>{rank}</td><td>{id}</td><td>{}</td><td>{}</td><td class=\"text\">{}</td><td>{}</td><td>{}</td>",
        if best.is_some() { "sized" } else { "unsized" },
        a.id,
        a.links,
        a.joints,
        escape(a.status.name()),
        best.map(|s| fmt(s.fitness)).unwrap_or_default(),
        best.map(|s| fmt(s.size)).unwrap_or_default(),
    );
    let v = best.map(|s| s.violations);
    term_cells(h, v.map(|v| v.min_length), a.bounds.min_length, false);
    term_cells(h, v.map(|v| v.transmission), a.bounds.transmission, true);
    term_cells(h, v.map(|v| v.space), a.bounds.space, false);
    let lift = a
        .limits
        .as_ref()
        .map(|l| crate::limits_html::short_lift(l, units))
        .unwrap_or_default();
    let _ = write!(h, "<td class=\"text\">{}</td>", escape(&lift));
    let mut notes: Vec<String> = Vec::new();
    if let Some(r) = &a.reason {
        notes.push(r.clone());
    }
    if let Some(s) = best
        && !s.defects.is_empty()
    {
        notes.push(format!("defects: {}", s.defect_sentences().join("; ")));
    }
    let _ = writeln!(
        h,
        "<td class=\"text\">{}</td></tr>",
        escape(&notes.join(" · "))
    );
}

/// The kind of a decomposition failure, without the node and chain names that make every
/// reason unique: for "no order of chains determines node(s) J2_5: the furthest order (8 of 9
/// nodes determined, after …) leaves … (8 equations for 6 unknowns: over-determined) …",
/// "no order of chains determines every node: the furthest determines 8 of 9 nodes and
/// leaves 8 equations for 6 unknowns (over-determined)". Other reasons are their own kind.
pub fn reason_kind(reason: &str) -> String {
    let between = |text: &str, open: &str, close: &str| -> Option<String> {
        let start = text.find(open)? + open.len();
        Some(text[start..start + text[start..].find(close)?].to_string())
    };
    let nodes = between(reason, "furthest order (", " nodes determined");
    let part = reason.find(" equations for ").and_then(|at| {
        let open = reason[..at].rfind('(')? + 1;
        let close = at + reason[at..].find(')')?;
        Some(reason[open..close].to_string())
    });
    match (reason.starts_with("no order of chains"), nodes, part) {
        (true, Some(nodes), Some(part)) => {
            let (counts, kind) = part.split_once(": ").unwrap_or((part.as_str(), ""));
            format!(
                "no order of chains determines every node: the furthest determines {nodes} nodes and leaves {counts} ({kind})"
            )
        }
        _ => reason.to_string(),
    }
}

/// The not-decomposable alternatives, one row per kind of reason ([`reason_kind`]) with the
/// ids that have it (`table.not-decomposable`), each one's own reason in a collapsed list.
fn not_decomposable_summary(h: &mut String, results: &Results) {
    let mut by_kind: BTreeMap<String, Vec<usize>> = BTreeMap::new();
    let mut reasons: Vec<(usize, &str)> = Vec::new();
    for a in &results.alternatives {
        if a.status == Status::NotDecomposable {
            let reason = a.reason.as_deref().unwrap_or("no reason recorded");
            by_kind.entry(reason_kind(reason)).or_default().push(a.id);
            reasons.push((a.id, reason));
        }
    }
    if by_kind.is_empty() {
        return;
    }
    let _ = writeln!(
        h,
        "<section id=\"not-decomposable\">\n<h2>Not decomposable: {} alternatives</h2>\n\
         <p class=\"note\">No order of single open chains solves them with the available modules (`linksyn decompose` explains each one).</p>\n\
         <table class=\"not-decomposable\"><tr><th class=\"text\">reason</th><th>count</th><th class=\"text\">ids</th></tr>",
        reasons.len()
    );
    for (kind, ids) in &by_kind {
        let mut ids = ids.clone();
        ids.sort_unstable();
        let _ = writeln!(
            h,
            "<tr><td class=\"text\">{}</td><td>{}</td><td class=\"text ids\">{}</td></tr>",
            escape(kind),
            ids.len(),
            ids.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    h.push_str("</table>\n<details><summary>Each one's reason</summary><ul class=\"note\">\n");
    reasons.sort_unstable();
    for (id, reason) in reasons {
        let _ = writeln!(h, "<li>{id}: {}</li>", escape(reason));
    }
    h.push_str("</ul></details>\n</section>\n");
}

/// One drawn alternative: its heading always visible, the rest in a `<details>` that is
/// open for the first one only (so the page stays short; a click opens the others).
fn alternative_section(
    h: &mut String,
    problem: &Problem,
    alt: &Alternative,
    units: &str,
    open: bool,
) {
    let Some(best) = alt.solutions.first() else {
        return;
    };
    let _ = writeln!(
        h,
        "<section class=\"alternative\" id=\"alt-{0}\">\n<details{4}><summary><h2>Alternative {0}: {1} links, {2} joints, {3}, best fitness {5}</h2></summary>",
        alt.id,
        alt.links,
        alt.joints,
        escape(alt.status.name()),
        if open { " open" } else { "" },
        fmt(best.fitness)
    );
    if !alt.socs.is_empty() {
        let _ = writeln!(
            h,
            "<p class=\"note\">Decomposition: {}.</p>",
            escape(
                &alt.socs
                    .iter()
                    .map(|s| format!("{} {} ({})", s.kind, s.nodes.join("–"), s.module))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        );
    }
    crate::limits_html::limits_block(h, problem, alt, units);
    solution_block(h, (problem, units), alt, best, true);
    let more: Vec<&Solution> = alt
        .solutions
        .iter()
        .skip(1)
        .filter(|s| s.rank <= MAX_RANK_SHOWN)
        .collect();
    if !more.is_empty() {
        let _ = writeln!(
            h,
            "<details><summary>Ranks {}–{} of alternative {}</summary>",
            more[0].rank,
            more[more.len() - 1].rank,
            alt.id
        );
        for s in more {
            solution_block(h, (problem, units), alt, s, false);
        }
        h.push_str("</details>\n");
    }
    h.push_str("</details>\n</section>\n");
}

fn solution_block(
    h: &mut String,
    (problem, units): (&Problem, &str),
    alt: &Alternative,
    s: &Solution,
    best: bool,
) {
    let ids = format!("a{}r{}-", alt.id, s.rank);
    let _ = writeln!(
        h,
        "<div class=\"solution\" id=\"alt-{}-rank-{}\">\n<h3>Rank {}: fitness {}, size {}</h3>",
        alt.id,
        s.rank,
        s.rank,
        fmt(s.fitness),
        fmt(s.size)
    );
    constraints_table(h, &s.violations, &alt.bounds, s);
    if best {
        h.push_str("<div class=\"build\">");
        crate::build_table::build_tables(h, s, units);
        h.push_str("</div>\n");
    }
    h.push_str("<div class=\"figures\">\n");
    if best {
        let (svg, json, frames) = animation(problem, (alt.id, s), &ids);
        let marks = position_marks(s);
        let list = format!("{ids}marks");
        let _ = writeln!(
            h,
            "<figure class=\"animation\">{svg}<div class=\"controls\"><button class=\"play\" type=\"button\">Play</button>\
             <label>speed <select class=\"speed\">{SPEEDS}</select></label>\
             <input class=\"scrub\" type=\"range\" min=\"0\" max=\"{}\" step=\"1\" value=\"0\" aria-label=\"frame\" list=\"{list}\">\
             <datalist id=\"{list}\">{}</datalist></div><div class=\"controls\">{}<span class=\"frame-label\"></span></div>\
             <script type=\"application/json\" class=\"anim-data\">{json}</script>\
             <figcaption>The motion{}. Drag the slider to scrub; the buttons jump to the precision positions (ticks on the slider).</figcaption></figure>",
            frames.saturating_sub(1),
            marks
                .iter()
                .map(|f| format!("<option value=\"{f}\"></option>"))
                .collect::<String>(),
            marks
                .iter()
                .enumerate()
                .map(|(j, f)| format!(
                    "<button class=\"mark\" type=\"button\" data-frame=\"{f}\">position {j}</button>"
                ))
                .collect::<String>(),
            if sampled_positions(s).is_some() {
                ", sampled continuously"
            } else {
                ": no sampled motion in the results, so the frames are the precision positions"
            }
        );
    }
    let _ = writeln!(
        h,
        "<figure>{}<figcaption>All positions overlaid</figcaption></figure>",
        solution_positions_svg_ids(problem, (alt.id, s), &format!("{ids}all-"))
    );
    let _ = writeln!(
        h,
        "<figure>{}<figcaption>Trajectories</figcaption></figure>",
        trajectories_svg_ids(problem, (alt.id, s), &format!("{ids}traj-"))
    );
    if best && let Some(g) = topology_svg(problem, alt, s) {
        let _ = writeln!(
            h,
            "<figure>{g}<figcaption>Topology: links as vertices (ground black, prescribed bodies as diamonds), joints as edges</figcaption></figure>"
        );
    }
    h.push_str("</div>\n");
    // Each position on its own, collapsed: the animation and the overlay show them already.
    let n = positions_of(s);
    let _ = writeln!(
        h,
        "<details class=\"positions\"><summary>Each precision position of rank {}</summary><div class=\"figures\">",
        s.rank
    );
    for j in 0..n {
        let _ = writeln!(
            h,
            "<figure>{}<figcaption>Position {j}</figcaption></figure>",
            mechanism_svg_ids(problem, (alt.id, s), j, &format!("{ids}p{j}-"))
        );
    }
    h.push_str("</div></details>\n");
    if !s.variables.is_empty() {
        let _ = writeln!(
            h,
            "<details><summary>Design variables</summary><p class=\"note\">{}</p></details>",
            escape(
                &s.variables
                    .iter()
                    .map(|(n, v)| format!("{n} = {}", fmt(*v)))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        );
    }
    h.push_str("</div>\n");
}

fn constraints_table(h: &mut String, v: &Violations, b: &Violations, s: &Solution) {
    h.push_str("<table class=\"constraints\"><tr><th class=\"text\">constraint</th><th>value</th><th>bound</th><th class=\"text\">state</th></tr>\n");
    for (name, value, bound, unit) in [
        ("min length", v.min_length, b.min_length, ""),
        (
            "transmission (°)",
            v.transmission.to_degrees(),
            b.transmission.to_degrees(),
            "°",
        ),
        ("space", v.space, b.space, ""),
    ] {
        let (class, state) = if value <= MET {
            ("met", "met".to_string())
        } else if bound > MET && value <= bound * (1.0 + 1e-6) + MET {
            (
                "impossible",
                format!(
                    "violated by {}{unit}, no more than the bound forces",
                    fmt0(value)
                ),
            )
        } else {
            ("violated", format!("violated by {}{unit}", fmt0(value)))
        };
        let _ = writeln!(
            h,
            "<tr><td class=\"text\">{name}</td><td>{}</td><td>{}</td><td class=\"text {class}\">{state}</td></tr>",
            fmt0(value),
            fmt0(bound)
        );
    }
    if let Some(t) = s.min_transmission_deg {
        let at = s.min_transmission_at.as_ref().map_or(String::new(), |a| {
            format!("at joint {}, input {}°", a.joint, fmt(a.input_deg))
        });
        let _ = writeln!(
            h,
            "<tr><td class=\"text\">smallest transmission angle along the motion</td><td>{}°</td><td></td><td class=\"text\">{at}</td></tr>",
            fmt(t)
        );
    }
    if let Some(c) = s.space_violation_continuous {
        let class = if c <= MET { "met" } else { "violated" };
        let _ = writeln!(
            h,
            "<tr><td class=\"text\">space, along the whole motion</td><td>{}</td><td></td><td class=\"text {class}\">{}</td></tr>",
            fmt0(c),
            if c <= MET { "met" } else { "violated" }
        );
    }
    let _ = writeln!(
        h,
        "<tr><td class=\"text\">defects</td><td colspan=\"3\" class=\"text {}\">{}</td></tr>",
        if s.defects.is_empty() {
            "met"
        } else {
            "violated"
        },
        if s.defects.is_empty() {
            "none".to_string()
        } else {
            escape(&s.defect_sentences().join("; "))
        }
    );
    h.push_str("</table>\n");
}

/// The topology graph of an alternative: from `alternative.edges`, or from the solution's
/// joints when the file has no edges; the ground from the body roles.
pub fn topology_svg(problem: &Problem, alt: &Alternative, s: &Solution) -> Option<String> {
    let mut kinds: BTreeMap<[u32; 2], JointType> = BTreeMap::new();
    for j in &s.joints {
        let key = [j.bodies[0].min(j.bodies[1]), j.bodies[0].max(j.bodies[1])];
        let t = if j.kind == JointKind::Prismatic {
            JointType::Prismatic
        } else {
            JointType::Revolute
        };
        kinds.insert(key, t);
    }
    let edges: Vec<[u32; 2]> = if alt.edges.is_empty() {
        kinds.keys().copied().collect()
    } else {
        alt.edges.clone()
    };
    let mut ids: Vec<u32> = s.bodies.iter().map(|b| b.id).collect();
    ids.extend(edges.iter().flatten().copied());
    ids.sort_unstable();
    ids.dedup();
    if ids.is_empty() || ids.len() > linksyn_topology::bits::MAX_VERTICES {
        return None;
    }
    let v = |id: u32| ids.binary_search(&id).expect("listed id");
    let mut t = TypeMatrix::new(ids.len());
    for e in &edges {
        if e[0] != e[1] {
            let key = [e[0].min(e[1]), e[0].max(e[1])];
            t.add_joint(
                v(e[0]),
                v(e[1]),
                kinds.get(&key).copied().unwrap_or(JointType::Revolute),
            );
        }
    }
    let ground = s.ground().map(|b| b.id).unwrap_or(problem.ground().id);
    if let Ok(g) = ids.binary_search(&ground) {
        t.set_link(g, LinkType::Ground);
    }
    let labels: Vec<String> = ids.iter().map(u32::to_string).collect();
    let prescribed: Vec<bool> = ids
        .iter()
        .map(|&id| {
            problem.body(id).is_some()
                || s.bodies
                    .iter()
                    .any(|b| b.id == id && b.role != Role::Synthesized)
        })
        .collect();
    Some(crate::topology_graph::graph_svg(
        &format!("alternative {}", alt.id),
        &t,
        &labels,
        &prescribed,
    ))
}

/// The speed choices of an animation (factors of its frame rate).
const SPEEDS: &str = "<option value=\"0.25\">¼×</option><option value=\"0.5\">½×</option>\
<option value=\"1\" selected>1×</option><option value=\"2\">2×</option><option value=\"4\">4×</option>";

/// Per precision position, the animation frame nearest it: the sample whose input angle is
/// closest to the position's (the frame itself without a sampled motion).
fn position_marks(s: &Solution) -> Vec<usize> {
    match (sampled_positions(s), &s.trajectories) {
        (Some(_), Some(t)) if !t.input_deg.is_empty() => s
            .input
            .angles_deg
            .iter()
            .map(|a| {
                (0..t.input_deg.len())
                    .min_by(|&x, &y| {
                        (t.input_deg[x] - a)
                            .abs()
                            .total_cmp(&(t.input_deg[y] - a).abs())
                    })
                    .unwrap_or(0)
            })
            .collect(),
        _ => (0..positions_of(s)).collect(),
    }
}

/// The animation's frames (node positions, problem coordinates), their captions and the
/// time between them: the sampled motion when there is one, else the precision positions.
fn frames(s: &Solution) -> (Vec<Vec<[f64; 2]>>, Vec<String>, u32) {
    match (sampled_positions(s), &s.trajectories) {
        (Some(p), Some(t)) => {
            let len = p[0].len();
            let frames = (0..len)
                .map(|f| p.iter().map(|series| series[f]).collect())
                .collect();
            let labels = (0..len)
                .map(|f| {
                    format!(
                        "sample {}/{len} · input {}°",
                        f + 1,
                        t.input_deg.get(f).map(|a| fmt(*a)).unwrap_or_default()
                    )
                })
                .collect();
            (frames, labels, 40)
        }
        _ => {
            let n = positions_of(s);
            let frames = (0..n)
                .map(|j| {
                    s.nodes
                        .iter()
                        .map(|nd| nd.positions.get(j).copied().unwrap_or([f64::NAN, f64::NAN]))
                        .collect()
                })
                .collect();
            let labels = (0..n)
                .map(|j| {
                    format!(
                        "precision position {j} · input {}°",
                        s.input
                            .angles_deg
                            .get(j)
                            .map(|a| fmt(*a))
                            .unwrap_or_default()
                    )
                })
                .collect();
            (frames, labels, 800)
        }
    }
}

/// The animated drawing: (SVG with class `mechanism-animation`, frames as JSON, number of
/// frames). Frames are in picture coordinates: `frames[f][k]` is node `k` at frame `f`.
fn animation(
    problem: &Problem,
    (alt, s): (usize, &Solution),
    ids: &str,
) -> (String, String, usize) {
    let view: View = mechanism_view(problem, s);
    let geo = Geo::new(problem, s);
    let (frames, labels, interval) = frames(s);
    let mut svg = Svg::new(view.width, view.height);
    defs(&mut svg, ids);
    svg.text(
        view.width / 2.0,
        18.0,
        14.0,
        &format!(
            "{}: alternative {}, rank {}, motion",
            problem.name, alt, s.rank
        ),
    );
    draw_allowed_space(&mut svg, problem, &view);
    draw_poses(&mut svg, problem, &view, None, &|b| {
        geo.reference_angle(problem, b)
    });
    if let Some(p) = sampled_positions(s) {
        for (k, series) in p.iter().enumerate() {
            if geo.guided[k] {
                let pts: Vec<String> = series
                    .iter()
                    .map(|&q| {
                        let (x, y) = view.map(q);
                        format!("{},{}", num(x), num(y))
                    })
                    .collect();
                svg.raw(&format!(
                    r##"<polyline points="{}" fill="none" stroke="#b03060" stroke-width="1" stroke-opacity="0.5"/>"##,
                    pts.join(" ")
                ));
            }
        }
    }
    let first = frames.first().cloned().unwrap_or_default();
    let at = |k: usize| first.get(k).copied().filter(|p| p[0].is_finite());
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
    crate::mechanism::scale_bar(&mut svg, &view, &problem.units);
    // Link outlines computed at frame 0 stay valid (rigid bodies); the JS reads data-nodes.
    let doc = svg.finish().replacen(
        "<svg ",
        &format!(
            "<svg class=\"mechanism-animation\" data-frames=\"{}\" ",
            frames.len()
        ),
        1,
    );
    let mapped: Vec<Vec<Option<[f64; 2]>>> = frames
        .iter()
        .map(|fr| {
            fr.iter()
                .map(|&p| {
                    p[0].is_finite().then(|| {
                        let (x, y) = view.map(p);
                        [round2(x), round2(y)]
                    })
                })
                .collect()
        })
        .collect();
    let json = serde_json::json!({
        "frames": mapped,
        "labels": labels,
        "interval_ms": interval,
    })
    .to_string()
    .replace("</", "<\\/");
    (doc, json, frames.len())
}

fn round2(x: f64) -> f64 {
    (x * 100.0).round() / 100.0
}

/// Writes `tmp` then renames it over `path`, so a reader never sees half a file.
fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp{}", std::process::id()));
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path)
}

/// Writes into `dir` (created if missing): `report.html`; for every solution of every sized
/// alternative, per precision position `j` (0-based), `alt-<id>-rank-<r>-pos-<j>.svg` and
/// `alt-<id>-rank-<r>-pos-<j>.dxf`, and `alt-<id>-rank-<r>-trajectories.svg`; and `best.png`,
/// the best solution's precision positions overlaid, 1200 pixels wide (when there is a sized
/// alternative). Every file is written to a temporary name and renamed.
pub fn write_report(dir: &Path, problem: &Problem, results: &Results) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    for alt in &results.alternatives {
        for s in &alt.solutions {
            for j in 0..positions_of(s) {
                let stem = format!("alt-{}-rank-{}-pos-{j}", alt.id, s.rank);
                write_atomic(
                    &dir.join(format!("{stem}.svg")),
                    crate::mechanism::mechanism_svg(problem, alt.id, s, j).as_bytes(),
                )?;
                write_atomic(
                    &dir.join(format!("{stem}.dxf")),
                    crate::dxf::solution_dxf(s, j, &results.units).as_bytes(),
                )?;
            }
            write_atomic(
                &dir.join(format!("alt-{}-rank-{}-trajectories.svg", alt.id, s.rank)),
                crate::mechanism::trajectories_svg(problem, alt.id, s).as_bytes(),
            )?;
            // The animated motion, for slides: of each alternative's first-ranked solution
            // (one per solution would add about 100 kB each to a directory of hundreds).
            if s.rank == 1
                && let Some(animation) = crate::motion_svg::motion_svg(problem, alt.id, s)
            {
                write_atomic(
                    &dir.join(format!("alt-{}-rank-1-motion.svg", alt.id)),
                    animation.as_bytes(),
                )?;
            }
            for e in &s.function_errors {
                write_atomic(
                    &dir.join(format!(
                        "alt-{}-rank-{}-function-{}.svg",
                        alt.id, s.rank, e.body
                    )),
                    crate::function_plot::function_error_svg(e).as_bytes(),
                )?;
            }
        }
    }
    if let Some((id, best)) = shown_alternatives(results)
        .first()
        .and_then(|a| Some((a.id, a.solutions.first()?)))
    {
        let png = crate::png::svg_to_png(&solution_positions_svg(problem, id, best), 1200)
            .map_err(std::io::Error::other)?;
        write_atomic(&dir.join("best.png"), &png)?;
    }
    write_atomic(
        &dir.join("report.html"),
        report_html(problem, results).as_bytes(),
    )
}
