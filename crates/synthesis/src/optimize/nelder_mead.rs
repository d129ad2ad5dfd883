//! Local refinement: a bounded Nelder–Mead simplex, to finish the best point of the GA/DE.
//!
//! ## Method (exact)
//! * Adaptive coefficients of Gao & Han (2012) for dimension `n`: reflection `α = 1`,
//!   expansion `β = 1 + 2/n`, contraction `γ = 0.75 − 1/(2n)`, shrink `δ = 1 − 1/n`
//!   (for `n = 1`, where they would give `δ = 0`, the classic `β = 2`, `γ = δ = 0.5`).
//! * Initial simplex: `x0` and, for each `i`, `x0 + h_i e_i` with
//!   `h_i = initial_step × (upper_i − lower_i)`, taken towards the interior
//!   (`x0 − h_i e_i` if `x0 + h_i e_i` would leave the box).
//! * Bounds: every generated point is projected (clamped) onto the box before evaluation, so
//!   the method never evaluates outside it.
//! * Stop: after `max_evaluations` evaluations, or when the simplex is small in both senses:
//!   `max_i |f_i − f_best| ≤ f_tolerance` and `max_i,j |x_i,j − x_best,j| ≤ x_tolerance ×
//!   (upper_j − lower_j)`.
//! * The result is never worse than the start point: `polish(...).f ≤ F(x0)`.
//!
//! No randomness: deterministic for a deterministic objective.

use super::{Objective, OptimResult, check_bounds, clamp, key};

/// Settings of [`polish`].
#[derive(Debug, Clone, PartialEq)]
pub struct PolishSettings {
    /// Evaluation budget; `None` = `100 × (dimension + 1)`.
    pub max_evaluations: Option<usize>,
    /// Initial simplex edge as a fraction of each variable's range; 0.05.
    pub initial_step: f64,
    /// Spread of the simplex values to stop at; 1e-12.
    pub f_tolerance: f64,
    /// Spread of the simplex vertices to stop at, as a fraction of each range; 1e-10.
    pub x_tolerance: f64,
}

impl Default for PolishSettings {
    fn default() -> Self {
        Self {
            max_evaluations: None,
            initial_step: 0.05,
            f_tolerance: 1e-12,
            x_tolerance: 1e-10,
        }
    }
}

impl PolishSettings {
    /// The budget for `dimension` variables.
    pub fn evaluation_budget(&self, dimension: usize) -> usize {
        self.max_evaluations.unwrap_or(100 * (dimension + 1))
    }
}

/// Refine `x` (clamped into the box first) by the bounded Nelder–Mead of
/// [the module docs](self). `history` has the best `f` after each iteration.
pub fn polish<O: Objective + ?Sized>(obj: &O, x: &[f64], settings: &PolishSettings) -> OptimResult {
    let bounds = obj.bounds();
    check_bounds(bounds);
    assert_eq!(x.len(), bounds.len(), "polish: x has the wrong dimension");
    let budget = settings.evaluation_budget(bounds.len());
    let x0: Vec<f64> = x
        .iter()
        .zip(bounds)
        .map(|(&v, &(lo, hi))| clamp(v, lo, hi))
        .collect();
    if budget == 0 {
        return OptimResult {
            x: x0,
            f: f64::INFINITY,
            evaluations: 0,
            history: Vec::new(),
        };
    }
    let f0 = obj.evaluate(&x0);
    nelder_mead(obj, x0, f0, 1, budget, settings)
}

impl OptimResult {
    /// [`polish`] this result's `x` without re-evaluating it: `evaluations` and `history` of
    /// the refinement are appended to this result's. The polish budget is on top of the
    /// evaluations already spent.
    pub fn polished<O: Objective + ?Sized>(self, obj: &O, settings: &PolishSettings) -> Self {
        let bounds = obj.bounds();
        check_bounds(bounds);
        let budget = settings.evaluation_budget(bounds.len());
        let x0: Vec<f64> = self
            .x
            .iter()
            .zip(bounds)
            .map(|(&v, &(lo, hi))| clamp(v, lo, hi))
            .collect();
        let moved = x0 != self.x;
        let (f0, used) = if moved {
            (obj.evaluate(&x0), 1)
        } else {
            (self.f, 0)
        };
        let local = nelder_mead(obj, x0, f0, used, budget.max(used), settings);
        let mut history = self.history;
        history.extend(local.history);
        Self {
            x: local.x,
            f: local.f,
            evaluations: self.evaluations + local.evaluations,
            history,
        }
    }
}

