//! Cycles and minimum cycle bases of a graph (the paper's "bases of minimal independent
//! loops", section 4.1, Fig. 6a).
//!
//! A cycle basis is a set of J − N + 1 cycles independent over GF(2) (as edge sets). A
//! *minimum* basis has the least total length. Minimum bases need not be unique (the
//! flap-tab eight-bar of eq. (5) has four), and the decomposition explores all of them, so
//! this module enumerates every one: all minimum bases share the same multiset of cycle
//! lengths (cycles form a matroid), so only cycles no longer than the longest cycle of one
//! greedy minimum basis (Horton's greedy choice by increasing length) can take part.
//!
//! # Complexity
//! All simple cycles are listed by depth-first search (exponential in general, a few dozen
//! for linkage graphs of up to 12 links); bases are combinations of those, pruned by length
//! and independence, stopping at `cap` bases.

use crate::bits::{bit, bits};

/// A simple cycle: its vertices in order (starting at the smallest, second vertex smaller
/// than the last) and its edge set as a bitmask over the graph's edge indices.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Cycle {
    /// Vertices in cyclic order.
    pub vertices: Vec<usize>,
    /// Edge set, bit i = edge i of [`edge_list`].
    pub edges: u64,
}

impl Cycle {
    /// Length (number of edges).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Whether the cycle has no vertex (never, for a found cycle).
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }
}

/// Edges `(u, v)` with `u < v` in row order; the index of an edge is its bit in masks.
///
/// # Panics
/// If the graph has more than 64 edges.
pub fn edge_list(rows: &[u64]) -> Vec<(usize, usize)> {
    let mut e = Vec::new();
    for (u, &r) in rows.iter().enumerate() {
        for v in bits(r) {
            if u < v {
                e.push((u, v));
            }
        }
    }
    assert!(e.len() <= 64, "at most 64 edges");
    e
}

/// Every simple cycle of the graph, shortest first, then lexicographically.
pub fn all_cycles(rows: &[u64]) -> Vec<Cycle> {
    let edges = edge_list(rows);
    let index = |a: usize, b: usize| {
        let (u, v) = (a.min(b), a.max(b));
        edges
            .iter()
            .position(|&e| e == (u, v))
            .expect("edge of the graph")
    };
    let n = rows.len();
    let mut out = Vec::new();
    for s in 0..n {
        // Depth-first over vertices > s; a path s → … → x with x adjacent to s closes.
        let mut path = vec![s];
        let mut stack: Vec<Vec<usize>> = vec![bits(rows[s]).filter(|&v| v > s).collect()];
        while let Some(cands) = stack.last_mut() {
            let Some(v) = cands.pop() else {
                stack.pop();
                path.pop();
                continue;
            };
            if path.contains(&v) {
                continue;
            }
            path.push(v);
            if path.len() >= 3 && rows[v] & bit(s) != 0 && path[1] < v {
                let mut mask = 0u64;
                for w in 0..path.len() {
                    mask |= bit(index(path[w], path[(w + 1) % path.len()]));
                }
                out.push(Cycle {
                    vertices: path.clone(),
                    edges: mask,
                });
            }
            stack.push(
                bits(rows[v])
                    .filter(|&w| w > s && !path.contains(&w))
                    .collect(),
            );
        }
    }
    out.sort_by(|a, b| {
        a.len()
            .cmp(&b.len())
            .then_with(|| a.vertices.cmp(&b.vertices))
    });
    out
}

/// Reduces `mask` by the echelon vectors (each with a distinct highest bit, sorted by it,
/// descending); the result is zero exactly when `mask` is in their GF(2) span.
fn reduce(echelon: &[u64], mut mask: u64) -> u64 {
    for &b in echelon {
        let pivot = 63 - b.leading_zeros();
        if mask & (1 << pivot) != 0 {
            mask ^= b;
        }
    }
    mask
}

/// Inserts a vector already reduced by [`reduce`] (so non-zero, with a highest bit that is
/// no existing pivot), keeping the vectors sorted by pivot, descending.
fn insert(echelon: &mut Vec<u64>, reduced: u64) {
    echelon.push(reduced);
    echelon.sort_by_key(|b| std::cmp::Reverse(b.leading_zeros() ^ 63));
}

/// Dimension of the cycle space: J − N + c (c connected components).
pub fn cyclomatic_number(rows: &[u64]) -> usize {
    let n = rows.len();
    let j = edge_list(rows).len();
    let mut seen = 0u64;
    let mut components = 0;
    for s in 0..n {
        if seen & bit(s) != 0 {
            continue;
        }
        components += 1;
        let mut stack = vec![s];
        seen |= bit(s);
        while let Some(x) = stack.pop() {
            for y in bits(rows[x] & !seen) {
                seen |= bit(y);
                stack.push(y);
            }
        }
    }
    j + components - n
}

