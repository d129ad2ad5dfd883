//! The results drawings, PNG, DXF and HTML report on a hand-built four-bar: the V1
//! crank-rocker of the validation vectors (O2 (0,0), O4 (4,0), crank 1, coupler 3.5,
//! rocker 3, coupler point P = A + (0.5+0.8i)(B−A)) at crank angles 30, 60, 100 degrees.
//!
//! SVG snapshots live in `tests/snapshots/`; regenerate them with
//! `UPDATE_SNAPSHOTS=1 cargo test -p linksyn-report --test results_report`.

use std::collections::{BTreeSet, HashMap};
use std::path::PathBuf;

use linksyn_report::mechanism::{mechanism_view, problem_svg};
use linksyn_report::{
    mechanism_svg, report_html, solution_dxf, solution_dxf_all_positions, solution_positions_svg,
    svg_to_png, trajectories_svg, write_report,
};
use linksyn_synthesis::Problem;
use linksyn_synthesis::results::{Alternative, NodeOut, Results, SCHEMA, Solution, Trajectories};

const PROBLEM: &str = r#"
[problem]
name = "fourbar-v1"
units = "m"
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
reference = [0.174801595, 3.728731894]
displacements = [[0.0, 0.0], [0.093873117, 0.431073802], [-0.267260900, 0.556970945]]
rotations_deg = [0.0, -8.066433879, -13.492737914]
d_min = 2
d_max = 2

[[bodies]]
id = 2
name = "crank"
role = "actuator"

[[joints]]
id = 3
name = "O2"
kind = "revolute"
bodies = [0, 2]
location = [0.0, 0.0]
input = true

[allowed_space]
polygon = [[-2.5, -1.5], [5.5, -1.5], [5.5, 5.5], [-2.5, 5.5]]

[atlas]
name = "RigidOneDofR"
max_links = 4
"#;

const CRANK_DEG: [f64; 3] = [30.0, 60.0, 100.0];
/// Node order of the solution.
const NODES: [&str; 5] = ["O2", "P4", "J1_2", "J1_4", "P"];

fn problem() -> Problem {
    linksyn_synthesis::parse(PROBLEM, "fourbar-v1.toml")
        .expect("the test problem parses")
        .0
}

/// O2, O4, A, B, P for crank angle `deg`, in closed form.
fn fourbar(deg: f64) -> [[f64; 2]; 5] {
    let t = deg.to_radians();
    let o4 = [4.0, 0.0];
    let a = [t.cos(), t.sin()];
    let (dx, dy) = (o4[0] - a[0], o4[1] - a[1]);
    let d = (dx * dx + dy * dy).sqrt();
    let (r1, r2) = (3.5, 3.0);
    let along = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    let h = (r1 * r1 - along * along).sqrt();
    let u = [dx / d, dy / d];
    // B on the left of the line from A to O4.
    let b = [
        a[0] + along * u[0] - h * u[1],
        a[1] + along * u[1] + h * u[0],
    ];
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let p = [a[0] + 0.5 * ex - 0.8 * ey, a[1] + 0.8 * ex + 0.5 * ey];
    [[0.0, 0.0], o4, a, b, p]
}

