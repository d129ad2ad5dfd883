//! Issue 16e: a block pinned to one moving link sliding in a guide on another (both of known
//! motion). A six-bar built by forward kinematics in a general frame: a crank 2 (ground pivot
//! O2) and a dyad 3–5 (ground pivot O5) carry the guided coupler 1 (pins A, B and D), and a
//! block 4 pinned to the coupler at C slides in a guide fixed on link 5. Its coupler's poses
//! are the task; over the RP six-bar atlas the occurrence of this mechanism decomposes with
//! the slider module on the moving guide (the guide link 5 known from an earlier SOC), and
//! with the variables set to the built values one branch reproduces every joint at every
//! position (3 and 4 positions: the rest of the six-bar is a triad, which no module sizes at
//! five); the block turns with link 5 and its node stays on the line fixed in link 5. Driven,
//! it is defect-free and on that line at every sample. At five positions the module's
//! collinearity problem itself (`relative_motion`, `slider_point`) recovers the pin.
//!
//! The forward kinematics is the position solver's Newton continuation on the built
//! linkage's loop equations (independent of the precision-position modules); the built
//! positions are checked for rigidity and the slider constraint here before they are used.

#[path = "common/one_slider.rs"]
#[allow(dead_code)]
mod one_slider;

use linksyn_kinematics::position::{
    BodyDef, InputJoint, Linkage, PositionSolver, SliderJoint, SolverOptions,
};
use linksyn_kinematics::{Complex, Motion, Tolerance, cis, relative_motion, slider_point};
use linksyn_synthesis::Problem;
use linksyn_synthesis::alternative::Alternative;
use linksyn_synthesis::chain_solver::{ChainSolver, SizedMechanism};
use linksyn_synthesis::decomposition::{
    Decomposition, Module, VariableKind, decompose, variables_of,
};
use linksyn_synthesis::initial_state::InitialState;
use linksyn_synthesis::nodes::{NodeKind, NodeModel};
use linksyn_synthesis::number_synthesis::Occurrence;
use linksyn_topology::JointType;

/// The general frame: rotated by 30°, shifted.
fn frame(z: Complex) -> Complex {
    Complex::new(0.7, -1.1) + cis(30f64.to_radians()) * z
}

/// The built links' joints (built link ids, `true` for the prismatic one), in the order of
/// the built nodes O2, A, B, D, O5, C, S.
const EDGES: [(u32, u32, bool); 7] = [
    (0, 2, false),
    (1, 2, false),
    (1, 3, false),
    (3, 5, false),
    (0, 5, false),
    (1, 4, false),
    (4, 5, true),
];
/// Built node indices.
const O2: usize = 0;
const A: usize = 1;
const B: usize = 2;
const D: usize = 3;
const O5: usize = 4;
const C: usize = 5;
const S: usize = 6;
const P: usize = 7;

/// The guide's direction on link 5 at position 0, in the frame.
fn guide_direction() -> Complex {
    cis(25f64.to_radians() + 30f64.to_radians())
}

/// The built six-bar and its reference positions (in the frame).
fn built() -> (Linkage, Vec<Complex>) {
    let c = |x: f64, y: f64| frame(Complex::new(x, y));
    let pin = c(1.6, 0.4);
    let reference = vec![
        c(0.0, 0.0),
        c(0.5, 1.0),
        c(2.2, 1.6),
        c(3.4, 0.6),
        c(3.0, -0.4),
        pin,
        pin,
        c(1.2, 2.0),
    ];
    let linkage = Linkage {
        bodies: vec![
            BodyDef::new(&[O2, O5]),
            BodyDef::new(&[A, B, C, P]),
            BodyDef::new(&[O2, A]),
            BodyDef::new(&[B, D]),
            BodyDef::new(&[C, S]),
            BodyDef::new(&[D, O5]),
        ],
        nodes: 8,
        ground: 0,
        input: InputJoint {
            node: O2,
            body_a: 0,
            body_b: 2,
        },
        coupled: Vec::new(),
        sliders: vec![SliderJoint {
            node: S,
            block: 4,
            guide: 5,
            direction: guide_direction(),
        }],
    };
    (linkage, reference)
}

