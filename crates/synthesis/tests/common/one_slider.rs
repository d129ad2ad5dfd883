//! The number synthesis's occurrences of a problem, and the one whose single prismatic joint
//! joins the links a test wants (the slider-crank's, the inverted slider-crank's).

use linksyn_synthesis::number_synthesis::{Occurrence, SearchSettings, search};
use linksyn_synthesis::{InitialGraph, Problem};
use linksyn_topology::JointType;

/// Every occurrence of `problem`.
pub fn occurrences(problem: &Problem) -> Vec<Occurrence> {
    search(
        &InitialGraph::new(problem),
        &SearchSettings::from_problem(problem),
    )
    .unwrap()
    .occurrences
}

/// The first occurrence with exactly one prismatic joint, between the links `a`, `b` (ids)
/// for which `wanted(a, b)`.
pub fn one_slider_occurrence(
    problem: &Problem,
    wanted: impl Fn(u32, u32) -> bool,
) -> Option<Occurrence> {
    occurrences(problem).into_iter().find(|o| {
        let sliders: Vec<(u32, u32)> = o
            .typed_edges()
            .into_iter()
            .filter(|e| e.2 == JointType::Prismatic)
            .map(|(a, b, _)| (a, b))
            .collect();
        matches!(sliders[..], [(a, b)] if wanted(a, b))
    })
}
