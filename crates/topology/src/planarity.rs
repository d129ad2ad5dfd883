//! Exact planarity test for simple graphs of at most 64 vertices.
//!
//! # Algorithm
//! The test of Demoucron, Malgrange and Pertuiset ("Graphes planaires: reconnaissance et
//! construction de représentations planaires topologiques", 1964), run on each biconnected
//! component, after a planarity-preserving reduction:
//!
//! 1. **Reduction.** Vertices of degree 0 or 1 are deleted and vertices of degree 2 are
//!    suppressed (the path u–v–w becomes the edge uw, or v is just deleted when uw is
//!    already an edge), until every vertex has degree at least 3. Both steps preserve
//!    planarity both ways. Kinematic chains are mostly binary links (degree 2), so this
//!    usually leaves a graph of a handful of vertices, which is why the atlas filter is
//!    cheap.
//! 2. **Counting rejects and accepts.** A non-planar graph contains a subdivision of K5 or
//!    K3,3 (Kuratowski), hence at least 5 vertices and 9 edges; a planar graph with v ≥ 3
//!    vertices has at most 3v − 6 edges (Euler). These decide most graphs at once; they
//!    never replace step 3.
//! 3. **Blocks.** A graph is planar iff each biconnected component is (blocks share at most
//!    one vertex, and embeddings glue at cut vertices). Blocks are found with Tarjan's
//!    low-point depth-first search; the edges of a block are exactly the edges between its
//!    vertices.
//! 4. **DMP on a block.** Start from an embedded cycle H (two faces). Repeatedly compute the
//!    *fragments* of the block relative to H — each edge not in H joining two vertices of
//!    H, and each connected component of the block minus V(H) together with its edges to H
//!    — and for each fragment its *admissible* faces, those whose boundary contains all its
//!    attachment vertices. If a fragment has none, the block is not planar. Otherwise pick a
//!    fragment with exactly one admissible face if there is one (else any fragment and any
//!    of its faces), embed one path of it between two attachments into that face, which
//!    splits the face in two, and repeat. When no fragment is left, H is the whole block,
//!    embedded. The theorem of DMP is that, for a planar biconnected graph, this greedy
//!    choice never goes wrong, so failing to place a fragment proves non-planarity.
//!
//! Every face of H is a simple cycle (H stays biconnected), so a face is stored as its
//! vertex cycle plus a bitset of its vertices, and "the face contains all attachments" is a
//! single mask test.
//!
//! DMP was preferred to the linear-time tests (Hopcroft–Tarjan, left-right, Boyer–Myrvold)
//! because at this size (at most 64 vertices, in practice a dozen after reduction) constant
//! factors rule, bitset rows make every fragment and face operation a few word operations,
//! and DMP is short enough to be checked by reading.
//!
//! # Complexity
//! With n ≤ 64, a bitset row is one word. Reduction and blocks take O(n + e). DMP adds at
//! least one edge per round, so it runs at most e − n + 1 rounds per block; a round finds
//! the fragments in O(n + e) and tests each against at most 2n − 4 faces, and splitting a
//! face costs O(n). In total O(e · (e + n · f)) word operations, where f ≤ e is the number
//! of fragments: O(n³) in the worst case, microseconds for the 16-vertex graphs of the atlas.

use crate::bits::{MAX_VERTICES, bit, bits, low_mask};

/// Whether the simple graph given by bitset rows is planar.
///
/// `rows[v]` has bit u set when u and v are adjacent. The rows are read as the undirected
/// graph they describe: loops and bits at or beyond `rows.len()` are ignored, and an edge
/// given in only one of its two rows still counts. Disconnected graphs are allowed.
///
/// # Panics
/// If `rows.len()` exceeds [`MAX_VERTICES`].
///
/// # Complexity
/// O(n³) word operations in the worst case; see the [module documentation](self).
pub fn is_planar(rows: &[u64]) -> bool {
    let n = rows.len();
    assert!(
        n <= MAX_VERTICES,
        "planarity test supports at most {MAX_VERTICES} vertices"
    );
    let all = low_mask(n);
    let mut g = [0u64; MAX_VERTICES];
    for (v, &r) in rows.iter().enumerate() {
        let r = r & all & !bit(v);
        g[v] |= r;
        for u in bits(r) {
            g[u] |= bit(v);
        }
    }
    let alive = reduce(&mut g, all);
    if !passes_counts(&g, alive) {
        return false;
    }
    if alive.count_ones() < 5 || edges_within(&g, alive) < 9 {
        return true;
    }
    let mut blocks = Blocks::new(&g);
    for v in bits(alive) {
        if blocks.disc[v] == 0 {
            blocks.visit(v, usize::MAX);
        }
    }
    blocks
        .found
        .iter()
        .all(|&block| passes_counts(&g, block) && block_is_planar(&g, block))
}

