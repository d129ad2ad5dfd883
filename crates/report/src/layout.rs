//! Deterministic drawing positions for graphs with no geometry (atlas sheets, topology
//! graphs): a spring embedding started from a circle.
//!
//! Fruchterman–Reingold with a fixed number of cooling steps and no randomness, so the
//! same graph always gets the same picture.

use linksyn_topology::bits::bits;

/// Positions in the unit square `[0, 1]²` for a graph given by bitset rows.
pub fn spring_layout(rows: &[u64]) -> Vec<(f64, f64)> {
    let n = rows.len();
    if n == 0 {
        return Vec::new();
    }
    if n == 1 {
        return vec![(0.5, 0.5)];
    }
    let mut p: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            (a.cos(), a.sin())
        })
        .collect();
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
        for i in 0..n {
            let len = (d[i].0 * d[i].0 + d[i].1 * d[i].1).sqrt().max(1e-9);
            let step = len.min(temperature);
            p[i].0 += d[i].0 / len * step;
            p[i].1 += d[i].1 / len * step;
        }
        temperature *= 0.985;
    }
    normalise(&p)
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
        // Distinct vertices get distinct places.
        for i in 0..4 {
            for j in i + 1..4 {
                let d = ((a[i].0 - a[j].0).powi(2) + (a[i].1 - a[j].1).powi(2)).sqrt();
                assert!(d > 0.1);
            }
        }
    }
}
