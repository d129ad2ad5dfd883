//! `linksyn decompose`: for every occurrence of the number synthesis, whether it can be
//! decomposed into single open chains solvable by the available modules, and how.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use linksyn_synthesis::InitialGraph;
use linksyn_synthesis::Problem;
use linksyn_synthesis::decomposition::{
    DecompositionOutcome, decompose_with, successive_order, variables_of,
};
use linksyn_synthesis::nodes::NodeModel;
use linksyn_synthesis::number_synthesis::{Occurrence, search};
use linksyn_synthesis::summary;
use rayon::prelude::*;
use serde_json::json;

use crate::problem_input::{load_sizable_problem, search_settings};

#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  linksyn decompose examples/flap-tab.toml\n  linksyn decompose examples/flap-tab.toml --feasible-only --json > decomposable.json"
)]
pub struct DecomposeArgs {
    /// The problem file (TOML).
    problem: PathBuf,
    /// Override the problem's maximum number of occurrences (0: no limit).
    #[arg(long)]
    limit: Option<usize>,
    /// Print one JSON object instead of the report.
    #[arg(long)]
    json: bool,
    /// Only list decomposable occurrences in the report.
    #[arg(long)]
    feasible_only: bool,
}

/// One occurrence's decomposition with the successive analysis of issue 12.
struct Analysed {
    outcome: DecompositionOutcome,
    /// Order of the guided bodies in which successive synthesis reaches it (decomposable
    /// ones only).
    successive: Option<Vec<u32>>,
}

fn joined(ids: &[u32], sep: &str) -> String {
    ids.iter().map(u32::to_string).collect::<Vec<_>>().join(sep)
}

pub fn run(args: &DecomposeArgs) -> anyhow::Result<()> {
    let problem = load_sizable_problem(&args.problem)?;
    let ini = InitialGraph::new(&problem);
    let settings = search_settings(&problem, &args.problem, args.limit)?;
    let result = search(&ini, &settings)?;
    // The closed-form search on every occurrence, then (timed apart: it finds roots) the
    // search with the numeric module on those it rejects, as `decompose` does.
    let start = Instant::now();
    let closed: Vec<DecompositionOutcome> = result
        .occurrences
        .par_iter()
        .map(|o| decompose_with(&problem, o, &NodeModel::new(&problem, o), false))
        .collect();
    let elapsed = start.elapsed();
    let closed_form = closed.iter().filter(|d| d.best.is_some()).count();
    let numeric_start = Instant::now();
    let outcomes: Vec<DecompositionOutcome> = result
        .occurrences
        .par_iter()
        .zip(closed)
        .map(|(o, closed)| match closed.best {
            Some(_) => closed,
            None => {
                let numeric = decompose_with(&problem, o, &NodeModel::new(&problem, o), true);
                DecompositionOutcome {
                    states: closed.states + numeric.states,
                    ..numeric
                }
            }
        })
        .collect();
    let numeric_elapsed = numeric_start.elapsed();
    // Section 5: which decomposable alternatives a task-by-task designer reaches too.
    let analysed: Vec<Analysed> = result
        .occurrences
        .par_iter()
        .zip(outcomes)
        .map(|(o, outcome)| Analysed {
            successive: outcome
                .best
                .is_some()
                .then(|| successive_order(&problem, o))
                .flatten(),
            outcome,
        })
        .collect();
    let count = |f: fn(&Analysed) -> bool| analysed.iter().filter(|a| f(a)).count();
    let feasible = count(|a| a.outcome.best.is_some());
    let reached = count(|a| a.successive.is_some());
    let numeric = feasible - closed_form;
    if args.json {
        let items: Vec<serde_json::Value> = result
            .occurrences
            .iter()
            .zip(&analysed)
            .map(|(o, a)| json_item(&problem, o, a))
            .collect();
        println!(
            "{}",
            // `numeric_would_decompose` and `numeric_rigid_links` are kept for readers of
            // the earlier output (additions only): the numeric module now decomposes what
            // they announced, so the first is the count it decomposed and the second is null
            // for every occurrence still rejected.
            json!({"problem": problem.name, "decomposable": feasible, "closed_form": closed_form, "numeric": numeric, "numeric_would_decompose": numeric, "successive": reached, "occurrences": items, "prescribed_pivots": pivot_json(&problem)})
        );
        return Ok(());
    }
    for (o, a) in result.occurrences.iter().zip(&analysed) {
        if a.outcome.best.is_some() || !args.feasible_only {
            print_item(&problem, o, a);
        }
    }
    eprintln!(
        "{feasible} of {} occurrences decomposable ({reached} reachable by successive synthesis): {closed_form} by the closed-form modules (search {:.1} ms), {numeric} more with the numeric module for rigid links (search and roots {:.1} ms)",
        result.occurrences.len(),
        elapsed.as_secs_f64() * 1e3,
        numeric_elapsed.as_secs_f64() * 1e3
    );
    print_pivot_reports(&problem);
    Ok(())
}