/// Angle of `b − a`.
fn angle(a: Complex, b: Complex) -> f64 {
    (b - a).arg()
}

/// The built mechanism at crank turns `turns_deg` from the reference (the first 0): every
/// node's positions `[node][j]`, checked rigid and on the guide here.
fn poses(turns_deg: &[f64]) -> Vec<Vec<Complex>> {
    let (linkage, reference) = built();
    let solver = PositionSolver::new(&linkage, &reference, SolverOptions::default()).unwrap();
    let mut cfg = solver.reference_configuration();
    let mut at: Vec<Vec<Complex>> = Vec::new();
    for &t in turns_deg {
        cfg = solver.drive(&cfg, t.to_radians()).unwrap();
        at.push(solver.node_positions(&cfg));
    }
    let nodes: Vec<Vec<Complex>> = (0..8).map(|n| at.iter().map(|p| p[n]).collect()).collect();
    // Rigid links, fixed pivots, the block's pin at its node and on link 5's line.
    for (x, y) in [(O2, A), (A, B), (A, C), (A, P), (B, D), (D, O5)] {
        for j in 0..at.len() {
            let (l0, l) = (
                (nodes[y][0] - nodes[x][0]).norm(),
                (nodes[y][j] - nodes[x][j]).norm(),
            );
            assert!((l - l0).abs() < 1e-9, "{x}-{y} at {j}");
        }
    }
    for j in 0..at.len() {
        assert!((nodes[O2][j] - nodes[O2][0]).norm() < 1e-12);
        assert!((nodes[O5][j] - nodes[O5][0]).norm() < 1e-12);
        assert!((nodes[S][j] - nodes[C][j]).norm() < 1e-9);
        let turn = cis(angle(nodes[O5][j], nodes[D][j]) - angle(nodes[O5][0], nodes[D][0]));
        let seen = (nodes[S][j] - nodes[O5][j]) / turn - (nodes[S][0] - nodes[O5][0]);
        assert!(
            (guide_direction().conj() * seen).im.abs() < 1e-9,
            "S off its line at {j}"
        );
    }
    nodes
}

/// The coupler's angle at each position (its line A → B).
fn coupler_angles(nodes: &[Vec<Complex>]) -> Vec<f64> {
    (0..nodes[A].len())
        .map(|j| angle(nodes[A][j], nodes[B][j]))
        .collect()
}

/// A link's rotations from position 0 (from two of its nodes).
fn rotations(nodes: &[Vec<Complex>], x: usize, y: usize) -> Vec<f64> {
    let a0 = angle(nodes[x][0], nodes[y][0]);
    (0..nodes[x].len())
        .map(|j| angle(nodes[x][j], nodes[y][j]) - a0)
        .collect()
}

fn problem(nodes: &[Vec<Complex>]) -> Problem {
    let angles = coupler_angles(nodes);
    let poses: Vec<(Complex, f64)> = (0..angles.len())
        .map(|j| (nodes[P][j], angles[j].to_degrees()))
        .collect();
    one_slider::guidance_problem_links("moving-guide-fk", &poses, 6)
}

/// The occurrence of the built six-bar and the built link of each occurrence link id: the
/// occurrence with one prismatic joint whose typed edges are the built ones under some
/// renumbering of the links 2–5 (ground and coupler fixed).
fn occurrence_of(problem: &Problem) -> (Occurrence, [u32; 6]) {
    let built: Vec<(u32, u32, bool)> = EDGES
        .iter()
        .map(|&(a, b, p)| (a.min(b), a.max(b), p))
        .collect();
    let mut perms: Vec<Vec<u32>> = vec![vec![]];
    for _ in 0..4 {
        perms = perms
            .into_iter()
            .flat_map(|p| {
                (2..6u32)
                    .filter(|x| !p.contains(x))
                    .map(|x| [p.clone(), vec![x]].concat())
                    .collect::<Vec<_>>()
            })
            .collect();
    }
    for o in one_slider::occurrences(problem) {
        let edges = o.typed_edges();
        if edges.len() != 7 {
            continue;
        }
        for perm in &perms {
            // `perm[k]`: the occurrence id of built link k + 2.
            let id = |b: u32| if b < 2 { b } else { perm[b as usize - 2] };
            let mut mapped: Vec<(u32, u32, bool)> = built
                .iter()
                .map(|&(a, b, p)| (id(a).min(id(b)), id(a).max(id(b)), p))
                .collect();
            let mut theirs: Vec<(u32, u32, bool)> = edges
                .iter()
                .map(|&(a, b, t)| (a.min(b), a.max(b), t == JointType::Prismatic))
                .collect();
            mapped.sort_unstable();
            theirs.sort_unstable();
            if mapped == theirs {
                let mut built_of = [0u32, 1, 0, 0, 0, 0];
                for (k, &x) in perm.iter().enumerate() {
                    built_of[x as usize] = k as u32 + 2;
                }
                return (o, built_of);
            }
        }
    }
    panic!("the RP six-bar atlas has no occurrence of the built mechanism");
}

