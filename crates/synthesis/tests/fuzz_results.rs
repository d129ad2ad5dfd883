//! The results reader never panics and never lets a broken solution through (issue 14):
//! random damage to a real results file (removed fields, shortened or emptied lists, renamed
//! nodes and bodies, other numbers, a wrong schema) is either refused by
//! `results::read` with a message, or gives a file whose every solution can be turned into a
//! motion input and driven without a panic.
//!
//! The seed files are a four-bar results.json as `linksyn synth` wrote it
//! (`fixtures/fourbar-results.json`, a fixed copy: also a check that older files stay
//! readable) and the slider-crank alternative of `examples/slider-crank.toml`
//! (`fixtures/slider-crank-results.json`, its trajectories thinned to every fourth sample):
//! a prismatic joint with its block, guide, direction and block length, and a watched angle
//! against the guide's normal (issue 16).

use linksyn_synthesis::motion::analyse_input;
use linksyn_synthesis::readback::motion_input;
use linksyn_synthesis::results::read;
use proptest::prelude::*;
use serde_json::Value;

const SEED: &str = include_str!("fixtures/fourbar-results.json");
const SLIDER_SEED: &str = include_str!("fixtures/slider-crank-results.json");

fn seed() -> Value {
    serde_json::from_str(SEED).unwrap()
}

/// Every path (as indices into objects' keys and arrays) of `v`, depth first.
fn paths(v: &Value, at: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    out.push(at.clone());
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                at.push(k.clone());
                paths(x, at, out);
                at.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate().take(4) {
                at.push(i.to_string());
                paths(x, at, out);
                at.pop();
            }
        }
        _ => {}
    }
}

