//! `linksyn.simulate`: the motion analysis of one solution of a results file, from the
//! results alone, by the library calls of `linksyn simulate` (`readback::motion_input`,
//! `motion::analyse_input`).

use linksyn_synthesis::motion::analyse_input;
use linksyn_synthesis::readback::motion_input;
use linksyn_synthesis::results::Results;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::PyKeyError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::value_error;
use crate::pyjson::to_py;

/// Drives solution `solution` (rank) of alternative `alternative` of the results text
/// `results_json`; `polygon` is the allowed space, `delta_deg` the transmission margin δ. Returns a dict of numpy arrays
/// (`input_deg`, `positions` of shape (nodes, samples, 2), `input_angles_deg`) and the
/// findings (`defects`, `min_transmission_*`, `space_violation_continuous`).
#[pyfunction]
#[pyo3(signature = (results_json, alternative, solution, polygon = None, delta_deg = None))]
pub fn simulate_json<'py>(
    py: Python<'py>,
    results_json: &str,
    alternative: usize,
    solution: usize,
    polygon: Option<Vec<(f64, f64)>>,
    delta_deg: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let results: Results = serde_json::from_str(results_json)
        .map_err(|e| value_error(format!("not a linksyn results file: {e}")))?;
    let alt = results
        .alternatives
        .iter()
        .find(|a| a.id == alternative)
        .ok_or_else(|| {
            PyKeyError::new_err(format!("no alternative {alternative} in the results"))
        })?;
    let sol = alt
        .solutions
        .iter()
        .find(|s| s.rank == solution)
        .ok_or_else(|| {
            PyKeyError::new_err(format!(
                "alternative {alternative} has no solution of rank {solution} ({} solutions)",
                alt.solutions.len()
            ))
        })?;
    let polygon = polygon.map(|p| p.into_iter().map(|(x, y)| [x, y]).collect());
    // The transmission margin δ: the problem's when the caller has it, else the default (as
    // `linksyn simulate` without `--problem`).
    let delta = delta_deg.map_or(
        linksyn_synthesis::problem::SizingSettings::default().delta,
        f64::to_radians,
    );
    let input = motion_input(alt, sol, polygon, delta).map_err(|e| {
        value_error(format!(
            "alternative {alternative} solution {solution}: {e}"
        ))
    })?;
    let findings = py.detach(|| analyse_input(&input)).ok_or_else(|| {
        value_error(
            "the position solver refused this linkage (it is not a one-DOF mechanism with a revolute input)",
        )
    })?;
    let t = &findings.trajectories;
    let samples = t.input_deg.len();
    let flat: Vec<f64> = t.positions.iter().flatten().flatten().copied().collect();
    let out = PyDict::new(py);
    out.set_item("input_deg", PyArray1::from_slice(py, &t.input_deg))?;
    out.set_item(
        "positions",
        PyArray1::from_vec(py, flat).reshape([t.positions.len(), samples, 2])?,
    )?;
    let angles: Vec<f64> = findings
        .input_angles
        .iter()
        .map(|a| a.to_degrees())
        .collect();
    out.set_item("input_angles_deg", PyArray1::from_vec(py, angles))?;
    let defects =
        serde_json::to_value(&findings.defects).map_err(|e| value_error(e.to_string()))?;
    out.set_item("defects", to_py(py, &defects)?)?;
    out.set_item("min_transmission_deg", findings.min_transmission_deg)?;
    let at = findings.min_transmission_at;
    out.set_item(
        "min_transmission_joint",
        at.map(|(_, node)| sol.nodes[node].name.clone()),
    )?;
    out.set_item("min_transmission_input_deg", at.map(|(deg, _)| deg))?;
    out.set_item(
        "space_violation_continuous",
        findings.space_violation_continuous,
    )?;
    Ok(out)
}
