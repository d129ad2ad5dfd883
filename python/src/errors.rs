//! Library errors as the Python exceptions of `linksyn/_errors.py`, with the same text the
//! CLI prints.

use linksyn_synthesis::ProblemError;
use pyo3::prelude::*;

/// A `linksyn.ProblemError` carrying the CLI's message and its parts as attributes.
pub fn problem_error(py: Python<'_>, e: &ProblemError) -> PyErr {
    let build = || -> PyResult<PyErr> {
        let class = py.import("linksyn._errors")?.getattr("ProblemError")?;
        let value = class.call1((
            e.to_string(),
            e.file.clone(),
            e.line(),
            e.column(),
            e.field.clone(),
            format!("{:?}", e.kind),
            e.message.clone(),
            e.help.clone(),
        ))?;
        Ok(PyErr::from_value(value))
    };
    build().unwrap_or_else(|err| err)
}

/// The exception for a request the library refuses (an oversized search, a bad setting).
pub fn value_error(message: impl Into<String>) -> PyErr {
    pyo3::exceptions::PyValueError::new_err(message.into())
}
