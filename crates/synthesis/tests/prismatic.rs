//! Issue 16: sliders. A slider-crank body-guidance task built by forward kinematics is
//! recovered exactly at the precision positions by the decomposition and the chain solver
//! (slider modules for 3, 4 and 5 positions) and driven through them defect-free; over the
//! RP atlases the pipeline sizes exactly the occurrences whose sliders the modules take (a
//! block on a ground guide) and leaves the others not decomposable with the reason; a
//! prescribed prismatic joint other than a linear actuator leaves every occurrence unsized
//! with its reason (the linear actuator: `linear_actuator.rs`). (The
//! recomputation of every sized slider from results.json is in the CLI's synth tests.)

#[path = "common/one_slider.rs"]
mod one_slider;

use linksyn_kinematics::{Complex, cis};
use linksyn_synthesis::alternative::Alternative;
use linksyn_synthesis::chain_solver::{ChainSolver, SizedMechanism};
use linksyn_synthesis::decomposition::{
    Decomposition, Module, VariableKind, decompose, variables_of,
};
use linksyn_synthesis::initial_state::InitialState;
use linksyn_synthesis::nodes::{NodeKind, NodeModel};
use linksyn_synthesis::number_synthesis::Occurrence;
use linksyn_synthesis::pipeline::process;
use linksyn_synthesis::results::Status;
use linksyn_synthesis::{Problem, parse};
use linksyn_topology::JointType;
use one_slider::{occurrences, one_slider_occurrence};

/// The V1 task over the RP atlas of up to `max_links` links.
fn rp_v1(max_links: usize) -> Problem {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/fourbar-v1.toml"
    ))
    .unwrap()
    .replace("RigidOneDofR\"", "RigidOneDofRP\"")
    .replace("max_links = 4 ", &format!("max_links = {max_links} "));
    parse(&text, "fourbar-v1-rp.toml").unwrap().0
}

/// The occurrences of a problem, split into those with a slider and those without.
fn split(problem: &Problem) -> (Vec<Occurrence>, Vec<Occurrence>) {
    occurrences(problem)
        .into_iter()
        .partition(|o| o.typed_edges().iter().any(|e| e.2 == JointType::Prismatic))
}

/// Every occurrence with a slider: decomposable exactly with a slider module, in which
/// case the pipeline sizes it (`sized` or `no-real-solution`, never `not-decomposable`) when
/// `size` is set, else `Alternative::decompose` accepts it; otherwise the pipeline leaves it
/// not decomposable with the reason. Returns the number that decompose.
fn sized_when_supported(problem: &Problem, with: &[Occurrence], size: bool) -> usize {
    let mut decomposable = 0;
    for occurrence in with {
        let outcome = decompose(problem, occurrence);
        match &outcome.best {
            Some(d) => {
                decomposable += 1;
                assert!(
                    d.socs
                        .iter()
                        .any(|s| s.choice.module.implementation().slides())
                );
                if size {
                    let alternative = process(problem, occurrence, 1);
                    assert_ne!(alternative.status, Status::NotDecomposable);
                } else {
                    assert!(Alternative::decompose(problem, occurrence).is_ok());
                }
            }
            None => {
                assert!(outcome.reason.unwrap().contains("prismatic"));
                let alternative = process(problem, occurrence, 1);
                assert_eq!(alternative.status, Status::NotDecomposable);
                assert!(alternative.solutions.is_empty());
                assert!(alternative.reason.unwrap().contains("prismatic"));
            }
        }
    }
    decomposable
}

#[test]
fn rp_fourbar_occurrences_are_sized_exactly_when_their_slider_is_supported() {
    let problem = rp_v1(4);
    let (with, without) = split(&problem);
    assert!(!with.is_empty() && !without.is_empty());
    // The coupler's block on a ground guide (the slider-crank) decomposes and is sized;
    // sliders elsewhere (a guide on the coupler or the crank) have no module.
    let decomposable = sized_when_supported(&problem, &with, true);
    assert!(
        decomposable >= 1 && decomposable < with.len(),
        "{decomposable}"
    );
    // The all-revolute four-bar still decomposes.
    for occurrence in &without {
        assert!(decompose(&problem, occurrence).best.is_some());
    }
}

