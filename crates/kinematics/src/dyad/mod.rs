//! Dyad modules: the two-link SOC `W` (start node A → joint C), `Z` (C → end node B).
//!
//! Standard form (Erdman & Sandor), for positions `j = 1..n-1`:
//!
//! ```text
//! W (e^{iβ_j} − 1) + Z (e^{iα_j} − 1) = δ_j,    δ_j = δ_B^j − δ_A^j        (D)
//! ```
//!
//! `α_j` are the rotations of `Z` (the guided body, known), `β_j` those of `W` (chosen or
//! unknown). The start node at position 0 is `A_0 = B_0 − W − Z` (the ground pivot `G` when
//! A is fixed) and the circle point is `C_0 = B_0 − Z`.
//!
//! | module | positions | known | unknown | multiplicity |
//! |---|---|---|---|---|
//! | [`dyad3_chosen`] | 3 | `α`, `β` | `W`, `Z` | 1 (linear) |
//! | [`dyad3_pivot`] | 3 | `α`, `A_0` | `β`, `W`, `Z` | 2 roots, one trivial |
//! | [`dyad3_circle_point`] | 3 | `α`, `C_0` | `β`, `W`, `G` | 1 (circumcentre) |
//! | [`dyad4`] | 4 | `α`, `β_1` | `β_2`, `β_3`, `W`, `Z` | 2 branches |
//! | [`dyad5`] | 5 | `α` | `β`, `W`, `Z` | ≤ 4 Burmester pairs |

mod five;
mod four;
mod three;

pub use five::dyad5;
pub use four::dyad4;
pub use three::{dyad3_chosen, dyad3_circle_point, dyad3_pivot};

use crate::complex::{Complex, angle_dist, is_finite, wrap};
use crate::error::{ModuleError, RejectedRoot, Rejection, Tolerance};
use crate::finite::AllFinite;
use crate::finite::representable;
use crate::linear::solve_checked;

/// Prescribed motion of the dyad's end node B (and of the body carrying link `Z`) relative to
/// the start node A, over `n` positions.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    /// `B_0`, the end node (guided point) at position 0.
    pub p0: Complex,
    /// `delta[j-1] = δ_B^j − δ_A^j` for `j = 1..n-1` (just `P_j − P_0` when A is fixed).
    pub delta: Vec<Complex>,
    /// `alpha[j-1]`: rotation (radians) of the body carrying `Z` from position 0 to `j`.
    pub alpha: Vec<f64>,
}

impl Motion {
    /// Motion from absolute poses: points `P_j` and body angles `φ_j` (radians) for all
    /// positions `j = 0..n-1`; `δ_j = P_j − P_0`, `α_j = φ_j − φ_0`.
    pub fn from_poses(points: &[Complex], angles: &[f64]) -> Result<Self, ModuleError> {
        if points.len() != angles.len() || points.is_empty() {
            return Err(ModuleError::InvalidInput(
                "need as many angles as points, at least one".into(),
            ));
        }
        let m = Self {
            p0: points[0],
            delta: points[1..].iter().map(|p| p - points[0]).collect(),
            alpha: angles[1..].iter().map(|a| a - angles[0]).collect(),
        };
        m.check(points.len())?;
        Ok(m)
    }

    /// Number of positions `n` (including the reference position 0).
    pub fn positions(&self) -> usize {
        self.delta.len() + 1
    }

    /// Validates lengths (`n` positions) and finiteness.
    pub(crate) fn check(&self, n: usize) -> Result<(), ModuleError> {
        if self.delta.len() != self.alpha.len() {
            return Err(ModuleError::InvalidInput(
                "delta and alpha must have the same length".into(),
            ));
        }
        if self.positions() != n {
            return Err(ModuleError::InvalidInput(format!(
                "this module needs {n} positions, got {}",
                self.positions()
            )));
        }
        if !is_finite(self.p0)
            || self.delta.iter().any(|z| !is_finite(*z))
            || self.alpha.iter().any(|a| !a.is_finite())
        {
            return Err(ModuleError::InvalidInput("non-finite motion data".into()));
        }
        Ok(())
    }
}

/// A synthesised dyad.
#[derive(Debug, Clone, PartialEq)]
pub struct Dyad {
    /// Link from the start node A to the circle point C, at position 0.
    pub w: Complex,
    /// Link from C to the end node B, at position 0.
    pub z: Complex,
    /// Rotations of `W` for `j = 1..n-1`, wrapped to `(−π, π]`.
    pub beta: Vec<f64>,
    /// Rotations of `Z` for `j = 1..n-1` (the motion's `alpha`).
    pub alpha: Vec<f64>,
    /// `A_0 = B_0 − W − Z`: the ground pivot when A is fixed.
    pub pivot: Complex,
    /// `C_0 = B_0 − Z`: the circle (moving) point at position 0.
    pub circle_point: Complex,
}

/// Classifies a root `β` of a compatibility equation as trivial (`β = α`), zero (`β = 0`)
/// or regular.
pub(crate) fn classify(beta: &[f64], alpha: &[f64], tol: &Tolerance) -> Option<Rejection> {
    if beta
        .iter()
        .zip(alpha)
        .all(|(b, a)| angle_dist(*b, *a) <= tol.angle)
    {
        Some(Rejection::Trivial)
    } else if beta.iter().all(|b| angle_dist(*b, 0.0) <= tol.angle) {
        Some(Rejection::ZeroRotation)
    } else {
        None
    }
}

/// Solves (D) (plus the closure when `a0` is known) for `W`, `Z` once every `β` is known,
/// in the least-squares sense (the system is consistent at a root), and checks it.
pub(crate) fn solve_links(
    motion: &Motion,
    beta: &[f64],
    a0: Option<Complex>,
    tol: &Tolerance,
) -> Result<Dyad, ModuleError> {
    let rot = [beta, &motion.alpha[..]];
    let closure = a0.map(|a| motion.p0 - a);
    let x = solve_checked(&rot, &motion.delta, closure, tol)?;
    let (w, z) = (x[0], x[1]);
    representable(Dyad {
        w,
        z,
        beta: beta.iter().map(|b| wrap(*b)).collect(),
        alpha: motion.alpha.clone(),
        pivot: motion.p0 - w - z,
        circle_point: motion.p0 - z,
    })
}

/// Turns one root into a solution or a rejection.
///
/// A root whose dyad would not be representable (finite data so large that a pivot or a
/// link overflows) is not a rejection but an error of the whole module: `Err(InvalidInput)`.
pub(crate) fn resolve_root(
    motion: &Motion,
    beta: Vec<f64>,
    a0: Option<Complex>,
    tol: &Tolerance,
    solutions: &mut Vec<Dyad>,
    rejected: &mut Vec<RejectedRoot>,
) -> Result<(), ModuleError> {
    let reason = classify(&beta, &motion.alpha, tol);
    let reason = match reason {
        Some(r) => r,
        None => match solve_links(motion, &beta, a0, tol) {
            Ok(d) => {
                solutions.push(d);
                return Ok(());
            }
            Err(e @ ModuleError::InvalidInput(_)) => return Err(e),
            Err(_) => Rejection::Singular,
        },
    };
    rejected.push(RejectedRoot {
        rotations: representable(beta.iter().map(|b| wrap(*b)).collect())?,
        reason,
    });
    Ok(())
}

/// Every number of it, for [`crate::finite::representable`].
impl AllFinite for Dyad {
    fn all_finite(&self) -> bool {
        [self.w, self.z, self.pivot, self.circle_point].all_finite()
            && self.beta.all_finite()
            && self.alpha.all_finite()
    }
}
