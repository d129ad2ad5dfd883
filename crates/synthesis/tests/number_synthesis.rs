//! Number synthesis against independent checks: the paper's eq. (5) eight-bar, constraint
//! checks written apart from the search, a hand count, a brute-force search, and the
//! pseudo-isomorphism rule.

use std::collections::{BTreeSet, HashSet, VecDeque};

use linksyn_synthesis::number_synthesis::{
    NumberSynthesis, Occurrence, SearchSettings, is_submechanism, prescribed_colours, search,
};
use linksyn_synthesis::{InitialGraph, parse};
use linksyn_topology::atlas::{ChainSpec, JointTyping, chains, mechanisms};
use linksyn_topology::{JointType, LinkType, TypeMatrix};

fn flap_tab() -> (linksyn_synthesis::Problem, InitialGraph) {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/flap-tab.toml"
    ))
    .unwrap();
    let (p, _) = parse(&text, "flap-tab.toml").unwrap();
    let ini = InitialGraph::new(&p);
    (p, ini)
}

fn run(
    p: &linksyn_synthesis::Problem,
    ini: &InitialGraph,
    pseudo: bool,
    limit: Option<usize>,
) -> NumberSynthesis {
    let mut s = SearchSettings::from_problem(p);
    s.pseudo_isomorphism = pseudo;
    s.max_occurrences = limit;
    search(ini, &s).unwrap()
}

/// Builds an occurrence-like typed graph from edges over link ids, with S colours as the
/// search assigns them, and returns its S code.
fn s_code_of(
    ini: &InitialGraph,
    ids: &[u32],
    edges: &[(u32, u32)],
) -> linksyn_topology::CanonicalCode {
    let idx = |id: u32| ids.iter().position(|&x| x == id).unwrap();
    let mut t = TypeMatrix::new(ids.len());
    for &(a, b) in edges {
        t.add_joint(idx(a), idx(b), JointType::Revolute);
    }
    let pc = prescribed_colours(ini);
    let colours: Vec<u32> = ids
        .iter()
        .map(|&id| ini.vertex_of(id).map_or(1, |v| pc[v]))
        .collect();
    t.set_link(idx(0), LinkType::Ground);
    t.coloured(Some(&colours)).canonical_code()
}

/// Eq. (5) of the paper: the eight-bar with edges 0-3, 0-5, 1-5, 1-7, 1-8, 2-3, 2-7, 2-8,
/// 3-6, 5-6 is a flap-tab occurrence.
#[test]
fn the_paper_eq5_eight_bar_is_found() {
    let (p, ini) = flap_tab();
    let result = run(&p, &ini, true, p.constraints.max_occurrences);
    let edges = [
        (0, 3),
        (0, 5),
        (1, 5),
        (1, 7),
        (1, 8),
        (2, 3),
        (2, 7),
        (2, 8),
        (3, 6),
        (5, 6),
    ];
    let code = s_code_of(&ini, &[0, 1, 2, 3, 5, 6, 7, 8], &edges);
    let found: Vec<&Occurrence> = result
        .occurrences
        .iter()
        .filter(|o| o.synthesis_code == code)
        .collect();
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].links(), 8);
    assert_eq!(found[0].joints(), 10);
    // New links are numbered after the largest id in use (4, the joint E4).
    assert_eq!(found[0].link_ids[4..], [5, 6, 7, 8]);
    // Nearest to the ground first: the numbering is the paper's own.
    let mut e: Vec<(u32, u32)> = edges.to_vec();
    e.sort_unstable();
    assert_eq!(found[0].edges(), e);
    // Within the paper's limit of 100, near the paper's own numbering (its Fig. 11 shows
    // this pair as mechanisms 20 and 21).
    assert!(found[0].id < 30, "found as occurrence {}", found[0].id);
}

