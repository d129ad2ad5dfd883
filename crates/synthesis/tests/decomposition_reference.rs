//! An independent, deliberately naive reference for the decomposition's order search: every
//! order of every candidate chain, no memo and no pruning, written from the definitions of
//! step D2 (not from linksyn's search) with only the module catalogue
//! ([`choose_module`]) shared. On all 272 flap-tab occurrences it must agree with the
//! closed-form search ([`decompose_with`] without the numeric module, which `decompose`
//! runs first and keeps whenever it succeeds): decomposable or not, and for the best
//! decomposition the motion constraints, the number of design variables and the branch
//! combinations. (The numeric module's rigid links are not in this reference; the
//! forward-kinematics round trip in `decomposition.rs` checks those decompositions.)

use linksyn_synthesis::decomposition::{
    Module, SocShape, choose_module, decompose, decompose_with, variables_of,
};
use linksyn_synthesis::nodes::{NodeKind, NodeModel};
use linksyn_synthesis::number_synthesis::{Occurrence, SearchSettings, search};
use linksyn_synthesis::problem::BodyRole;
use linksyn_synthesis::{InitialGraph, Problem, parse};

/// The prescribed data of one occurrence, in plain arrays.
struct Setup {
    positions: usize,
    /// Per node: the links (vertices) carrying it.
    node_links: Vec<Vec<usize>>,
    /// Per link: its nodes.
    link_nodes: Vec<Vec<usize>>,
    ground: usize,
    guided_point: Vec<bool>,
    /// Per link: prescribed rotations (a guided body's), which count as motion data.
    prescribed_rotation: Vec<bool>,
    /// Per link: as a rigid ternary link for the numeric module, its nodes with their
    /// anchors (a link of prescribed motion and its guided point, `None` on the ground), the
    /// motion data they bring and its real roots; `None` when it is no such link.
    rigid: Vec<Option<Rigid>>,
}

/// A ternary link whose three nodes lie on the ground or on guided bodies (see [`Setup`]).
#[derive(Clone)]
struct Rigid {
    nodes: [usize; 3],
    anchors: [(usize, Option<usize>); 3],
    motion: usize,
    roots: usize,
}

/// What is known: per node motion and position, per link rotation, and the link vectors
/// the solved chains enforce, `(link, node, node)`.
#[derive(Clone)]
struct State {
    motion: Vec<bool>,
    position: Vec<bool>,
    rotation: Vec<bool>,
    enforced: Vec<(usize, usize, usize)>,
}

/// The choice rules' quantities of a sequence: (motion constraints, variables, combinations).
type Score = (usize, usize, usize);

fn better(a: Score, b: Score) -> bool {
    (a.0, std::cmp::Reverse(a.1), std::cmp::Reverse(a.2))
        > (b.0, std::cmp::Reverse(b.1), std::cmp::Reverse(b.2))
}

