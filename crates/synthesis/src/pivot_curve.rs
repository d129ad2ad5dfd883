//! A prescribed ground pivot against the centre points of a guided body (issue 17): at four
//! positions a dyad from a fixed pivot to a body with rigid-body guidance exists only when the
//! pivot lies on the body's centre-point curve, at five only at its Burmester points. When a
//! problem prescribes an actuator's pivot, this says how far it is from the curve (or the
//! points) and which curve point is nearest, so the designer can move it there.
//!
//! The curve is traced by the four-position dyad of `linksyn_kinematics::dyad4`: each choice
//! of the pivot link's first rotation β1 gives up to two centre points; β1 is sampled over a
//! turn and the nearest sample refined by bisection of the step.

use linksyn_kinematics::{Complex, Motion, Tolerance, dyad4, dyad5};
use linksyn_topology::JointType;

use crate::problem::{BodyRole, Point, Problem};

/// Samples of β1 over a turn.
const CURVE_SAMPLES: usize = 1440;

/// A prescribed pivot against one guided body's centre points.
#[derive(Clone, Debug, PartialEq)]
pub struct PivotReport {
    /// The prescribed joint's name.
    pub joint: String,
    /// Its location.
    pub pivot: Point,
    /// The guided body's name.
    pub body: String,
    /// The nearest centre point (on the curve at four positions, a Burmester point at
    /// five); `None` when the body has none.
    pub nearest: Option<Point>,
    /// The distance from the pivot to it.
    pub distance: f64,
}

/// Every prescribed revolute ground joint of an actuator against every rigid-body-guided
/// body, at four or five precision positions (empty otherwise: at three any pivot has a
/// dyad). A linear actuator's prismatic joint is no pivot: its block slides, and its rod's
/// pin is sized to reach the body (`catalogue::actuators`); nor is a pivoted cylinder's
/// trunnion (its barrel follows the rod end, `crate::cylinder`: no dyad's centre).
pub fn prescribed_pivot_reports(problem: &Problem) -> Vec<PivotReport> {
    let n = problem.precision_positions;
    if !(4..=5).contains(&n) {
        return Vec::new();
    }
    let ground = problem.ground().id;
    let trunnion = problem.pivoted_cylinder().map(|c| c.trunnion.id);
    let pivots = problem.joints.iter().filter(|j| {
        Some(j.id) != trunnion
            && j.bodies.contains(&ground)
            && j.kind == JointType::Revolute
            && j.bodies.iter().any(|&b| {
                matches!(
                    problem.body(b).map(|b| &b.role),
                    Some(BodyRole::Actuator { .. })
                )
            })
    });
    let mut out = Vec::new();
    for j in pivots {
        for b in problem.guided_bodies() {
            let Some(motion) = body_motion(problem, b) else {
                continue;
            };
            let m = Complex::new(j.location[0], j.location[1]);
            let nearest = nearest_centre_point(&motion, m);
            out.push(PivotReport {
                joint: j.name.clone(),
                pivot: j.location,
                body: b.name.clone(),
                nearest: nearest.map(|c| [c.re, c.im]),
                distance: nearest.map_or(f64::INFINITY, |c| (c - m).norm()),
            });
        }
    }
    out
}

/// The motion of a rigid-body-guided body's node, for the dyad modules.
fn body_motion(problem: &Problem, body: &crate::problem::Body) -> Option<Motion> {
    let (points, rotations) = problem.prescribed_motion(body)?;
    let p: Vec<Complex> = points.iter().map(|q| Complex::new(q[0], q[1])).collect();
    Some(Motion {
        p0: p[0],
        delta: p[1..].iter().map(|q| q - p[0]).collect(),
        alpha: rotations[1..].to_vec(),
    })
}

/// The centre point nearest `m`: on the centre-point curve (four positions) or among the
/// Burmester points (five).
pub fn nearest_centre_point(motion: &Motion, m: Complex) -> Option<Complex> {
    let tol = Tolerance::default();
    if motion.delta.len() == 4 {
        let found = dyad5(motion, &tol).ok()?;
        return found
            .solutions
            .iter()
            .map(|d| d.pivot)
            .min_by(|a, b| (a - m).norm().total_cmp(&(b - m).norm()));
    }
    let nearest_at = |beta1: f64| -> Option<Complex> {
        let found = dyad4(motion, beta1, &tol).ok()?;
        found
            .solutions
            .iter()
            .map(|d| d.pivot)
            .min_by(|a, b| (a - m).norm().total_cmp(&(b - m).norm()))
    };
    let step = std::f64::consts::TAU / CURVE_SAMPLES as f64;
    let (mut beta, mut best) = (0..CURVE_SAMPLES)
        .map(|k| -std::f64::consts::PI + step * (k as f64 + 0.5))
        .filter_map(|b| Some((b, nearest_at(b)?)))
        .min_by(|x, y| (x.1 - m).norm().total_cmp(&(y.1 - m).norm()))?;
    // Refine: halve the step around the best β1 while a neighbour is nearer.
    let mut h = step;
    for _ in 0..40 {
        h *= 0.5;
        for b in [beta - h, beta + h] {
            if let Some(c) = nearest_at(b)
                && (c - m).norm() < (best - m).norm()
            {
                (beta, best) = (b, c);
            }
        }
    }
    Some(best)
}
