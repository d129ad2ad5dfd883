//! `linksyn synth` end to end, checked from the files alone: every solution of
//! results.json is recomputed by code written here (not the library's), against the problem
//! file read with a plain TOML parser. Also: determinism across --jobs, resume after an
//! interruption, and the V1 four-bar task solved with every violation zero.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use serde_json::Value;

mod common;
use common::example;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("linksyn-synth-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn synth(problem: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .arg("synth")
        .arg(problem)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

/// The full flap-tab run's directory (shared with the golden test: [`common::synth_run`]).
fn flap_tab_full() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    D.get_or_init(|| common::synth_run(&example("flap-tab.toml"), &[]))
}

/// The full flap-tab run's results.json, shared by the tests that read it.
fn flap_tab_results() -> &'static Value {
    static R: OnceLock<Value> = OnceLock::new();
    R.get_or_init(|| {
        let text = std::fs::read_to_string(flap_tab_full().join("results.json")).unwrap();
        serde_json::from_str(&text).unwrap()
    })
}

/// The occurrence limit of the small flap-tab runs: the first 12 occurrences hold 7 sized
/// alternatives (the six-bars 0, 2, 4, 6 and 8, of the numeric module, and the eight-bars 10
/// and 11), about 4 s of CPU, so the resume, journal and signal tests can run it a dozen
/// times.
const LIMIT: &str = "12";

/// The flap-tab's first [`LIMIT`] occurrences, run once and shared by the resume, journal
/// and signal tests (and the report test): its directory, which they only read.
fn flap_tab_small() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    D.get_or_init(|| common::synth_run(&example("flap-tab.toml"), &["--limit", LIMIT]))
}

type P = (f64, f64);

/// A JSON array of strings (node names).
fn strs(v: &Value) -> Vec<&str> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect()
}

/// The node names of a solution, in its order.
fn node_names(s: &Value) -> Vec<&str> {
    let nodes = s["nodes"].as_array().unwrap().iter();
    nodes.map(|n| n["name"].as_str().unwrap()).collect()
}

/// The node names of a solution's joints.
fn joint_nodes(s: &Value) -> Vec<&str> {
    let joints = s["joints"].as_array().unwrap().iter();
    joints.map(|j| j["node"].as_str().unwrap()).collect()
}

fn pt(v: &Value) -> P {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}
fn sub(a: P, b: P) -> P {
    (a.0 - b.0, a.1 - b.1)
}
fn norm(a: P) -> f64 {
    a.0.hypot(a.1)
}
fn angle(a: P) -> f64 {
    a.1.atan2(a.0)
}
fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let r = a.rem_euclid(t);
    if r > std::f64::consts::PI { r - t } else { r }
}

/// Distance from p to segment ab.
fn seg_dist(p: P, a: P, b: P) -> f64 {
    let ab = sub(b, a);
    let t =
        (((p.0 - a.0) * ab.0 + (p.1 - a.1) * ab.1) / (ab.0 * ab.0 + ab.1 * ab.1)).clamp(0.0, 1.0);
    norm(sub(p, (a.0 + t * ab.0, a.1 + t * ab.1)))
}

/// Outer distance to a polygon: 0 inside (even-odd), else distance to the boundary.
fn outer(poly: &[P], p: P) -> f64 {
    let mut inside = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < a.0 + (p.1 - a.1) * (b.0 - a.0) / (b.1 - a.1) {
            inside = !inside;
        }
    }
    let d = (0..n)
        .map(|i| seg_dist(p, poly[i], poly[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min);
    if inside || d < 1e-12 { 0.0 } else { d }
}

fn mst(points: &[P]) -> f64 {
    let n = points.len();
    let mut in_tree = vec![false; n];
    let mut best = vec![f64::INFINITY; n];
    if n == 0 {
        return 0.0;
    }
    best[0] = 0.0;
    let mut total = 0.0;
    for _ in 0..n {
        let u = (0..n)
            .filter(|&i| !in_tree[i])
            .min_by(|&a, &b| best[a].total_cmp(&best[b]))
            .unwrap();
        in_tree[u] = true;
        total += best[u];
        for v in 0..n {
            if !in_tree[v] {
                best[v] = best[v].min(norm(sub(points[u], points[v])));
            }
        }
    }
    total
}

/// The problem read with the toml crate, independently of linksyn's parser.
struct Task {
    guided: Vec<(u32, String, Vec<P>, Vec<f64>)>,
    polygon: Vec<P>,
    input_body: u32,
    c_h: f64,
    lambda_max: f64,
    delta: f64,
}

fn task(path: &Path) -> Task {
    let t: toml::Value = std::fs::read_to_string(path).unwrap().parse().unwrap();
    let mut guided = Vec::new();
    let mut all: Vec<P> = Vec::new();
    for b in t["bodies"].as_array().unwrap() {
        if b["role"].as_str() == Some("guided") {
            let r = (
                b["reference"][0].as_float().unwrap(),
                b["reference"][1].as_float().unwrap(),
            );
            let pos: Vec<P> = b["displacements"]
                .as_array()
                .unwrap()
                .iter()
                .map(|d| {
                    (
                        r.0 + d[0].as_float().unwrap(),
                        r.1 + d[1].as_float().unwrap(),
                    )
                })
                .collect();
            let rot = b["rotations_deg"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_float().unwrap().to_radians())
                .collect();
            all.extend(&pos);
            guided.push((
                b["id"].as_integer().unwrap() as u32,
                b["node"].as_str().unwrap().to_string(),
                pos,
                rot,
            ));
        }
    }
    let mut input_body = 0;
    for j in t["joints"].as_array().unwrap() {
        all.push((
            j["location"][0].as_float().unwrap(),
            j["location"][1].as_float().unwrap(),
        ));
        if j.get("input").and_then(|v| v.as_bool()) == Some(true) {
            input_body = j["bodies"][1].as_integer().unwrap() as u32;
        }
    }
    let polygon: Vec<P> = t["allowed_space"]["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| (v[0].as_float().unwrap(), v[1].as_float().unwrap()))
        .collect();
    all.extend(&polygon);
    let (x0, x1) = all
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (y0, y1) = all
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    Task {
        guided,
        polygon,
        input_body,
        c_h: (x1 - x0).hypot(y1 - y0),
        lambda_max: 1000.0,
        delta: 15f64.to_radians(),
    }
}

/// A prismatic joint as the file states it.
struct SliderOut {
    node: String,
    block: u32,
    guide: u32,
    direction: P,
    block_length: f64,
}

/// The prismatic joints of a solution (each with its block, guide, unit direction and block
/// length, or the test fails).
fn sliders_of(s: &Value) -> Vec<SliderOut> {
    s["joints"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|j| j["kind"] == "prismatic")
        .map(|j| {
            let direction = pt(&j["direction"]);
            assert!((norm(direction) - 1.0).abs() < 1e-12, "{j}");
            SliderOut {
                node: j["node"].as_str().unwrap().to_string(),
                block: j["block"].as_u64().unwrap() as u32,
                guide: j["guide"].as_u64().unwrap() as u32,
                direction,
                block_length: j["block_length"].as_f64().unwrap(),
            }
        })
        .collect()
}

/// The nodes of body `id` rigid with it: all but the nodes of the sliders it guides (a
/// slider's node is a point of its block, not of its guide).
fn own_nodes<'a>(s: &'a Value, sliders: &[SliderOut], id: u32) -> Vec<&'a str> {
    s["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .find(|b| b["id"].as_u64() == Some(u64::from(id)))
        .map_or(Vec::new(), |b| strs(&b["nodes"]))
        .into_iter()
        .filter(|n| !sliders.iter().any(|x| x.node == *n && x.guide == id))
        .collect()
}

/// The rotation from position 0 of the guide of the slider at node `slider`, where the
/// nodes are at `at(name)`: 0 on the ground; else the turn of the first pair of its own
/// nodes at distinct places at position 0, of the guide itself or, when it has none (a
/// sleeve pinned to the ground), of its block (a slider keeps the two turning together).
fn guide_turn<'a>(
    s: &'a Value,
    sliders: &'a [SliderOut],
    slider: &str,
) -> impl Fn(&dyn Fn(&str) -> P) -> f64 + 'a {
    let x = sliders.iter().find(|x| x.node == slider).unwrap();
    let ground = s["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .any(|b| b["role"] == "ground" && b["id"].as_u64() == Some(u64::from(x.guide)));
    let p0 = |n: &str| {
        let i = node_names(s).iter().position(|m| *m == n).unwrap();
        pt(&s["nodes"][i]["positions"][0])
    };
    let pair = [x.guide, x.block]
        .into_iter()
        .filter(|_| !ground)
        .find_map(|b| {
            let own = own_nodes(s, sliders, b);
            own.iter().enumerate().find_map(|(i, a)| {
                own[i + 1..]
                    .iter()
                    .find(|c| norm(sub(p0(c), p0(a))) > 1e-9)
                    .map(|c| (a.to_string(), c.to_string()))
            })
        })
        .or_else(|| cylinder_axis(s, sliders, x, &p0).filter(|_| !ground));
    move |at: &dyn Fn(&str) -> P| match &pair {
        None => 0.0,
        Some((a, c)) => wrap(angle(sub(at(c), at(a))) - angle(sub(p0(c), p0(a)))),
    }
}

/// A pivoted cylinder's axis `(trunnion, slider node)`: a moving guide (the barrel) whose
/// one node of its own is its trunnion, its block (the rod) with no two nodes apart. The
/// cylinder pushes along its axis, which runs through the trunnion, so the barrel turns
/// with the line from the trunnion to the slider's node (`None` for any other slider).
fn cylinder_axis(
    s: &Value,
    sliders: &[SliderOut],
    x: &SliderOut,
    p0: &dyn Fn(&str) -> P,
) -> Option<(String, String)> {
    let (barrel, rod) = (
        own_nodes(s, sliders, x.guide),
        own_nodes(s, sliders, x.block),
    );
    let apart = rod
        .iter()
        .any(|a| rod.iter().any(|c| norm(sub(p0(c), p0(a))) > 1e-9));
    match barrel.as_slice() {
        [g] if !apart && norm(sub(p0(g), p0(&x.node))) > 1e-9 => {
            Some((g.to_string(), x.node.clone()))
        }
        _ => None,
    }
}

/// A slider's node at every position seen from its guide frozen at position 0 (its
/// positions themselves on the ground): `O_0 + R(−θ_j)(S_j − O_j)`, `O` a node of the guide
/// of its own, `θ` the guide's rotations; `track(name)` gives a node's positions.
fn in_guide_frame(
    s: &Value,
    sliders: &[SliderOut],
    x: &SliderOut,
    track: &dyn Fn(&str) -> Vec<P>,
    theta: &[f64],
) -> Vec<P> {
    let p = track(&x.node);
    let Some(origin) = own_nodes(s, sliders, x.guide).first().map(|o| track(o)) else {
        return p;
    };
    p.iter()
        .zip(&origin)
        .zip(theta)
        .map(|((q, o), &t)| {
            let d = sub(*q, *o);
            let (c, sn) = (t.cos(), t.sin());
            (
                origin[0].0 + d.0 * c + d.1 * sn,
                origin[0].1 - d.0 * sn + d.1 * c,
            )
        })
        .collect()
}