fn setup(p: &Problem, o: &Occurrence) -> (Setup, State) {
    let model = NodeModel::new(p, o);
    let ground_id = p.ground().id;
    let nn = model.nodes.len();
    let link_nodes: Vec<Vec<usize>> = model.bodies.iter().map(|(_, n)| n.clone()).collect();
    let mut node_links = vec![Vec::new(); nn];
    for (v, nodes) in link_nodes.iter().enumerate() {
        for &x in nodes {
            node_links[x].push(v);
        }
    }
    let role = |v: usize| p.body(model.bodies[v].0).map(|b| b.role.clone());
    let rotation: Vec<bool> = (0..link_nodes.len())
        .map(|v| match role(v) {
            Some(BodyRole::Ground) => true,
            Some(BodyRole::Guided(t)) => t.rotations.is_some(),
            Some(BodyRole::Actuator { rotations }) => rotations.is_some(),
            _ => false,
        })
        .collect();
    let prescribed_rotation = (0..link_nodes.len())
        .map(|v| matches!(role(v), Some(BodyRole::Guided(t)) if t.rotations.is_some()))
        .collect();
    let guided_point: Vec<bool> = model
        .nodes
        .iter()
        .map(|n| matches!(n.kind, NodeKind::GuidedPoint { .. }))
        .collect();
    let position: Vec<bool> = model.nodes.iter().map(|n| n.reference.is_some()).collect();
    // Known motion: every ground node; a placed node of a body whose motion is prescribed.
    let motion: Vec<bool> = (0..nn)
        .map(|x| {
            model.nodes[x].is_on(ground_id)
                || (position[x]
                    && (guided_point[x]
                        || node_links[x]
                            .iter()
                            .any(|&v| rotation[v] && matches!(role(v), Some(BodyRole::Guided(_))))))
        })
        .collect();
    let ground = model
        .bodies
        .iter()
        .position(|(id, _)| *id == ground_id)
        .unwrap();
    // Prescribed rigidity: all ground nodes, and the placed moving nodes of a body with
    // prescribed rotations, are one rigid set each (enforced as a star from the first).
    let mut enforced = Vec::new();
    for (v, nodes) in link_nodes.iter().enumerate() {
        let fixed: Vec<usize> = nodes
            .iter()
            .copied()
            .filter(|&x| v == ground || (rotation[v] && motion[x] && position[x]))
            .collect();
        for &x in fixed.iter().skip(1) {
            enforced.push((v, fixed[0], x));
        }
    }
    let rigid = (0..link_nodes.len())
        .map(|l| rigid_link(p, &model, &link_nodes, &node_links, ground, l))
        .collect();
    (
        Setup {
            positions: p.precision_positions,
            node_links,
            link_nodes,
            ground,
            guided_point,
            prescribed_rotation,
            rigid,
        },
        State {
            motion,
            position,
            rotation,
            enforced,
        },
    )
}

/// Link `l` as a rigid ternary link: three nodes, at most one on the ground, each other one
/// on a guided body with prescribed rotations (anchored at its guided point); its roots
/// from `ternary3` on the problem's data directly.
fn rigid_link(
    p: &Problem,
    model: &NodeModel,
    link_nodes: &[Vec<usize>],
    node_links: &[Vec<usize>],
    ground: usize,
    l: usize,
) -> Option<Rigid> {
    use linksyn_kinematics::rigid::ternary3;
    use linksyn_kinematics::{Complex, Motion, Tolerance};
    let nodes = &link_nodes[l];
    if l == ground || nodes.len() != 3 || p.precision_positions != 3 {
        return None;
    }
    let zero = Complex::new(0.0, 0.0);
    let mut anchors = Vec::new();
    let mut motions = Vec::new();
    let mut ordered = nodes.clone();
    ordered.sort_by_key(|&x| node_links[x].contains(&ground));
    for &x in &ordered {
        if node_links[x].contains(&ground) {
            anchors.push((ground, None));
            motions.push(Motion {
                p0: zero,
                delta: vec![zero; 2],
                alpha: vec![0.0; 2],
            });
            continue;
        }
        let (b, body, t) = node_links[x].iter().find_map(|&b| {
            let body = p.body(model.bodies[b].0)?;
            let t = body.task()?;
            t.rotations.as_ref()?;
            Some((b, body, t))
        })?;
        let y = model.index(&t.node)?;
        let at: Vec<Complex> = p
            .guided_positions(body)
            .iter()
            .map(|q| Complex::new(q[0], q[1]))
            .collect();
        let r = t.rotations.as_ref().unwrap();
        anchors.push((b, Some(y)));
        motions.push(Motion {
            p0: at[0],
            delta: at[1..].iter().map(|q| q - at[0]).collect(),
            alpha: r[1..].iter().map(|a| a - r[0]).collect(),
        });
    }
    if anchors.iter().filter(|a| a.1.is_none()).count() > 1 {
        return None;
    }
    let np = p.precision_positions - 1;
    let motion = np * anchors.iter().filter(|a| a.1.is_some()).count() * 2;
    let bodies: [Motion; 3] = motions.try_into().ok()?;
    let roots = ternary3(&bodies, &Tolerance::default()).ok()?.len();
    Some(Rigid {
        nodes: [ordered[0], ordered[1], ordered[2]],
        anchors: [anchors[0], anchors[1], anchors[2]],
        motion,
        roots,
    })
}

