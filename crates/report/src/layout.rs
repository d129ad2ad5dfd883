//! Deterministic drawing positions for graphs with no geometry (atlas sheets, topology
//! graphs): a spring embedding started from a circle.
//!
//! Fruchterman–Reingold with a fixed number of cooling steps and no randomness, so the
//! same graph always gets the same picture. The embedding is run from several circular
//! starts (the vertices in depth-first and in breadth-first order from each vertex) and the drawing with the
//! fewest edge crossings is kept, so planar chains usually come out planar.

use linksyn_topology::bits::{bit, bits};

/// Positions in the unit square `[0, 1]²` for a graph given by bitset rows.
pub fn spring_layout(rows: &[u64]) -> Vec<(f64, f64)> {
    let n = rows.len();
    if n == 0 {
        return Vec::new();
    }
    if n == 1 {
        return vec![(0.5, 0.5)];
    }
    let mut best: Option<(usize, Vec<(f64, f64)>)> = None;
    let starts = (0..n).flat_map(|root| [dfs_order(rows, root), bfs_order(rows, root)]);
    for order in starts {
        let p = spring_from(rows, &order);
        let c = crossings(rows, &p);
        if best.as_ref().is_none_or(|(bc, _)| c < *bc) {
            best = Some((c, p));
        }
        if c == 0 {
            break;
        }
    }
    normalise(&best.expect("at least one start").1)
}

/// Vertices in depth-first preorder from `root` (lowest neighbour first), then any
/// unreached ones: around a circle this walks cycles in order.
fn dfs_order(rows: &[u64], root: usize) -> Vec<usize> {
    let n = rows.len();
    let mut order = Vec::with_capacity(n);
    let mut seen = 0u64;
    let mut stack = vec![root];
    let mut next_unseen = 0;
    while order.len() < n {
        let Some(v) = stack.pop() else {
            while seen & bit(next_unseen) != 0 {
                next_unseen += 1;
            }
            stack.push(next_unseen);
            continue;
        };
        if seen & bit(v) != 0 {
            continue;
        }
        seen |= bit(v);
        order.push(v);
        // Push higher neighbours first so the lowest is visited next.
        let mut nb: Vec<usize> = bits(rows[v] & !seen).collect();
        nb.reverse();
        stack.extend(nb);
    }
    order
}

/// Vertices in breadth-first order from `root`, then any unreached ones by index.
fn bfs_order(rows: &[u64], root: usize) -> Vec<usize> {
    let n = rows.len();
    let mut order = vec![root];
    let mut seen = bit(root);
    let mut head = 0;
    while order.len() < n {
        if head == order.len() {
            let v = (0..n)
                .find(|&v| seen & bit(v) == 0)
                .expect("an unseen vertex");
            seen |= bit(v);
            order.push(v);
        }
        let v = order[head];
        head += 1;
        for u in bits(rows[v] & !seen) {
            seen |= bit(u);
            order.push(u);
        }
    }
    order
}

/// Number of pairs of edges (without a common end) whose drawn segments cross.
pub fn crossings(rows: &[u64], p: &[(f64, f64)]) -> usize {
    let edges: Vec<(usize, usize)> = (0..rows.len())
        .flat_map(|u| bits(rows[u]).filter(move |&v| u < v).map(move |v| (u, v)))
        .collect();
    let orient = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
    };
    let mut count = 0;
    for (i, &(a, b)) in edges.iter().enumerate() {
        for &(c, d) in &edges[i + 1..] {
            if a == c || a == d || b == c || b == d {
                continue;
            }
            let (o1, o2) = (orient(p[a], p[b], p[c]), orient(p[a], p[b], p[d]));
            let (o3, o4) = (orient(p[c], p[d], p[a]), orient(p[c], p[d], p[b]));
            if o1 * o2 < 0.0 && o3 * o4 < 0.0 {
                count += 1;
            }
        }
    }
    count
}

/// The spring embedding started with the vertices of `order` around a circle.
fn spring_from(rows: &[u64], order: &[usize]) -> Vec<(f64, f64)> {
    let n = rows.len();
    let mut p = vec![(0.0, 0.0); n];
    for (i, &v) in order.iter().enumerate() {
        let a = std::f64::consts::TAU * i as f64 / n as f64;
        p[v] = (a.cos(), a.sin());
    }
    let k = (4.0 / n as f64).sqrt();
    let mut temperature = 0.2;
    for _ in 0..300 {
        let mut d = vec![(0.0f64, 0.0f64); n];
        for i in 0..n {
            for j in 0..n {
                if i == j {
                    continue;
                }
                let (dx, dy) = (p[i].0 - p[j].0, p[i].1 - p[j].1);
                let dist = (dx * dx + dy * dy).sqrt().max(1e-6);
                let rep = k * k / dist;
                d[i].0 += dx / dist * rep;
                d[i].1 += dy / dist * rep;
            }
            for j in bits(rows[i]) {
                let (dx, dy) = (p[i].0 - p[j].0, p[i].1 - p[j].1);
                let dist = (dx * dx + dy * dy).sqrt().max(1e-6);
                let att = dist * dist / k;
                d[i].0 -= dx / dist * att;
                d[i].1 -= dy / dist * att;
            }
        }
        for (pi, di) in p.iter_mut().zip(&d) {
            let len = (di.0 * di.0 + di.1 * di.1).sqrt().max(1e-9);
            let step = len.min(temperature);
            pi.0 += di.0 / len * step;
            pi.1 += di.1 / len * step;
        }
        temperature *= 0.985;
    }
    p
}

/// Scales points into `[0, 1]²`, keeping the aspect ratio.
pub fn normalise(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for &(x, y) in p {
        x0 = x0.min(x);
        y0 = y0.min(y);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    let s = (x1 - x0).max(y1 - y0).max(1e-9);
    let (cx, cy) = ((x1 - x0) / s, (y1 - y0) / s);
    p.iter()
        .map(|&(x, y)| {
            (
                (x - x0) / s + (1.0 - cx) / 2.0,
                (y - y0) / s + (1.0 - cy) / 2.0,
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_is_deterministic_and_in_the_unit_square() {
        let rows = [0b0110, 0b1001, 0b1001, 0b0110];
        let a = spring_layout(&rows);
        assert_eq!(a, spring_layout(&rows));
        assert!(
            a.iter()
                .all(|&(x, y)| (0.0..=1.0).contains(&x) && (0.0..=1.0).contains(&y))
        );
        assert_eq!(crossings(&rows, &a), 0);
        for i in 0..4 {
            for j in i + 1..4 {
                let d = ((a[i].0 - a[j].0).powi(2) + (a[i].1 - a[j].1).powi(2)).sqrt();
                assert!(d > 0.1, "distinct vertices get distinct places");
            }
        }
    }

    #[test]
    fn crossing_count_of_a_drawn_k4() {
        // K4 drawn with its vertices on a square's corners in order: the diagonals cross.
        let rows = [0b1110, 0b1101, 0b1011, 0b0111];
        let square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
        assert_eq!(crossings(&rows, &square), 1);
    }
}
