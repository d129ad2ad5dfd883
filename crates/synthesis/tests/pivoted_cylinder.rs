//! Issue 16: the pivoted cylinder (a linear actuator whose barrel pivots on the ground at a
//! trunnion G, its rod pinned at C to the link it pushes). A flap hinged at a prescribed
//! ground pivot H, its poses built by forward kinematics as the task, pushed by a cylinder
//! from a prescribed trunnion to a prescribed rod end on the flap: decomposed with no
//! variable, one branch recovers every joint at every position, the strokes are
//! |C_j − G| − |C_0 − G| (independent of the code: from the built points); driven by them it
//! is defect-free, the flap turns on its hinge, S stays at C on the barrel's axis through G,
//! and the smallest transmission angle at C is the closed form, the angle between C → G and
//! C → H, at every sample.

use linksyn_kinematics::{Complex, cis};
use linksyn_synthesis::alternative::Alternative;
use linksyn_synthesis::decomposition::decompose;
use linksyn_synthesis::nodes::NodeModel;
use linksyn_synthesis::number_synthesis::{SearchSettings, search};
use linksyn_synthesis::problem::check_sizable;
use linksyn_synthesis::{InitialGraph, Problem, parse};

const H: Complex = Complex::new(2.0, 0.5);
const N1: Complex = Complex::new(2.9, 0.35);
const C0: Complex = Complex::new(1.95, -0.1);
/// Roughly along the tangent of C's circle about H at mid-travel: the angle at C stays
/// near 90°.
const G: Complex = Complex::new(2.7, -0.45);

/// The flap's turns at three, four and five positions (degrees).
const TURNS: [&[f64]; 3] = [
    &[0.0, -20.0, -45.0],
    &[0.0, -15.0, -30.0, -45.0],
    &[0.0, -10.0, -22.0, -34.0, -45.0],
];

/// A point of the flap at every position.
fn on_flap(p: Complex, turns: &[f64]) -> Vec<Complex> {
    turns
        .iter()
        .map(|t| H + (p - H) * cis(t.to_radians()))
        .collect()
}

/// The flap guided through its poses on its hinge E4, pushed by the cylinder: barrel 2 on
/// the trunnion E5, rod 3 sliding in it (E6, the input, at the rod end), rod end E7 on the
/// flap.
fn problem(turns: &[f64], extra: &str) -> String {
    let n1 = on_flap(N1, turns);
    let list = |f: &dyn Fn(usize) -> String| (0..turns.len()).map(f).collect::<Vec<_>>().join(", ");
    format!(
        "[problem]\nname = \"cylinder\"\nprecision_positions = {n}\n\n\
         [[bodies]]\nid = 0\nname = \"ground\"\nrole = \"ground\"\n\n\
         [[bodies]]\nid = 1\nname = \"flap\"\nrole = \"guided\"\nnode = \"N1\"\n\
         reference = [{:?}, {:?}]\ndisplacements = [{}]\nrotations_deg = [{}]\nd_min = 1\n\n\
         [[bodies]]\nid = 2\nname = \"barrel\"\nrole = \"part\"\n\n\
         [[bodies]]\nid = 3\nname = \"rod\"\nrole = \"actuator\"\n{extra}\n\
         [[joints]]\nid = 4\nkind = \"revolute\"\nbodies = [0, 1]\nlocation = [{:?}, {:?}]\n\n\
         [[joints]]\nid = 5\nkind = \"revolute\"\nbodies = [0, 2]\nlocation = [{:?}, {:?}]\n\n\
         [[joints]]\nid = 6\nkind = \"prismatic\"\nbodies = [2, 3]\nlocation = [{:?}, {:?}]\ninput = true\n\n\
         [[joints]]\nid = 7\nkind = \"revolute\"\nbodies = [3, 1]\nlocation = [{:?}, {:?}]\n\n\
         [atlas]\nname = \"RigidOneDofRP\"\nmax_links = 4\n",
        n1[0].re,
        n1[0].im,
        list(&|j| format!("[{:?}, {:?}]", n1[j].re - n1[0].re, n1[j].im - n1[0].im)),
        list(&|j| format!("{:?}", turns[j])),
        H.re,
        H.im,
        G.re,
        G.im,
        C0.re,
        C0.im,
        C0.re,
        C0.im,
        n = turns.len(),
    )
}

fn parsed(text: &str) -> Problem {
    parse(text, "cylinder.toml")
        .unwrap_or_else(|e| panic!("{e}\n{text}"))
        .0
}

/// The folded angle at `c` between the lines to `a` and `b` (radians).
fn folded(c: Complex, a: Complex, b: Complex) -> f64 {
    let psi = ((b - c) / (a - c)).arg().abs();
    psi.min(std::f64::consts::PI - psi)
}

