//! Sizing (steps D3 and D4, section 4.2): for every combination of SOC solution branches,
//! an optimiser over the design variables minimises the fitness of [`fitness`]; the best
//! mechanism of each combination is a solution of the alternative.
//!
//! Seeds: the optimiser of alternative `a`, combination `c` is seeded from
//! (run seed, a, c) by a fixed mixing function, so results do not depend on the order or
//! the thread in which alternatives are sized.

pub mod fitness;

use std::time::Instant;

use crate::chain_solver::{ChainSolver, SizedMechanism};
use crate::decomposition::{Decomposition, variables_of};
use crate::nodes::NodeModel;
use crate::number_synthesis::Occurrence;
use crate::optimize::{
    DeSettings, GaSettings, Objective, OptimResult, PolishSettings, differential_evolution,
    genetic_algorithm, same_budget,
};
use crate::problem::{Optimizer, Problem};
use crate::results::Violations;
pub use fitness::{Evaluation, FitnessModel};

/// One sized mechanism of an alternative.
#[derive(Clone, Debug)]
pub struct SizedSolution {
    /// Branch chosen in each SOC.
    pub branches: Vec<usize>,
    /// Design variable values (in the order of [`variables_of`]).
    pub values: Vec<f64>,
    /// The mechanism.
    pub mechanism: SizedMechanism,
    /// Its fitness terms.
    pub evaluation: Evaluation,
}

/// The sizing of one alternative.
#[derive(Clone, Debug)]
pub struct AlternativeSizing {
    /// Solutions, best fitness first (one per branch combination that has any).
    pub solutions: Vec<SizedSolution>,
    /// Lower bounds of the violation terms forced by the positions (see
    /// [`ChainSolver::forced_nodes`]), the smallest over the combinations with solutions.
    pub bounds: Violations,
    /// Fitness evaluations spent.
    pub evaluations: usize,
    /// Wall time, seconds.
    pub seconds: f64,
}

/// Mixes the run seed with the alternative and combination (SplitMix64 finaliser), so each
/// optimisation has its own stream whatever the thread.
pub fn derive_seed(seed: u64, alternative: usize, combination: usize) -> u64 {
    let mut z = seed
        ^ (alternative as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (combination as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The objective of one branch combination: the fitness, or λ_max without a solution.
pub struct SizingObjective<'a> {
    solver: &'a ChainSolver,
    fitness: &'a FitnessModel,
    branches: Vec<usize>,
    bounds: Vec<(f64, f64)>,
    lambda_max: f64,
}

impl<'a> SizingObjective<'a> {
    /// The objective for `branches`.
    pub fn new(
        problem: &Problem,
        solver: &'a ChainSolver,
        fitness: &'a FitnessModel,
        branches: Vec<usize>,
    ) -> Self {
        let bounds = variables_of(problem, solver.decomposition())
            .iter()
            .map(|v| (v.lower, v.upper))
            .collect();
        SizingObjective {
            solver,
            fitness,
            branches,
            bounds,
            lambda_max: problem.sizing.lambda_max,
        }
    }

    /// The mechanism and its evaluation, when the variables give one.
    pub fn solve(&self, x: &[f64]) -> Option<(SizedMechanism, Evaluation)> {
        let m = self.solver.solve(x, &self.branches).ok()?;
        let e = self.fitness.evaluate(&m);
        e.fitness.is_finite().then_some((m, e))
    }
}

impl Objective for SizingObjective<'_> {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        self.solve(x).map_or(self.lambda_max, |(_, e)| e.fitness)
    }
}

/// Every combination of usable branches, in lexicographic order, at most `cap`.
pub fn branch_combinations(counts: &[usize], cap: Option<usize>) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for &c in counts {
        out = out
            .into_iter()
            .flat_map(|p| (0..c).map(move |b| [p.clone(), vec![b]].concat()))
            .collect();
    }
    if let Some(c) = cap {
        out.truncate(c);
    }
    out
}

/// The GA settings of the problem for one optimisation.
pub fn ga_settings(problem: &Problem, seed: u64) -> GaSettings {
    let s = &problem.sizing;
    GaSettings {
        individuals_per_variable: s.individuals_per_variable,
        generations: s.generations,
        crossover: s.crossover,
        mutation: s.mutation,
        ..GaSettings::with_seed(seed)
    }
}

