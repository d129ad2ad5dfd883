//! The compatibility equation `a e^{ix} + b e^{iy} = c` in two unknown real angles.
//!
//! It is what remains of a dyad's loop equations after eliminating the links (the vanishing
//! determinant of the augmented matrix `[C | D]`, Eq. (11)): geometrically the closure of a
//! triangle with sides `|a|`, `|b|`, `|c|` (the "compatibility linkage"), so it has two
//! real roots (mirror images), one double root (tangency) or none.

use crate::complex::Complex;
use crate::error::{ModuleError, Tolerance};

/// Both closures of the triangle, branch `+h` first, or `None` when it cannot close.
/// At tangency both entries are equal. `Err(Singular)` when a coefficient vanishes or the
/// circles are concentric with equal radii (a continuum of roots).
pub(crate) fn branches(
    a: Complex,
    b: Complex,
    c: Complex,
    tol: &Tolerance,
) -> Result<Option<[(f64, f64); 2]>, ModuleError> {
    let (ra, rb, d) = (a.norm(), b.norm(), c.norm());
    let scale = ra + rb + d;
    if !scale.is_finite() {
        return Err(ModuleError::InvalidInput(
            "non-finite compatibility coefficient".into(),
        ));
    }
    if ra <= tol.geometric * scale || rb <= tol.geometric * scale {
        return Err(ModuleError::Singular(
            "compatibility equation has a vanishing coefficient",
        ));
    }
    if d <= tol.geometric * scale {
        return if (ra - rb).abs() <= tol.geometric * scale {
            Err(ModuleError::Singular(
                "compatibility equation has a continuum of roots",
            ))
        } else {
            Ok(None)
        };
    }
    // Point X = a e^{ix} on the circle |X| = ra with |c − X| = rb.
    let l = (ra * ra - rb * rb + d * d) / (2.0 * d);
    let h2 = ra * ra - l * l;
    if h2 < -tol.geometric * scale * scale {
        return Ok(None);
    }
    let h = h2.max(0.0).sqrt();
    let u = c / d;
    let sol = |s: f64| {
        let x = u * Complex::new(l, s * h);
        ((x / a).arg(), ((c - x) / b).arg())
    };
    Ok(Some([sol(1.0), sol(-1.0)]))
}

/// Distinct real roots of the compatibility equation (one at tangency).
pub(crate) fn roots(
    a: Complex,
    b: Complex,
    c: Complex,
    tol: &Tolerance,
) -> Result<Vec<(f64, f64)>, ModuleError> {
    match branches(a, b, c, tol)? {
        None => Err(ModuleError::NoRealSolution),
        Some([p, q]) if p == q => Ok(vec![p]),
        Some([p, q]) => Ok(vec![p, q]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::complex::cis;

    #[test]
    fn closes_triangle() {
        let tol = Tolerance::default();
        let (a, b) = (Complex::new(1.0, 2.0), Complex::new(-0.5, 1.0));
        let c = a * cis(0.7) + b * cis(-1.2);
        let r = roots(a, b, c, &tol).unwrap();
        assert_eq!(r.len(), 2);
        for (x, y) in &r {
            assert!((a * cis(*x) + b * cis(*y) - c).norm() < 1e-13);
        }
        assert!(
            r.iter()
                .any(|(x, y)| (x - 0.7).abs() < 1e-12 && (y + 1.2).abs() < 1e-12)
        );
        assert_eq!(
            roots(a, b, c * 100.0, &tol),
            Err(ModuleError::NoRealSolution)
        );
        assert!(matches!(
            roots(Complex::new(0.0, 0.0), b, c, &tol),
            Err(ModuleError::Singular(_))
        ));
    }
}