/// The rigid link steps from `k`: every rigid ternary link whose nodes are all unknown and
/// whose rotation is unknown, with real roots; the new state and the step's score.
fn rigid_steps(s: &Setup, k: &State) -> Vec<(State, Score)> {
    let mut out = Vec::new();
    for (l, r) in s.rigid.iter().enumerate() {
        let Some(r) = r else { continue };
        if k.rotation[l] || r.roots == 0 || r.nodes.iter().any(|&x| k.motion[x] && k.position[x]) {
            continue;
        }
        let mut next = k.clone();
        for (&x, &(b, y)) in r.nodes.iter().zip(&r.anchors) {
            next.motion[x] = true;
            next.position[x] = true;
            if let Some(y) = y {
                next.enforced.push((b, y, x));
            }
        }
        next.rotation[l] = true;
        next.enforced.push((l, r.nodes[0], r.nodes[1]));
        next.enforced.push((l, r.nodes[0], r.nodes[2]));
        out.push((next, (r.motion, 0, r.roots)));
    }
    out
}

/// Every chain A → … → B: A and B of known motion, the nodes between of unknown motion,
/// one distinct moving link per segment.
fn chains(s: &Setup, k: &State) -> Vec<(Vec<usize>, Vec<usize>)> {
    fn grow(
        s: &Setup,
        k: &State,
        nodes: &mut Vec<usize>,
        links: &mut Vec<usize>,
        out: &mut Vec<(Vec<usize>, Vec<usize>)>,
    ) {
        let x = *nodes.last().unwrap();
        for &l in &s.node_links[x] {
            if l == s.ground || links.contains(&l) {
                continue;
            }
            for &y in &s.link_nodes[l] {
                if nodes.contains(&y) {
                    continue;
                }
                nodes.push(y);
                links.push(l);
                if k.motion[y] {
                    out.push((nodes.clone(), links.clone()));
                } else {
                    grow(s, k, nodes, links, out);
                }
                nodes.pop();
                links.pop();
            }
        }
    }
    let mut out = Vec::new();
    for a in 0..s.node_links.len() {
        if k.motion[a] {
            grow(s, k, &mut vec![a], &mut Vec::new(), &mut out);
        }
    }
    out
}

/// Solves one chain if a module takes it: the new state and the chain's score.
fn solve(
    s: &Setup,
    k: &State,
    mut nodes: Vec<usize>,
    mut links: Vec<usize>,
) -> Option<(State, Score)> {
    let m = links.len();
    if !k.position[nodes[0]] {
        nodes.reverse();
        links.reverse();
    }
    // Both ends must be placed, or one a new ground pivot (the B end); the nodes between
    // must be entirely unknown.
    if !k.position[nodes[0]] || nodes[1..m].iter().any(|&x| k.position[x]) {
        return None;
    }
    let closure = k.position[nodes[m]];
    let shape = SocShape {
        positions: s.positions,
        links: m,
        closure,
        ends_at_new_pivot: !closure,
        unknown_rotation: links.iter().map(|&l| !k.rotation[l]).collect(),
        ends_at_slider: false,
        pivot_slides: false,
        ends_at_actuator: false,
    };
    let choice = choose_module(&shape)?;
    let np = s.positions - 1;
    let motion = np
        * (usize::from(s.guided_point[nodes[0]])
            + usize::from(s.guided_point[nodes[m]])
            + links.iter().filter(|&&l| s.prescribed_rotation[l]).count());
    let per_rotation = if choice.module == Module::Dyad4ChosenRotation {
        1
    } else {
        np
    };
    let variables =
        2 * usize::from(choice.chosen_pivot) + choice.chosen_rotations.len() * per_rotation;
    let mut next = k.clone();
    for &x in &nodes {
        next.motion[x] = true;
        next.position[x] = true;
    }
    for (t, &l) in links.iter().enumerate() {
        next.rotation[l] = true;
        next.enforced.push((l, nodes[t], nodes[t + 1]));
    }
    Some((next, (motion, variables, choice.usable)))
}

