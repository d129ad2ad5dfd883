//! Issue 16d: the inverted slider-crank. A body-guidance task built by forward kinematics of
//! an inverted slider-crank (a crank, the coupler sliding through a sleeve pivoted on the
//! ground), in a general frame, is recovered exactly by the decomposition and the chain
//! solver (the guide-pivot modules for 3, 4 and 5 positions): every joint at every position,
//! the coupler (the block) turning with the sleeve link (the guide), the slider's node on a
//! line fixed in the guide link at every position; and driven by its crank through the
//! positions it stays so at every sample of the motion.

#[path = "common/one_slider.rs"]
mod one_slider;

use linksyn_kinematics::{Complex, cis};
use linksyn_synthesis::Problem;
use linksyn_synthesis::alternative::Alternative;
use linksyn_synthesis::chain_solver::{ChainSolver, SizedMechanism};
use linksyn_synthesis::decomposition::{Module, VariableKind, decompose, variables_of};
use linksyn_synthesis::initial_state::InitialState;
use linksyn_synthesis::nodes::{NodeKind, NodeModel};
use linksyn_synthesis::number_synthesis::Occurrence;
use linksyn_topology::JointType;
use one_slider::one_slider_occurrence;

/// The general frame: rotated by −35°, shifted.
const FRAME_DEG: f64 = -35.0;
fn frame(z: Complex) -> Complex {
    Complex::new(-0.8, 1.3) + cis(FRAME_DEG.to_radians()) * z
}

/// The sleeve's ground pivot G, the guide's offset from the crank pin, the coupler point.
const G: Complex = Complex::new(2.5, 0.3);
const OFFSET: f64 = 0.35;
const COUPLER_POINT: Complex = Complex::new(0.8, 0.5);

/// One built pose, in the frame: the coupler point P, the coupler's angle (radians), the
/// joints [O2, A, G].
struct Pose {
    p: Complex,
    angle: f64,
    joints: [Complex; 3],
}

/// The inverted slider-crank by forward kinematics: crank 1 about O2 = origin to the pin A;
/// the coupler's guide line passes through G with A at distance `OFFSET` from it (A − G =
/// w (t + i·OFFSET), `w` the line's direction, `t > 0`); the coupler point is
/// `A + w·COUPLER_POINT`.
fn inverted(crank_deg: &[f64]) -> Vec<Pose> {
    crank_deg
        .iter()
        .map(|&t| {
            let a = cis(t.to_radians());
            let d = a - G;
            let along = (d.norm_sqr() - OFFSET * OFFSET).sqrt();
            let w = cis(d.arg() - OFFSET.atan2(along));
            Pose {
                p: frame(a + w * COUPLER_POINT),
                angle: w.arg() + FRAME_DEG.to_radians(),
                joints: [frame(Complex::new(0.0, 0.0)), frame(a), frame(G)],
            }
        })
        .collect()
}

/// The coupler's body-guidance task through the poses, RP four-bars.
fn guidance_problem(poses: &[Pose]) -> Problem {
    let degrees: Vec<(Complex, f64)> = poses.iter().map(|q| (q.p, q.angle.to_degrees())).collect();
    one_slider::guidance_problem("inverted-slider-crank-fk", &degrees)
}

/// The inverted slider-crank: the four-bar whose one slider joins the coupler to a link
/// pinned to the ground.
fn inverted_occurrence(problem: &Problem) -> Occurrence {
    one_slider_occurrence(problem, |a, b| (a == 1 || b == 1) && a != 0 && b != 0)
        .expect("the RP atlas has the inverted slider-crank")
}

/// The line direction at position 0 modulo π, in (−π/2, π/2].
fn line_angle(t: f64) -> f64 {
    let mut t = t % std::f64::consts::PI;
    if t > std::f64::consts::FRAC_PI_2 {
        t -= std::f64::consts::PI;
    } else if t <= -std::f64::consts::FRAC_PI_2 {
        t += std::f64::consts::PI;
    }
    t
}

