//! The atlas against independent references: published counts, networkx's graph atlas,
//! and a second, deliberately naive enumeration.

use std::collections::{BTreeMap, HashSet};

use linksyn_topology::bits::{bit, bits};
use linksyn_topology::properties::{
    edge_count, has_cut_vertex, has_no_rigid_proper_subchain, is_connected, is_doubled_sparse,
};
use linksyn_topology::{ChainSpec, ColouredGraph, JointTyping, chains, mechanisms};

fn counts(dof: u32, links: usize, fractionated: bool) -> (usize, usize) {
    let mut spec = ChainSpec::new(dof, links);
    spec.fractionated = fractionated;
    let c = chains(spec).unwrap();
    let m = mechanisms(&c, JointTyping::RevoluteOnly);
    (c.len(), m.len())
}

/// Published 1-DOF counts (e.g. Tsai, "Mechanism Design: Enumeration of Kinematic
/// Structures According to Function", 2001, tables 4.x; Sunkari & Schmidt 2006):
/// chains 1, 2, 16, 230 for 4..10 links; mechanisms 1, 5, 71.
#[test]
fn one_dof_counts_match_the_literature() {
    assert_eq!(counts(1, 4, false), (1, 1));
    assert_eq!(counts(1, 6, false), (2, 5));
    assert_eq!(counts(1, 8, false), (16, 71));
    assert_eq!(counts(1, 10, false).0, 230);
}

/// 6856 twelve-link 1-DOF chains (Sunkari & Schmidt 2006; Ding et al.).
#[test]
fn twelve_link_one_dof_chains() {
    assert_eq!(chains(ChainSpec::new(1, 12)).unwrap().len(), 6856);
}

/// Published 8-link 1-DOF chains by link assortment (binary, ternary, quaternary):
/// (4,4,0): 9, (5,2,1): 5, (6,0,2): 2.
#[test]
fn eight_link_assortments() {
    let c = chains(ChainSpec::new(1, 8)).unwrap();
    let mut by: BTreeMap<Vec<usize>, usize> = BTreeMap::new();
    for ch in &c {
        *by.entry(ch.assortment().from_binary().to_vec())
            .or_default() += 1;
    }
    assert_eq!(by.get(&vec![4, 4]).copied(), Some(9));
    assert_eq!(by.get(&vec![5, 2, 1]).copied(), Some(5));
    assert_eq!(by.get(&vec![6, 0, 2]).copied(), Some(2));
    assert_eq!(by.len(), 3);
}

/// Counts of valid chains among all graphs of up to 7 vertices, computed independently
/// from networkx's graph atlas (`networkx.graph_atlas_g()`, 1253 graphs) by brute force
/// over vertex subsets (script in the commit message of this test; run with networkx 3.6):
/// (N, F) → non-fractionated, fractionated.
#[test]
fn small_counts_match_networkx_graph_atlas() {
    let expected = [
        ((3, 0), (1, 0)),
        ((4, 1), (1, 0)),
        ((5, 0), (1, 0)),
        ((5, 2), (1, 0)),
        ((6, 1), (2, 0)),
        ((6, 3), (1, 0)),
        ((7, 0), (3, 0)),
        ((7, 2), (3, 1)),
        ((7, 4), (1, 0)),
    ];
    for ((n, f), (plain, frac)) in expected {
        assert_eq!(counts(f, n, false).0, plain, "N={n} F={f}");
        assert_eq!(
            counts(f, n, true).0,
            plain + frac,
            "N={n} F={f} with fractionated"
        );
    }
}

/// Higher-mobility counts from the literature: 2-DOF nine-link chains 40 (35
/// non-fractionated), 3-DOF ten-link chains 98 (Tsai 2001, table 4.x).
#[test]
fn multi_dof_counts_match_the_literature() {
    assert_eq!(counts(2, 9, true).0, 40);
    assert_eq!(counts(2, 9, false).0, 35);
    assert_eq!(counts(3, 10, true).0, 98);
}

