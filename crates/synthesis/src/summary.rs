//! The JSON summaries of a topology (an occurrence) and of its decomposition that the
//! CLI's `--json` outputs (`topologies`, `decompose`) and the Python package's
//! `Problem.topologies()` and `Problem.decompose()` share, so that the two never drift.
//! They are contracts: fields are kept, and only added.

use serde_json::{Value, json};

use crate::decomposition::{Decomposition, variables_of};
use crate::number_synthesis::Occurrence;
use crate::problem::Problem;

/// An occurrence: `id`, `links`, `joints`, `edges` (pairs of link ids), `joint_types` (one
/// per edge), `link_ids` and `s_code` (the synthesis matrix's code, hexadecimal).
pub fn occurrence(o: &Occurrence) -> Value {
    json!({
        "id": o.id,
        "links": o.links(),
        "joints": o.joints(),
        "edges": o.edges().iter().map(|&(a, b)| [a, b]).collect::<Vec<_>>(),
        "joint_types": o.typed_edges().iter().map(|e| e.2.name()).collect::<Vec<_>>(),
        "link_ids": o.link_ids,
        "s_code": o.synthesis_code.to_hex(),
    })
}

/// A decomposition's SOCs in solving order: `type`, `links`, `nodes`, `module`, `closure`
/// and `multiplicity` of each.
pub fn socs(d: &Decomposition) -> Value {
    d.socs
        .iter()
        .map(|s| {
            json!({
                "type": s.kind(),
                "links": s.links,
                "nodes": s.node_names,
                "module": s.choice.module.name(),
                "closure": s.shape.closure,
                "multiplicity": s.choice.multiplicity,
            })
        })
        .collect()
}

/// A decomposition's design variables with their bounds: `name`, `soc`, `lower`, `upper`.
pub fn variables(problem: &Problem, d: &Decomposition) -> Value {
    variables_of(problem, d)
        .iter()
        .map(|v| json!({"name": v.name, "soc": v.soc, "lower": v.lower, "upper": v.upper}))
        .collect()
}
