//! Issue 16: the linear actuator (a prescribed prismatic input joint of the ground, the
//! input a stroke). Mechanisms built by forward kinematics, their poses as the task, are
//! recovered exactly by the decomposition and the chain solver with the variables set to
//! the built values (at three positions the strokes, at four and five the rod's pin; and
//! the guide direction): every joint at every position, the block not turning, its node on
//! the guide, the strokes the pin's travel; and driven by their strokes they keep every
//! link rigid and the block on its guide at every sample.

use linksyn_kinematics::{Complex, cis};
use linksyn_synthesis::alternative::Alternative;
use linksyn_synthesis::chain_solver::SizedMechanism;
use linksyn_synthesis::decomposition::{Decomposition, Module, VariableKind, decompose};
use linksyn_synthesis::nodes::NodeModel;
use linksyn_synthesis::number_synthesis::{Occurrence, SearchSettings, search};
use linksyn_synthesis::{InitialGraph, Problem, parse};
use linksyn_topology::JointType;

/// A mechanism built by forward kinematics: per precision position, every named node's
/// position; per body id, its rotation; the strokes; the guide.
struct Built {
    nodes: Vec<(String, Vec<Complex>)>,
    rotations: Vec<(u32, Vec<f64>)>,
    strokes: Vec<f64>,
    origin: Complex,
    guide_deg: f64,
}

impl Built {
    fn node(&self, name: &str) -> &[Complex] {
        &self.nodes.iter().find(|(n, _)| *n == name).unwrap().1
    }

    /// The number of precision positions.
    fn positions(&self) -> usize {
        self.strokes.len()
    }
}

/// The flap's turns at three, four and five positions (degrees).
const FLAP_TURNS: [&[f64]; 3] = [
    &[0.0, -20.0, -45.0],
    &[0.0, -15.0, -30.0, -45.0],
    &[0.0, -10.0, -22.0, -34.0, -45.0],
];

/// The stroke s along `u` from `origin` at which the pin is `l` from `a`, on the branch of
/// the root 0 at the reference (`sign`).
fn stroke(origin: Complex, u: Complex, a: Complex, l: f64, sign: f64) -> f64 {
    let b = (u.conj() * (origin - a)).re;
    let c = (origin - a).norm_sqr() - l * l;
    -b + sign * (b * b - c).sqrt()
}

/// A plain flap on its hinge H, driven by a carriage on a fixed straight track (a ball-screw
/// actuator) through a push rod from the carriage's pin C to the flap's pin A: the flap
/// turns through `turns_deg`; the track runs at `GUIDE_DEG` through S_0.
const GUIDE_DEG: f64 = 8.0;
fn hinged_flap(turns_deg: &[f64]) -> Built {
    let h = Complex::new(2.0, 0.5);
    let n1 = h + Complex::new(0.9, -0.15);
    let a0 = h + Complex::new(-0.05, -0.6);
    let origin = h + Complex::new(-0.9, -0.75);
    let u = cis(GUIDE_DEG.to_radians());
    let l = (a0 - origin).norm();
    let sign = (u.conj() * (origin - a0)).re.signum();
    let turns: Vec<f64> = turns_deg.iter().map(|t| t.to_radians()).collect();
    let n = turns.len();
    let at = |p: Complex| {
        turns
            .iter()
            .map(|&t| h + (p - h) * cis(t))
            .collect::<Vec<_>>()
    };
    let a = at(a0);
    let strokes: Vec<f64> = a.iter().map(|&aj| stroke(origin, u, aj, l, sign)).collect();
    let c: Vec<Complex> = strokes.iter().map(|&s| origin + u * s).collect();
    Built {
        nodes: vec![
            ("N1".into(), at(n1)),
            ("E4".into(), vec![h; n]),
            ("J1_5".into(), a),
            ("J2_5".into(), c.clone()),
            ("E3".into(), c),
        ],
        rotations: vec![(1, turns.to_vec())],
        strokes,
        origin,
        guide_deg: GUIDE_DEG,
    }
}

