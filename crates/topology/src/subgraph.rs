//! Subgraph search: embeddings of a small typed graph (the prescribed parts) in a larger one
//! (a mechanism of the atlas), under the constraints of the number synthesis.
//!
//! Words as in petgraph: an *embedding* here is a **monomorphism** (an injective map that
//! sends every pattern joint to a host joint of the same type; host joints between images
//! of non-adjacent pattern vertices are allowed), because the paper's mechanism 20 joins
//! prescribed bodies that the initial graph does not. An *induced* embedding also maps
//! non-joints to non-joints; it is what "submechanism" (links deleted with their joints)
//! means in the pseudo-isomorphism test.
//!
//! # Complexity
//! Backtracking over pattern vertices in a fixed order, with candidates filtered by type,
//! degree, distance and the joints to already-mapped vertices: at most n_host^n_pattern
//! leaves, in practice a few hundred for the flap-tab (four prescribed bodies) in an
//! eight-link mechanism.

use crate::bits::{bit, bits, low_mask};
use crate::graph::TypeMatrix;

/// The prescribed parts as a pattern, with the constraints of eqs. (8)–(10).
#[derive(Clone, Debug)]
pub struct Pattern {
    /// Type adjacency matrix of the pattern (T_ini): link types must match exactly (8), and
    /// every pattern joint must map onto a host joint of the same type.
    pub matrix: TypeMatrix,
    /// Degree bounds of each pattern vertex's image in the host (eq. 9).
    pub degree: Vec<(usize, usize)>,
    /// Distance bounds from the image of `root` (eq. 10), per pattern vertex.
    pub distance: Vec<Option<(usize, usize)>>,
    /// The pattern vertex distances are measured from (the ground).
    pub root: usize,
    /// Pattern vertex pairs whose images must not be joined.
    pub forbidden: Vec<(usize, usize)>,
}

/// Breadth-first distances from `source` (usize::MAX where unreachable).
pub fn distances(rows: &[u64], source: usize) -> Vec<usize> {
    let n = rows.len();
    let mut dist = vec![usize::MAX; n];
    dist[source] = 0;
    let mut frontier = bit(source);
    let mut seen = frontier;
    let mut d = 0;
    while frontier != 0 {
        d += 1;
        let mut next = 0;
        for v in bits(frontier) {
            next |= rows[v];
        }
        next &= !seen;
        for v in bits(next) {
            dist[v] = d;
        }
        seen |= next;
        frontier = next;
    }
    dist
}

/// Calls `found(map)` for every embedding of `pattern` in `host` satisfying the pattern's
/// constraints, where `map[i]` is the host vertex of pattern vertex `i`. The order is
/// deterministic: the search places the root first, so embeddings come in lexicographic
/// order of the key `(map[root], map[0], …, map[k−1] without map[root])`, that is by the
/// root's image first, then by the images of the other pattern vertices in index order.
/// This is lexicographic order of `map` itself only when `root == 0`; e.g. with `root = 1`
/// the map `[5, 2]` comes before `[2, 5]`. (Callers rely on this order; it is not changed.)
pub fn for_each_embedding(pattern: &Pattern, host: &TypeMatrix, mut found: impl FnMut(&[usize])) {
    let k = pattern.matrix.order();
    let n = host.order();
    if k > n || k == 0 {
        return;
    }
    // Order: the root first (its image fixes the distances), then by id.
    let mut order: Vec<usize> = vec![pattern.root];
    order.extend((0..k).filter(|&i| i != pattern.root));
    let mut forbidden = vec![0u64; k];
    for &(a, b) in &pattern.forbidden {
        forbidden[a] |= bit(b);
        forbidden[b] |= bit(a);
    }
    let mut map = vec![usize::MAX; k];
    let mut dist: Vec<usize> = Vec::new();
    let mut state = SearchState {
        pattern,
        host,
        order: &order,
        forbidden: &forbidden,
        n,
    };
    state.extend(0, &mut map, 0, &mut dist, &mut found);
}

struct SearchState<'a> {
    pattern: &'a Pattern,
    host: &'a TypeMatrix,
    order: &'a [usize],
    forbidden: &'a [u64],
    n: usize,
}

impl SearchState<'_> {
    fn candidate_ok(&self, i: usize, v: usize, map: &[usize], dist: &[usize]) -> bool {
        let (p, h) = (&self.pattern.matrix, self.host);
        if p.link(i) != h.link(v) {
            return false;
        }
        let (lo, hi) = self.pattern.degree[i];
        let d = h.degree(v);
        if d < lo || d > hi {
            return false;
        }
        if let Some((dmin, dmax)) = self.pattern.distance[i] {
            let dv = dist[v];
            if dv < dmin || dv > dmax {
                return false;
            }
        }
        for (j, &w) in map.iter().enumerate() {
            if w == usize::MAX {
                continue;
            }
            match p.joint(i, j) {
                Some(t) if h.joint(v, w) != Some(t) => return false,
                None if self.forbidden[i] & bit(j) != 0 && h.joint(v, w).is_some() => return false,
                _ => {}
            }
        }
        true
    }

    fn extend(
        &mut self,
        depth: usize,
        map: &mut [usize],
        used: u64,
        dist: &mut Vec<usize>,
        found: &mut impl FnMut(&[usize]),
    ) {
        if depth == self.order.len() {
            found(map);
            return;
        }
        let i = self.order[depth];
        for v in bits(low_mask(self.n) & !used) {
            if depth == 0 {
                *dist = distances(self.host.rows(), v);
            }
            if !self.candidate_ok(i, v, map, dist) {
                continue;
            }
            map[i] = v;
            self.extend(depth + 1, map, used | bit(v), dist, found);
            map[i] = usize::MAX;
        }
    }
}