#[test]
fn rp_sixbar_occurrences_decompose_exactly_when_their_sliders_are_supported() {
    let problem = rp_v1(6);
    let (with, _) = split(&problem);
    assert!(with.len() > 10, "{}", with.len());
    let decomposable = sized_when_supported(&problem, &with, false);
    assert!(decomposable >= 1 && decomposable < with.len());
}

/// The V1 task with its input joint O2 made prismatic (`input` as given), over the RP
/// four-links.
fn prescribed_slider(input: bool) -> Problem {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/fourbar-v1.toml"
    ))
    .unwrap()
    .replace("kind = \"revolute\"", "kind = \"prismatic\"")
    .replace("input = true", &format!("input = {input}"))
    .replace("RigidOneDofR\"", "RigidOneDofRP\"");
    parse(&text, "prescribed-slider.toml").unwrap().0
}

/// A prescribed prismatic joint other than a linear actuator (here a prescribed track, not
/// an input) is not sized: every occurrence is left unsized with that reason, whatever path
/// reaches the library.
#[test]
fn a_prescribed_track_leaves_every_occurrence_unsized_with_the_reason() {
    let problem = prescribed_slider(false);
    let all = occurrences(&problem);
    assert!(!all.is_empty());
    for occurrence in &all {
        let alternative = process(&problem, occurrence, 1);
        assert_eq!(alternative.status, Status::NotDecomposable);
        let reason = alternative.reason.unwrap();
        assert!(reason.contains("prescribed prismatic"), "{reason}");
        assert!(reason.contains("prescribed track"), "{reason}");
    }
}

/// The same joint as the input is a linear actuator, which is sized: no occurrence is
/// refused for it; pinned directly to the guided coupler (the four-links), its block would
/// move the coupler's point S along a line, which three prescribed poses do not, so those
/// are not decomposable, with a reason naming the slider (never sized as a pin).
#[test]
fn a_linear_actuator_pinned_to_the_guided_body_is_not_decomposable_with_the_reason() {
    let problem = prescribed_slider(true);
    let all = occurrences(&problem);
    assert!(!all.is_empty());
    for occurrence in &all {
        let alternative = process(&problem, occurrence, 1);
        let reason = alternative.reason.unwrap_or_default();
        assert!(!reason.contains("prescribed prismatic"), "{reason}");
        assert_eq!(alternative.status, Status::NotDecomposable, "{reason}");
        assert!(reason.contains("prismatic"), "{reason}");
    }
}

/// A built pose: the coupler point P, the coupler's angle (degrees), the joints [O2, A, B].
type Pose = (Complex, f64, [Complex; 3]);

/// The general frame the slider-crank is built in: rotated by 25°, shifted.
const FRAME_DEG: f64 = 25.0;
fn frame(z: Complex) -> Complex {
    Complex::new(1.7, -0.6) + cis(FRAME_DEG.to_radians()) * z
}

/// An offset slider-crank by forward kinematics: crank 1 about O2 = origin, coupler 3.2 from
/// the crank pin A to the block pin B on the guide y = 0.4, coupler point
/// P = A + (0.4 + 0.7i)(B − A). Per crank angle: (P, coupler angle, [O2, A, B]) in the frame.
fn slider_crank(crank_deg: &[f64]) -> Vec<Pose> {
    let (e, l) = (0.4, 3.2);
    crank_deg
        .iter()
        .map(|&t| {
            let a = cis(t.to_radians());
            let b = Complex::new(a.re + (l * l - (e - a.im).powi(2)).sqrt(), e);
            let p = a + Complex::new(0.4, 0.7) * (b - a);
            let angle = (b - a).arg().to_degrees() + FRAME_DEG;
            (
                frame(p),
                angle,
                [frame(Complex::new(0.0, 0.0)), frame(a), frame(b)],
            )
        })
        .collect()
}

