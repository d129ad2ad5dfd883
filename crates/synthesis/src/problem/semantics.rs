//! Checks that a well-formed problem also *means* something the synthesis can work on:
//! distinct precision positions, rotations of a sensible size, a distance to the ground that
//! some mechanism of the atlas has, bounds that name a variable that can exist, and an
//! optimiser budget that finishes.
//!
//! Each is a located error: a problem that passes here can still have no solution, but never
//! one that the pipeline would accept and then answer with nonsense marked complete.

use linksyn_topology::JointType;

use crate::actuator::Actuator;

use super::error::{ErrorKind, ProblemError, WithHelp};
use super::model::{BodyRole, Problem};
use super::reader::Ctx;

/// Largest rotation accepted in `rotations_deg`, in degrees. Rotations are measured from the
/// reference position; two turns between precision positions is already more than any
/// linkage task needs, and a huge angle (1e300°) has no meaningful value modulo a turn.
pub const MAX_ROTATION_DEG: f64 = 720.0;

/// Largest optimiser work per design variable accepted: individuals per variable ×
/// (generations + 1) evaluations. The paper's settings give 10 × 121 = 1210; this is about
/// 800 times that, some minutes per alternative at linksyn's speed, so a run always ends. The
/// population itself is capped by [`MAX_INDIVIDUALS_PER_VARIABLE`] (memory).
pub const MAX_EVALUATIONS_PER_VARIABLE: u64 = 1_000_000;

/// Largest `individuals_per_variable` accepted (the population is this × the variables, at
/// most some 20 variables: 20 000 individuals).
pub const MAX_INDIVIDUALS_PER_VARIABLE: usize = 1_000;

/// Two positions closer than this (relative to the problem's characteristic length) are the
/// same position.
const SAME_POINT: f64 = 1e-9;
/// Two rotations closer than this (radians, modulo a turn) are the same rotation.
const SAME_ANGLE: f64 = 1e-9;

/// Runs every check of this module.
pub(crate) fn check(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    rotations(ctx, p)?;
    distinct_positions(ctx, p)?;
    reachable_distance(ctx, p)?;
    bound_names(ctx, p)?;
    work_budget(ctx, p)
}