fn solution(rank: usize, with_trajectories: bool) -> Solution {
    let poses: Vec<[[f64; 2]; 5]> = CRANK_DEG.iter().map(|&d| fourbar(d)).collect();
    let nodes = NODES
        .iter()
        .enumerate()
        .map(|(k, name)| NodeOut {
            name: name.to_string(),
            positions: poses.iter().map(|p| p[k]).collect(),
        })
        .collect();
    let trajectories = with_trajectories.then(|| {
        let samples: Vec<f64> = (30..=100).map(f64::from).collect();
        let series: Vec<[[f64; 2]; 5]> = samples.iter().map(|&d| fourbar(d)).collect();
        Trajectories {
            input_deg: samples.iter().map(|d| d - 30.0).collect(),
            further_inputs_deg: Vec::new(),
            input_strokes: Vec::new(),
            positions: (0..NODES.len())
                .map(|k| series.iter().map(|p| p[k]).collect())
                .collect(),
        }
    });
    // Built through serde, as a reader of results.json would, so that the fixture keeps
    // compiling when the contract gains (defaulted) extension fields.
    let mut s: Solution = serde_json::from_value(serde_json::json!({
        "rank": rank,
        "fitness": 11.5 + rank as f64,
        "size": 11.5,
        "violations": { "min_length": 0.0, "transmission": 0.0, "space": 0.0 },
        "bodies": [
            { "id": 0, "role": "ground", "name": "ground", "nodes": ["O2", "P4"] },
            { "id": 1, "role": "guided", "name": "coupler", "nodes": ["P", "J1_2", "J1_4"] },
            { "id": 2, "role": "actuator", "name": "crank", "nodes": ["O2", "J1_2"] },
            { "id": 4, "role": "synthesized", "nodes": ["P4", "J1_4"] }
        ],
        "nodes": [],
        "joints": [
            { "node": "O2", "kind": "revolute", "bodies": [0, 2] },
            { "node": "J1_2", "kind": "revolute", "bodies": [1, 2] },
            { "node": "J1_4", "kind": "revolute", "bodies": [1, 4] },
            { "node": "P4", "kind": "revolute", "bodies": [0, 4] }
        ],
        "input": { "joint": "O2", "angles_deg": CRANK_DEG.iter().map(|d| d - CRANK_DEG[0]).collect::<Vec<_>>() },
        "variables": [["P4.x", 4.0], ["P4.y", 0.0]],
        "min_transmission_deg": 54.3,
        "space_violation_continuous": 0.0
    }))
    .expect("a contract solution");
    s.nodes = nodes;
    s.trajectories = trajectories;
    s
}

fn results() -> Results {
    let alternative = |id: usize, status: &str, solutions: Vec<Solution>| -> Alternative {
        let mut a: Alternative = serde_json::from_value(serde_json::json!({
            "id": id,
            "links": 4,
            "joints": 4,
            "status": status,
            "bounds": { "min_length": 0.0, "transmission": 0.0, "space": 0.0 },
            "solutions": [],
            "edges": [[0, 2], [1, 2], [1, 4], [0, 4]]
        }))
        .expect("a contract alternative");
        a.solutions = solutions;
        a
    };
    let sized = |id: usize, fitness: f64, traj: bool| {
        let mut solutions = vec![solution(1, traj), solution(2, traj)];
        solutions[0].fitness = fitness;
        alternative(id, "sized", solutions)
    };
    let mut second = sized(2, 12.0, false);
    second.solutions[0].violations.space = 0.25;
    second.bounds.space = 0.25;
    let mut failed = alternative(3, "no-real-solution", Vec::new());
    failed.reason = Some("the compatibility equation has no real root".to_string());
    let mut r: Results = serde_json::from_value(serde_json::json!({
        "schema": SCHEMA,
        "problem": "fourbar-v1",
        "precision_positions": 3,
        "l_min": 0.9,
        "alternatives": [],
        "characteristic_length": 9.0,
        "units": "m",
        "seed": 1
    }))
    .expect("contract results");
    // In the contract's order: best solutions first (linksyn synth ranks them).
    r.alternatives = vec![sized(1, 11.5, true), second, failed];
    r
}

#[test]
fn the_fixture_is_the_v1_crank_rocker() {
    let p = fourbar(30.0)[4];
    assert!((p[0] - 0.174801595).abs() < 1e-8 && (p[1] - 3.728731894).abs() < 1e-8);
    let p = fourbar(100.0)[4];
    assert!((p[0] + 0.092459305).abs() < 1e-8 && (p[1] - 4.285702839).abs() < 1e-8);
    // And it meets the problem's poses.
    let pr = problem();
    let task = pr.guided_bodies()[0].task().unwrap().clone();
    for (j, q) in task.positions().iter().enumerate() {
        let p = fourbar(CRANK_DEG[j])[4];
        assert!((p[0] - q[0]).abs() < 1e-8 && (p[1] - q[1]).abs() < 1e-8);
    }
}

// ---- snapshots ------------------------------------------------------------------------

fn snapshot(name: &str, actual: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(name);
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, actual).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path).unwrap_or_else(|_| {
        panic!(
            "missing snapshot {}: run with UPDATE_SNAPSHOTS=1",
            path.display()
        )
    });
    if expected != actual {
        let line = expected
            .lines()
            .zip(actual.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(expected.lines().count().min(actual.lines().count()));
        panic!(
            "snapshot {name} differs from line {}: expected {:?}, got {:?} \
             (UPDATE_SNAPSHOTS=1 regenerates it after a deliberate change)",
            line + 1,
            expected.lines().nth(line),
            actual.lines().nth(line)
        );
    }
}

