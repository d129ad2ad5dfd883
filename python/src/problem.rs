//! `linksyn.Problem`: a validated problem file, and the stages that need only the problem
//! (number synthesis, decomposition; the sizing is in [`crate::synth`]).

use std::path::PathBuf;

use linksyn_synthesis::decomposition::decompose;
use linksyn_synthesis::number_synthesis::{SearchSettings, check_size, search};
use linksyn_synthesis::summary;
use linksyn_synthesis::{InitialGraph, Warning};
use pyo3::prelude::*;
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::errors::{problem_error, value_error};
use crate::pyjson::{from_py, to_py};

/// A synthesis problem, read and validated exactly as `linksyn` reads a problem file.
///
/// Build it with `Problem.from_toml(path)`, `Problem.from_str(text)` or
/// `Problem.from_dict(data)`; a mistake raises `linksyn.ProblemError` with the CLI's
/// message, file, line, column and field.
#[pyclass(module = "linksyn", frozen)]
pub struct Problem {
    pub problem: linksyn_synthesis::Problem,
    /// The TOML text it was read from.
    pub source: String,
    /// The file name used in messages.
    pub file: String,
    warnings: Vec<String>,
}

impl Problem {
    fn parsed(py: Python<'_>, source: String, file: String) -> PyResult<Self> {
        let (problem, warnings) =
            linksyn_synthesis::parse(&source, &file).map_err(|e| problem_error(py, &e))?;
        let warnings = warnings.iter().map(Warning::to_string).collect();
        Ok(Problem {
            problem,
            source,
            file,
            warnings,
        })
    }

    /// The number-synthesis settings with a `limit` override (0: no limit), refused like
    /// the CLI refuses them when the search would not finish.
    pub fn search_settings(&self, limit: Option<usize>) -> PyResult<SearchSettings> {
        let mut settings = SearchSettings::from_problem(&self.problem);
        if let Some(l) = limit {
            settings.max_occurrences = (l > 0).then_some(l);
        }
        let field = if limit.is_some() {
            "limit"
        } else {
            "constraints.max_occurrences"
        };
        check_size(&settings, self.problem.bodies.len())
            .map_err(|e| value_error(format!("{}: {field}: {e}", self.file)))?;
        Ok(settings)
    }

    /// Refuses problems the sizing cannot handle yet (as `decompose` and `synth` do).
    pub fn check_sizable(&self, py: Python<'_>) -> PyResult<()> {
        linksyn_synthesis::problem::check_sizable(&self.problem, &self.file)
            .map_err(|e| problem_error(py, &e))
    }

    fn occurrences(
        &self,
        py: Python<'_>,
        limit: Option<usize>,
    ) -> PyResult<linksyn_synthesis::number_synthesis::NumberSynthesis> {
        let settings = self.search_settings(limit)?;
        let ini = InitialGraph::new(&self.problem);
        py.detach(|| search(&ini, &settings))
            .map_err(|e| value_error(format!("{}: {e}", self.file)))
    }
}

#[pymethods]
impl Problem {
    /// Reads and validates a problem file (TOML). The path, as given, names the file in
    /// error messages, as on the command line.
    #[staticmethod]
    fn from_toml(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let file = path.display().to_string();
        // `load` words an unreadable file exactly as the CLI does.
        linksyn_synthesis::load(&path).map_err(|e| problem_error(py, &e))?;
        let source = std::fs::read_to_string(&path)?;
        Self::parsed(py, source, file)
    }

    /// Parses and validates a problem given as TOML text; `name` names it in messages.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<string>"))]
    fn from_str(py: Python<'_>, text: String, name: &str) -> PyResult<Self> {
        Self::parsed(py, text, name.to_string())
    }

    /// Builds a problem from Python values laid out like the TOML file (the dict that
    /// `to_dict()` gives: `{"problem": {...}, "bodies": [...], "joints": [...], ...}`).
    /// The values are written as TOML and read like a file, so every check and message is
    /// the file's (lines and columns then refer to `problem.source`).
    #[staticmethod]
    #[pyo3(signature = (data, name = "<dict>"))]
    fn from_dict(py: Python<'_>, data: &Bound<'_, PyAny>, name: &str) -> PyResult<Self> {
        let value = from_py(data)?;
        let text = toml::to_string(&value)
            .map_err(|e| value_error(format!("{name}: cannot be written as TOML: {e}")))?;
        Self::parsed(py, text, name.to_string())
    }

