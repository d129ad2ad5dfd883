//! A prescribed pivot that floats within a radius (issue 17, `float_radius`).
//!
//! The task is V1's coupler motion at four poses (a four-bar by forward kinematics, its crank
//! pivot O2 at the origin). O2 lies on the centre-point curve; the prescribed pivot is moved
//! off it by a known distance d along the curve's normal at O2, the normal found from an
//! independent linear test of centre points (not from the code under test). Then:
//! * without the option no four-bar is decomposable (the input dyad is over-determined);
//! * with `float_radius` > d the four-bar is sized exactly, its pivot on the curve within the
//!   radius and no space violation;
//! * with `float_radius` < d the space violation is at least the shortfall d − r (every curve
//!   point is at least d away) and close to it;
//! * at five poses the pivot is a Burmester point (forced by the poses): within a wide
//!   radius it is taken with no violation, within a narrow one its excess is a forced bound;
//!
//! and at three poses (where the pivot is a design variable) a floated pivot stays within its
//! radius. Every check is recomputed from the solution's nodes.

use linksyn_synthesis::number_synthesis::SearchSettings;
use linksyn_synthesis::pipeline::{occurrences, process};
use linksyn_synthesis::problem::{ErrorKind, Problem};
use linksyn_synthesis::results::{Alternative, Solution, Status};

mod common;

use common::v1_poses::{centre_point_conditions, problem_text};

fn problem(n: usize, pivot: [f64; 2], float: Option<f64>) -> Problem {
    linksyn_synthesis::parse(&problem_text(n, pivot, float, 4), "float.toml")
        .unwrap()
        .0
}

/// Every alternative of the problem, processed.
fn alternatives(p: &Problem) -> Vec<Alternative> {
    occurrences(p, &SearchSettings::from_problem(p))
        .unwrap()
        .iter()
        .map(|o| process(p, o, p.sizing.seed))
        .collect()
}

/// The independent centre-point test at four poses (`common::v1_poses`), signed: zero
/// exactly on the centre-point curve.
fn curve_function(g: [f64; 2]) -> f64 {
    curve_function_of([0, 1, 2, 3], g)
}

/// [`curve_function`] for the four poses `poses` (a point is a Burmester point of the five
/// poses iff it is a centre point of poses 0–3 and of 0, 1, 2, 4).
fn curve_function_of(poses: [usize; 4], g: [f64; 2]) -> f64 {
    centre_point_conditions(&poses, g)[0].0
}

/// The unit normal of the centre-point curve at O2 = (0, 0), by central differences.
fn normal_at_o2() -> [f64; 2] {
    let h = 1e-6;
    let gx = (curve_function([h, 0.0]) - curve_function([-h, 0.0])) / (2.0 * h);
    let gy = (curve_function([0.0, h]) - curve_function([0.0, -h])) / (2.0 * h);
    let n = gx.hypot(gy);
    [gx / n, gy / n]
}

/// Distance from the prescribed pivot to the curve, for the moves tested (O2 moved by
/// `D` along the normal): the curve bends little over this distance, checked below.
const D: f64 = 0.05;

fn moved_pivot() -> [f64; 2] {
    let n = normal_at_o2();
    [D * n[0], D * n[1]]
}

