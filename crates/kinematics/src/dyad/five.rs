//! Five-position dyad: the Burmester point pairs.
//!
//! Five positions fix `W`, `Z` up to a finite set. The four-position compatibility equations
//! of positions (0,1,2,3) and (0,1,2,4) (paper numbering 1..5: (1,2,3,4) and (1,2,3,5)) each
//! define, for a chosen `β_1`, two branches predicting `β_2`; a Burmester pair is a `β_1`
//! where a branch of one curve and a branch of the other agree. We scan `β_1` over
//! `[0, 2π)`, detect sign changes of `wrap(β_2^A − β_2^B)` for the four branch pairings
//! (ignoring the ±π wrap jumps), polish each bracket by bisection, solve the four loop
//! equations for `W`, `Z` and de-duplicate. The curves always cross at the spurious roots
//! `β_1 = α_1` (`β = α`) and `β_1 = 0` (`β = 0`); those are rejected.
//!
//! Limitation: a double root (tangency of the two curves) without a sign change, or two
//! roots closer than one scan step, may be missed; refine `Tolerance::scan_samples`.

use super::four::{branches, deltas};
use super::{Dyad, Motion, resolve_root};
use crate::complex::{Complex, angle_dist, wrap};
use crate::error::{ModuleError, Outcome, RejectedRoot, Tolerance};
use std::f64::consts::TAU;

type Pair = [(f64, f64); 2];

/// Dyad, five positions: every real Burmester pair (circle point, centre point).
///
/// # Arguments
/// * `motion` — five positions of the end node and rotations `α` of `Z`.
///
/// # Returns
/// All real Burmester dyads (at most four) in `solutions`; the spurious roots `β = α` and
/// `β = 0` in `rejected`. `Err(NoRealSolution)` when there is none, `Err(Singular)` when the
/// compatibility equations degenerate (e.g. repeated positions).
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
    let (al, de) = (&motion.alpha, &motion.delta);
    let da = deltas([al[0], al[1], al[2]], [de[0], de[1], de[2]]);
    let db = deltas([al[0], al[1], al[3]], [de[0], de[1], de[3]]);
    for d in [&da, &db] {
        let scale: f64 = d.iter().map(|z| z.norm()).sum();
        if !(scale > 0.0) || d[1].norm().min(d[2].norm()) <= tol.geometric * scale {
            return Err(ModuleError::Singular(
                "five-position compatibility equations degenerate (repeated positions?)",
            ));
        }
    }
    let eval = |x: f64| -> Option<(Pair, Pair)> {
        let a = branches(&da, x, tol).ok()??;
        let b = branches(&db, x, tol).ok()??;
        Some((a, b))
    };
    let res = |v: &(Pair, Pair), p: usize, q: usize| wrap(v.0[p].0 - v.1[q].0);

    let n = tol.scan_samples.max(64);
    let step = TAU / n as f64;
    let xs: Vec<f64> = (0..=n).map(|i| (i as f64 + 0.5) * step).collect();
    let vals: Vec<Option<(Pair, Pair)>> = xs.iter().map(|x| eval(*x)).collect();

    let mut solutions: Vec<Dyad> = Vec::new();
    let mut rejected: Vec<RejectedRoot> = Vec::new();
    for i in 0..n {
        let (Some(v0), Some(v1)) = (&vals[i], &vals[i + 1]) else {
            continue;
        };
        for p in 0..2 {
            for q in 0..2 {
                let (r0, r1) = (res(v0, p, q), res(v1, p, q));
                let crosses = (r0 <= 0.0 && r1 > 0.0) || (r0 >= 0.0 && r1 < 0.0);
                if !crosses || r0.abs() > 1.0 || r1.abs() > 1.0 {
                    continue;
                }
                let Some((x, v)) = bisect(&eval, &res, p, q, xs[i], xs[i + 1], r0) else {
                    continue;
                };
                let (b2a, b3) = v.0[p];
                let (b2b, b4) = v.1[q];
                let b2 = b2a + 0.5 * wrap(b2b - b2a);
                let beta = vec![wrap(x), wrap(b2), b3, b4];
                let (mut s, mut r) = (Vec::new(), Vec::new());
                resolve_root(motion, beta, None, tol, &mut s, &mut r);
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
    }
    if solutions.is_empty() {
        return Err(ModuleError::NoRealSolution);
    }
    Ok(Outcome { solutions, rejected })
}

/// Bisection of the branch-pairing residual on a bracket `[lo, hi]`.
fn bisect(
    eval: &impl Fn(f64) -> Option<(Pair, Pair)>,
    res: &impl Fn(&(Pair, Pair), usize, usize) -> f64,
    p: usize,
    q: usize,
    mut lo: f64,
    mut hi: f64,
    mut rlo: f64,
) -> Option<(f64, (Pair, Pair))> {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let v = eval(mid)?;
        let r = res(&v, p, q);
        if r == 0.0 {
            return Some((mid, v));
        }
        if (r < 0.0) == (rlo < 0.0) {
            lo = mid;
            rlo = r;
        } else {
            hi = mid;
        }
    }
    let x = 0.5 * (lo + hi);
    eval(x).map(|v| (x, v))
}

fn same_dyad(a: &Dyad, b: &Dyad) -> bool {
    let scale = a.w.norm() + a.z.norm() + b.w.norm() + b.z.norm();
    let d: Complex = a.pivot - b.pivot;
    let c: Complex = a.circle_point - b.circle_point;
    d.norm() + c.norm() <= 1e-7 * scale
}