/// The pivot reports as JSON: joint, body, nearest centre point and distance.
fn pivot_json(problem: &Problem) -> Vec<serde_json::Value> {
    linksyn_synthesis::pivot_curve::prescribed_pivot_reports(problem)
        .iter()
        .map(|r| json!({"joint": r.joint, "body": r.body, "nearest": r.nearest, "distance": r.nearest.map(|_| r.distance)}))
        .collect()
}

/// At four and five positions: each prescribed actuator pivot against the centre points of
/// each guided body (a dyad from it to the body exists only on the centre-point curve, or at
/// a Burmester point).
fn print_pivot_reports(problem: &Problem) {
    for r in linksyn_synthesis::pivot_curve::prescribed_pivot_reports(problem) {
        let curve = if problem.precision_positions == 4 {
            "centre-point curve"
        } else {
            "Burmester points"
        };
        match r.nearest {
            Some(_) if r.distance <= 1e-9 * problem.characteristic_length().max(1.0) => eprintln!(
                "pivot {} is on the {curve} of {:?}: a dyad from it to the body exists",
                r.joint, r.body
            ),
            Some(c) => match floating_radius(problem, &r.joint) {
                Some(radius) => eprintln!(
                    "pivot {} ({}, {}) floats within {radius} {u}; it is {:.6} {u} off the {curve} of {:?}, whose nearest centre point is ({:.6}, {:.6}) ({})",
                    r.joint,
                    r.pivot[0],
                    r.pivot[1],
                    r.distance,
                    r.body,
                    c[0],
                    c[1],
                    if r.distance <= radius {
                        "within the radius"
                    } else {
                        "beyond the radius"
                    },
                    u = problem.units
                ),
                None => eprintln!(
                    "pivot {} ({}, {}) is {:.6} {} off the {curve} of {:?}: the nearest centre point is ({:.6}, {:.6}); a dyad from the pivot to the body needs the pivot there (or let it float: float_radius above {:.6} on the joint)",
                    r.joint,
                    r.pivot[0],
                    r.pivot[1],
                    r.distance,
                    problem.units,
                    r.body,
                    c[0],
                    c[1],
                    r.distance
                ),
            },
            None => eprintln!("{:?} has no real {curve}", r.body),
        }
    }
}

/// The float radius of the prescribed joint named `joint`, when it floats.
fn floating_radius(problem: &Problem, joint: &str) -> Option<f64> {
    problem
        .joints
        .iter()
        .find(|j| j.name == joint)?
        .float_radius
}

/// The JSON object of one occurrence.
fn json_item(problem: &Problem, o: &Occurrence, a: &Analysed) -> serde_json::Value {
    let d = &a.outcome;
    let mut item = json!({
        "id": o.id,
        "links": o.links(),
        "joints": o.joints(),
        "decomposable": d.best.is_some(),
        "states_explored": d.states,
        "solving_orders": d.orders,
    });
    match &d.best {
        Some(best) => {
            item["socs"] = summary::socs(best);
            item["variables"] = summary::variables(problem, best);
            item["combinations"] = json!(best.combinations);
            item["tabulated_combinations"] = json!(best.tabulated_combinations);
            item["motion_constraints"] = json!(best.motion_constraints);
            item["successive"] = json!(a.successive);
            item["numeric"] = json!(best.is_numeric());
        }
        None => {
            item["reason"] = json!(d.reason);
            item["numeric_rigid_links"] = serde_json::Value::Null;
            item["socs"] = json!([]);
            item["variables"] = json!([]);
        }
    }
    item
}

/// The report lines of one occurrence.
fn print_item(problem: &Problem, o: &Occurrence, a: &Analysed) {
    let d = &a.outcome;
    let Some(best) = &d.best else {
        println!(
            "occurrence {:>3} ({} links): not decomposable: {}",
            o.id,
            o.links(),
            d.reason.as_deref().unwrap_or("")
        );
        return;
    };
    println!(
        "occurrence {:>3} ({} links): decomposable ({} solving orders, {} states explored); {}",
        o.id,
        o.links(),
        d.orders,
        d.states,
        match &a.successive {
            Some(order) => format!(
                "successive synthesis reaches it (bodies {})",
                joined(order, " then ")
            ),
            None => "simultaneous synthesis only".to_string(),
        }
    );
    for (i, s) in best.socs.iter().enumerate() {
        println!(
            "  SOC {i}: {:<6} links {:<8} {:<28} {} (x{})",
            s.kind(),
            joined(&s.links, ","),
            s.node_names.join(" → "),
            s.choice.module,
            s.choice.multiplicity
        );
    }
    let vars = variables_of(problem, best);
    let names: Vec<String> = vars
        .iter()
        .map(|v| format!("{} ∈ [{:.4}, {:.4}]", v.name, v.lower, v.upper))
        .collect();
    println!("  variables ({}): {}", vars.len(), names.join(", "));
    println!(
        "  branch combinations: {} ({} with trivial roots)",
        best.combinations, best.tabulated_combinations
    );
}