/// The built node of a model node (a joint between two occurrence links, or P).
fn built_node(model: &NodeModel, node: usize, built_of: &[u32; 6]) -> Option<usize> {
    match &model.nodes[node].kind {
        NodeKind::Joint { bodies, .. } => {
            let (a, b) = (built_of[bodies[0] as usize], built_of[bodies[1] as usize]);
            EDGES.iter().position(|&(x, y, _)| {
                (x, y) == (a.min(b), a.max(b)) || (x, y) == (a.max(b), a.min(b))
            })
        }
        _ => (model.nodes[node].name == "P").then_some(P),
    }
}

/// A line's direction modulo π, in (−π/2, π/2].
fn line_angle(t: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let t = t.rem_euclid(pi);
    if t > pi / 2.0 { t - pi } else { t }
}

fn recovers(turns_deg: &[f64], module: Module) {
    let nodes = poses(turns_deg);
    let problem = problem(&nodes);
    let (occurrence, built_of) = occurrence_of(&problem);
    let model = NodeModel::new(&problem, &occurrence);
    let d = decompose(&problem, &occurrence)
        .best
        .expect("the built six-bar decomposes");
    // The slider SOC on the moving guide, after the SOC that makes the guide link known.
    let slider_soc = d
        .socs
        .iter()
        .position(|s| s.choice.module == module)
        .unwrap_or_else(|| {
            panic!(
                "{:?}",
                d.socs.iter().map(|s| s.choice.module).collect::<Vec<_>>()
            )
        });
    assert_eq!(
        built_of[*d.socs[slider_soc].links.last().unwrap() as usize],
        4,
        "the block"
    );
    let vars = variables_of(&problem, &d);
    // The built rotations of each built link (the block's are link 5's).
    let rot_of = |b: u32| match b {
        1 => rotations(&nodes, A, B),
        2 => rotations(&nodes, O2, A),
        3 => rotations(&nodes, B, D),
        _ => rotations(&nodes, O5, D),
    };
    let pivot = |name: &str| {
        let n = model.index(name).unwrap();
        nodes[built_node(&model, n, &built_of).unwrap()][0]
    };
    let values: Vec<f64> = vars
        .iter()
        .map(|v| match &v.kind {
            VariableKind::PivotX(n) => pivot(n).re,
            VariableKind::PivotY(n) => pivot(n).im,
            VariableKind::Rotation { link, position } => {
                rot_of(built_of[*link as usize])[*position]
            }
            VariableKind::Guide(_) => line_angle(guide_direction().arg()),
            VariableKind::Stroke { .. } | VariableKind::PinX(_) | VariableKind::PinY(_) => {
                unreachable!("no linear actuator in this task")
            }
        })
        .collect();
    let initial = InitialState::new(&problem, &occurrence, &model);
    let solver = ChainSolver::new(&occurrence, &model, &d, &vars, &initial, turns_deg.len());
    let combos = linksyn_synthesis::sizing::branch_combinations(&solver.branch_counts(), None);
    // Every joint of the model at its built positions (the slider's node at the pin C).
    let matches = |m: &SizedMechanism| {
        (0..model.nodes.len()).all(|n| {
            built_node(&model, n, &built_of).is_none_or(|b| {
                (0..turns_deg.len()).all(|j| (m.positions[n][j] - nodes[b][j]).norm() < 1e-8)
            })
        })
    };
    let m = combos
        .iter()
        .filter_map(|b| solver.solve(&values, b).ok())
        .find(|m| matches(m))
        .unwrap_or_else(|| {
            panic!(
                "no branch recovers the built six-bar ({} branches)",
                combos.len()
            )
        });
    // The block turns with its guide, link 5.
    let vertex = |b: u32| {
        occurrence
            .vertex(built_of.iter().position(|&x| x == b).unwrap() as u32)
            .unwrap()
    };
    for (j, &r) in rot_of(5).iter().enumerate() {
        assert!((cis(m.rotations[vertex(4)][j]) - cis(r)).norm() < 1e-9);
        assert!((cis(m.rotations[vertex(5)][j]) - cis(r)).norm() < 1e-9);
    }
    along_the_motion(&problem, &occurrence, model, d, &m, &built_of);
}