/// The coupler's body-guidance task through the poses, atlas RP four-bars, no actuator (the
/// crank's pivot is found by the sizing).
fn guidance_problem(poses: &[Pose]) -> Problem {
    let poses: Vec<(Complex, f64)> = poses.iter().map(|q| (q.0, q.1)).collect();
    one_slider::guidance_problem("slider-crank-fk", &poses)
}

/// The slider-crank: the occurrence whose one slider is a synthesised link's joint with the
/// ground.
fn slider_crank_occurrence(problem: &Problem) -> Occurrence {
    one_slider_occurrence(problem, |a, b| (a == 0 || b == 0) && a != 1 && b != 1)
        .expect("the RP atlas has the slider-crank")
}

/// Every branch combination of the occurrence's decomposition with the variables set to the
/// built mechanism's (crank pivot O2, crank rotation at position 1, guide direction): one of
/// them reproduces the mechanism's joints at every position, and the slider node moves with
/// the block pin along one line while the block does not turn.
fn recovers(crank_deg: &[f64], slider_module: Module) {
    let poses = slider_crank(crank_deg);
    let problem = guidance_problem(&poses);
    let occurrence = slider_crank_occurrence(&problem);
    let model = NodeModel::new(&problem, &occurrence);
    let d = decompose(&problem, &occurrence).best.expect("decomposable");
    assert!(d.socs.iter().any(|s| s.choice.module == slider_module));
    let vars = variables_of(&problem, &d);
    let o2 = poses[0].2[0];
    let values: Vec<f64> = vars
        .iter()
        .map(|v| match v.kind {
            VariableKind::PivotX(_) => o2.re,
            VariableKind::PivotY(_) => o2.im,
            VariableKind::Rotation { .. } => (crank_deg[1] - crank_deg[0]).to_radians(),
            VariableKind::Guide(_) => FRAME_DEG.to_radians(),
            VariableKind::Stroke { .. } | VariableKind::PinX(_) | VariableKind::PinY(_) => {
                unreachable!("no linear actuator")
            }
        })
        .collect();
    let initial = InitialState::new(&problem, &occurrence, &model);
    let solver = ChainSolver::new(&occurrence, &model, &d, &vars, &initial, poses.len());
    let counts = solver.branch_counts();
    let mut combos: Vec<Vec<usize>> = vec![Vec::new()];
    for &c in &counts {
        combos = combos
            .into_iter()
            .flat_map(|p| (0..c).map(move |b| [p.clone(), vec![b]].concat()))
            .collect();
    }
    let matches = |track: &dyn Fn(usize) -> Complex, node: &[Complex]| {
        (0..poses.len()).all(|j| (node[j] - track(j)).norm() < 1e-8)
    };
    let slider = model
        .nodes
        .iter()
        .position(|n| n.name.starts_with('P') && n.name != "P" && {
            matches!(n.kind, linksyn_synthesis::nodes::NodeKind::Joint { kind, .. } if kind == JointType::Prismatic)
        })
        .expect("the slider's node");
    let found = combos
        .iter()
        .filter_map(|b| solver.solve(&values, b).ok())
        .find(|m| {
            (0..3).all(|t| {
                m.positions
                    .iter()
                    .any(|node| matches(&|j| poses[j].2[t], node))
            }) && matches(&|j| poses[j].2[2], &m.positions[slider])
        });
    let m = found.unwrap_or_else(|| {
        let tried: Vec<_> = combos.iter().map(|b| solver.solve(&values, b).map(|m| m.positions)).collect();
        panic!(
            "no branch of {counts:?} recovers the slider-crank: {:?} {:?} expected {:?} got {tried:?}",
            d.socs.iter().map(|s| (&s.node_names, s.choice.module)).collect::<Vec<_>>(),
            vars.iter().map(|v| &v.name).collect::<Vec<_>>(),
            poses.iter().map(|p| p.2).collect::<Vec<_>>()
        )
    });
    // The block does not turn; the slider node stays on one line (the built guide).
    let block = occurrence
        .typed_edges()
        .iter()
        .find(|e| e.2 == JointType::Prismatic)
        .map(|e| if e.0 == 0 { e.1 } else { e.0 })
        .unwrap();
    let v = occurrence.vertex(block).unwrap();
    assert!(m.rotations[v].iter().all(|r| r.abs() < 1e-12));
    let guide = cis(FRAME_DEG.to_radians());
    let s = &m.positions[slider];
    assert!(
        s.iter()
            .all(|p| (guide.conj() * (p - s[0])).im.abs() < 1e-9)
    );
    along_the_motion(&problem, &occurrence, d, &m, block);
}

