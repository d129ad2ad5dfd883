//! Restarts: `runs` independent runs of one optimiser on equal shares of one budget, each
//! from its own seed and finished by its own refinement, all results kept.
//!
//! Why: on a multimodal fitness with constraints (the sizing, where most of the space is
//! defective or has no solution) one population tends to settle in one basin; several
//! smaller ones explore several, and the caller can keep the best of each (distinct
//! candidates) rather than only one. The optimiser and the refinement are closures, so the
//! same driver serves the GA, DE, or a motion-aware polish, over any [`Objective`].
//!
//! Seeds: run `k` gets `seed ^ (k · 0x9E37_79B9_7F4A_7C15)` (run 0 keeps `seed`), so a single
//! run is the plain optimiser. Deterministic: same seed, same results.

use super::{Objective, OptimResult};

/// How to split a search into restarts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Restarts {
    /// Independent runs (at least 1).
    pub runs: usize,
    /// Total evaluations over every run, refinements included.
    pub budget: usize,
    /// Of each run's share, the evaluations its refinement gets (at most half the share).
    pub refine: usize,
}

/// Runs `optimise(objective, seed_k, global_budget)` then `refine(objective, &result,
/// refine_budget)` for each of `plan.runs` runs; returns every run's refined result, in
/// run order, with `evaluations` counting both stages. The budget shares differ by at most
/// one evaluation and add up to `plan.budget`.
pub fn restarts<O, G, R>(
    objective: &O,
    plan: &Restarts,
    seed: u64,
    mut optimise: G,
    mut refine: R,
) -> Vec<OptimResult>
where
    O: Objective + ?Sized,
    G: FnMut(&O, u64, usize) -> OptimResult,
    R: FnMut(&O, &OptimResult, usize) -> OptimResult,
{
    let runs = plan.runs.max(1);
    (0..runs)
        .map(|k| {
            let share = plan.budget / runs + usize::from(k < plan.budget % runs);
            let refine_budget = plan.refine.min(share / 2);
            let run_seed = seed ^ (k as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
            let global = optimise(objective, run_seed, share - refine_budget);
            if refine_budget == 0 {
                return global;
            }
            let mut refined = refine(objective, &global, refine_budget);
            refined.evaluations += global.evaluations;
            if global.f < refined.f {
                OptimResult {
                    evaluations: refined.evaluations,
                    ..global
                }
            } else {
                refined
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::test_functions::TestFunction;
    use crate::optimize::{DeSettings, PolishSettings, differential_evolution, polish};

    fn run(f: &TestFunction, plan: &Restarts, seed: u64) -> Vec<OptimResult> {
        restarts(
            f,
            plan,
            seed,
            |o, s, b| {
                differential_evolution(
                    o,
                    &DeSettings {
                        max_evaluations: Some(b),
                        ..DeSettings::with_seed(s)
                    },
                )
            },
            |o, r, b| {
                polish(
                    o,
                    &r.x,
                    &PolishSettings {
                        max_evaluations: Some(b),
                        ..PolishSettings::default()
                    },
                )
            },
        )
    }

    #[test]
    fn shares_add_up_and_one_run_is_the_plain_optimiser() {
        let f = TestFunction::rosenbrock(3);
        let plan = Restarts {
            runs: 3,
            budget: 3001,
            refine: 200,
        };
        let r = run(&f, &plan, 7);
        assert_eq!(r.len(), 3);
        assert_eq!(r.iter().map(|x| x.evaluations).sum::<usize>(), 3001);
        assert_eq!(r, run(&f, &plan, 7), "deterministic");
        let single = run(
            &f,
            &Restarts {
                runs: 1,
                budget: 1000,
                refine: 0,
            },
            7,
        );
        let plain = differential_evolution(
            &f,
            &DeSettings {
                max_evaluations: Some(1000),
                ..DeSettings::with_seed(7)
            },
        );
        assert_eq!(single, vec![plain]);
    }
}