/// Every node known and every link's nodes joined by enforced vectors.
fn complete(s: &Setup, k: &State) -> bool {
    if !(0..k.motion.len()).all(|x| k.motion[x] && k.position[x]) {
        return false;
    }
    s.link_nodes.iter().enumerate().all(|(v, nodes)| {
        // Grow the set reachable from the first node through this link's vectors.
        let mut reached = vec![nodes[0]];
        let mut grew = true;
        while grew {
            grew = false;
            for &(l, a, b) in &k.enforced {
                if l != v {
                    continue;
                }
                for (p, q) in [(a, b), (b, a)] {
                    if reached.contains(&p) && !reached.contains(&q) {
                        reached.push(q);
                        grew = true;
                    }
                }
            }
        }
        nodes.iter().all(|x| reached.contains(x))
    })
}

/// The best score over every sequence of chains (and, with `numeric`, rigid links) from
/// `k`, or None.
fn best(s: &Setup, k: &State, numeric: bool) -> Option<Score> {
    if complete(s, k) {
        return Some((0, 0, 1));
    }
    let mut out: Option<Score> = None;
    let mut steps: Vec<(State, Score)> = chains(s, k)
        .into_iter()
        .filter_map(|(nodes, links)| solve(s, k, nodes, links))
        .collect();
    if numeric {
        steps.extend(rigid_steps(s, k));
    }
    for (next, here) in steps {
        if let Some(rest) = best(s, &next, numeric) {
            let total = (here.0 + rest.0, here.1 + rest.1, here.2 * rest.2);
            if out.is_none_or(|b| better(total, b)) {
                out = Some(total);
            }
        }
    }
    out
}

/// On the 272 flap-tab occurrences: the naive search and linksyn's agree on every one;
/// the number decomposable. With `numeric`, both sides take rigid links where the
/// closed-form modules finish nothing (`decompose`'s rule).
fn naive_and_fast_agree(numeric: bool) -> usize {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/flap-tab.toml"
    ))
    .unwrap();
    let p = parse(&text, "flap-tab.toml").unwrap().0;
    let mut settings = SearchSettings::from_problem(&p);
    settings.max_occurrences = None;
    let occ = search(&InitialGraph::new(&p), &settings)
        .unwrap()
        .occurrences;
    assert_eq!(occ.len(), 272);
    // The naive search is slow by design: two threads, every other occurrence each.
    let check = |part: Vec<&Occurrence>| {
        part.into_iter()
            .map(|o| {
                let (s, k) = setup(&p, o);
                let naive =
                    best(&s, &k, false).or_else(|| numeric.then(|| best(&s, &k, true)).flatten());
                let model = NodeModel::new(&p, o);
                let fast = if numeric {
                    decompose(&p, o)
                } else {
                    decompose_with(&p, o, &model, false)
                };
                let fast = fast.best.map(|d| {
                    (
                        d.motion_constraints,
                        variables_of(&p, &d).len(),
                        d.combinations,
                    )
                });
                assert_eq!(fast, naive, "occurrence {}", o.id);
                usize::from(naive.is_some())
            })
            .sum::<usize>()
    };
    let (first, second): (Vec<(usize, &Occurrence)>, Vec<_>) =
        occ.iter().enumerate().partition(|(i, _)| i % 2 == 0);
    let (first, second): (Vec<&Occurrence>, Vec<&Occurrence>) = (
        first.into_iter().map(|(_, o)| o).collect(),
        second.into_iter().map(|(_, o)| o).collect(),
    );
    std::thread::scope(|scope| {
        let other = scope.spawn(|| check(second));
        check(first) + other.join().unwrap()
    })
}

#[test]
fn the_order_search_agrees_with_a_naive_exhaustive_search_on_all_272_flap_tab_occurrences() {
    let decomposable = naive_and_fast_agree(false);
    eprintln!("{decomposable} of 272 decomposable");
    assert!(decomposable > 20, "more than the loop-by-loop search found");
}

/// The same with the numeric module for rigid links on both sides (the naive side finds the
/// roots with `ternary3` on the problem's data itself). Ignored: it searches the rejected
/// occurrences exhaustively a second time; the forward-kinematics round trip in
/// `decomposition.rs` checks the numeric decompositions in CI.
#[test]
#[ignore = "a second exhaustive pass over the rejected occurrences"]
fn with_the_numeric_module_too() {
    assert_eq!(naive_and_fast_agree(true), 140);
}
