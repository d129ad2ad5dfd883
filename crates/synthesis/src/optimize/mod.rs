//! # Optimisers of the sizing stage (steps D3/D4, paper §4.2 and §6.2)
//!
//! For one topology and one combination of solution branches the sizing searches the design
//! vector `x` (coordinates of new pivots, missing motion constraints, free parameters), each
//! component inside `[lower, upper]`, minimising the fitness `F(x) = F*(x) + Q(x)` (eq. 12).
//! `F` may be "no solution", for which the caller returns the penalty `λ_max = 1000`: the
//! optimisers here treat it like any other (large) value, so they work on plateaus.
//!
//! * [`genetic_algorithm`]: the paper's real-coded GA (10 individuals per variable, 120
//!   generations, crossover probability 0.5, mutation probability 0.01; §6.2);
//! * [`differential_evolution`]: DE/rand/1/bin (or current-to-best/1/bin), a robust alternative;
//! * [`random_search`]: uniform sampling, the baseline;
//! * [`polish`]: a bounded Nelder–Mead to finish the best point of any of them;
//! * [`restarts()`]: several independent runs of any of them on shares of one budget, each
//!   finished by its own refinement (any objective: the sizing passes a motion-aware one).
//!
//! Optimisers know nothing of the sizing: an [`Objective`] is a box and a value, with an
//! optional cheaper [`Objective::evaluate_below`] for selections that only compare.
//!
//! ## Determinism
//! Every optimiser is **sequential** and draws all its randomness from one
//! `ChaCha8Rng::seed_from_u64(seed)` stream. Floats and indices are derived from the raw
//! `next_u64` words with fixed formulas (see `Stream`), never through distribution code
//! whose algorithm may change between `rand` releases, so the same seed and the same
//! objective give a bit-identical [`OptimResult`] on every platform and thread count. The caller
//! parallelises across topologies/branch combinations; [`Objective`] is `Sync` for that.
//!
//! ## Budget
//! One definition for all: `budget = max_evaluations.unwrap_or(population × (generations + 1))`
//! with `population = max(individuals_per_variable × dimension, MIN_POPULATION)`.
//! With `max_evaluations = None` the GA and DE run exactly `generations` generations (the GA
//! does not re-evaluate individuals that came through unchanged — elites and clones — so it
//! uses *at most* the budget; [`OptimResult::evaluations`] is the exact count). With
//! `max_evaluations = Some(n)` the generation count is ignored and every optimiser stops after
//! exactly `n` evaluations (the last generation may be partial). [`same_budget`] and the
//! `evaluation_budget` methods make "GA vs DE vs random search on the same budget" one line.
//!
//! ## Values
//! A `NaN` returned by [`Objective::evaluate`] is ranked as `+∞` (worse than everything,
//! including the penalty); ±∞ are ranked as such. Ties keep the incumbent.

pub mod de;
pub mod ga;
pub mod nelder_mead;
pub mod random;
pub mod restarts;
pub mod test_functions;

pub use de::{
    DePopulation, DeSettings, DeStrategy, differential_evolution, differential_evolution_from,
};
pub use ga::{GaSettings, genetic_algorithm};
pub use nelder_mead::{PolishSettings, polish};
pub use random::random_search;
pub use restarts::{Restarts, restarts};

use rand::rngs::ChaCha8Rng;
use rand::{Rng, SeedableRng};

/// The penalty the sizing returns for "no solution" (the paper's `λ_max`, §4.2).
pub const NO_SOLUTION: f64 = 1000.0;

/// Smallest population of the GA and DE whatever the dimension.
pub const MIN_POPULATION: usize = 10;