/// Whether `small` is an induced, colour- and type-preserving subgraph of `big`: some
/// injective map keeps vertex colours, link types, joint types and non-joints. Used for
/// "obtained by deleting links together with their joints".
pub fn has_induced_embedding(
    small: &TypeMatrix,
    small_colour: &[u32],
    big: &TypeMatrix,
    big_colour: &[u32],
) -> bool {
    let (k, n) = (small.order(), big.order());
    if k > n {
        return false;
    }
    // Quick reject: every colour must be available often enough.
    let mut need: Vec<u32> = small_colour.to_vec();
    let mut have: Vec<u32> = big_colour.to_vec();
    need.sort_unstable();
    have.sort_unstable();
    let mut h = have.iter().peekable();
    for c in &need {
        loop {
            match h.next() {
                Some(x) if x == c => break,
                Some(x) if x < c => continue,
                _ => return false,
            }
        }
    }
    // Match vertices in breadth-first order so that each has a mapped neighbour early.
    let mut order = Vec::with_capacity(k);
    let mut placed = 0u64;
    while order.len() < k {
        let start = (0..k)
            .find(|&v| placed & bit(v) == 0)
            .expect("unplaced vertex");
        let mut queue = vec![start];
        placed |= bit(start);
        let mut head = 0;
        while head < queue.len() {
            let v = queue[head];
            head += 1;
            for u in bits(small.neighbours(v) & !placed) {
                placed |= bit(u);
                queue.push(u);
            }
        }
        order.extend(queue);
    }
    let mut map = vec![usize::MAX; k];
    induced_extend(small, small_colour, big, big_colour, &order, 0, &mut map, 0)
}

#[allow(clippy::too_many_arguments)]
fn induced_extend(
    small: &TypeMatrix,
    sc: &[u32],
    big: &TypeMatrix,
    bc: &[u32],
    order: &[usize],
    depth: usize,
    map: &mut [usize],
    used: u64,
) -> bool {
    if depth == order.len() {
        return true;
    }
    let i = order[depth];
    'candidates: for v in bits(low_mask(big.order()) & !used) {
        if bc[v] != sc[i] || big.link(v) != small.link(i) || big.degree(v) < small.degree(i) {
            continue;
        }
        for (j, &w) in map.iter().enumerate() {
            if w != usize::MAX && small.joint(i, j) != big.joint(v, w) {
                continue 'candidates;
            }
        }
        map[i] = v;
        if induced_extend(small, sc, big, bc, order, depth + 1, map, used | bit(v)) {
            return true;
        }
        map[i] = usize::MAX;
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::{JointType, LinkType};

    fn watt_six_bar() -> TypeMatrix {
        // Ternaries 0 and 1 joined; loops 0-2-3-1 and 0-4-5-1.
        let mut t = TypeMatrix::new(6);
        for (a, b) in [(0, 1), (0, 2), (2, 3), (3, 1), (0, 4), (4, 5), (5, 1)] {
            t.add_joint(a, b, JointType::Revolute);
        }
        t
    }

    #[test]
    fn distances_by_bfs() {
        let t = watt_six_bar();
        assert_eq!(distances(t.rows(), 2), vec![1, 2, 0, 1, 2, 3]);
    }

    #[test]
    fn embeddings_respect_types_degrees_and_distances() {
        let mut host = watt_six_bar();
        host.set_link(2, LinkType::Ground);
        // Pattern: ground (0) joined to an actuator (1), and a guided body (2) at distance 2.
        let mut p = TypeMatrix::new(3);
        p.set_link(0, LinkType::Ground);
        p.add_joint(0, 1, JointType::Revolute);
        let pattern = Pattern {
            matrix: p,
            degree: vec![(0, 64), (0, 64), (0, 64)],
            distance: vec![None, None, Some((2, 2))],
            root: 0,
            forbidden: vec![],
        };
        let mut maps = Vec::new();
        for_each_embedding(&pattern, &host, |m| maps.push(m.to_vec()));
        // Ground 2's neighbours are 0 and 3; distance-2 links are 1 and 4.
        assert_eq!(
            maps,
            vec![vec![2, 0, 1], vec![2, 0, 4], vec![2, 3, 1], vec![2, 3, 4]]
        );
        // Forbidding the actuator–guided joint removes the maps where they are adjacent
        // (0–1, 0–4 and 3–1 are joints of the host).
        let pattern = Pattern {
            forbidden: vec![(1, 2)],
            ..pattern
        };
        let mut maps = Vec::new();
        for_each_embedding(&pattern, &host, |m| maps.push(m.to_vec()));
        assert_eq!(maps, vec![vec![2, 3, 4]]);
    }

    #[test]
    fn induced_embedding_of_a_four_bar_in_a_six_bar() {
        let six = watt_six_bar();
        let four = TypeMatrix::from_rows(&[0b1010, 0b0101, 0b1010, 0b0101]);
        assert!(has_induced_embedding(&four, &[1; 4], &six, &[1; 6]));
        // A triangle is not an induced subgraph of the Watt chain.
        let tri = TypeMatrix::from_rows(&[0b110, 0b101, 0b011]);
        assert!(!has_induced_embedding(&tri, &[1; 3], &six, &[1; 6]));
        // Colours must match.
        let mut colours = [1; 6];
        colours[0] = 7;
        assert!(!has_induced_embedding(&four, &[7, 7, 1, 1], &six, &colours));
    }
}
