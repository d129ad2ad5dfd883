//! `linksyn decompose`: for every occurrence of the number synthesis, whether it can be
//! decomposed into single open chains solvable by the available modules, and how.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use linksyn_synthesis::decomposition::{
    Decomposition, DecompositionOutcome, decompose, variables_of,
};
use linksyn_synthesis::number_synthesis::{Occurrence, search};
use linksyn_synthesis::{InitialGraph, Problem};
use rayon::prelude::*;
use serde_json::json;

use crate::problem_input::{load_sizable_problem, search_settings};

#[derive(Args, Debug)]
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

pub fn run(args: &DecomposeArgs) -> anyhow::Result<()> {
    let problem = load_sizable_problem(&args.problem)?;
    let ini = InitialGraph::new(&problem);
    let settings = search_settings(&problem, &args.problem, args.limit)?;
    let result = search(&ini, &settings)?;
    let start = Instant::now();
    let outcomes: Vec<DecompositionOutcome> = result
        .occurrences
        .par_iter()
        .map(|o| decompose(&problem, o))
        .collect();
    let elapsed = start.elapsed();
    let feasible = outcomes.iter().filter(|o| o.best.is_some()).count();
    if args.json {
        let items: Vec<serde_json::Value> = result
            .occurrences
            .iter()
            .zip(&outcomes)
            .map(|(o, d)| json_item(&problem, o, d))
            .collect();
        println!(
            "{}",
            json!({"problem": problem.name, "decomposable": feasible, "occurrences": items})
        );
        return Ok(());
    }
    for (o, d) in result.occurrences.iter().zip(&outcomes) {
        match &d.best {
            None if args.feasible_only => {}
            None => println!(
                "occurrence {:>3} ({} links): not decomposable: {}",
                o.id,
                o.links(),
                d.reason.as_deref().unwrap_or("")
            ),
            Some(best) => print_decomposable(&problem, o, d, best),
        }
    }
    eprintln!(
        "{feasible} of {} occurrences decomposable; decomposition took {:.1} ms",
        result.occurrences.len(),
        elapsed.as_secs_f64() * 1e3
    );
    Ok(())
}

/// One occurrence of the JSON report.
fn json_item(problem: &Problem, o: &Occurrence, d: &DecompositionOutcome) -> serde_json::Value {
    let mut item = json!({
        "id": o.id,
        "links": o.links(),
        "joints": o.joints(),
        "decomposable": d.best.is_some(),
        "decompositions_tried": d.tried,
        "decompositions_feasible": d.feasible,
        "cycle_bases": d.bases,
    });
    match &d.best {
        Some(best) => {
            item["loops"] = json!(best.loops);
            item["socs"] = best
                .socs
                .iter()
                .map(|s| {
                    json!({
                        "type": s.kind(),
                        "links": s.links,
                        "nodes": s.node_names,
                        "module": s.choice.module.name(),
                        "closure": s.shape.closure,
                        "multiplicity": s.choice.multiplicity,
                    })
                })
                .collect();
            item["variables"] = variables_of(problem, best)
                .iter()
                .map(|v| json!({"name": v.name, "soc": v.soc, "lower": v.lower, "upper": v.upper}))
                .collect();
            item["combinations"] = json!(best.combinations);
            item["tabulated_combinations"] = json!(best.tabulated_combinations);
            item["motion_constraints"] = json!(best.motion_constraints);
        }
        None => {
            item["reason"] = json!(d.reason);
            item["socs"] = json!([]);
            item["variables"] = json!([]);
        }
    }
    item
}

/// One decomposable occurrence of the text report: loops, SOCs, variables, combinations.
fn print_decomposable(
    problem: &Problem,
    o: &Occurrence,
    d: &DecompositionOutcome,
    best: &Decomposition,
) {
    println!(
        "occurrence {:>3} ({} links): decomposable ({} of {} decompositions feasible, {} cycle bases)",
        o.id,
        o.links(),
        d.feasible,
        d.tried,
        d.bases
    );
    let loops: Vec<String> = best
        .loops
        .iter()
        .map(|l| l.iter().map(u32::to_string).collect::<Vec<_>>().join("-"))
        .collect();
    println!("  loops: {}", loops.join(", "));
    for (i, s) in best.socs.iter().enumerate() {
        let links: Vec<String> = s.links.iter().map(u32::to_string).collect();
        println!(
            "  SOC {i}: {:<6} links {:<8} {:<28} {} (x{})",
            s.kind(),
            links.join(","),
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
