//! The general linear SOC solver: every rotation known or chosen.
//!
//! A single open chain of links `Z_1..Z_k` from node A to node B satisfies, for every
//! position `j = 1..n-1`, the loop equation
//!
//! ```text
//! Σ_k Z_k (e^{iθ_k^j} − 1) = δ_B^j − δ_A^j                      (loop)
//! ```
//!
//! and, when both `A_0` and `B_0` are known, the closure `Σ_k Z_k = B_0 − A_0`. With the
//! rotations known this is the linear system `C Z = D` of Eq. (11) of Pucheta & Cardona;
//! it has a unique solution when it is square and regular.

use crate::complex::{Complex, angle_dist, cis_m1, is_finite};
use crate::error::{ModuleError, Tolerance};
use crate::linalg;

/// Builds the rows of `C` and `D` of Eq. (11) for a SOC.
///
/// `rotations[k][j-1]` is `θ_k^j`; `rhs[j-1]` is `δ_B^j − δ_A^j`.
pub(crate) fn system<R: AsRef<[f64]>>(
    rotations: &[R],
    rhs: &[Complex],
    closure: Option<Complex>,
) -> Result<(Vec<Vec<Complex>>, Vec<Complex>), ModuleError> {
    if rotations.is_empty() {
        return Err(ModuleError::InvalidInput(
            "a SOC needs at least one link".into(),
        ));
    }
    for (k, r) in rotations.iter().enumerate() {
        let r = r.as_ref();
        if r.len() != rhs.len() {
            return Err(ModuleError::InvalidInput(format!(
                "link {k} has {} rotations but there are {} displacements",
                r.len(),
                rhs.len()
            )));
        }
        if r.iter().any(|t| !t.is_finite()) {
            return Err(ModuleError::InvalidInput(format!(
                "link {k} has a non-finite rotation"
            )));
        }
    }
    if rhs.iter().chain(closure.iter()).any(|z| !is_finite(*z)) {
        return Err(ModuleError::InvalidInput(
            "non-finite displacement or closure".into(),
        ));
    }
    let mut a: Vec<Vec<Complex>> = (0..rhs.len())
        .map(|j| rotations.iter().map(|r| cis_m1(r.as_ref()[j])).collect())
        .collect();
    let mut b = rhs.to_vec();
    if let Some(c) = closure {
        a.push(vec![Complex::new(1.0, 0.0); rotations.len()]);
        b.push(c);
    }
    Ok((a, b))
}

/// The coefficient matrix of [`system`] with every coefficient of a *still* rotation (within
/// `tol.angle` of a whole number of turns, the crate's "zero rotation") set to exactly
/// zero. It is what the rank decision looks at: a link that does not move in any position,
/// or a position at which no link moves, is singular by the tolerance policy instead of
/// being resolved from coefficients of the size of rounding (`e^{i2π} − 1 ≈ 2.4e-16`) or
/// of `1e-12` rad. The solution itself is computed from the exact coefficients.
pub(crate) fn still_pattern<R: AsRef<[f64]>>(
    a: &[Vec<Complex>],
    rotations: &[R],
    tol: &Tolerance,
) -> Vec<Vec<Complex>> {
    let mut still = a.to_vec();
    for (j, row) in still.iter_mut().enumerate().take(rotation_rows(rotations)) {
        for (c, r) in row.iter_mut().zip(rotations) {
            if angle_dist(r.as_ref()[j], 0.0) <= tol.angle {
                *c = Complex::new(0.0, 0.0);
            }
        }
    }
    still
}

/// The number of rotation rows of [`system`] (one per displacement; the closure row, if
/// any, follows them).
fn rotation_rows<R: AsRef<[f64]>>(rotations: &[R]) -> usize {
    rotations.first().map_or(0, |r| r.as_ref().len())
}

/// [`system`] solved for the links: the rank decided on [`still_pattern`], the solution of
/// the exact coefficients, then the residual check.
pub(crate) fn solve_checked<R: AsRef<[f64]>>(
    rotations: &[R],
    rhs: &[Complex],
    closure: Option<Complex>,
    tol: &Tolerance,
) -> Result<Vec<Complex>, ModuleError> {
    let (a, b) = system(rotations, rhs, closure)?;
    solve_system(&a, &b, rotations, tol)
}

/// [`solve_checked`] of the system `(a, b)` that [`system`] built from `rotations`.
fn solve_system<R: AsRef<[f64]>>(
    a: &[Vec<Complex>],
    b: &[Complex],
    rotations: &[R],
    tol: &Tolerance,
) -> Result<Vec<Complex>, ModuleError> {
    linalg::check_rank(&still_pattern(a, rotations, tol), tol)?;
    let z = linalg::solve(a, b, tol)?;
    if residual_of(a, b, &z) <= tol.residual {
        Ok(z)
    } else {
        Err(ModuleError::Singular(
            "ill-conditioned: solution fails the loop equations",
        ))
    }
}

