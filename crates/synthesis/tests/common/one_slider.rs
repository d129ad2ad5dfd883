//! The slider tests' problem and occurrences: a coupler guided through poses over the RP
//! four-bars, the number synthesis's occurrences, and the one whose single prismatic joint
//! joins the links a test wants (the slider-crank's, the inverted slider-crank's).

use linksyn_kinematics::Complex;
use linksyn_synthesis::number_synthesis::{Occurrence, SearchSettings, search};
use linksyn_synthesis::{InitialGraph, Problem, parse};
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

/// The coupler's body-guidance task through `poses` (its point P and its angle, degrees),
/// atlas RP four-bars, no actuator (the crank's pivot is found by the sizing).
pub fn guidance_problem(name: &str, poses: &[(Complex, f64)]) -> Problem {
    guidance_problem_links(name, poses, 4)
}

/// [`guidance_problem`] over the RP atlas of mechanisms of up to `max_links` links.
pub fn guidance_problem_links(name: &str, poses: &[(Complex, f64)], max_links: usize) -> Problem {
    let (p0, a0) = poses[0];
    let list =
        |f: &dyn Fn(&(Complex, f64)) -> String| poses.iter().map(f).collect::<Vec<_>>().join(", ");
    let text = format!(
        "[problem]\nname = \"{name}\"\nprecision_positions = {}\n\n\
         [[bodies]]\nid = 0\nname = \"ground\"\nrole = \"ground\"\n\n\
         [[bodies]]\nid = 1\nname = \"coupler\"\nrole = \"guided\"\nnode = \"P\"\n\
         reference = [{:?}, {:?}]\ndisplacements = [{}]\nrotations_deg = [{}]\n\n\
         [atlas]\nname = \"RigidOneDofRP\"\nmax_links = {max_links}\n",
        poses.len(),
        p0.re,
        p0.im,
        list(&|q| format!("[{:?}, {:?}]", q.0.re - p0.re, q.0.im - p0.im)),
        list(&|q| format!("{:?}", q.1 - a0)),
    );
    parse(&text, &format!("{name}.toml")).unwrap().0
}