#[test]
fn a_flap_pushed_by_a_pivoted_cylinder_is_recovered_and_driven() {
    for turns in TURNS {
        let n = turns.len();
        let problem = parsed(&problem(turns, ""));
        check_sizable(&problem, "cylinder.toml").expect("a pivoted cylinder is sizable");
        let occurrences = search(
            &InitialGraph::new(&problem),
            &SearchSettings::from_problem(&problem),
        )
        .unwrap()
        .occurrences;
        assert_eq!(occurrences.len(), 1, "the four links are all prescribed");
        let occurrence = occurrences[0].clone();
        let model = NodeModel::new(&problem, &occurrence);
        let d = decompose(&problem, &occurrence).best.expect("decomposable");
        let alternative = Alternative::new(&problem, &occurrence, model, d);
        assert!(
            alternative.variable_names().is_empty(),
            "the cylinder adds no variable: {:?}",
            alternative.variable_names()
        );
        let m = alternative
            .solve(&[], &vec![0; alternative.branch_counts().len()])
            .expect("solved");
        let model = &alternative.model;
        let c = on_flap(C0, turns);
        let built = [
            ("N1", on_flap(N1, turns)),
            ("E4", vec![H; n]),
            ("E5", vec![G; n]),
            ("E6", c.clone()),
            ("E7", c.clone()),
        ];
        for (name, track) in &built {
            let k = model.index(name).unwrap();
            for (j, p) in track.iter().enumerate() {
                assert!((m.positions[k][j] - p).norm() < 1e-12, "{name} at {j}");
            }
        }
        // Barrel and rod turn with the axis G → C.
        for body in [2, 3] {
            let v = occurrence.vertex(body).unwrap();
            for (j, cj) in c.iter().enumerate() {
                let axis = ((cj - G) / (C0 - G)).arg();
                assert!(
                    (m.rotations[v][j] - axis).abs() < 1e-12,
                    "body {body} at {j}"
                );
            }
        }
        // Driven by its strokes.
        let linkage = alternative.linkage.as_ref().expect("a linkage");
        let s = linkage.input_slider().expect("driven at the cylinder");
        assert_eq!(s.guide, occurrence.vertex(2).unwrap(), "the barrel guides");
        assert_eq!(s.block, occurrence.vertex(3).unwrap(), "the rod slides");
        let f = alternative.drive(&m).expect("analysed");
        assert!(f.defects.is_empty(), "{:?}", f.defects);
        assert!(f.input_is_stroke);
        for (j, cj) in c.iter().enumerate() {
            let stroke = (cj - G).norm() - (C0 - G).norm();
            assert!(
                (f.input_angles[j] - stroke).abs() < 1e-9,
                "stroke {} for {stroke} at {j}",
                f.input_angles[j]
            );
        }
        let t = &f.trajectories;
        let at = |name: &str, i: usize| {
            let p = t.positions[model.index(name).unwrap()][i];
            Complex::new(p[0], p[1])
        };
        let samples = t.input_strokes.len();
        assert!(samples >= 5, "{samples}");
        let mut closed_form = f64::INFINITY;
        for i in 0..samples {
            let (ci, si) = (at("E7", i), at("E6", i));
            // The flap turns on its hinge, rigid.
            assert!(((at("N1", i) - H).norm() - (N1 - H).norm()).abs() < 1e-8);
            assert!(((ci - H).norm() - (C0 - H).norm()).abs() < 1e-8);
            assert!(((at("N1", i) - ci).norm() - (N1 - C0).norm()).abs() < 1e-8);
            assert!((at("E4", i) - H).norm() < 1e-12 && (at("E5", i) - G).norm() < 1e-12);
            // S at C, on the barrel's axis through G, its stroke the sample's.
            assert!((si - ci).norm() < 1e-8, "S off C at {i}");
            let stroke = (si - G).norm() - (C0 - G).norm();
            assert!((stroke - t.input_strokes[i]).abs() < 1e-8, "stroke at {i}");
            closed_form = closed_form.min(folded(ci, G, H));
        }
        // The flap passes through every pose.
        for (j, p) in on_flap(N1, turns).iter().enumerate() {
            assert!(
                (0..samples).any(|i| (at("N1", i) - p).norm() < 1e-7),
                "pose {j} not reached"
            );
        }
        // The one counted angle is at C, between C → G and C → H.
        let smallest = f.min_transmission_deg.expect("the angle at C is counted");
        assert!(
            (smallest - closed_form.to_degrees()).abs() < 1e-7,
            "{smallest} for {}",
            closed_form.to_degrees()
        );
        let (_, node) = f.min_transmission_at.unwrap();
        assert_eq!(model.nodes[node].name, "E7");
    }
}

