//! The `linksyn._native` extension module: the Python package's thin layer over the linksyn
//! library crates (never over the CLI). The pure-Python half of the package
//! (`python/linksyn/`) wraps what this module returns: the results as a `Results` object
//! over the exact `results.json` text, the exception classes, the plots.

use pyo3::prelude::*;

mod atlas;
mod errors;
mod problem;
mod pyjson;
mod simulate;
mod synth;

/// The compiled half of the `linksyn` package; use `import linksyn` instead.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<problem::Problem>()?;
    m.add_function(wrap_pyfunction!(atlas::atlas, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate_json, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