/// Solves the linear SOC standard form for the link vectors.
///
/// The system must be square: `rhs.len()` (+1 with a closure) equations for
/// `rotations.len()` links. Dyad, three positions, both rotations chosen: two links and two
/// displacements, no closure. Triad, three positions, both ends known: three links, two
/// displacements and the closure.
///
/// # Arguments
/// * `rotations` — one entry per link; `rotations[k][j-1]` is the rotation `θ_k^j` (radians)
///   of link `k` from position 0 to position `j`, for `j = 1..n-1`.
/// * `rhs` — `rhs[j-1] = δ_B^j − δ_A^j`, displacement of the end node minus that of the start
///   node from position 0 to position `j`.
/// * `closure` — `Some(B_0 − A_0)` when both end positions at position 0 are known.
/// * `tol` — the tolerance policy (see [`Tolerance`]).
///
/// # Returns
/// The link vectors `Z_k` at position 0, in the order of `rotations`.
/// `Err(InvalidInput)` for a non-square or malformed system (or data so large that the
/// links would overflow), `Err(Singular)` when it is rank deficient (e.g. two links with
/// identical rotations, a link that never rotates). A rotation within `tol.angle` of a
/// whole number of turns counts as no rotation in the rank decision, so a link turning by
/// `2π` or by `1e-12` rad in every position is as singular as one turning by exactly `0`.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Tolerance, cis, solve_soc};
/// let (w, z) = (Complex::new(1.0, 0.5), Complex::new(-0.3, 2.0));
/// let beta = [0.4, 0.9];
/// let alpha = [-0.1, -0.3];
/// let rhs: Vec<Complex> = (0..2)
///     .map(|j| w * (cis(beta[j]) - 1.0) + z * (cis(alpha[j]) - 1.0))
///     .collect();
/// let links = solve_soc(&[beta, alpha], &rhs, None, &Tolerance::default()).unwrap();
/// assert!((links[0] - w).norm() < 1e-12 && (links[1] - z).norm() < 1e-12);
/// ```
pub fn solve_soc<R: AsRef<[f64]>>(
    rotations: &[R],
    rhs: &[Complex],
    closure: Option<Complex>,
    tol: &Tolerance,
) -> Result<Vec<Complex>, ModuleError> {
    let (a, b) = system(rotations, rhs, closure)?;
    if a.len() != rotations.len() {
        return Err(ModuleError::InvalidInput(format!(
            "system is not square: {} complex equations for {} links",
            a.len(),
            rotations.len()
        )));
    }
    solve_system(&a, &b, rotations, tol)
}

/// Largest relative residual of the loop (and closure) equations for the links `z`.
///
/// Each equation's residual `|Σ Z_k c_k − d|` is divided by `Σ |Z_k||c_k| + |d|` (1 when
/// that is zero), so the value is a unit-free measure of how well the equations hold.
pub fn soc_residual<R: AsRef<[f64]>>(
    z: &[Complex],
    rotations: &[R],
    rhs: &[Complex],
    closure: Option<Complex>,
) -> f64 {
    let Ok((a, b)) = system(rotations, rhs, closure) else {
        return f64::INFINITY;
    };
    if z.len() != rotations.len() {
        return f64::INFINITY;
    }
    residual_of(&a, &b, z)
}

/// [`soc_residual`] of the system `(a, b)` for the links `z`.
fn residual_of(a: &[Vec<Complex>], b: &[Complex], z: &[Complex]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(row, d)| {
            let s: Complex = row.iter().zip(z).map(|(c, x)| c * x).sum();
            let scale: f64 = row
                .iter()
                .zip(z)
                .map(|(c, x)| c.norm() * x.norm())
                .sum::<f64>()
                + d.norm();
            (s - d).norm() / if scale > 0.0 { scale } else { 1.0 }
        })
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::complex::cis;

    #[test]
    fn triad_with_closure() {
        let z = [
            Complex::new(1.0, 0.2),
            Complex::new(0.5, 1.5),
            Complex::new(-0.7, 0.4),
        ];
        let rot = [[0.3, 0.7], [-0.2, 0.1], [0.9, 1.4]];
        let rhs: Vec<Complex> = (0..2)
            .map(|j| (0..3).map(|k| z[k] * (cis(rot[k][j]) - 1.0)).sum())
            .collect();
        let closure = z.iter().sum();
        let s = solve_soc(&rot, &rhs, Some(closure), &Tolerance::default()).unwrap();
        for k in 0..3 {
            assert!((s[k] - z[k]).norm() < 1e-12);
        }
    }

    #[test]
    fn errors() {
        let tol = Tolerance::default();
        let rhs = [Complex::new(1.0, 0.0), Complex::new(0.0, 1.0)];
        assert!(matches!(
            solve_soc(&[[0.1, 0.2]], &rhs, None, &tol),
            Err(ModuleError::InvalidInput(_))
        ));
        assert!(matches!(
            solve_soc(&[[0.1, 0.2], [0.1, 0.2]], &rhs, None, &tol),
            Err(ModuleError::Singular(_))
        ));
        assert!(matches!(
            solve_soc(&[[0.0, 0.0], [0.1, 0.2]], &rhs, None, &tol),
            Err(ModuleError::Singular(_))
        ));
        assert!(matches!(
            solve_soc(&[[f64::NAN, 0.0], [0.1, 0.2]], &rhs, None, &tol),
            Err(ModuleError::InvalidInput(_))
        ));
    }
}
