//! The build data of a solution in the report (`table.link-lengths`, `table.pivots`,
//! `table.guides` with sliders): every distance between two nodes of one link, the ground
//! pivots, the sliders' guides and the input angles, in the problem's units and degrees: what
//! a designer builds from (`synthesis::build_data`).

use std::fmt::Write;

use linksyn_synthesis::build_data::{ground_pivots, guides, link_lengths};
use linksyn_synthesis::results::Solution;

use crate::svg::{escape, fmt};

/// The link-length table (one row per node pair, full precision in `data-length`), the
/// pivots and the input angles.
pub fn build_tables(h: &mut String, s: &Solution, units: &str) {
    let u = escape(units);
    let _ = writeln!(
        h,
        "<table class=\"link-lengths\"><caption>Link lengths ({u}; at the reference position, equal at every position)</caption>\
         <tr><th>link</th><th class=\"text\">name</th><th class=\"text\">from</th><th class=\"text\">to</th><th>length ({u})</th></tr>"
    );
    for l in link_lengths(s) {
        let _ = writeln!(
            h,
            "<tr data-from=\"{0}\" data-to=\"{1}\" data-length=\"{2:?}\"><td>{3}</td><td class=\"text\">{4}</td><td class=\"text\">{0}</td><td class=\"text\">{1}</td><td>{5}</td></tr>",
            escape(&l.from),
            escape(&l.to),
            l.length,
            l.body,
            escape(&l.body_name),
            fmt(l.length)
        );
    }
    h.push_str("</table>\n");
    let _ = writeln!(
        h,
        "<table class=\"pivots\"><caption>Ground pivots ({u})</caption><tr><th class=\"text\">pivot</th><th>x</th><th>y</th></tr>"
    );
    for (name, p) in ground_pivots(s) {
        let _ = writeln!(
            h,
            "<tr><td class=\"text\">{}</td><td>{}</td><td>{}</td></tr>",
            escape(&name),
            fmt(p[0]),
            fmt(p[1])
        );
    }
    h.push_str("</table>\n");
    let guides = guides(s);
    if !guides.is_empty() {
        let _ = writeln!(
            h,
            "<table class=\"guides\"><caption>Slider guides ({u}; the line through the node at position 0 along the direction)</caption>\
             <tr><th class=\"text\">slider</th><th>x</th><th>y</th><th>direction</th><th>travel</th><th>block</th><th>guide length</th></tr>"
        );
        for g in guides {
            let _ = writeln!(
                h,
                "<tr><td class=\"text\">{}</td><td>{}</td><td>{}</td><td>({}, {})</td><td>{} to {}</td><td>{}</td><td>{}</td></tr>",
                escape(&g.node),
                fmt(g.point[0]),
                fmt(g.point[1]),
                fmt(g.direction[0]),
                fmt(g.direction[1]),
                fmt(g.travel[0]),
                fmt(g.travel[1]),
                fmt(g.block_length),
                fmt(g.length())
            );
        }
        h.push_str("</table>\n");
    }
    let _ = writeln!(
        h,
        "<table class=\"input-angles\"><caption>Input {} (degrees from position 0)</caption><tr>{}</tr><tr>{}</tr></table>",
        escape(&s.input.joint),
        (0..s.input.angles_deg.len())
            .map(|j| format!("<th>position {j}</th>"))
            .collect::<String>(),
        s.input
            .angles_deg
            .iter()
            .map(|a| format!("<td>{}°</td>", fmt(*a)))
            .collect::<String>()
    );
}
