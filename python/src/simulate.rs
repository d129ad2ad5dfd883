//! `linksyn.simulate`: placeholder until the results readback lands in the library.
use pyo3::prelude::*;

#[pyfunction]
pub fn simulate_json() -> PyResult<()> {
    Err(pyo3::exceptions::PyNotImplementedError::new_err("not yet"))
}
