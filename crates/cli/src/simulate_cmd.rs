//! `linksyn simulate`: the motion analysis of one solution of a `results.json`, from the
//! file alone (plus, optionally, the problem for the allowed space).

use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Context, anyhow, bail};
use clap::Args;
use linksyn_synthesis::motion::analyse_input;
use linksyn_synthesis::problem::SizingSettings;
use linksyn_synthesis::readback::motion_input;
use linksyn_synthesis::results::{Alternative, Results, Solution};

use crate::output::write_atomic;
use crate::problem_input::load_problem_of_results;

#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  linksyn simulate out/flap-tab/results.json --alternative 46 --solution 1\n  linksyn simulate out/flap-tab/results.json --alternative 46 --solution 1 --problem examples/flap-tab.toml --csv motion.csv"
)]
pub struct SimulateArgs {
    /// A results.json written by `linksyn synth`.
    results: PathBuf,
    /// The alternative (occurrence id).
    #[arg(long)]
    alternative: usize,
    /// The solution's rank within the alternative.
    #[arg(long, default_value_t = 1)]
    solution: usize,
    /// The problem file, for the allowed space (the continuous space violation).
    #[arg(long)]
    problem: Option<PathBuf>,
    /// Write the sampled motion as CSV: input angle, then x and y of every node.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
}

/// Reads a results file with a clear error.
pub fn read_results(path: &std::path::Path) -> anyhow::Result<Results> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    linksyn_synthesis::results::read(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

/// The alternative and solution asked for.
pub fn find(
    results: &Results,
    alternative: usize,
    rank: usize,
) -> anyhow::Result<(&Alternative, &Solution)> {
    let alt = results
        .alternatives
        .iter()
        .find(|a| a.id == alternative)
        .ok_or_else(|| anyhow!("no alternative {alternative} in the results"))?;
    let sol = alt
        .solutions
        .iter()
        .find(|s| s.rank == rank)
        .ok_or_else(|| {
            anyhow!(
                "alternative {alternative} ({}) has no solution of rank {rank} ({} solutions)",
                alt.status,
                alt.solutions.len()
            )
        })?;
    Ok((alt, sol))
}

pub fn run(args: &SimulateArgs) -> anyhow::Result<()> {
    let results = read_results(&args.results)?;
    let (alt, sol) = find(&results, args.alternative, args.solution)?;
    let (polygon, delta) = match &args.problem {
        Some(p) => {
            let problem = load_problem_of_results(p, &results)?;
            (problem.allowed_space, problem.sizing.delta)
        }
        None => (None, SizingSettings::default().delta),
    };
    let input = motion_input(alt, sol, polygon, delta).with_context(|| {
        format!(
            "{}: alternative {} solution {}",
            args.results.display(),
            alt.id,
            sol.rank
        )
    })?;
    let Some(f) = analyse_input(&input) else {
        bail!(
            "the position solver refused this linkage (its degrees of freedom are not its inputs, or a moving body has no joint, or a slider is malformed)"
        );
    };
    println!(
        "alternative {} solution {}: fitness {:.6}",
        alt.id, sol.rank, sol.fitness
    );
    let degrees = |angles: &[f64]| -> String {
        let each: Vec<String> = angles
            .iter()
            .map(|a| format!("{:.4}", a.to_degrees()))
            .collect();
        each.join(", ")
    };
    if f.input_is_stroke {
        let each: Vec<String> = f.input_angles.iter().map(|s| format!("{s:.6}")).collect();
        println!(
            "input {} strokes at the precision positions: [{}]",
            sol.input.joint,
            each.join(", ")
        );
    } else {
        println!(
            "input {} angles at the precision positions: [{}] deg",
            sol.input.joint,
            degrees(&f.input_angles)
        );
    }
    for (further, angles) in sol.further_inputs.iter().zip(&f.coupled_angles) {
        println!(
            "input {} (driven jointly) angles at the precision positions: [{}] deg",
            further.joint,
            degrees(angles)
        );
    }
    if f.defects.is_empty() {
        println!("defects: none (the input reaches every position, in order, on one branch)");
    } else {
        println!("defects:");
        for d in &f.defects {
            println!("  - {d}");
        }
    }
    match (f.min_transmission_deg, f.min_transmission_at) {
        (Some(t), Some((at, node))) => println!(
            "smallest transmission angle along the motion: {t:.3} deg, at joint {} with the input at {at:.2}{}",
            sol.nodes[node].name,
            if f.input_is_stroke {
                " (stroke)"
            } else {
                " deg"
            }
        ),
        _ => println!("no transmission angle watched"),
    }
    if args.problem.is_some() {
        println!(
            "largest joint distance outside the allowed space along the motion: {:.6}",
            f.space_violation_continuous
        );
    }
    println!("samples: {}", f.trajectories.input_deg.len());
    if let Some(path) = &args.csv {
        let mut csv = String::from("input_deg");
        for further in &sol.further_inputs {
            let _ = write!(csv, ",{}_deg", further.joint);
        }
        for n in &sol.nodes {
            let _ = write!(csv, ",{0}_x,{0}_y", n.name);
        }
        csv.push('\n');
        for (s, a) in f.trajectories.input_deg.iter().enumerate() {
            let _ = write!(csv, "{a}");
            for further in &f.trajectories.further_inputs_deg {
                let _ = write!(csv, ",{}", further[s]);
            }
            for p in &f.trajectories.positions {
                let _ = write!(csv, ",{},{}", p[s][0], p[s][1]);
            }
            csv.push('\n');
        }
        write_atomic(path, csv.as_bytes())?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
