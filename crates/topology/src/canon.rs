//! Canonical labelling of graphs with coloured vertices and coloured edges.
//!
//! The method is the individualisation–refinement scheme of McKay's nauty, written here
//! because it is the heart of the product (every atlas entry, every occurrence of the
//! number synthesis and every S matrix is identified by it) and because no Rust crate
//! handles edge colours natively at this speed:
//!
//! 1. the vertices start in an ordered partition by colour;
//! 2. the partition is refined until it is *equitable* (every vertex of a cell has, for each
//!    edge colour, the same number of neighbours in every cell); splitting is driven by
//!    counts only, so it commutes with relabelling;
//! 3. while a cell has more than one vertex, each vertex of the first smallest such cell is
//!    individualised in turn (made a cell of its own) and the partition refined again;
//! 4. every discrete partition reached (a leaf) orders the vertices; the canonical code is
//!    the lexicographically largest relabelled adjacency over all leaves.
//!
//! Two leaves with the same relabelled adjacency give an automorphism. Automorphisms prune
//! the search (a child in the same orbit, under the found automorphisms that fix the
//! current path, as an explored sibling is skipped; a subtree shown equivalent to an
//! explored one is abandoned) and, as in nauty, the automorphisms found generate the whole
//! automorphism group, whose orbits and order are returned.
//!
//! The code is an equivalent of the paper's degree code DC(T) (section 3.1.3): a maximum
//! over vertex orderings, but over the leaves of the search tree instead of over all
//! permutations within degree classes, so two graphs get the same code exactly when they
//! are isomorphic with colours preserved; the numbers differ from the paper's.
//!
//! # Complexity
//! Refinement costs O(n² · colours) word operations per pass for n ≤ 64. The number of
//! leaves visited is small for the sparse graphs of linkages (one or a few); highly
//! symmetric graphs are tamed by automorphism pruning.

use crate::bits::{MAX_VERTICES, bit, bits};

/// A graph with coloured vertices and coloured edges, the input of the canonical labelling.
///
/// Edges of each colour are stored as one layer of bitset rows. Vertex colours and layer
/// colours are arbitrary integers; only their values and order matter, never the vertex
/// numbering.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ColouredGraph {
    vertex_colour: Vec<u32>,
    /// `(colour, rows)` sorted by colour; `rows[v]` is the set of neighbours of `v`.
    layers: Vec<(u32, Vec<u64>)>,
}

impl ColouredGraph {
    /// A graph on `n` vertices of colour 0 and no edges.
    ///
    /// # Panics
    /// If `n` exceeds [`MAX_VERTICES`].
    pub fn new(n: usize) -> Self {
        assert!(n <= MAX_VERTICES, "at most {MAX_VERTICES} vertices");
        ColouredGraph {
            vertex_colour: vec![0; n],
            layers: Vec::new(),
        }
    }

    /// A graph from plain bitset adjacency rows, all vertices and edges of colour 0.
    pub fn from_rows(rows: &[u64]) -> Self {
        let mut g = ColouredGraph::new(rows.len());
        for (u, &row) in rows.iter().enumerate() {
            for v in bits(row) {
                if u < v {
                    g.add_edge(u, v, 0);
                }
            }
        }
        g
    }

    /// Number of vertices.
    pub fn order(&self) -> usize {
        self.vertex_colour.len()
    }

    /// Sets the colour of vertex `v`.
    pub fn set_vertex_colour(&mut self, v: usize, colour: u32) {
        self.vertex_colour[v] = colour;
    }

    /// The colour of vertex `v`.
    pub fn vertex_colour(&self, v: usize) -> u32 {
        self.vertex_colour[v]
    }

