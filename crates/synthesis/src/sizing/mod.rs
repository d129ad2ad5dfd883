//! Sizing (steps D3 and D4, section 4.2): for every combination of SOC solution branches,
//! an optimiser over the design variables minimises the fitness of [`fitness`]; the best
//! mechanism of each combination is a solution of the alternative. The combinations share
//! the alternative's evaluation budget by default ([`BranchBudget`],
//! `[sizing] branch_budget`).
//!
//! Seeds: the optimiser of alternative `a`, combination `c` is seeded from
//! (run seed, a, c) by a fixed mixing function, so results do not depend on the order or
//! the thread in which alternatives are sized.
//!
//! The motion is inside the search ([`motion_search`]): a candidate the optimiser keeps is
//! swept along its motion, defects are constraints, and q_T counts the transmission along
//! the motion. After the optimisation the best distinct candidates (the runs' results and
//! an archive of the best individuals) are confirmed in order by the fine motion analysis
//! ([`Alternative::drive`]) until one is defect-free; at most [`FINALISTS`] are tried.

pub mod fitness;
pub mod motion_search;

use std::sync::Mutex;
use std::time::Instant;

use crate::alternative::Alternative;
pub use crate::alternative::SizedSolution;
use crate::chain_solver::SizedMechanism;
use crate::motion::MotionFindings;
use crate::optimize::{
    DePopulation, DeSettings, GaSettings, Objective, OptimResult, PolishSettings, Restarts,
    differential_evolution, differential_evolution_from, genetic_algorithm, polish, restarts,
    same_budget,
};
use crate::problem::{BranchBudget, Optimizer, Problem};
use crate::results::Violations;
pub use fitness::{Evaluation, FitnessModel};
pub use motion_search::{MotionCheck, MotionVerdict, NO_SOLUTION_TIER, search_value};

/// How many candidates, at most, the fine motion analysis confirms per branch combination
/// in search of a defect-free one.
pub const FINALISTS: usize = 12;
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
    /// [`crate::chain_solver::ChainSolver::forced_nodes`]), the smallest over the combinations with solutions.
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

/// The objective of one branch combination: the value of [`motion_search`] (the fitness
/// with the motion along it, defects as constraints), or the no-solution penalty.
pub struct SizingObjective<'a> {
    alternative: &'a Alternative<'a>,
    motion: Option<&'a MotionCheck>,
    branches: Vec<usize>,
    bounds: Vec<(f64, f64)>,
    lambda_max: f64,
    archive: Mutex<Archive>,
}

impl<'a> SizingObjective<'a> {
    /// The objective for `branches` of `alternative`; without a motion check (a mechanism
    /// without an input to drive), the fitness at the positions.
    pub fn new(
        alternative: &'a Alternative<'a>,
        motion: Option<&'a MotionCheck>,
        branches: Vec<usize>,
    ) -> Self {
        SizingObjective {
            alternative,
            motion,
            branches,
            bounds: alternative.bounds(),
            lambda_max: alternative.problem.sizing.lambda_max,
            archive: Mutex::default(),
        }
    }

    /// The mechanism and its evaluation at the precision positions, when the variables give
    /// one.
    pub fn solve(&self, x: &[f64]) -> Option<(SizedMechanism, Evaluation)> {
        let m = self.alternative.solve(x, &self.branches).ok()?;
        let e = self.alternative.evaluate(&m);
        e.fitness.is_finite().then_some((m, e))
    }

    /// The value of `x`, exact when at most `cutoff` (the sweep is skipped when the
    /// position fitness, a lower bound, already exceeds it).
    fn value(&self, x: &[f64], cutoff: f64) -> f64 {
        let Some((m, e)) = self.solve(x) else {
            return NO_SOLUTION_TIER * self.lambda_max;
        };
        let Some(check) = self.motion else {
            return e.fitness;
        };
        if e.fitness > cutoff {
            return e.fitness;
        }
        let verdict = check.check(&m);
        let along = self
            .alternative
            .fitness()
            .with_transmission(e, verdict.transmission);
        search_value(self.lambda_max, along.fitness, &verdict)
    }
}

