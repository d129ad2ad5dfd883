//! Small dense real linear algebra for the position solver: LU with partial pivoting (the
//! Newton step and the sign of the determinant) and the singular values by one-sided Jacobi
//! rotations (the dead-point test).
//!
//! Hand-written rather than a dependency: the systems are tiny (3(B − 1) unknowns, 21 for an
//! eight-bar), only a solve, a determinant sign and the singular values are needed, and the
//! crate's other solvers are hand-written too (`linalg.rs`).

// Index loops read like the textbook algorithms they implement.
#![allow(clippy::needless_range_loop)]

/// Row-major `n × n` matrix.
#[derive(Debug, Clone)]
pub(crate) struct Matrix {
    pub n: usize,
    pub a: Vec<f64>,
}

impl Matrix {
    pub fn zeros(n: usize) -> Self {
        Self {
            n,
            a: vec![0.0; n * n],
        }
    }
    #[inline]
    pub fn at(&mut self, r: usize, c: usize) -> &mut f64 {
        &mut self.a[r * self.n + c]
    }
    #[inline]
    pub fn get(&self, r: usize, c: usize) -> f64 {
        self.a[r * self.n + c]
    }
}

/// An LU factorisation `P A = L U`.
#[derive(Debug, Clone)]
pub(crate) struct Lu {
    n: usize,
    lu: Vec<f64>,
    perm: Vec<usize>,
    /// Sign of `det A` (0 when a pivot vanished).
    pub det_sign: f64,
    /// Smallest `|pivot|` divided by the largest `|a_ij|` (0 when singular).
    pub min_pivot: f64,
}

/// Factorises `m` with partial pivoting. Never fails; a zero pivot gives `det_sign = 0`.
pub(crate) fn lu(m: &Matrix) -> Lu {
    let n = m.n;
    let mut a = m.a.clone();
    let scale = a.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    let mut perm: Vec<usize> = (0..n).collect();
    let mut sign = 1.0;
    let mut min_pivot = f64::INFINITY;
    for k in 0..n {
        let (p, best) = (k..n)
            .map(|r| (r, a[r * n + k].abs()))
            .fold((k, -1.0), |acc, x| if x.1 > acc.1 { x } else { acc });
        min_pivot = min_pivot.min(best);
        if best == 0.0 || !best.is_finite() {
            sign = 0.0;
            continue;
        }
        if p != k {
            for c in 0..n {
                a.swap(k * n + c, p * n + c);
            }
            perm.swap(k, p);
            sign = -sign;
        }
        let piv = a[k * n + k];
        if piv < 0.0 {
            sign = -sign;
        }
        for r in k + 1..n {
            let f = a[r * n + k] / piv;
            a[r * n + k] = f;
            if f != 0.0 {
                for c in k + 1..n {
                    a[r * n + c] -= f * a[k * n + c];
                }
            }
        }
    }
    let min_pivot = if scale > 0.0 && n > 0 {
        min_pivot / scale
    } else {
        0.0
    };
    Lu {
        n,
        lu: a,
        perm,
        det_sign: sign,
        min_pivot,
    }
}

impl Lu {
    /// Solves `A x = b`; `None` when a pivot is below `tiny` (relative).
    pub fn solve(&self, b: &[f64], tiny: f64) -> Option<Vec<f64>> {
        if self.det_sign == 0.0 || self.min_pivot <= tiny {
            return None;
        }
        let n = self.n;
        let mut x: Vec<f64> = self.perm.iter().map(|&p| b[p]).collect();
        for r in 0..n {
            let mut s = x[r];
            for c in 0..r {
                s -= self.lu[r * n + c] * x[c];
            }
            x[r] = s;
        }
        for r in (0..n).rev() {
            let mut s = x[r];
            for c in r + 1..n {
                s -= self.lu[r * n + c] * x[c];
            }
            x[r] = s / self.lu[r * n + r];
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

/// Singular values of `m` (descending), by one-sided Jacobi rotations of the columns.
pub(crate) fn singular_values(m: &Matrix) -> Vec<f64> {
    let n = m.n;
    // Column-major copy.
    let mut u: Vec<Vec<f64>> = (0..n)
        .map(|c| (0..n).map(|r| m.get(r, c)).collect())
        .collect();
    for _sweep in 0..60 {
        let mut rotated = false;
        for p in 0..n {
            for q in p + 1..n {
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for r in 0..n {
                    alpha += u[p][r] * u[p][r];
                    beta += u[q][r] * u[q][r];
                    gamma += u[p][r] * u[q][r];
                }
                if gamma.abs() <= 1e-15 * (alpha * beta).sqrt() || gamma == 0.0 {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for r in 0..n {
                    let (x, y) = (u[p][r], u[q][r]);
                    u[p][r] = c * x - s * y;
                    u[q][r] = s * x + c * y;
                }
            }
        }
        if !rotated {
            break;
        }
    }
    let mut sv: Vec<f64> = u
        .iter()
        .map(|col| col.iter().map(|x| x * x).sum::<f64>().sqrt())
        .collect();
    sv.sort_by(|a, b| b.total_cmp(a));
    sv
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_and_signs() {
        let mut m = Matrix::zeros(3);
        let v = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        m.a.copy_from_slice(&v);
        let f = lu(&m);
        // det = 0*(1) - 2*(1 - 0) + 1*(0 - 3) = -5
        assert_eq!(f.det_sign, -1.0);
        let x = f.solve(&[3.0, 2.0, 4.0], 1e-14).unwrap();
        for r in 0..3 {
            let s: f64 = (0..3).map(|c| v[r * 3 + c] * x[c]).sum();
            assert!((s - [3.0, 2.0, 4.0][r]).abs() < 1e-14);
        }
        let sv = singular_values(&m);
        let prod: f64 = sv.iter().product();
        assert!((prod - 5.0).abs() < 1e-12);
    }

    #[test]
    fn singular_matrix() {
        let mut m = Matrix::zeros(2);
        m.a.copy_from_slice(&[1.0, 2.0, 2.0, 4.0]);
        assert!(lu(&m).solve(&[1.0, 1.0], 1e-14).is_none());
        let sv = singular_values(&m);
        assert!(sv[1] < 1e-14 && (sv[0] - 5.0).abs() < 1e-12);
    }
}