#[test]
fn svg_snapshots() {
    let (pr, s) = (problem(), solution(1, true));
    for j in 0..3 {
        snapshot(
            &format!("fourbar-pos-{j}.svg"),
            &mechanism_svg(&pr, 0, &s, j),
        );
    }
    snapshot("fourbar-positions.svg", &solution_positions_svg(&pr, 0, &s));
    snapshot("fourbar-trajectories.svg", &trajectories_svg(&pr, 0, &s));
    snapshot(
        "fourbar-trajectories-none.svg",
        &trajectories_svg(&pr, 0, &solution(1, false)),
    );
    snapshot("fourbar-problem.svg", &problem_svg(&pr));
}

// ---- the drawing shows the results' geometry ------------------------------------------

fn attr(element: &str, name: &str) -> Option<String> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    let end = element[start..].find('"')? + start;
    Some(element[start..end].to_string())
}

/// The `<TAG …>` elements of a document that have `class="CLASS"`.
fn elements<'a>(doc: &'a str, tag: &str, class: &str) -> Vec<&'a str> {
    let open = format!("<{tag} ");
    let mut out = Vec::new();
    let mut rest = doc;
    while let Some(i) = rest.find(&open) {
        let end = rest[i..].find('>').unwrap() + i;
        let el = &rest[i..=end];
        if attr(el, "class").as_deref() == Some(class) {
            out.push(el);
        }
        rest = &rest[end..];
    }
    out
}

#[test]
fn every_joint_is_drawn_where_the_results_put_it() {
    let (pr, s) = (problem(), solution(1, true));
    let view = mechanism_view(&pr, &s);
    let joints: BTreeSet<&str> = s.joints.iter().map(|j| j.node.as_str()).collect();
    for j in 0..3 {
        let doc = mechanism_svg(&pr, 0, &s, j);
        let circles = elements(&doc, "circle", "joint");
        let drawn: BTreeSet<String> = circles
            .iter()
            .map(|c| attr(c, "data-node").unwrap())
            .collect();
        assert_eq!(
            drawn,
            joints.iter().map(|n| n.to_string()).collect(),
            "one circle per joint"
        );
        assert_eq!(circles.len(), joints.len());
        for c in circles {
            let name = attr(c, "data-node").unwrap();
            let cx: f64 = attr(c, "cx").unwrap().parse().unwrap();
            let cy: f64 = attr(c, "cy").unwrap().parse().unwrap();
            let node = s.nodes.iter().find(|n| n.name == name).unwrap();
            let (x, y) = view.map(node.positions[j]);
            assert!(
                (x - cx).abs() <= 0.006 && (y - cy).abs() <= 0.006,
                "{name} at position {j}: drawn ({cx}, {cy}), results ({x}, {y})"
            );
            // Back to world coordinates: within the drawing's rounding.
            let w = view.unmap((cx, cy));
            let tol = 0.006 / view.scale;
            assert!((w[0] - node.positions[j][0]).abs() <= tol);
            assert!((w[1] - node.positions[j][1]).abs() <= tol);
        }
        // The guided point is a diamond, the coupler (three nodes) a polygon, the crank and
        // the rocker bars; the ground pivots are hatched.
        assert_eq!(elements(&doc, "polygon", "guided-point").len(), 1);
        let links_poly = elements(&doc, "polygon", "link");
        assert_eq!(links_poly.len(), 1);
        assert_eq!(attr(links_poly[0], "data-body").as_deref(), Some("1"));
        assert_eq!(elements(&doc, "line", "link").len(), 2);
        assert_eq!(elements(&doc, "polygon", "ground-pivot").len(), 2);
        assert_eq!(doc.matches("url(#hatch)").count(), 2);
        assert!(doc.contains(">L1 coupler</text>") && doc.contains(">L4</text>"));
    }
}

