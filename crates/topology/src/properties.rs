//! Structural properties of chains: connectivity, cut links, and the rigid-sub-chain test.
//!
//! The rigid-sub-chain test is the core of chain validity. A set S of links is rigid (or
//! over-constrained) when its Grübler count 3(|S|−1) − 2·joints(S) ≤ 0. Doubling every
//! joint turns "no rigid proper sub-chain" into the (3,4)-sparsity of a multigraph:
//! 2·joints(S) ≤ 3|S| − 4 for every S with |S| ≥ 2. The (k, l) pebble game of Lee and
//! Streinu ("Pebble game algorithms and sparse graphs", 2008) decides (k, l)-sparsity in
//! polynomial time, edge by edge, which also makes it incremental: the atlas generator
//! keeps one game per partial graph and only plays the new vertex's joints.

use crate::bits::{bit, bits, low_mask};

/// Whether the graph given by bitset rows is connected (the empty graph is).
pub fn is_connected(rows: &[u64]) -> bool {
    let n = rows.len();
    if n == 0 {
        return true;
    }
    reach(rows, 0, low_mask(n)) == low_mask(n)
}

/// Vertices reachable from `start` using only vertices of `allowed`.
fn reach(rows: &[u64], start: usize, allowed: u64) -> u64 {
    let mut seen = bit(start);
    let mut frontier = bit(start);
    while frontier != 0 {
        let mut next = 0;
        for v in bits(frontier) {
            next |= rows[v] & allowed;
        }
        frontier = next & !seen;
        seen |= next;
    }
    seen
}

/// Whether some link is a cut link (its removal disconnects the rest): a *fractionated*
/// chain. Only meaningful for connected graphs with at least three vertices.
pub fn has_cut_vertex(rows: &[u64]) -> bool {
    let n = rows.len();
    if n < 3 {
        return false;
    }
    (0..n).any(|v| {
        let allowed = low_mask(n) & !bit(v);
        let start = if v == 0 { 1 } else { 0 };
        reach(rows, start, allowed) != allowed
    })
}

/// Number of edges of bitset rows.
pub fn edge_count(rows: &[u64]) -> usize {
    rows.iter().map(|r| r.count_ones() as usize).sum::<usize>() / 2
}

/// The (k, l) = (3, 4) pebble game on the doubled graph.
///
/// Every vertex holds three pebbles; a joint is two pebble-game edges. An edge uv is
/// accepted when five pebbles (l + 1) can be gathered on u and v, by moving pebbles back
/// along directed paths; one of them then covers the edge, directed away from its vertex.
/// The accepted edges are exactly a maximal (3, 4)-sparse subset.
#[derive(Clone, Debug)]
pub struct PebbleGame {
    n: usize,
    free: Vec<u8>,
    /// `out[u * n + v]`: number of pebble-game edges directed u → v.
    out: Vec<u8>,
}

const K: u8 = 3;
const L: u8 = 4;

impl PebbleGame {
    /// A game on `n` vertices and no edges.
    pub fn new(n: usize) -> Self {
        PebbleGame {
            n,
            free: vec![K; n],
            out: vec![0; n * n],
        }
    }

    /// A game extended by one vertex (numbered `n`), keeping the played edges.
    pub fn with_extra_vertex(&self) -> Self {
        let m = self.n + 1;
        let mut out = vec![0; m * m];
        for u in 0..self.n {
            out[u * m..u * m + self.n].copy_from_slice(&self.out[u * self.n..(u + 1) * self.n]);
        }
        let mut free = self.free.clone();
        free.push(K);
        PebbleGame { n: m, free, out }
    }

    /// Searches, from `from`, along directed edges avoiding `locked`, for a vertex with a
    /// free pebble, and moves it to `from` by reversing the path. Returns whether it did.
    fn fetch_pebble(&mut self, from: usize, locked: usize) -> bool {
        let n = self.n;
        let mut parent = vec![usize::MAX; n];
        let mut stack = vec![from];
        parent[from] = from;
        while let Some(x) = stack.pop() {
            for y in 0..n {
                if self.out[x * n + y] == 0 || parent[y] != usize::MAX || y == locked {
                    continue;
                }
                parent[y] = x;
                if self.free[y] > 0 {
                    // Reverse the path y ← … ← from.
                    self.free[y] -= 1;
                    let mut c = y;
                    while c != from {
                        let p = parent[c];
                        self.out[p * n + c] -= 1;
                        self.out[c * n + p] += 1;
                        c = p;
                    }
                    self.free[from] += 1;
                    return true;
                }
                stack.push(y);
            }
        }
        false
    }