/// A watched angle's guide normals: `(the slider's node, the unit normal)` per line that is
/// one, each normal to that slider's direction and at one of the angle's `through`. A line
/// runs along a normal exactly when its `through` is a slider's node and the joint a node of
/// that slider's block (the block carries the force across its guide), on either side or
/// both (`guide_normals`, in the order of `through`); the file must say so for each.
fn guide_normals<'a>(
    w: &'a Value,
    s: &Value,
    sliders: &[SliderOut],
) -> Result<Vec<(&'a str, P)>, String> {
    let through = |i: usize| w["through"][i].as_str().unwrap();
    let slider_at = |t: &str| sliders.iter().find(|x| x.node == t);
    let normals: Vec<(&str, P)> = if w.get("guide_normals").is_some() {
        let pair: Vec<(&str, P)> = (0..2)
            .map(|i| (through(i), pt(&w["guide_normals"][i])))
            .collect();
        let given = w.get("guide_normal").map(pt);
        if !given.is_some_and(|g| pair.iter().any(|(_, n)| *n == g)) {
            return Err(format!("{w}: guide_normal is not one of guide_normals"));
        }
        pair
    } else if w.get("guide_normal").is_some() {
        let n = pt(&w["guide_normal"]);
        // The `through` whose slider's guide it is normal to (both may be sliders' nodes).
        let (t, _) = (0..2)
            .filter_map(|i| slider_at(through(i)).map(|x| (through(i), x)))
            .min_by(|a, b| {
                let along = |x: &SliderOut| (n.0 * x.direction.0 + n.1 * x.direction.1).abs();
                along(a.1).total_cmp(&along(b.1))
            })
            .ok_or_else(|| format!("{w}: a guide normal through no slider"))?;
        vec![(t, n)]
    } else {
        Vec::new()
    };
    for &(t, n) in &normals {
        let x = slider_at(t).ok_or_else(|| format!("{w}: a guide normal at {t}, no slider"))?;
        let along = n.0 * x.direction.0 + n.1 * x.direction.1;
        if along.abs() > 1e-12 || (norm(n) - 1.0).abs() > 1e-12 {
            return Err(format!("{w}: not the unit normal of {t}'s guide"));
        }
    }
    // Which lines must be normals, from the bodies alone.
    let joint = w["joint"].as_str().unwrap();
    let block_has = |x: &SliderOut| {
        s["bodies"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b["id"].as_u64() == Some(u64::from(x.block)))
            .is_some_and(|b| strs(&b["nodes"]).contains(&joint))
    };
    for i in 0..2 {
        let expected = slider_at(through(i)).is_some_and(block_has);
        if expected != normals.iter().any(|(t, _)| *t == through(i)) {
            return Err(format!(
                "{w}: the line to {} is {}a guide normal in the file",
                through(i),
                if expected { "not " } else { "" }
            ));
        }
    }
    Ok(normals)
}

/// A watched angle's signed angle at `o` from the line to `a` to the line to `b`, a line
/// being a guide normal (`normals`, each turned by its guide's rotation `turns`) where one
/// stands in for it.
fn watched_angle(
    (o, a, b): (P, (&str, P), (&str, P)),
    normals: &[(&str, P)],
    turns: &[f64],
) -> f64 {
    let end = |(name, p): (&str, P)| match normals.iter().position(|(t, _)| *t == name) {
        Some(k) => {
            let (n, t) = (normals[k].1, turns[k]);
            (
                o.0 + n.0 * t.cos() - n.1 * t.sin(),
                o.1 + n.0 * t.sin() + n.1 * t.cos(),
            )
        }
        None => p,
    };
    let (pa, pb) = (end(a), end(b));
    wrap(angle(sub(pb, o)) - angle(sub(pa, o)))
}

/// Checks one solution; returns a description of the first failure.
fn check_solution(task: &Task, alt: &Value, s: &Value, l_min: f64) -> Result<(), String> {
    let nodes: std::collections::HashMap<&str, Vec<P>> = s["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| {
            (
                n["name"].as_str().unwrap(),
                n["positions"].as_array().unwrap().iter().map(pt).collect(),
            )
        })
        .collect();
    let npos = task.guided[0].2.len();
    let tol = 1e-8;
    // Sliders: a prismatic joint's node is a point of its block, not of its guide, so the
    // guide's rigidity test skips it; a block whose nodes all coincide (its pin at the
    // slider node) turns with its guide.
    let sliders = sliders_of(s);
    let off_guide = |body: u32, n: &str| sliders.iter().any(|x| x.guide == body && x.node == n);
    // Rigid bodies: every node pair keeps its length and turns by the body's rotation.
    let mut rotation_of: std::collections::HashMap<u32, Vec<f64>> = Default::default();
    for b in s["bodies"].as_array().unwrap() {
        let id = b["id"].as_u64().unwrap() as u32;
        let names: Vec<&str> = strs(&b["nodes"])
            .into_iter()
            .filter(|n| !off_guide(id, n))
            .collect();
        let mut rot: Option<Vec<f64>> = None;
        for (i, a) in names.iter().enumerate() {
            for bname in &names[i + 1..] {
                let (pa, pb) = (&nodes[a], &nodes[bname]);
                let d0 = sub(pb[0], pa[0]);
                for j in 0..npos {
                    if (norm(sub(pb[j], pa[j])) - norm(d0)).abs() > tol * (1.0 + norm(d0)) {
                        return Err(format!(
                            "body {id}: {a}-{bname} changes length at position {j}"
                        ));
                    }
                }
                if norm(d0) < 1e-9 {
                    continue;
                }
                let r: Vec<f64> = (0..npos)
                    .map(|j| wrap(angle(sub(pb[j], pa[j])) - angle(d0)))
                    .collect();
                match &rot {
                    None => rot = Some(r),
                    Some(r0) => {
                        if r0.iter().zip(&r).any(|(x, y)| wrap(x - y).abs() > 1e-7) {
                            return Err(format!("body {id} does not turn rigidly ({a}-{bname})"));
                        }
                    }
                }
            }
        }
        if b["role"].as_str() == Some("ground") {
            for n in &names {
                if nodes[n].iter().any(|p| norm(sub(*p, nodes[n][0])) > 1e-9) {
                    return Err(format!("ground node {n} moves"));
                }
            }
            rot = Some(vec![0.0; npos]);
        }
        if let Some(r) = rot {
            rotation_of.insert(id, r);
        }
    }
    for x in &sliders {
        // A guide with one node of its own (the inverted slider-crank's sleeve, pinned to
        // the ground) turns with its block.
        // A pivoted cylinder's barrel turns with its axis from the trunnion.
        let axis = || {
            let p0 = |n: &str| nodes[n][0];
            let (g, x) = cylinder_axis(s, &sliders, x, &p0)?;
            let (g, x) = (&nodes[g.as_str()], &nodes[x.as_str()]);
            let d0 = sub(x[0], g[0]);
            Some(
                (0..npos)
                    .map(|j| wrap(angle(sub(x[j], g[j])) - angle(d0)))
                    .collect(),
            )
        };
        let Some(guide) = rotation_of
            .get(&x.guide)
            .or(rotation_of.get(&x.block))
            .cloned()
            .or_else(axis)
        else {
            return Err(format!("slider {}: neither body turns observably", x.node));
        };
        rotation_of.entry(x.guide).or_insert_with(|| guide.clone());
        match rotation_of.get(&x.block) {
            Some(r) if r.iter().zip(&guide).any(|(a, g)| wrap(a - g).abs() > 1e-7) => {
                return Err(format!("block {} does not turn with its guide", x.block));
            }
            Some(_) => {}
            None => {
                rotation_of.insert(x.block, guide);
            }
        }
    }
    for b in s["bodies"].as_array().unwrap() {
        if !rotation_of.contains_key(&(b["id"].as_u64().unwrap() as u32)) {
            return Err(format!("body {} has no two distinct nodes", b["id"]));
        }
    }
    // The task: guided points and body rotations.
    for (id, node, pos, rot) in &task.guided {
        for j in 0..npos {
            if norm(sub(nodes[node.as_str()][j], pos[j])) > 1e-9 {
                return Err(format!("guided point {node} misses position {j}"));
            }
            if wrap(rotation_of[id][j] - rot[j]).abs() > 1e-7 {
                return Err(format!("body {id} misses its rotation at position {j}"));
            }
        }
    }
    // Joints: a node each, on both its bodies, no node shared by two joints.
    let mut seen = std::collections::HashSet::new();
    for j in s["joints"].as_array().unwrap() {
        let node = j["node"].as_str().unwrap();
        if !seen.insert(node) {
            return Err(format!("two joints share node {node}"));
        }
        for b in j["bodies"].as_array().unwrap() {
            let body = s["bodies"]
                .as_array()
                .unwrap()
                .iter()
                .find(|x| x["id"] == *b)
                .unwrap();
            if !body["nodes"].as_array().unwrap().iter().any(|n| n == node) {
                return Err(format!("joint {node} is not a node of body {b}"));
            }
        }
    }
    // The violations it reports.
    let v = &s["violations"];
    let mut q_l = 0.0;
    let mut size = 0.0;
    for b in s["bodies"].as_array().unwrap() {
        let names: Vec<&str> = strs(&b["nodes"]);
        // A slider's node is in no pair (it is no point of its guide, and sits on its
        // block's pin).
        let paired: Vec<&str> = names
            .iter()
            .copied()
            .filter(|n| !sliders.iter().any(|x| x.node == *n))
            .collect();
        for (i, a) in paired.iter().enumerate() {
            for c in &paired[i + 1..] {
                q_l += (l_min - norm(sub(nodes[c][0], nodes[a][0]))).max(0.0);
            }
        }
        if b["role"].as_str() != Some("ground") {
            size += mst(&names.iter().map(|n| nodes[n][0]).collect::<Vec<_>>());
        }
    }
    // A guide counts by its stroke range (over the positions) plus the block's length, L_min;
    // a stroke range below L_min is a shortfall.
    for x in &sliders {
        let p = in_guide_frame(
            s,
            &sliders,
            x,
            &|n| nodes[n].clone(),
            &rotation_of[&x.guide],
        );
        let along: Vec<f64> = p
            .iter()
            .map(|q| (q.0 - p[0].0) * x.direction.0 + (q.1 - p[0].1) * x.direction.1)
            .collect();
        let range = along.iter().copied().fold(f64::MIN, f64::max)
            - along.iter().copied().fold(f64::MAX, f64::min);
        if (x.block_length - l_min).abs() > 1e-12 * l_min {
            return Err(format!("block {} is not L_min long", x.block));
        }
        size += range + x.block_length;
        q_l += (l_min - range).max(0.0);
    }
    let q_a = s["joints"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|j| {
            // A floating joint's region is also its disc (the TOML's location and radius,
            // which the floating-pivot test checks `float` against).
            let disc = j.get("float").map(|f| {
                let c = &f["location"];
                let c = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
                (c, f["radius"].as_f64().unwrap())
            });
            nodes[j["node"].as_str().unwrap()].iter().map(move |p| {
                let excess = disc.map_or(0.0, |(c, r)| (norm(sub(*p, c)) - r).max(0.0));
                outer(&task.polygon, *p).max(excess)
            })
        })
        .fold(0.0, f64::max);
    // q_T along the motion: per counted watched angle (at `joint`, between the lines to
    // the two `through` joints), the largest distance outside the admissible interval of
    // the reference's side, over the trajectory samples and the precision positions.
    let pi = std::f64::consts::PI;
    let traj = &s["trajectories"];
    let names = node_names(s);
    let sample = |name: &str, k: usize| -> P {
        let i = names.iter().position(|n| *n == name).unwrap();
        let p = &traj["positions"][i][k];
        (p[0].as_f64().unwrap(), p[1].as_f64().unwrap())
    };
    let samples = traj["input_deg"].as_array().map_or(0, Vec::len);
    let input_nodes: Vec<&str> = s["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .find(|b| b["id"] == task.input_body)
        .map_or(Vec::new(), |b| strs(&b["nodes"]));
    let mut q_t = 0.0;
    for w in s["transmission_joints"].as_array().unwrap() {
        // Uncounted exactly when one of its two links is the input link.
        let on_input = input_nodes.contains(&w["joint"].as_str().unwrap())
            && (0..2).any(|k| input_nodes.contains(&w["through"][k].as_str().unwrap()));
        if (w["counted"] == true) == on_input {
            return Err(format!("watched angle {w} counted wrongly"));
        }
        if w["counted"] != true {
            continue;
        }
        let (o, a, b) = (
            w["joint"].as_str().unwrap(),
            w["through"][0].as_str().unwrap(),
            w["through"][1].as_str().unwrap(),
        );
        let normals = guide_normals(w, s, &sliders)?;
        // Each guide's rotation at a position and at a sample (0 on the ground).
        let turns: Vec<_> = normals
            .iter()
            .map(|(slider, _)| guide_turn(s, &sliders, slider))
            .collect();
        let turns_at = |at: &dyn Fn(&str) -> P| turns.iter().map(|f| f(at)).collect::<Vec<_>>();
        // The signed angle from o → a to o → b; at a block's pin, the line to the slider's
        // node is the guide's normal, turned with the guide.
        let at_position = |j: usize| {
            let t = turns_at(&|n| nodes[n][j]);
            watched_angle(
                (nodes[o][j], (a, nodes[a][j]), (b, nodes[b][j])),
                &normals,
                &t,
            )
        };
        let sign = if at_position(0) < 0.0 { -1.0 } else { 1.0 };
        let outside = |p: f64| {
            let s = sign * p;
            (task.delta - s).max(0.0) + (s - (pi - task.delta)).max(0.0)
        };
        let along = (0..samples).map(|k| {
            let t = turns_at(&|n| sample(n, k));
            outside(watched_angle(
                (sample(o, k), (a, sample(a, k)), (b, sample(b, k))),
                &normals,
                &t,
            ))
        });
        let worst = (0..npos)
            .map(|j| outside(at_position(j)))
            .chain(along)
            .fold(0.0, f64::max);
        q_t += worst;
    }
    let close = |a: f64, b: f64, what: &str| {
        if (a - b).abs() > 1e-7 * (1.0 + b.abs()) {
            Err(format!("{what}: file says {a}, recomputed {b}"))
        } else {
            Ok(())
        }
    };
    close(v["min_length"].as_f64().unwrap(), q_l, "min_length")?;
    close(v["space"].as_f64().unwrap(), q_a, "space")?;
    close(v["transmission"].as_f64().unwrap(), q_t, "transmission")?;
    // The smallest transmission angle it reports is the folded angle over the samples.
    if let Some(t) = s["min_transmission_deg"].as_f64() {
        let mut smallest = f64::INFINITY;
        for w in s["transmission_joints"].as_array().unwrap() {
            if w["counted"] != true {
                continue;
            }
            let normals = guide_normals(w, s, &sliders)?;
            let turns: Vec<_> = normals
                .iter()
                .map(|(slider, _)| guide_turn(s, &sliders, slider))
                .collect();
            let (o, a, b) = (
                w["joint"].as_str().unwrap(),
                w["through"][0].as_str().unwrap(),
                w["through"][1].as_str().unwrap(),
            );
            for k in 0..samples {
                let t: Vec<f64> = turns.iter().map(|f| f(&|n| sample(n, k))).collect();
                let m = watched_angle(
                    (sample(o, k), (a, sample(a, k)), (b, sample(b, k))),
                    &normals,
                    &t,
                )
                .abs();
                smallest = smallest.min(m.min(pi - m).to_degrees());
            }
        }
        close(t, smallest, "min_transmission_deg")?;
    }
    close(s["size"].as_f64().unwrap(), size, "size")?;
    let f = size
        + task.lambda_max / (2.0 * task.c_h) * q_l
        + task.lambda_max / 2.0 * q_t
        + task.lambda_max / task.c_h * q_a;
    close(s["fitness"].as_f64().unwrap(), f, "fitness")?;
    // Bounds are lower bounds of what any solution reaches.
    for k in ["min_length", "transmission", "space"] {
        if alt["bounds"][k].as_f64().unwrap() > v[k].as_f64().unwrap() + 1e-9 {
            return Err(format!("bound of {k} above the solution's value"));
        }
    }
    // Input angles start at 0.
    if s["input"]["angles_deg"][0].as_f64() != Some(0.0) {
        return Err("input.angles_deg[0] is not 0".into());
    }
    Ok(())
}