/// Every minimum cycle basis (at most `cap` of them), each a list of cycles in the order of
/// [`all_cycles`]. Deterministic.
pub fn minimum_cycle_bases(rows: &[u64], cap: usize) -> Vec<Vec<Cycle>> {
    let dim = cyclomatic_number(rows);
    if dim == 0 {
        return vec![Vec::new()];
    }
    let cycles = all_cycles(rows);
    // Greedy minimum basis: its longest cycle bounds every minimum basis.
    let mut echelon = Vec::new();
    let mut weight = 0;
    let mut longest = 0;
    for c in &cycles {
        let r = reduce(&echelon, c.edges);
        if r != 0 {
            insert(&mut echelon, r);
            weight += c.len();
            longest = c.len();
            if echelon.len() == dim {
                break;
            }
        }
    }
    let candidates: Vec<&Cycle> = cycles.iter().filter(|c| c.len() <= longest).collect();
    let mut out = Vec::new();
    search_bases(
        &candidates,
        dim,
        weight,
        0,
        0,
        &mut Vec::new(),
        &mut Vec::new(),
        &mut out,
        cap,
    );
    out
}

#[allow(clippy::too_many_arguments)]
fn search_bases(
    cands: &[&Cycle],
    dim: usize,
    weight: usize,
    start: usize,
    current: usize,
    echelon: &mut Vec<u64>,
    chosen: &mut Vec<usize>,
    out: &mut Vec<Vec<Cycle>>,
    cap: usize,
) {
    if out.len() >= cap {
        return;
    }
    if chosen.len() == dim {
        if current == weight {
            out.push(chosen.iter().map(|&i| cands[i].clone()).collect());
        }
        return;
    }
    let left = dim - chosen.len();
    for i in start..cands.len() {
        // Candidates are sorted by length: the cheapest completion uses the next ones.
        let min_rest: usize = cands[i..].iter().take(left).map(|c| c.len()).sum();
        if current + min_rest > weight {
            break;
        }
        let r = reduce(echelon, cands[i].edges);
        if r == 0 {
            continue;
        }
        let saved = echelon.clone();
        insert(echelon, r);
        chosen.push(i);
        search_bases(
            cands,
            dim,
            weight,
            i + 1,
            current + cands[i].len(),
            echelon,
            chosen,
            out,
            cap,
        );
        chosen.pop();
        *echelon = saved;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::bits::rows_from_edges as rows_of;

    #[test]
    fn cycles_of_k4() {
        let k4 = rows_of(4, &[(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
        let c = all_cycles(&k4);
        // K4 has 4 triangles and 3 four-cycles.
        assert_eq!(c.iter().filter(|c| c.len() == 3).count(), 4);
        assert_eq!(c.iter().filter(|c| c.len() == 4).count(), 3);
        assert_eq!(cyclomatic_number(&k4), 3);
        // Minimum bases: any 3 of the 4 triangles (all independent): 4 bases of weight 9.
        let b = minimum_cycle_bases(&k4, 100);
        assert_eq!(b.len(), 4);
        assert!(
            b.iter()
                .all(|basis| basis.iter().map(Cycle::len).sum::<usize>() == 9)
        );
    }

    #[test]
    fn watt_chain_has_a_unique_minimum_basis() {
        // Ternaries 0, 1 joined; loops 0-2-3-1 and 0-4-5-1: two 4-cycles, one 6-cycle.
        let w = rows_of(6, &[(0, 1), (0, 2), (2, 3), (3, 1), (0, 4), (4, 5), (5, 1)]);
        assert_eq!(all_cycles(&w).len(), 3);
        let b = minimum_cycle_bases(&w, 100);
        assert_eq!(b.len(), 1);
        assert_eq!(b[0].iter().map(Cycle::len).collect::<Vec<_>>(), vec![4, 4]);
    }

    #[test]
    fn the_eq5_eight_bar_has_four_minimum_bases() {
        // Vertices: 0 ground, 1 flap, 2 tab, 3 actuator, 4..7 = links 5..8 of eq. (5).
        let g = rows_of(
            8,
            &[
                (0, 3),
                (0, 4),
                (1, 4),
                (1, 6),
                (1, 7),
                (2, 3),
                (2, 6),
                (2, 7),
                (3, 5),
                (4, 5),
            ],
        );
        assert_eq!(cyclomatic_number(&g), 3);
        let b = minimum_cycle_bases(&g, 100);
        // 1-7-2-8 (4) and 0-3-6-5 (4) are in every basis, with one of four 6-cycles.
        assert_eq!(b.len(), 4);
        for basis in &b {
            assert_eq!(
                basis.iter().map(Cycle::len).collect::<Vec<_>>(),
                vec![4, 4, 6]
            );
        }
    }
}