    /// Adds the edge `uv` with the given colour (an edge has at most one colour; adding the
    /// same pair again with another colour gives two parallel coloured edges, which the
    /// labelling treats as a combined colour).
    ///
    /// # Panics
    /// On a loop (`u == v`) or a vertex out of range.
    pub fn add_edge(&mut self, u: usize, v: usize, colour: u32) {
        let n = self.order();
        assert!(
            u < n && v < n && u != v,
            "edge {u}-{v} invalid for {n} vertices"
        );
        let idx = match self.layers.binary_search_by_key(&colour, |(c, _)| *c) {
            Ok(i) => i,
            Err(i) => {
                self.layers.insert(i, (colour, vec![0; n]));
                i
            }
        };
        let rows = &mut self.layers[idx].1;
        rows[u] |= bit(v);
        rows[v] |= bit(u);
    }

    /// The colour of the edge `uv`, if there is one (the lowest colour where several).
    pub fn edge_colour(&self, u: usize, v: usize) -> Option<u32> {
        self.layers
            .iter()
            .find(|(_, rows)| rows[u] & bit(v) != 0)
            .map(|(c, _)| *c)
    }

    /// Union of all layers: the plain adjacency rows.
    pub fn adjacency(&self) -> Vec<u64> {
        let mut rows = vec![0u64; self.order()];
        for (_, layer) in &self.layers {
            for (r, l) in rows.iter_mut().zip(layer) {
                *r |= l;
            }
        }
        rows
    }

    /// The graph relabelled so that vertex `v` becomes `perm[v]`.
    pub fn permuted(&self, perm: &[usize]) -> ColouredGraph {
        let n = self.order();
        let mut g = ColouredGraph::new(n);
        for (v, &c) in self.vertex_colour.iter().enumerate() {
            g.vertex_colour[perm[v]] = c;
        }
        for (c, rows) in &self.layers {
            for u in 0..n {
                for v in bits(rows[u]) {
                    if u < v {
                        g.add_edge(perm[u], perm[v], *c);
                    }
                }
            }
        }
        g
    }

    /// The canonical form: code, canonical order, automorphism orbits and group order.
    pub fn canonical_form(&self) -> CanonicalForm {
        Search::new(self).run()
    }

    /// The canonical code alone.
    pub fn canonical_code(&self) -> CanonicalCode {
        self.canonical_form().code
    }
}

/// A canonical code: equal for two graphs exactly when they are isomorphic with vertex and
/// edge colours preserved. Ordered (lexicographically), hashable, cheap to compare.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CanonicalCode(pub Vec<u64>);

impl CanonicalCode {
    /// A compact hexadecimal rendering, for tables and JSON.
    pub fn to_hex(&self) -> String {
        let mut s = String::with_capacity(self.0.len() * 4);
        for w in &self.0 {
            s.push_str(&format!("{w:x}."));
        }
        s.pop();
        s
    }
}

/// Everything the canonical labelling finds out about a graph.
#[derive(Clone, Debug)]
pub struct CanonicalForm {
    /// The canonical code.
    pub code: CanonicalCode,
    /// `order[i]` is the vertex placed at canonical position `i`.
    pub order: Vec<usize>,
    /// `orbit[v]` is the smallest vertex in the automorphism orbit of `v`.
    pub orbit: Vec<usize>,
    /// Generators of the automorphism group, each as `perm[v]` = image of `v`.
    pub generators: Vec<Vec<usize>>,
    /// Order of the automorphism group (as f64: it can exceed u64 for large symmetric graphs).
    pub group_order: f64,
}

impl CanonicalForm {
    /// `position[v]`: the canonical position of vertex `v` (inverse of `order`).
    pub fn positions(&self) -> Vec<usize> {
        let mut pos = vec![0; self.order.len()];
        for (i, &v) in self.order.iter().enumerate() {
            pos[v] = i;
        }
        pos
    }

    /// One representative (the smallest vertex) per orbit, ascending.
    pub fn orbit_representatives(&self) -> Vec<usize> {
        (0..self.orbit.len())
            .filter(|&v| self.orbit[v] == v)
            .collect()
    }
}

/// An ordered partition of the vertices: `lab` lists vertices cell by cell.
#[derive(Clone, Copy)]
struct Partition {
    lab: [u8; MAX_VERTICES],
    /// `pos[v]`: index of `v` in `lab`.
    pos: [u8; MAX_VERTICES],
    /// For each index in `lab`, the start index of its cell.
    start: [u8; MAX_VERTICES],
    /// For each cell start, the end index (exclusive) of the cell.
    end: [u8; MAX_VERTICES],
    cells: usize,
}