fn get_mut<'a>(v: &'a mut Value, path: &[String]) -> Option<&'a mut Value> {
    let mut cur = v;
    for p in path {
        cur = match cur {
            Value::Object(m) => m.get_mut(p)?,
            Value::Array(a) => a.get_mut(p.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    Some(cur)
}

/// One damage at a path.
#[derive(Clone, Debug)]
enum Damage {
    Remove,
    Empty,
    Truncate,
    Number(f64),
    Text(String),
}

fn damage() -> impl Strategy<Value = Damage> {
    prop_oneof![
        Just(Damage::Remove),
        Just(Damage::Empty),
        Just(Damage::Truncate),
        prop_oneof![
            Just(f64::MAX),
            Just(-1.0),
            Just(0.0),
            Just(1e300),
            Just(7.0)
        ]
        .prop_map(Damage::Number),
        prop_oneof![
            Just("X9".to_string()),
            Just("ground".into()),
            Just("".into()),
            Just("linksyn.results/2".into())
        ]
        .prop_map(Damage::Text),
    ]
}

fn apply(v: &mut Value, path: &[String], d: &Damage) {
    if let Damage::Remove = d
        && let Some((last, parent)) = path.split_last()
    {
        match get_mut(v, parent) {
            Some(Value::Object(m)) => {
                m.remove(last);
            }
            Some(Value::Array(a)) => {
                if let Ok(i) = last.parse::<usize>()
                    && i < a.len()
                {
                    a.remove(i);
                }
            }
            _ => {}
        }
        return;
    }
    let Some(x) = get_mut(v, path) else { return };
    match d {
        Damage::Empty => match x {
            Value::Array(a) => a.clear(),
            Value::Object(m) => m.clear(),
            Value::String(s) => s.clear(),
            _ => *x = Value::Null,
        },
        Damage::Truncate => {
            if let Value::Array(a) = x {
                a.truncate(a.len() / 2);
            }
        }
        Damage::Number(f) => *x = serde_json::json!(f),
        Damage::Text(t) => *x = Value::String(t.clone()),
        Damage::Remove => {}
    }
}

/// Every solution of a file that was read can be driven without a panic.
fn drive_all(text: &str) {
    if let Ok(results) = read(text) {
        for alt in &results.alternatives {
            for sol in &alt.solutions {
                if let Ok(input) = motion_input(alt, sol, None, 15f64.to_radians()) {
                    let _ = analyse_input(&input);
                }
            }
        }
    }
}

#[test]
fn the_seed_file_is_read_and_driven() {
    let r = read(SEED).unwrap();
    let alt = &r.alternatives[0];
    let input = motion_input(alt, &alt.solutions[0], None, 15f64.to_radians()).unwrap();
    assert!(analyse_input(&input).is_some());
}

#[test]
fn the_cases_of_the_issue_are_refused_with_a_reason() {
    type Edit = Box<dyn Fn(&mut Value)>;
    let cases: Vec<(&str, Edit)> = vec![
        (
            "positions, expected 3",
            Box::new(|v| {
                v["alternatives"][0]["solutions"][0]["nodes"][0]["positions"]
                    .as_array_mut()
                    .unwrap()
                    .pop();
            }),
        ),
        (
            "the input has 0 angles",
            Box::new(|v| {
                v["alternatives"][0]["solutions"][0]["input"]["angles_deg"] = serde_json::json!([]);
            }),
        ),
        (
            "has 0 positions",
            Box::new(|v| {
                v["alternatives"][0]["solutions"][0]["nodes"][1]["positions"] =
                    serde_json::json!([]);
            }),
        ),
        (
            "schema",
            Box::new(|v| v["schema"] = serde_json::json!("linksyn.results/2")),
        ),
        (
            "not a linksyn results file",
            Box::new(|v| *v = serde_json::json!({"type": "FeatureCollection"})),
        ),
        (
            "which is not in the nodes",
            Box::new(|v| {
                v["alternatives"][0]["solutions"][0]["nodes"]
                    .as_array_mut()
                    .unwrap()
                    .remove(0);
            }),
        ),
        (
            "ground bodies",
            Box::new(|v| {
                v["alternatives"][0]["solutions"][0]["bodies"][0]["role"] =
                    serde_json::json!("synthesized");
            }),
        ),
        (
            "which is not in the bodies",
            Box::new(|v| {
                v["alternatives"][0]["solutions"][0]["joints"][0]["bodies"] =
                    serde_json::json!([0, 77]);
            }),
        ),
        (
            "named twice",
            Box::new(|v| {
                let n = v["alternatives"][0]["solutions"][0]["nodes"][0]["name"].clone();
                v["alternatives"][0]["solutions"][0]["nodes"][1]["name"] = n;
            }),
        ),
    ];
    for (why, edit) in cases {
        let mut v = seed();
        edit(&mut v);
        let e = read(&serde_json::to_string(&v).unwrap()).expect_err(why);
        assert!(e.to_string().contains(why), "{why}: {e}");
        assert!(!e.to_string().contains('\n'), "one line: {e}");
    }
}

/// The slider-crank read back from its file alone drives as the file says: defect-free,
/// the same smallest transmission angle (at the block's pin, against the guide's normal),
/// its slider node on the guide at every sample.
#[test]
fn the_slider_seed_is_read_and_driven_as_its_file_says() {
    let r = read(SLIDER_SEED).unwrap();
    let alt = &r.alternatives[0];
    let sol = &alt.solutions[0];
    let input = motion_input(alt, sol, None, 15f64.to_radians()).unwrap();
    assert_eq!(input.linkage.sliders.len(), 1);
    let findings = analyse_input(&input).unwrap();
    assert!(findings.defects.is_empty(), "{:?}", findings.defects);
    let (file, again) = (
        sol.min_transmission_deg.unwrap(),
        findings.min_transmission_deg.unwrap(),
    );
    assert!((file - again).abs() < 1e-9, "{file} {again}");
    let slider = &input.linkage.sliders[0];
    let track = &findings.trajectories.positions[slider.node];
    let u = slider.direction;
    for p in track {
        let d = [p[0] - track[0][0], p[1] - track[0][1]];
        assert!((u.re * d[1] - u.im * d[0]).abs() < 1e-9);
    }
}

#[test]
fn damaged_sliders_are_refused_with_a_reason() {
    type Edit = Box<dyn Fn(&mut Value)>;
    fn joint(v: &mut Value) -> &mut Value {
        v["alternatives"][0]["solutions"][0]["joints"]
            .as_array_mut()
            .unwrap()
            .iter_mut()
            .find(|j| j["kind"] == "prismatic")
            .unwrap()
    }
    let edit = |f: fn(&mut Value)| -> Edit { Box::new(move |v: &mut Value| f(joint(v))) };
    let cases: Vec<(&str, Edit)> = vec![
        (
            "lacks its block, guide or direction",
            edit(|j| {
                j.as_object_mut().unwrap().remove("direction");
            }),
        ),
        (
            "are not its bodies",
            edit(|j| j["block"] = serde_json::json!(2)),
        ),
        (
            "is not a unit vector",
            edit(|j| j["direction"] = serde_json::json!([1.0, 1.0])),
        ),
        (
            "off its guide line at position 2",
            Box::new(|v: &mut Value| {
                let s = &mut v["alternatives"][0]["solutions"][0];
                let k = node_index(s, "P4");
                let y = s["nodes"][k]["positions"][2][1].as_f64().unwrap();
                s["nodes"][k]["positions"][2][1] = serde_json::json!(y + 1e-3);
            }),
        ),
    ];
    for (why, edit) in cases {
        let mut v: Value = serde_json::from_str(SLIDER_SEED).unwrap();
        edit(&mut v);
        let e = read(&serde_json::to_string(&v).unwrap()).expect_err(why);
        assert!(e.to_string().contains(why), "{why}: {e}");
    }
}

/// Applies the damages in turn (each at a path of the file as it then is) and drives what
/// is read.
fn damage_and_drive(mut v: Value, choices: &[(prop::sample::Index, Damage)]) {
    for (at, d) in choices {
        let mut all = Vec::new();
        paths(&v, &mut Vec::new(), &mut all);
        let path = at.get(&all).clone();
        apply(&mut v, &path, d);
    }
    drive_all(&serde_json::to_string(&v).unwrap());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn damaged_results_never_panic(choices in prop::collection::vec((any::<prop::sample::Index>(), damage()), 1..4)) {
        damage_and_drive(seed(), &choices);
    }

    #[test]
    fn damaged_slider_results_never_panic(choices in prop::collection::vec((any::<prop::sample::Index>(), damage()), 1..4)) {
        damage_and_drive(serde_json::from_str(SLIDER_SEED).unwrap(), &choices);
    }

    #[test]
    fn arbitrary_text_never_panics(text in ".{0,200}") {
        drive_all(&text);
    }
}

/// The index of the node named `name` in a solution's `nodes`.
fn node_index(solution: &Value, name: &str) -> usize {
    solution["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .position(|n| n["name"] == name)
        .unwrap()
}

/// The slider-crank seed turned into a linear actuator's file: the input is the slider P4,
/// its strokes the node's travel along the guide at each position and sample (problem
/// units), its angles zero.
fn actuated_seed() -> Value {
    let mut v: Value = serde_json::from_str(SLIDER_SEED).unwrap();
    let s = &mut v["alternatives"][0]["solutions"][0];
    let k = node_index(s, "P4");
    let u = s["joints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["node"] == "P4")
        .unwrap()["direction"]
        .clone();
    let u = [u[0].as_f64().unwrap(), u[1].as_f64().unwrap()];
    let travel = |points: &Value| -> Vec<f64> {
        let p: Vec<[f64; 2]> = serde_json::from_value(points.clone()).unwrap();
        p.iter()
            .map(|q| u[0] * (q[0] - p[0][0]) + u[1] * (q[1] - p[0][1]))
            .collect()
    };
    let strokes = travel(&s["nodes"][k]["positions"]);
    let samples = travel(&s["trajectories"]["positions"][k]);
    s["input"] = serde_json::json!({
        "joint": "P4",
        "angles_deg": vec![0.0; strokes.len()],
        "strokes": strokes,
    });
    s["trajectories"]["input_deg"] = serde_json::json!(vec![0.0; samples.len()]);
    s["trajectories"]["input_strokes"] = serde_json::json!(samples);
    v
}

/// A linear actuator's file (issue 16) is read back and driven by its strokes: the motion
/// input holds the strokes, the analysis reaches every position by the stroke without a
/// defect and gives the strokes back, the slider node stays on its guide.
#[test]
fn a_linear_actuator_is_read_and_driven_by_its_strokes() {
    let r = read(&serde_json::to_string(&actuated_seed()).unwrap()).unwrap();
    let alt = &r.alternatives[0];
    let sol = &alt.solutions[0];
    let input = motion_input(alt, sol, None, 15f64.to_radians()).unwrap();
    assert!(input.linkage.input_slider().is_some());
    assert_eq!(input.input_rotation, sol.input.strokes);
    let findings = analyse_input(&input).unwrap();
    assert!(findings.defects.is_empty(), "{:?}", findings.defects);
    assert!(findings.input_is_stroke);
    for (a, b) in findings.input_angles.iter().zip(&sol.input.strokes) {
        assert!((a - b).abs() < 1e-12);
    }
    let slider = &input.linkage.input_slider().unwrap().clone();
    let track = &findings.trajectories.positions[slider.node];
    let u = slider.direction;
    for (p, s) in track.iter().zip(&findings.trajectories.input_strokes) {
        let d = [p[0] - track[0][0], p[1] - track[0][1]];
        assert!((u.re * d[1] - u.im * d[0]).abs() < 1e-9);
        assert!((u.re * d[0] + u.im * d[1] - s).abs() < 1e-9);
    }
}

#[test]
fn damaged_linear_actuators_are_refused_with_a_reason() {
    type Edit = Box<dyn Fn(&mut Value)>;
    fn sol(v: &mut Value) -> &mut Value {
        &mut v["alternatives"][0]["solutions"][0]
    }
    let cases: Vec<(&str, Value, Edit)> = vec![
        (
            "has 0 strokes, expected 3",
            actuated_seed(),
            Box::new(|v| {
                sol(v)["input"].as_object_mut().unwrap().remove("strokes");
            }),
        ),
        (
            "at position 2 is not its node's travel",
            actuated_seed(),
            Box::new(|v| {
                let s = sol(v)["input"]["strokes"][2].as_f64().unwrap();
                sol(v)["input"]["strokes"][2] = serde_json::json!(s + 1e-3);
            }),
        ),
        (
            "has nonzero angles",
            actuated_seed(),
            Box::new(|v| sol(v)["input"]["angles_deg"][1] = serde_json::json!(3.0)),
        ),
        (
            "input_strokes are not one per sample",
            actuated_seed(),
            Box::new(|v| {
                sol(v)["trajectories"]["input_strokes"]
                    .as_array_mut()
                    .unwrap()
                    .pop();
            }),
        ),
        (
            "is not prismatic but has strokes",
            serde_json::from_str(SLIDER_SEED).unwrap(),
            Box::new(|v| sol(v)["input"]["strokes"] = serde_json::json!([0.0, 0.1, 0.2])),
        ),
    ];
    for (why, mut v, edit) in cases {
        edit(&mut v);
        let e = read(&serde_json::to_string(&v).unwrap()).expect_err(why);
        assert!(e.to_string().contains(why), "{why}: {e}");
    }
}