/// The centroid of the vertices `of` (all but the worst), into `centroid`.
fn centre_of(centroid: &mut [f64], simplex: &[Vec<f64>], of: &[usize]) {
    let nf = of.len() as f64;
    centroid.iter_mut().for_each(|c| *c = 0.0);
    for &i in of {
        for (c, &v) in centroid.iter_mut().zip(&simplex[i]) {
            *c += v / nf;
        }
    }
}

/// The best vertex and its value.
fn best_of(simplex: &[Vec<f64>], values: &[f64]) -> (Vec<f64>, f64) {
    let i = (0..values.len())
        .min_by(|&a, &b| key(values[a]).total_cmp(&key(values[b])))
        .unwrap_or(0);
    (simplex[i].clone(), values[i])
}

/// The result: the best vertex, the evaluations spent and the history.
fn best_result(
    simplex: &[Vec<f64>],
    values: &[f64],
    evaluations: usize,
    history: Vec<f64>,
) -> OptimResult {
    let (x, f) = best_of(simplex, values);
    OptimResult {
        x,
        f,
        evaluations,
        history,
    }
}

/// Clamps every coordinate of `p` into its bounds.
fn project(p: &mut [f64], bounds: &[(f64, f64)]) {
    for (v, &(lo, hi)) in p.iter_mut().zip(bounds) {
        *v = clamp(*v, lo, hi);
    }
}

/// `c + t (c − w)`, projected into the bounds.
fn along(c: &[f64], w: &[f64], t: f64, bounds: &[(f64, f64)]) -> Vec<f64> {
    let mut p: Vec<f64> = c
        .iter()
        .zip(w)
        .map(|(&ci, &wi)| ci + t * (ci - wi))
        .collect();
    project(&mut p, bounds);
    p
}

/// The first simplex: `x0` and one step along each axis (inwards at an upper bound), as far
/// as the budget allows.
fn initial_simplex<O: Objective + ?Sized>(
    obj: &O,
    x0: &[f64],
    f0: f64,
    budget: usize,
    evals: &mut usize,
    s: &PolishSettings,
) -> (Vec<Vec<f64>>, Vec<f64>) {
    let bounds = obj.bounds();
    let mut simplex: Vec<Vec<f64>> = vec![x0.to_vec()];
    let mut values: Vec<f64> = vec![f0];
    for i in 0..bounds.len() {
        if *evals >= budget {
            break;
        }
        let (lo, hi) = bounds[i];
        let h = s.initial_step * (hi - lo);
        let mut p = x0.to_vec();
        p[i] = if x0[i] + h <= hi {
            x0[i] + h
        } else {
            x0[i] - h
        };
        project(&mut p, bounds);
        values.push(obj.evaluate(&p));
        *evals += 1;
        simplex.push(p);
    }
    (simplex, values)
}

/// The convergence test: values and vertices within the tolerances of the best
/// (`order[0]`).
fn converged(
    simplex: &[Vec<f64>],
    values: &[f64],
    order: &[usize],
    bounds: &[(f64, f64)],
    s: &PolishSettings,
) -> bool {
    let ib = order[0];
    let fb = key(values[ib]);
    let f_spread = order
        .iter()
        .map(|&i| (key(values[i]) - fb).abs())
        .fold(0.0, f64::max);
    let x_small = order.iter().all(|&i| {
        simplex[i]
            .iter()
            .zip(&simplex[ib])
            .zip(bounds)
            .all(|((&a, &b), &(lo, hi))| (a - b).abs() <= s.x_tolerance * (hi - lo))
    });
    f_spread <= s.f_tolerance && x_small
}