/// Node index of the joint between two bodies.
fn joint(model: &NodeModel, pair: [u32; 2]) -> usize {
    model
        .nodes
        .iter()
        .position(|n| matches!(n.kind, NodeKind::Joint { bodies, .. } if bodies == pair))
        .unwrap()
}

fn recovers(crank_deg: &[f64], pivot_module: Module) {
    let poses = inverted(crank_deg);
    let problem = guidance_problem(&poses);
    let occurrence = inverted_occurrence(&problem);
    let model = NodeModel::new(&problem, &occurrence);
    let d = decompose(&problem, &occurrence)
        .best
        .expect("the inverted slider-crank decomposes");
    assert!(
        d.socs.iter().any(|s| s.choice.module == pivot_module),
        "{:?}",
        d.socs.iter().map(|s| s.choice.module).collect::<Vec<_>>()
    );
    let vars = variables_of(&problem, &d);
    let o2 = poses[0].joints[0];
    let crank_turn = (crank_deg[1] - crank_deg[0]).to_radians();
    let values: Vec<f64> = vars
        .iter()
        .map(|v| match v.kind {
            VariableKind::PivotX(_) => o2.re,
            VariableKind::PivotY(_) => o2.im,
            VariableKind::Rotation { .. } => crank_turn,
            VariableKind::Guide(_) => line_angle(poses[0].angle),
            VariableKind::Stroke { .. } | VariableKind::PinX(_) | VariableKind::PinY(_) => {
                unreachable!("no linear actuator in this task")
            }
        })
        .collect();
    let initial = InitialState::new(&problem, &occurrence, &model);
    let solver = ChainSolver::new(&occurrence, &model, &d, &vars, &initial, poses.len());
    let mut combos: Vec<Vec<usize>> = vec![Vec::new()];
    for &c in &solver.branch_counts() {
        combos = combos
            .into_iter()
            .flat_map(|p| (0..c).map(move |b| [p.clone(), vec![b]].concat()))
            .collect();
    }
    let on = |node: &[Complex], t: usize| {
        (0..poses.len()).all(|j| (node[j] - poses[j].joints[t]).norm() < 1e-8)
    };
    let m = combos
        .iter()
        .filter_map(|b| solver.solve(&values, b).ok())
        .find(|m| (0..3).all(|t| m.positions.iter().any(|node| on(node, t))))
        .unwrap_or_else(|| panic!("no branch recovers the inverted slider-crank"));
    // Which link is the sleeve (the guide) and which the crank.
    let (sleeve, crank) = {
        let e = occurrence
            .typed_edges()
            .into_iter()
            .find(|e| e.2 == JointType::Prismatic)
            .unwrap();
        let sleeve = if e.0 == 1 { e.1 } else { e.0 };
        let crank = *occurrence
            .link_ids
            .iter()
            .find(|&&l| l > 1 && l != sleeve)
            .unwrap();
        (sleeve, crank)
    };
    let (o2, a, g, s) = (
        joint(&model, [0, crank]),
        joint(&model, [1, crank]),
        joint(&model, [0, sleeve]),
        joint(&model, [1, sleeve]),
    );
    for (node, t) in [(o2, 0), (a, 1), (g, 2)] {
        assert!(on(&m.positions[node], t), "joint {t}");
    }
    // The coupler (block) turns with the sleeve (guide), as the task's coupler turns.
    let (vc, vs) = (
        occurrence.vertex(1).unwrap(),
        occurrence.vertex(sleeve).unwrap(),
    );
    for j in 0..poses.len() {
        assert!((m.rotations[vc][j] - m.rotations[vs][j]).abs() < 1e-12);
        let want = poses[j].angle - poses[0].angle;
        assert!((cis(m.rotations[vc][j]) - cis(want)).norm() < 1e-9);
    }
    // The slider's node is a point of the coupler at G at position 0, on the sleeve's line
    // through G (direction the built guide's, turned with the sleeve) at every position.
    let w0 = cis(poses[0].angle);
    assert!((m.positions[s][0] - poses[0].joints[2]).norm() < 1e-9);
    for j in 0..poses.len() {
        let rel = cis(-m.rotations[vs][j]) * (m.positions[s][j] - m.positions[g][j]);
        assert!((w0.conj() * rel).im.abs() < 1e-9, "position {j}");
        let rigid = cis(-m.rotations[vc][j]) * (m.positions[s][j] - m.positions[a][j]);
        assert!((rigid - (m.positions[s][0] - m.positions[a][0])).norm() < 1e-9);
    }
    along_the_motion(&problem, &occurrence, model, d, &m, [o2, a, g, s], w0);
}

