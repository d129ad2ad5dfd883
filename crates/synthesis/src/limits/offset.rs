//! The smallest enlargement of the allowed polygon that contains the forced joints: every
//! edge moved outward by the same distance, the vertices where the moved edges meet (mitred
//! corners), so that the result is again a polygon a problem file can hold.

use super::ForcedPositions;
use crate::alternative::Alternative;
use crate::problem::{Point, check_simple_polygon, outer_distance};
use crate::results::PolygonOffset;

/// The polygon moved outward by `d` (mitred corners), in the vertices' order.
pub fn mitred_offset(poly: &[Point], d: f64) -> Vec<Point> {
    let n = poly.len();
    let area2: f64 = (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum();
    // Outward normal of the edge from a to b, for either orientation.
    let sign = if area2 >= 0.0 { 1.0 } else { -1.0 };
    let normal = |a: Point, b: Point| {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = dx.hypot(dy);
        [sign * dy / len, -sign * dx / len]
    };
    (0..n)
        .map(|i| {
            let (prev, here, next) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
            let (n1, n2) = (normal(prev, here), normal(here, next));
            // The moved edges meet at here + d (n1 + n2) / (1 + n1·n2).
            let cos: f64 = n1[0] * n2[0] + n1[1] * n2[1];
            let k = d / (1.0 + cos).max(1e-3);
            [here[0] + k * (n1[0] + n2[0]), here[1] + k * (n1[1] + n2[1])]
        })
        .collect()
}

/// `x` rounded up at the sixth significant decimal of the problem's scale, so that the
/// offset written out contains the joint that defines it.
fn round_up(x: f64, scale: f64) -> f64 {
    let unit = 10f64.powi((scale.max(f64::MIN_POSITIVE).log10().floor() as i32) - 6);
    (x / unit).floor() * unit + unit
}

/// The enlarged polygon containing every forced joint of `pos`; `None` without a polygon,
/// without a joint outside, or when the mitred offset stops being a simple polygon before it
/// contains them.
pub fn enlarged_polygon(alt: &Alternative<'_>, pos: &ForcedPositions) -> Option<PolygonOffset> {
    let poly = alt.problem.allowed_space.as_ref()?;
    let joints: Vec<Point> = pos
        .iter()
        .enumerate()
        .filter(|(i, _)| super::is_joint(alt, *i))
        .filter_map(|(_, p)| p.as_ref())
        .flatten()
        .map(|c| [c.re, c.im])
        .collect();
    // The polygon's own excess (a floating joint's disc is not the polygon's to fix).
    let worst = joints
        .iter()
        .map(|&p| outer_distance(poly, p))
        .fold(0.0, f64::max);
    if worst <= 0.0 {
        return None;
    }
    let mut d = round_up(worst, alt.problem.characteristic_length());
    for _ in 0..40 {
        let polygon = mitred_offset(poly, d);
        check_simple_polygon(&polygon).ok()?;
        if joints.iter().all(|&p| outer_distance(&polygon, p) == 0.0) {
            return Some(PolygonOffset {
                distance: d,
                polygon,
            });
        }
        // A reflex corner can leave a joint out at the first try: a little more.
        d = round_up(d * 1.02, alt.problem.characteristic_length());
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_grows_by_the_offset_on_every_side_in_either_orientation() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let grown = mitred_offset(&sq, 0.5);
        assert_eq!(
            grown,
            vec![[-0.5, -0.5], [1.5, -0.5], [1.5, 1.5], [-0.5, 1.5]]
        );
        let mut cw = sq;
        cw.reverse();
        let mut g = mitred_offset(&cw, 0.5);
        g.reverse();
        assert_eq!(g, grown);
    }

    #[test]
    fn an_l_shape_keeps_its_reflex_corner_mitred() {
        // The reflex corner (1, 1) moves inward along its bisector: edges stay parallel.
        let l = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        let g = mitred_offset(&l, 0.25);
        assert_eq!(g[3], [1.25, 1.25]);
        for p in [[2.2, 0.5], [1.2, 1.2], [-0.2, 2.2]] {
            assert_eq!(outer_distance(&g, p), 0.0, "{p:?}");
        }
    }

    #[test]
    fn rounding_up_exceeds_the_value_by_less_than_a_millionth_of_the_scale() {
        let r = round_up(0.049_712_345, 1.5);
        assert!(r > 0.049_712_345 && r - 0.049_712_345 <= 1e-6, "{r}");
    }
}