fn node(s: &Solution, name: &str) -> Vec<[f64; 2]> {
    s.nodes
        .iter()
        .find(|n| n.name == name)
        .unwrap_or_else(|| panic!("node {name}"))
        .positions
        .clone()
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The sized four-bars' best solutions.
fn best_solutions(alts: &[Alternative]) -> Vec<&Solution> {
    alts.iter()
        .filter(|a| a.status == Status::Sized)
        .map(|a| &a.solutions[0])
        .collect()
}

/// Checks that O2 is a ground pivot of the crank, whose moving joint keeps its distance to
/// it (the dyad is exact), and returns O2's sized location.
fn sized_o2(s: &Solution) -> [f64; 2] {
    let o2 = node(s, "O2");
    assert!(o2.iter().all(|p| dist(*p, o2[0]) < 1e-12), "O2 is fixed");
    let crank = &s.bodies.iter().find(|b| b.id == 2).unwrap().nodes;
    let moving = crank.iter().find(|n| *n != "O2").unwrap();
    let j = node(s, moving);
    let l = dist(j[0], o2[0]);
    for p in &j {
        assert!(
            (dist(*p, o2[0]) - l).abs() < 1e-8,
            "the crank keeps its length"
        );
    }
    o2[0]
}

#[test]
fn the_moved_pivot_is_off_the_curve_by_d() {
    // The test's own premise: O2 is on the curve, the moved pivot is not, and no curve
    // point lies nearer than d (sampled on a circle of radius just below d: the curve
    // function keeps one sign there only if the curve does not come closer).
    assert!(curve_function([0.0, 0.0]).abs() < 1e-9);
    let m = moved_pivot();
    let f0 = curve_function(m);
    assert!(f0.abs() > 1e-6);
    let r = 0.999 * D;
    for k in 0..720 {
        let t = std::f64::consts::TAU * k as f64 / 720.0;
        let f = curve_function([m[0] + r * t.cos(), m[1] + r * t.sin()]);
        assert!(f * f0 > 0.0, "a curve point nearer than d at {t}");
    }
}

#[test]
fn without_the_option_the_off_curve_pivot_is_not_decomposable() {
    let alts = alternatives(&problem(4, moved_pivot(), None));
    assert!(!alts.is_empty());
    assert!(
        alts.iter().all(|a| a.status == Status::NotDecomposable),
        "{:?}",
        alts.iter().map(|a| &a.status).collect::<Vec<_>>()
    );
}

#[test]
fn a_float_wider_than_d_sizes_the_pivot_on_the_curve_within_the_radius() {
    let r = 2.0 * D;
    let location = moved_pivot();
    let alts = alternatives(&problem(4, location, Some(r)));
    let best = best_solutions(&alts);
    assert!(!best.is_empty(), "a four-bar is sized");
    for s in best {
        let o2 = sized_o2(s);
        assert!(dist(o2, location) <= r + 1e-9, "O2 within the radius");
        assert!(curve_function(o2).abs() < 1e-7, "O2 is a centre point");
        assert_eq!(s.violations.space, 0.0);
        // The reader is told where O2 was asked to be.
        let j = s.joints.iter().find(|j| j.node == "O2").unwrap();
        let f = j.float.expect("the floating joint says so");
        assert_eq!((f.location, f.radius), (location, r));
    }
}

#[test]
fn a_float_narrower_than_d_counts_the_shortfall_as_space_violation() {
    let r = 0.4 * D;
    let location = moved_pivot();
    let alts = alternatives(&problem(4, location, Some(r)));
    let best = best_solutions(&alts);
    assert!(!best.is_empty(), "a four-bar is sized");
    for s in best {
        let o2 = sized_o2(s);
        let excess = dist(o2, location) - r;
        assert!(
            (s.violations.space - excess).abs() < 1e-9,
            "q_A is O2's excess"
        );
        // Every centre point is at least d away, and the penalty pulls O2 near the nearest.
        assert!(s.violations.space >= D - r - 1e-9);
        // Measured: 0.0300052 for the shortfall 0.03.
        assert!(
            s.violations.space < D - r + 0.01 * D,
            "{}",
            s.violations.space
        );
    }
}

#[test]
fn at_five_poses_the_burmester_pivot_is_taken_within_the_radius_or_its_excess_forced() {
    // O2 is a Burmester point of the five poses, D from the prescribed location.
    let location = moved_pivot();
    let burmester = |g: [f64; 2]| {
        curve_function_of([0, 1, 2, 3], g).abs() < 1e-7
            && curve_function_of([0, 1, 2, 4], g).abs() < 1e-7
    };
    assert!(burmester([0.0, 0.0]), "the test itself");
    let within = alternatives(&problem(5, location, Some(2.0 * D)));
    let best = best_solutions(&within);
    assert!(!best.is_empty(), "a four-bar is sized");
    for s in best {
        let o2 = sized_o2(s);
        assert!(burmester(o2), "O2 at {o2:?} is a Burmester point");
        assert!(dist(o2, location) <= 2.0 * D + 1e-9);
        assert_eq!(s.violations.space, 0.0);
    }
    // Narrower: the pivot is forced by the poses, so the excess is a forced bound.
    let r = 0.4 * D;
    let narrow = alternatives(&problem(5, location, Some(r)));
    let sized: Vec<&Alternative> = narrow
        .iter()
        .filter(|a| a.status == Status::Sized)
        .collect();
    assert!(!sized.is_empty());
    for a in sized {
        for s in &a.solutions {
            let excess = dist(sized_o2(s), location) - r;
            assert!(
                excess >= D - r - 1e-7,
                "no Burmester point is nearer than D"
            );
            assert!((s.violations.space - excess).abs() < 1e-9);
        }
        let least = a
            .solutions
            .iter()
            .map(|s| s.violations.space)
            .fold(f64::INFINITY, f64::min);
        assert!(
            a.bounds.space > 0.0 && a.bounds.space <= least + 1e-9,
            "{:?}",
            a.bounds
        );
        assert!(!a.forced.is_empty(), "the forced sentence is written");
        // The limits name the pivot and its excess outside the disc, recomputed here from
        // the Burmester point the solutions share.
        let outside = &a
            .limits
            .as_ref()
            .expect("a forced bound has limits")
            .outside;
        let o2 = outside
            .iter()
            .find(|o| o.joint == "O2")
            .expect("O2 is listed outside its region");
        let excess = dist(o2.at, location) - r;
        assert!((o2.by - excess).abs() < 1e-9, "{} vs {excess}", o2.by);
        assert!((o2.by - a.bounds.space).abs() < 1e-9, "{:?}", a.bounds);
    }
}

#[test]
fn at_three_poses_a_floated_pivot_stays_within_its_radius() {
    // At three poses any point is a centre point: the pivot is a free choice, bounded by
    // the disc's square and held in the disc by q_A.
    let r = 0.3;
    let location = [0.5, -0.4];
    let p = problem(3, location, Some(r));
    let alts = alternatives(&p);
    let best = best_solutions(&alts);
    assert!(!best.is_empty());
    for s in best {
        let o2 = sized_o2(s);
        assert!(dist(o2, location) <= r + 1e-9, "{o2:?}");
        assert_eq!(s.violations.space, 0.0);
        let var = |name: &str| s.variables.iter().find(|v| v.0 == name).unwrap().1;
        assert!(
            dist([var("O2.x"), var("O2.y")], o2) < 1e-12,
            "O2 is the design variable"
        );
    }
}

#[test]
fn bad_float_radii_are_located_errors() {
    let bad = |from: &str, to: &str, field: &str, kind: ErrorKind, says: &str| {
        let src = problem_text(4, [0.0, 0.0], Some(1.0), 4).replace(from, to);
        let e = linksyn_synthesis::parse(&src, "float.toml").unwrap_err();
        // Every error points at the float_radius field, value first (column 16).
        let line = 1 + src
            .lines()
            .position(|l| l.starts_with("float_radius"))
            .unwrap();
        assert_eq!(e.kind, kind, "{e}");
        assert_eq!(e.field, field, "{e}");
        assert_eq!((e.line(), e.column()), (line, 16), "{e}");
        assert!(e.message.contains(says), "{e}");
        let prefix = format!("float.toml:{line}:16: {field}: ");
        assert!(e.to_string().starts_with(&prefix), "{e}");
    };
    bad(
        "float_radius = 1",
        "float_radius = -0.5",
        "joints[0].float_radius",
        ErrorKind::OutOfRange,
        "expected a positive radius",
    );
    bad(
        "float_radius = 1",
        "float_radius = 0",
        "joints[0].float_radius",
        ErrorKind::OutOfRange,
        "found 0",
    );
    bad(
        "float_radius = 1",
        "float_radius = \"wide\"",
        "joints[0].float_radius",
        ErrorKind::WrongType,
        "number",
    );
    // A joint between two moving bodies cannot float: only a ground pivot.
    bad(
        "bodies = [0, 2]",
        "bodies = [1, 2]",
        "joints[0].float_radius",
        ErrorKind::Contradiction,
        "only a ground pivot can float",
    );
    // The pivot of a guided body carries its prescribed motion.
    bad(
        "bodies = [0, 2]",
        "bodies = [0, 1]",
        "joints[0].float_radius",
        ErrorKind::Contradiction,
        "only the pivot of an actuator or a part can float",
    );
}