/// The guidance task of body 1 (node N1, the built rotations of body 1) through the built
/// poses, driven by the linear actuator E3 of block 2 (its direction given or not), with
/// `more` (further joints, d_min) over the RP atlas of `max_links` links.
fn task(b: &Built, direction: bool, more: &str, max_links: usize) -> Problem {
    task_with(b, direction, false, more, max_links)
}

/// [`task`], the built strokes prescribed (`strokes`) when `strokes`.
fn task_with(b: &Built, direction: bool, strokes: bool, more: &str, max_links: usize) -> Problem {
    let text = task_text(b, direction, strokes, more, max_links);
    parse(&text, "actuated.toml")
        .unwrap_or_else(|e| panic!("{e}\n{text}"))
        .0
}

/// The text of [`task_with`]'s problem file.
fn task_text(b: &Built, direction: bool, strokes: bool, more: &str, max_links: usize) -> String {
    let n1 = b.node("N1");
    let n = b.positions();
    let turns = &b.rotations.iter().find(|r| r.0 == 1).unwrap().1;
    let list = |f: &dyn Fn(usize) -> String| (0..n).map(f).collect::<Vec<_>>().join(", ");
    format!(
        "[problem]\nname = \"actuated\"\nprecision_positions = {n}\n\n\
         [[bodies]]\nid = 0\nname = \"ground\"\nrole = \"ground\"\n\n\
         [[bodies]]\nid = 1\nname = \"guided\"\nrole = \"guided\"\nnode = \"N1\"\n\
         reference = [{:?}, {:?}]\ndisplacements = [{}]\nrotations_deg = [{}]\n{more}\n\
         [[bodies]]\nid = 2\nname = \"carriage\"\nrole = \"actuator\"\n\n\
         [[joints]]\nid = 3\nkind = \"prismatic\"\nbodies = [0, 2]\nlocation = [{:?}, {:?}]\n\
         input = true\n{}{}\n\
         [atlas]\nname = \"RigidOneDofRP\"\nmax_links = {max_links}\n",
        n1[0].re,
        n1[0].im,
        list(&|j| format!("[{:?}, {:?}]", n1[j].re - n1[0].re, n1[j].im - n1[0].im)),
        list(&|j| format!("{:?}", turns[j].to_degrees())),
        b.origin.re,
        b.origin.im,
        if direction {
            format!("direction_deg = {:?}\n", b.guide_deg)
        } else {
            String::new()
        },
        if strokes {
            format!("strokes = {:?}\n", b.strokes)
        } else {
            String::new()
        },
    )
}

/// The flap's task: on its hinge E4, over the RP four-links.
fn flap_problem(b: &Built, direction: bool) -> Problem {
    flap_problem_with(b, direction, false)
}

/// [`flap_problem`], the built strokes prescribed when `strokes`.
fn flap_problem_with(b: &Built, direction: bool, strokes: bool) -> Problem {
    let h = b.node("E4")[0];
    let hinge = format!(
        "d_min = 1\n\n[[joints]]\nid = 4\nkind = \"revolute\"\nbodies = [0, 1]\n\
         location = [{:?}, {:?}]\n",
        h.re, h.im
    );
    task_with(b, direction, strokes, &hinge, 4)
}

/// The occurrences whose only prismatic joint is the prescribed actuator.
fn all_revolute_but_the_actuator(problem: &Problem) -> Vec<Occurrence> {
    let occurrences = search(
        &InitialGraph::new(problem),
        &SearchSettings::from_problem(problem),
    )
    .unwrap()
    .occurrences;
    occurrences
        .into_iter()
        .filter(|o| {
            o.typed_edges()
                .iter()
                .filter(|e| e.2 == JointType::Prismatic)
                .count()
                == 1
        })
        .collect()
}

/// The built variables' values, by kind: pivots, pins and rotations from the built nodes
/// and bodies, the guide direction and the strokes.
fn values_of(b: &Built, alternative: &Alternative<'_>) -> Vec<f64> {
    alternative
        .variables
        .iter()
        .map(|v| match &v.kind {
            VariableKind::PivotX(n) | VariableKind::PinX(n) => b.node(n)[0].re,
            VariableKind::PivotY(n) | VariableKind::PinY(n) => b.node(n)[0].im,
            VariableKind::Rotation { link, position } => {
                b.rotations.iter().find(|r| r.0 == *link).unwrap().1[*position]
            }
            VariableKind::Guide(_) => b.guide_deg.to_radians(),
            VariableKind::Stroke { position, .. } => b.strokes[*position],
        })
        .collect()
}