/// A floating prescribed joint's disc (issue 17, `float_radius`) is drawn about its
/// prescribed location with its radius, in the problem's picture and in every mechanism
/// drawing, and the view holds the whole disc; a problem without one draws none.
#[test]
fn a_floating_joint_is_drawn_with_its_disc() {
    let radius = 0.4;
    let text = PROBLEM.replace(
        "location = [0.0, 0.0]\ninput = true",
        &format!("location = [0.0, 0.0]\ninput = true\nfloat_radius = {radius}"),
    );
    assert_ne!(text, PROBLEM, "the fixture has the crank pivot to float");
    let floating = linksyn_synthesis::parse(&text, "float.toml").unwrap().0;
    let s = solution(1, true);
    let view = mechanism_view(&floating, &s);
    for doc in [
        mechanism_svg(&floating, 0, &s, 0),
        mechanism_svg(&floating, 0, &s, 2),
    ] {
        let discs = elements(&doc, "circle", "float-disc");
        assert_eq!(discs.len(), 1, "one disc, for O2");
        let d = discs[0];
        assert_eq!(attr(d, "data-joint").as_deref(), Some("O2"));
        let at = |k| attr(d, k).unwrap().parse::<f64>().unwrap();
        let (x, y) = view.map([0.0, 0.0]);
        assert!((at("cx") - x).abs() <= 0.006 && (at("cy") - y).abs() <= 0.006);
        assert!((at("r") - radius * view.scale).abs() <= 0.006);
        // Inside the picture.
        assert!(at("cx") - at("r") >= 0.0 && at("cy") - at("r") >= 0.0);
        assert!(at("cx") + at("r") <= view.width && at("cy") + at("r") <= view.height);
    }
    assert_eq!(
        elements(&problem_svg(&floating), "circle", "float-disc").len(),
        1
    );
    let fixed = mechanism_svg(&problem(), 0, &s, 0);
    assert!(elements(&fixed, "circle", "float-disc").is_empty());
}

