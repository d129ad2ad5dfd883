//! `linksyn decompose`: for every occurrence of the number synthesis, whether it can be
//! decomposed into single open chains solvable by the available modules, and how.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use linksyn_synthesis::InitialGraph;
use linksyn_synthesis::decomposition::{
    DecompositionOutcome, decompose, numeric_would_decompose, successive_order, variables_of,
};
use linksyn_synthesis::number_synthesis::search;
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
    // Section 5: which decomposable alternatives a task-by-task designer reaches too.
    let successive: Vec<Option<Vec<u32>>> = result
        .occurrences
        .iter()
        .zip(&outcomes)
        .map(|(o, d)| d.best.as_ref().and_then(|_| successive_order(&problem, o)))
        .collect();
    let reached = successive.iter().filter(|s| s.is_some()).count();
    // Issue 12's numeric module is not implemented: how many rejected occurrences it
    // would finish (rigid links solved numerically), as an analysis.
    let numeric_start = Instant::now();
    let numeric: Vec<Option<Vec<u32>>> = result
        .occurrences
        .par_iter()
        .zip(&outcomes)
        .map(|(o, d)| match d.best {
            None => numeric_would_decompose(&problem, o),
            Some(_) => None,
        })
        .collect();
    let unlocked = numeric.iter().filter(|n| n.is_some()).count();
    let numeric_elapsed = numeric_start.elapsed();
    if args.json {
        let items: Vec<serde_json::Value> = result
            .occurrences
            .iter()
            .zip(&outcomes)
            .zip(&successive)
            .zip(&numeric)
            .map(|(((o, d), succ), num)| {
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
                        item["variables"] = variables_of(&problem, best)
                            .iter()
                            .map(|v| json!({"name": v.name, "soc": v.soc, "lower": v.lower, "upper": v.upper}))
                            .collect();
                        item["combinations"] = json!(best.combinations);
                        item["tabulated_combinations"] = json!(best.tabulated_combinations);
                        item["motion_constraints"] = json!(best.motion_constraints);
                        item["successive"] = json!(succ);
                    }
                    None => {
                        item["reason"] = json!(d.reason);
                        item["numeric_rigid_links"] = json!(num);
                        item["socs"] = json!([]);
                        item["variables"] = json!([]);
                    }
                }
                item
            })
            .collect();
        println!(
            "{}",
            json!({"problem": problem.name, "decomposable": feasible, "successive": reached, "numeric_would_decompose": unlocked, "occurrences": items})
        );
        return Ok(());
    }
    for (((o, d), succ), num) in result
        .occurrences
        .iter()
        .zip(&outcomes)
        .zip(&successive)
        .zip(&numeric)
    {
        match &d.best {
            None if args.feasible_only => {}
            None => {
                println!(
                    "occurrence {:>3} ({} links): not decomposable: {}",
                    o.id,
                    o.links(),
                    d.reason.as_deref().unwrap_or("")
                );
                if let Some(links) = num {
                    println!(
                        "  a numeric module for rigid links (not implemented) would finish it, solving link(s) {}",
                        links
                            .iter()
                            .map(u32::to_string)
                            .collect::<Vec<_>>()
                            .join(", ")
                    );
                }
            }
            Some(best) => {
                println!(
                    "occurrence {:>3} ({} links): decomposable ({} solving orders, {} states explored); {}",
                    o.id,
                    o.links(),
                    d.orders,
                    d.states,
                    match succ {
                        Some(order) => format!(
                            "successive synthesis reaches it (bodies {})",
                            order
                                .iter()
                                .map(u32::to_string)
                                .collect::<Vec<_>>()
                                .join(" then ")
                        ),
                        None => "simultaneous synthesis only".to_string(),
                    }
                );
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
                let vars = variables_of(&problem, best);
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
        }
    }
    eprintln!(
        "{feasible} of {} occurrences decomposable ({reached} reachable by successive synthesis); decomposition took {:.1} ms; {unlocked} more would decompose with a numeric module for rigid links (not implemented; analysis {:.1} ms)",
        result.occurrences.len(),
        elapsed.as_secs_f64() * 1e3,
        numeric_elapsed.as_secs_f64() * 1e3
    );
    Ok(())
}
