//! The real-coded genetic algorithm of the initial sizing (paper §4.2, parameters of §6.2).
//!
//! ## Operators (exact)
//! * **Population**: `N = max(individuals_per_variable × dimension, MIN_POPULATION)`, the
//!   initial one uniform in the box.
//! * **Selection**: tournament of `tournament` (default 2) individuals drawn uniformly *with
//!   replacement*; the lowest fitness wins (the first drawn on ties). Two tournaments give the
//!   two parents of a pair.
//! * **Crossover**: with probability `crossover` (default 0.5) *per pair*, blend crossover
//!   BLX-α (`blend_alpha`, default 0.5): for each gene, with `a ≤ b` the parents' values and
//!   `d = b − a`, each child gets an independent uniform value in `[a − αd, b + αd]`, clamped to
//!   the bounds. Otherwise the children are copies of the parents.
//! * **Mutation**: each gene of each child, with probability `mutation` (default 0.01), gets a
//!   Gaussian step of standard deviation `mutation_width × (upper − lower)` (default width 0.1);
//!   a value leaving the box is reflected once at the crossed bound, then clamped.
//! * **Elitism**: the `elites` (default 2) best individuals pass unchanged to the next
//!   generation; the rest of it is made of children, pair by pair (the second child of the last
//!   pair is dropped when `N − elites` is odd).
//! * **Evaluation**: a child bit-identical to one of its parents inherits its fitness and costs
//!   no evaluation (so with the defaults a run spends roughly half of
//!   `N × (generations + 1)`; see the budget rules in [the module docs](super)).
//!
//! The paper does not state its GA's operators beyond the four numbers of §6.2; those above
//! are the common real-coded choices, picked so that the four numbers mean what they say.

use super::{
    Counter, Objective, OptimResult, Stream, check_bounds, clamp, evaluation_budget, key,
    population_size,
};

/// Settings of [`genetic_algorithm`]. `Default` is the paper's §6.2 (seed 0).
#[derive(Debug, Clone, PartialEq)]
pub struct GaSettings {
    /// Population = `max(individuals_per_variable × dimension, MIN_POPULATION)`; paper: 10.
    pub individuals_per_variable: usize,
    /// Number of generations after the initial population; paper: 120.
    pub generations: usize,
    /// Crossover probability per pair of parents; paper: 0.5.
    pub crossover: f64,
    /// Mutation probability per gene; paper: 0.01.
    pub mutation: f64,
    /// Seed of the `ChaCha8Rng` stream.
    pub seed: u64,
    /// Tournament size (≥ 1); 2.
    pub tournament: usize,
    /// α of the BLX-α crossover; 0.5.
    pub blend_alpha: f64,
    /// Standard deviation of the Gaussian mutation as a fraction of each variable's range; 0.1.
    pub mutation_width: f64,
    /// Number of best individuals copied unchanged into the next generation; 2.
    pub elites: usize,
    /// `None`: run `generations` generations. `Some(n)`: ignore `generations`, stop after
    /// exactly `n` evaluations (the way to compare with other optimisers on the same budget).
    pub max_evaluations: Option<usize>,
}

impl Default for GaSettings {
    fn default() -> Self {
        Self {
            individuals_per_variable: 10,
            generations: 120,
            crossover: 0.5,
            mutation: 0.01,
            seed: 0,
            tournament: 2,
            blend_alpha: 0.5,
            mutation_width: 0.1,
            elites: 2,
            max_evaluations: None,
        }
    }
}

impl GaSettings {
    /// The defaults with another seed.
    pub fn with_seed(seed: u64) -> Self {
        Self {
            seed,
            ..Self::default()
        }
    }

    /// Population size for `dimension` variables.
    pub fn population(&self, dimension: usize) -> usize {
        population_size(self.individuals_per_variable, dimension)
    }

    /// `max_evaluations`, or `population × (generations + 1)`.
    pub fn evaluation_budget(&self, dimension: usize) -> usize {
        self.max_evaluations
            .unwrap_or_else(|| evaluation_budget(self.population(dimension), self.generations))
    }
}