/// Driven by its input, defect-free; at every sample the slider's node stays at the pin C
/// and on the line fixed in link 5 (turned with D − O5), and the coupler stays rigid.
fn along_the_motion(
    problem: &Problem,
    occurrence: &Occurrence,
    model: NodeModel,
    d: Decomposition,
    m: &SizedMechanism,
    built_of: &[u32; 6],
) {
    let index: Vec<usize> = (0..8)
        .map(|b| {
            if b == P {
                return model.index("P").unwrap();
            }
            (0..model.nodes.len())
                .find(|&n| {
                    built_node(&model, n, built_of) == Some(b)
                        && matches!(model.nodes[n].kind, NodeKind::Joint { kind, .. } if (kind == JointType::Prismatic) == (b == S))
                })
                .unwrap()
        })
        .collect();
    let alternative = Alternative::new(problem, occurrence, model, d);
    let findings = alternative.drive(m).expect("the motion is analysed");
    assert!(findings.defects.is_empty(), "{:?}", findings.defects);
    let at = |b: usize, i: usize| {
        let q = findings.trajectories.positions[index[b]][i];
        Complex::new(q[0], q[1])
    };
    let samples = findings.trajectories.input_deg.len();
    assert!(samples > 5, "{samples}");
    let u0 = guide_direction();
    for i in 0..samples {
        let turn = (at(D, i) - at(O5, i)) / (at(D, 0) - at(O5, 0));
        let turn = turn / turn.norm();
        let seen = (at(S, i) - at(O5, i)) / turn - (at(S, 0) - at(O5, 0));
        assert!(
            (u0.conj() * seen).im.abs() < 1e-8,
            "sample {i}: off the guide"
        );
        assert!((at(S, i) - at(C, i)).norm() < 1e-8, "sample {i}");
        let l0 = (at(C, 0) - at(A, 0)).norm();
        assert!(((at(C, i) - at(A, i)).norm() - l0).abs() < 1e-8);
    }
}

#[test]
fn a_block_on_a_moving_guide_is_recovered_exactly() {
    recovers(&[0.0, -8.0, -16.0], Module::SliderChosenGuide);
    recovers(&[0.0, -6.0, -12.0, -18.0], Module::SliderPoint);
}

/// Five positions: the module's problem, the coupler's motion seen from link 5 frozen at
/// position 0, has the built pin as its unique slider point.
#[test]
fn five_positions_find_the_pin_in_the_guide_frame() {
    let nodes = poses(&[0.0, -5.0, -10.0, -15.0, -20.0]);
    let motion = |x: usize, r: Vec<f64>| Motion {
        p0: nodes[x][0],
        delta: nodes[x][1..].iter().map(|p| p - nodes[x][0]).collect(),
        alpha: r[1..].to_vec(),
    };
    let coupler = motion(A, rotations(&nodes, A, B));
    let guide = motion(O5, rotations(&nodes, O5, D));
    let slider = slider_point(&relative_motion(&coupler, &guide), &Tolerance::default()).unwrap();
    assert!(
        (slider.point - nodes[C][0]).norm() < 1e-8,
        "{:?}",
        slider.point
    );
    // Seen from the ground instead, the pin's positions are not collinear: no slider point.
    assert!(slider_point(&coupler, &Tolerance::default()).is_err());
}
