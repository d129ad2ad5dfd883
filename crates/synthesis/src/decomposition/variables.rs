//! The design variables of a decomposition (step D2): coordinates of new pivots and
//! missing motion constraints (chosen rotations), with default bounds from the problem.
//!
//! Default bounds, where the paper leaves them to the user ("user intervention is required
//! … to define the bounds of the coordinates for the location of new pivots"):
//! * a new pivot's coordinates: the bounding box of the allowed space when there is one
//!   (pivots outside it would violate the space constraint anyway), else the bounding box
//!   of the problem's nodes grown by C_H/2 on every side; for a floating prescribed joint
//!   (`float_radius = r`), the square of half-width r about its location, the smallest box
//!   holding its disc (the disc itself is enforced by q_A);
//! * a chosen rotation at a precision position: [−180°, 180°] relative to the reference
//!   position, the whole circle once;
//! * a linear actuator's rod pin on the link it pushes (four and five positions, `P.x`,
//!   `P.y` of its node): the pivot box, as a new pivot's (the pin at the reference lies
//!   among the pivots it is built with);
//! * a slider's guide direction (`gamma<block>`, three positions; `gamma<guide link>` for
//!   the inverted slider-crank's guide on a link pinned to a new ground pivot): [−90°, 90°],
//!   every line once.
//!
//! All are overridable in the problem's `[sizing]` table: `pivot_box`, `rotation_bounds_deg`
//! and, per variable by name, `[sizing.bounds]` (`"P5.x" = [20.0, 21.0]`).

use std::f64::consts::FRAC_PI_2;

use crate::actuator::Actuator;
use crate::decomposition::{Decomposition, Module};
use crate::problem::Problem;

/// What a variable stands for.
#[derive(Clone, Debug, PartialEq)]
pub enum VariableKind {
    /// x coordinate of a new ground pivot (node name).
    PivotX(String),
    /// y coordinate of a new ground pivot (node name).
    PivotY(String),
    /// Rotation of a link (id) at a precision position (1-based), radians.
    Rotation {
        /// Link id.
        link: u32,
        /// Precision position (1 … n − 1).
        position: usize,
    },
    /// Direction of a slider's ground guide at position 0 (block link id), or of the guide
    /// of the inverted slider-crank's link pinned to a new ground pivot (that guide link's
    /// id), radians in [−90°, 90°] (a line's direction is defined modulo 180°): of a slider
    /// the synthesis adds, or of a linear actuator whose `direction_deg` is not given.
    Guide(u32),
    /// x coordinate at the reference position of a moving pin the module chooses (node
    /// name): a linear actuator's rod pin on the link it pushes, four and five positions.
    PinX(String),
    /// y coordinate of that pin (node name).
    PinY(String),
    /// A linear actuator's stroke: its block's travel along the guide from position 0 to a
    /// precision position (problem units), three positions.
    Stroke {
        /// The block's body id.
        block: u32,
        /// Precision position (1 … n − 1).
        position: usize,
    },
}

/// A design variable with its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Readable name: `P5.x`, `theta7@1`.
    pub name: String,
    /// Meaning.
    pub kind: VariableKind,
    /// Index of the SOC (in solving order) that uses it.
    pub soc: usize,
    /// Lower bound (problem units or radians).
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
}

/// Bounds of new pivots: `(xmin, ymin, xmax, ymax)`, the problem's `pivot_box` or the
/// default.
pub fn pivot_box(problem: &Problem) -> (f64, f64, f64, f64) {
    if let Some([lo, hi]) = problem.sizing.pivot_box {
        return (lo[0], lo[1], hi[0], hi[1]);
    }
    let pts: Vec<[f64; 2]> = match &problem.allowed_space {
        Some(poly) => poly.clone(),
        None => problem.defined_nodes(),
    };
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in &pts {
        x0 = x0.min(p[0]);
        y0 = y0.min(p[1]);
        x1 = x1.max(p[0]);
        y1 = y1.max(p[1]);
    }
    if problem.allowed_space.is_none() {
        let g = problem.characteristic_length() / 2.0;
        (x0, y0, x1, y1) = (x0 - g, y0 - g, x1 + g, y1 + g);
    }
    (x0, y0, x1, y1)
}