#[test]
fn every_flap_tab_solution_recomputes_from_the_files() {
    let r = flap_tab_results();
    let t = task(&example("flap-tab.toml"));
    assert_eq!(r["schema"], "linksyn.results/1");
    assert!(
        (r["l_min"].as_f64().unwrap() - t.c_h / 10.0).abs() < 1e-12,
        "l_min = C_H/10"
    );
    let alts = r["alternatives"].as_array().unwrap();
    assert_eq!(alts.len(), 100, "every occurrence listed");
    let mut solutions = 0;
    for a in alts {
        let st = a["status"].as_str().unwrap();
        assert!(["sized", "not-decomposable", "no-real-solution"].contains(&st));
        if st == "sized" {
            assert!(!a["solutions"].as_array().unwrap().is_empty());
        }
        // A defective solution never ranks above a defect-free one.
        let free: Vec<bool> = a["solutions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["defects"].as_array().unwrap().is_empty())
            .collect();
        assert!(
            free.windows(2).all(|w| w[0] || !w[1]),
            "alternative {}",
            a["id"]
        );
        for s in a["solutions"].as_array().unwrap() {
            check_solution(&t, a, s, r["l_min"].as_f64().unwrap())
                .unwrap_or_else(|e| panic!("alternative {} rank {}: {e}", a["id"], s["rank"]));
            solutions += 1;
        }
    }
    assert!(solutions >= 10, "the flap-tab has sized alternatives");
    // Every decomposable occurrence is sized (the eq. (5) eight-bar among them).
    assert!(alts.iter().any(|a| a["id"] == 22 && a["status"] == "sized"));
    // Alternatives with a defect-free best solution come first.
    let firsts: Vec<bool> = alts
        .iter()
        .filter_map(|a| a["solutions"].as_array().unwrap().first())
        .map(|s| s["defects"].as_array().unwrap().is_empty())
        .collect();
    assert!(firsts.windows(2).all(|w| w[0] || !w[1]));
}

/// Every violation of a solution zero, and its motion defect-free.
fn assert_met(s: &Value) {
    for k in ["min_length", "transmission", "space"] {
        assert_eq!(s["violations"][k].as_f64(), Some(0.0), "{k}");
    }
    assert!(
        s["defects"].as_array().unwrap().is_empty(),
        "{:?}",
        s["defects"]
    );
}

/// The V1 four-bar task with an allowed space around the linkage: all three violations 0.
#[test]
fn four_bar_task_is_solved_with_zero_violation() {
    let out = scratch("fourbar");
    synth(&example("fourbar-v1.toml"), &out, &[]);
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let a = &r["alternatives"][0];
    assert_eq!(a["status"], "sized");
    let s = &a["solutions"][0];
    assert_met(s);
    check_solution(
        &task(&example("fourbar-v1.toml")),
        a,
        s,
        r["l_min"].as_f64().unwrap(),
    )
    .unwrap();
}

/// The same seed gives byte-identical results.json whatever --jobs.
#[test]
fn results_do_not_depend_on_jobs() {
    let (a, b) = (scratch("jobs1"), scratch("jobs2"));
    synth(
        &example("flap-tab.toml"),
        &a,
        &["--limit", LIMIT, "--jobs", "1"],
    );
    synth(
        &example("flap-tab.toml"),
        &b,
        &["--limit", LIMIT, "--jobs", "2"],
    );
    assert_eq!(
        std::fs::read(a.join("results.json")).unwrap(),
        std::fs::read(b.join("results.json")).unwrap()
    );
}

/// An interrupted run (its journal cut after a few alternatives, the last line half
/// written) resumed with --resume ends with the same results.json as an uninterrupted run.
#[test]
fn resume_after_an_interruption_gives_the_same_results() {
    let full = flap_tab_small();
    let cut = scratch("resume-cut");
    std::fs::create_dir_all(&cut).unwrap();
    let journal = std::fs::read_to_string(full.join("journal.jsonl")).unwrap();
    let lines: Vec<&str> = journal.lines().collect();
    let mut partial = lines[..6].join("\n");
    partial.push('\n');
    partial.push_str(&lines[6][..lines[6].len() / 2]);
    std::fs::write(cut.join("journal.jsonl"), partial).unwrap();
    let o = synth(
        &example("flap-tab.toml"),
        &cut,
        &["--limit", LIMIT, "--resume"],
    );
    assert!(
        String::from_utf8_lossy(&o.stderr).contains(
            "incomplete (its checksum does not match); its alternative is computed again"
        )
    );
    assert_eq!(
        std::fs::read(full.join("results.json")).unwrap(),
        std::fs::read(cut.join("results.json")).unwrap()
    );
    // A journal of another run is refused.
    let other = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args([
            "synth",
            example("flap-tab.toml").to_str().unwrap(),
            "--out",
            cut.to_str().unwrap(),
            "--limit",
            LIMIT,
            "--seed",
            "7",
            "--resume",
        ])
        .output()
        .unwrap();
    assert_eq!(other.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&other.stderr).contains("belongs to another run"));
}

/// Issue 14: a journal holding *sized* alternatives (hundreds of floats each) resumes to a
/// byte-identical results.json: every float must round-trip through the journal exactly.
#[test]
fn resume_with_sized_alternatives_in_the_journal_is_byte_identical() {
    let full = flap_tab_full();
    let journal = std::fs::read_to_string(full.join("journal.jsonl")).unwrap();
    let lines: Vec<&str> = journal.lines().collect();
    // The header, then only the sized alternatives: every other one is redone.
    let mut kept = vec![lines[0]];
    kept.extend(
        lines[1..]
            .iter()
            .filter(|l| l.contains("\"status\":\"sized\"")),
    );
    assert!(
        kept.len() > 10,
        "the journal should hold sized alternatives"
    );
    let cut = scratch("resume-sized");
    std::fs::create_dir_all(&cut).unwrap();
    std::fs::write(cut.join("journal.jsonl"), kept.join("\n") + "\n").unwrap();
    synth(&example("flap-tab.toml"), &cut, &["--resume"]);
    assert!(
        std::fs::read(full.join("results.json")).unwrap()
            == std::fs::read(cut.join("results.json")).unwrap(),
        "results.json after --resume differs from the uninterrupted run"
    );
}