/// Union–find over vertices, for orbits.
struct Orbits {
    parent: [u8; MAX_VERTICES],
}

impl Orbits {
    fn new(n: usize) -> Self {
        let mut parent = [0u8; MAX_VERTICES];
        for (i, p) in parent.iter_mut().enumerate().take(n) {
            *p = i as u8;
        }
        Orbits { parent }
    }
    fn find(&mut self, mut x: usize) -> usize {
        while self.parent[x] as usize != x {
            let p = self.parent[x] as usize;
            self.parent[x] = self.parent[p];
            x = p;
        }
        x
    }
    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            // Keep the smaller vertex as root so that roots are the orbit minima.
            let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
            self.parent[hi] = lo as u8;
        }
    }
    fn from_generators<'a>(n: usize, gens: impl Iterator<Item = &'a Vec<usize>>) -> Self {
        let mut o = Orbits::new(n);
        for g in gens {
            for (v, &w) in g.iter().enumerate() {
                o.union(v, w);
            }
        }
        o
    }
}

/// State of one canonical labelling run.
struct Search<'g> {
    g: &'g ColouredGraph,
    n: usize,
    first_leaf: Option<(Vec<u64>, [u8; MAX_VERTICES])>,
    first_path: Vec<usize>,
    best_leaf: Option<(Vec<u64>, [u8; MAX_VERTICES])>,
    best_path: Vec<usize>,
    generators: Vec<Vec<usize>>,
    path: Vec<usize>,
    /// Orbit sizes of the first path's chosen vertex under the stabiliser, per level.
    first_path_orbit_sizes: Vec<usize>,
}

impl<'g> Search<'g> {
    fn new(g: &'g ColouredGraph) -> Self {
        Search {
            g,
            n: g.order(),
            first_leaf: None,
            first_path: Vec::new(),
            best_leaf: None,
            best_path: Vec::new(),
            generators: Vec::new(),
            path: Vec::new(),
            first_path_orbit_sizes: Vec::new(),
        }
    }

    fn run(mut self) -> CanonicalForm {
        let n = self.n;
        let mut p = self.initial_partition();
        let mut queue: Vec<u8> = Vec::with_capacity(n);
        let mut x = 0;
        while x < n {
            queue.push(x as u8);
            x = p.end[x] as usize;
        }
        self.refine(&mut p, queue);
        self.search(&p, true);

        let (rows, lab) = self
            .best_leaf
            .take()
            .unwrap_or((Vec::new(), [0; MAX_VERTICES]));
        let order: Vec<usize> = lab[..n].iter().map(|&v| v as usize).collect();
        let mut code = Vec::with_capacity(2 + n + rows.len() + self.g.layers.len());
        code.push(n as u64);
        code.extend(order.iter().map(|&v| self.g.vertex_colour[v] as u64));
        code.push(self.g.layers.len() as u64);
        for (i, (c, _)) in self.g.layers.iter().enumerate() {
            code.push(*c as u64);
            code.extend_from_slice(&rows[i * n..(i + 1) * n]);
        }
        let mut orbits = Orbits::from_generators(n, self.generators.iter());
        let orbit = (0..n).map(|v| orbits.find(v)).collect();
        let group_order = self
            .first_path_orbit_sizes
            .iter()
            .map(|&s| s as f64)
            .product();
        CanonicalForm {
            code: CanonicalCode(code),
            order,
            orbit,
            generators: self.generators,
            group_order,
        }
    }

