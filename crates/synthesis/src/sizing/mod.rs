//! Sizing (steps D3 and D4, section 4.2): for every combination of SOC solution branches,
//! an optimiser over the design variables minimises the fitness of [`fitness`]; the best
//! mechanism of each combination is a solution of the alternative.
//!
//! Seeds: the optimiser of alternative `a`, combination `c` is seeded from
//! (run seed, a, c) by a fixed mixing function, so results do not depend on the order or
//! the thread in which alternatives are sized.
//!
//! Defect-free solutions: the fitness only sees the precision positions, and its best
//! individual often cannot move from one position to the next without a dead point or a
//! change of assembly (a branch defect). So the objective keeps an archive of the best
//! distinct individuals it evaluated; after the optimisation they are driven through their
//! positions ([`Alternative::drive`]) in order of fitness, and the first defect-free
//! one is kept beside the best overall (at most [`MOTION_CANDIDATES`] are tried).

pub mod fitness;

use std::sync::Mutex;
use std::time::Instant;

use crate::alternative::Alternative;
pub use crate::alternative::SizedSolution;
use crate::chain_solver::SizedMechanism;
use crate::optimize::{
    DeSettings, FnObjective, GaSettings, Objective, OptimResult, PolishSettings,
    differential_evolution, genetic_algorithm, polish, same_budget,
};
use crate::problem::{Optimizer, Problem};
use crate::results::Violations;
pub use fitness::{Evaluation, FitnessModel};

/// How many archived individuals are driven through their positions, at most, in search
/// of a defect-free solution.
pub const MOTION_CANDIDATES: usize = 100;
/// Evaluations (each with a motion analysis) of the polish of the defect-free solution.
pub const MOTION_POLISH: usize = 60;
/// Size of the archive of distinct good individuals.
const ARCHIVE: usize = 200;
/// Two archived individuals closer than this fraction of every variable's range are one.
const ARCHIVE_SPACING: f64 = 0.02;

/// The best distinct individuals seen: `(fitness, x)`, ascending; two individuals closer
/// than 1e-6 of every variable's range are one.
#[derive(Default)]
struct Archive {
    entries: Vec<(f64, Vec<f64>)>,
}

impl Archive {
    fn offer(&mut self, f: f64, x: &[f64], bounds: &[(f64, f64)]) {
        if self.entries.len() == ARCHIVE && f >= self.entries[ARCHIVE - 1].0 {
            return;
        }
        let close = |y: &[f64]| {
            x.iter()
                .zip(y)
                .zip(bounds)
                .all(|((a, b), (lo, hi))| (a - b).abs() <= ARCHIVE_SPACING * (hi - lo).max(1e-12))
        };
        if let Some(i) = self.entries.iter().position(|(_, y)| close(y)) {
            if f < self.entries[i].0 {
                self.entries.remove(i);
            } else {
                return;
            }
        }
        let at = self.entries.partition_point(|(g, _)| *g <= f);
        self.entries.insert(at, (f, x.to_vec()));
        self.entries.truncate(ARCHIVE);
    }
}

/// The sizing of one alternative.
#[derive(Clone, Debug)]
pub struct AlternativeSizing {
    /// Solutions, best fitness first (one per branch combination that has any).
    pub solutions: Vec<SizedSolution>,
    /// Lower bounds of the violation terms forced by the positions (see
    /// [`Alternative::forced_nodes`]), the smallest over the combinations with solutions.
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
    alternative: &'a Alternative<'a>,
    branches: Vec<usize>,
    bounds: Vec<(f64, f64)>,
    lambda_max: f64,
    archive: Mutex<Archive>,
}

impl<'a> SizingObjective<'a> {
    /// The objective for `branches` of `alternative`.
    pub fn new(alternative: &'a Alternative<'a>, branches: Vec<usize>) -> Self {
        SizingObjective {
            alternative,
            branches,
            bounds: alternative.bounds(),
            lambda_max: alternative.problem.sizing.lambda_max,
            archive: Mutex::default(),
        }
    }

    /// The mechanism and its evaluation, when the variables give one.
    pub fn solve(&self, x: &[f64]) -> Option<(SizedMechanism, Evaluation)> {
        let m = self.alternative.solve(x, &self.branches).ok()?;
        let e = self.alternative.evaluate(&m);
        e.fitness.is_finite().then_some((m, e))
    }
}

