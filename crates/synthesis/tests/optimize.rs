//! The optimisers of the sizing stage on standard functions with known minima.
//!
//! Budgets are the GA's default (`10·n` individuals, 120 generations → `10·n × 121`
//! evaluations) unless stated. `cargo test -p linksyn-synthesis --test optimize -- --nocapture
//! compare_same_budget` prints the GA/DE/random comparison table.

use linksyn_synthesis::optimize::test_functions::TestFunction;
use linksyn_synthesis::optimize::{
    DeSettings, DeStrategy, FnObjective, GaSettings, NO_SOLUTION, Objective, OptimResult,
    PolishSettings, differential_evolution, genetic_algorithm, polish, random_search, same_budget,
};

const SEEDS: [u64; 7] = [0, 1, 2, 3, 4, 5, 6];

fn ga(f: &TestFunction, seed: u64) -> OptimResult {
    genetic_algorithm(f, &GaSettings::with_seed(seed))
}

fn de(f: &TestFunction, seed: u64) -> OptimResult {
    differential_evolution(f, &DeSettings::with_seed(seed))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

fn in_bounds(obj: &dyn Objective, x: &[f64]) -> bool {
    x.len() == obj.bounds().len()
        && x.iter()
            .zip(obj.bounds())
            .all(|(&v, &(lo, hi))| lo <= v && v <= hi)
}

/// Same budget for all three: the GA's default budget on `f`, spent exactly.
fn same_budget_runs(f: &TestFunction, seed: u64) -> [OptimResult; 3] {
    let budget = same_budget(f, &GaSettings::default());
    let g = genetic_algorithm(
        f,
        &GaSettings {
            seed,
            max_evaluations: Some(budget),
            ..GaSettings::default()
        },
    );
    let d = differential_evolution(
        f,
        &DeSettings {
            seed,
            max_evaluations: Some(budget),
            ..DeSettings::default()
        },
    );
    let r = random_search(f, budget, seed);
    for res in [&g, &d, &r] {
        assert_eq!(res.evaluations, budget);
    }
    [g, d, r]
}

// ---------------------------------------------------------------------------------------
// Finding the minima (default settings, every seed of SEEDS unless stated).

#[test]
fn sphere_5d() {
    let f = TestFunction::sphere(5);
    for s in SEEDS {
        let g = ga(&f, s);
        assert!(g.f < 1e-2, "GA seed {s}: {}", g.f);
        let d = de(&f, s);
        assert!(d.f < 1e-6, "DE seed {s}: {}", d.f);
        let p = g.clone().polished(&f, &PolishSettings::default());
        assert!(p.f < 1e-10, "GA+polish seed {s}: {}", p.f);
    }
    // Random search on the same budget gets close in 5-D, not to the minimum.
    let r = random_search(&f, same_budget(&f, &GaSettings::default()), 0);
    assert!(r.f < 2.0, "random: {}", r.f);
}

#[test]
fn rosenbrock_2d() {
    // In 2-D the GA's 20 individuals collapse onto one point within a few dozen generations
    // (it then spends only ~140 of its 2420 evaluations): it ends in the valley, not at its
    // end; polish finishes it. DE gets the minimum except for the odd seed stuck in the valley.
    let f = TestFunction::rosenbrock(2);
    let mut gs = Vec::new();
    let mut ds = Vec::new();
    for s in SEEDS {
        let g = ga(&f, s);
        assert!(g.f < 5.0, "GA seed {s}: {}", g.f);
        gs.push(g.f);
        let d = de(&f, s);
        assert!(d.f < 0.1, "DE seed {s}: {}", d.f);
        ds.push(d.f);
        let p = g.polished(&f, &PolishSettings::default());
        assert!(
            p.f < 1e-10 && dist(&p.x, &[1.0, 1.0]) < 1e-4,
            "GA+polish seed {s}: {p:?}"
        );
    }
    assert!(median(gs.clone()) < 0.5, "GA median {gs:?}");
    assert!(median(ds.clone()) < 1e-10, "DE median {ds:?}");
}

#[test]
fn rosenbrock_5d() {
    let f = TestFunction::rosenbrock(5);
    // The GA with the paper's settings gets into the valley, not to its end: test the median.
    let g = median(SEEDS.iter().map(|&s| ga(&f, s).f).collect());
    assert!(g < 5.0, "GA median {g}");
    let d = median(SEEDS.iter().map(|&s| de(&f, s).f).collect());
    assert!(d < 1.0, "DE median {d}");
    // GA + polish (5-D Nelder–Mead, 2000 evaluations) reaches the minimum for most seeds.
    let settings = PolishSettings {
        max_evaluations: Some(2000),
        ..PolishSettings::default()
    };
    let p = median(
        SEEDS
            .iter()
            .map(|&s| ga(&f, s).polished(&f, &settings).f)
            .collect(),
    );
    assert!(p < 1e-6, "GA+polish median {p}");
}

#[test]
fn rastrigin_2d() {
    // GA + polish: the global minimum for most seeds, the neighbouring wells (f ≈ 1 or 2)
    // otherwise; DE: the global minimum for every seed.
    let f = TestFunction::rastrigin(2);
    let mut global = 0;
    for s in SEEDS {
        let g = ga(&f, s).polished(&f, &PolishSettings::default());
        assert!(g.f < 2.1, "GA+polish seed {s}: {g:?}");
        if g.f < 1e-8 && dist(&g.x, &[0.0, 0.0]) < 1e-4 {
            global += 1;
        }
        let d = de(&f, s);
        assert!(d.f < 1e-6, "DE seed {s}: {}", d.f);
    }
    assert!(
        global >= 4,
        "GA+polish reached the global minimum for {global} of 7 seeds"
    );
}

#[test]
fn rastrigin_5d_global_basin() {
    // Multimodal: the median GA run ends in the global basin or next to it (f < 2 ≈ two
    // coordinates one well away at most).
    let f = TestFunction::rastrigin(5);
    let g = median(SEEDS.iter().map(|&s| ga(&f, s).f).collect());
    assert!(g < 2.0, "GA median {g}");
    let d = median(SEEDS.iter().map(|&s| de(&f, s).f).collect());
    assert!(d < 5.0, "DE median {d}");
}

#[test]
fn himmelblau_one_of_four_minima() {
    let f = TestFunction::himmelblau();
    let near = |x: &[f64]| {
        TestFunction::HIMMELBLAU_MINIMA
            .iter()
            .map(|&(a, b)| dist(x, &[a, b]))
            .fold(f64::INFINITY, f64::min)
    };
    let mut found = std::collections::BTreeSet::new();
    for s in SEEDS {
        let g = ga(&f, s).polished(&f, &PolishSettings::default());
        assert!(
            g.f < 1e-10 && near(&g.x) < 1e-4,
            "GA+polish seed {s}: {g:?}"
        );
        let d = de(&f, s);
        assert!(d.f < 1e-6 && near(&d.x) < 1e-3, "DE seed {s}: {d:?}");
        let i = TestFunction::HIMMELBLAU_MINIMA
            .iter()
            .position(|&(a, b)| dist(&g.x, &[a, b]) < 1e-3)
            .unwrap();
        found.insert(i);
    }
    // Different seeds land in different minima (the seeds do matter).
    assert!(found.len() >= 2, "found {found:?}");
}

#[test]
fn no_solution_plateau() {
    // Half the box returns the penalty 1000: the optimisers must leave it and find the bowl.
    let f = TestFunction::plateau(4);
    for s in SEEDS {
        let g = ga(&f, s);
        assert!(g.f < 1e-2 && g.x[0] >= 0.0, "GA seed {s}: {g:?}");
        let d = de(&f, s);
        assert!(d.f < 1e-6 && d.x[0] >= 0.0, "DE seed {s}: {d:?}");
        let r = random_search(&f, 4840, s);
        assert!(r.f < 1.0, "random seed {s}: {}", r.f);
        let p = g.polished(&f, &PolishSettings::default());
        assert!(p.f < 1e-10, "GA+polish seed {s}: {}", p.f);
    }
    // Polish started on the plateau cannot do worse than its start.
    let p = polish(&f, &[-0.5, 0.0, 0.0, 0.0], &PolishSettings::default());
    assert!(p.f <= NO_SOLUTION);
}

#[test]
fn polish_alone_on_smooth_functions() {
    let f = TestFunction::rosenbrock(2);
    let p = polish(&f, &[-1.2, 1.0], &PolishSettings::default());
    assert!(p.f < 1e-8, "{p:?}");
    assert!(p.evaluations <= 300);
    let f = TestFunction::sphere(3);
    let p = polish(&f, &[5.12, -5.12, 1.0], &PolishSettings::default());
    assert!(p.f < 1e-10, "{p:?}");
    assert!(in_bounds(&f, &p.x));
}

// ---------------------------------------------------------------------------------------
// Determinism, bounds, budgets.

#[test]
fn same_seed_bit_identical_different_seeds_differ() {
    let f = TestFunction::rastrigin(4);
    for s in [0u64, 7, 12345] {
        let bits = |r: &OptimResult| {
            (
                r.x.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                r.f.to_bits(),
                r.evaluations,
                r.history.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            )
        };
        assert_eq!(bits(&ga(&f, s)), bits(&ga(&f, s)));
        assert_eq!(bits(&de(&f, s)), bits(&de(&f, s)));
        assert_eq!(
            bits(&random_search(&f, 1000, s)),
            bits(&random_search(&f, 1000, s))
        );
        let cb = DeSettings {
            strategy: DeStrategy::CurrentToBest1Bin,
            ..DeSettings::with_seed(s)
        };
        assert_eq!(
            bits(&differential_evolution(&f, &cb)),
            bits(&differential_evolution(&f, &cb))
        );
    }
    assert_ne!(ga(&f, 1).x, ga(&f, 2).x);
    assert_ne!(de(&f, 1).x, de(&f, 2).x);
    assert_ne!(random_search(&f, 100, 1).x, random_search(&f, 100, 2).x);
}

#[test]
fn deterministic_across_threads() {
    // The caller runs optimisations in parallel; each run stays bit-identical.
    let f = TestFunction::rosenbrock(3);
    let reference: Vec<OptimResult> = (0..4).map(|s| ga(&f, s)).collect();
    let parallel: Vec<OptimResult> = std::thread::scope(|sc| {
        let handles: Vec<_> = (0..4)
            .map(|s| {
                sc.spawn({
                    let f = &f;
                    move || ga(f, s)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(reference, parallel);
}

#[test]
fn bounds_respected_by_every_evaluation() {
    // Asymmetric box with the minimum of the unconstrained sphere outside it: the optimum is
    // on the boundary, so the operators push against the bounds all the time.
    let bounds = vec![(1.0, 3.0), (-4.0, -2.0), (0.5, 0.5), (-1.0, 10.0)];
    let violations = std::sync::atomic::AtomicUsize::new(0);
    let b2 = bounds.clone();
    let obj = FnObjective::new(bounds.clone(), |x: &[f64]| {
        if !x.iter().zip(&b2).all(|(&v, &(lo, hi))| lo <= v && v <= hi) {
            violations.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        }
        x.iter().map(|v| v * v).sum()
    });
    let expected = [1.0, -2.0, 0.5, 0.0];
    let fmin: f64 = expected.iter().map(|v| v * v).sum();
    for s in 0..3 {
        let g = genetic_algorithm(&obj, &GaSettings::with_seed(s));
        let d = differential_evolution(&obj, &DeSettings::with_seed(s));
        let c = differential_evolution(
            &obj,
            &DeSettings {
                strategy: DeStrategy::CurrentToBest1Bin,
                ..DeSettings::with_seed(s)
            },
        );
        let r = random_search(&obj, 2000, s);
        let p = g.clone().polished(&obj, &PolishSettings::default());
        for res in [&g, &d, &c, &r, &p] {
            assert!(in_bounds(&obj, &res.x), "{res:?}");
        }
        assert!(g.f - fmin < 1e-2, "GA {g:?}");
        assert!(d.f - fmin < 1e-6, "DE {d:?}");
        assert!(c.f - fmin < 1e-6, "DE c-t-b {c:?}");
        assert!(
            p.f - fmin < 1e-10 && dist(&p.x, &expected) < 1e-4,
            "polish {p:?}"
        );
    }
    // Polish from outside the box starts from the clamped point.
    let p = polish(&obj, &[-10.0, 10.0, 0.0, 100.0], &PolishSettings::default());
    assert!(in_bounds(&obj, &p.x));
    assert_eq!(violations.load(std::sync::atomic::Ordering::Relaxed), 0);
}

#[test]
fn budgets_and_histories() {
    let f = TestFunction::rosenbrock(3);
    let n = 30; // 10 per variable
    let budget = n * 121;
    assert_eq!(same_budget(&f, &GaSettings::default()), budget);
    assert_eq!(DeSettings::default().evaluation_budget(3), budget);

    // Default runs: DE spends exactly the budget, the GA at most (clones are not
    // re-evaluated); both record the initial population and 120 generations.
    let g = ga(&f, 0);
    assert!(
        g.evaluations <= budget && g.evaluations > n,
        "{}",
        g.evaluations
    );
    assert_eq!(g.history.len(), 121);
    let d = de(&f, 0);
    assert_eq!(d.evaluations, budget);
    assert_eq!(d.history.len(), 121);
    for h in [&g.history, &d.history] {
        assert!(h.windows(2).all(|w| w[1] <= w[0]), "history not monotone");
        assert_eq!(*h.last().unwrap(), if h == &g.history { g.f } else { d.f });
    }
    // Explicit budgets are spent exactly, also odd ones (partial last generation).
    for m in [1, 7, 31, 1001] {
        let gs = GaSettings {
            max_evaluations: Some(m),
            ..GaSettings::default()
        };
        let ds = DeSettings {
            max_evaluations: Some(m),
            ..DeSettings::default()
        };
        assert_eq!(genetic_algorithm(&f, &gs).evaluations, m);
        assert_eq!(differential_evolution(&f, &ds).evaluations, m);
        assert_eq!(random_search(&f, m, 0).evaluations, m);
    }
    let r = random_search(&f, 95, 0);
    assert_eq!(r.history.len(), 4); // blocks of 30: 30, 60, 90, 95
    assert_eq!(random_search(&f, 0, 0).f, f64::INFINITY);
    // Small dimension: population floor of 10.
    assert_eq!(GaSettings::default().population(1), 10);
    // Polish budget is respected.
    let p = polish(
        &f,
        &[0.0; 3],
        &PolishSettings {
            max_evaluations: Some(17),
            ..PolishSettings::default()
        },
    );
    assert!(p.evaluations <= 17);
    // polished() adds to the evaluations and never makes things worse.
    let before = g.f;
    let p = g.clone().polished(&f, &PolishSettings::default());
    assert!(p.f <= before);
    assert!(p.evaluations > g.evaluations && p.evaluations <= g.evaluations + 400);
}

#[test]
fn nan_is_worst() {
    // NaN on a quarter of the box: never returned as the best.
    let obj = FnObjective::new(vec![(-1.0, 1.0); 3], |x: &[f64]| {
        if x[0] < -0.5 {
            f64::NAN
        } else {
            x.iter().map(|v| (v - 0.25) * (v - 0.25)).sum()
        }
    });
    for s in 0..3 {
        for r in [
            genetic_algorithm(&obj, &GaSettings::with_seed(s)),
            differential_evolution(&obj, &DeSettings::with_seed(s)),
            random_search(&obj, 500, s),
        ] {
            assert!(r.f.is_finite() && r.x[0] >= -0.5, "{r:?}");
            let p = r.polished(&obj, &PolishSettings::default());
            assert!(p.f.is_finite() && p.f < 1e-8, "{p:?}");
        }
    }
}

// ---------------------------------------------------------------------------------------
// GA and DE against the baseline on the same budget.

#[test]
fn compare_same_budget() {
    let cases = [
        ("rosenbrock2", TestFunction::rosenbrock(2)),
        ("rosenbrock5", TestFunction::rosenbrock(5)),
        ("rastrigin5", TestFunction::rastrigin(5)),
        ("rastrigin8", TestFunction::rastrigin(8)),
    ];
    println!("median best f over seeds {SEEDS:?}, same budget (10·n × 121 evaluations):");
    println!(
        "{:<12} {:>7} {:>12} {:>12} {:>12}",
        "function", "budget", "GA", "DE", "random"
    );
    for (name, f) in cases {
        let runs: Vec<[OptimResult; 3]> = SEEDS.iter().map(|&s| same_budget_runs(&f, s)).collect();
        let med = |k: usize| median(runs.iter().map(|r| r[k].f).collect());
        let (g, d, r) = (med(0), med(1), med(2));
        println!(
            "{name:<12} {:>7} {g:>12.4e} {d:>12.4e} {r:>12.4e}",
            runs[0][0].evaluations
        );
        assert!(d < r, "{name}: DE {d} not better than random {r}");
        // Rosenbrock-2 is the recorded exception for the GA: its 20 individuals collapse onto
        // one point early, after which only the rare Gaussian mutations (σ = 0.1 × range) make
        // new points, too coarse for the valley; random search with 2420 samples does better.
        if name != "rosenbrock2" {
            assert!(g < r, "{name}: GA {g} not better than random {r}");
        }
    }
}

/// An objective that, like the sizing, has a cheap lower bound (here the function itself)
/// and an expensive exact part it skips above the cutoff: DE gives the bit-identical result
/// with fewer exact evaluations.
#[test]
fn evaluate_below_changes_nothing_but_the_work() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    struct Lazy<'a> {
        f: &'a TestFunction,
        exact: AtomicUsize,
    }
    impl Objective for Lazy<'_> {
        fn bounds(&self) -> &[(f64, f64)] {
            self.f.bounds()
        }
        fn evaluate(&self, x: &[f64]) -> f64 {
            self.exact.fetch_add(1, Ordering::Relaxed);
            self.f.evaluate(x)
        }
        fn evaluate_below(&self, x: &[f64], cutoff: f64) -> f64 {
            let bound = self.f.evaluate(x) - 1e-3;
            if bound > cutoff {
                return bound;
            }
            self.evaluate(x)
        }
    }
    for f in [TestFunction::rosenbrock(4), TestFunction::rastrigin(3)] {
        let lazy = Lazy {
            f: &f,
            exact: AtomicUsize::new(0),
        };
        for seed in [1, 2] {
            lazy.exact.store(0, Ordering::Relaxed);
            let a = differential_evolution(&lazy, &DeSettings::with_seed(seed));
            let b = differential_evolution(&f, &DeSettings::with_seed(seed));
            assert_eq!(a, b);
            let exact = lazy.exact.load(Ordering::Relaxed);
            assert!(exact < a.evaluations / 2, "{exact} of {}", a.evaluations);
        }
    }
}