impl Objective for SizingObjective<'_> {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        self.evaluate_below(x, f64::INFINITY)
    }
    fn evaluate_below(&self, x: &[f64], cutoff: f64) -> f64 {
        let v = self.value(x, cutoff);
        if v <= cutoff && v < NO_SOLUTION_TIER * self.lambda_max {
            self.archive
                .lock()
                .expect("archive lock")
                .offer(v, x, &self.bounds);
        }
        v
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

/// The searches of an alternative's branch combinations (one objective each, seeds from
/// `seed` and the alternative `id`), spending the evaluation budget as
/// `[sizing] branch_budget` says ([`BranchBudget`]); every combination's runs, in order.
/// The budget of one combination is the paper's GA budget (individuals per variable ×
/// variables × (generations + 1)).
fn search_combinations(
    problem: &Problem,
    objectives: &[SizingObjective<'_>],
    seed: u64,
    id: usize,
) -> Vec<Vec<OptimResult>> {
    let n = objectives.len();
    let Some(first) = objectives.first() else {
        return Vec::new();
    };
    let whole = same_budget(first, &ga_settings(problem, 0));
    let seed_of = |ci: usize| derive_seed(seed, id, ci);
    let each = |budget: usize| -> Vec<Vec<OptimResult>> {
        objectives
            .iter()
            .enumerate()
            .map(|(ci, o)| optimise(problem, o, seed_of(ci), budget))
            .collect()
    };
    let racing = problem.sizing.optimizer == Optimizer::DifferentialEvolution
        && problem.sizing.restarts <= 1;
    match problem.sizing.branch_budget {
        _ if n == 1 => each(whole),
        BranchBudget::Each => each(whole),
        BranchBudget::Race if racing => race(problem, objectives, whole, seed_of),
        BranchBudget::Split | BranchBudget::Race => each((whole / n).max(1)),
    }
}

/// Marks the random stream of a race's second stage (see [`race`]).
const CONTINUATION_STREAM: u64 = 0xA076_1D64_78BD_642F;

/// The race of [`BranchBudget::Race`] for `budget` evaluations over `objectives`: each
/// combination's DE is scouted on an equal share of half the budget left after the
/// polish (at least two generations); the combination with the best scout value continues
/// from its population with the rest, and its best is polished (`optimise`'s polish
/// budget). The others keep their scouts' results: they are reported, but their values
/// are the scouts' and rank below the winner's unless the race chose badly.
fn race(
    problem: &Problem,
    objectives: &[SizingObjective<'_>],
    budget: usize,
    seed_of: impl Fn(usize) -> u64,
) -> Vec<Vec<OptimResult>> {
    let n = objectives.len();
    let dim = objectives[0].bounds().len();
    let de = |evaluations: usize, seed: u64| DeSettings {
        individuals_per_variable: problem.sizing.individuals_per_variable,
        max_evaluations: Some(evaluations),
        ..DeSettings::with_seed(seed)
    };
    let polish_budget = polish_budget(dim, budget);
    let search = budget - polish_budget;
    let population = de(0, 0).population(dim);
    let scout = (search / (2 * n)).max(2 * population).min(search / n);
    let mut scouts: Vec<(OptimResult, DePopulation)> = objectives
        .iter()
        .enumerate()
        .map(|(ci, o)| differential_evolution_from(o, &de(scout, seed_of(ci)), None))
        .collect();
    let winner = (0..n)
        .min_by(|&a, &b| scouts[a].0.f.total_cmp(&scouts[b].0.f))
        .unwrap_or(0);
    let rest = search - n * scout;
    if rest > 0 {
        let start = std::mem::take(&mut scouts[winner].1);
        let seed = seed_of(winner) ^ CONTINUATION_STREAM;
        let (more, end) =
            differential_evolution_from(&objectives[winner], &de(rest, seed), Some(start));
        let (best, population) = &mut scouts[winner];
        let evaluations = best.evaluations + more.evaluations;
        if more.f < best.f {
            *best = more;
        }
        best.evaluations = evaluations;
        *population = end;
    }
    scouts
        .into_iter()
        .enumerate()
        .map(|(ci, (r, _))| {
            if ci != winner || polish_budget == 0 {
                return vec![r];
            }
            let refined = polish(
                &objectives[ci],
                &r.x,
                &PolishSettings {
                    max_evaluations: Some(polish_budget),
                    ..PolishSettings::default()
                },
            );
            let evaluations = r.evaluations + refined.evaluations;
            let best = if refined.f <= r.f { refined } else { r };
            vec![OptimResult {
                evaluations,
                ..best
            }]
        })
        .collect()
}

/// The evaluations of the final Nelder–Mead polish for `dim` variables within `budget`.
fn polish_budget(dim: usize, budget: usize) -> usize {
    (100 * (dim + 1)).min(budget / 2)
}

/// Runs the problem's optimiser on one objective within `budget` evaluations, as
/// `restarts` independent
/// runs on equal shares ([`crate::optimize::restarts()`]), each finished by a Nelder–Mead
/// polish of the same (motion-aware) objective; the polishes take 100 (n + 1) evaluations
/// in all. Returns every run's result.
///
/// The default global optimiser is differential evolution (`BENCHMARKS.md`: on the
/// flap-tab's alternatives, at the same budget, it beat the paper's GA).
pub fn optimise(
    problem: &Problem,
    objective: &SizingObjective<'_>,
    seed: u64,
    budget: usize,
) -> Vec<OptimResult> {
    let runs = problem.sizing.restarts.max(1);
    let polish_budget = polish_budget(objective.bounds().len(), budget);
    let plan = Restarts {
        runs,
        budget,
        refine: polish_budget / runs,
    };
    let global =
        |o: &SizingObjective<'_>, run_seed: u64, evaluations: usize| match problem.sizing.optimizer
        {
            Optimizer::Genetic => genetic_algorithm(
                o,
                &GaSettings {
                    max_evaluations: Some(evaluations),
                    ..ga_settings(problem, run_seed)
                },
            ),
            Optimizer::DifferentialEvolution => differential_evolution(
                o,
                &DeSettings {
                    individuals_per_variable: problem.sizing.individuals_per_variable,
                    max_evaluations: Some(evaluations),
                    ..DeSettings::with_seed(run_seed)
                },
            ),
        };
    let refine = |o: &SizingObjective<'_>, r: &OptimResult, evaluations: usize| {
        polish(
            o,
            &r.x,
            &PolishSettings {
                max_evaluations: Some(evaluations),
                ..PolishSettings::default()
            },
        )
    };
    restarts(objective, &plan, seed, global, refine)
}

/// Sizes one decomposable alternative.
pub fn size_alternative(alt: &Alternative<'_>, seed: u64) -> AlternativeSizing {
    let start = Instant::now();
    let problem = alt.problem;
    let check = alt
        .linkage
        .clone()
        .map(|l| MotionCheck::new(l, problem.sizing.delta));
    let forced = alt.forced_nodes();
    let mut solutions = Vec::new();
    let mut evaluations = 0;
    let mut bounds: Option<Violations> = None;
    let objectives: Vec<SizingObjective<'_>> =
        branch_combinations(&alt.branch_counts(), problem.sizing.max_combinations)
            .into_iter()
            .map(|branches| SizingObjective::new(alt, check.as_ref(), branches))
            .collect();
    let searched = if alt.variables.is_empty() {
        Vec::new()
    } else {
        search_combinations(problem, &objectives, seed, alt.occurrence.id)
    };
    for (ci, objective) in objectives.iter().enumerate() {
        let branches = objective.branches.clone();
        let mut candidates: Vec<Vec<f64>> = match searched.get(ci) {
            None => {
                evaluations += 1;
                vec![Vec::new()]
            }
            Some(runs) => {
                evaluations += runs.iter().map(|r| r.evaluations).sum::<usize>();
                let mut by_value: Vec<(f64, Vec<f64>)> =
                    runs.iter().map(|r| (r.f, r.x.clone())).collect();
                by_value.extend(std::mem::take(
                    &mut objective.archive.lock().expect("archive lock").entries,
                ));
                by_value.sort_by(|a, b| a.0.total_cmp(&b.0));
                by_value.into_iter().map(|(_, x)| x).collect()
            }
        };
        candidates.dedup();
        let confirmed = confirm(objective, &candidates, |m| alt.drive(m), alt.fitness());
        let Some(first) = confirmed.first() else {
            continue;
        };
        let b = forced_violations(alt.fitness(), &first.mechanism, &forced);
        bounds = Some(match bounds {
            None => b,
            Some(o) => Violations {
                min_length: o.min_length.min(b.min_length),
                transmission: o.transmission.min(b.transmission),
                space: o.space.min(b.space),
            },
        });
        solutions.extend(confirmed.into_iter().map(|mut s| {
            s.branches = branches.clone();
            s
        }));
    }
    sort_solutions(&mut solutions, problem.sizing.delta);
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

/// The solutions of one branch combination: the candidates (best value first) are driven
/// through their positions by the fine motion analysis, in order, until one is defect-free
/// (at most [`FINALISTS`]); the best-valued candidate is kept too when it is not that one.
/// Each solution's evaluation takes q_T along its fine motion.
fn confirm(
    objective: &SizingObjective<'_>,
    candidates: &[Vec<f64>],
    analyse: impl Fn(&SizedMechanism) -> Option<MotionFindings>,
    fitness: &FitnessModel,
) -> Vec<SizedSolution> {
    let mut out: Vec<SizedSolution> = Vec::new();
    for x in candidates.iter().take(FINALISTS) {
        let Some((mechanism, at_positions)) = objective.solve(x) else {
            continue;
        };
        let motion = analyse(&mechanism);
        let evaluation = match &motion {
            Some(f) => fitness.with_transmission(at_positions, f.transmission_outside),
            None => at_positions,
        };
        let s = SizedSolution {
            branches: Vec::new(),
            values: x.clone(),
            mechanism,
            evaluation,
            motion,
        };
        let free = s.defect_free();
        if out.is_empty() || free {
            out.push(s);
        }
        if free {
            break;
        }
    }
    out
}

/// Ranks solutions: defect-free first; among them those whose smallest transmission angle
/// along the motion is at least δ; then by fitness.
pub fn sort_solutions(solutions: &mut [SizedSolution], delta: f64) {
    solutions.sort_by(|a, b| rank_key(a, delta).total_cmp_key(&rank_key(b, delta)));
}

/// (has a defect, transmission below δ, fitness): smaller is better.
fn rank_key(s: &SizedSolution, delta: f64) -> RankKey {
    let below = s
        .motion
        .as_ref()
        .and_then(|m| m.min_transmission_deg)
        .is_some_and(|t| t < delta.to_degrees());
    RankKey(!s.defect_free(), below, s.evaluation.fitness)
}

/// See [`rank_key`].
struct RankKey(bool, bool, f64);

impl RankKey {
    fn total_cmp_key(&self, other: &Self) -> std::cmp::Ordering {
        (self.0, self.1)
            .cmp(&(other.0, other.1))
            .then(self.2.total_cmp(&other.2))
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