/// Solves every branch combination with the built values; the one that reproduces every
/// built node at every position, checked for the actuator's rules.
fn recovered<'a>(b: &Built, alternative: &Alternative<'a>) -> SizedMechanism {
    let values = values_of(b, alternative);
    let mut combos: Vec<Vec<usize>> = vec![Vec::new()];
    for &c in &alternative.branch_counts() {
        combos = combos
            .into_iter()
            .flat_map(|p| (0..c).map(move |k| [p.clone(), vec![k]].concat()))
            .collect();
    }
    let model = &alternative.model;
    let same = |m: &SizedMechanism| {
        b.nodes.iter().all(|(name, track)| {
            let k = model.index(name).unwrap_or_else(|| panic!("node {name}"));
            (0..b.positions()).all(|j| (m.positions[k][j] - track[j]).norm() < 1e-9)
        })
    };
    let m = combos
        .iter()
        .filter_map(|c| alternative.solve(&values, c).ok())
        .find(same)
        .unwrap_or_else(|| {
            panic!(
                "no branch recovers the mechanism: {:?}",
                combos
                    .iter()
                    .map(|c| alternative.solve(&values, c).map(|m| m.positions))
                    .collect::<Vec<_>>()
            )
        });
    // The block does not turn; its node lies on the guide, the strokes its travel.
    let block = alternative.occurrence.vertex(2).unwrap();
    assert!(m.rotations[block].iter().all(|r| r.abs() < 1e-12));
    let u = cis(b.guide_deg.to_radians());
    let s = &m.positions[model.index("E3").unwrap()];
    for (j, (p, stroke)) in s.iter().zip(&b.strokes).enumerate() {
        let travel = u.conj() * (p - b.origin);
        assert!(travel.im.abs() < 1e-12, "off the guide at {j}");
        // The node itself matches to 1e-9 (the four-bar's dyads at four and five positions
        // are found to about that); on the guide exactly, by construction.
        assert!(
            (travel.re - stroke).abs() < 1e-9,
            "stroke {} for {stroke} at {j}",
            travel.re
        );
    }
    m
}

/// Driven by its strokes, defect-free; at every sample every link keeps its lengths, the
/// block's node stays on the guide with its pin (the last node of `links`), and the input
/// is the node's travel.
fn along_the_motion(
    b: &Built,
    alternative: &Alternative<'_>,
    m: &SizedMechanism,
    links: &[(&str, &str)],
) {
    let linkage = alternative.linkage.as_ref().expect("a linkage");
    assert!(linkage.input_slider().is_some(), "driven at the actuator");
    let findings = alternative.drive(m).expect("the motion is analysed");
    assert!(findings.defects.is_empty(), "{:?}", findings.defects);
    assert!(findings.input_is_stroke);
    for j in 0..b.positions() {
        assert!((findings.input_angles[j] - b.strokes[j]).abs() < 1e-9);
    }
    let t = &findings.trajectories;
    let samples = t.input_strokes.len();
    // Sampled at `motion::stroke_step`: a few samples between positions at the least.
    assert!(samples >= 5 && t.positions[0].len() == samples, "{samples}");
    let model = &alternative.model;
    let at = |name: &str, i: usize| {
        let p = t.positions[model.index(name).unwrap_or_else(|| panic!("{name}"))][i];
        Complex::new(p[0], p[1])
    };
    let u = cis(b.guide_deg.to_radians());
    for i in 0..samples {
        let travel = u.conj() * (at("E3", i) - b.origin);
        assert!(travel.im.abs() < 1e-8, "sample {i} off the guide");
        assert!((travel.re - t.input_strokes[i]).abs() < 1e-8, "sample {i}");
        assert!((at("E3", i) - at(links[links.len() - 1].1, i)).norm() < 1e-8);
        for (p, q) in links {
            let built = (b.node(p)[0] - b.node(q)[0]).norm();
            assert!(
                ((at(p, i) - at(q, i)).norm() - built).abs() < 1e-8,
                "{p}-{q} at {i}"
            );
        }
    }
}

