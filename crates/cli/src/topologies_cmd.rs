//! `linksyn topologies`: number synthesis, every functionally different mechanism of the
//! atlas that contains the prescribed parts.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use linksyn_synthesis::InitialGraph;
use linksyn_synthesis::number_synthesis::{NumberSynthesis, Occurrence, search};
use linksyn_synthesis::problem::BodyRole;
use serde_json::json;

use crate::problem_input::{load_problem, search_settings};

#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  linksyn topologies examples/flap-tab.toml\n  linksyn topologies examples/flap-tab.toml --limit 0 --explain\n  linksyn topologies examples/flap-tab.toml --out out/topologies   # graphs, sketches, index.html"
)]
pub struct TopologiesArgs {
    /// The problem file (TOML).
    problem: PathBuf,
    /// Override the problem's maximum number of occurrences (0: no limit).
    #[arg(long)]
    limit: Option<usize>,
    /// Print the initial graph G_ini and its data (eqs. 1, 2 and 6) first.
    #[arg(long)]
    explain: bool,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    json: bool,
    /// Write an SVG graph and a schematic sketch of each occurrence, and an index page.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
}

/// Ids of the actuator bodies of the problem.
pub fn actuator_ids(problem: &linksyn_synthesis::Problem) -> Vec<u32> {
    problem
        .bodies
        .iter()
        .filter(|b| matches!(b.role, BodyRole::Actuator { .. }))
        .map(|b| b.id)
        .collect()
}

/// "what the actuator is joined to": the neighbours of the actuators other than the ground.
pub fn actuator_links(o: &Occurrence, actuators: &[u32], ground: u32) -> Vec<u32> {
    let mut v: Vec<u32> = actuators
        .iter()
        .flat_map(|&a| o.neighbours(a))
        .filter(|&x| x != ground)
        .collect();
    v.sort_unstable();
    v.dedup();
    v
}

pub fn run(args: &TopologiesArgs) -> anyhow::Result<()> {
    let problem = load_problem(&args.problem)?;
    let ini = InitialGraph::new(&problem);
    let settings = search_settings(&problem, &args.problem, args.limit)?;
    if args.explain && !args.json {
        println!("{}", ini.explain());
    }
    let start = Instant::now();
    let result = search(&ini, &settings)?;
    let elapsed = start.elapsed();
    let ground = problem.ground().id;
    let actuators = actuator_ids(&problem);
    if args.json {
        println!(
            "{}",
            to_json(&problem, &ini, &result, &actuators, args.explain)
        );
    } else {
        print_table(&result, &actuators, ground);
        eprintln!(
            "{} occurrences ({}searched {} atlas mechanisms, {} embeddings, {} functionally equal, {} pseudo-isomorphic) in {:.1} ms",
            result.occurrences.len(),
            if result.stats.truncated {
                "limit reached; "
            } else {
                ""
            },
            result.stats.mechanisms_searched,
            result.stats.embeddings,
            result.stats.duplicates,
            result.stats.pseudo_isomorphic,
            elapsed.as_secs_f64() * 1e3
        );
    }
    if let Some(dir) = &args.out {
        crate::sketch_files::write_topologies(dir, &problem, &result)?;
    }
    Ok(())
}

fn print_table(result: &NumberSynthesis, actuators: &[u32], ground: u32) {
    println!(
        "{:>4}  {:>5}  {:>6}  {:>6}  {:<18}  S code",
        "id", "links", "joints", "ground", "actuator joined to"
    );
    for o in &result.occurrences {
        let a: Vec<String> = actuator_links(o, actuators, ground)
            .iter()
            .map(u32::to_string)
            .collect();
        println!(
            "{:>4}  {:>5}  {:>6}  {:>6}  {:<18}  {}",
            o.id,
            o.links(),
            o.joints(),
            o.degree(ground),
            a.join(","),
            o.synthesis_code.to_hex()
        );
    }
}

fn to_json(
    problem: &linksyn_synthesis::Problem,
    ini: &InitialGraph,
    result: &NumberSynthesis,
    actuators: &[u32],
    explain: bool,
) -> serde_json::Value {
    let ground = problem.ground().id;
    let occurrences: Vec<serde_json::Value> = result
        .occurrences
        .iter()
        .map(|o| {
            let mut item = linksyn_synthesis::summary::occurrence(o);
            item["ground_degree"] = json!(o.degree(ground));
            item["actuator_joined_to"] = json!(actuator_links(o, actuators, ground));
            item
        })
        .collect();
    let mut out = json!({
        "problem": problem.name,
        "occurrences": occurrences,
        "truncated": result.stats.truncated,
        "stats": {
            "mechanisms_searched": result.stats.mechanisms_searched,
            "embeddings": result.stats.embeddings,
            "functionally_equal": result.stats.duplicates,
            "pseudo_isomorphic": result.stats.pseudo_isomorphic,
        },
    });
    if explain {
        out["initial_graph"] = json!({
            "labels": ini.labels,
            "a_ini": ini.adjacency(),
            "t_ini": ini.type_entries(),
            "n_traj": ini.n_traj,
            "v_obj": ini.v_obj,
            "deg_min": ini.deg_min,
            "deg_max": ini.deg_max,
        });
    }
    out
}
