//! Planarity test against independent references: classical graph families whose
//! planarity is textbook knowledge, and the networkx fixture (`check_planarity` answers on
//! the whole graph atlas up to 7 vertices and a few thousand random graphs on 8..14 and
//! 62..64 vertices; see tools/make_graph_fixtures.py).

use linksyn_topology::bits::bit;
use linksyn_topology::planarity::is_planar;

use linksyn_topology::bits::rows_from_edges as rows_of;

fn edges_of(rows: &[u64]) -> Vec<(usize, usize)> {
    let mut e = Vec::new();
    for (a, &r) in rows.iter().enumerate() {
        for b in a + 1..rows.len() {
            if r >> b & 1 == 1 {
                e.push((a, b));
            }
        }
    }
    e
}

fn complete(n: usize) -> Vec<(usize, usize)> {
    (0..n)
        .flat_map(|a| (a + 1..n).map(move |b| (a, b)))
        .collect()
}

fn complete_bipartite(p: usize, q: usize) -> Vec<(usize, usize)> {
    (0..p)
        .flat_map(|a| (p..p + q).map(move |b| (a, b)))
        .collect()
}

fn cycle(n: usize) -> Vec<(usize, usize)> {
    (0..n).map(|i| (i, (i + 1) % n)).collect()
}

/// Wheel with hub 0 and rim 1..=k.
fn wheel(k: usize) -> Vec<(usize, usize)> {
    (1..=k).flat_map(|i| [(0, i), (i, i % k + 1)]).collect()
}

fn grid(w: usize, h: usize) -> Vec<(usize, usize)> {
    let mut e = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let v = y * w + x;
            if x + 1 < w {
                e.push((v, v + 1));
            }
            if y + 1 < h {
                e.push((v, v + w));
            }
        }
    }
    e
}

/// Every edge replaced by a path with `k` interior vertices (numbered after `n`).
fn subdivide(n: usize, edges: &[(usize, usize)], k: usize) -> (usize, Vec<(usize, usize)>) {
    let mut out = Vec::new();
    let mut next = n;
    for &(a, b) in edges {
        let mut prev = a;
        for _ in 0..k {
            out.push((prev, next));
            prev = next;
            next += 1;
        }
        out.push((prev, b));
    }
    (next, out)
}

/// Disjoint union.
fn union(
    a: (usize, Vec<(usize, usize)>),
    b: (usize, Vec<(usize, usize)>),
) -> (usize, Vec<(usize, usize)>) {
    let mut e = a.1;
    e.extend(b.1.iter().map(|&(x, y)| (x + a.0, y + a.0)));
    (a.0 + b.0, e)
}

fn planar(n: usize, edges: &[(usize, usize)]) -> bool {
    is_planar(&rows_of(n, edges))
}

const PETERSEN: [(usize, usize); 15] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 4),
    (4, 0),
    (0, 5),
    (1, 6),
    (2, 7),
    (3, 8),
    (4, 9),
    (5, 7),
    (7, 9),
    (9, 6),
    (6, 8),
    (8, 5),
];

