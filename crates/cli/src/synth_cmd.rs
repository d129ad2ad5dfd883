//! `linksyn synth`: the main job, from a problem file to ranked, sized mechanisms.
//!
//! No finished work is lost: each alternative is appended to `DIR/journal.jsonl` as it
//! finishes ([`journal`]); Ctrl-C or SIGTERM stops the optimisers at their next evaluation
//! (`synthesis::cancel`), drops the alternatives it cut short and writes a valid partial
//! `results.json` (`"complete": false`) within about a second; `--resume`
//! reuses the journal's alternatives and ends with the same `results.json` as an
//! uninterrupted run. A directory holding another run is refused ([`out_dir`]).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use anyhow::{Context, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use linksyn_synthesis::number_synthesis::Occurrence;
use linksyn_synthesis::pipeline::{self, occurrences, process};
use linksyn_synthesis::results::{Alternative, Results, Status};
use linksyn_synthesis::{Problem, shard};
use rayon::prelude::*;
use serde_json::json;

use crate::output::write_atomic;
use crate::problem_input::{load_sizable_problem, search_settings};
use crate::{journal, out_dir, shard_cmd};

#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  linksyn synth examples/fourbar-v1.toml --out out/fourbar\n  linksyn synth examples/flap-tab.toml --out out/flap-tab --seed 2 --jobs 2\n  linksyn synth examples/flap-tab.toml --out out/flap-tab --resume   # after Ctrl-C"
)]
pub struct SynthArgs {
    /// The problem file (TOML).
    problem: PathBuf,
    /// Output directory (results.json, journal, report).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Seed of the optimiser (default: the problem's `[sizing] seed`).
    #[arg(long)]
    seed: Option<u64>,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    jobs: Option<usize>,
    /// Override the problem's maximum number of occurrences (0: no limit).
    #[arg(long)]
    limit: Option<usize>,
    /// Continue an interrupted run from DIR/journal.jsonl.
    #[arg(long, conflicts_with = "force")]
    resume: bool,
    /// Replace an earlier run in DIR: linksyn's files there are removed first.
    #[arg(long)]
    force: bool,
    /// Allow --jobs above the number of cores.
    #[arg(long)]
    oversubscribe: bool,
    /// Size only shard K of N (0-based) into DIR/shard-K-of-N; `auto/N` reads K from
    /// SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX. Combine the shards with `linksyn merge`.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
}

/// The worker threads: `--jobs` (default: every core), at most the cores unless
/// `--oversubscribe` (more threads than cores only add switching: 5000 made a 0.2 s run
/// take 35 s).
fn worker_threads(jobs: Option<usize>, oversubscribe: bool) -> anyhow::Result<usize> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    match jobs {
        None => Ok(cores),
        Some(0) => bail!("--jobs 0: give at least one worker thread"),
        Some(j) if j > cores && !oversubscribe => bail!(
            "--jobs {j}: this machine has {cores} cores; more threads only slow the run (add --oversubscribe to insist)"
        ),
        Some(j) => Ok(j),
    }
}

/// The occurrences of shard `k` of `n`: a deterministic split by estimated cost.
fn shard_occurrences<'o>(
    problem: &Problem,
    all: &'o [Occurrence],
    k: usize,
    n: usize,
) -> Vec<&'o Occurrence> {
    let costs: Vec<u64> = all
        .par_iter()
        .map(|o| shard::estimated_cost(problem, o))
        .collect();
    let of = shard::assign(&costs, n);
    all.iter()
        .zip(&of)
        .filter(|(_, s)| **s == k)
        .map(|(o, _)| o)
        .collect()
}

/// Ctrl-C, SIGTERM (timeout, systemd, Slurm, Kubernetes) and SIGHUP: the first stops
/// starting new alternatives (the returned flag) and the running optimisers
/// (`synthesis::cancel`); a second ends the process at once.
fn stop_on_signals() -> std::sync::Arc<AtomicBool> {
    let stop = std::sync::Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let _ = ctrlc::set_handler(move || {
        if flag.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
        // The optimisers stop at their next evaluation; what they return is discarded.
        linksyn_synthesis::cancel::request_stop();
        eprintln!(
            "\ninterrupted: stopping the running alternatives (redone by --resume), then writing a partial results.json"
        );
    });
    stop
}

/// The progress bar over `len` alternatives, `done` of them already finished.
fn progress_bar(len: usize, done: usize) -> ProgressBar {
    let bar = ProgressBar::new(len as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} sizing [{bar:30}] {pos}/{len} alternatives, {elapsed} ({eta} left) {msg}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar.inc(done as u64);
    bar
}