    fn initial_partition(&self) -> Partition {
        let n = self.n;
        let mut p = Partition {
            lab: [0; MAX_VERTICES],
            pos: [0; MAX_VERTICES],
            start: [0; MAX_VERTICES],
            end: [0; MAX_VERTICES],
            cells: 0,
        };
        let mut verts: Vec<usize> = (0..n).collect();
        verts.sort_by_key(|&v| self.g.vertex_colour[v]);
        for (i, &v) in verts.iter().enumerate() {
            p.lab[i] = v as u8;
            p.pos[v] = i as u8;
        }
        let mut s = 0;
        while s < n {
            let c = self.g.vertex_colour[verts[s]];
            let mut e = s + 1;
            while e < n && self.g.vertex_colour[verts[e]] == c {
                e += 1;
            }
            for i in s..e {
                p.start[i] = s as u8;
            }
            p.end[s] = e as u8;
            p.cells += 1;
            s = e;
        }
        p
    }

    /// The count signature of `v` towards the vertex set `w`: neighbours per edge colour,
    /// packed 7 bits per layer (counts never exceed 64). With more than 9 layers the
    /// signature is folded, which stays invariant (a pure function of the counts).
    #[inline]
    fn signature(&self, v: usize, w: u64) -> u64 {
        let mut key = 0u64;
        for (_, rows) in &self.g.layers {
            key = key
                .wrapping_mul(128)
                .wrapping_add((rows[v] & w).count_ones() as u64);
        }
        key
    }

    /// Refines `p` to the coarsest equitable partition finer than it, using the cells whose
    /// starts are in `queue` as the first splitters.
    fn refine(&self, p: &mut Partition, mut queue: Vec<u8>) {
        let n = self.n;
        let mut in_queue = [false; MAX_VERTICES];
        for &s in &queue {
            in_queue[s as usize] = true;
        }
        let mut head = 0;
        let mut keys = [0u64; MAX_VERTICES];
        while head < queue.len() && p.cells < n {
            let ws = queue[head] as usize;
            head += 1;
            in_queue[ws] = false;
            let mut wset = 0u64;
            for i in ws..p.end[ws] as usize {
                wset |= bit(p.lab[i] as usize);
            }
            let mut x = 0;
            while x < n {
                let xe = p.end[x] as usize;
                if xe - x == 1 {
                    x = xe;
                    continue;
                }
                let mut same = true;
                for i in x..xe {
                    keys[i] = self.signature(p.lab[i] as usize, wset);
                    same &= keys[i] == keys[x];
                }
                if same {
                    x = xe;
                    continue;
                }
                // Insertion sort of the cell by key (cells are small).
                for i in x + 1..xe {
                    let (k, v) = (keys[i], p.lab[i]);
                    let mut j = i;
                    while j > x && keys[j - 1] > k {
                        keys[j] = keys[j - 1];
                        p.lab[j] = p.lab[j - 1];
                        j -= 1;
                    }
                    keys[j] = k;
                    p.lab[j] = v;
                }
                // Split into fragments of equal key.
                let was_queued = in_queue[x];
                let mut frags: Vec<(usize, usize)> = Vec::new();
                let mut fs = x;
                for i in x + 1..=xe {
                    if i == xe || keys[i] != keys[fs] {
                        frags.push((fs, i));
                        fs = i;
                    }
                }
                let largest = frags
                    .iter()
                    .enumerate()
                    .max_by_key(|(k, (s, e))| (e - s, usize::MAX - k))
                    .map(|(k, _)| k)
                    .unwrap_or(0);
                for (k, &(s, e)) in frags.iter().enumerate() {
                    for i in s..e {
                        p.start[i] = s as u8;
                        p.pos[p.lab[i] as usize] = i as u8;
                    }
                    p.end[s] = e as u8;
                    let enqueue = if was_queued { s != x } else { k != largest };
                    if enqueue && !in_queue[s] {
                        in_queue[s] = true;
                        queue.push(s as u8);
                    }
                }
                p.cells += frags.len() - 1;
                x = xe;
            }
        }
    }

    /// The partition with vertex `v` individualised, refined.
    fn individualise(&self, p: &Partition, v: usize) -> Partition {
        let mut q = *p;
        let i = q.pos[v] as usize;
        let s = q.start[i] as usize;
        let e = q.end[s] as usize;
        // Move v to the front of its cell.
        let u = q.lab[s];
        q.lab[i] = u;
        q.pos[u as usize] = i as u8;
        q.lab[s] = v as u8;
        q.pos[v] = s as u8;
        q.end[s] = (s + 1) as u8;
        for k in s + 1..e {
            q.start[k] = (s + 1) as u8;
        }
        q.end[s + 1] = e as u8;
        q.cells += 1;
        self.refine(&mut q, vec![s as u8]);
        q
    }