/// Deletes vertices of degree ≤ 1 and suppresses vertices of degree 2 until none is left;
/// returns the remaining vertex set. The rows of removed vertices become empty.
fn reduce(g: &mut [u64; MAX_VERTICES], mut alive: u64) -> u64 {
    let mut work = alive;
    while work != 0 {
        let v = work.trailing_zeros() as usize;
        work &= work - 1;
        let nb = g[v];
        if alive & bit(v) == 0 || nb.count_ones() > 2 {
            continue;
        }
        alive &= !bit(v);
        g[v] = 0;
        for u in bits(nb) {
            g[u] &= !bit(v);
        }
        work |= nb;
        if nb.count_ones() == 2 {
            let u = nb.trailing_zeros() as usize;
            let w = (nb & (nb - 1)).trailing_zeros() as usize;
            g[u] |= bit(w);
            g[w] |= bit(u);
        }
    }
    alive
}

/// Number of edges with both ends in `verts`.
fn edges_within(g: &[u64; MAX_VERTICES], verts: u64) -> u32 {
    bits(verts)
        .map(|v| (g[v] & verts).count_ones())
        .sum::<u32>()
        / 2
}

/// The Euler bound e ≤ 3v − 6 on the subgraph induced by `verts` (vacuous below 3 vertices).
fn passes_counts(g: &[u64; MAX_VERTICES], verts: u64) -> bool {
    let v = verts.count_ones();
    v < 3 || edges_within(g, verts) <= 3 * v - 6
}

/// Tarjan's biconnected components, as vertex sets.
struct Blocks<'a> {
    g: &'a [u64; MAX_VERTICES],
    /// Discovery time, 1-based; 0 for unvisited.
    disc: [u8; MAX_VERTICES],
    low: [u8; MAX_VERTICES],
    time: u8,
    stack: Vec<u8>,
    /// Blocks with at least 5 vertices and 9 edges (the others are planar).
    found: Vec<u64>,
}

impl<'a> Blocks<'a> {
    fn new(g: &'a [u64; MAX_VERTICES]) -> Self {
        Blocks {
            g,
            disc: [0; MAX_VERTICES],
            low: [0; MAX_VERTICES],
            time: 0,
            stack: Vec::with_capacity(MAX_VERTICES),
            found: Vec::new(),
        }
    }

    /// Depth-first search from `v`, entered from `parent`. Recursion depth is at most 64.
    fn visit(&mut self, v: usize, parent: usize) {
        self.time += 1;
        self.disc[v] = self.time;
        self.low[v] = self.time;
        self.stack.push(v as u8);
        for w in bits(self.g[v]) {
            if self.disc[w] == 0 {
                self.visit(w, v);
                self.low[v] = self.low[v].min(self.low[w]);
                if self.low[w] >= self.disc[v] {
                    // v separates the subtree of w: pop that subtree as a block with v.
                    let mut block = bit(v);
                    while let Some(x) = self.stack.pop() {
                        block |= bit(x as usize);
                        if x as usize == w {
                            break;
                        }
                    }
                    if block.count_ones() >= 5 && edges_within(self.g, block) >= 9 {
                        self.found.push(block);
                    }
                }
            } else if w != parent {
                self.low[v] = self.low[v].min(self.disc[w]);
            }
        }
    }
}

/// A fragment of the block relative to the embedded subgraph H.
#[derive(Clone, Copy)]
enum Fragment {
    /// An edge not in H between two vertices of H.
    Chord(usize, usize),
    /// A connected component of the block minus V(H) (vertex set), with its attachments.
    Component(u64, u64),
}