/// Minimise `obj` with the real-coded GA described in [the module docs](self).
///
/// Sequential and deterministic: the same `settings` (seed included) and objective give a
/// bit-identical result. Panics if a bound is not finite or has `lower > upper`.
pub fn genetic_algorithm<O: Objective + ?Sized>(obj: &O, settings: &GaSettings) -> OptimResult {
    let bounds = obj.bounds();
    check_bounds(bounds);
    let dim = bounds.len();
    let n = settings.population(dim);
    let budget = settings.evaluation_budget(dim);
    let elites = settings.elites.min(n);
    let tournament = settings.tournament.max(1);
    let alpha = settings.blend_alpha.max(0.0);
    let widths: Vec<f64> = bounds
        .iter()
        .map(|&(lo, hi)| settings.mutation_width * (hi - lo))
        .collect();

    let mut rng = Stream::new(settings.seed);
    let mut counter = Counter::new(obj, budget);
    let mut history = Vec::new();

    // Initial population.
    let mut pop: Vec<Vec<f64>> = Vec::with_capacity(n);
    let mut fit: Vec<f64> = Vec::with_capacity(n);
    while pop.len() < n && !counter.exhausted() {
        let x = rng.point(bounds);
        fit.push(counter.eval(&x));
        pop.push(x);
    }
    if pop.is_empty() {
        return counter.finish(history);
    }
    history.push(counter.best_f);

    let mut order: Vec<usize> = Vec::with_capacity(n);
    let mut generation = 0usize;
    let mut idle = 0usize;
    while !counter.exhausted() && pop.len() == n {
        generation += 1;
        let over = match settings.max_evaluations {
            None => generation > settings.generations,
            // Safety net for a budget that can never be spent (a collapsed population with no
            // mutation makes only clones): stop after IDLE_LIMIT generations in a row without
            // a single evaluation.
            Some(_) => idle >= IDLE_LIMIT,
        };
        if over {
            break;
        }
        let spent = counter.evaluations;

        order.clear();
        order.extend(0..n);
        order.sort_by(|&a, &b| key(fit[a]).total_cmp(&key(fit[b])));
        let mut next: Vec<Vec<f64>> = Vec::with_capacity(n);
        let mut next_fit: Vec<f64> = Vec::with_capacity(n);
        for &i in order.iter().take(elites) {
            next.push(pop[i].clone());
            next_fit.push(fit[i]);
        }

        'fill: while next.len() < n {
            let p1 = select(&mut rng, &fit, tournament);
            let p2 = select(&mut rng, &fit, tournament);
            let (a, b) = (&pop[p1], &pop[p2]);
            let mut c1 = a.clone();
            let mut c2 = b.clone();
            if rng.chance(settings.crossover) {
                for j in 0..dim {
                    let (lo, hi) = bounds[j];
                    let (u, v) = if a[j] <= b[j] {
                        (a[j], b[j])
                    } else {
                        (b[j], a[j])
                    };
                    let d = alpha * (v - u);
                    c1[j] = clamp(rng.uniform(u - d, v + d), lo, hi);
                    c2[j] = clamp(rng.uniform(u - d, v + d), lo, hi);
                }
            }
            for child in [&mut c1, &mut c2] {
                for j in 0..dim {
                    if rng.chance(settings.mutation) {
                        let (lo, hi) = bounds[j];
                        child[j] = reflect(child[j] + widths[j] * rng.normal(), lo, hi);
                    }
                }
            }
            for child in [c1, c2] {
                if next.len() == n {
                    break;
                }
                let f = if child == *a {
                    fit[p1]
                } else if child == *b {
                    fit[p2]
                } else if counter.exhausted() {
                    break 'fill;
                } else {
                    counter.eval(&child)
                };
                next.push(child);
                next_fit.push(f);
            }
        }
        pop = next;
        fit = next_fit;
        history.push(counter.best_f);
        idle = if counter.evaluations == spent {
            idle + 1
        } else {
            0
        };
    }
    counter.finish(history)
}

/// Generations in a row without an evaluation after which a run on an explicit budget stops.
const IDLE_LIMIT: usize = 1000;

/// Tournament selection with replacement; lowest key wins, first drawn on ties.
fn select(rng: &mut Stream, fit: &[f64], size: usize) -> usize {
    let mut best = rng.index(fit.len());
    for _ in 1..size {
        let c = rng.index(fit.len());
        if key(fit[c]) < key(fit[best]) {
            best = c;
        }
    }
    best
}

/// Reflect once at the crossed bound, then clamp.
fn reflect(v: f64, lo: f64, hi: f64) -> f64 {
    let r = if v < lo {
        2.0 * lo - v
    } else if v > hi {
        2.0 * hi - v
    } else {
        v
    };
    clamp(r, lo, hi)
}
