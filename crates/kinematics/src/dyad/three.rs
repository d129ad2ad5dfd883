//! Three-position dyads: rotations chosen (linear), start pivot chosen (compatibility
//! equation, two roots one of which is trivial), circle point chosen (circumcentre).

use super::{Dyad, Motion, resolve_root};
use crate::compat;
use crate::complex::{Complex, cis_m1, cross, is_finite, wrap};
use crate::error::{ModuleError, Outcome, Tolerance};
use crate::finite::{AllFinite, not_representable, representable};
use crate::linear::solve_soc;

/// Dyad, three positions, both rotation sets known or chosen: the square linear system (D).
///
/// # Arguments
/// * `motion` — three positions of the end node and rotations `α` of `Z`.
/// * `beta` — chosen rotations `β_1, β_2` of `W` (radians).
///
/// # Returns
/// The unique dyad, or `Err(Singular)` (e.g. `β = α`, `β = 0`, or a link that does not
/// move: `β = [2π, 2π]`, `β = [1e-12, 1e-12]`), or `Err(InvalidInput)` for non-finite data
/// or data so large that the result would overflow.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Motion, Tolerance, cis, dyad3_chosen};
/// let (g, w, z) = (Complex::new(0.0, 0.0), Complex::new(1.0, 0.2), Complex::new(0.3, 2.0));
/// let (beta, alpha) = ([0.5, 1.1], [-0.2, -0.1]);
/// let p = |j: usize| if j == 0 { g + w + z } else {
///     g + w * cis(beta[j - 1]) + z * cis(alpha[j - 1]) };
/// let motion = Motion { p0: p(0), delta: vec![p(1) - p(0), p(2) - p(0)], alpha: alpha.to_vec() };
/// let d = dyad3_chosen(&motion, beta, &Tolerance::default()).unwrap();
/// assert!((d.w - w).norm() < 1e-12 && (d.pivot - g).norm() < 1e-12);
/// ```
pub fn dyad3_chosen(motion: &Motion, beta: [f64; 2], tol: &Tolerance) -> Result<Dyad, ModuleError> {
    motion.check(3)?;
    let x = solve_soc(&[&beta[..], &motion.alpha[..]], &motion.delta, None, tol)?;
    let (w, z) = (x[0], x[1]);
    representable(Dyad {
        w,
        z,
        beta: beta.iter().map(|b| wrap(*b)).collect(),
        alpha: motion.alpha.clone(),
        pivot: motion.p0 - w - z,
        circle_point: motion.p0 - z,
    })
}

/// Dyad, three positions, start node chosen (e.g. a chosen ground pivot): `W`'s rotations
/// are unknown, `Z`'s known, both end positions known.
///
/// With the closure `W + Z = B_0 − A_0 =: D_0`, the augmented 3 × 3 matrix of (D) must be
/// singular; expanding its determinant gives the compatibility equation
///
/// ```text
/// c_1 e^{iβ_1} + c_2 e^{iβ_2} = c_1 + c_2 − c_0,
/// c_1 = D_0 a_2 − δ_2,  c_2 = δ_1 − D_0 a_1,  c_0 = a_1 δ_2 − a_2 δ_1,  a_j = e^{iα_j} − 1,
/// ```
///
/// whose two roots are the trivial `β = α` (always a root: the link columns coincide) and
/// the wanted one.
///
/// # Arguments
/// * `a0` — start node at position 0 (the chosen ground pivot when A is fixed).
/// * `motion` — three positions of the end node, rotations `α` of `Z`.
///
/// # Returns
/// An [`Outcome`] whose `solutions` hold the non-trivial dyad(s) and whose `rejected` hold
/// the trivial root. `Err(NoRealSolution)`, `Err(TrivialRoot)` (only the trivial root is real)
/// or `Err(Singular)` otherwise; `Err(InvalidInput)` for non-finite data or data so large
/// that the result would overflow.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Motion, Rejection, Tolerance, dyad3_pivot};
/// // V2 of the vectors file, left dyad.
/// let p = [Complex::new(0.0, 0.0), Complex::new(-0.907, 0.0), Complex::new(-1.447, 0.0)];
/// let ang = [111.8_f64, 191.1, 237.4].map(f64::to_radians);
/// let motion = Motion::from_poses(&p, &ang).unwrap();
/// let out = dyad3_pivot(Complex::new(-1.788, -1.994), &motion, &Tolerance::default()).unwrap();
/// assert_eq!(out.solutions.len(), 1);
/// assert_eq!(out.rejected[0].reason, Rejection::Trivial);
/// assert!((out.solutions[0].beta[0].to_degrees() - 18.241198).abs() < 1e-5);
/// ```
pub fn dyad3_pivot(
    a0: Complex,
    motion: &Motion,
    tol: &Tolerance,
) -> Result<Outcome<Dyad>, ModuleError> {
    motion.check(3)?;
    if !crate::complex::is_finite(a0) {
        return Err(ModuleError::InvalidInput("non-finite pivot".into()));
    }
    let d0 = motion.p0 - a0;
    let (a1, a2) = (cis_m1(motion.alpha[0]), cis_m1(motion.alpha[1]));
    let (d1, d2) = (motion.delta[0], motion.delta[1]);
    let c1 = d0 * a2 - d2;
    let c2 = d1 - d0 * a1;
    let c0 = a1 * d2 - a2 * d1;
    if !is_finite(d0) || !is_finite(c1) || !is_finite(c2) || !is_finite(c1 + c2 - c0) {
        return Err(not_representable());
    }
    let roots = compat::roots(c1, c2, c1 + c2 - c0, tol)?;
    let mut solutions = Vec::new();
    let mut rejected = Vec::new();
    for (b1, b2) in roots {
        resolve_root(
            motion,
            vec![b1, b2],
            Some(a0),
            tol,
            &mut solutions,
            &mut rejected,
        )?;
    }
    representable(
        Outcome {
            solutions,
            rejected,
        }
        .into_result()?,
    )
}