    /// Relabelled adjacency rows of a discrete partition: layer by layer, row by row.
    fn leaf_rows(&self, p: &Partition) -> Vec<u64> {
        let n = self.n;
        let mut rows = Vec::with_capacity(n * self.g.layers.len());
        for (_, layer) in &self.g.layers {
            for i in 0..n {
                let mut r = 0u64;
                for u in bits(layer[p.lab[i] as usize]) {
                    // Highest position in the highest bit: larger codes favour early rows
                    // adjacent to early positions, as the paper's row codes do.
                    r |= bit(n - 1 - p.pos[u] as usize);
                }
                rows.push(r);
            }
        }
        rows
    }

    fn automorphism(&self, a: &[u8; MAX_VERTICES], b: &[u8; MAX_VERTICES]) -> Vec<usize> {
        let mut perm = vec![0; self.n];
        for i in 0..self.n {
            perm[a[i] as usize] = b[i] as usize;
        }
        perm
    }

    /// Depth of the common prefix of the current path and `other`.
    fn common_depth(&self, other: &[usize]) -> usize {
        self.path
            .iter()
            .zip(other)
            .take_while(|(a, b)| a == b)
            .count()
    }

    /// Processes a leaf. Returns the depth to which the search may jump back: the level of
    /// the common ancestor with an equivalent, already explored leaf, if any.
    fn leaf(&mut self, p: &Partition) -> Option<usize> {
        let rows = self.leaf_rows(p);
        match &self.first_leaf {
            None => {
                self.first_leaf = Some((rows.clone(), p.lab));
                self.first_path = self.path.clone();
                self.best_leaf = Some((rows, p.lab));
                self.best_path = self.path.clone();
                return None;
            }
            Some((first_rows, first_lab)) => {
                if *first_rows == rows {
                    let g = self.automorphism(first_lab, &p.lab);
                    self.generators.push(g);
                    return Some(self.common_depth(&self.first_path.clone()));
                }
            }
        }
        let (best_rows, best_lab) = self.best_leaf.as_ref().expect("best leaf set with first");
        match rows.cmp(best_rows) {
            std::cmp::Ordering::Equal => {
                let g = self.automorphism(best_lab, &p.lab);
                self.generators.push(g);
                Some(self.common_depth(&self.best_path.clone()))
            }
            std::cmp::Ordering::Greater => {
                self.best_leaf = Some((rows, p.lab));
                self.best_path = self.path.clone();
                None
            }
            std::cmp::Ordering::Less => None,
        }
    }

    /// Orbits of the found automorphisms that fix the current path pointwise (a subgroup of
    /// the path's stabiliser, the whole of it once the path's children are explored).
    fn stabiliser_orbits(&self) -> Orbits {
        let path = &self.path;
        let stabiliser = self
            .generators
            .iter()
            .filter(|g| path.iter().all(|&u| g[u] == u));
        Orbits::from_generators(self.n, stabiliser)
    }

