//! Errors, outcomes and the tolerance policy shared by every module.
//!
//! Every solver returns *every* real solution it finds; roots of a compatibility equation that
//! do not give a linkage (the trivial root `β_j = α_j`, the zero-rotation root `β_j = 0`, or a
//! root at which the linear system for the links is singular) are kept in
//! [`Outcome::rejected`] so the caller can see them, but never reach
//! [`Outcome::solutions`]. A solver that has nothing to return reports *why* through
//! [`ModuleError`]; no solver ever returns NaN or infinity.

use thiserror::Error;

/// Why a module could not produce a solution.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModuleError {
    /// Wrong lengths, too few positions, non-finite numbers, a non-square system…, or
    /// finite inputs so large that a result would overflow `f64` (a module never returns
    /// `Ok` holding NaN or infinity; the check is `representable` in `finite.rs`).
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// The linear system for the link vectors (or a compatibility equation) is rank
    /// deficient: infinitely many or no solutions (e.g. two links with equal rotations).
    #[error("singular system: {0}")]
    Singular(&'static str),
    /// The compatibility equation only has trivial/spurious roots (`β_j = α_j` or
    /// `β_j = 0`), which do not define a linkage.
    #[error("only trivial roots (beta = alpha or beta = 0)")]
    TrivialRoot,
    /// The compatibility equation has no real root (a triangle inequality fails).
    #[error("no real solution")]
    NoRealSolution,
    /// Degenerate geometry: collinear or coincident points.
    #[error("degenerate geometry: {0}")]
    Degenerate(&'static str),
}

/// Why a root of a compatibility equation was not turned into a solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rejection {
    /// `β_j = α_j` for every position: the two link columns coincide.
    Trivial,
    /// `β_j = 0` for every position: the link does not move, its column vanishes.
    ZeroRotation,
    /// The linear system for the links is singular at this root.
    Singular,
}

/// A root of a compatibility equation that was rejected, with the rotations it had.
#[derive(Debug, Clone, PartialEq)]
pub struct RejectedRoot {
    /// Rotations of the unknown-rotation link for positions `1..n-1` (radians).
    pub rotations: Vec<f64>,
    /// Why it was rejected.
    pub reason: Rejection,
}

/// Result of a nonlinear module: all real solutions, plus the rejected roots.
///
/// When returned inside `Ok`, `solutions` is never empty.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome<T> {
    /// Every real, non-degenerate solution.
    pub solutions: Vec<T>,
    /// Roots found but rejected (trivial, zero rotation, singular).
    pub rejected: Vec<RejectedRoot>,
}

impl<T> Outcome<T> {
    /// Turns an empty outcome into the matching error: trivial roots only → `TrivialRoot`,
    /// singular roots only → `Singular`, nothing at all → `NoRealSolution`.
    pub(crate) fn into_result(self) -> Result<Self, ModuleError> {
        if !self.solutions.is_empty() {
            return Ok(self);
        }
        if self
            .rejected
            .iter()
            .any(|r| r.reason != Rejection::Singular)
        {
            Err(ModuleError::TrivialRoot)
        } else if !self.rejected.is_empty() {
            Err(ModuleError::Singular("link system singular at every root"))
        } else {
            Err(ModuleError::NoRealSolution)
        }
    }
}

/// Tolerance policy. All thresholds are *relative* so results do not depend on units.
///
/// * `singular`: a linear system `C Z = D` is declared rank deficient when a QR diagonal
///   entry `|r_kk|` falls below `singular · max_ij |c_ij|` (the largest coefficient of the
///   whole matrix) or below `singular · ‖column k‖`. Rows are not rescaled one by one (every
///   coefficient `e^{iθ} − 1` or closure `1` is already at most 2 in modulus), so a link or a
///   position that does not move (a column or row of rounding noise, e.g. `e^{i2π} − 1 ≈
///   2.4e-16`, or rotations of `1e-12` rad) is singular, not a source of an arbitrary solution.
/// * `angle`: two rotations closer than this (radians) are equal; used to recognise trivial
///   (`β = α`) and zero (`β = 0`) roots.
/// * `geometric`: points are collinear when `|cross(u, v)| ≤ geometric · |u| |v|`; coefficients
///   of a compatibility equation vanish when smaller than `geometric ·` (sum of moduli); a
///   triangle with `h² < −geometric · scale²` has no real closure (slightly negative values
///   are rounding and count as tangency, a double root).
/// * `residual`: a returned solution must satisfy its loop equations with
///   `|Σ Z_k(e^{iθ}−1) − δ| ≤ residual · (Σ|Z_k||e^{iθ}−1| + |δ|)`.
/// * `scan_samples`: number of samples of the chosen rotation over `[0, 2π)` in the
///   five-position (Burmester) scan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative rank threshold of the linear solver.
    pub singular: f64,
    /// Angle equality threshold (radians).
    pub angle: f64,
    /// Relative threshold for geometric degeneracy.
    pub geometric: f64,
    /// Relative residual a solution must meet.
    pub residual: f64,
    /// Samples of the five-position scan.
    pub scan_samples: usize,
}

impl Default for Tolerance {
    /// `singular = 1e-10`, `angle = 1e-6` rad, `geometric = 1e-10`, `residual = 1e-8`,
    /// `scan_samples = 3600`.
    fn default() -> Self {
        Self {
            singular: 1e-10,
            angle: 1e-6,
            geometric: 1e-10,
            residual: 1e-8,
            scan_samples: 3600,
        }
    }
}
