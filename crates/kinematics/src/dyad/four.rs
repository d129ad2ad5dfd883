//! Four-position dyad: for a chosen `β_1` the compatibility linkage gives two branches.

use super::{Dyad, Motion, resolve_root};
use crate::compat;
use crate::complex::{Complex, cis, cis_m1};
use crate::error::{ModuleError, Outcome, Tolerance};
use crate::finite::{AllFinite, not_representable, representable};

/// Coefficients `Δ_1..Δ_3` of the four-position compatibility equation
/// `Σ_j Δ_j (e^{iβ_j} − 1) = 0` (the vanishing determinant of `[b | a | δ]`, expanded along
/// the `W` column): `Δ_1 = a_2δ_3 − a_3δ_2`, `Δ_2 = a_3δ_1 − a_1δ_3`, `Δ_3 = a_1δ_2 − a_2δ_1`.
pub(crate) fn deltas(alpha: [f64; 3], delta: [Complex; 3]) -> [Complex; 3] {
    let a = alpha.map(cis_m1);
    let d = delta;
    [
        a[1] * d[2] - a[2] * d[1],
        a[2] * d[0] - a[0] * d[2],
        a[0] * d[1] - a[1] * d[0],
    ]
}

/// Both branches `(β_2, β_3)` of the compatibility equation for a chosen `β_1`:
/// `Δ_2 e^{iβ_2} + Δ_3 e^{iβ_3} = Δ_1 + Δ_2 + Δ_3 − Δ_1 e^{iβ_1}`.
pub(crate) fn branches(
    dl: &[Complex; 3],
    beta1: f64,
    tol: &Tolerance,
) -> Result<Option<[(f64, f64); 2]>, ModuleError> {
    let rhs = dl[0] + dl[1] + dl[2] - dl[0] * cis(beta1);
    compat::branches(dl[1], dl[2], rhs, tol)
}

/// Dyad, four positions, `β_1` chosen: both branches `(β_2, β_3)` of the compatibility
/// equation with their `W`, `Z`, pivot `G = P_0 − W − Z` and circle point `C_0 = P_0 − Z`.
///
/// The trivial root (`β = α`, only a root when `β_1 = α_1`) and the zero root (`β = 0`, only
/// when `β_1 = 0`) are rejected.
///
/// # Arguments
/// * `motion` — four positions of the end node and rotations `α` of `Z`.
/// * `beta1` — the chosen rotation of `W` from position 0 to 1 (radians).
///
/// # Returns
/// One or two dyads (two branches; one at tangency) or `Err(NoRealSolution | TrivialRoot |
/// Singular)`; `Err(InvalidInput)` for non-finite data or data so large that the result
/// would overflow. A branch at which a position is still for both links (its equation is
/// rounding noise) is decided by the rank test relative to the whole system (see
/// [`Tolerance`]), never by that noise rescaled into an equation.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Motion, Tolerance, cis, dyad4};
/// let (g, w, z) = (Complex::new(1.0, -1.0), Complex::new(1.0, 0.4), Complex::new(0.2, 2.0));
/// let beta = [0.4, 1.0, 1.7];
/// let alpha = vec![-0.1, -0.25, -0.2];
/// let p0 = g + w + z;
/// let delta = (0..3).map(|j| g + w * cis(beta[j]) + z * cis(alpha[j]) - p0).collect();
/// let m = Motion { p0, delta, alpha };
/// let out = dyad4(&m, beta[0], &Tolerance::default()).unwrap();
/// assert!(out.solutions.iter().any(|d| (d.pivot - g).norm() < 1e-9));
/// ```
pub fn dyad4(motion: &Motion, beta1: f64, tol: &Tolerance) -> Result<Outcome<Dyad>, ModuleError> {
    motion.check(4)?;
    if !beta1.is_finite() {
        return Err(ModuleError::InvalidInput("non-finite beta1".into()));
    }
    let alpha = [motion.alpha[0], motion.alpha[1], motion.alpha[2]];
    let delta = [motion.delta[0], motion.delta[1], motion.delta[2]];
    let dl = deltas(alpha, delta);
    if !dl.all_finite() {
        return Err(not_representable());
    }
    let roots = match branches(&dl, beta1, tol)? {
        None => return Err(ModuleError::NoRealSolution),
        Some([p, q]) if p == q => vec![p],
        Some([p, q]) => vec![p, q],
    };
    let mut solutions = Vec::new();
    let mut rejected = Vec::new();
    for (b2, b3) in roots {
        resolve_root(
            motion,
            vec![beta1, b2, b3],
            None,
            tol,
            &mut solutions,
            &mut rejected,
        )?;
    }
    representable(
        Outcome {
            solutions,
            rejected,
        }
        .into_result()?,
    )
}