/// The hinged flap recovered by one branch with its built values, then driven by its
/// strokes with its hinge, flap and rod rigid.
fn the_flap_is_recovered_and_driven(b: &Built, alternative: &Alternative<'_>) {
    let m = recovered(b, alternative);
    along_the_motion(
        b,
        alternative,
        &m,
        &[
            ("E4", "J1_5"),
            ("E4", "N1"),
            ("N1", "J1_5"),
            ("J1_5", "J2_5"),
        ],
    );
}

/// Three positions: the strokes are the variables, the rod a dyad with a moving end; four
/// and five: the rod's pin on the flap is, the strokes found by `actuator-rod`.
#[test]
fn a_hinged_flap_driven_by_a_carriage_is_recovered_exactly() {
    for (turns, direction) in FLAP_TURNS.iter().flat_map(|t| [(t, true), (t, false)]) {
        let b = hinged_flap(turns);
        let problem = flap_problem(&b, direction);
        let occurrence = all_revolute_but_the_actuator(&problem).remove(0);
        let model = NodeModel::new(&problem, &occurrence);
        let d = decompose(&problem, &occurrence).best.expect("decomposable");
        assert_eq!(d.socs.len(), 1);
        let (module, mut expected) = if b.positions() == 3 {
            (Module::DyadKnownEnds, vec!["stroke2@1", "stroke2@2"])
        } else {
            (Module::ActuatorRod, vec!["J1_5.x", "J1_5.y"])
        };
        assert_eq!(d.socs[0].choice.module, module);
        if !direction {
            expected.insert(0, "gamma2");
        }
        let alternative = Alternative::new(&problem, &occurrence, model, d);
        assert_eq!(alternative.variable_names(), expected);
        the_flap_is_recovered_and_driven(&b, &alternative);
    }
}

/// Prescribed strokes (a timing) at three positions: no stroke variables (none at all with
/// the direction given), the rod a dyad with a moving end whose ends are now both known;
/// one branch recovers the built flap exactly, and it is driven defect-free. At four and five
/// positions they are refused with the reason (the rod would be over-determined).
#[test]
fn a_hinged_flap_with_prescribed_strokes_is_recovered_exactly() {
    use linksyn_synthesis::problem::check_sizable;
    for direction in [true, false] {
        let b = hinged_flap(FLAP_TURNS[0]);
        let problem = flap_problem_with(&b, direction, true);
        assert!(check_sizable(&problem, "f.toml").is_ok());
        let occurrence = all_revolute_but_the_actuator(&problem).remove(0);
        let model = NodeModel::new(&problem, &occurrence);
        let d = decompose(&problem, &occurrence).best.expect("decomposable");
        assert_eq!(d.socs[0].choice.module, Module::DyadKnownEnds);
        let alternative = Alternative::new(&problem, &occurrence, model, d);
        let expected: &[&str] = if direction { &[] } else { &["gamma2"] };
        assert_eq!(alternative.variable_names(), expected);
        the_flap_is_recovered_and_driven(&b, &alternative);
    }
    for turns in &FLAP_TURNS[1..] {
        let problem = flap_problem_with(&hinged_flap(turns), true, true);
        let e = check_sizable(&problem, "f.toml").expect_err("over-determined");
        assert!(e.message.contains("three precision positions only"), "{e}");
    }
}

