//! The results reader never panics and never lets a broken solution through (issue 14):
//! random damage to a real results file (removed fields, shortened or emptied lists, renamed
//! nodes and bodies, other numbers, a wrong schema) is either refused by
//! `results::read` with a message, or gives a file whose every solution can be turned into a
//! motion input and driven without a panic.
//!
//! The seed file is a four-bar results.json as `linksyn synth` wrote it
//! (`fixtures/fourbar-results.json`, a fixed copy: also a check that older files stay
//! readable).

use linksyn_synthesis::motion::analyse_input;
use linksyn_synthesis::readback::motion_input;
use linksyn_synthesis::results::read;
use proptest::prelude::*;
use serde_json::Value;

const SEED: &str = include_str!("fixtures/fourbar-results.json");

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

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn damaged_results_never_panic(choices in prop::collection::vec((any::<prop::sample::Index>(), damage()), 1..4)) {
        let mut v = seed();
        for (at, d) in &choices {
            let mut all = Vec::new();
            paths(&v, &mut Vec::new(), &mut all);
            let path = at.get(&all).clone();
            apply(&mut v, &path, d);
        }
        drive_all(&serde_json::to_string(&v).unwrap());
    }

    #[test]
    fn arbitrary_text_never_panics(text in ".{0,200}") {
        drive_all(&text);
    }
}
