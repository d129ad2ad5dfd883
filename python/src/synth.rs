//! `Problem.synth`: the whole job on a rayon pool, the GIL released, Ctrl-C honoured.
//!
//! The alternatives are sized on a worker thread while the calling thread, without the
//! GIL, wakes every 100 ms to let Python run its signal handlers (`check_signals`) and to
//! report progress. A KeyboardInterrupt stops starting new alternatives; the running ones
//! finish, and the partial results travel with `linksyn.Interrupted`. The results are made
//! by the same library calls as `linksyn synth` (`pipeline::process`, `pipeline::results`),
//! so `results.json` is the same byte for byte.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use linksyn_synthesis::Problem;
use linksyn_synthesis::number_synthesis::{Occurrence, SearchSettings};
use linksyn_synthesis::pipeline::{self, occurrences, process};
use linksyn_synthesis::results::{Alternative, Results};
use pyo3::prelude::*;
use rayon::prelude::*;

use crate::errors::value_error;

/// What `Problem.synth` was asked.
pub struct Request<'a> {
    pub problem: &'a Problem,
    /// The problem's TOML text, whose SHA-256 the results record.
    pub problem_text: &'a str,
    pub settings: SearchSettings,
    pub seed: u64,
    pub jobs: Option<usize>,
    pub out: Option<PathBuf>,
    pub progress: bool,
}

/// The results file's text exactly as `linksyn synth` writes it.
pub fn results_text(results: &Results) -> String {
    serde_json::to_string_pretty(results).expect("results serialise") + "\n"
}

/// Runs the request; returns a `linksyn.Results`, or raises `linksyn.Interrupted`.
pub fn run<'py>(py: Python<'py>, request: &Request<'_>) -> PyResult<Bound<'py, PyAny>> {
    let problem = request.problem;
    let threads = match request.jobs {
        Some(0) => return Err(value_error("jobs=0: give at least one worker thread")),
        Some(j) => j,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let occ = py
        .detach(|| occurrences(problem, &request.settings))
        .map_err(|e| value_error(e.to_string()))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| value_error(e.to_string()))?;
    let stop = AtomicBool::new(false);
    let (alternatives, interrupt) = py.detach(|| {
        size_watching_signals(&pool, problem, &occ, request.seed, &stop, request.progress)
    });
    let complete = alternatives.len() == occ.len();
    let results = pipeline::results(
        (problem, request.problem_text),
        alternatives,
        request.seed,
        complete,
    );
    let text = results_text(&results);
    if let Some(dir) = &request.out {
        py.detach(|| write_out(dir, problem, &results, &text))
            .map_err(|e| value_error(format!("cannot write into {}: {e}", dir.display())))?;
    }
    let value = py
        .import("linksyn._results")?
        .getattr("Results")?
        .call1((text,))?;
    match interrupt {
        None => Ok(value),
        Some(_) => {
            let class = py.import("linksyn._errors")?.getattr("Interrupted")?;
            let message = format!(
                "interrupted: {} of {} alternatives finished (the partial results are in .results)",
                results.alternatives.len(),
                occ.len()
            );
            Err(PyErr::from_value(class.call1((message, value))?))
        }
    }
}

/// Sizes every occurrence on `pool` in a worker thread while this thread checks Python's
/// signals (the caller has released the GIL); returns the finished alternatives and the
/// signal's exception, if one came.
fn size_watching_signals(
    pool: &rayon::ThreadPool,
    problem: &Problem,
    occ: &[Occurrence],
    seed: u64,
    stop: &AtomicBool,
    progress: bool,
) -> (Vec<Alternative>, Option<PyErr>) {
    let finished = AtomicUsize::new(0);
    let start = Instant::now();
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| {
            pool.install(|| {
                occ.par_iter()
                    .filter_map(|o| {
                        if stop.load(Ordering::SeqCst) {
                            return None;
                        }
                        let a = process(problem, o, seed);
                        finished.fetch_add(1, Ordering::SeqCst);
                        Some(a)
                    })
                    .collect::<Vec<_>>()
            })
        });
        let mut interrupt = None;
        let mut shown = usize::MAX;
        while !worker.is_finished() {
            std::thread::sleep(Duration::from_millis(100));
            Python::attach(|py| {
                if interrupt.is_none()
                    && let Err(e) = py.check_signals()
                {
                    stop.store(true, Ordering::SeqCst);
                    interrupt = Some(e);
                }
                let n = finished.load(Ordering::SeqCst);
                if progress && n != shown {
                    shown = n;
                    let line = format!(
                        "\rsizing {n}/{} alternatives, {:.1} s",
                        occ.len(),
                        start.elapsed().as_secs_f64()
                    );
                    show(py, &line);
                }
            });
        }
        // A signal that came after the last wake-up (the sizing ended within those 100 ms)
        // is the caller's Ctrl-C during the call too: seen here, not after the return.
        if interrupt.is_none() {
            interrupt = Python::attach(|py| py.check_signals().err());
        }
        if progress && shown != usize::MAX {
            Python::attach(|py| show(py, "\n"));
        }
        (
            worker.join().expect("the sizing thread panicked"),
            interrupt,
        )
    })
}

/// Writes to Python's `sys.stderr` (a Jupyter notebook shows it; Rust's stderr it does not).
fn show(py: Python<'_>, text: &str) {
    let _ = py
        .import("sys")
        .and_then(|sys| sys.getattr("stderr"))
        .and_then(|err| err.call_method1("write", (text,)));
}

/// `DIR/results.json`, `ranking.csv` and the report, as `linksyn synth --out DIR` writes
/// them.
fn write_out(dir: &Path, problem: &Problem, results: &Results, text: &str) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    std::fs::write(dir.join("results.json"), text)?;
    std::fs::write(
        dir.join("ranking.csv"),
        linksyn_report::ranking_csv(results),
    )?;
    linksyn_report::write_report(dir, problem, results)
}