const CUBE: [(usize, usize); 12] = [
    (0, 1),
    (1, 3),
    (3, 2),
    (2, 0),
    (4, 5),
    (5, 7),
    (7, 6),
    (6, 4),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// Dodecahedron: outer 5-cycle 0..5, ring of 10 (5..15), inner 5-cycle 15..20.
fn dodecahedron() -> Vec<(usize, usize)> {
    let mut e = Vec::new();
    for i in 0..5 {
        e.push((i, (i + 1) % 5));
        e.push((i, 5 + 2 * i));
        e.push((15 + i, 15 + (i + 1) % 5));
        e.push((15 + i, 6 + 2 * i));
    }
    for i in 0..10 {
        e.push((5 + i, 5 + (i + 1) % 10));
    }
    e
}

/// Icosahedron: poles 0 and 11, upper ring 1..=5, lower ring 6..=10.
fn icosahedron() -> Vec<(usize, usize)> {
    let mut e = Vec::new();
    for i in 0..5 {
        let (u, u1) = (1 + i, 1 + (i + 1) % 5);
        let (l, l1) = (6 + i, 6 + (i + 1) % 5);
        e.extend([(0, u), (u, u1), (u, l), (u1, l), (l, l1), (l, 11)]);
    }
    e
}

/// Heawood graph: 14-cycle with chords i — i+5 for even i.
fn heawood() -> Vec<(usize, usize)> {
    let mut e = cycle(14);
    e.extend((0..14).step_by(2).map(|i| (i, (i + 5) % 14)));
    e
}

/// Möbius ladder on 2k vertices: cycle plus the k long diagonals.
fn moebius_ladder(k: usize) -> Vec<(usize, usize)> {
    let mut e = cycle(2 * k);
    e.extend((0..k).map(|i| (i, i + k)));
    e
}

/// Prism (circular ladder) on 2k vertices.
fn prism(k: usize) -> Vec<(usize, usize)> {
    let mut e = cycle(k);
    e.extend(cycle(k).iter().map(|&(a, b)| (a + k, b + k)));
    e.extend((0..k).map(|i| (i, i + k)));
    e
}

#[test]
fn kuratowski_graphs_and_relatives_are_not_planar() {
    assert!(!planar(5, &complete(5)));
    assert!(!planar(6, &complete_bipartite(3, 3)));
    assert!(!planar(10, &PETERSEN));
    assert!(
        !planar(10, &PETERSEN[1..]),
        "Petersen minus an edge still has a K3,3 subdivision"
    );
    assert!(!planar(14, &heawood()));
    assert!(!planar(8, &moebius_ladder(4)));
    assert!(!planar(10, &moebius_ladder(5)));
    for n in 6..=12 {
        assert!(!planar(n, &complete(n)), "K{n}");
    }
    assert!(!planar(7, &complete_bipartite(3, 4)));
    assert!(!planar(8, &complete_bipartite(4, 4)));
    // K3,3 and K5 plus extra edges or vertices.
    let mut k33 = complete_bipartite(3, 3);
    k33.extend([(0, 1), (6, 0), (6, 7)]);
    assert!(!planar(8, &k33));
    // The icosahedron is maximal planar: one more edge breaks Euler's bound.
    let mut ico = icosahedron();
    ico.push((0, 11));
    assert!(!planar(12, &ico));
}

#[test]
fn subdivisions_of_k5_and_k33_are_not_planar() {
    for k in 1..=5 {
        let (n, e) = subdivide(5, &complete(5), k);
        assert!(!planar(n, &e), "K5 subdivided {k} times");
        let (n, e) = subdivide(6, &complete_bipartite(3, 3), k);
        assert!(!planar(n, &e), "K3,3 subdivided {k} times");
    }
    // Uneven subdivision, and a subdivision hidden in a larger planar-looking graph.
    let (n, mut e) = subdivide(6, &complete_bipartite(3, 3), 1);
    e.extend([(0, 1), (6, 7), (8, 9)]);
    assert!(!planar(n, &e));
    // A 10-edge-long subdivided K5 in 60 vertices: 5 + 10·5 = 55.
    let (n, e) = subdivide(5, &complete(5), 5);
    assert_eq!(n, 55);
    let (n, e) = union((n, e), (9, cycle(9)));
    assert_eq!(n, 64);
    assert!(!planar(n, &e));
}

#[test]
fn planar_families() {
    assert!(planar(8, &CUBE));
    assert!(planar(20, &dodecahedron()));
    assert!(planar(12, &icosahedron()));
    assert!(planar(
        6,
        &[
            (0, 1),
            (0, 2),
            (0, 3),
            (0, 4),
            (1, 2),
            (2, 3),
            (3, 4),
            (4, 1),
            (5, 1),
            (5, 2),
            (5, 3),
            (5, 4)
        ]
    ));
    assert!(planar(4, &complete(4)));
    assert!(planar(5, &complete(5)[1..]), "K5 minus an edge");
    assert!(
        planar(6, &complete_bipartite(3, 3)[1..]),
        "K3,3 minus an edge"
    );
    for k in 3..=63 {
        assert!(planar(k + 1, &wheel(k)), "wheel W{k}");
    }
    for n in 3..=64 {
        assert!(planar(n, &cycle(n)), "C{n}");
    }
    for k in 3..=32 {
        assert!(planar(2 * k, &prism(k)), "prism {k}");
    }
    for (w, h) in [
        (2, 2),
        (3, 3),
        (4, 4),
        (4, 5),
        (5, 6),
        (6, 6),
        (8, 8),
        (4, 16),
        (2, 32),
        (1, 64),
    ] {
        assert!(planar(w * h, &grid(w, h)), "grid {w}x{h}");
    }
    // Complete bipartite K2,n is planar.
    for q in 1..=20 {
        assert!(planar(2 + q, &complete_bipartite(2, q)), "K2,{q}");
    }
    // Graphs without edges, and tiny ones.
    for n in 0..=64 {
        assert!(is_planar(&vec![0; n]));
    }
    // Blocks glued at cut vertices: K4s in a chain, sharing one vertex each.
    let mut e = Vec::new();
    for b in 0..21 {
        let base = 3 * b;
        for (x, y) in complete(4) {
            e.push((base + x, base + y));
        }
    }
    assert!(planar(64, &e));
}

#[test]
fn disconnected_graphs() {
    let p = union((8, CUBE.to_vec()), (20, dodecahedron()));
    assert!(planar(p.0, &p.1));
    let q = union(p.clone(), (5, complete(5)));
    assert!(!planar(q.0, &q.1));
    let r = union((6, complete_bipartite(3, 3)), p);
    assert!(!planar(r.0, &r.1));
    // K3,3 hanging by a bridge from a planar graph.
    let (n, mut e) = union((12, icosahedron()), (6, complete_bipartite(3, 3)));
    e.push((0, 12));
    assert!(!planar(n, &e));
}

/// xorshift64, deterministic.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// The tree of a Prüfer sequence on n = seq.len() + 2 vertices.
fn pruefer_tree(seq: &[usize]) -> Vec<(usize, usize)> {
    let n = seq.len() + 2;
    let mut degree = vec![1; n];
    for &s in seq {
        degree[s] += 1;
    }
    let mut e = Vec::new();
    for &s in seq {
        let leaf = (0..n).find(|&v| degree[v] == 1).unwrap();
        e.push((leaf, s));
        degree[leaf] -= 1;
        degree[s] -= 1;
    }
    let last: Vec<usize> = (0..n).filter(|&v| degree[v] == 1).collect();
    e.push((last[0], last[1]));
    e
}

#[test]
fn all_trees_are_planar() {
    // Every labelled tree on up to 7 vertices (Prüfer sequences: 7^5 = 16807 for n = 7).
    for n in 2..=7usize {
        let count = n.pow(n as u32 - 2);
        for code in 0..count {
            let mut c = code;
            let seq: Vec<usize> = (0..n - 2)
                .map(|_| {
                    let d = c % n;
                    c /= n;
                    d
                })
                .collect();
            let e = pruefer_tree(&seq);
            assert_eq!(e.len(), n - 1);
            assert!(planar(n, &e), "tree {e:?}");
        }
    }
    // Random trees (and forests) on up to 64 vertices.
    let mut rng = Rng(0x5eed_1234_abcd_ef01);
    for _ in 0..2000 {
        let n = 3 + rng.below(62);
        let seq: Vec<usize> = (0..n - 2).map(|_| rng.below(n)).collect();
        let mut e = pruefer_tree(&seq);
        assert!(planar(n, &e));
        e.retain(|_| rng.below(4) != 0);
        assert!(planar(n, &e));
    }
}

struct Case {
    line: usize,
    g6: String,
    planar: bool,
    rows: Vec<u64>,
}

const DIGITS: &[u8] = b"0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ@#";

/// The fixture written by tools/make_graph_fixtures.py; see its header for the format.
fn fixture() -> Vec<Case> {
    let text = include_str!("fixtures/graphs.txt");
    let digit = |c: u8| DIGITS.iter().position(|&d| d == c).expect("edge digit");
    let mut cases = Vec::new();
    for (k, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(' ').collect();
        assert_eq!(f.len(), 4, "line {}", k + 1);
        let n: usize = f[2].parse().unwrap();
        let mut edges = Vec::new();
        if f[3] != "-" {
            for p in f[3].as_bytes().chunks(2) {
                edges.push((digit(p[0]), digit(p[1])));
            }
        }
        cases.push(Case {
            line: k + 1,
            g6: f[0].to_string(),
            planar: f[1] == "1",
            rows: rows_of(n, &edges),
        });
    }
    cases
}

#[test]
fn agrees_with_networkx_on_the_fixture() {
    let cases = fixture();
    assert!(cases.len() > 4000, "fixture has {} graphs", cases.len());
    let mut planar_count = 0;
    for c in &cases {
        assert_eq!(
            is_planar(&c.rows),
            c.planar,
            "line {} ({}): networkx says planar = {}",
            c.line,
            c.g6,
            c.planar
        );
        planar_count += c.planar as usize;
    }
    // Both answers well represented.
    assert!(
        planar_count > 1200 && cases.len() - planar_count > 1200,
        "{planar_count} planar"
    );
}

#[test]
fn answer_does_not_depend_on_vertex_order() {
    // The DMP choices (first cycle, fragment, face, path) depend on the numbering; the answer
    // must not. Each fixture graph relabelled by three random permutations.
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    for c in fixture() {
        let n = c.rows.len();
        for _ in 0..3 {
            let mut perm: Vec<usize> = (0..n).collect();
            for i in (1..n).rev() {
                perm.swap(i, rng.below(i + 1));
            }
            let e: Vec<(usize, usize)> = edges_of(&c.rows)
                .iter()
                .map(|&(a, b)| (perm[a], perm[b]))
                .collect();
            assert_eq!(
                planar(n, &e),
                c.planar,
                "line {} relabelled by {perm:?}",
                c.line
            );
        }
    }
}

#[test]
fn rows_given_one_sided_or_with_loops_are_read_as_the_graph() {
    // Only the upper triangle of K5, plus loops and stray high bits: still K5.
    let mut rows = vec![0u64; 5];
    for (a, b) in complete(5) {
        rows[a] |= bit(b);
    }
    for (v, r) in rows.iter_mut().enumerate() {
        *r |= bit(v) | bit(40);
    }
    assert!(!is_planar(&rows));
}

/// Timing, not a check: `cargo test --release -p linksyn-topology --test planarity -- --ignored --nocapture`.
#[test]
#[ignore]
fn timing() {
    use std::time::Instant;
    let cases = fixture();
    type Filter = fn(&Case) -> bool;
    let groups: [(&str, Filter); 4] = [
        ("all fixture graphs", |_| true),
        ("12 vertices", |c| c.rows.len() == 12),
        ("12 vertices, 24..=30 edges", |c| {
            c.rows.len() == 12 && (24..=30).contains(&edges_of(&c.rows).len())
        }),
        ("62..64 vertices", |c| c.rows.len() >= 62),
    ];
    for (name, keep) in groups {
        let graphs: Vec<&Case> = cases.iter().filter(|c| keep(c)).collect();
        let reps = 200;
        let start = Instant::now();
        let mut count = 0usize;
        for _ in 0..reps {
            for c in &graphs {
                count += std::hint::black_box(is_planar(std::hint::black_box(&c.rows))) as usize;
            }
        }
        let per = start.elapsed().as_secs_f64() * 1e6 / (reps * graphs.len()) as f64;
        println!(
            "{name}: {} graphs, {per:.2} µs per test ({count})",
            graphs.len()
        );
    }
    // Chains of the atlas: 16 vertices, 22 edges, mostly degree 2 — a subdivided
    // 3-regular core. Here: random 3-regular-ish cores on 6 vertices, subdivided to 16.
    let mut rng = Rng(42);
    let mut graphs = Vec::new();
    while graphs.len() < 1000 {
        let mut e = vec![];
        for (a, b) in complete(6) {
            if rng.below(2) == 0 {
                e.push((a, b));
            }
        }
        let mut n = 6;
        while n < 16 && !e.is_empty() {
            let i = rng.below(e.len());
            let (a, b) = e[i];
            e[i] = (a, n);
            e.push((n, b));
            n += 1;
        }
        if n == 16 {
            graphs.push(rows_of(16, &e));
        }
    }
    let start = Instant::now();
    let reps = 200;
    let mut count = 0;
    for _ in 0..reps {
        for g in &graphs {
            count += std::hint::black_box(is_planar(std::hint::black_box(g))) as usize;
        }
    }
    let per = start.elapsed().as_secs_f64() * 1e6 / (reps * graphs.len()) as f64;
    println!("16-vertex subdivided graphs: {per:.2} µs per test ({count})");
}
