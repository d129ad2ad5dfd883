//! Decomposition and chain solving: the paper's flap-tab results, hand-checked cases, the
//! V1 four-bar of the vectors file, and round trips through a four-bar built by hand.

use linksyn_kinematics::{Complex, cis};
use linksyn_synthesis::alternative::Alternative;
use linksyn_synthesis::decomposition::{Module, SocKind, decompose, decompose_with, variables_of};
use linksyn_synthesis::nodes::NodeModel;
use linksyn_synthesis::number_synthesis::{Occurrence, SearchSettings, search};
use linksyn_synthesis::{InitialGraph, Problem, parse};

fn load(name: &str) -> Problem {
    let text = std::fs::read_to_string(format!(
        "{}/../../examples/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    parse(&text, name).unwrap().0
}

/// The paper's eq. (5) eight-bar, as edges between link ids.
const EQ5: [(u32, u32); 10] = [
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

/// A seeded stream of uniform numbers in [0, 1) (a 64-bit LCG: reproducible, no crate).
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn occurrences(p: &Problem) -> Vec<Occurrence> {
    let ini = InitialGraph::new(p);
    search(&ini, &SearchSettings::from_problem(p))
        .unwrap()
        .occurrences
}

/// Every occurrence, without the problem's limit (`--limit 0`): 272 for the flap-tab.
fn all_occurrences(p: &Problem) -> Vec<Occurrence> {
    let mut settings = SearchSettings::from_problem(p);
    settings.max_occurrences = None;
    search(&InitialGraph::new(p), &settings)
        .unwrap()
        .occurrences
}

/// The paper (section 4.1): the six-link occurrences are over-constrained for its modules
/// (the closed-form ones), and the eq. (5) eight-bar decomposes into five SOCs, three
/// triads and two dyads, the dyads with two solutions each and the triads with one. With
/// the numeric module, five of the ten six-bars decompose through their link joined to the
/// ground, the flap and the tab.
#[test]
fn flap_tab_decompositions_follow_the_paper() {
    let p = load("flap-tab.toml");
    let occ = occurrences(&p);
    let mut numeric_six_bars = 0;
    for o in occ.iter().filter(|o| o.links() == 6) {
        let model = NodeModel::new(&p, o);
        let d = decompose_with(&p, o, &model, false);
        assert!(
            d.best.is_none(),
            "six-link occurrence {} must be rejected by the closed-form modules",
            o.id
        );
        assert!(d.reason.as_deref().unwrap().contains("no order of chains"));
        if let Some(best) = decompose(&p, o).best {
            assert!(best.is_numeric(), "occurrence {}", o.id);
            numeric_six_bars += 1;
        }
    }
    assert_eq!(numeric_six_bars, 5);
    let eq5: Vec<(u32, u32)> = EQ5.to_vec();
    let o = occ
        .iter()
        .find(|o| o.edges() == eq5)
        .expect("eq. (5) eight-bar");
    let best = decompose(&p, o).best.expect("decomposable");
    let kinds: Vec<String> = best.socs.iter().map(|s| s.kind().to_string()).collect();
    assert_eq!(kinds.iter().filter(|k| *k == "triad").count(), 3);
    assert_eq!(kinds.iter().filter(|k| *k == "dyad").count(), 2);
    for s in &best.socs {
        let expected = if s.kind() == SocKind::Dyad { 2 } else { 1 };
        assert_eq!(s.choice.multiplicity, expected, "{:?}", s.node_names);
    }
    // The variables: one new pivot (P5) and the missing rotations of links 6, 7, 8.
    let names: Vec<String> = variables_of(&p, &best)
        .into_iter()
        .map(|v| v.name)
        .collect();
    assert!(names.contains(&"P5.x".to_string()) && names.contains(&"P5.y".to_string()));
    for l in [6, 7, 8] {
        assert!(names.contains(&format!("theta{l}@1")) && names.contains(&format!("theta{l}@2")));
    }
    assert_eq!(names.len(), 8);
}

/// V1 of the vectors file, poses 1–3: the four-bar decomposes into the crank dyad (both
/// ends known: circle intersection) and the rocker dyad (pivot chosen). With the rocker
/// pivot at the original O4 = (4, 0) the solver recovers the original linkage: the crank
/// pin A = (cos 30°, sin 30°) and the rocker pin B1 = (3.379928338, 2.935219095).
#[test]
fn v1_four_bar_is_recovered() {
    let p = load("fourbar-v1.toml");
    let occ = occurrences(&p);
    assert_eq!(occ.len(), 1);
    let best = decompose(&p, &occ[0])
        .best
        .expect("the four-bar decomposes");
    let modules: Vec<Module> = best.socs.iter().map(|s| s.choice.module).collect();
    assert_eq!(
        modules,
        vec![Module::DyadKnownEnds, Module::DyadChosenPivot]
    );
    let vars = variables_of(&p, &best);
    assert_eq!(
        vars.iter().map(|v| v.name.as_str()).collect::<Vec<_>>(),
        vec!["P4.x", "P4.y"]
    );
    let solver = Alternative::new(&p, &occ[0], NodeModel::new(&p, &occ[0]), best.clone());
    let m = solver.solve(&[4.0, 0.0], &[0, 0]).unwrap();
    let model = NodeModel::new(&p, &occ[0]);
    let at = |name: &str| m.positions[model.index(name).unwrap()][0];
    let a = at("J1_2");
    assert!(
        (a - Complex::new(30f64.to_radians().cos(), 30f64.to_radians().sin())).norm() < 1e-7,
        "{a}"
    );
    let b = at("J1_4");
    assert!(
        (b - Complex::new(3.379928338, 2.935219095)).norm() < 1e-6,
        "{b}"
    );
    assert!((at("P4") - Complex::new(4.0, 0.0)).norm() < 1e-12);
    // The second branch of each dyad is the trivial root: no solution there.
    assert!(solver.solve(&[4.0, 0.0], &[1, 0]).is_err());
}

/// A four-bar built by hand: ground pivots, crank, coupler with a coupler point, rocker.
struct FourBar {
    o2: Complex,
    o4: Complex,
    crank: f64,
    coupler: f64,
    rocker: f64,
    /// Coupler point relative to A → B, as in V1: P = A + k (B − A).
    k: Complex,
}

impl FourBar {
    /// A, B, P at crank angle `t` (closed form, the assembly with B left of A → O4).
    fn pose(&self, t: f64) -> (Complex, Complex, Complex) {
        let a = self.o2 + self.crank * cis(t);
        let d = self.o4 - a;
        let l = d.norm();
        let cos_g = (self.coupler * self.coupler + l * l - self.rocker * self.rocker)
            / (2.0 * self.coupler * l);
        let g = cos_g.clamp(-1.0, 1.0).acos();
        let b = a + self.coupler * cis(d.arg() + g);
        (a, b, a + self.k * (b - a))
    }
}

/// Round trip: poses of a hand-built four-bar at three crank angles → problem file →
/// decomposition → solve with the true rocker pivot → the original joints at every
/// position.
#[test]
fn four_bar_round_trips() {
    let cases = [
        FourBar {
            o2: Complex::new(0.0, 0.0),
            o4: Complex::new(4.0, 0.0),
            crank: 1.0,
            coupler: 3.5,
            rocker: 3.0,
            k: Complex::new(0.5, 0.8),
        },
        FourBar {
            o2: Complex::new(1.0, -0.5),
            o4: Complex::new(3.2, 0.7),
            crank: 0.8,
            coupler: 2.6,
            rocker: 2.0,
            k: Complex::new(0.3, -0.6),
        },
        FourBar {
            o2: Complex::new(-2.0, 1.0),
            o4: Complex::new(1.5, 1.5),
            crank: 1.2,
            coupler: 3.0,
            rocker: 2.8,
            k: Complex::new(1.2, 0.4),
        },
    ];
    for (ci, fb) in cases.iter().enumerate() {
        let angles = [0.4, 0.9, 1.6];
        let poses: Vec<(Complex, Complex, Complex)> = angles.iter().map(|&t| fb.pose(t)).collect();
        let phi: Vec<f64> = poses.iter().map(|(a, b, _)| (b - a).arg()).collect();
        let p0 = poses[0].2;
        let disp: Vec<String> = poses
            .iter()
            .map(|(_, _, p)| format!("[{:.12}, {:.12}]", p.re - p0.re, p.im - p0.im))
            .collect();
        let rot: Vec<String> = phi
            .iter()
            .map(|f| format!("{:.12}", (f - phi[0]).to_degrees()))
            .collect();
        let text = format!(
            r#"
[problem]
name = "round-trip-{ci}"
precision_positions = 3
[[bodies]]
id = 0
name = "ground"
role = "ground"
[[bodies]]
id = 1
name = "coupler"
role = "guided"
node = "P"
reference = [{:.12}, {:.12}]
displacements = [{}]
rotations_deg = [{}]
[[bodies]]
id = 2
name = "crank"
role = "actuator"
[[joints]]
id = 3
name = "O2"
kind = "revolute"
bodies = [0, 2]
location = [{:.12}, {:.12}]
input = true
[atlas]
name = "RigidOneDofR"
max_links = 4
"#,
            p0.re,
            p0.im,
            disp.join(", "),
            rot.join(", "),
            fb.o2.re,
            fb.o2.im
        );
        let p = parse(&text, "round-trip.toml").unwrap().0;
        let occ = occurrences(&p);
        let best = decompose(&p, &occ[0]).best.unwrap();
        let solver = Alternative::new(&p, &occ[0], NodeModel::new(&p, &occ[0]), best.clone());
        let m = solver.solve(&[fb.o4.re, fb.o4.im], &[0, 0]).unwrap();
        let model = NodeModel::new(&p, &occ[0]);
        for (j, (a, b, _)) in poses.iter().enumerate() {
            let ga = m.positions[model.index("J1_2").unwrap()][j];
            let gb = m.positions[model.index("J1_4").unwrap()][j];
            assert!(
                (ga - a).norm() < 1e-8,
                "case {ci} position {j}: A {ga} vs {a}"
            );
            assert!(
                (gb - b).norm() < 1e-8,
                "case {ci} position {j}: B {gb} vs {b}"
            );
        }
    }
}

/// The solved mechanism is rigid and passes through the task: for every decomposable
/// flap-tab topology and random variable values, every body keeps its node distances,
/// the guided points and body rotations are as prescribed, and the ground stays put.
#[test]
fn solved_flap_tab_mechanisms_are_rigid_and_meet_the_task() {
    let p = load("flap-tab.toml");
    let mut rnd = uniform(12345);
    let mut solved = 0;
    for o in occurrences(&p) {
        let Some(best) = decompose(&p, &o).best else {
            continue;
        };
        let vars = variables_of(&p, &best);
        let solver = Alternative::new(&p, &o, NodeModel::new(&p, &o), best.clone());
        let model = NodeModel::new(&p, &o);
        let mut found = false;
        for _ in 0..200 {
            let values: Vec<f64> = vars
                .iter()
                .map(|v| v.lower + rnd() * (v.upper - v.lower))
                .collect();
            let Ok(m) = solver.solve(&values, &vec![0; best.socs.len()]) else {
                continue;
            };
            found = true;
            for (v, (id, nodes)) in model.bodies.iter().enumerate() {
                for (x, &a) in nodes.iter().enumerate() {
                    for &b in &nodes[x + 1..] {
                        let d0 = m.positions[b][0] - m.positions[a][0];
                        for j in 1..3 {
                            let dj = m.positions[b][j] - m.positions[a][j];
                            let rotated = d0 * cis(m.rotations[v][j]);
                            assert!(
                                (dj - rotated).norm() < 1e-8 * (1.0 + d0.norm()),
                                "body {id} not rigid"
                            );
                            if *id == 0 {
                                assert!(
                                    (m.positions[a][j] - m.positions[a][0]).norm() < 1e-9,
                                    "ground node moves"
                                );
                            }
                        }
                    }
                }
            }
            for body in p.guided_bodies() {
                let t = body.task().unwrap();
                let idx = model.index(&t.node).unwrap();
                let v = o.vertex(body.id).unwrap();
                for (j, q) in t.positions().iter().enumerate() {
                    assert!((m.positions[idx][j] - Complex::new(q[0], q[1])).norm() < 1e-12);
                    let r = t.rotations.as_ref().unwrap()[j];
                    assert!(
                        (cis(m.rotations[v][j]) - cis(r)).norm() < 1e-9,
                        "rotation of {}",
                        body.name
                    );
                }
            }
            break;
        }
        assert!(
            found,
            "occurrence {}: no random individual solved in 200 tries",
            o.id
        );
        solved += 1;
    }
    assert!(
        solved >= 10,
        "the flap-tab has at least ten decomposable topologies among its first 100"
    );
}

/// Round trip through independent forward kinematics, for every decomposable flap-tab
/// topology: take a mechanism of that topology (any sized individual, at its reference
/// position), drive its input with the position solver to two other angles, pose the flap
/// and tab as found there, decompose that new task, solve it with the mechanism's own pivot
/// and rotations as the variables, and recover every joint at every position. The 30
/// decomposed by the numeric module are among them: the hand-driven mechanism's rigid link
/// must be one of the real roots found for the new task.
#[test]
fn every_decomposable_flap_tab_topology_round_trips_through_forward_kinematics() {
    use linksyn_kinematics::position::{PositionSolver, SolverOptions};
    use linksyn_synthesis::decomposition::VariableKind;
    use linksyn_synthesis::problem::BodyRole;
    let p = load("flap-tab.toml");
    let mut rnd = uniform(777);
    let (mut checked, mut decomposable, mut driven_out) = (0, 0, 0);
    let mut numeric = 0;
    for o in all_occurrences(&p) {
        let Some(best) = decompose(&p, &o).best else {
            continue;
        };
        decomposable += 1;
        numeric += usize::from(best.is_numeric());
        let model = NodeModel::new(&p, &o);
        let vars = variables_of(&p, &best);
        let solver = Alternative::new(&p, &o, NodeModel::new(&p, &o), best.clone());
        // A mechanism of this topology that the forward kinematics can drive through two
        // more poses (a random one may sit next to a dead point): up to 20 are tried.
        let linkage = solver.linkage.clone().unwrap();
        let driven = (0..20).find_map(|_| {
            let reference: Vec<Complex> = (0..500)
                .find_map(|_| {
                    let values: Vec<f64> = vars
                        .iter()
                        .map(|v| v.lower + rnd() * (v.upper - v.lower))
                        .collect();
                    solver.solve(&values, &vec![0; best.socs.len()]).ok()
                })
                .expect("a sized individual")
                .positions
                .iter()
                .map(|p| p[0])
                .collect();
            let fk = PositionSolver::new(&linkage, &reference, SolverOptions::default()).ok()?;
            let start = fk.reference_configuration();
            [(0.08, 0.16), (-0.08, -0.16), (0.04, 0.08), (-0.04, -0.08)]
                .iter()
                .find_map(|&(a, b)| {
                    let c1 = fk.drive(&start, a).ok()?;
                    let c2 = fk.drive(&c1, b).ok()?;
                    Some(vec![start.clone(), c1, c2])
                })
                .map(|configs| {
                    (
                        configs
                            .iter()
                            .map(|c| fk.node_positions(c))
                            .collect::<Vec<Vec<Complex>>>(),
                        configs,
                    )
                })
        });
        let Some((at, configs)) = driven else {
            driven_out += 1;
            continue;
        };
        // The new task: the flap and tab as the forward kinematics put them.
        let mut q = p.clone();
        for b in &mut q.bodies {
            let v = o.vertex(b.id).unwrap();
            if let BodyRole::Guided(t) = &mut b.role {
                let k = model.index(&t.node).unwrap();
                t.reference = [at[0][k].re, at[0][k].im];
                t.displacements = (0..3)
                    .map(|j| [at[j][k].re - at[0][k].re, at[j][k].im - at[0][k].im])
                    .collect();
                t.rotations = Some((0..3).map(|j| configs[j].poses[v].phi).collect());
            }
        }
        let Some(d) = decompose(&q, &o).best else {
            panic!("occurrence {}: the new task no longer decomposes", o.id)
        };
        let truth: Vec<f64> = variables_of(&q, &d)
            .iter()
            .map(|v| match &v.kind {
                VariableKind::PivotX(n) | VariableKind::PinX(n) => {
                    at[0][model.index(n).unwrap()].re
                }
                VariableKind::PivotY(n) | VariableKind::PinY(n) => {
                    at[0][model.index(n).unwrap()].im
                }
                VariableKind::Rotation { link, position } => {
                    configs[*position].poses[o.vertex(*link).unwrap()].phi
                }
                VariableKind::Guide(_) | VariableKind::Stroke { .. } => {
                    unreachable!("revolute atlas: no slider")
                }
            })
            .collect();
        let s = Alternative::new(&q, &o, NodeModel::new(&q, &o), d.clone());
        // Relative to the mechanism's size: a triad between the two guided bodies is
        // ill-conditioned when its links turn almost alike, and amplifies the forward
        // kinematics' residuals (1e-12) to about 1e-7 there; a wrong decomposition is off
        // by the size of a link.
        let size = at[0].iter().map(|c| c.norm()).fold(1.0, f64::max);
        let found = linksyn_synthesis::sizing::branch_combinations(&s.branch_counts(), None)
            .into_iter()
            .any(|b| {
                s.solve(&truth, &b).is_ok_and(|m| {
                    (0..model.nodes.len()).all(|k| {
                        (0..3).all(|j| (m.positions[k][j] - at[j][k]).norm() < 1e-7 * size)
                    })
                })
            });
        assert!(found, "occurrence {}: the mechanism is not recovered", o.id);
        checked += 1;
    }
    assert_eq!(
        (checked, driven_out, numeric),
        (decomposable, 0, 30),
        "round trips on every decomposable topology, the numeric module's 30 included"
    );
}

/// Hand-checked decomposition of a Watt six-bar (one guided body, the problem of the
/// number-synthesis tests): ground A ternary, joined to the crank c (at the input joint),
/// to B and to e; the coupler d between c and B; f between e and B. Loop A-c-d-B: E4 → J
/// (crank, coupler) → N is a dyad with both ends known (the crank turns about the known
/// pivot), N → J(coupler, B) → P_B a dyad to a new pivot; loop A-e-f-B: P_B → J(B, f) →
/// J(e, f) → P_e a triad to a new pivot. Three SOCs: dyad, dyad, triad.
#[test]
fn watt_and_stephenson_six_bar_decompositions_checked_by_hand() {
    let text = include_str!("fixtures/one-guided.toml");
    let p = parse(text, "watt.toml").unwrap().0;
    // Ground 0 ternary (joined to 2, 4, 5); crank 2 – coupler 1 – B = 5 – ground; e = 4,
    // f = 6 between them (linksyn numbers links nearest the ground first).
    let watt: Vec<(u32, u32)> = vec![(0, 2), (0, 4), (0, 5), (1, 2), (1, 5), (4, 6), (5, 6)];
    let o = occurrences(&p)
        .into_iter()
        .find(|o| o.edges() == watt)
        .expect("the Watt I occurrence");
    let best = decompose(&p, &o).best.expect("decomposable");
    let shapes: Vec<(String, Module)> = best
        .socs
        .iter()
        .map(|s| (s.kind().to_string(), s.choice.module))
        .collect();
    assert_eq!(
        shapes,
        vec![
            ("dyad".to_string(), Module::DyadKnownEnds),
            ("dyad".to_string(), Module::DyadChosenPivot),
            ("triad".to_string(), Module::TriadChosenPivot),
        ]
    );
    assert_eq!(best.socs[0].node_names, vec!["O", "J1_2", "P"]);
    assert_eq!(best.socs[1].node_names, vec!["P", "J1_5", "P5"]);
    assert_eq!(best.socs[2].node_names, vec!["P5", "J5_6", "J4_6", "P4"]);
    // Variables: two pivots and the rotations of links 6 and 4 in the triad.
    let names: Vec<String> = variables_of(&p, &best)
        .into_iter()
        .map(|v| v.name)
        .collect();
    assert_eq!(names.len(), 8, "{names:?}");

    // A Stephenson six-bar checked by hand: ternaries A = 2 (the crank) and B = 4 not
    // joined, ground 0 the binary between them, the coupler 1 the other binary between
    // them, and the chain A-6-5-B. Loop 0-2-1-4 gives the crank dyad (E → J1_2 → P) and the
    // dyad to the new pivot P4; every other loop then leaves one chain of four links with
    // both ends known (J1_2 or O → 6 → 5 → 4 → J1_4 or P4): four unknown link vectors for
    // three complex equations, which no module solves. Not decomposable.
    let stephenson: Vec<(u32, u32)> = vec![(0, 2), (0, 4), (1, 2), (1, 4), (2, 6), (4, 5), (5, 6)];
    let o = occurrences(&p)
        .into_iter()
        .find(|o| o.edges() == stephenson)
        .expect("the Stephenson occurrence");
    let d = decompose(&p, &o);
    assert!(d.best.is_none());
    assert!(
        d.reason.as_deref().unwrap().contains(
            "links 2, 4, 5, 6 with nodes J2_6, J4_5, J5_6 (16 equations for 22 unknowns: a freedom no module chooses)"
        ) && d.reason.as_deref().unwrap().contains("at most 3 links"),
        "{:?}",
        d.reason
    );
}

/// Five precision positions through the whole pipeline: both dyads of the four-bar are
/// Burmester modules (four pairs each); the original V1 linkage (pivots (0, 0) and (4, 0))
/// is among the solutions, and no solution uses the same Burmester pair twice (that makes
/// two coincident dyads, which the chain solver rejects).
#[test]
fn five_position_four_bar_finds_the_v1_pivots() {
    let p = parse(
        include_str!("fixtures/fourbar-v1-five-positions.toml"),
        "v1-5.toml",
    )
    .unwrap()
    .0;
    let occ = occurrences(&p);
    assert_eq!(occ.len(), 1);
    let best = decompose(&p, &occ[0]).best.unwrap();
    assert!(
        best.socs
            .iter()
            .all(|s| s.choice.module == Module::Burmester5)
    );
    let alt = linksyn_synthesis::pipeline::process(&p, &occ[0], 1);
    assert_eq!(alt.status, linksyn_synthesis::results::Status::Sized);
    let pivot = |s: &linksyn_synthesis::results::Solution, n: &str| {
        let q = s.nodes.iter().find(|x| x.name == n).unwrap().positions[0];
        Complex::new(q[0], q[1])
    };
    let original = alt.solutions.iter().any(|s| {
        let (a, b) = (pivot(s, "P2"), pivot(s, "P3"));
        let o = [Complex::new(0.0, 0.0), Complex::new(4.0, 0.0)];
        ((a - o[0]).norm() < 1e-6 && (b - o[1]).norm() < 1e-6)
            || ((a - o[1]).norm() < 1e-6 && (b - o[0]).norm() < 1e-6)
    });
    assert!(original, "the V1 pivots are among the solutions");
    assert!(
        alt.solutions
            .iter()
            .all(|s| (pivot(s, "P2") - pivot(s, "P3")).norm() > 1e-6)
    );
    // The best is the V1 crank-rocker itself: no violation, no defect, and driven at its
    // first ground joint (the problem names no input) the crank turns by the vectors file's
    // crank angles 30, 60, 100, 140, 190 less the first.
    let best = &alt.solutions[0];
    assert_eq!(
        (
            best.violations.min_length,
            best.violations.transmission,
            best.violations.space
        ),
        (0.0, 0.0, 0.0)
    );
    assert!(best.defects.is_empty(), "{:?}", best.defects);
    assert_eq!(best.input.joint, "P2");
    for (got, want) in best
        .input
        .angles_deg
        .iter()
        .zip([0.0, 30.0, 70.0, 110.0, 160.0])
    {
        assert!((got - want).abs() < 1e-6, "{:?}", best.input.angles_deg);
    }
}

/// Numerical trouble in the pipeline: degenerate variable values (a link that does not turn,
/// a new pivot on a prescribed node, zero and extreme values) give "no solution" for that
/// individual, never NaN or infinity: the chain solver errs or returns finite positions,
/// and the sizing objective is always finite.
#[test]
fn degenerate_individuals_give_no_solution_never_nan() {
    use linksyn_synthesis::optimize::Objective;
    use linksyn_synthesis::sizing::SizingObjective;
    let p = load("flap-tab.toml");
    let eq5: Vec<(u32, u32)> = EQ5.to_vec();
    let o = occurrences(&p)
        .into_iter()
        .find(|o| o.edges() == eq5)
        .unwrap();
    let d = decompose(&p, &o).best.unwrap();
    let vars = variables_of(&p, &d);
    let solver = Alternative::new(&p, &o, NodeModel::new(&p, &o), d.clone());
    let check = linksyn_synthesis::sizing::MotionCheck::new(
        solver.linkage.clone().unwrap(),
        p.sizing.delta,
    );
    let objective = SizingObjective::new(&solver, Some(&check), vec![0; d.socs.len()]);
    let n1 = [20.0481, 2.5553];
    let mut cases: Vec<Vec<f64>> = vec![
        vec![0.0; vars.len()],
        vars.iter().map(|v| v.lower).collect(),
        vars.iter().map(|v| v.upper).collect(),
    ];
    // Every rotation zero but the pivot inside the box; the pivot on N1; rotations equal.
    let mid: Vec<f64> = vars.iter().map(|v| (v.lower + v.upper) / 2.0).collect();
    let mut on_n1 = mid.clone();
    let mut zero_rot = mid.clone();
    let mut equal = mid.clone();
    for (i, v) in vars.iter().enumerate() {
        match v.name.as_str() {
            "P5.x" => on_n1[i] = n1[0],
            "P5.y" => on_n1[i] = n1[1],
            _ => {
                zero_rot[i] = 0.0;
                equal[i] = 0.3;
            }
        }
    }
    cases.extend([on_n1, zero_rot, equal]);
    for x in &cases {
        if let Ok(m) = solver.solve(x, &vec![0; d.socs.len()]) {
            assert!(
                m.positions
                    .iter()
                    .flatten()
                    .all(|c| c.re.is_finite() && c.im.is_finite())
            );
        }
        let f = objective.evaluate(x);
        assert!(f.is_finite(), "fitness {f} for {x:?}");
    }
}

/// Section 5's successive strategy, checked by hand on two flap-tab topologies. The eq. (5)
/// eight-bar (the paper's mechanisms 20/21) has no one-DOF sub-mechanism with the ground,
/// the actuator 3 and one guided body: with the tab 2 left out, the flap 1 meets the rest
/// only through 5 (links 7 and 8 need the tab); with the flap left out, the tab meets it
/// only through 3. The paper: "this linkage cannot be produced by a successive synthesis
/// strategy". The eight-bar with a Watt six-bar {0, 3, 2, 5, 6, 8} guiding the tab (7
/// joints, 3·5 − 2·7 = 1, every link in two of them; the paper's mechanism 50 has one) and
/// the dyad {1, 7} added for the flap (3·2 − 2·3 = 0) is reached tab first.
#[test]
fn successive_synthesis_reaches_the_watt_based_eight_bar_but_not_eq5() {
    use linksyn_synthesis::decomposition::successive_order;
    let p = load("flap-tab.toml");
    let occ = all_occurrences(&p);
    let find = |edges: &[(u32, u32)]| {
        let mut e = edges.to_vec();
        e.sort_unstable();
        occ.iter().find(|o| o.edges() == e).expect("occurrence")
    };
    assert_eq!(successive_order(&p, find(&EQ5)), None);
    let watt = [
        (0, 3),
        (0, 5),
        (1, 5),
        (1, 7),
        (2, 3),
        (2, 7),
        (2, 8),
        (3, 6),
        (5, 6),
        (6, 8),
    ];
    assert_eq!(successive_order(&p, find(&watt)), Some(vec![2, 1]));
    // One guided body: every topology is reached (the task alone).
    let q = parse(include_str!("fixtures/one-guided.toml"), "one.toml")
        .unwrap()
        .0;
    let guided = q.guided_bodies()[0].id;
    for o in occurrences(&q) {
        assert_eq!(successive_order(&q, &o), Some(vec![guided]), "{}", o.id);
    }
}

/// The numeric module's decompositions: the flap-tab occurrences it finishes are rejected
/// by the closed-form search, and each rigid link solved is the paper's "link joined to the
/// ground, the flap and the tab": its three joints P, J1_, J2_ are undetermined, each on a
/// body of prescribed motion (ground, flap, tab), so 2·3 coordinates and 2 rotations
/// against 2 pairs × 2 positions × 2 equations, 8 and 8. Its two SOCs come in a row, the
/// first with a branch per real root found (3 for the flap-tab's data), the second with one.
#[test]
fn rigid_links_solved_numerically_join_the_ground_flap_and_tab() {
    let p = load("flap-tab.toml");
    let mut unlocked = 0;
    for o in occurrences(&p) {
        let Some(best) = decompose(&p, &o).best.filter(|d| d.is_numeric()) else {
            continue;
        };
        let model = NodeModel::new(&p, &o);
        assert!(
            decompose_with(&p, &o, &model, false).best.is_none(),
            "occurrence {}",
            o.id
        );
        let rigid: Vec<usize> = (0..best.socs.len())
            .filter(|&i| best.socs[i].choice.module == Module::RigidTernary)
            .collect();
        assert_eq!(rigid.len(), 2, "occurrence {}", o.id);
        assert_eq!(rigid[1], rigid[0] + 1);
        let (first, second) = (&best.socs[rigid[0]], &best.socs[rigid[1]]);
        assert_eq!((first.choice.usable, second.choice.usable), (3, 1));
        let l = first.links[1];
        assert_eq!(
            second.links[0], l,
            "the second SOC starts on the rigid link"
        );
        let mut neighbours: Vec<u32> = o
            .edges()
            .iter()
            .filter_map(|&(a, b)| (a == l).then_some(b).or((b == l).then_some(a)))
            .collect();
        neighbours.sort_unstable();
        assert_eq!(neighbours, vec![0, 1, 2], "occurrence {} link {l}", o.id);
        unlocked += 1;
    }
    // Five of the ten six-bars and 13 eight-bars.
    assert_eq!(unlocked, 18);
}
