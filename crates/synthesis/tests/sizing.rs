//! The sizing's optimisers on the flap-tab: the GA beats random sampling of the same
//! budget, and linksyn's default (DE + polish) reaches a fitness no worse than a random
//! search of ten times the budget, on every decomposable alternative.

use linksyn_synthesis::alternative::Alternative;
use linksyn_synthesis::decomposition::decompose_with;
use linksyn_synthesis::nodes::NodeModel;
use linksyn_synthesis::number_synthesis::Occurrence;
use linksyn_synthesis::optimize::{
    DeSettings, GaSettings, Objective, PolishSettings, differential_evolution, genetic_algorithm,
    random_search, same_budget,
};
use linksyn_synthesis::pipeline::occurrences;
use linksyn_synthesis::problem::{Optimizer, Problem};
use linksyn_synthesis::sizing::{SizingObjective, derive_seed, ga_settings, size_alternative};

fn flap_tab() -> Problem {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/flap-tab.toml"
    ))
    .unwrap();
    linksyn_synthesis::parse(&text, "flap-tab.toml").unwrap().0
}

/// The occurrences the closed-form modules decompose (the comparisons below were set on
/// them; the numeric module's six-bars have two design variables, where a search and
/// random sampling of the same budget end level).
fn decomposable(p: &Problem) -> Vec<Occurrence> {
    occurrences(
        p,
        &linksyn_synthesis::number_synthesis::SearchSettings::from_problem(p),
    )
    .unwrap()
    .into_iter()
    .filter(|o| {
        decompose_with(p, o, &NodeModel::new(p, o), false)
            .best
            .is_some()
    })
    .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn ga_improves_on_random_sampling_of_the_same_budget() {
    let p = flap_tab();
    let mut better = 0;
    let mut cases = 0;
    for o in decomposable(&p).iter().take(4) {
        let alt = Alternative::decompose(&p, o).expect("decomposable");
        let obj = SizingObjective::new(&alt, None, vec![0; alt.decomposition.socs.len()]);
        let (mut ga, mut rs) = (Vec::new(), Vec::new());
        for seed in 1..=3 {
            let settings = ga_settings(&p, seed);
            let budget = same_budget(&obj, &settings);
            ga.push(
                genetic_algorithm(
                    &obj,
                    &GaSettings {
                        max_evaluations: Some(budget),
                        ..settings
                    },
                )
                .f,
            );
            rs.push(random_search(&obj, budget, seed).f);
        }
        cases += 1;
        better += usize::from(median(ga.clone()) < median(rs.clone()));
        eprintln!(
            "alternative {}: GA median {:.2}, random median {:.2}",
            o.id,
            median(ga),
            median(rs)
        );
    }
    assert_eq!(
        better, cases,
        "the GA's median beats random sampling on every alternative tried"
    );
}

/// linksyn's best solution per alternative (the real sizing, default seed) against a random
/// search of the same budget on the same motion-aware objective, on the first eight
/// decomposable flap-tab alternatives (the CI check).
#[test]
fn default_sizing_is_no_worse_than_random_search_on_the_motion_aware_objective() {
    let (missed, worse) = against_random_search(8);
    assert!(
        missed.is_empty(),
        "defective where random search is not: {missed:?}"
    );
    assert!(
        worse.is_empty(),
        "worse than random search of the same budget on {worse:?}"
    );
}

/// The same over all 44 decomposable alternatives (3.5 min): the known gaps of the default
/// search, recorded in BENCHMARKS.md, may not grow. Run with `cargo test --release -p
/// linksyn-synthesis --test sizing -- --ignored default_sizing_on_every`.
#[test]
#[ignore = "3.5 minutes; the CI runs the first eight alternatives"]
fn default_sizing_on_every_alternative_has_only_the_known_gaps() {
    let (missed, worse) = against_random_search(usize::MAX);
    // Known gaps (issues 12 and 13, re-measured after the speed-ups of issue 13): defective
    // on 70 and 80 where this random search finds a defect-free point, and beaten by it by
    // more than 5% on 52 and 93 (89 no longer).
    assert!(missed.iter().all(|id| [70, 80].contains(id)), "{missed:?}");
    assert!(worse.iter().all(|id| [52, 93].contains(id)), "{worse:?}");
}

/// Alternatives (of the first `count` decomposable ones) where linksyn's default sizing is
/// defective although random search of the same budget finds a defect-free point, and where
/// it is more than 5% worse than random search.
fn against_random_search(count: usize) -> (Vec<usize>, Vec<usize>) {
    // Random search gets the same budget on the same motion-aware objective (each sample
    // swept along its motion): whenever it finds a defect-free candidate, linksyn's best
    // solution is defect-free too, and its fitness (q_T from the fine analysis) is no
    // worse than random's best value (q_T from the coarse sweep) by more than 5%.
    use linksyn_synthesis::sizing::{MotionCheck, motion_search::DEFECT_TIER};
    let p = flap_tab();
    let (mut missed, mut worse) = (Vec::new(), Vec::new());
    for o in decomposable(&p).into_iter().take(count) {
        let alt = Alternative::decompose(&p, &o).expect("decomposable");
        let sized = size_alternative(&alt, p.sizing.seed);
        let best = &sized.solutions[0];
        let check = MotionCheck::new(alt.linkage.clone().unwrap(), p.sizing.delta);
        let obj = SizingObjective::new(&alt, Some(&check), vec![0; alt.decomposition.socs.len()]);
        let budget = same_budget(&obj, &ga_settings(&p, 0));
        let random = random_search(&obj, budget, derive_seed(99, o.id, 0)).f;
        if random < DEFECT_TIER * p.sizing.lambda_max {
            if !best.defect_free() {
                missed.push(o.id);
                continue;
            }
            if best.evaluation.fitness > 1.05 * random {
                eprintln!(
                    "alternative {}: linksyn {:.3} vs random {random:.3}",
                    o.id, best.evaluation.fitness
                );
                worse.push(o.id);
            }
        }
    }
    eprintln!("defective where random is not: {missed:?}; worse than random by > 5%: {worse:?}");
    (missed, worse)
}

/// The comparison recorded in BENCHMARKS.md: GA + polish against DE + polish on the same
/// budget, and both against random search of the same and of ten times the budget, over
/// every decomposable flap-tab alternative and five seeds. Run with
/// `cargo test --release -p linksyn-synthesis --test sizing -- --ignored --nocapture`.
#[test]
#[ignore = "a measurement, not a check: run it to refresh BENCHMARKS.md"]
fn optimiser_comparison() {
    let p = flap_tab();
    let (mut ga_wins, mut runs, mut ga_ok, mut de_ok) = (0, 0, 0, 0);
    let (mut ga_all, mut de_all, mut rs_all, mut rs10_all) = (vec![], vec![], vec![], vec![]);
    for o in decomposable(&p) {
        let alt = Alternative::decompose(&p, &o).expect("decomposable");
        let obj = SizingObjective::new(&alt, None, vec![0; alt.decomposition.socs.len()]);
        for seed in 1..=5u64 {
            let settings = ga_settings(&p, seed);
            let budget = same_budget(&obj, &settings);
            let polish_budget = 100 * (obj.bounds().len() + 1);
            let ps = PolishSettings {
                max_evaluations: Some(polish_budget),
                ..PolishSettings::default()
            };
            let ga = genetic_algorithm(
                &obj,
                &GaSettings {
                    max_evaluations: Some(budget - polish_budget),
                    ..settings
                },
            )
            .polished(&obj, &ps)
            .f;
            let de = differential_evolution(
                &obj,
                &DeSettings {
                    max_evaluations: Some(budget - polish_budget),
                    ..DeSettings::with_seed(seed)
                },
            )
            .polished(&obj, &ps)
            .f;
            let rs = random_search(&obj, budget, seed).f;
            let rs10 = random_search(&obj, 10 * budget, seed + 1000).f;
            runs += 1;
            ga_wins += usize::from(ga < de);
            ga_ok += usize::from(ga <= rs10);
            de_ok += usize::from(de <= rs10);
            ga_all.push(ga);
            de_all.push(de);
            rs_all.push(rs);
            rs10_all.push(rs10);
        }
    }
    println!(
        "runs {runs}: GA+polish better in {ga_wins}, DE+polish better in {}; no worse than random x10: GA {ga_ok}, DE {de_ok}",
        runs - ga_wins
    );
    println!(
        "median fitness: GA+polish {:.2}, DE+polish {:.2}, random (same budget) {:.2}, random x10 {:.2}",
        median(ga_all),
        median(de_all),
        median(rs_all),
        median(rs10_all)
    );
    let _ = Optimizer::Genetic;
}

/// The search variants compared on every decomposable flap-tab alternative (the numeric
/// module's included) × 5 seeds at the same evaluation budget, interleaved (alternative by
/// alternative, seed by seed, variant by variant) so that the machine's load weighs on the
/// variants alike and their times compare: alternatives with a defect-free solution, the best
/// defect-free fitness and λ_A q_A + λ_L q_L, and the time of a run over all of them. A
/// measurement, not a check (`cargo test --release -p linksyn-synthesis --test sizing --
/// --ignored --nocapture search_variants`); the numbers are in BENCHMARKS.md.
#[test]
#[ignore]
fn search_variants() {
    use linksyn_synthesis::pipeline::process;
    let base = flap_tab();
    let variants: [(&str, Optimizer, usize); 3] = [
        ("DE, 1 run", Optimizer::DifferentialEvolution, 1),
        ("DE, 3 restarts", Optimizer::DifferentialEvolution, 3),
        ("paper's GA", Optimizer::Genetic, 1),
    ];
    let alts: Vec<Occurrence> = occurrences(
        &base,
        &linksyn_synthesis::number_synthesis::SearchSettings::from_problem(&base),
    )
    .unwrap()
    .into_iter()
    .filter(|o| Alternative::decompose(&base, o).is_ok())
    .collect();
    let c_h = base.characteristic_length();
    let (la, ll) = (
        base.sizing.lambda_max / c_h,
        base.sizing.lambda_max / (2.0 * c_h),
    );
    let problems: Vec<Problem> = variants
        .iter()
        .map(|&(_, optimizer, restarts)| {
            let mut p = base.clone();
            p.sizing.optimizer = optimizer;
            p.sizing.restarts = restarts;
            p
        })
        .collect();
    // [variant][seed]: defect-free count, best fitness, best penalty, seconds.
    let mut stats = vec![[(0usize, f64::INFINITY, f64::INFINITY, 0f64); 5]; variants.len()];
    for o in &alts {
        for seed in 1..=5u64 {
            for (v, p) in problems.iter().enumerate() {
                let t = std::time::Instant::now();
                let a = process(p, o, seed);
                let st = &mut stats[v][(seed - 1) as usize];
                st.3 += t.elapsed().as_secs_f64();
                if let Some(s) = a.solutions.iter().find(|s| s.defects.is_empty()) {
                    st.0 += 1;
                    st.1 = st.1.min(s.fitness);
                    st.2 =
                        st.2.min(la * s.violations.space + ll * s.violations.min_length);
                }
            }
        }
    }
    for (v, (name, _, _)) in variants.iter().enumerate() {
        for (seed, (free, best_f, best_p, secs)) in stats[v].iter().enumerate() {
            println!(
                "{name:>15} seed {}: {free} of {} defect-free, best fitness {best_f:.2}, best penalty {best_p:.2}, {secs:.1} s",
                seed + 1,
                alts.len(),
            );
        }
    }
}

/// The three ways of spending the budget over an alternative's branch combinations
/// (`[sizing] branch_budget`), on every flap-tab alternative with more than one combination
/// × seeds 1–5, interleaved (alternative by alternative, seed by seed) so that the load of
/// the machine weighs on the three alike: alternatives with a defect-free solution, the best
/// defect-free fitness per alternative against `"each"`'s, and the time. A measurement, not
/// a check (`cargo test --release -p linksyn-synthesis --test sizing -- --ignored
/// --nocapture branch_budgets`); the numbers are in BENCHMARKS.md.
#[test]
#[ignore]
fn branch_budgets() {
    use linksyn_synthesis::pipeline::process;
    use linksyn_synthesis::problem::BranchBudget;
    let base = flap_tab();
    let variants = [
        ("each", BranchBudget::Each),
        ("split", BranchBudget::Split),
        ("race", BranchBudget::Race),
    ];
    let alts: Vec<Occurrence> = occurrences(
        &base,
        &linksyn_synthesis::number_synthesis::SearchSettings::from_problem(&base),
    )
    .unwrap()
    .into_iter()
    .filter(|o| {
        Alternative::decompose(&base, o).is_ok_and(|a| {
            linksyn_synthesis::sizing::branch_combinations(&a.branch_counts(), None).len() > 1
        })
    })
    .collect();
    println!(
        "{} alternatives with several branch combinations",
        alts.len()
    );
    let problems: Vec<Problem> = variants
        .iter()
        .map(|&(_, b)| {
            let mut p = base.clone();
            p.sizing.branch_budget = b;
            p
        })
        .collect();
    // [variant][seed] -> (defect-free count, seconds, best defect-free fitness per alternative)
    let mut free = vec![[0usize; 5]; variants.len()];
    let mut seconds = vec![[0f64; 5]; variants.len()];
    let mut best: Vec<Vec<Vec<Option<f64>>>> = vec![vec![Vec::new(); 5]; variants.len()];
    for o in &alts {
        for seed in 1..=5u64 {
            let s = (seed - 1) as usize;
            for (v, p) in problems.iter().enumerate() {
                let t = std::time::Instant::now();
                let a = process(p, o, seed);
                seconds[v][s] += t.elapsed().as_secs_f64();
                let f = a
                    .solutions
                    .iter()
                    .filter(|s| s.defects.is_empty())
                    .map(|s| s.fitness)
                    .reduce(f64::min);
                free[v][s] += usize::from(f.is_some());
                best[v][s].push(f);
            }
        }
    }
    for (v, (name, _)) in variants.iter().enumerate() {
        let (mut ratios, mut better, mut worse, mut lost) = (Vec::new(), 0, 0, 0);
        for (mine_s, each_s) in best[v].iter().zip(&best[0]) {
            for (mine, each) in mine_s.iter().zip(each_s) {
                match (mine, each) {
                    (Some(m), Some(e)) => {
                        ratios.push(m / e);
                        better += usize::from(m < &(e * 0.999));
                        worse += usize::from(m > &(e * 1.001));
                    }
                    (None, Some(_)) => lost += 1,
                    _ => {}
                }
            }
        }
        let gmean = (ratios.iter().map(|r: &f64| r.ln()).sum::<f64>() / ratios.len() as f64).exp();
        println!(
            "{name:>6}: defect-free per seed {:?}; vs each: median ratio {:.3}, geometric mean {gmean:.3}, better {better}, worse {worse}, lost {lost}; seconds per seed {:?}",
            free[v],
            median(ratios.clone()),
            seconds[v].map(|t| (t * 10.0).round() / 10.0)
        );
    }
}

/// The three ways of spending the budget over branch combinations, on the flap-tab's first
/// occurrence (a six-bar with three combinations of the rigid link's roots, two design
/// variables): `"race"` and `"split"` spend at most the budget of one combination in all,
/// `"each"` that of one per combination; the race is deterministic and sizes every
/// combination.
#[test]
fn branch_budgets_spend_what_they_say() {
    use linksyn_synthesis::problem::BranchBudget;
    use linksyn_synthesis::sizing::branch_combinations;
    let base = flap_tab();
    let occ = occurrences(
        &base,
        &linksyn_synthesis::number_synthesis::SearchSettings {
            max_occurrences: Some(1),
            ..linksyn_synthesis::number_synthesis::SearchSettings::from_problem(&base)
        },
    )
    .unwrap();
    let alt = Alternative::decompose(&base, &occ[0]).expect("decomposable");
    let combinations = branch_combinations(&alt.branch_counts(), None).len();
    assert_eq!(combinations, 3);
    let obj = SizingObjective::new(&alt, None, vec![0; alt.decomposition.socs.len()]);
    let whole = same_budget(&obj, &ga_settings(&base, 0));
    let sized = |b: BranchBudget| {
        let mut p = base.clone();
        p.sizing.branch_budget = b;
        let alt = Alternative::decompose(&p, &occ[0]).expect("decomposable");
        size_alternative(&alt, 1)
    };
    let race = sized(BranchBudget::Race);
    assert!(race.evaluations <= whole, "{} > {whole}", race.evaluations);
    assert!(race.evaluations > whole / 2, "{}", race.evaluations);
    let combos: std::collections::BTreeSet<Vec<usize>> =
        race.solutions.iter().map(|s| s.branches.clone()).collect();
    assert_eq!(combos.len(), combinations, "every combination is sized");
    let again = sized(BranchBudget::Race);
    assert_eq!(
        race.solutions
            .iter()
            .map(|s| (s.branches.clone(), s.values.clone()))
            .collect::<Vec<_>>(),
        again
            .solutions
            .iter()
            .map(|s| (s.branches.clone(), s.values.clone()))
            .collect::<Vec<_>>(),
        "deterministic"
    );
    let split = sized(BranchBudget::Split);
    assert!(
        split.evaluations <= whole,
        "{} > {whole}",
        split.evaluations
    );
    let each = sized(BranchBudget::Each);
    assert!(
        each.evaluations > 2 * whole,
        "{} for {combinations} × {whole}",
        each.evaluations
    );
}