/// A four-bar O2-A-B-O4 whose coupler (body 1, guided point N1) is the task, its rocker
/// pushed at D by a carriage's rod from C on a straight track (`GUIDE_DEG` through S_0):
/// per crank angle, every joint by forward kinematics. Ids as the synthesis numbers the
/// links of the occurrence: `crank`, `rocker` (ternary: O4, B, D), `rod`.
fn pushed_rocker(crank: u32, rocker: u32, rod: u32, crank_deg: &[f64]) -> Built {
    let (o2, o4) = (Complex::new(0.0, 0.0), Complex::new(0.6, 0.05));
    let (r2, r4, l3) = (0.35, 0.4, 0.55);
    let thetas: Vec<f64> = crank_deg.iter().map(|t| t.to_radians()).collect();
    let n = thetas.len();
    let four_bar: Vec<(Complex, Complex)> = thetas
        .iter()
        .map(|&t| {
            let a = o2 + cis(t) * r2;
            let d = (o4 - a).norm();
            let along = (l3 * l3 - r4 * r4 + d * d) / (2.0 * d);
            let u = (o4 - a) / d;
            (
                a,
                a + u * along - u * Complex::new(0.0, (l3 * l3 - along * along).sqrt()),
            )
        })
        .collect();
    let turn = |j: usize, p: Complex, q: Complex, f: &dyn Fn(usize) -> (Complex, Complex)| {
        let (pj, qj) = f(j);
        ((qj - pj) / (q - p)).arg()
    };
    let (a0, b0) = four_bar[0];
    let coupler: Vec<f64> = (0..n).map(|j| turn(j, a0, b0, &|j| four_bar[j])).collect();
    let rocker_turn: Vec<f64> = (0..n)
        .map(|j| turn(j, o4, b0, &|j| (o4, four_bar[j].1)))
        .collect();
    let crank_turn: Vec<f64> = thetas.iter().map(|t| t - thetas[0]).collect();
    let n1_0 = a0 + (b0 - a0) * Complex::new(0.5, -0.2);
    let d0 = o4 + (b0 - o4) * cis(0.4) * 0.6;
    let origin = Complex::new(-0.5, -0.45);
    let u = cis(GUIDE_DEG.to_radians());
    let l = (d0 - origin).norm();
    let d: Vec<Complex> = rocker_turn
        .iter()
        .map(|&t| o4 + (d0 - o4) * cis(t))
        .collect();
    let sign = (u.conj() * (origin - d0)).re.signum();
    let strokes: Vec<f64> = d.iter().map(|&dj| stroke(origin, u, dj, l, sign)).collect();
    let c: Vec<Complex> = strokes.iter().map(|&s| origin + u * s).collect();
    let rod_turn: Vec<f64> = (0..n)
        .map(|j| ((d[j] - c[j]) / (d0 - origin)).arg())
        .collect();
    let name = |a: u32, b: u32| format!("J{}_{}", a.min(b), a.max(b));
    Built {
        nodes: vec![
            (
                "N1".into(),
                (0..n)
                    .map(|j| four_bar[j].0 + (n1_0 - a0) * cis(coupler[j]))
                    .collect(),
            ),
            (format!("P{crank}"), vec![o2; n]),
            (format!("P{rocker}"), vec![o4; n]),
            (name(1, crank), four_bar.iter().map(|p| p.0).collect()),
            (name(1, rocker), four_bar.iter().map(|p| p.1).collect()),
            (name(rocker, rod), d),
            (name(2, rod), c.clone()),
            ("E3".into(), c),
        ],
        rotations: vec![
            (1, coupler),
            (crank, crank_turn),
            (rocker, rocker_turn),
            (rod, rod_turn),
        ],
        strokes,
        origin,
        guide_deg: GUIDE_DEG,
    }
}

/// The ids of the crank, the ternary rocker and the rod in an occurrence of the pushed
/// rocker's topology: the rod joins the block 2 and a link joined to the ground and to the
/// coupler 1; the crank is the other link on the ground and the coupler.
fn pushed_rocker_ids(o: &Occurrence) -> Option<(u32, u32, u32)> {
    let rod = *o.neighbours(2).iter().find(|&&l| l != 0)?;
    let rocker = *o.neighbours(rod).iter().find(|&&l| l != 2)?;
    let on = |l: u32, m: u32| o.neighbours(l).contains(&m);
    if !(on(rocker, 0) && on(rocker, 1) && o.neighbours(rocker).len() == 3) {
        return None;
    }
    let crank = *o
        .link_ids
        .iter()
        .find(|&&l| ![0, 1, 2, rod, rocker].contains(&l))?;
    (on(crank, 0) && on(crank, 1)).then_some((crank, rocker, rod))
}

