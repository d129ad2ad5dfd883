//! Position analysis at a prismatic joint, in closed form: where a pin at a fixed distance
//! from a known point sits on a guide line (the slider-crank's RRP dyad), and the
//! transmission angle at a slider.
//!
//! These are the slider counterparts of the RRR dyad's circle intersection and of the
//! transmission angle at a pin ([`super::transmission`], docs/transmission.md); the
//! [`super::PositionSolver`] does not use them yet (its linkages have revolute joints only).
//!
//! **The transmission angle at a slider.** The block is driven along its guide by the force
//! line of the link pinned to it (the coupler, from the block's pin to that link's other
//! joint). The angle `φ` between the guide and the force line is the pressure angle: `0` is
//! best (all the force along the motion), `90°` a dead point (the force presses the block
//! on its guide and moves nothing). linksyn reports `μ = 90° − φ`, folded to `[0, 90°]`,
//! so that, as at a pin, 90° is best and 0° a dead point: it is the four-bar's transmission
//! angle with the rocker replaced by an infinitely long one normal to the guide (for the
//! offset slider-crank of crank `r`, coupler `l`, offset `e`: `cos μ = |e − r sin θ| / l`).

use crate::complex::{Complex, cross, is_finite};
use crate::error::{ModuleError, Tolerance};

/// The two places on the guide line `g + s u` (`u` a unit vector) at distance `length` from
/// `a`, by increasing `s`: the two assembly branches of an RRP dyad whose crank pin is `a`.
/// A tangency (the coupler normal to the guide: a dead point of the block) gives the same
/// place twice.
///
/// # Returns
/// `Err(NoRealSolution)` when the guide is out of reach (farther than `length` from `a`),
/// `Err(InvalidInput)` for a non-finite or non-positive datum or a zero direction.
pub fn pin_on_guide(
    a: Complex,
    length: f64,
    g: Complex,
    u: Complex,
    tol: &Tolerance,
) -> Result<[Complex; 2], ModuleError> {
    if !(is_finite(a) && is_finite(g) && is_finite(u) && length.is_finite()) || length <= 0.0 {
        return Err(ModuleError::InvalidInput(
            "non-finite data or a non-positive length".into(),
        ));
    }
    let norm = u.norm();
    if norm == 0.0 || !norm.is_finite() {
        return Err(ModuleError::InvalidInput("zero guide direction".into()));
    }
    let u = u / norm;
    // a − g = along · u + across · (i u): the foot of the perpendicular is at s = along.
    let along = (u.conj() * (a - g)).re;
    let across = cross(u, a - g);
    let h2 = length * length - across * across;
    if h2 < -tol.geometric * length * length {
        return Err(ModuleError::NoRealSolution);
    }
    let h = h2.max(0.0).sqrt();
    Ok([g + u * (along - h), g + u * (along + h)])
}

/// The transmission angle at a slider (module docs): `force_line` is the direction of the
/// force line (from the block's pin to the other joint of the link driving it), `guide` the
/// guide's direction. Radians in `[0, π/2]`; `0` for a zero vector (no force line: treated
/// as a dead point, never as best).
pub fn slider_transmission(force_line: Complex, guide: Complex) -> f64 {
    let (f, g) = (force_line.norm(), guide.norm());
    if f == 0.0 || g == 0.0 || !(f.is_finite() && g.is_finite()) {
        return 0.0;
    }
    // |cos μ| = |sin φ| = |cross(g, f)| / (|g||f|).
    let sin_phi = (cross(guide, force_line).abs() / (f * g)).min(1.0);
    sin_phi.acos()
}

/// The direction of a guide from the positions of its slider's node: the largest
/// displacement from position 0 (the positions lie on the guide's line); `None` when the
/// node does not move (no direction is given by the positions).
pub fn guide_direction(positions: &[Complex]) -> Option<Complex> {
    let first = *positions.first()?;
    let longest = positions
        .iter()
        .map(|q| q - first)
        .fold(Complex::new(0.0, 0.0), |m, d| {
            if d.norm() > m.norm() { d } else { m }
        });
    (longest.norm() > 0.0 && is_finite(longest)).then_some(longest)
}

/// A point's positions seen from a moving body frozen at position 0: `O_0 + e^{−iθ_j}(P_j
/// − O_j)`, `O` a point of the body (`origin`, its positions) and `θ_j` the body's rotation
/// from position 0. On a moving guide the slider's node travels along a line of these
/// (its guide line at position 0); `None` (the ground) gives the positions themselves.
pub fn in_body_frame(points: &[Complex], frame: Option<(&[Complex], &[f64])>) -> Vec<Complex> {
    match frame {
        None => points.to_vec(),
        Some((origin, rotation)) => points
            .iter()
            .zip(origin)
            .zip(rotation)
            .map(|((p, o), &t)| origin[0] + crate::complex::cis(-t) * (p - o))
            .collect(),
    }
}
