//! Differential evolution (Storn & Price 1997), an alternative to the GA on the same budget.
//!
//! ## Operators (exact)
//! * **Population**: `N = max(individuals_per_variable × dimension, MIN_POPULATION)` (≥ 4 is
//!   needed; `MIN_POPULATION` is 10), the initial one uniform in the box.
//! * **Mutation** for target `i`, with `r1, r2, r3` distinct, ≠ `i`, uniform:
//!   * [`DeStrategy::Rand1Bin`] (default): `v = x_r1 + F (x_r2 − x_r3)`, base `x_r1`;
//!   * [`DeStrategy::CurrentToBest1Bin`]: `v = x_i + F (x_best − x_i) + F (x_r1 − x_r2)`,
//!     base `x_i`, `x_best` the best of the population at the start of the generation.
//! * **Crossover**: binomial; `u_j = v_j` if `U(0,1) < CR` or `j = j_rand` (one uniform index
//!   per trial), else `x_i,j`.
//! * **Bounds**: bounce-back (Price, Storn & Lampinen 2005): a component below `lower` becomes
//!   `lower + U(0,1) (base_j − lower)`, above `upper` becomes `upper − U(0,1) (upper − base_j)`.
//! * **Selection**: the trial replaces its target if `f(u) ≤ f(x_i)` (so the population drifts
//!   across plateaus such as the "no solution" penalty); trials are evaluated with
//!   [`Objective::evaluate_below`] and the target's value as cutoff. Generations are synchronous: all
//!   trials of a generation are built from the population at its start.
//!
//! Defaults: `F = 0.5`, `CR = 0.9`, 10 individuals per variable, 120 generations, i.e. the
//! GA's default budget. Every trial costs one evaluation, so a run without `max_evaluations`
//! spends exactly `N × (generations + 1)`.

use super::{
    Counter, Objective, OptimResult, Stream, check_bounds, clamp, evaluation_budget, key,
    population_size,
};

/// Mutation strategy of [`differential_evolution`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DeStrategy {
    /// DE/rand/1/bin.
    #[default]
    Rand1Bin,
    /// DE/current-to-best/1/bin.
    CurrentToBest1Bin,
}

/// Settings of [`differential_evolution`].
#[derive(Debug, Clone, PartialEq)]
pub struct DeSettings {
    /// Population = `max(individuals_per_variable × dimension, MIN_POPULATION)`; 10.
    pub individuals_per_variable: usize,
    /// Generations after the initial population; 120.
    pub generations: usize,
    /// Differential weight `F`; 0.5.
    pub f: f64,
    /// Crossover rate `CR`; 0.9.
    pub cr: f64,
    /// Mutation strategy; DE/rand/1/bin.
    pub strategy: DeStrategy,
    /// Seed of the `ChaCha8Rng` stream.
    pub seed: u64,
    /// As `GaSettings::max_evaluations`: `Some(n)` ignores `generations` and stops after
    /// exactly `n` evaluations.
    pub max_evaluations: Option<usize>,
}

impl Default for DeSettings {
    fn default() -> Self {
        Self {
            individuals_per_variable: 10,
            generations: 120,
            f: 0.5,
            cr: 0.9,
            strategy: DeStrategy::Rand1Bin,
            seed: 0,
            max_evaluations: None,
        }
    }
}

impl DeSettings {
    /// The defaults with another seed.
    pub fn with_seed(seed: u64) -> Self {
        Self {
            seed,
            ..Self::default()
        }
    }

    /// Population size for `dimension` variables (at least 4 whatever the settings).
    pub fn population(&self, dimension: usize) -> usize {
        population_size(self.individuals_per_variable, dimension).max(4)
    }

    /// `max_evaluations`, or `population × (generations + 1)`.
    pub fn evaluation_budget(&self, dimension: usize) -> usize {
        self.max_evaluations
            .unwrap_or_else(|| evaluation_budget(self.population(dimension), self.generations))
    }
}

/// Minimise `obj` by differential evolution as described in [the module docs](self).
///
/// Sequential and deterministic (same settings and seed → bit-identical result). Panics if a
/// bound is not finite or has `lower > upper`.
pub fn differential_evolution<O: Objective + ?Sized>(
    obj: &O,
    settings: &DeSettings,
) -> OptimResult {
    differential_evolution_from(obj, settings, None).0
}

/// A DE population with its values, to continue a run where another stopped.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DePopulation {
    /// The individuals.
    pub members: Vec<Vec<f64>>,
    /// Their values, in the same order.
    pub values: Vec<f64>,
}