/// The first cycle of the embedding: an edge uv of the block closed by a shortest v–u path
/// avoiding that edge, which exists because the block is biconnected.
fn initial_cycle(g: &[u64; MAX_VERTICES], verts: u64) -> Vec<u8> {
    let adj = |v: usize| g[v] & verts;
    let u = verts.trailing_zeros() as usize;
    let v = adj(u).trailing_zeros() as usize;
    let mut parent = [u8::MAX; MAX_VERTICES];
    let mut seen = bit(v);
    let mut frontier = bit(v);
    'bfs: while frontier != 0 {
        let mut next = 0;
        for x in bits(frontier) {
            let mut out = adj(x) & !seen;
            if x == v {
                out &= !bit(u);
            }
            for y in bits(out) {
                parent[y] = x as u8;
                if y == u {
                    break 'bfs;
                }
            }
            seen |= out;
            next |= out;
        }
        frontier = next;
    }
    debug_assert!(parent[u] != u8::MAX, "block is not biconnected");
    let mut cycle = vec![u as u8];
    let mut c = u;
    while c != v {
        c = parent[c] as usize;
        cycle.push(c as u8);
    }
    cycle
}

/// The DMP embedding of one biconnected block (vertex set `verts`, at least 3 vertices).
fn block_is_planar(g: &[u64; MAX_VERTICES], verts: u64) -> bool {
    let adj = |v: usize| g[v] & verts;

    let cycle = initial_cycle(g, verts);
    let mut h_verts = 0u64;
    let mut h_adj = [0u64; MAX_VERTICES];
    for (i, &a) in cycle.iter().enumerate() {
        let b = cycle[(i + 1) % cycle.len()];
        h_verts |= bit(a as usize);
        h_adj[a as usize] |= bit(b as usize);
        h_adj[b as usize] |= bit(a as usize);
    }
    let mask = h_verts;
    let mut faces: Vec<Vec<u8>> = vec![cycle.clone(), cycle];
    let mut face_masks: Vec<u64> = vec![mask, mask];

    loop {
        // Find the fragment to embed: the first one with a single admissible face, else the
        // first one found; stop at once if some fragment has no admissible face.
        let mut chosen: Option<(Fragment, usize)> = None;
        let consider = |frag: Fragment, att: u64, chosen: &mut Option<(Fragment, usize)>| {
            let mut first = usize::MAX;
            let mut count = 0;
            for (i, &fm) in face_masks.iter().enumerate() {
                if fm & att == att {
                    if count == 0 {
                        first = i;
                    }
                    count += 1;
                    if count > 1 {
                        break;
                    }
                }
            }
            match count {
                0 => Err(()),
                1 => {
                    *chosen = Some((frag, first));
                    Ok(true)
                }
                _ => {
                    if chosen.is_none() {
                        *chosen = Some((frag, first));
                    }
                    Ok(false)
                }
            }
        };
        'search: {
            for a in bits(h_verts) {
                let chords = adj(a) & h_verts & !h_adj[a] & !low_mask(a + 1);
                for b in bits(chords) {
                    match consider(Fragment::Chord(a, b), bit(a) | bit(b), &mut chosen) {
                        Err(()) => return false,
                        Ok(true) => break 'search,
                        Ok(false) => {}
                    }
                }
            }
            let mut rest = verts & !h_verts;
            while rest != 0 {
                let comp = component(g, rest.trailing_zeros() as usize, rest);
                rest &= !comp;
                let att = bits(comp).fold(0, |acc, k| acc | adj(k)) & h_verts;
                match consider(Fragment::Component(comp, att), att, &mut chosen) {
                    Err(()) => return false,
                    Ok(true) => break 'search,
                    Ok(false) => {}
                }
            }
        }
        let Some((frag, fi)) = chosen else {
            return true;
        };

        let path = match frag {
            Fragment::Chord(a, b) => vec![a as u8, b as u8],
            Fragment::Component(comp, att) => fragment_path(g, verts, comp, att, h_verts),
        };
        for w in path.windows(2) {
            let (a, b) = (w[0] as usize, w[1] as usize);
            h_adj[a] |= bit(b);
            h_adj[b] |= bit(a);
            h_verts |= bit(a) | bit(b);
        }
        let (f1, f2) = split_face(&faces[fi], &path);
        face_masks[fi] = f1.iter().fold(0, |m, &x| m | bit(x as usize));
        face_masks.push(f2.iter().fold(0, |m, &x| m | bit(x as usize)));
        faces[fi] = f1;
        faces.push(f2);
    }
}

/// The connected component of `start` in the subgraph induced by `allowed`.
fn component(g: &[u64; MAX_VERTICES], start: usize, allowed: u64) -> u64 {
    let mut seen = bit(start);
    let mut frontier = seen;
    while frontier != 0 {
        let next = bits(frontier).fold(0, |acc, x| acc | g[x]) & allowed & !seen;
        seen |= next;
        frontier = next;
    }
    seen
}