/// Runs the problem's optimiser on one objective, then a Nelder–Mead polish, within the
/// budget of the paper's GA (individuals per variable × variables × (generations + 1)):
/// the polish takes 100 (n + 1) evaluations of it, the global search the rest.
///
/// The default is differential evolution: on the flap-tab's decomposable alternatives, on
/// the same budget, DE + polish gave the better fitness in 27 of 42 runs (14 alternatives ×
/// 3 seeds) and beat a random search of ten times the budget in 41 of 42, against 31 for
/// the GA + polish (`BENCHMARKS.md`).
pub fn optimise(problem: &Problem, objective: &SizingObjective<'_>, seed: u64) -> OptimResult {
    let ga = ga_settings(problem, seed);
    let budget = same_budget(objective, &ga);
    let polish_budget = (100 * (objective.bounds().len() + 1)).min(budget / 2);
    let global = budget - polish_budget;
    let polish_settings = PolishSettings {
        max_evaluations: Some(polish_budget),
        ..PolishSettings::default()
    };
    let result = match problem.sizing.optimizer {
        Optimizer::Genetic => genetic_algorithm(
            objective,
            &GaSettings {
                max_evaluations: Some(global),
                ..ga
            },
        ),
        Optimizer::DifferentialEvolution => differential_evolution(
            objective,
            &DeSettings {
                individuals_per_variable: problem.sizing.individuals_per_variable,
                max_evaluations: Some(global),
                ..DeSettings::with_seed(seed)
            },
        ),
    };
    result.polished(objective, &polish_settings)
}

/// Sizes one decomposable alternative.
pub fn size_alternative(
    problem: &Problem,
    occurrence: &Occurrence,
    decomposition: &Decomposition,
    seed: u64,
) -> AlternativeSizing {
    let start = Instant::now();
    let model = NodeModel::new(problem, occurrence);
    let solver = ChainSolver::new(problem, occurrence, decomposition);
    let fitness = FitnessModel::new(problem, &model, decomposition);
    let forced = solver.forced_nodes();
    let dims = variables_of(problem, decomposition).len();
    let mut solutions = Vec::new();
    let mut evaluations = 0;
    let mut bounds: Option<Violations> = None;
    for (ci, branches) in
        branch_combinations(&solver.branch_counts(), problem.sizing.max_combinations)
            .into_iter()
            .enumerate()
    {
        let objective = SizingObjective::new(problem, &solver, &fitness, branches.clone());
        let (values, found) = if dims == 0 {
            evaluations += 1;
            (Vec::new(), objective.solve(&[]))
        } else {
            let r = optimise(problem, &objective, derive_seed(seed, occurrence.id, ci));
            evaluations += r.evaluations;
            let found = objective.solve(&r.x);
            (r.x, found)
        };
        let Some((mechanism, evaluation)) = found else {
            continue;
        };
        let b = Violations {
            min_length: fitness.min_length_term(&mechanism, |i| forced[i]),
            transmission: fitness.transmission_term(&mechanism, |i| forced[i]),
            space: fitness.space_term(&mechanism, |i| forced[i]),
        };
        bounds = Some(match bounds {
            None => b,
            Some(o) => Violations {
                min_length: o.min_length.min(b.min_length),
                transmission: o.transmission.min(b.transmission),
                space: o.space.min(b.space),
            },
        });
        solutions.push(SizedSolution {
            branches,
            values,
            mechanism,
            evaluation,
        });
    }
    solutions.sort_by(|a, b| a.evaluation.fitness.total_cmp(&b.evaluation.fitness));
    AlternativeSizing {
        solutions,
        bounds: bounds.unwrap_or_default(),
        evaluations,
        seconds: start.elapsed().as_secs_f64(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combinations_and_seeds() {
        assert_eq!(
            branch_combinations(&[1, 2, 1], None),
            vec![vec![0, 0, 0], vec![0, 1, 0]]
        );
        assert_eq!(branch_combinations(&[2, 2], Some(3)).len(), 3);
        assert_eq!(branch_combinations(&[], None), vec![Vec::<usize>::new()]);
        assert_eq!(derive_seed(1, 2, 3), derive_seed(1, 2, 3));
        assert_ne!(derive_seed(1, 2, 3), derive_seed(1, 3, 2));
    }
}
