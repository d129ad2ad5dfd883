//! Complex-number helpers for the standard form (Erdman & Sandor).
//!
//! Links are complex vectors `Z = x + iy`; a rotation by `θ` is multiplication by `e^{iθ}`,
//! so the displacement of a link's tip caused by its rotation is `Z (e^{iθ} − 1)`, the
//! building block of every loop equation `Σ Z_k (e^{iθ_k^j} − 1) = δ_B^j − δ_A^j`.

/// The complex type used throughout the crate.
pub use num_complex::Complex64 as Complex;

/// `e^{iθ}`.
#[inline]
pub fn cis(theta: f64) -> Complex {
    Complex::from_polar(1.0, theta)
}

/// `e^{iθ} − 1`, the coefficient of a link in a loop equation.
///
/// Computed as `2i sin(θ/2) e^{iθ/2}`, which keeps full relative accuracy for small `θ`
/// (the naive subtraction loses all digits when `θ → 0`).
#[inline]
pub fn cis_m1(theta: f64) -> Complex {
    let h = 0.5 * theta;
    Complex::new(0.0, 2.0 * h.sin()) * cis(h)
}

/// Wraps an angle into `(−π, π]`.
pub fn wrap(theta: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if theta > -PI && theta <= PI {
        // Already in range: returned exactly (`rem_euclid` would round a small negative
        // angle to a multiple of the ulp of 2π, e.g. −2e-9 to 8e-16 relative precision).
        return theta;
    }
    let mut t = theta.rem_euclid(TAU);
    if t > PI {
        t -= TAU;
    }
    t
}

/// Smallest absolute difference between two angles, in `[0, π]`.
pub fn angle_dist(a: f64, b: f64) -> f64 {
    wrap(a - b).abs()
}

/// Degrees to radians.
#[inline]
pub fn rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// `true` when both parts are finite.
#[inline]
pub fn is_finite(z: Complex) -> bool {
    z.re.is_finite() && z.im.is_finite()
}

/// Cross product `Im(conj(u) v)`: twice the signed area of the triangle (0, u, v).
#[inline]
pub fn cross(u: Complex, v: Complex) -> f64 {
    u.re * v.im - u.im * v.re
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn cis_m1_matches_naive_and_is_accurate_near_zero() {
        for &t in &[0.3, -2.0, 3.0, PI] {
            assert!((cis_m1(t) - (cis(t) - 1.0)).norm() < 1e-15);
        }
        let t = 1e-12;
        let z = cis_m1(t);
        assert!((z.im - t).abs() < 1e-27);
        assert_eq!(cis_m1(0.0), Complex::new(0.0, 0.0));
    }

    #[test]
    fn wrap_range() {
        assert!((wrap(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap(-PI) - PI).abs() < 1e-12);
        assert!((wrap(0.5) - 0.5).abs() < 1e-15);
        assert!((angle_dist(0.1, 2.0 * PI - 0.1) - 0.2).abs() < 1e-12);
        // Guards the exactness of in-range angles (a wrapped small negative rotation used
        // to lose ~7 digits, which broke the residual of dyads with such rotations).
        assert_eq!(wrap(-2.0215429330505685e-9), -2.0215429330505685e-9);
        assert_eq!(wrap(PI), PI);
    }
}
