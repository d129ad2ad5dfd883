//! Robustness fuzzing of the canonical labelling and of the subgraph search (property-based,
//! with proptest).
//!
//! cargo-fuzz (libFuzzer) would need a nightly toolchain, which the build machine does not
//! have, so the fuzzing is done with bounded proptest runs that fit in the ordinary
//! `cargo test`. The seed is fixed (deterministic runs); failure persistence is off. For a
//! longer random run: `PROPTEST_CASES=20000 PROPTEST_RNG_SEED=<n> cargo test --test
//! fuzz_topology`.
//!
//! Canonical code: random coloured graphs up to 20 vertices with 1–4 edge colours, plus very
//! symmetric families (complete, complete bipartite, cycles, disjoint unions of identical
//! pieces, Petersen, Paley(13), the hypercube Q4): the code is invariant under relabelling,
//! so is the group order, every generator is an automorphism, the orbits are those generated
//! by the generators, orbit sizes divide the group order; on graphs of at most 6 vertices
//! the code, group order and orbits agree with brute force over all permutations.
//!
//! Subgraph search: random patterns (≤ 5 vertices, random types, degree bounds including
//! impossible ones, distance bounds, forbidden pairs, any root) against random hosts
//! (≤ 9 vertices) and the 6- and 8-link atlas mechanisms: every reported map is checked by
//! an independent checker and the list equals a brute-force enumeration.

use linksyn_topology::subgraph::{Pattern, distances, for_each_embedding, has_induced_embedding};
use linksyn_topology::{
    ChainSpec, ColouredGraph, JointType, JointTyping, LinkType, TypeMatrix, chains, mechanisms,
};
use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};
use std::sync::OnceLock;

