//! GA vs DE vs random search on the same budget (the GA's default budget,
//! `10·n × (120 + 1)` evaluations) on Rosenbrock-5 and Rastrigin-8: time per run.
//! The best `f` of each is printed once per case (median over seeds 0..5) so the comparison
//! can be recorded next to the times; the test `compare_same_budget` prints the same table.

use linksyn_synthesis::optimize::test_functions::TestFunction;
use linksyn_synthesis::optimize::{
    DeSettings, GaSettings, OptimResult, differential_evolution, genetic_algorithm, random_search,
    same_budget,
};

fn main() {
    for (name, f) in cases() {
        let line: Vec<String> = OPTIMISERS
            .iter()
            .map(|&o| {
                let mut best: Vec<f64> = (0..5).map(|s| run(o, &f, s).f).collect();
                best.sort_by(f64::total_cmp);
                format!("{o} {:.4e}", best[2])
            })
            .collect();
        eprintln!("{name}: median best f over 5 seeds: {}", line.join(", "));
    }
    divan::main();
}

const OPTIMISERS: [&str; 3] = ["ga", "de", "random"];

fn cases() -> [(&'static str, TestFunction); 2] {
    [
        ("rosenbrock5", TestFunction::rosenbrock(5)),
        ("rastrigin8", TestFunction::rastrigin(8)),
    ]
}

fn run(optimiser: &str, f: &TestFunction, seed: u64) -> OptimResult {
    let budget = same_budget(f, &GaSettings::default());
    match optimiser {
        "ga" => genetic_algorithm(
            f,
            &GaSettings {
                seed,
                max_evaluations: Some(budget),
                ..GaSettings::default()
            },
        ),
        "de" => differential_evolution(
            f,
            &DeSettings {
                seed,
                max_evaluations: Some(budget),
                ..DeSettings::default()
            },
        ),
        _ => random_search(f, budget, seed),
    }
}

#[divan::bench(args = OPTIMISERS)]
fn rosenbrock5(optimiser: &str) -> f64 {
    run(optimiser, &TestFunction::rosenbrock(5), 0).f
}

#[divan::bench(args = OPTIMISERS)]
fn rastrigin8(optimiser: &str) -> f64 {
    run(optimiser, &TestFunction::rastrigin(8), 0).f
}
