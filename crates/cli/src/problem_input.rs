//! Loading a problem file for a command: errors become one clear message (exit code 2),
//! warnings go to standard error.

use std::path::Path;

use linksyn_synthesis::Problem;

/// Loads and validates the problem, printing its warnings.
pub fn load_problem(path: &Path) -> anyhow::Result<Problem> {
    let (problem, warnings) = linksyn_synthesis::load(path).map_err(|e| anyhow::anyhow!("{e}"))?;
    for w in warnings {
        eprintln!("{w}");
    }
    Ok(problem)
}
