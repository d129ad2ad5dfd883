//! An atlas drawn as a sheet of small graph drawings, the ground marked, as the atlas
//! tables of the literature are.

use linksyn_topology::{LinkType, TypeMatrix};

use crate::layout::spring_layout;
use crate::svg::Svg;

const CELL: f64 = 120.0;
const COLUMNS: usize = 8;

/// The sheet for the given mechanisms (or chains: matrices without a ground link), with a
/// caption under each drawing.
pub fn atlas_sheet(title: &str, items: &[(String, TypeMatrix)]) -> String {
    let rows_of_cells = items.len().div_ceil(COLUMNS).max(1);
    let width = CELL * COLUMNS.min(items.len().max(1)) as f64;
    let mut svg = Svg::new(width.max(360.0), 40.0 + CELL * rows_of_cells as f64);
    svg.text(width.max(360.0) / 2.0, 24.0, 16.0, title);
    for (i, (caption, t)) in items.iter().enumerate() {
        let (cx, cy) = (
            (i % COLUMNS) as f64 * CELL,
            40.0 + (i / COLUMNS) as f64 * CELL,
        );
        draw_graph(&mut svg, t, cx + 15.0, cy + 8.0, CELL - 30.0, CELL - 38.0);
        svg.text(cx + CELL / 2.0, cy + CELL - 10.0, 10.0, caption);
    }
    svg.finish()
}

/// Draws a typed graph in the box (x, y, w, h): links as dots, the ground as a black
/// square, joints as lines (prismatic joints dashed).
pub fn draw_graph(svg: &mut Svg, t: &TypeMatrix, x: f64, y: f64, w: f64, h: f64) {
    let p: Vec<(f64, f64)> = spring_layout(t.rows())
        .into_iter()
        .map(|(u, v)| (x + u * w, y + v * h))
        .collect();
    for (u, v, j) in t.edges() {
        let style = match j {
            linksyn_topology::JointType::Revolute => r#"stroke="black" stroke-width="1.5""#,
            _ => r#"stroke="black" stroke-width="1.5" stroke-dasharray="4 2""#,
        };
        svg.line(p[u].0, p[u].1, p[v].0, p[v].1, style);
    }
    for (v, &(px, py)) in p.iter().enumerate() {
        if t.link(v) == LinkType::Ground {
            svg.rect(px - 5.0, py - 5.0, 10.0, 10.0, r#"fill="black""#);
        } else {
            svg.circle(
                px,
                py,
                4.0,
                r#"fill="white" stroke="black" stroke-width="1.5""#,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sheet_has_one_drawing_per_item_and_marks_the_ground() {
        let mut t = TypeMatrix::from_rows(&[0b0110, 0b1001, 0b1001, 0b0110]);
        t.set_link(0, LinkType::Ground);
        let s = atlas_sheet("four-bar", &[("M1".into(), t.clone()), ("M2".into(), t)]);
        assert_eq!(
            s.matches("<rect x=").count(),
            2,
            "one ground square per drawing"
        );
        assert_eq!(s.matches("<line").count(), 8);
        assert_eq!(s.matches("<circle").count(), 6);
        assert!(s.contains(">M2</text>"));
    }
}