    /// The file's contents as Python values (tables as dicts, arrays as lists), to change
    /// and pass to `from_dict`.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let value: Value =
            toml::from_str(&self.source).map_err(|e| value_error(format!("{}: {e}", self.file)))?;
        to_py(py, &value)
    }

    /// The problem's name.
    #[getter]
    fn name(&self) -> &str {
        &self.problem.name
    }

    /// The length unit.
    #[getter]
    fn units(&self) -> &str {
        &self.problem.units
    }

    /// The number of precision positions.
    #[getter]
    fn precision_positions(&self) -> usize {
        self.problem.precision_positions
    }

    /// The optimiser seed of `[sizing]` (the default of `synth`).
    #[getter]
    fn seed(&self) -> u64 {
        self.problem.sizing.seed
    }

    /// The file name used in messages.
    #[getter]
    fn file(&self) -> &str {
        &self.file
    }

    /// The TOML text.
    #[getter]
    fn source(&self) -> &str {
        &self.source
    }

    /// The warnings of the validation, worded as the CLI prints them.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// The allowed space's polygon as `[(x, y), ...]`, or None.
    #[getter]
    fn allowed_space(&self) -> Option<Vec<(f64, f64)>> {
        let polygon = self.problem.allowed_space.as_ref()?;
        Some(polygon.iter().map(|p| (p[0], p[1])).collect())
    }

    /// The guided nodes' prescribed positions: `{node name: [(x, y), ...]}`, one point per
    /// precision position.
    #[getter]
    fn guided_positions(&self) -> Vec<(String, Vec<(f64, f64)>)> {
        let p = &self.problem;
        p.guided_bodies()
            .into_iter()
            .filter_map(|b| {
                let task = b.task()?;
                let points = p.guided_positions(b).iter().map(|q| (q[0], q[1])).collect();
                Some((task.node.clone(), points))
            })
            .collect()
    }

    /// Number synthesis: every functionally different topology containing the prescribed
    /// parts, as dicts (`id`, `links`, `joints`, `edges`, `joint_types`, `link_ids`,
    /// `s_code`), in the CLI's order. `limit` overrides `[constraints] max_occurrences`
    /// (0: no limit).
    #[pyo3(signature = (limit = None))]
    fn topologies<'py>(
        &self,
        py: Python<'py>,
        limit: Option<usize>,
    ) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let result = self.occurrences(py, limit)?;
        result
            .occurrences
            .iter()
            .map(|o| {
                let item = summary::occurrence(o);
                to_py(py, &item)
            })
            .collect()
    }

    /// Decomposition of every topology into single open chains, as dicts: `id`, `links`,
    /// `decomposable`, and either `reason` or `socs` (type, links, nodes, module, closure,
    /// multiplicity) and `variables` (name, soc, lower, upper) of the best decomposition.
    #[pyo3(signature = (limit = None))]
    fn decompose<'py>(
        &self,
        py: Python<'py>,
        limit: Option<usize>,
    ) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.check_sizable(py)?;
        let result = self.occurrences(py, limit)?;
        let problem = &self.problem;
        let outcomes: Vec<_> = py.detach(|| {
            result
                .occurrences
                .par_iter()
                .map(|o| decompose(problem, o))
                .collect()
        });
        result
            .occurrences
            .iter()
            .zip(&outcomes)
            .map(|(o, d)| {
                let mut item = json!({
                    "id": o.id,
                    "links": o.links(),
                    "joints": o.joints(),
                    "decomposable": d.best.is_some(),
                    "reason": d.reason,
                    "socs": [],
                    "variables": [],
                });
                if let Some(best) = &d.best {
                    item["socs"] = summary::socs(best);
                    item["variables"] = summary::variables(problem, best);
                }
                to_py(py, &item)
            })
            .collect()
    }

    /// The whole job, as `linksyn synth`: number synthesis, decomposition, sizing and
    /// motion analysis of every alternative, ranked. Returns a `linksyn.Results` whose
    /// `to_json()` is byte for byte the CLI's `results.json` for the same problem and seed.
    ///
    /// `seed` defaults to `[sizing] seed`, `jobs` to every core (the results do not depend
    /// on it), `limit` overrides `[constraints] max_occurrences` (0: no limit). With `out`,
    /// `results.json` and the report (report.html, drawings) are written there as the CLI
    /// writes them. Ctrl-C stops starting alternatives, waits for the running ones and
    /// raises `linksyn.Interrupted` (a KeyboardInterrupt) carrying the partial results.
    #[pyo3(signature = (seed = None, jobs = None, limit = None, out = None, progress = true))]
    fn synth<'py>(
        &self,
        py: Python<'py>,
        seed: Option<u64>,
        jobs: Option<usize>,
        limit: Option<usize>,
        out: Option<PathBuf>,
        progress: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.check_sizable(py)?;
        let settings = self.search_settings(limit)?;
        let request = crate::synth::Request {
            problem: &self.problem,
            problem_text: &self.source,
            settings,
            seed: seed.unwrap_or(self.problem.sizing.seed),
            jobs,
            out,
            progress,
        };
        crate::synth::run(py, &request)
    }

    fn __repr__(&self) -> String {
        format!(
            "Problem(name={:?}, file={:?}, precision_positions={})",
            self.problem.name, self.file, self.problem.precision_positions
        )
    }
}
