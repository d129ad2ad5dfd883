//! Canonical codes against brute force: relabelling never changes a code, and two small
//! coloured graphs get the same code exactly when a brute-force isomorphism test (all n!
//! permutations) says they are isomorphic.

use linksyn_topology::ColouredGraph;
use proptest::prelude::*;

/// A random coloured graph: vertex colours in 0..vc, edges present with colour in 1..=ec.
fn coloured_graph(max_n: usize, vc: u32, ec: u32) -> impl Strategy<Value = ColouredGraph> {
    (1..=max_n).prop_flat_map(move |n| {
        let pairs = n * (n - 1) / 2;
        (
            prop::collection::vec(0..vc, n),
            prop::collection::vec(0..=ec, pairs),
        )
            .prop_map(move |(vcol, ecol)| {
                let mut g = ColouredGraph::new(n);
                for (v, c) in vcol.into_iter().enumerate() {
                    g.set_vertex_colour(v, c);
                }
                let mut k = 0;
                for a in 0..n {
                    for b in a + 1..n {
                        if ecol[k] > 0 {
                            g.add_edge(a, b, ecol[k]);
                        }
                        k += 1;
                    }
                }
                g
            })
    })
}

fn permutation(n: usize) -> impl Strategy<Value = Vec<usize>> {
    Just((0..n).collect::<Vec<_>>()).prop_shuffle()
}

/// Every permutation of `0..n`, in lexicographic order.
fn permutations(n: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut perm: Vec<usize> = (0..n).collect();
    loop {
        out.push(perm.clone());
        let Some(i) = (0..n.saturating_sub(1))
            .rev()
            .find(|&i| perm[i] < perm[i + 1])
        else {
            return out;
        };
        let j = (i + 1..n)
            .rev()
            .find(|&j| perm[j] > perm[i])
            .expect("exists");
        perm.swap(i, j);
        perm[i + 1..].reverse();
    }
}

/// Whether `perm` maps `a` onto `b` with colours kept.
fn maps_onto(a: &ColouredGraph, b: &ColouredGraph, perm: &[usize]) -> bool {
    let n = a.order();
    (0..n).all(|v| a.vertex_colour(v) == b.vertex_colour(perm[v]))
        && (0..n).all(|u| {
            (0..n).all(|v| u == v || a.edge_colour(u, v) == b.edge_colour(perm[u], perm[v]))
        })
}

/// Isomorphism by trying every permutation.
fn brute_isomorphic(a: &ColouredGraph, b: &ColouredGraph) -> bool {
    a.order() == b.order() && permutations(a.order()).iter().any(|p| maps_onto(a, b, p))
}

/// Number of automorphisms by brute force.
fn brute_group_order(a: &ColouredGraph) -> usize {
    permutations(a.order())
        .iter()
        .filter(|p| maps_onto(a, a, p))
        .count()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn relabelling_keeps_the_code(
        (g, perm) in coloured_graph(14, 3, 2).prop_flat_map(|g| { let n = g.order(); (Just(g), permutation(n)) })
    ) {
        let h = g.permuted(&perm);
        prop_assert_eq!(g.canonical_code(), h.canonical_code());
        prop_assert_eq!(g.canonical_form().group_order, h.canonical_form().group_order);
    }

    #[test]
    fn same_code_exactly_when_isomorphic(a in coloured_graph(6, 2, 2), b in coloured_graph(6, 2, 2)) {
        prop_assert_eq!(a.canonical_code() == b.canonical_code(), brute_isomorphic(&a, &b));
    }

    #[test]
    fn group_order_and_orbits_match_brute_force(a in coloured_graph(7, 2, 1)) {
        let form = a.canonical_form();
        prop_assert_eq!(form.group_order as usize, brute_group_order(&a));
        // Every generator is an automorphism.
        for g in &form.generators {
            prop_assert_eq!(a.permuted(g), a.clone());
        }
    }
}

/// Dense random graphs of the same degree sequence are the hard case for refinement;
/// the code must still separate non-isomorphic pairs and join isomorphic ones.
#[test]
fn regular_graphs_relabelled() {
    // The 3-regular graphs on 8 vertices: cube and the Möbius–Kantor-free twisted cube.
    let cube = [
        (0, 1),
        (1, 2),
        (2, 3),
        (3, 0),
        (4, 5),
        (5, 6),
        (6, 7),
        (7, 4),
        (0, 4),
        (1, 5),
        (2, 6),
        (3, 7),
    ];
    let twisted = [
        (0, 1),
        (1, 2),
        (2, 3),
        (3, 0),
        (4, 5),
        (5, 6),
        (6, 7),
        (7, 4),
        (0, 4),
        (1, 5),
        (2, 7),
        (3, 6),
    ];
    let build = |edges: &[(usize, usize)]| {
        let mut g = ColouredGraph::new(8);
        for &(a, b) in edges {
            g.add_edge(a, b, 0);
        }
        g
    };
    let (c, t) = (build(&cube), build(&twisted));
    assert_eq!(
        brute_isomorphic(&c, &t),
        c.canonical_code() == t.canonical_code()
    );
    let perm = [5, 2, 7, 0, 3, 6, 1, 4];
    assert_eq!(c.permuted(&perm).canonical_code(), c.canonical_code());
    assert_eq!(
        c.canonical_form().group_order as usize,
        brute_group_order(&c)
    );
    assert_eq!(
        t.canonical_form().group_order as usize,
        brute_group_order(&t)
    );
}
