//! Five-position dyad: the Burmester point pairs.
//!
//! Five positions fix `W`, `Z` up to a finite set. We follow the four-position compatibility
//! curve of positions (0,1,2,k) (paper numbering 1..5: (1,2,3,4) or (1,2,3,5)): for a chosen
//! `β_1` it gives two branches `(β_2, β_k)`. On a branch, positions 1, 2 fix the links by
//! Cramer's rule, `W = N_W / Δ`, `Z = N_Z / Δ` with
//! `Δ = b_1 a_2 − b_2 a_1`, `N_W = δ_1 a_2 − δ_2 a_1`, `N_Z = b_1 δ_2 − b_2 δ_1`
//! (`a_j = e^{iα_j} − 1`, `b_j = e^{iβ_j} − 1`), and the remaining position `m` is reached iff
//! its circle point stays on the circle, `|W + δ_m − Z a_m| = |W|`. Multiplying by `|Δ|`
//! gives the pole-free residual
//!
//! ```text
//! r(β_1) = |N_W + Δ δ_m − N_Z a_m| − |N_W|
//! ```
//!
//! whose zeros on either branch are the Burmester roots, plus the spurious roots
//! `β_1 = α_1` (trivial branch, `Δ = 0`, `N_Z = −N_W`) and `β_1 = 0` (`b = 0`), which are
//! rejected. We scan `β_1` over `[0, 2π)`, bracket sign changes (also between a fold of the
//! curve, located by bisection, and its neighbouring sample), polish by bisection, solve all
//! four loop equations for `W`, `Z` and de-duplicate. Both curves, (0,1,2,3) checked at 4 and
//! (0,1,2,4) checked at 3, are scanned so a root sitting at a fold of one is still found on
//! the other.
//!
//! Limitation: a double root (tangency) without a sign change, or two roots closer than one
//! scan step on both curves, may be missed; raise `Tolerance::scan_samples`.

use super::four::{branches, deltas};
use super::{Dyad, Motion, resolve_root};
use crate::complex::{Complex, angle_dist, cis_m1, wrap};
use crate::error::{ModuleError, Outcome, RejectedRoot, Tolerance};
use crate::finite::representable;
use std::f64::consts::TAU;

type Pair = [(f64, f64); 2];

/// Dyad, five positions: every real Burmester pair (circle point, centre point).
///
/// # Arguments
/// * `motion` — five positions of the end node and rotations `α` of `Z`.
///
/// # Returns
/// All real Burmester dyads (at most four, never more) in `solutions`; the spurious roots
/// `β = α` and `β = 0` met by the scan in `rejected`. `Err(NoRealSolution)` when there is
/// none, `Err(Singular)` when the compatibility equations degenerate: repeated positions,
/// or a motion with a *continuum* of dyads (e.g. a point of the moving body that stays
/// fixed in four of the five positions, so every pivot on a bisector works), recognised by
/// a branch residual that vanishes (below rounding) at more than a handful of scan samples,
/// or by more than four distinct roots. `Err(InvalidInput)` for non-finite data or data so
/// large that the result would overflow.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Motion, Tolerance, cis, dyad5};
/// let (g, w, z) = (Complex::new(0.5, -1.0), Complex::new(1.0, 0.3), Complex::new(0.4, 2.0));
/// let beta = [0.5, 1.1, 1.8, 2.6];
/// let alpha = vec![-0.12, -0.2, -0.18, -0.05];
/// let p0 = g + w + z;
/// let delta = (0..4).map(|j| g + w * cis(beta[j]) + z * cis(alpha[j]) - p0).collect();
/// let m = Motion { p0, delta, alpha };
/// let out = dyad5(&m, &Tolerance::default()).unwrap();
/// assert!(out.solutions.len() <= 4);
/// assert!(out.solutions.iter().any(|d| (d.pivot - g).norm() < 1e-8));
/// ```
pub fn dyad5(motion: &Motion, tol: &Tolerance) -> Result<Outcome<Dyad>, ModuleError> {
    motion.check(5)?;
    let mut solutions: Vec<Dyad> = Vec::new();
    let mut rejected: Vec<RejectedRoot> = Vec::new();
    for (k, m) in [(2, 3), (3, 2)] {
        let curve = Curve::new(motion, k, m, tol)?;
        for (x, branch) in curve.roots()? {
            let Some(beta) = curve.rotations(x, branch) else {
                continue;
            };
            let (mut s, mut r) = (Vec::new(), Vec::new());
            resolve_root(motion, beta, None, tol, &mut s, &mut r)?;
            for d in s {
                if !solutions.iter().any(|e| same_dyad(e, &d)) {
                    solutions.push(d);
                }
            }
            for rr in r {
                let dup = rejected.iter().any(|e| {
                    e.reason == rr.reason
                        && e.rotations
                            .iter()
                            .zip(&rr.rotations)
                            .all(|(a, b)| angle_dist(*a, *b) <= 1e3 * tol.angle)
                });
                if !dup {
                    rejected.push(rr);
                }
            }
        }
    }
    if solutions.is_empty() {
        return Err(ModuleError::NoRealSolution);
    }
    if solutions.len() > MAX_PAIRS {
        // Distinct "roots" beyond what five positions allow: the scan is sampling a
        // continuum (a residual that vanishes only up to rounding was not caught above).
        return Err(ModuleError::Singular(CONTINUUM));
    }
    representable(Outcome {
        solutions,
        rejected,
    })
}

