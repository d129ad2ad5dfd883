//! `linksyn synth`: the main job, from a problem file to ranked, sized mechanisms.
//!
//! No finished work is lost: each alternative is appended to `DIR/journal.jsonl` as it
//! finishes; Ctrl-C stops starting new alternatives, waits for the running ones and writes
//! a valid partial `results.json` (`"complete": false`); `--resume` reuses the journal's
//! alternatives and ends with the same `results.json` as an uninterrupted run.

use std::collections::BTreeMap;
use std::fs::{self, OpenOptions};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use anyhow::{Context, bail};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use linksyn_synthesis::pipeline::{self, occurrences, process};
use linksyn_synthesis::results::{Alternative, Results};
use rayon::prelude::*;
use serde_json::json;

use crate::output::write_atomic;
use crate::problem_input::{load_sizable_problem, search_settings};

#[derive(Args, Debug)]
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
    #[arg(long)]
    resume: bool,
}

const JOURNAL: &str = "journal.jsonl";
const JOURNAL_SCHEMA: &str = "linksyn.journal/1";

/// The identity of a run: a journal may only be resumed by the same problem and settings.
fn run_header(problem_text: &str, seed: u64, limit: Option<usize>) -> serde_json::Value {
    // FNV-1a of the problem file: any edit invalidates the journal.
    let hash = problem_text.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    });
    json!({"journal": JOURNAL_SCHEMA, "problem_hash": format!("{hash:016x}"), "seed": seed, "limit": limit})
}

/// Alternatives already in the journal, if it belongs to this run.
fn read_journal(
    path: &Path,
    header: &serde_json::Value,
) -> anyhow::Result<BTreeMap<usize, Alternative>> {
    let file = fs::File::open(path)
        .with_context(|| format!("--resume: cannot open {}", path.display()))?;
    let mut lines = std::io::BufReader::new(file).lines();
    let first = lines.next().transpose()?.unwrap_or_default();
    let found: serde_json::Value = serde_json::from_str(&first).with_context(|| {
        format!(
            "--resume: {}: the first line is not a journal header",
            path.display()
        )
    })?;
    if &found != header {
        bail!(
            "--resume: {} belongs to another run (problem file, seed or limit changed): found {found}, expected {header}",
            path.display()
        );
    }
    let mut done = BTreeMap::new();
    for (n, line) in lines.enumerate() {
        let line = line?;
        // A line cut short by an interruption is ignored; its alternative is redone.
        match serde_json::from_str::<Alternative>(&line) {
            Ok(a) => {
                done.insert(a.id, a);
            }
            Err(_) => eprintln!(
                "note: {}: line {} is incomplete and is redone",
                path.display(),
                n + 2
            ),
        }
    }
    Ok(done)
}

pub fn run(args: &SynthArgs) -> anyhow::Result<()> {
    let problem = load_sizable_problem(&args.problem)?;
    let text = fs::read_to_string(&args.problem)?;
    let seed = args.seed.unwrap_or(problem.sizing.seed);
    let settings = search_settings(&problem, args.limit)?;
    let effective_limit = settings.max_occurrences;
    let occ = occurrences(&problem, &settings)?;
    fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let journal_path = args.out.join(JOURNAL);
    let header = run_header(&text, seed, effective_limit);
    let done: BTreeMap<usize, Alternative> = if args.resume && journal_path.exists() {
        read_journal(&journal_path, &header)?
    } else {
        BTreeMap::new()
    };
    if !args.resume || !journal_path.exists() {
        write_atomic(&journal_path, format!("{header}\n").as_bytes())?;
    }
    let journal = Mutex::new(OpenOptions::new().append(true).open(&journal_path)?);

    let stop = std::sync::Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // A second Ctrl-C ends the process at once.
        let _ = ctrlc::set_handler(move || {
            if stop.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
            eprintln!(
                "\ninterrupted: finishing the running alternatives, then writing a partial results.json"
            );
        });
    }

    let todo: Vec<_> = occ.iter().filter(|o| !done.contains_key(&o.id)).collect();
    let bar = ProgressBar::new(occ.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{spinner} sizing [{bar:30}] {pos}/{len} alternatives, {elapsed} ({eta} left) {msg}",
        )
        .expect("valid template")
        .progress_chars("=> "),
    );
    bar.inc(done.len() as u64);
    let start = Instant::now();
    let times: Mutex<BTreeMap<usize, f64>> = Mutex::new(BTreeMap::new());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()?;
    let new: Vec<Alternative> = pool.install(|| {
        todo.par_iter()
            .filter_map(|o| {
                if stop.load(Ordering::SeqCst) {
                    return None;
                }
                let t = Instant::now();
                let a = process(&problem, o, seed);
                times
                    .lock()
                    .expect("times lock")
                    .insert(a.id, t.elapsed().as_secs_f64());
                let line = serde_json::to_string(&a).expect("alternatives serialise");
                let mut j = journal.lock().expect("journal lock");
                // One line per alternative, flushed: an interruption loses at most this line.
                let _ = writeln!(j, "{line}").and_then(|_| j.flush());
                drop(j);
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
    let results = pipeline::results(&problem, all, seed, complete);
    let path = args.out.join("results.json");
    write_atomic(
        &path,
        (serde_json::to_string_pretty(&results)? + "\n").as_bytes(),
    )?;
    linksyn_report::write_report(&args.out, &problem, &results)
        .with_context(|| format!("cannot write the report into {}", args.out.display()))?;
    print_summary(&results, &times.into_inner().expect("times lock"));
    eprintln!(
        "{} alternatives ({} sized) in {:.2} s; wrote {} and report.html",
        results.alternatives.len(),
        results
            .alternatives
            .iter()
            .filter(|a| a.status == pipeline::status::SIZED)
            .count(),
        start.elapsed().as_secs_f64(),
        path.display()
    );
    if interrupted && !complete {
        eprintln!("partial results: run again with --resume to finish");
        std::process::exit(130);
    }
    Ok(())
}

/// The summary table: per alternative its status, best fitness and the three terms with
/// the bounds the positions force beside them, and the time it took (this run's
/// alternatives; resumed ones show none).
pub fn print_summary(results: &Results, times: &BTreeMap<usize, f64>) {
    println!(
        "{:>5} {:>5}  {:<17} {:>7} {:>10} {:>9}  {:>21}  {:>21}  {:>21}  {:>8}",
        "alt",
        "links",
        "status",
        "defects",
        "fitness",
        "size",
        "min_length (bound)",
        "transmission (bound)",
        "space (bound)",
        "time (s)"
    );
    for a in &results.alternatives {
        let time = times
            .get(&a.id)
            .map_or(String::new(), |t| format!("{t:.3}"));
        match a.solutions.first() {
            Some(s) => println!(
                "{:>5} {:>5}  {:<17} {:>7} {:>10.4} {:>9.4}  {:>10.4} ({:>8.4})  {:>10.4} ({:>8.4})  {:>10.4} ({:>8.4})  {:>8}",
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
                time
            ),
            None => println!(
                "{:>5} {:>5}  {:<17} {:>7} {:>10} {:>9}  {:>21}  {:>21}  {:>21}  {:>8}",
                a.id, a.links, a.status, "", "", "", "", "", "", time
            ),
        }
    }
}