/// A fitness to minimise over a box.
///
/// The dimension is `bounds().len()`; every bound must satisfy `lower <= upper` (both finite).
/// `evaluate` may be called from several threads at once by a caller that runs several
/// optimisations in parallel, hence `Sync`; the optimisers themselves call it sequentially.
pub trait Objective: Sync {
    /// `(lower, upper)` of every design variable.
    fn bounds(&self) -> &[(f64, f64)];
    /// The fitness of `x` (`x.len() == bounds().len()`, each component inside its bounds).
    fn evaluate(&self, x: &[f64]) -> f64;
    /// The fitness of `x` when it is at most `cutoff`; otherwise any value above `cutoff`.
    ///
    /// An optimiser that only needs to know whether `x` beats `cutoff` (DE's selection
    /// against its target) calls this, so that an objective with an expensive part (the
    /// sizing's motion check) can skip it when a cheap lower bound already exceeds the
    /// cutoff. The default evaluates fully. Since the value is exact whenever it is kept,
    /// an optimiser gives the same result with either.
    fn evaluate_below(&self, x: &[f64], cutoff: f64) -> f64 {
        let _ = cutoff;
        self.evaluate(x)
    }
}

impl<T: Objective + ?Sized> Objective for &T {
    fn bounds(&self) -> &[(f64, f64)] {
        (**self).bounds()
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        (**self).evaluate(x)
    }
    fn evaluate_below(&self, x: &[f64], cutoff: f64) -> f64 {
        (**self).evaluate_below(x, cutoff)
    }
}

/// An [`Objective`] from a box and a closure.
pub struct FnObjective<F> {
    bounds: Vec<(f64, f64)>,
    f: F,
}

impl<F: Fn(&[f64]) -> f64 + Sync> FnObjective<F> {
    /// `bounds` as in [`Objective::bounds`].
    pub fn new(bounds: Vec<(f64, f64)>, f: F) -> Self {
        Self { bounds, f }
    }
}

impl<F: Fn(&[f64]) -> f64 + Sync> Objective for FnObjective<F> {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }
    fn evaluate(&self, x: &[f64]) -> f64 {
        (self.f)(x)
    }
}

/// The outcome of one optimisation.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimResult {
    /// The best point found (inside the bounds).
    pub x: Vec<f64>,
    /// Its fitness (`+∞` only if the budget was 0 or every evaluation was `NaN`/`+∞`).
    pub f: f64,
    /// Number of calls of [`Objective::evaluate`] actually made.
    pub evaluations: usize,
    /// Best `f` so far after the initial population and after each generation (GA, DE), each
    /// block of `population` samples (random search) or each iteration (polish).
    pub history: Vec<f64>,
}

/// Population size for `individuals_per_variable` and `dimension`:
/// `max(individuals_per_variable × dimension, MIN_POPULATION)`.
pub fn population_size(individuals_per_variable: usize, dimension: usize) -> usize {
    individuals_per_variable
        .saturating_mul(dimension)
        .max(MIN_POPULATION)
}

/// The shared budget definition: `population × (generations + 1)`.
pub fn evaluation_budget(population: usize, generations: usize) -> usize {
    population.saturating_mul(generations.saturating_add(1))
}

/// The budget of `ga` on `obj`, i.e. what to give [`random_search`] and
/// `DeSettings::max_evaluations` (and `GaSettings::max_evaluations`, to make the GA spend all
/// of it) to compare the three on the same number of evaluations.
pub fn same_budget<O: Objective + ?Sized>(obj: &O, ga: &GaSettings) -> usize {
    ga.evaluation_budget(obj.bounds().len())
}

/// Rank key: `NaN` is `+∞`.
#[inline]
pub(crate) fn key(f: f64) -> f64 {
    if f.is_nan() { f64::INFINITY } else { f }
}

/// `a` strictly better than `b` (NaN-safe).
#[inline]
pub(crate) fn better(a: f64, b: f64) -> bool {
    key(a) < key(b)
}

/// Counting wrapper around the objective with the budget and the best-so-far.
pub(crate) struct Counter<'a, O: Objective + ?Sized> {
    obj: &'a O,
    pub evaluations: usize,
    pub budget: usize,
    pub best_x: Vec<f64>,
    pub best_f: f64,
}