/// The pushed rocker's occurrence in `problem`'s atlas with its crank, rocker and rod ids,
/// the mechanism built with those ids through `crank_deg`, its node model and its best
/// decomposition.
fn pushed_rocker_of(
    problem: &Problem,
    crank_deg: &[f64],
) -> (Occurrence, (u32, u32, u32), Built, NodeModel, Decomposition) {
    let (occurrence, (crank, rocker, rod)) = all_revolute_but_the_actuator(problem)
        .into_iter()
        .find_map(|o| Some((pushed_rocker_ids(&o)?, o)).map(|(ids, o)| (o, ids)))
        .expect("the pushed rocker's topology");
    let b = pushed_rocker(crank, rocker, rod, crank_deg);
    let model = NodeModel::new(problem, &occurrence);
    let d = decompose(problem, &occurrence).best.expect("decomposable");
    (occurrence, (crank, rocker, rod), b, model, d)
}

/// The pushed rocker's crank angles at three, four and five positions (degrees).
const ROCKER_CRANK_DEG: [&[f64]; 3] = [
    &[-100.0, -80.0, -60.0],
    &[-100.0, -85.0, -70.0, -55.0],
    &[-100.0, -88.0, -76.0, -64.0, -52.0],
];

#[test]
fn a_four_bar_whose_rocker_a_carriage_pushes_is_recovered_exactly() {
    for crank_deg in ROCKER_CRANK_DEG {
        a_pushed_rocker_is_recovered(crank_deg);
    }
}

/// The pushed rocker through the crank angles `crank_deg`: the four-bar's dyads to its new
/// pivots, then the rod from the rocker to the carriage's pin.
fn a_pushed_rocker_is_recovered(crank_deg: &[f64]) {
    // The task does not depend on the ids: build once to write it, again with the
    // occurrence's ids to compare.
    let problem = task(&pushed_rocker(4, 5, 6, crank_deg), true, "", 6);
    let (occurrence, (crank, rocker, rod), b, model, d) = pushed_rocker_of(&problem, crank_deg);
    let actuator_soc = d.actuator_soc.expect("the actuator's SOC");
    let j = |a: u32, c: u32| format!("J{}_{}", a.min(c), a.max(c));
    let names = d.socs[actuator_soc].node_names.clone();
    let variables: Vec<String> = if b.positions() == 3 {
        assert_eq!(d.socs[actuator_soc].choice.module, Module::DyadKnownEnds);
        vec!["stroke2@1".into(), "stroke2@2".into()]
    } else {
        // From the rocker through the rod's pin D on it (chosen) to the carriage's pin.
        assert_eq!(d.socs[actuator_soc].choice.module, Module::ActuatorRod);
        assert_eq!(names[1..], [j(rocker, rod), j(2, rod)], "{names:?}");
        let pin = j(rocker, rod);
        vec![format!("{pin}.x"), format!("{pin}.y")]
    };
    let alternative = Alternative::new(&problem, &occurrence, model, d);
    let names = alternative.variable_names();
    assert!(variables.iter().all(|v| names.contains(v)), "{names:?}");
    assert!(!names.iter().any(|n| n.starts_with("gamma")), "{names:?}");
    let m = recovered(&b, &alternative);
    let (pc, pr) = (format!("P{crank}"), format!("P{rocker}"));
    let (a, bb, dd, cc) = (j(1, crank), j(1, rocker), j(rocker, rod), j(2, rod));
    along_the_motion(
        &b,
        &alternative,
        &m,
        &[
            (pc.as_str(), a.as_str()),
            (a.as_str(), bb.as_str()),
            ("N1", a.as_str()),
            ("N1", bb.as_str()),
            (pr.as_str(), bb.as_str()),
            (pr.as_str(), dd.as_str()),
            (bb.as_str(), dd.as_str()),
            (dd.as_str(), cc.as_str()),
        ],
    );
}