/// Driven by its crank, defect-free; at every sample the slider's node stays on the sleeve's
/// line through G, turned with the coupler, and crank and coupler stay rigid.
fn along_the_motion(
    problem: &Problem,
    occurrence: &Occurrence,
    model: NodeModel,
    d: linksyn_synthesis::decomposition::Decomposition,
    m: &SizedMechanism,
    [o2, a, g, s]: [usize; 4],
    w0: Complex,
) {
    let p = model.index("P").unwrap();
    let alternative = Alternative::new(problem, occurrence, model, d);
    let findings = alternative.drive(m).expect("the motion is analysed");
    assert!(
        findings.defects.is_empty(),
        "{:?} input {:?} sliders {:?}",
        findings.defects,
        alternative.linkage.as_ref().map(|l| l.input),
        alternative.linkage.as_ref().map(|l| l.sliders.clone())
    );
    let at = |k: usize, i: usize| {
        let q = findings.trajectories.positions[k][i];
        Complex::new(q[0], q[1])
    };
    let samples = findings.trajectories.input_deg.len();
    assert!(samples > 10, "{samples}");
    let coupler0 = at(p, 0) - at(a, 0);
    // The watched angle at the crank pin A (the sleeve drives): the coupler's line there is
    // the guide's normal turned with the coupler; the smallest over the samples, computed
    // here from the trajectories alone.
    let watched: Vec<_> = alternative.watched.iter().filter(|t| !t.on_input).collect();
    assert!(
        watched.len() == 1 && watched[0].node == a && watched[0].across.is_some(),
        "{:?}",
        alternative.watched
    );
    let mut smallest = f64::INFINITY;
    for i in 0..samples {
        let turn = (at(p, i) - at(a, i)) / coupler0;
        let normal = Complex::new(0.0, 1.0) * w0 * turn / turn.norm();
        let crank = at(o2, i) - at(a, i);
        let psi = (normal / crank).arg().abs();
        smallest = smallest.min(psi.min(std::f64::consts::PI - psi));
    }
    let reported = findings.min_transmission_deg.expect("an angle is watched");
    assert!(
        (reported - smallest.to_degrees()).abs() < 1e-6,
        "{reported} {}",
        smallest.to_degrees()
    );
    for i in 0..samples {
        let turn = (at(p, i) - at(a, i)) / coupler0;
        let turn = turn / turn.norm();
        let w = turn * w0;
        assert!(
            (w.conj() * (at(s, i) - at(g, i))).im.abs() < 1e-8,
            "sample {i}"
        );
        assert!((at(g, i) - at(g, 0)).norm() < 1e-12);
        assert!(((at(a, i) - at(o2, i)).norm() - 1.0).abs() < 1e-8);
        let rigid = (at(s, i) - at(a, i)) / turn;
        assert!((rigid - (at(s, 0) - at(a, 0))).norm() < 1e-8);
    }
}

#[test]
fn an_inverted_slider_crank_guidance_task_is_recovered_exactly() {
    // Crank angles where the sleeve turns one way (it is the driven joint here: the first
    // revolute joint on the ground).
    recovers(&[90.0, 130.0, 170.0], Module::GuidePivotChosenGuide);
    recovers(&[90.0, 130.0, 170.0, 210.0], Module::GuidePivot);
    recovers(&[90.0, 130.0, 170.0, 210.0, 250.0], Module::GuidePivot);
}