impl<'a, O: Objective + ?Sized> Counter<'a, O> {
    pub fn new(obj: &'a O, budget: usize) -> Self {
        Self {
            obj,
            evaluations: 0,
            budget,
            best_x: obj.bounds().iter().map(|&(lo, hi)| mid(lo, hi)).collect(),
            best_f: f64::INFINITY,
        }
    }

    /// The budget is spent, or a stop was requested ([`crate::cancel`]).
    pub fn exhausted(&self) -> bool {
        self.evaluations >= self.budget || crate::cancel::stop_requested()
    }

    /// Evaluate (the caller checks [`Self::exhausted`] first), record the best, return `f`.
    pub fn eval(&mut self, x: &[f64]) -> f64 {
        self.eval_below(x, f64::INFINITY)
    }

    /// As [`Self::eval`] through [`Objective::evaluate_below`]: exact when `≤ cutoff`. A value
    /// above the cutoff can only be a new best when the cutoff is above the best so far,
    /// which the callers never ask.
    pub fn eval_below(&mut self, x: &[f64], cutoff: f64) -> f64 {
        self.evaluations += 1;
        let f = if cutoff == f64::INFINITY {
            self.obj.evaluate(x)
        } else {
            self.obj.evaluate_below(x, cutoff)
        };
        if better(f, self.best_f) || self.evaluations == 1 {
            self.best_f = f;
            self.best_x.clear();
            self.best_x.extend_from_slice(x);
        }
        f
    }

    /// Takes the best of an earlier population as the best so far (no evaluation is spent
    /// or counted: the values are known).
    pub fn adopt(&mut self, members: &[Vec<f64>], values: &[f64]) {
        for (x, &f) in members.iter().zip(values) {
            if better(f, self.best_f) {
                self.best_f = f;
                self.best_x.clone_from(x);
            }
        }
    }

    pub fn finish(self, history: Vec<f64>) -> OptimResult {
        OptimResult {
            x: self.best_x,
            f: self.best_f,
            evaluations: self.evaluations,
            history,
        }
    }
}

#[inline]
fn mid(lo: f64, hi: f64) -> f64 {
    lo + 0.5 * (hi - lo)
}

/// Clamp into `[lo, hi]` (NaN goes to the middle).
#[inline]
pub(crate) fn clamp(v: f64, lo: f64, hi: f64) -> f64 {
    if v.is_nan() {
        mid(lo, hi)
    } else {
        v.max(lo).min(hi)
    }
}

/// The seeded stream: ChaCha8 words turned into numbers by fixed, documented formulas.
pub(crate) struct Stream(ChaCha8Rng);

impl Stream {
    pub fn new(seed: u64) -> Self {
        Self(ChaCha8Rng::seed_from_u64(seed))
    }

    /// Uniform in `[0, 1)`: the top 53 bits of one word times `2^-53`.
    #[inline]
    pub fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi]` (exactly `lo` when `lo == hi`).
    #[inline]
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        clamp(lo + (hi - lo) * self.unit(), lo, hi)
    }

    /// Uniform index in `0..n` (`n > 0`): Lemire's multiply-high of one word (bias `< n/2^64`).
    #[inline]
    pub fn index(&mut self, n: usize) -> usize {
        debug_assert!(n > 0);
        ((u128::from(self.0.next_u64()) * n as u128) >> 64) as usize
    }

    /// `true` with probability `p` (one word).
    #[inline]
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// Standard normal by Box–Muller (two words, the cosine branch only).
    #[inline]
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit(); // (0, 1]
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// A uniform point of the box.
    pub fn point(&mut self, bounds: &[(f64, f64)]) -> Vec<f64> {
        bounds
            .iter()
            .map(|&(lo, hi)| self.uniform(lo, hi))
            .collect()
    }
}

/// Panics with a clear message on an invalid box (a programming error of the caller).
pub(crate) fn check_bounds(bounds: &[(f64, f64)]) {
    for (i, &(lo, hi)) in bounds.iter().enumerate() {
        assert!(
            lo.is_finite() && hi.is_finite() && lo <= hi,
            "optimize: bound {i} = ({lo}, {hi}) must be finite with lower <= upper"
        );
    }
}