impl Objective for SizingObjective<'_> {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        match self.solve(x) {
            Some((_, e)) => {
                self.archive
                    .lock()
                    .expect("archive lock")
                    .offer(e.fitness, x, &self.bounds);
                e.fitness
            }
            None => self.lambda_max,
        }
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
pub fn size_alternative(alt: &Alternative<'_>, seed: u64) -> AlternativeSizing {
    let start = Instant::now();
    let problem = alt.problem;
    let forced = alt.forced_nodes();
    let mut solutions = Vec::new();
    let mut evaluations = 0;
    let mut bounds: Option<Violations> = None;
    for (ci, branches) in branch_combinations(&alt.branch_counts(), problem.sizing.max_combinations)
        .into_iter()
        .enumerate()
    {
        let objective = SizingObjective::new(alt, branches.clone());
        let (values, found) = if alt.variables.is_empty() {
            evaluations += 1;
            (Vec::new(), objective.solve(&[]))
        } else {
            let r = optimise(
                problem,
                &objective,
                derive_seed(seed, alt.occurrence.id, ci),
            );
            evaluations += r.evaluations;
            let found = objective.solve(&r.x);
            (r.x, found)
        };
        let Some((mechanism, evaluation)) = found else {
            continue;
        };
        let b = forced_violations(alt.fitness(), &mechanism, &forced);
        bounds = Some(match bounds {
            None => b,
            Some(o) => Violations {
                min_length: o.min_length.min(b.min_length),
                transmission: o.transmission.min(b.transmission),
                space: o.space.min(b.space),
            },
        });
        let best = SizedSolution {
            branches: branches.clone(),
            values,
            motion: alt.drive(&mechanism),
            mechanism,
            evaluation,
        };
        let best_is_free = best.defect_free();
        let archived = std::mem::take(&mut objective.archive.lock().expect("archive lock").entries);
        solutions.push(best);
        if !best_is_free {
            solutions.extend(defect_free_from_archive(
                &objective,
                &archived,
                &mut evaluations,
            ));
        }
    }
    // Defect-free first, then by fitness: a defective solution never ranks above them.
    solutions.sort_by(|a, b| {
        (!a.defect_free(), a.evaluation.fitness)
            .partial_cmp(&(!b.defect_free(), b.evaluation.fitness))
            .expect("finite fitness")
    });
    AlternativeSizing {
        solutions,
        bounds: bounds.unwrap_or_default(),
        evaluations,
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// The violation terms over the nodes no variable can move: what the positions force.
fn forced_violations(fitness: &FitnessModel, m: &SizedMechanism, forced: &[bool]) -> Violations {
    Violations {
        min_length: fitness.min_length_term(m, |i| forced[i]),
        transmission: fitness.transmission_term(m, |i| forced[i]),
        space: fitness.space_term(m, |i| forced[i]),
    }
}

/// The best defect-free individual of the archive (at most [`MOTION_CANDIDATES`] tried),
/// refined with the motion in the loop: a short polish that only accepts defect-free
/// individuals (never worse than where it starts). Adds its evaluations to `evaluations`.
fn defect_free_from_archive(
    objective: &SizingObjective<'_>,
    archived: &[(f64, Vec<f64>)],
    evaluations: &mut usize,
) -> Option<SizedSolution> {
    let alt = objective.alternative;
    let sized = |x: &[f64]| -> Option<SizedSolution> {
        let (m, e) = objective.solve(x)?;
        Some(SizedSolution {
            branches: objective.branches.clone(),
            values: x.to_vec(),
            motion: alt.drive(&m),
            mechanism: m,
            evaluation: e,
        })
    };
    let free = archived
        .iter()
        .take(MOTION_CANDIDATES)
        .find_map(|(_, x)| sized(x).filter(SizedSolution::defect_free))?;
    let motion_objective = FnObjective::new(objective.bounds().to_vec(), |x: &[f64]| {
        sized(x)
            .filter(SizedSolution::defect_free)
            .map_or(objective.lambda_max, |s| s.evaluation.fitness)
    });
    let settings = PolishSettings {
        max_evaluations: Some(MOTION_POLISH),
        ..PolishSettings::default()
    };
    let r = polish(&motion_objective, &free.values, &settings);
    *evaluations += r.evaluations;
    Some(
        sized(&r.x)
            .filter(SizedSolution::defect_free)
            .unwrap_or(free),
    )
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
