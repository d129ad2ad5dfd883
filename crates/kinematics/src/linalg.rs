//! Small dense complex least-squares / square solver (modified Gram–Schmidt QR with one
//! re-orthogonalisation pass), with the rank test of the [`Tolerance`] policy.
//!
//! Used for the matrix form `C Z = D` of Eq. (11) of the paper: square when every rotation is
//! known, overdetermined-but-consistent once the roots of a compatibility equation are known.

use crate::complex::{Complex, is_finite};
use crate::error::{ModuleError, Tolerance};

/// Solves `a x = b` (`a` is `m × k`, `m ≥ k`) in the least-squares sense.
///
/// The rank test is relative to the scale of the whole system: a QR pivot `|r_kk|` at or
/// below `tol.singular · max_ij |a_ij|` (or below `tol.singular · ‖column k‖`) makes the
/// system `Singular`. Rows are deliberately *not* rescaled one by one: in the loop equations
/// every coefficient is `e^{iθ} − 1` (modulus ≤ 2) or a closure `1`, so the rows already
/// share one scale, and a row or column made only of rounding noise (a link or a position
/// that does not move, `e^{i2π} − 1 ≈ 2.4e-16`) must stay negligible instead of being
/// blown up into a genuine-looking equation. All-zero rows with zero right-hand side are
/// dropped.
pub(crate) fn solve(
    a: &[Vec<Complex>],
    b: &[Complex],
    tol: &Tolerance,
) -> Result<Vec<Complex>, ModuleError> {
    let k = a.first().map_or(0, Vec::len);
    if k == 0 || a.len() != b.len() || a.iter().any(|r| r.len() != k) {
        return Err(ModuleError::InvalidInput("malformed linear system".into()));
    }
    if a.iter().flatten().chain(b).any(|z| !is_finite(*z)) {
        return Err(ModuleError::InvalidInput("non-finite coefficient".into()));
    }
    let amax = a.iter().flatten().map(|z| z.norm()).fold(0.0, f64::max);
    let mut rows: Vec<Vec<Complex>> = Vec::with_capacity(a.len());
    let mut rhs: Vec<Complex> = Vec::with_capacity(a.len());
    for (r, &d) in a.iter().zip(b) {
        if r.iter().all(|z| z.norm() == 0.0) {
            if d.norm() == 0.0 {
                continue;
            }
            return Err(ModuleError::Singular(
                "an equation has no unknown but a nonzero right-hand side",
            ));
        }
        rows.push(r.clone());
        rhs.push(d);
    }
    let (q, r) = factor(&rows, k, amax, tol)?;
    // x = R^{-1} Q^H b.
    let mut y: Vec<Complex> = (0..k).map(|c| dot(&q[c], &rhs)).collect();
    for c in (0..k).rev() {
        let mut s = y[c];
        for p in c + 1..k {
            s -= r[c][p] * y[p];
        }
        y[c] = s / r[c][c];
    }
    crate::finite::representable(y)
}

/// The rank decision of [`solve`] alone, for a coefficient pattern (the loop equations with
/// the coefficients of still rotations set to exactly zero, see `linear::still_pattern`).
/// All-zero rows are dropped here without looking at a right-hand side: whether such an
/// equation holds is the residual check's business, not the rank's.
pub(crate) fn check_rank(a: &[Vec<Complex>], tol: &Tolerance) -> Result<(), ModuleError> {
    let k = a.first().map_or(0, Vec::len);
    if k == 0 || a.iter().any(|r| r.len() != k) {
        return Err(ModuleError::InvalidInput("malformed linear system".into()));
    }
    if a.iter().flatten().any(|z| !is_finite(*z)) {
        return Err(ModuleError::InvalidInput("non-finite coefficient".into()));
    }
    let amax = a.iter().flatten().map(|z| z.norm()).fold(0.0, f64::max);
    let rows: Vec<Vec<Complex>> = a
        .iter()
        .filter(|r| r.iter().any(|z| z.norm() != 0.0))
        .cloned()
        .collect();
    factor(&rows, k, amax, tol).map(|_| ())
}