#[test]
fn overlay_and_trajectories_show_every_position() {
    let (pr, s) = (problem(), solution(1, true));
    let doc = solution_positions_svg(&pr, 0, &s);
    assert_eq!(elements(&doc, "circle", "joint").len(), 3 * s.joints.len());
    // The reference solid and last (on top), the others ghosted under it.
    assert!(doc.contains(r#"<g class="position" data-position="0">"#));
    for j in 1..3 {
        assert!(doc.contains(&format!(
            r#"<g class="position ghost" data-position="{j}">"#
        )));
        assert!(
            doc.find(&format!(
                r#"<g class="position ghost" data-position="{j}">"#
            ))
            .unwrap()
                < doc
                    .find(r#"<g class="position" data-position="0">"#)
                    .unwrap()
        );
    }
    for j in 0..3 {
        assert!(doc.contains(&format!(">position {j}</text>")));
    }
    assert!(
        doc.contains(": alternative 0, rank 1,"),
        "the alternative in the title"
    );
    assert!(doc.contains(r#"class="scale-bar""#), "a scale bar");
    let doc = trajectories_svg(&pr, 0, &s);
    // The moving nodes: J1_2, J1_4 and P; each with its 71 samples and 3 marks.
    let lines = elements(&doc, "polyline", "trajectory");
    assert_eq!(lines.len(), 3);
    for l in &lines {
        assert_eq!(attr(l, "points").unwrap().split(' ').count(), 71);
    }
    assert_eq!(elements(&doc, "rect", "precision-mark").len(), 9);
}

// ---- PNG -----------------------------------------------------------------------------

fn png_size(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&png[12..16], b"IHDR");
    let w = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(png[20..24].try_into().unwrap());
    (w, h)
}

#[test]
fn png_renders_are_sized_and_identical() {
    let (pr, s) = (problem(), solution(1, true));
    let svg = mechanism_svg(&pr, 0, &s, 1);
    let a = svg_to_png(&svg, 800).unwrap();
    let b = svg_to_png(&svg, 800).unwrap();
    assert_eq!(png_size(&a), (800, 640));
    assert_eq!(&a[a.len() - 8..a.len() - 4], b"IEND");
    assert!(a == b, "two renders are byte-identical");
    // Text is drawn with the bundled font: a picture with a label differs from one without.
    let with = svg_to_png(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="40"><text x="5" y="25" font-family="sans-serif" font-size="16">Ab</text></svg>"#,
        100,
    )
    .unwrap();
    let without = svg_to_png(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="40"></svg>"#,
        100,
    )
    .unwrap();
    assert_ne!(with, without, "the label is rendered");
    assert!(svg_to_png("not svg", 100).is_err());
    assert!(svg_to_png(&svg, 0).is_err());
}

// ---- DXF -----------------------------------------------------------------------------

/// The (code, value) pairs of a DXF file.
fn dxf_pairs(dxf: &str) -> Vec<(i32, String)> {
    let lines: Vec<&str> = dxf.lines().collect();
    assert_eq!(lines.len() % 2, 0, "pairs of lines");
    lines
        .chunks(2)
        .map(|c| (c[0].trim().parse().unwrap(), c[1].to_string()))
        .collect()
}

/// Entities as (type, group codes).
fn dxf_entities(pairs: &[(i32, String)]) -> Vec<(String, HashMap<i32, String>)> {
    let mut out: Vec<(String, HashMap<i32, String>)> = Vec::new();
    for (c, v) in pairs {
        if *c == 0 {
            out.push((v.clone(), HashMap::new()));
        } else if let Some(last) = out.last_mut() {
            last.1.insert(*c, v.clone());
        }
    }
    out
}

#[test]
fn dxf_has_layers_circles_and_lines() {
    let s = solution(1, true);
    for j in 0..3 {
        let dxf = solution_dxf(&s, j, "m");
        let pairs = dxf_pairs(&dxf);
        let sections: Vec<&str> = pairs
            .windows(2)
            .filter(|w| w[0] == (0, "SECTION".to_string()))
            .map(|w| w[1].1.as_str())
            .collect();
        assert_eq!(
            sections,
            [
                "HEADER", "CLASSES", "TABLES", "BLOCKS", "ENTITIES", "OBJECTS"
            ]
        );
        assert_eq!(pairs.last().unwrap(), &(0, "EOF".to_string()));
        assert!(dxf.contains("$ACADVER\n  1\nAC1015"));
        assert!(dxf.contains("$INSUNITS\n 70\n6\n"), "metres");
        let ents = dxf_entities(&pairs);
        let layers: BTreeSet<&str> = ents
            .iter()
            .filter(|(t, g)| t == "LAYER" && g.contains_key(&2))
            .map(|(_, g)| g[&2].as_str())
            .collect();
        assert_eq!(
            layers,
            BTreeSet::from(["0", "L0_ground", "L1_coupler", "L2_crank", "L4"])
        );
        let xy = |g: &HashMap<i32, String>, cx: i32, cy: i32| -> [f64; 2] {
            [g[&cx].parse().unwrap(), g[&cy].parse().unwrap()]
        };
        let close =
            |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12;
        let pos = |name: &str| s.nodes.iter().find(|n| n.name == name).unwrap().positions[j];
        let circles: Vec<&HashMap<i32, String>> = ents
            .iter()
            .filter(|(t, _)| t == "CIRCLE")
            .map(|(_, g)| g)
            .collect();
        assert_eq!(circles.len(), s.joints.len(), "a CIRCLE per joint");
        for jt in &s.joints {
            assert!(
                circles.iter().any(|g| close(xy(g, 10, 20), pos(&jt.node))),
                "a circle at {}",
                jt.node
            );
        }
        for g in &circles {
            let r: f64 = g[&40].parse().unwrap();
            assert!(r > 0.0 && r < 0.5);
        }
        let lines: Vec<&HashMap<i32, String>> = ents
            .iter()
            .filter(|(t, _)| t == "LINE")
            .map(|(_, g)| g)
            .collect();
        let on = |layer: &str| lines.iter().filter(|g| g[&8] == layer).count();
        assert_eq!(on("L2_crank"), 1, "a LINE per bar");
        assert_eq!(on("L4"), 1, "a LINE per bar");
        assert_eq!(on("L1_coupler"), 3, "the ternary coupler's triangle");
        assert_eq!(on("L0_ground"), 0);
        let ends = |g: &HashMap<i32, String>| [xy(g, 10, 20), xy(g, 11, 21)];
        let crank = lines.iter().find(|g| g[&8] == "L2_crank").unwrap();
        let [a, b] = ends(crank);
        assert!(
            (close(a, pos("O2")) && close(b, pos("J1_2")))
                || (close(b, pos("O2")) && close(a, pos("J1_2")))
        );
        let rocker = lines.iter().find(|g| g[&8] == "L4").unwrap();
        let [a, b] = ends(rocker);
        assert!(
            (close(a, pos("P4")) && close(b, pos("J1_4")))
                || (close(b, pos("P4")) && close(a, pos("J1_4")))
        );
    }
}

// ---- HTML ----------------------------------------------------------------------------

#[test]
fn html_report_is_self_contained_and_complete() {
    let (pr, r) = (problem(), results());
    let html = report_html(&pr, &r);
    assert!(html.starts_with("<!doctype html>"));
    assert_eq!(html.matches("<table id=\"alternatives\"").count(), 1);
    // The table keeps the file's ranking, sized alternatives first: 1 (11.5), 2 (12), then 3.
    let ids: Vec<String> = elements(&html, "tr", "sized")
        .iter()
        .chain(elements(&html, "tr", "unsized").iter())
        .map(|t| attr(t, "data-id").unwrap())
        .collect();
    assert_eq!(ids, ["1", "2", "3"]);
    // One animation per sized alternative shown, each with its controls.
    assert_eq!(
        html.matches("<svg class=\"mechanism-animation\"").count(),
        2
    );
    assert_eq!(html.matches("<button class=\"play\"").count(), 2);
    assert_eq!(
        html.matches("<input class=\"scrub\" type=\"range\"")
            .count(),
        2
    );
    // Frames: 71 samples for alternative 1, the 3 precision positions for alternative 2.
    let data: Vec<serde_json::Value> = html
        .split("<script type=\"application/json\" class=\"anim-data\">")
        .skip(1)
        .map(|s| serde_json::from_str(&s[..s.find("</script>").unwrap()]).unwrap())
        .collect();
    let frames: Vec<usize> = data
        .iter()
        .map(|d| d["frames"].as_array().unwrap().len())
        .collect();
    assert_eq!(frames, [71, 3]);
    assert!(html.contains("max=\"70\"") && html.contains("max=\"2\""));
    // Sections per alternative, more ranks collapsed, the topology graph, the constraints.
    assert!(html.contains("id=\"alt-1\"") && html.contains("id=\"alt-2\""));
    assert!(!html.contains("id=\"alt-3\""));
    assert!(html.contains("<details><summary>Ranks 2–2 of alternative 1</summary>"));
    assert!(html.contains(">alternative 1</text>"));
    assert_eq!(html.matches("<table class=\"constraints\">").count(), 4);
    assert!(html.contains("no more than the bound forces"));
    assert!(html.contains("the compatibility equation has no real root"));
    // Nothing from the network.
    for key in ["src=\"", "href=\"", "src='", "href='"] {
        for part in html.split(key).skip(1) {
            let value = &part[..part.find(['"', '\'']).unwrap()];
            assert!(
                !value.contains("http") && !value.contains("//"),
                "external reference {key}{value}"
            );
        }
    }
    assert!(
        !html.contains("<script src") && !html.contains("@import") && !html.contains("url(http")
    );
    // Unique ids for the inline drawings' patterns.
    let mut seen = BTreeSet::new();
    for part in html.split(" id=\"").skip(1) {
        let id = &part[..part.find('"').unwrap()];
        assert!(seen.insert(id.to_string()), "duplicate id {id}");
    }
}

#[test]
fn write_report_writes_every_file() {
    let (pr, r) = (problem(), results());
    let dir = std::env::temp_dir().join(format!("linksyn-report-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    write_report(&dir, &pr, &r).unwrap();
    let names: BTreeSet<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.contains("report.html") && names.contains("best.png"));
    for alt in [1, 2] {
        for rank in [1, 2] {
            for j in 0..3 {
                assert!(names.contains(&format!("alt-{alt}-rank-{rank}-pos-{j}.svg")));
                assert!(names.contains(&format!("alt-{alt}-rank-{rank}-pos-{j}.dxf")));
            }
            assert!(names.contains(&format!("alt-{alt}-rank-{rank}-trajectories.svg")));
        }
        // The animation: of the first-ranked solution, where the results hold its sampled
        // motion (alternative 1's do, alternative 2's do not).
        assert_eq!(
            names.contains(&format!("alt-{alt}-rank-1-motion.svg")),
            alt == 1
        );
        assert!(!names.contains(&format!("alt-{alt}-rank-2-motion.svg")));
    }
    assert!(
        names.iter().all(|n| !n.starts_with('.')),
        "no temporary file left"
    );
    let png = std::fs::read(dir.join("best.png")).unwrap();
    assert_eq!(png_size(&png), (1200, 960));
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert_eq!(html, report_html(&pr, &r));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn dxf_labels_joints_and_links_in_distinct_colours_and_can_hold_every_position() {
    let s = solution(1, true);
    let dxf = solution_dxf(&s, 0, "mm");
    assert!(dxf.contains("$INSUNITS\n 70\n4\n"), "millimetres");
    assert!(solution_dxf(&s, 0, "furlongs").contains("$INSUNITS\n 70\n0\n"));
    let ents = dxf_entities(&dxf_pairs(&dxf));
    let texts: BTreeSet<&str> = ents
        .iter()
        .filter(|(t, _)| t == "TEXT")
        .map(|(_, g)| g[&1].as_str())
        .collect();
    for j in &s.joints {
        assert!(texts.contains(j.node.as_str()), "joint {} labelled", j.node);
    }
    for label in ["L1 coupler", "L2 crank", "L4"] {
        assert!(texts.contains(label), "link {label} labelled: {texts:?}");
    }
    let colours: Vec<&str> = ents
        .iter()
        .filter(|(t, g)| t == "LAYER" && g[&2] != "0")
        .map(|(_, g)| g[&62].as_str())
        .collect();
    let distinct: BTreeSet<&str> = colours.iter().copied().collect();
    assert_eq!(
        distinct.len(),
        colours.len(),
        "one colour per layer: {colours:?}"
    );
    // Handles are unique (a reader's audit checks them).
    let handles: Vec<&str> = ents
        .iter()
        .filter_map(|(_, g)| g.get(&5).or(g.get(&105)).map(String::as_str))
        .collect();
    let unique: BTreeSet<&str> = handles.iter().copied().collect();
    assert_eq!(unique.len(), handles.len());

    let all = solution_dxf_all_positions(&s, "m");
    let ents = dxf_entities(&dxf_pairs(&all));
    let layers: BTreeSet<&str> = ents
        .iter()
        .filter(|(t, g)| t == "LAYER" && g.contains_key(&2))
        .map(|(_, g)| g[&2].as_str())
        .collect();
    assert_eq!(
        layers,
        BTreeSet::from(["0", "position-0", "position-1", "position-2"])
    );
    for j in 0..3 {
        let layer = format!("position-{j}");
        let circles = ents
            .iter()
            .filter(|(t, g)| t == "CIRCLE" && g[&8] == layer)
            .count();
        assert_eq!(circles, s.joints.len(), "every joint at position {j}");
    }
}

/// The animated motion: one frame per kept sample, each drawing every joint where the
/// four-bar's closed form puts it at that sample's crank angle (the fixture's trajectories
/// are `fourbar(30° + input)`), each frame shown for its own slice of the period, and the
/// document renders.
#[test]
fn motion_svg_frames_follow_the_sampled_motion() {
    let (pr, s) = (problem(), solution(1, true));
    let view = mechanism_view(&pr, &s);
    let doc = linksyn_report::motion_svg(&pr, 1, &s).expect("a sampled motion");
    let frames: Vec<&str> = doc.split("<g class=\"frame\"").skip(1).collect();
    let kept = linksyn_report::motion_svg::frame_samples(71);
    assert_eq!(frames.len(), kept.len());
    assert_eq!(kept.len(), linksyn_report::motion_svg::MAX_FRAMES);
    for (f, frame) in frames.iter().enumerate() {
        let frame = &frame[..frame.find("</g>").unwrap()];
        let sample: usize = attr(frame, "data-sample").unwrap().parse().unwrap();
        assert_eq!(sample, kept[f]);
        assert_eq!(frame.matches("<animate ").count(), 1);
        let pose = fourbar(30.0 + sample as f64);
        let circles = elements(frame, "circle", "joint");
        assert_eq!(circles.len(), 4);
        for c in circles {
            let name = attr(c, "data-node").unwrap();
            let k = NODES.iter().position(|n| *n == name).unwrap();
            let (x, y) = view.map(pose[k]);
            let cx: f64 = attr(c, "cx").unwrap().parse().unwrap();
            let cy: f64 = attr(c, "cy").unwrap().parse().unwrap();
            assert!(
                (x - cx).abs() <= 0.006 && (y - cy).abs() <= 0.006,
                "{name}, sample {sample}"
            );
        }
    }
    let png = svg_to_png(&doc, 600).expect("the animation renders (its first frame)");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // Without a sampled motion there is nothing to animate.
    assert!(linksyn_report::motion_svg(&pr, 1, &solution(1, false)).is_none());
}