/// Dyad, three positions, circle point chosen: the centre is the circumcentre of the three
/// positions `C_j = B_j − Z e^{iα_j}` of the chosen moving point, `Z = B_0 − C_0`.
///
/// Valid when the start node is fixed (`motion.delta` are absolute displacements).
///
/// # Arguments
/// * `c0` — the chosen circle point at position 0.
/// * `motion` — three positions of the end node, rotations `α` of the moving body.
///
/// # Returns
/// The unique dyad (pivot = circumcentre), or `Err(Degenerate)` when the three positions of
/// the point are collinear or two of them coincide (e.g. the point is a pole);
/// `Err(InvalidInput)` for non-finite data or data so large that the centre, `W` or the
/// positions of the point would overflow. The circumcentre is computed on the triangle
/// translated to `C_0` and scaled by its largest coordinate, so any representable centre
/// is found (no cube of a coordinate is ever formed).
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Motion, Tolerance, dyad3_circle_point};
/// // A body rotating about the origin: any point's centre is the origin.
/// let p0 = Complex::new(2.0, 0.0);
/// let alpha = vec![0.3, 0.8];
/// let delta = alpha.iter().map(|a| p0 * Complex::from_polar(1.0, *a) - p0).collect();
/// let m = Motion { p0, delta, alpha };
/// let d = dyad3_circle_point(Complex::new(1.0, 1.0), &m, &Tolerance::default()).unwrap();
/// assert!(d.pivot.norm() < 1e-12);
/// ```
pub fn dyad3_circle_point(
    c0: Complex,
    motion: &Motion,
    tol: &Tolerance,
) -> Result<Dyad, ModuleError> {
    motion.check(3)?;
    if !crate::complex::is_finite(c0) {
        return Err(ModuleError::InvalidInput("non-finite circle point".into()));
    }
    let z = motion.p0 - c0;
    let pos = |j: usize| motion.p0 + motion.delta[j] - z * crate::complex::cis(motion.alpha[j]);
    let (c1, c2) = (pos(0), pos(1));
    let (u, v) = (c1 - c0, c2 - c0);
    if ![z, u, v].all_finite() {
        return Err(not_representable());
    }
    // Everything below works on the triangle translated to C_0 and scaled by its largest
    // coordinate, so no product (|u|², cross products) can overflow or underflow; lengths
    // and the centre are unscaled at the end.
    let s = [u.re, u.im, v.re, v.im]
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    if s == 0.0 {
        return Err(ModuleError::Degenerate(
            "two positions of the circle point coincide",
        ));
    }
    let (us, vs) = (u / s, v / s);
    let (nu, nv, nw) = (us.norm(), vs.norm(), (vs - us).norm());
    let scale = nu.max(nv).max(nw).max(z.norm() / s).max(c0.norm() / s);
    if nu.min(nv).min(nw) <= tol.geometric * scale {
        return Err(ModuleError::Degenerate(
            "two positions of the circle point coincide",
        ));
    }
    let k = cross(us, vs);
    if k.abs() <= tol.geometric * nu * nv || k == 0.0 {
        return Err(ModuleError::Degenerate(
            "the three positions of the circle point are collinear",
        ));
    }
    // Centre offset o from C_0: 2 Re(conj(o) u) = |u|², 2 Re(conj(o) v) = |v|²; in scaled
    // units (|us|, |vs| ≤ √2) and then unscaled.
    let os = Complex::new(0.0, 1.0) * (us * vs.norm_sqr() - vs * us.norm_sqr()) / (2.0 * k);
    let o = os * s;
    if !o.all_finite() {
        return Err(not_representable());
    }
    let g = c0 + o;
    let w = -o;
    // β_j = arg((C_j − G) / W) = arg(conj(W) (C_j − G)), from unit vectors in scaled units,
    // so no division by a huge |W| (num-complex squares the divisor) can give NaN.
    let unit = |x: Complex| x / x.norm();
    let w_dir = -unit(os);
    let beta = [u, v]
        .map(|d| (unit(d / s - os) * w_dir.conj()).arg())
        .to_vec();
    representable(Dyad {
        w,
        z,
        beta,
        alpha: motion.alpha.clone(),
        pivot: g,
        circle_point: c0,
    })
}
