//! Uniform random search, the baseline of the comparisons.

use super::{Counter, Objective, OptimResult, Stream, check_bounds, population_size};

/// Evaluate `evaluations` points drawn uniformly in the box (one `ChaCha8Rng` stream from
/// `seed`, components in order) and keep the best.
///
/// `history` holds the best `f` after every block of `max(10 × dimension, 10)` samples — the
/// default GA/DE population, so it lines up with their per-generation histories — plus one
/// entry for a final partial block. Deterministic: same seed → bit-identical result.
/// Panics if a bound is not finite or has `lower > upper`.
pub fn random_search<O: Objective + ?Sized>(obj: &O, evaluations: usize, seed: u64) -> OptimResult {
    let bounds = obj.bounds();
    check_bounds(bounds);
    let block = population_size(10, bounds.len());
    let mut rng = Stream::new(seed);
    let mut counter = Counter::new(obj, evaluations);
    let mut history = Vec::with_capacity(evaluations / block + 1);
    let mut x = vec![0.0; bounds.len()];
    while !counter.exhausted() {
        for (xi, &(lo, hi)) in x.iter_mut().zip(bounds) {
            *xi = rng.uniform(lo, hi);
        }
        counter.eval(&x);
        if counter.evaluations.is_multiple_of(block) || counter.exhausted() {
            history.push(counter.best_f);
        }
    }
    counter.finish(history)
}
