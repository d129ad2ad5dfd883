//! The graph of one topology (links as vertices, joints as edges), labelled with link ids,
//! prescribed parts highlighted, as the paper's Figs. 4(a) and 11.

use linksyn_topology::{JointType, LinkType, TypeMatrix};

use crate::layout::spring_layout;
use crate::svg::Svg;

/// The labelled graph as an SVG document.
pub fn graph_svg(title: &str, t: &TypeMatrix, labels: &[String], prescribed: &[bool]) -> String {
    let (w, h) = (320.0, 300.0);
    let mut svg = Svg::new(w, h);
    svg.text(w / 2.0, 20.0, 13.0, title);
    let p: Vec<(f64, f64)> = spring_layout(t.rows())
        .into_iter()
        .map(|(x, y)| (30.0 + x * (w - 60.0), 45.0 + y * (h - 80.0)))
        .collect();
    for (u, v, j) in t.edges() {
        let style = if j == JointType::Revolute {
            r#"stroke="black" stroke-width="1.5""#
        } else {
            r#"stroke="black" stroke-width="1.5" stroke-dasharray="5 3""#
        };
        svg.line(p[u].0, p[u].1, p[v].0, p[v].1, style);
    }
    for (v, &(x, y)) in p.iter().enumerate() {
        if t.link(v) == LinkType::Ground {
            svg.rect(x - 10.0, y - 10.0, 20.0, 20.0, r#"fill="black""#);
            svg.raw(&format!(
                r#"<text x="{}" y="{}" font-size="11" text-anchor="middle" fill="white" font-family="sans-serif">{}</text>"#,
                crate::svg::num(x),
                crate::svg::num(y + 4.0),
                crate::svg::escape(&labels[v])
            ));
            continue;
        }
        if prescribed[v] {
            svg.polygon(
                &[(x, y - 13.0), (x + 13.0, y), (x, y + 13.0), (x - 13.0, y)],
                r##"fill="#9fb7d9" stroke="black" stroke-width="1.5""##,
            );
        } else {
            svg.circle(
                x,
                y,
                10.0,
                r#"fill="white" stroke="black" stroke-width="1.5""#,
            );
        }
        svg.text(x, y + 4.0, 11.0, &labels[v]);
    }
    svg.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_link_is_labelled_once() {
        let mut t = TypeMatrix::from_rows(&[0b0110, 0b1001, 0b1001, 0b0110]);
        t.set_link(0, LinkType::Ground);
        let labels: Vec<String> = ["0", "1", "3", "5"].iter().map(|s| s.to_string()).collect();
        let s = graph_svg("four-bar", &t, &labels, &[true, true, true, false]);
        for l in &labels {
            assert_eq!(s.matches(&format!(">{l}</text>")).count(), 1);
        }
        assert_eq!(s.matches("<line").count(), 4);
    }
}
