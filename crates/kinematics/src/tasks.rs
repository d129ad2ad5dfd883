//! Function generation and path generation with prescribed timing, expressed as the dyad
//! standard form with other columns known.
//!
//! * Function generation (four-bar `O2–W–Z–U–O4`): input crank `W` rotates `φ_j`, output `U`
//!   rotates `ψ_j`, coupler `Z` rotates `γ_j` (chosen). The loop `W + Z − U = O4 − O2` gives
//!   `W(e^{iφ_j} − 1) + Z(e^{iγ_j} − 1) = U(e^{iψ_j} − 1)`: a dyad whose right-hand side is the
//!   displacement of the output link's tip, with `U` chosen (it sets scale and orientation).
//! * Path generation with prescribed timing: the crank rotations `β_j` are the prescribed
//!   timing, the coupler rotations `α_j` are chosen; the right-hand side is `P_j − P_0`.

use crate::complex::{Complex, cis_m1, is_finite};
use crate::dyad::{Dyad, Motion, dyad3_chosen};
use crate::error::{ModuleError, Tolerance};
use crate::finite::{AllFinite, not_representable, representable};
use crate::linear::solve_soc;

/// A function-generating four-bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FunctionGenerator {
    /// Input crank, from `O2`.
    pub w: Complex,
    /// Coupler.
    pub z: Complex,
    /// Output link, from `O4` (as given).
    pub u: Complex,
    /// `O4 − O2 = W + Z − U`, the ground link.
    pub ground: Complex,
}

/// Function generation, three positions.
///
/// # Arguments
/// * `phi`, `psi` — input and output rotations for positions 1, 2 (radians).
/// * `gamma` — chosen coupler rotations.
/// * `u` — chosen output link vector at position 0.
///
/// # Returns
/// `W`, `Z`, `U` and the ground vector, or `Err(Singular)` (e.g. `γ = φ`, or a crank or
/// coupler that does not move), or `Err(InvalidInput)` for non-finite data or data so large
/// that a result (e.g. the ground `W + Z − U`) would overflow.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Tolerance, function_generation3};
/// // V3 of the vectors file.
/// let r = |d: f64| d.to_radians();
/// let f = function_generation3([r(5.0), r(10.0)], [r(50.0), r(100.0)], [r(-15.0), r(20.0)],
///     Complex::new(1.0, 0.0), &Tolerance::default()).unwrap();
/// assert!((f.w - Complex::new(7.462413852, 5.389801485)).norm() < 1e-8);
/// ```
pub fn function_generation3(
    phi: [f64; 2],
    psi: [f64; 2],
    gamma: [f64; 2],
    u: Complex,
    tol: &Tolerance,
) -> Result<FunctionGenerator, ModuleError> {
    if !is_finite(u) || psi.iter().any(|p| !p.is_finite()) {
        return Err(ModuleError::InvalidInput("non-finite output data".into()));
    }
    let rhs = psi.map(|p| u * cis_m1(p));
    let x = solve_soc(&[phi, gamma], &rhs, None, tol)?;
    representable(FunctionGenerator {
        w: x[0],
        z: x[1],
        u,
        ground: x[0] + x[1] - u,
    })
}

/// Path generation with prescribed timing, three positions: the crank rotations `timing`
/// are prescribed, the coupler rotations `coupler` chosen.
///
/// # Arguments
/// * `points` — the three path points `P_0, P_1, P_2`.
/// * `timing` — crank rotations for positions 1, 2.
/// * `coupler` — chosen coupler rotations for positions 1, 2.
///
/// # Returns
/// The dyad (`pivot` is the crank's ground pivot) or `Err(Singular)`; `Err(InvalidInput)`
/// for non-finite data or data so large that a result (e.g. `P_j − P_0`, the circle point
/// `P_0 − Z`) would overflow.
pub fn path_with_timing3(
    points: [Complex; 3],
    timing: [f64; 2],
    coupler: [f64; 2],
    tol: &Tolerance,
) -> Result<Dyad, ModuleError> {
    let motion = Motion {
        p0: points[0],
        delta: vec![points[1] - points[0], points[2] - points[0]],
        alpha: coupler.to_vec(),
    };
    if !points.all_finite() {
        return Err(ModuleError::InvalidInput("non-finite path point".into()));
    }
    if !motion.delta.all_finite() {
        return Err(not_representable());
    }
    representable(dyad3_chosen(&motion, timing, tol)?)
}

/// Every number of it, for [`crate::finite::representable`].
impl AllFinite for FunctionGenerator {
    fn all_finite(&self) -> bool {
        [self.w, self.z, self.u, self.ground].all_finite()
    }
}