    /// Explores the subtree of `p`. Returns `Some(d)` when the search must return to depth
    /// `d` (a subtree found equivalent to an explored one).
    fn search(&mut self, p: &Partition, on_first_path: bool) -> Option<usize> {
        let n = self.n;
        if p.cells == n {
            return self.leaf(p);
        }
        let depth = self.path.len();
        // Target cell: the first smallest non-singleton cell.
        let mut target = (usize::MAX, 0);
        let mut x = 0;
        while x < n {
            let len = p.end[x] as usize - x;
            if len > 1 && len < target.0 {
                target = (len, x);
            }
            x = p.end[x] as usize;
        }
        let (len, ts) = target;
        let cell: Vec<usize> = p.lab[ts..ts + len].iter().map(|&v| v as usize).collect();
        let mut tried: Vec<usize> = Vec::new();
        let mut first_child: Option<usize> = None;
        for &v in &cell {
            let mut orbits = self.stabiliser_orbits();
            let rv = orbits.find(v);
            if tried.iter().any(|&u| orbits.find(u) == rv) {
                continue;
            }
            let child = self.individualise(p, v);
            self.path.push(v);
            let first = on_first_path && first_child.is_none();
            let jump = self.search(&child, first);
            self.path.pop();
            tried.push(v);
            first_child.get_or_insert(v);
            if let Some(d) = jump
                && d < depth
            {
                return Some(d);
            }
        }
        if on_first_path {
            // All children explored: the stabiliser found is complete at this level.
            let mut orbits = self.stabiliser_orbits();
            let f = orbits.find(first_child.expect("a non-singleton cell has a vertex"));
            let size = cell.iter().filter(|&&v| orbits.find(v) == f).count();
            self.first_path_orbit_sizes.push(size);
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cycle(n: usize) -> ColouredGraph {
        let mut g = ColouredGraph::new(n);
        for i in 0..n {
            g.add_edge(i, (i + 1) % n, 0);
        }
        g
    }

    fn petersen() -> ColouredGraph {
        let mut g = ColouredGraph::new(10);
        for i in 0..5 {
            g.add_edge(i, (i + 1) % 5, 0);
            g.add_edge(i, i + 5, 0);
            g.add_edge(5 + i, 5 + (i + 2) % 5, 0);
        }
        g
    }

    #[test]
    fn group_orders_of_classic_graphs() {
        // Closed forms: |Aut(C_n)| = 2n, |Aut(K_n)| = n!, Petersen 120, cube 48.
        assert_eq!(cycle(7).canonical_form().group_order, 14.0);
        let mut k5 = ColouredGraph::new(5);
        for i in 0..5 {
            for j in i + 1..5 {
                k5.add_edge(i, j, 0);
            }
        }
        assert_eq!(k5.canonical_form().group_order, 120.0);
        assert_eq!(petersen().canonical_form().group_order, 120.0);
        let mut cube = ColouredGraph::new(8);
        for i in 0..8 {
            for b in 0..3 {
                let j = i ^ (1 << b);
                if i < j {
                    cube.add_edge(i, j, 0);
                }
            }
        }
        let f = cube.canonical_form();
        assert_eq!(f.group_order, 48.0);
        assert!(f.orbit.iter().all(|&o| o == 0));
    }

    #[test]
    fn edge_colours_are_respected() {
        // A 4-cycle with one edge of another colour: only the reflection fixing that edge.
        let mut a = cycle(4);
        let mut b = ColouredGraph::new(4);
        b.add_edge(0, 1, 1);
        b.add_edge(1, 2, 0);
        b.add_edge(2, 3, 0);
        b.add_edge(3, 0, 0);
        assert_eq!(b.canonical_form().group_order, 2.0);
        assert_ne!(a.canonical_code(), b.canonical_code());
        // Same colours on the opposite edge: isomorphic.
        let mut c = ColouredGraph::new(4);
        c.add_edge(0, 1, 0);
        c.add_edge(1, 2, 0);
        c.add_edge(2, 3, 1);
        c.add_edge(3, 0, 0);
        assert_eq!(b.canonical_code(), c.canonical_code());
        a.set_vertex_colour(0, 5);
        assert_eq!(a.canonical_form().group_order, 2.0);
    }

    #[test]
    fn orbits_of_a_path() {
        let mut g = ColouredGraph::new(4);
        g.add_edge(0, 1, 0);
        g.add_edge(1, 2, 0);
        g.add_edge(2, 3, 0);
        let f = g.canonical_form();
        assert_eq!(f.orbit, vec![0, 1, 1, 0]);
        assert_eq!(f.orbit_representatives(), vec![0, 1]);
    }

    #[test]
    fn empty_and_single_vertex_graphs() {
        let f = ColouredGraph::new(0).canonical_form();
        assert_eq!(f.group_order, 1.0);
        let f = ColouredGraph::new(1).canonical_form();
        assert_eq!(f.order, vec![0]);
    }
}
