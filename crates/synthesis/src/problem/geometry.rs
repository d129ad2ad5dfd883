//! The little plane geometry the problem needs: bounding boxes, simple-polygon checks and
//! point-in-polygon.

/// A point or vector of the plane, `[x, y]`.
pub type Point = [f64; 2];

/// Diagonal of the axis-aligned bounding box of `points` (0 for fewer than two points).
pub fn bounding_box_diagonal(points: &[Point]) -> f64 {
    let Some(first) = points.first() else {
        return 0.0;
    };
    let (mut lo, mut hi) = (*first, *first);
    for p in points {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    (hi[0] - lo[0]).hypot(hi[1] - lo[1])
}

/// Why a vertex list is not a simple polygon.
#[derive(Clone, Debug, PartialEq)]
pub enum PolygonDefect {
    /// Fewer than three vertices.
    TooFewVertices(usize),
    /// Vertices `i < j` coincide.
    RepeatedVertex(usize, usize),
    /// Edges `i` (from vertex i to i + 1) and `j` cross or overlap.
    Crossing(usize, usize),
}

fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn on_segment(p: Point, a: Point, b: Point) -> bool {
    p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

/// Whether closed segments `ab` and `cd` have a point in common.
pub fn segments_intersect(a: Point, b: Point, c: Point, d: Point) -> bool {
    let d1 = cross(c, d, a);
    let d2 = cross(c, d, b);
    let d3 = cross(a, b, c);
    let d4 = cross(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(a, c, d))
        || (d2 == 0.0 && on_segment(b, c, d))
        || (d3 == 0.0 && on_segment(c, a, b))
        || (d4 == 0.0 && on_segment(d, a, b))
}

/// Checks that `v` (implicitly closed: do not repeat the first vertex) is a simple polygon.
pub fn check_simple_polygon(v: &[Point]) -> Result<(), PolygonDefect> {
    let n = v.len();
    if n < 3 {
        return Err(PolygonDefect::TooFewVertices(n));
    }
    for i in 0..n {
        for j in i + 1..n {
            if v[i] == v[j] {
                return Err(PolygonDefect::RepeatedVertex(i, j));
            }
        }
    }
    let edge = |i: usize| (v[i], v[(i + 1) % n]);
    for i in 0..n {
        for j in i + 1..n {
            let (a, b) = edge(i);
            let (c, d) = edge(j);
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if adjacent {
                // Adjacent edges share one vertex; they are defective only if they fold back
                // onto each other (collinear and overlapping beyond the shared vertex).
                let (shared, p, q) = if j == i + 1 { (b, a, d) } else { (a, b, c) };
                if cross(shared, p, q) == 0.0 {
                    let dot = (p[0] - shared[0]) * (q[0] - shared[0])
                        + (p[1] - shared[1]) * (q[1] - shared[1]);
                    if dot > 0.0 {
                        return Err(PolygonDefect::Crossing(i, j));
                    }
                }
            } else if segments_intersect(a, b, c, d) {
                return Err(PolygonDefect::Crossing(i, j));
            }
        }
    }
    Ok(())
}

/// Distance from `p` to the segment `ab`.
pub fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1]];
    let len2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / len2).clamp(0.0, 1.0)
    };
    let q = [a[0] + t * ab[0], a[1] + t * ab[1]];
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// Distance from `p` to the boundary of the polygon.
pub fn distance_to_boundary(p: Point, poly: &[Point]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| distance_to_segment(p, poly[i], poly[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
}

/// Whether `p` is inside the polygon or within `tol` of its boundary (even-odd rule).
pub fn contains(poly: &[Point], p: Point, tol: f64) -> bool {
    distance_to_boundary(p, poly) <= tol || inside_even_odd(poly, p)
}

/// Whether `p` is inside the polygon by the even-odd rule (a point on the boundary may fall
/// either way).
fn inside_even_odd(poly: &[Point], p: Point) -> bool {
    let n = poly.len();
    let mut inside = false;
    for i in 0..n {
        let a = poly[i];
        let b = poly[(i + 1) % n];
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// The outer distance d(p, A) of section 4.2: 0 inside, the distance to the boundary
/// outside. (The even-odd test comes first: a point it calls outside that is on the
/// boundary has distance 0, so no distance is computed for the points inside.)
pub fn outer_distance(poly: &[Point], p: Point) -> f64 {
    if inside_even_odd(poly, p) {
        0.0
    } else {
        distance_to_boundary(p, poly)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_polygons_pass_and_defects_are_named() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(check_simple_polygon(&sq), Ok(()));
        let bow = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
        assert_eq!(
            check_simple_polygon(&bow),
            Err(PolygonDefect::Crossing(0, 2))
        );
        let line = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]];
        assert!(matches!(
            check_simple_polygon(&line),
            Err(PolygonDefect::Crossing(..))
        ));
        let rep = [[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [0.0, 1.0]];
        assert_eq!(
            check_simple_polygon(&rep),
            Err(PolygonDefect::RepeatedVertex(0, 2))
        );
        assert_eq!(
            check_simple_polygon(&sq[..2]),
            Err(PolygonDefect::TooFewVertices(2))
        );
        // A vertex touching a non-adjacent edge.
        let touch = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [1.0, 0.0], [0.0, 2.0]];
        assert!(matches!(
            check_simple_polygon(&touch),
            Err(PolygonDefect::Crossing(..))
        ));
    }

    #[test]
    fn containment_and_outer_distance() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert!(contains(&sq, [0.5, 0.5], 0.0));
        assert!(contains(&sq, [1.0, 0.5], 0.0));
        assert!(!contains(&sq, [1.5, 0.5], 0.0));
        assert!((outer_distance(&sq, [1.5, 0.5]) - 0.5).abs() < 1e-15);
        assert!((outer_distance(&sq, [2.0, 2.0]) - 2f64.sqrt()).abs() < 1e-15);
        assert!((bounding_box_diagonal(&sq) - 2f64.sqrt()).abs() < 1e-15);
    }
}