pub fn run(args: &SynthArgs) -> anyhow::Result<()> {
    let problem = load_sizable_problem(&args.problem)?;
    let text = fs::read_to_string(&args.problem)?;
    let seed = args.seed.unwrap_or(problem.sizing.seed);
    let jobs = worker_threads(args.jobs, args.oversubscribe)?;
    let settings = search_settings(&problem, &args.problem, args.limit)?;
    let effective_limit = settings.max_occurrences;
    let all_occ = occurrences(&problem, &settings)?;
    let shard = args
        .shard
        .as_deref()
        .map(shard_cmd::parse_spec)
        .transpose()?;
    let (out, occ) = match shard {
        None => (args.out.clone(), all_occ.iter().collect::<Vec<_>>()),
        Some((k, n)) => (
            shard_cmd::directory(&args.out, k, n),
            shard_occurrences(&problem, &all_occ, k, n),
        ),
    };
    let journal_path = out.join(journal::FILE);
    let mut header = journal::header(&text, seed, effective_limit, all_occ.len());
    if let Some((k, n)) = shard {
        header["shard"] = json!([k, n]);
    }
    let ids: BTreeSet<usize> = occ.iter().map(|o| o.id).collect();
    // Read (and so check) the journal before anything in the directory changes.
    let resuming = args.resume && journal_path.exists();
    let done: BTreeMap<usize, Alternative> = if resuming {
        journal::read(&journal_path, &header, &ids)?
    } else {
        BTreeMap::new()
    };
    out_dir::prepare(&out, args.resume, args.force)?;
    if let Some((k, n)) = shard {
        let info = shard_cmd::ShardInfo {
            schema: shard_cmd::SCHEMA.into(),
            index: k,
            count: n,
            problem_sha256: linksyn_synthesis::digest::sha256_hex(text.as_bytes()),
            seed,
            limit: effective_limit,
            occurrences: all_occ.len(),
            ids: ids.iter().copied().collect(),
        };
        shard_cmd::write_description(&out, &info, &text)?;
    }
    if !resuming {
        write_atomic(&journal_path, format!("{header}\n").as_bytes())?;
    }
    let journal = Mutex::new(journal::Writer::append(&journal_path)?);

    let stop = stop_on_signals();

    let todo: Vec<_> = occ.iter().filter(|o| !done.contains_key(&o.id)).collect();
    let bar = progress_bar(occ.len(), done.len());
    let start = Instant::now();
    let times: Mutex<BTreeMap<usize, f64>> = Mutex::new(BTreeMap::new());
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build()?;
    let new: Vec<Alternative> = pool.install(|| {
        todo.par_iter()
            .filter_map(|o| {
                if stop.load(Ordering::SeqCst) {
                    return None;
                }
                let t = Instant::now();
                let a = process(&problem, o, seed);
                if linksyn_synthesis::cancel::stop_requested() {
                    // Cut short by the stop: incomplete, so neither journaled nor kept.
                    return None;
                }
                times
                    .lock()
                    .expect("times lock")
                    .insert(a.id, t.elapsed().as_secs_f64());
                let _ = journal.lock().expect("journal lock").push(&a);
                bar.inc(1);
                Some(a)
            })
            .collect()
    });
    bar.finish_and_clear();
    let interrupted = stop.load(Ordering::SeqCst);
    let mut all: Vec<Alternative> = done.into_values().collect();
    all.extend(new);
    let complete = all.len() == occ.len();
    let times = times.into_inner().expect("times lock");
    if shard.is_some() {
        // A shard writes its partial results only; `linksyn merge` writes the report.
        let (results, path) = write_results(&out, (&problem, &text), all, seed, complete)?;
        print_summary(&results, &times);
        eprintln!(
            "shard: {} of its {} alternatives in {:.2} s; wrote {}",
            results.alternatives.len(),
            occ.len(),
            start.elapsed().as_secs_f64(),
            path.display()
        );
    } else {
        finish(&out, (&problem, &text), all, seed, complete, &times)?;
        eprintln!("done in {:.2} s", start.elapsed().as_secs_f64());
    }
    if interrupted && !complete {
        eprintln!("partial results: run again with --resume to finish");
        std::process::exit(130);
    }
    Ok(())
}