/// A second enumeration, written for clarity and not speed: add one link at a time with 0,
/// 1 or 2 joints, keep the partial graphs that are sparse, and deduplicate each level by
/// canonical code. No canonical-deletion rule, no orbit reduction, no parallel split.
fn naive_chain_codes(dof: u32, n: usize, fractionated: bool) -> HashSet<Vec<u64>> {
    let j = ChainSpec::new(dof, n).joints().unwrap();
    let mut level: Vec<Vec<u64>> = vec![vec![0]];
    for k in 1..n {
        let mut seen = HashSet::new();
        let mut next = Vec::new();
        for rows in &level {
            for a in 0..=k {
                for b in a..=k {
                    // a == k: no joint; b == k: one joint to a; else joints to a and b.
                    let s: u64 = match (a == k, b == k) {
                        (true, _) => 0,
                        (false, true) => bit(a),
                        (false, false) if a == b => continue,
                        (false, false) => bit(a) | bit(b),
                    };
                    let mut r = rows.clone();
                    for u in bits(s) {
                        r[u] |= bit(k);
                    }
                    r.push(s);
                    let e = edge_count(&r);
                    let last = k + 1 == n;
                    if e + 2 * (n - k - 1) < j || (last && e != j) {
                        continue;
                    }
                    let structure_final = last && dof == 0;
                    if !structure_final && !is_doubled_sparse(&r) {
                        continue;
                    }
                    if seen.insert(ColouredGraph::from_rows(&r).canonical_code()) {
                        next.push(r);
                    }
                }
            }
        }
        level = next;
    }
    level
        .into_iter()
        .filter(|r| {
            r.iter().all(|x| x.count_ones() >= 2)
                && is_connected(r)
                && has_no_rigid_proper_subchain(r)
                && (fractionated || !has_cut_vertex(r))
        })
        .map(|r| ColouredGraph::from_rows(&r).canonical_code().0)
        .collect()
}

#[test]
fn canonical_augmentation_agrees_with_naive_enumeration() {
    for (dof, n) in [
        (1, 8),
        (0, 7),
        (0, 9),
        (2, 7),
        (2, 9),
        (3, 8),
        (4, 9),
        (1, 10),
    ] {
        for frac in [false, true] {
            let mut spec = ChainSpec::new(dof, n);
            spec.fractionated = frac;
            let fast = chains(spec).unwrap();
            let fast_codes: HashSet<Vec<u64>> = fast.iter().map(|c| c.code.0.clone()).collect();
            assert_eq!(
                fast_codes.len(),
                fast.len(),
                "duplicate chains for F={dof} N={n}"
            );
            assert_eq!(
                fast_codes,
                naive_chain_codes(dof, n, frac),
                "F={dof} N={n} fractionated={frac}"
            );
        }
    }
}

#[test]
fn every_chain_is_valid_and_mechanisms_are_distinct() {
    for (dof, n) in [(1, 8), (1, 10), (0, 9), (2, 9)] {
        let spec = ChainSpec::new(dof, n);
        let j = spec.joints().unwrap();
        let c = chains(spec).unwrap();
        for ch in &c {
            assert_eq!(ch.links(), n);
            assert_eq!(ch.joints(), j);
            assert!(ch.rows.iter().all(|r| r.count_ones() >= 2));
            assert!(is_connected(&ch.rows) && has_no_rigid_proper_subchain(&ch.rows));
            assert!(dof < 2 || !has_cut_vertex(&ch.rows));
        }
        let m = mechanisms(&c, JointTyping::RevoluteOnly);
        let codes: HashSet<_> = m.iter().map(|m| m.code.clone()).collect();
        assert_eq!(codes.len(), m.len());
        // Ground choices are orbits: the count per chain equals the number of orbits.
        let orbits: usize = c.iter().map(|ch| ch.ground_choices().len()).sum();
        assert_eq!(orbits, m.len());
        // The ground is link 0 after canonical relabelling.
        assert!(
            m.iter()
                .all(|m| m.matrix.link(0) == linksyn_topology::LinkType::Ground)
        );
    }
}

/// Four-bar mechanisms with revolute and prismatic joints where every loop keeps two
/// revolute joints, counted by hand: RRRR 1; one slider: the ground touches it or not, 2;
/// two sliders, adjacent (ground between them, touching one, or touching neither: 3) or
/// opposite (every link touches one slider: 1), 4; three or four sliders: inadmissible.
#[test]
fn four_bar_typed_atlas() {
    let c = chains(ChainSpec::new(1, 4)).unwrap();
    let count =
        |max_prismatic| mechanisms(&c, JointTyping::RevolutePrismatic { max_prismatic }).len();
    assert_eq!(count(0), 1);
    assert_eq!(count(1) - count(0), 2);
    assert_eq!(count(2) - count(1), 4);
    assert_eq!(count(4), count(2));
}

/// Planar chains: the counts networkx's `check_planarity` gives on our graph6 output
/// (`linksyn atlas --links N --graph6`), an independent planarity test: 8 links 16 of 16,
/// 10 links 219 of 230, 12 links 5918 of 6856.
#[test]
fn planar_counts_match_networkx() {
    for (n, planar) in [(8, 16), (10, 219), (12, 5918)] {
        let mut spec = ChainSpec::new(1, n);
        spec.planar_only = true;
        assert_eq!(chains(spec).unwrap().len(), planar, "{n} links");
    }
}