/// Five positions have at most this many real Burmester pairs.
const MAX_PAIRS: usize = 4;

/// A branch residual at or below this (it is normalised to order 1, see `Curve::residual`)
/// is rounding noise: the residual vanishes there.
const NOISE: f64 = 1e-12;

/// More scan samples than this with a vanishing residual on one curve mean the residual
/// vanishes identically (an analytic function of `β_1` that is zero on an interval is zero
/// on the whole branch), i.e. a continuum of dyads: isolated roots, at most four plus the
/// spurious `β_1 = α_1` and `β_1 = 0`, cannot put more samples within rounding of zero.
const MAX_NOISE_SAMPLES: usize = 8;

const CONTINUUM: &str = "five-position compatibility equations degenerate: a continuum of \
     Burmester dyads (e.g. a moving point fixed in four of the five positions)";

/// The compatibility curve of positions (0, 1, 2, k), checked at position m.
struct Curve<'a> {
    tol: &'a Tolerance,
    dl: [Complex; 3],
    k: usize,
    m: usize,
    a: [Complex; 4],
    d: [Complex; 4],
    n_w: Complex,
    scale: f64,
}

impl<'a> Curve<'a> {
    fn new(motion: &Motion, k: usize, m: usize, tol: &'a Tolerance) -> Result<Self, ModuleError> {
        let (al, de) = (&motion.alpha, &motion.delta);
        let dl = deltas([al[0], al[1], al[k]], [de[0], de[1], de[k]]);
        let s: f64 = dl.iter().map(|z| z.norm()).sum();
        if s.is_nan() || s <= 0.0 || dl[1].norm().min(dl[2].norm()) <= tol.geometric * s {
            return Err(ModuleError::Singular(
                "five-position compatibility equations degenerate (repeated positions?)",
            ));
        }
        let a = [0, 1, 2, 3].map(|j| cis_m1(al[j]));
        let d = [0, 1, 2, 3].map(|j| de[j]);
        let n_w = d[0] * a[1] - d[1] * a[0];
        let dn: f64 = d.iter().map(|z| z.norm()).sum();
        let scale = n_w.norm() + 4.0 * dn * (1.0 + dn);
        Ok(Self {
            tol,
            dl,
            k,
            m,
            a,
            d,
            n_w,
            scale,
        })
    }

    fn eval(&self, x: f64) -> Option<Pair> {
        branches(&self.dl, x, self.tol).ok()?
    }

    /// Pole-free residual of position m on a branch (see the module docs).
    fn residual(&self, x: f64, b2: f64) -> f64 {
        let (b1, b2) = (cis_m1(x), cis_m1(b2));
        let (a, d) = (&self.a, &self.d);
        let det = b1 * a[1] - b2 * a[0];
        let n_z = b1 * d[1] - b2 * d[0];
        ((self.n_w + det * d[self.m] - n_z * a[self.m]).norm() - self.n_w.norm()) / self.scale
    }