/// Ranks the alternatives and writes `DIR/results.json` (with the problem file's SHA-256);
/// returns the results and the path.
fn write_results(
    out: &Path,
    (problem, problem_text): (&Problem, &str),
    alternatives: Vec<Alternative>,
    seed: u64,
    complete: bool,
) -> anyhow::Result<(Results, PathBuf)> {
    let results = pipeline::results((problem, problem_text), alternatives, seed, complete);
    let path = out.join("results.json");
    write_atomic(
        &path,
        (serde_json::to_string_pretty(&results)? + "\n").as_bytes(),
    )?;
    Ok((results, path))
}

/// Writes `DIR/results.json`, the report and the drawings for the processed alternatives,
/// and prints the summary table (`synth` and `merge` share it, so that their files are the
/// same byte for byte).
pub fn finish(
    out: &Path,
    (problem, problem_text): (&Problem, &str),
    alternatives: Vec<Alternative>,
    seed: u64,
    complete: bool,
    times: &BTreeMap<usize, f64>,
) -> anyhow::Result<()> {
    let (results, path) =
        write_results(out, (problem, problem_text), alternatives, seed, complete)?;
    write_atomic(
        &out.join("ranking.csv"),
        linksyn_report::ranking_csv(&results).as_bytes(),
    )?;
    linksyn_report::write_report(out, problem, &results)
        .with_context(|| format!("cannot write the report into {}", out.display()))?;
    print_summary(&results, times);
    for hint in linksyn_synthesis::advice::hints(problem, &results) {
        println!("\nHint: {hint}");
    }
    let limits = linksyn_synthesis::limits::summary::sentences(&results);
    if !limits.is_empty() {
        println!("\nWhat limits these designs:");
        for line in limits {
            println!("- {line}");
        }
    }
    eprintln!(
        "{} alternatives ({} sized){}; wrote {} and report.html",
        results.alternatives.len(),
        results
            .alternatives
            .iter()
            .filter(|a| a.status == Status::Sized)
            .count(),
        if complete { "" } else { ", incomplete" },
        path.display()
    );
    Ok(())
}

/// The summary table: per alternative its status, best fitness and the three terms with
/// the bounds the positions force beside them, the smallest transmission angle along the
/// motion with its joint and input angle, and the time it took (this run's alternatives;
/// resumed ones show none).
pub fn print_summary(results: &Results, times: &BTreeMap<usize, f64>) {
    println!(
        "{:>5} {:>5}  {:<17} {:>7} {:>10} {:>9}  {:>21}  {:>21}  {:>21}  {:>26}  {:>8}",
        "alt",
        "links",
        "status",
        "defects",
        "fitness",
        "size",
        "min_length (bound)",
        "transmission (bound)",
        "space (bound)",
        "min transmission (at)",
        "time (s)"
    );
    for a in &results.alternatives {
        let time = times
            .get(&a.id)
            .map_or(String::new(), |t| format!("{t:.3}"));
        match a.solutions.first() {
            Some(s) => println!(
                "{:>5} {:>5}  {:<17} {:>7} {:>10.4} {:>9.4}  {:>10.4} ({:>8.4})  {:>10.4} ({:>8.4})  {:>10.4} ({:>8.4})  {:>26}  {:>8}",
                a.id,
                a.links,
                a.status,
                if s.defects.is_empty() { "none" } else { "yes" },
                s.fitness,
                s.size,
                s.violations.min_length,
                a.bounds.min_length,
                s.violations.transmission,
                a.bounds.transmission,
                s.violations.space,
                a.bounds.space,
                transmission_cell(s),
                time
            ),
            None => println!(
                "{:>5} {:>5}  {:<17} {:>7} {:>10} {:>9}  {:>21}  {:>21}  {:>21}  {:>26}  {:>8}",
                a.id, a.links, a.status, "", "", "", "", "", "", "", time
            ),
        }
    }
}

/// "12.34° (J6_8 @ 77.5°)": the smallest transmission angle along the motion, its joint
/// and the input angle where it occurs (a linear actuator's stroke, "@ s=-0.202");
/// empty when none is watched.
fn transmission_cell(s: &linksyn_synthesis::results::Solution) -> String {
    match (s.min_transmission_deg, &s.min_transmission_at) {
        (Some(t), Some(at)) => match at.input_stroke {
            Some(stroke) => format!("{t:.2}° ({} @ s={stroke:.3})", at.joint),
            None => format!("{t:.2}° ({} @ {:.1}°)", at.joint, at.input_deg),
        },
        (Some(t), None) => format!("{t:.2}°"),
        _ => String::new(),
    }
}
