//! End-to-end tests of the `linksyn` binary: its JSON contracts, files and errors.

use std::collections::HashSet;
use std::path::PathBuf;
use std::process::{Command, Output};

use linksyn_topology::{ChainSpec, JointTyping, LinkType, TypeMatrix, chains, graph6, mechanisms};

fn linksyn(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_linksyn"))
        .args(args)
        .output()
        .expect("run linksyn")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("linksyn-cli-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The atlas JSON contract: one object with dof, links, joints, chains, mechanisms.
#[test]
fn atlas_json_contract() {
    for (links, chains_n, mechs) in [(4, 1, 1), (6, 2, 5), (8, 16, 71)] {
        let out = linksyn(&[
            "atlas",
            "--dof",
            "1",
            "--links",
            &links.to_string(),
            "--json",
        ]);
        assert!(out.status.success());
        let stdout = String::from_utf8(out.stdout).unwrap();
        assert_eq!(stdout.trim().lines().count(), 1, "exactly one JSON object");
        let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
        assert_eq!(v["dof"], 1);
        assert_eq!(v["links"], links);
        assert_eq!(v["joints"], (3 * (links - 1) - 1) / 2);
        assert_eq!(v["chains"], chains_n);
        assert_eq!(v["mechanisms"], mechs);
    }
}

#[test]
fn atlas_table_lists_assortments_and_totals() {
    let out = linksyn(&["atlas", "--links", "8"]);
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("quaternary"));
    let total = s
        .lines()
        .find(|l| l.trim_start().starts_with("total"))
        .unwrap();
    assert_eq!(
        total.split_whitespace().collect::<Vec<_>>(),
        vec!["total", "16", "71"]
    );
}

/// graph6 files decode to the atlas, and mechanisms carry the ground as vertex 0.
#[test]
fn atlas_graph6_files() {
    let dir = scratch("g6");
    let (c, m) = (dir.join("chains.g6"), dir.join("mechs.g6"));
    let out = linksyn(&[
        "atlas",
        "--links",
        "8",
        "--graph6",
        c.to_str().unwrap(),
        "--mechanisms-graph6",
        m.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let chain_list = chains(ChainSpec::new(1, 8)).unwrap();
    let expected: HashSet<_> = mechanisms(&chain_list, JointTyping::RevoluteOnly)
        .into_iter()
        .map(|m| m.code)
        .collect();
    let text = std::fs::read_to_string(&m).unwrap();
    let mut got = HashSet::new();
    for line in text.lines() {
        let mut t = TypeMatrix::from_rows(&graph6::decode(line).unwrap());
        t.set_link(0, LinkType::Ground);
        got.insert(t.canonical_code());
    }
    assert_eq!(text.lines().count(), 71);
    assert_eq!(got, expected);
    let chains_text = std::fs::read_to_string(&c).unwrap();
    let codes: HashSet<_> = chains_text
        .lines()
        .map(|l| TypeMatrix::from_rows(&graph6::decode(l).unwrap()).canonical_code())
        .collect();
    assert_eq!(codes.len(), 16);
}

#[test]
fn atlas_svg_draws_every_mechanism() {
    let dir = scratch("svg");
    let f = dir.join("atlas.svg");
    assert!(
        linksyn(&["atlas", "--links", "6", "--svg", f.to_str().unwrap()])
            .status
            .success()
    );
    let svg = std::fs::read_to_string(&f).unwrap();
    assert!(svg.starts_with("<svg"));
    for i in 1..=5 {
        assert!(svg.contains(&format!(">M{i} (chain")), "caption of M{i}");
    }
}

#[test]
fn atlas_refuses_impossible_requests_with_exit_code_2() {
    let out = linksyn(&["atlas", "--links", "7", "--dof", "1"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("no chain has N = 7 links"), "{err}");
    let out = linksyn(&["atlas", "--links", "30"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8(out.stderr)
            .unwrap()
            .contains("more than the atlas supports")
    );
}

fn example(name: &str) -> String {
    format!("{}/../../examples/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// The topologies JSON contract: `occurrences` with id, links, joints and edges as pairs of
/// link ids, prescribed parts keeping the problem's ids.
#[test]
fn topologies_json_contract() {
    let out = linksyn(&["topologies", &example("flap-tab.toml"), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let occ = v["occurrences"].as_array().unwrap();
    assert_eq!(occ.len(), 100, "the paper's limit of 100 occurrences");
    for (i, o) in occ.iter().enumerate() {
        assert_eq!(o["id"], i);
        let edges = o["edges"].as_array().unwrap();
        assert_eq!(edges.len(), o["joints"].as_u64().unwrap() as usize);
        assert!(
            edges.iter().any(|e| e == &serde_json::json!([0, 3])),
            "E4 joins 0 and 3"
        );
    }
    // --limit 0 lifts the limit; --limit 5 lowers it.
    let all = linksyn(&[
        "topologies",
        &example("flap-tab.toml"),
        "--json",
        "--limit",
        "0",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&all.stdout).unwrap();
    assert_eq!(v["truncated"], false);
    assert!(v["occurrences"].as_array().unwrap().len() > 100);
    let five = linksyn(&[
        "topologies",
        &example("flap-tab.toml"),
        "--json",
        "--limit",
        "5",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&five.stdout).unwrap();
    assert_eq!(v["occurrences"].as_array().unwrap().len(), 5);
}

#[test]
fn topologies_explain_prints_the_initial_graph() {
    let out = linksyn(&[
        "topologies",
        &example("flap-tab.toml"),
        "--explain",
        "--limit",
        "1",
    ]);
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("A_ini") && s.contains("T_ini") && s.contains("V_obj"));
}

#[test]
fn topologies_out_writes_graphs_sketches_and_an_index() {
    let dir = scratch("topologies");
    let out = linksyn(&[
        "topologies",
        &example("flap-tab.toml"),
        "--limit",
        "3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let index = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for i in 0..3 {
        let g = format!("occurrence-{i:03}-graph.svg");
        let s = format!("occurrence-{i:03}-sketch.svg");
        assert!(index.contains(&g) && index.contains(&s));
        assert!(
            std::fs::read_to_string(dir.join(&s))
                .unwrap()
                .contains("E4")
        );
    }
}

/// A broken problem file: one line naming file, line, column and field; exit code 2.
#[test]
fn topologies_reports_problem_errors_with_exit_code_2() {
    let dir = scratch("bad");
    let f = dir.join("bad.toml");
    let text = std::fs::read_to_string(example("flap-tab.toml"))
        .unwrap()
        .replace(
            "rotations_deg = [0.00, -15.00, -35.00]",
            "rotations_deg = [0.00, -15.00]",
        );
    std::fs::write(&f, text).unwrap();
    let out = linksyn(&["topologies", f.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("bad.toml:") && err.contains("rotations_deg"),
        "{err}"
    );
    assert!(!err.contains("panicked"));
}

/// The decompose JSON contract: `occurrences` with id, decomposable, socs (type, links) and
/// variables.
#[test]
fn decompose_json_contract() {
    let out = linksyn(&["decompose", &example("flap-tab.toml"), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let occ = v["occurrences"].as_array().unwrap();
    assert_eq!(occ.len(), 100);
    let mut feasible = 0;
    for o in occ {
        assert!(o["id"].is_u64() && o["decomposable"].is_boolean());
        assert!(o["socs"].is_array() && o["variables"].is_array());
        if o["decomposable"] == true {
            feasible += 1;
            // Six-bars only through the numeric module (the paper: none with its modules).
            assert!(
                o["links"].as_u64().unwrap() >= 8 || o["numeric"] == true,
                "closed-form feasible topologies start at 8 links"
            );
            for s in o["socs"].as_array().unwrap() {
                assert!(["single", "dyad", "triad"].contains(&s["type"].as_str().unwrap()));
                assert!(!s["links"].as_array().unwrap().is_empty());
            }
        } else {
            assert!(o["reason"].as_str().is_some_and(|r| !r.is_empty()));
        }
    }
    assert_eq!(v["decomposable"], feasible);
    assert!(feasible > 0);
    // Issue 12: the successive order (decomposable ones), and the decomposable ones that
    // need the numeric module for rigid links, counted at the top.
    let count = |key: &str| occ.iter().filter(|o| o[key].is_array()).count();
    assert_eq!(v["successive"], count("successive"));
    let numeric = occ.iter().filter(|o| o["numeric"] == true).count();
    assert_eq!(v["numeric"], numeric);
    assert_eq!(
        v["closed_form"].as_u64().unwrap() as usize + numeric,
        feasible
    );
    for o in occ {
        assert!(o["successive"].is_null() || o["decomposable"] == true);
        let rigid = o["socs"]
            .as_array()
            .unwrap()
            .iter()
            .any(|s| s["module"] == "rigid-ternary");
        assert_eq!(o["numeric"] == true, rigid);
    }
}

/// A request too large to finish is refused at once, with the estimate.
#[test]
fn too_large_searches_are_refused_with_the_estimate() {
    let dir = scratch("too-large");
    let f = dir.join("ft12.toml");
    let text = std::fs::read_to_string(example("flap-tab.toml"))
        .unwrap()
        .replace("max_links = 8 ", "max_links = 12 ");
    std::fs::write(&f, text).unwrap();
    let out = linksyn(&["topologies", f.to_str().unwrap(), "--limit", "0"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("too large")
            && err.contains("estimated")
            && err.contains("77308 atlas mechanisms")
            && err.contains(&format!("{}: --limit: ", f.display())),
        "{err}"
    );
    // With the problem's own limit of 100 it runs.
    assert!(
        linksyn(&["topologies", f.to_str().unwrap(), "--json"])
            .status
            .success()
    );
}

/// Named atlases: RigidOneDofR is the 1-DOF revolute atlas; the RP one needs --prismatic.
#[test]
fn named_atlases() {
    let out = linksyn(&["atlas", "--atlas", "RigidOneDofR", "--links", "8", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        (v["dof"].as_u64(), v["mechanisms"].as_u64()),
        (Some(1), Some(71))
    );
    let rp = linksyn(&[
        "atlas",
        "--atlas",
        "RigidOneDofRP",
        "--links",
        "4",
        "--prismatic",
        "2",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&rp.stdout).unwrap();
    assert_eq!(v["mechanisms"], 7, "RRRR 1 + one slider 2 + two sliders 4");
    let bad = linksyn(&["atlas", "--atlas", "RigidOneDofRP", "--links", "4"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--prismatic"));
    let unknown = linksyn(&["atlas", "--atlas", "RigidOneDoffR", "--links", "4"]);
    assert!(String::from_utf8_lossy(&unknown.stderr).contains("the named atlases are"));
}

/// Issue 16: an atlas that admits sliders is sized (the slider modules take a block on a
/// ground guide; other sliders leave their occurrence not decomposable with the reason), and
/// so is a linear actuator (`slider-actuator.toml`), but any other prescribed prismatic joint
/// (here a prescribed track, not an input) is not: `decompose` and `synth` refuse it (exit 2,
/// the file, the field and the reason; nothing written), and the enumerating commands still
/// accept it.
#[test]
fn prescribed_sliders_are_refused_and_rp_atlases_decompose() {
    let dir = scratch("prismatic-refused");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/fourbar-v1.toml"
    ))
    .unwrap();
    let named = dir.join("rp-named.toml");
    std::fs::write(&named, text.replace("RigidOneDofR\"", "RigidOneDofRP\"")).unwrap();
    let typed = dir.join("rp-typed.toml");
    std::fs::write(
        &typed,
        text.replace(
            "name = \"RigidOneDofR\"",
            "dof = 1\njoint_types = [\"revolute\", \"prismatic\"]",
        ),
    )
    .unwrap();
    for file in [&named, &typed] {
        let o = linksyn(&["decompose", file.to_str().unwrap()]);
        let said = String::from_utf8_lossy(&o.stdout);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert!(said.contains("slider"), "{said}");
    }
    let slider = dir.join("prescribed-slider.toml");
    std::fs::write(
        &slider,
        text.replace("kind = \"revolute\"", "kind = \"prismatic\"")
            .replace("input = true", "input = false")
            .replace(
                "name = \"RigidOneDofR\"",
                "dof = 1\njoint_types = [\"revolute\", \"prismatic\"]",
            ),
    )
    .unwrap();
    let topologies = linksyn(&["topologies", slider.to_str().unwrap()]);
    assert!(
        topologies.status.success(),
        "{}",
        String::from_utf8_lossy(&topologies.stderr)
    );
    let out = dir.join("out-slider");
    for cmd in [
        vec!["decompose", slider.to_str().unwrap()],
        vec![
            "synth",
            slider.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
    ] {
        let o = linksyn(&cmd);
        assert_eq!(o.status.code(), Some(2), "{cmd:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(slider.to_str().unwrap())
                && err.contains("joints[0].kind")
                && err.contains("prescribed prismatic")
                && err.contains("prescribed track"),
            "{cmd:?}: {err}"
        );
    }
    assert!(
        !out.exists(),
        "synth wrote {} although it refused",
        out.display()
    );
}

/// Refusals come before side effects: `--mechanisms-graph6` with `--prismatic` (graph6
/// carries no joint types) writes no file at all, not even the `--graph6` asked for
/// beside it.
#[test]
fn atlas_refusals_write_nothing() {
    let dir = scratch("atlas-refusals");
    let chains_file = dir.join("chains.g6");
    let mechs_file = dir.join("mechanisms.g6");
    let out = linksyn(&[
        "atlas",
        "--links",
        "6",
        "--prismatic",
        "1",
        "--graph6",
        chains_file.to_str().unwrap(),
        "--mechanisms-graph6",
        mechs_file.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("graph6 cannot carry joint types"),
        "{stderr}"
    );
    assert!(!chains_file.exists() && !mechs_file.exists());
}