/// As [`differential_evolution`], from `start` (a population of the right size from an
/// earlier run on the same objective, whose values are not evaluated again) instead of a
/// uniform one when given; returns the final population too, so that a run can be
/// continued with more budget (the sizing's branch race, `sizing::race`). A continued run
/// is not bit-identical to one uninterrupted run of the summed budget (its random stream
/// restarts from `settings.seed`), but it is the same algorithm on the same population.
pub fn differential_evolution_from<O: Objective + ?Sized>(
    obj: &O,
    settings: &DeSettings,
    start: Option<DePopulation>,
) -> (OptimResult, DePopulation) {
    let bounds = obj.bounds();
    check_bounds(bounds);
    let dim = bounds.len();
    let n = settings.population(dim);
    let budget = settings.evaluation_budget(dim);

    let mut rng = Stream::new(settings.seed);
    let mut counter = Counter::new(obj, budget);
    let mut history = Vec::new();

    let (mut pop, mut fit) = match start {
        Some(p) if p.members.len() == n && p.values.len() == n => {
            counter.adopt(&p.members, &p.values);
            (p.members, p.values)
        }
        _ => (Vec::with_capacity(n), Vec::with_capacity(n)),
    };
    while pop.len() < n && !counter.exhausted() {
        let x = rng.point(bounds);
        fit.push(counter.eval(&x));
        pop.push(x);
    }
    let done = |counter: Counter<'_, O>, history, pop, fit| {
        (
            counter.finish(history),
            DePopulation {
                members: pop,
                values: fit,
            },
        )
    };
    if pop.is_empty() {
        return done(counter, history, pop, fit);
    }
    history.push(counter.best_f);
    if pop.len() < n || dim == 0 {
        return done(counter, history, pop, fit);
    }

    let mut next = pop.clone();
    let mut next_fit = fit.clone();
    let mut trial = vec![0.0; dim];
    let mut generation = 0usize;
    'run: while !counter.exhausted() {
        generation += 1;
        if settings.max_evaluations.is_none() && generation > settings.generations {
            break;
        }
        let best = (0..n)
            .min_by(|&a, &b| key(fit[a]).total_cmp(&key(fit[b])))
            .unwrap_or(0);
        for i in 0..n {
            if counter.exhausted() {
                // Partial last generation: the targets not reached keep their values.
                pop.clone_from(&next);
                fit.clone_from(&next_fit);
                history.push(counter.best_f);
                break 'run;
            }
            let (r1, r2, r3) = distinct3(&mut rng, n, i);
            let j_rand = rng.index(dim);
            let x = &pop[i];
            for j in 0..dim {
                let (v, base) = match settings.strategy {
                    DeStrategy::Rand1Bin => (
                        pop[r1][j] + settings.f * (pop[r2][j] - pop[r3][j]),
                        pop[r1][j],
                    ),
                    DeStrategy::CurrentToBest1Bin => (
                        x[j] + settings.f * (pop[best][j] - x[j])
                            + settings.f * (pop[r1][j] - pop[r2][j]),
                        x[j],
                    ),
                };
                let take = rng.chance(settings.cr) || j == j_rand;
                trial[j] = if take {
                    bounce(&mut rng, v, base, bounds[j])
                } else {
                    x[j]
                };
            }
            // Only whether the trial beats its target matters: a cheaper value above it will do.
            let f = counter.eval_below(&trial, key(fit[i]));
            if key(f) <= key(fit[i]) {
                next[i].copy_from_slice(&trial);
                next_fit[i] = f;
            }
        }
        pop.clone_from(&next);
        fit.clone_from(&next_fit);
        history.push(counter.best_f);
    }
    done(counter, history, pop, fit)
}

/// Three distinct indices of `0..n`, all ≠ `i` (`n ≥ 4`), by rejection.
fn distinct3(rng: &mut Stream, n: usize, i: usize) -> (usize, usize, usize) {
    let mut draw = |avoid: &[usize]| loop {
        let r = rng.index(n);
        if !avoid.contains(&r) {
            break r;
        }
    };
    let r1 = draw(&[i]);
    let r2 = draw(&[i, r1]);
    let r3 = draw(&[i, r1, r2]);
    (r1, r2, r3)
}

/// Bounce-back between the violated bound and the base component (always draws one word when
/// the bound is violated, none otherwise).
fn bounce(rng: &mut Stream, v: f64, base: f64, (lo, hi): (f64, f64)) -> f64 {
    if v < lo {
        clamp(lo + rng.unit() * (base - lo), lo, hi)
    } else if v > hi {
        clamp(hi - rng.unit() * (hi - base), lo, hi)
    } else if v.is_nan() {
        clamp(base, lo, hi)
    } else {
        v
    }
}