/// The paper's settings give 100 occurrences (section 6.1), the first ones six-bars.
#[test]
fn flap_tab_search_is_limited_to_100_and_fewest_links_first() {
    let (p, ini) = flap_tab();
    let r = run(&p, &ini, true, Some(100));
    assert_eq!(r.occurrences.len(), 100);
    assert!(r.stats.truncated);
    assert!(
        r.occurrences
            .windows(2)
            .all(|w| w[0].links() <= w[1].links())
    );
    assert_eq!(r.occurrences[0].links(), 6, "the paper's M_0 is a six-bar");
    assert!(r.occurrences.iter().enumerate().all(|(i, o)| o.id == i));
}

/// Shortest path lengths by plain BFS over an edge list (not the search's code).
fn bfs(edges: &[(u32, u32)], from: u32) -> std::collections::HashMap<u32, usize> {
    let mut d = std::collections::HashMap::new();
    d.insert(from, 0);
    let mut q = VecDeque::from([from]);
    while let Some(x) = q.pop_front() {
        for &(a, b) in edges {
            let y = if a == x {
                b
            } else if b == x {
                a
            } else {
                continue;
            };
            if !d.contains_key(&y) {
                d.insert(y, d[&x] + 1);
                q.push_back(y);
            }
        }
    }
    d
}

/// Every reported occurrence satisfies every constraint, checked from its edge list alone.
#[test]
fn every_occurrence_satisfies_every_constraint() {
    let (p, ini) = flap_tab();
    let r = run(&p, &ini, true, None);
    assert!(r.occurrences.len() > 100);
    for o in &r.occurrences {
        let e = o.edges();
        // The prescribed joint E4 joins ground 0 and actuator 3.
        assert!(e.contains(&(0, 3)), "occurrence {}", o.id);
        // Flap and tab are not joined directly.
        assert!(!e.contains(&(1, 2)));
        // Binary ground.
        assert_eq!(e.iter().filter(|&&(a, b)| a == 0 || b == 0).count(), 2);
        // Distance 2 from the ground to flap and tab.
        let d = bfs(&e, 0);
        assert_eq!(d[&1], 2);
        assert_eq!(d[&2], 2);
        // New ids follow the largest id in use.
        let ids: BTreeSet<u32> = e.iter().flat_map(|&(a, b)| [a, b]).collect();
        let expected: BTreeSet<u32> = [0, 1, 2, 3]
            .into_iter()
            .chain(5..5 + (o.links() as u32 - 4))
            .collect();
        assert_eq!(ids, expected);
        // A 1-DOF chain: J = (3(N-1)-1)/2.
        assert_eq!(2 * e.len(), 3 * (o.links() - 1) - 1);
    }
    // Functionally different: no two occurrences are isomorphic with prescribed labels kept.
    for (i, a) in r.occurrences.iter().enumerate() {
        for b in &r.occurrences[i + 1..] {
            assert!(
                !labelled_isomorphic(a, b),
                "occurrences {} and {}",
                a.id,
                b.id
            );
        }
    }
    // No kept occurrence contains an earlier one (pseudo-isomorphism on).
    for (i, a) in r.occurrences.iter().enumerate() {
        for b in &r.occurrences[..i] {
            assert!(!is_submechanism(b, a), "{} contains {}", a.id, b.id);
        }
    }
}

