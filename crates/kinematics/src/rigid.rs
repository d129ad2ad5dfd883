//! Numeric module for a rigid sub-system no closed form solves: a ternary link joined to
//! three bodies of known motion (for the flap-tab: a link joined to the ground, the flap
//! and the tab), at three precision positions.
//!
//! A node x on a body of known motion (reference point p₀, displacements δ_j, rotations
//! α_j) is at x^j = A_j x⁰ + c_j, A_j = e^{iα_j}, c_j = p₀ + δ_j − A_j p₀. The link's
//! rigidity, with E_j = e^{iθ_j} its rotations, between its node a and its nodes b and c:
//!
//! ```text
//! (A_b^j − E_j) x_b⁰ − (A_a^j − E_j) x_a⁰ = c_a^j − c_b^j,   j = 1, 2 (and the same for c)
//! ```
//!
//! For given θ these are four complex equations, linear in the three reference positions:
//! consistent only where the 4 × 4 augmented determinant F(θ₁, θ₂) vanishes, two real
//! equations in two unknowns with isolated roots. The roots are found by Newton's method
//! from a deterministic grid of starts over the torus, deduplicated; each root gives the
//! nodes by least squares, kept when every equation holds to the tolerance. Each kept root
//! is one solution branch.

use crate::complex::{Complex, cis, wrap};
use crate::dyad::Motion;
use crate::error::{ModuleError, Tolerance};
use crate::linalg;

/// Starts per angle of the grid (the torus gets `GRID²` starts).
pub const GRID: usize = 16;
const MAX_ITERATIONS: usize = 40;

/// One solution: the link's three nodes at the reference position (on the bodies in the
/// order given) and its rotations at positions 1 and 2.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidLink {
    /// Reference positions of the nodes on bodies 0, 1, 2.
    pub nodes: [Complex; 3],
    /// Rotations θ₁, θ₂ of the link (radians, wrapped to (−π, π]).
    pub theta: [f64; 2],
}

/// Affine map of a body's points from position 0 to position j: (A_j, c_j).
fn affine(m: &Motion, j: usize) -> (Complex, Complex) {
    let a = cis(m.alpha[j]);
    (a, m.p0 + m.delta[j] - a * m.p0)
}

/// The four equations for given rotations: rows over (x_a, x_b, x_c) and right-hand sides.
fn system(bodies: &[Motion; 3], theta: [f64; 2]) -> (Vec<Vec<Complex>>, Vec<Complex>) {
    let zero = Complex::new(0.0, 0.0);
    let mut rows = Vec::with_capacity(4);
    let mut rhs = Vec::with_capacity(4);
    for (j, &t) in theta.iter().enumerate() {
        let e = cis(t);
        let (aa, ca) = affine(&bodies[0], j);
        for other in 1..3 {
            let (ao, co) = affine(&bodies[other], j);
            let mut row = vec![zero; 3];
            row[0] = -(aa - e);
            row[other] = ao - e;
            rows.push(row);
            rhs.push(ca - co);
        }
    }
    (rows, rhs)
}

/// Determinant of a small complex matrix by Gaussian elimination with partial pivoting.
fn det(mut m: Vec<Vec<Complex>>) -> Complex {
    let n = m.len();
    let mut d = Complex::new(1.0, 0.0);
    for c in 0..n {
        let p = (c..n)
            .max_by(|&a, &b| m[a][c].norm().total_cmp(&m[b][c].norm()))
            .expect("rows");
        if m[p][c].norm() == 0.0 {
            return Complex::new(0.0, 0.0);
        }
        if p != c {
            m.swap(p, c);
            d = -d;
        }
        d *= m[c][c];
        let (top, rest) = m.split_at_mut(c + 1);
        let pivot = &top[c];
        for row in rest.iter_mut() {
            let f = row[c] / pivot[c];
            for (x, &v) in row[c..].iter_mut().zip(&pivot[c..]) {
                *x -= f * v;
            }
        }
    }
    d
}

/// F(θ): the augmented determinant, as two reals.
fn consistency(bodies: &[Motion; 3], theta: [f64; 2]) -> [f64; 2] {
    let (rows, rhs) = system(bodies, theta);
    let m: Vec<Vec<Complex>> = rows
        .into_iter()
        .zip(rhs)
        .map(|(mut r, b)| {
            r.push(b);
            r
        })
        .collect();
    let d = det(m);
    [d.re, d.im]
}

/// Newton's method on F from one start; the converged rotations, if any.
fn newton(bodies: &[Motion; 3], mut t: [f64; 2]) -> Option<[f64; 2]> {
    const H: f64 = 1e-7;
    for _ in 0..MAX_ITERATIONS {
        let f = consistency(bodies, t);
        let mut jac = [[0.0; 2]; 2];
        for k in 0..2 {
            let (mut up, mut down) = (t, t);
            up[k] += H;
            down[k] -= H;
            let (fu, fd) = (consistency(bodies, up), consistency(bodies, down));
            for r in 0..2 {
                jac[r][k] = (fu[r] - fd[r]) / (2.0 * H);
            }
        }
        let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        if det.abs() < 1e-300 || !det.is_finite() {
            return None;
        }
        let step = [
            (jac[1][1] * f[0] - jac[0][1] * f[1]) / det,
            (jac[0][0] * f[1] - jac[1][0] * f[0]) / det,
        ];
        t = [wrap(t[0] - step[0]), wrap(t[1] - step[1])];
        if step[0].abs().max(step[1].abs()) < 1e-13 {
            return Some(t);
        }
    }
    None
}

/// Every real solution found (see the module docs), in a deterministic order (by θ₁, then
/// θ₂). Only three precision positions (two rotations) are supported.
pub fn ternary3(bodies: &[Motion; 3], tol: &Tolerance) -> Result<Vec<RigidLink>, ModuleError> {
    if bodies
        .iter()
        .any(|b| b.delta.len() != 2 || b.alpha.len() != 2)
    {
        return Err(ModuleError::InvalidInput(
            "the rigid ternary module takes three precision positions".into(),
        ));
    }
    let step = 2.0 * std::f64::consts::PI / GRID as f64;
    let mut roots: Vec<[f64; 2]> = Vec::new();
    for i in 0..GRID {
        for k in 0..GRID {
            let start = [
                -std::f64::consts::PI + (i as f64 + 0.5) * step,
                -std::f64::consts::PI + (k as f64 + 0.5) * step,
            ];
            let Some(t) = newton(bodies, start) else {
                continue;
            };
            let same = |r: &[f64; 2]| (0..2).all(|c| wrap(r[c] - t[c]).abs() < 1e-7);
            if !roots.iter().any(same) {
                roots.push(t);
            }
        }
    }
    roots.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    Ok(roots
        .into_iter()
        .filter_map(|theta| {
            let (rows, rhs) = system(bodies, theta);
            let x = linalg::solve(&rows, &rhs, tol).ok()?;
            let holds = rows.iter().zip(&rhs).all(|(r, b)| {
                let s: Complex = r.iter().zip(&x).map(|(c, v)| c * v).sum();
                let scale: f64 = r.iter().zip(&x).map(|(c, v)| c.norm() * v.norm()).sum();
                (s - b).norm() <= tol.residual * (scale + b.norm()).max(1.0)
            });
            holds.then_some(RigidLink {
                nodes: [x[0], x[1], x[2]],
                theta,
            })
        })
        .collect())
}