fn config(cases: u32) -> ProptestConfig {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    ProptestConfig {
        cases: env("PROPTEST_CASES").map_or(cases, |c| c as u32),
        rng_seed: RngSeed::Fixed(env("PROPTEST_RNG_SEED").unwrap_or(0x70_90)),
        failure_persistence: None,
        max_shrink_iters: 2000,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------------------
// Coloured graphs
// ---------------------------------------------------------------------------------------

/// A coloured graph as plain data: vertex colours and edges `(u, v, colour)`, `u < v`, at
/// most one edge per pair.
#[derive(Clone, Debug)]
struct G {
    colours: Vec<u32>,
    edges: Vec<(usize, usize, u32)>,
}

impl G {
    fn n(&self) -> usize {
        self.colours.len()
    }

    fn build(&self) -> ColouredGraph {
        let mut g = ColouredGraph::new(self.n());
        for (v, &c) in self.colours.iter().enumerate() {
            g.set_vertex_colour(v, c);
        }
        for &(u, v, c) in &self.edges {
            g.add_edge(u, v, c);
        }
        g
    }

    /// Edge colour matrix (None: no edge).
    fn matrix(&self) -> Vec<Vec<Option<u32>>> {
        let n = self.n();
        let mut m = vec![vec![None; n]; n];
        for &(u, v, c) in &self.edges {
            m[u][v] = Some(c);
            m[v][u] = Some(c);
        }
        m
    }

    fn uncoloured(n: usize, edges: impl IntoIterator<Item = (usize, usize)>) -> G {
        let mut e: Vec<(usize, usize, u32)> = edges
            .into_iter()
            .map(|(a, b)| (a.min(b), a.max(b), 0))
            .collect();
        e.sort();
        e.dedup();
        G {
            colours: vec![0; n],
            edges: e,
        }
    }

    /// `k` disjoint copies.
    fn copies(&self, k: usize) -> G {
        let n = self.n();
        G {
            colours: (0..k).flat_map(|_| self.colours.clone()).collect(),
            edges: (0..k)
                .flat_map(|i| {
                    self.edges
                        .iter()
                        .map(move |&(u, v, c)| (u + i * n, v + i * n, c))
                })
                .collect(),
        }
    }
}

fn random_graph(max_n: usize) -> impl Strategy<Value = G> {
    (0..=max_n, 1u32..=4, 0u32..=3, 0.05f64..0.9).prop_flat_map(
        |(n, edge_colours, vertex_colours, density)| {
            let pairs: Vec<(usize, usize)> = (0..n)
                .flat_map(|u| (u + 1..n).map(move |v| (u, v)))
                .collect();
            let m = pairs.len();
            (
                prop::collection::vec(0..=vertex_colours, n),
                prop::collection::vec((prop::bool::weighted(density), 0..edge_colours), m),
            )
                .prop_map(move |(colours, picks)| G {
                    colours,
                    edges: pairs
                        .iter()
                        .zip(picks)
                        .filter(|(_, (on, _))| *on)
                        .map(|(&(u, v), (_, c))| (u, v, c * 7 + 1))
                        .collect(),
                })
        },
    )
}

fn complete(n: usize) -> G {
    G::uncoloured(n, (0..n).flat_map(|u| (u + 1..n).map(move |v| (u, v))))
}

fn complete_bipartite(a: usize, b: usize) -> G {
    G::uncoloured(a + b, (0..a).flat_map(|u| (a..a + b).map(move |v| (u, v))))
}

fn cycle(n: usize) -> G {
    G::uncoloured(n, (0..n).map(|i| (i, (i + 1) % n)))
}

fn petersen() -> G {
    let outer = (0..5).map(|i| (i, (i + 1) % 5));
    let spokes = (0..5).map(|i| (i, i + 5));
    let inner = (0..5).map(|i| (5 + i, 5 + (i + 2) % 5));
    G::uncoloured(10, outer.chain(spokes).chain(inner))
}

fn paley13() -> G {
    let squares: Vec<usize> = (1..13).map(|x| x * x % 13).collect();
    G::uncoloured(
        13,
        (0..13).flat_map(|u| {
            let sq = squares.clone();
            (u + 1..13)
                .filter(move |v| sq.contains(&((v - u) % 13)))
                .map(move |v| (u, v))
        }),
    )
}

fn hypercube(d: usize) -> G {
    let n = 1 << d;
    G::uncoloured(
        n,
        (0..n).flat_map(move |u| (0..d).map(move |b| (u, u ^ (1 << b)))),
    )
}

/// Symmetric graphs with their automorphism group orders.
fn symmetric_family() -> Vec<(&'static str, G, f64)> {
    let fact = |n: usize| (1..=n).map(|i| i as f64).product::<f64>();
    let mut v = vec![
        ("K1", complete(1), 1.0),
        ("K2", complete(2), 2.0),
        ("K8", complete(8), fact(8)),
        ("K13", complete(13), fact(13)),
        ("K20", complete(20), fact(20)),
        ("empty20", G::uncoloured(20, []), fact(20)),
        ("K3,3", complete_bipartite(3, 3), 72.0),
        ("K4,6", complete_bipartite(4, 6), fact(4) * fact(6)),
        (
            "K10,10",
            complete_bipartite(10, 10),
            2.0 * fact(10) * fact(10),
        ),
        ("C5", cycle(5), 10.0),
        ("C12", cycle(12), 24.0),
        ("C20", cycle(20), 40.0),
        ("Petersen", petersen(), 120.0),
        ("Paley13", paley13(), 78.0),
        ("Q3", hypercube(3), 48.0),
        ("Q4", hypercube(4), 384.0),
        // k copies of a piece with group A: |A|^k k!.
        ("4xC5", cycle(5).copies(4), 10f64.powi(4) * 24.0),
        ("5xK3", complete(3).copies(5), 6f64.powi(5) * 120.0),
        ("2xPetersen", petersen().copies(2), 120.0 * 120.0 * 2.0),
        (
            "6xK2,1",
            complete_bipartite(2, 1).copies(6),
            2f64.powi(6) * 720.0,
        ),
        ("10xK2", complete(2).copies(10), 2f64.powi(10) * fact(10)),
    ];
    // Edge-coloured: Q4 with edges coloured by direction (group: translations, 16; the
    // colour classes are not permuted since colours are fixed).
    let mut q4c = hypercube(4);
    for e in &mut q4c.edges {
        e.2 = (e.0 ^ e.1).trailing_zeros() + 1;
    }
    v.push(("Q4 coloured by direction", q4c, 16.0));
    // K6 with a perfect matching in a second colour: (2^3)(3!) = 48.
    let mut k6 = complete(6);
    for e in &mut k6.edges {
        if e.1 == e.0 + 3 {
            e.2 = 5;
        }
    }
    v.push(("K6 + coloured matching", k6, 48.0));
    v
}

fn perm(n: usize) -> impl Strategy<Value = Vec<usize>> {
    Just((0..n).collect::<Vec<usize>>()).prop_shuffle()
}

fn graph_and_perm(max_n: usize) -> impl Strategy<Value = (G, Vec<usize>)> {
    random_graph(max_n).prop_flat_map(|g| {
        let n = g.n();
        (Just(g), perm(n))
    })
}

/// Whether `p` (image of v is p[v]) maps `g` onto itself with colours preserved.
fn is_automorphism(g: &G, p: &[usize]) -> bool {
    let n = g.n();
    if p.len() != n {
        return false;
    }
    let mut seen = vec![false; n];
    for &x in p {
        if x >= n || seen[x] {
            return false;
        }
        seen[x] = true;
    }
    let m = g.matrix();
    (0..n).all(|v| g.colours[v] == g.colours[p[v]])
        && (0..n).all(|u| (0..n).all(|v| m[u][v] == m[p[u]][p[v]]))
}

/// Union-find orbits of the group generated by `gens`, as orbit minima.
fn orbits_of(n: usize, gens: &[Vec<usize>]) -> Vec<usize> {
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            x = p[x];
        }
        x
    }
    for g in gens {
        for (v, &w) in g.iter().enumerate() {
            let (a, b) = (find(&mut parent, v), find(&mut parent, w));
            if a != b {
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    (0..n).map(|v| find(&mut parent, v)).collect()
}

fn permuted(g: &G, p: &[usize]) -> G {
    let mut colours = vec![0; g.n()];
    for (v, &c) in g.colours.iter().enumerate() {
        colours[p[v]] = c;
    }
    G {
        colours,
        edges: g
            .edges
            .iter()
            .map(|&(u, v, c)| (p[u].min(p[v]), p[u].max(p[v]), c))
            .collect(),
    }
}

/// Checks everything that can be checked about one canonical form without brute force.
fn check_form(name: &str, g: &G) -> Result<linksyn_topology::CanonicalForm, TestCaseError> {
    let n = g.n();
    let f = g.build().canonical_form();
    // `order` is a permutation.
    let mut sorted = f.order.clone();
    sorted.sort_unstable();
    prop_assert_eq!(&sorted, &(0..n).collect::<Vec<_>>(), "{}: order", name);
    for (i, gn) in f.generators.iter().enumerate() {
        prop_assert!(is_automorphism(g, gn), "{}: generator {} {:?}", name, i, gn);
    }
    prop_assert_eq!(&f.orbit, &orbits_of(n, &f.generators), "{}: orbits", name);
    prop_assert!(
        f.group_order >= 1.0 && f.group_order.is_finite(),
        "{}: |Aut| {}",
        name,
        f.group_order
    );
    if f.group_order < 9e15 {
        prop_assert_eq!(
            f.group_order.fract(),
            0.0,
            "{}: |Aut| {}",
            name,
            f.group_order
        );
        for v in 0..n {
            let size = f.orbit.iter().filter(|&&o| o == f.orbit[v]).count() as f64;
            prop_assert_eq!(
                (f.group_order / size).fract(),
                0.0,
                "{}: orbit of {} has {} vertices, |Aut| = {}",
                name,
                v,
                size,
                f.group_order
            );
        }
    }
    // Relabelling by the canonical positions gives the same code.
    let pos = f.positions();
    prop_assert_eq!(
        &permuted(g, &pos).build().canonical_code(),
        &f.code,
        "{}: canonical relabel",
        name
    );
    Ok(f)
}

fn check_relabel(name: &str, g: &G, p: &[usize]) -> Result<(), TestCaseError> {
    let f = check_form(name, g)?;
    let h = permuted(g, p);
    let fh = check_form(name, &h)?;
    prop_assert_eq!(
        &f.code,
        &fh.code,
        "{}: code changes under relabelling {:?}",
        name,
        p
    );
    let rel = (f.group_order - fh.group_order).abs() / f.group_order;
    prop_assert!(
        rel <= 1e-12,
        "{}: |Aut| {} vs {}",
        name,
        f.group_order,
        fh.group_order
    );
    let n = g.n();
    for u in 0..n {
        for v in 0..n {
            prop_assert_eq!(
                f.orbit[u] == f.orbit[v],
                fh.orbit[p[u]] == fh.orbit[p[v]],
                "{}: orbits differ under relabelling",
                name
            );
        }
    }
    Ok(())
}

/// All permutations of 0..n (n ≤ 6).
fn all_perms(n: usize) -> Vec<Vec<usize>> {
    if n == 0 {
        return vec![vec![]];
    }
    let mut out = Vec::new();
    for p in all_perms(n - 1) {
        for i in 0..=p.len() {
            let mut q = p.clone();
            q.insert(i, n - 1);
            out.push(q);
        }
    }
    out
}

fn isomorphic(a: &G, b: &G, perms: &[Vec<usize>]) -> bool {
    if a.n() != b.n() || a.edges.len() != b.edges.len() {
        return false;
    }
    let mb = b.matrix();
    let ma = a.matrix();
    let n = a.n();
    perms.iter().any(|p| {
        (0..n).all(|v| a.colours[v] == b.colours[p[v]])
            && (0..n).all(|u| (0..n).all(|v| ma[u][v] == mb[p[u]][p[v]]))
    })
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn canonical_code_invariant_under_relabelling((g, p) in graph_and_perm(20)) {
        check_relabel("random", &g, &p)?;
    }

    #[test]
    fn canonical_form_matches_brute_force((a, b) in (random_graph(6), random_graph(6))) {
        // b is used as is (mostly not isomorphic to a) and also as a relabelled a.
        let n = a.n();
        let perms = all_perms(n);
        let f = check_form("a", &a)?;
        let autos: Vec<&Vec<usize>> = perms.iter().filter(|p| is_automorphism(&a, p)).collect();
        prop_assert_eq!(f.group_order, autos.len() as f64, "|Aut| of {:?}", a);
        let brute_orbits: Vec<usize> = (0..n)
            .map(|v| autos.iter().map(|p| p[v]).min().unwrap())
            .collect();
        prop_assert_eq!(&f.orbit, &brute_orbits, "orbits of {:?}", a);
        let fb = b.build().canonical_code();
        prop_assert_eq!(
            f.code == fb,
            isomorphic(&a, &b, &all_perms(b.n())),
            "code equality vs isomorphism for {:?} and {:?}",
            a,
            b
        );
        // Edge colours matter: recolouring one edge changes the code unless an isomorphism
        // says otherwise.
        if let Some(&(u, v, c)) = a.edges.first() {
            let mut r = a.clone();
            r.edges[0] = (u, v, c + 100);
            prop_assert_eq!(
                f.code == r.build().canonical_code(),
                isomorphic(&a, &r, &perms)
            );
        }
    }
}

proptest! {
    #![proptest_config(config(6))]

    #[test]
    fn symmetric_graphs(seed in any::<u64>()) {
        for (name, g, order) in symmetric_family() {
            // A relabelling derived from the seed (a simple LCG shuffle).
            let n = g.n();
            let mut p: Vec<usize> = (0..n).collect();
            let mut s = seed | 1;
            for i in (1..n).rev() {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                p.swap(i, (s >> 33) as usize % (i + 1));
            }
            check_relabel(name, &g, &p)?;
            let f = g.build().canonical_form();
            let rel = (f.group_order - order).abs() / order;
            prop_assert!(rel <= 1e-12, "{}: |Aut| = {}, expected {}", name, f.group_order, order);
            // Vertex-transitive ones have one orbit.
            if !name.starts_with("K4,6") && !name.starts_with("6xK2,1") {
                prop_assert!(f.orbit.iter().all(|&o| o == 0), "{}: orbits {:?}", name, f.orbit);
            }
        }
    }
}

#[test]
fn distinct_symmetric_graphs_have_distinct_codes() {
    // Same order and degree, not isomorphic: C12 vs 2xC6 vs 3xC4 vs 4xC3; Q3 vs K4,4 minus
    // a perfect matching (isomorphic: must be equal); Petersen vs the pentagonal prism.
    let c = |g: &G| g.build().canonical_code();
    let twelve = [
        cycle(12),
        cycle(6).copies(2),
        cycle(4).copies(3),
        cycle(3).copies(4),
    ];
    for i in 0..twelve.len() {
        for j in 0..twelve.len() {
            assert_eq!(c(&twelve[i]) == c(&twelve[j]), i == j, "{i} {j}");
        }
    }
    let k44m = G::uncoloured(
        8,
        (0..4).flat_map(|u| (4..8).filter(move |v| v - 4 != u).map(move |v| (u, v))),
    );
    assert_eq!(c(&hypercube(3)), c(&k44m));
    let prism = G::uncoloured(
        10,
        (0..5).flat_map(|i| [(i, (i + 1) % 5), (5 + i, 5 + (i + 1) % 5), (i, i + 5)]),
    );
    assert_ne!(c(&petersen()), c(&prism));
    // The empty graph and single vertices.
    let _ = ColouredGraph::new(0).canonical_form();
    assert_eq!(ColouredGraph::new(1).canonical_form().group_order, 1.0);
}

// ---------------------------------------------------------------------------------------
// Subgraph search
// ---------------------------------------------------------------------------------------

const LINKS: [LinkType; 3] = [LinkType::Ground, LinkType::Rigid, LinkType::Flexible];
const JOINTS: [JointType; 4] = [
    JointType::Revolute,
    JointType::Prismatic,
    JointType::FlexibleHinge,
    JointType::Clamped,
];

/// A random typed graph: mostly rigid links and revolute joints.
fn typed_graph(min_n: usize, max_n: usize) -> impl Strategy<Value = TypeMatrix> {
    (min_n..=max_n, 0.1f64..0.8).prop_flat_map(|(n, density)| {
        let pairs: Vec<(usize, usize)> = (0..n)
            .flat_map(|u| (u + 1..n).map(move |v| (u, v)))
            .collect();
        let m = pairs.len();
        (
            prop::collection::vec(prop::sample::select(vec![0usize, 1, 1, 1, 2]), n),
            prop::collection::vec(
                (
                    prop::bool::weighted(density),
                    prop::sample::select(vec![0usize, 0, 0, 1, 2, 3]),
                ),
                m,
            ),
        )
            .prop_map(move |(links, picks)| {
                let mut t = TypeMatrix::new(n);
                for (v, l) in links.into_iter().enumerate() {
                    t.set_link(v, LINKS[l]);
                }
                for (&(u, v), (on, j)) in pairs.iter().zip(picks) {
                    if on {
                        t.add_joint(u, v, JOINTS[j]);
                    }
                }
                t
            })
    })
}

fn bound() -> impl Strategy<Value = usize> {
    prop_oneof![4 => 0usize..6, 1 => Just(64usize), 1 => Just(usize::MAX)]
}

/// A pattern with random constraints (impossible ones included: lo > hi, d_min > d_max).
fn pattern(max_k: usize) -> impl Strategy<Value = Pattern> {
    typed_graph(1, max_k).prop_flat_map(|matrix| {
        let k = matrix.order();
        (
            Just(matrix),
            prop::collection::vec((bound(), bound()), k),
            prop::collection::vec(prop::option::weighted(0.4, (0usize..5, bound())), k),
            0..k,
            prop::collection::vec((0..k, 0..k), 0..4),
        )
            .prop_map(|(matrix, degree, distance, root, forbidden)| Pattern {
                matrix,
                degree,
                distance,
                root,
                forbidden,
            })
    })
}

/// Whether `map` is an embedding of `p` in `host` satisfying every constraint, checked
/// directly from the definitions (independently of the library's search).
fn valid_embedding(p: &Pattern, host: &TypeMatrix, map: &[usize]) -> Result<(), String> {
    let k = p.matrix.order();
    if map.len() != k {
        return Err(format!("map length {} for {k} pattern vertices", map.len()));
    }
    for i in 0..k {
        if map[i] >= host.order() {
            return Err(format!("image {} out of range", map[i]));
        }
        for j in 0..i {
            if map[i] == map[j] {
                return Err(format!("not injective: {i} and {j} both go to {}", map[i]));
            }
        }
    }
    let dist = distances(host.rows(), map[p.root]);
    for i in 0..k {
        let v = map[i];
        if p.matrix.link(i) != host.link(v) {
            return Err(format!("link type of {i} not kept"));
        }
        let (lo, hi) = p.degree[i];
        let d = host.degree(v);
        if d < lo || d > hi {
            return Err(format!("degree {d} of image of {i} outside {lo}..={hi}"));
        }
        if let Some((dmin, dmax)) = p.distance[i]
            && (dist[v] < dmin || dist[v] > dmax)
        {
            return Err(format!(
                "distance {} of {i} outside {dmin}..={dmax}",
                dist[v]
            ));
        }
        for (j, &w) in map.iter().enumerate() {
            if i == j {
                continue;
            }
            if let Some(t) = p.matrix.joint(i, j)
                && host.joint(v, w) != Some(t)
            {
                return Err(format!("joint {i}-{j} ({t:?}) not kept"));
            }
        }
    }
    for &(a, b) in &p.forbidden {
        // As documented by the search: a forbidden pair that is a pattern joint is kept as
        // a joint (the problem validation rejects such pairs earlier).
        if a != b && p.matrix.joint(a, b).is_none() && host.joint(map[a], map[b]).is_some() {
            return Err(format!("forbidden pair {a}-{b} joined in the host"));
        }
    }
    Ok(())
}

/// Every valid map, by brute force, in lexicographic order.
fn brute_force(p: &Pattern, host: &TypeMatrix) -> Vec<Vec<usize>> {
    let k = p.matrix.order();
    let n = host.order();
    let mut out = Vec::new();
    let mut map = Vec::with_capacity(k);
    fn rec(
        p: &Pattern,
        host: &TypeMatrix,
        k: usize,
        n: usize,
        map: &mut Vec<usize>,
        out: &mut Vec<Vec<usize>>,
    ) {
        if map.len() == k {
            if valid_embedding(p, host, map).is_ok() {
                out.push(map.clone());
            }
            return;
        }
        for v in 0..n {
            if !map.contains(&v) {
                map.push(v);
                rec(p, host, k, n, map, out);
                map.pop();
            }
        }
    }
    if k > 0 && k <= n {
        rec(p, host, k, n, &mut map, &mut out);
    }
    out
}

fn check_embeddings(p: &Pattern, host: &TypeMatrix) -> Result<(), TestCaseError> {
    let mut maps: Vec<Vec<usize>> = Vec::new();
    for_each_embedding(p, host, |m| maps.push(m.to_vec()));
    for m in &maps {
        if let Err(e) = valid_embedding(p, host, m) {
            prop_assert!(false, "invalid embedding {:?}: {}", m, e);
        }
    }
    // The order is deterministic and documented: lexicographic in (map[root], the others
    // by index) (see `bug_embedding_order_is_not_lexicographic_for_root_not_0`).
    let key = |m: &Vec<usize>| {
        let mut k = vec![m[p.root]];
        k.extend((0..m.len()).filter(|&i| i != p.root).map(|i| m[i]));
        k
    };
    let mut sorted = maps.clone();
    sorted.sort_by_key(key);
    prop_assert_eq!(&maps, &sorted, "embeddings not in search order");
    let mut brute = brute_force(p, host);
    prop_assert_eq!(
        maps.len(),
        brute.len(),
        "count: search {} vs brute force {}",
        maps.len(),
        brute.len()
    );
    brute.sort_by_key(key);
    prop_assert_eq!(&maps, &brute);
    Ok(())
}

/// Brute-force induced, colour-preserving embedding.
fn brute_induced(small: &TypeMatrix, sc: &[u32], big: &TypeMatrix, bc: &[u32]) -> bool {
    let (k, n) = (small.order(), big.order());
    fn rec(
        small: &TypeMatrix,
        sc: &[u32],
        big: &TypeMatrix,
        bc: &[u32],
        map: &mut Vec<usize>,
        k: usize,
        n: usize,
    ) -> bool {
        let i = map.len();
        if i == k {
            return true;
        }
        for v in 0..n {
            if map.contains(&v) || sc[i] != bc[v] || small.link(i) != big.link(v) {
                continue;
            }
            if (0..i).all(|j| small.joint(i, j) == big.joint(v, map[j])) {
                map.push(v);
                if rec(small, sc, big, bc, map, k, n) {
                    return true;
                }
                map.pop();
            }
        }
        false
    }
    k <= n && rec(small, sc, big, bc, &mut Vec::new(), k, n)
}

fn atlas_hosts() -> &'static Vec<TypeMatrix> {
    static HOSTS: OnceLock<Vec<TypeMatrix>> = OnceLock::new();
    HOSTS.get_or_init(|| {
        let mut v = Vec::new();
        for links in [4, 6, 8] {
            let c = chains(ChainSpec::new(1, links)).unwrap();
            v.extend(
                mechanisms(&c, JointTyping::RevoluteOnly)
                    .into_iter()
                    .map(|m| m.matrix),
            );
        }
        let c = chains(ChainSpec::new(1, 6)).unwrap();
        v.extend(
            mechanisms(&c, JointTyping::RevolutePrismatic { max_prismatic: 2 })
                .into_iter()
                .map(|m| m.matrix),
        );
        v
    })
}

/// A pattern in the style of the number synthesis: a ground vertex as root, rigid links.
fn atlas_pattern() -> impl Strategy<Value = Pattern> {
    pattern(4).prop_map(|mut p| {
        let k = p.matrix.order();
        for v in 0..k {
            let t = if v == p.root {
                LinkType::Ground
            } else {
                LinkType::Rigid
            };
            p.matrix.set_link(v, t);
        }
        p
    })
}

proptest! {
    #![proptest_config(config(400))]

    #[test]
    fn embeddings_in_random_hosts(p in pattern(5), host in typed_graph(0, 8)) {
        check_embeddings(&p, &host)?;
    }

    #[test]
    fn embeddings_in_atlas_mechanisms(p in atlas_pattern(), idx in any::<prop::sample::Index>()) {
        let hosts = atlas_hosts();
        let host = &hosts[idx.index(hosts.len())];
        check_embeddings(&p, host)?;
    }

    #[test]
    fn embeddings_of_a_host_subgraph(host in typed_graph(1, 9), pick in prop::collection::vec(any::<prop::sample::Index>(), 1..5)) {
        // A pattern that certainly embeds: an induced piece of the host, constraints loose.
        let n = host.order();
        let mut verts: Vec<usize> = pick.iter().map(|i| i.index(n)).collect();
        verts.sort_unstable();
        verts.dedup();
        let k = verts.len();
        let mut t = TypeMatrix::new(k);
        for (a, &u) in verts.iter().enumerate() {
            t.set_link(a, host.link(u));
            for (b, &v) in verts.iter().enumerate().take(a) {
                if let Some(j) = host.joint(u, v) {
                    t.add_joint(a, b, j);
                }
            }
        }
        let p = Pattern {
            matrix: t.clone(),
            degree: vec![(0, usize::MAX); k],
            distance: vec![None; k],
            root: 0,
            forbidden: vec![],
        };
        let mut found = false;
        for_each_embedding(&p, &host, |m| found |= m == verts.as_slice());
        prop_assert!(found, "the identity piece {:?} was not reported", verts);
        check_embeddings(&p, &host)?;
        let colours = vec![0u32; k];
        let big_colours = vec![0u32; n];
        prop_assert!(has_induced_embedding(&t, &colours, &host, &big_colours));
    }

    #[test]
    fn induced_embedding_matches_brute_force(
        small in typed_graph(0, 4),
        big in typed_graph(0, 7),
        sc in prop::collection::vec(0u32..3, 4),
        bc in prop::collection::vec(0u32..3, 7),
    ) {
        let sc = &sc[..small.order()];
        let bc = &bc[..big.order()];
        prop_assert_eq!(
            has_induced_embedding(&small, sc, &big, bc),
            brute_induced(&small, sc, &big, bc)
        );
    }
}

/// `for_each_embedding` documented "Embeddings are produced in lexicographic order of
/// `map`", but the search places the root first, so with `root != 0` the order is by
/// `map[root]` first: here `[5, 2]` comes before `[2, 5]`. The order is deterministic and
/// the number synthesis relies on it, so the documentation was corrected (lexicographic in
/// `(map[root], the others by index)`) rather than the order; this test now checks the
/// documented order exactly (the old assertion, plain lexicographic order of `map`, is
/// what the documentation no longer claims).
#[test]
fn bug_embedding_order_is_not_lexicographic_for_root_not_0() {
    let p = Pattern {
        matrix: TypeMatrix::new(2),
        degree: vec![(0, 1), (0, 1)],
        distance: vec![None, None],
        root: 1,
        forbidden: vec![],
    };
    let mut host = TypeMatrix::new(6);
    host.add_joint(1, 3, JointType::Revolute);
    host.add_joint(1, 5, JointType::Revolute);
    host.add_joint(2, 3, JointType::Clamped);
    let mut maps = Vec::new();
    for_each_embedding(&p, &host, |m| maps.push(m.to_vec()));
    let mut sorted = maps.clone();
    sorted.sort_by_key(|m| [m[1], m[0]]);
    assert_eq!(maps, sorted);
    // Vertices of degree ≤ 1 are 0, 2, 4, 5: by the root's image, then by map[0].
    let expected: Vec<Vec<usize>> = [0, 2, 4, 5]
        .iter()
        .flat_map(|&r| {
            [0, 2, 4, 5]
                .iter()
                .filter(move |&&o| o != r)
                .map(move |&o| vec![o, r])
        })
        .collect();
    assert_eq!(maps, expected);
    let pos = |m: &[usize]| maps.iter().position(|x| x == m).unwrap();
    assert!(pos(&[5, 2]) < pos(&[2, 5]));
}

#[test]
fn regression_embedding_order_matches_its_documentation() {
    // Guards bug 7 (the documented order of `for_each_embedding` was wrong for root != 0):
    // for every root of a small pattern, the maps come in lexicographic order of
    // (map[root], the other images by index), as the documentation now states.
    let mut host = TypeMatrix::new(5);
    host.add_joint(0, 1, JointType::Revolute);
    host.add_joint(1, 2, JointType::Revolute);
    host.add_joint(2, 3, JointType::Revolute);
    host.add_joint(3, 4, JointType::Revolute);
    host.add_joint(4, 0, JointType::Revolute);
    for root in 0..3 {
        let mut m = TypeMatrix::new(3);
        m.add_joint(0, 1, JointType::Revolute);
        let p = Pattern {
            matrix: m,
            degree: vec![(0, usize::MAX); 3],
            distance: vec![None; 3],
            root,
            forbidden: vec![],
        };
        let mut maps: Vec<Vec<usize>> = Vec::new();
        for_each_embedding(&p, &host, |m| maps.push(m.to_vec()));
        assert!(!maps.is_empty());
        let key = |m: &Vec<usize>| {
            let mut k = vec![m[root]];
            k.extend((0..3).filter(|&i| i != root).map(|i| m[i]));
            k
        };
        let mut sorted = maps.clone();
        sorted.sort_by_key(key);
        sorted.dedup();
        assert_eq!(maps, sorted, "root {root}");
    }
}