/// Isomorphism keeping prescribed ids fixed: try every bijection of the synthesized links.
fn labelled_isomorphic(a: &Occurrence, b: &Occurrence) -> bool {
    if a.links() != b.links() || a.prescribed != b.prescribed {
        return false;
    }
    let ea: HashSet<(u32, u32)> = a.edges().into_iter().collect();
    let eb: HashSet<(u32, u32)> = b.edges().into_iter().collect();
    let new_a: Vec<u32> = a.link_ids[a.prescribed..].to_vec();
    let new_b: Vec<u32> = b.link_ids[b.prescribed..].to_vec();
    let mut perm: Vec<usize> = (0..new_a.len()).collect();
    loop {
        let map = |x: u32| {
            new_a
                .iter()
                .position(|&y| y == x)
                .map_or(x, |i| new_b[perm[i]])
        };
        if ea.iter().all(|&(x, y)| {
            let (u, v) = (map(x), map(y));
            eb.contains(&(u.min(v), u.max(v)))
        }) {
            return true;
        }
        let Some(i) = (0..perm.len().saturating_sub(1))
            .rev()
            .find(|&i| perm[i] < perm[i + 1])
        else {
            return false;
        };
        let j = (i + 1..perm.len())
            .rev()
            .find(|&j| perm[j] > perm[i])
            .unwrap();
        perm.swap(i, j);
        perm[i + 1..].reverse();
    }
}

/// One guided body, an actuator with a grounded input joint, three positions, distance 2,
/// atlas up to six links, pseudo-isomorphism off. Counted by hand (Watt chain: ternaries A,
/// B joined, paths A-c-d-B and A-e-f-B; Stephenson: ternaries A, B, paths A-c-B, A-d-B,
/// A-e-f-B), pairs (actuator next to the ground, guided body at distance 2) up to the
/// automorphisms fixing the ground:
/// four-bar 1; Watt I (ground A) 3; Watt II (ground c) 4; Stephenson ground A 4, ground c 3,
/// ground e 4. Total 19.
const ONE_GUIDED: &str = include_str!("fixtures/one-guided.toml");

#[test]
fn one_guided_body_six_bar_atlas_counted_by_hand() {
    let (p, _) = parse(ONE_GUIDED, "one-guided.toml").unwrap();
    let ini = InitialGraph::new(&p);
    let r = run(&p, &ini, false, None);
    let by_links = |n| r.occurrences.iter().filter(|o| o.links() == n).count();
    assert_eq!(by_links(4), 1);
    assert_eq!(by_links(6), 18);
    // With pseudo-isomorphism on, every six-bar that contains the four-bar occurrence as a
    // submechanism is dropped: each kept six-bar has no induced four-bar with the labels.
    let kept = run(&p, &ini, true, None);
    let four = &kept.occurrences[0];
    assert_eq!(four.links(), 4);
    let dropped = r
        .occurrences
        .iter()
        .filter(|o| o.links() == 6 && is_submechanism(four, o))
        .count();
    assert!(
        dropped > 0,
        "the Watt I/II and Stephenson cases with a four-bar loop through the labels"
    );
    assert_eq!(kept.occurrences.len(), 19 - dropped);
    assert_eq!(kept.stats.pseudo_isomorphic, dropped);
}