/// Modified Gram–Schmidt QR of the `m × k` matrix `rows` with the rank test of
/// [`solve`] (`amax` is the largest coefficient modulus of the whole system).
#[allow(clippy::type_complexity)]
fn factor(
    rows: &[Vec<Complex>],
    k: usize,
    amax: f64,
    tol: &Tolerance,
) -> Result<(Vec<Vec<Complex>>, Vec<Vec<Complex>>), ModuleError> {
    if rows.len() < k {
        return Err(ModuleError::Singular(
            "fewer independent equations than links",
        ));
    }
    let mut q: Vec<Vec<Complex>> = (0..k)
        .map(|c| rows.iter().map(|r| r[c]).collect())
        .collect();
    let mut r = vec![vec![Complex::new(0.0, 0.0); k]; k];
    for c in 0..k {
        let norm0 = norm(&q[c]);
        if norm0 == 0.0 {
            return Err(ModuleError::Singular(
                "a link has zero coefficient in every equation",
            ));
        }
        for _pass in 0..2 {
            for p in 0..c {
                let h = dot(&q[p], &q[c]);
                r[p][c] += h;
                let (qp, qc) = split_two(&mut q, p, c);
                for (x, y) in qc.iter_mut().zip(qp.iter()) {
                    *x -= h * y;
                }
            }
        }
        let nc = norm(&q[c]);
        if nc <= tol.singular * norm0 || nc <= tol.singular * amax {
            return Err(ModuleError::Singular("link columns are linearly dependent"));
        }
        r[c][c] = Complex::new(nc, 0.0);
        for x in q[c].iter_mut() {
            *x /= nc;
        }
    }
    Ok((q, r))
}

fn dot(u: &[Complex], v: &[Complex]) -> Complex {
    u.iter().zip(v).map(|(a, b)| a.conj() * b).sum()
}

fn norm(u: &[Complex]) -> f64 {
    u.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt()
}

fn split_two(q: &mut [Vec<Complex>], p: usize, c: usize) -> (&Vec<Complex>, &mut Vec<Complex>) {
    debug_assert!(p < c);
    let (lo, hi) = q.split_at_mut(c);
    (&lo[p], &mut hi[0])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex {
        Complex::new(re, im)
    }

    #[test]
    fn square_and_overdetermined() {
        let a = vec![
            vec![c(1.0, 1.0), c(2.0, 0.0)],
            vec![c(0.0, 1.0), c(-1.0, 3.0)],
        ];
        let x = [c(0.5, -2.0), c(1.5, 0.25)];
        let b: Vec<Complex> = a.iter().map(|r| r[0] * x[0] + r[1] * x[1]).collect();
        let tol = Tolerance::default();
        let s = solve(&a, &b, &tol).unwrap();
        assert!((s[0] - x[0]).norm() < 1e-14 && (s[1] - x[1]).norm() < 1e-14);
        let mut a3 = a.clone();
        a3.push(vec![c(1.0, 0.0), c(1.0, 0.0)]);
        let mut b3 = b.clone();
        b3.push(x[0] + x[1]);
        let s = solve(&a3, &b3, &tol).unwrap();
        assert!((s[0] - x[0]).norm() < 1e-14 && (s[1] - x[1]).norm() < 1e-14);
    }

    #[test]
    fn noise_column_is_singular() {
        // Guards the rank test relative to the whole system: a column of rounding noise
        // (a link turning by 2π, e^{i2π} − 1 ≈ 2.4e-16) next to an ordinary column is
        // rank deficient, although it is "independent" relative to its own norm.
        let noise = crate::complex::cis_m1(std::f64::consts::TAU);
        assert!(noise.norm() > 0.0 && noise.norm() < 1e-15);
        let a = vec![vec![noise, c(0.3, -1.0)], vec![noise * 0.5, c(-0.8, 0.2)]];
        let b = vec![c(1.0, 0.0), c(0.0, 1.0)];
        assert!(matches!(
            solve(&a, &b, &Tolerance::default()),
            Err(ModuleError::Singular(_))
        ));
        // A row of noise (a position at which nothing moves) in a square system too.
        let a = vec![vec![c(1.0, 1.0), c(0.0, 2.0)], vec![noise, noise * 2.0]];
        assert!(matches!(
            solve(&a, &b, &Tolerance::default()),
            Err(ModuleError::Singular(_))
        ));
    }

    #[test]
    fn singular_detected() {
        let a = vec![
            vec![c(1.0, 1.0), c(2.0, 2.0)],
            vec![c(0.0, 1.0), c(0.0, 2.0)],
        ];
        let b = vec![c(1.0, 0.0), c(0.0, 1.0)];
        assert!(matches!(
            solve(&a, &b, &Tolerance::default()),
            Err(ModuleError::Singular(_))
        ));
    }
}