    /// Plays one pebble-game edge uv. Returns `false` (and changes nothing observable)
    /// when the edge is dependent: it would make some vertex set over-counted.
    pub fn add_edge(&mut self, u: usize, v: usize) -> bool {
        while self.free[u] + self.free[v] < L + 1 {
            if self.free[u] < K && self.fetch_pebble(u, v) {
                continue;
            }
            if self.free[v] < K && self.fetch_pebble(v, u) {
                continue;
            }
            return false;
        }
        let n = self.n;
        if self.free[u] > 0 {
            self.free[u] -= 1;
            self.out[u * n + v] += 1;
        } else {
            self.free[v] -= 1;
            self.out[v * n + u] += 1;
        }
        true
    }

    /// Plays a joint uv (two pebble-game edges). Returns whether both were accepted.
    pub fn add_joint(&mut self, u: usize, v: usize) -> bool {
        self.add_edge(u, v) && self.add_edge(u, v)
    }
}

/// Whether no set S of at least two links has 3(|S|−1) − 2·joints(S) ≤ 0, i.e. the doubled
/// graph is (3, 4)-sparse.
pub fn is_doubled_sparse(rows: &[u64]) -> bool {
    let mut game = PebbleGame::new(rows.len());
    for (u, &r) in rows.iter().enumerate() {
        for v in bits(r & !low_mask(u + 1)) {
            if !game.add_joint(u, v) {
                return false;
            }
        }
    }
    true
}

/// Whether the chain has no rigid *proper* sub-chain: no proper subset S (|S| ≥ 2) with
/// 3(|S|−1) − 2·joints(S) ≤ 0. For chains with positive mobility this is plain sparsity;
/// for structures (mobility 0) the whole set is rigid by design, so every graph minus one
/// vertex must be sparse (every proper subset lies in one of those).
pub fn has_no_rigid_proper_subchain(rows: &[u64]) -> bool {
    let n = rows.len();
    let j = edge_count(rows) as i64;
    let mobility = 3 * (n as i64 - 1) - 2 * j;
    if mobility > 0 {
        return is_doubled_sparse(rows);
    }
    (0..n).all(|v| {
        let sub: Vec<u64> = (0..n)
            .filter(|&u| u != v)
            .map(|u| compress(rows[u], v))
            .collect();
        is_doubled_sparse(&sub)
    })
}

/// Removes bit `v` from a row, shifting the higher bits down.
fn compress(row: u64, v: usize) -> u64 {
    let low = row & low_mask(v);
    let high = if v + 1 >= 64 {
        0
    } else {
        (row >> (v + 1)) << v
    };
    low | high
}

/// The Grübler–Kutzbach mobility 3(n − 1) − 2j of a planar chain with simple joints.
pub fn mobility(links: usize, joints: usize) -> i64 {
    3 * (links as i64 - 1) - 2 * joints as i64
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::bits::rows_from_edges as rows_of;

    /// Brute force over all subsets, the definition itself.
    fn brute_no_rigid_proper(rows: &[u64]) -> bool {
        let n = rows.len();
        for s in 1u64..(1 << n) - 1 {
            let k = s.count_ones() as i64;
            if k < 2 {
                continue;
            }
            let e: i64 = bits(s)
                .map(|v| (rows[v] & s).count_ones() as i64)
                .sum::<i64>()
                / 2;
            if 3 * (k - 1) - 2 * e <= 0 {
                return false;
            }
        }
        true
    }

    #[test]
    fn four_bar_and_triangle() {
        let four_bar = rows_of(4, &[(0, 1), (1, 2), (2, 3), (3, 0)]);
        assert!(has_no_rigid_proper_subchain(&four_bar));
        let triangle_in_five = rows_of(5, &[(0, 1), (1, 2), (2, 0), (2, 3), (3, 4), (4, 0)]);
        assert!(!has_no_rigid_proper_subchain(&triangle_in_five));
        // A triangle alone is a structure with no rigid proper part.
        assert!(has_no_rigid_proper_subchain(&rows_of(
            3,
            &[(0, 1), (1, 2), (2, 0)]
        )));
    }

    #[test]
    fn pebble_game_matches_brute_force_on_random_graphs() {
        // Deterministic pseudo-random graphs on 4..9 vertices.
        let mut state = 0x9e3779b97f4a7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..3000 {
            let n = 4 + (next() % 6) as usize;
            let mut rows = vec![0u64; n];
            for a in 0..n {
                for b in a + 1..n {
                    if next() % 100 < 35 {
                        rows[a] |= bit(b);
                        rows[b] |= bit(a);
                    }
                }
            }
            assert_eq!(
                has_no_rigid_proper_subchain(&rows),
                brute_no_rigid_proper(&rows),
                "{rows:?}"
            );
        }
    }

    #[test]
    fn cut_vertex_and_connectivity() {
        let bowtie = rows_of(5, &[(0, 1), (1, 2), (2, 0), (2, 3), (3, 4), (4, 2)]);
        assert!(is_connected(&bowtie));
        assert!(has_cut_vertex(&bowtie));
        let c5 = rows_of(5, &[(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)]);
        assert!(!has_cut_vertex(&c5));
        assert!(!is_connected(&rows_of(4, &[(0, 1), (2, 3)])));
    }
}