/// Brute force: every injective map of G_ini into every mechanism of the 4- and 6-link
/// atlases, constraints checked directly, functionally distinct maps counted by S code.
fn brute_force_codes(
    ini: &InitialGraph,
    links: &[usize],
) -> HashSet<linksyn_topology::CanonicalCode> {
    let k = ini.order();
    let pc = prescribed_colours(ini);
    let forbidden = ini.forbidden_vertices();
    let mut codes = HashSet::new();
    for &n in links {
        let c = chains(ChainSpec::new(1, n)).unwrap();
        for m in mechanisms(&c, JointTyping::RevoluteOnly) {
            let t = &m.matrix;
            // All k-tuples of distinct host vertices.
            let mut stack: Vec<Vec<usize>> = vec![vec![]];
            while let Some(map) = stack.pop() {
                if map.len() < k {
                    for v in 0..n {
                        if !map.contains(&v) {
                            let mut m2 = map.clone();
                            m2.push(v);
                            stack.push(m2);
                        }
                    }
                    continue;
                }
                let ok_types = (0..k).all(|i| t.link(map[i]) == ini.type_matrix.link(i));
                let ok_joints = (0..k).all(|i| {
                    (0..k).all(|j| {
                        i == j
                            || ini.type_matrix.joint(i, j).is_none()
                            || ini.type_matrix.joint(i, j) == t.joint(map[i], map[j])
                    })
                });
                let ok_deg =
                    (0..k).all(|i| (ini.deg_min[i]..=ini.deg_max[i]).contains(&t.degree(map[i])));
                let ok_forbidden = forbidden
                    .iter()
                    .all(|&(a, b)| t.joint(map[a], map[b]).is_none());
                let ground = map[(0..k)
                    .find(|&i| ini.type_matrix.link(i) == LinkType::Ground)
                    .unwrap()];
                let edges: Vec<(u32, u32)> = t
                    .edges()
                    .iter()
                    .map(|&(a, b, _)| (a as u32, b as u32))
                    .collect();
                let d = bfs(&edges, ground as u32);
                let ok_dist = ini.distance.iter().all(|db| {
                    let v = map[ini.vertex_of(db.label).unwrap()] as u32;
                    d.get(&v).is_some_and(|&x| x >= db.d_min && x <= db.d_max)
                });
                if ok_types && ok_joints && ok_deg && ok_forbidden && ok_dist {
                    let mut colours = vec![1u32; n];
                    for i in 0..k {
                        colours[map[i]] = pc[i];
                    }
                    codes.insert(t.coloured(Some(&colours)).canonical_code());
                }
            }
        }
    }
    codes
}

#[test]
fn search_agrees_with_brute_force_on_the_six_link_atlas() {
    for text in [ONE_GUIDED.to_string(), {
        let t = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/flap-tab.toml"
        ))
        .unwrap();
        t.replace("max_links = 8", "max_links = 6")
    }] {
        let (p, _) = parse(&text, "case.toml").unwrap();
        let ini = InitialGraph::new(&p);
        let r = run(&p, &ini, false, None);
        let got: HashSet<_> = r
            .occurrences
            .iter()
            .map(|o| o.synthesis_code.clone())
            .collect();
        assert_eq!(got.len(), r.occurrences.len());
        assert_eq!(got, brute_force_codes(&ini, &[4, 6]), "problem {}", p.name);
    }
}

/// Fig. 5's situation: a mechanism made of an earlier occurrence plus a redundant parallel
/// dyad is a pseudo-isomorphism of it.
#[test]
fn a_redundant_dyad_makes_a_pseudo_isomorphic_occurrence() {
    let (p, _) = parse(ONE_GUIDED, "one-guided.toml").unwrap();
    let ini = InitialGraph::new(&p);
    let r = run(&p, &ini, false, None);
    let four = r.occurrences.iter().find(|o| o.links() == 4).unwrap();
    // Add links 10, 11 with joints coupler–10, 10–11, 11–ground: still 1 DOF.
    let mut t = TypeMatrix::new(6);
    for (i, &l) in four.link_ids.iter().enumerate() {
        t.set_link(i, four.matrix.link(i));
        let _ = l;
    }
    for (u, v, j) in four.matrix.edges() {
        t.add_joint(u, v, j);
    }
    let coupler = four.vertex(1).unwrap();
    let ground = four.vertex(0).unwrap();
    t.add_joint(coupler, 4, JointType::Revolute);
    t.add_joint(4, 5, JointType::Revolute);
    t.add_joint(5, ground, JointType::Revolute);
    let mut colours = four.colours.clone();
    colours.extend([1, 1]);
    let big = Occurrence {
        matrix: t,
        colours,
        link_ids: [four.link_ids.clone(), vec![10, 11]].concat(),
        ..four.clone()
    };
    assert!(is_submechanism(four, &big));
    assert!(!is_submechanism(&big, four));
    // The same six-bar with the guided body moved off the four-bar loop is not one.
    let other = r
        .occurrences
        .iter()
        .filter(|o| o.links() == 6)
        .find(|o| !is_submechanism(four, o));
    assert!(other.is_some());
}