/// Shrinks every vertex but the best (`order[0]`) towards it by `delta`, as far as the
/// budget allows.
fn shrink<O: Objective + ?Sized>(
    obj: &O,
    (simplex, values): (&mut [Vec<f64>], &mut [f64]),
    order: &[usize],
    delta: f64,
    budget: usize,
    evals: &mut usize,
) {
    let xb = simplex[order[0]].clone();
    for &i in &order[1..] {
        if *evals >= budget {
            break;
        }
        let mut p: Vec<f64> = xb
            .iter()
            .zip(&simplex[i])
            .map(|(&b, &v)| b + delta * (v - b))
            .collect();
        project(&mut p, obj.bounds());
        values[i] = obj.evaluate(&p);
        simplex[i] = p;
        *evals += 1;
    }
}

/// The simplex loop; `used` evaluations are already spent (on `f0`).
fn nelder_mead<O: Objective + ?Sized>(
    obj: &O,
    x0: Vec<f64>,
    f0: f64,
    used: usize,
    budget: usize,
    s: &PolishSettings,
) -> OptimResult {
    let bounds = obj.bounds();
    let n = bounds.len();
    let mut evals = used;
    let mut history = Vec::new();
    if n == 0 {
        return OptimResult {
            x: x0,
            f: f0,
            evaluations: evals,
            history,
        };
    }
    let nf = n as f64;
    let (beta, gamma, delta) = if n == 1 {
        (2.0, 0.5, 0.5)
    } else {
        (1.0 + 2.0 / nf, 0.75 - 0.5 / nf, 1.0 - 1.0 / nf)
    };
    let (mut simplex, mut values) = initial_simplex(obj, &x0, f0, budget, &mut evals, s);
    if simplex.len() < n + 1 {
        return best_result(&simplex, &values, evals, history);
    }

    let mut order: Vec<usize> = (0..=n).collect();
    let mut centroid = vec![0.0; n];
    let point = |c: &[f64], w: &[f64], t: f64| along(c, w, t, bounds);
    while evals < budget && !crate::cancel::stop_requested() {
        order.sort_by(|&a, &b| key(values[a]).total_cmp(&key(values[b])));
        let (ib, iw, isw) = (order[0], order[n], order[n - 1]);
        let fb = key(values[ib]);
        if converged(&simplex, &values, &order, bounds, s) {
            break;
        }

        centre_of(&mut centroid, &simplex, &order[..n]);
        let fw = key(values[iw]);
        let fsw = key(values[isw]);
        let xr = point(&centroid, &simplex[iw], 1.0);
        let fr = obj.evaluate(&xr);
        evals += 1;
        let kr = key(fr);
        if kr < fb {
            if evals < budget {
                let xe = point(&centroid, &simplex[iw], beta);
                let fe = obj.evaluate(&xe);
                evals += 1;
                if key(fe) < kr {
                    simplex[iw] = xe;
                    values[iw] = fe;
                } else {
                    simplex[iw] = xr;
                    values[iw] = fr;
                }
            } else {
                simplex[iw] = xr;
                values[iw] = fr;
            }
        } else if kr < fsw {
            simplex[iw] = xr;
            values[iw] = fr;
        } else {
            // Contraction: outside if the reflected point beats the worst, else inside.
            let outside = kr < fw;
            if evals >= budget {
                if outside {
                    simplex[iw] = xr;
                    values[iw] = fr;
                }
                history.push(best_of(&simplex, &values).1);
                break;
            }
            let xc = if outside {
                point(&centroid, &simplex[iw], gamma)
            } else {
                point(&centroid, &simplex[iw], -gamma)
            };
            let fc = obj.evaluate(&xc);
            evals += 1;
            let kc = key(fc);
            if (outside && kc <= kr) || (!outside && kc < fw) {
                simplex[iw] = xc;
                values[iw] = fc;
            } else {
                shrink(
                    obj,
                    (&mut simplex, &mut values),
                    &order,
                    delta,
                    budget,
                    &mut evals,
                );
            }
        }
        history.push(best_of(&simplex, &values).1);
    }
    best_result(&simplex, &values, evals, history)
}
