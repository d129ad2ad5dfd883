//! The problem-level conclusion from every alternative's limits, in sentences, for the
//! command line and the top of the report: which constraint no (or not every) alternative
//! can meet, why, and the smallest change of the problem that lifts it.

use std::collections::BTreeMap;

use crate::results::{Alternative, Results};

/// `3 alternatives (46, 52, 61)`.
fn ids(list: &[usize]) -> String {
    let mut sorted = list.to_vec();
    sorted.sort_unstable();
    let shown: Vec<String> = sorted.iter().map(usize::to_string).collect();
    let word = if list.len() == 1 {
        "alternative"
    } else {
        "alternatives"
    };
    format!("{} {word} ({})", list.len(), shown.join(", "))
}

fn num(x: f64) -> String {
    format!("{x:.6}")
}

/// The sentences: empty when no sized alternative has a bound above zero.
pub fn sentences(results: &Results) -> Vec<String> {
    let sized: Vec<&Alternative> = results
        .alternatives
        .iter()
        .filter(|a| !a.solutions.is_empty())
        .collect();
    let mut out = Vec::new();
    if sized.is_empty() {
        return out;
    }
    let u = &results.units;
    out.extend(space(&sized, u));
    let short: Vec<&Alternative> = sized
        .iter()
        .copied()
        .filter(|a| a.bounds.min_length > 0.0)
        .collect();
    if !short.is_empty() {
        let largest = short
            .iter()
            .filter_map(|a| a.limits.as_ref()?.largest_l_min)
            .fold(f64::INFINITY, f64::min);
        out.push(format!(
            "{} of {} sized alternatives cannot meet the minimum length: nodes fixed by the precision positions are closer than L_min = {} {u}; \
             the forced lengths allow L_min up to {} {u} (L_min is a tenth of the problem's size: bring the prescribed data closer together).",
            short.len(),
            sized.len(),
            num(results.l_min),
            num(largest)
        ));
    }
    let angle: Vec<usize> = sized
        .iter()
        .filter(|a| a.bounds.transmission > 0.0)
        .map(|a| a.id)
        .collect();
    if !angle.is_empty() {
        out.push(format!(
            "{} cannot meet the transmission-angle constraint: joints fixed by the precision positions leave the admissible interval; \
             a smaller sizing.delta_deg or other precision positions lift it.",
            ids(&angle)
        ));
    }
    out
}

/// The space sentences: who cannot meet it, the pivot moves and the polygon offset.
fn space(sized: &[&Alternative], u: &str) -> Vec<String> {
    let blocked: Vec<&Alternative> = sized
        .iter()
        .copied()
        .filter(|a| a.bounds.space > 0.0)
        .collect();
    if blocked.is_empty() {
        return Vec::new();
    }
    let worst = blocked.iter().map(|a| a.bounds.space).fold(0.0, f64::max);
    let least = blocked
        .iter()
        .map(|a| a.bounds.space)
        .fold(f64::INFINITY, f64::min);
    let who = if blocked.len() == sized.len() {
        "No alternative can meet the space constraint".to_string()
    } else {
        format!(
            "{} of {} sized alternatives cannot meet the space constraint",
            blocked.len(),
            sized.len()
        )
    };
    let floating = blocked
        .iter()
        .flat_map(|a| a.solutions.iter().flat_map(|s| &s.joints))
        .any(|j| j.float.is_some());
    let region = if floating {
        "the allowed space or a floating joint's disc"
    } else {
        "the allowed space"
    };
    let mut out = vec![format!(
        "{who}: joints fixed by the precision positions (through the prescribed data, not the design variables) lie outside {region}, by {} to {} {u}.",
        num(least),
        num(worst)
    )];
    // Pivot moves, grouped by pivot and target.
    let mut moves: BTreeMap<(String, String), (f64, Vec<usize>)> = BTreeMap::new();
    let mut stuck: BTreeMap<String, Vec<usize>> = BTreeMap::new();
    for a in &blocked {
        for r in a.limits.iter().flat_map(|l| &l.pivot_regions) {
            match (r.nearest, r.distance) {
                (Some(p), Some(d)) => {
                    let key = (r.pivot.clone(), format!("({}, {})", num(p[0]), num(p[1])));
                    moves.entry(key).or_insert((d, Vec::new())).1.push(a.id);
                }
                _ => stuck.entry(r.pivot.clone()).or_default().push(a.id),
            }
        }
    }
    for ((pivot, to), (d, list)) in &moves {
        out.push(format!(
            "Moving {pivot} to {to} ({} {u} away; the report maps the whole region) lifts it for {}.",
            num(*d),
            ids(list)
        ));
    }
    for (pivot, list) in &stuck {
        out.push(format!(
            "No position of {pivot} inside the polygon's bounding box lifts it for {}.",
            ids(list)
        ));
    }
    let offsets: Vec<f64> = blocked
        .iter()
        .filter_map(|a| Some(a.limits.as_ref()?.polygon_offset.as_ref()?.distance))
        .collect();
    if let (Some(lo), Some(hi)) = (
        offsets.iter().copied().reduce(f64::min),
        offsets.iter().copied().reduce(f64::max),
    ) {
        let all = if offsets.len() == blocked.len() {
            format!(", by {} {u} for every one", num(hi))
        } else {
            String::new()
        };
        out.push(format!(
            "Enlarging the allowed polygon outward by {} {u} (every edge) lifts it for the least constrained alternative{all}.",
            num(lo)
        ));
    }
    out
}
