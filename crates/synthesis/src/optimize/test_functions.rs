//! Standard test functions with known minima, for the tests and benches of the optimisers
//! (and for checking a new optimiser before trusting it with the sizing).
//!
//! Each is an [`Objective`] over its usual box; the known minimum is given by
//! [`TestFunction::minimum`].

use super::{NO_SOLUTION, Objective};

/// Which standard function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `Σ x_i²` on `[-5.12, 5.12]^n`; min 0 at 0.
    Sphere,
    /// `Σ 100 (x_{i+1} − x_i²)² + (1 − x_i)²` on `[-2.048, 2.048]^n`; min 0 at (1, …, 1).
    Rosenbrock,
    /// `10 n + Σ x_i² − 10 cos(2π x_i)` on `[-5.12, 5.12]^n`; min 0 at 0, ~10^n local minima.
    Rastrigin,
    /// `(x² + y − 11)² + (x + y² − 7)²` on `[-5, 5]²`; min 0 at four points, e.g. (3, 2).
    Himmelblau,
    /// Sphere shifted to `c = (0.5, …)` on `[-1, 1]^n`, but "no solution"
    /// ([`NO_SOLUTION`] = 1000) wherever `x_0 < 0` (half of the box); min 0 at `c`.
    Plateau,
}

/// A standard function with its box.
#[derive(Debug, Clone, PartialEq)]
pub struct TestFunction {
    /// Which one.
    pub kind: Kind,
    bounds: Vec<(f64, f64)>,
}

impl TestFunction {
    /// `kind` in `dimension` variables (Himmelblau is always 2-D).
    pub fn new(kind: Kind, dimension: usize) -> Self {
        let (lo, hi, dim) = match kind {
            Kind::Sphere | Kind::Rastrigin => (-5.12, 5.12, dimension),
            Kind::Rosenbrock => (-2.048, 2.048, dimension),
            Kind::Himmelblau => (-5.0, 5.0, 2),
            Kind::Plateau => (-1.0, 1.0, dimension),
        };
        Self {
            kind,
            bounds: vec![(lo, hi); dim],
        }
    }

    /// Sphere in `n` variables.
    pub fn sphere(n: usize) -> Self {
        Self::new(Kind::Sphere, n)
    }
    /// Rosenbrock in `n` variables.
    pub fn rosenbrock(n: usize) -> Self {
        Self::new(Kind::Rosenbrock, n)
    }
    /// Rastrigin in `n` variables.
    pub fn rastrigin(n: usize) -> Self {
        Self::new(Kind::Rastrigin, n)
    }
    /// Himmelblau (2-D).
    pub fn himmelblau() -> Self {
        Self::new(Kind::Himmelblau, 2)
    }
    /// The half-box "no solution" plateau in `n` variables.
    pub fn plateau(n: usize) -> Self {
        Self::new(Kind::Plateau, n)
    }

    /// The known minimum value and one minimiser.
    pub fn minimum(&self) -> (f64, Vec<f64>) {
        let n = self.bounds.len();
        match self.kind {
            Kind::Sphere | Kind::Rastrigin => (0.0, vec![0.0; n]),
            Kind::Rosenbrock => (0.0, vec![1.0; n]),
            Kind::Himmelblau => (0.0, vec![3.0, 2.0]),
            Kind::Plateau => (0.0, vec![0.5; n]),
        }
    }

    /// The four minimisers of Himmelblau's function.
    pub const HIMMELBLAU_MINIMA: [(f64, f64); 4] = [
        (3.0, 2.0),
        (-2.805_118, 3.131_312),
        (-3.779_310, -3.283_186),
        (3.584_428, -1.848_126),
    ];
}

impl Objective for TestFunction {
    fn bounds(&self) -> &[(f64, f64)] {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> f64 {
        match self.kind {
            Kind::Sphere => x.iter().map(|v| v * v).sum(),
            Kind::Rosenbrock => x
                .windows(2)
                .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
                .sum(),
            Kind::Rastrigin => {
                10.0 * x.len() as f64
                    + x.iter()
                        .map(|v| v * v - 10.0 * (std::f64::consts::TAU * v).cos())
                        .sum::<f64>()
            }
            Kind::Himmelblau => {
                let (a, b) = (x[0], x[1]);
                (a * a + b - 11.0).powi(2) + (a + b * b - 7.0).powi(2)
            }
            Kind::Plateau => {
                if x.first().is_some_and(|&v| v < 0.0) {
                    NO_SOLUTION
                } else {
                    x.iter().map(|v| (v - 0.5) * (v - 0.5)).sum()
                }
            }
        }
    }
}