/// The refusal is lifted for exactly the supported shape: the linear actuator is sizable
/// at three, four and five positions; a prescribed track or a second input are refused
/// with the field and why.
#[test]
fn only_the_supported_linear_actuator_is_sizable() {
    use linksyn_synthesis::problem::{check_sizable, unsized_joint};
    for turns in FLAP_TURNS {
        let problem = flap_problem(&hinged_flap(turns), true);
        assert!(check_sizable(&problem, "f.toml").is_ok());
        assert_eq!(unsized_joint(&problem), None);
        // The actuator's prismatic joint is no pivot to put on a centre-point curve.
        let pivots = linksyn_synthesis::pivot_curve::prescribed_pivot_reports(&problem);
        assert!(pivots.iter().all(|r| r.joint != "E3"), "{:?}", pivots.len());
    }
    let problem = flap_problem(&hinged_flap(FLAP_TURNS[0]), true);
    let (e3, e4) = if problem.joints[0].name == "E3" {
        (0, 1)
    } else {
        (1, 0)
    };
    let refused = |edit: &dyn Fn(&mut Problem), why: &str| {
        let mut p = problem.clone();
        edit(&mut p);
        let e = check_sizable(&p, "f.toml").expect_err(why);
        assert_eq!(e.field, format!("joints[{e3}].kind"), "{e}");
        assert!(e.message.contains(why), "{e}");
        assert!(unsized_joint(&p).is_some_and(|r| r.contains(why)));
    };
    refused(&|p| p.joints[e3].is_input = false, "prescribed track");
    refused(
        &|p| {
            p.atlas.dof = 2;
            p.joints[e4].is_input = true;
        },
        "one input",
    );
}

/// Issue 16: a prescribed track (a prismatic joint of the ground that is no input, its
/// carriage a body of role "part"): the pushed rocker's carriage is moved by the mechanism,
/// driven at a crank. At three, four and five positions the rod's pin on the rocker is chosen
/// and the strokes found (`actuator-rod`); one branch recovers every joint at every position
/// with the built strokes; driven, the mechanism is defect-free with the carriage on its
/// track and every link rigid at every sample.
#[test]
fn a_carriage_on_a_prescribed_track_is_recovered_exactly() {
    use linksyn_synthesis::problem::check_sizable;
    for crank_deg in ROCKER_CRANK_DEG {
        let text = task_text(&pushed_rocker(4, 5, 6, crank_deg), true, false, "", 6)
            .replace("role = \"actuator\"", "role = \"part\"")
            .replace("input = true\n", "");
        let problem = parse(&text, "track.toml").unwrap().0;
        assert!(problem.linear_actuator().is_none() && problem.prescribed_track().is_some());
        assert!(check_sizable(&problem, "track.toml").is_ok());
        let (occurrence, (_, rocker, rod), b, model, d) = pushed_rocker_of(&problem, crank_deg);
        let soc = &d.socs[d.actuator_soc.expect("the track's SOC")];
        assert_eq!(soc.choice.module, Module::ActuatorRod);
        let j = |a: u32, c: u32| format!("J{}_{}", a.min(c), a.max(c));
        assert_eq!(soc.node_names[1..], [j(rocker, rod), j(2, rod)]);
        let alternative = Alternative::new(&problem, &occurrence, model, d);
        let names = alternative.variable_names();
        assert!(!names.iter().any(|n| n.starts_with("stroke")), "{names:?}");
        let m = recovered(&b, &alternative);
        let linkage = alternative.linkage.as_ref().expect("a linkage");
        assert!(linkage.input_slider().is_none(), "driven at a crank");
        let findings = alternative.drive(&m).expect("the motion is analysed");
        assert!(findings.defects.is_empty(), "{:?}", findings.defects);
        let t = &findings.trajectories;
        let at = |name: &str, i: usize| {
            let p = t.positions[alternative.model.index(name).unwrap()][i];
            Complex::new(p[0], p[1])
        };
        let u = cis(b.guide_deg.to_radians());
        let (pr, dd, cc) = (format!("P{rocker}"), j(rocker, rod), j(2, rod));
        let samples = t.positions[0].len();
        assert!(samples >= 5, "{samples}");
        for i in 0..samples {
            assert!((u.conj() * (at("E3", i) - b.origin)).im.abs() < 1e-8, "{i}");
            assert!((at("E3", i) - at(&cc, i)).norm() < 1e-8);
            for (p, q) in [(&pr, &dd), (&dd, &cc)] {
                let built = (b.node(p)[0] - b.node(q)[0]).norm();
                assert!(
                    ((at(p, i) - at(q, i)).norm() - built).abs() < 1e-8,
                    "{p}-{q}"
                );
            }
        }
    }
}
