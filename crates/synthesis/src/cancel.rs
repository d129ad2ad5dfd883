//! Stopping long work at once: a process-wide stop request that the optimisers check at
//! every evaluation, so that Ctrl-C or SIGTERM ends a run within a fraction of a second
//! instead of after the running alternatives (which take seconds each).
//!
//! Work cut short by a stop is incomplete: a caller that requested the stop must discard
//! whatever finished after the request (`linksyn synth` does not journal it, so `--resume`
//! computes it again and the final `results.json` is the uninterrupted one).
//!
//! Process-wide on purpose: a signal handler has no other way to reach the optimisers, and a
//! process runs one synthesis at a time. [`reset`] clears the request for a library user
//! that starts new work after an interruption.

use std::sync::atomic::{AtomicBool, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);

/// Asks every running optimiser to stop after its current evaluation.
pub fn request_stop() {
    STOP.store(true, Ordering::SeqCst);
}

/// Whether a stop was requested.
pub fn stop_requested() -> bool {
    STOP.load(Ordering::Relaxed)
}

/// Clears a stop request.
pub fn reset() {
    STOP.store(false, Ordering::SeqCst);
}