/// The box of a floating prescribed joint named `node`: its disc's bounding square.
fn floating_box(problem: &Problem, node: &str) -> Option<(f64, f64, f64, f64)> {
    let d = problem
        .joints
        .iter()
        .find(|j| j.name == node)?
        .float_disc()?;
    let ([x, y], r) = (d.centre, d.radius);
    Some((x - r, y - r, x + r, y + r))
}

/// A linear actuator's variables, for the SOC `soc` that takes its pin: its guide's
/// direction unless prescribed, then (three positions) its strokes at positions 1 … n − 1
/// unless prescribed; at four and five the strokes are found (`catalogue::actuators`).
fn actuator_variables(problem: &Problem, soc: usize) -> Vec<Variable> {
    let Some((joint, block)) = problem.ground_track_block() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    if joint.direction.is_none() {
        out.push(Variable {
            name: format!("gamma{block}"),
            kind: VariableKind::Guide(block),
            soc,
            lower: -FRAC_PI_2,
            upper: FRAC_PI_2,
        });
    }
    if !Actuator::strokes_known_first(joint.is_input, problem.precision_positions)
        || joint.strokes.is_some()
    {
        return out;
    }
    let (x0, y0, x1, y1) = pivot_box(problem);
    let reach = (x1 - x0).hypot(y1 - y0);
    out.extend((1..problem.precision_positions).map(|position| Variable {
        name: format!("stroke{block}@{position}"),
        kind: VariableKind::Stroke { block, position },
        soc,
        lower: -reach,
        upper: reach,
    }));
    out
}

/// A chosen point's two variables `<node>.x` and `<node>.y` for SOC `soc`, bounded by the box
/// `(x0, y0, x1, y1)`, of the kinds `x` and `y` (a new pivot's or a moving pin's).
fn point_variables(
    node: &str,
    soc: usize,
    (x0, y0, x1, y1): (f64, f64, f64, f64),
    x: fn(String) -> VariableKind,
    y: fn(String) -> VariableKind,
) -> [Variable; 2] {
    [
        Variable {
            name: format!("{node}.x"),
            kind: x(node.to_string()),
            soc,
            lower: x0,
            upper: x1,
        },
        Variable {
            name: format!("{node}.y"),
            kind: y(node.to_string()),
            soc,
            lower: y0,
            upper: y1,
        },
    ]
}

/// The variables of a decomposition, SOC by SOC, in solving order.
pub fn variables_of(problem: &Problem, d: &Decomposition) -> Vec<Variable> {
    let (x0, y0, x1, y1) = pivot_box(problem);
    let [r0, r1] = problem.sizing.rotation_bounds;
    let mut out = Vec::new();
    for (si, s) in d.socs.iter().enumerate() {
        if d.actuator_soc == Some(si) {
            out.extend(actuator_variables(problem, si));
        }
        if s.choice.chosen_pivot {
            let p = s.node_names.last().expect("a SOC has nodes").clone();
            let area = floating_box(problem, &p).unwrap_or((x0, y0, x1, y1));
            out.extend(point_variables(
                &p,
                si,
                area,
                VariableKind::PivotX,
                VariableKind::PivotY,
            ));
        }
        if s.choice.chosen_pin {
            let p = s.node_names[1].clone();
            out.extend(point_variables(
                &p,
                si,
                (x0, y0, x1, y1),
                VariableKind::PinX,
                VariableKind::PinY,
            ));
        }
        if matches!(
            s.choice.module,
            Module::SliderChosenGuide | Module::GuidePivotChosenGuide
        ) {
            let block = *s.links.last().expect("a slider SOC has its block or guide");
            out.push(Variable {
                name: format!("gamma{block}"),
                kind: VariableKind::Guide(block),
                soc: si,
                lower: -FRAC_PI_2,
                upper: FRAC_PI_2,
            });
            continue;
        }
        for &k in &s.choice.chosen_rotations {
            let link = s.links[k];
            for j in s.chosen_positions_of(k) {
                out.push(Variable {
                    name: format!("theta{link}@{j}"),
                    kind: VariableKind::Rotation { link, position: j },
                    soc: si,
                    lower: r0,
                    upper: r1,
                });
            }
        }
    }
    // Bounds given by name in the problem file win.
    for v in &mut out {
        if let Some((_, [lo, hi])) = problem
            .sizing
            .variable_bounds
            .iter()
            .find(|(n, _)| *n == v.name)
        {
            (v.lower, v.upper) = (*lo, *hi);
        }
    }
    out
}
