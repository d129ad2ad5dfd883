//! Triad, three positions, both end nodes known, one link's rotations unknown.
//!
//! Three links `Z_1, Z_2, Z_3` from A to B; two loop equations plus the closure
//! `Z_1 + Z_2 + Z_3 = B_0 − A_0` make a square 3 × 3 linear system once the unknown link's
//! two rotations are chosen (they become free parameters of the sizing stage), so the
//! solution is unique (multiplicity 1 in the paper's Fig. 6(c) triads).

use crate::complex::{Complex, is_finite, wrap};
use crate::error::{ModuleError, Tolerance};
use crate::finite::AllFinite;
use crate::finite::{not_representable, representable};
use crate::linear::solve_soc;

/// A synthesised triad.
#[derive(Debug, Clone, PartialEq)]
pub struct Triad {
    /// Link vectors at position 0, from A to B.
    pub links: [Complex; 3],
    /// Rotations of each link for positions 1 and 2 (the chosen ones filled in).
    pub rotations: [[f64; 2]; 3],
    /// The two intermediate joints at position 0: `A_0 + Z_1` and `A_0 + Z_1 + Z_2`.
    pub joints: [Complex; 2],
}

/// Triad, three positions, both ends known, exactly one link's rotations unknown and chosen.
///
/// # Arguments
/// * `a0`, `b0` — start and end nodes at position 0.
/// * `delta` — `δ_B^j − δ_A^j` for `j = 1, 2`.
/// * `known` — rotations of each link for `j = 1, 2`; exactly one entry is `None`.
/// * `chosen` — the rotations given to the `None` link.
///
/// # Returns
/// The unique triad, `Err(InvalidInput)` unless exactly one link is unknown,
/// `Err(Singular)` when the system is singular (e.g. two links with equal rotations),
/// `Err(InvalidInput)` also for non-finite data or data so large that a result (the
/// closure `B_0 − A_0`, a joint `A_0 + Z_1 + Z_2`) would overflow.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Tolerance, cis, triad3};
/// let z = [Complex::new(1.0, 0.2), Complex::new(0.4, 1.3), Complex::new(-0.6, 0.5)];
/// let rot = [[0.3, 0.7], [-0.2, 0.1], [0.9, 1.4]];
/// let a0 = Complex::new(0.0, 0.0);
/// let b0 = a0 + z[0] + z[1] + z[2];
/// let delta = [0, 1].map(|j| (0..3).map(|k| z[k] * (cis(rot[k][j]) - 1.0)).sum());
/// let t = triad3(a0, b0, delta, [Some(rot[0]), None, Some(rot[2])], rot[1],
///     &Tolerance::default()).unwrap();
/// assert!((t.links[1] - z[1]).norm() < 1e-12);
/// ```
pub fn triad3(
    a0: Complex,
    b0: Complex,
    delta: [Complex; 2],
    known: [Option<[f64; 2]>; 3],
    chosen: [f64; 2],
    tol: &Tolerance,
) -> Result<Triad, ModuleError> {
    if known.iter().filter(|k| k.is_none()).count() != 1 {
        return Err(ModuleError::InvalidInput(
            "triad3 needs exactly one link with unknown rotations".into(),
        ));
    }
    if !is_finite(a0) || !is_finite(b0) {
        return Err(ModuleError::InvalidInput("non-finite end node".into()));
    }
    let rotations = known.map(|k| k.unwrap_or(chosen));
    let closure = b0 - a0;
    if rotations.iter().flatten().all(|r| r.is_finite())
        && delta.iter().all(|d| is_finite(*d))
        && !is_finite(closure)
    {
        return Err(not_representable());
    }
    let x = solve_soc(&rotations, &delta, Some(closure), tol)?;
    let links = [x[0], x[1], x[2]];
    representable(Triad {
        links,
        rotations: rotations.map(|r| r.map(wrap)),
        joints: [a0 + links[0], a0 + links[0] + links[1]],
    })
}

/// Every number of it, for [`crate::finite::representable`].
impl AllFinite for Triad {
    fn all_finite(&self) -> bool {
        self.links.all_finite() && self.joints.all_finite() && self.rotations.all_finite()
    }
}