fn rotations(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    for (i, b) in p.bodies.iter().enumerate() {
        let rot = match &b.role {
            BodyRole::Guided(t) => t.rotations.as_ref(),
            BodyRole::Actuator { rotations } => rotations.as_ref(),
            BodyRole::Output(t) => Some(&t.rotations),
            _ => None,
        };
        for (k, r) in rot.into_iter().flatten().enumerate() {
            if r.to_degrees().abs() > MAX_ROTATION_DEG {
                return Err(ctx.err_at(
                    &format!("bodies[{i}].rotations_deg[{k}]"),
                    ErrorKind::OutOfRange,
                    format!(
                        "rotation {}° is beyond ±{MAX_ROTATION_DEG}°: rotations are measured from \
                         the reference position",
                        r.to_degrees()
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// The angle between two rotations modulo a turn, in [0, π].
fn turn_distance(a: f64, b: f64) -> f64 {
    (a - b)
        .rem_euclid(std::f64::consts::TAU)
        .min((b - a).rem_euclid(std::f64::consts::TAU))
}

/// A guided body's positions must differ pairwise: the same pose twice (the same point and
/// the same rotation modulo 360°) gives the modules a singular system and the designer a task
/// with fewer positions than asked. For path following the points alone must differ.
fn distinct_positions(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let tol = SAME_POINT * p.characteristic_length().max(1.0);
    for (i, b) in p.bodies.iter().enumerate() {
        let Some(task) = b.task() else { continue };
        let pts = task.positions();
        for k in 1..pts.len() {
            for j in 0..k {
                let same_point = (pts[k][0] - pts[j][0]).hypot(pts[k][1] - pts[j][1]) <= tol;
                let same_rotation = task
                    .rotations
                    .as_ref()
                    .is_none_or(|r| turn_distance(r[k], r[j]) <= SAME_ANGLE);
                if same_point && same_rotation {
                    let what = if task.is_rigid_body_guidance() {
                        "pose (the same point and the same rotation modulo 360°)"
                    } else {
                        "point"
                    };
                    return Err(ctx
                        .err_at(
                            &format!("bodies[{i}].displacements[{k}]"),
                            ErrorKind::Contradiction,
                            format!(
                                "precision position {k} of {:?} repeats position {j}: the same {what}",
                                b.name
                            ),
                        )
                        .with_help(format!(
                            "give distinct positions, or lower precision_positions to {}",
                            p.precision_positions - 1
                        )));
                }
            }
        }
    }
    Ok(())
}

/// `d_min` must be reachable. The atlas's chains are connected with no cut link (every link
/// lies on a loop with every other: they are 2-connected), so any two links lie on a common
/// cycle of at most N links and are at most ⌊N/2⌋ joints apart. (The bound is attained, e.g.
/// by the four-bar and by both six-bars; fractionated chains, with cut links, are not in the
/// synthesis atlas.)
fn reachable_distance(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let largest = p.atlas.max_links / 2;
    for (i, b) in p.bodies.iter().enumerate() {
        let Some(task) = b.task() else { continue };
        if task.d_min > largest {
            return Err(ctx
                .err_at(
                    &format!("bodies[{i}].d_min"),
                    ErrorKind::Contradiction,
                    format!(
                        "d_min = {}, but no mechanism of at most {} links has two links more than \
                         {largest} joints apart (every link lies on a loop)",
                        task.d_min, p.atlas.max_links
                    ),
                )
                .with_help(format!(
                    "lower d_min to at most {largest}, or raise atlas.max_links to at least {}",
                    2 * task.d_min
                )));
        }
    }
    Ok(())
}

/// A design variable is named `P<link>.x`, `P<link>.y` (a chosen pivot) or
/// `theta<link>@<position>` (a chosen rotation) or `gamma<link>` (a slider's guide direction,
/// in radians, `<link>` its block), `stroke<block>@<position>` (a linear actuator's stroke,
/// three positions, not prescribed) or `J<link>_<link>.x`, `.y` (a linear actuator's rod pin,
/// four and five positions), with `<link>` a body of the problem other
/// than the ground or a link the synthesis adds (numbered from the largest id + 1), and
/// `<position>` in 1..precision_positions. A name outside that set can never match, so it is
/// a typo, not a bound to ignore.
fn bound_names(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let first_new = p.max_id() as u64 + 1;
    let last_new = first_new + p.atlas.max_links.saturating_sub(p.bodies.len()) as u64;
    let is_link = |id: u64| {
        (first_new..last_new).contains(&id)
            || p.bodies.iter().any(|b| b.id as u64 == id && !b.is_ground())
    };
    let parse_id = |s: &str| -> Option<u64> {
        (!s.is_empty() && s.bytes().all(|c| c.is_ascii_digit()))
            .then(|| s.parse().ok())
            .flatten()
    };
    let valid = |name: &str| -> bool {
        if let Some(rest) = name.strip_prefix('P') {
            let Some((id, axis)) = rest.split_once('.') else {
                return false;
            };
            return matches!(axis, "x" | "y") && parse_id(id).is_some_and(is_link);
        }
        if let Some(id) = name.strip_prefix("gamma") {
            return p.atlas.joint_types.contains(&JointType::Prismatic)
                && parse_id(id).is_some_and(is_link);
        }
        if let Some(rest) = name.strip_prefix("stroke") {
            let Some((id, j)) = rest.split_once('@') else {
                return false;
            };
            // Strokes are variables at three positions, unless prescribed.
            let block = p
                .linear_actuator_block()
                .filter(|(j, _)| j.strokes.is_none() && p.precision_positions == 3)
                .map(|(_, b)| b);
            return block.is_some_and(|b| parse_id(id) == Some(b as u64))
                && parse_id(j).is_some_and(|j| j >= 1 && j < p.precision_positions as u64);
        }
        if let Some(rest) = name.strip_prefix('J') {
            // A linear actuator's rod pin, chosen at four and five positions, or
            let Some(((a, b), axis)) = rest
                .split_once('.')
                .and_then(|(pair, axis)| Some((pair.split_once('_')?, axis)))
            else {
                return false;
            };
            // A prescribed track's rod pin at any number of positions.
            let chosen = p.ground_track_block().is_some_and(|(j, _)| {
                !Actuator::strokes_known_first(j.is_input, p.precision_positions)
            });
            return chosen
                && matches!(axis, "x" | "y")
                && [a, b].iter().all(|id| parse_id(id).is_some_and(is_link));
        }
        if let Some(rest) = name.strip_prefix("theta") {
            let Some((id, j)) = rest.split_once('@') else {
                return false;
            };
            return parse_id(id).is_some_and(is_link)
                && parse_id(j).is_some_and(|j| j >= 1 && j < p.precision_positions as u64);
        }
        false
    };
    for (name, _) in &p.sizing.variable_bounds {
        if !valid(name) {
            return Err(ctx
                .err_at(
                    &format!("sizing.bounds.{name}"),
                    ErrorKind::InvalidValue,
                    format!(
                        "no design variable can be named {name:?}: variables are P<link>.x, \
                         P<link>.y, theta<link>@<position>, (with sliders) gamma<link> and (with a linear \
                         actuator) stroke<block>@<position> at three positions or its rod's pin \
                         J<link>_<link>.x, J<link>_<link>.y at four and five, with <link> a non-ground body or a synthesised link ({first_new} to {}) and <position> from 1 to {}",
                        last_new.saturating_sub(1).max(first_new),
                        p.precision_positions - 1
                    ),
                )
                .with_help("`linksyn decompose` prints the variables of every alternative"));
        }
    }
    Ok(())
}

/// The optimiser's work must be finite and fit the machine: refused with the estimate, like
/// an oversized topology search.
fn work_budget(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let s = &p.sizing;
    if s.individuals_per_variable > MAX_INDIVIDUALS_PER_VARIABLE {
        return Err(ctx
            .err_at(
                "sizing.individuals_per_variable",
                ErrorKind::TooLarge,
                format!(
                    "{} individuals per variable: a population of {} or more for an eight-variable \
                     alternative; at most {MAX_INDIVIDUALS_PER_VARIABLE} are accepted",
                    s.individuals_per_variable,
                    s.individuals_per_variable.saturating_mul(8)
                ),
            )
            .with_help("the paper uses 10"));
    }
    let per_variable = (s.individuals_per_variable as u64)
        .saturating_mul((s.generations as u64).saturating_add(1));
    if per_variable > MAX_EVALUATIONS_PER_VARIABLE {
        return Err(ctx
            .err_at(
                "sizing.generations",
                ErrorKind::TooLarge,
                format!(
                    "{} individuals per variable × {} generations is {per_variable} evaluations per \
                     design variable (an eight-variable alternative: {}); at most \
                     {MAX_EVALUATIONS_PER_VARIABLE} are accepted, so that a run ends",
                    s.individuals_per_variable,
                    s.generations,
                    per_variable.saturating_mul(8)
                ),
            )
            .with_help(format!(
                "at most {} generations with {} individuals per variable (the paper: 120 with 10)",
                MAX_EVALUATIONS_PER_VARIABLE / s.individuals_per_variable.max(1) as u64 - 1,
                s.individuals_per_variable
            )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::turn_distance;
    use std::f64::consts::PI;

    #[test]
    fn turn_distance_is_modulo_a_turn() {
        assert!(turn_distance(0.0, 2.0 * PI) < 1e-12);
        assert!((turn_distance(0.1, -0.1) - 0.2).abs() < 1e-12);
        assert!((turn_distance(PI - 0.1, -PI + 0.1) - 0.2).abs() < 1e-12);
        assert!((turn_distance(0.0, PI) - PI).abs() < 1e-12);
    }
}
