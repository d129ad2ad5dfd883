//! `linksyn.atlas`: the non-isomorphic kinematic chains and mechanisms of an atlas, as
//! `linksyn atlas` enumerates them.

use linksyn_topology::{ChainSpec, JointTyping, TypeMatrix, chains, graph6, mechanisms};
use pyo3::prelude::*;
use serde_json::json;

use crate::errors::value_error;
use crate::pyjson::to_py;

/// Every non-isomorphic kinematic chain of `links` links and `dof` degrees of freedom, and
/// every mechanism (chain with a ground link) made from them.
///
/// Returns `{"dof", "links", "joints", "chains": [...], "mechanisms": [...]}`; a chain is
/// `{"edges": [[a, b], ...], "graph6": str}`, a mechanism is `{"chain": index into chains,
/// "ground": 0, "edges": [[a, b, joint type], ...], "graph6": str or None}` with the ground
/// relabelled as link 0 (graph6 cannot carry joint types: None when prismatic joints are
/// assigned). `planar` keeps planar graphs only, `fractionated` keeps chains with a cut
/// link (F >= 2 only), `prismatic` assigns up to that many prismatic joints per mechanism.
#[pyfunction]
#[pyo3(signature = (dof, links, *, planar = false, fractionated = false, prismatic = 0))]
pub fn atlas<'py>(
    py: Python<'py>,
    dof: u32,
    links: usize,
    planar: bool,
    fractionated: bool,
    prismatic: usize,
) -> PyResult<Bound<'py, PyAny>> {
    let spec = ChainSpec {
        dof,
        links,
        fractionated,
        planar_only: planar,
    };
    let joints = spec.joints().map_err(|e| value_error(e.to_string()))?;
    if prismatic > 0 && joints > 20 {
        return Err(value_error(format!(
            "prismatic={prismatic} tries every typing of {joints} joints (2^{joints}); at most 20 joints are supported"
        )));
    }
    let typing = match prismatic {
        0 => JointTyping::RevoluteOnly,
        k => JointTyping::RevolutePrismatic { max_prismatic: k },
    };
    let (chain_list, mechanism_list) = py
        .detach(|| {
            let c = chains(spec)?;
            let m = mechanisms(&c, typing);
            Ok::<_, linksyn_topology::atlas::AtlasError>((c, m))
        })
        .map_err(|e| value_error(e.to_string()))?;
    let chains_out: Vec<_> = chain_list
        .iter()
        .map(|c| {
            let edges: Vec<[usize; 2]> = TypeMatrix::from_rows(&c.rows)
                .edges()
                .iter()
                .map(|&(a, b, _)| [a, b])
                .collect();
            json!({"edges": edges, "graph6": graph6::encode(&c.rows)})
        })
        .collect();
    let mechanisms_out: Vec<_> = mechanism_list
        .iter()
        .map(|m| {
            let edges: Vec<_> = m
                .matrix
                .edges()
                .iter()
                .map(|&(a, b, t)| json!([a, b, t.name()]))
                .collect();
            let g6 = (prismatic == 0).then(|| graph6::encode(m.matrix.rows()));
            json!({"chain": m.chain, "ground": 0, "edges": edges, "graph6": g6})
        })
        .collect();
    let out = json!({
        "dof": dof,
        "links": links,
        "joints": joints,
        "chains": chains_out,
        "mechanisms": mechanisms_out,
    });
    to_py(py, &out)
}