/// The error of parsing `text`, or of `check_sizable` when it parses.
fn error_of(text: &str) -> linksyn_synthesis::problem::ProblemError {
    match parse(text, "cylinder.toml") {
        Err(e) => e,
        Ok((p, _)) => check_sizable(&p, "cylinder.toml").expect_err("refused"),
    }
}

/// The pivoted cylinder's fields: no `direction_deg` (the axis runs from the trunnion), no
/// `strokes` (they follow the rod end), no rotations for barrel or rod, the rod end at the
/// cylinder's location, the rod end apart from the trunnion; a prismatic input between
/// moving bodies that is no pivoted cylinder refused by `check_sizable` with the reason, each
/// naming the file's field; a rod end the synthesis adds leaves the occurrence not
/// decomposable with the reason.
#[test]
fn the_pivoted_cylinder_fields_are_checked() {
    use linksyn_synthesis::problem::ErrorKind;
    let turns = TURNS[0];
    let base = problem(turns, "");
    let slider = "input = true\n";
    let cases: Vec<(String, ErrorKind, &str, &str)> = vec![
        (
            base.replace(slider, "input = true\ndirection_deg = 30.0\n"),
            ErrorKind::Contradiction,
            "joints[2].direction_deg",
            "its axis runs from the trunnion",
        ),
        (
            base.replace(slider, "input = true\nstrokes = [0.0, 0.1, 0.2]\n"),
            ErrorKind::Unsupported,
            "joints[2].strokes",
            "follow the rod end",
        ),
        (
            problem(turns, "rotations_deg = [0.0, 10.0, 20.0]\n"),
            ErrorKind::Contradiction,
            "bodies[3].rotations_deg",
            "the rod of the pivoted cylinder",
        ),
        (
            base.replace(
                "bodies = [3, 1]\nlocation = [1.95, -0.1]",
                "bodies = [3, 1]\nlocation = [1.9, -0.1]",
            ),
            ErrorKind::Contradiction,
            "joints[3].location",
            "sits at the cylinder's location",
        ),
        (
            base.replace(
                "bodies = [0, 2]\nlocation = [2.7, -0.45]",
                "bodies = [0, 2]\nlocation = [1.95, -0.1]",
            ),
            ErrorKind::Contradiction,
            "joints[2].location",
            "rod end is at its trunnion",
        ),
        (
            // No trunnion: the barrel is pinned to the flap instead.
            base.replace("bodies = [0, 2]\nlocation", "bodies = [1, 2]\nlocation"),
            ErrorKind::Unsupported,
            "joints[2].kind",
            "neither of its bodies has a prescribed revolute joint to the ground",
        ),
        (
            base.replace("role = \"part\"", "role = \"guided\"\nnode = \"B\"\nreference = [0.0, 0.0]\ndisplacements = [[0.0, 0.0], [0.1, 0.0], [0.2, 0.0]]\nd_min = 1"),
            ErrorKind::Unsupported,
            "joints[2].kind",
            "neither of role \"actuator\" nor \"part\"",
        ),
        (
            // A prescribed track besides the cylinder.
            base.replace(
                "[atlas]",
                "[[bodies]]\nid = 8\nname = \"carriage\"\nrole = \"part\"\n\n\
                 [[joints]]\nid = 9\nkind = \"prismatic\"\nbodies = [0, 8]\nlocation = [1.0, -1.0]\n\n[atlas]",
            )
            .replace("max_links = 4", "max_links = 6"),
            ErrorKind::Unsupported,
            "joints[2].kind",
            "the problem's one prescribed prismatic joint",
        ),
    ];
    for (text, kind, field, says) in cases {
        assert_ne!(text, base, "{field}: the edit applies");
        let e = error_of(&text);
        assert_eq!((e.kind, e.field.as_str()), (kind, field), "{e}");
        assert!(e.message.contains(says), "{field}: {e}");
    }
    // A rod end the synthesis adds (no prescribed pin on the rod): not decomposable.
    let open = base.replace(
        "[[joints]]\nid = 7\nkind = \"revolute\"\nbodies = [3, 1]\nlocation = [1.95, -0.1]\n",
        "",
    );
    assert_ne!(open, base);
    let p = parsed(&open);
    check_sizable(&p, "cylinder.toml").expect("the problem is a pivoted cylinder");
    let occurrences = search(&InitialGraph::new(&p), &SearchSettings::from_problem(&p))
        .unwrap()
        .occurrences;
    assert!(!occurrences.is_empty());
    for o in &occurrences {
        let reason = decompose(&p, o).reason.expect("not decomposable");
        assert!(reason.contains("the pivoted cylinder E6"), "{reason}");
    }
}