/// Driven by its crank from position 0 through the others (the motion analysis on the
/// position solver with the slider), the mechanism is defect-free, and at every sample the
/// slider's node stays on the guide with the block's pin, the crank and the coupler rigid.
fn along_the_motion(
    problem: &Problem,
    occurrence: &Occurrence,
    d: Decomposition,
    m: &SizedMechanism,
    block: u32,
) {
    let model = NodeModel::new(problem, occurrence);
    let joint = |pair: [u32; 2]| {
        model
            .nodes
            .iter()
            .position(|n| matches!(n.kind, NodeKind::Joint { bodies, .. } if bodies == pair))
            .unwrap()
    };
    let crank = occurrence
        .link_ids
        .iter()
        .copied()
        .find(|&l| l > 1 && l != block)
        .unwrap();
    let (o2, a, pin, slide) = (
        joint([0, crank]),
        joint([1, crank]),
        joint([1, block]),
        joint([0, block]),
    );
    let alternative = Alternative::new(problem, occurrence, model.clone(), d);
    let findings = alternative.drive(m).expect("the motion is analysed");
    assert!(findings.defects.is_empty(), "{:?}", findings.defects);
    let at = |k: usize, i: usize| {
        let p = findings.trajectories.positions[k][i];
        Complex::new(p[0], p[1])
    };
    let samples = findings.trajectories.input_deg.len();
    assert!(samples > 10, "{samples}");
    let guide = cis(FRAME_DEG.to_radians());
    for i in 0..samples {
        assert!(
            (guide.conj() * (at(slide, i) - at(slide, 0))).im.abs() < 1e-8,
            "sample {i}"
        );
        assert!((at(slide, i) - at(pin, i)).norm() < 1e-8);
        assert!(((at(a, i) - at(o2, i)).norm() - 1.0).abs() < 1e-8);
        assert!(((at(pin, i) - at(a, i)).norm() - 3.2).abs() < 1e-8);
    }
}

#[test]
fn a_slider_crank_guidance_task_is_recovered_exactly() {
    recovers(&[20.0, 55.0, 90.0], Module::SliderChosenGuide);
    recovers(&[20.0, 55.0, 90.0, 130.0], Module::SliderPoint);
    recovers(&[20.0, 55.0, 90.0, 130.0, 170.0], Module::SliderPoint);
}

/// `[sizing.bounds]` takes a slider's guide variable by its name, `gamma<block>` (radians),
/// when the atlas admits sliders; without sliders the name is a typo, refused.
#[test]
fn the_guide_direction_takes_bounds_by_name() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/slider-crank.toml"
    ))
    .unwrap()
        + "\n[sizing.bounds]\n\"gamma4\" = [-0.1, 0.2]\n";
    let problem = parse(&text, "slider-crank-bounds.toml").unwrap().0;
    let all = occurrences(&problem);
    let bounded: Vec<_> = all
        .iter()
        .filter_map(|o| Alternative::decompose(&problem, o).ok())
        .flat_map(|a| a.variables.clone())
        .filter(|v| v.name == "gamma4")
        .collect();
    // The slider-crank's guide on block 4, and the inverted slider-crank's guide on link 4
    // (the link pinned to the ground that guides the coupler).
    assert_eq!(bounded.len(), 2);
    assert!(bounded.iter().all(|v| (v.lower, v.upper) == (-0.1, 0.2)));
    let revolute = text.replace("RigidOneDofRP\"", "RigidOneDofR\"");
    let e = parse(&revolute, "slider-crank-r.toml").unwrap_err();
    assert!(e.to_string().contains("gamma4"), "{e}");
}