/// A path through the component `comp` between two distinct attachments: from the lowest
/// attachment a, into the component, and by breadth-first search to the first vertex that
/// sees another attachment b. The block is biconnected, so the component has at least two
/// attachments and such a path exists.
fn fragment_path(
    g: &[u64; MAX_VERTICES],
    verts: u64,
    comp: u64,
    att: u64,
    h_verts: u64,
) -> Vec<u8> {
    let a = att.trailing_zeros() as usize;
    let start = (g[a] & comp).trailing_zeros() as usize;
    let others = h_verts & verts & !bit(a);
    let mut parent = [u8::MAX; MAX_VERTICES];
    let mut seen = bit(start);
    let mut queue = vec![start as u8];
    let mut head = 0;
    let end = loop {
        let x = queue[head] as usize;
        head += 1;
        if g[x] & others != 0 {
            break x;
        }
        for y in bits(g[x] & comp & !seen) {
            seen |= bit(y);
            parent[y] = x as u8;
            queue.push(y as u8);
        }
    };
    let b = (g[end] & others).trailing_zeros() as usize;
    let mut path = vec![b as u8];
    let mut c = end;
    path.push(c as u8);
    while c != start {
        c = parent[c] as usize;
        path.push(c as u8);
    }
    path.push(a as u8);
    path.reverse();
    path
}

/// Splits the face cycle `face` by the path `p` (ends on the face, interior off it) into
/// the two new face cycles.
fn split_face(face: &[u8], p: &[u8]) -> (Vec<u8>, Vec<u8>) {
    let (a, b) = (p[0], p[p.len() - 1]);
    let len = face.len();
    let ia = face
        .iter()
        .position(|&x| x == a)
        .expect("path start on the face");
    let ib = face
        .iter()
        .position(|&x| x == b)
        .expect("path end on the face");
    let interior = &p[1..p.len() - 1];
    // a … b along the face, then back to a through the path reversed.
    let mut f1: Vec<u8> = (0..=(ib + len - ia) % len)
        .map(|k| face[(ia + k) % len])
        .collect();
    f1.extend(interior.iter().rev());
    // b … a along the face, then back to b through the path.
    let mut f2: Vec<u8> = (0..=(ia + len - ib) % len)
        .map(|k| face[(ib + k) % len])
        .collect();
    f2.extend(interior.iter());
    (f1, f2)
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::bits::rows_from_edges as rows_of;

    #[test]
    fn reduction_keeps_the_core() {
        // K4 with every edge subdivided reduces back to K4.
        let mut edges = Vec::new();
        let mut next = 4;
        for a in 0..4 {
            for b in a + 1..4 {
                edges.push((a, next));
                edges.push((next, b));
                next += 1;
            }
        }
        let rows = rows_of(next, &edges);
        let mut g = [0u64; MAX_VERTICES];
        g[..next].copy_from_slice(&rows);
        let alive = reduce(&mut g, low_mask(next));
        assert_eq!(alive, 0b1111);
        assert_eq!(edges_within(&g, alive), 6);
    }

    #[test]
    fn split_face_gives_two_cycles() {
        let (f1, f2) = split_face(&[0, 1, 2, 3, 4, 5], &[1, 9, 4]);
        assert_eq!(f1, vec![1, 2, 3, 4, 9]);
        assert_eq!(f2, vec![4, 5, 0, 1, 9]);
    }

    #[test]
    fn dmp_directly_on_k33_and_k5() {
        let k33: Vec<(usize, usize)> = (0..3).flat_map(|a| (3..6).map(move |b| (a, b))).collect();
        let rows = rows_of(6, &k33);
        let mut g = [0u64; MAX_VERTICES];
        g[..6].copy_from_slice(&rows);
        assert!(!block_is_planar(&g, low_mask(6)));
        let k5: Vec<(usize, usize)> = (0..5)
            .flat_map(|a| (a + 1..5).map(move |b| (a, b)))
            .collect();
        let rows = rows_of(5, &k5);
        g[..5].copy_from_slice(&rows);
        g[5] = 0;
        assert!(!block_is_planar(&g, low_mask(5)));
        // K5 minus an edge is planar.
        let rows = rows_of(5, &k5[1..]);
        g[..5].copy_from_slice(&rows);
        assert!(block_is_planar(&g, low_mask(5)));
    }
}