/// simulate and export work from results.json alone.
#[test]
fn simulate_and_export_a_solution() {
    let r = flap_tab_results();
    let dir = scratch("sim");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("results.json");
    std::fs::write(&path, serde_json::to_string(r).unwrap()).unwrap();
    let a = &r["alternatives"][0];
    let id = a["id"].to_string();
    let csv = dir.join("motion.csv");
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args([
            "simulate",
            path.to_str().unwrap(),
            "--alternative",
            &id,
            "--solution",
            "1",
            "--csv",
            csv.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    let free = a["solutions"][0]["defects"].as_array().unwrap().is_empty();
    assert_eq!(
        text.contains("defects: none"),
        free,
        "the same verdict as the file: {text}"
    );
    let header = std::fs::read_to_string(&csv).unwrap();
    assert!(header.starts_with("input_deg,") && header.lines().count() > 10);
    let dxf = dir.join("m.dxf");
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args([
            "export",
            path.to_str().unwrap(),
            "--alternative",
            &id,
            "--dxf",
            dxf.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let d = std::fs::read_to_string(&dxf).unwrap();
    assert!(d.contains("CIRCLE") && d.contains("LINE") && d.trim_end().ends_with("EOF"));
    // PNG of the continuous trajectories, with the bundled font.
    let png = dir.join("t.png");
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args([
            "export",
            path.to_str().unwrap(),
            "--alternative",
            &id,
            "--trajectories",
            "--png",
            png.to_str().unwrap(),
        ])
        .arg("--problem")
        .arg(example("flap-tab.toml"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(&std::fs::read(&png).unwrap()[..8], b"\x89PNG\r\n\x1a\n");
    // Errors: an unknown alternative.
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args(["simulate", path.to_str().unwrap(), "--alternative", "9999"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("no alternative 9999"));
}

/// Ctrl-C (SIGINT) or SIGTERM during a run: the process stops cleanly (exit 130) with a valid partial
/// results.json (`"complete": false`), and `--resume` finishes it with the results of an
/// uninterrupted run, byte for byte.
#[cfg(unix)]
#[test]
fn sigint_and_sigterm_leave_valid_partial_results_and_resume_is_byte_identical() {
    let uninterrupted = std::fs::read(flap_tab_small().join("results.json")).unwrap();
    // Ctrl-C early, SIGTERM (what timeout, Slurm and Kubernetes send) later, when the journal
    // already holds sized alternatives (the first is alternative 0), on the first [`LIMIT`]
    // occurrences.
    for (signal, lines) in [("INT", 3), ("TERM", 6), ("TERM", 10)] {
        let out = scratch(&format!("signal-{signal}-{lines}"));
        let mut child = Command::new(env!("CARGO_BIN_EXE_linksyn"))
            .args([
                "synth",
                example("flap-tab.toml").to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
                "--jobs",
                "1",
                "--limit",
                LIMIT,
            ])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Wait until some alternatives are in the journal, then signal.
        let journal = out.join("journal.jsonl");
        let t = std::time::Instant::now();
        while std::fs::read_to_string(&journal).map_or(0, |j| j.lines().count()) < lines
            && t.elapsed().as_secs() < 120
        {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        let kill = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(kill.success());
        let status = child.wait().unwrap();
        let partial: Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap())
                .unwrap();
        if status.code() == Some(130) {
            assert_eq!(partial["complete"], false, "SIG{signal}");
            assert!(partial["alternatives"].as_array().unwrap().len() < 12);
        } else {
            assert!(
                status.success(),
                "SIG{signal}: the run either finished or was interrupted: {status:?}"
            );
        }
        synth(
            &example("flap-tab.toml"),
            &out,
            &["--limit", LIMIT, "--resume"],
        );
        assert!(
            std::fs::read(out.join("results.json")).unwrap() == uninterrupted,
            "SIG{signal} after {lines} journal lines: resumed results.json differs from the uninterrupted one"
        );
    }
}

/// No solution reported defect-free is found defective by a second simulation with other
/// settings: Newton's method only (no closed forms), a four times finer step, built here
/// from the file's bodies, nodes and input joint.
#[test]
fn defect_free_solutions_stay_defect_free_under_a_finer_newton_simulation() {
    use linksyn_kinematics::Complex;
    use linksyn_kinematics::position::{
        BodyDef, InputJoint, Linkage, Method, SimOptions, SolverOptions, Target, simulate,
    };
    let r = flap_tab_results();
    let mut checked = 0;
    for a in r["alternatives"].as_array().unwrap() {
        for s in a["solutions"].as_array().unwrap() {
            if !s["defects"].as_array().unwrap().is_empty() {
                continue;
            }
            let names = node_names(s);
            let idx = |n: &str| names.iter().position(|m| *m == n).unwrap();
            let bodies: Vec<BodyDef> = s["bodies"]
                .as_array()
                .unwrap()
                .iter()
                .map(|b| {
                    BodyDef::new(
                        &b["nodes"]
                            .as_array()
                            .unwrap()
                            .iter()
                            .map(|n| idx(n.as_str().unwrap()))
                            .collect::<Vec<_>>(),
                    )
                })
                .collect();
            let body = |id: &Value| {
                s["bodies"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .position(|b| b["id"] == *id)
                    .unwrap()
            };
            let input = s["input"]["joint"].as_str().unwrap();
            let joint = s["joints"]
                .as_array()
                .unwrap()
                .iter()
                .find(|j| j["node"] == input)
                .unwrap();
            let linkage = Linkage {
                bodies,
                nodes: names.len(),
                ground: s["bodies"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .position(|b| b["role"] == "ground")
                    .unwrap(),
                input: InputJoint {
                    node: idx(input),
                    body_a: body(&joint["bodies"][0]),
                    body_b: body(&joint["bodies"][1]),
                },
                coupled: Vec::new(),
                sliders: Vec::new(),
            };
            let pos = |k: usize, j: usize| {
                let p = &s["nodes"][k]["positions"][j];
                Complex::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap())
            };
            let reference: Vec<Complex> = (0..names.len()).map(|k| pos(k, 0)).collect();
            let angles = s["input"]["angles_deg"].as_array().unwrap();
            let targets: Vec<Target> = (1..angles.len())
                .map(|j| Target {
                    input: angles[j].as_f64().unwrap().to_radians(),
                    expected: (0..names.len()).map(|k| (k, pos(k, j))).collect(),
                })
                .collect();
            let options = SimOptions {
                step: 0.5f64.to_radians(),
                solver: SolverOptions {
                    method: Method::Newton,
                    ..SolverOptions::default()
                },
                ..SimOptions::default()
            };
            let report = simulate(&linkage, &reference, &targets, &options).unwrap();
            assert!(
                report.defect_free(),
                "alternative {} rank {}: {:?}",
                a["id"],
                s["rank"],
                report.defects
            );
            checked += 1;
        }
    }
    assert!(checked > 0, "some flap-tab solution is defect-free");
}

/// Issue 14: `--out` into a directory holding an earlier run is refused (nothing touched)
/// unless `--resume` or `--force`; `--force` clears linksyn's files of the earlier run (no
/// stale drawings) and leaves other files alone.
#[test]
fn out_directory_of_another_run_is_refused_unless_resume_or_force() {
    let out = scratch("out-refused");
    synth(&example("fourbar-v1.toml"), &out, &[]);
    let before = std::fs::read(out.join("results.json")).unwrap();
    std::fs::write(out.join("alt-99-rank-1-pos-0.svg"), "stale").unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let again = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args([
            "synth",
            example("fourbar-v1.toml").to_str().unwrap(),
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(again.status.code(), Some(2));
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(
        err.contains("earlier run") && err.contains("--force"),
        "{err}"
    );
    assert_eq!(std::fs::read(out.join("results.json")).unwrap(), before);
    assert!(out.join("alt-99-rank-1-pos-0.svg").exists());

    synth(&example("fourbar-v1.toml"), &out, &["--force"]);
    assert!(
        !out.join("alt-99-rank-1-pos-0.svg").exists(),
        "stale drawing left"
    );
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    assert_eq!(std::fs::read(out.join("results.json")).unwrap(), before);
    synth(&example("fourbar-v1.toml"), &out, &["--resume"]);
    assert_eq!(std::fs::read(out.join("results.json")).unwrap(), before);
}

/// Issue 14: journal lines are checksummed; a damaged line (altered, invalid UTF-8) and a
/// line of an alternative outside the run are named by line number and skipped, and their
/// alternatives recomputed: the resumed results.json is the uninterrupted one.
#[test]
fn damaged_journal_lines_are_skipped_and_recomputed() {
    let full = flap_tab_small();
    let journal = std::fs::read(full.join("journal.jsonl")).unwrap();
    let mut lines: Vec<Vec<u8>> = journal.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
    // Line 3: a digit changed (the checksum no longer matches).
    let pos = lines[2].iter().rposition(|b| b.is_ascii_digit()).unwrap();
    lines[2][pos] = if lines[2][pos] == b'9' {
        b'8'
    } else {
        lines[2][pos] + 1
    };
    // Line 4: three bytes of invalid UTF-8.
    lines[3].splice(10..10, [0xff, 0xfe, 0xfd]);
    // An extra line with a valid checksum for an alternative that is not in the run.
    let alien = String::from_utf8(lines[4].clone()).unwrap();
    let (_, json) = alien.split_once(' ').unwrap();
    let mut v: serde_json::Value = serde_json::from_str(json).unwrap();
    v["id"] = serde_json::json!(12345);
    let text = serde_json::to_string(&v).unwrap();
    let sum: String = <sha2::Sha256 as sha2::Digest>::digest(text.as_bytes())
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    lines.insert(5, format!("{sum} {text}").into_bytes());
    let cut = scratch("journal-damaged");
    std::fs::create_dir_all(&cut).unwrap();
    std::fs::write(cut.join("journal.jsonl"), lines.join(&b'\n')).unwrap();
    let o = synth(
        &example("flap-tab.toml"),
        &cut,
        &["--limit", LIMIT, "--resume"],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("line 3 is damaged"), "{err}");
    assert!(err.contains("line 4 is not valid UTF-8"), "{err}");
    assert!(err.contains("line 6 holds alternative 12345"), "{err}");
    let results = std::fs::read(cut.join("results.json")).unwrap();
    assert_eq!(std::fs::read(full.join("results.json")).unwrap(), results);
    let r: serde_json::Value = serde_json::from_slice(&results).unwrap();
    assert_eq!(r["complete"], true);
    assert_eq!(r["alternatives"].as_array().unwrap().len(), 12);
}

/// Issue 14: `--jobs` beyond the cores is refused unless `--oversubscribe`.
#[test]
fn jobs_beyond_the_cores_are_refused() {
    let out = scratch("jobs-refused");
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args([
            "synth",
            example("fourbar-v1.toml").to_str().unwrap(),
            "--jobs",
            "5000",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--oversubscribe"));
    assert!(!out.exists());
    synth(
        &example("fourbar-v1.toml"),
        &out,
        &["--jobs", "3", "--oversubscribe"],
    );
}

/// Issue 15: the build sheet (`export --csv`) lists every pair of nodes of each link with its
/// length, equal at every precision position to the distance recomputed from results.json
/// (the links are rigid), the ground pivots and the input angles; synth writes ranking.csv.
#[test]
fn build_sheet_lengths_match_the_results_at_every_position() {
    let out = scratch("build-sheet");
    synth(&example("fourbar-v1.toml"), &out, &[]);
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let alt = &r["alternatives"][0];
    let sol = &alt["solutions"][0];
    let csv_path = out.join("sheet.csv");
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args(["export", out.join("results.json").to_str().unwrap()])
        .args(["--alternative", &alt["id"].to_string(), "--csv"])
        .arg(&csv_path)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&csv_path).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "item,link,link_name,node_a,node_b,position,value,x,y"
    );
    let node = |name: &str| {
        sol["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|n| n["name"] == name)
            .unwrap()["positions"]
            .as_array()
            .unwrap()
            .iter()
            .map(pt)
            .collect::<Vec<P>>()
    };
    let (mut lengths, mut pivots, mut angles) = (0, 0, 0);
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        match f[0] {
            "length" => {
                let (a, b) = (node(f[3]), node(f[4]));
                let l: f64 = f[6].parse().unwrap();
                for (p, q) in a.iter().zip(&b) {
                    assert!((norm(sub(*p, *q)) - l).abs() < 1e-9, "{line}");
                }
                lengths += 1;
            }
            "pivot" => {
                let p = node(f[3])[0];
                assert_eq!(
                    (f[7].parse::<f64>().unwrap(), f[8].parse::<f64>().unwrap()),
                    p
                );
                pivots += 1;
            }
            "input_deg" => angles += 1,
            other => panic!("unknown row {other}"),
        }
    }
    // A four-bar: two pivots; the crank (1 pair), the rocker (1), the coupler (its two
    // joints and the guided point P: 3 pairs), the ground (1 pair: the pivot distance).
    assert_eq!((lengths, pivots, angles), (6, 2, 3));
    let ranking = std::fs::read_to_string(out.join("ranking.csv")).unwrap();
    assert!(ranking.starts_with("rank,alternative,links,status,topology,"));
    assert!(
        ranking.lines().nth(1).unwrap().contains(",four-bar,"),
        "{ranking}"
    );
}

/// Issue 15: `export` and `simulate` refuse a `--problem` other than the results' own.
#[test]
fn export_and_simulate_refuse_another_problem() {
    let out = scratch("other-problem");
    synth(&example("fourbar-v1.toml"), &out, &[]);
    let results = out.join("results.json");
    let edited = out.join("edited.toml");
    std::fs::write(
        &edited,
        std::fs::read_to_string(example("fourbar-v1.toml"))
            .unwrap()
            .replace("[4.4, 4.5]", "[4.5, 4.5]"),
    )
    .unwrap();
    for (problem, why) in [
        (example("flap-tab.toml"), "results are of problem"),
        (edited, "differs from the one the results were made from"),
    ] {
        for cmd in [vec!["export", "--png", "x.png"], vec!["simulate"]] {
            let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
                .arg(cmd[0])
                .arg(&results)
                .args(["--alternative", "0", "--problem"])
                .arg(&problem)
                .args(&cmd[1..])
                .current_dir(&out)
                .output()
                .unwrap();
            assert_eq!(o.status.code(), Some(2), "{cmd:?}");
            assert!(String::from_utf8_lossy(&o.stderr).contains(why), "{cmd:?}");
        }
    }
    assert!(!out.join("x.png").exists());
}

/// Issue 14: simulate and export validate the results file on read: a damaged solution or
/// another tool's file is one line naming the path, exit 2, nothing written, never a panic.
#[test]
fn damaged_results_files_are_refused_by_simulate_and_export() {
    let out = scratch("damaged-results");
    synth(&example("fourbar-v1.toml"), &out, &[]);
    let good: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let mut fewer = good.clone();
    fewer["alternatives"][0]["solutions"][0]["nodes"][0]["positions"]
        .as_array_mut()
        .unwrap()
        .pop();
    let mut no_angles = good.clone();
    no_angles["alternatives"][0]["solutions"][0]["input"]["angles_deg"] = serde_json::json!([]);
    let mut other_schema = good.clone();
    other_schema["schema"] = serde_json::json!("linksyn.results/9");
    let other_tool = serde_json::json!({"type": "FeatureCollection", "features": []});
    for (name, v) in [
        ("fewer", fewer),
        ("no-angles", no_angles),
        ("schema", other_schema),
        ("other-tool", other_tool),
    ] {
        let path = out.join(format!("{name}.json"));
        std::fs::write(&path, serde_json::to_string(&v).unwrap()).unwrap();
        let dxf = out.join(format!("{name}.dxf"));
        for args in [
            vec!["simulate".to_string()],
            vec![
                "export".into(),
                "--dxf".into(),
                dxf.to_str().unwrap().into(),
            ],
        ] {
            let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
                .arg(&args[0])
                .arg(&path)
                .args(["--alternative", "0"])
                .args(&args[1..])
                .output()
                .unwrap();
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{name} {args:?}: {err}");
            assert!(err.contains(path.to_str().unwrap()), "{name}: {err}");
            assert_eq!(err.trim().lines().count(), 1, "{name}: {err}");
        }
        assert!(!dxf.exists());
    }
}

/// The function-generation examples (issue 17), end to end and checked from the files:
/// V3's angle pairs are met by the rocker turning about O4 with every violation zero; the
/// two-flap generator's crank turns at the Chebyshev points of its x range (computed here)
/// and the structural error plots are written.
#[test]
fn function_generation_examples_are_met_from_the_files() {
    let out = scratch("function-v3");
    synth(&example("function-v3.toml"), &out, &[]);
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let s = &r["alternatives"][0]["solutions"][0];
    for k in ["min_length", "transmission", "space"] {
        assert_eq!(s["violations"][k].as_f64(), Some(0.0), "{k}");
    }
    assert_eq!(s["defects"].as_array().map(Vec::len), Some(0));
    let node = |name: &str| -> Vec<P> {
        let n = s["nodes"].as_array().unwrap().iter();
        let n = n.clone().find(|n| n["name"] == name).unwrap();
        n["positions"].as_array().unwrap().iter().map(pt).collect()
    };
    let (o4, b) = (node("O4")[0], node("J2_5"));
    for (j, psi) in [0.0f64, 50.0, 100.0].iter().enumerate() {
        let turned = wrap(angle(sub(b[j], o4)) - angle(sub(b[0], o4)));
        assert!((turned - psi.to_radians()).abs() < 1e-9, "position {j}");
    }

    let out = scratch("two-flap");
    synth(&example("two-flap-function.toml"), &out, &["--limit", "2"]);
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let alt = &r["alternatives"][0];
    let s = &alt["solutions"][0];
    let h = 3f64.sqrt() / 4.0;
    let cheb = [1.5 - h, 1.5, 1.5 + h];
    let angles: Vec<f64> = s["input"]["angles_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    for j in 0..3 {
        assert!((angles[j] - 60.0 * (cheb[j] - cheb[0])).abs() < 1e-9);
    }
    let errors = s["function_errors"].as_array().unwrap();
    assert_eq!(errors.len(), 2);
    for e in errors {
        let body = e["body"].as_u64().unwrap();
        let plot = out.join(format!(
            "alt-{}-rank-1-function-{body}.svg",
            alt["id"].as_u64().unwrap()
        ));
        let svg = std::fs::read_to_string(&plot).unwrap();
        assert!(svg.contains("<polyline") && svg.contains("structural error"));
    }
}

/// Path following through four and five points (issue 17): the four-bars of
/// `examples/path-4.toml` and `examples/path-5.toml` pass through every point to 1e-9,
/// recomputed here from results.json alone: each crank keeps its length about its fixed
/// pivot, and the coupler point placed by the coupler's two joints (its pose) lands on the
/// prescribed points read from the problem file.
#[test]
fn four_and_five_point_path_generators_pass_through_every_point() {
    for (name, n) in [("path-4", 4), ("path-5", 5)] {
        path_generator_passes_through_every_point(name, n);
    }
}

/// `examples/NAME.toml` synthesised with its own settings: the problem's path and the
/// results read back.
fn synth_example(name: &str) -> (PathBuf, Value) {
    let path = example(&format!("{name}.toml"));
    let out = scratch(name);
    synth(&path, &out, &[]);
    let text = std::fs::read_to_string(out.join("results.json")).unwrap();
    (path, serde_json::from_str(&text).unwrap())
}

/// The prescribed positions of the guided point of body 1 (the second body) of a problem
/// file, read with the toml crate.
fn guided_points(path: &Path) -> Vec<P> {
    let t: toml::Value = std::fs::read_to_string(path).unwrap().parse().unwrap();
    let b = &t["bodies"][1];
    let r0 = (
        b["reference"][0].as_float().unwrap(),
        b["reference"][1].as_float().unwrap(),
    );
    b["displacements"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            (
                r0.0 + d[0].as_float().unwrap(),
                r0.1 + d[1].as_float().unwrap(),
            )
        })
        .collect()
}

fn path_generator_passes_through_every_point(name: &str, n: usize) {
    let (path, r) = synth_example(name);
    let want = guided_points(&path);
    let alt = &r["alternatives"][0];
    assert_eq!(alt["status"], "sized");
    let sols = alt["solutions"].as_array().unwrap();
    assert!(!sols.is_empty());
    for s in sols {
        let node = |name: &str| -> Vec<P> {
            let n = s["nodes"].as_array().unwrap().iter();
            let n = n.clone().find(|n| n["name"] == name).unwrap();
            n["positions"].as_array().unwrap().iter().map(pt).collect()
        };
        let (j2, j3, p2, p3) = (node("J1_2"), node("J1_3"), node("P2"), node("P3"));
        for (joint, pivot) in [(&j2, &p2), (&j3, &p3)] {
            for j in 0..n {
                assert!(
                    norm(sub(pivot[j], pivot[0])) < 1e-12,
                    "a ground pivot moves"
                );
                let (l0, l) = (norm(sub(joint[0], pivot[0])), norm(sub(joint[j], pivot[j])));
                assert!((l - l0).abs() < 1e-9, "a crank changes length");
            }
        }
        let arm = sub(want[0], j2[0]);
        assert_eq!(want.len(), n);
        for j in 0..n {
            let th = angle(sub(j3[j], j2[j])) - angle(sub(j3[0], j2[0]));
            let (c, sn) = (th.cos(), th.sin());
            let p = (
                j2[j].0 + c * arm.0 - sn * arm.1,
                j2[j].1 + sn * arm.0 + c * arm.1,
            );
            assert!(
                norm(sub(p, want[j])) < 1e-9,
                "point {j} missed by {}",
                norm(sub(p, want[j]))
            );
        }
    }
}

/// Several inputs (issue 17): the five-bar of `examples/fivebar-two-inputs.toml` (a 2-DOF
/// problem, both cranks prescribed inputs with their timings) is sized and driven with both
/// cranks jointly, without defect. Recomputed here from results.json alone, by the
/// five-bar's closed form (two circles intersected): at every sample of the motion the two
/// cranks turned by the file's input angles place the couplers' joint where the
/// trajectories have it, and at the precision positions the path point, carried by the
/// coupler through its two joints, lands on the points of the problem file.
#[test]
fn a_two_input_five_bar_is_driven_jointly_through_its_positions() {
    let (path, r) = synth_example("fivebar-two-inputs");
    let want = guided_points(&path);
    let alts = r["alternatives"].as_array().unwrap();
    assert_eq!(alts.len(), 2, "the coupler next to either crank");
    for alt in alts {
        assert_eq!(alt["status"], "sized");
        for s in alt["solutions"].as_array().unwrap() {
            five_bar_solution_is_met(s, &want);
        }
    }
}

fn five_bar_solution_is_met(s: &Value, want: &[P]) {
    assert_eq!(
        s["defects"].as_array().map(Vec::len),
        Some(0),
        "{}",
        s["defects"]
    );
    let degrees = |v: &Value| -> Vec<f64> {
        let v = v.as_array().unwrap().iter();
        v.map(|x| x.as_f64().unwrap()).collect()
    };
    let (a_in, b_in) = (&s["input"], &s["further_inputs"][0]);
    assert_eq!(
        (a_in["joint"].as_str(), b_in["joint"].as_str()),
        (Some("OA"), Some("OB"))
    );
    // The problem's timings of crank A and crank B.
    for (got, prescribed) in [(&a_in, [0.0, 20.0, 45.0]), (&b_in, [0.0, -15.0, -35.0])] {
        let got = degrees(&got["angles_deg"]);
        assert!(
            got.iter()
                .zip(prescribed)
                .all(|(g, p)| (g - p).abs() < 1e-9),
            "{got:?}"
        );
    }
    let names = node_names(s);
    let at = |name: &str| names.iter().position(|n| *n == name).unwrap();
    let node0 = |name: &str| pt(&s["nodes"][at(name)]["positions"][0]);
    let bodies = s["bodies"].as_array().unwrap();
    let other_node = |of: &str| -> String {
        let body = bodies
            .iter()
            .find(|b| b["role"] == "actuator" && strs(&b["nodes"]).contains(&of))
            .unwrap();
        let other = strs(&body["nodes"]).into_iter().find(|n| *n != of).unwrap();
        other.to_string()
    };
    let (tip_a, tip_b) = (other_node("OA"), other_node("OB"));
    let joints = joint_nodes(s);
    let mid = *joints
        .iter()
        .find(|j| !["OA", "OB", tip_a.as_str(), tip_b.as_str()].contains(j))
        .unwrap();
    let (oa, ob, a0, b0, m0) = (
        node0("OA"),
        node0("OB"),
        node0(&tip_a),
        node0(&tip_b),
        node0(mid),
    );
    let (ra, rb) = (norm(sub(m0, a0)), norm(sub(m0, b0)));
    let side = |a: P, b: P, m: P| (b.0 - a.0) * (m.1 - a.1) - (b.1 - a.1) * (m.0 - a.0);
    let turn = |o: P, p: P, deg: f64| {
        let (c, sn) = (deg.to_radians().cos(), deg.to_radians().sin());
        let d = sub(p, o);
        (o.0 + c * d.0 - sn * d.1, o.1 + sn * d.0 + c * d.1)
    };
    // The couplers' joint by the closed form, on the reference's side of A_tip -> B_tip.
    let closed_form = |a_deg: f64, b_deg: f64| -> P {
        let (pa, pb) = (turn(oa, a0, a_deg), turn(ob, b0, b_deg));
        let l = norm(sub(pb, pa));
        let x = (ra * ra - rb * rb + l * l) / (2.0 * l);
        let h = (ra * ra - x * x).max(0.0).sqrt() * side(a0, b0, m0).signum();
        let u = (sub(pb, pa).0 / l, sub(pb, pa).1 / l);
        (pa.0 + x * u.0 - h * u.1, pa.1 + x * u.1 + h * u.0)
    };
    let tr = &s["trajectories"];
    let a_samples = degrees(&tr["input_deg"]);
    let b_samples = degrees(&tr["further_inputs_deg"][0]);
    assert!(a_samples.len() > 20);
    let traced = &tr["positions"][at(mid)];
    for (k, (a, b)) in a_samples.iter().zip(&b_samples).enumerate() {
        let m = closed_form(*a, *b);
        let d = norm(sub(m, pt(&traced[k])));
        assert!(
            d < 1e-7,
            "sample {k}: the couplers' joint is {d} off the closed form"
        );
    }
    // Jointly: between positions B turns in step with A.
    let a_pos = degrees(&a_in["angles_deg"]);
    let b_pos = degrees(&b_in["angles_deg"]);
    for (a, b) in a_samples.iter().zip(&b_samples) {
        let j = if *a <= a_pos[1] { 0 } else { 1 };
        let f = (a - a_pos[j]) / (a_pos[j + 1] - a_pos[j]);
        assert!((b - (b_pos[j] + f * (b_pos[j + 1] - b_pos[j]))).abs() < 1e-9);
    }
    // The path point: carried by the coupler (the guided body) through its two joints.
    let coupler = bodies.iter().find(|b| b["role"] == "guided").unwrap();
    let c_nodes = strs(&coupler["nodes"]);
    let pins: Vec<&str> = c_nodes
        .iter()
        .copied()
        .filter(|n| joints.contains(n))
        .collect();
    let p = *c_nodes.iter().find(|n| !joints.contains(n)).unwrap();
    let p0 = node0(p);
    for (j, target) in want.iter().enumerate() {
        // A coupler pin is the couplers' joint or a crank's tip.
        let pos = |name: &str| match name {
            n if n == mid => closed_form(a_pos[j], b_pos[j]),
            n if n == tip_a => turn(oa, a0, a_pos[j]),
            _ => turn(ob, b0, b_pos[j]),
        };
        let (q0, q1) = (node0(pins[0]), node0(pins[1]));
        let (w0, w1) = (pos(pins[0]), pos(pins[1]));
        let th = angle(sub(w1, w0)) - angle(sub(q1, q0));
        let here = turn((0.0, 0.0), sub(p0, q0), th.to_degrees());
        let placed = (w0.0 + here.0, w0.1 + here.1);
        let miss = norm(sub(placed, *target));
        assert!(miss < 1e-9, "position {j}: the path point misses by {miss}");
    }
}

/// A mixed problem (issue 17): the coupler's point of `examples/mixed-guidance-function.toml`
/// follows its path with the crank's timing while the output rocker generates its angle
/// pairs, both from one input. Recomputed from results.json and the problem file read
/// here: in every solution the path point, carried by the coupler through two of its
/// joints, lands on each prescribed point; every node of the output link turns about its
/// pivot by the prescribed rotations and every node of the crank about its own by the input
/// angles; the output is written `guided` with the task `function`. Several alternatives
/// meet every constraint without a motion defect.
#[test]
fn a_mixed_guidance_and_function_problem_meets_both_tasks() {
    let (path, r) = synth_example("mixed-guidance-function");
    let t: toml::Value = std::fs::read_to_string(&path).unwrap().parse().unwrap();
    let rotations = |body: usize| -> Vec<f64> {
        let r = t["bodies"][body]["rotations_deg"]
            .as_array()
            .unwrap()
            .iter();
        r.map(|x| x.as_float().unwrap().to_radians()).collect()
    };
    let (crank, output) = (rotations(2), rotations(3));
    let want = guided_points(&path);
    let mut clean = 0;
    for alt in r["alternatives"].as_array().unwrap() {
        for s in alt["solutions"].as_array().unwrap_or(&Vec::new()) {
            mixed_solution_meets_both_tasks(s, &want, &crank, &output);
            let zero = ["min_length", "transmission", "space"]
                .iter()
                .all(|k| s["violations"][k].as_f64() == Some(0.0));
            if zero && s["defects"].as_array().is_some_and(Vec::is_empty) {
                clean += 1;
            }
        }
    }
    assert!(
        clean >= 3,
        "{clean} solutions meet every constraint without a defect"
    );
}

fn mixed_solution_meets_both_tasks(s: &Value, want: &[P], crank: &[f64], output: &[f64]) {
    let node = |name: &str| -> Vec<P> {
        let n = s["nodes"].as_array().unwrap().iter();
        let n = n.clone().find(|n| n["name"] == name).unwrap();
        n["positions"].as_array().unwrap().iter().map(pt).collect()
    };
    let joints = joint_nodes(s);
    let bodies = s["bodies"].as_array().unwrap();
    let body = |id: u64| bodies.iter().find(|b| b["id"] == id).unwrap();
    for b in bodies {
        let task = if b["id"] == 3 { Some("function") } else { None };
        assert_eq!(b["task"].as_str(), task, "{b}");
    }
    assert_eq!(body(3)["role"], "guided");
    let angles = s["input"]["angles_deg"].as_array().unwrap();
    for (a, c) in angles.iter().zip(crank) {
        assert!((a.as_f64().unwrap().to_radians() - c).abs() < 1e-9);
    }
    // Every node of a link on a pivot turns about it by the link's rotations.
    for (id, pivot, turns) in [(2, "O2", crank), (3, "O6", output)] {
        let o = node(pivot)[0];
        for name in strs(&body(id)["nodes"]).into_iter().filter(|n| *n != pivot) {
            let p = node(name);
            for (j, turn) in turns.iter().enumerate() {
                let turned = wrap(angle(sub(p[j], o)) - angle(sub(p[0], o)) - turn);
                assert!(turned.abs() < 1e-9, "{name} of body {id} at position {j}");
            }
        }
    }
    // The path point, placed by the coupler's first two joints.
    let coupler = strs(&body(1)["nodes"]);
    let pins: Vec<&str> = coupler
        .iter()
        .copied()
        .filter(|n| joints.contains(n))
        .collect();
    let (q0, q1, p0) = (node(pins[0]), node(pins[1]), node("P")[0]);
    for (j, target) in want.iter().enumerate() {
        let th = angle(sub(q1[j], q0[j])) - angle(sub(q1[0], q0[0]));
        let arm = sub(p0, q0[0]);
        let placed = (
            q0[j].0 + th.cos() * arm.0 - th.sin() * arm.1,
            q0[j].1 + th.sin() * arm.0 + th.cos() * arm.1,
        );
        let miss = norm(sub(placed, *target));
        assert!(miss < 1e-9, "position {j}: the path point misses by {miss}");
    }
}

/// The slider constraint of every prismatic joint of a solution, from the file alone: the
/// guide is the ground (the only guide sized), the slider's node stays on the line through
/// its position 0 along the joint's direction at every precision position and every sample
/// of the motion; the block keeps the guide's rotation (a block with two distinct nodes keeps
/// their vector; a block whose nodes coincide keeps them together, at every position and
/// sample). Returns the number of sliders checked.
fn check_sliders(s: &Value) -> Result<usize, String> {
    let sliders = sliders_of(s);
    let ground = s["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .find(|b| b["role"] == "ground")
        .unwrap();
    let index = |name: &str| {
        s["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .position(|n| n["name"] == name)
            .unwrap()
    };
    // Node k at the precision positions, then at every sample of the motion.
    let track = |k: usize| -> Vec<P> {
        let mut out: Vec<P> = s["nodes"][k]["positions"]
            .as_array()
            .unwrap()
            .iter()
            .map(pt)
            .collect();
        if let Some(row) = s["trajectories"]["positions"][k].as_array() {
            out.extend(row.iter().map(pt));
        }
        out
    };
    for x in &sliders {
        // The guide's rotation at every position and sample (0 on the ground), and the
        // node seen from the guide frozen at position 0.
        let turn = guide_turn(s, &sliders, &x.node);
        let count = track(index(&x.node)).len();
        let theta: Vec<f64> = (0..count)
            .map(|i| turn(&|n: &str| track(index(n))[i]))
            .collect();
        let on_ground = ground["id"].as_u64() == Some(u64::from(x.guide));
        if !on_ground && own_nodes(s, &sliders, x.guide).is_empty() {
            return Err(format!(
                "slider {}: its guide has no node of its own",
                x.node
            ));
        }
        let p = in_guide_frame(s, &sliders, x, &|n| track(index(n)), &theta);
        let scale = 1.0 + p.iter().map(|q| norm(sub(*q, p[0]))).fold(0.0, f64::max);
        for (i, q) in p.iter().enumerate() {
            let d = sub(*q, p[0]);
            let off = x.direction.0 * d.1 - x.direction.1 * d.0;
            if off.abs() > 1e-8 * scale {
                return Err(format!("slider {} is {off:e} off its guide at {i}", x.node));
            }
        }
        // The block turns with its guide: each pair of its nodes keeps its vector seen
        // from the guide (when the guide's turn is the guide's own, this is the equal
        // rotation; for a sleeve of one node it is the block's rigidity). Not the nodes of
        // sliders the block is the guide of (they slide on it).
        let block_nodes = own_nodes(s, &sliders, x.block);
        for (i, a) in block_nodes.iter().enumerate() {
            for b in &block_nodes[i + 1..] {
                let (pa, pb) = (track(index(a)), track(index(b)));
                let v0 = sub(pb[0], pa[0]);
                for (k, (qa, qb)) in pa.iter().zip(&pb).enumerate() {
                    let d = sub(*qb, *qa);
                    let (c, sn) = (theta[k].cos(), theta[k].sin());
                    let back = (d.0 * c + d.1 * sn, -d.0 * sn + d.1 * c);
                    if norm(sub(back, v0)) > 1e-8 * scale {
                        return Err(format!(
                            "block {}: {a}-{b} does not turn with its guide at {k}",
                            x.block
                        ));
                    }
                }
            }
        }
    }
    Ok(sliders.len())
}

/// The sliders of a solution whose guide is not the ground.
fn on_moving_guides(s: &Value) -> Vec<SliderOut> {
    let ground = s["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .find(|b| b["role"] == "ground")
        .map(|b| b["id"].clone());
    sliders_of(s)
        .into_iter()
        .filter(|x| ground != Some(x.guide.into()))
        .collect()
}

/// Every solution of a results file checked from the files alone ([`check_solution`],
/// [`check_sliders`]); returns the sliders checked.
fn check_run(problem: &Path, out: &Path) -> (Value, usize) {
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let t = task(problem);
    let mut sliders = 0;
    for a in r["alternatives"].as_array().unwrap() {
        for s in a["solutions"].as_array().unwrap() {
            let checked = check_solution(&t, a, s, r["l_min"].as_f64().unwrap())
                .and_then(|()| check_sliders(s));
            match checked {
                Ok(n) => sliders += n,
                Err(e) => panic!("alternative {} rank {}: {e}", a["id"], s["rank"]),
            }
        }
    }
    (r, sliders)
}

/// The sized alternatives of a results.json, in its order.
fn sized(r: &Value) -> Vec<&Value> {
    r["alternatives"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|a| a["status"] == "sized")
        .collect()
}

/// Issue 16: `examples/slider-crank.toml` (a coupler guided by forward kinematics of a
/// slider-crank, RP atlas) is sized end to end: its slider-crank alternative has zero
/// violations and a defect-free motion, every solution recomputes from the files, each
/// slider on its guide at every position and sample; it is drawn with its block and guide
/// (SVG, HTML, DXF) and its node not as a ground pivot. Every other shipped example whose atlas
/// admits sliders is run and checked the same way.
#[test]
fn the_slider_crank_example_is_sized_drawn_and_checked_from_the_files() {
    let problem = example("slider-crank.toml");
    let out = scratch("slider-crank");
    synth(&problem, &out, &[]);
    let (r, sliders) = check_run(&problem, &out);
    assert!(sliders >= 1);
    let alt = sized(&r)
        .into_iter()
        .find(|a| {
            a["solutions"][0]["joints"]
                .as_array()
                .unwrap()
                .iter()
                .any(|j| j["kind"] == "prismatic")
        })
        .expect("the slider-crank is sized");
    let s = &alt["solutions"][0];
    assert_met(s);
    // The checker is not blind: a slider moved off its guide at one sample is caught.
    let mut moved = s.clone();
    let k = moved["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .position(|n| n["name"] == sliders_of(s)[0].node.as_str())
        .unwrap();
    let y = &mut moved["trajectories"]["positions"][k][3][1];
    *y = serde_json::json!(y.as_f64().unwrap() + 1e-4);
    assert!(check_sliders(&moved).is_err());
    // The transmission angle at the block's pin is watched and counted, against the guide.
    assert!(
        s["transmission_joints"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w["counted"] == true && w.get("guide_normal").is_some())
    );
    // Drawn: the block and the guide, no ground pivot at the slider's node.
    let stem = format!("alt-{}-rank-1", alt["id"]);
    let svg = std::fs::read_to_string(out.join(format!("{stem}-pos-0.svg"))).unwrap();
    assert_eq!(svg.matches("class=\"slider-block\"").count(), 1);
    assert_eq!(svg.matches("class=\"slider-guide\"").count(), 1);
    assert_eq!(svg.matches("class=\"ground-pivot\"").count(), 1, "O2 only");
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("class=\"slider-block\"") && html.contains("data-shape"));
    assert!(html.contains("<table class=\"guides\">"));
    // The build sheet lists the guide (at least the stroke over the positions plus the
    // block) and no pivot at the slider's node.
    let slider = &sliders_of(s)[0];
    let csv_file = out.join("build.csv");
    let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args(["export", out.join("results.json").to_str().unwrap()])
        .args(["--alternative", &alt["id"].to_string(), "--csv"])
        .arg(&csv_file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(&csv_file).unwrap();
    let guide: Vec<&str> = csv
        .lines()
        .find(|l| l.starts_with("guide,"))
        .expect("a guide row")
        .split(',')
        .collect();
    assert_eq!(guide[3], slider.node);
    let p = &s["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|n| n["name"] == slider.node.as_str())
        .unwrap()["positions"];
    let stroke = norm(sub(pt(&p[0]), pt(&p[2])));
    assert!(guide[6].parse::<f64>().unwrap() >= stroke + slider.block_length - 1e-12);
    assert!(!csv.contains(&format!("pivot,0,ground,{}", slider.node)));
    let dxf = std::fs::read_to_string(out.join(format!("{stem}-pos-0.dxf"))).unwrap();
    let four_bar_lines = 1 + 3; // crank bar, coupler triangle
    assert_eq!(dxf.matches("\nLINE\n").count(), four_bar_lines + 1 + 4);
    // The inverted slider-crank (a guide on the link pinned to the ground, which turns with
    // the coupler) is sized too, defect-free; its guide line is drawn turned with the guide:
    // between positions 0 and 2 it turns in the drawing as the coupler's rotation (the
    // picture's y axis points down).
    let inverted = sized(&r)
        .into_iter()
        .find(|a| {
            a["socs"]
                .as_array()
                .unwrap()
                .iter()
                .any(|c| c["module"] == "guide-pivot-chosen-guide")
        })
        .expect("the inverted slider-crank is sized");
    let s6 = &inverted["solutions"][0];
    assert!(s6["defects"].as_array().unwrap().is_empty());
    let line_angle = |j: usize| {
        let svg =
            std::fs::read_to_string(out.join(format!("alt-{}-rank-1-pos-{j}.svg", inverted["id"])))
                .unwrap();
        let tag = svg.split("class=\"slider-guide\"").nth(1).unwrap();
        let attr = |name: &str| -> f64 {
            let rest = tag.split(&format!(" {name}=\"")).nth(1).unwrap();
            rest.split('"').next().unwrap().parse().unwrap()
        };
        (attr("y2") - attr("y1")).atan2(attr("x2") - attr("x1"))
    };
    let coupler = s6["bodies"]
        .as_array()
        .unwrap()
        .iter()
        .find(|b| b["role"] == "guided")
        .unwrap();
    let names = strs(&coupler["nodes"]);
    let at = |n: &str, j: usize| {
        let i = node_names(s6).iter().position(|m| *m == n).unwrap();
        pt(&s6["nodes"][i]["positions"][j])
    };
    let (a, b) = (names[0], names[names.len() - 1]);
    let turn = angle(sub(at(b, 2), at(a, 2))) - angle(sub(at(b, 0), at(a, 0)));
    let drawn = line_angle(2) - line_angle(0);
    let diff = wrap(2.0 * (drawn + turn)) / 2.0;
    assert!(
        diff.abs() < 1e-3,
        "guide drawn turned by {drawn}, coupler turns {turn}"
    );
    assert!(html.contains("data-turn="));
    // The other shipped examples with sliders, if any.
    for entry in std::fs::read_dir(example("")).unwrap() {
        let path = entry.unwrap().path();
        let text = std::fs::read_to_string(&path).unwrap_or_default();
        if path.extension().is_some_and(|e| e == "toml")
            && path != problem
            // The linear actuator's and the pivoted cylinder's examples have their own
            // tests (below).
            && !path.file_name().is_some_and(|f| {
                let f = f.to_string_lossy();
                f.starts_with("slider-actuator") || f == "flap-cylinder.toml"
            })
            && (text.contains("RP\"") || text.contains("\"prismatic\""))
        {
            let out = scratch(&format!("example-{}", path.display()).replace('/', "_"));
            synth(&path, &out, &[]);
            check_run(&path, &out);
        }
    }
}

/// Issue 16: `examples/slider-actuator.toml`, a flap driven by a linear actuator (a
/// carriage on a fixed track, the input its stroke). Every solution recomputes from the
/// files with its sliders on their guides ([`check_run`]); its best alternative has zero
/// violations and a defect-free motion; and, from the files alone, the actuator's input is
/// a stroke: its node starts at the prescribed location, its guide runs along the
/// prescribed `direction_deg`, `input.strokes` are its travel along it at the positions (the
/// angles zero), `trajectories.input_strokes` its travel at every sample, and the smallest
/// transmission angle is placed at a stroke. The same for `slider-actuator-4.toml`, the
/// flap through four positions (the strokes found by the `actuator-rod` module, not chosen).
#[test]
fn the_linear_actuator_example_is_sized_and_its_strokes_check_from_the_files() {
    the_linear_actuator_checks_from_the_files("slider-actuator");
}

#[test]
fn the_four_position_linear_actuator_is_sized_and_its_strokes_check_from_the_files() {
    the_linear_actuator_checks_from_the_files("slider-actuator-4");
}

/// The checks of the linear actuator examples on `examples/<name>.toml`.
fn the_linear_actuator_checks_from_the_files(name: &str) {
    let problem = example(&format!("{name}.toml"));
    let out = scratch(name);
    synth(&problem, &out, &[]);
    let (r, sliders) = check_run(&problem, &out);
    let t: toml::Value = std::fs::read_to_string(&problem).unwrap().parse().unwrap();
    let positions = t["problem"]["precision_positions"].as_integer().unwrap() as usize;
    let e3 = &t["joints"][0];
    let origin = (
        e3["location"][0].as_float().unwrap(),
        e3["location"][1].as_float().unwrap(),
    );
    let gamma = e3["direction_deg"].as_float().unwrap().to_radians();
    let sized = sized(&r);
    assert!(sliders >= sized.len(), "every solution has the actuator");
    // The best one (the first sized) meets every constraint, defect-free.
    assert_met(&sized[0]["solutions"][0]);
    let mut analysed = 0;
    for a in &sized {
        // At four and five positions the strokes are found by the rod from a link of known
        // motion, at three they are chosen (the rod a dyad with a moving end).
        let rod = a["socs"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["module"] == "actuator-rod");
        assert_eq!(rod, positions > 3, "{}", a["id"]);
        let s = &a["solutions"][0];
        assert_eq!(s["input"]["joint"], "E3");
        let strokes: Vec<f64> = s["input"]["strokes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(strokes.len(), positions);
        assert!(
            s["input"]["angles_deg"]
                .as_array()
                .unwrap()
                .iter()
                .all(|v| v == 0.0)
        );
        let x = sliders_of(s).into_iter().find(|x| x.node == "E3").unwrap();
        assert_eq!((x.guide, x.block), (0, 2));
        let u = (gamma.cos(), gamma.sin());
        assert!(
            norm(sub(x.direction, u)) < 1e-9,
            "{:?} against {u:?}",
            x.direction
        );
        let k = s["nodes"]
            .as_array()
            .unwrap()
            .iter()
            .position(|n| n["name"] == "E3")
            .unwrap();
        let travel = |p: P| {
            let d = sub(p, origin);
            (d.0 * u.0 + d.1 * u.1, d.1 * u.0 - d.0 * u.1)
        };
        for (j, p) in s["nodes"][k]["positions"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
        {
            let (along, off) = travel(pt(p));
            assert!(
                off.abs() < 1e-12 && (along - strokes[j]).abs() < 1e-12,
                "{j}"
            );
        }
        let Some(samples) = s["trajectories"]["positions"][k].as_array() else {
            continue;
        };
        analysed += 1;
        let sampled = s["trajectories"]["input_strokes"].as_array().unwrap();
        assert_eq!(sampled.len(), samples.len());
        for (p, stroke) in samples.iter().zip(sampled) {
            let (along, off) = travel(pt(p));
            assert!(off.abs() < 1e-8 && (along - stroke.as_f64().unwrap()).abs() < 1e-8);
        }
        let at = &s["min_transmission_at"];
        assert!(
            at["input_stroke"].is_f64() && at["input_deg"] == 0.0,
            "{at}"
        );
    }
    assert!(analysed >= 1);
}

/// Issue 16: `examples/flap-cylinder.toml`, a flap pushed by a pivoted cylinder (barrel 2 on
/// the trunnion E4, rod 3 sliding in it at E5, the rod end E6 on the flap). Every solution
/// recomputes from the files ([`check_run`]: the barrel turning with its axis from the
/// trunnion, the rod with it, the slider's node on the axis at every position and sample);
/// the best alternative has zero violations, defect-free; and from the files alone, in every
/// sized alternative the barrel guides the rod, the axis at the reference runs from the
/// trunnion to the rod end, the strokes are `|C_j − G| − |C_0 − G|` at the positions and
/// every sample, and the angle at the rod end is watched between the axis (the line to the
/// trunnion) and the flap's force line, counted ([`check_run`] recomputes it).
#[test]
fn the_pivoted_cylinder_example_is_sized_and_checks_from_the_files() {
    let problem = example("flap-cylinder.toml");
    let out = scratch("flap-cylinder");
    synth(&problem, &out, &[]);
    let (r, sliders) = check_run(&problem, &out);
    let sized = sized(&r);
    assert!(!sized.is_empty());
    assert!(sliders >= sized.len(), "every solution has the cylinder");
    assert_met(&sized[0]["solutions"][0]);
    let (g, c0) = ((2.05, 0.00), (1.85, -0.45));
    let mut analysed = 0;
    for a in &sized {
        let s = &a["solutions"][0];
        assert_eq!(s["input"]["joint"], "E5");
        let x = sliders_of(s).into_iter().find(|x| x.node == "E5").unwrap();
        assert_eq!((x.guide, x.block), (2, 3));
        let axis = sub(c0, g);
        let u = (axis.0 / norm(axis), axis.1 / norm(axis));
        assert!(norm(sub(x.direction, u)) < 1e-9, "{:?}", x.direction);
        let names = node_names(s);
        let k = |n: &str| names.iter().position(|m| *m == n).unwrap();
        let strokes = s["input"]["strokes"].as_array().unwrap();
        for (j, p) in s["nodes"][k("E6")]["positions"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
        {
            let expected = norm(sub(pt(p), g)) - norm(axis);
            assert!(
                (strokes[j].as_f64().unwrap() - expected).abs() < 1e-9,
                "{j}"
            );
        }
        let watched = s["transmission_joints"]
            .as_array()
            .unwrap()
            .iter()
            .find(|w| w["joint"] == "E6")
            .expect("the rod end is watched");
        assert_eq!(watched["counted"], true);
        assert!((0..2).any(|i| watched["through"][i] == "E4"), "{watched}");
        // The other line is the flap's (a guide normal where the flap is a block).
        let flap = s["bodies"]
            .as_array()
            .unwrap()
            .iter()
            .find(|b| b["id"] == 1)
            .map(|b| strs(&b["nodes"]))
            .unwrap();
        assert!((0..2).any(|i| flap.contains(&watched["through"][i].as_str().unwrap())));
        let Some(samples) = s["trajectories"]["positions"][k("E6")].as_array() else {
            continue;
        };
        analysed += 1;
        let sampled = s["trajectories"]["input_strokes"].as_array().unwrap();
        assert_eq!(sampled.len(), samples.len());
        for (i, (p, stroke)) in samples.iter().zip(sampled).enumerate() {
            let expected = norm(sub(pt(p), g)) - norm(axis);
            assert!(
                (stroke.as_f64().unwrap() - expected).abs() < 1e-8,
                "sample {i}"
            );
            let sp = pt(&s["trajectories"]["positions"][k("E5")][i]);
            assert!(norm(sub(sp, pt(p))) < 1e-8, "S off the rod end at {i}");
        }
    }
    assert!(analysed >= 1);
}

/// Issue 16's bar: the V1 task over the RP four-bar and six-bar atlases (the six-bars with
/// a small budget: the check is of the sliders, not of the optimum). Every solution with a
/// prismatic joint recomputes from the files with its slider on its guide at every position
/// and sample; no alternative with a slider reports the fitness of an all-revolute one.
#[test]
fn rp_atlases_over_the_v1_task_keep_every_slider_on_its_guide() {
    let text = std::fs::read_to_string(example("fourbar-v1.toml")).unwrap();
    let dir = scratch("rp-v1");
    std::fs::create_dir_all(&dir).unwrap();
    for (links, sizing) in [
        (4, ""),
        (
            6,
            "\n[sizing]\ngenerations = 2\nindividuals_per_variable = 2\nmax_combinations = 1\n",
        ),
    ] {
        let problem = dir.join(format!("rp{links}.toml"));
        let rp = text
            .replace("RigidOneDofR\"", "RigidOneDofRP\"")
            .replace("max_links = 4 ", &format!("max_links = {links} "));
        std::fs::write(&problem, rp + sizing).unwrap();
        let out = dir.join(format!("out{links}"));
        synth(&problem, &out, &[]);
        let (r, sliders) = check_run(&problem, &out);
        assert!(sliders >= 1, "{links} links: no slider sized");
        // Among them, guides on moving links (the inverted slider-crank's sleeve), checked
        // in the guide's frame.
        let solutions: Vec<&Value> = r["alternatives"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|a| a["solutions"].as_array().unwrap())
            .collect();
        let moving = solutions
            .iter()
            .map(|s| on_moving_guides(s).len())
            .sum::<usize>();
        assert!(
            moving >= 1,
            "{links} links: no slider on a moving guide sized"
        );
        // Issue 16e: over six-bars, blocks pinned to one moving link sliding in a guide on
        // another (a slider module's SOC ending on a moving guide), and pins whose two lines
        // are both guide normals, all checked above.
        let general = r["alternatives"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|a| {
                let Some(s) = a["solutions"].as_array().and_then(|s| s.first()) else {
                    return false;
                };
                let moving = on_moving_guides(s);
                a["socs"].as_array().unwrap().iter().any(|soc| {
                    soc["module"].as_str().unwrap().starts_with("slider-")
                        && moving.iter().any(|x| {
                            soc["nodes"].as_array().unwrap().last().unwrap() == x.node.as_str()
                        })
                })
            })
            .count();
        let two_normals: Vec<(u64, &Value)> = r["alternatives"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|a| {
                a["solutions"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .flat_map(move |s| {
                        s["transmission_joints"]
                            .as_array()
                            .unwrap()
                            .iter()
                            .filter(|w| w.get("guide_normals").is_some())
                            .map(move |w| (a["id"].as_u64().unwrap(), w))
                    })
            })
            .collect();
        assert!(
            links == 4 || (general >= 1 && !two_normals.is_empty()),
            "{links} links: {general} blocks on moving guides, {} pins between two blocks",
            two_normals.len()
        );
        // The checker is not blind in the guide's frame: the node moved by 1e-4 at one
        // sample, across its (turning) guide, is off it.
        let (s, x) = solutions
            .iter()
            .filter(|s| {
                s["trajectories"]["positions"][0]
                    .as_array()
                    .is_some_and(|t| t.len() > 3)
            })
            .find_map(|s| Some((*s, on_moving_guides(s).into_iter().next()?)))
            .unwrap();
        let k = node_names(s).iter().position(|n| *n == x.node).unwrap();
        let mut moved = s.clone();
        let p = &mut moved["trajectories"]["positions"][k][3];
        p[0] = serde_json::json!(p[0].as_f64().unwrap() - 1e-4);
        p[1] = serde_json::json!(p[1].as_f64().unwrap() + 1e-4);
        let e = check_sliders(&moved).unwrap_err();
        assert!(e.contains("off its guide"), "{e}");
        // Read back and driven again as the file says (`linksyn simulate`), a solution whose
        // smallest angle is against a moving guide's normal (turned with it) finds it again.
        let turned = r["alternatives"].as_array().unwrap().iter().filter(|a| {
            let s = &a["solutions"][0];
            if s.is_null() {
                return false;
            }
            let at = s["min_transmission_at"]["joint"].as_str();
            let moving = on_moving_guides(s);
            let all = sliders_of(s);
            s["transmission_joints"].as_array().is_some_and(|ws| {
                ws.iter().any(|w| {
                    w["joint"].as_str() == at
                        && w["counted"] == true
                        && guide_normals(w, s, &all).is_ok_and(|ns| {
                            ns.iter().any(|(t, _)| moving.iter().any(|x| x.node == *t))
                        })
                })
            })
        });
        let turned: Vec<&Value> = turned.take(3).collect();
        assert!(
            links == 4 || !turned.is_empty(),
            "no smallest angle at a turned normal"
        );
        for a in turned {
            let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
                .arg("simulate")
                .arg(out.join("results.json"))
                .args(["--alternative", &a["id"].to_string()])
                .output()
                .unwrap();
            let text = String::from_utf8_lossy(&o.stdout);
            let line = text
                .lines()
                .find(|l| l.starts_with("smallest transmission angle"))
                .unwrap_or_else(|| panic!("{text}"));
            let deg: f64 = line
                .split(": ")
                .nth(1)
                .unwrap()
                .split(' ')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            let want = a["solutions"][0]["min_transmission_deg"].as_f64().unwrap();
            assert!(
                (deg - want).abs() < 1e-3,
                "alternative {}: {line}, file {want}",
                a["id"]
            );
        }
        // And the library refuses a file whose slider leaves its moving guide at a position.
        let mut damaged = r.clone();
        let (ai, si) = damaged["alternatives"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
            .find_map(|(ai, a)| {
                let si = a["solutions"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .position(|t| t["nodes"] == s["nodes"])?;
                Some((ai, si))
            })
            .unwrap();
        let q = &mut damaged["alternatives"][ai]["solutions"][si]["nodes"][k]["positions"][1];
        q[0] = serde_json::json!(q[0].as_f64().unwrap() - 1e-4);
        q[1] = serde_json::json!(q[1].as_f64().unwrap() + 1e-4);
        let file = dir.join(format!("damaged{links}.json"));
        std::fs::write(&file, damaged.to_string()).unwrap();
        let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
            .arg("simulate")
            .arg(&file)
            .args([
                "--alternative",
                &damaged["alternatives"][ai]["id"].to_string(),
            ])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains("off its moving guide"), "{err}");
        // And one whose pin between two blocks has a normal that is not its slider's.
        if let Some(&(id, _)) = two_normals.first() {
            let mut damaged = r.clone();
            let a = damaged["alternatives"]
                .as_array_mut()
                .unwrap()
                .iter_mut()
                .find(|a| a["id"].as_u64() == Some(id))
                .unwrap();
            let w = a["solutions"][0]["transmission_joints"]
                .as_array_mut()
                .unwrap()
                .iter_mut()
                .find(|w| w.get("guide_normals").is_some())
                .unwrap();
            // The normal that is not `guide_normal`, turned off its guide's normal.
            let k = usize::from(w["guide_normals"][0] == w["guide_normal"]);
            let n = w["guide_normals"][k].clone();
            w["guide_normals"][k] = serde_json::json!([n[1], n[0]]);
            let file = dir.join(format!("damaged-normals{links}.json"));
            std::fs::write(&file, damaged.to_string()).unwrap();
            let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
                .arg("simulate")
                .arg(&file)
                .args(["--alternative", &id.to_string()])
                .output()
                .unwrap();
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{err}");
            assert!(err.contains("is not the unit normal of"), "{err}");
        }
        let fitness = |with: bool| -> Vec<f64> {
            r["alternatives"]
                .as_array()
                .unwrap()
                .iter()
                .flat_map(|a| a["solutions"].as_array().unwrap())
                .filter(|s| {
                    s["joints"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .any(|j| j["kind"] == "prismatic")
                        == with
                })
                .map(|s| s["fitness"].as_f64().unwrap())
                .collect()
        };
        let revolute = fitness(false);
        for f in fitness(true) {
            assert!(
                revolute.iter().all(|g| (f - g).abs() > 1e-9 * (1.0 + g)),
                "{links} links: a slider alternative reports fitness {f} of an all-revolute one"
            );
        }
    }
}

/// Issue 17's floating pivot on its shipped example: the prescribed crank pivot is 0.05 off
/// the centre-point curve of four V1 poses, so with it fixed no four-bar decomposes; with
/// `float_radius = 0.1` the four-bar is sized with every violation zero, and from the files
/// alone: the pivot ends within 0.1 of its location, each solution's space term is at least
/// its pivot's excess (the checker recomputes it), and `float` repeats the TOML's data.
#[test]
fn a_floating_pivot_is_sized_within_its_radius() {
    let path = example("float-pivot-4.toml");
    let out = scratch("float-pivot-4");
    synth(&path, &out, &[]);
    let (r, _) = check_run(&path, &out);
    let t: toml::Value = std::fs::read_to_string(&path).unwrap().parse().unwrap();
    let joint = &t["joints"][0];
    let at = |v: &toml::Value| (v[0].as_float().unwrap(), v[1].as_float().unwrap());
    let (location, radius) = (
        at(&joint["location"]),
        joint["float_radius"].as_float().unwrap(),
    );
    let mut clean = 0;
    for a in r["alternatives"].as_array().unwrap() {
        for s in a["solutions"].as_array().unwrap() {
            let j = s["joints"]
                .as_array()
                .unwrap()
                .iter()
                .find(|j| j["node"] == "O2")
                .unwrap();
            let f = &j["float"];
            assert_eq!(
                (
                    f["location"][0].as_f64().unwrap(),
                    f["location"][1].as_f64().unwrap()
                ),
                location
            );
            assert_eq!(f["radius"].as_f64().unwrap(), radius);
            let o2 = &s["nodes"]
                .as_array()
                .unwrap()
                .iter()
                .find(|n| n["name"] == "O2")
                .unwrap()["positions"][0];
            let excess = (norm(sub(
                (o2[0].as_f64().unwrap(), o2[1].as_f64().unwrap()),
                location,
            )) - radius)
                .max(0.0);
            let v = &s["violations"];
            assert!(v["space"].as_f64().unwrap() >= excess - 1e-12);
            if ["min_length", "transmission", "space"]
                .iter()
                .all(|k| v[*k] == 0.0)
                && s["defects"].as_array().unwrap().is_empty()
            {
                assert_eq!(excess, 0.0);
                clean += 1;
            }
        }
    }
    assert!(clean >= 1, "a four-bar meets every constraint");
    // Fixed, the same pivot is not decomposable.
    let dir = scratch("float-pivot-4-fixed");
    std::fs::create_dir_all(&dir).unwrap();
    let fixed = dir.join("fixed.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let text: String = text
        .lines()
        .filter(|l| !l.starts_with("float_radius"))
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(&fixed, text).unwrap();
    let out = dir.join("out");
    synth(&fixed, &out, &[]);
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let alts = r["alternatives"].as_array().unwrap();
    assert!(!alts.is_empty());
    assert!(
        alts.iter().all(|a| a["status"] == "not-decomposable"),
        "{alts:?}"
    );
    // `linksyn decompose` measures the distance to the curve: the 0.05 the example was
    // built with, and says which way past it there is.
    let decompose = |p: &Path| {
        let o = Command::new(env!("CARGO_BIN_EXE_linksyn"))
            .arg("decompose")
            .arg(p)
            .output()
            .unwrap();
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    let said = decompose(&fixed);
    assert!(
        said.contains("is 0.050000 m off the centre-point curve"),
        "{said}"
    );
    assert!(said.contains("float_radius above 0.050000"), "{said}");
    let said = decompose(&path);
    assert!(said.contains("floats within 0.1 m"), "{said}");
    assert!(said.contains("(within the radius)"), "{said}");
}
