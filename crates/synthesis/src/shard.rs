//! Splitting a run's occurrences into shards that separate processes (a Slurm job array, a
//! Kubernetes Indexed Job) size independently, and merge back into the unsharded result.
//!
//! The split depends only on the problem and the shard count, never on timing or the
//! machine: each occurrence gets a cost estimate from its decomposition (a sized alternative
//! costs about its optimiser budget, which grows with its design variables and solution-branch
//! combinations; one that is not decomposable costs next to nothing), and the occurrences are
//! dealt out by the longest-processing-time rule: most expensive first (ties by occurrence
//! index), each to the shard with the least estimated work so far (ties: the lowest shard).
//! LPT is within 4/3 of the best possible makespan, which is plenty for work items this
//! uneven.

use crate::decomposition::{decompose, variables_of};
use crate::number_synthesis::Occurrence;
use crate::problem::Problem;

/// Estimated cost of sizing one occurrence, in arbitrary units (an evaluation budget).
pub fn estimated_cost(problem: &Problem, occurrence: &Occurrence) -> u64 {
    match decompose(problem, occurrence).best {
        None => 1,
        Some(d) => {
            let variables = variables_of(problem, &d).len() as u64;
            let combinations = d
                .combinations
                .min(problem.sizing.max_combinations.unwrap_or(usize::MAX))
                .max(1) as u64;
            let per_variable = problem.sizing.individuals_per_variable as u64
                * (problem.sizing.generations as u64 + 1);
            100 + variables.max(1) * per_variable * combinations
        }
    }
}

/// The shard (0-based) of each item, for `count` shards, by the LPT rule on `costs`.
pub fn assign(costs: &[u64], count: usize) -> Vec<usize> {
    assert!(count >= 1, "at least one shard");
    let mut order: Vec<usize> = (0..costs.len()).collect();
    order.sort_by(|&a, &b| costs[b].cmp(&costs[a]).then(a.cmp(&b)));
    let mut load = vec![0u64; count];
    let mut shard = vec![0; costs.len()];
    for i in order {
        let k = (0..count)
            .min_by_key(|&k| (load[k], k))
            .expect("count >= 1");
        load[k] = load[k].saturating_add(costs[i]);
        shard[i] = k;
    }
    shard
}

#[cfg(test)]
mod tests {
    use super::assign;

    #[test]
    fn every_item_gets_one_shard_and_loads_are_balanced() {
        let costs: Vec<u64> = (0..100)
            .map(|i| if i % 7 == 0 { 1000 } else { 1 })
            .collect();
        for n in [1, 3, 7] {
            let s = assign(&costs, n);
            assert_eq!(s.len(), costs.len());
            assert!(s.iter().all(|&k| k < n));
            let mut load = vec![0u64; n];
            for (i, &k) in s.iter().enumerate() {
                load[k] += costs[i];
            }
            let (lo, hi) = (load.iter().min().unwrap(), load.iter().max().unwrap());
            // LPT: the largest load exceeds the smallest by at most one item's cost.
            assert!(hi - lo <= 1000, "{n}: {load:?}");
            assert_eq!(assign(&costs, n), s, "deterministic");
        }
    }

    #[test]
    fn one_shard_takes_everything() {
        assert_eq!(assign(&[5, 1, 9], 1), vec![0, 0, 0]);
    }
}