    fn f(&self, x: f64, branch: usize) -> Option<f64> {
        self.eval(x).map(|p| self.residual(x, p[branch].0))
    }

    /// All bracketed, polished roots `(β_1, branch)`; `Err(Singular)` when the residual
    /// vanishes identically on a branch (a continuum of dyads).
    fn roots(&self) -> Result<Vec<(f64, usize)>, ModuleError> {
        let n = self.tol.scan_samples.max(64);
        let step = TAU / n as f64;
        let xs: Vec<f64> = (0..=n).map(|i| (i as f64 + 0.5) * step).collect();
        let vals: Vec<Option<Pair>> = xs.iter().map(|x| self.eval(*x)).collect();
        let vanishing = xs
            .iter()
            .zip(&vals)
            .filter_map(|(x, v)| v.map(|p| (x, p)))
            .filter(|(x, p)| (0..2).any(|b| self.residual(**x, p[b].0).abs() <= NOISE))
            .count();
        if vanishing > MAX_NOISE_SAMPLES {
            return Err(ModuleError::Singular(CONTINUUM));
        }
        let mut out = Vec::new();
        for i in 0..n {
            let (lo, hi) = match (&vals[i], &vals[i + 1]) {
                (Some(_), Some(_)) => (xs[i], xs[i + 1]),
                (Some(_), None) => (xs[i], self.fold(xs[i], xs[i + 1])),
                (None, Some(_)) => (self.fold(xs[i + 1], xs[i]), xs[i + 1]),
                (None, None) => continue,
            };
            for branch in 0..2 {
                if let Some(x) = self.bracket(lo, hi, branch) {
                    out.push((x, branch));
                }
            }
        }
        Ok(out)
    }

    /// Last point on the defined side of the fold between `inside` and `outside`.
    fn fold(&self, mut inside: f64, mut outside: f64) -> f64 {
        for _ in 0..60 {
            let mid = 0.5 * (inside + outside);
            if self.eval(mid).is_some() {
                inside = mid;
            } else {
                outside = mid;
            }
        }
        inside
    }

    /// Bisection of a sign change of the branch residual on `[lo, hi]`.
    fn bracket(&self, mut lo: f64, mut hi: f64, branch: usize) -> Option<f64> {
        let mut flo = self.f(lo, branch)?;
        let fhi = self.f(hi, branch)?;
        if flo == 0.0 {
            return Some(lo);
        }
        if (flo < 0.0) == (fhi < 0.0) || fhi == 0.0 && hi != lo {
            return if fhi == 0.0 { Some(hi) } else { None };
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            let fm = self.f(mid, branch)?;
            if fm == 0.0 {
                return Some(mid);
            }
            if (fm < 0.0) == (flo < 0.0) {
                lo = mid;
                flo = fm;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }

    /// Full rotation set `β_1..β_4` at a root.
    fn rotations(&self, x: f64, branch: usize) -> Option<Vec<f64>> {
        let (b2, bk) = self.eval(x)?[branch];
        let (b1c, b2c) = (cis_m1(x), cis_m1(b2));
        let (a, d) = (&self.a, &self.d);
        let det = b1c * a[1] - b2c * a[0];
        let n_z = b1c * d[1] - b2c * d[0];
        // e^{iβ_m} = (W + δ_m − Z a_m) / W, scaled by Δ (undefined at spurious roots: use 0).
        let num = self.n_w + det * d[self.m] - n_z * a[self.m];
        let bm = if self.n_w.norm() > 0.0 && num.norm() > 0.0 {
            (num / self.n_w).arg()
        } else {
            0.0
        };
        let mut beta = vec![wrap(x), wrap(b2), 0.0, 0.0];
        beta[self.k] = bk;
        beta[self.m] = bm;
        Some(beta)
    }
}

fn same_dyad(a: &Dyad, b: &Dyad) -> bool {
    let scale = a.w.norm() + a.z.norm() + b.w.norm() + b.z.norm();
    let d: Complex = a.pivot - b.pivot;
    let c: Complex = a.circle_point - b.circle_point;
    d.norm() + c.norm() <= 1e-7 * scale
}
